#pragma once
/// @file robot_bag.h
/// @brief Read a bag of a robot's own topics (sensor_msgs/JointState, with the base pose from
///        tf or nav_msgs/Odometry) into trajectories of a task's observation, mapping every
///        name onto the model (robot.bag of the task file; docs/robots.md).
#include <string>

#include "treward/ros/bag_reader.h"

namespace treward::rosio {

/// How a robot bag is split and checked.
struct RobotBagOptions {
  /// Split where consecutive joint states are more than this many seconds apart (or time goes
  /// back); <= 0: 10 control periods.
  double time_gap = 0.0;
  std::size_t max_trajectories = 0;  ///< keep the first N trajectories; 0 = all
  std::size_t min_trajectories = 0;  ///< fail with fewer (0 = no check)
};

/// @brief The states of @p task (a shipped name or a task file) recorded in @p bag_path.
///
/// Each JointState message is one state: its joints (by name) give the model's hinge and slide
/// joints' positions and velocities (velocities by differences when the message has none);
/// the base body's pose comes from the tf frame pair robot.bag.base_frames (looked up in a tf2
/// buffer of the bag's /tf and /tf_static at the message's stamp), from robot.bag.odometry or
/// from a motion-capture pose topic robot.bag.base_pose (PoseStamped or TransformStamped, the
/// message nearest in time), and the base joints (a free joint, or slide and hinge joints along
/// world axes) are solved from it, their velocities by differences of poses (odometry: its
/// twist). Joint names the model lacks are ignored (named in @p warning unless in
/// robot.bag.ignore_joints). Each trajectory whose rate (the median period of its messages)
/// differs from the control rate by more than 5 % is resampled to the control rate (linear
/// interpolation), and @p warning names the rates and the trajectories. The observation is then
/// the task's own (Task::observe()), so the reward sees the same state names as in simulation.
/// @param warning set to the notes (ignored joints, lost base poses, resampling), or "" (may be nullptr)
/// @throw std::invalid_argument for an unknown task; std::runtime_error naming the bag, topic
///        and message for: no such topic (the bag's topics listed), a wrong type; observed
///        model joints the bag lacks (named in one message, before any state is read); base joints with no base source;
///        a tf lookup that fails (frames named, with tf2's reason); a non-finite value; fewer
///        than min_trajectories trajectories.
TrajectorySet readRobotTrajectories(const std::string& bag_path, const std::string& task,
                                    const RobotBagOptions& options = {}, std::string* warning = nullptr);

}  // namespace treward::rosio

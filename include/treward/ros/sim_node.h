#pragma once
/// @file sim_node.h
/// @brief ROS node running one MuJoCo task: publishes treward/State, body poses on tf2 and
///        geom markers for RViz.
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <geometry_msgs/TransformStamped.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

#include "treward/rl/policy.h"
#include "treward/sim/task.h"

namespace treward::rosio {

/// Parameters of the sim node (private namespace ~).
struct SimNodeParams {
  std::string task = sim::kDefaultTask;  ///< ~task: hopper, walker2d, half_cheetah, ant
  /// ~config: a task file; when it has a robot: section it defines the robot (~task unused)
  std::string config;
  /// ~rate: env steps per wall-clock second; unset or negative = 1/dt = real time;
  /// 0 = as fast as possible. After construction it holds the rate in use.
  double rate = -1.0;
  /// ~policy: policy file (treward::rl::Policy, deterministic actions); empty = ~action_mode
  std::string policy;
  /// ~reload_policy: the policy file may appear later (actions from ~action_mode until then)
  /// and is reloaded at an episode start whenever it changes (a learner rewriting it).
  bool reload_policy = false;
  std::string action_mode = "random";  ///< ~action_mode: random (uniform in range) or zero
  int seed = 0;      ///< ~seed: episode e is reset with seed + e; also seeds random actions
  int episodes = 0;  ///< ~episodes: stop after this many episodes (0 = forever)
  bool terminate_when_unhealthy = true;  ///< ~terminate_when_unhealthy
  int max_episode_steps = -1;  ///< ~max_episode_steps (-1: the task file's robot.episode_steps)
  /// ~viz_rate: max wall-clock Hz of tf broadcasts (0 = every step); markers go out at 1 Hz.
  double viz_rate = 50.0;
  std::string world_frame = "world";  ///< ~world_frame: parent frame of every body
  /// ~stamps: wall (ros::Time::now()) or sim (node start + simulated time: a recording made
  /// faster than real time keeps the control period between its stamps)
  std::string stamps = "wall";
  /// ~episode_gap: seconds between one episode's last message and the next one's first (sim
  /// stamps: the clock jumps; wall stamps: the node pauses), so a bag splits into episodes
  double episode_gap = 1.0;
  std::string joint_states_topic = "joint_states";  ///< ~joint_states_topic ("" = none)
};

/// @brief The `sim` node: steps a treward::sim::Task and publishes what it does.
///
/// Topics: `state` (treward/State, every env step and after every reset: header.stamp =
/// ros::Time::now(), episode, step, data = observation in Task::stateNames() order),
/// `/tf` (world -> every body, frame names from bodyFrameNames(): unnamed bodies are
/// `<parent>_child<k>`),
/// `joint_states` (sensor_msgs/JointState of every hinge / slide joint that is not the base's,
/// position and velocity, as a robot driver publishes them; the same stamps),
/// `~markers` (visualization_msgs/MarkerArray of the geoms, in the body frames; latched).
class SimNode {
 public:
  /// @brief Read the parameters, create the task and the publishers.
  /// @throw std::invalid_argument for a bad parameter or a policy whose sizes do not fit the
  ///        task, std::runtime_error if the model or policy file cannot be loaded (the
  ///        messages name the parameter or file).
  SimNode(::ros::NodeHandle& nh, ::ros::NodeHandle& pnh);

  /// @brief Read ~ parameters, apply defaults and validate them.
  /// @throw std::invalid_argument naming the offending parameter and value.
  static SimNodeParams loadParams(const ::ros::NodeHandle& pnh);

  /// @brief Run until ros::ok() is false or ~episodes episodes are complete.
  void spin();
  /// @brief One env step (resets when the episode ended); publishes state, tf and markers.
  /// @return false once ~episodes episodes are complete.
  bool stepOnce();

  const SimNodeParams& params() const { return params_; }
  const sim::Task& task() const { return *task_; }

 private:
  void resetEpisode();
  /// Load ~policy if it exists and changed since the last load (see reload_policy).
  void maybeLoadPolicy();
  void chooseAction();
  void publishState(const ::ros::Time& stamp);
  void publishTf(const ::ros::Time& stamp);
  void publishJointStates(const ::ros::Time& stamp);
  /// The stamp of the current state (~stamps).
  ::ros::Time stamp() const;
  void publishMarkers();
  std::vector<geometry_msgs::TransformStamped> tf_msgs_;
  visualization_msgs::MarkerArray buildMarkers() const;

  SimNodeParams params_;
  std::unique_ptr<sim::Task> task_;
  std::unique_ptr<rl::Policy> policy_;
  long long policy_mtime_ns_ = -1;  ///< modification time of the loaded policy file
  ::ros::Publisher state_pub_, marker_pub_, joint_state_pub_;
  ::ros::Time start_;
  double sim_clock_ = 0;  ///< simulated seconds since start_, with the episode gaps
  tf2_ros::TransformBroadcaster tf_;
  std::vector<std::string> frames_;
  std::vector<double> obs_, action_;
  std::mt19937_64 action_rng_;
  uint32_t episode_ = 0;
  uint32_t step_ = 0;
  bool episode_over_ = false;
  ::ros::WallTime last_tf_, last_markers_;
};

}  // namespace treward::rosio

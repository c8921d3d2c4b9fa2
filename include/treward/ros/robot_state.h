#pragma once
/// @file robot_state.h
/// @brief A robot's own messages (sensor_msgs/JointState + the base pose from tf or odometry)
///        onto a task's model state, by name: the one mapping of the robot bag reader
///        (robot_bag.h) and of the joint_state_observer node that feeds /reward live.
#include <memory>
#include <string>
#include <vector>

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/JointState.h>

#include "treward/sim/task.h"

namespace treward::rosio {

/// The base body's pose (and, from odometry, twist in the child frame).
struct BasePose {
  double p[3] = {0, 0, 0};
  double q[4] = {1, 0, 0, 0};  ///< w x y z
  bool has_twist = false;
  double v[3] = {0, 0, 0};  ///< linear velocity, child frame
  double w[3] = {0, 0, 0};  ///< angular velocity, child frame
};

/// The pose of a tf transform (no twist).
BasePose fromTransform(const geometry_msgs::TransformStamped& t);
/// The pose of a motion-capture PoseStamped (no twist).
BasePose fromPose(const geometry_msgs::PoseStamped& p);
/// The pose and twist of an odometry message.
BasePose fromOdometry(const nav_msgs::Odometry& o);

/// One mapped message: the model's qpos / qvel, and which velocities the messages gave.
struct RobotSample {
  double t = 0;
  std::vector<double> qpos, qvel;
  std::vector<bool> vel_known;  ///< per dof; the others come from differences of positions
};

/// @brief Maps JointState messages and base poses onto a task's model (robot.bag of its file).
class RobotStateMapper {
 public:
  /// @throw as sim::Task::make() for a bad task; std::runtime_error for a base that cannot be
  ///        read from a pose (a ball joint, a free joint with other base joints, more than one
  ///        hinge, or a hinge away from the base body's origin).
  explicit RobotStateMapper(const std::string& task);

  const sim::Task& task() const { return *task_; }
  /// @brief Fix the name mapping from a first message's joint names. Names that are no hinge
  ///        or slide joint of the model (a driver's extra joints: a camera pan, a gripper) are
  ///        ignored and named in ignoredWarning(), unless listed in robot.bag.ignore_joints.
  /// @throw std::runtime_error naming, in one message prefixed by @p where: every observed
  ///        model joint the names lack and observed base joints when no base source is
  ///        configured (with the ignored names, for context).
  void bind(const std::vector<std::string>& names, const std::string& where);
  /// After bind(): "" or one warning naming the joint names ignored (not in ignore_joints).
  const std::string& ignoredWarning() const { return ignored_warning_; }
  /// True when a base pose must be given to map() (base joints observed, not in the messages).
  bool needsBasePose() const { return need_pose_; }
  /// @brief The model state of one message (positions; velocities where the message or the
  ///        pose's twist gives them). Joints not in the message keep qpos0.
  /// @throw std::runtime_error (prefixed by @p where) for a message lacking a bound joint, with
  ///        ragged arrays or a value that is not finite.
  RobotSample map(const sensor_msgs::JointState& js, const BasePose* pose, double t, const std::string& where) const;
  /// Unwrap the base hinge of @p s to within pi of @p prev (a continuous joint may turn many times).
  void unwrap(const RobotSample& prev, RobotSample& s) const;
  /// @brief Velocities @p s lacks, by the difference from @p a to @p b over their time (backward
  ///        from the previous sample, or forward at a trajectory's start).
  void fillVelocities(const RobotSample& a, const RobotSample& b, RobotSample& s) const;
  /// The task's observation of @p s (obsDim() values).
  void observe(const RobotSample& s, double* obs);

 private:
  std::unique_ptr<sim::Task> task_;
  std::vector<int> bound_;   ///< model joints the messages give
  std::string ignored_warning_;
  std::vector<int> solved_;  ///< base joints solved from the pose
  int free_joint_ = -1;
  bool need_pose_ = false;
  double p0_[3] = {0, 0, 0}, r0_[4] = {1, 0, 0, 0};
  std::vector<std::vector<double>> axis_;  ///< world axis of each solved joint at qpos0
};

}  // namespace treward::rosio

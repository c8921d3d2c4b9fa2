#pragma once
/// @file joint_state_observer_node.h
/// @brief The `joint_state_observer` node: a robot's own /joint_states (and its base pose from
///        tf, odometry or a motion-capture pose) turned into treward/State, so reward_server
///        serves /reward from them.
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "treward/ros/robot_state.h"

namespace treward::rosio {

/// Parameters of joint_state_observer (private namespace ~).
struct JointStateObserverParams {
  std::string task;         ///< ~task / ~config (resolved: a task file with robot: is the robot)
  std::string joint_states; ///< ~joint_states: topic (default: the task file's robot.bag.joint_states)
  std::string state_topic = "state";  ///< ~state_topic: where treward/State goes
  double tf_timeout = 0.1;  ///< ~tf_timeout: s to wait for the base transform at a message's stamp
  double time_gap = 0;      ///< ~time_gap: a longer gap starts a new episode (<= 0: 10 control periods)
};

/// @brief One treward/State per JointState message: the model state by name
///        (RobotStateMapper), velocities the messages lack by differences from the
///        previous message, the task's observation in `data`. A message that does not map is
///        dropped with a throttled ROS_ERROR naming the problem; the node keeps running.
class JointStateObserverNode {
 public:
  /// @throw std::invalid_argument for a bad parameter or task file (names it).
  JointStateObserverNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);
  /// @brief Read and validate ~ parameters. @throw std::invalid_argument naming the parameter.
  static JointStateObserverParams loadParams(const ros::NodeHandle& pnh);
  /// Messages published so far.
  std::size_t published() const { return published_; }

 private:
  void onJointState(const sensor_msgs::JointState::ConstPtr& msg);
  void onOdometry(const nav_msgs::Odometry::ConstPtr& msg);
  /// robot.bag.base_pose: subscribe with the type the topic is advertised with
  /// (geometry_msgs/PoseStamped or TransformStamped), checked every half second until it is.
  void subscribeBasePose(const ros::TimerEvent&);

  JointStateObserverParams params_;
  RobotStateMapper mapper_;
  bool bound_ = false;
  std::optional<RobotSample> prev_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::mutex odom_mu_;
  std::optional<nav_msgs::Odometry> odom_;
  std::optional<BasePose> base_pose_;  ///< the latest motion-capture pose (odom_mu_)
  ros::NodeHandle nh_;
  ros::Timer pose_timer_;
  ros::Subscriber js_sub_, odom_sub_, pose_sub_;
  ros::Publisher state_pub_;
  std::vector<double> obs_;
  uint32_t episode_ = 0, step_ = 0;
  std::size_t published_ = 0;
};

}  // namespace treward::rosio

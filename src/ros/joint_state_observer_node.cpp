/// @file joint_state_observer_node.cpp
/// @brief /joint_states (+ base pose) -> treward/State for reward_server.
#include "treward/ros/joint_state_observer_node.h"
#include "treward/ros/paths.h"

#include <stdexcept>

#include <treward/State.h>

#include "treward/ros/params.h"
#include "treward/sim/robot.h"

namespace treward::rosio {

JointStateObserverParams JointStateObserverNode::loadParams(const ros::NodeHandle& pnh) {
  ParamReader r(pnh, "joint_state_observer");
  JointStateObserverParams p;
  const std::string task = r.getString("task", "");
  const std::string config = r.getPath("config");
  if (task.empty() && config.empty()) r.fail("config", "is required: the robot's task file (or ~task)");
  std::string default_joint_states;
  try {
    const sim::ResolvedTask resolved = resolveNodeTask(task, config);
    p.task = resolved.name;
    default_joint_states = resolved.robot->bag.joint_states;
  } catch (const std::exception& e) {
    r.fail(config.empty() ? "task" : "config", std::string("is invalid: ") + e.what());
  }
  p.joint_states = r.getString("joint_states", default_joint_states);
  p.state_topic = r.getString("state_topic", p.state_topic, /*required=*/true);
  p.tf_timeout = r.getDouble("tf_timeout", p.tf_timeout, 0.0);
  p.time_gap = r.getDouble("time_gap", p.time_gap);
  r.warnUnread();
  return p;
}

JointStateObserverNode::JointStateObserverNode(ros::NodeHandle& nh, ros::NodeHandle& pnh)
    : params_(loadParams(pnh)), mapper_(params_.task), nh_(nh) {
  const sim::BagMapping& map = mapper_.task().spec().bag;
  if (params_.time_gap <= 0) params_.time_gap = 10 * mapper_.task().dt();
  obs_.assign(mapper_.task().obsDim(), 0.0);
  if (!map.base_child.empty()) tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh);
  if (!map.odometry.empty()) odom_sub_ = nh.subscribe(map.odometry, 10, &JointStateObserverNode::onOdometry, this);
  if (!map.base_pose.empty())
    pose_timer_ = nh.createTimer(ros::Duration(0.5), &JointStateObserverNode::subscribeBasePose, this);
  state_pub_ = nh.advertise<treward::State>(params_.state_topic, 100);
  js_sub_ = nh.subscribe(params_.joint_states, 100, &JointStateObserverNode::onJointState, this,
                         ros::TransportHints().tcpNoDelay());
  const std::string base = !map.base_child.empty() ? " + tf " + map.base_parent + " -> " + map.base_child
                           : !map.odometry.empty()  ? " + " + map.odometry
                           : !map.base_pose.empty() ? " + " + map.base_pose
                                                    : std::string();
  ROS_INFO("joint_state_observer: robot %s, %s%s -> %s (treward/State, %d dimensions)",
           mapper_.task().name().c_str(), params_.joint_states.c_str(), base.c_str(), state_pub_.getTopic().c_str(),
           mapper_.task().obsDim());
}

void JointStateObserverNode::subscribeBasePose(const ros::TimerEvent&) {
  const std::string& topic = mapper_.task().spec().bag.base_pose;
  ros::master::V_TopicInfo topics;
  if (!ros::master::getTopics(topics)) return;
  for (const auto& t : topics) {
    if (t.name != nh_.resolveName(topic)) continue;
    if (t.datatype == "geometry_msgs/PoseStamped") {
      pose_sub_ = nh_.subscribe<geometry_msgs::PoseStamped>(topic, 10, [this](const geometry_msgs::PoseStamped::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(odom_mu_);
        base_pose_ = fromPose(*m);
      });
    } else if (t.datatype == "geometry_msgs/TransformStamped") {
      pose_sub_ = nh_.subscribe<geometry_msgs::TransformStamped>(
          topic, 10, [this](const geometry_msgs::TransformStamped::ConstPtr& m) {
            std::lock_guard<std::mutex> lock(odom_mu_);
            base_pose_ = fromTransform(*m);
          });
    } else {
      ROS_ERROR("joint_state_observer: robot.bag.base_pose %s is advertised as %s, not geometry_msgs/PoseStamped "
                "or geometry_msgs/TransformStamped; no base pose",
                topic.c_str(), t.datatype.c_str());
    }
    pose_timer_.stop();
    return;
  }
}

void JointStateObserverNode::onOdometry(const nav_msgs::Odometry::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(odom_mu_);
  odom_ = *msg;
}

void JointStateObserverNode::onJointState(const sensor_msgs::JointState::ConstPtr& msg) {
  const std::string where = "joint_state_observer: " + params_.joint_states;
  try {
    if (!bound_) {
      mapper_.bind(msg->name, where);
      bound_ = true;
      if (!mapper_.ignoredWarning().empty()) ROS_WARN("%s", mapper_.ignoredWarning().c_str());
    }
    const ros::Time stamp = msg->header.stamp.isZero() ? ros::Time::now() : msg->header.stamp;
    const sim::BagMapping& map = mapper_.task().spec().bag;
    BasePose pose;
    if (mapper_.needsBasePose()) {
      if (!map.base_child.empty()) {
        pose = fromTransform(
            tf_buffer_.lookupTransform(map.base_parent, map.base_child, stamp, ros::Duration(params_.tf_timeout)));
      } else if (!map.base_pose.empty()) {
        std::lock_guard<std::mutex> lock(odom_mu_);
        if (!base_pose_) throw std::runtime_error("no base pose on " + map.base_pose + " yet");
        pose = *base_pose_;
      } else {
        std::lock_guard<std::mutex> lock(odom_mu_);
        if (!odom_) throw std::runtime_error("no odometry on " + map.odometry + " yet");
        pose = fromOdometry(*odom_);
      }
    }
    RobotSample s = mapper_.map(*msg, mapper_.needsBasePose() ? &pose : nullptr, stamp.toSec(), where);
    const bool continues = prev_ && s.t > prev_->t && s.t - prev_->t <= params_.time_gap;
    if (continues) {
      mapper_.unwrap(*prev_, s);
      mapper_.fillVelocities(*prev_, s, s);
      ++step_;
    } else {
      mapper_.fillVelocities(s, s, s);  // no previous message: unknown velocities are 0
      if (prev_) ++episode_;
      step_ = 0;
    }
    prev_ = s;
    mapper_.observe(s, obs_.data());
    treward::State out;
    out.header.stamp = stamp;
    out.episode = episode_;
    out.step = step_;
    out.data = obs_;
    state_pub_.publish(out);
    ++published_;
  } catch (const std::exception& e) {
    bound_ = bound_ && std::string(e.what()).find("does not map") == std::string::npos;
    ROS_ERROR_THROTTLE(5.0, "%s: message dropped: %s", where.c_str(), e.what());
  }
}

}  // namespace treward::rosio

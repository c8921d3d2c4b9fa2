/// @file joint_state_observer.cpp
/// @brief `rosrun treward joint_state_observer _config:=my_robot.yaml`: a robot's /joint_states
///        as treward/State for reward_server (see JointStateObserverNode).
#include <cstdio>
#include <exception>

#include <ros/ros.h>

#include "treward/ros/joint_state_observer_node.h"
#include "treward/ros/paths.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "joint_state_observer");
  treward::rosio::usePackagePath();
  ros::NodeHandle nh, pnh("~");
  try {
    treward::rosio::JointStateObserverNode node(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("joint_state_observer: %s", e.what());
    return 1;
  }
  return 0;
}

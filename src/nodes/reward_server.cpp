// reward_server: serves R(s) of a transparent reward model on /reward.
#include <cstdio>

#include <ros/ros.h>

#include "treward/ros/reward_server_node.h"
#include "treward/ros/paths.h"

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress lines reach roslaunch promptly
  ros::init(argc, argv, "reward_server");
  treward::rosio::usePackagePath();
  ros::NodeHandle nh, pnh("~");
  try {
    treward::rosio::RewardServer server(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("reward_server: %s", e.what());
    return 1;
  }
  return 0;
}

/// @file sim.cpp
/// @brief `rosrun treward sim _task:=half_cheetah`: runs one MuJoCo task (see SimNode).
#include <exception>

#include <cstdio>

#include <ros/ros.h>

#include "treward/ros/sim_node.h"
#include "treward/ros/paths.h"

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress lines reach roslaunch promptly
  ros::init(argc, argv, "sim");
  treward::rosio::usePackagePath();
  ros::NodeHandle nh, pnh("~");
  try {
    treward::rosio::SimNode node(nh, pnh);
    node.spin();
  } catch (const std::exception& e) {
    ROS_FATAL("sim: %s", e.what());
    return 1;
  }
  return 0;
}

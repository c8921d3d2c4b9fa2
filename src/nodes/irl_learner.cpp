// irl_learner: max-ent IRL over SAC on a feature selection; publishes the reward per iteration.
#include <cstdio>

#include <ros/ros.h>

#include "treward/ros/irl_learner_node.h"
#include "treward/ros/paths.h"

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress lines reach roslaunch promptly
  ros::init(argc, argv, "irl_learner");
  treward::rosio::usePackagePath();
  ros::NodeHandle nh, pnh("~");
  try {
    treward::rosio::IrlLearnerNode node(nh, pnh);
    ros::spin();
    return node.exitCode();
  } catch (const std::exception& e) {
    ROS_FATAL("irl_learner: %s", e.what());
    return 1;
  }
}

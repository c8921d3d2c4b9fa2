// feature_selector: unsupervised feature selection served as `select_features`.
#include <cstdio>

#include <ros/ros.h>

#include "treward/ros/feature_selector_node.h"
#include "treward/ros/paths.h"
#include "treward/ros/run_abort.h"

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress lines reach roslaunch promptly
  ros::init(argc, argv, "feature_selector");
  treward::rosio::usePackagePath();
  ros::NodeHandle nh, pnh("~");
  try {
    treward::rosio::FeatureSelectorNode node(nh, pnh);
    ros::AsyncSpinner spinner(node.spinnerThreads());
    spinner.start();
    ros::waitForShutdown();
    node.cancel();  // before the spinner joins its threads: one may be waiting for a selection
  } catch (const std::exception& e) {
    ROS_FATAL("feature_selector: %s", e.what());
    treward::rosio::reportRunFailure(nh, pnh, "feature_selector", e.what());
    return 1;
  }
  return 0;
}

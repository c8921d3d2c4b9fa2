// demo_replayer: reads demonstrations from a bag and calls select_features with them.
#include <ros/ros.h>

#include "treward/ros/demo_replayer_node.h"
#include "treward/ros/paths.h"
#include "treward/ros/run_abort.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "demo_replayer");
  treward::rosio::usePackagePath();
  ros::NodeHandle nh, pnh("~");
  try {
    treward::rosio::DemoReplayerNode node(nh, pnh);
    const bool ok = node.run();
    if (!ok) treward::rosio::reportRunFailure(nh, pnh, "demo_replayer", node.failure());
    if (ok && node.keepAlive()) ros::spin();  // a failure ends the node (and a launch that requires it)
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    ROS_FATAL("demo_replayer: %s", e.what());
    treward::rosio::reportRunFailure(nh, pnh, "demo_replayer", e.what());
    return 1;
  }
}

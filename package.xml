<?xml version="1.0"?>
<package format="3">
  <name>treward</name>
  <version>0.1.0</version>
  <description>
    Transparent reward models learned from expert state demonstrations: unsupervised feature
    selection (KDE pseudo-labels, monomial candidates, F-test ranking) and max-ent IRL with
    Soft Actor-Critic in MuJoCo. Rewards are published as RewardModel messages, served on
    /reward and amendable by service call.
  </description>
  <maintainer email="treward@example.org">treward developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <build_depend>eigen</build_depend>
  <build_depend>yaml-cpp</build_depend>
  <build_depend>boost</build_depend>
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>roscpp</depend>
  <depend>rosbag</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_msgs</depend>

  <exec_depend>rospy</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
</package>

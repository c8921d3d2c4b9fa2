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
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>

  <!-- Eigen is header-only and in treward's public headers: build and build-export only. -->
  <build_depend>eigen</build_depend>
  <build_export_depend>eigen</build_export_depend>
  <!-- Boost (boost/math) is used in the sources only. -->
  <build_depend>boost</build_depend>
  <!-- yaml-cpp: linked by the libraries (and found again by treward-extras.cmake). -->
  <depend>yaml-cpp</depend>
  <!-- MuJoCo 2.2 (Debian 12: libmujoco-dev, runtime libmujoco2.2.2). There is no rosdep key
       for MuJoCo that we rely on, so the key is named like the Debian package (scripts/setup
       installs it; a rosdep user maps the key in a local rosdep source). The headers are in
       treward's public API (treward/sim/model.h), hence build, build-export and exec (depend). -->
  <depend>libmujoco-dev</depend>
  <!-- oneDNN: the bf16 matrix products of sac.precision: bf16 (optional at build time; linked
       privately into treward_rl) -->
  <build_depend>libdnnl-dev</build_depend>
  <exec_depend>libdnnl2</exec_depend>

  <depend>roscpp</depend>
  <!-- roslib: ros::package::getPath("treward") finds config/, models/ and data/. -->
  <depend>roslib</depend>
  <depend>rosbag</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_msgs</depend>

  <!-- Python nodes and scripts (examples/reward_listener.py, scripts/*.py). -->
  <!-- rviz: only for the visualisation of sim.launch and learn.launch rviz:=true; scripts/setup
       does not install it (Qt and OpenGL, hundreds of MB on a headless machine): apt-get install rviz -->
  <exec_depend>rviz</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>

  <test_depend>rostest</test_depend>
  <!-- the Slurm sweep test's single-node cluster (skipped, with the reason, without them) -->
  <test_depend>munge</test_depend>
  <test_depend>slurmctld</test_depend>
  <test_depend>slurmd</test_depend>
  <test_depend>slurm-client</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>python3-numpy</test_depend>
  <test_depend>python3-yaml</test_depend>
</package>

<?xml version="1.0"?>
<package format="2">
  <name>bounder_description</name>
  <version>0.1.0</version>
  <description>
    bounder, a planar quadruped: the example of treward (docs/robots.md) for a robot given as a
    ROS description package. urdf/bounder.urdf (primitive collisions, mesh visuals), meshes/
    (COLLADA and STL), launch/description.launch (robot_description and robot_state_publisher),
    config/bounder.yaml (treward's task file for it).
  </description>
  <maintainer email="treward@localhost">treward</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>robot_state_publisher</exec_depend>
</package>

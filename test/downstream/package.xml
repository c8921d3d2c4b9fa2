<?xml version="1.0"?>
<package format="3">
  <name>treward_downstream_test</name>
  <version>0.1.0</version>
  <description>
    A package outside treward that uses treward as a user would: headers (ROS-free and
    generated messages) and libraries of an installed treward. Built and run by
    treward's test/install/test_install.py; not part of the treward build.
  </description>
  <maintainer email="treward@example.org">treward developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>treward</depend>
</package>

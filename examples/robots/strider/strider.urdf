<?xml version="1.0"?>
<!-- strider: a planar two-legged runner, the example robot of treward (docs/robots.md).
     Written for treward; primitive geoms only (no meshes). A torso on two legs (hip and knee
     each, a ball foot), moving in the x-z plane: the planar base is three virtual joints from
     the world (rootx, rootz: prismatic; rooty: continuous), as a planar robot's URDF states it.
     The URDF has no actuators, floor or timestep: its task file (strider.yaml) adds them. -->
<robot name="strider">
  <link name="world"/>
  <link name="base_x">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1e-05" iyy="1e-05" izz="1e-05" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <link name="base_z">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1e-05" iyy="1e-05" izz="1e-05" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="8.0"/>
      <inertia ixx="0.03" iyy="0.45" izz="0.45" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual><geometry><box size="0.9 0.14 0.1"/></geometry></visual>
    <collision><geometry><box size="0.9 0.14 0.1"/></geometry></collision>
  </link>
  <joint name="rootx" type="prismatic">
    <parent link="world"/>
    <child link="base_x"/>
    <origin xyz="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1000" upper="1000" effort="100" velocity="50"/>
  </joint>
  <joint name="rootz" type="prismatic">
    <parent link="base_x"/>
    <child link="base_z"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="2" effort="100" velocity="50"/>
  </joint>
  <joint name="rooty" type="continuous">
    <parent link="base_z"/>
    <child link="torso"/>
    <origin xyz="0 0 0.72"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="back_thigh">
    <inertial>
      <origin xyz="0 0 -0.15"/>
      <mass value="1.5"/>
      <inertia ixx="0.01185" iyy="0.01185" izz="0.0012" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.15"/>
      <geometry><cylinder radius="0.04" length="0.3"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.15"/>
      <geometry><cylinder radius="0.04" length="0.3"/></geometry>
    </collision>
  </link>
  <link name="back_shin">
    <inertial>
      <origin xyz="0 0 -0.15"/>
      <mass value="1.0"/>
      <inertia ixx="0.0078062" iyy="0.0078062" izz="0.0006125" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.15"/>
      <geometry><cylinder radius="0.035" length="0.3"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.15"/>
      <geometry><cylinder radius="0.035" length="0.3"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.3"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
  </link>
  <joint name="back_hip" type="revolute">
    <parent link="torso"/>
    <child link="back_thigh"/>
    <origin xyz="-0.4 -0.12 -0.05"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="0.8" effort="100" velocity="50"/>
    <dynamics damping="0.5"/>
  </joint>
  <joint name="back_knee" type="revolute">
    <parent link="back_thigh"/>
    <child link="back_shin"/>
    <origin xyz="0 0 -0.3"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.0" effort="100" velocity="50"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="front_thigh">
    <inertial>
      <origin xyz="0 0 -0.15"/>
      <mass value="1.5"/>
      <inertia ixx="0.01185" iyy="0.01185" izz="0.0012" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.15"/>
      <geometry><cylinder radius="0.04" length="0.3"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.15"/>
      <geometry><cylinder radius="0.04" length="0.3"/></geometry>
    </collision>
  </link>
  <link name="front_shin">
    <inertial>
      <origin xyz="0 0 -0.15"/>
      <mass value="1.0"/>
      <inertia ixx="0.0078062" iyy="0.0078062" izz="0.0006125" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.15"/>
      <geometry><cylinder radius="0.035" length="0.3"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.15"/>
      <geometry><cylinder radius="0.035" length="0.3"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.3"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
  </link>
  <joint name="front_hip" type="revolute">
    <parent link="torso"/>
    <child link="front_thigh"/>
    <origin xyz="0.4 0.12 -0.05"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="0.8" effort="100" velocity="50"/>
    <dynamics damping="0.5"/>
  </joint>
  <joint name="front_knee" type="revolute">
    <parent link="front_thigh"/>
    <child link="front_shin"/>
    <origin xyz="0 0 -0.3"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.0" effort="100" velocity="50"/>
    <dynamics damping="0.5"/>
  </joint>
</robot>

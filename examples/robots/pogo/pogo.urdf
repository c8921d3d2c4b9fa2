<?xml version="1.0"?>
<!-- pogo: a planar one-legged hopper, an example robot of treward (docs/robots.md).
     Written for treward; primitive geoms only (no meshes). A squat block torso on one leg
     (hip, knee and ankle: thigh, shin and a flat foot), moving in the x-z plane: the planar base
     is three virtual joints from the world (rootx, rootz: prismatic; rooty: continuous).
     rootz is the torso's height above its start (0.89 m). The URDF has no actuators, floor or
     timestep: its task file (pogo.yaml) adds them. -->
<robot name="pogo">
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
  <!-- torso: a 0.22 x 0.16 x 0.30 m block of 5 kg, the hip at its bottom -->
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="5.0"/>
      <inertia ixx="0.048" iyy="0.0577" izz="0.0308" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual><geometry><box size="0.22 0.16 0.3"/></geometry></visual>
    <collision><geometry><box size="0.22 0.16 0.3"/></geometry></collision>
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
    <origin xyz="0 0 0.89"/>
    <axis xyz="0 1 0"/>
  </joint>
  <!-- thigh: 0.32 m, 1.6 kg -->
  <link name="thigh">
    <inertial>
      <origin xyz="0 0 -0.16"/>
      <mass value="1.6"/>
      <inertia ixx="0.01446" iyy="0.01446" izz="0.00162" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.16"/>
      <geometry><cylinder radius="0.045" length="0.32"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.16"/>
      <geometry><cylinder radius="0.045" length="0.32"/></geometry>
    </collision>
  </link>
  <joint name="hip" type="revolute">
    <parent link="torso"/>
    <child link="thigh"/>
    <origin xyz="0 0 -0.15"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="0.5" effort="100" velocity="50"/>
    <dynamics damping="0.5"/>
  </joint>
  <!-- shin: 0.36 m, 1.0 kg -->
  <link name="shin">
    <inertial>
      <origin xyz="0 0 -0.18"/>
      <mass value="1.0"/>
      <inertia ixx="0.01118" iyy="0.01118" izz="0.0008" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.18"/>
      <geometry><cylinder radius="0.04" length="0.36"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.18"/>
      <geometry><cylinder radius="0.04" length="0.36"/></geometry>
    </collision>
  </link>
  <joint name="knee" type="revolute">
    <parent link="thigh"/>
    <child link="shin"/>
    <origin xyz="0 0 -0.32"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="2.0" effort="100" velocity="50"/>
    <dynamics damping="0.5"/>
  </joint>
  <!-- foot: a flat 0.26 x 0.1 x 0.04 m plate of 0.6 kg, the ankle a third of it from the heel -->
  <link name="foot">
    <inertial>
      <origin xyz="0.04 0 -0.03"/>
      <mass value="0.6"/>
      <inertia ixx="0.00058" iyy="0.00346" izz="0.00388" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0.04 0 -0.03"/>
      <geometry><box size="0.26 0.1 0.04"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.04 0 -0.03"/>
      <geometry><box size="0.26 0.1 0.04"/></geometry>
    </collision>
  </link>
  <joint name="ankle" type="revolute">
    <parent link="shin"/>
    <child link="foot"/>
    <origin xyz="0 0 -0.36"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="0.8" effort="100" velocity="50"/>
    <dynamics damping="0.3"/>
  </joint>
</robot>

<?xml version="1.0"?>
<!-- bounder: a planar quadruped, an example robot of treward (docs/robots.md), laid out as a
     ROS description package. Written for treward: its collisions are primitives, its visuals
     meshes of the package (COLLADA and STL, package:// URIs), which MuJoCo leaves out. A flat 1.0 m torso on four legs (two
     at each end, one each side; hip and knee each, a ball foot), moving in the x-z plane: the
     planar base is three virtual joints from the world (rootx, rootz: prismatic; rooty:
     continuous). The front knees bend forward, the back knees backward. The URDF has no
     actuators, floor or timestep: its task file (bounder.yaml) adds them. -->
<robot name="bounder">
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
  <!-- torso: a 1.0 x 0.26 x 0.1 m slab of 9 kg -->
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="9.0"/>
      <inertia ixx="0.0582" iyy="0.7575" izz="0.8007" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual><geometry><mesh filename="package://bounder_description/meshes/torso.dae"/></geometry></visual>
    <collision><geometry><box size="1.0 0.26 0.1"/></geometry></collision>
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
    <origin xyz="0 0 0.56"/>
    <axis xyz="0 1 0"/>
  </joint>
  <!-- front left leg: thigh and shin of 0.24 m, a ball foot -->
  <link name="front_left_thigh">
    <inertial>
      <origin xyz="0 0 -0.12"/>
      <mass value="0.8"/>
      <inertia ixx="0.004085" iyy="0.004085" izz="0.000490" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.12"/>
      <geometry><mesh filename="package://bounder_description/meshes/thigh.stl"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.12"/>
      <geometry><cylinder radius="0.035" length="0.24"/></geometry>
    </collision>
  </link>
  <joint name="front_left_hip" type="revolute">
    <parent link="torso"/>
    <child link="front_left_thigh"/>
    <origin xyz="0.42 0.17 -0.05"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.0" effort="100" velocity="50"/>
    <dynamics damping="0.4"/>
  </joint>
  <link name="front_left_shin">
    <inertial>
      <origin xyz="0 0 -0.12"/>
      <mass value="0.5"/>
      <inertia ixx="0.002512" iyy="0.002512" izz="0.000225" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.12"/>
      <geometry><mesh filename="package://bounder_description/meshes/shin.stl"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.12"/>
      <geometry><cylinder radius="0.03" length="0.24"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.24"/>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
  </link>
  <joint name="front_left_knee" type="revolute">
    <parent link="front_left_thigh"/>
    <child link="front_left_shin"/>
    <origin xyz="0 0 -0.24"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="0.2" effort="100" velocity="50"/>
    <dynamics damping="0.4"/>
  </joint>
  <!-- front right leg: thigh and shin of 0.24 m, a ball foot -->
  <link name="front_right_thigh">
    <inertial>
      <origin xyz="0 0 -0.12"/>
      <mass value="0.8"/>
      <inertia ixx="0.004085" iyy="0.004085" izz="0.000490" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.12"/>
      <geometry><mesh filename="package://bounder_description/meshes/thigh.stl"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.12"/>
      <geometry><cylinder radius="0.035" length="0.24"/></geometry>
    </collision>
  </link>
  <joint name="front_right_hip" type="revolute">
    <parent link="torso"/>
    <child link="front_right_thigh"/>
    <origin xyz="0.42 -0.17 -0.05"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.0" effort="100" velocity="50"/>
    <dynamics damping="0.4"/>
  </joint>
  <link name="front_right_shin">
    <inertial>
      <origin xyz="0 0 -0.12"/>
      <mass value="0.5"/>
      <inertia ixx="0.002512" iyy="0.002512" izz="0.000225" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.12"/>
      <geometry><mesh filename="package://bounder_description/meshes/shin.stl"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.12"/>
      <geometry><cylinder radius="0.03" length="0.24"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.24"/>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
  </link>
  <joint name="front_right_knee" type="revolute">
    <parent link="front_right_thigh"/>
    <child link="front_right_shin"/>
    <origin xyz="0 0 -0.24"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="0.2" effort="100" velocity="50"/>
    <dynamics damping="0.4"/>
  </joint>
  <!-- back left leg: thigh and shin of 0.24 m, a ball foot -->
  <link name="back_left_thigh">
    <inertial>
      <origin xyz="0 0 -0.12"/>
      <mass value="0.8"/>
      <inertia ixx="0.004085" iyy="0.004085" izz="0.000490" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.12"/>
      <geometry><mesh filename="package://bounder_description/meshes/thigh.stl"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.12"/>
      <geometry><cylinder radius="0.035" length="0.24"/></geometry>
    </collision>
  </link>
  <joint name="back_left_hip" type="revolute">
    <parent link="torso"/>
    <child link="back_left_thigh"/>
    <origin xyz="-0.42 0.17 -0.05"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.0" effort="100" velocity="50"/>
    <dynamics damping="0.4"/>
  </joint>
  <link name="back_left_shin">
    <inertial>
      <origin xyz="0 0 -0.12"/>
      <mass value="0.5"/>
      <inertia ixx="0.002512" iyy="0.002512" izz="0.000225" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.12"/>
      <geometry><mesh filename="package://bounder_description/meshes/shin.stl"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.12"/>
      <geometry><cylinder radius="0.03" length="0.24"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.24"/>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
  </link>
  <joint name="back_left_knee" type="revolute">
    <parent link="back_left_thigh"/>
    <child link="back_left_shin"/>
    <origin xyz="0 0 -0.24"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.6" effort="100" velocity="50"/>
    <dynamics damping="0.4"/>
  </joint>
  <!-- back right leg: thigh and shin of 0.24 m, a ball foot -->
  <link name="back_right_thigh">
    <inertial>
      <origin xyz="0 0 -0.12"/>
      <mass value="0.8"/>
      <inertia ixx="0.004085" iyy="0.004085" izz="0.000490" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.12"/>
      <geometry><mesh filename="package://bounder_description/meshes/thigh.stl"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.12"/>
      <geometry><cylinder radius="0.035" length="0.24"/></geometry>
    </collision>
  </link>
  <joint name="back_right_hip" type="revolute">
    <parent link="torso"/>
    <child link="back_right_thigh"/>
    <origin xyz="-0.42 -0.17 -0.05"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.0" effort="100" velocity="50"/>
    <dynamics damping="0.4"/>
  </joint>
  <link name="back_right_shin">
    <inertial>
      <origin xyz="0 0 -0.12"/>
      <mass value="0.5"/>
      <inertia ixx="0.002512" iyy="0.002512" izz="0.000225" ixy="0" ixz="0" iyz="0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.12"/>
      <geometry><mesh filename="package://bounder_description/meshes/shin.stl"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.12"/>
      <geometry><cylinder radius="0.03" length="0.24"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.24"/>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
  </link>
  <joint name="back_right_knee" type="revolute">
    <parent link="back_right_thigh"/>
    <child link="back_right_shin"/>
    <origin xyz="0 0 -0.24"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1.6" effort="100" velocity="50"/>
    <dynamics damping="0.4"/>
  </joint>
</robot>

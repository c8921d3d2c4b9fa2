<!-- Run one MuJoCo task and (optionally) watch it in RViz.
     roslaunch treward sim.launch task:=hopper
     roslaunch treward sim.launch task:=ant rviz:=true rate:=0
     roslaunch treward sim.launch config:=my_robot.yaml policy:=expert/policy.bin   (your own robot)
     Publishes /state (treward/State), /joint_states (sensor_msgs/JointState, as a robot driver
     does), /tf (world -> every body) and /sim/markers. To record a robot bag:
       rosbag record /joint_states /tf   (with viz_rate:=0, so tf goes out at every step) -->
<launch>
  <arg name="task" default="half_cheetah" doc="hopper | walker2d | half_cheetah | ant"/>
  <arg name="config" default="" doc="a task file; one with a robot: section defines the robot (task unused)"/>
  <arg name="stamps" default="wall" doc="wall (ros::Time::now()) | sim (start + simulated time: faster-than-real-time recordings keep the control period)"/>
  <arg name="episode_gap" default="1.0" doc="seconds between episodes (sim stamps: a clock jump; wall: a pause), so bags split into episodes"/>
  <arg name="policy" default="" doc="policy file driving the robot (empty: action_mode)"/>
  <arg name="reload_policy" default="false" doc="policy may appear later and is reloaded when it changes (learner runs)"/>
  <arg name="action_mode" default="random" doc="random | zero, used without a policy"/>
  <arg name="rate" default="-1" doc="env steps per wall second; -1 = real time (1/dt); 0 = as fast as possible"/>
  <arg name="seed" default="0" doc="episode e is reset with seed + e"/>
  <arg name="episodes" default="0" doc="stop after this many episodes; 0 = forever"/>
  <arg name="terminate_when_unhealthy" default="true"/>
  <arg name="max_episode_steps" default="-1" doc="steps of an episode; -1 = the task file's robot.episode_steps"/>
  <arg name="state_topic" default="state" doc="where treward/State goes"/>
  <arg name="viz_rate" default="50" doc="max Hz of tf broadcasts; 0 = every step"/>
  <arg name="rviz" default="false" doc="start RViz with rviz/treward.rviz"/>

  <node pkg="treward" type="sim" name="sim" output="screen" required="true">
    <param name="task" value="$(arg task)"/>
    <param name="config" value="$(arg config)"/>
    <param name="stamps" value="$(arg stamps)"/>
    <param name="episode_gap" type="double" value="$(arg episode_gap)"/>
    <param name="policy" value="$(arg policy)"/>
    <param name="reload_policy" type="bool" value="$(arg reload_policy)"/>
    <param name="action_mode" value="$(arg action_mode)"/>
    <param name="rate" type="double" value="$(arg rate)"/>
    <param name="seed" type="int" value="$(arg seed)"/>
    <param name="episodes" type="int" value="$(arg episodes)"/>
    <param name="terminate_when_unhealthy" type="bool" value="$(arg terminate_when_unhealthy)"/>
    <param name="max_episode_steps" type="int" value="$(arg max_episode_steps)"/>
    <remap from="state" to="$(arg state_topic)"/>
    <param name="viz_rate" type="double" value="$(arg viz_rate)"/>
  </node>

  <!-- RViz is not installed by scripts/setup (large): apt-get install rviz -->
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find treward)/rviz/treward.rviz"/>
</launch>

<!-- Run one MuJoCo task and (optionally) watch it in RViz.
     roslaunch treward sim.launch task:=hopper
     roslaunch treward sim.launch task:=ant rviz:=true rate:=0
     Publishes /state (treward/State), /tf (world -> every body) and /sim/markers. -->
<launch>
  <arg name="task" default="half_cheetah" doc="hopper | walker2d | half_cheetah | ant"/>
  <arg name="policy" default="" doc="policy file driving the robot (empty: action_mode)"/>
  <arg name="reload_policy" default="false" doc="policy may appear later and is reloaded when it changes (learner runs)"/>
  <arg name="action_mode" default="random" doc="random | zero, used without a policy"/>
  <arg name="rate" default="-1" doc="env steps per wall second; -1 = real time (1/dt); 0 = as fast as possible"/>
  <arg name="seed" default="0" doc="episode e is reset with seed + e"/>
  <arg name="episodes" default="0" doc="stop after this many episodes; 0 = forever"/>
  <arg name="terminate_when_unhealthy" default="true"/>
  <arg name="viz_rate" default="50" doc="max Hz of tf broadcasts; 0 = every step"/>
  <arg name="rviz" default="false" doc="start RViz with rviz/treward.rviz"/>

  <node pkg="treward" type="sim" name="sim" output="screen" required="true">
    <param name="task" value="$(arg task)"/>
    <param name="policy" value="$(arg policy)"/>
    <param name="reload_policy" type="bool" value="$(arg reload_policy)"/>
    <param name="action_mode" value="$(arg action_mode)"/>
    <param name="rate" type="double" value="$(arg rate)"/>
    <param name="seed" type="int" value="$(arg seed)"/>
    <param name="episodes" type="int" value="$(arg episodes)"/>
    <param name="terminate_when_unhealthy" type="bool" value="$(arg terminate_when_unhealthy)"/>
    <param name="viz_rate" type="double" value="$(arg viz_rate)"/>
  </node>

  <!-- RViz is not installed by scripts/setup (large): apt-get install rviz -->
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find treward)/rviz/treward.rviz"/>
</launch>

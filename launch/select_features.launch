<!-- Feature selection from a demonstration bag:
       roslaunch treward select_features.launch bag:=/abs/path/demo.bag [task:=half_cheetah]
                                                [topic:=/half_cheetah/state] [config:=...]
     demo_replayer reads the bag (rosbag API, no real-time play) and calls select_features on
     feature_selector, which publishes the result latched on /feature_selection and keeps
     serving. Inspect with: rostopic echo -n 1 /feature_selection
     For JointState / Odometry / Float64MultiArray bags set type and the splitting args. -->
<launch>
  <arg name="bag" doc="demonstration bag (required; absolute path)"/>
  <arg name="task" default="half_cheetah" doc="task name: finds config/tasks/TASK.yaml and /TASK/state"/>
  <arg name="config" default="" doc="task config with selection: and state_names:; empty = config/tasks/TASK.yaml if it exists, else built-in defaults"/>
  <arg name="topic" default="" doc="expert topic; empty = /TASK/state or the bag's only treward/State topic"/>
  <arg name="non_expert_topic" default="" doc="empty = /TASK/non_expert_state when in the bag; none = no non-expert"/>
  <arg name="type" default="auto" doc="auto | state | float64_multi_array | joint_state | odometry"/>
  <arg name="episode_topic" default="" doc="topic whose messages start new episodes"/>
  <arg name="time_gap" default="0.5" doc="s; split episodes on larger gaps (types without an episode field)"/>
  <arg name="max_trajectories" default="0" doc="first N trajectories per topic; 0 = all"/>
  <arg name="keep_alive" default="false" doc="keep demo_replayer running after the call"/>

  <node pkg="treward" type="feature_selector" name="feature_selector" output="screen">
    <param name="config" value="$(arg config)"/>
    <param name="task" value="$(arg task)"/>
  </node>
  <node pkg="treward" type="demo_replayer" name="demo_replayer" output="screen">
    <param name="bag" value="$(arg bag)"/>
    <param name="task" value="$(arg task)"/>
    <param name="topic" value="$(arg topic)"/>
    <param name="non_expert_topic" value="$(arg non_expert_topic)"/>
    <param name="type" value="$(arg type)"/>
    <param name="episode_topic" value="$(arg episode_topic)"/>
    <param name="time_gap" type="double" value="$(arg time_gap)"/>
    <param name="max_trajectories" type="int" value="$(arg max_trajectories)"/>
    <param name="keep_alive" type="bool" value="$(arg keep_alive)"/>
  </node>
</launch>

<!-- Serve a transparent reward model on /reward.
     roslaunch treward serve_reward.launch model:=/path/reward.yaml state_topic:=/half_cheetah/state
     Then: rostopic echo /reward ; rosservice call /reward_server/amend_weights ...
     rosservice call /reward_server/save_reward_model "path: 'mine.yaml'" writes
     save_directory/mine.yaml (nothing outside save_directory is ever written). -->
<launch>
  <arg name="model" default="$(find treward)/config/examples/half_cheetah_reward.yaml"
       doc="reward model YAML (treward save format)"/>
  <arg name="state_topic" default="state" doc="treward/State topic to evaluate"/>
  <arg name="config" default="" doc="a robot of your own: its task file; /reward is then computed from its /joint_states (and tf) through joint_state_observer"/>
  <arg name="model_topic" default="reward_model" doc="latched RewardModel topic of a learner (the newest valid model by header stamp replaces the served one)"/>
  <arg name="save_directory" default="" doc="the only directory ~save_reward_model writes in (empty: $ROS_HOME/treward/models, else ~/.ros/treward/models)"/>
  <node pkg="treward" type="reward_server" name="reward_server" output="screen">
    <param name="model_file" value="$(arg model)"/>
    <param name="state_topic" value="$(arg state_topic)"/>
    <param name="model_topic" value="$(arg model_topic)"/>
    <param name="save_directory" value="$(arg save_directory)"/>
  </node>
  <node if="$(eval config != '')" pkg="treward" type="joint_state_observer" name="joint_state_observer" output="screen">
    <param name="config" value="$(arg config)"/>
    <param name="state_topic" value="$(arg state_topic)"/>
  </node>
</launch>

<!-- Example controller side: serve a reward (serve_reward.launch) and listen to it.
     roslaunch treward reward_listener.launch [model:=/path/reward.yaml] [state_topic:=/half_cheetah/state]
     The listener (examples/reward_listener.py) logs the mean per-term contributions of /reward
     every log_period seconds and every amendment of the served model (revision change). -->
<launch>
  <arg name="model" default="$(find treward)/config/examples/half_cheetah_reward.yaml"
       doc="reward model YAML served by reward_server"/>
  <arg name="state_topic" default="state" doc="treward/State topic the server evaluates"/>
  <arg name="model_topic" default="reward_model" doc="learner's RewardModel topic the server follows"/>
  <arg name="log_period" default="2.0" doc="seconds between the listener's contribution lines"/>
  <arg name="max_terms" default="8" doc="terms per contribution line (largest first)"/>
  <include file="$(find treward)/launch/serve_reward.launch">
    <arg name="model" value="$(arg model)"/>
    <arg name="state_topic" value="$(arg state_topic)"/>
    <arg name="model_topic" value="$(arg model_topic)"/>
  </include>
  <node pkg="treward" type="reward_listener.py" name="reward_listener" output="screen">
    <param name="log_period" value="$(arg log_period)"/>
    <param name="max_terms" value="$(arg max_terms)"/>
  </node>
</launch>

<!-- Learn a transparent reward from an expert bag:
       roslaunch treward learn.launch bag:=demo.bag [task:=half_cheetah] [profile:=quick]
                                      [out:=run/dir] [resume:=true] [rviz:=true]
     demo_replayer reads the bag and calls feature_selector; irl_learner waits for the latched
     feature_selection, runs max-ent IRL over SAC and publishes /reward_model after every
     iteration; reward_server serves /reward from it. The launch ends when irl_learner is done. -->
<launch>
  <arg name="bag" doc="expert demonstration bag (required; a relative path is taken from the directory roslaunch was started in)"/>
  <arg name="task" default="half_cheetah" doc="half_cheetah | hopper | walker2d | ant"/>
  <arg name="profile" default="quick" doc="quick (15 min) | paper (appendix table), or a YAML path via profile_file"/>
  <arg name="profile_file" default="$(find treward)/config/profiles/$(arg profile).yaml"/>
  <arg name="config" default="$(find treward)/config/tasks/$(arg task).yaml" doc="selection config"/>
  <arg name="out" default="$(env HOME)/.ros/treward/runs/$(arg task)_$(arg profile)" doc="run directory"/>
  <arg name="topic" default="/$(arg task)/state" doc="expert State topic in the bag"/>
  <arg name="non_expert_topic" default="/$(arg task)/non_expert_state"/>
  <arg name="resume" default="false" doc="continue the run in out after a stop"/>
  <arg name="rviz" default="false" doc="also run the sim playing the learner's policy, with RViz"/>
  <arg name="state_topic" default="state" doc="State topic reward_server evaluates"/>

  <node pkg="treward" type="feature_selector" name="feature_selector" output="screen">
    <param name="config" value="$(arg config)"/>
    <param name="task" value="$(arg task)"/>
  </node>
  <node pkg="treward" type="demo_replayer" name="demo_replayer" output="screen">
    <param name="bag" value="$(arg bag)"/>
    <param name="topic" value="$(arg topic)"/>
    <param name="non_expert_topic" value="$(arg non_expert_topic)"/>
    <param name="task" value="$(arg task)"/>
  </node>
  <node pkg="treward" type="irl_learner" name="irl_learner" output="screen" required="true">
    <param name="task" value="$(arg task)"/>
    <param name="profile" value="$(arg profile_file)"/>
    <param name="out" value="$(arg out)"/>
    <param name="resume" value="$(arg resume)"/>
    <param name="bag" value="$(arg bag)"/>  <!-- expert states for the Wasserstein progress metric -->
    <param name="topic" value="$(arg topic)"/>
  </node>
  <node pkg="treward" type="reward_server" name="reward_server" output="screen">
    <param name="state_topic" value="$(arg state_topic)"/>
    <param name="model_topic" value="reward_model"/>
    <param name="save_directory" value="$(arg out)"/>  <!-- save_reward_model writes into the run -->
  </node>
  <group if="$(arg rviz)">
    <include file="$(find treward)/launch/sim.launch">
      <arg name="task" value="$(arg task)"/>
      <arg name="policy" value="$(arg out)/policy.bin"/>
      <arg name="reload_policy" value="true"/>
      <arg name="action_mode" value="zero"/>
      <arg name="terminate_when_unhealthy" value="false"/>
      <arg name="rviz" value="true"/>
    </include>
  </group>
</launch>

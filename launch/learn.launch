<!-- Learn a transparent reward from an expert bag:
       roslaunch treward learn.launch bag:=demo.bag [task:=half_cheetah] [profile:=quick]
       roslaunch treward learn.launch bag:=my.bag config:=my_robot.yaml joint_states:=true   (your own robot, docs/robots.md)
                                      [out:=run/dir] [resume:=true | overwrite:=true]
                                      [keep_serving:=false] [rviz:=true] [mode:=gail | airl]
     demo_replayer reads the bag and calls feature_selector; irl_learner waits for the latched
     feature_selection, runs max-ent IRL over SAC and publishes /reward_model after every
     iteration; reward_server serves /reward from it.
     When IRL is done, the launch keeps serving the final reward (amend it with rosservice
     call /reward_server/amend_weights, Ctrl-C to end); keep_serving:=false ends the launch
     instead, as a Ctrl-C would (irl_learner signals roslaunch), with exit status 0 and no
     "has died" banner.
     How it ended is in out/status.yaml (roslaunch itself always exits 0), written by
     irl_learner (the learning's states by learn::runLearning, as for treward learn). A failed step (unreadable bag or failed selection: demo_replayer reports it on
     irl_learner/abort_run; feature_selector that cannot start, likewise; an IRL error; no
     selection within selection_timeout) ends the launch with the error on the console and
     state failed with the message; Ctrl-C at any stage gives state stopped. A run directory
     that is refused (used without resume/overwrite, or a resume with another profile or
     selection) is left byte-identical, status.yaml included: the refusal is the FATAL line on
     the console. scripts/demo turns all of this into its exit status. -->
<launch>
  <arg name="bag" doc="expert demonstration bag (required; a relative path is taken from the directory roslaunch was started in)"/>
  <arg name="task" default="half_cheetah" doc="half_cheetah | hopper | walker2d | ant"/>
  <arg name="profile" default="quick" doc="quick (the demo, minutes) | standard | long | paper (appendix table), or a profile YAML path (a relative one is taken from the directory roslaunch starts in)"/>
  <arg name="profile_file" default="$(arg profile)" doc="the same as profile (the older spelling for a path)"/>
  <arg name="config" default="$(find treward)/config/tasks/$(arg task).yaml" doc="task file: state names, selection, the task's IRL and SAC settings"/>
  <arg name="mode" default="irl" doc="irl (the transparent reward) | gail | airl (adversarial baselines: no RewardModel, no /reward) | ground_truth (the reference: SAC on the task reward)"/>
  <arg name="transparent" value="$(eval mode == 'irl')"/>
  <arg name="out" default="$(eval env('HOME') + '/.ros/treward/runs/' + (task if config == find('treward') + '/config/tasks/' + task + '.yaml' else config.split('/')[-1].rsplit('.', 1)[0]) + '_' + (profile_file.split('/')[-1][:-5] if profile_file.endswith('.yaml') else profile_file) + ('' if mode == 'irl' else '_' + mode))" doc="run directory (its name: the task, or the task file's stem, and the profile's name or file stem)"/>
  <arg name="topic" default="" doc="expert State topic in the bag; empty: /TASK/state, else the bag's only treward/State topic, else the robot's /joint_states (a robot of your own)"/>
  <arg name="non_expert_topic" default="" doc="empty: /TASK/non_expert_state when in the bag"/>
  <arg name="non_expert_bag" default="" doc="a robot of your own: a second bag of /joint_states and /tf with non-expert states"/>
  <arg name="resume" default="false" doc="continue the run in out after a stop"/>
  <arg name="overwrite" default="false" doc="replace a previous run's outputs in out (without resume or overwrite, a used out is refused)"/>
  <arg name="keep_serving" default="true" doc="after the last iteration keep serving /reward (true) or end the launch (false)"/>
  <arg name="max_trajectories" default="0" doc="read at most this many expert trajectories from the bag (0 = all)"/>
  <arg name="selection_timeout" default="600" doc="seconds irl_learner waits for the feature selection (0 = for ever)"/>
  <arg name="rviz" default="false" doc="also run the sim playing the learner's policy, with RViz"/>
  <arg name="state_topic" default="state" doc="State topic reward_server evaluates"/>
  <arg name="joint_states" default="false" doc="a robot of your own: serve /reward from its /joint_states (and tf), through joint_state_observer publishing state_topic"/>

  <!-- required: if a step's node fails, the launch ends (instead of waiting for ever) -->
  <node if="$(arg transparent)" pkg="treward" type="feature_selector" name="feature_selector" output="screen" required="true">
    <param name="config" value="$(arg config)"/>
    <param name="task" value="$(arg task)"/>
    <param name="abort_service" value="irl_learner/abort_run"/>  <!-- tells the learner if it cannot start -->
  </node>
  <node if="$(arg transparent)" pkg="treward" type="demo_replayer" name="demo_replayer" output="screen" required="true">
    <param name="bag" value="$(arg bag)"/>
    <param name="keep_alive" value="true"/>  <!-- stays up after a successful call; exits 1 on failure -->
    <param name="wait_timeout" value="60"/>  <!-- for the select_features service -->
    <param name="max_trajectories" value="$(arg max_trajectories)"/>
    <param name="topic" value="$(arg topic)"/>
    <param name="non_expert_topic" value="$(arg non_expert_topic)"/>
    <param name="non_expert_bag" value="$(arg non_expert_bag)"/>
    <param name="task" value="$(arg task)"/>
    <param name="config" value="$(arg config)"/>  <!-- a robot of your own: its task file -->
    <param name="abort_service" value="irl_learner/abort_run"/>  <!-- a failed step is recorded in out/status.yaml -->
  </node>
  <node pkg="treward" type="irl_learner" name="irl_learner" output="screen" required="true">
    <param name="task" value="$(arg task)"/>
    <param name="profile" value="$(arg profile_file)"/>  <!-- a name or a path: irl_learner resolves it -->
    <param name="config" value="$(arg config)"/>  <!-- the task file's irl: / sac: sections -->
    <param name="out" value="$(arg out)"/>
    <param name="resume" value="$(arg resume)"/>
    <param name="overwrite" value="$(arg overwrite)"/>
    <param name="keep_alive" value="$(arg keep_serving)"/>
    <param name="end_launch" value="true"/>  <!-- keep_serving:=false: a finished run ends the launch as Ctrl-C does -->
    <param name="selection_timeout" value="$(arg selection_timeout)"/>
    <param name="bag" value="$(arg bag)"/>  <!-- expert states for the Wasserstein progress metric -->
    <param name="non_expert_bag" value="$(arg non_expert_bag)"/>  <!-- recorded in out/demos.yaml -->
    <param name="topic" value="$(arg topic)"/>
    <param name="mode" value="$(arg mode)"/>
  </node>
  <node if="$(arg transparent)" pkg="treward" type="reward_server" name="reward_server" output="screen">
    <param name="state_topic" value="$(arg state_topic)"/>
    <param name="model_topic" value="reward_model"/>
    <param name="save_directory" value="$(arg out)"/>  <!-- ~save_reward_model writes only here -->
  </node>
  <node if="$(eval transparent and joint_states)" pkg="treward" type="joint_state_observer" name="joint_state_observer" output="screen">
    <param name="config" value="$(arg config)"/>
    <param name="state_topic" value="$(arg state_topic)"/>
  </node>
  <group if="$(arg rviz)">
    <include file="$(find treward)/launch/sim.launch">
      <arg name="task" value="$(arg task)"/>
      <arg name="config" value="$(arg config)"/>
      <arg name="policy" value="$(arg out)/policy.bin"/>
      <arg name="reload_policy" value="true"/>
      <arg name="action_mode" value="zero"/>
      <arg name="terminate_when_unhealthy" value="false"/>
      <arg name="rviz" value="true"/>
    </include>
  </group>
</launch>

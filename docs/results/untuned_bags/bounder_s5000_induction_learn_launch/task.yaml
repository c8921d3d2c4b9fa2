# bounder: a planar quadruped, an example robot of treward (docs/robots.md), its description laid
# out as a ROS package (bounder_description: urdf/, meshes/, launch/). The robot is the package's
# URDF; this task file adds what a URDF cannot say (actuators, floor, timestep), the
# control rate, the observation, the reset, a ground-truth reward (used to train the expert and
# to score the learner; a real robot's task file may leave it out) and how its bags map onto it.
# Every key of robot: is described in config/task_template.yaml.

robot:
  name: bounder
  model: param:/robot_description  # the package's URDF (relative to this file); on a robot whose
                               # launch loads it: param:/robot_description
  urdf:
    timestep: 0.008
    joint_armature: 0.05
    actuators:                 # a URDF declares no actuators: the driven joints, motors here
      - {joint: front_left_hip, gear: 45}
      - {joint: front_left_knee, gear: 35}
      - {joint: front_right_hip, gear: 45}
      - {joint: front_right_knee, gear: 35}
      - {joint: back_left_hip, gear: 45}
      - {joint: back_left_knee, gear: 35}
      - {joint: back_right_hip, gear: 45}
      - {joint: back_right_knee, gear: 35}
  control_rate: 25             # Hz; 0.008 s x 5 substeps
  episode_steps: 1000          # 40 s
  observation:
    exclude: [rootx]           # every joint but the x position (the reward must not depend on it)
  reset: {noise: 0.1, velocity_noise: normal}
  ground_truth:                # forward speed, a small pitch penalty, a control cost; no health
    forward: {joint: rootx}    # rule (a bounder on its back goes on, as HalfCheetah)
    ctrl_cost_weight: 0.05
    terms:
      - {monomial: "rooty^2", weight: -0.25}
  bag:                         # a bag of the robot's own topics (rosbag record /joint_states /tf)
    joint_states: /joint_states
    base_frames: {parent: world, child: torso}   # the base's pose: tf from world to torso

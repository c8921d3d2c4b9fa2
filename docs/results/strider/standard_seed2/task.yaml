# strider: treward's example of a robot of your own (docs/robots.md). The robot is the URDF
# beside this file; this task file adds what a URDF cannot say (actuators, floor, timestep), the
# control rate, the observation, the reset, a ground-truth reward (used to train the expert and
# to score the learner; a real robot's task file may leave it out) and how its bags map onto it.
# Every key of robot: is described in config/task_template.yaml.

robot:
  name: strider
  model: strider.urdf          # beside this file (or package://<pkg>/urdf/x.urdf, or an absolute path)
  urdf:
    timestep: 0.01
    joint_armature: 0.05
    actuators:                 # a URDF declares no actuators: the driven joints, motors here
      - {joint: back_hip, gear: 60}
      - {joint: back_knee, gear: 40}
      - {joint: front_hip, gear: 60}
      - {joint: front_knee, gear: 40}
  control_rate: 20             # Hz; 0.01 s x 5 substeps
  episode_steps: 1000
  observation:
    exclude: [rootx]           # every joint but the x position (the reward must not depend on it)
  reset: {noise: 0.1, velocity_noise: normal}
  ground_truth:                # forward speed, a pitch penalty, a control cost; no health rule
    forward: {joint: rootx}
    ctrl_cost_weight: 0.1
    terms:
      - {monomial: "rooty^2", weight: -0.5}
  bag:                         # a bag of the robot's own topics (rosbag record /joint_states /tf)
    joint_states: /joint_states
    base_frames: {parent: world, child: torso}   # the base's pose: tf from world to torso

# 13 observation dimensions -> 559 candidate monomials of degree 1..3
selection:
  num_features: 12
  box:
    symmetric: false         # the box centred on the states' midrange, as HalfCheetah's (with the
                             # symmetric box the selection picks only knee terms, no forward
                             # velocity, and the learner stands still: docs/RESULTS.md)

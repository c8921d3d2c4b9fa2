# pogo: a planar one-legged hopper, an example robot of treward (docs/robots.md). The robot is the
# URDF beside this file; this task file adds what a URDF cannot say (actuators, floor, timestep),
# the control rate, the observation, the reset, when an episode ends, a ground-truth reward (used
# to train the expert and to score the learner; a real robot's task file may leave it out) and
# how its bags map onto it. Every key of robot: is described in config/task_template.yaml.

robot:
  name: pogo
  model: pogo.urdf             # beside this file
  urdf:
    timestep: 0.005
    joint_armature: 0.1 
    actuators:                 # a URDF declares no actuators: the driven joints, motors here
      - {joint: hip, gear: 80}
      - {joint: knee, gear: 80}
      - {joint: ankle, gear: 30}
  control_rate: 40             # Hz; 0.005 s x 5 substeps
  episode_steps: 1000          # 25 s
  observation:
    exclude: [rootx]           # every joint but the x position (the reward must not depend on it)
  health:                      # fallen: the torso 0.3 m below its start, or pitched by 0.5 rad
    terminate: true            # (a fallen hopper cannot get up); every value finite
    finite: true
    bounds:
      - {entries: [rootz], low: -0.3}
      - {entries: [rooty], low: -0.5, high: 0.5}
  reset: {noise: 5.0e-3, velocity_noise: uniform}
  ground_truth:                # forward speed + 1 per healthy step - a small control cost
    forward: {joint: rootx}
    healthy_reward: 1.0
    ctrl_cost_weight: 1.0e-3
  bag:                         # a bag of the robot's own topics (rosbag record /joint_states /tf)
    joint_states: /joint_states
    base_frames: {parent: world, child: torso}   # the base's pose: tf from world to torso

# ANYmal C, a published quadruped: ANYbotics' anymal_c_simple_description (BSD-3-Clause; not
# shipped with treward: put the package on ROS_PACKAGE_PATH). Its URDF as published: 12 revolute
# joints, 65 fixed links, primitive collisions, COLLADA visuals, no joint to the world. This task
# file is all it takes for treward (docs/robots.md, "A published robot: ANYmal C"); there is no
# expert for it, so no learning result.
robot:
  name: anymal_c
  model: package://anymal_c_simple_description/urdf/anymal.urdf
  urdf:
    base: floating             # a legged robot: the base link floats (a free joint named base)
    base_height: 0.62          # the base link's start height (m): its feet just touch the floor
    timestep: 0.004
    joint_armature: 0.01
    actuators:                 # the 12 drives, torque motors up to the URDF's effort limit of 80 N m
      - {joint: LF_HAA, gear: 80}
      - {joint: LF_HFE, gear: 80}
      - {joint: LF_KFE, gear: 80}
      - {joint: RF_HAA, gear: 80}
      - {joint: RF_HFE, gear: 80}
      - {joint: RF_KFE, gear: 80}
      - {joint: LH_HAA, gear: 80}
      - {joint: LH_HFE, gear: 80}
      - {joint: LH_KFE, gear: 80}
      - {joint: RH_HAA, gear: 80}
      - {joint: RH_HFE, gear: 80}
      - {joint: RH_KFE, gear: 80}
  control_rate: 50             # Hz; 0.004 s x 5 substeps
  episode_steps: 500
  health:                      # fallen: the base below 0.25 m
    bounds:
      - {entries: [base_z], low: 0.25}
  reset: {noise: 0.05}
  ground_truth:                # forward speed + 1 per healthy step - a small control cost
    forward: {body: base}
    healthy_reward: 1.0
    ctrl_cost_weight: 0.001
  bag:                         # its drivers' topics: /joint_states, the base from tf
    joint_states: /joint_states
    base_frames: {parent: world, child: base}

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 1.305*foot_joint + 0.03572*rootz_vel - 73.18*foot_joint*rootz_vel + 228.5*rootz + 2.788*rootz*foot_joint + 0.1752*rootz*rootz_vel - 139*rootz*foot_joint*rootz_vel + 235.6*rootx_vel + 383.9*rootz*rootx_vel + 4.979*foot_joint*rootx_vel + 9.46*rootz*foot_joint*rootx_vel + 111.6*rootz^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
  high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
terms:
  - expr: foot_joint
    weight: 1.3053743458371361
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 0.035716753437073007
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -73.179291336540643
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 228.51131923677423
    index: [0]
    power: [1]
  - expr: rootz*foot_joint
    weight: 2.7879721924925169
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootz_vel
    weight: 0.17523795294071301
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -138.95581094648099
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootx_vel
    weight: 235.55670075787623
    index: [5]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 383.92215890529758
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 4.9786750676622278
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 9.4601728096316773
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 111.6485595737925
    index: [0]
    power: [2]

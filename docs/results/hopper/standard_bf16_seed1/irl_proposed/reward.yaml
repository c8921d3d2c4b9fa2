# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 0.7977*foot_joint + 0.1226*rootz_vel - 91.59*foot_joint*rootz_vel + 229.6*rootz + 1.782*rootz*foot_joint + 0.3061*rootz*rootz_vel - 175.1*rootz*foot_joint*rootz_vel + 266.5*rootx_vel + 438.2*rootz*rootx_vel + 6.558*foot_joint*rootx_vel + 11.59*rootz*foot_joint*rootx_vel + 123.2*rootz^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
  high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
terms:
  - expr: foot_joint
    weight: 0.79770913455027459
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 0.12257981663583739
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -91.59154874289591
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 229.61525761592034
    index: [0]
    power: [1]
  - expr: rootz*foot_joint
    weight: 1.7819051548612235
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootz_vel
    weight: 0.30609503574211139
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -175.12584965062132
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootx_vel
    weight: 266.54857755988343
    index: [5]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 438.23072698740964
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 6.5578609094585349
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 11.592830414413413
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 123.19702165042084
    index: [0]
    power: [2]

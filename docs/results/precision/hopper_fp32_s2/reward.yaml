# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 3.223*foot_joint + 1.092*rootz_vel - 124.7*foot_joint*rootz_vel + 582.6*rootz + 5.707*rootz*foot_joint + 1.819*rootz*rootz_vel - 242.4*rootz*foot_joint*rootz_vel + 338.1*rootx_vel + 558.7*rootz*rootx_vel + 11*foot_joint*rootx_vel + 18.85*rootz*foot_joint*rootx_vel + 290.2*rootz^2 - 400.1*thigh_joint*rootx_vel + 724.4*rootz*rootx_vel^2 - 644.1*rootz^2*thigh_joint - 15.65*rooty + 94.88*leg_joint - 723.5*rootz*thigh_joint*rootx_vel - 311.3*rootz*thigh_joint + 342.9*rootx_vel*rootz_vel^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
  high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
terms:
  - expr: foot_joint
    weight: 3.222677588338426
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 1.0921421398075051
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -124.74813260660245
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 582.55767904602237
    index: [0]
    power: [1]
  - expr: rootz*foot_joint
    weight: 5.7067766081056313
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootz_vel
    weight: 1.819121207882165
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -242.39635360240473
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootx_vel
    weight: 338.11127168397741
    index: [5]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 558.72164812671872
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 11.003133009756075
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 18.854153039122576
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 290.22844557497746
    index: [0]
    power: [2]
  - expr: thigh_joint*rootx_vel
    weight: -400.13045649181004
    index: [2, 5]
    power: [1, 1]
  - expr: rootz*rootx_vel^2
    weight: 724.35096332467731
    index: [0, 5]
    power: [1, 2]
  - expr: rootz^2*thigh_joint
    weight: -644.09170123156503
    index: [0, 2]
    power: [2, 1]
  - expr: rooty
    weight: -15.65072671562603
    index: [1]
    power: [1]
  - expr: leg_joint
    weight: 94.882779573996032
    index: [3]
    power: [1]
  - expr: rootz*thigh_joint*rootx_vel
    weight: -723.47383833270715
    index: [0, 2, 5]
    power: [1, 1, 1]
  - expr: rootz*thigh_joint
    weight: -311.28972492602463
    index: [0, 2]
    power: [1, 1]
  - expr: rootx_vel*rootz_vel^2
    weight: 342.87462971513338
    index: [5, 6]
    power: [1, 2]

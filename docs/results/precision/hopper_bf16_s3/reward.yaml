# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 2.825*foot_joint + 1.236*rootz_vel - 112.6*foot_joint*rootz_vel + 532.5*rootz + 4.889*rootz*foot_joint + 2.05*rootz*rootz_vel - 218.2*rootz*foot_joint*rootz_vel + 302.3*rootx_vel + 501.2*rootz*rootx_vel + 10.39*foot_joint*rootx_vel + 17.33*rootz*foot_joint*rootx_vel + 267.3*rootz^2 + 474.2*rootz^2*rootx_vel - 279.7*thigh_joint*rootx_vel + 128*foot_joint^2*rootx_vel - 643.7*rootz*thigh_joint*rootx_vel + 396.4*rootz*rootx_vel^2 - 401.2*rootz^2*thigh_joint + 66.8*rootz*rootz_vel^2 - 2.923*rooty*foot_joint*rootz_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
  high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
terms:
  - expr: foot_joint
    weight: 2.8246213547703394
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 1.2355943425218738
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -112.57042399793362
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 532.49885007638875
    index: [0]
    power: [1]
  - expr: rootz*foot_joint
    weight: 4.8891478283675056
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootz_vel
    weight: 2.0496612480778906
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -218.22654018458198
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootx_vel
    weight: 302.33325710578555
    index: [5]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 501.20188226181227
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 10.38894271186463
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 17.331390238421051
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 267.28908726742753
    index: [0]
    power: [2]
  - expr: rootz^2*rootx_vel
    weight: 474.1898911434493
    index: [0, 5]
    power: [2, 1]
  - expr: thigh_joint*rootx_vel
    weight: -279.72041115041083
    index: [2, 5]
    power: [1, 1]
  - expr: foot_joint^2*rootx_vel
    weight: 128.00930475154172
    index: [4, 5]
    power: [2, 1]
  - expr: rootz*thigh_joint*rootx_vel
    weight: -643.66646818146819
    index: [0, 2, 5]
    power: [1, 1, 1]
  - expr: rootz*rootx_vel^2
    weight: 396.43033705102289
    index: [0, 5]
    power: [1, 2]
  - expr: rootz^2*thigh_joint
    weight: -401.1857485976949
    index: [0, 2]
    power: [2, 1]
  - expr: rootz*rootz_vel^2
    weight: 66.803417383567947
    index: [0, 6]
    power: [1, 2]
  - expr: rooty*foot_joint*rootz_vel
    weight: -2.9233186080453506
    index: [1, 4, 6]
    power: [1, 1, 1]

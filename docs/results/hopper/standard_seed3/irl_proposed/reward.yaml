# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 3.261*foot_joint + 0.7495*rootz_vel - 107.9*foot_joint*rootz_vel + 458.8*rootz + 5.694*rootz*foot_joint + 1.328*rootz*rootz_vel - 209.7*rootz*foot_joint*rootz_vel + 282.2*rootx_vel + 465.8*rootz*rootx_vel + 8.682*foot_joint*rootx_vel + 15.08*rootz*foot_joint*rootx_vel + 228.9*rootz^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
  high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
terms:
  - expr: foot_joint
    weight: 3.2606596321872257
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 0.74948232305703033
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -107.92705286123359
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 458.8030419895137
    index: [0]
    power: [1]
  - expr: rootz*foot_joint
    weight: 5.6935593580145634
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootz_vel
    weight: 1.3281275660736642
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -209.65778562749088
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootx_vel
    weight: 282.2242652853206
    index: [5]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 465.83196460092773
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 8.68152632710391
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 15.080971105061629
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 228.93084549545708
    index: [0]
    power: [2]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 1.647*foot_joint + 0.1585*rootz_vel - 102.2*foot_joint*rootz_vel + 272*rootz + 3.231*rootz*foot_joint + 0.3933*rootz*rootz_vel - 196.6*rootz*foot_joint*rootz_vel + 276.1*rootx_vel + 452.8*rootz*rootx_vel + 8.098*foot_joint*rootx_vel + 14.14*rootz*foot_joint*rootx_vel + 144*rootz^2 + 97.5*rootz_vel*leg_joint_vel*foot_joint_vel + 617.8*rootz*rootx_vel^2 - 318.4*thigh_joint*rootx_vel + 68.18*rooty^2 - 286.2*rooty^2*thigh_joint + 88.23*rootx_vel*foot_joint_vel^2 + 79.05*foot_joint^2*rootx_vel + 45.62*rootz_vel^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
  high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
terms:
  - expr: foot_joint
    weight: 1.6472186741222528
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 0.15845657756722742
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -102.19218799414111
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 271.98849350889952
    index: [0]
    power: [1]
  - expr: rootz*foot_joint
    weight: 3.2306378643808102
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootz_vel
    weight: 0.39325370498127021
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -196.5550734175452
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootx_vel
    weight: 276.08478320483346
    index: [5]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 452.77951969169686
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 8.0981488162672708
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 14.138458949469429
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 143.953527031362
    index: [0]
    power: [2]
  - expr: rootz_vel*leg_joint_vel*foot_joint_vel
    weight: 97.503532490449274
    index: [6, 9, 10]
    power: [1, 1, 1]
  - expr: rootz*rootx_vel^2
    weight: 617.83904774195128
    index: [0, 5]
    power: [1, 2]
  - expr: thigh_joint*rootx_vel
    weight: -318.39776086749453
    index: [2, 5]
    power: [1, 1]
  - expr: rooty^2
    weight: 68.178431191422064
    index: [1]
    power: [2]
  - expr: rooty^2*thigh_joint
    weight: -286.15752983944287
    index: [1, 2]
    power: [2, 1]
  - expr: rootx_vel*foot_joint_vel^2
    weight: 88.234850051578803
    index: [5, 10]
    power: [1, 2]
  - expr: foot_joint^2*rootx_vel
    weight: 79.053850257502646
    index: [4, 5]
    power: [2, 1]
  - expr: rootz_vel^2
    weight: 45.623876271268081
    index: [6]
    power: [2]

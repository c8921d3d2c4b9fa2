# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 0.8722*foot_joint + 0.09263*rootz_vel - 79.02*foot_joint*rootz_vel + 265.3*rootz + 1.719*rootz*foot_joint + 0.2803*rootz*rootz_vel - 148.5*rootz*foot_joint*rootz_vel + 265.6*rootx_vel + 432.7*rootz*rootx_vel + 6.83*foot_joint*rootx_vel + 11.93*rootz*foot_joint*rootx_vel + 128*rootz^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
  high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
terms:
  - expr: foot_joint
    weight: 0.87219324551284527
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 0.092627065355413388
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -79.0208874279854
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 265.27597852761761
    index: [0]
    power: [1]
  - expr: rootz*foot_joint
    weight: 1.7189731725196078
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootz_vel
    weight: 0.28029691481300617
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -148.53711210027828
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootx_vel
    weight: 265.59870648895901
    index: [5]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 432.66498070019298
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 6.8297715388351445
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 11.928041511707923
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 128.02242414020938
    index: [0]
    power: [2]

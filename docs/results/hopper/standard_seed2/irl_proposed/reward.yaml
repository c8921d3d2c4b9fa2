# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: -0.04404*foot_joint + 0.2012*rootz_vel - 96.82*foot_joint*rootz_vel + 313.7*rootz + 0.2293*rootz*foot_joint + 0.4461*rootz*rootz_vel - 186.2*rootz*foot_joint*rootz_vel + 294.8*rootx_vel + 482.9*rootz*rootx_vel + 5.921*foot_joint*rootx_vel + 10.18*rootz*foot_joint*rootx_vel + 158.9*rootz^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
  high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
terms:
  - expr: foot_joint
    weight: -0.044043738206172585
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 0.20119868600039198
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -96.815951249969601
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 313.71694372497518
    index: [0]
    power: [1]
  - expr: rootz*foot_joint
    weight: 0.22928912637980628
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootz_vel
    weight: 0.44612870244441172
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -186.18205052368089
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootx_vel
    weight: 294.80405256869261
    index: [5]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 482.89829463332643
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 5.9211909294595237
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 10.175155074587041
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 158.85840484739626
    index: [0]
    power: [2]

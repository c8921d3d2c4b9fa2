# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 431.1*rootz + 7.287*rooty - 196.1*thigh_joint - 29.79*leg_joint + 4.587*foot_joint + 307.9*rootx_vel + 0.6802*rootz_vel + 0.422*rooty_vel - 0.7801*thigh_joint_vel + 0.5132*leg_joint_vel + 0.4121*foot_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
  high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
terms:
  - expr: rootz
    weight: 431.12142556321282
    index: [0]
    power: [1]
  - expr: rooty
    weight: 7.286834172854384
    index: [1]
    power: [1]
  - expr: thigh_joint
    weight: -196.13376943301424
    index: [2]
    power: [1]
  - expr: leg_joint
    weight: -29.793040740049662
    index: [3]
    power: [1]
  - expr: foot_joint
    weight: 4.5869767066810603
    index: [4]
    power: [1]
  - expr: rootx_vel
    weight: 307.85857325102501
    index: [5]
    power: [1]
  - expr: rootz_vel
    weight: 0.68022077720217544
    index: [6]
    power: [1]
  - expr: rooty_vel
    weight: 0.42202262218680403
    index: [7]
    power: [1]
  - expr: thigh_joint_vel
    weight: -0.78006969031957751
    index: [8]
    power: [1]
  - expr: leg_joint_vel
    weight: 0.51320290177763439
    index: [9]
    power: [1]
  - expr: foot_joint_vel
    weight: 0.41210220324963109
    index: [10]
    power: [1]

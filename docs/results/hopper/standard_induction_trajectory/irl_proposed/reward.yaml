# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 0.04974*foot_joint + 0.1415*rootz_vel - 81.51*foot_joint*rootz_vel + 307*rootz - 0.03717*rootz*foot_joint + 0.3145*rootz*rootz_vel - 154.5*rootz*foot_joint*rootz_vel + 272*rootx_vel + 440.3*rootz*rootx_vel + 4.459*foot_joint*rootx_vel + 7.464*rootz*foot_joint*rootx_vel + 146.9*rootz^2 + 204.7*thigh_joint^2 + 403*thigh_joint^2*rootx_vel + 284.8*leg_joint^3 - 124.1*leg_joint^2*foot_joint + 78.97*leg_joint*foot_joint - 474.7*thigh_joint*rootx_vel^2 + 178.8*leg_joint*foot_joint*rootx_vel + 372.2*rootz*thigh_joint^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
  high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
terms:
  - expr: foot_joint
    weight: 0.049739504210624827
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 0.14145472927562333
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -81.512361541162846
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 306.99148426183473
    index: [0]
    power: [1]
  - expr: rootz*foot_joint
    weight: -0.037173039945398917
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootz_vel
    weight: 0.31450230674954011
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -154.54231647874548
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootx_vel
    weight: 271.9635704466325
    index: [5]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 440.33939304128461
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 4.458613454959468
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 7.4642577244304604
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 146.94641029650975
    index: [0]
    power: [2]
  - expr: thigh_joint^2
    weight: 204.69863587559115
    index: [2]
    power: [2]
  - expr: thigh_joint^2*rootx_vel
    weight: 403.02151251064566
    index: [2, 5]
    power: [2, 1]
  - expr: leg_joint^3
    weight: 284.76670623995199
    index: [3]
    power: [3]
  - expr: leg_joint^2*foot_joint
    weight: -124.10711674768071
    index: [3, 4]
    power: [2, 1]
  - expr: leg_joint*foot_joint
    weight: 78.972213897350159
    index: [3, 4]
    power: [1, 1]
  - expr: thigh_joint*rootx_vel^2
    weight: -474.65937747530478
    index: [2, 5]
    power: [1, 2]
  - expr: leg_joint*foot_joint*rootx_vel
    weight: 178.77650837397061
    index: [3, 4, 5]
    power: [1, 1, 1]
  - expr: rootz*thigh_joint^2
    weight: 372.15602789431193
    index: [0, 2]
    power: [1, 2]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 3.326*foot_joint + 1.341*rootz_vel - 120.8*foot_joint*rootz_vel + 634*rootz + 5.732*rootz*foot_joint + 2.216*rootz*rootz_vel - 237.1*rootz*foot_joint*rootz_vel + 310.1*rootx_vel + 514.6*rootz*rootx_vel + 9.578*foot_joint*rootx_vel + 16.35*rootz*foot_joint*rootx_vel + 314.7*rootz^2 - 417.5*rootz*thigh_joint - 342.7*thigh_joint*rootx_vel + 416.8*rootz^2*rootx_vel + 484.9*rootz*rootx_vel^2 + 111.5*rootx_vel*leg_joint_vel^2 + 62.19*rooty^2 - 243.8*rooty^2*thigh_joint - 483.9*rootz*thigh_joint*rootx_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
  high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
terms:
  - expr: foot_joint
    weight: 3.3264206202681139
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 1.3405240390174988
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -120.77224201074011
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 633.99785391403145
    index: [0]
    power: [1]
  - expr: rootz*foot_joint
    weight: 5.7317705407394843
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootz_vel
    weight: 2.2160490517030675
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -237.06668565513269
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootx_vel
    weight: 310.07332981109721
    index: [5]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 514.63311145671116
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 9.577614694194601
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 16.354082893485735
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 314.65167635132423
    index: [0]
    power: [2]
  - expr: rootz*thigh_joint
    weight: -417.5114676078428
    index: [0, 2]
    power: [1, 1]
  - expr: thigh_joint*rootx_vel
    weight: -342.68716731229313
    index: [2, 5]
    power: [1, 1]
  - expr: rootz^2*rootx_vel
    weight: 416.83788195172139
    index: [0, 5]
    power: [2, 1]
  - expr: rootz*rootx_vel^2
    weight: 484.85017136513392
    index: [0, 5]
    power: [1, 2]
  - expr: rootx_vel*leg_joint_vel^2
    weight: 111.45904506180567
    index: [5, 9]
    power: [1, 2]
  - expr: rooty^2
    weight: 62.186954463031256
    index: [1]
    power: [2]
  - expr: rooty^2*thigh_joint
    weight: -243.83140672201139
    index: [1, 2]
    power: [2, 1]
  - expr: rootz*thigh_joint*rootx_vel
    weight: -483.94873517199215
    index: [0, 2, 5]
    power: [1, 1, 1]

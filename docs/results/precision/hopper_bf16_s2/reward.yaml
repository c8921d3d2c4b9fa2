# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 2.816*foot_joint + 0.7991*rootz_vel - 105.3*foot_joint*rootz_vel + 472.2*rootz + 5.403*rootz*foot_joint + 1.4*rootz*rootz_vel - 205.7*rootz*foot_joint*rootz_vel + 284.3*rootx_vel + 471.1*rootz*rootx_vel + 8.879*foot_joint*rootx_vel + 16.15*rootz*foot_joint*rootx_vel + 237.5*rootz^2 - 361.5*thigh_joint*rootx_vel - 406.8*rootz*thigh_joint - 771.5*rootz*thigh_joint*rootx_vel + 179.4*thigh_joint^2 + 349*rootx_vel*rootz_vel^2 - 208.5*foot_joint*rootx_vel*rootz_vel + 91.08*foot_joint^2*rootx_vel + 72.38*rootx_vel*foot_joint_vel^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
  high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
terms:
  - expr: foot_joint
    weight: 2.815541970993924
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 0.7990707426834821
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -105.34938840978792
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 472.20338993819752
    index: [0]
    power: [1]
  - expr: rootz*foot_joint
    weight: 5.4033823499067948
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootz_vel
    weight: 1.3995751017500948
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -205.70824044834023
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootx_vel
    weight: 284.30955884429989
    index: [5]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 471.10983105200205
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 8.8790510654049921
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 16.151218483789727
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 237.45714638543123
    index: [0]
    power: [2]
  - expr: thigh_joint*rootx_vel
    weight: -361.46065530580495
    index: [2, 5]
    power: [1, 1]
  - expr: rootz*thigh_joint
    weight: -406.81512932571655
    index: [0, 2]
    power: [1, 1]
  - expr: rootz*thigh_joint*rootx_vel
    weight: -771.47661316556946
    index: [0, 2, 5]
    power: [1, 1, 1]
  - expr: thigh_joint^2
    weight: 179.43621797330653
    index: [2]
    power: [2]
  - expr: rootx_vel*rootz_vel^2
    weight: 349.02738757597353
    index: [5, 6]
    power: [1, 2]
  - expr: foot_joint*rootx_vel*rootz_vel
    weight: -208.4923645593727
    index: [4, 5, 6]
    power: [1, 1, 1]
  - expr: foot_joint^2*rootx_vel
    weight: 91.075412782669574
    index: [4, 5]
    power: [2, 1]
  - expr: rootx_vel*foot_joint_vel^2
    weight: 72.375478233780967
    index: [5, 10]
    power: [1, 2]

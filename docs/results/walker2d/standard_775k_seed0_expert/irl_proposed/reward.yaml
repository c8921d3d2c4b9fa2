# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 150
expression: -87.48*thigh_joint - 27.31*foot_left_joint + 244.3*rootx_vel + 76.34*thigh_joint*foot_left_joint - 839*thigh_joint*rootx_vel - 426.1*foot_left_joint*rootx_vel + 1838*thigh_joint*foot_left_joint*rootx_vel + 133.8*rootz + 8.042*foot_joint + 2.463*foot_joint_vel + 42.85*rootz*foot_joint + 7.909*rootz*foot_joint_vel + 2.392*foot_joint*foot_joint_vel + 11.81*rootz*foot_joint*foot_joint_vel + 27.37*foot_joint^2 - 71.14*rootz*foot_left_joint
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.573169454330106, 14.765724217833821, 4.713362964303017, 4.5357150033486713, 2.5029704732412226, 4.6101144484248211, 4.5043263478999727, 2.3998778120086315, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.573169454330106, -14.765724217833821, -4.713362964303017, -4.5357150033486713, -2.5029704732412226, -4.6101144484248211, -4.5043263478999727, -2.3998778120086315, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.573169454330106, 14.765724217833821, 4.713362964303017, 4.5357150033486713, 2.5029704732412226, 4.6101144484248211, 4.5043263478999727, 2.3998778120086315, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: thigh_joint
    weight: -87.483708678323907
    index: [2]
    power: [1]
  - expr: foot_left_joint
    weight: -27.310763481282049
    index: [7]
    power: [1]
  - expr: rootx_vel
    weight: 244.30439672851671
    index: [8]
    power: [1]
  - expr: thigh_joint*foot_left_joint
    weight: 76.338552368365555
    index: [2, 7]
    power: [1, 1]
  - expr: thigh_joint*rootx_vel
    weight: -838.98703101191097
    index: [2, 8]
    power: [1, 1]
  - expr: foot_left_joint*rootx_vel
    weight: -426.13606052835746
    index: [7, 8]
    power: [1, 1]
  - expr: thigh_joint*foot_left_joint*rootx_vel
    weight: 1838.1650139814919
    index: [2, 7, 8]
    power: [1, 1, 1]
  - expr: rootz
    weight: 133.7939571350928
    index: [0]
    power: [1]
  - expr: foot_joint
    weight: 8.0416978589211627
    index: [4]
    power: [1]
  - expr: foot_joint_vel
    weight: 2.463037152868556
    index: [13]
    power: [1]
  - expr: rootz*foot_joint
    weight: 42.849119961784659
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*foot_joint_vel
    weight: 7.9089087653152133
    index: [0, 13]
    power: [1, 1]
  - expr: foot_joint*foot_joint_vel
    weight: 2.3918835687116107
    index: [4, 13]
    power: [1, 1]
  - expr: rootz*foot_joint*foot_joint_vel
    weight: 11.811901247104993
    index: [0, 4, 13]
    power: [1, 1, 1]
  - expr: foot_joint^2
    weight: 27.369639280486179
    index: [4]
    power: [2]
  - expr: rootz*foot_left_joint
    weight: -71.139973631634575
    index: [0, 7]
    power: [1, 1]

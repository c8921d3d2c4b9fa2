# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: -83.61*thigh_joint - 28.79*foot_left_joint + 203.8*rootx_vel + 93.47*thigh_joint*foot_left_joint - 745.1*thigh_joint*rootx_vel - 370.4*foot_left_joint*rootx_vel + 1712*thigh_joint*foot_left_joint*rootx_vel + 119.6*rootz + 11.45*foot_joint + 1.893*foot_joint_vel + 53.43*rootz*foot_joint + 6.288*rootz*foot_joint_vel + 1.847*foot_joint*foot_joint_vel + 9.493*rootz*foot_joint*foot_joint_vel + 30.8*foot_joint^2 - 76.14*rootz*foot_left_joint
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.573169454330106, 14.765724217833821, 4.713362964303017, 4.5357150033486713, 2.5029704732412226, 4.6101144484248211, 4.5043263478999727, 2.3998778120086315, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.573169454330106, -14.765724217833821, -4.713362964303017, -4.5357150033486713, -2.5029704732412226, -4.6101144484248211, -4.5043263478999727, -2.3998778120086315, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.573169454330106, 14.765724217833821, 4.713362964303017, 4.5357150033486713, 2.5029704732412226, 4.6101144484248211, 4.5043263478999727, 2.3998778120086315, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: thigh_joint
    weight: -83.611521281642524
    index: [2]
    power: [1]
  - expr: foot_left_joint
    weight: -28.792094665293344
    index: [7]
    power: [1]
  - expr: rootx_vel
    weight: 203.79417900935411
    index: [8]
    power: [1]
  - expr: thigh_joint*foot_left_joint
    weight: 93.471174981700273
    index: [2, 7]
    power: [1, 1]
  - expr: thigh_joint*rootx_vel
    weight: -745.05412596491738
    index: [2, 8]
    power: [1, 1]
  - expr: foot_left_joint*rootx_vel
    weight: -370.36048534470353
    index: [7, 8]
    power: [1, 1]
  - expr: thigh_joint*foot_left_joint*rootx_vel
    weight: 1712.0882920497381
    index: [2, 7, 8]
    power: [1, 1, 1]
  - expr: rootz
    weight: 119.63143668665137
    index: [0]
    power: [1]
  - expr: foot_joint
    weight: 11.445445375615117
    index: [4]
    power: [1]
  - expr: foot_joint_vel
    weight: 1.8927262244649634
    index: [13]
    power: [1]
  - expr: rootz*foot_joint
    weight: 53.426318171764436
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*foot_joint_vel
    weight: 6.2878203113991429
    index: [0, 13]
    power: [1, 1]
  - expr: foot_joint*foot_joint_vel
    weight: 1.8469522007770582
    index: [4, 13]
    power: [1, 1]
  - expr: rootz*foot_joint*foot_joint_vel
    weight: 9.4933860226427047
    index: [0, 4, 13]
    power: [1, 1, 1]
  - expr: foot_joint^2
    weight: 30.799270681750858
    index: [4]
    power: [2]
  - expr: rootz*foot_left_joint
    weight: -76.143901238083771
    index: [0, 7]
    power: [1, 1]

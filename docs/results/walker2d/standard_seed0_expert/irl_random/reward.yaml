# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: -50.1*thigh_left_joint + 6.826*thigh_joint*leg_left_joint + 5.426*leg_left_joint*leg_joint_vel + 198.1*rooty*leg_joint*rootz_vel - 620.6*rooty*rootx_vel*rootz_vel - 102.5*rooty*rootx_vel*leg_joint_vel - 18.63*thigh_joint*leg_joint*thigh_joint_vel - 46.65*thigh_joint*foot_joint*foot_left_joint_vel - 57.32*thigh_joint*leg_left_joint*leg_joint_vel - 171.2*leg_joint*rootx_vel*foot_left_joint_vel - 14.32*leg_joint*thigh_left_joint_vel*foot_left_joint_vel - 95.79*foot_joint*leg_left_joint*rootz_vel - 90.77*foot_joint*leg_left_joint*leg_joint_vel - 2.527*leg_left_joint*rootx_vel*leg_joint_vel + 295.9*rootx_vel*thigh_joint_vel*leg_joint_vel - 25.82*leg_joint_vel*thigh_left_joint_vel^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.573169454330106, 14.765724217833821, 4.713362964303017, 4.5357150033486713, 2.5029704732412226, 4.6101144484248211, 4.5043263478999727, 2.3998778120086315, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.573169454330106, -14.765724217833821, -4.713362964303017, -4.5357150033486713, -2.5029704732412226, -4.6101144484248211, -4.5043263478999727, -2.3998778120086315, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.573169454330106, 14.765724217833821, 4.713362964303017, 4.5357150033486713, 2.5029704732412226, 4.6101144484248211, 4.5043263478999727, 2.3998778120086315, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: thigh_left_joint
    weight: -50.096684562088555
    index: [5]
    power: [1]
  - expr: thigh_joint*leg_left_joint
    weight: 6.826056826865825
    index: [2, 6]
    power: [1, 1]
  - expr: leg_left_joint*leg_joint_vel
    weight: 5.4260058526642139
    index: [6, 12]
    power: [1, 1]
  - expr: rooty*leg_joint*rootz_vel
    weight: 198.0742399953831
    index: [1, 3, 9]
    power: [1, 1, 1]
  - expr: rooty*rootx_vel*rootz_vel
    weight: -620.5994874894011
    index: [1, 8, 9]
    power: [1, 1, 1]
  - expr: rooty*rootx_vel*leg_joint_vel
    weight: -102.53179085788898
    index: [1, 8, 12]
    power: [1, 1, 1]
  - expr: thigh_joint*leg_joint*thigh_joint_vel
    weight: -18.628550560476061
    index: [2, 3, 11]
    power: [1, 1, 1]
  - expr: thigh_joint*foot_joint*foot_left_joint_vel
    weight: -46.649163980930844
    index: [2, 4, 16]
    power: [1, 1, 1]
  - expr: thigh_joint*leg_left_joint*leg_joint_vel
    weight: -57.317400205647374
    index: [2, 6, 12]
    power: [1, 1, 1]
  - expr: leg_joint*rootx_vel*foot_left_joint_vel
    weight: -171.22980176383646
    index: [3, 8, 16]
    power: [1, 1, 1]
  - expr: leg_joint*thigh_left_joint_vel*foot_left_joint_vel
    weight: -14.317916405094376
    index: [3, 14, 16]
    power: [1, 1, 1]
  - expr: foot_joint*leg_left_joint*rootz_vel
    weight: -95.789512090006667
    index: [4, 6, 9]
    power: [1, 1, 1]
  - expr: foot_joint*leg_left_joint*leg_joint_vel
    weight: -90.769771833301007
    index: [4, 6, 12]
    power: [1, 1, 1]
  - expr: leg_left_joint*rootx_vel*leg_joint_vel
    weight: -2.5265984907863239
    index: [6, 8, 12]
    power: [1, 1, 1]
  - expr: rootx_vel*thigh_joint_vel*leg_joint_vel
    weight: 295.9293687617095
    index: [8, 11, 12]
    power: [1, 1, 1]
  - expr: leg_joint_vel*thigh_left_joint_vel^2
    weight: -25.824255352205558
    index: [12, 14]
    power: [1, 2]

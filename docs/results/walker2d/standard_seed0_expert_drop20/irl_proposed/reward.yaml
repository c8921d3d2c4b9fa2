# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: -105.5*thigh_joint - 36.13*foot_left_joint + 203.5*rootx_vel + 130.3*thigh_joint*foot_left_joint - 746.5*thigh_joint*rootx_vel - 368.6*foot_left_joint*rootx_vel + 1701*thigh_joint*foot_left_joint*rootx_vel + 139.1*rootz - 2.986*rooty - 253.6*rootz*rooty + 466.1*rootz*rootx_vel - 789.7*rooty*rootx_vel - 4484*rootz*rooty*rootx_vel + 13.54*foot_joint + 64.22*foot_joint^2 - 95.35*rootz*foot_left_joint
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.573169454330106, 14.765724217833821, 4.713362964303017, 4.5357150033486713, 2.5029704732412226, 4.6101144484248211, 4.5043263478999727, 2.3998778120086315, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.573169454330106, -14.765724217833821, -4.713362964303017, -4.5357150033486713, -2.5029704732412226, -4.6101144484248211, -4.5043263478999727, -2.3998778120086315, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.573169454330106, 14.765724217833821, 4.713362964303017, 4.5357150033486713, 2.5029704732412226, 4.6101144484248211, 4.5043263478999727, 2.3998778120086315, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: thigh_joint
    weight: -105.46885912872315
    index: [2]
    power: [1]
  - expr: foot_left_joint
    weight: -36.132763449522059
    index: [7]
    power: [1]
  - expr: rootx_vel
    weight: 203.5050242986396
    index: [8]
    power: [1]
  - expr: thigh_joint*foot_left_joint
    weight: 130.33595122480321
    index: [2, 7]
    power: [1, 1]
  - expr: thigh_joint*rootx_vel
    weight: -746.5034193578316
    index: [2, 8]
    power: [1, 1]
  - expr: foot_left_joint*rootx_vel
    weight: -368.58888239693465
    index: [7, 8]
    power: [1, 1]
  - expr: thigh_joint*foot_left_joint*rootx_vel
    weight: 1700.9977991643464
    index: [2, 7, 8]
    power: [1, 1, 1]
  - expr: rootz
    weight: 139.14298518167357
    index: [0]
    power: [1]
  - expr: rooty
    weight: -2.9858917140526073
    index: [1]
    power: [1]
  - expr: rootz*rooty
    weight: -253.56108100913633
    index: [0, 1]
    power: [1, 1]
  - expr: rootz*rootx_vel
    weight: 466.05979808011148
    index: [0, 8]
    power: [1, 1]
  - expr: rooty*rootx_vel
    weight: -789.65851387573548
    index: [1, 8]
    power: [1, 1]
  - expr: rootz*rooty*rootx_vel
    weight: -4483.8568452181653
    index: [0, 1, 8]
    power: [1, 1, 1]
  - expr: foot_joint
    weight: 13.54199799362627
    index: [4]
    power: [1]
  - expr: foot_joint^2
    weight: 64.224020553865856
    index: [4]
    power: [2]
  - expr: rootz*foot_left_joint
    weight: -95.351915626022205
    index: [0, 7]
    power: [1, 1]

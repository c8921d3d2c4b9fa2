# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 0
expression: 4.03*rootx_vel + 2.749*rootz + 5.062*rootz^2 - 4.29*rooty^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.573169454330106, 14.765724217833821, 4.713362964303017, 4.5357150033486713, 2.5029704732412226, 4.6101144484248211, 4.5043263478999727, 2.3998778120086315, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.573169454330106, -14.765724217833821, -4.713362964303017, -4.5357150033486713, -2.5029704732412226, -4.6101144484248211, -4.5043263478999727, -2.3998778120086315, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.573169454330106, 14.765724217833821, 4.713362964303017, 4.5357150033486713, 2.5029704732412226, 4.6101144484248211, 4.5043263478999727, 2.3998778120086315, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootx_vel
    weight: 4.0298655397596699
    index: [8]
    power: [1]
  - expr: rootz
    weight: 2.7487392220960865
    index: [0]
    power: [1]
  - expr: rootz^2
    weight: 5.0618584302792362
    index: [0]
    power: [2]
  - expr: rooty^2
    weight: -4.289559149503801
    index: [1]
    power: [2]
selection:
  scores: [273.29209804462909, 266.74077721862733, 241.99500244567454, 29.941020505921333]
  expert_feature_expectations: [174.0506438509168, 426.6430754631611, 187.56690892514911, 2.5688509272447311]
  expert_mean_length: 1000
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 1139
  mode: manual
  feature_scale: [0.094674081639262206, 0.15177582757795283, 0.080168753750151783, 0.029030299664554771]

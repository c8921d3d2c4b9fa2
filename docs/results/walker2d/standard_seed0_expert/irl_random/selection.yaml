# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 0
expression: 2.943*thigh_left_joint - 26.2*thigh_joint*leg_left_joint + 3.487*leg_left_joint*leg_joint_vel + 113.5*rooty*leg_joint*rootz_vel - 410.9*rooty*rootx_vel*rootz_vel + 163.8*rooty*rootx_vel*leg_joint_vel + 5.807*thigh_joint*leg_joint*thigh_joint_vel - 20.41*thigh_joint*foot_joint*foot_left_joint_vel - 38.88*thigh_joint*leg_left_joint*leg_joint_vel - 17.49*leg_joint*rootx_vel*foot_left_joint_vel - 23.39*leg_joint*thigh_left_joint_vel*foot_left_joint_vel - 120.7*foot_joint*leg_left_joint*rootz_vel - 109.8*foot_joint*leg_left_joint*leg_joint_vel - 125*leg_left_joint*rootx_vel*leg_joint_vel + 155.4*rootx_vel*thigh_joint_vel*leg_joint_vel - 11.63*leg_joint_vel*thigh_left_joint_vel^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.573169454330106, 14.765724217833821, 4.713362964303017, 4.5357150033486713, 2.5029704732412226, 4.6101144484248211, 4.5043263478999727, 2.3998778120086315, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.573169454330106, -14.765724217833821, -4.713362964303017, -4.5357150033486713, -2.5029704732412226, -4.6101144484248211, -4.5043263478999727, -2.3998778120086315, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.573169454330106, 14.765724217833821, 4.713362964303017, 4.5357150033486713, 2.5029704732412226, 4.6101144484248211, 4.5043263478999727, 2.3998778120086315, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: thigh_left_joint
    weight: 2.9434334062964194
    index: [5]
    power: [1]
  - expr: thigh_joint*leg_left_joint
    weight: -26.200825421873084
    index: [2, 6]
    power: [1, 1]
  - expr: leg_left_joint*leg_joint_vel
    weight: 3.4867520315935541
    index: [6, 12]
    power: [1, 1]
  - expr: rooty*leg_joint*rootz_vel
    weight: 113.4581848128019
    index: [1, 3, 9]
    power: [1, 1, 1]
  - expr: rooty*rootx_vel*rootz_vel
    weight: -410.92185951399244
    index: [1, 8, 9]
    power: [1, 1, 1]
  - expr: rooty*rootx_vel*leg_joint_vel
    weight: 163.84735637408022
    index: [1, 8, 12]
    power: [1, 1, 1]
  - expr: thigh_joint*leg_joint*thigh_joint_vel
    weight: 5.8073008375063324
    index: [2, 3, 11]
    power: [1, 1, 1]
  - expr: thigh_joint*foot_joint*foot_left_joint_vel
    weight: -20.405886072956736
    index: [2, 4, 16]
    power: [1, 1, 1]
  - expr: thigh_joint*leg_left_joint*leg_joint_vel
    weight: -38.883966291612829
    index: [2, 6, 12]
    power: [1, 1, 1]
  - expr: leg_joint*rootx_vel*foot_left_joint_vel
    weight: -17.490013467163482
    index: [3, 8, 16]
    power: [1, 1, 1]
  - expr: leg_joint*thigh_left_joint_vel*foot_left_joint_vel
    weight: -23.391831146998708
    index: [3, 14, 16]
    power: [1, 1, 1]
  - expr: foot_joint*leg_left_joint*rootz_vel
    weight: -120.71929232571952
    index: [4, 6, 9]
    power: [1, 1, 1]
  - expr: foot_joint*leg_left_joint*leg_joint_vel
    weight: -109.77885925876748
    index: [4, 6, 12]
    power: [1, 1, 1]
  - expr: leg_left_joint*rootx_vel*leg_joint_vel
    weight: -124.97924256238461
    index: [6, 8, 12]
    power: [1, 1, 1]
  - expr: rootx_vel*thigh_joint_vel*leg_joint_vel
    weight: 155.35310646773206
    index: [8, 11, 12]
    power: [1, 1, 1]
  - expr: leg_joint_vel*thigh_left_joint_vel^2
    weight: -11.627896594298326
    index: [12, 14]
    power: [1, 2]
selection:
  scores: [5.489479148394512, 38.205546436592002, 2.2247329282041117, 1.137137077008457, 6.9275027193174026, 1.2267786878267353, 0.27257335249731962, 34.147235472367157, 0.57043356279788437, 1.8033989350970829, 40.830554604559744, 2.3943496580553565, 41.103871830823223, 21.332031342073435, 277.08973340044435, 61.268421889009325]
  expert_feature_expectations: [-276.98688094430793, 16.540124662054431, 1.6211482851569738, 0.035504598292398104, -0.030845092382690436, -0.21896093469713079, -0.55198846572277493, -0.86687801150605592, -0.42776951815172831, -0.81799237784944701, 0.37857486248210226, -0.05450084799433981, -0.16425278177184985, 0.14588792093506414, 2.7043049213551593, -3.642546284958847]
  expert_mean_length: 1000
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 1139
  mode: random
  feature_scale: [0.14525084977600808, 0.072503333516532389, 0.048678605310260206, 0.00220851600261757, 0.00098312392924610479, 0.0026041773202168965, 0.015402554954328105, 0.018316537011062808, 0.015071406807218501, 0.006998955473931096, 0.02799673327975271, 0.0044725960848850293, 0.016495134335614465, 0.0059894721529852339, 0.012291449027633489, 0.050083108358676402]

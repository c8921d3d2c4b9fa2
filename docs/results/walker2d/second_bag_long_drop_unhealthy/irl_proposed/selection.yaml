# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: tasks/walker2d.yaml
revision: 0
expression: 2.233*rootz + 2.866*rootx_vel + 0.1408*foot_left_joint_vel + 5.8*rootz*rootx_vel + 0.3281*rootz*foot_left_joint_vel + 0.8689*rootx_vel*foot_left_joint_vel + 1.58*rootz*rootx_vel*foot_left_joint_vel + 7.54*rootx_vel^2 + 2.617*rootx_vel^2*foot_left_joint_vel + 0.07085*foot_joint - 0.05696*thigh_joint_vel - 0.02353*foot_joint_vel - 0.5755*foot_joint*thigh_joint_vel - 0.1742*foot_joint*foot_joint_vel + 0.1237*thigh_joint_vel*foot_joint_vel + 1.163*foot_joint*thigh_joint_vel*foot_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.4620735852812805, -19.626032792570101, -4.7337257641953894, -4.4682325976445805, -2.3598324239603277, -4.6045351257612603, -4.5437829596367418, -2.4384931638201834, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootz
    weight: 2.2330325373777224
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 2.8664261200761172
    index: [8]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 0.14078704264491368
    index: [16]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 5.8000264586878725
    index: [0, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 0.3280829013831415
    index: [0, 16]
    power: [1, 1]
  - expr: rootx_vel*foot_left_joint_vel
    weight: 0.86894958540528389
    index: [8, 16]
    power: [1, 1]
  - expr: rootz*rootx_vel*foot_left_joint_vel
    weight: 1.579510979949442
    index: [0, 8, 16]
    power: [1, 1, 1]
  - expr: rootx_vel^2
    weight: 7.5401744252418954
    index: [8]
    power: [2]
  - expr: rootx_vel^2*foot_left_joint_vel
    weight: 2.6166121042474955
    index: [8, 16]
    power: [2, 1]
  - expr: foot_joint
    weight: 0.070853094119896459
    index: [4]
    power: [1]
  - expr: thigh_joint_vel
    weight: -0.056961933206828561
    index: [11]
    power: [1]
  - expr: foot_joint_vel
    weight: -0.023532273303329247
    index: [13]
    power: [1]
  - expr: foot_joint*thigh_joint_vel
    weight: -0.57552644146187026
    index: [4, 11]
    power: [1, 1]
  - expr: foot_joint*foot_joint_vel
    weight: -0.17424053637723746
    index: [4, 13]
    power: [1, 1]
  - expr: thigh_joint_vel*foot_joint_vel
    weight: 0.1237016421956276
    index: [11, 13]
    power: [1, 1]
  - expr: foot_joint*thigh_joint_vel*foot_joint_vel
    weight: 1.1631202622883068
    index: [4, 11, 13]
    power: [1, 1, 1]
selection:
  scores: [174.6681094215989, 246.85572877695768, 243.12169570006662, 249.14983464553765, 272.26373563868799, 285.11831504221738, 322.97466027740364, 247.9052492813596, 309.24304137151796, 7.0259776009127552, 134.19174820734403, 76.08961783341897, 190.86670757877971, 114.10597843971848, 94.047171083566496, 303.14684470572195]
  expert_feature_expectations: [516.82249292423444, 197.54249103308521, 85.996267243246891, 103.68233430293753, 43.564509475707617, 16.69959090109565, 8.8188565227201767, 44.557695131405168, 4.0746793014235978, 74.184570480998076, -29.917425879822769, -15.564545890840213, -16.987760231631629, -22.575237617657613, 14.979886662445942, 11.909909924400564]
  expert_mean_length: 1000
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 1139
  mode: proposed
  feature_scale: [0.1544566924151986, 0.10572917583257101, 0.40475314419192115, 0.05670883749566661, 0.17215049768967122, 0.073262522599066446, 0.035871386059905294, 0.030522831209103093, 0.019148529810947695, 0.30671335013678902, 0.31099211651008052, 0.41496354378942629, 0.097543007262386003, 0.10542423142410946, 0.1472155489893876, 0.040460749610149886]
  selection_frequency: [0.91000000000000003, 0.93999999999999995, 0.85999999999999999, 0.80000000000000004, 0.81999999999999995, 0.81000000000000005, 0.78000000000000003, 0.78000000000000003, 0.68000000000000005, 0.59999999999999998, 0.59999999999999998, 0.47999999999999998, 0.39000000000000001, 0.40999999999999998, 0.39000000000000001, 0.37]

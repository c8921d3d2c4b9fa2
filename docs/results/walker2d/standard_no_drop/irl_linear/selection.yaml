# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 0
expression: 2.914*rootz - 2.493*rooty + 0.6128*thigh_joint + 1.538*leg_joint - 0.07142*foot_joint + 0.3214*thigh_left_joint + 0.7733*leg_left_joint - 0.9386*foot_left_joint + 3.831*rootx_vel + 0.313*rootz_vel - 0.1032*rooty_vel - 0.07985*thigh_joint_vel + 0.08478*leg_joint_vel - 0.02995*foot_joint_vel - 0.1303*thigh_left_joint_vel + 0.0472*leg_left_joint_vel + 0.1954*foot_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootz
    weight: 2.9144878249495223
    index: [0]
    power: [1]
  - expr: rooty
    weight: -2.492739463232156
    index: [1]
    power: [1]
  - expr: thigh_joint
    weight: 0.61276537187351898
    index: [2]
    power: [1]
  - expr: leg_joint
    weight: 1.5384208612633559
    index: [3]
    power: [1]
  - expr: foot_joint
    weight: -0.07142159611572832
    index: [4]
    power: [1]
  - expr: thigh_left_joint
    weight: 0.32138492857907586
    index: [5]
    power: [1]
  - expr: leg_left_joint
    weight: 0.77325756831091286
    index: [6]
    power: [1]
  - expr: foot_left_joint
    weight: -0.93859265070788744
    index: [7]
    power: [1]
  - expr: rootx_vel
    weight: 3.8305529592327501
    index: [8]
    power: [1]
  - expr: rootz_vel
    weight: 0.31295310156712247
    index: [9]
    power: [1]
  - expr: rooty_vel
    weight: -0.10319976736674538
    index: [10]
    power: [1]
  - expr: thigh_joint_vel
    weight: -0.079853047223834961
    index: [11]
    power: [1]
  - expr: leg_joint_vel
    weight: 0.084784579243859626
    index: [12]
    power: [1]
  - expr: foot_joint_vel
    weight: -0.029951100353877658
    index: [13]
    power: [1]
  - expr: thigh_left_joint_vel
    weight: -0.13030723051704685
    index: [14]
    power: [1]
  - expr: leg_left_joint_vel
    weight: 0.047198851244422878
    index: [15]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 0.19538633222622595
    index: [16]
    power: [1]
selection:
  scores: [601.44877271593577, 40.757041865039966, 122.54249234893715, 228.81748563189544, 17.915218970951543, 77.683640986659242, 165.76540035336501, 325.59804186032898, 615.00807905470276, 419.50663054231393, 251.73003700107438, 166.86805139789342, 75.285856094361932, 124.70335952465216, 548.98265520871792, 225.72923819131998, 401.36372943287392]
  expert_feature_expectations: [475.10799748585697, 16.371299893448668, -61.598823627510171, -48.68020376030146, 56.112162232834905, -92.914289982460062, -100.38333983234413, -182.8531925717038, 187.29273411501495, -0.33991527296518548, -27.368034486423948, -28.831931162177163, -6.7937681333940434, -14.088099757028033, -72.275733304511007, 4.8283527078215425, 81.081628863710094]
  expert_mean_length: 1000
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 1139
  mode: linear
  feature_scale: [0.15277054750666624, 0.074460272007298767, 0.1259033485848666, 0.15493693886140492, 0.30722512144884456, 0.14123902518565401, 0.17064117800677192, 0.31370403187548457, 0.10932700130098166, 0.079735327127427369, 0.29135782787454323, 0.30496702270816833, 0.32027969414957419, 0.40400178703763334, 0.34186948895038594, 0.3374483968354447, 0.40491395287289056]

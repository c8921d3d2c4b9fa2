# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 0
expression: 3.428*rootx_vel + 2.608*rootz - 0.8399*foot_left_joint + 0.1748*foot_left_joint_vel + 0.28*rootz_vel - 3.84*foot_left_joint*rootx_vel - 0.09235*rooty_vel + 0.04223*leg_left_joint_vel + 2.273*rootz_vel*rooty_vel + 1.612*rootx_vel*rootz_vel - 0.003112*rootx_vel*rooty_vel + 11.87*rootx_vel*rootz_vel*rooty_vel + 9.457*rootx_vel^2 + 0.3887*leg_left_joint_vel*foot_left_joint_vel - 0.1166*thigh_left_joint_vel + 0.07587*leg_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootx_vel
    weight: 3.4276794872421941
    index: [8]
    power: [1]
  - expr: rootz
    weight: 2.6079603231481112
    index: [0]
    power: [1]
  - expr: foot_left_joint
    weight: -0.83987737800447992
    index: [7]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 0.17483682648091275
    index: [16]
    power: [1]
  - expr: rootz_vel
    weight: 0.28003866233592251
    index: [9]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -3.8402203943975937
    index: [7, 8]
    power: [1, 1]
  - expr: rooty_vel
    weight: -0.092345864802248254
    index: [10]
    power: [1]
  - expr: leg_left_joint_vel
    weight: 0.042234772878406733
    index: [15]
    power: [1]
  - expr: rootz_vel*rooty_vel
    weight: 2.2733764202583999
    index: [9, 10]
    power: [1, 1]
  - expr: rootx_vel*rootz_vel
    weight: 1.611674003761284
    index: [8, 9]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: -0.0031117405000497702
    index: [8, 10]
    power: [1, 1]
  - expr: rootx_vel*rootz_vel*rooty_vel
    weight: 11.871908749630681
    index: [8, 9, 10]
    power: [1, 1, 1]
  - expr: rootx_vel^2
    weight: 9.4572726503973072
    index: [8]
    power: [2]
  - expr: leg_left_joint_vel*foot_left_joint_vel
    weight: 0.38868287323802564
    index: [15, 16]
    power: [1, 1]
  - expr: thigh_left_joint_vel
    weight: -0.11660233544247479
    index: [14]
    power: [1]
  - expr: leg_joint_vel
    weight: 0.075867470363037939
    index: [12]
    power: [1]
selection:
  scores: [549.758463836239, 541.47999012541402, 289.98850859584945, 355.52770381391025, 380.72404089417989, 657.55008571505732, 218.57737989861093, 194.09963318426168, 249.12906887115068, 140.14239220743204, 10.226375084194395, 676.01500959265127, 563.27328032239654, 417.15209525379828, 491.4420941913192, 64.302287100347911]
  expert_feature_expectations: [185.2639257686441, 472.19829624629983, -181.28776197841253, 79.955587365423668, -0.40905308774842575, -47.406749913868161, -26.836868167648717, 4.4534854562414941, 10.735086888415173, 1.7185008153050949, 5.794853604753567, 2.7451735057482578, 41.879862821895024, 34.373451353147203, -71.586521818298905, -6.7755505950078518]
  expert_mean_length: 1000
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 1139
  mode: proposed
  feature_scale: [0.10932700130098166, 0.15277054750666624, 0.31370403187548457, 0.40491395287289056, 0.079735327127427369, 0.056547507812020205, 0.29135782787454323, 0.3374483968354447, 0.032356625706839635, 0.017105879404392291, 0.058466408283891658, 0.0080922978401667522, 0.030509482636974342, 0.16338980969327663, 0.34186948895038594, 0.32027969414957419]
  selection_frequency: [0.83999999999999997, 0.68999999999999995, 0.65000000000000002, 0.64000000000000001, 0.62, 0.58999999999999997, 0.58999999999999997, 0.45000000000000001, 0.39000000000000001, 0.39000000000000001, 0.38, 0.38, 0.38, 0.38, 0.37, 0.32000000000000001]

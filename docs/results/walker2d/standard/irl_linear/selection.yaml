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
  scores: [541.4799901254147, 34.586312609543533, 105.63182559599129, 198.93661946003826, 15.400062475705164, 66.288385841484157, 142.0600501645516, 289.98850859585031, 549.75846383624025, 380.72404089418029, 218.57737989861093, 145.01635476081347, 64.302287100348181, 112.84394045171547, 491.44209419132011, 194.09963318426176, 355.52770381391127]
  expert_feature_expectations: [472.19829624629978, 17.332322037049455, -65.427228276001898, -51.265732555838035, 52.893781607892606, -96.077819339155184, -104.87638480190542, -181.28776197841256, 185.2639257686441, -0.40905308774842586, -26.836868167648717, -28.681518356007373, -6.7755505950078501, -14.017538949166635, -71.586521818298905, 4.4534854562414941, 79.955587365423668]
  expert_mean_length: 1000
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 1139
  mode: linear
  feature_scale: [0.15277054750666624, 0.074460272007298767, 0.1259033485848666, 0.15493693886140492, 0.30722512144884456, 0.14123902518565401, 0.17064117800677192, 0.31370403187548457, 0.10932700130098166, 0.079735327127427369, 0.29135782787454323, 0.30496702270816833, 0.32027969414957419, 0.40400178703763334, 0.34186948895038594, 0.3374483968354447, 0.40491395287289056]

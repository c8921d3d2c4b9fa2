# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 0
expression: 0.1001*foot_joint - 0.06107*thigh_joint_vel - 0.02139*foot_joint_vel - 0.6559*foot_joint*thigh_joint_vel - 0.1354*foot_joint*foot_joint_vel + 0.1268*thigh_joint_vel*foot_joint_vel + 1.158*foot_joint*thigh_joint_vel*foot_joint_vel + 2.266*rootz + 2.803*rootx_vel + 0.146*foot_left_joint_vel + 5.732*rootz*rootx_vel + 0.3311*rootz*foot_left_joint_vel + 0.8417*rootx_vel*foot_left_joint_vel + 1.552*rootz*rootx_vel*foot_left_joint_vel + 7.29*rootx_vel^2 + 2.551*rootx_vel^2*foot_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4623088483504105, 19.736519818931008, 4.6469597786614276, 4.3782789424862889, 2.5080586248733976, 4.6035837651808889, 4.4898754082883281, 2.6213757927944954, 15, 14.48136701798963, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.4623088483504105, -19.736519818931008, -4.6469597786614276, -4.3782789424862889, -2.5080586248733976, -4.6035837651808889, -4.4898754082883281, -2.6213757927944954, -15, -14.48136701798963, -15, -15, -15, -15, -15, -15, -15]
  high: [2.4623088483504105, 19.736519818931008, 4.6469597786614276, 4.3782789424862889, 2.5080586248733976, 4.6035837651808889, 4.4898754082883281, 2.6213757927944954, 15, 14.48136701798963, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: foot_joint
    weight: 0.10005791427997468
    index: [4]
    power: [1]
  - expr: thigh_joint_vel
    weight: -0.061071725194827252
    index: [11]
    power: [1]
  - expr: foot_joint_vel
    weight: -0.021392446551921206
    index: [13]
    power: [1]
  - expr: foot_joint*thigh_joint_vel
    weight: -0.65594043079845976
    index: [4, 11]
    power: [1, 1]
  - expr: foot_joint*foot_joint_vel
    weight: -0.13540001158860018
    index: [4, 13]
    power: [1, 1]
  - expr: thigh_joint_vel*foot_joint_vel
    weight: 0.12680664881061587
    index: [11, 13]
    power: [1, 1]
  - expr: foot_joint*thigh_joint_vel*foot_joint_vel
    weight: 1.1577655254018475
    index: [4, 11, 13]
    power: [1, 1, 1]
  - expr: rootz
    weight: 2.2660446013373003
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 2.8027000510931606
    index: [8]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 0.14598421410199414
    index: [16]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 5.7324100310690715
    index: [0, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 0.33110535589171575
    index: [0, 16]
    power: [1, 1]
  - expr: rootx_vel*foot_left_joint_vel
    weight: 0.84167890879527629
    index: [8, 16]
    power: [1, 1]
  - expr: rootz*rootx_vel*foot_left_joint_vel
    weight: 1.5524953776143444
    index: [0, 8, 16]
    power: [1, 1, 1]
  - expr: rootx_vel^2
    weight: 7.2901473884997694
    index: [8]
    power: [2]
  - expr: rootx_vel^2*foot_left_joint_vel
    weight: 2.5512721855190961
    index: [8, 16]
    power: [2, 1]
selection:
  scores: [17.518089977908438, 150.63378946780449, 104.20805401145201, 234.90726628314047, 112.66169844618483, 101.70466923009849, 423.58889751018489, 229.94183134947184, 333.4255906841135, 304.84613113211117, 331.41333104056707, 340.77406344220753, 347.68013199532169, 391.61742598431221, 338.939530690553, 385.89287758455959]
  expert_feature_expectations: [70.71920752875711, -29.6950011056515, -14.75458189210873, -16.542037538536142, -20.970458460410402, 15.01888485437221, 11.131201498119056, 516.30667863897531, 197.0037324750553, 86.926884974967564, 103.29943213519778, 44.043471547118152, 16.960888638917957, 8.9521744047670282, 44.456305536210785, 4.1334636260469075]
  expert_mean_length: 1000
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 1139
  mode: proposed
  feature_scale: [0.2883911885071439, 0.31060806867008339, 0.42045390647573971, 0.091331786252989461, 0.10078193462882398, 0.14992856727068066, 0.038930968488672474, 0.15767879654007763, 0.10540265181893739, 0.409827137016057, 0.056607011367716342, 0.17280599172157532, 0.074065546070373051, 0.036195307646707593, 0.030556398166701242, 0.019388154048615991]
  selection_frequency: [0.70999999999999996, 0.78000000000000003, 0.73999999999999999, 0.68999999999999995, 0.68999999999999995, 0.68999999999999995, 0.68999999999999995, 0.67000000000000004, 0.95999999999999996, 0.68000000000000005, 0.59999999999999998, 0.46000000000000002, 0.63, 0.46000000000000002, 0.72999999999999998, 0.54000000000000004]

# treward evaluate --reward runs/w2_second_bag_induction_trajectory/reward.yaml --policy runs/w2_second_bag_induction_trajectory/policy.bin --bag bags/walker2d_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 2.9*foot_joint + 164.3*rootx_vel + 0.8667*leg_joint_vel + 13.45*foot_joint*rootx_vel - 29.5*foot_joint*leg_joint_vel + 19.6*rootx_vel*leg_joint_vel - 216.9*foot_joint*rootx_vel*leg_joint_vel - 2.283*rooty_vel - 43.11*foot_joint*rooty_vel + 2.121*rootx_vel*rooty_vel - 264*foot_joint*rootx_vel*rooty_vel - 19.22*foot_left_joint - 142.9*foot_left_joint*rootx_vel + 460.6*rootx_vel^2 - 505.3*foot_left_joint*rootx_vel^2 + 943.4*rootx_vel^3 + 172.1*foot_left_joint^2 + 157.2*foot_joint^2 - 75.24*rootz*thigh_left_joint + 19.73*thigh_joint_vel^2 + 21.16*thigh_left_joint_vel^2 + 20.17*foot_left_joint_vel^2 + 1159*rootz^2*rooty + 9.329*foot_left_joint*thigh_left_joint_vel
reward_parameters: 24
config:
  protocol: gymnasium
  episodes: 10
  seeds: 3
  seed_base: 3000000
  correlation_trajectories: 150
  wasserstein_states: 1000
  wasserstein_seed: 0
  max_episode_steps: 1000
  terminate_when_unhealthy: true
  actions: deterministic
learner:
  policy_file: runs/w2_second_bag_induction_trajectory/policy.bin
  pooled:
    episodes: 30
    return_mean: 1132.099834
    return_std: 505.8920104
    mean_x_velocity: 0.9289649983
    mean_length: 604.0666667
  std_of_seed_means: 129.3691961
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1174.870264
        return_std: 432.4246048
        mean_x_velocity: 1.158301439
        mean_length: 565.1
        returns: [1821.692158, 1764.480406, 624.889788, 1359.332114, 1222.260198, 1149.122088, 707.6042093, 483.0684352, 1434.689619, 1181.563623]
        x_velocities: [0.8244167029, 1.552837979, 1.415767886, 0.3618895198, 1.560060095, 1.338448382, 1.04793655, 0.3677452853, 1.455551682, 1.658360311]
        lengths: [1000, 692, 259, 1000, 478, 492, 346, 354, 585, 445]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1264.768509
        return_std: 519.7469929
        mean_x_velocity: 0.8526538247
        mean_length: 716.4
        returns: [1008.261922, 1346.853561, 1353.074514, 2362.29503, 297.4605453, 1086.636133, 1774.65836, 953.6770766, 1444.745073, 1020.022879]
        x_velocities: [0.01079631958, 1.588302572, 1.130455297, 1.866472944, 0.58554377, 0.08910459281, 1.183341294, 0.9653006208, 1.084777241, 0.02244359642]
        lengths: [1000, 521, 636, 825, 188, 1000, 814, 486, 694, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 956.6607288
        return_std: 510.3361995
        mean_x_velocity: 0.7759397311
        mean_length: 530.7
        returns: [1948.521155, 1157.949122, 410.8908732, 1134.467459, 498.6431447, 1229.97449, 435.4199914, 242.3365856, 1314.005965, 1194.398502]
        x_velocities: [0.9514146903, 1.440959547, 0.2368555092, 1.267518443, 0.1137932148, 1.665241612, 0.2988265564, 0.151597142, 1.436363961, 0.1968266357]
        lengths: [1000, 475, 333, 501, 449, 462, 336, 211, 540, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/walker2d_expert.bin
  pooled:
    episodes: 30
    return_mean: 4014.237629
    return_std: 36.99072947
    mean_x_velocity: 3.01713869
    mean_length: 1000
  std_of_seed_means: 2.327986581
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 4015.879279
        return_std: 42.12125595
        mean_x_velocity: 3.018781949
        mean_length: 1000
        returns: [3954.16802, 4098.516952, 4017.603551, 3990.573755, 4045.392391, 4040.92479, 3976.709723, 4007.164682, 3972.974374, 4054.764548]
        x_velocities: [2.957076965, 3.101510452, 3.0204929, 2.993473695, 3.04833921, 3.043851599, 2.979565839, 3.010015123, 2.975802517, 3.057691191]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 4015.888245
        return_std: 40.77869778
        mean_x_velocity: 3.018789515
        mean_length: 1000
        returns: [4037.880432, 3960.962581, 4039.958877, 3965.412493, 3968.140936, 4005.220149, 4093.957545, 4026.491895, 4052.537815, 4008.319725]
        x_velocities: [3.040823129, 2.963859319, 3.042886207, 2.968307545, 2.970990955, 3.008119851, 3.09690061, 3.029393426, 3.055401442, 3.011212663]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 4010.945363
        return_std: 25.52608942
        mean_x_velocity: 3.013844605
        mean_length: 1000
        returns: [3995.727452, 3974.533212, 3975.949948, 4006.950285, 4036.679596, 4031.375511, 4039.878654, 4044.40265, 4018.114369, 3985.841949]
        x_velocities: [2.998604324, 2.977473305, 2.978807998, 3.009837415, 3.039599336, 3.034285021, 3.042843004, 3.047331757, 3.020987905, 2.988675984]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 150
  return_mean: 3757.97561
  return_std: 845.6412371
expert_reference: expert_demos
expert_return: 3757.97561
return_ratio: 0.3012525762
correlation:
  pearson: 0.9596880195
  pearson_without_learner: 0.9718201747
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 141396.2884, 1000]
    - [expert_policy_rollouts, 4048.83688, 141250.6277, 1000]
    - [expert_policy_rollouts, 4053.739877, 142061.1047, 1000]
    - [expert_policy_rollouts, 3987.177222, 139591.0079, 1000]
    - [expert_policy_rollouts, 4065.961421, 140873.8549, 1000]
    - [expert_policy_rollouts, 4028.249693, 141056.2848, 1000]
    - [expert_policy_rollouts, 3982.894051, 138930.4585, 1000]
    - [expert_policy_rollouts, 4002.251265, 140098.8299, 1000]
    - [expert_policy_rollouts, 4014.063106, 140172.5526, 1000]
    - [expert_policy_rollouts, 4052.409166, 142545.1476, 1000]
    - [expert_policy_rollouts, 3962.09528, 137909.2398, 1000]
    - [expert_policy_rollouts, 4063.423989, 144040.3823, 1000]
    - [expert_policy_rollouts, 4010.436724, 140474.8834, 1000]
    - [expert_policy_rollouts, 3930.593707, 137345.1844, 1000]
    - [expert_policy_rollouts, 4070.143932, 142662.2026, 1000]
    - [expert_policy_rollouts, 4016.739864, 137820.5479, 1000]
    - [expert_policy_rollouts, 3961.943453, 138203.2283, 1000]
    - [expert_policy_rollouts, 4006.988812, 140264.2022, 1000]
    - [expert_policy_rollouts, 4045.281598, 142895.5043, 1000]
    - [expert_policy_rollouts, 4100.162949, 143374.046, 1000]
    - [expert_policy_rollouts, 3956.858125, 137882.1109, 1000]
    - [expert_policy_rollouts, 4035.380463, 142051.3627, 1000]
    - [expert_policy_rollouts, 4046.900368, 142512.7743, 1000]
    - [expert_policy_rollouts, 4051.313586, 141487.5758, 1000]
    - [expert_policy_rollouts, 4014.125316, 142556.3904, 1000]
    - [expert_policy_rollouts, 4092.590881, 144442.351, 1000]
    - [expert_policy_rollouts, 4025.654182, 140312.0889, 1000]
    - [expert_policy_rollouts, 4041.784137, 142485.9811, 1000]
    - [expert_policy_rollouts, 4029.548184, 142817.2051, 1000]
    - [expert_policy_rollouts, 4052.981994, 141911.0681, 1000]
    - [expert_policy_rollouts, 4033.013824, 143024.9658, 1000]
    - [expert_policy_rollouts, 4046.21099, 141105.2883, 1000]
    - [expert_policy_rollouts, 4001.231432, 138751.6133, 1000]
    - [expert_policy_rollouts, 4016.972984, 140969.8349, 1000]
    - [expert_policy_rollouts, 4044.068936, 141297.6239, 1000]
    - [expert_policy_rollouts, 3979.044438, 137841.4871, 1000]
    - [expert_policy_rollouts, 4005.635159, 140891.6563, 1000]
    - [expert_policy_rollouts, 4065.203026, 142409.1373, 1000]
    - [expert_policy_rollouts, 3986.72055, 138690.6528, 1000]
    - [expert_policy_rollouts, 4004.530761, 140458.2223, 1000]
    - [expert_policy_rollouts, 3989.665755, 138452.4109, 1000]
    - [expert_policy_rollouts, 4016.834086, 141904.0508, 1000]
    - [expert_policy_rollouts, 4002.071921, 140295.2572, 1000]
    - [expert_policy_rollouts, 4096.994205, 144020.1039, 1000]
    - [expert_policy_rollouts, 4064.99352, 142320.8394, 1000]
    - [expert_policy_rollouts, 4049.110631, 142289.2559, 1000]
    - [expert_policy_rollouts, 4070.198575, 143692.248, 1000]
    - [expert_policy_rollouts, 3987.933218, 138408.6744, 1000]
    - [expert_policy_rollouts, 3994.965658, 140392.8377, 1000]
    - [expert_policy_rollouts, 4056.674163, 141789.4657, 1000]
    - [non_expert_demos, 637.7768632, 51027.23992, 1000]
    - [non_expert_demos, 1060.184176, 64377.14932, 1000]
    - [non_expert_demos, 1426.068846, 97932.761, 1000]
    - [non_expert_demos, 874.5320589, 55773.04137, 1000]
    - [non_expert_demos, 706.3708035, 56940.956, 1000]
    - [non_expert_demos, 944.2946878, 59060.27673, 1000]
    - [non_expert_demos, 767.8852687, 64075.20258, 1000]
    - [non_expert_demos, 754.2299345, 53480.55046, 1000]
    - [non_expert_demos, 695.3990971, 52863.00713, 1000]
    - [non_expert_demos, 1048.271995, 51969.5107, 1000]
    - [non_expert_demos, 791.9658636, 57077.52917, 1000]
    - [non_expert_demos, 1125.981199, 74183.46704, 1000]
    - [non_expert_demos, 921.024478, 55906.81276, 1000]
    - [non_expert_demos, 88.64664851, 25789.90333, 1000]
    - [non_expert_demos, 629.640747, 57343.05589, 1000]
    - [non_expert_demos, 1214.335485, 50962.72502, 1000]
    - [non_expert_demos, 916.0769181, 36540.98129, 1000]
    - [non_expert_demos, 1353.088535, 51673.56669, 1000]
    - [non_expert_demos, 701.1241979, 60186.1808, 1000]
    - [non_expert_demos, 559.0304141, 108335.1393, 1000]
    - [non_expert_demos, 583.2503592, 51490.08298, 1000]
    - [non_expert_demos, 502.1813656, 43926.72453, 1000]
    - [non_expert_demos, 1014.326157, 66702.43282, 1000]
    - [non_expert_demos, 1150.82898, 65073.6797, 1000]
    - [non_expert_demos, 911.0215211, 32872.64471, 1000]
    - [non_expert_demos, 908.1525391, 87738.75256, 1000]
    - [non_expert_demos, 565.3309964, 53536.5562, 1000]
    - [non_expert_demos, 793.051871, 57916.51705, 1000]
    - [non_expert_demos, 803.6180516, 56985.52729, 1000]
    - [non_expert_demos, 842.0524987, 57288.0025, 1000]
    - [non_expert_demos, 1070.653039, 61864.17398, 1000]
    - [non_expert_demos, 976.4475132, 64635.74175, 1000]
    - [non_expert_demos, 937.022553, 53833.94666, 1000]
    - [non_expert_demos, 867.5024764, 65077.8377, 1000]
    - [non_expert_demos, 735.3838048, 60979.83462, 1000]
    - [non_expert_demos, 1004.253359, 65302.12603, 1000]
    - [non_expert_demos, 1106.532552, 80421.26256, 1000]
    - [non_expert_demos, 530.5193767, 68609.93437, 1000]
    - [non_expert_demos, 940.4194778, 51280.4477, 1000]
    - [non_expert_demos, 607.9962089, 32370.32149, 1000]
    - [non_expert_demos, 1129.796698, 62588.49568, 1000]
    - [non_expert_demos, 1126.581694, 76595.18998, 1000]
    - [non_expert_demos, 1032.778957, 65612.89402, 1000]
    - [non_expert_demos, 944.6373431, 82228.64735, 1000]
    - [non_expert_demos, 1258.248055, 68694.42323, 1000]
    - [non_expert_demos, 500.116603, 48526.37313, 1000]
    - [non_expert_demos, 859.5357006, 37727.63219, 1000]
    - [non_expert_demos, 1118.664563, 65881.96112, 1000]
    - [non_expert_demos, 1087.439585, 71892.58135, 1000]
    - [non_expert_demos, 825.7445709, 70963.68231, 1000]
    - [learner_rollouts, 1163.630022, 46214.03648, 1000]
    - [learner_rollouts, 1423.847101, 70511.87143, 1000]
    - [learner_rollouts, 2034.513241, 73852.72965, 694]
    - [learner_rollouts, 2367.894157, 87874.15945, 1000]
    - [learner_rollouts, 945.8834712, 40215.61098, 483]
    - [learner_rollouts, 1360.162223, 51572.96251, 599]
    - [learner_rollouts, 1042.903308, 41470.19749, 1000]
    - [learner_rollouts, 1003.922205, 43235.97404, 502]
    - [learner_rollouts, 604.791082, 25521.51556, 342]
    - [learner_rollouts, 2327.247895, 87388.0507, 819]
    - [learner_rollouts, 1523.353923, 67675.79541, 968]
    - [learner_rollouts, 1524.557801, 65856.48422, 712]
    - [learner_rollouts, 544.5582737, 25342.40254, 404]
    - [learner_rollouts, 841.1525373, 33241.28218, 326]
    - [learner_rollouts, 1715.170209, 63130.63816, 661]
    - [learner_rollouts, 994.3274254, 37867.86864, 382]
    - [learner_rollouts, 1131.973942, 54119.42613, 777]
    - [learner_rollouts, 946.6805604, 36859.38308, 438]
    - [learner_rollouts, 1130.427451, 44868.12648, 549]
    - [learner_rollouts, 905.9183478, 36512.24562, 397]
    - [learner_rollouts, 1364.465923, 51982.04545, 610]
    - [learner_rollouts, 433.2588713, 28119.97127, 428]
    - [learner_rollouts, 243.510413, 13179.72034, 208]
    - [learner_rollouts, 626.6235517, 28642.68787, 381]
    - [learner_rollouts, 1793.020609, 75575.75732, 866]
    - [learner_rollouts, 406.1238613, 16075.39852, 198]
    - [learner_rollouts, 487.3937229, 20666.83399, 233]
    - [learner_rollouts, 231.1731574, 12345.98766, 211]
    - [learner_rollouts, 1364.8332, 51180.94411, 471]
    - [learner_rollouts, 1498.493224, 64073.56899, 708]
    - [learner_rollouts, 903.2649171, 32832.01752, 328]
    - [learner_rollouts, 703.2104096, 26554.4479, 283]
    - [learner_rollouts, 458.5470541, 21667.85287, 345]
    - [learner_rollouts, 1560.227242, 58137.5628, 613]
    - [learner_rollouts, 1325.008015, 51283.77988, 529]
    - [learner_rollouts, 1656.361818, 60910.39788, 517]
    - [learner_rollouts, 932.5218921, 35771.91175, 361]
    - [learner_rollouts, 1178.911156, 47681.46663, 1000]
    - [learner_rollouts, 1313.642194, 52727.19752, 546]
    - [learner_rollouts, 2225.105719, 79880.0393, 940]
    - [learner_rollouts, 602.7577322, 23431.6628, 321]
    - [learner_rollouts, 472.5658205, 21659.59205, 316]
    - [learner_rollouts, 1900.682393, 70089.12467, 940]
    - [learner_rollouts, 721.0790344, 27682.4452, 307]
    - [learner_rollouts, 564.765508, 28290.32334, 400]
    - [learner_rollouts, 1052.546873, 42219.53641, 1000]
    - [learner_rollouts, 809.8594965, 37936.62083, 432]
    - [learner_rollouts, 1210.491365, 45694.54339, 440]
    - [learner_rollouts, 1768.286984, 75801.3182, 893]
    - [learner_rollouts, 2482.568398, 91864.10678, 1000]
wasserstein:
  w1: 0.7003227571
  w2: 0.7560682486
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 18122
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 14.16235759

# treward evaluate --reward runs/w2_long_drop_unhealthy_expert_reset_0_seed1/reward.yaml --policy runs/w2_long_drop_unhealthy_expert_reset_0_seed1/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 203*rootz + 294.9*rootx_vel + 5.17*foot_left_joint_vel + 566*rootz*rootx_vel + 13.87*rootz*foot_left_joint_vel + 48.79*rootx_vel*foot_left_joint_vel + 111.4*rootz*rootx_vel*foot_left_joint_vel + 781.5*rootx_vel^2 + 186.1*rootx_vel^2*foot_left_joint_vel - 18.7*foot_left_joint - 1.717*foot_joint_vel + 3.903*leg_left_joint_vel - 24.49*foot_left_joint*foot_joint_vel - 38.77*foot_left_joint*leg_left_joint_vel + 43.92*foot_joint_vel*leg_left_joint_vel - 22.84*foot_left_joint*foot_joint_vel*leg_left_joint_vel
reward_parameters: 16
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
  policy_file: runs/w2_long_drop_unhealthy_expert_reset_0_seed1/policy.bin
  pooled:
    episodes: 30
    return_mean: 1491.448639
    return_std: 238.7741863
    mean_x_velocity: 0.5634521234
    mean_length: 954.7666667
  std_of_seed_means: 42.53538566
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1513.201955
        return_std: 218.0911869
        mean_x_velocity: 0.5649490402
        mean_length: 966.3
        returns: [1443.898407, 1806.324626, 1606.049258, 1357.416524, 1726.615704, 1600.163695, 1488.237839, 1509.777291, 1616.607219, 976.9289862]
        x_velocities: [0.4461952549, 0.8092411533, 0.6086414403, 0.3596716925, 0.7486061694, 0.6027124885, 0.4905020587, 0.512170433, 0.6192458151, 0.452503896]
        lengths: [1000, 1000, 1000, 1000, 989, 1000, 1000, 1000, 1000, 674]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1529.141348
        return_std: 141.2095019
        mean_x_velocity: 0.6023269331
        mean_length: 960.1
        returns: [1654.206941, 1659.981828, 1407.34683, 1462.811786, 1645.249175, 1415.037276, 1505.914668, 1355.831925, 1389.664541, 1795.368514]
        x_velocities: [0.6568560421, 0.6626516865, 0.6352509372, 0.4652138099, 0.647853857, 0.4173864821, 0.5083982351, 0.3582054378, 0.8459288301, 0.8255240136]
        lengths: [1000, 1000, 862, 1000, 1000, 1000, 1000, 1000, 754, 985]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1432.002613
        return_std: 313.2214389
        mean_x_velocity: 0.5230803969
        mean_length: 937.9
        returns: [1689.156833, 1614.45498, 1591.496823, 1475.611627, 1393.713606, 1369.479652, 1524.083562, 1483.760073, 1638.074093, 540.1948814]
        x_velocities: [0.6917787767, 0.6170129688, 0.5941090105, 0.4781895843, 0.396026194, 0.371916241, 0.5267130926, 0.4861469614, 0.6407067912, 0.4282043483]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 379]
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
  episodes: 139
  return_mean: 3963.528701
  return_std: 80.82757376
expert_reference: expert_demos
expert_return: 3963.528701
return_ratio: 0.3762931345
learned_return_gap: 138645.6925
correlation:
  pearson: 0.993323641
  pearson_without_learner: 0.9970755047
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 268433.9542, 1000]
    - [expert_policy_rollouts, 4048.83688, 269957.9289, 1000]
    - [expert_policy_rollouts, 4053.739877, 271007.8228, 1000]
    - [expert_policy_rollouts, 3987.177222, 265811.417, 1000]
    - [expert_policy_rollouts, 4065.961421, 271549.9587, 1000]
    - [expert_policy_rollouts, 4028.249693, 268933.4994, 1000]
    - [expert_policy_rollouts, 3982.894051, 266117.3469, 1000]
    - [expert_policy_rollouts, 4002.251265, 266935.9889, 1000]
    - [expert_policy_rollouts, 4014.063106, 267434.886, 1000]
    - [expert_policy_rollouts, 4052.409166, 270113.9173, 1000]
    - [expert_policy_rollouts, 3962.09528, 264339.0793, 1000]
    - [expert_policy_rollouts, 4063.423989, 270806.3388, 1000]
    - [expert_policy_rollouts, 4010.436724, 268404.6582, 1000]
    - [expert_policy_rollouts, 3930.593707, 263462.8861, 1000]
    - [expert_policy_rollouts, 4070.143932, 271130.6796, 1000]
    - [expert_policy_rollouts, 4016.739864, 267596.5575, 1000]
    - [expert_policy_rollouts, 3961.943453, 264161.7838, 1000]
    - [expert_policy_rollouts, 4006.988812, 267609.9905, 1000]
    - [expert_policy_rollouts, 4045.281598, 270268.905, 1000]
    - [expert_policy_rollouts, 4100.162949, 273726.3462, 1000]
    - [expert_policy_rollouts, 3956.858125, 264606.9133, 1000]
    - [expert_policy_rollouts, 4035.380463, 268377.5776, 1000]
    - [expert_policy_rollouts, 4046.900368, 269902.7457, 1000]
    - [expert_policy_rollouts, 4051.313586, 270446.3762, 1000]
    - [expert_policy_rollouts, 4014.125316, 267214.6427, 1000]
    - [expert_policy_rollouts, 4092.590881, 272543.0967, 1000]
    - [expert_policy_rollouts, 4025.654182, 268440.2282, 1000]
    - [expert_policy_rollouts, 4041.784137, 269115.986, 1000]
    - [expert_policy_rollouts, 4029.548184, 268200.4252, 1000]
    - [expert_policy_rollouts, 4052.981994, 269314.0896, 1000]
    - [expert_policy_rollouts, 4033.013824, 268474.6574, 1000]
    - [expert_policy_rollouts, 4046.21099, 269633.1332, 1000]
    - [expert_policy_rollouts, 4001.231432, 267105.8813, 1000]
    - [expert_policy_rollouts, 4016.972984, 267624.3316, 1000]
    - [expert_policy_rollouts, 4044.068936, 269742.4069, 1000]
    - [expert_policy_rollouts, 3979.044438, 264827.7761, 1000]
    - [expert_policy_rollouts, 4005.635159, 267020.0659, 1000]
    - [expert_policy_rollouts, 4065.203026, 271698.6211, 1000]
    - [expert_policy_rollouts, 3986.72055, 265726.6006, 1000]
    - [expert_policy_rollouts, 4004.530761, 267028.5503, 1000]
    - [expert_policy_rollouts, 3989.665755, 265512.1514, 1000]
    - [expert_policy_rollouts, 4016.834086, 267151.6052, 1000]
    - [expert_policy_rollouts, 4002.071921, 266401.8249, 1000]
    - [expert_policy_rollouts, 4096.994205, 274119.6456, 1000]
    - [expert_policy_rollouts, 4064.99352, 271285.9025, 1000]
    - [expert_policy_rollouts, 4049.110631, 269970.3444, 1000]
    - [expert_policy_rollouts, 4070.198575, 271180.2721, 1000]
    - [expert_policy_rollouts, 3987.933218, 265619.6085, 1000]
    - [expert_policy_rollouts, 3994.965658, 266410.166, 1000]
    - [expert_policy_rollouts, 4056.674163, 270292.6329, 1000]
    - [non_expert_demos, 1120.359104, 79146.29179, 1000]
    - [non_expert_demos, 278.0873761, 48673.06866, 1000]
    - [non_expert_demos, 943.4826739, 83364.7728, 1000]
    - [non_expert_demos, 1664.709049, 110240.6726, 1000]
    - [non_expert_demos, 904.8202862, 60337.76732, 1000]
    - [non_expert_demos, 703.5976451, 54831.52732, 1000]
    - [non_expert_demos, 57.64397279, 27840.92637, 1000]
    - [non_expert_demos, 1178.809541, 87406.47766, 1000]
    - [non_expert_demos, 983.7467352, 83434.07567, 1000]
    - [non_expert_demos, 159.695959, 42320.1051, 1000]
    - [non_expert_demos, 854.2715026, 67891.02476, 1000]
    - [non_expert_demos, 1263.081185, 89241.84857, 1000]
    - [non_expert_demos, 790.5053699, 59943.54563, 1000]
    - [non_expert_demos, 864.2927702, 54828.28853, 1000]
    - [non_expert_demos, 680.0138701, 51121.49818, 1000]
    - [non_expert_demos, 1306.722745, 92702.20663, 1000]
    - [non_expert_demos, 831.3384096, 73468.57212, 1000]
    - [non_expert_demos, 1011.817843, 69607.14717, 1000]
    - [non_expert_demos, 976.5769086, 61580.3835, 1000]
    - [non_expert_demos, 1313.924461, 98564.4389, 1000]
    - [non_expert_demos, 950.5543833, 74959.47141, 1000]
    - [non_expert_demos, 886.2406551, 80356.57918, 1000]
    - [non_expert_demos, 909.4759795, 71563.23885, 1000]
    - [non_expert_demos, 694.931311, 55914.68537, 1000]
    - [non_expert_demos, 1028.806988, 67743.21522, 1000]
    - [non_expert_demos, 1031.115207, 92264.18313, 1000]
    - [non_expert_demos, 875.0306982, 55347.24434, 1000]
    - [non_expert_demos, 887.1259189, 61353.98439, 1000]
    - [non_expert_demos, 1163.803653, 78201.68618, 1000]
    - [non_expert_demos, 883.1051273, 66590.58876, 1000]
    - [non_expert_demos, 804.2867271, 56411.77677, 1000]
    - [non_expert_demos, 522.3901396, 57622.69149, 1000]
    - [non_expert_demos, 228.4655711, 49630.66116, 1000]
    - [non_expert_demos, 83.27403145, 45271.55061, 1000]
    - [non_expert_demos, 183.4977151, 44539.18109, 1000]
    - [non_expert_demos, 865.8041401, 59234.59745, 1000]
    - [non_expert_demos, 924.2214697, 57506.9927, 1000]
    - [non_expert_demos, 443.7344638, 59113.5637, 1000]
    - [non_expert_demos, 219.4157856, 46216.21492, 1000]
    - [non_expert_demos, 722.5765014, 54118.63488, 1000]
    - [non_expert_demos, 821.9534999, 79165.34558, 1000]
    - [non_expert_demos, 995.8941649, 65998.19562, 1000]
    - [non_expert_demos, 917.2041509, 64616.76605, 1000]
    - [non_expert_demos, 1038.934101, 72654.17149, 1000]
    - [non_expert_demos, 1173.567872, 71826.88193, 1000]
    - [non_expert_demos, 543.2635738, 51146.47704, 1000]
    - [non_expert_demos, 914.2767352, 67741.12689, 1000]
    - [non_expert_demos, 817.162339, 73490.28636, 1000]
    - [non_expert_demos, 1190.050936, 76780.53725, 1000]
    - [non_expert_demos, 761.1889444, 69733.47971, 1000]
    - [learner_rollouts, 1452.791076, 121843.2607, 1000]
    - [learner_rollouts, 1536.519164, 127212.1865, 1000]
    - [learner_rollouts, 1471.467212, 125734.9486, 1000]
    - [learner_rollouts, 1649.847993, 137599.0328, 1000]
    - [learner_rollouts, 494.4652435, 44688.36326, 322]
    - [learner_rollouts, 1526.530266, 133640.9825, 1000]
    - [learner_rollouts, 1528.911824, 128553.1156, 1000]
    - [learner_rollouts, 1812.474087, 145924.5391, 1000]
    - [learner_rollouts, 1620.603635, 132923.0686, 1000]
    - [learner_rollouts, 1820.842848, 143452.9536, 1000]
    - [learner_rollouts, 1722.513434, 139073.2174, 1000]
    - [learner_rollouts, 332.7376561, 25218.11639, 174]
    - [learner_rollouts, 1640.573026, 133413.2092, 1000]
    - [learner_rollouts, 1441.208516, 123468.0052, 1000]
    - [learner_rollouts, 1132.143744, 89100.46229, 576]
    - [learner_rollouts, 1697.510606, 138962.1645, 1000]
    - [learner_rollouts, 1698.849815, 137261.2285, 1000]
    - [learner_rollouts, 1342.930241, 118304.6525, 1000]
    - [learner_rollouts, 1523.733906, 122133.471, 826]
    - [learner_rollouts, 1499.28723, 127529.7453, 1000]
    - [learner_rollouts, 1571.605466, 133196.6402, 1000]
    - [learner_rollouts, 1444.380512, 121256.0586, 1000]
    - [learner_rollouts, 1412.050043, 123488.1544, 1000]
    - [learner_rollouts, 644.7626409, 61525.93429, 479]
    - [learner_rollouts, 1567.279269, 128470.5217, 1000]
    - [learner_rollouts, 1446.501151, 122337.3158, 1000]
    - [learner_rollouts, 1753.109204, 140442.3403, 1000]
    - [learner_rollouts, 1533.839344, 131481.8684, 1000]
    - [learner_rollouts, 1421.90065, 116640.1258, 837]
    - [learner_rollouts, 1689.792231, 139373.1322, 1000]
    - [learner_rollouts, 1434.249611, 122804.2224, 1000]
    - [learner_rollouts, 1432.180679, 120401.0321, 1000]
    - [learner_rollouts, 1281.891503, 119647.6206, 1000]
    - [learner_rollouts, 1572.442923, 129784.7316, 1000]
    - [learner_rollouts, 1399.8022, 122209.2472, 1000]
    - [learner_rollouts, 1706.98195, 139524.35, 1000]
    - [learner_rollouts, 1639.584744, 136431.9699, 1000]
    - [learner_rollouts, 1340.224726, 119529.7228, 1000]
    - [learner_rollouts, 1806.139841, 144017.0073, 1000]
    - [learner_rollouts, 1431.51219, 123405.7787, 1000]
    - [learner_rollouts, 1368.600007, 111042.8094, 772]
    - [learner_rollouts, 1736.512408, 139531.0684, 1000]
    - [learner_rollouts, 1557.594944, 130604.8506, 1000]
    - [learner_rollouts, 1377.049528, 118095.4368, 1000]
    - [learner_rollouts, 1677.790901, 137015.7512, 978]
    - [learner_rollouts, 1481.427323, 123531.5752, 1000]
    - [learner_rollouts, 1347.226508, 118736.791, 1000]
    - [learner_rollouts, 1591.046637, 131864.7814, 1000]
    - [learner_rollouts, 1657.101438, 137043.5, 1000]
    - [learner_rollouts, 1787.316478, 140682.9663, 1000]
wasserstein:
  w1: 0.6935273733
  w2: 0.7749832851
  states_per_set: 1000
  expert_states_available: 139000
  learner_states_available: 28643
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 15.0556095

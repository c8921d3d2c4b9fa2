# treward evaluate --reward runs/w2_standard_drop_unhealthy_expert_reset_0/reward.yaml --policy runs/w2_standard_drop_unhealthy_expert_reset_0/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 156.9*rootz + 172.1*rootx_vel + 5.416*foot_left_joint_vel + 331.2*rootz*rootx_vel + 15.26*rootz*foot_left_joint_vel + 34.12*rootx_vel*foot_left_joint_vel + 77.53*rootz*rootx_vel*foot_left_joint_vel + 481.2*rootx_vel^2 + 121*rootx_vel^2*foot_left_joint_vel - 15.71*foot_left_joint - 1.777*foot_joint_vel + 1.266*leg_left_joint_vel - 16.79*foot_left_joint*foot_joint_vel - 32.22*foot_left_joint*leg_left_joint_vel + 42.18*foot_joint_vel*leg_left_joint_vel - 36.11*foot_left_joint*foot_joint_vel*leg_left_joint_vel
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
  policy_file: runs/w2_standard_drop_unhealthy_expert_reset_0/policy.bin
  pooled:
    episodes: 30
    return_mean: 1112.641733
    return_std: 647.7651245
    mean_x_velocity: 0.7045697533
    mean_length: 627.8333333
  std_of_seed_means: 56.19689643
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1103.634977
        return_std: 599.5932808
        mean_x_velocity: 0.6649610798
        mean_length: 647.8
        returns: [58.65262088, 702.723989, 1081.686785, 1780.999954, 1411.142086, 1972.247686, 697.0090834, 406.7181955, 1212.262717, 1712.906657]
        x_velocities: [-0.7999684017, 0.4112962793, 0.7998053935, 0.7839979765, 1.527392396, 0.9750805471, 0.1629591374, 1.249929871, 0.2153103244, 1.323807275]
        lengths: [298, 499, 602, 1000, 559, 1000, 601, 181, 1000, 738]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1185.528555
        return_std: 640.1969981
        mean_x_velocity: 0.7365304349
        mean_length: 660.1
        returns: [1866.864511, 628.4699869, 479.3166303, 599.4203379, 130.5151487, 1682.157927, 1446.815751, 2115.761638, 1603.596899, 1302.36672]
        x_velocities: [0.8697828433, 0.4509184814, 1.211561419, 0.5890348681, -0.2158769466, 1.502488126, 0.4501030792, 1.118521229, 0.606615508, 0.782155742]
        lengths: [1000, 434, 217, 378, 167, 673, 1000, 1000, 1000, 732]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1048.761665
        return_std: 692.7917416
        mean_x_velocity: 0.7122177451
        mean_length: 575.6
        returns: [326.0097333, 2288.88963, 1131.439247, 399.8243114, 1122.161587, 1635.054401, -62.48933382, 977.0408562, 1863.296709, 806.3895125]
        x_velocities: [-0.3075197136, 1.291666893, 1.071204339, 0.7956894027, 1.787485738, 0.6379696426, -1.23327275, 1.223518929, 0.866282824, 0.9891521473]
        lengths: [473, 1000, 547, 223, 403, 1000, 264, 440, 1000, 406]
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
return_ratio: 0.2807199888
learned_return_gap: 114530.115
correlation:
  pearson: 0.9921286228
  pearson_without_learner: 0.9958460266
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 181058.4175, 1000]
    - [expert_policy_rollouts, 4048.83688, 181995.7614, 1000]
    - [expert_policy_rollouts, 4053.739877, 182690.1353, 1000]
    - [expert_policy_rollouts, 3987.177222, 179431.4224, 1000]
    - [expert_policy_rollouts, 4065.961421, 182870.2597, 1000]
    - [expert_policy_rollouts, 4028.249693, 181380.4416, 1000]
    - [expert_policy_rollouts, 3982.894051, 179808.8328, 1000]
    - [expert_policy_rollouts, 4002.251265, 180148.6817, 1000]
    - [expert_policy_rollouts, 4014.063106, 180375.8947, 1000]
    - [expert_policy_rollouts, 4052.409166, 182029.8399, 1000]
    - [expert_policy_rollouts, 3962.09528, 178672.4859, 1000]
    - [expert_policy_rollouts, 4063.423989, 182478.0553, 1000]
    - [expert_policy_rollouts, 4010.436724, 181150.229, 1000]
    - [expert_policy_rollouts, 3930.593707, 178245.006, 1000]
    - [expert_policy_rollouts, 4070.143932, 182635.8322, 1000]
    - [expert_policy_rollouts, 4016.739864, 180464.0539, 1000]
    - [expert_policy_rollouts, 3961.943453, 178488.1722, 1000]
    - [expert_policy_rollouts, 4006.988812, 180610.6921, 1000]
    - [expert_policy_rollouts, 4045.281598, 182201.7888, 1000]
    - [expert_policy_rollouts, 4100.162949, 184262.8785, 1000]
    - [expert_policy_rollouts, 3956.858125, 178789.9109, 1000]
    - [expert_policy_rollouts, 4035.380463, 180946.1219, 1000]
    - [expert_policy_rollouts, 4046.900368, 181856.7438, 1000]
    - [expert_policy_rollouts, 4051.313586, 182281.743, 1000]
    - [expert_policy_rollouts, 4014.125316, 180203.0312, 1000]
    - [expert_policy_rollouts, 4092.590881, 183458.2725, 1000]
    - [expert_policy_rollouts, 4025.654182, 181068.8714, 1000]
    - [expert_policy_rollouts, 4041.784137, 181445.653, 1000]
    - [expert_policy_rollouts, 4029.548184, 180825.7048, 1000]
    - [expert_policy_rollouts, 4052.981994, 181497.1623, 1000]
    - [expert_policy_rollouts, 4033.013824, 181007.9045, 1000]
    - [expert_policy_rollouts, 4046.21099, 181802.604, 1000]
    - [expert_policy_rollouts, 4001.231432, 180368.9151, 1000]
    - [expert_policy_rollouts, 4016.972984, 180529.136, 1000]
    - [expert_policy_rollouts, 4044.068936, 181873.0876, 1000]
    - [expert_policy_rollouts, 3979.044438, 178732.4796, 1000]
    - [expert_policy_rollouts, 4005.635159, 180130.8505, 1000]
    - [expert_policy_rollouts, 4065.203026, 183088.1455, 1000]
    - [expert_policy_rollouts, 3986.72055, 179473.949, 1000]
    - [expert_policy_rollouts, 4004.530761, 180175.9744, 1000]
    - [expert_policy_rollouts, 3989.665755, 179129.0746, 1000]
    - [expert_policy_rollouts, 4016.834086, 180176.2224, 1000]
    - [expert_policy_rollouts, 4002.071921, 179692.1691, 1000]
    - [expert_policy_rollouts, 4096.994205, 184585.4744, 1000]
    - [expert_policy_rollouts, 4064.99352, 182825.9701, 1000]
    - [expert_policy_rollouts, 4049.110631, 181880.064, 1000]
    - [expert_policy_rollouts, 4070.198575, 182653.6205, 1000]
    - [expert_policy_rollouts, 3987.933218, 179235.6769, 1000]
    - [expert_policy_rollouts, 3994.965658, 179802.3763, 1000]
    - [expert_policy_rollouts, 4056.674163, 182231.2468, 1000]
    - [non_expert_demos, 1120.359104, 56551.54364, 1000]
    - [non_expert_demos, 278.0873761, 37592.91434, 1000]
    - [non_expert_demos, 943.4826739, 58508.61927, 1000]
    - [non_expert_demos, 1664.709049, 75316.52637, 1000]
    - [non_expert_demos, 904.8202862, 41938.76757, 1000]
    - [non_expert_demos, 703.5976451, 38907.85911, 1000]
    - [non_expert_demos, 57.64397279, 22789.16667, 1000]
    - [non_expert_demos, 1178.809541, 64214.11432, 1000]
    - [non_expert_demos, 983.7467352, 57681.494, 1000]
    - [non_expert_demos, 159.695959, 32854.81184, 1000]
    - [non_expert_demos, 854.2715026, 49646.86729, 1000]
    - [non_expert_demos, 1263.081185, 61725.21405, 1000]
    - [non_expert_demos, 790.5053699, 42472.45851, 1000]
    - [non_expert_demos, 864.2927702, 37849.4575, 1000]
    - [non_expert_demos, 680.0138701, 36101.84684, 1000]
    - [non_expert_demos, 1306.722745, 65728.27787, 1000]
    - [non_expert_demos, 831.3384096, 51387.85989, 1000]
    - [non_expert_demos, 1011.817843, 48698.99081, 1000]
    - [non_expert_demos, 976.5769086, 42710.70541, 1000]
    - [non_expert_demos, 1313.924461, 68315.65632, 1000]
    - [non_expert_demos, 950.5543833, 51849.03004, 1000]
    - [non_expert_demos, 886.2406551, 59443.33544, 1000]
    - [non_expert_demos, 909.4759795, 51091.4922, 1000]
    - [non_expert_demos, 694.931311, 40980.91951, 1000]
    - [non_expert_demos, 1028.806988, 47980.38083, 1000]
    - [non_expert_demos, 1031.115207, 69584.71719, 1000]
    - [non_expert_demos, 875.0306982, 38207.39224, 1000]
    - [non_expert_demos, 887.1259189, 42287.65453, 1000]
    - [non_expert_demos, 1163.803653, 52952.4109, 1000]
    - [non_expert_demos, 883.1051273, 48194.71452, 1000]
    - [non_expert_demos, 804.2867271, 39044.06085, 1000]
    - [non_expert_demos, 522.3901396, 43899.37095, 1000]
    - [non_expert_demos, 228.4655711, 39229.51329, 1000]
    - [non_expert_demos, 83.27403145, 36299.07697, 1000]
    - [non_expert_demos, 183.4977151, 34488.42133, 1000]
    - [non_expert_demos, 865.8041401, 40996.20696, 1000]
    - [non_expert_demos, 924.2214697, 39472.28525, 1000]
    - [non_expert_demos, 443.7344638, 45936.84372, 1000]
    - [non_expert_demos, 219.4157856, 35739.36609, 1000]
    - [non_expert_demos, 722.5765014, 37953.60593, 1000]
    - [non_expert_demos, 821.9534999, 56669.30873, 1000]
    - [non_expert_demos, 995.8941649, 45445.08647, 1000]
    - [non_expert_demos, 917.2041509, 44854.77664, 1000]
    - [non_expert_demos, 1038.934101, 51954.2528, 1000]
    - [non_expert_demos, 1173.567872, 49199.46235, 1000]
    - [non_expert_demos, 543.2635738, 37153.59018, 1000]
    - [non_expert_demos, 914.2767352, 47388.30718, 1000]
    - [non_expert_demos, 817.162339, 51478.66633, 1000]
    - [non_expert_demos, 1190.050936, 53477.08493, 1000]
    - [non_expert_demos, 761.1889444, 51809.07493, 1000]
    - [learner_rollouts, 1332.039753, 66739.60903, 593]
    - [learner_rollouts, 1428.547323, 89574.17445, 1000]
    - [learner_rollouts, 1892.261517, 104549.8164, 1000]
    - [learner_rollouts, 1041.91291, 50748.01633, 451]
    - [learner_rollouts, 475.1232803, 24496.03196, 222]
    - [learner_rollouts, 2046.79725, 106554.4913, 1000]
    - [learner_rollouts, 417.0139742, 23204.78405, 234]
    - [learner_rollouts, 1069.084957, 66149.32326, 778]
    - [learner_rollouts, 2142.563799, 109994.5284, 1000]
    - [learner_rollouts, 767.1969081, 44217.6272, 459]
    - [learner_rollouts, 1013.332472, 80127.75814, 1000]
    - [learner_rollouts, 964.8929172, 62837.19948, 689]
    - [learner_rollouts, 810.5079008, 50411.56766, 520]
    - [learner_rollouts, 1923.741327, 105186.1587, 1000]
    - [learner_rollouts, 933.1995957, 42788.41184, 358]
    - [learner_rollouts, 165.3258644, 9703.118944, 109]
    - [learner_rollouts, 901.219345, 48918.44923, 468]
    - [learner_rollouts, 539.4810089, 25561.80957, 218]
    - [learner_rollouts, 2265.997706, 112760.0088, 1000]
    - [learner_rollouts, 1668.0129, 96276.67727, 1000]
    - [learner_rollouts, 1165.827168, 73103.89505, 790]
    - [learner_rollouts, 1087.42557, 69021.68491, 742]
    - [learner_rollouts, 136.2163528, 18060.62174, 247]
    - [learner_rollouts, 1626.347011, 79881.08401, 714]
    - [learner_rollouts, 197.0274357, 14336.40713, 167]
    - [learner_rollouts, 1281.297542, 85890.84752, 1000]
    - [learner_rollouts, 198.3134979, 16986.9985, 210]
    - [learner_rollouts, 102.9972154, 20375.87826, 298]
    - [learner_rollouts, 2205.21167, 116772.1295, 1000]
    - [learner_rollouts, 2041.135037, 102901.7169, 895]
    - [learner_rollouts, 1693.425368, 100221.9316, 1000]
    - [learner_rollouts, 1274.757145, 90299.75405, 1000]
    - [learner_rollouts, 1253.85272, 58090.05643, 460]
    - [learner_rollouts, 1987.473035, 108488.9512, 1000]
    - [learner_rollouts, 2090.966909, 109814.7228, 1000]
    - [learner_rollouts, 1686.433484, 80720.4352, 649]
    - [learner_rollouts, 171.9143466, 20978.74869, 288]
    - [learner_rollouts, 234.9636773, 24746.662, 313]
    - [learner_rollouts, 998.2231439, 52139.73092, 490]
    - [learner_rollouts, 126.8232833, 9144.664055, 112]
    - [learner_rollouts, 484.0496127, 22238.75052, 186]
    - [learner_rollouts, 2297.720658, 112905.479, 909]
    - [learner_rollouts, 452.7296738, 24319.88398, 234]
    - [learner_rollouts, 334.5113332, 17933.37112, 202]
    - [learner_rollouts, 694.1931436, 49995.29749, 557]
    - [learner_rollouts, 1827.338214, 101181.5506, 1000]
    - [learner_rollouts, 1636.838846, 99967.45477, 1000]
    - [learner_rollouts, 934.5346452, 54726.78888, 531]
    - [learner_rollouts, 1020.684765, 82281.22471, 1000]
    - [learner_rollouts, 1379.578764, 75527.38016, 735]
wasserstein:
  w1: 0.7907698347
  w2: 0.8465270334
  states_per_set: 1000
  expert_states_available: 139000
  learner_states_available: 18835
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 15.61279004

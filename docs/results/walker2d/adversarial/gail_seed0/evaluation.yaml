# treward evaluate --reward runs/walker_gail_s0/discriminator.bin --policy runs/walker_gail_s0/policy.bin --bag walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: GAIL discriminator D(s, s'), MLP 34-64-64-1, reward -log(1 - D), 6465 parameters
reward_parameters: 6465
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
  policy_file: runs/walker_gail_s0/policy.bin
  pooled:
    episodes: 30
    return_mean: 3953.356844
    return_std: 18.89556278
    mean_x_velocity: 2.956504489
    mean_length: 1000
  std_of_seed_means: 2.833945581
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3957.170643
        return_std: 20.83217627
        mean_x_velocity: 2.960328302
        mean_length: 1000
        returns: [3971.553064, 3965.603277, 3966.616515, 3928.117635, 3956.00272, 3975.829555, 3908.152186, 3975.12988, 3962.360095, 3962.341501]
        x_velocities: [2.97469663, 2.968753149, 2.9697606, 2.931264178, 2.959170284, 2.979001273, 2.91139873, 2.978247974, 2.965517835, 2.965472366]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3950.383138
        return_std: 17.38435461
        mean_x_velocity: 2.953526442
        mean_length: 1000
        returns: [3958.774278, 3932.333354, 3938.931414, 3948.093481, 3987.206536, 3950.730847, 3924.80453, 3971.286858, 3945.170667, 3946.499411]
        x_velocities: [2.961916934, 2.935465314, 2.942066472, 2.951240963, 2.990315809, 2.953894615, 2.927955148, 2.974418842, 2.948315334, 2.949674986]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3952.516753
        return_std: 17.63059223
        mean_x_velocity: 2.955658725
        mean_length: 1000
        returns: [3969.670598, 3946.975401, 3980.054122, 3958.7151, 3959.783049, 3948.537092, 3951.440704, 3955.843345, 3944.555023, 3909.593092]
        x_velocities: [2.972790899, 2.950131741, 2.983144613, 2.961854741, 2.962944884, 2.95168879, 2.954584191, 2.959001544, 2.947694928, 2.912750917]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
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
  return_mean: 3757.410198
  return_std: 795.5161356
expert_reference: expert_demos
expert_return: 3757.410198
return_ratio: 1.052149389
correlation:
  pearson: -0.3038124895
  pearson_without_learner: -0.108598776
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's (s, s') pairs of the GAIL reward -log(1 - D(s, s'))
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 1163.533984, 1000]
    - [expert_policy_rollouts, 4048.83688, 1148.693467, 1000]
    - [expert_policy_rollouts, 4053.739877, 1120.551013, 1000]
    - [expert_policy_rollouts, 3987.177222, 1203.324655, 1000]
    - [expert_policy_rollouts, 4065.961421, 1169.856731, 1000]
    - [expert_policy_rollouts, 4028.249693, 1136.676444, 1000]
    - [expert_policy_rollouts, 3982.894051, 1121.130216, 1000]
    - [expert_policy_rollouts, 4002.251265, 1227.086692, 1000]
    - [expert_policy_rollouts, 4014.063106, 1170.465706, 1000]
    - [expert_policy_rollouts, 4052.409166, 1176.531894, 1000]
    - [expert_policy_rollouts, 3962.09528, 1187.900779, 1000]
    - [expert_policy_rollouts, 4063.423989, 1201.899147, 1000]
    - [expert_policy_rollouts, 4010.436724, 1112.228743, 1000]
    - [expert_policy_rollouts, 3930.593707, 1108.130364, 1000]
    - [expert_policy_rollouts, 4070.143932, 1161.049497, 1000]
    - [expert_policy_rollouts, 4016.739864, 1138.1092, 1000]
    - [expert_policy_rollouts, 3961.943453, 1253.817531, 1000]
    - [expert_policy_rollouts, 4006.988812, 1164.49773, 1000]
    - [expert_policy_rollouts, 4045.281598, 1139.815234, 1000]
    - [expert_policy_rollouts, 4100.162949, 1179.937176, 1000]
    - [expert_policy_rollouts, 3956.858125, 1108.30398, 1000]
    - [expert_policy_rollouts, 4035.380463, 1214.904136, 1000]
    - [expert_policy_rollouts, 4046.900368, 1173.596994, 1000]
    - [expert_policy_rollouts, 4051.313586, 1126.421251, 1000]
    - [expert_policy_rollouts, 4014.125316, 1194.178795, 1000]
    - [expert_policy_rollouts, 4092.590881, 1210.948514, 1000]
    - [expert_policy_rollouts, 4025.654182, 1134.523489, 1000]
    - [expert_policy_rollouts, 4041.784137, 1142.777228, 1000]
    - [expert_policy_rollouts, 4029.548184, 1221.985361, 1000]
    - [expert_policy_rollouts, 4052.981994, 1184.501517, 1000]
    - [expert_policy_rollouts, 4033.013824, 1194.366486, 1000]
    - [expert_policy_rollouts, 4046.21099, 1156.984052, 1000]
    - [expert_policy_rollouts, 4001.231432, 1069.528142, 1000]
    - [expert_policy_rollouts, 4016.972984, 1214.163343, 1000]
    - [expert_policy_rollouts, 4044.068936, 1114.68624, 1000]
    - [expert_policy_rollouts, 3979.044438, 1213.190878, 1000]
    - [expert_policy_rollouts, 4005.635159, 1167.447851, 1000]
    - [expert_policy_rollouts, 4065.203026, 1181.370472, 1000]
    - [expert_policy_rollouts, 3986.72055, 1171.241405, 1000]
    - [expert_policy_rollouts, 4004.530761, 1165.008821, 1000]
    - [expert_policy_rollouts, 3989.665755, 1136.820967, 1000]
    - [expert_policy_rollouts, 4016.834086, 1240.928706, 1000]
    - [expert_policy_rollouts, 4002.071921, 1174.018243, 1000]
    - [expert_policy_rollouts, 4096.994205, 1097.509197, 1000]
    - [expert_policy_rollouts, 4064.99352, 1141.134932, 1000]
    - [expert_policy_rollouts, 4049.110631, 1131.782135, 1000]
    - [expert_policy_rollouts, 4070.198575, 1169.481884, 1000]
    - [expert_policy_rollouts, 3987.933218, 1174.680027, 1000]
    - [expert_policy_rollouts, 3994.965658, 1222.24312, 1000]
    - [expert_policy_rollouts, 4056.674163, 1122.039797, 1000]
    - [non_expert_demos, 1120.359104, 1413.192075, 1000]
    - [non_expert_demos, 278.0873761, 66.60353258, 1000]
    - [non_expert_demos, 943.4826739, 1663.653499, 1000]
    - [non_expert_demos, 1664.709049, 1200.316301, 1000]
    - [non_expert_demos, 904.8202862, 2020.293754, 1000]
    - [non_expert_demos, 703.5976451, 1962.932235, 1000]
    - [non_expert_demos, 57.64397279, 192.3440206, 1000]
    - [non_expert_demos, 1178.809541, 822.8552683, 1000]
    - [non_expert_demos, 983.7467352, 2118.524901, 1000]
    - [non_expert_demos, 159.695959, 48.26036805, 1000]
    - [non_expert_demos, 854.2715026, 1141.847861, 1000]
    - [non_expert_demos, 1263.081185, 1008.978205, 1000]
    - [non_expert_demos, 790.5053699, 1690.932271, 1000]
    - [non_expert_demos, 864.2927702, 1890.089862, 1000]
    - [non_expert_demos, 680.0138701, 1962.68985, 1000]
    - [non_expert_demos, 1306.722745, 1094.161876, 1000]
    - [non_expert_demos, 831.3384096, 1250.776871, 1000]
    - [non_expert_demos, 1011.817843, 1730.193994, 1000]
    - [non_expert_demos, 976.5769086, 1650.260724, 1000]
    - [non_expert_demos, 1313.924461, 1185.166405, 1000]
    - [non_expert_demos, 950.5543833, 1757.284917, 1000]
    - [non_expert_demos, 886.2406551, 788.430691, 1000]
    - [non_expert_demos, 909.4759795, 1251.776213, 1000]
    - [non_expert_demos, 694.931311, 1718.28682, 1000]
    - [non_expert_demos, 1028.806988, 1647.067015, 1000]
    - [non_expert_demos, 1031.115207, 419.1963626, 1000]
    - [non_expert_demos, 875.0306982, 2216.008659, 1000]
    - [non_expert_demos, 887.1259189, 1889.783682, 1000]
    - [non_expert_demos, 1163.803653, 1518.582188, 1000]
    - [non_expert_demos, 883.1051273, 1585.447632, 1000]
    - [non_expert_demos, 804.2867271, 2029.511482, 1000]
    - [non_expert_demos, 522.3901396, 1182.127224, 1000]
    - [non_expert_demos, 228.4655711, 83.68259331, 1000]
    - [non_expert_demos, 83.27403145, 77.35915645, 1000]
    - [non_expert_demos, 183.4977151, 57.0309713, 1000]
    - [non_expert_demos, 865.8041401, 2105.476199, 1000]
    - [non_expert_demos, 924.2214697, 2352.065104, 1000]
    - [non_expert_demos, 443.7344638, 109.3877219, 1000]
    - [non_expert_demos, 219.4157856, 61.81089756, 1000]
    - [non_expert_demos, 722.5765014, 1974.572696, 1000]
    - [non_expert_demos, 821.9534999, 1463.331042, 1000]
    - [non_expert_demos, 995.8941649, 1968.577846, 1000]
    - [non_expert_demos, 917.2041509, 1995.908301, 1000]
    - [non_expert_demos, 1038.934101, 1405.466291, 1000]
    - [non_expert_demos, 1173.567872, 1837.813707, 1000]
    - [non_expert_demos, 543.2635738, 1853.359972, 1000]
    - [non_expert_demos, 914.2767352, 1615.636495, 1000]
    - [non_expert_demos, 817.162339, 1884.546321, 1000]
    - [non_expert_demos, 1190.050936, 1614.548269, 1000]
    - [non_expert_demos, 761.1889444, 912.3405283, 1000]
    - [learner_rollouts, 3981.978544, 835.9572272, 1000]
    - [learner_rollouts, 3964.863977, 795.2307986, 1000]
    - [learner_rollouts, 3974.482671, 825.229767, 1000]
    - [learner_rollouts, 3934.916953, 842.8184649, 1000]
    - [learner_rollouts, 3955.495048, 793.1107446, 1000]
    - [learner_rollouts, 3925.759678, 815.1926529, 1000]
    - [learner_rollouts, 3941.539744, 855.5827752, 1000]
    - [learner_rollouts, 4005.220388, 802.1949091, 1000]
    - [learner_rollouts, 3905.04725, 887.0616878, 1000]
    - [learner_rollouts, 3958.441196, 803.2555773, 1000]
    - [learner_rollouts, 3929.410627, 815.0503771, 1000]
    - [learner_rollouts, 3972.2509, 866.6639712, 1000]
    - [learner_rollouts, 3947.956919, 846.0352254, 1000]
    - [learner_rollouts, 3937.599196, 813.1440479, 1000]
    - [learner_rollouts, 3948.087264, 822.2260016, 1000]
    - [learner_rollouts, 3943.594822, 832.0913965, 1000]
    - [learner_rollouts, 3969.171306, 781.3840282, 1000]
    - [learner_rollouts, 3921.807886, 835.9354793, 1000]
    - [learner_rollouts, 3963.522927, 843.3444886, 1000]
    - [learner_rollouts, 3953.9651, 803.8086381, 1000]
    - [learner_rollouts, 3957.148469, 828.6154018, 1000]
    - [learner_rollouts, 3948.31635, 813.199135, 1000]
    - [learner_rollouts, 4004.39011, 811.2786772, 1000]
    - [learner_rollouts, 3976.428679, 829.89206, 1000]
    - [learner_rollouts, 3945.778868, 860.2002761, 1000]
    - [learner_rollouts, 3975.374957, 796.9502577, 1000]
    - [learner_rollouts, 3919.837038, 891.9576944, 1000]
    - [learner_rollouts, 3937.955916, 835.5105634, 1000]
    - [learner_rollouts, 3966.341802, 772.8064944, 1000]
    - [learner_rollouts, 3973.804455, 820.5734958, 1000]
    - [learner_rollouts, 3942.082191, 843.8923831, 1000]
    - [learner_rollouts, 3970.746672, 805.7036657, 1000]
    - [learner_rollouts, 3976.558862, 786.2263749, 1000]
    - [learner_rollouts, 3945.140447, 820.9663855, 1000]
    - [learner_rollouts, 3930.783446, 820.8631589, 1000]
    - [learner_rollouts, 3890.609455, 855.6449396, 1000]
    - [learner_rollouts, 3946.216792, 814.226983, 1000]
    - [learner_rollouts, 3964.573732, 823.7841003, 1000]
    - [learner_rollouts, 3935.598732, 849.0450014, 1000]
    - [learner_rollouts, 3952.712619, 811.1460788, 1000]
    - [learner_rollouts, 3963.725986, 800.0768952, 1000]
    - [learner_rollouts, 3948.102068, 804.8278585, 1000]
    - [learner_rollouts, 3935.357619, 813.7544026, 1000]
    - [learner_rollouts, 3972.328879, 798.0026027, 1000]
    - [learner_rollouts, 3957.471926, 851.2408846, 1000]
    - [learner_rollouts, 3978.419629, 797.1746687, 1000]
    - [learner_rollouts, 4014.539479, 802.3184996, 1000]
    - [learner_rollouts, 3948.739833, 807.1946338, 1000]
    - [learner_rollouts, 3982.338381, 796.5704975, 1000]
    - [learner_rollouts, 3939.752432, 823.2420151, 1000]
wasserstein:
  w1: 1.604042508
  w2: 2.739831791
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std (the discriminator's standardisation)
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 18.7704101

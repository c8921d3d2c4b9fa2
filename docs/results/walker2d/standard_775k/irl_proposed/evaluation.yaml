# treward evaluate --reward runs/exp/drop20_775k/reward.yaml --policy runs/exp/drop20_775k/policy.bin --bag runs/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 213*rootx_vel + 4.682*rootz_vel - 0.9331*rooty_vel + 43.05*rootx_vel*rootz_vel - 6.907*rootx_vel*rooty_vel + 96.55*rootz_vel*rooty_vel + 542.2*rootx_vel*rootz_vel*rooty_vel - 11.78*foot_left_joint - 188.2*foot_left_joint*rootx_vel + 142.6*rootz - 0.5782*thigh_joint_vel + 5.342*foot_left_joint_vel + 1.519*rootz*thigh_joint_vel + 15.42*rootz*foot_left_joint_vel - 16.35*thigh_joint_vel*foot_left_joint_vel - 45.42*rootz*thigh_joint_vel*foot_left_joint_vel
reward_parameters: 16
config:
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
  policy_file: runs/exp/drop20_775k/policy.bin
  pooled:
    episodes: 30
    return_mean: 1943.725372
    return_std: 726.7859242
    mean_x_velocity: 1.126965545
    mean_length: 885.8666667
  std_of_seed_means: 51.64215085
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1889.343017
        return_std: 623.8313503
        mean_x_velocity: 0.9642360054
        mean_length: 932.6
        returns: [2480.344989, 2177.984453, 2743.179981, 1392.259178, 2022.610728, 1724.984014, 1890.062685, 2120.460879, 1992.978604, 348.564662]
        x_velocities: [1.48330999, 1.180730131, 1.746065483, 0.394755333, 1.025414187, 0.7279818956, 0.8927641072, 1.123397043, 0.9956533524, 0.07228853056]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 326]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1928.699405
        return_std: 758.9578031
        mean_x_velocity: 1.08832328
        mean_length: 861.1
        returns: [2506.702866, 2488.708909, 2492.78808, 1944.477955, 2101.594662, 1869.824459, 2269.177233, 70.10136982, 2527.165453, 1016.453067]
        x_velocities: [1.509491667, 1.491406698, 1.495795408, 0.9473571041, 1.10424007, 0.8726018459, 1.272114517, -0.4172973345, 1.530102031, 1.077420796]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 121, 1000, 490]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2013.133693
        return_std: 781.9655382
        mean_x_velocity: 1.32833735
        mean_length: 863.9
        returns: [2263.192959, 1617.669319, 1922.84879, 3140.446588, 2522.807244, 3044.667884, 459.0828135, 2180.597646, 1878.94142, 1101.082268]
        x_velocities: [1.265980952, 0.6205332778, 0.9256694587, 2.143364528, 1.525702578, 2.047612005, 0.709480724, 1.183446131, 0.88174541, 1.979838431]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 269, 1000, 1000, 370]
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
return_ratio: 0.5173045448
correlation:
  pearson: 0.9663325453
  pearson_without_learner: 0.9916183179
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 132669.9465, 1000]
    - [expert_policy_rollouts, 4048.83688, 133065.775, 1000]
    - [expert_policy_rollouts, 4053.739877, 133331.3808, 1000]
    - [expert_policy_rollouts, 3987.177222, 131619.0278, 1000]
    - [expert_policy_rollouts, 4065.961421, 133111.4529, 1000]
    - [expert_policy_rollouts, 4028.249693, 132590.4954, 1000]
    - [expert_policy_rollouts, 3982.894051, 132207.7582, 1000]
    - [expert_policy_rollouts, 4002.251265, 132054.1181, 1000]
    - [expert_policy_rollouts, 4014.063106, 132225.2086, 1000]
    - [expert_policy_rollouts, 4052.409166, 132803.1939, 1000]
    - [expert_policy_rollouts, 3962.09528, 131485.416, 1000]
    - [expert_policy_rollouts, 4063.423989, 133093.7037, 1000]
    - [expert_policy_rollouts, 4010.436724, 132575.4319, 1000]
    - [expert_policy_rollouts, 3930.593707, 131447.7234, 1000]
    - [expert_policy_rollouts, 4070.143932, 133062.0344, 1000]
    - [expert_policy_rollouts, 4016.739864, 132063.0921, 1000]
    - [expert_policy_rollouts, 3961.943453, 131304.2777, 1000]
    - [expert_policy_rollouts, 4006.988812, 132353.8148, 1000]
    - [expert_policy_rollouts, 4045.281598, 132951.76, 1000]
    - [expert_policy_rollouts, 4100.162949, 133902.3508, 1000]
    - [expert_policy_rollouts, 3956.858125, 131721.837, 1000]
    - [expert_policy_rollouts, 4035.380463, 132510.0391, 1000]
    - [expert_policy_rollouts, 4046.900368, 132438.8912, 1000]
    - [expert_policy_rollouts, 4051.313586, 133186.8689, 1000]
    - [expert_policy_rollouts, 4014.125316, 131897.4457, 1000]
    - [expert_policy_rollouts, 4092.590881, 133598.1305, 1000]
    - [expert_policy_rollouts, 4025.654182, 132792.5565, 1000]
    - [expert_policy_rollouts, 4041.784137, 132567.8976, 1000]
    - [expert_policy_rollouts, 4029.548184, 132286.6122, 1000]
    - [expert_policy_rollouts, 4052.981994, 132909.2549, 1000]
    - [expert_policy_rollouts, 4033.013824, 132519.5392, 1000]
    - [expert_policy_rollouts, 4046.21099, 133084.3475, 1000]
    - [expert_policy_rollouts, 4001.231432, 132410.4083, 1000]
    - [expert_policy_rollouts, 4016.972984, 132312.8029, 1000]
    - [expert_policy_rollouts, 4044.068936, 133016.1305, 1000]
    - [expert_policy_rollouts, 3979.044438, 131101.5311, 1000]
    - [expert_policy_rollouts, 4005.635159, 131978.8637, 1000]
    - [expert_policy_rollouts, 4065.203026, 133466.2232, 1000]
    - [expert_policy_rollouts, 3986.72055, 131787.6357, 1000]
    - [expert_policy_rollouts, 4004.530761, 132150.7327, 1000]
    - [expert_policy_rollouts, 3989.665755, 131316.7682, 1000]
    - [expert_policy_rollouts, 4016.834086, 131710.5996, 1000]
    - [expert_policy_rollouts, 4002.071921, 131623.9983, 1000]
    - [expert_policy_rollouts, 4096.994205, 134134.2481, 1000]
    - [expert_policy_rollouts, 4064.99352, 133281.1064, 1000]
    - [expert_policy_rollouts, 4049.110631, 132763.2098, 1000]
    - [expert_policy_rollouts, 4070.198575, 133312.4352, 1000]
    - [expert_policy_rollouts, 3987.933218, 131543.6575, 1000]
    - [expert_policy_rollouts, 3994.965658, 131954.4344, 1000]
    - [expert_policy_rollouts, 4056.674163, 133142.6564, 1000]
    - [non_expert_policy_rollouts, 921.4675498, 61815.40383, 1000]
    - [non_expert_policy_rollouts, 865.7625897, 61109.93997, 1000]
    - [non_expert_policy_rollouts, 437.554603, 16392.12458, 205]
    - [non_expert_policy_rollouts, 473.4748301, 17378.65579, 222]
    - [non_expert_policy_rollouts, 439.155125, 16523.043, 220]
    - [non_expert_policy_rollouts, 416.8191925, 15609.22048, 194]
    - [non_expert_policy_rollouts, 602.5635071, 27614.84586, 382]
    - [non_expert_policy_rollouts, 525.4675453, 19844.43774, 260]
    - [non_expert_policy_rollouts, 492.4750651, 19671.24872, 256]
    - [non_expert_policy_rollouts, 541.0231116, 19548.3823, 257]
    - [non_expert_policy_rollouts, 559.8146117, 24424.67139, 347]
    - [non_expert_policy_rollouts, 486.7595785, 17670.53913, 225]
    - [non_expert_policy_rollouts, 439.0445155, 16736.10743, 216]
    - [non_expert_policy_rollouts, 935.6186123, 61884.89789, 1000]
    - [non_expert_policy_rollouts, 465.3530736, 18024.46954, 245]
    - [non_expert_policy_rollouts, 563.7360668, 23994.34639, 325]
    - [non_expert_policy_rollouts, 559.3904968, 22872.73688, 309]
    - [non_expert_policy_rollouts, 414.3990001, 15637.01762, 209]
    - [non_expert_policy_rollouts, 922.4026161, 47624.29533, 704]
    - [non_expert_policy_rollouts, 456.2502769, 17584.04289, 224]
    - [non_expert_policy_rollouts, 555.0830107, 21559.1125, 286]
    - [non_expert_policy_rollouts, 463.1594766, 19804.73128, 283]
    - [non_expert_policy_rollouts, 655.7427145, 29763.70447, 427]
    - [non_expert_policy_rollouts, 434.9439196, 16875.68984, 224]
    - [non_expert_policy_rollouts, 464.298236, 16995.8467, 217]
    - [non_expert_policy_rollouts, 474.986821, 18287.61634, 236]
    - [non_expert_policy_rollouts, 963.3302749, 60817.54715, 1000]
    - [non_expert_policy_rollouts, 529.4518844, 19147.63891, 247]
    - [non_expert_policy_rollouts, 955.4920237, 62279.81398, 1000]
    - [non_expert_policy_rollouts, 444.0576196, 16891.9074, 213]
    - [non_expert_policy_rollouts, 618.4923495, 26464.30663, 364]
    - [non_expert_policy_rollouts, 428.2814685, 33873.22378, 558]
    - [non_expert_policy_rollouts, 423.2672609, 15968.89983, 211]
    - [non_expert_policy_rollouts, 377.0974599, 31621.55888, 540]
    - [non_expert_policy_rollouts, 475.3247696, 18094.24615, 229]
    - [non_expert_policy_rollouts, 158.731031, 16493.28406, 295]
    - [non_expert_policy_rollouts, 498.5260348, 20682.02597, 287]
    - [non_expert_policy_rollouts, 424.142768, 16138.91801, 202]
    - [non_expert_policy_rollouts, 500.4569409, 17760.65188, 227]
    - [non_expert_policy_rollouts, 896.3830018, 61894.55737, 1000]
    - [non_expert_policy_rollouts, 260.1765031, 21812.86467, 372]
    - [non_expert_policy_rollouts, 395.0778476, 14691.89734, 189]
    - [non_expert_policy_rollouts, 205.034844, 20536.5037, 357]
    - [non_expert_policy_rollouts, 614.0486083, 25269.42345, 344]
    - [non_expert_policy_rollouts, 440.7517883, 18776.82843, 256]
    - [non_expert_policy_rollouts, 546.5769145, 21797.4417, 289]
    - [non_expert_policy_rollouts, 62.52282019, 16724.79024, 331]
    - [non_expert_policy_rollouts, 415.6854769, 15799.62638, 212]
    - [non_expert_policy_rollouts, 588.0309025, 27082.4623, 393]
    - [non_expert_policy_rollouts, 450.2100922, 17529.88155, 222]
    - [learner_rollouts, 2339.457225, 102232.4614, 1000]
    - [learner_rollouts, 157.0431407, 9346.783751, 125]
    - [learner_rollouts, 2217.688325, 100517.4893, 1000]
    - [learner_rollouts, 1890.494647, 96097.53662, 1000]
    - [learner_rollouts, 392.9688086, 21000.12265, 245]
    - [learner_rollouts, 1780.625523, 95579.56017, 1000]
    - [learner_rollouts, 1659.887286, 92495.79454, 1000]
    - [learner_rollouts, 2446.33047, 105530.6868, 1000]
    - [learner_rollouts, 2296.392556, 102890.6445, 1000]
    - [learner_rollouts, 2436.972585, 106245.5449, 1000]
    - [learner_rollouts, 2311.466441, 103422.1105, 1000]
    - [learner_rollouts, 2092.573698, 98686.25521, 1000]
    - [learner_rollouts, 239.9692379, 15287.39742, 193]
    - [learner_rollouts, 2796.007075, 111706.5046, 1000]
    - [learner_rollouts, 786.8890657, 30404.69605, 289]
    - [learner_rollouts, 837.0335725, 31938.4131, 296]
    - [learner_rollouts, 785.8457596, 30208.62594, 290]
    - [learner_rollouts, 2206.380206, 100738.1991, 1000]
    - [learner_rollouts, 235.0010443, 14576.8665, 175]
    - [learner_rollouts, 1340.220529, 88076.40067, 1000]
    - [learner_rollouts, 2491.651493, 107294.2854, 1000]
    - [learner_rollouts, 250.8400072, 19614.13235, 246]
    - [learner_rollouts, 1657.98892, 91745.37686, 1000]
    - [learner_rollouts, 2128.567901, 98275.40405, 1000]
    - [learner_rollouts, 1990.057497, 98454.72415, 1000]
    - [learner_rollouts, 523.5313618, 32009.16777, 385]
    - [learner_rollouts, 2206.363121, 99515.91819, 1000]
    - [learner_rollouts, 2738.949015, 111102.778, 1000]
    - [learner_rollouts, 1675.402865, 90515.18542, 1000]
    - [learner_rollouts, 2040.242469, 102034.9562, 1000]
    - [learner_rollouts, 204.931033, 14532.78513, 178]
    - [learner_rollouts, 2028.302214, 97776.61908, 1000]
    - [learner_rollouts, 1996.790695, 99088.13851, 1000]
    - [learner_rollouts, 2283.213092, 102883.3696, 1000]
    - [learner_rollouts, 2067.053092, 100130.0429, 1000]
    - [learner_rollouts, 2432.670328, 106047.3165, 1000]
    - [learner_rollouts, 2461.343546, 106175.3863, 1000]
    - [learner_rollouts, 2149.339594, 101971.7168, 1000]
    - [learner_rollouts, 2164.545356, 101769.4352, 1000]
    - [learner_rollouts, 211.4493544, 25607.06301, 347]
    - [learner_rollouts, 2850.396339, 113153.7522, 1000]
    - [learner_rollouts, 2283.614999, 102393.1489, 1000]
    - [learner_rollouts, 2938.913603, 113181.0047, 1000]
    - [learner_rollouts, 2194.519154, 101185.532, 1000]
    - [learner_rollouts, 2280.139401, 102927.1627, 1000]
    - [learner_rollouts, 2772.300929, 111949.3537, 1000]
    - [learner_rollouts, 2110.915775, 100476.2423, 1000]
    - [learner_rollouts, 2071.337622, 97586.00731, 1000]
    - [learner_rollouts, 2184.987916, 100772.6873, 1000]
    - [learner_rollouts, 2277.215313, 102703.947, 1000]
wasserstein:
  w1: 0.6447010877
  w2: 0.7378526652
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 26576
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 28.7180263

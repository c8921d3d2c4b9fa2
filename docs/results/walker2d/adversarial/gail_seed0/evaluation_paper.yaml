# treward evaluate --reward runs/walker_gail_s0/discriminator.bin --policy runs/walker_gail_s0/policy.bin --bag walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: GAIL discriminator D(s, s'), MLP 34-64-64-1, reward -log(1 - D), 6465 parameters
reward_parameters: 6465
config:
  protocol: paper
  episodes: 5
  seeds: 1
  seed_base: 3000000
  correlation_trajectories: 150
  wasserstein_states: 1000
  wasserstein_seed: 0
  max_episode_steps: 1000
  terminate_when_unhealthy: false
  actions: stochastic
learner:
  policy_file: runs/walker_gail_s0/policy.bin
  pooled:
    episodes: 5
    return_mean: 3990.913169
    return_std: 29.75571156
    mean_x_velocity: 2.994041493
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 3990.913169
        return_std: 29.75571156
        mean_x_velocity: 2.994041493
        mean_length: 1000
        returns: [3950.777805, 3993.906481, 4020.445629, 4025.589353, 3963.846575]
        x_velocities: [2.953965523, 2.997061408, 3.023507574, 3.028672721, 2.967000239]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/walker2d_expert.bin
  pooled:
    episodes: 5
    return_mean: 3922.563306
    return_std: 128.7411629
    mean_x_velocity: 2.934419496
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 3922.563306
        return_std: 128.7411629
        mean_x_velocity: 2.934419496
        mean_length: 1000
        returns: [3967.516169, 3977.583326, 3974.111679, 4025.25, 3668.355358]
        x_velocities: [2.970523203, 2.980584019, 2.977105562, 3.02824487, 2.715639827]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 150
  return_mean: 3757.410198
  return_std: 795.5161356
expert_reference: expert_demos
expert_return: 3757.410198
return_ratio: 1.062144658
correlation:
  pearson: -0.4487295248
  pearson_without_learner: -0.2820796237
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's (s, s') pairs of the GAIL reward -log(1 - D(s, s'))
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 1121.537531, 1000]
    - [expert_policy_rollouts, 4050.522506, 1071.536806, 1000]
    - [expert_policy_rollouts, 4010.569142, 1130.176778, 1000]
    - [expert_policy_rollouts, 4047.351904, 1109.875885, 1000]
    - [expert_policy_rollouts, 328.8863782, 2834.064562, 1000]
    - [expert_policy_rollouts, 3809.318722, 1015.740102, 1000]
    - [expert_policy_rollouts, 3953.900277, 1000.889444, 1000]
    - [expert_policy_rollouts, 4059.816216, 1174.026967, 1000]
    - [expert_policy_rollouts, 3920.216514, 1079.238848, 1000]
    - [expert_policy_rollouts, -2.757472406, 2853.778072, 1000]
    - [expert_policy_rollouts, 4013.680264, 1124.046918, 1000]
    - [expert_policy_rollouts, 3974.038183, 1226.318073, 1000]
    - [expert_policy_rollouts, 4011.498884, 1063.737951, 1000]
    - [expert_policy_rollouts, 3944.35213, 1102.654997, 1000]
    - [expert_policy_rollouts, 3895.089067, 1026.982684, 1000]
    - [expert_policy_rollouts, 3852.025176, 1074.971265, 1000]
    - [expert_policy_rollouts, 3985.930231, 1192.005888, 1000]
    - [expert_policy_rollouts, 3933.24386, 1048.042074, 1000]
    - [expert_policy_rollouts, 3948.465411, 1089.893091, 1000]
    - [expert_policy_rollouts, 122.7382898, 2739.550687, 1000]
    - [expert_policy_rollouts, 3961.050537, 1125.489856, 1000]
    - [expert_policy_rollouts, 3967.605994, 1084.379342, 1000]
    - [expert_policy_rollouts, 4025.30083, 1147.281854, 1000]
    - [expert_policy_rollouts, 4038.710449, 1071.446117, 1000]
    - [expert_policy_rollouts, 3841.864613, 1113.412494, 1000]
    - [expert_policy_rollouts, 3983.674712, 1024.89321, 1000]
    - [expert_policy_rollouts, 3308.229192, 1049.998511, 1000]
    - [expert_policy_rollouts, 219.944023, 2571.473209, 1000]
    - [expert_policy_rollouts, 3982.719011, 1224.447239, 1000]
    - [expert_policy_rollouts, 3763.879409, 1129.63354, 1000]
    - [expert_policy_rollouts, 3990.146662, 1201.687542, 1000]
    - [expert_policy_rollouts, 90.78321268, 2724.552302, 1000]
    - [expert_policy_rollouts, 3975.686563, 1213.075254, 1000]
    - [expert_policy_rollouts, 3939.644988, 1123.345552, 1000]
    - [expert_policy_rollouts, 4021.606339, 1151.243634, 1000]
    - [expert_policy_rollouts, 3863.536949, 991.8852191, 1000]
    - [expert_policy_rollouts, 3887.758608, 1122.473263, 1000]
    - [expert_policy_rollouts, 4052.26412, 1201.011227, 1000]
    - [expert_policy_rollouts, 3946.702148, 1121.835311, 1000]
    - [expert_policy_rollouts, 4035.719208, 1090.187712, 1000]
    - [expert_policy_rollouts, 4089.728085, 1101.691564, 1000]
    - [expert_policy_rollouts, 4035.218804, 1097.689568, 1000]
    - [expert_policy_rollouts, 4031.727799, 1021.738449, 1000]
    - [expert_policy_rollouts, 4036.115469, 1161.198662, 1000]
    - [expert_policy_rollouts, 3646.560069, 974.6677741, 1000]
    - [expert_policy_rollouts, 3977.885922, 1080.711337, 1000]
    - [expert_policy_rollouts, 4031.24677, 1197.755372, 1000]
    - [expert_policy_rollouts, 3952.984449, 1075.083898, 1000]
    - [expert_policy_rollouts, 4007.579286, 1059.385774, 1000]
    - [expert_policy_rollouts, 3952.079269, 1240.481359, 1000]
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
    - [learner_rollouts, 4030.361872, 751.4961363, 1000]
    - [learner_rollouts, 3958.626609, 817.1668135, 1000]
    - [learner_rollouts, 2277.180359, 1612.755195, 1000]
    - [learner_rollouts, 3884.905084, 832.0923414, 1000]
    - [learner_rollouts, 4042.031953, 763.0297032, 1000]
    - [learner_rollouts, 4036.503221, 810.7288185, 1000]
    - [learner_rollouts, 3913.769582, 771.9589464, 1000]
    - [learner_rollouts, 3975.522326, 790.5606744, 1000]
    - [learner_rollouts, 3968.756413, 753.3410501, 1000]
    - [learner_rollouts, 3995.771524, 784.5996124, 1000]
    - [learner_rollouts, 3707.206105, 835.1777862, 1000]
    - [learner_rollouts, 3486.218599, 959.4819075, 1000]
    - [learner_rollouts, 3953.250176, 852.4356993, 1000]
    - [learner_rollouts, 4066.042133, 708.9445139, 1000]
    - [learner_rollouts, 4007.792986, 855.7708786, 1000]
    - [learner_rollouts, 4022.700197, 776.2241705, 1000]
    - [learner_rollouts, 4004.695524, 882.7320968, 1000]
    - [learner_rollouts, 4000.683221, 772.2024028, 1000]
    - [learner_rollouts, 4069.957946, 708.7160226, 1000]
    - [learner_rollouts, 3960.316268, 833.2627499, 1000]
    - [learner_rollouts, 4024.647145, 815.6240593, 1000]
    - [learner_rollouts, 4016.905421, 797.6141396, 1000]
    - [learner_rollouts, 4010.037274, 837.2843262, 1000]
    - [learner_rollouts, 3963.916348, 797.3831358, 1000]
    - [learner_rollouts, 4056.191349, 724.1293123, 1000]
    - [learner_rollouts, 4044.150817, 793.0860472, 1000]
    - [learner_rollouts, 3917.346132, 846.2418428, 1000]
    - [learner_rollouts, 3987.325975, 762.3742643, 1000]
    - [learner_rollouts, 4027.22099, 806.3209827, 1000]
    - [learner_rollouts, 3988.348211, 789.2730847, 1000]
    - [learner_rollouts, 3967.968277, 791.0131613, 1000]
    - [learner_rollouts, 3895.033832, 854.012536, 1000]
    - [learner_rollouts, 3959.12316, 839.7344048, 1000]
    - [learner_rollouts, 3863.454181, 788.1954364, 1000]
    - [learner_rollouts, 4049.863563, 795.4181299, 1000]
    - [learner_rollouts, 4035.932797, 774.9539689, 1000]
    - [learner_rollouts, 4069.293976, 777.2508146, 1000]
    - [learner_rollouts, 4001.052576, 739.675204, 1000]
    - [learner_rollouts, 4007.074454, 860.5026406, 1000]
    - [learner_rollouts, 3894.137982, 912.0644924, 1000]
    - [learner_rollouts, 3985.840614, 830.3694328, 1000]
    - [learner_rollouts, 4012.1921, 775.9778255, 1000]
    - [learner_rollouts, 4027.814001, 759.4635604, 1000]
    - [learner_rollouts, 3488.109936, 959.0311301, 1000]
    - [learner_rollouts, 4051.63797, 748.6081094, 1000]
    - [learner_rollouts, 1685.945851, 2010.677982, 1000]
    - [learner_rollouts, 4037.452499, 725.5577856, 1000]
    - [learner_rollouts, 4029.491184, 799.71666, 1000]
    - [learner_rollouts, 4030.706921, 773.6293851, 1000]
    - [learner_rollouts, 2699.587466, 1498.718196, 1000]
wasserstein:
  w1: 1.524661111
  w2: 2.690752715
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std (the discriminator's standardisation)
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 10.8488779

# treward evaluate --reward runs/norm_walker_s0/reward.yaml --policy runs/norm_walker_s0/policy.bin --bag walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 153.3*rootx_vel + 3.601*rootz_vel - 0.8603*rooty_vel + 35.79*rootx_vel*rootz_vel + 1.746*rootx_vel*rooty_vel + 67.91*rootz_vel*rooty_vel + 395.1*rootx_vel*rootz_vel*rooty_vel - 10.06*foot_left_joint - 136.5*foot_left_joint*rootx_vel + 105.9*rootz - 0.4789*thigh_joint_vel + 3.751*foot_left_joint_vel + 0.7368*rootz*thigh_joint_vel + 10.79*rootz*foot_left_joint_vel - 12.25*thigh_joint_vel*foot_left_joint_vel - 34.74*rootz*thigh_joint_vel*foot_left_joint_vel
reward_parameters: 16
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
  policy_file: runs/norm_walker_s0/policy.bin
  pooled:
    episodes: 5
    return_mean: 1719.227838
    return_std: 400.4893471
    mean_x_velocity: 0.8491156042
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 1719.227838
        return_std: 400.4893471
        mean_x_velocity: 0.8491156042
        mean_length: 1000
        returns: [1023.050291, 1583.038827, 1784.180601, 2097.141018, 2108.728453]
        x_velocities: [0.6103944102, 0.63617576, 0.7871263452, 1.100133497, 1.111748009]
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
return_ratio: 0.4575566008
correlation:
  pearson: 0.9549098926
  pearson_without_learner: 0.9926226539
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 96367.24141, 1000]
    - [expert_policy_rollouts, 4050.522506, 96909.84867, 1000]
    - [expert_policy_rollouts, 4010.569142, 97403.24603, 1000]
    - [expert_policy_rollouts, 4047.351904, 97226.67742, 1000]
    - [expert_policy_rollouts, 328.8863782, 15889.90329, 1000]
    - [expert_policy_rollouts, 3809.318722, 95396.42705, 1000]
    - [expert_policy_rollouts, 3953.900277, 96179.99435, 1000]
    - [expert_policy_rollouts, 4059.816216, 97841.32645, 1000]
    - [expert_policy_rollouts, 3920.216514, 94942.20007, 1000]
    - [expert_policy_rollouts, -2.757472406, 12660.92129, 1000]
    - [expert_policy_rollouts, 4013.680264, 97576.50842, 1000]
    - [expert_policy_rollouts, 3974.038183, 95883.77942, 1000]
    - [expert_policy_rollouts, 4011.498884, 97240.28387, 1000]
    - [expert_policy_rollouts, 3944.35213, 95950.0695, 1000]
    - [expert_policy_rollouts, 3895.089067, 92802.35465, 1000]
    - [expert_policy_rollouts, 3852.025176, 94410.79795, 1000]
    - [expert_policy_rollouts, 3985.930231, 96746.29719, 1000]
    - [expert_policy_rollouts, 3933.24386, 94049.77736, 1000]
    - [expert_policy_rollouts, 3948.465411, 95707.84887, 1000]
    - [expert_policy_rollouts, 122.7382898, 15805.37028, 1000]
    - [expert_policy_rollouts, 3961.050537, 96673.12102, 1000]
    - [expert_policy_rollouts, 3967.605994, 96860.50527, 1000]
    - [expert_policy_rollouts, 4025.30083, 97268.96857, 1000]
    - [expert_policy_rollouts, 4038.710449, 97348.856, 1000]
    - [expert_policy_rollouts, 3841.864613, 95040.69677, 1000]
    - [expert_policy_rollouts, 3983.674712, 97059.30491, 1000]
    - [expert_policy_rollouts, 3308.229192, 81593.99961, 1000]
    - [expert_policy_rollouts, 219.944023, 19257.74912, 1000]
    - [expert_policy_rollouts, 3982.719011, 96479.55752, 1000]
    - [expert_policy_rollouts, 3763.879409, 93506.98645, 1000]
    - [expert_policy_rollouts, 3990.146662, 96553.40977, 1000]
    - [expert_policy_rollouts, 90.78321268, 16591.66604, 1000]
    - [expert_policy_rollouts, 3975.686563, 96714.19622, 1000]
    - [expert_policy_rollouts, 3939.644988, 96375.01528, 1000]
    - [expert_policy_rollouts, 4021.606339, 97053.2385, 1000]
    - [expert_policy_rollouts, 3863.536949, 94841.56896, 1000]
    - [expert_policy_rollouts, 3887.758608, 95421.91175, 1000]
    - [expert_policy_rollouts, 4052.26412, 97237.00841, 1000]
    - [expert_policy_rollouts, 3946.702148, 96499.60495, 1000]
    - [expert_policy_rollouts, 4035.719208, 97610.74381, 1000]
    - [expert_policy_rollouts, 4089.728085, 97978.31747, 1000]
    - [expert_policy_rollouts, 4035.218804, 97550.70362, 1000]
    - [expert_policy_rollouts, 4031.727799, 97163.56834, 1000]
    - [expert_policy_rollouts, 4036.115469, 97239.50411, 1000]
    - [expert_policy_rollouts, 3646.560069, 89935.6291, 1000]
    - [expert_policy_rollouts, 3977.885922, 96501.90146, 1000]
    - [expert_policy_rollouts, 4031.24677, 96839.64747, 1000]
    - [expert_policy_rollouts, 3952.984449, 96857.68397, 1000]
    - [expert_policy_rollouts, 4007.579286, 97037.7866, 1000]
    - [expert_policy_rollouts, 3952.079269, 96225.80734, 1000]
    - [non_expert_demos, 1120.359104, 33994.83032, 1000]
    - [non_expert_demos, 278.0873761, 25851.95959, 1000]
    - [non_expert_demos, 943.4826739, 36923.0089, 1000]
    - [non_expert_demos, 1664.709049, 42782.25256, 1000]
    - [non_expert_demos, 904.8202862, 25179.13675, 1000]
    - [non_expert_demos, 703.5976451, 23341.1792, 1000]
    - [non_expert_demos, 57.64397279, 16063.45535, 1000]
    - [non_expert_demos, 1178.809541, 41867.13726, 1000]
    - [non_expert_demos, 983.7467352, 34720.33557, 1000]
    - [non_expert_demos, 159.695959, 23020.30053, 1000]
    - [non_expert_demos, 854.2715026, 32431.26361, 1000]
    - [non_expert_demos, 1263.081185, 37502.12508, 1000]
    - [non_expert_demos, 790.5053699, 26433.16411, 1000]
    - [non_expert_demos, 864.2927702, 23152.37993, 1000]
    - [non_expert_demos, 680.0138701, 21841.34965, 1000]
    - [non_expert_demos, 1306.722745, 39710.7255, 1000]
    - [non_expert_demos, 831.3384096, 31408.15533, 1000]
    - [non_expert_demos, 1011.817843, 29270.29458, 1000]
    - [non_expert_demos, 976.5769086, 26307.74892, 1000]
    - [non_expert_demos, 1313.924461, 40423.9297, 1000]
    - [non_expert_demos, 950.5543833, 31613.21572, 1000]
    - [non_expert_demos, 886.2406551, 38499.37983, 1000]
    - [non_expert_demos, 909.4759795, 32571.18056, 1000]
    - [non_expert_demos, 694.931311, 26583.41046, 1000]
    - [non_expert_demos, 1028.806988, 30512.89691, 1000]
    - [non_expert_demos, 1031.115207, 46769.88889, 1000]
    - [non_expert_demos, 875.0306982, 23540.94692, 1000]
    - [non_expert_demos, 887.1259189, 25377.61415, 1000]
    - [non_expert_demos, 1163.803653, 31092.00761, 1000]
    - [non_expert_demos, 883.1051273, 30939.3708, 1000]
    - [non_expert_demos, 804.2867271, 24043.24237, 1000]
    - [non_expert_demos, 522.3901396, 29698.69538, 1000]
    - [non_expert_demos, 228.4655711, 27416.24227, 1000]
    - [non_expert_demos, 83.27403145, 25756.15388, 1000]
    - [non_expert_demos, 183.4977151, 23558.83192, 1000]
    - [non_expert_demos, 865.8041401, 25367.63214, 1000]
    - [non_expert_demos, 924.2214697, 23062.43471, 1000]
    - [non_expert_demos, 443.7344638, 31592.74706, 1000]
    - [non_expert_demos, 219.4157856, 24757.04557, 1000]
    - [non_expert_demos, 722.5765014, 23462.91494, 1000]
    - [non_expert_demos, 821.9534999, 36046.03862, 1000]
    - [non_expert_demos, 995.8941649, 25886.00852, 1000]
    - [non_expert_demos, 917.2041509, 26646.44338, 1000]
    - [non_expert_demos, 1038.934101, 31893.08574, 1000]
    - [non_expert_demos, 1173.567872, 29942.34069, 1000]
    - [non_expert_demos, 543.2635738, 22432.17274, 1000]
    - [non_expert_demos, 914.2767352, 28194.19045, 1000]
    - [non_expert_demos, 817.162339, 32626.86843, 1000]
    - [non_expert_demos, 1190.050936, 32018.20387, 1000]
    - [non_expert_demos, 761.1889444, 33706.42971, 1000]
    - [learner_rollouts, 1777.592085, 70624.88556, 1000]
    - [learner_rollouts, 441.9429817, 26606.6817, 1000]
    - [learner_rollouts, 2100.956821, 75168.59399, 1000]
    - [learner_rollouts, 1881.525521, 71223.37498, 1000]
    - [learner_rollouts, 1819.258293, 64926.62796, 1000]
    - [learner_rollouts, 1871.59514, 70924.64722, 1000]
    - [learner_rollouts, 2043.09677, 72970.31132, 1000]
    - [learner_rollouts, 398.817876, 29212.54187, 1000]
    - [learner_rollouts, 1944.968889, 71504.73119, 1000]
    - [learner_rollouts, 495.2758167, 33631.00551, 1000]
    - [learner_rollouts, 1984.067314, 73273.4449, 1000]
    - [learner_rollouts, 690.5767688, 40340.09264, 1000]
    - [learner_rollouts, 1563.219293, 66355.42675, 1000]
    - [learner_rollouts, 1936.986881, 71045.26037, 1000]
    - [learner_rollouts, 2033.208433, 74568.48123, 1000]
    - [learner_rollouts, 1855.639037, 72426.3789, 1000]
    - [learner_rollouts, 1737.256238, 68917.83943, 1000]
    - [learner_rollouts, 2049.613437, 75731.13684, 1000]
    - [learner_rollouts, 1991.662732, 72744.67507, 1000]
    - [learner_rollouts, 2081.123872, 75641.91059, 1000]
    - [learner_rollouts, 1991.00158, 74110.2617, 1000]
    - [learner_rollouts, 1940.653476, 73277.17961, 1000]
    - [learner_rollouts, 2085.312015, 75065.16657, 1000]
    - [learner_rollouts, 1677.993561, 68100.22117, 1000]
    - [learner_rollouts, 454.370411, 27023.37704, 1000]
    - [learner_rollouts, 191.8030055, 25081.18273, 1000]
    - [learner_rollouts, 1047.527201, 44044.51706, 1000]
    - [learner_rollouts, 1806.378082, 71080.94115, 1000]
    - [learner_rollouts, 2230.295765, 78505.69529, 1000]
    - [learner_rollouts, 2050.191429, 73996.97962, 1000]
    - [learner_rollouts, 1950.164141, 70818.9237, 1000]
    - [learner_rollouts, 2108.444359, 75453.51915, 1000]
    - [learner_rollouts, 2294.044134, 77300.33177, 1000]
    - [learner_rollouts, 1204.078837, 52315.51543, 1000]
    - [learner_rollouts, 2052.499037, 73479.66721, 1000]
    - [learner_rollouts, 1989.987678, 71250.05655, 1000]
    - [learner_rollouts, 2225.018124, 77816.78957, 1000]
    - [learner_rollouts, 1898.684902, 72336.15571, 1000]
    - [learner_rollouts, 1604.932077, 66253.48254, 1000]
    - [learner_rollouts, 1972.524713, 71599.78509, 1000]
    - [learner_rollouts, 2074.383969, 74084.93264, 1000]
    - [learner_rollouts, 2188.723433, 76347.67097, 1000]
    - [learner_rollouts, 1888.079888, 70719.77228, 1000]
    - [learner_rollouts, 1742.186177, 60897.76287, 1000]
    - [learner_rollouts, 378.1960134, 22221.19774, 1000]
    - [learner_rollouts, 1969.053777, 72198.8841, 1000]
    - [learner_rollouts, 1627.828399, 57372.22776, 1000]
    - [learner_rollouts, 1574.646918, 53939.39613, 1000]
    - [learner_rollouts, 1877.666857, 71106.72063, 1000]
    - [learner_rollouts, 1251.22466, 48650.58132, 1000]
wasserstein:
  w1: 0.7017614338
  w2: 0.7834259781
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 10.89153882

# treward evaluate --reward runs/norm_walker_s0/reward.yaml --policy runs/norm_walker_s0/policy.bin --bag walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 153.3*rootx_vel + 3.601*rootz_vel - 0.8603*rooty_vel + 35.79*rootx_vel*rootz_vel + 1.746*rootx_vel*rooty_vel + 67.91*rootz_vel*rooty_vel + 395.1*rootx_vel*rootz_vel*rooty_vel - 10.06*foot_left_joint - 136.5*foot_left_joint*rootx_vel + 105.9*rootz - 0.4789*thigh_joint_vel + 3.751*foot_left_joint_vel + 0.7368*rootz*thigh_joint_vel + 10.79*rootz*foot_left_joint_vel - 12.25*thigh_joint_vel*foot_left_joint_vel - 34.74*rootz*thigh_joint_vel*foot_left_joint_vel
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
  policy_file: runs/norm_walker_s0/policy.bin
  pooled:
    episodes: 30
    return_mean: 1891.041372
    return_std: 395.2339239
    mean_x_velocity: 0.9742502858
    mean_length: 950.4666667
  std_of_seed_means: 99.95861478
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2024.540801
        return_std: 101.8709016
        mean_x_velocity: 1.027376629
        mean_length: 1000
        returns: [2053.521924, 2239.752142, 2010.860729, 1999.400636, 2006.729472, 1883.50423, 2079.062024, 1864.624844, 2002.426471, 2105.525542]
        x_velocities: [1.05625547, 1.242603563, 1.013728706, 1.002172628, 1.009548291, 0.8863077872, 1.081901885, 0.8674615455, 1.005376178, 1.108410241]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1784.029842
        return_std: 501.032141
        mean_x_velocity: 0.9671125863
        mean_length: 898.2
        returns: [2001.661442, 2039.406003, 2179.052088, 1844.428395, 499.7071097, 1227.790459, 2085.66151, 2083.130897, 1781.228628, 2098.231885]
        x_velocities: [1.004557097, 1.042192708, 1.18196973, 1.018550608, 0.807066217, 0.55701995, 1.08862382, 1.085829213, 0.7840756535, 1.101240866]
        lengths: [1000, 1000, 1000, 915, 277, 790, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1864.553474
        return_std: 421.0029725
        mean_x_velocity: 0.9282616418
        mean_length: 953.2
        returns: [691.5000282, 1988.187613, 1677.620692, 2240.084382, 2209.682802, 2066.723227, 2009.653258, 1993.608331, 1941.930571, 1826.543835]
        x_velocities: [0.302948212, 0.9909382851, 0.6804780321, 1.24302033, 1.212569962, 1.069672243, 1.012444448, 0.9963532848, 0.9448337166, 0.8293579054]
        lengths: [532, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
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
return_ratio: 0.5032831851
correlation:
  pearson: 0.9480167268
  pearson_without_learner: 0.9928685082
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 97590.59756, 1000]
    - [expert_policy_rollouts, 4048.83688, 97881.27692, 1000]
    - [expert_policy_rollouts, 4053.739877, 98072.42168, 1000]
    - [expert_policy_rollouts, 3987.177222, 96827.13168, 1000]
    - [expert_policy_rollouts, 4065.961421, 97900.71205, 1000]
    - [expert_policy_rollouts, 4028.249693, 97529.41456, 1000]
    - [expert_policy_rollouts, 3982.894051, 97268.49531, 1000]
    - [expert_policy_rollouts, 4002.251265, 97144.51384, 1000]
    - [expert_policy_rollouts, 4014.063106, 97268.68746, 1000]
    - [expert_policy_rollouts, 4052.409166, 97678.5644, 1000]
    - [expert_policy_rollouts, 3962.09528, 96741.33869, 1000]
    - [expert_policy_rollouts, 4063.423989, 97891.72672, 1000]
    - [expert_policy_rollouts, 4010.436724, 97536.75787, 1000]
    - [expert_policy_rollouts, 3930.593707, 96737.5028, 1000]
    - [expert_policy_rollouts, 4070.143932, 97869.50808, 1000]
    - [expert_policy_rollouts, 4016.739864, 97140.33985, 1000]
    - [expert_policy_rollouts, 3961.943453, 96600.20927, 1000]
    - [expert_policy_rollouts, 4006.988812, 97359.18103, 1000]
    - [expert_policy_rollouts, 4045.281598, 97788.73799, 1000]
    - [expert_policy_rollouts, 4100.162949, 98481.60605, 1000]
    - [expert_policy_rollouts, 3956.858125, 96924.22679, 1000]
    - [expert_policy_rollouts, 4035.380463, 97469.18737, 1000]
    - [expert_policy_rollouts, 4046.900368, 97409.66463, 1000]
    - [expert_policy_rollouts, 4051.313586, 97966.0715, 1000]
    - [expert_policy_rollouts, 4014.125316, 97011.86232, 1000]
    - [expert_policy_rollouts, 4092.590881, 98255.92232, 1000]
    - [expert_policy_rollouts, 4025.654182, 97687.27337, 1000]
    - [expert_policy_rollouts, 4041.784137, 97507.11631, 1000]
    - [expert_policy_rollouts, 4029.548184, 97305.35638, 1000]
    - [expert_policy_rollouts, 4052.981994, 97761.32939, 1000]
    - [expert_policy_rollouts, 4033.013824, 97468.63736, 1000]
    - [expert_policy_rollouts, 4046.21099, 97891.58129, 1000]
    - [expert_policy_rollouts, 4001.231432, 97407.6748, 1000]
    - [expert_policy_rollouts, 4016.972984, 97329.16616, 1000]
    - [expert_policy_rollouts, 4044.068936, 97852.85495, 1000]
    - [expert_policy_rollouts, 3979.044438, 96442.33355, 1000]
    - [expert_policy_rollouts, 4005.635159, 97087.13871, 1000]
    - [expert_policy_rollouts, 4065.203026, 98162.64753, 1000]
    - [expert_policy_rollouts, 3986.72055, 96953.67499, 1000]
    - [expert_policy_rollouts, 4004.530761, 97210.65355, 1000]
    - [expert_policy_rollouts, 3989.665755, 96596.1697, 1000]
    - [expert_policy_rollouts, 4016.834086, 96872.94403, 1000]
    - [expert_policy_rollouts, 4002.071921, 96822.94736, 1000]
    - [expert_policy_rollouts, 4096.994205, 98653.098, 1000]
    - [expert_policy_rollouts, 4064.99352, 98031.90433, 1000]
    - [expert_policy_rollouts, 4049.110631, 97652.24517, 1000]
    - [expert_policy_rollouts, 4070.198575, 98054.72569, 1000]
    - [expert_policy_rollouts, 3987.933218, 96764.72723, 1000]
    - [expert_policy_rollouts, 3994.965658, 97067.68359, 1000]
    - [expert_policy_rollouts, 4056.674163, 97929.0704, 1000]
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
    - [learner_rollouts, 1889.280047, 71815.87485, 1000]
    - [learner_rollouts, 2113.249142, 75375.19017, 1000]
    - [learner_rollouts, 199.958772, 11339.30279, 205]
    - [learner_rollouts, 1943.238423, 72277.10979, 1000]
    - [learner_rollouts, 2166.117317, 76837.43958, 1000]
    - [learner_rollouts, 1772.783585, 72173.52003, 1000]
    - [learner_rollouts, 2252.186704, 78641.65622, 1000]
    - [learner_rollouts, 2053.686668, 73315.81971, 1000]
    - [learner_rollouts, 2041.622846, 74953.36769, 1000]
    - [learner_rollouts, 1675.467612, 68425.59244, 1000]
    - [learner_rollouts, 2026.156653, 74713.5113, 1000]
    - [learner_rollouts, 2106.63075, 75687.70145, 1000]
    - [learner_rollouts, 1873.177572, 72261.90512, 1000]
    - [learner_rollouts, 1777.285403, 69488.1929, 1000]
    - [learner_rollouts, 2056.758682, 75247.78985, 1000]
    - [learner_rollouts, 2058.17983, 76080.40445, 1000]
    - [learner_rollouts, 2112.366008, 74673.92374, 1000]
    - [learner_rollouts, 2186.542006, 77444.84155, 1000]
    - [learner_rollouts, 2003.817023, 72776.78018, 1000]
    - [learner_rollouts, 1897.906518, 72451.48773, 1000]
    - [learner_rollouts, 2094.830281, 76465.92198, 1000]
    - [learner_rollouts, 2228.85691, 75986.37196, 1000]
    - [learner_rollouts, 208.0849366, 13081.28246, 225]
    - [learner_rollouts, 2109.598171, 77029.21722, 1000]
    - [learner_rollouts, 1936.143742, 72874.76134, 1000]
    - [learner_rollouts, 1468.65531, 65234.30286, 1000]
    - [learner_rollouts, 2108.508741, 75850.02535, 1000]
    - [learner_rollouts, 1988.303335, 72665.15715, 1000]
    - [learner_rollouts, 2223.494965, 76956.03746, 1000]
    - [learner_rollouts, 2123.343499, 74537.63792, 1000]
    - [learner_rollouts, 1854.164715, 71426.103, 1000]
    - [learner_rollouts, 1745.407195, 67460.32597, 1000]
    - [learner_rollouts, 2146.256674, 76104.50376, 1000]
    - [learner_rollouts, 1817.480903, 69718.82294, 1000]
    - [learner_rollouts, 303.6886459, 19125.72579, 323]
    - [learner_rollouts, 2153.587477, 75442.55656, 1000]
    - [learner_rollouts, 1975.269453, 74939.04091, 1000]
    - [learner_rollouts, 2098.829211, 75937.02101, 1000]
    - [learner_rollouts, 1677.955961, 69598.53962, 1000]
    - [learner_rollouts, 2566.989961, 78579.15388, 1000]
    - [learner_rollouts, 1683.234095, 68084.33736, 1000]
    - [learner_rollouts, 2118.337115, 76450.98279, 1000]
    - [learner_rollouts, 94.58232133, 8791.879681, 159]
    - [learner_rollouts, 2030.381732, 75184.08884, 1000]
    - [learner_rollouts, 1890.200427, 71041.6266, 1000]
    - [learner_rollouts, 2127.702519, 75042.04634, 1000]
    - [learner_rollouts, 653.8348498, 21576.11063, 303]
    - [learner_rollouts, 1714.754907, 70179.13681, 1000]
    - [learner_rollouts, 1850.523991, 72843.31446, 1000]
    - [learner_rollouts, 2060.015498, 74420.86556, 1000]
wasserstein:
  w1: 0.655479823
  w2: 0.7241118043
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 28514
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 15.31896548

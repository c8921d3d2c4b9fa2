# treward evaluate --reward runs/walker_long_s2/reward.yaml --policy runs/walker_long_s2/policy.bin --bag walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 207.4*rootx_vel + 4.302*rootz_vel - 1.701*rooty_vel + 48.04*rootx_vel*rootz_vel - 18.56*rootx_vel*rooty_vel + 109.9*rootz_vel*rooty_vel + 618.3*rootx_vel*rootz_vel*rooty_vel - 10.07*foot_left_joint - 176.9*foot_left_joint*rootx_vel + 127.2*rootz - 1.344*thigh_joint_vel + 6.873*foot_left_joint_vel - 1.715*rootz*thigh_joint_vel + 19.93*rootz*foot_left_joint_vel - 24.03*thigh_joint_vel*foot_left_joint_vel - 67.85*rootz*thigh_joint_vel*foot_left_joint_vel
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
  policy_file: runs/walker_long_s2/policy.bin
  pooled:
    episodes: 30
    return_mean: 2502.716765
    return_std: 963.5897194
    mean_x_velocity: 1.671385702
    mean_length: 878.7
  std_of_seed_means: 240.2213496
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2163.201127
        return_std: 1176.857717
        mean_x_velocity: 1.487943626
        mean_length: 769.9
        returns: [2812.615245, 2610.870708, 2816.246122, 836.0937087, 2907.796176, 103.0450478, 3056.632533, 264.1432633, 2979.450777, 3245.117693]
        x_velocities: [1.815939013, 1.614283117, 1.819685748, 1.153090839, 1.911057108, -0.02453289233, 2.059989403, 0.2985299872, 1.982769989, 2.248623948]
        lengths: [1000, 1000, 1000, 389, 1000, 106, 1000, 204, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2682.784477
        return_std: 858.3468806
        mean_x_velocity: 1.782876812
        mean_length: 919.4
        returns: [2228.658981, 3194.83678, 2936.641822, 3247.390024, 2975.745901, 3104.637105, 3007.872939, 2932.206371, 2967.24314, 232.6117046]
        x_velocities: [1.232063286, 2.198346937, 1.939963607, 2.250939596, 1.979073185, 2.108138491, 2.011216273, 1.935498268, 1.970667611, 0.2028608711]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 194]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2662.164692
        return_std: 700.4592049
        mean_x_velocity: 1.743336667
        mean_length: 946.8
        returns: [2632.926716, 3125.769424, 3020.979717, 3081.621113, 2371.438423, 3147.07125, 2885.149073, 683.2205236, 2977.104224, 2696.366452]
        x_velocities: [1.636416888, 2.157688149, 2.024384551, 2.084930785, 1.374805404, 2.150489662, 1.888569164, 0.435693824, 1.980556183, 1.69983206]
        lengths: [1000, 991, 1000, 1000, 1000, 1000, 1000, 477, 1000, 1000]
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
return_ratio: 0.6660749381
correlation:
  pearson: 0.9905289737
  pearson_without_learner: 0.9936453282
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 124836.8757, 1000]
    - [expert_policy_rollouts, 4048.83688, 125092.6822, 1000]
    - [expert_policy_rollouts, 4053.739877, 125331.616, 1000]
    - [expert_policy_rollouts, 3987.177222, 123716.8799, 1000]
    - [expert_policy_rollouts, 4065.961421, 125029.1466, 1000]
    - [expert_policy_rollouts, 4028.249693, 124675.5734, 1000]
    - [expert_policy_rollouts, 3982.894051, 124404.4214, 1000]
    - [expert_policy_rollouts, 4002.251265, 124163.8827, 1000]
    - [expert_policy_rollouts, 4014.063106, 124269.7201, 1000]
    - [expert_policy_rollouts, 4052.409166, 124804.8244, 1000]
    - [expert_policy_rollouts, 3962.09528, 123651.4934, 1000]
    - [expert_policy_rollouts, 4063.423989, 125028.8185, 1000]
    - [expert_policy_rollouts, 4010.436724, 124592.7792, 1000]
    - [expert_policy_rollouts, 3930.593707, 123647.0528, 1000]
    - [expert_policy_rollouts, 4070.143932, 125049.8887, 1000]
    - [expert_policy_rollouts, 4016.739864, 124170.3745, 1000]
    - [expert_policy_rollouts, 3961.943453, 123507.3387, 1000]
    - [expert_policy_rollouts, 4006.988812, 124499.7474, 1000]
    - [expert_policy_rollouts, 4045.281598, 124917.9652, 1000]
    - [expert_policy_rollouts, 4100.162949, 125799.2866, 1000]
    - [expert_policy_rollouts, 3956.858125, 123923.6987, 1000]
    - [expert_policy_rollouts, 4035.380463, 124597.4965, 1000]
    - [expert_policy_rollouts, 4046.900368, 124407.4153, 1000]
    - [expert_policy_rollouts, 4051.313586, 125232.3972, 1000]
    - [expert_policy_rollouts, 4014.125316, 124019.7952, 1000]
    - [expert_policy_rollouts, 4092.590881, 125560.3263, 1000]
    - [expert_policy_rollouts, 4025.654182, 124920.6385, 1000]
    - [expert_policy_rollouts, 4041.784137, 124577.2677, 1000]
    - [expert_policy_rollouts, 4029.548184, 124274.6454, 1000]
    - [expert_policy_rollouts, 4052.981994, 124992.4427, 1000]
    - [expert_policy_rollouts, 4033.013824, 124650.2398, 1000]
    - [expert_policy_rollouts, 4046.21099, 125234.7779, 1000]
    - [expert_policy_rollouts, 4001.231432, 124593.6834, 1000]
    - [expert_policy_rollouts, 4016.972984, 124423.6703, 1000]
    - [expert_policy_rollouts, 4044.068936, 125011.6134, 1000]
    - [expert_policy_rollouts, 3979.044438, 123102.7765, 1000]
    - [expert_policy_rollouts, 4005.635159, 124011.8317, 1000]
    - [expert_policy_rollouts, 4065.203026, 125504.5954, 1000]
    - [expert_policy_rollouts, 3986.72055, 123917.1928, 1000]
    - [expert_policy_rollouts, 4004.530761, 124302.4337, 1000]
    - [expert_policy_rollouts, 3989.665755, 123352.1087, 1000]
    - [expert_policy_rollouts, 4016.834086, 123877.0166, 1000]
    - [expert_policy_rollouts, 4002.071921, 123661.1096, 1000]
    - [expert_policy_rollouts, 4096.994205, 126029.2689, 1000]
    - [expert_policy_rollouts, 4064.99352, 125302.2097, 1000]
    - [expert_policy_rollouts, 4049.110631, 124719.0926, 1000]
    - [expert_policy_rollouts, 4070.198575, 125258.751, 1000]
    - [expert_policy_rollouts, 3987.933218, 123600.1723, 1000]
    - [expert_policy_rollouts, 3994.965658, 124116.9384, 1000]
    - [expert_policy_rollouts, 4056.674163, 125257.0489, 1000]
    - [non_expert_demos, 1120.359104, 41525.56165, 1000]
    - [non_expert_demos, 278.0873761, 31631.60557, 1000]
    - [non_expert_demos, 943.4826739, 46151.94217, 1000]
    - [non_expert_demos, 1664.709049, 53613.89552, 1000]
    - [non_expert_demos, 904.8202862, 31408.6987, 1000]
    - [non_expert_demos, 703.5976451, 28754.5866, 1000]
    - [non_expert_demos, 57.64397279, 19077.66795, 1000]
    - [non_expert_demos, 1178.809541, 51333.03746, 1000]
    - [non_expert_demos, 983.7467352, 43917.78376, 1000]
    - [non_expert_demos, 159.695959, 28313.75304, 1000]
    - [non_expert_demos, 854.2715026, 39374.955, 1000]
    - [non_expert_demos, 1263.081185, 46852.61383, 1000]
    - [non_expert_demos, 790.5053699, 32817.96699, 1000]
    - [non_expert_demos, 864.2927702, 29066.81138, 1000]
    - [non_expert_demos, 680.0138701, 27296.8677, 1000]
    - [non_expert_demos, 1306.722745, 48957.85635, 1000]
    - [non_expert_demos, 831.3384096, 38882.84679, 1000]
    - [non_expert_demos, 1011.817843, 36331.7417, 1000]
    - [non_expert_demos, 976.5769086, 32722.72482, 1000]
    - [non_expert_demos, 1313.924461, 50448.48947, 1000]
    - [non_expert_demos, 950.5543833, 39759.13986, 1000]
    - [non_expert_demos, 886.2406551, 46759.39529, 1000]
    - [non_expert_demos, 909.4759795, 40138.89559, 1000]
    - [non_expert_demos, 694.931311, 32466.56078, 1000]
    - [non_expert_demos, 1028.806988, 37808.66488, 1000]
    - [non_expert_demos, 1031.115207, 57048.28174, 1000]
    - [non_expert_demos, 875.0306982, 29656.71845, 1000]
    - [non_expert_demos, 887.1259189, 31692.39893, 1000]
    - [non_expert_demos, 1163.803653, 39235.20401, 1000]
    - [non_expert_demos, 883.1051273, 38265.19554, 1000]
    - [non_expert_demos, 804.2867271, 30007.55918, 1000]
    - [non_expert_demos, 522.3901396, 36248.19493, 1000]
    - [non_expert_demos, 228.4655711, 33204.55638, 1000]
    - [non_expert_demos, 83.27403145, 31023.49078, 1000]
    - [non_expert_demos, 183.4977151, 28693.55427, 1000]
    - [non_expert_demos, 865.8041401, 31834.51863, 1000]
    - [non_expert_demos, 924.2214697, 28967.64127, 1000]
    - [non_expert_demos, 443.7344638, 38248.1407, 1000]
    - [non_expert_demos, 219.4157856, 30360.29205, 1000]
    - [non_expert_demos, 722.5765014, 29297.58349, 1000]
    - [non_expert_demos, 821.9534999, 44538.64012, 1000]
    - [non_expert_demos, 995.8941649, 32157.35041, 1000]
    - [non_expert_demos, 917.2041509, 33185.86923, 1000]
    - [non_expert_demos, 1038.934101, 39202.11759, 1000]
    - [non_expert_demos, 1173.567872, 37717.21693, 1000]
    - [non_expert_demos, 543.2635738, 27226.40577, 1000]
    - [non_expert_demos, 914.2767352, 34921.04332, 1000]
    - [non_expert_demos, 817.162339, 41058.0065, 1000]
    - [non_expert_demos, 1190.050936, 39725.02891, 1000]
    - [non_expert_demos, 761.1889444, 41119.00942, 1000]
    - [learner_rollouts, 3295.207794, 106911.3528, 1000]
    - [learner_rollouts, 2944.222885, 101615.2555, 1000]
    - [learner_rollouts, 2794.755531, 98792.52817, 1000]
    - [learner_rollouts, 262.809669, 17121.89561, 198]
    - [learner_rollouts, 3286.430589, 106131.3028, 1000]
    - [learner_rollouts, 3107.825695, 104569.4772, 1000]
    - [learner_rollouts, 3286.756382, 105640.274, 1000]
    - [learner_rollouts, 3303.604363, 107236.3959, 1000]
    - [learner_rollouts, 102.3906954, 7599.206527, 105]
    - [learner_rollouts, 3416.685557, 108978.0121, 1000]
    - [learner_rollouts, 218.3876326, 14330.15132, 184]
    - [learner_rollouts, 2859.167427, 99813.7656, 1000]
    - [learner_rollouts, 254.8717036, 16205.42766, 199]
    - [learner_rollouts, 3005.038678, 100709.1129, 1000]
    - [learner_rollouts, 3036.669461, 102144.8496, 1000]
    - [learner_rollouts, 3010.708401, 101676.8123, 1000]
    - [learner_rollouts, 3424.673, 106784.9562, 962]
    - [learner_rollouts, 729.8251593, 56628.69539, 848]
    - [learner_rollouts, 2871.995871, 100312.0102, 1000]
    - [learner_rollouts, 2979.390478, 101633.6971, 1000]
    - [learner_rollouts, 2960.293933, 101584.2444, 1000]
    - [learner_rollouts, 2706.954501, 96412.18096, 1000]
    - [learner_rollouts, 3096.374349, 103524.1482, 1000]
    - [learner_rollouts, 1403.528598, 47187.8084, 473]
    - [learner_rollouts, 114.7169659, 7799.92958, 109]
    - [learner_rollouts, 97.47241535, 7380.343066, 103]
    - [learner_rollouts, 2821.589505, 99684.4937, 1000]
    - [learner_rollouts, 108.5728898, 7722.940357, 107]
    - [learner_rollouts, 2988.130375, 101757.7919, 1000]
    - [learner_rollouts, 2901.852414, 100828.5626, 1000]
    - [learner_rollouts, 2933.52077, 100427.4432, 1000]
    - [learner_rollouts, 3424.60027, 109934.6583, 1000]
    - [learner_rollouts, 2969.830248, 100974.9789, 1000]
    - [learner_rollouts, 3284.309257, 105652.6237, 1000]
    - [learner_rollouts, 2847.872316, 99885.87248, 1000]
    - [learner_rollouts, 2606.850356, 82455.14736, 758]
    - [learner_rollouts, 2972.598634, 101494.439, 1000]
    - [learner_rollouts, 2874.972924, 99668.47795, 1000]
    - [learner_rollouts, 2156.890012, 87615.34779, 1000]
    - [learner_rollouts, 2886.852509, 100026.4192, 1000]
    - [learner_rollouts, 3158.819203, 105119.6571, 1000]
    - [learner_rollouts, 2902.97404, 100889.6799, 1000]
    - [learner_rollouts, 2520.347954, 94570.24769, 1000]
    - [learner_rollouts, 3050.087384, 102911.3379, 1000]
    - [learner_rollouts, 3054.587343, 102676.7844, 1000]
    - [learner_rollouts, 2988.674044, 101635.2999, 1000]
    - [learner_rollouts, 3144.125547, 104905.4811, 1000]
    - [learner_rollouts, 3445.930996, 109947.7208, 1000]
    - [learner_rollouts, 2969.738165, 101149.4376, 1000]
    - [learner_rollouts, 2864.849064, 100492.4337, 1000]
wasserstein:
  w1: 0.7665785727
  w2: 0.8577321252
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 26361
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 18.20466207

# treward evaluate --reward runs/w2_long_drop_unhealthy_expert_reset_0_seed0/reward.yaml --policy runs/w2_long_drop_unhealthy_expert_reset_0_seed0/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 188*rootz + 241.6*rootx_vel + 8.947*foot_left_joint_vel + 466.8*rootz*rootx_vel + 25.19*rootz*foot_left_joint_vel + 54.85*rootx_vel*foot_left_joint_vel + 124.7*rootz*rootx_vel*foot_left_joint_vel + 722.7*rootx_vel^2 + 193.5*rootx_vel^2*foot_left_joint_vel - 16.36*foot_left_joint - 2.329*foot_joint_vel + 1.964*leg_left_joint_vel - 29.76*foot_left_joint*foot_joint_vel - 52.99*foot_left_joint*leg_left_joint_vel + 67.16*foot_joint_vel*leg_left_joint_vel - 57.07*foot_left_joint*foot_joint_vel*leg_left_joint_vel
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
  policy_file: runs/w2_long_drop_unhealthy_expert_reset_0_seed0/policy.bin
  pooled:
    episodes: 30
    return_mean: 2649.02882
    return_std: 684.0042247
    mean_x_velocity: 1.70975026
    mean_length: 941
  std_of_seed_means: 264.1466918
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2275.484527
        return_std: 1075.285414
        mean_x_velocity: 1.451326263
        mean_length: 823
        returns: [2891.359295, 29.10985519, 259.7923267, 2865.505457, 2780.376142, 2916.654391, 2472.507081, 2938.701461, 2922.77959, 2678.059669]
        x_velocities: [1.894618814, -0.5274921119, 0.5495772239, 1.868684159, 1.783617287, 1.919784502, 1.475617483, 1.941773785, 1.925957601, 1.681123888]
        lengths: [1000, 62, 168, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2838.751872
        return_std: 120.2869923
        mean_x_velocity: 1.841893118
        mean_length: 1000
        returns: [2928.405571, 2954.783318, 2790.65611, 2955.267151, 2821.02176, 2798.911257, 2545.899278, 2942.465045, 2890.260387, 2759.848842]
        x_velocities: [1.931532486, 1.958039289, 1.793833279, 1.958313883, 1.824092229, 1.801963749, 1.549145759, 1.945620925, 1.893391074, 1.762998507]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2832.850062
        return_std: 153.483655
        mean_x_velocity: 1.836031399
        mean_length: 1000
        returns: [2959.408086, 2998.36284, 2868.029361, 2765.850942, 2903.435321, 2833.656212, 2797.15883, 2950.799338, 2425.140243, 2826.659444]
        x_velocities: [1.96262305, 2.001531096, 1.871311148, 1.769007309, 1.906637338, 1.836876159, 1.800336928, 1.95401267, 1.428299932, 1.829678362]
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
  episodes: 139
  return_mean: 3963.528701
  return_std: 80.82757376
expert_reference: expert_demos
expert_return: 3963.528701
return_ratio: 0.6683511133
learned_return_gap: 81323.71956
correlation:
  pearson: 0.9952618232
  pearson_without_learner: 0.9964512718
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 241548.9115, 1000]
    - [expert_policy_rollouts, 4048.83688, 242774.0793, 1000]
    - [expert_policy_rollouts, 4053.739877, 243812.069, 1000]
    - [expert_policy_rollouts, 3987.177222, 239213.9075, 1000]
    - [expert_policy_rollouts, 4065.961421, 243934.1772, 1000]
    - [expert_policy_rollouts, 4028.249693, 242009.0627, 1000]
    - [expert_policy_rollouts, 3982.894051, 239726.9549, 1000]
    - [expert_policy_rollouts, 4002.251265, 240234.8341, 1000]
    - [expert_policy_rollouts, 4014.063106, 240456.9747, 1000]
    - [expert_policy_rollouts, 4052.409166, 242940.534, 1000]
    - [expert_policy_rollouts, 3962.09528, 238073.6756, 1000]
    - [expert_policy_rollouts, 4063.423989, 243565.7977, 1000]
    - [expert_policy_rollouts, 4010.436724, 241525.138, 1000]
    - [expert_policy_rollouts, 3930.593707, 237392.5802, 1000]
    - [expert_policy_rollouts, 4070.143932, 243757.7804, 1000]
    - [expert_policy_rollouts, 4016.739864, 240572.6323, 1000]
    - [expert_policy_rollouts, 3961.943453, 237883.5541, 1000]
    - [expert_policy_rollouts, 4006.988812, 240898.014, 1000]
    - [expert_policy_rollouts, 4045.281598, 243177.542, 1000]
    - [expert_policy_rollouts, 4100.162949, 246035.7413, 1000]
    - [expert_policy_rollouts, 3956.858125, 238195.6548, 1000]
    - [expert_policy_rollouts, 4035.380463, 241407.3168, 1000]
    - [expert_policy_rollouts, 4046.900368, 242736.5845, 1000]
    - [expert_policy_rollouts, 4051.313586, 243200.0473, 1000]
    - [expert_policy_rollouts, 4014.125316, 240419.9619, 1000]
    - [expert_policy_rollouts, 4092.590881, 244950.2613, 1000]
    - [expert_policy_rollouts, 4025.654182, 241447.5024, 1000]
    - [expert_policy_rollouts, 4041.784137, 242099.294, 1000]
    - [expert_policy_rollouts, 4029.548184, 241182.7281, 1000]
    - [expert_policy_rollouts, 4052.981994, 242126.9228, 1000]
    - [expert_policy_rollouts, 4033.013824, 241545.7983, 1000]
    - [expert_policy_rollouts, 4046.21099, 242589.6651, 1000]
    - [expert_policy_rollouts, 4001.231432, 240527.7065, 1000]
    - [expert_policy_rollouts, 4016.972984, 240789.6823, 1000]
    - [expert_policy_rollouts, 4044.068936, 242581.9919, 1000]
    - [expert_policy_rollouts, 3979.044438, 238041.4155, 1000]
    - [expert_policy_rollouts, 4005.635159, 240184.2129, 1000]
    - [expert_policy_rollouts, 4065.203026, 244430.6013, 1000]
    - [expert_policy_rollouts, 3986.72055, 239228.9995, 1000]
    - [expert_policy_rollouts, 4004.530761, 240314.4355, 1000]
    - [expert_policy_rollouts, 3989.665755, 238647.7858, 1000]
    - [expert_policy_rollouts, 4016.834086, 240428.822, 1000]
    - [expert_policy_rollouts, 4002.071921, 239548.0328, 1000]
    - [expert_policy_rollouts, 4096.994205, 246528.2917, 1000]
    - [expert_policy_rollouts, 4064.99352, 244056.5322, 1000]
    - [expert_policy_rollouts, 4049.110631, 242624.451, 1000]
    - [expert_policy_rollouts, 4070.198575, 243751.8686, 1000]
    - [expert_policy_rollouts, 3987.933218, 238796.6749, 1000]
    - [expert_policy_rollouts, 3994.965658, 239774.6668, 1000]
    - [expert_policy_rollouts, 4056.674163, 243265.1064, 1000]
    - [non_expert_demos, 1120.359104, 71238.82476, 1000]
    - [non_expert_demos, 278.0873761, 45722.13866, 1000]
    - [non_expert_demos, 943.4826739, 73862.54916, 1000]
    - [non_expert_demos, 1664.709049, 97367.72618, 1000]
    - [non_expert_demos, 904.8202862, 53748.32848, 1000]
    - [non_expert_demos, 703.5976451, 49127.54379, 1000]
    - [non_expert_demos, 57.64397279, 26763.71422, 1000]
    - [non_expert_demos, 1178.809541, 79440.87576, 1000]
    - [non_expert_demos, 983.7467352, 74170.33178, 1000]
    - [non_expert_demos, 159.695959, 39933.97985, 1000]
    - [non_expert_demos, 854.2715026, 61438.66055, 1000]
    - [non_expert_demos, 1263.081185, 79396.13235, 1000]
    - [non_expert_demos, 790.5053699, 53656.8071, 1000]
    - [non_expert_demos, 864.2927702, 48416.23333, 1000]
    - [non_expert_demos, 680.0138701, 45687.41482, 1000]
    - [non_expert_demos, 1306.722745, 83228.89812, 1000]
    - [non_expert_demos, 831.3384096, 65150.3122, 1000]
    - [non_expert_demos, 1011.817843, 61882.52356, 1000]
    - [non_expert_demos, 976.5769086, 54217.92186, 1000]
    - [non_expert_demos, 1313.924461, 87855.24306, 1000]
    - [non_expert_demos, 950.5543833, 66342.23656, 1000]
    - [non_expert_demos, 886.2406551, 73276.19157, 1000]
    - [non_expert_demos, 909.4759795, 64790.64495, 1000]
    - [non_expert_demos, 694.931311, 50638.24383, 1000]
    - [non_expert_demos, 1028.806988, 60279.00205, 1000]
    - [non_expert_demos, 1031.115207, 84957.98493, 1000]
    - [non_expert_demos, 875.0306982, 48720.92726, 1000]
    - [non_expert_demos, 887.1259189, 54139.91148, 1000]
    - [non_expert_demos, 1163.803653, 68886.11035, 1000]
    - [non_expert_demos, 883.1051273, 59968.00794, 1000]
    - [non_expert_demos, 804.2867271, 49522.74734, 1000]
    - [non_expert_demos, 522.3901396, 53451.41914, 1000]
    - [non_expert_demos, 228.4655711, 47221.1864, 1000]
    - [non_expert_demos, 83.27403145, 43281.21069, 1000]
    - [non_expert_demos, 183.4977151, 41953.42613, 1000]
    - [non_expert_demos, 865.8041401, 52167.30047, 1000]
    - [non_expert_demos, 924.2214697, 50939.28973, 1000]
    - [non_expert_demos, 443.7344638, 55505.20475, 1000]
    - [non_expert_demos, 219.4157856, 43341.17564, 1000]
    - [non_expert_demos, 722.5765014, 48091.33083, 1000]
    - [non_expert_demos, 821.9534999, 71319.72927, 1000]
    - [non_expert_demos, 995.8941649, 58409.36286, 1000]
    - [non_expert_demos, 917.2041509, 57471.20023, 1000]
    - [non_expert_demos, 1038.934101, 65153.22153, 1000]
    - [non_expert_demos, 1173.567872, 63252.7957, 1000]
    - [non_expert_demos, 543.2635738, 46299.76303, 1000]
    - [non_expert_demos, 914.2767352, 60036.59581, 1000]
    - [non_expert_demos, 817.162339, 64966.1614, 1000]
    - [non_expert_demos, 1190.050936, 68182.5307, 1000]
    - [non_expert_demos, 761.1889444, 64039.35921, 1000]
    - [learner_rollouts, 3064.78278, 174558.6015, 1000]
    - [learner_rollouts, 2936.611135, 169534.5446, 1000]
    - [learner_rollouts, 3068.961518, 175163.1829, 1000]
    - [learner_rollouts, 2892.00207, 168906.4918, 1000]
    - [learner_rollouts, 2669.065998, 160752.6024, 1000]
    - [learner_rollouts, 301.8878829, 20012.0759, 175]
    - [learner_rollouts, 2816.533005, 166222.9031, 1000]
    - [learner_rollouts, 2911.751395, 169225.5735, 1000]
    - [learner_rollouts, 2955.390938, 167223.8788, 1000]
    - [learner_rollouts, 2773.00861, 162530.9392, 1000]
    - [learner_rollouts, 2869.193633, 165655.4236, 1000]
    - [learner_rollouts, 2882.659844, 169847.6813, 1000]
    - [learner_rollouts, 2687.579009, 161573.6397, 1000]
    - [learner_rollouts, 2655.393308, 159883.8948, 1000]
    - [learner_rollouts, 2874.002137, 169495.2127, 1000]
    - [learner_rollouts, 2852.461925, 167282.4155, 1000]
    - [learner_rollouts, 2881.298197, 168126.3027, 1000]
    - [learner_rollouts, 3012.803628, 171391.6734, 1000]
    - [learner_rollouts, 2805.28933, 166433.0719, 1000]
    - [learner_rollouts, 2969.370239, 171714.5073, 1000]
    - [learner_rollouts, 2833.325489, 165433.7301, 1000]
    - [learner_rollouts, 2529.368863, 153185.0189, 1000]
    - [learner_rollouts, 3028.845207, 174504.7779, 1000]
    - [learner_rollouts, 3047.171434, 174106.212, 1000]
    - [learner_rollouts, 1022.619263, 84149.77402, 1000]
    - [learner_rollouts, 2933.887841, 169595.3224, 1000]
    - [learner_rollouts, 242.3539142, 16711.76052, 143]
    - [learner_rollouts, 2603.265467, 153417.8344, 1000]
    - [learner_rollouts, 2920.558736, 169483.8443, 1000]
    - [learner_rollouts, 3003.809145, 174589.8028, 1000]
    - [learner_rollouts, 2885.249133, 168058.9656, 1000]
    - [learner_rollouts, 2715.031694, 162554.54, 1000]
    - [learner_rollouts, 2887.303365, 170750.7488, 1000]
    - [learner_rollouts, 2855.167751, 168104.7121, 1000]
    - [learner_rollouts, 2820.182763, 166447.918, 1000]
    - [learner_rollouts, 2833.506155, 167287.5008, 1000]
    - [learner_rollouts, 2996.672689, 171238.9242, 1000]
    - [learner_rollouts, 3051.778721, 176171.5169, 1000]
    - [learner_rollouts, 2878.88354, 168121.1514, 1000]
    - [learner_rollouts, 2833.056647, 164147.9543, 1000]
    - [learner_rollouts, 2947.155787, 168738.6054, 1000]
    - [learner_rollouts, 2956.476274, 171172.8454, 1000]
    - [learner_rollouts, 2842.802906, 167207.3338, 1000]
    - [learner_rollouts, 2815.648916, 166564.4096, 1000]
    - [learner_rollouts, 2928.338119, 172636.4331, 1000]
    - [learner_rollouts, 2803.225167, 162966.4147, 1000]
    - [learner_rollouts, 2860.703482, 167469.0196, 1000]
    - [learner_rollouts, 2934.829125, 171838.6173, 1000]
    - [learner_rollouts, 2795.896617, 165385.6354, 1000]
    - [learner_rollouts, 34.63618663, 5192.509198, 63]
wasserstein:
  w1: 0.7184601522
  w2: 0.8041041303
  states_per_set: 1000
  expert_states_available: 139000
  learner_states_available: 28230
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 15.16527296

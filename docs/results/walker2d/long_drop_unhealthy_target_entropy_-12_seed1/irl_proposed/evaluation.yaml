# treward evaluate --reward runs/w2_long_drop_unhealthy_target_entropy_-12_seed1/reward.yaml --policy runs/w2_long_drop_unhealthy_target_entropy_-12_seed1/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 205.5*rootz + 228*rootx_vel + 6.828*foot_left_joint_vel + 438.5*rootz*rootx_vel + 19.54*rootz*foot_left_joint_vel + 44.62*rootx_vel*foot_left_joint_vel + 102.1*rootz*rootx_vel*foot_left_joint_vel + 626.5*rootx_vel^2 + 150.5*rootx_vel^2*foot_left_joint_vel - 23.2*foot_left_joint - 0.7365*foot_joint_vel + 5.233*leg_left_joint_vel - 25.65*foot_left_joint*foot_joint_vel - 46.7*foot_left_joint*leg_left_joint_vel + 52.88*foot_joint_vel*leg_left_joint_vel - 56.39*foot_left_joint*foot_joint_vel*leg_left_joint_vel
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
  policy_file: runs/w2_long_drop_unhealthy_target_entropy_-12_seed1/policy.bin
  pooled:
    episodes: 30
    return_mean: 3140.502837
    return_std: 1187.174574
    mean_x_velocity: 2.39479459
    mean_length: 874.7333333
  std_of_seed_means: 342.1219284
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3583.904993
        return_std: 261.500394
        mean_x_velocity: 2.587051015
        mean_length: 1000
        returns: [3662.753771, 3319.566019, 3537.67603, 3315.911334, 3288.028059, 4006.435877, 3843.204447, 3885.811045, 3703.859783, 3275.803567]
        x_velocities: [2.665813839, 2.322979442, 2.540751069, 2.319141198, 2.291401412, 3.009392468, 2.846128388, 2.889022309, 2.706916663, 2.278963358]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3086.483054
        return_std: 1386.532933
        mean_x_velocity: 2.388164079
        mean_length: 836.4
        returns: [3667.642513, 4107.469913, 3993.966041, 3570.460791, 4175.790609, 3409.11591, 344.7318678, 377.679088, 3390.70555, 3827.268255]
        x_velocities: [2.867739954, 3.110467551, 2.996979629, 2.573480188, 3.17875031, 2.599482099, 1.068149213, 0.2624039082, 2.394086503, 2.830101432]
        lengths: [949, 1000, 1000, 1000, 1000, 948, 167, 300, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2751.120464
        return_std: 1373.37254
        mean_x_velocity: 2.209168676
        mean_length: 787.8
        returns: [1088.579834, 3912.34075, 188.4266967, 3216.794114, 3448.192687, 3255.31848, 854.6451538, 3861.284239, 3920.305416, 3765.317271]
        x_velocities: [1.816279207, 2.91547074, 0.5608311833, 2.219984551, 2.451365177, 2.25837088, 1.313600169, 2.864437553, 2.923191551, 2.768155749]
        lengths: [387, 1000, 121, 1000, 1000, 1000, 370, 1000, 1000, 1000]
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
return_ratio: 0.7923502197
learned_return_gap: 46848.09271
correlation:
  pearson: 0.9962143636
  pearson_without_learner: 0.9959473413
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 238719.0562, 1000]
    - [expert_policy_rollouts, 4048.83688, 239922.6283, 1000]
    - [expert_policy_rollouts, 4053.739877, 240886.1176, 1000]
    - [expert_policy_rollouts, 3987.177222, 236576.468, 1000]
    - [expert_policy_rollouts, 4065.961421, 241059.0234, 1000]
    - [expert_policy_rollouts, 4028.249693, 239132.7806, 1000]
    - [expert_policy_rollouts, 3982.894051, 237079.1747, 1000]
    - [expert_policy_rollouts, 4002.251265, 237506.0464, 1000]
    - [expert_policy_rollouts, 4014.063106, 237773.3367, 1000]
    - [expert_policy_rollouts, 4052.409166, 239998.0603, 1000]
    - [expert_policy_rollouts, 3962.09528, 235581.6529, 1000]
    - [expert_policy_rollouts, 4063.423989, 240617.8299, 1000]
    - [expert_policy_rollouts, 4010.436724, 238850.5599, 1000]
    - [expert_policy_rollouts, 3930.593707, 235016.5378, 1000]
    - [expert_policy_rollouts, 4070.143932, 240764.7188, 1000]
    - [expert_policy_rollouts, 4016.739864, 237870.0414, 1000]
    - [expert_policy_rollouts, 3961.943453, 235342.2882, 1000]
    - [expert_policy_rollouts, 4006.988812, 238108.1633, 1000]
    - [expert_policy_rollouts, 4045.281598, 240250.8208, 1000]
    - [expert_policy_rollouts, 4100.162949, 242936.1412, 1000]
    - [expert_policy_rollouts, 3956.858125, 235767.5006, 1000]
    - [expert_policy_rollouts, 4035.380463, 238576.2306, 1000]
    - [expert_policy_rollouts, 4046.900368, 239752.2036, 1000]
    - [expert_policy_rollouts, 4051.313586, 240308.9727, 1000]
    - [expert_policy_rollouts, 4014.125316, 237569.5862, 1000]
    - [expert_policy_rollouts, 4092.590881, 241882.3095, 1000]
    - [expert_policy_rollouts, 4025.654182, 238683.9929, 1000]
    - [expert_policy_rollouts, 4041.784137, 239240.1991, 1000]
    - [expert_policy_rollouts, 4029.548184, 238419.9576, 1000]
    - [expert_policy_rollouts, 4052.981994, 239307.3262, 1000]
    - [expert_policy_rollouts, 4033.013824, 238646.3024, 1000]
    - [expert_policy_rollouts, 4046.21099, 239646.0274, 1000]
    - [expert_policy_rollouts, 4001.231432, 237817.241, 1000]
    - [expert_policy_rollouts, 4016.972984, 238015.9383, 1000]
    - [expert_policy_rollouts, 4044.068936, 239793.6568, 1000]
    - [expert_policy_rollouts, 3979.044438, 235599.0889, 1000]
    - [expert_policy_rollouts, 4005.635159, 237502.0143, 1000]
    - [expert_policy_rollouts, 4065.203026, 241407.5733, 1000]
    - [expert_policy_rollouts, 3986.72055, 236635.6928, 1000]
    - [expert_policy_rollouts, 4004.530761, 237559.4657, 1000]
    - [expert_policy_rollouts, 3989.665755, 236119.9434, 1000]
    - [expert_policy_rollouts, 4016.834086, 237524.1219, 1000]
    - [expert_policy_rollouts, 4002.071921, 236853.8908, 1000]
    - [expert_policy_rollouts, 4096.994205, 243409.074, 1000]
    - [expert_policy_rollouts, 4064.99352, 241049.798, 1000]
    - [expert_policy_rollouts, 4049.110631, 239776.5866, 1000]
    - [expert_policy_rollouts, 4070.198575, 240827.1289, 1000]
    - [expert_policy_rollouts, 3987.933218, 236252.6412, 1000]
    - [expert_policy_rollouts, 3994.965658, 237026.7126, 1000]
    - [expert_policy_rollouts, 4056.674163, 240284.1112, 1000]
    - [non_expert_demos, 1120.359104, 73720.73834, 1000]
    - [non_expert_demos, 278.0873761, 48391.22573, 1000]
    - [non_expert_demos, 943.4826739, 76626.40171, 1000]
    - [non_expert_demos, 1664.709049, 98307.88725, 1000]
    - [non_expert_demos, 904.8202862, 54645.73801, 1000]
    - [non_expert_demos, 703.5976451, 50476.15631, 1000]
    - [non_expert_demos, 57.64397279, 29538.84346, 1000]
    - [non_expert_demos, 1178.809541, 83616.94422, 1000]
    - [non_expert_demos, 983.7467352, 75535.20982, 1000]
    - [non_expert_demos, 159.695959, 42192.35134, 1000]
    - [non_expert_demos, 854.2715026, 64683.24229, 1000]
    - [non_expert_demos, 1263.081185, 81221.72456, 1000]
    - [non_expert_demos, 790.5053699, 55185.66684, 1000]
    - [non_expert_demos, 864.2927702, 49217.21777, 1000]
    - [non_expert_demos, 680.0138701, 46883.33068, 1000]
    - [non_expert_demos, 1306.722745, 85668.52854, 1000]
    - [non_expert_demos, 831.3384096, 67381.19492, 1000]
    - [non_expert_demos, 1011.817843, 63498.24265, 1000]
    - [non_expert_demos, 976.5769086, 55547.72213, 1000]
    - [non_expert_demos, 1313.924461, 89597.38558, 1000]
    - [non_expert_demos, 950.5543833, 67766.18106, 1000]
    - [non_expert_demos, 886.2406551, 77450.03843, 1000]
    - [non_expert_demos, 909.4759795, 66670.24317, 1000]
    - [non_expert_demos, 694.931311, 53219.11032, 1000]
    - [non_expert_demos, 1028.806988, 62521.40558, 1000]
    - [non_expert_demos, 1031.115207, 90551.91183, 1000]
    - [non_expert_demos, 875.0306982, 49778.387, 1000]
    - [non_expert_demos, 887.1259189, 55043.78632, 1000]
    - [non_expert_demos, 1163.803653, 69523.03934, 1000]
    - [non_expert_demos, 883.1051273, 62659.87945, 1000]
    - [non_expert_demos, 804.2867271, 50880.07522, 1000]
    - [non_expert_demos, 522.3901396, 56905.9739, 1000]
    - [non_expert_demos, 228.4655711, 50488.58317, 1000]
    - [non_expert_demos, 83.27403145, 46641.51013, 1000]
    - [non_expert_demos, 183.4977151, 44336.91772, 1000]
    - [non_expert_demos, 865.8041401, 53417.22787, 1000]
    - [non_expert_demos, 924.2214697, 51434.48438, 1000]
    - [non_expert_demos, 443.7344638, 59324.4273, 1000]
    - [non_expert_demos, 219.4157856, 46013.46871, 1000]
    - [non_expert_demos, 722.5765014, 49432.38785, 1000]
    - [non_expert_demos, 821.9534999, 74096.96667, 1000]
    - [non_expert_demos, 995.8941649, 59083.28602, 1000]
    - [non_expert_demos, 917.2041509, 58475.5373, 1000]
    - [non_expert_demos, 1038.934101, 67516.98974, 1000]
    - [non_expert_demos, 1173.567872, 64276.17498, 1000]
    - [non_expert_demos, 543.2635738, 48126.47059, 1000]
    - [non_expert_demos, 914.2767352, 61823.61134, 1000]
    - [non_expert_demos, 817.162339, 67102.19555, 1000]
    - [non_expert_demos, 1190.050936, 69806.96501, 1000]
    - [non_expert_demos, 761.1889444, 67324.43224, 1000]
    - [learner_rollouts, 3552.858984, 218365.796, 1000]
    - [learner_rollouts, 3813.600246, 228200.1939, 1000]
    - [learner_rollouts, 3446.36614, 207719.72, 1000]
    - [learner_rollouts, 3639.376837, 215384.6638, 1000]
    - [learner_rollouts, 3788.533099, 224866.806, 1000]
    - [learner_rollouts, 3656.499637, 216096.7578, 1000]
    - [learner_rollouts, 4093.354486, 238844.4979, 1000]
    - [learner_rollouts, 3084.340434, 193337.1083, 1000]
    - [learner_rollouts, 3391.242751, 209463.7738, 1000]
    - [learner_rollouts, 3932.094355, 231791.753, 1000]
    - [learner_rollouts, 3533.343666, 214586.5246, 1000]
    - [learner_rollouts, 3960.511559, 229921.7573, 1000]
    - [learner_rollouts, 609.1425284, 39275.86336, 228]
    - [learner_rollouts, 286.6880908, 25105.80562, 182]
    - [learner_rollouts, 3775.113126, 224078.1005, 1000]
    - [learner_rollouts, 498.5117482, 29734.60568, 187]
    - [learner_rollouts, 3759.717194, 225322.5155, 1000]
    - [learner_rollouts, 945.8895393, 60420.90178, 319]
    - [learner_rollouts, 3721.784526, 224409.0833, 1000]
    - [learner_rollouts, 2293.336897, 164228.5696, 1000]
    - [learner_rollouts, 3864.657587, 227280.3901, 1000]
    - [learner_rollouts, 4057.249707, 237628.747, 1000]
    - [learner_rollouts, 3647.063029, 218939.2698, 1000]
    - [learner_rollouts, 3250.471335, 200602.3588, 1000]
    - [learner_rollouts, 389.9798873, 26426.97727, 181]
    - [learner_rollouts, 4035.922476, 238849.6248, 1000]
    - [learner_rollouts, 3772.685957, 223493.2139, 1000]
    - [learner_rollouts, 3702.978678, 222800.0095, 1000]
    - [learner_rollouts, 3706.68186, 219802.2205, 1000]
    - [learner_rollouts, 3720.295711, 221238.8585, 1000]
    - [learner_rollouts, 3478.680745, 209777.0083, 1000]
    - [learner_rollouts, 3698.313309, 219400.6395, 1000]
    - [learner_rollouts, 3802.586179, 225829.4453, 1000]
    - [learner_rollouts, 3900.400858, 228928.8328, 1000]
    - [learner_rollouts, 3899.232758, 232034.5993, 1000]
    - [learner_rollouts, 3816.56371, 223923.7666, 1000]
    - [learner_rollouts, 624.1535942, 39605.34798, 228]
    - [learner_rollouts, 3713.132039, 221603.8529, 1000]
    - [learner_rollouts, 3571.981308, 214569.2136, 1000]
    - [learner_rollouts, 3915.666923, 229541.7246, 1000]
    - [learner_rollouts, 3732.542012, 221959.3712, 1000]
    - [learner_rollouts, 3770.064406, 226193.2589, 1000]
    - [learner_rollouts, 3700.356124, 220151.2035, 1000]
    - [learner_rollouts, 1130.444035, 67480.31657, 355]
    - [learner_rollouts, 1919.502786, 128505.1509, 873]
    - [learner_rollouts, 544.9988339, 36058.68793, 222]
    - [learner_rollouts, 3720.198101, 221525.8994, 1000]
    - [learner_rollouts, 3898.583876, 229564.9455, 1000]
    - [learner_rollouts, 3596.239603, 217997.7989, 1000]
    - [learner_rollouts, 3880.345089, 229126.3648, 1000]
wasserstein:
  w1: 0.6738543324
  w2: 0.7534826014
  states_per_set: 1000
  expert_states_available: 139000
  learner_states_available: 26242
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 15.47912279

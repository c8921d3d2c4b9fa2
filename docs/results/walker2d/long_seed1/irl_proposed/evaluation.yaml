# treward evaluate --reward runs/walker_long_s1/reward.yaml --policy runs/walker_long_s1/policy.bin --bag walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 205.1*rootx_vel + 4.188*rootz_vel - 3.462*rooty_vel + 73.99*rootx_vel*rootz_vel + 7.462*rootx_vel*rooty_vel + 134.9*rootz_vel*rooty_vel + 706.2*rootx_vel*rootz_vel*rooty_vel - 9.93*foot_left_joint - 170.7*foot_left_joint*rootx_vel + 141.8*rootz - 3.235*thigh_joint_vel + 7.665*foot_left_joint_vel - 6.26*rootz*thigh_joint_vel + 22.51*rootz*foot_left_joint_vel - 24.45*thigh_joint_vel*foot_left_joint_vel - 68.86*rootz*thigh_joint_vel*foot_left_joint_vel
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
  policy_file: runs/walker_long_s1/policy.bin
  pooled:
    episodes: 30
    return_mean: 3148.618688
    return_std: 575.6451947
    mean_x_velocity: 2.179931795
    mean_length: 973.2333333
  std_of_seed_means: 183.3314564
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3224.20397
        return_std: 248.3357495
        mean_x_velocity: 2.227184892
        mean_length: 1000
        returns: [2626.144777, 3371.858564, 3484.748718, 3193.234618, 2998.327013, 3426.273567, 3200.580802, 3160.729675, 3482.059586, 3298.082386]
        x_velocities: [1.62919593, 2.374798882, 2.487672313, 2.196187637, 2.001300304, 2.429221875, 2.20359767, 2.163802355, 2.485013968, 2.301057986]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3325.606826
        return_std: 131.6510065
        mean_x_velocity: 2.328562792
        mean_length: 1000
        returns: [3249.815699, 3367.264279, 3202.180468, 3460.39063, 3479.344268, 3246.301895, 3263.616117, 3495.659259, 3076.929243, 3414.566399]
        x_velocities: [2.252804032, 2.37023868, 2.205141533, 2.463312522, 2.482285729, 2.249237017, 2.266538555, 2.498607848, 2.079937268, 2.417524733]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2896.045267
        return_std: 902.3681455
        mean_x_velocity: 1.984047703
        mean_length: 919.7
        returns: [3120.993879, 3109.693356, 3250.503617, 3456.232699, 3121.734148, 3164.460325, 3131.034447, 3305.408243, 208.5088313, 3091.883128]
        x_velocities: [2.123932848, 2.112838348, 2.25342657, 2.459175441, 2.124698471, 2.167403663, 2.134073852, 2.308395564, 0.06168859361, 2.094843677]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 197, 1000]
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
return_ratio: 0.8379757657
correlation:
  pearson: 0.9901356817
  pearson_without_learner: 0.9921606369
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 132404.3877, 1000]
    - [expert_policy_rollouts, 4048.83688, 132632.6387, 1000]
    - [expert_policy_rollouts, 4053.739877, 132917.8656, 1000]
    - [expert_policy_rollouts, 3987.177222, 131275.44, 1000]
    - [expert_policy_rollouts, 4065.961421, 132551.171, 1000]
    - [expert_policy_rollouts, 4028.249693, 132246.5271, 1000]
    - [expert_policy_rollouts, 3982.894051, 132019.9286, 1000]
    - [expert_policy_rollouts, 4002.251265, 131749.3253, 1000]
    - [expert_policy_rollouts, 4014.063106, 131805.9011, 1000]
    - [expert_policy_rollouts, 4052.409166, 132345.9975, 1000]
    - [expert_policy_rollouts, 3962.09528, 131244.6228, 1000]
    - [expert_policy_rollouts, 4063.423989, 132548.335, 1000]
    - [expert_policy_rollouts, 4010.436724, 132213.6579, 1000]
    - [expert_policy_rollouts, 3930.593707, 131270.7924, 1000]
    - [expert_policy_rollouts, 4070.143932, 132579.4659, 1000]
    - [expert_policy_rollouts, 4016.739864, 131673.8296, 1000]
    - [expert_policy_rollouts, 3961.943453, 131103.4356, 1000]
    - [expert_policy_rollouts, 4006.988812, 132120.7036, 1000]
    - [expert_policy_rollouts, 4045.281598, 132486.0877, 1000]
    - [expert_policy_rollouts, 4100.162949, 133338.3039, 1000]
    - [expert_policy_rollouts, 3956.858125, 131534.4657, 1000]
    - [expert_policy_rollouts, 4035.380463, 132122.5476, 1000]
    - [expert_policy_rollouts, 4046.900368, 131935.5466, 1000]
    - [expert_policy_rollouts, 4051.313586, 132795.2649, 1000]
    - [expert_policy_rollouts, 4014.125316, 131579.2423, 1000]
    - [expert_policy_rollouts, 4092.590881, 133068.7454, 1000]
    - [expert_policy_rollouts, 4025.654182, 132539.3301, 1000]
    - [expert_policy_rollouts, 4041.784137, 132101.8659, 1000]
    - [expert_policy_rollouts, 4029.548184, 131800.9582, 1000]
    - [expert_policy_rollouts, 4052.981994, 132503.0325, 1000]
    - [expert_policy_rollouts, 4033.013824, 132213.4223, 1000]
    - [expert_policy_rollouts, 4046.21099, 132814.5414, 1000]
    - [expert_policy_rollouts, 4001.231432, 132210.198, 1000]
    - [expert_policy_rollouts, 4016.972984, 131991.3443, 1000]
    - [expert_policy_rollouts, 4044.068936, 132565.5397, 1000]
    - [expert_policy_rollouts, 3979.044438, 130609.9568, 1000]
    - [expert_policy_rollouts, 4005.635159, 131575.8463, 1000]
    - [expert_policy_rollouts, 4065.203026, 133102.2201, 1000]
    - [expert_policy_rollouts, 3986.72055, 131480.4294, 1000]
    - [expert_policy_rollouts, 4004.530761, 131901.7217, 1000]
    - [expert_policy_rollouts, 3989.665755, 130855.0264, 1000]
    - [expert_policy_rollouts, 4016.834086, 131408.0437, 1000]
    - [expert_policy_rollouts, 4002.071921, 131205.513, 1000]
    - [expert_policy_rollouts, 4096.994205, 133611.6703, 1000]
    - [expert_policy_rollouts, 4064.99352, 132848.0133, 1000]
    - [expert_policy_rollouts, 4049.110631, 132253.8677, 1000]
    - [expert_policy_rollouts, 4070.198575, 132801.4542, 1000]
    - [expert_policy_rollouts, 3987.933218, 131129.8245, 1000]
    - [expert_policy_rollouts, 3994.965658, 131718.067, 1000]
    - [expert_policy_rollouts, 4056.674163, 132789.8684, 1000]
    - [non_expert_demos, 1120.359104, 45581.18493, 1000]
    - [non_expert_demos, 278.0873761, 36066.56251, 1000]
    - [non_expert_demos, 943.4826739, 50434.04953, 1000]
    - [non_expert_demos, 1664.709049, 57606.94574, 1000]
    - [non_expert_demos, 904.8202862, 34026.39882, 1000]
    - [non_expert_demos, 703.5976451, 31598.41872, 1000]
    - [non_expert_demos, 57.64397279, 22137.11979, 1000]
    - [non_expert_demos, 1178.809541, 57007.16227, 1000]
    - [non_expert_demos, 983.7467352, 47806.15431, 1000]
    - [non_expert_demos, 159.695959, 32428.41654, 1000]
    - [non_expert_demos, 854.2715026, 43830.60196, 1000]
    - [non_expert_demos, 1263.081185, 50578.9124, 1000]
    - [non_expert_demos, 790.5053699, 35951.34442, 1000]
    - [non_expert_demos, 864.2927702, 31222.19344, 1000]
    - [non_expert_demos, 680.0138701, 29763.32441, 1000]
    - [non_expert_demos, 1306.722745, 53380.83303, 1000]
    - [non_expert_demos, 831.3384096, 42058.63249, 1000]
    - [non_expert_demos, 1011.817843, 39562.89933, 1000]
    - [non_expert_demos, 976.5769086, 35517.39685, 1000]
    - [non_expert_demos, 1313.924461, 54516.07021, 1000]
    - [non_expert_demos, 950.5543833, 42868.13671, 1000]
    - [non_expert_demos, 886.2406551, 52264.38132, 1000]
    - [non_expert_demos, 909.4759795, 44383.04997, 1000]
    - [non_expert_demos, 694.931311, 35982.13174, 1000]
    - [non_expert_demos, 1028.806988, 41301.04775, 1000]
    - [non_expert_demos, 1031.115207, 64277.85024, 1000]
    - [non_expert_demos, 875.0306982, 31917.34911, 1000]
    - [non_expert_demos, 887.1259189, 34126.61847, 1000]
    - [non_expert_demos, 1163.803653, 41984.15112, 1000]
    - [non_expert_demos, 883.1051273, 42281.86143, 1000]
    - [non_expert_demos, 804.2867271, 32400.09985, 1000]
    - [non_expert_demos, 522.3901396, 41003.15699, 1000]
    - [non_expert_demos, 228.4655711, 38055.24663, 1000]
    - [non_expert_demos, 83.27403145, 35957.1083, 1000]
    - [non_expert_demos, 183.4977151, 32845.47173, 1000]
    - [non_expert_demos, 865.8041401, 34379.59702, 1000]
    - [non_expert_demos, 924.2214697, 31092.81251, 1000]
    - [non_expert_demos, 443.7344638, 43781.91305, 1000]
    - [non_expert_demos, 219.4157856, 34666.53333, 1000]
    - [non_expert_demos, 722.5765014, 31858.00387, 1000]
    - [non_expert_demos, 821.9534999, 48962.22635, 1000]
    - [non_expert_demos, 995.8941649, 34934.86852, 1000]
    - [non_expert_demos, 917.2041509, 35843.33335, 1000]
    - [non_expert_demos, 1038.934101, 43204.9865, 1000]
    - [non_expert_demos, 1173.567872, 40312.00094, 1000]
    - [non_expert_demos, 543.2635738, 30194.80998, 1000]
    - [non_expert_demos, 914.2767352, 38103.88811, 1000]
    - [non_expert_demos, 817.162339, 44469.05158, 1000]
    - [non_expert_demos, 1190.050936, 43169.63142, 1000]
    - [non_expert_demos, 761.1889444, 46193.63416, 1000]
    - [learner_rollouts, 3236.002948, 115393.5226, 1000]
    - [learner_rollouts, 3468.451352, 119819.6507, 1000]
    - [learner_rollouts, 3018.097463, 114295.3466, 1000]
    - [learner_rollouts, 3346.661097, 117656.4985, 1000]
    - [learner_rollouts, 3362.469737, 117611.0877, 1000]
    - [learner_rollouts, 3260.447377, 116212.6577, 1000]
    - [learner_rollouts, 3390.915437, 118060.8049, 1000]
    - [learner_rollouts, 3475.117105, 120295.436, 1000]
    - [learner_rollouts, 3220.466535, 114969.5608, 1000]
    - [learner_rollouts, 3135.836479, 114945.881, 1000]
    - [learner_rollouts, 2646.648745, 107077.5352, 1000]
    - [learner_rollouts, 3426.302874, 119342.0041, 1000]
    - [learner_rollouts, 3391.529559, 118192.0922, 1000]
    - [learner_rollouts, 3320.098986, 116908.824, 1000]
    - [learner_rollouts, 2767.654875, 108111.3166, 1000]
    - [learner_rollouts, 3163.710805, 114243.5043, 1000]
    - [learner_rollouts, 3337.491168, 117699.8376, 1000]
    - [learner_rollouts, 3528.88218, 121094.5419, 1000]
    - [learner_rollouts, 3234.738099, 115309.5377, 1000]
    - [learner_rollouts, 3367.371788, 118193.8275, 1000]
    - [learner_rollouts, 3034.726768, 112921.9381, 1000]
    - [learner_rollouts, 3427.705859, 118986.0414, 1000]
    - [learner_rollouts, 3313.22746, 116864.5301, 1000]
    - [learner_rollouts, 3384.602187, 118585.2992, 1000]
    - [learner_rollouts, 3338.92595, 118940.3845, 1000]
    - [learner_rollouts, 3445.936358, 120023.552, 1000]
    - [learner_rollouts, 3516.363178, 121122.4822, 1000]
    - [learner_rollouts, 3227.919681, 115375.728, 1000]
    - [learner_rollouts, 3345.865773, 117867.4651, 1000]
    - [learner_rollouts, 3519.464018, 120617.2654, 1000]
    - [learner_rollouts, 155.9171741, 13495.4018, 168]
    - [learner_rollouts, 3129.263145, 114652.2395, 1000]
    - [learner_rollouts, 3495.822723, 120517.5286, 1000]
    - [learner_rollouts, 3249.329777, 115486.721, 1000]
    - [learner_rollouts, 3407.307704, 119608.9588, 1000]
    - [learner_rollouts, 3294.827817, 116728.9425, 1000]
    - [learner_rollouts, 3241.711379, 117391.9725, 1000]
    - [learner_rollouts, 3449.412459, 119573.6401, 1000]
    - [learner_rollouts, 3342.5397, 116952.355, 1000]
    - [learner_rollouts, 3211.260154, 115722.9408, 1000]
    - [learner_rollouts, 3278.731734, 116263.6987, 1000]
    - [learner_rollouts, 3027.765904, 111512.7945, 1000]
    - [learner_rollouts, 3170.388559, 114236.8281, 1000]
    - [learner_rollouts, 3420.392757, 118438.379, 1000]
    - [learner_rollouts, 3204.925404, 116117.4487, 1000]
    - [learner_rollouts, 3393.511111, 118781.272, 1000]
    - [learner_rollouts, 3319.739351, 116938.6185, 1000]
    - [learner_rollouts, 2793.135017, 109567.5235, 1000]
    - [learner_rollouts, 3020.053021, 111566.3466, 1000]
    - [learner_rollouts, 3224.517641, 115662.6698, 1000]
wasserstein:
  w1: 0.7030838385
  w2: 0.8304894157
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 29197
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 14.96694949

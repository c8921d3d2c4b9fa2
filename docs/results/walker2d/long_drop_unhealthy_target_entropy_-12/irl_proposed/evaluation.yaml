# treward evaluate --reward runs/w2_long_drop_unhealthy_target_entropy_-12_seed0/reward.yaml --policy runs/w2_long_drop_unhealthy_target_entropy_-12_seed0/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 225.5*rootz + 260.2*rootx_vel + 6.894*foot_left_joint_vel + 497.3*rootz*rootx_vel + 19.14*rootz*foot_left_joint_vel + 43.23*rootx_vel*foot_left_joint_vel + 97.4*rootz*rootx_vel*foot_left_joint_vel + 705.7*rootx_vel^2 + 154*rootx_vel^2*foot_left_joint_vel - 29.42*foot_left_joint - 1.081*foot_joint_vel + 5.868*leg_left_joint_vel - 27.34*foot_left_joint*foot_joint_vel - 49.1*foot_left_joint*leg_left_joint_vel + 50.26*foot_joint_vel*leg_left_joint_vel - 53.5*foot_left_joint*foot_joint_vel*leg_left_joint_vel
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
  policy_file: runs/w2_long_drop_unhealthy_target_entropy_-12_seed0/policy.bin
  pooled:
    episodes: 30
    return_mean: 2659.226488
    return_std: 819.6834782
    mean_x_velocity: 1.895919943
    mean_length: 898.5333333
  std_of_seed_means: 218.7959259
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2414.069675
        return_std: 988.2748099
        mean_x_velocity: 1.787835189
        mean_length: 838.5
        returns: [2701.305924, 3306.643375, 3354.883717, 780.2732903, 738.1834235, 3115.230422, 3686.256312, 2521.917203, 1918.04042, 2017.962663]
        x_velocities: [1.705022796, 2.310356957, 2.358540792, 1.12415356, 0.8445572373, 2.118915807, 2.689989185, 1.525574955, 0.9217107237, 2.279529879]
        lengths: [1000, 1000, 1000, 368, 401, 1000, 1000, 1000, 1000, 616]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2618.308448
        return_std: 826.6481495
        mean_x_velocity: 1.874677696
        mean_length: 883.2
        returns: [382.1158021, 2972.48484, 3067.902628, 3321.485861, 2342.210419, 3087.965431, 3313.105092, 2684.704273, 2822.96216, 2188.14797]
        x_velocities: [0.5958683858, 1.976070799, 2.401107045, 2.325069065, 1.345935937, 2.091561968, 2.316871624, 1.688358064, 1.826516299, 2.179417774]
        lengths: [240, 1000, 903, 1000, 1000, 1000, 1000, 1000, 1000, 689]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2945.301343
        return_std: 460.4278215
        mean_x_velocity: 2.025246942
        mean_length: 973.9
        returns: [2617.131891, 3211.691859, 2589.872854, 3552.936165, 2175.60419, 3515.170567, 3294.203034, 2338.250103, 3043.654344, 3114.498422]
        x_velocities: [1.620769401, 2.215475603, 1.593517281, 2.556634815, 1.873907616, 2.586908781, 2.297737084, 1.342003439, 2.047394987, 2.118120413]
        lengths: [1000, 1000, 1000, 1000, 758, 981, 1000, 1000, 1000, 1000]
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
return_ratio: 0.6709239894
learned_return_gap: 77662.37289
correlation:
  pearson: 0.9949169407
  pearson_without_learner: 0.9962637246
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 265840.1751, 1000]
    - [expert_policy_rollouts, 4048.83688, 267211.1157, 1000]
    - [expert_policy_rollouts, 4053.739877, 268257.7714, 1000]
    - [expert_policy_rollouts, 3987.177222, 263417.5897, 1000]
    - [expert_policy_rollouts, 4065.961421, 268546.7554, 1000]
    - [expert_policy_rollouts, 4028.249693, 266271.6716, 1000]
    - [expert_policy_rollouts, 3982.894051, 263925.0964, 1000]
    - [expert_policy_rollouts, 4002.251265, 264452.0687, 1000]
    - [expert_policy_rollouts, 4014.063106, 264826.9107, 1000]
    - [expert_policy_rollouts, 4052.409166, 267279.4452, 1000]
    - [expert_policy_rollouts, 3962.09528, 262268.2845, 1000]
    - [expert_policy_rollouts, 4063.423989, 267989.6749, 1000]
    - [expert_policy_rollouts, 4010.436724, 265985.6212, 1000]
    - [expert_policy_rollouts, 3930.593707, 261636.8248, 1000]
    - [expert_policy_rollouts, 4070.143932, 268180.597, 1000]
    - [expert_policy_rollouts, 4016.739864, 264932.3597, 1000]
    - [expert_policy_rollouts, 3961.943453, 261994.6938, 1000]
    - [expert_policy_rollouts, 4006.988812, 265103.2459, 1000]
    - [expert_policy_rollouts, 4045.281598, 267530.5433, 1000]
    - [expert_policy_rollouts, 4100.162949, 270616.6541, 1000]
    - [expert_policy_rollouts, 3956.858125, 262536.8575, 1000]
    - [expert_policy_rollouts, 4035.380463, 265705.5368, 1000]
    - [expert_policy_rollouts, 4046.900368, 266992.9777, 1000]
    - [expert_policy_rollouts, 4051.313586, 267638.883, 1000]
    - [expert_policy_rollouts, 4014.125316, 264544.2993, 1000]
    - [expert_policy_rollouts, 4092.590881, 269454.5831, 1000]
    - [expert_policy_rollouts, 4025.654182, 265820.5105, 1000]
    - [expert_policy_rollouts, 4041.784137, 266429.1543, 1000]
    - [expert_policy_rollouts, 4029.548184, 265542.0706, 1000]
    - [expert_policy_rollouts, 4052.981994, 266562.5349, 1000]
    - [expert_policy_rollouts, 4033.013824, 265758.1382, 1000]
    - [expert_policy_rollouts, 4046.21099, 266871.6759, 1000]
    - [expert_policy_rollouts, 4001.231432, 264763.9364, 1000]
    - [expert_policy_rollouts, 4016.972984, 265046.3291, 1000]
    - [expert_policy_rollouts, 4044.068936, 267077.6177, 1000]
    - [expert_policy_rollouts, 3979.044438, 262404.4624, 1000]
    - [expert_policy_rollouts, 4005.635159, 264488.2582, 1000]
    - [expert_policy_rollouts, 4065.203026, 268826.0486, 1000]
    - [expert_policy_rollouts, 3986.72055, 263465.0807, 1000]
    - [expert_policy_rollouts, 4004.530761, 264516.6896, 1000]
    - [expert_policy_rollouts, 3989.665755, 262988.0686, 1000]
    - [expert_policy_rollouts, 4016.834086, 264475.2143, 1000]
    - [expert_policy_rollouts, 4002.071921, 263787.1737, 1000]
    - [expert_policy_rollouts, 4096.994205, 271104.6658, 1000]
    - [expert_policy_rollouts, 4064.99352, 268437.745, 1000]
    - [expert_policy_rollouts, 4049.110631, 267092.5868, 1000]
    - [expert_policy_rollouts, 4070.198575, 268270.6485, 1000]
    - [expert_policy_rollouts, 3987.933218, 263113.7539, 1000]
    - [expert_policy_rollouts, 3994.965658, 263913.0689, 1000]
    - [expert_policy_rollouts, 4056.674163, 267561.6016, 1000]
    - [non_expert_demos, 1120.359104, 81054.96667, 1000]
    - [non_expert_demos, 278.0873761, 51803.36045, 1000]
    - [non_expert_demos, 943.4826739, 85220.71763, 1000]
    - [non_expert_demos, 1664.709049, 109071.8598, 1000]
    - [non_expert_demos, 904.8202862, 60216.03584, 1000]
    - [non_expert_demos, 703.5976451, 55460.86562, 1000]
    - [non_expert_demos, 57.64397279, 31826.62077, 1000]
    - [non_expert_demos, 1178.809541, 91545.68367, 1000]
    - [non_expert_demos, 983.7467352, 84128.40957, 1000]
    - [non_expert_demos, 159.695959, 45058.43786, 1000]
    - [non_expert_demos, 854.2715026, 71015.11915, 1000]
    - [non_expert_demos, 1263.081185, 90780.91007, 1000]
    - [non_expert_demos, 790.5053699, 60673.68361, 1000]
    - [non_expert_demos, 864.2927702, 54380.52329, 1000]
    - [non_expert_demos, 680.0138701, 51715.98267, 1000]
    - [non_expert_demos, 1306.722745, 94310.26345, 1000]
    - [non_expert_demos, 831.3384096, 75224.56895, 1000]
    - [non_expert_demos, 1011.817843, 70274.86606, 1000]
    - [non_expert_demos, 976.5769086, 61421.97984, 1000]
    - [non_expert_demos, 1313.924461, 99851.91892, 1000]
    - [non_expert_demos, 950.5543833, 75167.8808, 1000]
    - [non_expert_demos, 886.2406551, 84914.09885, 1000]
    - [non_expert_demos, 909.4759795, 73505.86786, 1000]
    - [non_expert_demos, 694.931311, 58317.59182, 1000]
    - [non_expert_demos, 1028.806988, 68852.09633, 1000]
    - [non_expert_demos, 1031.115207, 98756.07844, 1000]
    - [non_expert_demos, 875.0306982, 55176.90584, 1000]
    - [non_expert_demos, 887.1259189, 61030.04703, 1000]
    - [non_expert_demos, 1163.803653, 77807.80838, 1000]
    - [non_expert_demos, 883.1051273, 68622.65332, 1000]
    - [non_expert_demos, 804.2867271, 56368.77868, 1000]
    - [non_expert_demos, 522.3901396, 61894.99331, 1000]
    - [non_expert_demos, 228.4655711, 53954.10082, 1000]
    - [non_expert_demos, 83.27403145, 49727.48387, 1000]
    - [non_expert_demos, 183.4977151, 47331.58044, 1000]
    - [non_expert_demos, 865.8041401, 59134.83843, 1000]
    - [non_expert_demos, 924.2214697, 56852.19335, 1000]
    - [non_expert_demos, 443.7344638, 63800.33101, 1000]
    - [non_expert_demos, 219.4157856, 49277.87586, 1000]
    - [non_expert_demos, 722.5765014, 54581.56843, 1000]
    - [non_expert_demos, 821.9534999, 81896.82721, 1000]
    - [non_expert_demos, 995.8941649, 65323.10516, 1000]
    - [non_expert_demos, 917.2041509, 64613.15687, 1000]
    - [non_expert_demos, 1038.934101, 74113.41239, 1000]
    - [non_expert_demos, 1173.567872, 71269.56043, 1000]
    - [non_expert_demos, 543.2635738, 52699.49646, 1000]
    - [non_expert_demos, 914.2767352, 68388.86586, 1000]
    - [non_expert_demos, 817.162339, 74446.18866, 1000]
    - [non_expert_demos, 1190.050936, 77171.35372, 1000]
    - [non_expert_demos, 761.1889444, 73463.96656, 1000]
    - [learner_rollouts, 2591.438347, 189011.9753, 1000]
    - [learner_rollouts, 2994.3761, 206332.7418, 1000]
    - [learner_rollouts, 2414.06158, 181716.7485, 1000]
    - [learner_rollouts, 2576.997288, 184907.1373, 1000]
    - [learner_rollouts, 1492.379372, 141844.4499, 1000]
    - [learner_rollouts, 161.7516051, 22266.40912, 173]
    - [learner_rollouts, 2401.55622, 180479.4941, 1000]
    - [learner_rollouts, 2374.430961, 165861.662, 835]
    - [learner_rollouts, 2518.884294, 186516.6892, 1000]
    - [learner_rollouts, 1966.410442, 137379.8331, 702]
    - [learner_rollouts, 3188.921454, 215240.0608, 1000]
    - [learner_rollouts, 2908.818362, 206688.3647, 1000]
    - [learner_rollouts, 201.3515333, 21432.78766, 149]
    - [learner_rollouts, 171.0736592, 22943.92121, 176]
    - [learner_rollouts, 2638.120434, 183212.2251, 882]
    - [learner_rollouts, 3415.973592, 228576.7616, 1000]
    - [learner_rollouts, 1502.772228, 117266.9784, 631]
    - [learner_rollouts, 3154.933658, 213476.6052, 1000]
    - [learner_rollouts, 2497.486524, 188152.8602, 1000]
    - [learner_rollouts, 2800.57067, 199738.7535, 1000]
    - [learner_rollouts, 1665.918461, 111316.1529, 512]
    - [learner_rollouts, 3023.234273, 206836.5177, 1000]
    - [learner_rollouts, 2525.595707, 191033.3356, 1000]
    - [learner_rollouts, 3523.754403, 227670.739, 1000]
    - [learner_rollouts, 197.6241067, 20850.77282, 145]
    - [learner_rollouts, 443.4087266, 47804.8843, 341]
    - [learner_rollouts, 198.2070923, 21148.2657, 154]
    - [learner_rollouts, 2656.553566, 190207.65, 1000]
    - [learner_rollouts, 2493.596503, 189510.4714, 1000]
    - [learner_rollouts, 2810.020597, 198695.6179, 1000]
    - [learner_rollouts, 3127.192935, 208416.2629, 1000]
    - [learner_rollouts, 954.9226569, 83630.91449, 490]
    - [learner_rollouts, 210.7367187, 21782.46888, 156]
    - [learner_rollouts, 3492.524311, 230214.7332, 1000]
    - [learner_rollouts, 164.341967, 21864.24687, 169]
    - [learner_rollouts, 3226.356147, 216075.9185, 1000]
    - [learner_rollouts, 2542.475329, 189295.8548, 1000]
    - [learner_rollouts, 2561.248406, 192477.7651, 1000]
    - [learner_rollouts, 2607.557535, 187420.0936, 1000]
    - [learner_rollouts, 2967.537659, 207843.4138, 1000]
    - [learner_rollouts, 2321.219127, 181060.5759, 1000]
    - [learner_rollouts, 201.6511391, 21191.45809, 150]
    - [learner_rollouts, 2372.970353, 181704.4382, 1000]
    - [learner_rollouts, 3190.599043, 212463.0807, 1000]
    - [learner_rollouts, 3070.576242, 211191.1021, 1000]
    - [learner_rollouts, 1045.56839, 82494.14372, 488]
    - [learner_rollouts, 3542.021179, 230656.406, 1000]
    - [learner_rollouts, 3248.105321, 210582.2232, 1000]
    - [learner_rollouts, 2802.055071, 192213.1726, 932]
    - [learner_rollouts, 3269.64941, 217146.6076, 1000]
wasserstein:
  w1: 0.8416027961
  w2: 0.8940428673
  states_per_set: 1000
  expert_states_available: 139000
  learner_states_available: 26956
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 15.49318283

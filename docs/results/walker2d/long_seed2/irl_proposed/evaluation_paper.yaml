# treward evaluate --reward runs/walker_long_s2/reward.yaml --policy runs/walker_long_s2/policy.bin --bag walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 207.4*rootx_vel + 4.302*rootz_vel - 1.701*rooty_vel + 48.04*rootx_vel*rootz_vel - 18.56*rootx_vel*rooty_vel + 109.9*rootz_vel*rooty_vel + 618.3*rootx_vel*rootz_vel*rooty_vel - 10.07*foot_left_joint - 176.9*foot_left_joint*rootx_vel + 127.2*rootz - 1.344*thigh_joint_vel + 6.873*foot_left_joint_vel - 1.715*rootz*thigh_joint_vel + 19.93*rootz*foot_left_joint_vel - 24.03*thigh_joint_vel*foot_left_joint_vel - 67.85*rootz*thigh_joint_vel*foot_left_joint_vel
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
  policy_file: runs/walker_long_s2/policy.bin
  pooled:
    episodes: 5
    return_mean: 3279.137337
    return_std: 174.4063239
    mean_x_velocity: 2.282618167
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 3279.137337
        return_std: 174.4063239
        mean_x_velocity: 2.282618167
        mean_length: 1000
        returns: [3305.773424, 3210.422401, 3405.864036, 3488.819682, 2984.807143]
        x_velocities: [2.309274396, 2.213779959, 2.409477148, 2.492381103, 1.988178231]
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
return_ratio: 0.8727120981
correlation:
  pearson: 0.9916359338
  pearson_without_learner: 0.9934298536
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 123037.7492, 1000]
    - [expert_policy_rollouts, 4050.522506, 123749.671, 1000]
    - [expert_policy_rollouts, 4010.569142, 124433.4226, 1000]
    - [expert_policy_rollouts, 4047.351904, 124169.5155, 1000]
    - [expert_policy_rollouts, 328.8863782, 19086.63021, 1000]
    - [expert_policy_rollouts, 3809.318722, 121723.1966, 1000]
    - [expert_policy_rollouts, 3953.900277, 122609.3838, 1000]
    - [expert_policy_rollouts, 4059.816216, 125024.7252, 1000]
    - [expert_policy_rollouts, 3920.216514, 121262.6781, 1000]
    - [expert_policy_rollouts, -2.757472406, 14253.25293, 1000]
    - [expert_policy_rollouts, 4013.680264, 124643.2875, 1000]
    - [expert_policy_rollouts, 3974.038183, 122568.6345, 1000]
    - [expert_policy_rollouts, 4011.498884, 124212.8001, 1000]
    - [expert_policy_rollouts, 3944.35213, 122592.2992, 1000]
    - [expert_policy_rollouts, 3895.089067, 118290.9992, 1000]
    - [expert_policy_rollouts, 3852.025176, 120599.4934, 1000]
    - [expert_policy_rollouts, 3985.930231, 123504.8359, 1000]
    - [expert_policy_rollouts, 3933.24386, 120018.1828, 1000]
    - [expert_policy_rollouts, 3948.465411, 122132.7561, 1000]
    - [expert_policy_rollouts, 122.7382898, 18471.62438, 1000]
    - [expert_policy_rollouts, 3961.050537, 123403.9744, 1000]
    - [expert_policy_rollouts, 3967.605994, 123908.9227, 1000]
    - [expert_policy_rollouts, 4025.30083, 124291.8644, 1000]
    - [expert_policy_rollouts, 4038.710449, 124550.6777, 1000]
    - [expert_policy_rollouts, 3841.864613, 121235.1928, 1000]
    - [expert_policy_rollouts, 3983.674712, 123953.0211, 1000]
    - [expert_policy_rollouts, 3308.229192, 103730.7725, 1000]
    - [expert_policy_rollouts, 219.944023, 22736.4731, 1000]
    - [expert_policy_rollouts, 3982.719011, 123109.9921, 1000]
    - [expert_policy_rollouts, 3763.879409, 119141.0719, 1000]
    - [expert_policy_rollouts, 3990.146662, 123498.8437, 1000]
    - [expert_policy_rollouts, 90.78321268, 19398.86502, 1000]
    - [expert_policy_rollouts, 3975.686563, 123624.2295, 1000]
    - [expert_policy_rollouts, 3939.644988, 123357.3542, 1000]
    - [expert_policy_rollouts, 4021.606339, 123806.6346, 1000]
    - [expert_policy_rollouts, 3863.536949, 120870.762, 1000]
    - [expert_policy_rollouts, 3887.758608, 121860.4389, 1000]
    - [expert_policy_rollouts, 4052.26412, 124290.3101, 1000]
    - [expert_policy_rollouts, 3946.702148, 123383.0381, 1000]
    - [expert_policy_rollouts, 4035.719208, 124721.4499, 1000]
    - [expert_policy_rollouts, 4089.728085, 125326.0563, 1000]
    - [expert_policy_rollouts, 4035.218804, 124723.7745, 1000]
    - [expert_policy_rollouts, 4031.727799, 124112.285, 1000]
    - [expert_policy_rollouts, 4036.115469, 124152.7447, 1000]
    - [expert_policy_rollouts, 3646.560069, 114346.8116, 1000]
    - [expert_policy_rollouts, 3977.885922, 123382.0241, 1000]
    - [expert_policy_rollouts, 4031.24677, 123795.0321, 1000]
    - [expert_policy_rollouts, 3952.984449, 123740.5903, 1000]
    - [expert_policy_rollouts, 4007.579286, 124060.8733, 1000]
    - [expert_policy_rollouts, 3952.079269, 122931.9074, 1000]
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
    - [learner_rollouts, 2607.392881, 95761.9272, 1000]
    - [learner_rollouts, 3360.849015, 108843.2391, 1000]
    - [learner_rollouts, 2926.451057, 100377.9373, 1000]
    - [learner_rollouts, 3585.101901, 111606.7464, 1000]
    - [learner_rollouts, 2932.047442, 100849.659, 1000]
    - [learner_rollouts, 3055.237719, 102233.3545, 1000]
    - [learner_rollouts, 3091.354067, 104080.7754, 1000]
    - [learner_rollouts, 2966.023102, 100379.5993, 1000]
    - [learner_rollouts, 813.0467209, 37790.98378, 1000]
    - [learner_rollouts, 3182.585089, 103382.05, 1000]
    - [learner_rollouts, 2792.168258, 98605.27865, 1000]
    - [learner_rollouts, 2879.192592, 99077.68838, 1000]
    - [learner_rollouts, 3472.168955, 109903.9514, 1000]
    - [learner_rollouts, 2718.952413, 98020.26151, 1000]
    - [learner_rollouts, 3116.753156, 104136.4897, 1000]
    - [learner_rollouts, 3445.214492, 109392.4299, 1000]
    - [learner_rollouts, 2323.727929, 91238.60608, 1000]
    - [learner_rollouts, 2838.838514, 98508.19449, 1000]
    - [learner_rollouts, 2926.497087, 101404.5986, 1000]
    - [learner_rollouts, 2701.445679, 96838.30101, 1000]
    - [learner_rollouts, 3186.306438, 102983.9702, 1000]
    - [learner_rollouts, 3492.745263, 109646.4396, 1000]
    - [learner_rollouts, 2729.730883, 96945.63869, 1000]
    - [learner_rollouts, 3248.832151, 106683.8845, 1000]
    - [learner_rollouts, 2697.19598, 95350.14463, 1000]
    - [learner_rollouts, 3190.358383, 104234.4565, 1000]
    - [learner_rollouts, 3513.594327, 110422.195, 1000]
    - [learner_rollouts, 3110.910344, 103410.2165, 1000]
    - [learner_rollouts, 3208.142716, 104720.7202, 1000]
    - [learner_rollouts, 3066.486187, 101837.8626, 1000]
    - [learner_rollouts, 2860.177959, 96707.79617, 1000]
    - [learner_rollouts, 2840.494958, 99444.40885, 1000]
    - [learner_rollouts, 2716.934747, 98699.18539, 1000]
    - [learner_rollouts, 2457.12605, 92405.03411, 1000]
    - [learner_rollouts, 3010.930862, 102844.8469, 1000]
    - [learner_rollouts, 2691.432817, 95699.90078, 1000]
    - [learner_rollouts, 3248.646484, 106496.0863, 1000]
    - [learner_rollouts, 3269.601975, 105372.277, 1000]
    - [learner_rollouts, 3025.287686, 101903.9761, 1000]
    - [learner_rollouts, 3444.476058, 109770.1015, 1000]
    - [learner_rollouts, 255.076485, 17235.32918, 1000]
    - [learner_rollouts, 3169.256918, 103059.019, 1000]
    - [learner_rollouts, 3165.334832, 103967.3895, 1000]
    - [learner_rollouts, 3155.670004, 104796.7595, 1000]
    - [learner_rollouts, 117.0127772, 20902.36385, 1000]
    - [learner_rollouts, 2982.842284, 102785.0833, 1000]
    - [learner_rollouts, 2935.657033, 100187.7149, 1000]
    - [learner_rollouts, 2908.039747, 99940.94601, 1000]
    - [learner_rollouts, 3213.414301, 106312.3092, 1000]
    - [learner_rollouts, 2902.990541, 100304.8062, 1000]
wasserstein:
  w1: 0.7697050769
  w2: 0.8575004152
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 12.52036679

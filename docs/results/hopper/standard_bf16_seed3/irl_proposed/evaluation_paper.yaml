# treward evaluate --reward runs/hopper_bf16_seed3/reward.yaml --policy runs/hopper_bf16_seed3/policy.bin --bag bags/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 4.073*foot_joint + 0.4417*rootz_vel - 104.7*foot_joint*rootz_vel + 426.7*rootz + 7.546*rootz*foot_joint + 0.77*rootz*rootz_vel - 201.4*rootz*foot_joint*rootz_vel + 283.1*rootx_vel + 463.8*rootz*rootx_vel + 10.93*foot_joint*rootx_vel + 19.55*rootz*foot_joint*rootx_vel + 209.2*rootz^2
reward_parameters: 12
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
  policy_file: runs/hopper_bf16_seed3/policy.bin
  pooled:
    episodes: 5
    return_mean: 2797.422838
    return_std: 25.85106488
    mean_x_velocity: 1.798484655
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 2797.422838
        return_std: 25.85106488
        mean_x_velocity: 1.798484655
        mean_length: 1000
        returns: [2836.110429, 2768.768481, 2768.495351, 2804.834029, 2808.9059]
        x_velocities: [1.83714751, 1.769853433, 1.769579671, 1.80589425, 1.809948412]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/hopper_expert.bin
  pooled:
    episodes: 5
    return_mean: 3382.104647
    return_std: 29.9111895
    mean_x_velocity: 2.383005656
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 3382.104647
        return_std: 29.9111895
        mean_x_velocity: 2.383005656
        mean_length: 1000
        returns: [3371.416126, 3369.123878, 3440.26276, 3375.193335, 3354.527137]
        x_velocities: [2.372313484, 2.370037219, 2.441166063, 2.376114797, 2.355396719]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 100
  return_mean: 2896.27899
  return_std: 627.2191142
expert_reference: expert_demos
expert_return: 2896.27899
return_ratio: 0.9658678766
learned_return_gap: -47287.56415
correlation:
  pearson: 0.9777320547
  pearson_without_learner: 0.9948661569
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3376.673001, 484898.1967, 1000]
    - [expert_policy_rollouts, 2278.574177, 334298.3222, 1000]
    - [expert_policy_rollouts, 3329.538441, 479440.673, 1000]
    - [expert_policy_rollouts, 3337.329445, 481270.6243, 1000]
    - [expert_policy_rollouts, 3093.901403, 435672.4721, 1000]
    - [expert_policy_rollouts, 2153.162503, 299162.844, 1000]
    - [expert_policy_rollouts, 2282.471357, 310981.5045, 1000]
    - [expert_policy_rollouts, 3341.770482, 479401.6859, 1000]
    - [expert_policy_rollouts, 3326.727627, 478790.6017, 1000]
    - [expert_policy_rollouts, 3355.139139, 484149.3693, 1000]
    - [expert_policy_rollouts, 1960.100934, 314511.4868, 1000]
    - [expert_policy_rollouts, 2185.099435, 306410.8776, 1000]
    - [expert_policy_rollouts, 1164.691329, 184277.3041, 1000]
    - [expert_policy_rollouts, 2442.455381, 341675.9193, 1000]
    - [expert_policy_rollouts, 2221.794183, 312993.461, 1000]
    - [expert_policy_rollouts, 3195.925888, 428879.1708, 1000]
    - [expert_policy_rollouts, 1628.532155, 284984.122, 1000]
    - [expert_policy_rollouts, 1652.902303, 226681.6962, 1000]
    - [expert_policy_rollouts, 3424.772644, 483246.3675, 1000]
    - [expert_policy_rollouts, 2252.969267, 331672.1311, 1000]
    - [expert_policy_rollouts, 2760.611227, 368811.4524, 1000]
    - [expert_policy_rollouts, 2745.665769, 377394.8141, 1000]
    - [expert_policy_rollouts, 3339.678877, 478939.982, 1000]
    - [expert_policy_rollouts, 3360.12172, 455486.4667, 1000]
    - [expert_policy_rollouts, 3311.968012, 477304.1689, 1000]
    - [expert_policy_rollouts, 3385.48181, 486504.9959, 1000]
    - [expert_policy_rollouts, 3359.814318, 481208.4243, 1000]
    - [expert_policy_rollouts, 3353.994761, 444830.3752, 1000]
    - [expert_policy_rollouts, 3354.721754, 482736.0599, 1000]
    - [expert_policy_rollouts, 1970.421182, 312208.1324, 1000]
    - [expert_policy_rollouts, 1930.886887, 277465.1185, 1000]
    - [expert_policy_rollouts, 3358.551798, 482301.4992, 1000]
    - [expert_policy_rollouts, 3353.835719, 482697.6042, 1000]
    - [expert_policy_rollouts, 3224.602785, 452537.7433, 1000]
    - [expert_policy_rollouts, 3300.719281, 455533.7942, 1000]
    - [expert_policy_rollouts, 3464.449671, 476158.7136, 1000]
    - [expert_policy_rollouts, 2813.686007, 382355.1969, 1000]
    - [expert_policy_rollouts, 3357.226103, 481965.4823, 1000]
    - [expert_policy_rollouts, 3359.154847, 481706.8895, 1000]
    - [expert_policy_rollouts, 3380.636509, 482993.7945, 1000]
    - [expert_policy_rollouts, 2060.282849, 292820.9804, 1000]
    - [expert_policy_rollouts, 2859.716902, 390686.5075, 1000]
    - [expert_policy_rollouts, 2478.485975, 355971.0566, 1000]
    - [expert_policy_rollouts, 1892.086776, 319711.4919, 1000]
    - [expert_policy_rollouts, 2862.075432, 379546.378, 1000]
    - [expert_policy_rollouts, 3367.811842, 483222.8212, 1000]
    - [expert_policy_rollouts, 1280.36026, 256196.0032, 1000]
    - [expert_policy_rollouts, 3336.548365, 479600.9869, 1000]
    - [expert_policy_rollouts, 2993.684184, 408341.8268, 1000]
    - [expert_policy_rollouts, 3318.432884, 479862.0147, 1000]
    - [non_expert_demos, 356.8176428, 46512.28862, 138]
    - [non_expert_demos, 524.5630916, 62346.2149, 175]
    - [non_expert_demos, 539.4126617, 66062.44699, 177]
    - [non_expert_demos, 16.02808935, 5751.07233, 23]
    - [non_expert_demos, 48.0373694, 17132.35268, 69]
    - [non_expert_demos, 548.4131757, 66411.56456, 178]
    - [non_expert_demos, 549.3959249, 65410.62454, 181]
    - [non_expert_demos, 624.7874542, 78134.95683, 207]
    - [non_expert_demos, 549.0829718, 67325.6197, 179]
    - [non_expert_demos, 552.783422, 67157.97717, 178]
    - [non_expert_demos, 19.10565975, 6166.789031, 24]
    - [non_expert_demos, 39.56042605, 13722.17501, 55]
    - [non_expert_demos, 557.0191899, 68146.59114, 180]
    - [non_expert_demos, 558.5926988, 67550.78752, 180]
    - [non_expert_demos, 502.0277962, 60289.4684, 167]
    - [non_expert_demos, 573.8676708, 67694.23332, 184]
    - [non_expert_demos, 349.484184, 44650.39705, 137]
    - [non_expert_demos, 358.5263713, 46957.72335, 140]
    - [non_expert_demos, 542.6291692, 66539.37144, 177]
    - [non_expert_demos, 553.5837508, 67302.52263, 178]
    - [learner_rollouts, 2861.208235, 464513.1639, 1000]
    - [learner_rollouts, 2809.760484, 458045.8086, 1000]
    - [learner_rollouts, 2809.678955, 461520.7035, 1000]
    - [learner_rollouts, 2798.100758, 458642.2831, 1000]
    - [learner_rollouts, 2799.257198, 458938.5959, 1000]
    - [learner_rollouts, 2836.696516, 459887.5631, 1000]
    - [learner_rollouts, 2834.044128, 461556.4488, 1000]
    - [learner_rollouts, 2823.097806, 462291.8322, 1000]
    - [learner_rollouts, 2801.251736, 457704.4035, 1000]
    - [learner_rollouts, 2864.151001, 466145.2424, 1000]
    - [learner_rollouts, 2817.094913, 461668.0842, 1000]
    - [learner_rollouts, 2854.08359, 462119.6767, 1000]
    - [learner_rollouts, 2834.038149, 461105.104, 1000]
    - [learner_rollouts, 2784.371729, 458591.4152, 1000]
    - [learner_rollouts, 2850.430687, 462954.428, 1000]
    - [learner_rollouts, 2837.261144, 462234.0231, 1000]
    - [learner_rollouts, 2818.147596, 459291.0896, 1000]
    - [learner_rollouts, 2801.063994, 458236.604, 1000]
    - [learner_rollouts, 2864.475893, 464119.52, 1000]
    - [learner_rollouts, 2792.32086, 454354.2322, 1000]
    - [learner_rollouts, 2846.658308, 462847.6457, 1000]
    - [learner_rollouts, 2772.187255, 454882.1333, 1000]
    - [learner_rollouts, 2847.655398, 461686.104, 1000]
    - [learner_rollouts, 2844.214739, 462000.9517, 1000]
    - [learner_rollouts, 2838.707209, 461462.0255, 1000]
    - [learner_rollouts, 2870.410466, 467046.1539, 1000]
    - [learner_rollouts, 2833.666235, 464063.448, 1000]
    - [learner_rollouts, 2813.125674, 458858.4539, 1000]
    - [learner_rollouts, 2856.822251, 462476.0025, 1000]
    - [learner_rollouts, 2834.316243, 462913.2099, 1000]
    - [learner_rollouts, 2828.001824, 461301.8663, 1000]
    - [learner_rollouts, 2844.927646, 463731.5449, 1000]
    - [learner_rollouts, 2824.423686, 462011.6319, 1000]
    - [learner_rollouts, 2816.286028, 461767.8286, 1000]
    - [learner_rollouts, 2855.510976, 464425.8966, 1000]
    - [learner_rollouts, 2842.615828, 460570.7173, 1000]
    - [learner_rollouts, 2813.627756, 460631.4858, 1000]
    - [learner_rollouts, 2831.462995, 461892.1002, 1000]
    - [learner_rollouts, 2842.817155, 462430.5693, 1000]
    - [learner_rollouts, 2844.958219, 462061.227, 1000]
    - [learner_rollouts, 2794.506532, 457835.5673, 1000]
    - [learner_rollouts, 2862.734294, 464700.8707, 1000]
    - [learner_rollouts, 2826.099064, 459878.5479, 1000]
    - [learner_rollouts, 2826.256281, 460643.4051, 1000]
    - [learner_rollouts, 2833.109125, 462941.7984, 1000]
    - [learner_rollouts, 2839.786356, 461160.8009, 1000]
    - [learner_rollouts, 2848.584694, 462654.6054, 1000]
    - [learner_rollouts, 2801.615602, 457852.0894, 1000]
    - [learner_rollouts, 2817.139524, 459131.3783, 1000]
    - [learner_rollouts, 2834.214317, 461419.6666, 1000]
    - [learner_rollouts, 2800.967632, 458974.8888, 1000]
    - [learner_rollouts, 2832.196018, 461388.6982, 1000]
    - [learner_rollouts, 2827.418849, 458615.1018, 1000]
    - [learner_rollouts, 2815.160418, 459547.7499, 1000]
    - [learner_rollouts, 2855.904793, 463007.1081, 1000]
    - [learner_rollouts, 2852.605544, 464040.8773, 1000]
    - [learner_rollouts, 2835.316821, 460756.2241, 1000]
    - [learner_rollouts, 2817.878178, 460528.335, 1000]
    - [learner_rollouts, 2794.258128, 458609.138, 1000]
    - [learner_rollouts, 2809.148757, 458075.2798, 1000]
    - [learner_rollouts, 2851.733675, 464086.4372, 1000]
    - [learner_rollouts, 2840.829638, 463219.4988, 1000]
    - [learner_rollouts, 2827.471096, 460161.8249, 1000]
    - [learner_rollouts, 2833.234526, 461936.6211, 1000]
    - [learner_rollouts, 2834.812866, 460982.1857, 1000]
    - [learner_rollouts, 2826.312598, 462028.4039, 1000]
    - [learner_rollouts, 2807.655526, 458675.4047, 1000]
    - [learner_rollouts, 2815.56194, 458921.6281, 1000]
    - [learner_rollouts, 2801.108457, 456380.3628, 1000]
    - [learner_rollouts, 2825.818853, 461701.4994, 1000]
    - [learner_rollouts, 2825.794991, 461020.5168, 1000]
    - [learner_rollouts, 2812.570831, 461013.3625, 1000]
    - [learner_rollouts, 2831.685139, 461321.3913, 1000]
    - [learner_rollouts, 2824.886054, 462747.0288, 1000]
    - [learner_rollouts, 2824.771376, 459610.8886, 1000]
    - [learner_rollouts, 2816.641652, 459901.7281, 1000]
    - [learner_rollouts, 2848.185731, 461806.4358, 1000]
    - [learner_rollouts, 2826.363703, 461915.2504, 1000]
    - [learner_rollouts, 2835.155167, 460485.6339, 1000]
    - [learner_rollouts, 2814.373593, 460736.4504, 1000]
wasserstein:
  w1: 0.391199256
  w2: 0.4121346926
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 10.65198949

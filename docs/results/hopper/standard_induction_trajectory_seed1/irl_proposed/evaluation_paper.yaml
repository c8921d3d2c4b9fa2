# treward evaluate --reward runs/hopper_induction_trajectory_seed1/reward.yaml --policy runs/hopper_induction_trajectory_seed1/policy.bin --bag bags/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
reward_expression: 0.1639*foot_joint - 0.433*rootz_vel - 47.48*foot_joint*rootz_vel + 78.07*rootz + 0.3398*rootz*foot_joint - 0.6712*rootz*rootz_vel - 82.45*rootz*foot_joint*rootz_vel + 216.1*rootx_vel + 343.3*rootz*rootx_vel + 4.086*foot_joint*rootx_vel + 6.996*rootz*foot_joint*rootx_vel + 26.48*rootz^2 + 411.2*leg_joint^3 - 306.3*leg_joint^2 - 668.8*rootz*leg_joint^2 - 64.77*thigh_joint_vel^2*leg_joint_vel + 106.7*foot_joint*thigh_joint_vel*leg_joint_vel - 5.494*foot_joint_vel^3 - 490.7*rooty*leg_joint + 1595*rooty*leg_joint^2
reward_parameters: 20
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
  policy_file: runs/hopper_induction_trajectory_seed1/policy.bin
  pooled:
    episodes: 5
    return_mean: 2654.562945
    return_std: 562.6859538
    mean_x_velocity: 1.765015278
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 2654.562945
        return_std: 562.6859538
        mean_x_velocity: 1.765015278
        mean_length: 1000
        returns: [2943.411519, 3044.764305, 2815.724542, 2930.31494, 1538.59942]
        x_velocities: [1.944364856, 2.04573449, 1.816733983, 1.931334987, 1.086908075]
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
return_ratio: 0.9165425549
correlation:
  pearson: 0.05090517701
  pearson_without_learner: 0.2827090311
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3376.673001, 177282.4806, 1000]
    - [expert_policy_rollouts, 2278.574177, 542667.4241, 1000]
    - [expert_policy_rollouts, 3329.538441, 174810.3001, 1000]
    - [expert_policy_rollouts, 3337.329445, 175327.4795, 1000]
    - [expert_policy_rollouts, 3093.901403, 248981.5559, 1000]
    - [expert_policy_rollouts, 2153.162503, 623223.9168, 1000]
    - [expert_policy_rollouts, 2282.471357, 613208.9027, 1000]
    - [expert_policy_rollouts, 3341.770482, 174321.1997, 1000]
    - [expert_policy_rollouts, 3326.727627, 173857.4565, 1000]
    - [expert_policy_rollouts, 3355.139139, 176419.0146, 1000]
    - [expert_policy_rollouts, 1960.100934, 545802.2907, 1000]
    - [expert_policy_rollouts, 2185.099435, 616876.1011, 1000]
    - [expert_policy_rollouts, 1164.691329, 837589.6277, 1000]
    - [expert_policy_rollouts, 2442.455381, 525177.1233, 1000]
    - [expert_policy_rollouts, 2221.794183, 543325.6076, 1000]
    - [expert_policy_rollouts, 3195.925888, 323277.4157, 1000]
    - [expert_policy_rollouts, 1628.532155, 621875.5151, 1000]
    - [expert_policy_rollouts, 1652.902303, 823837.779, 1000]
    - [expert_policy_rollouts, 3424.772644, 177962.0033, 1000]
    - [expert_policy_rollouts, 2252.969267, 546229.6704, 1000]
    - [expert_policy_rollouts, 2760.611227, 474376.9273, 1000]
    - [expert_policy_rollouts, 2745.665769, 455197.7881, 1000]
    - [expert_policy_rollouts, 3339.678877, 174298.4949, 1000]
    - [expert_policy_rollouts, 3360.12172, 230259.4409, 1000]
    - [expert_policy_rollouts, 3311.968012, 173685.7054, 1000]
    - [expert_policy_rollouts, 3385.48181, 177900.1296, 1000]
    - [expert_policy_rollouts, 3359.814318, 175531.2632, 1000]
    - [expert_policy_rollouts, 3353.994761, 288199.8294, 1000]
    - [expert_policy_rollouts, 3354.721754, 175861.7063, 1000]
    - [expert_policy_rollouts, 1970.421182, 557402.111, 1000]
    - [expert_policy_rollouts, 1930.886887, 659310.4472, 1000]
    - [expert_policy_rollouts, 3358.551798, 176381.0712, 1000]
    - [expert_policy_rollouts, 3353.835719, 175722.373, 1000]
    - [expert_policy_rollouts, 3224.602785, 198818.0168, 1000]
    - [expert_policy_rollouts, 3300.719281, 231244.711, 1000]
    - [expert_policy_rollouts, 3464.449671, 159350.0116, 1000]
    - [expert_policy_rollouts, 2813.686007, 432113.6259, 1000]
    - [expert_policy_rollouts, 3357.226103, 175641.1887, 1000]
    - [expert_policy_rollouts, 3359.154847, 175421.3458, 1000]
    - [expert_policy_rollouts, 3380.636509, 176572.8475, 1000]
    - [expert_policy_rollouts, 2060.282849, 658587.1513, 1000]
    - [expert_policy_rollouts, 2859.716902, 397662.93, 1000]
    - [expert_policy_rollouts, 2478.485975, 473970.433, 1000]
    - [expert_policy_rollouts, 1892.086776, 502416.982, 1000]
    - [expert_policy_rollouts, 2862.075432, 491911.2987, 1000]
    - [expert_policy_rollouts, 3367.811842, 176681.0504, 1000]
    - [expert_policy_rollouts, 1280.36026, 631620.0243, 1000]
    - [expert_policy_rollouts, 3336.548365, 174668.3247, 1000]
    - [expert_policy_rollouts, 2993.684184, 389910.9977, 1000]
    - [expert_policy_rollouts, 3318.432884, 174587.7695, 1000]
    - [non_expert_demos, 356.8176428, 16236.44932, 138]
    - [non_expert_demos, 524.5630916, 25075.35892, 175]
    - [non_expert_demos, 539.4126617, 23750.44606, 177]
    - [non_expert_demos, 16.02808935, -681.6762743, 23]
    - [non_expert_demos, 48.0373694, 67.84067568, 69]
    - [non_expert_demos, 548.4131757, 23687.23898, 178]
    - [non_expert_demos, 549.3959249, 25364.4449, 181]
    - [non_expert_demos, 624.7874542, 27255.92637, 207]
    - [non_expert_demos, 549.0829718, 23821.21749, 179]
    - [non_expert_demos, 552.783422, 23741.04272, 178]
    - [non_expert_demos, 19.10565975, -695.1397474, 24]
    - [non_expert_demos, 39.56042605, -1370.412725, 55]
    - [non_expert_demos, 557.0191899, 22455.89045, 180]
    - [non_expert_demos, 558.5926988, 24424.87891, 180]
    - [non_expert_demos, 502.0277962, 22597.92075, 167]
    - [non_expert_demos, 573.8676708, 26731.25942, 184]
    - [non_expert_demos, 349.484184, 14500.59116, 137]
    - [non_expert_demos, 358.5263713, 16806.03482, 140]
    - [non_expert_demos, 542.6291692, 22409.23031, 177]
    - [non_expert_demos, 553.5837508, 23105.13619, 178]
    - [learner_rollouts, 1607.491105, 102038.7522, 1000]
    - [learner_rollouts, 2993.951163, 158821.458, 1000]
    - [learner_rollouts, 3029.192223, 159826.3831, 1000]
    - [learner_rollouts, 2877.342529, 149882.6863, 1000]
    - [learner_rollouts, 2990.953179, 156166.6419, 1000]
    - [learner_rollouts, 2926.751934, 154307.509, 1000]
    - [learner_rollouts, 2941.833086, 156044.6447, 1000]
    - [learner_rollouts, 2977.481157, 156431.2661, 1000]
    - [learner_rollouts, 3017.248421, 157912.1249, 1000]
    - [learner_rollouts, 2950.521222, 153483.8408, 1000]
    - [learner_rollouts, 2965.069426, 157182.7962, 1000]
    - [learner_rollouts, 2915.762264, 153388.877, 1000]
    - [learner_rollouts, 2902.413617, 151529.5953, 1000]
    - [learner_rollouts, 2378.741945, 162444.2775, 1000]
    - [learner_rollouts, 2782.093166, 154442.4828, 1000]
    - [learner_rollouts, 1777.991704, 143433.888, 1000]
    - [learner_rollouts, 2907.790303, 153160.3653, 1000]
    - [learner_rollouts, 3099.187509, 161698.0003, 1000]
    - [learner_rollouts, 2946.276321, 155401.8567, 1000]
    - [learner_rollouts, 2903.418129, 148741.8952, 1000]
    - [learner_rollouts, 2953.045125, 154273.392, 1000]
    - [learner_rollouts, 2829.203848, 146882.659, 1000]
    - [learner_rollouts, 2925.634195, 150314.0324, 1000]
    - [learner_rollouts, 3059.152029, 160516.0676, 1000]
    - [learner_rollouts, 2946.078669, 152020.1482, 1000]
    - [learner_rollouts, 3053.832123, 159983.3861, 1000]
    - [learner_rollouts, 2286.230157, 139946.3361, 1000]
    - [learner_rollouts, 2931.139721, 154113.9374, 1000]
    - [learner_rollouts, 3010.748549, 157714.5525, 1000]
    - [learner_rollouts, 2897.336436, 151701.7652, 1000]
    - [learner_rollouts, 2993.04171, 159249.8159, 1000]
    - [learner_rollouts, 2956.514772, 154642.7727, 1000]
    - [learner_rollouts, 3033.090331, 158856.5245, 1000]
    - [learner_rollouts, 1665.377024, 153852.7887, 1000]
    - [learner_rollouts, 2875.200359, 146740.3746, 1000]
    - [learner_rollouts, 3002.982866, 159757.1588, 1000]
    - [learner_rollouts, 2979.052148, 157366.3068, 1000]
    - [learner_rollouts, 1444.965011, 787033.8159, 1000]
    - [learner_rollouts, 2635.43249, 158826.9613, 1000]
    - [learner_rollouts, 2980.101008, 157648.7415, 1000]
    - [learner_rollouts, 1438.744781, 142584.4918, 1000]
    - [learner_rollouts, 2963.845275, 155513.4132, 1000]
    - [learner_rollouts, 2996.185722, 157064.1942, 1000]
    - [learner_rollouts, 3015.129041, 158199.329, 1000]
    - [learner_rollouts, 2880.795666, 150194.2284, 1000]
    - [learner_rollouts, 2944.23987, 154823.7739, 1000]
    - [learner_rollouts, 2931.849553, 152331.9006, 1000]
    - [learner_rollouts, 2979.90913, 155619.6412, 1000]
    - [learner_rollouts, 2847.980549, 149601.1632, 1000]
    - [learner_rollouts, 3021.103256, 159551.6127, 1000]
    - [learner_rollouts, 3089.18586, 161414.8531, 1000]
    - [learner_rollouts, 2923.126799, 152812.9455, 1000]
    - [learner_rollouts, 3000.641577, 157959.4232, 1000]
    - [learner_rollouts, 2944.884864, 154964.6795, 1000]
    - [learner_rollouts, 2205.131292, 134366.8437, 1000]
    - [learner_rollouts, 2851.590832, 148185.969, 1000]
    - [learner_rollouts, 2920.931834, 153018.521, 1000]
    - [learner_rollouts, 1288.015575, 806048.9553, 1000]
    - [learner_rollouts, 2865.90801, 149925.6016, 1000]
    - [learner_rollouts, 2986.313582, 155356.7258, 1000]
    - [learner_rollouts, 2977.959968, 155341.7569, 1000]
    - [learner_rollouts, 3011.467959, 156038.8388, 1000]
    - [learner_rollouts, 1454.823283, 154295.4201, 1000]
    - [learner_rollouts, 2846.895048, 148488.4103, 1000]
    - [learner_rollouts, 2974.811003, 157724.2175, 1000]
    - [learner_rollouts, 2926.722105, 154730.0052, 1000]
    - [learner_rollouts, 2964.870038, 156957.1954, 1000]
    - [learner_rollouts, 3006.368479, 157250.8069, 1000]
    - [learner_rollouts, 1714.64176, 677293.2833, 1000]
    - [learner_rollouts, 2557.396341, 162390.1897, 1000]
    - [learner_rollouts, 2979.628537, 153927.7526, 1000]
    - [learner_rollouts, 2956.685894, 150317.0939, 1000]
    - [learner_rollouts, 3011.176027, 155892.1599, 1000]
    - [learner_rollouts, 2858.578927, 148776.9589, 1000]
    - [learner_rollouts, 1649.857334, 182293.6062, 1000]
    - [learner_rollouts, 1497.254158, 161069.2285, 1000]
    - [learner_rollouts, 3029.476798, 160353.9907, 1000]
    - [learner_rollouts, 2960.836842, 153977.8052, 1000]
    - [learner_rollouts, 3030.342185, 160317.8434, 1000]
    - [learner_rollouts, 2964.057255, 153778.8871, 1000]
wasserstein:
  w1: 0.3783063606
  w2: 0.4735977314
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 8.445472932

# treward evaluate --reward runs/hopper_fp32_seed3/reward.yaml --policy runs/hopper_fp32_seed3/policy.bin --bag bags/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 3.261*foot_joint + 0.7495*rootz_vel - 107.9*foot_joint*rootz_vel + 458.8*rootz + 5.694*rootz*foot_joint + 1.328*rootz*rootz_vel - 209.7*rootz*foot_joint*rootz_vel + 282.2*rootx_vel + 465.8*rootz*rootx_vel + 8.682*foot_joint*rootx_vel + 15.08*rootz*foot_joint*rootx_vel + 228.9*rootz^2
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
  policy_file: runs/hopper_fp32_seed3/policy.bin
  pooled:
    episodes: 5
    return_mean: 2835.752927
    return_std: 60.98323441
    mean_x_velocity: 1.836775039
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 2835.752927
        return_std: 60.98323441
        mean_x_velocity: 1.836775039
        mean_length: 1000
        returns: [2797.626505, 2915.20061, 2900.887638, 2803.975447, 2761.074435]
        x_velocities: [1.798632325, 1.916238352, 1.901899845, 1.80502722, 1.762077451]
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
return_ratio: 0.9791021297
learned_return_gap: -43209.72039
correlation:
  pearson: 0.981585054
  pearson_without_learner: 0.9945689814
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3376.673001, 509522.5, 1000]
    - [expert_policy_rollouts, 2278.574177, 351521.8437, 1000]
    - [expert_policy_rollouts, 3329.538441, 503913.701, 1000]
    - [expert_policy_rollouts, 3337.329445, 505855.6311, 1000]
    - [expert_policy_rollouts, 3093.901403, 457688.9781, 1000]
    - [expert_policy_rollouts, 2153.162503, 313965.3032, 1000]
    - [expert_policy_rollouts, 2282.471357, 326194.4119, 1000]
    - [expert_policy_rollouts, 3341.770482, 503827.1442, 1000]
    - [expert_policy_rollouts, 3326.727627, 503239.314, 1000]
    - [expert_policy_rollouts, 3355.139139, 508824.5853, 1000]
    - [expert_policy_rollouts, 1960.100934, 331378.2794, 1000]
    - [expert_policy_rollouts, 2185.099435, 321644.0194, 1000]
    - [expert_policy_rollouts, 1164.691329, 194584.8064, 1000]
    - [expert_policy_rollouts, 2442.455381, 358701.8766, 1000]
    - [expert_policy_rollouts, 2221.794183, 328994.298, 1000]
    - [expert_policy_rollouts, 3195.925888, 449900.5217, 1000]
    - [expert_policy_rollouts, 1628.532155, 300778.9621, 1000]
    - [expert_policy_rollouts, 1652.902303, 237702.4977, 1000]
    - [expert_policy_rollouts, 3424.772644, 507678.3272, 1000]
    - [expert_policy_rollouts, 2252.969267, 348594.0179, 1000]
    - [expert_policy_rollouts, 2760.611227, 386746.5652, 1000]
    - [expert_policy_rollouts, 2745.665769, 396007.0865, 1000]
    - [expert_policy_rollouts, 3339.678877, 503363.447, 1000]
    - [expert_policy_rollouts, 3360.12172, 478010.0058, 1000]
    - [expert_policy_rollouts, 3311.968012, 501771.8211, 1000]
    - [expert_policy_rollouts, 3385.48181, 511189.3533, 1000]
    - [expert_policy_rollouts, 3359.814318, 505649.9367, 1000]
    - [expert_policy_rollouts, 3353.994761, 466478.5833, 1000]
    - [expert_policy_rollouts, 3354.721754, 507287.6155, 1000]
    - [expert_policy_rollouts, 1970.421182, 328825.7334, 1000]
    - [expert_policy_rollouts, 1930.886887, 291935.1904, 1000]
    - [expert_policy_rollouts, 3358.551798, 506860.3384, 1000]
    - [expert_policy_rollouts, 3353.835719, 507274.3616, 1000]
    - [expert_policy_rollouts, 3224.602785, 475454.1808, 1000]
    - [expert_policy_rollouts, 3300.719281, 478288.7983, 1000]
    - [expert_policy_rollouts, 3464.449671, 499919.5731, 1000]
    - [expert_policy_rollouts, 2813.686007, 401192.1397, 1000]
    - [expert_policy_rollouts, 3357.226103, 506474.1521, 1000]
    - [expert_policy_rollouts, 3359.154847, 506191.4616, 1000]
    - [expert_policy_rollouts, 3380.636509, 507457.4325, 1000]
    - [expert_policy_rollouts, 2060.282849, 307412.2231, 1000]
    - [expert_policy_rollouts, 2859.716902, 409972.0164, 1000]
    - [expert_policy_rollouts, 2478.485975, 374193.3454, 1000]
    - [expert_policy_rollouts, 1892.086776, 337735.5065, 1000]
    - [expert_policy_rollouts, 2862.075432, 397826.9309, 1000]
    - [expert_policy_rollouts, 3367.811842, 507745.1837, 1000]
    - [expert_policy_rollouts, 1280.36026, 271876.7935, 1000]
    - [expert_policy_rollouts, 3336.548365, 504057.2472, 1000]
    - [expert_policy_rollouts, 2993.684184, 428378.7705, 1000]
    - [expert_policy_rollouts, 3318.432884, 504449.3654, 1000]
    - [non_expert_demos, 356.8176428, 49004.4593, 138]
    - [non_expert_demos, 524.5630916, 65475.2146, 175]
    - [non_expert_demos, 539.4126617, 69381.29363, 177]
    - [non_expert_demos, 16.02808935, 6234.995326, 23]
    - [non_expert_demos, 48.0373694, 18584.70774, 69]
    - [non_expert_demos, 548.4131757, 69733.86559, 178]
    - [non_expert_demos, 549.3959249, 68697.23116, 181]
    - [non_expert_demos, 624.7874542, 82163.09733, 207]
    - [non_expert_demos, 549.0829718, 70690.22366, 179]
    - [non_expert_demos, 552.783422, 70501.42988, 178]
    - [non_expert_demos, 19.10565975, 6671.609358, 24]
    - [non_expert_demos, 39.56042605, 14875.07212, 55]
    - [non_expert_demos, 557.0191899, 71545.96235, 180]
    - [non_expert_demos, 558.5926988, 70913.13073, 180]
    - [non_expert_demos, 502.0277962, 63315.16125, 167]
    - [non_expert_demos, 573.8676708, 71072.53002, 184]
    - [non_expert_demos, 349.484184, 47119.18549, 137]
    - [non_expert_demos, 358.5263713, 49485.48332, 140]
    - [non_expert_demos, 542.6291692, 69881.51237, 177]
    - [non_expert_demos, 553.5837508, 70656.40045, 178]
    - [learner_rollouts, 2771.480033, 472782.409, 1000]
    - [learner_rollouts, 2746.010786, 463566.3918, 1000]
    - [learner_rollouts, 2747.004058, 463198.0039, 1000]
    - [learner_rollouts, 2857.898812, 476362.9375, 1000]
    - [learner_rollouts, 2826.781715, 470712.0717, 1000]
    - [learner_rollouts, 2883.00002, 483136.1138, 1000]
    - [learner_rollouts, 2755.966498, 468960.4643, 1000]
    - [learner_rollouts, 2857.670443, 471093.1058, 1000]
    - [learner_rollouts, 2727.045253, 462936.8148, 1000]
    - [learner_rollouts, 2821.27423, 470619.0155, 1000]
    - [learner_rollouts, 2835.561422, 469269.5609, 1000]
    - [learner_rollouts, 2775.245632, 468141.2531, 1000]
    - [learner_rollouts, 2866.761103, 478012.3564, 1000]
    - [learner_rollouts, 2873.838895, 478817.7501, 1000]
    - [learner_rollouts, 2801.223359, 473256.3301, 1000]
    - [learner_rollouts, 2787.353994, 472783.9572, 1000]
    - [learner_rollouts, 2806.02559, 473277.1675, 1000]
    - [learner_rollouts, 2836.392712, 473090.3214, 1000]
    - [learner_rollouts, 2729.403963, 465684.9439, 1000]
    - [learner_rollouts, 2911.676721, 479444.0617, 1000]
    - [learner_rollouts, 2825.720801, 471003.9932, 1000]
    - [learner_rollouts, 2788.575445, 470875.7963, 1000]
    - [learner_rollouts, 2860.747057, 476493.2864, 1000]
    - [learner_rollouts, 2762.046169, 470740.6533, 1000]
    - [learner_rollouts, 2636.434776, 454021.9054, 1000]
    - [learner_rollouts, 2747.478385, 468309.5555, 1000]
    - [learner_rollouts, 2880.361798, 479157.1739, 1000]
    - [learner_rollouts, 2828.115904, 475481.6245, 1000]
    - [learner_rollouts, 2818.153561, 472726.1044, 1000]
    - [learner_rollouts, 2787.727572, 469383.919, 1000]
    - [learner_rollouts, 2866.996493, 476348.6432, 1000]
    - [learner_rollouts, 2788.773612, 469297.3752, 1000]
    - [learner_rollouts, 2711.941586, 466311.1726, 1000]
    - [learner_rollouts, 2855.248059, 478751.0452, 1000]
    - [learner_rollouts, 2841.741526, 477512.1758, 1000]
    - [learner_rollouts, 2751.886158, 463016.2395, 1000]
    - [learner_rollouts, 2821.24085, 468650.8507, 1000]
    - [learner_rollouts, 2855.251387, 472187.2552, 1000]
    - [learner_rollouts, 2779.594426, 459053.6314, 1000]
    - [learner_rollouts, 2776.558185, 464660.0466, 1000]
    - [learner_rollouts, 2795.732952, 467060.1355, 1000]
    - [learner_rollouts, 2730.734468, 462397.2237, 1000]
    - [learner_rollouts, 2852.001971, 472748.6028, 1000]
    - [learner_rollouts, 2749.6069, 464537.8024, 1000]
    - [learner_rollouts, 2890.010764, 484452.7632, 1000]
    - [learner_rollouts, 2872.464381, 479607.8958, 1000]
    - [learner_rollouts, 2902.3174, 485370.6489, 1000]
    - [learner_rollouts, 2808.149142, 469881.3664, 1000]
    - [learner_rollouts, 2792.369267, 465718.7839, 1000]
    - [learner_rollouts, 2827.939604, 469476.5211, 1000]
    - [learner_rollouts, 2702.733453, 462312.578, 1000]
    - [learner_rollouts, 2812.893248, 473697.1166, 1000]
    - [learner_rollouts, 2831.686695, 475627.3344, 1000]
    - [learner_rollouts, 2845.917701, 473812.0126, 1000]
    - [learner_rollouts, 2733.893909, 467960.8048, 1000]
    - [learner_rollouts, 2757.292869, 470155.3393, 1000]
    - [learner_rollouts, 2685.842165, 459848.1149, 1000]
    - [learner_rollouts, 2860.575488, 474556.6474, 1000]
    - [learner_rollouts, 2902.107492, 477447.1088, 1000]
    - [learner_rollouts, 2776.267353, 467857.4906, 1000]
    - [learner_rollouts, 2670.271159, 458446.4342, 1000]
    - [learner_rollouts, 2794.912126, 465783.5862, 1000]
    - [learner_rollouts, 2912.058281, 486907.7115, 1000]
    - [learner_rollouts, 2803.959946, 469285.8265, 1000]
    - [learner_rollouts, 2718.213069, 462887.2725, 1000]
    - [learner_rollouts, 2856.344959, 474492.7955, 1000]
    - [learner_rollouts, 2769.608222, 468845.0143, 1000]
    - [learner_rollouts, 2696.932661, 463746.4795, 1000]
    - [learner_rollouts, 2886.372659, 478528.3653, 1000]
    - [learner_rollouts, 2754.029343, 466519.2765, 1000]
    - [learner_rollouts, 2820.695514, 471488.4421, 1000]
    - [learner_rollouts, 2746.227307, 468600.419, 1000]
    - [learner_rollouts, 2809.258868, 471787.382, 1000]
    - [learner_rollouts, 2756.391907, 467467.6096, 1000]
    - [learner_rollouts, 2760.174934, 464119.4613, 1000]
    - [learner_rollouts, 2823.322295, 468955.6466, 1000]
    - [learner_rollouts, 2716.119357, 461017.9014, 1000]
    - [learner_rollouts, 2834.087426, 471140.9956, 1000]
    - [learner_rollouts, 2695.814754, 459564.798, 1000]
    - [learner_rollouts, 2739.774909, 460979.5096, 1000]
wasserstein:
  w1: 0.3280852479
  w2: 0.3609114517
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 11.77808757

# treward evaluate --reward runs/hopper_bf16_seed1/reward.yaml --policy runs/hopper_bf16_seed1/policy.bin --bag bags/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 0.7977*foot_joint + 0.1226*rootz_vel - 91.59*foot_joint*rootz_vel + 229.6*rootz + 1.782*rootz*foot_joint + 0.3061*rootz*rootz_vel - 175.1*rootz*foot_joint*rootz_vel + 266.5*rootx_vel + 438.2*rootz*rootx_vel + 6.558*foot_joint*rootx_vel + 11.59*rootz*foot_joint*rootx_vel + 123.2*rootz^2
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
  policy_file: runs/hopper_bf16_seed1/policy.bin
  pooled:
    episodes: 5
    return_mean: 2955.802803
    return_std: 27.47080497
    mean_x_velocity: 1.956878123
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 2955.802803
        return_std: 27.47080497
        mean_x_velocity: 1.956878123
        mean_length: 1000
        returns: [2928.709715, 2944.349007, 2931.858344, 3000.870191, 2973.226758]
        x_velocities: [1.929771225, 1.945451186, 1.932920256, 2.001947615, 1.974300334]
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
return_ratio: 1.020551823
learned_return_gap: -26174.27144
correlation:
  pearson: 0.9930092083
  pearson_without_learner: 0.9965630681
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3376.673001, 334502.7662, 1000]
    - [expert_policy_rollouts, 2278.574177, 228321.0854, 1000]
    - [expert_policy_rollouts, 3329.538441, 330031.8302, 1000]
    - [expert_policy_rollouts, 3337.329445, 331324.1457, 1000]
    - [expert_policy_rollouts, 3093.901403, 301331.591, 1000]
    - [expert_policy_rollouts, 2153.162503, 206242.8711, 1000]
    - [expert_policy_rollouts, 2282.471357, 215171.2816, 1000]
    - [expert_policy_rollouts, 3341.770482, 330233.0235, 1000]
    - [expert_policy_rollouts, 3326.727627, 329551.9028, 1000]
    - [expert_policy_rollouts, 3355.139139, 333551.2755, 1000]
    - [expert_policy_rollouts, 1960.100934, 211186.1144, 1000]
    - [expert_policy_rollouts, 2185.099435, 211104.3817, 1000]
    - [expert_policy_rollouts, 1164.691329, 123860.2046, 1000]
    - [expert_policy_rollouts, 2442.455381, 235452.5824, 1000]
    - [expert_policy_rollouts, 2221.794183, 216160.0592, 1000]
    - [expert_policy_rollouts, 3195.925888, 298738.5518, 1000]
    - [expert_policy_rollouts, 1628.532155, 188743.2789, 1000]
    - [expert_policy_rollouts, 1652.902303, 155649.4971, 1000]
    - [expert_policy_rollouts, 3424.772644, 334194.8681, 1000]
    - [expert_policy_rollouts, 2252.969267, 226318.0887, 1000]
    - [expert_policy_rollouts, 2760.611227, 256844.6591, 1000]
    - [expert_policy_rollouts, 2745.665769, 261924.7371, 1000]
    - [expert_policy_rollouts, 3339.678877, 329915.167, 1000]
    - [expert_policy_rollouts, 3360.12172, 316995.1259, 1000]
    - [expert_policy_rollouts, 3311.968012, 328250.4665, 1000]
    - [expert_policy_rollouts, 3385.48181, 335673.9205, 1000]
    - [expert_policy_rollouts, 3359.814318, 331764.4446, 1000]
    - [expert_policy_rollouts, 3353.994761, 310898.931, 1000]
    - [expert_policy_rollouts, 3354.721754, 332637.4448, 1000]
    - [expert_policy_rollouts, 1970.421182, 210125.6349, 1000]
    - [expert_policy_rollouts, 1930.886887, 190616.715, 1000]
    - [expert_policy_rollouts, 3358.551798, 332400.1123, 1000]
    - [expert_policy_rollouts, 3353.835719, 332617.8294, 1000]
    - [expert_policy_rollouts, 3224.602785, 313028.5815, 1000]
    - [expert_policy_rollouts, 3300.719281, 315866.2722, 1000]
    - [expert_policy_rollouts, 3464.449671, 330633.5828, 1000]
    - [expert_policy_rollouts, 2813.686007, 265115.5581, 1000]
    - [expert_policy_rollouts, 3357.226103, 332197.0731, 1000]
    - [expert_policy_rollouts, 3359.154847, 332097.0882, 1000]
    - [expert_policy_rollouts, 3380.636509, 333378.5058, 1000]
    - [expert_policy_rollouts, 2060.282849, 201022.9507, 1000]
    - [expert_policy_rollouts, 2859.716902, 271215.1106, 1000]
    - [expert_policy_rollouts, 2478.485975, 244382.4621, 1000]
    - [expert_policy_rollouts, 1892.086776, 213592.7428, 1000]
    - [expert_policy_rollouts, 2862.075432, 264968.5738, 1000]
    - [expert_policy_rollouts, 3367.811842, 333218.3876, 1000]
    - [expert_policy_rollouts, 1280.36026, 166042.2561, 1000]
    - [expert_policy_rollouts, 3336.548365, 330268.0175, 1000]
    - [expert_policy_rollouts, 2993.684184, 284015.4028, 1000]
    - [expert_policy_rollouts, 3318.432884, 330016.5361, 1000]
    - [non_expert_demos, 356.8176428, 30801.22461, 138]
    - [non_expert_demos, 524.5630916, 42542.98276, 175]
    - [non_expert_demos, 539.4126617, 45139.22199, 177]
    - [non_expert_demos, 16.02808935, 2981.287929, 23]
    - [non_expert_demos, 48.0373694, 8857.942607, 69]
    - [non_expert_demos, 548.4131757, 45465.77627, 178]
    - [non_expert_demos, 549.3959249, 44735.01776, 181]
    - [non_expert_demos, 624.7874542, 53184.63311, 207]
    - [non_expert_demos, 549.0829718, 46028.76577, 179]
    - [non_expert_demos, 552.783422, 46032.68266, 178]
    - [non_expert_demos, 19.10565975, 3262.117299, 24]
    - [non_expert_demos, 39.56042605, 7128.089153, 55]
    - [non_expert_demos, 557.0191899, 46660.41717, 180]
    - [non_expert_demos, 558.5926988, 46311.03615, 180]
    - [non_expert_demos, 502.0277962, 41132.73926, 167]
    - [non_expert_demos, 573.8676708, 46494.97492, 184]
    - [non_expert_demos, 349.484184, 29426.05892, 137]
    - [non_expert_demos, 358.5263713, 31058.45839, 140]
    - [non_expert_demos, 542.6291692, 45481.95549, 177]
    - [non_expert_demos, 553.5837508, 46144.05257, 178]
    - [learner_rollouts, 2945.097467, 309369.4148, 1000]
    - [learner_rollouts, 2993.129577, 313552.1495, 1000]
    - [learner_rollouts, 2969.190513, 311298.8618, 1000]
    - [learner_rollouts, 2914.899993, 306630.8157, 1000]
    - [learner_rollouts, 2903.671546, 306157.4522, 1000]
    - [learner_rollouts, 2978.28816, 311603.7879, 1000]
    - [learner_rollouts, 2941.300387, 309244.3936, 1000]
    - [learner_rollouts, 3020.946033, 314776.7243, 1000]
    - [learner_rollouts, 2929.508758, 308416.969, 1000]
    - [learner_rollouts, 2971.352868, 311243.8631, 1000]
    - [learner_rollouts, 2977.25419, 311706.8592, 1000]
    - [learner_rollouts, 2936.959319, 308385.9301, 1000]
    - [learner_rollouts, 2948.181113, 310068.6591, 1000]
    - [learner_rollouts, 2910.821143, 306278.668, 1000]
    - [learner_rollouts, 2998.53924, 313192.5138, 1000]
    - [learner_rollouts, 2925.939648, 307444.2492, 1000]
    - [learner_rollouts, 2921.033992, 307570.7502, 1000]
    - [learner_rollouts, 2972.291619, 310901.9526, 1000]
    - [learner_rollouts, 3002.350766, 313503.6688, 1000]
    - [learner_rollouts, 2933.063476, 308125.2621, 1000]
    - [learner_rollouts, 2955.308957, 309472.0406, 1000]
    - [learner_rollouts, 2960.848412, 309290.0889, 1000]
    - [learner_rollouts, 2959.877519, 310518.9721, 1000]
    - [learner_rollouts, 2983.502149, 311582.6478, 1000]
    - [learner_rollouts, 2924.091488, 307600.329, 1000]
    - [learner_rollouts, 2917.342892, 307667.1934, 1000]
    - [learner_rollouts, 2917.262525, 307036.1938, 1000]
    - [learner_rollouts, 2936.591181, 308218.6977, 1000]
    - [learner_rollouts, 2963.317497, 310780.3293, 1000]
    - [learner_rollouts, 2947.412947, 309620.6121, 1000]
    - [learner_rollouts, 2968.31765, 310394.03, 1000]
    - [learner_rollouts, 2983.039744, 312110.0939, 1000]
    - [learner_rollouts, 2953.792962, 309597.0302, 1000]
    - [learner_rollouts, 2950.999504, 309307.1916, 1000]
    - [learner_rollouts, 3000.23106, 312893.8878, 1000]
    - [learner_rollouts, 3012.967536, 314279.1887, 1000]
    - [learner_rollouts, 2946.906526, 309423.4644, 1000]
    - [learner_rollouts, 2958.767805, 310485.1093, 1000]
    - [learner_rollouts, 2940.44637, 308811.6772, 1000]
    - [learner_rollouts, 2918.480361, 307621.6015, 1000]
    - [learner_rollouts, 2951.487735, 309467.5817, 1000]
    - [learner_rollouts, 2929.976893, 307879.2671, 1000]
    - [learner_rollouts, 2954.114703, 310147.4827, 1000]
    - [learner_rollouts, 2995.73503, 312134.7492, 1000]
    - [learner_rollouts, 2975.163712, 312106.453, 1000]
    - [learner_rollouts, 2943.031058, 309159.9434, 1000]
    - [learner_rollouts, 2974.359587, 311411.1978, 1000]
    - [learner_rollouts, 2955.066103, 309310.8278, 1000]
    - [learner_rollouts, 2937.641614, 308784.3788, 1000]
    - [learner_rollouts, 2936.66122, 308718.0507, 1000]
    - [learner_rollouts, 2974.943571, 311492.7361, 1000]
    - [learner_rollouts, 2996.777171, 312995.6614, 1000]
    - [learner_rollouts, 2979.913193, 311976.7886, 1000]
    - [learner_rollouts, 2967.50015, 311218.7905, 1000]
    - [learner_rollouts, 2937.412323, 308459.2495, 1000]
    - [learner_rollouts, 2978.88886, 311303.2464, 1000]
    - [learner_rollouts, 2931.726292, 308235.6761, 1000]
    - [learner_rollouts, 2960.802167, 310597.2464, 1000]
    - [learner_rollouts, 2989.234842, 312679.1663, 1000]
    - [learner_rollouts, 2983.465918, 311163.0004, 1000]
    - [learner_rollouts, 2924.336392, 307616.6696, 1000]
    - [learner_rollouts, 3013.928136, 313403.4113, 1000]
    - [learner_rollouts, 3010.400379, 313463.3184, 1000]
    - [learner_rollouts, 3025.187172, 315575.5043, 1000]
    - [learner_rollouts, 2950.503168, 310158.5727, 1000]
    - [learner_rollouts, 2928.757954, 307837.6412, 1000]
    - [learner_rollouts, 2958.847397, 310279.4252, 1000]
    - [learner_rollouts, 2971.983495, 311090.7163, 1000]
    - [learner_rollouts, 2949.369109, 309092.1529, 1000]
    - [learner_rollouts, 2989.820377, 312716.2216, 1000]
    - [learner_rollouts, 2966.716151, 310990.254, 1000]
    - [learner_rollouts, 2971.192655, 311364.5206, 1000]
    - [learner_rollouts, 2950.723506, 309432.8204, 1000]
    - [learner_rollouts, 2946.118329, 309636.1447, 1000]
    - [learner_rollouts, 2955.459051, 310876.3846, 1000]
    - [learner_rollouts, 2929.487647, 308321.752, 1000]
    - [learner_rollouts, 2980.345025, 311738.0601, 1000]
    - [learner_rollouts, 2960.12921, 309970.6174, 1000]
    - [learner_rollouts, 2991.51906, 312555.7123, 1000]
    - [learner_rollouts, 2964.898709, 310205.7656, 1000]
wasserstein:
  w1: 0.3226223894
  w2: 0.355443193
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 8.288099451

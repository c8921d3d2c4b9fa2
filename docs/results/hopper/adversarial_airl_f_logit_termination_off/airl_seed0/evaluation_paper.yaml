# treward evaluate --reward runs/hopper_airl_both_s0/discriminator.bin --policy runs/hopper_airl_both_s0/policy.bin --bag hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
reward_expression: AIRL f(s, s') = g(s) + 0.99 h(s') - h(s), g and h MLPs 11-64-64-1, recovered reward g(s), 9986 parameters
reward_parameters: 9986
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
  policy_file: runs/hopper_airl_both_s0/policy.bin
  pooled:
    episodes: 5
    return_mean: 3208.883347
    return_std: 186.3534596
    mean_x_velocity: 2.243719991
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 3208.883347
        return_std: 186.3534596
        mean_x_velocity: 2.243719991
        mean_length: 1000
        returns: [3276.809352, 3300.497252, 3349.024455, 3278.231255, 2839.854422]
        x_velocities: [2.277825976, 2.301542331, 2.350073383, 2.279272307, 2.009885962]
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
return_ratio: 1.107933096
correlation:
  pearson: 0.5387915742
  pearson_without_learner: 0.7035487221
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of the AIRL recovered reward g(s)
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3376.673001, 1144.685213, 1000]
    - [expert_policy_rollouts, 2278.574177, -571.9032298, 1000]
    - [expert_policy_rollouts, 3329.538441, 1429.044666, 1000]
    - [expert_policy_rollouts, 3337.329445, 1332.936534, 1000]
    - [expert_policy_rollouts, 3093.901403, 663.091644, 1000]
    - [expert_policy_rollouts, 2153.162503, -773.6611718, 1000]
    - [expert_policy_rollouts, 2282.471357, -687.3010375, 1000]
    - [expert_policy_rollouts, 3341.770482, 1381.474454, 1000]
    - [expert_policy_rollouts, 3326.727627, 1222.080075, 1000]
    - [expert_policy_rollouts, 3355.139139, 1244.255586, 1000]
    - [expert_policy_rollouts, 1960.100934, -688.6291366, 1000]
    - [expert_policy_rollouts, 2185.099435, -747.7762481, 1000]
    - [expert_policy_rollouts, 1164.691329, -1331.137081, 1000]
    - [expert_policy_rollouts, 2442.455381, -238.5844263, 1000]
    - [expert_policy_rollouts, 2221.794183, -273.946941, 1000]
    - [expert_policy_rollouts, 3195.925888, 507.0313439, 1000]
    - [expert_policy_rollouts, 1628.532155, -881.7486748, 1000]
    - [expert_policy_rollouts, 1652.902303, -1375.668539, 1000]
    - [expert_policy_rollouts, 3424.772644, 1544.201295, 1000]
    - [expert_policy_rollouts, 2252.969267, -573.1956367, 1000]
    - [expert_policy_rollouts, 2760.611227, -206.897507, 1000]
    - [expert_policy_rollouts, 2745.665769, 63.57834479, 1000]
    - [expert_policy_rollouts, 3339.678877, 1469.645829, 1000]
    - [expert_policy_rollouts, 3360.12172, 998.7216721, 1000]
    - [expert_policy_rollouts, 3311.968012, 1221.836506, 1000]
    - [expert_policy_rollouts, 3385.48181, 1256.106235, 1000]
    - [expert_policy_rollouts, 3359.814318, 1328.428728, 1000]
    - [expert_policy_rollouts, 3353.994761, 811.212404, 1000]
    - [expert_policy_rollouts, 3354.721754, 1228.76686, 1000]
    - [expert_policy_rollouts, 1970.421182, -884.2914805, 1000]
    - [expert_policy_rollouts, 1930.886887, -610.8070215, 1000]
    - [expert_policy_rollouts, 3358.551798, 1263.89405, 1000]
    - [expert_policy_rollouts, 3353.835719, 1357.467381, 1000]
    - [expert_policy_rollouts, 3224.602785, 901.0334187, 1000]
    - [expert_policy_rollouts, 3300.719281, 804.121924, 1000]
    - [expert_policy_rollouts, 3464.449671, 1353.248497, 1000]
    - [expert_policy_rollouts, 2813.686007, 186.5905923, 1000]
    - [expert_policy_rollouts, 3357.226103, 1212.367827, 1000]
    - [expert_policy_rollouts, 3359.154847, 1380.342745, 1000]
    - [expert_policy_rollouts, 3380.636509, 1239.420024, 1000]
    - [expert_policy_rollouts, 2060.282849, -737.0765077, 1000]
    - [expert_policy_rollouts, 2859.716902, 263.6905123, 1000]
    - [expert_policy_rollouts, 2478.485975, -330.6085901, 1000]
    - [expert_policy_rollouts, 1892.086776, -1135.138915, 1000]
    - [expert_policy_rollouts, 2862.075432, -58.34468393, 1000]
    - [expert_policy_rollouts, 3367.811842, 1361.017762, 1000]
    - [expert_policy_rollouts, 1280.36026, -2325.061486, 1000]
    - [expert_policy_rollouts, 3336.548365, 1324.790528, 1000]
    - [expert_policy_rollouts, 2993.684184, 461.2280736, 1000]
    - [expert_policy_rollouts, 3318.432884, 1337.352553, 1000]
    - [non_expert_demos, 356.8176428, -366.2537709, 138]
    - [non_expert_demos, 524.5630916, -325.554925, 175]
    - [non_expert_demos, 539.4126617, -304.9844345, 177]
    - [non_expert_demos, 16.02808935, -103.5481205, 23]
    - [non_expert_demos, 48.0373694, -266.1810848, 69]
    - [non_expert_demos, 548.4131757, -259.7451186, 178]
    - [non_expert_demos, 549.3959249, -286.8007767, 181]
    - [non_expert_demos, 624.7874542, -329.1466275, 207]
    - [non_expert_demos, 549.0829718, -236.3615527, 179]
    - [non_expert_demos, 552.783422, -254.0416216, 178]
    - [non_expert_demos, 19.10565975, -106.6013871, 24]
    - [non_expert_demos, 39.56042605, -227.4581113, 55]
    - [non_expert_demos, 557.0191899, -256.6903979, 180]
    - [non_expert_demos, 558.5926988, -246.908438, 180]
    - [non_expert_demos, 502.0277962, -251.9813927, 167]
    - [non_expert_demos, 573.8676708, -281.0390915, 184]
    - [non_expert_demos, 349.484184, -433.21925, 137]
    - [non_expert_demos, 358.5263713, -412.5362207, 140]
    - [non_expert_demos, 542.6291692, -285.9375054, 177]
    - [non_expert_demos, 553.5837508, -260.5730985, 178]
    - [learner_rollouts, 3304.154013, 108.0107072, 1000]
    - [learner_rollouts, 3299.184745, 66.71246748, 1000]
    - [learner_rollouts, 2357.524072, -767.3747258, 1000]
    - [learner_rollouts, 3254.732697, -244.9007571, 1000]
    - [learner_rollouts, 3306.249316, 59.50573854, 1000]
    - [learner_rollouts, 3256.745952, -48.69125788, 1000]
    - [learner_rollouts, 3331.808821, -74.44656518, 1000]
    - [learner_rollouts, 3263.847749, -58.16205746, 1000]
    - [learner_rollouts, 3287.886825, 33.04111707, 1000]
    - [learner_rollouts, 3307.448791, 106.3012824, 1000]
    - [learner_rollouts, 3373.359989, -96.99350913, 1000]
    - [learner_rollouts, 3289.308809, -97.62158008, 1000]
    - [learner_rollouts, 3277.972133, -92.47712248, 1000]
    - [learner_rollouts, 3274.11069, 52.04984236, 1000]
    - [learner_rollouts, 3299.239922, 34.45506733, 1000]
    - [learner_rollouts, 3299.481841, 144.3912733, 1000]
    - [learner_rollouts, 3316.88678, 13.37515184, 1000]
    - [learner_rollouts, 1226.722307, -1612.594808, 1000]
    - [learner_rollouts, 3322.335431, 22.55362743, 1000]
    - [learner_rollouts, 3271.35873, 93.93775666, 1000]
    - [learner_rollouts, 3296.232781, 96.2474047, 1000]
    - [learner_rollouts, 1950.801357, -1052.016332, 1000]
    - [learner_rollouts, 3302.800281, -27.52387621, 1000]
    - [learner_rollouts, 3306.087776, -92.17150002, 1000]
    - [learner_rollouts, 1895.845865, -1163.883691, 1000]
    - [learner_rollouts, 3301.905284, 120.3497576, 1000]
    - [learner_rollouts, 3294.417314, 97.09783299, 1000]
    - [learner_rollouts, 3314.862971, 145.5014337, 1000]
    - [learner_rollouts, 3318.401701, 43.37025901, 1000]
    - [learner_rollouts, 3070.370104, -180.0090414, 1000]
    - [learner_rollouts, 3313.581983, -58.29392392, 1000]
    - [learner_rollouts, 3298.648496, 13.1928472, 1000]
    - [learner_rollouts, 2125.357768, -838.4287812, 1000]
    - [learner_rollouts, 2765.180818, -481.8955984, 1000]
    - [learner_rollouts, 3329.413936, -24.47299697, 1000]
    - [learner_rollouts, 3259.078553, -73.09331467, 1000]
    - [learner_rollouts, 3293.225667, -9.311580995, 1000]
    - [learner_rollouts, 3276.987031, 44.52619414, 1000]
    - [learner_rollouts, 3343.856931, -77.09446652, 1000]
    - [learner_rollouts, 3261.315124, -15.5307587, 1000]
    - [learner_rollouts, 3277.551763, -6.051374485, 1000]
    - [learner_rollouts, 3301.166923, 30.07406612, 1000]
    - [learner_rollouts, 1269.197434, -1667.399138, 1000]
    - [learner_rollouts, 3303.051281, 66.20358411, 1000]
    - [learner_rollouts, 3296.412365, 30.54097217, 1000]
    - [learner_rollouts, 3304.995481, 12.00725124, 1000]
    - [learner_rollouts, 3293.410243, 61.62209365, 1000]
    - [learner_rollouts, 3307.041301, 52.91793031, 1000]
    - [learner_rollouts, 3330.771169, 39.24805119, 1000]
    - [learner_rollouts, 2182.024165, -1021.849623, 1000]
    - [learner_rollouts, 2220.134136, -737.5176948, 1000]
    - [learner_rollouts, 2160.760482, -886.7328083, 1000]
    - [learner_rollouts, 3285.13813, 51.04440607, 1000]
    - [learner_rollouts, 3338.688053, 118.7131236, 1000]
    - [learner_rollouts, 3327.048071, 51.35576493, 1000]
    - [learner_rollouts, 3333.687938, -8.062914802, 1000]
    - [learner_rollouts, 3274.54664, -21.38630253, 1000]
    - [learner_rollouts, 3278.372067, 15.36305774, 1000]
    - [learner_rollouts, 3293.688116, 48.02165537, 1000]
    - [learner_rollouts, 3308.255184, 50.18597146, 1000]
    - [learner_rollouts, 3309.682141, 191.5050832, 1000]
    - [learner_rollouts, 2119.640541, -793.7045567, 1000]
    - [learner_rollouts, 2084.347258, -910.0685776, 1000]
    - [learner_rollouts, 3301.428912, -1.089560949, 1000]
    - [learner_rollouts, 2986.555886, -204.8932515, 1000]
    - [learner_rollouts, 3259.820197, -83.09110091, 1000]
    - [learner_rollouts, 3294.701469, 89.24551961, 1000]
    - [learner_rollouts, 3291.22057, 59.04986206, 1000]
    - [learner_rollouts, 3266.000094, -45.0470675, 1000]
    - [learner_rollouts, 3296.69032, 63.47681604, 1000]
    - [learner_rollouts, 2131.042769, -971.3306586, 1000]
    - [learner_rollouts, 3295.677428, -0.8066051054, 1000]
    - [learner_rollouts, 2247.809459, -762.502115, 1000]
    - [learner_rollouts, 3312.390358, 119.9484304, 1000]
    - [learner_rollouts, 1391.193019, -1519.771175, 1000]
    - [learner_rollouts, 3291.565145, 101.3010228, 1000]
    - [learner_rollouts, 3317.183836, -37.05658686, 1000]
    - [learner_rollouts, 3273.972965, -32.64633471, 1000]
    - [learner_rollouts, 3292.690883, -34.3460249, 1000]
    - [learner_rollouts, 3338.792703, -51.34143131, 1000]
wasserstein:
  w1: 1.723514723
  w2: 3.85479498
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std (the discriminator's standardisation)
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 8.55256945

# treward evaluate --reward runs/airl_both_hopper_s1/discriminator.bin --policy runs/airl_both_hopper_s1/policy.bin --bag hopper_demo.bag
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
  policy_file: runs/airl_both_hopper_s1/policy.bin
  pooled:
    episodes: 5
    return_mean: -136.0377419
    return_std: 1.137078477
    mean_x_velocity: -0.1725009154
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: -136.0377419
        return_std: 1.137078477
        mean_x_velocity: -0.1725009154
        mean_length: 1000
        returns: [-137.5380742, -136.1006277, -135.3527974, -136.8937797, -134.3034305]
        x_velocities: [-0.173396894, -0.1739676211, -0.1722159818, -0.1727602923, -0.1701637876]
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
return_ratio: -0.0469698335
correlation:
  pearson: 0.9003756603
  pearson_without_learner: 0.6976463998
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of the AIRL recovered reward g(s)
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3376.673001, 1332.117605, 1000]
    - [expert_policy_rollouts, 2278.574177, -670.0526706, 1000]
    - [expert_policy_rollouts, 3329.538441, 1380.77844, 1000]
    - [expert_policy_rollouts, 3337.329445, 1460.127941, 1000]
    - [expert_policy_rollouts, 3093.901403, 481.0293517, 1000]
    - [expert_policy_rollouts, 2153.162503, -472.4628234, 1000]
    - [expert_policy_rollouts, 2282.471357, -437.1501604, 1000]
    - [expert_policy_rollouts, 3341.770482, 1487.252094, 1000]
    - [expert_policy_rollouts, 3326.727627, 1241.634281, 1000]
    - [expert_policy_rollouts, 3355.139139, 1478.905034, 1000]
    - [expert_policy_rollouts, 1960.100934, -724.4953581, 1000]
    - [expert_policy_rollouts, 2185.099435, -533.3088035, 1000]
    - [expert_policy_rollouts, 1164.691329, -1755.350299, 1000]
    - [expert_policy_rollouts, 2442.455381, 34.66717011, 1000]
    - [expert_policy_rollouts, 2221.794183, -441.0881522, 1000]
    - [expert_policy_rollouts, 3195.925888, 493.3752258, 1000]
    - [expert_policy_rollouts, 1628.532155, -1295.117961, 1000]
    - [expert_policy_rollouts, 1652.902303, -1099.520921, 1000]
    - [expert_policy_rollouts, 3424.772644, 1635.273934, 1000]
    - [expert_policy_rollouts, 2252.969267, -338.7853755, 1000]
    - [expert_policy_rollouts, 2760.611227, -59.2830656, 1000]
    - [expert_policy_rollouts, 2745.665769, 22.00558556, 1000]
    - [expert_policy_rollouts, 3339.678877, 1424.911156, 1000]
    - [expert_policy_rollouts, 3360.12172, 979.8542391, 1000]
    - [expert_policy_rollouts, 3311.968012, 1047.913762, 1000]
    - [expert_policy_rollouts, 3385.48181, 1278.663204, 1000]
    - [expert_policy_rollouts, 3359.814318, 1413.062516, 1000]
    - [expert_policy_rollouts, 3353.994761, 814.0105446, 1000]
    - [expert_policy_rollouts, 3354.721754, 1365.214691, 1000]
    - [expert_policy_rollouts, 1970.421182, -788.1388074, 1000]
    - [expert_policy_rollouts, 1930.886887, -882.6475003, 1000]
    - [expert_policy_rollouts, 3358.551798, 1398.87883, 1000]
    - [expert_policy_rollouts, 3353.835719, 1445.772149, 1000]
    - [expert_policy_rollouts, 3224.602785, 876.9749304, 1000]
    - [expert_policy_rollouts, 3300.719281, 873.7978653, 1000]
    - [expert_policy_rollouts, 3464.449671, 1360.510086, 1000]
    - [expert_policy_rollouts, 2813.686007, 289.7102551, 1000]
    - [expert_policy_rollouts, 3357.226103, 1199.52106, 1000]
    - [expert_policy_rollouts, 3359.154847, 1534.664464, 1000]
    - [expert_policy_rollouts, 3380.636509, 1351.346173, 1000]
    - [expert_policy_rollouts, 2060.282849, -553.0794996, 1000]
    - [expert_policy_rollouts, 2859.716902, 337.5979476, 1000]
    - [expert_policy_rollouts, 2478.485975, -478.574035, 1000]
    - [expert_policy_rollouts, 1892.086776, -1680.560756, 1000]
    - [expert_policy_rollouts, 2862.075432, -264.6419976, 1000]
    - [expert_policy_rollouts, 3367.811842, 1549.25462, 1000]
    - [expert_policy_rollouts, 1280.36026, -3025.337817, 1000]
    - [expert_policy_rollouts, 3336.548365, 1388.058395, 1000]
    - [expert_policy_rollouts, 2993.684184, 456.6672379, 1000]
    - [expert_policy_rollouts, 3318.432884, 1327.224386, 1000]
    - [non_expert_demos, 356.8176428, -327.4853835, 138]
    - [non_expert_demos, 524.5630916, -418.549947, 175]
    - [non_expert_demos, 539.4126617, -491.8868716, 177]
    - [non_expert_demos, 16.02808935, -17.79466898, 23]
    - [non_expert_demos, 48.0373694, -97.26159119, 69]
    - [non_expert_demos, 548.4131757, -477.8629504, 178]
    - [non_expert_demos, 549.3959249, -405.9483209, 181]
    - [non_expert_demos, 624.7874542, -412.6044244, 207]
    - [non_expert_demos, 549.0829718, -390.388648, 179]
    - [non_expert_demos, 552.783422, -445.1939931, 178]
    - [non_expert_demos, 19.10565975, -18.57649406, 24]
    - [non_expert_demos, 39.56042605, -56.39613693, 55]
    - [non_expert_demos, 557.0191899, -426.310788, 180]
    - [non_expert_demos, 558.5926988, -459.758945, 180]
    - [non_expert_demos, 502.0277962, -349.1300981, 167]
    - [non_expert_demos, 573.8676708, -404.8078253, 184]
    - [non_expert_demos, 349.484184, -293.7354524, 137]
    - [non_expert_demos, 358.5263713, -355.8848394, 140]
    - [non_expert_demos, 542.6291692, -521.8321324, 177]
    - [non_expert_demos, 553.5837508, -461.7821105, 178]
    - [learner_rollouts, -136.4047506, -3261.618453, 1000]
    - [learner_rollouts, -137.2454438, -3287.034337, 1000]
    - [learner_rollouts, -136.6613147, -3266.883197, 1000]
    - [learner_rollouts, -136.7859383, -3230.889998, 1000]
    - [learner_rollouts, -139.0648042, -3279.602904, 1000]
    - [learner_rollouts, -136.6248539, -3242.278805, 1000]
    - [learner_rollouts, -134.5197091, -3262.905579, 1000]
    - [learner_rollouts, -138.8204684, -3264.984098, 1000]
    - [learner_rollouts, -135.8247873, -3270.742801, 1000]
    - [learner_rollouts, -135.209084, -3255.139955, 1000]
    - [learner_rollouts, -137.4655221, -3268.217115, 1000]
    - [learner_rollouts, -137.8659998, -3282.401457, 1000]
    - [learner_rollouts, -136.5142595, -3259.276808, 1000]
    - [learner_rollouts, -136.3885852, -3228.310815, 1000]
    - [learner_rollouts, -136.218374, -3260.166756, 1000]
    - [learner_rollouts, -136.9350526, -3251.399824, 1000]
    - [learner_rollouts, -138.250081, -3276.659742, 1000]
    - [learner_rollouts, -136.0586245, -3236.581961, 1000]
    - [learner_rollouts, -138.0581916, -3264.809842, 1000]
    - [learner_rollouts, -134.6459446, -3228.192112, 1000]
    - [learner_rollouts, -136.6763398, -3254.053192, 1000]
    - [learner_rollouts, -134.3246005, -3236.462591, 1000]
    - [learner_rollouts, -134.3630074, -3243.763242, 1000]
    - [learner_rollouts, -137.718618, -3266.596017, 1000]
    - [learner_rollouts, -137.8953952, -3275.658055, 1000]
    - [learner_rollouts, -137.0655484, -3261.405288, 1000]
    - [learner_rollouts, -137.7342626, -3272.705776, 1000]
    - [learner_rollouts, -137.6923853, -3267.612897, 1000]
    - [learner_rollouts, -138.3372324, -3269.835408, 1000]
    - [learner_rollouts, -138.0923733, -3258.910354, 1000]
    - [learner_rollouts, -135.3247868, -3231.248964, 1000]
    - [learner_rollouts, -135.6423175, -3261.403799, 1000]
    - [learner_rollouts, -135.3031302, -3248.079017, 1000]
    - [learner_rollouts, -135.264417, -3264.024529, 1000]
    - [learner_rollouts, -135.5413579, -3250.690662, 1000]
    - [learner_rollouts, -134.019856, -3234.490442, 1000]
    - [learner_rollouts, -136.5675818, -3256.891106, 1000]
    - [learner_rollouts, -135.660331, -3277.114308, 1000]
    - [learner_rollouts, -135.631086, -3240.181494, 1000]
    - [learner_rollouts, -137.7198565, -3269.428277, 1000]
    - [learner_rollouts, -136.0185284, -3254.425313, 1000]
    - [learner_rollouts, -138.0738903, -3266.868667, 1000]
    - [learner_rollouts, -138.8982384, -3260.654626, 1000]
    - [learner_rollouts, -137.9823456, -3271.910648, 1000]
    - [learner_rollouts, -138.2511568, -3250.991665, 1000]
    - [learner_rollouts, -133.6024606, -3225.364075, 1000]
    - [learner_rollouts, -137.5755516, -3264.798036, 1000]
    - [learner_rollouts, -139.4517074, -3271.892632, 1000]
    - [learner_rollouts, -135.4233181, -3255.145815, 1000]
    - [learner_rollouts, -136.1345847, -3247.620232, 1000]
    - [learner_rollouts, -138.8614867, -3280.149281, 1000]
    - [learner_rollouts, -136.1573037, -3262.859382, 1000]
    - [learner_rollouts, -135.2102776, -3251.497957, 1000]
    - [learner_rollouts, -135.5053025, -3259.538466, 1000]
    - [learner_rollouts, -136.0768532, -3254.219282, 1000]
    - [learner_rollouts, -133.1991315, -3224.230342, 1000]
    - [learner_rollouts, -138.2573023, -3266.565837, 1000]
    - [learner_rollouts, -138.2061781, -3259.076515, 1000]
    - [learner_rollouts, -134.5266907, -3244.566486, 1000]
    - [learner_rollouts, -137.8029433, -3288.050821, 1000]
    - [learner_rollouts, -134.4856482, -3258.123335, 1000]
    - [learner_rollouts, -136.6310694, -3260.243238, 1000]
    - [learner_rollouts, -138.2928597, -3266.577405, 1000]
    - [learner_rollouts, -134.4392964, -3237.283422, 1000]
    - [learner_rollouts, -135.1512394, -3245.258833, 1000]
    - [learner_rollouts, -134.1581764, -3236.488653, 1000]
    - [learner_rollouts, -137.1181015, -3258.647397, 1000]
    - [learner_rollouts, -136.5161349, -3269.221185, 1000]
    - [learner_rollouts, -136.9900554, -3249.920497, 1000]
    - [learner_rollouts, -137.3696993, -3246.076039, 1000]
    - [learner_rollouts, -136.2421941, -3246.352435, 1000]
    - [learner_rollouts, -134.7362172, -3246.52152, 1000]
    - [learner_rollouts, -137.4918778, -3267.165894, 1000]
    - [learner_rollouts, -136.0539179, -3275.044055, 1000]
    - [learner_rollouts, -139.6438361, -3284.858356, 1000]
    - [learner_rollouts, -136.7381308, -3232.632542, 1000]
    - [learner_rollouts, -136.1142931, -3266.550042, 1000]
    - [learner_rollouts, -134.5099599, -3242.146288, 1000]
    - [learner_rollouts, -134.3729647, -3242.037867, 1000]
    - [learner_rollouts, -138.573942, -3256.991856, 1000]
wasserstein:
  w1: 37.50751804
  w2: 38.66914911
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std (the discriminator's standardisation)
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 10.88781974

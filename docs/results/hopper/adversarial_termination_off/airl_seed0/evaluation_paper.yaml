# treward evaluate --reward runs/hopper_airl_noterm_s0/discriminator.bin --policy runs/hopper_airl_noterm_s0/policy.bin --bag hopper_demo.bag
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
  policy_file: runs/hopper_airl_noterm_s0/policy.bin
  pooled:
    episodes: 5
    return_mean: -220.5958485
    return_std: 190.8928947
    mean_x_velocity: -0.2270991642
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: -220.5958485
        return_std: 190.8928947
        mean_x_velocity: -0.2270991642
        mean_length: 1000
        returns: [-181.0687602, -219.8301526, -573.839091, -5.436182937, -122.8050557]
        x_velocities: [-0.1873043679, -0.2271731969, -0.5802926921, -0.01164820537, -0.1290773586]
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
return_ratio: -0.07616526214
correlation:
  pearson: 0.4597575454
  pearson_without_learner: 0.2270619951
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of the AIRL recovered reward g(s)
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3376.673001, 5793.404349, 1000]
    - [expert_policy_rollouts, 2278.574177, -24117.32909, 1000]
    - [expert_policy_rollouts, 3329.538441, 5938.484527, 1000]
    - [expert_policy_rollouts, 3337.329445, 6184.313822, 1000]
    - [expert_policy_rollouts, 3093.901403, -64.00849906, 1000]
    - [expert_policy_rollouts, 2153.162503, -33369.07266, 1000]
    - [expert_policy_rollouts, 2282.471357, -31114.90629, 1000]
    - [expert_policy_rollouts, 3341.770482, 6118.368046, 1000]
    - [expert_policy_rollouts, 3326.727627, 6219.270329, 1000]
    - [expert_policy_rollouts, 3355.139139, 6506.48017, 1000]
    - [expert_policy_rollouts, 1960.100934, -30290.90476, 1000]
    - [expert_policy_rollouts, 2185.099435, -32072.85663, 1000]
    - [expert_policy_rollouts, 1164.691329, -43815.75563, 1000]
    - [expert_policy_rollouts, 2442.455381, -25276.39085, 1000]
    - [expert_policy_rollouts, 2221.794183, -21710.81822, 1000]
    - [expert_policy_rollouts, 3195.925888, -5201.953057, 1000]
    - [expert_policy_rollouts, 1628.532155, -34573.45452, 1000]
    - [expert_policy_rollouts, 1652.902303, -50593.44997, 1000]
    - [expert_policy_rollouts, 3424.772644, 6411.00982, 1000]
    - [expert_policy_rollouts, 2252.969267, -29529.73827, 1000]
    - [expert_policy_rollouts, 2760.611227, -18811.22993, 1000]
    - [expert_policy_rollouts, 2745.665769, -16226.4057, 1000]
    - [expert_policy_rollouts, 3339.678877, 6487.566594, 1000]
    - [expert_policy_rollouts, 3360.12172, 1253.961251, 1000]
    - [expert_policy_rollouts, 3311.968012, 4725.443818, 1000]
    - [expert_policy_rollouts, 3385.48181, 6252.464513, 1000]
    - [expert_policy_rollouts, 3359.814318, 5933.193937, 1000]
    - [expert_policy_rollouts, 3353.994761, -834.7933089, 1000]
    - [expert_policy_rollouts, 3354.721754, 6491.562043, 1000]
    - [expert_policy_rollouts, 1970.421182, -31416.61029, 1000]
    - [expert_policy_rollouts, 1930.886887, -28303.41297, 1000]
    - [expert_policy_rollouts, 3358.551798, 5913.70628, 1000]
    - [expert_policy_rollouts, 3353.835719, 6788.159608, 1000]
    - [expert_policy_rollouts, 3224.602785, 2879.112044, 1000]
    - [expert_policy_rollouts, 3300.719281, 878.3476843, 1000]
    - [expert_policy_rollouts, 3464.449671, 5825.49822, 1000]
    - [expert_policy_rollouts, 2813.686007, -14718.63972, 1000]
    - [expert_policy_rollouts, 3357.226103, 5574.452607, 1000]
    - [expert_policy_rollouts, 3359.154847, 6872.738791, 1000]
    - [expert_policy_rollouts, 3380.636509, 6086.185448, 1000]
    - [expert_policy_rollouts, 2060.282849, -35061.89323, 1000]
    - [expert_policy_rollouts, 2859.716902, -12752.94179, 1000]
    - [expert_policy_rollouts, 2478.485975, -19172.58386, 1000]
    - [expert_policy_rollouts, 1892.086776, -18421.41508, 1000]
    - [expert_policy_rollouts, 2862.075432, -16950.55219, 1000]
    - [expert_policy_rollouts, 3367.811842, 6420.439981, 1000]
    - [expert_policy_rollouts, 1280.36026, -29216.94499, 1000]
    - [expert_policy_rollouts, 3336.548365, 6195.150038, 1000]
    - [expert_policy_rollouts, 2993.684184, -9686.082976, 1000]
    - [expert_policy_rollouts, 3318.432884, 6339.334393, 1000]
    - [non_expert_demos, 356.8176428, -2530.535172, 138]
    - [non_expert_demos, 524.5630916, -3282.460419, 175]
    - [non_expert_demos, 539.4126617, -2837.669062, 177]
    - [non_expert_demos, 16.02808935, -909.4000708, 23]
    - [non_expert_demos, 48.0373694, -2753.324472, 69]
    - [non_expert_demos, 548.4131757, -2612.453836, 178]
    - [non_expert_demos, 549.3959249, -3238.964874, 181]
    - [non_expert_demos, 624.7874542, -3061.012337, 207]
    - [non_expert_demos, 549.0829718, -2843.950736, 179]
    - [non_expert_demos, 552.783422, -2703.090774, 178]
    - [non_expert_demos, 19.10565975, -881.8495627, 24]
    - [non_expert_demos, 39.56042605, -2348.984542, 55]
    - [non_expert_demos, 557.0191899, -2669.548392, 180]
    - [non_expert_demos, 558.5926988, -2828.45871, 180]
    - [non_expert_demos, 502.0277962, -2688.758444, 167]
    - [non_expert_demos, 573.8676708, -2878.727078, 184]
    - [non_expert_demos, 349.484184, -3097.590053, 137]
    - [non_expert_demos, 358.5263713, -2880.478583, 140]
    - [non_expert_demos, 542.6291692, -2914.547089, 177]
    - [non_expert_demos, 553.5837508, -2715.638993, 178]
    - [learner_rollouts, -145.4724332, -27036.24049, 1000]
    - [learner_rollouts, -144.2353245, -19653.8855, 1000]
    - [learner_rollouts, -502.8588889, -26550.60749, 1000]
    - [learner_rollouts, 41.1675692, -9871.948781, 1000]
    - [learner_rollouts, 16.6219156, -24568.70102, 1000]
    - [learner_rollouts, -297.6992886, -32083.68959, 1000]
    - [learner_rollouts, 2.101169694, -18260.43429, 1000]
    - [learner_rollouts, 70.9343107, -11156.02219, 1000]
    - [learner_rollouts, 19.21468828, -10327.47165, 1000]
    - [learner_rollouts, 96.87346034, -14427.4399, 1000]
    - [learner_rollouts, 90.50614948, -9447.299821, 1000]
    - [learner_rollouts, -194.4946493, -26006.25955, 1000]
    - [learner_rollouts, 144.3089324, -11174.63492, 1000]
    - [learner_rollouts, -37.55077258, -23166.54259, 1000]
    - [learner_rollouts, -478.637965, -25543.96535, 1000]
    - [learner_rollouts, -50.60376096, -21033.33582, 1000]
    - [learner_rollouts, 114.4792958, -9941.514725, 1000]
    - [learner_rollouts, -122.9150463, -11866.30244, 1000]
    - [learner_rollouts, -96.07813986, -18139.77323, 1000]
    - [learner_rollouts, -108.5040553, -16150.69007, 1000]
    - [learner_rollouts, -5.610895469, -30765.94713, 1000]
    - [learner_rollouts, -62.9049846, -11420.09175, 1000]
    - [learner_rollouts, -222.1550706, -25069.66802, 1000]
    - [learner_rollouts, 197.7047717, -11371.40815, 1000]
    - [learner_rollouts, -107.9246327, -11395.93287, 1000]
    - [learner_rollouts, 57.22370209, -22474.28516, 1000]
    - [learner_rollouts, 42.09474247, -10989.91141, 1000]
    - [learner_rollouts, 0.9725827612, -17239.30443, 1000]
    - [learner_rollouts, 237.0712129, -10922.32974, 1000]
    - [learner_rollouts, -17.62019515, -18803.61974, 1000]
    - [learner_rollouts, 38.4319237, -10483.59356, 1000]
    - [learner_rollouts, 162.5650908, -20806.73293, 1000]
    - [learner_rollouts, -6.068574305, -12802.00798, 1000]
    - [learner_rollouts, 62.30029923, -20645.65366, 1000]
    - [learner_rollouts, 92.96408111, -13797.23238, 1000]
    - [learner_rollouts, -49.95551164, -20515.43757, 1000]
    - [learner_rollouts, -32.2618361, -10615.22087, 1000]
    - [learner_rollouts, 96.2471773, -9830.354055, 1000]
    - [learner_rollouts, -137.0271411, -21036.73764, 1000]
    - [learner_rollouts, -71.32276917, -20337.93412, 1000]
    - [learner_rollouts, 46.91598927, -16014.89302, 1000]
    - [learner_rollouts, -202.8300107, -15658.88123, 1000]
    - [learner_rollouts, -342.1382964, -20509.33231, 1000]
    - [learner_rollouts, 31.49633809, -17597.23234, 1000]
    - [learner_rollouts, -472.8823033, -26466.83032, 1000]
    - [learner_rollouts, -41.50743432, -15489.39311, 1000]
    - [learner_rollouts, -85.66074893, -25733.38918, 1000]
    - [learner_rollouts, -57.21711258, -17988.11868, 1000]
    - [learner_rollouts, -110.0550518, -14533.57047, 1000]
    - [learner_rollouts, -72.02487257, -10987.18451, 1000]
    - [learner_rollouts, -54.10138306, -12248.67571, 1000]
    - [learner_rollouts, -655.7845741, -29822.60503, 1000]
    - [learner_rollouts, -137.1600512, -14620.51879, 1000]
    - [learner_rollouts, -364.3051798, -29505.96048, 1000]
    - [learner_rollouts, -217.784845, -15355.1192, 1000]
    - [learner_rollouts, -102.0819959, -27554.68026, 1000]
    - [learner_rollouts, -156.9389714, -13105.68297, 1000]
    - [learner_rollouts, -36.98263355, -14431.22327, 1000]
    - [learner_rollouts, 24.17766825, -11177.70735, 1000]
    - [learner_rollouts, -49.28718138, -23883.27349, 1000]
    - [learner_rollouts, 144.0762581, -18753.99106, 1000]
    - [learner_rollouts, 121.9043558, -14275.75539, 1000]
    - [learner_rollouts, -18.2412418, -22522.52633, 1000]
    - [learner_rollouts, -356.9396329, -26896.43498, 1000]
    - [learner_rollouts, -165.453268, -14026.94826, 1000]
    - [learner_rollouts, 37.66518187, -11846.9053, 1000]
    - [learner_rollouts, -65.28343684, -12948.56534, 1000]
    - [learner_rollouts, 95.86641799, -10759.18324, 1000]
    - [learner_rollouts, -18.79125422, -12050.54299, 1000]
    - [learner_rollouts, -36.5585861, -11426.4398, 1000]
    - [learner_rollouts, -337.1449274, -17162.21908, 1000]
    - [learner_rollouts, -80.01507265, -27058.15099, 1000]
    - [learner_rollouts, 12.80037, -29614.27783, 1000]
    - [learner_rollouts, -25.29153318, -12852.72861, 1000]
    - [learner_rollouts, -127.2076653, -13499.29451, 1000]
    - [learner_rollouts, -192.2819043, -18242.52886, 1000]
    - [learner_rollouts, -54.86133528, -13172.35765, 1000]
    - [learner_rollouts, -80.33860336, -23725.82308, 1000]
    - [learner_rollouts, 36.74520034, -12370.61103, 1000]
    - [learner_rollouts, -71.72732754, -20583.22837, 1000]
wasserstein:
  w1: 91.01427136
  w2: 95.52980399
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std (the discriminator's standardisation)
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 10.53472648

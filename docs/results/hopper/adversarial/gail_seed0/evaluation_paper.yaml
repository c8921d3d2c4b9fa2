# treward evaluate --reward runs/hopper_gail_s0/discriminator.bin --policy runs/hopper_gail_s0/policy.bin --bag hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
reward_expression: GAIL discriminator D(s, s'), MLP 22-64-64-1, reward -log(1 - D), 5697 parameters
reward_parameters: 5697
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
  policy_file: runs/hopper_gail_s0/policy.bin
  pooled:
    episodes: 5
    return_mean: 1273.701028
    return_std: 113.9404132
    mean_x_velocity: 0.917472177
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 1273.701028
        return_std: 113.9404132
        mean_x_velocity: 0.917472177
        mean_length: 1000
        returns: [1164.180978, 1386.737309, 1432.596115, 1221.683379, 1163.307359]
        x_velocities: [0.8635032609, 1.003900989, 0.9563929565, 0.901917073, 0.8616466058]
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
return_ratio: 0.439771525
correlation:
  pearson: 0.4169385638
  pearson_without_learner: 0.6093494293
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3376.673001, 1316.345885, 1000]
    - [expert_policy_rollouts, 2278.574177, 1047.834047, 1000]
    - [expert_policy_rollouts, 3329.538441, 1329.32268, 1000]
    - [expert_policy_rollouts, 3337.329445, 1415.877941, 1000]
    - [expert_policy_rollouts, 3093.901403, 1419.022569, 1000]
    - [expert_policy_rollouts, 2153.162503, 629.1315254, 1000]
    - [expert_policy_rollouts, 2282.471357, 823.2699408, 1000]
    - [expert_policy_rollouts, 3341.770482, 1346.63697, 1000]
    - [expert_policy_rollouts, 3326.727627, 1247.380365, 1000]
    - [expert_policy_rollouts, 3355.139139, 1424.365449, 1000]
    - [expert_policy_rollouts, 1960.100934, 878.6205918, 1000]
    - [expert_policy_rollouts, 2185.099435, 734.2749402, 1000]
    - [expert_policy_rollouts, 1164.691329, 446.7029499, 1000]
    - [expert_policy_rollouts, 2442.455381, 989.6575382, 1000]
    - [expert_policy_rollouts, 2221.794183, 842.0622017, 1000]
    - [expert_policy_rollouts, 3195.925888, 995.2655395, 1000]
    - [expert_policy_rollouts, 1628.532155, 862.5992755, 1000]
    - [expert_policy_rollouts, 1652.902303, 713.0477796, 1000]
    - [expert_policy_rollouts, 3424.772644, 1409.213834, 1000]
    - [expert_policy_rollouts, 2252.969267, 906.8401074, 1000]
    - [expert_policy_rollouts, 2760.611227, 1045.503851, 1000]
    - [expert_policy_rollouts, 2745.665769, 1131.227673, 1000]
    - [expert_policy_rollouts, 3339.678877, 1345.463673, 1000]
    - [expert_policy_rollouts, 3360.12172, 1245.635808, 1000]
    - [expert_policy_rollouts, 3311.968012, 1177.21907, 1000]
    - [expert_policy_rollouts, 3385.48181, 1250.602924, 1000]
    - [expert_policy_rollouts, 3359.814318, 1202.863704, 1000]
    - [expert_policy_rollouts, 3353.994761, 1188.525717, 1000]
    - [expert_policy_rollouts, 3354.721754, 1374.46712, 1000]
    - [expert_policy_rollouts, 1970.421182, 804.4665552, 1000]
    - [expert_policy_rollouts, 1930.886887, 669.1808007, 1000]
    - [expert_policy_rollouts, 3358.551798, 1212.769366, 1000]
    - [expert_policy_rollouts, 3353.835719, 1394.612066, 1000]
    - [expert_policy_rollouts, 3224.602785, 1251.635098, 1000]
    - [expert_policy_rollouts, 3300.719281, 1236.065366, 1000]
    - [expert_policy_rollouts, 3464.449671, 1184.400045, 1000]
    - [expert_policy_rollouts, 2813.686007, 1085.728718, 1000]
    - [expert_policy_rollouts, 3357.226103, 1266.023838, 1000]
    - [expert_policy_rollouts, 3359.154847, 1327.102775, 1000]
    - [expert_policy_rollouts, 3380.636509, 1149.509562, 1000]
    - [expert_policy_rollouts, 2060.282849, 850.818562, 1000]
    - [expert_policy_rollouts, 2859.716902, 952.6286191, 1000]
    - [expert_policy_rollouts, 2478.485975, 1531.056727, 1000]
    - [expert_policy_rollouts, 1892.086776, 3654.616787, 1000]
    - [expert_policy_rollouts, 2862.075432, 931.4578687, 1000]
    - [expert_policy_rollouts, 3367.811842, 1391.697594, 1000]
    - [expert_policy_rollouts, 1280.36026, 4517.264265, 1000]
    - [expert_policy_rollouts, 3336.548365, 1200.910086, 1000]
    - [expert_policy_rollouts, 2993.684184, 967.2334908, 1000]
    - [expert_policy_rollouts, 3318.432884, 1318.691555, 1000]
    - [non_expert_demos, 356.8176428, 27.23175548, 138]
    - [non_expert_demos, 524.5630916, 28.72645177, 175]
    - [non_expert_demos, 539.4126617, 36.40354609, 177]
    - [non_expert_demos, 16.02808935, 5.124769059, 23]
    - [non_expert_demos, 48.0373694, 17.34086281, 69]
    - [non_expert_demos, 548.4131757, 40.24593882, 178]
    - [non_expert_demos, 549.3959249, 30.08948754, 181]
    - [non_expert_demos, 624.7874542, 76.00303263, 207]
    - [non_expert_demos, 549.0829718, 45.22629204, 179]
    - [non_expert_demos, 552.783422, 41.83397926, 178]
    - [non_expert_demos, 19.10565975, 4.324690864, 24]
    - [non_expert_demos, 39.56042605, 13.55361066, 55]
    - [non_expert_demos, 557.0191899, 40.03188857, 180]
    - [non_expert_demos, 558.5926988, 40.58922458, 180]
    - [non_expert_demos, 502.0277962, 20.04802479, 167]
    - [non_expert_demos, 573.8676708, 28.08843974, 184]
    - [non_expert_demos, 349.484184, 23.73334217, 137]
    - [non_expert_demos, 358.5263713, 33.45146918, 140]
    - [non_expert_demos, 542.6291692, 34.44915449, 177]
    - [non_expert_demos, 553.5837508, 37.70258067, 178]
    - [learner_rollouts, 1098.619363, 494.1998863, 1000]
    - [learner_rollouts, 1142.967305, 318.9995117, 1000]
    - [learner_rollouts, 1188.49417, 331.6875399, 1000]
    - [learner_rollouts, 1211.086528, 588.487801, 1000]
    - [learner_rollouts, 1326.889529, 276.2969968, 1000]
    - [learner_rollouts, 1252.671921, 279.4796537, 1000]
    - [learner_rollouts, 731.9216003, 5314.416625, 1000]
    - [learner_rollouts, 1289.822489, 390.2911445, 1000]
    - [learner_rollouts, 1471.196575, 394.0259615, 1000]
    - [learner_rollouts, 1265.848026, 286.6733296, 1000]
    - [learner_rollouts, 1083.810763, 221.3293891, 1000]
    - [learner_rollouts, 1327.569004, 620.9406655, 1000]
    - [learner_rollouts, 1116.674642, 307.6444329, 1000]
    - [learner_rollouts, 1108.915797, 293.5316005, 1000]
    - [learner_rollouts, 2854.808917, 506.2817859, 1000]
    - [learner_rollouts, 2447.641696, 475.1770662, 1000]
    - [learner_rollouts, 1177.149729, 251.8241495, 1000]
    - [learner_rollouts, 1060.481291, 228.125416, 1000]
    - [learner_rollouts, 1347.624021, 465.3240341, 1000]
    - [learner_rollouts, 1356.889221, 424.1706803, 1000]
    - [learner_rollouts, 1262.871089, 266.1750088, 1000]
    - [learner_rollouts, 1146.06688, 186.2618864, 1000]
    - [learner_rollouts, 1159.74916, 316.3525917, 1000]
    - [learner_rollouts, 1103.180912, 244.4982853, 1000]
    - [learner_rollouts, 1352.297475, 365.3993036, 1000]
    - [learner_rollouts, 1321.612893, 292.5708529, 1000]
    - [learner_rollouts, 1103.905638, 172.9145626, 1000]
    - [learner_rollouts, 1223.048021, 542.5978056, 1000]
    - [learner_rollouts, 1240.673974, 377.8652271, 1000]
    - [learner_rollouts, 1163.585608, 339.1966302, 1000]
    - [learner_rollouts, 1085.356948, 357.5410544, 1000]
    - [learner_rollouts, 2191.160051, 632.9808557, 1000]
    - [learner_rollouts, 984.5375312, 327.6940239, 1000]
    - [learner_rollouts, 1098.827897, 304.3358484, 1000]
    - [learner_rollouts, 1326.193039, 600.9895144, 1000]
    - [learner_rollouts, 1233.864206, 412.989684, 1000]
    - [learner_rollouts, 1134.108573, 305.9093292, 1000]
    - [learner_rollouts, 1290.740544, 413.6763227, 1000]
    - [learner_rollouts, 1242.411488, 455.5139536, 1000]
    - [learner_rollouts, 1262.157051, 654.3064311, 1000]
    - [learner_rollouts, 1213.508019, 288.1318265, 1000]
    - [learner_rollouts, 1342.334905, 443.2718099, 1000]
    - [learner_rollouts, 1107.476801, 582.2065023, 1000]
    - [learner_rollouts, 1068.91919, 406.6806342, 1000]
    - [learner_rollouts, 1118.566121, 335.4126343, 1000]
    - [learner_rollouts, 1423.336896, 363.6083722, 1000]
    - [learner_rollouts, 1045.916626, 340.7584066, 1000]
    - [learner_rollouts, 1183.885226, 800.4526675, 1000]
    - [learner_rollouts, 1174.800047, 591.9183381, 1000]
    - [learner_rollouts, 1228.989845, 244.9208229, 1000]
    - [learner_rollouts, 1258.399205, 498.1110741, 1000]
    - [learner_rollouts, 693.2794791, 3765.155526, 1000]
    - [learner_rollouts, 1061.730497, 169.4301189, 1000]
    - [learner_rollouts, 1047.598739, 292.8768833, 1000]
    - [learner_rollouts, 1212.498324, 392.8800601, 1000]
    - [learner_rollouts, 1239.029137, 358.6835704, 1000]
    - [learner_rollouts, 998.2265312, 236.112625, 1000]
    - [learner_rollouts, 1082.834191, 558.2324221, 1000]
    - [learner_rollouts, 1097.40241, 149.8559566, 1000]
    - [learner_rollouts, 1156.523992, 573.1606627, 1000]
    - [learner_rollouts, 1032.590302, 309.7684611, 1000]
    - [learner_rollouts, 1086.076616, 288.7161091, 1000]
    - [learner_rollouts, 1168.397992, 231.1560559, 1000]
    - [learner_rollouts, 2030.089225, 698.2052479, 1000]
    - [learner_rollouts, 1022.174212, 278.9039744, 1000]
    - [learner_rollouts, 1138.707353, 346.6596373, 1000]
    - [learner_rollouts, 1042.004879, 278.2588273, 1000]
    - [learner_rollouts, 1192.276873, 265.1997062, 1000]
    - [learner_rollouts, 2180.527109, 390.7448406, 1000]
    - [learner_rollouts, 1324.406754, 276.7019456, 1000]
    - [learner_rollouts, 1139.879351, 605.9726574, 1000]
    - [learner_rollouts, 1381.737639, 273.0487319, 1000]
    - [learner_rollouts, 1038.386039, 475.0161603, 1000]
    - [learner_rollouts, 1115.590517, 379.2013254, 1000]
    - [learner_rollouts, 705.8187882, 741.792997, 1000]
    - [learner_rollouts, 1010.200241, 3536.302308, 1000]
    - [learner_rollouts, 1340.186181, 584.9234597, 1000]
    - [learner_rollouts, 1008.312657, 478.8263029, 1000]
    - [learner_rollouts, 1162.165406, 382.4276803, 1000]
    - [learner_rollouts, 1426.522102, 502.8840348, 1000]
wasserstein:
  w1: 21.55206569
  w2: 26.84748825
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std (the discriminator's standardisation)
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 16.8417322

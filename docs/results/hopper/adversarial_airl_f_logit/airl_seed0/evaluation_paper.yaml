# treward evaluate --reward runs/hopper_airl_flogit_s0/discriminator.bin --policy runs/hopper_airl_flogit_s0/policy.bin --bag hopper_demo.bag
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
  policy_file: runs/hopper_airl_flogit_s0/policy.bin
  pooled:
    episodes: 5
    return_mean: 340.2208622
    return_std: 28.45213539
    mean_x_velocity: 0.2757493829
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 340.2208622
        return_std: 28.45213539
        mean_x_velocity: 0.2757493829
        mean_length: 1000
        returns: [344.680681, 309.6979093, 353.3256049, 384.3855005, 309.0146153]
        x_velocities: [0.2804129109, 0.2454319689, 0.2890527394, 0.3201222281, 0.2437270674]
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
return_ratio: 0.117468263
correlation:
  pearson: 0.7444921315
  pearson_without_learner: 0.2321172283
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of the AIRL recovered reward g(s)
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3376.673001, 514.8671525, 1000]
    - [expert_policy_rollouts, 2278.574177, -2755.279056, 1000]
    - [expert_policy_rollouts, 3329.538441, 560.1678253, 1000]
    - [expert_policy_rollouts, 3337.329445, 703.2168305, 1000]
    - [expert_policy_rollouts, 3093.901403, -933.2430434, 1000]
    - [expert_policy_rollouts, 2153.162503, -3316.517728, 1000]
    - [expert_policy_rollouts, 2282.471357, -3303.51876, 1000]
    - [expert_policy_rollouts, 3341.770482, 581.8573879, 1000]
    - [expert_policy_rollouts, 3326.727627, 532.5687386, 1000]
    - [expert_policy_rollouts, 3355.139139, 707.3138092, 1000]
    - [expert_policy_rollouts, 1960.100934, -2239.343802, 1000]
    - [expert_policy_rollouts, 2185.099435, -3314.825634, 1000]
    - [expert_policy_rollouts, 1164.691329, -5562.124782, 1000]
    - [expert_policy_rollouts, 2442.455381, -2472.862304, 1000]
    - [expert_policy_rollouts, 2221.794183, -3358.073362, 1000]
    - [expert_policy_rollouts, 3195.925888, -1237.772968, 1000]
    - [expert_policy_rollouts, 1628.532155, -2748.145025, 1000]
    - [expert_policy_rollouts, 1652.902303, -4791.898722, 1000]
    - [expert_policy_rollouts, 3424.772644, 664.0262025, 1000]
    - [expert_policy_rollouts, 2252.969267, -2305.560722, 1000]
    - [expert_policy_rollouts, 2760.611227, -2188.769244, 1000]
    - [expert_policy_rollouts, 2745.665769, -1862.687671, 1000]
    - [expert_policy_rollouts, 3339.678877, 488.83765, 1000]
    - [expert_policy_rollouts, 3360.12172, -310.6232833, 1000]
    - [expert_policy_rollouts, 3311.968012, 427.5836312, 1000]
    - [expert_policy_rollouts, 3385.48181, 525.5309074, 1000]
    - [expert_policy_rollouts, 3359.814318, 485.1180406, 1000]
    - [expert_policy_rollouts, 3353.994761, -793.7731254, 1000]
    - [expert_policy_rollouts, 3354.721754, 567.4709701, 1000]
    - [expert_policy_rollouts, 1970.421182, -2423.019853, 1000]
    - [expert_policy_rollouts, 1930.886887, -4292.170844, 1000]
    - [expert_policy_rollouts, 3358.551798, 469.4838971, 1000]
    - [expert_policy_rollouts, 3353.835719, 607.7251159, 1000]
    - [expert_policy_rollouts, 3224.602785, -436.6095984, 1000]
    - [expert_policy_rollouts, 3300.719281, -257.4160616, 1000]
    - [expert_policy_rollouts, 3464.449671, 505.1801244, 1000]
    - [expert_policy_rollouts, 2813.686007, -1571.789404, 1000]
    - [expert_policy_rollouts, 3357.226103, 435.1358518, 1000]
    - [expert_policy_rollouts, 3359.154847, 683.962215, 1000]
    - [expert_policy_rollouts, 3380.636509, 392.74715, 1000]
    - [expert_policy_rollouts, 2060.282849, -3763.621971, 1000]
    - [expert_policy_rollouts, 2859.716902, -1683.72218, 1000]
    - [expert_policy_rollouts, 2478.485975, -2766.77201, 1000]
    - [expert_policy_rollouts, 1892.086776, -6611.379995, 1000]
    - [expert_policy_rollouts, 2862.075432, -2483.310629, 1000]
    - [expert_policy_rollouts, 3367.811842, 548.9868488, 1000]
    - [expert_policy_rollouts, 1280.36026, -9556.443062, 1000]
    - [expert_policy_rollouts, 3336.548365, 506.6634472, 1000]
    - [expert_policy_rollouts, 2993.684184, -1715.671129, 1000]
    - [expert_policy_rollouts, 3318.432884, 597.5092731, 1000]
    - [non_expert_demos, 356.8176428, -559.4724423, 138]
    - [non_expert_demos, 524.5630916, -745.7985039, 175]
    - [non_expert_demos, 539.4126617, -729.029988, 177]
    - [non_expert_demos, 16.02808935, -61.22288243, 23]
    - [non_expert_demos, 48.0373694, -244.5316512, 69]
    - [non_expert_demos, 548.4131757, -724.8644169, 178]
    - [non_expert_demos, 549.3959249, -742.4764098, 181]
    - [non_expert_demos, 624.7874542, -794.4788219, 207]
    - [non_expert_demos, 549.0829718, -730.0370248, 179]
    - [non_expert_demos, 552.783422, -702.6084091, 178]
    - [non_expert_demos, 19.10565975, -61.01535786, 24]
    - [non_expert_demos, 39.56042605, -187.5037445, 55]
    - [non_expert_demos, 557.0191899, -737.209851, 180]
    - [non_expert_demos, 558.5926988, -724.2102635, 180]
    - [non_expert_demos, 502.0277962, -679.4737609, 167]
    - [non_expert_demos, 573.8676708, -749.9588637, 184]
    - [non_expert_demos, 349.484184, -494.8533487, 137]
    - [non_expert_demos, 358.5263713, -528.3875127, 140]
    - [non_expert_demos, 542.6291692, -772.6580883, 177]
    - [non_expert_demos, 553.5837508, -719.2250181, 178]
    - [learner_rollouts, 294.3517683, -19525.15679, 1000]
    - [learner_rollouts, 309.0869436, -17721.66735, 1000]
    - [learner_rollouts, 356.2983454, -18020.2622, 1000]
    - [learner_rollouts, 350.2596169, -18034.17963, 1000]
    - [learner_rollouts, 252.7030314, -20141.39556, 1000]
    - [learner_rollouts, 354.2298327, -17767.08428, 1000]
    - [learner_rollouts, 362.5989748, -17923.30119, 1000]
    - [learner_rollouts, 346.0217209, -18018.14428, 1000]
    - [learner_rollouts, 367.0406561, -18160.21805, 1000]
    - [learner_rollouts, 343.1998802, -17742.08096, 1000]
    - [learner_rollouts, 282.2443058, -19518.18158, 1000]
    - [learner_rollouts, 301.8144867, -18973.64257, 1000]
    - [learner_rollouts, 346.3981169, -17941.1819, 1000]
    - [learner_rollouts, 253.8325887, -19936.2472, 1000]
    - [learner_rollouts, 355.6986537, -17730.9154, 1000]
    - [learner_rollouts, 356.3186156, -17945.53835, 1000]
    - [learner_rollouts, 327.4467857, -17945.69527, 1000]
    - [learner_rollouts, 257.0234046, -19771.79001, 1000]
    - [learner_rollouts, 350.9981789, -17809.62378, 1000]
    - [learner_rollouts, 252.5158926, -19953.89315, 1000]
    - [learner_rollouts, 348.4340627, -17852.33343, 1000]
    - [learner_rollouts, 321.9853115, -18986.98507, 1000]
    - [learner_rollouts, 323.4444562, -17564.38207, 1000]
    - [learner_rollouts, 350.9506975, -17897.68347, 1000]
    - [learner_rollouts, 262.8725099, -19206.82024, 1000]
    - [learner_rollouts, 387.4630254, -18046.23703, 1000]
    - [learner_rollouts, 234.9994875, -20091.52463, 1000]
    - [learner_rollouts, 318.6141673, -18102.86784, 1000]
    - [learner_rollouts, 342.387431, -18409.68561, 1000]
    - [learner_rollouts, 272.7070372, -19721.98862, 1000]
    - [learner_rollouts, 294.4790605, -20013.15166, 1000]
    - [learner_rollouts, 372.7503662, -17986.92891, 1000]
    - [learner_rollouts, 340.9230296, -18465.39941, 1000]
    - [learner_rollouts, 272.3785744, -19996.53578, 1000]
    - [learner_rollouts, 322.1291273, -18574.83081, 1000]
    - [learner_rollouts, 376.1053866, -17746.3405, 1000]
    - [learner_rollouts, 351.88442, -18111.17853, 1000]
    - [learner_rollouts, 330.6099253, -19019.67173, 1000]
    - [learner_rollouts, 225.2177099, -20226.08036, 1000]
    - [learner_rollouts, 341.7696254, -18051.81067, 1000]
    - [learner_rollouts, 378.8367752, -17901.27613, 1000]
    - [learner_rollouts, 349.2504035, -17796.41539, 1000]
    - [learner_rollouts, 358.2734487, -17956.25359, 1000]
    - [learner_rollouts, 378.1178185, -18089.73874, 1000]
    - [learner_rollouts, 369.980747, -17962.91155, 1000]
    - [learner_rollouts, 382.221982, -17923.68513, 1000]
    - [learner_rollouts, 308.8837973, -18353.03636, 1000]
    - [learner_rollouts, 335.0269253, -17717.6687, 1000]
    - [learner_rollouts, 390.4314562, -17944.41017, 1000]
    - [learner_rollouts, 343.3224163, -17817.14373, 1000]
    - [learner_rollouts, 326.0884062, -18986.11374, 1000]
    - [learner_rollouts, 360.7929388, -18133.66018, 1000]
    - [learner_rollouts, 346.1924584, -17767.86695, 1000]
    - [learner_rollouts, 343.4141062, -17694.17613, 1000]
    - [learner_rollouts, 337.4965146, -17864.1282, 1000]
    - [learner_rollouts, 304.8974586, -18857.69622, 1000]
    - [learner_rollouts, 356.5734742, -17971.66921, 1000]
    - [learner_rollouts, 276.1788456, -19368.77248, 1000]
    - [learner_rollouts, 324.3814873, -17815.23831, 1000]
    - [learner_rollouts, 233.5939085, -8150.417363, 1000]
    - [learner_rollouts, 372.9066111, -18416.14473, 1000]
    - [learner_rollouts, 283.8373634, -19034.71522, 1000]
    - [learner_rollouts, 312.7736708, -17858.18777, 1000]
    - [learner_rollouts, 334.9826421, -18221.58536, 1000]
    - [learner_rollouts, 350.7165663, -18456.27367, 1000]
    - [learner_rollouts, 383.6909173, -17829.82204, 1000]
    - [learner_rollouts, 392.4764875, -17979.33724, 1000]
    - [learner_rollouts, 233.5224911, -19989.93751, 1000]
    - [learner_rollouts, 372.3429337, -18085.93669, 1000]
    - [learner_rollouts, 339.6554963, -18169.21595, 1000]
    - [learner_rollouts, 333.7387104, -17752.72317, 1000]
    - [learner_rollouts, 237.0652728, -20132.18404, 1000]
    - [learner_rollouts, 354.7858477, -18024.15283, 1000]
    - [learner_rollouts, 334.162076, -18503.55798, 1000]
    - [learner_rollouts, 337.5621181, -18007.12323, 1000]
    - [learner_rollouts, 283.4380177, -18862.28768, 1000]
    - [learner_rollouts, 363.2046104, -18110.42013, 1000]
    - [learner_rollouts, 272.0720945, -19464.7514, 1000]
    - [learner_rollouts, 319.5964246, -19019.8414, 1000]
    - [learner_rollouts, 325.6631671, -19107.72195, 1000]
wasserstein:
  w1: 40.44185927
  w2: 41.81481583
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std (the discriminator's standardisation)
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 10.72640578

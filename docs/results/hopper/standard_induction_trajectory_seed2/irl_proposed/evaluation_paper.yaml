# treward evaluate --reward runs/hopper_induction_trajectory_seed2/reward.yaml --policy runs/hopper_induction_trajectory_seed2/policy.bin --bag bags/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 2.073*foot_joint + 0.4796*rootz_vel - 106.3*foot_joint*rootz_vel + 401.1*rootz + 3.772*rootz*foot_joint + 0.8804*rootz*rootz_vel - 202.4*rootz*foot_joint*rootz_vel + 326.1*rootx_vel + 533.1*rootz*rootx_vel + 7.885*foot_joint*rootx_vel + 13.58*rootz*foot_joint*rootx_vel + 195.2*rootz^2 + 247.9*leg_joint^3 - 146*leg_joint^2*foot_joint - 230.6*leg_joint^2 - 603.3*rootz*leg_joint^2 + 2.087*leg_joint^2*thigh_joint_vel + 31.16*leg_joint^2*rootz_vel - 653.8*rooty*leg_joint^2 + 93.43*leg_joint*foot_joint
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
  policy_file: runs/hopper_induction_trajectory_seed2/policy.bin
  pooled:
    episodes: 5
    return_mean: 1757.732876
    return_std: 452.5160961
    mean_x_velocity: 0.9551591136
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 1757.732876
        return_std: 452.5160961
        mean_x_velocity: 0.9551591136
        mean_length: 1000
        returns: [2252.529311, 937.5206461, 1649.056555, 1963.510672, 1986.047195]
        x_velocities: [1.278676265, 0.5669885954, 0.9553824623, 0.9645670995, 1.010181146]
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
return_ratio: 0.606893494
learned_return_gap: 103059.0438
correlation:
  pearson: 0.5359460093
  pearson_without_learner: 0.6239961328
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3376.673001, 488626.4578, 1000]
    - [expert_policy_rollouts, 2278.574177, -96635.70153, 1000]
    - [expert_policy_rollouts, 3329.538441, 482794.6082, 1000]
    - [expert_policy_rollouts, 3337.329445, 484779.692, 1000]
    - [expert_policy_rollouts, 3093.901403, 357133.4363, 1000]
    - [expert_policy_rollouts, 2153.162503, -229518.3656, 1000]
    - [expert_policy_rollouts, 2282.471357, -204867.0678, 1000]
    - [expert_policy_rollouts, 3341.770482, 482886.3759, 1000]
    - [expert_policy_rollouts, 3326.727627, 482183.5451, 1000]
    - [expert_policy_rollouts, 3355.139139, 487831.7545, 1000]
    - [expert_policy_rollouts, 1960.100934, -174762.9844, 1000]
    - [expert_policy_rollouts, 2185.099435, -216626.4586, 1000]
    - [expert_policy_rollouts, 1164.691329, -497590.2021, 1000]
    - [expert_policy_rollouts, 2442.455381, -86137.64613, 1000]
    - [expert_policy_rollouts, 2221.794183, -76157.79639, 1000]
    - [expert_policy_rollouts, 3195.925888, 242659.6148, 1000]
    - [expert_policy_rollouts, 1628.532155, -244177.3568, 1000]
    - [expert_policy_rollouts, 1652.902303, -517872.914, 1000]
    - [expert_policy_rollouts, 3424.772644, 487820.986, 1000]
    - [expert_policy_rollouts, 2252.969267, -166295.676, 1000]
    - [expert_policy_rollouts, 2760.611227, 27287.50272, 1000]
    - [expert_policy_rollouts, 2745.665769, 47231.28304, 1000]
    - [expert_policy_rollouts, 3339.678877, 482201.5777, 1000]
    - [expert_policy_rollouts, 3360.12172, 369591.8294, 1000]
    - [expert_policy_rollouts, 3311.968012, 480811.2012, 1000]
    - [expert_policy_rollouts, 3385.48181, 490437.2403, 1000]
    - [expert_policy_rollouts, 3359.814318, 484806.202, 1000]
    - [expert_policy_rollouts, 3353.994761, 321961.9611, 1000]
    - [expert_policy_rollouts, 3354.721754, 486170.8887, 1000]
    - [expert_policy_rollouts, 1970.421182, -186338.9356, 1000]
    - [expert_policy_rollouts, 1930.886887, -167636.775, 1000]
    - [expert_policy_rollouts, 3358.551798, 486123.6206, 1000]
    - [expert_policy_rollouts, 3353.835719, 486257.2952, 1000]
    - [expert_policy_rollouts, 3224.602785, 398183.0998, 1000]
    - [expert_policy_rollouts, 3300.719281, 375986.1245, 1000]
    - [expert_policy_rollouts, 3464.449671, 479531.1276, 1000]
    - [expert_policy_rollouts, 2813.686007, 78035.85708, 1000]
    - [expert_policy_rollouts, 3357.226103, 485144.7441, 1000]
    - [expert_policy_rollouts, 3359.154847, 485496.423, 1000]
    - [expert_policy_rollouts, 3380.636509, 486775.0269, 1000]
    - [expert_policy_rollouts, 2060.282849, -252473.8685, 1000]
    - [expert_policy_rollouts, 2859.716902, 112284.8284, 1000]
    - [expert_policy_rollouts, 2478.485975, 7038.877859, 1000]
    - [expert_policy_rollouts, 1892.086776, -133145.0289, 1000]
    - [expert_policy_rollouts, 2862.075432, 20817.21689, 1000]
    - [expert_policy_rollouts, 3367.811842, 486937.6267, 1000]
    - [expert_policy_rollouts, 1280.36026, -388834.7075, 1000]
    - [expert_policy_rollouts, 3336.548365, 483256.8472, 1000]
    - [expert_policy_rollouts, 2993.684184, 174973.2229, 1000]
    - [expert_policy_rollouts, 3318.432884, 483300.1209, 1000]
    - [non_expert_demos, 356.8176428, 43183.28494, 138]
    - [non_expert_demos, 524.5630916, 55127.32484, 175]
    - [non_expert_demos, 539.4126617, 59394.20706, 177]
    - [non_expert_demos, 16.02808935, 5129.85507, 23]
    - [non_expert_demos, 48.0373694, 15569.291, 69]
    - [non_expert_demos, 548.4131757, 58091.30268, 178]
    - [non_expert_demos, 549.3959249, 57413.85138, 181]
    - [non_expert_demos, 624.7874542, 71766.93258, 207]
    - [non_expert_demos, 549.0829718, 59689.06758, 179]
    - [non_expert_demos, 552.783422, 59772.95686, 178]
    - [non_expert_demos, 19.10565975, 5495.52491, 24]
    - [non_expert_demos, 39.56042605, 12335.29623, 55]
    - [non_expert_demos, 557.0191899, 58434.05512, 180]
    - [non_expert_demos, 558.5926988, 59640.31467, 180]
    - [non_expert_demos, 502.0277962, 49885.39591, 167]
    - [non_expert_demos, 573.8676708, 56790.80775, 184]
    - [non_expert_demos, 349.484184, 38758.52303, 137]
    - [non_expert_demos, 358.5263713, 42142.01274, 140]
    - [non_expert_demos, 542.6291692, 57970.32691, 177]
    - [non_expert_demos, 553.5837508, 59593.67966, 178]
    - [learner_rollouts, 2284.09587, 408910.0923, 1000]
    - [learner_rollouts, 2189.434108, 391818.1506, 1000]
    - [learner_rollouts, 2167.016083, 389517.0879, 1000]
    - [learner_rollouts, 2207.300979, 390916.5232, 1000]
    - [learner_rollouts, 2222.447285, 400177.9421, 1000]
    - [learner_rollouts, 2209.943488, 394195.7797, 1000]
    - [learner_rollouts, 2239.358443, 400730.5235, 1000]
    - [learner_rollouts, 2200.538046, 404819.0283, 1000]
    - [learner_rollouts, 1768.723599, 333470.0352, 1000]
    - [learner_rollouts, 2275.083576, 408685.5824, 1000]
    - [learner_rollouts, 2095.039865, 373685.358, 1000]
    - [learner_rollouts, 1862.777027, 303575.7522, 1000]
    - [learner_rollouts, 1881.323961, 355571.6735, 1000]
    - [learner_rollouts, 2311.718309, 407678.9761, 1000]
    - [learner_rollouts, 2256.445142, 399628.7817, 1000]
    - [learner_rollouts, 2012.912485, 370154.7892, 1000]
    - [learner_rollouts, 2101.829974, 383602.1242, 1000]
    - [learner_rollouts, 2106.594227, 379174.8226, 1000]
    - [learner_rollouts, 1866.610788, 342640.1571, 1000]
    - [learner_rollouts, 1840.703032, 315429.4479, 1000]
    - [learner_rollouts, 2197.766149, 394339.9639, 1000]
    - [learner_rollouts, 2224.156345, 398220.4472, 1000]
    - [learner_rollouts, 2292.648898, 408237.1777, 1000]
    - [learner_rollouts, 2129.283583, 378982.4799, 1000]
    - [learner_rollouts, 2197.890255, 391436.3959, 1000]
    - [learner_rollouts, 2137.866483, 380161.8768, 1000]
    - [learner_rollouts, 1935.90982, 360640.5931, 1000]
    - [learner_rollouts, 1979.520523, 361219.9171, 1000]
    - [learner_rollouts, 2278.570465, 405313.9037, 1000]
    - [learner_rollouts, 2176.057886, 397280.3677, 1000]
    - [learner_rollouts, 2170.369505, 388836.7231, 1000]
    - [learner_rollouts, 2094.468002, 379638.2175, 1000]
    - [learner_rollouts, 2237.084637, 399703.2719, 1000]
    - [learner_rollouts, 2127.535009, 380112.9109, 1000]
    - [learner_rollouts, 1083.15033, 170558.2135, 1000]
    - [learner_rollouts, 2169.109679, 392309.4164, 1000]
    - [learner_rollouts, 1915.58631, 339964.205, 1000]
    - [learner_rollouts, 2297.40566, 408999.3167, 1000]
    - [learner_rollouts, 2223.603007, 394764.472, 1000]
    - [learner_rollouts, 2224.318024, 397928.6679, 1000]
    - [learner_rollouts, 2184.160701, 393385.4702, 1000]
    - [learner_rollouts, 2213.578891, 392581.661, 1000]
    - [learner_rollouts, 2129.13753, 382100.7539, 1000]
    - [learner_rollouts, 2321.269767, 411774.6549, 1000]
    - [learner_rollouts, 2203.218685, 398578.4088, 1000]
    - [learner_rollouts, 2128.350026, 382987.2883, 1000]
    - [learner_rollouts, 2302.530615, 405956.7659, 1000]
    - [learner_rollouts, 2325.320162, 412656.3561, 1000]
    - [learner_rollouts, 2101.57748, 377929.1705, 1000]
    - [learner_rollouts, 2177.751466, 386812.5236, 1000]
    - [learner_rollouts, 2206.185554, 390732.9794, 1000]
    - [learner_rollouts, 1820.17427, 336517.6868, 1000]
    - [learner_rollouts, 1764.388427, 333438.6873, 1000]
    - [learner_rollouts, 2258.649539, 404926.9809, 1000]
    - [learner_rollouts, 1988.700773, 363173.9111, 1000]
    - [learner_rollouts, 2149.638289, 387104.6115, 1000]
    - [learner_rollouts, 2130.023052, 381405.9932, 1000]
    - [learner_rollouts, 2287.774142, 407093.6262, 1000]
    - [learner_rollouts, 2161.227702, 389818.2809, 1000]
    - [learner_rollouts, 2317.480644, 412018.3709, 1000]
    - [learner_rollouts, 1959.537797, 365194.191, 1000]
    - [learner_rollouts, 2124.972538, 384897.0086, 1000]
    - [learner_rollouts, 2200.679647, 391522.0945, 1000]
    - [learner_rollouts, 2278.40918, 341110.8254, 1000]
    - [learner_rollouts, 2099.363315, 379189.204, 1000]
    - [learner_rollouts, 1582.335303, -120488.9384, 1000]
    - [learner_rollouts, 1784.989331, 336696.5192, 1000]
    - [learner_rollouts, 2046.882862, 370949.3571, 1000]
    - [learner_rollouts, 2118.187632, 387018.7299, 1000]
    - [learner_rollouts, 2249.741451, 399916.9038, 1000]
    - [learner_rollouts, 2285.127892, 404977.7777, 1000]
    - [learner_rollouts, 1996.86942, 365550.7296, 1000]
    - [learner_rollouts, 2227.507235, 391449.8936, 1000]
    - [learner_rollouts, 2164.528249, 385628.7646, 1000]
    - [learner_rollouts, 2244.245046, 408464.0347, 1000]
    - [learner_rollouts, 2207.658914, 398336.8633, 1000]
    - [learner_rollouts, 2214.072149, 394401.5046, 1000]
    - [learner_rollouts, 2307.578069, 411402.4769, 1000]
    - [learner_rollouts, 2247.551709, 401396.8686, 1000]
    - [learner_rollouts, 1962.227997, 356833.3578, 1000]
wasserstein:
  w1: 0.4840875883
  w2: 0.5466920468
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 10.42511846

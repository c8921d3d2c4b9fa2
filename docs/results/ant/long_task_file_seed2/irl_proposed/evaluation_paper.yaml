# treward evaluate --reward runs/ant_long_ext_task_file_seed2/reward.yaml --policy runs/ant_long_ext_task_file_seed2/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -8.506*ankle_3_vel + 0.9435*ankle_4_vel - 539.4*ankle_3_vel^2 + 100.7*ankle_3_vel*ankle_4_vel - 116*ankle_3_vel^2*ankle_4_vel - 25.72*ankle_1 + 0.08927*torso_vz - 2.091*torso_wx - 5.843*ankle_1*torso_vz - 49.7*ankle_1*torso_wx + 63.62*torso_vz*torso_wx - 73.04*ankle_1*torso_vz*torso_wx + 53.51*torso_z - 0.1261*torso_z*torso_vz - 10.26*torso_z*torso_wx + 24.38*torso_z*torso_vz*torso_wx - 0.8671*hip_2 + 230.5*torso_vx - 11.43*hip_2*torso_vx - 19.91*torso_z*ankle_4_vel - 0.6759*torso_qw*hip_2*ankle_4 - 4.659*torso_qw*hip_2*ankle_3 + 5.472*torso_qw*hip_4*ankle_4 + 1.441*hip_4*ankle_4^2 + 8.28*torso_qw*hip_2*ankle_2 + 10.27*hip_2*ankle_4^2 - 4.036*torso_qw*ankle_3*hip_4 - 5.68*torso_qw*ankle_2*hip_4
reward_parameters: 28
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
  policy_file: runs/ant_long_ext_task_file_seed2/policy.bin
  pooled:
    episodes: 5
    return_mean: 2513.638526
    return_std: 27.31690781
    mean_x_velocity: 2.198244169
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 2513.638526
        return_std: 27.31690781
        mean_x_velocity: 2.198244169
        mean_length: 1000
        returns: [2536.761266, 2494.166781, 2546.707688, 2472.370994, 2518.1859]
        x_velocities: [2.238126336, 2.160665332, 2.246951743, 2.157297958, 2.188179474]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/ant_expert.bin
  pooled:
    episodes: 5
    return_mean: 4362.108686
    return_std: 152.3521516
    mean_x_velocity: 4.484587773
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 4362.108686
        return_std: 152.3521516
        mean_x_velocity: 4.484587773
        mean_length: 1000
        returns: [4469.453649, 4083.194095, 4364.708893, 4367.670946, 4525.515848]
        x_velocities: [4.587168485, 4.203450928, 4.475345429, 4.496114976, 4.660859047]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 150
  return_mean: 4082.627527
  return_std: 942.6007656
expert_reference: expert_demos
expert_return: 4082.627527
return_ratio: 0.6156913676
learned_return_gap: 34732.29246
correlation:
  pearson: 0.9909664793
  pearson_without_learner: 0.9961887757
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 104044.1581, 1000]
    - [expert_policy_rollouts, 4069.085201, 92953.03899, 1000]
    - [expert_policy_rollouts, 4466.268593, 100243.5134, 1000]
    - [expert_policy_rollouts, 4616.9704, 104430.5787, 1000]
    - [expert_policy_rollouts, 4462.268195, 99848.90043, 1000]
    - [expert_policy_rollouts, 4257.440553, 96910.05908, 1000]
    - [expert_policy_rollouts, 4619.037987, 103517.7391, 1000]
    - [expert_policy_rollouts, 4612.49619, 103259.7982, 1000]
    - [expert_policy_rollouts, 4530.145487, 101961.5059, 1000]
    - [expert_policy_rollouts, 4289.379547, 96870.1195, 1000]
    - [expert_policy_rollouts, 4484.455314, 101115.7213, 1000]
    - [expert_policy_rollouts, 4718.360772, 105607.9784, 1000]
    - [expert_policy_rollouts, 1652.869029, 31263.90144, 1000]
    - [expert_policy_rollouts, 4364.07619, 98311.95159, 1000]
    - [expert_policy_rollouts, 4312.233515, 98175.94124, 1000]
    - [expert_policy_rollouts, 4344.440161, 98482.58974, 1000]
    - [expert_policy_rollouts, 4411.372583, 99644.42665, 1000]
    - [expert_policy_rollouts, 4643.455105, 103909.4191, 1000]
    - [expert_policy_rollouts, 4459.851667, 100734.8116, 1000]
    - [expert_policy_rollouts, 4601.949527, 102460.2302, 1000]
    - [expert_policy_rollouts, 4441.343103, 99398.33983, 1000]
    - [expert_policy_rollouts, 1277.101644, 19625.68406, 1000]
    - [expert_policy_rollouts, 4156.022265, 95163.77186, 1000]
    - [expert_policy_rollouts, 3389.34695, 71395.12554, 1000]
    - [expert_policy_rollouts, 4432.937146, 100228.7006, 1000]
    - [expert_policy_rollouts, 4652.391334, 103859.1075, 1000]
    - [expert_policy_rollouts, 1010.821529, 13839.96032, 1000]
    - [expert_policy_rollouts, 4433.250959, 99831.67741, 1000]
    - [expert_policy_rollouts, 4094.084297, 93635.55821, 1000]
    - [expert_policy_rollouts, 444.3483421, 18368.06509, 1000]
    - [expert_policy_rollouts, 4540.199873, 101928.5493, 1000]
    - [expert_policy_rollouts, 4416.78171, 99293.95392, 1000]
    - [expert_policy_rollouts, 4461.865316, 100685.9304, 1000]
    - [expert_policy_rollouts, 4540.590248, 101422.6689, 1000]
    - [expert_policy_rollouts, 4449.174856, 101040.1306, 1000]
    - [expert_policy_rollouts, 4448.870466, 100093.2868, 1000]
    - [expert_policy_rollouts, 4274.71491, 96794.22755, 1000]
    - [expert_policy_rollouts, 4430.16955, 99890.10156, 1000]
    - [expert_policy_rollouts, 4200.811188, 95545.31371, 1000]
    - [expert_policy_rollouts, 4451.323994, 100510.7198, 1000]
    - [expert_policy_rollouts, 4276.818287, 97340.75741, 1000]
    - [expert_policy_rollouts, 4401.359936, 99216.19185, 1000]
    - [expert_policy_rollouts, 4199.009764, 95899.07458, 1000]
    - [expert_policy_rollouts, 4623.23815, 103649.7212, 1000]
    - [expert_policy_rollouts, 4536.825867, 101831.768, 1000]
    - [expert_policy_rollouts, 4462.352222, 100449.3311, 1000]
    - [expert_policy_rollouts, 4524.842645, 101205.063, 1000]
    - [expert_policy_rollouts, 4264.799302, 95871.41646, 1000]
    - [expert_policy_rollouts, 2949.879662, 61088.22041, 1000]
    - [expert_policy_rollouts, 4414.216822, 99549.71479, 1000]
    - [non_expert_demos, 560.291428, 9810.146132, 1000]
    - [non_expert_demos, 851.0480317, 4565.660264, 1000]
    - [non_expert_demos, 295.8808268, 7260.045106, 1000]
    - [non_expert_demos, 841.5335258, 4523.198474, 1000]
    - [non_expert_demos, 851.8970256, 4789.54333, 1000]
    - [non_expert_demos, 852.7809493, 4695.753516, 1000]
    - [non_expert_demos, 451.744037, 7763.274953, 1000]
    - [non_expert_demos, 824.6002671, 5032.347964, 1000]
    - [non_expert_demos, 842.6573053, 4757.768839, 1000]
    - [non_expert_demos, 825.3701471, 4714.004403, 1000]
    - [non_expert_demos, 839.8825528, 4904.605744, 1000]
    - [non_expert_demos, 813.6113791, 4587.256022, 1000]
    - [non_expert_demos, 829.7060302, 4558.078892, 1000]
    - [non_expert_demos, 846.6551972, 4526.547866, 1000]
    - [non_expert_demos, 817.6618984, 4548.837258, 1000]
    - [non_expert_demos, 845.9031692, 4974.548199, 1000]
    - [non_expert_demos, 845.2692949, 4397.830402, 1000]
    - [non_expert_demos, 821.2874739, 4338.005952, 1000]
    - [non_expert_demos, 829.1927565, 4487.239618, 1000]
    - [non_expert_demos, 845.245289, 4598.51422, 1000]
    - [learner_rollouts, 2488.677809, 56539.58552, 1000]
    - [learner_rollouts, 2611.433067, 59156.3528, 1000]
    - [learner_rollouts, 2466.997082, 56567.36288, 1000]
    - [learner_rollouts, 2341.88102, 53866.08742, 1000]
    - [learner_rollouts, 728.1614983, 9514.53177, 1000]
    - [learner_rollouts, 1421.412956, 31233.25765, 1000]
    - [learner_rollouts, 2309.596212, 53954.19067, 1000]
    - [learner_rollouts, 2315.940111, 53942.30008, 1000]
    - [learner_rollouts, 2596.007866, 59560.30744, 1000]
    - [learner_rollouts, 1911.859962, 41048.54877, 1000]
    - [learner_rollouts, 2563.181875, 58097.42656, 1000]
    - [learner_rollouts, 2419.389872, 55830.60653, 1000]
    - [learner_rollouts, 2399.696423, 54450.97677, 1000]
    - [learner_rollouts, 2449.656319, 56458.4807, 1000]
    - [learner_rollouts, 2500.405503, 57241.83274, 1000]
    - [learner_rollouts, 2419.028284, 55884.52401, 1000]
    - [learner_rollouts, 2465.336339, 56673.12072, 1000]
    - [learner_rollouts, 2548.867849, 58044.96924, 1000]
    - [learner_rollouts, 2372.817016, 54785.96947, 1000]
    - [learner_rollouts, 2383.629444, 55425.6527, 1000]
    - [learner_rollouts, 2417.140055, 55792.02439, 1000]
    - [learner_rollouts, 2550.907539, 58081.90174, 1000]
    - [learner_rollouts, 2427.426273, 55709.91316, 1000]
    - [learner_rollouts, 2561.704563, 57944.51986, 1000]
    - [learner_rollouts, 2378.99451, 55516.96652, 1000]
    - [learner_rollouts, 2545.033622, 58079.6149, 1000]
    - [learner_rollouts, 595.3653474, 6197.890411, 1000]
    - [learner_rollouts, 2517.45817, 57765.09967, 1000]
    - [learner_rollouts, 2544.373616, 58025.19679, 1000]
    - [learner_rollouts, 243.2864118, 3984.216389, 1000]
    - [learner_rollouts, 2044.102441, 47099.75924, 1000]
    - [learner_rollouts, 896.1402712, 12088.22033, 1000]
    - [learner_rollouts, 2399.109262, 55508.47805, 1000]
    - [learner_rollouts, 431.2073027, 18240.9269, 1000]
    - [learner_rollouts, 1878.743051, 42772.09436, 1000]
    - [learner_rollouts, 1141.996883, 27102.24075, 1000]
    - [learner_rollouts, 2379.189233, 54701.11529, 1000]
    - [learner_rollouts, 2496.298023, 57188.23297, 1000]
    - [learner_rollouts, 2485.364003, 57495.36901, 1000]
    - [learner_rollouts, 580.9145543, 6521.404205, 1000]
    - [learner_rollouts, 1916.678881, 48267.25736, 1000]
    - [learner_rollouts, 2383.755309, 54927.63928, 1000]
    - [learner_rollouts, 2492.42028, 57437.28866, 1000]
    - [learner_rollouts, 741.9680507, 12881.79624, 1000]
    - [learner_rollouts, 2419.973049, 56121.62319, 1000]
    - [learner_rollouts, 2394.932958, 55249.90002, 1000]
    - [learner_rollouts, 2439.987853, 55620.41895, 1000]
    - [learner_rollouts, 1200.468085, 21759.10254, 1000]
    - [learner_rollouts, 2093.908883, 47565.8984, 1000]
    - [learner_rollouts, 2436.360282, 56057.61501, 1000]
    - [learner_rollouts, 2093.83498, 48976.36835, 1000]
    - [learner_rollouts, 682.7385356, 12037.27286, 1000]
    - [learner_rollouts, 2478.971431, 56436.1958, 1000]
    - [learner_rollouts, 2518.461938, 57479.46701, 1000]
    - [learner_rollouts, 401.8602877, 6080.544884, 1000]
    - [learner_rollouts, 556.5978584, 11923.12853, 1000]
    - [learner_rollouts, 2554.19717, 58172.46902, 1000]
    - [learner_rollouts, 986.2170916, 18008.82084, 1000]
    - [learner_rollouts, 2433.162735, 56639.88917, 1000]
    - [learner_rollouts, 1981.942903, 47846.67276, 1000]
    - [learner_rollouts, 2386.882593, 55090.51906, 1000]
    - [learner_rollouts, 2411.941629, 55688.94155, 1000]
    - [learner_rollouts, 2176.435955, 53963.67354, 1000]
    - [learner_rollouts, 2377.646653, 54852.98718, 1000]
    - [learner_rollouts, 1177.70808, 22701.2499, 1000]
    - [learner_rollouts, 2420.142612, 55857.61113, 1000]
    - [learner_rollouts, 2586.55765, 59217.11225, 1000]
    - [learner_rollouts, 2547.998569, 58060.13846, 1000]
    - [learner_rollouts, 2441.128965, 56083.82588, 1000]
    - [learner_rollouts, 2420.213152, 55520.75878, 1000]
    - [learner_rollouts, 1623.930682, 36987.20688, 1000]
    - [learner_rollouts, 2173.279935, 49710.66492, 1000]
    - [learner_rollouts, 2500.752208, 57338.17681, 1000]
    - [learner_rollouts, 2300.51438, 54573.84998, 1000]
    - [learner_rollouts, 2438.15344, 56559.13845, 1000]
    - [learner_rollouts, 2543.314045, 57502.10933, 1000]
    - [learner_rollouts, 2450.285542, 56380.35854, 1000]
    - [learner_rollouts, 2519.179288, 57287.00594, 1000]
    - [learner_rollouts, 2565.11249, 58736.6357, 1000]
    - [learner_rollouts, 2082.792455, 49273.52569, 1000]
wasserstein:
  w1: 1.453580065
  w2: 1.46555729
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 41.76711774

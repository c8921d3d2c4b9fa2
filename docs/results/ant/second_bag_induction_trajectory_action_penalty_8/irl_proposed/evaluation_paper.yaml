# treward evaluate --reward runs/ant_second_bag_induction_trajectory_action_penalty_8/reward.yaml --policy runs/ant_second_bag_induction_trajectory_action_penalty_8/policy.bin --bag bags/ant_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: 1.057*hip_4 + 146.8*torso_vx + 0.2479*torso_wx + 11.05*hip_4*torso_vx - 55.25*hip_4*torso_wx + 4.665*torso_vx*torso_wx - 197*hip_4*torso_vx*torso_wx + 0.4218*torso_qx + 0.4077*hip_4_vel + 100.9*torso_qx*torso_vx + 107.2*torso_qx*hip_4_vel - 6.205*torso_vx*hip_4_vel + 1406*torso_qx*torso_vx*hip_4_vel + 246.6*torso_vx^2 + 20.33*hip_4*torso_vx^2 - 35.93*torso_qz - 12.64*torso_qx*torso_qz - 3.928*torso_qz*hip_4_vel - 920.7*torso_qx*torso_qz*hip_4_vel + 404.8*torso_vx^3 - 3.263*torso_qz^2*hip_4 - 10.43*torso_qz^2*hip_2 + 13.38*torso_qw*torso_qz*hip_2 + 17.31*torso_qz^2*hip_3 - 12.34*torso_qz*hip_2*hip_3 + 2.202*torso_qz*hip_2*ankle_2 + 53.48*torso_qz^2*ankle_2 + 22.19*torso_qz^3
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
  policy_file: runs/ant_second_bag_induction_trajectory_action_penalty_8/policy.bin
  pooled:
    episodes: 5
    return_mean: 1269.219622
    return_std: 919.4587336
    mean_x_velocity: 1.531677616
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 1269.219622
        return_std: 919.4587336
        mean_x_velocity: 1.531677616
        mean_length: 1000
        returns: [1852.703655, -336.6322276, 1471.063606, 2361.550949, 997.41213]
        x_velocities: [2.033827851, 0.1409728504, 1.52496375, 2.566823965, 1.391799663]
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
  return_mean: 3968.316287
  return_std: 1100.769104
expert_reference: expert_demos
expert_return: 3968.316287
return_ratio: 0.319838322
learned_return_gap: 74761.67568
correlation:
  pearson: 0.9880550955
  pearson_without_learner: 0.9956839717
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 133606.3044, 1000]
    - [expert_policy_rollouts, 4069.085201, 112667.7179, 1000]
    - [expert_policy_rollouts, 4466.268593, 125810.5084, 1000]
    - [expert_policy_rollouts, 4616.9704, 134213.0351, 1000]
    - [expert_policy_rollouts, 4462.268195, 124409.7652, 1000]
    - [expert_policy_rollouts, 4257.440553, 117105.0727, 1000]
    - [expert_policy_rollouts, 4619.037987, 132741.2776, 1000]
    - [expert_policy_rollouts, 4612.49619, 132032.9606, 1000]
    - [expert_policy_rollouts, 4530.145487, 130331.7667, 1000]
    - [expert_policy_rollouts, 4289.379547, 119689.4604, 1000]
    - [expert_policy_rollouts, 4484.455314, 127956.2512, 1000]
    - [expert_policy_rollouts, 4718.360772, 136572.8018, 1000]
    - [expert_policy_rollouts, 1652.869029, 36922.69821, 1000]
    - [expert_policy_rollouts, 4364.07619, 122040.2916, 1000]
    - [expert_policy_rollouts, 4312.233515, 122931.7488, 1000]
    - [expert_policy_rollouts, 4344.440161, 119566.1059, 1000]
    - [expert_policy_rollouts, 4411.372583, 125486.3726, 1000]
    - [expert_policy_rollouts, 4643.455105, 133550.7967, 1000]
    - [expert_policy_rollouts, 4459.851667, 126181.4795, 1000]
    - [expert_policy_rollouts, 4601.949527, 130039.5688, 1000]
    - [expert_policy_rollouts, 4441.343103, 123706.0294, 1000]
    - [expert_policy_rollouts, 1277.101644, 23599.41904, 1000]
    - [expert_policy_rollouts, 4156.022265, 117650.8144, 1000]
    - [expert_policy_rollouts, 3389.34695, 90649.02946, 1000]
    - [expert_policy_rollouts, 4432.937146, 125000.7761, 1000]
    - [expert_policy_rollouts, 4652.391334, 133589.2358, 1000]
    - [expert_policy_rollouts, 1010.821529, 16482.45986, 1000]
    - [expert_policy_rollouts, 4433.250959, 124964.7896, 1000]
    - [expert_policy_rollouts, 4094.084297, 113666.8932, 1000]
    - [expert_policy_rollouts, 444.3483421, 27124.38751, 1000]
    - [expert_policy_rollouts, 4540.199873, 127999.8249, 1000]
    - [expert_policy_rollouts, 4416.78171, 121033.6986, 1000]
    - [expert_policy_rollouts, 4461.865316, 125735.1992, 1000]
    - [expert_policy_rollouts, 4540.590248, 129020.1884, 1000]
    - [expert_policy_rollouts, 4449.174856, 127678.3111, 1000]
    - [expert_policy_rollouts, 4448.870466, 124935.1434, 1000]
    - [expert_policy_rollouts, 4274.71491, 118972.3494, 1000]
    - [expert_policy_rollouts, 4430.16955, 123465.7067, 1000]
    - [expert_policy_rollouts, 4200.811188, 115225.1397, 1000]
    - [expert_policy_rollouts, 4451.323994, 125409.9798, 1000]
    - [expert_policy_rollouts, 4276.818287, 120807.6249, 1000]
    - [expert_policy_rollouts, 4401.359936, 123544.996, 1000]
    - [expert_policy_rollouts, 4199.009764, 117306.7906, 1000]
    - [expert_policy_rollouts, 4623.23815, 132970.1521, 1000]
    - [expert_policy_rollouts, 4536.825867, 128731.7576, 1000]
    - [expert_policy_rollouts, 4462.352222, 125731.2196, 1000]
    - [expert_policy_rollouts, 4524.842645, 127323.4884, 1000]
    - [expert_policy_rollouts, 4264.799302, 117894.6413, 1000]
    - [expert_policy_rollouts, 2949.879662, 77195.75645, 1000]
    - [expert_policy_rollouts, 4414.216822, 124259.0091, 1000]
    - [non_expert_demos, 2.920107101, 71.28798634, 11]
    - [non_expert_demos, 492.0856406, -1488.805838, 1000]
    - [non_expert_demos, 840.5206635, 4841.092345, 1000]
    - [non_expert_demos, 833.5613407, 1938.631224, 1000]
    - [non_expert_demos, 455.6044959, -1375.749115, 1000]
    - [non_expert_demos, 833.5950364, 7857.74285, 1000]
    - [non_expert_demos, 397.9001417, -1930.817373, 1000]
    - [non_expert_demos, 846.5624085, 5397.213722, 1000]
    - [non_expert_demos, 812.4033605, 10914.16958, 1000]
    - [non_expert_demos, 848.79412, 4274.173831, 1000]
    - [non_expert_demos, 845.7305899, -256.6987932, 1000]
    - [non_expert_demos, 264.2317075, -19.2614887, 1000]
    - [non_expert_demos, 525.3138227, -2947.157972, 1000]
    - [non_expert_demos, 846.1237607, 5614.642487, 1000]
    - [non_expert_demos, 289.605519, -987.5797892, 1000]
    - [non_expert_demos, 846.2580979, -173.4501089, 1000]
    - [non_expert_demos, 847.4106303, 2440.491248, 1000]
    - [non_expert_demos, 858.2519544, 2671.58755, 1000]
    - [non_expert_demos, 367.5925169, -5426.488429, 1000]
    - [non_expert_demos, 803.1340551, 12464.82759, 1000]
    - [learner_rollouts, 542.7282114, 18094.89834, 1000]
    - [learner_rollouts, 1536.014005, 35132.9545, 1000]
    - [learner_rollouts, 2498.605118, 66288.72139, 1000]
    - [learner_rollouts, 2653.776175, 71044.69288, 1000]
    - [learner_rollouts, 2310.07098, 61037.09572, 1000]
    - [learner_rollouts, 2508.932495, 65047.85038, 1000]
    - [learner_rollouts, 460.8208609, 15197.47284, 1000]
    - [learner_rollouts, 244.2779355, 10999.57322, 1000]
    - [learner_rollouts, 2355.639873, 60414.59306, 1000]
    - [learner_rollouts, 2707.079939, 71165.4464, 1000]
    - [learner_rollouts, 2313.653792, 61269.81809, 1000]
    - [learner_rollouts, 2600.827173, 70470.04103, 1000]
    - [learner_rollouts, 234.3209115, 59.89994415, 1000]
    - [learner_rollouts, 2522.389339, 66568.17589, 1000]
    - [learner_rollouts, -45.77694129, 7735.232519, 1000]
    - [learner_rollouts, 2380.977841, 62756.41636, 1000]
    - [learner_rollouts, 2478.331596, 65217.42564, 1000]
    - [learner_rollouts, 2057.57737, 51723.26403, 1000]
    - [learner_rollouts, 2446.523337, 65152.32138, 1000]
    - [learner_rollouts, -604.8782675, 10251.99614, 1000]
    - [learner_rollouts, 2240.694223, 58844.04085, 1000]
    - [learner_rollouts, 2405.173734, 63377.53581, 1000]
    - [learner_rollouts, 2496.822527, 66513.99791, 1000]
    - [learner_rollouts, 840.2194754, 17349.98178, 1000]
    - [learner_rollouts, 2602.962466, 67491.76962, 1000]
    - [learner_rollouts, 2206.249502, 57723.43259, 1000]
    - [learner_rollouts, 81.97866353, 9465.540652, 1000]
    - [learner_rollouts, 2613.008918, 68815.85912, 1000]
    - [learner_rollouts, 2516.516164, 67555.37929, 1000]
    - [learner_rollouts, 1947.057726, 53711.98928, 1000]
    - [learner_rollouts, 1346.763192, 34466.61778, 1000]
    - [learner_rollouts, 2438.003174, 64366.02629, 1000]
    - [learner_rollouts, 522.5267952, 14207.03893, 1000]
    - [learner_rollouts, 530.614287, 9810.422261, 1000]
    - [learner_rollouts, 2338.955969, 61036.09155, 1000]
    - [learner_rollouts, 2171.319693, 54828.84458, 1000]
    - [learner_rollouts, -348.6338438, -375.8329875, 1000]
    - [learner_rollouts, 2686.039298, 71970.4815, 1000]
    - [learner_rollouts, 446.7564896, 13155.43951, 1000]
    - [learner_rollouts, 2486.700157, 64741.89298, 1000]
    - [learner_rollouts, 2469.540241, 64248.07062, 1000]
    - [learner_rollouts, 2242.236134, 56148.96409, 1000]
    - [learner_rollouts, 657.4815155, 13199.87851, 1000]
    - [learner_rollouts, 2368.566323, 60444.12156, 1000]
    - [learner_rollouts, 2402.682644, 61686.95869, 1000]
    - [learner_rollouts, 2290.535024, 58574.79619, 1000]
    - [learner_rollouts, 757.5200352, 21250.51556, 1000]
    - [learner_rollouts, 2280.00197, 59611.92779, 1000]
    - [learner_rollouts, 323.4103391, 8034.451738, 1000]
    - [learner_rollouts, 2044.742141, 55764.58796, 1000]
    - [learner_rollouts, 2328.800982, 61046.98386, 1000]
    - [learner_rollouts, 251.9327106, 3277.595888, 1000]
    - [learner_rollouts, 913.7918564, 16703.75767, 1000]
    - [learner_rollouts, 2387.375776, 62705.71852, 1000]
    - [learner_rollouts, 2480.819602, 64729.17155, 1000]
    - [learner_rollouts, 66.43652025, 10471.84546, 1000]
    - [learner_rollouts, 1724.199721, 48626.36733, 1000]
    - [learner_rollouts, 2656.341806, 71433.28582, 1000]
    - [learner_rollouts, 908.17174, 19917.38744, 1000]
    - [learner_rollouts, 2390.392239, 61595.5318, 1000]
    - [learner_rollouts, 2347.174765, 60820.36888, 1000]
    - [learner_rollouts, 1517.944513, 37572.20185, 1000]
    - [learner_rollouts, -17.32089681, 10069.51824, 1000]
    - [learner_rollouts, 2083.811351, 54930.90092, 1000]
    - [learner_rollouts, 366.7478889, 20576.17078, 1000]
    - [learner_rollouts, 2357.820065, 62216.14819, 1000]
    - [learner_rollouts, 276.1500115, 12564.84817, 1000]
    - [learner_rollouts, 2374.806734, 63656.45594, 1000]
    - [learner_rollouts, -23.8830961, 3100.773054, 1000]
    - [learner_rollouts, 2666.376765, 71375.50896, 1000]
    - [learner_rollouts, -142.711207, 5154.698499, 1000]
    - [learner_rollouts, 328.1315532, 21330.04105, 1000]
    - [learner_rollouts, 2494.824058, 66089.68404, 1000]
    - [learner_rollouts, 2209.287936, 60632.89096, 1000]
    - [learner_rollouts, 1584.5436, 40033.57297, 1000]
    - [learner_rollouts, 986.4128867, 29808.79855, 1000]
    - [learner_rollouts, 889.7889771, 30949.07457, 1000]
    - [learner_rollouts, 2120.463138, 54282.8466, 1000]
    - [learner_rollouts, 2512.9943, 67688.12403, 1000]
    - [learner_rollouts, 1776.945103, 46402.66813, 1000]
wasserstein:
  w1: 0.9832885257
  w2: 1.102909976
  states_per_set: 1000
  expert_states_available: 138781
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 42.19057643

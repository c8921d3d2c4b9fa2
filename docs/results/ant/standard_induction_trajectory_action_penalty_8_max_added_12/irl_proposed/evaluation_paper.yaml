# treward evaluate --reward runs/ant_standard_induction_trajectory_action_penalty_8_max_added_12/reward.yaml --policy runs/ant_standard_induction_trajectory_action_penalty_8_max_added_12/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -4.212*ankle_3_vel + 0.4885*ankle_4_vel - 176.1*ankle_3_vel^2 + 110.7*ankle_3_vel*ankle_4_vel - 53.34*ankle_3_vel^2*ankle_4_vel - 11.21*ankle_1 + 0.08933*torso_vz + 0.3358*torso_wx + 7.481*ankle_1*torso_vz - 3.341*ankle_1*torso_wx + 120.2*torso_vz*torso_wx + 302.9*ankle_1*torso_vz*torso_wx + 53.72*torso_z + 0.06707*torso_z*torso_vz + 0.9109*torso_z*torso_wx + 318.4*torso_z*torso_vz*torso_wx - 1.496*hip_2 + 154.9*torso_vx - 8.708*hip_2*torso_vx - 11.7*torso_z*ankle_4_vel + 215.3*torso_qz*ankle_2_vel^2 - 386*ankle_4*ankle_2_vel^2 - 5.946*torso_qw*hip_2*ankle_4 - 0.8681*torso_qw*hip_4*ankle_4 - 3.271*hip_4*ankle_4^2 - 4.459*torso_qw*ankle_3*hip_4 - 7.105*torso_qw*ankle_2*hip_4 - 2.784*hip_2*ankle_4^2 + 1.4*torso_qw*hip_2*ankle_3 + 4.998*torso_qw*hip_2*ankle_2 - 6.526*torso_z*hip_2*ankle_4 - 4.851*torso_qw*ankle_1*hip_2
reward_parameters: 32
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
  policy_file: runs/ant_standard_induction_trajectory_action_penalty_8_max_added_12/policy.bin
  pooled:
    episodes: 5
    return_mean: 1988.119267
    return_std: 255.5692741
    mean_x_velocity: 1.549740086
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 1988.119267
        return_std: 255.5692741
        mean_x_velocity: 1.549740086
        mean_length: 1000
        returns: [2076.796029, 2152.301319, 2130.763737, 2101.173097, 1479.56215]
        x_velocities: [1.650859092, 1.744346206, 1.693400222, 1.693295365, 0.9667995426]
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
return_ratio: 0.4869705241
learned_return_gap: 30396.00642
correlation:
  pearson: 0.979903776
  pearson_without_learner: 0.9956923103
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 81357.78224, 1000]
    - [expert_policy_rollouts, 4069.085201, 73696.66071, 1000]
    - [expert_policy_rollouts, 4466.268593, 77658.99957, 1000]
    - [expert_policy_rollouts, 4616.9704, 81799.30065, 1000]
    - [expert_policy_rollouts, 4462.268195, 77707.94052, 1000]
    - [expert_policy_rollouts, 4257.440553, 76100.15559, 1000]
    - [expert_policy_rollouts, 4619.037987, 81041.90603, 1000]
    - [expert_policy_rollouts, 4612.49619, 80894.51307, 1000]
    - [expert_policy_rollouts, 4530.145487, 79779.44967, 1000]
    - [expert_policy_rollouts, 4289.379547, 76401.60743, 1000]
    - [expert_policy_rollouts, 4484.455314, 78857.88812, 1000]
    - [expert_policy_rollouts, 4718.360772, 81853.68961, 1000]
    - [expert_policy_rollouts, 1652.869029, 26498.86621, 1000]
    - [expert_policy_rollouts, 4364.07619, 77848.23215, 1000]
    - [expert_policy_rollouts, 4312.233515, 77745.94557, 1000]
    - [expert_policy_rollouts, 4344.440161, 76958.89181, 1000]
    - [expert_policy_rollouts, 4411.372583, 78435.51281, 1000]
    - [expert_policy_rollouts, 4643.455105, 81110.89965, 1000]
    - [expert_policy_rollouts, 4459.851667, 78789.95658, 1000]
    - [expert_policy_rollouts, 4601.949527, 79167.01512, 1000]
    - [expert_policy_rollouts, 4441.343103, 76827.60767, 1000]
    - [expert_policy_rollouts, 1277.101644, 17850.6754, 1000]
    - [expert_policy_rollouts, 4156.022265, 74935.33743, 1000]
    - [expert_policy_rollouts, 3389.34695, 57558.39892, 1000]
    - [expert_policy_rollouts, 4432.937146, 78431.01261, 1000]
    - [expert_policy_rollouts, 4652.391334, 80464.48604, 1000]
    - [expert_policy_rollouts, 1010.821529, 14794.37142, 1000]
    - [expert_policy_rollouts, 4433.250959, 77839.47803, 1000]
    - [expert_policy_rollouts, 4094.084297, 73280.19273, 1000]
    - [expert_policy_rollouts, 444.3483421, 19752.98007, 1000]
    - [expert_policy_rollouts, 4540.199873, 79869.37266, 1000]
    - [expert_policy_rollouts, 4416.78171, 77103.23019, 1000]
    - [expert_policy_rollouts, 4461.865316, 78932.5896, 1000]
    - [expert_policy_rollouts, 4540.590248, 79626.65171, 1000]
    - [expert_policy_rollouts, 4449.174856, 79209.30896, 1000]
    - [expert_policy_rollouts, 4448.870466, 78571.90591, 1000]
    - [expert_policy_rollouts, 4274.71491, 76117.70701, 1000]
    - [expert_policy_rollouts, 4430.16955, 78410.21417, 1000]
    - [expert_policy_rollouts, 4200.811188, 74627.32167, 1000]
    - [expert_policy_rollouts, 4451.323994, 78769.82047, 1000]
    - [expert_policy_rollouts, 4276.818287, 76796.14964, 1000]
    - [expert_policy_rollouts, 4401.359936, 77465.71688, 1000]
    - [expert_policy_rollouts, 4199.009764, 75191.43959, 1000]
    - [expert_policy_rollouts, 4623.23815, 80475.39142, 1000]
    - [expert_policy_rollouts, 4536.825867, 79583.54463, 1000]
    - [expert_policy_rollouts, 4462.352222, 78274.90358, 1000]
    - [expert_policy_rollouts, 4524.842645, 78359.62652, 1000]
    - [expert_policy_rollouts, 4264.799302, 75278.77575, 1000]
    - [expert_policy_rollouts, 2949.879662, 49615.35972, 1000]
    - [expert_policy_rollouts, 4414.216822, 78350.60108, 1000]
    - [non_expert_demos, 560.291428, 10472.13652, 1000]
    - [non_expert_demos, 851.0480317, 8943.364891, 1000]
    - [non_expert_demos, 295.8808268, 12575.98675, 1000]
    - [non_expert_demos, 841.5335258, 8899.485092, 1000]
    - [non_expert_demos, 851.8970256, 9030.571087, 1000]
    - [non_expert_demos, 852.7809493, 8983.057562, 1000]
    - [non_expert_demos, 451.744037, 12610.84082, 1000]
    - [non_expert_demos, 824.6002671, 9276.897257, 1000]
    - [non_expert_demos, 842.6573053, 8978.525672, 1000]
    - [non_expert_demos, 825.3701471, 9293.744103, 1000]
    - [non_expert_demos, 839.8825528, 9377.157692, 1000]
    - [non_expert_demos, 813.6113791, 9218.540371, 1000]
    - [non_expert_demos, 829.7060302, 9147.974983, 1000]
    - [non_expert_demos, 846.6551972, 8914.452023, 1000]
    - [non_expert_demos, 817.6618984, 8997.601918, 1000]
    - [non_expert_demos, 845.9031692, 9318.921816, 1000]
    - [non_expert_demos, 845.2692949, 8688.969684, 1000]
    - [non_expert_demos, 821.2874739, 8728.984568, 1000]
    - [non_expert_demos, 829.1927565, 8975.222604, 1000]
    - [non_expert_demos, 845.245289, 9011.042666, 1000]
    - [learner_rollouts, 2068.691515, 44517.05564, 1000]
    - [learner_rollouts, 560.7482864, 12937.34071, 1000]
    - [learner_rollouts, 889.1878991, 13043.55359, 1000]
    - [learner_rollouts, 1113.253012, 19774.05812, 1000]
    - [learner_rollouts, 1412.438704, 27822.61562, 1000]
    - [learner_rollouts, 2037.311313, 43849.68837, 1000]
    - [learner_rollouts, 2157.894124, 45249.62417, 1000]
    - [learner_rollouts, 2067.802718, 45115.08233, 1000]
    - [learner_rollouts, 2121.087336, 44714.72255, 1000]
    - [learner_rollouts, 2217.129657, 45953.98052, 1000]
    - [learner_rollouts, 2145.904926, 45421.05574, 1000]
    - [learner_rollouts, 2076.182195, 44502.70144, 1000]
    - [learner_rollouts, 2057.134253, 43954.83081, 1000]
    - [learner_rollouts, 1043.180413, 17137.13385, 1000]
    - [learner_rollouts, 2030.563953, 43564.31675, 1000]
    - [learner_rollouts, 2061.755097, 43574.09079, 1000]
    - [learner_rollouts, 2150.180996, 44980.82724, 1000]
    - [learner_rollouts, 2112.030054, 44627.37308, 1000]
    - [learner_rollouts, 2100.518276, 45417.58157, 1000]
    - [learner_rollouts, 939.4933403, 16577.00082, 1000]
    - [learner_rollouts, 2023.463364, 43686.75111, 1000]
    - [learner_rollouts, 689.6555217, 7817.627252, 1000]
    - [learner_rollouts, 1374.558259, 28359.40686, 1000]
    - [learner_rollouts, 2053.042388, 44117.38182, 1000]
    - [learner_rollouts, 2046.693161, 44130.91847, 1000]
    - [learner_rollouts, 1988.687484, 43182.27121, 1000]
    - [learner_rollouts, 2092.517753, 45423.60805, 1000]
    - [learner_rollouts, 2114.811976, 45170.18441, 1000]
    - [learner_rollouts, 2097.918746, 45030.68421, 1000]
    - [learner_rollouts, 2091.765695, 44837.92308, 1000]
    - [learner_rollouts, 2028.156556, 44031.60954, 1000]
    - [learner_rollouts, 2147.523264, 44908.20906, 1000]
    - [learner_rollouts, 1357.39315, 28877.89039, 1000]
    - [learner_rollouts, 2208.825263, 45674.70913, 1000]
    - [learner_rollouts, 2156.116071, 44866.65009, 1000]
    - [learner_rollouts, 2053.61891, 44255.66363, 1000]
    - [learner_rollouts, 414.9910002, 10487.6429, 1000]
    - [learner_rollouts, 2039.109594, 43867.09355, 1000]
    - [learner_rollouts, 2164.46731, 45936.15239, 1000]
    - [learner_rollouts, 1198.067685, 24262.267, 1000]
    - [learner_rollouts, 2122.376422, 45257.95256, 1000]
    - [learner_rollouts, 2097.408472, 45033.07378, 1000]
    - [learner_rollouts, 1045.748633, 22446.14342, 1000]
    - [learner_rollouts, 2235.338637, 46531.74238, 1000]
    - [learner_rollouts, 1743.911448, 37422.30197, 1000]
    - [learner_rollouts, 2000.145998, 42917.69929, 1000]
    - [learner_rollouts, 1937.305995, 42852.23061, 1000]
    - [learner_rollouts, 2057.268401, 43385.62307, 1000]
    - [learner_rollouts, 2156.582201, 46251.46688, 1000]
    - [learner_rollouts, 715.7550986, 9365.986632, 1000]
    - [learner_rollouts, 1095.815744, 32096.37001, 1000]
    - [learner_rollouts, 2072.793211, 43603.31657, 1000]
    - [learner_rollouts, 1473.273288, 28345.15548, 1000]
    - [learner_rollouts, 1946.165174, 42445.3697, 1000]
    - [learner_rollouts, 1990.891328, 43913.14736, 1000]
    - [learner_rollouts, 2155.385276, 45812.07816, 1000]
    - [learner_rollouts, 1475.256288, 29267.49014, 1000]
    - [learner_rollouts, 2095.744317, 43992.79844, 1000]
    - [learner_rollouts, 2065.156995, 43895.31488, 1000]
    - [learner_rollouts, 1921.11987, 41765.28502, 1000]
    - [learner_rollouts, 2205.699096, 46050.99364, 1000]
    - [learner_rollouts, 2171.964091, 45634.25211, 1000]
    - [learner_rollouts, 2139.206016, 44805.6053, 1000]
    - [learner_rollouts, 2145.856247, 45003.92687, 1000]
    - [learner_rollouts, 2073.750544, 44515.5404, 1000]
    - [learner_rollouts, 1926.208216, 41525.31552, 1000]
    - [learner_rollouts, 1641.494575, 34678.46459, 1000]
    - [learner_rollouts, 2025.824633, 43942.55508, 1000]
    - [learner_rollouts, 800.9315093, 17395.47956, 1000]
    - [learner_rollouts, 2039.41809, 43880.63532, 1000]
    - [learner_rollouts, 2130.897459, 45224.83067, 1000]
    - [learner_rollouts, 2129.563007, 44668.17371, 1000]
    - [learner_rollouts, 2103.939118, 45230.61676, 1000]
    - [learner_rollouts, 2077.084199, 44187.83155, 1000]
    - [learner_rollouts, 2043.123991, 44588.10062, 1000]
    - [learner_rollouts, 1353.094562, 29179.98749, 1000]
    - [learner_rollouts, 2146.791946, 45113.0006, 1000]
    - [learner_rollouts, 1027.782171, 16983.81631, 1000]
    - [learner_rollouts, 2097.968706, 44408.66981, 1000]
    - [learner_rollouts, 1144.601819, 24763.58165, 1000]
wasserstein:
  w1: 1.237405389
  w2: 1.282481204
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 29.86579046

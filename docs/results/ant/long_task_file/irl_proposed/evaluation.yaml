# treward evaluate --reward runs/ant_long_task_file_seed0/reward.yaml --policy runs/ant_long_task_file_seed0/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -11.42*ankle_3_vel + 1.101*ankle_4_vel - 237.1*ankle_3_vel^2 + 159.9*ankle_3_vel*ankle_4_vel - 35.46*ankle_3_vel^2*ankle_4_vel - 25.69*ankle_1 + 0.06001*torso_vz + 0.6111*torso_wx - 12.1*ankle_1*torso_vz - 73.45*ankle_1*torso_wx + 49.85*torso_vz*torso_wx - 249.3*ankle_1*torso_vz*torso_wx + 31.81*torso_z - 0.2614*torso_z*torso_vz + 0.3144*torso_z*torso_wx - 37.87*torso_z*torso_vz*torso_wx - 0.9794*hip_2 + 217.3*torso_vx - 13.64*hip_2*torso_vx - 17.03*torso_z*ankle_4_vel + 127*torso_qz*ankle_2_vel^2 - 472.7*ankle_4*ankle_2_vel^2 - 14.9*torso_qw*hip_2*ankle_4 + 7.307*torso_qw*hip_4*ankle_4 + 15.85*hip_4*ankle_4^2 + 5.616*torso_qw*ankle_3*hip_4 + 8.841*torso_qw*ankle_2*hip_4 - 9.204*hip_2*ankle_4^2
reward_parameters: 28
config:
  protocol: gymnasium
  episodes: 10
  seeds: 3
  seed_base: 3000000
  correlation_trajectories: 150
  wasserstein_states: 1000
  wasserstein_seed: 0
  max_episode_steps: 1000
  terminate_when_unhealthy: true
  actions: deterministic
learner:
  policy_file: runs/ant_long_task_file_seed0/policy.bin
  pooled:
    episodes: 30
    return_mean: 2853.203069
    return_std: 591.7920142
    mean_x_velocity: 2.659154529
    mean_length: 931.1
  std_of_seed_means: 172.4195136
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2858.951417
        return_std: 441.0056602
        mean_x_velocity: 2.682245725
        mean_length: 929.7
        returns: [3168.414161, 1981.663951, 1996.535936, 3097.800268, 3031.115145, 2964.926009, 3094.461768, 2958.08845, 3097.787844, 3198.720635]
        x_velocities: [2.771549056, 2.600800104, 2.772250924, 2.702659011, 2.63739428, 2.567037402, 2.684559218, 2.593035338, 2.69692354, 2.79624838]
        lengths: [1000, 664, 633, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2639.217667
        return_std: 874.7212561
        mean_x_velocity: 2.628601355
        mean_length: 863.6
        returns: [3115.124563, 3099.05812, 3085.608568, 677.3483999, 3039.784667, 1129.010644, 3010.907227, 3053.823218, 3034.929326, 3146.581936]
        x_velocities: [2.711474738, 2.696559391, 2.681309794, 2.269307736, 2.638803687, 2.609516001, 2.639251112, 2.672939813, 2.623270956, 2.743580316]
        lengths: [1000, 1000, 1000, 261, 1000, 375, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3061.440122
        return_std: 42.94915507
        mean_x_velocity: 2.666616507
        mean_length: 1000
        returns: [3119.890765, 3006.567738, 3016.356592, 3072.904577, 3101.364403, 3095.385335, 3003.807971, 3016.306724, 3093.49632, 3088.320795]
        x_velocities: [2.723597225, 2.60368331, 2.626775011, 2.697804545, 2.698861038, 2.701264178, 2.613013501, 2.607213459, 2.702979215, 2.690973587]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/ant_expert.bin
  pooled:
    episodes: 30
    return_mean: 3971.786667
    return_std: 1260.802853
    mean_x_velocity: 4.44235724
    mean_length: 893.8333333
  std_of_seed_means: 177.3782882
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 4123.129095
        return_std: 1295.192082
        mean_x_velocity: 4.542206494
        mean_length: 907.4
        returns: [4673.239951, 4418.721293, 4502.436824, 4494.263598, 4424.756253, 4491.066021, 4686.64126, 251.8876908, 4521.057298, 4767.220759]
        x_velocities: [4.766360795, 4.505217154, 4.59977049, 4.591398772, 4.526891506, 4.609735861, 4.786866448, 3.516068366, 4.633664397, 4.886091151]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 74, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 4069.367258
        return_std: 1326.044512
        mean_x_velocity: 4.408859417
        mean_length: 904.6
        returns: [4627.932662, 4294.048028, 4675.897827, 4554.978623, 4246.858779, 4607.629445, 4489.296593, 4525.95675, 110.7462966, 4560.32758]
        x_velocities: [4.755110561, 4.432256646, 4.787821658, 4.659059517, 4.36442976, 4.717197077, 4.580733726, 4.659234692, 2.470566588, 4.662183942]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 46, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3722.863648
        return_std: 1112.908692
        mean_x_velocity: 4.376005811
        mean_length: 869.5
        returns: [4353.910998, 2232.39073, 1672.717601, 4604.761616, 4699.860615, 4577.386687, 2943.9527, 2877.836417, 4881.114456, 4384.704665]
        x_velocities: [4.468562544, 1.948925682, 4.604459881, 4.697922397, 4.786643065, 4.699393628, 4.557434541, 4.51137744, 4.992246964, 4.493091964]
        lengths: [1000, 1000, 374, 1000, 1000, 1000, 665, 656, 1000, 1000]
expert_demos:
  episodes: 150
  return_mean: 4082.627527
  return_std: 942.6007656
expert_reference: expert_demos
expert_return: 4082.627527
return_ratio: 0.6988644077
learned_return_gap: 32587.09503
correlation:
  pearson: 0.9801932982
  pearson_without_learner: 0.9929054384
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 87962.02581, 1000]
    - [expert_policy_rollouts, 4618.571769, 89590.49745, 1000]
    - [expert_policy_rollouts, 4713.150117, 91207.69653, 1000]
    - [expert_policy_rollouts, 4584.819919, 87924.13395, 1000]
    - [expert_policy_rollouts, 3115.990905, 58311.47637, 1000]
    - [expert_policy_rollouts, 4323.493769, 83983.31505, 1000]
    - [expert_policy_rollouts, 1426.172141, 27728.08037, 344]
    - [expert_policy_rollouts, 4687.118011, 89793.15705, 1000]
    - [expert_policy_rollouts, 4526.001707, 86842.76146, 1000]
    - [expert_policy_rollouts, 4421.071121, 85919.11721, 1000]
    - [expert_policy_rollouts, 4721.75916, 90816.79504, 1000]
    - [expert_policy_rollouts, 4462.975749, 86380.78343, 1000]
    - [expert_policy_rollouts, 4487.33758, 86455.44196, 1000]
    - [expert_policy_rollouts, 4743.405292, 91097.69551, 1000]
    - [expert_policy_rollouts, 1663.398642, 32202.03235, 415]
    - [expert_policy_rollouts, 4503.060514, 86672.23699, 1000]
    - [expert_policy_rollouts, 4874.589955, 94111.82232, 1000]
    - [expert_policy_rollouts, 4596.771937, 88844.40757, 1000]
    - [expert_policy_rollouts, 4438.499485, 86577.90168, 1000]
    - [expert_policy_rollouts, 4386.935092, 84584.17752, 1000]
    - [expert_policy_rollouts, 4715.277705, 91117.35704, 1000]
    - [expert_policy_rollouts, 4710.338422, 91023.1683, 1000]
    - [expert_policy_rollouts, 4475.328624, 86267.03619, 1000]
    - [expert_policy_rollouts, 4564.392425, 88027.82091, 1000]
    - [expert_policy_rollouts, 4239.173107, 81605.44554, 1000]
    - [expert_policy_rollouts, 4559.725431, 88152.77513, 1000]
    - [expert_policy_rollouts, 4430.643557, 85798.32785, 1000]
    - [expert_policy_rollouts, 4546.42194, 87240.6278, 1000]
    - [expert_policy_rollouts, 4338.351627, 83973.78646, 1000]
    - [expert_policy_rollouts, 4547.180916, 87962.52938, 1000]
    - [expert_policy_rollouts, 4686.01603, 90162.02329, 1000]
    - [expert_policy_rollouts, 4269.014017, 82669.45481, 1000]
    - [expert_policy_rollouts, 4401.10552, 84996.78396, 1000]
    - [expert_policy_rollouts, 4451.760018, 85621.48041, 1000]
    - [expert_policy_rollouts, 4457.259455, 85814.30481, 1000]
    - [expert_policy_rollouts, 4158.123039, 80783.85344, 1000]
    - [expert_policy_rollouts, 4537.628368, 87743.05663, 1000]
    - [expert_policy_rollouts, 4385.821469, 85135.70174, 1000]
    - [expert_policy_rollouts, 4428.636578, 85600.78118, 1000]
    - [expert_policy_rollouts, 4426.368508, 85617.54632, 1000]
    - [expert_policy_rollouts, 4567.278251, 88732.05428, 1000]
    - [expert_policy_rollouts, 4564.998239, 88002.57157, 1000]
    - [expert_policy_rollouts, 4654.572562, 90208.72277, 1000]
    - [expert_policy_rollouts, 1063.799356, 20522.76051, 252]
    - [expert_policy_rollouts, 2925.405078, 48916.16469, 1000]
    - [expert_policy_rollouts, 4642.035398, 89342.55248, 1000]
    - [expert_policy_rollouts, 4451.679536, 85592.3297, 1000]
    - [expert_policy_rollouts, 4328.118637, 83522.1176, 1000]
    - [expert_policy_rollouts, 4492.387946, 86425.00086, 1000]
    - [expert_policy_rollouts, 4689.797765, 90135.13152, 1000]
    - [non_expert_demos, 560.291428, -5525.798631, 1000]
    - [non_expert_demos, 851.0480317, -10665.13743, 1000]
    - [non_expert_demos, 295.8808268, -5561.694504, 1000]
    - [non_expert_demos, 841.5335258, -10775.12103, 1000]
    - [non_expert_demos, 851.8970256, -10566.03529, 1000]
    - [non_expert_demos, 852.7809493, -10626.50469, 1000]
    - [non_expert_demos, 451.744037, -5822.34509, 1000]
    - [non_expert_demos, 824.6002671, -10201.27939, 1000]
    - [non_expert_demos, 842.6573053, -10614.86997, 1000]
    - [non_expert_demos, 825.3701471, -10466.85551, 1000]
    - [non_expert_demos, 839.8825528, -10318.81499, 1000]
    - [non_expert_demos, 813.6113791, -10672.24202, 1000]
    - [non_expert_demos, 829.7060302, -10616.50459, 1000]
    - [non_expert_demos, 846.6551972, -10751.09899, 1000]
    - [non_expert_demos, 817.6618984, -10649.37794, 1000]
    - [non_expert_demos, 845.9031692, -10318.77106, 1000]
    - [non_expert_demos, 845.2692949, -10998.15458, 1000]
    - [non_expert_demos, 821.2874739, -10812.3485, 1000]
    - [non_expert_demos, 829.1927565, -10631.26308, 1000]
    - [non_expert_demos, 845.245289, -10569.77766, 1000]
    - [learner_rollouts, 3057.24618, 49121.89364, 1000]
    - [learner_rollouts, 2900.295635, 47009.29356, 1000]
    - [learner_rollouts, 1890.215752, 31083.51476, 649]
    - [learner_rollouts, 3053.907039, 49549.14263, 1000]
    - [learner_rollouts, 3069.098366, 49752.50385, 1000]
    - [learner_rollouts, 79.72569989, 1358.998226, 43]
    - [learner_rollouts, 3251.552124, 52472.70592, 1000]
    - [learner_rollouts, 76.80813067, 1297.488656, 44]
    - [learner_rollouts, 3186.345386, 51570.78446, 1000]
    - [learner_rollouts, 2937.744661, 47271.16435, 1000]
    - [learner_rollouts, 159.8313768, 2661.222213, 67]
    - [learner_rollouts, 2941.975659, 47483.6934, 1000]
    - [learner_rollouts, 3004.905456, 48492.47984, 1000]
    - [learner_rollouts, 3182.610387, 51825.9406, 1000]
    - [learner_rollouts, 3140.330173, 51545.49946, 1000]
    - [learner_rollouts, 3039.867738, 49012.55433, 1000]
    - [learner_rollouts, 2925.987674, 47362.11913, 1000]
    - [learner_rollouts, 3123.682989, 50764.05854, 1000]
    - [learner_rollouts, 662.3574117, 11030.60063, 224]
    - [learner_rollouts, 3025.612578, 49016.38629, 1000]
    - [learner_rollouts, 3042.755266, 49747.67304, 1000]
    - [learner_rollouts, 2481.251993, 40565.74495, 817]
    - [learner_rollouts, 3031.793459, 48706.30463, 1000]
    - [learner_rollouts, 3214.496939, 52357.33914, 1000]
    - [learner_rollouts, 2971.865077, 48948.86712, 1000]
    - [learner_rollouts, 3140.050742, 51877.95044, 1000]
    - [learner_rollouts, 668.4447539, 10629.31496, 227]
    - [learner_rollouts, 3067.593573, 49776.88943, 1000]
    - [learner_rollouts, 1560.505078, 25671.03157, 516]
    - [learner_rollouts, 2945.931435, 47888.12027, 1000]
    - [learner_rollouts, 3141.946137, 51241.75578, 1000]
    - [learner_rollouts, 3115.472845, 50601.81186, 1000]
    - [learner_rollouts, 3143.330235, 50842.7839, 1000]
    - [learner_rollouts, 3063.765875, 50454.74662, 1000]
    - [learner_rollouts, 472.0648385, 7680.312288, 174]
    - [learner_rollouts, 3136.300669, 50792.43458, 1000]
    - [learner_rollouts, 3030.779666, 49068.90787, 1000]
    - [learner_rollouts, 3040.884828, 49309.97313, 1000]
    - [learner_rollouts, 3181.689985, 51969.03032, 1000]
    - [learner_rollouts, 3140.326044, 51002.97593, 1000]
    - [learner_rollouts, 3128.971463, 50907.71874, 1000]
    - [learner_rollouts, 3251.420127, 52863.21602, 1000]
    - [learner_rollouts, 3025.40881, 49126.80348, 1000]
    - [learner_rollouts, 3137.682105, 50507.34021, 1000]
    - [learner_rollouts, 3039.854025, 49252.86133, 1000]
    - [learner_rollouts, 2895.573573, 46432.28479, 1000]
    - [learner_rollouts, 2957.755447, 48502.70361, 1000]
    - [learner_rollouts, 2970.804846, 48208.65862, 1000]
    - [learner_rollouts, 3175.591159, 51464.4668, 1000]
    - [learner_rollouts, 3095.941561, 50156.29497, 1000]
    - [learner_rollouts, 1453.621618, 17924.06248, 1000]
    - [learner_rollouts, 3099.049263, 50600.23458, 1000]
    - [learner_rollouts, 3095.20786, 50651.70191, 1000]
    - [learner_rollouts, 2977.268053, 49124.25575, 1000]
    - [learner_rollouts, 3145.853655, 51144.29902, 1000]
    - [learner_rollouts, 3204.590671, 52339.89148, 1000]
    - [learner_rollouts, 2937.06586, 47344.57637, 1000]
    - [learner_rollouts, 3182.433066, 52165.09311, 1000]
    - [learner_rollouts, 3101.522152, 50521.18138, 1000]
    - [learner_rollouts, 1311.348266, 21082.43331, 406]
    - [learner_rollouts, 3010.692345, 48884.01956, 999]
    - [learner_rollouts, 3082.32867, 50029.64042, 1000]
    - [learner_rollouts, 3083.681138, 50335.20813, 1000]
    - [learner_rollouts, 3014.092058, 49494.53802, 1000]
    - [learner_rollouts, 17.50865806, 156.8980518, 29]
    - [learner_rollouts, 329.9515118, 5405.154697, 137]
    - [learner_rollouts, 2538.499815, 41649.13888, 829]
    - [learner_rollouts, 3173.876229, 51993.95819, 1000]
    - [learner_rollouts, 3100.667073, 50372.08587, 1000]
    - [learner_rollouts, 3117.474898, 51043.53552, 1000]
    - [learner_rollouts, 3204.123695, 52057.74631, 1000]
    - [learner_rollouts, 2877.968237, 47156.55634, 1000]
    - [learner_rollouts, 3166.924207, 51653.96642, 1000]
    - [learner_rollouts, 3043.694177, 49457.6043, 1000]
    - [learner_rollouts, 18.37741237, 331.585896, 16]
    - [learner_rollouts, 1205.893942, 20411.76603, 379]
    - [learner_rollouts, 3019.07328, 49569.6426, 1000]
    - [learner_rollouts, 1302.113071, 21346.65138, 417]
    - [learner_rollouts, 3127.906687, 50860.64212, 1000]
    - [learner_rollouts, 3020.307133, 49032.06361, 1000]
wasserstein:
  w1: 1.308495148
  w2: 1.334029384
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 27933
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 39.7140941

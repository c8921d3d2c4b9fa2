# treward evaluate --reward runs/ant_gail_s0/discriminator.bin --policy runs/ant_gail_s0/policy.bin --bag ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
reward_expression: GAIL discriminator D(s, s'), MLP 54-64-64-1, reward -log(1 - D), 7745 parameters
reward_parameters: 7745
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
  policy_file: runs/ant_gail_s0/policy.bin
  pooled:
    episodes: 30
    return_mean: 3427.896418
    return_std: 1396.954773
    mean_x_velocity: 3.993548977
    mean_length: 972.6
  std_of_seed_means: 234.110101
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3493.281289
        return_std: 1359.208457
        mean_x_velocity: 4.256845644
        mean_length: 917.8
        returns: [4337.42645, 4363.405548, 4014.208894, 4300.113916, 4387.769878, 4438.396178, 3106.917061, 1058.532957, 703.9113839, 4222.130626]
        x_velocities: [4.694727949, 4.721722225, 4.371702929, 4.638389155, 4.757825404, 4.813370379, 3.652673595, 1.96419159, 4.333624604, 4.620228614]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 178, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3676.282127
        return_std: 1340.222966
        mean_x_velocity: 4.065463568
        mean_length: 1000
        returns: [4132.294352, 4210.510351, 2106.993147, 180.9375047, 4291.248586, 4359.201431, 4377.651275, 4291.95121, 4469.153, 4342.880408]
        x_velocities: [4.478245438, 4.554593303, 2.760870868, 0.5068745926, 4.643977159, 4.717581957, 4.732035094, 4.666448847, 4.82674585, 4.767262573]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3114.125838
        return_std: 1430.517411
        mean_x_velocity: 3.658337717
        mean_length: 1000
        returns: [4308.741094, 4397.456675, 4234.383077, 1443.888665, 2622.921828, 4246.63674, 1778.196059, 182.7337249, 3933.375124, 3992.925398]
        x_velocities: [4.682046971, 4.784478218, 4.64738836, 2.072921039, 3.206350069, 4.625412062, 2.55195966, 1.260141506, 4.381441153, 4.371238131]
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
return_ratio: 0.8396299676
correlation:
  pearson: 0.8592675009
  pearson_without_learner: 0.9949760758
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's (s, s') pairs of the GAIL reward -log(1 - D(s, s'))
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 1462.852019, 1000]
    - [expert_policy_rollouts, 4618.571769, 1468.69209, 1000]
    - [expert_policy_rollouts, 4713.150117, 1400.591406, 1000]
    - [expert_policy_rollouts, 4584.819919, 1443.636287, 1000]
    - [expert_policy_rollouts, 3115.990905, 1071.280566, 1000]
    - [expert_policy_rollouts, 4323.493769, 1382.636857, 1000]
    - [expert_policy_rollouts, 1426.172141, 461.3467569, 344]
    - [expert_policy_rollouts, 4687.118011, 1501.330584, 1000]
    - [expert_policy_rollouts, 4526.001707, 1473.555671, 1000]
    - [expert_policy_rollouts, 4421.071121, 1406.991559, 1000]
    - [expert_policy_rollouts, 4721.75916, 1437.252109, 1000]
    - [expert_policy_rollouts, 4462.975749, 1471.399464, 1000]
    - [expert_policy_rollouts, 4487.33758, 1329.685739, 1000]
    - [expert_policy_rollouts, 4743.405292, 1436.164873, 1000]
    - [expert_policy_rollouts, 1663.398642, 600.5944688, 415]
    - [expert_policy_rollouts, 4503.060514, 1376.585554, 1000]
    - [expert_policy_rollouts, 4874.589955, 1549.310992, 1000]
    - [expert_policy_rollouts, 4596.771937, 1391.400654, 1000]
    - [expert_policy_rollouts, 4438.499485, 1375.843344, 1000]
    - [expert_policy_rollouts, 4386.935092, 1354.041099, 1000]
    - [expert_policy_rollouts, 4715.277705, 1539.727213, 1000]
    - [expert_policy_rollouts, 4710.338422, 1488.447864, 1000]
    - [expert_policy_rollouts, 4475.328624, 1425.96075, 1000]
    - [expert_policy_rollouts, 4564.392425, 1478.699925, 1000]
    - [expert_policy_rollouts, 4239.173107, 1314.263624, 1000]
    - [expert_policy_rollouts, 4559.725431, 1431.009724, 1000]
    - [expert_policy_rollouts, 4430.643557, 1454.682139, 1000]
    - [expert_policy_rollouts, 4546.42194, 1395.453981, 1000]
    - [expert_policy_rollouts, 4338.351627, 1322.905352, 1000]
    - [expert_policy_rollouts, 4547.180916, 1420.360658, 1000]
    - [expert_policy_rollouts, 4686.01603, 1496.897894, 1000]
    - [expert_policy_rollouts, 4269.014017, 1317.520828, 1000]
    - [expert_policy_rollouts, 4401.10552, 1370.492543, 1000]
    - [expert_policy_rollouts, 4451.760018, 1345.093719, 1000]
    - [expert_policy_rollouts, 4457.259455, 1364.933042, 1000]
    - [expert_policy_rollouts, 4158.123039, 1248.361158, 1000]
    - [expert_policy_rollouts, 4537.628368, 1405.842913, 1000]
    - [expert_policy_rollouts, 4385.821469, 1301.822932, 1000]
    - [expert_policy_rollouts, 4428.636578, 1383.547779, 1000]
    - [expert_policy_rollouts, 4426.368508, 1426.669279, 1000]
    - [expert_policy_rollouts, 4567.278251, 1428.446991, 1000]
    - [expert_policy_rollouts, 4564.998239, 1446.688442, 1000]
    - [expert_policy_rollouts, 4654.572562, 1482.295479, 1000]
    - [expert_policy_rollouts, 1063.799356, 367.1172529, 252]
    - [expert_policy_rollouts, 2925.405078, 886.0637332, 1000]
    - [expert_policy_rollouts, 4642.035398, 1369.821852, 1000]
    - [expert_policy_rollouts, 4451.679536, 1392.45119, 1000]
    - [expert_policy_rollouts, 4328.118637, 1419.818879, 1000]
    - [expert_policy_rollouts, 4492.387946, 1446.123316, 1000]
    - [expert_policy_rollouts, 4689.797765, 1503.758203, 1000]
    - [non_expert_demos, 560.291428, 72.24348673, 1000]
    - [non_expert_demos, 851.0480317, 144.5153685, 1000]
    - [non_expert_demos, 295.8808268, 179.0623774, 1000]
    - [non_expert_demos, 841.5335258, 132.1851406, 1000]
    - [non_expert_demos, 851.8970256, 113.5103714, 1000]
    - [non_expert_demos, 852.7809493, 137.9786425, 1000]
    - [non_expert_demos, 451.744037, 197.0068569, 1000]
    - [non_expert_demos, 824.6002671, 124.1802152, 1000]
    - [non_expert_demos, 842.6573053, 156.0335429, 1000]
    - [non_expert_demos, 825.3701471, 102.847024, 1000]
    - [non_expert_demos, 839.8825528, 105.6945393, 1000]
    - [non_expert_demos, 813.6113791, 104.7914743, 1000]
    - [non_expert_demos, 829.7060302, 109.3562282, 1000]
    - [non_expert_demos, 846.6551972, 141.5847298, 1000]
    - [non_expert_demos, 817.6618984, 136.4534142, 1000]
    - [non_expert_demos, 845.9031692, 110.9575633, 1000]
    - [non_expert_demos, 845.2692949, 129.6880688, 1000]
    - [non_expert_demos, 821.2874739, 213.4086584, 1000]
    - [non_expert_demos, 829.1927565, 113.1931561, 1000]
    - [non_expert_demos, 845.245289, 130.2450137, 1000]
    - [learner_rollouts, 3337.920494, 845.0272945, 1000]
    - [learner_rollouts, 2876.243592, 784.0259189, 1000]
    - [learner_rollouts, 4596.458695, 1081.429414, 1000]
    - [learner_rollouts, 745.459465, 793.9971739, 1000]
    - [learner_rollouts, 2150.954683, 594.4799472, 1000]
    - [learner_rollouts, 4203.895488, 943.7842605, 1000]
    - [learner_rollouts, -834.699216, 238.1274134, 1000]
    - [learner_rollouts, 4345.473677, 997.9815005, 1000]
    - [learner_rollouts, 4434.134945, 1011.276387, 1000]
    - [learner_rollouts, 634.9204538, 425.0500129, 1000]
    - [learner_rollouts, 66.87522728, 284.6402701, 1000]
    - [learner_rollouts, 4280.08767, 1002.15003, 1000]
    - [learner_rollouts, 4071.009455, 925.4712421, 1000]
    - [learner_rollouts, 4348.321569, 980.7174818, 1000]
    - [learner_rollouts, 4245.618719, 997.4520504, 1000]
    - [learner_rollouts, 4465.184505, 1059.785392, 1000]
    - [learner_rollouts, 4471.211367, 1011.594643, 1000]
    - [learner_rollouts, 4530.739099, 1020.268223, 1000]
    - [learner_rollouts, 4590.336725, 1100.461098, 1000]
    - [learner_rollouts, 592.9955899, 131.8401625, 172]
    - [learner_rollouts, 4406.513964, 1022.648527, 1000]
    - [learner_rollouts, 4085.435207, 952.1778556, 1000]
    - [learner_rollouts, 4460.447175, 1013.750985, 1000]
    - [learner_rollouts, 4237.519463, 936.5694359, 1000]
    - [learner_rollouts, 2372.619257, 575.0306931, 587]
    - [learner_rollouts, 4179.804983, 990.0046576, 1000]
    - [learner_rollouts, 4213.552761, 995.6165586, 1000]
    - [learner_rollouts, 3995.083142, 924.8350329, 1000]
    - [learner_rollouts, 4485.928862, 995.3053589, 1000]
    - [learner_rollouts, -132.2277527, 807.9400929, 1000]
    - [learner_rollouts, 2384.7216, 662.3384057, 1000]
    - [learner_rollouts, -1124.857587, 401.5404165, 1000]
    - [learner_rollouts, 4198.653429, 949.5681744, 1000]
    - [learner_rollouts, 4396.708377, 999.599579, 1000]
    - [learner_rollouts, 4262.320633, 983.5461385, 1000]
    - [learner_rollouts, 4164.053521, 955.2542824, 1000]
    - [learner_rollouts, 4299.800433, 1006.197399, 1000]
    - [learner_rollouts, 4484.518719, 1017.299193, 1000]
    - [learner_rollouts, 771.3673814, 964.9473754, 1000]
    - [learner_rollouts, 3691.78776, 911.646468, 1000]
    - [learner_rollouts, 4386.265441, 1007.870405, 1000]
    - [learner_rollouts, 4210.571354, 912.1357651, 1000]
    - [learner_rollouts, 3776.713458, 896.4008167, 916]
    - [learner_rollouts, 4230.619954, 969.9832392, 1000]
    - [learner_rollouts, 2039.591736, 640.2738835, 1000]
    - [learner_rollouts, 573.146187, 421.9888718, 1000]
    - [learner_rollouts, 4314.135413, 955.9064918, 1000]
    - [learner_rollouts, 4354.17845, 1011.00647, 1000]
    - [learner_rollouts, 4250.331686, 961.5068175, 1000]
    - [learner_rollouts, 770.525108, 533.0067899, 1000]
    - [learner_rollouts, 4245.957137, 1003.68754, 1000]
    - [learner_rollouts, 1512.923709, 949.2654606, 1000]
    - [learner_rollouts, 4187.022652, 998.4077698, 1000]
    - [learner_rollouts, 2288.741966, 608.4006905, 1000]
    - [learner_rollouts, -758.8812171, 913.0382693, 1000]
    - [learner_rollouts, 4206.345476, 996.5713386, 1000]
    - [learner_rollouts, 4117.29565, 992.5077151, 1000]
    - [learner_rollouts, 4365.495948, 1056.335184, 1000]
    - [learner_rollouts, 4143.981722, 984.3844116, 1000]
    - [learner_rollouts, 4369.240028, 1007.979281, 1000]
    - [learner_rollouts, 4292.703407, 1016.867774, 1000]
    - [learner_rollouts, 4337.557587, 941.574936, 1000]
    - [learner_rollouts, 4018.11397, 928.5294867, 1000]
    - [learner_rollouts, 4419.083469, 1062.678022, 1000]
    - [learner_rollouts, 4127.388188, 943.9727886, 1000]
    - [learner_rollouts, 4109.230251, 937.3664417, 1000]
    - [learner_rollouts, 3619.951608, 835.1667855, 1000]
    - [learner_rollouts, 4359.016553, 1075.103965, 1000]
    - [learner_rollouts, 4312.380283, 1000.213988, 1000]
    - [learner_rollouts, 4343.664817, 972.8553052, 1000]
    - [learner_rollouts, 1729.691373, 776.1704789, 1000]
    - [learner_rollouts, 4009.480851, 918.258401, 1000]
    - [learner_rollouts, 4384.160387, 986.6965448, 1000]
    - [learner_rollouts, 4270.192802, 982.8183364, 1000]
    - [learner_rollouts, 4311.657691, 948.6118394, 1000]
    - [learner_rollouts, 4346.718118, 950.9574755, 1000]
    - [learner_rollouts, -136.8040548, 580.3260368, 1000]
    - [learner_rollouts, -2093.216728, 103.3676939, 1000]
    - [learner_rollouts, 652.7947791, 289.7544121, 1000]
    - [learner_rollouts, 3596.652921, 951.4245124, 1000]
wasserstein:
  w1: 4.769400634
  w2: 7.555539263
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 29178
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std (the discriminator's standardisation)
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 39.33101682

# treward evaluate --reward runs/ant_long_ext_task_file_seed2/reward.yaml --policy runs/ant_long_ext_task_file_seed2/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -8.506*ankle_3_vel + 0.9435*ankle_4_vel - 539.4*ankle_3_vel^2 + 100.7*ankle_3_vel*ankle_4_vel - 116*ankle_3_vel^2*ankle_4_vel - 25.72*ankle_1 + 0.08927*torso_vz - 2.091*torso_wx - 5.843*ankle_1*torso_vz - 49.7*ankle_1*torso_wx + 63.62*torso_vz*torso_wx - 73.04*ankle_1*torso_vz*torso_wx + 53.51*torso_z - 0.1261*torso_z*torso_vz - 10.26*torso_z*torso_wx + 24.38*torso_z*torso_vz*torso_wx - 0.8671*hip_2 + 230.5*torso_vx - 11.43*hip_2*torso_vx - 19.91*torso_z*ankle_4_vel - 0.6759*torso_qw*hip_2*ankle_4 - 4.659*torso_qw*hip_2*ankle_3 + 5.472*torso_qw*hip_4*ankle_4 + 1.441*hip_4*ankle_4^2 + 8.28*torso_qw*hip_2*ankle_2 + 10.27*hip_2*ankle_4^2 - 4.036*torso_qw*ankle_3*hip_4 - 5.68*torso_qw*ankle_2*hip_4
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
  policy_file: runs/ant_long_ext_task_file_seed2/policy.bin
  pooled:
    episodes: 30
    return_mean: 1894.374148
    return_std: 904.563215
    mean_x_velocity: 2.065661316
    mean_length: 788.4333333
  std_of_seed_means: 44.96285511
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1939.859335
        return_std: 921.1532897
        mean_x_velocity: 2.16977955
        mean_length: 769.7
        returns: [2603.293998, 2535.685779, 2477.683463, 2464.969489, 2517.733894, 1221.598762, 2549.129231, 237.3148041, 297.2011469, 2493.982784]
        x_velocities: [2.253191562, 2.186212414, 2.130408099, 2.134137101, 2.171817084, 2.263784414, 2.198801004, 2.162513981, 2.043219858, 2.153709986]
        lengths: [1000, 1000, 1000, 1000, 1000, 472, 1000, 97, 128, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1833.150249
        return_std: 850.0089649
        mean_x_velocity: 1.891692795
        mean_length: 837.6
        returns: [2428.672967, 323.5338054, 2201.484811, 2498.785963, 2490.589489, 911.9988537, 2568.515339, 1740.272235, 2598.309854, 569.3391767]
        x_velocities: [2.110870701, 2.083163906, 2.219926148, 2.151848825, 2.164392873, 2.162233594, 2.248725575, 1.362161756, 2.246839985, 0.1667645898]
        lengths: [1000, 135, 874, 1000, 1000, 367, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1910.112859
        return_std: 936.8031979
        mean_x_velocity: 2.135511604
        mean_length: 758
        returns: [2621.157219, 2527.504747, 1073.14835, 135.5798918, 2538.050483, 2303.468934, 2345.437781, 2568.031081, 2617.472098, 371.2780015]
        x_velocities: [2.273793428, 2.183327105, 2.181377382, 1.718991932, 2.21423008, 2.13148546, 1.987208076, 2.216266881, 2.314697673, 2.133738022]
        lengths: [1000, 1000, 431, 70, 1000, 931, 1000, 1000, 1000, 148]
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
return_ratio: 0.4640085668
learned_return_gap: 49511.16788
correlation:
  pearson: 0.9931279569
  pearson_without_learner: 0.9967705085
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 102111.4262, 1000]
    - [expert_policy_rollouts, 4618.571769, 103872.5331, 1000]
    - [expert_policy_rollouts, 4713.150117, 105754.9661, 1000]
    - [expert_policy_rollouts, 4584.819919, 102031.2899, 1000]
    - [expert_policy_rollouts, 3115.990905, 69820.41269, 1000]
    - [expert_policy_rollouts, 4323.493769, 98038.66837, 1000]
    - [expert_policy_rollouts, 1426.172141, 32421.40005, 344]
    - [expert_policy_rollouts, 4687.118011, 104036.8301, 1000]
    - [expert_policy_rollouts, 4526.001707, 101263.668, 1000]
    - [expert_policy_rollouts, 4421.071121, 100242.8413, 1000]
    - [expert_policy_rollouts, 4721.75916, 105257.6787, 1000]
    - [expert_policy_rollouts, 4462.975749, 100589.2263, 1000]
    - [expert_policy_rollouts, 4487.33758, 100494.6327, 1000]
    - [expert_policy_rollouts, 4743.405292, 105552.5139, 1000]
    - [expert_policy_rollouts, 1663.398642, 37900.42654, 415]
    - [expert_policy_rollouts, 4503.060514, 100858.1916, 1000]
    - [expert_policy_rollouts, 4874.589955, 108832.0396, 1000]
    - [expert_policy_rollouts, 4596.771937, 103116.999, 1000]
    - [expert_policy_rollouts, 4438.499485, 101029.7245, 1000]
    - [expert_policy_rollouts, 4386.935092, 98360.38627, 1000]
    - [expert_policy_rollouts, 4715.277705, 105470.9424, 1000]
    - [expert_policy_rollouts, 4710.338422, 105342.7527, 1000]
    - [expert_policy_rollouts, 4475.328624, 100378.1562, 1000]
    - [expert_policy_rollouts, 4564.392425, 102311.6892, 1000]
    - [expert_policy_rollouts, 4239.173107, 95276.5617, 1000]
    - [expert_policy_rollouts, 4559.725431, 102477.2276, 1000]
    - [expert_policy_rollouts, 4430.643557, 100034.9257, 1000]
    - [expert_policy_rollouts, 4546.42194, 101540.2626, 1000]
    - [expert_policy_rollouts, 4338.351627, 97995.47001, 1000]
    - [expert_policy_rollouts, 4547.180916, 102271.7735, 1000]
    - [expert_policy_rollouts, 4686.01603, 104759.8616, 1000]
    - [expert_policy_rollouts, 4269.014017, 96587.99427, 1000]
    - [expert_policy_rollouts, 4401.10552, 99375.64238, 1000]
    - [expert_policy_rollouts, 4451.760018, 99631.0493, 1000]
    - [expert_policy_rollouts, 4457.259455, 99726.45696, 1000]
    - [expert_policy_rollouts, 4158.123039, 94587.49911, 1000]
    - [expert_policy_rollouts, 4537.628368, 101767.4316, 1000]
    - [expert_policy_rollouts, 4385.821469, 99215.92917, 1000]
    - [expert_policy_rollouts, 4428.636578, 99870.59566, 1000]
    - [expert_policy_rollouts, 4426.368508, 99949.44502, 1000]
    - [expert_policy_rollouts, 4567.278251, 102900.3879, 1000]
    - [expert_policy_rollouts, 4564.998239, 102122.0925, 1000]
    - [expert_policy_rollouts, 4654.572562, 104578.2785, 1000]
    - [expert_policy_rollouts, 1063.799356, 24005.35765, 252]
    - [expert_policy_rollouts, 2925.405078, 59577.67404, 1000]
    - [expert_policy_rollouts, 4642.035398, 103331.116, 1000]
    - [expert_policy_rollouts, 4451.679536, 99872.77878, 1000]
    - [expert_policy_rollouts, 4328.118637, 97654.50097, 1000]
    - [expert_policy_rollouts, 4492.387946, 100543.2949, 1000]
    - [expert_policy_rollouts, 4689.797765, 104584.1421, 1000]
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
    - [learner_rollouts, 2269.204445, 52140.62552, 949]
    - [learner_rollouts, 321.5883781, 7225.826317, 134]
    - [learner_rollouts, 465.1092949, 10834.18516, 191]
    - [learner_rollouts, 2477.606055, 55939.46234, 1000]
    - [learner_rollouts, 2413.339456, 55551.30754, 988]
    - [learner_rollouts, 2432.125889, 55682.84856, 1000]
    - [learner_rollouts, 1403.134757, 31735.3052, 554]
    - [learner_rollouts, 2544.078398, 57473.30296, 1000]
    - [learner_rollouts, 2340.544269, 52421.51445, 882]
    - [learner_rollouts, 2557.024695, 57780.7131, 1000]
    - [learner_rollouts, 2632.779151, 59165.97669, 1000]
    - [learner_rollouts, 1401.931778, 31582.17727, 556]
    - [learner_rollouts, 2610.345666, 58587.47723, 1000]
    - [learner_rollouts, 93.95801761, 2136.658315, 46]
    - [learner_rollouts, 537.8186612, 7054.828916, 1000]
    - [learner_rollouts, 2555.444315, 57378.07224, 1000]
    - [learner_rollouts, 2526.242105, 57218.77507, 1000]
    - [learner_rollouts, 2629.028929, 59301.21444, 1000]
    - [learner_rollouts, 2376.725845, 54143.38317, 1000]
    - [learner_rollouts, 1587.835906, 36162.27168, 651]
    - [learner_rollouts, 2422.832825, 54689.29154, 1000]
    - [learner_rollouts, 2616.51146, 58792.05135, 1000]
    - [learner_rollouts, 2478.175579, 56353.68915, 1000]
    - [learner_rollouts, 2590.938937, 58660.13756, 1000]
    - [learner_rollouts, 2596.878138, 57988.88095, 1000]
    - [learner_rollouts, 2492.4822, 56609.51473, 1000]
    - [learner_rollouts, 1060.029148, 23696.67635, 429]
    - [learner_rollouts, 2524.13871, 56834.84552, 997]
    - [learner_rollouts, 735.8660177, 17127.91884, 347]
    - [learner_rollouts, 1482.859589, 33221.52267, 568]
    - [learner_rollouts, 2620.835557, 58898.616, 1000]
    - [learner_rollouts, 922.1351588, 20864.95641, 376]
    - [learner_rollouts, 2644.848117, 59423.23378, 1000]
    - [learner_rollouts, 796.0210695, 18018.30211, 324]
    - [learner_rollouts, 2454.400554, 55122.84359, 959]
    - [learner_rollouts, 2581.153713, 58185.6986, 1000]
    - [learner_rollouts, 2632.774451, 59599.06825, 1000]
    - [learner_rollouts, 2532.717099, 57681.29881, 1000]
    - [learner_rollouts, 389.9380908, 8659.957566, 157]
    - [learner_rollouts, 2590.20605, 58416.92288, 1000]
    - [learner_rollouts, 1104.751914, 24993.60401, 442]
    - [learner_rollouts, 2531.934308, 57203.88332, 1000]
    - [learner_rollouts, 654.6771582, 14658.24817, 270]
    - [learner_rollouts, 2593.735813, 58134.46262, 1000]
    - [learner_rollouts, 2517.323162, 56964.4513, 1000]
    - [learner_rollouts, 276.1903475, 4123.093554, 1000]
    - [learner_rollouts, 2619.805556, 58701.40442, 1000]
    - [learner_rollouts, 2441.190879, 55285.9207, 1000]
    - [learner_rollouts, 1792.525839, 40714.34447, 710]
    - [learner_rollouts, 2619.69296, 58686.56167, 1000]
    - [learner_rollouts, 526.6811948, 11890.37611, 200]
    - [learner_rollouts, 2584.598386, 58767.10519, 1000]
    - [learner_rollouts, 2512.201676, 57117.43123, 1000]
    - [learner_rollouts, 24.3770163, 1412.57562, 36]
    - [learner_rollouts, 339.880589, 7644.3372, 127]
    - [learner_rollouts, 2482.826651, 55881.57811, 957]
    - [learner_rollouts, 2504.332979, 56927.7511, 1000]
    - [learner_rollouts, 2661.109723, 59699.42565, 1000]
    - [learner_rollouts, 2416.973966, 55059.577, 1000]
    - [learner_rollouts, 122.0948926, 2909.130033, 62]
    - [learner_rollouts, 2565.810785, 57929.22194, 1000]
    - [learner_rollouts, 22.91369525, 719.4826202, 18]
    - [learner_rollouts, 247.5201166, 5679.468257, 123]
    - [learner_rollouts, 2593.61665, 58427.82112, 1000]
    - [learner_rollouts, 2666.441746, 59548.23709, 1000]
    - [learner_rollouts, 1276.478821, 29038.14781, 505]
    - [learner_rollouts, 132.3872199, 3018.560668, 49]
    - [learner_rollouts, 2481.144356, 56709.89603, 1000]
    - [learner_rollouts, 2344.54093, 53699.34627, 937]
    - [learner_rollouts, 2507.756883, 56697.33948, 1000]
    - [learner_rollouts, 2563.826014, 58024.44555, 1000]
    - [learner_rollouts, 2594.886851, 58404.34699, 1000]
    - [learner_rollouts, 1057.101977, 24038.67262, 424]
    - [learner_rollouts, 2384.868781, 54590.09331, 1000]
    - [learner_rollouts, 2556.255853, 57570.41758, 1000]
    - [learner_rollouts, 1935.302683, 44637.78101, 769]
    - [learner_rollouts, 2183.568448, 49561.16848, 846]
    - [learner_rollouts, 2573.131817, 58723.9286, 1000]
    - [learner_rollouts, 1460.959337, 32858.03111, 557]
    - [learner_rollouts, 1395.166937, 31762.49535, 568]
wasserstein:
  w1: 1.453120574
  w2: 1.465245572
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 23653
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 55.49701045

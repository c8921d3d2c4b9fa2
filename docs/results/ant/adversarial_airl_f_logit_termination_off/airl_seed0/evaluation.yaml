# treward evaluate --reward runs/ant_airl_both_s0/discriminator.bin --policy runs/ant_airl_both_s0/policy.bin --bag ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
reward_expression: AIRL f(s, s') = g(s) + 0.99 h(s') - h(s), g and h MLPs 27-64-64-1, recovered reward g(s), 12034 parameters
reward_parameters: 12034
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
  policy_file: runs/ant_airl_both_s0/policy.bin
  pooled:
    episodes: 30
    return_mean: 831.7312839
    return_std: 1333.090691
    mean_x_velocity: 2.19566335
    mean_length: 809.2666667
  std_of_seed_means: 338.972845
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1058.884823
        return_std: 1059.277463
        mean_x_velocity: 2.377488975
        mean_length: 789
        returns: [86.6018345, 1982.832159, 2421.963165, 2182.639379, 129.8504931, -120.8408924, -378.1489699, 1207.463996, 2404.066462, 672.4206017]
        x_velocities: [1.177297591, 2.802454148, 3.139975443, 2.928685753, 2.868302532, 0.7038294917, 0.8563543838, 3.21892826, 3.179729141, 2.899333002]
        lengths: [1000, 1000, 1000, 1000, 63, 1000, 1000, 498, 1000, 329]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 352.5661711
        return_std: 1472.873696
        mean_x_velocity: 1.918901638
        mean_length: 794.8
        returns: [-1987.564228, -1486.916196, 1305.120228, -1605.907332, 2273.968298, 1909.338544, 487.1890955, 1003.633715, 68.8825031, 1557.917084]
        x_velocities: [0.09998319134, 0.1708737652, 2.758373003, 0.4190548103, 3.048055302, 3.171850495, 2.921636308, 2.796538832, 0.9878248826, 2.814825787]
        lengths: [1000, 1000, 668, 1000, 1000, 797, 227, 488, 1000, 768]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1083.742858
        return_std: 1302.021096
        mean_x_velocity: 2.290599437
        mean_length: 844
        returns: [2350.231107, 2411.606954, 2422.135477, -837.9676935, 2046.613831, 2362.052286, -408.3151144, 576.9527537, -551.8648751, 465.9838538]
        x_velocities: [3.128041798, 3.19027075, 3.148134717, 0.4593143708, 2.834425213, 3.122324035, 0.4976475091, 3.239749482, 0.3068805825, 2.97920591]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 232, 1000, 208]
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
return_ratio: 0.2037245079
correlation:
  pearson: 0.7853644744
  pearson_without_learner: 0.7587335782
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of the AIRL recovered reward g(s)
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 849.2619175, 1000]
    - [expert_policy_rollouts, 4618.571769, 898.3039621, 1000]
    - [expert_policy_rollouts, 4713.150117, 774.5717085, 1000]
    - [expert_policy_rollouts, 4584.819919, 872.2446812, 1000]
    - [expert_policy_rollouts, 3115.990905, -96.07804989, 1000]
    - [expert_policy_rollouts, 4323.493769, 763.8730526, 1000]
    - [expert_policy_rollouts, 1426.172141, 173.9550239, 344]
    - [expert_policy_rollouts, 4687.118011, 826.8744656, 1000]
    - [expert_policy_rollouts, 4526.001707, 1002.074353, 1000]
    - [expert_policy_rollouts, 4421.071121, 697.5175698, 1000]
    - [expert_policy_rollouts, 4721.75916, 875.7955842, 1000]
    - [expert_policy_rollouts, 4462.975749, 832.4302804, 1000]
    - [expert_policy_rollouts, 4487.33758, 667.9851617, 1000]
    - [expert_policy_rollouts, 4743.405292, 731.4765036, 1000]
    - [expert_policy_rollouts, 1663.398642, 321.6842662, 415]
    - [expert_policy_rollouts, 4503.060514, 915.2106514, 1000]
    - [expert_policy_rollouts, 4874.589955, 920.3425943, 1000]
    - [expert_policy_rollouts, 4596.771937, 739.0375402, 1000]
    - [expert_policy_rollouts, 4438.499485, 749.2133831, 1000]
    - [expert_policy_rollouts, 4386.935092, 646.5679019, 1000]
    - [expert_policy_rollouts, 4715.277705, 929.3504416, 1000]
    - [expert_policy_rollouts, 4710.338422, 917.0724226, 1000]
    - [expert_policy_rollouts, 4475.328624, 748.0290131, 1000]
    - [expert_policy_rollouts, 4564.392425, 794.7928773, 1000]
    - [expert_policy_rollouts, 4239.173107, 705.339294, 1000]
    - [expert_policy_rollouts, 4559.725431, 792.7166222, 1000]
    - [expert_policy_rollouts, 4430.643557, 966.1672926, 1000]
    - [expert_policy_rollouts, 4546.42194, 868.5574657, 1000]
    - [expert_policy_rollouts, 4338.351627, 561.8445709, 1000]
    - [expert_policy_rollouts, 4547.180916, 912.2186545, 1000]
    - [expert_policy_rollouts, 4686.01603, 1036.763104, 1000]
    - [expert_policy_rollouts, 4269.014017, 603.9013661, 1000]
    - [expert_policy_rollouts, 4401.10552, 878.8784839, 1000]
    - [expert_policy_rollouts, 4451.760018, 794.4265737, 1000]
    - [expert_policy_rollouts, 4457.259455, 789.0805273, 1000]
    - [expert_policy_rollouts, 4158.123039, 681.4694924, 1000]
    - [expert_policy_rollouts, 4537.628368, 674.1801578, 1000]
    - [expert_policy_rollouts, 4385.821469, 569.1813858, 1000]
    - [expert_policy_rollouts, 4428.636578, 693.330803, 1000]
    - [expert_policy_rollouts, 4426.368508, 781.8174262, 1000]
    - [expert_policy_rollouts, 4567.278251, 814.4485558, 1000]
    - [expert_policy_rollouts, 4564.998239, 841.3071631, 1000]
    - [expert_policy_rollouts, 4654.572562, 840.1631804, 1000]
    - [expert_policy_rollouts, 1063.799356, 169.985788, 252]
    - [expert_policy_rollouts, 2925.405078, -348.1017051, 1000]
    - [expert_policy_rollouts, 4642.035398, 587.6638678, 1000]
    - [expert_policy_rollouts, 4451.679536, 733.7290514, 1000]
    - [expert_policy_rollouts, 4328.118637, 666.6690402, 1000]
    - [expert_policy_rollouts, 4492.387946, 697.6982387, 1000]
    - [expert_policy_rollouts, 4689.797765, 903.6219311, 1000]
    - [non_expert_demos, 560.291428, -190.4017735, 1000]
    - [non_expert_demos, 851.0480317, -138.3331026, 1000]
    - [non_expert_demos, 295.8808268, -1932.163092, 1000]
    - [non_expert_demos, 841.5335258, 10.03632039, 1000]
    - [non_expert_demos, 851.8970256, 334.849409, 1000]
    - [non_expert_demos, 852.7809493, -51.06547099, 1000]
    - [non_expert_demos, 451.744037, -1631.847482, 1000]
    - [non_expert_demos, 824.6002671, 289.5907383, 1000]
    - [non_expert_demos, 842.6573053, -155.3044088, 1000]
    - [non_expert_demos, 825.3701471, 402.7058809, 1000]
    - [non_expert_demos, 839.8825528, 392.4322048, 1000]
    - [non_expert_demos, 813.6113791, 395.8063105, 1000]
    - [non_expert_demos, 829.7060302, 385.7312403, 1000]
    - [non_expert_demos, 846.6551972, -84.20536962, 1000]
    - [non_expert_demos, 817.6618984, 238.7740848, 1000]
    - [non_expert_demos, 845.9031692, 384.867222, 1000]
    - [non_expert_demos, 845.2692949, 36.04037332, 1000]
    - [non_expert_demos, 821.2874739, -291.6768284, 1000]
    - [non_expert_demos, 829.1927565, 338.9385464, 1000]
    - [non_expert_demos, 845.245289, 19.16837092, 1000]
    - [learner_rollouts, 1546.530571, 348.5743051, 612]
    - [learner_rollouts, -625.5812122, -2132.986543, 1000]
    - [learner_rollouts, 2013.572719, 291.3595939, 933]
    - [learner_rollouts, 2302.725572, 425.1931536, 1000]
    - [learner_rollouts, 2339.35403, 457.0427341, 1000]
    - [learner_rollouts, -347.7328257, -2013.013119, 1000]
    - [learner_rollouts, 272.6950741, -32.64425558, 165]
    - [learner_rollouts, 2364.974461, 335.9398369, 1000]
    - [learner_rollouts, 394.9502387, 9.100510915, 239]
    - [learner_rollouts, 1326.157147, -488.947075, 1000]
    - [learner_rollouts, 88.3689712, -19.86349588, 68]
    - [learner_rollouts, 2472.863402, 562.8918664, 1000]
    - [learner_rollouts, -0.2220469089, -12.38022695, 12]
    - [learner_rollouts, 2518.92659, 549.1836066, 1000]
    - [learner_rollouts, 203.9389911, -16.93232613, 101]
    - [learner_rollouts, 2112.599489, 264.3693451, 1000]
    - [learner_rollouts, 494.2970174, -773.9041094, 1000]
    - [learner_rollouts, 2330.342492, 393.1315484, 1000]
    - [learner_rollouts, -1915.803303, -1404.395817, 1000]
    - [learner_rollouts, 2145.5118, 319.1255097, 1000]
    - [learner_rollouts, 2423.42094, 480.5243675, 1000]
    - [learner_rollouts, 2471.530753, 446.134851, 1000]
    - [learner_rollouts, -600.1965961, -1444.904853, 1000]
    - [learner_rollouts, 2271.326358, 403.7754888, 1000]
    - [learner_rollouts, 2036.529255, 362.7304642, 972]
    - [learner_rollouts, 753.5332633, 40.80409005, 399]
    - [learner_rollouts, 2709.992679, 628.0323426, 1000]
    - [learner_rollouts, 2187.533707, 330.3336812, 1000]
    - [learner_rollouts, 1315.327378, 173.4241534, 638]
    - [learner_rollouts, 1909.226232, 180.0000689, 1000]
    - [learner_rollouts, 2222.149339, 391.2170162, 1000]
    - [learner_rollouts, 2134.361009, 318.3625049, 1000]
    - [learner_rollouts, 2285.843316, 344.3137875, 1000]
    - [learner_rollouts, -629.4530179, -638.7925885, 1000]
    - [learner_rollouts, -1209.136517, -1231.860451, 1000]
    - [learner_rollouts, 208.0796815, 11.52217106, 148]
    - [learner_rollouts, -937.8256005, -1259.885142, 1000]
    - [learner_rollouts, 2528.511746, 506.5333129, 1000]
    - [learner_rollouts, -1398.357215, -3481.433057, 1000]
    - [learner_rollouts, 981.3636005, 182.5534282, 456]
    - [learner_rollouts, 1109.185394, -656.5505383, 1000]
    - [learner_rollouts, 1574.454526, 339.2159034, 585]
    - [learner_rollouts, 18.30029562, -1228.838007, 1000]
    - [learner_rollouts, 2174.576999, 349.471012, 1000]
    - [learner_rollouts, 2447.949896, 523.2732626, 1000]
    - [learner_rollouts, 753.8990645, 167.1266282, 406]
    - [learner_rollouts, -1777.19852, -1211.062078, 1000]
    - [learner_rollouts, -1464.974198, -1313.471559, 1000]
    - [learner_rollouts, 2198.679649, 344.92434, 1000]
    - [learner_rollouts, 1255.271968, 186.3473708, 540]
    - [learner_rollouts, 2533.814096, 516.8120412, 1000]
    - [learner_rollouts, 748.2315528, 139.4879092, 343]
    - [learner_rollouts, 2112.929423, 391.0925989, 1000]
    - [learner_rollouts, -1258.782322, -313.3789319, 1000]
    - [learner_rollouts, 838.3453413, 99.17278097, 451]
    - [learner_rollouts, 2276.211462, 424.9049002, 1000]
    - [learner_rollouts, 2246.911013, 413.8195932, 1000]
    - [learner_rollouts, 2304.128553, 431.0834637, 1000]
    - [learner_rollouts, 2110.0704, 276.2642967, 1000]
    - [learner_rollouts, 1161.472383, -496.2248022, 1000]
    - [learner_rollouts, 2378.571016, 397.9866758, 1000]
    - [learner_rollouts, 1700.905158, 263.332152, 747]
    - [learner_rollouts, 2164.552623, 471.2003384, 1000]
    - [learner_rollouts, 2546.30473, 549.1788467, 1000]
    - [learner_rollouts, 2097.557993, 233.6627156, 1000]
    - [learner_rollouts, 1284.48955, 269.5067984, 598]
    - [learner_rollouts, 2262.676819, 474.0086662, 1000]
    - [learner_rollouts, 607.6945081, 125.1892012, 222]
    - [learner_rollouts, -484.8363928, -2034.660379, 1000]
    - [learner_rollouts, 2130.539256, 358.7567523, 1000]
    - [learner_rollouts, 2575.287154, 589.6833444, 1000]
    - [learner_rollouts, 1685.932872, 199.4292033, 823]
    - [learner_rollouts, 339.5449731, -1332.764783, 1000]
    - [learner_rollouts, 2491.445404, 558.7680169, 1000]
    - [learner_rollouts, 863.7898373, 80.70248261, 486]
    - [learner_rollouts, 122.4579197, 1.031717799, 82]
    - [learner_rollouts, 1582.13554, 109.348108, 1000]
    - [learner_rollouts, -600.8197855, -684.3470717, 1000]
    - [learner_rollouts, 491.9920527, 44.96174586, 237]
    - [learner_rollouts, 1031.478853, 138.5134102, 503]
wasserstein:
  w1: 9.250698988
  w2: 11.42068386
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 24278
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std (the discriminator's standardisation)
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 40.81844883

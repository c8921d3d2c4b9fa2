# treward evaluate --reward /work/main/runs/results_ant_standard/irl_proposed/reward.yaml --policy /work/main/runs/results_ant_standard/irl_proposed/policy.bin --bag /work/main/runs/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
reward_expression: 1.702*ankle_3 + 0.4756*torso_wy + 4.331*ankle_3*torso_wy + 49.4*torso_wy^2 + 52.15*ankle_3*torso_wy^2 - 2.271*ankle_4 - 6.697*ankle_4*torso_wy - 6.325*ankle_4*torso_wy^2 - 1.336*ankle_1 + 1.442*ankle_1*torso_wy - 34.49*ankle_1*torso_wy^2 + 15.01*ankle_2 - 2.314*ankle_2*torso_wy + 29.76*ankle_2*torso_wy^2 + 0.01621*ankle_4_vel + 4.351*ankle_3*ankle_4_vel + 37.01*ankle_4_vel^2 + 47.62*ankle_3*ankle_4_vel^2 + 0.895*ankle_2*ankle_4_vel + 73.47*ankle_2*ankle_4_vel^2
reward_parameters: 20
config:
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
  policy_file: /work/main/runs/results_ant_standard/irl_proposed/policy.bin
  pooled:
    episodes: 30
    return_mean: -1845.008436
    return_std: 355.4084854
    mean_x_velocity: -0.01503761549
    mean_length: 967.1
  std_of_seed_means: 126.2621485
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: -1675.940312
        return_std: 551.1922159
        mean_x_velocity: -0.03938863323
        mean_length: 901.3
        returns: [-1849.624152, -1817.342922, -1849.001304, -1847.482766, -26.14117248, -1796.995713, -1928.648328, -1906.020854, -1887.787277, -1850.358629]
        x_velocities: [-0.0040777662, -0.001423240755, 0.0004472078229, -0.004739085415, -0.3564094589, -0.001238933092, 0.0003991116787, -0.01720837837, -0.003616069332, -0.006019719665]
        lengths: [1000, 1000, 1000, 1000, 13, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -1879.791395
        return_std: 106.6215162
        mean_x_velocity: -0.000355889211
        mean_length: 1000
        returns: [-1853.79455, -1863.654155, -1841.136238, -1904.536695, -1767.667347, -1846.740341, -1904.967376, -2176.320951, -1843.552314, -1795.543981]
        x_velocities: [0.004040807824, 0.006972407545, 0.005442103612, -0.004414350412, -4.277029959e-06, -0.003290417228, -0.008830191578, -0.004911750389, 0.0002954331901, 0.001141342357]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: -1979.293601
        return_std: 126.2464947
        mean_x_velocity: -0.005368324029
        mean_length: 1000
        returns: [-2160.474462, -1849.177425, -2157.693464, -1861.001565, -2179.236607, -1894.657194, -1899.024817, -1917.380757, -1974.799182, -1899.490537]
        x_velocities: [-0.009895735939, -0.0006994914477, -0.007343797164, -0.002694993094, -0.008762202485, -0.009452075499, -0.002863072595, -0.01073497852, -0.00173006064, 0.0004931670877]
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
return_ratio: -0.4519169147
correlation:
  pearson: 0.8608664989
  pearson_without_learner: 0.6241717995
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, -5209.432782, 1000]
    - [expert_policy_rollouts, 4618.571769, -5227.58578, 1000]
    - [expert_policy_rollouts, 4713.150117, -5214.956392, 1000]
    - [expert_policy_rollouts, 4584.819919, -5220.685683, 1000]
    - [expert_policy_rollouts, 3115.990905, -7159.027094, 1000]
    - [expert_policy_rollouts, 4323.493769, -5220.860459, 1000]
    - [expert_policy_rollouts, 1426.172141, -1818.307671, 344]
    - [expert_policy_rollouts, 4687.118011, -5211.238147, 1000]
    - [expert_policy_rollouts, 4526.001707, -5233.265009, 1000]
    - [expert_policy_rollouts, 4421.071121, -5266.528788, 1000]
    - [expert_policy_rollouts, 4721.75916, -5228.129995, 1000]
    - [expert_policy_rollouts, 4462.975749, -5242.618462, 1000]
    - [expert_policy_rollouts, 4487.33758, -5254.482152, 1000]
    - [expert_policy_rollouts, 4743.405292, -5211.782581, 1000]
    - [expert_policy_rollouts, 1663.398642, -2190.483471, 415]
    - [expert_policy_rollouts, 4503.060514, -5216.936406, 1000]
    - [expert_policy_rollouts, 4874.589955, -5218.178796, 1000]
    - [expert_policy_rollouts, 4596.771937, -5262.59015, 1000]
    - [expert_policy_rollouts, 4438.499485, -5212.433445, 1000]
    - [expert_policy_rollouts, 4386.935092, -5245.704827, 1000]
    - [expert_policy_rollouts, 4715.277705, -5186.698924, 1000]
    - [expert_policy_rollouts, 4710.338422, -5199.199171, 1000]
    - [expert_policy_rollouts, 4475.328624, -5228.456852, 1000]
    - [expert_policy_rollouts, 4564.392425, -5221.589062, 1000]
    - [expert_policy_rollouts, 4239.173107, -5235.88535, 1000]
    - [expert_policy_rollouts, 4559.725431, -5259.632833, 1000]
    - [expert_policy_rollouts, 4430.643557, -5202.191018, 1000]
    - [expert_policy_rollouts, 4546.42194, -5212.338955, 1000]
    - [expert_policy_rollouts, 4338.351627, -5221.883539, 1000]
    - [expert_policy_rollouts, 4547.180916, -5249.378092, 1000]
    - [expert_policy_rollouts, 4686.01603, -5199.473161, 1000]
    - [expert_policy_rollouts, 4269.014017, -5378.408859, 1000]
    - [expert_policy_rollouts, 4401.10552, -5204.820753, 1000]
    - [expert_policy_rollouts, 4451.760018, -5277.776888, 1000]
    - [expert_policy_rollouts, 4457.259455, -5211.037523, 1000]
    - [expert_policy_rollouts, 4158.123039, -5243.082517, 1000]
    - [expert_policy_rollouts, 4537.628368, -5215.853279, 1000]
    - [expert_policy_rollouts, 4385.821469, -5283.754313, 1000]
    - [expert_policy_rollouts, 4428.636578, -5317.747829, 1000]
    - [expert_policy_rollouts, 4426.368508, -5260.576622, 1000]
    - [expert_policy_rollouts, 4567.278251, -5221.230606, 1000]
    - [expert_policy_rollouts, 4564.998239, -5215.414884, 1000]
    - [expert_policy_rollouts, 4654.572562, -5207.786246, 1000]
    - [expert_policy_rollouts, 1063.799356, -1319.780216, 252]
    - [expert_policy_rollouts, 2925.405078, -7888.625362, 1000]
    - [expert_policy_rollouts, 4642.035398, -5316.741916, 1000]
    - [expert_policy_rollouts, 4451.679536, -5222.859416, 1000]
    - [expert_policy_rollouts, 4328.118637, -5255.282981, 1000]
    - [expert_policy_rollouts, 4492.387946, -5218.358665, 1000]
    - [expert_policy_rollouts, 4689.797765, -5199.63623, 1000]
    - [non_expert_policy_rollouts, 820.5572734, -7305.863718, 1000]
    - [non_expert_policy_rollouts, 665.1884675, -7574.959915, 1000]
    - [non_expert_policy_rollouts, 839.8616272, -7361.587104, 1000]
    - [non_expert_policy_rollouts, 493.4497837, -6489.230964, 1000]
    - [non_expert_policy_rollouts, 822.5158354, -7249.370354, 1000]
    - [non_expert_policy_rollouts, 859.6828569, -7258.363765, 1000]
    - [non_expert_policy_rollouts, 840.6451451, -7376.907964, 1000]
    - [non_expert_policy_rollouts, 450.5923454, -11432.02199, 1000]
    - [non_expert_policy_rollouts, 666.17121, -7267.420243, 1000]
    - [non_expert_policy_rollouts, 845.8402159, -6705.521479, 1000]
    - [non_expert_policy_rollouts, 833.8819231, -7272.095118, 1000]
    - [non_expert_policy_rollouts, 838.1905598, -7281.862249, 1000]
    - [non_expert_policy_rollouts, 836.2307477, -7226.642748, 1000]
    - [non_expert_policy_rollouts, 436.3356702, -6903.292135, 1000]
    - [non_expert_policy_rollouts, 501.7621489, -12080.62062, 1000]
    - [non_expert_policy_rollouts, 859.3977794, -7244.53955, 1000]
    - [non_expert_policy_rollouts, 830.1788231, -7330.392944, 1000]
    - [non_expert_policy_rollouts, 858.0933623, -7265.210423, 1000]
    - [non_expert_policy_rollouts, 846.1078423, -7309.981864, 1000]
    - [non_expert_policy_rollouts, 671.9733438, -12042.11267, 1000]
    - [non_expert_policy_rollouts, 324.230898, -6534.444215, 1000]
    - [non_expert_policy_rollouts, 383.6621064, -11923.62818, 1000]
    - [non_expert_policy_rollouts, 818.6221998, -7231.834119, 1000]
    - [non_expert_policy_rollouts, 837.5794426, -7254.361564, 1000]
    - [non_expert_policy_rollouts, 851.2356428, -7271.338181, 1000]
    - [non_expert_policy_rollouts, 849.8740072, -7272.494541, 1000]
    - [non_expert_policy_rollouts, 450.712607, -6588.098016, 1000]
    - [non_expert_policy_rollouts, 824.8736475, -7293.975482, 1000]
    - [non_expert_policy_rollouts, 821.2058553, -7366.91149, 1000]
    - [non_expert_policy_rollouts, 826.3286495, -7240.637707, 1000]
    - [non_expert_policy_rollouts, 723.086977, -6926.797065, 1000]
    - [non_expert_policy_rollouts, 854.1066147, -7249.694897, 1000]
    - [non_expert_policy_rollouts, 838.544807, -7246.240647, 1000]
    - [non_expert_policy_rollouts, 864.8085011, -7281.08272, 1000]
    - [non_expert_policy_rollouts, 852.6646977, -7280.856289, 1000]
    - [non_expert_policy_rollouts, 810.4984037, -7277.893668, 1000]
    - [non_expert_policy_rollouts, 854.187214, -7295.687416, 1000]
    - [non_expert_policy_rollouts, 832.4751313, -7258.342524, 1000]
    - [non_expert_policy_rollouts, 855.3347233, -7253.596743, 1000]
    - [non_expert_policy_rollouts, 848.6498995, -7274.27592, 1000]
    - [non_expert_policy_rollouts, 541.3894613, -7255.018995, 1000]
    - [non_expert_policy_rollouts, 862.0983079, -7232.054674, 1000]
    - [non_expert_policy_rollouts, 858.9013494, -7274.474666, 1000]
    - [non_expert_policy_rollouts, 384.6296104, -6687.97387, 1000]
    - [non_expert_policy_rollouts, 483.5144245, -6484.076275, 1000]
    - [non_expert_policy_rollouts, 850.9709165, -7238.795809, 1000]
    - [non_expert_policy_rollouts, 859.5083694, -7234.680784, 1000]
    - [non_expert_policy_rollouts, 805.9670199, -7248.752202, 1000]
    - [non_expert_policy_rollouts, 854.5323475, -7252.480824, 1000]
    - [non_expert_policy_rollouts, 865.1487311, -7264.617815, 1000]
    - [learner_rollouts, -1832.228323, -12652.82815, 1000]
    - [learner_rollouts, -1957.794702, -12654.80847, 1000]
    - [learner_rollouts, -2046.19974, -12657.14125, 1000]
    - [learner_rollouts, -1826.19974, -12651.01427, 1000]
    - [learner_rollouts, -2192.266399, -12654.76524, 1000]
    - [learner_rollouts, -2203.283932, -12657.0094, 1000]
    - [learner_rollouts, -1774.277769, -12657.16159, 1000]
    - [learner_rollouts, -1855.175017, -12656.08086, 1000]
    - [learner_rollouts, -1914.542302, -12652.69429, 1000]
    - [learner_rollouts, -1797.353671, -12641.68381, 1000]
    - [learner_rollouts, -1941.583715, -12649.46083, 1000]
    - [learner_rollouts, -1839.403555, -12656.69821, 1000]
    - [learner_rollouts, -1790.600676, -12656.73655, 1000]
    - [learner_rollouts, -2212.510015, -12656.58029, 1000]
    - [learner_rollouts, -1897.337276, -12655.88617, 1000]
    - [learner_rollouts, -16.60403767, -106.7319893, 12]
    - [learner_rollouts, -1825.678539, -12660.49748, 1000]
    - [learner_rollouts, -1858.214368, -12654.76823, 1000]
    - [learner_rollouts, -2000.211976, -12656.38455, 1000]
    - [learner_rollouts, -1705.919423, -12650.99296, 1000]
    - [learner_rollouts, -1833.168525, -12652.94699, 1000]
    - [learner_rollouts, -1847.752416, -12657.62366, 1000]
    - [learner_rollouts, -1831.135244, -12655.0628, 1000]
    - [learner_rollouts, -1788.278936, -12656.07698, 1000]
    - [learner_rollouts, -1947.251441, -12657.48078, 1000]
    - [learner_rollouts, -1586.406635, -12217.19305, 1000]
    - [learner_rollouts, -1778.610434, -12654.70879, 1000]
    - [learner_rollouts, -2237.463874, -12652.10554, 1000]
    - [learner_rollouts, -1814.559639, -12655.62252, 1000]
    - [learner_rollouts, -1837.99766, -12652.73507, 1000]
    - [learner_rollouts, -1882.832212, -12652.89305, 1000]
    - [learner_rollouts, -1904.644246, -12661.88744, 1000]
    - [learner_rollouts, -1861.552702, -12655.3896, 1000]
    - [learner_rollouts, -1891.421872, -12652.94039, 1000]
    - [learner_rollouts, -2133.825914, -12653.7618, 1000]
    - [learner_rollouts, -1953.833609, -12656.71914, 1000]
    - [learner_rollouts, -2072.156115, -12653.97416, 1000]
    - [learner_rollouts, -1816.278184, -12642.69014, 1000]
    - [learner_rollouts, -1728.462433, -12673.08921, 1000]
    - [learner_rollouts, -1836.654834, -12654.91935, 1000]
    - [learner_rollouts, -1909.410692, -12656.83824, 1000]
    - [learner_rollouts, -1885.74084, -12652.34945, 1000]
    - [learner_rollouts, -1893.659389, -12653.35324, 1000]
    - [learner_rollouts, -1824.271819, -12655.64461, 1000]
    - [learner_rollouts, -1734.663975, -12652.81544, 1000]
    - [learner_rollouts, -2089.670454, -12653.03174, 1000]
    - [learner_rollouts, -1811.767196, -12650.26673, 1000]
    - [learner_rollouts, -1876.942944, -12655.22302, 1000]
    - [learner_rollouts, -2211.511704, -12650.78196, 1000]
    - [learner_rollouts, -2070.321596, -12656.36027, 1000]
wasserstein:
  w1: 1.40828487
  w2: 1.418990047
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 29013
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 68.54572276

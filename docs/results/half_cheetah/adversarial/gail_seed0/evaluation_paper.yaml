# treward evaluate --reward runs/hc_gail_s0/discriminator.bin --policy runs/hc_gail_s0/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: GAIL discriminator D(s, s'), MLP 34-64-64-1, reward -log(1 - D), 6465 parameters
reward_parameters: 6465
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
  policy_file: runs/hc_gail_s0/policy.bin
  pooled:
    episodes: 5
    return_mean: 2875.300626
    return_std: 1055.93946
    mean_x_velocity: 3.203093387
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 2875.300626
        return_std: 1055.93946
        mean_x_velocity: 3.203093387
        mean_length: 1000
        returns: [2029.156759, 4879.296073, 2986.340845, 2354.235482, 2127.473972]
        x_velocities: [2.336811386, 5.275241174, 3.319591386, 2.653820167, 2.430002822]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/half_cheetah_expert.bin
  pooled:
    episodes: 5
    return_mean: 5260.102588
    return_std: 101.4110048
    mean_x_velocity: 5.664724872
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 5260.102588
        return_std: 101.4110048
        mean_x_velocity: 5.664724872
        mean_length: 1000
        returns: [5370.042553, 5143.602599, 5326.935645, 5328.654569, 5131.277573]
        x_velocities: [5.782355798, 5.547595691, 5.731279467, 5.728710643, 5.533682762]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 100
  return_mean: 5260.170677
  return_std: 68.52549585
expert_reference: expert_demos
expert_return: 5260.170677
return_ratio: 0.5466173634
correlation:
  pearson: 0.3632395121
  pearson_without_learner: 0.9941817379
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5158.480718, 837.8701725, 1000]
    - [expert_policy_rollouts, 5306.190186, 876.8811821, 1000]
    - [expert_policy_rollouts, 5278.266894, 866.6027366, 1000]
    - [expert_policy_rollouts, 5289.237166, 866.7925919, 1000]
    - [expert_policy_rollouts, 5317.234586, 874.5401937, 1000]
    - [expert_policy_rollouts, 5295.697117, 877.0288121, 1000]
    - [expert_policy_rollouts, 5280.064495, 879.5339116, 1000]
    - [expert_policy_rollouts, 5195.109626, 872.8892012, 1000]
    - [expert_policy_rollouts, 5286.812342, 877.2394658, 1000]
    - [expert_policy_rollouts, 5168.657179, 822.8111645, 1000]
    - [expert_policy_rollouts, 5225.300539, 854.1559927, 1000]
    - [expert_policy_rollouts, 5264.485501, 852.737297, 1000]
    - [expert_policy_rollouts, 5314.265324, 865.2184083, 1000]
    - [expert_policy_rollouts, 5262.925005, 868.5888619, 1000]
    - [expert_policy_rollouts, 5243.367916, 901.7451687, 1000]
    - [expert_policy_rollouts, 5316.509326, 905.611185, 1000]
    - [expert_policy_rollouts, 5313.257801, 909.8663034, 1000]
    - [expert_policy_rollouts, 5312.836186, 878.7190921, 1000]
    - [expert_policy_rollouts, 5296.165388, 899.6472703, 1000]
    - [expert_policy_rollouts, 5221.650454, 864.4104156, 1000]
    - [expert_policy_rollouts, 5304.250631, 877.0397761, 1000]
    - [expert_policy_rollouts, 5336.449396, 891.5870426, 1000]
    - [expert_policy_rollouts, 5354.515982, 912.9474737, 1000]
    - [expert_policy_rollouts, 5252.57395, 875.6566072, 1000]
    - [expert_policy_rollouts, 5168.702374, 827.8243539, 1000]
    - [expert_policy_rollouts, 5190.24278, 855.0135294, 1000]
    - [expert_policy_rollouts, 5141.616356, 832.1408029, 1000]
    - [expert_policy_rollouts, 5247.755739, 880.5576475, 1000]
    - [expert_policy_rollouts, 5309.388735, 892.4696752, 1000]
    - [expert_policy_rollouts, 5077.423717, 795.5695775, 1000]
    - [expert_policy_rollouts, 5157.361586, 858.9042759, 1000]
    - [expert_policy_rollouts, 5283.078346, 885.217022, 1000]
    - [expert_policy_rollouts, 5244.460619, 878.2554424, 1000]
    - [expert_policy_rollouts, 5291.260235, 902.0025323, 1000]
    - [expert_policy_rollouts, 5324.267012, 934.9229213, 1000]
    - [expert_policy_rollouts, 5251.785721, 877.3074936, 1000]
    - [expert_policy_rollouts, 5142.360501, 856.7860739, 1000]
    - [expert_policy_rollouts, 5312.519021, 868.1110891, 1000]
    - [expert_policy_rollouts, 5200.854437, 878.9420709, 1000]
    - [expert_policy_rollouts, 5230.06777, 877.2013992, 1000]
    - [expert_policy_rollouts, 5107.340802, 821.5994193, 1000]
    - [expert_policy_rollouts, 5261.05288, 870.4394718, 1000]
    - [expert_policy_rollouts, 5337.75069, 912.9462825, 1000]
    - [expert_policy_rollouts, 5243.775144, 864.3747624, 1000]
    - [expert_policy_rollouts, 5273.006623, 887.1042712, 1000]
    - [expert_policy_rollouts, 5313.206934, 900.3509677, 1000]
    - [expert_policy_rollouts, 5329.450493, 862.2943478, 1000]
    - [expert_policy_rollouts, 5283.946638, 866.4376561, 1000]
    - [expert_policy_rollouts, 5348.098479, 887.522514, 1000]
    - [expert_policy_rollouts, 5249.163321, 874.5448794, 1000]
    - [non_expert_demos, 2174.461132, 432.8684832, 1000]
    - [non_expert_demos, 2238.504833, 409.4421261, 1000]
    - [non_expert_demos, 2381.159331, 423.4095747, 1000]
    - [non_expert_demos, 2290.359535, 378.5928824, 1000]
    - [non_expert_demos, 2030.073683, 434.9936373, 1000]
    - [non_expert_demos, 2463.701224, 408.9377688, 1000]
    - [non_expert_demos, 2285.122749, 437.0024434, 1000]
    - [non_expert_demos, 2283.553456, 406.34733, 1000]
    - [non_expert_demos, 2126.655732, 414.3767788, 1000]
    - [non_expert_demos, 2286.56797, 427.1139405, 1000]
    - [non_expert_demos, 2312.804213, 423.4793615, 1000]
    - [non_expert_demos, 2064.029238, 429.6190232, 1000]
    - [non_expert_demos, 2453.879998, 409.6587743, 1000]
    - [non_expert_demos, 1957.985227, 431.4284352, 1000]
    - [non_expert_demos, 2253.091117, 399.1332842, 1000]
    - [non_expert_demos, 2369.583829, 412.0460497, 1000]
    - [non_expert_demos, 2397.543881, 408.7418902, 1000]
    - [non_expert_demos, 2465.650439, 423.996333, 1000]
    - [non_expert_demos, 2194.465919, 423.013025, 1000]
    - [non_expert_demos, 2262.963228, 401.1922807, 1000]
    - [learner_rollouts, 2259.653169, 867.1568928, 1000]
    - [learner_rollouts, 2157.460333, 874.5652342, 1000]
    - [learner_rollouts, 2122.192466, 855.0245125, 1000]
    - [learner_rollouts, 2035.070167, 865.8038508, 1000]
    - [learner_rollouts, 3864.807059, 888.2188253, 1000]
    - [learner_rollouts, 4720.507764, 910.257737, 1000]
    - [learner_rollouts, 2050.098266, 870.8037302, 1000]
    - [learner_rollouts, 2171.877837, 861.6887321, 1000]
    - [learner_rollouts, 2111.281928, 887.1935818, 1000]
    - [learner_rollouts, 2052.091941, 868.4718688, 1000]
    - [learner_rollouts, 2129.114541, 885.8909591, 1000]
    - [learner_rollouts, 2234.28952, 850.2070472, 1000]
    - [learner_rollouts, 1970.327742, 879.9109273, 1000]
    - [learner_rollouts, 2012.008775, 889.0374612, 1000]
    - [learner_rollouts, 3089.281612, 873.8791645, 1000]
    - [learner_rollouts, 3281.64212, 844.9610586, 1000]
    - [learner_rollouts, 2176.219266, 854.311689, 1000]
    - [learner_rollouts, 3121.235124, 890.6927922, 1000]
    - [learner_rollouts, 2272.263408, 856.1476969, 1000]
    - [learner_rollouts, 2124.46731, 873.7690145, 1000]
    - [learner_rollouts, 2182.912539, 840.6893518, 1000]
    - [learner_rollouts, 1989.789826, 882.900284, 1000]
    - [learner_rollouts, 4068.075129, 905.680659, 1000]
    - [learner_rollouts, 2046.721994, 883.7023303, 1000]
    - [learner_rollouts, 4455.504355, 910.8225087, 1000]
    - [learner_rollouts, 2105.911677, 882.214352, 1000]
    - [learner_rollouts, 2321.28021, 864.7412044, 1000]
    - [learner_rollouts, 2175.618485, 842.3129283, 1000]
    - [learner_rollouts, 2153.96123, 845.5001564, 1000]
    - [learner_rollouts, 2028.432869, 886.1474216, 1000]
    - [learner_rollouts, 2063.180529, 874.2133327, 1000]
    - [learner_rollouts, 2156.906996, 870.109559, 1000]
    - [learner_rollouts, 1890.974376, 913.1587548, 1000]
    - [learner_rollouts, 2245.354873, 849.3376825, 1000]
    - [learner_rollouts, 2032.427148, 871.3884233, 1000]
    - [learner_rollouts, 1883.611692, 907.7458416, 1000]
    - [learner_rollouts, 3012.13746, 889.0437011, 1000]
    - [learner_rollouts, 2802.536963, 893.7348858, 1000]
    - [learner_rollouts, 2124.932251, 830.5982916, 1000]
    - [learner_rollouts, 2014.110826, 860.9642019, 1000]
    - [learner_rollouts, 2241.309063, 856.973682, 1000]
    - [learner_rollouts, 2087.149456, 891.9890657, 1000]
    - [learner_rollouts, 3037.216898, 862.7779898, 1000]
    - [learner_rollouts, 3740.131275, 894.1446883, 1000]
    - [learner_rollouts, 2081.854527, 882.1786334, 1000]
    - [learner_rollouts, 4906.24344, 926.3837093, 1000]
    - [learner_rollouts, 2136.119062, 842.9414104, 1000]
    - [learner_rollouts, 2896.056255, 883.952511, 1000]
    - [learner_rollouts, 2474.647071, 841.1248758, 1000]
    - [learner_rollouts, 2137.958147, 837.9711251, 1000]
    - [learner_rollouts, 2199.884103, 853.5274682, 1000]
    - [learner_rollouts, 3512.412675, 895.8270345, 1000]
    - [learner_rollouts, 4344.195382, 915.8737289, 1000]
    - [learner_rollouts, 2228.163985, 838.7618392, 1000]
    - [learner_rollouts, 2373.586544, 793.5257038, 1000]
    - [learner_rollouts, 3668.611506, 901.3035257, 1000]
    - [learner_rollouts, 2144.3929, 851.6110979, 1000]
    - [learner_rollouts, 4672.134055, 908.9079545, 1000]
    - [learner_rollouts, 2163.617578, 867.2116007, 1000]
    - [learner_rollouts, 1996.976225, 911.3596525, 1000]
    - [learner_rollouts, 2233.940799, 819.0424481, 1000]
    - [learner_rollouts, 2031.645609, 882.4259639, 1000]
    - [learner_rollouts, 4658.655964, 905.5180537, 1000]
    - [learner_rollouts, 2150.717826, 813.9118965, 1000]
    - [learner_rollouts, 2084.580735, 906.8792622, 1000]
    - [learner_rollouts, 2184.868763, 872.6439997, 1000]
    - [learner_rollouts, 2188.284229, 845.1699769, 1000]
    - [learner_rollouts, 2217.102812, 879.5356433, 1000]
    - [learner_rollouts, 2102.907375, 885.3629485, 1000]
    - [learner_rollouts, 2165.667477, 831.9497595, 1000]
    - [learner_rollouts, 4745.646704, 927.958838, 1000]
    - [learner_rollouts, 3250.352408, 902.4576559, 1000]
    - [learner_rollouts, 4997.743183, 935.4232814, 1000]
    - [learner_rollouts, 2294.873672, 843.0713512, 1000]
    - [learner_rollouts, 2972.839694, 874.7655279, 1000]
    - [learner_rollouts, 4195.929891, 900.5150554, 1000]
    - [learner_rollouts, 3683.026645, 900.8181576, 1000]
    - [learner_rollouts, 2164.636764, 843.4056327, 1000]
    - [learner_rollouts, 2932.720498, 858.9135419, 1000]
    - [learner_rollouts, 2361.217882, 828.2200125, 1000]
wasserstein:
  w1: 3.135053827
  w2: 3.339624101
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std (the discriminator's standardisation)
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 9.549608979

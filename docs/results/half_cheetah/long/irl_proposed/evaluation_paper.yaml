# treward evaluate --reward runs/hc_long_s0/reward.yaml --policy runs/hc_long_s0/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: 38.98*rootx_vel + 0.2979*rooty_vel + 1.632*ffoot_vel + 10.41*rootx_vel*rooty_vel - 11.41*rootx_vel*ffoot_vel - 5.854*rooty_vel*ffoot_vel - 52.91*rootx_vel*rooty_vel*ffoot_vel + 4.178*ffoot + 24.76*ffoot*rootx_vel - 15.35*rootx_vel^2 - 26.43*ffoot*rootx_vel^2 - 6.348*rootx_vel^3
reward_parameters: 12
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
  policy_file: runs/hc_long_s0/policy.bin
  pooled:
    episodes: 5
    return_mean: 6442.055424
    return_std: 49.51513621
    mean_x_velocity: 6.835110421
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 6442.055424
        return_std: 49.51513621
        mean_x_velocity: 6.835110421
        mean_length: 1000
        returns: [6482.211669, 6518.319525, 6397.8932, 6394.327088, 6417.525639]
        x_velocities: [6.876301457, 6.91227746, 6.789266237, 6.785259042, 6.812447911]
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
return_ratio: 1.224685627
correlation:
  pearson: 0.9891993773
  pearson_without_learner: 0.9998422119
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5158.480718, 12756.35196, 1000]
    - [expert_policy_rollouts, 5306.190186, 13099.01797, 1000]
    - [expert_policy_rollouts, 5278.266894, 13123.52034, 1000]
    - [expert_policy_rollouts, 5289.237166, 13121.71782, 1000]
    - [expert_policy_rollouts, 5317.234586, 13219.09954, 1000]
    - [expert_policy_rollouts, 5295.697117, 13129.64188, 1000]
    - [expert_policy_rollouts, 5280.064495, 13023.80838, 1000]
    - [expert_policy_rollouts, 5195.109626, 12681.72245, 1000]
    - [expert_policy_rollouts, 5286.812342, 12982.25684, 1000]
    - [expert_policy_rollouts, 5168.657179, 12627.94824, 1000]
    - [expert_policy_rollouts, 5225.300539, 12840.73127, 1000]
    - [expert_policy_rollouts, 5264.485501, 12910.44435, 1000]
    - [expert_policy_rollouts, 5314.265324, 13232.23869, 1000]
    - [expert_policy_rollouts, 5262.925005, 13094.59524, 1000]
    - [expert_policy_rollouts, 5243.367916, 12643.60816, 1000]
    - [expert_policy_rollouts, 5316.509326, 13185.97481, 1000]
    - [expert_policy_rollouts, 5313.257801, 13112.80239, 1000]
    - [expert_policy_rollouts, 5312.836186, 13220.60139, 1000]
    - [expert_policy_rollouts, 5296.165388, 12988.94089, 1000]
    - [expert_policy_rollouts, 5221.650454, 12711.89208, 1000]
    - [expert_policy_rollouts, 5304.250631, 13180.05038, 1000]
    - [expert_policy_rollouts, 5336.449396, 13399.09435, 1000]
    - [expert_policy_rollouts, 5354.515982, 13196.96085, 1000]
    - [expert_policy_rollouts, 5252.57395, 12778.80088, 1000]
    - [expert_policy_rollouts, 5168.702374, 12709.61254, 1000]
    - [expert_policy_rollouts, 5190.24278, 12514.33773, 1000]
    - [expert_policy_rollouts, 5141.616356, 12474.49192, 1000]
    - [expert_policy_rollouts, 5247.755739, 12880.24649, 1000]
    - [expert_policy_rollouts, 5309.388735, 13033.38082, 1000]
    - [expert_policy_rollouts, 5077.423717, 12239.73501, 1000]
    - [expert_policy_rollouts, 5157.361586, 12633.52476, 1000]
    - [expert_policy_rollouts, 5283.078346, 13143.08517, 1000]
    - [expert_policy_rollouts, 5244.460619, 12904.84282, 1000]
    - [expert_policy_rollouts, 5291.260235, 13044.85792, 1000]
    - [expert_policy_rollouts, 5324.267012, 13078.57235, 1000]
    - [expert_policy_rollouts, 5251.785721, 13055.62795, 1000]
    - [expert_policy_rollouts, 5142.360501, 12471.78154, 1000]
    - [expert_policy_rollouts, 5312.519021, 13257.06514, 1000]
    - [expert_policy_rollouts, 5200.854437, 12902.45124, 1000]
    - [expert_policy_rollouts, 5230.06777, 12950.77038, 1000]
    - [expert_policy_rollouts, 5107.340802, 12498.4386, 1000]
    - [expert_policy_rollouts, 5261.05288, 13152.00983, 1000]
    - [expert_policy_rollouts, 5337.75069, 13308.85958, 1000]
    - [expert_policy_rollouts, 5243.775144, 12887.09849, 1000]
    - [expert_policy_rollouts, 5273.006623, 12937.36906, 1000]
    - [expert_policy_rollouts, 5313.206934, 13341.30287, 1000]
    - [expert_policy_rollouts, 5329.450493, 13333.90255, 1000]
    - [expert_policy_rollouts, 5283.946638, 13050.70271, 1000]
    - [expert_policy_rollouts, 5348.098479, 13102.86424, 1000]
    - [expert_policy_rollouts, 5249.163321, 13012.19143, 1000]
    - [non_expert_demos, 2174.461132, -3190.706199, 1000]
    - [non_expert_demos, 2238.504833, -2865.054823, 1000]
    - [non_expert_demos, 2381.159331, -2058.600753, 1000]
    - [non_expert_demos, 2290.359535, -2590.79998, 1000]
    - [non_expert_demos, 2030.073683, -4043.998987, 1000]
    - [non_expert_demos, 2463.701224, -1625.608899, 1000]
    - [non_expert_demos, 2285.122749, -2621.031141, 1000]
    - [non_expert_demos, 2283.553456, -2651.558174, 1000]
    - [non_expert_demos, 2126.655732, -3489.847003, 1000]
    - [non_expert_demos, 2286.56797, -2707.690217, 1000]
    - [non_expert_demos, 2312.804213, -2462.750692, 1000]
    - [non_expert_demos, 2064.029238, -3840.597225, 1000]
    - [non_expert_demos, 2453.879998, -1687.790337, 1000]
    - [non_expert_demos, 1957.985227, -4417.117791, 1000]
    - [non_expert_demos, 2253.091117, -2733.226987, 1000]
    - [non_expert_demos, 2369.583829, -2107.089546, 1000]
    - [non_expert_demos, 2397.543881, -2011.801452, 1000]
    - [non_expert_demos, 2465.650439, -1726.994159, 1000]
    - [non_expert_demos, 2194.465919, -3222.311046, 1000]
    - [non_expert_demos, 2262.963228, -2718.778024, 1000]
    - [learner_rollouts, 6380.001832, 16467.00845, 1000]
    - [learner_rollouts, 6634.450997, 16859.35225, 1000]
    - [learner_rollouts, 6466.35778, 16609.3083, 1000]
    - [learner_rollouts, 6493.503048, 16692.42491, 1000]
    - [learner_rollouts, 6286.250866, 16158.8094, 1000]
    - [learner_rollouts, 6479.515158, 16611.37357, 1000]
    - [learner_rollouts, 6505.751281, 16277.80376, 1000]
    - [learner_rollouts, 6320.363594, 16094.57311, 1000]
    - [learner_rollouts, 6577.708455, 16838.29668, 1000]
    - [learner_rollouts, 6280.954488, 16108.06543, 1000]
    - [learner_rollouts, 6347.023538, 16276.3451, 1000]
    - [learner_rollouts, 6627.01345, 16795.30187, 1000]
    - [learner_rollouts, 6585.053408, 16710.2639, 1000]
    - [learner_rollouts, 6376.85212, 16319.80543, 1000]
    - [learner_rollouts, 6378.035588, 16382.34617, 1000]
    - [learner_rollouts, 6233.447806, 15967.3308, 1000]
    - [learner_rollouts, 6459.5213, 16508.77574, 1000]
    - [learner_rollouts, 6442.267459, 16473.88511, 1000]
    - [learner_rollouts, 6418.960639, 16444.24207, 1000]
    - [learner_rollouts, 6305.354658, 16161.0986, 1000]
    - [learner_rollouts, 6545.573315, 16839.48471, 1000]
    - [learner_rollouts, 6561.410692, 16740.14335, 1000]
    - [learner_rollouts, 6385.29344, 16372.27886, 1000]
    - [learner_rollouts, 6473.040738, 16600.01313, 1000]
    - [learner_rollouts, 6444.00992, 16647.59308, 1000]
    - [learner_rollouts, 6467.624567, 16501.43477, 1000]
    - [learner_rollouts, 6422.778952, 16357.95807, 1000]
    - [learner_rollouts, 6359.953573, 16419.76544, 1000]
    - [learner_rollouts, 6453.862009, 16532.55801, 1000]
    - [learner_rollouts, 6622.810162, 16918.20137, 1000]
    - [learner_rollouts, 6316.53664, 16196.39229, 1000]
    - [learner_rollouts, 6390.523203, 16531.11516, 1000]
    - [learner_rollouts, 6594.12757, 16749.74679, 1000]
    - [learner_rollouts, 6650.96355, 17078.93735, 1000]
    - [learner_rollouts, 6517.487731, 16597.07255, 1000]
    - [learner_rollouts, 6589.525202, 16936.30571, 1000]
    - [learner_rollouts, 6379.684178, 16229.52724, 1000]
    - [learner_rollouts, 6344.471162, 16336.34055, 1000]
    - [learner_rollouts, 6376.238463, 16232.31397, 1000]
    - [learner_rollouts, 6427.634768, 16511.54432, 1000]
    - [learner_rollouts, 6468.449328, 16508.52926, 1000]
    - [learner_rollouts, 6339.984547, 16137.71522, 1000]
    - [learner_rollouts, 6515.141174, 16744.97945, 1000]
    - [learner_rollouts, 6609.849321, 16854.12866, 1000]
    - [learner_rollouts, 6467.194352, 16635.7714, 1000]
    - [learner_rollouts, 6539.334456, 16763.28656, 1000]
    - [learner_rollouts, 6388.37189, 16401.70797, 1000]
    - [learner_rollouts, 6349.632679, 16170.10324, 1000]
    - [learner_rollouts, 6381.259266, 16359.47737, 1000]
    - [learner_rollouts, 6402.366841, 16236.49694, 1000]
    - [learner_rollouts, 6445.670168, 16583.24231, 1000]
    - [learner_rollouts, 6525.960524, 16673.39304, 1000]
    - [learner_rollouts, 6416.694732, 16441.85142, 1000]
    - [learner_rollouts, 6306.778393, 16246.12865, 1000]
    - [learner_rollouts, 6391.324212, 16501.42677, 1000]
    - [learner_rollouts, 6364.360901, 16318.11692, 1000]
    - [learner_rollouts, 6559.691236, 16738.06399, 1000]
    - [learner_rollouts, 6430.950503, 16442.39335, 1000]
    - [learner_rollouts, 6509.164947, 16622.06154, 1000]
    - [learner_rollouts, 6393.379737, 16445.9705, 1000]
    - [learner_rollouts, 6398.399995, 16392.80551, 1000]
    - [learner_rollouts, 6324.281199, 16231.02622, 1000]
    - [learner_rollouts, 6268.625611, 16031.13332, 1000]
    - [learner_rollouts, 6324.216566, 16241.92076, 1000]
    - [learner_rollouts, 6487.749605, 16444.56626, 1000]
    - [learner_rollouts, 6473.489216, 16638.83736, 1000]
    - [learner_rollouts, 6329.307847, 16364.88516, 1000]
    - [learner_rollouts, 6460.721953, 16584.4374, 1000]
    - [learner_rollouts, 6422.777375, 16415.73512, 1000]
    - [learner_rollouts, 6370.000504, 16237.94366, 1000]
    - [learner_rollouts, 6271.906175, 16048.12433, 1000]
    - [learner_rollouts, 6562.00388, 16840.24365, 1000]
    - [learner_rollouts, 6334.991827, 16268.6052, 1000]
    - [learner_rollouts, 6534.025515, 16844.60127, 1000]
    - [learner_rollouts, 6645.018951, 16952.82977, 1000]
    - [learner_rollouts, 6312.658498, 16037.1843, 1000]
    - [learner_rollouts, 6482.366419, 16490.81392, 1000]
    - [learner_rollouts, 6561.705843, 16759.56506, 1000]
    - [learner_rollouts, 6563.325542, 16719.15213, 1000]
    - [learner_rollouts, 6608.504834, 16880.93032, 1000]
wasserstein:
  w1: 0.5937957947
  w2: 0.6167250156
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 4.797769235

# treward evaluate --reward runs/hc_s2/reward.yaml --policy runs/hc_s2/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: 53.9*rootx_vel - 2.483*rooty_vel + 1.347*ffoot_vel - 7.706*rootx_vel*rooty_vel - 44.33*rootx_vel*ffoot_vel - 5.009*rooty_vel*ffoot_vel - 45*rootx_vel*rooty_vel*ffoot_vel + 1.704*ffoot + 4.989*ffoot*rootx_vel + 46.18*rootx_vel^2 - 25.77*ffoot*rootx_vel^2 + 131.3*rootx_vel^3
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
  policy_file: runs/hc_s2/policy.bin
  pooled:
    episodes: 5
    return_mean: 6003.681856
    return_std: 116.9828663
    mean_x_velocity: 6.428935015
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 6003.681856
        return_std: 116.9828663
        mean_x_velocity: 6.428935015
        mean_length: 1000
        returns: [6051.317244, 6120.418936, 6000.549203, 6063.631016, 5782.492879]
        x_velocities: [6.477078119, 6.549584943, 6.42653932, 6.484135043, 6.207337648]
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
return_ratio: 1.141347349
correlation:
  pearson: 0.9862580049
  pearson_without_learner: 0.9996010467
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5158.480718, 32616.53416, 1000]
    - [expert_policy_rollouts, 5306.190186, 35624.10618, 1000]
    - [expert_policy_rollouts, 5278.266894, 35033.19939, 1000]
    - [expert_policy_rollouts, 5289.237166, 35216.43597, 1000]
    - [expert_policy_rollouts, 5317.234586, 35786.20551, 1000]
    - [expert_policy_rollouts, 5295.697117, 35483.40411, 1000]
    - [expert_policy_rollouts, 5280.064495, 35228.71397, 1000]
    - [expert_policy_rollouts, 5195.109626, 33804.21499, 1000]
    - [expert_policy_rollouts, 5286.812342, 35532.32864, 1000]
    - [expert_policy_rollouts, 5168.657179, 33337.00872, 1000]
    - [expert_policy_rollouts, 5225.300539, 33928.99073, 1000]
    - [expert_policy_rollouts, 5264.485501, 34803.17691, 1000]
    - [expert_policy_rollouts, 5314.265324, 35761.34182, 1000]
    - [expert_policy_rollouts, 5262.925005, 35019.45689, 1000]
    - [expert_policy_rollouts, 5243.367916, 34760.31851, 1000]
    - [expert_policy_rollouts, 5316.509326, 35757.35273, 1000]
    - [expert_policy_rollouts, 5313.257801, 35794.20953, 1000]
    - [expert_policy_rollouts, 5312.836186, 35890.20027, 1000]
    - [expert_policy_rollouts, 5296.165388, 35401.45773, 1000]
    - [expert_policy_rollouts, 5221.650454, 33966.88264, 1000]
    - [expert_policy_rollouts, 5304.250631, 35579.19909, 1000]
    - [expert_policy_rollouts, 5336.449396, 36145.36202, 1000]
    - [expert_policy_rollouts, 5354.515982, 36605.20309, 1000]
    - [expert_policy_rollouts, 5252.57395, 34681.68519, 1000]
    - [expert_policy_rollouts, 5168.702374, 33377.428, 1000]
    - [expert_policy_rollouts, 5190.24278, 33479.96251, 1000]
    - [expert_policy_rollouts, 5141.616356, 32284.37655, 1000]
    - [expert_policy_rollouts, 5247.755739, 34435.69904, 1000]
    - [expert_policy_rollouts, 5309.388735, 35794.30612, 1000]
    - [expert_policy_rollouts, 5077.423717, 31559.51952, 1000]
    - [expert_policy_rollouts, 5157.361586, 32837.7787, 1000]
    - [expert_policy_rollouts, 5283.078346, 35050.42728, 1000]
    - [expert_policy_rollouts, 5244.460619, 34423.7939, 1000]
    - [expert_policy_rollouts, 5291.260235, 35576.90568, 1000]
    - [expert_policy_rollouts, 5324.267012, 36420.54888, 1000]
    - [expert_policy_rollouts, 5251.785721, 34541.32922, 1000]
    - [expert_policy_rollouts, 5142.360501, 32680.51291, 1000]
    - [expert_policy_rollouts, 5312.519021, 35647.85567, 1000]
    - [expert_policy_rollouts, 5200.854437, 33933.4082, 1000]
    - [expert_policy_rollouts, 5230.06777, 34496.26825, 1000]
    - [expert_policy_rollouts, 5107.340802, 31916.28535, 1000]
    - [expert_policy_rollouts, 5261.05288, 34745.88532, 1000]
    - [expert_policy_rollouts, 5337.75069, 36273.02797, 1000]
    - [expert_policy_rollouts, 5243.775144, 34376.67365, 1000]
    - [expert_policy_rollouts, 5273.006623, 35028.15845, 1000]
    - [expert_policy_rollouts, 5313.206934, 35537.24829, 1000]
    - [expert_policy_rollouts, 5329.450493, 36027.56727, 1000]
    - [expert_policy_rollouts, 5283.946638, 35252.26941, 1000]
    - [expert_policy_rollouts, 5348.098479, 36771.62484, 1000]
    - [expert_policy_rollouts, 5249.163321, 34410.38497, 1000]
    - [non_expert_demos, 2174.461132, -3093.145411, 1000]
    - [non_expert_demos, 2238.504833, -2736.860382, 1000]
    - [non_expert_demos, 2381.159331, -1379.366234, 1000]
    - [non_expert_demos, 2290.359535, -2221.369488, 1000]
    - [non_expert_demos, 2030.073683, -4378.765724, 1000]
    - [non_expert_demos, 2463.701224, -677.062466, 1000]
    - [non_expert_demos, 2285.122749, -2276.547849, 1000]
    - [non_expert_demos, 2283.553456, -2245.322653, 1000]
    - [non_expert_demos, 2126.655732, -3524.67227, 1000]
    - [non_expert_demos, 2286.56797, -2172.741723, 1000]
    - [non_expert_demos, 2312.804213, -2009.105938, 1000]
    - [non_expert_demos, 2064.029238, -4102.734589, 1000]
    - [non_expert_demos, 2453.879998, -899.1106434, 1000]
    - [non_expert_demos, 1957.985227, -4963.51427, 1000]
    - [non_expert_demos, 2253.091117, -2436.288419, 1000]
    - [non_expert_demos, 2369.583829, -1470.486175, 1000]
    - [non_expert_demos, 2397.543881, -1334.356662, 1000]
    - [non_expert_demos, 2465.650439, -718.6670073, 1000]
    - [non_expert_demos, 2194.465919, -3069.571477, 1000]
    - [non_expert_demos, 2262.963228, -2449.225296, 1000]
    - [learner_rollouts, 6213.855141, 57186.85149, 1000]
    - [learner_rollouts, 5929.884237, 49284.27878, 1000]
    - [learner_rollouts, 5998.423311, 50708.0202, 1000]
    - [learner_rollouts, 5886.641133, 47781.54954, 1000]
    - [learner_rollouts, 6069.880247, 53083.96263, 1000]
    - [learner_rollouts, 6057.325163, 53130.97987, 1000]
    - [learner_rollouts, 6126.263411, 54571.6554, 1000]
    - [learner_rollouts, 5885.196042, 48211.54075, 1000]
    - [learner_rollouts, 6053.572947, 52982.78307, 1000]
    - [learner_rollouts, 6053.473804, 53029.35661, 1000]
    - [learner_rollouts, 5899.443676, 48965.86942, 1000]
    - [learner_rollouts, 5856.421532, 47541.33224, 1000]
    - [learner_rollouts, 5957.872838, 50086.51534, 1000]
    - [learner_rollouts, 6115.710759, 53769.42343, 1000]
    - [learner_rollouts, 5825.08352, 47294.03795, 1000]
    - [learner_rollouts, 5955.228519, 50521.3908, 1000]
    - [learner_rollouts, 6049.686161, 52356.19396, 1000]
    - [learner_rollouts, 5947.755965, 50214.47696, 1000]
    - [learner_rollouts, 6185.499424, 56158.23241, 1000]
    - [learner_rollouts, 6061.648105, 52557.09262, 1000]
    - [learner_rollouts, 6000.261018, 51138.8004, 1000]
    - [learner_rollouts, 6068.623571, 52749.10944, 1000]
    - [learner_rollouts, 6100.1981, 53402.13549, 1000]
    - [learner_rollouts, 5938.602605, 49461.2785, 1000]
    - [learner_rollouts, 6034.911321, 52046.31433, 1000]
    - [learner_rollouts, 6120.183136, 54361.24554, 1000]
    - [learner_rollouts, 6009.483742, 51623.51613, 1000]
    - [learner_rollouts, 6117.623613, 54313.22928, 1000]
    - [learner_rollouts, 6103.436481, 53574.13596, 1000]
    - [learner_rollouts, 6098.59159, 53291.23553, 1000]
    - [learner_rollouts, 6190.611649, 56124.10477, 1000]
    - [learner_rollouts, 6008.012214, 51684.32033, 1000]
    - [learner_rollouts, 6045.092477, 52334.23953, 1000]
    - [learner_rollouts, 6274.014607, 57849.54845, 1000]
    - [learner_rollouts, 6002.940899, 51250.47646, 1000]
    - [learner_rollouts, 6136.714783, 54581.79232, 1000]
    - [learner_rollouts, 5991.730904, 50718.33212, 1000]
    - [learner_rollouts, 6055.104259, 52653.9927, 1000]
    - [learner_rollouts, 5950.215839, 49883.0179, 1000]
    - [learner_rollouts, 5809.73893, 46794.74525, 1000]
    - [learner_rollouts, 6208.611532, 56804.43275, 1000]
    - [learner_rollouts, 6139.209189, 55193.85449, 1000]
    - [learner_rollouts, 5875.301434, 48300.62647, 1000]
    - [learner_rollouts, 6197.554589, 56211.93304, 1000]
    - [learner_rollouts, 5976.060126, 50672.35435, 1000]
    - [learner_rollouts, 5990.407969, 50901.66254, 1000]
    - [learner_rollouts, 5946.66181, 49560.97784, 1000]
    - [learner_rollouts, 5934.987774, 49494.00891, 1000]
    - [learner_rollouts, 5986.55533, 51108.42381, 1000]
    - [learner_rollouts, 6121.139357, 54695.6593, 1000]
    - [learner_rollouts, 5935.354548, 49665.54877, 1000]
    - [learner_rollouts, 5920.256472, 48886.6211, 1000]
    - [learner_rollouts, 6061.792846, 52615.66147, 1000]
    - [learner_rollouts, 6065.683337, 52883.17374, 1000]
    - [learner_rollouts, 6014.30559, 51706.68641, 1000]
    - [learner_rollouts, 6072.786385, 53351.87156, 1000]
    - [learner_rollouts, 5961.317131, 50557.79454, 1000]
    - [learner_rollouts, 5997.667881, 51300.56532, 1000]
    - [learner_rollouts, 6178.531874, 55511.31457, 1000]
    - [learner_rollouts, 5912.479226, 48911.90849, 1000]
    - [learner_rollouts, 6023.482543, 51796.27728, 1000]
    - [learner_rollouts, 6000.303355, 50907.17114, 1000]
    - [learner_rollouts, 6195.704802, 55766.63456, 1000]
    - [learner_rollouts, 5864.288172, 48365.73198, 1000]
    - [learner_rollouts, 5999.669946, 51114.44971, 1000]
    - [learner_rollouts, 6095.326291, 53611.33464, 1000]
    - [learner_rollouts, 6003.221636, 51557.42213, 1000]
    - [learner_rollouts, 6118.877209, 53883.07968, 1000]
    - [learner_rollouts, 6023.647578, 51841.58194, 1000]
    - [learner_rollouts, 6073.849096, 53118.50452, 1000]
    - [learner_rollouts, 5995.280886, 50992.85045, 1000]
    - [learner_rollouts, 6017.176654, 51452.04118, 1000]
    - [learner_rollouts, 6097.891272, 54327.79117, 1000]
    - [learner_rollouts, 5912.460656, 49388.10422, 1000]
    - [learner_rollouts, 6008.828232, 51558.7713, 1000]
    - [learner_rollouts, 5817.051444, 47098.29218, 1000]
    - [learner_rollouts, 6026.212289, 51465.64902, 1000]
    - [learner_rollouts, 6240.388424, 57561.58068, 1000]
    - [learner_rollouts, 6072.780229, 52746.24911, 1000]
    - [learner_rollouts, 6052.591306, 52364.10702, 1000]
wasserstein:
  w1: 0.7966502516
  w2: 0.8313934968
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 6.665026506

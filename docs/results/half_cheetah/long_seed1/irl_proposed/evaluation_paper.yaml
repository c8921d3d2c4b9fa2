# treward evaluate --reward runs/hc_1m_s1/reward.yaml --policy runs/hc_1m_s1/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: 37.01*rootx_vel - 2.638*rooty_vel + 0.4932*ffoot_vel + 12.32*rootx_vel*rooty_vel - 34.45*rootx_vel*ffoot_vel - 5.515*rooty_vel*ffoot_vel - 105.1*rootx_vel*rooty_vel*ffoot_vel + 11.05*ffoot + 0.8668*ffoot*rootx_vel - 24.57*rootx_vel^2 - 35.21*ffoot*rootx_vel^2 - 26.49*rootx_vel^3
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
  policy_file: runs/hc_1m_s1/policy.bin
  pooled:
    episodes: 5
    return_mean: 5396.793844
    return_std: 18.31740701
    mean_x_velocity: 5.742743251
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 5396.793844
        return_std: 18.31740701
        mean_x_velocity: 5.742743251
        mean_length: 1000
        returns: [5369.026279, 5417.889108, 5394.581024, 5415.679741, 5386.793069]
        x_velocities: [5.716417565, 5.763933204, 5.737924285, 5.760220128, 5.73522107]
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
return_ratio: 1.025973143
correlation:
  pearson: 0.9972631629
  pearson_without_learner: 0.999280948
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5158.480718, 10566.80272, 1000]
    - [expert_policy_rollouts, 5306.190186, 10597.88406, 1000]
    - [expert_policy_rollouts, 5278.266894, 10660.67051, 1000]
    - [expert_policy_rollouts, 5289.237166, 10688.39573, 1000]
    - [expert_policy_rollouts, 5317.234586, 10651.04806, 1000]
    - [expert_policy_rollouts, 5295.697117, 10569.04505, 1000]
    - [expert_policy_rollouts, 5280.064495, 10571.95006, 1000]
    - [expert_policy_rollouts, 5195.109626, 10423.37121, 1000]
    - [expert_policy_rollouts, 5286.812342, 10451.33833, 1000]
    - [expert_policy_rollouts, 5168.657179, 10390.45038, 1000]
    - [expert_policy_rollouts, 5225.300539, 10537.88185, 1000]
    - [expert_policy_rollouts, 5264.485501, 10515.98874, 1000]
    - [expert_policy_rollouts, 5314.265324, 10671.48307, 1000]
    - [expert_policy_rollouts, 5262.925005, 10635.13808, 1000]
    - [expert_policy_rollouts, 5243.367916, 10269.94686, 1000]
    - [expert_policy_rollouts, 5316.509326, 10589.10699, 1000]
    - [expert_policy_rollouts, 5313.257801, 10667.1081, 1000]
    - [expert_policy_rollouts, 5312.836186, 10567.85752, 1000]
    - [expert_policy_rollouts, 5296.165388, 10493.37049, 1000]
    - [expert_policy_rollouts, 5221.650454, 10459.07113, 1000]
    - [expert_policy_rollouts, 5304.250631, 10710.80876, 1000]
    - [expert_policy_rollouts, 5336.449396, 10757.10129, 1000]
    - [expert_policy_rollouts, 5354.515982, 10589.14285, 1000]
    - [expert_policy_rollouts, 5252.57395, 10365.71348, 1000]
    - [expert_policy_rollouts, 5168.702374, 10512.67606, 1000]
    - [expert_policy_rollouts, 5190.24278, 10334.84085, 1000]
    - [expert_policy_rollouts, 5141.616356, 10366.14601, 1000]
    - [expert_policy_rollouts, 5247.755739, 10470.31886, 1000]
    - [expert_policy_rollouts, 5309.388735, 10505.43731, 1000]
    - [expert_policy_rollouts, 5077.423717, 10364.06426, 1000]
    - [expert_policy_rollouts, 5157.361586, 10497.99551, 1000]
    - [expert_policy_rollouts, 5283.078346, 10590.3998, 1000]
    - [expert_policy_rollouts, 5244.460619, 10585.46579, 1000]
    - [expert_policy_rollouts, 5291.260235, 10533.03938, 1000]
    - [expert_policy_rollouts, 5324.267012, 10450.01412, 1000]
    - [expert_policy_rollouts, 5251.785721, 10629.30646, 1000]
    - [expert_policy_rollouts, 5142.360501, 10339.17653, 1000]
    - [expert_policy_rollouts, 5312.519021, 10756.4423, 1000]
    - [expert_policy_rollouts, 5200.854437, 10595.17171, 1000]
    - [expert_policy_rollouts, 5230.06777, 10576.94051, 1000]
    - [expert_policy_rollouts, 5107.340802, 10423.84744, 1000]
    - [expert_policy_rollouts, 5261.05288, 10715.19237, 1000]
    - [expert_policy_rollouts, 5337.75069, 10695.68193, 1000]
    - [expert_policy_rollouts, 5243.775144, 10464.81953, 1000]
    - [expert_policy_rollouts, 5273.006623, 10496.94889, 1000]
    - [expert_policy_rollouts, 5313.206934, 10793.79856, 1000]
    - [expert_policy_rollouts, 5329.450493, 10768.48353, 1000]
    - [expert_policy_rollouts, 5283.946638, 10539.79028, 1000]
    - [expert_policy_rollouts, 5348.098479, 10579.38605, 1000]
    - [expert_policy_rollouts, 5249.163321, 10598.10362, 1000]
    - [non_expert_demos, 2174.461132, -2259.872421, 1000]
    - [non_expert_demos, 2238.504833, -1935.40668, 1000]
    - [non_expert_demos, 2381.159331, -1038.914515, 1000]
    - [non_expert_demos, 2290.359535, -1624.587916, 1000]
    - [non_expert_demos, 2030.073683, -3148.853316, 1000]
    - [non_expert_demos, 2463.701224, -628.8810481, 1000]
    - [non_expert_demos, 2285.122749, -1636.552452, 1000]
    - [non_expert_demos, 2283.553456, -1734.317401, 1000]
    - [non_expert_demos, 2126.655732, -2631.084615, 1000]
    - [non_expert_demos, 2286.56797, -1753.398132, 1000]
    - [non_expert_demos, 2312.804213, -1557.34338, 1000]
    - [non_expert_demos, 2064.029238, -2828.636639, 1000]
    - [non_expert_demos, 2453.879998, -859.8441824, 1000]
    - [non_expert_demos, 1957.985227, -3377.94806, 1000]
    - [non_expert_demos, 2253.091117, -1606.895912, 1000]
    - [non_expert_demos, 2369.583829, -1203.138766, 1000]
    - [non_expert_demos, 2397.543881, -1109.105473, 1000]
    - [non_expert_demos, 2465.650439, -827.1697103, 1000]
    - [non_expert_demos, 2194.465919, -2429.245559, 1000]
    - [non_expert_demos, 2262.963228, -1675.219596, 1000]
    - [learner_rollouts, 5382.404354, 11848.2699, 1000]
    - [learner_rollouts, 5450.978527, 11994.25762, 1000]
    - [learner_rollouts, 5440.121011, 11990.0528, 1000]
    - [learner_rollouts, 5489.216547, 11999.42198, 1000]
    - [learner_rollouts, 5459.07958, 11921.80383, 1000]
    - [learner_rollouts, 5437.386352, 11861.35572, 1000]
    - [learner_rollouts, 5413.68177, 11910.20016, 1000]
    - [learner_rollouts, 5379.568628, 11861.20636, 1000]
    - [learner_rollouts, 5379.189189, 11817.01702, 1000]
    - [learner_rollouts, 5349.289797, 11716.79209, 1000]
    - [learner_rollouts, 5459.270174, 11963.71562, 1000]
    - [learner_rollouts, 5433.045098, 11816.0108, 1000]
    - [learner_rollouts, 5398.225493, 11893.55005, 1000]
    - [learner_rollouts, 5414.326923, 11829.00174, 1000]
    - [learner_rollouts, 5372.444767, 11850.98649, 1000]
    - [learner_rollouts, 5472.018578, 11967.74985, 1000]
    - [learner_rollouts, 5360.578617, 11769.29608, 1000]
    - [learner_rollouts, 5428.452036, 11841.03907, 1000]
    - [learner_rollouts, 5348.75689, 11821.77687, 1000]
    - [learner_rollouts, 5408.093065, 11877.2012, 1000]
    - [learner_rollouts, 5441.38691, 11974.35904, 1000]
    - [learner_rollouts, 5409.531632, 11863.28657, 1000]
    - [learner_rollouts, 5392.818066, 11868.78238, 1000]
    - [learner_rollouts, 5452.199128, 11985.92684, 1000]
    - [learner_rollouts, 5407.758369, 11864.23999, 1000]
    - [learner_rollouts, 5350.929332, 11855.1399, 1000]
    - [learner_rollouts, 5427.585427, 11910.69705, 1000]
    - [learner_rollouts, 5437.103954, 11850.75541, 1000]
    - [learner_rollouts, 5410.723319, 11919.35177, 1000]
    - [learner_rollouts, 5463.443066, 12023.49864, 1000]
    - [learner_rollouts, 5404.779394, 11880.07751, 1000]
    - [learner_rollouts, 5453.693506, 11985.6189, 1000]
    - [learner_rollouts, 5423.897343, 11847.32642, 1000]
    - [learner_rollouts, 5422.428693, 11836.51387, 1000]
    - [learner_rollouts, 5412.533029, 11856.06296, 1000]
    - [learner_rollouts, 5360.592565, 11835.58855, 1000]
    - [learner_rollouts, 5372.427234, 11857.29978, 1000]
    - [learner_rollouts, 5389.504251, 11921.31685, 1000]
    - [learner_rollouts, 5417.953267, 11854.31358, 1000]
    - [learner_rollouts, 5491.634811, 11975.01737, 1000]
    - [learner_rollouts, 5371.851207, 11767.19048, 1000]
    - [learner_rollouts, 5420.418802, 11871.57248, 1000]
    - [learner_rollouts, 5500.301449, 12064.05229, 1000]
    - [learner_rollouts, 5410.044186, 11907.91682, 1000]
    - [learner_rollouts, 5396.85194, 11810.44309, 1000]
    - [learner_rollouts, 5440.31432, 11837.67467, 1000]
    - [learner_rollouts, 5437.922584, 12018.57717, 1000]
    - [learner_rollouts, 5413.561665, 11875.98248, 1000]
    - [learner_rollouts, 5402.574269, 11945.44106, 1000]
    - [learner_rollouts, 5438.33206, 11908.87095, 1000]
    - [learner_rollouts, 5457.845489, 11903.50051, 1000]
    - [learner_rollouts, 5458.269853, 11921.29868, 1000]
    - [learner_rollouts, 5426.669782, 11908.06561, 1000]
    - [learner_rollouts, 5451.489979, 11938.31011, 1000]
    - [learner_rollouts, 5490.850504, 12055.10596, 1000]
    - [learner_rollouts, 5446.327127, 11878.54192, 1000]
    - [learner_rollouts, 5416.494089, 11924.78858, 1000]
    - [learner_rollouts, 5490.968311, 11980.82918, 1000]
    - [learner_rollouts, 5510.15272, 11977.44195, 1000]
    - [learner_rollouts, 5436.95016, 11869.33077, 1000]
    - [learner_rollouts, 5361.150106, 11877.35003, 1000]
    - [learner_rollouts, 5454.440239, 11871.49651, 1000]
    - [learner_rollouts, 5389.454056, 11817.22224, 1000]
    - [learner_rollouts, 5422.322439, 11874.87211, 1000]
    - [learner_rollouts, 5511.162933, 11983.07227, 1000]
    - [learner_rollouts, 5378.599431, 11841.7616, 1000]
    - [learner_rollouts, 5508.416862, 12011.11759, 1000]
    - [learner_rollouts, 5376.938075, 11820.19486, 1000]
    - [learner_rollouts, 5401.198725, 11856.66329, 1000]
    - [learner_rollouts, 5432.13591, 11882.95555, 1000]
    - [learner_rollouts, 5449.308897, 11860.99125, 1000]
    - [learner_rollouts, 5428.376134, 11946.7037, 1000]
    - [learner_rollouts, 5428.086203, 11887.68976, 1000]
    - [learner_rollouts, 5482.31348, 11957.11376, 1000]
    - [learner_rollouts, 5459.526912, 11934.34613, 1000]
    - [learner_rollouts, 5422.252103, 11898.33712, 1000]
    - [learner_rollouts, 5456.340755, 11910.50752, 1000]
    - [learner_rollouts, 5387.877355, 11866.67815, 1000]
    - [learner_rollouts, 5364.280566, 11829.90811, 1000]
    - [learner_rollouts, 5502.280509, 12018.42681, 1000]
wasserstein:
  w1: 0.6241309291
  w2: 0.6468495067
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 7.136976013

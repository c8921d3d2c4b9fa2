# treward evaluate --reward runs/hc_bf16_seed2/reward.yaml --policy runs/hc_bf16_seed2/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
ground_truth: true
reward_expression: 67.31*rootx_vel - 1.643*rooty_vel + 0.9103*ffoot_vel - 31.2*rootx_vel*rooty_vel - 53.54*rootx_vel*ffoot_vel - 29.57*rooty_vel*ffoot_vel - 70.77*rootx_vel*rooty_vel*ffoot_vel - 6.23*ffoot + 26.08*ffoot*rootx_vel + 65.45*rootx_vel^2 + 39.26*ffoot*rootx_vel^2 + 177.3*rootx_vel^3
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
  policy_file: runs/hc_bf16_seed2/policy.bin
  pooled:
    episodes: 5
    return_mean: 5149.234258
    return_std: 74.09241467
    mean_x_velocity: 5.550022862
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 5149.234258
        return_std: 74.09241467
        mean_x_velocity: 5.550022862
        mean_length: 1000
        returns: [5210.293236, 5040.404552, 5234.375969, 5086.226539, 5174.870995]
        x_velocities: [5.610267786, 5.440529422, 5.634498307, 5.485596979, 5.579221814]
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
return_ratio: 0.9789101104
learned_return_gap: 185.9173287
correlation:
  pearson: 0.99790766
  pearson_without_learner: 0.9994862448
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5158.480718, 44000.80417, 1000]
    - [expert_policy_rollouts, 5306.190186, 48054.75465, 1000]
    - [expert_policy_rollouts, 5278.266894, 47302.66389, 1000]
    - [expert_policy_rollouts, 5289.237166, 47476.033, 1000]
    - [expert_policy_rollouts, 5317.234586, 48286.85586, 1000]
    - [expert_policy_rollouts, 5295.697117, 47945.70076, 1000]
    - [expert_policy_rollouts, 5280.064495, 47486.80427, 1000]
    - [expert_policy_rollouts, 5195.109626, 45477.07477, 1000]
    - [expert_policy_rollouts, 5286.812342, 47856.75281, 1000]
    - [expert_policy_rollouts, 5168.657179, 44871.33895, 1000]
    - [expert_policy_rollouts, 5225.300539, 45624.26787, 1000]
    - [expert_policy_rollouts, 5264.485501, 46858.26912, 1000]
    - [expert_policy_rollouts, 5314.265324, 48325.33777, 1000]
    - [expert_policy_rollouts, 5262.925005, 47385.1402, 1000]
    - [expert_policy_rollouts, 5243.367916, 46682.63182, 1000]
    - [expert_policy_rollouts, 5316.509326, 48295.83829, 1000]
    - [expert_policy_rollouts, 5313.257801, 48214.66653, 1000]
    - [expert_policy_rollouts, 5312.836186, 48620.89981, 1000]
    - [expert_policy_rollouts, 5296.165388, 47669.69558, 1000]
    - [expert_policy_rollouts, 5221.650454, 45606.77539, 1000]
    - [expert_policy_rollouts, 5304.250631, 47925.15115, 1000]
    - [expert_policy_rollouts, 5336.449396, 48978.90185, 1000]
    - [expert_policy_rollouts, 5354.515982, 49231.30087, 1000]
    - [expert_policy_rollouts, 5252.57395, 46633.79938, 1000]
    - [expert_policy_rollouts, 5168.702374, 44939.74985, 1000]
    - [expert_policy_rollouts, 5190.24278, 44763.15699, 1000]
    - [expert_policy_rollouts, 5141.616356, 43338.8008, 1000]
    - [expert_policy_rollouts, 5247.755739, 46467.12986, 1000]
    - [expert_policy_rollouts, 5309.388735, 48111.28867, 1000]
    - [expert_policy_rollouts, 5077.423717, 42184.55301, 1000]
    - [expert_policy_rollouts, 5157.361586, 44112.64541, 1000]
    - [expert_policy_rollouts, 5283.078346, 47448.44092, 1000]
    - [expert_policy_rollouts, 5244.460619, 46198.52773, 1000]
    - [expert_policy_rollouts, 5291.260235, 47923.95609, 1000]
    - [expert_policy_rollouts, 5324.267012, 49164.54104, 1000]
    - [expert_policy_rollouts, 5251.785721, 46597.76385, 1000]
    - [expert_policy_rollouts, 5142.360501, 43894.80077, 1000]
    - [expert_policy_rollouts, 5312.519021, 48111.35967, 1000]
    - [expert_policy_rollouts, 5200.854437, 45801.5858, 1000]
    - [expert_policy_rollouts, 5230.06777, 46496.98884, 1000]
    - [expert_policy_rollouts, 5107.340802, 42938.24928, 1000]
    - [expert_policy_rollouts, 5261.05288, 47014.84098, 1000]
    - [expert_policy_rollouts, 5337.75069, 49029.96919, 1000]
    - [expert_policy_rollouts, 5243.775144, 46325.72527, 1000]
    - [expert_policy_rollouts, 5273.006623, 47158.0004, 1000]
    - [expert_policy_rollouts, 5313.206934, 48081.46784, 1000]
    - [expert_policy_rollouts, 5329.450493, 48696.06746, 1000]
    - [expert_policy_rollouts, 5283.946638, 47663.67287, 1000]
    - [expert_policy_rollouts, 5348.098479, 49344.84292, 1000]
    - [expert_policy_rollouts, 5249.163321, 46457.6439, 1000]
    - [non_expert_demos, 2174.461132, -4669.615571, 1000]
    - [non_expert_demos, 2238.504833, -4254.87959, 1000]
    - [non_expert_demos, 2381.159331, -2653.493492, 1000]
    - [non_expert_demos, 2290.359535, -3606.789379, 1000]
    - [non_expert_demos, 2030.073683, -6143.435142, 1000]
    - [non_expert_demos, 2463.701224, -1730.804323, 1000]
    - [non_expert_demos, 2285.122749, -3711.769532, 1000]
    - [non_expert_demos, 2283.553456, -3609.690569, 1000]
    - [non_expert_demos, 2126.655732, -5114.067959, 1000]
    - [non_expert_demos, 2286.56797, -3489.833169, 1000]
    - [non_expert_demos, 2312.804213, -3293.150689, 1000]
    - [non_expert_demos, 2064.029238, -5918.007183, 1000]
    - [non_expert_demos, 2453.879998, -1883.888684, 1000]
    - [non_expert_demos, 1957.985227, -7027.323086, 1000]
    - [non_expert_demos, 2253.091117, -3969.996557, 1000]
    - [non_expert_demos, 2369.583829, -2623.268208, 1000]
    - [non_expert_demos, 2397.543881, -2447.502325, 1000]
    - [non_expert_demos, 2465.650439, -1673.194056, 1000]
    - [non_expert_demos, 2194.465919, -4491.058291, 1000]
    - [non_expert_demos, 2262.963228, -3996.385928, 1000]
    - [learner_rollouts, 5203.606218, 47787.90195, 1000]
    - [learner_rollouts, 5132.18236, 47297.26414, 1000]
    - [learner_rollouts, 5178.724342, 48051.52989, 1000]
    - [learner_rollouts, 5232.333821, 48675.22662, 1000]
    - [learner_rollouts, 5125.316362, 45943.135, 1000]
    - [learner_rollouts, 5166.624654, 47447.1525, 1000]
    - [learner_rollouts, 5189.522222, 47942.50721, 1000]
    - [learner_rollouts, 5109.800522, 45385.25075, 1000]
    - [learner_rollouts, 5190.642529, 47650.70363, 1000]
    - [learner_rollouts, 4868.833152, 39727.28475, 1000]
    - [learner_rollouts, 5112.56488, 45764.49111, 1000]
    - [learner_rollouts, 5041.172318, 44279.67352, 1000]
    - [learner_rollouts, 5263.613702, 49174.81224, 1000]
    - [learner_rollouts, 5172.652284, 46934.2759, 1000]
    - [learner_rollouts, 5119.367724, 45793.60815, 1000]
    - [learner_rollouts, 5113.435259, 45784.10895, 1000]
    - [learner_rollouts, 5138.172535, 46447.80866, 1000]
    - [learner_rollouts, 5104.828479, 45767.59477, 1000]
    - [learner_rollouts, 5128.390459, 46325.72107, 1000]
    - [learner_rollouts, 5339.934834, 51999.37372, 1000]
    - [learner_rollouts, 5238.470193, 49010.87193, 1000]
    - [learner_rollouts, 5129.845065, 45879.73528, 1000]
    - [learner_rollouts, 5176.760032, 47170.05313, 1000]
    - [learner_rollouts, 5195.244288, 47737.94525, 1000]
    - [learner_rollouts, 5253.799919, 49781.42229, 1000]
    - [learner_rollouts, 5333.201017, 51533.58022, 1000]
    - [learner_rollouts, 4963.290342, 41662.98252, 1000]
    - [learner_rollouts, 5102.204627, 45504.04544, 1000]
    - [learner_rollouts, 5228.90935, 48668.68682, 1000]
    - [learner_rollouts, 5052.195308, 44437.67197, 1000]
    - [learner_rollouts, 5193.368536, 47568.53746, 1000]
    - [learner_rollouts, 5188.847987, 47338.62926, 1000]
    - [learner_rollouts, 5088.347192, 44939.05844, 1000]
    - [learner_rollouts, 5209.113064, 48229.87609, 1000]
    - [learner_rollouts, 5167.86977, 47310.98219, 1000]
    - [learner_rollouts, 5045.101615, 43910.28058, 1000]
    - [learner_rollouts, 5188.906849, 47849.45841, 1000]
    - [learner_rollouts, 5228.922244, 48770.07266, 1000]
    - [learner_rollouts, 5154.512135, 46747.27508, 1000]
    - [learner_rollouts, 5177.188165, 47307.4057, 1000]
    - [learner_rollouts, 5091.722317, 44945.66788, 1000]
    - [learner_rollouts, 5188.436961, 48136.80003, 1000]
    - [learner_rollouts, 5164.537654, 47048.32064, 1000]
    - [learner_rollouts, 5124.779216, 45966.38542, 1000]
    - [learner_rollouts, 5131.836641, 46226.81477, 1000]
    - [learner_rollouts, 5120.267395, 45748.98921, 1000]
    - [learner_rollouts, 5221.983934, 48196.35927, 1000]
    - [learner_rollouts, 5164.353799, 47349.71603, 1000]
    - [learner_rollouts, 5116.258825, 45853.34083, 1000]
    - [learner_rollouts, 5240.055555, 48723.82299, 1000]
    - [learner_rollouts, 4910.965969, 40884.15694, 1000]
    - [learner_rollouts, 5052.319951, 44305.35803, 1000]
    - [learner_rollouts, 5222.04303, 48633.22508, 1000]
    - [learner_rollouts, 5139.865104, 46616.7581, 1000]
    - [learner_rollouts, 5224.550853, 48430.81218, 1000]
    - [learner_rollouts, 5191.58453, 47849.33608, 1000]
    - [learner_rollouts, 5229.299611, 48496.92256, 1000]
    - [learner_rollouts, 5228.751378, 48736.41177, 1000]
    - [learner_rollouts, 5313.737938, 50892.3379, 1000]
    - [learner_rollouts, 5211.346229, 48014.39832, 1000]
    - [learner_rollouts, 5073.418841, 44533.8682, 1000]
    - [learner_rollouts, 5087.192686, 45189.14384, 1000]
    - [learner_rollouts, 4972.445949, 42027.29327, 1000]
    - [learner_rollouts, 5176.849622, 46957.97488, 1000]
    - [learner_rollouts, 5219.348435, 48707.01373, 1000]
    - [learner_rollouts, 5214.585088, 48032.46012, 1000]
    - [learner_rollouts, 5173.161166, 47214.68312, 1000]
    - [learner_rollouts, 5084.552178, 44827.1112, 1000]
    - [learner_rollouts, 5059.201909, 44175.42822, 1000]
    - [learner_rollouts, 5342.622593, 51913.43868, 1000]
    - [learner_rollouts, 5181.184913, 48354.83036, 1000]
    - [learner_rollouts, 5264.414551, 49686.65572, 1000]
    - [learner_rollouts, 5302.790546, 51085.14882, 1000]
    - [learner_rollouts, 5140.885065, 46750.67233, 1000]
    - [learner_rollouts, 4935.661343, 41575.96254, 1000]
    - [learner_rollouts, 5212.369944, 48317.06597, 1000]
    - [learner_rollouts, 5117.797538, 45811.55785, 1000]
    - [learner_rollouts, 5230.60156, 48899.95627, 1000]
    - [learner_rollouts, 5072.680334, 44431.4597, 1000]
    - [learner_rollouts, 5203.230138, 48146.77409, 1000]
wasserstein:
  w1: 0.6632281619
  w2: 0.6926422013
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 5.138380894

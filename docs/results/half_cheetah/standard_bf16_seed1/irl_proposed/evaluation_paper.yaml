# treward evaluate --reward runs/hc_bf16_seed1/reward.yaml --policy runs/hc_bf16_seed1/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
ground_truth: true
reward_expression: 60.56*rootx_vel - 1.114*rooty_vel - 0.226*ffoot_vel + 0.4735*rootx_vel*rooty_vel - 19.65*rootx_vel*ffoot_vel - 10.51*rooty_vel*ffoot_vel - 142.9*rootx_vel*rooty_vel*ffoot_vel + 14.09*ffoot + 48.72*ffoot*rootx_vel + 67.84*rootx_vel^2 + 79.72*ffoot*rootx_vel^2 + 163.4*rootx_vel^3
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
  policy_file: runs/hc_bf16_seed1/policy.bin
  pooled:
    episodes: 5
    return_mean: 4955.674211
    return_std: 62.51428357
    mean_x_velocity: 5.355925728
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 4955.674211
        return_std: 62.51428357
        mean_x_velocity: 5.355925728
        mean_length: 1000
        returns: [4875.211036, 5041.754507, 4994.50712, 4893.699097, 4973.199297]
        x_velocities: [5.274334477, 5.444566571, 5.397515419, 5.28971004, 5.373502132]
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
return_ratio: 0.9421128164
learned_return_gap: 3538.439391
correlation:
  pearson: 0.9977255045
  pearson_without_learner: 0.9993261475
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5158.480718, 47382.43785, 1000]
    - [expert_policy_rollouts, 5306.190186, 50576.5764, 1000]
    - [expert_policy_rollouts, 5278.266894, 50326.71566, 1000]
    - [expert_policy_rollouts, 5289.237166, 50088.92664, 1000]
    - [expert_policy_rollouts, 5317.234586, 51017.48254, 1000]
    - [expert_policy_rollouts, 5295.697117, 50867.476, 1000]
    - [expert_policy_rollouts, 5280.064495, 50120.84353, 1000]
    - [expert_policy_rollouts, 5195.109626, 48149.02295, 1000]
    - [expert_policy_rollouts, 5286.812342, 50402.1865, 1000]
    - [expert_policy_rollouts, 5168.657179, 47857.85409, 1000]
    - [expert_policy_rollouts, 5225.300539, 48228.76118, 1000]
    - [expert_policy_rollouts, 5264.485501, 49336.86738, 1000]
    - [expert_policy_rollouts, 5314.265324, 51152.96589, 1000]
    - [expert_policy_rollouts, 5262.925005, 50403.20724, 1000]
    - [expert_policy_rollouts, 5243.367916, 48786.27233, 1000]
    - [expert_policy_rollouts, 5316.509326, 51106.32709, 1000]
    - [expert_policy_rollouts, 5313.257801, 50409.9122, 1000]
    - [expert_policy_rollouts, 5312.836186, 51470.86873, 1000]
    - [expert_policy_rollouts, 5296.165388, 50080.63486, 1000]
    - [expert_policy_rollouts, 5221.650454, 48048.40646, 1000]
    - [expert_policy_rollouts, 5304.250631, 50674.77289, 1000]
    - [expert_policy_rollouts, 5336.449396, 52110.92133, 1000]
    - [expert_policy_rollouts, 5354.515982, 51491.75847, 1000]
    - [expert_policy_rollouts, 5252.57395, 49069.35343, 1000]
    - [expert_policy_rollouts, 5168.702374, 47893.62771, 1000]
    - [expert_policy_rollouts, 5190.24278, 46748.61966, 1000]
    - [expert_policy_rollouts, 5141.616356, 45980.89067, 1000]
    - [expert_policy_rollouts, 5247.755739, 49089.84047, 1000]
    - [expert_policy_rollouts, 5309.388735, 50433.20486, 1000]
    - [expert_policy_rollouts, 5077.423717, 44940.30683, 1000]
    - [expert_policy_rollouts, 5157.361586, 47032.96377, 1000]
    - [expert_policy_rollouts, 5283.078346, 50561.24994, 1000]
    - [expert_policy_rollouts, 5244.460619, 48840.83607, 1000]
    - [expert_policy_rollouts, 5291.260235, 50534.54645, 1000]
    - [expert_policy_rollouts, 5324.267012, 51656.5257, 1000]
    - [expert_policy_rollouts, 5251.785721, 49733.44898, 1000]
    - [expert_policy_rollouts, 5142.360501, 46717.80575, 1000]
    - [expert_policy_rollouts, 5312.519021, 50988.95445, 1000]
    - [expert_policy_rollouts, 5200.854437, 48928.5861, 1000]
    - [expert_policy_rollouts, 5230.06777, 49646.7888, 1000]
    - [expert_policy_rollouts, 5107.340802, 46146.34976, 1000]
    - [expert_policy_rollouts, 5261.05288, 50268.29902, 1000]
    - [expert_policy_rollouts, 5337.75069, 51787.67053, 1000]
    - [expert_policy_rollouts, 5243.775144, 49074.84823, 1000]
    - [expert_policy_rollouts, 5273.006623, 49731.25425, 1000]
    - [expert_policy_rollouts, 5313.206934, 51099.77351, 1000]
    - [expert_policy_rollouts, 5329.450493, 51478.72087, 1000]
    - [expert_policy_rollouts, 5283.946638, 50430.02988, 1000]
    - [expert_policy_rollouts, 5348.098479, 51269.13837, 1000]
    - [expert_policy_rollouts, 5249.163321, 49463.14002, 1000]
    - [non_expert_demos, 2174.461132, -2817.187688, 1000]
    - [non_expert_demos, 2238.504833, -2486.805468, 1000]
    - [non_expert_demos, 2381.159331, -988.7145634, 1000]
    - [non_expert_demos, 2290.359535, -1920.801173, 1000]
    - [non_expert_demos, 2030.073683, -4230.658936, 1000]
    - [non_expert_demos, 2463.701224, -404.3081095, 1000]
    - [non_expert_demos, 2285.122749, -2023.460054, 1000]
    - [non_expert_demos, 2283.553456, -2014.200756, 1000]
    - [non_expert_demos, 2126.655732, -3345.317434, 1000]
    - [non_expert_demos, 2286.56797, -1788.911346, 1000]
    - [non_expert_demos, 2312.804213, -1725.493313, 1000]
    - [non_expert_demos, 2064.029238, -3791.504702, 1000]
    - [non_expert_demos, 2453.879998, -767.8310009, 1000]
    - [non_expert_demos, 1957.985227, -4679.699449, 1000]
    - [non_expert_demos, 2253.091117, -1979.065381, 1000]
    - [non_expert_demos, 2369.583829, -1280.131836, 1000]
    - [non_expert_demos, 2397.543881, -1069.389309, 1000]
    - [non_expert_demos, 2465.650439, -508.6279049, 1000]
    - [non_expert_demos, 2194.465919, -2950.657658, 1000]
    - [non_expert_demos, 2262.963228, -1951.387632, 1000]
    - [learner_rollouts, 4847.073493, 43291.97398, 1000]
    - [learner_rollouts, 5063.481622, 49470.90681, 1000]
    - [learner_rollouts, 4899.48104, 44325.7653, 1000]
    - [learner_rollouts, 5194.39484, 52230.4582, 1000]
    - [learner_rollouts, 4846.947397, 43897.54134, 1000]
    - [learner_rollouts, 5012.815616, 47738.54828, 1000]
    - [learner_rollouts, 4941.350687, 45715.55492, 1000]
    - [learner_rollouts, 5061.988787, 49719.74373, 1000]
    - [learner_rollouts, 4987.462141, 46403.61518, 1000]
    - [learner_rollouts, 5034.020192, 48153.38092, 1000]
    - [learner_rollouts, 4816.926498, 42591.53843, 1000]
    - [learner_rollouts, 4947.171462, 45671.68606, 1000]
    - [learner_rollouts, 4833.419771, 43255.46272, 1000]
    - [learner_rollouts, 4789.448819, 41575.19422, 1000]
    - [learner_rollouts, 4853.796573, 43946.83187, 1000]
    - [learner_rollouts, 4871.850773, 44640.99366, 1000]
    - [learner_rollouts, 5025.970315, 47793.86605, 1000]
    - [learner_rollouts, 4889.876065, 44231.88925, 1000]
    - [learner_rollouts, 4851.67381, 43613.24341, 1000]
    - [learner_rollouts, 4976.347392, 47752.64125, 1000]
    - [learner_rollouts, 5091.130261, 49749.68869, 1000]
    - [learner_rollouts, 4834.74485, 42702.8549, 1000]
    - [learner_rollouts, 4698.334004, 39984.88024, 1000]
    - [learner_rollouts, 4871.812617, 44155.65588, 1000]
    - [learner_rollouts, 4868.378233, 43972.93292, 1000]
    - [learner_rollouts, 5003.084223, 47688.24872, 1000]
    - [learner_rollouts, 4952.367945, 46218.29605, 1000]
    - [learner_rollouts, 4909.915157, 44533.57233, 1000]
    - [learner_rollouts, 4976.942779, 46486.41891, 1000]
    - [learner_rollouts, 4871.521868, 44543.86553, 1000]
    - [learner_rollouts, 5033.5883, 47501.74422, 1000]
    - [learner_rollouts, 4964.722584, 46728.48071, 1000]
    - [learner_rollouts, 5043.153667, 47321.14566, 1000]
    - [learner_rollouts, 4925.13314, 44458.54665, 1000]
    - [learner_rollouts, 4920.481053, 45268.57606, 1000]
    - [learner_rollouts, 4865.649538, 43830.85383, 1000]
    - [learner_rollouts, 4893.554075, 43803.03086, 1000]
    - [learner_rollouts, 4895.303954, 44329.72747, 1000]
    - [learner_rollouts, 4954.488104, 46103.98084, 1000]
    - [learner_rollouts, 4886.177784, 44130.04268, 1000]
    - [learner_rollouts, 4980.803612, 46052.97357, 1000]
    - [learner_rollouts, 4864.929074, 44531.41842, 1000]
    - [learner_rollouts, 4999.886472, 46739.53823, 1000]
    - [learner_rollouts, 4921.153802, 45207.67193, 1000]
    - [learner_rollouts, 4819.57631, 44169.26784, 1000]
    - [learner_rollouts, 4898.911747, 45061.91323, 1000]
    - [learner_rollouts, 5043.727197, 48531.49911, 1000]
    - [learner_rollouts, 5083.35373, 48957.59686, 1000]
    - [learner_rollouts, 4881.094479, 44548.24864, 1000]
    - [learner_rollouts, 5027.757177, 48036.37343, 1000]
    - [learner_rollouts, 4719.948901, 39391.32937, 1000]
    - [learner_rollouts, 5215.433418, 52513.09078, 1000]
    - [learner_rollouts, 4772.163979, 41638.89789, 1000]
    - [learner_rollouts, 4700.729133, 39872.40993, 1000]
    - [learner_rollouts, 4879.255189, 44356.27569, 1000]
    - [learner_rollouts, 4900.775193, 44840.39784, 1000]
    - [learner_rollouts, 4962.952865, 46679.15336, 1000]
    - [learner_rollouts, 4870.974002, 44034.54326, 1000]
    - [learner_rollouts, 4963.8306, 45695.45623, 1000]
    - [learner_rollouts, 4815.510188, 42175.28008, 1000]
    - [learner_rollouts, 4853.49465, 42932.16081, 1000]
    - [learner_rollouts, 4885.758195, 44195.28853, 1000]
    - [learner_rollouts, 5017.722769, 47202.07842, 1000]
    - [learner_rollouts, 4933.923928, 45812.37177, 1000]
    - [learner_rollouts, 4998.909133, 46991.70888, 1000]
    - [learner_rollouts, 4763.270803, 41002.70252, 1000]
    - [learner_rollouts, 4839.745344, 44064.4988, 1000]
    - [learner_rollouts, 4931.128247, 45118.07258, 1000]
    - [learner_rollouts, 4992.162113, 46937.83409, 1000]
    - [learner_rollouts, 5080.387867, 49461.5621, 1000]
    - [learner_rollouts, 5018.415739, 48004.60617, 1000]
    - [learner_rollouts, 4862.637623, 43525.66077, 1000]
    - [learner_rollouts, 5120.416307, 50170.53254, 1000]
    - [learner_rollouts, 4991.328029, 47073.86756, 1000]
    - [learner_rollouts, 4945.196828, 45276.88913, 1000]
    - [learner_rollouts, 4939.256681, 45328.98952, 1000]
    - [learner_rollouts, 4936.711427, 45339.47737, 1000]
    - [learner_rollouts, 4928.733223, 45457.77242, 1000]
    - [learner_rollouts, 4900.912168, 44326.13233, 1000]
    - [learner_rollouts, 5073.128633, 48968.98482, 1000]
wasserstein:
  w1: 0.850108466
  w2: 0.865337292
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 5.502842454

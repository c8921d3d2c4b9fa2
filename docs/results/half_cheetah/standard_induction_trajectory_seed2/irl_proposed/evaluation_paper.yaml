# treward evaluate --reward runs/hc_induction_trajectory_seed2/reward.yaml --policy runs/hc_induction_trajectory_seed2/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
ground_truth: true
reward_expression: 65.42*rootx_vel - 0.6284*rooty_vel + 1.002*ffoot_vel - 46.13*rootx_vel*rooty_vel - 49.4*rootx_vel*ffoot_vel + 2.041*rooty_vel*ffoot_vel - 56.26*rootx_vel*rooty_vel*ffoot_vel - 3.535*ffoot + 37.39*ffoot*rootx_vel + 70.45*rootx_vel^2 + 44.81*ffoot*rootx_vel^2 + 173.5*rootx_vel^3 - 9.822*rooty^3 + 12.61*rootz*rooty^2 + 21.7*fshin*bshin_vel - 14.34*bthigh*fshin - 9.597*fshin*bthigh_vel - 31.86*bshin*fthigh*fshin_vel + 28.9*rootz*fshin*bthigh_vel - 364.1*ffoot*rootz_vel^2
reward_parameters: 20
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
  policy_file: runs/hc_induction_trajectory_seed2/policy.bin
  pooled:
    episodes: 5
    return_mean: 4958.05829
    return_std: 58.2789438
    mean_x_velocity: 5.402127708
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 4958.05829
        return_std: 58.2789438
        mean_x_velocity: 5.402127708
        mean_length: 1000
        returns: [4986.959949, 5001.742015, 4873.072769, 4905.355123, 5023.161594]
        x_velocities: [5.432898547, 5.447151598, 5.316086722, 5.347220907, 5.467280764]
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
return_ratio: 0.9425660486
learned_return_gap: 3536.147201
correlation:
  pearson: 0.9971793192
  pearson_without_learner: 0.99952315
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5158.480718, 47826.90155, 1000]
    - [expert_policy_rollouts, 5306.190186, 51888.17382, 1000]
    - [expert_policy_rollouts, 5278.266894, 51153.31355, 1000]
    - [expert_policy_rollouts, 5289.237166, 51244.41935, 1000]
    - [expert_policy_rollouts, 5317.234586, 52020.15635, 1000]
    - [expert_policy_rollouts, 5295.697117, 51900.27102, 1000]
    - [expert_policy_rollouts, 5280.064495, 51119.50226, 1000]
    - [expert_policy_rollouts, 5195.109626, 49324.03265, 1000]
    - [expert_policy_rollouts, 5286.812342, 51757.67131, 1000]
    - [expert_policy_rollouts, 5168.657179, 48682.00543, 1000]
    - [expert_policy_rollouts, 5225.300539, 49434.45208, 1000]
    - [expert_policy_rollouts, 5264.485501, 50627.72936, 1000]
    - [expert_policy_rollouts, 5314.265324, 52215.64633, 1000]
    - [expert_policy_rollouts, 5262.925005, 51323.10255, 1000]
    - [expert_policy_rollouts, 5243.367916, 50390.20911, 1000]
    - [expert_policy_rollouts, 5316.509326, 52025.49057, 1000]
    - [expert_policy_rollouts, 5313.257801, 51862.72291, 1000]
    - [expert_policy_rollouts, 5312.836186, 52469.11252, 1000]
    - [expert_policy_rollouts, 5296.165388, 51408.86693, 1000]
    - [expert_policy_rollouts, 5221.650454, 49335.22508, 1000]
    - [expert_policy_rollouts, 5304.250631, 51799.33658, 1000]
    - [expert_policy_rollouts, 5336.449396, 52820.16508, 1000]
    - [expert_policy_rollouts, 5354.515982, 53042.10354, 1000]
    - [expert_policy_rollouts, 5252.57395, 50219.51075, 1000]
    - [expert_policy_rollouts, 5168.702374, 48715.43091, 1000]
    - [expert_policy_rollouts, 5190.24278, 48330.5172, 1000]
    - [expert_policy_rollouts, 5141.616356, 47052.98867, 1000]
    - [expert_policy_rollouts, 5247.755739, 50271.78599, 1000]
    - [expert_policy_rollouts, 5309.388735, 51919.9449, 1000]
    - [expert_policy_rollouts, 5077.423717, 45691.58885, 1000]
    - [expert_policy_rollouts, 5157.361586, 47894.35914, 1000]
    - [expert_policy_rollouts, 5283.078346, 51507.14895, 1000]
    - [expert_policy_rollouts, 5244.460619, 49937.07896, 1000]
    - [expert_policy_rollouts, 5291.260235, 51658.95398, 1000]
    - [expert_policy_rollouts, 5324.267012, 52876.76982, 1000]
    - [expert_policy_rollouts, 5251.785721, 50401.9031, 1000]
    - [expert_policy_rollouts, 5142.360501, 47639.69396, 1000]
    - [expert_policy_rollouts, 5312.519021, 51982.92208, 1000]
    - [expert_policy_rollouts, 5200.854437, 49566.7218, 1000]
    - [expert_policy_rollouts, 5230.06777, 50247.15398, 1000]
    - [expert_policy_rollouts, 5107.340802, 46718.43518, 1000]
    - [expert_policy_rollouts, 5261.05288, 50663.7507, 1000]
    - [expert_policy_rollouts, 5337.75069, 52870.36814, 1000]
    - [expert_policy_rollouts, 5243.775144, 50124.34065, 1000]
    - [expert_policy_rollouts, 5273.006623, 50987.33215, 1000]
    - [expert_policy_rollouts, 5313.206934, 52063.76876, 1000]
    - [expert_policy_rollouts, 5329.450493, 52537.50523, 1000]
    - [expert_policy_rollouts, 5283.946638, 51439.2113, 1000]
    - [expert_policy_rollouts, 5348.098479, 53087.35143, 1000]
    - [expert_policy_rollouts, 5249.163321, 50244.24694, 1000]
    - [non_expert_demos, 2174.461132, -2535.531612, 1000]
    - [non_expert_demos, 2238.504833, -2076.079899, 1000]
    - [non_expert_demos, 2381.159331, -408.6516138, 1000]
    - [non_expert_demos, 2290.359535, -1816.32548, 1000]
    - [non_expert_demos, 2030.073683, -4246.474612, 1000]
    - [non_expert_demos, 2463.701224, 318.5035683, 1000]
    - [non_expert_demos, 2285.122749, -1805.595288, 1000]
    - [non_expert_demos, 2283.553456, -1547.31476, 1000]
    - [non_expert_demos, 2126.655732, -3166.581856, 1000]
    - [non_expert_demos, 2286.56797, -1048.787079, 1000]
    - [non_expert_demos, 2312.804213, -1055.308983, 1000]
    - [non_expert_demos, 2064.029238, -4298.497642, 1000]
    - [non_expert_demos, 2453.879998, 469.2515415, 1000]
    - [non_expert_demos, 1957.985227, -5202.180819, 1000]
    - [non_expert_demos, 2253.091117, -2189.710894, 1000]
    - [non_expert_demos, 2369.583829, -603.1265064, 1000]
    - [non_expert_demos, 2397.543881, -233.5679246, 1000]
    - [non_expert_demos, 2465.650439, 529.016331, 1000]
    - [non_expert_demos, 2194.465919, -2336.213031, 1000]
    - [non_expert_demos, 2262.963228, -1981.745557, 1000]
    - [learner_rollouts, 5015.60491, 48645.00026, 1000]
    - [learner_rollouts, 4976.241672, 47299.23792, 1000]
    - [learner_rollouts, 5007.292743, 48106.58299, 1000]
    - [learner_rollouts, 4990.055522, 48082.91684, 1000]
    - [learner_rollouts, 5004.331991, 48025.54433, 1000]
    - [learner_rollouts, 5078.664143, 50506.71033, 1000]
    - [learner_rollouts, 4987.007653, 47817.2046, 1000]
    - [learner_rollouts, 5023.614255, 49640.88991, 1000]
    - [learner_rollouts, 5216.734475, 54430.82905, 1000]
    - [learner_rollouts, 5011.482712, 48901.4017, 1000]
    - [learner_rollouts, 4923.57166, 45983.14291, 1000]
    - [learner_rollouts, 4965.549692, 47206.87976, 1000]
    - [learner_rollouts, 5065.738942, 49679.7624, 1000]
    - [learner_rollouts, 4869.701148, 44836.53392, 1000]
    - [learner_rollouts, 4903.574128, 45317.78647, 1000]
    - [learner_rollouts, 4906.334654, 46058.59979, 1000]
    - [learner_rollouts, 5033.243147, 49471.25563, 1000]
    - [learner_rollouts, 5043.072232, 49858.16151, 1000]
    - [learner_rollouts, 4954.333623, 46790.17236, 1000]
    - [learner_rollouts, 4916.960999, 46429.9234, 1000]
    - [learner_rollouts, 5001.339748, 48427.83497, 1000]
    - [learner_rollouts, 4799.096332, 42908.20085, 1000]
    - [learner_rollouts, 5013.777701, 48964.66503, 1000]
    - [learner_rollouts, 4919.578101, 45416.02133, 1000]
    - [learner_rollouts, 5129.3968, 52177.70313, 1000]
    - [learner_rollouts, 5074.002703, 49713.70431, 1000]
    - [learner_rollouts, 4983.0407, 47828.60094, 1000]
    - [learner_rollouts, 5261.728356, 55104.34233, 1000]
    - [learner_rollouts, 5131.774665, 51970.08169, 1000]
    - [learner_rollouts, 5074.603813, 50351.59235, 1000]
    - [learner_rollouts, 4998.929142, 48117.47371, 1000]
    - [learner_rollouts, 4913.681547, 45612.67578, 1000]
    - [learner_rollouts, 4974.61095, 47301.00242, 1000]
    - [learner_rollouts, 4932.130837, 46843.67951, 1000]
    - [learner_rollouts, 5021.003795, 49317.41759, 1000]
    - [learner_rollouts, 5025.027038, 49386.78777, 1000]
    - [learner_rollouts, 5034.260511, 48579.78344, 1000]
    - [learner_rollouts, 4937.87448, 46423.15272, 1000]
    - [learner_rollouts, 5069.559577, 49925.96299, 1000]
    - [learner_rollouts, 5012.873678, 48061.01484, 1000]
    - [learner_rollouts, 4982.741858, 47538.53456, 1000]
    - [learner_rollouts, 4948.926914, 47437.37604, 1000]
    - [learner_rollouts, 4909.924564, 45617.90741, 1000]
    - [learner_rollouts, 5120.689271, 51016.1821, 1000]
    - [learner_rollouts, 5110.1379, 51248.90271, 1000]
    - [learner_rollouts, 4876.300872, 44768.54825, 1000]
    - [learner_rollouts, 4885.564037, 45166.8993, 1000]
    - [learner_rollouts, 5171.917376, 53046.0502, 1000]
    - [learner_rollouts, 4942.076985, 46353.02729, 1000]
    - [learner_rollouts, 5102.418359, 50592.86389, 1000]
    - [learner_rollouts, 5029.782216, 49745.64305, 1000]
    - [learner_rollouts, 5045.554139, 49838.79054, 1000]
    - [learner_rollouts, 4885.266334, 44980.12598, 1000]
    - [learner_rollouts, 5005.085685, 48206.21998, 1000]
    - [learner_rollouts, 4999.311172, 48079.52655, 1000]
    - [learner_rollouts, 5002.3581, 48107.39951, 1000]
    - [learner_rollouts, 5138.238098, 51771.33222, 1000]
    - [learner_rollouts, 4904.258007, 45514.92638, 1000]
    - [learner_rollouts, 4954.628901, 47365.71181, 1000]
    - [learner_rollouts, 4908.10172, 45299.39255, 1000]
    - [learner_rollouts, 4979.361336, 47697.5593, 1000]
    - [learner_rollouts, 5029.299901, 49026.92512, 1000]
    - [learner_rollouts, 5072.653977, 50110.6491, 1000]
    - [learner_rollouts, 5086.384695, 50438.56695, 1000]
    - [learner_rollouts, 5053.393148, 49597.64391, 1000]
    - [learner_rollouts, 5046.125832, 48825.80056, 1000]
    - [learner_rollouts, 4855.520106, 44301.29936, 1000]
    - [learner_rollouts, 4980.925246, 47665.11751, 1000]
    - [learner_rollouts, 5179.796898, 53567.04477, 1000]
    - [learner_rollouts, 4743.648509, 41910.5817, 1000]
    - [learner_rollouts, 5077.592916, 50250.96365, 1000]
    - [learner_rollouts, 4800.643907, 45165.09895, 1000]
    - [learner_rollouts, 4986.107336, 47853.44309, 1000]
    - [learner_rollouts, 5000.152387, 48359.01574, 1000]
    - [learner_rollouts, 4996.498947, 48581.1297, 1000]
    - [learner_rollouts, 4944.247522, 47225.16343, 1000]
    - [learner_rollouts, 5007.23105, 48157.62581, 1000]
    - [learner_rollouts, 4793.223003, 43061.45544, 1000]
    - [learner_rollouts, 5136.731738, 52166.01424, 1000]
    - [learner_rollouts, 5082.25918, 50321.28975, 1000]
wasserstein:
  w1: 0.4543500669
  w2: 0.5032495273
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 8.614658575

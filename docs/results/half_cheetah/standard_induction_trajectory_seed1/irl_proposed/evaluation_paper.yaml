# treward evaluate --reward runs/hc_induction_trajectory_seed1/reward.yaml --policy runs/hc_induction_trajectory_seed1/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
ground_truth: true
reward_expression: 63.96*rootx_vel - 2.101*rooty_vel + 1.505*ffoot_vel - 40.6*rootx_vel*rooty_vel - 38.65*rootx_vel*ffoot_vel - 10.19*rooty_vel*ffoot_vel - 88.55*rootx_vel*rooty_vel*ffoot_vel + 2.607*ffoot + 35.66*ffoot*rootx_vel + 66.36*rootx_vel^2 + 49.43*ffoot*rootx_vel^2 + 172*rootx_vel^3 + 10.72*rootz*rooty^2 - 8.405*rooty^3 + 3.994*rootx_vel*bthigh_vel - 8.572*rootx_vel*bshin_vel - 76.42*fthigh*ffoot_vel^2 - 139.4*bshin*fthigh_vel*ffoot_vel - 208.5*ffoot*fthigh_vel^2 + 289.4*rootz_vel*fthigh_vel^2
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
  policy_file: runs/hc_induction_trajectory_seed1/policy.bin
  pooled:
    episodes: 5
    return_mean: 4985.143342
    return_std: 109.1926935
    mean_x_velocity: 5.403770686
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 4985.143342
        return_std: 109.1926935
        mean_x_velocity: 5.403770686
        mean_length: 1000
        returns: [5176.835913, 4875.608681, 4891.203867, 4959.59124, 5022.47701]
        x_velocities: [5.595648944, 5.288470871, 5.309371743, 5.379523622, 5.445838247]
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
return_ratio: 0.947715131
learned_return_gap: 5336.788344
correlation:
  pearson: 0.9982873107
  pearson_without_learner: 0.9994351496
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5158.480718, 42430.19128, 1000]
    - [expert_policy_rollouts, 5306.190186, 46197.76756, 1000]
    - [expert_policy_rollouts, 5278.266894, 45641.02416, 1000]
    - [expert_policy_rollouts, 5289.237166, 45789.10105, 1000]
    - [expert_policy_rollouts, 5317.234586, 46588.36681, 1000]
    - [expert_policy_rollouts, 5295.697117, 46405.43641, 1000]
    - [expert_policy_rollouts, 5280.064495, 45797.53858, 1000]
    - [expert_policy_rollouts, 5195.109626, 43779.82654, 1000]
    - [expert_policy_rollouts, 5286.812342, 46032.92916, 1000]
    - [expert_policy_rollouts, 5168.657179, 43314.18432, 1000]
    - [expert_policy_rollouts, 5225.300539, 44051.33934, 1000]
    - [expert_policy_rollouts, 5264.485501, 45014.0365, 1000]
    - [expert_policy_rollouts, 5314.265324, 46542.64978, 1000]
    - [expert_policy_rollouts, 5262.925005, 45855.75092, 1000]
    - [expert_policy_rollouts, 5243.367916, 44863.62238, 1000]
    - [expert_policy_rollouts, 5316.509326, 46624.02217, 1000]
    - [expert_policy_rollouts, 5313.257801, 46295.01923, 1000]
    - [expert_policy_rollouts, 5312.836186, 47028.14842, 1000]
    - [expert_policy_rollouts, 5296.165388, 45749.19712, 1000]
    - [expert_policy_rollouts, 5221.650454, 43793.76348, 1000]
    - [expert_policy_rollouts, 5304.250631, 46078.65345, 1000]
    - [expert_policy_rollouts, 5336.449396, 47268.7923, 1000]
    - [expert_policy_rollouts, 5354.515982, 47629.87609, 1000]
    - [expert_policy_rollouts, 5252.57395, 44869.50627, 1000]
    - [expert_policy_rollouts, 5168.702374, 43248.99351, 1000]
    - [expert_policy_rollouts, 5190.24278, 43068.72281, 1000]
    - [expert_policy_rollouts, 5141.616356, 41410.557, 1000]
    - [expert_policy_rollouts, 5247.755739, 44743.5036, 1000]
    - [expert_policy_rollouts, 5309.388735, 46270.15373, 1000]
    - [expert_policy_rollouts, 5077.423717, 40194.67589, 1000]
    - [expert_policy_rollouts, 5157.361586, 42500.96742, 1000]
    - [expert_policy_rollouts, 5283.078346, 45942.88469, 1000]
    - [expert_policy_rollouts, 5244.460619, 44535.26282, 1000]
    - [expert_policy_rollouts, 5291.260235, 46199.69198, 1000]
    - [expert_policy_rollouts, 5324.267012, 47259.02604, 1000]
    - [expert_policy_rollouts, 5251.785721, 44902.15636, 1000]
    - [expert_policy_rollouts, 5142.360501, 42112.57878, 1000]
    - [expert_policy_rollouts, 5312.519021, 46323.87816, 1000]
    - [expert_policy_rollouts, 5200.854437, 44196.3671, 1000]
    - [expert_policy_rollouts, 5230.06777, 44730.65534, 1000]
    - [expert_policy_rollouts, 5107.340802, 41242.09838, 1000]
    - [expert_policy_rollouts, 5261.05288, 45328.21287, 1000]
    - [expert_policy_rollouts, 5337.75069, 47237.70387, 1000]
    - [expert_policy_rollouts, 5243.775144, 44809.81337, 1000]
    - [expert_policy_rollouts, 5273.006623, 45375.96887, 1000]
    - [expert_policy_rollouts, 5313.206934, 46673.84061, 1000]
    - [expert_policy_rollouts, 5329.450493, 47157.37735, 1000]
    - [expert_policy_rollouts, 5283.946638, 45980.73626, 1000]
    - [expert_policy_rollouts, 5348.098479, 47606.78973, 1000]
    - [expert_policy_rollouts, 5249.163321, 45058.28995, 1000]
    - [non_expert_demos, 2174.461132, -6691.13223, 1000]
    - [non_expert_demos, 2238.504833, -5788.265651, 1000]
    - [non_expert_demos, 2381.159331, -4965.505407, 1000]
    - [non_expert_demos, 2290.359535, -6017.714176, 1000]
    - [non_expert_demos, 2030.073683, -8087.979262, 1000]
    - [non_expert_demos, 2463.701224, -3757.54409, 1000]
    - [non_expert_demos, 2285.122749, -5680.503418, 1000]
    - [non_expert_demos, 2283.553456, -6028.52857, 1000]
    - [non_expert_demos, 2126.655732, -7334.144036, 1000]
    - [non_expert_demos, 2286.56797, -5956.186142, 1000]
    - [non_expert_demos, 2312.804213, -5319.109921, 1000]
    - [non_expert_demos, 2064.029238, -7585.676284, 1000]
    - [non_expert_demos, 2453.879998, -3735.922178, 1000]
    - [non_expert_demos, 1957.985227, -9154.370003, 1000]
    - [non_expert_demos, 2253.091117, -6592.927145, 1000]
    - [non_expert_demos, 2369.583829, -4939.127152, 1000]
    - [non_expert_demos, 2397.543881, -4561.412742, 1000]
    - [non_expert_demos, 2465.650439, -3613.965438, 1000]
    - [non_expert_demos, 2194.465919, -6103.58005, 1000]
    - [non_expert_demos, 2262.963228, -6089.834483, 1000]
    - [learner_rollouts, 4934.059496, 38310.1369, 1000]
    - [learner_rollouts, 5046.325127, 42093.84617, 1000]
    - [learner_rollouts, 4911.98525, 37829.09555, 1000]
    - [learner_rollouts, 4851.084009, 36554.94949, 1000]
    - [learner_rollouts, 5025.637581, 40678.07342, 1000]
    - [learner_rollouts, 4966.538981, 39405.57812, 1000]
    - [learner_rollouts, 4925.401018, 38679.89908, 1000]
    - [learner_rollouts, 4852.517757, 37577.35836, 1000]
    - [learner_rollouts, 4833.952415, 36202.11472, 1000]
    - [learner_rollouts, 4906.522941, 38087.40329, 1000]
    - [learner_rollouts, 4939.959778, 38664.5234, 1000]
    - [learner_rollouts, 4946.635761, 38674.11397, 1000]
    - [learner_rollouts, 4796.724697, 35027.62848, 1000]
    - [learner_rollouts, 4983.057487, 39064.26345, 1000]
    - [learner_rollouts, 4989.914491, 40538.5977, 1000]
    - [learner_rollouts, 4924.539331, 38048.36107, 1000]
    - [learner_rollouts, 4954.060685, 38796.94625, 1000]
    - [learner_rollouts, 5133.166314, 43875.61746, 1000]
    - [learner_rollouts, 4774.981187, 34673.8548, 1000]
    - [learner_rollouts, 4890.916589, 37515.59605, 1000]
    - [learner_rollouts, 4955.596828, 39498.63956, 1000]
    - [learner_rollouts, 4848.502934, 36759.67246, 1000]
    - [learner_rollouts, 4989.552434, 39923.79014, 1000]
    - [learner_rollouts, 5004.12778, 40220.58754, 1000]
    - [learner_rollouts, 4761.216477, 34225.93227, 1000]
    - [learner_rollouts, 4849.026162, 36236.89773, 1000]
    - [learner_rollouts, 4905.643151, 37682.69984, 1000]
    - [learner_rollouts, 4887.146253, 37531.76705, 1000]
    - [learner_rollouts, 4993.27111, 40425.31954, 1000]
    - [learner_rollouts, 5003.826418, 40123.29812, 1000]
    - [learner_rollouts, 5072.254558, 41922.09128, 1000]
    - [learner_rollouts, 4734.377277, 33672.95062, 1000]
    - [learner_rollouts, 4926.323733, 38149.84795, 1000]
    - [learner_rollouts, 4983.456601, 39507.81177, 1000]
    - [learner_rollouts, 5134.021137, 43822.14754, 1000]
    - [learner_rollouts, 5095.702739, 43004.53371, 1000]
    - [learner_rollouts, 4963.436889, 39372.11044, 1000]
    - [learner_rollouts, 4776.505967, 35272.05332, 1000]
    - [learner_rollouts, 4873.818611, 36720.24002, 1000]
    - [learner_rollouts, 5158.178965, 45025.23354, 1000]
    - [learner_rollouts, 5005.706571, 40314.80003, 1000]
    - [learner_rollouts, 4934.122702, 38275.3983, 1000]
    - [learner_rollouts, 5012.10652, 40320.47335, 1000]
    - [learner_rollouts, 5032.099445, 41152.69101, 1000]
    - [learner_rollouts, 4986.079676, 39787.0753, 1000]
    - [learner_rollouts, 4866.324229, 37074.07664, 1000]
    - [learner_rollouts, 4971.187596, 40006.36596, 1000]
    - [learner_rollouts, 4955.660352, 39583.18671, 1000]
    - [learner_rollouts, 5107.866728, 43380.82766, 1000]
    - [learner_rollouts, 4984.194045, 40453.19691, 1000]
    - [learner_rollouts, 4698.345053, 33444.1465, 1000]
    - [learner_rollouts, 5004.141403, 40314.11854, 1000]
    - [learner_rollouts, 4814.188776, 35187.48307, 1000]
    - [learner_rollouts, 4854.418983, 36373.44308, 1000]
    - [learner_rollouts, 4841.669731, 36066.35188, 1000]
    - [learner_rollouts, 4820.698104, 35893.0303, 1000]
    - [learner_rollouts, 4874.372786, 36038.04301, 1000]
    - [learner_rollouts, 4900.103896, 37930.92283, 1000]
    - [learner_rollouts, 4921.539048, 38519.37697, 1000]
    - [learner_rollouts, 5017.708966, 41739.91467, 1000]
    - [learner_rollouts, 4862.679155, 36587.08303, 1000]
    - [learner_rollouts, 5047.987157, 41401.40344, 1000]
    - [learner_rollouts, 4887.369611, 37406.53328, 1000]
    - [learner_rollouts, 4916.279971, 38842.09356, 1000]
    - [learner_rollouts, 5128.146834, 44028.83765, 1000]
    - [learner_rollouts, 5036.268478, 41232.62725, 1000]
    - [learner_rollouts, 5013.048965, 40882.03684, 1000]
    - [learner_rollouts, 4901.347746, 38283.40961, 1000]
    - [learner_rollouts, 4887.729538, 37791.66438, 1000]
    - [learner_rollouts, 5039.271993, 41445.22689, 1000]
    - [learner_rollouts, 4998.501912, 40796.94404, 1000]
    - [learner_rollouts, 5023.971146, 40805.88819, 1000]
    - [learner_rollouts, 5028.796183, 42040.48741, 1000]
    - [learner_rollouts, 4967.442068, 39180.10194, 1000]
    - [learner_rollouts, 4825.121458, 35969.6829, 1000]
    - [learner_rollouts, 4853.977096, 36405.7866, 1000]
    - [learner_rollouts, 4924.491808, 38598.64725, 1000]
    - [learner_rollouts, 4943.818005, 38774.30107, 1000]
    - [learner_rollouts, 4832.247587, 35684.9027, 1000]
    - [learner_rollouts, 4895.960272, 37790.6338, 1000]
wasserstein:
  w1: 0.495394579
  w2: 0.5413710118
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 6.646142663

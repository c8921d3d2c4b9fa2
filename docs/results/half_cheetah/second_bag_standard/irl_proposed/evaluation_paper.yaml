# treward evaluate --reward runs/hc_second_bag_seed0/reward.yaml --policy runs/hc_second_bag_seed0/policy.bin --bag bags/half_cheetah_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
ground_truth: true
reward_expression: 2.506*bfoot + 52.87*rootx_vel - 0.8378*rooty_vel - 5.857*bfoot*rootx_vel - 3.538*bfoot*rooty_vel + 25.93*rootx_vel*rooty_vel + 6.667*bfoot*rootx_vel*rooty_vel - 8.77*fshin + 16.58*bfoot*fshin - 18.85*fshin*rootx_vel - 56.09*bfoot*fshin*rootx_vel + 0.08062*ffoot_vel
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
  policy_file: runs/hc_second_bag_seed0/policy.bin
  pooled:
    episodes: 5
    return_mean: 5205.207997
    return_std: 35.95602817
    mean_x_velocity: 5.611985629
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 5205.207997
        return_std: 35.95602817
        mean_x_velocity: 5.611985629
        mean_length: 1000
        returns: [5188.89691, 5215.135106, 5147.286546, 5218.961088, 5255.760335]
        x_velocities: [5.595813904, 5.62424585, 5.555183079, 5.627474386, 5.657210926]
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
  return_mean: 5252.059906
  return_std: 67.51835839
expert_reference: expert_demos
expert_return: 5252.059906
return_ratio: 0.991079327
learned_return_gap: -543.6101421
correlation:
  pearson: 0.9981503876
  pearson_without_learner: 0.9994439529
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5158.480718, 18401.22094, 1000]
    - [expert_policy_rollouts, 5306.190186, 19453.51291, 1000]
    - [expert_policy_rollouts, 5278.266894, 19187.06346, 1000]
    - [expert_policy_rollouts, 5289.237166, 19360.59349, 1000]
    - [expert_policy_rollouts, 5317.234586, 19530.13969, 1000]
    - [expert_policy_rollouts, 5295.697117, 19375.47845, 1000]
    - [expert_policy_rollouts, 5280.064495, 19244.51576, 1000]
    - [expert_policy_rollouts, 5195.109626, 18689.66164, 1000]
    - [expert_policy_rollouts, 5286.812342, 19296.01044, 1000]
    - [expert_policy_rollouts, 5168.657179, 18488.4234, 1000]
    - [expert_policy_rollouts, 5225.300539, 18902.53585, 1000]
    - [expert_policy_rollouts, 5264.485501, 19100.36805, 1000]
    - [expert_policy_rollouts, 5314.265324, 19522.24396, 1000]
    - [expert_policy_rollouts, 5262.925005, 19209.09622, 1000]
    - [expert_policy_rollouts, 5243.367916, 19086.75939, 1000]
    - [expert_policy_rollouts, 5316.509326, 19509.14763, 1000]
    - [expert_policy_rollouts, 5313.257801, 19493.50074, 1000]
    - [expert_policy_rollouts, 5312.836186, 19536.61373, 1000]
    - [expert_policy_rollouts, 5296.165388, 19351.82484, 1000]
    - [expert_policy_rollouts, 5221.650454, 18840.62782, 1000]
    - [expert_policy_rollouts, 5304.250631, 19429.70745, 1000]
    - [expert_policy_rollouts, 5336.449396, 19621.85553, 1000]
    - [expert_policy_rollouts, 5354.515982, 19839.5118, 1000]
    - [expert_policy_rollouts, 5252.57395, 18995.68705, 1000]
    - [expert_policy_rollouts, 5168.702374, 18534.0484, 1000]
    - [expert_policy_rollouts, 5190.24278, 18674.17041, 1000]
    - [expert_policy_rollouts, 5141.616356, 18340.24779, 1000]
    - [expert_policy_rollouts, 5247.755739, 19101.87123, 1000]
    - [expert_policy_rollouts, 5309.388735, 19473.71346, 1000]
    - [expert_policy_rollouts, 5077.423717, 17903.15099, 1000]
    - [expert_policy_rollouts, 5157.361586, 18419.77586, 1000]
    - [expert_policy_rollouts, 5283.078346, 19273.9514, 1000]
    - [expert_policy_rollouts, 5244.460619, 19070.43321, 1000]
    - [expert_policy_rollouts, 5291.260235, 19349.12132, 1000]
    - [expert_policy_rollouts, 5324.267012, 19517.91693, 1000]
    - [expert_policy_rollouts, 5251.785721, 19130.19052, 1000]
    - [expert_policy_rollouts, 5142.360501, 18390.80692, 1000]
    - [expert_policy_rollouts, 5312.519021, 19469.1535, 1000]
    - [expert_policy_rollouts, 5200.854437, 18777.52122, 1000]
    - [expert_policy_rollouts, 5230.06777, 18979.48253, 1000]
    - [expert_policy_rollouts, 5107.340802, 18144.2259, 1000]
    - [expert_policy_rollouts, 5261.05288, 19117.97744, 1000]
    - [expert_policy_rollouts, 5337.75069, 19651.01615, 1000]
    - [expert_policy_rollouts, 5243.775144, 19051.75005, 1000]
    - [expert_policy_rollouts, 5273.006623, 19161.75626, 1000]
    - [expert_policy_rollouts, 5313.206934, 19546.87135, 1000]
    - [expert_policy_rollouts, 5329.450493, 19608.75795, 1000]
    - [expert_policy_rollouts, 5283.946638, 19256.64794, 1000]
    - [expert_policy_rollouts, 5348.098479, 19723.70152, 1000]
    - [expert_policy_rollouts, 5249.163321, 19038.66111, 1000]
    - [non_expert_demos, 2042.03714, -49.79338429, 1000]
    - [non_expert_demos, 2295.253556, 1652.349133, 1000]
    - [non_expert_demos, 2288.129766, 1654.028302, 1000]
    - [non_expert_demos, 2246.526448, 1421.811936, 1000]
    - [non_expert_demos, 2293.038627, 1751.093561, 1000]
    - [non_expert_demos, 2446.255759, 2741.940147, 1000]
    - [non_expert_demos, 2055.829525, 112.5066463, 1000]
    - [non_expert_demos, 30.87082158, -14216.147, 1000]
    - [non_expert_demos, 2124.702215, 591.7076718, 1000]
    - [non_expert_demos, 2222.439639, 1209.803329, 1000]
    - [non_expert_demos, 2210.597139, 1017.924056, 1000]
    - [non_expert_demos, 1162.300197, -6122.646173, 1000]
    - [non_expert_demos, 2135.318176, 604.2520746, 1000]
    - [non_expert_demos, 2086.369675, 366.6653139, 1000]
    - [non_expert_demos, 2374.11418, 2390.579024, 1000]
    - [non_expert_demos, 2015.238725, -222.416196, 1000]
    - [non_expert_demos, 2084.023184, 334.2623396, 1000]
    - [non_expert_demos, 2120.491134, 553.8578588, 1000]
    - [non_expert_demos, 2219.831583, 1257.744099, 1000]
    - [non_expert_demos, 2000.357926, -233.8773509, 1000]
    - [learner_rollouts, 5190.110869, 19566.78874, 1000]
    - [learner_rollouts, 5231.517734, 19763.29787, 1000]
    - [learner_rollouts, 5369.775934, 20699.48661, 1000]
    - [learner_rollouts, 5249.784158, 19937.23157, 1000]
    - [learner_rollouts, 5092.500268, 18944.73982, 1000]
    - [learner_rollouts, 5053.800375, 18441.58928, 1000]
    - [learner_rollouts, 5304.185832, 20400.15515, 1000]
    - [learner_rollouts, 5077.587095, 18696.83131, 1000]
    - [learner_rollouts, 5134.701537, 19207.96442, 1000]
    - [learner_rollouts, 5344.707384, 20675.54811, 1000]
    - [learner_rollouts, 5242.272389, 19776.06005, 1000]
    - [learner_rollouts, 5123.71318, 19009.92741, 1000]
    - [learner_rollouts, 5174.326673, 19393.93719, 1000]
    - [learner_rollouts, 5101.913011, 18866.3628, 1000]
    - [learner_rollouts, 5208.602409, 19516.94713, 1000]
    - [learner_rollouts, 5161.460387, 19278.15764, 1000]
    - [learner_rollouts, 5124.824285, 19071.15619, 1000]
    - [learner_rollouts, 5255.681462, 20008.57522, 1000]
    - [learner_rollouts, 5048.61244, 18446.27321, 1000]
    - [learner_rollouts, 5180.516134, 19481.93451, 1000]
    - [learner_rollouts, 5101.063075, 19057.78853, 1000]
    - [learner_rollouts, 5232.782407, 19886.005, 1000]
    - [learner_rollouts, 5315.809441, 20455.09637, 1000]
    - [learner_rollouts, 5179.228443, 19459.55717, 1000]
    - [learner_rollouts, 5250.275617, 19935.78178, 1000]
    - [learner_rollouts, 5176.247029, 19382.10379, 1000]
    - [learner_rollouts, 5093.249846, 18898.02536, 1000]
    - [learner_rollouts, 5121.389119, 19011.1546, 1000]
    - [learner_rollouts, 5158.720164, 19405.50465, 1000]
    - [learner_rollouts, 5089.971378, 18785.30016, 1000]
    - [learner_rollouts, 5162.53345, 19326.25559, 1000]
    - [learner_rollouts, 5333.549879, 20495.26677, 1000]
    - [learner_rollouts, 5234.547187, 19954.76981, 1000]
    - [learner_rollouts, 5264.788977, 19925.9925, 1000]
    - [learner_rollouts, 5214.969258, 19721.96143, 1000]
    - [learner_rollouts, 5374.264833, 20753.34849, 1000]
    - [learner_rollouts, 5033.883841, 18230.04842, 1000]
    - [learner_rollouts, 5172.195826, 19301.62101, 1000]
    - [learner_rollouts, 5168.462737, 19379.15533, 1000]
    - [learner_rollouts, 5184.746288, 19459.33385, 1000]
    - [learner_rollouts, 5004.081114, 18185.72908, 1000]
    - [learner_rollouts, 5308.685958, 20285.10144, 1000]
    - [learner_rollouts, 5183.046358, 19443.10555, 1000]
    - [learner_rollouts, 5126.372506, 19080.08043, 1000]
    - [learner_rollouts, 5408.013141, 21043.70237, 1000]
    - [learner_rollouts, 4961.669379, 17897.34112, 1000]
    - [learner_rollouts, 5198.770716, 19586.47094, 1000]
    - [learner_rollouts, 5047.79179, 18494.78397, 1000]
    - [learner_rollouts, 5337.093546, 20590.61997, 1000]
    - [learner_rollouts, 5228.762439, 19714.41284, 1000]
    - [learner_rollouts, 5248.68826, 19916.19784, 1000]
    - [learner_rollouts, 5304.484156, 20296.2764, 1000]
    - [learner_rollouts, 5147.464828, 19141.19395, 1000]
    - [learner_rollouts, 5186.494666, 19529.58701, 1000]
    - [learner_rollouts, 5163.201905, 19336.23874, 1000]
    - [learner_rollouts, 5126.639674, 19047.98038, 1000]
    - [learner_rollouts, 5127.70442, 18950.65297, 1000]
    - [learner_rollouts, 5264.65568, 20064.03168, 1000]
    - [learner_rollouts, 5376.663053, 20823.44588, 1000]
    - [learner_rollouts, 5256.664079, 19945.10214, 1000]
    - [learner_rollouts, 5146.828629, 19200.99885, 1000]
    - [learner_rollouts, 5019.162911, 18232.02083, 1000]
    - [learner_rollouts, 5054.052925, 18545.80049, 1000]
    - [learner_rollouts, 5190.754354, 19639.21017, 1000]
    - [learner_rollouts, 5275.874801, 20131.05416, 1000]
    - [learner_rollouts, 5181.388837, 19447.51973, 1000]
    - [learner_rollouts, 5233.541238, 19784.95801, 1000]
    - [learner_rollouts, 5367.281195, 20726.77796, 1000]
    - [learner_rollouts, 5265.928616, 20029.46109, 1000]
    - [learner_rollouts, 5073.466504, 18793.31079, 1000]
    - [learner_rollouts, 5270.299179, 19943.39004, 1000]
    - [learner_rollouts, 5211.642829, 19724.88148, 1000]
    - [learner_rollouts, 5212.710119, 19748.83079, 1000]
    - [learner_rollouts, 5435.896874, 21085.41855, 1000]
    - [learner_rollouts, 5219.332975, 19757.42149, 1000]
    - [learner_rollouts, 5309.903138, 20349.05701, 1000]
    - [learner_rollouts, 5125.112502, 19065.68568, 1000]
    - [learner_rollouts, 5051.578862, 18552.89851, 1000]
    - [learner_rollouts, 5191.021738, 19513.12874, 1000]
    - [learner_rollouts, 5312.613263, 20353.2435, 1000]
wasserstein:
  w1: 0.7043084852
  w2: 0.7261836598
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 4.087423382

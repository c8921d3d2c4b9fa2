# treward evaluate --reward runs/hc_gail_s0/discriminator.bin --policy runs/hc_gail_s0/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: GAIL discriminator D(s, s'), MLP 34-64-64-1, reward -log(1 - D), 6465 parameters
reward_parameters: 6465
config:
  protocol: gymnasium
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
  policy_file: runs/hc_gail_s0/policy.bin
  pooled:
    episodes: 30
    return_mean: 4869.532951
    return_std: 320.802815
    mean_x_velocity: 5.271615729
    mean_length: 1000
  std_of_seed_means: 82.78392912
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 4981.140991
        return_std: 200.8636241
        mean_x_velocity: 5.388863032
        mean_length: 1000
        returns: [5185.837334, 5013.68775, 5291.600347, 4845.14283, 4997.043934, 4774.676483, 5060.221664, 4885.253507, 4590.514787, 5167.431271]
        x_velocities: [5.602303814, 5.423335492, 5.711225018, 5.244214177, 5.4068484, 5.175202358, 5.474548556, 5.283354418, 4.981128063, 5.586470021]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 4844.347592
        return_std: 259.6001004
        mean_x_velocity: 5.245445088
        mean_length: 1000
        returns: [4671.78394, 4669.15248, 4510.333145, 4690.731375, 4868.274127, 5143.256711, 5242.373763, 5147.582038, 4995.13367, 4504.854672]
        x_velocities: [5.067597304, 5.064058861, 4.896769379, 5.085698416, 5.270663915, 5.555820333, 5.661961417, 5.562735574, 5.401036755, 4.888108929]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 4783.110269
        return_std: 424.7886462
        mean_x_velocity: 5.180539066
        mean_length: 1000
        returns: [4936.179735, 4176.775764, 5059.452415, 4757.638959, 5328.248161, 3914.088548, 5157.601594, 5133.306082, 4657.162894, 4710.648538]
        x_velocities: [5.34465572, 4.544447303, 5.467928369, 5.156139284, 5.750021199, 4.269531975, 5.570394913, 5.544191273, 5.054576566, 5.103504063]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/half_cheetah_expert.bin
  pooled:
    episodes: 30
    return_mean: 5629.537137
    return_std: 59.39361442
    mean_x_velocity: 6.048646903
    mean_length: 1000
  std_of_seed_means: 18.0585163
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 5614.995675
        return_std: 41.6582678
        mean_x_velocity: 6.034413061
        mean_length: 1000
        returns: [5525.229296, 5619.599908, 5595.321421, 5650.578583, 5683.735326, 5650.64887, 5599.124933, 5612.449537, 5631.405568, 5581.86331]
        x_velocities: [5.945818046, 6.039975178, 6.012765326, 6.068775524, 6.107562718, 6.070899225, 6.016983118, 6.029829249, 6.050890004, 6.000632223]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 5654.989574
        return_std: 74.16423755
        mean_x_velocity: 6.07379103
        mean_length: 1000
        returns: [5566.805407, 5643.297886, 5780.204334, 5642.890566, 5626.833669, 5687.832264, 5673.430946, 5666.381786, 5513.246616, 5748.972265]
        x_velocities: [5.986119939, 6.062135919, 6.19938526, 6.063736029, 6.045492755, 6.103176581, 6.09053844, 6.087702402, 5.932484245, 6.167138726]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 5618.626162
        return_std: 48.66958867
        mean_x_velocity: 6.037736619
        mean_length: 1000
        returns: [5522.051489, 5552.056109, 5626.328784, 5606.592995, 5672.926476, 5622.836482, 5691.760933, 5607.555687, 5651.761366, 5632.391294]
        x_velocities: [5.940430522, 5.974909718, 6.044227568, 6.023823707, 6.089588587, 6.04196404, 6.110864989, 6.027662247, 6.072415654, 6.051479155]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 100
  return_mean: 5260.170677
  return_std: 68.52549585
expert_reference: expert_demos
expert_return: 5260.170677
return_ratio: 0.9257366822
correlation:
  pearson: 0.91738307
  pearson_without_learner: 0.9960798951
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5572.509254, 966.4189115, 1000]
    - [expert_policy_rollouts, 5603.55585, 1003.444801, 1000]
    - [expert_policy_rollouts, 5615.73155, 1029.31908, 1000]
    - [expert_policy_rollouts, 5688.668794, 1042.981331, 1000]
    - [expert_policy_rollouts, 5674.906686, 1020.537009, 1000]
    - [expert_policy_rollouts, 5649.042871, 977.9987201, 1000]
    - [expert_policy_rollouts, 5596.488165, 986.5169292, 1000]
    - [expert_policy_rollouts, 5618.567306, 1007.929063, 1000]
    - [expert_policy_rollouts, 5690.587908, 1040.004122, 1000]
    - [expert_policy_rollouts, 5555.719649, 975.4732194, 1000]
    - [expert_policy_rollouts, 5703.613406, 1007.102398, 1000]
    - [expert_policy_rollouts, 5633.32642, 985.6376689, 1000]
    - [expert_policy_rollouts, 5659.605438, 991.021914, 1000]
    - [expert_policy_rollouts, 5644.981435, 1011.804572, 1000]
    - [expert_policy_rollouts, 5626.058809, 1029.700031, 1000]
    - [expert_policy_rollouts, 5691.251951, 1017.256441, 1000]
    - [expert_policy_rollouts, 5681.435872, 1024.531933, 1000]
    - [expert_policy_rollouts, 5680.333239, 1009.825395, 1000]
    - [expert_policy_rollouts, 5761.910667, 1028.26079, 1000]
    - [expert_policy_rollouts, 5702.406396, 989.7068685, 1000]
    - [expert_policy_rollouts, 5629.159518, 1007.407503, 1000]
    - [expert_policy_rollouts, 5723.496459, 1013.931735, 1000]
    - [expert_policy_rollouts, 5603.31583, 1033.175858, 1000]
    - [expert_policy_rollouts, 5532.936661, 996.6211551, 1000]
    - [expert_policy_rollouts, 5516.138742, 995.4080478, 1000]
    - [expert_policy_rollouts, 5694.287156, 1005.487441, 1000]
    - [expert_policy_rollouts, 5634.152632, 1034.641249, 1000]
    - [expert_policy_rollouts, 5515.677081, 1003.264601, 1000]
    - [expert_policy_rollouts, 5708.117253, 1050.191978, 1000]
    - [expert_policy_rollouts, 5580.780049, 1000.17301, 1000]
    - [expert_policy_rollouts, 5685.903693, 1006.737338, 1000]
    - [expert_policy_rollouts, 5574.64707, 1003.366339, 1000]
    - [expert_policy_rollouts, 5543.45572, 1020.837463, 1000]
    - [expert_policy_rollouts, 5578.974973, 1028.850174, 1000]
    - [expert_policy_rollouts, 5626.776364, 990.8496192, 1000]
    - [expert_policy_rollouts, 5625.22471, 971.7504652, 1000]
    - [expert_policy_rollouts, 5616.856896, 1025.957599, 1000]
    - [expert_policy_rollouts, 5683.569965, 1007.609644, 1000]
    - [expert_policy_rollouts, 5725.924319, 1007.162436, 1000]
    - [expert_policy_rollouts, 5670.723161, 1033.267774, 1000]
    - [expert_policy_rollouts, 5523.347018, 994.6432061, 1000]
    - [expert_policy_rollouts, 5566.910061, 1026.189584, 1000]
    - [expert_policy_rollouts, 5628.744568, 1030.784976, 1000]
    - [expert_policy_rollouts, 5586.876889, 999.414849, 1000]
    - [expert_policy_rollouts, 5616.861505, 1043.167508, 1000]
    - [expert_policy_rollouts, 5741.801578, 1009.495871, 1000]
    - [expert_policy_rollouts, 5517.728682, 1002.787725, 1000]
    - [expert_policy_rollouts, 5637.443736, 998.1075531, 1000]
    - [expert_policy_rollouts, 5583.525, 988.2173333, 1000]
    - [expert_policy_rollouts, 5645.252666, 1002.392838, 1000]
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
    - [learner_rollouts, 4970.781825, 967.075973, 1000]
    - [learner_rollouts, 4268.74933, 965.1628189, 1000]
    - [learner_rollouts, 4314.784206, 971.5160882, 1000]
    - [learner_rollouts, 5032.331288, 968.9125433, 1000]
    - [learner_rollouts, 3655.292931, 1009.068673, 1000]
    - [learner_rollouts, 5236.083359, 976.565911, 1000]
    - [learner_rollouts, 4476.905072, 928.9664398, 1000]
    - [learner_rollouts, 5096.240519, 986.1881861, 1000]
    - [learner_rollouts, 4204.904239, 957.061092, 1000]
    - [learner_rollouts, 4233.465905, 964.5610727, 1000]
    - [learner_rollouts, 5032.393729, 979.3071391, 1000]
    - [learner_rollouts, 4660.138446, 969.6205915, 1000]
    - [learner_rollouts, 4799.070583, 971.7460267, 1000]
    - [learner_rollouts, 4481.952177, 981.1778459, 1000]
    - [learner_rollouts, 5236.462457, 966.3398289, 1000]
    - [learner_rollouts, 4848.179745, 990.4049728, 1000]
    - [learner_rollouts, 5087.221239, 949.2869454, 1000]
    - [learner_rollouts, 4752.817691, 983.6263288, 1000]
    - [learner_rollouts, 4347.467468, 978.7947051, 1000]
    - [learner_rollouts, 5104.17358, 964.3817072, 1000]
    - [learner_rollouts, 4850.989083, 977.2483971, 1000]
    - [learner_rollouts, 4938.912032, 959.0278988, 1000]
    - [learner_rollouts, 5118.674062, 974.4762626, 1000]
    - [learner_rollouts, 5363.159556, 958.6715025, 1000]
    - [learner_rollouts, 4760.434561, 977.9465072, 1000]
    - [learner_rollouts, 4830.112877, 954.8418326, 1000]
    - [learner_rollouts, 4574.953088, 975.7542426, 1000]
    - [learner_rollouts, 5160.912772, 959.1949298, 1000]
    - [learner_rollouts, 5190.867406, 976.4407856, 1000]
    - [learner_rollouts, 3154.434139, 968.7967015, 1000]
    - [learner_rollouts, 4919.64871, 979.5892206, 1000]
    - [learner_rollouts, 4920.760915, 960.2505188, 1000]
    - [learner_rollouts, 5107.303537, 989.7498487, 1000]
    - [learner_rollouts, 5230.644051, 977.5916901, 1000]
    - [learner_rollouts, 5286.130911, 951.7668987, 1000]
    - [learner_rollouts, 5317.747491, 955.9604878, 1000]
    - [learner_rollouts, 5135.759709, 949.6110551, 1000]
    - [learner_rollouts, 3904.207964, 1003.441713, 1000]
    - [learner_rollouts, 4970.44102, 960.2066979, 1000]
    - [learner_rollouts, 4488.312704, 935.7146425, 1000]
    - [learner_rollouts, 4692.090956, 980.3859607, 1000]
    - [learner_rollouts, 4212.71921, 972.4654934, 1000]
    - [learner_rollouts, 4915.735996, 956.4758161, 1000]
    - [learner_rollouts, 5297.835207, 944.7980966, 1000]
    - [learner_rollouts, 5348.546352, 955.0312861, 1000]
    - [learner_rollouts, 5073.692871, 959.2184885, 1000]
    - [learner_rollouts, 4812.588734, 961.6149869, 1000]
    - [learner_rollouts, 4085.973504, 949.782369, 1000]
    - [learner_rollouts, 5192.834882, 947.0233168, 1000]
    - [learner_rollouts, 5201.238875, 952.3666462, 1000]
    - [learner_rollouts, 5255.682291, 970.4962554, 1000]
    - [learner_rollouts, 5037.290996, 985.5639915, 1000]
    - [learner_rollouts, 4732.923005, 976.0851408, 1000]
    - [learner_rollouts, 4680.175759, 972.3089898, 1000]
    - [learner_rollouts, 4546.975036, 953.8910843, 1000]
    - [learner_rollouts, 5112.615826, 966.0601053, 1000]
    - [learner_rollouts, 4991.338897, 975.0627227, 1000]
    - [learner_rollouts, 5091.886636, 932.7398195, 1000]
    - [learner_rollouts, 5219.080534, 976.8832165, 1000]
    - [learner_rollouts, 5033.983166, 952.8721456, 1000]
    - [learner_rollouts, 4481.386183, 950.6358238, 1000]
    - [learner_rollouts, 4466.702497, 961.3527272, 1000]
    - [learner_rollouts, 4586.088766, 986.9540944, 1000]
    - [learner_rollouts, 5141.765854, 972.7573385, 1000]
    - [learner_rollouts, 4750.125415, 954.467403, 1000]
    - [learner_rollouts, 5121.858267, 970.7513655, 1000]
    - [learner_rollouts, 4799.286589, 958.8804096, 1000]
    - [learner_rollouts, 4954.256628, 961.8246966, 1000]
    - [learner_rollouts, 3942.599311, 996.5375275, 1000]
    - [learner_rollouts, 4623.67387, 993.3476765, 1000]
    - [learner_rollouts, 5262.11028, 944.9204802, 1000]
    - [learner_rollouts, 4794.120189, 958.782628, 1000]
    - [learner_rollouts, 5137.74391, 960.4435893, 1000]
    - [learner_rollouts, 4291.921849, 952.9326549, 1000]
    - [learner_rollouts, 4965.210468, 946.6637853, 1000]
    - [learner_rollouts, 4660.410654, 950.9426129, 1000]
    - [learner_rollouts, 5077.676635, 978.8406455, 1000]
    - [learner_rollouts, 4590.991456, 978.4841664, 1000]
    - [learner_rollouts, 5083.139249, 964.2320987, 1000]
    - [learner_rollouts, 4428.551148, 972.8642428, 1000]
wasserstein:
  w1: 1.81096852
  w2: 2.053567111
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std (the discriminator's standardisation)
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 13.0383009

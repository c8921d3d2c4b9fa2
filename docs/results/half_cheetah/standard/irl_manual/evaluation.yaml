# treward evaluate --reward /work/main/runs/results_half_cheetah_standard/irl_manual/reward.yaml --policy /work/main/runs/results_half_cheetah_standard/irl_manual/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: 66.8*rootx_vel - 73.73*rooty^2 - 106.4*rootz_vel^2
reward_parameters: 3
config:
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
  policy_file: /work/main/runs/results_half_cheetah_standard/irl_manual/policy.bin
  pooled:
    episodes: 30
    return_mean: 4859.913502
    return_std: 59.01234313
    mean_x_velocity: 5.250993298
    mean_length: 1000
  std_of_seed_means: 33.12811108
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 4901.810232
        return_std: 50.56129227
        mean_x_velocity: 5.292216529
        mean_length: 1000
        returns: [4829.118431, 4977.674211, 4859.236872, 4962.165045, 4921.098389, 4847.783823, 4886.120991, 4955.905591, 4923.435832, 4855.56313]
        x_velocities: [5.219596331, 5.364767322, 5.250177142, 5.352836492, 5.309954131, 5.240010984, 5.276881753, 5.345707247, 5.313131673, 5.249102213]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 4857.122935
        return_std: 54.0700126
        mean_x_velocity: 5.248666663
        mean_length: 1000
        returns: [4774.948086, 4932.342661, 4838.041559, 4801.662658, 4946.003186, 4845.580509, 4905.339737, 4804.065388, 4852.35938, 4870.886187]
        x_velocities: [5.167573825, 5.321232206, 5.2268718, 5.194605203, 5.33612294, 5.235556213, 5.297015199, 5.197907092, 5.24616398, 5.263618175]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 4820.807339
        return_std: 40.92608163
        mean_x_velocity: 5.212096702
        mean_length: 1000
        returns: [4801.103008, 4835.549374, 4797.004909, 4846.760089, 4854.663511, 4886.549314, 4804.524605, 4832.124839, 4824.022977, 4725.77076]
        x_velocities: [5.19168815, 5.225120771, 5.187408677, 5.237551957, 5.249142782, 5.278875426, 5.19509191, 5.221231499, 5.216788214, 5.118067637]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/half_cheetah_expert.bin
  pooled:
    episodes: 30
    return_mean: 5638.136675
    return_std: 62.09803982
    mean_x_velocity: 6.056317088
    mean_length: 1000
  std_of_seed_means: 29.96361454
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 5651.374388
        return_std: 56.24494592
        mean_x_velocity: 6.069762902
        mean_length: 1000
        returns: [5676.593811, 5643.318807, 5496.999396, 5622.574324, 5657.449815, 5700.364115, 5682.694881, 5687.123737, 5655.784072, 5690.840922]
        x_velocities: [6.095223524, 6.061172098, 5.914002176, 6.039285093, 6.080414131, 6.116858028, 6.101440383, 6.105378677, 6.074576736, 6.109278173]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 5596.656673
        return_std: 41.47044008
        mean_x_velocity: 6.014246604
        mean_length: 1000
        returns: [5576.627735, 5612.168546, 5536.456805, 5562.307594, 5640.456278, 5586.047166, 5612.113418, 5664.252791, 5539.253869, 5636.882523]
        x_velocities: [5.990944153, 6.029763131, 5.954547227, 5.978321094, 6.062438574, 6.004288572, 6.028139615, 6.082491136, 5.959299591, 6.052232947]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 5666.378965
        return_std: 63.18032699
        mean_x_velocity: 6.084941756
        mean_length: 1000
        returns: [5664.658684, 5593.942654, 5787.609218, 5549.674952, 5664.470317, 5666.862458, 5693.29053, 5699.941627, 5718.788679, 5624.550528]
        x_velocities: [6.085056786, 6.012900454, 6.206409823, 5.967540482, 6.08554525, 6.083151343, 6.110857548, 6.119938661, 6.13742603, 6.040591188]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 100
  return_mean: 5260.170677
  return_std: 68.52549585
expert_reference: expert_demos
expert_return: 5260.170677
return_ratio: 0.923907949
correlation:
  pearson: 0.999100249
  pearson_without_learner: 0.999887776
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 21303.38875, 1000]
    - [expert_policy_rollouts, 5516.444315, 20325.12203, 1000]
    - [expert_policy_rollouts, 5705.221824, 22299.78987, 1000]
    - [expert_policy_rollouts, 5535.580375, 20583.59507, 1000]
    - [expert_policy_rollouts, 5693.466849, 21947.45976, 1000]
    - [expert_policy_rollouts, 5525.734575, 20521.01151, 1000]
    - [expert_policy_rollouts, 5495.14379, 20223.73073, 1000]
    - [expert_policy_rollouts, 5663.237617, 21849.88421, 1000]
    - [expert_policy_rollouts, 5574.007402, 20995.09309, 1000]
    - [expert_policy_rollouts, 5575.568602, 20960.43555, 1000]
    - [expert_policy_rollouts, 5382.354018, 19348.83041, 1000]
    - [expert_policy_rollouts, 5637.947771, 21516.00585, 1000]
    - [expert_policy_rollouts, 5633.585168, 21485.44006, 1000]
    - [expert_policy_rollouts, 5714.946025, 22176.13693, 1000]
    - [expert_policy_rollouts, 5591.384995, 21369.47067, 1000]
    - [expert_policy_rollouts, 5620.163879, 21391.57138, 1000]
    - [expert_policy_rollouts, 5685.453349, 22212.12589, 1000]
    - [expert_policy_rollouts, 5700.89128, 22102.5639, 1000]
    - [expert_policy_rollouts, 5620.805973, 21389.75222, 1000]
    - [expert_policy_rollouts, 5675.758826, 21865.19404, 1000]
    - [expert_policy_rollouts, 5658.891706, 21803.55099, 1000]
    - [expert_policy_rollouts, 5682.468694, 22167.11161, 1000]
    - [expert_policy_rollouts, 5630.423941, 21424.81708, 1000]
    - [expert_policy_rollouts, 5615.643035, 21303.90399, 1000]
    - [expert_policy_rollouts, 5527.276105, 20451.85069, 1000]
    - [expert_policy_rollouts, 5542.543462, 20633.49365, 1000]
    - [expert_policy_rollouts, 5606.505707, 21423.53524, 1000]
    - [expert_policy_rollouts, 5593.955701, 21137.93964, 1000]
    - [expert_policy_rollouts, 5660.693622, 21559.96614, 1000]
    - [expert_policy_rollouts, 5607.383154, 21326.68183, 1000]
    - [expert_policy_rollouts, 5701.912259, 22294.77555, 1000]
    - [expert_policy_rollouts, 5587.315214, 21003.83435, 1000]
    - [expert_policy_rollouts, 5580.017276, 21077.34199, 1000]
    - [expert_policy_rollouts, 5577.410829, 20800.63364, 1000]
    - [expert_policy_rollouts, 5658.118261, 21673.65155, 1000]
    - [expert_policy_rollouts, 5626.344991, 21405.31076, 1000]
    - [expert_policy_rollouts, 5572.835391, 20882.02062, 1000]
    - [expert_policy_rollouts, 5649.156632, 21894.47885, 1000]
    - [expert_policy_rollouts, 5675.92379, 21950.21801, 1000]
    - [expert_policy_rollouts, 5651.796395, 21774.87973, 1000]
    - [expert_policy_rollouts, 5651.299773, 21690.37086, 1000]
    - [expert_policy_rollouts, 5563.935557, 20963.95137, 1000]
    - [expert_policy_rollouts, 5715.930951, 22249.69125, 1000]
    - [expert_policy_rollouts, 5585.651744, 21265.86124, 1000]
    - [expert_policy_rollouts, 5588.122432, 20991.30585, 1000]
    - [expert_policy_rollouts, 5644.324053, 21597.37087, 1000]
    - [expert_policy_rollouts, 5592.972003, 21145.23856, 1000]
    - [expert_policy_rollouts, 5644.175305, 21393.48348, 1000]
    - [expert_policy_rollouts, 5653.833459, 21557.74063, 1000]
    - [expert_policy_rollouts, 5665.017827, 21847.78522, 1000]
    - [non_expert_policy_rollouts, 2253.048671, -12366.54319, 1000]
    - [non_expert_policy_rollouts, 2483.141071, -10553.77936, 1000]
    - [non_expert_policy_rollouts, 2309.817851, -11957.46266, 1000]
    - [non_expert_policy_rollouts, 2513.220534, -9931.524519, 1000]
    - [non_expert_policy_rollouts, 2465.522603, -10396.35268, 1000]
    - [non_expert_policy_rollouts, 2499.323622, -9825.335957, 1000]
    - [non_expert_policy_rollouts, 2344.729081, -11164.35368, 1000]
    - [non_expert_policy_rollouts, 2428.871368, -11387.78484, 1000]
    - [non_expert_policy_rollouts, 2145.040223, -13752.29101, 1000]
    - [non_expert_policy_rollouts, 2074.018536, -14122.87999, 1000]
    - [non_expert_policy_rollouts, 2282.095231, -12114.0341, 1000]
    - [non_expert_policy_rollouts, 2145.208294, -13595.0797, 1000]
    - [non_expert_policy_rollouts, 2158.284768, -13631.3401, 1000]
    - [non_expert_policy_rollouts, 2288.684121, -11731.07634, 1000]
    - [non_expert_policy_rollouts, 2196.601662, -13441.42487, 1000]
    - [non_expert_policy_rollouts, 2318.664154, -11893.29996, 1000]
    - [non_expert_policy_rollouts, 2517.207544, -10163.75688, 1000]
    - [non_expert_policy_rollouts, 2461.692137, -9984.435558, 1000]
    - [non_expert_policy_rollouts, 2386.111393, -11244.68386, 1000]
    - [non_expert_policy_rollouts, 2273.439479, -12197.09462, 1000]
    - [non_expert_policy_rollouts, 2242.363703, -12697.62461, 1000]
    - [non_expert_policy_rollouts, 2142.991051, -13498.22641, 1000]
    - [non_expert_policy_rollouts, 2438.816749, -10347.68517, 1000]
    - [non_expert_policy_rollouts, 2454.872169, -10500.56439, 1000]
    - [non_expert_policy_rollouts, 2418.473596, -10506.3221, 1000]
    - [non_expert_policy_rollouts, 2325.415514, -11262.5573, 1000]
    - [non_expert_policy_rollouts, 2312.599291, -12230.69521, 1000]
    - [non_expert_policy_rollouts, 2246.085948, -12443.60491, 1000]
    - [non_expert_policy_rollouts, 2529.234624, -9717.00937, 1000]
    - [non_expert_policy_rollouts, 2019.626094, -14646.22717, 1000]
    - [non_expert_policy_rollouts, 2448.147397, -10818.93184, 1000]
    - [non_expert_policy_rollouts, 2373.906265, -11246.98694, 1000]
    - [non_expert_policy_rollouts, 2512.893303, -10021.03152, 1000]
    - [non_expert_policy_rollouts, 2567.304522, -9200.153091, 1000]
    - [non_expert_policy_rollouts, 2393.302011, -11079.07624, 1000]
    - [non_expert_policy_rollouts, 2209.172466, -12674.29507, 1000]
    - [non_expert_policy_rollouts, 2268.69878, -12014.86829, 1000]
    - [non_expert_policy_rollouts, 2368.124592, -11252.57749, 1000]
    - [non_expert_policy_rollouts, 2257.219707, -12538.39177, 1000]
    - [non_expert_policy_rollouts, 2162.927422, -13078.6308, 1000]
    - [non_expert_policy_rollouts, 2493.436446, -9837.041433, 1000]
    - [non_expert_policy_rollouts, 2439.904089, -10505.86275, 1000]
    - [non_expert_policy_rollouts, 2346.71562, -11266.95516, 1000]
    - [non_expert_policy_rollouts, 2524.365043, -9631.902877, 1000]
    - [non_expert_policy_rollouts, 2300.059187, -13489.36639, 1000]
    - [non_expert_policy_rollouts, 2361.521203, -11355.68173, 1000]
    - [non_expert_policy_rollouts, 2215.7994, -13450.68753, 1000]
    - [non_expert_policy_rollouts, 2430.059884, -10990.73588, 1000]
    - [non_expert_policy_rollouts, 2502.801995, -10059.46067, 1000]
    - [non_expert_policy_rollouts, 2230.398827, -13057.92404, 1000]
    - [learner_rollouts, 4795.610499, 14283.03759, 1000]
    - [learner_rollouts, 4840.477216, 14817.93267, 1000]
    - [learner_rollouts, 4899.645803, 15454.85989, 1000]
    - [learner_rollouts, 4941.227346, 15430.40092, 1000]
    - [learner_rollouts, 4703.677385, 13651.37813, 1000]
    - [learner_rollouts, 4795.95103, 14474.29367, 1000]
    - [learner_rollouts, 4833.060965, 14576.85309, 1000]
    - [learner_rollouts, 4974.475217, 15887.26457, 1000]
    - [learner_rollouts, 4844.074892, 14818.31557, 1000]
    - [learner_rollouts, 4827.930934, 14646.9485, 1000]
    - [learner_rollouts, 4841.421348, 14872.43784, 1000]
    - [learner_rollouts, 4851.168824, 14950.12864, 1000]
    - [learner_rollouts, 4792.963296, 14512.37794, 1000]
    - [learner_rollouts, 4855.453976, 15149.05859, 1000]
    - [learner_rollouts, 4724.318265, 13867.02796, 1000]
    - [learner_rollouts, 4914.412536, 15409.89225, 1000]
    - [learner_rollouts, 4815.538256, 14456.9837, 1000]
    - [learner_rollouts, 4876.648566, 14919.29752, 1000]
    - [learner_rollouts, 4821.952608, 14437.85634, 1000]
    - [learner_rollouts, 4954.631341, 15751.59958, 1000]
    - [learner_rollouts, 4830.428812, 14886.12408, 1000]
    - [learner_rollouts, 4817.468299, 14465.88094, 1000]
    - [learner_rollouts, 4813.086099, 14564.92455, 1000]
    - [learner_rollouts, 4872.47193, 14984.04697, 1000]
    - [learner_rollouts, 4832.150962, 14733.11846, 1000]
    - [learner_rollouts, 4898.106409, 15374.69623, 1000]
    - [learner_rollouts, 4840.239783, 14623.29676, 1000]
    - [learner_rollouts, 4747.902444, 14087.41229, 1000]
    - [learner_rollouts, 4785.625719, 14403.58076, 1000]
    - [learner_rollouts, 4909.136141, 15421.33054, 1000]
    - [learner_rollouts, 4835.616047, 14627.74295, 1000]
    - [learner_rollouts, 4954.761363, 15632.8619, 1000]
    - [learner_rollouts, 4853.44761, 15122.21919, 1000]
    - [learner_rollouts, 4889.108566, 15394.40655, 1000]
    - [learner_rollouts, 4900.120895, 15538.75111, 1000]
    - [learner_rollouts, 4761.510959, 14117.7783, 1000]
    - [learner_rollouts, 4840.892822, 14799.64756, 1000]
    - [learner_rollouts, 4964.176799, 15765.65276, 1000]
    - [learner_rollouts, 4888.535332, 15236.25077, 1000]
    - [learner_rollouts, 4761.041911, 13996.36017, 1000]
    - [learner_rollouts, 4856.839948, 15060.36347, 1000]
    - [learner_rollouts, 4829.885573, 14811.68565, 1000]
    - [learner_rollouts, 4792.504751, 14289.89782, 1000]
    - [learner_rollouts, 4786.407207, 14422.43198, 1000]
    - [learner_rollouts, 4884.76088, 15272.75291, 1000]
    - [learner_rollouts, 4835.069356, 14736.79606, 1000]
    - [learner_rollouts, 4858.511827, 15050.31623, 1000]
    - [learner_rollouts, 4862.790831, 14922.63496, 1000]
    - [learner_rollouts, 4864.211663, 15042.07187, 1000]
    - [learner_rollouts, 4822.442075, 14784.55932, 1000]
wasserstein:
  w1: 0.7049588984
  w2: 0.7360166946
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 8.858537868

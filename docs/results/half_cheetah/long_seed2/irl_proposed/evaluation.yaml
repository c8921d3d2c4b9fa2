# treward evaluate --reward runs/hc_long_s2/reward.yaml --policy runs/hc_long_s2/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: 50.43*rootx_vel + 2.532*rooty_vel + 1.616*ffoot_vel + 5.191*rootx_vel*rooty_vel - 17.95*rootx_vel*ffoot_vel + 50.46*rooty_vel*ffoot_vel + 79.89*rootx_vel*rooty_vel*ffoot_vel + 4.418*ffoot + 21.33*ffoot*rootx_vel + 7.889*rootx_vel^2 - 40.48*ffoot*rootx_vel^2 + 47.03*rootx_vel^3
reward_parameters: 12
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
  policy_file: runs/hc_long_s2/policy.bin
  pooled:
    episodes: 30
    return_mean: 6912.468423
    return_std: 121.1206074
    mean_x_velocity: 7.342778478
    mean_length: 1000
  std_of_seed_means: 18.75372207
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 6894.628137
        return_std: 130.5945839
        mean_x_velocity: 7.324391132
        mean_length: 1000
        returns: [6837.087914, 6728.808047, 6632.991318, 6896.006226, 6915.675511, 6856.95798, 6996.181382, 7081.732532, 7029.741438, 6971.099026]
        x_velocities: [7.264534865, 7.15250753, 7.060004441, 7.326136441, 7.347656912, 7.286540255, 7.427547408, 7.514552992, 7.461611325, 7.402819147]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 6938.384044
        return_std: 68.93957805
        mean_x_velocity: 7.368921725
        mean_length: 1000
        returns: [6961.264527, 6982.431799, 6973.570613, 6793.5816, 6859.805207, 6969.667697, 6985.213959, 6902.34144, 6910.618177, 7045.345422]
        x_velocities: [7.391003661, 7.414321117, 7.405588401, 7.220364114, 7.288487967, 7.401486074, 7.416527808, 7.331655003, 7.340510721, 7.479272385]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 6904.393086
        return_std: 145.4231328
        mean_x_velocity: 7.335022579
        mean_length: 1000
        returns: [6940.259959, 6850.542351, 6951.385797, 6936.537297, 6891.800106, 6791.765849, 6849.965969, 7274.344185, 6878.078217, 6679.251132]
        x_velocities: [7.371444093, 7.279726712, 7.380253914, 7.367364941, 7.32167962, 7.222171653, 7.282041686, 7.710556116, 7.307965435, 7.107021617]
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
return_ratio: 1.314114854
correlation:
  pearson: 0.9916451044
  pearson_without_learner: 0.9999423394
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 26271.13773, 1000]
    - [expert_policy_rollouts, 5516.444315, 25027.05701, 1000]
    - [expert_policy_rollouts, 5705.221824, 27074.61858, 1000]
    - [expert_policy_rollouts, 5535.580375, 25237.2816, 1000]
    - [expert_policy_rollouts, 5693.466849, 26907.92492, 1000]
    - [expert_policy_rollouts, 5525.734575, 25090.68577, 1000]
    - [expert_policy_rollouts, 5495.14379, 24908.32918, 1000]
    - [expert_policy_rollouts, 5663.237617, 26785.04666, 1000]
    - [expert_policy_rollouts, 5574.007402, 25685.98215, 1000]
    - [expert_policy_rollouts, 5575.568602, 25746.3308, 1000]
    - [expert_policy_rollouts, 5382.354018, 23829.40479, 1000]
    - [expert_policy_rollouts, 5637.947771, 26415.66569, 1000]
    - [expert_policy_rollouts, 5633.585168, 26181.52413, 1000]
    - [expert_policy_rollouts, 5714.946025, 27092.72148, 1000]
    - [expert_policy_rollouts, 5591.384995, 25946.10435, 1000]
    - [expert_policy_rollouts, 5620.163879, 26192.81191, 1000]
    - [expert_policy_rollouts, 5685.453349, 26956.07689, 1000]
    - [expert_policy_rollouts, 5700.89128, 26949.10995, 1000]
    - [expert_policy_rollouts, 5620.805973, 26226.43522, 1000]
    - [expert_policy_rollouts, 5675.758826, 26798.86797, 1000]
    - [expert_policy_rollouts, 5658.891706, 26578.91941, 1000]
    - [expert_policy_rollouts, 5682.468694, 26901.92295, 1000]
    - [expert_policy_rollouts, 5630.423941, 26384.3923, 1000]
    - [expert_policy_rollouts, 5615.643035, 26210.66704, 1000]
    - [expert_policy_rollouts, 5527.276105, 25313.08764, 1000]
    - [expert_policy_rollouts, 5542.543462, 25334.57862, 1000]
    - [expert_policy_rollouts, 5606.505707, 26086.62553, 1000]
    - [expert_policy_rollouts, 5593.955701, 25945.35533, 1000]
    - [expert_policy_rollouts, 5660.693622, 26540.21603, 1000]
    - [expert_policy_rollouts, 5607.383154, 26201.6536, 1000]
    - [expert_policy_rollouts, 5701.912259, 26965.8115, 1000]
    - [expert_policy_rollouts, 5587.315214, 25959.84019, 1000]
    - [expert_policy_rollouts, 5580.017276, 25800.11163, 1000]
    - [expert_policy_rollouts, 5577.410829, 25611.85765, 1000]
    - [expert_policy_rollouts, 5658.118261, 26491.80354, 1000]
    - [expert_policy_rollouts, 5626.344991, 26287.25249, 1000]
    - [expert_policy_rollouts, 5572.835391, 25639.81825, 1000]
    - [expert_policy_rollouts, 5649.156632, 26579.74894, 1000]
    - [expert_policy_rollouts, 5675.92379, 26796.97918, 1000]
    - [expert_policy_rollouts, 5651.796395, 26601.29434, 1000]
    - [expert_policy_rollouts, 5651.299773, 26556.17264, 1000]
    - [expert_policy_rollouts, 5563.935557, 25631.22648, 1000]
    - [expert_policy_rollouts, 5715.930951, 27188.58519, 1000]
    - [expert_policy_rollouts, 5585.651744, 25866.27736, 1000]
    - [expert_policy_rollouts, 5588.122432, 25836.61352, 1000]
    - [expert_policy_rollouts, 5644.324053, 26532.92581, 1000]
    - [expert_policy_rollouts, 5592.972003, 25870.75983, 1000]
    - [expert_policy_rollouts, 5644.175305, 26325.95768, 1000]
    - [expert_policy_rollouts, 5653.833459, 26492.70722, 1000]
    - [expert_policy_rollouts, 5665.017827, 26729.61506, 1000]
    - [non_expert_demos, 2174.461132, -3250.416984, 1000]
    - [non_expert_demos, 2238.504833, -2860.048131, 1000]
    - [non_expert_demos, 2381.159331, -1669.991069, 1000]
    - [non_expert_demos, 2290.359535, -2503.149261, 1000]
    - [non_expert_demos, 2030.073683, -4469.784523, 1000]
    - [non_expert_demos, 2463.701224, -1140.536609, 1000]
    - [non_expert_demos, 2285.122749, -2477.207041, 1000]
    - [non_expert_demos, 2283.553456, -2496.217199, 1000]
    - [non_expert_demos, 2126.655732, -3620.102848, 1000]
    - [non_expert_demos, 2286.56797, -2534.37293, 1000]
    - [non_expert_demos, 2312.804213, -2295.930315, 1000]
    - [non_expert_demos, 2064.029238, -4163.779051, 1000]
    - [non_expert_demos, 2453.879998, -1210.458236, 1000]
    - [non_expert_demos, 1957.985227, -4943.028144, 1000]
    - [non_expert_demos, 2253.091117, -2699.087297, 1000]
    - [non_expert_demos, 2369.583829, -1828.554722, 1000]
    - [non_expert_demos, 2397.543881, -1696.155591, 1000]
    - [non_expert_demos, 2465.650439, -1176.894177, 1000]
    - [non_expert_demos, 2194.465919, -3313.947371, 1000]
    - [non_expert_demos, 2262.963228, -2652.845358, 1000]
    - [learner_rollouts, 7067.775637, 45497.45075, 1000]
    - [learner_rollouts, 6992.691982, 44433.32873, 1000]
    - [learner_rollouts, 7074.43862, 45640.88076, 1000]
    - [learner_rollouts, 6792.146783, 41464.82849, 1000]
    - [learner_rollouts, 6890.074639, 42888.2791, 1000]
    - [learner_rollouts, 7084.234136, 45875.76691, 1000]
    - [learner_rollouts, 7011.129302, 44750.74154, 1000]
    - [learner_rollouts, 6902.736878, 42731.76981, 1000]
    - [learner_rollouts, 6899.714496, 42874.6915, 1000]
    - [learner_rollouts, 6827.781191, 41747.34155, 1000]
    - [learner_rollouts, 6922.49653, 43352.24343, 1000]
    - [learner_rollouts, 6716.850745, 40310.80188, 1000]
    - [learner_rollouts, 6978.909514, 44002.88539, 1000]
    - [learner_rollouts, 6834.775262, 41788.2923, 1000]
    - [learner_rollouts, 6941.638063, 43533.9426, 1000]
    - [learner_rollouts, 6813.949702, 41572.6938, 1000]
    - [learner_rollouts, 6863.907492, 42335.48701, 1000]
    - [learner_rollouts, 6761.486792, 40853.48093, 1000]
    - [learner_rollouts, 6832.934396, 42165.05445, 1000]
    - [learner_rollouts, 6848.447984, 42271.36844, 1000]
    - [learner_rollouts, 6891.017489, 42547.65046, 1000]
    - [learner_rollouts, 6879.52833, 42382.07068, 1000]
    - [learner_rollouts, 6718.160862, 40433.61788, 1000]
    - [learner_rollouts, 6933.639234, 43336.956, 1000]
    - [learner_rollouts, 6897.141958, 42866.14899, 1000]
    - [learner_rollouts, 6846.124022, 41986.93463, 1000]
    - [learner_rollouts, 6792.942226, 41272.12404, 1000]
    - [learner_rollouts, 6792.822113, 41309.54932, 1000]
    - [learner_rollouts, 6870.857362, 42418.92019, 1000]
    - [learner_rollouts, 7006.108535, 44475.17421, 1000]
    - [learner_rollouts, 6859.085053, 42366.85703, 1000]
    - [learner_rollouts, 7027.849282, 44668.50186, 1000]
    - [learner_rollouts, 7013.493617, 44257.27824, 1000]
    - [learner_rollouts, 6960.173316, 43779.91223, 1000]
    - [learner_rollouts, 6753.971173, 40429.43431, 1000]
    - [learner_rollouts, 6918.264766, 43156.1653, 1000]
    - [learner_rollouts, 6984.974998, 43810.65955, 1000]
    - [learner_rollouts, 6803.451278, 41501.61957, 1000]
    - [learner_rollouts, 6887.068355, 42510.14637, 1000]
    - [learner_rollouts, 6807.366305, 41653.0045, 1000]
    - [learner_rollouts, 6830.53256, 41697.96184, 1000]
    - [learner_rollouts, 7015.833508, 44800.87688, 1000]
    - [learner_rollouts, 6887.539264, 42608.1412, 1000]
    - [learner_rollouts, 6945.682923, 43645.20314, 1000]
    - [learner_rollouts, 6885.484835, 42810.14316, 1000]
    - [learner_rollouts, 6827.030836, 42011.98034, 1000]
    - [learner_rollouts, 6732.874312, 40626.24287, 1000]
    - [learner_rollouts, 6756.135941, 40943.95094, 1000]
    - [learner_rollouts, 6965.38175, 43731.03428, 1000]
    - [learner_rollouts, 6859.640197, 42415.26568, 1000]
    - [learner_rollouts, 6998.90053, 44404.84951, 1000]
    - [learner_rollouts, 6784.988967, 41232.49854, 1000]
    - [learner_rollouts, 6977.761718, 44128.94644, 1000]
    - [learner_rollouts, 6783.711782, 41052.01959, 1000]
    - [learner_rollouts, 7192.856637, 47175.54016, 1000]
    - [learner_rollouts, 6745.883154, 41344.79251, 1000]
    - [learner_rollouts, 6806.042205, 41544.34611, 1000]
    - [learner_rollouts, 6943.094035, 43488.10846, 1000]
    - [learner_rollouts, 6986.544298, 44165.27815, 1000]
    - [learner_rollouts, 6952.188272, 43689.87648, 1000]
    - [learner_rollouts, 7020.51033, 44710.05176, 1000]
    - [learner_rollouts, 6917.428141, 43391.65479, 1000]
    - [learner_rollouts, 6984.023578, 43981.15767, 1000]
    - [learner_rollouts, 6801.47606, 41533.80892, 1000]
    - [learner_rollouts, 6796.988938, 41308.48884, 1000]
    - [learner_rollouts, 6921.276541, 43542.36314, 1000]
    - [learner_rollouts, 6971.877642, 44044.4631, 1000]
    - [learner_rollouts, 7034.01499, 44805.67136, 1000]
    - [learner_rollouts, 6788.891054, 41137.90689, 1000]
    - [learner_rollouts, 6932.311528, 43412.1326, 1000]
    - [learner_rollouts, 6986.851308, 44070.26198, 1000]
    - [learner_rollouts, 7019.100826, 44626.17105, 1000]
    - [learner_rollouts, 6910.401723, 43268.20584, 1000]
    - [learner_rollouts, 7060.076196, 45378.362, 1000]
    - [learner_rollouts, 7148.83951, 46436.54262, 1000]
    - [learner_rollouts, 6874.625656, 42510.93802, 1000]
    - [learner_rollouts, 6953.514986, 43840.07109, 1000]
    - [learner_rollouts, 6835.991724, 42088.86394, 1000]
    - [learner_rollouts, 6877.860275, 42493.40442, 1000]
    - [learner_rollouts, 6910.153117, 43179.7224, 1000]
wasserstein:
  w1: 0.8238643841
  w2: 0.8479535948
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 5.373270873

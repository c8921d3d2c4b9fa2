# treward evaluate --reward runs/hc_long_s0/reward.yaml --policy runs/hc_long_s0/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: 38.98*rootx_vel + 0.2979*rooty_vel + 1.632*ffoot_vel + 10.41*rootx_vel*rooty_vel - 11.41*rootx_vel*ffoot_vel - 5.854*rooty_vel*ffoot_vel - 52.91*rootx_vel*rooty_vel*ffoot_vel + 4.178*ffoot + 24.76*ffoot*rootx_vel - 15.35*rootx_vel^2 - 26.43*ffoot*rootx_vel^2 - 6.348*rootx_vel^3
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
  policy_file: runs/hc_long_s0/policy.bin
  pooled:
    episodes: 30
    return_mean: 6986.887136
    return_std: 56.398003
    mean_x_velocity: 7.393949649
    mean_length: 1000
  std_of_seed_means: 10.60224687
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 6998.98659
        return_std: 67.57208921
        mean_x_velocity: 7.40645224
        mean_length: 1000
        returns: [6957.044031, 6995.734435, 6941.592143, 7011.445484, 6930.643246, 7132.341151, 7079.784757, 7056.727667, 6971.36321, 6913.18978]
        x_velocities: [7.362962574, 7.401172104, 7.349125097, 7.41956181, 7.3370182, 7.542161804, 7.487401586, 7.46603661, 7.378589573, 7.320493048]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 6973.168389
        return_std: 34.52932912
        mean_x_velocity: 7.380406358
        mean_length: 1000
        returns: [6915.496607, 6940.568516, 7025.061907, 6982.278756, 7001.129219, 6997.71607, 6979.269478, 6922.631956, 7000.466993, 6967.064392]
        x_velocities: [7.323237619, 7.347036585, 7.432631192, 7.389860919, 7.408261386, 7.404229, 7.388876836, 7.32943222, 7.407191957, 7.373305864]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 6988.506428
        return_std: 58.70876853
        mean_x_velocity: 7.394990349
        mean_length: 1000
        returns: [6972.795957, 7019.63933, 7076.477023, 6874.003784, 6938.043026, 6968.515818, 6955.010178, 6994.727681, 7008.490064, 7077.361419]
        x_velocities: [7.376345206, 7.426447023, 7.483412582, 7.280621997, 7.343109327, 7.375587521, 7.359735847, 7.403827983, 7.415463218, 7.48535279]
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
return_ratio: 1.32826244
correlation:
  pearson: 0.9828312728
  pearson_without_learner: 0.9998640812
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 14401.92036, 1000]
    - [expert_policy_rollouts, 5516.444315, 14065.35365, 1000]
    - [expert_policy_rollouts, 5705.221824, 14875.11533, 1000]
    - [expert_policy_rollouts, 5535.580375, 14175.88042, 1000]
    - [expert_policy_rollouts, 5693.466849, 14585.89975, 1000]
    - [expert_policy_rollouts, 5525.734575, 14283.70471, 1000]
    - [expert_policy_rollouts, 5495.14379, 13973.0272, 1000]
    - [expert_policy_rollouts, 5663.237617, 14629.49484, 1000]
    - [expert_policy_rollouts, 5574.007402, 14305.75106, 1000]
    - [expert_policy_rollouts, 5575.568602, 14282.52956, 1000]
    - [expert_policy_rollouts, 5382.354018, 13745.64575, 1000]
    - [expert_policy_rollouts, 5637.947771, 14637.54204, 1000]
    - [expert_policy_rollouts, 5633.585168, 14572.92776, 1000]
    - [expert_policy_rollouts, 5714.946025, 14867.83614, 1000]
    - [expert_policy_rollouts, 5591.384995, 14698.11573, 1000]
    - [expert_policy_rollouts, 5620.163879, 14545.67683, 1000]
    - [expert_policy_rollouts, 5685.453349, 14918.63757, 1000]
    - [expert_policy_rollouts, 5700.89128, 14711.73041, 1000]
    - [expert_policy_rollouts, 5620.805973, 14464.74081, 1000]
    - [expert_policy_rollouts, 5675.758826, 14578.00224, 1000]
    - [expert_policy_rollouts, 5658.891706, 14695.88595, 1000]
    - [expert_policy_rollouts, 5682.468694, 14912.66408, 1000]
    - [expert_policy_rollouts, 5630.423941, 14492.91966, 1000]
    - [expert_policy_rollouts, 5615.643035, 14401.3991, 1000]
    - [expert_policy_rollouts, 5527.276105, 14060.917, 1000]
    - [expert_policy_rollouts, 5542.543462, 14068.56669, 1000]
    - [expert_policy_rollouts, 5606.505707, 14657.57333, 1000]
    - [expert_policy_rollouts, 5593.955701, 14548.09979, 1000]
    - [expert_policy_rollouts, 5660.693622, 14567.94708, 1000]
    - [expert_policy_rollouts, 5607.383154, 14513.95415, 1000]
    - [expert_policy_rollouts, 5701.912259, 14851.97269, 1000]
    - [expert_policy_rollouts, 5587.315214, 14370.57621, 1000]
    - [expert_policy_rollouts, 5580.017276, 14388.30572, 1000]
    - [expert_policy_rollouts, 5577.410829, 14148.01939, 1000]
    - [expert_policy_rollouts, 5658.118261, 14520.74221, 1000]
    - [expert_policy_rollouts, 5626.344991, 14542.46773, 1000]
    - [expert_policy_rollouts, 5572.835391, 14104.60636, 1000]
    - [expert_policy_rollouts, 5649.156632, 14634.04937, 1000]
    - [expert_policy_rollouts, 5675.92379, 14646.33231, 1000]
    - [expert_policy_rollouts, 5651.796395, 14698.85556, 1000]
    - [expert_policy_rollouts, 5651.299773, 14614.87876, 1000]
    - [expert_policy_rollouts, 5563.935557, 14327.33163, 1000]
    - [expert_policy_rollouts, 5715.930951, 14790.35097, 1000]
    - [expert_policy_rollouts, 5585.651744, 14479.61637, 1000]
    - [expert_policy_rollouts, 5588.122432, 14265.43025, 1000]
    - [expert_policy_rollouts, 5644.324053, 14654.01079, 1000]
    - [expert_policy_rollouts, 5592.972003, 14435.69006, 1000]
    - [expert_policy_rollouts, 5644.175305, 14429.5416, 1000]
    - [expert_policy_rollouts, 5653.833459, 14539.40672, 1000]
    - [expert_policy_rollouts, 5665.017827, 14602.322, 1000]
    - [non_expert_demos, 2174.461132, -3190.706199, 1000]
    - [non_expert_demos, 2238.504833, -2865.054823, 1000]
    - [non_expert_demos, 2381.159331, -2058.600753, 1000]
    - [non_expert_demos, 2290.359535, -2590.79998, 1000]
    - [non_expert_demos, 2030.073683, -4043.998987, 1000]
    - [non_expert_demos, 2463.701224, -1625.608899, 1000]
    - [non_expert_demos, 2285.122749, -2621.031141, 1000]
    - [non_expert_demos, 2283.553456, -2651.558174, 1000]
    - [non_expert_demos, 2126.655732, -3489.847003, 1000]
    - [non_expert_demos, 2286.56797, -2707.690217, 1000]
    - [non_expert_demos, 2312.804213, -2462.750692, 1000]
    - [non_expert_demos, 2064.029238, -3840.597225, 1000]
    - [non_expert_demos, 2453.879998, -1687.790337, 1000]
    - [non_expert_demos, 1957.985227, -4417.117791, 1000]
    - [non_expert_demos, 2253.091117, -2733.226987, 1000]
    - [non_expert_demos, 2369.583829, -2107.089546, 1000]
    - [non_expert_demos, 2397.543881, -2011.801452, 1000]
    - [non_expert_demos, 2465.650439, -1726.994159, 1000]
    - [non_expert_demos, 2194.465919, -3222.311046, 1000]
    - [non_expert_demos, 2262.963228, -2718.778024, 1000]
    - [learner_rollouts, 6972.470677, 17822.50437, 1000]
    - [learner_rollouts, 7117.896642, 17996.25929, 1000]
    - [learner_rollouts, 6909.835052, 17650.91979, 1000]
    - [learner_rollouts, 6850.998171, 17531.03537, 1000]
    - [learner_rollouts, 7055.425606, 18005.71567, 1000]
    - [learner_rollouts, 6895.809463, 17645.76806, 1000]
    - [learner_rollouts, 6999.778867, 17773.53336, 1000]
    - [learner_rollouts, 7038.495493, 17788.66964, 1000]
    - [learner_rollouts, 6973.837426, 17791.65011, 1000]
    - [learner_rollouts, 6860.966465, 17621.4967, 1000]
    - [learner_rollouts, 6985.611788, 17847.32133, 1000]
    - [learner_rollouts, 6974.19385, 17815.25992, 1000]
    - [learner_rollouts, 6869.054275, 17575.07374, 1000]
    - [learner_rollouts, 6949.959754, 17620.32083, 1000]
    - [learner_rollouts, 6886.233097, 17490.08879, 1000]
    - [learner_rollouts, 6943.143419, 17697.12676, 1000]
    - [learner_rollouts, 6994.364482, 17874.63458, 1000]
    - [learner_rollouts, 6931.569621, 17606.36832, 1000]
    - [learner_rollouts, 6971.919007, 17779.53114, 1000]
    - [learner_rollouts, 6925.942496, 17664.89791, 1000]
    - [learner_rollouts, 7081.115751, 17880.0039, 1000]
    - [learner_rollouts, 6912.596501, 17432.16041, 1000]
    - [learner_rollouts, 6819.537914, 17448.52198, 1000]
    - [learner_rollouts, 6966.910031, 17786.7025, 1000]
    - [learner_rollouts, 6976.189767, 17716.33226, 1000]
    - [learner_rollouts, 6801.820985, 17492.30685, 1000]
    - [learner_rollouts, 6780.643141, 17459.906, 1000]
    - [learner_rollouts, 6947.63027, 17654.21186, 1000]
    - [learner_rollouts, 6837.415086, 17503.3636, 1000]
    - [learner_rollouts, 7016.14929, 17888.3093, 1000]
    - [learner_rollouts, 6959.28502, 17800.57264, 1000]
    - [learner_rollouts, 7033.707603, 17919.66265, 1000]
    - [learner_rollouts, 6895.658554, 17562.94165, 1000]
    - [learner_rollouts, 6931.715222, 17686.51785, 1000]
    - [learner_rollouts, 7017.490545, 17857.97221, 1000]
    - [learner_rollouts, 7029.374991, 17803.81804, 1000]
    - [learner_rollouts, 6909.386353, 17590.99915, 1000]
    - [learner_rollouts, 6989.79355, 17723.4706, 1000]
    - [learner_rollouts, 7032.729076, 17926.79256, 1000]
    - [learner_rollouts, 6941.66137, 17720.06738, 1000]
    - [learner_rollouts, 7029.067335, 17874.56969, 1000]
    - [learner_rollouts, 6863.931784, 17450.16731, 1000]
    - [learner_rollouts, 6998.729453, 17908.02626, 1000]
    - [learner_rollouts, 7002.053797, 17898.60615, 1000]
    - [learner_rollouts, 6998.87914, 17749.9907, 1000]
    - [learner_rollouts, 6968.261002, 17690.29736, 1000]
    - [learner_rollouts, 6912.725465, 17611.87287, 1000]
    - [learner_rollouts, 7028.655179, 17846.97541, 1000]
    - [learner_rollouts, 7017.528755, 17845.97775, 1000]
    - [learner_rollouts, 6961.449296, 17828.42663, 1000]
    - [learner_rollouts, 7091.101317, 17944.96231, 1000]
    - [learner_rollouts, 6952.613216, 17715.99154, 1000]
    - [learner_rollouts, 6920.973506, 17751.47922, 1000]
    - [learner_rollouts, 6811.838764, 17456.58516, 1000]
    - [learner_rollouts, 6996.469763, 17840.09371, 1000]
    - [learner_rollouts, 7035.30562, 17743.10179, 1000]
    - [learner_rollouts, 7018.252525, 17961.99935, 1000]
    - [learner_rollouts, 6998.742301, 17801.97208, 1000]
    - [learner_rollouts, 7043.122772, 17881.64624, 1000]
    - [learner_rollouts, 6959.452302, 17833.51406, 1000]
    - [learner_rollouts, 6976.148954, 17831.91082, 1000]
    - [learner_rollouts, 6964.944453, 17738.89408, 1000]
    - [learner_rollouts, 7140.061441, 18073.05735, 1000]
    - [learner_rollouts, 6936.494712, 17572.77719, 1000]
    - [learner_rollouts, 6982.463531, 17744.7697, 1000]
    - [learner_rollouts, 6924.573013, 17702.94056, 1000]
    - [learner_rollouts, 6972.303543, 17804.58246, 1000]
    - [learner_rollouts, 7052.243019, 17858.13089, 1000]
    - [learner_rollouts, 6866.861897, 17519.66151, 1000]
    - [learner_rollouts, 7025.676615, 17846.28151, 1000]
    - [learner_rollouts, 6940.368672, 17653.82024, 1000]
    - [learner_rollouts, 6920.121091, 17599.91906, 1000]
    - [learner_rollouts, 7036.061017, 17794.92808, 1000]
    - [learner_rollouts, 6952.786183, 17745.86536, 1000]
    - [learner_rollouts, 7028.966128, 17685.66974, 1000]
    - [learner_rollouts, 6971.664591, 17720.04009, 1000]
    - [learner_rollouts, 7075.533501, 17946.18563, 1000]
    - [learner_rollouts, 7066.922104, 17872.49544, 1000]
    - [learner_rollouts, 7052.90689, 17886.95798, 1000]
    - [learner_rollouts, 6972.205678, 17822.84523, 1000]
wasserstein:
  w1: 0.6354877315
  w2: 0.6620911892
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 6.520522322

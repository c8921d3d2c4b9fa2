# treward evaluate --reward runs/hc_bf16_seed0/reward.yaml --policy runs/hc_bf16_seed0/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
ground_truth: true
reward_expression: 57.01*rootx_vel - 0.7249*rooty_vel + 0.7174*ffoot_vel - 35.93*rootx_vel*rooty_vel - 38.5*rootx_vel*ffoot_vel + 12.45*rooty_vel*ffoot_vel - 60.73*rootx_vel*rooty_vel*ffoot_vel - 5.507*ffoot + 15.89*ffoot*rootx_vel + 57.52*rootx_vel^2 + 13.44*ffoot*rootx_vel^2 + 151.1*rootx_vel^3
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
  policy_file: runs/hc_bf16_seed0/policy.bin
  pooled:
    episodes: 30
    return_mean: 5557.228481
    return_std: 96.31696084
    mean_x_velocity: 5.974295118
    mean_length: 1000
  std_of_seed_means: 38.09109294
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 5507.272413
        return_std: 72.23243968
        mean_x_velocity: 5.923913109
        mean_length: 1000
        returns: [5465.32625, 5644.254406, 5534.129702, 5527.776494, 5522.298712, 5573.917947, 5375.137421, 5437.065408, 5536.520282, 5456.297509]
        x_velocities: [5.884307248, 6.060621147, 5.950383295, 5.944735651, 5.939938862, 5.990416404, 5.789411272, 5.848404578, 5.957749246, 5.873163388]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 5599.661901
        return_std: 98.91552851
        mean_x_velocity: 6.017651554
        mean_length: 1000
        returns: [5624.003206, 5717.101789, 5604.451282, 5658.9818, 5613.87559, 5711.288901, 5356.960274, 5552.83676, 5629.874946, 5527.244463]
        x_velocities: [6.043762925, 6.13699686, 6.022039727, 6.07675224, 6.032254835, 6.131305885, 5.769402121, 5.968931102, 6.051117535, 5.943952314]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 5564.751128
        return_std: 92.06665862
        mean_x_velocity: 5.981320691
        mean_length: 1000
        returns: [5689.139498, 5396.611237, 5554.651988, 5622.84578, 5508.119882, 5603.880801, 5721.674586, 5543.612217, 5514.111734, 5492.863556]
        x_velocities: [6.105689804, 5.807597288, 5.970455779, 6.043057006, 5.920748024, 6.025019139, 6.141856932, 5.960844567, 5.931323731, 5.906614645]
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
return_ratio: 1.056473035
learned_return_gap: -10379.52833
correlation:
  pearson: 0.9969328834
  pearson_without_learner: 0.9994730827
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 47694.66987, 1000]
    - [expert_policy_rollouts, 5516.444315, 44897.496, 1000]
    - [expert_policy_rollouts, 5705.221824, 50077.0655, 1000]
    - [expert_policy_rollouts, 5535.580375, 45369.22605, 1000]
    - [expert_policy_rollouts, 5693.466849, 49396.06403, 1000]
    - [expert_policy_rollouts, 5525.734575, 45135.57133, 1000]
    - [expert_policy_rollouts, 5495.14379, 44884.83936, 1000]
    - [expert_policy_rollouts, 5663.237617, 49208.7439, 1000]
    - [expert_policy_rollouts, 5574.007402, 46482.93629, 1000]
    - [expert_policy_rollouts, 5575.568602, 46491.56507, 1000]
    - [expert_policy_rollouts, 5382.354018, 41602.47192, 1000]
    - [expert_policy_rollouts, 5637.947771, 48224.72828, 1000]
    - [expert_policy_rollouts, 5633.585168, 47836.68842, 1000]
    - [expert_policy_rollouts, 5714.946025, 49766.2397, 1000]
    - [expert_policy_rollouts, 5591.384995, 47137.67505, 1000]
    - [expert_policy_rollouts, 5620.163879, 47456.98058, 1000]
    - [expert_policy_rollouts, 5685.453349, 49505.82374, 1000]
    - [expert_policy_rollouts, 5700.89128, 49659.97416, 1000]
    - [expert_policy_rollouts, 5620.805973, 47745.68257, 1000]
    - [expert_policy_rollouts, 5675.758826, 49356.23946, 1000]
    - [expert_policy_rollouts, 5658.891706, 48619.92447, 1000]
    - [expert_policy_rollouts, 5682.468694, 49194.55138, 1000]
    - [expert_policy_rollouts, 5630.423941, 48111.17876, 1000]
    - [expert_policy_rollouts, 5615.643035, 47661.74398, 1000]
    - [expert_policy_rollouts, 5527.276105, 45576.55311, 1000]
    - [expert_policy_rollouts, 5542.543462, 45752.17258, 1000]
    - [expert_policy_rollouts, 5606.505707, 47240.48763, 1000]
    - [expert_policy_rollouts, 5593.955701, 47032.97505, 1000]
    - [expert_policy_rollouts, 5660.693622, 48584.66277, 1000]
    - [expert_policy_rollouts, 5607.383154, 47666.20494, 1000]
    - [expert_policy_rollouts, 5701.912259, 49486.18208, 1000]
    - [expert_policy_rollouts, 5587.315214, 47103.53818, 1000]
    - [expert_policy_rollouts, 5580.017276, 46567.07194, 1000]
    - [expert_policy_rollouts, 5577.410829, 46284.23847, 1000]
    - [expert_policy_rollouts, 5658.118261, 48548.93032, 1000]
    - [expert_policy_rollouts, 5626.344991, 47818.45551, 1000]
    - [expert_policy_rollouts, 5572.835391, 46588.72912, 1000]
    - [expert_policy_rollouts, 5649.156632, 48419.56781, 1000]
    - [expert_policy_rollouts, 5675.92379, 49313.19649, 1000]
    - [expert_policy_rollouts, 5651.796395, 48648.30958, 1000]
    - [expert_policy_rollouts, 5651.299773, 48582.72999, 1000]
    - [expert_policy_rollouts, 5563.935557, 46189.2763, 1000]
    - [expert_policy_rollouts, 5715.930951, 50253.18951, 1000]
    - [expert_policy_rollouts, 5585.651744, 46907.13802, 1000]
    - [expert_policy_rollouts, 5588.122432, 46888.56195, 1000]
    - [expert_policy_rollouts, 5644.324053, 48111.01756, 1000]
    - [expert_policy_rollouts, 5592.972003, 46868.47979, 1000]
    - [expert_policy_rollouts, 5644.175305, 48017.14744, 1000]
    - [expert_policy_rollouts, 5653.833459, 48347.98657, 1000]
    - [expert_policy_rollouts, 5665.017827, 49054.57328, 1000]
    - [non_expert_demos, 2174.461132, -3704.86726, 1000]
    - [non_expert_demos, 2238.504833, -3291.76726, 1000]
    - [non_expert_demos, 2381.159331, -1966.512012, 1000]
    - [non_expert_demos, 2290.359535, -2828.501061, 1000]
    - [non_expert_demos, 2030.073683, -4968.024698, 1000]
    - [non_expert_demos, 2463.701224, -1211.521113, 1000]
    - [non_expert_demos, 2285.122749, -2892.654148, 1000]
    - [non_expert_demos, 2283.553456, -2753.64976, 1000]
    - [non_expert_demos, 2126.655732, -3999.577482, 1000]
    - [non_expert_demos, 2286.56797, -2687.762282, 1000]
    - [non_expert_demos, 2312.804213, -2568.841175, 1000]
    - [non_expert_demos, 2064.029238, -4749.572112, 1000]
    - [non_expert_demos, 2453.879998, -1298.651612, 1000]
    - [non_expert_demos, 1957.985227, -5701.639019, 1000]
    - [non_expert_demos, 2253.091117, -3087.313436, 1000]
    - [non_expert_demos, 2369.583829, -1971.54765, 1000]
    - [non_expert_demos, 2397.543881, -1806.254157, 1000]
    - [non_expert_demos, 2465.650439, -1132.145129, 1000]
    - [non_expert_demos, 2194.465919, -3531.990825, 1000]
    - [non_expert_demos, 2262.963228, -3111.479967, 1000]
    - [learner_rollouts, 5568.313348, 49108.76321, 1000]
    - [learner_rollouts, 5519.766704, 47850.07236, 1000]
    - [learner_rollouts, 5606.776577, 49751.0529, 1000]
    - [learner_rollouts, 5723.767854, 53399.90052, 1000]
    - [learner_rollouts, 5574.659623, 49209.81924, 1000]
    - [learner_rollouts, 5468.877731, 46600.34207, 1000]
    - [learner_rollouts, 5449.244127, 45949.47802, 1000]
    - [learner_rollouts, 5182.632022, 39603.06963, 1000]
    - [learner_rollouts, 5602.992911, 50555.66768, 1000]
    - [learner_rollouts, 5570.249947, 49492.49219, 1000]
    - [learner_rollouts, 5466.440653, 46571.75085, 1000]
    - [learner_rollouts, 5582.951563, 49527.1704, 1000]
    - [learner_rollouts, 5696.990774, 52784.36548, 1000]
    - [learner_rollouts, 5534.976058, 48163.87894, 1000]
    - [learner_rollouts, 5391.411535, 44790.12088, 1000]
    - [learner_rollouts, 5673.903136, 52028.94386, 1000]
    - [learner_rollouts, 5472.469178, 46776.92417, 1000]
    - [learner_rollouts, 5783.991951, 55016.21502, 1000]
    - [learner_rollouts, 5727.427565, 52992.0758, 1000]
    - [learner_rollouts, 5496.494791, 47549.74374, 1000]
    - [learner_rollouts, 5422.196771, 45681.10708, 1000]
    - [learner_rollouts, 5457.914109, 46138.72025, 1000]
    - [learner_rollouts, 5451.854417, 46378.50875, 1000]
    - [learner_rollouts, 5628.447931, 51006.80314, 1000]
    - [learner_rollouts, 5412.877737, 44991.48555, 1000]
    - [learner_rollouts, 5732.917162, 53469.78136, 1000]
    - [learner_rollouts, 5678.018017, 52111.75581, 1000]
    - [learner_rollouts, 5479.283218, 47008.26356, 1000]
    - [learner_rollouts, 5305.434387, 43141.10261, 1000]
    - [learner_rollouts, 5370.292155, 43636.60246, 1000]
    - [learner_rollouts, 5443.891515, 46071.80824, 1000]
    - [learner_rollouts, 5709.544199, 52751.78786, 1000]
    - [learner_rollouts, 5683.2687, 51856.63322, 1000]
    - [learner_rollouts, 5586.596307, 49938.80805, 1000]
    - [learner_rollouts, 5507.157417, 47220.24365, 1000]
    - [learner_rollouts, 5599.284957, 50225.82424, 1000]
    - [learner_rollouts, 5582.652899, 49422.47217, 1000]
    - [learner_rollouts, 5485.145974, 47572.43352, 1000]
    - [learner_rollouts, 5649.716974, 51280.11358, 1000]
    - [learner_rollouts, 5392.27136, 44505.50212, 1000]
    - [learner_rollouts, 5421.89658, 46037.61262, 1000]
    - [learner_rollouts, 5506.077361, 48539.52771, 1000]
    - [learner_rollouts, 5535.936387, 48112.15014, 1000]
    - [learner_rollouts, 5449.317742, 45918.93428, 1000]
    - [learner_rollouts, 5424.679671, 45789.66625, 1000]
    - [learner_rollouts, 5646.220796, 51420.54608, 1000]
    - [learner_rollouts, 5616.657494, 50469.3969, 1000]
    - [learner_rollouts, 5627.754432, 50277.93596, 1000]
    - [learner_rollouts, 5534.963698, 47967.39191, 1000]
    - [learner_rollouts, 5530.151799, 48258.26789, 1000]
    - [learner_rollouts, 5431.07088, 45725.5699, 1000]
    - [learner_rollouts, 5778.907708, 55022.15054, 1000]
    - [learner_rollouts, 5479.746528, 46766.58428, 1000]
    - [learner_rollouts, 5644.009892, 51554.71578, 1000]
    - [learner_rollouts, 5688.609387, 52252.94913, 1000]
    - [learner_rollouts, 5571.405826, 49420.70222, 1000]
    - [learner_rollouts, 5405.555979, 45135.61732, 1000]
    - [learner_rollouts, 5447.634905, 46053.29308, 1000]
    - [learner_rollouts, 5325.802707, 42945.89319, 1000]
    - [learner_rollouts, 5377.070531, 44817.01435, 1000]
    - [learner_rollouts, 5531.314386, 48447.09439, 1000]
    - [learner_rollouts, 5420.083811, 45568.96607, 1000]
    - [learner_rollouts, 5516.111578, 47633.19877, 1000]
    - [learner_rollouts, 5649.692488, 51133.75351, 1000]
    - [learner_rollouts, 5585.921439, 49437.90387, 1000]
    - [learner_rollouts, 5617.949477, 50386.73131, 1000]
    - [learner_rollouts, 5559.290173, 48593.34345, 1000]
    - [learner_rollouts, 5315.383872, 42966.52897, 1000]
    - [learner_rollouts, 5533.355666, 48368.73393, 1000]
    - [learner_rollouts, 5434.367448, 45446.73084, 1000]
    - [learner_rollouts, 5418.54952, 45157.40186, 1000]
    - [learner_rollouts, 5552.460285, 48852.11085, 1000]
    - [learner_rollouts, 5660.045269, 51423.44524, 1000]
    - [learner_rollouts, 5513.018817, 47822.71071, 1000]
    - [learner_rollouts, 5489.619916, 47618.62951, 1000]
    - [learner_rollouts, 5526.528787, 48335.93108, 1000]
    - [learner_rollouts, 5294.528073, 42594.35262, 1000]
    - [learner_rollouts, 5495.203838, 46862.44165, 1000]
    - [learner_rollouts, 5696.8559, 52705.35506, 1000]
    - [learner_rollouts, 5580.147827, 49541.64917, 1000]
wasserstein:
  w1: 0.5490445623
  w2: 0.5734773753
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 9.220160486

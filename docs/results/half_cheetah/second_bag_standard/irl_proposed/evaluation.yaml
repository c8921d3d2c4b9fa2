# treward evaluate --reward runs/hc_second_bag_seed0/reward.yaml --policy runs/hc_second_bag_seed0/policy.bin --bag bags/half_cheetah_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
ground_truth: true
reward_expression: 2.506*bfoot + 52.87*rootx_vel - 0.8378*rooty_vel - 5.857*bfoot*rootx_vel - 3.538*bfoot*rooty_vel + 25.93*rootx_vel*rooty_vel + 6.667*bfoot*rootx_vel*rooty_vel - 8.77*fshin + 16.58*bfoot*fshin - 18.85*fshin*rootx_vel - 56.09*bfoot*fshin*rootx_vel + 0.08062*ffoot_vel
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
  policy_file: runs/hc_second_bag_seed0/policy.bin
  pooled:
    episodes: 30
    return_mean: 5439.132373
    return_std: 76.96849673
    mean_x_velocity: 5.859607563
    mean_length: 1000
  std_of_seed_means: 11.88383046
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 5439.263306
        return_std: 84.03024199
        mean_x_velocity: 5.860356379
        mean_length: 1000
        returns: [5395.433744, 5548.677083, 5422.936405, 5351.733311, 5344.088592, 5560.623134, 5442.184693, 5460.713188, 5543.710405, 5322.532503]
        x_velocities: [5.814089994, 5.97296043, 5.844341444, 5.769571958, 5.762550359, 5.982872476, 5.86338617, 5.885776961, 5.962156533, 5.745857461]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 5424.512687
        return_std: 78.16750864
        mean_x_velocity: 5.844212746
        mean_length: 1000
        returns: [5531.585899, 5424.296965, 5411.007685, 5477.961878, 5277.253316, 5388.934801, 5562.168668, 5412.047065, 5363.087192, 5396.783405]
        x_velocities: [5.951616621, 5.844590383, 5.827498569, 5.897216333, 5.692083944, 5.81212213, 5.983143793, 5.832693557, 5.785121057, 5.816041077]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 5453.621125
        return_std: 64.63382405
        mean_x_velocity: 5.874253563
        mean_length: 1000
        returns: [5579.151548, 5369.660095, 5429.384216, 5373.79639, 5433.10536, 5543.256817, 5404.699703, 5457.230195, 5458.847558, 5487.079368]
        x_velocities: [6.000364901, 5.792539732, 5.847048109, 5.792789945, 5.852461821, 5.965316953, 5.825621929, 5.877691911, 5.879234569, 5.909465758]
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
  return_mean: 5252.059906
  return_std: 67.51835839
expert_reference: expert_demos
expert_return: 5252.059906
return_ratio: 1.035618875
learned_return_gap: -2306.814059
correlation:
  pearson: 0.9984177579
  pearson_without_learner: 0.9996451719
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 21650.5735, 1000]
    - [expert_policy_rollouts, 5516.444315, 20973.50984, 1000]
    - [expert_policy_rollouts, 5705.221824, 22239.73399, 1000]
    - [expert_policy_rollouts, 5535.580375, 21086.40599, 1000]
    - [expert_policy_rollouts, 5693.466849, 22156.6975, 1000]
    - [expert_policy_rollouts, 5525.734575, 21059.66651, 1000]
    - [expert_policy_rollouts, 5495.14379, 20799.4506, 1000]
    - [expert_policy_rollouts, 5663.237617, 21997.88766, 1000]
    - [expert_policy_rollouts, 5574.007402, 21371.18221, 1000]
    - [expert_policy_rollouts, 5575.568602, 21348.87854, 1000]
    - [expert_policy_rollouts, 5382.354018, 20087.40961, 1000]
    - [expert_policy_rollouts, 5637.947771, 21778.67833, 1000]
    - [expert_policy_rollouts, 5633.585168, 21793.93893, 1000]
    - [expert_policy_rollouts, 5714.946025, 22312.40398, 1000]
    - [expert_policy_rollouts, 5591.384995, 21566.02359, 1000]
    - [expert_policy_rollouts, 5620.163879, 21677.98243, 1000]
    - [expert_policy_rollouts, 5685.453349, 22123.99585, 1000]
    - [expert_policy_rollouts, 5700.89128, 22211.56752, 1000]
    - [expert_policy_rollouts, 5620.805973, 21722.71255, 1000]
    - [expert_policy_rollouts, 5675.758826, 22026.3161, 1000]
    - [expert_policy_rollouts, 5658.891706, 21998.0316, 1000]
    - [expert_policy_rollouts, 5682.468694, 22107.91084, 1000]
    - [expert_policy_rollouts, 5630.423941, 21750.36267, 1000]
    - [expert_policy_rollouts, 5615.643035, 21658.45893, 1000]
    - [expert_policy_rollouts, 5527.276105, 21059.11601, 1000]
    - [expert_policy_rollouts, 5542.543462, 21145.71961, 1000]
    - [expert_policy_rollouts, 5606.505707, 21584.30538, 1000]
    - [expert_policy_rollouts, 5593.955701, 21543.58271, 1000]
    - [expert_policy_rollouts, 5660.693622, 21970.91219, 1000]
    - [expert_policy_rollouts, 5607.383154, 21609.31027, 1000]
    - [expert_policy_rollouts, 5701.912259, 22240.41908, 1000]
    - [expert_policy_rollouts, 5587.315214, 21488.88584, 1000]
    - [expert_policy_rollouts, 5580.017276, 21399.93726, 1000]
    - [expert_policy_rollouts, 5577.410829, 21347.91597, 1000]
    - [expert_policy_rollouts, 5658.118261, 21926.63985, 1000]
    - [expert_policy_rollouts, 5626.344991, 21706.47255, 1000]
    - [expert_policy_rollouts, 5572.835391, 21331.73349, 1000]
    - [expert_policy_rollouts, 5649.156632, 21878.21529, 1000]
    - [expert_policy_rollouts, 5675.92379, 22081.50294, 1000]
    - [expert_policy_rollouts, 5651.796395, 21910.92602, 1000]
    - [expert_policy_rollouts, 5651.299773, 21868.53441, 1000]
    - [expert_policy_rollouts, 5563.935557, 21283.12571, 1000]
    - [expert_policy_rollouts, 5715.930951, 22341.96384, 1000]
    - [expert_policy_rollouts, 5585.651744, 21452.06789, 1000]
    - [expert_policy_rollouts, 5588.122432, 21431.60718, 1000]
    - [expert_policy_rollouts, 5644.324053, 21826.81635, 1000]
    - [expert_policy_rollouts, 5592.972003, 21510.26016, 1000]
    - [expert_policy_rollouts, 5644.175305, 21900.55627, 1000]
    - [expert_policy_rollouts, 5653.833459, 21861.39174, 1000]
    - [expert_policy_rollouts, 5665.017827, 22000.57545, 1000]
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
    - [learner_rollouts, 5477.106043, 21651.54706, 1000]
    - [learner_rollouts, 5525.539331, 22003.98151, 1000]
    - [learner_rollouts, 5482.457188, 21731.27362, 1000]
    - [learner_rollouts, 5402.410048, 21135.92205, 1000]
    - [learner_rollouts, 5361.970163, 20895.35242, 1000]
    - [learner_rollouts, 5509.898175, 21884.87737, 1000]
    - [learner_rollouts, 5352.295786, 20848.08066, 1000]
    - [learner_rollouts, 5453.39618, 21515.44875, 1000]
    - [learner_rollouts, 5477.571623, 21775.66092, 1000]
    - [learner_rollouts, 5194.294765, 19814.66001, 1000]
    - [learner_rollouts, 5453.067804, 21554.76203, 1000]
    - [learner_rollouts, 5470.673388, 21741.19614, 1000]
    - [learner_rollouts, 5368.286454, 20906.67532, 1000]
    - [learner_rollouts, 5408.775454, 21273.00681, 1000]
    - [learner_rollouts, 5501.854928, 21824.25386, 1000]
    - [learner_rollouts, 5452.04733, 21449.65292, 1000]
    - [learner_rollouts, 5413.310323, 21175.25139, 1000]
    - [learner_rollouts, 5437.470424, 21313.75548, 1000]
    - [learner_rollouts, 5339.829192, 20757.84989, 1000]
    - [learner_rollouts, 5297.466295, 20413.09529, 1000]
    - [learner_rollouts, 5462.063616, 21530.62237, 1000]
    - [learner_rollouts, 5438.764357, 21414.6238, 1000]
    - [learner_rollouts, 5417.081262, 21349.36008, 1000]
    - [learner_rollouts, 5469.044581, 21658.05916, 1000]
    - [learner_rollouts, 5289.327744, 20414.53197, 1000]
    - [learner_rollouts, 5332.639873, 20625.41552, 1000]
    - [learner_rollouts, 5572.692515, 22382.43668, 1000]
    - [learner_rollouts, 5352.679175, 20791.75567, 1000]
    - [learner_rollouts, 5396.346197, 21072.1853, 1000]
    - [learner_rollouts, 5405.429595, 21135.4761, 1000]
    - [learner_rollouts, 5353.133004, 20921.74074, 1000]
    - [learner_rollouts, 5531.049132, 22053.25563, 1000]
    - [learner_rollouts, 5551.508949, 22165.0964, 1000]
    - [learner_rollouts, 5296.897011, 20373.30287, 1000]
    - [learner_rollouts, 5419.648102, 21419.3337, 1000]
    - [learner_rollouts, 5378.700336, 20901.78724, 1000]
    - [learner_rollouts, 5402.720091, 21074.92692, 1000]
    - [learner_rollouts, 5514.23189, 21905.75176, 1000]
    - [learner_rollouts, 5360.766635, 20934.44619, 1000]
    - [learner_rollouts, 5315.593378, 20699.39077, 1000]
    - [learner_rollouts, 5426.717711, 21376.99599, 1000]
    - [learner_rollouts, 5410.749459, 21189.97652, 1000]
    - [learner_rollouts, 5496.66318, 21803.49588, 1000]
    - [learner_rollouts, 5528.519191, 22108.53738, 1000]
    - [learner_rollouts, 5388.846888, 21082.17907, 1000]
    - [learner_rollouts, 5479.107527, 21682.58567, 1000]
    - [learner_rollouts, 5351.996807, 20894.91227, 1000]
    - [learner_rollouts, 5397.44194, 21176.70959, 1000]
    - [learner_rollouts, 5490.046306, 21784.13954, 1000]
    - [learner_rollouts, 5329.321172, 20673.56099, 1000]
    - [learner_rollouts, 5483.818288, 21781.77979, 1000]
    - [learner_rollouts, 5503.753204, 21888.03499, 1000]
    - [learner_rollouts, 5454.385972, 21472.38024, 1000]
    - [learner_rollouts, 5306.161011, 20494.09631, 1000]
    - [learner_rollouts, 5374.567653, 20976.40682, 1000]
    - [learner_rollouts, 5417.469283, 21141.82808, 1000]
    - [learner_rollouts, 5382.040679, 21061.07972, 1000]
    - [learner_rollouts, 5367.753526, 20894.34646, 1000]
    - [learner_rollouts, 5340.286166, 20798.57535, 1000]
    - [learner_rollouts, 5476.70822, 21568.28321, 1000]
    - [learner_rollouts, 5479.261376, 21789.58345, 1000]
    - [learner_rollouts, 5433.895766, 21362.54809, 1000]
    - [learner_rollouts, 5430.176274, 21407.03355, 1000]
    - [learner_rollouts, 5424.652765, 21327.98654, 1000]
    - [learner_rollouts, 5477.836435, 21648.0493, 1000]
    - [learner_rollouts, 5528.064832, 22078.08684, 1000]
    - [learner_rollouts, 5393.9011, 21103.03099, 1000]
    - [learner_rollouts, 5352.9195, 20741.93221, 1000]
    - [learner_rollouts, 5445.808089, 21328.56334, 1000]
    - [learner_rollouts, 5454.646191, 21436.39541, 1000]
    - [learner_rollouts, 5388.689995, 21031.92346, 1000]
    - [learner_rollouts, 5443.353158, 21488.11205, 1000]
    - [learner_rollouts, 5427.963535, 21329.14753, 1000]
    - [learner_rollouts, 5433.3479, 21417.73026, 1000]
    - [learner_rollouts, 5443.917714, 21619.03899, 1000]
    - [learner_rollouts, 5359.543497, 20776.41169, 1000]
    - [learner_rollouts, 5403.030131, 21176.53467, 1000]
    - [learner_rollouts, 5338.135926, 20701.51864, 1000]
    - [learner_rollouts, 5476.897301, 21586.7953, 1000]
    - [learner_rollouts, 5340.402735, 20768.00817, 1000]
wasserstein:
  w1: 0.7319992202
  w2: 0.7540256438
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 5.20192349

# treward evaluate --reward runs/half_cheetah_s5000/reward.yaml --policy runs/half_cheetah_s5000/policy.bin --bag bags/half_cheetah_s5000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
ground_truth: true
reward_expression: 5.443*rootz - 5.991*bthigh + 69.31*rootx_vel + 52.31*rootz*bthigh - 174.1*rootz*rootx_vel - 23.32*bthigh*rootx_vel + 154.7*rootz*bthigh*rootx_vel - 0.9231*bthigh_vel + 0.8751*bfoot_vel + 22.94*bthigh_vel*bfoot_vel + 0.1399*fshin_vel + 9.967*fshin_vel^2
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
  policy_file: runs/half_cheetah_s5000/policy.bin
  pooled:
    episodes: 30
    return_mean: 5359.299094
    return_std: 118.6591933
    mean_x_velocity: 5.780909752
    mean_length: 1000
  std_of_seed_means: 26.14903064
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 5326.924217
        return_std: 118.8101863
        mean_x_velocity: 5.748650387
        mean_length: 1000
        returns: [5289.941649, 5065.096939, 5508.703303, 5312.933749, 5316.076769, 5372.203155, 5402.36066, 5452.915484, 5208.285163, 5340.725295]
        x_velocities: [5.71113786, 5.48499848, 5.930827348, 5.733424936, 5.739460925, 5.79499183, 5.824696028, 5.874840243, 5.628114696, 5.764011526]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 5390.9642
        return_std: 117.9858293
        mean_x_velocity: 5.813341162
        mean_length: 1000
        returns: [5306.871512, 5564.32026, 5312.213481, 5420.253916, 5580.682255, 5272.21546, 5206.250322, 5367.057481, 5492.094671, 5387.682643]
        x_velocities: [5.728905788, 5.987760674, 5.734415708, 5.841755855, 6.007030906, 5.692621218, 5.626187194, 5.789956465, 5.914627506, 5.810150303]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 5360.008864
        return_std: 110.2369299
        mean_x_velocity: 5.780737707
        mean_length: 1000
        returns: [5324.295722, 5541.037875, 5419.062621, 5167.543937, 5456.527939, 5255.68259, 5331.277779, 5486.350046, 5358.068718, 5260.241411]
        x_velocities: [5.74614945, 5.96054478, 5.840337831, 5.584760384, 5.879129264, 5.676382891, 5.751835411, 5.907518174, 5.781192187, 5.679526705]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: data/policies/half_cheetah_expert.bin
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
  return_mean: 5234.155722
  return_std: 190.7947649
expert_reference: expert_demos
expert_return: 5234.155722
return_ratio: 1.023908989
learned_return_gap: -3170.127017
correlation:
  pearson: 0.993753679
  pearson_without_learner: 0.9941385265
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 39059.26995, 1000]
    - [expert_policy_rollouts, 5516.444315, 38487.61374, 1000]
    - [expert_policy_rollouts, 5705.221824, 39712.90345, 1000]
    - [expert_policy_rollouts, 5535.580375, 38609.93952, 1000]
    - [expert_policy_rollouts, 5693.466849, 39681.86698, 1000]
    - [expert_policy_rollouts, 5525.734575, 38895.62244, 1000]
    - [expert_policy_rollouts, 5495.14379, 37625.89464, 1000]
    - [expert_policy_rollouts, 5663.237617, 39431.04952, 1000]
    - [expert_policy_rollouts, 5574.007402, 38245.06858, 1000]
    - [expert_policy_rollouts, 5575.568602, 38547.68472, 1000]
    - [expert_policy_rollouts, 5382.354018, 36721.0598, 1000]
    - [expert_policy_rollouts, 5637.947771, 39093.42372, 1000]
    - [expert_policy_rollouts, 5633.585168, 39095.73247, 1000]
    - [expert_policy_rollouts, 5714.946025, 39864.79399, 1000]
    - [expert_policy_rollouts, 5591.384995, 39265.06726, 1000]
    - [expert_policy_rollouts, 5620.163879, 39255.4804, 1000]
    - [expert_policy_rollouts, 5685.453349, 39480.95854, 1000]
    - [expert_policy_rollouts, 5700.89128, 39774.39225, 1000]
    - [expert_policy_rollouts, 5620.805973, 39236.73727, 1000]
    - [expert_policy_rollouts, 5675.758826, 39572.43512, 1000]
    - [expert_policy_rollouts, 5658.891706, 39743.02877, 1000]
    - [expert_policy_rollouts, 5682.468694, 39703.29107, 1000]
    - [expert_policy_rollouts, 5630.423941, 39272.36137, 1000]
    - [expert_policy_rollouts, 5615.643035, 38830.34014, 1000]
    - [expert_policy_rollouts, 5527.276105, 38110.79006, 1000]
    - [expert_policy_rollouts, 5542.543462, 38394.99618, 1000]
    - [expert_policy_rollouts, 5606.505707, 38703.39551, 1000]
    - [expert_policy_rollouts, 5593.955701, 39025.1604, 1000]
    - [expert_policy_rollouts, 5660.693622, 39676.88981, 1000]
    - [expert_policy_rollouts, 5607.383154, 38813.31253, 1000]
    - [expert_policy_rollouts, 5701.912259, 39986.3519, 1000]
    - [expert_policy_rollouts, 5587.315214, 38706.04766, 1000]
    - [expert_policy_rollouts, 5580.017276, 38843.4065, 1000]
    - [expert_policy_rollouts, 5577.410829, 38506.66587, 1000]
    - [expert_policy_rollouts, 5658.118261, 38866.73975, 1000]
    - [expert_policy_rollouts, 5626.344991, 39065.05484, 1000]
    - [expert_policy_rollouts, 5572.835391, 38558.96106, 1000]
    - [expert_policy_rollouts, 5649.156632, 39113.28976, 1000]
    - [expert_policy_rollouts, 5675.92379, 39271.45367, 1000]
    - [expert_policy_rollouts, 5651.796395, 39695.22609, 1000]
    - [expert_policy_rollouts, 5651.299773, 39604.89733, 1000]
    - [expert_policy_rollouts, 5563.935557, 38951.18508, 1000]
    - [expert_policy_rollouts, 5715.930951, 39791.46977, 1000]
    - [expert_policy_rollouts, 5585.651744, 38828.48525, 1000]
    - [expert_policy_rollouts, 5588.122432, 38500.2074, 1000]
    - [expert_policy_rollouts, 5644.324053, 39603.51424, 1000]
    - [expert_policy_rollouts, 5592.972003, 38994.47073, 1000]
    - [expert_policy_rollouts, 5644.175305, 39677.83068, 1000]
    - [expert_policy_rollouts, 5653.833459, 39440.93179, 1000]
    - [expert_policy_rollouts, 5665.017827, 39520.27052, 1000]
    - [non_expert_demos, 2102.425891, 2919.904621, 1000]
    - [non_expert_demos, 2090.370138, 2885.412704, 1000]
    - [non_expert_demos, -182.9264841, -37746.94283, 1000]
    - [non_expert_demos, 2224.214108, 4036.599767, 1000]
    - [non_expert_demos, 2200.86573, 3656.181961, 1000]
    - [non_expert_demos, 2060.114127, 2599.932146, 1000]
    - [non_expert_demos, 2273.89154, 4115.496727, 1000]
    - [non_expert_demos, 2238.43965, 4212.431034, 1000]
    - [non_expert_demos, 2178.587202, 3302.259468, 1000]
    - [non_expert_demos, 2120.604026, 2970.322269, 1000]
    - [non_expert_demos, 2341.436046, 4691.39753, 1000]
    - [non_expert_demos, 2090.390307, 3281.470164, 1000]
    - [non_expert_demos, 2096.61081, 2887.467642, 1000]
    - [non_expert_demos, 2210.783348, 4070.257537, 1000]
    - [non_expert_demos, 2281.524217, 4423.81437, 1000]
    - [non_expert_demos, 1980.571575, 2268.909855, 1000]
    - [non_expert_demos, 2370.69852, 4939.486428, 1000]
    - [non_expert_demos, 2346.330301, 4936.900051, 1000]
    - [non_expert_demos, 2102.099044, 2958.905113, 1000]
    - [non_expert_demos, 2160.00704, 3588.306437, 1000]
    - [learner_rollouts, 5353.441572, 38044.75298, 1000]
    - [learner_rollouts, 5507.355707, 39126.43816, 1000]
    - [learner_rollouts, 5234.441242, 36378.51527, 1000]
    - [learner_rollouts, 5356.499056, 37827.83299, 1000]
    - [learner_rollouts, 5398.74006, 37947.01859, 1000]
    - [learner_rollouts, 5421.36513, 38462.32738, 1000]
    - [learner_rollouts, 5385.052111, 37848.67169, 1000]
    - [learner_rollouts, 5384.813323, 38103.49196, 1000]
    - [learner_rollouts, 5234.394135, 36466.25369, 1000]
    - [learner_rollouts, 5235.916653, 36479.91857, 1000]
    - [learner_rollouts, 5294.205535, 37096.39291, 1000]
    - [learner_rollouts, 5214.760831, 36127.75197, 1000]
    - [learner_rollouts, 5341.256712, 37381.37954, 1000]
    - [learner_rollouts, 5381.967746, 38163.58396, 1000]
    - [learner_rollouts, 5208.147111, 36010.60653, 1000]
    - [learner_rollouts, 5456.916397, 38695.99457, 1000]
    - [learner_rollouts, 5132.590804, 35661.39038, 1000]
    - [learner_rollouts, 5218.59008, 36067.90725, 1000]
    - [learner_rollouts, 5472.154055, 39135.52782, 1000]
    - [learner_rollouts, 5329.42125, 37271.81639, 1000]
    - [learner_rollouts, 5412.203976, 38087.45387, 1000]
    - [learner_rollouts, 5354.372122, 37627.52692, 1000]
    - [learner_rollouts, 5357.481078, 37329.15845, 1000]
    - [learner_rollouts, 5291.438969, 36808.50111, 1000]
    - [learner_rollouts, 5547.979412, 40198.23096, 1000]
    - [learner_rollouts, 5129.506745, 35542.46634, 1000]
    - [learner_rollouts, 5316.371848, 37528.04821, 1000]
    - [learner_rollouts, 5211.700226, 36799.4506, 1000]
    - [learner_rollouts, 5350.51562, 37455.26162, 1000]
    - [learner_rollouts, 5557.603666, 40076.30342, 1000]
    - [learner_rollouts, 5218.130497, 36572.83764, 1000]
    - [learner_rollouts, 5350.08498, 37419.88911, 1000]
    - [learner_rollouts, 5651.855724, 40675.194, 1000]
    - [learner_rollouts, 5478.581156, 39298.21596, 1000]
    - [learner_rollouts, 5533.264869, 39834.92446, 1000]
    - [learner_rollouts, 5422.971991, 38602.67783, 1000]
    - [learner_rollouts, 5423.186189, 38218.05355, 1000]
    - [learner_rollouts, 5432.149521, 38520.95861, 1000]
    - [learner_rollouts, 5391.923615, 38016.01825, 1000]
    - [learner_rollouts, 5335.897359, 37592.57521, 1000]
    - [learner_rollouts, 5248.529257, 36896.27594, 1000]
    - [learner_rollouts, 5297.930774, 37086.25305, 1000]
    - [learner_rollouts, 5272.106891, 36703.48177, 1000]
    - [learner_rollouts, 5425.722934, 38553.14855, 1000]
    - [learner_rollouts, 5285.42527, 37030.52519, 1000]
    - [learner_rollouts, 5402.328464, 37925.47598, 1000]
    - [learner_rollouts, 5392.581537, 38211.85696, 1000]
    - [learner_rollouts, 5395.647677, 38085.25847, 1000]
    - [learner_rollouts, 5544.3414, 39518.81629, 1000]
    - [learner_rollouts, 5329.12406, 37725.33229, 1000]
    - [learner_rollouts, 5194.417247, 36187.14533, 1000]
    - [learner_rollouts, 5280.822563, 36829.45036, 1000]
    - [learner_rollouts, 5361.535147, 37649.0091, 1000]
    - [learner_rollouts, 5492.825789, 39104.64429, 1000]
    - [learner_rollouts, 5497.145908, 38680.30767, 1000]
    - [learner_rollouts, 5357.569957, 37825.33763, 1000]
    - [learner_rollouts, 5362.035653, 37930.62901, 1000]
    - [learner_rollouts, 5460.872647, 38885.64019, 1000]
    - [learner_rollouts, 5178.131718, 35791.14542, 1000]
    - [learner_rollouts, 5579.118068, 39771.21159, 1000]
    - [learner_rollouts, 5208.141146, 36186.81178, 1000]
    - [learner_rollouts, 5266.745262, 36876.15176, 1000]
    - [learner_rollouts, 5315.000808, 37886.82989, 1000]
    - [learner_rollouts, 5408.753214, 38281.608, 1000]
    - [learner_rollouts, 5486.229, 38951.4302, 1000]
    - [learner_rollouts, 5476.619677, 39240.13994, 1000]
    - [learner_rollouts, 5462.083674, 38923.0089, 1000]
    - [learner_rollouts, 5470.769708, 38984.84153, 1000]
    - [learner_rollouts, 5289.632981, 36705.07331, 1000]
    - [learner_rollouts, 5424.862399, 38182.99701, 1000]
    - [learner_rollouts, 5241.441419, 36841.09016, 1000]
    - [learner_rollouts, 5214.988727, 36436.19657, 1000]
    - [learner_rollouts, 5345.448739, 37669.93355, 1000]
    - [learner_rollouts, 5437.266259, 38615.16112, 1000]
    - [learner_rollouts, 5389.681702, 38171.04784, 1000]
    - [learner_rollouts, 5478.520774, 39152.19722, 1000]
    - [learner_rollouts, 5319.486173, 37624.40225, 1000]
    - [learner_rollouts, 5395.0989, 38229.1803, 1000]
    - [learner_rollouts, 5466.290116, 38876.09429, 1000]
    - [learner_rollouts, 5427.145712, 38579.63192, 1000]
wasserstein:
  w1: 0.8538316622
  w2: 0.8664782172
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does
  summary: does what the demos do (largest gap ffoot 0.93 spreads, limit 2.00; demos against demos 0.09; episodes 1000 steps, the demos' 1000)
  largest_gap: 0.9300531059
  largest_gap_state: ffoot
  mean_gap: 0.371491894
  demos_against_demos_gap: 0.09300090719
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 1000
  length_ratio: 1
  min_length_ratio: 0.8
  episodes: 30
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [ffoot, 0.9300531059, 0.0491729099, 0.2576777857, 0.2242094886]
    - [rooty, 0.8048985475, -0.05337419347, 0.1323234294, 0.2307391878]
    - [ffoot_vel, 0.6463397951, 0.1945151921, 0.1794095674, 5.791587315]
    - [bshin, 0.5445938452, 0.1956017604, 0.0105965718, 0.3647507747]
    - [rootz, 0.4196271861, -0.06739993721, -0.04501186599, 0.05796464909]
    - [bshin_vel, 0.3809480856, -0.2681819481, 0.02317880839, 9.650446251]
    - [fthigh, 0.3196579012, 0.3113532997, 0.3526857799, 0.2438523161]
    - [bthigh, 0.3088964381, 0.07477221828, 0.01992778371, 0.3897478421]
    - [rootx_vel, 0.3013705243, 5.78370468, 5.614116047, 1.254936424]
    - [fthigh_vel, 0.2690752901, -0.05567799907, -0.04128689053, 6.965472603]
    - [rootz_vel, 0.2593748049, -0.07471289212, -0.07594477784, 0.609431229]
    - [bfoot_vel, 0.2392030797, 0.04000757823, 0.2368094717, 11.43463024]
    - [bthigh_vel, 0.2344521283, 0.02722594458, -0.3143473805, 12.27557418]
    - [bfoot, 0.2111149706, 0.1271794435, 0.06391730256, 0.3791979213]
    - [fshin, 0.1761522295, 0.01770077621, 0.01586005539, 0.4861868879]
    - [rooty_vel, 0.1648787551, -0.07434563542, -0.08942864737, 1.70434734]
    - [fshin_vel, 0.1047255101, 0.4400047043, 0.4410839689, 15.52932278]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: largest gap rootx_vel 2.54 spreads (limit 2.00); next rooty 1.07, rootz 1.05; demos against demos 0.09"
  largest_gap: 2.541368883
  largest_gap_state: rootx_vel
  mean_gap: 0.5538327484
  demos_against_demos_gap: 0.09300090719
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 1000
  length_ratio: 1
  min_length_ratio: 0.8
  episodes: 20
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootx_vel, 2.541368883, 2.424859668, 5.614116047, 1.254936424]
    - [rooty, 1.073942125, 0.2419293912, 0.1323234294, 0.2307391878]
    - [rootz, 1.045324032, -0.03141096181, -0.04501186599, 0.05796464909]
    - [ffoot, 0.7836312164, 0.08215303038, 0.2576777857, 0.2242094886]
    - [fthigh, 0.6787392602, 0.1894646875, 0.3526857799, 0.2438523161]
    - [rootz_vel, 0.6305606245, -0.0285315306, -0.07594477784, 0.609431229]
    - [fshin_vel, 0.3823821973, 0.1742175868, 0.4410839689, 15.52932278]
    - [bthigh, 0.3435948402, 0.1522568159, 0.01992778371, 0.3897478421]
    - [fshin, 0.3382407364, -0.1322268268, 0.01586005539, 0.4861868879]
    - [ffoot_vel, 0.2892545245, -0.02615367678, 0.1794095674, 5.791587315]
    - [bthigh_vel, 0.2774245845, 0.03290819358, -0.3143473805, 12.27557418]
    - [fthigh_vel, 0.2621244771, -0.0181169069, -0.04128689053, 6.965472603]
    - [bshin, 0.1914639495, 0.03710584591, 0.0105965718, 0.3647507747]
    - [bfoot, 0.1899323017, 0.133589065, 0.06391730256, 0.3791979213]
    - [bshin_vel, 0.1535503036, -0.1345016058, 0.02317880839, 9.650446251]
    - [rooty_vel, 0.1358397662, -0.03696212151, -0.08942864737, 1.70434734]
    - [bfoot_vel, 0.09778290019, 0.1536686395, 0.2368094717, 11.43463024]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
expert_policy_verdict:
  verdict: does
  summary: does what the demos do (largest gap rootx_vel 0.33 spreads, limit 2.00; demos against demos 0.09; episodes 1000 steps, the demos' 1000)
  largest_gap: 0.3336606412
  largest_gap_state: rootx_vel
  mean_gap: 0.07459580913
  demos_against_demos_gap: 0.09300090719
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 1000
  length_ratio: 1
  min_length_ratio: 0.8
  episodes: 30
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootx_vel, 0.3336606412, 6.032838939, 5.614116047, 1.254936424]
    - [rootz, 0.1038693545, -0.04459960992, -0.04501186599, 0.05796464909]
    - [ffoot, 0.09427518578, 0.278139162, 0.2576777857, 0.2242094886]
    - [rooty, 0.08303987535, 0.1180417835, 0.1323234294, 0.2307391878]
    - [bfoot_vel, 0.06798587153, 0.3567911849, 0.2368094717, 11.43463024]
    - [fshin_vel, 0.06745755152, 0.4550554619, 0.4410839689, 15.52932278]
    - [fshin, 0.06457180735, 0.01827346275, 0.01586005539, 0.4861868879]
    - [fthigh_vel, 0.06449234915, 0.01097976699, -0.04128689053, 6.965472603]
    - [ffoot_vel, 0.06257956649, 0.3923800019, 0.1794095674, 5.791587315]
    - [bfoot, 0.0539183863, 0.0713872682, 0.06391730256, 0.3791979213]
    - [rootz_vel, 0.04828681782, -0.08228951371, -0.07594477784, 0.609431229]
    - [bthigh_vel, 0.04696916862, -0.3857933418, -0.3143473805, 12.27557418]
    - [bshin, 0.04602471755, 0.003581029598, 0.0105965718, 0.3647507747]
    - [fthigh, 0.04260296629, 0.3497749071, 0.3526857799, 0.2438523161]
    - [bthigh, 0.03798541472, 0.01829646036, 0.01992778371, 0.3897478421]
    - [bshin_vel, 0.03318193055, 0.05321166881, 0.02317880839, 9.650446251]
    - [rooty_vel, 0.01722715047, -0.1049977697, -0.08942864737, 1.70434734]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
wall_s: 5.803749855
evaluated_run:
  directory: runs/half_cheetah_s5000
  state: done
  completed_iterations: 75

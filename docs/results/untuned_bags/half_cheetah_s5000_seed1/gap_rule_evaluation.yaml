# treward evaluate --reward runs/half_cheetah_s5000_seed1/reward.yaml --policy runs/half_cheetah_s5000_seed1/policy.bin --bag bags/half_cheetah_s5000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
ground_truth: true
reward_expression: 15.3*rootz + 1.79*bthigh + 38.74*rootx_vel - 9.194*rootz*bthigh - 70.53*rootz*rootx_vel - 0.7608*bthigh*rootx_vel - 5.267*rootz*bthigh*rootx_vel - 0.2857*bthigh_vel + 0.3291*bfoot_vel + 11*bthigh_vel*bfoot_vel + 0.154*fshin_vel + 27.79*fshin_vel^2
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
  policy_file: runs/half_cheetah_s5000_seed1/policy.bin
  pooled:
    episodes: 30
    return_mean: 5748.783066
    return_std: 49.02771065
    mean_x_velocity: 6.156916782
    mean_length: 1000
  std_of_seed_means: 14.10183188
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 5768.689811
        return_std: 44.09660915
        mean_x_velocity: 6.176641658
        mean_length: 1000
        returns: [5795.595445, 5730.235402, 5786.442959, 5742.840272, 5745.987735, 5844.572087, 5831.979933, 5775.292259, 5734.11822, 5699.833796]
        x_velocities: [6.204649052, 6.139224909, 6.195086198, 6.150213979, 6.152664906, 6.25462465, 6.239502509, 6.18421999, 6.141140185, 6.105090199]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 5737.788717
        return_std: 55.65841096
        mean_x_velocity: 6.146497379
        mean_length: 1000
        returns: [5840.63893, 5722.646248, 5770.062839, 5704.459208, 5811.788294, 5737.396524, 5644.716363, 5750.657239, 5713.729859, 5681.791668]
        x_velocities: [6.250105096, 6.13119379, 6.179153183, 6.114358016, 6.222286008, 6.14546879, 6.051554847, 6.156335866, 6.122804707, 6.09171349]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 5739.870671
        return_std: 39.65090918
        mean_x_velocity: 6.147611309
        mean_length: 1000
        returns: [5707.109001, 5787.162807, 5713.762547, 5756.480866, 5678.121603, 5765.426646, 5691.255906, 5784.639104, 5789.061145, 5725.68708]
        x_velocities: [6.113666959, 6.193360087, 6.121166761, 6.16511666, 6.087246399, 6.173305648, 6.098895651, 6.191207136, 6.197460259, 6.134687535]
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
return_ratio: 1.098320985
learned_return_gap: -3430.463619
correlation:
  pearson: 0.9900755769
  pearson_without_learner: 0.9875694511
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 21916.44008, 1000]
    - [expert_policy_rollouts, 5516.444315, 21382.51581, 1000]
    - [expert_policy_rollouts, 5705.221824, 22457.25424, 1000]
    - [expert_policy_rollouts, 5535.580375, 21566.76218, 1000]
    - [expert_policy_rollouts, 5693.466849, 22313.17161, 1000]
    - [expert_policy_rollouts, 5525.734575, 21648.60929, 1000]
    - [expert_policy_rollouts, 5495.14379, 21246.34923, 1000]
    - [expert_policy_rollouts, 5663.237617, 22172.74368, 1000]
    - [expert_policy_rollouts, 5574.007402, 21730.99856, 1000]
    - [expert_policy_rollouts, 5575.568602, 21715.56562, 1000]
    - [expert_policy_rollouts, 5382.354018, 20719.78879, 1000]
    - [expert_policy_rollouts, 5637.947771, 22013.85367, 1000]
    - [expert_policy_rollouts, 5633.585168, 22029.84786, 1000]
    - [expert_policy_rollouts, 5714.946025, 22445.69193, 1000]
    - [expert_policy_rollouts, 5591.384995, 22025.76252, 1000]
    - [expert_policy_rollouts, 5620.163879, 22005.53242, 1000]
    - [expert_policy_rollouts, 5685.453349, 22326.58977, 1000]
    - [expert_policy_rollouts, 5700.89128, 22346.94766, 1000]
    - [expert_policy_rollouts, 5620.805973, 22055.53212, 1000]
    - [expert_policy_rollouts, 5675.758826, 22262.01954, 1000]
    - [expert_policy_rollouts, 5658.891706, 22257.18352, 1000]
    - [expert_policy_rollouts, 5682.468694, 22305.97497, 1000]
    - [expert_policy_rollouts, 5630.423941, 22011.55215, 1000]
    - [expert_policy_rollouts, 5615.643035, 21900.03716, 1000]
    - [expert_policy_rollouts, 5527.276105, 21466.43397, 1000]
    - [expert_policy_rollouts, 5542.543462, 21616.10759, 1000]
    - [expert_policy_rollouts, 5606.505707, 21914.06857, 1000]
    - [expert_policy_rollouts, 5593.955701, 21901.54706, 1000]
    - [expert_policy_rollouts, 5660.693622, 22231.04192, 1000]
    - [expert_policy_rollouts, 5607.383154, 21911.13375, 1000]
    - [expert_policy_rollouts, 5701.912259, 22436.36517, 1000]
    - [expert_policy_rollouts, 5587.315214, 21750.12643, 1000]
    - [expert_policy_rollouts, 5580.017276, 21786.23086, 1000]
    - [expert_policy_rollouts, 5577.410829, 21627.09861, 1000]
    - [expert_policy_rollouts, 5658.118261, 22104.63511, 1000]
    - [expert_policy_rollouts, 5626.344991, 21995.46826, 1000]
    - [expert_policy_rollouts, 5572.835391, 21675.19585, 1000]
    - [expert_policy_rollouts, 5649.156632, 22046.87882, 1000]
    - [expert_policy_rollouts, 5675.92379, 22179.67213, 1000]
    - [expert_policy_rollouts, 5651.796395, 22210.63638, 1000]
    - [expert_policy_rollouts, 5651.299773, 22183.39994, 1000]
    - [expert_policy_rollouts, 5563.935557, 21762.21226, 1000]
    - [expert_policy_rollouts, 5715.930951, 22452.98394, 1000]
    - [expert_policy_rollouts, 5585.651744, 21852.9609, 1000]
    - [expert_policy_rollouts, 5588.122432, 21685.34183, 1000]
    - [expert_policy_rollouts, 5644.324053, 22184.46354, 1000]
    - [expert_policy_rollouts, 5592.972003, 21821.00919, 1000]
    - [expert_policy_rollouts, 5644.175305, 22106.4216, 1000]
    - [expert_policy_rollouts, 5653.833459, 22082.18267, 1000]
    - [expert_policy_rollouts, 5665.017827, 22223.84458, 1000]
    - [non_expert_demos, 2102.425891, 3092.534081, 1000]
    - [non_expert_demos, 2090.370138, 2913.09102, 1000]
    - [non_expert_demos, -182.9264841, -22919.68595, 1000]
    - [non_expert_demos, 2224.214108, 3582.888764, 1000]
    - [non_expert_demos, 2200.86573, 3302.118665, 1000]
    - [non_expert_demos, 2060.114127, 2658.239154, 1000]
    - [non_expert_demos, 2273.89154, 3597.770996, 1000]
    - [non_expert_demos, 2238.43965, 3607.359608, 1000]
    - [non_expert_demos, 2178.587202, 3119.727011, 1000]
    - [non_expert_demos, 2120.604026, 3052.212343, 1000]
    - [non_expert_demos, 2341.436046, 3746.415607, 1000]
    - [non_expert_demos, 2090.390307, 3417.680969, 1000]
    - [non_expert_demos, 2096.61081, 2878.052196, 1000]
    - [non_expert_demos, 2210.783348, 3468.721204, 1000]
    - [non_expert_demos, 2281.524217, 3704.899398, 1000]
    - [non_expert_demos, 1980.571575, 2745.730187, 1000]
    - [non_expert_demos, 2370.69852, 4016.909615, 1000]
    - [non_expert_demos, 2346.330301, 4003.652465, 1000]
    - [non_expert_demos, 2102.099044, 2922.252659, 1000]
    - [non_expert_demos, 2160.00704, 3346.349485, 1000]
    - [learner_rollouts, 5755.795766, 22853.59205, 1000]
    - [learner_rollouts, 5731.898971, 22761.41635, 1000]
    - [learner_rollouts, 5795.545198, 22989.5303, 1000]
    - [learner_rollouts, 5805.868237, 23071.65021, 1000]
    - [learner_rollouts, 5700.969933, 22557.49085, 1000]
    - [learner_rollouts, 5715.945106, 22735.43856, 1000]
    - [learner_rollouts, 5672.345362, 22406.26964, 1000]
    - [learner_rollouts, 5784.999281, 23031.60367, 1000]
    - [learner_rollouts, 5765.78234, 22861.68678, 1000]
    - [learner_rollouts, 5802.84957, 23046.45414, 1000]
    - [learner_rollouts, 5832.486769, 23230.22881, 1000]
    - [learner_rollouts, 5731.900441, 22641.85068, 1000]
    - [learner_rollouts, 5714.148265, 22602.89535, 1000]
    - [learner_rollouts, 5698.157616, 22560.72656, 1000]
    - [learner_rollouts, 5709.545947, 22640.78722, 1000]
    - [learner_rollouts, 5775.892908, 22941.17967, 1000]
    - [learner_rollouts, 5836.283856, 23286.86484, 1000]
    - [learner_rollouts, 5718.229468, 22733.07402, 1000]
    - [learner_rollouts, 5760.68536, 22977.60628, 1000]
    - [learner_rollouts, 5754.897043, 22813.22958, 1000]
    - [learner_rollouts, 5655.251815, 22284.14206, 1000]
    - [learner_rollouts, 5694.285542, 22484.73483, 1000]
    - [learner_rollouts, 5722.2118, 22750.38268, 1000]
    - [learner_rollouts, 5756.5361, 22961.37729, 1000]
    - [learner_rollouts, 5734.188015, 22778.41754, 1000]
    - [learner_rollouts, 5929.201605, 23645.92041, 1000]
    - [learner_rollouts, 5722.625241, 22705.55425, 1000]
    - [learner_rollouts, 5807.482715, 23087.12763, 1000]
    - [learner_rollouts, 5814.956319, 23213.53828, 1000]
    - [learner_rollouts, 5730.822241, 22743.53365, 1000]
    - [learner_rollouts, 5767.694209, 22874.97012, 1000]
    - [learner_rollouts, 5882.396454, 23430.2849, 1000]
    - [learner_rollouts, 5668.059167, 22371.42436, 1000]
    - [learner_rollouts, 5798.22112, 23051.90121, 1000]
    - [learner_rollouts, 5730.961515, 22663.04252, 1000]
    - [learner_rollouts, 5741.483108, 22801.99139, 1000]
    - [learner_rollouts, 5767.772742, 22973.84169, 1000]
    - [learner_rollouts, 5803.277526, 23054.8601, 1000]
    - [learner_rollouts, 5764.413652, 22940.73279, 1000]
    - [learner_rollouts, 5772.146308, 22884.88257, 1000]
    - [learner_rollouts, 5751.258863, 22675.76974, 1000]
    - [learner_rollouts, 5730.478948, 22709.64365, 1000]
    - [learner_rollouts, 5720.619526, 22700.88506, 1000]
    - [learner_rollouts, 5722.682397, 22585.52526, 1000]
    - [learner_rollouts, 5773.296976, 22911.85121, 1000]
    - [learner_rollouts, 5837.146682, 23244.34401, 1000]
    - [learner_rollouts, 5721.817419, 22729.52424, 1000]
    - [learner_rollouts, 5755.610759, 22802.43218, 1000]
    - [learner_rollouts, 5697.921559, 22544.72252, 1000]
    - [learner_rollouts, 5802.049592, 23044.42316, 1000]
    - [learner_rollouts, 5687.476838, 22526.13184, 1000]
    - [learner_rollouts, 5658.353303, 22333.6326, 1000]
    - [learner_rollouts, 5753.266402, 22730.5548, 1000]
    - [learner_rollouts, 5746.72298, 22736.21392, 1000]
    - [learner_rollouts, 5752.961069, 22826.91462, 1000]
    - [learner_rollouts, 5756.704163, 22818.4706, 1000]
    - [learner_rollouts, 5804.693034, 23043.59193, 1000]
    - [learner_rollouts, 5777.317088, 22976.44885, 1000]
    - [learner_rollouts, 5770.062733, 22980.36781, 1000]
    - [learner_rollouts, 5777.17601, 22921.26326, 1000]
    - [learner_rollouts, 5704.928027, 22594.56085, 1000]
    - [learner_rollouts, 5722.87658, 22691.83513, 1000]
    - [learner_rollouts, 5627.734074, 22241.25704, 1000]
    - [learner_rollouts, 5809.039134, 23095.75798, 1000]
    - [learner_rollouts, 5742.054421, 22790.77829, 1000]
    - [learner_rollouts, 5786.466214, 22985.63389, 1000]
    - [learner_rollouts, 5745.20765, 22840.6199, 1000]
    - [learner_rollouts, 5658.852745, 22391.80046, 1000]
    - [learner_rollouts, 5808.513342, 23114.62346, 1000]
    - [learner_rollouts, 5787.256013, 23024.64316, 1000]
    - [learner_rollouts, 5731.753869, 22693.97906, 1000]
    - [learner_rollouts, 5721.421898, 22746.46171, 1000]
    - [learner_rollouts, 5772.840001, 22955.46739, 1000]
    - [learner_rollouts, 5765.708655, 22964.36213, 1000]
    - [learner_rollouts, 5761.387507, 22931.65299, 1000]
    - [learner_rollouts, 5699.737099, 22570.68778, 1000]
    - [learner_rollouts, 5769.203463, 22960.60598, 1000]
    - [learner_rollouts, 5795.566859, 22997.86636, 1000]
    - [learner_rollouts, 5806.897639, 23081.77391, 1000]
    - [learner_rollouts, 5715.656926, 22633.78905, 1000]
wasserstein:
  w1: 0.4644265479
  w2: 0.5011033917
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does
  summary: does what the demos do (largest gap rootx_vel 0.43 spreads, limit 2.00; demos against demos 0.09; episodes 1000 steps, the demos' 1000)
  largest_gap: 0.4335418083
  largest_gap_state: rootx_vel
  mean_gap: 0.1635554055
  demos_against_demos_gap: 0.09300090719
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 1000
  length_ratio: 1
  min_length_ratio: 0.8
  episodes: 30
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootx_vel, 0.4335418083, 6.157819571, 5.614116047, 1.254936424]
    - [rooty, 0.2695399855, 0.07016454685, 0.1323234294, 0.2307391878]
    - [rootz, 0.2685039299, -0.05836133342, -0.04501186599, 0.05796464909]
    - [bfoot, 0.2596144297, -0.03216921188, 0.06391730256, 0.3791979213]
    - [ffoot_vel, 0.243642236, 0.2821544166, 0.1794095674, 5.791587315]
    - [ffoot, 0.1599240655, 0.2568957601, 0.2576777857, 0.2242094886]
    - [bfoot_vel, 0.155854489, -0.2020108527, 0.2368094717, 11.43463024]
    - [bshin, 0.1468906021, 0.01264109259, 0.0105965718, 0.3647507747]
    - [fthigh, 0.1442525685, 0.3823529238, 0.3526857799, 0.2438523161]
    - [bshin_vel, 0.1381642621, -0.06367544642, 0.02317880839, 9.650446251]
    - [bthigh, 0.1041572233, -0.008774197059, 0.01992778371, 0.3897478421]
    - [fthigh_vel, 0.09767020063, 0.05392363259, -0.04128689053, 6.965472603]
    - [fshin_vel, 0.09049356586, 0.4552161687, 0.4410839689, 15.52932278]
    - [fshin, 0.08721148533, 0.008325168696, 0.01586005539, 0.4861868879]
    - [rootz_vel, 0.07114888359, -0.06313912659, -0.07594477784, 0.609431229]
    - [rooty_vel, 0.05769190562, -0.06001050278, -0.08942864737, 1.70434734]
    - [bthigh_vel, 0.05214025172, -0.1919441455, -0.3143473805, 12.27557418]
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
wall_s: 7.436526994
evaluated_run:
  directory: runs/half_cheetah_s5000_seed1
  state: done
  completed_iterations: 75

# treward evaluate --reward runs/half_cheetah_s7000/reward.yaml --policy runs/half_cheetah_s7000/policy.bin --bag bags/half_cheetah_s7000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
ground_truth: true
reward_expression: 63.69*rootz - 1.911*bthigh + 68.06*rootx_vel + 2.011*rootz*bthigh - 117.5*rootz*rootx_vel - 0.744*bthigh*rootx_vel - 113.3*rootz*bthigh*rootx_vel - 4.001*rootz_vel - 0.9017*bthigh_vel - 58.08*rootz_vel*bthigh_vel + 1.155*ffoot_vel - 97.79*rootz_vel^2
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
  policy_file: runs/half_cheetah_s7000/policy.bin
  pooled:
    episodes: 30
    return_mean: 5301.147046
    return_std: 970.890412
    mean_x_velocity: 5.719687643
    mean_length: 1000
  std_of_seed_means: 251.7148386
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 5483.834352
        return_std: 42.83542465
        mean_x_velocity: 5.908546085
        mean_length: 1000
        returns: [5499.146647, 5475.119932, 5534.466879, 5392.51395, 5429.469448, 5544.703265, 5479.216719, 5486.876561, 5501.490849, 5495.339269]
        x_velocities: [5.923593248, 5.897891305, 5.958025288, 5.816699183, 5.854610309, 5.970952977, 5.904436438, 5.911502357, 5.92655411, 5.921195638]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 4945.210212
        return_std: 1622.858822
        mean_x_velocity: 5.350157794
        mean_length: 1000
        returns: [5575.40365, 5485.300111, 5431.538585, 5563.778382, 79.1436689, 5477.899411, 5533.568173, 5429.259063, 5439.421643, 5436.789438]
        x_velocities: [6.001227727, 5.911501193, 5.855851208, 5.990339762, 0.292250538, 5.90443549, 5.96019486, 5.855359543, 5.867185729, 5.863231887]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 5474.396574
        return_std: 47.93605229
        mean_x_velocity: 5.90035905
        mean_length: 1000
        returns: [5436.861804, 5550.181054, 5467.39786, 5392.884929, 5478.370813, 5490.263577, 5522.378124, 5511.670846, 5404.137373, 5489.819356]
        x_velocities: [5.863290397, 5.973983163, 5.893610203, 5.820657725, 5.903839244, 5.917854224, 5.949112625, 5.935817841, 5.830235009, 5.915190067]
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
  return_mean: 5261.08113
  return_std: 70.70335948
expert_reference: expert_demos
expert_return: 5261.08113
return_ratio: 1.007615529
learned_return_gap: 1049.185127
correlation:
  pearson: 0.9800892555
  pearson_without_learner: 0.9998043005
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 22642.14197, 1000]
    - [expert_policy_rollouts, 5516.444315, 21206.53068, 1000]
    - [expert_policy_rollouts, 5705.221824, 23879.73819, 1000]
    - [expert_policy_rollouts, 5535.580375, 21478.78232, 1000]
    - [expert_policy_rollouts, 5693.466849, 23590.56436, 1000]
    - [expert_policy_rollouts, 5525.734575, 21446.46941, 1000]
    - [expert_policy_rollouts, 5495.14379, 21285.83255, 1000]
    - [expert_policy_rollouts, 5663.237617, 23203.86737, 1000]
    - [expert_policy_rollouts, 5574.007402, 22371.52144, 1000]
    - [expert_policy_rollouts, 5575.568602, 22129.50156, 1000]
    - [expert_policy_rollouts, 5382.354018, 19883.66225, 1000]
    - [expert_policy_rollouts, 5637.947771, 22859.40429, 1000]
    - [expert_policy_rollouts, 5633.585168, 22848.11328, 1000]
    - [expert_policy_rollouts, 5714.946025, 23781.21295, 1000]
    - [expert_policy_rollouts, 5591.384995, 22393.03146, 1000]
    - [expert_policy_rollouts, 5620.163879, 22577.37394, 1000]
    - [expert_policy_rollouts, 5685.453349, 23643.08005, 1000]
    - [expert_policy_rollouts, 5700.89128, 23645.6101, 1000]
    - [expert_policy_rollouts, 5620.805973, 22723.04595, 1000]
    - [expert_policy_rollouts, 5675.758826, 23425.37427, 1000]
    - [expert_policy_rollouts, 5658.891706, 23117.46352, 1000]
    - [expert_policy_rollouts, 5682.468694, 23449.53776, 1000]
    - [expert_policy_rollouts, 5630.423941, 22658.92998, 1000]
    - [expert_policy_rollouts, 5615.643035, 22609.44041, 1000]
    - [expert_policy_rollouts, 5527.276105, 21634.4049, 1000]
    - [expert_policy_rollouts, 5542.543462, 21762.46207, 1000]
    - [expert_policy_rollouts, 5606.505707, 22623.73305, 1000]
    - [expert_policy_rollouts, 5593.955701, 22327.2236, 1000]
    - [expert_policy_rollouts, 5660.693622, 23033.34676, 1000]
    - [expert_policy_rollouts, 5607.383154, 22665.91075, 1000]
    - [expert_policy_rollouts, 5701.912259, 23592.4459, 1000]
    - [expert_policy_rollouts, 5587.315214, 22143.64717, 1000]
    - [expert_policy_rollouts, 5580.017276, 22225.34848, 1000]
    - [expert_policy_rollouts, 5577.410829, 22079.09374, 1000]
    - [expert_policy_rollouts, 5658.118261, 23262.59392, 1000]
    - [expert_policy_rollouts, 5626.344991, 22772.42053, 1000]
    - [expert_policy_rollouts, 5572.835391, 22134.91935, 1000]
    - [expert_policy_rollouts, 5649.156632, 23090.52433, 1000]
    - [expert_policy_rollouts, 5675.92379, 23392.5469, 1000]
    - [expert_policy_rollouts, 5651.796395, 22972.84072, 1000]
    - [expert_policy_rollouts, 5651.299773, 22991.78872, 1000]
    - [expert_policy_rollouts, 5563.935557, 21892.77016, 1000]
    - [expert_policy_rollouts, 5715.930951, 23917.83205, 1000]
    - [expert_policy_rollouts, 5585.651744, 22398.44363, 1000]
    - [expert_policy_rollouts, 5588.122432, 22203.91874, 1000]
    - [expert_policy_rollouts, 5644.324053, 22927.05699, 1000]
    - [expert_policy_rollouts, 5592.972003, 22221.36946, 1000]
    - [expert_policy_rollouts, 5644.175305, 22679.55573, 1000]
    - [expert_policy_rollouts, 5653.833459, 22931.15202, 1000]
    - [expert_policy_rollouts, 5665.017827, 23264.28248, 1000]
    - [non_expert_demos, 2298.515696, -13859.65974, 1000]
    - [non_expert_demos, 2134.093618, -14312.51466, 1000]
    - [non_expert_demos, 2204.69435, -13656.9776, 1000]
    - [non_expert_demos, 1964.718455, -16146.47908, 1000]
    - [non_expert_demos, 1934.955604, -16443.46596, 1000]
    - [non_expert_demos, 2036.801623, -14979.6976, 1000]
    - [non_expert_demos, 2285.13282, -13951.19355, 1000]
    - [non_expert_demos, 2339.582405, -12395.05868, 1000]
    - [non_expert_demos, 2202.743987, -14846.19211, 1000]
    - [non_expert_demos, 2316.231245, -13339.01243, 1000]
    - [non_expert_demos, 2271.991954, -13368.7936, 1000]
    - [non_expert_demos, 2347.338198, -11881.38168, 1000]
    - [non_expert_demos, 2208.615923, -14817.32747, 1000]
    - [non_expert_demos, 2022.093812, -15695.84411, 1000]
    - [non_expert_demos, 2182.608348, -14566.88221, 1000]
    - [non_expert_demos, 2075.502065, -16555.71705, 1000]
    - [non_expert_demos, 2474.741706, -11852.77587, 1000]
    - [non_expert_demos, 2196.729856, -14343.9587, 1000]
    - [non_expert_demos, 2308.673346, -12810.72149, 1000]
    - [non_expert_demos, 2042.810372, -15760.37064, 1000]
    - [learner_rollouts, 5475.599523, 18181.16046, 1000]
    - [learner_rollouts, 5483.077451, 18552.45149, 1000]
    - [learner_rollouts, 5497.339287, 18505.05917, 1000]
    - [learner_rollouts, 5479.507851, 18135.09207, 1000]
    - [learner_rollouts, 5356.28622, 16695.50757, 1000]
    - [learner_rollouts, 5456.698338, 17946.63555, 1000]
    - [learner_rollouts, 5449.641629, 17895.30439, 1000]
    - [learner_rollouts, 5496.474934, 18509.10234, 1000]
    - [learner_rollouts, 5438.558073, 17901.71092, 1000]
    - [learner_rollouts, 5517.808051, 19034.61304, 1000]
    - [learner_rollouts, 5519.868686, 18913.6834, 1000]
    - [learner_rollouts, 5427.735667, 17693.21297, 1000]
    - [learner_rollouts, 5460.912142, 17974.1542, 1000]
    - [learner_rollouts, 5550.611901, 19323.50906, 1000]
    - [learner_rollouts, 5527.445594, 18991.85534, 1000]
    - [learner_rollouts, 5537.304928, 19174.80199, 1000]
    - [learner_rollouts, 5461.197688, 18021.64854, 1000]
    - [learner_rollouts, 5525.213588, 18985.91396, 1000]
    - [learner_rollouts, 5463.882939, 18151.54756, 1000]
    - [learner_rollouts, 5556.866984, 19320.48414, 1000]
    - [learner_rollouts, 5440.289539, 17825.86875, 1000]
    - [learner_rollouts, 5572.340363, 19622.37636, 1000]
    - [learner_rollouts, 5522.255867, 18859.75668, 1000]
    - [learner_rollouts, 5501.10536, 18780.54769, 1000]
    - [learner_rollouts, 5372.756767, 16908.14579, 1000]
    - [learner_rollouts, 5565.875578, 19467.83546, 1000]
    - [learner_rollouts, 5441.422653, 17761.55387, 1000]
    - [learner_rollouts, 5409.422907, 17406.54407, 1000]
    - [learner_rollouts, 5491.467476, 18514.91828, 1000]
    - [learner_rollouts, 5441.110748, 17774.82217, 1000]
    - [learner_rollouts, 5457.172905, 18025.5202, 1000]
    - [learner_rollouts, 5523.457262, 19026.47323, 1000]
    - [learner_rollouts, 5499.899897, 18671.64053, 1000]
    - [learner_rollouts, 5493.562957, 18568.13273, 1000]
    - [learner_rollouts, 5440.051621, 17694.28417, 1000]
    - [learner_rollouts, 5502.06168, 18544.84417, 1000]
    - [learner_rollouts, 5502.737824, 18543.99108, 1000]
    - [learner_rollouts, 5516.23179, 18929.58547, 1000]
    - [learner_rollouts, 5545.202191, 19251.32096, 1000]
    - [learner_rollouts, 5524.072475, 18884.43298, 1000]
    - [learner_rollouts, 87.15372489, -10133.66883, 1000]
    - [learner_rollouts, 5507.949235, 18675.48008, 1000]
    - [learner_rollouts, 5508.118452, 18742.21714, 1000]
    - [learner_rollouts, 5601.484396, 19957.24795, 1000]
    - [learner_rollouts, 5456.787413, 17944.68342, 1000]
    - [learner_rollouts, 5458.568614, 18148.73515, 1000]
    - [learner_rollouts, 5449.280471, 17976.24901, 1000]
    - [learner_rollouts, 5493.101552, 18412.80474, 1000]
    - [learner_rollouts, 5517.74642, 18743.80111, 1000]
    - [learner_rollouts, 5576.837803, 19711.63018, 1000]
    - [learner_rollouts, 5381.194183, 17117.5251, 1000]
    - [learner_rollouts, 5491.579141, 18510.25635, 1000]
    - [learner_rollouts, 5502.659982, 18673.398, 1000]
    - [learner_rollouts, 5524.141478, 18811.19602, 1000]
    - [learner_rollouts, 5503.818944, 18707.83433, 1000]
    - [learner_rollouts, 5510.076783, 18745.65191, 1000]
    - [learner_rollouts, 5496.356475, 18591.90677, 1000]
    - [learner_rollouts, 5391.350153, 17111.96551, 1000]
    - [learner_rollouts, 5455.833396, 18041.02453, 1000]
    - [learner_rollouts, 5522.597744, 18909.85999, 1000]
    - [learner_rollouts, 5491.548806, 18364.6485, 1000]
    - [learner_rollouts, 5448.355017, 18099.56961, 1000]
    - [learner_rollouts, 5500.83361, 18631.1639, 1000]
    - [learner_rollouts, 5485.236713, 18467.55501, 1000]
    - [learner_rollouts, 5489.428358, 18431.44085, 1000]
    - [learner_rollouts, 5442.486893, 17893.16932, 1000]
    - [learner_rollouts, 5510.469154, 18860.351, 1000]
    - [learner_rollouts, 5445.291869, 17939.56247, 1000]
    - [learner_rollouts, 5557.112054, 19257.89314, 1000]
    - [learner_rollouts, 5440.727681, 17821.32844, 1000]
    - [learner_rollouts, 5469.270014, 18266.71342, 1000]
    - [learner_rollouts, 5540.845648, 19323.40775, 1000]
    - [learner_rollouts, 5522.019962, 18947.56548, 1000]
    - [learner_rollouts, 5476.070705, 18320.82806, 1000]
    - [learner_rollouts, 5536.806761, 19143.51499, 1000]
    - [learner_rollouts, 5436.862558, 17738.72149, 1000]
    - [learner_rollouts, 5467.671357, 18313.90011, 1000]
    - [learner_rollouts, 5503.286311, 18642.43091, 1000]
    - [learner_rollouts, 5537.518628, 19111.32978, 1000]
    - [learner_rollouts, 5490.007848, 18361.71475, 1000]
wasserstein:
  w1: 1.157276113
  w2: 1.181957552
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: largest gap fthigh 2.57 spreads (limit 2.00); next ffoot 2.10, rootz 1.30; demos against demos 0.02"
  largest_gap: 2.571805496
  largest_gap_state: fthigh
  mean_gap: 0.6777382435
  demos_against_demos_gap: 0.01515651437
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 1000
  length_ratio: 1
  min_length_ratio: 0.8
  episodes: 30
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [fthigh, 2.571805496, -0.2721479287, 0.3528201113, 0.2430075062]
    - [ffoot, 2.096377863, -0.2118761434, 0.2581058166, 0.2241876183]
    - [rootz, 1.298623014, -0.1041290526, -0.04287167702, 0.05103731579]
    - [rooty, 1.052780671, 0.03053125212, 0.1232807777, 0.1452784247]
    - [fthigh_vel, 0.7663519922, 0.4332566801, -0.03974265272, 6.973686642]
    - [fshin_vel, 0.6200688675, 0.0753103093, 0.4416358716, 15.58983202]
    - [fshin, 0.5055644562, 0.01324628562, 0.01636052834, 0.4879486852]
    - [rooty_vel, 0.4154303846, -0.0597114478, -0.09000391491, 1.706581317]
    - [rootx_vel, 0.4074001475, 5.780495914, 5.641756478, 1.223773067]
    - [bshin, 0.3926612894, 0.1461346003, 0.009235591363, 0.3642819236]
    - [bthigh_vel, 0.2704194307, 0.1815594003, -0.3157780303, 12.31431541]
    - [bshin_vel, 0.2408902627, -0.1866213275, 0.02486953999, 9.635836976]
    - [ffoot_vel, 0.2019604107, 0.1575273008, 0.1848506535, 5.814917693]
    - [bthigh, 0.1999430035, 0.08807081923, 0.01960180702, 0.3905715157]
    - [bfoot, 0.192330211, 0.04904295177, 0.06395489685, 0.3785329012]
    - [rootz_vel, 0.1584814557, -0.0741088321, -0.07641634528, 0.6099283854]
    - [bfoot_vel, 0.1304611836, 0.4026676006, 0.2381774691, 11.40985694]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: largest gap rootx_vel 2.52 spreads (limit 2.00); next rootz 0.92, rooty 0.85; demos against demos 0.02"
  largest_gap: 2.524843084
  largest_gap_state: rootx_vel
  mean_gap: 0.5327200755
  demos_against_demos_gap: 0.01515651437
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 1000
  length_ratio: 1
  min_length_ratio: 0.8
  episodes: 20
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootx_vel, 2.524843084, 2.551921513, 5.641756478, 1.223773067]
    - [rootz, 0.9166781993, -0.008353890807, -0.04287167702, 0.05103731579]
    - [rooty, 0.8506164114, 0.0910386014, 0.1232807777, 0.1452784247]
    - [ffoot, 0.7715671975, 0.08528863134, 0.2581058166, 0.2241876183]
    - [rootz_vel, 0.6690091031, -0.0321370119, -0.07641634528, 0.6099283854]
    - [fthigh, 0.6509026573, 0.1967606107, 0.3528201113, 0.2430075062]
    - [fshin_vel, 0.3883566112, 0.1838623984, 0.4416358716, 15.58983202]
    - [bthigh, 0.3482603972, 0.1545239741, 0.01960180702, 0.3905715157]
    - [fshin, 0.3458903514, -0.1335368443, 0.01636052834, 0.4879486852]
    - [ffoot_vel, 0.2853047291, -0.03379656144, 0.1848506535, 5.814917693]
    - [bthigh_vel, 0.2766066704, 0.03423996447, -0.3157780303, 12.31431541]
    - [fthigh_vel, 0.24484988, -0.03058521418, -0.03974265272, 6.973686642]
    - [bfoot, 0.2097232706, 0.1408893546, 0.06395489685, 0.3785329012]
    - [bshin, 0.1882236192, 0.03798380462, 0.009235591363, 0.3642819236]
    - [bshin_vel, 0.1496908445, -0.1207818926, 0.02486953999, 9.635836976]
    - [rooty_vel, 0.142444134, -0.04327868704, -0.09000391491, 1.706581317]
    - [bfoot_vel, 0.09327412281, 0.1474000214, 0.2381774691, 11.40985694]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
expert_policy_verdict:
  verdict: does
  summary: does what the demos do (largest gap rootx_vel 0.32 spreads, limit 2.00; demos against demos 0.02; episodes 1000 steps, the demos' 1000)
  largest_gap: 0.3197149669
  largest_gap_state: rootx_vel
  mean_gap: 0.07018995739
  demos_against_demos_gap: 0.01515651437
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 1000
  length_ratio: 1
  min_length_ratio: 0.8
  episodes: 30
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootx_vel, 0.3197149669, 6.032838939, 5.641756478, 1.223773067]
    - [ffoot, 0.0922921387, 0.278139162, 0.2581058166, 0.2241876183]
    - [rootz, 0.08776061333, -0.04459960992, -0.04287167702, 0.05103731579]
    - [bfoot_vel, 0.07005440325, 0.3567911849, 0.2381774691, 11.40985694]
    - [rooty, 0.06631643167, 0.1180417835, 0.1232807777, 0.1452784247]
    - [fshin_vel, 0.06198823361, 0.4550554619, 0.4416358716, 15.58983202]
    - [fthigh_vel, 0.06098891959, 0.01097976699, -0.03974265272, 6.973686642]
    - [ffoot_vel, 0.06061802436, 0.3923800019, 0.1848506535, 5.814917693]
    - [fshin, 0.06013123136, 0.01827346275, 0.01636052834, 0.4879486852]
    - [bfoot, 0.05459898582, 0.0713872682, 0.06395489685, 0.3785329012]
    - [rootz_vel, 0.04869763155, -0.08228951371, -0.07641634528, 0.6099283854]
    - [bthigh_vel, 0.04265153826, -0.3857933418, -0.3157780303, 12.31431541]
    - [bshin, 0.04257991266, 0.003581029598, 0.009235591363, 0.3642819236]
    - [fthigh, 0.0402344367, 0.3497749071, 0.3528201113, 0.2430075062]
    - [bthigh, 0.03533959991, 0.01829646036, 0.01960180702, 0.3905715157]
    - [bshin_vel, 0.03235273917, 0.05321166881, 0.02486953999, 9.635836976]
    - [rooty_vel, 0.01690946886, -0.1049977697, -0.09000391491, 1.706581317]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
wall_s: 5.985247669
evaluated_run:
  directory: runs/half_cheetah_s7000
  state: done
  completed_iterations: 75

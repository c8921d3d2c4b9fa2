# treward evaluate --reward runs/half_cheetah_s5000_L3/reward.yaml --policy runs/half_cheetah_s5000_L3/policy.bin --bag bags/half_cheetah_s5000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
ground_truth: true
reward_expression: -8.04*rootz - 11.95*bthigh + 65.32*rootx_vel + 99.01*rootz*bthigh - 205.7*rootz*rootx_vel - 39.77*bthigh*rootx_vel + 295.1*rootz*bthigh*rootx_vel - 0.919*bthigh_vel + 0.1483*bfoot_vel + 25.13*bthigh_vel*bfoot_vel + 0.2097*fshin_vel + 18.9*fshin_vel^2 + 78.76*rootx_vel^2 + 102.1*fthigh*rootx_vel^2 - 182.7*bthigh*fshin*rootx_vel - 236.7*rootx_vel*bthigh_vel*fshin_vel + 178.6*bshin*fshin*rootx_vel + 198*rootx_vel*bshin_vel*fshin_vel + 103.4*rootx_vel*bthigh_vel^2 - 60.82*bthigh*bthigh_vel*bfoot_vel
reward_parameters: 20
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
  policy_file: runs/half_cheetah_s5000_L3/policy.bin
  pooled:
    episodes: 30
    return_mean: 5034.544118
    return_std: 128.0357905
    mean_x_velocity: 5.467139411
    mean_length: 1000
  std_of_seed_means: 24.89053321
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 5000.961849
        return_std: 103.8621123
        mean_x_velocity: 5.433255978
        mean_length: 1000
        returns: [5116.541311, 4834.415371, 4876.90601, 5099.966375, 5064.710758, 4949.623729, 4929.919165, 5008.012944, 4960.722428, 5168.800394]
        x_velocities: [5.549185967, 5.268049301, 5.309785458, 5.535330531, 5.496159304, 5.378930905, 5.359640318, 5.441057314, 5.393541331, 5.600879355]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 5042.198441
        return_std: 161.6922397
        mean_x_velocity: 5.474529542
        mean_length: 1000
        returns: [4948.565016, 5251.282405, 5291.471866, 4799.936984, 5043.958632, 5178.28175, 4990.702223, 4870.612824, 4887.894503, 5159.278209]
        x_velocities: [5.378529036, 5.684169746, 5.72635841, 5.231812027, 5.480262871, 5.609443357, 5.423016317, 5.298178264, 5.321126195, 5.592399195]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 5060.472065
        return_std: 101.9272105
        mean_x_velocity: 5.493632712
        mean_length: 1000
        returns: [5091.368889, 4935.087363, 5039.904052, 4924.446557, 5040.75872, 5189.65821, 5116.089854, 4916.933328, 5151.015437, 5199.458242]
        x_velocities: [5.526277664, 5.368295259, 5.472000902, 5.353320728, 5.472105713, 5.625071822, 5.550231177, 5.350807242, 5.583740425, 5.634476186]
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
return_ratio: 0.9618636483
learned_return_gap: 12450.31967
correlation:
  pearson: 0.9784822606
  pearson_without_learner: 0.9963310532
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 103995.4363, 1000]
    - [expert_policy_rollouts, 5516.444315, 100972.3369, 1000]
    - [expert_policy_rollouts, 5705.221824, 107289.7533, 1000]
    - [expert_policy_rollouts, 5535.580375, 102167.6309, 1000]
    - [expert_policy_rollouts, 5693.466849, 106062.2111, 1000]
    - [expert_policy_rollouts, 5525.734575, 102324.9404, 1000]
    - [expert_policy_rollouts, 5495.14379, 100225.8288, 1000]
    - [expert_policy_rollouts, 5663.237617, 106056.5434, 1000]
    - [expert_policy_rollouts, 5574.007402, 102099.4439, 1000]
    - [expert_policy_rollouts, 5575.568602, 102754.4108, 1000]
    - [expert_policy_rollouts, 5382.354018, 96364.97256, 1000]
    - [expert_policy_rollouts, 5637.947771, 104763.7372, 1000]
    - [expert_policy_rollouts, 5633.585168, 104410.2148, 1000]
    - [expert_policy_rollouts, 5714.946025, 106943.9173, 1000]
    - [expert_policy_rollouts, 5591.384995, 104702.8131, 1000]
    - [expert_policy_rollouts, 5620.163879, 104385.9237, 1000]
    - [expert_policy_rollouts, 5685.453349, 106409.0567, 1000]
    - [expert_policy_rollouts, 5700.89128, 106781.8169, 1000]
    - [expert_policy_rollouts, 5620.805973, 104682.8352, 1000]
    - [expert_policy_rollouts, 5675.758826, 106105.7463, 1000]
    - [expert_policy_rollouts, 5658.891706, 105906.8384, 1000]
    - [expert_policy_rollouts, 5682.468694, 106199.3673, 1000]
    - [expert_policy_rollouts, 5630.423941, 104970.1899, 1000]
    - [expert_policy_rollouts, 5615.643035, 103900.9684, 1000]
    - [expert_policy_rollouts, 5527.276105, 101427.1224, 1000]
    - [expert_policy_rollouts, 5542.543462, 101844.5746, 1000]
    - [expert_policy_rollouts, 5606.505707, 103553.0884, 1000]
    - [expert_policy_rollouts, 5593.955701, 103970.1161, 1000]
    - [expert_policy_rollouts, 5660.693622, 105598.4975, 1000]
    - [expert_policy_rollouts, 5607.383154, 104081.3222, 1000]
    - [expert_policy_rollouts, 5701.912259, 107004.3559, 1000]
    - [expert_policy_rollouts, 5587.315214, 103304.1236, 1000]
    - [expert_policy_rollouts, 5580.017276, 103055.7356, 1000]
    - [expert_policy_rollouts, 5577.410829, 102291.2255, 1000]
    - [expert_policy_rollouts, 5658.118261, 104779.5729, 1000]
    - [expert_policy_rollouts, 5626.344991, 104412.6464, 1000]
    - [expert_policy_rollouts, 5572.835391, 102529.9532, 1000]
    - [expert_policy_rollouts, 5649.156632, 104757.4738, 1000]
    - [expert_policy_rollouts, 5675.92379, 105909.042, 1000]
    - [expert_policy_rollouts, 5651.796395, 106184.0891, 1000]
    - [expert_policy_rollouts, 5651.299773, 105758.9271, 1000]
    - [expert_policy_rollouts, 5563.935557, 103101.8191, 1000]
    - [expert_policy_rollouts, 5715.930951, 107257.4482, 1000]
    - [expert_policy_rollouts, 5585.651744, 103368.3079, 1000]
    - [expert_policy_rollouts, 5588.122432, 102552.1663, 1000]
    - [expert_policy_rollouts, 5644.324053, 105313.4308, 1000]
    - [expert_policy_rollouts, 5592.972003, 103667.4319, 1000]
    - [expert_policy_rollouts, 5644.175305, 105247.1957, 1000]
    - [expert_policy_rollouts, 5653.833459, 105153.1118, 1000]
    - [expert_policy_rollouts, 5665.017827, 105776.6181, 1000]
    - [non_expert_demos, 2102.425891, 5045.804733, 1000]
    - [non_expert_demos, 2090.370138, 5094.627792, 1000]
    - [non_expert_demos, -182.9264841, -27619.67223, 1000]
    - [non_expert_demos, 2224.214108, 6422.187406, 1000]
    - [non_expert_demos, 2200.86573, 6257.980904, 1000]
    - [non_expert_demos, 2060.114127, 5027.246648, 1000]
    - [non_expert_demos, 2273.89154, 7026.097272, 1000]
    - [non_expert_demos, 2238.43965, 7195.695748, 1000]
    - [non_expert_demos, 2178.587202, 5850.130983, 1000]
    - [non_expert_demos, 2120.604026, 4784.433577, 1000]
    - [non_expert_demos, 2341.436046, 7865.872936, 1000]
    - [non_expert_demos, 2090.390307, 5460.923549, 1000]
    - [non_expert_demos, 2096.61081, 5003.443661, 1000]
    - [non_expert_demos, 2210.783348, 6966.853653, 1000]
    - [non_expert_demos, 2281.524217, 7537.90312, 1000]
    - [non_expert_demos, 1980.571575, 4253.67921, 1000]
    - [non_expert_demos, 2370.69852, 8153.837126, 1000]
    - [non_expert_demos, 2346.330301, 8234.004094, 1000]
    - [non_expert_demos, 2102.099044, 5754.235511, 1000]
    - [non_expert_demos, 2160.00704, 6082.827841, 1000]
    - [learner_rollouts, 5014.664952, 74620.54605, 1000]
    - [learner_rollouts, 4982.571509, 74625.06362, 1000]
    - [learner_rollouts, 5119.988378, 78357.69464, 1000]
    - [learner_rollouts, 4897.534311, 72777.80848, 1000]
    - [learner_rollouts, 5010.360406, 75912.39117, 1000]
    - [learner_rollouts, 4927.127262, 74050.32583, 1000]
    - [learner_rollouts, 5057.387149, 76792.23311, 1000]
    - [learner_rollouts, 5065.38949, 76354.83571, 1000]
    - [learner_rollouts, 5083.397269, 76946.69957, 1000]
    - [learner_rollouts, 5099.094906, 76520.2485, 1000]
    - [learner_rollouts, 5103.401808, 76944.22069, 1000]
    - [learner_rollouts, 4901.998895, 72944.44857, 1000]
    - [learner_rollouts, 5227.315286, 79936.73951, 1000]
    - [learner_rollouts, 5044.646711, 75796.81913, 1000]
    - [learner_rollouts, 5097.651826, 77000.02459, 1000]
    - [learner_rollouts, 4900.555343, 72789.18545, 1000]
    - [learner_rollouts, 4922.080902, 73609.34379, 1000]
    - [learner_rollouts, 5201.446688, 80419.748, 1000]
    - [learner_rollouts, 5069.4437, 77026.29184, 1000]
    - [learner_rollouts, 5252.71525, 81566.32283, 1000]
    - [learner_rollouts, 4988.187559, 74373.19064, 1000]
    - [learner_rollouts, 4852.516487, 71401.83343, 1000]
    - [learner_rollouts, 4922.674769, 73146.63807, 1000]
    - [learner_rollouts, 4974.335542, 74122.20455, 1000]
    - [learner_rollouts, 5065.011988, 76946.41966, 1000]
    - [learner_rollouts, 5153.083338, 78939.25553, 1000]
    - [learner_rollouts, 5108.022821, 77690.45627, 1000]
    - [learner_rollouts, 5123.719426, 77145.77516, 1000]
    - [learner_rollouts, 5058.641033, 76538.75876, 1000]
    - [learner_rollouts, 4918.863768, 73688.3762, 1000]
    - [learner_rollouts, 5066.391066, 76992.14157, 1000]
    - [learner_rollouts, 5047.628433, 75955.50176, 1000]
    - [learner_rollouts, 5038.166632, 75817.21927, 1000]
    - [learner_rollouts, 5019.231708, 75104.22283, 1000]
    - [learner_rollouts, 5115.484267, 78190.28097, 1000]
    - [learner_rollouts, 4824.008213, 70606.90861, 1000]
    - [learner_rollouts, 5100.5641, 76335.66893, 1000]
    - [learner_rollouts, 5098.311604, 76705.06695, 1000]
    - [learner_rollouts, 4981.546535, 74183.56478, 1000]
    - [learner_rollouts, 5119.604838, 78204.8466, 1000]
    - [learner_rollouts, 5096.309224, 77594.25264, 1000]
    - [learner_rollouts, 4939.636658, 73467.44399, 1000]
    - [learner_rollouts, 5132.989411, 78354.49236, 1000]
    - [learner_rollouts, 5201.91595, 80339.40848, 1000]
    - [learner_rollouts, 5170.985467, 79558.2456, 1000]
    - [learner_rollouts, 5105.448208, 77458.61658, 1000]
    - [learner_rollouts, 4910.169071, 72108.63381, 1000]
    - [learner_rollouts, 5095.243399, 77278.07528, 1000]
    - [learner_rollouts, 5050.344932, 76558.48362, 1000]
    - [learner_rollouts, 5077.085959, 77364.64391, 1000]
    - [learner_rollouts, 4955.676121, 73967.25977, 1000]
    - [learner_rollouts, 5193.017908, 78802.38912, 1000]
    - [learner_rollouts, 5166.357816, 79206.3556, 1000]
    - [learner_rollouts, 5172.119373, 79729.88699, 1000]
    - [learner_rollouts, 5040.025159, 75971.16842, 1000]
    - [learner_rollouts, 4951.008296, 74024.98013, 1000]
    - [learner_rollouts, 5078.88612, 76346.95575, 1000]
    - [learner_rollouts, 5070.830109, 77230.81921, 1000]
    - [learner_rollouts, 5154.745349, 78951.56717, 1000]
    - [learner_rollouts, 5125.394014, 78553.87456, 1000]
    - [learner_rollouts, 5150.643396, 78080.8712, 1000]
    - [learner_rollouts, 4877.153514, 71335.88193, 1000]
    - [learner_rollouts, 5090.834409, 77250.13441, 1000]
    - [learner_rollouts, 5187.432711, 80636.18789, 1000]
    - [learner_rollouts, 5025.240366, 75506.27585, 1000]
    - [learner_rollouts, 5099.551295, 77062.38484, 1000]
    - [learner_rollouts, 5001.13598, 75765.63149, 1000]
    - [learner_rollouts, 4953.48812, 74319.09919, 1000]
    - [learner_rollouts, 4949.261474, 73185.69239, 1000]
    - [learner_rollouts, 4873.045915, 71529.35509, 1000]
    - [learner_rollouts, 4984.637287, 75016.23977, 1000]
    - [learner_rollouts, 5044.550121, 76562.47483, 1000]
    - [learner_rollouts, 4947.208863, 73565.84471, 1000]
    - [learner_rollouts, 5042.270429, 76058.82773, 1000]
    - [learner_rollouts, 5093.747605, 77450.26365, 1000]
    - [learner_rollouts, 5171.055318, 79229.49291, 1000]
    - [learner_rollouts, 4820.913246, 70597.43055, 1000]
    - [learner_rollouts, 5010.393269, 75965.48135, 1000]
    - [learner_rollouts, 5105.203744, 77525.4203, 1000]
    - [learner_rollouts, 4941.572441, 74436.55539, 1000]
wasserstein:
  w1: 0.5970047182
  w2: 0.6290504481
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does
  summary: does what the demos do (its base covers 0.97 x the demos' distance per episode (rootx_vel 5.45, the demos' 5.61); episodes 1000 steps, the demos' 1000; largest gap ffoot 0.51 spreads)
  largest_gap: 0.51221777
  largest_gap_state: ffoot
  mean_gap: 0.2684131797
  demos_against_demos_gap: 0.09300090719
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 1000
  length_ratio: 1
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 5.614116047
  speed: 5.450194986
  progress_ratio: 0.9708019822
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [ffoot, 0.51221777, 0.1457929467, 0.2576777857, 0.2242094886]
    - [rooty, 0.4446313193, 0.02974620306, 0.1323234294, 0.2307391878]
    - [ffoot_vel, 0.4245917982, 0.04200141941, 0.1794095674, 5.791587315]
    - [bthigh, 0.4066423797, 0.1783587331, 0.01992778371, 0.3897478421]
    - [bshin_vel, 0.3756879315, -0.2422677306, 0.02317880839, 9.650446251]
    - [bthigh_vel, 0.3504031238, -0.003861591075, -0.3143473805, 12.27557418]
    - [bshin, 0.3080694386, 0.05944129133, 0.0105965718, 0.3647507747]
    - [fthigh_vel, 0.2823905161, -0.04084792861, -0.04128689053, 6.965472603]
    - [bfoot, 0.2749136515, 0.1332544827, 0.06391730256, 0.3791979213]
    - [fthigh, 0.2394179007, 0.3138986381, 0.3526857799, 0.2438523161]
    - [rootz_vel, 0.2184105197, -0.06795913488, -0.07594477784, 0.609431229]
    - [rootx_vel, 0.2137258453, 5.450194986, 5.614116047, 1.254936424]
    - [rootz, 0.1726619786, -0.04586786543, -0.04501186599, 0.05796464909]
    - [bfoot_vel, 0.1401679264, 0.8814569148, 0.2368094717, 11.43463024]
    - [fshin, 0.09969856277, 0.01219093912, 0.01586005539, 0.4861868879]
    - [rooty_vel, 0.05897447701, -0.04780953979, -0.08942864737, 1.70434734]
    - [fshin_vel, 0.04041891664, 0.3887558025, 0.4410839689, 15.52932278]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.43 x the demos' distance per episode (rootx_vel 2.42, the demos' 5.61), below 0.80; largest gap rootx_vel 2.54 spreads, beyond 2.00: it moves otherwise than the demos; next rooty 1.07, rootz 1.05; demos against demos 0.09"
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
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 5.614116047
  speed: 2.424859668
  progress_ratio: 0.4319218997
  min_progress_ratio: 0.8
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
  summary: does what the demos do (its base covers 1.07 x the demos' distance per episode (rootx_vel 6.03, the demos' 5.61); episodes 1000 steps, the demos' 1000; largest gap rootx_vel 0.33 spreads)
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
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 5.614116047
  speed: 6.032838939
  progress_ratio: 1.07458394
  min_progress_ratio: 0.8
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
wall_s: 5.84206913
evaluated_run:
  directory: runs/half_cheetah_s5000_L3
  state: done
  completed_iterations: 75

# treward evaluate --reward runs/ant_s5000_gain/reward.yaml --policy runs/ant_s5000_gain/policy.bin --bag bags/ant_s5000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant_gain
task_file: ant_gain.yaml
ground_truth: true
reward_expression: 94.82*torso_qw - 5.459*ankle_3_vel + 0.3411*ankle_4_vel - 12.07*torso_qw*ankle_3_vel + 0.4888*torso_qw*ankle_4_vel - 257.7*ankle_3_vel*ankle_4_vel - 416.6*torso_qw*ankle_3_vel*ankle_4_vel + 63.24*torso_z + 22.14*hip_1 + 0.05003*torso_vz + 34.15*torso_z*hip_1 - 0.09035*torso_z*torso_vz - 8.081*hip_1*torso_vz - 25.08*torso_z*hip_1*torso_vz - 20.63*ankle_4 - 0.9438*hip_1_vel + 23.58*torso_qw*ankle_4 - 1.917*torso_qw*hip_1_vel - 34.44*ankle_4*hip_1_vel - 60.99*torso_qw*ankle_4*hip_1_vel + 448.6*torso_qw^2*torso_vx + 287.6*torso_qw*torso_vx + 317.7*ankle_4*torso_vx - 589.2*torso_qw*torso_qz*torso_vx + 217.9*hip_1*torso_vx + 139.8*torso_vx - 249.6*torso_qz*torso_vx - 617.5*torso_z*torso_qz*torso_vx
reward_parameters: 28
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
  policy_file: runs/ant_s5000_gain/policy.bin
  pooled:
    episodes: 30
    return_mean: 1368.276676
    return_std: 727.3833366
    mean_x_velocity: 1.88415508
    mean_length: 787.1666667
  std_of_seed_means: 203.7222963
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1571.18909
        return_std: 614.0065432
        mean_x_velocity: 2.07668411
        mean_length: 824.3
        returns: [2260.624385, 1009.282522, 1280.390043, 1898.443302, 2140.891184, 2265.129899, 800.2160191, 1564.374383, 479.5834277, 2012.955734]
        x_velocities: [2.514000376, 0.5555720006, 2.315657596, 2.066057472, 2.346353119, 2.512962379, 2.624566997, 1.652441439, 1.933503679, 2.245726045]
        lengths: [1000, 1000, 609, 1000, 1000, 1000, 348, 1000, 286, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1089.693184
        return_std: 749.847566
        mean_x_velocity: 1.640372286
        mean_length: 705.3
        returns: [928.4765464, 944.5918947, 2091.922707, 509.9946899, 16.65061662, 235.6709243, 2105.161071, 1017.871388, 836.9930069, 2209.598994]
        x_velocities: [2.461985473, 0.8513252299, 2.308743222, 0.1983215325, 0.5888643136, 2.36971985, 2.343678473, 2.391159315, 0.4372510227, 2.452674426]
        lengths: [421, 1000, 1000, 1000, 40, 111, 1000, 481, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1443.947755
        return_std: 723.5162927
        mean_x_velocity: 1.935408844
        mean_length: 831.9
        returns: [1404.690409, 1962.270615, 452.866583, 2030.251454, 2060.144632, 2243.912119, 752.3874974, 370.5959533, 2270.714659, 891.6436301]
        x_velocities: [2.242827783, 2.203246881, 0.243382349, 2.248120702, 2.269576381, 2.450524534, 0.4709430998, 2.564702519, 2.490490421, 2.170273771]
        lengths: [697, 1000, 1000, 1000, 1000, 1000, 1000, 166, 1000, 456]
expert_demos:
  episodes: 150
  return_mean: 4024.780958
  return_std: 938.4406496
expert_reference: expert_demos
expert_return: 4024.780958
return_ratio: 0.3399630168
learned_return_gap: 212508.7946
correlation:
  pearson: 0.9744537083
  pearson_without_learner: 0.9962178455
  trajectories: 150
  mix:
    expert_demos: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_demos, 4572.602614, 447633.8558, 1000]
    - [expert_demos, 4309.522961, 427983.6515, 1000]
    - [expert_demos, 4495.816252, 441791.5696, 1000]
    - [expert_demos, 4231.567406, 419501.8427, 1000]
    - [expert_demos, 4498.52047, 437674.5715, 1000]
    - [expert_demos, 4680.714208, 452355.7882, 1000]
    - [expert_demos, 4315.055228, 426000.1585, 1000]
    - [expert_demos, 4562.194477, 447053.6559, 1000]
    - [expert_demos, 4165.934218, 416514.2937, 1000]
    - [expert_demos, 4479.865775, 438209.8086, 1000]
    - [expert_demos, 4171.744569, 414185.2202, 953]
    - [expert_demos, 4512.522839, 441196.6134, 1000]
    - [expert_demos, 4318.308848, 428198.7603, 1000]
    - [expert_demos, 3091.241069, 304734.7006, 731]
    - [expert_demos, 4750.362472, 459564.3042, 1000]
    - [expert_demos, 4465.522738, 438368.8868, 1000]
    - [expert_demos, 4230.578983, 418174.6948, 1000]
    - [expert_demos, 2927.764082, 284524.4557, 661]
    - [expert_demos, 4335.915617, 430694.8813, 1000]
    - [expert_demos, 4444.769421, 437526.3264, 1000]
    - [expert_demos, 4438.921535, 435930.8715, 1000]
    - [expert_demos, 4436.274963, 436714.5226, 1000]
    - [expert_demos, 4599.797502, 444549.9228, 1000]
    - [expert_demos, 3836.590525, 375933.665, 870]
    - [expert_demos, 4416.230915, 433314.1541, 1000]
    - [expert_demos, 4289.198504, 426139.3876, 1000]
    - [expert_demos, 4495.570913, 437776.8723, 1000]
    - [expert_demos, 4581.199186, 440653.708, 1000]
    - [expert_demos, 4414.042199, 429770.4188, 1000]
    - [expert_demos, 4623.898202, 447985.8185, 1000]
    - [expert_demos, 4428.850991, 432436.1659, 1000]
    - [expert_demos, 2849.540577, 281332.2228, 635]
    - [expert_demos, 4449.183938, 435022.6358, 1000]
    - [expert_demos, 4383.182232, 431705.7196, 1000]
    - [expert_demos, 3067.070684, 288908.2166, 1000]
    - [expert_demos, 4297.714092, 424316.7338, 1000]
    - [expert_demos, 4468.094576, 441216.7094, 1000]
    - [expert_demos, 4311.96741, 426766.6803, 1000]
    - [expert_demos, 4511.989851, 441799.4798, 1000]
    - [expert_demos, 4462.573921, 439343.6042, 1000]
    - [expert_demos, 4485.669201, 442798.5741, 1000]
    - [expert_demos, 4423.334078, 430455.352, 1000]
    - [expert_demos, 4243.187046, 419669.7086, 1000]
    - [expert_demos, 1151.41818, 113359.6056, 258]
    - [expert_demos, 4350.56482, 429596.5238, 1000]
    - [expert_demos, 4362.582702, 429155.2827, 1000]
    - [expert_demos, 1926.506595, 176676.2432, 1000]
    - [expert_demos, 4215.758058, 416828.5345, 1000]
    - [expert_demos, 4162.028394, 413878.6986, 1000]
    - [expert_demos, 4440.892314, 435084.8587, 1000]
    - [non_expert_demos, 718.6492451, 46054.39292, 1000]
    - [non_expert_demos, 800.6878742, 104679.4949, 1000]
    - [non_expert_demos, 834.2542059, 106937.4983, 1000]
    - [non_expert_demos, 274.3523682, 2927.599669, 1000]
    - [non_expert_demos, 789.13196, 87983.20588, 1000]
    - [non_expert_demos, 776.0291756, 81734.68726, 1000]
    - [non_expert_demos, 775.7489393, 93574.2874, 1000]
    - [non_expert_demos, 851.5053553, 104221.5882, 1000]
    - [non_expert_demos, 850.4903572, 105732.6094, 1000]
    - [non_expert_demos, 852.714052, 106444.7686, 1000]
    - [non_expert_demos, 338.3787263, 103360.9578, 1000]
    - [non_expert_demos, 855.995901, 105432.1025, 1000]
    - [non_expert_demos, 800.8109008, 93058.11588, 1000]
    - [non_expert_demos, 756.5805434, 82703.25386, 1000]
    - [non_expert_demos, 835.2959322, 103881.2425, 1000]
    - [non_expert_demos, 841.4853354, 104633.5759, 1000]
    - [non_expert_demos, 843.0533895, 105684.7244, 1000]
    - [non_expert_demos, 408.6137453, 106504.8119, 1000]
    - [non_expert_demos, 460.45838, 107141.5357, 1000]
    - [non_expert_demos, 841.4471769, 104029.7438, 1000]
    - [learner_rollouts, 1718.04967, 253274.3053, 1000]
    - [learner_rollouts, 381.8686333, 54318.46608, 204]
    - [learner_rollouts, 658.5243654, 44484.80957, 1000]
    - [learner_rollouts, 2204.1144, 292049.6296, 1000]
    - [learner_rollouts, 1322.310416, 177355.2915, 1000]
    - [learner_rollouts, 2109.558913, 283621.3416, 1000]
    - [learner_rollouts, 1435.181423, 205261.415, 1000]
    - [learner_rollouts, 2059.279228, 282247.9242, 1000]
    - [learner_rollouts, 1211.633953, 156009.0688, 1000]
    - [learner_rollouts, 2088.894927, 286290.3256, 1000]
    - [learner_rollouts, 1286.72411, 184539.849, 1000]
    - [learner_rollouts, 1887.124646, 251277.2603, 858]
    - [learner_rollouts, 323.3614799, 32194.18636, 1000]
    - [learner_rollouts, 2333.302781, 304760.2475, 1000]
    - [learner_rollouts, 478.0801401, 98594.52765, 1000]
    - [learner_rollouts, 2268.308518, 299511.5356, 1000]
    - [learner_rollouts, 716.1891991, 175100.9131, 1000]
    - [learner_rollouts, 209.1456229, 105035.5981, 1000]
    - [learner_rollouts, 1998.296057, 272419.7058, 1000]
    - [learner_rollouts, 1912.740192, 264208.4348, 1000]
    - [learner_rollouts, 536.40981, 39647.56369, 1000]
    - [learner_rollouts, 2045.987495, 278061.7366, 1000]
    - [learner_rollouts, 984.7583026, 130053.0984, 432]
    - [learner_rollouts, 2222.96597, 295223.945, 1000]
    - [learner_rollouts, 2029.637684, 275952.8715, 1000]
    - [learner_rollouts, 1164.481521, 104164.7755, 1000]
    - [learner_rollouts, 1939.27465, 257665.7352, 932]
    - [learner_rollouts, 1973.83875, 264573.282, 924]
    - [learner_rollouts, 348.5182849, 49127.63192, 174]
    - [learner_rollouts, 1418.539394, 195857.6707, 1000]
    - [learner_rollouts, 2273.997783, 300328.3983, 1000]
    - [learner_rollouts, 649.0925319, 42382.21396, 1000]
    - [learner_rollouts, 2102.378275, 285511.6453, 1000]
    - [learner_rollouts, -572.5541399, 40022.71671, 1000]
    - [learner_rollouts, 1015.061282, 105398.6972, 1000]
    - [learner_rollouts, 2108.318102, 280848.2285, 1000]
    - [learner_rollouts, 43.24001863, 8474.115598, 44]
    - [learner_rollouts, 1942.153851, 263585.14, 1000]
    - [learner_rollouts, 1216.366148, 150285.2504, 1000]
    - [learner_rollouts, 1995.381811, 272357.7708, 1000]
    - [learner_rollouts, 833.8965899, 70545.34259, 1000]
    - [learner_rollouts, 524.2563828, 28812.56591, 1000]
    - [learner_rollouts, 2129.628365, 285278.249, 1000]
    - [learner_rollouts, 1972.002541, 275176.4667, 1000]
    - [learner_rollouts, 1893.052313, 254631.8347, 1000]
    - [learner_rollouts, 886.4089297, 122002.7872, 436]
    - [learner_rollouts, 2221.680385, 293079.0088, 1000]
    - [learner_rollouts, 224.3319498, 33494.99287, 127]
    - [learner_rollouts, 2224.93174, 294494.1663, 1000]
    - [learner_rollouts, 191.1005412, 21986.21951, 1000]
    - [learner_rollouts, 153.7649174, 25241.90435, 106]
    - [learner_rollouts, 1589.21733, 210774.483, 744]
    - [learner_rollouts, 1993.062889, 272985.5221, 1000]
    - [learner_rollouts, 2137.846303, 287478.3633, 1000]
    - [learner_rollouts, 2109.879966, 282259.5911, 1000]
    - [learner_rollouts, 1913.638507, 251975.7888, 1000]
    - [learner_rollouts, 533.2675083, 73170.46818, 263]
    - [learner_rollouts, -179.6009274, 77957.22576, 1000]
    - [learner_rollouts, 1753.59309, 234619.7715, 861]
    - [learner_rollouts, 702.2183415, 84102.00138, 1000]
    - [learner_rollouts, 759.9699485, 88095.60529, 1000]
    - [learner_rollouts, 970.3868522, 109684.0624, 1000]
    - [learner_rollouts, 2157.712947, 287350.9067, 1000]
    - [learner_rollouts, 2052.225724, 285257.208, 1000]
    - [learner_rollouts, 2381.972248, 309953.7845, 1000]
    - [learner_rollouts, 1987.404205, 273412.3918, 1000]
    - [learner_rollouts, 477.4860397, 22884.77493, 1000]
    - [learner_rollouts, 122.6170681, 17663.10081, 66]
    - [learner_rollouts, -313.7166124, 44501.70856, 1000]
    - [learner_rollouts, 2193.360589, 294061.9886, 1000]
    - [learner_rollouts, 1170.378538, 132132.8524, 1000]
    - [learner_rollouts, 66.20035118, 78830.53382, 1000]
    - [learner_rollouts, 1039.692127, 128629.7827, 1000]
    - [learner_rollouts, -259.2253334, 34644.56565, 1000]
    - [learner_rollouts, 1570.3604, 204009.3516, 649]
    - [learner_rollouts, 478.4854327, 64419.8291, 1000]
    - [learner_rollouts, 2317.17729, 303259.6024, 1000]
    - [learner_rollouts, 751.2529867, 81628.69236, 1000]
    - [learner_rollouts, 2000.884864, 277124.9004, 1000]
    - [learner_rollouts, 1357.796199, 191296.0065, 767]
wasserstein:
  w1: 1.074118327
  w2: 1.101202855
  states_per_set: 1000
  expert_states_available: 141809
  learner_states_available: 23615
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.35 x the demos' distance per episode (torso_vx+torso_vy 1.84, the demos' 4.36), below 0.80; largest gap ankle_2 4.99 spreads, beyond 2.00: it moves otherwise than the demos; next ankle_3 4.51, ankle_3_vel 1.99; demos against demos 0.25"
  largest_gap: 4.98528457
  largest_gap_state: ankle_2
  mean_gap: 1.024136234
  demos_against_demos_gap: 0.2502816266
  gap_limit: 2
  episode_length: 787.1666667
  demo_episode_length: 945.3933333
  length_ratio: 0.8326340359
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: torso_vx+torso_vy
  demo_speed: 4.364851796
  speed: 1.836643623
  progress_ratio: 0.3503559945
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [ankle_2, 4.98528457, -1.124375775, -0.5436556633, 0.1165197722]
    - [ankle_3, 4.514727808, -1.092547309, -0.5477775004, 0.120744481]
    - [ankle_3_vel, 1.988395586, -0.01281489271, -0.02092848612, 0.5999278266]
    - [torso_vx, 1.842959109, 1.832760007, 4.361261825, 1.371979338]
    - [ankle_4, 1.413079889, 0.8081934415, 0.6029432449, 0.1459700233]
    - [ankle_1, 1.306538004, 0.8135389922, 0.591682138, 0.1735786946]
    - [hip_3, 1.122770064, 0.02652871145, 0.3412804181, 0.2803640517]
    - [torso_qx, 0.9847351509, -0.03444859114, -0.01194339343, 0.1311486915]
    - [torso_qw, 0.8753898834, 0.7443329058, 0.9009639679, 0.1791953431]
    - [torso_z, 0.8620368485, 0.6145843362, 0.5624777662, 0.1162872199]
    - [torso_qz, 0.8412886517, -0.293869542, -0.3232801768, 0.1177105791]
    - [ankle_1_vel, 0.7648443744, 0.05404648455, 0.0393410722, 2.359641435]
    - [torso_qy, 0.7470085332, 0.07439700933, -0.02459899492, 0.1408522985]
    - [ankle_2_vel, 0.7445505441, -0.006141916413, -0.01961181389, 0.5228525854]
    - [hip_3_vel, 0.5867973045, 0.02179044881, -0.004364371586, 2.685813019]
    - [torso_wx, 0.5795437446, 0.01493122365, 0.007392855199, 1.150471362]
    - [hip_4, 0.5536009829, 0.3178556292, 0.08488149263, 0.4258034302]
    - [hip_1_vel, 0.4177557949, 0.005010768565, -0.004588067, 1.448174716]
    - [hip_1, 0.3872868224, 0.5156080275, 0.4832453033, 0.09528108061]
    - [hip_4_vel, 0.3800153557, -0.001603064628, 0.04450282067, 5.805764689]
    - [torso_vz, 0.364773189, 0.001760891285, -6.671019255e-05, 1.07726699]
    - [hip_2, 0.3270618711, 0.08565575651, -0.05397460884, 0.4399711946]
    - [hip_2_vel, 0.2978527588, -0.009915927411, 0.0210652699, 5.918889482]
    - [torso_wz, 0.2742834027, 0.04596880088, -0.02727260001, 0.9339403828]
    - [torso_wy, 0.1885407892, -0.07024556717, -0.01119434483, 1.268328066]
    - [torso_vy, 0.1739161167, 0.132948597, 0.1769929321, 0.8661827611]
    - [ankle_4_vel, 0.1266411798, 0.02692126395, 0.02707798033, 2.658547183]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.00 x the demos' distance per episode (torso_vx+torso_vy 0.01, the demos' 4.36), below 0.80; largest gap ankle_3 5.37 spreads, beyond 2.00: it moves otherwise than the demos; next ankle_1 3.43, ankle_4 3.42; demos against demos 0.25"
  largest_gap: 5.365778949
  largest_gap_state: ankle_3
  mean_gap: 1.130485871
  demos_against_demos_gap: 0.2502816266
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 945.3933333
  length_ratio: 1.057760791
  min_length_ratio: 0.8
  episodes: 20
  base_travels: true
  travel_state: torso_vx+torso_vy
  demo_speed: 4.364851796
  speed: 0.01302064235
  progress_ratio: 0.003155370581
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [ankle_3, 5.365778949, -1.195587437, -0.5477775004, 0.120744481]
    - [ankle_1, 3.431827808, 1.186456258, 0.591682138, 0.1735786946]
    - [ankle_4, 3.421919575, 1.102419898, 0.6029432449, 0.1459700233]
    - [torso_vx, 3.169522319, 0.01275324681, 4.361261825, 1.371979338]
    - [torso_qz, 2.01867564, -0.1979066177, -0.3232801768, 0.1177105791]
    - [hip_2, 1.242480398, 0.4832412815, -0.05397460884, 0.4399711946]
    - [hip_4, 1.032861625, -0.3437095216, 0.08488149263, 0.4258034302]
    - [hip_1, 0.8482044945, 0.4172910898, 0.4832453033, 0.09528108061]
    - [torso_vz, 0.8007138905, -0.00369705631, -6.671019255e-05, 1.07726699]
    - [torso_qx, 0.7958138051, -0.02817617334, -0.01194339343, 0.1311486915]
    - [torso_vy, 0.7641114536, 0.006852961283, 0.1769929321, 0.8661827611]
    - [hip_4_vel, 0.7070625687, -0.004611613343, 0.04450282067, 5.805764689]
    - [torso_z, 0.6992365421, 0.5889701677, 0.5624777662, 0.1162872199]
    - [hip_2_vel, 0.6969510098, 0.01105577448, 0.0210652699, 5.918889482]
    - [torso_wx, 0.6605909407, -0.002178228151, 0.007392855199, 1.150471362]
    - [torso_wy, 0.6489504179, 9.155201885e-05, -0.01119434483, 1.268328066]
    - [torso_wz, 0.6362221386, -0.007887357525, -0.02727260001, 0.9339403828]
    - [hip_3_vel, 0.5289804779, 0.009965037311, -0.004364371586, 2.685813019]
    - [ankle_4_vel, 0.5113470497, 0.01319146905, 0.02707798033, 2.658547183]
    - [torso_qy, 0.4821414267, -0.09054004577, -0.02459899492, 0.1408522985]
    - [hip_3, 0.4487445654, 0.4617586348, 0.3412804181, 0.2803640517]
    - [torso_qw, 0.4201363824, 0.8648419642, 0.9009639679, 0.1791953431]
    - [hip_1_vel, 0.360703736, 0.008863703241, -0.004588067, 1.448174716]
    - [ankle_1_vel, 0.3554073319, 0.02051683866, 0.0393410722, 2.359641435]
    - [ankle_3_vel, 0.1797069854, -0.01792298418, -0.02092848612, 0.5999278266]
    - [ankle_2, 0.1494549305, -0.5608989802, -0.5436556633, 0.1165197722]
    - [ankle_2_vel, 0.145572062, -0.005353115463, -0.01961181389, 0.5228525854]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
wall_s: 41.95901183
evaluated_run:
  directory: runs/ant_s5000_gain
  state: done
  completed_iterations: 75

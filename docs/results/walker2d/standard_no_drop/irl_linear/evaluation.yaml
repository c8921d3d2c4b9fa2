# treward evaluate --reward /work/main/runs/results_walker2d_standard/irl_linear/reward.yaml --policy /work/main/runs/results_walker2d_standard/irl_linear/policy.bin --bag /work/main/runs/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 119.8*rootz + 35.65*rooty - 27.33*thigh_joint - 7.52*leg_joint + 1.987*foot_joint - 23.1*thigh_left_joint - 28*leg_left_joint - 13.9*foot_left_joint + 167.1*rootx_vel + 4.19*rootz_vel - 1.935*rooty_vel - 1.71*thigh_joint_vel + 0.49*leg_joint_vel - 1.541*foot_joint_vel - 4.934*thigh_left_joint_vel + 1.489*leg_left_joint_vel + 4.185*foot_left_joint_vel
reward_parameters: 17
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
  policy_file: /work/main/runs/results_walker2d_standard/irl_linear/policy.bin
  pooled:
    episodes: 30
    return_mean: 1476.528379
    return_std: 520.3102959
    mean_x_velocity: 0.7922252663
    mean_length: 819.3333333
  std_of_seed_means: 180.839837
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1380.161846
        return_std: 591.4472442
        mean_x_velocity: 0.776798098
        mean_length: 771.1
        returns: [1801.771201, 1887.671303, 447.1481807, 807.9157065, 1715.246077, 563.7176204, 1636.67428, 2315.303507, 1051.696418, 1574.474163]
        x_velocities: [0.8044009942, 0.9328236858, 0.8276473465, 0.8262383115, 0.7178892833, 0.6039964976, 0.6392552832, 1.318046848, 0.5204617037, 0.5772210264]
        lengths: [1000, 978, 245, 443, 1000, 352, 1000, 1000, 693, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1319.55393
        return_std: 559.616547
        mean_x_velocity: 0.8147080051
        mean_length: 717.8
        returns: [1540.107569, 1809.06712, 1961.022309, 228.9294538, 1875.319828, 979.4224738, 1787.101051, 1029.981513, 1380.418023, 604.1699614]
        x_velocities: [0.8211938182, 0.8115845064, 0.9638229641, 0.3420344527, 0.8780394487, 0.8437308787, 0.7897450932, 0.9607983023, 0.7260563661, 1.01007422]
        lengths: [847, 1000, 1000, 171, 1000, 532, 1000, 526, 801, 301]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1729.869362
        return_std: 226.0060836
        mean_x_velocity: 0.7851696959
        mean_length: 969.1
        returns: [1863.107771, 1830.573708, 1209.225381, 2108.076257, 1654.205058, 1864.741647, 1791.918188, 1699.09957, 1530.452719, 1747.29332]
        x_velocities: [0.8657679011, 0.8331731152, 0.7033226111, 1.110698548, 0.6569897391, 0.8674106247, 0.7946169239, 0.7366408211, 0.533198597, 0.7498780773]
        lengths: [1000, 1000, 711, 1000, 1000, 1000, 1000, 980, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/walker2d_expert.bin
  pooled:
    episodes: 30
    return_mean: 4014.237629
    return_std: 36.99072947
    mean_x_velocity: 3.01713869
    mean_length: 1000
  std_of_seed_means: 2.327986581
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 4015.879279
        return_std: 42.12125595
        mean_x_velocity: 3.018781949
        mean_length: 1000
        returns: [3954.16802, 4098.516952, 4017.603551, 3990.573755, 4045.392391, 4040.92479, 3976.709723, 4007.164682, 3972.974374, 4054.764548]
        x_velocities: [2.957076965, 3.101510452, 3.0204929, 2.993473695, 3.04833921, 3.043851599, 2.979565839, 3.010015123, 2.975802517, 3.057691191]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 4015.888245
        return_std: 40.77869778
        mean_x_velocity: 3.018789515
        mean_length: 1000
        returns: [4037.880432, 3960.962581, 4039.958877, 3965.412493, 3968.140936, 4005.220149, 4093.957545, 4026.491895, 4052.537815, 4008.319725]
        x_velocities: [3.040823129, 2.963859319, 3.042886207, 2.968307545, 2.970990955, 3.008119851, 3.09690061, 3.029393426, 3.055401442, 3.011212663]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 4010.945363
        return_std: 25.52608942
        mean_x_velocity: 3.013844605
        mean_length: 1000
        returns: [3995.727452, 3974.533212, 3975.949948, 4006.950285, 4036.679596, 4031.375511, 4039.878654, 4044.40265, 4018.114369, 3985.841949]
        x_velocities: [2.998604324, 2.977473305, 2.978807998, 3.009837415, 3.039599336, 3.034285021, 3.042843004, 3.047331757, 3.020987905, 2.988675984]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 150
  return_mean: 3757.410198
  return_std: 795.5161356
expert_reference: expert_demos
expert_return: 3757.410198
return_ratio: 0.3929643828
correlation:
  pearson: 0.9454835573
  pearson_without_learner: 0.9882016605
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 102236.0658, 1000]
    - [expert_policy_rollouts, 4048.83688, 102478.9492, 1000]
    - [expert_policy_rollouts, 4053.739877, 102796.1005, 1000]
    - [expert_policy_rollouts, 3987.177222, 101644.0209, 1000]
    - [expert_policy_rollouts, 4065.961421, 103028.2644, 1000]
    - [expert_policy_rollouts, 4028.249693, 102245.8011, 1000]
    - [expert_policy_rollouts, 3982.894051, 101847.2135, 1000]
    - [expert_policy_rollouts, 4002.251265, 101854.3683, 1000]
    - [expert_policy_rollouts, 4014.063106, 102078.644, 1000]
    - [expert_policy_rollouts, 4052.409166, 102572.3225, 1000]
    - [expert_policy_rollouts, 3962.09528, 101512.9294, 1000]
    - [expert_policy_rollouts, 4063.423989, 102946.3691, 1000]
    - [expert_policy_rollouts, 4010.436724, 102575.001, 1000]
    - [expert_policy_rollouts, 3930.593707, 101305.6496, 1000]
    - [expert_policy_rollouts, 4070.143932, 103009.9481, 1000]
    - [expert_policy_rollouts, 4016.739864, 101954.2054, 1000]
    - [expert_policy_rollouts, 3961.943453, 101341.9555, 1000]
    - [expert_policy_rollouts, 4006.988812, 102107.8424, 1000]
    - [expert_policy_rollouts, 4045.281598, 102732.9024, 1000]
    - [expert_policy_rollouts, 4100.162949, 103335.4773, 1000]
    - [expert_policy_rollouts, 3956.858125, 101489.7184, 1000]
    - [expert_policy_rollouts, 4035.380463, 102307.9008, 1000]
    - [expert_policy_rollouts, 4046.900368, 102467.2562, 1000]
    - [expert_policy_rollouts, 4051.313586, 102567.1238, 1000]
    - [expert_policy_rollouts, 4014.125316, 102063.4771, 1000]
    - [expert_policy_rollouts, 4092.590881, 103224.2372, 1000]
    - [expert_policy_rollouts, 4025.654182, 102401.948, 1000]
    - [expert_policy_rollouts, 4041.784137, 102437.1359, 1000]
    - [expert_policy_rollouts, 4029.548184, 102323.4911, 1000]
    - [expert_policy_rollouts, 4052.981994, 102430.7896, 1000]
    - [expert_policy_rollouts, 4033.013824, 102417.2443, 1000]
    - [expert_policy_rollouts, 4046.21099, 102435.7778, 1000]
    - [expert_policy_rollouts, 4001.231432, 101834.4147, 1000]
    - [expert_policy_rollouts, 4016.972984, 102094.1393, 1000]
    - [expert_policy_rollouts, 4044.068936, 102689.8476, 1000]
    - [expert_policy_rollouts, 3979.044438, 101743.1736, 1000]
    - [expert_policy_rollouts, 4005.635159, 102025.3263, 1000]
    - [expert_policy_rollouts, 4065.203026, 102966.1399, 1000]
    - [expert_policy_rollouts, 3986.72055, 101827.0805, 1000]
    - [expert_policy_rollouts, 4004.530761, 101983.2271, 1000]
    - [expert_policy_rollouts, 3989.665755, 101710.8736, 1000]
    - [expert_policy_rollouts, 4016.834086, 102099.0581, 1000]
    - [expert_policy_rollouts, 4002.071921, 101911.7758, 1000]
    - [expert_policy_rollouts, 4096.994205, 103462.9658, 1000]
    - [expert_policy_rollouts, 4064.99352, 102676.2368, 1000]
    - [expert_policy_rollouts, 4049.110631, 102568.4058, 1000]
    - [expert_policy_rollouts, 4070.198575, 103015.2993, 1000]
    - [expert_policy_rollouts, 3987.933218, 101723.7432, 1000]
    - [expert_policy_rollouts, 3994.965658, 101815.6361, 1000]
    - [expert_policy_rollouts, 4056.674163, 102399.6229, 1000]
    - [non_expert_policy_rollouts, 921.4675498, 52625.34218, 1000]
    - [non_expert_policy_rollouts, 865.7625897, 52084.72771, 1000]
    - [non_expert_policy_rollouts, 437.554603, 13753.85281, 205]
    - [non_expert_policy_rollouts, 473.4748301, 14637.88155, 222]
    - [non_expert_policy_rollouts, 439.155125, 14191.01283, 220]
    - [non_expert_policy_rollouts, 416.8191925, 13164.87242, 194]
    - [non_expert_policy_rollouts, 602.5635071, 23569.46965, 382]
    - [non_expert_policy_rollouts, 525.4675453, 16902.26745, 260]
    - [non_expert_policy_rollouts, 492.4750651, 16695.7225, 256]
    - [non_expert_policy_rollouts, 541.0231116, 17034.19449, 257]
    - [non_expert_policy_rollouts, 559.8146117, 21063.96659, 347]
    - [non_expert_policy_rollouts, 486.7595785, 14935.06167, 225]
    - [non_expert_policy_rollouts, 439.0445155, 14224.99382, 216]
    - [non_expert_policy_rollouts, 935.6186123, 52832.62416, 1000]
    - [non_expert_policy_rollouts, 465.3530736, 15609.13178, 245]
    - [non_expert_policy_rollouts, 563.7360668, 20427.89089, 325]
    - [non_expert_policy_rollouts, 559.3904968, 19436.39461, 309]
    - [non_expert_policy_rollouts, 414.3990001, 13578.19573, 209]
    - [non_expert_policy_rollouts, 922.4026161, 40757.91194, 704]
    - [non_expert_policy_rollouts, 456.2502769, 14934.85678, 224]
    - [non_expert_policy_rollouts, 555.0830107, 18522.33706, 286]
    - [non_expert_policy_rollouts, 463.1594766, 17023.84354, 283]
    - [non_expert_policy_rollouts, 655.7427145, 25609.96627, 427]
    - [non_expert_policy_rollouts, 434.9439196, 14481.5364, 224]
    - [non_expert_policy_rollouts, 464.298236, 14522.3477, 217]
    - [non_expert_policy_rollouts, 474.986821, 15635.3446, 236]
    - [non_expert_policy_rollouts, 963.3302749, 53039.73287, 1000]
    - [non_expert_policy_rollouts, 529.4518844, 16263.20735, 247]
    - [non_expert_policy_rollouts, 955.4920237, 53074.22467, 1000]
    - [non_expert_policy_rollouts, 444.0576196, 14339.60487, 213]
    - [non_expert_policy_rollouts, 618.4923495, 22447.32355, 364]
    - [non_expert_policy_rollouts, 428.2814685, 28918.28929, 558]
    - [non_expert_policy_rollouts, 423.2672609, 13750.24985, 211]
    - [non_expert_policy_rollouts, 377.0974599, 26998.15869, 540]
    - [non_expert_policy_rollouts, 475.3247696, 15325.53351, 229]
    - [non_expert_policy_rollouts, 158.731031, 14088.92102, 295]
    - [non_expert_policy_rollouts, 498.5260348, 17819.42106, 287]
    - [non_expert_policy_rollouts, 424.142768, 13607.88536, 202]
    - [non_expert_policy_rollouts, 500.4569409, 15165.38213, 227]
    - [non_expert_policy_rollouts, 896.3830018, 52720.46872, 1000]
    - [non_expert_policy_rollouts, 260.1765031, 18470.84542, 372]
    - [non_expert_policy_rollouts, 395.0778476, 12569.49181, 189]
    - [non_expert_policy_rollouts, 205.034844, 17243.44247, 357]
    - [non_expert_policy_rollouts, 614.0486083, 21555.39894, 344]
    - [non_expert_policy_rollouts, 440.7517883, 15865.24932, 256]
    - [non_expert_policy_rollouts, 546.5769145, 18697.88127, 289]
    - [non_expert_policy_rollouts, 62.52282019, 14427.44651, 331]
    - [non_expert_policy_rollouts, 415.6854769, 13721.25374, 212]
    - [non_expert_policy_rollouts, 588.0309025, 23569.94975, 393]
    - [non_expert_policy_rollouts, 450.2100922, 14722.47001, 222]
    - [learner_rollouts, 1732.675988, 73468.68141, 1000]
    - [learner_rollouts, 1506.473198, 72757.51332, 1000]
    - [learner_rollouts, 1591.682316, 71185.06282, 1000]
    - [learner_rollouts, 1230.930719, 52098.52528, 713]
    - [learner_rollouts, 957.0455839, 38913.70753, 523]
    - [learner_rollouts, 1794.910543, 73339.26944, 1000]
    - [learner_rollouts, 1836.3324, 76167.99233, 1000]
    - [learner_rollouts, 1773.410003, 73491.02858, 1000]
    - [learner_rollouts, 1118.669011, 42197.57656, 514]
    - [learner_rollouts, 2085.803354, 78441.70076, 1000]
    - [learner_rollouts, 784.7002649, 32398.99094, 439]
    - [learner_rollouts, 1891.7492, 76538.04882, 1000]
    - [learner_rollouts, 1966.804387, 77695.00716, 1000]
    - [learner_rollouts, 1181.180497, 55618.30089, 782]
    - [learner_rollouts, 1725.442915, 74130.35498, 1000]
    - [learner_rollouts, 1127.347911, 47437.31314, 634]
    - [learner_rollouts, 1983.932328, 77471.68874, 1000]
    - [learner_rollouts, 1017.229579, 67711.11436, 1000]
    - [learner_rollouts, 555.1058432, 21773.69303, 298]
    - [learner_rollouts, 882.433509, 66019.11654, 1000]
    - [learner_rollouts, 1964.826264, 78029.65848, 1000]
    - [learner_rollouts, 1019.951248, 37599.2172, 485]
    - [learner_rollouts, 1158.778242, 68018.08237, 1000]
    - [learner_rollouts, 1377.064554, 70105.08915, 1000]
    - [learner_rollouts, 1064.422936, 66446.68504, 961]
    - [learner_rollouts, 612.2557998, 23626.82604, 310]
    - [learner_rollouts, 1838.76338, 75556.74291, 1000]
    - [learner_rollouts, 1001.87059, 42767.17953, 592]
    - [learner_rollouts, 1029.2918, 38026.37121, 478]
    - [learner_rollouts, 2088.051304, 78825.09761, 1000]
    - [learner_rollouts, 1690.703587, 72154.7038, 1000]
    - [learner_rollouts, 1151.319636, 43519.51352, 555]
    - [learner_rollouts, 1799.605113, 76796.90551, 1000]
    - [learner_rollouts, 1653.706048, 64020.69188, 846]
    - [learner_rollouts, 924.0072213, 42025.60644, 597]
    - [learner_rollouts, 2145.629377, 79778.74613, 1000]
    - [learner_rollouts, 331.0181366, 13794.17581, 187]
    - [learner_rollouts, 1404.97394, 71497.65205, 1000]
    - [learner_rollouts, 1976.919494, 76239.84873, 1000]
    - [learner_rollouts, 1864.703282, 75047.85695, 1000]
    - [learner_rollouts, 1716.244111, 74126.08941, 1000]
    - [learner_rollouts, 1656.219878, 72508.00123, 1000]
    - [learner_rollouts, 1092.356662, 54283.58123, 764]
    - [learner_rollouts, 1255.486377, 51260.93206, 698]
    - [learner_rollouts, 1515.78882, 65198.57022, 877]
    - [learner_rollouts, 1286.885023, 48962.441, 636]
    - [learner_rollouts, 981.229923, 37815.2553, 490]
    - [learner_rollouts, 1588.499789, 71162.4109, 1000]
    - [learner_rollouts, 1804.293834, 74363.76155, 1000]
    - [learner_rollouts, 2060.967932, 77624.33069, 1000]
wasserstein:
  w1: 0.7546685885
  w2: 0.8165271749
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 24580
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 27.47846991

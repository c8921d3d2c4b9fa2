# treward evaluate --reward runs/exp/drop20_s2/reward.yaml --policy runs/exp/drop20_s2/policy.bin --bag runs/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 154.4*rootx_vel + 3.97*rootz_vel - 1.376*rooty_vel + 32.78*rootx_vel*rootz_vel - 5.292*rootx_vel*rooty_vel + 71.14*rootz_vel*rooty_vel + 422*rootx_vel*rootz_vel*rooty_vel - 11.48*foot_left_joint - 134.8*foot_left_joint*rootx_vel + 111.1*rootz - 1.12*thigh_joint_vel + 4.165*foot_left_joint_vel - 1.181*rootz*thigh_joint_vel + 11.99*rootz*foot_left_joint_vel - 13.45*thigh_joint_vel*foot_left_joint_vel - 37.35*rootz*thigh_joint_vel*foot_left_joint_vel
reward_parameters: 16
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
  policy_file: runs/exp/drop20_s2/policy.bin
  pooled:
    episodes: 30
    return_mean: 1206.724082
    return_std: 860.3056929
    mean_x_velocity: 0.4357806853
    mean_length: 718.7
  std_of_seed_means: 132.1112177
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1180.80121
        return_std: 960.3744921
        mean_x_velocity: 0.4097326349
        mean_length: 652.7
        returns: [1815.991541, 1652.466327, 2256.098273, -66.22661379, 338.2085159, 145.4250936, 234.8457991, 2180.99206, 2577.450689, 672.7604126]
        x_velocities: [1.016739425, 0.6556415161, 1.259303975, -1.296377505, -0.005124141688, -0.4562393485, -0.1333980063, 1.184172784, 1.580661383, 0.2919462665]
        lengths: [902, 1000, 1000, 221, 341, 269, 272, 1000, 1000, 522]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1379.923043
        return_std: 794.3505929
        mean_x_velocity: 0.6379988612
        mean_length: 745.3
        returns: [1763.191402, 1982.814746, 1857.674669, 66.5112004, 1325.604872, 2438.744334, 125.4788455, 2084.249691, 1562.019228, 592.941444]
        x_velocities: [0.7663801515, 0.9860421723, 0.8608087109, -0.7610233485, 1.21623193, 1.441893475, -0.2798976917, 1.087487636, 0.5652247378, 0.4968408385]
        lengths: [1000, 1000, 1000, 282, 599, 1000, 175, 1000, 1000, 397]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1059.447994
        return_std: 784.0315712
        mean_x_velocity: 0.2596105597
        mean_length: 758.1
        returns: [856.8260838, 147.0697265, 115.3916902, 2421.72521, 147.7433852, 1201.672126, 1302.803477, 1920.135897, 1876.749888, 604.3624579]
        x_velocities: [0.5010451096, -0.4756372913, -0.2619566175, 1.425017793, -0.8356828428, 0.2049555688, 0.3059883751, 0.9233974049, 0.8800514077, -0.07107331038]
        lengths: [572, 282, 157, 1000, 917, 1000, 1000, 1000, 1000, 653]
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
return_ratio: 0.3211584626
correlation:
  pearson: 0.9695695764
  pearson_without_learner: 0.9912777222
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 100992.428, 1000]
    - [expert_policy_rollouts, 4048.83688, 101270.6878, 1000]
    - [expert_policy_rollouts, 4053.739877, 101464.5572, 1000]
    - [expert_policy_rollouts, 3987.177222, 100196.5197, 1000]
    - [expert_policy_rollouts, 4065.961421, 101289.7001, 1000]
    - [expert_policy_rollouts, 4028.249693, 100916.6298, 1000]
    - [expert_policy_rollouts, 3982.894051, 100679.1775, 1000]
    - [expert_policy_rollouts, 4002.251265, 100522.0056, 1000]
    - [expert_policy_rollouts, 4014.063106, 100646.9587, 1000]
    - [expert_policy_rollouts, 4052.409166, 101049.5252, 1000]
    - [expert_policy_rollouts, 3962.09528, 100139.1101, 1000]
    - [expert_policy_rollouts, 4063.423989, 101264.6136, 1000]
    - [expert_policy_rollouts, 4010.436724, 100932.0095, 1000]
    - [expert_policy_rollouts, 3930.593707, 100156.3447, 1000]
    - [expert_policy_rollouts, 4070.143932, 101245.5264, 1000]
    - [expert_policy_rollouts, 4016.739864, 100530.82, 1000]
    - [expert_policy_rollouts, 3961.943453, 99990.67055, 1000]
    - [expert_policy_rollouts, 4006.988812, 100756.7108, 1000]
    - [expert_policy_rollouts, 4045.281598, 101165.4301, 1000]
    - [expert_policy_rollouts, 4100.162949, 101859.0142, 1000]
    - [expert_policy_rollouts, 3956.858125, 100334.3904, 1000]
    - [expert_policy_rollouts, 4035.380463, 100847.6387, 1000]
    - [expert_policy_rollouts, 4046.900368, 100758.4612, 1000]
    - [expert_policy_rollouts, 4051.313586, 101361.9676, 1000]
    - [expert_policy_rollouts, 4014.125316, 100387.5648, 1000]
    - [expert_policy_rollouts, 4092.590881, 101633.5213, 1000]
    - [expert_policy_rollouts, 4025.654182, 101090.5114, 1000]
    - [expert_policy_rollouts, 4041.784137, 100882.2451, 1000]
    - [expert_policy_rollouts, 4029.548184, 100671.046, 1000]
    - [expert_policy_rollouts, 4052.981994, 101147.5185, 1000]
    - [expert_policy_rollouts, 4033.013824, 100858.552, 1000]
    - [expert_policy_rollouts, 4046.21099, 101293.0696, 1000]
    - [expert_policy_rollouts, 4001.231432, 100821.6047, 1000]
    - [expert_policy_rollouts, 4016.972984, 100712.1089, 1000]
    - [expert_policy_rollouts, 4044.068936, 101239.9809, 1000]
    - [expert_policy_rollouts, 3979.044438, 99812.0764, 1000]
    - [expert_policy_rollouts, 4005.635159, 100453.997, 1000]
    - [expert_policy_rollouts, 4065.203026, 101560.4859, 1000]
    - [expert_policy_rollouts, 3986.72055, 100345.6347, 1000]
    - [expert_policy_rollouts, 4004.530761, 100601.287, 1000]
    - [expert_policy_rollouts, 3989.665755, 99970.22552, 1000]
    - [expert_policy_rollouts, 4016.834086, 100249.8802, 1000]
    - [expert_policy_rollouts, 4002.071921, 100187.1754, 1000]
    - [expert_policy_rollouts, 4096.994205, 102036.0546, 1000]
    - [expert_policy_rollouts, 4064.99352, 101414.7897, 1000]
    - [expert_policy_rollouts, 4049.110631, 101024.2977, 1000]
    - [expert_policy_rollouts, 4070.198575, 101434.2399, 1000]
    - [expert_policy_rollouts, 3987.933218, 100140.8289, 1000]
    - [expert_policy_rollouts, 3994.965658, 100454.7079, 1000]
    - [expert_policy_rollouts, 4056.674163, 101323.0158, 1000]
    - [non_expert_policy_rollouts, 921.4675498, 47512.32054, 1000]
    - [non_expert_policy_rollouts, 865.7625897, 46971.90922, 1000]
    - [non_expert_policy_rollouts, 437.554603, 12539.28892, 205]
    - [non_expert_policy_rollouts, 473.4748301, 13285.63712, 222]
    - [non_expert_policy_rollouts, 439.155125, 12640.97367, 220]
    - [non_expert_policy_rollouts, 416.8191925, 11955.97669, 194]
    - [non_expert_policy_rollouts, 602.5635071, 21178.52235, 382]
    - [non_expert_policy_rollouts, 525.4675453, 15176.22271, 260]
    - [non_expert_policy_rollouts, 492.4750651, 15071.6533, 256]
    - [non_expert_policy_rollouts, 541.0231116, 14926.14678, 257]
    - [non_expert_policy_rollouts, 559.8146117, 18700.78263, 347]
    - [non_expert_policy_rollouts, 486.7595785, 13497.80628, 225]
    - [non_expert_policy_rollouts, 439.0445155, 12807.65078, 216]
    - [non_expert_policy_rollouts, 935.6186123, 47551.48651, 1000]
    - [non_expert_policy_rollouts, 465.3530736, 13783.03816, 245]
    - [non_expert_policy_rollouts, 563.7360668, 18380.13191, 325]
    - [non_expert_policy_rollouts, 559.3904968, 17497.62849, 309]
    - [non_expert_policy_rollouts, 414.3990001, 11956.77362, 209]
    - [non_expert_policy_rollouts, 922.4026161, 36561.80899, 704]
    - [non_expert_policy_rollouts, 456.2502769, 13468.12442, 224]
    - [non_expert_policy_rollouts, 555.0830107, 16484.14176, 286]
    - [non_expert_policy_rollouts, 463.1594766, 15177.25675, 283]
    - [non_expert_policy_rollouts, 655.7427145, 22803.42622, 427]
    - [non_expert_policy_rollouts, 434.9439196, 12911.73029, 224]
    - [non_expert_policy_rollouts, 464.298236, 12990.44963, 217]
    - [non_expert_policy_rollouts, 474.986821, 14003.13534, 236]
    - [non_expert_policy_rollouts, 963.3302749, 46720.47378, 1000]
    - [non_expert_policy_rollouts, 529.4518844, 14622.13672, 247]
    - [non_expert_policy_rollouts, 955.4920237, 47859.68927, 1000]
    - [non_expert_policy_rollouts, 444.0576196, 12942.55096, 213]
    - [non_expert_policy_rollouts, 618.4923495, 20269.64512, 364]
    - [non_expert_policy_rollouts, 428.2814685, 26116.91617, 558]
    - [non_expert_policy_rollouts, 423.2672609, 12213.09767, 211]
    - [non_expert_policy_rollouts, 377.0974599, 24373.33733, 540]
    - [non_expert_policy_rollouts, 475.3247696, 13855.91178, 229]
    - [non_expert_policy_rollouts, 158.731031, 12750.38216, 295]
    - [non_expert_policy_rollouts, 498.5260348, 15833.91956, 287]
    - [non_expert_policy_rollouts, 424.142768, 12356.12288, 202]
    - [non_expert_policy_rollouts, 500.4569409, 13547.53988, 227]
    - [non_expert_policy_rollouts, 896.3830018, 47624.00521, 1000]
    - [non_expert_policy_rollouts, 260.1765031, 16814.29704, 372]
    - [non_expert_policy_rollouts, 395.0778476, 11238.29916, 189]
    - [non_expert_policy_rollouts, 205.034844, 15873.70431, 357]
    - [non_expert_policy_rollouts, 614.0486083, 19340.17194, 344]
    - [non_expert_policy_rollouts, 440.7517883, 14377.83462, 256]
    - [non_expert_policy_rollouts, 546.5769145, 16685.93501, 289]
    - [non_expert_policy_rollouts, 62.52282019, 13013.52712, 331]
    - [non_expert_policy_rollouts, 415.6854769, 12083.19277, 212]
    - [non_expert_policy_rollouts, 588.0309025, 20764.35611, 393]
    - [non_expert_policy_rollouts, 450.2100922, 13428.1102, 222]
    - [learner_rollouts, 165.0218035, 15630.19616, 265]
    - [learner_rollouts, 2332.254907, 79259.86244, 1000]
    - [learner_rollouts, 1981.68281, 74085.48022, 1000]
    - [learner_rollouts, -0.6532087131, 8895.364697, 183]
    - [learner_rollouts, 1881.268627, 70234.18346, 1000]
    - [learner_rollouts, 2307.61977, 78115.3261, 1000]
    - [learner_rollouts, 199.1199401, 11321.8549, 177]
    - [learner_rollouts, 2155.952451, 73665.58131, 940]
    - [learner_rollouts, 557.2904444, 22849.09433, 326]
    - [learner_rollouts, 151.4569199, 10112.91, 159]
    - [learner_rollouts, 1626.674753, 68421.05761, 1000]
    - [learner_rollouts, 1428.431371, 64918.83081, 1000]
    - [learner_rollouts, 2217.20483, 75026.42602, 1000]
    - [learner_rollouts, 252.3800798, 16372.70856, 271]
    - [learner_rollouts, 114.0016367, 8379.146674, 141]
    - [learner_rollouts, 466.91631, 36010.30018, 611]
    - [learner_rollouts, 2458.899627, 78715.62295, 1000]
    - [learner_rollouts, 333.6442314, 18794.88553, 287]
    - [learner_rollouts, 1751.263497, 72223.85084, 1000]
    - [learner_rollouts, 21.91065501, 14259.68262, 285]
    - [learner_rollouts, 1850.816113, 71845.99695, 1000]
    - [learner_rollouts, 1246.049155, 65440.42106, 1000]
    - [learner_rollouts, 2130.762104, 74092.2671, 1000]
    - [learner_rollouts, 2731.264214, 83891.05457, 1000]
    - [learner_rollouts, 112.523411, 13998.24697, 244]
    - [learner_rollouts, 805.2913493, 47196.98264, 759]
    - [learner_rollouts, 2224.782963, 76905.04032, 1000]
    - [learner_rollouts, 1369.233563, 61665.89719, 866]
    - [learner_rollouts, 1405.819141, 52233.53463, 701]
    - [learner_rollouts, -7.955039214, 10234.23866, 210]
    - [learner_rollouts, 2448.40162, 78706.24846, 1000]
    - [learner_rollouts, 114.6252178, 9845.599848, 159]
    - [learner_rollouts, 2248.489144, 77318.95519, 1000]
    - [learner_rollouts, -6.728483192, 17640.31442, 344]
    - [learner_rollouts, 2210.141444, 77348.7737, 1000]
    - [learner_rollouts, 928.0644179, 49558.73836, 755]
    - [learner_rollouts, -86.20182855, 19395.11139, 403]
    - [learner_rollouts, 1537.668103, 70287.38181, 998]
    - [learner_rollouts, 795.3511303, 41515.98869, 656]
    - [learner_rollouts, 1724.261684, 69864.16513, 1000]
    - [learner_rollouts, 1569.976419, 69047.05171, 1000]
    - [learner_rollouts, 49.18906781, 9380.535599, 184]
    - [learner_rollouts, 151.2843382, 9808.098832, 159]
    - [learner_rollouts, 1112.86311, 60447.55526, 947]
    - [learner_rollouts, 124.0201991, 9754.543853, 158]
    - [learner_rollouts, 248.1790359, 26004.71781, 423]
    - [learner_rollouts, 63.0535026, 9515.02106, 162]
    - [learner_rollouts, 1945.786171, 72084.42494, 1000]
    - [learner_rollouts, 2303.371684, 77603.9129, 1000]
    - [learner_rollouts, 2125.379812, 74914.26308, 1000]
wasserstein:
  w1: 0.7775287631
  w2: 0.834006084
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 21561
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 20.82087452

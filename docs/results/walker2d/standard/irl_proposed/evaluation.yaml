# treward evaluate --reward runs/exp/drop20/reward.yaml --policy runs/exp/drop20/policy.bin --bag runs/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 160.6*rootx_vel + 4.38*rootz_vel - 1.394*rooty_vel + 41.06*rootx_vel*rootz_vel - 2.146*rootx_vel*rooty_vel + 78.16*rootz_vel*rooty_vel + 425.7*rootx_vel*rootz_vel*rooty_vel - 12.28*foot_left_joint - 143.7*foot_left_joint*rootx_vel + 130*rootz - 1.116*thigh_joint_vel + 4.292*foot_left_joint_vel - 0.7651*rootz*thigh_joint_vel + 12.44*rootz*foot_left_joint_vel - 14.48*thigh_joint_vel*foot_left_joint_vel - 40.58*rootz*thigh_joint_vel*foot_left_joint_vel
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
  policy_file: runs/exp/drop20/policy.bin
  pooled:
    episodes: 30
    return_mean: 1617.204283
    return_std: 609.1684515
    mean_x_velocity: 1.003447306
    mean_length: 800.3666667
  std_of_seed_means: 77.30183167
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1700.439446
        return_std: 544.0782501
        mean_x_velocity: 1.13356651
        mean_length: 797.7
        returns: [2472.394201, 2611.583916, 1051.725654, 1530.835357, 1409.020623, 1241.367031, 1996.13784, 1040.641618, 2168.033783, 1482.654435]
        x_velocities: [1.475603397, 1.723516001, 0.5823767646, 1.171441112, 0.4119375149, 1.367585418, 1.106486457, 1.189473315, 1.170928946, 1.136316178]
        lengths: [1000, 960, 666, 706, 1000, 525, 949, 476, 1000, 695]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1514.208444
        return_std: 579.6993073
        mean_x_velocity: 1.005128081
        mean_length: 762.2
        returns: [1016.590418, 1778.829651, 955.2876248, 736.2021122, 1267.619358, 934.0055341, 1682.373873, 2194.650627, 2426.349448, 2150.175792]
        x_velocities: [0.7740544957, 0.7819166253, 0.2904093778, 1.149678409, 1.262815182, 1.326735921, 0.6853503754, 1.197684431, 1.42931984, 1.153316154]
        lengths: [574, 1000, 742, 343, 561, 402, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1636.964959
        return_std: 680.6316611
        mean_x_velocity: 0.8716473253
        mean_length: 841.2
        returns: [1986.741067, 184.5275888, 1744.141223, 2249.859967, 2171.865491, 1339.680564, 2010.973729, 571.7190664, 2141.086542, 1969.054353]
        x_velocities: [0.989653452, 0.4563270307, 0.7471104515, 1.252830742, 1.174853041, 1.06096334, 1.013969201, -0.09529216981, 1.144001188, 0.9720569752]
        lengths: [1000, 127, 1000, 1000, 1000, 651, 1000, 634, 1000, 1000]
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
return_ratio: 0.4304039745
correlation:
  pearson: 0.9600927908
  pearson_without_learner: 0.9892138978
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 112547.7938, 1000]
    - [expert_policy_rollouts, 4048.83688, 112866.08, 1000]
    - [expert_policy_rollouts, 4053.739877, 113078.9584, 1000]
    - [expert_policy_rollouts, 3987.177222, 111715.0952, 1000]
    - [expert_policy_rollouts, 4065.961421, 112902.1874, 1000]
    - [expert_policy_rollouts, 4028.249693, 112482.9162, 1000]
    - [expert_policy_rollouts, 3982.894051, 112240.8253, 1000]
    - [expert_policy_rollouts, 4002.251265, 112063.9032, 1000]
    - [expert_policy_rollouts, 4014.063106, 112202.5861, 1000]
    - [expert_policy_rollouts, 4052.409166, 112611.9447, 1000]
    - [expert_policy_rollouts, 3962.09528, 111665.01, 1000]
    - [expert_policy_rollouts, 4063.423989, 112833.617, 1000]
    - [expert_policy_rollouts, 4010.436724, 112532.1287, 1000]
    - [expert_policy_rollouts, 3930.593707, 111704.1518, 1000]
    - [expert_policy_rollouts, 4070.143932, 112823.2473, 1000]
    - [expert_policy_rollouts, 4016.739864, 112080.9699, 1000]
    - [expert_policy_rollouts, 3961.943453, 111495.3317, 1000]
    - [expert_policy_rollouts, 4006.988812, 112318.3247, 1000]
    - [expert_policy_rollouts, 4045.281598, 112745.1721, 1000]
    - [expert_policy_rollouts, 4100.162949, 113492.4048, 1000]
    - [expert_policy_rollouts, 3956.858125, 111883.0384, 1000]
    - [expert_policy_rollouts, 4035.380463, 112381.0983, 1000]
    - [expert_policy_rollouts, 4046.900368, 112305.1171, 1000]
    - [expert_policy_rollouts, 4051.313586, 112967.4303, 1000]
    - [expert_policy_rollouts, 4014.125316, 111882.3183, 1000]
    - [expert_policy_rollouts, 4092.590881, 113220.5597, 1000]
    - [expert_policy_rollouts, 4025.654182, 112678.2673, 1000]
    - [expert_policy_rollouts, 4041.784137, 112423.1977, 1000]
    - [expert_policy_rollouts, 4029.548184, 112201.3734, 1000]
    - [expert_policy_rollouts, 4052.981994, 112705.1148, 1000]
    - [expert_policy_rollouts, 4033.013824, 112385.8374, 1000]
    - [expert_policy_rollouts, 4046.21099, 112876.9399, 1000]
    - [expert_policy_rollouts, 4001.231432, 112388.0371, 1000]
    - [expert_policy_rollouts, 4016.972984, 112254.258, 1000]
    - [expert_policy_rollouts, 4044.068936, 112839.3134, 1000]
    - [expert_policy_rollouts, 3979.044438, 111317.3735, 1000]
    - [expert_policy_rollouts, 4005.635159, 111988.82, 1000]
    - [expert_policy_rollouts, 4065.203026, 113173.3688, 1000]
    - [expert_policy_rollouts, 3986.72055, 111875.2945, 1000]
    - [expert_policy_rollouts, 4004.530761, 112138.0191, 1000]
    - [expert_policy_rollouts, 3989.665755, 111480.9218, 1000]
    - [expert_policy_rollouts, 4016.834086, 111730.7226, 1000]
    - [expert_policy_rollouts, 4002.071921, 111698.5092, 1000]
    - [expert_policy_rollouts, 4096.994205, 113685.9248, 1000]
    - [expert_policy_rollouts, 4064.99352, 113013.1043, 1000]
    - [expert_policy_rollouts, 4049.110631, 112597.9298, 1000]
    - [expert_policy_rollouts, 4070.198575, 113020.7204, 1000]
    - [expert_policy_rollouts, 3987.933218, 111670.1622, 1000]
    - [expert_policy_rollouts, 3994.965658, 111983.6683, 1000]
    - [expert_policy_rollouts, 4056.674163, 112894.3457, 1000]
    - [non_expert_policy_rollouts, 921.4675498, 56049.93411, 1000]
    - [non_expert_policy_rollouts, 865.7625897, 55482.486, 1000]
    - [non_expert_policy_rollouts, 437.554603, 14369.50402, 205]
    - [non_expert_policy_rollouts, 473.4748301, 15222.30465, 222]
    - [non_expert_policy_rollouts, 439.155125, 14532.99747, 220]
    - [non_expert_policy_rollouts, 416.8191925, 13683.89836, 194]
    - [non_expert_policy_rollouts, 602.5635071, 24531.49276, 382]
    - [non_expert_policy_rollouts, 525.4675453, 17427.35071, 260]
    - [non_expert_policy_rollouts, 492.4750651, 17330.12628, 256]
    - [non_expert_policy_rollouts, 541.0231116, 17146.61847, 257]
    - [non_expert_policy_rollouts, 559.8146117, 21693.07377, 347]
    - [non_expert_policy_rollouts, 486.7595785, 15457.82582, 225]
    - [non_expert_policy_rollouts, 439.0445155, 14704.93667, 216]
    - [non_expert_policy_rollouts, 935.6186123, 56056.26121, 1000]
    - [non_expert_policy_rollouts, 465.3530736, 15885.91622, 245]
    - [non_expert_policy_rollouts, 563.7360668, 21230.83549, 325]
    - [non_expert_policy_rollouts, 559.3904968, 20189.62915, 309]
    - [non_expert_policy_rollouts, 414.3990001, 13759.72881, 209]
    - [non_expert_policy_rollouts, 922.4026161, 42658.61441, 704]
    - [non_expert_policy_rollouts, 456.2502769, 15459.41509, 224]
    - [non_expert_policy_rollouts, 555.0830107, 18981.99158, 286]
    - [non_expert_policy_rollouts, 463.1594766, 17595.12552, 283]
    - [non_expert_policy_rollouts, 655.7427145, 26479.47456, 427]
    - [non_expert_policy_rollouts, 434.9439196, 14868.83986, 224]
    - [non_expert_policy_rollouts, 464.298236, 14893.52955, 217]
    - [non_expert_policy_rollouts, 474.986821, 16074.66074, 236]
    - [non_expert_policy_rollouts, 963.3302749, 55056.79588, 1000]
    - [non_expert_policy_rollouts, 529.4518844, 16763.42754, 247]
    - [non_expert_policy_rollouts, 955.4920237, 56403.03914, 1000]
    - [non_expert_policy_rollouts, 444.0576196, 14838.18505, 213]
    - [non_expert_policy_rollouts, 618.4923495, 23438.71754, 364]
    - [non_expert_policy_rollouts, 428.2814685, 30901.76908, 558]
    - [non_expert_policy_rollouts, 423.2672609, 14048.63, 211]
    - [non_expert_policy_rollouts, 377.0974599, 28907.18026, 540]
    - [non_expert_policy_rollouts, 475.3247696, 15890.26114, 229]
    - [non_expert_policy_rollouts, 158.731031, 15194.12698, 295]
    - [non_expert_policy_rollouts, 498.5260348, 18301.32932, 287]
    - [non_expert_policy_rollouts, 424.142768, 14163.8322, 202]
    - [non_expert_policy_rollouts, 500.4569409, 15523.96569, 227]
    - [non_expert_policy_rollouts, 896.3830018, 56180.25523, 1000]
    - [non_expert_policy_rollouts, 260.1765031, 19939.85518, 372]
    - [non_expert_policy_rollouts, 395.0778476, 12903.09879, 189]
    - [non_expert_policy_rollouts, 205.034844, 18869.57118, 357]
    - [non_expert_policy_rollouts, 614.0486083, 22320.24397, 344]
    - [non_expert_policy_rollouts, 440.7517883, 16595.56702, 256]
    - [non_expert_policy_rollouts, 546.5769145, 19216.14933, 289]
    - [non_expert_policy_rollouts, 62.52282019, 15656.41867, 331]
    - [non_expert_policy_rollouts, 415.6854769, 13907.94588, 212]
    - [non_expert_policy_rollouts, 588.0309025, 24143.59711, 393]
    - [non_expert_policy_rollouts, 450.2100922, 15413.73914, 222]
    - [learner_rollouts, 2082.668194, 86985.98615, 1000]
    - [learner_rollouts, 2242.545078, 89889.45297, 1000]
    - [learner_rollouts, 2302.958562, 90021.74109, 1000]
    - [learner_rollouts, 2093.26937, 86569.74823, 1000]
    - [learner_rollouts, 2186.321607, 87634.79582, 1000]
    - [learner_rollouts, 2139.320659, 87751.01265, 1000]
    - [learner_rollouts, 2191.484361, 88652.51027, 1000]
    - [learner_rollouts, 1820.546948, 62458.70201, 665]
    - [learner_rollouts, 2213.667993, 88824.48673, 1000]
    - [learner_rollouts, 1035.137917, 37441.69042, 420]
    - [learner_rollouts, 1196.230075, 51070.1063, 601]
    - [learner_rollouts, 2265.491198, 88899.37509, 1000]
    - [learner_rollouts, 1353.719314, 56153.4205, 655]
    - [learner_rollouts, 195.6857981, 22277.22048, 350]
    - [learner_rollouts, 1539.787716, 60768.53408, 701]
    - [learner_rollouts, 1990.609816, 85659.32633, 1000]
    - [learner_rollouts, 1486.003017, 77077.6995, 1000]
    - [learner_rollouts, 1389.982634, 75459.38442, 995]
    - [learner_rollouts, 708.4730539, 28414.63004, 330]
    - [learner_rollouts, 1852.338278, 82595.23941, 1000]
    - [learner_rollouts, 2249.614978, 88934.35388, 1000]
    - [learner_rollouts, 1316.450666, 57831.85646, 739]
    - [learner_rollouts, 2010.498001, 84064.38958, 1000]
    - [learner_rollouts, 2360.938588, 91401.03452, 1000]
    - [learner_rollouts, 621.2746206, 41008.19467, 595]
    - [learner_rollouts, 1919.883239, 82731.02456, 1000]
    - [learner_rollouts, 1116.412371, 46779.15577, 590]
    - [learner_rollouts, 1843.226971, 68177.71849, 763]
    - [learner_rollouts, 2142.560082, 88068.1651, 1000]
    - [learner_rollouts, 1506.769053, 52046.18263, 563]
    - [learner_rollouts, 1880.959598, 83616.44736, 1000]
    - [learner_rollouts, 2678.348882, 93998.45588, 1000]
    - [learner_rollouts, 1030.478352, 35700.36314, 397]
    - [learner_rollouts, 2013.066602, 86528.04132, 1000]
    - [learner_rollouts, 929.5564661, 36073.83565, 401]
    - [learner_rollouts, 2414.481774, 88080.04999, 939]
    - [learner_rollouts, 2162.506112, 88134.8124, 1000]
    - [learner_rollouts, 2218.801817, 89465.40318, 1000]
    - [learner_rollouts, 1957.823044, 85159.94972, 1000]
    - [learner_rollouts, 1825.057704, 66854.67394, 734]
    - [learner_rollouts, 2148.224568, 87479.90026, 1000]
    - [learner_rollouts, 2034.847331, 86595.61692, 1000]
    - [learner_rollouts, 1371.70844, 49929.33726, 556]
    - [learner_rollouts, 2525.922824, 93547.36887, 1000]
    - [learner_rollouts, 2480.42366, 92874.77897, 1000]
    - [learner_rollouts, 2285.812166, 89596.77629, 1000]
    - [learner_rollouts, 944.9230298, 36002.82624, 417]
    - [learner_rollouts, 2215.343965, 88362.5026, 1000]
    - [learner_rollouts, 594.1318386, 24466.89141, 302]
    - [learner_rollouts, 2286.381221, 89184.80183, 1000]
wasserstein:
  w1: 0.6600428778
  w2: 0.7500868516
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 24011
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 27.66187551

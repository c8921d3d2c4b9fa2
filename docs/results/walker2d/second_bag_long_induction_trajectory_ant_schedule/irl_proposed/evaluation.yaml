# treward evaluate --reward runs/w2_second_bag_long_induction_trajectory_ant_schedule/reward.yaml --policy runs/w2_second_bag_long_induction_trajectory_ant_schedule/policy.bin --bag bags/walker2d_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 3.688*foot_joint + 211.6*rootx_vel + 0.4591*leg_joint_vel + 18.66*foot_joint*rootx_vel - 15.72*foot_joint*leg_joint_vel + 9.57*rootx_vel*leg_joint_vel - 182.9*foot_joint*rootx_vel*leg_joint_vel - 5.458*rooty_vel - 41.86*foot_joint*rooty_vel - 12.62*rootx_vel*rooty_vel - 274*foot_joint*rootx_vel*rooty_vel - 19.36*foot_left_joint - 176.7*foot_left_joint*rootx_vel + 605.4*rootx_vel^2 - 639.2*foot_left_joint*rootx_vel^2 + 1190*rootx_vel^3 + 260.2*foot_left_joint^2 + 207.1*foot_joint^2 + 45.32*thigh_joint_vel^2 - 131.4*rootz*thigh_left_joint + 95.68*leg_joint*rooty_vel*foot_joint_vel + 46.44*foot_left_joint_vel^2 + 33.75*thigh_left_joint_vel^2 - 228.2*thigh_left_joint*rooty_vel*thigh_joint_vel
reward_parameters: 24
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
  policy_file: runs/w2_second_bag_long_induction_trajectory_ant_schedule/policy.bin
  pooled:
    episodes: 30
    return_mean: 2211.928805
    return_std: 881.8934711
    mean_x_velocity: 2.727871622
    mean_length: 584.9
  std_of_seed_means: 171.1994736
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2404.487549
        return_std: 847.9159348
        mean_x_velocity: 2.76487794
        mean_length: 631.7
        returns: [3042.932758, 3649.78229, 1798.236463, 3265.032945, 1320.625906, 1154.841147, 1438.125148, 2827.35998, 2750.720767, 2797.218087]
        x_velocities: [2.914680849, 2.97933539, 2.912838627, 2.895146017, 2.515969706, 2.390101745, 2.681602588, 2.793576427, 2.787096072, 2.778431981]
        lengths: [778, 918, 460, 839, 376, 341, 391, 746, 727, 741]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2242.750721
        return_std: 1033.184883
        mean_x_velocity: 2.713916404
        mean_length: 590.1
        returns: [1603.958671, 1302.928831, 3921.232904, 2245.786111, 2554.531774, 1492.736327, 3930.955536, 1228.511989, 3065.978726, 1080.886341]
        x_velocities: [2.657363537, 2.525033549, 3.114007407, 2.78425407, 2.891738681, 2.540911995, 2.934567584, 2.406649791, 2.924307568, 2.360329862]
        lengths: [439, 370, 954, 594, 657, 422, 1000, 361, 782, 322]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1988.548146
        return_std: 677.383251
        mean_x_velocity: 2.70482052
        mean_length: 532.9
        returns: [1922.939199, 2060.594517, 1180.638975, 1454.692062, 1656.765504, 1463.559799, 1869.740167, 3168.664063, 1776.305971, 3331.581201]
        x_velocities: [2.631714476, 2.862467197, 2.415717893, 2.67708184, 2.701739727, 2.590675463, 2.765645454, 2.821473284, 2.704322991, 2.877366877]
        lengths: [530, 534, 346, 396, 448, 408, 497, 830, 480, 860]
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
  episodes: 140
  return_mean: 3966.982341
  return_std: 84.73846954
expert_reference: expert_demos
expert_return: 3966.982341
return_ratio: 0.557584737
learned_return_gap: 73222.16201
correlation:
  pearson: 0.9522139791
  pearson_without_learner: 0.9790810966
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 187580.1834, 1000]
    - [expert_policy_rollouts, 4048.83688, 187257.4842, 1000]
    - [expert_policy_rollouts, 4053.739877, 188023.2175, 1000]
    - [expert_policy_rollouts, 3987.177222, 184918.3958, 1000]
    - [expert_policy_rollouts, 4065.961421, 186624.8836, 1000]
    - [expert_policy_rollouts, 4028.249693, 186810.0807, 1000]
    - [expert_policy_rollouts, 3982.894051, 184379.9282, 1000]
    - [expert_policy_rollouts, 4002.251265, 185611.7887, 1000]
    - [expert_policy_rollouts, 4014.063106, 185951.1586, 1000]
    - [expert_policy_rollouts, 4052.409166, 188618.3787, 1000]
    - [expert_policy_rollouts, 3962.09528, 182931.3466, 1000]
    - [expert_policy_rollouts, 4063.423989, 190655.4149, 1000]
    - [expert_policy_rollouts, 4010.436724, 186105.5566, 1000]
    - [expert_policy_rollouts, 3930.593707, 182220.7271, 1000]
    - [expert_policy_rollouts, 4070.143932, 189424.4224, 1000]
    - [expert_policy_rollouts, 4016.739864, 182832.5093, 1000]
    - [expert_policy_rollouts, 3961.943453, 183238.388, 1000]
    - [expert_policy_rollouts, 4006.988812, 185862.3732, 1000]
    - [expert_policy_rollouts, 4045.281598, 188975.3635, 1000]
    - [expert_policy_rollouts, 4100.162949, 189791.0049, 1000]
    - [expert_policy_rollouts, 3956.858125, 182801.4559, 1000]
    - [expert_policy_rollouts, 4035.380463, 188175.3644, 1000]
    - [expert_policy_rollouts, 4046.900368, 188730.1128, 1000]
    - [expert_policy_rollouts, 4051.313586, 187383.1817, 1000]
    - [expert_policy_rollouts, 4014.125316, 188760.7323, 1000]
    - [expert_policy_rollouts, 4092.590881, 191455.7846, 1000]
    - [expert_policy_rollouts, 4025.654182, 186285.7735, 1000]
    - [expert_policy_rollouts, 4041.784137, 188724.7293, 1000]
    - [expert_policy_rollouts, 4029.548184, 188935.5969, 1000]
    - [expert_policy_rollouts, 4052.981994, 188082.1596, 1000]
    - [expert_policy_rollouts, 4033.013824, 189349.6831, 1000]
    - [expert_policy_rollouts, 4046.21099, 187406.2741, 1000]
    - [expert_policy_rollouts, 4001.231432, 184188.4521, 1000]
    - [expert_policy_rollouts, 4016.972984, 186702.254, 1000]
    - [expert_policy_rollouts, 4044.068936, 187470.5276, 1000]
    - [expert_policy_rollouts, 3979.044438, 182788.6227, 1000]
    - [expert_policy_rollouts, 4005.635159, 186410.5445, 1000]
    - [expert_policy_rollouts, 4065.203026, 188539.3904, 1000]
    - [expert_policy_rollouts, 3986.72055, 183868.0215, 1000]
    - [expert_policy_rollouts, 4004.530761, 186142.8339, 1000]
    - [expert_policy_rollouts, 3989.665755, 183631.2468, 1000]
    - [expert_policy_rollouts, 4016.834086, 188238.556, 1000]
    - [expert_policy_rollouts, 4002.071921, 186142.3685, 1000]
    - [expert_policy_rollouts, 4096.994205, 190552.1845, 1000]
    - [expert_policy_rollouts, 4064.99352, 188464.8918, 1000]
    - [expert_policy_rollouts, 4049.110631, 188460.6191, 1000]
    - [expert_policy_rollouts, 4070.198575, 190340.3325, 1000]
    - [expert_policy_rollouts, 3987.933218, 183502.6723, 1000]
    - [expert_policy_rollouts, 3994.965658, 186099.4795, 1000]
    - [expert_policy_rollouts, 4056.674163, 187789.7153, 1000]
    - [non_expert_demos, 637.7768632, 79789.19582, 1000]
    - [non_expert_demos, 1060.184176, 99131.14378, 1000]
    - [non_expert_demos, 1426.068846, 137435.4744, 1000]
    - [non_expert_demos, 874.5320589, 87312.02775, 1000]
    - [non_expert_demos, 706.3708035, 90212.54792, 1000]
    - [non_expert_demos, 944.2946878, 93250.60212, 1000]
    - [non_expert_demos, 767.8852687, 100569.9195, 1000]
    - [non_expert_demos, 754.2299345, 84739.0484, 1000]
    - [non_expert_demos, 695.3990971, 82448.71927, 1000]
    - [non_expert_demos, 1048.271995, 79500.52833, 1000]
    - [non_expert_demos, 791.9658636, 90383.69814, 1000]
    - [non_expert_demos, 1125.981199, 111448.8171, 1000]
    - [non_expert_demos, 921.024478, 86521.36048, 1000]
    - [non_expert_demos, 88.64664851, 45785.94436, 1000]
    - [non_expert_demos, 629.640747, 90202.27412, 1000]
    - [non_expert_demos, 1214.335485, 77576.981, 1000]
    - [non_expert_demos, 916.0769181, 66160.63316, 1000]
    - [non_expert_demos, 1353.088535, 80886.70853, 1000]
    - [non_expert_demos, 701.1241979, 91920.20677, 1000]
    - [non_expert_demos, 559.0304141, 115351.5176, 1000]
    - [non_expert_demos, 583.2503592, 80863.86297, 1000]
    - [non_expert_demos, 502.1813656, 74382.2829, 1000]
    - [non_expert_demos, 1014.326157, 103167.3339, 1000]
    - [non_expert_demos, 1150.82898, 99511.75845, 1000]
    - [non_expert_demos, 911.0215211, 55738.206, 1000]
    - [non_expert_demos, 908.1525391, 110812.5276, 1000]
    - [non_expert_demos, 565.3309964, 85707.35593, 1000]
    - [non_expert_demos, 793.051871, 89858.48446, 1000]
    - [non_expert_demos, 803.6180516, 89342.12492, 1000]
    - [non_expert_demos, 842.0524987, 87962.8652, 1000]
    - [non_expert_demos, 1070.653039, 94662.35603, 1000]
    - [non_expert_demos, 976.4475132, 99923.07246, 1000]
    - [non_expert_demos, 937.022553, 86270.25587, 1000]
    - [non_expert_demos, 867.5024764, 99480.43071, 1000]
    - [non_expert_demos, 735.3838048, 94746.9716, 1000]
    - [non_expert_demos, 1004.253359, 95512.0449, 1000]
    - [non_expert_demos, 1106.532552, 117333.1977, 1000]
    - [non_expert_demos, 530.5193767, 87987.93161, 1000]
    - [non_expert_demos, 940.4194778, 82823.03348, 1000]
    - [non_expert_demos, 607.9962089, 56683.49123, 1000]
    - [non_expert_demos, 1129.796698, 96891.95429, 1000]
    - [non_expert_demos, 1126.581694, 115118.6914, 1000]
    - [non_expert_demos, 1032.778957, 101077.228, 1000]
    - [non_expert_demos, 944.6373431, 116285.0233, 1000]
    - [non_expert_demos, 1258.248055, 102815.4788, 1000]
    - [non_expert_demos, 500.116603, 81371.74311, 1000]
    - [non_expert_demos, 859.5357006, 70887.63811, 1000]
    - [non_expert_demos, 1118.664563, 105355.1391, 1000]
    - [non_expert_demos, 1087.439585, 107820.3041, 1000]
    - [non_expert_demos, 825.7445709, 100087.3407, 1000]
    - [learner_rollouts, 3026.430634, 151116.6849, 796]
    - [learner_rollouts, 3918.181274, 194082.892, 1000]
    - [learner_rollouts, 1448.10127, 75824.06947, 400]
    - [learner_rollouts, 2546.53659, 133140.841, 625]
    - [learner_rollouts, 1795.823628, 90329.11436, 482]
    - [learner_rollouts, 1714.628077, 86973.46435, 468]
    - [learner_rollouts, 1417.143659, 72782.689, 393]
    - [learner_rollouts, 2159.914275, 111674.1356, 577]
    - [learner_rollouts, 3829.176008, 189651.3772, 943]
    - [learner_rollouts, 1545.660821, 78515.74269, 428]
    - [learner_rollouts, 2872.610404, 142452.6224, 763]
    - [learner_rollouts, 2267.412919, 115824.2598, 577]
    - [learner_rollouts, 4012.184134, 197218.4687, 1000]
    - [learner_rollouts, 3686.087712, 180620.5204, 941]
    - [learner_rollouts, 1243.239867, 63837.95938, 363]
    - [learner_rollouts, 3056.652937, 152215.6123, 800]
    - [learner_rollouts, 1298.015686, 66828.31589, 380]
    - [learner_rollouts, 3901.743921, 187950.4766, 1000]
    - [learner_rollouts, 2423.221589, 120116.2413, 641]
    - [learner_rollouts, 2217.34951, 114253.9511, 559]
    - [learner_rollouts, 1199.886776, 61341.83425, 352]
    - [learner_rollouts, 1605.714541, 84451.13085, 433]
    - [learner_rollouts, 1447.275013, 75848.1764, 396]
    - [learner_rollouts, 3514.163345, 176062.9577, 894]
    - [learner_rollouts, 3885.391946, 192287.5979, 1000]
    - [learner_rollouts, 1474.054802, 77941.00384, 399]
    - [learner_rollouts, 1066.148277, 55802.43118, 320]
    - [learner_rollouts, 2002.636381, 101415.2862, 546]
    - [learner_rollouts, 2987.424891, 153358.4769, 745]
    - [learner_rollouts, 1597.358934, 79151.92551, 457]
    - [learner_rollouts, 1641.135343, 81337.03948, 459]
    - [learner_rollouts, 1164.482888, 59998.07946, 336]
    - [learner_rollouts, 3975.65832, 195194.0633, 1000]
    - [learner_rollouts, 1647.929599, 82712.41275, 464]
    - [learner_rollouts, 2249.093218, 117543.5644, 579]
    - [learner_rollouts, 1229.1831, 64505.95545, 349]
    - [learner_rollouts, 3970.997534, 197700.7243, 1000]
    - [learner_rollouts, 1384.558564, 70024.39518, 393]
    - [learner_rollouts, 3625.222845, 178202.6485, 911]
    - [learner_rollouts, 1754.870792, 90215.66201, 460]
    - [learner_rollouts, 1444.049034, 75273.35491, 396]
    - [learner_rollouts, 2660.395873, 130120.4223, 729]
    - [learner_rollouts, 1445.729913, 74621.57959, 401]
    - [learner_rollouts, 893.4653477, 48683.25012, 263]
    - [learner_rollouts, 1738.376399, 86260.48318, 470]
    - [learner_rollouts, 702.6173607, 39170.07567, 205]
    - [learner_rollouts, 3676.11416, 176696.2606, 942]
    - [learner_rollouts, 2369.647584, 121937.1192, 601]
    - [learner_rollouts, 2607.242965, 131121.4128, 664]
    - [learner_rollouts, 1795.284532, 90647.56167, 481]
wasserstein:
  w1: 0.8404492979
  w2: 0.8896448826
  states_per_set: 1000
  expert_states_available: 140000
  learner_states_available: 17547
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 23.10967897

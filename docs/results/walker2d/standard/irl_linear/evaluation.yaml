# treward evaluate --reward /work/main/runs/results_walker2d_standard_v2/irl_linear/reward.yaml --policy /work/main/runs/results_walker2d_standard_v2/irl_linear/policy.bin --bag runs/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 97.55*rootz + 44.1*rooty - 32.5*thigh_joint + 3.586*leg_joint - 2.739*foot_joint - 22.83*thigh_left_joint - 17.43*leg_left_joint - 8.346*foot_left_joint + 153.6*rootx_vel + 3.51*rootz_vel - 2.545*rooty_vel - 2.398*thigh_joint_vel + 0.4153*leg_joint_vel - 1.22*foot_joint_vel - 5.793*thigh_left_joint_vel + 1.928*leg_left_joint_vel + 4.307*foot_left_joint_vel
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
  policy_file: /work/main/runs/results_walker2d_standard_v2/irl_linear/policy.bin
  pooled:
    episodes: 30
    return_mean: 1586.001543
    return_std: 804.5919629
    mean_x_velocity: 0.9612999957
    mean_length: 767.6333333
  std_of_seed_means: 319.9031343
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2035.974507
        return_std: 651.5324255
        mean_x_velocity: 1.166121494
        mean_length: 918.3
        returns: [2996.779322, 961.9821281, 2662.567109, 852.1065433, 1995.978367, 2179.790829, 2237.004134, 1932.588713, 1961.594128, 2579.353793]
        x_velocities: [1.999504336, 0.4537238606, 1.665197921, 0.6413842858, 0.9986182718, 1.182183873, 1.239373011, 0.9348496427, 0.9641902597, 1.58218948]
        lengths: [1000, 663, 1000, 520, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1320.391524
        return_std: 694.7048206
        mean_x_velocity: 0.8959831447
        mean_length: 688.9
        returns: [1598.976319, 632.6932914, 2034.619117, 554.2350503, 729.326252, 2224.79691, 340.8949668, 1472.893184, 2333.809459, 1281.670691]
        x_velocities: [0.6012459913, 0.4471845311, 1.036910363, 1.322723526, 1.045892327, 1.227335073, 0.2990894878, 0.4754582626, 1.336308186, 1.1676837]
        lengths: [1000, 438, 1000, 239, 357, 1000, 263, 1000, 1000, 592]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1401.638598
        return_std: 853.2182284
        mean_x_velocity: 0.8217953482
        mean_length: 695.7
        returns: [1683.738559, 1898.490072, 1986.833915, 2047.062949, 301.9107194, 143.4525023, 2017.616242, 931.0064465, 2682.201494, 324.073076]
        x_velocities: [1.247850888, 0.9009794592, 0.9893380735, 1.411224921, 0.4473663632, -0.6214365005, 1.020096892, 0.7556308699, 1.684913524, 0.3819889929]
        lengths: [750, 1000, 1000, 850, 209, 382, 1000, 531, 1000, 235]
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
return_ratio: 0.4220996535
correlation:
  pearson: 0.9640172811
  pearson_without_learner: 0.9897321773
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 86315.83987, 1000]
    - [expert_policy_rollouts, 4048.83688, 86487.35594, 1000]
    - [expert_policy_rollouts, 4053.739877, 86765.41201, 1000]
    - [expert_policy_rollouts, 3987.177222, 85763.10148, 1000]
    - [expert_policy_rollouts, 4065.961421, 86919.76148, 1000]
    - [expert_policy_rollouts, 4028.249693, 86278.33642, 1000]
    - [expert_policy_rollouts, 3982.894051, 85918.26156, 1000]
    - [expert_policy_rollouts, 4002.251265, 85944.7763, 1000]
    - [expert_policy_rollouts, 4014.063106, 86098.89433, 1000]
    - [expert_policy_rollouts, 4052.409166, 86565.60784, 1000]
    - [expert_policy_rollouts, 3962.09528, 85597.18619, 1000]
    - [expert_policy_rollouts, 4063.423989, 86847.63021, 1000]
    - [expert_policy_rollouts, 4010.436724, 86526.96894, 1000]
    - [expert_policy_rollouts, 3930.593707, 85366.1789, 1000]
    - [expert_policy_rollouts, 4070.143932, 86914.58271, 1000]
    - [expert_policy_rollouts, 4016.739864, 86035.06446, 1000]
    - [expert_policy_rollouts, 3961.943453, 85505.90433, 1000]
    - [expert_policy_rollouts, 4006.988812, 86136.70808, 1000]
    - [expert_policy_rollouts, 4045.281598, 86688.09416, 1000]
    - [expert_policy_rollouts, 4100.162949, 87246.48914, 1000]
    - [expert_policy_rollouts, 3956.858125, 85596.86048, 1000]
    - [expert_policy_rollouts, 4035.380463, 86330.38094, 1000]
    - [expert_policy_rollouts, 4046.900368, 86493.99131, 1000]
    - [expert_policy_rollouts, 4051.313586, 86566.39137, 1000]
    - [expert_policy_rollouts, 4014.125316, 86125.48712, 1000]
    - [expert_policy_rollouts, 4092.590881, 87181.76927, 1000]
    - [expert_policy_rollouts, 4025.654182, 86376.29835, 1000]
    - [expert_policy_rollouts, 4041.784137, 86484.05102, 1000]
    - [expert_policy_rollouts, 4029.548184, 86326.02098, 1000]
    - [expert_policy_rollouts, 4052.981994, 86453.51624, 1000]
    - [expert_policy_rollouts, 4033.013824, 86437.80667, 1000]
    - [expert_policy_rollouts, 4046.21099, 86455.52086, 1000]
    - [expert_policy_rollouts, 4001.231432, 85915.82654, 1000]
    - [expert_policy_rollouts, 4016.972984, 86162.60873, 1000]
    - [expert_policy_rollouts, 4044.068936, 86646.03105, 1000]
    - [expert_policy_rollouts, 3979.044438, 85759.10827, 1000]
    - [expert_policy_rollouts, 4005.635159, 86056.96945, 1000]
    - [expert_policy_rollouts, 4065.203026, 86912.125, 1000]
    - [expert_policy_rollouts, 3986.72055, 85913.70571, 1000]
    - [expert_policy_rollouts, 4004.530761, 86043.55838, 1000]
    - [expert_policy_rollouts, 3989.665755, 85726.23326, 1000]
    - [expert_policy_rollouts, 4016.834086, 86168.32606, 1000]
    - [expert_policy_rollouts, 4002.071921, 85892.86516, 1000]
    - [expert_policy_rollouts, 4096.994205, 87371.17852, 1000]
    - [expert_policy_rollouts, 4064.99352, 86693.15071, 1000]
    - [expert_policy_rollouts, 4049.110631, 86534.84844, 1000]
    - [expert_policy_rollouts, 4070.198575, 86919.58296, 1000]
    - [expert_policy_rollouts, 3987.933218, 85759.55662, 1000]
    - [expert_policy_rollouts, 3994.965658, 85879.21256, 1000]
    - [expert_policy_rollouts, 4056.674163, 86433.05012, 1000]
    - [non_expert_policy_rollouts, 921.4675498, 42711.78335, 1000]
    - [non_expert_policy_rollouts, 865.7625897, 42392.48247, 1000]
    - [non_expert_policy_rollouts, 437.554603, 11332.77693, 205]
    - [non_expert_policy_rollouts, 473.4748301, 12123.71827, 222]
    - [non_expert_policy_rollouts, 439.155125, 11653.19003, 220]
    - [non_expert_policy_rollouts, 416.8191925, 10832.49145, 194]
    - [non_expert_policy_rollouts, 602.5635071, 19381.92972, 382]
    - [non_expert_policy_rollouts, 525.4675453, 13963.79059, 260]
    - [non_expert_policy_rollouts, 492.4750651, 13783.89133, 256]
    - [non_expert_policy_rollouts, 541.0231116, 14051.25776, 257]
    - [non_expert_policy_rollouts, 559.8146117, 17236.6637, 347]
    - [non_expert_policy_rollouts, 486.7595785, 12383.69985, 225]
    - [non_expert_policy_rollouts, 439.0445155, 11698.64637, 216]
    - [non_expert_policy_rollouts, 935.6186123, 43143.75769, 1000]
    - [non_expert_policy_rollouts, 465.3530736, 12809.22525, 245]
    - [non_expert_policy_rollouts, 563.7360668, 16805.08662, 325]
    - [non_expert_policy_rollouts, 559.3904968, 16047.82256, 309]
    - [non_expert_policy_rollouts, 414.3990001, 11139.08247, 209]
    - [non_expert_policy_rollouts, 922.4026161, 33456.42784, 704]
    - [non_expert_policy_rollouts, 456.2502769, 12273.24416, 224]
    - [non_expert_policy_rollouts, 555.0830107, 15290.53588, 286]
    - [non_expert_policy_rollouts, 463.1594766, 13959.23032, 283]
    - [non_expert_policy_rollouts, 655.7427145, 21037.56387, 427]
    - [non_expert_policy_rollouts, 434.9439196, 11804.52985, 224]
    - [non_expert_policy_rollouts, 464.298236, 11893.245, 217]
    - [non_expert_policy_rollouts, 474.986821, 12896.56293, 236]
    - [non_expert_policy_rollouts, 963.3302749, 42453.40464, 1000]
    - [non_expert_policy_rollouts, 529.4518844, 13438.04104, 247]
    - [non_expert_policy_rollouts, 955.4920237, 43290.17808, 1000]
    - [non_expert_policy_rollouts, 444.0576196, 11731.02121, 213]
    - [non_expert_policy_rollouts, 618.4923495, 18464.82201, 364]
    - [non_expert_policy_rollouts, 428.2814685, 23371.86176, 558]
    - [non_expert_policy_rollouts, 423.2672609, 11228.42374, 211]
    - [non_expert_policy_rollouts, 377.0974599, 21875.04747, 540]
    - [non_expert_policy_rollouts, 475.3247696, 12585.22618, 229]
    - [non_expert_policy_rollouts, 158.731031, 11168.26537, 295]
    - [non_expert_policy_rollouts, 498.5260348, 14559.39057, 287]
    - [non_expert_policy_rollouts, 424.142768, 11185.44365, 202]
    - [non_expert_policy_rollouts, 500.4569409, 12561.19799, 227]
    - [non_expert_policy_rollouts, 896.3830018, 43006.12492, 1000]
    - [non_expert_policy_rollouts, 260.1765031, 14900.9769, 372]
    - [non_expert_policy_rollouts, 395.0778476, 10312.54422, 189]
    - [non_expert_policy_rollouts, 205.034844, 13896.42637, 357]
    - [non_expert_policy_rollouts, 614.0486083, 17848.39991, 344]
    - [non_expert_policy_rollouts, 440.7517883, 13102.71245, 256]
    - [non_expert_policy_rollouts, 546.5769145, 15396.42761, 289]
    - [non_expert_policy_rollouts, 62.52282019, 11250.60859, 331]
    - [non_expert_policy_rollouts, 415.6854769, 11255.12015, 212]
    - [non_expert_policy_rollouts, 588.0309025, 19295.07562, 393]
    - [non_expert_policy_rollouts, 450.2100922, 12089.36203, 222]
    - [learner_rollouts, 2165.617791, 66407.47311, 1000]
    - [learner_rollouts, 1797.918735, 61376.87723, 1000]
    - [learner_rollouts, 1966.799472, 64523.58313, 1000]
    - [learner_rollouts, 443.3520846, 23070.0977, 434]
    - [learner_rollouts, 2106.750232, 65930.65136, 1000]
    - [learner_rollouts, 3173.757632, 79863.38151, 1000]
    - [learner_rollouts, 1867.303104, 58626.43289, 885]
    - [learner_rollouts, 1754.482753, 61381.12005, 1000]
    - [learner_rollouts, 3258.610565, 80734.80205, 1000]
    - [learner_rollouts, 1841.362839, 62067.75247, 1000]
    - [learner_rollouts, 650.4573912, 21345.33864, 339]
    - [learner_rollouts, 3207.195767, 76284.11704, 959]
    - [learner_rollouts, 2422.607256, 69480.00541, 1000]
    - [learner_rollouts, 2547.633849, 71112.693, 1000]
    - [learner_rollouts, 683.2885026, 19710.04312, 296]
    - [learner_rollouts, 1786.681117, 62423.64476, 1000]
    - [learner_rollouts, 1959.608421, 65110.11648, 1000]
    - [learner_rollouts, 2364.087306, 69870.5816, 1000]
    - [learner_rollouts, 573.5505841, 21698.02221, 372]
    - [learner_rollouts, 554.9733583, 17445.84367, 274]
    - [learner_rollouts, 1911.108677, 64270.57046, 1000]
    - [learner_rollouts, 1757.998397, 61997.243, 1000]
    - [learner_rollouts, 1966.465646, 62208.24475, 977]
    - [learner_rollouts, 380.9253013, 16318.87572, 276]
    - [learner_rollouts, 435.0222681, 16390.68064, 264]
    - [learner_rollouts, 1748.217732, 62345.87669, 1000]
    - [learner_rollouts, 758.1922686, 27553.37296, 456]
    - [learner_rollouts, 1747.697561, 61755.83708, 1000]
    - [learner_rollouts, 1529.260559, 51181.96214, 806]
    - [learner_rollouts, 1804.493878, 62053.99432, 1000]
    - [learner_rollouts, 1927.158708, 64380.04117, 1000]
    - [learner_rollouts, 597.5844768, 16568.06172, 238]
    - [learner_rollouts, 2016.74897, 64396.19251, 1000]
    - [learner_rollouts, 1879.106718, 63046.18041, 1000]
    - [learner_rollouts, 2127.755115, 65214.47808, 1000]
    - [learner_rollouts, 221.1902551, 10481.01537, 196]
    - [learner_rollouts, 276.1996112, 10916.31204, 187]
    - [learner_rollouts, 2079.296957, 64931.12187, 1000]
    - [learner_rollouts, 2154.723975, 66218.82017, 1000]
    - [learner_rollouts, 2193.852066, 66861.3893, 1000]
    - [learner_rollouts, 1672.394738, 50356.69288, 751]
    - [learner_rollouts, 1705.884529, 60519.09509, 1000]
    - [learner_rollouts, 1185.684464, 41543.14005, 637]
    - [learner_rollouts, 1682.676755, 60111.03165, 1000]
    - [learner_rollouts, 1165.652442, 41430.82278, 666]
    - [learner_rollouts, 903.3021272, 22971.9981, 314]
    - [learner_rollouts, 2282.087729, 67932.14403, 1000]
    - [learner_rollouts, 990.7440347, 29225.83388, 441]
    - [learner_rollouts, 153.7382458, 5931.492605, 102]
    - [learner_rollouts, 2160.825622, 66789.39039, 1000]
wasserstein:
  w1: 0.7083574732
  w2: 0.7765081092
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 23029
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 20.32570792

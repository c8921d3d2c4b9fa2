# treward evaluate --reward /work/main/runs/results_walker2d_standard_v2/irl_manual/reward.yaml --policy /work/main/runs/results_walker2d_standard_v2/irl_manual/policy.bin --bag runs/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 179.9*rootx_vel + 118.1*rootz + 149*rootz^2 + 18.66*rooty^2
reward_parameters: 4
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
  policy_file: /work/main/runs/results_walker2d_standard_v2/irl_manual/policy.bin
  pooled:
    episodes: 30
    return_mean: 582.7318377
    return_std: 405.1164648
    mean_x_velocity: -0.2071846342
    mean_length: 653.1666667
  std_of_seed_means: 25.77047682
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 597.9172863
        return_std: 451.5818266
        mean_x_velocity: -0.2236050723
        mean_length: 643.2
        returns: [105.4142145, 1159.546165, 30.43018505, 849.7598698, 592.7202885, 267.9574434, 862.8671441, 1236.691652, 914.8153256, -41.02942474]
        x_velocities: [-0.6508731523, 0.416910479, -0.9042887065, -0.1477682313, -0.02539342263, -0.6696153772, 0.03608153662, 0.2393459136, 0.6970401793, -1.227489941]
        lengths: [304, 820, 327, 1000, 610, 818, 835, 1000, 540, 178]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 603.8310605
        return_std: 324.3242717
        mean_x_velocity: -0.1242146048
        mean_length: 691.7
        returns: [776.0702008, 412.7711693, 437.948947, 4.760117299, 927.0827987, 221.8612508, 1092.058178, 579.9262801, 931.576169, 654.2554943]
        x_velocities: [0.03744833251, 0.5604888472, -0.1213373391, -0.9607529563, 0.1587067616, -0.7754895737, 0.09459343895, 0.1285374314, -0.02124435237, -0.3430966376]
        lengths: [750, 265, 500, 131, 802, 1000, 1000, 515, 954, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 546.4471664
        return_std: 425.7385565
        mean_x_velocity: -0.2737342257
        mean_length: 624.6
        returns: [1144.053196, 554.0277276, 1117.512466, 710.0053151, -34.34084502, 44.9538362, 1011.92384, 67.92586578, 562.2780032, 286.1322594]
        x_velocities: [0.146563902, -0.05675425386, 0.224187275, -0.2875165859, -1.128870963, -0.7053165113, 0.01449940105, -0.7575071437, -0.277472091, 0.09084471327]
        lengths: [1000, 589, 915, 1000, 261, 154, 1000, 283, 781, 263]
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
return_ratio: 0.1550886933
correlation:
  pearson: 0.87050281
  pearson_without_learner: 0.9729198405
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 131701.4197, 1000]
    - [expert_policy_rollouts, 4048.83688, 132444.0392, 1000]
    - [expert_policy_rollouts, 4053.739877, 132774.8575, 1000]
    - [expert_policy_rollouts, 3987.177222, 131187.3903, 1000]
    - [expert_policy_rollouts, 4065.961421, 133299.4841, 1000]
    - [expert_policy_rollouts, 4028.249693, 131986.8798, 1000]
    - [expert_policy_rollouts, 3982.894051, 131407.1751, 1000]
    - [expert_policy_rollouts, 4002.251265, 131500.2847, 1000]
    - [expert_policy_rollouts, 4014.063106, 131848.7644, 1000]
    - [expert_policy_rollouts, 4052.409166, 132178.1936, 1000]
    - [expert_policy_rollouts, 3962.09528, 131029.9338, 1000]
    - [expert_policy_rollouts, 4063.423989, 132260.23, 1000]
    - [expert_policy_rollouts, 4010.436724, 132384.3609, 1000]
    - [expert_policy_rollouts, 3930.593707, 130863.4169, 1000]
    - [expert_policy_rollouts, 4070.143932, 132502.3558, 1000]
    - [expert_policy_rollouts, 4016.739864, 132023.9781, 1000]
    - [expert_policy_rollouts, 3961.943453, 130786.4699, 1000]
    - [expert_policy_rollouts, 4006.988812, 131798.9989, 1000]
    - [expert_policy_rollouts, 4045.281598, 132318.7934, 1000]
    - [expert_policy_rollouts, 4100.162949, 133395.8505, 1000]
    - [expert_policy_rollouts, 3956.858125, 131139.6748, 1000]
    - [expert_policy_rollouts, 4035.380463, 131515.3087, 1000]
    - [expert_policy_rollouts, 4046.900368, 132086.2488, 1000]
    - [expert_policy_rollouts, 4051.313586, 132618.4207, 1000]
    - [expert_policy_rollouts, 4014.125316, 131091.8568, 1000]
    - [expert_policy_rollouts, 4092.590881, 132658.7727, 1000]
    - [expert_policy_rollouts, 4025.654182, 132150.0478, 1000]
    - [expert_policy_rollouts, 4041.784137, 131834.3869, 1000]
    - [expert_policy_rollouts, 4029.548184, 131637.304, 1000]
    - [expert_policy_rollouts, 4052.981994, 131905.505, 1000]
    - [expert_policy_rollouts, 4033.013824, 131467.2657, 1000]
    - [expert_policy_rollouts, 4046.21099, 132146.7375, 1000]
    - [expert_policy_rollouts, 4001.231432, 131707.8175, 1000]
    - [expert_policy_rollouts, 4016.972984, 131557.5036, 1000]
    - [expert_policy_rollouts, 4044.068936, 132452.8429, 1000]
    - [expert_policy_rollouts, 3979.044438, 131437.1364, 1000]
    - [expert_policy_rollouts, 4005.635159, 131546.8109, 1000]
    - [expert_policy_rollouts, 4065.203026, 132841.2326, 1000]
    - [expert_policy_rollouts, 3986.72055, 131269.2074, 1000]
    - [expert_policy_rollouts, 4004.530761, 131422.3364, 1000]
    - [expert_policy_rollouts, 3989.665755, 131508.3875, 1000]
    - [expert_policy_rollouts, 4016.834086, 131001.447, 1000]
    - [expert_policy_rollouts, 4002.071921, 131373.6929, 1000]
    - [expert_policy_rollouts, 4096.994205, 133502.841, 1000]
    - [expert_policy_rollouts, 4064.99352, 132598.8531, 1000]
    - [expert_policy_rollouts, 4049.110631, 132383.5994, 1000]
    - [expert_policy_rollouts, 4070.198575, 132510.3565, 1000]
    - [expert_policy_rollouts, 3987.933218, 131607.0035, 1000]
    - [expert_policy_rollouts, 3994.965658, 131263.0647, 1000]
    - [expert_policy_rollouts, 4056.674163, 132049.4486, 1000]
    - [non_expert_policy_rollouts, 921.4675498, 86488.36837, 1000]
    - [non_expert_policy_rollouts, 865.7625897, 85798.49251, 1000]
    - [non_expert_policy_rollouts, 437.554603, 19901.96612, 205]
    - [non_expert_policy_rollouts, 473.4748301, 21022.52011, 222]
    - [non_expert_policy_rollouts, 439.155125, 20479.64303, 220]
    - [non_expert_policy_rollouts, 416.8191925, 18633.97013, 194]
    - [non_expert_policy_rollouts, 602.5635071, 35270.97218, 382]
    - [non_expert_policy_rollouts, 525.4675453, 24332.94679, 260]
    - [non_expert_policy_rollouts, 492.4750651, 24187.05545, 256]
    - [non_expert_policy_rollouts, 541.0231116, 24305.55828, 257]
    - [non_expert_policy_rollouts, 559.8146117, 31801.77221, 347]
    - [non_expert_policy_rollouts, 486.7595785, 21350.00387, 225]
    - [non_expert_policy_rollouts, 439.0445155, 20540.58764, 216]
    - [non_expert_policy_rollouts, 935.6186123, 86210.22926, 1000]
    - [non_expert_policy_rollouts, 465.3530736, 22672.76368, 245]
    - [non_expert_policy_rollouts, 563.7360668, 30360.09048, 325]
    - [non_expert_policy_rollouts, 559.3904968, 28850.00873, 309]
    - [non_expert_policy_rollouts, 414.3990001, 19511.51068, 209]
    - [non_expert_policy_rollouts, 922.4026161, 63179.67894, 704]
    - [non_expert_policy_rollouts, 456.2502769, 21496.88403, 224]
    - [non_expert_policy_rollouts, 555.0830107, 27017.48989, 286]
    - [non_expert_policy_rollouts, 463.1594766, 25681.46246, 283]
    - [non_expert_policy_rollouts, 655.7427145, 38798.91009, 427]
    - [non_expert_policy_rollouts, 434.9439196, 21159.53028, 224]
    - [non_expert_policy_rollouts, 464.298236, 20707.68601, 217]
    - [non_expert_policy_rollouts, 474.986821, 22311.63799, 236]
    - [non_expert_policy_rollouts, 963.3302749, 84194.49732, 1000]
    - [non_expert_policy_rollouts, 529.4518844, 23433.80495, 247]
    - [non_expert_policy_rollouts, 955.4920237, 86884.41439, 1000]
    - [non_expert_policy_rollouts, 444.0576196, 20425.2207, 213]
    - [non_expert_policy_rollouts, 618.4923495, 33676.85645, 364]
    - [non_expert_policy_rollouts, 428.2814685, 47408.38187, 558]
    - [non_expert_policy_rollouts, 423.2672609, 19932.92132, 211]
    - [non_expert_policy_rollouts, 377.0974599, 44598.7081, 540]
    - [non_expert_policy_rollouts, 475.3247696, 22072.56845, 229]
    - [non_expert_policy_rollouts, 158.731031, 23323.39086, 295]
    - [non_expert_policy_rollouts, 498.5260348, 26218.85091, 287]
    - [non_expert_policy_rollouts, 424.142768, 19613.12831, 202]
    - [non_expert_policy_rollouts, 500.4569409, 21737.51924, 227]
    - [non_expert_policy_rollouts, 896.3830018, 86195.85901, 1000]
    - [non_expert_policy_rollouts, 260.1765031, 30711.3121, 372]
    - [non_expert_policy_rollouts, 395.0778476, 18105.31672, 189]
    - [non_expert_policy_rollouts, 205.034844, 28795.67015, 357]
    - [non_expert_policy_rollouts, 614.0486083, 31775.9683, 344]
    - [non_expert_policy_rollouts, 440.7517883, 23352.7536, 256]
    - [non_expert_policy_rollouts, 546.5769145, 27233.97766, 289]
    - [non_expert_policy_rollouts, 62.52282019, 24015.45972, 331]
    - [non_expert_policy_rollouts, 415.6854769, 19719.54058, 212]
    - [non_expert_policy_rollouts, 588.0309025, 35593.70464, 393]
    - [non_expert_policy_rollouts, 450.2100922, 21461.42848, 222]
    - [learner_rollouts, 745.6164494, 97074.80885, 1000]
    - [learner_rollouts, 408.2823713, 74211.11685, 800]
    - [learner_rollouts, 1246.285194, 107578.5768, 1000]
    - [learner_rollouts, 562.0944827, 48018.00773, 516]
    - [learner_rollouts, 774.6673608, 98440.54159, 1000]
    - [learner_rollouts, -29.89648905, 11208.37259, 165]
    - [learner_rollouts, 537.682494, 95675.63971, 1000]
    - [learner_rollouts, 288.465634, 92179.13679, 1000]
    - [learner_rollouts, 400.9182631, 48527.01007, 513]
    - [learner_rollouts, 557.9486455, 93860.24757, 1000]
    - [learner_rollouts, -43.75291124, 24123.13601, 288]
    - [learner_rollouts, 1143.145744, 96740.02198, 928]
    - [learner_rollouts, 1121.45376, 104637.381, 1000]
    - [learner_rollouts, -6.583099833, 7940.684864, 101]
    - [learner_rollouts, 1165.004253, 101000.5739, 970]
    - [learner_rollouts, -41.28905486, 10113.57718, 137]
    - [learner_rollouts, 432.2169835, 94661.12031, 1000]
    - [learner_rollouts, 521.7715811, 72476.57232, 765]
    - [learner_rollouts, 874.4018818, 97323.98933, 1000]
    - [learner_rollouts, 248.3801355, 84889.25604, 937]
    - [learner_rollouts, 189.1694013, 35063.85387, 399]
    - [learner_rollouts, 143.8425391, 89241.25359, 1000]
    - [learner_rollouts, -38.67785394, 9094.332202, 135]
    - [learner_rollouts, 119.3626667, 32971.68873, 368]
    - [learner_rollouts, 622.2460369, 95973.45343, 1000]
    - [learner_rollouts, 622.3340308, 56461.85193, 559]
    - [learner_rollouts, 942.7384742, 100944.093, 1000]
    - [learner_rollouts, 1107.999006, 92161.24959, 886]
    - [learner_rollouts, 854.0626894, 97628.66259, 1000]
    - [learner_rollouts, 563.2853755, 64995.52214, 663]
    - [learner_rollouts, 408.2442134, 63164.94617, 648]
    - [learner_rollouts, 628.8651459, 76654.73574, 760]
    - [learner_rollouts, 478.6372782, 52519.24977, 546]
    - [learner_rollouts, 606.3967949, 74278.36962, 744]
    - [learner_rollouts, 480.0516969, 45891.36462, 430]
    - [learner_rollouts, 551.8554918, 67089.04809, 676]
    - [learner_rollouts, 1517.33751, 108606.5165, 970]
    - [learner_rollouts, 995.4451213, 101750.8203, 1000]
    - [learner_rollouts, 805.9597432, 56505.00589, 535]
    - [learner_rollouts, 640.3757032, 81887.11307, 838]
    - [learner_rollouts, 995.7967476, 101537.8079, 1000]
    - [learner_rollouts, 952.1977344, 101336.5305, 1000]
    - [learner_rollouts, 1050.240648, 101887.7893, 1000]
    - [learner_rollouts, 597.7016036, 91990.15219, 980]
    - [learner_rollouts, 847.0069407, 63778.18409, 634]
    - [learner_rollouts, 35.13398229, 14398.12043, 181]
    - [learner_rollouts, 40.47412688, 34569.23017, 416]
    - [learner_rollouts, 1072.221325, 101271.6195, 1000]
    - [learner_rollouts, 336.9397961, 50114.18397, 512]
    - [learner_rollouts, 298.3927033, 39104.00066, 422]
wasserstein:
  w1: 0.7740393497
  w2: 0.8231012679
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 19595
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 20.1007989

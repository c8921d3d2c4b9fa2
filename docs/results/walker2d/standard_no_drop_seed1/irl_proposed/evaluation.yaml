# treward evaluate --reward runs/exp/nodrop_s1/reward.yaml --policy runs/exp/nodrop_s1/policy.bin --bag runs/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 164.8*rootx_vel + 4.746*rootz_vel - 3.23*rooty_vel + 49.53*rootx_vel*rootz_vel + 6.274*rootx_vel*rooty_vel + 91.05*rootz_vel*rooty_vel + 469.7*rootx_vel*rootz_vel*rooty_vel - 19.01*foot_left_joint - 153.5*foot_left_joint*rootx_vel + 4.508*foot_joint + 0.2056*leg_joint_vel + 6.978*foot_joint*rootx_vel - 38.94*foot_joint*leg_joint_vel + 21.69*rootx_vel*leg_joint_vel - 235.9*foot_joint*rootx_vel*leg_joint_vel + 471.9*rootx_vel^2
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
  policy_file: runs/exp/nodrop_s1/policy.bin
  pooled:
    episodes: 30
    return_mean: 379.4592541
    return_std: 193.1716326
    mean_x_velocity: 1.021563427
    mean_length: 184.1333333
  std_of_seed_means: 30.5928619
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 393.2332059
        return_std: 236.924351
        mean_x_velocity: 1.059785704
        mean_length: 184
        returns: [131.3481583, 317.9299964, 295.9013709, 799.9214141, 629.7791604, 128.4986226, 751.5690697, 425.0567516, 204.6204755, 247.7070399]
        x_velocities: [0.3716203502, 0.5927799628, -0.01030293174, 2.033172854, 1.542506309, 0.3561357539, 2.095754841, 1.351470633, 1.180129784, 1.084589484]
        lengths: [96, 200, 300, 264, 248, 95, 243, 181, 94, 119]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 408.0911955
        return_std: 194.2512251
        mean_x_velocity: 1.042667574
        mean_length: 195.7
        returns: [583.3356219, 211.4410086, 534.8424893, 380.1914055, 268.768859, 356.3981467, 556.2673293, 208.5158261, 801.7286885, 179.4225804]
        x_velocities: [1.393725718, 1.252600143, 1.204137553, 0.4767265031, 1.320105969, 0.6608387947, 1.210429582, 0.5143923031, 2.051282701, 0.3424364763]
        lengths: [244, 94, 243, 258, 116, 215, 252, 138, 263, 134]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 337.0533609
        return_std: 123.5774363
        mean_x_velocity: 0.9622370036
        mean_length: 172.7
        returns: [188.6881069, 388.2898765, 267.2717275, 479.0134051, 497.9523746, 147.3988139, 197.1658408, 463.1059635, 412.4066362, 329.2408641]
        x_velocities: [0.4009615244, 1.54075922, 1.249083126, 0.6605424644, 1.077909079, 0.3938614837, 0.4859020992, 1.727060659, 1.613046673, 0.4732437069]
        lengths: [135, 153, 119, 289, 240, 106, 133, 170, 158, 224]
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
return_ratio: 0.1009895737
correlation:
  pearson: 0.9912643594
  pearson_without_learner: 0.9938205534
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 74620.327, 1000]
    - [expert_policy_rollouts, 4048.83688, 74861.761, 1000]
    - [expert_policy_rollouts, 4053.739877, 75068.27253, 1000]
    - [expert_policy_rollouts, 3987.177222, 73379.09191, 1000]
    - [expert_policy_rollouts, 4065.961421, 74843.33142, 1000]
    - [expert_policy_rollouts, 4028.249693, 74461.45082, 1000]
    - [expert_policy_rollouts, 3982.894051, 73281.01143, 1000]
    - [expert_policy_rollouts, 4002.251265, 73876.1008, 1000]
    - [expert_policy_rollouts, 4014.063106, 73820.97332, 1000]
    - [expert_policy_rollouts, 4052.409166, 75119.58205, 1000]
    - [expert_policy_rollouts, 3962.09528, 72623.07052, 1000]
    - [expert_policy_rollouts, 4063.423989, 75574.01637, 1000]
    - [expert_policy_rollouts, 4010.436724, 73976.42032, 1000]
    - [expert_policy_rollouts, 3930.593707, 72338.14387, 1000]
    - [expert_policy_rollouts, 4070.143932, 75371.34197, 1000]
    - [expert_policy_rollouts, 4016.739864, 73282.54347, 1000]
    - [expert_policy_rollouts, 3961.943453, 72687.30398, 1000]
    - [expert_policy_rollouts, 4006.988812, 73963.84508, 1000]
    - [expert_policy_rollouts, 4045.281598, 75091.21589, 1000]
    - [expert_policy_rollouts, 4100.162949, 76194.98641, 1000]
    - [expert_policy_rollouts, 3956.858125, 72782.81325, 1000]
    - [expert_policy_rollouts, 4035.380463, 74818.5142, 1000]
    - [expert_policy_rollouts, 4046.900368, 74867.34773, 1000]
    - [expert_policy_rollouts, 4051.313586, 74921.60896, 1000]
    - [expert_policy_rollouts, 4014.125316, 74433.4021, 1000]
    - [expert_policy_rollouts, 4092.590881, 76244.69246, 1000]
    - [expert_policy_rollouts, 4025.654182, 74362.45611, 1000]
    - [expert_policy_rollouts, 4041.784137, 74803.60736, 1000]
    - [expert_policy_rollouts, 4029.548184, 74771.65507, 1000]
    - [expert_policy_rollouts, 4052.981994, 75102.86081, 1000]
    - [expert_policy_rollouts, 4033.013824, 74921.84738, 1000]
    - [expert_policy_rollouts, 4046.21099, 74814.64497, 1000]
    - [expert_policy_rollouts, 4001.231432, 73591.44512, 1000]
    - [expert_policy_rollouts, 4016.972984, 74202.96716, 1000]
    - [expert_policy_rollouts, 4044.068936, 74681.52743, 1000]
    - [expert_policy_rollouts, 3979.044438, 72455.1159, 1000]
    - [expert_policy_rollouts, 4005.635159, 73959.68571, 1000]
    - [expert_policy_rollouts, 4065.203026, 75473.79562, 1000]
    - [expert_policy_rollouts, 3986.72055, 73102.34376, 1000]
    - [expert_policy_rollouts, 4004.530761, 74014.83652, 1000]
    - [expert_policy_rollouts, 3989.665755, 72796.76023, 1000]
    - [expert_policy_rollouts, 4016.834086, 74165.50015, 1000]
    - [expert_policy_rollouts, 4002.071921, 73640.20486, 1000]
    - [expert_policy_rollouts, 4096.994205, 76374.9971, 1000]
    - [expert_policy_rollouts, 4064.99352, 75377.14971, 1000]
    - [expert_policy_rollouts, 4049.110631, 75039.73878, 1000]
    - [expert_policy_rollouts, 4070.198575, 75766.34081, 1000]
    - [expert_policy_rollouts, 3987.933218, 72895.94542, 1000]
    - [expert_policy_rollouts, 3994.965658, 73806.88466, 1000]
    - [expert_policy_rollouts, 4056.674163, 75256.29891, 1000]
    - [non_expert_policy_rollouts, 921.4675498, -4291.977445, 1000]
    - [non_expert_policy_rollouts, 865.7625897, -4838.844112, 1000]
    - [non_expert_policy_rollouts, 437.554603, 3629.76954, 205]
    - [non_expert_policy_rollouts, 473.4748301, 3692.739659, 222]
    - [non_expert_policy_rollouts, 439.155125, 2967.33188, 220]
    - [non_expert_policy_rollouts, 416.8191925, 3631.000516, 194]
    - [non_expert_policy_rollouts, 602.5635071, 3176.656601, 382]
    - [non_expert_policy_rollouts, 525.4675453, 3876.419034, 260]
    - [non_expert_policy_rollouts, 492.4750651, 3367.573946, 256]
    - [non_expert_policy_rollouts, 541.0231116, 4169.715823, 257]
    - [non_expert_policy_rollouts, 559.8146117, 2375.311763, 347]
    - [non_expert_policy_rollouts, 486.7595785, 3919.433362, 225]
    - [non_expert_policy_rollouts, 439.0445155, 3311.867038, 216]
    - [non_expert_policy_rollouts, 935.6186123, -4550.580303, 1000]
    - [non_expert_policy_rollouts, 465.3530736, 2952.609733, 245]
    - [non_expert_policy_rollouts, 563.7360668, 3056.466355, 325]
    - [non_expert_policy_rollouts, 559.3904968, 3161.751923, 309]
    - [non_expert_policy_rollouts, 414.3990001, 2886.103924, 209]
    - [non_expert_policy_rollouts, 922.4026161, 2117.540851, 704]
    - [non_expert_policy_rollouts, 456.2502769, 3406.549673, 224]
    - [non_expert_policy_rollouts, 555.0830107, 3587.766784, 286]
    - [non_expert_policy_rollouts, 463.1594766, 1726.681786, 283]
    - [non_expert_policy_rollouts, 655.7427145, 2282.40736, 427]
    - [non_expert_policy_rollouts, 434.9439196, 2993.679192, 224]
    - [non_expert_policy_rollouts, 464.298236, 4014.906277, 217]
    - [non_expert_policy_rollouts, 474.986821, 3478.486913, 236]
    - [non_expert_policy_rollouts, 963.3302749, -4069.02794, 1000]
    - [non_expert_policy_rollouts, 529.4518844, 4133.003558, 247]
    - [non_expert_policy_rollouts, 955.4920237, -4188.035549, 1000]
    - [non_expert_policy_rollouts, 444.0576196, 3694.60249, 213]
    - [non_expert_policy_rollouts, 618.4923495, 3071.297937, 364]
    - [non_expert_policy_rollouts, 428.2814685, -2380.252429, 558]
    - [non_expert_policy_rollouts, 423.2672609, 3044.564881, 211]
    - [non_expert_policy_rollouts, 377.0974599, -2770.571975, 540]
    - [non_expert_policy_rollouts, 475.3247696, 3803.807333, 229]
    - [non_expert_policy_rollouts, 158.731031, -1352.261834, 295]
    - [non_expert_policy_rollouts, 498.5260348, 2873.301339, 287]
    - [non_expert_policy_rollouts, 424.142768, 3393.692831, 202]
    - [non_expert_policy_rollouts, 500.4569409, 3915.460875, 227]
    - [non_expert_policy_rollouts, 896.3830018, -4217.536916, 1000]
    - [non_expert_policy_rollouts, 260.1765031, -1846.481384, 372]
    - [non_expert_policy_rollouts, 395.0778476, 3140.295026, 189]
    - [non_expert_policy_rollouts, 205.034844, -1866.422985, 357]
    - [non_expert_policy_rollouts, 614.0486083, 3588.85411, 344]
    - [non_expert_policy_rollouts, 440.7517883, 3055.221297, 256]
    - [non_expert_policy_rollouts, 546.5769145, 3558.645921, 289]
    - [non_expert_policy_rollouts, 62.52282019, -2451.374748, 331]
    - [non_expert_policy_rollouts, 415.6854769, 2880.624859, 212]
    - [non_expert_policy_rollouts, 588.0309025, 2273.790641, 393]
    - [non_expert_policy_rollouts, 450.2100922, 3390.29649, 222]
    - [learner_rollouts, 134.7933507, 2224.097398, 97]
    - [learner_rollouts, 478.6039373, 7785.779717, 186]
    - [learner_rollouts, 133.7195728, 2227.112362, 97]
    - [learner_rollouts, 200.3893266, 2985.92738, 147]
    - [learner_rollouts, 593.4287582, 10100.55686, 207]
    - [learner_rollouts, 122.9280771, 1999.446282, 94]
    - [learner_rollouts, 285.5957354, 3998.0357, 241]
    - [learner_rollouts, 428.6621397, 7529.882747, 172]
    - [learner_rollouts, 365.5170014, 5792.556315, 213]
    - [learner_rollouts, 870.6175707, 15915.9945, 268]
    - [learner_rollouts, 127.1315522, 1989.325184, 96]
    - [learner_rollouts, 447.8370095, 7504.312852, 195]
    - [learner_rollouts, 1827.767669, 29363.13308, 646]
    - [learner_rollouts, 980.563081, 15264.32367, 435]
    - [learner_rollouts, 339.2496496, 5142.202314, 196]
    - [learner_rollouts, 168.3975883, 2669.804832, 114]
    - [learner_rollouts, 167.3865262, 2700.84151, 111]
    - [learner_rollouts, 451.8654034, 6860.650923, 222]
    - [learner_rollouts, 341.4946033, 4562.665888, 223]
    - [learner_rollouts, 442.3188535, 6940.976093, 214]
    - [learner_rollouts, 419.0143076, 5712.505853, 265]
    - [learner_rollouts, 238.5176977, 3941.040025, 116]
    - [learner_rollouts, 264.415865, 4242.111485, 115]
    - [learner_rollouts, 185.2692112, 2868.575537, 120]
    - [learner_rollouts, 694.3768103, 10651.65694, 308]
    - [learner_rollouts, 319.9186993, 4531.325258, 262]
    - [learner_rollouts, 279.7863083, 4753.822856, 122]
    - [learner_rollouts, 286.2174346, 4898.384418, 124]
    - [learner_rollouts, 247.5878328, 3998.383045, 119]
    - [learner_rollouts, 202.6663379, 3494.925741, 92]
    - [learner_rollouts, 277.9292003, 4797.982046, 123]
    - [learner_rollouts, 610.4185294, 11503.80341, 218]
    - [learner_rollouts, 278.3973644, 4008.852287, 142]
    - [learner_rollouts, 120.3104056, 1826.037287, 98]
    - [learner_rollouts, 280.7788787, 4449.548346, 134]
    - [learner_rollouts, 660.2550963, 9880.107302, 292]
    - [learner_rollouts, 253.9506914, 4199.774879, 113]
    - [learner_rollouts, 209.8426763, 3612.646991, 95]
    - [learner_rollouts, 210.1866855, 3597.259358, 95]
    - [learner_rollouts, 243.5662927, 4020.690426, 117]
    - [learner_rollouts, 196.6430841, 2494.144148, 136]
    - [learner_rollouts, 231.5395011, 3787.043488, 115]
    - [learner_rollouts, 122.9481817, 2025.758884, 93]
    - [learner_rollouts, 216.5107422, 3660.487041, 98]
    - [learner_rollouts, 746.3288324, 12281.90968, 261]
    - [learner_rollouts, 441.3734969, 7037.700073, 223]
    - [learner_rollouts, 482.3701498, 8236.34545, 178]
    - [learner_rollouts, 159.172215, 2607.099696, 107]
    - [learner_rollouts, 269.9235715, 4547.828342, 121]
    - [learner_rollouts, 320.2370073, 4550.965088, 200]
wasserstein:
  w1: 0.8080972235
  w2: 0.8616566758
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 5524
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 14.76612686

# treward evaluate --reward /work/main/runs/results_walker2d_standard_v2b/irl_random/reward.yaml --policy /work/main/runs/results_walker2d_standard_v2b/irl_random/policy.bin --bag runs/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: -19.87*thigh_left_joint + 21.45*thigh_joint*leg_left_joint - 24.91*leg_left_joint*leg_joint_vel + 128.6*rooty*leg_joint*rootz_vel - 890.6*rooty*rootx_vel*rootz_vel + 254.5*rooty*rootx_vel*leg_joint_vel + 31.6*thigh_joint*leg_joint*thigh_joint_vel - 50.78*thigh_joint*foot_joint*foot_left_joint_vel - 0.1031*thigh_joint*leg_left_joint*leg_joint_vel + 42.99*leg_joint*rootx_vel*foot_left_joint_vel + 62.15*leg_joint*thigh_left_joint_vel*foot_left_joint_vel + 356*foot_joint*leg_left_joint*rootz_vel + 53.95*foot_joint*leg_left_joint*leg_joint_vel - 214.7*leg_left_joint*rootx_vel*leg_joint_vel + 93.18*rootx_vel*thigh_joint_vel*leg_joint_vel + 13.2*leg_joint_vel*thigh_left_joint_vel^2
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
  policy_file: /work/main/runs/results_walker2d_standard_v2b/irl_random/policy.bin
  pooled:
    episodes: 30
    return_mean: 181.5458754
    return_std: 40.5576375
    mean_x_velocity: 0.4333583188
    mean_length: 127.2333333
  std_of_seed_means: 8.7576399
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 177.1140531
        return_std: 43.9154706
        mean_x_velocity: 0.4121351981
        mean_length: 125.4
        returns: [145.1252775, 173.330243, 193.290853, 177.7928027, 204.5706725, 273.6421064, 197.6925556, 132.7019426, 103.1877908, 169.8062874]
        x_velocities: [0.3227220371, 0.4357049962, 0.5372718373, 0.3922477439, 0.6398291707, 0.6925034214, 0.6508192869, 0.2321322424, -0.2490553555, 0.467176601]
        lengths: [110, 121, 126, 128, 125, 162, 120, 108, 138, 116]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 173.7461189
        return_std: 42.08096584
        mean_x_velocity: 0.3995046102
        mean_length: 124.4
        returns: [149.7988708, 105.6982484, 129.8222539, 202.9828202, 197.6758157, 191.0667069, 265.6431603, 175.4643348, 160.7040532, 158.6049249]
        x_velocities: [0.3408600941, -0.2308906205, 0.1944098252, 0.6949380507, 0.6370285211, 0.5825182894, 0.5940286628, 0.3741268963, 0.4133859244, 0.3946404584]
        lengths: [112, 138, 109, 120, 121, 121, 167, 128, 114, 114]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 193.7774542
        return_std: 31.70647984
        mean_x_velocity: 0.4884351481
        mean_length: 131.9
        returns: [235.3438646, 189.8936001, 187.1605355, 261.46083, 182.141541, 183.8718134, 141.8384193, 191.0571474, 198.1964902, 166.8103006]
        x_velocities: [0.1456229644, 0.5858305998, 0.5629825264, 0.6373610322, 0.5339627476, 0.5485731781, 0.304580703, 0.495815837, 0.6279508376, 0.4416710544]
        lengths: [206, 120, 120, 160, 119, 119, 109, 128, 122, 116]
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
return_ratio: 0.04831675698
correlation:
  pearson: 0.8518255828
  pearson_without_learner: 0.99195114
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 4680.220437, 1000]
    - [expert_policy_rollouts, 4048.83688, 4448.314184, 1000]
    - [expert_policy_rollouts, 4053.739877, 4792.778258, 1000]
    - [expert_policy_rollouts, 3987.177222, 4680.918535, 1000]
    - [expert_policy_rollouts, 4065.961421, 4510.976424, 1000]
    - [expert_policy_rollouts, 4028.249693, 4742.897162, 1000]
    - [expert_policy_rollouts, 3982.894051, 4524.919273, 1000]
    - [expert_policy_rollouts, 4002.251265, 4714.308686, 1000]
    - [expert_policy_rollouts, 4014.063106, 4601.3387, 1000]
    - [expert_policy_rollouts, 4052.409166, 4891.279857, 1000]
    - [expert_policy_rollouts, 3962.09528, 4505.930379, 1000]
    - [expert_policy_rollouts, 4063.423989, 5048.982639, 1000]
    - [expert_policy_rollouts, 4010.436724, 4684.364736, 1000]
    - [expert_policy_rollouts, 3930.593707, 4473.088989, 1000]
    - [expert_policy_rollouts, 4070.143932, 4745.473673, 1000]
    - [expert_policy_rollouts, 4016.739864, 4196.08832, 1000]
    - [expert_policy_rollouts, 3961.943453, 4637.955657, 1000]
    - [expert_policy_rollouts, 4006.988812, 4758.117036, 1000]
    - [expert_policy_rollouts, 4045.281598, 5089.240486, 1000]
    - [expert_policy_rollouts, 4100.162949, 4795.95605, 1000]
    - [expert_policy_rollouts, 3956.858125, 4600.728815, 1000]
    - [expert_policy_rollouts, 4035.380463, 4804.540425, 1000]
    - [expert_policy_rollouts, 4046.900368, 4952.232469, 1000]
    - [expert_policy_rollouts, 4051.313586, 4538.011, 1000]
    - [expert_policy_rollouts, 4014.125316, 5230.23693, 1000]
    - [expert_policy_rollouts, 4092.590881, 4909.225607, 1000]
    - [expert_policy_rollouts, 4025.654182, 4629.852012, 1000]
    - [expert_policy_rollouts, 4041.784137, 4893.188442, 1000]
    - [expert_policy_rollouts, 4029.548184, 4896.896129, 1000]
    - [expert_policy_rollouts, 4052.981994, 4662.424876, 1000]
    - [expert_policy_rollouts, 4033.013824, 5100.89474, 1000]
    - [expert_policy_rollouts, 4046.21099, 4619.919514, 1000]
    - [expert_policy_rollouts, 4001.231432, 4459.342852, 1000]
    - [expert_policy_rollouts, 4016.972984, 4792.020066, 1000]
    - [expert_policy_rollouts, 4044.068936, 4622.038189, 1000]
    - [expert_policy_rollouts, 3979.044438, 4460.206098, 1000]
    - [expert_policy_rollouts, 4005.635159, 4857.058185, 1000]
    - [expert_policy_rollouts, 4065.203026, 4777.134684, 1000]
    - [expert_policy_rollouts, 3986.72055, 4506.983797, 1000]
    - [expert_policy_rollouts, 4004.530761, 4891.638922, 1000]
    - [expert_policy_rollouts, 3989.665755, 4500.901601, 1000]
    - [expert_policy_rollouts, 4016.834086, 5038.413146, 1000]
    - [expert_policy_rollouts, 4002.071921, 4838.003909, 1000]
    - [expert_policy_rollouts, 4096.994205, 4990.00544, 1000]
    - [expert_policy_rollouts, 4064.99352, 4649.446594, 1000]
    - [expert_policy_rollouts, 4049.110631, 4823.527528, 1000]
    - [expert_policy_rollouts, 4070.198575, 4930.24396, 1000]
    - [expert_policy_rollouts, 3987.933218, 4480.20233, 1000]
    - [expert_policy_rollouts, 3994.965658, 4852.532555, 1000]
    - [expert_policy_rollouts, 4056.674163, 4570.868592, 1000]
    - [non_expert_policy_rollouts, 921.4675498, 531.5769973, 1000]
    - [non_expert_policy_rollouts, 865.7625897, 110.4151546, 1000]
    - [non_expert_policy_rollouts, 437.554603, 92.56949431, 205]
    - [non_expert_policy_rollouts, 473.4748301, 79.83869595, 222]
    - [non_expert_policy_rollouts, 439.155125, 85.52170137, 220]
    - [non_expert_policy_rollouts, 416.8191925, 169.5308429, 194]
    - [non_expert_policy_rollouts, 602.5635071, 215.4400666, 382]
    - [non_expert_policy_rollouts, 525.4675453, 157.3395799, 260]
    - [non_expert_policy_rollouts, 492.4750651, 132.7356234, 256]
    - [non_expert_policy_rollouts, 541.0231116, 124.337671, 257]
    - [non_expert_policy_rollouts, 559.8146117, -88.86925782, 347]
    - [non_expert_policy_rollouts, 486.7595785, 66.87573816, 225]
    - [non_expert_policy_rollouts, 439.0445155, 93.49903698, 216]
    - [non_expert_policy_rollouts, 935.6186123, 61.32769647, 1000]
    - [non_expert_policy_rollouts, 465.3530736, 8.027324981, 245]
    - [non_expert_policy_rollouts, 563.7360668, 150.2924708, 325]
    - [non_expert_policy_rollouts, 559.3904968, 68.55599911, 309]
    - [non_expert_policy_rollouts, 414.3990001, -91.03375789, 209]
    - [non_expert_policy_rollouts, 922.4026161, 187.1764585, 704]
    - [non_expert_policy_rollouts, 456.2502769, 187.0996765, 224]
    - [non_expert_policy_rollouts, 555.0830107, 118.3675104, 286]
    - [non_expert_policy_rollouts, 463.1594766, 90.93367298, 283]
    - [non_expert_policy_rollouts, 655.7427145, 109.7119007, 427]
    - [non_expert_policy_rollouts, 434.9439196, -78.59625089, 224]
    - [non_expert_policy_rollouts, 464.298236, -8.727765281, 217]
    - [non_expert_policy_rollouts, 474.986821, 126.2560533, 236]
    - [non_expert_policy_rollouts, 963.3302749, 2336.614303, 1000]
    - [non_expert_policy_rollouts, 529.4518844, 76.62579191, 247]
    - [non_expert_policy_rollouts, 955.4920237, 152.2962281, 1000]
    - [non_expert_policy_rollouts, 444.0576196, 151.9906037, 213]
    - [non_expert_policy_rollouts, 618.4923495, 112.9019529, 364]
    - [non_expert_policy_rollouts, 428.2814685, 603.8697273, 558]
    - [non_expert_policy_rollouts, 423.2672609, -93.61876626, 211]
    - [non_expert_policy_rollouts, 377.0974599, 159.0174704, 540]
    - [non_expert_policy_rollouts, 475.3247696, 135.0300777, 229]
    - [non_expert_policy_rollouts, 158.731031, 558.9081581, 295]
    - [non_expert_policy_rollouts, 498.5260348, 271.9371479, 287]
    - [non_expert_policy_rollouts, 424.142768, 129.1148831, 202]
    - [non_expert_policy_rollouts, 500.4569409, 89.90165675, 227]
    - [non_expert_policy_rollouts, 896.3830018, 129.7203516, 1000]
    - [non_expert_policy_rollouts, 260.1765031, 252.4693997, 372]
    - [non_expert_policy_rollouts, 395.0778476, 19.8567275, 189]
    - [non_expert_policy_rollouts, 205.034844, 219.7976821, 357]
    - [non_expert_policy_rollouts, 614.0486083, 80.10804957, 344]
    - [non_expert_policy_rollouts, 440.7517883, 100.7614823, 256]
    - [non_expert_policy_rollouts, 546.5769145, 151.8538599, 289]
    - [non_expert_policy_rollouts, 62.52282019, 314.4583493, 331]
    - [non_expert_policy_rollouts, 415.6854769, -27.94841415, 212]
    - [non_expert_policy_rollouts, 588.0309025, 131.0318947, 393]
    - [non_expert_policy_rollouts, 450.2100922, 123.5164272, 222]
    - [learner_rollouts, 192.2697173, 2126.352789, 122]
    - [learner_rollouts, 274.3241986, 2718.196461, 159]
    - [learner_rollouts, 186.3315781, 1932.105047, 121]
    - [learner_rollouts, 183.3402828, 2036.437293, 119]
    - [learner_rollouts, 199.1083273, 2056.880357, 122]
    - [learner_rollouts, 147.1239279, 1856.355057, 112]
    - [learner_rollouts, 302.2373617, 2956.256176, 171]
    - [learner_rollouts, 200.9651483, 2073.476536, 122]
    - [learner_rollouts, 216.8646382, 2201.348095, 145]
    - [learner_rollouts, 183.6835643, 2168.016872, 118]
    - [learner_rollouts, 206.093686, 2077.473408, 123]
    - [learner_rollouts, 176.0384119, 1997.678009, 118]
    - [learner_rollouts, 196.9757943, 2050.963395, 122]
    - [learner_rollouts, 170.7268648, 2156.38044, 116]
    - [learner_rollouts, 189.3800751, 2035.273304, 119]
    - [learner_rollouts, 415.1767138, 3886.498036, 236]
    - [learner_rollouts, 337.0284136, 3008.107284, 200]
    - [learner_rollouts, 196.89627, 2085.592478, 137]
    - [learner_rollouts, 242.5381409, 2437.760431, 155]
    - [learner_rollouts, 180.6142584, 2072.309305, 131]
    - [learner_rollouts, 184.41215, 2032.984886, 131]
    - [learner_rollouts, 181.4223234, 1974.838608, 118]
    - [learner_rollouts, 172.4350393, 2112.78016, 115]
    - [learner_rollouts, 192.5953746, 2087.687481, 122]
    - [learner_rollouts, 186.8879806, 2136.032311, 127]
    - [learner_rollouts, 157.2686038, 2096.273248, 113]
    - [learner_rollouts, 248.5795508, 2564.49599, 152]
    - [learner_rollouts, 202.979719, 2158.366771, 122]
    - [learner_rollouts, 177.5271185, 2048.162872, 118]
    - [learner_rollouts, 180.8118668, 1862.522552, 117]
    - [learner_rollouts, 259.7615681, 2622.778319, 154]
    - [learner_rollouts, 137.5389882, 1836.150596, 110]
    - [learner_rollouts, 195.9976295, 2049.202554, 120]
    - [learner_rollouts, 195.1628201, 2066.102184, 187]
    - [learner_rollouts, 169.2837094, 1974.450635, 115]
    - [learner_rollouts, 181.2490596, 2028.100877, 120]
    - [learner_rollouts, 207.3028224, 2170.124097, 122]
    - [learner_rollouts, 180.499231, 1986.71766, 117]
    - [learner_rollouts, 181.5018236, 2078.518846, 118]
    - [learner_rollouts, 193.2036174, 2131.405086, 132]
    - [learner_rollouts, 182.3954925, 2106.527756, 118]
    - [learner_rollouts, 182.9108969, 2100.652257, 129]
    - [learner_rollouts, 268.2593409, 2527.006923, 162]
    - [learner_rollouts, 178.4537296, 2108.01607, 117]
    - [learner_rollouts, 200.061595, 2204.097707, 132]
    - [learner_rollouts, 218.1532067, 2458.775617, 152]
    - [learner_rollouts, 167.3747096, 2009.939456, 116]
    - [learner_rollouts, 182.1607606, 2024.795588, 119]
    - [learner_rollouts, 206.8064767, 2240.551427, 123]
    - [learner_rollouts, 129.8170483, 1699.38285, 107]
wasserstein:
  w1: 1.05520046
  w2: 1.076788123
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 3817
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 13.40330999

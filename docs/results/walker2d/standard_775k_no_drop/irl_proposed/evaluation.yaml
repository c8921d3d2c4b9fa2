# treward evaluate --reward /work/main/runs/results_walker2d_775k_shipped/irl_proposed/reward.yaml --policy /work/main/runs/results_walker2d_775k_shipped/irl_proposed/policy.bin --bag runs/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 239.7*rootx_vel + 3.519*rootz_vel - 4.339*rooty_vel + 49.87*rootx_vel*rootz_vel + 8.163*rootx_vel*rooty_vel + 131.9*rootz_vel*rooty_vel + 645.3*rootx_vel*rootz_vel*rooty_vel - 28.67*foot_left_joint - 226.8*foot_left_joint*rootx_vel + 7.536*foot_joint + 0.2759*leg_joint_vel + 17.84*foot_joint*rootx_vel - 47.46*foot_joint*leg_joint_vel + 25.51*rootx_vel*leg_joint_vel - 324.8*foot_joint*rootx_vel*leg_joint_vel + 682.9*rootx_vel^2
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
  policy_file: /work/main/runs/results_walker2d_775k_shipped/irl_proposed/policy.bin
  pooled:
    episodes: 30
    return_mean: 242.7097033
    return_std: 121.7145772
    mean_x_velocity: 1.133680051
    mean_length: 111.6
  std_of_seed_means: 32.93109334
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 264.5801185
        return_std: 126.0702259
        mean_x_velocity: 1.196299629
        mean_length: 117.6
        returns: [332.1048742, 153.9931515, 170.9242955, 176.9622826, 480.9929327, 172.9896272, 168.479734, 176.5497353, 324.9632036, 487.8413487]
        x_velocities: [1.187832019, 1.172381343, 1.062536317, 1.0849426, 1.495257932, 1.112811996, 1.057778544, 1.104795467, 1.140779895, 1.543880175]
        lengths: [152, 71, 83, 85, 193, 82, 82, 84, 152, 192]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 196.1662232
        return_std: 56.21077047
        mean_x_velocity: 1.021219598
        mean_length: 98.1
        returns: [175.8311798, 324.170632, 155.2675223, 286.5064283, 187.5400728, 170.5850124, 173.5678291, 156.640684, 153.2272273, 178.3256442]
        x_velocities: [1.121526577, 1.163914708, 1.159860707, 1.034772016, 0.6478968427, 1.1091993, 1.069351784, 1.1491506, 1.161547465, 0.5949759784]
        lengths: [83, 150, 72, 141, 114, 81, 84, 73, 71, 112]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 267.3827681
        return_std: 148.7837075
        mean_x_velocity: 1.183520926
        mean_length: 119.1
        returns: [176.003855, 186.0265574, 334.4391572, 156.9337777, 626.6028581, 152.1226194, 334.3009513, 398.8677157, 157.4204631, 151.1097258]
        x_velocities: [1.123610642, 0.6344906426, 1.16059512, 1.183079292, 1.727578645, 1.146067295, 1.202287768, 1.335410479, 1.159904741, 1.162184635]
        lengths: [83, 114, 155, 72, 230, 71, 152, 171, 73, 70]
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
return_ratio: 0.06459494452
correlation:
  pearson: 0.9907339897
  pearson_without_learner: 0.9937555593
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 108044.8253, 1000]
    - [expert_policy_rollouts, 4048.83688, 108408.5835, 1000]
    - [expert_policy_rollouts, 4053.739877, 108708.2417, 1000]
    - [expert_policy_rollouts, 3987.177222, 106221.2301, 1000]
    - [expert_policy_rollouts, 4065.961421, 108497.2938, 1000]
    - [expert_policy_rollouts, 4028.249693, 107801.1547, 1000]
    - [expert_policy_rollouts, 3982.894051, 106100.8585, 1000]
    - [expert_policy_rollouts, 4002.251265, 106926.7038, 1000]
    - [expert_policy_rollouts, 4014.063106, 106943.1289, 1000]
    - [expert_policy_rollouts, 4052.409166, 108761.5527, 1000]
    - [expert_policy_rollouts, 3962.09528, 105150.5399, 1000]
    - [expert_policy_rollouts, 4063.423989, 109460.1529, 1000]
    - [expert_policy_rollouts, 4010.436724, 107124.6282, 1000]
    - [expert_policy_rollouts, 3930.593707, 104744.3083, 1000]
    - [expert_policy_rollouts, 4070.143932, 109180.2118, 1000]
    - [expert_policy_rollouts, 4016.739864, 106208.6641, 1000]
    - [expert_policy_rollouts, 3961.943453, 105193.5428, 1000]
    - [expert_policy_rollouts, 4006.988812, 107068.5292, 1000]
    - [expert_policy_rollouts, 4045.281598, 108704.4737, 1000]
    - [expert_policy_rollouts, 4100.162949, 110372.2951, 1000]
    - [expert_policy_rollouts, 3956.858125, 105380.7752, 1000]
    - [expert_policy_rollouts, 4035.380463, 108325.8193, 1000]
    - [expert_policy_rollouts, 4046.900368, 108402.8238, 1000]
    - [expert_policy_rollouts, 4051.313586, 108502.5119, 1000]
    - [expert_policy_rollouts, 4014.125316, 107737.4915, 1000]
    - [expert_policy_rollouts, 4092.590881, 110429.1924, 1000]
    - [expert_policy_rollouts, 4025.654182, 107688.1634, 1000]
    - [expert_policy_rollouts, 4041.784137, 108313.6769, 1000]
    - [expert_policy_rollouts, 4029.548184, 108262.8275, 1000]
    - [expert_policy_rollouts, 4052.981994, 108759.7103, 1000]
    - [expert_policy_rollouts, 4033.013824, 108452.202, 1000]
    - [expert_policy_rollouts, 4046.21099, 108339.1262, 1000]
    - [expert_policy_rollouts, 4001.231432, 106573.2865, 1000]
    - [expert_policy_rollouts, 4016.972984, 107407.0398, 1000]
    - [expert_policy_rollouts, 4044.068936, 108181.5525, 1000]
    - [expert_policy_rollouts, 3979.044438, 105005.8508, 1000]
    - [expert_policy_rollouts, 4005.635159, 107065.1704, 1000]
    - [expert_policy_rollouts, 4065.203026, 109255.1483, 1000]
    - [expert_policy_rollouts, 3986.72055, 105830.7092, 1000]
    - [expert_policy_rollouts, 4004.530761, 107123.4349, 1000]
    - [expert_policy_rollouts, 3989.665755, 105499.9901, 1000]
    - [expert_policy_rollouts, 4016.834086, 107368.14, 1000]
    - [expert_policy_rollouts, 4002.071921, 106671.2619, 1000]
    - [expert_policy_rollouts, 4096.994205, 110613.4096, 1000]
    - [expert_policy_rollouts, 4064.99352, 109143.1975, 1000]
    - [expert_policy_rollouts, 4049.110631, 108680.4712, 1000]
    - [expert_policy_rollouts, 4070.198575, 109742.7186, 1000]
    - [expert_policy_rollouts, 3987.933218, 105610.0328, 1000]
    - [expert_policy_rollouts, 3994.965658, 106832.887, 1000]
    - [expert_policy_rollouts, 4056.674163, 108960.1377, 1000]
    - [non_expert_policy_rollouts, 921.4675498, -6267.694808, 1000]
    - [non_expert_policy_rollouts, 865.7625897, -7078.564515, 1000]
    - [non_expert_policy_rollouts, 437.554603, 5365.960834, 205]
    - [non_expert_policy_rollouts, 473.4748301, 5461.476095, 222]
    - [non_expert_policy_rollouts, 439.155125, 4372.086372, 220]
    - [non_expert_policy_rollouts, 416.8191925, 5382.497703, 194]
    - [non_expert_policy_rollouts, 602.5635071, 4719.510651, 382]
    - [non_expert_policy_rollouts, 525.4675453, 5727.798019, 260]
    - [non_expert_policy_rollouts, 492.4750651, 4993.371793, 256]
    - [non_expert_policy_rollouts, 541.0231116, 6153.018876, 257]
    - [non_expert_policy_rollouts, 559.8146117, 3510.251706, 347]
    - [non_expert_policy_rollouts, 486.7595785, 5788.953181, 225]
    - [non_expert_policy_rollouts, 439.0445155, 4868.712072, 216]
    - [non_expert_policy_rollouts, 935.6186123, -6639.847982, 1000]
    - [non_expert_policy_rollouts, 465.3530736, 4347.647051, 245]
    - [non_expert_policy_rollouts, 563.7360668, 4550.005655, 325]
    - [non_expert_policy_rollouts, 559.3904968, 4694.935929, 309]
    - [non_expert_policy_rollouts, 414.3990001, 4247.37157, 209]
    - [non_expert_policy_rollouts, 922.4026161, 3161.321882, 704]
    - [non_expert_policy_rollouts, 456.2502769, 5055.50375, 224]
    - [non_expert_policy_rollouts, 555.0830107, 5328.660292, 286]
    - [non_expert_policy_rollouts, 463.1594766, 2535.443273, 283]
    - [non_expert_policy_rollouts, 655.7427145, 3390.644412, 427]
    - [non_expert_policy_rollouts, 434.9439196, 4411.449387, 224]
    - [non_expert_policy_rollouts, 464.298236, 5911.734864, 217]
    - [non_expert_policy_rollouts, 474.986821, 5162.286512, 236]
    - [non_expert_policy_rollouts, 963.3302749, -5943.143043, 1000]
    - [non_expert_policy_rollouts, 529.4518844, 6098.637958, 247]
    - [non_expert_policy_rollouts, 955.4920237, -6118.756047, 1000]
    - [non_expert_policy_rollouts, 444.0576196, 5459.065209, 213]
    - [non_expert_policy_rollouts, 618.4923495, 4576.916547, 364]
    - [non_expert_policy_rollouts, 428.2814685, -3523.372869, 558]
    - [non_expert_policy_rollouts, 423.2672609, 4478.443032, 211]
    - [non_expert_policy_rollouts, 377.0974599, -4046.665692, 540]
    - [non_expert_policy_rollouts, 475.3247696, 5641.896986, 229]
    - [non_expert_policy_rollouts, 158.731031, -2006.046234, 295]
    - [non_expert_policy_rollouts, 498.5260348, 4238.899325, 287]
    - [non_expert_policy_rollouts, 424.142768, 5038.994413, 202]
    - [non_expert_policy_rollouts, 500.4569409, 5797.328355, 227]
    - [non_expert_policy_rollouts, 896.3830018, -6164.548512, 1000]
    - [non_expert_policy_rollouts, 260.1765031, -2713.464803, 372]
    - [non_expert_policy_rollouts, 395.0778476, 4638.188369, 189]
    - [non_expert_policy_rollouts, 205.034844, -2743.135596, 357]
    - [non_expert_policy_rollouts, 614.0486083, 5307.116648, 344]
    - [non_expert_policy_rollouts, 440.7517883, 4526.151849, 256]
    - [non_expert_policy_rollouts, 546.5769145, 5278.921608, 289]
    - [non_expert_policy_rollouts, 62.52282019, -3580.4814, 331]
    - [non_expert_policy_rollouts, 415.6854769, 4242.299428, 212]
    - [non_expert_policy_rollouts, 588.0309025, 3346.705804, 393]
    - [non_expert_policy_rollouts, 450.2100922, 5033.700853, 222]
    - [learner_rollouts, 183.5500376, 4681.685869, 87]
    - [learner_rollouts, 266.0635202, 6353.98164, 136]
    - [learner_rollouts, 1728.322377, 44209.75131, 530]
    - [learner_rollouts, 173.8394232, 4501.770911, 83]
    - [learner_rollouts, 175.3983219, 4509.970719, 84]
    - [learner_rollouts, 157.0526063, 4258.874438, 73]
    - [learner_rollouts, 179.0158576, 4556.143754, 86]
    - [learner_rollouts, 158.1952261, 4274.502578, 73]
    - [learner_rollouts, 166.4314923, 4273.561394, 82]
    - [learner_rollouts, 173.574673, 4430.188017, 85]
    - [learner_rollouts, 175.02159, 4566.72816, 83]
    - [learner_rollouts, 170.5377008, 4437.751231, 82]
    - [learner_rollouts, 154.4383452, 4208.000883, 72]
    - [learner_rollouts, 170.91165, 4376.101871, 83]
    - [learner_rollouts, 172.1910147, 4465.063136, 84]
    - [learner_rollouts, 156.4737393, 4236.921682, 73]
    - [learner_rollouts, 172.454976, 4462.207198, 83]
    - [learner_rollouts, 176.2833342, 4525.822633, 84]
    - [learner_rollouts, 166.6322633, 4262.242001, 81]
    - [learner_rollouts, 174.9372463, 4519.582217, 83]
    - [learner_rollouts, 155.4578136, 4237.039486, 72]
    - [learner_rollouts, 167.9149497, 4300.892174, 82]
    - [learner_rollouts, 513.9449917, 12623.36163, 202]
    - [learner_rollouts, 156.6082858, 4225.797975, 73]
    - [learner_rollouts, 174.7196792, 4473.652583, 84]
    - [learner_rollouts, 499.5196596, 12218.58774, 199]
    - [learner_rollouts, 190.7805737, 4462.096183, 118]
    - [learner_rollouts, 172.3316171, 4460.743235, 83]
    - [learner_rollouts, 154.0403088, 4175.440932, 72]
    - [learner_rollouts, 526.7859532, 12948.47177, 205]
    - [learner_rollouts, 170.8572561, 4432.240538, 82]
    - [learner_rollouts, 1586.059856, 40647.12733, 493]
    - [learner_rollouts, 174.6633824, 4470.243659, 84]
    - [learner_rollouts, 178.2021522, 4570.089808, 85]
    - [learner_rollouts, 169.4155204, 4446.715537, 82]
    - [learner_rollouts, 167.1512059, 4344.339275, 82]
    - [learner_rollouts, 173.9338649, 4453.01425, 84]
    - [learner_rollouts, 178.0312446, 4581.817742, 84]
    - [learner_rollouts, 172.5315274, 4497.518931, 83]
    - [learner_rollouts, 173.0980584, 4296.478888, 85]
    - [learner_rollouts, 156.6258068, 4238.851609, 74]
    - [learner_rollouts, 165.990249, 4268.057478, 82]
    - [learner_rollouts, 173.2050084, 4510.809297, 82]
    - [learner_rollouts, 243.7929077, 5738.736611, 129]
    - [learner_rollouts, 262.0263456, 6268.049508, 133]
    - [learner_rollouts, 168.6122266, 4217.694752, 84]
    - [learner_rollouts, 152.8379705, 4173.928119, 71]
    - [learner_rollouts, 155.0977429, 4236.021173, 72]
    - [learner_rollouts, 174.5576604, 4534.558677, 83]
    - [learner_rollouts, 164.3881788, 4262.960906, 81]
wasserstein:
  w1: 0.88146696
  w2: 0.9489225885
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 3348
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 17.59528815

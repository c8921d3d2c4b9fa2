# treward evaluate --reward runs/exp/drop20_s1/reward.yaml --policy runs/exp/drop20_s1/policy.bin --bag runs/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 158*rootx_vel + 4.507*rootz_vel - 1.957*rooty_vel + 48.72*rootx_vel*rootz_vel + 4.045*rootx_vel*rooty_vel + 84.41*rootz_vel*rooty_vel + 455.1*rootx_vel*rootz_vel*rooty_vel - 13.42*foot_left_joint - 140.1*foot_left_joint*rootx_vel + 132.3*rootz - 1.846*thigh_joint_vel + 4.653*foot_left_joint_vel - 2.969*rootz*thigh_joint_vel + 13.62*rootz*foot_left_joint_vel - 13.84*thigh_joint_vel*foot_left_joint_vel - 38.78*rootz*thigh_joint_vel*foot_left_joint_vel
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
  policy_file: runs/exp/drop20_s1/policy.bin
  pooled:
    episodes: 30
    return_mean: 1657.321573
    return_std: 865.4838559
    mean_x_velocity: 0.8373131931
    mean_length: 809.1
  std_of_seed_means: 253.3741087
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1486.742573
        return_std: 947.4751674
        mean_x_velocity: 0.8729664192
        mean_length: 707.1
        returns: [423.0816781, 814.9264395, 2167.128024, 844.5375749, 2554.003095, 189.5679034, 2334.013168, 2322.82376, 2669.494588, 547.8494995]
        x_velocities: [0.3378629756, 0.1994049028, 1.17030183, 0.3390746083, 1.557042374, -0.09364238841, 1.337135791, 1.636821966, 1.672525515, 0.5731366186]
        lengths: [317, 681, 1000, 632, 1000, 210, 1000, 882, 1000, 349]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1469.710429
        return_std: 950.4214276
        mean_x_velocity: 0.5562989964
        mean_length: 767.5
        returns: [224.6832315, 2324.871254, 1878.910617, 2552.249879, 2408.337653, 2128.307218, 22.34907314, 1542.237064, 59.06120684, 1556.097093]
        x_velocities: [-0.2882683074, 1.32799244, 0.8819640357, 1.555340498, 1.411591014, 1.131371922, -0.8492321851, 0.5450877702, -0.7118312881, 0.5589740642]
        lengths: [317, 1000, 1000, 1000, 1000, 1000, 151, 1000, 207, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2015.511718
        return_std: 503.5687785
        mean_x_velocity: 1.082674164
        mean_length: 952.7
        returns: [1792.362174, 2175.961122, 2431.227653, 2450.34787, 2120.039436, 1971.077665, 714.1066142, 1739.516298, 2222.772009, 2537.706343]
        x_velocities: [0.7952312569, 1.179015561, 1.434300054, 1.453538469, 1.123225957, 0.9740261128, 0.357999858, 0.7426279723, 1.225970768, 1.540805627]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 527, 1000, 1000, 1000]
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
return_ratio: 0.4410808206
correlation:
  pearson: 0.9680473265
  pearson_without_learner: 0.9889213309
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 113499.9626, 1000]
    - [expert_policy_rollouts, 4048.83688, 113806.7717, 1000]
    - [expert_policy_rollouts, 4053.739877, 114033.1323, 1000]
    - [expert_policy_rollouts, 3987.177222, 112669.1188, 1000]
    - [expert_policy_rollouts, 4065.961421, 113832.2323, 1000]
    - [expert_policy_rollouts, 4028.249693, 113434.9115, 1000]
    - [expert_policy_rollouts, 3982.894051, 113216.957, 1000]
    - [expert_policy_rollouts, 4002.251265, 113021.7312, 1000]
    - [expert_policy_rollouts, 4014.063106, 113145.9183, 1000]
    - [expert_policy_rollouts, 4052.409166, 113554.0374, 1000]
    - [expert_policy_rollouts, 3962.09528, 112639.899, 1000]
    - [expert_policy_rollouts, 4063.423989, 113775.6508, 1000]
    - [expert_policy_rollouts, 4010.436724, 113502.4979, 1000]
    - [expert_policy_rollouts, 3930.593707, 112698.7062, 1000]
    - [expert_policy_rollouts, 4070.143932, 113757.7092, 1000]
    - [expert_policy_rollouts, 4016.739864, 113009.9349, 1000]
    - [expert_policy_rollouts, 3961.943453, 112466.4988, 1000]
    - [expert_policy_rollouts, 4006.988812, 113286.2028, 1000]
    - [expert_policy_rollouts, 4045.281598, 113699.4869, 1000]
    - [expert_policy_rollouts, 4100.162949, 114424.2146, 1000]
    - [expert_policy_rollouts, 3956.858125, 112861.6481, 1000]
    - [expert_policy_rollouts, 4035.380463, 113323.9198, 1000]
    - [expert_policy_rollouts, 4046.900368, 113237.0029, 1000]
    - [expert_policy_rollouts, 4051.313586, 113911.7247, 1000]
    - [expert_policy_rollouts, 4014.125316, 112838.3287, 1000]
    - [expert_policy_rollouts, 4092.590881, 114150.4791, 1000]
    - [expert_policy_rollouts, 4025.654182, 113642.7909, 1000]
    - [expert_policy_rollouts, 4041.784137, 113368.8288, 1000]
    - [expert_policy_rollouts, 4029.548184, 113147.7944, 1000]
    - [expert_policy_rollouts, 4052.981994, 113639.2579, 1000]
    - [expert_policy_rollouts, 4033.013824, 113341.0488, 1000]
    - [expert_policy_rollouts, 4046.21099, 113826.235, 1000]
    - [expert_policy_rollouts, 4001.231432, 113362.2437, 1000]
    - [expert_policy_rollouts, 4016.972984, 113208.9204, 1000]
    - [expert_policy_rollouts, 4044.068936, 113787.0966, 1000]
    - [expert_policy_rollouts, 3979.044438, 112263.6786, 1000]
    - [expert_policy_rollouts, 4005.635159, 112945.0657, 1000]
    - [expert_policy_rollouts, 4065.203026, 114127.2168, 1000]
    - [expert_policy_rollouts, 3986.72055, 112837.3056, 1000]
    - [expert_policy_rollouts, 4004.530761, 113103.5446, 1000]
    - [expert_policy_rollouts, 3989.665755, 112421.59, 1000]
    - [expert_policy_rollouts, 4016.834086, 112675.7362, 1000]
    - [expert_policy_rollouts, 4002.071921, 112650.7027, 1000]
    - [expert_policy_rollouts, 4096.994205, 114631.2213, 1000]
    - [expert_policy_rollouts, 4064.99352, 113950.2775, 1000]
    - [expert_policy_rollouts, 4049.110631, 113537.7038, 1000]
    - [expert_policy_rollouts, 4070.198575, 113966.1508, 1000]
    - [expert_policy_rollouts, 3987.933218, 112614.4651, 1000]
    - [expert_policy_rollouts, 3994.965658, 112949.8373, 1000]
    - [expert_policy_rollouts, 4056.674163, 113834.2508, 1000]
    - [non_expert_policy_rollouts, 921.4675498, 56910.17416, 1000]
    - [non_expert_policy_rollouts, 865.7625897, 56344.7103, 1000]
    - [non_expert_policy_rollouts, 437.554603, 14531.70507, 205]
    - [non_expert_policy_rollouts, 473.4748301, 15383.64263, 222]
    - [non_expert_policy_rollouts, 439.155125, 14696.08409, 220]
    - [non_expert_policy_rollouts, 416.8191925, 13833.44834, 194]
    - [non_expert_policy_rollouts, 602.5635071, 24849.62735, 382]
    - [non_expert_policy_rollouts, 525.4675453, 17615.21977, 260]
    - [non_expert_policy_rollouts, 492.4750651, 17532.47219, 256]
    - [non_expert_policy_rollouts, 541.0231116, 17337.98557, 257]
    - [non_expert_policy_rollouts, 559.8146117, 21956.56916, 347]
    - [non_expert_policy_rollouts, 486.7595785, 15614.4024, 225]
    - [non_expert_policy_rollouts, 439.0445155, 14874.70334, 216]
    - [non_expert_policy_rollouts, 935.6186123, 56871.48963, 1000]
    - [non_expert_policy_rollouts, 465.3530736, 16065.18788, 245]
    - [non_expert_policy_rollouts, 563.7360668, 21481.05278, 325]
    - [non_expert_policy_rollouts, 559.3904968, 20413.90531, 309]
    - [non_expert_policy_rollouts, 414.3990001, 13917.88282, 209]
    - [non_expert_policy_rollouts, 922.4026161, 43265.57268, 704]
    - [non_expert_policy_rollouts, 456.2502769, 15634.26583, 224]
    - [non_expert_policy_rollouts, 555.0830107, 19182.47499, 286]
    - [non_expert_policy_rollouts, 463.1594766, 17805.7196, 283]
    - [non_expert_policy_rollouts, 655.7427145, 26802.86454, 427]
    - [non_expert_policy_rollouts, 434.9439196, 15038.31653, 224]
    - [non_expert_policy_rollouts, 464.298236, 15060.90357, 217]
    - [non_expert_policy_rollouts, 474.986821, 16252.05041, 236]
    - [non_expert_policy_rollouts, 963.3302749, 55854.14476, 1000]
    - [non_expert_policy_rollouts, 529.4518844, 16928.80681, 247]
    - [non_expert_policy_rollouts, 955.4920237, 57242.87181, 1000]
    - [non_expert_policy_rollouts, 444.0576196, 15005.03597, 213]
    - [non_expert_policy_rollouts, 618.4923495, 23714.75082, 364]
    - [non_expert_policy_rollouts, 428.2814685, 31442.94342, 558]
    - [non_expert_policy_rollouts, 423.2672609, 14214.33106, 211]
    - [non_expert_policy_rollouts, 377.0974599, 29419.76107, 540]
    - [non_expert_policy_rollouts, 475.3247696, 16074.55253, 229]
    - [non_expert_policy_rollouts, 158.731031, 15516.93678, 295]
    - [non_expert_policy_rollouts, 498.5260348, 18514.99381, 287]
    - [non_expert_policy_rollouts, 424.142768, 14328.29993, 202]
    - [non_expert_policy_rollouts, 500.4569409, 15672.42975, 227]
    - [non_expert_policy_rollouts, 896.3830018, 57088.15277, 1000]
    - [non_expert_policy_rollouts, 260.1765031, 20296.65751, 372]
    - [non_expert_policy_rollouts, 395.0778476, 13056.91692, 189]
    - [non_expert_policy_rollouts, 205.034844, 19252.1197, 357]
    - [non_expert_policy_rollouts, 614.0486083, 22575.89145, 344]
    - [non_expert_policy_rollouts, 440.7517883, 16803.35957, 256]
    - [non_expert_policy_rollouts, 546.5769145, 19433.9559, 289]
    - [non_expert_policy_rollouts, 62.52282019, 16021.79821, 331]
    - [non_expert_policy_rollouts, 415.6854769, 14071.04985, 212]
    - [non_expert_policy_rollouts, 588.0309025, 24484.08437, 393]
    - [non_expert_policy_rollouts, 450.2100922, 15594.98571, 222]
    - [learner_rollouts, 2104.748974, 86412.08753, 1000]
    - [learner_rollouts, 800.5689443, 42274.1616, 565]
    - [learner_rollouts, 1971.231169, 85613.04705, 1000]
    - [learner_rollouts, 49.98150466, 12399.8654, 216]
    - [learner_rollouts, 2376.451039, 90522.51586, 999]
    - [learner_rollouts, 60.0977169, 15090.17172, 271]
    - [learner_rollouts, 473.5011093, 26789.45267, 356]
    - [learner_rollouts, 2482.716441, 93303.63214, 1000]
    - [learner_rollouts, 20.17247256, 6882.655171, 130]
    - [learner_rollouts, 1962.93182, 81215.46077, 952]
    - [learner_rollouts, 502.5604851, 24591.05347, 321]
    - [learner_rollouts, 2299.788417, 88126.84562, 1000]
    - [learner_rollouts, 2315.119901, 89379.46543, 1000]
    - [learner_rollouts, 2470.410571, 92787.26818, 1000]
    - [learner_rollouts, 11.23405674, 3787.574807, 73]
    - [learner_rollouts, 2560.952243, 93728.6246, 1000]
    - [learner_rollouts, 200.5440254, 12815.86007, 197]
    - [learner_rollouts, 35.98337534, 15159.00291, 266]
    - [learner_rollouts, 1224.438706, 58146.31798, 762]
    - [learner_rollouts, 1617.234619, 79753.13692, 1000]
    - [learner_rollouts, 1463.572663, 76843.87546, 1000]
    - [learner_rollouts, 2511.405543, 93235.09146, 1000]
    - [learner_rollouts, 1860.010038, 82726.36597, 1000]
    - [learner_rollouts, 1785.59721, 83264.45702, 1000]
    - [learner_rollouts, 670.7086943, 35360.76869, 477]
    - [learner_rollouts, 14.41506291, 3624.167474, 68]
    - [learner_rollouts, 2190.251614, 81388.35565, 940]
    - [learner_rollouts, 2443.560798, 92151.03637, 1000]
    - [learner_rollouts, 1803.841856, 73031.27111, 859]
    - [learner_rollouts, 2804.015532, 96902.17057, 1000]
    - [learner_rollouts, 1919.64136, 83582.22489, 1000]
    - [learner_rollouts, 2226.953068, 87371.70274, 1000]
    - [learner_rollouts, 2038.414749, 84394.62297, 1000]
    - [learner_rollouts, 2000.533986, 85742.52867, 1000]
    - [learner_rollouts, 2079.975282, 84785.93494, 1000]
    - [learner_rollouts, 2551.433072, 92592.0481, 1000]
    - [learner_rollouts, 1317.45392, 53647.95528, 627]
    - [learner_rollouts, 239.1888741, 19043.80211, 284]
    - [learner_rollouts, 2384.638527, 91135.43042, 1000]
    - [learner_rollouts, 2633.321677, 94396.92223, 1000]
    - [learner_rollouts, 2298.53469, 90550.02923, 1000]
    - [learner_rollouts, 2685.349636, 90269.96063, 959]
    - [learner_rollouts, 2300.3824, 90550.14724, 1000]
    - [learner_rollouts, -150.291385, 17635.94945, 353]
    - [learner_rollouts, 100.8725766, 10378.09584, 170]
    - [learner_rollouts, 128.6566479, 13355.93767, 215]
    - [learner_rollouts, 23.99795419, 4026.095916, 73]
    - [learner_rollouts, 2010.646992, 83485.06411, 944]
    - [learner_rollouts, 2080.597049, 87093.99608, 1000]
    - [learner_rollouts, 1095.392732, 66062.18481, 1000]
wasserstein:
  w1: 0.6932497037
  w2: 0.7820513991
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 24273
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 20.52990998

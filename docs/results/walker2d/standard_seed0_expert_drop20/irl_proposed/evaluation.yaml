# treward evaluate --reward /work/main/runs/results_walker2d_noterm_drop20/irl_proposed/reward.yaml --policy /work/main/runs/results_walker2d_noterm_drop20/irl_proposed/policy.bin --bag runs/walker2d_demo_noterm.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: -105.5*thigh_joint - 36.13*foot_left_joint + 203.5*rootx_vel + 130.3*thigh_joint*foot_left_joint - 746.5*thigh_joint*rootx_vel - 368.6*foot_left_joint*rootx_vel + 1701*thigh_joint*foot_left_joint*rootx_vel + 139.1*rootz - 2.986*rooty - 253.6*rootz*rooty + 466.1*rootz*rootx_vel - 789.7*rooty*rootx_vel - 4484*rootz*rooty*rootx_vel + 13.54*foot_joint + 64.22*foot_joint^2 - 95.35*rootz*foot_left_joint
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
  policy_file: /work/main/runs/results_walker2d_noterm_drop20/irl_proposed/policy.bin
  pooled:
    episodes: 30
    return_mean: 337.4337483
    return_std: 111.5910796
    mean_x_velocity: 0.5215252735
    mean_length: 218.7333333
  std_of_seed_means: 12.51432968
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 331.8770322
        return_std: 96.50440662
        mean_x_velocity: 0.4760829938
        mean_length: 223.3
        returns: [357.8435058, 359.7040863, 205.7892039, 428.022584, 348.0490814, 478.0831064, 186.0299896, 426.2397277, 317.6493861, 211.3596503]
        x_velocities: [0.50022426, 0.4711342645, 0.4124964006, 0.940334596, 0.3897310419, 0.6346833324, 0.3133426176, 0.5816538188, 0.2012987061, 0.3159309006]
        lengths: [239, 245, 146, 221, 251, 293, 142, 270, 265, 161]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 354.7639052
        return_std: 94.06782786
        mean_x_velocity: 0.5665012278
        mean_length: 224.7
        returns: [169.1011953, 307.9617046, 468.7427972, 285.8335446, 519.9178643, 347.8369527, 331.1978804, 430.5737782, 333.443035, 353.0302999]
        x_velocities: [0.3037897935, 0.4419064314, 0.7921568983, 0.4995060089, 0.5690685566, 0.5217893197, 0.6928515857, 0.6719582011, 0.6538231844, 0.5181622989]
        lengths: [130, 214, 262, 191, 332, 229, 196, 258, 202, 233]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 325.6603075
        return_std: 136.8430672
        mean_x_velocity: 0.5219915988
        mean_length: 208.2
        returns: [280.0442877, 192.7051398, 349.7255199, 139.3670447, 326.9585746, 221.4911683, 211.5984624, 461.3301945, 515.7088989, 557.6737843]
        x_velocities: [0.4243365072, 0.3413168393, 0.5784170732, 0.1942115169, 0.4559139766, 0.5304445333, 0.4522715662, 0.5010854381, 0.688332487, 1.05358605]
        lengths: [197, 144, 222, 117, 225, 145, 146, 308, 306, 272]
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
  return_mean: 3556.460109
  return_std: 750.3027981
expert_reference: expert_demos
expert_return: 3556.460109
return_ratio: 0.09487910393
correlation:
  pearson: 0.9946987811
  pearson_without_learner: 0.9995254412
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 205640.8554, 1000]
    - [expert_policy_rollouts, 4048.83688, 208169.5464, 1000]
    - [expert_policy_rollouts, 4053.739877, 206510.3038, 1000]
    - [expert_policy_rollouts, 3987.177222, 202913.0672, 1000]
    - [expert_policy_rollouts, 4065.961421, 208477.4186, 1000]
    - [expert_policy_rollouts, 4028.249693, 205745.9189, 1000]
    - [expert_policy_rollouts, 3982.894051, 204215.5368, 1000]
    - [expert_policy_rollouts, 4002.251265, 203750.194, 1000]
    - [expert_policy_rollouts, 4014.063106, 206174.2547, 1000]
    - [expert_policy_rollouts, 4052.409166, 205509.0092, 1000]
    - [expert_policy_rollouts, 3962.09528, 202046.6979, 1000]
    - [expert_policy_rollouts, 4063.423989, 206439.3658, 1000]
    - [expert_policy_rollouts, 4010.436724, 205636.3455, 1000]
    - [expert_policy_rollouts, 3930.593707, 203192.3803, 1000]
    - [expert_policy_rollouts, 4070.143932, 208446.5798, 1000]
    - [expert_policy_rollouts, 4016.739864, 206161.813, 1000]
    - [expert_policy_rollouts, 3961.943453, 201988.5101, 1000]
    - [expert_policy_rollouts, 4006.988812, 203864.5117, 1000]
    - [expert_policy_rollouts, 4045.281598, 205539.7265, 1000]
    - [expert_policy_rollouts, 4100.162949, 209932.3844, 1000]
    - [expert_policy_rollouts, 3956.858125, 203468.3365, 1000]
    - [expert_policy_rollouts, 4035.380463, 204967.9892, 1000]
    - [expert_policy_rollouts, 4046.900368, 205281.7605, 1000]
    - [expert_policy_rollouts, 4051.313586, 207617.7052, 1000]
    - [expert_policy_rollouts, 4014.125316, 202139.8581, 1000]
    - [expert_policy_rollouts, 4092.590881, 209684.9465, 1000]
    - [expert_policy_rollouts, 4025.654182, 205984.3191, 1000]
    - [expert_policy_rollouts, 4041.784137, 205382.2056, 1000]
    - [expert_policy_rollouts, 4029.548184, 204350.3262, 1000]
    - [expert_policy_rollouts, 4052.981994, 206674.7112, 1000]
    - [expert_policy_rollouts, 4033.013824, 203683.2152, 1000]
    - [expert_policy_rollouts, 4046.21099, 207189.6685, 1000]
    - [expert_policy_rollouts, 4001.231432, 204562.1119, 1000]
    - [expert_policy_rollouts, 4016.972984, 204101.4394, 1000]
    - [expert_policy_rollouts, 4044.068936, 207635.6219, 1000]
    - [expert_policy_rollouts, 3979.044438, 202980.8848, 1000]
    - [expert_policy_rollouts, 4005.635159, 203223.8328, 1000]
    - [expert_policy_rollouts, 4065.203026, 207047.1, 1000]
    - [expert_policy_rollouts, 3986.72055, 204137.0378, 1000]
    - [expert_policy_rollouts, 4004.530761, 203490.1551, 1000]
    - [expert_policy_rollouts, 3989.665755, 202943.5625, 1000]
    - [expert_policy_rollouts, 4016.834086, 202283.2991, 1000]
    - [expert_policy_rollouts, 4002.071921, 203463.7173, 1000]
    - [expert_policy_rollouts, 4096.994205, 209541.8326, 1000]
    - [expert_policy_rollouts, 4064.99352, 207692.8121, 1000]
    - [expert_policy_rollouts, 4049.110631, 207132.5865, 1000]
    - [expert_policy_rollouts, 4070.198575, 207316.919, 1000]
    - [expert_policy_rollouts, 3987.933218, 203548.338, 1000]
    - [expert_policy_rollouts, 3994.965658, 202947.5385, 1000]
    - [expert_policy_rollouts, 4056.674163, 206169.8953, 1000]
    - [non_expert_policy_rollouts, 921.4675498, 50090.20931, 1000]
    - [non_expert_policy_rollouts, 865.7625897, 49444.31778, 1000]
    - [non_expert_policy_rollouts, 437.554603, 18202.59349, 205]
    - [non_expert_policy_rollouts, 473.4748301, 18564.58602, 222]
    - [non_expert_policy_rollouts, 439.155125, 17107.62022, 220]
    - [non_expert_policy_rollouts, 416.8191925, 18017.3425, 194]
    - [non_expert_policy_rollouts, 602.5635071, 28705.48792, 382]
    - [non_expert_policy_rollouts, 525.4675453, 21317.0491, 260]
    - [non_expert_policy_rollouts, 492.4750651, 21258.57212, 256]
    - [non_expert_policy_rollouts, 541.0231116, 21661.44034, 257]
    - [non_expert_policy_rollouts, 559.8146117, 24001.15555, 347]
    - [non_expert_policy_rollouts, 486.7595785, 19343.335, 225]
    - [non_expert_policy_rollouts, 439.0445155, 17835.11429, 216]
    - [non_expert_policy_rollouts, 935.6186123, 51991.05016, 1000]
    - [non_expert_policy_rollouts, 465.3530736, 18956.02223, 245]
    - [non_expert_policy_rollouts, 563.7360668, 24846.43481, 325]
    - [non_expert_policy_rollouts, 559.3904968, 23229.87381, 309]
    - [non_expert_policy_rollouts, 414.3990001, 16788.28003, 209]
    - [non_expert_policy_rollouts, 922.4026161, 45860.93422, 704]
    - [non_expert_policy_rollouts, 456.2502769, 19446.39051, 224]
    - [non_expert_policy_rollouts, 555.0830107, 23342.98743, 286]
    - [non_expert_policy_rollouts, 463.1594766, 18429.11704, 283]
    - [non_expert_policy_rollouts, 655.7427145, 28526.06729, 427]
    - [non_expert_policy_rollouts, 434.9439196, 17969.75542, 224]
    - [non_expert_policy_rollouts, 464.298236, 19268.67745, 217]
    - [non_expert_policy_rollouts, 474.986821, 20622.37837, 236]
    - [non_expert_policy_rollouts, 963.3302749, 50105.43122, 1000]
    - [non_expert_policy_rollouts, 529.4518844, 20691.07829, 247]
    - [non_expert_policy_rollouts, 955.4920237, 51666.32516, 1000]
    - [non_expert_policy_rollouts, 444.0576196, 19222.00226, 213]
    - [non_expert_policy_rollouts, 618.4923495, 26287.41068, 364]
    - [non_expert_policy_rollouts, 428.2814685, 26089.96173, 558]
    - [non_expert_policy_rollouts, 423.2672609, 17111.76863, 211]
    - [non_expert_policy_rollouts, 377.0974599, 24646.74641, 540]
    - [non_expert_policy_rollouts, 475.3247696, 20905.6922, 229]
    - [non_expert_policy_rollouts, 158.731031, 12069.22866, 295]
    - [non_expert_policy_rollouts, 498.5260348, 20736.96708, 287]
    - [non_expert_policy_rollouts, 424.142768, 18108.46517, 202]
    - [non_expert_policy_rollouts, 500.4569409, 19813.04705, 227]
    - [non_expert_policy_rollouts, 896.3830018, 50940.25187, 1000]
    - [non_expert_policy_rollouts, 260.1765031, 16053.10572, 372]
    - [non_expert_policy_rollouts, 395.0778476, 16120.9361, 189]
    - [non_expert_policy_rollouts, 205.034844, 14905.71424, 357]
    - [non_expert_policy_rollouts, 614.0486083, 25639.66057, 344]
    - [non_expert_policy_rollouts, 440.7517883, 19419.61825, 256]
    - [non_expert_policy_rollouts, 546.5769145, 23854.33027, 289]
    - [non_expert_policy_rollouts, 62.52282019, 10252.94263, 331]
    - [non_expert_policy_rollouts, 415.6854769, 16932.51771, 212]
    - [non_expert_policy_rollouts, 588.0309025, 26328.3618, 393]
    - [non_expert_policy_rollouts, 450.2100922, 19203.81839, 222]
    - [learner_rollouts, 310.1128167, 30117.16595, 213]
    - [learner_rollouts, 245.0702661, 23011.99486, 147]
    - [learner_rollouts, 522.8696764, 48937.38199, 318]
    - [learner_rollouts, 449.1751772, 44886.21729, 275]
    - [learner_rollouts, 216.2337344, 20960.3098, 149]
    - [learner_rollouts, 470.7107971, 47699.51184, 297]
    - [learner_rollouts, 173.8076596, 16442.77857, 129]
    - [learner_rollouts, 452.9792828, 43278.05767, 257]
    - [learner_rollouts, 422.9363699, 41524.32716, 255]
    - [learner_rollouts, 370.0539629, 41475.03205, 308]
    - [learner_rollouts, 346.6950171, 39112.02043, 293]
    - [learner_rollouts, 529.7199889, 53024.41685, 356]
    - [learner_rollouts, 320.7832007, 32366.61088, 192]
    - [learner_rollouts, 482.0897015, 47995.23818, 288]
    - [learner_rollouts, 176.0397006, 18824.56029, 136]
    - [learner_rollouts, 199.2049957, 20754.37759, 145]
    - [learner_rollouts, 342.1600277, 33541.80204, 202]
    - [learner_rollouts, 441.7159902, 45278.85568, 280]
    - [learner_rollouts, 382.7695567, 36021.99073, 225]
    - [learner_rollouts, 510.8906411, 51549.49252, 318]
    - [learner_rollouts, 376.5474542, 34897.8614, 202]
    - [learner_rollouts, 433.0112843, 43783.85704, 270]
    - [learner_rollouts, 350.2946055, 36899.25663, 241]
    - [learner_rollouts, 233.9396519, 23274.27661, 159]
    - [learner_rollouts, 271.3723454, 27996.69736, 196]
    - [learner_rollouts, 369.7402624, 38463.68524, 238]
    - [learner_rollouts, 212.9393737, 20928.65698, 148]
    - [learner_rollouts, 340.1641808, 32796.68994, 198]
    - [learner_rollouts, 374.5982153, 34637.38781, 224]
    - [learner_rollouts, 396.4667774, 36156.67877, 203]
    - [learner_rollouts, 316.9012954, 31950.77855, 218]
    - [learner_rollouts, 447.5596817, 48459.78335, 325]
    - [learner_rollouts, 368.3082358, 36440.96994, 236]
    - [learner_rollouts, 317.8983217, 30417.52379, 200]
    - [learner_rollouts, 183.9643855, 17888.8371, 136]
    - [learner_rollouts, 343.6523852, 33866.59743, 212]
    - [learner_rollouts, 186.8235095, 18181.64919, 138]
    - [learner_rollouts, 339.0326719, 33763.72064, 216]
    - [learner_rollouts, 250.09486, 21452.93639, 153]
    - [learner_rollouts, 169.3678507, 15672.14187, 130]
    - [learner_rollouts, 232.3421339, 23429.09074, 161]
    - [learner_rollouts, 190.101844, 18965.43109, 130]
    - [learner_rollouts, 172.1337709, 16015.51667, 129]
    - [learner_rollouts, 213.4507094, 20448.20599, 147]
    - [learner_rollouts, 382.1704877, 37717.98976, 240]
    - [learner_rollouts, 374.4405345, 43327.11867, 323]
    - [learner_rollouts, 653.500751, 69741.09955, 471]
    - [learner_rollouts, 383.4036402, 35915.02398, 216]
    - [learner_rollouts, 208.9833621, 20790.97047, 146]
    - [learner_rollouts, 190.4549242, 19259.02025, 139]
wasserstein:
  w1: 0.737134964
  w2: 0.7866850029
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 6562
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 15.08171047

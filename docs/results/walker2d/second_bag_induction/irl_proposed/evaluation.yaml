# treward evaluate --reward runs/w2_second_bag_induction/reward.yaml --policy runs/w2_second_bag_induction/policy.bin --bag bags/walker2d_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 4.212*foot_joint + 166.8*rootx_vel + 0.746*leg_joint_vel + 11.98*foot_joint*rootx_vel - 32.24*foot_joint*leg_joint_vel + 21.25*rootx_vel*leg_joint_vel - 215.8*foot_joint*rootx_vel*leg_joint_vel - 2.743*rooty_vel - 47.04*foot_joint*rooty_vel + 5.565*rootx_vel*rooty_vel - 261.5*foot_joint*rootx_vel*rooty_vel - 20.16*foot_left_joint - 147.7*foot_left_joint*rootx_vel + 469.7*rootx_vel^2 - 511.3*foot_left_joint*rootx_vel^2 + 951.1*rootx_vel^3 - 49.32*rootz*leg_joint^2
reward_parameters: 17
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
  policy_file: runs/w2_second_bag_induction/policy.bin
  pooled:
    episodes: 30
    return_mean: 336.3937787
    return_std: 74.64612345
    mean_x_velocity: 1.390987047
    mean_length: 139.7
  std_of_seed_means: 9.896625819
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 327.5604497
        return_std: 51.67700709
        mean_x_velocity: 1.406962984
        mean_length: 135.6
        returns: [280.1589064, 355.1450111, 354.5927752, 361.9277335, 278.8744303, 384.067315, 286.3833978, 285.1033474, 266.7717459, 422.5798346]
        x_velocities: [1.226524282, 1.522192106, 1.500449201, 1.53404967, 1.216296865, 1.546771487, 1.472191279, 1.213101891, 1.226328482, 1.611724575]
        lengths: [126, 141, 142, 143, 126, 151, 116, 129, 120, 162]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 331.4086334
        return_std: 86.90069503
        mean_x_velocity: 1.329981973
        mean_length: 140.9
        returns: [434.6204928, 294.6051692, 283.9685318, 253.5802019, 430.8071569, 196.8241995, 397.997722, 276.1194383, 463.0446487, 282.5187731]
        x_velocities: [1.5449274, 1.304840019, 1.274823585, 1.189234623, 1.465133127, 1.075308923, 1.604446678, 1.229813519, 1.366013779, 1.245278072]
        lengths: [171, 128, 125, 116, 175, 95, 153, 124, 196, 126]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 350.2122531
        return_std: 78.7404456
        mean_x_velocity: 1.436016184
        mean_length: 142.6
        returns: [283.7693298, 278.0856787, 423.4239635, 398.8206486, 286.3521184, 467.3025847, 282.6205897, 398.3717417, 441.2855847, 242.0902909]
        x_velocities: [1.449597142, 1.264053081, 1.666247277, 1.576188207, 1.257780671, 1.516066262, 1.282390402, 1.524547593, 1.677628729, 1.145662477]
        lengths: [116, 123, 159, 155, 127, 186, 124, 158, 165, 113]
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
  return_mean: 3757.97561
  return_std: 845.6412371
expert_reference: expert_demos
expert_return: 3757.97561
return_ratio: 0.08951462532
correlation:
  pearson: 0.9887563149
  pearson_without_learner: 0.9941944241
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 94687.83319, 1000]
    - [expert_policy_rollouts, 4048.83688, 95058.98429, 1000]
    - [expert_policy_rollouts, 4053.739877, 95574.79959, 1000]
    - [expert_policy_rollouts, 3987.177222, 93072.84035, 1000]
    - [expert_policy_rollouts, 4065.961421, 95341.13885, 1000]
    - [expert_policy_rollouts, 4028.249693, 94617.69652, 1000]
    - [expert_policy_rollouts, 3982.894051, 92553.3212, 1000]
    - [expert_policy_rollouts, 4002.251265, 93709.15994, 1000]
    - [expert_policy_rollouts, 4014.063106, 93748.95751, 1000]
    - [expert_policy_rollouts, 4052.409166, 95759.66397, 1000]
    - [expert_policy_rollouts, 3962.09528, 91532.35822, 1000]
    - [expert_policy_rollouts, 4063.423989, 96640.89839, 1000]
    - [expert_policy_rollouts, 4010.436724, 93939.97733, 1000]
    - [expert_policy_rollouts, 3930.593707, 91141.51214, 1000]
    - [expert_policy_rollouts, 4070.143932, 96111.20594, 1000]
    - [expert_policy_rollouts, 4016.739864, 92726.60067, 1000]
    - [expert_policy_rollouts, 3961.943453, 91842.80295, 1000]
    - [expert_policy_rollouts, 4006.988812, 93717.86603, 1000]
    - [expert_policy_rollouts, 4045.281598, 95873.98885, 1000]
    - [expert_policy_rollouts, 4100.162949, 97312.83678, 1000]
    - [expert_policy_rollouts, 3956.858125, 91864.17556, 1000]
    - [expert_policy_rollouts, 4035.380463, 95148.64741, 1000]
    - [expert_policy_rollouts, 4046.900368, 95626.68355, 1000]
    - [expert_policy_rollouts, 4051.313586, 95216.19949, 1000]
    - [expert_policy_rollouts, 4014.125316, 95016.79945, 1000]
    - [expert_policy_rollouts, 4092.590881, 97461.6947, 1000]
    - [expert_policy_rollouts, 4025.654182, 94125.03313, 1000]
    - [expert_policy_rollouts, 4041.784137, 95354.14376, 1000]
    - [expert_policy_rollouts, 4029.548184, 95310.69912, 1000]
    - [expert_policy_rollouts, 4052.981994, 95361.01999, 1000]
    - [expert_policy_rollouts, 4033.013824, 95584.76762, 1000]
    - [expert_policy_rollouts, 4046.21099, 94880.63288, 1000]
    - [expert_policy_rollouts, 4001.231432, 92861.14575, 1000]
    - [expert_policy_rollouts, 4016.972984, 94220.42132, 1000]
    - [expert_policy_rollouts, 4044.068936, 94978.84948, 1000]
    - [expert_policy_rollouts, 3979.044438, 91707.19973, 1000]
    - [expert_policy_rollouts, 4005.635159, 93990.35803, 1000]
    - [expert_policy_rollouts, 4065.203026, 96007.63634, 1000]
    - [expert_policy_rollouts, 3986.72055, 92471.20252, 1000]
    - [expert_policy_rollouts, 4004.530761, 93884.47934, 1000]
    - [expert_policy_rollouts, 3989.665755, 92270.74511, 1000]
    - [expert_policy_rollouts, 4016.834086, 94465.5452, 1000]
    - [expert_policy_rollouts, 4002.071921, 93627.4827, 1000]
    - [expert_policy_rollouts, 4096.994205, 97594.14795, 1000]
    - [expert_policy_rollouts, 4064.99352, 95885.6604, 1000]
    - [expert_policy_rollouts, 4049.110631, 95701.65258, 1000]
    - [expert_policy_rollouts, 4070.198575, 96696.79242, 1000]
    - [expert_policy_rollouts, 3987.933218, 92261.31007, 1000]
    - [expert_policy_rollouts, 3994.965658, 93606.19111, 1000]
    - [expert_policy_rollouts, 4056.674163, 95551.22315, 1000]
    - [non_expert_demos, 637.7768632, 3548.287643, 1000]
    - [non_expert_demos, 1060.184176, 12559.7584, 1000]
    - [non_expert_demos, 1426.068846, 31809.94475, 1000]
    - [non_expert_demos, 874.5320589, 7833.582106, 1000]
    - [non_expert_demos, 706.3708035, 6339.776272, 1000]
    - [non_expert_demos, 944.2946878, 8556.981168, 1000]
    - [non_expert_demos, 767.8852687, 7849.44974, 1000]
    - [non_expert_demos, 754.2299345, 4434.886572, 1000]
    - [non_expert_demos, 695.3990971, 4968.744216, 1000]
    - [non_expert_demos, 1048.271995, 4805.354165, 1000]
    - [non_expert_demos, 791.9658636, 5925.045019, 1000]
    - [non_expert_demos, 1125.981199, 20656.68361, 1000]
    - [non_expert_demos, 921.024478, 6490.550648, 1000]
    - [non_expert_demos, 88.64664851, -8731.528344, 1000]
    - [non_expert_demos, 629.640747, 6187.180827, 1000]
    - [non_expert_demos, 1214.335485, 6120.955228, 1000]
    - [non_expert_demos, 916.0769181, -5776.721107, 1000]
    - [non_expert_demos, 1353.088535, 7724.844922, 1000]
    - [non_expert_demos, 701.1241979, 7144.388782, 1000]
    - [non_expert_demos, 559.0304141, 18132.23566, 1000]
    - [non_expert_demos, 583.2503592, 3447.916209, 1000]
    - [non_expert_demos, 502.1813656, -1259.1443, 1000]
    - [non_expert_demos, 1014.326157, 13675.28137, 1000]
    - [non_expert_demos, 1150.82898, 13068.47842, 1000]
    - [non_expert_demos, 911.0215211, -6000.355228, 1000]
    - [non_expert_demos, 908.1525391, 21658.98043, 1000]
    - [non_expert_demos, 565.3309964, 3530.79372, 1000]
    - [non_expert_demos, 793.051871, 7920.600888, 1000]
    - [non_expert_demos, 803.6180516, 6848.550478, 1000]
    - [non_expert_demos, 842.0524987, 6635.958394, 1000]
    - [non_expert_demos, 1070.653039, 10975.171, 1000]
    - [non_expert_demos, 976.4475132, 10731.91692, 1000]
    - [non_expert_demos, 937.022553, 5388.462026, 1000]
    - [non_expert_demos, 867.5024764, 13315.12178, 1000]
    - [non_expert_demos, 735.3838048, 8812.773899, 1000]
    - [non_expert_demos, 1004.253359, 10036.97024, 1000]
    - [non_expert_demos, 1106.532552, 18192.52229, 1000]
    - [non_expert_demos, 530.5193767, 7106.447297, 1000]
    - [non_expert_demos, 940.4194778, 4024.080225, 1000]
    - [non_expert_demos, 607.9962089, -5997.087298, 1000]
    - [non_expert_demos, 1129.796698, 12062.63044, 1000]
    - [non_expert_demos, 1126.581694, 19966.51976, 1000]
    - [non_expert_demos, 1032.778957, 12615.80494, 1000]
    - [non_expert_demos, 944.6373431, 16313.84427, 1000]
    - [non_expert_demos, 1258.248055, 16077.36899, 1000]
    - [non_expert_demos, 500.116603, 654.4686863, 1000]
    - [non_expert_demos, 859.5357006, -5945.261105, 1000]
    - [non_expert_demos, 1118.664563, 12430.16375, 1000]
    - [non_expert_demos, 1087.439585, 17782.18212, 1000]
    - [non_expert_demos, 825.7445709, 13638.81534, 1000]
    - [learner_rollouts, 376.6504628, 7848.320401, 147]
    - [learner_rollouts, 269.076689, 4769.082913, 127]
    - [learner_rollouts, 426.990654, 9713.545992, 180]
    - [learner_rollouts, 287.4394233, 5089.582447, 127]
    - [learner_rollouts, 278.4558211, 4993.504046, 124]
    - [learner_rollouts, 721.3400984, 14811.19656, 317]
    - [learner_rollouts, 255.5276602, 4611.210634, 118]
    - [learner_rollouts, 353.2946595, 7857.161485, 143]
    - [learner_rollouts, 275.1567987, 4848.04194, 127]
    - [learner_rollouts, 408.6004804, 8666.425044, 155]
    - [learner_rollouts, 269.8772745, 4724.582205, 130]
    - [learner_rollouts, 284.0586768, 5103.008121, 126]
    - [learner_rollouts, 244.411743, 5863.009242, 103]
    - [learner_rollouts, 264.2251382, 4701.55957, 119]
    - [learner_rollouts, 274.6895901, 4921.831008, 123]
    - [learner_rollouts, 287.9474857, 5134.485129, 127]
    - [learner_rollouts, 421.296884, 9106.016166, 156]
    - [learner_rollouts, 360.9867391, 8064.158093, 143]
    - [learner_rollouts, 288.9042087, 5138.858928, 128]
    - [learner_rollouts, 291.1145527, 5094.311913, 130]
    - [learner_rollouts, 447.3697527, 10676.62546, 175]
    - [learner_rollouts, 353.5776388, 7129.451158, 142]
    - [learner_rollouts, 278.0780433, 4947.325464, 126]
    - [learner_rollouts, 272.6931577, 4874.150004, 126]
    - [learner_rollouts, 359.4145562, 7369.663721, 143]
    - [learner_rollouts, 291.2275565, 5053.069799, 130]
    - [learner_rollouts, 277.0917244, 4866.035586, 127]
    - [learner_rollouts, 414.1898704, 8960.789539, 155]
    - [learner_rollouts, 361.4530021, 8112.020035, 151]
    - [learner_rollouts, 435.3749065, 9336.508667, 160]
    - [learner_rollouts, 290.5251803, 5124.374579, 129]
    - [learner_rollouts, 497.141983, 10585.88046, 210]
    - [learner_rollouts, 308.146903, 5509.743215, 133]
    - [learner_rollouts, 282.102448, 5116.666293, 125]
    - [learner_rollouts, 346.4698791, 6839.005599, 139]
    - [learner_rollouts, 278.7430944, 6046.220026, 127]
    - [learner_rollouts, 256.5256928, 4591.698626, 118]
    - [learner_rollouts, 367.9256001, 9222.86339, 154]
    - [learner_rollouts, 262.0851518, 4776.116498, 118]
    - [learner_rollouts, 284.7228631, 5100.98356, 125]
    - [learner_rollouts, 288.1524431, 6047.239687, 137]
    - [learner_rollouts, 426.3988645, 9122.732061, 159]
    - [learner_rollouts, 364.5218058, 8408.850816, 145]
    - [learner_rollouts, 336.3131673, 6660.376175, 137]
    - [learner_rollouts, 364.7705607, 7658.553144, 143]
    - [learner_rollouts, 344.0589991, 7388.474564, 141]
    - [learner_rollouts, 227.5310064, 4860.845272, 115]
    - [learner_rollouts, 239.049971, 5446.970399, 115]
    - [learner_rollouts, 455.6389795, 9847.787737, 167]
    - [learner_rollouts, 357.5808501, 7537.832552, 141]
wasserstein:
  w1: 0.7870146531
  w2: 0.841716314
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 4191
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 9.235847051

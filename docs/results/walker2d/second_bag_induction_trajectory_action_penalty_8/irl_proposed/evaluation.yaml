# treward evaluate --reward runs/w2_second_bag_induction_trajectory_action_penalty_8/reward.yaml --policy runs/w2_second_bag_induction_trajectory_action_penalty_8/policy.bin --bag bags/walker2d_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 3.789*foot_joint + 169.3*rootx_vel - 0.02768*leg_joint_vel + 9.693*foot_joint*rootx_vel - 40.44*foot_joint*leg_joint_vel + 24.04*rootx_vel*leg_joint_vel - 231.8*foot_joint*rootx_vel*leg_joint_vel - 2.189*rooty_vel - 50.26*foot_joint*rooty_vel + 8.466*rootx_vel*rooty_vel - 281*foot_joint*rootx_vel*rooty_vel - 21.53*foot_left_joint - 151.5*foot_left_joint*rootx_vel + 479*rootx_vel^2 - 520.1*foot_left_joint*rootx_vel^2 + 962.7*rootx_vel^3 + 199.8*foot_left_joint^2 + 192.2*foot_joint^2 + 24.51*thigh_joint_vel^2 - 104.2*rootz*thigh_left_joint + 22.97*foot_left_joint_vel^2 + 24.77*thigh_left_joint_vel^2 + 1151*rootz^2*rooty - 9.052*foot_left_joint*foot_left_joint_vel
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
  policy_file: runs/w2_second_bag_induction_trajectory_action_penalty_8/policy.bin
  pooled:
    episodes: 30
    return_mean: 226.1245965
    return_std: 154.345872
    mean_x_velocity: 0.3241724976
    mean_length: 183.8333333
  std_of_seed_means: 40.04352313
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 204.744658
        return_std: 151.3404396
        mean_x_velocity: 0.1954579759
        mean_length: 202.2
        returns: [302.599961, 191.6751566, 152.6445344, 189.8873908, -96.84724993, 513.1589975, 192.9336064, 342.0887989, 129.8085302, 129.4968538]
        x_velocities: [0.6644980753, 0.8272580348, -0.4175514877, 0.3679474311, -1.308289754, 1.5171731, 0.5089284152, -0.001008590537, -0.4637945388, 0.259419074]
        lengths: [182, 105, 263, 139, 312, 204, 128, 343, 243, 103]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 282.2282122
        return_std: 173.0386737
        mean_x_velocity: 0.4385572566
        mean_length: 196.5
        returns: [243.3228356, 157.1504555, 376.6932612, 147.6280704, 130.7451528, 236.275663, 206.395433, 127.0879534, 586.2050333, 610.7782643]
        x_velocities: [0.5615703024, 0.4571606132, 0.9637237773, 0.1646580149, 0.08260266244, 0.6658428698, 0.5894305865, -0.4995352572, 1.022854663, 0.377264334]
        lengths: [156, 108, 192, 127, 121, 142, 130, 255, 290, 444]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 191.4009192
        return_std: 117.5209858
        mean_x_velocity: 0.3385022602
        mean_length: 152.8
        returns: [208.983956, -16.18046264, 166.3861265, 261.0399441, 132.5163862, 479.5553538, 184.4722364, 167.648852, 145.9673527, 183.6194472]
        x_velocities: [0.5054255724, -1.057533427, 0.2720120976, 0.5194304603, 0.144538644, 1.033427521, 0.3484492355, 0.5540624112, 0.6060727121, 0.4591373759]
        lengths: [139, 272, 131, 172, 116, 236, 137, 108, 91, 126]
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
return_ratio: 0.06017191699
learned_return_gap: 133067.1698
correlation:
  pearson: 0.9588044504
  pearson_without_learner: 0.9716129007
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 154974.9232, 1000]
    - [expert_policy_rollouts, 4048.83688, 154733.5151, 1000]
    - [expert_policy_rollouts, 4053.739877, 155595.0571, 1000]
    - [expert_policy_rollouts, 3987.177222, 153033.8423, 1000]
    - [expert_policy_rollouts, 4065.961421, 154124.6646, 1000]
    - [expert_policy_rollouts, 4028.249693, 154547.7794, 1000]
    - [expert_policy_rollouts, 3982.894051, 152352.1125, 1000]
    - [expert_policy_rollouts, 4002.251265, 153564.5842, 1000]
    - [expert_policy_rollouts, 4014.063106, 153610.0925, 1000]
    - [expert_policy_rollouts, 4052.409166, 156147.4602, 1000]
    - [expert_policy_rollouts, 3962.09528, 151291.034, 1000]
    - [expert_policy_rollouts, 4063.423989, 157801.5127, 1000]
    - [expert_policy_rollouts, 4010.436724, 153953.558, 1000]
    - [expert_policy_rollouts, 3930.593707, 150666.4157, 1000]
    - [expert_policy_rollouts, 4070.143932, 156251.5915, 1000]
    - [expert_policy_rollouts, 4016.739864, 150875.7687, 1000]
    - [expert_policy_rollouts, 3961.943453, 151593.6566, 1000]
    - [expert_policy_rollouts, 4006.988812, 153753.832, 1000]
    - [expert_policy_rollouts, 4045.281598, 156530.7575, 1000]
    - [expert_policy_rollouts, 4100.162949, 156828.6028, 1000]
    - [expert_policy_rollouts, 3956.858125, 151175.4233, 1000]
    - [expert_policy_rollouts, 4035.380463, 155656.3421, 1000]
    - [expert_policy_rollouts, 4046.900368, 156103.1731, 1000]
    - [expert_policy_rollouts, 4051.313586, 154933.3113, 1000]
    - [expert_policy_rollouts, 4014.125316, 156305.8146, 1000]
    - [expert_policy_rollouts, 4092.590881, 158165.4139, 1000]
    - [expert_policy_rollouts, 4025.654182, 153805.466, 1000]
    - [expert_policy_rollouts, 4041.784137, 156162.5176, 1000]
    - [expert_policy_rollouts, 4029.548184, 156557.8635, 1000]
    - [expert_policy_rollouts, 4052.981994, 155467.9468, 1000]
    - [expert_policy_rollouts, 4033.013824, 156764.9926, 1000]
    - [expert_policy_rollouts, 4046.21099, 154604.8235, 1000]
    - [expert_policy_rollouts, 4001.231432, 152095.9876, 1000]
    - [expert_policy_rollouts, 4016.972984, 154514.113, 1000]
    - [expert_policy_rollouts, 4044.068936, 154805.9252, 1000]
    - [expert_policy_rollouts, 3979.044438, 151105.2236, 1000]
    - [expert_policy_rollouts, 4005.635159, 154439.4988, 1000]
    - [expert_policy_rollouts, 4065.203026, 155964.2306, 1000]
    - [expert_policy_rollouts, 3986.72055, 152057.1565, 1000]
    - [expert_policy_rollouts, 4004.530761, 153980.0019, 1000]
    - [expert_policy_rollouts, 3989.665755, 151743.1336, 1000]
    - [expert_policy_rollouts, 4016.834086, 155604.2804, 1000]
    - [expert_policy_rollouts, 4002.071921, 153811.7583, 1000]
    - [expert_policy_rollouts, 4096.994205, 157585.2342, 1000]
    - [expert_policy_rollouts, 4064.99352, 155841.8621, 1000]
    - [expert_policy_rollouts, 4049.110631, 155828.0111, 1000]
    - [expert_policy_rollouts, 4070.198575, 157400.1361, 1000]
    - [expert_policy_rollouts, 3987.933218, 151712.0985, 1000]
    - [expert_policy_rollouts, 3994.965658, 153926.7506, 1000]
    - [expert_policy_rollouts, 4056.674163, 155295.4145, 1000]
    - [non_expert_demos, 637.7768632, 59729.1919, 1000]
    - [non_expert_demos, 1060.184176, 74245.53947, 1000]
    - [non_expert_demos, 1426.068846, 109795.5103, 1000]
    - [non_expert_demos, 874.5320589, 64920.03228, 1000]
    - [non_expert_demos, 706.3708035, 66763.40435, 1000]
    - [non_expert_demos, 944.2946878, 69114.11713, 1000]
    - [non_expert_demos, 767.8852687, 75003.67192, 1000]
    - [non_expert_demos, 754.2299345, 62536.2927, 1000]
    - [non_expert_demos, 695.3990971, 61859.49965, 1000]
    - [non_expert_demos, 1048.271995, 60925.65126, 1000]
    - [non_expert_demos, 791.9658636, 66714.45649, 1000]
    - [non_expert_demos, 1125.981199, 84678.80685, 1000]
    - [non_expert_demos, 921.024478, 65186.23476, 1000]
    - [non_expert_demos, 88.64664851, 32105.18285, 1000]
    - [non_expert_demos, 629.640747, 66972.2152, 1000]
    - [non_expert_demos, 1214.335485, 59631.1483, 1000]
    - [non_expert_demos, 916.0769181, 45471.82612, 1000]
    - [non_expert_demos, 1353.088535, 60291.00847, 1000]
    - [non_expert_demos, 701.1241979, 70258.80474, 1000]
    - [non_expert_demos, 559.0304141, 119306.6969, 1000]
    - [non_expert_demos, 583.2503592, 60252.201, 1000]
    - [non_expert_demos, 502.1813656, 52911.20446, 1000]
    - [non_expert_demos, 1014.326157, 77005.19199, 1000]
    - [non_expert_demos, 1150.82898, 74943.63946, 1000]
    - [non_expert_demos, 911.0215211, 40371.31156, 1000]
    - [non_expert_demos, 908.1525391, 98710.7555, 1000]
    - [non_expert_demos, 565.3309964, 62993.56388, 1000]
    - [non_expert_demos, 793.051871, 67227.44738, 1000]
    - [non_expert_demos, 803.6180516, 66307.8412, 1000]
    - [non_expert_demos, 842.0524987, 66745.61906, 1000]
    - [non_expert_demos, 1070.653039, 71834.07388, 1000]
    - [non_expert_demos, 976.4475132, 74687.96839, 1000]
    - [non_expert_demos, 937.022553, 63211.89223, 1000]
    - [non_expert_demos, 867.5024764, 75383.7067, 1000]
    - [non_expert_demos, 735.3838048, 70917.46268, 1000]
    - [non_expert_demos, 1004.253359, 75063.19156, 1000]
    - [non_expert_demos, 1106.532552, 91491.70446, 1000]
    - [non_expert_demos, 530.5193767, 77810.90374, 1000]
    - [non_expert_demos, 940.4194778, 60736.58248, 1000]
    - [non_expert_demos, 607.9962089, 40080.39807, 1000]
    - [non_expert_demos, 1129.796698, 72328.9492, 1000]
    - [non_expert_demos, 1126.581694, 87425.32909, 1000]
    - [non_expert_demos, 1032.778957, 75507.1393, 1000]
    - [non_expert_demos, 944.6373431, 93589.49846, 1000]
    - [non_expert_demos, 1258.248055, 78489.43506, 1000]
    - [non_expert_demos, 500.116603, 57597.49952, 1000]
    - [non_expert_demos, 859.5357006, 47563.61477, 1000]
    - [non_expert_demos, 1118.664563, 75846.74099, 1000]
    - [non_expert_demos, 1087.439585, 82715.68393, 1000]
    - [non_expert_demos, 825.7445709, 81058.04603, 1000]
    - [learner_rollouts, 149.2878204, 11469.49133, 133]
    - [learner_rollouts, 186.8561058, 10056.65274, 161]
    - [learner_rollouts, 117.4411335, 17576.84037, 269]
    - [learner_rollouts, 126.024183, 7118.144029, 88]
    - [learner_rollouts, 169.3061032, 8715.332205, 106]
    - [learner_rollouts, 943.9364116, 52020.46426, 875]
    - [learner_rollouts, 186.6874528, 10295.07191, 135]
    - [learner_rollouts, 211.1924429, 10043.76628, 134]
    - [learner_rollouts, 223.999339, 12633.40921, 140]
    - [learner_rollouts, 210.4396474, 10720.49425, 136]
    - [learner_rollouts, 128.6888877, 8668.337129, 101]
    - [learner_rollouts, 188.6116982, 11668.15803, 140]
    - [learner_rollouts, 501.5079774, 19522.31464, 203]
    - [learner_rollouts, 281.7873054, 16097.48166, 196]
    - [learner_rollouts, 438.1199341, 19491.84755, 194]
    - [learner_rollouts, 195.3988595, 10058.41968, 118]
    - [learner_rollouts, 194.1944878, 11085.7819, 128]
    - [learner_rollouts, 223.4878797, 11815.23666, 144]
    - [learner_rollouts, 283.6442522, 12331.29152, 172]
    - [learner_rollouts, 198.3801388, 9430.366919, 127]
    - [learner_rollouts, 447.4518221, 21811.84758, 236]
    - [learner_rollouts, 384.9340644, 29239.35922, 409]
    - [learner_rollouts, 136.0427407, 9860.401714, 124]
    - [learner_rollouts, 141.9851489, 18701.28288, 263]
    - [learner_rollouts, 264.9614498, 29911.66834, 479]
    - [learner_rollouts, 182.4154836, 10132.9519, 138]
    - [learner_rollouts, 188.3999791, 11535.82762, 138]
    - [learner_rollouts, 234.7769532, 12008.27683, 152]
    - [learner_rollouts, 520.9425904, 20891.61654, 244]
    - [learner_rollouts, 414.8121876, 30040.06792, 406]
    - [learner_rollouts, 193.5282786, 9876.281197, 128]
    - [learner_rollouts, 137.3178975, 9964.165232, 117]
    - [learner_rollouts, 169.0341816, 12381.32618, 136]
    - [learner_rollouts, 201.5718102, 21281.78482, 294]
    - [learner_rollouts, 218.5250455, 21015.72233, 298]
    - [learner_rollouts, 511.2315076, 21358.64863, 256]
    - [learner_rollouts, 220.281364, 21799.21884, 288]
    - [learner_rollouts, 148.2905102, 9316.945594, 104]
    - [learner_rollouts, 162.9852235, 10714.32884, 118]
    - [learner_rollouts, 221.6667339, 12318.04952, 151]
    - [learner_rollouts, 724.2456714, 30153.08641, 357]
    - [learner_rollouts, 337.3725947, 13963.82885, 176]
    - [learner_rollouts, 212.8073961, 11579.89015, 134]
    - [learner_rollouts, 715.1950736, 32612.5054, 354]
    - [learner_rollouts, 459.7259508, 29864.11554, 544]
    - [learner_rollouts, 282.8403552, 21305.53463, 303]
    - [learner_rollouts, 131.5871669, 8702.561185, 104]
    - [learner_rollouts, 191.6727293, 10801.06936, 126]
    - [learner_rollouts, 283.1381739, 15748.91195, 180]
    - [learner_rollouts, 339.1833644, 29886.21769, 414]
wasserstein:
  w1: 0.8247264922
  w2: 0.8685236202
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 5515
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 10.25302642

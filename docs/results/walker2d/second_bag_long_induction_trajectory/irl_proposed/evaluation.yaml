# treward evaluate --reward runs/w2_second_bag_long_induction_trajectory/reward.yaml --policy runs/w2_second_bag_long_induction_trajectory/policy.bin --bag bags/walker2d_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 3.045*foot_joint + 238.1*rootx_vel + 1.403*leg_joint_vel + 22.74*foot_joint*rootx_vel - 43.13*foot_joint*leg_joint_vel + 29.25*rootx_vel*leg_joint_vel - 319.6*foot_joint*rootx_vel*leg_joint_vel - 3.065*rooty_vel - 55.82*foot_joint*rooty_vel - 1.822*rootx_vel*rooty_vel - 353*foot_joint*rootx_vel*rooty_vel - 24.18*foot_left_joint - 203.1*foot_left_joint*rootx_vel + 681.3*rootx_vel^2 - 739.2*foot_left_joint*rootx_vel^2 + 1384*rootx_vel^3 + 263.6*foot_left_joint^2 + 235*foot_joint^2 - 55.77*rootz*thigh_left_joint + 29.58*thigh_joint_vel^2 + 35.47*thigh_left_joint_vel^2 + 40.91*foot_left_joint_vel^2 + 2026*rootz^2*rooty + 14.87*foot_left_joint*thigh_left_joint_vel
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
  policy_file: runs/w2_second_bag_long_induction_trajectory/policy.bin
  pooled:
    episodes: 30
    return_mean: 694.7948372
    return_std: 1205.168221
    mean_x_velocity: 0.8271059889
    mean_length: 254.5333333
  std_of_seed_means: 143.8214124
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 818.1293786
        return_std: 1299.943576
        mean_x_velocity: 0.8469332349
        mean_length: 293.4
        returns: [367.0208086, 129.4172163, 149.2910133, 132.9228975, 3374.948464, 133.2701528, 139.7658336, 154.0647212, 146.9606047, 3453.632074]
        x_velocities: [0.4590553204, 0.2470912015, 0.5747755427, 0.3321796391, 2.378046766, 0.362679142, 0.4147876128, 0.677483544, 0.5665725304, 2.456661049]
        lengths: [252, 104, 95, 100, 1000, 98, 99, 92, 94, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 493.0620776
        return_std: 1029.618868
        mean_x_velocity: 0.7129131645
        mean_length: 193.1
        returns: [140.3302765, 154.8341838, 135.1589562, 168.4858848, 156.9965441, 149.6083046, 145.5732679, 152.7725393, 3581.805113, 145.0557058]
        x_velocities: [0.4349023072, 0.7826374175, 0.3821149025, -0.03435109194, 0.7281039818, 0.4989629343, 0.4299722893, 0.758854373, 2.585073552, 0.5628609796]
        lengths: [98, 87, 98, 175, 91, 100, 102, 87, 1000, 93]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 773.1930554
        return_std: 1243.088577
        mean_x_velocity: 0.9214715673
        mean_length: 277.1
        returns: [159.0948937, 147.7188458, 176.4010102, 135.4133463, 156.6209295, 3139.053823, 3375.034773, 146.2375829, 144.0814538, 152.2738961]
        x_velocities: [0.7904544229, 0.5415789089, 0.715524844, 0.3845522523, 0.6014010619, 2.142038432, 2.37805966, 0.5261657743, 0.4016418621, 0.7332984543]
        lengths: [89, 96, 103, 98, 98, 1000, 1000, 96, 103, 88]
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
return_ratio: 0.1848854035
learned_return_gap: 157365.1095
correlation:
  pearson: 0.9573525183
  pearson_without_learner: 0.9665830408
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 208014.5135, 1000]
    - [expert_policy_rollouts, 4048.83688, 207913.5865, 1000]
    - [expert_policy_rollouts, 4053.739877, 209023.8545, 1000]
    - [expert_policy_rollouts, 3987.177222, 205475.0855, 1000]
    - [expert_policy_rollouts, 4065.961421, 207289.7622, 1000]
    - [expert_policy_rollouts, 4028.249693, 207646.4347, 1000]
    - [expert_policy_rollouts, 3982.894051, 204475.7695, 1000]
    - [expert_policy_rollouts, 4002.251265, 206183.1223, 1000]
    - [expert_policy_rollouts, 4014.063106, 206302.1226, 1000]
    - [expert_policy_rollouts, 4052.409166, 209796.8177, 1000]
    - [expert_policy_rollouts, 3962.09528, 202952.8692, 1000]
    - [expert_policy_rollouts, 4063.423989, 211913.1936, 1000]
    - [expert_policy_rollouts, 4010.436724, 206617.4921, 1000]
    - [expert_policy_rollouts, 3930.593707, 202136.541, 1000]
    - [expert_policy_rollouts, 4070.143932, 209853.0713, 1000]
    - [expert_policy_rollouts, 4016.739864, 202833.1417, 1000]
    - [expert_policy_rollouts, 3961.943453, 203419.4158, 1000]
    - [expert_policy_rollouts, 4006.988812, 206411.2874, 1000]
    - [expert_policy_rollouts, 4045.281598, 210325.0142, 1000]
    - [expert_policy_rollouts, 4100.162949, 210997.3304, 1000]
    - [expert_policy_rollouts, 3956.858125, 202923.0624, 1000]
    - [expert_policy_rollouts, 4035.380463, 209036.7256, 1000]
    - [expert_policy_rollouts, 4046.900368, 209776.6988, 1000]
    - [expert_policy_rollouts, 4051.313586, 208286.8213, 1000]
    - [expert_policy_rollouts, 4014.125316, 209762.5587, 1000]
    - [expert_policy_rollouts, 4092.590881, 212499.0494, 1000]
    - [expert_policy_rollouts, 4025.654182, 206342.3823, 1000]
    - [expert_policy_rollouts, 4041.784137, 209640.363, 1000]
    - [expert_policy_rollouts, 4029.548184, 210123.8158, 1000]
    - [expert_policy_rollouts, 4052.981994, 208787.4752, 1000]
    - [expert_policy_rollouts, 4033.013824, 210436.0101, 1000]
    - [expert_policy_rollouts, 4046.21099, 207653.0509, 1000]
    - [expert_policy_rollouts, 4001.231432, 204199.056, 1000]
    - [expert_policy_rollouts, 4016.972984, 207494.0401, 1000]
    - [expert_policy_rollouts, 4044.068936, 207858.1173, 1000]
    - [expert_policy_rollouts, 3979.044438, 202791.3751, 1000]
    - [expert_policy_rollouts, 4005.635159, 207402.072, 1000]
    - [expert_policy_rollouts, 4065.203026, 209551.4999, 1000]
    - [expert_policy_rollouts, 3986.72055, 204157.6033, 1000]
    - [expert_policy_rollouts, 4004.530761, 206695.5693, 1000]
    - [expert_policy_rollouts, 3989.665755, 203778.6108, 1000]
    - [expert_policy_rollouts, 4016.834086, 208772.1828, 1000]
    - [expert_policy_rollouts, 4002.071921, 206450.2259, 1000]
    - [expert_policy_rollouts, 4096.994205, 211837.1066, 1000]
    - [expert_policy_rollouts, 4064.99352, 209493.5305, 1000]
    - [expert_policy_rollouts, 4049.110631, 209387.8916, 1000]
    - [expert_policy_rollouts, 4070.198575, 211324.8808, 1000]
    - [expert_policy_rollouts, 3987.933218, 203730.4348, 1000]
    - [expert_policy_rollouts, 3994.965658, 206644.7288, 1000]
    - [expert_policy_rollouts, 4056.674163, 208668.0743, 1000]
    - [non_expert_demos, 637.7768632, 80024.74257, 1000]
    - [non_expert_demos, 1060.184176, 99766.88186, 1000]
    - [non_expert_demos, 1426.068846, 148607.0151, 1000]
    - [non_expert_demos, 874.5320589, 86294.78861, 1000]
    - [non_expert_demos, 706.3708035, 88796.74438, 1000]
    - [non_expert_demos, 944.2946878, 91140.81316, 1000]
    - [non_expert_demos, 767.8852687, 99068.20738, 1000]
    - [non_expert_demos, 754.2299345, 83381.04215, 1000]
    - [non_expert_demos, 695.3990971, 82598.7688, 1000]
    - [non_expert_demos, 1048.271995, 80751.96716, 1000]
    - [non_expert_demos, 791.9658636, 88891.54416, 1000]
    - [non_expert_demos, 1125.981199, 113172.5596, 1000]
    - [non_expert_demos, 921.024478, 86445.89955, 1000]
    - [non_expert_demos, 88.64664851, 40288.067, 1000]
    - [non_expert_demos, 629.640747, 89989.28362, 1000]
    - [non_expert_demos, 1214.335485, 78510.95609, 1000]
    - [non_expert_demos, 916.0769181, 55640.07789, 1000]
    - [non_expert_demos, 1353.088535, 79328.13045, 1000]
    - [non_expert_demos, 701.1241979, 93428.41821, 1000]
    - [non_expert_demos, 559.0304141, 170016.495, 1000]
    - [non_expert_demos, 583.2503592, 80764.26079, 1000]
    - [non_expert_demos, 502.1813656, 68598.65988, 1000]
    - [non_expert_demos, 1014.326157, 102977.5201, 1000]
    - [non_expert_demos, 1150.82898, 100519.9245, 1000]
    - [non_expert_demos, 911.0215211, 51408.6039, 1000]
    - [non_expert_demos, 908.1525391, 133221.7037, 1000]
    - [non_expert_demos, 565.3309964, 83974.42826, 1000]
    - [non_expert_demos, 793.051871, 90320.81633, 1000]
    - [non_expert_demos, 803.6180516, 88945.17635, 1000]
    - [non_expert_demos, 842.0524987, 89474.6025, 1000]
    - [non_expert_demos, 1070.653039, 95716.78712, 1000]
    - [non_expert_demos, 976.4475132, 100110.9784, 1000]
    - [non_expert_demos, 937.022553, 83445.16865, 1000]
    - [non_expert_demos, 867.5024764, 100314.1046, 1000]
    - [non_expert_demos, 735.3838048, 94453.6362, 1000]
    - [non_expert_demos, 1004.253359, 101500.1737, 1000]
    - [non_expert_demos, 1106.532552, 123327.7343, 1000]
    - [non_expert_demos, 530.5193767, 108556.4046, 1000]
    - [non_expert_demos, 940.4194778, 78727.93096, 1000]
    - [non_expert_demos, 607.9962089, 50524.87017, 1000]
    - [non_expert_demos, 1129.796698, 96904.78907, 1000]
    - [non_expert_demos, 1126.581694, 117189.7285, 1000]
    - [non_expert_demos, 1032.778957, 101272.7554, 1000]
    - [non_expert_demos, 944.6373431, 126377.2463, 1000]
    - [non_expert_demos, 1258.248055, 105960.2394, 1000]
    - [non_expert_demos, 500.116603, 75811.20649, 1000]
    - [non_expert_demos, 859.5357006, 55951.70336, 1000]
    - [non_expert_demos, 1118.664563, 101952.4448, 1000]
    - [non_expert_demos, 1087.439585, 109501.8243, 1000]
    - [non_expert_demos, 825.7445709, 108779.5032, 1000]
    - [learner_rollouts, 3297.031597, 175614.1359, 1000]
    - [learner_rollouts, 156.6726554, 11508.95183, 97]
    - [learner_rollouts, 3259.65493, 171102.6443, 1000]
    - [learner_rollouts, 392.5225531, 24391.80959, 164]
    - [learner_rollouts, 155.5185051, 11309.77159, 91]
    - [learner_rollouts, 140.1021951, 11625.67225, 98]
    - [learner_rollouts, 133.5832118, 11496.28282, 99]
    - [learner_rollouts, 1052.291378, 60151.09664, 373]
    - [learner_rollouts, 437.5369115, 28936.53612, 193]
    - [learner_rollouts, 155.5302147, 11231.78406, 97]
    - [learner_rollouts, 159.4061935, 11813.6833, 95]
    - [learner_rollouts, 3300.048425, 176766.6565, 1000]
    - [learner_rollouts, 153.009081, 11383.13856, 89]
    - [learner_rollouts, 2995.087104, 157665.4211, 1000]
    - [learner_rollouts, 166.3838275, 11389.71329, 99]
    - [learner_rollouts, 3554.817053, 191677.9935, 1000]
    - [learner_rollouts, 127.1901991, 11360.74846, 99]
    - [learner_rollouts, 160.7925763, 10828.51681, 97]
    - [learner_rollouts, 162.6288547, 11260.59521, 105]
    - [learner_rollouts, 132.9741719, 11613.5232, 100]
    - [learner_rollouts, 124.9485223, 10306.53749, 102]
    - [learner_rollouts, 3652.724198, 196945.0176, 996]
    - [learner_rollouts, 140.2780733, 10193.88805, 92]
    - [learner_rollouts, 135.8609238, 12085.62459, 109]
    - [learner_rollouts, 145.4421349, 12061.58657, 97]
    - [learner_rollouts, 291.5685195, 18547.28514, 137]
    - [learner_rollouts, 135.0059255, 11454.09828, 100]
    - [learner_rollouts, 143.0781087, 10939.59176, 104]
    - [learner_rollouts, 132.767763, 11764.8696, 96]
    - [learner_rollouts, 159.978264, 11377.56928, 100]
    - [learner_rollouts, 148.2356099, 10482.33273, 94]
    - [learner_rollouts, 3251.603409, 172284.3662, 1000]
    - [learner_rollouts, 3329.795153, 179650.2627, 952]
    - [learner_rollouts, 177.3203041, 12547.81132, 107]
    - [learner_rollouts, 3457.852647, 184843.9323, 1000]
    - [learner_rollouts, 122.2990653, 11722.06402, 100]
    - [learner_rollouts, 813.5425081, 49325.12178, 333]
    - [learner_rollouts, 155.1198105, 11447.47946, 87]
    - [learner_rollouts, 977.9674181, 58112.56903, 324]
    - [learner_rollouts, 169.892383, 11507.01081, 96]
    - [learner_rollouts, 149.6364422, 11910.26185, 105]
    - [learner_rollouts, 168.3683112, 11452.6105, 104]
    - [learner_rollouts, 141.2276028, 10942.18766, 100]
    - [learner_rollouts, 173.5934685, 12191.41326, 104]
    - [learner_rollouts, 162.363063, 11434.569, 99]
    - [learner_rollouts, 146.4326279, 10379.78136, 94]
    - [learner_rollouts, 151.6976723, 10261.52588, 105]
    - [learner_rollouts, 3200.340081, 170689.9018, 1000]
    - [learner_rollouts, 3196.846095, 170096.9544, 1000]
    - [learner_rollouts, 135.9647291, 11334.11543, 97]
wasserstein:
  w1: 0.723253183
  w2: 0.8072167208
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 7636
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 12.26697282

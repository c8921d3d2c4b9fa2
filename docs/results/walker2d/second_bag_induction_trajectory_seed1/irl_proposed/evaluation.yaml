# treward evaluate --reward runs/w2_second_bag_induction_trajectory_seed1/reward.yaml --policy runs/w2_second_bag_induction_trajectory_seed1/policy.bin --bag bags/walker2d_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 4.457*foot_joint + 172.9*rootx_vel + 0.4664*leg_joint_vel + 14.8*foot_joint*rootx_vel - 32.99*foot_joint*leg_joint_vel + 19.68*rootx_vel*leg_joint_vel - 238.3*foot_joint*rootx_vel*leg_joint_vel - 2.008*rooty_vel - 42.84*foot_joint*rooty_vel - 0.02383*rootx_vel*rooty_vel - 278.8*foot_joint*rootx_vel*rooty_vel - 20.34*foot_left_joint - 146.1*foot_left_joint*rootx_vel + 468.6*rootx_vel^2 - 521.3*foot_left_joint*rootx_vel^2 + 969.9*rootx_vel^3 + 184.9*foot_left_joint^2 + 176.4*foot_joint^2 - 104*rootz*thigh_left_joint + 21.11*thigh_joint_vel^2 + 23.49*thigh_left_joint_vel^2 + 19.83*foot_left_joint_vel^2 - 7.781*foot_left_joint*foot_left_joint_vel - 91.66*thigh_left_joint*rooty_vel*thigh_joint_vel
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
  policy_file: runs/w2_second_bag_induction_trajectory_seed1/policy.bin
  pooled:
    episodes: 30
    return_mean: 164.1341045
    return_std: 180.0355814
    mean_x_velocity: -0.347436081
    mean_length: 261.7666667
  std_of_seed_means: 61.64894601
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 217.1526767
        return_std: 200.6579629
        mean_x_velocity: -0.3269809663
        mean_length: 299.5
        returns: [105.2494728, 142.5391219, 452.3479158, 61.71236628, 530.6105066, 539.5757698, 139.8513399, -65.21506216, 95.06439898, 169.7909369]
        x_velocities: [-0.3917890627, -0.08298483099, -0.003033133316, -0.4733247752, -0.1905753314, -0.08374591565, -0.3144282778, -1.225631496, -0.4406619898, -0.06363485085]
        lengths: [174, 156, 455, 118, 658, 591, 205, 285, 171, 182]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 77.68599905
        return_std: 72.59950831
        mean_x_velocity: -0.394032568
        mean_length: 202.4
        returns: [57.98552531, 12.23470224, 97.4801211, 145.0566723, 226.9675035, 61.39044403, 60.34234304, 86.5507768, 92.43467997, -63.58277778]
        x_velocities: [-0.6710412332, -0.9652095296, -0.2348877808, -0.09010973358, -0.0889846773, -0.4115643261, -0.5097826034, 0.0459516362, 0.1034911317, -1.118188564]
        lengths: [178, 388, 128, 160, 250, 105, 124, 83, 84, 524]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 197.5636379
        return_std: 200.7544455
        mean_x_velocity: -0.3212947086
        mean_length: 283.4
        returns: [601.2608732, -48.03064585, 480.7648032, 113.8666988, 120.6750219, -31.82254375, 289.4788078, 261.4584681, 96.50005053, 91.48484501]
        x_velocities: [-0.06931655133, -1.274530924, 0.5439746792, -0.08558558028, -0.3901373806, -1.121210613, -0.2449073009, -0.5126695159, 0.07529440043, -0.1338583006]
        lengths: [648, 173, 312, 125, 199, 256, 385, 540, 90, 106]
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
return_ratio: 0.04367620271
correlation:
  pearson: 0.9765493459
  pearson_without_learner: 0.9859142518
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 148007.791, 1000]
    - [expert_policy_rollouts, 4048.83688, 147820.5395, 1000]
    - [expert_policy_rollouts, 4053.739877, 148479.436, 1000]
    - [expert_policy_rollouts, 3987.177222, 145922.9299, 1000]
    - [expert_policy_rollouts, 4065.961421, 147318.9502, 1000]
    - [expert_policy_rollouts, 4028.249693, 147473.5369, 1000]
    - [expert_policy_rollouts, 3982.894051, 145344.0074, 1000]
    - [expert_policy_rollouts, 4002.251265, 146520.372, 1000]
    - [expert_policy_rollouts, 4014.063106, 146686.5572, 1000]
    - [expert_policy_rollouts, 4052.409166, 148988.3321, 1000]
    - [expert_policy_rollouts, 3962.09528, 144263.8354, 1000]
    - [expert_policy_rollouts, 4063.423989, 150600.3677, 1000]
    - [expert_policy_rollouts, 4010.436724, 146853.9236, 1000]
    - [expert_policy_rollouts, 3930.593707, 143649.6002, 1000]
    - [expert_policy_rollouts, 4070.143932, 149447.4402, 1000]
    - [expert_policy_rollouts, 4016.739864, 144173.8926, 1000]
    - [expert_policy_rollouts, 3961.943453, 144546.7415, 1000]
    - [expert_policy_rollouts, 4006.988812, 146679.6194, 1000]
    - [expert_policy_rollouts, 4045.281598, 149250.0357, 1000]
    - [expert_policy_rollouts, 4100.162949, 149862.3209, 1000]
    - [expert_policy_rollouts, 3956.858125, 144155.97, 1000]
    - [expert_policy_rollouts, 4035.380463, 148547.1367, 1000]
    - [expert_policy_rollouts, 4046.900368, 148947.5606, 1000]
    - [expert_policy_rollouts, 4051.313586, 147922.48, 1000]
    - [expert_policy_rollouts, 4014.125316, 149050.1369, 1000]
    - [expert_policy_rollouts, 4092.590881, 151179.0865, 1000]
    - [expert_policy_rollouts, 4025.654182, 146990.3477, 1000]
    - [expert_policy_rollouts, 4041.784137, 149004.9495, 1000]
    - [expert_policy_rollouts, 4029.548184, 149289.8669, 1000]
    - [expert_policy_rollouts, 4052.981994, 148500.9029, 1000]
    - [expert_policy_rollouts, 4033.013824, 149520.8542, 1000]
    - [expert_policy_rollouts, 4046.21099, 147799.7852, 1000]
    - [expert_policy_rollouts, 4001.231432, 145234.1487, 1000]
    - [expert_policy_rollouts, 4016.972984, 147374.7992, 1000]
    - [expert_policy_rollouts, 4044.068936, 147904.8181, 1000]
    - [expert_policy_rollouts, 3979.044438, 144179.4036, 1000]
    - [expert_policy_rollouts, 4005.635159, 147191.4191, 1000]
    - [expert_policy_rollouts, 4065.203026, 148884.2933, 1000]
    - [expert_policy_rollouts, 3986.72055, 145034.922, 1000]
    - [expert_policy_rollouts, 4004.530761, 146918.4204, 1000]
    - [expert_policy_rollouts, 3989.665755, 144804.8196, 1000]
    - [expert_policy_rollouts, 4016.834086, 148476.3476, 1000]
    - [expert_policy_rollouts, 4002.071921, 146837.8994, 1000]
    - [expert_policy_rollouts, 4096.994205, 150521.6483, 1000]
    - [expert_policy_rollouts, 4064.99352, 148773.8819, 1000]
    - [expert_policy_rollouts, 4049.110631, 148819.2477, 1000]
    - [expert_policy_rollouts, 4070.198575, 150349.2476, 1000]
    - [expert_policy_rollouts, 3987.933218, 144748.2617, 1000]
    - [expert_policy_rollouts, 3994.965658, 146831.9152, 1000]
    - [expert_policy_rollouts, 4056.674163, 148298.2307, 1000]
    - [non_expert_demos, 637.7768632, 54798.87789, 1000]
    - [non_expert_demos, 1060.184176, 68983.63682, 1000]
    - [non_expert_demos, 1426.068846, 98133.51074, 1000]
    - [non_expert_demos, 874.5320589, 60914.45158, 1000]
    - [non_expert_demos, 706.3708035, 62141.39357, 1000]
    - [non_expert_demos, 944.2946878, 65039.92345, 1000]
    - [non_expert_demos, 767.8852687, 69402.6162, 1000]
    - [non_expert_demos, 754.2299345, 58089.96238, 1000]
    - [non_expert_demos, 695.3990971, 57042.0879, 1000]
    - [non_expert_demos, 1048.271995, 56148.6263, 1000]
    - [non_expert_demos, 791.9658636, 61885.24415, 1000]
    - [non_expert_demos, 1125.981199, 78930.40825, 1000]
    - [non_expert_demos, 921.024478, 60093.982, 1000]
    - [non_expert_demos, 88.64664851, 32063.86282, 1000]
    - [non_expert_demos, 629.640747, 61770.15617, 1000]
    - [non_expert_demos, 1214.335485, 54919.98525, 1000]
    - [non_expert_demos, 916.0769181, 45224.66337, 1000]
    - [non_expert_demos, 1353.088535, 57102.4714, 1000]
    - [non_expert_demos, 701.1241979, 64393.97341, 1000]
    - [non_expert_demos, 559.0304141, 81670.7813, 1000]
    - [non_expert_demos, 583.2503592, 55036.6074, 1000]
    - [non_expert_demos, 502.1813656, 50132.87408, 1000]
    - [non_expert_demos, 1014.326157, 71783.197, 1000]
    - [non_expert_demos, 1150.82898, 69437.88153, 1000]
    - [non_expert_demos, 911.0215211, 38825.83669, 1000]
    - [non_expert_demos, 908.1525391, 80441.85081, 1000]
    - [non_expert_demos, 565.3309964, 58390.81503, 1000]
    - [non_expert_demos, 793.051871, 61948.29687, 1000]
    - [non_expert_demos, 803.6180516, 61233.26262, 1000]
    - [non_expert_demos, 842.0524987, 61067.55364, 1000]
    - [non_expert_demos, 1070.653039, 66808.49675, 1000]
    - [non_expert_demos, 976.4475132, 68766.11213, 1000]
    - [non_expert_demos, 937.022553, 59264.87863, 1000]
    - [non_expert_demos, 867.5024764, 69645.67573, 1000]
    - [non_expert_demos, 735.3838048, 65720.11051, 1000]
    - [non_expert_demos, 1004.253359, 66623.96051, 1000]
    - [non_expert_demos, 1106.532552, 81354.54401, 1000]
    - [non_expert_demos, 530.5193767, 61453.27835, 1000]
    - [non_expert_demos, 940.4194778, 57642.07848, 1000]
    - [non_expert_demos, 607.9962089, 39071.03712, 1000]
    - [non_expert_demos, 1129.796698, 67457.50191, 1000]
    - [non_expert_demos, 1126.581694, 80893.1168, 1000]
    - [non_expert_demos, 1032.778957, 70341.32232, 1000]
    - [non_expert_demos, 944.6373431, 81347.1623, 1000]
    - [non_expert_demos, 1258.248055, 72300.53651, 1000]
    - [non_expert_demos, 500.116603, 54453.44007, 1000]
    - [non_expert_demos, 859.5357006, 48383.53984, 1000]
    - [non_expert_demos, 1118.664563, 71895.34499, 1000]
    - [non_expert_demos, 1087.439585, 76859.8239, 1000]
    - [non_expert_demos, 825.7445709, 71070.3474, 1000]
    - [learner_rollouts, 301.0926997, 37573.87203, 473]
    - [learner_rollouts, -113.8954234, 13114.64544, 226]
    - [learner_rollouts, -141.6207111, 14934.89966, 254]
    - [learner_rollouts, 155.6672342, 17939.59568, 188]
    - [learner_rollouts, 68.84998044, 10683.03144, 130]
    - [learner_rollouts, 58.25098818, 13020.28758, 126]
    - [learner_rollouts, 261.6045349, 22151.33301, 331]
    - [learner_rollouts, 64.73829203, 13421.19914, 150]
    - [learner_rollouts, 73.99863565, 11937.51434, 119]
    - [learner_rollouts, 106.2308633, 22275.85323, 302]
    - [learner_rollouts, 0.05352215586, 20735.72649, 286]
    - [learner_rollouts, 98.55035046, 7285.944942, 88]
    - [learner_rollouts, 200.394882, 17464.60656, 196]
    - [learner_rollouts, 131.4584187, 20800.97537, 252]
    - [learner_rollouts, 130.9419218, 39640.90339, 505]
    - [learner_rollouts, 91.89018726, 7339.469964, 84]
    - [learner_rollouts, 79.02776116, 10947.22443, 127]
    - [learner_rollouts, -37.41793481, 18150.70627, 291]
    - [learner_rollouts, -37.56590696, 18480.40026, 259]
    - [learner_rollouts, 297.5107788, 37347.64939, 511]
    - [learner_rollouts, 65.51003399, 8889.891661, 97]
    - [learner_rollouts, 377.1611384, 30748.46294, 353]
    - [learner_rollouts, 597.9661303, 60652.21859, 781]
    - [learner_rollouts, 80.37638088, 8326.941953, 100]
    - [learner_rollouts, -17.83670658, 24304.01708, 339]
    - [learner_rollouts, 64.67492806, 13211.24029, 153]
    - [learner_rollouts, -136.0050203, 23861.14537, 362]
    - [learner_rollouts, 120.4794826, 14572.17566, 149]
    - [learner_rollouts, 91.41788138, 7060.768532, 82]
    - [learner_rollouts, 152.3047402, 30845.72373, 366]
    - [learner_rollouts, -83.60256903, 11386.85636, 177]
    - [learner_rollouts, 335.6009745, 45011.76219, 594]
    - [learner_rollouts, 372.1100694, 41606.56732, 555]
    - [learner_rollouts, -127.900878, 12437.28539, 202]
    - [learner_rollouts, 477.5070217, 36894.9472, 550]
    - [learner_rollouts, 93.18190268, 7008.02106, 83]
    - [learner_rollouts, -49.71240903, 10952.83941, 159]
    - [learner_rollouts, 140.9224676, 18342.53017, 232]
    - [learner_rollouts, 88.92537828, 14079.1968, 173]
    - [learner_rollouts, 381.2161648, 34190.18443, 348]
    - [learner_rollouts, 73.35889872, 10623.25658, 115]
    - [learner_rollouts, -21.98187571, 35116.31139, 496]
    - [learner_rollouts, -140.4141976, 30049.85823, 440]
    - [learner_rollouts, 375.0952306, 53591.94979, 707]
    - [learner_rollouts, 1339.541864, 77954.73183, 1000]
    - [learner_rollouts, 14.37528768, 20641.80859, 289]
    - [learner_rollouts, 93.63650307, 7140.409593, 83]
    - [learner_rollouts, 100.8179815, 9087.678918, 114]
    - [learner_rollouts, -58.17504818, 9912.721706, 155]
    - [learner_rollouts, -138.7377701, 20815.27572, 302]
wasserstein:
  w1: 0.8817521339
  w2: 0.9271318844
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 7853
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 11.33555836

# treward evaluate --reward runs/ant_induction_trajectory_seed1/reward.yaml --policy runs/ant_induction_trajectory_seed1/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -4.541*ankle_3_vel + 0.7008*ankle_4_vel - 295.3*ankle_3_vel^2 + 92.06*ankle_3_vel*ankle_4_vel - 17.34*ankle_3_vel^2*ankle_4_vel - 16.16*ankle_1 + 0.006252*torso_vz + 0.252*torso_wx + 7.142*ankle_1*torso_vz + 4.509*ankle_1*torso_wx + 139.4*torso_vz*torso_wx + 395.1*ankle_1*torso_vz*torso_wx + 121.6*torso_z - 0.2274*torso_z*torso_vz + 0.998*torso_z*torso_wx + 387.8*torso_z*torso_vz*torso_wx + 1.072*hip_2 + 161.5*torso_vx - 8.258*hip_2*torso_vx - 12.11*torso_z*ankle_4_vel + 12.17*torso_qy*torso_wz*hip_1_vel + 8.899*torso_qy*hip_1_vel^2 - 1.941*torso_qw*hip_2*ankle_4 - 6.043*torso_qw*ankle_1*hip_2 + 2.313*torso_qz*hip_2*ankle_4 - 12.44*torso_qz^2*hip_4 - 38.23*torso_qz*ankle_2_vel^2 - 236.9*ankle_3*torso_wz*hip_1_vel
reward_parameters: 28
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
  policy_file: runs/ant_induction_trajectory_seed1/policy.bin
  pooled:
    episodes: 30
    return_mean: -1099.157878
    return_std: 271.0700311
    mean_x_velocity: 0.1993507431
    mean_length: 948.7333333
  std_of_seed_means: 10.77373768
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: -1107.307569
        return_std: 307.0213493
        mean_x_velocity: 0.1864895942
        mean_length: 939.3
        returns: [-1299.86485, -1102.586387, -942.5567836, -1151.976918, -1120.917155, -1215.442033, -370.6743785, -1160.8803, -1668.097953, -1040.078935]
        x_velocities: [-0.007374360562, 0.178206599, 0.3646962493, 0.09548209005, 0.1930005916, 0.08484358335, 0.3904684473, 0.2204203116, 0.05941346771, 0.2857389629]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 393, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -1106.231891
        return_std: 210.9564151
        mean_x_velocity: 0.1680151612
        mean_length: 949.7
        returns: [-1124.080021, -1262.586565, -1032.039003, -1114.394387, -1237.940125, -1134.836955, -1257.658335, -1048.962794, -534.6799686, -1315.140757]
        x_velocities: [0.2188217426, 0.002445255762, 0.3791358404, 0.2634020673, 0.1660143414, 0.07643283217, 0.007427297566, 0.229490192, 0.3252307082, 0.01175133465]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 497, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: -1083.934175
        return_std: 285.1735385
        mean_x_velocity: 0.2435474738
        mean_length: 957.2
        returns: [-1780.810177, -1116.27229, -1224.827633, -978.3591543, -1064.700671, -1036.050523, -597.3060306, -873.9649436, -1160.995695, -1006.054628]
        x_velocities: [0.03590082677, 0.184818475, 0.02303541772, 0.4033216116, 0.2264325023, 0.2596286702, 0.3182675254, 0.4666212235, 0.1749907971, 0.3424576884]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 572, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/ant_expert.bin
  pooled:
    episodes: 30
    return_mean: 3971.786667
    return_std: 1260.802853
    mean_x_velocity: 4.44235724
    mean_length: 893.8333333
  std_of_seed_means: 177.3782882
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 4123.129095
        return_std: 1295.192082
        mean_x_velocity: 4.542206494
        mean_length: 907.4
        returns: [4673.239951, 4418.721293, 4502.436824, 4494.263598, 4424.756253, 4491.066021, 4686.64126, 251.8876908, 4521.057298, 4767.220759]
        x_velocities: [4.766360795, 4.505217154, 4.59977049, 4.591398772, 4.526891506, 4.609735861, 4.786866448, 3.516068366, 4.633664397, 4.886091151]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 74, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 4069.367258
        return_std: 1326.044512
        mean_x_velocity: 4.408859417
        mean_length: 904.6
        returns: [4627.932662, 4294.048028, 4675.897827, 4554.978623, 4246.858779, 4607.629445, 4489.296593, 4525.95675, 110.7462966, 4560.32758]
        x_velocities: [4.755110561, 4.432256646, 4.787821658, 4.659059517, 4.36442976, 4.717197077, 4.580733726, 4.659234692, 2.470566588, 4.662183942]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 46, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3722.863648
        return_std: 1112.908692
        mean_x_velocity: 4.376005811
        mean_length: 869.5
        returns: [4353.910998, 2232.39073, 1672.717601, 4604.761616, 4699.860615, 4577.386687, 2943.9527, 2877.836417, 4881.114456, 4384.704665]
        x_velocities: [4.468562544, 1.948925682, 4.604459881, 4.697922397, 4.786643065, 4.699393628, 4.557434541, 4.51137744, 4.992246964, 4.493091964]
        lengths: [1000, 1000, 374, 1000, 1000, 1000, 665, 656, 1000, 1000]
expert_demos:
  episodes: 150
  return_mean: 4082.627527
  return_std: 942.6007656
expert_reference: expert_demos
expert_return: 4082.627527
return_ratio: -0.2692280574
learned_return_gap: 50243.56929
correlation:
  pearson: 0.8605902063
  pearson_without_learner: 0.9935496986
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 106333.3285, 1000]
    - [expert_policy_rollouts, 4618.571769, 107727.9923, 1000]
    - [expert_policy_rollouts, 4713.150117, 109152.4032, 1000]
    - [expert_policy_rollouts, 4584.819919, 105858.9108, 1000]
    - [expert_policy_rollouts, 3115.990905, 78890.2535, 1000]
    - [expert_policy_rollouts, 4323.493769, 103953.9814, 1000]
    - [expert_policy_rollouts, 1426.172141, 34282.63867, 344]
    - [expert_policy_rollouts, 4687.118011, 107574.049, 1000]
    - [expert_policy_rollouts, 4526.001707, 106750.2725, 1000]
    - [expert_policy_rollouts, 4421.071121, 105928.4995, 1000]
    - [expert_policy_rollouts, 4721.75916, 108898.0856, 1000]
    - [expert_policy_rollouts, 4462.975749, 105799.1437, 1000]
    - [expert_policy_rollouts, 4487.33758, 105186.8058, 1000]
    - [expert_policy_rollouts, 4743.405292, 109079.2881, 1000]
    - [expert_policy_rollouts, 1663.398642, 41302.12733, 415]
    - [expert_policy_rollouts, 4503.060514, 105375.0663, 1000]
    - [expert_policy_rollouts, 4874.589955, 111976.1758, 1000]
    - [expert_policy_rollouts, 4596.771937, 107865.1453, 1000]
    - [expert_policy_rollouts, 4438.499485, 106901.4186, 1000]
    - [expert_policy_rollouts, 4386.935092, 103995.4715, 1000]
    - [expert_policy_rollouts, 4715.277705, 108854.5179, 1000]
    - [expert_policy_rollouts, 4710.338422, 108889.8563, 1000]
    - [expert_policy_rollouts, 4475.328624, 105149.1696, 1000]
    - [expert_policy_rollouts, 4564.392425, 106619.8674, 1000]
    - [expert_policy_rollouts, 4239.173107, 100473.6884, 1000]
    - [expert_policy_rollouts, 4559.725431, 107147.4124, 1000]
    - [expert_policy_rollouts, 4430.643557, 105339.8886, 1000]
    - [expert_policy_rollouts, 4546.42194, 106511.2821, 1000]
    - [expert_policy_rollouts, 4338.351627, 104206.3425, 1000]
    - [expert_policy_rollouts, 4547.180916, 107253.3846, 1000]
    - [expert_policy_rollouts, 4686.01603, 109234.5925, 1000]
    - [expert_policy_rollouts, 4269.014017, 102318.4862, 1000]
    - [expert_policy_rollouts, 4401.10552, 105635.8679, 1000]
    - [expert_policy_rollouts, 4451.760018, 104987.6235, 1000]
    - [expert_policy_rollouts, 4457.259455, 104486.4193, 1000]
    - [expert_policy_rollouts, 4158.123039, 101362.2623, 1000]
    - [expert_policy_rollouts, 4537.628368, 105524.3289, 1000]
    - [expert_policy_rollouts, 4385.821469, 104321.5464, 1000]
    - [expert_policy_rollouts, 4428.636578, 105684.1694, 1000]
    - [expert_policy_rollouts, 4426.368508, 105761.5798, 1000]
    - [expert_policy_rollouts, 4567.278251, 106772.9026, 1000]
    - [expert_policy_rollouts, 4564.998239, 106065.8, 1000]
    - [expert_policy_rollouts, 4654.572562, 108352.7617, 1000]
    - [expert_policy_rollouts, 1063.799356, 25668.26674, 252]
    - [expert_policy_rollouts, 2925.405078, 68334.57073, 1000]
    - [expert_policy_rollouts, 4642.035398, 106312.0351, 1000]
    - [expert_policy_rollouts, 4451.679536, 105513.2429, 1000]
    - [expert_policy_rollouts, 4328.118637, 103673.0843, 1000]
    - [expert_policy_rollouts, 4492.387946, 105731.3769, 1000]
    - [expert_policy_rollouts, 4689.797765, 108646.1785, 1000]
    - [non_expert_demos, 560.291428, 37568.48228, 1000]
    - [non_expert_demos, 851.0480317, 38116.50336, 1000]
    - [non_expert_demos, 295.8808268, 37880.39801, 1000]
    - [non_expert_demos, 841.5335258, 38084.44233, 1000]
    - [non_expert_demos, 851.8970256, 38463.84839, 1000]
    - [non_expert_demos, 852.7809493, 38226.96218, 1000]
    - [non_expert_demos, 451.744037, 38731.48127, 1000]
    - [non_expert_demos, 824.6002671, 38603.85721, 1000]
    - [non_expert_demos, 842.6573053, 38339.17476, 1000]
    - [non_expert_demos, 825.3701471, 38717.05037, 1000]
    - [non_expert_demos, 839.8825528, 38712.85697, 1000]
    - [non_expert_demos, 813.6113791, 38696.90673, 1000]
    - [non_expert_demos, 829.7060302, 38515.35776, 1000]
    - [non_expert_demos, 846.6551972, 38142.01948, 1000]
    - [non_expert_demos, 817.6618984, 38401.2413, 1000]
    - [non_expert_demos, 845.9031692, 38691.73812, 1000]
    - [non_expert_demos, 845.2692949, 38025.84743, 1000]
    - [non_expert_demos, 821.2874739, 38171.47399, 1000]
    - [non_expert_demos, 829.1927565, 38240.90279, 1000]
    - [non_expert_demos, 845.245289, 38126.22702, 1000]
    - [learner_rollouts, -1067.9076, 50229.3231, 1000]
    - [learner_rollouts, -1086.171122, 52146.96365, 1000]
    - [learner_rollouts, -1249.162362, 47262.16824, 1000]
    - [learner_rollouts, -1195.894684, 48566.99754, 1000]
    - [learner_rollouts, -1038.20761, 52706.17455, 1000]
    - [learner_rollouts, -1202.485207, 47826.48971, 1000]
    - [learner_rollouts, -1045.922335, 54603.00502, 1000]
    - [learner_rollouts, -1170.210075, 51065.68085, 1000]
    - [learner_rollouts, -1138.984638, 49979.53602, 1000]
    - [learner_rollouts, -1089.361257, 44445.80868, 1000]
    - [learner_rollouts, -1249.060293, 46501.29944, 1000]
    - [learner_rollouts, -1254.713708, 47568.48288, 1000]
    - [learner_rollouts, -1159.386043, 48660.00888, 1000]
    - [learner_rollouts, -10.57503696, 614.1005014, 12]
    - [learner_rollouts, -922.9972573, 18453.04103, 1000]
    - [learner_rollouts, -160.9341, 9960.227679, 175]
    - [learner_rollouts, -940.1060288, 56339.83701, 1000]
    - [learner_rollouts, -1117.831489, 46094.04709, 1000]
    - [learner_rollouts, -1553.617726, 22170.4529, 1000]
    - [learner_rollouts, -1166.788621, 49160.586, 1000]
    - [learner_rollouts, -984.7535496, 55641.94299, 1000]
    - [learner_rollouts, -1165.231562, 48039.18245, 1000]
    - [learner_rollouts, -1072.46447, 52041.08528, 1000]
    - [learner_rollouts, -1200.122609, 47582.12273, 1000]
    - [learner_rollouts, -1218.170948, 49616.89552, 1000]
    - [learner_rollouts, -1150.836822, 50366.94824, 1000]
    - [learner_rollouts, -1298.173122, 46271.30236, 1000]
    - [learner_rollouts, -1267.732326, 46404.60158, 1000]
    - [learner_rollouts, -1123.693042, 51417.13919, 1000]
    - [learner_rollouts, -25.69142555, 533.6041979, 14]
    - [learner_rollouts, -1061.88104, 53736.45475, 1000]
    - [learner_rollouts, -1233.961141, 47316.47408, 1000]
    - [learner_rollouts, -222.9015531, 13260.6921, 229]
    - [learner_rollouts, -917.2467328, 57395.11956, 1000]
    - [learner_rollouts, -1173.966284, 46228.11955, 1000]
    - [learner_rollouts, -175.9417775, 11693.38886, 202]
    - [learner_rollouts, -1196.708563, 47245.23519, 1000]
    - [learner_rollouts, -1076.258154, 53392.17885, 1000]
    - [learner_rollouts, -933.399165, 55479.25849, 1000]
    - [learner_rollouts, -1031.166162, 54574.49057, 1000]
    - [learner_rollouts, -948.2919968, 54527.09172, 1000]
    - [learner_rollouts, -1196.79588, 36665.04804, 1000]
    - [learner_rollouts, -1189.216767, 48284.99352, 1000]
    - [learner_rollouts, -1570.860254, 22768.22092, 1000]
    - [learner_rollouts, -1239.936884, 46858.04571, 1000]
    - [learner_rollouts, -1068.850854, 48586.60044, 1000]
    - [learner_rollouts, -1314.154669, 48032.72401, 1000]
    - [learner_rollouts, -1249.206049, 46543.2678, 1000]
    - [learner_rollouts, -1104.443959, 51457.35875, 1000]
    - [learner_rollouts, -962.9706015, 56201.47906, 1000]
    - [learner_rollouts, -675.9040969, 37474.64174, 666]
    - [learner_rollouts, -1168.872791, 50401.94911, 1000]
    - [learner_rollouts, -1219.87312, 47857.99422, 1000]
    - [learner_rollouts, -1257.691085, 48480.57734, 1000]
    - [learner_rollouts, -1314.732335, 46914.89074, 1000]
    - [learner_rollouts, -1075.302715, 51029.51127, 1000]
    - [learner_rollouts, -1105.71902, 51917.41128, 1000]
    - [learner_rollouts, -1140.545085, 51493.69151, 1000]
    - [learner_rollouts, -1152.548073, 50235.48885, 1000]
    - [learner_rollouts, -1099.08725, 52084.26909, 1000]
    - [learner_rollouts, -1132.150364, 48216.06975, 1000]
    - [learner_rollouts, -1195.03645, 50020.63672, 1000]
    - [learner_rollouts, -1151.122225, 49408.61405, 1000]
    - [learner_rollouts, -1361.743916, 46430.21428, 1000]
    - [learner_rollouts, -1197.945694, 48478.70669, 1000]
    - [learner_rollouts, -1249.085272, 46805.06738, 1000]
    - [learner_rollouts, -931.3330577, 57279.12144, 1000]
    - [learner_rollouts, -1183.409322, 46985.20311, 1000]
    - [learner_rollouts, -1237.352958, 47268.43527, 1000]
    - [learner_rollouts, -898.762186, 56176.52187, 1000]
    - [learner_rollouts, -1126.316088, 50733.11983, 1000]
    - [learner_rollouts, -1057.136407, 54831.9981, 1000]
    - [learner_rollouts, -938.0039344, 55903.75748, 1000]
    - [learner_rollouts, -1135.861521, 52111.25943, 1000]
    - [learner_rollouts, -39.53786819, 2236.618578, 35]
    - [learner_rollouts, -1075.304113, 52192.25506, 1000]
    - [learner_rollouts, -813.1573606, 47903.88249, 1000]
    - [learner_rollouts, -1144.994068, 41339.45163, 1000]
    - [learner_rollouts, -1242.054143, 47840.95182, 1000]
    - [learner_rollouts, -904.8322383, 57906.86581, 1000]
wasserstein:
  w1: 1.515197726
  w2: 1.52371212
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 28462
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 43.94186651

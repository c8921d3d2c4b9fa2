# treward evaluate --reward runs/ant_standard_induction_trajectory_action_penalty_16/reward.yaml --policy runs/ant_standard_induction_trajectory_action_penalty_16/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -4.759*ankle_3_vel + 0.5333*ankle_4_vel - 81.04*ankle_3_vel^2 + 107.6*ankle_3_vel*ankle_4_vel - 130.6*ankle_3_vel^2*ankle_4_vel - 6.903*ankle_1 + 0.1053*torso_vz + 0.2593*torso_wx + 8.907*ankle_1*torso_vz + 5.522*ankle_1*torso_wx + 134.5*torso_vz*torso_wx + 386.1*ankle_1*torso_vz*torso_wx + 64.48*torso_z + 0.1443*torso_z*torso_vz + 0.4874*torso_z*torso_wx + 375.9*torso_z*torso_vz*torso_wx - 1.539*hip_2 + 162*torso_vx - 8.034*hip_2*torso_vx - 12.3*torso_z*ankle_4_vel + 42.4*torso_qz*hip_1_vel*ankle_2_vel - 8.285*torso_qz*ankle_2_vel*ankle_3_vel - 1.325*torso_qw*hip_2*ankle_4 + 0.8935*torso_qw*hip_4*ankle_4 - 12.26*hip_4*ankle_4^2 - 0.5138*torso_qw*ankle_3*hip_4 + 3.069*torso_qw*hip_2*ankle_3 + 10.41*hip_2*ankle_4^2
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
  policy_file: runs/ant_standard_induction_trajectory_action_penalty_16/policy.bin
  pooled:
    episodes: 30
    return_mean: 958.9210109
    return_std: 281.2927304
    mean_x_velocity: 0.3480429818
    mean_length: 889.7666667
  std_of_seed_means: 45.40725794
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 905.717495
        return_std: 336.4290323
        mean_x_velocity: 0.351676481
        mean_length: 852
        returns: [1238.637909, 877.3872656, 95.94910069, 852.8800713, 952.4084346, 860.266629, 1199.729075, 1261.168618, 594.4587486, 1124.289098]
        x_velocities: [0.5119722132, 0.03208280375, 0.725458519, 0.01484564382, 0.1292373308, 0.01495850876, 0.4675223571, 0.5579329025, 0.6435181073, 0.4192364233]
        lengths: [1000, 1000, 70, 1000, 1000, 1000, 1000, 1000, 450, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 954.3816703
        return_std: 216.6368496
        mean_x_velocity: 0.3142123336
        mean_length: 897
        returns: [1178.709602, 709.1918903, 876.0469941, 1211.022299, 896.9894704, 1092.740776, 1195.696571, 928.6923131, 501.013072, 953.7137149]
        x_velocities: [0.4379479913, 0.4887818916, 0.03728726953, 0.5035289831, 0.06268654005, 0.3483399717, 0.465710698, 0.1045140765, 0.5675124069, 0.1258135073]
        lengths: [1000, 584, 1000, 1000, 1000, 1000, 1000, 1000, 386, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1016.663868
        return_std: 266.5995592
        mean_x_velocity: 0.3782401307
        mean_length: 920.3
        returns: [1046.116368, 1126.277805, 1263.157743, 298.1934613, 862.9054367, 948.684268, 1219.539307, 1169.894981, 1180.359618, 1051.509688]
        x_velocities: [0.2859156332, 0.3806939538, 0.5496301509, 0.5925943856, 0.03138001511, 0.1905423204, 0.4898298207, 0.4965640169, 0.4708929842, 0.2943580263]
        lengths: [1000, 1000, 1000, 234, 1000, 1000, 1000, 969, 1000, 1000]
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
return_ratio: 0.2348783975
learned_return_gap: 54770.21975
correlation:
  pearson: 0.9826946379
  pearson_without_learner: 0.9981728246
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 87770.16578, 1000]
    - [expert_policy_rollouts, 4618.571769, 89054.46515, 1000]
    - [expert_policy_rollouts, 4713.150117, 90865.09208, 1000]
    - [expert_policy_rollouts, 4584.819919, 87579.6434, 1000]
    - [expert_policy_rollouts, 3115.990905, 63416.69136, 1000]
    - [expert_policy_rollouts, 4323.493769, 85156.5358, 1000]
    - [expert_policy_rollouts, 1426.172141, 27799.83494, 344]
    - [expert_policy_rollouts, 4687.118011, 89174.74368, 1000]
    - [expert_policy_rollouts, 4526.001707, 87810.57752, 1000]
    - [expert_policy_rollouts, 4421.071121, 87016.6911, 1000]
    - [expert_policy_rollouts, 4721.75916, 90503.38927, 1000]
    - [expert_policy_rollouts, 4462.975749, 86785.16459, 1000]
    - [expert_policy_rollouts, 4487.33758, 87048.39407, 1000]
    - [expert_policy_rollouts, 4743.405292, 90719.95133, 1000]
    - [expert_policy_rollouts, 1663.398642, 33204.17253, 415]
    - [expert_policy_rollouts, 4503.060514, 86690.23668, 1000]
    - [expert_policy_rollouts, 4874.589955, 93193.64783, 1000]
    - [expert_policy_rollouts, 4596.771937, 89021.54784, 1000]
    - [expert_policy_rollouts, 4438.499485, 88098.71714, 1000]
    - [expert_policy_rollouts, 4386.935092, 85692.15075, 1000]
    - [expert_policy_rollouts, 4715.277705, 90275.41251, 1000]
    - [expert_policy_rollouts, 4710.338422, 90110.98633, 1000]
    - [expert_policy_rollouts, 4475.328624, 86806.22054, 1000]
    - [expert_policy_rollouts, 4564.392425, 88044.33883, 1000]
    - [expert_policy_rollouts, 4239.173107, 82311.71139, 1000]
    - [expert_policy_rollouts, 4559.725431, 88519.02444, 1000]
    - [expert_policy_rollouts, 4430.643557, 86713.87369, 1000]
    - [expert_policy_rollouts, 4546.42194, 87762.03347, 1000]
    - [expert_policy_rollouts, 4338.351627, 85446.51929, 1000]
    - [expert_policy_rollouts, 4547.180916, 88541.05209, 1000]
    - [expert_policy_rollouts, 4686.01603, 90538.89146, 1000]
    - [expert_policy_rollouts, 4269.014017, 83704.23082, 1000]
    - [expert_policy_rollouts, 4401.10552, 86649.61186, 1000]
    - [expert_policy_rollouts, 4451.760018, 86262.62719, 1000]
    - [expert_policy_rollouts, 4457.259455, 85883.41603, 1000]
    - [expert_policy_rollouts, 4158.123039, 83108.78201, 1000]
    - [expert_policy_rollouts, 4537.628368, 87505.61449, 1000]
    - [expert_policy_rollouts, 4385.821469, 85802.61652, 1000]
    - [expert_policy_rollouts, 4428.636578, 87056.35776, 1000]
    - [expert_policy_rollouts, 4426.368508, 86739.16068, 1000]
    - [expert_policy_rollouts, 4567.278251, 88407.11085, 1000]
    - [expert_policy_rollouts, 4564.998239, 87862.9826, 1000]
    - [expert_policy_rollouts, 4654.572562, 89724.78879, 1000]
    - [expert_policy_rollouts, 1063.799356, 20889.54618, 252]
    - [expert_policy_rollouts, 2925.405078, 54017.48923, 1000]
    - [expert_policy_rollouts, 4642.035398, 88350.39698, 1000]
    - [expert_policy_rollouts, 4451.679536, 86842.1485, 1000]
    - [expert_policy_rollouts, 4328.118637, 84983.4383, 1000]
    - [expert_policy_rollouts, 4492.387946, 87231.69817, 1000]
    - [expert_policy_rollouts, 4689.797765, 89940.39252, 1000]
    - [non_expert_demos, 560.291428, 20031.63196, 1000]
    - [non_expert_demos, 851.0480317, 24152.56292, 1000]
    - [non_expert_demos, 295.8808268, 20772.27161, 1000]
    - [non_expert_demos, 841.5335258, 24089.0097, 1000]
    - [non_expert_demos, 851.8970256, 24241.24393, 1000]
    - [non_expert_demos, 852.7809493, 24229.14346, 1000]
    - [non_expert_demos, 451.744037, 20733.22182, 1000]
    - [non_expert_demos, 824.6002671, 24289.40686, 1000]
    - [non_expert_demos, 842.6573053, 24293.33415, 1000]
    - [non_expert_demos, 825.3701471, 24234.58216, 1000]
    - [non_expert_demos, 839.8825528, 24304.86866, 1000]
    - [non_expert_demos, 813.6113791, 24188.99206, 1000]
    - [non_expert_demos, 829.7060302, 24139.51951, 1000]
    - [non_expert_demos, 846.6551972, 24092.85873, 1000]
    - [non_expert_demos, 817.6618984, 24188.71036, 1000]
    - [non_expert_demos, 845.9031692, 24333.72875, 1000]
    - [non_expert_demos, 845.2692949, 24049.63546, 1000]
    - [non_expert_demos, 821.2874739, 24013.17348, 1000]
    - [non_expert_demos, 829.1927565, 24011.5326, 1000]
    - [non_expert_demos, 845.245289, 24046.41661, 1000]
    - [learner_rollouts, 855.8376824, 12275.83402, 1000]
    - [learner_rollouts, 1023.969964, 30250.96859, 1000]
    - [learner_rollouts, 1067.912213, 26713.24085, 1000]
    - [learner_rollouts, 1126.675912, 41045.54994, 1000]
    - [learner_rollouts, 897.9196815, 13292.43399, 1000]
    - [learner_rollouts, 994.462063, 31213.37596, 1000]
    - [learner_rollouts, 1124.087198, 38254.82475, 1000]
    - [learner_rollouts, 1203.836727, 40612.22744, 1000]
    - [learner_rollouts, 278.7649948, 8494.0682, 210]
    - [learner_rollouts, 1256.357237, 38358.29279, 1000]
    - [learner_rollouts, 1147.258651, 34675.52296, 1000]
    - [learner_rollouts, 971.9154126, 18026.9576, 1000]
    - [learner_rollouts, 1267.135941, 42389.62826, 1000]
    - [learner_rollouts, 1220.319059, 39683.06402, 1000]
    - [learner_rollouts, 743.8393675, 24375.88249, 651]
    - [learner_rollouts, 150.6577426, 5497.88034, 111]
    - [learner_rollouts, 842.3710964, 11812.71721, 1000]
    - [learner_rollouts, 174.8594376, 5700.762859, 141]
    - [learner_rollouts, 317.9354523, 11297.22406, 251]
    - [learner_rollouts, 1056.606031, 26460.90678, 1000]
    - [learner_rollouts, 387.0529385, 12677.74119, 291]
    - [learner_rollouts, 954.5487322, 19039.59871, 1000]
    - [learner_rollouts, 466.2224694, 16711.11226, 362]
    - [learner_rollouts, 722.9069905, 25379.0845, 632]
    - [learner_rollouts, 578.6374519, 19178.52875, 461]
    - [learner_rollouts, 919.8980389, 15356.4785, 1000]
    - [learner_rollouts, 57.65098302, 1657.121308, 41]
    - [learner_rollouts, 668.9896224, 22874.05174, 545]
    - [learner_rollouts, 1170.259345, 41094.64434, 1000]
    - [learner_rollouts, 355.6396395, 11660.2926, 259]
    - [learner_rollouts, 882.2616989, 11590.99131, 1000]
    - [learner_rollouts, 1060.047519, 21176.60054, 1000]
    - [learner_rollouts, 984.6743254, 23761.93583, 1000]
    - [learner_rollouts, 873.158685, 9666.884919, 1000]
    - [learner_rollouts, 496.2469432, 16276.14123, 399]
    - [learner_rollouts, 1170.307985, 40085.99924, 962]
    - [learner_rollouts, 823.6592054, 14331.46243, 1000]
    - [learner_rollouts, 750.5541281, 9406.95596, 1000]
    - [learner_rollouts, 246.4810179, 9362.170954, 213]
    - [learner_rollouts, 231.1499401, 7595.042192, 166]
    - [learner_rollouts, 1041.111173, 24155.571, 1000]
    - [learner_rollouts, 1126.396283, 29059.43112, 1000]
    - [learner_rollouts, 170.973093, 5708.641656, 129]
    - [learner_rollouts, 833.6438445, 9226.012068, 1000]
    - [learner_rollouts, 801.3242356, 25968.57033, 621]
    - [learner_rollouts, 1231.283034, 38044.86964, 1000]
    - [learner_rollouts, 176.5024328, 6406.09204, 151]
    - [learner_rollouts, 848.9838107, 11923.8435, 1000]
    - [learner_rollouts, 782.5949571, 12752.3196, 1000]
    - [learner_rollouts, 904.6760951, 10179.52213, 1000]
    - [learner_rollouts, 1119.831133, 29674.12654, 1000]
    - [learner_rollouts, 931.6357475, 17427.96975, 1000]
    - [learner_rollouts, 628.0711037, 19624.70827, 546]
    - [learner_rollouts, 1146.318813, 37837.7029, 959]
    - [learner_rollouts, 50.29310737, 1971.32434, 44]
    - [learner_rollouts, 1084.563841, 37029.11791, 1000]
    - [learner_rollouts, 1262.225618, 38437.86859, 1000]
    - [learner_rollouts, 909.8640078, 13871.57459, 1000]
    - [learner_rollouts, 1077.865208, 37716.13091, 927]
    - [learner_rollouts, 913.1831698, 29245.18302, 819]
    - [learner_rollouts, 878.4863, 11600.14833, 1000]
    - [learner_rollouts, 991.1759384, 18136.04861, 1000]
    - [learner_rollouts, 1059.740386, 33103.98009, 1000]
    - [learner_rollouts, 995.5139762, 24273.73194, 1000]
    - [learner_rollouts, 1201.738401, 38617.18524, 1000]
    - [learner_rollouts, 920.7121879, 18147.95126, 1000]
    - [learner_rollouts, 417.642835, 14833.78273, 317]
    - [learner_rollouts, 989.324515, 20656.57298, 1000]
    - [learner_rollouts, 1224.769298, 39830.19408, 1000]
    - [learner_rollouts, 521.2956493, 16569.98115, 421]
    - [learner_rollouts, 1181.341628, 38561.40583, 1000]
    - [learner_rollouts, 703.4937083, 24796.58732, 552]
    - [learner_rollouts, 607.8328232, 19942.00186, 494]
    - [learner_rollouts, 1023.783274, 29688.42503, 1000]
    - [learner_rollouts, 981.4493365, 22500.97719, 1000]
    - [learner_rollouts, 1042.210825, 28479.72636, 1000]
    - [learner_rollouts, 998.6301446, 22798.61821, 1000]
    - [learner_rollouts, 861.7842075, 9734.837511, 1000]
    - [learner_rollouts, 988.7910581, 19808.97682, 1000]
    - [learner_rollouts, 1147.918632, 39156.61431, 1000]
wasserstein:
  w1: 1.517208953
  w2: 1.546278651
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 26693
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 62.85162681

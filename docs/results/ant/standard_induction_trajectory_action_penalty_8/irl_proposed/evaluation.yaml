# treward evaluate --reward runs/ant_standard_induction_trajectory_action_penalty_8/reward.yaml --policy runs/ant_standard_induction_trajectory_action_penalty_8/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -5.665*ankle_3_vel + 0.6028*ankle_4_vel - 152.4*ankle_3_vel^2 + 97.43*ankle_3_vel*ankle_4_vel - 66.2*ankle_3_vel^2*ankle_4_vel - 10.38*ankle_1 + 0.0901*torso_vz + 0.1135*torso_wx + 3.87*ankle_1*torso_vz - 12.76*ankle_1*torso_wx + 105.3*torso_vz*torso_wx + 218.7*ankle_1*torso_vz*torso_wx + 79.19*torso_z + 0.02996*torso_z*torso_vz - 0.2833*torso_z*torso_wx + 260.8*torso_z*torso_vz*torso_wx - 1.391*hip_2 + 153.5*torso_vx - 8.826*hip_2*torso_vx - 11.54*torso_z*ankle_4_vel + 166.8*torso_qz*ankle_2_vel^2 - 418.4*ankle_4*ankle_2_vel^2 - 6.558*torso_qw*hip_2*ankle_4 + 0.1003*torso_qw*hip_4*ankle_4 - 0.6362*hip_4*ankle_4^2 - 5.906*torso_qw*ankle_3*hip_4 - 4.792*torso_qw*ankle_2*hip_4 + 1.143*hip_2*ankle_4^2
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
  policy_file: runs/ant_standard_induction_trajectory_action_penalty_8/policy.bin
  pooled:
    episodes: 30
    return_mean: 1422.708039
    return_std: 617.8088976
    mean_x_velocity: 1.020251323
    mean_length: 930.3333333
  std_of_seed_means: 75.60352529
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1329.511265
        return_std: 764.2403388
        mean_x_velocity: 1.233513477
        mean_length: 791
        returns: [212.919892, 2003.177414, 1913.719029, 1487.156316, 81.97325566, 743.7957823, 1976.23004, 734.9906033, 2023.592089, 2117.558226]
        x_velocities: [1.545594136, 1.516240989, 1.41109808, 1.500430595, 1.209434545, 0.2161158336, 1.46096247, 0.3214966597, 1.526110701, 1.627650758]
        lengths: [105, 1000, 1000, 754, 51, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1514.689358
        return_std: 522.6546512
        mean_x_velocity: 0.9926156733
        mean_length: 1000
        returns: [1415.648431, 1952.532183, 940.4665432, 1042.975116, 910.1653017, 2023.602994, 772.3418206, 1995.945435, 2096.170505, 1997.045251]
        x_velocities: [0.9283591126, 1.442522159, 0.5946589387, 0.5533979064, 0.1595039408, 1.523307947, 0.1354836194, 1.495006902, 1.597131849, 1.496784357]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1423.923494
        return_std: 520.273623
        mean_x_velocity: 0.8346248202
        mean_length: 1000
        returns: [2096.538455, 762.8181585, 1949.676938, 1134.847173, 1970.30138, 1022.764112, 1363.887023, 2074.270493, 722.8625119, 1141.268698]
        x_velocities: [1.58812672, 0.1007840613, 1.473577365, 0.5417676767, 1.46350631, 0.3396074474, 0.757161904, 1.579945309, 0.01922412509, 0.4825472835]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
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
return_ratio: 0.34847853
learned_return_gap: 42956.31299
correlation:
  pearson: 0.9792100837
  pearson_without_learner: 0.9966712114
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 88359.13415, 1000]
    - [expert_policy_rollouts, 4618.571769, 89552.38268, 1000]
    - [expert_policy_rollouts, 4713.150117, 90861.0937, 1000]
    - [expert_policy_rollouts, 4584.819919, 88001.43576, 1000]
    - [expert_policy_rollouts, 3115.990905, 63842.61565, 1000]
    - [expert_policy_rollouts, 4323.493769, 85888.75178, 1000]
    - [expert_policy_rollouts, 1426.172141, 28236.96669, 344]
    - [expert_policy_rollouts, 4687.118011, 89495.69689, 1000]
    - [expert_policy_rollouts, 4526.001707, 88303.02215, 1000]
    - [expert_policy_rollouts, 4421.071121, 87549.11953, 1000]
    - [expert_policy_rollouts, 4721.75916, 90664.57376, 1000]
    - [expert_policy_rollouts, 4462.975749, 87543.85566, 1000]
    - [expert_policy_rollouts, 4487.33758, 87332.11792, 1000]
    - [expert_policy_rollouts, 4743.405292, 90790.089, 1000]
    - [expert_policy_rollouts, 1663.398642, 33735.50148, 415]
    - [expert_policy_rollouts, 4503.060514, 87311.39034, 1000]
    - [expert_policy_rollouts, 4874.589955, 93316.1452, 1000]
    - [expert_policy_rollouts, 4596.771937, 89540.71953, 1000]
    - [expert_policy_rollouts, 4438.499485, 88430.91971, 1000]
    - [expert_policy_rollouts, 4386.935092, 86142.45491, 1000]
    - [expert_policy_rollouts, 4715.277705, 90649.6924, 1000]
    - [expert_policy_rollouts, 4710.338422, 90646.7346, 1000]
    - [expert_policy_rollouts, 4475.328624, 87190.26768, 1000]
    - [expert_policy_rollouts, 4564.392425, 88472.87343, 1000]
    - [expert_policy_rollouts, 4239.173107, 83120.31792, 1000]
    - [expert_policy_rollouts, 4559.725431, 88901.11944, 1000]
    - [expert_policy_rollouts, 4430.643557, 87177.91781, 1000]
    - [expert_policy_rollouts, 4546.42194, 88249.41814, 1000]
    - [expert_policy_rollouts, 4338.351627, 86048.96151, 1000]
    - [expert_policy_rollouts, 4547.180916, 88932.83999, 1000]
    - [expert_policy_rollouts, 4686.01603, 90650.49545, 1000]
    - [expert_policy_rollouts, 4269.014017, 84470.85193, 1000]
    - [expert_policy_rollouts, 4401.10552, 87153.99529, 1000]
    - [expert_policy_rollouts, 4451.760018, 86949.05295, 1000]
    - [expert_policy_rollouts, 4457.259455, 86652.68043, 1000]
    - [expert_policy_rollouts, 4158.123039, 83556.50138, 1000]
    - [expert_policy_rollouts, 4537.628368, 87824.56711, 1000]
    - [expert_policy_rollouts, 4385.821469, 86449.0017, 1000]
    - [expert_policy_rollouts, 4428.636578, 87400.68791, 1000]
    - [expert_policy_rollouts, 4426.368508, 87372.59381, 1000]
    - [expert_policy_rollouts, 4567.278251, 88805.66946, 1000]
    - [expert_policy_rollouts, 4564.998239, 88175.09558, 1000]
    - [expert_policy_rollouts, 4654.572562, 90117.02276, 1000]
    - [expert_policy_rollouts, 1063.799356, 21122.34858, 252]
    - [expert_policy_rollouts, 2925.405078, 54906.1088, 1000]
    - [expert_policy_rollouts, 4642.035398, 88681.29288, 1000]
    - [expert_policy_rollouts, 4451.679536, 87224.28778, 1000]
    - [expert_policy_rollouts, 4328.118637, 85514.6657, 1000]
    - [expert_policy_rollouts, 4492.387946, 87640.78419, 1000]
    - [expert_policy_rollouts, 4689.797765, 90256.65222, 1000]
    - [non_expert_demos, 560.291428, 25207.08401, 1000]
    - [non_expert_demos, 851.0480317, 22196.91792, 1000]
    - [non_expert_demos, 295.8808268, 25286.3955, 1000]
    - [non_expert_demos, 841.5335258, 22137.86037, 1000]
    - [non_expert_demos, 851.8970256, 22308.07228, 1000]
    - [non_expert_demos, 852.7809493, 22279.13654, 1000]
    - [non_expert_demos, 451.744037, 25969.6441, 1000]
    - [non_expert_demos, 824.6002671, 22468.3838, 1000]
    - [non_expert_demos, 842.6573053, 22222.49425, 1000]
    - [non_expert_demos, 825.3701471, 22464.29106, 1000]
    - [non_expert_demos, 839.8825528, 22578.50406, 1000]
    - [non_expert_demos, 813.6113791, 22375.64374, 1000]
    - [non_expert_demos, 829.7060302, 22374.47239, 1000]
    - [non_expert_demos, 846.6551972, 22197.0696, 1000]
    - [non_expert_demos, 817.6618984, 22202.58342, 1000]
    - [non_expert_demos, 845.9031692, 22540.50841, 1000]
    - [non_expert_demos, 845.2692949, 21965.26379, 1000]
    - [non_expert_demos, 821.2874739, 21982.25014, 1000]
    - [non_expert_demos, 829.1927565, 22225.4608, 1000]
    - [non_expert_demos, 845.245289, 22293.46796, 1000]
    - [learner_rollouts, 1147.103551, 28528.77085, 1000]
    - [learner_rollouts, 1932.509785, 54041.11916, 1000]
    - [learner_rollouts, 1972.350535, 54544.73701, 1000]
    - [learner_rollouts, 1280.413414, 32983.18567, 1000]
    - [learner_rollouts, 575.8923952, 15810.12389, 287]
    - [learner_rollouts, 1189.922091, 28415.92509, 1000]
    - [learner_rollouts, 2011.759765, 55075.21988, 1000]
    - [learner_rollouts, 899.0373927, 17469.88958, 1000]
    - [learner_rollouts, 572.0615833, 12491.85217, 1000]
    - [learner_rollouts, 2085.136253, 56517.08621, 1000]
    - [learner_rollouts, 2084.949594, 56867.0605, 1000]
    - [learner_rollouts, 1098.008538, 24189.86978, 1000]
    - [learner_rollouts, 1758.318953, 49034.61959, 1000]
    - [learner_rollouts, 597.7269169, 26785.47386, 1000]
    - [learner_rollouts, 1570.986529, 40221.47594, 1000]
    - [learner_rollouts, 1910.139137, 53226.69758, 1000]
    - [learner_rollouts, 1529.720866, 41978.41646, 1000]
    - [learner_rollouts, 1991.580794, 54362.16242, 1000]
    - [learner_rollouts, 2071.596589, 56117.92431, 1000]
    - [learner_rollouts, 2109.297062, 56098.17041, 1000]
    - [learner_rollouts, 2147.524359, 56428.62264, 1000]
    - [learner_rollouts, -114.2725782, 14948.66527, 1000]
    - [learner_rollouts, 2057.640749, 55726.84132, 1000]
    - [learner_rollouts, 1485.277355, 36895.41484, 1000]
    - [learner_rollouts, 1076.050569, 33428.24987, 1000]
    - [learner_rollouts, 1093.448106, 23449.64878, 1000]
    - [learner_rollouts, 1042.056227, 28785.64792, 548]
    - [learner_rollouts, 2052.229129, 55316.09876, 1000]
    - [learner_rollouts, 2103.139116, 55793.81965, 1000]
    - [learner_rollouts, 1247.105344, 33478.85685, 1000]
    - [learner_rollouts, 1037.37352, 24388.73906, 1000]
    - [learner_rollouts, 1636.188079, 46954.92819, 1000]
    - [learner_rollouts, 1273.063045, 31772.65706, 1000]
    - [learner_rollouts, 2140.100629, 56619.05809, 1000]
    - [learner_rollouts, 1008.01332, 21353.6997, 1000]
    - [learner_rollouts, 1090.605551, 35886.41351, 1000]
    - [learner_rollouts, 733.7464144, 20141.62939, 367]
    - [learner_rollouts, 2005.45274, 54835.96493, 1000]
    - [learner_rollouts, 598.9743138, 17214.26351, 1000]
    - [learner_rollouts, 1946.963101, 53773.80034, 1000]
    - [learner_rollouts, 1995.657218, 54240.70067, 1000]
    - [learner_rollouts, 959.7904788, 29031.87269, 1000]
    - [learner_rollouts, 1074.752405, 31155.86394, 1000]
    - [learner_rollouts, 2036.296216, 55028.15583, 1000]
    - [learner_rollouts, 1973.636599, 54127.71364, 1000]
    - [learner_rollouts, 1676.279576, 45075.24854, 1000]
    - [learner_rollouts, 2005.706706, 55271.17575, 1000]
    - [learner_rollouts, 1304.236342, 35744.02338, 652]
    - [learner_rollouts, 1840.1746, 52813.24026, 1000]
    - [learner_rollouts, 1996.505216, 54851.63381, 1000]
    - [learner_rollouts, 1108.656361, 32201.84019, 1000]
    - [learner_rollouts, 1924.500459, 53413.03102, 1000]
    - [learner_rollouts, 1912.779292, 53248.35826, 1000]
    - [learner_rollouts, 838.3389591, 31678.51949, 1000]
    - [learner_rollouts, 1417.930133, 38826.84652, 1000]
    - [learner_rollouts, 1187.517574, 31212.57709, 556]
    - [learner_rollouts, 2070.854258, 56026.72773, 1000]
    - [learner_rollouts, 2020.856788, 54916.09527, 1000]
    - [learner_rollouts, 1814.762663, 49045.75924, 1000]
    - [learner_rollouts, 1940.29605, 54189.87698, 1000]
    - [learner_rollouts, 769.3238513, 11285.5465, 1000]
    - [learner_rollouts, 2105.408918, 55989.23718, 1000]
    - [learner_rollouts, 2012.316976, 54859.93125, 1000]
    - [learner_rollouts, 1385.972863, 35789.82265, 1000]
    - [learner_rollouts, 1763.045267, 47934.47095, 853]
    - [learner_rollouts, 1346.705073, 42083.28743, 1000]
    - [learner_rollouts, 2026.937348, 55318.89837, 1000]
    - [learner_rollouts, 1070.734339, 31957.12408, 1000]
    - [learner_rollouts, 1057.755056, 30125.53718, 559]
    - [learner_rollouts, 1577.039933, 44536.04383, 1000]
    - [learner_rollouts, 1434.939679, 42514.01737, 1000]
    - [learner_rollouts, 1247.754761, 35004.68666, 1000]
    - [learner_rollouts, 1205.155891, 32721.23368, 1000]
    - [learner_rollouts, 1125.00932, 27275.8154, 1000]
    - [learner_rollouts, 2014.617116, 54771.52591, 1000]
    - [learner_rollouts, 1917.279107, 53703.16959, 1000]
    - [learner_rollouts, 1419.830927, 37531.01916, 1000]
    - [learner_rollouts, 1952.266131, 54639.38444, 1000]
    - [learner_rollouts, 782.6625854, 29980.22218, 1000]
    - [learner_rollouts, 1719.775836, 47643.8904, 1000]
wasserstein:
  w1: 1.406788065
  w2: 1.435041474
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 27910
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 40.23091609

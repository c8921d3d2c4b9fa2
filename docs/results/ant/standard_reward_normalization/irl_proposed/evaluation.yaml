# treward evaluate --reward runs/norm_ant_s0/reward.yaml --policy runs/norm_ant_s0/policy.bin --bag ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
reward_expression: -3.892*ankle_3_vel + 0.4868*ankle_4_vel - 237.6*ankle_3_vel^2 + 91.62*ankle_3_vel*ankle_4_vel - 37.2*ankle_3_vel^2*ankle_4_vel - 9.888*ankle_1 + 0.04842*torso_vz + 0.3217*torso_wx + 10.35*ankle_1*torso_vz + 11.04*ankle_1*torso_wx + 150.6*torso_vz*torso_wx + 451.6*ankle_1*torso_vz*torso_wx + 101.5*torso_z - 0.05316*torso_z*torso_vz + 1.526*torso_z*torso_wx + 429.6*torso_z*torso_vz*torso_wx + 1.601*hip_2 + 163.3*torso_vx - 8.131*hip_2*torso_vx - 12.86*torso_z*ankle_4_vel
reward_parameters: 20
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
  policy_file: runs/norm_ant_s0/policy.bin
  pooled:
    episodes: 30
    return_mean: -1138.007363
    return_std: 358.2522887
    mean_x_velocity: 0.02808758695
    mean_length: 970.2333333
  std_of_seed_means: 12.63967264
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: -1146.345479
        return_std: 336.955943
        mean_x_velocity: 0.02438189893
        mean_length: 1000
        returns: [-1065.868584, -1374.449483, -1134.646933, -1130.070235, -1562.325719, -266.7923528, -1326.568308, -1187.196429, -997.8451789, -1417.691567]
        x_velocities: [0.04746010924, 0.01293118204, 0.03036774388, 0.001963158479, 0.06565583625, 0.01692216701, 0.004599178714, 0.03263521589, 0.003825182033, 0.02745921574]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -1147.531327
        return_std: 213.2606442
        mean_x_velocity: 0.01359881181
        mean_length: 1000
        returns: [-1135.054249, -1215.390188, -1044.980661, -1162.638112, -1383.45978, -1389.69608, -1080.321865, -1181.383938, -1283.375829, -599.0125716]
        x_velocities: [0.01294253545, 0.02278753002, 0.01620739592, 0.0004477268662, -0.004981437827, 0.00878872694, 0.02296120979, 0.01537895369, 0.006282117715, 0.03517335949]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: -1120.145283
        return_std: 474.9056888
        mean_x_velocity: 0.04628205011
        mean_length: 910.7
        returns: [-1488.261278, -2013.489641, -924.5950678, -1126.185776, -1394.874026, -890.3370385, -1219.075216, -901.1930242, -1169.73344, -73.70832313]
        x_velocities: [-0.002684664685, 0.03579543682, 0.02194891983, 0.001182376549, 0.05271765569, 0.02079791873, 0.01028142197, 0.0773687672, 0.01863020804, 0.226782461]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 107]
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
return_ratio: -0.2787438618
correlation:
  pearson: 0.9138509343
  pearson_without_learner: 0.9939074043
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 101551.5338, 1000]
    - [expert_policy_rollouts, 4618.571769, 102877.6503, 1000]
    - [expert_policy_rollouts, 4713.150117, 104577.3832, 1000]
    - [expert_policy_rollouts, 4584.819919, 101167.9601, 1000]
    - [expert_policy_rollouts, 3115.990905, 75256.09743, 1000]
    - [expert_policy_rollouts, 4323.493769, 99063.22493, 1000]
    - [expert_policy_rollouts, 1426.172141, 32511.22521, 344]
    - [expert_policy_rollouts, 4687.118011, 102859.5426, 1000]
    - [expert_policy_rollouts, 4526.001707, 101896.2495, 1000]
    - [expert_policy_rollouts, 4421.071121, 101049.6576, 1000]
    - [expert_policy_rollouts, 4721.75916, 104265.3856, 1000]
    - [expert_policy_rollouts, 4462.975749, 100786.8239, 1000]
    - [expert_policy_rollouts, 4487.33758, 100629.9079, 1000]
    - [expert_policy_rollouts, 4743.405292, 104457.1594, 1000]
    - [expert_policy_rollouts, 1663.398642, 39107.60304, 415]
    - [expert_policy_rollouts, 4503.060514, 100522.187, 1000]
    - [expert_policy_rollouts, 4874.589955, 107238.3081, 1000]
    - [expert_policy_rollouts, 4596.771937, 102970.9073, 1000]
    - [expert_policy_rollouts, 4438.499485, 102149.0935, 1000]
    - [expert_policy_rollouts, 4386.935092, 99273.20957, 1000]
    - [expert_policy_rollouts, 4715.277705, 104083.1505, 1000]
    - [expert_policy_rollouts, 4710.338422, 104005.5909, 1000]
    - [expert_policy_rollouts, 4475.328624, 100454.4428, 1000]
    - [expert_policy_rollouts, 4564.392425, 101823.6142, 1000]
    - [expert_policy_rollouts, 4239.173107, 95679.37061, 1000]
    - [expert_policy_rollouts, 4559.725431, 102381.3916, 1000]
    - [expert_policy_rollouts, 4430.643557, 100580.9518, 1000]
    - [expert_policy_rollouts, 4546.42194, 101683.7907, 1000]
    - [expert_policy_rollouts, 4338.351627, 99339.81852, 1000]
    - [expert_policy_rollouts, 4547.180916, 102468.183, 1000]
    - [expert_policy_rollouts, 4686.01603, 104560.7517, 1000]
    - [expert_policy_rollouts, 4269.014017, 97370.70096, 1000]
    - [expert_policy_rollouts, 4401.10552, 100787.3557, 1000]
    - [expert_policy_rollouts, 4451.760018, 100112.5958, 1000]
    - [expert_policy_rollouts, 4457.259455, 99589.09675, 1000]
    - [expert_policy_rollouts, 4158.123039, 96687.22057, 1000]
    - [expert_policy_rollouts, 4537.628368, 100911.0502, 1000]
    - [expert_policy_rollouts, 4385.821469, 99521.92566, 1000]
    - [expert_policy_rollouts, 4428.636578, 100917.9775, 1000]
    - [expert_policy_rollouts, 4426.368508, 100849.1573, 1000]
    - [expert_policy_rollouts, 4567.278251, 102064.5236, 1000]
    - [expert_policy_rollouts, 4564.998239, 101411.4874, 1000]
    - [expert_policy_rollouts, 4654.572562, 103597.3638, 1000]
    - [expert_policy_rollouts, 1063.799356, 24412.0169, 252]
    - [expert_policy_rollouts, 2925.405078, 64700.42649, 1000]
    - [expert_policy_rollouts, 4642.035398, 101722.4669, 1000]
    - [expert_policy_rollouts, 4451.679536, 100755.9298, 1000]
    - [expert_policy_rollouts, 4328.118637, 98864.35807, 1000]
    - [expert_policy_rollouts, 4492.387946, 101019.6927, 1000]
    - [expert_policy_rollouts, 4689.797765, 103877.7052, 1000]
    - [non_expert_demos, 560.291428, 35673.51219, 1000]
    - [non_expert_demos, 851.0480317, 35761.03072, 1000]
    - [non_expert_demos, 295.8808268, 35616.16101, 1000]
    - [non_expert_demos, 841.5335258, 35706.57913, 1000]
    - [non_expert_demos, 851.8970256, 35845.33196, 1000]
    - [non_expert_demos, 852.7809493, 35863.57256, 1000]
    - [non_expert_demos, 451.744037, 36125.39912, 1000]
    - [non_expert_demos, 824.6002671, 35946.98102, 1000]
    - [non_expert_demos, 842.6573053, 35941.50831, 1000]
    - [non_expert_demos, 825.3701471, 35734.36307, 1000]
    - [non_expert_demos, 839.8825528, 35917.61812, 1000]
    - [non_expert_demos, 813.6113791, 35674.19964, 1000]
    - [non_expert_demos, 829.7060302, 35718.89002, 1000]
    - [non_expert_demos, 846.6551972, 35758.88684, 1000]
    - [non_expert_demos, 817.6618984, 35818.73907, 1000]
    - [non_expert_demos, 845.9031692, 35955.568, 1000]
    - [non_expert_demos, 845.2692949, 35654.64716, 1000]
    - [non_expert_demos, 821.2874739, 35683.22052, 1000]
    - [non_expert_demos, 829.1927565, 35581.4512, 1000]
    - [non_expert_demos, 845.245289, 35734.83671, 1000]
    - [learner_rollouts, -1547.454825, 38583.53457, 1000]
    - [learner_rollouts, -1136.321762, 39089.80802, 1000]
    - [learner_rollouts, -1458.250293, 38896.62789, 1000]
    - [learner_rollouts, -889.6702277, 38173.48536, 1000]
    - [learner_rollouts, -1019.083532, 39359.89677, 1000]
    - [learner_rollouts, -80.95348236, 8827.024011, 192]
    - [learner_rollouts, -1017.007556, 41129.31835, 1000]
    - [learner_rollouts, -893.8357313, 39322.0573, 1000]
    - [learner_rollouts, -940.6039602, 38118.14341, 1000]
    - [learner_rollouts, -510.0453927, 37207.01219, 1000]
    - [learner_rollouts, -973.9508981, 40525.40236, 1000]
    - [learner_rollouts, -1419.963778, 38654.89083, 1000]
    - [learner_rollouts, -1442.762487, 39313.57318, 1000]
    - [learner_rollouts, -1928.588237, 15914.30868, 1000]
    - [learner_rollouts, -1238.957452, 39149.43856, 1000]
    - [learner_rollouts, -1233.341886, 39141.84039, 1000]
    - [learner_rollouts, -1400.708899, 38812.30092, 1000]
    - [learner_rollouts, -1433.661628, 39136.22059, 1000]
    - [learner_rollouts, -1249.893378, 38999.85629, 1000]
    - [learner_rollouts, -1139.797485, 11781.54096, 1000]
    - [learner_rollouts, -384.7960806, 37639.1063, 1000]
    - [learner_rollouts, -917.2524451, 39258.02019, 1000]
    - [learner_rollouts, -146.7983725, 39330.75691, 1000]
    - [learner_rollouts, -1224.352502, 39283.95523, 1000]
    - [learner_rollouts, -1121.97478, 39181.32261, 1000]
    - [learner_rollouts, -992.966881, 39657.03947, 1000]
    - [learner_rollouts, -984.2887628, 39225.84916, 1000]
    - [learner_rollouts, -919.6461305, 39513.34152, 1000]
    - [learner_rollouts, -1325.999808, 38830.84383, 1000]
    - [learner_rollouts, -1011.665443, 39416.33047, 1000]
    - [learner_rollouts, -1514.6433, 38875.85024, 1000]
    - [learner_rollouts, -1211.955081, 39628.56886, 1000]
    - [learner_rollouts, -1089.256197, 38929.09946, 1000]
    - [learner_rollouts, -972.4355083, 37833.28705, 1000]
    - [learner_rollouts, -14.8068062, 700.2883471, 16]
    - [learner_rollouts, -997.6950034, 39474.29478, 1000]
    - [learner_rollouts, -920.9481883, 39612.5647, 1000]
    - [learner_rollouts, -1417.838936, 39231.45703, 1000]
    - [learner_rollouts, -1011.540924, 39376.24558, 1000]
    - [learner_rollouts, -912.6481742, 39847.90363, 1000]
    - [learner_rollouts, -1205.860359, 39183.19025, 1000]
    - [learner_rollouts, -1844.849005, 17782.56539, 1000]
    - [learner_rollouts, -1467.154554, 38824.67563, 1000]
    - [learner_rollouts, -1417.193138, 39241.66422, 1000]
    - [learner_rollouts, -1049.658437, 39280.23515, 1000]
    - [learner_rollouts, -1170.388692, 39140.99691, 1000]
    - [learner_rollouts, -6.982458126, 577.5596688, 12]
    - [learner_rollouts, -1477.966593, 39133.31826, 1000]
    - [learner_rollouts, -105.6977569, 39053.76245, 1000]
    - [learner_rollouts, -1144.984801, 39771.16012, 1000]
    - [learner_rollouts, -1112.265091, 39121.53857, 1000]
    - [learner_rollouts, -935.2358096, 39390.52559, 1000]
    - [learner_rollouts, -1040.108534, 39744.6247, 1000]
    - [learner_rollouts, -949.2211444, 38887.85178, 1000]
    - [learner_rollouts, -1191.17883, 39304.39035, 1000]
    - [learner_rollouts, -1270.343195, 38875.15121, 1000]
    - [learner_rollouts, -1128.749069, 39182.0741, 1000]
    - [learner_rollouts, -1139.121141, 39177.06352, 1000]
    - [learner_rollouts, -1466.94725, 39144.67568, 1000]
    - [learner_rollouts, -1212.30252, 38917.2551, 1000]
    - [learner_rollouts, -948.3861112, 39708.72104, 1000]
    - [learner_rollouts, -12.80726684, 761.9027591, 12]
    - [learner_rollouts, -1828.88462, 15661.05934, 1000]
    - [learner_rollouts, -1433.551374, 39004.64744, 1000]
    - [learner_rollouts, -880.2623273, 39435.04029, 1000]
    - [learner_rollouts, -1015.476245, 39079.59035, 1000]
    - [learner_rollouts, -1063.207689, 39140.37563, 1000]
    - [learner_rollouts, -933.1393726, 39444.73704, 1000]
    - [learner_rollouts, -1376.270837, 39184.75146, 1000]
    - [learner_rollouts, -976.4148189, 39241.43147, 1000]
    - [learner_rollouts, -1551.982052, 17283.72563, 1000]
    - [learner_rollouts, -1477.836987, 38960.1842, 1000]
    - [learner_rollouts, -1187.071429, 39791.77513, 1000]
    - [learner_rollouts, -16.39632907, 589.9097111, 11]
    - [learner_rollouts, -1531.839697, 38730.96743, 1000]
    - [learner_rollouts, -540.6107926, 38544.58976, 1000]
    - [learner_rollouts, -1016.256241, 39352.80081, 1000]
    - [learner_rollouts, -1521.941106, 38736.00691, 1000]
    - [learner_rollouts, -921.89598, 39532.74817, 1000]
    - [learner_rollouts, -596.5444315, 37867.47244, 1000]
wasserstein:
  w1: 1.29270151
  w2: 1.351208157
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 29107
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 42.83308432

# treward evaluate --reward runs/ant_standard_induction_trajectory_action_penalty_8_seed2/reward.yaml --policy runs/ant_standard_induction_trajectory_action_penalty_8_seed2/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -3.987*ankle_3_vel + 0.5313*ankle_4_vel - 282.9*ankle_3_vel^2 + 48.87*ankle_3_vel*ankle_4_vel - 65.9*ankle_3_vel^2*ankle_4_vel - 9.976*ankle_1 + 0.1138*torso_vz - 0.2659*torso_wx + 6.205*ankle_1*torso_vz - 3.633*ankle_1*torso_wx + 113.6*torso_vz*torso_wx + 291.4*ankle_1*torso_vz*torso_wx + 74.79*torso_z + 0.1169*torso_z*torso_vz - 1.273*torso_z*torso_wx + 295.6*torso_z*torso_vz*torso_wx - 0.9792*hip_2 + 157.2*torso_vx - 8.088*hip_2*torso_vx - 12.55*torso_z*ankle_4_vel - 1.22*torso_qw*hip_2*ankle_4 + 3.618*torso_qw*hip_2*ankle_3 + 0.7641*torso_qw*hip_4*ankle_4 - 1.849*hip_4*ankle_4^2 + 5.322*torso_qw*hip_2*ankle_2 + 9.84*hip_2*ankle_4^2 + 0.7498*torso_qw*ankle_3*hip_4 - 3.303*torso_qw*ankle_2*hip_4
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
  policy_file: runs/ant_standard_induction_trajectory_action_penalty_8_seed2/policy.bin
  pooled:
    episodes: 30
    return_mean: 1000.071971
    return_std: 437.772436
    mean_x_velocity: 0.8355534257
    mean_length: 784.8666667
  std_of_seed_means: 123.1993213
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 826.6835977
        return_std: 411.6564034
        mean_x_velocity: 0.7267019028
        mean_length: 747.5
        returns: [632.7255358, 1047.396779, 375.7376736, 977.2673135, 1074.629869, 240.1168574, 1160.317107, 251.3714212, 962.228928, 1545.044492]
        x_velocities: [0.02412079466, 0.5766252834, 1.240079597, 0.5115211985, 0.5769053329, 0.8946399644, 0.8120824038, 1.190517031, 0.4037423606, 1.036785062]
        lengths: [1000, 1000, 225, 1000, 1000, 206, 892, 152, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1071.951867
        return_std: 453.9532459
        mean_x_velocity: 0.9230432725
        mean_length: 771.3
        returns: [1482.275671, 385.0998243, 1130.215774, 1576.386048, 856.2858921, 822.1193541, 1520.189702, 1097.054163, 288.9198407, 1560.972402]
        x_velocities: [0.9850747488, 1.244297326, 0.56425347, 1.081223933, 0.9365182354, 0.1373725509, 1.012092202, 1.168705148, 1.037606285, 1.063288826]
        lengths: [1000, 233, 1000, 997, 636, 1000, 1000, 657, 190, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1101.580448
        return_std: 392.2567463
        mean_x_velocity: 0.8569151017
        mean_length: 835.8
        returns: [1582.890103, 1512.12245, 1088.387615, 606.4885731, 577.7179146, 705.1204015, 1512.211275, 795.979906, 1548.034251, 1086.85199]
        x_velocities: [1.150873556, 1.012423902, 0.5698660371, 0.9595543255, 1.091858916, 0.4134210508, 1.000627279, 0.8731800669, 1.06569082, 0.4316550644]
        lengths: [982, 1000, 1000, 420, 368, 1000, 1000, 588, 1000, 1000]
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
return_ratio: 0.2449579258
learned_return_gap: 49854.78505
correlation:
  pearson: 0.9786144179
  pearson_without_learner: 0.9977088968
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 88431.64844, 1000]
    - [expert_policy_rollouts, 4618.571769, 89662.64391, 1000]
    - [expert_policy_rollouts, 4713.150117, 91231.06208, 1000]
    - [expert_policy_rollouts, 4584.819919, 88160.46586, 1000]
    - [expert_policy_rollouts, 3115.990905, 64397.60819, 1000]
    - [expert_policy_rollouts, 4323.493769, 85867.58747, 1000]
    - [expert_policy_rollouts, 1426.172141, 28207.15071, 344]
    - [expert_policy_rollouts, 4687.118011, 89675.82752, 1000]
    - [expert_policy_rollouts, 4526.001707, 88402.11156, 1000]
    - [expert_policy_rollouts, 4421.071121, 87667.34662, 1000]
    - [expert_policy_rollouts, 4721.75916, 90920.91472, 1000]
    - [expert_policy_rollouts, 4462.975749, 87580.21246, 1000]
    - [expert_policy_rollouts, 4487.33758, 87491.26516, 1000]
    - [expert_policy_rollouts, 4743.405292, 91102.37392, 1000]
    - [expert_policy_rollouts, 1663.398642, 33663.00391, 415]
    - [expert_policy_rollouts, 4503.060514, 87392.46537, 1000]
    - [expert_policy_rollouts, 4874.589955, 93571.36353, 1000]
    - [expert_policy_rollouts, 4596.771937, 89617.45604, 1000]
    - [expert_policy_rollouts, 4438.499485, 88596.71844, 1000]
    - [expert_policy_rollouts, 4386.935092, 86187.64141, 1000]
    - [expert_policy_rollouts, 4715.277705, 90807.96779, 1000]
    - [expert_policy_rollouts, 4710.338422, 90737.46188, 1000]
    - [expert_policy_rollouts, 4475.328624, 87350.79952, 1000]
    - [expert_policy_rollouts, 4564.392425, 88633.37702, 1000]
    - [expert_policy_rollouts, 4239.173107, 83121.68543, 1000]
    - [expert_policy_rollouts, 4559.725431, 89068.97446, 1000]
    - [expert_policy_rollouts, 4430.643557, 87292.29739, 1000]
    - [expert_policy_rollouts, 4546.42194, 88364.76445, 1000]
    - [expert_policy_rollouts, 4338.351627, 86082.65955, 1000]
    - [expert_policy_rollouts, 4547.180916, 89064.77424, 1000]
    - [expert_policy_rollouts, 4686.01603, 90907.84042, 1000]
    - [expert_policy_rollouts, 4269.014017, 84540.66159, 1000]
    - [expert_policy_rollouts, 4401.10552, 87252.36434, 1000]
    - [expert_policy_rollouts, 4451.760018, 86940.1192, 1000]
    - [expert_policy_rollouts, 4457.259455, 86649.44274, 1000]
    - [expert_policy_rollouts, 4158.123039, 83622.81254, 1000]
    - [expert_policy_rollouts, 4537.628368, 88012.70073, 1000]
    - [expert_policy_rollouts, 4385.821469, 86535.90457, 1000]
    - [expert_policy_rollouts, 4428.636578, 87565.11621, 1000]
    - [expert_policy_rollouts, 4426.368508, 87421.79927, 1000]
    - [expert_policy_rollouts, 4567.278251, 88930.29348, 1000]
    - [expert_policy_rollouts, 4564.998239, 88370.59265, 1000]
    - [expert_policy_rollouts, 4654.572562, 90272.9953, 1000]
    - [expert_policy_rollouts, 1063.799356, 21101.67129, 252]
    - [expert_policy_rollouts, 2925.405078, 54995.84466, 1000]
    - [expert_policy_rollouts, 4642.035398, 88874.63752, 1000]
    - [expert_policy_rollouts, 4451.679536, 87383.40465, 1000]
    - [expert_policy_rollouts, 4328.118637, 85645.49206, 1000]
    - [expert_policy_rollouts, 4492.387946, 87749.39833, 1000]
    - [expert_policy_rollouts, 4689.797765, 90449.01205, 1000]
    - [non_expert_demos, 560.291428, 23878.92577, 1000]
    - [non_expert_demos, 851.0480317, 23978.71459, 1000]
    - [non_expert_demos, 295.8808268, 22894.08275, 1000]
    - [non_expert_demos, 841.5335258, 23943.82568, 1000]
    - [non_expert_demos, 851.8970256, 24108.96424, 1000]
    - [non_expert_demos, 852.7809493, 24058.98532, 1000]
    - [non_expert_demos, 451.744037, 23016.50429, 1000]
    - [non_expert_demos, 824.6002671, 24212.48427, 1000]
    - [non_expert_demos, 842.6573053, 24118.67123, 1000]
    - [non_expert_demos, 825.3701471, 24094.56429, 1000]
    - [non_expert_demos, 839.8825528, 24216.31798, 1000]
    - [non_expert_demos, 813.6113791, 24051.27926, 1000]
    - [non_expert_demos, 829.7060302, 24014.16817, 1000]
    - [non_expert_demos, 846.6551972, 23959.61536, 1000]
    - [non_expert_demos, 817.6618984, 24037.59963, 1000]
    - [non_expert_demos, 845.9031692, 24241.25244, 1000]
    - [non_expert_demos, 845.2692949, 23863.42094, 1000]
    - [non_expert_demos, 821.2874739, 23836.93292, 1000]
    - [non_expert_demos, 829.1927565, 23896.60322, 1000]
    - [non_expert_demos, 845.245289, 23949.89475, 1000]
    - [learner_rollouts, 638.6812129, 21848.84093, 469]
    - [learner_rollouts, 1478.392103, 47901.12649, 1000]
    - [learner_rollouts, 1531.85488, 48612.78437, 1000]
    - [learner_rollouts, 1314.207694, 44927.88695, 1000]
    - [learner_rollouts, 226.324092, 17144.77664, 1000]
    - [learner_rollouts, 1376.248657, 46364.73192, 1000]
    - [learner_rollouts, 777.0218658, 14163.32433, 1000]
    - [learner_rollouts, 172.9089842, 5408.682617, 113]
    - [learner_rollouts, 954.5287295, 29753.17122, 579]
    - [learner_rollouts, 1575.116203, 48967.3898, 1000]
    - [learner_rollouts, 1597.108598, 49037.87841, 1000]
    - [learner_rollouts, 1508.721186, 47411.23065, 1000]
    - [learner_rollouts, 1447.74354, 47720.40589, 1000]
    - [learner_rollouts, 515.7607943, 21451.25309, 1000]
    - [learner_rollouts, 242.7693402, 8711.559111, 206]
    - [learner_rollouts, 1483.166878, 47658.15941, 1000]
    - [learner_rollouts, 57.2175628, 5486.141117, 163]
    - [learner_rollouts, 1527.748321, 47681.5159, 1000]
    - [learner_rollouts, 1436.468987, 45724.85729, 1000]
    - [learner_rollouts, 1219.945275, 36053.33344, 1000]
    - [learner_rollouts, 651.7226759, 25276.11264, 603]
    - [learner_rollouts, 640.8223397, 23655.3986, 557]
    - [learner_rollouts, 1191.465885, 39219.41227, 826]
    - [learner_rollouts, 986.2100895, 23395.07928, 1000]
    - [learner_rollouts, 192.9809845, 6421.560251, 137]
    - [learner_rollouts, 782.6327494, 18274.55449, 1000]
    - [learner_rollouts, 1483.565287, 47814.37445, 1000]
    - [learner_rollouts, 1448.825243, 45868.42505, 1000]
    - [learner_rollouts, 589.7084914, 10944.44046, 1000]
    - [learner_rollouts, 43.41319033, 1998.018629, 44]
    - [learner_rollouts, 83.03356641, 9772.846073, 291]
    - [learner_rollouts, 873.0598507, 25770.35868, 1000]
    - [learner_rollouts, 1358.03377, 45599.33498, 1000]
    - [learner_rollouts, 1198.879643, 44132.4099, 1000]
    - [learner_rollouts, 1090.187972, 25909.19905, 1000]
    - [learner_rollouts, 333.4500036, 10341.38046, 210]
    - [learner_rollouts, 1504.634899, 47207.48835, 1000]
    - [learner_rollouts, 1406.002109, 47014.63153, 1000]
    - [learner_rollouts, 1343.919568, 45423.0226, 1000]
    - [learner_rollouts, 506.10289, 12626.06401, 1000]
    - [learner_rollouts, 256.3183673, 8031.207513, 179]
    - [learner_rollouts, 712.155527, 14946.31216, 1000]
    - [learner_rollouts, 1439.404511, 46257.63895, 1000]
    - [learner_rollouts, 948.2853027, 28884.92065, 1000]
    - [learner_rollouts, 1345.454103, 42858.1086, 890]
    - [learner_rollouts, 511.6759126, 17452.56427, 378]
    - [learner_rollouts, 859.8248319, 24248.2129, 1000]
    - [learner_rollouts, 1658.788107, 49740.42532, 1000]
    - [learner_rollouts, 1554.83554, 48213.9246, 1000]
    - [learner_rollouts, 693.5767104, 22274.7907, 470]
    - [learner_rollouts, 980.8963964, 31770.57901, 1000]
    - [learner_rollouts, 1287.041663, 45342.702, 1000]
    - [learner_rollouts, 175.4956929, 6676.06722, 163]
    - [learner_rollouts, 1417.22853, 46644.58136, 1000]
    - [learner_rollouts, 1432.846463, 46324.21083, 1000]
    - [learner_rollouts, 333.2185249, 13711.51089, 1000]
    - [learner_rollouts, 1372.657089, 45832.4031, 1000]
    - [learner_rollouts, 35.1695376, 1304.336108, 30]
    - [learner_rollouts, 793.525536, 29311.31645, 682]
    - [learner_rollouts, 1294.516543, 45492.00516, 1000]
    - [learner_rollouts, 153.1438999, 4890.886461, 100]
    - [learner_rollouts, 429.7832552, 12336.41607, 1000]
    - [learner_rollouts, 1482.923096, 47680.36968, 1000]
    - [learner_rollouts, 948.3088367, 25106.32022, 1000]
    - [learner_rollouts, 220.6920752, 7816.320088, 179]
    - [learner_rollouts, 855.6921895, 27154.73548, 571]
    - [learner_rollouts, 846.2246952, 27189.57618, 594]
    - [learner_rollouts, 8.484864186, 526.6049203, 14]
    - [learner_rollouts, 1494.102213, 47888.51489, 1000]
    - [learner_rollouts, 1011.429881, 32008.07732, 1000]
    - [learner_rollouts, 782.9995143, 25937.42278, 563]
    - [learner_rollouts, 1181.7492, 28225.11096, 1000]
    - [learner_rollouts, 620.4670061, 10489.29543, 1000]
    - [learner_rollouts, 1095.238295, 36300.17055, 776]
    - [learner_rollouts, 1394.70994, 45288.8965, 1000]
    - [learner_rollouts, 1620.14964, 48501.70381, 1000]
    - [learner_rollouts, 10.35264375, 2832.917945, 83]
    - [learner_rollouts, 1175.332879, 35655.89697, 1000]
    - [learner_rollouts, 793.7287426, 20720.20374, 1000]
    - [learner_rollouts, 486.087837, 20063.7056, 503]
wasserstein:
  w1: 1.398596776
  w2: 1.429169824
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 23546
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 51.02782319

# treward evaluate --reward runs/ant_second_bag_induction_trajectory_action_penalty_8/reward.yaml --policy runs/ant_second_bag_induction_trajectory_action_penalty_8/policy.bin --bag bags/ant_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: 1.057*hip_4 + 146.8*torso_vx + 0.2479*torso_wx + 11.05*hip_4*torso_vx - 55.25*hip_4*torso_wx + 4.665*torso_vx*torso_wx - 197*hip_4*torso_vx*torso_wx + 0.4218*torso_qx + 0.4077*hip_4_vel + 100.9*torso_qx*torso_vx + 107.2*torso_qx*hip_4_vel - 6.205*torso_vx*hip_4_vel + 1406*torso_qx*torso_vx*hip_4_vel + 246.6*torso_vx^2 + 20.33*hip_4*torso_vx^2 - 35.93*torso_qz - 12.64*torso_qx*torso_qz - 3.928*torso_qz*hip_4_vel - 920.7*torso_qx*torso_qz*hip_4_vel + 404.8*torso_vx^3 - 3.263*torso_qz^2*hip_4 - 10.43*torso_qz^2*hip_2 + 13.38*torso_qw*torso_qz*hip_2 + 17.31*torso_qz^2*hip_3 - 12.34*torso_qz*hip_2*hip_3 + 2.202*torso_qz*hip_2*ankle_2 + 53.48*torso_qz^2*ankle_2 + 22.19*torso_qz^3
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
  policy_file: runs/ant_second_bag_induction_trajectory_action_penalty_8/policy.bin
  pooled:
    episodes: 30
    return_mean: 1810.73555
    return_std: 866.3294015
    mean_x_velocity: 2.363941722
    mean_length: 816.7333333
  std_of_seed_means: 108.3181243
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1665.205241
        return_std: 835.4888469
        mean_x_velocity: 2.326751367
        mean_length: 809
        returns: [1912.263355, 1330.642891, 2650.678273, 2711.020554, 518.0551294, 2315.509073, 1777.409034, 465.4933288, 623.162717, 2347.818053]
        x_velocities: [2.147972361, 1.210062385, 2.907480255, 2.893713841, 2.470493328, 2.489121003, 2.966591885, 1.018377645, 2.380180102, 2.78352086]
        lengths: [1000, 1000, 1000, 1000, 227, 1000, 657, 1000, 285, 921]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1842.0891
        return_std: 954.2061731
        mean_x_velocity: 2.616638294
        mean_length: 727.3
        returns: [2338.190337, 2699.181943, 266.9080926, 2618.537203, 71.46690227, 2386.046604, 2465.832412, 1810.773667, 2661.749827, 1102.204007]
        x_velocities: [2.502471685, 2.938823626, 2.177786615, 2.849910773, 1.826521278, 2.527956507, 2.68026983, 2.867968082, 2.904538591, 2.890135953]
        lengths: [1000, 1000, 134, 1000, 56, 1000, 989, 675, 1000, 419]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1924.912309
        return_std: 779.634795
        mean_x_velocity: 2.148435505
        mean_length: 913.9
        returns: [2480.131804, 2381.68072, 1183.637771, 242.863856, 1290.231139, 2498.048007, 2331.104556, 1507.656048, 2592.125831, 2741.643352]
        x_velocities: [2.640446039, 2.505726113, 1.192039621, 1.866491431, 0.821034917, 2.633693384, 2.50159717, 1.519699443, 2.827678008, 2.975948928]
        lengths: [1000, 1000, 1000, 139, 1000, 1000, 1000, 1000, 1000, 1000]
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
  return_mean: 3968.316287
  return_std: 1100.769104
expert_reference: expert_demos
expert_return: 3968.316287
return_ratio: 0.4562981926
learned_return_gap: 64196.1045
correlation:
  pearson: 0.9921113084
  pearson_without_learner: 0.9968454066
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 128565.5119, 1000]
    - [expert_policy_rollouts, 4618.571769, 131641.977, 1000]
    - [expert_policy_rollouts, 4713.150117, 139630.3794, 1000]
    - [expert_policy_rollouts, 4584.819919, 127826.6502, 1000]
    - [expert_policy_rollouts, 3115.990905, 87002.9981, 1000]
    - [expert_policy_rollouts, 4323.493769, 121150.565, 1000]
    - [expert_policy_rollouts, 1426.172141, 38540.75675, 344]
    - [expert_policy_rollouts, 4687.118011, 133262.0539, 1000]
    - [expert_policy_rollouts, 4526.001707, 126838.5404, 1000]
    - [expert_policy_rollouts, 4421.071121, 125391.8456, 1000]
    - [expert_policy_rollouts, 4721.75916, 136811.894, 1000]
    - [expert_policy_rollouts, 4462.975749, 124929.8391, 1000]
    - [expert_policy_rollouts, 4487.33758, 128683.5863, 1000]
    - [expert_policy_rollouts, 4743.405292, 138403.5559, 1000]
    - [expert_policy_rollouts, 1663.398642, 44077.67686, 415]
    - [expert_policy_rollouts, 4503.060514, 124096.2856, 1000]
    - [expert_policy_rollouts, 4874.589955, 143357.3546, 1000]
    - [expert_policy_rollouts, 4596.771937, 131229.8424, 1000]
    - [expert_policy_rollouts, 4438.499485, 127671.1637, 1000]
    - [expert_policy_rollouts, 4386.935092, 124562.407, 1000]
    - [expert_policy_rollouts, 4715.277705, 136706.4995, 1000]
    - [expert_policy_rollouts, 4710.338422, 135524.7387, 1000]
    - [expert_policy_rollouts, 4475.328624, 127618.051, 1000]
    - [expert_policy_rollouts, 4564.392425, 129026.8714, 1000]
    - [expert_policy_rollouts, 4239.173107, 115092.0615, 1000]
    - [expert_policy_rollouts, 4559.725431, 131494.8159, 1000]
    - [expert_policy_rollouts, 4430.643557, 123640.3298, 1000]
    - [expert_policy_rollouts, 4546.42194, 128176.2958, 1000]
    - [expert_policy_rollouts, 4338.351627, 122561.8612, 1000]
    - [expert_policy_rollouts, 4547.180916, 130024.4005, 1000]
    - [expert_policy_rollouts, 4686.01603, 135772.4926, 1000]
    - [expert_policy_rollouts, 4269.014017, 119229.1081, 1000]
    - [expert_policy_rollouts, 4401.10552, 123292.7439, 1000]
    - [expert_policy_rollouts, 4451.760018, 124837.4727, 1000]
    - [expert_policy_rollouts, 4457.259455, 124323.3182, 1000]
    - [expert_policy_rollouts, 4158.123039, 114584.4942, 1000]
    - [expert_policy_rollouts, 4537.628368, 130376.9137, 1000]
    - [expert_policy_rollouts, 4385.821469, 125753.7214, 1000]
    - [expert_policy_rollouts, 4428.636578, 126828.345, 1000]
    - [expert_policy_rollouts, 4426.368508, 123914.8988, 1000]
    - [expert_policy_rollouts, 4567.278251, 132867.3808, 1000]
    - [expert_policy_rollouts, 4564.998239, 129879.2452, 1000]
    - [expert_policy_rollouts, 4654.572562, 135610.8726, 1000]
    - [expert_policy_rollouts, 1063.799356, 29702.98242, 252]
    - [expert_policy_rollouts, 2925.405078, 73344.0138, 1000]
    - [expert_policy_rollouts, 4642.035398, 134901.6807, 1000]
    - [expert_policy_rollouts, 4451.679536, 125234.5656, 1000]
    - [expert_policy_rollouts, 4328.118637, 120613.2531, 1000]
    - [expert_policy_rollouts, 4492.387946, 127946.8911, 1000]
    - [expert_policy_rollouts, 4689.797765, 133624.489, 1000]
    - [non_expert_demos, 2.920107101, 71.28798634, 11]
    - [non_expert_demos, 492.0856406, -1488.805838, 1000]
    - [non_expert_demos, 840.5206635, 4841.092345, 1000]
    - [non_expert_demos, 833.5613407, 1938.631224, 1000]
    - [non_expert_demos, 455.6044959, -1375.749115, 1000]
    - [non_expert_demos, 833.5950364, 7857.74285, 1000]
    - [non_expert_demos, 397.9001417, -1930.817373, 1000]
    - [non_expert_demos, 846.5624085, 5397.213722, 1000]
    - [non_expert_demos, 812.4033605, 10914.16958, 1000]
    - [non_expert_demos, 848.79412, 4274.173831, 1000]
    - [non_expert_demos, 845.7305899, -256.6987932, 1000]
    - [non_expert_demos, 264.2317075, -19.2614887, 1000]
    - [non_expert_demos, 525.3138227, -2947.157972, 1000]
    - [non_expert_demos, 846.1237607, 5614.642487, 1000]
    - [non_expert_demos, 289.605519, -987.5797892, 1000]
    - [non_expert_demos, 846.2580979, -173.4501089, 1000]
    - [non_expert_demos, 847.4106303, 2440.491248, 1000]
    - [non_expert_demos, 858.2519544, 2671.58755, 1000]
    - [non_expert_demos, 367.5925169, -5426.488429, 1000]
    - [non_expert_demos, 803.1340551, 12464.82759, 1000]
    - [learner_rollouts, 2555.779679, 67510.76229, 1000]
    - [learner_rollouts, 2553.848427, 67885.07533, 1000]
    - [learner_rollouts, 2448.394673, 62234.83211, 1000]
    - [learner_rollouts, 369.1042917, 9660.195327, 167]
    - [learner_rollouts, 2603.776668, 67694.33415, 1000]
    - [learner_rollouts, 212.020445, 16630.27254, 1000]
    - [learner_rollouts, 576.108742, 15115.72597, 237]
    - [learner_rollouts, 2735.089155, 72766.34838, 1000]
    - [learner_rollouts, 628.7994621, 16981.15442, 262]
    - [learner_rollouts, 2512.550823, 65714.76041, 1000]
    - [learner_rollouts, 2630.988195, 69751.26153, 1000]
    - [learner_rollouts, 2352.913311, 62015.39416, 1000]
    - [learner_rollouts, 730.7213607, 18724.57947, 328]
    - [learner_rollouts, 1010.665619, 26434.82761, 426]
    - [learner_rollouts, 296.9892313, 7908.102482, 131]
    - [learner_rollouts, 2519.375056, 67337.54165, 1000]
    - [learner_rollouts, 2281.518087, 59798.56176, 1000]
    - [learner_rollouts, 2223.757797, 59368.32704, 1000]
    - [learner_rollouts, 1316.616454, 32702.62813, 1000]
    - [learner_rollouts, 567.1554803, 11232.13459, 1000]
    - [learner_rollouts, 2660.394064, 70697.17419, 1000]
    - [learner_rollouts, 205.6010559, 5449.199897, 97]
    - [learner_rollouts, 583.060347, 14855.12724, 231]
    - [learner_rollouts, 51.53028646, 1249.682441, 43]
    - [learner_rollouts, 2441.851117, 64401.2874, 1000]
    - [learner_rollouts, 37.50293394, 936.3174501, 30]
    - [learner_rollouts, 2501.146985, 64554.351, 1000]
    - [learner_rollouts, 585.601484, 14655.94722, 254]
    - [learner_rollouts, 2549.72463, 66750.78424, 1000]
    - [learner_rollouts, 2715.297776, 73847.83436, 1000]
    - [learner_rollouts, 2560.804145, 67968.97852, 1000]
    - [learner_rollouts, 1399.897795, 35914.22099, 553]
    - [learner_rollouts, 1203.790056, 32592.24092, 450]
    - [learner_rollouts, 2621.869873, 68015.21623, 1000]
    - [learner_rollouts, 2432.95716, 63437.49289, 1000]
    - [learner_rollouts, 2375.507842, 61128.3231, 1000]
    - [learner_rollouts, 2567.12813, 67827.26932, 1000]
    - [learner_rollouts, 45.39434902, 11940.3684, 1000]
    - [learner_rollouts, 2247.816731, 58237.61024, 1000]
    - [learner_rollouts, 2714.255623, 73161.28271, 1000]
    - [learner_rollouts, 2818.397028, 75448.84193, 1000]
    - [learner_rollouts, 1882.971195, 48965.78144, 1000]
    - [learner_rollouts, 803.7635647, 21667.88456, 328]
    - [learner_rollouts, 2076.704159, 55022.25277, 849]
    - [learner_rollouts, 83.35514859, 2300.188104, 51]
    - [learner_rollouts, 1620.427141, 44386.43, 1000]
    - [learner_rollouts, 205.2837777, 18656.27527, 1000]
    - [learner_rollouts, 2490.824383, 64488.51716, 1000]
    - [learner_rollouts, 42.10001875, 911.5637559, 28]
    - [learner_rollouts, 942.853193, 28997.73458, 1000]
    - [learner_rollouts, 1438.64002, 37685.62317, 607]
    - [learner_rollouts, 2201.781421, 56887.90497, 887]
    - [learner_rollouts, 422.0855568, 11470.87964, 167]
    - [learner_rollouts, 2731.363714, 72398.01787, 1000]
    - [learner_rollouts, 2425.858219, 61586.39347, 1000]
    - [learner_rollouts, 2603.300878, 69519.90413, 1000]
    - [learner_rollouts, 2492.201449, 65068.16256, 1000]
    - [learner_rollouts, -115.3194077, 10430.78057, 1000]
    - [learner_rollouts, 248.2223027, 6120.57568, 142]
    - [learner_rollouts, 96.73866086, 2348.89362, 75]
    - [learner_rollouts, 2378.19224, 62301.18036, 1000]
    - [learner_rollouts, 1728.264218, 47944.58873, 1000]
    - [learner_rollouts, 2678.374806, 69419.14946, 1000]
    - [learner_rollouts, 2360.020947, 61272.13994, 1000]
    - [learner_rollouts, 1574.880219, 33183.51722, 1000]
    - [learner_rollouts, 684.6738688, 17124.97296, 338]
    - [learner_rollouts, 1380.646724, 42505.27568, 1000]
    - [learner_rollouts, 210.2478534, 5222.849793, 112]
    - [learner_rollouts, 1688.36694, 40526.12448, 1000]
    - [learner_rollouts, 1428.42865, 38600.16756, 570]
    - [learner_rollouts, 753.2937396, 18967.68421, 323]
    - [learner_rollouts, 1015.041615, 25079.58069, 437]
    - [learner_rollouts, 846.4951517, 18690.02273, 1000]
    - [learner_rollouts, 1009.976301, 24863.62948, 1000]
    - [learner_rollouts, 2344.821718, 61556.72115, 1000]
    - [learner_rollouts, 44.70231854, 3444.847956, 1000]
    - [learner_rollouts, 2020.999564, 52475.23076, 1000]
    - [learner_rollouts, 1226.146275, 31145.46457, 1000]
    - [learner_rollouts, 2813.369962, 75898.70719, 1000]
    - [learner_rollouts, 1145.218001, 18793.49309, 1000]
wasserstein:
  w1: 0.7277565044
  w2: 0.8019470358
  states_per_set: 1000
  expert_states_available: 138781
  learner_states_available: 24502
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 41.52732561

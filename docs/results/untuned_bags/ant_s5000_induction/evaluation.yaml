# treward evaluate --reward runs/ant_s5000_L3/reward.yaml --policy runs/ant_s5000_L3/policy.bin --bag bags/ant_s5000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: 89.67*torso_qw - 3.386*ankle_3_vel + 0.3046*ankle_4_vel - 5.161*torso_qw*ankle_3_vel + 0.5495*torso_qw*ankle_4_vel - 98.43*ankle_3_vel*ankle_4_vel - 136.3*torso_qw*ankle_3_vel*ankle_4_vel + 65.64*torso_z + 20.64*hip_1 + 0.03621*torso_vz + 36.51*torso_z*hip_1 - 0.115*torso_z*torso_vz - 8.063*hip_1*torso_vz - 24.95*torso_z*hip_1*torso_vz - 18.6*ankle_4 - 0.9202*hip_1_vel + 20.01*torso_qw*ankle_4 - 1.8*torso_qw*hip_1_vel - 34.7*ankle_4*hip_1_vel - 61.32*torso_qw*ankle_4*hip_1_vel + 186.4*torso_vx + 293.1*hip_1*torso_vx + 333.4*ankle_4*torso_vx - 360.1*torso_qz*torso_vx + 331.8*ankle_1*torso_vx + 541.6*hip_1*ankle_1*torso_vx + 190.6*hip_3^2*torso_vx + 64.67*hip_3*torso_vx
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
  policy_file: runs/ant_s5000_L3/policy.bin
  pooled:
    episodes: 30
    return_mean: 1104.34396
    return_std: 488.3258909
    mean_x_velocity: 1.197854579
    mean_length: 877.7
  std_of_seed_means: 58.97734148
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1186.195875
        return_std: 448.5253244
        mean_x_velocity: 1.100122749
        mean_length: 986.5
        returns: [1572.326141, 1561.867731, 587.8429737, 417.7183486, 1362.849437, 1464.9107, 1502.131788, 1467.361551, 523.6813858, 1401.268693]
        x_velocities: [1.576149204, 1.552090461, 0.1658343427, 0.181540304, 1.398512937, 1.430304186, 1.528336338, 1.488946486, 0.05821843964, 1.621294788]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 865]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1077.299222
        return_std: 508.4574604
        mean_x_velocity: 1.34675415
        mean_length: 810.2
        returns: [1560.136575, 1354.75976, 325.2672166, 869.5418767, 914.5993257, 1528.948412, 1040.472792, 1561.615279, 82.21499881, 1535.435983]
        x_velocities: [1.546775737, 1.310947867, 1.437913732, 1.392143063, 1.612179495, 1.525005791, 1.531158175, 1.56386176, 0.03670456358, 1.51085132]
        lengths: [1000, 1000, 222, 610, 576, 1000, 694, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1049.536783
        return_std: 495.2247883
        mean_x_velocity: 1.146686839
        mean_length: 836.4
        returns: [809.0905407, 1545.680706, 762.3416138, 951.6553909, 538.1768593, 1511.492436, 17.24711048, 1587.299036, 1380.485981, 1391.89816]
        x_velocities: [1.581210672, 1.538910053, 0.6795672799, 0.6969090549, 0.1117606482, 1.507400064, 0.7276498103, 1.562743767, 1.688959185, 1.371757857]
        lengths: [523, 1000, 1000, 1000, 1000, 1000, 28, 1000, 813, 1000]
expert_policy:
  policy_file: data/policies/ant_expert.bin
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
  return_mean: 4024.780958
  return_std: 938.4406496
expert_reference: expert_demos
expert_return: 4024.780958
return_ratio: 0.2743861024
learned_return_gap: 189741.1257
correlation:
  pearson: 0.970345229
  pearson_without_learner: 0.9950713951
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 383501.5083, 1000]
    - [expert_policy_rollouts, 4618.571769, 387603.9435, 1000]
    - [expert_policy_rollouts, 4713.150117, 395394.3828, 1000]
    - [expert_policy_rollouts, 4584.819919, 380571.9736, 1000]
    - [expert_policy_rollouts, 3115.990905, 265754.1989, 1000]
    - [expert_policy_rollouts, 4323.493769, 368945.3973, 1000]
    - [expert_policy_rollouts, 1426.172141, 120371.0885, 344]
    - [expert_policy_rollouts, 4687.118011, 389223.9177, 1000]
    - [expert_policy_rollouts, 4526.001707, 380628.1086, 1000]
    - [expert_policy_rollouts, 4421.071121, 379308.8247, 1000]
    - [expert_policy_rollouts, 4721.75916, 394928.2914, 1000]
    - [expert_policy_rollouts, 4462.975749, 375625.4144, 1000]
    - [expert_policy_rollouts, 4487.33758, 378610.6487, 1000]
    - [expert_policy_rollouts, 4743.405292, 394086.239, 1000]
    - [expert_policy_rollouts, 1663.398642, 142713.3264, 415]
    - [expert_policy_rollouts, 4503.060514, 375786.9951, 1000]
    - [expert_policy_rollouts, 4874.589955, 401851.0127, 1000]
    - [expert_policy_rollouts, 4596.771937, 388346.6533, 1000]
    - [expert_policy_rollouts, 4438.499485, 380423.8134, 1000]
    - [expert_policy_rollouts, 4386.935092, 374399.213, 1000]
    - [expert_policy_rollouts, 4715.277705, 391263.1144, 1000]
    - [expert_policy_rollouts, 4710.338422, 392646.2542, 1000]
    - [expert_policy_rollouts, 4475.328624, 377490.0873, 1000]
    - [expert_policy_rollouts, 4564.392425, 382620.1221, 1000]
    - [expert_policy_rollouts, 4239.173107, 364403.3761, 1000]
    - [expert_policy_rollouts, 4559.725431, 384053.5448, 1000]
    - [expert_policy_rollouts, 4430.643557, 377050.3931, 1000]
    - [expert_policy_rollouts, 4546.42194, 381140.4599, 1000]
    - [expert_policy_rollouts, 4338.351627, 369889.9067, 1000]
    - [expert_policy_rollouts, 4547.180916, 386302.9233, 1000]
    - [expert_policy_rollouts, 4686.01603, 391168.3484, 1000]
    - [expert_policy_rollouts, 4269.014017, 368897.922, 1000]
    - [expert_policy_rollouts, 4401.10552, 371701.9596, 1000]
    - [expert_policy_rollouts, 4451.760018, 378225.8545, 1000]
    - [expert_policy_rollouts, 4457.259455, 377534.445, 1000]
    - [expert_policy_rollouts, 4158.123039, 362743.9741, 1000]
    - [expert_policy_rollouts, 4537.628368, 385464.2459, 1000]
    - [expert_policy_rollouts, 4385.821469, 378497.3387, 1000]
    - [expert_policy_rollouts, 4428.636578, 378503.7638, 1000]
    - [expert_policy_rollouts, 4426.368508, 375628.5781, 1000]
    - [expert_policy_rollouts, 4567.278251, 387264.7116, 1000]
    - [expert_policy_rollouts, 4564.998239, 384748.7139, 1000]
    - [expert_policy_rollouts, 4654.572562, 387098.0611, 1000]
    - [expert_policy_rollouts, 1063.799356, 92374.31838, 252]
    - [expert_policy_rollouts, 2925.405078, 223374.917, 1000]
    - [expert_policy_rollouts, 4642.035398, 388633.4783, 1000]
    - [expert_policy_rollouts, 4451.679536, 374181.4109, 1000]
    - [expert_policy_rollouts, 4328.118637, 367634.5758, 1000]
    - [expert_policy_rollouts, 4492.387946, 380308.3939, 1000]
    - [expert_policy_rollouts, 4689.797765, 387725.2865, 1000]
    - [non_expert_demos, 718.6492451, 45046.27193, 1000]
    - [non_expert_demos, 800.6878742, 101502.6979, 1000]
    - [non_expert_demos, 834.2542059, 103775.7229, 1000]
    - [non_expert_demos, 274.3523682, 4900.686813, 1000]
    - [non_expert_demos, 789.13196, 86166.82359, 1000]
    - [non_expert_demos, 776.0291756, 79733.39907, 1000]
    - [non_expert_demos, 775.7489393, 91158.27236, 1000]
    - [non_expert_demos, 851.5053553, 101206.5932, 1000]
    - [non_expert_demos, 850.4903572, 102706.1016, 1000]
    - [non_expert_demos, 852.714052, 103286.8391, 1000]
    - [non_expert_demos, 338.3787263, 100490.3878, 1000]
    - [non_expert_demos, 855.995901, 102313.9304, 1000]
    - [non_expert_demos, 800.8109008, 90750.25715, 1000]
    - [non_expert_demos, 756.5805434, 81194.21411, 1000]
    - [non_expert_demos, 835.2959322, 100900.8941, 1000]
    - [non_expert_demos, 841.4853354, 101599.0638, 1000]
    - [non_expert_demos, 843.0533895, 102524.8852, 1000]
    - [non_expert_demos, 408.6137453, 103604.8978, 1000]
    - [non_expert_demos, 460.45838, 104072.6288, 1000]
    - [non_expert_demos, 841.4471769, 100987.3535, 1000]
    - [learner_rollouts, 1640.067131, 225131.1191, 1000]
    - [learner_rollouts, 1481.152795, 209892.9115, 1000]
    - [learner_rollouts, 1386.717285, 203189.4015, 1000]
    - [learner_rollouts, 771.2748606, 101505.7113, 1000]
    - [learner_rollouts, 1097.690021, 132428.6217, 1000]
    - [learner_rollouts, 1489.696683, 213584.2253, 1000]
    - [learner_rollouts, 998.822152, 142017.6586, 1000]
    - [learner_rollouts, 417.59507, 35152.99202, 1000]
    - [learner_rollouts, 746.1568521, 90605.20019, 1000]
    - [learner_rollouts, 1023.955693, 142981.2148, 1000]
    - [learner_rollouts, 46.08570522, 7877.348254, 45]
    - [learner_rollouts, 744.2138681, 106325.4137, 498]
    - [learner_rollouts, 1135.310645, 155670.7064, 693]
    - [learner_rollouts, 1527.263953, 215096.9094, 1000]
    - [learner_rollouts, 653.390253, 89837.04815, 409]
    - [learner_rollouts, 1573.5897, 219794.2829, 1000]
    - [learner_rollouts, 134.5939059, 20443.50881, 102]
    - [learner_rollouts, 157.9121995, 22827.12594, 110]
    - [learner_rollouts, 1535.942672, 217248.1625, 1000]
    - [learner_rollouts, 1502.664638, 215561.9563, 1000]
    - [learner_rollouts, 958.733042, 138572.7375, 680]
    - [learner_rollouts, 1457.647086, 210407.7151, 1000]
    - [learner_rollouts, 711.6770656, 101807.1128, 477]
    - [learner_rollouts, 779.3823262, 115501.9699, 582]
    - [learner_rollouts, 1590.851473, 219887.3868, 1000]
    - [learner_rollouts, 1391.22005, 202610.0401, 1000]
    - [learner_rollouts, 1497.086417, 211765.8034, 1000]
    - [learner_rollouts, 1596.585707, 221318.0203, 1000]
    - [learner_rollouts, 1604.506494, 220577.4686, 1000]
    - [learner_rollouts, 319.6027559, 44088.13481, 197]
    - [learner_rollouts, 76.67117505, 16385.15711, 104]
    - [learner_rollouts, 1487.634069, 210891.0759, 1000]
    - [learner_rollouts, 619.7969243, 99135.71306, 509]
    - [learner_rollouts, 436.504353, 65095.02467, 1000]
    - [learner_rollouts, 1334.816086, 200090.619, 1000]
    - [learner_rollouts, 846.068436, 122088.1923, 1000]
    - [learner_rollouts, 1589.977039, 220957.853, 1000]
    - [learner_rollouts, 332.9604526, 48083.93622, 228]
    - [learner_rollouts, 36.91849059, 39760.82187, 1000]
    - [learner_rollouts, 963.1097989, 127177.4965, 1000]
    - [learner_rollouts, 1558.932247, 217910.0648, 1000]
    - [learner_rollouts, 1438.024901, 205822.222, 1000]
    - [learner_rollouts, 1592.769394, 220033.3045, 1000]
    - [learner_rollouts, 1577.333933, 221425.4732, 1000]
    - [learner_rollouts, 532.3546457, 75827.78328, 342]
    - [learner_rollouts, 1026.682091, 116942.8472, 1000]
    - [learner_rollouts, 1192.379102, 159000.9372, 1000]
    - [learner_rollouts, 1539.894477, 218268.482, 1000]
    - [learner_rollouts, 82.43059094, 10461.62214, 48]
    - [learner_rollouts, 220.6527716, 32574.55737, 158]
    - [learner_rollouts, 1303.950367, 171393.2455, 1000]
    - [learner_rollouts, 252.6878829, 38605.01478, 195]
    - [learner_rollouts, 846.9705834, 119220.4541, 536]
    - [learner_rollouts, 1445.693815, 210967.0592, 1000]
    - [learner_rollouts, 1412.670242, 200214.9762, 932]
    - [learner_rollouts, 713.0860546, 93576.31043, 1000]
    - [learner_rollouts, 1079.917481, 170321.7603, 898]
    - [learner_rollouts, 1670.765299, 227595.7039, 1000]
    - [learner_rollouts, 315.8970502, 44727.15378, 1000]
    - [learner_rollouts, 1226.015263, 161555.5775, 1000]
    - [learner_rollouts, 1349.484961, 202121.1748, 1000]
    - [learner_rollouts, 1503.699606, 215881.9639, 1000]
    - [learner_rollouts, 1505.482138, 212358.3409, 991]
    - [learner_rollouts, 193.5722489, 30652.32955, 163]
    - [learner_rollouts, 363.3390932, 72360.96226, 1000]
    - [learner_rollouts, 862.8623684, 90193.70709, 1000]
    - [learner_rollouts, 611.3655022, 42657.21366, 1000]
    - [learner_rollouts, 1472.528943, 212138.9005, 1000]
    - [learner_rollouts, 1272.029419, 163739.7265, 1000]
    - [learner_rollouts, 1414.360181, 205624.8571, 1000]
    - [learner_rollouts, 735.6332646, 47344.68624, 1000]
    - [learner_rollouts, 949.9340725, 103143.6975, 1000]
    - [learner_rollouts, 494.9160897, 67289.44849, 306]
    - [learner_rollouts, 485.0346421, 65233.86398, 296]
    - [learner_rollouts, 960.315748, 85268.82611, 1000]
    - [learner_rollouts, 687.2045815, 22018.64869, 1000]
    - [learner_rollouts, 688.9329992, 54343.65437, 1000]
    - [learner_rollouts, 1581.167372, 219705.9394, 1000]
    - [learner_rollouts, 1069.802434, 152720.3809, 730]
    - [learner_rollouts, 1398.434859, 207697.4838, 1000]
wasserstein:
  w1: 0.9783750799
  w2: 1.013937536
  states_per_set: 1000
  expert_states_available: 141809
  learner_states_available: 26331
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.25 x the demos' distance per episode (torso_vx+torso_vy 1.17, the demos' 4.36), below 0.80; largest gap ankle_2_vel 3.04 spreads, beyond 2.00: it moves otherwise than the demos; next ankle_3 2.82, ankle_2 2.73; demos against demos 0.25"
  largest_gap: 3.037103976
  largest_gap_state: ankle_2_vel
  mean_gap: 0.9730060521
  demos_against_demos_gap: 0.2502816266
  gap_limit: 2
  episode_length: 877.7
  demo_episode_length: 945.3933333
  length_ratio: 0.9283966462
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: torso_vx+torso_vy
  demo_speed: 4.364851796
  speed: 1.171372213
  progress_ratio: 0.2491489023
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [ankle_2_vel, 3.037103976, -0.01731478011, -0.01961181389, 0.5228525854]
    - [ankle_3, 2.824223902, -0.8882619027, -0.5477775004, 0.120744481]
    - [ankle_2, 2.729192072, -0.8590747778, -0.5436556633, 0.1165197722]
    - [ankle_1, 2.409584269, 1.009777792, 0.591682138, 0.1735786946]
    - [torso_vx, 2.315379555, 1.184608917, 4.361261825, 1.371979338]
    - [ankle_3_vel, 1.715515355, -0.01752950582, -0.02092848612, 0.5999278266]
    - [torso_qz, 1.522614315, -0.144896025, -0.3232801768, 0.1177105791]
    - [ankle_4, 1.042380901, 0.753961738, 0.6029432449, 0.1459700233]
    - [torso_qy, 0.9245655301, 0.07131195755, -0.02459899492, 0.1408522985]
    - [torso_qw, 0.9172063535, 0.7702946955, 0.9009639679, 0.1791953431]
    - [torso_qx, 0.8274997453, 0.06536326436, -0.01194339343, 0.1311486915]
    - [torso_z, 0.6995537963, 0.5820060477, 0.5624777662, 0.1162872199]
    - [hip_3, 0.6116284929, 0.1717777455, 0.3412804181, 0.2803640517]
    - [torso_vy, 0.5542623518, -0.3024049563, 0.1769929321, 0.8661827611]
    - [hip_4_vel, 0.5009170245, -0.01055594689, 0.04450282067, 5.805764689]
    - [hip_4, 0.4593512276, 0.2768412572, 0.08488149263, 0.4258034302]
    - [torso_vz, 0.4121141258, 0.0008301222461, -6.671019255e-05, 1.07726699]
    - [hip_1_vel, 0.4105132795, 0.001658288819, -0.004588067, 1.448174716]
    - [hip_3_vel, 0.3836015105, -0.005220167799, -0.004364371586, 2.685813019]
    - [hip_1, 0.365849911, 0.5093830416, 0.4832453033, 0.09528108061]
    - [ankle_4_vel, 0.3203385551, 0.01260860314, 0.02707798033, 2.658547183]
    - [torso_wy, 0.2913942616, -0.01051292279, -0.01119434483, 1.268328066]
    - [hip_2_vel, 0.251515134, -0.0001501633871, 0.0210652699, 5.918889482]
    - [torso_wz, 0.238159516, 0.02752839142, -0.02727260001, 0.9339403828]
    - [hip_2, 0.1881366869, 0.02279810391, -0.05397460884, 0.4399711946]
    - [ankle_1_vel, 0.1807581664, 0.001207408879, 0.0393410722, 2.359641435]
    - [torso_wx, 0.1378033929, -0.009619134413, 0.007392855199, 1.150471362]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.00 x the demos' distance per episode (torso_vx+torso_vy 0.01, the demos' 4.36), below 0.80; largest gap ankle_3 5.37 spreads, beyond 2.00: it moves otherwise than the demos; next ankle_1 3.43, ankle_4 3.42; demos against demos 0.25"
  largest_gap: 5.365778949
  largest_gap_state: ankle_3
  mean_gap: 1.130485871
  demos_against_demos_gap: 0.2502816266
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 945.3933333
  length_ratio: 1.057760791
  min_length_ratio: 0.8
  episodes: 20
  base_travels: true
  travel_state: torso_vx+torso_vy
  demo_speed: 4.364851796
  speed: 0.01302064235
  progress_ratio: 0.003155370581
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [ankle_3, 5.365778949, -1.195587437, -0.5477775004, 0.120744481]
    - [ankle_1, 3.431827808, 1.186456258, 0.591682138, 0.1735786946]
    - [ankle_4, 3.421919575, 1.102419898, 0.6029432449, 0.1459700233]
    - [torso_vx, 3.169522319, 0.01275324681, 4.361261825, 1.371979338]
    - [torso_qz, 2.01867564, -0.1979066177, -0.3232801768, 0.1177105791]
    - [hip_2, 1.242480398, 0.4832412815, -0.05397460884, 0.4399711946]
    - [hip_4, 1.032861625, -0.3437095216, 0.08488149263, 0.4258034302]
    - [hip_1, 0.8482044945, 0.4172910898, 0.4832453033, 0.09528108061]
    - [torso_vz, 0.8007138905, -0.00369705631, -6.671019255e-05, 1.07726699]
    - [torso_qx, 0.7958138051, -0.02817617334, -0.01194339343, 0.1311486915]
    - [torso_vy, 0.7641114536, 0.006852961283, 0.1769929321, 0.8661827611]
    - [hip_4_vel, 0.7070625687, -0.004611613343, 0.04450282067, 5.805764689]
    - [torso_z, 0.6992365421, 0.5889701677, 0.5624777662, 0.1162872199]
    - [hip_2_vel, 0.6969510098, 0.01105577448, 0.0210652699, 5.918889482]
    - [torso_wx, 0.6605909407, -0.002178228151, 0.007392855199, 1.150471362]
    - [torso_wy, 0.6489504179, 9.155201885e-05, -0.01119434483, 1.268328066]
    - [torso_wz, 0.6362221386, -0.007887357525, -0.02727260001, 0.9339403828]
    - [hip_3_vel, 0.5289804779, 0.009965037311, -0.004364371586, 2.685813019]
    - [ankle_4_vel, 0.5113470497, 0.01319146905, 0.02707798033, 2.658547183]
    - [torso_qy, 0.4821414267, -0.09054004577, -0.02459899492, 0.1408522985]
    - [hip_3, 0.4487445654, 0.4617586348, 0.3412804181, 0.2803640517]
    - [torso_qw, 0.4201363824, 0.8648419642, 0.9009639679, 0.1791953431]
    - [hip_1_vel, 0.360703736, 0.008863703241, -0.004588067, 1.448174716]
    - [ankle_1_vel, 0.3554073319, 0.02051683866, 0.0393410722, 2.359641435]
    - [ankle_3_vel, 0.1797069854, -0.01792298418, -0.02092848612, 0.5999278266]
    - [ankle_2, 0.1494549305, -0.5608989802, -0.5436556633, 0.1165197722]
    - [ankle_2_vel, 0.145572062, -0.005353115463, -0.01961181389, 0.5228525854]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
expert_policy_verdict:
  verdict: does
  summary: does what the demos do (its base covers 0.98 x the demos' distance per episode (torso_vx+torso_vy 4.54, the demos' 4.36); episodes 894 steps, the demos' 945; largest gap torso_vx 0.13 spreads)
  largest_gap: 0.130700836
  largest_gap_state: torso_vx
  mean_gap: 0.04069225126
  demos_against_demos_gap: 0.2502816266
  gap_limit: 2
  episode_length: 893.8333333
  demo_episode_length: 945.3933333
  length_ratio: 0.9454618536
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: torso_vx+torso_vy
  demo_speed: 4.364851796
  speed: 4.544348304
  progress_ratio: 0.9843422346
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [torso_vx, 0.130700836, 4.540547307, 4.361261825, 1.371979338]
    - [torso_qy, 0.1109162164, -0.03939029582, -0.02459899492, 0.1408522985]
    - [ankle_2_vel, 0.08879760595, -0.01499764309, -0.01961181389, 0.5228525854]
    - [ankle_3_vel, 0.08672895089, -0.01716557418, -0.02092848612, 0.5999278266]
    - [hip_3, 0.08042108028, 0.3637034562, 0.3412804181, 0.2803640517]
    - [ankle_3, 0.06749341581, -0.5399974948, -0.5477775004, 0.120744481]
    - [torso_qz, 0.05418685776, -0.3292982868, -0.3232801768, 0.1177105791]
    - [torso_qx, 0.05355010142, -0.01255824621, -0.01194339343, 0.1311486915]
    - [torso_qw, 0.05277438123, 0.9099063255, 0.9009639679, 0.1791953431]
    - [ankle_2, 0.05129961839, -0.5380754275, -0.5436556633, 0.1165197722]
    - [ankle_1, 0.03871104915, 0.5977625611, 0.591682138, 0.1735786946]
    - [hip_3_vel, 0.03413908102, -0.004467640091, -0.004364371586, 2.685813019]
    - [ankle_4, 0.03136589298, 0.5983851017, 0.6029432449, 0.1459700233]
    - [torso_z, 0.02903665315, 0.5650574722, 0.5624777662, 0.1162872199]
    - [torso_wz, 0.02730678842, -0.031111109, -0.02727260001, 0.9339403828]
    - [ankle_1_vel, 0.02603340566, 0.03756843349, 0.0393410722, 2.359641435]
    - [torso_vy, 0.01884173246, 0.1858335253, 0.1769929321, 0.8661827611]
    - [hip_1_vel, 0.01819279206, -0.003751954042, -0.004588067, 1.448174716]
    - [hip_4_vel, 0.01493549963, 0.05318104809, 0.04450282067, 5.805764689]
    - [hip_1, 0.01485975782, 0.4844841531, 0.4832453033, 0.09528108061]
    - [torso_wx, 0.01391517679, 0.005189973966, 0.007392855199, 1.150471362]
    - [torso_vz, 0.01187040043, -0.0002253703084, -6.671019255e-05, 1.07726699]
    - [hip_2_vel, 0.01081663693, 0.02177415349, 0.0210652699, 5.918889482]
    - [torso_wy, 0.0102285665, -0.01719138125, -0.01119434483, 1.268328066]
    - [hip_2, 0.009695310916, -0.05751637875, -0.05397460884, 0.4399711946]
    - [ankle_4_vel, 0.007139199809, 0.02866698424, 0.02707798033, 2.658547183]
    - [hip_4, 0.00473377635, 0.08353418397, 0.08488149263, 0.4258034302]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
wall_s: 41.40291856
evaluated_run:
  directory: runs/ant_s5000_L3
  state: done
  completed_iterations: 75

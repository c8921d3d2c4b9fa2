# treward evaluate --reward /work/main/runs/results_ant_775k/irl_proposed/reward.yaml --policy /work/main/runs/results_ant_775k/irl_proposed/policy.bin --bag runs/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
reward_expression: -6.824*ankle_3_vel + 0.9294*ankle_4_vel - 250*ankle_3_vel^2 + 143.2*ankle_3_vel*ankle_4_vel - 38.15*ankle_3_vel^2*ankle_4_vel - 26.52*ankle_1 + 0.1244*torso_vz - 0.3067*torso_wx + 6.988*ankle_1*torso_vz - 12.83*ankle_1*torso_wx + 163.1*torso_vz*torso_wx + 388.3*ankle_1*torso_vz*torso_wx + 79.98*torso_z + 0.08706*torso_z*torso_vz - 0.2883*torso_z*torso_wx + 416.7*torso_z*torso_vz*torso_wx - 1.973*hip_2 + 232.6*torso_vx - 14.16*hip_2*torso_vx - 18.37*torso_z*ankle_4_vel
reward_parameters: 20
config:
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
  policy_file: /work/main/runs/results_ant_775k/irl_proposed/policy.bin
  pooled:
    episodes: 30
    return_mean: -425.2839686
    return_std: 356.010512
    mean_x_velocity: 0.8707683794
    mean_length: 992.1666667
  std_of_seed_means: 136.0377142
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: -281.2555966
        return_std: 195.2946698
        mean_x_velocity: 1.036984819
        mean_length: 990
        returns: [-832.0084145, -173.1836224, -329.2653998, -255.8204942, -224.0900707, -132.1829647, -234.9659489, -128.9985189, -324.4917918, -177.54874]
        x_velocities: [0.3441711536, 1.177345537, 0.8698735339, 1.104275803, 1.112326419, 1.202807413, 1.107644457, 1.217185265, 1.043988632, 1.190229978]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 900, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -607.7574709
        return_std: 430.675558
        mean_x_velocity: 0.6752655934
        mean_length: 986.5
        returns: [-568.114447, -220.1496552, -597.1001577, -1091.392087, -173.686157, -929.5401239, -1545.789185, -468.548962, -172.2029988, -311.050935]
        x_velocities: [0.8234341775, 1.108490767, 0.3823004552, 0.04459359376, 1.172245534, 0.0119748487, 0.1651964833, 0.881321334, 1.113108714, 1.049990026]
        lengths: [1000, 1000, 1000, 1000, 865, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: -386.8388381
        return_std: 317.9468991
        mean_x_velocity: 0.9000547256
        mean_length: 1000
        returns: [-302.8310564, -224.7138261, -261.99183, -303.8904626, -672.7315843, -202.7388233, -241.3621908, -259.3139152, -1250.153017, -148.6616756]
        x_velocities: [1.08694072, 1.117040783, 1.067291218, 1.065871021, 0.04925120433, 1.128683293, 1.145741675, 1.108684824, 0.04719063964, 1.183851877]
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
return_ratio: -0.1041691817
correlation:
  pearson: 0.8463463311
  pearson_without_learner: 0.9981013103
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 115468.0202, 1000]
    - [expert_policy_rollouts, 4618.571769, 117345.0487, 1000]
    - [expert_policy_rollouts, 4713.150117, 119686.2329, 1000]
    - [expert_policy_rollouts, 4584.819919, 115265.0601, 1000]
    - [expert_policy_rollouts, 3115.990905, 80298.64896, 1000]
    - [expert_policy_rollouts, 4323.493769, 111514.4832, 1000]
    - [expert_policy_rollouts, 1426.172141, 36454.75767, 344]
    - [expert_policy_rollouts, 4687.118011, 117522.6636, 1000]
    - [expert_policy_rollouts, 4526.001707, 115235.2624, 1000]
    - [expert_policy_rollouts, 4421.071121, 114094.7956, 1000]
    - [expert_policy_rollouts, 4721.75916, 119165.0689, 1000]
    - [expert_policy_rollouts, 4462.975749, 113947.5171, 1000]
    - [expert_policy_rollouts, 4487.33758, 114160.094, 1000]
    - [expert_policy_rollouts, 4743.405292, 119495.1864, 1000]
    - [expert_policy_rollouts, 1663.398642, 43319.82602, 415]
    - [expert_policy_rollouts, 4503.060514, 114036.3206, 1000]
    - [expert_policy_rollouts, 4874.589955, 123050.9329, 1000]
    - [expert_policy_rollouts, 4596.771937, 116915.71, 1000]
    - [expert_policy_rollouts, 4438.499485, 115409.7247, 1000]
    - [expert_policy_rollouts, 4386.935092, 112203.8851, 1000]
    - [expert_policy_rollouts, 4715.277705, 119113.0193, 1000]
    - [expert_policy_rollouts, 4710.338422, 118841.9904, 1000]
    - [expert_policy_rollouts, 4475.328624, 113911.7494, 1000]
    - [expert_policy_rollouts, 4564.392425, 115822.3207, 1000]
    - [expert_policy_rollouts, 4239.173107, 107723.0259, 1000]
    - [expert_policy_rollouts, 4559.725431, 116289.2126, 1000]
    - [expert_policy_rollouts, 4430.643557, 113748.5112, 1000]
    - [expert_policy_rollouts, 4546.42194, 115197.5387, 1000]
    - [expert_policy_rollouts, 4338.351627, 111806.2385, 1000]
    - [expert_policy_rollouts, 4547.180916, 116165.2062, 1000]
    - [expert_policy_rollouts, 4686.01603, 119148.6745, 1000]
    - [expert_policy_rollouts, 4269.014017, 109400.443, 1000]
    - [expert_policy_rollouts, 4401.10552, 113561.1129, 1000]
    - [expert_policy_rollouts, 4451.760018, 113131.2749, 1000]
    - [expert_policy_rollouts, 4457.259455, 112790.154, 1000]
    - [expert_policy_rollouts, 4158.123039, 108393.6246, 1000]
    - [expert_policy_rollouts, 4537.628368, 115024.1398, 1000]
    - [expert_policy_rollouts, 4385.821469, 112342.9135, 1000]
    - [expert_policy_rollouts, 4428.636578, 113942.8125, 1000]
    - [expert_policy_rollouts, 4426.368508, 113646.909, 1000]
    - [expert_policy_rollouts, 4567.278251, 116304.9559, 1000]
    - [expert_policy_rollouts, 4564.998239, 115532.7305, 1000]
    - [expert_policy_rollouts, 4654.572562, 118270.4371, 1000]
    - [expert_policy_rollouts, 1063.799356, 27315.30238, 252]
    - [expert_policy_rollouts, 2925.405078, 68181.3885, 1000]
    - [expert_policy_rollouts, 4642.035398, 116372.5548, 1000]
    - [expert_policy_rollouts, 4451.679536, 113817.3503, 1000]
    - [expert_policy_rollouts, 4328.118637, 111277.6862, 1000]
    - [expert_policy_rollouts, 4492.387946, 114385.9394, 1000]
    - [expert_policy_rollouts, 4689.797765, 118451.4163, 1000]
    - [non_expert_policy_rollouts, 820.5572734, 15296.55488, 1000]
    - [non_expert_policy_rollouts, 665.1884675, 13870.96459, 1000]
    - [non_expert_policy_rollouts, 839.8616272, 15578.33103, 1000]
    - [non_expert_policy_rollouts, 493.4497837, 15039.15086, 1000]
    - [non_expert_policy_rollouts, 822.5158354, 15491.93949, 1000]
    - [non_expert_policy_rollouts, 859.6828569, 15304.69791, 1000]
    - [non_expert_policy_rollouts, 840.6451451, 15649.01957, 1000]
    - [non_expert_policy_rollouts, 450.5923454, 518.2467604, 1000]
    - [non_expert_policy_rollouts, 666.17121, 13061.14865, 1000]
    - [non_expert_policy_rollouts, 845.8402159, 12103.03137, 1000]
    - [non_expert_policy_rollouts, 833.8819231, 15150.75548, 1000]
    - [non_expert_policy_rollouts, 838.1905598, 15184.03392, 1000]
    - [non_expert_policy_rollouts, 836.2307477, 15436.1231, 1000]
    - [non_expert_policy_rollouts, 436.3356702, 16139.48817, 1000]
    - [non_expert_policy_rollouts, 501.7621489, 6556.871592, 1000]
    - [non_expert_policy_rollouts, 859.3977794, 15240.75281, 1000]
    - [non_expert_policy_rollouts, 830.1788231, 15555.85521, 1000]
    - [non_expert_policy_rollouts, 858.0933623, 15233.9053, 1000]
    - [non_expert_policy_rollouts, 846.1078423, 15868.05393, 1000]
    - [non_expert_policy_rollouts, 671.9733438, 14143.59484, 1000]
    - [non_expert_policy_rollouts, 324.230898, 15209.33774, 1000]
    - [non_expert_policy_rollouts, 383.6621064, 4049.895145, 1000]
    - [non_expert_policy_rollouts, 818.6221998, 14957.21957, 1000]
    - [non_expert_policy_rollouts, 837.5794426, 15137.47779, 1000]
    - [non_expert_policy_rollouts, 851.2356428, 15099.42184, 1000]
    - [non_expert_policy_rollouts, 849.8740072, 15087.7357, 1000]
    - [non_expert_policy_rollouts, 450.712607, 15123.90113, 1000]
    - [non_expert_policy_rollouts, 824.8736475, 15413.31874, 1000]
    - [non_expert_policy_rollouts, 821.2058553, 15569.29584, 1000]
    - [non_expert_policy_rollouts, 826.3286495, 15112.02342, 1000]
    - [non_expert_policy_rollouts, 723.086977, 17526.57436, 1000]
    - [non_expert_policy_rollouts, 854.1066147, 15273.54445, 1000]
    - [non_expert_policy_rollouts, 838.544807, 15407.04336, 1000]
    - [non_expert_policy_rollouts, 864.8085011, 15298.81255, 1000]
    - [non_expert_policy_rollouts, 852.6646977, 15304.46488, 1000]
    - [non_expert_policy_rollouts, 810.4984037, 15371.54082, 1000]
    - [non_expert_policy_rollouts, 854.187214, 15224.68509, 1000]
    - [non_expert_policy_rollouts, 832.4751313, 15347.74417, 1000]
    - [non_expert_policy_rollouts, 855.3347233, 15069.51195, 1000]
    - [non_expert_policy_rollouts, 848.6498995, 15144.89436, 1000]
    - [non_expert_policy_rollouts, 541.3894613, 15372.95656, 1000]
    - [non_expert_policy_rollouts, 862.0983079, 15413.6303, 1000]
    - [non_expert_policy_rollouts, 858.9013494, 15367.68888, 1000]
    - [non_expert_policy_rollouts, 384.6296104, 16127.65284, 1000]
    - [non_expert_policy_rollouts, 483.5144245, 15052.46612, 1000]
    - [non_expert_policy_rollouts, 850.9709165, 15330.8855, 1000]
    - [non_expert_policy_rollouts, 859.5083694, 15424.01809, 1000]
    - [non_expert_policy_rollouts, 805.9670199, 15177.93422, 1000]
    - [non_expert_policy_rollouts, 854.5323475, 15291.67345, 1000]
    - [non_expert_policy_rollouts, 865.1487311, 15348.24722, 1000]
    - [learner_rollouts, -311.6855537, 50654.71749, 1000]
    - [learner_rollouts, -318.9471569, 51048.11146, 1000]
    - [learner_rollouts, -289.0704559, 52972.26273, 1000]
    - [learner_rollouts, -296.5938356, 50564.88539, 1000]
    - [learner_rollouts, -236.7490828, 50495.67402, 1000]
    - [learner_rollouts, -172.4589721, 53933.49699, 1000]
    - [learner_rollouts, -454.3277911, 40619.70046, 1000]
    - [learner_rollouts, -239.7483064, 53092.44882, 1000]
    - [learner_rollouts, -346.1290866, 51556.95209, 1000]
    - [learner_rollouts, -370.1379, 50805.78252, 1000]
    - [learner_rollouts, -253.4282444, 53281.01083, 1000]
    - [learner_rollouts, -1271.340897, 15603.13588, 1000]
    - [learner_rollouts, -199.3245225, 54220.14927, 1000]
    - [learner_rollouts, -786.0216216, 40758.84157, 1000]
    - [learner_rollouts, -354.8426114, 51463.1228, 1000]
    - [learner_rollouts, -320.6270822, 50260.93193, 1000]
    - [learner_rollouts, -356.9234621, 50842.95991, 1000]
    - [learner_rollouts, -190.5789992, 53745.28552, 1000]
    - [learner_rollouts, -261.1285264, 52775.28391, 1000]
    - [learner_rollouts, -340.9959248, 51663.54957, 1000]
    - [learner_rollouts, -214.0658673, 53300.60097, 1000]
    - [learner_rollouts, -229.4686279, 53090.36274, 1000]
    - [learner_rollouts, -178.5570002, 53589.67173, 1000]
    - [learner_rollouts, -346.3399759, 51881.71538, 1000]
    - [learner_rollouts, -1007.500503, 14401.01153, 1000]
    - [learner_rollouts, -1479.64802, 20910.09427, 1000]
    - [learner_rollouts, -276.3355074, 51185.35159, 1000]
    - [learner_rollouts, -546.9247199, 34682.56742, 1000]
    - [learner_rollouts, -544.3892684, 44045.93552, 1000]
    - [learner_rollouts, -211.3263204, 53733.11215, 1000]
    - [learner_rollouts, -207.9212603, 41703.93121, 786]
    - [learner_rollouts, -295.6901945, 51795.19666, 1000]
    - [learner_rollouts, -413.1628864, 44168.6233, 1000]
    - [learner_rollouts, -211.6053598, 53729.69365, 1000]
    - [learner_rollouts, -1079.542568, 9096.735983, 1000]
    - [learner_rollouts, -830.8071554, 42184.73338, 1000]
    - [learner_rollouts, -0.6761304244, 2023.404489, 33]
    - [learner_rollouts, -238.359001, 52418.88113, 1000]
    - [learner_rollouts, -113.3013585, 53921.35754, 1000]
    - [learner_rollouts, -343.5537219, 50749.45561, 1000]
    - [learner_rollouts, -130.6344434, 54282.16633, 1000]
    - [learner_rollouts, -801.6330274, 9400.01417, 1000]
    - [learner_rollouts, -272.5514946, 52781.91203, 1000]
    - [learner_rollouts, -255.9739557, 47841.65412, 1000]
    - [learner_rollouts, -407.1860483, 49345.37201, 1000]
    - [learner_rollouts, -310.6170115, 51965.95803, 1000]
    - [learner_rollouts, -440.9415973, 49190.58915, 1000]
    - [learner_rollouts, -341.3977616, 52167.72849, 1000]
    - [learner_rollouts, -865.0221993, 9803.225865, 1000]
    - [learner_rollouts, -331.7147084, 51736.03401, 1000]
wasserstein:
  w1: 1.251853245
  w2: 1.273948488
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 29765
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 57.09234654

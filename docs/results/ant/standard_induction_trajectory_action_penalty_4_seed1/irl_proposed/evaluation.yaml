# treward evaluate --reward runs/ant_standard_induction_trajectory_action_penalty_4_seed1/reward.yaml --policy runs/ant_standard_induction_trajectory_action_penalty_4_seed1/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -4.967*ankle_3_vel + 0.5194*ankle_4_vel - 220.8*ankle_3_vel^2 + 68.34*ankle_3_vel*ankle_4_vel - 80.88*ankle_3_vel^2*ankle_4_vel - 6.806*ankle_1 + 0.1157*torso_vz + 0.2782*torso_wx + 3.378*ankle_1*torso_vz - 4.013*ankle_1*torso_wx + 103*torso_vz*torso_wx + 224.3*ankle_1*torso_vz*torso_wx + 91.45*torso_z + 0.1145*torso_z*torso_vz + 2.295*torso_z*torso_wx + 256.5*torso_z*torso_vz*torso_wx - 0.457*hip_2 + 159.8*torso_vx - 6.998*hip_2*torso_vx - 13.68*torso_z*ankle_4_vel + 0.5314*torso_qw*hip_2*ankle_4 + 14.08*torso_qw*hip_4*ankle_4 - 3.543*hip_4*ankle_4^2 + 7.609*hip_2*ankle_4^2 - 7.633*torso_qw*hip_2*ankle_3 + 6.375*torso_qw*hip_2*ankle_2 + 2.028*torso_qz^2*hip_4 + 3.025*torso_qz*hip_2*ankle_4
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
  policy_file: runs/ant_standard_induction_trajectory_action_penalty_4_seed1/policy.bin
  pooled:
    episodes: 30
    return_mean: 278.9411767
    return_std: 272.9278846
    mean_x_velocity: 0.5023423964
    mean_length: 460.6
  std_of_seed_means: 22.62967467
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 270.4221756
        return_std: 272.5009532
        mean_x_velocity: 0.4956650971
        mean_length: 395.3
        returns: [204.5289222, 41.35869527, 359.1558531, 17.24691604, 126.0109592, 29.31294403, 641.1640187, 841.571497, 404.1901565, 39.68179433]
        x_velocities: [0.6165207271, 0.6421574737, 0.7000645292, 0.5525051378, 0.36086218, 0.2030322834, 0.5178779882, 0.5378906019, 0.1265529422, 0.6991871075]
        lengths: [221, 61, 358, 22, 191, 61, 1000, 1000, 1000, 39]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 256.4850783
        return_std: 256.2213234
        mean_x_velocity: 0.5655379486
        mean_length: 332.9
        returns: [279.3333511, 96.38942534, 56.45989653, 260.0761995, 73.96845492, 494.2858911, 5.13543791, 44.28533928, 385.5816508, 869.3351367]
        x_velocities: [0.6491072572, 0.4625179565, 1.547977507, 0.7647846169, 0.5099698534, 0.203283278, 0.0396991843, 0.3796373944, 0.551169449, 0.5472329896]
        lengths: [290, 123, 36, 256, 99, 1000, 17, 69, 439, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 309.9162763
        return_std: 286.4025978
        mean_x_velocity: 0.4458241437
        mean_length: 653.6
        returns: [376.1303314, 123.4195747, -116.430522, -54.04688538, 84.45824447, 458.5216618, 537.278534, 384.0152018, 427.6615792, 878.1550427]
        x_velocities: [0.7330304572, 0.7640247261, 0.09919028638, 0.01853771107, 1.020371657, 0.09081736805, 0.6549952912, 0.5818268929, 0.03993096694, 0.4555160797]
        lengths: [388, 113, 1000, 1000, 69, 1000, 560, 406, 1000, 1000]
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
return_ratio: 0.06832393474
learned_return_gap: 70468.73713
correlation:
  pearson: 0.9696349845
  pearson_without_learner: 0.9936427776
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 96335.54884, 1000]
    - [expert_policy_rollouts, 4618.571769, 97551.69682, 1000]
    - [expert_policy_rollouts, 4713.150117, 99013.48242, 1000]
    - [expert_policy_rollouts, 4584.819919, 95896.71819, 1000]
    - [expert_policy_rollouts, 3115.990905, 71228.55584, 1000]
    - [expert_policy_rollouts, 4323.493769, 93866.77438, 1000]
    - [expert_policy_rollouts, 1426.172141, 31019.01223, 344]
    - [expert_policy_rollouts, 4687.118011, 97466.52582, 1000]
    - [expert_policy_rollouts, 4526.001707, 96365.8498, 1000]
    - [expert_policy_rollouts, 4421.071121, 95635.04184, 1000]
    - [expert_policy_rollouts, 4721.75916, 98698.53301, 1000]
    - [expert_policy_rollouts, 4462.975749, 95626.4375, 1000]
    - [expert_policy_rollouts, 4487.33758, 95247.35958, 1000]
    - [expert_policy_rollouts, 4743.405292, 98829.95469, 1000]
    - [expert_policy_rollouts, 1663.398642, 37073.58764, 415]
    - [expert_policy_rollouts, 4503.060514, 95310.54001, 1000]
    - [expert_policy_rollouts, 4874.589955, 101482.9477, 1000]
    - [expert_policy_rollouts, 4596.771937, 97577.9722, 1000]
    - [expert_policy_rollouts, 4438.499485, 96485.98685, 1000]
    - [expert_policy_rollouts, 4386.935092, 93947.68726, 1000]
    - [expert_policy_rollouts, 4715.277705, 98647.95056, 1000]
    - [expert_policy_rollouts, 4710.338422, 98668.56906, 1000]
    - [expert_policy_rollouts, 4475.328624, 95135.84914, 1000]
    - [expert_policy_rollouts, 4564.392425, 96461.70123, 1000]
    - [expert_policy_rollouts, 4239.173107, 90943.91237, 1000]
    - [expert_policy_rollouts, 4559.725431, 96946.47181, 1000]
    - [expert_policy_rollouts, 4430.643557, 95192.52786, 1000]
    - [expert_policy_rollouts, 4546.42194, 96304.1809, 1000]
    - [expert_policy_rollouts, 4338.351627, 94006.21067, 1000]
    - [expert_policy_rollouts, 4547.180916, 97045.41676, 1000]
    - [expert_policy_rollouts, 4686.01603, 98728.4704, 1000]
    - [expert_policy_rollouts, 4269.014017, 92574.83122, 1000]
    - [expert_policy_rollouts, 4401.10552, 95150.16711, 1000]
    - [expert_policy_rollouts, 4451.760018, 94927.68201, 1000]
    - [expert_policy_rollouts, 4457.259455, 94565.64838, 1000]
    - [expert_policy_rollouts, 4158.123039, 91404.87354, 1000]
    - [expert_policy_rollouts, 4537.628368, 95690.97921, 1000]
    - [expert_policy_rollouts, 4385.821469, 94496.11939, 1000]
    - [expert_policy_rollouts, 4428.636578, 95442.71308, 1000]
    - [expert_policy_rollouts, 4426.368508, 95468.42709, 1000]
    - [expert_policy_rollouts, 4567.278251, 96769.72451, 1000]
    - [expert_policy_rollouts, 4564.998239, 96096.85563, 1000]
    - [expert_policy_rollouts, 4654.572562, 98119.08243, 1000]
    - [expert_policy_rollouts, 1063.799356, 23175.2421, 252]
    - [expert_policy_rollouts, 2925.405078, 61280.94557, 1000]
    - [expert_policy_rollouts, 4642.035398, 96617.77518, 1000]
    - [expert_policy_rollouts, 4451.679536, 95233.54074, 1000]
    - [expert_policy_rollouts, 4328.118637, 93499.71664, 1000]
    - [expert_policy_rollouts, 4492.387946, 95577.10066, 1000]
    - [expert_policy_rollouts, 4689.797765, 98310.6775, 1000]
    - [non_expert_demos, 560.291428, 36774.82981, 1000]
    - [non_expert_demos, 851.0480317, 32737.93192, 1000]
    - [non_expert_demos, 295.8808268, 34454.89603, 1000]
    - [non_expert_demos, 841.5335258, 32627.89723, 1000]
    - [non_expert_demos, 851.8970256, 32699.43645, 1000]
    - [non_expert_demos, 852.7809493, 32828.47059, 1000]
    - [non_expert_demos, 451.744037, 35170.1244, 1000]
    - [non_expert_demos, 824.6002671, 32847.53733, 1000]
    - [non_expert_demos, 842.6573053, 32885.51939, 1000]
    - [non_expert_demos, 825.3701471, 32526.1366, 1000]
    - [non_expert_demos, 839.8825528, 32731.42857, 1000]
    - [non_expert_demos, 813.6113791, 32428.70858, 1000]
    - [non_expert_demos, 829.7060302, 32526.6216, 1000]
    - [non_expert_demos, 846.6551972, 32722.86699, 1000]
    - [non_expert_demos, 817.6618984, 32654.62331, 1000]
    - [non_expert_demos, 845.9031692, 32778.38124, 1000]
    - [non_expert_demos, 845.2692949, 32607.45769, 1000]
    - [non_expert_demos, 821.2874739, 32754.5469, 1000]
    - [non_expert_demos, 829.1927565, 32469.19889, 1000]
    - [non_expert_demos, 845.245289, 32726.39816, 1000]
    - [learner_rollouts, 655.2097319, 26023.08153, 1000]
    - [learner_rollouts, 585.373409, 32050.73011, 622]
    - [learner_rollouts, 230.870881, 11050.80087, 207]
    - [learner_rollouts, -68.34992666, 15524.42845, 1000]
    - [learner_rollouts, 66.99341625, 3471.246238, 71]
    - [learner_rollouts, 118.7457715, 6790.629464, 125]
    - [learner_rollouts, 453.1412767, 15884.25895, 1000]
    - [learner_rollouts, 134.7508153, 7286.846217, 139]
    - [learner_rollouts, 275.9979135, 15362.37901, 282]
    - [learner_rollouts, 204.7866732, 11944.82211, 228]
    - [learner_rollouts, 615.5060276, 31013.06874, 1000]
    - [learner_rollouts, 275.7545638, 13457.09736, 254]
    - [learner_rollouts, 39.89923983, 2425.197011, 47]
    - [learner_rollouts, 366.4353719, 24081.02967, 484]
    - [learner_rollouts, 40.64945679, 2590.474101, 53]
    - [learner_rollouts, 584.9285267, 30842.91192, 583]
    - [learner_rollouts, 80.70445128, 5595.373494, 112]
    - [learner_rollouts, 422.082515, 24916.09926, 503]
    - [learner_rollouts, 923.4692601, 51601.5841, 1000]
    - [learner_rollouts, 279.9180576, 16081.37563, 308]
    - [learner_rollouts, 997.4858727, 53135.69153, 1000]
    - [learner_rollouts, 404.0233361, 18694.70724, 1000]
    - [learner_rollouts, 759.1688862, 39595.92352, 752]
    - [learner_rollouts, 530.4493967, 24195.39965, 1000]
    - [learner_rollouts, 863.2286917, 47047.96417, 903]
    - [learner_rollouts, -162.8284628, 21532.19553, 1000]
    - [learner_rollouts, 436.8283744, 23938.4935, 1000]
    - [learner_rollouts, 670.3860903, 41030.9365, 1000]
    - [learner_rollouts, 49.19764061, 3286.584579, 66]
    - [learner_rollouts, 159.501251, 7984.831234, 157]
    - [learner_rollouts, 44.41418263, 2567.041389, 50]
    - [learner_rollouts, 877.2938127, 50958.26619, 1000]
    - [learner_rollouts, 116.1368341, 7616.797269, 144]
    - [learner_rollouts, 131.5939683, 7543.981191, 148]
    - [learner_rollouts, 302.4814161, 13410.43722, 1000]
    - [learner_rollouts, 302.9239198, 16464.74182, 1000]
    - [learner_rollouts, 755.3144978, 43682.87795, 1000]
    - [learner_rollouts, 937.2095399, 52066.38763, 1000]
    - [learner_rollouts, 744.4373293, 44633.40558, 1000]
    - [learner_rollouts, 460.9100459, 20217.13115, 1000]
    - [learner_rollouts, 570.9006608, 34767.8906, 1000]
    - [learner_rollouts, 195.8969351, 11460.2484, 217]
    - [learner_rollouts, 315.6049603, 19789.99295, 1000]
    - [learner_rollouts, 511.8926615, 28936.62987, 556]
    - [learner_rollouts, 160.9946169, 10896.86929, 210]
    - [learner_rollouts, 372.8665398, 24313.17366, 500]
    - [learner_rollouts, 817.5212446, 49751.42873, 1000]
    - [learner_rollouts, 421.5996751, 30161.75709, 1000]
    - [learner_rollouts, 34.49588921, 1940.55286, 37]
    - [learner_rollouts, 185.3013842, 13142.19064, 263]
    - [learner_rollouts, 134.8181728, 7483.520602, 141]
    - [learner_rollouts, 59.53949494, 7231.009908, 157]
    - [learner_rollouts, -279.1417799, 18856.39004, 1000]
    - [learner_rollouts, 220.2379743, 14663.18895, 287]
    - [learner_rollouts, 811.1549171, 50019.54416, 1000]
    - [learner_rollouts, 476.6171441, 28153.30545, 536]
    - [learner_rollouts, 193.3635168, 16107.13207, 1000]
    - [learner_rollouts, 22.95341641, 4551.11189, 97]
    - [learner_rollouts, 546.2779735, 32216.5186, 622]
    - [learner_rollouts, 824.9153427, 50212.93402, 1000]
    - [learner_rollouts, 60.03843572, 2444.466728, 43]
    - [learner_rollouts, 232.1187678, 12458.34851, 238]
    - [learner_rollouts, 683.5043232, 32529.59617, 1000]
    - [learner_rollouts, 1004.820247, 52326.73569, 1000]
    - [learner_rollouts, 803.4554587, 45363.83787, 1000]
    - [learner_rollouts, 221.9664041, 14557.57852, 282]
    - [learner_rollouts, 878.6778705, 51305.26344, 1000]
    - [learner_rollouts, 755.5854029, 42244.98983, 1000]
    - [learner_rollouts, 945.9876808, 51920.99371, 1000]
    - [learner_rollouts, 363.8567996, 15823.73734, 1000]
    - [learner_rollouts, 713.2658652, 30721.60621, 1000]
    - [learner_rollouts, 4.986802713, 512.6500438, 12]
    - [learner_rollouts, 2.495770374, 653.4305814, 11]
    - [learner_rollouts, 694.5506537, 41209.20077, 1000]
    - [learner_rollouts, 641.1295087, 27001.54888, 1000]
    - [learner_rollouts, 159.1211038, 9315.023252, 191]
    - [learner_rollouts, 750.9583837, 44073.42083, 1000]
    - [learner_rollouts, 246.7601656, 18283.55175, 1000]
    - [learner_rollouts, 144.9744326, 7869.378836, 148]
    - [learner_rollouts, 107.0648004, 7335.727495, 134]
wasserstein:
  w1: 1.369620133
  w2: 1.392657011
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 13818
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 39.55619039

# treward evaluate --reward runs/ant_standard_induction_trajectory_action_penalty_0.5_expert_std/reward.yaml --policy runs/ant_standard_induction_trajectory_action_penalty_0.5_expert_std/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -2.84*ankle_3_vel + 0.454*ankle_4_vel - 207.2*ankle_3_vel^2 + 47.16*ankle_3_vel*ankle_4_vel - 59.46*ankle_3_vel^2*ankle_4_vel - 14.67*ankle_1 + 0.07348*torso_vz + 0.7457*torso_wx + 11.13*ankle_1*torso_vz + 14.77*ankle_1*torso_wx + 157.7*torso_vz*torso_wx + 485.8*ankle_1*torso_vz*torso_wx + 96.58*torso_z + 0.02758*torso_z*torso_vz + 3.13*torso_z*torso_wx + 456.1*torso_z*torso_vz*torso_wx + 0.164*hip_2 + 163.6*torso_vx - 8.02*hip_2*torso_vx - 12.82*torso_z*ankle_4_vel + 14.31*torso_qz*hip_2*ankle_4 + 9.564*torso_qw*hip_2*ankle_4 - 92.18*torso_qy*ankle_1_vel*ankle_2_vel - 2.417*torso_qy*ankle_2_vel^2 + 22.34*torso_qz*hip_4*ankle_4 - 11.23*torso_qz*ankle_1*hip_2 + 49.77*ankle_4*hip_1_vel*ankle_2_vel - 194.1*ankle_4*ankle_2_vel^2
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
  policy_file: runs/ant_standard_induction_trajectory_action_penalty_0.5_expert_std/policy.bin
  pooled:
    episodes: 30
    return_mean: 863.4671674
    return_std: 127.4082872
    mean_x_velocity: 0.001715807079
    mean_length: 1000
  std_of_seed_means: 28.70525977
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 884.6226283
        return_std: 37.09153804
        mean_x_velocity: 0.003990624654
        mean_length: 1000
        returns: [901.5865069, 903.8548479, 908.2536677, 868.9221259, 904.4420567, 792.3293988, 907.7583973, 842.8595571, 909.023786, 907.1959382]
        x_velocities: [-0.00118983368, 0.0002471285912, 0.007264430964, 0.009202670957, -0.0007154094398, 0.01503693903, 9.529827667e-06, 0.008207700144, 0.0009284424832, 0.0009146476606]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 822.8840581
        return_std: 208.2171082
        mean_x_velocity: -0.0002585627139
        mean_length: 1000
        returns: [906.3967455, 907.0580765, 848.2080447, 899.0645983, 865.9998375, 899.9004364, 899.1967838, 901.6282108, 200.6585519, 900.7292951]
        x_velocities: [-0.001843573966, -0.001467210803, 0.002706872186, 0.001599764957, 0.007905384079, -0.002378353682, -0.005072021786, -0.0001267644899, -0.005232431967, 0.001322708334]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 882.8948159
        return_std: 38.68452876
        mean_x_velocity: 0.001415359296
        mean_length: 1000
        returns: [903.1949296, 877.5327118, 839.8244355, 908.4801108, 783.8178945, 902.66024, 908.4094506, 903.739408, 893.8653991, 907.4235795]
        x_velocities: [0.001321747555, -0.002060812292, 0.005650719953, 0.006695448853, 0.001226022753, -0.005211512761, 0.001790640779, -0.000179802193, 0.00341936316, 0.001501777153]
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
return_ratio: 0.2114979046
learned_return_gap: 55949.06156
correlation:
  pearson: 0.9947339259
  pearson_without_learner: 0.995376976
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 98538.34054, 1000]
    - [expert_policy_rollouts, 4618.571769, 99907.53491, 1000]
    - [expert_policy_rollouts, 4713.150117, 101588.6563, 1000]
    - [expert_policy_rollouts, 4584.819919, 98240.17239, 1000]
    - [expert_policy_rollouts, 3115.990905, 71666.13178, 1000]
    - [expert_policy_rollouts, 4323.493769, 96014.33762, 1000]
    - [expert_policy_rollouts, 1426.172141, 31433.18937, 344]
    - [expert_policy_rollouts, 4687.118011, 99942.54277, 1000]
    - [expert_policy_rollouts, 4526.001707, 98923.32428, 1000]
    - [expert_policy_rollouts, 4421.071121, 97994.39376, 1000]
    - [expert_policy_rollouts, 4721.75916, 101301.4489, 1000]
    - [expert_policy_rollouts, 4462.975749, 97703.89963, 1000]
    - [expert_policy_rollouts, 4487.33758, 97651.5173, 1000]
    - [expert_policy_rollouts, 4743.405292, 101518.871, 1000]
    - [expert_policy_rollouts, 1663.398642, 37781.89252, 415]
    - [expert_policy_rollouts, 4503.060514, 97553.86272, 1000]
    - [expert_policy_rollouts, 4874.589955, 104310.7355, 1000]
    - [expert_policy_rollouts, 4596.771937, 99925.56398, 1000]
    - [expert_policy_rollouts, 4438.499485, 99134.66862, 1000]
    - [expert_policy_rollouts, 4386.935092, 96314.11503, 1000]
    - [expert_policy_rollouts, 4715.277705, 101133.4171, 1000]
    - [expert_policy_rollouts, 4710.338422, 101009.5938, 1000]
    - [expert_policy_rollouts, 4475.328624, 97490.82607, 1000]
    - [expert_policy_rollouts, 4564.392425, 98856.1151, 1000]
    - [expert_policy_rollouts, 4239.173107, 92669.11999, 1000]
    - [expert_policy_rollouts, 4559.725431, 99373.04199, 1000]
    - [expert_policy_rollouts, 4430.643557, 97619.24865, 1000]
    - [expert_policy_rollouts, 4546.42194, 98663.05206, 1000]
    - [expert_policy_rollouts, 4338.351627, 96315.74779, 1000]
    - [expert_policy_rollouts, 4547.180916, 99422.63601, 1000]
    - [expert_policy_rollouts, 4686.01603, 101678.3848, 1000]
    - [expert_policy_rollouts, 4269.014017, 94164.18365, 1000]
    - [expert_policy_rollouts, 4401.10552, 97836.57242, 1000]
    - [expert_policy_rollouts, 4451.760018, 97083.16937, 1000]
    - [expert_policy_rollouts, 4457.259455, 96533.98482, 1000]
    - [expert_policy_rollouts, 4158.123039, 93698.627, 1000]
    - [expert_policy_rollouts, 4537.628368, 97954.62223, 1000]
    - [expert_policy_rollouts, 4385.821469, 96369.27279, 1000]
    - [expert_policy_rollouts, 4428.636578, 97888.52564, 1000]
    - [expert_policy_rollouts, 4426.368508, 97817.59077, 1000]
    - [expert_policy_rollouts, 4567.278251, 99106.18661, 1000]
    - [expert_policy_rollouts, 4564.998239, 98451.91609, 1000]
    - [expert_policy_rollouts, 4654.572562, 100629.8981, 1000]
    - [expert_policy_rollouts, 1063.799356, 23638.13133, 252]
    - [expert_policy_rollouts, 2925.405078, 61639.1943, 1000]
    - [expert_policy_rollouts, 4642.035398, 98697.39302, 1000]
    - [expert_policy_rollouts, 4451.679536, 97769.03003, 1000]
    - [expert_policy_rollouts, 4328.118637, 95841.55693, 1000]
    - [expert_policy_rollouts, 4492.387946, 98033.60326, 1000]
    - [expert_policy_rollouts, 4689.797765, 100932.1211, 1000]
    - [non_expert_demos, 560.291428, 29914.85087, 1000]
    - [non_expert_demos, 851.0480317, 32425.92919, 1000]
    - [non_expert_demos, 295.8808268, 31232.49084, 1000]
    - [non_expert_demos, 841.5335258, 32628.73362, 1000]
    - [non_expert_demos, 851.8970256, 33390.86339, 1000]
    - [non_expert_demos, 852.7809493, 32671.41582, 1000]
    - [non_expert_demos, 451.744037, 31436.99647, 1000]
    - [non_expert_demos, 824.6002671, 33403.49131, 1000]
    - [non_expert_demos, 842.6573053, 32485.54926, 1000]
    - [non_expert_demos, 825.3701471, 33849.04588, 1000]
    - [non_expert_demos, 839.8825528, 33806.48848, 1000]
    - [non_expert_demos, 813.6113791, 33871.15095, 1000]
    - [non_expert_demos, 829.7060302, 33618.70977, 1000]
    - [non_expert_demos, 846.6551972, 32500.81438, 1000]
    - [non_expert_demos, 817.6618984, 32987.8513, 1000]
    - [non_expert_demos, 845.9031692, 33708.21166, 1000]
    - [non_expert_demos, 845.2692949, 32521.69414, 1000]
    - [non_expert_demos, 821.2874739, 31601.81269, 1000]
    - [non_expert_demos, 829.1927565, 33238.65985, 1000]
    - [non_expert_demos, 845.245289, 32672.81467, 1000]
    - [learner_rollouts, 893.6342438, 34249.27192, 1000]
    - [learner_rollouts, 880.4907131, 34279.57895, 1000]
    - [learner_rollouts, 903.7504324, 34004.70714, 1000]
    - [learner_rollouts, 903.976021, 34189.04158, 1000]
    - [learner_rollouts, 906.3529317, 33939.72783, 1000]
    - [learner_rollouts, 899.0833126, 33667.65752, 1000]
    - [learner_rollouts, 860.9033442, 36913.40395, 1000]
    - [learner_rollouts, 906.7096703, 34087.01632, 1000]
    - [learner_rollouts, 905.7805868, 33982.43539, 1000]
    - [learner_rollouts, 909.5199353, 33617.34927, 1000]
    - [learner_rollouts, 905.1910491, 33872.0045, 1000]
    - [learner_rollouts, 826.1007623, 37706.54067, 1000]
    - [learner_rollouts, 891.8504199, 33422.60496, 1000]
    - [learner_rollouts, 899.8863371, 34452.72827, 1000]
    - [learner_rollouts, 897.5542853, 34041.10476, 1000]
    - [learner_rollouts, 908.5849669, 34040.35099, 1000]
    - [learner_rollouts, 865.9849317, 36952.50375, 1000]
    - [learner_rollouts, 901.2551348, 34158.57947, 1000]
    - [learner_rollouts, 907.7977778, 33614.5226, 1000]
    - [learner_rollouts, 850.347029, 37087.62965, 1000]
    - [learner_rollouts, 908.3514097, 33498.05606, 1000]
    - [learner_rollouts, 827.3680104, 24505.85265, 1000]
    - [learner_rollouts, 903.7697797, 34201.08276, 1000]
    - [learner_rollouts, 267.4500449, 13986.25622, 1000]
    - [learner_rollouts, 908.8299933, 33999.71674, 1000]
    - [learner_rollouts, 906.4300906, 34274.856, 1000]
    - [learner_rollouts, 847.5120229, 37125.30167, 1000]
    - [learner_rollouts, 908.4350594, 33576.69605, 1000]
    - [learner_rollouts, 832.4784015, 26575.45366, 1000]
    - [learner_rollouts, 906.4192564, 34205.85061, 1000]
    - [learner_rollouts, 832.6904868, 24597.926, 1000]
    - [learner_rollouts, 908.3277798, 34037.76887, 1000]
    - [learner_rollouts, 900.5521167, 33824.09358, 1000]
    - [learner_rollouts, 899.0767046, 33585.02122, 1000]
    - [learner_rollouts, 826.7286913, 25694.12405, 1000]
    - [learner_rollouts, 905.2939856, 34308.59342, 1000]
    - [learner_rollouts, 910.9860511, 33607.45803, 1000]
    - [learner_rollouts, 906.5780823, 34015.94772, 1000]
    - [learner_rollouts, 907.1245091, 33459.20501, 1000]
    - [learner_rollouts, 903.093016, 33544.4573, 1000]
    - [learner_rollouts, 834.9344541, 37598.50209, 1000]
    - [learner_rollouts, 829.3723115, 24630.65674, 1000]
    - [learner_rollouts, 896.1540455, 33845.3444, 1000]
    - [learner_rollouts, 907.2546529, 33951.44909, 1000]
    - [learner_rollouts, 863.7123247, 36991.04734, 1000]
    - [learner_rollouts, 904.1126059, 33720.45787, 1000]
    - [learner_rollouts, 901.0484136, 34129.77959, 1000]
    - [learner_rollouts, 902.5772914, 34184.36016, 1000]
    - [learner_rollouts, 900.2333789, 33726.75679, 1000]
    - [learner_rollouts, 902.1887638, 33901.06266, 1000]
    - [learner_rollouts, 903.6545463, 33858.66148, 1000]
    - [learner_rollouts, 904.6382674, 33872.05429, 1000]
    - [learner_rollouts, 912.0799195, 34303.1251, 1000]
    - [learner_rollouts, 901.792627, 33575.63538, 1000]
    - [learner_rollouts, 909.8007406, 33625.97396, 1000]
    - [learner_rollouts, 907.0371863, 33577.75446, 1000]
    - [learner_rollouts, 903.8865147, 33962.38445, 1000]
    - [learner_rollouts, 854.8883565, 37105.46109, 1000]
    - [learner_rollouts, 902.4606028, 33817.25693, 1000]
    - [learner_rollouts, 895.7978456, 33493.71297, 1000]
    - [learner_rollouts, 898.0333796, 34168.78072, 1000]
    - [learner_rollouts, 903.8788257, 33832.51009, 1000]
    - [learner_rollouts, 893.544034, 33792.98463, 1000]
    - [learner_rollouts, 841.2389393, 37709.07283, 1000]
    - [learner_rollouts, 538.1347802, 14155.53525, 1000]
    - [learner_rollouts, 904.9371964, 33892.30248, 1000]
    - [learner_rollouts, 907.6159636, 34059.84985, 1000]
    - [learner_rollouts, 909.807089, 33963.82615, 1000]
    - [learner_rollouts, 901.2469159, 34166.56293, 1000]
    - [learner_rollouts, 850.649131, 37118.33277, 1000]
    - [learner_rollouts, 888.6242807, 34475.50108, 1000]
    - [learner_rollouts, 862.8093149, 36734.80165, 1000]
    - [learner_rollouts, 836.7854295, 24204.55043, 1000]
    - [learner_rollouts, 813.5617428, 35886.3472, 1000]
    - [learner_rollouts, 897.3698582, 34329.19557, 1000]
    - [learner_rollouts, 910.0602136, 33575.93974, 1000]
    - [learner_rollouts, 910.6098996, 33536.23593, 1000]
    - [learner_rollouts, 896.4118107, 33697.75483, 1000]
    - [learner_rollouts, 900.9935351, 33853.97503, 1000]
    - [learner_rollouts, 900.365215, 34235.56249, 1000]
wasserstein:
  w1: 1.122706653
  w2: 1.151538455
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 46.33830571

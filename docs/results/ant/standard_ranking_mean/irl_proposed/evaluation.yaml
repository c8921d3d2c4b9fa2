# treward evaluate --reward exp_ant/meanrank/reward.yaml --policy exp_ant/meanrank/policy.bin --bag ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
reward_expression: -4.321*ankle_3_vel + 0.5446*ankle_4_vel - 230.6*ankle_3_vel^2 + 94.36*ankle_3_vel*ankle_4_vel - 25.55*ankle_3_vel^2*ankle_4_vel - 15.68*ankle_1 + 0.05739*torso_vz + 0.3138*torso_wx + 10.12*ankle_1*torso_vz + 10.36*ankle_1*torso_wx + 148.5*torso_vz*torso_wx + 442*ankle_1*torso_vz*torso_wx + 100.7*torso_z - 0.01604*torso_z*torso_vz + 1.721*torso_z*torso_wx + 421.4*torso_z*torso_vz*torso_wx + 2.611*hip_2 + 163*torso_vx - 8.31*hip_2*torso_vx - 12.64*torso_z*ankle_4_vel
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
  policy_file: exp_ant/meanrank/policy.bin
  pooled:
    episodes: 30
    return_mean: -1200.596462
    return_std: 322.4461963
    mean_x_velocity: 0.04028793294
    mean_length: 970.6333333
  std_of_seed_means: 68.4204391
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: -1112.411823
        return_std: 402.2514026
        mean_x_velocity: 0.03944842617
        mean_length: 911.9
        returns: [-879.2982468, -1550.09784, -1492.158978, -1021.287998, -1259.554532, -1101.569644, -1587.859259, -1145.147564, -945.8106646, -141.3335055]
        x_velocities: [0.02817245604, 0.02402472833, 0.05541654858, 0.01777119621, 0.01494693912, 0.07351104631, 0.03034271484, 0.1149230737, -0.03295104845, 0.068326607]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 119]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -1279.179894
        return_std: 231.6508054
        mean_x_velocity: 0.05275103146
        mean_length: 1000
        returns: [-871.8843552, -997.7894354, -1350.298996, -1556.338468, -1275.644156, -1105.493337, -1401.449155, -1137.191106, -1545.284832, -1550.425099]
        x_velocities: [0.06978834897, 0.0495378361, 0.1072169597, 0.01125719208, 0.05044617096, 0.09821248946, 0.02740102664, 0.1178789585, -0.002606031355, -0.001622636453]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: -1210.197668
        return_std: 287.057995
        mean_x_velocity: 0.02866434118
        mean_length: 1000
        returns: [-1359.415356, -1670.800068, -1313.275686, -880.5010797, -729.1509432, -1360.507942, -1173.934334, -1575.068374, -1087.575445, -951.7474478]
        x_velocities: [0.003290064226, 0.01825859404, -0.0277994826, 0.04686904062, 0.02669620826, 0.01685105909, 0.003515603979, 0.04378267785, 0.04644237081, 0.1087372755]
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
return_ratio: -0.2940744542
correlation:
  pearson: 0.913821677
  pearson_without_learner: 0.9939524564
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 99348.38843, 1000]
    - [expert_policy_rollouts, 4618.571769, 100702.3533, 1000]
    - [expert_policy_rollouts, 4713.150117, 102342.8506, 1000]
    - [expert_policy_rollouts, 4584.819919, 98988.55032, 1000]
    - [expert_policy_rollouts, 3115.990905, 72915.32116, 1000]
    - [expert_policy_rollouts, 4323.493769, 96847.88658, 1000]
    - [expert_policy_rollouts, 1426.172141, 31782.19985, 344]
    - [expert_policy_rollouts, 4687.118011, 100696.8013, 1000]
    - [expert_policy_rollouts, 4526.001707, 99700.8025, 1000]
    - [expert_policy_rollouts, 4421.071121, 98818.89736, 1000]
    - [expert_policy_rollouts, 4721.75916, 102023.7071, 1000]
    - [expert_policy_rollouts, 4462.975749, 98558.55919, 1000]
    - [expert_policy_rollouts, 4487.33758, 98377.08871, 1000]
    - [expert_policy_rollouts, 4743.405292, 102230.0909, 1000]
    - [expert_policy_rollouts, 1663.398642, 38221.42725, 415]
    - [expert_policy_rollouts, 4503.060514, 98391.38289, 1000]
    - [expert_policy_rollouts, 4874.589955, 105053.8616, 1000]
    - [expert_policy_rollouts, 4596.771937, 100682.4537, 1000]
    - [expert_policy_rollouts, 4438.499485, 99877.12362, 1000]
    - [expert_policy_rollouts, 4386.935092, 97024.57483, 1000]
    - [expert_policy_rollouts, 4715.277705, 101918.306, 1000]
    - [expert_policy_rollouts, 4710.338422, 101808.5398, 1000]
    - [expert_policy_rollouts, 4475.328624, 98232.32283, 1000]
    - [expert_policy_rollouts, 4564.392425, 99645.18591, 1000]
    - [expert_policy_rollouts, 4239.173107, 93466.27787, 1000]
    - [expert_policy_rollouts, 4559.725431, 100141.1996, 1000]
    - [expert_policy_rollouts, 4430.643557, 98387.747, 1000]
    - [expert_policy_rollouts, 4546.42194, 99452.44396, 1000]
    - [expert_policy_rollouts, 4338.351627, 97098.32472, 1000]
    - [expert_policy_rollouts, 4547.180916, 100193.3786, 1000]
    - [expert_policy_rollouts, 4686.01603, 102387.8653, 1000]
    - [expert_policy_rollouts, 4269.014017, 95063.67183, 1000]
    - [expert_policy_rollouts, 4401.10552, 98613.35271, 1000]
    - [expert_policy_rollouts, 4451.760018, 97874.70385, 1000]
    - [expert_policy_rollouts, 4457.259455, 97361.24294, 1000]
    - [expert_policy_rollouts, 4158.123039, 94447.71436, 1000]
    - [expert_policy_rollouts, 4537.628368, 98668.18132, 1000]
    - [expert_policy_rollouts, 4385.821469, 97188.7365, 1000]
    - [expert_policy_rollouts, 4428.636578, 98630.82833, 1000]
    - [expert_policy_rollouts, 4426.368508, 98623.88804, 1000]
    - [expert_policy_rollouts, 4567.278251, 99863.51003, 1000]
    - [expert_policy_rollouts, 4564.998239, 99191.41846, 1000]
    - [expert_policy_rollouts, 4654.572562, 101426.5944, 1000]
    - [expert_policy_rollouts, 1063.799356, 23867.75386, 252]
    - [expert_policy_rollouts, 2925.405078, 62934.83647, 1000]
    - [expert_policy_rollouts, 4642.035398, 99486.2663, 1000]
    - [expert_policy_rollouts, 4451.679536, 98535.30188, 1000]
    - [expert_policy_rollouts, 4328.118637, 96669.22315, 1000]
    - [expert_policy_rollouts, 4492.387946, 98770.3914, 1000]
    - [expert_policy_rollouts, 4689.797765, 101694.4597, 1000]
    - [non_expert_policy_rollouts, 820.5572734, 32526.42885, 1000]
    - [non_expert_policy_rollouts, 665.1884675, 30129.49386, 1000]
    - [non_expert_policy_rollouts, 839.8616272, 32715.03938, 1000]
    - [non_expert_policy_rollouts, 493.4497837, 32360.19518, 1000]
    - [non_expert_policy_rollouts, 822.5158354, 32653.18237, 1000]
    - [non_expert_policy_rollouts, 859.6828569, 32581.9109, 1000]
    - [non_expert_policy_rollouts, 840.6451451, 32774.62877, 1000]
    - [non_expert_policy_rollouts, 450.5923454, 11061.11328, 1000]
    - [non_expert_policy_rollouts, 666.17121, 29635.60094, 1000]
    - [non_expert_policy_rollouts, 845.8402159, 28397.30282, 1000]
    - [non_expert_policy_rollouts, 833.8819231, 32466.93012, 1000]
    - [non_expert_policy_rollouts, 838.1905598, 32486.70929, 1000]
    - [non_expert_policy_rollouts, 836.2307477, 32560.54857, 1000]
    - [non_expert_policy_rollouts, 436.3356702, 32934.77441, 1000]
    - [non_expert_policy_rollouts, 501.7621489, 15602.23978, 1000]
    - [non_expert_policy_rollouts, 859.3977794, 32490.15707, 1000]
    - [non_expert_policy_rollouts, 830.1788231, 32613.27758, 1000]
    - [non_expert_policy_rollouts, 858.0933623, 32458.07224, 1000]
    - [non_expert_policy_rollouts, 846.1078423, 32950.69036, 1000]
    - [non_expert_policy_rollouts, 671.9733438, 19777.37734, 1000]
    - [non_expert_policy_rollouts, 324.230898, 32438.34397, 1000]
    - [non_expert_policy_rollouts, 383.6621064, 13216.69145, 1000]
    - [non_expert_policy_rollouts, 818.6221998, 32230.11417, 1000]
    - [non_expert_policy_rollouts, 837.5794426, 32426.92484, 1000]
    - [non_expert_policy_rollouts, 851.2356428, 32328.74465, 1000]
    - [non_expert_policy_rollouts, 849.8740072, 32410.35262, 1000]
    - [non_expert_policy_rollouts, 450.712607, 32339.59016, 1000]
    - [non_expert_policy_rollouts, 824.8736475, 32572.58445, 1000]
    - [non_expert_policy_rollouts, 821.2058553, 32591.63263, 1000]
    - [non_expert_policy_rollouts, 826.3286495, 32312.98184, 1000]
    - [non_expert_policy_rollouts, 723.086977, 29760.50277, 1000]
    - [non_expert_policy_rollouts, 854.1066147, 32604.84298, 1000]
    - [non_expert_policy_rollouts, 838.544807, 32626.48166, 1000]
    - [non_expert_policy_rollouts, 864.8085011, 32575.54928, 1000]
    - [non_expert_policy_rollouts, 852.6646977, 32545.9831, 1000]
    - [non_expert_policy_rollouts, 810.4984037, 32618.92927, 1000]
    - [non_expert_policy_rollouts, 854.187214, 32507.85873, 1000]
    - [non_expert_policy_rollouts, 832.4751313, 32551.12411, 1000]
    - [non_expert_policy_rollouts, 855.3347233, 32377.98399, 1000]
    - [non_expert_policy_rollouts, 848.6498995, 32491.12216, 1000]
    - [non_expert_policy_rollouts, 541.3894613, 32628.78571, 1000]
    - [non_expert_policy_rollouts, 862.0983079, 32548.48949, 1000]
    - [non_expert_policy_rollouts, 858.9013494, 32610.42985, 1000]
    - [non_expert_policy_rollouts, 384.6296104, 33113.21488, 1000]
    - [non_expert_policy_rollouts, 483.5144245, 32360.77381, 1000]
    - [non_expert_policy_rollouts, 850.9709165, 32534.85424, 1000]
    - [non_expert_policy_rollouts, 859.5083694, 32536.27311, 1000]
    - [non_expert_policy_rollouts, 805.9670199, 32466.2707, 1000]
    - [non_expert_policy_rollouts, 854.5323475, 32596.66125, 1000]
    - [non_expert_policy_rollouts, 865.1487311, 32609.78714, 1000]
    - [learner_rollouts, -1204.861144, 36871.85461, 1000]
    - [learner_rollouts, -1047.635837, 33735.71679, 1000]
    - [learner_rollouts, -1241.546716, 38375.89916, 1000]
    - [learner_rollouts, -1363.130909, 39261.3424, 1000]
    - [learner_rollouts, -1141.305205, 36095.28571, 1000]
    - [learner_rollouts, -1233.16343, 36687.46154, 1000]
    - [learner_rollouts, -1145.490488, 37965.51194, 1000]
    - [learner_rollouts, -679.7990202, 31639.9686, 1000]
    - [learner_rollouts, -834.5333218, 32192.45534, 1000]
    - [learner_rollouts, -1729.747596, 16216.92562, 1000]
    - [learner_rollouts, -749.0729141, 31473.34713, 1000]
    - [learner_rollouts, -1009.404236, 32888.81535, 1000]
    - [learner_rollouts, -1282.883519, 36508.71075, 1000]
    - [learner_rollouts, -974.5535297, 37313.26863, 1000]
    - [learner_rollouts, -662.9987776, 27544.53865, 626]
    - [learner_rollouts, -424.6182382, 16589.51004, 390]
    - [learner_rollouts, -1297.257881, 37995.73842, 1000]
    - [learner_rollouts, -151.4385469, 5005.891145, 128]
    - [learner_rollouts, -975.46405, 34752.87981, 1000]
    - [learner_rollouts, -918.4640231, 32770.22991, 1000]
    - [learner_rollouts, -1019.31238, 38015.09578, 1000]
    - [learner_rollouts, -1328.379568, 37354.84373, 1000]
    - [learner_rollouts, -959.7506651, 33333.84604, 1000]
    - [learner_rollouts, -1022.145373, 37271.24975, 1000]
    - [learner_rollouts, -690.506454, 31353.41209, 1000]
    - [learner_rollouts, -1023.496359, 35656.42303, 1000]
    - [learner_rollouts, -898.3118058, 36477.16154, 1000]
    - [learner_rollouts, -255.3220746, 9390.436946, 219]
    - [learner_rollouts, -1197.568429, 36700.04716, 1000]
    - [learner_rollouts, -933.7634842, 37548.33382, 1000]
    - [learner_rollouts, -1071.329401, 37425.28434, 1000]
    - [learner_rollouts, -1503.433967, 37846.05402, 1000]
    - [learner_rollouts, -1504.02911, 38615.28803, 1000]
    - [learner_rollouts, -440.099305, 15705.5754, 362]
    - [learner_rollouts, -1222.522072, 21436.15724, 1000]
    - [learner_rollouts, -1466.700349, 15083.14474, 1000]
    - [learner_rollouts, -1205.474954, 36796.82222, 1000]
    - [learner_rollouts, -427.1205292, 16393.47143, 390]
    - [learner_rollouts, -1355.98501, 37288.14271, 1000]
    - [learner_rollouts, -913.4939328, 33473.24717, 1000]
    - [learner_rollouts, -1169.419326, 36551.57399, 1000]
    - [learner_rollouts, -917.3823545, 32694.30099, 1000]
    - [learner_rollouts, -1341.116067, 37257.10248, 1000]
    - [learner_rollouts, -1822.962222, 23796.00795, 1000]
    - [learner_rollouts, -675.0221858, 22946.98309, 551]
    - [learner_rollouts, -1099.439444, 37295.44388, 1000]
    - [learner_rollouts, -1578.029703, 36675.36057, 1000]
    - [learner_rollouts, -1241.031496, 39811.57546, 1000]
    - [learner_rollouts, -1637.235453, 16089.32545, 1000]
    - [learner_rollouts, -1312.727146, 14249.00458, 1000]
wasserstein:
  w1: 1.385198207
  w2: 1.448745803
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 29119
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 54.55806723

# treward evaluate --reward runs/ant_standard_induction_trajectory_action_penalty_2/reward.yaml --policy runs/ant_standard_induction_trajectory_action_penalty_2/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -5.374*ankle_3_vel + 0.5736*ankle_4_vel - 213*ankle_3_vel^2 + 90.33*ankle_3_vel*ankle_4_vel - 30.28*ankle_3_vel^2*ankle_4_vel - 8.824*ankle_1 + 0.08182*torso_vz + 0.212*torso_wx + 8.802*ankle_1*torso_vz + 5.566*ankle_1*torso_wx + 142.4*torso_vz*torso_wx + 413.4*ankle_1*torso_vz*torso_wx + 123.6*torso_z + 0.006662*torso_z*torso_vz + 0.6888*torso_z*torso_wx + 398.8*torso_z*torso_vz*torso_wx + 0.8141*hip_2 + 162*torso_vx - 7.923*hip_2*torso_vx - 12.2*torso_z*ankle_4_vel - 3.562*torso_qz^2*hip_4 + 12.17*torso_qz^2*hip_2 - 8.024*torso_qz*hip_2*ankle_4 + 17*torso_qz*ankle_1*hip_2 - 11.74*torso_qz*ankle_2_vel^2 - 265*ankle_4*ankle_2_vel^2 - 1.794*torso_qw*hip_2*ankle_4 + 0.6434*torso_qw*hip_2*ankle_3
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
  policy_file: runs/ant_standard_induction_trajectory_action_penalty_2/policy.bin
  pooled:
    episodes: 30
    return_mean: 253.0139637
    return_std: 125.7898886
    mean_x_velocity: 0.4931595056
    mean_length: 833.1
  std_of_seed_means: 1.870030092
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 255.453275
        return_std: 141.7244458
        mean_x_velocity: 0.4508027665
        mean_length: 964
        returns: [363.6704917, 49.46172206, 401.3117407, -16.82478305, 263.8310569, 228.9320348, 459.240147, 289.2079301, 320.5055623, 195.1968471]
        x_velocities: [0.4541536893, 0.1513484243, 0.6735809189, 0.05407678893, 0.5100860278, 0.3289918032, 0.7811998339, 0.5365741661, 0.5203496611, 0.4976663513]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 931, 1000, 1000, 709]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 250.9095261
        return_std: 130.3004664
        mean_x_velocity: 0.5974269229
        mean_length: 690
        returns: [426.9421618, 210.8028543, 142.7123453, 410.7438887, 448.0329948, 237.2569849, 206.3119867, 265.2565866, 98.22177195, 62.81368541]
        x_velocities: [0.6841511391, 0.05778011938, 0.8088592947, 0.5651099531, 0.768246595, 0.9107444357, 0.2631949997, 0.4753077291, 0.898893643, 0.5419813199]
        lengths: [1000, 1000, 267, 1000, 827, 390, 1000, 1000, 156, 260]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 252.67909
        return_std: 101.9547306
        mean_x_velocity: 0.4312488274
        mean_length: 845.3
        returns: [211.3867544, 105.0362841, 220.0770162, 181.9246963, 495.7273708, 195.4940144, 323.6717729, 198.2941705, 296.8885439, 298.2902762]
        x_velocities: [0.2640897817, 0.7594836325, 0.3686797098, 0.2193874657, 0.08140525916, 0.6639896228, 0.5715400933, 0.2064945431, 0.6918656844, 0.4855524811]
        lengths: [1000, 235, 1000, 1000, 1000, 542, 1000, 1000, 676, 1000]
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
return_ratio: 0.06197331547
learned_return_gap: 51818.0611
correlation:
  pearson: 0.9089707805
  pearson_without_learner: 0.9893509151
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 109549.694, 1000]
    - [expert_policy_rollouts, 4618.571769, 110873.2866, 1000]
    - [expert_policy_rollouts, 4713.150117, 112323.7112, 1000]
    - [expert_policy_rollouts, 4584.819919, 109018.223, 1000]
    - [expert_policy_rollouts, 3115.990905, 82111.3921, 1000]
    - [expert_policy_rollouts, 4323.493769, 107187.9367, 1000]
    - [expert_policy_rollouts, 1426.172141, 35327.67134, 344]
    - [expert_policy_rollouts, 4687.118011, 110717.1852, 1000]
    - [expert_policy_rollouts, 4526.001707, 109982.668, 1000]
    - [expert_policy_rollouts, 4421.071121, 109127.516, 1000]
    - [expert_policy_rollouts, 4721.75916, 112103.2096, 1000]
    - [expert_policy_rollouts, 4462.975749, 108964.9718, 1000]
    - [expert_policy_rollouts, 4487.33758, 108443.3821, 1000]
    - [expert_policy_rollouts, 4743.405292, 112241.6797, 1000]
    - [expert_policy_rollouts, 1663.398642, 42595.1862, 415]
    - [expert_policy_rollouts, 4503.060514, 108513.5495, 1000]
    - [expert_policy_rollouts, 4874.589955, 115185.803, 1000]
    - [expert_policy_rollouts, 4596.771937, 111110.484, 1000]
    - [expert_policy_rollouts, 4438.499485, 110176.4546, 1000]
    - [expert_policy_rollouts, 4386.935092, 107231.7086, 1000]
    - [expert_policy_rollouts, 4715.277705, 112001.464, 1000]
    - [expert_policy_rollouts, 4710.338422, 112056.0893, 1000]
    - [expert_policy_rollouts, 4475.328624, 108350.25, 1000]
    - [expert_policy_rollouts, 4564.392425, 109764.15, 1000]
    - [expert_policy_rollouts, 4239.173107, 103631.4873, 1000]
    - [expert_policy_rollouts, 4559.725431, 110367.3868, 1000]
    - [expert_policy_rollouts, 4430.643557, 108565.2149, 1000]
    - [expert_policy_rollouts, 4546.42194, 109738.2657, 1000]
    - [expert_policy_rollouts, 4338.351627, 107439.0124, 1000]
    - [expert_policy_rollouts, 4547.180916, 110538.0736, 1000]
    - [expert_policy_rollouts, 4686.01603, 112446.7984, 1000]
    - [expert_policy_rollouts, 4269.014017, 105533.0235, 1000]
    - [expert_policy_rollouts, 4401.10552, 108856.5169, 1000]
    - [expert_policy_rollouts, 4451.760018, 108195.8222, 1000]
    - [expert_policy_rollouts, 4457.259455, 107650.4746, 1000]
    - [expert_policy_rollouts, 4158.123039, 104606.0818, 1000]
    - [expert_policy_rollouts, 4537.628368, 108706.6867, 1000]
    - [expert_policy_rollouts, 4385.821469, 107560.4376, 1000]
    - [expert_policy_rollouts, 4428.636578, 108914.3741, 1000]
    - [expert_policy_rollouts, 4426.368508, 109023.7073, 1000]
    - [expert_policy_rollouts, 4567.278251, 109967.2347, 1000]
    - [expert_policy_rollouts, 4564.998239, 109237.3556, 1000]
    - [expert_policy_rollouts, 4654.572562, 111526.6317, 1000]
    - [expert_policy_rollouts, 1063.799356, 26484.65063, 252]
    - [expert_policy_rollouts, 2925.405078, 70948.28586, 1000]
    - [expert_policy_rollouts, 4642.035398, 109491.8249, 1000]
    - [expert_policy_rollouts, 4451.679536, 108707.4218, 1000]
    - [expert_policy_rollouts, 4328.118637, 106863.9716, 1000]
    - [expert_policy_rollouts, 4492.387946, 108987.6042, 1000]
    - [expert_policy_rollouts, 4689.797765, 111835.0024, 1000]
    - [non_expert_demos, 560.291428, 43962.45063, 1000]
    - [non_expert_demos, 851.0480317, 44261.63028, 1000]
    - [non_expert_demos, 295.8808268, 45847.17975, 1000]
    - [non_expert_demos, 841.5335258, 44136.71702, 1000]
    - [non_expert_demos, 851.8970256, 44269.43194, 1000]
    - [non_expert_demos, 852.7809493, 44341.79369, 1000]
    - [non_expert_demos, 451.744037, 45221.57363, 1000]
    - [non_expert_demos, 824.6002671, 44333.11099, 1000]
    - [non_expert_demos, 842.6573053, 44380.4682, 1000]
    - [non_expert_demos, 825.3701471, 44396.63581, 1000]
    - [non_expert_demos, 839.8825528, 44482.60217, 1000]
    - [non_expert_demos, 813.6113791, 44359.81417, 1000]
    - [non_expert_demos, 829.7060302, 44290.65355, 1000]
    - [non_expert_demos, 846.6551972, 44279.76209, 1000]
    - [non_expert_demos, 817.6618984, 44149.06267, 1000]
    - [non_expert_demos, 845.9031692, 44465.93137, 1000]
    - [non_expert_demos, 845.2692949, 44014.26774, 1000]
    - [non_expert_demos, 821.2874739, 44392.6087, 1000]
    - [non_expert_demos, 829.1927565, 44088.53524, 1000]
    - [non_expert_demos, 845.245289, 44233.56867, 1000]
    - [learner_rollouts, 537.7392762, 64376.63346, 1000]
    - [learner_rollouts, 259.0403175, 52242.16551, 870]
    - [learner_rollouts, 435.0931539, 61911.27084, 1000]
    - [learner_rollouts, 208.8469794, 30541.22564, 496]
    - [learner_rollouts, 192.7084733, 56300.57587, 1000]
    - [learner_rollouts, 272.2768361, 54305.91419, 1000]
    - [learner_rollouts, 203.6383231, 49185.50226, 1000]
    - [learner_rollouts, 116.3813319, 14536.95604, 221]
    - [learner_rollouts, 290.5522752, 60466.69352, 1000]
    - [learner_rollouts, 133.7953353, 16383.17986, 261]
    - [learner_rollouts, 177.7967364, 37432.71977, 610]
    - [learner_rollouts, 40.28144616, 14123.4502, 234]
    - [learner_rollouts, 224.6068929, 53396.63924, 1000]
    - [learner_rollouts, 193.2568427, 29112.11046, 473]
    - [learner_rollouts, 395.4281943, 61719.24661, 1000]
    - [learner_rollouts, 521.2976722, 63912.54231, 1000]
    - [learner_rollouts, 473.3057277, 62271.12108, 1000]
    - [learner_rollouts, 462.5971367, 58511.21576, 1000]
    - [learner_rollouts, 364.095755, 60543.74645, 1000]
    - [learner_rollouts, 400.2311318, 61608.59425, 1000]
    - [learner_rollouts, 136.1359177, 56274.70232, 1000]
    - [learner_rollouts, 71.91696479, 13504.64747, 228]
    - [learner_rollouts, 296.7394778, 60639.49629, 1000]
    - [learner_rollouts, 499.8501804, 63417.10778, 1000]
    - [learner_rollouts, 355.5426288, 59952.72924, 1000]
    - [learner_rollouts, 405.4123469, 62487.92207, 1000]
    - [learner_rollouts, 234.625597, 58238.58566, 1000]
    - [learner_rollouts, 431.3480953, 62726.4227, 1000]
    - [learner_rollouts, 431.0757785, 59917.79807, 951]
    - [learner_rollouts, 182.8762905, 55624.02942, 1000]
    - [learner_rollouts, 497.0244309, 63629.30632, 1000]
    - [learner_rollouts, 112.9146278, 15589.78134, 240]
    - [learner_rollouts, 393.4406833, 60988.55534, 1000]
    - [learner_rollouts, 262.4841918, 56897.92455, 1000]
    - [learner_rollouts, 371.2457407, 60473.11723, 1000]
    - [learner_rollouts, 308.2969916, 59893.41423, 1000]
    - [learner_rollouts, 493.614403, 63810.13181, 1000]
    - [learner_rollouts, 333.1213471, 52607.89344, 1000]
    - [learner_rollouts, 247.0725982, 59404.35207, 1000]
    - [learner_rollouts, 401.3639402, 62161.0208, 1000]
    - [learner_rollouts, 276.1692156, 59969.32153, 1000]
    - [learner_rollouts, 103.2708499, 55501.80007, 1000]
    - [learner_rollouts, 317.0896831, 60604.92706, 1000]
    - [learner_rollouts, 317.644695, 60008.2314, 1000]
    - [learner_rollouts, 225.3915232, 54733.93811, 1000]
    - [learner_rollouts, 172.7960623, 24255.46397, 380]
    - [learner_rollouts, 64.62104451, 10857.99619, 174]
    - [learner_rollouts, 272.6533705, 52026.14052, 1000]
    - [learner_rollouts, 132.8749925, 16508.17761, 257]
    - [learner_rollouts, 133.106326, 14994.39465, 226]
    - [learner_rollouts, 177.2081432, 33182.77748, 545]
    - [learner_rollouts, 308.1934024, 56265.18931, 942]
    - [learner_rollouts, 314.1474532, 58957.5686, 1000]
    - [learner_rollouts, 100.5054649, 53160.0115, 1000]
    - [learner_rollouts, 371.0447312, 61490.43471, 1000]
    - [learner_rollouts, 63.66655779, 9064.863262, 141]
    - [learner_rollouts, 360.6656098, 60629.29611, 1000]
    - [learner_rollouts, 253.3142001, 59498.34213, 1000]
    - [learner_rollouts, 412.8967522, 60601.59412, 1000]
    - [learner_rollouts, 108.7345762, 19431.32069, 309]
    - [learner_rollouts, 159.5411005, 30031.71434, 487]
    - [learner_rollouts, 176.9213884, 57944.6136, 1000]
    - [learner_rollouts, 390.7962945, 61473.70727, 1000]
    - [learner_rollouts, 197.7429287, 57972.98545, 1000]
    - [learner_rollouts, 349.6081833, 60578.89308, 1000]
    - [learner_rollouts, 283.7477369, 60534.20735, 1000]
    - [learner_rollouts, 174.5213635, 52067.84424, 1000]
    - [learner_rollouts, 203.9193887, 52378.79543, 869]
    - [learner_rollouts, 285.6484216, 58504.60061, 1000]
    - [learner_rollouts, 179.5948225, 52740.08098, 1000]
    - [learner_rollouts, 368.4508536, 60687.65488, 1000]
    - [learner_rollouts, 272.4687877, 58870.51102, 1000]
    - [learner_rollouts, 186.8167017, 51644.15536, 1000]
    - [learner_rollouts, 413.4184149, 62754.42366, 1000]
    - [learner_rollouts, 241.6527093, 54265.41982, 1000]
    - [learner_rollouts, 143.4297137, 16123.71631, 253]
    - [learner_rollouts, 256.3812749, 57709.09213, 1000]
    - [learner_rollouts, 139.3762004, 38350.55542, 645]
    - [learner_rollouts, 171.4676814, 21420.56224, 331]
    - [learner_rollouts, 440.2163442, 62033.48271, 1000]
wasserstein:
  w1: 1.564102194
  w2: 1.575401741
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 24993
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 47.40444144

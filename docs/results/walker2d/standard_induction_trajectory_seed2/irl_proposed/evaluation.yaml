# treward evaluate --reward runs/w2_induction_trajectory_seed2/reward.yaml --policy runs/w2_induction_trajectory_seed2/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 154.6*rootx_vel + 3.785*rootz_vel - 1.538*rooty_vel + 35.64*rootx_vel*rootz_vel - 6.357*rootx_vel*rooty_vel + 68.44*rootz_vel*rooty_vel + 427.5*rootx_vel*rootz_vel*rooty_vel - 12.02*foot_left_joint - 131.3*foot_left_joint*rootx_vel + 108.9*rootz - 1.318*thigh_joint_vel + 4.318*foot_left_joint_vel - 1.533*rootz*thigh_joint_vel + 12.35*rootz*foot_left_joint_vel - 11.82*thigh_joint_vel*foot_left_joint_vel - 31.71*rootz*thigh_joint_vel*foot_left_joint_vel + 121.1*foot_left_joint^2 + 97.46*foot_joint^2 + 9.663*rootz*foot_joint*foot_left_joint_vel + 1129*rootz^2*rooty - 89.55*thigh_left_joint*rooty_vel*thigh_joint_vel + 9.195*leg_joint_vel*foot_joint_vel*leg_left_joint_vel + 9.843*rootz*thigh_joint_vel*foot_joint_vel + 4.726*thigh_joint_vel*foot_joint_vel
reward_parameters: 24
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
  policy_file: runs/w2_induction_trajectory_seed2/policy.bin
  pooled:
    episodes: 30
    return_mean: 2052.380905
    return_std: 1246.544903
    mean_x_velocity: 1.257330116
    mean_length: 781.9666667
  std_of_seed_means: 332.2704534
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1588.543545
        return_std: 967.2986806
        mean_x_velocity: 0.986880994
        mean_length: 732
        returns: [877.7698627, 2910.850282, 1963.527064, 997.6644873, 2503.23892, 249.4272683, 76.4355433, 1378.975565, 2217.928799, 2709.617656]
        x_velocities: [1.421616916, 1.914248404, 0.9667842802, 0.0004417222746, 1.506580126, 0.4205137662, -0.5161241152, 1.220429038, 1.22131436, 1.713005443]
        lengths: [363, 1000, 1000, 1000, 1000, 176, 159, 622, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2349.465979
        return_std: 1143.488546
        mean_x_velocity: 1.481215507
        mean_length: 844.8
        returns: [2165.663339, 2845.744662, 3030.754611, 105.4415975, 2959.946187, 2877.542478, 3547.27676, 3341.538909, 294.0446732, 2326.706572]
        x_velocities: [1.186524229, 1.849054584, 2.034158631, -0.4530463622, 1.963424422, 1.880890639, 2.550741206, 2.34501957, 0.1254127434, 1.329975404]
        lengths: [992, 1000, 1000, 194, 1000, 1000, 1000, 1000, 262, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2219.133191
        return_std: 1444.707179
        mean_x_velocity: 1.303893847
        mean_length: 769.1
        returns: [194.8621695, -186.1263473, 3262.413061, 3675.476808, 3055.77719, 2747.501624, 3048.111655, 2920.048024, 130.9832728, 3342.28445]
        x_velocities: [-0.03233033502, -1.649767757, 2.265863147, 2.678986675, 2.059241683, 1.750895695, 2.051582881, 1.923445825, -0.3548147865, 2.345835442]
        lengths: [202, 285, 1000, 1000, 1000, 1000, 1000, 1000, 204, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/walker2d_expert.bin
  pooled:
    episodes: 30
    return_mean: 4014.237629
    return_std: 36.99072947
    mean_x_velocity: 3.01713869
    mean_length: 1000
  std_of_seed_means: 2.327986581
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 4015.879279
        return_std: 42.12125595
        mean_x_velocity: 3.018781949
        mean_length: 1000
        returns: [3954.16802, 4098.516952, 4017.603551, 3990.573755, 4045.392391, 4040.92479, 3976.709723, 4007.164682, 3972.974374, 4054.764548]
        x_velocities: [2.957076965, 3.101510452, 3.0204929, 2.993473695, 3.04833921, 3.043851599, 2.979565839, 3.010015123, 2.975802517, 3.057691191]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 4015.888245
        return_std: 40.77869778
        mean_x_velocity: 3.018789515
        mean_length: 1000
        returns: [4037.880432, 3960.962581, 4039.958877, 3965.412493, 3968.140936, 4005.220149, 4093.957545, 4026.491895, 4052.537815, 4008.319725]
        x_velocities: [3.040823129, 2.963859319, 3.042886207, 2.968307545, 2.970990955, 3.008119851, 3.09690061, 3.029393426, 3.055401442, 3.011212663]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 4010.945363
        return_std: 25.52608942
        mean_x_velocity: 3.013844605
        mean_length: 1000
        returns: [3995.727452, 3974.533212, 3975.949948, 4006.950285, 4036.679596, 4031.375511, 4039.878654, 4044.40265, 4018.114369, 3985.841949]
        x_velocities: [2.998604324, 2.977473305, 2.978807998, 3.009837415, 3.039599336, 3.034285021, 3.042843004, 3.047331757, 3.020987905, 2.988675984]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 150
  return_mean: 3757.410198
  return_std: 795.5161356
expert_reference: expert_demos
expert_return: 3757.410198
return_ratio: 0.5462222107
learned_return_gap: 39311.14023
correlation:
  pearson: 0.9694107017
  pearson_without_learner: 0.9864903523
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 126792.3114, 1000]
    - [expert_policy_rollouts, 4048.83688, 126913.8149, 1000]
    - [expert_policy_rollouts, 4053.739877, 127389.8123, 1000]
    - [expert_policy_rollouts, 3987.177222, 126109.0911, 1000]
    - [expert_policy_rollouts, 4065.961421, 126699.04, 1000]
    - [expert_policy_rollouts, 4028.249693, 126779.8513, 1000]
    - [expert_policy_rollouts, 3982.894051, 126290.8837, 1000]
    - [expert_policy_rollouts, 4002.251265, 126313.3791, 1000]
    - [expert_policy_rollouts, 4014.063106, 126417.8883, 1000]
    - [expert_policy_rollouts, 4052.409166, 127150.558, 1000]
    - [expert_policy_rollouts, 3962.09528, 125796.0296, 1000]
    - [expert_policy_rollouts, 4063.423989, 127734.3764, 1000]
    - [expert_policy_rollouts, 4010.436724, 126825.7878, 1000]
    - [expert_policy_rollouts, 3930.593707, 125689.7242, 1000]
    - [expert_policy_rollouts, 4070.143932, 126967.6577, 1000]
    - [expert_policy_rollouts, 4016.739864, 125511.6571, 1000]
    - [expert_policy_rollouts, 3961.943453, 125684.466, 1000]
    - [expert_policy_rollouts, 4006.988812, 126593.8228, 1000]
    - [expert_policy_rollouts, 4045.281598, 127468.5865, 1000]
    - [expert_policy_rollouts, 4100.162949, 127522.5417, 1000]
    - [expert_policy_rollouts, 3956.858125, 125809.0028, 1000]
    - [expert_policy_rollouts, 4035.380463, 126912.1633, 1000]
    - [expert_policy_rollouts, 4046.900368, 126964.7201, 1000]
    - [expert_policy_rollouts, 4051.313586, 127164.4283, 1000]
    - [expert_policy_rollouts, 4014.125316, 126866.5626, 1000]
    - [expert_policy_rollouts, 4092.590881, 127716.4052, 1000]
    - [expert_policy_rollouts, 4025.654182, 126538.388, 1000]
    - [expert_policy_rollouts, 4041.784137, 127094.6086, 1000]
    - [expert_policy_rollouts, 4029.548184, 127190.2528, 1000]
    - [expert_policy_rollouts, 4052.981994, 126956.6421, 1000]
    - [expert_policy_rollouts, 4033.013824, 127236.3245, 1000]
    - [expert_policy_rollouts, 4046.21099, 126774.6237, 1000]
    - [expert_policy_rollouts, 4001.231432, 126135.0946, 1000]
    - [expert_policy_rollouts, 4016.972984, 126721.1351, 1000]
    - [expert_policy_rollouts, 4044.068936, 126936.5983, 1000]
    - [expert_policy_rollouts, 3979.044438, 125499.8472, 1000]
    - [expert_policy_rollouts, 4005.635159, 126631.4537, 1000]
    - [expert_policy_rollouts, 4065.203026, 127394.1335, 1000]
    - [expert_policy_rollouts, 3986.72055, 125971.7867, 1000]
    - [expert_policy_rollouts, 4004.530761, 126416.932, 1000]
    - [expert_policy_rollouts, 3989.665755, 125658.9501, 1000]
    - [expert_policy_rollouts, 4016.834086, 126536.0749, 1000]
    - [expert_policy_rollouts, 4002.071921, 126078.8429, 1000]
    - [expert_policy_rollouts, 4096.994205, 127933.0063, 1000]
    - [expert_policy_rollouts, 4064.99352, 127313.1476, 1000]
    - [expert_policy_rollouts, 4049.110631, 127001.5798, 1000]
    - [expert_policy_rollouts, 4070.198575, 127611.2122, 1000]
    - [expert_policy_rollouts, 3987.933218, 125837.3487, 1000]
    - [expert_policy_rollouts, 3994.965658, 126391.8664, 1000]
    - [expert_policy_rollouts, 4056.674163, 126943.9837, 1000]
    - [non_expert_demos, 1120.359104, 60261.6119, 1000]
    - [non_expert_demos, 278.0873761, 43323.2408, 1000]
    - [non_expert_demos, 943.4826739, 87065.62351, 1000]
    - [non_expert_demos, 1664.709049, 70967.63672, 1000]
    - [non_expert_demos, 904.8202862, 51954.04421, 1000]
    - [non_expert_demos, 703.5976451, 49940.16562, 1000]
    - [non_expert_demos, 57.64397279, 30470.31597, 1000]
    - [non_expert_demos, 1178.809541, 65674.72018, 1000]
    - [non_expert_demos, 983.7467352, 81002.66377, 1000]
    - [non_expert_demos, 159.695959, 41100.95658, 1000]
    - [non_expert_demos, 854.2715026, 55906.62013, 1000]
    - [non_expert_demos, 1263.081185, 76487.82568, 1000]
    - [non_expert_demos, 790.5053699, 52632.97592, 1000]
    - [non_expert_demos, 864.2927702, 49160.19313, 1000]
    - [non_expert_demos, 680.0138701, 47256.1946, 1000]
    - [non_expert_demos, 1306.722745, 67001.64443, 1000]
    - [non_expert_demos, 831.3384096, 76493.83527, 1000]
    - [non_expert_demos, 1011.817843, 56032.83243, 1000]
    - [non_expert_demos, 976.5769086, 53748.60416, 1000]
    - [non_expert_demos, 1313.924461, 83406.532, 1000]
    - [non_expert_demos, 950.5543833, 61339.80188, 1000]
    - [non_expert_demos, 886.2406551, 60747.37696, 1000]
    - [non_expert_demos, 909.4759795, 60003.58814, 1000]
    - [non_expert_demos, 694.931311, 52393.17755, 1000]
    - [non_expert_demos, 1028.806988, 58212.47794, 1000]
    - [non_expert_demos, 1031.115207, 68196.51358, 1000]
    - [non_expert_demos, 875.0306982, 51513.07221, 1000]
    - [non_expert_demos, 887.1259189, 54388.1569, 1000]
    - [non_expert_demos, 1163.803653, 66111.16272, 1000]
    - [non_expert_demos, 883.1051273, 54976.85354, 1000]
    - [non_expert_demos, 804.2867271, 51810.11537, 1000]
    - [non_expert_demos, 522.3901396, 51025.54374, 1000]
    - [non_expert_demos, 228.4655711, 45109.71945, 1000]
    - [non_expert_demos, 83.27403145, 43057.04306, 1000]
    - [non_expert_demos, 183.4977151, 41361.4668, 1000]
    - [non_expert_demos, 865.8041401, 52136.50243, 1000]
    - [non_expert_demos, 924.2214697, 49576.12942, 1000]
    - [non_expert_demos, 443.7344638, 49973.78054, 1000]
    - [non_expert_demos, 219.4157856, 43141.73556, 1000]
    - [non_expert_demos, 722.5765014, 50990.10811, 1000]
    - [non_expert_demos, 821.9534999, 77660.57023, 1000]
    - [non_expert_demos, 995.8941649, 52856.06159, 1000]
    - [non_expert_demos, 917.2041509, 54647.07107, 1000]
    - [non_expert_demos, 1038.934101, 57105.37543, 1000]
    - [non_expert_demos, 1173.567872, 56250.0221, 1000]
    - [non_expert_demos, 543.2635738, 48958.55145, 1000]
    - [non_expert_demos, 914.2767352, 55661.68491, 1000]
    - [non_expert_demos, 817.162339, 69723.13828, 1000]
    - [non_expert_demos, 1190.050936, 59448.82498, 1000]
    - [non_expert_demos, 761.1889444, 55675.81021, 1000]
    - [learner_rollouts, 2944.685473, 106680.8837, 1000]
    - [learner_rollouts, 1984.837939, 96819.19731, 1000]
    - [learner_rollouts, 1949.888941, 97396.69475, 1000]
    - [learner_rollouts, 2329.597684, 100874.0328, 1000]
    - [learner_rollouts, 1753.25526, 90541.26175, 1000]
    - [learner_rollouts, 3205.57334, 111829.0946, 1000]
    - [learner_rollouts, 2953.729875, 108003.1519, 1000]
    - [learner_rollouts, 2713.256388, 106259.5004, 1000]
    - [learner_rollouts, 1906.751914, 92673.22479, 1000]
    - [learner_rollouts, 2675.427724, 105486.6538, 1000]
    - [learner_rollouts, 3578.155334, 116211.4571, 1000]
    - [learner_rollouts, 2663.254464, 105360.5132, 1000]
    - [learner_rollouts, 1188.743044, 56090.37879, 584]
    - [learner_rollouts, 1220.648787, 58417.34119, 631]
    - [learner_rollouts, 1943.80464, 95279.63567, 1000]
    - [learner_rollouts, 2845.310554, 108468.9506, 1000]
    - [learner_rollouts, 2825.597633, 107793.506, 1000]
    - [learner_rollouts, 2936.006823, 109192.1749, 1000]
    - [learner_rollouts, 3493.151225, 115306.7338, 1000]
    - [learner_rollouts, 3019.425501, 110250.8799, 1000]
    - [learner_rollouts, 2220.731843, 98457.95348, 1000]
    - [learner_rollouts, 2472.183607, 101953.3462, 1000]
    - [learner_rollouts, 1585.208212, 91488.01886, 1000]
    - [learner_rollouts, 1645.737927, 88391.16718, 1000]
    - [learner_rollouts, 195.9134519, 14909.20649, 181]
    - [learner_rollouts, 2407.606581, 102040.6865, 1000]
    - [learner_rollouts, 2192.642327, 99482.67584, 1000]
    - [learner_rollouts, 889.2170135, 52449.19433, 619]
    - [learner_rollouts, 1686.571965, 92202.28184, 1000]
    - [learner_rollouts, 1918.858651, 84486.52915, 910]
    - [learner_rollouts, 3208.360638, 110851.6589, 1000]
    - [learner_rollouts, 702.9736693, 44034.61306, 525]
    - [learner_rollouts, 2683.440875, 101697.7031, 1000]
    - [learner_rollouts, 2315.232265, 100566.2018, 1000]
    - [learner_rollouts, 2506.153874, 103569.1651, 1000]
    - [learner_rollouts, 2789.410592, 106415.1922, 1000]
    - [learner_rollouts, 2322.607037, 101172.5678, 1000]
    - [learner_rollouts, 1719.672847, 91754.02861, 1000]
    - [learner_rollouts, 16.37016157, 16599.67141, 248]
    - [learner_rollouts, 2670.336803, 104512.3626, 1000]
    - [learner_rollouts, 2537.604083, 101792.7303, 1000]
    - [learner_rollouts, 2293.01521, 99168.83129, 1000]
    - [learner_rollouts, 54.88615269, 13949.61238, 207]
    - [learner_rollouts, 1347.54494, 55931.60616, 563]
    - [learner_rollouts, 2585.365309, 104943.5055, 1000]
    - [learner_rollouts, 3172.624381, 110856.1085, 1000]
    - [learner_rollouts, 3413.517414, 114489.0105, 1000]
    - [learner_rollouts, 3193.836058, 112414.6858, 1000]
    - [learner_rollouts, 2267.877276, 100421.3668, 1000]
    - [learner_rollouts, 213.154348, 17116.4983, 230]
wasserstein:
  w1: 0.7583801916
  w2: 0.8470293495
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 23459
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 15.15265775

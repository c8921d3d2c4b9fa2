# treward evaluate --reward runs/ant_standard_induction_trajectory_action_penalty_4/reward.yaml --policy runs/ant_standard_induction_trajectory_action_penalty_4/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -3.082*ankle_3_vel + 0.5992*ankle_4_vel - 144.9*ankle_3_vel^2 + 100.3*ankle_3_vel*ankle_4_vel - 22.43*ankle_3_vel^2*ankle_4_vel - 14.14*ankle_1 + 0.0854*torso_vz + 0.3585*torso_wx + 1.573*ankle_1*torso_vz - 8.115*ankle_1*torso_wx + 104.5*torso_vz*torso_wx + 240*ankle_1*torso_vz*torso_wx + 78.18*torso_z + 0.02396*torso_z*torso_vz + 0.3489*torso_z*torso_wx + 256.4*torso_z*torso_vz*torso_wx - 1.798*hip_2 + 158.6*torso_vx - 8.586*hip_2*torso_vx - 12.8*torso_z*ankle_4_vel + 7.113*hip_1*ankle_3*ankle_2_vel - 20.94*hip_1*ankle_1*ankle_2_vel - 59.2*torso_qz*ankle_2_vel^2 + 2.238*torso_qz*ankle_1*hip_2 - 149.9*ankle_4*ankle_2_vel^2 + 118.7*ankle_3*ankle_2_vel^2 + 14.51*torso_qw*hip_4*ankle_4 + 0.8284*hip_4*ankle_4^2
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
  policy_file: runs/ant_standard_induction_trajectory_action_penalty_4/policy.bin
  pooled:
    episodes: 30
    return_mean: 982.526005
    return_std: 448.4273444
    mean_x_velocity: 0.931851405
    mean_length: 831.4333333
  std_of_seed_means: 171.8347541
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 744.0357237
        return_std: 431.048228
        mean_x_velocity: 0.8602671473
        mean_length: 708.1
        returns: [222.6358689, 137.0875557, 1217.873885, 436.7548306, 344.2832279, 1322.987502, 640.7220021, 747.5758744, 1229.264808, 1141.171682]
        x_velocities: [0.8024085119, 0.9798764885, 0.96683898, 1.112911758, 0.2056539014, 1.093909687, 1.034638061, 0.4578855753, 0.9790489679, 0.9694995413]
        lengths: [206, 110, 1000, 322, 1000, 1000, 492, 1000, 1000, 951]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1061.366154
        return_std: 435.528302
        mean_x_velocity: 0.9036822186
        mean_length: 906.9
        returns: [1221.960901, 1169.661676, 1435.139029, 1245.114571, 351.9256165, 1344.571081, 1326.889394, 1270.269771, 73.72779507, 1174.401702]
        x_velocities: [0.9768872745, 0.9022576431, 1.144440623, 0.9860733695, 0.2423958923, 1.051176916, 1.069494806, 0.9941129018, 0.7651882148, 0.9047945449]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 69, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1142.176138
        return_std: 373.0847419
        mean_x_velocity: 1.031604849
        mean_length: 879.3
        returns: [1302.370012, 1215.599528, 1312.416596, 1422.369535, 1376.640325, 127.8542713, 1314.036455, 1253.680569, 1282.916204, 813.8778821]
        x_velocities: [1.035699903, 0.9862097835, 1.049570604, 1.147973283, 1.120603136, 0.9780171434, 1.043165542, 0.9933907911, 1.021702014, 0.9397162922]
        lengths: [1000, 1000, 1000, 1000, 1000, 103, 1000, 1000, 1000, 690]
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
return_ratio: 0.2406602117
learned_return_gap: 42874.79398
correlation:
  pearson: 0.9515510169
  pearson_without_learner: 0.996661685
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 88887.6925, 1000]
    - [expert_policy_rollouts, 4618.571769, 90129.22746, 1000]
    - [expert_policy_rollouts, 4713.150117, 91544.27184, 1000]
    - [expert_policy_rollouts, 4584.819919, 88516.36337, 1000]
    - [expert_policy_rollouts, 3115.990905, 63483.3007, 1000]
    - [expert_policy_rollouts, 4323.493769, 86320.68888, 1000]
    - [expert_policy_rollouts, 1426.172141, 28390.65645, 344]
    - [expert_policy_rollouts, 4687.118011, 90074.56729, 1000]
    - [expert_policy_rollouts, 4526.001707, 88807.36693, 1000]
    - [expert_policy_rollouts, 4421.071121, 88044.4705, 1000]
    - [expert_policy_rollouts, 4721.75916, 91247.48495, 1000]
    - [expert_policy_rollouts, 4462.975749, 88044.77195, 1000]
    - [expert_policy_rollouts, 4487.33758, 87798.97922, 1000]
    - [expert_policy_rollouts, 4743.405292, 91373.47069, 1000]
    - [expert_policy_rollouts, 1663.398642, 33901.5663, 415]
    - [expert_policy_rollouts, 4503.060514, 87847.11888, 1000]
    - [expert_policy_rollouts, 4874.589955, 93994.22673, 1000]
    - [expert_policy_rollouts, 4596.771937, 90000.66201, 1000]
    - [expert_policy_rollouts, 4438.499485, 88910.856, 1000]
    - [expert_policy_rollouts, 4386.935092, 86571.00964, 1000]
    - [expert_policy_rollouts, 4715.277705, 91262.19905, 1000]
    - [expert_policy_rollouts, 4710.338422, 91221.73378, 1000]
    - [expert_policy_rollouts, 4475.328624, 87681.72168, 1000]
    - [expert_policy_rollouts, 4564.392425, 89005.47315, 1000]
    - [expert_policy_rollouts, 4239.173107, 83509.48276, 1000]
    - [expert_policy_rollouts, 4559.725431, 89427.24396, 1000]
    - [expert_policy_rollouts, 4430.643557, 87706.68328, 1000]
    - [expert_policy_rollouts, 4546.42194, 88733.29725, 1000]
    - [expert_policy_rollouts, 4338.351627, 86460.18124, 1000]
    - [expert_policy_rollouts, 4547.180916, 89445.55777, 1000]
    - [expert_policy_rollouts, 4686.01603, 91257.55398, 1000]
    - [expert_policy_rollouts, 4269.014017, 84917.88808, 1000]
    - [expert_policy_rollouts, 4401.10552, 87637.31119, 1000]
    - [expert_policy_rollouts, 4451.760018, 87408.37841, 1000]
    - [expert_policy_rollouts, 4457.259455, 87113.83348, 1000]
    - [expert_policy_rollouts, 4158.123039, 83966.84939, 1000]
    - [expert_policy_rollouts, 4537.628368, 88317.27044, 1000]
    - [expert_policy_rollouts, 4385.821469, 86846.98389, 1000]
    - [expert_policy_rollouts, 4428.636578, 87849.4365, 1000]
    - [expert_policy_rollouts, 4426.368508, 87810.43241, 1000]
    - [expert_policy_rollouts, 4567.278251, 89318.24291, 1000]
    - [expert_policy_rollouts, 4564.998239, 88701.34748, 1000]
    - [expert_policy_rollouts, 4654.572562, 90700.49506, 1000]
    - [expert_policy_rollouts, 1063.799356, 21251.14175, 252]
    - [expert_policy_rollouts, 2925.405078, 54493.53685, 1000]
    - [expert_policy_rollouts, 4642.035398, 89252.14952, 1000]
    - [expert_policy_rollouts, 4451.679536, 87694.57189, 1000]
    - [expert_policy_rollouts, 4328.118637, 85958.29082, 1000]
    - [expert_policy_rollouts, 4492.387946, 88091.01751, 1000]
    - [expert_policy_rollouts, 4689.797765, 90834.80073, 1000]
    - [non_expert_demos, 560.291428, 24745.25676, 1000]
    - [non_expert_demos, 851.0480317, 18877.5301, 1000]
    - [non_expert_demos, 295.8808268, 23050.21928, 1000]
    - [non_expert_demos, 841.5335258, 18771.93568, 1000]
    - [non_expert_demos, 851.8970256, 18894.94505, 1000]
    - [non_expert_demos, 852.7809493, 18937.94751, 1000]
    - [non_expert_demos, 451.744037, 23466.69826, 1000]
    - [non_expert_demos, 824.6002671, 19165.59246, 1000]
    - [non_expert_demos, 842.6573053, 18965.536, 1000]
    - [non_expert_demos, 825.3701471, 18948.85955, 1000]
    - [non_expert_demos, 839.8825528, 19103.65615, 1000]
    - [non_expert_demos, 813.6113791, 18853.14219, 1000]
    - [non_expert_demos, 829.7060302, 18891.06156, 1000]
    - [non_expert_demos, 846.6551972, 18843.86469, 1000]
    - [non_expert_demos, 817.6618984, 18853.96756, 1000]
    - [non_expert_demos, 845.9031692, 19066.21481, 1000]
    - [non_expert_demos, 845.2692949, 18665.22414, 1000]
    - [non_expert_demos, 821.2874739, 18837.47191, 1000]
    - [non_expert_demos, 829.1927565, 18775.81809, 1000]
    - [non_expert_demos, 845.245289, 18947.47214, 1000]
    - [learner_rollouts, 984.1045699, 43283.34358, 1000]
    - [learner_rollouts, 1289.750797, 49100.88703, 1000]
    - [learner_rollouts, 1219.490648, 48208.64342, 1000]
    - [learner_rollouts, 496.5308262, 18821.52675, 381]
    - [learner_rollouts, 1256.802387, 48279.64604, 1000]
    - [learner_rollouts, 1268.8805, 47956.85286, 1000]
    - [learner_rollouts, 1321.147323, 48527.68239, 1000]
    - [learner_rollouts, 1256.301787, 48907.11513, 1000]
    - [learner_rollouts, 1295.610433, 48858.87901, 1000]
    - [learner_rollouts, 443.3266933, 19763.10481, 420]
    - [learner_rollouts, 651.6596491, 25210.52713, 526]
    - [learner_rollouts, 385.6844955, 15004.67649, 305]
    - [learner_rollouts, 771.5404434, 26064.49986, 1000]
    - [learner_rollouts, 324.5292952, 12742.81578, 274]
    - [learner_rollouts, 1225.76623, 48204.4495, 1000]
    - [learner_rollouts, 1156.086614, 48190.61903, 1000]
    - [learner_rollouts, 1264.946377, 49606.52255, 1000]
    - [learner_rollouts, 1187.588983, 48239.31216, 1000]
    - [learner_rollouts, 1338.1603, 49808.03248, 1000]
    - [learner_rollouts, 1335.905033, 49358.76828, 1000]
    - [learner_rollouts, 1342.523656, 49132.68349, 1000]
    - [learner_rollouts, 657.9428819, 16251.60543, 1000]
    - [learner_rollouts, 1331.662258, 48815.93455, 1000]
    - [learner_rollouts, 1298.364644, 48738.75283, 1000]
    - [learner_rollouts, 1278.730718, 49163.69785, 1000]
    - [learner_rollouts, 901.5426892, 33686.86327, 678]
    - [learner_rollouts, 1242.770458, 48425.36339, 1000]
    - [learner_rollouts, 1328.793647, 48584.31409, 1000]
    - [learner_rollouts, 1191.643262, 47144.91408, 1000]
    - [learner_rollouts, 1054.587945, 40353.47399, 825]
    - [learner_rollouts, 1137.332494, 46981.54781, 1000]
    - [learner_rollouts, 499.2044841, 20563.88327, 1000]
    - [learner_rollouts, 1347.09251, 49234.05395, 1000]
    - [learner_rollouts, 1406.712557, 49992.71786, 1000]
    - [learner_rollouts, 1400.49208, 49677.92771, 1000]
    - [learner_rollouts, 1252.525895, 48746.15278, 1000]
    - [learner_rollouts, 1227.864168, 47724.05654, 1000]
    - [learner_rollouts, 1145.752943, 47955.88261, 1000]
    - [learner_rollouts, 1332.61938, 49340.61954, 1000]
    - [learner_rollouts, 774.6976895, 29909.25396, 597]
    - [learner_rollouts, 1357.772915, 50306.82086, 1000]
    - [learner_rollouts, 1305.707098, 49828.54926, 1000]
    - [learner_rollouts, 1317.57158, 49056.11697, 1000]
    - [learner_rollouts, 369.0820946, 14901.17069, 311]
    - [learner_rollouts, 603.1236809, 23138.80085, 483]
    - [learner_rollouts, 1299.301493, 49082.4654, 1000]
    - [learner_rollouts, 1416.899979, 49469.16538, 1000]
    - [learner_rollouts, 473.9961312, 13178.15002, 1000]
    - [learner_rollouts, 1038.670726, 45060.92046, 1000]
    - [learner_rollouts, 1269.965876, 48490.13613, 1000]
    - [learner_rollouts, 216.7508654, 9747.032069, 204]
    - [learner_rollouts, 1359.026014, 48793.39738, 1000]
    - [learner_rollouts, 1321.758879, 49046.4089, 1000]
    - [learner_rollouts, 1324.307525, 48974.97646, 1000]
    - [learner_rollouts, 653.4765108, 25507.62868, 515]
    - [learner_rollouts, 1317.167557, 49096.0269, 1000]
    - [learner_rollouts, 656.0011381, 23094.08084, 477]
    - [learner_rollouts, 879.8561018, 30491.72391, 1000]
    - [learner_rollouts, 558.0976368, 20160.64909, 398]
    - [learner_rollouts, 487.041205, 22355.20828, 1000]
    - [learner_rollouts, 1224.157224, 48258.97531, 1000]
    - [learner_rollouts, 1361.286329, 49108.91365, 1000]
    - [learner_rollouts, 517.7293518, 14936.76946, 1000]
    - [learner_rollouts, 1295.258222, 49938.01752, 1000]
    - [learner_rollouts, 1193.640472, 42815.1322, 868]
    - [learner_rollouts, 446.1978382, 17677.39017, 361]
    - [learner_rollouts, 207.0719462, 8488.708998, 174]
    - [learner_rollouts, 1129.575405, 48375.84624, 1000]
    - [learner_rollouts, 405.7850435, 20724.63976, 1000]
    - [learner_rollouts, 1131.007188, 46574.20387, 1000]
    - [learner_rollouts, 1117.150448, 47087.16995, 1000]
    - [learner_rollouts, 1316.169718, 47273.85747, 946]
    - [learner_rollouts, 1254.448619, 48770.71961, 1000]
    - [learner_rollouts, 1283.412285, 48819.05603, 1000]
    - [learner_rollouts, 1295.578318, 49399.39291, 1000]
    - [learner_rollouts, 646.312217, 23367.2097, 1000]
    - [learner_rollouts, 1211.998011, 48752.3875, 1000]
    - [learner_rollouts, 94.58001047, 4279.379125, 94]
    - [learner_rollouts, 688.3872451, 18428.35531, 1000]
    - [learner_rollouts, 1272.668546, 48526.84947, 1000]
wasserstein:
  w1: 1.389688995
  w2: 1.410668726
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 24943
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 40.53526631

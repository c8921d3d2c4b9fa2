# treward evaluate --reward runs/w2_induction_trajectory_seed1/reward.yaml --policy runs/w2_induction_trajectory_seed1/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 164.9*rootx_vel + 4.67*rootz_vel - 2.211*rooty_vel + 50.3*rootx_vel*rootz_vel + 4.607*rootx_vel*rooty_vel + 88.65*rootz_vel*rooty_vel + 457.7*rootx_vel*rootz_vel*rooty_vel - 15.45*foot_left_joint - 147.2*foot_left_joint*rootx_vel + 143.9*rootz - 1.961*thigh_joint_vel + 4.642*foot_left_joint_vel - 3.186*rootz*thigh_joint_vel + 13.52*rootz*foot_left_joint_vel - 14.4*thigh_joint_vel*foot_left_joint_vel - 40.31*rootz*thigh_joint_vel*foot_left_joint_vel + 158.1*foot_left_joint^2 + 140.6*foot_joint^2 + 1081*rootz^2*rooty + 357.9*rootz_vel^2 - 8.387*rootz*leg_joint_vel*foot_left_joint_vel + 4347*rooty*rootx_vel^2 - 7.747*foot_left_joint*foot_left_joint_vel - 77.22*thigh_left_joint*rooty_vel*thigh_joint_vel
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
  policy_file: runs/w2_induction_trajectory_seed1/policy.bin
  pooled:
    episodes: 30
    return_mean: 1006.657205
    return_std: 844.4623957
    mean_x_velocity: 0.3002820587
    mean_length: 602.9333333
  std_of_seed_means: 86.39339799
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1126.454913
        return_std: 858.277339
        mean_x_velocity: 0.4883011147
        mean_length: 624.7
        returns: [1875.039798, -26.03811234, 186.9904413, 370.9222561, 1659.249036, 2070.781307, 150.4144636, 2145.987624, 828.4800502, 2002.722264]
        x_velocities: [0.8783012242, -1.13017083, -0.05249454263, 0.4809307719, 0.6626440456, 1.074209901, -0.2449943892, 1.149515777, 1.059004567, 1.006064624]
        lengths: [1000, 195, 198, 251, 1000, 1000, 200, 1000, 403, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 967.5456264
        return_std: 793.3070175
        mean_x_velocity: 0.304216652
        mean_length: 593
        returns: [1337.626169, 95.7718741, 1659.211099, 2037.716879, 1807.601857, 1805.431384, 148.8897185, 619.5643876, 130.2643382, 33.37855717]
        x_velocities: [0.9224060499, -0.2484948292, 0.662703932, 1.041095811, 0.810979594, 0.8087730277, -0.5773322568, 0.734167569, -0.2730905264, -0.8390418513]
        lengths: [697, 128, 1000, 1000, 1000, 1000, 355, 358, 180, 212]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 925.9710769
        return_std: 866.5926037
        mean_x_velocity: 0.1083284094
        mean_length: 591.1
        returns: [106.4490174, 1571.265452, -23.92796442, 1941.96469, 1825.397641, -11.27752044, 188.1627443, 106.2724595, 2035.280626, 1520.123624]
        x_velocities: [-0.4968129841, 0.5747476898, -1.097105646, 0.9454976571, 0.828687715, -1.055645532, 0.09740311003, -0.4224205891, 1.038588452, 0.6703442206]
        lengths: [213, 1000, 238, 1000, 1000, 191, 172, 185, 1000, 912]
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
return_ratio: 0.2679125122
correlation:
  pearson: 0.9347187946
  pearson_without_learner: 0.971388113
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 161415.2597, 1000]
    - [expert_policy_rollouts, 4048.83688, 161397.7154, 1000]
    - [expert_policy_rollouts, 4053.739877, 162137.1661, 1000]
    - [expert_policy_rollouts, 3987.177222, 160602.0386, 1000]
    - [expert_policy_rollouts, 4065.961421, 161193.5032, 1000]
    - [expert_policy_rollouts, 4028.249693, 161353.2577, 1000]
    - [expert_policy_rollouts, 3982.894051, 160737.9666, 1000]
    - [expert_policy_rollouts, 4002.251265, 160786.1223, 1000]
    - [expert_policy_rollouts, 4014.063106, 160873.2378, 1000]
    - [expert_policy_rollouts, 4052.409166, 161846.0261, 1000]
    - [expert_policy_rollouts, 3962.09528, 160179.1595, 1000]
    - [expert_policy_rollouts, 4063.423989, 162656.6773, 1000]
    - [expert_policy_rollouts, 4010.436724, 161546.0937, 1000]
    - [expert_policy_rollouts, 3930.593707, 159939.6653, 1000]
    - [expert_policy_rollouts, 4070.143932, 161474.8088, 1000]
    - [expert_policy_rollouts, 4016.739864, 159554.7691, 1000]
    - [expert_policy_rollouts, 3961.943453, 159997.7284, 1000]
    - [expert_policy_rollouts, 4006.988812, 161187.0181, 1000]
    - [expert_policy_rollouts, 4045.281598, 162328.4384, 1000]
    - [expert_policy_rollouts, 4100.162949, 162207.6148, 1000]
    - [expert_policy_rollouts, 3956.858125, 160070.9731, 1000]
    - [expert_policy_rollouts, 4035.380463, 161604.2067, 1000]
    - [expert_policy_rollouts, 4046.900368, 161747.2566, 1000]
    - [expert_policy_rollouts, 4051.313586, 161800.0076, 1000]
    - [expert_policy_rollouts, 4014.125316, 161679.1069, 1000]
    - [expert_policy_rollouts, 4092.590881, 162541.0752, 1000]
    - [expert_policy_rollouts, 4025.654182, 161023.2969, 1000]
    - [expert_policy_rollouts, 4041.784137, 161839.3323, 1000]
    - [expert_policy_rollouts, 4029.548184, 162075.4691, 1000]
    - [expert_policy_rollouts, 4052.981994, 161522.3503, 1000]
    - [expert_policy_rollouts, 4033.013824, 162088.2863, 1000]
    - [expert_policy_rollouts, 4046.21099, 161202.4497, 1000]
    - [expert_policy_rollouts, 4001.231432, 160475.2317, 1000]
    - [expert_policy_rollouts, 4016.972984, 161295.707, 1000]
    - [expert_policy_rollouts, 4044.068936, 161434.5614, 1000]
    - [expert_policy_rollouts, 3979.044438, 159751.1152, 1000]
    - [expert_policy_rollouts, 4005.635159, 161294.1534, 1000]
    - [expert_policy_rollouts, 4065.203026, 162135.849, 1000]
    - [expert_policy_rollouts, 3986.72055, 160358.0329, 1000]
    - [expert_policy_rollouts, 4004.530761, 160922.1407, 1000]
    - [expert_policy_rollouts, 3989.665755, 159905.2983, 1000]
    - [expert_policy_rollouts, 4016.834086, 161270.3592, 1000]
    - [expert_policy_rollouts, 4002.071921, 160471.0139, 1000]
    - [expert_policy_rollouts, 4096.994205, 162797.3774, 1000]
    - [expert_policy_rollouts, 4064.99352, 162036.4855, 1000]
    - [expert_policy_rollouts, 4049.110631, 161611.2611, 1000]
    - [expert_policy_rollouts, 4070.198575, 162410.3212, 1000]
    - [expert_policy_rollouts, 3987.933218, 160169.6369, 1000]
    - [expert_policy_rollouts, 3994.965658, 160934.5858, 1000]
    - [expert_policy_rollouts, 4056.674163, 161469.5824, 1000]
    - [non_expert_demos, 1120.359104, 83527.2826, 1000]
    - [non_expert_demos, 278.0873761, 60021.51864, 1000]
    - [non_expert_demos, 943.4826739, 120183.6847, 1000]
    - [non_expert_demos, 1664.709049, 102499.5179, 1000]
    - [non_expert_demos, 904.8202862, 72829.81993, 1000]
    - [non_expert_demos, 703.5976451, 68769.59059, 1000]
    - [non_expert_demos, 57.64397279, 43211.30918, 1000]
    - [non_expert_demos, 1178.809541, 89443.46281, 1000]
    - [non_expert_demos, 983.7467352, 123733.5648, 1000]
    - [non_expert_demos, 159.695959, 58087.88563, 1000]
    - [non_expert_demos, 854.2715026, 79340.2068, 1000]
    - [non_expert_demos, 1263.081185, 117423.7816, 1000]
    - [non_expert_demos, 790.5053699, 73392.15716, 1000]
    - [non_expert_demos, 864.2927702, 67995.10039, 1000]
    - [non_expert_demos, 680.0138701, 65127.25003, 1000]
    - [non_expert_demos, 1306.722745, 96149.24101, 1000]
    - [non_expert_demos, 831.3384096, 116632.8748, 1000]
    - [non_expert_demos, 1011.817843, 76111.15095, 1000]
    - [non_expert_demos, 976.5769086, 73715.12032, 1000]
    - [non_expert_demos, 1313.924461, 128166.738, 1000]
    - [non_expert_demos, 950.5543833, 88675.55647, 1000]
    - [non_expert_demos, 886.2406551, 83799.65622, 1000]
    - [non_expert_demos, 909.4759795, 91683.41588, 1000]
    - [non_expert_demos, 694.931311, 71548.25726, 1000]
    - [non_expert_demos, 1028.806988, 79339.4322, 1000]
    - [non_expert_demos, 1031.115207, 92477.27056, 1000]
    - [non_expert_demos, 875.0306982, 71094.4135, 1000]
    - [non_expert_demos, 887.1259189, 77476.02384, 1000]
    - [non_expert_demos, 1163.803653, 107240.9894, 1000]
    - [non_expert_demos, 883.1051273, 74744.00571, 1000]
    - [non_expert_demos, 804.2867271, 71354.3967, 1000]
    - [non_expert_demos, 522.3901396, 71528.315, 1000]
    - [non_expert_demos, 228.4655711, 63173.51606, 1000]
    - [non_expert_demos, 83.27403145, 59869.93525, 1000]
    - [non_expert_demos, 183.4977151, 57247.23639, 1000]
    - [non_expert_demos, 865.8041401, 73975.40576, 1000]
    - [non_expert_demos, 924.2214697, 69680.79787, 1000]
    - [non_expert_demos, 443.7344638, 69186.51385, 1000]
    - [non_expert_demos, 219.4157856, 60012.70184, 1000]
    - [non_expert_demos, 722.5765014, 70214.19756, 1000]
    - [non_expert_demos, 821.9534999, 107954.7609, 1000]
    - [non_expert_demos, 995.8941649, 71840.94339, 1000]
    - [non_expert_demos, 917.2041509, 77474.95414, 1000]
    - [non_expert_demos, 1038.934101, 77862.32455, 1000]
    - [non_expert_demos, 1173.567872, 78439.2565, 1000]
    - [non_expert_demos, 543.2635738, 68558.37882, 1000]
    - [non_expert_demos, 914.2767352, 77666.66828, 1000]
    - [non_expert_demos, 817.162339, 99615.81493, 1000]
    - [non_expert_demos, 1190.050936, 80482.59355, 1000]
    - [non_expert_demos, 761.1889444, 77524.41998, 1000]
    - [learner_rollouts, 1156.127755, 114993.4664, 1000]
    - [learner_rollouts, 754.9199791, 54987.5833, 430]
    - [learner_rollouts, 95.60074811, 37610.90422, 375]
    - [learner_rollouts, 126.9187513, 21129.40166, 180]
    - [learner_rollouts, -81.9941412, 16405.11136, 188]
    - [learner_rollouts, 1234.463718, 116083.7847, 1000]
    - [learner_rollouts, 16.385425, 22588.67532, 218]
    - [learner_rollouts, 1659.625536, 124267.2794, 1000]
    - [learner_rollouts, 186.6374888, 22322.20234, 178]
    - [learner_rollouts, 231.7594327, 24615.5743, 193]
    - [learner_rollouts, 1936.377251, 131217.251, 1000]
    - [learner_rollouts, 1558.893871, 124971.8014, 1000]
    - [learner_rollouts, 2008.170503, 131379.9773, 1000]
    - [learner_rollouts, 73.26834407, 26932.91543, 253]
    - [learner_rollouts, -73.32697185, 18469.45338, 180]
    - [learner_rollouts, 1990.879989, 132723.4574, 1000]
    - [learner_rollouts, 53.70804937, 18637.40033, 163]
    - [learner_rollouts, 904.3553516, 107411.5413, 1000]
    - [learner_rollouts, 153.565148, 19477.39809, 178]
    - [learner_rollouts, 1601.037282, 122481.8269, 1000]
    - [learner_rollouts, 84.12563302, 16262.21114, 135]
    - [learner_rollouts, 1959.371183, 131987.8072, 1000]
    - [learner_rollouts, 86.89278192, 16392.43005, 133]
    - [learner_rollouts, 1998.848704, 131761.4888, 1000]
    - [learner_rollouts, 0.2593147555, 29322.33732, 316]
    - [learner_rollouts, 1972.151728, 126290.2639, 952]
    - [learner_rollouts, 137.0248276, 25982.37929, 207]
    - [learner_rollouts, 78.12769723, 16102.89613, 132]
    - [learner_rollouts, 1880.296299, 128274.7076, 1000]
    - [learner_rollouts, 2041.448287, 130596.4162, 1000]
    - [learner_rollouts, 103.3341528, 20005.47101, 169]
    - [learner_rollouts, 2120.077662, 132674.1717, 1000]
    - [learner_rollouts, 192.3691074, 31984.08339, 302]
    - [learner_rollouts, 203.644514, 25790.34017, 210]
    - [learner_rollouts, 178.5374638, 23493.69294, 194]
    - [learner_rollouts, 166.8357044, 26864.93107, 286]
    - [learner_rollouts, -58.35541107, 15290.80724, 156]
    - [learner_rollouts, 1235.025662, 113977.9167, 1000]
    - [learner_rollouts, 1046.745404, 91632.908, 756]
    - [learner_rollouts, 2213.284466, 133468.2177, 1000]
    - [learner_rollouts, -41.23132306, 20567.63981, 207]
    - [learner_rollouts, 569.5499092, 41281.19573, 332]
    - [learner_rollouts, 596.9986398, 72081.80074, 640]
    - [learner_rollouts, 526.5956489, 44078.94181, 344]
    - [learner_rollouts, 145.101986, 21562.78174, 182]
    - [learner_rollouts, 1074.40835, 86883.58561, 722]
    - [learner_rollouts, 1745.661087, 127812.4298, 1000]
    - [learner_rollouts, 1758.204357, 125494.3558, 1000]
    - [learner_rollouts, -217.2945061, 29967.11145, 344]
    - [learner_rollouts, 1985.134967, 131598.8356, 1000]
wasserstein:
  w1: 0.7205967459
  w2: 0.8011984663
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 18088
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 17.75289134

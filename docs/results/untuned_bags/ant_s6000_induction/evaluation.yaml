# treward evaluate --reward ant_s6000/reward.yaml --policy ant_s6000/policy.bin --bag bags/ant_s6000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: 13.82*hip_3 + 0.1441*hip_2_vel - 0.325*hip_3_vel - 15.8*hip_3*hip_2_vel - 1.158*hip_3*hip_3_vel + 121.1*hip_2_vel*hip_3_vel + 227.9*hip_3*hip_2_vel*hip_3_vel + 0.4095*torso_qx + 10.29*torso_qz + 92.21*torso_qx*torso_qz - 184.7*torso_qx*hip_2_vel + 0.8032*torso_qz*hip_2_vel + 1042*torso_qx*torso_qz*hip_2_vel + 3.594*hip_2 - 2.962*hip_4 + 156.1*torso_vx - 18.48*hip_2*hip_4 - 2.701*hip_2*torso_vx + 7.259*hip_4*torso_vx - 237.8*hip_2*hip_4*torso_vx + 497.6*torso_z*torso_vx + 488.4*ankle_1*torso_vx - 308.3*torso_qz*torso_vx + 754.1*ankle_1*torso_vx^2 + 283.4*hip_1*torso_vx + 355.3*ankle_4*torso_vx - 387.1*torso_qz*hip_1*torso_vx + 62.87*hip_3*torso_vx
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
  policy_file: ant_s6000/policy.bin
  pooled:
    episodes: 30
    return_mean: 788.7464447
    return_std: 481.5676511
    mean_x_velocity: 1.220618699
    mean_length: 772.2
  std_of_seed_means: 52.67834386
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 744.7255839
        return_std: 444.3723098
        mean_x_velocity: 1.012713295
        mean_length: 841.2
        returns: [276.5373389, 936.6765502, 76.10181897, 1242.125712, 710.9652765, 482.3529939, 480.6421491, 1318.907245, 1441.470502, 481.4762531]
        x_velocities: [0.2180822806, 0.7391123322, 1.68060578, 1.436490378, 0.6769058698, 0.3072403367, 1.565513696, 1.547042339, 1.727953047, 0.2281868952]
        lengths: [1000, 1000, 61, 1000, 1000, 1000, 351, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 758.7075262
        return_std: 583.75574
        mean_x_velocity: 1.247157982
        mean_length: 723.8
        returns: [529.4862747, 122.9724657, 1399.430666, 1449.842451, 1358.986907, 108.923395, 60.24748481, 170.9867166, 1379.650978, 1006.547922]
        x_velocities: [0.3711550387, 1.685052007, 1.686078405, 1.691841892, 1.645738969, 1.26224432, 1.381456783, 0.01553217683, 1.616869654, 1.115610576]
        lengths: [1000, 82, 1000, 1000, 1000, 98, 58, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 862.8062241
        return_std: 386.2119501
        mean_x_velocity: 1.40198482
        mean_length: 751.6
        returns: [567.164055, 1053.066704, 1119.411796, 186.0637035, 523.1810238, 1050.920822, 548.5768076, 1381.608915, 1426.089589, 771.9788241]
        x_velocities: [1.627641266, 1.205840412, 1.308636114, 1.645389242, 1.946288191, 1.912393567, 0.2767732197, 1.57178043, 1.694242704, 0.8308630561]
        lengths: [415, 1000, 1000, 134, 314, 653, 1000, 1000, 1000, 1000]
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
  return_mean: 3976.398505
  return_std: 1040.184739
expert_reference: expert_demos
expert_return: 3976.398505
return_ratio: 0.1983569916
learned_return_gap: 258752.1662
correlation:
  pearson: 0.9841881957
  pearson_without_learner: 0.9968522123
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 396610.3444, 1000]
    - [expert_policy_rollouts, 4618.571769, 402875.7953, 1000]
    - [expert_policy_rollouts, 4713.150117, 419519.0208, 1000]
    - [expert_policy_rollouts, 4584.819919, 390929.8709, 1000]
    - [expert_policy_rollouts, 3115.990905, 272005.5475, 1000]
    - [expert_policy_rollouts, 4323.493769, 378802.7374, 1000]
    - [expert_policy_rollouts, 1426.172141, 121831.169, 344]
    - [expert_policy_rollouts, 4687.118011, 403621.5737, 1000]
    - [expert_policy_rollouts, 4526.001707, 388983.1684, 1000]
    - [expert_policy_rollouts, 4421.071121, 392303.9153, 1000]
    - [expert_policy_rollouts, 4721.75916, 414274.7119, 1000]
    - [expert_policy_rollouts, 4462.975749, 389828.1042, 1000]
    - [expert_policy_rollouts, 4487.33758, 394862.8632, 1000]
    - [expert_policy_rollouts, 4743.405292, 416391.9479, 1000]
    - [expert_policy_rollouts, 1663.398642, 141738.8353, 415]
    - [expert_policy_rollouts, 4503.060514, 383528.6644, 1000]
    - [expert_policy_rollouts, 4874.589955, 424749.4551, 1000]
    - [expert_policy_rollouts, 4596.771937, 407331.5007, 1000]
    - [expert_policy_rollouts, 4438.499485, 396173.0098, 1000]
    - [expert_policy_rollouts, 4386.935092, 385883.6116, 1000]
    - [expert_policy_rollouts, 4715.277705, 409182.6585, 1000]
    - [expert_policy_rollouts, 4710.338422, 411458.7559, 1000]
    - [expert_policy_rollouts, 4475.328624, 391146.8117, 1000]
    - [expert_policy_rollouts, 4564.392425, 396486.0583, 1000]
    - [expert_policy_rollouts, 4239.173107, 366709.1198, 1000]
    - [expert_policy_rollouts, 4559.725431, 400736.2771, 1000]
    - [expert_policy_rollouts, 4430.643557, 385236.9931, 1000]
    - [expert_policy_rollouts, 4546.42194, 394658.6191, 1000]
    - [expert_policy_rollouts, 4338.351627, 381829.7297, 1000]
    - [expert_policy_rollouts, 4547.180916, 403025.7651, 1000]
    - [expert_policy_rollouts, 4686.01603, 406582.1749, 1000]
    - [expert_policy_rollouts, 4269.014017, 380255.9665, 1000]
    - [expert_policy_rollouts, 4401.10552, 378602.0531, 1000]
    - [expert_policy_rollouts, 4451.760018, 389049.7787, 1000]
    - [expert_policy_rollouts, 4457.259455, 389102.6217, 1000]
    - [expert_policy_rollouts, 4158.123039, 366547.6278, 1000]
    - [expert_policy_rollouts, 4537.628368, 401126.0703, 1000]
    - [expert_policy_rollouts, 4385.821469, 396311.8299, 1000]
    - [expert_policy_rollouts, 4428.636578, 391519.806, 1000]
    - [expert_policy_rollouts, 4426.368508, 387509.5635, 1000]
    - [expert_policy_rollouts, 4567.278251, 404691.4918, 1000]
    - [expert_policy_rollouts, 4564.998239, 399673.6032, 1000]
    - [expert_policy_rollouts, 4654.572562, 406133.7567, 1000]
    - [expert_policy_rollouts, 1063.799356, 92877.74963, 252]
    - [expert_policy_rollouts, 2925.405078, 233703.994, 1000]
    - [expert_policy_rollouts, 4642.035398, 407884.2611, 1000]
    - [expert_policy_rollouts, 4451.679536, 388014.6439, 1000]
    - [expert_policy_rollouts, 4328.118637, 374814.7148, 1000]
    - [expert_policy_rollouts, 4492.387946, 395721.135, 1000]
    - [expert_policy_rollouts, 4689.797765, 405678.9027, 1000]
    - [non_expert_demos, 848.2772383, 15193.60468, 1000]
    - [non_expert_demos, 834.1066477, 14817.12183, 1000]
    - [non_expert_demos, 810.60756, 14188.43246, 1000]
    - [non_expert_demos, 306.4117483, 894.0053677, 1000]
    - [non_expert_demos, 846.4240372, 15220.07241, 1000]
    - [non_expert_demos, 846.1889043, 14716.02034, 1000]
    - [non_expert_demos, 832.5486142, 15647.35454, 1000]
    - [non_expert_demos, 852.5941916, 15445.68256, 1000]
    - [non_expert_demos, 858.8671704, 15773.0568, 1000]
    - [non_expert_demos, 828.5566307, 15811.30869, 1000]
    - [non_expert_demos, 830.0126948, 13976.53243, 1000]
    - [non_expert_demos, 839.534811, 15748.12609, 1000]
    - [non_expert_demos, 832.6963853, 14694.34517, 1000]
    - [non_expert_demos, 849.0347916, 15414.63493, 1000]
    - [non_expert_demos, -1.961606832, 22.60201886, 13]
    - [non_expert_demos, 847.4807694, 15124.39344, 1000]
    - [non_expert_demos, 709.7523201, 15872.61795, 1000]
    - [non_expert_demos, 825.5691551, 16205.92274, 1000]
    - [non_expert_demos, 301.8276453, 9747.90039, 1000]
    - [non_expert_demos, 844.8579614, 14835.25048, 1000]
    - [learner_rollouts, 1464.50598, 165572.915, 1000]
    - [learner_rollouts, 83.92987396, 9575.819463, 66]
    - [learner_rollouts, 7.962937923, 34392.36161, 1000]
    - [learner_rollouts, 802.2774186, 72472.29175, 1000]
    - [learner_rollouts, 249.5490647, 28818.13504, 156]
    - [learner_rollouts, 214.7354008, 27146.36248, 146]
    - [learner_rollouts, 511.133204, 41497.94634, 1000]
    - [learner_rollouts, 245.6426302, 25352.10508, 173]
    - [learner_rollouts, 791.4444956, 100994.7063, 1000]
    - [learner_rollouts, 1368.934985, 168182.4448, 815]
    - [learner_rollouts, 1313.233754, 159383.9402, 1000]
    - [learner_rollouts, 292.0784845, 37441.59959, 237]
    - [learner_rollouts, 1076.209859, 128588.5026, 1000]
    - [learner_rollouts, 874.0904388, 67838.52118, 1000]
    - [learner_rollouts, 219.5297257, 33275.70011, 1000]
    - [learner_rollouts, 531.6698582, 38554.91207, 1000]
    - [learner_rollouts, 466.766884, 54198.896, 356]
    - [learner_rollouts, 1396.599105, 169338.1048, 1000]
    - [learner_rollouts, 724.1073434, 74538.04895, 1000]
    - [learner_rollouts, 801.6162531, 95639.62206, 494]
    - [learner_rollouts, 588.2913532, 70472.18807, 1000]
    - [learner_rollouts, 404.6884156, 25645.19334, 1000]
    - [learner_rollouts, 647.8764638, 74352.65199, 410]
    - [learner_rollouts, 449.1962789, 56140.23055, 313]
    - [learner_rollouts, 644.6970739, 60544.85615, 1000]
    - [learner_rollouts, 374.207999, 46294.74132, 285]
    - [learner_rollouts, 345.7851738, 38008.40714, 192]
    - [learner_rollouts, 1359.910031, 166116.2918, 929]
    - [learner_rollouts, 516.4685323, 62194.28279, 389]
    - [learner_rollouts, 941.0108097, 111814.4033, 649]
    - [learner_rollouts, 1488.908014, 177674.4051, 980]
    - [learner_rollouts, 163.8121123, 18011.96114, 136]
    - [learner_rollouts, 1524.21984, 190645.1084, 1000]
    - [learner_rollouts, 775.969253, 86934.03906, 1000]
    - [learner_rollouts, 671.4214558, 62986.99026, 1000]
    - [learner_rollouts, 1472.903456, 175021.488, 1000]
    - [learner_rollouts, 632.8228021, 69802.83537, 1000]
    - [learner_rollouts, 782.1353684, 106774.1291, 1000]
    - [learner_rollouts, 1023.668385, 119761.761, 721]
    - [learner_rollouts, 100.3754646, 10908.11035, 77]
    - [learner_rollouts, 447.9669781, 56240.91491, 274]
    - [learner_rollouts, 1449.577959, 167252.3443, 1000]
    - [learner_rollouts, 705.5241342, 47401.55203, 1000]
    - [learner_rollouts, 414.2690438, 49143.452, 312]
    - [learner_rollouts, 815.5922444, 86898.19967, 1000]
    - [learner_rollouts, 590.1235207, 31707.87843, 1000]
    - [learner_rollouts, 1004.277687, 122842.9917, 703]
    - [learner_rollouts, 973.5323878, 113461.5201, 1000]
    - [learner_rollouts, 1405.509354, 168186.0089, 1000]
    - [learner_rollouts, 1471.706103, 170630.3317, 1000]
    - [learner_rollouts, 227.6184393, 26290.56482, 150]
    - [learner_rollouts, 1013.607163, 114794.1836, 1000]
    - [learner_rollouts, 424.4634968, 83737.75819, 1000]
    - [learner_rollouts, 467.0852897, 50839.57075, 409]
    - [learner_rollouts, 1499.390929, 176826.298, 1000]
    - [learner_rollouts, 359.0828465, 42726.22026, 245]
    - [learner_rollouts, 688.3509767, 72921.61666, 1000]
    - [learner_rollouts, 750.2181715, 90186.48268, 457]
    - [learner_rollouts, 501.14227, 66655.4554, 1000]
    - [learner_rollouts, 908.1226534, 109636.9818, 602]
    - [learner_rollouts, 1262.489314, 146861.9356, 1000]
    - [learner_rollouts, 356.1821809, 25218.49449, 1000]
    - [learner_rollouts, 710.7602185, 84510.54269, 485]
    - [learner_rollouts, 491.8983674, 34068.53044, 1000]
    - [learner_rollouts, 855.5168172, 100818.2469, 636]
    - [learner_rollouts, 943.6050788, 98160.12973, 1000]
    - [learner_rollouts, 86.37924167, 9061.348856, 78]
    - [learner_rollouts, 368.6735006, 48196.25175, 1000]
    - [learner_rollouts, 39.85807946, 7251.080988, 50]
    - [learner_rollouts, 1190.176807, 142118.3972, 866]
    - [learner_rollouts, 7.135475012, 402.2521405, 10]
    - [learner_rollouts, 51.23475432, 5584.434414, 34]
    - [learner_rollouts, 764.2589753, 84397.46867, 1000]
    - [learner_rollouts, 1475.3059, 179921.641, 1000]
    - [learner_rollouts, 1404.170604, 170335.2475, 1000]
    - [learner_rollouts, 683.9726207, 81098.98518, 465]
    - [learner_rollouts, 435.4007093, 48875.2772, 1000]
    - [learner_rollouts, 1162.926057, 137350.3004, 768]
    - [learner_rollouts, 1062.231409, 123407.9744, 681]
    - [learner_rollouts, 62.40999231, 31094.88731, 1000]
wasserstein:
  w1: 1.138538259
  w2: 1.172720842
  states_per_set: 1000
  expert_states_available: 137096
  learner_states_available: 23166
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.21 x the demos' distance per episode (torso_vx+torso_vy 1.11, the demos' 4.48), below 0.80; largest gap ankle_2 5.05 spreads, beyond 2.00: it moves otherwise than the demos; next torso_qw 4.68, ankle_2_vel 3.69; demos against demos 0.09"
  largest_gap: 5.048297528
  largest_gap_state: ankle_2
  mean_gap: 1.304162246
  demos_against_demos_gap: 0.09066541134
  gap_limit: 2
  episode_length: 772.2
  demo_episode_length: 913.9733333
  length_ratio: 0.8448824182
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: torso_vx+torso_vy
  demo_speed: 4.482943832
  speed: 1.107203312
  progress_ratio: 0.2086701611
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [ankle_2, 5.048297528, -0.8698469546, -0.5305228832, 0.06812402665]
    - [torso_qw, 4.676606308, 0.3891972581, 0.9199408522, 0.1134890485]
    - [ankle_2_vel, 3.691804818, -0.02733361585, -0.02019081777, 0.513155083]
    - [torso_qy, 3.091688713, 0.1458441636, -0.04585543602, 0.06556961193]
    - [torso_vx, 2.7339105, 1.109237181, 4.479775708, 1.232863522]
    - [ankle_1, 2.462491603, 1.028295294, 0.593805892, 0.1765159443]
    - [torso_qz, 2.364113171, -0.5047446096, -0.3280770675, 0.1188315962]
    - [torso_qx, 2.113558406, -0.02302562847, -0.006261177813, 0.1123933119]
    - [hip_1, 1.275874528, 0.3131430525, 0.4736295149, 0.1269167733]
    - [ankle_3, 1.264529001, -0.6357868432, -0.5347003024, 0.08050141506]
    - [ankle_4, 0.9986244065, 0.7580234288, 0.6065577165, 0.1518072544]
    - [torso_z, 0.6184478498, 0.5091827857, 0.5683657142, 0.108849199]
    - [hip_2_vel, 0.6059143805, 0.004010676084, 0.01822628453, 5.99380059]
    - [hip_3, 0.5462652747, 0.2018504629, 0.3486143007, 0.2703069138]
    - [hip_4_vel, 0.516317742, -0.01517205523, 0.0471806947, 5.864890167]
    - [torso_vz, 0.4402143015, -0.003768427416, 0.000183938014, 1.08785358]
    - [hip_3_vel, 0.3959935471, 0.0007812276315, -0.006793406098, 2.714431353]
    - [hip_1_vel, 0.3615394714, 0.001760212643, -0.005134557685, 1.492024988]
    - [hip_2, 0.3388366082, -0.1911397907, -0.07096999167, 0.4373941008]
    - [torso_vy, 0.3293743004, -0.03325369058, 0.1685081885, 0.8807472966]
    - [torso_wz, 0.3213494207, -0.03938121699, -0.02722867659, 0.935575975]
    - [hip_4, 0.2284386885, 0.159073955, 0.09648755077, 0.422256131]
    - [ankle_3_vel, 0.2236499623, -0.02582545276, -0.02127740544, 0.5726458679]
    - [torso_wx, 0.1970994476, -0.005364529228, 0.004955519695, 1.166344844]
    - [ankle_4_vel, 0.140959335, 0.02639573503, 0.02948293468, 2.675849039]
    - [torso_wy, 0.1311678598, 0.01284788794, -0.01430778498, 1.27525789]
    - [ankle_1_vel, 0.09531345908, 0.01342137545, 0.03958458511, 2.380270999]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.00 x the demos' distance per episode (torso_vx+torso_vy 0.01, the demos' 4.48), below 0.80; largest gap ankle_3 8.20 spreads, beyond 2.00: it moves otherwise than the demos; next ankle_4 3.90, torso_vx 3.63; demos against demos 0.09"
  largest_gap: 8.202666086
  largest_gap_state: ankle_3
  mean_gap: 1.354643971
  demos_against_demos_gap: 0.09066541134
  gap_limit: 2
  episode_length: 950.65
  demo_episode_length: 913.9733333
  length_ratio: 1.040128815
  min_length_ratio: 0.8
  episodes: 20
  base_travels: true
  travel_state: torso_vx+torso_vy
  demo_speed: 4.482943832
  speed: 0.008417655712
  progress_ratio: 0.001953057318
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [ankle_3, 8.202666086, -1.194967847, -0.5347003024, 0.08050141506]
    - [ankle_4, 3.896646819, 1.19809656, 0.6065577165, 0.1518072544]
    - [torso_vx, 3.627003022, 0.008175989495, 4.479775708, 1.232863522]
    - [ankle_1, 3.329774972, 1.180618063, 0.593805892, 0.1765159443]
    - [torso_qz, 1.654496206, -0.1610308888, -0.3280770675, 0.1188315962]
    - [hip_4, 1.3944443, -0.4809603497, 0.09648755077, 0.422256131]
    - [hip_2, 1.292986037, 0.4848966661, -0.07096999167, 0.4373941008]
    - [torso_qy, 1.246411252, -0.09065038843, -0.04585543602, 0.06556961193]
    - [torso_qw, 1.06599578, 0.8481931388, 0.9199408522, 0.1134890485]
    - [torso_qx, 0.949619889, -0.06514155982, -0.006261177813, 0.1123933119]
    - [hip_1, 0.8299385255, 0.3871843143, 0.4736295149, 0.1269167733]
    - [ankle_2, 0.8170420951, -0.5861038526, -0.5305228832, 0.06812402665]
    - [torso_vz, 0.812905559, -0.004100473432, 0.000183938014, 1.08785358]
    - [torso_vy, 0.7739789549, 0.006582936035, 0.1685081885, 0.8807472966]
    - [torso_z, 0.7502010518, 0.5715922899, 0.5683657142, 0.108849199]
    - [hip_4_vel, 0.7055331829, -0.009784057852, 0.0471806947, 5.864890167]
    - [hip_2_vel, 0.7017521514, 0.008520480379, 0.01822628453, 5.99380059]
    - [torso_wx, 0.6544128193, -0.006921081652, 0.004955519695, 1.166344844]
    - [torso_wy, 0.6485875717, -0.005956902978, -0.01430778498, 1.27525789]
    - [torso_wz, 0.6400547445, 0.001373281138, -0.02722867659, 0.935575975]
    - [hip_3_vel, 0.5351865356, 0.009420612932, -0.006793406098, 2.714431353]
    - [ankle_4_vel, 0.5161828664, 0.01482172605, 0.02948293468, 2.675849039]
    - [hip_3, 0.4431893243, 0.4591028784, 0.3486143007, 0.2703069138]
    - [hip_1_vel, 0.3721651587, 0.008176179663, -0.005134557685, 1.492024988]
    - [ankle_1_vel, 0.3548127448, 0.02141174482, 0.03958458511, 2.380270999]
    - [ankle_3_vel, 0.1842322486, -0.0173691249, -0.02127740544, 0.5726458679]
    - [ankle_2_vel, 0.1751673065, -0.006304523272, -0.02019081777, 0.513155083]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
expert_policy_verdict:
  verdict: does
  summary: does what the demos do (its base covers 0.99 x the demos' distance per episode (torso_vx+torso_vy 4.54, the demos' 4.48); episodes 894 steps, the demos' 914; largest gap ankle_2 0.12 spreads)
  largest_gap: 0.1185373188
  largest_gap_state: ankle_2
  mean_gap: 0.04845090982
  demos_against_demos_gap: 0.09066541134
  gap_limit: 2
  episode_length: 893.8333333
  demo_episode_length: 913.9733333
  length_ratio: 0.9779643462
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: torso_vx+torso_vy
  demo_speed: 4.482943832
  speed: 4.544323722
  progress_ratio: 0.991354508
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [ankle_2, 0.1185373188, -0.5380754275, -0.5305228832, 0.06812402665]
    - [torso_qy, 0.103536029, -0.03939029582, -0.04585543602, 0.06556961193]
    - [torso_qw, 0.09352207008, 0.9099063255, 0.9199408522, 0.1134890485]
    - [ankle_2_vel, 0.08859758578, -0.01499764309, -0.02019081777, 0.513155083]
    - [hip_1, 0.08775497071, 0.4844841531, 0.4736295149, 0.1269167733]
    - [torso_qx, 0.08153830498, -0.01255824621, -0.006261177813, 0.1123933119]
    - [ankle_3, 0.07677522902, -0.5399974948, -0.5347003024, 0.08050141506]
    - [torso_vx, 0.07430015272, 4.540547307, 4.479775708, 1.232863522]
    - [ankle_3_vel, 0.07113388644, -0.01716557418, -0.02127740544, 0.5726458679]
    - [hip_3, 0.05632014032, 0.3637034562, 0.3486143007, 0.2703069138]
    - [ankle_4, 0.05438293906, 0.5983851017, 0.6065577165, 0.1518072544]
    - [torso_qz, 0.05392849298, -0.3292982868, -0.3280770675, 0.1188315962]
    - [hip_3_vel, 0.04056084377, -0.004467640091, -0.006793406098, 2.714431353]
    - [ankle_1_vel, 0.03337483024, 0.03756843349, 0.03958458511, 2.380270999]
    - [torso_wz, 0.03206997934, -0.031111109, -0.02722867659, 0.935575975]
    - [torso_z, 0.03173787242, 0.5650574722, 0.5683657142, 0.108849199]
    - [hip_1_vel, 0.03123424919, -0.003751954042, -0.005134557685, 1.492024988]
    - [hip_2, 0.03093058796, -0.05751637875, -0.07096999167, 0.4373941008]
    - [hip_4, 0.03071275041, 0.08353418397, 0.09648755077, 0.422256131]
    - [ankle_1, 0.03070150548, 0.5977625611, 0.593805892, 0.1765159443]
    - [torso_vy, 0.02050738514, 0.1858335253, 0.1685081885, 0.8807472966]
    - [torso_wy, 0.01349558354, -0.01719138125, -0.01430778498, 1.27525789]
    - [torso_wx, 0.01296199863, 0.005189973966, 0.004955519695, 1.166344844]
    - [hip_4_vel, 0.01177661273, 0.05318104809, 0.0471806947, 5.864890167]
    - [ankle_4_vel, 0.01084667778, 0.02866698424, 0.02948293468, 2.675849039]
    - [hip_2_vel, 0.01051201551, 0.02177415349, 0.01822628453, 5.99380059]
    - [torso_vz, 0.006424553173, -0.0002253703084, 0.000183938014, 1.08785358]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
wall_s: 96.95511611
evaluated_run:
  directory: ant_s6000
  state: done
  completed_iterations: 75

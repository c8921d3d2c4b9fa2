# treward evaluate --reward runs/w2_long_ext_induction_trajectory_seed1/reward.yaml --policy runs/w2_long_ext_induction_trajectory_seed1/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 236.6*rootx_vel + 5.015*rootz_vel - 3.556*rooty_vel + 75.64*rootx_vel*rootz_vel + 6.115*rootx_vel*rooty_vel + 140.1*rootz_vel*rooty_vel + 706.7*rootx_vel*rootz_vel*rooty_vel - 15.52*foot_left_joint - 209.6*foot_left_joint*rootx_vel + 171.6*rootz - 3.019*thigh_joint_vel + 7.656*foot_left_joint_vel - 4.764*rootz*thigh_joint_vel + 22.36*rootz*foot_left_joint_vel - 25.3*thigh_joint_vel*foot_left_joint_vel - 70.8*rootz*thigh_joint_vel*foot_left_joint_vel + 217.1*foot_left_joint^2 + 175.8*foot_joint^2 + 1228*rootz^2*rooty + 525.5*rootz_vel^2 - 13.01*rootz*leg_joint_vel*foot_left_joint_vel + 7538*rooty*rootx_vel^2 - 16.61*foot_left_joint*foot_left_joint_vel - 156.9*thigh_left_joint*rooty_vel*thigh_joint_vel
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
  policy_file: runs/w2_long_ext_induction_trajectory_seed1/policy.bin
  pooled:
    episodes: 30
    return_mean: 1630.092774
    return_std: 810.3236271
    mean_x_velocity: 0.7271471127
    mean_length: 841.0333333
  std_of_seed_means: 96.58527414
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1497.127185
        return_std: 910.7665779
        mean_x_velocity: 0.6365376629
        mean_length: 788.4
        returns: [2155.568291, 1515.628039, -111.1741553, 1839.209192, 376.840254, 2391.100643, 2202.695693, 2162.612504, 217.3431063, 2221.448284]
        x_velocities: [1.158612491, 0.5186811857, -1.402379069, 0.8422334241, 0.6934724504, 1.394207232, 1.205768527, 1.16563949, -0.4354491504, 1.224590047]
        lengths: [1000, 1000, 274, 1000, 223, 1000, 1000, 1000, 387, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1669.498146
        return_std: 795.1417275
        mean_x_velocity: 0.7064109417
        mean_length: 862.6
        returns: [1748.608307, 2293.635556, 2010.989568, 2121.224919, 2227.867251, 2173.441176, 2124.506515, 1749.237441, 267.5601798, -22.08945387]
        x_velocities: [0.7516246231, 1.296729479, 1.014056716, 1.124293866, 1.2309711, 1.176526029, 1.127604586, 0.7522610471, -0.3182637862, -1.091694244]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 394, 232]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1723.652992
        return_std: 692.9219799
        mean_x_velocity: 0.8384927337
        mean_length: 872.1
        returns: [2009.839823, 2121.948476, 2236.194742, 2014.197688, 2181.655998, 2002.326812, 1615.639347, 2181.140656, 880.2721432, -6.685767508]
        x_velocities: [1.012963108, 1.124982316, 1.239291605, 1.017200614, 1.184677216, 1.005328845, 0.6186959693, 1.184224223, 1.017835246, -1.020271807]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 437, 284]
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
return_ratio: 0.4338341273
learned_return_gap: 64130.12611
correlation:
  pearson: 0.9387338875
  pearson_without_learner: 0.9651753877
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 210941.7303, 1000]
    - [expert_policy_rollouts, 4048.83688, 210735.3061, 1000]
    - [expert_policy_rollouts, 4053.739877, 211790.5249, 1000]
    - [expert_policy_rollouts, 3987.177222, 209713.0131, 1000]
    - [expert_policy_rollouts, 4065.961421, 210358.2013, 1000]
    - [expert_policy_rollouts, 4028.249693, 210747.0335, 1000]
    - [expert_policy_rollouts, 3982.894051, 209934.7537, 1000]
    - [expert_policy_rollouts, 4002.251265, 209982.0896, 1000]
    - [expert_policy_rollouts, 4014.063106, 209991.3049, 1000]
    - [expert_policy_rollouts, 4052.409166, 211417.3255, 1000]
    - [expert_policy_rollouts, 3962.09528, 209084.3175, 1000]
    - [expert_policy_rollouts, 4063.423989, 212515.0388, 1000]
    - [expert_policy_rollouts, 4010.436724, 210911.0895, 1000]
    - [expert_policy_rollouts, 3930.593707, 208672.9053, 1000]
    - [expert_policy_rollouts, 4070.143932, 210890.8887, 1000]
    - [expert_policy_rollouts, 4016.739864, 208197.2298, 1000]
    - [expert_policy_rollouts, 3961.943453, 208900.232, 1000]
    - [expert_policy_rollouts, 4006.988812, 210554.3554, 1000]
    - [expert_policy_rollouts, 4045.281598, 212059.1429, 1000]
    - [expert_policy_rollouts, 4100.162949, 211878.1774, 1000]
    - [expert_policy_rollouts, 3956.858125, 208929.8671, 1000]
    - [expert_policy_rollouts, 4035.380463, 211183.5157, 1000]
    - [expert_policy_rollouts, 4046.900368, 211330.0337, 1000]
    - [expert_policy_rollouts, 4051.313586, 211322.2693, 1000]
    - [expert_policy_rollouts, 4014.125316, 211315.9418, 1000]
    - [expert_policy_rollouts, 4092.590881, 212410.8356, 1000]
    - [expert_policy_rollouts, 4025.654182, 210300.6244, 1000]
    - [expert_policy_rollouts, 4041.784137, 211407.6124, 1000]
    - [expert_policy_rollouts, 4029.548184, 211683.323, 1000]
    - [expert_policy_rollouts, 4052.981994, 211031.6243, 1000]
    - [expert_policy_rollouts, 4033.013824, 211892.3693, 1000]
    - [expert_policy_rollouts, 4046.21099, 210624.012, 1000]
    - [expert_policy_rollouts, 4001.231432, 209577.9573, 1000]
    - [expert_policy_rollouts, 4016.972984, 210693.9408, 1000]
    - [expert_policy_rollouts, 4044.068936, 210788.319, 1000]
    - [expert_policy_rollouts, 3979.044438, 208328.9461, 1000]
    - [expert_policy_rollouts, 4005.635159, 210604.1397, 1000]
    - [expert_policy_rollouts, 4065.203026, 211874.0731, 1000]
    - [expert_policy_rollouts, 3986.72055, 209334.7838, 1000]
    - [expert_policy_rollouts, 4004.530761, 210225.6059, 1000]
    - [expert_policy_rollouts, 3989.665755, 208584.4925, 1000]
    - [expert_policy_rollouts, 4016.834086, 210826.1275, 1000]
    - [expert_policy_rollouts, 4002.071921, 209455.0614, 1000]
    - [expert_policy_rollouts, 4096.994205, 212722.1742, 1000]
    - [expert_policy_rollouts, 4064.99352, 211710.1067, 1000]
    - [expert_policy_rollouts, 4049.110631, 211005.4102, 1000]
    - [expert_policy_rollouts, 4070.198575, 212180.5138, 1000]
    - [expert_policy_rollouts, 3987.933218, 208990.0082, 1000]
    - [expert_policy_rollouts, 3994.965658, 210224.2363, 1000]
    - [expert_policy_rollouts, 4056.674163, 210994.8292, 1000]
    - [non_expert_demos, 1120.359104, 108123.7346, 1000]
    - [non_expert_demos, 278.0873761, 76274.00727, 1000]
    - [non_expert_demos, 943.4826739, 158043.2951, 1000]
    - [non_expert_demos, 1664.709049, 136502.2601, 1000]
    - [non_expert_demos, 904.8202862, 95933.2688, 1000]
    - [non_expert_demos, 703.5976451, 89741.06147, 1000]
    - [non_expert_demos, 57.64397279, 53494.77871, 1000]
    - [non_expert_demos, 1178.809541, 113999.1984, 1000]
    - [non_expert_demos, 983.7467352, 168461.4548, 1000]
    - [non_expert_demos, 159.695959, 74217.8575, 1000]
    - [non_expert_demos, 854.2715026, 102624.2987, 1000]
    - [non_expert_demos, 1263.081185, 161304.8916, 1000]
    - [non_expert_demos, 790.5053699, 96152.74762, 1000]
    - [non_expert_demos, 864.2927702, 89667.18397, 1000]
    - [non_expert_demos, 680.0138701, 85668.83826, 1000]
    - [non_expert_demos, 1306.722745, 126387.9251, 1000]
    - [non_expert_demos, 831.3384096, 159785.4737, 1000]
    - [non_expert_demos, 1011.817843, 99018.35378, 1000]
    - [non_expert_demos, 976.5769086, 97021.80428, 1000]
    - [non_expert_demos, 1313.924461, 175116.8081, 1000]
    - [non_expert_demos, 950.5543833, 118477.3765, 1000]
    - [non_expert_demos, 886.2406551, 106626.4949, 1000]
    - [non_expert_demos, 909.4759795, 123194.5865, 1000]
    - [non_expert_demos, 694.931311, 92481.40412, 1000]
    - [non_expert_demos, 1028.806988, 103031.6004, 1000]
    - [non_expert_demos, 1031.115207, 116431.0199, 1000]
    - [non_expert_demos, 875.0306982, 94181.24924, 1000]
    - [non_expert_demos, 887.1259189, 103605.805, 1000]
    - [non_expert_demos, 1163.803653, 149635.408, 1000]
    - [non_expert_demos, 883.1051273, 95986.22804, 1000]
    - [non_expert_demos, 804.2867271, 94105.26031, 1000]
    - [non_expert_demos, 522.3901396, 91519.73223, 1000]
    - [non_expert_demos, 228.4655711, 79742.69789, 1000]
    - [non_expert_demos, 83.27403145, 75506.28828, 1000]
    - [non_expert_demos, 183.4977151, 72691.81308, 1000]
    - [non_expert_demos, 865.8041401, 98182.43393, 1000]
    - [non_expert_demos, 924.2214697, 93035.09026, 1000]
    - [non_expert_demos, 443.7344638, 87084.24907, 1000]
    - [non_expert_demos, 219.4157856, 76324.39136, 1000]
    - [non_expert_demos, 722.5765014, 92095.15459, 1000]
    - [non_expert_demos, 821.9534999, 140696.5889, 1000]
    - [non_expert_demos, 995.8941649, 94258.11707, 1000]
    - [non_expert_demos, 917.2041509, 102178.429, 1000]
    - [non_expert_demos, 1038.934101, 100061.8534, 1000]
    - [non_expert_demos, 1173.567872, 103840.2668, 1000]
    - [non_expert_demos, 543.2635738, 88926.42275, 1000]
    - [non_expert_demos, 914.2767352, 101455.2623, 1000]
    - [non_expert_demos, 817.162339, 131901.6971, 1000]
    - [non_expert_demos, 1190.050936, 104992.6652, 1000]
    - [non_expert_demos, 761.1889444, 98880.55247, 1000]
    - [learner_rollouts, 2325.498204, 166965.6406, 1000]
    - [learner_rollouts, 1838.823175, 161066.7534, 1000]
    - [learner_rollouts, 2216.41903, 166724.5737, 1000]
    - [learner_rollouts, 1793.428705, 161321.0072, 1000]
    - [learner_rollouts, 2303.177952, 170441.6629, 1000]
    - [learner_rollouts, 1978.979772, 165412.4533, 1000]
    - [learner_rollouts, 218.7573248, 26812.75656, 188]
    - [learner_rollouts, 2014.585547, 163229.071, 1000]
    - [learner_rollouts, 2511.641205, 177199.0643, 1000]
    - [learner_rollouts, 1940.351895, 164527.7615, 1000]
    - [learner_rollouts, 2280.699075, 171188.9809, 1000]
    - [learner_rollouts, 1916.238599, 160864.7675, 1000]
    - [learner_rollouts, 2208.481985, 170728.1747, 1000]
    - [learner_rollouts, 1942.979062, 162073.1552, 1000]
    - [learner_rollouts, 2212.860302, 169083.793, 1000]
    - [learner_rollouts, 2108.654372, 162951.5071, 1000]
    - [learner_rollouts, 1907.642898, 158016.4654, 1000]
    - [learner_rollouts, 2234.968603, 169852.8715, 1000]
    - [learner_rollouts, 2272.5822, 172997.4375, 1000]
    - [learner_rollouts, 2185.736161, 169729.7343, 1000]
    - [learner_rollouts, 2047.759849, 166334.4797, 1000]
    - [learner_rollouts, 2143.199598, 166872.2333, 1000]
    - [learner_rollouts, 2196.576029, 168478.2479, 1000]
    - [learner_rollouts, 2200.089767, 168821.7898, 1000]
    - [learner_rollouts, 2244.142446, 170051.2124, 1000]
    - [learner_rollouts, -108.2072657, 18429.00755, 169]
    - [learner_rollouts, 1874.4314, 162564.5633, 1000]
    - [learner_rollouts, 80.64244958, 32088.79654, 269]
    - [learner_rollouts, 2320.731766, 174787.4597, 1000]
    - [learner_rollouts, 999.2535301, 106931.9443, 694]
    - [learner_rollouts, 1736.507252, 156047.8274, 1000]
    - [learner_rollouts, 1985.346177, 162750.7578, 1000]
    - [learner_rollouts, 1972.363909, 163639.9531, 1000]
    - [learner_rollouts, 2397.803655, 174073.0478, 1000]
    - [learner_rollouts, 2210.872411, 168581.3581, 1000]
    - [learner_rollouts, 2086.786393, 165924.6737, 1000]
    - [learner_rollouts, 2215.093588, 167760.3417, 1000]
    - [learner_rollouts, 2257.994006, 170920.5143, 1000]
    - [learner_rollouts, 2197.233054, 170173.7125, 1000]
    - [learner_rollouts, 1391.345808, 144869.7989, 1000]
    - [learner_rollouts, 2041.313561, 164267.4398, 1000]
    - [learner_rollouts, 2155.758583, 168225.9055, 1000]
    - [learner_rollouts, 1797.837531, 159064.6831, 1000]
    - [learner_rollouts, 1473.961156, 149973.2426, 1000]
    - [learner_rollouts, 2194.009165, 167009.9712, 1000]
    - [learner_rollouts, -62.07944942, 23300.99404, 207]
    - [learner_rollouts, 2053.144352, 159810.9835, 1000]
    - [learner_rollouts, 1982.248946, 162260.6798, 1000]
    - [learner_rollouts, 2031.319995, 166288.5743, 1000]
    - [learner_rollouts, 2377.53243, 169443.7084, 1000]
wasserstein:
  w1: 0.7743823297
  w2: 0.8704706226
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 25231
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 21.76112236

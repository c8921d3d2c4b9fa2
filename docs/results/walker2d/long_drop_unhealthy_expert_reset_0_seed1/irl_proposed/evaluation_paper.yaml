# treward evaluate --reward runs/w2_long_drop_unhealthy_expert_reset_0_seed1/reward.yaml --policy runs/w2_long_drop_unhealthy_expert_reset_0_seed1/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 203*rootz + 294.9*rootx_vel + 5.17*foot_left_joint_vel + 566*rootz*rootx_vel + 13.87*rootz*foot_left_joint_vel + 48.79*rootx_vel*foot_left_joint_vel + 111.4*rootz*rootx_vel*foot_left_joint_vel + 781.5*rootx_vel^2 + 186.1*rootx_vel^2*foot_left_joint_vel - 18.7*foot_left_joint - 1.717*foot_joint_vel + 3.903*leg_left_joint_vel - 24.49*foot_left_joint*foot_joint_vel - 38.77*foot_left_joint*leg_left_joint_vel + 43.92*foot_joint_vel*leg_left_joint_vel - 22.84*foot_left_joint*foot_joint_vel*leg_left_joint_vel
reward_parameters: 16
config:
  protocol: paper
  episodes: 5
  seeds: 1
  seed_base: 3000000
  correlation_trajectories: 150
  wasserstein_states: 1000
  wasserstein_seed: 0
  max_episode_steps: 1000
  terminate_when_unhealthy: false
  actions: stochastic
learner:
  policy_file: runs/w2_long_drop_unhealthy_expert_reset_0_seed1/policy.bin
  pooled:
    episodes: 5
    return_mean: 1628.544692
    return_std: 121.4095695
    mean_x_velocity: 0.6967658594
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 1628.544692
        return_std: 121.4095695
        mean_x_velocity: 0.6967658594
        mean_length: 1000
        returns: [1403.44304, 1676.063823, 1756.259385, 1613.365309, 1693.591904]
        x_velocities: [0.6326754053, 0.6791230313, 0.8593594458, 0.6162053907, 0.6964660239]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/walker2d_expert.bin
  pooled:
    episodes: 5
    return_mean: 3922.563306
    return_std: 128.7411629
    mean_x_velocity: 2.934419496
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 3922.563306
        return_std: 128.7411629
        mean_x_velocity: 2.934419496
        mean_length: 1000
        returns: [3967.516169, 3977.583326, 3974.111679, 4025.25, 3668.355358]
        x_velocities: [2.970523203, 2.980584019, 2.977105562, 3.02824487, 2.715639827]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 139
  return_mean: 3963.528701
  return_std: 80.82757376
expert_reference: expert_demos
expert_return: 3963.528701
return_ratio: 0.4108825279
learned_return_gap: 129023.0033
correlation:
  pearson: 0.9930757215
  pearson_without_learner: 0.9966706546
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 264432.3492, 1000]
    - [expert_policy_rollouts, 4050.522506, 268941.4561, 1000]
    - [expert_policy_rollouts, 4010.569142, 267252.6838, 1000]
    - [expert_policy_rollouts, 4047.351904, 269035.2592, 1000]
    - [expert_policy_rollouts, 328.8863782, 45522.43009, 1000]
    - [expert_policy_rollouts, 3809.318722, 257942.4981, 1000]
    - [expert_policy_rollouts, 3953.900277, 263794.8453, 1000]
    - [expert_policy_rollouts, 4059.816216, 270790.4677, 1000]
    - [expert_policy_rollouts, 3920.216514, 260516.9488, 1000]
    - [expert_policy_rollouts, -2.757472406, 32272.33299, 1000]
    - [expert_policy_rollouts, 4013.680264, 268382.3134, 1000]
    - [expert_policy_rollouts, 3974.038183, 263719.7901, 1000]
    - [expert_policy_rollouts, 4011.498884, 267812.6296, 1000]
    - [expert_policy_rollouts, 3944.35213, 262909.6347, 1000]
    - [expert_policy_rollouts, 3895.089067, 255945.9836, 1000]
    - [expert_policy_rollouts, 3852.025176, 256728.0094, 1000]
    - [expert_policy_rollouts, 3985.930231, 265867.063, 1000]
    - [expert_policy_rollouts, 3933.24386, 261036.001, 1000]
    - [expert_policy_rollouts, 3948.465411, 262543.6382, 1000]
    - [expert_policy_rollouts, 122.7382898, 32577.84618, 1000]
    - [expert_policy_rollouts, 3961.050537, 264205.5249, 1000]
    - [expert_policy_rollouts, 3967.605994, 264934.1264, 1000]
    - [expert_policy_rollouts, 4025.30083, 267693.1879, 1000]
    - [expert_policy_rollouts, 4038.710449, 268756.9461, 1000]
    - [expert_policy_rollouts, 3841.864613, 257844.8223, 1000]
    - [expert_policy_rollouts, 3983.674712, 265762.436, 1000]
    - [expert_policy_rollouts, 3308.229192, 221892.2963, 1000]
    - [expert_policy_rollouts, 219.944023, 40311.54581, 1000]
    - [expert_policy_rollouts, 3982.719011, 265420.0206, 1000]
    - [expert_policy_rollouts, 3763.879409, 253874.8485, 1000]
    - [expert_policy_rollouts, 3990.146662, 265206.7547, 1000]
    - [expert_policy_rollouts, 90.78321268, 33394.1616, 1000]
    - [expert_policy_rollouts, 3975.686563, 264255.5628, 1000]
    - [expert_policy_rollouts, 3939.644988, 262609.733, 1000]
    - [expert_policy_rollouts, 4021.606339, 267861.5344, 1000]
    - [expert_policy_rollouts, 3863.536949, 259897.0603, 1000]
    - [expert_policy_rollouts, 3887.758608, 260613.234, 1000]
    - [expert_policy_rollouts, 4052.26412, 269091.7972, 1000]
    - [expert_policy_rollouts, 3946.702148, 263552.7062, 1000]
    - [expert_policy_rollouts, 4035.719208, 269527.5215, 1000]
    - [expert_policy_rollouts, 4089.728085, 271842.0675, 1000]
    - [expert_policy_rollouts, 4035.218804, 268489.3636, 1000]
    - [expert_policy_rollouts, 4031.727799, 268868.9909, 1000]
    - [expert_policy_rollouts, 4036.115469, 268439.015, 1000]
    - [expert_policy_rollouts, 3646.560069, 242507.4425, 1000]
    - [expert_policy_rollouts, 3977.885922, 265031.2384, 1000]
    - [expert_policy_rollouts, 4031.24677, 267738.3121, 1000]
    - [expert_policy_rollouts, 3952.984449, 264079.6418, 1000]
    - [expert_policy_rollouts, 4007.579286, 267372.2414, 1000]
    - [expert_policy_rollouts, 3952.079269, 262948.3371, 1000]
    - [non_expert_demos, 1120.359104, 79146.29179, 1000]
    - [non_expert_demos, 278.0873761, 48673.06866, 1000]
    - [non_expert_demos, 943.4826739, 83364.7728, 1000]
    - [non_expert_demos, 1664.709049, 110240.6726, 1000]
    - [non_expert_demos, 904.8202862, 60337.76732, 1000]
    - [non_expert_demos, 703.5976451, 54831.52732, 1000]
    - [non_expert_demos, 57.64397279, 27840.92637, 1000]
    - [non_expert_demos, 1178.809541, 87406.47766, 1000]
    - [non_expert_demos, 983.7467352, 83434.07567, 1000]
    - [non_expert_demos, 159.695959, 42320.1051, 1000]
    - [non_expert_demos, 854.2715026, 67891.02476, 1000]
    - [non_expert_demos, 1263.081185, 89241.84857, 1000]
    - [non_expert_demos, 790.5053699, 59943.54563, 1000]
    - [non_expert_demos, 864.2927702, 54828.28853, 1000]
    - [non_expert_demos, 680.0138701, 51121.49818, 1000]
    - [non_expert_demos, 1306.722745, 92702.20663, 1000]
    - [non_expert_demos, 831.3384096, 73468.57212, 1000]
    - [non_expert_demos, 1011.817843, 69607.14717, 1000]
    - [non_expert_demos, 976.5769086, 61580.3835, 1000]
    - [non_expert_demos, 1313.924461, 98564.4389, 1000]
    - [non_expert_demos, 950.5543833, 74959.47141, 1000]
    - [non_expert_demos, 886.2406551, 80356.57918, 1000]
    - [non_expert_demos, 909.4759795, 71563.23885, 1000]
    - [non_expert_demos, 694.931311, 55914.68537, 1000]
    - [non_expert_demos, 1028.806988, 67743.21522, 1000]
    - [non_expert_demos, 1031.115207, 92264.18313, 1000]
    - [non_expert_demos, 875.0306982, 55347.24434, 1000]
    - [non_expert_demos, 887.1259189, 61353.98439, 1000]
    - [non_expert_demos, 1163.803653, 78201.68618, 1000]
    - [non_expert_demos, 883.1051273, 66590.58876, 1000]
    - [non_expert_demos, 804.2867271, 56411.77677, 1000]
    - [non_expert_demos, 522.3901396, 57622.69149, 1000]
    - [non_expert_demos, 228.4655711, 49630.66116, 1000]
    - [non_expert_demos, 83.27403145, 45271.55061, 1000]
    - [non_expert_demos, 183.4977151, 44539.18109, 1000]
    - [non_expert_demos, 865.8041401, 59234.59745, 1000]
    - [non_expert_demos, 924.2214697, 57506.9927, 1000]
    - [non_expert_demos, 443.7344638, 59113.5637, 1000]
    - [non_expert_demos, 219.4157856, 46216.21492, 1000]
    - [non_expert_demos, 722.5765014, 54118.63488, 1000]
    - [non_expert_demos, 821.9534999, 79165.34558, 1000]
    - [non_expert_demos, 995.8941649, 65998.19562, 1000]
    - [non_expert_demos, 917.2041509, 64616.76605, 1000]
    - [non_expert_demos, 1038.934101, 72654.17149, 1000]
    - [non_expert_demos, 1173.567872, 71826.88193, 1000]
    - [non_expert_demos, 543.2635738, 51146.47704, 1000]
    - [non_expert_demos, 914.2767352, 67741.12689, 1000]
    - [non_expert_demos, 817.162339, 73490.28636, 1000]
    - [non_expert_demos, 1190.050936, 76780.53725, 1000]
    - [non_expert_demos, 761.1889444, 69733.47971, 1000]
    - [learner_rollouts, 540.998171, 67573.47119, 1000]
    - [learner_rollouts, 1701.777931, 138321.0235, 1000]
    - [learner_rollouts, 1643.272026, 134431.8212, 1000]
    - [learner_rollouts, 1743.966283, 143099.0484, 1000]
    - [learner_rollouts, 1542.090038, 131146.5627, 1000]
    - [learner_rollouts, 1730.86135, 139424.9543, 1000]
    - [learner_rollouts, 1621.166372, 133446.1891, 1000]
    - [learner_rollouts, 1806.839248, 142344.407, 1000]
    - [learner_rollouts, 1759.534475, 138653.6424, 1000]
    - [learner_rollouts, 666.492348, 73647.09531, 1000]
    - [learner_rollouts, 1824.322682, 141890.688, 1000]
    - [learner_rollouts, 1699.199955, 139253.1873, 1000]
    - [learner_rollouts, 1383.935698, 115022.7659, 1000]
    - [learner_rollouts, 1640.680566, 135271.6001, 1000]
    - [learner_rollouts, 1762.732725, 141390.7264, 1000]
    - [learner_rollouts, 1783.787585, 144114.813, 1000]
    - [learner_rollouts, 1598.289934, 135423.7773, 1000]
    - [learner_rollouts, 1682.038521, 135955.767, 1000]
    - [learner_rollouts, 1582.674673, 127212.5935, 1000]
    - [learner_rollouts, 1665.209036, 137477.5225, 1000]
    - [learner_rollouts, 1635.008813, 133396.9453, 1000]
    - [learner_rollouts, 1753.698349, 141002.3701, 1000]
    - [learner_rollouts, 1628.000716, 134458.4102, 1000]
    - [learner_rollouts, 1538.56109, 132295.6598, 1000]
    - [learner_rollouts, 1539.524795, 129214.6969, 1000]
    - [learner_rollouts, 1725.814353, 138139.7593, 1000]
    - [learner_rollouts, 1589.83548, 129292.0627, 1000]
    - [learner_rollouts, 1740.850589, 138145.9082, 1000]
    - [learner_rollouts, 561.3426508, 66275.39958, 1000]
    - [learner_rollouts, 1697.738236, 137410.2832, 1000]
    - [learner_rollouts, 1758.156471, 140391.2017, 1000]
    - [learner_rollouts, 1628.672029, 136513.3703, 1000]
    - [learner_rollouts, 1483.611508, 123368.5415, 1000]
    - [learner_rollouts, 1744.769128, 142289.5525, 1000]
    - [learner_rollouts, 1670.085617, 138546.2232, 1000]
    - [learner_rollouts, 1809.974745, 143213.6392, 1000]
    - [learner_rollouts, 1613.161927, 131116.1083, 1000]
    - [learner_rollouts, 1806.317395, 143525.4624, 1000]
    - [learner_rollouts, 1697.709806, 137037.7972, 1000]
    - [learner_rollouts, 1601.716316, 133209.9768, 1000]
    - [learner_rollouts, 551.50436, 55054.5618, 1000]
    - [learner_rollouts, 1655.244051, 137145.2305, 1000]
    - [learner_rollouts, 1632.74467, 134113.4577, 1000]
    - [learner_rollouts, 1761.563469, 144090.8126, 1000]
    - [learner_rollouts, 1208.424775, 112834.1345, 1000]
    - [learner_rollouts, 1734.812296, 140073.718, 1000]
    - [learner_rollouts, 1671.689241, 136313.0528, 1000]
    - [learner_rollouts, 1837.463864, 144103.7045, 1000]
    - [learner_rollouts, 1682.919166, 136553.7188, 1000]
    - [learner_rollouts, 1520.242252, 127645.3382, 1000]
wasserstein:
  w1: 0.7253901032
  w2: 0.7935199944
  states_per_set: 1000
  expert_states_available: 139000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 10.70294501

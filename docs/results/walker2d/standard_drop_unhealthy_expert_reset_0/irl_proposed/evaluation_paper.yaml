# treward evaluate --reward runs/w2_standard_drop_unhealthy_expert_reset_0/reward.yaml --policy runs/w2_standard_drop_unhealthy_expert_reset_0/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 156.9*rootz + 172.1*rootx_vel + 5.416*foot_left_joint_vel + 331.2*rootz*rootx_vel + 15.26*rootz*foot_left_joint_vel + 34.12*rootx_vel*foot_left_joint_vel + 77.53*rootz*rootx_vel*foot_left_joint_vel + 481.2*rootx_vel^2 + 121*rootx_vel^2*foot_left_joint_vel - 15.71*foot_left_joint - 1.777*foot_joint_vel + 1.266*leg_left_joint_vel - 16.79*foot_left_joint*foot_joint_vel - 32.22*foot_left_joint*leg_left_joint_vel + 42.18*foot_joint_vel*leg_left_joint_vel - 36.11*foot_left_joint*foot_joint_vel*leg_left_joint_vel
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
  policy_file: runs/w2_standard_drop_unhealthy_expert_reset_0/policy.bin
  pooled:
    episodes: 5
    return_mean: 1570.182154
    return_std: 369.3273422
    mean_x_velocity: 0.670802781
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 1570.182154
        return_std: 369.3273422
        mean_x_velocity: 0.670802781
        mean_length: 1000
        returns: [866.4930523, 1600.366002, 1653.072183, 1817.322964, 1913.656571]
        x_velocities: [0.1032599969, 0.6033548284, 0.91027622, 0.8204275378, 0.9166953221]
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
return_ratio: 0.3961576345
learned_return_gap: 85711.53068
correlation:
  pearson: 0.9904697774
  pearson_without_learner: 0.9954226325
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 178397.8557, 1000]
    - [expert_policy_rollouts, 4050.522506, 181020.5542, 1000]
    - [expert_policy_rollouts, 4010.569142, 180250.2838, 1000]
    - [expert_policy_rollouts, 4047.351904, 181228.5366, 1000]
    - [expert_policy_rollouts, 328.8863782, 32184.54779, 1000]
    - [expert_policy_rollouts, 3809.318722, 174922.1603, 1000]
    - [expert_policy_rollouts, 3953.900277, 178092.7222, 1000]
    - [expert_policy_rollouts, 4059.816216, 182511.3315, 1000]
    - [expert_policy_rollouts, 3920.216514, 175912.1833, 1000]
    - [expert_policy_rollouts, -2.757472406, 24524.21979, 1000]
    - [expert_policy_rollouts, 4013.680264, 181100.5556, 1000]
    - [expert_policy_rollouts, 3974.038183, 177843.5624, 1000]
    - [expert_policy_rollouts, 4011.498884, 180664.9871, 1000]
    - [expert_policy_rollouts, 3944.35213, 177585.2432, 1000]
    - [expert_policy_rollouts, 3895.089067, 172528.2418, 1000]
    - [expert_policy_rollouts, 3852.025176, 173847.944, 1000]
    - [expert_policy_rollouts, 3985.930231, 179402.6096, 1000]
    - [expert_policy_rollouts, 3933.24386, 176118.7443, 1000]
    - [expert_policy_rollouts, 3948.465411, 177123.6805, 1000]
    - [expert_policy_rollouts, 122.7382898, 24891.04405, 1000]
    - [expert_policy_rollouts, 3961.050537, 178426.143, 1000]
    - [expert_policy_rollouts, 3967.605994, 179040.5535, 1000]
    - [expert_policy_rollouts, 4025.30083, 180506.6178, 1000]
    - [expert_policy_rollouts, 4038.710449, 181289.0574, 1000]
    - [expert_policy_rollouts, 3841.864613, 174524.6556, 1000]
    - [expert_policy_rollouts, 3983.674712, 179433.4307, 1000]
    - [expert_policy_rollouts, 3308.229192, 150236.6366, 1000]
    - [expert_policy_rollouts, 219.944023, 30737.23595, 1000]
    - [expert_policy_rollouts, 3982.719011, 179086.2621, 1000]
    - [expert_policy_rollouts, 3763.879409, 172290.3673, 1000]
    - [expert_policy_rollouts, 3990.146662, 179000.3611, 1000]
    - [expert_policy_rollouts, 90.78321268, 25731.5457, 1000]
    - [expert_policy_rollouts, 3975.686563, 178418.5595, 1000]
    - [expert_policy_rollouts, 3939.644988, 177546.7872, 1000]
    - [expert_policy_rollouts, 4021.606339, 180506.0805, 1000]
    - [expert_policy_rollouts, 3863.536949, 175852.6479, 1000]
    - [expert_policy_rollouts, 3887.758608, 176424.9869, 1000]
    - [expert_policy_rollouts, 4052.26412, 181310.2883, 1000]
    - [expert_policy_rollouts, 3946.702148, 178089.5157, 1000]
    - [expert_policy_rollouts, 4035.719208, 181709.8874, 1000]
    - [expert_policy_rollouts, 4089.728085, 183063.5779, 1000]
    - [expert_policy_rollouts, 4035.218804, 181040.9863, 1000]
    - [expert_policy_rollouts, 4031.727799, 181310.2906, 1000]
    - [expert_policy_rollouts, 4036.115469, 180898.3102, 1000]
    - [expert_policy_rollouts, 3646.560069, 164526.5764, 1000]
    - [expert_policy_rollouts, 3977.885922, 178970.919, 1000]
    - [expert_policy_rollouts, 4031.24677, 180433.4316, 1000]
    - [expert_policy_rollouts, 3952.984449, 178417.7816, 1000]
    - [expert_policy_rollouts, 4007.579286, 180359.1705, 1000]
    - [expert_policy_rollouts, 3952.079269, 177588.3083, 1000]
    - [non_expert_demos, 1120.359104, 56551.54364, 1000]
    - [non_expert_demos, 278.0873761, 37592.91434, 1000]
    - [non_expert_demos, 943.4826739, 58508.61927, 1000]
    - [non_expert_demos, 1664.709049, 75316.52637, 1000]
    - [non_expert_demos, 904.8202862, 41938.76757, 1000]
    - [non_expert_demos, 703.5976451, 38907.85911, 1000]
    - [non_expert_demos, 57.64397279, 22789.16667, 1000]
    - [non_expert_demos, 1178.809541, 64214.11432, 1000]
    - [non_expert_demos, 983.7467352, 57681.494, 1000]
    - [non_expert_demos, 159.695959, 32854.81184, 1000]
    - [non_expert_demos, 854.2715026, 49646.86729, 1000]
    - [non_expert_demos, 1263.081185, 61725.21405, 1000]
    - [non_expert_demos, 790.5053699, 42472.45851, 1000]
    - [non_expert_demos, 864.2927702, 37849.4575, 1000]
    - [non_expert_demos, 680.0138701, 36101.84684, 1000]
    - [non_expert_demos, 1306.722745, 65728.27787, 1000]
    - [non_expert_demos, 831.3384096, 51387.85989, 1000]
    - [non_expert_demos, 1011.817843, 48698.99081, 1000]
    - [non_expert_demos, 976.5769086, 42710.70541, 1000]
    - [non_expert_demos, 1313.924461, 68315.65632, 1000]
    - [non_expert_demos, 950.5543833, 51849.03004, 1000]
    - [non_expert_demos, 886.2406551, 59443.33544, 1000]
    - [non_expert_demos, 909.4759795, 51091.4922, 1000]
    - [non_expert_demos, 694.931311, 40980.91951, 1000]
    - [non_expert_demos, 1028.806988, 47980.38083, 1000]
    - [non_expert_demos, 1031.115207, 69584.71719, 1000]
    - [non_expert_demos, 875.0306982, 38207.39224, 1000]
    - [non_expert_demos, 887.1259189, 42287.65453, 1000]
    - [non_expert_demos, 1163.803653, 52952.4109, 1000]
    - [non_expert_demos, 883.1051273, 48194.71452, 1000]
    - [non_expert_demos, 804.2867271, 39044.06085, 1000]
    - [non_expert_demos, 522.3901396, 43899.37095, 1000]
    - [non_expert_demos, 228.4655711, 39229.51329, 1000]
    - [non_expert_demos, 83.27403145, 36299.07697, 1000]
    - [non_expert_demos, 183.4977151, 34488.42133, 1000]
    - [non_expert_demos, 865.8041401, 40996.20696, 1000]
    - [non_expert_demos, 924.2214697, 39472.28525, 1000]
    - [non_expert_demos, 443.7344638, 45936.84372, 1000]
    - [non_expert_demos, 219.4157856, 35739.36609, 1000]
    - [non_expert_demos, 722.5765014, 37953.60593, 1000]
    - [non_expert_demos, 821.9534999, 56669.30873, 1000]
    - [non_expert_demos, 995.8941649, 45445.08647, 1000]
    - [non_expert_demos, 917.2041509, 44854.77664, 1000]
    - [non_expert_demos, 1038.934101, 51954.2528, 1000]
    - [non_expert_demos, 1173.567872, 49199.46235, 1000]
    - [non_expert_demos, 543.2635738, 37153.59018, 1000]
    - [non_expert_demos, 914.2767352, 47388.30718, 1000]
    - [non_expert_demos, 817.162339, 51478.66633, 1000]
    - [non_expert_demos, 1190.050936, 53477.08493, 1000]
    - [non_expert_demos, 761.1889444, 51809.07493, 1000]
    - [learner_rollouts, 1606.900614, 83948.01781, 1000]
    - [learner_rollouts, 801.4251543, 58991.95609, 1000]
    - [learner_rollouts, 1976.602799, 98387.25801, 1000]
    - [learner_rollouts, 1113.944276, 70747.44103, 1000]
    - [learner_rollouts, 509.7714541, 44869.74501, 1000]
    - [learner_rollouts, -193.7033008, 20332.73493, 1000]
    - [learner_rollouts, 1994.64947, 106283.5933, 1000]
    - [learner_rollouts, 1482.295992, 91289.19881, 1000]
    - [learner_rollouts, 1438.491064, 89370.40598, 1000]
    - [learner_rollouts, 2329.893986, 113054.3442, 1000]
    - [learner_rollouts, 1938.859436, 104135.8487, 1000]
    - [learner_rollouts, 781.5689334, 54724.1885, 1000]
    - [learner_rollouts, 833.4014392, 62196.31168, 1000]
    - [learner_rollouts, 381.0602089, 33788.52541, 1000]
    - [learner_rollouts, 1502.553463, 91567.37867, 1000]
    - [learner_rollouts, 2025.44867, 107716.0736, 1000]
    - [learner_rollouts, 1654.644893, 90038.4483, 1000]
    - [learner_rollouts, 2085.106417, 110010.4722, 1000]
    - [learner_rollouts, 1833.516215, 96812.64956, 1000]
    - [learner_rollouts, 1947.265493, 105091.0068, 1000]
    - [learner_rollouts, 786.0508359, 54729.92467, 1000]
    - [learner_rollouts, 1170.838599, 74501.59735, 1000]
    - [learner_rollouts, 1620.753207, 96194.42915, 1000]
    - [learner_rollouts, 1352.417955, 78380.77622, 1000]
    - [learner_rollouts, 657.184115, 47748.26091, 1000]
    - [learner_rollouts, 1509.788793, 84318.98895, 1000]
    - [learner_rollouts, 2541.919345, 119757.2811, 1000]
    - [learner_rollouts, 1362.07874, 95573.96691, 1000]
    - [learner_rollouts, 1632.936834, 97499.98014, 1000]
    - [learner_rollouts, 1264.793271, 83636.71623, 1000]
    - [learner_rollouts, 1802.918642, 98797.80118, 1000]
    - [learner_rollouts, 1778.154388, 95693.68808, 1000]
    - [learner_rollouts, 1853.83032, 97317.04793, 1000]
    - [learner_rollouts, 864.1332138, 85302.58335, 1000]
    - [learner_rollouts, 1842.526328, 103595.9599, 1000]
    - [learner_rollouts, 1096.617772, 72482.19305, 1000]
    - [learner_rollouts, 1219.372868, 75141.06203, 1000]
    - [learner_rollouts, 1775.945907, 100498.411, 1000]
    - [learner_rollouts, 557.1092848, 39327.02124, 1000]
    - [learner_rollouts, 2119.303184, 112240.5998, 1000]
    - [learner_rollouts, 766.8824939, 56621.65186, 1000]
    - [learner_rollouts, 645.5247527, 51633.64795, 1000]
    - [learner_rollouts, 1794.337237, 97063.619, 1000]
    - [learner_rollouts, 1651.032648, 99287.9314, 1000]
    - [learner_rollouts, 1801.367449, 100723.227, 1000]
    - [learner_rollouts, 2228.189752, 113709.0934, 1000]
    - [learner_rollouts, 1566.214635, 94392.67398, 1000]
    - [learner_rollouts, 2289.206264, 114056.0034, 1000]
    - [learner_rollouts, 1854.403394, 105453.8709, 1000]
    - [learner_rollouts, 908.2385487, 67573.72585, 1000]
wasserstein:
  w1: 0.8180066264
  w2: 0.8780519259
  states_per_set: 1000
  expert_states_available: 139000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 11.23456457

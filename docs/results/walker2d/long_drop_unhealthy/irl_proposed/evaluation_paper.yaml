# treward evaluate --reward runs/w2_long_drop_unhealthy_seed0/reward.yaml --policy runs/w2_long_drop_unhealthy_seed0/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 234.3*rootz + 236.9*rootx_vel + 6*foot_left_joint_vel + 453.5*rootz*rootx_vel + 16.39*rootz*foot_left_joint_vel + 44.21*rootx_vel*foot_left_joint_vel + 99.23*rootz*rootx_vel*foot_left_joint_vel + 641.8*rootx_vel^2 + 176.2*rootx_vel^2*foot_left_joint_vel - 32.95*foot_left_joint - 2.607*foot_joint_vel + 2.758*leg_left_joint_vel - 20.61*foot_left_joint*foot_joint_vel - 39.59*foot_left_joint*leg_left_joint_vel + 50.34*foot_joint_vel*leg_left_joint_vel - 63.03*foot_left_joint*foot_joint_vel*leg_left_joint_vel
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
  policy_file: runs/w2_long_drop_unhealthy_seed0/policy.bin
  pooled:
    episodes: 5
    return_mean: 2920.268541
    return_std: 1190.294047
    mean_x_velocity: 2.058406264
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 2920.268541
        return_std: 1190.294047
        mean_x_velocity: 2.058406264
        mean_length: 1000
        returns: [3125.189192, 3684.889315, 573.4408614, 3583.384004, 3634.439331]
        x_velocities: [2.128161834, 2.68769535, 0.2524239893, 2.586251756, 2.63749839]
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
return_ratio: 0.7367850117
learned_return_gap: 51377.30166
correlation:
  pearson: 0.9947679284
  pearson_without_learner: 0.9951554242
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 254545.4427, 1000]
    - [expert_policy_rollouts, 4050.522506, 257950.3668, 1000]
    - [expert_policy_rollouts, 4010.569142, 257215.0982, 1000]
    - [expert_policy_rollouts, 4047.351904, 258400.9669, 1000]
    - [expert_policy_rollouts, 328.8863782, 46348.13692, 1000]
    - [expert_policy_rollouts, 3809.318722, 250021.3441, 1000]
    - [expert_policy_rollouts, 3953.900277, 254290.1511, 1000]
    - [expert_policy_rollouts, 4059.816216, 260164.183, 1000]
    - [expert_policy_rollouts, 3920.216514, 250840.5177, 1000]
    - [expert_policy_rollouts, -2.757472406, 36645.20244, 1000]
    - [expert_policy_rollouts, 4013.680264, 258428.2872, 1000]
    - [expert_policy_rollouts, 3974.038183, 253473.1446, 1000]
    - [expert_policy_rollouts, 4011.498884, 257748.9737, 1000]
    - [expert_policy_rollouts, 3944.35213, 253320.8992, 1000]
    - [expert_policy_rollouts, 3895.089067, 245979.7162, 1000]
    - [expert_policy_rollouts, 3852.025176, 248090.6707, 1000]
    - [expert_policy_rollouts, 3985.930231, 255958.2977, 1000]
    - [expert_policy_rollouts, 3933.24386, 250831.0743, 1000]
    - [expert_policy_rollouts, 3948.465411, 252711.6401, 1000]
    - [expert_policy_rollouts, 122.7382898, 38986.20378, 1000]
    - [expert_policy_rollouts, 3961.050537, 254766.0039, 1000]
    - [expert_policy_rollouts, 3967.605994, 255434.3392, 1000]
    - [expert_policy_rollouts, 4025.30083, 257490.3305, 1000]
    - [expert_policy_rollouts, 4038.710449, 258312.5204, 1000]
    - [expert_policy_rollouts, 3841.864613, 249376.688, 1000]
    - [expert_policy_rollouts, 3983.674712, 256138.6249, 1000]
    - [expert_policy_rollouts, 3308.229192, 214649.1072, 1000]
    - [expert_policy_rollouts, 219.944023, 47728.56388, 1000]
    - [expert_policy_rollouts, 3982.719011, 255444.2127, 1000]
    - [expert_policy_rollouts, 3763.879409, 246121.9705, 1000]
    - [expert_policy_rollouts, 3990.146662, 255216.2085, 1000]
    - [expert_policy_rollouts, 90.78321268, 40875.79363, 1000]
    - [expert_policy_rollouts, 3975.686563, 254628.7198, 1000]
    - [expert_policy_rollouts, 3939.644988, 253319.805, 1000]
    - [expert_policy_rollouts, 4021.606339, 257501.1886, 1000]
    - [expert_policy_rollouts, 3863.536949, 250996.9072, 1000]
    - [expert_policy_rollouts, 3887.758608, 251807.2383, 1000]
    - [expert_policy_rollouts, 4052.26412, 258429.0995, 1000]
    - [expert_policy_rollouts, 3946.702148, 254101.5171, 1000]
    - [expert_policy_rollouts, 4035.719208, 259141.2627, 1000]
    - [expert_policy_rollouts, 4089.728085, 260799.1876, 1000]
    - [expert_policy_rollouts, 4035.218804, 258171.0008, 1000]
    - [expert_policy_rollouts, 4031.727799, 258438.292, 1000]
    - [expert_policy_rollouts, 4036.115469, 257975.5653, 1000]
    - [expert_policy_rollouts, 3646.560069, 235229.9369, 1000]
    - [expert_policy_rollouts, 3977.885922, 255215.1644, 1000]
    - [expert_policy_rollouts, 4031.24677, 257126.4929, 1000]
    - [expert_policy_rollouts, 3952.984449, 254771.391, 1000]
    - [expert_policy_rollouts, 4007.579286, 257140.7504, 1000]
    - [expert_policy_rollouts, 3952.079269, 253435.5911, 1000]
    - [non_expert_demos, 1120.359104, 81244.90393, 1000]
    - [non_expert_demos, 278.0873761, 53304.93037, 1000]
    - [non_expert_demos, 943.4826739, 85233.20436, 1000]
    - [non_expert_demos, 1664.709049, 107432.1171, 1000]
    - [non_expert_demos, 904.8202862, 59573.95303, 1000]
    - [non_expert_demos, 703.5976451, 55588.89349, 1000]
    - [non_expert_demos, 57.64397279, 33697.12731, 1000]
    - [non_expert_demos, 1178.809541, 92900.65262, 1000]
    - [non_expert_demos, 983.7467352, 83361.80436, 1000]
    - [non_expert_demos, 159.695959, 46447.50013, 1000]
    - [non_expert_demos, 854.2715026, 72024.52, 1000]
    - [non_expert_demos, 1263.081185, 90072.52007, 1000]
    - [non_expert_demos, 790.5053699, 60647.64079, 1000]
    - [non_expert_demos, 864.2927702, 53979.30308, 1000]
    - [non_expert_demos, 680.0138701, 51865.37542, 1000]
    - [non_expert_demos, 1306.722745, 94299.82712, 1000]
    - [non_expert_demos, 831.3384096, 75212.78811, 1000]
    - [non_expert_demos, 1011.817843, 70074.88314, 1000]
    - [non_expert_demos, 976.5769086, 61029.96995, 1000]
    - [non_expert_demos, 1313.924461, 99112.75579, 1000]
    - [non_expert_demos, 950.5543833, 74553.15981, 1000]
    - [non_expert_demos, 886.2406551, 86435.86834, 1000]
    - [non_expert_demos, 909.4759795, 73579.80801, 1000]
    - [non_expert_demos, 694.931311, 59349.73398, 1000]
    - [non_expert_demos, 1028.806988, 69023.32406, 1000]
    - [non_expert_demos, 1031.115207, 101193.6835, 1000]
    - [non_expert_demos, 875.0306982, 54737.3315, 1000]
    - [non_expert_demos, 887.1259189, 60403.46691, 1000]
    - [non_expert_demos, 1163.803653, 76315.61937, 1000]
    - [non_expert_demos, 883.1051273, 69266.35636, 1000]
    - [non_expert_demos, 804.2867271, 56078.37442, 1000]
    - [non_expert_demos, 522.3901396, 63808.18651, 1000]
    - [non_expert_demos, 228.4655711, 56050.23978, 1000]
    - [non_expert_demos, 83.27403145, 51997.27444, 1000]
    - [non_expert_demos, 183.4977151, 48705.26456, 1000]
    - [non_expert_demos, 865.8041401, 58737.69477, 1000]
    - [non_expert_demos, 924.2214697, 56091.17083, 1000]
    - [non_expert_demos, 443.7344638, 65984.23242, 1000]
    - [non_expert_demos, 219.4157856, 50753.20984, 1000]
    - [non_expert_demos, 722.5765014, 54491.09512, 1000]
    - [non_expert_demos, 821.9534999, 82342.42328, 1000]
    - [non_expert_demos, 995.8941649, 64637.33341, 1000]
    - [non_expert_demos, 917.2041509, 63932.58981, 1000]
    - [non_expert_demos, 1038.934101, 74412.19366, 1000]
    - [non_expert_demos, 1173.567872, 70219.9888, 1000]
    - [non_expert_demos, 543.2635738, 53416.23717, 1000]
    - [non_expert_demos, 914.2767352, 67990.71015, 1000]
    - [non_expert_demos, 817.162339, 74500.51406, 1000]
    - [non_expert_demos, 1190.050936, 76566.05303, 1000]
    - [non_expert_demos, 761.1889444, 74870.66629, 1000]
    - [learner_rollouts, 3522.309883, 225358.4463, 1000]
    - [learner_rollouts, 3467.201785, 221815.869, 1000]
    - [learner_rollouts, 3819.423782, 251180.5102, 1000]
    - [learner_rollouts, 3677.725401, 241279.7885, 1000]
    - [learner_rollouts, 1612.174704, 135665.8991, 1000]
    - [learner_rollouts, 807.6308919, 107563.7573, 1000]
    - [learner_rollouts, 3937.920939, 252284.4111, 1000]
    - [learner_rollouts, 3619.798817, 237014.7829, 1000]
    - [learner_rollouts, 3680.385261, 245098.084, 1000]
    - [learner_rollouts, 3380.84796, 227257.5902, 1000]
    - [learner_rollouts, 3864.174112, 251086.079, 1000]
    - [learner_rollouts, 2877.676662, 192459.1049, 1000]
    - [learner_rollouts, 3577.507768, 231280.5861, 1000]
    - [learner_rollouts, 3582.611893, 233364.4139, 1000]
    - [learner_rollouts, 3564.592599, 236217.8404, 1000]
    - [learner_rollouts, 3555.302644, 226383.4586, 1000]
    - [learner_rollouts, 3818.165585, 244634.6925, 1000]
    - [learner_rollouts, 1404.84553, 122903.1322, 1000]
    - [learner_rollouts, 2688.814933, 198003.3638, 1000]
    - [learner_rollouts, 3558.576594, 232018.1848, 1000]
    - [learner_rollouts, 3883.021214, 251670.0282, 1000]
    - [learner_rollouts, 3659.582492, 238514.9461, 1000]
    - [learner_rollouts, 4010.243474, 254732.1844, 1000]
    - [learner_rollouts, 3672.12642, 235727.7829, 1000]
    - [learner_rollouts, 3616.591451, 231476.9274, 1000]
    - [learner_rollouts, 3749.946857, 239386.439, 1000]
    - [learner_rollouts, 2881.1272, 198194.548, 1000]
    - [learner_rollouts, 3155.013863, 209410.0964, 1000]
    - [learner_rollouts, 3788.74439, 244254.5656, 1000]
    - [learner_rollouts, 3535.006782, 231889.2894, 1000]
    - [learner_rollouts, 4006.231755, 254719.2909, 1000]
    - [learner_rollouts, 3384.763341, 219653.7924, 1000]
    - [learner_rollouts, 3747.314705, 240980.4893, 1000]
    - [learner_rollouts, 3539.913888, 235466.4497, 1000]
    - [learner_rollouts, 3232.653305, 221508.8778, 1000]
    - [learner_rollouts, 3176.82829, 210216.5814, 1000]
    - [learner_rollouts, 3370.108728, 226614.1918, 1000]
    - [learner_rollouts, 3865.415285, 243669.9566, 1000]
    - [learner_rollouts, 3607.977446, 234432.6292, 1000]
    - [learner_rollouts, 3963.054991, 251343.6349, 1000]
    - [learner_rollouts, 3569.956295, 236812.323, 1000]
    - [learner_rollouts, 3547.905093, 233811.0313, 1000]
    - [learner_rollouts, 3756.189396, 241925.1161, 1000]
    - [learner_rollouts, 3745.788294, 241874.8622, 1000]
    - [learner_rollouts, 3492.259475, 232356.8772, 1000]
    - [learner_rollouts, 3224.096979, 217904.5142, 1000]
    - [learner_rollouts, 3667.181323, 241282.8731, 1000]
    - [learner_rollouts, 3988.413553, 256173.1824, 1000]
    - [learner_rollouts, 3479.031446, 232101.1223, 1000]
    - [learner_rollouts, 3499.222359, 235147.5119, 1000]
wasserstein:
  w1: 0.6800397441
  w2: 0.746264343
  states_per_set: 1000
  expert_states_available: 139000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 10.8090793

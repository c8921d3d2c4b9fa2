# treward evaluate --reward runs/w2_induction_trajectory_seed2/reward.yaml --policy runs/w2_induction_trajectory_seed2/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 154.6*rootx_vel + 3.785*rootz_vel - 1.538*rooty_vel + 35.64*rootx_vel*rootz_vel - 6.357*rootx_vel*rooty_vel + 68.44*rootz_vel*rooty_vel + 427.5*rootx_vel*rootz_vel*rooty_vel - 12.02*foot_left_joint - 131.3*foot_left_joint*rootx_vel + 108.9*rootz - 1.318*thigh_joint_vel + 4.318*foot_left_joint_vel - 1.533*rootz*thigh_joint_vel + 12.35*rootz*foot_left_joint_vel - 11.82*thigh_joint_vel*foot_left_joint_vel - 31.71*rootz*thigh_joint_vel*foot_left_joint_vel + 121.1*foot_left_joint^2 + 97.46*foot_joint^2 + 9.663*rootz*foot_joint*foot_left_joint_vel + 1129*rootz^2*rooty - 89.55*thigh_left_joint*rooty_vel*thigh_joint_vel + 9.195*leg_joint_vel*foot_joint_vel*leg_left_joint_vel + 9.843*rootz*thigh_joint_vel*foot_joint_vel + 4.726*thigh_joint_vel*foot_joint_vel
reward_parameters: 24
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
  policy_file: runs/w2_induction_trajectory_seed2/policy.bin
  pooled:
    episodes: 5
    return_mean: 1732.978823
    return_std: 1327.120424
    mean_x_velocity: 0.8718158087
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 1732.978823
        return_std: 1327.120424
        mean_x_velocity: 0.8718158087
        mean_length: 1000
        returns: [-569.8471157, 3088.591392, 2997.133427, 1667.345756, 1481.670656]
        x_velocities: [-0.8892877064, 2.092027628, 2.000547759, 0.6707427142, 0.4850486498]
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
  episodes: 150
  return_mean: 3757.410198
  return_std: 795.5161356
expert_reference: expert_demos
expert_return: 3757.410198
return_ratio: 0.4612162983
learned_return_gap: 34399.01122
correlation:
  pearson: 0.9766930918
  pearson_without_learner: 0.9862020852
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 125246.4207, 1000]
    - [expert_policy_rollouts, 4050.522506, 125946.4943, 1000]
    - [expert_policy_rollouts, 4010.569142, 126630.2948, 1000]
    - [expert_policy_rollouts, 4047.351904, 126155.6198, 1000]
    - [expert_policy_rollouts, 328.8863782, 42054.13163, 1000]
    - [expert_policy_rollouts, 3809.318722, 124275.9202, 1000]
    - [expert_policy_rollouts, 3953.900277, 124913.3436, 1000]
    - [expert_policy_rollouts, 4059.816216, 126634.7074, 1000]
    - [expert_policy_rollouts, 3920.216514, 124113.6379, 1000]
    - [expert_policy_rollouts, -2.757472406, 39157.83209, 1000]
    - [expert_policy_rollouts, 4013.680264, 126730.7556, 1000]
    - [expert_policy_rollouts, 3974.038183, 125073.0308, 1000]
    - [expert_policy_rollouts, 4011.498884, 125839.8218, 1000]
    - [expert_policy_rollouts, 3944.35213, 125069.4236, 1000]
    - [expert_policy_rollouts, 3895.089067, 121532.2431, 1000]
    - [expert_policy_rollouts, 3852.025176, 124267.8465, 1000]
    - [expert_policy_rollouts, 3985.930231, 126109.9919, 1000]
    - [expert_policy_rollouts, 3933.24386, 122642.0527, 1000]
    - [expert_policy_rollouts, 3948.465411, 124310.3608, 1000]
    - [expert_policy_rollouts, 122.7382898, 40393.81748, 1000]
    - [expert_policy_rollouts, 3961.050537, 126137.3276, 1000]
    - [expert_policy_rollouts, 3967.605994, 126018.2587, 1000]
    - [expert_policy_rollouts, 4025.30083, 126568.1222, 1000]
    - [expert_policy_rollouts, 4038.710449, 126881.6477, 1000]
    - [expert_policy_rollouts, 3841.864613, 124023.7047, 1000]
    - [expert_policy_rollouts, 3983.674712, 126224.6352, 1000]
    - [expert_policy_rollouts, 3308.229192, 109269.5964, 1000]
    - [expert_policy_rollouts, 219.944023, 44630.75319, 1000]
    - [expert_policy_rollouts, 3982.719011, 125733.0187, 1000]
    - [expert_policy_rollouts, 3763.879409, 122849.6437, 1000]
    - [expert_policy_rollouts, 3990.146662, 125708.0792, 1000]
    - [expert_policy_rollouts, 90.78321268, 41771.72084, 1000]
    - [expert_policy_rollouts, 3975.686563, 125228.096, 1000]
    - [expert_policy_rollouts, 3939.644988, 125352.1883, 1000]
    - [expert_policy_rollouts, 4021.606339, 126082.973, 1000]
    - [expert_policy_rollouts, 3863.536949, 124202.9533, 1000]
    - [expert_policy_rollouts, 3887.758608, 124480.1076, 1000]
    - [expert_policy_rollouts, 4052.26412, 126592.444, 1000]
    - [expert_policy_rollouts, 3946.702148, 125948.4622, 1000]
    - [expert_policy_rollouts, 4035.719208, 126830.8333, 1000]
    - [expert_policy_rollouts, 4089.728085, 127333.3178, 1000]
    - [expert_policy_rollouts, 4035.218804, 126178.7626, 1000]
    - [expert_policy_rollouts, 4031.727799, 126244.8698, 1000]
    - [expert_policy_rollouts, 4036.115469, 126410.0821, 1000]
    - [expert_policy_rollouts, 3646.560069, 118340.7452, 1000]
    - [expert_policy_rollouts, 3977.885922, 125991.4968, 1000]
    - [expert_policy_rollouts, 4031.24677, 126365.9271, 1000]
    - [expert_policy_rollouts, 3952.984449, 125996.0835, 1000]
    - [expert_policy_rollouts, 4007.579286, 126624.2094, 1000]
    - [expert_policy_rollouts, 3952.079269, 125026.6448, 1000]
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
    - [learner_rollouts, 3368.449752, 112222.9481, 1000]
    - [learner_rollouts, 2463.939587, 102325.6995, 1000]
    - [learner_rollouts, 2638.678417, 105005.0569, 1000]
    - [learner_rollouts, 2292.349879, 99499.97264, 1000]
    - [learner_rollouts, 2736.64418, 106412.9372, 1000]
    - [learner_rollouts, 2402.349037, 103138.7605, 1000]
    - [learner_rollouts, 2005.631282, 85343.66218, 1000]
    - [learner_rollouts, 3151.640766, 109122.41, 1000]
    - [learner_rollouts, 2653.884515, 103125.8154, 1000]
    - [learner_rollouts, 1967.913983, 94014.684, 1000]
    - [learner_rollouts, 2832.366499, 104135.8202, 1000]
    - [learner_rollouts, 2496.128364, 102159.0946, 1000]
    - [learner_rollouts, 3081.984877, 109819.0941, 1000]
    - [learner_rollouts, 2670.311404, 103700.8256, 1000]
    - [learner_rollouts, 2264.614446, 99256.87185, 1000]
    - [learner_rollouts, 3211.470994, 110844.4738, 1000]
    - [learner_rollouts, 2519.868656, 103684.1119, 1000]
    - [learner_rollouts, 2564.976152, 102581.637, 1000]
    - [learner_rollouts, 1176.124968, 62139.84206, 1000]
    - [learner_rollouts, 2221.425128, 98278.43203, 1000]
    - [learner_rollouts, 2510.546646, 100836.4012, 1000]
    - [learner_rollouts, -281.6733651, 34288.50886, 1000]
    - [learner_rollouts, 2569.509409, 101383.6083, 1000]
    - [learner_rollouts, 2388.70956, 102594.0812, 1000]
    - [learner_rollouts, 2850.975555, 105827.1659, 1000]
    - [learner_rollouts, -438.2779018, 32502.53731, 1000]
    - [learner_rollouts, 2293.164847, 102142.8369, 1000]
    - [learner_rollouts, 1459.949161, 90950.22121, 1000]
    - [learner_rollouts, 2166.947916, 96415.88492, 1000]
    - [learner_rollouts, 897.2731598, 60931.97795, 1000]
    - [learner_rollouts, 3297.397332, 112017.4492, 1000]
    - [learner_rollouts, 2885.578437, 105089.8715, 1000]
    - [learner_rollouts, 2381.298128, 99782.29905, 1000]
    - [learner_rollouts, 417.74273, 74049.51489, 1000]
    - [learner_rollouts, 3106.940302, 108511.8994, 1000]
    - [learner_rollouts, 3024.710755, 110522.572, 1000]
    - [learner_rollouts, 434.3747145, 46051.86119, 1000]
    - [learner_rollouts, 3338.549907, 114387.8714, 1000]
    - [learner_rollouts, 2570.441208, 104263.3464, 1000]
    - [learner_rollouts, 2744.326636, 105817.2223, 1000]
    - [learner_rollouts, 2954.34804, 110046.3092, 1000]
    - [learner_rollouts, 3090.212672, 109492.2684, 1000]
    - [learner_rollouts, 2489.03298, 103010.1524, 1000]
    - [learner_rollouts, 2425.50407, 101716.7062, 1000]
    - [learner_rollouts, 2148.413684, 98005.84889, 1000]
    - [learner_rollouts, 2661.212902, 104338.8491, 1000]
    - [learner_rollouts, 1524.239927, 91547.72592, 1000]
    - [learner_rollouts, 2559.183812, 103958.0212, 1000]
    - [learner_rollouts, 1674.819333, 92757.17302, 1000]
    - [learner_rollouts, -164.8449831, 33621.00003, 1000]
wasserstein:
  w1: 0.7489151298
  w2: 0.8334971905
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 10.7034758

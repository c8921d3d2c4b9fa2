# treward evaluate --reward runs/w2_induction_trajectory_seed1/reward.yaml --policy runs/w2_induction_trajectory_seed1/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 164.9*rootx_vel + 4.67*rootz_vel - 2.211*rooty_vel + 50.3*rootx_vel*rootz_vel + 4.607*rootx_vel*rooty_vel + 88.65*rootz_vel*rooty_vel + 457.7*rootx_vel*rootz_vel*rooty_vel - 15.45*foot_left_joint - 147.2*foot_left_joint*rootx_vel + 143.9*rootz - 1.961*thigh_joint_vel + 4.642*foot_left_joint_vel - 3.186*rootz*thigh_joint_vel + 13.52*rootz*foot_left_joint_vel - 14.4*thigh_joint_vel*foot_left_joint_vel - 40.31*rootz*thigh_joint_vel*foot_left_joint_vel + 158.1*foot_left_joint^2 + 140.6*foot_joint^2 + 1081*rootz^2*rooty + 357.9*rootz_vel^2 - 8.387*rootz*leg_joint_vel*foot_left_joint_vel + 4347*rooty*rootx_vel^2 - 7.747*foot_left_joint*foot_left_joint_vel - 77.22*thigh_left_joint*rooty_vel*thigh_joint_vel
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
  policy_file: runs/w2_induction_trajectory_seed1/policy.bin
  pooled:
    episodes: 5
    return_mean: 825.4189397
    return_std: 823.5305529
    mean_x_velocity: 0.2104413748
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 825.4189397
        return_std: 823.5305529
        mean_x_velocity: 0.2104413748
        mean_length: 1000
        returns: [1872.429735, 1784.393683, 97.35981598, 67.01820548, 305.8932591]
        x_velocities: [0.8758547057, 0.7879014188, -0.3861304787, -0.2248831813, -0.0005355902969]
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
return_ratio: 0.2196776227
correlation:
  pearson: 0.9465465694
  pearson_without_learner: 0.971140771
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 159560.7967, 1000]
    - [expert_policy_rollouts, 4050.522506, 160133.8473, 1000]
    - [expert_policy_rollouts, 4010.569142, 161148.4835, 1000]
    - [expert_policy_rollouts, 4047.351904, 160504.9259, 1000]
    - [expert_policy_rollouts, 328.8863782, 62720.66516, 1000]
    - [expert_policy_rollouts, 3809.318722, 158539.5564, 1000]
    - [expert_policy_rollouts, 3953.900277, 159076.5213, 1000]
    - [expert_policy_rollouts, 4059.816216, 160978.6314, 1000]
    - [expert_policy_rollouts, 3920.216514, 158149.4349, 1000]
    - [expert_policy_rollouts, -2.757472406, 57115.93405, 1000]
    - [expert_policy_rollouts, 4013.680264, 161204.6594, 1000]
    - [expert_policy_rollouts, 3974.038183, 159308.1494, 1000]
    - [expert_policy_rollouts, 4011.498884, 159974.1673, 1000]
    - [expert_policy_rollouts, 3944.35213, 159224.8806, 1000]
    - [expert_policy_rollouts, 3895.089067, 155542.9449, 1000]
    - [expert_policy_rollouts, 3852.025176, 158895.2622, 1000]
    - [expert_policy_rollouts, 3985.930231, 160687.5135, 1000]
    - [expert_policy_rollouts, 3933.24386, 156902.9754, 1000]
    - [expert_policy_rollouts, 3948.465411, 158222.549, 1000]
    - [expert_policy_rollouts, 122.7382898, 55023.88046, 1000]
    - [expert_policy_rollouts, 3961.050537, 160609.7309, 1000]
    - [expert_policy_rollouts, 3967.605994, 160391.3809, 1000]
    - [expert_policy_rollouts, 4025.30083, 161124.4897, 1000]
    - [expert_policy_rollouts, 4038.710449, 161650.3721, 1000]
    - [expert_policy_rollouts, 3841.864613, 158111.8827, 1000]
    - [expert_policy_rollouts, 3983.674712, 160661.183, 1000]
    - [expert_policy_rollouts, 3308.229192, 140701.2652, 1000]
    - [expert_policy_rollouts, 219.944023, 60608.8259, 1000]
    - [expert_policy_rollouts, 3982.719011, 160210.3722, 1000]
    - [expert_policy_rollouts, 3763.879409, 157261.9231, 1000]
    - [expert_policy_rollouts, 3990.146662, 160048.3971, 1000]
    - [expert_policy_rollouts, 90.78321268, 57130.11995, 1000]
    - [expert_policy_rollouts, 3975.686563, 159342.2763, 1000]
    - [expert_policy_rollouts, 3939.644988, 159535.466, 1000]
    - [expert_policy_rollouts, 4021.606339, 160644.7979, 1000]
    - [expert_policy_rollouts, 3863.536949, 158807.9693, 1000]
    - [expert_policy_rollouts, 3887.758608, 158731.4369, 1000]
    - [expert_policy_rollouts, 4052.26412, 161094.3584, 1000]
    - [expert_policy_rollouts, 3946.702148, 160532.9379, 1000]
    - [expert_policy_rollouts, 4035.719208, 161351.014, 1000]
    - [expert_policy_rollouts, 4089.728085, 162072.0585, 1000]
    - [expert_policy_rollouts, 4035.218804, 160499.8262, 1000]
    - [expert_policy_rollouts, 4031.727799, 160655.669, 1000]
    - [expert_policy_rollouts, 4036.115469, 160866.6972, 1000]
    - [expert_policy_rollouts, 3646.560069, 151900.5518, 1000]
    - [expert_policy_rollouts, 3977.885922, 160502.2464, 1000]
    - [expert_policy_rollouts, 4031.24677, 160849.4857, 1000]
    - [expert_policy_rollouts, 3952.984449, 160351.0167, 1000]
    - [expert_policy_rollouts, 4007.579286, 161430.5609, 1000]
    - [expert_policy_rollouts, 3952.079269, 159189.5688, 1000]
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
    - [learner_rollouts, 367.3370679, 76267.66203, 1000]
    - [learner_rollouts, 1712.156179, 124502.9368, 1000]
    - [learner_rollouts, 402.7915605, 81584.59573, 1000]
    - [learner_rollouts, 1369.803206, 119778.5859, 1000]
    - [learner_rollouts, 1398.283623, 120012.3472, 1000]
    - [learner_rollouts, 1346.629995, 114030.7398, 1000]
    - [learner_rollouts, -111.6026342, 36981.94928, 1000]
    - [learner_rollouts, 585.2477855, 76483.57775, 1000]
    - [learner_rollouts, 1464.406086, 110034.9127, 1000]
    - [learner_rollouts, 1506.461052, 122295.6157, 1000]
    - [learner_rollouts, 1750.096891, 126867.0382, 1000]
    - [learner_rollouts, 1617.851705, 118034.8126, 1000]
    - [learner_rollouts, 1909.739852, 123394.9672, 1000]
    - [learner_rollouts, 86.87239277, 71205.42562, 1000]
    - [learner_rollouts, 1495.73782, 120980.7637, 1000]
    - [learner_rollouts, 1667.854613, 126398.0528, 1000]
    - [learner_rollouts, 2122.78439, 128881.7882, 1000]
    - [learner_rollouts, 1297.007719, 116642.1547, 1000]
    - [learner_rollouts, 2066.945228, 128523.1351, 1000]
    - [learner_rollouts, -119.1138652, 45469.23647, 1000]
    - [learner_rollouts, 1511.11138, 117783.4075, 1000]
    - [learner_rollouts, 424.0048701, 63019.94142, 1000]
    - [learner_rollouts, 1749.800093, 122399.5327, 1000]
    - [learner_rollouts, -82.00455402, 45810.43123, 1000]
    - [learner_rollouts, 1965.807956, 127766.8949, 1000]
    - [learner_rollouts, 1688.542594, 122055.4487, 1000]
    - [learner_rollouts, 1367.090794, 119008.7333, 1000]
    - [learner_rollouts, 2078.203388, 131447.4342, 1000]
    - [learner_rollouts, 504.6013332, 86239.92979, 1000]
    - [learner_rollouts, 239.2820035, 66719.09374, 1000]
    - [learner_rollouts, 567.2853677, 78855.99221, 1000]
    - [learner_rollouts, 1783.167335, 116123.533, 1000]
    - [learner_rollouts, 2051.159299, 128014.5812, 1000]
    - [learner_rollouts, 1609.028161, 121514.5172, 1000]
    - [learner_rollouts, 1448.117413, 124011.8668, 1000]
    - [learner_rollouts, 1901.704915, 127620.5901, 1000]
    - [learner_rollouts, 1699.465534, 116116.048, 1000]
    - [learner_rollouts, -51.31013511, 45482.07558, 1000]
    - [learner_rollouts, 1697.575236, 124105.8906, 1000]
    - [learner_rollouts, 1818.772472, 127137.3698, 1000]
    - [learner_rollouts, 1617.220473, 116455.3826, 1000]
    - [learner_rollouts, 888.3625303, 89384.17115, 1000]
    - [learner_rollouts, -66.58512241, 36114.77954, 1000]
    - [learner_rollouts, 1753.951797, 122570.1647, 1000]
    - [learner_rollouts, 1976.932554, 126531.9873, 1000]
    - [learner_rollouts, 1819.231883, 126348.3871, 1000]
    - [learner_rollouts, 1388.283699, 102932.9803, 1000]
    - [learner_rollouts, 278.909438, 76010.86401, 1000]
    - [learner_rollouts, 918.5176456, 104153.8652, 1000]
    - [learner_rollouts, 298.5022085, 74928.32705, 1000]
wasserstein:
  w1: 0.8427024572
  w2: 0.899067243
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 21.43792168

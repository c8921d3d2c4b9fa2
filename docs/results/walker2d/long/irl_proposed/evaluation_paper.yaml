# treward evaluate --reward runs/walker2d_1m_s0/reward.yaml --policy runs/walker2d_1m_s0/policy.bin --bag walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 224.7*rootx_vel + 4.514*rootz_vel - 2.802*rooty_vel + 73.3*rootx_vel*rootz_vel - 5.715*rootx_vel*rooty_vel + 130.5*rootz_vel*rooty_vel + 717.1*rootx_vel*rootz_vel*rooty_vel - 11.88*foot_left_joint - 187.4*foot_left_joint*rootx_vel + 141.8*rootz - 2.889*thigh_joint_vel + 6.438*foot_left_joint_vel - 6.229*rootz*thigh_joint_vel + 18.67*rootz*foot_left_joint_vel - 23.08*thigh_joint_vel*foot_left_joint_vel - 64.16*rootz*thigh_joint_vel*foot_left_joint_vel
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
  policy_file: runs/walker2d_1m_s0/policy.bin
  pooled:
    episodes: 5
    return_mean: 2782.000183
    return_std: 1209.092214
    mean_x_velocity: 1.798932157
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 2782.000183
        return_std: 1209.092214
        mean_x_velocity: 1.798932157
        mean_length: 1000
        returns: [3209.109694, 3438.219145, 3532.732497, 373.1612291, 3356.778348]
        x_velocities: [2.211618022, 2.440706089, 2.535252528, -0.552362587, 2.359446732]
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
return_ratio: 0.7404036387
correlation:
  pearson: 0.9920047491
  pearson_without_learner: 0.9929968086
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 135117.9941, 1000]
    - [expert_policy_rollouts, 4050.522506, 135922.789, 1000]
    - [expert_policy_rollouts, 4010.569142, 136633.6469, 1000]
    - [expert_policy_rollouts, 4047.351904, 136371.9214, 1000]
    - [expert_policy_rollouts, 328.8863782, 21104.33423, 1000]
    - [expert_policy_rollouts, 3809.318722, 133743.0282, 1000]
    - [expert_policy_rollouts, 3953.900277, 134736.4634, 1000]
    - [expert_policy_rollouts, 4059.816216, 137252.9712, 1000]
    - [expert_policy_rollouts, 3920.216514, 133187.8597, 1000]
    - [expert_policy_rollouts, -2.757472406, 16105.25271, 1000]
    - [expert_policy_rollouts, 4013.680264, 136865.7793, 1000]
    - [expert_policy_rollouts, 3974.038183, 134602.606, 1000]
    - [expert_policy_rollouts, 4011.498884, 136376.4988, 1000]
    - [expert_policy_rollouts, 3944.35213, 134664.8259, 1000]
    - [expert_policy_rollouts, 3895.089067, 130053.7629, 1000]
    - [expert_policy_rollouts, 3852.025176, 132510.8507, 1000]
    - [expert_policy_rollouts, 3985.930231, 135646.5826, 1000]
    - [expert_policy_rollouts, 3933.24386, 131879.5594, 1000]
    - [expert_policy_rollouts, 3948.465411, 134160.0449, 1000]
    - [expert_policy_rollouts, 122.7382898, 20888.37389, 1000]
    - [expert_policy_rollouts, 3961.050537, 135561.6208, 1000]
    - [expert_policy_rollouts, 3967.605994, 136040.4753, 1000]
    - [expert_policy_rollouts, 4025.30083, 136446.9129, 1000]
    - [expert_policy_rollouts, 4038.710449, 136717.9039, 1000]
    - [expert_policy_rollouts, 3841.864613, 133202.793, 1000]
    - [expert_policy_rollouts, 3983.674712, 136105.7463, 1000]
    - [expert_policy_rollouts, 3308.229192, 114228.763, 1000]
    - [expert_policy_rollouts, 219.944023, 25623.54696, 1000]
    - [expert_policy_rollouts, 3982.719011, 135295.3971, 1000]
    - [expert_policy_rollouts, 3763.879409, 131019.0601, 1000]
    - [expert_policy_rollouts, 3990.146662, 135572.6779, 1000]
    - [expert_policy_rollouts, 90.78321268, 21908.64565, 1000]
    - [expert_policy_rollouts, 3975.686563, 135743.4656, 1000]
    - [expert_policy_rollouts, 3939.644988, 135419.2676, 1000]
    - [expert_policy_rollouts, 4021.606339, 136028.5935, 1000]
    - [expert_policy_rollouts, 3863.536949, 132887.2894, 1000]
    - [expert_policy_rollouts, 3887.758608, 133884.739, 1000]
    - [expert_policy_rollouts, 4052.26412, 136446.9453, 1000]
    - [expert_policy_rollouts, 3946.702148, 135500.6595, 1000]
    - [expert_policy_rollouts, 4035.719208, 136960.1582, 1000]
    - [expert_policy_rollouts, 4089.728085, 137571.4221, 1000]
    - [expert_policy_rollouts, 4035.218804, 136918.2468, 1000]
    - [expert_policy_rollouts, 4031.727799, 136281.1295, 1000]
    - [expert_policy_rollouts, 4036.115469, 136343.5537, 1000]
    - [expert_policy_rollouts, 3646.560069, 125903.2461, 1000]
    - [expert_policy_rollouts, 3977.885922, 135480.584, 1000]
    - [expert_policy_rollouts, 4031.24677, 135914.757, 1000]
    - [expert_policy_rollouts, 3952.984449, 135875.5003, 1000]
    - [expert_policy_rollouts, 4007.579286, 136223.5419, 1000]
    - [expert_policy_rollouts, 3952.079269, 135015.6738, 1000]
    - [non_expert_demos, 1120.359104, 46103.74357, 1000]
    - [non_expert_demos, 278.0873761, 35291.51324, 1000]
    - [non_expert_demos, 943.4826739, 51173.42664, 1000]
    - [non_expert_demos, 1664.709049, 58965.73452, 1000]
    - [non_expert_demos, 904.8202862, 34608.90504, 1000]
    - [non_expert_demos, 703.5976451, 31868.14462, 1000]
    - [non_expert_demos, 57.64397279, 21554.88286, 1000]
    - [non_expert_demos, 1178.809541, 57107.33863, 1000]
    - [non_expert_demos, 983.7467352, 48764.78967, 1000]
    - [non_expert_demos, 159.695959, 31641.28559, 1000]
    - [non_expert_demos, 854.2715026, 44008.95729, 1000]
    - [non_expert_demos, 1263.081185, 52033.46501, 1000]
    - [non_expert_demos, 790.5053699, 36223.03302, 1000]
    - [non_expert_demos, 864.2927702, 31913.448, 1000]
    - [non_expert_demos, 680.0138701, 30075.2266, 1000]
    - [non_expert_demos, 1306.722745, 54127.06068, 1000]
    - [non_expert_demos, 831.3384096, 42986.308, 1000]
    - [non_expert_demos, 1011.817843, 40214.19339, 1000]
    - [non_expert_demos, 976.5769086, 36147.86979, 1000]
    - [non_expert_demos, 1313.924461, 55864.83317, 1000]
    - [non_expert_demos, 950.5543833, 43778.04176, 1000]
    - [non_expert_demos, 886.2406551, 52276.10065, 1000]
    - [non_expert_demos, 909.4759795, 44831.18625, 1000]
    - [non_expert_demos, 694.931311, 36124.99017, 1000]
    - [non_expert_demos, 1028.806988, 41793.2519, 1000]
    - [non_expert_demos, 1031.115207, 63812.80155, 1000]
    - [non_expert_demos, 875.0306982, 32584.36961, 1000]
    - [non_expert_demos, 887.1259189, 34882.5462, 1000]
    - [non_expert_demos, 1163.803653, 43263.31359, 1000]
    - [non_expert_demos, 883.1051273, 42366.64903, 1000]
    - [non_expert_demos, 804.2867271, 32967.07572, 1000]
    - [non_expert_demos, 522.3901396, 40533.66314, 1000]
    - [non_expert_demos, 228.4655711, 37152.5943, 1000]
    - [non_expert_demos, 83.27403145, 34877.20804, 1000]
    - [non_expert_demos, 183.4977151, 32045.22427, 1000]
    - [non_expert_demos, 865.8041401, 35022.93541, 1000]
    - [non_expert_demos, 924.2214697, 31777.46971, 1000]
    - [non_expert_demos, 443.7344638, 42920.93634, 1000]
    - [non_expert_demos, 219.4157856, 33862.97761, 1000]
    - [non_expert_demos, 722.5765014, 32304.12493, 1000]
    - [non_expert_demos, 821.9534999, 49578.27546, 1000]
    - [non_expert_demos, 995.8941649, 35543.14741, 1000]
    - [non_expert_demos, 917.2041509, 36606.54803, 1000]
    - [non_expert_demos, 1038.934101, 43453.52559, 1000]
    - [non_expert_demos, 1173.567872, 41365.42384, 1000]
    - [non_expert_demos, 543.2635738, 30229.45283, 1000]
    - [non_expert_demos, 914.2767352, 38569.49027, 1000]
    - [non_expert_demos, 817.162339, 45199.5638, 1000]
    - [non_expert_demos, 1190.050936, 43962.599, 1000]
    - [non_expert_demos, 761.1889444, 46001.02401, 1000]
    - [learner_rollouts, 3496.001136, 123307.5576, 1000]
    - [learner_rollouts, 3101.586136, 116274.674, 1000]
    - [learner_rollouts, 3419.034901, 123098.1153, 1000]
    - [learner_rollouts, 3434.148648, 122831.2446, 1000]
    - [learner_rollouts, 3437.199764, 122873.7221, 1000]
    - [learner_rollouts, 2677.399718, 111020.4653, 1000]
    - [learner_rollouts, 3530.520283, 124186.4536, 1000]
    - [learner_rollouts, 3270.70067, 118547.4662, 1000]
    - [learner_rollouts, 3533.891111, 124821.7584, 1000]
    - [learner_rollouts, 3532.588338, 124384.1889, 1000]
    - [learner_rollouts, 3456.096663, 122592.735, 1000]
    - [learner_rollouts, 3404.884737, 122196.7182, 1000]
    - [learner_rollouts, 3528.004777, 124541.7447, 1000]
    - [learner_rollouts, 2140.777527, 99382.64119, 1000]
    - [learner_rollouts, 3505.657647, 123981.1883, 1000]
    - [learner_rollouts, 3206.531742, 117632.1806, 1000]
    - [learner_rollouts, 3193.898206, 118176.881, 1000]
    - [learner_rollouts, 387.1073047, 38506.35823, 1000]
    - [learner_rollouts, 3272.408806, 119148.1955, 1000]
    - [learner_rollouts, 3135.512441, 117978.3168, 1000]
    - [learner_rollouts, 3421.613955, 121446.8285, 1000]
    - [learner_rollouts, 3606.578789, 125218.2315, 1000]
    - [learner_rollouts, 3171.698107, 116266.8164, 1000]
    - [learner_rollouts, 3391.41622, 120984.4056, 1000]
    - [learner_rollouts, 3594.269144, 126356.7381, 1000]
    - [learner_rollouts, 3278.328398, 119187.5402, 1000]
    - [learner_rollouts, 3511.426844, 123319.6785, 1000]
    - [learner_rollouts, 3402.186774, 121327.2561, 1000]
    - [learner_rollouts, 2459.847627, 102300.2684, 1000]
    - [learner_rollouts, 3335.360427, 121470.8387, 1000]
    - [learner_rollouts, 3383.698841, 120697.1376, 1000]
    - [learner_rollouts, 3364.297992, 121137.3197, 1000]
    - [learner_rollouts, 3263.9113, 119957.8245, 1000]
    - [learner_rollouts, 3415.266913, 122769.2282, 1000]
    - [learner_rollouts, 3103.646351, 117081.351, 1000]
    - [learner_rollouts, 3321.426556, 120288.552, 1000]
    - [learner_rollouts, 3432.04183, 122562.3174, 1000]
    - [learner_rollouts, 3450.696976, 122690.96, 1000]
    - [learner_rollouts, 1841.959292, 63919.75029, 1000]
    - [learner_rollouts, 344.6205761, 30437.55694, 1000]
    - [learner_rollouts, 3348.533334, 122349.6232, 1000]
    - [learner_rollouts, 3377.351814, 121019.5813, 1000]
    - [learner_rollouts, 174.8556939, 22423.82849, 1000]
    - [learner_rollouts, 3424.705431, 122903.9525, 1000]
    - [learner_rollouts, 3699.054488, 127144.9208, 1000]
    - [learner_rollouts, 3585.280354, 124164.58, 1000]
    - [learner_rollouts, 3185.874826, 116102.735, 1000]
    - [learner_rollouts, 2999.764276, 113658.987, 1000]
    - [learner_rollouts, 3799.600755, 128378.4913, 1000]
    - [learner_rollouts, 3489.792562, 124466.9792, 1000]
wasserstein:
  w1: 0.6935450714
  w2: 0.7755370251
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 21.18799517

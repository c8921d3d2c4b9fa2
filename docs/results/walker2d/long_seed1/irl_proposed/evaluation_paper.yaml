# treward evaluate --reward runs/walker_long_s1/reward.yaml --policy runs/walker_long_s1/policy.bin --bag walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 205.1*rootx_vel + 4.188*rootz_vel - 3.462*rooty_vel + 73.99*rootx_vel*rootz_vel + 7.462*rootx_vel*rooty_vel + 134.9*rootz_vel*rooty_vel + 706.2*rootx_vel*rootz_vel*rooty_vel - 9.93*foot_left_joint - 170.7*foot_left_joint*rootx_vel + 141.8*rootz - 3.235*thigh_joint_vel + 7.665*foot_left_joint_vel - 6.26*rootz*thigh_joint_vel + 22.51*rootz*foot_left_joint_vel - 24.45*thigh_joint_vel*foot_left_joint_vel - 68.86*rootz*thigh_joint_vel*foot_left_joint_vel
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
  policy_file: runs/walker_long_s1/policy.bin
  pooled:
    episodes: 5
    return_mean: 3328.46196
    return_std: 46.86827459
    mean_x_velocity: 2.331531457
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 3328.46196
        return_std: 46.86827459
        mean_x_velocity: 2.331531457
        mean_length: 1000
        returns: [3374.505275, 3260.728346, 3387.251724, 3301.821337, 3318.003116]
        x_velocities: [2.377636718, 2.263879452, 2.390276149, 2.304853254, 2.32101171]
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
return_ratio: 0.8858393905
correlation:
  pearson: 0.9917213322
  pearson_without_learner: 0.9919253478
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 130549.6275, 1000]
    - [expert_policy_rollouts, 4050.522506, 131252.1857, 1000]
    - [expert_policy_rollouts, 4010.569142, 131998.8621, 1000]
    - [expert_policy_rollouts, 4047.351904, 131689.105, 1000]
    - [expert_policy_rollouts, 328.8863782, 20746.52381, 1000]
    - [expert_policy_rollouts, 3809.318722, 129495.5571, 1000]
    - [expert_policy_rollouts, 3953.900277, 130169.9649, 1000]
    - [expert_policy_rollouts, 4059.816216, 132562.8174, 1000]
    - [expert_policy_rollouts, 3920.216514, 128765.9445, 1000]
    - [expert_policy_rollouts, -2.757472406, 16089.59966, 1000]
    - [expert_policy_rollouts, 4013.680264, 132213.5831, 1000]
    - [expert_policy_rollouts, 3974.038183, 130105.4629, 1000]
    - [expert_policy_rollouts, 4011.498884, 131769.2573, 1000]
    - [expert_policy_rollouts, 3944.35213, 130190.161, 1000]
    - [expert_policy_rollouts, 3895.089067, 125713.7279, 1000]
    - [expert_policy_rollouts, 3852.025176, 128204.8813, 1000]
    - [expert_policy_rollouts, 3985.930231, 131047.1471, 1000]
    - [expert_policy_rollouts, 3933.24386, 127524.643, 1000]
    - [expert_policy_rollouts, 3948.465411, 129660.6515, 1000]
    - [expert_policy_rollouts, 122.7382898, 20516.1435, 1000]
    - [expert_policy_rollouts, 3961.050537, 130972.233, 1000]
    - [expert_policy_rollouts, 3967.605994, 131523.4046, 1000]
    - [expert_policy_rollouts, 4025.30083, 131792.0326, 1000]
    - [expert_policy_rollouts, 4038.710449, 132100.0256, 1000]
    - [expert_policy_rollouts, 3841.864613, 128874.3387, 1000]
    - [expert_policy_rollouts, 3983.674712, 131497.3566, 1000]
    - [expert_policy_rollouts, 3308.229192, 110636.9519, 1000]
    - [expert_policy_rollouts, 219.944023, 25134.51682, 1000]
    - [expert_policy_rollouts, 3982.719011, 130704.2467, 1000]
    - [expert_policy_rollouts, 3763.879409, 126841.8141, 1000]
    - [expert_policy_rollouts, 3990.146662, 131035.193, 1000]
    - [expert_policy_rollouts, 90.78321268, 21463.65128, 1000]
    - [expert_policy_rollouts, 3975.686563, 131194.2048, 1000]
    - [expert_policy_rollouts, 3939.644988, 130988.3078, 1000]
    - [expert_policy_rollouts, 4021.606339, 131335.0835, 1000]
    - [expert_policy_rollouts, 3863.536949, 128552.7212, 1000]
    - [expert_policy_rollouts, 3887.758608, 129497.917, 1000]
    - [expert_policy_rollouts, 4052.26412, 131753.2525, 1000]
    - [expert_policy_rollouts, 3946.702148, 131005.5095, 1000]
    - [expert_policy_rollouts, 4035.719208, 132286.3391, 1000]
    - [expert_policy_rollouts, 4089.728085, 132847.7047, 1000]
    - [expert_policy_rollouts, 4035.218804, 132290.1164, 1000]
    - [expert_policy_rollouts, 4031.727799, 131634.6888, 1000]
    - [expert_policy_rollouts, 4036.115469, 131655.2969, 1000]
    - [expert_policy_rollouts, 3646.560069, 122034.8737, 1000]
    - [expert_policy_rollouts, 3977.885922, 130935.8139, 1000]
    - [expert_policy_rollouts, 4031.24677, 131282.0886, 1000]
    - [expert_policy_rollouts, 3952.984449, 131340.7746, 1000]
    - [expert_policy_rollouts, 4007.579286, 131652.4578, 1000]
    - [expert_policy_rollouts, 3952.079269, 130502.538, 1000]
    - [non_expert_demos, 1120.359104, 45581.18493, 1000]
    - [non_expert_demos, 278.0873761, 36066.56251, 1000]
    - [non_expert_demos, 943.4826739, 50434.04953, 1000]
    - [non_expert_demos, 1664.709049, 57606.94574, 1000]
    - [non_expert_demos, 904.8202862, 34026.39882, 1000]
    - [non_expert_demos, 703.5976451, 31598.41872, 1000]
    - [non_expert_demos, 57.64397279, 22137.11979, 1000]
    - [non_expert_demos, 1178.809541, 57007.16227, 1000]
    - [non_expert_demos, 983.7467352, 47806.15431, 1000]
    - [non_expert_demos, 159.695959, 32428.41654, 1000]
    - [non_expert_demos, 854.2715026, 43830.60196, 1000]
    - [non_expert_demos, 1263.081185, 50578.9124, 1000]
    - [non_expert_demos, 790.5053699, 35951.34442, 1000]
    - [non_expert_demos, 864.2927702, 31222.19344, 1000]
    - [non_expert_demos, 680.0138701, 29763.32441, 1000]
    - [non_expert_demos, 1306.722745, 53380.83303, 1000]
    - [non_expert_demos, 831.3384096, 42058.63249, 1000]
    - [non_expert_demos, 1011.817843, 39562.89933, 1000]
    - [non_expert_demos, 976.5769086, 35517.39685, 1000]
    - [non_expert_demos, 1313.924461, 54516.07021, 1000]
    - [non_expert_demos, 950.5543833, 42868.13671, 1000]
    - [non_expert_demos, 886.2406551, 52264.38132, 1000]
    - [non_expert_demos, 909.4759795, 44383.04997, 1000]
    - [non_expert_demos, 694.931311, 35982.13174, 1000]
    - [non_expert_demos, 1028.806988, 41301.04775, 1000]
    - [non_expert_demos, 1031.115207, 64277.85024, 1000]
    - [non_expert_demos, 875.0306982, 31917.34911, 1000]
    - [non_expert_demos, 887.1259189, 34126.61847, 1000]
    - [non_expert_demos, 1163.803653, 41984.15112, 1000]
    - [non_expert_demos, 883.1051273, 42281.86143, 1000]
    - [non_expert_demos, 804.2867271, 32400.09985, 1000]
    - [non_expert_demos, 522.3901396, 41003.15699, 1000]
    - [non_expert_demos, 228.4655711, 38055.24663, 1000]
    - [non_expert_demos, 83.27403145, 35957.1083, 1000]
    - [non_expert_demos, 183.4977151, 32845.47173, 1000]
    - [non_expert_demos, 865.8041401, 34379.59702, 1000]
    - [non_expert_demos, 924.2214697, 31092.81251, 1000]
    - [non_expert_demos, 443.7344638, 43781.91305, 1000]
    - [non_expert_demos, 219.4157856, 34666.53333, 1000]
    - [non_expert_demos, 722.5765014, 31858.00387, 1000]
    - [non_expert_demos, 821.9534999, 48962.22635, 1000]
    - [non_expert_demos, 995.8941649, 34934.86852, 1000]
    - [non_expert_demos, 917.2041509, 35843.33335, 1000]
    - [non_expert_demos, 1038.934101, 43204.9865, 1000]
    - [non_expert_demos, 1173.567872, 40312.00094, 1000]
    - [non_expert_demos, 543.2635738, 30194.80998, 1000]
    - [non_expert_demos, 914.2767352, 38103.88811, 1000]
    - [non_expert_demos, 817.162339, 44469.05158, 1000]
    - [non_expert_demos, 1190.050936, 43169.63142, 1000]
    - [non_expert_demos, 761.1889444, 46193.63416, 1000]
    - [learner_rollouts, 3329.876239, 116958.5703, 1000]
    - [learner_rollouts, 3360.70619, 118187.7818, 1000]
    - [learner_rollouts, 3438.336603, 118531.3461, 1000]
    - [learner_rollouts, 3374.062838, 117525.5865, 1000]
    - [learner_rollouts, 3194.678823, 115554.3709, 1000]
    - [learner_rollouts, 3309.497057, 116353.2462, 1000]
    - [learner_rollouts, 3441.33282, 120111.4084, 1000]
    - [learner_rollouts, 3377.048312, 117859.5861, 1000]
    - [learner_rollouts, 3399.912631, 118524.0391, 1000]
    - [learner_rollouts, 3430.446951, 118683.3401, 1000]
    - [learner_rollouts, 3292.379726, 116315.5545, 1000]
    - [learner_rollouts, 3215.162292, 116334.5757, 1000]
    - [learner_rollouts, 722.1953223, 39444.40367, 1000]
    - [learner_rollouts, 3154.148599, 112810.6354, 1000]
    - [learner_rollouts, 3220.019598, 115491.4868, 1000]
    - [learner_rollouts, 3170.14782, 113523.9574, 1000]
    - [learner_rollouts, 402.5134308, 35070.54623, 1000]
    - [learner_rollouts, 3393.352408, 118381.0237, 1000]
    - [learner_rollouts, 2924.30534, 107838.7787, 1000]
    - [learner_rollouts, 3414.740941, 118536.5293, 1000]
    - [learner_rollouts, 3462.60583, 119686.4835, 1000]
    - [learner_rollouts, 3415.24636, 117751.7552, 1000]
    - [learner_rollouts, 3390.242386, 118114.324, 1000]
    - [learner_rollouts, 3371.522824, 117383.8194, 1000]
    - [learner_rollouts, 3322.474022, 116824.7339, 1000]
    - [learner_rollouts, 3025.928745, 111473.525, 1000]
    - [learner_rollouts, 3404.418967, 118420.9348, 1000]
    - [learner_rollouts, 3133.47908, 113391.5345, 1000]
    - [learner_rollouts, 3458.72264, 118987.5579, 1000]
    - [learner_rollouts, 3185.897714, 116108.2983, 1000]
    - [learner_rollouts, 3294.089618, 115975.8526, 1000]
    - [learner_rollouts, 349.2180779, 31430.24291, 1000]
    - [learner_rollouts, 3463.306571, 119346.8895, 1000]
    - [learner_rollouts, 3217.741631, 115974.8468, 1000]
    - [learner_rollouts, 3368.630866, 117263.2711, 1000]
    - [learner_rollouts, 3308.919863, 116796.666, 1000]
    - [learner_rollouts, 3416.051458, 118680.9427, 1000]
    - [learner_rollouts, 3170.524472, 114372.7198, 1000]
    - [learner_rollouts, 3353.48876, 117823.5674, 1000]
    - [learner_rollouts, 3227.779516, 115772.8402, 1000]
    - [learner_rollouts, 3425.236624, 118831.0314, 1000]
    - [learner_rollouts, 3009.641287, 111872.7819, 1000]
    - [learner_rollouts, 3437.015958, 119124.886, 1000]
    - [learner_rollouts, 3496.387302, 120196.3023, 1000]
    - [learner_rollouts, 3227.771564, 115966.4213, 1000]
    - [learner_rollouts, 3215.048125, 114729.4078, 1000]
    - [learner_rollouts, 3252.209428, 115522.5313, 1000]
    - [learner_rollouts, 3394.824059, 118184.2811, 1000]
    - [learner_rollouts, 3371.069926, 119690.9039, 1000]
    - [learner_rollouts, 3395.015405, 118096.5668, 1000]
wasserstein:
  w1: 0.6859935515
  w2: 0.8145740305
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 10.71014884

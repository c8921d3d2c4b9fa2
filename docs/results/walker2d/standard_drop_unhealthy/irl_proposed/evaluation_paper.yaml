# treward evaluate --reward runs/w2_standard_drop_unhealthy/reward.yaml --policy runs/w2_standard_drop_unhealthy/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 195.1*rootz + 184.9*rootx_vel + 4.668*foot_left_joint_vel + 355.1*rootz*rootx_vel + 13.09*rootz*foot_left_joint_vel + 30.72*rootx_vel*foot_left_joint_vel + 70.32*rootz*rootx_vel*foot_left_joint_vel + 487.2*rootx_vel^2 + 115.6*rootx_vel^2*foot_left_joint_vel - 19.84*foot_left_joint - 1.705*foot_joint_vel + 1.826*leg_left_joint_vel - 16.39*foot_left_joint*foot_joint_vel - 30.48*foot_left_joint*leg_left_joint_vel + 37.56*foot_joint_vel*leg_left_joint_vel - 32.18*foot_left_joint*foot_joint_vel*leg_left_joint_vel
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
  policy_file: runs/w2_standard_drop_unhealthy/policy.bin
  pooled:
    episodes: 5
    return_mean: 494.2549414
    return_std: 641.1267354
    mean_x_velocity: 0.2006418416
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 494.2549414
        return_std: 641.1267354
        mean_x_velocity: 0.2006418416
        mean_length: 1000
        returns: [207.1497558, 116.4064536, 1768.190937, 293.869331, 85.65822963]
        x_velocities: [-0.08207388317, -0.01070066802, 1.107403347, 0.03230526412, -0.04372485228]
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
return_ratio: 0.1247007348
learned_return_gap: 151329.5441
correlation:
  pearson: 0.9903721298
  pearson_without_learner: 0.9946628767
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 202525.222, 1000]
    - [expert_policy_rollouts, 4050.522506, 205251.3715, 1000]
    - [expert_policy_rollouts, 4010.569142, 204543.6816, 1000]
    - [expert_policy_rollouts, 4047.351904, 205476.4424, 1000]
    - [expert_policy_rollouts, 328.8863782, 38255.28708, 1000]
    - [expert_policy_rollouts, 3809.318722, 199047.8417, 1000]
    - [expert_policy_rollouts, 3953.900277, 202428.5843, 1000]
    - [expert_policy_rollouts, 4059.816216, 206813.6532, 1000]
    - [expert_policy_rollouts, 3920.216514, 199775.8791, 1000]
    - [expert_policy_rollouts, -2.757472406, 29986.83858, 1000]
    - [expert_policy_rollouts, 4013.680264, 205413.7156, 1000]
    - [expert_policy_rollouts, 3974.038183, 201739.1759, 1000]
    - [expert_policy_rollouts, 4011.498884, 204937.932, 1000]
    - [expert_policy_rollouts, 3944.35213, 201568.0637, 1000]
    - [expert_policy_rollouts, 3895.089067, 196111.4527, 1000]
    - [expert_policy_rollouts, 3852.025176, 197444.5844, 1000]
    - [expert_policy_rollouts, 3985.930231, 203602.6954, 1000]
    - [expert_policy_rollouts, 3933.24386, 199817.2889, 1000]
    - [expert_policy_rollouts, 3948.465411, 201252.6558, 1000]
    - [expert_policy_rollouts, 122.7382898, 30635.93346, 1000]
    - [expert_policy_rollouts, 3961.050537, 202620.1385, 1000]
    - [expert_policy_rollouts, 3967.605994, 203058.4551, 1000]
    - [expert_policy_rollouts, 4025.30083, 204724.4565, 1000]
    - [expert_policy_rollouts, 4038.710449, 205304.007, 1000]
    - [expert_policy_rollouts, 3841.864613, 198567.9085, 1000]
    - [expert_policy_rollouts, 3983.674712, 203660.4476, 1000]
    - [expert_policy_rollouts, 3308.229192, 171398.6488, 1000]
    - [expert_policy_rollouts, 219.944023, 37466.77036, 1000]
    - [expert_policy_rollouts, 3982.719011, 203229.1159, 1000]
    - [expert_policy_rollouts, 3763.879409, 196067.1889, 1000]
    - [expert_policy_rollouts, 3990.146662, 202977.9438, 1000]
    - [expert_policy_rollouts, 90.78321268, 31807.6747, 1000]
    - [expert_policy_rollouts, 3975.686563, 202520.8157, 1000]
    - [expert_policy_rollouts, 3939.644988, 201503.8617, 1000]
    - [expert_policy_rollouts, 4021.606339, 204807.2536, 1000]
    - [expert_policy_rollouts, 3863.536949, 199960.9514, 1000]
    - [expert_policy_rollouts, 3887.758608, 200344.1216, 1000]
    - [expert_policy_rollouts, 4052.26412, 205478.1357, 1000]
    - [expert_policy_rollouts, 3946.702148, 202119.0479, 1000]
    - [expert_policy_rollouts, 4035.719208, 205974.8582, 1000]
    - [expert_policy_rollouts, 4089.728085, 207320.0365, 1000]
    - [expert_policy_rollouts, 4035.218804, 205280.7067, 1000]
    - [expert_policy_rollouts, 4031.727799, 205522.2628, 1000]
    - [expert_policy_rollouts, 4036.115469, 205167.3397, 1000]
    - [expert_policy_rollouts, 3646.560069, 188017.4898, 1000]
    - [expert_policy_rollouts, 3977.885922, 202968.2898, 1000]
    - [expert_policy_rollouts, 4031.24677, 204454.87, 1000]
    - [expert_policy_rollouts, 3952.984449, 202612.5113, 1000]
    - [expert_policy_rollouts, 4007.579286, 204451.6549, 1000]
    - [expert_policy_rollouts, 3952.079269, 201611.8928, 1000]
    - [non_expert_demos, 1120.359104, 67835.55823, 1000]
    - [non_expert_demos, 278.0873761, 46767.40661, 1000]
    - [non_expert_demos, 943.4826739, 69784.93696, 1000]
    - [non_expert_demos, 1664.709049, 88217.84059, 1000]
    - [non_expert_demos, 904.8202862, 49630.0889, 1000]
    - [non_expert_demos, 703.5976451, 46517.15002, 1000]
    - [non_expert_demos, 57.64397279, 28970.35535, 1000]
    - [non_expert_demos, 1178.809541, 78208.6044, 1000]
    - [non_expert_demos, 983.7467352, 67687.46519, 1000]
    - [non_expert_demos, 159.695959, 40934.74612, 1000]
    - [non_expert_demos, 854.2715026, 60487.32425, 1000]
    - [non_expert_demos, 1263.081185, 72249.80604, 1000]
    - [non_expert_demos, 790.5053699, 50842.60408, 1000]
    - [non_expert_demos, 864.2927702, 44697.28351, 1000]
    - [non_expert_demos, 680.0138701, 42893.15765, 1000]
    - [non_expert_demos, 1306.722745, 78502.90507, 1000]
    - [non_expert_demos, 831.3384096, 60891.88629, 1000]
    - [non_expert_demos, 1011.817843, 57808.22487, 1000]
    - [non_expert_demos, 976.5769086, 50824.54101, 1000]
    - [non_expert_demos, 1313.924461, 80065.66435, 1000]
    - [non_expert_demos, 950.5543833, 61236.8692, 1000]
    - [non_expert_demos, 886.2406551, 72613.18617, 1000]
    - [non_expert_demos, 909.4759795, 60823.48363, 1000]
    - [non_expert_demos, 694.931311, 49823.57908, 1000]
    - [non_expert_demos, 1028.806988, 57647.64252, 1000]
    - [non_expert_demos, 1031.115207, 85776.11034, 1000]
    - [non_expert_demos, 875.0306982, 45193.88588, 1000]
    - [non_expert_demos, 887.1259189, 49878.32629, 1000]
    - [non_expert_demos, 1163.803653, 61432.63387, 1000]
    - [non_expert_demos, 883.1051273, 58448.02598, 1000]
    - [non_expert_demos, 804.2867271, 46493.23841, 1000]
    - [non_expert_demos, 522.3901396, 54172.58614, 1000]
    - [non_expert_demos, 228.4655711, 49169.3329, 1000]
    - [non_expert_demos, 83.27403145, 45887.73579, 1000]
    - [non_expert_demos, 183.4977151, 42961.05102, 1000]
    - [non_expert_demos, 865.8041401, 48648.72987, 1000]
    - [non_expert_demos, 924.2214697, 46282.31674, 1000]
    - [non_expert_demos, 443.7344638, 57326.73686, 1000]
    - [non_expert_demos, 219.4157856, 44572.06492, 1000]
    - [non_expert_demos, 722.5765014, 45210.76256, 1000]
    - [non_expert_demos, 821.9534999, 67861.5357, 1000]
    - [non_expert_demos, 995.8941649, 53434.59525, 1000]
    - [non_expert_demos, 917.2041509, 52981.34841, 1000]
    - [non_expert_demos, 1038.934101, 62577.57257, 1000]
    - [non_expert_demos, 1173.567872, 57930.90135, 1000]
    - [non_expert_demos, 543.2635738, 44913.7129, 1000]
    - [non_expert_demos, 914.2767352, 56543.45195, 1000]
    - [non_expert_demos, 817.162339, 61419.67112, 1000]
    - [non_expert_demos, 1190.050936, 63392.47062, 1000]
    - [non_expert_demos, 761.1889444, 63180.71119, 1000]
    - [learner_rollouts, 88.52264181, 37296.78987, 1000]
    - [learner_rollouts, 174.3913689, 31118.79392, 1000]
    - [learner_rollouts, 108.7631388, 41831.23993, 1000]
    - [learner_rollouts, 253.907811, 57942.40468, 1000]
    - [learner_rollouts, 515.3089349, 42180.42942, 1000]
    - [learner_rollouts, 183.3280555, 31166.71818, 1000]
    - [learner_rollouts, 403.4333609, 36344.00344, 1000]
    - [learner_rollouts, 2303.644889, 131365.3246, 1000]
    - [learner_rollouts, 176.0857246, 30381.90523, 1000]
    - [learner_rollouts, 309.0196839, 34781.50042, 1000]
    - [learner_rollouts, 141.3816937, 32845.96209, 1000]
    - [learner_rollouts, 571.3906413, 59144.67493, 1000]
    - [learner_rollouts, 329.25933, 38933.73413, 1000]
    - [learner_rollouts, 311.0630819, 39246.95904, 1000]
    - [learner_rollouts, 423.7079523, 57744.20346, 1000]
    - [learner_rollouts, 308.7418977, 41279.49932, 1000]
    - [learner_rollouts, 1527.97906, 126414.4401, 1000]
    - [learner_rollouts, -132.5154972, 50337.03277, 1000]
    - [learner_rollouts, 514.3877881, 72985.12477, 1000]
    - [learner_rollouts, 273.8407437, 36343.99364, 1000]
    - [learner_rollouts, 2516.804867, 149987.1678, 1000]
    - [learner_rollouts, 205.6359978, 32567.75762, 1000]
    - [learner_rollouts, 208.1478959, 66113.16521, 1000]
    - [learner_rollouts, 65.06827453, 30608.99749, 1000]
    - [learner_rollouts, 376.6499151, 49857.16952, 1000]
    - [learner_rollouts, 608.3687646, 70986.54457, 1000]
    - [learner_rollouts, -37.38268265, 23431.03309, 1000]
    - [learner_rollouts, 771.3185336, 72879.8136, 1000]
    - [learner_rollouts, 313.6473454, 37189.67294, 1000]
    - [learner_rollouts, 123.5564284, 39067.77289, 1000]
    - [learner_rollouts, 159.7217355, 28747.88364, 1000]
    - [learner_rollouts, 617.5007013, 49394.30096, 1000]
    - [learner_rollouts, 259.8206877, 42771.39189, 1000]
    - [learner_rollouts, -78.02686957, 29921.05007, 1000]
    - [learner_rollouts, 427.6567981, 58441.58905, 1000]
    - [learner_rollouts, 200.098145, 37117.64754, 1000]
    - [learner_rollouts, 236.6016426, 30408.94032, 1000]
    - [learner_rollouts, 844.6288935, 68995.89987, 1000]
    - [learner_rollouts, 528.5337897, 61848.37894, 1000]
    - [learner_rollouts, -95.96920072, 14241.09158, 1000]
    - [learner_rollouts, 578.1758954, 39636.81214, 1000]
    - [learner_rollouts, 1229.323557, 98716.11696, 1000]
    - [learner_rollouts, 276.4790565, 40102.85884, 1000]
    - [learner_rollouts, 101.2143922, 39871.65324, 1000]
    - [learner_rollouts, 219.6390401, 43019.99088, 1000]
    - [learner_rollouts, 173.6376246, 27339.77653, 1000]
    - [learner_rollouts, 222.9397175, 66894.19528, 1000]
    - [learner_rollouts, 201.296818, 35670.99457, 1000]
    - [learner_rollouts, 221.8877886, 43570.59967, 1000]
    - [learner_rollouts, 78.69962066, 23618.26654, 1000]
wasserstein:
  w1: 1.152089707
  w2: 1.203858614
  states_per_set: 1000
  expert_states_available: 139000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 12.02093963

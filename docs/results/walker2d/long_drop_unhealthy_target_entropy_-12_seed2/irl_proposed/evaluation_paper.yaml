# treward evaluate --reward runs/w2_long_drop_unhealthy_target_entropy_-12_seed2/reward.yaml --policy runs/w2_long_drop_unhealthy_target_entropy_-12_seed2/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 260*rootz + 264.7*rootx_vel + 7.009*foot_left_joint_vel + 507.6*rootz*rootx_vel + 19.29*rootz*foot_left_joint_vel + 46.87*rootx_vel*foot_left_joint_vel + 105.9*rootz*rootx_vel*foot_left_joint_vel + 693.5*rootx_vel^2 + 158.6*rootx_vel^2*foot_left_joint_vel - 33.57*foot_left_joint - 1.106*foot_joint_vel + 5.333*leg_left_joint_vel - 27.69*foot_left_joint*foot_joint_vel - 40.17*foot_left_joint*leg_left_joint_vel + 56.63*foot_joint_vel*leg_left_joint_vel - 54.9*foot_left_joint*foot_joint_vel*leg_left_joint_vel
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
  policy_file: runs/w2_long_drop_unhealthy_target_entropy_-12_seed2/policy.bin
  pooled:
    episodes: 5
    return_mean: 2758.503016
    return_std: 800.799156
    mean_x_velocity: 1.900914945
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 2758.503016
        return_std: 800.799156
        mean_x_velocity: 1.900914945
        mean_length: 1000
        returns: [1844.187826, 2378.168304, 2144.428492, 3829.200295, 3596.530161]
        x_velocities: [1.131010348, 1.439052102, 1.501140748, 2.833072641, 2.600298883]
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
return_ratio: 0.6959715
learned_return_gap: 69859.82338
correlation:
  pearson: 0.9906692893
  pearson_without_learner: 0.9951399635
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 281623.2783, 1000]
    - [expert_policy_rollouts, 4050.522506, 285401.6215, 1000]
    - [expert_policy_rollouts, 4010.569142, 284544.47, 1000]
    - [expert_policy_rollouts, 4047.351904, 285872.3315, 1000]
    - [expert_policy_rollouts, 328.8863782, 51522.39028, 1000]
    - [expert_policy_rollouts, 3809.318722, 276582.8404, 1000]
    - [expert_policy_rollouts, 3953.900277, 281366.7033, 1000]
    - [expert_policy_rollouts, 4059.816216, 287769.1906, 1000]
    - [expert_policy_rollouts, 3920.216514, 277562.2116, 1000]
    - [expert_policy_rollouts, -2.757472406, 40433.17965, 1000]
    - [expert_policy_rollouts, 4013.680264, 285837.862, 1000]
    - [expert_policy_rollouts, 3974.038183, 280434.1542, 1000]
    - [expert_policy_rollouts, 4011.498884, 285091.8462, 1000]
    - [expert_policy_rollouts, 3944.35213, 280281.89, 1000]
    - [expert_policy_rollouts, 3895.089067, 272381.9402, 1000]
    - [expert_policy_rollouts, 3852.025176, 274467.4401, 1000]
    - [expert_policy_rollouts, 3985.930231, 283166.2323, 1000]
    - [expert_policy_rollouts, 3933.24386, 277640.0907, 1000]
    - [expert_policy_rollouts, 3948.465411, 279664.9496, 1000]
    - [expert_policy_rollouts, 122.7382898, 42512.55811, 1000]
    - [expert_policy_rollouts, 3961.050537, 281819.316, 1000]
    - [expert_policy_rollouts, 3967.605994, 282508.7771, 1000]
    - [expert_policy_rollouts, 4025.30083, 284815.2081, 1000]
    - [expert_policy_rollouts, 4038.710449, 285705.5162, 1000]
    - [expert_policy_rollouts, 3841.864613, 275931.6573, 1000]
    - [expert_policy_rollouts, 3983.674712, 283298.5903, 1000]
    - [expert_policy_rollouts, 3308.229192, 237549.3301, 1000]
    - [expert_policy_rollouts, 219.944023, 52101.48319, 1000]
    - [expert_policy_rollouts, 3982.719011, 282617.0036, 1000]
    - [expert_policy_rollouts, 3763.879409, 272332.3064, 1000]
    - [expert_policy_rollouts, 3990.146662, 282323.0787, 1000]
    - [expert_policy_rollouts, 90.78321268, 44459.1514, 1000]
    - [expert_policy_rollouts, 3975.686563, 281680.0603, 1000]
    - [expert_policy_rollouts, 3939.644988, 280233.6319, 1000]
    - [expert_policy_rollouts, 4021.606339, 284873.5013, 1000]
    - [expert_policy_rollouts, 3863.536949, 277756.2574, 1000]
    - [expert_policy_rollouts, 3887.758608, 278561.6316, 1000]
    - [expert_policy_rollouts, 4052.26412, 285867.111, 1000]
    - [expert_policy_rollouts, 3946.702148, 281087.8469, 1000]
    - [expert_policy_rollouts, 4035.719208, 286613.2577, 1000]
    - [expert_policy_rollouts, 4089.728085, 288488.9468, 1000]
    - [expert_policy_rollouts, 4035.218804, 285561.387, 1000]
    - [expert_policy_rollouts, 4031.727799, 285909.6885, 1000]
    - [expert_policy_rollouts, 4036.115469, 285402.1802, 1000]
    - [expert_policy_rollouts, 3646.560069, 260504.0904, 1000]
    - [expert_policy_rollouts, 3977.885922, 282310.2591, 1000]
    - [expert_policy_rollouts, 4031.24677, 284425.816, 1000]
    - [expert_policy_rollouts, 3952.984449, 281821.737, 1000]
    - [expert_policy_rollouts, 4007.579286, 284432.2819, 1000]
    - [expert_policy_rollouts, 3952.079269, 280331.9621, 1000]
    - [non_expert_demos, 1120.359104, 90461.54168, 1000]
    - [non_expert_demos, 278.0873761, 60023.30081, 1000]
    - [non_expert_demos, 943.4826739, 94629.72847, 1000]
    - [non_expert_demos, 1664.709049, 119435.54, 1000]
    - [non_expert_demos, 904.8202862, 66520.42697, 1000]
    - [non_expert_demos, 703.5976451, 61962.29305, 1000]
    - [non_expert_demos, 57.64397279, 37529.36356, 1000]
    - [non_expert_demos, 1178.809541, 103655.4204, 1000]
    - [non_expert_demos, 983.7467352, 92454.21282, 1000]
    - [non_expert_demos, 159.695959, 52309.75945, 1000]
    - [non_expert_demos, 854.2715026, 80248.75749, 1000]
    - [non_expert_demos, 1263.081185, 99502.60088, 1000]
    - [non_expert_demos, 790.5053699, 67581.18036, 1000]
    - [non_expert_demos, 864.2927702, 60228.03966, 1000]
    - [non_expert_demos, 680.0138701, 57685.1515, 1000]
    - [non_expert_demos, 1306.722745, 105104.2933, 1000]
    - [non_expert_demos, 831.3384096, 83305.80239, 1000]
    - [non_expert_demos, 1011.817843, 77966.13718, 1000]
    - [non_expert_demos, 976.5769086, 68095.37102, 1000]
    - [non_expert_demos, 1313.924461, 109695.5402, 1000]
    - [non_expert_demos, 950.5543833, 82825.68239, 1000]
    - [non_expert_demos, 886.2406551, 96372.19469, 1000]
    - [non_expert_demos, 909.4759795, 81738.61641, 1000]
    - [non_expert_demos, 694.931311, 66119.48053, 1000]
    - [non_expert_demos, 1028.806988, 77085.55961, 1000]
    - [non_expert_demos, 1031.115207, 112903.3392, 1000]
    - [non_expert_demos, 875.0306982, 60937.55565, 1000]
    - [non_expert_demos, 887.1259189, 67223.45, 1000]
    - [non_expert_demos, 1163.803653, 84599.43748, 1000]
    - [non_expert_demos, 883.1051273, 77473.85791, 1000]
    - [non_expert_demos, 804.2867271, 62463.91047, 1000]
    - [non_expert_demos, 522.3901396, 71130.30615, 1000]
    - [non_expert_demos, 228.4655711, 63037.9797, 1000]
    - [non_expert_demos, 83.27403145, 58465.42123, 1000]
    - [non_expert_demos, 183.4977151, 54911.01663, 1000]
    - [non_expert_demos, 865.8041401, 65496.82427, 1000]
    - [non_expert_demos, 924.2214697, 62443.56151, 1000]
    - [non_expert_demos, 443.7344638, 74026.97569, 1000]
    - [non_expert_demos, 219.4157856, 57152.04221, 1000]
    - [non_expert_demos, 722.5765014, 60681.14185, 1000]
    - [non_expert_demos, 821.9534999, 91447.30642, 1000]
    - [non_expert_demos, 995.8941649, 72058.60553, 1000]
    - [non_expert_demos, 917.2041509, 71196.96157, 1000]
    - [non_expert_demos, 1038.934101, 83179.77323, 1000]
    - [non_expert_demos, 1173.567872, 78186.77183, 1000]
    - [non_expert_demos, 543.2635738, 59573.95742, 1000]
    - [non_expert_demos, 914.2767352, 75768.51791, 1000]
    - [non_expert_demos, 817.162339, 82845.54235, 1000]
    - [non_expert_demos, 1190.050936, 85296.81618, 1000]
    - [non_expert_demos, 761.1889444, 83493.30914, 1000]
    - [learner_rollouts, 3066.520076, 235953.1066, 1000]
    - [learner_rollouts, 809.8248182, 122316.4222, 1000]
    - [learner_rollouts, 2105.484774, 182831.5706, 1000]
    - [learner_rollouts, 84.50721093, 54168.28403, 1000]
    - [learner_rollouts, 2923.044213, 223088.6569, 1000]
    - [learner_rollouts, 3150.750117, 242581.688, 1000]
    - [learner_rollouts, 2927.038135, 224981.1905, 1000]
    - [learner_rollouts, 2461.908983, 200238.7454, 1000]
    - [learner_rollouts, 2316.443105, 204042.6216, 1000]
    - [learner_rollouts, 3517.094805, 254127.5694, 1000]
    - [learner_rollouts, 3493.798683, 257829.5989, 1000]
    - [learner_rollouts, 938.2908212, 95384.52923, 1000]
    - [learner_rollouts, 3002.157931, 223914.5643, 1000]
    - [learner_rollouts, 3219.14857, 242730.3825, 1000]
    - [learner_rollouts, 306.7881056, 69524.27829, 1000]
    - [learner_rollouts, 1475.30437, 157134.3258, 1000]
    - [learner_rollouts, 3401.396806, 251048.1969, 1000]
    - [learner_rollouts, 2718.569635, 215707.2931, 1000]
    - [learner_rollouts, -176.069185, 16931.15191, 1000]
    - [learner_rollouts, 312.1087315, 67148.89692, 1000]
    - [learner_rollouts, -10.67732701, 59061.29874, 1000]
    - [learner_rollouts, 2915.958615, 224894.5521, 1000]
    - [learner_rollouts, 2804.991495, 224347.8535, 1000]
    - [learner_rollouts, 3075.91013, 239823.0136, 1000]
    - [learner_rollouts, 3598.001712, 257279.0394, 1000]
    - [learner_rollouts, 2751.540662, 221510.6252, 1000]
    - [learner_rollouts, 2209.282974, 192144.9816, 1000]
    - [learner_rollouts, 95.97275677, 21396.56807, 1000]
    - [learner_rollouts, 3212.769014, 243778.2584, 1000]
    - [learner_rollouts, 3349.69307, 241736.6255, 1000]
    - [learner_rollouts, 2943.380023, 230786.459, 1000]
    - [learner_rollouts, 2438.695056, 205436.7197, 1000]
    - [learner_rollouts, 3380.963404, 245640.1558, 1000]
    - [learner_rollouts, 3474.912903, 251728.0399, 1000]
    - [learner_rollouts, 2480.556228, 201364.5591, 1000]
    - [learner_rollouts, 1247.452966, 135662.5826, 1000]
    - [learner_rollouts, 1351.135179, 144622.6693, 1000]
    - [learner_rollouts, 3305.454225, 244226.7669, 1000]
    - [learner_rollouts, 2862.667181, 216492.756, 1000]
    - [learner_rollouts, 1067.437353, 141473.3941, 1000]
    - [learner_rollouts, 2440.000672, 202351.6974, 1000]
    - [learner_rollouts, 3432.276246, 253132.5803, 1000]
    - [learner_rollouts, 3270.393346, 244446.8647, 1000]
    - [learner_rollouts, 3238.386725, 238952.3942, 1000]
    - [learner_rollouts, 156.9121746, 47207.87376, 1000]
    - [learner_rollouts, 2641.701951, 219010.0725, 1000]
    - [learner_rollouts, 3103.683791, 233766.834, 1000]
    - [learner_rollouts, 2220.208595, 188686.6459, 1000]
    - [learner_rollouts, 3186.726203, 237392.1494, 1000]
    - [learner_rollouts, 3100.37568, 236006.2759, 1000]
wasserstein:
  w1: 0.8772078997
  w2: 0.9338597265
  states_per_set: 1000
  expert_states_available: 139000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 11.18907155

# treward evaluate --reward runs/w2_long_ext_induction_trajectory_seed1/reward.yaml --policy runs/w2_long_ext_induction_trajectory_seed1/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 236.6*rootx_vel + 5.015*rootz_vel - 3.556*rooty_vel + 75.64*rootx_vel*rootz_vel + 6.115*rootx_vel*rooty_vel + 140.1*rootz_vel*rooty_vel + 706.7*rootx_vel*rootz_vel*rooty_vel - 15.52*foot_left_joint - 209.6*foot_left_joint*rootx_vel + 171.6*rootz - 3.019*thigh_joint_vel + 7.656*foot_left_joint_vel - 4.764*rootz*thigh_joint_vel + 22.36*rootz*foot_left_joint_vel - 25.3*thigh_joint_vel*foot_left_joint_vel - 70.8*rootz*thigh_joint_vel*foot_left_joint_vel + 217.1*foot_left_joint^2 + 175.8*foot_joint^2 + 1228*rootz^2*rooty + 525.5*rootz_vel^2 - 13.01*rootz*leg_joint_vel*foot_left_joint_vel + 7538*rooty*rootx_vel^2 - 16.61*foot_left_joint*foot_left_joint_vel - 156.9*thigh_left_joint*rooty_vel*thigh_joint_vel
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
  policy_file: runs/w2_long_ext_induction_trajectory_seed1/policy.bin
  pooled:
    episodes: 5
    return_mean: 1693.859156
    return_std: 922.446607
    mean_x_velocity: 0.9401296496
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 1693.859156
        return_std: 922.446607
        mean_x_velocity: 0.9401296496
        mean_length: 1000
        returns: [2263.601597, 1629.603103, 2672.473749, 1917.945054, -14.32772272]
        x_velocities: [1.266713468, 1.036931175, 1.6756832, 0.9211319761, -0.1998115706]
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
return_ratio: 0.4508049605
learned_return_gap: 59349.27949
correlation:
  pearson: 0.9540021143
  pearson_without_learner: 0.9648586232
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 208193.186, 1000]
    - [expert_policy_rollouts, 4050.522506, 209048.0014, 1000]
    - [expert_policy_rollouts, 4010.569142, 210344.4434, 1000]
    - [expert_policy_rollouts, 4047.351904, 209596.7264, 1000]
    - [expert_policy_rollouts, 328.8863782, 82248.07338, 1000]
    - [expert_policy_rollouts, 3809.318722, 206425.1209, 1000]
    - [expert_policy_rollouts, 3953.900277, 207221.4025, 1000]
    - [expert_policy_rollouts, 4059.816216, 210231.5322, 1000]
    - [expert_policy_rollouts, 3920.216514, 206379.4559, 1000]
    - [expert_policy_rollouts, -2.757472406, 72875.07275, 1000]
    - [expert_policy_rollouts, 4013.680264, 210430.9498, 1000]
    - [expert_policy_rollouts, 3974.038183, 208159.4237, 1000]
    - [expert_policy_rollouts, 4011.498884, 208708.6263, 1000]
    - [expert_policy_rollouts, 3944.35213, 207922.2756, 1000]
    - [expert_policy_rollouts, 3895.089067, 202977.6544, 1000]
    - [expert_policy_rollouts, 3852.025176, 207551.9217, 1000]
    - [expert_policy_rollouts, 3985.930231, 209708.2861, 1000]
    - [expert_policy_rollouts, 3933.24386, 204932.0025, 1000]
    - [expert_policy_rollouts, 3948.465411, 206252.7669, 1000]
    - [expert_policy_rollouts, 122.7382898, 69653.57795, 1000]
    - [expert_policy_rollouts, 3961.050537, 209536.9071, 1000]
    - [expert_policy_rollouts, 3967.605994, 209578.4989, 1000]
    - [expert_policy_rollouts, 4025.30083, 210422.1646, 1000]
    - [expert_policy_rollouts, 4038.710449, 211499.2685, 1000]
    - [expert_policy_rollouts, 3841.864613, 206028.7851, 1000]
    - [expert_policy_rollouts, 3983.674712, 209629.2597, 1000]
    - [expert_policy_rollouts, 3308.229192, 183006.111, 1000]
    - [expert_policy_rollouts, 219.944023, 76524.98125, 1000]
    - [expert_policy_rollouts, 3982.719011, 209125.0703, 1000]
    - [expert_policy_rollouts, 3763.879409, 204846.9855, 1000]
    - [expert_policy_rollouts, 3990.146662, 209168.4682, 1000]
    - [expert_policy_rollouts, 90.78321268, 71993.47852, 1000]
    - [expert_policy_rollouts, 3975.686563, 207998.0166, 1000]
    - [expert_policy_rollouts, 3939.644988, 208465.413, 1000]
    - [expert_policy_rollouts, 4021.606339, 209666.555, 1000]
    - [expert_policy_rollouts, 3863.536949, 206897.1646, 1000]
    - [expert_policy_rollouts, 3887.758608, 207101.5129, 1000]
    - [expert_policy_rollouts, 4052.26412, 210479.2286, 1000]
    - [expert_policy_rollouts, 3946.702148, 209701.6249, 1000]
    - [expert_policy_rollouts, 4035.719208, 210718.7908, 1000]
    - [expert_policy_rollouts, 4089.728085, 211945.1869, 1000]
    - [expert_policy_rollouts, 4035.218804, 209572.3263, 1000]
    - [expert_policy_rollouts, 4031.727799, 209757.7075, 1000]
    - [expert_policy_rollouts, 4036.115469, 209994.1461, 1000]
    - [expert_policy_rollouts, 3646.560069, 197320.3352, 1000]
    - [expert_policy_rollouts, 3977.885922, 209665.8581, 1000]
    - [expert_policy_rollouts, 4031.24677, 210240.209, 1000]
    - [expert_policy_rollouts, 3952.984449, 209209.1927, 1000]
    - [expert_policy_rollouts, 4007.579286, 210981.7362, 1000]
    - [expert_policy_rollouts, 3952.079269, 207746.3091, 1000]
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
    - [learner_rollouts, -238.3724022, 50731.7605, 1000]
    - [learner_rollouts, 251.967756, 81673.75356, 1000]
    - [learner_rollouts, 1696.736469, 157352.302, 1000]
    - [learner_rollouts, 2275.738821, 170107.0519, 1000]
    - [learner_rollouts, 2068.982976, 166544.0271, 1000]
    - [learner_rollouts, 2412.535887, 172608.9557, 1000]
    - [learner_rollouts, 2441.903617, 175350.0789, 1000]
    - [learner_rollouts, 2368.747805, 172762.8087, 1000]
    - [learner_rollouts, 2262.07679, 167326.8947, 1000]
    - [learner_rollouts, 2503.719088, 174088.1534, 1000]
    - [learner_rollouts, 2263.904619, 169117.4084, 1000]
    - [learner_rollouts, 2062.983175, 168132.8506, 1000]
    - [learner_rollouts, 2179.74527, 167144.465, 1000]
    - [learner_rollouts, 2601.990214, 173958.7518, 1000]
    - [learner_rollouts, 2231.177054, 163247.3748, 1000]
    - [learner_rollouts, 2402.81909, 168189.989, 1000]
    - [learner_rollouts, 2206.275157, 169111.6637, 1000]
    - [learner_rollouts, 2312.810321, 168785.9134, 1000]
    - [learner_rollouts, 2388.438715, 172496.8908, 1000]
    - [learner_rollouts, 2401.873022, 173128.0439, 1000]
    - [learner_rollouts, 2273.813985, 169839.8698, 1000]
    - [learner_rollouts, -54.69510608, 63729.44362, 1000]
    - [learner_rollouts, -68.70550186, 62002.72221, 1000]
    - [learner_rollouts, 1901.647082, 155739.2002, 1000]
    - [learner_rollouts, 2378.943058, 171204.3958, 1000]
    - [learner_rollouts, 2492.413193, 174670.9044, 1000]
    - [learner_rollouts, 2324.864201, 171265.1363, 1000]
    - [learner_rollouts, 2202.169376, 171706.904, 1000]
    - [learner_rollouts, 1868.878649, 156838.5473, 1000]
    - [learner_rollouts, 2276.546763, 169507.2413, 1000]
    - [learner_rollouts, 2555.383375, 175340.2181, 1000]
    - [learner_rollouts, 1791.345634, 162048.6324, 1000]
    - [learner_rollouts, 2139.532927, 168382.7866, 1000]
    - [learner_rollouts, 1903.955298, 151016.3971, 1000]
    - [learner_rollouts, 1890.506501, 166111.1462, 1000]
    - [learner_rollouts, 2402.921634, 175839.6736, 1000]
    - [learner_rollouts, 2456.218445, 175907.5097, 1000]
    - [learner_rollouts, 2216.881243, 166646.7289, 1000]
    - [learner_rollouts, 2021.11915, 163931.6022, 1000]
    - [learner_rollouts, 2077.143406, 160677.8367, 1000]
    - [learner_rollouts, 2209.162233, 164813.3915, 1000]
    - [learner_rollouts, 2084.987479, 166078.8973, 1000]
    - [learner_rollouts, 2370.212947, 172223.591, 1000]
    - [learner_rollouts, 2358.831889, 173115.6353, 1000]
    - [learner_rollouts, 1955.895184, 157681.2193, 1000]
    - [learner_rollouts, 2235.556995, 168844.5476, 1000]
    - [learner_rollouts, 2247.204729, 168591.6207, 1000]
    - [learner_rollouts, 2560.334611, 177287.3894, 1000]
    - [learner_rollouts, 2232.416138, 167427.6218, 1000]
    - [learner_rollouts, 2251.809654, 167539.1969, 1000]
wasserstein:
  w1: 0.756437652
  w2: 0.8517751395
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 16.16704836

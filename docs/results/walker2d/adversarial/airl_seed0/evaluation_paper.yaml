# treward evaluate --reward runs/walker_airl_s0/discriminator.bin --policy runs/walker_airl_s0/policy.bin --bag walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: AIRL f(s, s') = g(s) + 0.99 h(s') - h(s), g and h MLPs 17-64-64-1, recovered reward g(s), 10754 parameters
reward_parameters: 10754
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
  policy_file: runs/walker_airl_s0/policy.bin
  pooled:
    episodes: 5
    return_mean: -81.27494691
    return_std: 55.75110074
    mean_x_velocity: -0.08194357891
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: -81.27494691
        return_std: 55.75110074
        mean_x_velocity: -0.08194357891
        mean_length: 1000
        returns: [-110.4747883, -41.47951786, -113.0765318, 6.361912134, -147.7058086]
        x_velocities: [-0.1113365759, -0.04226758589, -0.1138369548, 0.005546027378, -0.1478228053]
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
return_ratio: -0.02163057601
correlation:
  pearson: 0.3948655907
  pearson_without_learner: 0.4144512139
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of the AIRL recovered reward g(s)
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, -5295.848943, 1000]
    - [expert_policy_rollouts, 4050.522506, -6124.048269, 1000]
    - [expert_policy_rollouts, 4010.569142, -5651.224255, 1000]
    - [expert_policy_rollouts, 4047.351904, -5514.960776, 1000]
    - [expert_policy_rollouts, 328.8863782, 4441.338752, 1000]
    - [expert_policy_rollouts, 3809.318722, -10246.81855, 1000]
    - [expert_policy_rollouts, 3953.900277, -7469.366819, 1000]
    - [expert_policy_rollouts, 4059.816216, -4004.521481, 1000]
    - [expert_policy_rollouts, 3920.216514, -3931.24143, 1000]
    - [expert_policy_rollouts, -2.757472406, 7550.713639, 1000]
    - [expert_policy_rollouts, 4013.680264, -5325.690832, 1000]
    - [expert_policy_rollouts, 3974.038183, -4299.410226, 1000]
    - [expert_policy_rollouts, 4011.498884, -6661.339836, 1000]
    - [expert_policy_rollouts, 3944.35213, -3280.876051, 1000]
    - [expert_policy_rollouts, 3895.089067, -4185.250781, 1000]
    - [expert_policy_rollouts, 3852.025176, -3897.417827, 1000]
    - [expert_policy_rollouts, 3985.930231, -5260.28481, 1000]
    - [expert_policy_rollouts, 3933.24386, -5759.063338, 1000]
    - [expert_policy_rollouts, 3948.465411, -7936.240813, 1000]
    - [expert_policy_rollouts, 122.7382898, 7711.753228, 1000]
    - [expert_policy_rollouts, 3961.050537, -5662.636255, 1000]
    - [expert_policy_rollouts, 3967.605994, -5688.553001, 1000]
    - [expert_policy_rollouts, 4025.30083, -5149.567267, 1000]
    - [expert_policy_rollouts, 4038.710449, -5761.583948, 1000]
    - [expert_policy_rollouts, 3841.864613, -7337.477891, 1000]
    - [expert_policy_rollouts, 3983.674712, -6697.697542, 1000]
    - [expert_policy_rollouts, 3308.229192, -8603.002798, 1000]
    - [expert_policy_rollouts, 219.944023, 5515.089018, 1000]
    - [expert_policy_rollouts, 3982.719011, -5038.375478, 1000]
    - [expert_policy_rollouts, 3763.879409, -8637.437037, 1000]
    - [expert_policy_rollouts, 3990.146662, -3414.242201, 1000]
    - [expert_policy_rollouts, 90.78321268, 6990.004581, 1000]
    - [expert_policy_rollouts, 3975.686563, -6447.039852, 1000]
    - [expert_policy_rollouts, 3939.644988, -5759.310971, 1000]
    - [expert_policy_rollouts, 4021.606339, -6756.428756, 1000]
    - [expert_policy_rollouts, 3863.536949, -12022.29922, 1000]
    - [expert_policy_rollouts, 3887.758608, -6434.125376, 1000]
    - [expert_policy_rollouts, 4052.26412, -2953.220744, 1000]
    - [expert_policy_rollouts, 3946.702148, -5142.739115, 1000]
    - [expert_policy_rollouts, 4035.719208, -4126.182216, 1000]
    - [expert_policy_rollouts, 4089.728085, -3452.698969, 1000]
    - [expert_policy_rollouts, 4035.218804, -7001.822421, 1000]
    - [expert_policy_rollouts, 4031.727799, -4211.140137, 1000]
    - [expert_policy_rollouts, 4036.115469, -4381.00428, 1000]
    - [expert_policy_rollouts, 3646.560069, -14134.79934, 1000]
    - [expert_policy_rollouts, 3977.885922, -5079.394348, 1000]
    - [expert_policy_rollouts, 4031.24677, -5828.659656, 1000]
    - [expert_policy_rollouts, 3952.984449, -5680.1279, 1000]
    - [expert_policy_rollouts, 4007.579286, -4612.943699, 1000]
    - [expert_policy_rollouts, 3952.079269, -5192.720465, 1000]
    - [non_expert_demos, 1120.359104, -20461.6776, 1000]
    - [non_expert_demos, 278.0873761, -23800.72447, 1000]
    - [non_expert_demos, 943.4826739, -177592.8852, 1000]
    - [non_expert_demos, 1664.709049, -45132.14003, 1000]
    - [non_expert_demos, 904.8202862, -15262.03061, 1000]
    - [non_expert_demos, 703.5976451, -23586.32358, 1000]
    - [non_expert_demos, 57.64397279, -164890.4299, 1000]
    - [non_expert_demos, 1178.809541, -41594.13893, 1000]
    - [non_expert_demos, 983.7467352, -171846.7063, 1000]
    - [non_expert_demos, 159.695959, -32891.55141, 1000]
    - [non_expert_demos, 854.2715026, -30422.17558, 1000]
    - [non_expert_demos, 1263.081185, -130265.2022, 1000]
    - [non_expert_demos, 790.5053699, -26621.61796, 1000]
    - [non_expert_demos, 864.2927702, -36459.2628, 1000]
    - [non_expert_demos, 680.0138701, -32796.60415, 1000]
    - [non_expert_demos, 1306.722745, -54289.28561, 1000]
    - [non_expert_demos, 831.3384096, -191953.2356, 1000]
    - [non_expert_demos, 1011.817843, -20776.22151, 1000]
    - [non_expert_demos, 976.5769086, -27408.48617, 1000]
    - [non_expert_demos, 1313.924461, -186259.4798, 1000]
    - [non_expert_demos, 950.5543833, -54867.98883, 1000]
    - [non_expert_demos, 886.2406551, -44860.61263, 1000]
    - [non_expert_demos, 909.4759795, -63086.8916, 1000]
    - [non_expert_demos, 694.931311, -26616.95976, 1000]
    - [non_expert_demos, 1028.806988, -20334.75998, 1000]
    - [non_expert_demos, 1031.115207, -30219.07308, 1000]
    - [non_expert_demos, 875.0306982, -26086.40274, 1000]
    - [non_expert_demos, 887.1259189, -48587.43555, 1000]
    - [non_expert_demos, 1163.803653, -77180.19818, 1000]
    - [non_expert_demos, 883.1051273, -14460.88227, 1000]
    - [non_expert_demos, 804.2867271, -9756.999474, 1000]
    - [non_expert_demos, 522.3901396, -37417.40617, 1000]
    - [non_expert_demos, 228.4655711, -28445.26683, 1000]
    - [non_expert_demos, 83.27403145, -24487.47933, 1000]
    - [non_expert_demos, 183.4977151, -20675.9632, 1000]
    - [non_expert_demos, 865.8041401, -15845.6268, 1000]
    - [non_expert_demos, 924.2214697, -15869.51669, 1000]
    - [non_expert_demos, 443.7344638, -28230.53908, 1000]
    - [non_expert_demos, 219.4157856, -24769.11112, 1000]
    - [non_expert_demos, 722.5765014, -28024.52546, 1000]
    - [non_expert_demos, 821.9534999, -138932.2989, 1000]
    - [non_expert_demos, 995.8941649, -22622.78238, 1000]
    - [non_expert_demos, 917.2041509, -12357.70013, 1000]
    - [non_expert_demos, 1038.934101, -19472.95042, 1000]
    - [non_expert_demos, 1173.567872, -25753.97194, 1000]
    - [non_expert_demos, 543.2635738, -19941.89044, 1000]
    - [non_expert_demos, 914.2767352, -25992.35956, 1000]
    - [non_expert_demos, 817.162339, -84307.66995, 1000]
    - [non_expert_demos, 1190.050936, -21339.12137, 1000]
    - [non_expert_demos, 761.1889444, -36451.00461, 1000]
    - [learner_rollouts, -78.21521883, -23107.37254, 1000]
    - [learner_rollouts, -76.49874724, -17578.29806, 1000]
    - [learner_rollouts, -144.0911343, -33520.93729, 1000]
    - [learner_rollouts, -132.1054902, -239608.8063, 1000]
    - [learner_rollouts, -232.57562, -32222.62609, 1000]
    - [learner_rollouts, -107.6320401, -26583.55425, 1000]
    - [learner_rollouts, -114.5999032, -183538.1193, 1000]
    - [learner_rollouts, -92.95341436, -18240.16276, 1000]
    - [learner_rollouts, -140.8077643, -227049.6998, 1000]
    - [learner_rollouts, -39.7559888, -18431.30889, 1000]
    - [learner_rollouts, -200.4712296, -23152.95103, 1000]
    - [learner_rollouts, -136.5271037, -24344.0012, 1000]
    - [learner_rollouts, -94.28794746, -25522.63138, 1000]
    - [learner_rollouts, -105.9896745, -237845.0929, 1000]
    - [learner_rollouts, -108.736945, -17786.44152, 1000]
    - [learner_rollouts, -22.2594432, -258581.1846, 1000]
    - [learner_rollouts, -112.3023191, -17524.66375, 1000]
    - [learner_rollouts, -71.44097601, -19713.39809, 1000]
    - [learner_rollouts, -148.2684028, -17265.12117, 1000]
    - [learner_rollouts, -113.8924211, -236209.9357, 1000]
    - [learner_rollouts, -137.4796482, -26861.40312, 1000]
    - [learner_rollouts, -131.6293239, -244093.4455, 1000]
    - [learner_rollouts, -27.63683501, -254907.7291, 1000]
    - [learner_rollouts, -120.4317, -26167.16343, 1000]
    - [learner_rollouts, -128.0851675, -37209.73133, 1000]
    - [learner_rollouts, -66.01841934, -18229.22418, 1000]
    - [learner_rollouts, -91.9686228, -18267.51051, 1000]
    - [learner_rollouts, -165.1700699, -18120.55523, 1000]
    - [learner_rollouts, -109.0479711, -246584.8122, 1000]
    - [learner_rollouts, -141.5014433, -26539.84126, 1000]
    - [learner_rollouts, -38.55436312, -18049.69376, 1000]
    - [learner_rollouts, -213.5340391, -29006.7319, 1000]
    - [learner_rollouts, -164.7788282, -236039.742, 1000]
    - [learner_rollouts, -82.8158113, -27319.576, 1000]
    - [learner_rollouts, -108.4762491, -19409.98224, 1000]
    - [learner_rollouts, -76.96302073, -28836.49863, 1000]
    - [learner_rollouts, -79.76788077, -244061.8818, 1000]
    - [learner_rollouts, -67.23725899, -19436.21749, 1000]
    - [learner_rollouts, -146.5498297, -28121.65664, 1000]
    - [learner_rollouts, -154.6430707, -29349.24935, 1000]
    - [learner_rollouts, -49.18724723, -17732.20475, 1000]
    - [learner_rollouts, -121.6009302, -35591.07374, 1000]
    - [learner_rollouts, -89.52251289, -24722.57907, 1000]
    - [learner_rollouts, -13.64859037, -257268.4466, 1000]
    - [learner_rollouts, -45.24803057, -38327.48438, 1000]
    - [learner_rollouts, -114.7703182, -28587.62405, 1000]
    - [learner_rollouts, -123.7665517, -242470.6681, 1000]
    - [learner_rollouts, -117.5887412, -33248.86048, 1000]
    - [learner_rollouts, -67.90495601, -17757.22409, 1000]
    - [learner_rollouts, -94.23483737, -235951.598, 1000]
wasserstein:
  w1: 11.8925544
  w2: 12.03006394
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std (the discriminator's standardisation)
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 12.53642505

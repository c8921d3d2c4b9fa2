# treward evaluate --reward runs/w2_induction_trajectory_seed0/reward.yaml --policy runs/w2_induction_trajectory_seed0/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 167.5*rootx_vel + 4.384*rootz_vel - 1.902*rooty_vel + 42.95*rootx_vel*rootz_vel - 1.577*rootx_vel*rooty_vel + 78.4*rootz_vel*rooty_vel + 454*rootx_vel*rootz_vel*rooty_vel - 12.76*foot_left_joint - 149.2*foot_left_joint*rootx_vel + 129.1*rootz - 1.677*thigh_joint_vel + 4.397*foot_left_joint_vel - 2.156*rootz*thigh_joint_vel + 12.64*rootz*foot_left_joint_vel - 15.03*thigh_joint_vel*foot_left_joint_vel - 41.81*rootz*thigh_joint_vel*foot_left_joint_vel + 140.5*foot_left_joint^2 + 125.8*foot_joint^2 + 1104*rootz^2*rooty + 26.02*foot_joint*foot_left_joint*foot_left_joint_vel + 297.7*rootz_vel^2 + 4363*rooty*rootx_vel^2 - 6.727*foot_left_joint*foot_left_joint_vel - 78*thigh_left_joint*rooty_vel*thigh_joint_vel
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
  policy_file: runs/w2_induction_trajectory_seed0/policy.bin
  pooled:
    episodes: 5
    return_mean: 1744.83282
    return_std: 683.9360628
    mean_x_velocity: 1.003570956
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 1744.83282
        return_std: 683.9360628
        mean_x_velocity: 1.003570956
        mean_length: 1000
        returns: [2492.928819, 2298.244888, 1306.081368, 1987.343533, 639.5654924]
        x_velocities: [1.496188294, 1.312554743, 0.8165889667, 0.9904868995, 0.4020358757]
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
return_ratio: 0.4643711302
correlation:
  pearson: 0.9609338293
  pearson_without_learner: 0.9696286167
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 148590.9292, 1000]
    - [expert_policy_rollouts, 4050.522506, 149211.4184, 1000]
    - [expert_policy_rollouts, 4010.569142, 150154.1363, 1000]
    - [expert_policy_rollouts, 4047.351904, 149586.1273, 1000]
    - [expert_policy_rollouts, 328.8863782, 56901.45079, 1000]
    - [expert_policy_rollouts, 3809.318722, 147460.7397, 1000]
    - [expert_policy_rollouts, 3953.900277, 148047.4644, 1000]
    - [expert_policy_rollouts, 4059.816216, 150048.6542, 1000]
    - [expert_policy_rollouts, 3920.216514, 147304.8165, 1000]
    - [expert_policy_rollouts, -2.757472406, 51162.5486, 1000]
    - [expert_policy_rollouts, 4013.680264, 150225.598, 1000]
    - [expert_policy_rollouts, 3974.038183, 148464.6078, 1000]
    - [expert_policy_rollouts, 4011.498884, 149009.0363, 1000]
    - [expert_policy_rollouts, 3944.35213, 148273.9988, 1000]
    - [expert_policy_rollouts, 3895.089067, 144644.1024, 1000]
    - [expert_policy_rollouts, 3852.025176, 147920.2434, 1000]
    - [expert_policy_rollouts, 3985.930231, 149706.0987, 1000]
    - [expert_policy_rollouts, 3933.24386, 146052.0547, 1000]
    - [expert_policy_rollouts, 3948.465411, 147360.0114, 1000]
    - [expert_policy_rollouts, 122.7382898, 49066.60084, 1000]
    - [expert_policy_rollouts, 3961.050537, 149580.5721, 1000]
    - [expert_policy_rollouts, 3967.605994, 149413.4426, 1000]
    - [expert_policy_rollouts, 4025.30083, 150177.3415, 1000]
    - [expert_policy_rollouts, 4038.710449, 150721.3693, 1000]
    - [expert_policy_rollouts, 3841.864613, 147079.7867, 1000]
    - [expert_policy_rollouts, 3983.674712, 149690.8986, 1000]
    - [expert_policy_rollouts, 3308.229192, 130342.7219, 1000]
    - [expert_policy_rollouts, 219.944023, 54079.23311, 1000]
    - [expert_policy_rollouts, 3982.719011, 149216.7173, 1000]
    - [expert_policy_rollouts, 3763.879409, 146134.0568, 1000]
    - [expert_policy_rollouts, 3990.146662, 149151.0794, 1000]
    - [expert_policy_rollouts, 90.78321268, 50829.17836, 1000]
    - [expert_policy_rollouts, 3975.686563, 148427.9594, 1000]
    - [expert_policy_rollouts, 3939.644988, 148612.3466, 1000]
    - [expert_policy_rollouts, 4021.606339, 149679.6058, 1000]
    - [expert_policy_rollouts, 3863.536949, 147703.0299, 1000]
    - [expert_policy_rollouts, 3887.758608, 147711.2851, 1000]
    - [expert_policy_rollouts, 4052.26412, 150170.9004, 1000]
    - [expert_policy_rollouts, 3946.702148, 149502.29, 1000]
    - [expert_policy_rollouts, 4035.719208, 150335.5395, 1000]
    - [expert_policy_rollouts, 4089.728085, 151098.3018, 1000]
    - [expert_policy_rollouts, 4035.218804, 149586.3279, 1000]
    - [expert_policy_rollouts, 4031.727799, 149706.1638, 1000]
    - [expert_policy_rollouts, 4036.115469, 149890.3462, 1000]
    - [expert_policy_rollouts, 3646.560069, 140911.164, 1000]
    - [expert_policy_rollouts, 3977.885922, 149561.8563, 1000]
    - [expert_policy_rollouts, 4031.24677, 149942.8333, 1000]
    - [expert_policy_rollouts, 3952.984449, 149376.7273, 1000]
    - [expert_policy_rollouts, 4007.579286, 150414.3697, 1000]
    - [expert_policy_rollouts, 3952.079269, 148301.1328, 1000]
    - [non_expert_demos, 1120.359104, 75877.94198, 1000]
    - [non_expert_demos, 278.0873761, 53352.09338, 1000]
    - [non_expert_demos, 943.4826739, 112541.8936, 1000]
    - [non_expert_demos, 1664.709049, 94562.85623, 1000]
    - [non_expert_demos, 904.8202862, 66717.69491, 1000]
    - [non_expert_demos, 703.5976451, 62628.38275, 1000]
    - [non_expert_demos, 57.64397279, 38063.93607, 1000]
    - [non_expert_demos, 1178.809541, 80809.95438, 1000]
    - [non_expert_demos, 983.7467352, 116005.5204, 1000]
    - [non_expert_demos, 159.695959, 51412.19156, 1000]
    - [non_expert_demos, 854.2715026, 71303.88093, 1000]
    - [non_expert_demos, 1263.081185, 109955.3965, 1000]
    - [non_expert_demos, 790.5053699, 66907.90692, 1000]
    - [non_expert_demos, 864.2927702, 62377.68145, 1000]
    - [non_expert_demos, 680.0138701, 59360.83977, 1000]
    - [non_expert_demos, 1306.722745, 88162.44544, 1000]
    - [non_expert_demos, 831.3384096, 109444.341, 1000]
    - [non_expert_demos, 1011.817843, 69538.96855, 1000]
    - [non_expert_demos, 976.5769086, 67391.16091, 1000]
    - [non_expert_demos, 1313.924461, 120181.8026, 1000]
    - [non_expert_demos, 950.5543833, 81690.18173, 1000]
    - [non_expert_demos, 886.2406551, 75174.77267, 1000]
    - [non_expert_demos, 909.4759795, 84197.60626, 1000]
    - [non_expert_demos, 694.931311, 64763.15692, 1000]
    - [non_expert_demos, 1028.806988, 72333.56284, 1000]
    - [non_expert_demos, 1031.115207, 82938.43231, 1000]
    - [non_expert_demos, 875.0306982, 65136.58397, 1000]
    - [non_expert_demos, 887.1259189, 71359.00689, 1000]
    - [non_expert_demos, 1163.803653, 100696.875, 1000]
    - [non_expert_demos, 883.1051273, 67695.65793, 1000]
    - [non_expert_demos, 804.2867271, 65270.34517, 1000]
    - [non_expert_demos, 522.3901396, 63810.05396, 1000]
    - [non_expert_demos, 228.4655711, 55948.45259, 1000]
    - [non_expert_demos, 83.27403145, 52848.76247, 1000]
    - [non_expert_demos, 183.4977151, 50839.84067, 1000]
    - [non_expert_demos, 865.8041401, 67784.35923, 1000]
    - [non_expert_demos, 924.2214697, 63958.2241, 1000]
    - [non_expert_demos, 443.7344638, 61358.88196, 1000]
    - [non_expert_demos, 219.4157856, 53348.49789, 1000]
    - [non_expert_demos, 722.5765014, 64035.39803, 1000]
    - [non_expert_demos, 821.9534999, 99998.83428, 1000]
    - [non_expert_demos, 995.8941649, 65708.42881, 1000]
    - [non_expert_demos, 917.2041509, 70882.91458, 1000]
    - [non_expert_demos, 1038.934101, 70814.60327, 1000]
    - [non_expert_demos, 1173.567872, 72280.95529, 1000]
    - [non_expert_demos, 543.2635738, 62107.38661, 1000]
    - [non_expert_demos, 914.2767352, 70899.03944, 1000]
    - [non_expert_demos, 817.162339, 92310.944, 1000]
    - [non_expert_demos, 1190.050936, 73673.26365, 1000]
    - [non_expert_demos, 761.1889444, 69293.99806, 1000]
    - [learner_rollouts, 478.0155134, 58952.23561, 1000]
    - [learner_rollouts, 2414.027807, 119203.6982, 1000]
    - [learner_rollouts, 1395.183781, 93197.12278, 1000]
    - [learner_rollouts, 2258.323851, 119226.9283, 1000]
    - [learner_rollouts, 2465.532607, 121814.8335, 1000]
    - [learner_rollouts, 468.6623878, 56761.70419, 1000]
    - [learner_rollouts, 2111.203701, 115677.3529, 1000]
    - [learner_rollouts, 2599.310243, 124615.649, 1000]
    - [learner_rollouts, 1927.65967, 112270.5104, 1000]
    - [learner_rollouts, 1843.089792, 111878.6661, 1000]
    - [learner_rollouts, 1904.726774, 105486.1698, 1000]
    - [learner_rollouts, 2598.958498, 124448.7859, 1000]
    - [learner_rollouts, 2342.726598, 120271.2707, 1000]
    - [learner_rollouts, 2389.880078, 120550.6862, 1000]
    - [learner_rollouts, 1898.570017, 113880.9106, 1000]
    - [learner_rollouts, 980.8120924, 74409.6794, 1000]
    - [learner_rollouts, 233.2873109, 68802.73973, 1000]
    - [learner_rollouts, 2378.493911, 119434.6448, 1000]
    - [learner_rollouts, 2381.686275, 120307.5318, 1000]
    - [learner_rollouts, 303.6499281, 50858.68993, 1000]
    - [learner_rollouts, 2163.310303, 109342.5796, 1000]
    - [learner_rollouts, 2271.386262, 119206.6797, 1000]
    - [learner_rollouts, 2364.174424, 121169.7553, 1000]
    - [learner_rollouts, 1890.080028, 112687.156, 1000]
    - [learner_rollouts, 1979.724935, 114830.9937, 1000]
    - [learner_rollouts, 2130.54362, 116144.3656, 1000]
    - [learner_rollouts, 2472.479662, 122807.3731, 1000]
    - [learner_rollouts, 2269.160492, 113205.7411, 1000]
    - [learner_rollouts, 370.4271387, 54404.49407, 1000]
    - [learner_rollouts, 1653.316794, 96875.80786, 1000]
    - [learner_rollouts, 1292.72655, 98756.67042, 1000]
    - [learner_rollouts, 2046.196569, 114215.1961, 1000]
    - [learner_rollouts, 2336.161018, 120882.9726, 1000]
    - [learner_rollouts, 1881.35601, 115329.0801, 1000]
    - [learner_rollouts, 2219.762603, 116525.6408, 1000]
    - [learner_rollouts, 2423.005804, 122129.369, 1000]
    - [learner_rollouts, 2255.722197, 113813.784, 1000]
    - [learner_rollouts, 2171.804013, 116193.2459, 1000]
    - [learner_rollouts, 2023.44453, 107161.7019, 1000]
    - [learner_rollouts, 2053.647597, 117180.65, 1000]
    - [learner_rollouts, 2068.420029, 115167.6257, 1000]
    - [learner_rollouts, 2066.282709, 117049.6648, 1000]
    - [learner_rollouts, 2457.792559, 123036.5495, 1000]
    - [learner_rollouts, 2187.621405, 117314.5128, 1000]
    - [learner_rollouts, 1524.981957, 107549.2477, 1000]
    - [learner_rollouts, 2490.095163, 122281.0398, 1000]
    - [learner_rollouts, 2109.670502, 115987.141, 1000]
    - [learner_rollouts, 2045.955727, 116173.6782, 1000]
    - [learner_rollouts, 1174.965967, 81042.95492, 1000]
    - [learner_rollouts, 278.6745571, 48960.22537, 1000]
wasserstein:
  w1: 0.7337515791
  w2: 0.8247793373
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 15.32312133

# treward evaluate --reward runs/w2_standard_ant_schedule/reward.yaml --policy runs/w2_standard_ant_schedule/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 175.8*rootx_vel + 3.175*rootz_vel - 1.58*rooty_vel + 45.76*rootx_vel*rootz_vel - 2.012*rootx_vel*rooty_vel + 70.99*rootz_vel*rooty_vel + 473.5*rootx_vel*rootz_vel*rooty_vel - 7.587*foot_left_joint - 158.6*foot_left_joint*rootx_vel + 90.96*rootz - 0.9928*thigh_joint_vel + 4.014*foot_left_joint_vel - 0.1142*rootz*thigh_joint_vel + 11.48*rootz*foot_left_joint_vel - 9.217*thigh_joint_vel*foot_left_joint_vel - 24.57*rootz*thigh_joint_vel*foot_left_joint_vel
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
  policy_file: runs/w2_standard_ant_schedule/policy.bin
  pooled:
    episodes: 5
    return_mean: 776.1931823
    return_std: 366.3709688
    mean_x_velocity: -0.05679807602
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 776.1931823
        return_std: 366.3709688
        mean_x_velocity: -0.05679807602
        mean_length: 1000
        returns: [921.6790323, 967.4292992, 981.9003278, 965.3974288, 44.55982314]
        x_velocities: [-0.07598746204, -0.0300095727, -0.01579936479, -0.03231050785, -0.1298834727]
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
return_ratio: 0.2065766422
learned_return_gap: 46951.5921
correlation:
  pearson: 0.9561635111
  pearson_without_learner: 0.9945255973
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 94035.38775, 1000]
    - [expert_policy_rollouts, 4050.522506, 94755.30883, 1000]
    - [expert_policy_rollouts, 4010.569142, 95112.1264, 1000]
    - [expert_policy_rollouts, 4047.351904, 95056.15346, 1000]
    - [expert_policy_rollouts, 328.8863782, 14073.75384, 1000]
    - [expert_policy_rollouts, 3809.318722, 92635.32889, 1000]
    - [expert_policy_rollouts, 3953.900277, 93749.07233, 1000]
    - [expert_policy_rollouts, 4059.816216, 95645.47291, 1000]
    - [expert_policy_rollouts, 3920.216514, 92571.66676, 1000]
    - [expert_policy_rollouts, -2.757472406, 10466.17531, 1000]
    - [expert_policy_rollouts, 4013.680264, 95271.76591, 1000]
    - [expert_policy_rollouts, 3974.038183, 93639.69291, 1000]
    - [expert_policy_rollouts, 4011.498884, 94918.80552, 1000]
    - [expert_policy_rollouts, 3944.35213, 93598.35707, 1000]
    - [expert_policy_rollouts, 3895.089067, 90468.07522, 1000]
    - [expert_policy_rollouts, 3852.025176, 91973.35677, 1000]
    - [expert_policy_rollouts, 3985.930231, 94437.61745, 1000]
    - [expert_policy_rollouts, 3933.24386, 91718.75968, 1000]
    - [expert_policy_rollouts, 3948.465411, 93318.86643, 1000]
    - [expert_policy_rollouts, 122.7382898, 13474.18896, 1000]
    - [expert_policy_rollouts, 3961.050537, 94317.4346, 1000]
    - [expert_policy_rollouts, 3967.605994, 94508.02822, 1000]
    - [expert_policy_rollouts, 4025.30083, 95016.95965, 1000]
    - [expert_policy_rollouts, 4038.710449, 95186.24554, 1000]
    - [expert_policy_rollouts, 3841.864613, 92398.14166, 1000]
    - [expert_policy_rollouts, 3983.674712, 94704.24196, 1000]
    - [expert_policy_rollouts, 3308.229192, 79133.54166, 1000]
    - [expert_policy_rollouts, 219.944023, 16603.52676, 1000]
    - [expert_policy_rollouts, 3982.719011, 94225.19117, 1000]
    - [expert_policy_rollouts, 3763.879409, 90780.92244, 1000]
    - [expert_policy_rollouts, 3990.146662, 94277.49253, 1000]
    - [expert_policy_rollouts, 90.78321268, 14023.79196, 1000]
    - [expert_policy_rollouts, 3975.686563, 94369.37105, 1000]
    - [expert_policy_rollouts, 3939.644988, 93973.51482, 1000]
    - [expert_policy_rollouts, 4021.606339, 94818.90717, 1000]
    - [expert_policy_rollouts, 3863.536949, 92233.94088, 1000]
    - [expert_policy_rollouts, 3887.758608, 92945.06969, 1000]
    - [expert_policy_rollouts, 4052.26412, 95073.3969, 1000]
    - [expert_policy_rollouts, 3946.702148, 94142.17825, 1000]
    - [expert_policy_rollouts, 4035.719208, 95398.17281, 1000]
    - [expert_policy_rollouts, 4089.728085, 95861.50141, 1000]
    - [expert_policy_rollouts, 4035.218804, 95296.49422, 1000]
    - [expert_policy_rollouts, 4031.727799, 94945.86715, 1000]
    - [expert_policy_rollouts, 4036.115469, 95024.15457, 1000]
    - [expert_policy_rollouts, 3646.560069, 87003.58097, 1000]
    - [expert_policy_rollouts, 3977.885922, 94220.71152, 1000]
    - [expert_policy_rollouts, 4031.24677, 94710.58402, 1000]
    - [expert_policy_rollouts, 3952.984449, 94424.55268, 1000]
    - [expert_policy_rollouts, 4007.579286, 94774.2372, 1000]
    - [expert_policy_rollouts, 3952.079269, 93870.44254, 1000]
    - [non_expert_demos, 1120.359104, 30907.06088, 1000]
    - [non_expert_demos, 278.0873761, 22423.63126, 1000]
    - [non_expert_demos, 943.4826739, 33924.27506, 1000]
    - [non_expert_demos, 1664.709049, 40201.3539, 1000]
    - [non_expert_demos, 904.8202862, 23477.60292, 1000]
    - [non_expert_demos, 703.5976451, 21277.3876, 1000]
    - [non_expert_demos, 57.64397279, 13300.60319, 1000]
    - [non_expert_demos, 1178.809541, 37427.02446, 1000]
    - [non_expert_demos, 983.7467352, 32479.01625, 1000]
    - [non_expert_demos, 159.695959, 19987.09806, 1000]
    - [non_expert_demos, 854.2715026, 29158.26976, 1000]
    - [non_expert_demos, 1263.081185, 35497.64955, 1000]
    - [non_expert_demos, 790.5053699, 24145.66246, 1000]
    - [non_expert_demos, 864.2927702, 21714.60032, 1000]
    - [non_expert_demos, 680.0138701, 19890.71094, 1000]
    - [non_expert_demos, 1306.722745, 36385.35368, 1000]
    - [non_expert_demos, 831.3384096, 29048.78503, 1000]
    - [non_expert_demos, 1011.817843, 27013.22278, 1000]
    - [non_expert_demos, 976.5769086, 24475.20656, 1000]
    - [non_expert_demos, 1313.924461, 37906.72485, 1000]
    - [non_expert_demos, 950.5543833, 29555.02301, 1000]
    - [non_expert_demos, 886.2406551, 34129.12474, 1000]
    - [non_expert_demos, 909.4759795, 30239.99554, 1000]
    - [non_expert_demos, 694.931311, 23844.40088, 1000]
    - [non_expert_demos, 1028.806988, 28023.60245, 1000]
    - [non_expert_demos, 1031.115207, 41023.90435, 1000]
    - [non_expert_demos, 875.0306982, 22060.29207, 1000]
    - [non_expert_demos, 887.1259189, 23821.60386, 1000]
    - [non_expert_demos, 1163.803653, 29671.2976, 1000]
    - [non_expert_demos, 883.1051273, 27757.02498, 1000]
    - [non_expert_demos, 804.2867271, 22279.29213, 1000]
    - [non_expert_demos, 522.3901396, 25813.48046, 1000]
    - [non_expert_demos, 228.4655711, 23467.20681, 1000]
    - [non_expert_demos, 83.27403145, 21779.00038, 1000]
    - [non_expert_demos, 183.4977151, 20389.32619, 1000]
    - [non_expert_demos, 865.8041401, 23586.99793, 1000]
    - [non_expert_demos, 924.2214697, 21668.34314, 1000]
    - [non_expert_demos, 443.7344638, 27263.15702, 1000]
    - [non_expert_demos, 219.4157856, 21404.4211, 1000]
    - [non_expert_demos, 722.5765014, 21604.58524, 1000]
    - [non_expert_demos, 821.9534999, 32987.80155, 1000]
    - [non_expert_demos, 995.8941649, 24104.8534, 1000]
    - [non_expert_demos, 917.2041509, 24971.52255, 1000]
    - [non_expert_demos, 1038.934101, 28822.41506, 1000]
    - [non_expert_demos, 1173.567872, 28247.63001, 1000]
    - [non_expert_demos, 543.2635738, 19857.13103, 1000]
    - [non_expert_demos, 914.2767352, 25757.11479, 1000]
    - [non_expert_demos, 817.162339, 30094.98866, 1000]
    - [non_expert_demos, 1190.050936, 29758.73336, 1000]
    - [non_expert_demos, 761.1889444, 29967.14182, 1000]
    - [learner_rollouts, 991.7755736, 50406.8626, 1000]
    - [learner_rollouts, 960.0998085, 49758.35625, 1000]
    - [learner_rollouts, 979.4245629, 50232.44487, 1000]
    - [learner_rollouts, 900.4796173, 48823.59322, 1000]
    - [learner_rollouts, 984.9897454, 50383.00135, 1000]
    - [learner_rollouts, 1232.324169, 42792.05107, 1000]
    - [learner_rollouts, 962.7420191, 49965.21745, 1000]
    - [learner_rollouts, 396.9053487, 21248.34103, 1000]
    - [learner_rollouts, 808.0705883, 48662.41697, 1000]
    - [learner_rollouts, 959.8954795, 50482.61504, 1000]
    - [learner_rollouts, 537.8685866, 29061.88293, 1000]
    - [learner_rollouts, 972.0478748, 49984.94281, 1000]
    - [learner_rollouts, 45.63366538, 20740.71195, 1000]
    - [learner_rollouts, 676.4337758, 29379.47577, 1000]
    - [learner_rollouts, 621.2772614, 38265.20567, 1000]
    - [learner_rollouts, 952.6691362, 49725.91358, 1000]
    - [learner_rollouts, 483.8159291, 34851.41966, 1000]
    - [learner_rollouts, 966.815464, 50469.35032, 1000]
    - [learner_rollouts, 966.2536169, 50059.30957, 1000]
    - [learner_rollouts, 895.137946, 49327.26154, 1000]
    - [learner_rollouts, 536.8196226, 26582.02266, 1000]
    - [learner_rollouts, 989.6099071, 50404.23288, 1000]
    - [learner_rollouts, 961.842133, 49993.70067, 1000]
    - [learner_rollouts, 1022.52812, 50973.09093, 1000]
    - [learner_rollouts, 1027.521914, 50690.86198, 1000]
    - [learner_rollouts, 867.6894743, 49125.14088, 1000]
    - [learner_rollouts, 918.8650991, 49413.44213, 1000]
    - [learner_rollouts, 1017.174471, 49751.55059, 1000]
    - [learner_rollouts, 756.0446969, 33942.91202, 1000]
    - [learner_rollouts, 913.0893842, 49252.55564, 1000]
    - [learner_rollouts, 997.5369863, 50850.80895, 1000]
    - [learner_rollouts, 967.8715107, 49971.50424, 1000]
    - [learner_rollouts, 963.7981015, 49973.28537, 1000]
    - [learner_rollouts, 981.2956252, 50349.14379, 1000]
    - [learner_rollouts, 255.8106797, 26992.04148, 1000]
    - [learner_rollouts, 937.2904841, 49374.46521, 1000]
    - [learner_rollouts, 716.4294196, 47054.36445, 1000]
    - [learner_rollouts, 970.3834623, 49731.16174, 1000]
    - [learner_rollouts, 609.0050077, 25882.2641, 1000]
    - [learner_rollouts, 967.5168521, 50229.30857, 1000]
    - [learner_rollouts, 974.2834318, 50109.58066, 1000]
    - [learner_rollouts, 952.2942585, 50731.56577, 1000]
    - [learner_rollouts, 969.92149, 50127.33825, 1000]
    - [learner_rollouts, 987.0839466, 50529.94273, 1000]
    - [learner_rollouts, 984.9893352, 50049.10403, 1000]
    - [learner_rollouts, 332.8014013, 20961.25802, 1000]
    - [learner_rollouts, 987.4006236, 50195.79908, 1000]
    - [learner_rollouts, 882.0256881, 48839.65719, 1000]
    - [learner_rollouts, 948.144954, 49258.83193, 1000]
    - [learner_rollouts, 822.2565792, 47103.78168, 1000]
wasserstein:
  w1: 0.9871087755
  w2: 1.038938895
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 11.33355565

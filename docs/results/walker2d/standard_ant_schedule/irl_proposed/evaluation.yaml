# treward evaluate --reward runs/w2_standard_ant_schedule/reward.yaml --policy runs/w2_standard_ant_schedule/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 175.8*rootx_vel + 3.175*rootz_vel - 1.58*rooty_vel + 45.76*rootx_vel*rootz_vel - 2.012*rootx_vel*rooty_vel + 70.99*rootz_vel*rooty_vel + 473.5*rootx_vel*rootz_vel*rooty_vel - 7.587*foot_left_joint - 158.6*foot_left_joint*rootx_vel + 90.96*rootz - 0.9928*thigh_joint_vel + 4.014*foot_left_joint_vel - 0.1142*rootz*thigh_joint_vel + 11.48*rootz*foot_left_joint_vel - 9.217*thigh_joint_vel*foot_left_joint_vel - 24.57*rootz*thigh_joint_vel*foot_left_joint_vel
reward_parameters: 16
config:
  protocol: gymnasium
  episodes: 10
  seeds: 3
  seed_base: 3000000
  correlation_trajectories: 150
  wasserstein_states: 1000
  wasserstein_seed: 0
  max_episode_steps: 1000
  terminate_when_unhealthy: true
  actions: deterministic
learner:
  policy_file: runs/w2_standard_ant_schedule/policy.bin
  pooled:
    episodes: 30
    return_mean: 773.535744
    return_std: 257.0621494
    mean_x_velocity: 0.05734967329
    mean_length: 776.1666667
  std_of_seed_means: 58.63091872
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 848.2933577
        return_std: 229.0564082
        mean_x_velocity: 0.06875312401
        mean_length: 853.7
        returns: [987.3580946, 992.9318495, 1011.571154, 927.3789044, 942.4602864, 840.8356609, 993.881544, 426.2010258, 374.645887, 985.6691706]
        x_velocities: [-0.01003948719, -0.004726565583, 0.01385828352, -0.07021592068, -0.05532459096, -0.15691052, -0.003480493267, 0.5808317324, 0.405556807, -0.01201800515]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 270, 267, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 705.0948809
        return_std: 264.9936051
        mean_x_velocity: 0.1148613623
        mean_length: 686.7
        returns: [559.4447352, 701.4490913, 978.9324067, 1000.77535, 522.6702896, 1012.224562, 1008.654795, 617.1955575, 294.4218977, 355.1801247]
        x_velocities: [0.1415689012, -0.2960912657, -0.01872032501, 0.003248803232, 0.610631327, 0.01460110146, 0.01093134534, 0.1495825338, 0.1902524869, 0.3426087143]
        lengths: [491, 1000, 1000, 1000, 325, 1000, 1000, 538, 248, 265]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 767.2189934
        return_std: 255.4244372
        mean_x_velocity: -0.01156546638
        mean_length: 788.1
        returns: [382.7965257, 851.6772906, 423.442076, 424.3744813, 643.8246346, 997.5551148, 992.1211047, 983.4096033, 989.1297179, 983.8593851]
        x_velocities: [-0.01812182599, -0.1459429499, 0.175795838, -0.006085758348, -0.07942431091, 4.60207514e-05, -0.00557620196, -0.01430110821, -0.008412858618, -0.01363150863]
        lengths: [391, 1000, 361, 428, 701, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/walker2d_expert.bin
  pooled:
    episodes: 30
    return_mean: 4014.237629
    return_std: 36.99072947
    mean_x_velocity: 3.01713869
    mean_length: 1000
  std_of_seed_means: 2.327986581
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 4015.879279
        return_std: 42.12125595
        mean_x_velocity: 3.018781949
        mean_length: 1000
        returns: [3954.16802, 4098.516952, 4017.603551, 3990.573755, 4045.392391, 4040.92479, 3976.709723, 4007.164682, 3972.974374, 4054.764548]
        x_velocities: [2.957076965, 3.101510452, 3.0204929, 2.993473695, 3.04833921, 3.043851599, 2.979565839, 3.010015123, 2.975802517, 3.057691191]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 4015.888245
        return_std: 40.77869778
        mean_x_velocity: 3.018789515
        mean_length: 1000
        returns: [4037.880432, 3960.962581, 4039.958877, 3965.412493, 3968.140936, 4005.220149, 4093.957545, 4026.491895, 4052.537815, 4008.319725]
        x_velocities: [3.040823129, 2.963859319, 3.042886207, 2.968307545, 2.970990955, 3.008119851, 3.09690061, 3.029393426, 3.055401442, 3.011212663]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 4010.945363
        return_std: 25.52608942
        mean_x_velocity: 3.013844605
        mean_length: 1000
        returns: [3995.727452, 3974.533212, 3975.949948, 4006.950285, 4036.679596, 4031.375511, 4039.878654, 4044.40265, 4018.114369, 3985.841949]
        x_velocities: [2.998604324, 2.977473305, 2.978807998, 3.009837415, 3.039599336, 3.034285021, 3.042843004, 3.047331757, 3.020987905, 2.988675984]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 150
  return_mean: 3757.410198
  return_std: 795.5161356
expert_reference: expert_demos
expert_return: 3757.410198
return_ratio: 0.2058693896
learned_return_gap: 50255.16559
correlation:
  pearson: 0.9596109534
  pearson_without_learner: 0.994728352
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 95346.84469, 1000]
    - [expert_policy_rollouts, 4048.83688, 95652.73001, 1000]
    - [expert_policy_rollouts, 4053.739877, 95867.43491, 1000]
    - [expert_policy_rollouts, 3987.177222, 94527.6591, 1000]
    - [expert_policy_rollouts, 4065.961421, 95681.68274, 1000]
    - [expert_policy_rollouts, 4028.249693, 95293.6195, 1000]
    - [expert_policy_rollouts, 3982.894051, 94918.26577, 1000]
    - [expert_policy_rollouts, 4002.251265, 94863.17328, 1000]
    - [expert_policy_rollouts, 4014.063106, 94991.42958, 1000]
    - [expert_policy_rollouts, 4052.409166, 95509.36822, 1000]
    - [expert_policy_rollouts, 3962.09528, 94363.03359, 1000]
    - [expert_policy_rollouts, 4063.423989, 95777.83591, 1000]
    - [expert_policy_rollouts, 4010.436724, 95225.84301, 1000]
    - [expert_policy_rollouts, 3930.593707, 94255.60984, 1000]
    - [expert_policy_rollouts, 4070.143932, 95712.18194, 1000]
    - [expert_policy_rollouts, 4016.739864, 94812.52961, 1000]
    - [expert_policy_rollouts, 3961.943453, 94250.09469, 1000]
    - [expert_policy_rollouts, 4006.988812, 95080.17622, 1000]
    - [expert_policy_rollouts, 4045.281598, 95627.90216, 1000]
    - [expert_policy_rollouts, 4100.162949, 96362.13222, 1000]
    - [expert_policy_rollouts, 3956.858125, 94501.67939, 1000]
    - [expert_policy_rollouts, 4035.380463, 95280.5957, 1000]
    - [expert_policy_rollouts, 4046.900368, 95242.17955, 1000]
    - [expert_policy_rollouts, 4051.313586, 95740.1714, 1000]
    - [expert_policy_rollouts, 4014.125316, 94831.58566, 1000]
    - [expert_policy_rollouts, 4092.590881, 96164.43664, 1000]
    - [expert_policy_rollouts, 4025.654182, 95412.83015, 1000]
    - [expert_policy_rollouts, 4041.784137, 95342.3022, 1000]
    - [expert_policy_rollouts, 4029.548184, 95128.08504, 1000]
    - [expert_policy_rollouts, 4052.981994, 95573.4711, 1000]
    - [expert_policy_rollouts, 4033.013824, 95303.2675, 1000]
    - [expert_policy_rollouts, 4046.21099, 95664.46246, 1000]
    - [expert_policy_rollouts, 4001.231432, 95096.15471, 1000]
    - [expert_policy_rollouts, 4016.972984, 95087.61236, 1000]
    - [expert_policy_rollouts, 4044.068936, 95613.25465, 1000]
    - [expert_policy_rollouts, 3979.044438, 94107.83259, 1000]
    - [expert_policy_rollouts, 4005.635159, 94836.11735, 1000]
    - [expert_policy_rollouts, 4065.203026, 95984.64862, 1000]
    - [expert_policy_rollouts, 3986.72055, 94638.44685, 1000]
    - [expert_policy_rollouts, 4004.530761, 94950.95642, 1000]
    - [expert_policy_rollouts, 3989.665755, 94277.23374, 1000]
    - [expert_policy_rollouts, 4016.834086, 94672.57467, 1000]
    - [expert_policy_rollouts, 4002.071921, 94569.27911, 1000]
    - [expert_policy_rollouts, 4096.994205, 96541.66679, 1000]
    - [expert_policy_rollouts, 4064.99352, 95846.80836, 1000]
    - [expert_policy_rollouts, 4049.110631, 95468.71247, 1000]
    - [expert_policy_rollouts, 4070.198575, 95930.5121, 1000]
    - [expert_policy_rollouts, 3987.933218, 94434.66238, 1000]
    - [expert_policy_rollouts, 3994.965658, 94794.57118, 1000]
    - [expert_policy_rollouts, 4056.674163, 95742.49069, 1000]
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
    - [learner_rollouts, 699.9486129, 39925.35878, 856]
    - [learner_rollouts, 612.1131188, 29681.9498, 594]
    - [learner_rollouts, 936.6597126, 49959.86368, 1000]
    - [learner_rollouts, 548.5672035, 27074.69511, 551]
    - [learner_rollouts, 467.4433459, 18484.9755, 341]
    - [learner_rollouts, 603.4840636, 32151.09006, 678]
    - [learner_rollouts, 935.4455958, 49786.17071, 1000]
    - [learner_rollouts, 869.8985469, 49214.7818, 1000]
    - [learner_rollouts, 995.9538394, 50488.89843, 1000]
    - [learner_rollouts, 988.237071, 50346.1271, 1000]
    - [learner_rollouts, 940.7797073, 49805.20712, 1000]
    - [learner_rollouts, 1004.6178, 50231.50279, 1000]
    - [learner_rollouts, 945.0861739, 50359.71918, 1000]
    - [learner_rollouts, 979.6491916, 49151.16854, 1000]
    - [learner_rollouts, 991.4061629, 50359.82869, 1000]
    - [learner_rollouts, 450.6601493, 18812.5694, 354]
    - [learner_rollouts, 1005.029933, 50613.16727, 1000]
    - [learner_rollouts, 833.4186371, 47113.23662, 1000]
    - [learner_rollouts, 992.2234398, 50337.34889, 1000]
    - [learner_rollouts, 997.808246, 50560.48734, 1000]
    - [learner_rollouts, 979.6272082, 49078.81806, 1000]
    - [learner_rollouts, 1043.641703, 50117.79628, 1000]
    - [learner_rollouts, 933.0610513, 49375.75648, 1000]
    - [learner_rollouts, 995.9791226, 50512.83026, 1000]
    - [learner_rollouts, 977.4664364, 49497.77538, 1000]
    - [learner_rollouts, 909.8911389, 49533.19931, 1000]
    - [learner_rollouts, 576.2471647, 22318.1799, 422]
    - [learner_rollouts, 873.2287558, 49169.15897, 1000]
    - [learner_rollouts, 485.1695492, 22293.64623, 451]
    - [learner_rollouts, 1015.089569, 49820.14232, 1000]
    - [learner_rollouts, 985.8251146, 49513.11858, 1000]
    - [learner_rollouts, 885.6573648, 49109.85775, 1000]
    - [learner_rollouts, 986.1534642, 48223.67782, 1000]
    - [learner_rollouts, 989.1775141, 50433.72098, 1000]
    - [learner_rollouts, 928.0126535, 49538.46354, 1000]
    - [learner_rollouts, 354.8797987, 16479.25875, 337]
    - [learner_rollouts, 946.0464304, 49807.7717, 1000]
    - [learner_rollouts, 954.0080985, 49524.82866, 1000]
    - [learner_rollouts, 1003.829102, 48433.13114, 1000]
    - [learner_rollouts, 1001.975326, 50573.18175, 1000]
    - [learner_rollouts, 764.5894671, 38738.66133, 756]
    - [learner_rollouts, 991.8432992, 50060.5555, 1000]
    - [learner_rollouts, 985.9101266, 50372.79297, 1000]
    - [learner_rollouts, 1059.69019, 51133.23805, 1000]
    - [learner_rollouts, 687.7619828, 37715.98825, 776]
    - [learner_rollouts, 952.8536451, 48914.58004, 1000]
    - [learner_rollouts, 983.0576155, 50368.32447, 1000]
    - [learner_rollouts, 1017.887297, 50917.29746, 1000]
    - [learner_rollouts, 1155.320943, 53112.56399, 1000]
    - [learner_rollouts, 987.7631546, 50339.29829, 1000]
wasserstein:
  w1: 0.9858252093
  w2: 1.022428941
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 23285
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 15.88210763

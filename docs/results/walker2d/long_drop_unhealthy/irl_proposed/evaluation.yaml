# treward evaluate --reward runs/w2_long_drop_unhealthy_seed0/reward.yaml --policy runs/w2_long_drop_unhealthy_seed0/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 234.3*rootz + 236.9*rootx_vel + 6*foot_left_joint_vel + 453.5*rootz*rootx_vel + 16.39*rootz*foot_left_joint_vel + 44.21*rootx_vel*foot_left_joint_vel + 99.23*rootz*rootx_vel*foot_left_joint_vel + 641.8*rootx_vel^2 + 176.2*rootx_vel^2*foot_left_joint_vel - 32.95*foot_left_joint - 2.607*foot_joint_vel + 2.758*leg_left_joint_vel - 20.61*foot_left_joint*foot_joint_vel - 39.59*foot_left_joint*leg_left_joint_vel + 50.34*foot_joint_vel*leg_left_joint_vel - 63.03*foot_left_joint*foot_joint_vel*leg_left_joint_vel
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
  policy_file: runs/w2_long_drop_unhealthy_seed0/policy.bin
  pooled:
    episodes: 30
    return_mean: 1956.061362
    return_std: 1595.399407
    mean_x_velocity: 1.295052676
    mean_length: 628.7
  std_of_seed_means: 308.1019968
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1713.714613
        return_std: 1607.200208
        mean_x_velocity: 1.059541302
        mean_length: 570.8
        returns: [91.52059185, 70.00648204, 58.24371702, 126.4516984, 3650.903695, 3415.57128, 3375.944073, 253.5278244, 2787.130053, 3307.846718]
        x_velocities: [-0.2148980275, -0.5240171486, -0.2776755238, -0.05980717732, 2.653792236, 2.418546762, 2.379035445, 0.1199811215, 1.789916898, 2.310538435]
        lengths: [117, 148, 81, 135, 1000, 1000, 1000, 227, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1763.64057
        return_std: 1609.483915
        mean_x_velocity: 1.11638476
        mean_length: 588.5
        returns: [257.503446, 3448.881842, 103.7828426, 3572.656314, 320.8933249, 3289.525647, 32.2892422, 3376.79148, 81.53259595, 3152.548962]
        x_velocities: [0.1576550671, 2.451818207, -0.210682871, 2.57546611, 0.5534288496, 2.292585577, -0.8311947553, 2.379529266, -0.3601180372, 2.155360189]
        lengths: [223, 1000, 132, 1000, 207, 1000, 195, 1000, 128, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2390.828902
        return_std: 1475.664699
        mean_x_velocity: 1.709231966
        mean_length: 726.8
        returns: [3505.935607, 2660.954742, 3358.612799, 3554.175059, 3297.886858, 3460.835009, 127.1235187, 302.6645687, 78.58316199, 3561.517693]
        x_velocities: [2.508763834, 2.414523662, 2.361475368, 2.556984066, 2.30083342, 2.463706288, -0.003343468786, 0.3079502616, -0.3832502722, 2.564676504]
        lengths: [1000, 780, 1000, 1000, 1000, 1000, 128, 232, 128, 1000]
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
  episodes: 139
  return_mean: 3963.528701
  return_std: 80.82757376
expert_reference: expert_demos
expert_return: 3963.528701
return_ratio: 0.4935151248
learned_return_gap: 119021.8081
correlation:
  pearson: 0.9964767505
  pearson_without_learner: 0.99573165
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 258156.0138, 1000]
    - [expert_policy_rollouts, 4048.83688, 259526.5745, 1000]
    - [expert_policy_rollouts, 4053.739877, 260437.9212, 1000]
    - [expert_policy_rollouts, 3987.177222, 255930.0329, 1000]
    - [expert_policy_rollouts, 4065.961421, 260713.9875, 1000]
    - [expert_policy_rollouts, 4028.249693, 258587.2681, 1000]
    - [expert_policy_rollouts, 3982.894051, 256506.0804, 1000]
    - [expert_policy_rollouts, 4002.251265, 256911.7659, 1000]
    - [expert_policy_rollouts, 4014.063106, 257274.333, 1000]
    - [expert_policy_rollouts, 4052.409166, 259480.1269, 1000]
    - [expert_policy_rollouts, 3962.09528, 254960.4849, 1000]
    - [expert_policy_rollouts, 4063.423989, 260150.6616, 1000]
    - [expert_policy_rollouts, 4010.436724, 258387.692, 1000]
    - [expert_policy_rollouts, 3930.593707, 254501.6332, 1000]
    - [expert_policy_rollouts, 4070.143932, 260309.2773, 1000]
    - [expert_policy_rollouts, 4016.739864, 257353.1531, 1000]
    - [expert_policy_rollouts, 3961.943453, 254634.3946, 1000]
    - [expert_policy_rollouts, 4006.988812, 257515.1965, 1000]
    - [expert_policy_rollouts, 4045.281598, 259750.4262, 1000]
    - [expert_policy_rollouts, 4100.162949, 262590.0924, 1000]
    - [expert_policy_rollouts, 3956.858125, 255165.5342, 1000]
    - [expert_policy_rollouts, 4035.380463, 258003.6402, 1000]
    - [expert_policy_rollouts, 4046.900368, 259167.8923, 1000]
    - [expert_policy_rollouts, 4051.313586, 259885.3151, 1000]
    - [expert_policy_rollouts, 4014.125316, 256904.4369, 1000]
    - [expert_policy_rollouts, 4092.590881, 261478.9613, 1000]
    - [expert_policy_rollouts, 4025.654182, 258226.8667, 1000]
    - [expert_policy_rollouts, 4041.784137, 258712.9891, 1000]
    - [expert_policy_rollouts, 4029.548184, 257881.5841, 1000]
    - [expert_policy_rollouts, 4052.981994, 258811.8435, 1000]
    - [expert_policy_rollouts, 4033.013824, 258041.5047, 1000]
    - [expert_policy_rollouts, 4046.21099, 259161.1699, 1000]
    - [expert_policy_rollouts, 4001.231432, 257248.7792, 1000]
    - [expert_policy_rollouts, 4016.972984, 257434.2125, 1000]
    - [expert_policy_rollouts, 4044.068936, 259388.6372, 1000]
    - [expert_policy_rollouts, 3979.044438, 255054.6024, 1000]
    - [expert_policy_rollouts, 4005.635159, 256910.1492, 1000]
    - [expert_policy_rollouts, 4065.203026, 260933.2643, 1000]
    - [expert_policy_rollouts, 3986.72055, 256055.1819, 1000]
    - [expert_policy_rollouts, 4004.530761, 256909.8472, 1000]
    - [expert_policy_rollouts, 3989.665755, 255561.2124, 1000]
    - [expert_policy_rollouts, 4016.834086, 256797.5805, 1000]
    - [expert_policy_rollouts, 4002.071921, 256271.475, 1000]
    - [expert_policy_rollouts, 4096.994205, 263033.2208, 1000]
    - [expert_policy_rollouts, 4064.99352, 260584.9924, 1000]
    - [expert_policy_rollouts, 4049.110631, 259323.6084, 1000]
    - [expert_policy_rollouts, 4070.198575, 260414.1979, 1000]
    - [expert_policy_rollouts, 3987.933218, 255711.2444, 1000]
    - [expert_policy_rollouts, 3994.965658, 256393.1366, 1000]
    - [expert_policy_rollouts, 4056.674163, 259768.7117, 1000]
    - [non_expert_demos, 1120.359104, 81244.90393, 1000]
    - [non_expert_demos, 278.0873761, 53304.93037, 1000]
    - [non_expert_demos, 943.4826739, 85233.20436, 1000]
    - [non_expert_demos, 1664.709049, 107432.1171, 1000]
    - [non_expert_demos, 904.8202862, 59573.95303, 1000]
    - [non_expert_demos, 703.5976451, 55588.89349, 1000]
    - [non_expert_demos, 57.64397279, 33697.12731, 1000]
    - [non_expert_demos, 1178.809541, 92900.65262, 1000]
    - [non_expert_demos, 983.7467352, 83361.80436, 1000]
    - [non_expert_demos, 159.695959, 46447.50013, 1000]
    - [non_expert_demos, 854.2715026, 72024.52, 1000]
    - [non_expert_demos, 1263.081185, 90072.52007, 1000]
    - [non_expert_demos, 790.5053699, 60647.64079, 1000]
    - [non_expert_demos, 864.2927702, 53979.30308, 1000]
    - [non_expert_demos, 680.0138701, 51865.37542, 1000]
    - [non_expert_demos, 1306.722745, 94299.82712, 1000]
    - [non_expert_demos, 831.3384096, 75212.78811, 1000]
    - [non_expert_demos, 1011.817843, 70074.88314, 1000]
    - [non_expert_demos, 976.5769086, 61029.96995, 1000]
    - [non_expert_demos, 1313.924461, 99112.75579, 1000]
    - [non_expert_demos, 950.5543833, 74553.15981, 1000]
    - [non_expert_demos, 886.2406551, 86435.86834, 1000]
    - [non_expert_demos, 909.4759795, 73579.80801, 1000]
    - [non_expert_demos, 694.931311, 59349.73398, 1000]
    - [non_expert_demos, 1028.806988, 69023.32406, 1000]
    - [non_expert_demos, 1031.115207, 101193.6835, 1000]
    - [non_expert_demos, 875.0306982, 54737.3315, 1000]
    - [non_expert_demos, 887.1259189, 60403.46691, 1000]
    - [non_expert_demos, 1163.803653, 76315.61937, 1000]
    - [non_expert_demos, 883.1051273, 69266.35636, 1000]
    - [non_expert_demos, 804.2867271, 56078.37442, 1000]
    - [non_expert_demos, 522.3901396, 63808.18651, 1000]
    - [non_expert_demos, 228.4655711, 56050.23978, 1000]
    - [non_expert_demos, 83.27403145, 51997.27444, 1000]
    - [non_expert_demos, 183.4977151, 48705.26456, 1000]
    - [non_expert_demos, 865.8041401, 58737.69477, 1000]
    - [non_expert_demos, 924.2214697, 56091.17083, 1000]
    - [non_expert_demos, 443.7344638, 65984.23242, 1000]
    - [non_expert_demos, 219.4157856, 50753.20984, 1000]
    - [non_expert_demos, 722.5765014, 54491.09512, 1000]
    - [non_expert_demos, 821.9534999, 82342.42328, 1000]
    - [non_expert_demos, 995.8941649, 64637.33341, 1000]
    - [non_expert_demos, 917.2041509, 63932.58981, 1000]
    - [non_expert_demos, 1038.934101, 74412.19366, 1000]
    - [non_expert_demos, 1173.567872, 70219.9888, 1000]
    - [non_expert_demos, 543.2635738, 53416.23717, 1000]
    - [non_expert_demos, 914.2767352, 67990.71015, 1000]
    - [non_expert_demos, 817.162339, 74500.51406, 1000]
    - [non_expert_demos, 1190.050936, 76566.05303, 1000]
    - [non_expert_demos, 761.1889444, 74870.66629, 1000]
    - [learner_rollouts, 79.93151547, 15339.42723, 140]
    - [learner_rollouts, 293.9523881, 29896.71456, 223]
    - [learner_rollouts, 128.5524671, 14009.66607, 117]
    - [learner_rollouts, 339.4846078, 30942.48283, 247]
    - [learner_rollouts, 3292.720934, 222002.2302, 1000]
    - [learner_rollouts, 3619.67105, 237633.3442, 1000]
    - [learner_rollouts, 92.86419725, 18025.6552, 157]
    - [learner_rollouts, 3218.572049, 217722.0678, 1000]
    - [learner_rollouts, 3869.792001, 254052.2407, 1000]
    - [learner_rollouts, 195.6417903, 27441.41588, 232]
    - [learner_rollouts, 73.9372933, 15728.01821, 144]
    - [learner_rollouts, 3170.810074, 214444.5691, 1000]
    - [learner_rollouts, 523.7963485, 51785.67193, 380]
    - [learner_rollouts, 3895.960097, 251734.4864, 1000]
    - [learner_rollouts, 3791.48193, 249870.4512, 1000]
    - [learner_rollouts, 3631.096547, 241292.8912, 1000]
    - [learner_rollouts, 3397.094191, 228618.8197, 1000]
    - [learner_rollouts, 192.4520919, 15513.54741, 100]
    - [learner_rollouts, 3691.638841, 241975.0701, 1000]
    - [learner_rollouts, 104.0834086, 17172.46018, 143]
    - [learner_rollouts, 3556.69689, 237385.0978, 1000]
    - [learner_rollouts, 3477.726913, 232993.6968, 1000]
    - [learner_rollouts, 122.0955445, 15540.90628, 134]
    - [learner_rollouts, 3054.864647, 203844.6201, 1000]
    - [learner_rollouts, 3911.696251, 253635.9, 1000]
    - [learner_rollouts, 148.207752, 14696.76137, 116]
    - [learner_rollouts, 304.3263153, 28360.11517, 200]
    - [learner_rollouts, 2750.078824, 191969.4581, 1000]
    - [learner_rollouts, 3411.882124, 228071.8666, 1000]
    - [learner_rollouts, 3677.00405, 241627.4384, 1000]
    - [learner_rollouts, 3660.158433, 241510.7026, 1000]
    - [learner_rollouts, 112.3350592, 16010.40985, 136]
    - [learner_rollouts, 3536.823733, 233885.479, 1000]
    - [learner_rollouts, 3110.324646, 207775.3551, 1000]
    - [learner_rollouts, 204.4795279, 16416.49093, 104]
    - [learner_rollouts, 3749.158999, 244401.8237, 1000]
    - [learner_rollouts, 118.5974385, 14578.52835, 128]
    - [learner_rollouts, 126.1197989, 20541.16992, 169]
    - [learner_rollouts, 91.44634191, 16204.81423, 145]
    - [learner_rollouts, 3756.753724, 245138.9306, 1000]
    - [learner_rollouts, 3690.213703, 236904.4246, 1000]
    - [learner_rollouts, 3680.359103, 240324.2887, 1000]
    - [learner_rollouts, 2931.414888, 186150.2663, 749]
    - [learner_rollouts, 3447.297802, 232980.9367, 1000]
    - [learner_rollouts, 2524.470921, 163640.0188, 730]
    - [learner_rollouts, 4224.539525, 262503.7739, 1000]
    - [learner_rollouts, 3439.376404, 229187.5564, 1000]
    - [learner_rollouts, 3547.442216, 236986.1858, 1000]
    - [learner_rollouts, 126.1633671, 17292.3916, 136]
    - [learner_rollouts, 57.34590511, 16218.56268, 160]
wasserstein:
  w1: 0.6764462691
  w2: 0.7499594189
  states_per_set: 1000
  expert_states_available: 139000
  learner_states_available: 18861
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 14.81550827

# treward evaluate --reward runs/w2_long_drop_unhealthy_seed2/reward.yaml --policy runs/w2_long_drop_unhealthy_seed2/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 205.8*rootz + 233.1*rootx_vel + 7.17*foot_left_joint_vel + 445.8*rootz*rootx_vel + 20*rootz*foot_left_joint_vel + 43.98*rootx_vel*foot_left_joint_vel + 100.5*rootz*rootx_vel*foot_left_joint_vel + 634.9*rootx_vel^2 + 156.3*rootx_vel^2*foot_left_joint_vel - 23.69*foot_left_joint - 0.2487*foot_joint_vel + 7.448*leg_left_joint_vel - 40.18*foot_left_joint*foot_joint_vel - 60.02*foot_left_joint*leg_left_joint_vel + 55.43*foot_joint_vel*leg_left_joint_vel - 46.13*foot_left_joint*foot_joint_vel*leg_left_joint_vel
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
  policy_file: runs/w2_long_drop_unhealthy_seed2/policy.bin
  pooled:
    episodes: 5
    return_mean: 3628.193565
    return_std: 236.6508764
    mean_x_velocity: 2.6317536
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 3628.193565
        return_std: 236.6508764
        mean_x_velocity: 2.6317536
        mean_length: 1000
        returns: [3683.510462, 3797.042717, 3521.207099, 3908.820932, 3230.386617]
        x_velocities: [2.687044264, 2.800634254, 2.524793241, 2.912491709, 2.233804532]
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
return_ratio: 0.9153948006
learned_return_gap: 19175.59743
correlation:
  pearson: 0.9961589895
  pearson_without_learner: 0.9953991378
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 238969.5194, 1000]
    - [expert_policy_rollouts, 4050.522506, 242431.8803, 1000]
    - [expert_policy_rollouts, 4010.569142, 241445.6947, 1000]
    - [expert_policy_rollouts, 4047.351904, 242758.5095, 1000]
    - [expert_policy_rollouts, 328.8863782, 42273.11023, 1000]
    - [expert_policy_rollouts, 3809.318722, 234243.6243, 1000]
    - [expert_policy_rollouts, 3953.900277, 238392.0535, 1000]
    - [expert_policy_rollouts, 4059.816216, 244439.0661, 1000]
    - [expert_policy_rollouts, 3920.216514, 235480.6092, 1000]
    - [expert_policy_rollouts, -2.757472406, 32094.58045, 1000]
    - [expert_policy_rollouts, 4013.680264, 242603.798, 1000]
    - [expert_policy_rollouts, 3974.038183, 238165.8485, 1000]
    - [expert_policy_rollouts, 4011.498884, 241983.5629, 1000]
    - [expert_policy_rollouts, 3944.35213, 237988.7133, 1000]
    - [expert_policy_rollouts, 3895.089067, 231007.8919, 1000]
    - [expert_policy_rollouts, 3852.025176, 233016.2259, 1000]
    - [expert_policy_rollouts, 3985.930231, 240333.2685, 1000]
    - [expert_policy_rollouts, 3933.24386, 236024.9635, 1000]
    - [expert_policy_rollouts, 3948.465411, 237089.7788, 1000]
    - [expert_policy_rollouts, 122.7382898, 33278.54186, 1000]
    - [expert_policy_rollouts, 3961.050537, 239004.7399, 1000]
    - [expert_policy_rollouts, 3967.605994, 239815.2325, 1000]
    - [expert_policy_rollouts, 4025.30083, 241732.0005, 1000]
    - [expert_policy_rollouts, 4038.710449, 242920.3368, 1000]
    - [expert_policy_rollouts, 3841.864613, 233751.1292, 1000]
    - [expert_policy_rollouts, 3983.674712, 240313.2119, 1000]
    - [expert_policy_rollouts, 3308.229192, 200548.1353, 1000]
    - [expert_policy_rollouts, 219.944023, 41278.33106, 1000]
    - [expert_policy_rollouts, 3982.719011, 239896.2273, 1000]
    - [expert_policy_rollouts, 3763.879409, 230799.3026, 1000]
    - [expert_policy_rollouts, 3990.146662, 239766.6295, 1000]
    - [expert_policy_rollouts, 90.78321268, 34527.01424, 1000]
    - [expert_policy_rollouts, 3975.686563, 238914.21, 1000]
    - [expert_policy_rollouts, 3939.644988, 237781.0231, 1000]
    - [expert_policy_rollouts, 4021.606339, 241797.1241, 1000]
    - [expert_policy_rollouts, 3863.536949, 235550.0082, 1000]
    - [expert_policy_rollouts, 3887.758608, 236408.8389, 1000]
    - [expert_policy_rollouts, 4052.26412, 242888.6925, 1000]
    - [expert_policy_rollouts, 3946.702148, 238595.638, 1000]
    - [expert_policy_rollouts, 4035.719208, 243415.9885, 1000]
    - [expert_policy_rollouts, 4089.728085, 245209.7747, 1000]
    - [expert_policy_rollouts, 4035.218804, 242347.8302, 1000]
    - [expert_policy_rollouts, 4031.727799, 242932.2718, 1000]
    - [expert_policy_rollouts, 4036.115469, 242357.6355, 1000]
    - [expert_policy_rollouts, 3646.560069, 219989.5396, 1000]
    - [expert_policy_rollouts, 3977.885922, 239758.5771, 1000]
    - [expert_policy_rollouts, 4031.24677, 241681.3098, 1000]
    - [expert_policy_rollouts, 3952.984449, 238976.13, 1000]
    - [expert_policy_rollouts, 4007.579286, 241654.5065, 1000]
    - [expert_policy_rollouts, 3952.079269, 237775.7279, 1000]
    - [non_expert_demos, 1120.359104, 73908.00703, 1000]
    - [non_expert_demos, 278.0873761, 48319.31058, 1000]
    - [non_expert_demos, 943.4826739, 76766.72794, 1000]
    - [non_expert_demos, 1664.709049, 98430.94181, 1000]
    - [non_expert_demos, 904.8202862, 54926.34608, 1000]
    - [non_expert_demos, 703.5976451, 50201.74548, 1000]
    - [non_expert_demos, 57.64397279, 29406.65781, 1000]
    - [non_expert_demos, 1178.809541, 83663.42683, 1000]
    - [non_expert_demos, 983.7467352, 75760.7022, 1000]
    - [non_expert_demos, 159.695959, 42053.24012, 1000]
    - [non_expert_demos, 854.2715026, 64738.15857, 1000]
    - [non_expert_demos, 1263.081185, 81749.62747, 1000]
    - [non_expert_demos, 790.5053699, 55018.24058, 1000]
    - [non_expert_demos, 864.2927702, 49036.60257, 1000]
    - [non_expert_demos, 680.0138701, 46394.16609, 1000]
    - [non_expert_demos, 1306.722745, 85786.08664, 1000]
    - [non_expert_demos, 831.3384096, 67311.45196, 1000]
    - [non_expert_demos, 1011.817843, 63526.25096, 1000]
    - [non_expert_demos, 976.5769086, 55371.2481, 1000]
    - [non_expert_demos, 1313.924461, 89904.19073, 1000]
    - [non_expert_demos, 950.5543833, 67825.23722, 1000]
    - [non_expert_demos, 886.2406551, 77623.67768, 1000]
    - [non_expert_demos, 909.4759795, 66718.44837, 1000]
    - [non_expert_demos, 694.931311, 52809.54546, 1000]
    - [non_expert_demos, 1028.806988, 62386.61444, 1000]
    - [non_expert_demos, 1031.115207, 90765.66286, 1000]
    - [non_expert_demos, 875.0306982, 49487.37543, 1000]
    - [non_expert_demos, 887.1259189, 54943.11655, 1000]
    - [non_expert_demos, 1163.803653, 69912.57874, 1000]
    - [non_expert_demos, 883.1051273, 62631.36143, 1000]
    - [non_expert_demos, 804.2867271, 50726.84394, 1000]
    - [non_expert_demos, 522.3901396, 56649.5815, 1000]
    - [non_expert_demos, 228.4655711, 50399.12708, 1000]
    - [non_expert_demos, 83.27403145, 46463.26083, 1000]
    - [non_expert_demos, 183.4977151, 44254.99196, 1000]
    - [non_expert_demos, 865.8041401, 53236.11436, 1000]
    - [non_expert_demos, 924.2214697, 51363.74623, 1000]
    - [non_expert_demos, 443.7344638, 59236.29991, 1000]
    - [non_expert_demos, 219.4157856, 45906.57011, 1000]
    - [non_expert_demos, 722.5765014, 49329.08932, 1000]
    - [non_expert_demos, 821.9534999, 74348.52836, 1000]
    - [non_expert_demos, 995.8941649, 58944.19327, 1000]
    - [non_expert_demos, 917.2041509, 58504.23114, 1000]
    - [non_expert_demos, 1038.934101, 67460.63895, 1000]
    - [non_expert_demos, 1173.567872, 64554.72797, 1000]
    - [non_expert_demos, 543.2635738, 47730.48066, 1000]
    - [non_expert_demos, 914.2767352, 61878.60482, 1000]
    - [non_expert_demos, 817.162339, 66758.92793, 1000]
    - [non_expert_demos, 1190.050936, 69988.25324, 1000]
    - [non_expert_demos, 761.1889444, 67301.76989, 1000]
    - [learner_rollouts, 4319.917243, 255235.2145, 1000]
    - [learner_rollouts, 4055.870616, 242679.5229, 1000]
    - [learner_rollouts, 4044.397007, 241511.3363, 1000]
    - [learner_rollouts, 3890.569147, 233464.9141, 1000]
    - [learner_rollouts, 3919.759803, 233930.4767, 1000]
    - [learner_rollouts, 1342.410127, 84355.18675, 1000]
    - [learner_rollouts, 3553.116861, 214055.0889, 1000]
    - [learner_rollouts, 3762.229028, 224458.0593, 1000]
    - [learner_rollouts, 3598.55283, 218390.9549, 1000]
    - [learner_rollouts, 4239.339387, 248356.306, 1000]
    - [learner_rollouts, 3665.231098, 221196.3341, 1000]
    - [learner_rollouts, 3782.85815, 224364.6477, 1000]
    - [learner_rollouts, 200.5471276, 27490.85632, 1000]
    - [learner_rollouts, 3642.224148, 219578.3555, 1000]
    - [learner_rollouts, 3737.216801, 226621.653, 1000]
    - [learner_rollouts, 2285.984947, 150058.2413, 1000]
    - [learner_rollouts, 4038.421647, 241576.0628, 1000]
    - [learner_rollouts, 3817.778439, 231873.9267, 1000]
    - [learner_rollouts, 2869.504644, 182449.0487, 1000]
    - [learner_rollouts, 3683.25018, 223471.5424, 1000]
    - [learner_rollouts, 3984.128112, 237486.3016, 1000]
    - [learner_rollouts, 3668.418142, 222267.591, 1000]
    - [learner_rollouts, 3878.078457, 232669.6944, 1000]
    - [learner_rollouts, 4030.951425, 243246.1277, 1000]
    - [learner_rollouts, 3162.987435, 199510.1445, 1000]
    - [learner_rollouts, 4155.276463, 243106.4997, 1000]
    - [learner_rollouts, 3950.009465, 229585.4318, 1000]
    - [learner_rollouts, 3858.811472, 229886.1463, 1000]
    - [learner_rollouts, 1141.105172, 91452.40277, 1000]
    - [learner_rollouts, 3000.932773, 188605.5077, 1000]
    - [learner_rollouts, 3531.702857, 217152.8306, 1000]
    - [learner_rollouts, 3879.581007, 229573.5889, 1000]
    - [learner_rollouts, 3548.549677, 213280.3593, 1000]
    - [learner_rollouts, 1041.663246, 90264.08856, 1000]
    - [learner_rollouts, 3661.528505, 219430.7334, 1000]
    - [learner_rollouts, 3814.197154, 224255.3264, 1000]
    - [learner_rollouts, 2752.795761, 177450.3511, 1000]
    - [learner_rollouts, 3869.784036, 226808.7213, 1000]
    - [learner_rollouts, 2892.898246, 185167.0132, 1000]
    - [learner_rollouts, 3950.153699, 235627.5798, 1000]
    - [learner_rollouts, 3102.307223, 191856.3772, 1000]
    - [learner_rollouts, 3247.181061, 202023.8508, 1000]
    - [learner_rollouts, 927.4593574, 65810.5827, 1000]
    - [learner_rollouts, 586.8783001, 57489.89783, 1000]
    - [learner_rollouts, 3745.174912, 226120.4399, 1000]
    - [learner_rollouts, 3583.06399, 214017.6427, 1000]
    - [learner_rollouts, 3821.870832, 227162.2344, 1000]
    - [learner_rollouts, 3973.776709, 236767.049, 1000]
    - [learner_rollouts, 3929.185037, 232465.4875, 1000]
    - [learner_rollouts, 3795.756941, 230781.575, 1000]
wasserstein:
  w1: 0.7671712167
  w2: 0.8494429007
  states_per_set: 1000
  expert_states_available: 139000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 10.84018859

# treward evaluate --reward runs/w2_long_drop_unhealthy_seed2/reward.yaml --policy runs/w2_long_drop_unhealthy_seed2/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 205.8*rootz + 233.1*rootx_vel + 7.17*foot_left_joint_vel + 445.8*rootz*rootx_vel + 20*rootz*foot_left_joint_vel + 43.98*rootx_vel*foot_left_joint_vel + 100.5*rootz*rootx_vel*foot_left_joint_vel + 634.9*rootx_vel^2 + 156.3*rootx_vel^2*foot_left_joint_vel - 23.69*foot_left_joint - 0.2487*foot_joint_vel + 7.448*leg_left_joint_vel - 40.18*foot_left_joint*foot_joint_vel - 60.02*foot_left_joint*leg_left_joint_vel + 55.43*foot_joint_vel*leg_left_joint_vel - 46.13*foot_left_joint*foot_joint_vel*leg_left_joint_vel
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
  policy_file: runs/w2_long_drop_unhealthy_seed2/policy.bin
  pooled:
    episodes: 30
    return_mean: 3059.413197
    return_std: 1062.983928
    mean_x_velocity: 2.307810564
    mean_length: 897.7333333
  std_of_seed_means: 337.2266936
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2756.046554
        return_std: 1137.230063
        mean_x_velocity: 2.152104288
        mean_length: 855.7
        returns: [1779.825903, 2900.229131, 826.9954978, 3680.184032, 3497.182848, 3651.749919, 3601.284138, 3296.683378, 3633.294625, 693.0360653]
        x_velocities: [0.7831693507, 1.903473853, 1.845141236, 2.683677197, 2.500480951, 2.655288942, 2.604756043, 2.299926821, 2.636611758, 1.60851673]
        lengths: [1000, 1000, 291, 1000, 1000, 1000, 1000, 1000, 1000, 266]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2892.412861
        return_std: 1174.982694
        mean_x_velocity: 2.199081353
        mean_length: 854.6
        returns: [3726.418172, 4203.509051, 3789.366194, 3586.733665, 3058.662941, 3611.14029, 425.6550393, 1413.8983, 1826.001592, 3282.743368]
        x_velocities: [2.729901897, 3.207165604, 2.792857409, 2.590054611, 2.062000443, 2.614504692, 0.6214039182, 1.636003179, 1.450822418, 2.28609936]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 263, 537, 746, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3529.780177
        return_std: 612.178423
        mean_x_velocity: 2.57224605
        mean_length: 982.9
        returns: [3095.119628, 3333.399145, 3844.450223, 4047.174144, 3925.518438, 3897.424116, 3767.855588, 3642.077146, 1890.547867, 3854.235479]
        x_velocities: [2.098369528, 2.336724528, 2.847920084, 3.050886432, 2.929125093, 2.901045952, 2.771244825, 2.645541972, 1.283726579, 2.857875505]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 829, 1000]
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
return_ratio: 0.7718912686
learned_return_gap: 50387.3086
correlation:
  pearson: 0.9963508619
  pearson_without_learner: 0.9959374395
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 242561.5843, 1000]
    - [expert_policy_rollouts, 4048.83688, 243685.6444, 1000]
    - [expert_policy_rollouts, 4053.739877, 244782.1127, 1000]
    - [expert_policy_rollouts, 3987.177222, 240369.7162, 1000]
    - [expert_policy_rollouts, 4065.961421, 244876.5282, 1000]
    - [expert_policy_rollouts, 4028.249693, 242974.3712, 1000]
    - [expert_policy_rollouts, 3982.894051, 240852.0863, 1000]
    - [expert_policy_rollouts, 4002.251265, 241296.4519, 1000]
    - [expert_policy_rollouts, 4014.063106, 241543.5622, 1000]
    - [expert_policy_rollouts, 4052.409166, 243864.9952, 1000]
    - [expert_policy_rollouts, 3962.09528, 239323.2122, 1000]
    - [expert_policy_rollouts, 4063.423989, 244508.3427, 1000]
    - [expert_policy_rollouts, 4010.436724, 242687.3745, 1000]
    - [expert_policy_rollouts, 3930.593707, 238717.4875, 1000]
    - [expert_policy_rollouts, 4070.143932, 244632.8201, 1000]
    - [expert_policy_rollouts, 4016.739864, 241616.6173, 1000]
    - [expert_policy_rollouts, 3961.943453, 239115.2633, 1000]
    - [expert_policy_rollouts, 4006.988812, 241934.6765, 1000]
    - [expert_policy_rollouts, 4045.281598, 244132.3154, 1000]
    - [expert_policy_rollouts, 4100.162949, 246850.6837, 1000]
    - [expert_policy_rollouts, 3956.858125, 239584.8977, 1000]
    - [expert_policy_rollouts, 4035.380463, 242411.3289, 1000]
    - [expert_policy_rollouts, 4046.900368, 243650.0721, 1000]
    - [expert_policy_rollouts, 4051.313586, 244123.7646, 1000]
    - [expert_policy_rollouts, 4014.125316, 241399.04, 1000]
    - [expert_policy_rollouts, 4092.590881, 245750.2946, 1000]
    - [expert_policy_rollouts, 4025.654182, 242437.0804, 1000]
    - [expert_policy_rollouts, 4041.784137, 243062.3823, 1000]
    - [expert_policy_rollouts, 4029.548184, 242228.1295, 1000]
    - [expert_policy_rollouts, 4052.981994, 243115.3806, 1000]
    - [expert_policy_rollouts, 4033.013824, 242499.5294, 1000]
    - [expert_policy_rollouts, 4046.21099, 243452.3434, 1000]
    - [expert_policy_rollouts, 4001.231432, 241608.5872, 1000]
    - [expert_policy_rollouts, 4016.972984, 241828.8515, 1000]
    - [expert_policy_rollouts, 4044.068936, 243605.0589, 1000]
    - [expert_policy_rollouts, 3979.044438, 239271.328, 1000]
    - [expert_policy_rollouts, 4005.635159, 241319.3711, 1000]
    - [expert_policy_rollouts, 4065.203026, 245317.1494, 1000]
    - [expert_policy_rollouts, 3986.72055, 240361.7721, 1000]
    - [expert_policy_rollouts, 4004.530761, 241424.6969, 1000]
    - [expert_policy_rollouts, 3989.665755, 239834.5992, 1000]
    - [expert_policy_rollouts, 4016.834086, 241396.5114, 1000]
    - [expert_policy_rollouts, 4002.071921, 240618.2138, 1000]
    - [expert_policy_rollouts, 4096.994205, 247393.3367, 1000]
    - [expert_policy_rollouts, 4064.99352, 244920.6566, 1000]
    - [expert_policy_rollouts, 4049.110631, 243607.8779, 1000]
    - [expert_policy_rollouts, 4070.198575, 244689.0673, 1000]
    - [expert_policy_rollouts, 3987.933218, 239946.7937, 1000]
    - [expert_policy_rollouts, 3994.965658, 240819.4469, 1000]
    - [expert_policy_rollouts, 4056.674163, 244126.0489, 1000]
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
    - [learner_rollouts, 3068.706704, 188999.1299, 1000]
    - [learner_rollouts, 3639.512792, 221370.1675, 1000]
    - [learner_rollouts, 3983.325984, 237676.5427, 1000]
    - [learner_rollouts, 1111.520609, 72408.00272, 433]
    - [learner_rollouts, 1386.620316, 87730.64541, 461]
    - [learner_rollouts, 688.0172684, 46429.00756, 283]
    - [learner_rollouts, 3827.997339, 230455.9493, 1000]
    - [learner_rollouts, 3967.424788, 234733.3692, 1000]
    - [learner_rollouts, 2812.421954, 172373.5346, 867]
    - [learner_rollouts, 3476.471299, 217047.0563, 1000]
    - [learner_rollouts, 3726.262428, 226941.7192, 1000]
    - [learner_rollouts, 1628.697824, 106855.9931, 596]
    - [learner_rollouts, 3672.877445, 223074.2609, 1000]
    - [learner_rollouts, 1976.577949, 123888.5294, 673]
    - [learner_rollouts, 3186.079083, 198385.2417, 1000]
    - [learner_rollouts, 4151.493412, 248061.9996, 1000]
    - [learner_rollouts, 3634.758473, 222484.428, 1000]
    - [learner_rollouts, 3012.766256, 189702.5567, 1000]
    - [learner_rollouts, 3354.793249, 209437.5321, 1000]
    - [learner_rollouts, 1128.859451, 78396.6915, 501]
    - [learner_rollouts, 3583.956157, 221626.622, 1000]
    - [learner_rollouts, 1819.255278, 118409.6821, 675]
    - [learner_rollouts, 3626.436449, 219524.162, 1000]
    - [learner_rollouts, 3498.249981, 214117.0389, 1000]
    - [learner_rollouts, 3793.685387, 229933.6961, 1000]
    - [learner_rollouts, 3734.02766, 225102.6706, 1000]
    - [learner_rollouts, 3688.309449, 222382.7843, 1000]
    - [learner_rollouts, 3605.914128, 221519.2269, 1000]
    - [learner_rollouts, 4065.109554, 242324.0813, 1000]
    - [learner_rollouts, 1013.539132, 64923.60665, 364]
    - [learner_rollouts, 3554.733567, 214888.4397, 1000]
    - [learner_rollouts, 4260.017226, 253080.06, 1000]
    - [learner_rollouts, 3735.263603, 222098.2266, 1000]
    - [learner_rollouts, 2499.748252, 167630.4524, 1000]
    - [learner_rollouts, 3812.514436, 228334.9044, 1000]
    - [learner_rollouts, 2899.714535, 181284.9751, 920]
    - [learner_rollouts, 3450.904433, 211525.5414, 1000]
    - [learner_rollouts, 793.9652089, 51000.85479, 302]
    - [learner_rollouts, 3857.116165, 231351.7973, 1000]
    - [learner_rollouts, 3904.763951, 234793.767, 1000]
    - [learner_rollouts, 2515.763922, 151931.8177, 694]
    - [learner_rollouts, 3652.094276, 224175.6065, 1000]
    - [learner_rollouts, 3559.610969, 216714.6238, 1000]
    - [learner_rollouts, 3362.226757, 206416.6985, 1000]
    - [learner_rollouts, 3327.951092, 202889.276, 1000]
    - [learner_rollouts, 2937.493305, 187447.8895, 1000]
    - [learner_rollouts, 3011.406278, 181302.7895, 838]
    - [learner_rollouts, 3219.672708, 199584.6208, 1000]
    - [learner_rollouts, 1788.432888, 109859.523, 553]
    - [learner_rollouts, 1610.659709, 104718.0513, 650]
wasserstein:
  w1: 0.7595706331
  w2: 0.8480452976
  states_per_set: 1000
  expert_states_available: 139000
  learner_states_available: 26932
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 15.15272985

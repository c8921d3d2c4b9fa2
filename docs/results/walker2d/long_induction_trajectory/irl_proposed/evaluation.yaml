# treward evaluate --reward runs/w2_long_induction_trajectory_seed0/reward.yaml --policy runs/w2_long_induction_trajectory_seed0/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 217.8*rootx_vel + 4.784*rootz_vel - 3.511*rooty_vel + 63.81*rootx_vel*rootz_vel + 0.3694*rootx_vel*rooty_vel + 124.8*rootz_vel*rooty_vel + 694.7*rootx_vel*rootz_vel*rooty_vel - 9.942*foot_left_joint - 181.6*foot_left_joint*rootx_vel + 152.5*rootz - 3.033*thigh_joint_vel + 7.399*foot_left_joint_vel - 4.899*rootz*thigh_joint_vel + 21.47*rootz*foot_left_joint_vel - 27.57*thigh_joint_vel*foot_left_joint_vel - 77.37*rootz*thigh_joint_vel*foot_left_joint_vel + 187.2*foot_left_joint^2 + 161.8*foot_joint^2 + 1207*rootz^2*rooty + 50.96*foot_joint*foot_left_joint*foot_left_joint_vel + 503.1*rootz_vel^2 + 6534*rooty*rootx_vel^2 - 15.51*foot_left_joint*foot_left_joint_vel - 180*thigh_left_joint*rooty_vel*thigh_joint_vel
reward_parameters: 24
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
  policy_file: runs/w2_long_induction_trajectory_seed0/policy.bin
  pooled:
    episodes: 30
    return_mean: 2804.273057
    return_std: 215.2922963
    mean_x_velocity: 1.807035087
    mean_length: 1000
  std_of_seed_means: 95.92313868
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2727.477048
        return_std: 263.7347629
        mean_x_velocity: 1.730252651
        mean_length: 1000
        returns: [3070.377276, 2507.542676, 2909.704532, 2862.152142, 2884.898018, 2104.696461, 2516.32743, 2786.19989, 2846.16282, 2786.709235]
        x_velocities: [2.073138944, 1.510328177, 1.912408343, 1.8648868, 1.887574854, 1.107601753, 1.519098341, 1.788957893, 1.848980365, 1.789551044]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2939.514505
        return_std: 159.8895315
        mean_x_velocity: 1.942278828
        mean_length: 1000
        returns: [2822.878853, 3175.231965, 2757.580183, 3045.567648, 2990.774828, 2955.590884, 2925.936902, 3207.549664, 2739.570595, 2774.463531]
        x_velocities: [1.825638523, 2.17811462, 1.760290612, 2.048439211, 1.993577885, 1.958358001, 1.928702794, 2.210255588, 1.742223867, 1.777187178]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2745.827618
        return_std: 127.780615
        mean_x_velocity: 1.748573783
        mean_length: 1000
        returns: [2511.604062, 2901.03195, 2687.042032, 2753.648985, 2817.569929, 2793.561148, 2760.051985, 2961.318024, 2673.123155, 2599.324914]
        x_velocities: [1.51446942, 1.9037125, 1.6897761, 1.756338178, 1.820314451, 1.796271834, 1.762897546, 1.964098717, 1.6758322, 1.602026882]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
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
return_ratio: 0.7463313584
learned_return_gap: 23649.0612
correlation:
  pearson: 0.9620904971
  pearson_without_learner: 0.9635787706
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 190054.2286, 1000]
    - [expert_policy_rollouts, 4048.83688, 189832.8248, 1000]
    - [expert_policy_rollouts, 4053.739877, 190740.6924, 1000]
    - [expert_policy_rollouts, 3987.177222, 188951.4358, 1000]
    - [expert_policy_rollouts, 4065.961421, 189408.3922, 1000]
    - [expert_policy_rollouts, 4028.249693, 189867.9329, 1000]
    - [expert_policy_rollouts, 3982.894051, 189147.602, 1000]
    - [expert_policy_rollouts, 4002.251265, 189201.0458, 1000]
    - [expert_policy_rollouts, 4014.063106, 189156.0331, 1000]
    - [expert_policy_rollouts, 4052.409166, 190430.3933, 1000]
    - [expert_policy_rollouts, 3962.09528, 188362.385, 1000]
    - [expert_policy_rollouts, 4063.423989, 191414.0084, 1000]
    - [expert_policy_rollouts, 4010.436724, 189965.779, 1000]
    - [expert_policy_rollouts, 3930.593707, 188007.9635, 1000]
    - [expert_policy_rollouts, 4070.143932, 189965.6183, 1000]
    - [expert_policy_rollouts, 4016.739864, 187490.4669, 1000]
    - [expert_policy_rollouts, 3961.943453, 188244.8313, 1000]
    - [expert_policy_rollouts, 4006.988812, 189736.439, 1000]
    - [expert_policy_rollouts, 4045.281598, 191003.8792, 1000]
    - [expert_policy_rollouts, 4100.162949, 190735.086, 1000]
    - [expert_policy_rollouts, 3956.858125, 188175.397, 1000]
    - [expert_policy_rollouts, 4035.380463, 190256.9175, 1000]
    - [expert_policy_rollouts, 4046.900368, 190371.2344, 1000]
    - [expert_policy_rollouts, 4051.313586, 190351.6869, 1000]
    - [expert_policy_rollouts, 4014.125316, 190424.0222, 1000]
    - [expert_policy_rollouts, 4092.590881, 191302.3483, 1000]
    - [expert_policy_rollouts, 4025.654182, 189483.3863, 1000]
    - [expert_policy_rollouts, 4041.784137, 190409.6698, 1000]
    - [expert_policy_rollouts, 4029.548184, 190675.9616, 1000]
    - [expert_policy_rollouts, 4052.981994, 190072.0034, 1000]
    - [expert_policy_rollouts, 4033.013824, 190923.5297, 1000]
    - [expert_policy_rollouts, 4046.21099, 189793.9663, 1000]
    - [expert_policy_rollouts, 4001.231432, 188795.2005, 1000]
    - [expert_policy_rollouts, 4016.972984, 189832.0191, 1000]
    - [expert_policy_rollouts, 4044.068936, 189851.906, 1000]
    - [expert_policy_rollouts, 3979.044438, 187611.8241, 1000]
    - [expert_policy_rollouts, 4005.635159, 189702.4264, 1000]
    - [expert_policy_rollouts, 4065.203026, 190884.596, 1000]
    - [expert_policy_rollouts, 3986.72055, 188593.4315, 1000]
    - [expert_policy_rollouts, 4004.530761, 189427.977, 1000]
    - [expert_policy_rollouts, 3989.665755, 187852.4232, 1000]
    - [expert_policy_rollouts, 4016.834086, 189997.1578, 1000]
    - [expert_policy_rollouts, 4002.071921, 188669.9732, 1000]
    - [expert_policy_rollouts, 4096.994205, 191523.7, 1000]
    - [expert_policy_rollouts, 4064.99352, 190692.7584, 1000]
    - [expert_policy_rollouts, 4049.110631, 190046.6431, 1000]
    - [expert_policy_rollouts, 4070.198575, 191095.2444, 1000]
    - [expert_policy_rollouts, 3987.933218, 188249.9893, 1000]
    - [expert_policy_rollouts, 3994.965658, 189429.5033, 1000]
    - [expert_policy_rollouts, 4056.674163, 190064.0595, 1000]
    - [non_expert_demos, 1120.359104, 97319.05943, 1000]
    - [non_expert_demos, 278.0873761, 68572.85154, 1000]
    - [non_expert_demos, 943.4826739, 144645.1393, 1000]
    - [non_expert_demos, 1664.709049, 123448.6918, 1000]
    - [non_expert_demos, 904.8202862, 86765.19142, 1000]
    - [non_expert_demos, 703.5976451, 81655.13772, 1000]
    - [non_expert_demos, 57.64397279, 48048.33918, 1000]
    - [non_expert_demos, 1178.809541, 102473.7839, 1000]
    - [non_expert_demos, 983.7467352, 153688.8954, 1000]
    - [non_expert_demos, 159.695959, 66843.42635, 1000]
    - [non_expert_demos, 854.2715026, 92182.39207, 1000]
    - [non_expert_demos, 1263.081185, 145933.9748, 1000]
    - [non_expert_demos, 790.5053699, 87164.52455, 1000]
    - [non_expert_demos, 864.2927702, 81282.80127, 1000]
    - [non_expert_demos, 680.0138701, 77837.6327, 1000]
    - [non_expert_demos, 1306.722745, 114056.1449, 1000]
    - [non_expert_demos, 831.3384096, 145630.2213, 1000]
    - [non_expert_demos, 1011.817843, 89713.21325, 1000]
    - [non_expert_demos, 976.5769086, 88013.57965, 1000]
    - [non_expert_demos, 1313.924461, 158962.6431, 1000]
    - [non_expert_demos, 950.5543833, 106997.279, 1000]
    - [non_expert_demos, 886.2406551, 95553.00862, 1000]
    - [non_expert_demos, 909.4759795, 110723.1457, 1000]
    - [non_expert_demos, 694.931311, 83324.66664, 1000]
    - [non_expert_demos, 1028.806988, 93199.66156, 1000]
    - [non_expert_demos, 1031.115207, 104521.7239, 1000]
    - [non_expert_demos, 875.0306982, 85589.622, 1000]
    - [non_expert_demos, 887.1259189, 93936.54907, 1000]
    - [non_expert_demos, 1163.803653, 135297.5364, 1000]
    - [non_expert_demos, 883.1051273, 86625.83562, 1000]
    - [non_expert_demos, 804.2867271, 85404.47874, 1000]
    - [non_expert_demos, 522.3901396, 82381.32652, 1000]
    - [non_expert_demos, 228.4655711, 71502.01575, 1000]
    - [non_expert_demos, 83.27403145, 67663.82457, 1000]
    - [non_expert_demos, 183.4977151, 65302.43524, 1000]
    - [non_expert_demos, 865.8041401, 88787.91237, 1000]
    - [non_expert_demos, 924.2214697, 84721.47981, 1000]
    - [non_expert_demos, 443.7344638, 78073.04609, 1000]
    - [non_expert_demos, 219.4157856, 68700.05756, 1000]
    - [non_expert_demos, 722.5765014, 83300.3339, 1000]
    - [non_expert_demos, 821.9534999, 127897.1237, 1000]
    - [non_expert_demos, 995.8941649, 85542.28441, 1000]
    - [non_expert_demos, 917.2041509, 92364.49269, 1000]
    - [non_expert_demos, 1038.934101, 90500.27997, 1000]
    - [non_expert_demos, 1173.567872, 94101.28099, 1000]
    - [non_expert_demos, 543.2635738, 80559.06168, 1000]
    - [non_expert_demos, 914.2767352, 91916.74701, 1000]
    - [non_expert_demos, 817.162339, 119926.0358, 1000]
    - [non_expert_demos, 1190.050936, 95146.42601, 1000]
    - [non_expert_demos, 761.1889444, 88780.40164, 1000]
    - [learner_rollouts, 2851.849771, 158864.4993, 1000]
    - [learner_rollouts, 2961.416642, 162034.5601, 1000]
    - [learner_rollouts, 2985.529176, 162281.5464, 1000]
    - [learner_rollouts, 1411.298533, 116595.8102, 1000]
    - [learner_rollouts, 2978.163695, 161200.8511, 1000]
    - [learner_rollouts, 2741.232645, 156290.3767, 1000]
    - [learner_rollouts, 2596.377378, 150487.0789, 1000]
    - [learner_rollouts, 3030.864266, 162077.878, 1000]
    - [learner_rollouts, 2949.905278, 160685.5119, 1000]
    - [learner_rollouts, 2955.020471, 161566.0429, 1000]
    - [learner_rollouts, 2735.061028, 154973.0057, 1000]
    - [learner_rollouts, 2777.883269, 157175.7582, 1000]
    - [learner_rollouts, 919.224816, 60374.2195, 429]
    - [learner_rollouts, 2963.418208, 161559.8206, 1000]
    - [learner_rollouts, 2217.300966, 143543.4862, 1000]
    - [learner_rollouts, 2844.816257, 158422.282, 1000]
    - [learner_rollouts, 2829.381498, 158073.2606, 1000]
    - [learner_rollouts, 2311.078886, 145712.2871, 1000]
    - [learner_rollouts, 2849.081966, 157885.6208, 1000]
    - [learner_rollouts, 2994.968104, 163063.1893, 1000]
    - [learner_rollouts, 2546.262779, 151500.1531, 1000]
    - [learner_rollouts, 3014.853263, 162936.4193, 1000]
    - [learner_rollouts, 2728.049024, 154554.9096, 1000]
    - [learner_rollouts, 2880.969977, 159554.9276, 1000]
    - [learner_rollouts, 2574.097216, 152546.2744, 1000]
    - [learner_rollouts, 2879.533855, 158791.7659, 1000]
    - [learner_rollouts, 2926.86457, 160118.743, 1000]
    - [learner_rollouts, 2937.550617, 160454.4488, 1000]
    - [learner_rollouts, 2958.494932, 162620.8604, 1000]
    - [learner_rollouts, 3088.817574, 167682.2303, 1000]
    - [learner_rollouts, 3090.012721, 165011.6278, 1000]
    - [learner_rollouts, 2963.874148, 161418.7638, 1000]
    - [learner_rollouts, 2785.152174, 156660.4655, 1000]
    - [learner_rollouts, 2884.398235, 158810.381, 1000]
    - [learner_rollouts, 2531.880488, 150721.1978, 1000]
    - [learner_rollouts, 2412.988968, 147559.9062, 1000]
    - [learner_rollouts, 3139.010616, 166200.7864, 1000]
    - [learner_rollouts, 2517.584412, 154422.2632, 1000]
    - [learner_rollouts, 2761.197707, 157313.7351, 1000]
    - [learner_rollouts, 3053.450158, 163524.2515, 1000]
    - [learner_rollouts, 2740.029448, 156820.4374, 1000]
    - [learner_rollouts, 3061.938812, 164623.7166, 1000]
    - [learner_rollouts, 2041.569908, 139186.9625, 1000]
    - [learner_rollouts, 2783.149363, 156579.5862, 1000]
    - [learner_rollouts, 2973.477401, 162536.3588, 1000]
    - [learner_rollouts, 2624.41688, 153830.9965, 1000]
    - [learner_rollouts, 3041.336734, 163407.9486, 1000]
    - [learner_rollouts, 2884.979941, 159146.1425, 1000]
    - [learner_rollouts, 2942.311105, 161478.935, 1000]
    - [learner_rollouts, 2148.405793, 139556.77, 1000]
wasserstein:
  w1: 0.7258714488
  w2: 0.8476350021
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 15.23624193

# treward evaluate --reward runs/walker_airl_s0/discriminator.bin --policy runs/walker_airl_s0/policy.bin --bag walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: AIRL f(s, s') = g(s) + 0.99 h(s') - h(s), g and h MLPs 17-64-64-1, recovered reward g(s), 10754 parameters
reward_parameters: 10754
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
  policy_file: runs/walker_airl_s0/policy.bin
  pooled:
    episodes: 30
    return_mean: -3.454484377
    return_std: 0.06285942101
    mean_x_velocity: -1.572715293
    mean_length: 6
  std_of_seed_means: 0.01013293138
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: -3.450671585
        return_std: 0.06349901134
        mean_x_velocity: -1.572075342
        mean_length: 6
        returns: [-3.50451709, -3.500836378, -3.458745824, -3.353576257, -3.440441226, -3.44077714, -3.570202731, -3.454326397, -3.347255265, -3.436037537]
        x_velocities: [-1.58104852, -1.580443163, -1.573409528, -1.555885736, -1.570360562, -1.57043305, -1.592007289, -1.572695027, -1.554852426, -1.569618121]
        lengths: [6, 6, 6, 6, 6, 6, 6, 6, 6, 6]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -3.468353692
        return_std: 0.05973315186
        mean_x_velocity: -1.575030894
        mean_length: 6
        returns: [-3.439154472, -3.430832274, -3.4814589, -3.57480154, -3.36456058, -3.474754388, -3.445880179, -3.555882729, -3.495029829, -3.421182026]
        x_velocities: [-1.570166248, -1.568797479, -1.577203449, -1.592764596, -1.557748237, -1.576107754, -1.57126638, -1.589615799, -1.579477545, -1.567161455]
        lengths: [6, 6, 6, 6, 6, 6, 6, 6, 6, 6]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: -3.444427856
        return_std: 0.06281494776
        mean_x_velocity: -1.571039643
        mean_length: 6
        returns: [-3.368405512, -3.459397751, -3.369893852, -3.409214338, -3.483748459, -3.486649875, -3.460286381, -3.352362791, -3.548525025, -3.505794577]
        x_velocities: [-1.558386009, -1.573549856, -1.558629579, -1.565170064, -1.577585802, -1.578078619, -1.573666719, -1.555695061, -1.588386675, -1.581248045]
        lengths: [6, 6, 6, 6, 6, 6, 6, 6, 6, 6]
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
return_ratio: -0.0009193790924
correlation:
  pearson: 0.1475573354
  pearson_without_learner: 0.5275507557
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of the AIRL recovered reward g(s)
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, -3795.546662, 1000]
    - [expert_policy_rollouts, 4048.83688, -5113.944261, 1000]
    - [expert_policy_rollouts, 4053.739877, -6148.16509, 1000]
    - [expert_policy_rollouts, 3987.177222, -3565.147615, 1000]
    - [expert_policy_rollouts, 4065.961421, -4629.914178, 1000]
    - [expert_policy_rollouts, 4028.249693, -2629.98881, 1000]
    - [expert_policy_rollouts, 3982.894051, -4722.368115, 1000]
    - [expert_policy_rollouts, 4002.251265, -3739.753225, 1000]
    - [expert_policy_rollouts, 4014.063106, -3221.956182, 1000]
    - [expert_policy_rollouts, 4052.409166, -2948.882087, 1000]
    - [expert_policy_rollouts, 3962.09528, -5326.064119, 1000]
    - [expert_policy_rollouts, 4063.423989, -3173.091492, 1000]
    - [expert_policy_rollouts, 4010.436724, -6591.148074, 1000]
    - [expert_policy_rollouts, 3930.593707, -5547.900936, 1000]
    - [expert_policy_rollouts, 4070.143932, -4020.948866, 1000]
    - [expert_policy_rollouts, 4016.739864, -3939.963694, 1000]
    - [expert_policy_rollouts, 3961.943453, -4338.758469, 1000]
    - [expert_policy_rollouts, 4006.988812, -4219.404724, 1000]
    - [expert_policy_rollouts, 4045.281598, -3449.777183, 1000]
    - [expert_policy_rollouts, 4100.162949, -4087.13316, 1000]
    - [expert_policy_rollouts, 3956.858125, -5016.511241, 1000]
    - [expert_policy_rollouts, 4035.380463, -2786.642988, 1000]
    - [expert_policy_rollouts, 4046.900368, -2364.521531, 1000]
    - [expert_policy_rollouts, 4051.313586, -3453.57194, 1000]
    - [expert_policy_rollouts, 4014.125316, -2893.206937, 1000]
    - [expert_policy_rollouts, 4092.590881, -2736.756347, 1000]
    - [expert_policy_rollouts, 4025.654182, -5886.105748, 1000]
    - [expert_policy_rollouts, 4041.784137, -4961.85676, 1000]
    - [expert_policy_rollouts, 4029.548184, -3247.042889, 1000]
    - [expert_policy_rollouts, 4052.981994, -3089.201991, 1000]
    - [expert_policy_rollouts, 4033.013824, -2648.632429, 1000]
    - [expert_policy_rollouts, 4046.21099, -3630.423639, 1000]
    - [expert_policy_rollouts, 4001.231432, -5103.770112, 1000]
    - [expert_policy_rollouts, 4016.972984, -3824.367211, 1000]
    - [expert_policy_rollouts, 4044.068936, -4506.485131, 1000]
    - [expert_policy_rollouts, 3979.044438, -3223.794346, 1000]
    - [expert_policy_rollouts, 4005.635159, -3887.516354, 1000]
    - [expert_policy_rollouts, 4065.203026, -4747.634497, 1000]
    - [expert_policy_rollouts, 3986.72055, -4858.076082, 1000]
    - [expert_policy_rollouts, 4004.530761, -3791.146521, 1000]
    - [expert_policy_rollouts, 3989.665755, -3381.72688, 1000]
    - [expert_policy_rollouts, 4016.834086, -1076.154148, 1000]
    - [expert_policy_rollouts, 4002.071921, -1722.592255, 1000]
    - [expert_policy_rollouts, 4096.994205, -4507.475498, 1000]
    - [expert_policy_rollouts, 4064.99352, -2996.811208, 1000]
    - [expert_policy_rollouts, 4049.110631, -2251.29188, 1000]
    - [expert_policy_rollouts, 4070.198575, -2915.654767, 1000]
    - [expert_policy_rollouts, 3987.933218, -3737.300563, 1000]
    - [expert_policy_rollouts, 3994.965658, -2419.871391, 1000]
    - [expert_policy_rollouts, 4056.674163, -4600.761259, 1000]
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
    - [learner_rollouts, -3.447679741, -92.5402555, 6]
    - [learner_rollouts, -3.328052099, -91.56259253, 6]
    - [learner_rollouts, -3.405206824, -98.55968125, 6]
    - [learner_rollouts, -3.422168636, -94.26447636, 6]
    - [learner_rollouts, -3.472077888, -94.29998075, 6]
    - [learner_rollouts, -3.377379076, -93.72369403, 6]
    - [learner_rollouts, -3.455434982, -99.68959615, 6]
    - [learner_rollouts, -3.419846976, -87.76697057, 6]
    - [learner_rollouts, -3.472479805, -99.52752456, 6]
    - [learner_rollouts, -3.420947635, -98.96134109, 6]
    - [learner_rollouts, -3.514983166, -92.31855588, 6]
    - [learner_rollouts, -3.46145117, -91.68214147, 6]
    - [learner_rollouts, -3.479845702, -88.92592633, 6]
    - [learner_rollouts, -3.516500384, -101.5561958, 6]
    - [learner_rollouts, -3.528653352, -97.37307614, 6]
    - [learner_rollouts, -3.55106315, -97.56886706, 6]
    - [learner_rollouts, -3.425280932, -101.4672286, 6]
    - [learner_rollouts, -3.473028069, -93.05449149, 6]
    - [learner_rollouts, -3.471509833, -98.96752849, 6]
    - [learner_rollouts, -3.374382296, -95.92544377, 6]
    - [learner_rollouts, -3.457399943, -92.90595504, 6]
    - [learner_rollouts, -3.541419191, -99.97625299, 6]
    - [learner_rollouts, -3.476832183, -96.68708725, 6]
    - [learner_rollouts, -3.380212005, -96.51517061, 6]
    - [learner_rollouts, -3.436777607, -101.4886383, 6]
    - [learner_rollouts, -3.472203681, -99.55402014, 6]
    - [learner_rollouts, -3.398243381, -89.98286639, 6]
    - [learner_rollouts, -3.548812107, -96.74080276, 6]
    - [learner_rollouts, -3.530863562, -97.01550147, 6]
    - [learner_rollouts, -3.514948869, -95.61187327, 6]
    - [learner_rollouts, -3.547345763, -98.03003139, 6]
    - [learner_rollouts, -3.413500315, -99.15058742, 6]
    - [learner_rollouts, -3.550534014, -99.06099669, 6]
    - [learner_rollouts, -3.463990802, -89.53129393, 6]
    - [learner_rollouts, -3.510741171, -96.87763249, 6]
    - [learner_rollouts, -3.446274391, -99.4166613, 6]
    - [learner_rollouts, -3.500397701, -97.63314509, 6]
    - [learner_rollouts, -3.530936597, -88.43768945, 6]
    - [learner_rollouts, -3.555987804, -93.13704926, 6]
    - [learner_rollouts, -3.431358023, -100.0030156, 6]
    - [learner_rollouts, -3.469516331, -102.4205161, 6]
    - [learner_rollouts, -3.493908763, -100.0292652, 6]
    - [learner_rollouts, -3.542699182, -91.12206867, 6]
    - [learner_rollouts, -3.476644015, -95.50137379, 6]
    - [learner_rollouts, -3.422379566, -89.73816569, 6]
    - [learner_rollouts, -3.456038077, -99.9306659, 6]
    - [learner_rollouts, -3.44304239, -90.37787174, 6]
    - [learner_rollouts, -3.533715288, -99.08863838, 6]
    - [learner_rollouts, -3.57280863, -95.08836292, 6]
    - [learner_rollouts, -3.507692313, -97.89425392, 6]
wasserstein:
  w1: 6.716482024
  w2: 7.03648722
  states_per_set: 180
  expert_states_available: 150000
  learner_states_available: 180
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std (the discriminator's standardisation)
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 7.479862008

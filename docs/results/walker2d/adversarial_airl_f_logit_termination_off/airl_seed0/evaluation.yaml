# treward evaluate --reward runs/walker_airl_both_s0/discriminator.bin --policy runs/walker_airl_both_s0/policy.bin --bag walker2d_demo.bag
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
  policy_file: runs/walker_airl_both_s0/policy.bin
  pooled:
    episodes: 30
    return_mean: 2051.222256
    return_std: 570.4523975
    mean_x_velocity: 2.672913948
    mean_length: 551.3666667
  std_of_seed_means: 183.4446618
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2255.90015
        return_std: 645.9033895
        mean_x_velocity: 2.727196391
        mean_length: 596.2
        returns: [2697.496288, 2821.715029, 2137.344636, 771.3328363, 2079.172505, 1800.890063, 2444.781935, 2427.384087, 3305.678887, 2073.20523]
        x_velocities: [2.946521192, 2.960404659, 2.799279414, 1.957941657, 2.657019931, 2.731463777, 2.828815664, 2.843728947, 2.887419532, 2.659369137]
        lengths: [684, 713, 563, 261, 569, 483, 639, 632, 851, 567]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1810.832102
        return_std: 544.6359139
        mean_x_velocity: 2.567438702
        mean_length: 500.2
        returns: [2144.485211, 1866.434725, 1323.117439, 941.6601411, 1483.42247, 1846.964992, 1958.372337, 3108.53604, 1601.745089, 1833.582574]
        x_velocities: [2.765199312, 2.662549363, 2.430696894, 1.9181688, 2.389727408, 2.653043304, 2.677140182, 2.978064615, 2.500164888, 2.699632259]
        lengths: [570, 510, 386, 323, 438, 506, 533, 782, 458, 496]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2086.934516
        return_std: 401.8364271
        mean_x_velocity: 2.724106749
        mean_length: 557.7
        returns: [2097.044168, 1749.808695, 1637.993237, 1817.708995, 2452.667548, 2556.282341, 1638.792022, 2187.178416, 1862.781063, 2869.088675]
        x_velocities: [2.808680224, 2.67895954, 2.458525303, 2.638303379, 2.823314134, 2.841205719, 2.482236755, 2.754469127, 2.750994574, 3.004378735]
        lengths: [551, 476, 474, 500, 642, 666, 471, 583, 497, 717]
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
return_ratio: 0.545913847
correlation:
  pearson: 0.8663633808
  pearson_without_learner: 0.9680509206
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of the AIRL recovered reward g(s)
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 1965.818543, 1000]
    - [expert_policy_rollouts, 4048.83688, 1913.978938, 1000]
    - [expert_policy_rollouts, 4053.739877, 1944.951083, 1000]
    - [expert_policy_rollouts, 3987.177222, 1823.94258, 1000]
    - [expert_policy_rollouts, 4065.961421, 1918.617495, 1000]
    - [expert_policy_rollouts, 4028.249693, 1906.914468, 1000]
    - [expert_policy_rollouts, 3982.894051, 1904.437097, 1000]
    - [expert_policy_rollouts, 4002.251265, 1924.380486, 1000]
    - [expert_policy_rollouts, 4014.063106, 1918.078901, 1000]
    - [expert_policy_rollouts, 4052.409166, 1957.823555, 1000]
    - [expert_policy_rollouts, 3962.09528, 1865.251197, 1000]
    - [expert_policy_rollouts, 4063.423989, 1967.361588, 1000]
    - [expert_policy_rollouts, 4010.436724, 1827.71354, 1000]
    - [expert_policy_rollouts, 3930.593707, 1744.940805, 1000]
    - [expert_policy_rollouts, 4070.143932, 1947.247595, 1000]
    - [expert_policy_rollouts, 4016.739864, 1888.679591, 1000]
    - [expert_policy_rollouts, 3961.943453, 1908.037503, 1000]
    - [expert_policy_rollouts, 4006.988812, 1917.077936, 1000]
    - [expert_policy_rollouts, 4045.281598, 1930.956422, 1000]
    - [expert_policy_rollouts, 4100.162949, 1957.326202, 1000]
    - [expert_policy_rollouts, 3956.858125, 1924.528607, 1000]
    - [expert_policy_rollouts, 4035.380463, 1952.683209, 1000]
    - [expert_policy_rollouts, 4046.900368, 1835.866863, 1000]
    - [expert_policy_rollouts, 4051.313586, 1943.537755, 1000]
    - [expert_policy_rollouts, 4014.125316, 1898.632517, 1000]
    - [expert_policy_rollouts, 4092.590881, 2022.143129, 1000]
    - [expert_policy_rollouts, 4025.654182, 1872.652222, 1000]
    - [expert_policy_rollouts, 4041.784137, 1884.316749, 1000]
    - [expert_policy_rollouts, 4029.548184, 1883.100551, 1000]
    - [expert_policy_rollouts, 4052.981994, 2006.395018, 1000]
    - [expert_policy_rollouts, 4033.013824, 1992.384304, 1000]
    - [expert_policy_rollouts, 4046.21099, 2014.276512, 1000]
    - [expert_policy_rollouts, 4001.231432, 1867.217333, 1000]
    - [expert_policy_rollouts, 4016.972984, 1962.605537, 1000]
    - [expert_policy_rollouts, 4044.068936, 1870.22518, 1000]
    - [expert_policy_rollouts, 3979.044438, 1881.636768, 1000]
    - [expert_policy_rollouts, 4005.635159, 1876.672613, 1000]
    - [expert_policy_rollouts, 4065.203026, 1983.449346, 1000]
    - [expert_policy_rollouts, 3986.72055, 1890.496727, 1000]
    - [expert_policy_rollouts, 4004.530761, 1942.312602, 1000]
    - [expert_policy_rollouts, 3989.665755, 1873.403374, 1000]
    - [expert_policy_rollouts, 4016.834086, 1973.497981, 1000]
    - [expert_policy_rollouts, 4002.071921, 1944.01659, 1000]
    - [expert_policy_rollouts, 4096.994205, 1959.969608, 1000]
    - [expert_policy_rollouts, 4064.99352, 1921.518175, 1000]
    - [expert_policy_rollouts, 4049.110631, 1910.458812, 1000]
    - [expert_policy_rollouts, 4070.198575, 1938.980828, 1000]
    - [expert_policy_rollouts, 3987.933218, 1840.97811, 1000]
    - [expert_policy_rollouts, 3994.965658, 1970.417501, 1000]
    - [expert_policy_rollouts, 4056.674163, 2003.023602, 1000]
    - [non_expert_demos, 1120.359104, -2661.888091, 1000]
    - [non_expert_demos, 278.0873761, -5193.932349, 1000]
    - [non_expert_demos, 943.4826739, -4343.435011, 1000]
    - [non_expert_demos, 1664.709049, -2438.343187, 1000]
    - [non_expert_demos, 904.8202862, -2900.352602, 1000]
    - [non_expert_demos, 703.5976451, -2564.905572, 1000]
    - [non_expert_demos, 57.64397279, -3380.568316, 1000]
    - [non_expert_demos, 1178.809541, -2935.681271, 1000]
    - [non_expert_demos, 983.7467352, -4139.243805, 1000]
    - [non_expert_demos, 159.695959, -5547.159859, 1000]
    - [non_expert_demos, 854.2715026, -3485.946273, 1000]
    - [non_expert_demos, 1263.081185, -5780.053273, 1000]
    - [non_expert_demos, 790.5053699, -2700.329604, 1000]
    - [non_expert_demos, 864.2927702, -2749.984652, 1000]
    - [non_expert_demos, 680.0138701, -2686.143272, 1000]
    - [non_expert_demos, 1306.722745, -2603.932661, 1000]
    - [non_expert_demos, 831.3384096, -5469.405018, 1000]
    - [non_expert_demos, 1011.817843, -2401.181298, 1000]
    - [non_expert_demos, 976.5769086, -2824.678548, 1000]
    - [non_expert_demos, 1313.924461, -5467.884414, 1000]
    - [non_expert_demos, 950.5543833, -2740.523578, 1000]
    - [non_expert_demos, 886.2406551, -3004.69016, 1000]
    - [non_expert_demos, 909.4759795, -4260.018319, 1000]
    - [non_expert_demos, 694.931311, -2459.899756, 1000]
    - [non_expert_demos, 1028.806988, -2645.414696, 1000]
    - [non_expert_demos, 1031.115207, -2282.94533, 1000]
    - [non_expert_demos, 875.0306982, -3038.031679, 1000]
    - [non_expert_demos, 887.1259189, -3222.043882, 1000]
    - [non_expert_demos, 1163.803653, -4771.265851, 1000]
    - [non_expert_demos, 883.1051273, -2480.398459, 1000]
    - [non_expert_demos, 804.2867271, -2760.843714, 1000]
    - [non_expert_demos, 522.3901396, -2916.04222, 1000]
    - [non_expert_demos, 228.4655711, -4753.941158, 1000]
    - [non_expert_demos, 83.27403145, -4848.050327, 1000]
    - [non_expert_demos, 183.4977151, -5376.548082, 1000]
    - [non_expert_demos, 865.8041401, -2844.322835, 1000]
    - [non_expert_demos, 924.2214697, -2964.148624, 1000]
    - [non_expert_demos, 443.7344638, -4300.721474, 1000]
    - [non_expert_demos, 219.4157856, -5290.313021, 1000]
    - [non_expert_demos, 722.5765014, -2690.342202, 1000]
    - [non_expert_demos, 821.9534999, -4372.615028, 1000]
    - [non_expert_demos, 995.8941649, -2853.530633, 1000]
    - [non_expert_demos, 917.2041509, -2833.040146, 1000]
    - [non_expert_demos, 1038.934101, -2558.140048, 1000]
    - [non_expert_demos, 1173.567872, -2795.305925, 1000]
    - [non_expert_demos, 543.2635738, -2525.322106, 1000]
    - [non_expert_demos, 914.2767352, -2368.03883, 1000]
    - [non_expert_demos, 817.162339, -3124.642309, 1000]
    - [non_expert_demos, 1190.050936, -2656.095856, 1000]
    - [non_expert_demos, 761.1889444, -3768.838767, 1000]
    - [learner_rollouts, 1315.345566, -74.70611074, 395]
    - [learner_rollouts, 2231.957206, 107.0823468, 590]
    - [learner_rollouts, 1682.385877, -21.96199542, 474]
    - [learner_rollouts, 1391.054812, -107.1039447, 415]
    - [learner_rollouts, 942.4117027, -121.0423307, 292]
    - [learner_rollouts, 751.2665248, -113.6993655, 263]
    - [learner_rollouts, 2122.09927, -14.81634795, 560]
    - [learner_rollouts, 672.3783059, -122.1388732, 249]
    - [learner_rollouts, 2078.914593, 63.73541649, 560]
    - [learner_rollouts, 2602.370245, 28.41516587, 649]
    - [learner_rollouts, 2127.665467, 18.53250503, 572]
    - [learner_rollouts, 1341.678594, -69.16078123, 403]
    - [learner_rollouts, 4050.277146, 354.2392238, 987]
    - [learner_rollouts, 2444.006578, -46.60736518, 643]
    - [learner_rollouts, 693.3857896, -112.6887308, 254]
    - [learner_rollouts, 1901.842558, 27.02998597, 524]
    - [learner_rollouts, 2212.97241, -23.65967336, 581]
    - [learner_rollouts, 2020.739047, 1.486369572, 536]
    - [learner_rollouts, 1411.318906, -5.162526453, 406]
    - [learner_rollouts, 1980.587872, 52.76035085, 540]
    - [learner_rollouts, 1697.071383, -39.90931173, 486]
    - [learner_rollouts, 1927.416135, 143.1112832, 520]
    - [learner_rollouts, 1896.328422, -95.51577325, 526]
    - [learner_rollouts, 2121.160118, -42.54050572, 582]
    - [learner_rollouts, 1618.297413, -38.98984434, 462]
    - [learner_rollouts, 1880.671668, -29.71638807, 528]
    - [learner_rollouts, 1337.934936, -111.6741221, 403]
    - [learner_rollouts, 1854.512738, 80.58163403, 506]
    - [learner_rollouts, 2433.319931, 75.11838893, 629]
    - [learner_rollouts, 2466.76813, 143.459054, 651]
    - [learner_rollouts, 693.3965871, -117.8147007, 255]
    - [learner_rollouts, 791.6214692, -94.10076416, 271]
    - [learner_rollouts, 1710.439729, -34.10956956, 466]
    - [learner_rollouts, 1973.352667, -27.79710625, 535]
    - [learner_rollouts, 2131.102797, 8.65421422, 571]
    - [learner_rollouts, 672.0169179, -111.2494971, 247]
    - [learner_rollouts, 1941.388227, -49.35829398, 520]
    - [learner_rollouts, 2176.487235, 49.81378835, 589]
    - [learner_rollouts, 1639.345295, 61.58248282, 446]
    - [learner_rollouts, 1633.442744, -13.33617114, 467]
    - [learner_rollouts, 1899.458411, 70.13148051, 531]
    - [learner_rollouts, 2628.373519, 210.96041, 675]
    - [learner_rollouts, 1322.293179, -6.969034817, 388]
    - [learner_rollouts, 1623.628295, -46.54651642, 454]
    - [learner_rollouts, 736.6202936, -103.6225288, 265]
    - [learner_rollouts, 2194.531877, 31.05235669, 564]
    - [learner_rollouts, 2471.983254, -14.63385878, 645]
    - [learner_rollouts, 1804.917737, 74.58802223, 498]
    - [learner_rollouts, 855.9912741, -119.9697126, 283]
    - [learner_rollouts, 1290.023803, -52.85987154, 383]
wasserstein:
  w1: 1.943228904
  w2: 2.78255122
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 16541
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std (the discriminator's standardisation)
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 12.81403633

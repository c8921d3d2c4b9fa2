# treward evaluate --reward runs/walker_airl_both_s0/discriminator.bin --policy runs/walker_airl_both_s0/policy.bin --bag walker2d_demo.bag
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
  policy_file: runs/walker_airl_both_s0/policy.bin
  pooled:
    episodes: 5
    return_mean: 1703.125677
    return_std: 605.1266862
    mean_x_velocity: 1.27019374
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 1703.125677
        return_std: 605.1266862
        mean_x_velocity: 1.27019374
        mean_length: 1000
        returns: [2239.446594, 2349.786947, 1964.98688, 1060.463325, 900.9446382]
        x_velocities: [1.690410964, 1.782728043, 1.4708178, 0.7823828022, 0.6246290906]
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
return_ratio: 0.4532711594
correlation:
  pearson: 0.910807353
  pearson_without_learner: 0.9338125035
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of the AIRL recovered reward g(s)
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 1695.628071, 1000]
    - [expert_policy_rollouts, 4050.522506, 1863.961879, 1000]
    - [expert_policy_rollouts, 4010.569142, 1855.78772, 1000]
    - [expert_policy_rollouts, 4047.351904, 1790.014861, 1000]
    - [expert_policy_rollouts, 328.8863782, -1022.279328, 1000]
    - [expert_policy_rollouts, 3809.318722, 1689.533163, 1000]
    - [expert_policy_rollouts, 3953.900277, 1361.636, 1000]
    - [expert_policy_rollouts, 4059.816216, 1885.547981, 1000]
    - [expert_policy_rollouts, 3920.216514, 1688.450599, 1000]
    - [expert_policy_rollouts, -2.757472406, -1233.803141, 1000]
    - [expert_policy_rollouts, 4013.680264, 1834.733453, 1000]
    - [expert_policy_rollouts, 3974.038183, 1654.718414, 1000]
    - [expert_policy_rollouts, 4011.498884, 1778.022185, 1000]
    - [expert_policy_rollouts, 3944.35213, 1712.693843, 1000]
    - [expert_policy_rollouts, 3895.089067, 1385.789096, 1000]
    - [expert_policy_rollouts, 3852.025176, 1621.654852, 1000]
    - [expert_policy_rollouts, 3985.930231, 1722.772401, 1000]
    - [expert_policy_rollouts, 3933.24386, 1611.612924, 1000]
    - [expert_policy_rollouts, 3948.465411, 1642.307061, 1000]
    - [expert_policy_rollouts, 122.7382898, -1902.065284, 1000]
    - [expert_policy_rollouts, 3961.050537, 1727.542438, 1000]
    - [expert_policy_rollouts, 3967.605994, 1758.766898, 1000]
    - [expert_policy_rollouts, 4025.30083, 1822.840848, 1000]
    - [expert_policy_rollouts, 4038.710449, 1705.60664, 1000]
    - [expert_policy_rollouts, 3841.864613, 1705.906263, 1000]
    - [expert_policy_rollouts, 3983.674712, 1636.368224, 1000]
    - [expert_policy_rollouts, 3308.229192, 412.5445781, 1000]
    - [expert_policy_rollouts, 219.944023, -1886.621031, 1000]
    - [expert_policy_rollouts, 3982.719011, 1729.712453, 1000]
    - [expert_policy_rollouts, 3763.879409, 1616.234532, 1000]
    - [expert_policy_rollouts, 3990.146662, 1788.636616, 1000]
    - [expert_policy_rollouts, 90.78321268, -1879.456077, 1000]
    - [expert_policy_rollouts, 3975.686563, 1844.427161, 1000]
    - [expert_policy_rollouts, 3939.644988, 1867.072757, 1000]
    - [expert_policy_rollouts, 4021.606339, 1659.114156, 1000]
    - [expert_policy_rollouts, 3863.536949, 1506.260404, 1000]
    - [expert_policy_rollouts, 3887.758608, 1860.239693, 1000]
    - [expert_policy_rollouts, 4052.26412, 1947.177157, 1000]
    - [expert_policy_rollouts, 3946.702148, 1785.939667, 1000]
    - [expert_policy_rollouts, 4035.719208, 1883.626523, 1000]
    - [expert_policy_rollouts, 4089.728085, 1858.08754, 1000]
    - [expert_policy_rollouts, 4035.218804, 1851.097709, 1000]
    - [expert_policy_rollouts, 4031.727799, 1726.46559, 1000]
    - [expert_policy_rollouts, 4036.115469, 1822.917153, 1000]
    - [expert_policy_rollouts, 3646.560069, 748.4701735, 1000]
    - [expert_policy_rollouts, 3977.885922, 1732.050842, 1000]
    - [expert_policy_rollouts, 4031.24677, 1836.446614, 1000]
    - [expert_policy_rollouts, 3952.984449, 1705.24554, 1000]
    - [expert_policy_rollouts, 4007.579286, 1701.680688, 1000]
    - [expert_policy_rollouts, 3952.079269, 1768.86234, 1000]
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
    - [learner_rollouts, 1586.261383, -1025.658401, 1000]
    - [learner_rollouts, 991.2651911, -1423.126794, 1000]
    - [learner_rollouts, 2012.992117, -819.6949369, 1000]
    - [learner_rollouts, 1599.968718, -1068.09337, 1000]
    - [learner_rollouts, 1479.064601, -1210.284978, 1000]
    - [learner_rollouts, 1569.963713, -1129.793839, 1000]
    - [learner_rollouts, 1243.398492, -1235.527413, 1000]
    - [learner_rollouts, 2080.414232, -829.9395172, 1000]
    - [learner_rollouts, 1658.971048, -914.282522, 1000]
    - [learner_rollouts, 616.1487633, -1563.181699, 1000]
    - [learner_rollouts, 1432.863697, -1172.978875, 1000]
    - [learner_rollouts, 1688.818727, -972.4911352, 1000]
    - [learner_rollouts, 1061.727032, -1310.037043, 1000]
    - [learner_rollouts, 1344.052272, -1205.549752, 1000]
    - [learner_rollouts, 2039.671072, -888.8710274, 1000]
    - [learner_rollouts, 1832.892795, -900.3548454, 1000]
    - [learner_rollouts, 1832.383915, -969.5343969, 1000]
    - [learner_rollouts, 2250.078662, -605.9610701, 1000]
    - [learner_rollouts, 1591.64894, -1177.387113, 1000]
    - [learner_rollouts, 1936.935859, -877.2336445, 1000]
    - [learner_rollouts, 2071.933569, -802.6997941, 1000]
    - [learner_rollouts, 2206.267902, -754.1503756, 1000]
    - [learner_rollouts, 1693.215841, -1048.558772, 1000]
    - [learner_rollouts, 1511.920515, -1273.983357, 1000]
    - [learner_rollouts, 817.7582934, -1480.602437, 1000]
    - [learner_rollouts, 1877.986982, -862.6873831, 1000]
    - [learner_rollouts, 1873.118066, -975.4346026, 1000]
    - [learner_rollouts, 981.7782378, -1504.931493, 1000]
    - [learner_rollouts, 1894.876581, -928.9884072, 1000]
    - [learner_rollouts, 1280.219958, -887.8593653, 1000]
    - [learner_rollouts, 1905.353588, -1025.685476, 1000]
    - [learner_rollouts, 1879.304067, -978.8203517, 1000]
    - [learner_rollouts, 2183.754073, -751.5201276, 1000]
    - [learner_rollouts, 1740.452726, -935.8961104, 1000]
    - [learner_rollouts, 2474.610695, -604.6696836, 1000]
    - [learner_rollouts, 2518.027401, -674.48478, 1000]
    - [learner_rollouts, 1872.329346, -1010.778367, 1000]
    - [learner_rollouts, 1738.344496, -1069.7101, 1000]
    - [learner_rollouts, 1457.239224, -1122.741577, 1000]
    - [learner_rollouts, 1771.37052, -935.1549282, 1000]
    - [learner_rollouts, 1239.116697, -1311.083011, 1000]
    - [learner_rollouts, 1923.876221, -908.8278742, 1000]
    - [learner_rollouts, 1963.323759, -798.0144207, 1000]
    - [learner_rollouts, 1324.382224, -1303.978068, 1000]
    - [learner_rollouts, 1775.362518, -911.5303652, 1000]
    - [learner_rollouts, 2755.886208, -362.4144746, 1000]
    - [learner_rollouts, 678.0328914, -1591.8937, 1000]
    - [learner_rollouts, 2314.094946, -794.8644676, 1000]
    - [learner_rollouts, 1395.913351, -1202.914693, 1000]
    - [learner_rollouts, 947.7659096, -1456.444904, 1000]
wasserstein:
  w1: 5.340866543
  w2: 6.464146197
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std (the discriminator's standardisation)
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 12.37084886

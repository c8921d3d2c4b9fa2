# treward evaluate --reward runs/hopper_airl_both_s0/discriminator.bin --policy runs/hopper_airl_both_s0/policy.bin --bag hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
reward_expression: AIRL f(s, s') = g(s) + 0.99 h(s') - h(s), g and h MLPs 11-64-64-1, recovered reward g(s), 9986 parameters
reward_parameters: 9986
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
  policy_file: runs/hopper_airl_both_s0/policy.bin
  pooled:
    episodes: 30
    return_mean: 3284.090345
    return_std: 15.39728996
    mean_x_velocity: 2.284956692
    mean_length: 1000
  std_of_seed_means: 4.915792448
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3279.804411
        return_std: 13.99969952
        mean_x_velocity: 2.280670174
        mean_length: 1000
        returns: [3272.642708, 3281.535366, 3256.509343, 3273.27217, 3267.36194, 3280.830988, 3276.095425, 3310.540755, 3287.082461, 3292.172957]
        x_velocities: [2.273507322, 2.282399018, 2.257368846, 2.274119698, 2.26823189, 2.281701075, 2.276964, 2.311419646, 2.287933817, 2.293056428]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3290.973629
        return_std: 17.48517783
        mean_x_velocity: 2.291847054
        mean_length: 1000
        returns: [3302.419123, 3276.517949, 3311.422554, 3275.904334, 3296.648252, 3260.710995, 3298.168171, 3308.502168, 3309.239703, 3270.203041]
        x_velocities: [2.303299327, 2.277370644, 2.312322872, 2.276761684, 2.297526411, 2.261562453, 2.299021871, 2.309393609, 2.310140841, 2.271070829]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3281.492996
        return_std: 11.70519278
        mean_x_velocity: 2.282352848
        mean_length: 1000
        returns: [3271.863105, 3271.600223, 3299.701014, 3283.319171, 3276.676171, 3268.403058, 3281.750494, 3302.47536, 3289.630056, 3269.511307]
        x_velocities: [2.272722539, 2.272459475, 2.300565823, 2.284176506, 2.27752764, 2.269250416, 2.282600594, 2.303370592, 2.290484316, 2.270370577]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/hopper_expert.bin
  pooled:
    episodes: 30
    return_mean: 2463.934307
    return_std: 577.518711
    mean_x_velocity: 2.418037298
    mean_length: 721.2
  std_of_seed_means: 83.41120646
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2581.399178
        return_std: 583.5519365
        mean_x_velocity: 2.424354855
        mean_length: 754.6
        returns: [3379.653408, 1932.947694, 3445.971063, 2782.209376, 2411.215829, 2084.144846, 3360.933049, 2369.580221, 1956.855635, 2090.480656]
        x_velocities: [2.380447263, 2.380101647, 2.446761558, 2.431391836, 2.475199408, 2.428693264, 2.361713866, 2.495780048, 2.409985023, 2.433474635]
        lengths: [1000, 572, 1000, 811, 694, 608, 1000, 678, 574, 609]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2414.563876
        return_std: 558.7470996
        mean_x_velocity: 2.423980192
        mean_length: 705
        returns: [1916.121119, 1937.215737, 2324.675437, 2165.87632, 3452.093117, 2140.684079, 2770.105381, 1901.658318, 3394.744669, 2142.464586]
        x_velocities: [2.380218985, 2.399445559, 2.501846279, 2.449704604, 2.463285017, 2.420473811, 2.416475644, 2.378538454, 2.395544166, 2.434269401]
        lengths: [567, 570, 664, 628, 997, 626, 811, 563, 1000, 624]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2395.839866
        return_std: 571.821749
        mean_x_velocity: 2.405776848
        mean_length: 704
        returns: [1944.573461, 2991.053858, 2013.46254, 2325.080912, 1990.215745, 3349.412828, 2008.431155, 2060.917044, 1893.431686, 3381.819434]
        x_velocities: [2.376814659, 2.46268309, 2.419266494, 2.435202076, 2.397103371, 2.350209035, 2.416519044, 2.441425832, 2.37593357, 2.382611304]
        lengths: [576, 864, 589, 677, 586, 1000, 588, 599, 561, 1000]
expert_demos:
  episodes: 100
  return_mean: 2896.27899
  return_std: 627.2191142
expert_reference: expert_demos
expert_return: 2896.27899
return_ratio: 1.133899861
correlation:
  pearson: 0.1951129008
  pearson_without_learner: 0.9741180139
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of the AIRL recovered reward g(s)
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 1038.625952, 615]
    - [expert_policy_rollouts, 2415.016147, 1248.081932, 694]
    - [expert_policy_rollouts, 3387.591443, 1447.467519, 1000]
    - [expert_policy_rollouts, 2084.353348, 1001.492151, 609]
    - [expert_policy_rollouts, 3296.192459, 1498.286021, 1000]
    - [expert_policy_rollouts, 2962.441948, 1360.731118, 857]
    - [expert_policy_rollouts, 2101.138328, 1089.632111, 615]
    - [expert_policy_rollouts, 3376.881325, 1526.002012, 1000]
    - [expert_policy_rollouts, 1881.148712, 900.5414003, 558]
    - [expert_policy_rollouts, 1892.253901, 930.0835741, 561]
    - [expert_policy_rollouts, 3342.698954, 1480.512404, 1000]
    - [expert_policy_rollouts, 2858.172387, 1368.873737, 827]
    - [expert_policy_rollouts, 2063.049775, 1031.333786, 603]
    - [expert_policy_rollouts, 2754.524868, 1256.883204, 803]
    - [expert_policy_rollouts, 1902.00548, 972.1491519, 563]
    - [expert_policy_rollouts, 2355.665594, 1187.940735, 690]
    - [expert_policy_rollouts, 3411.334743, 1556.891965, 1000]
    - [expert_policy_rollouts, 3313.238531, 1540.338526, 1000]
    - [expert_policy_rollouts, 3347.450402, 1543.96108, 1000]
    - [expert_policy_rollouts, 2111.066679, 1052.422528, 617]
    - [expert_policy_rollouts, 2801.170187, 1347.692105, 814]
    - [expert_policy_rollouts, 1902.301164, 952.8399391, 564]
    - [expert_policy_rollouts, 2198.966202, 1010.981166, 640]
    - [expert_policy_rollouts, 3354.748848, 1470.440741, 1000]
    - [expert_policy_rollouts, 3388.446619, 1494.377133, 1000]
    - [expert_policy_rollouts, 3355.262676, 1583.426337, 1000]
    - [expert_policy_rollouts, 2391.464557, 1184.772579, 693]
    - [expert_policy_rollouts, 2804.322816, 1297.616066, 819]
    - [expert_policy_rollouts, 2843.594141, 1184.402127, 830]
    - [expert_policy_rollouts, 1939.166559, 991.0675195, 573]
    - [expert_policy_rollouts, 3377.31092, 1556.064142, 1000]
    - [expert_policy_rollouts, 2817.246567, 1274.866, 824]
    - [expert_policy_rollouts, 2829.605766, 1324.778054, 826]
    - [expert_policy_rollouts, 2195.366114, 1049.236742, 640]
    - [expert_policy_rollouts, 1964.933583, 925.1993525, 578]
    - [expert_policy_rollouts, 1925.718408, 996.2378107, 570]
    - [expert_policy_rollouts, 3336.98401, 1602.588144, 1000]
    - [expert_policy_rollouts, 1969.879389, 915.9977138, 578]
    - [expert_policy_rollouts, 3339.269664, 1517.637405, 1000]
    - [expert_policy_rollouts, 2613.449208, 1176.777269, 744]
    - [expert_policy_rollouts, 2115.782163, 999.3224353, 614]
    - [expert_policy_rollouts, 3026.759532, 1428.38846, 886]
    - [expert_policy_rollouts, 1909.161281, 962.4378874, 564]
    - [expert_policy_rollouts, 3377.520915, 1556.076457, 1000]
    - [expert_policy_rollouts, 3404.78196, 1490.773208, 1000]
    - [expert_policy_rollouts, 1950.96442, 897.5227381, 575]
    - [expert_policy_rollouts, 1898.119469, 948.9274578, 562]
    - [expert_policy_rollouts, 1970.540393, 924.7303577, 582]
    - [expert_policy_rollouts, 3020.859916, 1407.890623, 884]
    - [expert_policy_rollouts, 3381.750612, 1550.407938, 1000]
    - [non_expert_demos, 356.8176428, -366.2537709, 138]
    - [non_expert_demos, 524.5630916, -325.554925, 175]
    - [non_expert_demos, 539.4126617, -304.9844345, 177]
    - [non_expert_demos, 16.02808935, -103.5481205, 23]
    - [non_expert_demos, 48.0373694, -266.1810848, 69]
    - [non_expert_demos, 548.4131757, -259.7451186, 178]
    - [non_expert_demos, 549.3959249, -286.8007767, 181]
    - [non_expert_demos, 624.7874542, -329.1466275, 207]
    - [non_expert_demos, 549.0829718, -236.3615527, 179]
    - [non_expert_demos, 552.783422, -254.0416216, 178]
    - [non_expert_demos, 19.10565975, -106.6013871, 24]
    - [non_expert_demos, 39.56042605, -227.4581113, 55]
    - [non_expert_demos, 557.0191899, -256.6903979, 180]
    - [non_expert_demos, 558.5926988, -246.908438, 180]
    - [non_expert_demos, 502.0277962, -251.9813927, 167]
    - [non_expert_demos, 573.8676708, -281.0390915, 184]
    - [non_expert_demos, 349.484184, -433.21925, 137]
    - [non_expert_demos, 358.5263713, -412.5362207, 140]
    - [non_expert_demos, 542.6291692, -285.9375054, 177]
    - [non_expert_demos, 553.5837508, -260.5730985, 178]
    - [learner_rollouts, 3274.980577, 20.18656029, 1000]
    - [learner_rollouts, 3287.091872, 139.7240337, 1000]
    - [learner_rollouts, 3264.629549, -34.207699, 1000]
    - [learner_rollouts, 3316.793143, -28.62843527, 1000]
    - [learner_rollouts, 3290.564267, 15.70316926, 1000]
    - [learner_rollouts, 3309.430418, -60.51480674, 1000]
    - [learner_rollouts, 3282.884333, 4.377758362, 1000]
    - [learner_rollouts, 3290.050073, 63.86660108, 1000]
    - [learner_rollouts, 3270.657926, 6.496051748, 1000]
    - [learner_rollouts, 3278.782691, 50.83198345, 1000]
    - [learner_rollouts, 3248.800366, -9.785722043, 1000]
    - [learner_rollouts, 3269.046304, 41.0727654, 1000]
    - [learner_rollouts, 3254.80482, -37.94080913, 1000]
    - [learner_rollouts, 3279.812227, 75.29785591, 1000]
    - [learner_rollouts, 3277.248204, 35.92542417, 1000]
    - [learner_rollouts, 3313.256563, -58.4328998, 1000]
    - [learner_rollouts, 3276.287183, 24.9211569, 1000]
    - [learner_rollouts, 3312.560921, 0.2618414752, 1000]
    - [learner_rollouts, 3267.945974, -6.892281441, 1000]
    - [learner_rollouts, 3291.111548, 129.139947, 1000]
    - [learner_rollouts, 3264.541066, 25.40362032, 1000]
    - [learner_rollouts, 3266.085922, -3.16729192, 1000]
    - [learner_rollouts, 3274.370743, 7.37630491, 1000]
    - [learner_rollouts, 3292.504989, 118.381557, 1000]
    - [learner_rollouts, 3297.263393, 140.4998372, 1000]
    - [learner_rollouts, 3293.358575, 132.1229846, 1000]
    - [learner_rollouts, 3293.3852, 133.3645434, 1000]
    - [learner_rollouts, 3283.512456, 65.68689698, 1000]
    - [learner_rollouts, 3275.213379, 17.42640291, 1000]
    - [learner_rollouts, 3282.288424, 43.51743564, 1000]
    - [learner_rollouts, 3284.485336, -37.38524879, 1000]
    - [learner_rollouts, 3291.831536, 133.9203995, 1000]
    - [learner_rollouts, 3287.798015, 91.73164505, 1000]
    - [learner_rollouts, 3274.928067, -63.18706174, 1000]
    - [learner_rollouts, 3267.905822, 17.5831312, 1000]
    - [learner_rollouts, 3272.85326, 69.72591603, 1000]
    - [learner_rollouts, 3265.071991, -18.76018688, 1000]
    - [learner_rollouts, 3299.332763, -22.3442118, 1000]
    - [learner_rollouts, 3261.248212, -28.94376148, 1000]
    - [learner_rollouts, 3309.849998, -26.15823335, 1000]
    - [learner_rollouts, 3281.201575, 39.65200676, 1000]
    - [learner_rollouts, 3288.875341, 15.97369961, 1000]
    - [learner_rollouts, 3298.640628, 11.9674711, 1000]
    - [learner_rollouts, 3278.644595, 12.86243382, 1000]
    - [learner_rollouts, 3285.849841, 99.18272055, 1000]
    - [learner_rollouts, 3301.282668, -68.5788945, 1000]
    - [learner_rollouts, 3329.727637, -18.96100083, 1000]
    - [learner_rollouts, 3286.415491, 119.5562973, 1000]
    - [learner_rollouts, 3295.458526, 143.0807813, 1000]
    - [learner_rollouts, 3268.331232, 0.5573841233, 1000]
    - [learner_rollouts, 3311.837178, 35.83531856, 1000]
    - [learner_rollouts, 3285.460922, 123.9058553, 1000]
    - [learner_rollouts, 3281.789503, 64.65690639, 1000]
    - [learner_rollouts, 3300.845559, 123.4824877, 1000]
    - [learner_rollouts, 3260.365386, -37.06665089, 1000]
    - [learner_rollouts, 3277.423741, 95.04953375, 1000]
    - [learner_rollouts, 3308.934573, -36.29871081, 1000]
    - [learner_rollouts, 3275.591897, 110.3078589, 1000]
    - [learner_rollouts, 3292.837552, 37.01682464, 1000]
    - [learner_rollouts, 3295.752483, 55.10848936, 1000]
    - [learner_rollouts, 3273.754392, 4.668398271, 1000]
    - [learner_rollouts, 3272.651538, -31.73343984, 1000]
    - [learner_rollouts, 3277.506632, 14.62902391, 1000]
    - [learner_rollouts, 3314.458875, -28.65471215, 1000]
    - [learner_rollouts, 3274.337155, 77.57384683, 1000]
    - [learner_rollouts, 3273.451747, 100.2096235, 1000]
    - [learner_rollouts, 3310.85613, -79.5828393, 1000]
    - [learner_rollouts, 3269.627516, 60.28240029, 1000]
    - [learner_rollouts, 3270.092037, 70.90660411, 1000]
    - [learner_rollouts, 3274.123239, 109.267598, 1000]
    - [learner_rollouts, 3283.044271, 62.76572367, 1000]
    - [learner_rollouts, 3271.899934, -23.65043333, 1000]
    - [learner_rollouts, 3289.265209, 93.04828624, 1000]
    - [learner_rollouts, 3324.301241, -103.4881768, 1000]
    - [learner_rollouts, 3295.145869, 102.832266, 1000]
    - [learner_rollouts, 3283.663734, 55.23559683, 1000]
    - [learner_rollouts, 3288.432456, 26.74444609, 1000]
    - [learner_rollouts, 3311.381227, -37.3184878, 1000]
    - [learner_rollouts, 3279.006185, 97.4097979, 1000]
    - [learner_rollouts, 3279.116494, 69.41504573, 1000]
wasserstein:
  w1: 1.273213052
  w2: 1.526052969
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std (the discriminator's standardisation)
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 11.1780745

# treward evaluate --reward runs/hopper_gail_s0/discriminator.bin --policy runs/hopper_gail_s0/policy.bin --bag hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
reward_expression: GAIL discriminator D(s, s'), MLP 22-64-64-1, reward -log(1 - D), 5697 parameters
reward_parameters: 5697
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
  policy_file: runs/hopper_gail_s0/policy.bin
  pooled:
    episodes: 30
    return_mean: 816.1666716
    return_std: 307.4099409
    mean_x_velocity: 2.090218597
    mean_length: 255.4333333
  std_of_seed_means: 92.77386734
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 752.1467073
        return_std: 330.3580316
        mean_x_velocity: 2.011082687
        mean_length: 239.6
        returns: [1012.367309, 352.2909758, 1025.133394, 1029.239524, 1023.853419, 349.1598607, 339.6013165, 349.3133511, 1022.305158, 1018.202764]
        x_velocities: [2.320078405, 1.572261882, 2.307710621, 2.299672886, 2.303583125, 1.568146011, 1.554180786, 1.56926815, 2.309243868, 2.306681136]
        lengths: [305, 137, 310, 312, 310, 136, 133, 136, 309, 308]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 748.9971759
        return_std: 328.8939101
        mean_x_velocity: 2.014253917
        mean_length: 238.3
        returns: [342.7772609, 1016.926871, 1015.770923, 343.9874895, 1027.959586, 1002.850905, 1018.555658, 346.0445589, 352.2404412, 1022.858066]
        x_velocities: [1.558828042, 2.302541018, 2.309537228, 1.567853659, 2.338357341, 2.310552401, 2.307853045, 1.564089562, 1.571898735, 2.311028135]
        lengths: [134, 308, 307, 134, 308, 303, 308, 135, 137, 309]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 947.3561316
        return_std: 200.9328515
        mean_x_velocity: 2.245319188
        mean_length: 288.4
        returns: [345.8489986, 1015.232493, 1021.868252, 1012.911499, 1030.377117, 984.7958029, 1028.046137, 1017.120735, 1020.49234, 996.8679412]
        x_velocities: [1.562627998, 2.31858292, 2.30783046, 2.321862313, 2.335382169, 2.316659686, 2.349508634, 2.313926791, 2.314130912, 2.312679995]
        lengths: [135, 306, 309, 305, 309, 297, 307, 307, 308, 301]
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
return_ratio: 0.2817983607
correlation:
  pearson: 0.979025452
  pearson_without_learner: 0.9891206362
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 1024.589467, 615]
    - [expert_policy_rollouts, 2415.016147, 1147.507627, 694]
    - [expert_policy_rollouts, 3387.591443, 1554.323072, 1000]
    - [expert_policy_rollouts, 2084.353348, 1038.462114, 609]
    - [expert_policy_rollouts, 3296.192459, 1627.493529, 1000]
    - [expert_policy_rollouts, 2962.441948, 1310.709517, 857]
    - [expert_policy_rollouts, 2101.138328, 1081.879757, 615]
    - [expert_policy_rollouts, 3376.881325, 1598.673539, 1000]
    - [expert_policy_rollouts, 1881.148712, 910.8980103, 558]
    - [expert_policy_rollouts, 1892.253901, 915.7117011, 561]
    - [expert_policy_rollouts, 3342.698954, 1511.530432, 1000]
    - [expert_policy_rollouts, 2858.172387, 1183.656674, 827]
    - [expert_policy_rollouts, 2063.049775, 972.9545488, 603]
    - [expert_policy_rollouts, 2754.524868, 1158.061388, 803]
    - [expert_policy_rollouts, 1902.00548, 903.8366288, 563]
    - [expert_policy_rollouts, 2355.665594, 1170.609961, 690]
    - [expert_policy_rollouts, 3411.334743, 1516.057349, 1000]
    - [expert_policy_rollouts, 3313.238531, 1625.418423, 1000]
    - [expert_policy_rollouts, 3347.450402, 1551.729361, 1000]
    - [expert_policy_rollouts, 2111.066679, 1063.262682, 617]
    - [expert_policy_rollouts, 2801.170187, 1198.040974, 814]
    - [expert_policy_rollouts, 1902.301164, 914.8184537, 564]
    - [expert_policy_rollouts, 2198.966202, 1091.040328, 640]
    - [expert_policy_rollouts, 3354.748848, 1551.138324, 1000]
    - [expert_policy_rollouts, 3388.446619, 1497.635453, 1000]
    - [expert_policy_rollouts, 3355.262676, 1528.282841, 1000]
    - [expert_policy_rollouts, 2391.464557, 1145.252297, 693]
    - [expert_policy_rollouts, 2804.322816, 1241.280624, 819]
    - [expert_policy_rollouts, 2843.594141, 1344.380341, 830]
    - [expert_policy_rollouts, 1939.166559, 945.2698902, 573]
    - [expert_policy_rollouts, 3377.31092, 1499.450457, 1000]
    - [expert_policy_rollouts, 2817.246567, 1293.293819, 824]
    - [expert_policy_rollouts, 2829.605766, 1286.95401, 826]
    - [expert_policy_rollouts, 2195.366114, 1085.628923, 640]
    - [expert_policy_rollouts, 1964.933583, 900.6318911, 578]
    - [expert_policy_rollouts, 1925.718408, 922.0709963, 570]
    - [expert_policy_rollouts, 3336.98401, 1547.68896, 1000]
    - [expert_policy_rollouts, 1969.879389, 893.6181861, 578]
    - [expert_policy_rollouts, 3339.269664, 1589.900163, 1000]
    - [expert_policy_rollouts, 2613.449208, 1155.330697, 744]
    - [expert_policy_rollouts, 2115.782163, 1000.293597, 614]
    - [expert_policy_rollouts, 3026.759532, 1391.595041, 886]
    - [expert_policy_rollouts, 1909.161281, 901.5620104, 564]
    - [expert_policy_rollouts, 3377.520915, 1459.87757, 1000]
    - [expert_policy_rollouts, 3404.78196, 1461.889142, 1000]
    - [expert_policy_rollouts, 1950.96442, 888.2991489, 575]
    - [expert_policy_rollouts, 1898.119469, 904.9737778, 562]
    - [expert_policy_rollouts, 1970.540393, 947.4319706, 582]
    - [expert_policy_rollouts, 3020.859916, 1377.46296, 884]
    - [expert_policy_rollouts, 3381.750612, 1543.924077, 1000]
    - [non_expert_demos, 356.8176428, 27.23175548, 138]
    - [non_expert_demos, 524.5630916, 28.72645177, 175]
    - [non_expert_demos, 539.4126617, 36.40354609, 177]
    - [non_expert_demos, 16.02808935, 5.124769059, 23]
    - [non_expert_demos, 48.0373694, 17.34086281, 69]
    - [non_expert_demos, 548.4131757, 40.24593882, 178]
    - [non_expert_demos, 549.3959249, 30.08948754, 181]
    - [non_expert_demos, 624.7874542, 76.00303263, 207]
    - [non_expert_demos, 549.0829718, 45.22629204, 179]
    - [non_expert_demos, 552.783422, 41.83397926, 178]
    - [non_expert_demos, 19.10565975, 4.324690864, 24]
    - [non_expert_demos, 39.56042605, 13.55361066, 55]
    - [non_expert_demos, 557.0191899, 40.03188857, 180]
    - [non_expert_demos, 558.5926988, 40.58922458, 180]
    - [non_expert_demos, 502.0277962, 20.04802479, 167]
    - [non_expert_demos, 573.8676708, 28.08843974, 184]
    - [non_expert_demos, 349.484184, 23.73334217, 137]
    - [non_expert_demos, 358.5263713, 33.45146918, 140]
    - [non_expert_demos, 542.6291692, 34.44915449, 177]
    - [non_expert_demos, 553.5837508, 37.70258067, 178]
    - [learner_rollouts, 345.8624988, 84.28623532, 135]
    - [learner_rollouts, 1020.427213, 192.738887, 306]
    - [learner_rollouts, 351.4299458, 85.60199389, 137]
    - [learner_rollouts, 1013.806013, 169.4875026, 305]
    - [learner_rollouts, 349.2003049, 85.91125211, 136]
    - [learner_rollouts, 354.2184682, 88.99938332, 138]
    - [learner_rollouts, 351.3735769, 88.16436044, 137]
    - [learner_rollouts, 1019.008381, 181.859362, 307]
    - [learner_rollouts, 1015.517095, 174.638806, 306]
    - [learner_rollouts, 1025.606794, 219.9167555, 307]
    - [learner_rollouts, 345.9610057, 84.70901921, 135]
    - [learner_rollouts, 346.2991546, 85.8977172, 135]
    - [learner_rollouts, 1024.080603, 215.1808066, 307]
    - [learner_rollouts, 347.9593841, 86.93518948, 136]
    - [learner_rollouts, 1012.631099, 171.2889931, 305]
    - [learner_rollouts, 346.0014257, 86.21321791, 135]
    - [learner_rollouts, 1026.771878, 219.6709368, 308]
    - [learner_rollouts, 352.2605138, 85.15573873, 137]
    - [learner_rollouts, 347.6312324, 86.59143108, 136]
    - [learner_rollouts, 1004.861385, 177.8953754, 303]
    - [learner_rollouts, 1013.0152, 175.1578984, 305]
    - [learner_rollouts, 1022.636344, 216.0074446, 307]
    - [learner_rollouts, 996.7310575, 174.8490088, 301]
    - [learner_rollouts, 1021.775993, 204.4012903, 309]
    - [learner_rollouts, 348.0817079, 87.77250484, 136]
    - [learner_rollouts, 1022.427283, 218.9836109, 307]
    - [learner_rollouts, 342.9184469, 84.48574244, 134]
    - [learner_rollouts, 339.6642809, 83.73372773, 133]
    - [learner_rollouts, 355.4020114, 86.72129213, 138]
    - [learner_rollouts, 1013.795714, 182.3211511, 305]
    - [learner_rollouts, 349.1937994, 85.15604815, 136]
    - [learner_rollouts, 351.2187001, 86.69468173, 137]
    - [learner_rollouts, 1027.911135, 210.9492901, 307]
    - [learner_rollouts, 1009.66991, 181.4550164, 305]
    - [learner_rollouts, 342.5682993, 83.95742198, 134]
    - [learner_rollouts, 347.9188312, 88.98470152, 136]
    - [learner_rollouts, 1023.903188, 189.380418, 310]
    - [learner_rollouts, 340.8578023, 80.42269792, 133]
    - [learner_rollouts, 994.4573577, 164.7811853, 300]
    - [learner_rollouts, 985.775407, 148.6668167, 297]
    - [learner_rollouts, 1008.492047, 184.0968147, 304]
    - [learner_rollouts, 347.8373843, 86.96191736, 136]
    - [learner_rollouts, 1022.897304, 222.9002739, 306]
    - [learner_rollouts, 345.9494936, 84.11367259, 135]
    - [learner_rollouts, 998.0340298, 174.2494344, 301]
    - [learner_rollouts, 1025.042549, 196.1047609, 311]
    - [learner_rollouts, 1020.998913, 195.5892919, 305]
    - [learner_rollouts, 1001.273394, 182.3233909, 301]
    - [learner_rollouts, 353.4026983, 82.84788166, 137]
    - [learner_rollouts, 355.3224972, 85.88172752, 138]
    - [learner_rollouts, 352.5372231, 86.11167287, 137]
    - [learner_rollouts, 346.1978924, 84.35332511, 135]
    - [learner_rollouts, 1019.199655, 193.0998746, 306]
    - [learner_rollouts, 1020.090576, 213.8031319, 306]
    - [learner_rollouts, 996.4799044, 169.3170531, 301]
    - [learner_rollouts, 1025.701342, 207.3589144, 307]
    - [learner_rollouts, 1024.409309, 184.1757882, 310]
    - [learner_rollouts, 343.0586912, 85.83938131, 134]
    - [learner_rollouts, 1018.404862, 190.241373, 305]
    - [learner_rollouts, 339.5831209, 83.3327555, 133]
    - [learner_rollouts, 1027.55825, 194.8503857, 310]
    - [learner_rollouts, 342.7816185, 85.87117699, 134]
    - [learner_rollouts, 982.3544519, 155.0739006, 296]
    - [learner_rollouts, 348.1987215, 85.62178568, 136]
    - [learner_rollouts, 354.1806814, 86.24857158, 138]
    - [learner_rollouts, 1007.317151, 180.992794, 303]
    - [learner_rollouts, 349.2470169, 83.67709622, 136]
    - [learner_rollouts, 1008.211955, 183.4004952, 304]
    - [learner_rollouts, 352.2797957, 84.56029012, 137]
    - [learner_rollouts, 1027.802774, 192.2553046, 311]
    - [learner_rollouts, 1022.135542, 203.3917597, 309]
    - [learner_rollouts, 355.7371906, 85.90220725, 138]
    - [learner_rollouts, 992.1137468, 162.3323317, 299]
    - [learner_rollouts, 1022.615903, 214.5949611, 307]
    - [learner_rollouts, 346.1226993, 86.59771861, 135]
    - [learner_rollouts, 1021.832587, 174.0448695, 309]
    - [learner_rollouts, 347.8344676, 89.19595365, 136]
    - [learner_rollouts, 344.8311825, 86.3703599, 135]
    - [learner_rollouts, 347.8892702, 85.15833682, 136]
    - [learner_rollouts, 995.0419372, 160.2597217, 300]
wasserstein:
  w1: 2.76841316
  w2: 3.172168524
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 7663
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std (the discriminator's standardisation)
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 11.00092135

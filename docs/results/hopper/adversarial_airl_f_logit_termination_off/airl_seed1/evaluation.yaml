# treward evaluate --reward runs/airl_both_hopper_s1/discriminator.bin --policy runs/airl_both_hopper_s1/policy.bin --bag hopper_demo.bag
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
  policy_file: runs/airl_both_hopper_s1/policy.bin
  pooled:
    episodes: 30
    return_mean: 9.172057307
    return_std: 0.2166167429
    mean_x_velocity: -0.766825621
    mean_length: 39.66666667
  std_of_seed_means: 0.03537034557
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 9.210592837
        return_std: 0.1881164783
        mean_x_velocity: -0.7643043789
        mean_length: 39.4
        returns: [9.417203079, 9.117997666, 9.291260015, 9.617167401, 8.92599472, 9.241159012, 9.059789471, 9.174253505, 9.20801346, 9.053090038]
        x_velocities: [-0.7566584324, -0.7701903301, -0.7598868487, -0.7515360519, -0.7692376483, -0.7671160912, -0.7716354875, -0.7687752094, -0.7620251004, -0.7659825887]
        lengths: [39, 40, 39, 39, 39, 40, 40, 40, 39, 39]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 9.180409312
        return_std: 0.2315972283
        mean_x_velocity: -0.7674288619
        mean_length: 39.8
        returns: [9.075468281, 8.756422378, 9.289699441, 8.759206642, 9.226767373, 9.229445232, 9.273522447, 9.422723525, 9.374429996, 9.396407803]
        x_velocities: [-0.7712548175, -0.7792246044, -0.765889654, -0.7791411517, -0.7674731312, -0.7674108391, -0.7603470104, -0.7625676426, -0.7637845884, -0.7571951796]
        lengths: [40, 40, 40, 40, 40, 40, 39, 40, 40, 39]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 9.125169771
        return_std: 0.2190665887
        mean_x_velocity: -0.7687436221
        mean_length: 39.8
        returns: [8.888648317, 8.849537523, 9.276106697, 9.246385438, 9.37423439, 9.203654479, 9.198489387, 9.348783689, 8.695204389, 9.170653405]
        x_velocities: [-0.7759190084, -0.7768982392, -0.766232254, -0.7669740177, -0.7577599713, -0.768050089, -0.7622569059, -0.758418618, -0.7860576311, -0.768869487]
        lengths: [40, 40, 40, 40, 39, 40, 39, 39, 41, 40]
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
return_ratio: 0.003166841778
correlation:
  pearson: 0.9680025185
  pearson_without_learner: 0.9660054247
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of the AIRL recovered reward g(s)
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 1106.155805, 615]
    - [expert_policy_rollouts, 2415.016147, 1058.29842, 694]
    - [expert_policy_rollouts, 3387.591443, 1701.84301, 1000]
    - [expert_policy_rollouts, 2084.353348, 1114.868178, 609]
    - [expert_policy_rollouts, 3296.192459, 1518.815108, 1000]
    - [expert_policy_rollouts, 2962.441948, 1510.29364, 857]
    - [expert_policy_rollouts, 2101.138328, 1077.231897, 615]
    - [expert_policy_rollouts, 3376.881325, 1734.259623, 1000]
    - [expert_policy_rollouts, 1881.148712, 932.4007509, 558]
    - [expert_policy_rollouts, 1892.253901, 946.1498335, 561]
    - [expert_policy_rollouts, 3342.698954, 1587.927242, 1000]
    - [expert_policy_rollouts, 2858.172387, 1407.774714, 827]
    - [expert_policy_rollouts, 2063.049775, 1111.36943, 603]
    - [expert_policy_rollouts, 2754.524868, 1293.864165, 803]
    - [expert_policy_rollouts, 1902.00548, 966.8799415, 563]
    - [expert_policy_rollouts, 2355.665594, 1218.990526, 690]
    - [expert_policy_rollouts, 3411.334743, 1640.926735, 1000]
    - [expert_policy_rollouts, 3313.238531, 1664.161155, 1000]
    - [expert_policy_rollouts, 3347.450402, 1653.115355, 1000]
    - [expert_policy_rollouts, 2111.066679, 1092.402782, 617]
    - [expert_policy_rollouts, 2801.170187, 1346.368453, 814]
    - [expert_policy_rollouts, 1902.301164, 986.5747958, 564]
    - [expert_policy_rollouts, 2198.966202, 1060.694575, 640]
    - [expert_policy_rollouts, 3354.748848, 1623.494804, 1000]
    - [expert_policy_rollouts, 3388.446619, 1577.61187, 1000]
    - [expert_policy_rollouts, 3355.262676, 1649.119487, 1000]
    - [expert_policy_rollouts, 2391.464557, 1066.152584, 693]
    - [expert_policy_rollouts, 2804.322816, 1419.432763, 819]
    - [expert_policy_rollouts, 2843.594141, 1393.38699, 830]
    - [expert_policy_rollouts, 1939.166559, 998.2537151, 573]
    - [expert_policy_rollouts, 3377.31092, 1758.6101, 1000]
    - [expert_policy_rollouts, 2817.246567, 1404.950756, 824]
    - [expert_policy_rollouts, 2829.605766, 1442.197968, 826]
    - [expert_policy_rollouts, 2195.366114, 1093.47574, 640]
    - [expert_policy_rollouts, 1964.933583, 1003.350907, 578]
    - [expert_policy_rollouts, 1925.718408, 986.2165917, 570]
    - [expert_policy_rollouts, 3336.98401, 1646.197129, 1000]
    - [expert_policy_rollouts, 1969.879389, 990.0175674, 578]
    - [expert_policy_rollouts, 3339.269664, 1545.997356, 1000]
    - [expert_policy_rollouts, 2613.449208, 1251.112146, 744]
    - [expert_policy_rollouts, 2115.782163, 1125.662789, 614]
    - [expert_policy_rollouts, 3026.759532, 1471.433935, 886]
    - [expert_policy_rollouts, 1909.161281, 986.2776659, 564]
    - [expert_policy_rollouts, 3377.520915, 1760.500451, 1000]
    - [expert_policy_rollouts, 3404.78196, 1753.193764, 1000]
    - [expert_policy_rollouts, 1950.96442, 967.3798888, 575]
    - [expert_policy_rollouts, 1898.119469, 951.0764341, 562]
    - [expert_policy_rollouts, 1970.540393, 1003.629399, 582]
    - [expert_policy_rollouts, 3020.859916, 1483.572176, 884]
    - [expert_policy_rollouts, 3381.750612, 1795.995894, 1000]
    - [non_expert_demos, 356.8176428, -327.4853835, 138]
    - [non_expert_demos, 524.5630916, -418.549947, 175]
    - [non_expert_demos, 539.4126617, -491.8868716, 177]
    - [non_expert_demos, 16.02808935, -17.79466898, 23]
    - [non_expert_demos, 48.0373694, -97.26159119, 69]
    - [non_expert_demos, 548.4131757, -477.8629504, 178]
    - [non_expert_demos, 549.3959249, -405.9483209, 181]
    - [non_expert_demos, 624.7874542, -412.6044244, 207]
    - [non_expert_demos, 549.0829718, -390.388648, 179]
    - [non_expert_demos, 552.783422, -445.1939931, 178]
    - [non_expert_demos, 19.10565975, -18.57649406, 24]
    - [non_expert_demos, 39.56042605, -56.39613693, 55]
    - [non_expert_demos, 557.0191899, -426.310788, 180]
    - [non_expert_demos, 558.5926988, -459.758945, 180]
    - [non_expert_demos, 502.0277962, -349.1300981, 167]
    - [non_expert_demos, 573.8676708, -404.8078253, 184]
    - [non_expert_demos, 349.484184, -293.7354524, 137]
    - [non_expert_demos, 358.5263713, -355.8848394, 140]
    - [non_expert_demos, 542.6291692, -521.8321324, 177]
    - [non_expert_demos, 553.5837508, -461.7821105, 178]
    - [learner_rollouts, 9.22810419, -127.8979946, 39]
    - [learner_rollouts, 9.556092916, -126.0852469, 39]
    - [learner_rollouts, 9.256997661, -129.0005042, 39]
    - [learner_rollouts, 9.296050501, -126.5183103, 39]
    - [learner_rollouts, 9.237681014, -130.1460697, 40]
    - [learner_rollouts, 9.538810853, -126.3467842, 39]
    - [learner_rollouts, 9.470908686, -127.2394999, 39]
    - [learner_rollouts, 9.020397863, -132.3324736, 41]
    - [learner_rollouts, 9.225820087, -126.291469, 39]
    - [learner_rollouts, 9.024889935, -129.4090291, 40]
    - [learner_rollouts, 9.053587421, -131.1625048, 40]
    - [learner_rollouts, 9.531995705, -127.3589972, 40]
    - [learner_rollouts, 8.937441593, -128.4782134, 40]
    - [learner_rollouts, 8.996860523, -128.2257155, 39]
    - [learner_rollouts, 8.706564951, -131.6801811, 40]
    - [learner_rollouts, 9.402874577, -127.7153059, 40]
    - [learner_rollouts, 9.225381472, -130.1482662, 40]
    - [learner_rollouts, 8.760538077, -132.1402957, 40]
    - [learner_rollouts, 9.119647652, -127.7492377, 39]
    - [learner_rollouts, 9.479001801, -128.0156882, 39]
    - [learner_rollouts, 9.186846845, -128.6461545, 40]
    - [learner_rollouts, 9.07000762, -127.4496384, 39]
    - [learner_rollouts, 8.94134949, -130.1997773, 40]
    - [learner_rollouts, 9.379015693, -128.2068168, 40]
    - [learner_rollouts, 9.347878715, -126.9868762, 39]
    - [learner_rollouts, 9.366036691, -126.8631572, 39]
    - [learner_rollouts, 9.166863981, -130.1587602, 40]
    - [learner_rollouts, 9.155057742, -128.1033635, 40]
    - [learner_rollouts, 9.231604863, -128.5279922, 40]
    - [learner_rollouts, 9.192101303, -126.2386455, 39]
    - [learner_rollouts, 8.934218125, -129.4880178, 40]
    - [learner_rollouts, 9.155496028, -129.2031905, 39]
    - [learner_rollouts, 9.151974896, -127.2623329, 39]
    - [learner_rollouts, 8.608185261, -132.9781569, 40]
    - [learner_rollouts, 8.753896226, -131.4366016, 40]
    - [learner_rollouts, 9.139794499, -130.4297455, 40]
    - [learner_rollouts, 9.224116637, -126.7591248, 39]
    - [learner_rollouts, 8.986157771, -130.2809679, 40]
    - [learner_rollouts, 8.626759046, -129.8752229, 40]
    - [learner_rollouts, 9.330061187, -126.9403807, 39]
    - [learner_rollouts, 9.224510504, -128.4795278, 40]
    - [learner_rollouts, 9.168915759, -127.2870885, 39]
    - [learner_rollouts, 9.230811751, -129.9397255, 40]
    - [learner_rollouts, 8.751822924, -130.7369616, 40]
    - [learner_rollouts, 8.918616706, -132.0629937, 40]
    - [learner_rollouts, 9.102981736, -128.4810168, 39]
    - [learner_rollouts, 9.554580698, -126.6896849, 40]
    - [learner_rollouts, 9.430012969, -126.717466, 40]
    - [learner_rollouts, 8.791573299, -129.4756333, 40]
    - [learner_rollouts, 9.001010227, -127.9557096, 40]
    - [learner_rollouts, 9.256655841, -128.5974253, 40]
    - [learner_rollouts, 9.334509607, -126.5292893, 39]
    - [learner_rollouts, 9.04260374, -129.2344754, 39]
    - [learner_rollouts, 8.839307139, -131.5715755, 40]
    - [learner_rollouts, 9.077617401, -131.1839481, 40]
    - [learner_rollouts, 8.981047957, -130.0673194, 39]
    - [learner_rollouts, 9.249866847, -127.0245984, 40]
    - [learner_rollouts, 9.548527129, -125.9312545, 40]
    - [learner_rollouts, 9.041238823, -130.1351429, 40]
    - [learner_rollouts, 9.047378367, -127.4624782, 40]
    - [learner_rollouts, 9.482008743, -127.61013, 39]
    - [learner_rollouts, 9.435108203, -126.4775821, 40]
    - [learner_rollouts, 8.886165668, -131.7345493, 41]
    - [learner_rollouts, 9.615796651, -125.5855817, 38]
    - [learner_rollouts, 9.050143517, -128.5673372, 39]
    - [learner_rollouts, 9.425445751, -128.6229378, 40]
    - [learner_rollouts, 9.187780397, -126.716541, 39]
    - [learner_rollouts, 9.005770618, -129.9630021, 40]
    - [learner_rollouts, 9.344344817, -127.4747555, 39]
    - [learner_rollouts, 9.314143802, -128.4899141, 39]
    - [learner_rollouts, 9.474649574, -127.3240667, 39]
    - [learner_rollouts, 9.386176845, -128.343474, 40]
    - [learner_rollouts, 9.044301, -128.8063218, 40]
    - [learner_rollouts, 9.139688197, -126.9038945, 39]
    - [learner_rollouts, 9.239201949, -128.1829673, 40]
    - [learner_rollouts, 8.785645683, -130.2157441, 40]
    - [learner_rollouts, 9.069403058, -130.3687007, 40]
    - [learner_rollouts, 9.496952107, -127.0951395, 39]
    - [learner_rollouts, 9.038471817, -129.6896303, 39]
    - [learner_rollouts, 9.242003448, -129.7532013, 39]
wasserstein:
  w1: 7.01612251
  w2: 7.134972413
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 1190
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std (the discriminator's standardisation)
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 6.20434652

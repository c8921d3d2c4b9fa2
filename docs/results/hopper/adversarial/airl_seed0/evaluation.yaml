# treward evaluate --reward runs/hopper_airl_s0/discriminator.bin --policy runs/hopper_airl_s0/policy.bin --bag hopper_demo.bag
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
  policy_file: runs/hopper_airl_s0/policy.bin
  pooled:
    episodes: 30
    return_mean: 4.573678194
    return_std: 0.0524996071
    mean_x_velocity: -0.4263041825
    mean_length: 8
  std_of_seed_means: 0.02397377286
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 4.550171964
        return_std: 0.0512647045
        mean_x_velocity: -0.4292416853
        mean_length: 8
        returns: [4.660026573, 4.576833395, 4.536646461, 4.511978614, 4.472956088, 4.59551224, 4.54784573, 4.577772275, 4.514045623, 4.50810264]
        x_velocities: [-0.4155415474, -0.4259165114, -0.430926452, -0.4340087001, -0.4388826731, -0.4236008277, -0.4295200521, -0.425805483, -0.433716525, -0.4344980813]
        lengths: [8, 8, 8, 8, 8, 8, 8, 8, 8, 8]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 4.606590362
        return_std: 0.05425156926
        mean_x_velocity: -0.422193137
        mean_length: 8
        returns: [4.645887241, 4.563313712, 4.595803144, 4.713489123, 4.624556887, 4.614546663, 4.515858601, 4.658233296, 4.561260893, 4.572954063]
        x_velocities: [-0.4173111158, -0.427581383, -0.4235596215, -0.4088493823, -0.419934124, -0.4211966106, -0.4334929944, -0.4157597347, -0.4278374657, -0.4264089378]
        lengths: [8, 8, 8, 8, 8, 8, 8, 8, 8, 8]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 4.564272255
        return_std: 0.03119452174
        mean_x_velocity: -0.4274777252
        mean_length: 8
        returns: [4.561127626, 4.578933775, 4.562534008, 4.530282949, 4.602717426, 4.540061553, 4.527002592, 4.534377653, 4.58019729, 4.625487675]
        x_velocities: [-0.4278856202, -0.4256397366, -0.4276566088, -0.4317372504, -0.4226932244, -0.4305042021, -0.4321390546, -0.4311800377, -0.4254865588, -0.4198549589]
        lengths: [8, 8, 8, 8, 8, 8, 8, 8, 8, 8]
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
return_ratio: 0.001579156638
correlation:
  pearson: 0.5398789299
  pearson_without_learner: 0.8840628736
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 1450.345093, 615]
    - [expert_policy_rollouts, 2415.016147, 1392.580134, 694]
    - [expert_policy_rollouts, 3387.591443, 2416.005959, 1000]
    - [expert_policy_rollouts, 2084.353348, 1482.66169, 609]
    - [expert_policy_rollouts, 3296.192459, 1382.682253, 1000]
    - [expert_policy_rollouts, 2962.441948, 1949.187925, 857]
    - [expert_policy_rollouts, 2101.138328, 1404.132137, 615]
    - [expert_policy_rollouts, 3376.881325, 2269.301303, 1000]
    - [expert_policy_rollouts, 1881.148712, 1274.950845, 558]
    - [expert_policy_rollouts, 1892.253901, 1273.559691, 561]
    - [expert_policy_rollouts, 3342.698954, 1405.225817, 1000]
    - [expert_policy_rollouts, 2858.172387, 2172.020876, 827]
    - [expert_policy_rollouts, 2063.049775, 1793.219739, 603]
    - [expert_policy_rollouts, 2754.524868, 1733.423283, 803]
    - [expert_policy_rollouts, 1902.00548, 1500.04351, 563]
    - [expert_policy_rollouts, 2355.665594, 1478.194061, 690]
    - [expert_policy_rollouts, 3411.334743, 2166.236436, 1000]
    - [expert_policy_rollouts, 3313.238531, 1757.540563, 1000]
    - [expert_policy_rollouts, 3347.450402, 2139.029636, 1000]
    - [expert_policy_rollouts, 2111.066679, 1507.229623, 617]
    - [expert_policy_rollouts, 2801.170187, 2139.065401, 814]
    - [expert_policy_rollouts, 1902.301164, 1325.34016, 564]
    - [expert_policy_rollouts, 2198.966202, 1407.55636, 640]
    - [expert_policy_rollouts, 3354.748848, 2147.863294, 1000]
    - [expert_policy_rollouts, 3388.446619, 2072.375269, 1000]
    - [expert_policy_rollouts, 3355.262676, 2354.480965, 1000]
    - [expert_policy_rollouts, 2391.464557, 1728.554736, 693]
    - [expert_policy_rollouts, 2804.322816, 2199.191146, 819]
    - [expert_policy_rollouts, 2843.594141, 2197.424899, 830]
    - [expert_policy_rollouts, 1939.166559, 1655.220576, 573]
    - [expert_policy_rollouts, 3377.31092, 2434.753386, 1000]
    - [expert_policy_rollouts, 2817.246567, 2339.68109, 824]
    - [expert_policy_rollouts, 2829.605766, 2237.352493, 826]
    - [expert_policy_rollouts, 2195.366114, 1418.650817, 640]
    - [expert_policy_rollouts, 1964.933583, 1690.487438, 578]
    - [expert_policy_rollouts, 1925.718408, 1652.299514, 570]
    - [expert_policy_rollouts, 3336.98401, 2117.416694, 1000]
    - [expert_policy_rollouts, 1969.879389, 1730.542675, 578]
    - [expert_policy_rollouts, 3339.269664, 2093.55137, 1000]
    - [expert_policy_rollouts, 2613.449208, 1855.746993, 744]
    - [expert_policy_rollouts, 2115.782163, 1626.120647, 614]
    - [expert_policy_rollouts, 3026.759532, 2123.227884, 886]
    - [expert_policy_rollouts, 1909.161281, 1587.321484, 564]
    - [expert_policy_rollouts, 3377.520915, 2264.960827, 1000]
    - [expert_policy_rollouts, 3404.78196, 2441.890373, 1000]
    - [expert_policy_rollouts, 1950.96442, 1727.684576, 575]
    - [expert_policy_rollouts, 1898.119469, 1399.740851, 562]
    - [expert_policy_rollouts, 1970.540393, 1611.233246, 582]
    - [expert_policy_rollouts, 3020.859916, 2156.620656, 884]
    - [expert_policy_rollouts, 3381.750612, 2400.248983, 1000]
    - [non_expert_demos, 356.8176428, -4448.602758, 138]
    - [non_expert_demos, 524.5630916, -5582.468966, 175]
    - [non_expert_demos, 539.4126617, -5030.544112, 177]
    - [non_expert_demos, 16.02808935, -1526.496557, 23]
    - [non_expert_demos, 48.0373694, -4723.261788, 69]
    - [non_expert_demos, 548.4131757, -5084.739114, 178]
    - [non_expert_demos, 549.3959249, -5855.457219, 181]
    - [non_expert_demos, 624.7874542, -5739.104928, 207]
    - [non_expert_demos, 549.0829718, -5438.918097, 179]
    - [non_expert_demos, 552.783422, -5044.751912, 178]
    - [non_expert_demos, 19.10565975, -1466.646713, 24]
    - [non_expert_demos, 39.56042605, -4088.784732, 55]
    - [non_expert_demos, 557.0191899, -5495.034834, 180]
    - [non_expert_demos, 558.5926988, -5340.5111, 180]
    - [non_expert_demos, 502.0277962, -5444.39531, 167]
    - [non_expert_demos, 573.8676708, -5806.721368, 184]
    - [non_expert_demos, 349.484184, -5391.379429, 137]
    - [non_expert_demos, 358.5263713, -4817.861811, 140]
    - [non_expert_demos, 542.6291692, -5793.430898, 177]
    - [non_expert_demos, 553.5837508, -5484.815733, 178]
    - [learner_rollouts, 4.579488589, -79.43166553, 8]
    - [learner_rollouts, 4.522288108, -86.19216919, 8]
    - [learner_rollouts, 4.526983732, -80.9643643, 8]
    - [learner_rollouts, 4.571979375, -80.65822214, 8]
    - [learner_rollouts, 4.584323248, -79.47716072, 8]
    - [learner_rollouts, 4.507462942, -85.10025712, 8]
    - [learner_rollouts, 4.549643083, -77.42436346, 8]
    - [learner_rollouts, 4.608060651, -80.81468606, 8]
    - [learner_rollouts, 4.496464467, -78.86026797, 8]
    - [learner_rollouts, 4.511976813, -79.18732658, 8]
    - [learner_rollouts, 4.589627737, -79.63326128, 8]
    - [learner_rollouts, 4.602555455, -80.92591802, 8]
    - [learner_rollouts, 4.562268878, -80.94013521, 8]
    - [learner_rollouts, 4.511972669, -80.27740594, 8]
    - [learner_rollouts, 4.548701841, -74.7892082, 8]
    - [learner_rollouts, 4.653164038, -72.56891163, 8]
    - [learner_rollouts, 4.560431, -80.74878598, 8]
    - [learner_rollouts, 4.531161622, -78.57658447, 8]
    - [learner_rollouts, 4.480535704, -79.79884628, 8]
    - [learner_rollouts, 4.56198249, -84.00527887, 8]
    - [learner_rollouts, 4.535075346, -83.60857269, 8]
    - [learner_rollouts, 4.491046533, -77.79198748, 8]
    - [learner_rollouts, 4.554444251, -80.83520681, 8]
    - [learner_rollouts, 4.559474833, -81.22287272, 8]
    - [learner_rollouts, 4.502786308, -81.24739609, 8]
    - [learner_rollouts, 4.541036717, -79.60323066, 8]
    - [learner_rollouts, 4.580057301, -83.86970628, 8]
    - [learner_rollouts, 4.573418637, -78.6344894, 8]
    - [learner_rollouts, 4.568167162, -76.68616546, 8]
    - [learner_rollouts, 4.580784052, -75.79399794, 8]
    - [learner_rollouts, 4.591160251, -75.34569087, 8]
    - [learner_rollouts, 4.525126036, -80.33434004, 8]
    - [learner_rollouts, 4.589089717, -75.17888267, 8]
    - [learner_rollouts, 4.574144846, -78.33790927, 8]
    - [learner_rollouts, 4.555288488, -75.42834951, 8]
    - [learner_rollouts, 4.471699993, -81.42065117, 8]
    - [learner_rollouts, 4.53733842, -74.74292341, 8]
    - [learner_rollouts, 4.651536371, -79.03200991, 8]
    - [learner_rollouts, 4.57089527, -76.38008729, 8]
    - [learner_rollouts, 4.516596118, -79.97655933, 8]
    - [learner_rollouts, 4.563736842, -78.50392018, 8]
    - [learner_rollouts, 4.498650458, -78.41910142, 8]
    - [learner_rollouts, 4.682832068, -75.97399252, 8]
    - [learner_rollouts, 4.543173356, -80.05135223, 8]
    - [learner_rollouts, 4.647858828, -78.88531169, 8]
    - [learner_rollouts, 4.463029845, -84.36798987, 8]
    - [learner_rollouts, 4.60239648, -83.04963812, 8]
    - [learner_rollouts, 4.665204206, -72.62620035, 8]
    - [learner_rollouts, 4.631579853, -72.2074943, 8]
    - [learner_rollouts, 4.515646033, -78.9493294, 8]
    - [learner_rollouts, 4.547027593, -82.04116918, 8]
    - [learner_rollouts, 4.585876476, -81.52977615, 8]
    - [learner_rollouts, 4.528450219, -79.14860123, 8]
    - [learner_rollouts, 4.608265604, -79.21602623, 8]
    - [learner_rollouts, 4.554409612, -76.67609989, 8]
    - [learner_rollouts, 4.48974547, -84.94563691, 8]
    - [learner_rollouts, 4.555324729, -75.46665869, 8]
    - [learner_rollouts, 4.587150319, -78.30551187, 8]
    - [learner_rollouts, 4.619172777, -74.99832538, 8]
    - [learner_rollouts, 4.560594544, -76.40181383, 8]
    - [learner_rollouts, 4.567937062, -81.92893974, 8]
    - [learner_rollouts, 4.600866851, -75.24370534, 8]
    - [learner_rollouts, 4.677246101, -76.39835876, 8]
    - [learner_rollouts, 4.517196689, -86.15719606, 8]
    - [learner_rollouts, 4.492379241, -80.4214775, 8]
    - [learner_rollouts, 4.642497948, -80.47329176, 8]
    - [learner_rollouts, 4.562196282, -78.43342942, 8]
    - [learner_rollouts, 4.503252639, -80.34382317, 8]
    - [learner_rollouts, 4.60925924, -75.39723643, 8]
    - [learner_rollouts, 4.545267059, -82.87977623, 8]
    - [learner_rollouts, 4.597267198, -81.08698817, 8]
    - [learner_rollouts, 4.580304116, -77.63143067, 8]
    - [learner_rollouts, 4.578811918, -74.93921952, 8]
    - [learner_rollouts, 4.553073554, -77.26151995, 8]
    - [learner_rollouts, 4.583772934, -75.14965222, 8]
    - [learner_rollouts, 4.530887849, -80.91586434, 8]
    - [learner_rollouts, 4.499452681, -80.00920879, 8]
    - [learner_rollouts, 4.54068875, -78.64110308, 8]
    - [learner_rollouts, 4.547632435, -78.67415728, 8]
    - [learner_rollouts, 4.529135348, -81.05709941, 8]
wasserstein:
  w1: 8.395436575
  w2: 8.763232271
  states_per_set: 240
  expert_states_available: 85420
  learner_states_available: 240
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std (the discriminator's standardisation)
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 4.762438654

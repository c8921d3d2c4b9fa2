# treward evaluate --reward runs/hopper_airl_flogit_s0/discriminator.bin --policy runs/hopper_airl_flogit_s0/policy.bin --bag hopper_demo.bag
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
  policy_file: runs/hopper_airl_flogit_s0/policy.bin
  pooled:
    episodes: 30
    return_mean: 137.211628
    return_std: 1.842513683
    mean_x_velocity: 1.033223665
    mean_length: 67.5
  std_of_seed_means: 0.707574566
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 138.1898592
        return_std: 2.073087757
        mean_x_velocity: 1.035638905
        mean_length: 67.9
        returns: [139.1501836, 135.6616474, 138.7793667, 140.860428, 140.6761565, 135.7188383, 135.9190722, 135.9439512, 138.6592429, 140.5297049]
        x_velocities: [1.046843573, 1.025298491, 1.041388134, 1.041980245, 1.039307915, 1.02615198, 1.029142711, 1.029505355, 1.039622122, 1.037148525]
        lengths: [68, 67, 68, 69, 69, 67, 67, 67, 68, 69]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 136.9049692
        return_std: 1.090971769
        mean_x_velocity: 1.034762708
        mean_length: 67.3
        returns: [135.5900482, 136.6214464, 138.9215546, 137.0982927, 136.7279878, 137.1283791, 137.3179724, 135.5677, 135.6393654, 138.4369459]
        x_velocities: [1.024230152, 1.039640025, 1.043459612, 1.046771353, 1.041230535, 1.047212135, 1.019879612, 1.023889506, 1.024967085, 1.036347061]
        lengths: [67, 67, 68, 67, 67, 67, 68, 67, 67, 68]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 136.5400556
        return_std: 1.787364673
        mean_x_velocity: 1.029269382
        mean_length: 67.3
        returns: [135.7276921, 136.4964314, 138.94707, 135.2457228, 138.3163349, 135.2895019, 137.8108737, 138.946837, 133.3764084, 135.2436838]
        x_velocities: [1.026290499, 1.03774347, 1.043861775, 1.019085768, 1.034575493, 1.019740819, 1.027133356, 1.043857947, 1.021353945, 1.019050752]
        lengths: [67, 67, 68, 67, 68, 67, 68, 68, 66, 67]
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
return_ratio: 0.04737514186
correlation:
  pearson: 0.8485190341
  pearson_without_learner: 0.9115690162
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of the AIRL recovered reward g(s)
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 614.2262953, 615]
    - [expert_policy_rollouts, 2415.016147, 726.3020015, 694]
    - [expert_policy_rollouts, 3387.591443, 907.5491523, 1000]
    - [expert_policy_rollouts, 2084.353348, 691.5879525, 609]
    - [expert_policy_rollouts, 3296.192459, 903.8910137, 1000]
    - [expert_policy_rollouts, 2962.441948, 790.7659446, 857]
    - [expert_policy_rollouts, 2101.138328, 677.0814056, 615]
    - [expert_policy_rollouts, 3376.881325, 974.0802777, 1000]
    - [expert_policy_rollouts, 1881.148712, 517.4529655, 558]
    - [expert_policy_rollouts, 1892.253901, 534.7587476, 561]
    - [expert_policy_rollouts, 3342.698954, 864.8691867, 1000]
    - [expert_policy_rollouts, 2858.172387, 730.1236679, 827]
    - [expert_policy_rollouts, 2063.049775, 647.6757235, 603]
    - [expert_policy_rollouts, 2754.524868, 638.4574596, 803]
    - [expert_policy_rollouts, 1902.00548, 561.4197177, 563]
    - [expert_policy_rollouts, 2355.665594, 687.7556608, 690]
    - [expert_policy_rollouts, 3411.334743, 996.8219509, 1000]
    - [expert_policy_rollouts, 3313.238531, 897.247176, 1000]
    - [expert_policy_rollouts, 3347.450402, 966.8926294, 1000]
    - [expert_policy_rollouts, 2111.066679, 661.9725316, 617]
    - [expert_policy_rollouts, 2801.170187, 744.7905025, 814]
    - [expert_policy_rollouts, 1902.301164, 543.393014, 564]
    - [expert_policy_rollouts, 2198.966202, 637.5696344, 640]
    - [expert_policy_rollouts, 3354.748848, 885.3729854, 1000]
    - [expert_policy_rollouts, 3388.446619, 859.9043108, 1000]
    - [expert_policy_rollouts, 3355.262676, 790.8937762, 1000]
    - [expert_policy_rollouts, 2391.464557, 655.9525088, 693]
    - [expert_policy_rollouts, 2804.322816, 746.9508226, 819]
    - [expert_policy_rollouts, 2843.594141, 847.3422578, 830]
    - [expert_policy_rollouts, 1939.166559, 581.1521085, 573]
    - [expert_policy_rollouts, 3377.31092, 841.2732796, 1000]
    - [expert_policy_rollouts, 2817.246567, 785.9076416, 824]
    - [expert_policy_rollouts, 2829.605766, 827.0082028, 826]
    - [expert_policy_rollouts, 2195.366114, 627.0576928, 640]
    - [expert_policy_rollouts, 1964.933583, 582.1155027, 578]
    - [expert_policy_rollouts, 1925.718408, 558.1249858, 570]
    - [expert_policy_rollouts, 3336.98401, 842.430887, 1000]
    - [expert_policy_rollouts, 1969.879389, 586.8063609, 578]
    - [expert_policy_rollouts, 3339.269664, 865.8901844, 1000]
    - [expert_policy_rollouts, 2613.449208, 724.2000231, 744]
    - [expert_policy_rollouts, 2115.782163, 616.937596, 614]
    - [expert_policy_rollouts, 3026.759532, 846.4739318, 886]
    - [expert_policy_rollouts, 1909.161281, 565.2604143, 564]
    - [expert_policy_rollouts, 3377.520915, 786.0607304, 1000]
    - [expert_policy_rollouts, 3404.78196, 730.4081242, 1000]
    - [expert_policy_rollouts, 1950.96442, 558.6586542, 575]
    - [expert_policy_rollouts, 1898.119469, 547.2601796, 562]
    - [expert_policy_rollouts, 1970.540393, 613.2679073, 582]
    - [expert_policy_rollouts, 3020.859916, 827.7840085, 884]
    - [expert_policy_rollouts, 3381.750612, 875.647921, 1000]
    - [non_expert_demos, 356.8176428, -559.4724423, 138]
    - [non_expert_demos, 524.5630916, -745.7985039, 175]
    - [non_expert_demos, 539.4126617, -729.029988, 177]
    - [non_expert_demos, 16.02808935, -61.22288243, 23]
    - [non_expert_demos, 48.0373694, -244.5316512, 69]
    - [non_expert_demos, 548.4131757, -724.8644169, 178]
    - [non_expert_demos, 549.3959249, -742.4764098, 181]
    - [non_expert_demos, 624.7874542, -794.4788219, 207]
    - [non_expert_demos, 549.0829718, -730.0370248, 179]
    - [non_expert_demos, 552.783422, -702.6084091, 178]
    - [non_expert_demos, 19.10565975, -61.01535786, 24]
    - [non_expert_demos, 39.56042605, -187.5037445, 55]
    - [non_expert_demos, 557.0191899, -737.209851, 180]
    - [non_expert_demos, 558.5926988, -724.2102635, 180]
    - [non_expert_demos, 502.0277962, -679.4737609, 167]
    - [non_expert_demos, 573.8676708, -749.9588637, 184]
    - [non_expert_demos, 349.484184, -494.8533487, 137]
    - [non_expert_demos, 358.5263713, -528.3875127, 140]
    - [non_expert_demos, 542.6291692, -772.6580883, 177]
    - [non_expert_demos, 553.5837508, -719.2250181, 178]
    - [learner_rollouts, 139.1161994, -35.02470407, 68]
    - [learner_rollouts, 138.4290711, -33.99787528, 68]
    - [learner_rollouts, 137.7032786, -29.17536019, 68]
    - [learner_rollouts, 135.3477264, -29.50303218, 67]
    - [learner_rollouts, 135.5264361, -29.8809189, 67]
    - [learner_rollouts, 137.4070451, -30.82550603, 68]
    - [learner_rollouts, 137.814265, -28.81916391, 68]
    - [learner_rollouts, 137.1477315, -36.67562368, 67]
    - [learner_rollouts, 140.8111848, -34.39716277, 69]
    - [learner_rollouts, 138.3968319, -33.19953514, 68]
    - [learner_rollouts, 135.7299805, -31.62026147, 67]
    - [learner_rollouts, 136.3773746, -33.48388107, 67]
    - [learner_rollouts, 136.2933499, -37.21497896, 67]
    - [learner_rollouts, 137.4806274, -30.6092022, 68]
    - [learner_rollouts, 138.8524933, -34.73690601, 68]
    - [learner_rollouts, 135.7686525, -31.72669906, 67]
    - [learner_rollouts, 138.5075748, -31.55496949, 68]
    - [learner_rollouts, 135.5258596, -30.85735575, 67]
    - [learner_rollouts, 137.0339726, -29.68319894, 68]
    - [learner_rollouts, 138.2311888, -31.36892248, 68]
    - [learner_rollouts, 135.3501756, -31.19334414, 67]
    - [learner_rollouts, 138.151171, -31.92609495, 68]
    - [learner_rollouts, 138.7163888, -33.89380924, 68]
    - [learner_rollouts, 138.8596403, -33.70616015, 68]
    - [learner_rollouts, 137.6532572, -30.08574618, 68]
    - [learner_rollouts, 138.2342743, -31.94402217, 68]
    - [learner_rollouts, 136.0988302, -33.52165006, 67]
    - [learner_rollouts, 135.9065697, -33.9100118, 67]
    - [learner_rollouts, 135.1287961, -30.48642582, 67]
    - [learner_rollouts, 135.7481155, -30.53644546, 67]
    - [learner_rollouts, 135.6964413, -31.03483238, 67]
    - [learner_rollouts, 137.573649, -29.65362981, 68]
    - [learner_rollouts, 138.0467387, -30.62312913, 68]
    - [learner_rollouts, 136.3205073, -35.50321308, 67]
    - [learner_rollouts, 135.3916477, -30.43648903, 67]
    - [learner_rollouts, 137.5278281, -30.86510742, 68]
    - [learner_rollouts, 138.480538, -33.34466896, 68]
    - [learner_rollouts, 133.8855555, -33.45424215, 66]
    - [learner_rollouts, 136.9673076, -37.72209835, 67]
    - [learner_rollouts, 137.2163643, -29.26939842, 68]
    - [learner_rollouts, 138.1834188, -30.95704757, 68]
    - [learner_rollouts, 137.418814, -30.68205704, 68]
    - [learner_rollouts, 136.7905436, -35.31508692, 67]
    - [learner_rollouts, 135.5876209, -31.79988222, 67]
    - [learner_rollouts, 136.6827905, -34.05933023, 67]
    - [learner_rollouts, 140.2395191, -33.56801938, 69]
    - [learner_rollouts, 136.781644, -34.7592307, 67]
    - [learner_rollouts, 136.3710856, -32.46847706, 67]
    - [learner_rollouts, 137.1984779, -36.22993456, 67]
    - [learner_rollouts, 135.1726878, -32.35752833, 67]
    - [learner_rollouts, 135.7878611, -30.73370396, 67]
    - [learner_rollouts, 135.926067, -31.09517727, 67]
    - [learner_rollouts, 137.5174975, -29.47487987, 68]
    - [learner_rollouts, 136.0051227, -32.41040937, 67]
    - [learner_rollouts, 139.0414928, -34.10617713, 68]
    - [learner_rollouts, 137.4899572, -31.25355282, 68]
    - [learner_rollouts, 138.9701909, -33.79560062, 68]
    - [learner_rollouts, 136.1538041, -32.38183379, 67]
    - [learner_rollouts, 136.247087, -34.7921858, 67]
    - [learner_rollouts, 135.8825926, -34.22116825, 67]
    - [learner_rollouts, 138.5569313, -32.03388607, 68]
    - [learner_rollouts, 135.7820146, -32.52955465, 67]
    - [learner_rollouts, 133.7846024, -34.4178906, 66]
    - [learner_rollouts, 141.3914448, -33.87993329, 69]
    - [learner_rollouts, 140.9281726, -35.46069031, 69]
    - [learner_rollouts, 136.4400847, -35.02387846, 67]
    - [learner_rollouts, 135.438753, -30.70833424, 67]
    - [learner_rollouts, 137.7909876, -32.01877259, 68]
    - [learner_rollouts, 138.9988135, -33.78424979, 68]
    - [learner_rollouts, 138.9722127, -34.76456771, 68]
    - [learner_rollouts, 138.4782168, -32.88983575, 68]
    - [learner_rollouts, 135.5072243, -28.02816918, 67]
    - [learner_rollouts, 135.0009122, -30.25592812, 67]
    - [learner_rollouts, 138.2328962, -32.19052245, 68]
    - [learner_rollouts, 135.5320105, -29.47193549, 67]
    - [learner_rollouts, 138.7511628, -35.08815292, 68]
    - [learner_rollouts, 137.330478, -31.07360042, 68]
    - [learner_rollouts, 137.3846734, -28.99107239, 68]
    - [learner_rollouts, 140.888121, -33.23778326, 69]
    - [learner_rollouts, 140.7089531, -31.65328184, 69]
wasserstein:
  w1: 4.290620167
  w2: 4.512724459
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 2025
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std (the discriminator's standardisation)
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 5.942983839

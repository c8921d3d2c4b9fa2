# treward evaluate --reward hopper_bf16_s3/reward.yaml --policy hopper_bf16_s3/policy.bin --bag runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 2.825*foot_joint + 1.236*rootz_vel - 112.6*foot_joint*rootz_vel + 532.5*rootz + 4.889*rootz*foot_joint + 2.05*rootz*rootz_vel - 218.2*rootz*foot_joint*rootz_vel + 302.3*rootx_vel + 501.2*rootz*rootx_vel + 10.39*foot_joint*rootx_vel + 17.33*rootz*foot_joint*rootx_vel + 267.3*rootz^2 + 474.2*rootz^2*rootx_vel - 279.7*thigh_joint*rootx_vel + 128*foot_joint^2*rootx_vel - 643.7*rootz*thigh_joint*rootx_vel + 396.4*rootz*rootx_vel^2 - 401.2*rootz^2*thigh_joint + 66.8*rootz*rootz_vel^2 - 2.923*rooty*foot_joint*rootz_vel
reward_parameters: 20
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
  policy_file: hopper_bf16_s3/policy.bin
  pooled:
    episodes: 30
    return_mean: 2832.402369
    return_std: 7.126370645
    mean_x_velocity: 1.833380707
    mean_length: 1000
  std_of_seed_means: 0.8156530132
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2831.496451
        return_std: 7.256985951
        mean_x_velocity: 1.832467463
        mean_length: 1000
        returns: [2835.913245, 2820.707898, 2829.740513, 2832.664674, 2828.331444, 2822.649569, 2824.80871, 2835.303894, 2842.290116, 2842.554442]
        x_velocities: [1.836888979, 1.821658854, 1.830698896, 1.83362903, 1.829313789, 1.82363917, 1.825797388, 1.836272743, 1.843265907, 1.84350987]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2833.473728
        return_std: 6.742186597
        mean_x_velocity: 1.834461118
        mean_length: 1000
        returns: [2839.576716, 2842.204003, 2828.308947, 2836.588772, 2833.423921, 2824.709822, 2830.711754, 2821.812294, 2834.849342, 2842.551711]
        x_velocities: [1.840540487, 1.843182504, 1.82930894, 1.837569555, 1.834420162, 1.825697969, 1.831708717, 1.82280948, 1.835840474, 1.843532888]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2832.236927
        return_std: 7.227633154
        mean_x_velocity: 1.833213541
        mean_length: 1000
        returns: [2831.409421, 2840.872958, 2828.736263, 2826.525213, 2826.571279, 2828.092028, 2841.918502, 2845.362412, 2829.583589, 2823.297605]
        x_velocities: [1.832388254, 1.841837594, 1.82970051, 1.827502976, 1.827545945, 1.829088095, 1.842875232, 1.846342, 1.830570567, 1.824284236]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: data/policies/hopper_expert.bin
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
return_ratio: 0.9779452803
learned_return_gap: -27325.65419
correlation:
  pearson: 0.9957785639
  pearson_without_learner: 0.9996054063
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 438603.9393, 615]
    - [expert_policy_rollouts, 2415.016147, 498653.0101, 694]
    - [expert_policy_rollouts, 3387.591443, 717943.2163, 1000]
    - [expert_policy_rollouts, 2084.353348, 433137.5932, 609]
    - [expert_policy_rollouts, 3296.192459, 701727.5231, 1000]
    - [expert_policy_rollouts, 2962.441948, 616840.126, 857]
    - [expert_policy_rollouts, 2101.138328, 436704.6465, 615]
    - [expert_policy_rollouts, 3376.881325, 715766.8261, 1000]
    - [expert_policy_rollouts, 1881.148712, 395592.6148, 558]
    - [expert_policy_rollouts, 1892.253901, 397402.4307, 561]
    - [expert_policy_rollouts, 3342.698954, 707309.4579, 1000]
    - [expert_policy_rollouts, 2858.172387, 596642.3011, 827]
    - [expert_policy_rollouts, 2063.049775, 428878.4927, 603]
    - [expert_policy_rollouts, 2754.524868, 577232.99, 803]
    - [expert_policy_rollouts, 1902.00548, 399127.1015, 563]
    - [expert_policy_rollouts, 2355.665594, 491318.4509, 690]
    - [expert_policy_rollouts, 3411.334743, 718205.7616, 1000]
    - [expert_policy_rollouts, 3313.238531, 702826.864, 1000]
    - [expert_policy_rollouts, 3347.450402, 710991.9708, 1000]
    - [expert_policy_rollouts, 2111.066679, 439412.8865, 617]
    - [expert_policy_rollouts, 2801.170187, 586751.8183, 814]
    - [expert_policy_rollouts, 1902.301164, 399373.0966, 564]
    - [expert_policy_rollouts, 2198.966202, 458326.7203, 640]
    - [expert_policy_rollouts, 3354.748848, 713474.9336, 1000]
    - [expert_policy_rollouts, 3388.446619, 716919.1036, 1000]
    - [expert_policy_rollouts, 3355.262676, 710324.8845, 1000]
    - [expert_policy_rollouts, 2391.464557, 497493.3255, 693]
    - [expert_policy_rollouts, 2804.322816, 588999.3066, 819]
    - [expert_policy_rollouts, 2843.594141, 596922.1237, 830]
    - [expert_policy_rollouts, 1939.166559, 405897.5695, 573]
    - [expert_policy_rollouts, 3377.31092, 712707.2765, 1000]
    - [expert_policy_rollouts, 2817.246567, 592574.9982, 824]
    - [expert_policy_rollouts, 2829.605766, 594376.4484, 826]
    - [expert_policy_rollouts, 2195.366114, 458600.9781, 640]
    - [expert_policy_rollouts, 1964.933583, 411516.2146, 578]
    - [expert_policy_rollouts, 1925.718408, 403588.052, 570]
    - [expert_policy_rollouts, 3336.98401, 705093.1972, 1000]
    - [expert_policy_rollouts, 1969.879389, 412292.5999, 578]
    - [expert_policy_rollouts, 3339.269664, 710321.0933, 1000]
    - [expert_policy_rollouts, 2613.449208, 537307.8828, 744]
    - [expert_policy_rollouts, 2115.782163, 439212.1975, 614]
    - [expert_policy_rollouts, 3026.759532, 639035.7818, 886]
    - [expert_policy_rollouts, 1909.161281, 400713.6398, 564]
    - [expert_policy_rollouts, 3377.520915, 711883.4669, 1000]
    - [expert_policy_rollouts, 3404.78196, 717897.6308, 1000]
    - [expert_policy_rollouts, 1950.96442, 409333.2228, 575]
    - [expert_policy_rollouts, 1898.119469, 398718.1599, 562]
    - [expert_policy_rollouts, 1970.540393, 412216.2853, 582]
    - [expert_policy_rollouts, 3020.859916, 637869.9866, 884]
    - [expert_policy_rollouts, 3381.750612, 713456.3235, 1000]
    - [non_expert_demos, 356.8176428, 66438.37528, 138]
    - [non_expert_demos, 524.5630916, 90173.47165, 175]
    - [non_expert_demos, 539.4126617, 95672.19396, 177]
    - [non_expert_demos, 16.02808935, 7189.785579, 23]
    - [non_expert_demos, 48.0373694, 21442.35068, 69]
    - [non_expert_demos, 548.4131757, 96013.91873, 178]
    - [non_expert_demos, 549.3959249, 94630.00759, 181]
    - [non_expert_demos, 624.7874542, 113229.3862, 207]
    - [non_expert_demos, 549.0829718, 97319.4499, 179]
    - [non_expert_demos, 552.783422, 97282.45485, 178]
    - [non_expert_demos, 19.10565975, 7709.916324, 24]
    - [non_expert_demos, 39.56042605, 17161.90682, 55]
    - [non_expert_demos, 557.0191899, 97881.54507, 180]
    - [non_expert_demos, 558.5926988, 97882.92625, 180]
    - [non_expert_demos, 502.0277962, 86356.29174, 167]
    - [non_expert_demos, 573.8676708, 97813.32466, 184]
    - [non_expert_demos, 349.484184, 63019.73371, 137]
    - [non_expert_demos, 358.5263713, 66604.50845, 140]
    - [non_expert_demos, 542.6291692, 95740.46295, 177]
    - [non_expert_demos, 553.5837508, 97447.13527, 178]
    - [learner_rollouts, 2848.88362, 637877.1745, 1000]
    - [learner_rollouts, 2841.540906, 637522.7595, 1000]
    - [learner_rollouts, 2848.678894, 637928.5782, 1000]
    - [learner_rollouts, 2835.220345, 636537.8223, 1000]
    - [learner_rollouts, 2836.414657, 636678.4673, 1000]
    - [learner_rollouts, 2834.304385, 636011.0527, 1000]
    - [learner_rollouts, 2826.024218, 634558.2605, 1000]
    - [learner_rollouts, 2831.907966, 636010.6281, 1000]
    - [learner_rollouts, 2834.138529, 636090.0355, 1000]
    - [learner_rollouts, 2853.276197, 639402.5356, 1000]
    - [learner_rollouts, 2830.1232, 634691.6607, 1000]
    - [learner_rollouts, 2842.141522, 637259.275, 1000]
    - [learner_rollouts, 2829.731342, 635268.3943, 1000]
    - [learner_rollouts, 2831.352883, 635308.7908, 1000]
    - [learner_rollouts, 2826.61337, 634664.0763, 1000]
    - [learner_rollouts, 2830.822697, 636244.5037, 1000]
    - [learner_rollouts, 2834.893166, 635960.9432, 1000]
    - [learner_rollouts, 2825.872987, 635777.4374, 1000]
    - [learner_rollouts, 2837.194492, 636284.4963, 1000]
    - [learner_rollouts, 2836.088035, 636653.3427, 1000]
    - [learner_rollouts, 2826.831501, 635638.1995, 1000]
    - [learner_rollouts, 2838.809537, 636474.5564, 1000]
    - [learner_rollouts, 2836.391187, 636677.049, 1000]
    - [learner_rollouts, 2845.843656, 637891.1244, 1000]
    - [learner_rollouts, 2836.818405, 636249.5535, 1000]
    - [learner_rollouts, 2842.0379, 637199.1345, 1000]
    - [learner_rollouts, 2814.409756, 633330.9708, 1000]
    - [learner_rollouts, 2826.716263, 635166.3536, 1000]
    - [learner_rollouts, 2826.669581, 634236.3628, 1000]
    - [learner_rollouts, 2846.73216, 638500.1557, 1000]
    - [learner_rollouts, 2840.128895, 636536.559, 1000]
    - [learner_rollouts, 2834.754702, 635886.4179, 1000]
    - [learner_rollouts, 2829.267376, 635303.318, 1000]
    - [learner_rollouts, 2837.790277, 636486.553, 1000]
    - [learner_rollouts, 2837.572399, 637152.6695, 1000]
    - [learner_rollouts, 2838.084419, 636446.8263, 1000]
    - [learner_rollouts, 2838.022037, 636484.1641, 1000]
    - [learner_rollouts, 2822.191371, 634910.2098, 1000]
    - [learner_rollouts, 2835.3057, 636288.9937, 1000]
    - [learner_rollouts, 2827.297499, 635168.6403, 1000]
    - [learner_rollouts, 2829.134716, 634113.4374, 1000]
    - [learner_rollouts, 2839.712943, 637191.9009, 1000]
    - [learner_rollouts, 2830.392565, 635205.13, 1000]
    - [learner_rollouts, 2841.61163, 637177.103, 1000]
    - [learner_rollouts, 2837.608803, 636680.9139, 1000]
    - [learner_rollouts, 2836.866352, 636232.7881, 1000]
    - [learner_rollouts, 2832.012679, 636282.9668, 1000]
    - [learner_rollouts, 2836.060182, 636280.2833, 1000]
    - [learner_rollouts, 2834.900498, 636604.1434, 1000]
    - [learner_rollouts, 2819.022203, 634183.5639, 1000]
    - [learner_rollouts, 2828.119848, 635045.912, 1000]
    - [learner_rollouts, 2831.247517, 635631.6624, 1000]
    - [learner_rollouts, 2849.841167, 638345.4055, 1000]
    - [learner_rollouts, 2842.409674, 637496.4481, 1000]
    - [learner_rollouts, 2825.179872, 635225.96, 1000]
    - [learner_rollouts, 2838.772074, 637254.5376, 1000]
    - [learner_rollouts, 2831.150753, 635400.0526, 1000]
    - [learner_rollouts, 2838.641186, 636312.2136, 1000]
    - [learner_rollouts, 2838.948115, 636699.9681, 1000]
    - [learner_rollouts, 2814.434495, 633803.7087, 1000]
    - [learner_rollouts, 2841.764572, 636804.4537, 1000]
    - [learner_rollouts, 2840.060625, 636153.2788, 1000]
    - [learner_rollouts, 2827.053135, 634784.6419, 1000]
    - [learner_rollouts, 2829.827, 635206.94, 1000]
    - [learner_rollouts, 2835.694762, 635770.4566, 1000]
    - [learner_rollouts, 2830.490227, 635366.2802, 1000]
    - [learner_rollouts, 2830.169966, 635144.2406, 1000]
    - [learner_rollouts, 2832.013398, 636385.0752, 1000]
    - [learner_rollouts, 2831.456752, 636315.6346, 1000]
    - [learner_rollouts, 2825.607805, 635134.8971, 1000]
    - [learner_rollouts, 2830.655894, 635800.7491, 1000]
    - [learner_rollouts, 2834.714142, 636351.2779, 1000]
    - [learner_rollouts, 2828.887982, 635087.8942, 1000]
    - [learner_rollouts, 2848.185297, 637460.3033, 1000]
    - [learner_rollouts, 2832.53809, 635323.4922, 1000]
    - [learner_rollouts, 2836.130798, 636275.392, 1000]
    - [learner_rollouts, 2830.588347, 635258.0214, 1000]
    - [learner_rollouts, 2831.348364, 635657.6162, 1000]
    - [learner_rollouts, 2841.380857, 635935.325, 1000]
    - [learner_rollouts, 2833.314611, 635501.7444, 1000]
wasserstein:
  w1: 0.3498610773
  w2: 0.3755517089
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does
  summary: does what the demos do (its base covers 0.90 x the demos' distance per episode (rootx_vel 1.83, the demos' 2.39); episodes 1000 steps, the demos' 854; largest gap thigh_joint 1.42 spreads)
  largest_gap: 1.419009133
  largest_gap_state: thigh_joint
  mean_gap: 0.5031362874
  demos_against_demos_gap: 0.03188389316
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 854.2
  length_ratio: 1.170686022
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.389922755
  speed: 1.832355552
  progress_ratio: 0.897565843
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [thigh_joint, 1.419009133, -0.2373777074, -0.4693879384, 0.1635015769]
    - [leg_joint, 1.252537112, -0.1431849513, -0.04939407617, 0.07530304225]
    - [rootx_vel, 0.9360696783, 1.832355552, 2.389922755, 0.5956471146]
    - [leg_joint_vel, 0.4969697593, -0.0201640855, -0.02706104889, 1.684594686]
    - [rooty, 0.325464746, -0.02089037438, -0.009687211303, 0.04098279319]
    - [rootz, 0.3089700681, 1.39139737, 1.34340452, 0.1553318067]
    - [thigh_joint_vel, 0.2667336081, -0.0140801658, -0.1344069042, 1.646463046]
    - [foot_joint_vel, 0.2172473885, -0.03975698381, 0.1008727531, 5.888193858]
    - [rooty_vel, 0.16592077, -0.0004640297314, -0.0006983582363, 0.7271889614]
    - [foot_joint, 0.1037826094, 0.1960552494, 0.1365215292, 0.5765529564]
    - [rootz_vel, 0.04179428845, 0.01602751649, -0.02040184712, 1.469979923]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.13 x the demos' distance per episode (rootx_vel 1.85, the demos' 2.39), below 0.80; its episodes last 146 steps, the demos' 854 (below 0.80 of them); largest gap leg_joint 2.95 spreads, beyond 2.00: it moves otherwise than the demos; next rootz 1.54, rootx_vel 1.14; demos against demos 0.03"
  largest_gap: 2.953276108
  largest_gap_state: leg_joint
  mean_gap: 0.8477086415
  demos_against_demos_gap: 0.03188389316
  gap_limit: 2
  episode_length: 146.35
  demo_episode_length: 854.2
  length_ratio: 0.1713298993
  min_length_ratio: 0.8
  episodes: 20
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.389922755
  speed: 1.850920262
  progress_ratio: 0.1326896367
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [leg_joint, 2.953276108, -0.271706831, -0.04939407617, 0.07530304225]
    - [rootz, 1.537249195, 1.104620826, 1.34340452, 0.1553318067]
    - [rootx_vel, 1.140554689, 1.850920262, 2.389922755, 0.5956471146]
    - [rooty, 0.9612997472, 0.02386308582, -0.009687211303, 0.04098279319]
    - [thigh_joint, 0.9187824842, -0.4208592186, -0.4693879384, 0.1635015769]
    - [thigh_joint_vel, 0.4373790322, -0.8438414242, -0.1344069042, 1.646463046]
    - [leg_joint_vel, 0.4332971194, -0.1656747237, -0.02706104889, 1.684594686]
    - [rootz_vel, 0.352205366, -0.3838214866, -0.02040184712, 1.469979923]
    - [foot_joint_vel, 0.2241172416, 0.03707963935, 0.1008727531, 5.888193858]
    - [rooty_vel, 0.1981628735, 0.02931263896, -0.0006983582363, 0.7271889614]
    - [foot_joint, 0.1684712003, 0.2282453826, 0.1365215292, 0.5765529564]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
expert_policy_verdict:
  verdict: does
  summary: does what the demos do (its base covers 0.85 x the demos' distance per episode (rootx_vel 2.42, the demos' 2.39); episodes 721 steps, the demos' 854; largest gap thigh_joint 0.14 spreads)
  largest_gap: 0.1398078974
  largest_gap_state: thigh_joint
  mean_gap: 0.06015181967
  demos_against_demos_gap: 0.03188389316
  gap_limit: 2
  episode_length: 721.2
  demo_episode_length: 854.2
  length_ratio: 0.8442987591
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.389922755
  speed: 2.415180731
  progress_ratio: 0.8532217578
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [thigh_joint, 0.1398078974, -0.4769829463, -0.4693879384, 0.1635015769]
    - [rootx_vel, 0.1181669575, 2.415180731, 2.389922755, 0.5956471146]
    - [rooty, 0.1110099948, -0.009050277264, -0.009687211303, 0.04098279319]
    - [rooty_vel, 0.06484395493, 0.001677083084, -0.0006983582363, 0.7271889614]
    - [rootz, 0.05572027681, 1.339682843, 1.34340452, 0.1553318067]
    - [thigh_joint_vel, 0.0438394102, -0.2045123459, -0.1344069042, 1.646463046]
    - [rootz_vel, 0.03646335752, -0.07190447306, -0.02040184712, 1.469979923]
    - [leg_joint_vel, 0.03034171866, -0.04760003132, -0.02706104889, 1.684594686]
    - [leg_joint, 0.02679416342, -0.05136836193, -0.04939407617, 0.07530304225]
    - [foot_joint_vel, 0.02156913482, 0.1000758131, 0.1008727531, 5.888193858]
    - [foot_joint, 0.01311315037, 0.1406541498, 0.1365215292, 0.5765529564]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
wall_s: 10.97549481
evaluated_run:
  directory: hopper_bf16_s3
  state: done
  completed_iterations: 75

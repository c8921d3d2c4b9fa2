# treward evaluate --reward hopper_fp32_s1_kept/reward.yaml --policy hopper_fp32_s1_kept/policy.bin --bag runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 1.785*foot_joint + 1.183*rootz_vel - 90.69*foot_joint*rootz_vel + 361.8*rootz + 3.053*rootz*foot_joint + 1.936*rootz*rootz_vel - 172*rootz*foot_joint*rootz_vel + 248.2*rootx_vel + 406.9*rootz*rootx_vel + 8.924*foot_joint*rootx_vel + 14.8*rootz*foot_joint*rootx_vel + 178.3*rootz^2 - 545.1*rootz^2*thigh_joint + 533.1*rootz*rootx_vel^2 + 303.5*rootz^2*rootx_vel - 215.4*thigh_joint*rootx_vel + 126.3*thigh_joint^2 + 35.63*rooty^2 - 160.5*rooty^2*thigh_joint - 81.54*thigh_joint^3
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
  policy_file: hopper_fp32_s1_kept/policy.bin
  pooled:
    episodes: 30
    return_mean: 3147.763202
    return_std: 19.25511567
    mean_x_velocity: 2.148611561
    mean_length: 1000
  std_of_seed_means: 4.724097573
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3141.878649
        return_std: 23.58501138
        mean_x_velocity: 2.142726356
        mean_length: 1000
        returns: [3161.689276, 3143.544604, 3152.810438, 3083.3347, 3119.299874, 3152.030841, 3155.946209, 3159.386225, 3160.843175, 3129.901151]
        x_velocities: [2.162569308, 2.144374353, 2.153656211, 2.084122953, 2.120121961, 2.152887885, 2.15681648, 2.160245202, 2.16170766, 2.13076155]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3153.444945
        return_std: 16.994014
        mean_x_velocity: 2.154299559
        mean_length: 1000
        returns: [3115.853503, 3157.224957, 3147.935942, 3161.029961, 3167.293501, 3166.370184, 3132.037959, 3147.543427, 3169.762572, 3169.397446]
        x_velocities: [2.116669561, 2.158104971, 2.148787748, 2.161880079, 2.168174305, 2.167223128, 2.132891349, 2.14838846, 2.170596831, 2.170279157]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3147.966012
        return_std: 14.15195646
        mean_x_velocity: 2.148808767
        mean_length: 1000
        returns: [3120.945566, 3159.870565, 3154.464927, 3148.042251, 3124.558778, 3153.592632, 3154.928661, 3147.567689, 3146.326073, 3169.362976]
        x_velocities: [2.121767897, 2.160725414, 2.155333633, 2.148886935, 2.12542368, 2.154445023, 2.155776481, 2.148395882, 2.147135825, 2.170196897]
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
return_ratio: 1.086830106
learned_return_gap: -60353.66478
correlation:
  pearson: 0.9985533219
  pearson_without_learner: 0.9996461398
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 325979.0607, 615]
    - [expert_policy_rollouts, 2415.016147, 371113.4457, 694]
    - [expert_policy_rollouts, 3387.591443, 530522.1483, 1000]
    - [expert_policy_rollouts, 2084.353348, 321862.9476, 609]
    - [expert_policy_rollouts, 3296.192459, 518434.8249, 1000]
    - [expert_policy_rollouts, 2962.441948, 457868.2299, 857]
    - [expert_policy_rollouts, 2101.138328, 324430.6858, 615]
    - [expert_policy_rollouts, 3376.881325, 528889.4864, 1000]
    - [expert_policy_rollouts, 1881.148712, 294479.3717, 558]
    - [expert_policy_rollouts, 1892.253901, 295796.9077, 561]
    - [expert_policy_rollouts, 3342.698954, 522480.0449, 1000]
    - [expert_policy_rollouts, 2858.172387, 442744.76, 827]
    - [expert_policy_rollouts, 2063.049775, 318906.3021, 603]
    - [expert_policy_rollouts, 2754.524868, 428840.4857, 803]
    - [expert_policy_rollouts, 1902.00548, 296687.6539, 563]
    - [expert_policy_rollouts, 2355.665594, 365070.3988, 690]
    - [expert_policy_rollouts, 3411.334743, 532400.4609, 1000]
    - [expert_policy_rollouts, 3313.238531, 519262.602, 1000]
    - [expert_policy_rollouts, 3347.450402, 525401.0952, 1000]
    - [expert_policy_rollouts, 2111.066679, 326488.3469, 617]
    - [expert_policy_rollouts, 2801.170187, 435494.4483, 814]
    - [expert_policy_rollouts, 1902.301164, 297018.5083, 564]
    - [expert_policy_rollouts, 2198.966202, 340673.4215, 640]
    - [expert_policy_rollouts, 3354.748848, 527286.3344, 1000]
    - [expert_policy_rollouts, 3388.446619, 529966.4575, 1000]
    - [expert_policy_rollouts, 3355.262676, 524744.9843, 1000]
    - [expert_policy_rollouts, 2391.464557, 369777.8629, 693]
    - [expert_policy_rollouts, 2804.322816, 436794.9, 819]
    - [expert_policy_rollouts, 2843.594141, 442135.3238, 830]
    - [expert_policy_rollouts, 1939.166559, 301587.0481, 573]
    - [expert_policy_rollouts, 3377.31092, 526532.9268, 1000]
    - [expert_policy_rollouts, 2817.246567, 439167.8696, 824]
    - [expert_policy_rollouts, 2829.605766, 440353.9122, 826]
    - [expert_policy_rollouts, 2195.366114, 340856.3041, 640]
    - [expert_policy_rollouts, 1964.933583, 305296.5165, 578]
    - [expert_policy_rollouts, 1925.718408, 299778.2602, 570]
    - [expert_policy_rollouts, 3336.98401, 520716.1882, 1000]
    - [expert_policy_rollouts, 1969.879389, 305793.7096, 578]
    - [expert_policy_rollouts, 3339.269664, 524785.1791, 1000]
    - [expert_policy_rollouts, 2613.449208, 400198.3451, 744]
    - [expert_policy_rollouts, 2115.782163, 326381.4426, 614]
    - [expert_policy_rollouts, 3026.759532, 474155.7324, 886]
    - [expert_policy_rollouts, 1909.161281, 297907.8475, 564]
    - [expert_policy_rollouts, 3377.520915, 526015.6828, 1000]
    - [expert_policy_rollouts, 3404.78196, 530556.7135, 1000]
    - [expert_policy_rollouts, 1950.96442, 303684.0812, 575]
    - [expert_policy_rollouts, 1898.119469, 296446.5216, 562]
    - [expert_policy_rollouts, 1970.540393, 305618.8641, 582]
    - [expert_policy_rollouts, 3020.859916, 473834.9491, 884]
    - [expert_policy_rollouts, 3381.750612, 527105.2552, 1000]
    - [non_expert_demos, 356.8176428, 49890.32657, 138]
    - [non_expert_demos, 524.5630916, 67596.49931, 175]
    - [non_expert_demos, 539.4126617, 71152.49575, 177]
    - [non_expert_demos, 16.02808935, 4922.764354, 23]
    - [non_expert_demos, 48.0373694, 14667.67628, 69]
    - [non_expert_demos, 548.4131757, 71355.21834, 178]
    - [non_expert_demos, 549.3959249, 70763.96567, 181]
    - [non_expert_demos, 624.7874542, 84358.27859, 207]
    - [non_expert_demos, 549.0829718, 72208.01542, 179]
    - [non_expert_demos, 552.783422, 72232.02718, 178]
    - [non_expert_demos, 19.10565975, 5282.388265, 24]
    - [non_expert_demos, 39.56042605, 11790.78808, 55]
    - [non_expert_demos, 557.0191899, 72399.30076, 180]
    - [non_expert_demos, 558.5926988, 72792.28673, 180]
    - [non_expert_demos, 502.0277962, 64114.38143, 167]
    - [non_expert_demos, 573.8676708, 72913.79089, 184]
    - [non_expert_demos, 349.484184, 47164.95542, 137]
    - [non_expert_demos, 358.5263713, 49816.40867, 140]
    - [non_expert_demos, 542.6291692, 70875.01878, 177]
    - [non_expert_demos, 553.5837508, 72344.66442, 178]
    - [learner_rollouts, 3126.665922, 506923.7422, 1000]
    - [learner_rollouts, 3159.329349, 512428.0866, 1000]
    - [learner_rollouts, 3153.87322, 511465.0387, 1000]
    - [learner_rollouts, 3159.577747, 511852.2937, 1000]
    - [learner_rollouts, 3144.84841, 510986.0732, 1000]
    - [learner_rollouts, 3168.363212, 512320.6142, 1000]
    - [learner_rollouts, 3138.044826, 510557.1781, 1000]
    - [learner_rollouts, 3171.726738, 513936.6065, 1000]
    - [learner_rollouts, 3140.272551, 509249.7455, 1000]
    - [learner_rollouts, 3147.085743, 511529.9012, 1000]
    - [learner_rollouts, 3155.336704, 512933.494, 1000]
    - [learner_rollouts, 3157.45298, 513268.4776, 1000]
    - [learner_rollouts, 3165.165251, 513392.8961, 1000]
    - [learner_rollouts, 3149.773529, 511486.4446, 1000]
    - [learner_rollouts, 3145.415432, 512980.41, 1000]
    - [learner_rollouts, 3156.377143, 511423.859, 1000]
    - [learner_rollouts, 3158.221587, 513166.2496, 1000]
    - [learner_rollouts, 3132.739807, 507892.6373, 1000]
    - [learner_rollouts, 3158.974973, 512287.2539, 1000]
    - [learner_rollouts, 3136.996396, 508717.9998, 1000]
    - [learner_rollouts, 3148.824212, 511916.3203, 1000]
    - [learner_rollouts, 3151.302511, 511692.356, 1000]
    - [learner_rollouts, 3153.053571, 511556.1945, 1000]
    - [learner_rollouts, 3161.27698, 513105.7801, 1000]
    - [learner_rollouts, 3160.994032, 513063.9787, 1000]
    - [learner_rollouts, 3158.59288, 512607.0038, 1000]
    - [learner_rollouts, 3155.573477, 512495.272, 1000]
    - [learner_rollouts, 3161.53783, 512101.1251, 1000]
    - [learner_rollouts, 3161.212639, 512572.7011, 1000]
    - [learner_rollouts, 3153.761222, 512585.0003, 1000]
    - [learner_rollouts, 3162.737437, 512560.0489, 1000]
    - [learner_rollouts, 3157.242179, 512859.8429, 1000]
    - [learner_rollouts, 3134.02661, 507667.0361, 1000]
    - [learner_rollouts, 3159.212836, 511970.363, 1000]
    - [learner_rollouts, 3152.417856, 511807.2393, 1000]
    - [learner_rollouts, 3135.217042, 511609.1059, 1000]
    - [learner_rollouts, 3144.14245, 509814.3795, 1000]
    - [learner_rollouts, 3164.532501, 512783.9955, 1000]
    - [learner_rollouts, 3171.055363, 513406.0879, 1000]
    - [learner_rollouts, 3155.346956, 512680.8532, 1000]
    - [learner_rollouts, 3162.334098, 512522.5914, 1000]
    - [learner_rollouts, 3151.110785, 511564.4143, 1000]
    - [learner_rollouts, 3131.353758, 507570.067, 1000]
    - [learner_rollouts, 3150.510077, 510397.0048, 1000]
    - [learner_rollouts, 3147.014558, 512522.8067, 1000]
    - [learner_rollouts, 3164.826261, 512919.0028, 1000]
    - [learner_rollouts, 3151.111372, 511982.2595, 1000]
    - [learner_rollouts, 3153.508933, 512411.8337, 1000]
    - [learner_rollouts, 3161.322567, 512420.4865, 1000]
    - [learner_rollouts, 3155.206914, 512805.7949, 1000]
    - [learner_rollouts, 3163.456612, 513902.3254, 1000]
    - [learner_rollouts, 3142.392679, 509539.3247, 1000]
    - [learner_rollouts, 3149.177205, 510620.0162, 1000]
    - [learner_rollouts, 3150.072366, 511988.4987, 1000]
    - [learner_rollouts, 3153.735199, 512361.6863, 1000]
    - [learner_rollouts, 3154.798663, 512402.8566, 1000]
    - [learner_rollouts, 3141.669105, 510571.2192, 1000]
    - [learner_rollouts, 3155.361182, 513416.4048, 1000]
    - [learner_rollouts, 3151.168655, 512164.7983, 1000]
    - [learner_rollouts, 3156.939637, 512386.6632, 1000]
    - [learner_rollouts, 3155.187253, 511763.5295, 1000]
    - [learner_rollouts, 3161.151395, 512593.2806, 1000]
    - [learner_rollouts, 3165.93481, 513371.0447, 1000]
    - [learner_rollouts, 3129.75397, 507728.9696, 1000]
    - [learner_rollouts, 3145.833989, 512840.7661, 1000]
    - [learner_rollouts, 3150.368596, 511360.6792, 1000]
    - [learner_rollouts, 3163.790074, 513111.6406, 1000]
    - [learner_rollouts, 3131.736662, 510765.5065, 1000]
    - [learner_rollouts, 3166.501123, 513268.6402, 1000]
    - [learner_rollouts, 3170.794688, 513695.2586, 1000]
    - [learner_rollouts, 3144.272982, 509990.2352, 1000]
    - [learner_rollouts, 3144.965816, 509897.7211, 1000]
    - [learner_rollouts, 3140.847844, 511263.6746, 1000]
    - [learner_rollouts, 3150.137347, 511798.2401, 1000]
    - [learner_rollouts, 3124.699086, 507889.5292, 1000]
    - [learner_rollouts, 3161.465013, 512355.0709, 1000]
    - [learner_rollouts, 3133.247614, 511096.3481, 1000]
    - [learner_rollouts, 3116.138405, 507661.5018, 1000]
    - [learner_rollouts, 3159.378418, 512366.374, 1000]
    - [learner_rollouts, 3134.29669, 510669.8232, 1000]
wasserstein:
  w1: 0.2758561527
  w2: 0.3008507761
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does
  summary: does what the demos do (its base covers 1.05 x the demos' distance per episode (rootx_vel 2.15, the demos' 2.39); episodes 1000 steps, the demos' 854; largest gap thigh_joint 0.89 spreads)
  largest_gap: 0.8891472511
  largest_gap_state: thigh_joint
  mean_gap: 0.302236336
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
  speed: 2.147429684
  progress_ratio: 1.051902581
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [thigh_joint, 0.8891472511, -0.3273615949, -0.4693879384, 0.1635015769]
    - [leg_joint, 0.6862052863, -0.1002302035, -0.04939407617, 0.07530304225]
    - [rootz, 0.4232079425, 1.409142174, 1.34340452, 0.1553318067]
    - [rootx_vel, 0.4145791935, 2.147429684, 2.389922755, 0.5956471146]
    - [thigh_joint_vel, 0.2313836398, -0.05472576496, -0.1344069042, 1.646463046]
    - [rooty, 0.2003456704, -0.01336669232, -0.009687211303, 0.04098279319]
    - [rooty_vel, 0.1553559307, -0.005591601529, -0.0006983582363, 0.7271889614]
    - [leg_joint_vel, 0.1306796625, -0.01472131699, -0.02706104889, 1.684594686]
    - [rootz_vel, 0.07286994093, -0.004483428351, -0.02040184712, 1.469979923]
    - [foot_joint_vel, 0.06598106364, 0.1215965199, 0.1008727531, 5.888193858]
    - [foot_joint, 0.05484411492, 0.1678547586, 0.1365215292, 0.5765529564]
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
wall_s: 16.16731152
evaluated_run:
  directory: hopper_fp32_s1_kept
  state: done
  completed_iterations: 75

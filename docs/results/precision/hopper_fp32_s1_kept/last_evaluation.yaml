# treward evaluate --reward hopper_fp32_s1_kept/reward_iter_075.yaml --policy hopper_fp32_s1_kept/policy_last.bin --bag runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 1.951*foot_joint + 1.269*rootz_vel - 95.3*foot_joint*rootz_vel + 383.7*rootz + 3.316*rootz*foot_joint + 2.106*rootz*rootz_vel - 179.4*rootz*foot_joint*rootz_vel + 264.4*rootx_vel + 430.7*rootz*rootx_vel + 9.502*foot_joint*rootx_vel + 15.72*rootz*foot_joint*rootx_vel + 186.6*rootz^2 - 606.7*rootz^2*thigh_joint + 577.5*rootz*rootx_vel^2 + 329.8*rootz^2*rootx_vel - 249.3*thigh_joint*rootx_vel + 148.7*thigh_joint^2 + 40.97*rooty^2 - 179.1*rooty^2*thigh_joint - 102.6*thigh_joint^3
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
  policy_file: hopper_fp32_s1_kept/policy_last.bin
  pooled:
    episodes: 30
    return_mean: 3088.715678
    return_std: 19.52343718
    mean_x_velocity: 2.08941443
    mean_length: 1000
  std_of_seed_means: 4.891700926
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3082.402799
        return_std: 19.27010547
        mean_x_velocity: 2.083101425
        mean_length: 1000
        returns: [3066.044656, 3106.611522, 3074.937477, 3103.070196, 3062.165579, 3097.265917, 3113.598896, 3071.143197, 3062.125681, 3067.064864]
        x_velocities: [2.066751376, 2.107300654, 2.075641078, 2.103748731, 2.062881936, 2.097956559, 2.114291979, 2.071849341, 2.06282685, 2.067765747]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3089.421858
        return_std: 14.3256113
        mean_x_velocity: 2.09012234
        mean_length: 1000
        returns: [3071.565767, 3076.470249, 3100.00933, 3079.178809, 3074.988065, 3100.366899, 3112.248046, 3100.40877, 3103.252638, 3075.730009]
        x_velocities: [2.072265672, 2.077181993, 2.100702622, 2.079881607, 2.075697361, 2.101062361, 2.112949466, 2.101098462, 2.103940929, 2.076442924]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3094.322377
        return_std: 22.25190959
        mean_x_velocity: 2.095019526
        mean_length: 1000
        returns: [3072.487754, 3070.58027, 3113.615466, 3111.660037, 3069.727548, 3098.026698, 3095.618513, 3066.668281, 3110.709484, 3134.129723]
        x_velocities: [2.073198777, 2.071285762, 2.114308011, 2.112356999, 2.070427195, 2.098719085, 2.096320794, 2.067362156, 2.111410898, 2.134805586]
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
return_ratio: 1.066442732
learned_return_gap: -57107.78905
correlation:
  pearson: 0.9980711564
  pearson_without_learner: 0.9996514207
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 349020.4427, 615]
    - [expert_policy_rollouts, 2415.016147, 397471.5219, 694]
    - [expert_policy_rollouts, 3387.591443, 567124.3759, 1000]
    - [expert_policy_rollouts, 2084.353348, 344614.7643, 609]
    - [expert_policy_rollouts, 3296.192459, 554147.315, 1000]
    - [expert_policy_rollouts, 2962.441948, 490086.0064, 857]
    - [expert_policy_rollouts, 2101.138328, 347332.3144, 615]
    - [expert_policy_rollouts, 3376.881325, 565367.4537, 1000]
    - [expert_policy_rollouts, 1881.148712, 315301.0837, 558]
    - [expert_policy_rollouts, 1892.253901, 316716.582, 561]
    - [expert_policy_rollouts, 3342.698954, 558526.6169, 1000]
    - [expert_policy_rollouts, 2858.172387, 473876.1455, 827]
    - [expert_policy_rollouts, 2063.049775, 341510.194, 603]
    - [expert_policy_rollouts, 2754.524868, 459006.4864, 803]
    - [expert_policy_rollouts, 1902.00548, 317640.0599, 563]
    - [expert_policy_rollouts, 2355.665594, 390867.9234, 690]
    - [expert_policy_rollouts, 3411.334743, 569631.4926, 1000]
    - [expert_policy_rollouts, 3313.238531, 555029.9329, 1000]
    - [expert_policy_rollouts, 3347.450402, 561663.8178, 1000]
    - [expert_policy_rollouts, 2111.066679, 349538.174, 617]
    - [expert_policy_rollouts, 2801.170187, 466097.1815, 814]
    - [expert_policy_rollouts, 1902.301164, 318012.3558, 564]
    - [expert_policy_rollouts, 2198.966202, 364751.3803, 640]
    - [expert_policy_rollouts, 3354.748848, 563740.2535, 1000]
    - [expert_policy_rollouts, 3388.446619, 566610.7645, 1000]
    - [expert_policy_rollouts, 3355.262676, 560992.9034, 1000]
    - [expert_policy_rollouts, 2391.464557, 395957.2404, 693]
    - [expert_policy_rollouts, 2804.322816, 467389.7738, 819]
    - [expert_policy_rollouts, 2843.594141, 472979.0762, 830]
    - [expert_policy_rollouts, 1939.166559, 322874.2167, 573]
    - [expert_policy_rollouts, 3377.31092, 562869.5314, 1000]
    - [expert_policy_rollouts, 2817.246567, 469874.3623, 824]
    - [expert_policy_rollouts, 2829.605766, 471126.9278, 826]
    - [expert_policy_rollouts, 2195.366114, 364942.3029, 640]
    - [expert_policy_rollouts, 1964.933583, 326767.2458, 578]
    - [expert_policy_rollouts, 1925.718408, 320915.8497, 570]
    - [expert_policy_rollouts, 3336.98401, 556644.5664, 1000]
    - [expert_policy_rollouts, 1969.879389, 327288.4658, 578]
    - [expert_policy_rollouts, 3339.269664, 561040.1211, 1000]
    - [expert_policy_rollouts, 2613.449208, 428707.3319, 744]
    - [expert_policy_rollouts, 2115.782163, 349435.622, 614]
    - [expert_policy_rollouts, 3026.759532, 507406.2446, 886]
    - [expert_policy_rollouts, 1909.161281, 318943.6128, 564]
    - [expert_policy_rollouts, 3377.520915, 562337.8254, 1000]
    - [expert_policy_rollouts, 3404.78196, 567199.918, 1000]
    - [expert_policy_rollouts, 1950.96442, 325034.0158, 575]
    - [expert_policy_rollouts, 1898.119469, 317389.0368, 562]
    - [expert_policy_rollouts, 1970.540393, 327075.9586, 582]
    - [expert_policy_rollouts, 3020.859916, 507124.3182, 884]
    - [expert_policy_rollouts, 3381.750612, 563473.2646, 1000]
    - [non_expert_demos, 356.8176428, 53522.95837, 138]
    - [non_expert_demos, 524.5630916, 72483.50577, 175]
    - [non_expert_demos, 539.4126617, 76237.51365, 177]
    - [non_expert_demos, 16.02808935, 5214.027811, 23]
    - [non_expert_demos, 48.0373694, 15534.09543, 69]
    - [non_expert_demos, 548.4131757, 76442.04662, 178]
    - [non_expert_demos, 549.3959249, 75862.85107, 181]
    - [non_expert_demos, 624.7874542, 90370.41074, 207]
    - [non_expert_demos, 549.0829718, 77339.48038, 179]
    - [non_expert_demos, 552.783422, 77372.04108, 178]
    - [non_expert_demos, 19.10565975, 5594.52249, 24]
    - [non_expert_demos, 39.56042605, 12492.03673, 55]
    - [non_expert_demos, 557.0191899, 77488.08897, 180]
    - [non_expert_demos, 558.5926988, 77990.2211, 180]
    - [non_expert_demos, 502.0277962, 68644.44694, 167]
    - [non_expert_demos, 573.8676708, 78107.741, 184]
    - [non_expert_demos, 349.484184, 50525.26872, 137]
    - [non_expert_demos, 358.5263713, 53395.097, 140]
    - [non_expert_demos, 542.6291692, 75870.75271, 177]
    - [non_expert_demos, 553.5837508, 77490.22058, 178]
    - [learner_rollouts, 3078.410054, 538944.2855, 1000]
    - [learner_rollouts, 3102.315996, 540276.3261, 1000]
    - [learner_rollouts, 3070.463399, 538249.2341, 1000]
    - [learner_rollouts, 3076.754092, 538013.0333, 1000]
    - [learner_rollouts, 3150.347179, 543811.6881, 1000]
    - [learner_rollouts, 3099.729871, 540674.3873, 1000]
    - [learner_rollouts, 3062.631442, 536315.8108, 1000]
    - [learner_rollouts, 3120.314276, 541455.04, 1000]
    - [learner_rollouts, 3100.36323, 540154.0071, 1000]
    - [learner_rollouts, 3099.810277, 539628.0113, 1000]
    - [learner_rollouts, 3094.733539, 540273.3593, 1000]
    - [learner_rollouts, 3106.337815, 540620.722, 1000]
    - [learner_rollouts, 3098.073268, 540030.7174, 1000]
    - [learner_rollouts, 3100.407561, 541664.4325, 1000]
    - [learner_rollouts, 3064.705007, 536440.5683, 1000]
    - [learner_rollouts, 3102.447504, 540931.1286, 1000]
    - [learner_rollouts, 3105.012749, 540948.9419, 1000]
    - [learner_rollouts, 3071.383053, 537948.2165, 1000]
    - [learner_rollouts, 3068.686826, 538149.4324, 1000]
    - [learner_rollouts, 3109.842926, 542969.4433, 1000]
    - [learner_rollouts, 3104.215366, 540689.8985, 1000]
    - [learner_rollouts, 3078.286435, 538811.41, 1000]
    - [learner_rollouts, 3067.375321, 536519.1243, 1000]
    - [learner_rollouts, 3101.397921, 540333.7706, 1000]
    - [learner_rollouts, 3108.913529, 541172.7481, 1000]
    - [learner_rollouts, 3075.724741, 538468.709, 1000]
    - [learner_rollouts, 3076.1729, 538619.4389, 1000]
    - [learner_rollouts, 3091.07495, 538174.549, 1000]
    - [learner_rollouts, 3107.849281, 541221.197, 1000]
    - [learner_rollouts, 3075.722995, 538205.76, 1000]
    - [learner_rollouts, 3047.374132, 533835.0172, 1000]
    - [learner_rollouts, 3084.203301, 538435.7308, 1000]
    - [learner_rollouts, 3071.272893, 538436.4594, 1000]
    - [learner_rollouts, 3076.388685, 538132.4424, 1000]
    - [learner_rollouts, 3068.124277, 537536.8637, 1000]
    - [learner_rollouts, 3113.22779, 541200.4809, 1000]
    - [learner_rollouts, 3066.137668, 536573.9259, 1000]
    - [learner_rollouts, 3074.641974, 538734.8507, 1000]
    - [learner_rollouts, 3070.422916, 537297.3902, 1000]
    - [learner_rollouts, 3056.51858, 535739.1425, 1000]
    - [learner_rollouts, 3110.094776, 541675.0599, 1000]
    - [learner_rollouts, 3102.648926, 541599.629, 1000]
    - [learner_rollouts, 3110.842334, 542616.169, 1000]
    - [learner_rollouts, 3069.256424, 536135.2976, 1000]
    - [learner_rollouts, 3078.778571, 539171.476, 1000]
    - [learner_rollouts, 3112.675077, 540456.5038, 1000]
    - [learner_rollouts, 3117.354534, 540552.3896, 1000]
    - [learner_rollouts, 3104.526936, 540789.9928, 1000]
    - [learner_rollouts, 3074.861943, 538704.7786, 1000]
    - [learner_rollouts, 3096.84279, 540348.1029, 1000]
    - [learner_rollouts, 3103.497904, 540991.1851, 1000]
    - [learner_rollouts, 3063.580885, 536213.2941, 1000]
    - [learner_rollouts, 3064.047946, 536399.824, 1000]
    - [learner_rollouts, 3082.204837, 539287.7943, 1000]
    - [learner_rollouts, 3062.424588, 535892.9289, 1000]
    - [learner_rollouts, 3069.232494, 537308.8183, 1000]
    - [learner_rollouts, 3107.658245, 540749.4638, 1000]
    - [learner_rollouts, 3102.95043, 540807.8448, 1000]
    - [learner_rollouts, 3085.07204, 539414.4424, 1000]
    - [learner_rollouts, 3101.688516, 540840.7104, 1000]
    - [learner_rollouts, 3066.945455, 536836.879, 1000]
    - [learner_rollouts, 3103.380511, 541110.435, 1000]
    - [learner_rollouts, 3099.256564, 540683.4175, 1000]
    - [learner_rollouts, 3067.336354, 537342.4408, 1000]
    - [learner_rollouts, 3071.348154, 538077.8323, 1000]
    - [learner_rollouts, 3098.968424, 540053.4069, 1000]
    - [learner_rollouts, 3064.640517, 536373.3905, 1000]
    - [learner_rollouts, 3106.400773, 540853.0474, 1000]
    - [learner_rollouts, 3076.099468, 538937.8722, 1000]
    - [learner_rollouts, 3061.733105, 535182.1482, 1000]
    - [learner_rollouts, 3070.174221, 537490.4725, 1000]
    - [learner_rollouts, 3065.763359, 537046.7381, 1000]
    - [learner_rollouts, 3108.298455, 540395.9546, 1000]
    - [learner_rollouts, 3073.699371, 538019.1976, 1000]
    - [learner_rollouts, 3109.41856, 541155.7082, 1000]
    - [learner_rollouts, 3069.131419, 537609.8729, 1000]
    - [learner_rollouts, 3106.602529, 541248.4598, 1000]
    - [learner_rollouts, 3093.24752, 540890.1945, 1000]
    - [learner_rollouts, 3096.285063, 540394.6933, 1000]
    - [learner_rollouts, 3062.875535, 536975.1406, 1000]
wasserstein:
  w1: 0.2854750999
  w2: 0.3081860529
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does
  summary: does what the demos do (its base covers 1.02 x the demos' distance per episode (rootx_vel 2.09, the demos' 2.39); episodes 1000 steps, the demos' 854; largest gap thigh_joint 1.07 spreads)
  largest_gap: 1.071931156
  largest_gap_state: thigh_joint
  mean_gap: 0.3410624123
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
  speed: 2.088277286
  progress_ratio: 1.022927216
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [thigh_joint, 1.071931156, -0.2967473672, -0.4693879384, 0.1635015769]
    - [rooty, 0.536635013, -0.03004954838, -0.009687211303, 0.04098279319]
    - [rootx_vel, 0.5114242064, 2.088277286, 2.389922755, 0.5956471146]
    - [rootz, 0.5065279062, 1.422084415, 1.34340452, 0.1553318067]
    - [leg_joint, 0.4438095758, -0.08226392235, -0.04939407617, 0.07530304225]
    - [leg_joint_vel, 0.1856432644, -0.002446793649, -0.02706104889, 1.684594686]
    - [thigh_joint_vel, 0.161188029, -0.02930322387, -0.1344069042, 1.646463046]
    - [rooty_vel, 0.1483299142, -0.008159221333, -0.0006983582363, 0.7271889614]
    - [foot_joint_vel, 0.07683373084, 0.2313265068, 0.1008727531, 5.888193858]
    - [rootz_vel, 0.05620257834, 0.01549122467, -0.02040184712, 1.469979923]
    - [foot_joint, 0.0531611617, 0.1661252404, 0.1365215292, 0.5765529564]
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
wall_s: 17.69409334

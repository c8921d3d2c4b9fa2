# treward evaluate --reward hopper_s5000_kept/reward_iter_075.yaml --policy hopper_s5000_kept/policy_last.bin --bag bags/hopper_s5000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 2.191*foot_joint - 0.4175*rootz_vel - 84.08*foot_joint*rootz_vel + 284.5*rootz + 254.4*rootx_vel + 4.11*rootz*foot_joint + 417.8*rootz*rootx_vel + 8.221*foot_joint*rootx_vel + 14.77*rootz*foot_joint*rootx_vel - 0.489*rootz*rootz_vel - 161*rootz*foot_joint*rootz_vel + 139.8*rootz^2 - 133.3*thigh_joint*foot_joint_vel^2 - 328.2*thigh_joint*rootx_vel + 158.2*thigh_joint^2 - 169*thigh_joint^3 - 314.7*rooty^2*thigh_joint - 235*thigh_joint^2*leg_joint + 356.7*rootz*rootx_vel^2 - 528.3*rootz*thigh_joint*rootx_vel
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
  policy_file: hopper_s5000_kept/policy_last.bin
  pooled:
    episodes: 30
    return_mean: 2948.150875
    return_std: 15.09824986
    mean_x_velocity: 1.948875105
    mean_length: 1000
  std_of_seed_means: 0.4703151935
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2947.498887
        return_std: 15.26980165
        mean_x_velocity: 1.94822139
        mean_length: 1000
        returns: [2962.323166, 2946.694308, 2964.951128, 2927.785467, 2922.092502, 2963.36349, 2952.259942, 2954.557235, 2953.707633, 2927.253994]
        x_velocities: [1.96304925, 1.947415846, 1.96567504, 1.928498434, 1.922806658, 1.964090196, 1.952991119, 1.955285833, 1.954427955, 1.927973568]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2948.362948
        return_std: 18.83206518
        mean_x_velocity: 1.949088455
        mean_length: 1000
        returns: [2954.989092, 2950.817794, 2943.346673, 2988.076535, 2932.742149, 2968.007136, 2925.497624, 2952.66982, 2921.589301, 2945.893358]
        x_velocities: [1.955715125, 1.951544614, 1.944068207, 1.98880834, 1.933474391, 1.968741573, 1.926208893, 1.953399356, 1.922307935, 1.946616118]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2948.59079
        return_std: 9.767002402
        mean_x_velocity: 1.949315469
        mean_length: 1000
        returns: [2952.582742, 2955.657725, 2939.753029, 2938.014598, 2943.997209, 2966.60029, 2931.937802, 2956.815836, 2951.27911, 2949.269559]
        x_velocities: [1.953304139, 1.956391347, 1.940468601, 1.938738575, 1.944725395, 1.967322719, 1.932652304, 1.957539887, 1.952008999, 1.950002727]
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
  return_mean: 2783.357071
  return_std: 627.9689176
expert_reference: expert_demos
expert_return: 2783.357071
return_ratio: 1.05920685
learned_return_gap: -26110.93498
correlation:
  pearson: 0.9996399941
  pearson_without_learner: 0.9997091556
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 274521.4, 615]
    - [expert_policy_rollouts, 2415.016147, 314085.802, 694]
    - [expert_policy_rollouts, 3387.591443, 440037.947, 1000]
    - [expert_policy_rollouts, 2084.353348, 271006.0057, 609]
    - [expert_policy_rollouts, 3296.192459, 429136.9087, 1000]
    - [expert_policy_rollouts, 2962.441948, 384357.3047, 857]
    - [expert_policy_rollouts, 2101.138328, 273108.8173, 615]
    - [expert_policy_rollouts, 3376.881325, 438611.6863, 1000]
    - [expert_policy_rollouts, 1881.148712, 247591.5353, 558]
    - [expert_policy_rollouts, 1892.253901, 248750.1848, 561]
    - [expert_policy_rollouts, 3342.698954, 433252.9037, 1000]
    - [expert_policy_rollouts, 2858.172387, 371117.856, 827]
    - [expert_policy_rollouts, 2063.049775, 268613.2436, 603]
    - [expert_policy_rollouts, 2754.524868, 359635.5438, 803]
    - [expert_policy_rollouts, 1902.00548, 249097.1583, 563]
    - [expert_policy_rollouts, 2355.665594, 307123.1905, 690]
    - [expert_policy_rollouts, 3411.334743, 444361.3188, 1000]
    - [expert_policy_rollouts, 3313.238531, 430131.9013, 1000]
    - [expert_policy_rollouts, 3347.450402, 435336.8524, 1000]
    - [expert_policy_rollouts, 2111.066679, 274756.7066, 617]
    - [expert_policy_rollouts, 2801.170187, 364703.1956, 814]
    - [expert_policy_rollouts, 1902.301164, 249528.101, 564]
    - [expert_policy_rollouts, 2198.966202, 286806.4258, 640]
    - [expert_policy_rollouts, 3354.748848, 437090.2271, 1000]
    - [expert_policy_rollouts, 3388.446619, 439911.5544, 1000]
    - [expert_policy_rollouts, 3355.262676, 435327.0558, 1000]
    - [expert_policy_rollouts, 2391.464557, 311825.3413, 693]
    - [expert_policy_rollouts, 2804.322816, 365242.6489, 819]
    - [expert_policy_rollouts, 2843.594141, 369311.6522, 830]
    - [expert_policy_rollouts, 1939.166559, 253246.8933, 573]
    - [expert_policy_rollouts, 3377.31092, 436961.7724, 1000]
    - [expert_policy_rollouts, 2817.246567, 366927.9595, 824]
    - [expert_policy_rollouts, 2829.605766, 367931.3808, 826]
    - [expert_policy_rollouts, 2195.366114, 286727.153, 640]
    - [expert_policy_rollouts, 1964.933583, 255951.4996, 578]
    - [expert_policy_rollouts, 1925.718408, 251604.1102, 570]
    - [expert_policy_rollouts, 3336.98401, 432024.6416, 1000]
    - [expert_policy_rollouts, 1969.879389, 256335.6243, 578]
    - [expert_policy_rollouts, 3339.269664, 435012.8116, 1000]
    - [expert_policy_rollouts, 2613.449208, 339227.188, 744]
    - [expert_policy_rollouts, 2115.782163, 274814.2331, 614]
    - [expert_policy_rollouts, 3026.759532, 396243.0661, 886]
    - [expert_policy_rollouts, 1909.161281, 250110.7616, 564]
    - [expert_policy_rollouts, 3377.520915, 436686.6777, 1000]
    - [expert_policy_rollouts, 3404.78196, 440549.8282, 1000]
    - [expert_policy_rollouts, 1950.96442, 254474.6023, 575]
    - [expert_policy_rollouts, 1898.119469, 248946.4328, 562]
    - [expert_policy_rollouts, 1970.540393, 256167.6027, 582]
    - [expert_policy_rollouts, 3020.859916, 396446.6024, 884]
    - [expert_policy_rollouts, 3381.750612, 437458.4729, 1000]
    - [non_expert_demos, 558.366838, 63503.88693, 180]
    - [non_expert_demos, 557.0787072, 64275.87603, 180]
    - [non_expert_demos, 15.6423472, 3864.30618, 24]
    - [non_expert_demos, 527.9848692, 60213.85319, 178]
    - [non_expert_demos, 540.3953524, 62130.66295, 177]
    - [non_expert_demos, 543.17972, 62441.28537, 177]
    - [non_expert_demos, 559.9679228, 64627.70052, 182]
    - [non_expert_demos, 43.96688969, 9695.158979, 59]
    - [non_expert_demos, 42.8413408, 9249.539551, 56]
    - [non_expert_demos, 547.7904188, 62785.49675, 179]
    - [non_expert_demos, 563.8196168, 65163.70009, 182]
    - [non_expert_demos, 19.48650969, 4193.453819, 25]
    - [non_expert_demos, 537.3645969, 61797.30088, 178]
    - [non_expert_demos, 79.35987457, 15790.89332, 93]
    - [non_expert_demos, 45.9312946, 9809.083919, 59]
    - [non_expert_demos, 535.1978214, 61248.63245, 174]
    - [non_expert_demos, 545.975882, 62631.23641, 181]
    - [non_expert_demos, 534.6755372, 60353.40823, 176]
    - [non_expert_demos, 549.1254732, 62687.39887, 179]
    - [non_expert_demos, 562.0591166, 64793.66584, 181]
    - [learner_rollouts, 2944.918357, 387814.778, 1000]
    - [learner_rollouts, 2934.714486, 387512.5751, 1000]
    - [learner_rollouts, 2911.935799, 385724.9219, 1000]
    - [learner_rollouts, 2945.718787, 388102.8909, 1000]
    - [learner_rollouts, 2965.757941, 390226.9688, 1000]
    - [learner_rollouts, 2944.928894, 387284.333, 1000]
    - [learner_rollouts, 2951.951501, 387690.1563, 1000]
    - [learner_rollouts, 2934.548385, 385934.8269, 1000]
    - [learner_rollouts, 2938.038624, 386667.2595, 1000]
    - [learner_rollouts, 2932.915404, 387806.2235, 1000]
    - [learner_rollouts, 2961.128928, 388594.7164, 1000]
    - [learner_rollouts, 2940.725777, 386976.7533, 1000]
    - [learner_rollouts, 2942.242811, 387173.4988, 1000]
    - [learner_rollouts, 2948.710088, 388419.6208, 1000]
    - [learner_rollouts, 2974.444072, 389225.5405, 1000]
    - [learner_rollouts, 2953.546716, 388728.9537, 1000]
    - [learner_rollouts, 2937.877561, 386528.8036, 1000]
    - [learner_rollouts, 2962.437336, 389234.9558, 1000]
    - [learner_rollouts, 2936.760633, 386849.4294, 1000]
    - [learner_rollouts, 2938.238963, 386325.5795, 1000]
    - [learner_rollouts, 2938.806223, 386791.5754, 1000]
    - [learner_rollouts, 2944.216412, 387897.2551, 1000]
    - [learner_rollouts, 2938.341316, 386754.2271, 1000]
    - [learner_rollouts, 2949.698043, 388165.3058, 1000]
    - [learner_rollouts, 2941.751088, 387853.8598, 1000]
    - [learner_rollouts, 2933.101845, 386588.606, 1000]
    - [learner_rollouts, 2962.134741, 388612.6471, 1000]
    - [learner_rollouts, 2947.350093, 387351.0548, 1000]
    - [learner_rollouts, 2954.769068, 387860.32, 1000]
    - [learner_rollouts, 2962.645678, 388839.6092, 1000]
    - [learner_rollouts, 2960.007829, 388594.2364, 1000]
    - [learner_rollouts, 2902.810932, 384127.3539, 1000]
    - [learner_rollouts, 2937.273354, 386734.9771, 1000]
    - [learner_rollouts, 2947.079301, 388349.319, 1000]
    - [learner_rollouts, 2974.136786, 389510.3795, 1000]
    - [learner_rollouts, 2924.486786, 386616.0697, 1000]
    - [learner_rollouts, 2970.634706, 389966.0332, 1000]
    - [learner_rollouts, 2961.099403, 388766.6951, 1000]
    - [learner_rollouts, 2978.051826, 390916.4287, 1000]
    - [learner_rollouts, 2938.848121, 386978.8756, 1000]
    - [learner_rollouts, 2912.700647, 386353.0816, 1000]
    - [learner_rollouts, 2947.845174, 388011.9689, 1000]
    - [learner_rollouts, 2974.484695, 390884.449, 1000]
    - [learner_rollouts, 2935.191895, 388100.024, 1000]
    - [learner_rollouts, 2960.542547, 387572.6443, 1000]
    - [learner_rollouts, 2932.736909, 387177.9097, 1000]
    - [learner_rollouts, 2949.897598, 387263.3791, 1000]
    - [learner_rollouts, 2949.157581, 387354.4042, 1000]
    - [learner_rollouts, 2937.796301, 388008.0147, 1000]
    - [learner_rollouts, 2941.922752, 388243.7261, 1000]
    - [learner_rollouts, 2944.804456, 387566.4964, 1000]
    - [learner_rollouts, 2965.222631, 388381.9931, 1000]
    - [learner_rollouts, 2933.261444, 386590.4142, 1000]
    - [learner_rollouts, 2957.992474, 389477.0257, 1000]
    - [learner_rollouts, 2953.869812, 387447.2241, 1000]
    - [learner_rollouts, 2934.848413, 386416.4738, 1000]
    - [learner_rollouts, 2943.491436, 386924.1107, 1000]
    - [learner_rollouts, 2926.603554, 385765.2774, 1000]
    - [learner_rollouts, 2948.065324, 388955.6999, 1000]
    - [learner_rollouts, 2947.631697, 386929.0567, 1000]
    - [learner_rollouts, 2927.846914, 385241.152, 1000]
    - [learner_rollouts, 2941.361371, 387761.2209, 1000]
    - [learner_rollouts, 2980.483783, 391335.9738, 1000]
    - [learner_rollouts, 2943.157781, 386855.8748, 1000]
    - [learner_rollouts, 2918.930263, 385341.9769, 1000]
    - [learner_rollouts, 2950.983263, 387965.6121, 1000]
    - [learner_rollouts, 2942.288313, 386419.8065, 1000]
    - [learner_rollouts, 2940.891407, 389067.6941, 1000]
    - [learner_rollouts, 2958.625648, 388682.2298, 1000]
    - [learner_rollouts, 2948.68396, 388380.9555, 1000]
    - [learner_rollouts, 2934.939232, 385752.8318, 1000]
    - [learner_rollouts, 2939.150251, 387153.3485, 1000]
    - [learner_rollouts, 2969.03509, 389381.9867, 1000]
    - [learner_rollouts, 2933.689558, 385649.2203, 1000]
    - [learner_rollouts, 2946.484865, 387262.8161, 1000]
    - [learner_rollouts, 2951.971895, 388975.6482, 1000]
    - [learner_rollouts, 2934.140838, 385827.3905, 1000]
    - [learner_rollouts, 2912.9408, 384926.0413, 1000]
    - [learner_rollouts, 2932.220919, 385994.8496, 1000]
    - [learner_rollouts, 2934.228144, 386958.5123, 1000]
wasserstein:
  w1: 0.3024705103
  w2: 0.3281383727
  states_per_set: 1000
  expert_states_available: 81940
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does
  summary: does what the demos do (its base covers 0.99 x the demos' distance per episode (rootx_vel 1.95, the demos' 2.40); episodes 1000 steps, the demos' 819; largest gap thigh_joint 1.21 spreads)
  largest_gap: 1.214793805
  largest_gap_state: thigh_joint
  mean_gap: 0.4251592011
  demos_against_demos_gap: 0.04945389383
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 819.4
  length_ratio: 1.220405175
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.396012126
  speed: 1.947647621
  progress_ratio: 0.9920313879
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [thigh_joint, 1.214793805, -0.2661968967, -0.4757335617, 0.1724879453]
    - [leg_joint, 1.003620449, -0.1256733098, -0.04922135353, 0.07622801413]
    - [rootx_vel, 0.7355456283, 1.947647621, 2.396012126, 0.6110080364]
    - [rooty, 0.5278611466, -0.0264862824, -0.01010078438, 0.04078325886]
    - [rootz, 0.3364288414, 1.39374337, 1.340876898, 0.1571401303]
    - [rooty_vel, 0.2388320871, -0.004356644513, -0.0005232633684, 0.7325824228]
    - [thigh_joint_vel, 0.1908839582, -0.02292860967, -0.1569568591, 1.652132984]
    - [leg_joint_vel, 0.1850915284, -0.007462641857, -0.03076444611, 1.693584705]
    - [foot_joint_vel, 0.1530593715, 0.1085091712, 0.1040752164, 5.896044156]
    - [rootz_vel, 0.04929932621, 0.0009245633018, -0.03609514036, 1.46994877]
    - [foot_joint, 0.04133507143, 0.1315994415, 0.1344634875, 0.5770172589]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.13 x the demos' distance per episode (rootx_vel 1.80, the demos' 2.40), below 0.80; its episodes last 141 steps, the demos' 819 (below 0.80 of them); largest gap leg_joint 2.95 spreads, beyond 2.00: it moves otherwise than the demos; next rootz 1.46, rootx_vel 1.22; demos against demos 0.05"
  largest_gap: 2.948387136
  largest_gap_state: leg_joint
  mean_gap: 0.8494911141
  demos_against_demos_gap: 0.04945389383
  gap_limit: 2
  episode_length: 141
  demo_episode_length: 819.4
  length_ratio: 0.1720771296
  min_length_ratio: 0.8
  episodes: 20
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.396012126
  speed: 1.799253703
  progress_ratio: 0.1292190508
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [leg_joint, 2.948387136, -0.2737449165, -0.04922135353, 0.07622801413]
    - [rootz, 1.461046095, 1.111287982, 1.340876898, 0.1571401303]
    - [rootx_vel, 1.21724081, 1.799253703, 2.396012126, 0.6110080364]
    - [rooty, 0.9450860453, 0.01694582124, -0.01010078438, 0.04078325886]
    - [thigh_joint, 0.9070025359, -0.3960679704, -0.4757335617, 0.1724879453]
    - [leg_joint_vel, 0.4764040511, -0.1321996808, -0.03076444611, 1.693584705]
    - [thigh_joint_vel, 0.418893659, -0.8490139337, -0.1569568591, 1.652132984]
    - [rootz_vel, 0.3579273884, -0.3582113464, -0.03609514036, 1.46994877]
    - [rooty_vel, 0.2345617558, -0.02366857414, -0.0005232633684, 0.7325824228]
    - [foot_joint_vel, 0.2186069658, 0.121384635, 0.1040752164, 5.896044156]
    - [foot_joint, 0.1592458137, 0.2186347236, 0.1344634875, 0.5770172589]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
expert_policy_verdict:
  verdict: does
  summary: does what the demos do (its base covers 0.89 x the demos' distance per episode (rootx_vel 2.42, the demos' 2.40); episodes 721 steps, the demos' 819; largest gap rooty 0.11 spreads)
  largest_gap: 0.112744322
  largest_gap_state: rooty
  mean_gap: 0.05191743208
  demos_against_demos_gap: 0.04945389383
  gap_limit: 2
  episode_length: 721.2
  demo_episode_length: 819.4
  length_ratio: 0.8801562119
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.396012126
  speed: 2.415180731
  progress_ratio: 0.8871976483
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rooty, 0.112744322, -0.009050277264, -0.01010078438, 0.04078325886]
    - [thigh_joint, 0.1101034259, -0.4769829463, -0.4757335617, 0.1724879453]
    - [rootx_vel, 0.09494532547, 2.415180731, 2.396012126, 0.6110080364]
    - [rooty_vel, 0.0588149965, 0.001677083084, -0.0005232633684, 0.7325824228]
    - [rootz, 0.04545429044, 1.339682843, 1.340876898, 0.1571401303]
    - [thigh_joint_vel, 0.03088583954, -0.2045123459, -0.1569568591, 1.652132984]
    - [leg_joint, 0.02915597507, -0.05136836193, -0.04922135353, 0.07622801413]
    - [leg_joint_vel, 0.02896691207, -0.04760003132, -0.03076444611, 1.693584705]
    - [rootz_vel, 0.02633499651, -0.07190447306, -0.03609514036, 1.46994877]
    - [foot_joint_vel, 0.02001061338, 0.1000758131, 0.1040752164, 5.896044156]
    - [foot_joint, 0.01367505596, 0.1406541498, 0.1344634875, 0.5770172589]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
wall_s: 22.7073545

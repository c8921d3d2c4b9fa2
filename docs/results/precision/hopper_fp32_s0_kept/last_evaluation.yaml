# treward evaluate --reward hopper_fp32_s0_kept/reward_iter_075.yaml --policy hopper_fp32_s0_kept/policy_last.bin --bag runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 0.6206*foot_joint + 0.294*rootz_vel - 75.23*foot_joint*rootz_vel + 262.9*rootz + 0.9086*rootz*foot_joint + 0.5352*rootz*rootz_vel - 141.4*rootz*foot_joint*rootz_vel + 254.5*rootx_vel + 409.7*rootz*rootx_vel + 4.973*foot_joint*rootx_vel + 7.956*rootz*foot_joint*rootx_vel + 123.4*rootz^2 - 334.8*thigh_joint*rootx_vel + 180.1*thigh_joint^2 - 421.2*rootz^2*thigh_joint - 687.1*rootz*thigh_joint*rootx_vel + 78.56*foot_joint^2*rootx_vel - 140.6*foot_joint*rootx_vel*rootz_vel - 30.53*thigh_joint
reward_parameters: 19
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
  policy_file: hopper_fp32_s0_kept/policy_last.bin
  pooled:
    episodes: 30
    return_mean: 3011.419908
    return_std: 32.86189307
    mean_x_velocity: 2.012193458
    mean_length: 1000
  std_of_seed_means: 17.16560251
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3030.823803
        return_std: 8.050588444
        mean_x_velocity: 2.031590418
        mean_length: 1000
        returns: [3032.790152, 3036.40918, 3041.032163, 3031.971698, 3015.99259, 3031.358764, 3018.266066, 3035.020742, 3039.941908, 3025.454768]
        x_velocities: [2.033562308, 2.037168095, 2.041807682, 2.032741813, 2.016765864, 2.032120876, 2.019033295, 2.035784993, 2.040702688, 2.02621657]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3014.35139
        return_std: 21.8456904
        mean_x_velocity: 2.015122879
        mean_length: 1000
        returns: [3036.053178, 2983.036275, 3025.867619, 2968.086891, 3003.069809, 3032.283329, 3030.535199, 3025.936427, 3010.566795, 3028.078374]
        x_velocities: [2.036821378, 1.983816174, 2.026634531, 1.968861254, 2.003847097, 2.033055507, 2.031293155, 2.026705188, 2.011337944, 2.028856559]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2989.084533
        return_std: 42.58746478
        mean_x_velocity: 1.989867078
        mean_length: 1000
        returns: [3029.097009, 2955.05711, 3023.137318, 3022.213237, 2951.984429, 2895.487159, 3024.340411, 2993.755387, 3025.853762, 2969.919503]
        x_velocities: [2.029866018, 1.955847841, 2.02390102, 2.022988639, 1.952758899, 1.896307779, 2.025112026, 1.9945419, 2.026618095, 1.970728565]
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
return_ratio: 1.039754775
learned_return_gap: -8434.973816
correlation:
  pearson: 0.9994679028
  pearson_without_learner: 0.9996973238
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 270852.8043, 615]
    - [expert_policy_rollouts, 2415.016147, 310089.435, 694]
    - [expert_policy_rollouts, 3387.591443, 433433.4527, 1000]
    - [expert_policy_rollouts, 2084.353348, 267315.7927, 609]
    - [expert_policy_rollouts, 3296.192459, 422929.8661, 1000]
    - [expert_policy_rollouts, 2962.441948, 379691.3575, 857]
    - [expert_policy_rollouts, 2101.138328, 269352.7678, 615]
    - [expert_policy_rollouts, 3376.881325, 431960.6043, 1000]
    - [expert_policy_rollouts, 1881.148712, 243816.2336, 558]
    - [expert_policy_rollouts, 1892.253901, 244989.8234, 561]
    - [expert_policy_rollouts, 3342.698954, 427578.9795, 1000]
    - [expert_policy_rollouts, 2858.172387, 366879.5991, 827]
    - [expert_policy_rollouts, 2063.049775, 265425.1121, 603]
    - [expert_policy_rollouts, 2754.524868, 354845.8412, 803]
    - [expert_policy_rollouts, 1902.00548, 245958.4809, 563]
    - [expert_policy_rollouts, 2355.665594, 303657.0944, 690]
    - [expert_policy_rollouts, 3411.334743, 438885.7496, 1000]
    - [expert_policy_rollouts, 3313.238531, 423630.9934, 1000]
    - [expert_policy_rollouts, 3347.450402, 429457.7391, 1000]
    - [expert_policy_rollouts, 2111.066679, 271009.9295, 617]
    - [expert_policy_rollouts, 2801.170187, 360409.2346, 814]
    - [expert_policy_rollouts, 1902.301164, 246255.0618, 564]
    - [expert_policy_rollouts, 2198.966202, 283029.8142, 640]
    - [expert_policy_rollouts, 3354.748848, 431966.0024, 1000]
    - [expert_policy_rollouts, 3388.446619, 433956.3383, 1000]
    - [expert_policy_rollouts, 3355.262676, 430124.7976, 1000]
    - [expert_policy_rollouts, 2391.464557, 308263.5745, 693]
    - [expert_policy_rollouts, 2804.322816, 360465.2456, 819]
    - [expert_policy_rollouts, 2843.594141, 363785.6785, 830]
    - [expert_policy_rollouts, 1939.166559, 250067.9771, 573]
    - [expert_policy_rollouts, 3377.31092, 430940.307, 1000]
    - [expert_policy_rollouts, 2817.246567, 361945.4995, 824]
    - [expert_policy_rollouts, 2829.605766, 362930.799, 826]
    - [expert_policy_rollouts, 2195.366114, 283080.9338, 640]
    - [expert_policy_rollouts, 1964.933583, 252635.5795, 578]
    - [expert_policy_rollouts, 1925.718408, 248337.9474, 570]
    - [expert_policy_rollouts, 3336.98401, 426597.8624, 1000]
    - [expert_policy_rollouts, 1969.879389, 253011.3541, 578]
    - [expert_policy_rollouts, 3339.269664, 429836.1919, 1000]
    - [expert_policy_rollouts, 2613.449208, 334856.6476, 744]
    - [expert_policy_rollouts, 2115.782163, 271007.9404, 614]
    - [expert_policy_rollouts, 3026.759532, 391447.3997, 886]
    - [expert_policy_rollouts, 1909.161281, 246820.1816, 564]
    - [expert_policy_rollouts, 3377.520915, 430768.7201, 1000]
    - [expert_policy_rollouts, 3404.78196, 434243.2164, 1000]
    - [expert_policy_rollouts, 1950.96442, 251151.4057, 575]
    - [expert_policy_rollouts, 1898.119469, 245740.8308, 562]
    - [expert_policy_rollouts, 1970.540393, 252711.361, 582]
    - [expert_policy_rollouts, 3020.859916, 391311.8458, 884]
    - [expert_policy_rollouts, 3381.750612, 431189.5905, 1000]
    - [non_expert_demos, 356.8176428, 42579.5788, 138]
    - [non_expert_demos, 524.5630916, 57753.49667, 175]
    - [non_expert_demos, 539.4126617, 60589.37188, 177]
    - [non_expert_demos, 16.02808935, 3386.78963, 23]
    - [non_expert_demos, 48.0373694, 10078.78569, 69]
    - [non_expert_demos, 548.4131757, 60667.1777, 178]
    - [non_expert_demos, 549.3959249, 60390.99967, 181]
    - [non_expert_demos, 624.7874542, 70874.40452, 207]
    - [non_expert_demos, 549.0829718, 61353.19499, 179]
    - [non_expert_demos, 552.783422, 61397.87288, 178]
    - [non_expert_demos, 19.10565975, 3676.937341, 24]
    - [non_expert_demos, 39.56042605, 8092.245007, 55]
    - [non_expert_demos, 557.0191899, 61018.86195, 180]
    - [non_expert_demos, 558.5926988, 61952.46666, 180]
    - [non_expert_demos, 502.0277962, 54284.76966, 167]
    - [non_expert_demos, 573.8676708, 61625.49432, 184]
    - [non_expert_demos, 349.484184, 38955.06666, 137]
    - [non_expert_demos, 358.5263713, 42153.30531, 140]
    - [non_expert_demos, 542.6291692, 59870.10727, 177]
    - [non_expert_demos, 553.5837508, 61433.23576, 178]
    - [learner_rollouts, 2957.208529, 375436.5183, 1000]
    - [learner_rollouts, 3015.087111, 380793.9444, 1000]
    - [learner_rollouts, 3017.715399, 382035.6667, 1000]
    - [learner_rollouts, 3026.482912, 379176.3894, 1000]
    - [learner_rollouts, 3029.510368, 382657.8227, 1000]
    - [learner_rollouts, 3028.069767, 380970.4627, 1000]
    - [learner_rollouts, 2999.898517, 381967.6875, 1000]
    - [learner_rollouts, 3044.083347, 384221.1776, 1000]
    - [learner_rollouts, 3020.472789, 381006.8541, 1000]
    - [learner_rollouts, 2090.228064, 262770.3965, 690]
    - [learner_rollouts, 3010.174557, 382569.9281, 1000]
    - [learner_rollouts, 2965.340576, 373116.3122, 1000]
    - [learner_rollouts, 2980.160622, 377722.9014, 1000]
    - [learner_rollouts, 3045.899679, 384717.6479, 1000]
    - [learner_rollouts, 3030.395338, 383432.5365, 1000]
    - [learner_rollouts, 3038.349326, 382190.9981, 1000]
    - [learner_rollouts, 3039.678807, 383352.2981, 1000]
    - [learner_rollouts, 2997.314161, 379271.2147, 1000]
    - [learner_rollouts, 3039.657596, 383292.4278, 1000]
    - [learner_rollouts, 2989.181073, 378664.3994, 1000]
    - [learner_rollouts, 3043.285777, 384312.6314, 1000]
    - [learner_rollouts, 3004.024166, 379008.9101, 1000]
    - [learner_rollouts, 2942.931049, 373881.6928, 1000]
    - [learner_rollouts, 3016.588489, 381313.6273, 1000]
    - [learner_rollouts, 3031.287671, 380880.3192, 1000]
    - [learner_rollouts, 3020.808021, 380788.0426, 1000]
    - [learner_rollouts, 3047.595326, 380894.9251, 1000]
    - [learner_rollouts, 3042.39205, 385076.6165, 1000]
    - [learner_rollouts, 3037.719702, 382328.5511, 1000]
    - [learner_rollouts, 3021.058036, 379049.2984, 1000]
    - [learner_rollouts, 3032.115704, 381439.9864, 1000]
    - [learner_rollouts, 3023.537334, 381690.5712, 1000]
    - [learner_rollouts, 3018.431255, 379307.0562, 1000]
    - [learner_rollouts, 1979.715235, 252851.9132, 691]
    - [learner_rollouts, 3017.529364, 380085.5565, 1000]
    - [learner_rollouts, 3002.987623, 380897.8372, 1000]
    - [learner_rollouts, 3013.361222, 380860.8134, 1000]
    - [learner_rollouts, 1841.317555, 234807.6926, 630]
    - [learner_rollouts, 3038.416559, 380261.4858, 1000]
    - [learner_rollouts, 3022.326816, 380763.093, 1000]
    - [learner_rollouts, 2986.017705, 376544.0765, 1000]
    - [learner_rollouts, 3032.980784, 381218.572, 1000]
    - [learner_rollouts, 3039.502254, 384401.6115, 1000]
    - [learner_rollouts, 3034.146809, 384161.6886, 1000]
    - [learner_rollouts, 3041.717407, 380520.5088, 1000]
    - [learner_rollouts, 3031.972707, 380393.481, 1000]
    - [learner_rollouts, 2962.385833, 377978.7419, 1000]
    - [learner_rollouts, 2991.654206, 379283.0484, 1000]
    - [learner_rollouts, 2995.917, 378782.9486, 1000]
    - [learner_rollouts, 2904.845117, 368632.6163, 1000]
    - [learner_rollouts, 3039.614652, 383185.2551, 1000]
    - [learner_rollouts, 3012.16132, 379999.6281, 1000]
    - [learner_rollouts, 3033.112033, 380385.9405, 1000]
    - [learner_rollouts, 3042.027232, 381754.7416, 1000]
    - [learner_rollouts, 3046.438534, 383651.7164, 1000]
    - [learner_rollouts, 3033.542634, 382115.9675, 1000]
    - [learner_rollouts, 3028.000234, 383283.078, 1000]
    - [learner_rollouts, 2978.652369, 377725.6323, 1000]
    - [learner_rollouts, 2999.151211, 380389.4011, 1000]
    - [learner_rollouts, 3037.618191, 383848.6879, 1000]
    - [learner_rollouts, 3018.678731, 382183.5161, 1000]
    - [learner_rollouts, 3032.770673, 381689.5065, 1000]
    - [learner_rollouts, 3051.798784, 383855.5621, 1000]
    - [learner_rollouts, 3052.362792, 383728.0116, 1000]
    - [learner_rollouts, 3002.093763, 379927.9317, 1000]
    - [learner_rollouts, 2965.661461, 375381.5434, 1000]
    - [learner_rollouts, 2996.845237, 381571.3014, 1000]
    - [learner_rollouts, 2989.192574, 376271.7892, 1000]
    - [learner_rollouts, 2956.707119, 375269.9831, 1000]
    - [learner_rollouts, 3020.608563, 382074.9098, 1000]
    - [learner_rollouts, 3033.312886, 382638.8712, 1000]
    - [learner_rollouts, 2941.487605, 374355.5373, 1000]
    - [learner_rollouts, 2947.58721, 375221.9681, 1000]
    - [learner_rollouts, 3006.293671, 381230.2318, 1000]
    - [learner_rollouts, 3019.432842, 382636.8573, 1000]
    - [learner_rollouts, 2992.902222, 378295.1408, 1000]
    - [learner_rollouts, 3027.871216, 382389.6525, 1000]
    - [learner_rollouts, 2972.073792, 375950.9557, 1000]
    - [learner_rollouts, 1833.714251, 233720.3122, 629]
    - [learner_rollouts, 3018.367373, 383539.9534, 1000]
wasserstein:
  w1: 0.2879005827
  w2: 0.3091477222
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does
  summary: does what the demos do (its base covers 0.99 x the demos' distance per episode (rootx_vel 2.01, the demos' 2.39); episodes 1000 steps, the demos' 854; largest gap thigh_joint 1.26 spreads)
  largest_gap: 1.255082766
  largest_gap_state: thigh_joint
  mean_gap: 0.3382972241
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
  speed: 2.011146176
  progress_ratio: 0.9851451102
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [thigh_joint, 1.255082766, -0.264179927, -0.4693879384, 0.1635015769]
    - [rootx_vel, 0.646804689, 2.011146176, 2.389922755, 0.5956471146]
    - [rooty, 0.4177719351, -0.02575174895, -0.009687211303, 0.04098279319]
    - [rootz, 0.3998699512, 1.405517042, 1.34340452, 0.1553318067]
    - [thigh_joint_vel, 0.2581286847, -0.04038880986, -0.1344069042, 1.646463046]
    - [leg_joint, 0.1648639743, -0.06044733245, -0.04939407617, 0.07530304225]
    - [foot_joint_vel, 0.1441021053, 0.09554027265, 0.1008727531, 5.888193858]
    - [foot_joint, 0.1417316021, 0.1694000338, 0.1365215292, 0.5765529564]
    - [rooty_vel, 0.1240947312, -0.001868591712, -0.0006983582363, 0.7271889614]
    - [leg_joint_vel, 0.1237494856, 0.0001320413022, -0.02706104889, 1.684594686]
    - [rootz_vel, 0.0450695407, 0.04419133995, -0.02040184712, 1.469979923]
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
wall_s: 16.16653811

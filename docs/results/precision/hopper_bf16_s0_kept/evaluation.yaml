# treward evaluate --reward hopper_bf16_s0_kept/reward.yaml --policy hopper_bf16_s0_kept/policy.bin --bag runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 2.616*foot_joint + 0.5982*rootz_vel - 103.3*foot_joint*rootz_vel + 391.3*rootz + 4.524*rootz*foot_joint + 1.016*rootz*rootz_vel - 198.4*rootz*foot_joint*rootz_vel + 283.4*rootx_vel + 464.9*rootz*rootx_vel + 8.057*foot_joint*rootx_vel + 13.62*rootz*foot_joint*rootx_vel + 193*rootz^2 - 352.7*thigh_joint*rootx_vel + 191.8*thigh_joint^2 + 370.9*rootz^2*rootx_vel + 46.83*rooty^2 - 202.6*thigh_joint^2*leg_joint - 218.7*rooty^2*thigh_joint - 210.3*rootz*thigh_joint - 115.8*thigh_joint^3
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
  policy_file: hopper_bf16_s0_kept/policy.bin
  pooled:
    episodes: 30
    return_mean: 2286.825707
    return_std: 919.4390053
    mean_x_velocity: 2.268477956
    mean_length: 701.5333333
  std_of_seed_means: 221.2811724
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2576.853464
        return_std: 774.6015179
        mean_x_velocity: 2.232208294
        mean_length: 801.9
        returns: [3135.829211, 3120.087128, 2079.13615, 3137.352722, 3128.391974, 1312.356963, 3369.300065, 3160.181076, 2042.954523, 1282.944832]
        x_velocities: [2.136847468, 2.121088441, 2.376055086, 2.138370895, 2.129397251, 2.273630612, 2.370132613, 2.161175424, 2.366491822, 2.248893327]
        lengths: [1000, 1000, 616, 1000, 1000, 401, 1000, 1000, 607, 395]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2243.600632
        return_std: 878.1585994
        mean_x_velocity: 2.29221227
        mean_length: 682.8
        returns: [3136.571987, 3394.657888, 1516.324075, 2269.745358, 1420.471729, 1707.853582, 1020.515054, 3146.383932, 3341.153848, 1482.328866]
        x_velocities: [2.137578353, 2.395460057, 2.318843157, 2.413970731, 2.327519083, 2.349601836, 2.180122298, 2.147389768, 2.34200335, 2.309634069]
        lengths: [1000, 1000, 457, 665, 427, 510, 321, 1000, 1000, 448]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2040.023024
        return_std: 1008.978763
        mean_x_velocity: 2.281013305
        mean_length: 619.9
        returns: [1314.814717, 1344.209239, 1331.183959, 947.8451072, 3261.78578, 3369.019569, 3242.616582, 3175.921846, 994.5680508, 1418.265386]
        x_velocities: [2.271581731, 2.279451073, 2.271601544, 2.170959095, 2.434260521, 2.36982465, 2.243565324, 2.176909327, 2.261834439, 2.330145348]
        lengths: [402, 410, 407, 299, 950, 1000, 1000, 1000, 305, 426]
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
return_ratio: 0.789573696
learned_return_gap: 102035.2458
correlation:
  pearson: 0.9988570484
  pearson_without_learner: 0.9997108831
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 341228.9316, 615]
    - [expert_policy_rollouts, 2415.016147, 388240.657, 694]
    - [expert_policy_rollouts, 3387.591443, 552989.3177, 1000]
    - [expert_policy_rollouts, 2084.353348, 336942.3036, 609]
    - [expert_policy_rollouts, 3296.192459, 541804.0361, 1000]
    - [expert_policy_rollouts, 2962.441948, 478430.3129, 857]
    - [expert_policy_rollouts, 2101.138328, 339705.7904, 615]
    - [expert_policy_rollouts, 3376.881325, 551393.9296, 1000]
    - [expert_policy_rollouts, 1881.148712, 308297.8914, 558]
    - [expert_policy_rollouts, 1892.253901, 309740.5254, 561]
    - [expert_policy_rollouts, 3342.698954, 545416.5758, 1000]
    - [expert_policy_rollouts, 2858.172387, 462046.8279, 827]
    - [expert_policy_rollouts, 2063.049775, 333799.7383, 603]
    - [expert_policy_rollouts, 2754.524868, 448040.9773, 803]
    - [expert_policy_rollouts, 1902.00548, 310227.1693, 563]
    - [expert_policy_rollouts, 2355.665594, 382190.1748, 690]
    - [expert_policy_rollouts, 3411.334743, 555750.7001, 1000]
    - [expert_policy_rollouts, 3313.238531, 542488.8608, 1000]
    - [expert_policy_rollouts, 3347.450402, 548160.2208, 1000]
    - [expert_policy_rollouts, 2111.066679, 341772.8132, 617]
    - [expert_policy_rollouts, 2801.170187, 454411.4028, 814]
    - [expert_policy_rollouts, 1902.301164, 310801.5454, 564]
    - [expert_policy_rollouts, 2198.966202, 356273.4081, 640]
    - [expert_policy_rollouts, 3354.748848, 550148.0395, 1000]
    - [expert_policy_rollouts, 3388.446619, 552452.5904, 1000]
    - [expert_policy_rollouts, 3355.262676, 547647.3202, 1000]
    - [expert_policy_rollouts, 2391.464557, 386829.8686, 693]
    - [expert_policy_rollouts, 2804.322816, 455825.559, 819]
    - [expert_policy_rollouts, 2843.594141, 461371.9786, 830]
    - [expert_policy_rollouts, 1939.166559, 315360.104, 573]
    - [expert_policy_rollouts, 3377.31092, 549146.4661, 1000]
    - [expert_policy_rollouts, 2817.246567, 458314.4434, 824]
    - [expert_policy_rollouts, 2829.605766, 459430.3744, 826]
    - [expert_policy_rollouts, 2195.366114, 356383.6043, 640]
    - [expert_policy_rollouts, 1964.933583, 318935.2501, 578]
    - [expert_policy_rollouts, 1925.718408, 313415.5545, 570]
    - [expert_policy_rollouts, 3336.98401, 543784.0613, 1000]
    - [expert_policy_rollouts, 1969.879389, 319370.8647, 578]
    - [expert_policy_rollouts, 3339.269664, 547792.8718, 1000]
    - [expert_policy_rollouts, 2613.449208, 418886.068, 744]
    - [expert_policy_rollouts, 2115.782163, 341406.1864, 614]
    - [expert_policy_rollouts, 3026.759532, 494872.5992, 886]
    - [expert_policy_rollouts, 1909.161281, 311452.9744, 564]
    - [expert_policy_rollouts, 3377.520915, 548671.8545, 1000]
    - [expert_policy_rollouts, 3404.78196, 552998.4708, 1000]
    - [expert_policy_rollouts, 1950.96442, 317267.6276, 575]
    - [expert_policy_rollouts, 1898.119469, 310035.5805, 562]
    - [expert_policy_rollouts, 1970.540393, 319454.7041, 582]
    - [expert_policy_rollouts, 3020.859916, 494897.6591, 884]
    - [expert_policy_rollouts, 3381.750612, 549692.3201, 1000]
    - [non_expert_demos, 356.8176428, 54860.77654, 138]
    - [non_expert_demos, 524.5630916, 73649.69284, 175]
    - [non_expert_demos, 539.4126617, 76838.63569, 177]
    - [non_expert_demos, 16.02808935, 5310.130578, 23]
    - [non_expert_demos, 48.0373694, 15783.35641, 69]
    - [non_expert_demos, 548.4131757, 77011.36663, 178]
    - [non_expert_demos, 549.3959249, 76878.4238, 181]
    - [non_expert_demos, 624.7874542, 90691.76731, 207]
    - [non_expert_demos, 549.0829718, 77858.23689, 179]
    - [non_expert_demos, 552.783422, 77814.57539, 178]
    - [non_expert_demos, 19.10565975, 5714.023686, 24]
    - [non_expert_demos, 39.56042605, 12725.99385, 55]
    - [non_expert_demos, 557.0191899, 77910.02038, 180]
    - [non_expert_demos, 558.5926988, 78517.81973, 180]
    - [non_expert_demos, 502.0277962, 69471.91527, 167]
    - [non_expert_demos, 573.8676708, 78756.80887, 184]
    - [non_expert_demos, 349.484184, 51792.69705, 137]
    - [non_expert_demos, 358.5263713, 54785.25745, 140]
    - [non_expert_demos, 542.6291692, 76328.63234, 177]
    - [non_expert_demos, 553.5837508, 77918.94499, 178]
    - [learner_rollouts, 3173.568705, 525462.7341, 1000]
    - [learner_rollouts, 2166.161974, 339774.5473, 641]
    - [learner_rollouts, 3199.71205, 528057.1593, 1000]
    - [learner_rollouts, 3146.450996, 522739.3843, 1000]
    - [learner_rollouts, 3259.734036, 513715.7627, 951]
    - [learner_rollouts, 3332.240308, 537101.7332, 1000]
    - [learner_rollouts, 3161.1026, 495688.0301, 920]
    - [learner_rollouts, 1013.6174, 159727.8798, 317]
    - [learner_rollouts, 2580.176846, 403850.2581, 756]
    - [learner_rollouts, 1529.396606, 238883.9205, 460]
    - [learner_rollouts, 3151.691311, 523634.5212, 1000]
    - [learner_rollouts, 3334.382989, 537425.2353, 1000]
    - [learner_rollouts, 3341.365522, 537480.499, 1000]
    - [learner_rollouts, 1007.275257, 158088.2809, 311]
    - [learner_rollouts, 3131.682416, 521683.9587, 1000]
    - [learner_rollouts, 3143.782472, 522780.0331, 1000]
    - [learner_rollouts, 1886.632073, 296783.489, 564]
    - [learner_rollouts, 3126.299806, 521325.0142, 1000]
    - [learner_rollouts, 3138.403617, 490921.7626, 908]
    - [learner_rollouts, 1023.413246, 163458.9604, 323]
    - [learner_rollouts, 1880.310683, 290762.642, 553]
    - [learner_rollouts, 3170.041546, 497959.2784, 924]
    - [learner_rollouts, 3143.825002, 522889.579, 1000]
    - [learner_rollouts, 3003.516996, 470985.5834, 874]
    - [learner_rollouts, 3155.590952, 523557.647, 1000]
    - [learner_rollouts, 1274.175629, 198370.7504, 386]
    - [learner_rollouts, 3132.908742, 522011.9509, 1000]
    - [learner_rollouts, 3157.143946, 524162.6136, 1000]
    - [learner_rollouts, 3355.460035, 526569.2418, 972]
    - [learner_rollouts, 2056.972677, 320725.2097, 610]
    - [learner_rollouts, 3140.295143, 522243.2074, 1000]
    - [learner_rollouts, 3351.424034, 537348.561, 1000]
    - [learner_rollouts, 2693.002844, 424602.7475, 793]
    - [learner_rollouts, 1509.009643, 236029.7345, 456]
    - [learner_rollouts, 3143.071854, 522547.4233, 1000]
    - [learner_rollouts, 2525.772204, 397098.638, 740]
    - [learner_rollouts, 3389.310226, 530667.2524, 983]
    - [learner_rollouts, 933.3030956, 149419.682, 296]
    - [learner_rollouts, 1296.23859, 203803.2489, 394]
    - [learner_rollouts, 925.4061482, 149576.5053, 295]
    - [learner_rollouts, 1442.57475, 225215.0101, 434]
    - [learner_rollouts, 1185.028004, 186606.0551, 367]
    - [learner_rollouts, 911.5551405, 147782.7446, 292]
    - [learner_rollouts, 3219.26986, 528827.5462, 1000]
    - [learner_rollouts, 1453.259333, 226719.0611, 436]
    - [learner_rollouts, 1032.371276, 165502.3402, 327]
    - [learner_rollouts, 2102.7955, 327929.9077, 621]
    - [learner_rollouts, 3348.921119, 537286.4312, 1000]
    - [learner_rollouts, 1756.209946, 273031.4091, 524]
    - [learner_rollouts, 2425.61059, 382485.0985, 715]
    - [learner_rollouts, 1577.601231, 247530.057, 476]
    - [learner_rollouts, 3353.281588, 537651.5003, 1000]
    - [learner_rollouts, 3185.01453, 526397.7298, 1000]
    - [learner_rollouts, 1008.819649, 159564.9316, 316]
    - [learner_rollouts, 3375.541017, 538171.7755, 1000]
    - [learner_rollouts, 3351.268263, 537082.743, 1000]
    - [learner_rollouts, 1313.306185, 203222.904, 395]
    - [learner_rollouts, 2832.904658, 443293.6397, 827]
    - [learner_rollouts, 3188.574272, 526964.8583, 1000]
    - [learner_rollouts, 3173.314382, 525759.2935, 1000]
    - [learner_rollouts, 3138.475116, 522134.198, 1000]
    - [learner_rollouts, 1050.128155, 164031.365, 319]
    - [learner_rollouts, 960.7933814, 150827.277, 299]
    - [learner_rollouts, 3321.527096, 518672.5203, 959]
    - [learner_rollouts, 1020.327416, 163213.1459, 323]
    - [learner_rollouts, 3260.868765, 531788.7355, 1000]
    - [learner_rollouts, 3140.859867, 522327.1484, 1000]
    - [learner_rollouts, 2704.821198, 421691.8842, 787]
    - [learner_rollouts, 3173.441441, 525448.6185, 1000]
    - [learner_rollouts, 2296.360374, 358415.8144, 679]
    - [learner_rollouts, 3402.87265, 538888.6961, 1000]
    - [learner_rollouts, 1154.007809, 182227.2941, 357]
    - [learner_rollouts, 2005.917516, 312307.6614, 594]
    - [learner_rollouts, 1766.121876, 275510.6329, 529]
    - [learner_rollouts, 1279.641081, 202677.631, 394]
    - [learner_rollouts, 3151.885616, 523389.6738, 1000]
    - [learner_rollouts, 974.3865862, 154173.8964, 305]
    - [learner_rollouts, 1459.842489, 227778.1365, 440]
    - [learner_rollouts, 3128.526961, 521213.8329, 1000]
    - [learner_rollouts, 3134.784827, 522103.9374, 1000]
wasserstein:
  w1: 0.2542148592
  w2: 0.2799574342
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 21046
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.78 x the demos' distance per episode (rootx_vel 2.26, the demos' 2.39), below 0.80; largest gap thigh_joint 0.40 spreads; demos against demos 0.03"
  largest_gap: 0.4002155809
  largest_gap_state: thigh_joint
  mean_gap: 0.1480617977
  demos_against_demos_gap: 0.03188389316
  gap_limit: 2
  episode_length: 701.5333333
  demo_episode_length: 854.2
  length_ratio: 0.8212752673
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.389922755
  speed: 2.258566108
  progress_ratio: 0.7761357475
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [thigh_joint, 0.4002155809, -0.4252844236, -0.4693879384, 0.1635015769]
    - [rootx_vel, 0.2446084396, 2.258566108, 2.389922755, 0.5956471146]
    - [leg_joint_vel, 0.2020656046, -0.05421963521, -0.02706104889, 1.684594686]
    - [rooty, 0.1641063214, -0.01049430334, -0.009687211303, 0.04098279319]
    - [thigh_joint_vel, 0.1457943546, -0.1474070872, -0.1344069042, 1.646463046]
    - [rootz, 0.1173706227, 1.329454019, 1.34340452, 0.1553318067]
    - [leg_joint, 0.09870540819, -0.04695060558, -0.04939407617, 0.07530304225]
    - [rooty_vel, 0.09538370891, -0.0007360951556, -0.0006983582363, 0.7271889614]
    - [foot_joint_vel, 0.06588484707, 0.2020604868, 0.1008727531, 5.888193858]
    - [rootz_vel, 0.05017974631, -0.04338162697, -0.02040184712, 1.469979923]
    - [foot_joint, 0.04436514001, 0.1438059951, 0.1365215292, 0.5765529564]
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
wall_s: 18.37484446
evaluated_run:
  directory: hopper_bf16_s0_kept
  state: done
  completed_iterations: 75

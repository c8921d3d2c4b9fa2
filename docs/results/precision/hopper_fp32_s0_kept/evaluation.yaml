# treward evaluate --reward hopper_fp32_s0_kept/reward.yaml --policy hopper_fp32_s0_kept/policy.bin --bag runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 0.8658*foot_joint + 0.6669*rootz_vel - 65.87*foot_joint*rootz_vel + 273.3*rootz + 1.427*rootz*foot_joint + 1.099*rootz*rootz_vel - 128.5*rootz*foot_joint*rootz_vel + 188.9*rootx_vel + 313*rootz*rootx_vel + 4.724*foot_joint*rootx_vel + 7.875*rootz*foot_joint*rootx_vel + 137*rootz^2 - 179.5*thigh_joint*rootx_vel + 89.4*thigh_joint^2 - 209.2*rootz^2*thigh_joint - 324.8*rootz*thigh_joint*rootx_vel + 31.37*foot_joint^2*rootx_vel - 62.2*foot_joint*rootx_vel*rootz_vel
reward_parameters: 18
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
  policy_file: hopper_fp32_s0_kept/policy.bin
  pooled:
    episodes: 30
    return_mean: 2260.10517
    return_std: 621.7586161
    mean_x_velocity: 1.778765485
    mean_length: 806.0666667
  std_of_seed_means: 37.52794618
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2275.090247
        return_std: 663.304289
        mean_x_velocity: 1.77102824
        mean_length: 810.7
        returns: [913.9502997, 2777.03702, 2740.791275, 2808.216005, 1897.101983, 2909.966638, 2940.008777, 2263.397335, 1393.291179, 2107.141963]
        x_velocities: [1.251955357, 1.777863152, 1.741601041, 1.809042513, 1.794798098, 1.910787831, 1.940767841, 1.895234868, 1.497795599, 2.090436103]
        lengths: [406, 1000, 1000, 1000, 679, 1000, 1000, 782, 558, 682]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2208.520617
        return_std: 708.7668609
        mean_x_velocity: 1.743686646
        mean_length: 793.7
        returns: [1915.16944, 1150.569784, 2935.582384, 2898.780129, 2725.908737, 2843.519113, 897.4461489, 1956.28017, 1993.562839, 2768.387422]
        x_velocities: [1.859326855, 1.209145625, 1.936363223, 1.899577792, 1.726715517, 1.844308624, 1.486878078, 1.836053743, 1.869301242, 1.769195764]
        lengths: [670, 521, 1000, 1000, 1000, 1000, 361, 690, 695, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2296.704645
        return_std: 461.739371
        mean_x_velocity: 1.82158157
        mean_length: 813.8
        returns: [2846.109522, 1988.324229, 1908.293867, 1900.532817, 2743.630995, 1875.66055, 1668.299783, 2888.874531, 2848.692309, 2298.627844]
        x_velocities: [1.846926139, 1.825209477, 1.840562712, 1.795738298, 1.744416089, 1.8427895, 1.790649371, 1.889635484, 1.849471962, 1.790416665]
        lengths: [1000, 704, 672, 680, 1000, 660, 598, 1000, 1000, 824]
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
return_ratio: 0.78034788
learned_return_gap: 48110.81993
correlation:
  pearson: 0.9945194138
  pearson_without_learner: 0.9996743231
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 220434.4587, 615]
    - [expert_policy_rollouts, 2415.016147, 251007.6342, 694]
    - [expert_policy_rollouts, 3387.591443, 358740.9254, 1000]
    - [expert_policy_rollouts, 2084.353348, 217690.0535, 609]
    - [expert_policy_rollouts, 3296.192459, 351399.8459, 1000]
    - [expert_policy_rollouts, 2962.441948, 309573.3437, 857]
    - [expert_policy_rollouts, 2101.138328, 219488.3655, 615]
    - [expert_policy_rollouts, 3376.881325, 357725.6255, 1000]
    - [expert_policy_rollouts, 1881.148712, 198818.9761, 558]
    - [expert_policy_rollouts, 1892.253901, 199757.5476, 561]
    - [expert_policy_rollouts, 3342.698954, 354130.6568, 1000]
    - [expert_policy_rollouts, 2858.172387, 299207.1688, 827]
    - [expert_policy_rollouts, 2063.049775, 215693.9776, 603]
    - [expert_policy_rollouts, 2754.524868, 289656.4843, 803]
    - [expert_policy_rollouts, 1902.00548, 200555.1136, 563]
    - [expert_policy_rollouts, 2355.665594, 247117.8267, 690]
    - [expert_policy_rollouts, 3411.334743, 359901.6141, 1000]
    - [expert_policy_rollouts, 3313.238531, 351843.4614, 1000]
    - [expert_policy_rollouts, 3347.450402, 355691.0567, 1000]
    - [expert_policy_rollouts, 2111.066679, 220812.0963, 617]
    - [expert_policy_rollouts, 2801.170187, 294195.1422, 814]
    - [expert_policy_rollouts, 1902.301164, 200786.9666, 564]
    - [expert_policy_rollouts, 2198.966202, 230329.2186, 640]
    - [expert_policy_rollouts, 3354.748848, 357107.6401, 1000]
    - [expert_policy_rollouts, 3388.446619, 358483.4589, 1000]
    - [expert_policy_rollouts, 3355.262676, 355662.6932, 1000]
    - [expert_policy_rollouts, 2391.464557, 250245.5186, 693]
    - [expert_policy_rollouts, 2804.322816, 295136.207, 819]
    - [expert_policy_rollouts, 2843.594141, 298751.9692, 830]
    - [expert_policy_rollouts, 1939.166559, 203945.639, 573]
    - [expert_policy_rollouts, 3377.31092, 356509.3389, 1000]
    - [expert_policy_rollouts, 2817.246567, 296787.1513, 824]
    - [expert_policy_rollouts, 2829.605766, 297610.3459, 826]
    - [expert_policy_rollouts, 2195.366114, 230418.5388, 640]
    - [expert_policy_rollouts, 1964.933583, 206429.6898, 578]
    - [expert_policy_rollouts, 1925.718408, 202708.1334, 570]
    - [expert_policy_rollouts, 3336.98401, 353210.6166, 1000]
    - [expert_policy_rollouts, 1969.879389, 206742.3373, 578]
    - [expert_policy_rollouts, 3339.269664, 355656.4565, 1000]
    - [expert_policy_rollouts, 2613.449208, 270482.8489, 744]
    - [expert_policy_rollouts, 2115.782163, 220562.6425, 614]
    - [expert_policy_rollouts, 3026.759532, 320322.2088, 886]
    - [expert_policy_rollouts, 1909.161281, 201282.5956, 564]
    - [expert_policy_rollouts, 3377.520915, 356186.9915, 1000]
    - [expert_policy_rollouts, 3404.78196, 358845.0789, 1000]
    - [expert_policy_rollouts, 1950.96442, 205315.3754, 575]
    - [expert_policy_rollouts, 1898.119469, 200366.8773, 562]
    - [expert_policy_rollouts, 1970.540393, 206804.2267, 582]
    - [expert_policy_rollouts, 3020.859916, 319912.5732, 884]
    - [expert_policy_rollouts, 3381.750612, 356793.5867, 1000]
    - [non_expert_demos, 356.8176428, 34892.30162, 138]
    - [non_expert_demos, 524.5630916, 46839.31957, 175]
    - [non_expert_demos, 539.4126617, 49378.9532, 177]
    - [non_expert_demos, 16.02808935, 3681.33777, 23]
    - [non_expert_demos, 48.0373694, 10973.44715, 69]
    - [non_expert_demos, 548.4131757, 49507.90305, 178]
    - [non_expert_demos, 549.3959249, 49049.41694, 181]
    - [non_expert_demos, 624.7874542, 58133.0752, 207]
    - [non_expert_demos, 549.0829718, 50131.50733, 179]
    - [non_expert_demos, 552.783422, 50074.57871, 178]
    - [non_expert_demos, 19.10565975, 3950.56861, 24]
    - [non_expert_demos, 39.56042605, 8786.444509, 55]
    - [non_expert_demos, 557.0191899, 50232.3172, 180]
    - [non_expert_demos, 558.5926988, 50452.71141, 180]
    - [non_expert_demos, 502.0277962, 44575.23977, 167]
    - [non_expert_demos, 573.8676708, 50325.56962, 184]
    - [non_expert_demos, 349.484184, 32668.62407, 137]
    - [non_expert_demos, 358.5263713, 34847.51405, 140]
    - [non_expert_demos, 542.6291692, 49198.48727, 177]
    - [non_expert_demos, 553.5837508, 50141.36692, 178]
    - [learner_rollouts, 2966.322131, 331387.0601, 1000]
    - [learner_rollouts, 2229.584235, 248903.4476, 758]
    - [learner_rollouts, 2834.073726, 325254.7652, 1000]
    - [learner_rollouts, 2538.607905, 288464.6526, 873]
    - [learner_rollouts, 1817.282572, 208024.7776, 643]
    - [learner_rollouts, 2674.889144, 302928.9165, 902]
    - [learner_rollouts, 931.761309, 110365.6051, 416]
    - [learner_rollouts, 2884.92019, 327012.7995, 1000]
    - [learner_rollouts, 2548.576846, 287422.3027, 860]
    - [learner_rollouts, 2455.679609, 287702.4414, 929]
    - [learner_rollouts, 1919.339858, 216108.5267, 655]
    - [learner_rollouts, 2849.940067, 323580.7221, 1000]
    - [learner_rollouts, 2457.339511, 276738.5478, 826]
    - [learner_rollouts, 2875.039942, 328652.8985, 1000]
    - [learner_rollouts, 2582.496653, 294460.8155, 924]
    - [learner_rollouts, 1749.208373, 198100.786, 580]
    - [learner_rollouts, 1459.972136, 164854.5858, 515]
    - [learner_rollouts, 2860.681908, 322708.8135, 1000]
    - [learner_rollouts, 1555.453531, 177147.6311, 615]
    - [learner_rollouts, 2428.322313, 277720.1445, 869]
    - [learner_rollouts, 2245.200976, 250180.4281, 752]
    - [learner_rollouts, 2866.148709, 323196.7816, 1000]
    - [learner_rollouts, 2545.006386, 283530.0445, 841]
    - [learner_rollouts, 2643.518921, 311360.8214, 1000]
    - [learner_rollouts, 2933.669145, 328851.479, 1000]
    - [learner_rollouts, 873.0926344, 103171.2303, 351]
    - [learner_rollouts, 1368.168213, 158362.3745, 567]
    - [learner_rollouts, 2439.731972, 280352.3988, 862]
    - [learner_rollouts, 1911.251644, 216163.8607, 679]
    - [learner_rollouts, 2108.67708, 244110.1079, 767]
    - [learner_rollouts, 2081.134809, 235416.3181, 731]
    - [learner_rollouts, 859.5775492, 100587.8598, 340]
    - [learner_rollouts, 942.3350715, 111147.8375, 415]
    - [learner_rollouts, 2853.414168, 323288.2468, 1000]
    - [learner_rollouts, 2933.064637, 328566.1355, 1000]
    - [learner_rollouts, 2374.228506, 270516.804, 844]
    - [learner_rollouts, 1145.574559, 140447.204, 496]
    - [learner_rollouts, 2029.215333, 230512.8389, 714]
    - [learner_rollouts, 2898.700414, 326510.7909, 1000]
    - [learner_rollouts, 3000.457422, 336536.7137, 1000]
    - [learner_rollouts, 2615.461408, 304535.7387, 1000]
    - [learner_rollouts, 1064.028025, 125660.0748, 402]
    - [learner_rollouts, 1760.400304, 211900.7152, 742]
    - [learner_rollouts, 2896.464983, 326142.8621, 1000]
    - [learner_rollouts, 2159.409945, 244170.4556, 739]
    - [learner_rollouts, 2490.098861, 277830.2657, 847]
    - [learner_rollouts, 2782.379937, 318825.0379, 1000]
    - [learner_rollouts, 2244.929017, 250685.63, 746]
    - [learner_rollouts, 2884.591821, 324668.173, 1000]
    - [learner_rollouts, 1940.255288, 216804.2204, 659]
    - [learner_rollouts, 2782.532378, 311428.0058, 920]
    - [learner_rollouts, 2789.139106, 319226.1059, 1000]
    - [learner_rollouts, 1175.679333, 142578.462, 518]
    - [learner_rollouts, 2854.67012, 325656.2975, 1000]
    - [learner_rollouts, 2078.830761, 245429.571, 827]
    - [learner_rollouts, 2971.603645, 334942.3463, 1000]
    - [learner_rollouts, 944.063936, 109893.3174, 413]
    - [learner_rollouts, 1946.248898, 221430.2411, 693]
    - [learner_rollouts, 2263.479575, 251255.6233, 756]
    - [learner_rollouts, 2028.753868, 230406.2103, 704]
    - [learner_rollouts, 1931.38401, 215938.8501, 665]
    - [learner_rollouts, 2869.982188, 325342.5996, 1000]
    - [learner_rollouts, 2912.939035, 328090.5365, 1000]
    - [learner_rollouts, 1934.771806, 215992.206, 662]
    - [learner_rollouts, 2808.706196, 320981.0519, 1000]
    - [learner_rollouts, 2512.297294, 280711.0438, 843]
    - [learner_rollouts, 2946.412626, 330771.6459, 983]
    - [learner_rollouts, 2846.89869, 321451.9237, 1000]
    - [learner_rollouts, 2037.343983, 231596.7375, 730]
    - [learner_rollouts, 2946.732818, 332517.5002, 1000]
    - [learner_rollouts, 2883.321451, 327554.8165, 1000]
    - [learner_rollouts, 2021.756548, 229670.1467, 707]
    - [learner_rollouts, 2587.432445, 291757.8109, 892]
    - [learner_rollouts, 2037.741488, 230423.9881, 720]
    - [learner_rollouts, 3044.195622, 341362.0046, 1000]
    - [learner_rollouts, 2153.969596, 242399.7711, 756]
    - [learner_rollouts, 2783.890922, 319456.0719, 1000]
    - [learner_rollouts, 2559.154624, 302727.8297, 1000]
    - [learner_rollouts, 1668.207367, 190650.6357, 605]
    - [learner_rollouts, 886.3702118, 103820.4735, 350]
wasserstein:
  w1: 0.2869245451
  w2: 0.3138063299
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 24182
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.71 x the demos' distance per episode (rootx_vel 1.80, the demos' 2.39), below 0.80; largest gap leg_joint 1.12 spreads; demos against demos 0.03"
  largest_gap: 1.1239225
  largest_gap_state: leg_joint
  mean_gap: 0.3888728005
  demos_against_demos_gap: 0.03188389316
  gap_limit: 2
  episode_length: 806.0666667
  demo_episode_length: 854.2
  length_ratio: 0.9436509795
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.389922755
  speed: 1.803406891
  progress_ratio: 0.7120676496
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [leg_joint, 1.1239225, -0.1336001508, -0.04939407617, 0.07530304225]
    - [thigh_joint, 1.064287271, -0.2953752913, -0.4693879384, 0.1635015769]
    - [rootx_vel, 0.9860673079, 1.803406891, 2.389922755, 0.5956471146]
    - [rooty, 0.2768390328, -0.001585254602, -0.009687211303, 0.04098279319]
    - [rootz, 0.2631196999, 1.383884213, 1.34340452, 0.1553318067]
    - [leg_joint_vel, 0.1938340463, -0.03369068272, -0.02706104889, 1.684594686]
    - [rooty_vel, 0.1098437708, -0.004802197647, -0.0006983582363, 0.7271889614]
    - [foot_joint_vel, 0.1013592046, -0.07036903721, 0.1008727531, 5.888193858]
    - [thigh_joint_vel, 0.09397260248, -0.1297026099, -0.1344069042, 1.646463046]
    - [foot_joint, 0.03928445504, 0.1469675988, 0.1365215292, 0.5765529564]
    - [rootz_vel, 0.02507091537, -0.03651787317, -0.02040184712, 1.469979923]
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
wall_s: 23.82856385
evaluated_run:
  directory: hopper_fp32_s0_kept
  state: done
  completed_iterations: 75

# treward evaluate --reward hopper_fp32_s2_kept/reward.yaml --policy hopper_fp32_s2_kept/policy.bin --bag runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 3.258*foot_joint + 1.047*rootz_vel - 116.2*foot_joint*rootz_vel + 578.9*rootz + 5.728*rootz*foot_joint + 1.718*rootz*rootz_vel - 225.8*rootz*foot_joint*rootz_vel + 313.5*rootx_vel + 518.6*rootz*rootx_vel + 10.22*foot_joint*rootx_vel + 17.54*rootz*foot_joint*rootx_vel + 285.8*rootz^2 - 363.6*thigh_joint*rootx_vel + 659.2*rootz*rootx_vel^2 - 578.7*rootz^2*thigh_joint - 16.08*rooty + 74.64*leg_joint - 637.1*rootz*thigh_joint*rootx_vel - 267.9*rootz*thigh_joint + 293.7*rootx_vel*rootz_vel^2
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
  policy_file: hopper_fp32_s2_kept/policy.bin
  pooled:
    episodes: 30
    return_mean: 2902.808609
    return_std: 197.7156577
    mean_x_velocity: 2.140298022
    mean_length: 924.7666667
  std_of_seed_means: 59.21238784
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2986.41997
        return_std: 169.6951073
        mean_x_velocity: 2.141273982
        mean_length: 951
        returns: [2908.332913, 3070.92381, 3152.221746, 2875.604001, 3164.571676, 2861.045508, 2909.409386, 3159.383343, 2626.820954, 3135.886362]
        x_velocities: [2.138140421, 2.071672753, 2.152988045, 2.140071681, 2.17485959, 2.137894382, 2.146090239, 2.160153253, 2.154212246, 2.136657213]
        lengths: [927, 1000, 1000, 916, 997, 912, 925, 1000, 833, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2865.004874
        return_std: 198.9084038
        mean_x_velocity: 2.143971579
        mean_length: 911.6
        returns: [2907.790496, 2660.983941, 2878.79187, 2678.613155, 3116.992575, 2636.305208, 3124.985226, 2626.60463, 3142.306954, 2876.67469]
        x_velocities: [2.130792357, 2.138729586, 2.146991382, 2.155799807, 2.117740514, 2.180871806, 2.13516395, 2.105519401, 2.155701451, 2.172405533]
        lengths: [929, 848, 915, 849, 1000, 829, 997, 846, 996, 907]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2857.000983
        return_std: 195.9467804
        mean_x_velocity: 2.135648506
        mean_length: 911.7
        returns: [2875.775043, 3113.249855, 3169.982367, 2644.302385, 2623.929944, 2898.424692, 3041.655214, 2611.967244, 2703.269671, 2887.453417]
        x_velocities: [2.130014102, 2.11399299, 2.186672738, 2.141285551, 2.169756209, 2.130827068, 2.042397476, 2.155320459, 2.133200917, 2.153017553]
        lengths: [919, 1000, 995, 842, 828, 926, 1000, 828, 863, 916]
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
return_ratio: 1.002254486
learned_return_gap: -14294.14741
correlation:
  pearson: 0.9991839645
  pearson_without_learner: 0.9995637766
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 468805.3537, 615]
    - [expert_policy_rollouts, 2415.016147, 534399.181, 694]
    - [expert_policy_rollouts, 3387.591443, 762903.4786, 1000]
    - [expert_policy_rollouts, 2084.353348, 462904.1344, 609]
    - [expert_policy_rollouts, 3296.192459, 746876.9021, 1000]
    - [expert_policy_rollouts, 2962.441948, 658723.8517, 857]
    - [expert_policy_rollouts, 2101.138328, 466543.6455, 615]
    - [expert_policy_rollouts, 3376.881325, 760592.0415, 1000]
    - [expert_policy_rollouts, 1881.148712, 423662.3455, 558]
    - [expert_policy_rollouts, 1892.253901, 425629.4999, 561]
    - [expert_policy_rollouts, 3342.698954, 753004.4278, 1000]
    - [expert_policy_rollouts, 2858.172387, 637826.9449, 827]
    - [expert_policy_rollouts, 2063.049775, 459307.0244, 603]
    - [expert_policy_rollouts, 2754.524868, 617212.4614, 803]
    - [expert_policy_rollouts, 1902.00548, 427799.493, 563]
    - [expert_policy_rollouts, 2355.665594, 526006.5528, 690]
    - [expert_policy_rollouts, 3411.334743, 766864.9383, 1000]
    - [expert_policy_rollouts, 3313.238531, 747727.3839, 1000]
    - [expert_policy_rollouts, 3347.450402, 756877.941, 1000]
    - [expert_policy_rollouts, 2111.066679, 469520.3354, 617]
    - [expert_policy_rollouts, 2801.170187, 627479.8592, 814]
    - [expert_policy_rollouts, 1902.301164, 428090.9961, 564]
    - [expert_policy_rollouts, 2198.966202, 490642.6925, 640]
    - [expert_policy_rollouts, 3354.748848, 759949.7339, 1000]
    - [expert_policy_rollouts, 3388.446619, 762728.6436, 1000]
    - [expert_policy_rollouts, 3355.262676, 756345.8513, 1000]
    - [expert_policy_rollouts, 2391.464557, 532761.9221, 693]
    - [expert_policy_rollouts, 2804.322816, 629052.3783, 819]
    - [expert_policy_rollouts, 2843.594141, 635701.6662, 830]
    - [expert_policy_rollouts, 1939.166559, 434979.1787, 573]
    - [expert_policy_rollouts, 3377.31092, 758126.6229, 1000]
    - [expert_policy_rollouts, 2817.246567, 632272.4881, 824]
    - [expert_policy_rollouts, 2829.605766, 633868.0873, 826]
    - [expert_policy_rollouts, 2195.366114, 490990.6239, 640]
    - [expert_policy_rollouts, 1964.933583, 440086.6093, 578]
    - [expert_policy_rollouts, 1925.718408, 432276.4679, 570]
    - [expert_policy_rollouts, 3336.98401, 750721.0842, 1000]
    - [expert_policy_rollouts, 1969.879389, 440670.3246, 578]
    - [expert_policy_rollouts, 3339.269664, 756331.3085, 1000]
    - [expert_policy_rollouts, 2613.449208, 576105.8441, 744]
    - [expert_policy_rollouts, 2115.782163, 469172.5866, 614]
    - [expert_policy_rollouts, 3026.759532, 682931.7635, 886]
    - [expert_policy_rollouts, 1909.161281, 429357.2397, 564]
    - [expert_policy_rollouts, 3377.520915, 757423.1242, 1000]
    - [expert_policy_rollouts, 3404.78196, 763002.6614, 1000]
    - [expert_policy_rollouts, 1950.96442, 437707.2909, 575]
    - [expert_policy_rollouts, 1898.119469, 427325.4847, 562]
    - [expert_policy_rollouts, 1970.540393, 440292.0337, 582]
    - [expert_policy_rollouts, 3020.859916, 681879.2532, 884]
    - [expert_policy_rollouts, 3381.750612, 758639.3808, 1000]
    - [non_expert_demos, 356.8176428, 71655.19433, 138]
    - [non_expert_demos, 524.5630916, 95444.26411, 175]
    - [non_expert_demos, 539.4126617, 101232.2158, 177]
    - [non_expert_demos, 16.02808935, 7819.125506, 23]
    - [non_expert_demos, 48.0373694, 23586.58792, 69]
    - [non_expert_demos, 548.4131757, 101077.7036, 178]
    - [non_expert_demos, 549.3959249, 99785.50845, 181]
    - [non_expert_demos, 624.7874542, 120003.1256, 207]
    - [non_expert_demos, 549.0829718, 102630.0587, 179]
    - [non_expert_demos, 552.783422, 102533.0008, 178]
    - [non_expert_demos, 19.10565975, 8311.849002, 24]
    - [non_expert_demos, 39.56042605, 18731.73188, 55]
    - [non_expert_demos, 557.0191899, 102226.6565, 180]
    - [non_expert_demos, 558.5926988, 103179.6831, 180]
    - [non_expert_demos, 502.0277962, 90371.71766, 167]
    - [non_expert_demos, 573.8676708, 102142.9393, 184]
    - [non_expert_demos, 349.484184, 66150.82667, 137]
    - [non_expert_demos, 358.5263713, 71143.8685, 140]
    - [non_expert_demos, 542.6291692, 100443.7644, 177]
    - [non_expert_demos, 553.5837508, 102554.5315, 178]
    - [learner_rollouts, 3123.020657, 717636.4634, 1000]
    - [learner_rollouts, 3049.980992, 709328.7314, 1000]
    - [learner_rollouts, 2617.891084, 600048.629, 842]
    - [learner_rollouts, 2591.99433, 589571.1864, 823]
    - [learner_rollouts, 2819.69444, 640316.0434, 900]
    - [learner_rollouts, 3096.230528, 712868.1999, 1000]
    - [learner_rollouts, 2927.22527, 673668.6553, 945]
    - [learner_rollouts, 2830.26241, 638960.3223, 896]
    - [learner_rollouts, 2893.835234, 663722.2919, 922]
    - [learner_rollouts, 3169.685465, 723291.1011, 1000]
    - [learner_rollouts, 2865.334736, 652160.7435, 909]
    - [learner_rollouts, 2849.034889, 652965.8189, 916]
    - [learner_rollouts, 3115.792153, 718632.5298, 1000]
    - [learner_rollouts, 2864.146418, 653936.1633, 913]
    - [learner_rollouts, 2655.837685, 611217.4149, 854]
    - [learner_rollouts, 3081.740141, 713101.3388, 1000]
    - [learner_rollouts, 3118.343687, 706871.9069, 985]
    - [learner_rollouts, 3124.523243, 719897.0163, 1000]
    - [learner_rollouts, 3091.211696, 712893.7991, 1000]
    - [learner_rollouts, 3102.857968, 717817.1059, 1000]
    - [learner_rollouts, 2912.770643, 665109.1375, 924]
    - [learner_rollouts, 3141.546956, 709725.2089, 979]
    - [learner_rollouts, 2594.856602, 589391.2348, 823]
    - [learner_rollouts, 3065.72867, 711313.6893, 1000]
    - [learner_rollouts, 2840.371327, 649157.2094, 906]
    - [learner_rollouts, 3088.406668, 701223.5932, 975]
    - [learner_rollouts, 2880.109897, 660439.9137, 920]
    - [learner_rollouts, 3144.653175, 718139.3598, 999]
    - [learner_rollouts, 2871.956095, 655260.9068, 911]
    - [learner_rollouts, 2975.809044, 680386.5334, 949]
    - [learner_rollouts, 3056.645688, 712650.0193, 1000]
    - [learner_rollouts, 2879.559772, 654252.3389, 917]
    - [learner_rollouts, 2880.341252, 659424.5393, 920]
    - [learner_rollouts, 3147.033973, 719908.7008, 1000]
    - [learner_rollouts, 3035.655834, 685777.1907, 959]
    - [learner_rollouts, 3039.823682, 708442.6074, 1000]
    - [learner_rollouts, 2894.244749, 657888.3576, 913]
    - [learner_rollouts, 2701.345112, 618984.2182, 862]
    - [learner_rollouts, 2668.875447, 608132.3686, 846]
    - [learner_rollouts, 2874.42718, 655062.3504, 910]
    - [learner_rollouts, 2856.296478, 652934.7361, 912]
    - [learner_rollouts, 2802.014241, 633017.2664, 897]
    - [learner_rollouts, 2647.381639, 600911.7268, 835]
    - [learner_rollouts, 2859.416419, 646104.9518, 900]
    - [learner_rollouts, 3186.065242, 723712.2008, 999]
    - [learner_rollouts, 2626.960041, 600316.1355, 839]
    - [learner_rollouts, 3099.346293, 717151.7463, 1000]
    - [learner_rollouts, 3133.135164, 710540.3057, 986]
    - [learner_rollouts, 3185.682582, 721406.9169, 996]
    - [learner_rollouts, 3162.341928, 725668.0654, 1000]
    - [learner_rollouts, 2883.813657, 659812.2506, 919]
    - [learner_rollouts, 2660.942717, 610503.9246, 853]
    - [learner_rollouts, 3161.923057, 718329.6837, 1000]
    - [learner_rollouts, 2871.907913, 657688.3126, 917]
    - [learner_rollouts, 2344.904606, 534282.173, 752]
    - [learner_rollouts, 3043.930962, 708675.1315, 1000]
    - [learner_rollouts, 3136.71379, 719948.4031, 1000]
    - [learner_rollouts, 3124.984118, 716608.969, 1000]
    - [learner_rollouts, 3052.845297, 693866.061, 968]
    - [learner_rollouts, 3085.241714, 716993.64, 1000]
    - [learner_rollouts, 3118.93212, 711711.9912, 986]
    - [learner_rollouts, 3133.643587, 715571.3126, 996]
    - [learner_rollouts, 2995.640777, 675997.4936, 946]
    - [learner_rollouts, 3159.880268, 720792.8321, 1000]
    - [learner_rollouts, 2898.520638, 662654.2094, 926]
    - [learner_rollouts, 3090.022217, 701853.1912, 978]
    - [learner_rollouts, 3142.486685, 718556.0173, 1000]
    - [learner_rollouts, 3049.030553, 709774.0947, 1000]
    - [learner_rollouts, 2871.75706, 655515.2127, 913]
    - [learner_rollouts, 2922.641062, 665589.4636, 930]
    - [learner_rollouts, 3104.295031, 702001.1736, 982]
    - [learner_rollouts, 2913.637597, 669793.9725, 933]
    - [learner_rollouts, 2888.603532, 658487.0338, 916]
    - [learner_rollouts, 2672.873436, 609572.7738, 847]
    - [learner_rollouts, 2652.413166, 608684.0625, 850]
    - [learner_rollouts, 2875.634149, 656350.7538, 913]
    - [learner_rollouts, 2627.72607, 603358.731, 847]
    - [learner_rollouts, 3053.819326, 711986.1322, 1000]
    - [learner_rollouts, 2678.68846, 614334.2874, 865]
    - [learner_rollouts, 3085.651227, 714486.1147, 1000]
wasserstein:
  w1: 0.2653834925
  w2: 0.287089914
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 27743
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does
  summary: does what the demos do (its base covers 0.97 x the demos' distance per episode (rootx_vel 2.14, the demos' 2.39); episodes 925 steps, the demos' 854; largest gap rooty 0.52 spreads)
  largest_gap: 0.5230774279
  largest_gap_state: rooty
  mean_gap: 0.2147285823
  demos_against_demos_gap: 0.03188389316
  gap_limit: 2
  episode_length: 924.7666667
  demo_episode_length: 854.2
  length_ratio: 1.08261141
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.389922755
  speed: 2.137881839
  progress_ratio: 0.9684393636
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rooty, 0.5230774279, 0.008250635865, -0.009687211303, 0.04098279319]
    - [rootx_vel, 0.4301900268, 2.137881839, 2.389922755, 0.5956471146]
    - [leg_joint_vel, 0.3057648606, -0.002397280916, -0.02706104889, 1.684594686]
    - [thigh_joint, 0.2573520387, -0.4578735588, -0.4693879384, 0.1635015769]
    - [leg_joint, 0.2352076498, -0.03354333817, -0.04939407617, 0.07530304225]
    - [thigh_joint_vel, 0.2186121029, -0.1827603701, -0.1344069042, 1.646463046]
    - [rooty_vel, 0.1243099231, -0.01130210448, -0.0006983582363, 0.7271889614]
    - [foot_joint_vel, 0.09197192337, 0.1296970847, 0.1008727531, 5.888193858]
    - [rootz, 0.08796658817, 1.32982438, 1.34340452, 0.1553318067]
    - [foot_joint, 0.05410135661, 0.1325186806, 0.1365215292, 0.5765529564]
    - [rootz_vel, 0.0334605073, -0.06136481511, -0.02040184712, 1.469979923]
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
wall_s: 16.55110874
evaluated_run:
  directory: hopper_fp32_s2_kept
  state: done
  completed_iterations: 75

# treward evaluate --reward hopper_bf16_s4/reward.yaml --policy hopper_bf16_s4/policy.bin --bag runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 2.984*foot_joint + 0.7235*rootz_vel - 99.57*foot_joint*rootz_vel + 452*rootz + 5.289*rootz*foot_joint + 1.215*rootz*rootz_vel - 190.1*rootz*foot_joint*rootz_vel + 300.7*rootx_vel + 493.3*rootz*rootx_vel + 9.627*foot_joint*rootx_vel + 16.6*rootz*foot_joint*rootx_vel + 220.1*rootz^2 + 448.4*rootz^2*rootx_vel - 276.3*thigh_joint*rootx_vel + 136.5*thigh_joint^2 - 236.3*rootz*thigh_joint - 98.97*thigh_joint - 88.56*thigh_joint^3 + 72.08*foot_joint^2*rootx_vel + 298.3*thigh_joint*leg_joint*rootx_vel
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
  policy_file: hopper_bf16_s4/policy.bin
  pooled:
    episodes: 30
    return_mean: 2714.805569
    return_std: 273.7612619
    mean_x_velocity: 1.797456233
    mean_length: 970.2333333
  std_of_seed_means: 31.60909787
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2758.009986
        return_std: 140.7793841
        mean_x_velocity: 1.80687726
        mean_length: 983
        returns: [2787.715885, 2850.810014, 2767.3109, 2751.281253, 2836.601193, 2765.240466, 2862.453116, 2801.783625, 2807.609476, 2349.293929]
        x_velocities: [1.788481047, 1.851554177, 1.768066307, 1.75201746, 1.837308597, 1.766039493, 1.863218556, 1.802546211, 1.80833555, 1.831205206]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 830]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2683.266743
        return_std: 328.4645984
        mean_x_velocity: 1.785720149
        mean_length: 962.6
        returns: [2828.385641, 2770.347493, 2787.058692, 1702.353013, 2826.490738, 2748.299984, 2760.023238, 2772.63696, 2850.679058, 2786.392609]
        x_velocities: [1.829124302, 1.771103047, 1.787779763, 1.720185862, 1.827229401, 1.749054413, 1.760783002, 1.773361721, 1.851456344, 1.787123635]
        lengths: [1000, 1000, 1000, 626, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2703.139978
        return_std: 306.806866
        mean_x_velocity: 1.799771289
        mean_length: 965.1
        returns: [2765.387666, 2776.295433, 2809.330565, 2856.905996, 2827.678431, 2744.383096, 2787.088808, 2841.553246, 1788.51049, 2834.26605]
        x_velocities: [1.766148343, 1.777059677, 1.810093114, 1.857652963, 1.82840752, 1.745144175, 1.787829436, 1.842308452, 1.748073143, 1.834996065]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 651, 1000]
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
return_ratio: 0.9373425621
learned_return_gap: 5353.924403
correlation:
  pearson: 0.9968162572
  pearson_without_learner: 0.9997104806
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 388000.6318, 615]
    - [expert_policy_rollouts, 2415.016147, 440892.5526, 694]
    - [expert_policy_rollouts, 3387.591443, 630174.6554, 1000]
    - [expert_policy_rollouts, 2084.353348, 383178.9829, 609]
    - [expert_policy_rollouts, 3296.192459, 617285.4695, 1000]
    - [expert_policy_rollouts, 2962.441948, 544662.1148, 857]
    - [expert_policy_rollouts, 2101.138328, 386343.1965, 615]
    - [expert_policy_rollouts, 3376.881325, 628322.3644, 1000]
    - [expert_policy_rollouts, 1881.148712, 349815.6626, 558]
    - [expert_policy_rollouts, 1892.253901, 351540.2009, 561]
    - [expert_policy_rollouts, 3342.698954, 622044.0323, 1000]
    - [expert_policy_rollouts, 2858.172387, 526153.4463, 827]
    - [expert_policy_rollouts, 2063.049775, 379581.4597, 603]
    - [expert_policy_rollouts, 2754.524868, 509463.6279, 803]
    - [expert_policy_rollouts, 1902.00548, 352588.152, 563]
    - [expert_policy_rollouts, 2355.665594, 434797.0038, 690]
    - [expert_policy_rollouts, 3411.334743, 632773.0322, 1000]
    - [expert_policy_rollouts, 3313.238531, 618062.4834, 1000]
    - [expert_policy_rollouts, 3347.450402, 624917.1685, 1000]
    - [expert_policy_rollouts, 2111.066679, 388600.7191, 617]
    - [expert_policy_rollouts, 2801.170187, 517198.3958, 814]
    - [expert_policy_rollouts, 1902.301164, 353070.7243, 564]
    - [expert_policy_rollouts, 2198.966202, 404859.8031, 640]
    - [expert_policy_rollouts, 3354.748848, 627410.0031, 1000]
    - [expert_policy_rollouts, 3388.446619, 629758.8323, 1000]
    - [expert_policy_rollouts, 3355.262676, 624772.4159, 1000]
    - [expert_policy_rollouts, 2391.464557, 439863.7194, 693]
    - [expert_policy_rollouts, 2804.322816, 518863.1029, 819]
    - [expert_policy_rollouts, 2843.594141, 525387.6034, 830]
    - [expert_policy_rollouts, 1939.166559, 358553.529, 573]
    - [expert_policy_rollouts, 3377.31092, 626256.4984, 1000]
    - [expert_policy_rollouts, 2817.246567, 521819.2514, 824]
    - [expert_policy_rollouts, 2829.605766, 523271.0539, 826]
    - [expert_policy_rollouts, 2195.366114, 405043.5031, 640]
    - [expert_policy_rollouts, 1964.933583, 363028.7694, 578]
    - [expert_policy_rollouts, 1925.718408, 356360.1672, 570]
    - [expert_policy_rollouts, 3336.98401, 620364.1314, 1000]
    - [expert_policy_rollouts, 1969.879389, 363667.385, 578]
    - [expert_policy_rollouts, 3339.269664, 624783.9732, 1000]
    - [expert_policy_rollouts, 2613.449208, 475668.8408, 744]
    - [expert_policy_rollouts, 2115.782163, 388259.6167, 614]
    - [expert_policy_rollouts, 3026.759532, 563084.4104, 886]
    - [expert_policy_rollouts, 1909.161281, 353843.6582, 564]
    - [expert_policy_rollouts, 3377.520915, 625689.2338, 1000]
    - [expert_policy_rollouts, 3404.78196, 630426.3779, 1000]
    - [expert_policy_rollouts, 1950.96442, 361097.8952, 575]
    - [expert_policy_rollouts, 1898.119469, 352315.7569, 562]
    - [expert_policy_rollouts, 1970.540393, 363756.4467, 582]
    - [expert_policy_rollouts, 3020.859916, 562567.5081, 884]
    - [expert_policy_rollouts, 3381.750612, 626774.8502, 1000]
    - [non_expert_demos, 356.8176428, 62014.37304, 138]
    - [non_expert_demos, 524.5630916, 83125.06931, 175]
    - [non_expert_demos, 539.4126617, 87305.91468, 177]
    - [non_expert_demos, 16.02808935, 5980.50425, 23]
    - [non_expert_demos, 48.0373694, 17807.92848, 69]
    - [non_expert_demos, 548.4131757, 87617.89109, 178]
    - [non_expert_demos, 549.3959249, 87038.323, 181]
    - [non_expert_demos, 624.7874542, 102790.0098, 207]
    - [non_expert_demos, 549.0829718, 88537.45105, 179]
    - [non_expert_demos, 552.783422, 88554.1612, 178]
    - [non_expert_demos, 19.10565975, 6448.286104, 24]
    - [non_expert_demos, 39.56042605, 14279.32742, 55]
    - [non_expert_demos, 557.0191899, 88723.61374, 180]
    - [non_expert_demos, 558.5926988, 89300.89302, 180]
    - [non_expert_demos, 502.0277962, 79082.76375, 167]
    - [non_expert_demos, 573.8676708, 89211.56986, 184]
    - [non_expert_demos, 349.484184, 58023.20018, 137]
    - [non_expert_demos, 358.5263713, 61959.69403, 140]
    - [non_expert_demos, 542.6291692, 86954.27053, 177]
    - [non_expert_demos, 553.5837508, 88647.35011, 178]
    - [learner_rollouts, 2770.730618, 542941.3724, 1000]
    - [learner_rollouts, 2825.805767, 555447.9096, 1000]
    - [learner_rollouts, 2814.673007, 549454.5504, 1000]
    - [learner_rollouts, 2824.946794, 552240.5419, 1000]
    - [learner_rollouts, 1795.410496, 351011.3533, 653]
    - [learner_rollouts, 2755.764423, 540520.712, 1000]
    - [learner_rollouts, 2777.1473, 543263.6864, 1000]
    - [learner_rollouts, 2768.309619, 541683.7629, 1000]
    - [learner_rollouts, 2837.046587, 555628.3726, 1000]
    - [learner_rollouts, 2744.440961, 535110.23, 1000]
    - [learner_rollouts, 2755.630986, 542084.6626, 1000]
    - [learner_rollouts, 2685.987397, 528599.5977, 1000]
    - [learner_rollouts, 2817.676402, 550574.8177, 1000]
    - [learner_rollouts, 2827.682438, 551423.3426, 1000]
    - [learner_rollouts, 2778.950044, 543976.037, 1000]
    - [learner_rollouts, 2793.604491, 543330.1689, 1000]
    - [learner_rollouts, 2833.26182, 553045.0005, 1000]
    - [learner_rollouts, 2848.99459, 553836.0804, 1000]
    - [learner_rollouts, 2777.016062, 542398.9913, 1000]
    - [learner_rollouts, 2850.782612, 561019.8526, 1000]
    - [learner_rollouts, 2841.834671, 553689.2832, 1000]
    - [learner_rollouts, 2777.710691, 542623.2707, 1000]
    - [learner_rollouts, 2828.683771, 552997.0719, 1000]
    - [learner_rollouts, 2783.632793, 545131.0093, 1000]
    - [learner_rollouts, 2793.575893, 545229.2772, 1000]
    - [learner_rollouts, 2778.764531, 546295.3481, 1000]
    - [learner_rollouts, 2815.425379, 552694.1176, 1000]
    - [learner_rollouts, 2775.935107, 541913.0368, 1000]
    - [learner_rollouts, 2783.394155, 547194.3101, 1000]
    - [learner_rollouts, 1946.795955, 381414.9848, 708]
    - [learner_rollouts, 2820.011363, 550390.5893, 1000]
    - [learner_rollouts, 2754.235056, 540095.2046, 1000]
    - [learner_rollouts, 2804.906754, 549948.2733, 1000]
    - [learner_rollouts, 2811.217344, 552096.4392, 1000]
    - [learner_rollouts, 2743.058815, 539219.5813, 1000]
    - [learner_rollouts, 2767.599582, 543841.687, 1000]
    - [learner_rollouts, 2738.633052, 540870.8423, 1000]
    - [learner_rollouts, 2759.792072, 538972.4626, 1000]
    - [learner_rollouts, 2879.350061, 561894.674, 1000]
    - [learner_rollouts, 2537.132917, 494732.7876, 895]
    - [learner_rollouts, 2704.03546, 534358.6255, 1000]
    - [learner_rollouts, 1442.070573, 282389.4257, 536]
    - [learner_rollouts, 1769.602133, 345650.1361, 635]
    - [learner_rollouts, 2758.702957, 542848.7544, 1000]
    - [learner_rollouts, 2816.111508, 547656.9649, 1000]
    - [learner_rollouts, 2866.829374, 559629.6118, 1000]
    - [learner_rollouts, 2799.532573, 548123.9012, 1000]
    - [learner_rollouts, 2846.090713, 552895.6934, 1000]
    - [learner_rollouts, 2795.792902, 545212.9402, 1000]
    - [learner_rollouts, 2800.688739, 547692.6919, 1000]
    - [learner_rollouts, 2874.270581, 559958.6637, 1000]
    - [learner_rollouts, 2257.832173, 441848.5746, 808]
    - [learner_rollouts, 2780.604789, 546955.8318, 1000]
    - [learner_rollouts, 2863.40306, 560706.1486, 1000]
    - [learner_rollouts, 2892.888777, 565256.5157, 1000]
    - [learner_rollouts, 2769.430528, 543781.9797, 1000]
    - [learner_rollouts, 2847.273775, 557282.5263, 1000]
    - [learner_rollouts, 2867.143775, 560130.1441, 1000]
    - [learner_rollouts, 2521.432612, 490109.0743, 888]
    - [learner_rollouts, 2696.003057, 532504.1027, 1000]
    - [learner_rollouts, 2771.893293, 543209.4335, 1000]
    - [learner_rollouts, 2781.993846, 543736.0046, 1000]
    - [learner_rollouts, 2784.530683, 545427.4048, 1000]
    - [learner_rollouts, 2771.924196, 541196.8645, 1000]
    - [learner_rollouts, 2784.135928, 546133.0563, 1000]
    - [learner_rollouts, 2823.141771, 552859.1748, 1000]
    - [learner_rollouts, 2841.714173, 553733.982, 1000]
    - [learner_rollouts, 2824.588891, 553845.3238, 1000]
    - [learner_rollouts, 2909.204375, 566627.3115, 1000]
    - [learner_rollouts, 2815.557256, 550861.8725, 1000]
    - [learner_rollouts, 2810.013044, 548557.0011, 1000]
    - [learner_rollouts, 2837.92262, 556941.0532, 1000]
    - [learner_rollouts, 2750.402865, 542276.8076, 1000]
    - [learner_rollouts, 2821.457672, 552624.0832, 1000]
    - [learner_rollouts, 2812.253991, 550375.0964, 1000]
    - [learner_rollouts, 2816.355285, 552477.5793, 1000]
    - [learner_rollouts, 2779.21681, 545198.54, 1000]
    - [learner_rollouts, 2800.840443, 549330.2425, 1000]
    - [learner_rollouts, 2732.190299, 538062.5253, 1000]
    - [learner_rollouts, 2764.832954, 540285.0918, 1000]
wasserstein:
  w1: 0.3463978738
  w2: 0.3677119056
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 29107
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does
  summary: "does what the demos do (its base covers 0.85 x the demos' distance per episode (rootx_vel 1.80, the demos' 2.39); episodes 970 steps, the demos' 854; largest gap leg_joint 2.46 spreads, beyond 2.00: it moves otherwise than the demos; next thigh_joint 1.54, rootx_vel 0.99)"
  largest_gap: 2.462096483
  largest_gap_state: leg_joint
  mean_gap: 0.614392596
  demos_against_demos_gap: 0.03188389316
  gap_limit: 2
  episode_length: 970.2333333
  demo_episode_length: 854.2
  length_ratio: 1.135838601
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.389922755
  speed: 1.797875908
  progress_ratio: 0.8544614475
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [leg_joint, 2.462096483, -0.2346598682, -0.04939407617, 0.07530304225]
    - [thigh_joint, 1.540988035, -0.2174339646, -0.4693879384, 0.1635015769]
    - [rootx_vel, 0.9939557042, 1.797875908, 2.389922755, 0.5956471146]
    - [rooty, 0.5896143089, -0.03282355747, -0.009687211303, 0.04098279319]
    - [leg_joint_vel, 0.3267179133, -0.04787415838, -0.02706104889, 1.684594686]
    - [rootz, 0.2710794276, 1.385429276, 1.34340452, 0.1553318067]
    - [thigh_joint_vel, 0.2130147917, -0.03509532567, -0.1344069042, 1.646463046]
    - [rooty_vel, 0.1624545966, -0.001834828335, -0.0006983582363, 0.7271889614]
    - [foot_joint_vel, 0.102070305, 0.03949091531, 0.1008727531, 5.888193858]
    - [foot_joint, 0.05979640461, 0.1245193395, 0.1365215292, 0.5765529564]
    - [rootz_vel, 0.03653058613, 0.02678029622, -0.02040184712, 1.469979923]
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
wall_s: 10.91576412
evaluated_run:
  directory: hopper_bf16_s4
  state: done
  completed_iterations: 75

# treward evaluate --reward hopper_fp32_s3/reward.yaml --policy hopper_fp32_s3/policy.bin --bag runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 3.326*foot_joint + 1.341*rootz_vel - 120.8*foot_joint*rootz_vel + 634*rootz + 5.732*rootz*foot_joint + 2.216*rootz*rootz_vel - 237.1*rootz*foot_joint*rootz_vel + 310.1*rootx_vel + 514.6*rootz*rootx_vel + 9.578*foot_joint*rootx_vel + 16.35*rootz*foot_joint*rootx_vel + 314.7*rootz^2 - 417.5*rootz*thigh_joint - 342.7*thigh_joint*rootx_vel + 416.8*rootz^2*rootx_vel + 484.9*rootz*rootx_vel^2 + 111.5*rootx_vel*leg_joint_vel^2 + 62.19*rooty^2 - 243.8*rooty^2*thigh_joint - 483.9*rootz*thigh_joint*rootx_vel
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
  policy_file: hopper_fp32_s3/policy.bin
  pooled:
    episodes: 30
    return_mean: 2548.286959
    return_std: 12.05971102
    mean_x_velocity: 1.549180854
    mean_length: 1000
  std_of_seed_means: 4.724039464
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2542.718412
        return_std: 11.14086806
        mean_x_velocity: 1.543618482
        mean_length: 1000
        returns: [2542.161617, 2554.810995, 2534.109325, 2524.484878, 2530.667884, 2547.97138, 2563.986409, 2541.513553, 2538.289312, 2549.188767]
        x_velocities: [1.543079066, 1.555726512, 1.535009753, 1.525376641, 1.531565229, 1.548855977, 1.564888264, 1.542412676, 1.539171697, 1.550099009]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2554.267838
        return_std: 10.71464512
        mean_x_velocity: 1.555151801
        mean_length: 1000
        returns: [2553.320454, 2559.108153, 2552.500054, 2556.0393, 2567.995334, 2566.08117, 2540.160287, 2542.454044, 2567.420823, 2537.598759]
        x_velocities: [1.554201179, 1.560002912, 1.553355613, 1.556943422, 1.568876746, 1.566974034, 1.541027103, 1.543349361, 1.568302555, 1.538485088]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2547.874626
        return_std: 11.42093174
        mean_x_velocity: 1.548772278
        mean_length: 1000
        returns: [2545.636021, 2570.613589, 2543.146506, 2558.505785, 2532.047388, 2549.361174, 2549.463631, 2537.367761, 2558.05705, 2534.547353]
        x_velocities: [1.546552701, 1.571513045, 1.544041083, 1.55938299, 1.532945735, 1.550269153, 1.550352977, 1.538250603, 1.558964825, 1.535449666]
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
return_ratio: 0.8798485807
learned_return_gap: 9041.104157
correlation:
  pearson: 0.9860072448
  pearson_without_learner: 0.9996167308
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 495826.6792, 615]
    - [expert_policy_rollouts, 2415.016147, 563801.9441, 694]
    - [expert_policy_rollouts, 3387.591443, 809329.7556, 1000]
    - [expert_policy_rollouts, 2084.353348, 489630.8908, 609]
    - [expert_policy_rollouts, 3296.192459, 793395.5745, 1000]
    - [expert_policy_rollouts, 2962.441948, 696190.3223, 857]
    - [expert_policy_rollouts, 2101.138328, 493808.8454, 615]
    - [expert_policy_rollouts, 3376.881325, 807112.4433, 1000]
    - [expert_policy_rollouts, 1881.148712, 448466.972, 558]
    - [expert_policy_rollouts, 1892.253901, 450398.8395, 561]
    - [expert_policy_rollouts, 3342.698954, 798255.0746, 1000]
    - [expert_policy_rollouts, 2858.172387, 673158.5199, 827]
    - [expert_policy_rollouts, 2063.049775, 484995.0281, 603]
    - [expert_policy_rollouts, 2754.524868, 652353.0375, 803]
    - [expert_policy_rollouts, 1902.00548, 451805.4121, 563]
    - [expert_policy_rollouts, 2355.665594, 555724.5817, 690]
    - [expert_policy_rollouts, 3411.334743, 810965.0271, 1000]
    - [expert_policy_rollouts, 3313.238531, 794260.5887, 1000]
    - [expert_policy_rollouts, 3347.450402, 802461.1586, 1000]
    - [expert_policy_rollouts, 2111.066679, 496822.8614, 617]
    - [expert_policy_rollouts, 2801.170187, 662424.1698, 814]
    - [expert_policy_rollouts, 1902.301164, 452282.427, 564]
    - [expert_policy_rollouts, 2198.966202, 518188.1223, 640]
    - [expert_policy_rollouts, 3354.748848, 805111.4693, 1000]
    - [expert_policy_rollouts, 3388.446619, 808389.27, 1000]
    - [expert_policy_rollouts, 3355.262676, 801334.2035, 1000]
    - [expert_policy_rollouts, 2391.464557, 562199.884, 693]
    - [expert_policy_rollouts, 2804.322816, 664867.7003, 819]
    - [expert_policy_rollouts, 2843.594141, 673327.7012, 830]
    - [expert_policy_rollouts, 1939.166559, 459311.1292, 573]
    - [expert_policy_rollouts, 3377.31092, 803525.7509, 1000]
    - [expert_policy_rollouts, 2817.246567, 668713.3701, 824]
    - [expert_policy_rollouts, 2829.605766, 670433.5773, 826]
    - [expert_policy_rollouts, 2195.366114, 518504.6406, 640]
    - [expert_policy_rollouts, 1964.933583, 464911.9729, 578]
    - [expert_policy_rollouts, 1925.718408, 456644.0808, 570]
    - [expert_policy_rollouts, 3336.98401, 795752.374, 1000]
    - [expert_policy_rollouts, 1969.879389, 465540.6089, 578]
    - [expert_policy_rollouts, 3339.269664, 801792.1182, 1000]
    - [expert_policy_rollouts, 2613.449208, 607514.3805, 744]
    - [expert_policy_rollouts, 2115.782163, 496338.8008, 614]
    - [expert_policy_rollouts, 3026.759532, 721791.8055, 886]
    - [expert_policy_rollouts, 1909.161281, 453599.9435, 564]
    - [expert_policy_rollouts, 3377.520915, 802734.6944, 1000]
    - [expert_policy_rollouts, 3404.78196, 808974.6205, 1000]
    - [expert_policy_rollouts, 1950.96442, 462513.9048, 575]
    - [expert_policy_rollouts, 1898.119469, 451379.3779, 562]
    - [expert_policy_rollouts, 1970.540393, 465721.7185, 582]
    - [expert_policy_rollouts, 3020.859916, 721152.0751, 884]
    - [expert_policy_rollouts, 3381.750612, 804297.3411, 1000]
    - [non_expert_demos, 356.8176428, 78259.16321, 138]
    - [non_expert_demos, 524.5630916, 104950.8988, 175]
    - [non_expert_demos, 539.4126617, 110117.2146, 177]
    - [non_expert_demos, 16.02808935, 8836.716326, 23]
    - [non_expert_demos, 48.0373694, 26346.64294, 69]
    - [non_expert_demos, 548.4131757, 110302.1716, 178]
    - [non_expert_demos, 549.3959249, 109586.1914, 181]
    - [non_expert_demos, 624.7874542, 130746.8039, 207]
    - [non_expert_demos, 549.0829718, 111799.0233, 179]
    - [non_expert_demos, 552.783422, 111638.3625, 178]
    - [non_expert_demos, 19.10565975, 9405.57035, 24]
    - [non_expert_demos, 39.56042605, 21145.08139, 55]
    - [non_expert_demos, 557.0191899, 112020.983, 180]
    - [non_expert_demos, 558.5926988, 112429.8623, 180]
    - [non_expert_demos, 502.0277962, 99732.50928, 167]
    - [non_expert_demos, 573.8676708, 112897.3833, 184]
    - [non_expert_demos, 349.484184, 74731.45204, 137]
    - [non_expert_demos, 358.5263713, 78424.14966, 140]
    - [non_expert_demos, 542.6291692, 109822.4023, 177]
    - [non_expert_demos, 553.5837508, 111765.2399, 178]
    - [learner_rollouts, 2541.544625, 676775.329, 1000]
    - [learner_rollouts, 2525.140424, 674383.308, 1000]
    - [learner_rollouts, 2547.923751, 676815.5899, 1000]
    - [learner_rollouts, 2544.882612, 677259.2388, 1000]
    - [learner_rollouts, 2530.184806, 675251.0819, 1000]
    - [learner_rollouts, 2542.17336, 676769.3671, 1000]
    - [learner_rollouts, 2520.916971, 673926.6455, 1000]
    - [learner_rollouts, 2464.695789, 655435.0934, 1000]
    - [learner_rollouts, 2531.5625, 675672.1299, 1000]
    - [learner_rollouts, 2529.43281, 674980.453, 1000]
    - [learner_rollouts, 2546.330638, 678348.9262, 1000]
    - [learner_rollouts, 2548.677793, 678657.2114, 1000]
    - [learner_rollouts, 2559.222959, 680322.6136, 1000]
    - [learner_rollouts, 2525.779897, 673629.2025, 1000]
    - [learner_rollouts, 2558.227472, 680058.125, 1000]
    - [learner_rollouts, 2541.873179, 677044.7918, 1000]
    - [learner_rollouts, 2526.405547, 674340.4124, 1000]
    - [learner_rollouts, 2543.91239, 676654.2924, 1000]
    - [learner_rollouts, 2547.764997, 676962.1813, 1000]
    - [learner_rollouts, 2543.680522, 676776.8017, 1000]
    - [learner_rollouts, 2554.549576, 678935.272, 1000]
    - [learner_rollouts, 2561.051131, 678399.7031, 1000]
    - [learner_rollouts, 2562.097968, 679489.8085, 1000]
    - [learner_rollouts, 2545.634668, 677307.3474, 1000]
    - [learner_rollouts, 2538.281763, 676635.0809, 1000]
    - [learner_rollouts, 2533.408379, 674858.3396, 1000]
    - [learner_rollouts, 2545.251764, 677376.9255, 1000]
    - [learner_rollouts, 2552.835864, 679552.7796, 1000]
    - [learner_rollouts, 2529.38589, 676512.931, 1000]
    - [learner_rollouts, 2576.469901, 682354.2236, 1000]
    - [learner_rollouts, 2542.573043, 677503.0565, 1000]
    - [learner_rollouts, 2550.242008, 677387.993, 1000]
    - [learner_rollouts, 2551.220295, 677880.8457, 1000]
    - [learner_rollouts, 2559.114123, 679399.6772, 1000]
    - [learner_rollouts, 2548.914863, 677661.0023, 1000]
    - [learner_rollouts, 2539.086771, 675942.368, 1000]
    - [learner_rollouts, 2541.743293, 677790.0157, 1000]
    - [learner_rollouts, 2542.695534, 679343.7892, 1000]
    - [learner_rollouts, 2556.264105, 681773.9556, 1000]
    - [learner_rollouts, 2565.140128, 679813.2728, 1000]
    - [learner_rollouts, 2536.206204, 675382.288, 1000]
    - [learner_rollouts, 2516.794363, 673405.1838, 1000]
    - [learner_rollouts, 2540.761107, 677257.5376, 1000]
    - [learner_rollouts, 2559.424218, 679698.6236, 1000]
    - [learner_rollouts, 2542.60605, 677775.218, 1000]
    - [learner_rollouts, 2540.941916, 676333.2538, 1000]
    - [learner_rollouts, 2576.060368, 681455.2216, 1000]
    - [learner_rollouts, 2539.063962, 677670.0202, 1000]
    - [learner_rollouts, 2575.071562, 683452.7988, 1000]
    - [learner_rollouts, 2555.651997, 678867.1706, 1000]
    - [learner_rollouts, 2527.48899, 675301.6543, 1000]
    - [learner_rollouts, 2542.612121, 677642.8467, 1000]
    - [learner_rollouts, 2540.596217, 676541.6095, 1000]
    - [learner_rollouts, 2541.828892, 678219.6751, 1000]
    - [learner_rollouts, 2546.847219, 677061.5098, 1000]
    - [learner_rollouts, 2558.349948, 679234.1619, 1000]
    - [learner_rollouts, 2542.581863, 677349.7141, 1000]
    - [learner_rollouts, 2568.671416, 681188.2231, 1000]
    - [learner_rollouts, 2570.905063, 681135.2679, 1000]
    - [learner_rollouts, 2546.764609, 678404.2434, 1000]
    - [learner_rollouts, 2546.220102, 677761.3242, 1000]
    - [learner_rollouts, 2545.765323, 678437.4429, 1000]
    - [learner_rollouts, 2578.027478, 684219.2767, 1000]
    - [learner_rollouts, 2544.710537, 677531.5953, 1000]
    - [learner_rollouts, 2520.972132, 673974.9115, 1000]
    - [learner_rollouts, 2563.481015, 680498.9183, 1000]
    - [learner_rollouts, 2534.009465, 676441.2296, 1000]
    - [learner_rollouts, 2554.93266, 678636.9189, 1000]
    - [learner_rollouts, 2563.923322, 679890.1298, 1000]
    - [learner_rollouts, 2546.474135, 676616.8245, 1000]
    - [learner_rollouts, 2539.330655, 677007.1877, 1000]
    - [learner_rollouts, 2539.51675, 675895.9443, 1000]
    - [learner_rollouts, 2539.591796, 677422.385, 1000]
    - [learner_rollouts, 2531.937246, 674693.2606, 1000]
    - [learner_rollouts, 2533.478423, 675781.5673, 1000]
    - [learner_rollouts, 2533.379269, 676504.1308, 1000]
    - [learner_rollouts, 2529.61944, 674403.4462, 1000]
    - [learner_rollouts, 2534.381719, 675389.8986, 1000]
    - [learner_rollouts, 2555.099573, 679109.1871, 1000]
    - [learner_rollouts, 2558.266662, 679711.0114, 1000]
wasserstein:
  w1: 0.3197208167
  w2: 0.3619521749
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.76 x the demos' distance per episode (rootx_vel 1.55, the demos' 2.39), below 0.80; largest gap rootx_vel 1.41 spreads; demos against demos 0.03"
  largest_gap: 1.413188277
  largest_gap_state: rootx_vel
  mean_gap: 0.4402061431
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
  speed: 1.548161235
  progress_ratio: 0.7583553544
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootx_vel, 1.413188277, 1.548161235, 2.389922755, 0.5956471146]
    - [thigh_joint, 1.113016081, -0.2875796934, -0.4693879384, 0.1635015769]
    - [leg_joint_vel, 0.4377672454, -0.001410866764, -0.02706104889, 1.684594686]
    - [rooty, 0.4058196182, -0.0246269928, -0.009687211303, 0.04098279319]
    - [leg_joint, 0.3593219311, -0.02329881056, -0.04939407617, 0.07530304225]
    - [thigh_joint_vel, 0.2773665519, -0.04733836321, -0.1344069042, 1.646463046]
    - [rootz, 0.2208075823, 1.354030441, 1.34340452, 0.1553318067]
    - [foot_joint_vel, 0.1755382371, -0.02149030637, 0.1008727531, 5.888193858]
    - [foot_joint, 0.1673711276, 0.1423261818, 0.1365215292, 0.5765529564]
    - [rootz_vel, 0.1411472888, 0.0180993678, -0.02040184712, 1.469979923]
    - [rooty_vel, 0.1309236328, -0.001918591212, -0.0006983582363, 0.7271889614]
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
wall_s: 11.70849932
evaluated_run:
  directory: hopper_fp32_s3
  state: done
  completed_iterations: 75

# treward evaluate --reward hopper_fp32_s4/reward.yaml --policy hopper_fp32_s4/policy.bin --bag runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 3.473*foot_joint + 1.512*rootz_vel - 112.4*foot_joint*rootz_vel + 536.5*rootz + 6.069*rootz*foot_joint + 2.459*rootz*rootz_vel - 213.1*rootz*foot_joint*rootz_vel + 335.3*rootx_vel + 548.8*rootz*rootx_vel + 11.83*foot_joint*rootx_vel + 19.91*rootz*foot_joint*rootx_vel + 259.1*rootz^2 - 617.6*rootz^2*thigh_joint - 894.5*rootz*thigh_joint*rootx_vel + 455.2*rootz^2*rootx_vel - 311.3*thigh_joint*rootx_vel + 300.6*thigh_joint^2*rootx_vel - 125.4*thigh_joint - 140.1*thigh_joint*foot_joint^2 + 461.4*rootz*rootx_vel^2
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
  policy_file: hopper_fp32_s4/policy.bin
  pooled:
    episodes: 30
    return_mean: 2517.448659
    return_std: 20.69237323
    mean_x_velocity: 1.518143356
    mean_length: 1000
  std_of_seed_means: 4.543003293
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2511.824747
        return_std: 17.65818193
        mean_x_velocity: 1.512514761
        mean_length: 1000
        returns: [2508.961782, 2511.213263, 2545.22724, 2491.37942, 2521.494054, 2499.15046, 2509.382239, 2484.943103, 2536.13408, 2510.361828]
        x_velocities: [1.509645897, 1.511916677, 1.54592305, 1.492051827, 1.522175897, 1.499824299, 1.510077684, 1.485641315, 1.536818227, 1.511072731]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2522.950788
        return_std: 23.38949275
        mean_x_velocity: 1.523647261
        mean_length: 1000
        returns: [2561.375362, 2541.064774, 2535.404886, 2511.948905, 2527.749418, 2494.042313, 2493.58636, 2524.649167, 2548.538118, 2491.148572]
        x_velocities: [1.562058, 1.541752558, 1.536093392, 1.512657524, 1.528452696, 1.494748097, 1.494274179, 1.525349576, 1.549238398, 1.491848193]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2517.570442
        return_std: 19.0716159
        mean_x_velocity: 1.518268045
        mean_length: 1000
        returns: [2508.34639, 2491.224151, 2521.515027, 2541.276156, 2530.97687, 2522.071816, 2476.146314, 2526.406348, 2532.815144, 2524.926204]
        x_velocities: [1.509037431, 1.491922816, 1.522191277, 1.541968496, 1.53167847, 1.522765589, 1.476865375, 1.527108986, 1.533526444, 1.525615569]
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
return_ratio: 0.8692010223
learned_return_gap: 25752.15917
correlation:
  pearson: 0.988544609
  pearson_without_learner: 0.999672356
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 485502.1949, 615]
    - [expert_policy_rollouts, 2415.016147, 553612.8605, 694]
    - [expert_policy_rollouts, 3387.591443, 785164.7631, 1000]
    - [expert_policy_rollouts, 2084.353348, 479379.56, 609]
    - [expert_policy_rollouts, 3296.192459, 767108.6944, 1000]
    - [expert_policy_rollouts, 2962.441948, 681543.4487, 857]
    - [expert_policy_rollouts, 2101.138328, 483092.5095, 615]
    - [expert_policy_rollouts, 3376.881325, 782629.7065, 1000]
    - [expert_policy_rollouts, 1881.148712, 437714.4432, 558]
    - [expert_policy_rollouts, 1892.253901, 439762.2717, 561]
    - [expert_policy_rollouts, 3342.698954, 774155.6418, 1000]
    - [expert_policy_rollouts, 2858.172387, 659098.9396, 827]
    - [expert_policy_rollouts, 2063.049775, 475411.5133, 603]
    - [expert_policy_rollouts, 2754.524868, 637516.8675, 803]
    - [expert_policy_rollouts, 1902.00548, 441616.068, 563]
    - [expert_policy_rollouts, 2355.665594, 544123.5048, 690]
    - [expert_policy_rollouts, 3411.334743, 790992.6357, 1000]
    - [expert_policy_rollouts, 3313.238531, 768230.5431, 1000]
    - [expert_policy_rollouts, 3347.450402, 778084.3839, 1000]
    - [expert_policy_rollouts, 2111.066679, 486068.6435, 617]
    - [expert_policy_rollouts, 2801.170187, 647881.8507, 814]
    - [expert_policy_rollouts, 1902.301164, 441974.4657, 564]
    - [expert_policy_rollouts, 2198.966202, 507422.8025, 640]
    - [expert_policy_rollouts, 3354.748848, 781765.5841, 1000]
    - [expert_policy_rollouts, 3388.446619, 785220.8896, 1000]
    - [expert_policy_rollouts, 3355.262676, 778109.0736, 1000]
    - [expert_policy_rollouts, 2391.464557, 551486.8063, 693]
    - [expert_policy_rollouts, 2804.322816, 649115.7679, 819]
    - [expert_policy_rollouts, 2843.594141, 656337.002, 830]
    - [expert_policy_rollouts, 1939.166559, 449051.4193, 573]
    - [expert_policy_rollouts, 3377.31092, 780037.2251, 1000]
    - [expert_policy_rollouts, 2817.246567, 652400.1835, 824]
    - [expert_policy_rollouts, 2829.605766, 654245.4827, 826]
    - [expert_policy_rollouts, 2195.366114, 507679.1928, 640]
    - [expert_policy_rollouts, 1964.933583, 454432.2441, 578]
    - [expert_policy_rollouts, 1925.718408, 446212.0981, 570]
    - [expert_policy_rollouts, 3336.98401, 771934.9163, 1000]
    - [expert_policy_rollouts, 1969.879389, 455192.1266, 578]
    - [expert_policy_rollouts, 3339.269664, 778084.1189, 1000]
    - [expert_policy_rollouts, 2613.449208, 597450.3647, 744]
    - [expert_policy_rollouts, 2115.782163, 485989.6754, 614]
    - [expert_policy_rollouts, 3026.759532, 704698.0087, 886]
    - [expert_policy_rollouts, 1909.161281, 443245.3306, 564]
    - [expert_policy_rollouts, 3377.520915, 779411.8664, 1000]
    - [expert_policy_rollouts, 3404.78196, 785825.103, 1000]
    - [expert_policy_rollouts, 1950.96442, 451908.7993, 575]
    - [expert_policy_rollouts, 1898.119469, 441179.1781, 562]
    - [expert_policy_rollouts, 1970.540393, 454843.4351, 582]
    - [expert_policy_rollouts, 3020.859916, 703901.2233, 884]
    - [expert_policy_rollouts, 3381.750612, 780646.1231, 1000]
    - [non_expert_demos, 356.8176428, 75090.63696, 138]
    - [non_expert_demos, 524.5630916, 101408.2438, 175]
    - [non_expert_demos, 539.4126617, 106937.6029, 177]
    - [non_expert_demos, 16.02808935, 7145.656655, 23]
    - [non_expert_demos, 48.0373694, 21306.06103, 69]
    - [non_expert_demos, 548.4131757, 107118.0722, 178]
    - [non_expert_demos, 549.3959249, 106152.4026, 181]
    - [non_expert_demos, 624.7874542, 126051.7392, 207]
    - [non_expert_demos, 549.0829718, 108402.984, 179]
    - [non_expert_demos, 552.783422, 108458.1105, 178]
    - [non_expert_demos, 19.10565975, 7679.021525, 24]
    - [non_expert_demos, 39.56042605, 17059.32468, 55]
    - [non_expert_demos, 557.0191899, 108282.8642, 180]
    - [non_expert_demos, 558.5926988, 109283.0656, 180]
    - [non_expert_demos, 502.0277962, 96070.74253, 167]
    - [non_expert_demos, 573.8676708, 108932.9603, 184]
    - [non_expert_demos, 349.484184, 69987.75424, 137]
    - [non_expert_demos, 358.5263713, 74765.51833, 140]
    - [non_expert_demos, 542.6291692, 106194.936, 177]
    - [non_expert_demos, 553.5837508, 108555.0217, 178]
    - [learner_rollouts, 2516.268593, 646440.236, 1000]
    - [learner_rollouts, 2541.641544, 644677.4262, 1000]
    - [learner_rollouts, 2505.591906, 644821.849, 1000]
    - [learner_rollouts, 2490.749486, 642008.0067, 1000]
    - [learner_rollouts, 2523.070157, 647446.5373, 1000]
    - [learner_rollouts, 2501.579352, 641775.4405, 1000]
    - [learner_rollouts, 2526.277123, 644386.2361, 1000]
    - [learner_rollouts, 2521.614011, 643018.5135, 1000]
    - [learner_rollouts, 2474.10852, 641008.1507, 1000]
    - [learner_rollouts, 2523.991738, 641341.1181, 1000]
    - [learner_rollouts, 2524.005984, 644986.673, 1000]
    - [learner_rollouts, 2515.840253, 646306.9395, 1000]
    - [learner_rollouts, 2495.636325, 641085.3287, 1000]
    - [learner_rollouts, 2510.305252, 644114.6914, 1000]
    - [learner_rollouts, 2525.479338, 644659.8825, 1000]
    - [learner_rollouts, 2508.633835, 644882.6992, 1000]
    - [learner_rollouts, 2505.154877, 643202.9927, 1000]
    - [learner_rollouts, 2520.830514, 641365.8097, 1000]
    - [learner_rollouts, 2500.677847, 641615.0047, 1000]
    - [learner_rollouts, 2514.402214, 645233.4945, 1000]
    - [learner_rollouts, 2517.897792, 646389.4372, 1000]
    - [learner_rollouts, 2512.102603, 644612.2843, 1000]
    - [learner_rollouts, 2508.812323, 644051.6015, 1000]
    - [learner_rollouts, 2524.326709, 644755.7317, 1000]
    - [learner_rollouts, 2495.886252, 645129.7374, 1000]
    - [learner_rollouts, 2528.262441, 646487.0467, 1000]
    - [learner_rollouts, 2500.975194, 644946.2113, 1000]
    - [learner_rollouts, 2497.293239, 640587.6015, 1000]
    - [learner_rollouts, 2525.273891, 644100.9567, 1000]
    - [learner_rollouts, 2502.175293, 642495.3244, 1000]
    - [learner_rollouts, 2529.882506, 645178.8504, 1000]
    - [learner_rollouts, 2516.938441, 643748.2184, 1000]
    - [learner_rollouts, 2539.291907, 648429.2496, 1000]
    - [learner_rollouts, 2506.033925, 646986.7163, 1000]
    - [learner_rollouts, 2498.588329, 644854.6844, 1000]
    - [learner_rollouts, 2504.178724, 644379.2071, 1000]
    - [learner_rollouts, 2531.467791, 648159.1396, 1000]
    - [learner_rollouts, 2511.268335, 646668.8078, 1000]
    - [learner_rollouts, 2522.121541, 644783.7545, 1000]
    - [learner_rollouts, 2492.666016, 641950.7239, 1000]
    - [learner_rollouts, 2476.347756, 640032.6864, 1000]
    - [learner_rollouts, 2516.665349, 644716.1446, 1000]
    - [learner_rollouts, 2514.118454, 642574.9281, 1000]
    - [learner_rollouts, 2514.863366, 641207.3813, 1000]
    - [learner_rollouts, 2505.452027, 643784.5574, 1000]
    - [learner_rollouts, 2529.637566, 644038.2549, 1000]
    - [learner_rollouts, 2540.736727, 648261.8026, 1000]
    - [learner_rollouts, 2508.715952, 642801.7049, 1000]
    - [learner_rollouts, 2513.646399, 644201.6651, 1000]
    - [learner_rollouts, 2512.031037, 645891.5234, 1000]
    - [learner_rollouts, 2516.827847, 641575.7361, 1000]
    - [learner_rollouts, 2508.961733, 643300.1323, 1000]
    - [learner_rollouts, 2501.48506, 646104.4279, 1000]
    - [learner_rollouts, 2516.436802, 647627.7539, 1000]
    - [learner_rollouts, 2529.394518, 647486.4358, 1000]
    - [learner_rollouts, 2503.287901, 644235.5345, 1000]
    - [learner_rollouts, 2557.424386, 646385.4348, 1000]
    - [learner_rollouts, 2510.036636, 645096.172, 1000]
    - [learner_rollouts, 2492.140869, 641875.8198, 1000]
    - [learner_rollouts, 2554.741946, 648688.7063, 1000]
    - [learner_rollouts, 2496.706674, 638999.3569, 1000]
    - [learner_rollouts, 2545.228228, 648411.0193, 1000]
    - [learner_rollouts, 2556.549163, 647782.8741, 1000]
    - [learner_rollouts, 2489.173857, 639259.5345, 1000]
    - [learner_rollouts, 2480.316246, 640297.8734, 1000]
    - [learner_rollouts, 2498.898162, 644165.9219, 1000]
    - [learner_rollouts, 2527.169607, 647204.0398, 1000]
    - [learner_rollouts, 2516.359522, 645523.4947, 1000]
    - [learner_rollouts, 2499.808658, 641545.3468, 1000]
    - [learner_rollouts, 2517.470881, 645371.1671, 1000]
    - [learner_rollouts, 2541.22296, 645877.7646, 1000]
    - [learner_rollouts, 2542.94401, 648049.4472, 1000]
    - [learner_rollouts, 2519.010998, 644662.0038, 1000]
    - [learner_rollouts, 2518.052783, 643789.8299, 1000]
    - [learner_rollouts, 2484.042521, 642694.2006, 1000]
    - [learner_rollouts, 2528.297834, 645188.005, 1000]
    - [learner_rollouts, 2530.799711, 641194.2488, 1000]
    - [learner_rollouts, 2538.238177, 646042.1917, 1000]
    - [learner_rollouts, 2516.431689, 639030.3662, 1000]
    - [learner_rollouts, 2552.680123, 650379.0663, 1000]
wasserstein:
  w1: 0.3600478841
  w2: 0.3827566423
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.74 x the demos' distance per episode (rootx_vel 1.52, the demos' 2.39), below 0.80; largest gap rootx_vel 1.47 spreads; demos against demos 0.03"
  largest_gap: 1.467393077
  largest_gap_state: rootx_vel
  mean_gap: 0.4901108204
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
  speed: 1.517314078
  progress_ratio: 0.7432451019
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootx_vel, 1.467393077, 1.517314078, 2.389922755, 0.5956471146]
    - [thigh_joint, 1.447351004, -0.2335141208, -0.4693879384, 0.1635015769]
    - [leg_joint, 0.7100866265, -0.1004900418, -0.04939407617, 0.07530304225]
    - [rootz, 0.4946433097, 1.420238359, 1.34340452, 0.1553318067]
    - [rooty, 0.322741982, -0.02221553061, -0.009687211303, 0.04098279319]
    - [thigh_joint_vel, 0.2808605673, -0.02714115717, -0.1344069042, 1.646463046]
    - [leg_joint_vel, 0.1940608954, -0.01212035833, -0.02706104889, 1.684594686]
    - [rooty_vel, 0.1455064672, -0.000715403497, -0.0006983582363, 0.7271889614]
    - [foot_joint_vel, 0.141463572, 0.1243898436, 0.1008727531, 5.888193858]
    - [foot_joint, 0.1371296129, 0.0611845181, 0.1365215292, 0.5765529564]
    - [rootz_vel, 0.04998190967, 0.04124753966, -0.02040184712, 1.469979923]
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
wall_s: 10.76690765
evaluated_run:
  directory: hopper_fp32_s4
  state: done
  completed_iterations: 75

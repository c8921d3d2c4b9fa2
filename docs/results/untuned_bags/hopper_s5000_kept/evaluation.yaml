# treward evaluate --reward hopper_s5000_kept/reward.yaml --policy hopper_s5000_kept/policy.bin --bag bags/hopper_s5000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 1.475*foot_joint - 0.1983*rootz_vel - 69.21*foot_joint*rootz_vel + 207*rootz + 203.3*rootx_vel + 2.792*rootz*foot_joint + 337*rootz*rootx_vel + 6.437*foot_joint*rootx_vel + 11.4*rootz*foot_joint*rootx_vel - 0.1979*rootz*rootz_vel - 134.2*rootz*foot_joint*rootz_vel + 105.5*rootz^2 - 92.36*thigh_joint*foot_joint_vel^2 - 229.9*thigh_joint*rootx_vel + 99.43*thigh_joint^2 - 108.5*thigh_joint^3 - 186.9*rooty^2*thigh_joint - 143.5*thigh_joint^2*leg_joint + 207.9*rootz*rootx_vel^2 - 291.9*rootz*thigh_joint*rootx_vel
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
  policy_file: hopper_s5000_kept/policy.bin
  pooled:
    episodes: 30
    return_mean: 3065.357909
    return_std: 28.60097931
    mean_x_velocity: 2.066115123
    mean_length: 1000
  std_of_seed_means: 8.53998061
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3054.915372
        return_std: 15.80404774
        mean_x_velocity: 2.05566665
        mean_length: 1000
        returns: [3060.479134, 3057.449903, 3044.770828, 3048.462126, 3047.800772, 3052.910234, 3084.393654, 3063.408281, 3068.328651, 3021.150138]
        x_velocities: [2.061219804, 2.058191105, 2.045507442, 2.049229047, 2.048532406, 2.053659064, 2.085187781, 2.064167763, 2.06907513, 2.021896958]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3065.324467
        return_std: 30.07919187
        mean_x_velocity: 2.066081619
        mean_length: 1000
        returns: [3042.538108, 3060.484584, 3109.791243, 3050.279526, 3049.166239, 3071.132126, 3039.029425, 3134.155367, 3048.359991, 3048.308062]
        x_velocities: [2.043273456, 2.061228724, 2.110586424, 2.051014169, 2.049916776, 2.071885674, 2.039785585, 2.134958171, 2.049115721, 2.049051493]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3075.833887
        return_std: 32.87443594
        mean_x_velocity: 2.076597101
        mean_length: 1000
        returns: [3056.071508, 3047.861115, 3061.701848, 3124.531679, 3065.200512, 3131.044774, 3053.921318, 3057.690241, 3041.074628, 3119.241247]
        x_velocities: [2.056814076, 2.048598886, 2.062444916, 2.125328137, 2.065965382, 2.131831137, 2.054667833, 2.058439097, 2.041835269, 2.120046275]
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
return_ratio: 1.101316802
learned_return_gap: -31429.8859
correlation:
  pearson: 0.9996574943
  pearson_without_learner: 0.9997256731
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 202702.6578, 615]
    - [expert_policy_rollouts, 2415.016147, 231727.3262, 694]
    - [expert_policy_rollouts, 3387.591443, 326410.1922, 1000]
    - [expert_policy_rollouts, 2084.353348, 200098.3785, 609]
    - [expert_policy_rollouts, 3296.192459, 318353.0008, 1000]
    - [expert_policy_rollouts, 2962.441948, 284117.231, 857]
    - [expert_policy_rollouts, 2101.138328, 201690.8151, 615]
    - [expert_policy_rollouts, 3376.881325, 325352.2383, 1000]
    - [expert_policy_rollouts, 1881.148712, 182696.1454, 558]
    - [expert_policy_rollouts, 1892.253901, 183558.2827, 561]
    - [expert_policy_rollouts, 3342.698954, 321388.8801, 1000]
    - [expert_policy_rollouts, 2858.172387, 274364.1429, 827]
    - [expert_policy_rollouts, 2063.049775, 198239.1036, 603]
    - [expert_policy_rollouts, 2754.524868, 265789.2945, 803]
    - [expert_policy_rollouts, 1902.00548, 183902.0204, 563]
    - [expert_policy_rollouts, 2355.665594, 226793.0816, 690]
    - [expert_policy_rollouts, 3411.334743, 328811.3554, 1000]
    - [expert_policy_rollouts, 3313.238531, 319106.1131, 1000]
    - [expert_policy_rollouts, 3347.450402, 322891.5202, 1000]
    - [expert_policy_rollouts, 2111.066679, 202910.4687, 617]
    - [expert_policy_rollouts, 2801.170187, 269620.4927, 814]
    - [expert_policy_rollouts, 1902.301164, 184197.2633, 564]
    - [expert_policy_rollouts, 2198.966202, 211788.1105, 640]
    - [expert_policy_rollouts, 3354.748848, 324122.9528, 1000]
    - [expert_policy_rollouts, 3388.446619, 326192.3819, 1000]
    - [expert_policy_rollouts, 3355.262676, 322879.6778, 1000]
    - [expert_policy_rollouts, 2391.464557, 230217.3356, 693]
    - [expert_policy_rollouts, 2804.322816, 270160.2501, 819]
    - [expert_policy_rollouts, 2843.594141, 273364.3075, 830]
    - [expert_policy_rollouts, 1939.166559, 186995.3107, 573]
    - [expert_policy_rollouts, 3377.31092, 324145.6066, 1000]
    - [expert_policy_rollouts, 2817.246567, 271491.2557, 824]
    - [expert_policy_rollouts, 2829.605766, 272266.5072, 826]
    - [expert_policy_rollouts, 2195.366114, 211730.8256, 640]
    - [expert_policy_rollouts, 1964.933583, 189134.1322, 578]
    - [expert_policy_rollouts, 1925.718408, 185803.5229, 570]
    - [expert_policy_rollouts, 3336.98401, 320478.3487, 1000]
    - [expert_policy_rollouts, 1969.879389, 189445.5532, 578]
    - [expert_policy_rollouts, 3339.269664, 322604.0884, 1000]
    - [expert_policy_rollouts, 2613.449208, 250154.6328, 744]
    - [expert_policy_rollouts, 2115.782163, 202930.0036, 614]
    - [expert_policy_rollouts, 3026.759532, 293025.9571, 886]
    - [expert_policy_rollouts, 1909.161281, 184652.5858, 564]
    - [expert_policy_rollouts, 3377.520915, 323910.8685, 1000]
    - [expert_policy_rollouts, 3404.78196, 326774.4424, 1000]
    - [expert_policy_rollouts, 1950.96442, 188051.6295, 575]
    - [expert_policy_rollouts, 1898.119469, 183780.6429, 562]
    - [expert_policy_rollouts, 1970.540393, 189346.2467, 582]
    - [expert_policy_rollouts, 3020.859916, 293044.1024, 884]
    - [expert_policy_rollouts, 3381.750612, 324524.17, 1000]
    - [non_expert_demos, 558.366838, 46800.98659, 180]
    - [non_expert_demos, 557.0787072, 47372.98679, 180]
    - [non_expert_demos, 15.6423472, 2798.073083, 24]
    - [non_expert_demos, 527.9848692, 44270.74155, 178]
    - [non_expert_demos, 540.3953524, 45763.32657, 177]
    - [non_expert_demos, 543.17972, 45904.63942, 177]
    - [non_expert_demos, 559.9679228, 47639.68034, 182]
    - [non_expert_demos, 43.96688969, 7040.48413, 59]
    - [non_expert_demos, 42.8413408, 6723.356361, 56]
    - [non_expert_demos, 547.7904188, 46159.10439, 179]
    - [non_expert_demos, 563.8196168, 47889.88798, 182]
    - [non_expert_demos, 19.48650969, 3051.30435, 25]
    - [non_expert_demos, 537.3645969, 45481.04717, 178]
    - [non_expert_demos, 79.35987457, 11513.1687, 93]
    - [non_expert_demos, 45.9312946, 7132.109496, 59]
    - [non_expert_demos, 535.1978214, 44972.60372, 174]
    - [non_expert_demos, 545.975882, 45989.85326, 181]
    - [non_expert_demos, 534.6755372, 44387.54204, 176]
    - [non_expert_demos, 549.1254732, 46201.20864, 179]
    - [non_expert_demos, 562.0591166, 47670.53898, 181]
    - [learner_rollouts, 3048.007897, 297714.2993, 1000]
    - [learner_rollouts, 3057.876958, 299304.1458, 1000]
    - [learner_rollouts, 3056.191698, 298139.2507, 1000]
    - [learner_rollouts, 3047.163078, 297920.4173, 1000]
    - [learner_rollouts, 3034.335905, 297205.8594, 1000]
    - [learner_rollouts, 3121.897892, 304104.5042, 1000]
    - [learner_rollouts, 3045.899796, 296957.773, 1000]
    - [learner_rollouts, 3063.229871, 299098.0318, 1000]
    - [learner_rollouts, 3028.706653, 295816.3477, 1000]
    - [learner_rollouts, 3113.052229, 303229.0829, 1000]
    - [learner_rollouts, 3053.666569, 298204.9851, 1000]
    - [learner_rollouts, 3089.870159, 300697.3615, 1000]
    - [learner_rollouts, 3058.149862, 298337.3374, 1000]
    - [learner_rollouts, 3053.606173, 297148.7049, 1000]
    - [learner_rollouts, 3044.736504, 297018.1815, 1000]
    - [learner_rollouts, 3071.92445, 299127.378, 1000]
    - [learner_rollouts, 3101.390504, 302306.1115, 1000]
    - [learner_rollouts, 3042.184032, 297139.4564, 1000]
    - [learner_rollouts, 3059.48912, 298447.9986, 1000]
    - [learner_rollouts, 3019.502311, 294997.775, 1000]
    - [learner_rollouts, 3147.927998, 306030.3845, 1000]
    - [learner_rollouts, 3048.534777, 297298.3433, 1000]
    - [learner_rollouts, 3044.945378, 296729.5159, 1000]
    - [learner_rollouts, 3164.418081, 307141.3788, 1000]
    - [learner_rollouts, 3044.984443, 297821.6219, 1000]
    - [learner_rollouts, 3069.518058, 298926.9802, 1000]
    - [learner_rollouts, 3055.378381, 298325.5125, 1000]
    - [learner_rollouts, 3081.921303, 299843.6563, 1000]
    - [learner_rollouts, 3129.992483, 304401.6403, 1000]
    - [learner_rollouts, 3053.574525, 298203.1303, 1000]
    - [learner_rollouts, 3062.750653, 298873.7191, 1000]
    - [learner_rollouts, 3046.031706, 297163.6163, 1000]
    - [learner_rollouts, 3050.548658, 298395.2973, 1000]
    - [learner_rollouts, 3049.669249, 298371.2456, 1000]
    - [learner_rollouts, 3046.111573, 297478.6098, 1000]
    - [learner_rollouts, 3144.613088, 305669.8799, 1000]
    - [learner_rollouts, 3055.658137, 298429.1479, 1000]
    - [learner_rollouts, 3055.935406, 298093.2621, 1000]
    - [learner_rollouts, 3069.366961, 299407.9503, 1000]
    - [learner_rollouts, 3038.125132, 296456.927, 1000]
    - [learner_rollouts, 2889.410931, 285544.2233, 1000]
    - [learner_rollouts, 3056.352336, 298353.2726, 1000]
    - [learner_rollouts, 3055.702086, 298032.4263, 1000]
    - [learner_rollouts, 3043.983957, 297262.6178, 1000]
    - [learner_rollouts, 3049.837874, 297403.218, 1000]
    - [learner_rollouts, 3054.396671, 297845.6138, 1000]
    - [learner_rollouts, 3063.461952, 298247.4458, 1000]
    - [learner_rollouts, 3055.261882, 298374.3557, 1000]
    - [learner_rollouts, 3062.43652, 298607.773, 1000]
    - [learner_rollouts, 3144.192497, 306055.6821, 1000]
    - [learner_rollouts, 3135.734137, 305344.4107, 1000]
    - [learner_rollouts, 3062.332518, 298645.1985, 1000]
    - [learner_rollouts, 3044.471916, 297144.5356, 1000]
    - [learner_rollouts, 3052.903238, 298343.9592, 1000]
    - [learner_rollouts, 3050.744875, 297864.1415, 1000]
    - [learner_rollouts, 3054.790077, 298238.1126, 1000]
    - [learner_rollouts, 3160.55215, 307309.0216, 1000]
    - [learner_rollouts, 3064.519617, 298024.0501, 1000]
    - [learner_rollouts, 3048.851942, 298049.1567, 1000]
    - [learner_rollouts, 3104.512019, 302155.7839, 1000]
    - [learner_rollouts, 3054.484195, 298214.0946, 1000]
    - [learner_rollouts, 3026.919273, 296096.0597, 1000]
    - [learner_rollouts, 3043.695773, 297867.9985, 1000]
    - [learner_rollouts, 3041.194399, 297186.2056, 1000]
    - [learner_rollouts, 3120.339326, 303509.7014, 1000]
    - [learner_rollouts, 3053.424574, 298878.8597, 1000]
    - [learner_rollouts, 3045.722219, 297946.9639, 1000]
    - [learner_rollouts, 3142.073977, 305709.6174, 1000]
    - [learner_rollouts, 3043.615459, 297346.6609, 1000]
    - [learner_rollouts, 3030.327649, 295392.5737, 1000]
    - [learner_rollouts, 3057.558061, 298755.4681, 1000]
    - [learner_rollouts, 3033.506951, 296385.3592, 1000]
    - [learner_rollouts, 3158.27787, 307221.0073, 1000]
    - [learner_rollouts, 3060.886516, 299089.4826, 1000]
    - [learner_rollouts, 3144.861359, 305508.8802, 1000]
    - [learner_rollouts, 3051.823709, 298283.8029, 1000]
    - [learner_rollouts, 3101.447326, 302214.0853, 1000]
    - [learner_rollouts, 3025.226931, 295067.1817, 1000]
    - [learner_rollouts, 3050.355299, 297907.1338, 1000]
    - [learner_rollouts, 3051.171219, 297588.9085, 1000]
wasserstein:
  w1: 0.2884129049
  w2: 0.315746727
  states_per_set: 1000
  expert_states_available: 81940
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does
  summary: does what the demos do (its base covers 1.05 x the demos' distance per episode (rootx_vel 2.06, the demos' 2.40); episodes 1000 steps, the demos' 819; largest gap thigh_joint 1.02 spreads)
  largest_gap: 1.017924187
  largest_gap_state: thigh_joint
  mean_gap: 0.3463743258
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
  speed: 2.064878492
  progress_ratio: 1.051742756
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [thigh_joint, 1.017924187, -0.3001539102, -0.4757335617, 0.1724879453]
    - [leg_joint, 0.6264301512, -0.09684182743, -0.04922135353, 0.07622801413]
    - [rootx_vel, 0.5435315038, 2.064878492, 2.396012126, 0.6110080364]
    - [rooty, 0.5029998604, -0.02320933789, -0.01010078438, 0.04078325886]
    - [rootz, 0.3181079728, 1.390864426, 1.340876898, 0.1571401303]
    - [rooty_vel, 0.2721713255, -0.004515936806, -0.0005232633684, 0.7325824228]
    - [foot_joint_vel, 0.1453658522, 0.09077680958, 0.1040752164, 5.896044156]
    - [leg_joint_vel, 0.1326210282, -0.02053733802, -0.03076444611, 1.693584705]
    - [thigh_joint_vel, 0.1228170858, -0.03448420869, -0.1569568591, 1.652132984]
    - [foot_joint, 0.0833663413, 0.09485765417, 0.1344634875, 0.5770172589]
    - [rootz_vel, 0.04478227566, 0.0120436489, -0.03609514036, 1.46994877]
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
wall_s: 23.38587741
evaluated_run:
  directory: hopper_s5000_kept
  state: done
  completed_iterations: 75

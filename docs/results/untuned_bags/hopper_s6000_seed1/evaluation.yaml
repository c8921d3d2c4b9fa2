# treward evaluate --reward hopper_s6000_noinduction_seed1/reward.yaml --policy hopper_s6000_noinduction_seed1/policy.bin --bag bags/hopper_s6000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 0.3352*foot_joint + 0.05379*rootz_vel - 94.48*foot_joint*rootz_vel + 318.9*rootz + 316.8*rootx_vel + 0.3389*rootz*foot_joint + 521.3*rootz*rootx_vel + 5.984*foot_joint*rootx_vel + 9.9*rootz*foot_joint*rootx_vel + 0.1793*rootz*rootz_vel - 182*rootz*foot_joint*rootz_vel + 163.6*rootz^2
reward_parameters: 12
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
  policy_file: hopper_s6000_noinduction_seed1/policy.bin
  pooled:
    episodes: 30
    return_mean: 2608.899642
    return_std: 18.08774851
    mean_x_velocity: 1.609744417
    mean_length: 1000
  std_of_seed_means: 3.034521854
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2610.431572
        return_std: 17.07984887
        mean_x_velocity: 1.611275736
        mean_length: 1000
        returns: [2636.609463, 2594.669455, 2622.3985, 2632.712834, 2615.158274, 2593.990435, 2612.97477, 2599.99697, 2615.53583, 2580.269193]
        x_velocities: [1.637453521, 1.595520072, 1.623240944, 1.633533498, 1.615991604, 1.594849385, 1.613819876, 1.600856303, 1.616363306, 1.581128846]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2611.605331
        return_std: 17.99728533
        mean_x_velocity: 1.61244556
        mean_length: 1000
        returns: [2616.235787, 2589.341731, 2607.022414, 2626.932252, 2625.448679, 2625.387619, 2582.026752, 2592.206538, 2640.46394, 2610.987597]
        x_velocities: [1.6170556, 1.590182267, 1.607865549, 1.627793855, 1.626295884, 1.626197985, 1.582896314, 1.593064356, 1.641261668, 1.611842124]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2604.662024
        return_std: 18.39161367
        mean_x_velocity: 1.605511956
        mean_length: 1000
        returns: [2593.185765, 2587.591976, 2598.310354, 2609.815706, 2595.238511, 2644.045696, 2590.243828, 2584.17493, 2625.424306, 2618.589169]
        x_velocities: [1.594048975, 1.588476738, 1.599176338, 1.6106617, 1.596076043, 1.644824667, 1.591116427, 1.585054576, 1.626248167, 1.619435934]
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
  return_mean: 2933.517423
  return_std: 576.5352711
expert_reference: expert_demos
expert_return: 2933.517423
return_ratio: 0.8893417922
learned_return_gap: 1964.973845
correlation:
  pearson: 0.9865533091
  pearson_without_learner: 0.9996258939
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 261372.0343, 615]
    - [expert_policy_rollouts, 2415.016147, 296397.7048, 694]
    - [expert_policy_rollouts, 3387.591443, 432707.3973, 1000]
    - [expert_policy_rollouts, 2084.353348, 258108.7021, 609]
    - [expert_policy_rollouts, 3296.192459, 423547.9617, 1000]
    - [expert_policy_rollouts, 2962.441948, 368329.9059, 857]
    - [expert_policy_rollouts, 2101.138328, 260441.3548, 615]
    - [expert_policy_rollouts, 3376.881325, 431518.1832, 1000]
    - [expert_policy_rollouts, 1881.148712, 235380.3182, 558]
    - [expert_policy_rollouts, 1892.253901, 236491.3394, 561]
    - [expert_policy_rollouts, 3342.698954, 426539.224, 1000]
    - [expert_policy_rollouts, 2858.172387, 355992.1431, 827]
    - [expert_policy_rollouts, 2063.049775, 255071.4044, 603]
    - [expert_policy_rollouts, 2754.524868, 344531.9031, 803]
    - [expert_policy_rollouts, 1902.00548, 237489.7569, 563]
    - [expert_policy_rollouts, 2355.665594, 292629.7221, 690]
    - [expert_policy_rollouts, 3411.334743, 429738.4537, 1000]
    - [expert_policy_rollouts, 3313.238531, 424393.9233, 1000]
    - [expert_policy_rollouts, 3347.450402, 428373.8643, 1000]
    - [expert_policy_rollouts, 2111.066679, 261995.4601, 617]
    - [expert_policy_rollouts, 2801.170187, 350072.5862, 814]
    - [expert_policy_rollouts, 1902.301164, 237662.9954, 564]
    - [expert_policy_rollouts, 2198.966202, 272932.8827, 640]
    - [expert_policy_rollouts, 3354.748848, 429276.434, 1000]
    - [expert_policy_rollouts, 3388.446619, 431493.6392, 1000]
    - [expert_policy_rollouts, 3355.262676, 427874.9508, 1000]
    - [expert_policy_rollouts, 2391.464557, 295993.8141, 693]
    - [expert_policy_rollouts, 2804.322816, 352065.553, 819]
    - [expert_policy_rollouts, 2843.594141, 357700.3563, 830]
    - [expert_policy_rollouts, 1939.166559, 241628.1249, 573]
    - [expert_policy_rollouts, 3377.31092, 429727.222, 1000]
    - [expert_policy_rollouts, 2817.246567, 354507.751, 824]
    - [expert_policy_rollouts, 2829.605766, 355695.2316, 826]
    - [expert_policy_rollouts, 2195.366114, 273000.6596, 640]
    - [expert_policy_rollouts, 1964.933583, 245339.0086, 578]
    - [expert_policy_rollouts, 1925.718408, 240338.3661, 570]
    - [expert_policy_rollouts, 3336.98401, 425254.8255, 1000]
    - [expert_policy_rollouts, 1969.879389, 245863.3109, 578]
    - [expert_policy_rollouts, 3339.269664, 427607.6634, 1000]
    - [expert_policy_rollouts, 2613.449208, 319010.4905, 744]
    - [expert_policy_rollouts, 2115.782163, 261734.2395, 614]
    - [expert_policy_rollouts, 3026.759532, 381540.6035, 886]
    - [expert_policy_rollouts, 1909.161281, 238457.5199, 564]
    - [expert_policy_rollouts, 3377.520915, 429162.357, 1000]
    - [expert_policy_rollouts, 3404.78196, 432624.9417, 1000]
    - [expert_policy_rollouts, 1950.96442, 244048.0212, 575]
    - [expert_policy_rollouts, 1898.119469, 237229.8565, 562]
    - [expert_policy_rollouts, 1970.540393, 246091.8745, 582]
    - [expert_policy_rollouts, 3020.859916, 380633.6807, 884]
    - [expert_policy_rollouts, 3381.750612, 430273.5261, 1000]
    - [non_expert_demos, 559.7367809, 59079.266, 181]
    - [non_expert_demos, 581.6414898, 62639.72457, 187]
    - [non_expert_demos, 548.6857117, 58595.86516, 176]
    - [non_expert_demos, 561.5721685, 60287.79394, 182]
    - [non_expert_demos, 527.1838473, 57168.93107, 174]
    - [non_expert_demos, 555.0636061, 58305.74854, 185]
    - [non_expert_demos, 541.9808542, 57015.45981, 176]
    - [non_expert_demos, 15.95631912, 4166.320095, 23]
    - [non_expert_demos, 567.6492028, 60605.47721, 181]
    - [non_expert_demos, 549.9171552, 58227.68019, 176]
    - [non_expert_demos, 304.293537, 39834.9443, 146]
    - [non_expert_demos, 550.5526927, 59212.40143, 179]
    - [non_expert_demos, 546.4458328, 58066.54175, 175]
    - [non_expert_demos, 547.8588063, 58056.58239, 176]
    - [non_expert_demos, 545.7848207, 58038.84639, 179]
    - [non_expert_demos, 554.7329174, 59447.44301, 179]
    - [non_expert_demos, 535.0378464, 56679.71688, 177]
    - [non_expert_demos, 527.7239629, 56991.16666, 175]
    - [non_expert_demos, 547.6691839, 57898.16793, 180]
    - [non_expert_demos, 40.40041159, 9878.810291, 54]
    - [learner_rollouts, 2627.38934, 367853.5544, 1000]
    - [learner_rollouts, 2596.886139, 367460.3756, 1000]
    - [learner_rollouts, 2585.006209, 364097.3976, 1000]
    - [learner_rollouts, 2601.10388, 366553.8691, 1000]
    - [learner_rollouts, 2591.378209, 366429.6639, 1000]
    - [learner_rollouts, 2650.80453, 371931.0477, 1000]
    - [learner_rollouts, 2587.578195, 364770.9868, 1000]
    - [learner_rollouts, 2604.57273, 367610.0824, 1000]
    - [learner_rollouts, 2623.820135, 369262.0314, 1000]
    - [learner_rollouts, 2613.578269, 368304.1844, 1000]
    - [learner_rollouts, 2594.92337, 365988.4541, 1000]
    - [learner_rollouts, 2601.823693, 366761.9108, 1000]
    - [learner_rollouts, 2580.496169, 363955.188, 1000]
    - [learner_rollouts, 2603.560537, 366332.614, 1000]
    - [learner_rollouts, 2602.966166, 366643.0127, 1000]
    - [learner_rollouts, 2592.517818, 365549.5964, 1000]
    - [learner_rollouts, 2614.021967, 368683.4366, 1000]
    - [learner_rollouts, 2579.836085, 364665.4354, 1000]
    - [learner_rollouts, 2617.951603, 369890.8231, 1000]
    - [learner_rollouts, 2601.523305, 366746.1617, 1000]
    - [learner_rollouts, 2591.097176, 366385.4503, 1000]
    - [learner_rollouts, 2616.557957, 369226.6654, 1000]
    - [learner_rollouts, 2559.242739, 361803.5167, 1000]
    - [learner_rollouts, 2600.643374, 366464.8353, 1000]
    - [learner_rollouts, 2630.396801, 370187.7454, 1000]
    - [learner_rollouts, 2594.981299, 365693.3985, 1000]
    - [learner_rollouts, 2622.2119, 369050.0142, 1000]
    - [learner_rollouts, 2609.142542, 367262.1461, 1000]
    - [learner_rollouts, 2617.07714, 368829.8258, 1000]
    - [learner_rollouts, 2608.251239, 368270.8559, 1000]
    - [learner_rollouts, 2618.046039, 369075.0909, 1000]
    - [learner_rollouts, 2603.29402, 366853.16, 1000]
    - [learner_rollouts, 2620.975997, 368237.7294, 1000]
    - [learner_rollouts, 2601.082198, 365779.4084, 1000]
    - [learner_rollouts, 2581.642044, 364484.3558, 1000]
    - [learner_rollouts, 2646.315197, 371802.8404, 1000]
    - [learner_rollouts, 2601.802553, 366823.4667, 1000]
    - [learner_rollouts, 2653.200527, 370608.7405, 1000]
    - [learner_rollouts, 2621.928475, 368315.7722, 1000]
    - [learner_rollouts, 2631.57416, 368969.5914, 1000]
    - [learner_rollouts, 2624.928857, 368982.7881, 1000]
    - [learner_rollouts, 2605.089312, 367202.7004, 1000]
    - [learner_rollouts, 2598.097314, 365258.6803, 1000]
    - [learner_rollouts, 2593.685746, 366045.2763, 1000]
    - [learner_rollouts, 2588.907936, 364559.4587, 1000]
    - [learner_rollouts, 2627.040446, 369663.7285, 1000]
    - [learner_rollouts, 2607.633271, 367908.1007, 1000]
    - [learner_rollouts, 2588.828026, 365995.204, 1000]
    - [learner_rollouts, 2648.998771, 370222.9862, 1000]
    - [learner_rollouts, 2615.369335, 367898.2066, 1000]
    - [learner_rollouts, 2611.573638, 368020.7074, 1000]
    - [learner_rollouts, 2612.428589, 368604.8597, 1000]
    - [learner_rollouts, 2602.932679, 366982.1496, 1000]
    - [learner_rollouts, 2608.449546, 367663.6901, 1000]
    - [learner_rollouts, 2597.270046, 365649.9222, 1000]
    - [learner_rollouts, 2599.909282, 366117.4865, 1000]
    - [learner_rollouts, 2618.359298, 368760.4257, 1000]
    - [learner_rollouts, 2621.074715, 368930.5227, 1000]
    - [learner_rollouts, 2604.101282, 367149.9184, 1000]
    - [learner_rollouts, 2596.784143, 366550.5314, 1000]
    - [learner_rollouts, 2594.826364, 365567.8597, 1000]
    - [learner_rollouts, 2605.572591, 366993.3003, 1000]
    - [learner_rollouts, 2591.061497, 365650.7265, 1000]
    - [learner_rollouts, 2596.377543, 366039.9563, 1000]
    - [learner_rollouts, 2596.538463, 365737.6569, 1000]
    - [learner_rollouts, 2619.060097, 368513.9902, 1000]
    - [learner_rollouts, 2579.704865, 363617.4992, 1000]
    - [learner_rollouts, 2640.675836, 370774.0216, 1000]
    - [learner_rollouts, 2616.204566, 368499.595, 1000]
    - [learner_rollouts, 2637.016513, 370274.0956, 1000]
    - [learner_rollouts, 2598.962775, 365351.1918, 1000]
    - [learner_rollouts, 2600.784501, 366038.0771, 1000]
    - [learner_rollouts, 2615.183168, 368195.8114, 1000]
    - [learner_rollouts, 2600.872619, 367639.5993, 1000]
    - [learner_rollouts, 2612.767749, 368737.0069, 1000]
    - [learner_rollouts, 2591.667624, 365962.3631, 1000]
    - [learner_rollouts, 2650.23467, 372079.2812, 1000]
    - [learner_rollouts, 2593.789437, 365989.2805, 1000]
    - [learner_rollouts, 2593.429147, 365346.4547, 1000]
    - [learner_rollouts, 2629.007154, 369180.7012, 1000]
wasserstein:
  w1: 0.3330804718
  w2: 0.3555295582
  states_per_set: 1000
  expert_states_available: 86623
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.78 x the demos' distance per episode (rootx_vel 1.61, the demos' 2.39), below 0.80; largest gap rootx_vel 1.31 spreads; demos against demos 0.02"
  largest_gap: 1.314485249
  largest_gap_state: rootx_vel
  mean_gap: 0.3678480236
  demos_against_demos_gap: 0.01897516622
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 866.23
  length_ratio: 1.154427808
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.38580408
  speed: 1.608806572
  progress_ratio: 0.7784591616
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootx_vel, 1.314485249, 1.608806572, 2.38580408, 0.5911040151]
    - [thigh_joint, 0.9605759522, -0.3168733909, -0.4700641785, 0.1609991861]
    - [rooty, 0.325394639, -0.006469960822, -0.009242248981, 0.04063015152]
    - [leg_joint, 0.3118244204, -0.06865263532, -0.0482626668, 0.07425967665]
    - [leg_joint_vel, 0.2466308503, -0.002181327444, -0.02224203349, 1.668142059]
    - [rooty_vel, 0.194562267, -5.768746294e-05, 0.001017886395, 0.7205508695]
    - [thigh_joint_vel, 0.1860870864, -0.04886831991, -0.1344188237, 1.640199688]
    - [foot_joint_vel, 0.1732635204, -0.07909322883, 0.1023805795, 5.888049296]
    - [foot_joint, 0.1406513487, 0.1064698718, 0.1352502985, 0.5762388584]
    - [rootz, 0.1118789362, 1.359237573, 1.343484257, 0.1554953627]
    - [rootz_vel, 0.08097399025, 0.02130059814, -0.02115899795, 1.468993206]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.16 x the demos' distance per episode (rootx_vel 1.97, the demos' 2.39), below 0.80; its episodes last 163 steps, the demos' 866 (below 0.80 of them); largest gap leg_joint 3.13 spreads, beyond 2.00: it moves otherwise than the demos; next rootz 1.54, rootx_vel 1.01; demos against demos 0.02"
  largest_gap: 3.125511821
  largest_gap_state: leg_joint
  mean_gap: 0.8487424679
  demos_against_demos_gap: 0.01897516622
  gap_limit: 2
  episode_length: 163.05
  demo_episode_length: 866.23
  length_ratio: 0.1882294541
  min_length_ratio: 0.8
  episodes: 20
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.38580408
  speed: 1.970831534
  progress_ratio: 0.1554899444
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [leg_joint, 3.125511821, -0.2803424195, -0.0482626668, 0.07425967665]
    - [rootz, 1.538776222, 1.10421169, 1.343484257, 0.1554953627]
    - [rootx_vel, 1.006307168, 1.970831534, 2.38580408, 0.5911040151]
    - [rooty, 1.003631404, 0.0294732458, -0.009242248981, 0.04063015152]
    - [thigh_joint, 0.85402223, -0.4354763421, -0.4700641785, 0.1609991861]
    - [thigh_joint_vel, 0.4824451713, -0.925725243, -0.1344188237, 1.640199688]
    - [leg_joint_vel, 0.4438899634, -0.09750055521, -0.02224203349, 1.668142059]
    - [rootz_vel, 0.3448537788, -0.3791582039, -0.02115899795, 1.468993206]
    - [foot_joint_vel, 0.1913387959, 0.1085053733, 0.1023805795, 5.888049296]
    - [rooty_vel, 0.1887678409, 0.01864457507, 0.001017886395, 0.7205508695]
    - [foot_joint, 0.1566227509, 0.2188443172, 0.1352502985, 0.5762388584]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
expert_policy_verdict:
  verdict: does
  summary: does what the demos do (its base covers 0.84 x the demos' distance per episode (rootx_vel 2.42, the demos' 2.39); episodes 721 steps, the demos' 866; largest gap thigh_joint 0.16 spreads)
  largest_gap: 0.156481451
  largest_gap_state: thigh_joint
  mean_gap: 0.06523067404
  demos_against_demos_gap: 0.01897516622
  gap_limit: 2
  episode_length: 721.2
  demo_episode_length: 866.23
  length_ratio: 0.832573335
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.38580408
  speed: 2.415180731
  progress_ratio: 0.8428248963
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [thigh_joint, 0.156481451, -0.4769829463, -0.4700641785, 0.1609991861]
    - [rootx_vel, 0.127873421, 2.415180731, 2.38580408, 0.5911040151]
    - [rooty, 0.1131192429, -0.009050277264, -0.009242248981, 0.04063015152]
    - [rooty_vel, 0.07178406947, 0.001677083084, 0.001017886395, 0.7205508695]
    - [rootz, 0.05667485428, 1.339682843, 1.343484257, 0.1554953627]
    - [thigh_joint_vel, 0.04382542791, -0.2045123459, -0.1344188237, 1.640199688]
    - [leg_joint, 0.04212391728, -0.05136836193, -0.0482626668, 0.07425967665]
    - [rootz_vel, 0.03611503889, -0.07190447306, -0.02115899795, 1.468993206]
    - [leg_joint_vel, 0.03335663783, -0.04760003132, -0.02224203349, 1.668142059]
    - [foot_joint_vel, 0.02184591274, 0.1000758131, 0.1023805795, 5.888049296]
    - [foot_joint, 0.01433744115, 0.1406541498, 0.1352502985, 0.5762388584]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
wall_s: 11.0161672
evaluated_run:
  directory: hopper_s6000_noinduction_seed1
  state: done
  completed_iterations: 75

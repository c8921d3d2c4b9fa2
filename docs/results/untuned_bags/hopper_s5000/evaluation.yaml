# treward evaluate --reward runs/hopper_s5000/reward.yaml --policy runs/hopper_s5000/policy.bin --bag bags/hopper_s5000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 1.651*foot_joint - 0.05027*rootz_vel - 105.4*foot_joint*rootz_vel + 351*rootz + 302.1*rootx_vel + 2.957*rootz*foot_joint + 500.5*rootz*rootx_vel + 8.257*foot_joint*rootx_vel + 14.19*rootz*foot_joint*rootx_vel + 0.08044*rootz*rootz_vel - 205.5*rootz*foot_joint*rootz_vel + 179.4*rootz^2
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
  policy_file: runs/hopper_s5000/policy.bin
  pooled:
    episodes: 30
    return_mean: 2796.037691
    return_std: 37.75366855
    mean_x_velocity: 1.7967587
    mean_length: 1000
  std_of_seed_means: 4.118704693
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2793.067541
        return_std: 47.19690677
        mean_x_velocity: 1.793785805
        mean_length: 1000
        returns: [2789.711357, 2806.780323, 2803.891589, 2844.92611, 2819.158886, 2677.318963, 2856.409075, 2786.038608, 2760.146856, 2786.293639]
        x_velocities: [1.790426339, 1.807484744, 1.804611676, 1.845605749, 1.819884102, 1.678077069, 1.857128449, 1.786730937, 1.76087161, 1.787037381]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2801.862035
        return_std: 20.77654288
        mean_x_velocity: 1.802583032
        mean_length: 1000
        returns: [2797.902148, 2810.804616, 2836.944702, 2800.308839, 2793.126749, 2808.433204, 2829.57713, 2793.671472, 2789.291627, 2758.559859]
        x_velocities: [1.798638508, 1.811531403, 1.837640735, 1.801002273, 1.793863016, 1.809157432, 1.830288329, 1.794396432, 1.790029754, 1.759282442]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2793.183499
        return_std: 39.57163807
        mean_x_velocity: 1.793907262
        mean_length: 1000
        returns: [2810.267548, 2847.577168, 2809.168371, 2862.815522, 2757.597596, 2791.700503, 2768.849541, 2763.490559, 2794.710782, 2725.657399]
        x_velocities: [1.810994433, 1.848328476, 1.809857107, 1.863513723, 1.758329419, 1.792433576, 1.769574727, 1.764199455, 1.79544431, 1.726397394]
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
return_ratio: 1.004555873
learned_return_gap: -57382.72477
correlation:
  pearson: 0.9828892524
  pearson_without_learner: 0.9993657148
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 273201.6797, 615]
    - [expert_policy_rollouts, 2415.016147, 309660.2056, 694]
    - [expert_policy_rollouts, 3387.591443, 452961.431, 1000]
    - [expert_policy_rollouts, 2084.353348, 269818.5726, 609]
    - [expert_policy_rollouts, 3296.192459, 443857.0777, 1000]
    - [expert_policy_rollouts, 2962.441948, 384974.0896, 857]
    - [expert_policy_rollouts, 2101.138328, 272272.5692, 615]
    - [expert_policy_rollouts, 3376.881325, 451757.6221, 1000]
    - [expert_policy_rollouts, 1881.148712, 246248.2258, 558]
    - [expert_policy_rollouts, 1892.253901, 247400.7783, 561]
    - [expert_policy_rollouts, 3342.698954, 446719.8626, 1000]
    - [expert_policy_rollouts, 2858.172387, 372105.6177, 827]
    - [expert_policy_rollouts, 2063.049775, 266607.2173, 603]
    - [expert_policy_rollouts, 2754.524868, 360266.0623, 803]
    - [expert_policy_rollouts, 1902.00548, 248429.1395, 563]
    - [expert_policy_rollouts, 2355.665594, 305947.4963, 690]
    - [expert_policy_rollouts, 3411.334743, 449526.8214, 1000]
    - [expert_policy_rollouts, 3313.238531, 444650.4254, 1000]
    - [expert_policy_rollouts, 3347.450402, 448654.1013, 1000]
    - [expert_policy_rollouts, 2111.066679, 273904.771, 617]
    - [expert_policy_rollouts, 2801.170187, 366009.8671, 814]
    - [expert_policy_rollouts, 1902.301164, 248637.3793, 564]
    - [expert_policy_rollouts, 2198.966202, 285345.8705, 640]
    - [expert_policy_rollouts, 3354.748848, 449520.4021, 1000]
    - [expert_policy_rollouts, 3388.446619, 451626.8205, 1000]
    - [expert_policy_rollouts, 3355.262676, 448034.7989, 1000]
    - [expert_policy_rollouts, 2391.464557, 309376.3223, 693]
    - [expert_policy_rollouts, 2804.322816, 368214.6852, 819]
    - [expert_policy_rollouts, 2843.594141, 374142.6674, 830]
    - [expert_policy_rollouts, 1939.166559, 252739.0167, 573]
    - [expert_policy_rollouts, 3377.31092, 449888.3724, 1000]
    - [expert_policy_rollouts, 2817.246567, 370815.9245, 824]
    - [expert_policy_rollouts, 2829.605766, 372010.8009, 826]
    - [expert_policy_rollouts, 2195.366114, 285439.0168, 640]
    - [expert_policy_rollouts, 1964.933583, 256595.0303, 578]
    - [expert_policy_rollouts, 1925.718408, 251411.952, 570]
    - [expert_policy_rollouts, 3336.98401, 445373.9528, 1000]
    - [expert_policy_rollouts, 1969.879389, 257113.756, 578]
    - [expert_policy_rollouts, 3339.269664, 447843.0447, 1000]
    - [expert_policy_rollouts, 2613.449208, 333095.739, 744]
    - [expert_policy_rollouts, 2115.782163, 273533.8585, 614]
    - [expert_policy_rollouts, 3026.759532, 399101.0391, 886]
    - [expert_policy_rollouts, 1909.161281, 249432.5657, 564]
    - [expert_policy_rollouts, 3377.520915, 449265.5672, 1000]
    - [expert_policy_rollouts, 3404.78196, 452785.3881, 1000]
    - [expert_policy_rollouts, 1950.96442, 255280.2395, 575]
    - [expert_policy_rollouts, 1898.119469, 248166.5968, 562]
    - [expert_policy_rollouts, 1970.540393, 257416.6915, 582]
    - [expert_policy_rollouts, 3020.859916, 398146.1108, 884]
    - [expert_policy_rollouts, 3381.750612, 450448.4001, 1000]
    - [non_expert_demos, 558.366838, 62508.19306, 180]
    - [non_expert_demos, 557.0787072, 63393.02055, 180]
    - [non_expert_demos, 15.6423472, 4812.044178, 24]
    - [non_expert_demos, 527.9848692, 58869.34142, 178]
    - [non_expert_demos, 540.3953524, 61114.75628, 177]
    - [non_expert_demos, 543.17972, 60416.00906, 177]
    - [non_expert_demos, 559.9679228, 63890.99174, 182]
    - [non_expert_demos, 43.96688969, 12057.28791, 59]
    - [non_expert_demos, 42.8413408, 11511.97478, 56]
    - [non_expert_demos, 547.7904188, 60883.90162, 179]
    - [non_expert_demos, 563.8196168, 62810.62416, 182]
    - [non_expert_demos, 19.48650969, 5220.024539, 25]
    - [non_expert_demos, 537.3645969, 60504.94198, 178]
    - [non_expert_demos, 79.35987457, 19631.42805, 93]
    - [non_expert_demos, 45.9312946, 12190.65402, 59]
    - [non_expert_demos, 535.1978214, 58822.51103, 174]
    - [non_expert_demos, 545.975882, 60305.17233, 181]
    - [non_expert_demos, 534.6755372, 58863.02727, 176]
    - [non_expert_demos, 549.1254732, 61911.97931, 179]
    - [non_expert_demos, 562.0591166, 63017.73631, 181]
    - [learner_rollouts, 2763.47422, 419528.6917, 1000]
    - [learner_rollouts, 2767.417166, 419758.4959, 1000]
    - [learner_rollouts, 2747.796226, 416634.3806, 1000]
    - [learner_rollouts, 2753.933003, 416459.0907, 1000]
    - [learner_rollouts, 2746.381427, 417065.5216, 1000]
    - [learner_rollouts, 2817.569083, 425594.6168, 1000]
    - [learner_rollouts, 2832.256399, 425515.6862, 1000]
    - [learner_rollouts, 2768.298559, 418464.8199, 1000]
    - [learner_rollouts, 2837.338687, 427234.2517, 1000]
    - [learner_rollouts, 2814.946315, 424399.2846, 1000]
    - [learner_rollouts, 2835.536457, 429419.3078, 1000]
    - [learner_rollouts, 2853.715004, 430803.1893, 1000]
    - [learner_rollouts, 2741.084446, 417023.0038, 1000]
    - [learner_rollouts, 2804.728985, 424316.7163, 1000]
    - [learner_rollouts, 2760.294567, 417933.6364, 1000]
    - [learner_rollouts, 2744.57102, 417060.5489, 1000]
    - [learner_rollouts, 2847.764759, 428627.0081, 1000]
    - [learner_rollouts, 2754.896444, 417235.0123, 1000]
    - [learner_rollouts, 2838.514334, 428512.6056, 1000]
    - [learner_rollouts, 2836.743849, 428007.9865, 1000]
    - [learner_rollouts, 2777.933513, 420189.8393, 1000]
    - [learner_rollouts, 2808.239667, 424685.8032, 1000]
    - [learner_rollouts, 2786.84873, 421580.7664, 1000]
    - [learner_rollouts, 2770.856695, 419134.5113, 1000]
    - [learner_rollouts, 2838.999789, 429972.4047, 1000]
    - [learner_rollouts, 2810.381421, 424933.643, 1000]
    - [learner_rollouts, 2784.651359, 423915.1776, 1000]
    - [learner_rollouts, 2848.660108, 427684.499, 1000]
    - [learner_rollouts, 2795.580661, 422148.7861, 1000]
    - [learner_rollouts, 2783.231754, 420981.4709, 1000]
    - [learner_rollouts, 2738.709422, 416740.3879, 1000]
    - [learner_rollouts, 2796.308812, 421275.8382, 1000]
    - [learner_rollouts, 2813.075353, 426269.0185, 1000]
    - [learner_rollouts, 2793.276496, 423365.3328, 1000]
    - [learner_rollouts, 2815.599265, 428053.5073, 1000]
    - [learner_rollouts, 2870.642682, 432027.2939, 1000]
    - [learner_rollouts, 2776.807239, 418311.4657, 1000]
    - [learner_rollouts, 2756.373191, 417622.8418, 1000]
    - [learner_rollouts, 2790.192828, 421856.8858, 1000]
    - [learner_rollouts, 2768.338944, 418618.79, 1000]
    - [learner_rollouts, 2797.341178, 422245.7558, 1000]
    - [learner_rollouts, 2822.333012, 426313.1968, 1000]
    - [learner_rollouts, 2801.061425, 423454.0627, 1000]
    - [learner_rollouts, 2775.629124, 419188.6825, 1000]
    - [learner_rollouts, 2794.830576, 422227.7909, 1000]
    - [learner_rollouts, 2831.105379, 428277.2637, 1000]
    - [learner_rollouts, 2774.939912, 421057.4886, 1000]
    - [learner_rollouts, 2752.352821, 418298.6817, 1000]
    - [learner_rollouts, 2772.488098, 419227.2895, 1000]
    - [learner_rollouts, 2859.429061, 431325.2551, 1000]
    - [learner_rollouts, 2775.596692, 420616.0381, 1000]
    - [learner_rollouts, 2796.063757, 422783.5753, 1000]
    - [learner_rollouts, 2817.231817, 423411.8937, 1000]
    - [learner_rollouts, 2757.978026, 417113.1512, 1000]
    - [learner_rollouts, 2827.737812, 427441.4218, 1000]
    - [learner_rollouts, 2778.882815, 421509.0055, 1000]
    - [learner_rollouts, 2772.52593, 421353.0195, 1000]
    - [learner_rollouts, 2849.991827, 427488.315, 1000]
    - [learner_rollouts, 2783.99538, 421019.2712, 1000]
    - [learner_rollouts, 2897.705145, 436101.3372, 1000]
    - [learner_rollouts, 2774.173692, 420495.6508, 1000]
    - [learner_rollouts, 2764.137154, 418379.6702, 1000]
    - [learner_rollouts, 2804.275111, 423058.091, 1000]
    - [learner_rollouts, 2791.389787, 421306.2111, 1000]
    - [learner_rollouts, 2758.580351, 418343.8992, 1000]
    - [learner_rollouts, 2758.910213, 418719.0685, 1000]
    - [learner_rollouts, 2815.527467, 423990.4965, 1000]
    - [learner_rollouts, 2778.055114, 419494.4594, 1000]
    - [learner_rollouts, 2855.725142, 430690.9181, 1000]
    - [learner_rollouts, 2818.94535, 424216.3618, 1000]
    - [learner_rollouts, 2820.314354, 425515.8217, 1000]
    - [learner_rollouts, 2754.482099, 418155.9569, 1000]
    - [learner_rollouts, 2789.063076, 420726.0853, 1000]
    - [learner_rollouts, 2746.465774, 418626.7754, 1000]
    - [learner_rollouts, 2874.210332, 430139.6769, 1000]
    - [learner_rollouts, 2762.917601, 416327.8468, 1000]
    - [learner_rollouts, 2742.60078, 414816.7929, 1000]
    - [learner_rollouts, 2849.058503, 428275.8288, 1000]
    - [learner_rollouts, 2833.900743, 426079.634, 1000]
    - [learner_rollouts, 2816.138279, 423379.4797, 1000]
wasserstein:
  w1: 0.3117567419
  w2: 0.3324657798
  states_per_set: 1000
  expert_states_available: 81940
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does
  summary: does what the demos do (its base covers 0.91 x the demos' distance per episode (rootx_vel 1.80, the demos' 2.40); episodes 1000 steps, the demos' 819; largest gap thigh_joint 1.37 spreads)
  largest_gap: 1.36928021
  largest_gap_state: thigh_joint
  mean_gap: 0.4875340656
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
  speed: 1.795775871
  progress_ratio: 0.9146757405
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [thigh_joint, 1.36928021, -0.2397085652, -0.4757335617, 0.1724879453]
    - [leg_joint, 1.126557703, -0.1347836814, -0.04922135353, 0.07622801413]
    - [rootx_vel, 0.9986839942, 1.795775871, 2.396012126, 0.6110080364]
    - [rooty, 0.6767005129, -0.03721370073, -0.01010078438, 0.04078325886]
    - [rootz, 0.4817014793, 1.416571531, 1.340876898, 0.1571401303]
    - [rooty_vel, 0.2386320093, -0.005443061309, -0.0005232633684, 0.7325824228]
    - [thigh_joint_vel, 0.1553042999, -0.01669262632, -0.1569568591, 1.652132984]
    - [foot_joint_vel, 0.1156324388, 0.1093057725, 0.1040752164, 5.896044156]
    - [leg_joint_vel, 0.1000351406, -0.0198550164, -0.03076444611, 1.693584705]
    - [foot_joint, 0.05865093502, 0.1267819007, 0.1344634875, 0.5770172589]
    - [rootz_vel, 0.04169599841, 0.01314808818, -0.03609514036, 1.46994877]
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
wall_s: 20.27653469
evaluated_run:
  directory: runs/hopper_s5000
  state: done
  completed_iterations: 75

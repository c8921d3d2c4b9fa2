# treward evaluate --reward hopper_bf16_s0_kept/reward_iter_075.yaml --policy hopper_bf16_s0_kept/policy_last.bin --bag runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 2.642*foot_joint + 0.493*rootz_vel - 103.7*foot_joint*rootz_vel + 388.5*rootz + 4.598*rootz*foot_joint + 0.836*rootz*rootz_vel - 198.5*rootz*foot_joint*rootz_vel + 289.8*rootx_vel + 474.6*rootz*rootx_vel + 8.044*foot_joint*rootx_vel + 13.67*rootz*foot_joint*rootx_vel + 190.3*rootz^2 - 373.9*thigh_joint*rootx_vel + 205*thigh_joint^2 + 381.7*rootz^2*rootx_vel + 48.92*rooty^2 - 221.3*thigh_joint^2*leg_joint - 241.2*rooty^2*thigh_joint - 229.8*rootz*thigh_joint - 129.9*thigh_joint^3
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
  policy_file: hopper_bf16_s0_kept/policy_last.bin
  pooled:
    episodes: 30
    return_mean: 2805.366513
    return_std: 35.76166414
    mean_x_velocity: 1.806228315
    mean_length: 1000
  std_of_seed_means: 2.559017749
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2808.886214
        return_std: 33.10095803
        mean_x_velocity: 1.809743411
        mean_length: 1000
        returns: [2741.984872, 2783.78236, 2823.14136, 2810.263426, 2806.428449, 2797.483915, 2795.944339, 2876.251276, 2817.766915, 2835.815227]
        x_velocities: [1.742846298, 1.784630398, 1.823978878, 1.811112145, 1.80733017, 1.798312936, 1.79678947, 1.877106791, 1.818650602, 1.83667642]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2802.877528
        return_std: 34.63061864
        mean_x_velocity: 1.803743499
        mean_length: 1000
        returns: [2725.327999, 2814.635731, 2814.61215, 2811.455114, 2807.945204, 2822.699957, 2840.998922, 2835.653563, 2804.348013, 2751.098624]
        x_velocities: [1.726223238, 1.815518444, 1.815454098, 1.812345387, 1.808821989, 1.823562392, 1.84184684, 1.836487516, 1.805205212, 1.751969876]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2804.335798
        return_std: 39.01398442
        mean_x_velocity: 1.805198034
        mean_length: 1000
        returns: [2744.105742, 2832.139525, 2837.553961, 2812.255429, 2819.971184, 2833.65298, 2863.740517, 2772.430974, 2744.919775, 2782.587892]
        x_velocities: [1.744986406, 1.832990804, 1.838413381, 1.813095113, 1.820833011, 1.834503877, 1.864612832, 1.773330203, 1.745773295, 1.783441416]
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
return_ratio: 0.9686105942
learned_return_gap: -11977.64188
correlation:
  pearson: 0.9967911483
  pearson_without_learner: 0.9997197349
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 345733.1542, 615]
    - [expert_policy_rollouts, 2415.016147, 393517.5923, 694]
    - [expert_policy_rollouts, 3387.591443, 559308.5075, 1000]
    - [expert_policy_rollouts, 2084.353348, 341375.1135, 609]
    - [expert_policy_rollouts, 3296.192459, 547876.0051, 1000]
    - [expert_policy_rollouts, 2962.441948, 484605.0748, 857]
    - [expert_policy_rollouts, 2101.138328, 344153.8116, 615]
    - [expert_policy_rollouts, 3376.881325, 557674.033, 1000]
    - [expert_policy_rollouts, 1881.148712, 312365.7755, 558]
    - [expert_policy_rollouts, 1892.253901, 313828.7889, 561]
    - [expert_policy_rollouts, 3342.698954, 551622.2626, 1000]
    - [expert_policy_rollouts, 2858.172387, 467970.6574, 827]
    - [expert_policy_rollouts, 2063.049775, 338250.9025, 603]
    - [expert_policy_rollouts, 2754.524868, 453810.9786, 803]
    - [expert_policy_rollouts, 1902.00548, 314268.7969, 563]
    - [expert_policy_rollouts, 2355.665594, 387218.9208, 690]
    - [expert_policy_rollouts, 3411.334743, 562619.6845, 1000]
    - [expert_policy_rollouts, 3313.238531, 548581.202, 1000]
    - [expert_policy_rollouts, 3347.450402, 554407.6512, 1000]
    - [expert_policy_rollouts, 2111.066679, 346249.5634, 617]
    - [expert_policy_rollouts, 2801.170187, 460212.2447, 814]
    - [expert_policy_rollouts, 1902.301164, 314867.1885, 564]
    - [expert_policy_rollouts, 2198.966202, 360955.888, 640]
    - [expert_policy_rollouts, 3354.748848, 556488.8161, 1000]
    - [expert_policy_rollouts, 3388.446619, 558852.3288, 1000]
    - [expert_policy_rollouts, 3355.262676, 553937.2692, 1000]
    - [expert_policy_rollouts, 2391.464557, 391976.6703, 693]
    - [expert_policy_rollouts, 2804.322816, 461524.963, 819]
    - [expert_policy_rollouts, 2843.594141, 467012.1827, 830]
    - [expert_policy_rollouts, 1939.166559, 319455.2038, 573]
    - [expert_policy_rollouts, 3377.31092, 555432.7056, 1000]
    - [expert_policy_rollouts, 2817.246567, 463979.4961, 824]
    - [expert_policy_rollouts, 2829.605766, 465094.5237, 826]
    - [expert_policy_rollouts, 2195.366114, 361059.9584, 640]
    - [expert_policy_rollouts, 1964.933583, 322995.2724, 578]
    - [expert_policy_rollouts, 1925.718408, 317460.7988, 570]
    - [expert_policy_rollouts, 3336.98401, 549976.7858, 1000]
    - [expert_policy_rollouts, 1969.879389, 323428.9917, 578]
    - [expert_policy_rollouts, 3339.269664, 554068.0785, 1000]
    - [expert_policy_rollouts, 2613.449208, 424691.9629, 744]
    - [expert_policy_rollouts, 2115.782163, 345906.233, 614]
    - [expert_policy_rollouts, 3026.759532, 501093.8776, 886]
    - [expert_policy_rollouts, 1909.161281, 315510.2679, 564]
    - [expert_policy_rollouts, 3377.520915, 554978.9841, 1000]
    - [expert_policy_rollouts, 3404.78196, 559379.3491, 1000]
    - [expert_policy_rollouts, 1950.96442, 321296.9807, 575]
    - [expert_policy_rollouts, 1898.119469, 314081.7965, 562]
    - [expert_policy_rollouts, 1970.540393, 323480.9377, 582]
    - [expert_policy_rollouts, 3020.859916, 501208.1677, 884]
    - [expert_policy_rollouts, 3381.750612, 555978.4342, 1000]
    - [non_expert_demos, 356.8176428, 55668.26369, 138]
    - [non_expert_demos, 524.5630916, 74777.01953, 175]
    - [non_expert_demos, 539.4126617, 77923.57405, 177]
    - [non_expert_demos, 16.02808935, 5256.118219, 23]
    - [non_expert_demos, 48.0373694, 15618.63336, 69]
    - [non_expert_demos, 548.4131757, 78089.92196, 178]
    - [non_expert_demos, 549.3959249, 78028.29312, 181]
    - [non_expert_demos, 624.7874542, 91939.91844, 207]
    - [non_expert_demos, 549.0829718, 78929.97943, 179]
    - [non_expert_demos, 552.783422, 78899.89221, 178]
    - [non_expert_demos, 19.10565975, 5660.993802, 24]
    - [non_expert_demos, 39.56042605, 12600.21286, 55]
    - [non_expert_demos, 557.0191899, 78926.60875, 180]
    - [non_expert_demos, 558.5926988, 79630.32158, 180]
    - [non_expert_demos, 502.0277962, 70421.72981, 167]
    - [non_expert_demos, 573.8676708, 79887.05624, 184]
    - [non_expert_demos, 349.484184, 52489.6435, 137]
    - [non_expert_demos, 358.5263713, 55551.16227, 140]
    - [non_expert_demos, 542.6291692, 77339.35072, 177]
    - [non_expert_demos, 553.5837508, 79000.83503, 178]
    - [learner_rollouts, 2842.624394, 492581.9058, 1000]
    - [learner_rollouts, 2827.147284, 490903.8425, 1000]
    - [learner_rollouts, 2779.01645, 484197.7999, 1000]
    - [learner_rollouts, 2846.996566, 492102.6689, 1000]
    - [learner_rollouts, 2831.914402, 492453.7211, 1000]
    - [learner_rollouts, 2798.494041, 488696.2681, 1000]
    - [learner_rollouts, 2798.576486, 489391.9982, 1000]
    - [learner_rollouts, 2775.841726, 486645.9465, 1000]
    - [learner_rollouts, 2801.117266, 486629.4202, 1000]
    - [learner_rollouts, 2802.237195, 488642.5718, 1000]
    - [learner_rollouts, 2748.628803, 480476.4238, 1000]
    - [learner_rollouts, 2775.994567, 487276.0197, 1000]
    - [learner_rollouts, 2840.036995, 490573.0851, 1000]
    - [learner_rollouts, 2807.234165, 487827.6144, 1000]
    - [learner_rollouts, 2865.481515, 495647.7193, 1000]
    - [learner_rollouts, 2792.049673, 486573.942, 1000]
    - [learner_rollouts, 2825.358213, 490774.5649, 1000]
    - [learner_rollouts, 2820.299519, 488500.8143, 1000]
    - [learner_rollouts, 2835.634101, 490716.0189, 1000]
    - [learner_rollouts, 2815.492003, 488921.0407, 1000]
    - [learner_rollouts, 2823.688521, 491049.7658, 1000]
    - [learner_rollouts, 2824.835055, 488855.1878, 1000]
    - [learner_rollouts, 2791.687666, 486265.2825, 1000]
    - [learner_rollouts, 2792.463909, 487516.4745, 1000]
    - [learner_rollouts, 2823.198295, 491534.8585, 1000]
    - [learner_rollouts, 2784.262504, 487245.6177, 1000]
    - [learner_rollouts, 2803.772211, 488243.5853, 1000]
    - [learner_rollouts, 2810.931028, 490076.7326, 1000]
    - [learner_rollouts, 2838.759068, 491090.2674, 1000]
    - [learner_rollouts, 2740.303042, 479833.9839, 1000]
    - [learner_rollouts, 2808.045768, 490595.8378, 1000]
    - [learner_rollouts, 2803.158569, 487362.6662, 1000]
    - [learner_rollouts, 2823.408378, 489530.6572, 1000]
    - [learner_rollouts, 2890.479368, 497259.5401, 1000]
    - [learner_rollouts, 2722.219954, 477743.1087, 1000]
    - [learner_rollouts, 2819.330801, 489377.1247, 1000]
    - [learner_rollouts, 2805.541794, 488182.6716, 1000]
    - [learner_rollouts, 2831.730229, 490345.6786, 1000]
    - [learner_rollouts, 2823.098714, 490633.342, 1000]
    - [learner_rollouts, 2827.225939, 489628.7537, 1000]
    - [learner_rollouts, 2683.83443, 476843.67, 1000]
    - [learner_rollouts, 2793.379678, 487078.7098, 1000]
    - [learner_rollouts, 2795.620802, 487024.5656, 1000]
    - [learner_rollouts, 2779.969458, 484161.0352, 1000]
    - [learner_rollouts, 2843.259135, 491266.7978, 1000]
    - [learner_rollouts, 2815.002688, 488863.7299, 1000]
    - [learner_rollouts, 2740.899085, 484065.8858, 1000]
    - [learner_rollouts, 2835.672494, 490812.8077, 1000]
    - [learner_rollouts, 2819.154961, 489359.7718, 1000]
    - [learner_rollouts, 2809.297423, 488112.8379, 1000]
    - [learner_rollouts, 2797.278384, 488816.4476, 1000]
    - [learner_rollouts, 2829.505008, 489503.7869, 1000]
    - [learner_rollouts, 2796.865875, 487011.2769, 1000]
    - [learner_rollouts, 2817.252132, 488211.2793, 1000]
    - [learner_rollouts, 2815.283717, 489038.7121, 1000]
    - [learner_rollouts, 2803.993636, 487062.6512, 1000]
    - [learner_rollouts, 2774.448356, 487418.5138, 1000]
    - [learner_rollouts, 2810.251649, 490138.1312, 1000]
    - [learner_rollouts, 2844.705983, 491549.7071, 1000]
    - [learner_rollouts, 2836.075281, 493057.7586, 1000]
    - [learner_rollouts, 2800.051242, 486702.3717, 1000]
    - [learner_rollouts, 2824.819718, 489710.3458, 1000]
    - [learner_rollouts, 2816.866137, 489639.1427, 1000]
    - [learner_rollouts, 2818.99754, 489260.4619, 1000]
    - [learner_rollouts, 2816.226841, 489503.5248, 1000]
    - [learner_rollouts, 2824.718862, 491802.8225, 1000]
    - [learner_rollouts, 2790.227078, 485581.9452, 1000]
    - [learner_rollouts, 2752.387031, 481094.9043, 1000]
    - [learner_rollouts, 2736.099772, 478607.2103, 1000]
    - [learner_rollouts, 2742.740545, 479857.3746, 1000]
    - [learner_rollouts, 2766.772156, 483054.5422, 1000]
    - [learner_rollouts, 2785.841395, 487242.3572, 1000]
    - [learner_rollouts, 2821.777157, 489736.0189, 1000]
    - [learner_rollouts, 2781.736844, 484037.914, 1000]
    - [learner_rollouts, 2841.385241, 491084.754, 1000]
    - [learner_rollouts, 2817.075017, 489110.3492, 1000]
    - [learner_rollouts, 2825.582779, 490872.7122, 1000]
    - [learner_rollouts, 2849.266888, 494071.3509, 1000]
    - [learner_rollouts, 2762.642777, 481042.984, 1000]
    - [learner_rollouts, 2830.596383, 491110.4667, 1000]
wasserstein:
  w1: 0.310094364
  w2: 0.3357536401
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does
  summary: does what the demos do (its base covers 0.88 x the demos' distance per episode (rootx_vel 1.81, the demos' 2.39); episodes 1000 steps, the demos' 854; largest gap thigh_joint 1.35 spreads)
  largest_gap: 1.346163215
  largest_gap_state: thigh_joint
  mean_gap: 0.3972793365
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
  speed: 1.805363412
  progress_ratio: 0.884343942
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [thigh_joint, 1.346163215, -0.2493061437, -0.4693879384, 0.1635015769]
    - [rootx_vel, 0.9982065238, 1.805363412, 2.389922755, 0.5956471146]
    - [leg_joint, 0.4728875751, -0.08322190791, -0.04939407617, 0.07530304225]
    - [rooty, 0.3556088036, -0.0240919541, -0.009687211303, 0.04098279319]
    - [rootz, 0.3316747829, 1.394924163, 1.34340452, 0.1553318067]
    - [leg_joint_vel, 0.2326488384, -0.01541264986, -0.02706104889, 1.684594686]
    - [thigh_joint_vel, 0.1728843689, -0.02615870629, -0.1344069042, 1.646463046]
    - [foot_joint_vel, 0.1628080133, 0.08531655987, 0.1008727531, 5.888193858]
    - [rooty_vel, 0.1505152506, -0.002676945303, -0.0006983582363, 0.7271889614]
    - [foot_joint, 0.1028035248, 0.08241327887, 0.1365215292, 0.5765529564]
    - [rootz_vel, 0.04387180463, 0.04147737656, -0.02040184712, 1.469979923]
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
wall_s: 19.2201173

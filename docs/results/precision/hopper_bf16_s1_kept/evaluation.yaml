# treward evaluate --reward hopper_bf16_s1_kept/reward.yaml --policy hopper_bf16_s1_kept/policy.bin --bag runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 1.686*foot_joint + 0.3414*rootz_vel - 104.4*foot_joint*rootz_vel + 293.8*rootz + 3.264*rootz*foot_joint + 0.6906*rootz*rootz_vel - 201.7*rootz*foot_joint*rootz_vel + 277.5*rootx_vel + 456.4*rootz*rootx_vel + 8.323*foot_joint*rootx_vel + 14.4*rootz*foot_joint*rootx_vel + 155.8*rootz^2 + 102.5*rootz_vel*leg_joint_vel*foot_joint_vel + 610.6*rootz*rootx_vel^2 - 298.1*thigh_joint*rootx_vel + 59.28*rooty^2 - 254.8*rooty^2*thigh_joint + 85.84*rootx_vel*foot_joint_vel^2 + 77.4*foot_joint^2*rootx_vel + 48.84*rootz_vel^2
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
  policy_file: hopper_bf16_s1_kept/policy.bin
  pooled:
    episodes: 30
    return_mean: 3069.539843
    return_std: 16.76287826
    mean_x_velocity: 2.07042096
    mean_length: 1000
  std_of_seed_means: 4.422096339
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3069.998581
        return_std: 11.99154339
        mean_x_velocity: 2.070881425
        mean_length: 1000
        returns: [3080.105457, 3079.057439, 3077.578221, 3067.028271, 3063.508537, 3042.238, 3076.854854, 3077.950334, 3056.538741, 3079.125953]
        x_velocities: [2.080989834, 2.079943477, 2.078453991, 2.067912783, 2.064376176, 2.043136278, 2.077745078, 2.078838797, 2.057429319, 2.079988519]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3074.711824
        return_std: 18.53303846
        mean_x_velocity: 2.07558956
        mean_length: 1000
        returns: [3056.05166, 3054.170473, 3081.909829, 3071.481225, 3095.545518, 3062.537816, 3094.561296, 3074.646766, 3106.417877, 3049.795777]
        x_velocities: [2.056939062, 2.055028538, 2.082785875, 2.072355242, 2.096425087, 2.063428304, 2.09542127, 2.075533725, 2.107300272, 2.050678222]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3063.909125
        return_std: 17.23504648
        mean_x_velocity: 2.064791896
        mean_length: 1000
        returns: [3049.984973, 3074.437054, 3066.906279, 3078.965562, 3077.420512, 3084.366067, 3035.497574, 3079.795635, 3038.184175, 3053.53342]
        x_velocities: [2.0508677, 2.075318305, 2.067766475, 2.079859866, 2.078286688, 2.085252108, 2.036386839, 2.08067427, 2.039085118, 2.054421589]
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
return_ratio: 1.05982188
learned_return_gap: -31502.19021
correlation:
  pearson: 0.9995845938
  pearson_without_learner: 0.9997388638
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 278857.6516, 615]
    - [expert_policy_rollouts, 2415.016147, 318444.1603, 694]
    - [expert_policy_rollouts, 3387.591443, 455299.8053, 1000]
    - [expert_policy_rollouts, 2084.353348, 275330.2253, 609]
    - [expert_policy_rollouts, 3296.192459, 443877.7886, 1000]
    - [expert_policy_rollouts, 2962.441948, 391683.5266, 857]
    - [expert_policy_rollouts, 2101.138328, 277624.1031, 615]
    - [expert_policy_rollouts, 3376.881325, 453855.3633, 1000]
    - [expert_policy_rollouts, 1881.148712, 251565.3995, 558]
    - [expert_policy_rollouts, 1892.253901, 252675.4356, 561]
    - [expert_policy_rollouts, 3342.698954, 447367.6179, 1000]
    - [expert_policy_rollouts, 2858.172387, 378631.491, 827]
    - [expert_policy_rollouts, 2063.049775, 272348.2888, 603]
    - [expert_policy_rollouts, 2754.524868, 366683.7238, 803]
    - [expert_policy_rollouts, 1902.00548, 253315.4964, 563]
    - [expert_policy_rollouts, 2355.665594, 311759.8968, 690]
    - [expert_policy_rollouts, 3411.334743, 455281.241, 1000]
    - [expert_policy_rollouts, 3313.238531, 445010.4705, 1000]
    - [expert_policy_rollouts, 3347.450402, 449771.4606, 1000]
    - [expert_policy_rollouts, 2111.066679, 279367.319, 617]
    - [expert_policy_rollouts, 2801.170187, 372398.7703, 814]
    - [expert_policy_rollouts, 1902.301164, 253582.2568, 564]
    - [expert_policy_rollouts, 2198.966202, 291719.3999, 640]
    - [expert_policy_rollouts, 3354.748848, 450838.6478, 1000]
    - [expert_policy_rollouts, 3388.446619, 454219.6577, 1000]
    - [expert_policy_rollouts, 3355.262676, 449113.5813, 1000]
    - [expert_policy_rollouts, 2391.464557, 316499.441, 693]
    - [expert_policy_rollouts, 2804.322816, 373790.5392, 819]
    - [expert_policy_rollouts, 2843.594141, 379241.7038, 830]
    - [expert_policy_rollouts, 1939.166559, 257644.9841, 573]
    - [expert_policy_rollouts, 3377.31092, 451427.2934, 1000]
    - [expert_policy_rollouts, 2817.246567, 376025.0018, 824]
    - [expert_policy_rollouts, 2829.605766, 377140.3316, 826]
    - [expert_policy_rollouts, 2195.366114, 291636.5393, 640]
    - [expert_policy_rollouts, 1964.933583, 261097.2644, 578]
    - [expert_policy_rollouts, 1925.718408, 256153.7583, 570]
    - [expert_policy_rollouts, 3336.98401, 445879.2767, 1000]
    - [expert_policy_rollouts, 1969.879389, 261553.466, 578]
    - [expert_policy_rollouts, 3339.269664, 448734.279, 1000]
    - [expert_policy_rollouts, 2613.449208, 343067.6035, 744]
    - [expert_policy_rollouts, 2115.782163, 279405.4759, 614]
    - [expert_policy_rollouts, 3026.759532, 405163.258, 886]
    - [expert_policy_rollouts, 1909.161281, 254518.5114, 564]
    - [expert_policy_rollouts, 3377.520915, 450981.0207, 1000]
    - [expert_policy_rollouts, 3404.78196, 455341.8039, 1000]
    - [expert_policy_rollouts, 1950.96442, 259687.371, 575]
    - [expert_policy_rollouts, 1898.119469, 253088.2169, 562]
    - [expert_policy_rollouts, 1970.540393, 261581.0559, 582]
    - [expert_policy_rollouts, 3020.859916, 404804.9667, 884]
    - [expert_policy_rollouts, 3381.750612, 452115.402, 1000]
    - [non_expert_demos, 356.8176428, 42689.22512, 138]
    - [non_expert_demos, 524.5630916, 59798.08979, 175]
    - [non_expert_demos, 539.4126617, 62621.15877, 177]
    - [non_expert_demos, 16.02808935, 4104.755334, 23]
    - [non_expert_demos, 48.0373694, 12202.51253, 69]
    - [non_expert_demos, 548.4131757, 62988.05939, 178]
    - [non_expert_demos, 549.3959249, 62502.37764, 181]
    - [non_expert_demos, 624.7874542, 73803.95454, 207]
    - [non_expert_demos, 549.0829718, 63697.57342, 179]
    - [non_expert_demos, 552.783422, 63803.35262, 178]
    - [non_expert_demos, 19.10565975, 4412.132375, 24]
    - [non_expert_demos, 39.56042605, 9859.148645, 55]
    - [non_expert_demos, 557.0191899, 64262.47054, 180]
    - [non_expert_demos, 558.5926988, 64247.80716, 180]
    - [non_expert_demos, 502.0277962, 56865.90208, 167]
    - [non_expert_demos, 573.8676708, 64919.43244, 184]
    - [non_expert_demos, 349.484184, 41133.04272, 137]
    - [non_expert_demos, 358.5263713, 42864.86426, 140]
    - [non_expert_demos, 542.6291692, 62728.03612, 177]
    - [non_expert_demos, 553.5837508, 63886.17582, 178]
    - [learner_rollouts, 3064.175831, 416592.1907, 1000]
    - [learner_rollouts, 3082.137008, 418468.1373, 1000]
    - [learner_rollouts, 3077.256282, 418245.1015, 1000]
    - [learner_rollouts, 3066.654283, 416623.2184, 1000]
    - [learner_rollouts, 3112.89579, 422828.8273, 1000]
    - [learner_rollouts, 3078.049354, 418582.9447, 1000]
    - [learner_rollouts, 3067.04681, 416476.1702, 1000]
    - [learner_rollouts, 3063.499563, 416476.1216, 1000]
    - [learner_rollouts, 3102.944764, 421665.7799, 1000]
    - [learner_rollouts, 3072.44537, 417496.8821, 1000]
    - [learner_rollouts, 3064.042488, 415690.1584, 1000]
    - [learner_rollouts, 3048.210128, 414845.5529, 1000]
    - [learner_rollouts, 3093.387704, 420180.5787, 1000]
    - [learner_rollouts, 3044.276499, 413760.9086, 1000]
    - [learner_rollouts, 3071.961747, 418046.3426, 1000]
    - [learner_rollouts, 3060.04213, 416364.4657, 1000]
    - [learner_rollouts, 3070.261098, 416689.8095, 1000]
    - [learner_rollouts, 3075.026801, 417546.8237, 1000]
    - [learner_rollouts, 3061.471499, 416015.5799, 1000]
    - [learner_rollouts, 3055.463591, 414222.1231, 1000]
    - [learner_rollouts, 3057.085737, 415616.6794, 1000]
    - [learner_rollouts, 3099.229904, 421023.9807, 1000]
    - [learner_rollouts, 3063.259126, 415392.3687, 1000]
    - [learner_rollouts, 3055.728495, 413497.5243, 1000]
    - [learner_rollouts, 3042.453181, 412617.3778, 1000]
    - [learner_rollouts, 3073.265879, 418315.8823, 1000]
    - [learner_rollouts, 3083.507286, 418112.3418, 1000]
    - [learner_rollouts, 3094.281302, 420383.3975, 1000]
    - [learner_rollouts, 3071.677453, 417042.9002, 1000]
    - [learner_rollouts, 3069.740565, 416639.4848, 1000]
    - [learner_rollouts, 3062.635033, 415893.0671, 1000]
    - [learner_rollouts, 3089.796482, 419923.5593, 1000]
    - [learner_rollouts, 3049.931574, 414687.9102, 1000]
    - [learner_rollouts, 3085.443029, 419484.1768, 1000]
    - [learner_rollouts, 3069.273037, 417611.9043, 1000]
    - [learner_rollouts, 3067.313822, 416552.1842, 1000]
    - [learner_rollouts, 3109.913491, 422822.8933, 1000]
    - [learner_rollouts, 3065.877561, 416382.4595, 1000]
    - [learner_rollouts, 3062.33366, 414494.7847, 1000]
    - [learner_rollouts, 3049.870761, 412399.1719, 1000]
    - [learner_rollouts, 3050.768523, 414435.8961, 1000]
    - [learner_rollouts, 3052.145791, 414305.9371, 1000]
    - [learner_rollouts, 3078.915604, 417851.9807, 1000]
    - [learner_rollouts, 3067.371114, 416946.5319, 1000]
    - [learner_rollouts, 3060.75253, 416357.3061, 1000]
    - [learner_rollouts, 3054.119178, 414593.4956, 1000]
    - [learner_rollouts, 3055.812801, 413454.1211, 1000]
    - [learner_rollouts, 3080.99366, 417967.6211, 1000]
    - [learner_rollouts, 3077.631212, 417986.3888, 1000]
    - [learner_rollouts, 3101.678388, 421526.2733, 1000]
    - [learner_rollouts, 3099.836501, 421352.2926, 1000]
    - [learner_rollouts, 3063.300887, 416005.2451, 1000]
    - [learner_rollouts, 3051.384329, 415067.448, 1000]
    - [learner_rollouts, 3062.634259, 416463.2891, 1000]
    - [learner_rollouts, 3043.611506, 413563.3301, 1000]
    - [learner_rollouts, 3061.590705, 416342.8302, 1000]
    - [learner_rollouts, 3059.03165, 415183.4253, 1000]
    - [learner_rollouts, 3101.533936, 421930.947, 1000]
    - [learner_rollouts, 3049.693713, 413776.6638, 1000]
    - [learner_rollouts, 3058.277969, 416020.0542, 1000]
    - [learner_rollouts, 3078.081359, 418415.0737, 1000]
    - [learner_rollouts, 3067.624743, 416035.8686, 1000]
    - [learner_rollouts, 3051.690159, 414759.3764, 1000]
    - [learner_rollouts, 3103.723539, 421785.4742, 1000]
    - [learner_rollouts, 3098.632453, 420444.9919, 1000]
    - [learner_rollouts, 3074.26224, 418163.0537, 1000]
    - [learner_rollouts, 3054.667193, 414168.609, 1000]
    - [learner_rollouts, 3066.109696, 416551.0629, 1000]
    - [learner_rollouts, 3099.80515, 420107.0524, 1000]
    - [learner_rollouts, 3044.685049, 413414.4367, 1000]
    - [learner_rollouts, 3095.6387, 420487.3594, 1000]
    - [learner_rollouts, 3061.202419, 415103.5127, 1000]
    - [learner_rollouts, 3052.422796, 414888.1195, 1000]
    - [learner_rollouts, 3059.881176, 415513.2911, 1000]
    - [learner_rollouts, 3049.042553, 413632.5124, 1000]
    - [learner_rollouts, 3064.517531, 415703.697, 1000]
    - [learner_rollouts, 3072.272214, 417232.7209, 1000]
    - [learner_rollouts, 3082.488346, 418439.8727, 1000]
    - [learner_rollouts, 3060.495261, 415208.9489, 1000]
    - [learner_rollouts, 3100.557349, 422072.7532, 1000]
wasserstein:
  w1: 0.2606258496
  w2: 0.2855691851
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does
  summary: does what the demos do (its base covers 1.01 x the demos' distance per episode (rootx_vel 2.07, the demos' 2.39); episodes 1000 steps, the demos' 854; largest gap thigh_joint 1.05 spreads)
  largest_gap: 1.048933198
  largest_gap_state: thigh_joint
  mean_gap: 0.3088200811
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
  speed: 2.069220975
  progress_ratio: 1.013592622
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [thigh_joint, 1.048933198, -0.2989937831, -0.4693879384, 0.1635015769]
    - [leg_joint, 0.7505859383, -0.1056761146, -0.04939407617, 0.07530304225]
    - [rootx_vel, 0.553687893, 2.069220975, 2.389922755, 0.5956471146]
    - [rooty, 0.2466781333, -0.0136885936, -0.009687211303, 0.04098279319]
    - [rootz, 0.2069228729, 1.375546212, 1.34340452, 0.1553318067]
    - [leg_joint_vel, 0.1825203348, -0.02712949266, -0.02706104889, 1.684594686]
    - [foot_joint_vel, 0.1040155388, -0.02569046568, 0.1008727531, 5.888193858]
    - [thigh_joint_vel, 0.1026002217, -0.03786829827, -0.1344069042, 1.646463046]
    - [rooty_vel, 0.09584813472, -0.002208474222, -0.0006983582363, 0.7271889614]
    - [foot_joint, 0.06212484168, 0.1416371377, 0.1365215292, 0.5765529564]
    - [rootz_vel, 0.04310378587, 0.02425107402, -0.02040184712, 1.469979923]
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
wall_s: 12.89146561
evaluated_run:
  directory: hopper_bf16_s1_kept
  state: done
  completed_iterations: 75

# treward evaluate --reward hopper_bf16_s1_kept/reward_iter_075.yaml --policy hopper_bf16_s1_kept/policy_last.bin --bag runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 1.647*foot_joint + 0.1585*rootz_vel - 102.2*foot_joint*rootz_vel + 272*rootz + 3.231*rootz*foot_joint + 0.3933*rootz*rootz_vel - 196.6*rootz*foot_joint*rootz_vel + 276.1*rootx_vel + 452.8*rootz*rootx_vel + 8.098*foot_joint*rootx_vel + 14.14*rootz*foot_joint*rootx_vel + 144*rootz^2 + 97.5*rootz_vel*leg_joint_vel*foot_joint_vel + 617.8*rootz*rootx_vel^2 - 318.4*thigh_joint*rootx_vel + 68.18*rooty^2 - 286.2*rooty^2*thigh_joint + 88.23*rootx_vel*foot_joint_vel^2 + 79.05*foot_joint^2*rootx_vel + 45.62*rootz_vel^2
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
  policy_file: hopper_bf16_s1_kept/policy_last.bin
  pooled:
    episodes: 30
    return_mean: 3146.658263
    return_std: 14.72038596
    mean_x_velocity: 2.147569276
    mean_length: 1000
  std_of_seed_means: 2.065316388
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3149.300882
        return_std: 16.0411499
        mean_x_velocity: 2.150207599
        mean_length: 1000
        returns: [3156.39355, 3119.635499, 3175.683679, 3152.194929, 3149.77341, 3163.26388, 3153.726984, 3153.3045, 3122.887896, 3146.144496]
        x_velocities: [2.157278518, 2.120592493, 2.176601308, 2.15306271, 2.150678981, 2.164135194, 2.154622986, 2.154198618, 2.123855822, 2.147049365]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3144.259586
        return_std: 14.12034795
        mean_x_velocity: 2.145173687
        mean_length: 1000
        returns: [3154.722576, 3159.622412, 3168.463638, 3153.794363, 3138.913867, 3131.040845, 3123.726313, 3144.200342, 3142.375503, 3125.736002]
        x_velocities: [2.155618114, 2.160533052, 2.169350911, 2.154696753, 2.139823492, 2.131968516, 2.124641809, 2.145123523, 2.143298462, 2.126682238]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3146.414319
        return_std: 13.43763285
        mean_x_velocity: 2.147326543
        mean_length: 1000
        returns: [3121.549033, 3134.664863, 3152.008639, 3135.287778, 3159.485039, 3168.472465, 3145.187004, 3137.460662, 3156.922699, 3153.105013]
        x_velocities: [2.122508107, 2.135585583, 2.152905522, 2.136230852, 2.160347895, 2.169352024, 2.146088491, 2.138399863, 2.15783826, 2.154008828]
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
return_ratio: 1.086448603
learned_return_gap: -36756.43798
correlation:
  pearson: 0.9997886021
  pearson_without_learner: 0.9997587033
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 269809.6528, 615]
    - [expert_policy_rollouts, 2415.016147, 308423.302, 694]
    - [expert_policy_rollouts, 3387.591443, 439696.5522, 1000]
    - [expert_policy_rollouts, 2084.353348, 266371.9654, 609]
    - [expert_policy_rollouts, 3296.192459, 428404.5144, 1000]
    - [expert_policy_rollouts, 2962.441948, 378841.7644, 857]
    - [expert_policy_rollouts, 2101.138328, 268576.6678, 615]
    - [expert_policy_rollouts, 3376.881325, 438273.2832, 1000]
    - [expert_policy_rollouts, 1881.148712, 243441.4237, 558]
    - [expert_policy_rollouts, 1892.253901, 244499.1814, 561]
    - [expert_policy_rollouts, 3342.698954, 431842.2184, 1000]
    - [expert_policy_rollouts, 2858.172387, 366201.7066, 827]
    - [expert_policy_rollouts, 2063.049775, 263522.5536, 603]
    - [expert_policy_rollouts, 2754.524868, 354692.5902, 803]
    - [expert_policy_rollouts, 1902.00548, 245047.3436, 563]
    - [expert_policy_rollouts, 2355.665594, 301588.628, 690]
    - [expert_policy_rollouts, 3411.334743, 440094.211, 1000]
    - [expert_policy_rollouts, 3313.238531, 429550.3752, 1000]
    - [expert_policy_rollouts, 3347.450402, 434214.4873, 1000]
    - [expert_policy_rollouts, 2111.066679, 270276.4629, 617]
    - [expert_policy_rollouts, 2801.170187, 360175.6417, 814]
    - [expert_policy_rollouts, 1902.301164, 245316.2991, 564]
    - [expert_policy_rollouts, 2198.966202, 282311.7122, 640]
    - [expert_policy_rollouts, 3354.748848, 435256.9308, 1000]
    - [expert_policy_rollouts, 3388.446619, 438687.3179, 1000]
    - [expert_policy_rollouts, 3355.262676, 433565.9537, 1000]
    - [expert_policy_rollouts, 2391.464557, 306323.8989, 693]
    - [expert_policy_rollouts, 2804.322816, 361407.0798, 819]
    - [expert_policy_rollouts, 2843.594141, 366597.0716, 830]
    - [expert_policy_rollouts, 1939.166559, 249222.6085, 573]
    - [expert_policy_rollouts, 3377.31092, 435873.5854, 1000]
    - [expert_policy_rollouts, 2817.246567, 363505.7846, 824]
    - [expert_policy_rollouts, 2829.605766, 364568.6906, 826]
    - [expert_policy_rollouts, 2195.366114, 282206.2858, 640]
    - [expert_policy_rollouts, 1964.933583, 252487.1081, 578]
    - [expert_policy_rollouts, 1925.718408, 247760.4515, 570]
    - [expert_policy_rollouts, 3336.98401, 430378.7291, 1000]
    - [expert_policy_rollouts, 1969.879389, 252913.7442, 578]
    - [expert_policy_rollouts, 3339.269664, 433167.3276, 1000]
    - [expert_policy_rollouts, 2613.449208, 332343.5293, 744]
    - [expert_policy_rollouts, 2115.782163, 270364.4732, 614]
    - [expert_policy_rollouts, 3026.759532, 391753.4467, 886]
    - [expert_policy_rollouts, 1909.161281, 246238.298, 564]
    - [expert_policy_rollouts, 3377.520915, 435471.6665, 1000]
    - [expert_policy_rollouts, 3404.78196, 439785.9235, 1000]
    - [expert_policy_rollouts, 1950.96442, 251112.3432, 575]
    - [expert_policy_rollouts, 1898.119469, 244830.5873, 562]
    - [expert_policy_rollouts, 1970.540393, 252904.1164, 582]
    - [expert_policy_rollouts, 3020.859916, 391510.6471, 884]
    - [expert_policy_rollouts, 3381.750612, 436556.5374, 1000]
    - [non_expert_demos, 356.8176428, 41279.80124, 138]
    - [non_expert_demos, 524.5630916, 58088.71377, 175]
    - [non_expert_demos, 539.4126617, 60683.88006, 177]
    - [non_expert_demos, 16.02808935, 3812.909738, 23]
    - [non_expert_demos, 48.0373694, 11325.46197, 69]
    - [non_expert_demos, 548.4131757, 61035.67262, 178]
    - [non_expert_demos, 549.3959249, 60659.79218, 181]
    - [non_expert_demos, 624.7874542, 71502.73796, 207]
    - [non_expert_demos, 549.0829718, 61714.42713, 179]
    - [non_expert_demos, 552.783422, 61834.99997, 178]
    - [non_expert_demos, 19.10565975, 4102.58101, 24]
    - [non_expert_demos, 39.56042605, 9173.053279, 55]
    - [non_expert_demos, 557.0191899, 62226.07292, 180]
    - [non_expert_demos, 558.5926988, 62278.85009, 180]
    - [non_expert_demos, 502.0277962, 55104.06981, 167]
    - [non_expert_demos, 573.8676708, 63030.98323, 184]
    - [non_expert_demos, 349.484184, 39833.23395, 137]
    - [non_expert_demos, 358.5263713, 41427.10144, 140]
    - [non_expert_demos, 542.6291692, 60740.81516, 177]
    - [non_expert_demos, 553.5837508, 61908.6849, 178]
    - [learner_rollouts, 3173.673444, 411475.3583, 1000]
    - [learner_rollouts, 3171.617957, 411001.3542, 1000]
    - [learner_rollouts, 3131.077723, 406893.3178, 1000]
    - [learner_rollouts, 3113.051724, 404884.1871, 1000]
    - [learner_rollouts, 3173.468236, 411913.6427, 1000]
    - [learner_rollouts, 3158.062099, 410515.0626, 1000]
    - [learner_rollouts, 3146.364635, 408641.2376, 1000]
    - [learner_rollouts, 3157.71279, 410268.0048, 1000]
    - [learner_rollouts, 3175.402887, 411332.4531, 1000]
    - [learner_rollouts, 3138.716618, 408396.8232, 1000]
    - [learner_rollouts, 3165.880343, 410619.3167, 1000]
    - [learner_rollouts, 3125.261474, 407106.4002, 1000]
    - [learner_rollouts, 3117.473124, 406475.8841, 1000]
    - [learner_rollouts, 3133.408851, 407607.3652, 1000]
    - [learner_rollouts, 3130.553145, 408097.8728, 1000]
    - [learner_rollouts, 3158.637257, 410152.9774, 1000]
    - [learner_rollouts, 3160.29095, 410527.1661, 1000]
    - [learner_rollouts, 3123.662724, 407429.1388, 1000]
    - [learner_rollouts, 3152.308079, 409552.8815, 1000]
    - [learner_rollouts, 3176.05122, 412014.336, 1000]
    - [learner_rollouts, 3168.988676, 411890.3582, 1000]
    - [learner_rollouts, 3166.873723, 411859.441, 1000]
    - [learner_rollouts, 3175.049827, 412168.8, 1000]
    - [learner_rollouts, 3133.079833, 408211.1018, 1000]
    - [learner_rollouts, 3155.087531, 409507.5984, 1000]
    - [learner_rollouts, 3116.132785, 406586.2221, 1000]
    - [learner_rollouts, 3152.622455, 409345.0848, 1000]
    - [learner_rollouts, 3163.576179, 410976.1097, 1000]
    - [learner_rollouts, 3151.21515, 408946.4279, 1000]
    - [learner_rollouts, 3169.730863, 411316.8587, 1000]
    - [learner_rollouts, 3140.498867, 408174.1544, 1000]
    - [learner_rollouts, 3109.550663, 406080.2003, 1000]
    - [learner_rollouts, 3157.42772, 409924.2975, 1000]
    - [learner_rollouts, 3161.130879, 410777.6651, 1000]
    - [learner_rollouts, 3141.660757, 408608.4201, 1000]
    - [learner_rollouts, 3151.296267, 409953.4811, 1000]
    - [learner_rollouts, 3178.985211, 412031.8645, 1000]
    - [learner_rollouts, 3164.775559, 410540.9215, 1000]
    - [learner_rollouts, 3171.242189, 410968.2836, 1000]
    - [learner_rollouts, 3151.130696, 409757.161, 1000]
    - [learner_rollouts, 3149.429937, 409405.6425, 1000]
    - [learner_rollouts, 3163.593104, 410448.2089, 1000]
    - [learner_rollouts, 3169.183322, 411143.0687, 1000]
    - [learner_rollouts, 3165.719569, 411018.3741, 1000]
    - [learner_rollouts, 3153.967895, 409757.8515, 1000]
    - [learner_rollouts, 3142.906229, 408489.4192, 1000]
    - [learner_rollouts, 3154.031347, 409772.2778, 1000]
    - [learner_rollouts, 3167.629617, 410791.7373, 1000]
    - [learner_rollouts, 3125.471898, 407908.4673, 1000]
    - [learner_rollouts, 3147.011389, 409254.8775, 1000]
    - [learner_rollouts, 3135.152139, 408544.8628, 1000]
    - [learner_rollouts, 3121.707721, 407330.3808, 1000]
    - [learner_rollouts, 3131.417976, 407712.756, 1000]
    - [learner_rollouts, 3124.221522, 407812.791, 1000]
    - [learner_rollouts, 3120.443127, 407392.8484, 1000]
    - [learner_rollouts, 3120.246406, 406898.8959, 1000]
    - [learner_rollouts, 3137.533246, 407691.192, 1000]
    - [learner_rollouts, 3160.888989, 410412.1106, 1000]
    - [learner_rollouts, 3135.405127, 408355.5367, 1000]
    - [learner_rollouts, 3135.921196, 408013.9758, 1000]
    - [learner_rollouts, 3125.885356, 406756.8192, 1000]
    - [learner_rollouts, 3150.040115, 409705.8163, 1000]
    - [learner_rollouts, 3167.112945, 410625.0899, 1000]
    - [learner_rollouts, 3104.198, 405521.8016, 1000]
    - [learner_rollouts, 3146.754401, 409295.2705, 1000]
    - [learner_rollouts, 3138.44741, 408201.764, 1000]
    - [learner_rollouts, 3148.072075, 409478.2828, 1000]
    - [learner_rollouts, 3128.129621, 407487.0989, 1000]
    - [learner_rollouts, 3110.699, 404572.5774, 1000]
    - [learner_rollouts, 3120.738552, 407508.3331, 1000]
    - [learner_rollouts, 3112.032528, 406190.8189, 1000]
    - [learner_rollouts, 3169.066144, 410754.1952, 1000]
    - [learner_rollouts, 3168.587667, 411191.1886, 1000]
    - [learner_rollouts, 3099.667279, 404842.3076, 1000]
    - [learner_rollouts, 3148.587358, 409779.5262, 1000]
    - [learner_rollouts, 3104.402406, 406041.1273, 1000]
    - [learner_rollouts, 3167.995671, 411010.7783, 1000]
    - [learner_rollouts, 3127.051303, 407653.961, 1000]
    - [learner_rollouts, 3136.060195, 408542.687, 1000]
    - [learner_rollouts, 3126.651798, 407665.1943, 1000]
wasserstein:
  w1: 0.3055807219
  w2: 0.3269958338
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does
  summary: does what the demos do (its base covers 1.05 x the demos' distance per episode (rootx_vel 2.15, the demos' 2.39); episodes 1000 steps, the demos' 854; largest gap leg_joint 1.45 spreads)
  largest_gap: 1.450671309
  largest_gap_state: leg_joint
  mean_gap: 0.4117813312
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
  speed: 2.145896502
  progress_ratio: 1.051151563
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [leg_joint, 1.450671309, -0.1582772416, -0.04939407617, 0.07530304225]
    - [thigh_joint, 1.439050702, -0.2347236246, -0.4693879384, 0.1635015769]
    - [rootx_vel, 0.4216881567, 2.145896502, 2.389922755, 0.5956471146]
    - [rooty, 0.3011444711, -0.01013138852, -0.009687211303, 0.04098279319]
    - [rootz, 0.2743533734, 1.38600729, 1.34340452, 0.1553318067]
    - [leg_joint_vel, 0.1815094988, 0.0004831746635, -0.02706104889, 1.684594686]
    - [foot_joint_vel, 0.1393133669, 0.1193689621, 0.1008727531, 5.888193858]
    - [thigh_joint_vel, 0.1389046407, -0.0395436169, -0.1344069042, 1.646463046]
    - [rooty_vel, 0.09364222357, -0.005016250789, -0.0006983582363, 0.7271889614]
    - [foot_joint, 0.04554370525, 0.1443855088, 0.1365215292, 0.5765529564]
    - [rootz_vel, 0.04377319627, -0.008533435954, -0.02040184712, 1.469979923]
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
wall_s: 10.7883277

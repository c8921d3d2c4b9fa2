# treward evaluate --reward hopper_bf16_s2_kept/reward.yaml --policy hopper_bf16_s2_kept/policy.bin --bag runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 2.776*foot_joint + 0.8291*rootz_vel - 105.3*foot_joint*rootz_vel + 482.8*rootz + 5.295*rootz*foot_joint + 1.42*rootz*rootz_vel - 206.2*rootz*foot_joint*rootz_vel + 281.4*rootx_vel + 467.2*rootz*rootx_vel + 8.779*foot_joint*rootx_vel + 15.87*rootz*foot_joint*rootx_vel + 243.3*rootz^2 - 342.6*thigh_joint*rootx_vel - 388.9*rootz*thigh_joint - 726.8*rootz*thigh_joint*rootx_vel + 167*thigh_joint^2 + 337.5*rootx_vel*rootz_vel^2 - 202.9*foot_joint*rootx_vel*rootz_vel + 86.7*foot_joint^2*rootx_vel + 68.98*rootx_vel*foot_joint_vel^2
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
  policy_file: hopper_bf16_s2_kept/policy.bin
  pooled:
    episodes: 30
    return_mean: 3163.777355
    return_std: 18.76461553
    mean_x_velocity: 2.164594689
    mean_length: 1000
  std_of_seed_means: 3.55095385
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3160.582205
        return_std: 18.47237412
        mean_x_velocity: 2.161396366
        mean_length: 1000
        returns: [3173.671454, 3139.670997, 3151.176529, 3147.948834, 3156.653045, 3154.98494, 3141.389933, 3192.368819, 3193.61514, 3154.342364]
        x_velocities: [2.174486714, 2.140504443, 2.151993721, 2.148768071, 2.157469211, 2.155798558, 2.142204472, 2.193164932, 2.194403409, 2.155170128]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3168.730101
        return_std: 16.72311417
        mean_x_velocity: 2.169548981
        mean_length: 1000
        returns: [3181.66238, 3169.801285, 3172.033663, 3175.600351, 3175.372131, 3144.434987, 3139.406698, 3176.892287, 3197.287102, 3154.810127]
        x_velocities: [2.182477977, 2.170607325, 2.172855239, 2.176402007, 2.176181299, 2.14525066, 2.140245097, 2.177704665, 2.198136048, 2.155629492]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3162.019759
        return_std: 19.94024611
        mean_x_velocity: 2.162838721
        mean_length: 1000
        returns: [3140.075154, 3171.368722, 3153.234967, 3160.456719, 3170.923839, 3193.820362, 3147.748564, 3182.971186, 3175.251614, 3124.346461]
        x_velocities: [2.140885135, 2.172172519, 2.154056093, 2.161282103, 2.171734366, 2.194662229, 2.148570257, 2.183767824, 2.176087251, 2.125169436]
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
return_ratio: 1.092359323
learned_return_gap: -47201.47694
correlation:
  pearson: 0.9997231741
  pearson_without_learner: 0.9996862272
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 395036.9978, 615]
    - [expert_policy_rollouts, 2415.016147, 450689.7541, 694]
    - [expert_policy_rollouts, 3387.591443, 639292.2808, 1000]
    - [expert_policy_rollouts, 2084.353348, 390057.4941, 609]
    - [expert_policy_rollouts, 3296.192459, 626438.3487, 1000]
    - [expert_policy_rollouts, 2962.441948, 554136.6767, 857]
    - [expert_policy_rollouts, 2101.138328, 393259.6377, 615]
    - [expert_policy_rollouts, 3376.881325, 637399.7695, 1000]
    - [expert_policy_rollouts, 1881.148712, 356698.5408, 558]
    - [expert_policy_rollouts, 1892.253901, 358437.6965, 561]
    - [expert_policy_rollouts, 3342.698954, 631470.5204, 1000]
    - [expert_policy_rollouts, 2858.172387, 535734.6905, 827]
    - [expert_policy_rollouts, 2063.049775, 386813.7682, 603]
    - [expert_policy_rollouts, 2754.524868, 518837.7711, 803]
    - [expert_policy_rollouts, 1902.00548, 359855.992, 563]
    - [expert_policy_rollouts, 2355.665594, 443104.1151, 690]
    - [expert_policy_rollouts, 3411.334743, 643479.2698, 1000]
    - [expert_policy_rollouts, 3313.238531, 627064.5608, 1000]
    - [expert_policy_rollouts, 3347.450402, 634191.6844, 1000]
    - [expert_policy_rollouts, 2111.066679, 395628.7415, 617]
    - [expert_policy_rollouts, 2801.170187, 526890.6759, 814]
    - [expert_policy_rollouts, 1902.301164, 360320.7752, 564]
    - [expert_policy_rollouts, 2198.966202, 413069.0459, 640]
    - [expert_policy_rollouts, 3354.748848, 637152.4674, 1000]
    - [expert_policy_rollouts, 3388.446619, 639246.8076, 1000]
    - [expert_policy_rollouts, 3355.262676, 634537.3678, 1000]
    - [expert_policy_rollouts, 2391.464557, 449038.1506, 693]
    - [expert_policy_rollouts, 2804.322816, 528101.9126, 819]
    - [expert_policy_rollouts, 2843.594141, 533813.7347, 830]
    - [expert_policy_rollouts, 1939.166559, 365804.9474, 573]
    - [expert_policy_rollouts, 3377.31092, 635555.0408, 1000]
    - [expert_policy_rollouts, 2817.246567, 530783.5525, 824]
    - [expert_policy_rollouts, 2829.605766, 532093.6852, 826]
    - [expert_policy_rollouts, 2195.366114, 413258.8569, 640]
    - [expert_policy_rollouts, 1964.933583, 369844.4462, 578]
    - [expert_policy_rollouts, 1925.718408, 363530.5615, 570]
    - [expert_policy_rollouts, 3336.98401, 630011.4177, 1000]
    - [expert_policy_rollouts, 1969.879389, 370355.9127, 578]
    - [expert_policy_rollouts, 3339.269664, 634563.7201, 1000]
    - [expert_policy_rollouts, 2613.449208, 485443.2976, 744]
    - [expert_policy_rollouts, 2115.782163, 395143.7482, 614]
    - [expert_policy_rollouts, 3026.759532, 573449.4046, 886]
    - [expert_policy_rollouts, 1909.161281, 361081.8555, 564]
    - [expert_policy_rollouts, 3377.520915, 635091.6985, 1000]
    - [expert_policy_rollouts, 3404.78196, 639676.5599, 1000]
    - [expert_policy_rollouts, 1950.96442, 367912.0932, 575]
    - [expert_policy_rollouts, 1898.119469, 359556.5275, 562]
    - [expert_policy_rollouts, 1970.540393, 370338.6719, 582]
    - [expert_policy_rollouts, 3020.859916, 572878.9187, 884]
    - [expert_policy_rollouts, 3381.750612, 635933.7866, 1000]
    - [non_expert_demos, 356.8176428, 63738.3564, 138]
    - [non_expert_demos, 524.5630916, 84717.63648, 175]
    - [non_expert_demos, 539.4126617, 89048.55174, 177]
    - [non_expert_demos, 16.02808935, 6594.206704, 23]
    - [non_expert_demos, 48.0373694, 19661.15125, 69]
    - [non_expert_demos, 548.4131757, 89131.67551, 178]
    - [non_expert_demos, 549.3959249, 88572.48121, 181]
    - [non_expert_demos, 624.7874542, 104511.5972, 207]
    - [non_expert_demos, 549.0829718, 90229.66879, 179]
    - [non_expert_demos, 552.783422, 90117.77472, 178]
    - [non_expert_demos, 19.10565975, 7046.736108, 24]
    - [non_expert_demos, 39.56042605, 15727.27046, 55]
    - [non_expert_demos, 557.0191899, 89998.06468, 180]
    - [non_expert_demos, 558.5926988, 90865.88164, 180]
    - [non_expert_demos, 502.0277962, 80179.88278, 167]
    - [non_expert_demos, 573.8676708, 90293.60912, 184]
    - [non_expert_demos, 349.484184, 58877.94072, 137]
    - [non_expert_demos, 358.5263713, 63464.64485, 140]
    - [non_expert_demos, 542.6291692, 88338.37092, 177]
    - [non_expert_demos, 553.5837508, 90171.14272, 178]
    - [learner_rollouts, 3159.953162, 593131.1329, 1000]
    - [learner_rollouts, 3154.8221, 590851.5327, 1000]
    - [learner_rollouts, 3137.66272, 589113.9086, 1000]
    - [learner_rollouts, 3190.929775, 596056.882, 1000]
    - [learner_rollouts, 3156.958963, 592060.0742, 1000]
    - [learner_rollouts, 3176.126279, 593325.7198, 1000]
    - [learner_rollouts, 3132.431545, 589592.5896, 1000]
    - [learner_rollouts, 3165.841111, 592641.5171, 1000]
    - [learner_rollouts, 3155.258661, 592041.1217, 1000]
    - [learner_rollouts, 3153.451068, 592244.5479, 1000]
    - [learner_rollouts, 3150.725082, 592075.3792, 1000]
    - [learner_rollouts, 3179.374344, 595269.6945, 1000]
    - [learner_rollouts, 3163.71205, 593766.4862, 1000]
    - [learner_rollouts, 3156.18123, 591281.2484, 1000]
    - [learner_rollouts, 3172.328104, 592553.3016, 1000]
    - [learner_rollouts, 3141.667576, 591169.0683, 1000]
    - [learner_rollouts, 3163.442445, 595390.64, 1000]
    - [learner_rollouts, 3190.9203, 593986.037, 1000]
    - [learner_rollouts, 3172.582343, 595046.7531, 1000]
    - [learner_rollouts, 3168.817175, 594527.3752, 1000]
    - [learner_rollouts, 3217.644984, 599070.5579, 1000]
    - [learner_rollouts, 3163.342239, 592797.1164, 1000]
    - [learner_rollouts, 3157.901841, 593143.6404, 1000]
    - [learner_rollouts, 3220.765023, 599909.8945, 1000]
    - [learner_rollouts, 3151.487706, 591993.3677, 1000]
    - [learner_rollouts, 3144.638203, 590697.3807, 1000]
    - [learner_rollouts, 3154.99422, 591847.9317, 1000]
    - [learner_rollouts, 3144.60533, 590408.8451, 1000]
    - [learner_rollouts, 3171.09219, 592660.4143, 1000]
    - [learner_rollouts, 3177.614799, 594296.7521, 1000]
    - [learner_rollouts, 3123.947486, 589895.0067, 1000]
    - [learner_rollouts, 3165.223126, 591820.9899, 1000]
    - [learner_rollouts, 3175.212213, 594571.6888, 1000]
    - [learner_rollouts, 3175.93227, 593715.8722, 1000]
    - [learner_rollouts, 3188.17919, 594178.9836, 1000]
    - [learner_rollouts, 3183.597032, 595496.5713, 1000]
    - [learner_rollouts, 3143.875866, 591092.374, 1000]
    - [learner_rollouts, 3194.638813, 595953.4782, 1000]
    - [learner_rollouts, 3169.981146, 593080.494, 1000]
    - [learner_rollouts, 3148.261808, 592313.7648, 1000]
    - [learner_rollouts, 3177.82672, 595293.4358, 1000]
    - [learner_rollouts, 3161.765156, 592965.0781, 1000]
    - [learner_rollouts, 3172.764625, 593918.5214, 1000]
    - [learner_rollouts, 3171.978856, 593650.3868, 1000]
    - [learner_rollouts, 3171.071955, 593402.2562, 1000]
    - [learner_rollouts, 3151.254543, 592199.7933, 1000]
    - [learner_rollouts, 3163.842092, 594598.9954, 1000]
    - [learner_rollouts, 3145.057357, 591883.0528, 1000]
    - [learner_rollouts, 3178.829612, 595439.5542, 1000]
    - [learner_rollouts, 3202.652592, 598066.6463, 1000]
    - [learner_rollouts, 3185.832601, 595877.6619, 1000]
    - [learner_rollouts, 3157.283807, 592622.3826, 1000]
    - [learner_rollouts, 3156.155117, 592518.4452, 1000]
    - [learner_rollouts, 3192.269848, 595524.2757, 1000]
    - [learner_rollouts, 3186.326473, 594051.9457, 1000]
    - [learner_rollouts, 3173.357816, 593695.8736, 1000]
    - [learner_rollouts, 3147.11657, 592268.9057, 1000]
    - [learner_rollouts, 3135.834251, 590696.2197, 1000]
    - [learner_rollouts, 3160.777817, 593896.3593, 1000]
    - [learner_rollouts, 3158.998133, 593047.5388, 1000]
    - [learner_rollouts, 3152.720997, 590932.0132, 1000]
    - [learner_rollouts, 3147.51216, 591356.3218, 1000]
    - [learner_rollouts, 3153.028105, 593205.6746, 1000]
    - [learner_rollouts, 3177.726123, 592856.4711, 1000]
    - [learner_rollouts, 3177.018155, 593056.1971, 1000]
    - [learner_rollouts, 3159.638791, 593350.468, 1000]
    - [learner_rollouts, 3178.772292, 594231.4986, 1000]
    - [learner_rollouts, 3193.647194, 596353.8378, 1000]
    - [learner_rollouts, 3123.962098, 588132.7083, 1000]
    - [learner_rollouts, 3181.933761, 592327.4248, 1000]
    - [learner_rollouts, 3157.594554, 592237.3356, 1000]
    - [learner_rollouts, 3135.243923, 592695.7437, 1000]
    - [learner_rollouts, 3169.422058, 593565.5541, 1000]
    - [learner_rollouts, 3150.399366, 590555.9228, 1000]
    - [learner_rollouts, 3165.065895, 593728.3804, 1000]
    - [learner_rollouts, 3124.690234, 589457.5938, 1000]
    - [learner_rollouts, 3135.361356, 591004.4643, 1000]
    - [learner_rollouts, 3143.859705, 591492.696, 1000]
    - [learner_rollouts, 3173.421382, 594059.9934, 1000]
    - [learner_rollouts, 3170.151171, 592432.17, 1000]
wasserstein:
  w1: 0.2524436209
  w2: 0.2810147835
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does
  summary: does what the demos do (its base covers 1.06 x the demos' distance per episode (rootx_vel 2.16, the demos' 2.39); episodes 1000 steps, the demos' 854; largest gap thigh_joint 1.06 spreads)
  largest_gap: 1.063662898
  largest_gap_state: thigh_joint
  mean_gap: 0.3282737968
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
  speed: 2.163586266
  progress_ratio: 1.059816763
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [thigh_joint, 1.063662898, -0.29598929, -0.4693879384, 0.1635015769]
    - [leg_joint, 0.8616502813, -0.1141025666, -0.04939407617, 0.07530304225]
    - [rooty, 0.401196831, -0.005893466873, -0.009687211303, 0.04098279319]
    - [rootx_vel, 0.3907974653, 2.163586266, 2.389922755, 0.5956471146]
    - [rootz, 0.2288603508, 1.378953812, 1.34340452, 0.1553318067]
    - [rooty_vel, 0.1945159275, -0.000153666808, -0.0006983582363, 0.7271889614]
    - [leg_joint_vel, 0.1756954414, -0.01307670869, -0.02706104889, 1.684594686]
    - [thigh_joint_vel, 0.1310822526, -0.04928438606, -0.1344069042, 1.646463046]
    - [foot_joint_vel, 0.0761243235, 0.02263096751, 0.1008727531, 5.888193858]
    - [foot_joint, 0.05223520381, 0.1324975769, 0.1365215292, 0.5765529564]
    - [rootz_vel, 0.0351907886, 0.01603882836, -0.02040184712, 1.469979923]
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
wall_s: 20.55882642
evaluated_run:
  directory: hopper_bf16_s2_kept
  state: done
  completed_iterations: 75

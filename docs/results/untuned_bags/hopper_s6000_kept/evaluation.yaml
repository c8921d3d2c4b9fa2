# treward evaluate --reward hopper_s6000_kept/reward.yaml --policy hopper_s6000_kept/policy.bin --bag bags/hopper_s6000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 1.995*foot_joint + 0.917*rootz_vel - 62.27*foot_joint*rootz_vel + 281.4*rootz + 186.9*rootx_vel + 3.524*rootz*foot_joint + 311.4*rootz*rootx_vel + 7.03*foot_joint*rootx_vel + 12.33*rootz*foot_joint*rootx_vel + 1.545*rootz*rootz_vel - 119.5*rootz*foot_joint*rootz_vel + 138.1*rootz^2 + 131.9*thigh_joint^2 - 122.1*thigh_joint^3 + 55.82*rootx_vel*foot_joint_vel^2 - 194*thigh_joint*rootx_vel + 56.17*thigh_joint*leg_joint + 51.36*leg_joint*rootx_vel - 167*rootz*thigh_joint + 177.7*rootz*rootx_vel^2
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
  policy_file: hopper_s6000_kept/policy.bin
  pooled:
    episodes: 30
    return_mean: 3015.108583
    return_std: 631.9004433
    mean_x_velocity: 2.393503204
    mean_length: 891.1
  std_of_seed_means: 93.46503545
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3065.708153
        return_std: 603.6076786
        mean_x_velocity: 2.407827401
        mean_length: 901.6
        returns: [3359.845306, 2881.230161, 3334.725873, 2843.274164, 3326.798976, 3329.575001, 3366.056997, 3457.538762, 3397.940363, 1360.095928]
        x_velocities: [2.360640862, 2.527456068, 2.335512691, 2.546064075, 2.327583636, 2.330380739, 2.366844963, 2.458301585, 2.398687414, 2.426801977]
        lengths: [1000, 817, 1000, 802, 1000, 1000, 1000, 1000, 1000, 397]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3095.560072
        return_std: 479.7033201
        mean_x_velocity: 2.382739225
        mean_length: 918.3
        returns: [2867.404657, 3317.609989, 3404.777185, 3336.134678, 2911.876233, 3342.874445, 3342.408066, 1762.904037, 3332.238498, 3337.372936]
        x_velocities: [2.430735771, 2.318398414, 2.405537949, 2.33693397, 2.422541164, 2.34365771, 2.343220016, 2.555162603, 2.33304086, 2.338163789]
        lengths: [836, 1000, 1000, 1000, 851, 1000, 1000, 496, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2884.057524
        return_std: 759.7564526
        mean_x_velocity: 2.389942986
        mean_length: 853.4
        returns: [3356.90594, 3344.80139, 3388.937534, 3380.915005, 3332.500248, 3375.561098, 2356.29075, 1533.524343, 1438.858849, 3332.280089]
        x_velocities: [2.357712452, 2.345582218, 2.389709204, 2.381683675, 2.333291404, 2.376345134, 2.554823512, 2.408646516, 2.418568279, 2.333067463]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 663, 450, 421, 1000]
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
return_ratio: 1.027813423
learned_return_gap: -8259.704991
correlation:
  pearson: 0.9996202617
  pearson_without_learner: 0.999748809
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 229031.6416, 615]
    - [expert_policy_rollouts, 2415.016147, 260681.259, 694]
    - [expert_policy_rollouts, 3387.591443, 370970.7694, 1000]
    - [expert_policy_rollouts, 2084.353348, 226230.7666, 609]
    - [expert_policy_rollouts, 3296.192459, 363396.9956, 1000]
    - [expert_policy_rollouts, 2962.441948, 321215.9853, 857]
    - [expert_policy_rollouts, 2101.138328, 228024.9275, 615]
    - [expert_policy_rollouts, 3376.881325, 369895.7693, 1000]
    - [expert_policy_rollouts, 1881.148712, 206454.089, 558]
    - [expert_policy_rollouts, 1892.253901, 207488.6058, 561]
    - [expert_policy_rollouts, 3342.698954, 366212.4436, 1000]
    - [expert_policy_rollouts, 2858.172387, 310294.7862, 827]
    - [expert_policy_rollouts, 2063.049775, 224138.9953, 603]
    - [expert_policy_rollouts, 2754.524868, 300434.5756, 803]
    - [expert_policy_rollouts, 1902.00548, 208152.4542, 563]
    - [expert_policy_rollouts, 2355.665594, 256578.9725, 690]
    - [expert_policy_rollouts, 3411.334743, 372965.8356, 1000]
    - [expert_policy_rollouts, 3313.238531, 363909.025, 1000]
    - [expert_policy_rollouts, 3347.450402, 367820.765, 1000]
    - [expert_policy_rollouts, 2111.066679, 229367.586, 617]
    - [expert_policy_rollouts, 2801.170187, 304970.1283, 814]
    - [expert_policy_rollouts, 1902.301164, 208485.6014, 564]
    - [expert_policy_rollouts, 2198.966202, 239193.0188, 640]
    - [expert_policy_rollouts, 3354.748848, 369228.1627, 1000]
    - [expert_policy_rollouts, 3388.446619, 370717.9169, 1000]
    - [expert_policy_rollouts, 3355.262676, 367740.3725, 1000]
    - [expert_policy_rollouts, 2391.464557, 259797.3186, 693]
    - [expert_policy_rollouts, 2804.322816, 305941.6793, 819]
    - [expert_policy_rollouts, 2843.594141, 309659.6336, 830]
    - [expert_policy_rollouts, 1939.166559, 211710.5026, 573]
    - [expert_policy_rollouts, 3377.31092, 368688.0007, 1000]
    - [expert_policy_rollouts, 2817.246567, 307642.3806, 824]
    - [expert_policy_rollouts, 2829.605766, 308492.3511, 826]
    - [expert_policy_rollouts, 2195.366114, 239224.8323, 640]
    - [expert_policy_rollouts, 1964.933583, 214237.924, 578]
    - [expert_policy_rollouts, 1925.718408, 210378.0405, 570]
    - [expert_policy_rollouts, 3336.98401, 365251.8128, 1000]
    - [expert_policy_rollouts, 1969.879389, 214563.9002, 578]
    - [expert_policy_rollouts, 3339.269664, 367751.0598, 1000]
    - [expert_policy_rollouts, 2613.449208, 281134.1778, 744]
    - [expert_policy_rollouts, 2115.782163, 229091.1421, 614]
    - [expert_policy_rollouts, 3026.759532, 331967.9826, 886]
    - [expert_policy_rollouts, 1909.161281, 208893.6653, 564]
    - [expert_policy_rollouts, 3377.520915, 368369.2111, 1000]
    - [expert_policy_rollouts, 3404.78196, 371102.1687, 1000]
    - [expert_policy_rollouts, 1950.96442, 213058.035, 575]
    - [expert_policy_rollouts, 1898.119469, 207998.714, 562]
    - [expert_policy_rollouts, 1970.540393, 214626.4093, 582]
    - [expert_policy_rollouts, 3020.859916, 331619.2687, 884]
    - [expert_policy_rollouts, 3381.750612, 369008.121, 1000]
    - [non_expert_demos, 559.7367809, 52443.27393, 181]
    - [non_expert_demos, 581.6414898, 56059.70333, 187]
    - [non_expert_demos, 548.6857117, 52179.48184, 176]
    - [non_expert_demos, 561.5721685, 53397.91437, 182]
    - [non_expert_demos, 527.1838473, 50449.52495, 174]
    - [non_expert_demos, 555.0636061, 51475.00259, 185]
    - [non_expert_demos, 541.9808542, 50339.19215, 176]
    - [non_expert_demos, 15.95631912, 3797.187461, 23]
    - [non_expert_demos, 567.6492028, 53760.89547, 181]
    - [non_expert_demos, 549.9171552, 51866.56955, 176]
    - [non_expert_demos, 304.293537, 35355.08696, 146]
    - [non_expert_demos, 550.5526927, 52349.21414, 179]
    - [non_expert_demos, 546.4458328, 51354.73441, 175]
    - [non_expert_demos, 547.8588063, 51510.23775, 176]
    - [non_expert_demos, 545.7848207, 51871.21511, 179]
    - [non_expert_demos, 554.7329174, 52519.9083, 179]
    - [non_expert_demos, 535.0378464, 50602.12886, 177]
    - [non_expert_demos, 527.7239629, 50088.004, 175]
    - [non_expert_demos, 547.6691839, 50832.36653, 180]
    - [non_expert_demos, 40.40041159, 8940.44731, 54]
    - [learner_rollouts, 3312.372371, 368080.7244, 1000]
    - [learner_rollouts, 3404.364855, 368580.7152, 1000]
    - [learner_rollouts, 2025.517131, 215510.8273, 586]
    - [learner_rollouts, 3135.601455, 335182.6455, 898]
    - [learner_rollouts, 3356.899502, 368642.5483, 1000]
    - [learner_rollouts, 3313.429256, 365468.2258, 1000]
    - [learner_rollouts, 3332.971593, 367307.6601, 1000]
    - [learner_rollouts, 3347.678543, 368714.0789, 1000]
    - [learner_rollouts, 3341.402701, 367523.6812, 1000]
    - [learner_rollouts, 3396.732013, 366977.144, 1000]
    - [learner_rollouts, 3361.488361, 368455.8825, 1000]
    - [learner_rollouts, 3350.639961, 368463.904, 1000]
    - [learner_rollouts, 3328.700546, 367353.2303, 1000]
    - [learner_rollouts, 1762.407496, 184404.0601, 496]
    - [learner_rollouts, 1492.811862, 160193.5445, 439]
    - [learner_rollouts, 2168.428165, 227894.6946, 622]
    - [learner_rollouts, 1735.070624, 180595.308, 489]
    - [learner_rollouts, 3391.794733, 369797.6248, 1000]
    - [learner_rollouts, 3320.801469, 366943.0618, 1000]
    - [learner_rollouts, 3364.024707, 366505.1056, 1000]
    - [learner_rollouts, 3353.421177, 370135.9634, 1000]
    - [learner_rollouts, 3376.709745, 367608.5153, 1000]
    - [learner_rollouts, 1728.539267, 178760.1862, 484]
    - [learner_rollouts, 3347.222721, 366196.4987, 1000]
    - [learner_rollouts, 3328.712749, 367548.3092, 1000]
    - [learner_rollouts, 3385.584495, 366871.1212, 1000]
    - [learner_rollouts, 3320.708762, 365946.328, 1000]
    - [learner_rollouts, 3342.25424, 369061.3061, 1000]
    - [learner_rollouts, 3360.066531, 365544.7745, 1000]
    - [learner_rollouts, 2828.849526, 305600.1189, 821]
    - [learner_rollouts, 3337.977373, 367674.6167, 1000]
    - [learner_rollouts, 3380.130428, 367095.1332, 1000]
    - [learner_rollouts, 3324.510397, 366841.1792, 1000]
    - [learner_rollouts, 3327.409631, 368346.4649, 1000]
    - [learner_rollouts, 3323.695244, 367343.6317, 1000]
    - [learner_rollouts, 3329.468655, 367326.3919, 1000]
    - [learner_rollouts, 3330.689526, 367147.4612, 1000]
    - [learner_rollouts, 3322.204595, 368675.2033, 1000]
    - [learner_rollouts, 2676.166265, 287384.2506, 770]
    - [learner_rollouts, 3353.878116, 368584.7832, 1000]
    - [learner_rollouts, 3314.823895, 368201.6635, 1000]
    - [learner_rollouts, 3372.583916, 369226.9589, 1000]
    - [learner_rollouts, 3394.458408, 369996.7749, 1000]
    - [learner_rollouts, 1841.112194, 195087.3546, 524]
    - [learner_rollouts, 3311.965299, 365964.5241, 1000]
    - [learner_rollouts, 3319.339824, 366969.7515, 1000]
    - [learner_rollouts, 3344.784849, 365154.479, 1000]
    - [learner_rollouts, 3331.655007, 367104.1299, 1000]
    - [learner_rollouts, 3335.767275, 368875.2253, 1000]
    - [learner_rollouts, 3364.934301, 367722.7762, 1000]
    - [learner_rollouts, 3416.300367, 369828.8838, 1000]
    - [learner_rollouts, 3357.321648, 368605.1908, 1000]
    - [learner_rollouts, 2032.751839, 217347.8618, 588]
    - [learner_rollouts, 3347.400823, 367472.7594, 1000]
    - [learner_rollouts, 3447.624018, 370198.4298, 1000]
    - [learner_rollouts, 3354.443615, 368201.4469, 1000]
    - [learner_rollouts, 1588.975512, 166837.4094, 456]
    - [learner_rollouts, 3389.664068, 369086.3298, 1000]
    - [learner_rollouts, 3360.127407, 368500.9556, 1000]
    - [learner_rollouts, 3342.357802, 368814.3739, 1000]
    - [learner_rollouts, 3321.99496, 368339.2353, 1000]
    - [learner_rollouts, 3312.758686, 368174.9975, 1000]
    - [learner_rollouts, 3389.36712, 367539.4646, 1000]
    - [learner_rollouts, 3364.760791, 369626.5826, 1000]
    - [learner_rollouts, 3352.942839, 368982.2732, 1000]
    - [learner_rollouts, 3376.27257, 368616.0625, 1000]
    - [learner_rollouts, 3312.846592, 366603.0859, 1000]
    - [learner_rollouts, 3338.955777, 365827.6425, 1000]
    - [learner_rollouts, 2003.181353, 212240.0874, 578]
    - [learner_rollouts, 3323.718823, 364571.2193, 1000]
    - [learner_rollouts, 1717.728294, 179413.3802, 484]
    - [learner_rollouts, 3350.930971, 367451.9567, 1000]
    - [learner_rollouts, 3363.89504, 366149.7252, 1000]
    - [learner_rollouts, 3351.277663, 363875.504, 1000]
    - [learner_rollouts, 2676.081374, 287251.0375, 770]
    - [learner_rollouts, 3367.736293, 367338.8064, 1000]
    - [learner_rollouts, 3352.917815, 368892.0186, 1000]
    - [learner_rollouts, 1594.507504, 168195.3248, 460]
    - [learner_rollouts, 3392.804849, 369170.5883, 1000]
    - [learner_rollouts, 3325.083279, 367007.1066, 1000]
wasserstein:
  w1: 0.2458705919
  w2: 0.2677229431
  states_per_set: 1000
  expert_states_available: 86623
  learner_states_available: 26733
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does
  summary: does what the demos do (its base covers 1.03 x the demos' distance per episode (rootx_vel 2.38, the demos' 2.39); episodes 891 steps, the demos' 866; largest gap rooty 0.33 spreads)
  largest_gap: 0.3263048751
  largest_gap_state: rooty
  mean_gap: 0.1587106376
  demos_against_demos_gap: 0.01897516622
  gap_limit: 2
  episode_length: 891.1
  demo_episode_length: 866.23
  length_ratio: 1.02871062
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.38580408
  speed: 2.382907132
  progress_ratio: 1.027461514
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rooty, 0.3263048751, -0.007054374248, -0.009242248981, 0.04063015152]
    - [thigh_joint, 0.2869037477, -0.4239621066, -0.4700641785, 0.1609991861]
    - [leg_joint, 0.2236685202, -0.0648323369, -0.0482626668, 0.07425967665]
    - [leg_joint_vel, 0.2158485386, -0.02176261237, -0.02224203349, 1.668142059]
    - [rootx_vel, 0.1765109878, 2.382907132, 2.38580408, 0.5911040151]
    - [rooty_vel, 0.1493931489, 0.001182994658, 0.001017886395, 0.7205508695]
    - [thigh_joint_vel, 0.1067960221, -0.105321584, -0.1344188237, 1.640199688]
    - [rootz, 0.1067644196, 1.359449656, 1.343484257, 0.1554953627]
    - [foot_joint_vel, 0.06303371372, 0.09967413776, 0.1023805795, 5.888049296]
    - [foot_joint, 0.05830598355, 0.1019242505, 0.1352502985, 0.5762388584]
    - [rootz_vel, 0.03228705625, -0.0002155153185, -0.02115899795, 1.468993206]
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
wall_s: 23.45978934
evaluated_run:
  directory: hopper_s6000_kept
  state: done
  completed_iterations: 75

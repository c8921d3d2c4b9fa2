# treward evaluate --reward /work/main/runs/results_hopper_standard/irl_linear/reward.yaml --policy /work/main/runs/results_hopper_standard/irl_linear/policy.bin --bag runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
reward_expression: 431.1*rootz + 7.287*rooty - 196.1*thigh_joint - 29.79*leg_joint + 4.587*foot_joint + 307.9*rootx_vel + 0.6802*rootz_vel + 0.422*rooty_vel - 0.7801*thigh_joint_vel + 0.5132*leg_joint_vel + 0.4121*foot_joint_vel
reward_parameters: 11
config:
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
  policy_file: /work/main/runs/results_hopper_standard/irl_linear/policy.bin
  pooled:
    episodes: 30
    return_mean: 2886.361247
    return_std: 50.08475024
    mean_x_velocity: 1.887108645
    mean_length: 1000
  std_of_seed_means: 9.387773573
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2873.262084
        return_std: 48.46312218
        mean_x_velocity: 1.874004916
        mean_length: 1000
        returns: [2946.13019, 2894.887158, 2955.717452, 2809.731007, 2845.184974, 2911.097127, 2848.898953, 2829.440461, 2863.494629, 2828.038888]
        x_velocities: [1.946869285, 1.895668015, 1.956481787, 1.810468117, 1.845923469, 1.911855335, 1.849640513, 1.830151942, 1.864226364, 1.828764336]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2891.038827
        return_std: 61.15529514
        mean_x_velocity: 1.891788607
        mean_length: 1000
        returns: [2879.261241, 2855.728672, 2924.106588, 2997.135419, 2956.763475, 2917.125212, 2819.736541, 2786.352623, 2851.106098, 2923.072405]
        x_velocities: [1.880001732, 1.856456145, 1.924873691, 1.997877057, 1.957502779, 1.917859638, 1.820512286, 1.78712238, 1.851825414, 1.923854949]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2894.782829
        return_std: 34.24049365
        mean_x_velocity: 1.895532411
        mean_length: 1000
        returns: [2938.619376, 2896.51511, 2898.561787, 2817.415559, 2923.851719, 2856.790074, 2885.850351, 2891.089727, 2909.844175, 2929.290414]
        x_velocities: [1.939359562, 1.897238626, 1.899329138, 1.818150759, 1.924570264, 1.857533731, 1.886574826, 1.891878103, 1.910610824, 1.930078273]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/hopper_expert.bin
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
return_ratio: 0.9965756949
correlation:
  pearson: 0.9942736329
  pearson_without_learner: 0.9999399748
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 231416.4306, 615]
    - [expert_policy_rollouts, 2415.016147, 262423.6262, 694]
    - [expert_policy_rollouts, 3387.591443, 374877.0734, 1000]
    - [expert_policy_rollouts, 2084.353348, 228782.8487, 609]
    - [expert_policy_rollouts, 3296.192459, 369949.6394, 1000]
    - [expert_policy_rollouts, 2962.441948, 324103.5392, 857]
    - [expert_policy_rollouts, 2101.138328, 230784.8461, 615]
    - [expert_policy_rollouts, 3376.881325, 374138.3769, 1000]
    - [expert_policy_rollouts, 1881.148712, 208752.4567, 558]
    - [expert_policy_rollouts, 1892.253901, 209841.7345, 561]
    - [expert_policy_rollouts, 3342.698954, 371913.1985, 1000]
    - [expert_policy_rollouts, 2858.172387, 312911.301, 827]
    - [expert_policy_rollouts, 2063.049775, 226596.8974, 603]
    - [expert_policy_rollouts, 2754.524868, 302990.9759, 803]
    - [expert_policy_rollouts, 1902.00548, 210607.2906, 563]
    - [expert_policy_rollouts, 2355.665594, 259509.1901, 690]
    - [expert_policy_rollouts, 3411.334743, 376832.6103, 1000]
    - [expert_policy_rollouts, 3313.238531, 370252.9195, 1000]
    - [expert_policy_rollouts, 3347.450402, 372930.6433, 1000]
    - [expert_policy_rollouts, 2111.066679, 231872.1374, 617]
    - [expert_policy_rollouts, 2801.170187, 307605.1223, 814]
    - [expert_policy_rollouts, 1902.301164, 210858.518, 564]
    - [expert_policy_rollouts, 2198.966202, 241213.059, 640]
    - [expert_policy_rollouts, 3354.748848, 374118.8714, 1000]
    - [expert_policy_rollouts, 3388.446619, 374936.6485, 1000]
    - [expert_policy_rollouts, 3355.262676, 373081.077, 1000]
    - [expert_policy_rollouts, 2391.464557, 261802.0447, 693]
    - [expert_policy_rollouts, 2804.322816, 308768.8508, 819]
    - [expert_policy_rollouts, 2843.594141, 312755.878, 830]
    - [expert_policy_rollouts, 1939.166559, 214336.486, 573]
    - [expert_policy_rollouts, 3377.31092, 373491.2861, 1000]
    - [expert_policy_rollouts, 2817.246567, 310532.1719, 824]
    - [expert_policy_rollouts, 2829.605766, 311416.6026, 826]
    - [expert_policy_rollouts, 2195.366114, 241268.205, 640]
    - [expert_policy_rollouts, 1964.933583, 216719.8263, 578]
    - [expert_policy_rollouts, 1925.718408, 213033.1095, 570]
    - [expert_policy_rollouts, 3336.98401, 371299.0431, 1000]
    - [expert_policy_rollouts, 1969.879389, 217001.3676, 578]
    - [expert_policy_rollouts, 3339.269664, 373201.7764, 1000]
    - [expert_policy_rollouts, 2613.449208, 282833.4601, 744]
    - [expert_policy_rollouts, 2115.782163, 231418.8317, 614]
    - [expert_policy_rollouts, 3026.759532, 334744.2723, 886]
    - [expert_policy_rollouts, 1909.161281, 211189.1653, 564]
    - [expert_policy_rollouts, 3377.520915, 373333.5015, 1000]
    - [expert_policy_rollouts, 3404.78196, 375199.0895, 1000]
    - [expert_policy_rollouts, 1950.96442, 215548.1029, 575]
    - [expert_policy_rollouts, 1898.119469, 210328.4626, 562]
    - [expert_policy_rollouts, 1970.540393, 217579.7184, 582]
    - [expert_policy_rollouts, 3020.859916, 334239.1736, 884]
    - [expert_policy_rollouts, 3381.750612, 373674.8165, 1000]
    - [non_expert_policy_rollouts, 540.9842744, 56506.03323, 174]
    - [non_expert_policy_rollouts, 545.5255818, 57052.78063, 176]
    - [non_expert_policy_rollouts, 541.1590557, 56509.30527, 174]
    - [non_expert_policy_rollouts, 543.0863819, 56588.41907, 174]
    - [non_expert_policy_rollouts, 541.8253137, 56562.09424, 174]
    - [non_expert_policy_rollouts, 546.4280025, 57171.79826, 176]
    - [non_expert_policy_rollouts, 542.4153959, 56564.05215, 174]
    - [non_expert_policy_rollouts, 566.6236106, 59398.66485, 182]
    - [non_expert_policy_rollouts, 544.4183423, 56847.16681, 175]
    - [non_expert_policy_rollouts, 545.4462927, 57062.68063, 176]
    - [non_expert_policy_rollouts, 546.3284502, 57455.99266, 178]
    - [non_expert_policy_rollouts, 548.9950349, 57719.72698, 178]
    - [non_expert_policy_rollouts, 542.7284825, 56553.82717, 174]
    - [non_expert_policy_rollouts, 539.9765712, 56404.71634, 174]
    - [non_expert_policy_rollouts, 542.821074, 56790.25908, 175]
    - [non_expert_policy_rollouts, 546.5391838, 57180.43999, 176]
    - [non_expert_policy_rollouts, 542.6164225, 56996.45728, 176]
    - [non_expert_policy_rollouts, 548.6345585, 57446.95644, 177]
    - [non_expert_policy_rollouts, 540.2408069, 56443.23716, 174]
    - [non_expert_policy_rollouts, 544.1410666, 56840.31074, 175]
    - [non_expert_policy_rollouts, 539.5196453, 56190.2108, 173]
    - [non_expert_policy_rollouts, 537.172122, 56117.50639, 173]
    - [non_expert_policy_rollouts, 540.173977, 56436.54526, 174]
    - [non_expert_policy_rollouts, 536.7135174, 56131.31703, 173]
    - [non_expert_policy_rollouts, 541.5321629, 56524.47399, 174]
    - [non_expert_policy_rollouts, 541.9099782, 56684.23356, 175]
    - [non_expert_policy_rollouts, 546.7835393, 57282.54163, 176]
    - [non_expert_policy_rollouts, 545.5761153, 56899.61362, 175]
    - [non_expert_policy_rollouts, 567.154999, 59388.83145, 182]
    - [non_expert_policy_rollouts, 541.3154225, 56571.95511, 174]
    - [non_expert_policy_rollouts, 540.7336754, 56468.91263, 174]
    - [non_expert_policy_rollouts, 537.6635674, 56085.64627, 173]
    - [non_expert_policy_rollouts, 556.2994601, 58172.22907, 178]
    - [non_expert_policy_rollouts, 545.2089226, 57103.46448, 176]
    - [non_expert_policy_rollouts, 545.3301343, 57095.07114, 176]
    - [non_expert_policy_rollouts, 535.8658241, 55992.76314, 173]
    - [non_expert_policy_rollouts, 543.4341056, 56844.28101, 175]
    - [non_expert_policy_rollouts, 543.5913134, 56788.14868, 175]
    - [non_expert_policy_rollouts, 548.4210051, 57552.76987, 177]
    - [non_expert_policy_rollouts, 543.928883, 56838.21626, 175]
    - [non_expert_policy_rollouts, 543.4709484, 56798.44166, 175]
    - [non_expert_policy_rollouts, 541.546891, 56675.73763, 175]
    - [non_expert_policy_rollouts, 537.6922492, 56106.35711, 173]
    - [non_expert_policy_rollouts, 541.944941, 56551.12791, 174]
    - [non_expert_policy_rollouts, 555.7256498, 58464.60671, 181]
    - [non_expert_policy_rollouts, 541.4158308, 56506.21388, 174]
    - [non_expert_policy_rollouts, 541.323877, 56506.10388, 174]
    - [non_expert_policy_rollouts, 557.9607629, 58494.01851, 179]
    - [non_expert_policy_rollouts, 546.5680869, 57444.08034, 178]
    - [non_expert_policy_rollouts, 542.4999961, 56796.7979, 175]
    - [learner_rollouts, 2966.251216, 359043.5151, 1000]
    - [learner_rollouts, 2908.675178, 353739.0486, 1000]
    - [learner_rollouts, 2865.491257, 351753.2219, 1000]
    - [learner_rollouts, 2822.423176, 352032.1245, 1000]
    - [learner_rollouts, 484.4337849, 66382.37684, 209]
    - [learner_rollouts, 2924.136072, 355161.9195, 1000]
    - [learner_rollouts, 2866.610487, 355537.166, 1000]
    - [learner_rollouts, 2906.902729, 352911.2053, 1000]
    - [learner_rollouts, 2846.520617, 351693.9398, 1000]
    - [learner_rollouts, 2894.803025, 356900.1938, 1000]
    - [learner_rollouts, 1980.855593, 239872.5459, 670]
    - [learner_rollouts, 2912.825042, 356489.7285, 1000]
    - [learner_rollouts, 2470.427928, 297103.003, 819]
    - [learner_rollouts, 2948.081634, 357631.1833, 1000]
    - [learner_rollouts, 2890.885178, 355070.5485, 1000]
    - [learner_rollouts, 2787.878258, 349682.6633, 1000]
    - [learner_rollouts, 2833.070948, 351471.6187, 1000]
    - [learner_rollouts, 2958.663528, 357015.2078, 1000]
    - [learner_rollouts, 2889.974344, 355046.5039, 1000]
    - [learner_rollouts, 2956.083926, 358482.36, 1000]
    - [learner_rollouts, 2788.662771, 351267.8449, 1000]
    - [learner_rollouts, 2762.698463, 347784.2033, 1000]
    - [learner_rollouts, 2929.251133, 358152.7479, 1000]
    - [learner_rollouts, 2857.624953, 355035.4839, 1000]
    - [learner_rollouts, 2869.496951, 353276.805, 1000]
    - [learner_rollouts, 2944.096356, 357279.6477, 1000]
    - [learner_rollouts, 2860.221993, 355193.5983, 1000]
    - [learner_rollouts, 2956.893313, 358985.099, 1000]
    - [learner_rollouts, 2660.244363, 341696.3266, 1000]
    - [learner_rollouts, 2910.597693, 353899.6466, 1000]
    - [learner_rollouts, 2872.265056, 354315.6925, 1000]
    - [learner_rollouts, 2926.417601, 354929.65, 1000]
    - [learner_rollouts, 2940.645328, 354775.8523, 1000]
    - [learner_rollouts, 2825.918374, 352852.6525, 1000]
    - [learner_rollouts, 2918.654717, 354717.217, 1000]
    - [learner_rollouts, 2755.261236, 346222.7455, 1000]
    - [learner_rollouts, 2995.129481, 359963.444, 1000]
    - [learner_rollouts, 2881.910204, 353682.9772, 1000]
    - [learner_rollouts, 2828.445749, 351442.3428, 1000]
    - [learner_rollouts, 2872.239269, 352369.0216, 1000]
    - [learner_rollouts, 2879.572352, 355864.305, 1000]
    - [learner_rollouts, 2906.575174, 356085.4175, 1000]
    - [learner_rollouts, 2825.398913, 353424.0638, 1000]
    - [learner_rollouts, 2891.424087, 356099.1864, 1000]
    - [learner_rollouts, 2894.85887, 353279.3529, 1000]
    - [learner_rollouts, 2986.557972, 360131.8691, 1000]
    - [learner_rollouts, 2943.70749, 359515.0935, 1000]
    - [learner_rollouts, 2902.412163, 354032.1253, 1000]
    - [learner_rollouts, 2831.256934, 350753.763, 1000]
    - [learner_rollouts, 2840.336254, 352677.5072, 1000]
wasserstein:
  w1: 0.2812317787
  w2: 0.3027977426
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 13.42082219

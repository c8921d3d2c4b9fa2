# treward evaluate --reward runs/hopper_bf16_seed2/reward.yaml --policy runs/hopper_bf16_seed2/policy.bin --bag bags/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 1.305*foot_joint + 0.03572*rootz_vel - 73.18*foot_joint*rootz_vel + 228.5*rootz + 2.788*rootz*foot_joint + 0.1752*rootz*rootz_vel - 139*rootz*foot_joint*rootz_vel + 235.6*rootx_vel + 383.9*rootz*rootx_vel + 4.979*foot_joint*rootx_vel + 9.46*rootz*foot_joint*rootx_vel + 111.6*rootz^2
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
  policy_file: runs/hopper_bf16_seed2/policy.bin
  pooled:
    episodes: 30
    return_mean: 3039.737159
    return_std: 43.43823999
    mean_x_velocity: 2.04046981
    mean_length: 1000
  std_of_seed_means: 1.049746424
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3040.057508
        return_std: 55.36926352
        mean_x_velocity: 2.040798998
        mean_length: 1000
        returns: [2998.441041, 3069.031376, 3044.385379, 3091.704134, 2943.958086, 3118.538578, 3081.413047, 3084.792993, 2979.465801, 2988.844645]
        x_velocities: [1.999210905, 2.069758706, 2.04508898, 2.092472209, 1.94468726, 2.11930362, 2.082143764, 2.085498132, 1.980221574, 1.989604834]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3038.321602
        return_std: 31.08299489
        mean_x_velocity: 2.039052267
        mean_length: 1000
        returns: [3012.647388, 3016.847074, 3055.850524, 3058.261211, 3006.970185, 3077.718307, 2995.273928, 3090.080017, 3054.074534, 3015.492854]
        x_velocities: [2.013387421, 2.017576753, 2.056564852, 2.058994739, 2.007727566, 2.078465342, 1.9959968, 2.090804568, 2.054795466, 2.016209167]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3040.832366
        return_std: 40.31660034
        mean_x_velocity: 2.041558164
        mean_length: 1000
        returns: [3022.675721, 3015.354782, 3094.280619, 3031.43104, 3074.129828, 3071.10011, 2951.268235, 3012.252522, 3068.040517, 3067.790282]
        x_velocities: [2.02338524, 2.016068281, 2.094984261, 2.032165408, 2.074861157, 2.071864187, 1.951991809, 2.012988211, 2.068776505, 2.068496576]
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
return_ratio: 1.049531889
learned_return_gap: -31347.13909
correlation:
  pearson: 0.9965281119
  pearson_without_learner: 0.999557792
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 188140.7406, 615]
    - [expert_policy_rollouts, 2415.016147, 213401.6437, 694]
    - [expert_policy_rollouts, 3387.591443, 311469.6175, 1000]
    - [expert_policy_rollouts, 2084.353348, 185782.9907, 609]
    - [expert_policy_rollouts, 3296.192459, 304817.6456, 1000]
    - [expert_policy_rollouts, 2962.441948, 265149.8817, 857]
    - [expert_policy_rollouts, 2101.138328, 187458.3411, 615]
    - [expert_policy_rollouts, 3376.881325, 310596.1838, 1000]
    - [expert_policy_rollouts, 1881.148712, 169415.7773, 558]
    - [expert_policy_rollouts, 1892.253901, 170214.0887, 561]
    - [expert_policy_rollouts, 3342.698954, 307024.7038, 1000]
    - [expert_policy_rollouts, 2858.172387, 256267.0506, 827]
    - [expert_policy_rollouts, 2063.049775, 183581.5812, 603]
    - [expert_policy_rollouts, 2754.524868, 248019.8024, 803]
    - [expert_policy_rollouts, 1902.00548, 170932.6814, 563]
    - [expert_policy_rollouts, 2355.665594, 210621.7893, 690]
    - [expert_policy_rollouts, 3411.334743, 309302.113, 1000]
    - [expert_policy_rollouts, 3313.238531, 305456.1832, 1000]
    - [expert_policy_rollouts, 3347.450402, 308347.1409, 1000]
    - [expert_policy_rollouts, 2111.066679, 188586.4689, 617]
    - [expert_policy_rollouts, 2801.170187, 252003.5804, 814]
    - [expert_policy_rollouts, 1902.301164, 171061.0951, 564]
    - [expert_policy_rollouts, 2198.966202, 196480.2506, 640]
    - [expert_policy_rollouts, 3354.748848, 308970.1861, 1000]
    - [expert_policy_rollouts, 3388.446619, 310587.0643, 1000]
    - [expert_policy_rollouts, 3355.262676, 307984.7142, 1000]
    - [expert_policy_rollouts, 2391.464557, 213089.0869, 693]
    - [expert_policy_rollouts, 2804.322816, 253427.6821, 819]
    - [expert_policy_rollouts, 2843.594141, 257487.1194, 830]
    - [expert_policy_rollouts, 1939.166559, 173912.6204, 573]
    - [expert_policy_rollouts, 3377.31092, 309361.598, 1000]
    - [expert_policy_rollouts, 2817.246567, 255179.5714, 824]
    - [expert_policy_rollouts, 2829.605766, 256032.0395, 826]
    - [expert_policy_rollouts, 2195.366114, 196524.7993, 640]
    - [expert_policy_rollouts, 1964.933583, 176585.7269, 578]
    - [expert_policy_rollouts, 1925.718408, 172982.6653, 570]
    - [expert_policy_rollouts, 3336.98401, 306094.7286, 1000]
    - [expert_policy_rollouts, 1969.879389, 176963.9427, 578]
    - [expert_policy_rollouts, 3339.269664, 307751.8177, 1000]
    - [expert_policy_rollouts, 2613.449208, 229661.8844, 744]
    - [expert_policy_rollouts, 2115.782163, 188405.4925, 614]
    - [expert_policy_rollouts, 3026.759532, 274631.3709, 886]
    - [expert_policy_rollouts, 1909.161281, 171634.774, 564]
    - [expert_policy_rollouts, 3377.520915, 308949.6141, 1000]
    - [expert_policy_rollouts, 3404.78196, 311470.5525, 1000]
    - [expert_policy_rollouts, 1950.96442, 175658.9163, 575]
    - [expert_policy_rollouts, 1898.119469, 170746.7499, 562]
    - [expert_policy_rollouts, 1970.540393, 177118.1836, 582]
    - [expert_policy_rollouts, 3020.859916, 273981.2458, 884]
    - [expert_policy_rollouts, 3381.750612, 309762.3759, 1000]
    - [non_expert_demos, 356.8176428, 28828.75143, 138]
    - [non_expert_demos, 524.5630916, 39592.77838, 175]
    - [non_expert_demos, 539.4126617, 41968.01783, 177]
    - [non_expert_demos, 16.02808935, 2949.820225, 23]
    - [non_expert_demos, 48.0373694, 8770.643828, 69]
    - [non_expert_demos, 548.4131757, 42268.26921, 178]
    - [non_expert_demos, 549.3959249, 41617.29731, 181]
    - [non_expert_demos, 624.7874542, 49515.90045, 207]
    - [non_expert_demos, 549.0829718, 42785.40421, 179]
    - [non_expert_demos, 552.783422, 42776.41832, 178]
    - [non_expert_demos, 19.10565975, 3211.702137, 24]
    - [non_expert_demos, 39.56042605, 7050.502329, 55]
    - [non_expert_demos, 557.0191899, 43361.62927, 180]
    - [non_expert_demos, 558.5926988, 43038.84318, 180]
    - [non_expert_demos, 502.0277962, 38270.07685, 167]
    - [non_expert_demos, 573.8676708, 43227.10832, 184]
    - [non_expert_demos, 349.484184, 27633.73502, 137]
    - [non_expert_demos, 358.5263713, 29074.35857, 140]
    - [non_expert_demos, 542.6291692, 42283.50885, 177]
    - [non_expert_demos, 553.5837508, 42878.40898, 178]
    - [learner_rollouts, 2998.067091, 290706.4811, 1000]
    - [learner_rollouts, 3086.541148, 297491.1427, 1000]
    - [learner_rollouts, 2994.512812, 289952.3513, 1000]
    - [learner_rollouts, 2978.782286, 289086.9913, 1000]
    - [learner_rollouts, 3075.973477, 295138.7628, 1000]
    - [learner_rollouts, 3109.542887, 300100.6256, 1000]
    - [learner_rollouts, 3075.877194, 297177.4052, 1000]
    - [learner_rollouts, 2991.522188, 289988.3601, 1000]
    - [learner_rollouts, 2998.935601, 290701.4196, 1000]
    - [learner_rollouts, 3095.919246, 298015.4135, 1000]
    - [learner_rollouts, 3049.277938, 295425.2001, 1000]
    - [learner_rollouts, 3001.050339, 290905.4037, 1000]
    - [learner_rollouts, 3051.967986, 294332.0727, 1000]
    - [learner_rollouts, 3066.832822, 296074.7269, 1000]
    - [learner_rollouts, 3047.681442, 294119.277, 1000]
    - [learner_rollouts, 3090.758092, 297076.0306, 1000]
    - [learner_rollouts, 3082.405809, 298431.5447, 1000]
    - [learner_rollouts, 3056.0585, 295414.7787, 1000]
    - [learner_rollouts, 2982.418991, 288913.9121, 1000]
    - [learner_rollouts, 3051.292687, 294534.4361, 1000]
    - [learner_rollouts, 3110.606511, 299224.3033, 1000]
    - [learner_rollouts, 3064.596746, 295594.2914, 1000]
    - [learner_rollouts, 3026.949429, 292783.7835, 1000]
    - [learner_rollouts, 3085.663511, 298421.4329, 1000]
    - [learner_rollouts, 3062.913603, 295464.6334, 1000]
    - [learner_rollouts, 3038.075023, 294129.0418, 1000]
    - [learner_rollouts, 3106.15629, 299217.6405, 1000]
    - [learner_rollouts, 3087.016542, 297211.8615, 1000]
    - [learner_rollouts, 3091.743812, 297734.6645, 1000]
    - [learner_rollouts, 3054.534118, 295808.0748, 1000]
    - [learner_rollouts, 3035.08231, 294523.4584, 1000]
    - [learner_rollouts, 3007.345499, 290851.2958, 1000]
    - [learner_rollouts, 3033.148499, 294025.217, 1000]
    - [learner_rollouts, 3049.163629, 293905.2945, 1000]
    - [learner_rollouts, 3060.326739, 296195.4808, 1000]
    - [learner_rollouts, 3095.118467, 298876.79, 1000]
    - [learner_rollouts, 3028.807367, 292754.2586, 1000]
    - [learner_rollouts, 3099.823615, 298709.2323, 1000]
    - [learner_rollouts, 3097.721638, 297728.2576, 1000]
    - [learner_rollouts, 3017.972778, 291663.6878, 1000]
    - [learner_rollouts, 3067.441254, 296201.5531, 1000]
    - [learner_rollouts, 3026.884318, 292613.6378, 1000]
    - [learner_rollouts, 3057.945327, 295248.5953, 1000]
    - [learner_rollouts, 3076.996691, 297397.1121, 1000]
    - [learner_rollouts, 3070.676249, 296600.6253, 1000]
    - [learner_rollouts, 3053.546989, 293917.1263, 1000]
    - [learner_rollouts, 3129.034603, 301116.0881, 1000]
    - [learner_rollouts, 3070.71218, 298101.9235, 1000]
    - [learner_rollouts, 2968.093711, 289040.9627, 1000]
    - [learner_rollouts, 3042.177208, 293370.9685, 1000]
    - [learner_rollouts, 3080.617107, 297118.1457, 1000]
    - [learner_rollouts, 3004.400902, 291452.466, 1000]
    - [learner_rollouts, 2954.988395, 287194.08, 1000]
    - [learner_rollouts, 2980.992708, 289926.7219, 1000]
    - [learner_rollouts, 3075.289931, 296597.321, 1000]
    - [learner_rollouts, 2997.269626, 290232.3305, 1000]
    - [learner_rollouts, 2990.694617, 289583.6885, 1000]
    - [learner_rollouts, 3066.441575, 296250.914, 1000]
    - [learner_rollouts, 3070.84179, 295754.9135, 1000]
    - [learner_rollouts, 3080.588911, 297226.9492, 1000]
    - [learner_rollouts, 2963.049308, 288092.2145, 1000]
    - [learner_rollouts, 3051.899038, 293658.26, 1000]
    - [learner_rollouts, 3006.624102, 291199.7864, 1000]
    - [learner_rollouts, 3073.117115, 296776.8497, 1000]
    - [learner_rollouts, 3020.943982, 291980.0971, 1000]
    - [learner_rollouts, 3081.05566, 296814.5361, 1000]
    - [learner_rollouts, 2977.323692, 289481.611, 1000]
    - [learner_rollouts, 3073.842648, 297315.9221, 1000]
    - [learner_rollouts, 3018.597217, 291578.0569, 1000]
    - [learner_rollouts, 3036.416993, 293287.1631, 1000]
    - [learner_rollouts, 2972.390347, 288727.1754, 1000]
    - [learner_rollouts, 3019.644645, 292229.5857, 1000]
    - [learner_rollouts, 3098.326763, 300508.6264, 1000]
    - [learner_rollouts, 2986.925733, 290768.4103, 1000]
    - [learner_rollouts, 3082.460917, 297849.8055, 1000]
    - [learner_rollouts, 3069.002395, 295677.2759, 1000]
    - [learner_rollouts, 3090.445326, 298304.7484, 1000]
    - [learner_rollouts, 2996.727434, 290316.1796, 1000]
    - [learner_rollouts, 2998.270356, 290641.4662, 1000]
    - [learner_rollouts, 2945.546962, 286982.6329, 1000]
wasserstein:
  w1: 0.3254349045
  w2: 0.3502046449
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 10.74005211

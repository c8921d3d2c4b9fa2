# treward evaluate --reward runs/hop/std_shipped_s1/reward.yaml --policy runs/hop/std_shipped_s1/policy.bin --bag runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
reward_expression: 0.8722*foot_joint + 0.09263*rootz_vel - 79.02*foot_joint*rootz_vel + 265.3*rootz + 1.719*rootz*foot_joint + 0.2803*rootz*rootz_vel - 148.5*rootz*foot_joint*rootz_vel + 265.6*rootx_vel + 432.7*rootz*rootx_vel + 6.83*foot_joint*rootx_vel + 11.93*rootz*foot_joint*rootx_vel + 128*rootz^2
reward_parameters: 12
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
  policy_file: runs/hop/std_shipped_s1/policy.bin
  pooled:
    episodes: 30
    return_mean: 2652.667696
    return_std: 72.04936024
    mean_x_velocity: 1.681868242
    mean_length: 990.1
  std_of_seed_means: 32.81358401
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2608.254068
        return_std: 98.57875543
        mean_x_velocity: 1.694343326
        mean_length: 970.3
        returns: [2641.796071, 2679.229772, 2641.028055, 2612.410711, 2470.908567, 2666.274703, 2635.544776, 2385.978514, 2740.700753, 2608.668755]
        x_velocities: [1.642543918, 1.679988893, 1.641802211, 1.613153813, 1.783344776, 1.667068874, 1.636312389, 1.928407967, 1.741424119, 1.609386295]
        lengths: [1000, 1000, 1000, 1000, 888, 1000, 1000, 815, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2686.522221
        return_std: 47.07178843
        mean_x_velocity: 1.68727832
        mean_length: 1000
        returns: [2618.260825, 2695.997021, 2734.800969, 2766.761568, 2653.246722, 2752.301747, 2681.944038, 2655.573573, 2653.854838, 2652.480907]
        x_velocities: [1.619030695, 1.69677519, 1.735560016, 1.767546218, 1.653985591, 1.75303617, 1.682683506, 1.656326848, 1.654615246, 1.653223719]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2663.226798
        return_std: 20.23889229
        mean_x_velocity: 1.66398308
        mean_length: 1000
        returns: [2662.514531, 2684.365712, 2651.200038, 2680.427619, 2676.003476, 2692.911271, 2622.057891, 2657.815369, 2662.70743, 2642.264647]
        x_velocities: [1.663267183, 1.685062642, 1.651945593, 1.681179734, 1.676762927, 1.69363733, 1.622844113, 1.658588215, 1.663504653, 1.64303841]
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
return_ratio: 0.915888181
correlation:
  pearson: 0.9961274683
  pearson_without_learner: 0.9999018941
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 214784.6152, 615]
    - [expert_policy_rollouts, 2415.016147, 243576.8869, 694]
    - [expert_policy_rollouts, 3387.591443, 355550.877, 1000]
    - [expert_policy_rollouts, 2084.353348, 212106.0055, 609]
    - [expert_policy_rollouts, 3296.192459, 348046.2538, 1000]
    - [expert_policy_rollouts, 2962.441948, 302671.8005, 857]
    - [expert_policy_rollouts, 2101.138328, 214016.186, 615]
    - [expert_policy_rollouts, 3376.881325, 354568.6582, 1000]
    - [expert_policy_rollouts, 1881.148712, 193437.8109, 558]
    - [expert_policy_rollouts, 1892.253901, 194350.4624, 561]
    - [expert_policy_rollouts, 3342.698954, 350515.5151, 1000]
    - [expert_policy_rollouts, 2858.172387, 292538.8319, 827]
    - [expert_policy_rollouts, 2063.049775, 209602.6313, 603]
    - [expert_policy_rollouts, 2754.524868, 283129.1351, 803]
    - [expert_policy_rollouts, 1902.00548, 195172.1209, 563]
    - [expert_policy_rollouts, 2355.665594, 240461.3219, 690]
    - [expert_policy_rollouts, 3411.334743, 353121.8686, 1000]
    - [expert_policy_rollouts, 3313.238531, 348757.6438, 1000]
    - [expert_policy_rollouts, 3347.450402, 352024.483, 1000]
    - [expert_policy_rollouts, 2111.066679, 215296.2481, 617]
    - [expert_policy_rollouts, 2801.170187, 287679.4487, 814]
    - [expert_policy_rollouts, 1902.301164, 195316.5693, 564]
    - [expert_policy_rollouts, 2198.966202, 224297.2536, 640]
    - [expert_policy_rollouts, 3354.748848, 352733.8908, 1000]
    - [expert_policy_rollouts, 3388.446619, 354552.9374, 1000]
    - [expert_policy_rollouts, 3355.262676, 351595.8388, 1000]
    - [expert_policy_rollouts, 2391.464557, 243238.0897, 693]
    - [expert_policy_rollouts, 2804.322816, 289315.3623, 819]
    - [expert_policy_rollouts, 2843.594141, 293941.7336, 830]
    - [expert_policy_rollouts, 1939.166559, 198575.0236, 573]
    - [expert_policy_rollouts, 3377.31092, 353143.8257, 1000]
    - [expert_policy_rollouts, 2817.246567, 291318.3221, 824]
    - [expert_policy_rollouts, 2829.605766, 292289.4145, 826]
    - [expert_policy_rollouts, 2195.366114, 224352.5856, 640]
    - [expert_policy_rollouts, 1964.933583, 201618.8031, 578]
    - [expert_policy_rollouts, 1925.718408, 197515.0947, 570]
    - [expert_policy_rollouts, 3336.98401, 349454.5744, 1000]
    - [expert_policy_rollouts, 1969.879389, 202047.1541, 578]
    - [expert_policy_rollouts, 3339.269664, 351357.5298, 1000]
    - [expert_policy_rollouts, 2613.449208, 262142.7617, 744]
    - [expert_policy_rollouts, 2115.782163, 215081.4975, 614]
    - [expert_policy_rollouts, 3026.759532, 313525.3736, 886]
    - [expert_policy_rollouts, 1909.161281, 195968.5756, 564]
    - [expert_policy_rollouts, 3377.520915, 352676.5671, 1000]
    - [expert_policy_rollouts, 3404.78196, 355523.4771, 1000]
    - [expert_policy_rollouts, 1950.96442, 200560.8647, 575]
    - [expert_policy_rollouts, 1898.119469, 194958.0667, 562]
    - [expert_policy_rollouts, 1970.540393, 202233.3077, 582]
    - [expert_policy_rollouts, 3020.859916, 312778.059, 884]
    - [expert_policy_rollouts, 3381.750612, 353597.6591, 1000]
    - [non_expert_policy_rollouts, 540.9842744, 47198.34923, 174]
    - [non_expert_policy_rollouts, 545.5255818, 47630.24967, 176]
    - [non_expert_policy_rollouts, 541.1590557, 47198.82812, 174]
    - [non_expert_policy_rollouts, 543.0863819, 47187.58952, 174]
    - [non_expert_policy_rollouts, 541.8253137, 47321.8169, 174]
    - [non_expert_policy_rollouts, 546.4280025, 47661.52098, 176]
    - [non_expert_policy_rollouts, 542.4153959, 47313.99568, 174]
    - [non_expert_policy_rollouts, 566.6236106, 50014.09287, 182]
    - [non_expert_policy_rollouts, 544.4183423, 47456.40019, 175]
    - [non_expert_policy_rollouts, 545.4462927, 47584.61315, 176]
    - [non_expert_policy_rollouts, 546.3284502, 48473.8216, 178]
    - [non_expert_policy_rollouts, 548.9950349, 48130.22825, 178]
    - [non_expert_policy_rollouts, 542.7284825, 47181.50696, 174]
    - [non_expert_policy_rollouts, 539.9765712, 47106.05857, 174]
    - [non_expert_policy_rollouts, 542.821074, 47413.86556, 175]
    - [non_expert_policy_rollouts, 546.5391838, 47751.91107, 176]
    - [non_expert_policy_rollouts, 542.6164225, 47557.48416, 176]
    - [non_expert_policy_rollouts, 548.6345585, 47954.80559, 177]
    - [non_expert_policy_rollouts, 540.2408069, 47162.18709, 174]
    - [non_expert_policy_rollouts, 544.1410666, 47485.84451, 175]
    - [non_expert_policy_rollouts, 539.5196453, 46940.54353, 173]
    - [non_expert_policy_rollouts, 537.172122, 46811.30273, 173]
    - [non_expert_policy_rollouts, 540.173977, 47145.26876, 174]
    - [non_expert_policy_rollouts, 536.7135174, 46825.09264, 173]
    - [non_expert_policy_rollouts, 541.5321629, 47216.40456, 174]
    - [non_expert_policy_rollouts, 541.9099782, 47230.26491, 175]
    - [non_expert_policy_rollouts, 546.7835393, 47832.9081, 176]
    - [non_expert_policy_rollouts, 545.5761153, 47474.07092, 175]
    - [non_expert_policy_rollouts, 567.154999, 49948.12431, 182]
    - [non_expert_policy_rollouts, 541.3154225, 47221.78105, 174]
    - [non_expert_policy_rollouts, 540.7336754, 47179.33693, 174]
    - [non_expert_policy_rollouts, 537.6635674, 46767.97027, 173]
    - [non_expert_policy_rollouts, 556.2994601, 48716.60728, 178]
    - [non_expert_policy_rollouts, 545.2089226, 47583.08841, 176]
    - [non_expert_policy_rollouts, 545.3301343, 47631.94209, 176]
    - [non_expert_policy_rollouts, 535.8658241, 46696.85788, 173]
    - [non_expert_policy_rollouts, 543.4341056, 47341.64895, 175]
    - [non_expert_policy_rollouts, 543.5913134, 47379.70529, 175]
    - [non_expert_policy_rollouts, 548.4210051, 47941.06166, 177]
    - [non_expert_policy_rollouts, 543.928883, 47462.00697, 175]
    - [non_expert_policy_rollouts, 543.4709484, 47458.55377, 175]
    - [non_expert_policy_rollouts, 541.546891, 47229.6537, 175]
    - [non_expert_policy_rollouts, 537.6922492, 46818.28285, 173]
    - [non_expert_policy_rollouts, 541.944941, 47294.5586, 174]
    - [non_expert_policy_rollouts, 555.7256498, 49327.90287, 181]
    - [non_expert_policy_rollouts, 541.4158308, 47180.51039, 174]
    - [non_expert_policy_rollouts, 541.323877, 47252.09641, 174]
    - [non_expert_policy_rollouts, 557.9607629, 49096.05849, 179]
    - [non_expert_policy_rollouts, 546.5680869, 48362.78288, 178]
    - [non_expert_policy_rollouts, 542.4999961, 47273.36109, 175]
    - [learner_rollouts, 2607.151742, 297754.7605, 1000]
    - [learner_rollouts, 2676.335518, 296882.8944, 1000]
    - [learner_rollouts, 2649.783489, 297603.8692, 1000]
    - [learner_rollouts, 2651.782287, 299589.0119, 1000]
    - [learner_rollouts, 2679.956805, 300362.6739, 1000]
    - [learner_rollouts, 2660.358501, 301640.3194, 1000]
    - [learner_rollouts, 2636.13627, 296674.2174, 1000]
    - [learner_rollouts, 2652.278982, 302567.2464, 1000]
    - [learner_rollouts, 2610.286937, 297004.4805, 1000]
    - [learner_rollouts, 2652.511967, 300655.6032, 1000]
    - [learner_rollouts, 2653.156251, 303627.2301, 1000]
    - [learner_rollouts, 2660.229498, 299352.4264, 1000]
    - [learner_rollouts, 2654.023817, 300171.748, 1000]
    - [learner_rollouts, 2661.00722, 297944.1517, 1000]
    - [learner_rollouts, 2619.975623, 297996.7172, 1000]
    - [learner_rollouts, 2665.733133, 301184.8964, 1000]
    - [learner_rollouts, 2666.123577, 297205.0155, 1000]
    - [learner_rollouts, 2649.633431, 301091.8936, 1000]
    - [learner_rollouts, 2582.744938, 294261.3948, 1000]
    - [learner_rollouts, 2643.705231, 295358.8437, 1000]
    - [learner_rollouts, 2685.615936, 298014.717, 1000]
    - [learner_rollouts, 2634.354073, 300578.7475, 1000]
    - [learner_rollouts, 2883.342823, 306534.9709, 1000]
    - [learner_rollouts, 2667.731254, 299868.1411, 1000]
    - [learner_rollouts, 2667.397909, 304609.9903, 1000]
    - [learner_rollouts, 2627.524887, 298225.0186, 1000]
    - [learner_rollouts, 2610.367566, 297583.1937, 1000]
    - [learner_rollouts, 2665.382396, 303139.5022, 1000]
    - [learner_rollouts, 2654.995228, 302749.7278, 1000]
    - [learner_rollouts, 2698.358931, 284712.2863, 941]
    - [learner_rollouts, 2738.01041, 301898.426, 1000]
    - [learner_rollouts, 2643.787842, 295602.4291, 1000]
    - [learner_rollouts, 2595.991186, 298038.7202, 1000]
    - [learner_rollouts, 2638.588299, 301433.028, 1000]
    - [learner_rollouts, 2645.906648, 298099.885, 1000]
    - [learner_rollouts, 2673.484714, 299438.8342, 1000]
    - [learner_rollouts, 2682.719934, 298847.5355, 1000]
    - [learner_rollouts, 2922.498113, 308834.3048, 1000]
    - [learner_rollouts, 2695.46557, 300692.5295, 1000]
    - [learner_rollouts, 2643.24622, 299920.2573, 1000]
    - [learner_rollouts, 2644.872611, 301144.3954, 1000]
    - [learner_rollouts, 2696.165191, 299994.8222, 1000]
    - [learner_rollouts, 2666.636379, 299188.7932, 1000]
    - [learner_rollouts, 2681.901258, 301675.0754, 1000]
    - [learner_rollouts, 2351.300407, 248213.7721, 853]
    - [learner_rollouts, 2584.272072, 295939.2117, 1000]
    - [learner_rollouts, 2705.233301, 299946.3176, 1000]
    - [learner_rollouts, 2709.111568, 301818.0448, 1000]
    - [learner_rollouts, 2628.853157, 299120.9186, 1000]
    - [learner_rollouts, 2686.126482, 306738.9077, 1000]
wasserstein:
  w1: 0.3964370662
  w2: 0.4353274985
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 29703
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 18.42522501

# treward evaluate --reward /work/main/runs/results_hopper_standard/irl_manual/reward.yaml --policy /work/main/runs/results_hopper_standard/irl_manual/policy.bin --bag runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
reward_expression: 324.2*rootx_vel + 376.8*rootz + 48.06*rooty^2 + 118.6*rooty_vel^2
reward_parameters: 4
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
  policy_file: /work/main/runs/results_hopper_standard/irl_manual/policy.bin
  pooled:
    episodes: 30
    return_mean: 1551.001816
    return_std: 568.6491982
    mean_x_velocity: 0.6329475573
    mean_length: 962.8
  std_of_seed_means: 62.2283632
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1463.030516
        return_std: 590.3639227
        mean_x_velocity: 0.4639938734
        mean_length: 1000
        returns: [982.1758154, 2123.085507, 982.0702653, 983.1698355, 983.19888, 2168.285273, 2315.603394, 2127.140844, 982.2162706, 983.3590727]
        x_velocities: [-0.01682407401, 1.123976994, -0.01693190011, -0.01582788938, -0.01579910565, 1.16922385, 1.316510925, 1.128032407, -0.01678407365, -0.01563839981]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1597.071099
        return_std: 556.3195981
        mean_x_velocity: 0.7149500839
        mean_length: 946.2
        returns: [981.8714323, 2141.026474, 982.2308104, 2123.028361, 2196.006211, 1642.650728, 982.594401, 2400.946197, 1537.942497, 982.4138758]
        x_velocities: [-0.01713538091, 1.141948932, -0.01676928305, 1.123921373, 1.19691612, 1.202888508, -0.01640646224, 1.401855071, 1.148868913, -0.01658695198]
        lengths: [1000, 1000, 1000, 1000, 1000, 746, 1000, 1000, 716, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1592.903834
        return_std: 548.130977
        mean_x_velocity: 0.7198987146
        mean_length: 942.2
        returns: [1521.838818, 2075.382217, 982.1198056, 2111.397729, 982.4613108, 2300.865455, 982.9669171, 982.2578065, 1692.5288, 2297.219477]
        x_velocities: [1.165670307, 1.185524329, -0.0169088638, 1.112287593, -0.01653860244, 1.301752622, -0.0160315708, -0.01674236182, 1.201874215, 1.29809948]
        lengths: [703, 950, 1000, 1000, 1000, 1000, 1000, 1000, 769, 1000]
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
return_ratio: 0.5355153359
correlation:
  pearson: 0.8929044424
  pearson_without_learner: 0.9998898796
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 190445.2005, 615]
    - [expert_policy_rollouts, 2415.016147, 215848.1532, 694]
    - [expert_policy_rollouts, 3387.591443, 312421.1051, 1000]
    - [expert_policy_rollouts, 2084.353348, 188357.8833, 609]
    - [expert_policy_rollouts, 3296.192459, 308185.1613, 1000]
    - [expert_policy_rollouts, 2962.441948, 267009.5865, 857]
    - [expert_policy_rollouts, 2101.138328, 190016.9965, 615]
    - [expert_policy_rollouts, 3376.881325, 311994.5618, 1000]
    - [expert_policy_rollouts, 1881.148712, 172283.4971, 558]
    - [expert_policy_rollouts, 1892.253901, 172997.6003, 561]
    - [expert_policy_rollouts, 3342.698954, 309109.3919, 1000]
    - [expert_policy_rollouts, 2858.172387, 257966.6721, 827]
    - [expert_policy_rollouts, 2063.049775, 186298.5356, 603]
    - [expert_policy_rollouts, 2754.524868, 249969.2417, 803]
    - [expert_policy_rollouts, 1902.00548, 173596.6296, 563]
    - [expert_policy_rollouts, 2355.665594, 213400.8753, 690]
    - [expert_policy_rollouts, 3411.334743, 311883.9331, 1000]
    - [expert_policy_rollouts, 3313.238531, 308566.0559, 1000]
    - [expert_policy_rollouts, 3347.450402, 310233.4267, 1000]
    - [expert_policy_rollouts, 2111.066679, 190976.1094, 617]
    - [expert_policy_rollouts, 2801.170187, 253824.1586, 814]
    - [expert_policy_rollouts, 1902.301164, 173834.9296, 564]
    - [expert_policy_rollouts, 2198.966202, 198805.9609, 640]
    - [expert_policy_rollouts, 3354.748848, 310516.2414, 1000]
    - [expert_policy_rollouts, 3388.446619, 311783.5864, 1000]
    - [expert_policy_rollouts, 3355.262676, 309554.9404, 1000]
    - [expert_policy_rollouts, 2391.464557, 215320.9671, 693]
    - [expert_policy_rollouts, 2804.322816, 255353.9645, 819]
    - [expert_policy_rollouts, 2843.594141, 259237.2752, 830]
    - [expert_policy_rollouts, 1939.166559, 176627.2552, 573]
    - [expert_policy_rollouts, 3377.31092, 310556.3386, 1000]
    - [expert_policy_rollouts, 2817.246567, 257110.5502, 824]
    - [expert_policy_rollouts, 2829.605766, 257855.8163, 826]
    - [expert_policy_rollouts, 2195.366114, 198837.4214, 640]
    - [expert_policy_rollouts, 1964.933583, 178865.2219, 578]
    - [expert_policy_rollouts, 1925.718408, 175692.0614, 570]
    - [expert_policy_rollouts, 3336.98401, 308292.6506, 1000]
    - [expert_policy_rollouts, 1969.879389, 179035.0008, 578]
    - [expert_policy_rollouts, 3339.269664, 309807.9259, 1000]
    - [expert_policy_rollouts, 2613.449208, 232235.1043, 744]
    - [expert_policy_rollouts, 2115.782163, 190535.6012, 614]
    - [expert_policy_rollouts, 3026.759532, 276748.2006, 886]
    - [expert_policy_rollouts, 1909.161281, 174230.6832, 564]
    - [expert_policy_rollouts, 3377.520915, 310297.4994, 1000]
    - [expert_policy_rollouts, 3404.78196, 312061.7919, 1000]
    - [expert_policy_rollouts, 1950.96442, 177906.7937, 575]
    - [expert_policy_rollouts, 1898.119469, 173407.8327, 562]
    - [expert_policy_rollouts, 1970.540393, 179595.3236, 582]
    - [expert_policy_rollouts, 3020.859916, 276224.2395, 884]
    - [expert_policy_rollouts, 3381.750612, 310885.9589, 1000]
    - [non_expert_policy_rollouts, 540.9842744, 45299.11347, 174]
    - [non_expert_policy_rollouts, 545.5255818, 45787.42652, 176]
    - [non_expert_policy_rollouts, 541.1590557, 45310.98708, 174]
    - [non_expert_policy_rollouts, 543.0863819, 45326.27833, 174]
    - [non_expert_policy_rollouts, 541.8253137, 45384.59915, 174]
    - [non_expert_policy_rollouts, 546.4280025, 45817.13338, 176]
    - [non_expert_policy_rollouts, 542.4153959, 45370.21863, 174]
    - [non_expert_policy_rollouts, 566.6236106, 47874.31203, 182]
    - [non_expert_policy_rollouts, 544.4183423, 45582.34054, 175]
    - [non_expert_policy_rollouts, 545.4462927, 45754.47517, 176]
    - [non_expert_policy_rollouts, 546.3284502, 46464.95611, 178]
    - [non_expert_policy_rollouts, 548.9950349, 46291.44551, 178]
    - [non_expert_policy_rollouts, 542.7284825, 45322.45353, 174]
    - [non_expert_policy_rollouts, 539.9765712, 45250.05482, 174]
    - [non_expert_policy_rollouts, 542.821074, 45537.60052, 175]
    - [non_expert_policy_rollouts, 546.5391838, 45865.89973, 176]
    - [non_expert_policy_rollouts, 542.6164225, 45744.80439, 176]
    - [non_expert_policy_rollouts, 548.6345585, 46091.56505, 177]
    - [non_expert_policy_rollouts, 540.2408069, 45288.97084, 174]
    - [non_expert_policy_rollouts, 544.1410666, 45599.6274, 175]
    - [non_expert_policy_rollouts, 539.5196453, 45059.1005, 173]
    - [non_expert_policy_rollouts, 537.172122, 44966.29056, 173]
    - [non_expert_policy_rollouts, 540.173977, 45284.4706, 174]
    - [non_expert_policy_rollouts, 536.7135174, 44955.57862, 173]
    - [non_expert_policy_rollouts, 541.5321629, 45310.62248, 174]
    - [non_expert_policy_rollouts, 541.9099782, 45447.57556, 175]
    - [non_expert_policy_rollouts, 546.7835393, 45910.92389, 176]
    - [non_expert_policy_rollouts, 545.5761153, 45585.04805, 175]
    - [non_expert_policy_rollouts, 567.154999, 47838.64607, 182]
    - [non_expert_policy_rollouts, 541.3154225, 45335.87863, 174]
    - [non_expert_policy_rollouts, 540.7336754, 45299.8568, 174]
    - [non_expert_policy_rollouts, 537.6635674, 44960.5947, 173]
    - [non_expert_policy_rollouts, 556.2994601, 46655.09257, 178]
    - [non_expert_policy_rollouts, 545.2089226, 45760.1016, 176]
    - [non_expert_policy_rollouts, 545.3301343, 45790.64233, 176]
    - [non_expert_policy_rollouts, 535.8658241, 44907.38587, 173]
    - [non_expert_policy_rollouts, 543.4341056, 45508.30079, 175]
    - [non_expert_policy_rollouts, 543.5913134, 45538.30933, 175]
    - [non_expert_policy_rollouts, 548.4210051, 46099.84723, 177]
    - [non_expert_policy_rollouts, 543.928883, 45592.27575, 175]
    - [non_expert_policy_rollouts, 543.4709484, 45571.56656, 175]
    - [non_expert_policy_rollouts, 541.546891, 45449.9396, 175]
    - [non_expert_policy_rollouts, 537.6922492, 44978.63952, 173]
    - [non_expert_policy_rollouts, 541.944941, 45379.71898, 174]
    - [non_expert_policy_rollouts, 555.7256498, 47323.37072, 181]
    - [non_expert_policy_rollouts, 541.4158308, 45286.91215, 174]
    - [non_expert_policy_rollouts, 541.323877, 45348.01427, 174]
    - [non_expert_policy_rollouts, 557.9607629, 47005.25263, 179]
    - [non_expert_policy_rollouts, 546.5680869, 46393.39227, 178]
    - [non_expert_policy_rollouts, 542.4999961, 45488.18172, 175]
    - [learner_rollouts, 982.2410585, 193241.4757, 1000]
    - [learner_rollouts, 982.2798826, 193213.1125, 1000]
    - [learner_rollouts, 983.037302, 193280.1653, 1000]
    - [learner_rollouts, 981.9794817, 193209.8173, 1000]
    - [learner_rollouts, 2078.161834, 258434.2616, 1000]
    - [learner_rollouts, 982.5252859, 193269.3867, 1000]
    - [learner_rollouts, 982.8221466, 193277.9908, 1000]
    - [learner_rollouts, 2353.124725, 272031.2434, 1000]
    - [learner_rollouts, 982.6782211, 193269.0283, 1000]
    - [learner_rollouts, 982.0567521, 193233.1341, 1000]
    - [learner_rollouts, 2121.738165, 258041.8209, 1000]
    - [learner_rollouts, 2119.058911, 258440.9818, 1000]
    - [learner_rollouts, 2330.105801, 271473.4784, 1000]
    - [learner_rollouts, 982.5207159, 193259.9734, 1000]
    - [learner_rollouts, 981.7255565, 193191.7937, 1000]
    - [learner_rollouts, 2274.028845, 266965.0963, 1000]
    - [learner_rollouts, 982.3597523, 193258.394, 1000]
    - [learner_rollouts, 969.9079582, 117468.686, 461]
    - [learner_rollouts, 982.556745, 193257.0612, 1000]
    - [learner_rollouts, 982.7985406, 193275.446, 1000]
    - [learner_rollouts, 2157.653492, 260794.5243, 1000]
    - [learner_rollouts, 982.2338764, 193249.3751, 1000]
    - [learner_rollouts, 982.049464, 193228.9555, 1000]
    - [learner_rollouts, 982.1496004, 193240.4112, 1000]
    - [learner_rollouts, 982.6557366, 193268.6953, 1000]
    - [learner_rollouts, 982.5195054, 193264.8288, 1000]
    - [learner_rollouts, 2071.182425, 255298.5746, 1000]
    - [learner_rollouts, 2094.954502, 256109.846, 1000]
    - [learner_rollouts, 2164.566696, 258020.405, 992]
    - [learner_rollouts, 982.101666, 193224.8377, 1000]
    - [learner_rollouts, 981.7224741, 193026.9114, 1000]
    - [learner_rollouts, 982.9011824, 193276.96, 1000]
    - [learner_rollouts, 982.4469627, 193252.3386, 1000]
    - [learner_rollouts, 961.0781461, 116669.604, 458]
    - [learner_rollouts, 2095.748901, 256019.0721, 1000]
    - [learner_rollouts, 982.5127895, 193273.0941, 1000]
    - [learner_rollouts, 982.0816387, 193238.6645, 1000]
    - [learner_rollouts, 2085.363259, 255344.5549, 1000]
    - [learner_rollouts, 2190.184161, 261643.7578, 1000]
    - [learner_rollouts, 982.7925518, 193273.5682, 1000]
    - [learner_rollouts, 982.3416996, 193256.9024, 1000]
    - [learner_rollouts, 982.404773, 193254.6051, 1000]
    - [learner_rollouts, 2095.762928, 256059.383, 1000]
    - [learner_rollouts, 981.736594, 193171.3296, 1000]
    - [learner_rollouts, 2143.814162, 261379.1009, 1000]
    - [learner_rollouts, 982.9551985, 193291.0218, 1000]
    - [learner_rollouts, 2374.300696, 273285.7124, 1000]
    - [learner_rollouts, 2103.218153, 256834.1546, 1000]
    - [learner_rollouts, 1707.28442, 202147.7904, 773]
    - [learner_rollouts, 1556.840869, 186546.8113, 721]
wasserstein:
  w1: 0.5637161471
  w2: 0.606272074
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 28884
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 14.97774572

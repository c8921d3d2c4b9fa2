# treward evaluate --reward /work/main/runs/results_hopper/irl_random/reward.yaml --policy /work/main/runs/results_hopper/irl_random/policy.bin --bag /work/main/runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
reward_expression: -1.214*rootz*rooty_vel + 3.11*rootz*foot_joint*rootx_vel - 0.1473*rootz*rooty_vel*foot_joint_vel + 1.038*rooty*leg_joint*leg_joint_vel - 0.5961*thigh_joint*foot_joint*rootz_vel + 0.2752*thigh_joint*rootz_vel^2 + 1.973*thigh_joint*rootz_vel*rooty_vel + 4.182*foot_joint^2*rootx_vel + 20.38*rootx_vel*rooty_vel^2 + 0.2878*thigh_joint_vel^2*foot_joint_vel
reward_parameters: 10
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
  policy_file: /work/main/runs/results_hopper/irl_random/policy.bin
  pooled:
    episodes: 30
    return_mean: 168.2549593
    return_std: 1.238869709
    mean_x_velocity: 0.9107252914
    mean_length: 88.1
  std_of_seed_means: 0.1904986675
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 168.343404
        return_std: 0.9686069664
        mean_x_velocity: 0.9116613084
        mean_length: 88.1
        returns: [167.1888019, 169.6484473, 168.630297, 169.7303086, 168.3310333, 167.1349339, 167.8575159, 167.1790036, 169.4749118, 168.2587863]
        x_velocities: [0.9224613401, 0.9069197952, 0.9170059607, 0.886642679, 0.9136049453, 0.9000181154, 0.9082197569, 0.9223576174, 0.9266068362, 0.9127760376]
        lengths: [87, 89, 88, 90, 88, 88, 88, 87, 88, 88]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 168.431118
        return_std: 1.577279965
        mean_x_velocity: 0.910684745
        mean_length: 88.2
        returns: [168.4794111, 165.5292143, 168.8654419, 166.8695441, 167.3869944, 168.7749919, 170.6752488, 169.7581143, 170.5995028, 167.3727159]
        x_velocities: [0.9152903817, 0.9255024388, 0.8981182351, 0.9410851148, 0.9247363083, 0.9186568422, 0.8971358613, 0.90814487, 0.8754653854, 0.9027120128]
        lengths: [88, 86, 89, 86, 87, 88, 90, 89, 91, 88]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 167.990356
        return_std: 1.034172953
        mean_x_velocity: 0.9098298209
        mean_length: 88
        returns: [166.1762049, 165.8446704, 168.4970727, 169.0282163, 168.2413714, 168.007906, 168.8515979, 168.2562968, 168.3121903, 168.6880336]
        x_velocities: [0.9108204148, 0.9291822633, 0.915492705, 0.8999491216, 0.9125905718, 0.8884777734, 0.9195145862, 0.9127524818, 0.9133914207, 0.8961268707]
        lengths: [87, 86, 88, 89, 88, 89, 88, 88, 88, 89]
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
return_ratio: 0.05809349166
correlation:
  pearson: 0.6098870952
  pearson_without_learner: 0.228517687
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 2692.861418, 615]
    - [expert_policy_rollouts, 2415.016147, 5259.650346, 694]
    - [expert_policy_rollouts, 3387.591443, -3944.382194, 1000]
    - [expert_policy_rollouts, 2084.353348, 2684.193004, 609]
    - [expert_policy_rollouts, 3296.192459, -6481.481064, 1000]
    - [expert_policy_rollouts, 2962.441948, 3166.206446, 857]
    - [expert_policy_rollouts, 2101.138328, 1124.968303, 615]
    - [expert_policy_rollouts, 3376.881325, -5462.036111, 1000]
    - [expert_policy_rollouts, 1881.148712, 2348.827296, 558]
    - [expert_policy_rollouts, 1892.253901, 938.7986925, 561]
    - [expert_policy_rollouts, 3342.698954, -5281.206227, 1000]
    - [expert_policy_rollouts, 2858.172387, 2783.410848, 827]
    - [expert_policy_rollouts, 2063.049775, 1817.226923, 603]
    - [expert_policy_rollouts, 2754.524868, 2224.351525, 803]
    - [expert_policy_rollouts, 1902.00548, 2268.715827, 563]
    - [expert_policy_rollouts, 2355.665594, -319.6814422, 690]
    - [expert_policy_rollouts, 3411.334743, 1431.761033, 1000]
    - [expert_policy_rollouts, 3313.238531, -6230.545377, 1000]
    - [expert_policy_rollouts, 3347.450402, -5846.76951, 1000]
    - [expert_policy_rollouts, 2111.066679, 2178.539102, 617]
    - [expert_policy_rollouts, 2801.170187, 1479.197159, 814]
    - [expert_policy_rollouts, 1902.301164, 3643.856663, 564]
    - [expert_policy_rollouts, 2198.966202, 2773.542221, 640]
    - [expert_policy_rollouts, 3354.748848, -3951.712549, 1000]
    - [expert_policy_rollouts, 3388.446619, -3504.899572, 1000]
    - [expert_policy_rollouts, 3355.262676, -4001.184175, 1000]
    - [expert_policy_rollouts, 2391.464557, 3851.249703, 693]
    - [expert_policy_rollouts, 2804.322816, 253.68657, 819]
    - [expert_policy_rollouts, 2843.594141, -322.1614009, 830]
    - [expert_policy_rollouts, 1939.166559, 238.1172663, 573]
    - [expert_policy_rollouts, 3377.31092, -4290.983364, 1000]
    - [expert_policy_rollouts, 2817.246567, -369.9528398, 824]
    - [expert_policy_rollouts, 2829.605766, -399.5623669, 826]
    - [expert_policy_rollouts, 2195.366114, 2827.4659, 640]
    - [expert_policy_rollouts, 1964.933583, 627.8060122, 578]
    - [expert_policy_rollouts, 1925.718408, 432.4761766, 570]
    - [expert_policy_rollouts, 3336.98401, -5146.461754, 1000]
    - [expert_policy_rollouts, 1969.879389, 328.043036, 578]
    - [expert_policy_rollouts, 3339.269664, -4777.766473, 1000]
    - [expert_policy_rollouts, 2613.449208, 5136.189397, 744]
    - [expert_policy_rollouts, 2115.782163, 2349.81744, 614]
    - [expert_policy_rollouts, 3026.759532, 2218.488486, 886]
    - [expert_policy_rollouts, 1909.161281, 2567.788419, 564]
    - [expert_policy_rollouts, 3377.520915, -4643.830827, 1000]
    - [expert_policy_rollouts, 3404.78196, -4030.217591, 1000]
    - [expert_policy_rollouts, 1950.96442, -181.4691279, 575]
    - [expert_policy_rollouts, 1898.119469, 3791.713339, 562]
    - [expert_policy_rollouts, 1970.540393, -707.7447786, 582]
    - [expert_policy_rollouts, 3020.859916, 3795.31715, 884]
    - [expert_policy_rollouts, 3381.750612, -4735.135306, 1000]
    - [non_expert_policy_rollouts, 540.9842744, -2899.490699, 174]
    - [non_expert_policy_rollouts, 545.5255818, -2584.940052, 176]
    - [non_expert_policy_rollouts, 541.1590557, -3155.62665, 174]
    - [non_expert_policy_rollouts, 543.0863819, -2654.17284, 174]
    - [non_expert_policy_rollouts, 541.8253137, -3152.988899, 174]
    - [non_expert_policy_rollouts, 546.4280025, -2933.423359, 176]
    - [non_expert_policy_rollouts, 542.4153959, -3076.496216, 174]
    - [non_expert_policy_rollouts, 566.6236106, -1640.2771, 182]
    - [non_expert_policy_rollouts, 544.4183423, -2812.147468, 175]
    - [non_expert_policy_rollouts, 545.4462927, -2985.247787, 176]
    - [non_expert_policy_rollouts, 546.3284502, -2363.008643, 178]
    - [non_expert_policy_rollouts, 548.9950349, -2474.078381, 178]
    - [non_expert_policy_rollouts, 542.7284825, -3418.368696, 174]
    - [non_expert_policy_rollouts, 539.9765712, -2897.706528, 174]
    - [non_expert_policy_rollouts, 542.821074, -2871.125608, 175]
    - [non_expert_policy_rollouts, 546.5391838, -2916.204661, 176]
    - [non_expert_policy_rollouts, 542.6164225, -2619.586527, 176]
    - [non_expert_policy_rollouts, 548.6345585, -2782.381274, 177]
    - [non_expert_policy_rollouts, 540.2408069, -3196.968567, 174]
    - [non_expert_policy_rollouts, 544.1410666, -2653.878317, 175]
    - [non_expert_policy_rollouts, 539.5196453, -3245.558581, 173]
    - [non_expert_policy_rollouts, 537.172122, -2866.297994, 173]
    - [non_expert_policy_rollouts, 540.173977, -2927.582281, 174]
    - [non_expert_policy_rollouts, 536.7135174, -2902.575556, 173]
    - [non_expert_policy_rollouts, 541.5321629, -3106.620481, 174]
    - [non_expert_policy_rollouts, 541.9099782, -2997.021482, 175]
    - [non_expert_policy_rollouts, 546.7835393, -2724.351213, 176]
    - [non_expert_policy_rollouts, 545.5761153, -3184.363625, 175]
    - [non_expert_policy_rollouts, 567.154999, -1622.367942, 182]
    - [non_expert_policy_rollouts, 541.3154225, -2729.387881, 174]
    - [non_expert_policy_rollouts, 540.7336754, -3041.880548, 174]
    - [non_expert_policy_rollouts, 537.6635674, -2873.510644, 173]
    - [non_expert_policy_rollouts, 556.2994601, -2544.674223, 178]
    - [non_expert_policy_rollouts, 545.2089226, -2958.310553, 176]
    - [non_expert_policy_rollouts, 545.3301343, -3041.329037, 176]
    - [non_expert_policy_rollouts, 535.8658241, -2844.338789, 173]
    - [non_expert_policy_rollouts, 543.4341056, -2866.422771, 175]
    - [non_expert_policy_rollouts, 543.5913134, -2899.767581, 175]
    - [non_expert_policy_rollouts, 548.4210051, -2727.693157, 177]
    - [non_expert_policy_rollouts, 543.928883, -2768.84271, 175]
    - [non_expert_policy_rollouts, 543.4709484, -2989.501612, 175]
    - [non_expert_policy_rollouts, 541.546891, -2792.357532, 175]
    - [non_expert_policy_rollouts, 537.6922492, -3277.184033, 173]
    - [non_expert_policy_rollouts, 541.944941, -3238.052866, 174]
    - [non_expert_policy_rollouts, 555.7256498, -1907.16984, 181]
    - [non_expert_policy_rollouts, 541.4158308, -3273.037332, 174]
    - [non_expert_policy_rollouts, 541.323877, -2990.611403, 174]
    - [non_expert_policy_rollouts, 557.9607629, -2303.118442, 179]
    - [non_expert_policy_rollouts, 546.5680869, -2777.48896, 178]
    - [non_expert_policy_rollouts, 542.4999961, -2791.744888, 175]
    - [learner_rollouts, 169.3264054, -11012.70225, 88]
    - [learner_rollouts, 168.995805, -11505.76058, 89]
    - [learner_rollouts, 169.2597871, -11057.80312, 88]
    - [learner_rollouts, 166.4670505, -11004.68738, 87]
    - [learner_rollouts, 167.6290354, -11261.90462, 88]
    - [learner_rollouts, 169.2345616, -11696.94984, 90]
    - [learner_rollouts, 169.1929735, -11378.10307, 89]
    - [learner_rollouts, 169.1184003, -11279.91339, 88]
    - [learner_rollouts, 170.1795847, -11645.47503, 90]
    - [learner_rollouts, 168.8430749, -11520.43629, 89]
    - [learner_rollouts, 166.7721464, -10951.60238, 87]
    - [learner_rollouts, 168.6894978, -11546.00596, 89]
    - [learner_rollouts, 168.1679995, -11276.26763, 88]
    - [learner_rollouts, 167.7606884, -11170.39773, 88]
    - [learner_rollouts, 168.908292, -11135.67969, 88]
    - [learner_rollouts, 169.7271488, -11471.76508, 89]
    - [learner_rollouts, 171.1745264, -11653.46285, 90]
    - [learner_rollouts, 167.0260537, -10926.55285, 87]
    - [learner_rollouts, 168.4291266, -11420.49011, 89]
    - [learner_rollouts, 170.6115984, -11287.24203, 89]
    - [learner_rollouts, 168.7195663, -11567.08912, 89]
    - [learner_rollouts, 168.2850202, -11196.67961, 88]
    - [learner_rollouts, 167.7620645, -11207.07817, 88]
    - [learner_rollouts, 168.7643556, -11597.92227, 89]
    - [learner_rollouts, 168.5889113, -11479.85574, 89]
    - [learner_rollouts, 168.1817728, -11224.90362, 88]
    - [learner_rollouts, 166.7559134, -11074.21804, 87]
    - [learner_rollouts, 167.7639489, -11306.71753, 88]
    - [learner_rollouts, 168.0679004, -11509.87789, 89]
    - [learner_rollouts, 166.0975662, -10672.21401, 86]
    - [learner_rollouts, 168.4171172, -11266.39219, 88]
    - [learner_rollouts, 168.5580424, -11076.06037, 88]
    - [learner_rollouts, 167.5907322, -11147.02177, 88]
    - [learner_rollouts, 165.9694257, -10673.31539, 86]
    - [learner_rollouts, 166.8915182, -10958.39453, 87]
    - [learner_rollouts, 169.0632435, -11705.89687, 90]
    - [learner_rollouts, 168.7768889, -11105.93139, 88]
    - [learner_rollouts, 167.1226795, -10614.99169, 86]
    - [learner_rollouts, 165.9864532, -10738.37648, 86]
    - [learner_rollouts, 168.3961168, -11358.82974, 89]
    - [learner_rollouts, 169.5621526, -11798.09547, 90]
    - [learner_rollouts, 169.7432781, -11365.58073, 89]
    - [learner_rollouts, 166.6686119, -11068.8558, 87]
    - [learner_rollouts, 167.2929742, -10965.09058, 87]
    - [learner_rollouts, 166.6111037, -10644.55382, 86]
    - [learner_rollouts, 169.5908106, -11632.50899, 90]
    - [learner_rollouts, 167.3744486, -11350.92241, 88]
    - [learner_rollouts, 169.656454, -11535.86538, 89]
    - [learner_rollouts, 166.4955428, -10651.56316, 86]
    - [learner_rollouts, 168.9416921, -11549.58536, 89]
wasserstein:
  w1: 7.508614697
  w2: 7.921278414
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 2643
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 7.465559989

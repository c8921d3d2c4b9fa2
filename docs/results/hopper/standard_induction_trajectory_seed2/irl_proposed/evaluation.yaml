# treward evaluate --reward runs/hopper_induction_trajectory_seed2/reward.yaml --policy runs/hopper_induction_trajectory_seed2/policy.bin --bag bags/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 2.073*foot_joint + 0.4796*rootz_vel - 106.3*foot_joint*rootz_vel + 401.1*rootz + 3.772*rootz*foot_joint + 0.8804*rootz*rootz_vel - 202.4*rootz*foot_joint*rootz_vel + 326.1*rootx_vel + 533.1*rootz*rootx_vel + 7.885*foot_joint*rootx_vel + 13.58*rootz*foot_joint*rootx_vel + 195.2*rootz^2 + 247.9*leg_joint^3 - 146*leg_joint^2*foot_joint - 230.6*leg_joint^2 - 603.3*rootz*leg_joint^2 + 2.087*leg_joint^2*thigh_joint_vel + 31.16*leg_joint^2*rootz_vel - 653.8*rooty*leg_joint^2 + 93.43*leg_joint*foot_joint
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
  policy_file: runs/hopper_induction_trajectory_seed2/policy.bin
  pooled:
    episodes: 30
    return_mean: 2185.929233
    return_std: 125.8853947
    mean_x_velocity: 1.1867094
    mean_length: 1000
  std_of_seed_means: 55.34204357
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2222.493745
        return_std: 76.1257251
        mean_x_velocity: 1.223274588
        mean_length: 1000
        returns: [2277.099337, 2232.178009, 2287.090155, 2285.525126, 2210.698934, 2051.927597, 2268.262992, 2252.70934, 2106.130719, 2253.315244]
        x_velocities: [1.277879904, 1.232992161, 1.287865953, 1.286303915, 1.211479605, 1.052638325, 1.269030757, 1.253499155, 1.106952336, 1.254103767]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2227.575183
        return_std: 30.61043752
        mean_x_velocity: 1.228375875
        mean_length: 1000
        returns: [2227.497912, 2182.354986, 2209.959349, 2275.98259, 2254.695316, 2203.613903, 2234.440456, 2265.350148, 2236.750855, 2185.106317]
        x_velocities: [1.228332399, 1.183175808, 1.210744905, 1.276762099, 1.255477356, 1.204406939, 1.235245628, 1.26612489, 1.237554639, 1.185934087]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2107.718769
        return_std: 177.8230794
        mean_x_velocity: 1.108477737
        mean_length: 1000
        returns: [1966.712149, 2233.539925, 1955.921986, 2231.734418, 2216.557505, 2173.298546, 2223.107479, 2237.702125, 1669.587397, 2169.026163]
        x_velocities: [0.9674771614, 1.23433149, 0.9566295935, 1.232528063, 1.217346993, 1.174084458, 1.223911849, 1.238494716, 0.6701506377, 1.169822407]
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
return_ratio: 0.7547371093
learned_return_gap: 20938.66325
correlation:
  pearson: 0.9456491682
  pearson_without_learner: 0.9991506219
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 295679.5944, 615]
    - [expert_policy_rollouts, 2415.016147, 336024.4668, 694]
    - [expert_policy_rollouts, 3387.591443, 492079.811, 1000]
    - [expert_policy_rollouts, 2084.353348, 291997.8805, 609]
    - [expert_policy_rollouts, 3296.192459, 482508.2895, 1000]
    - [expert_policy_rollouts, 2962.441948, 416946.4304, 857]
    - [expert_policy_rollouts, 2101.138328, 294581.4186, 615]
    - [expert_policy_rollouts, 3376.881325, 490664.0404, 1000]
    - [expert_policy_rollouts, 1881.148712, 267205.581, 558]
    - [expert_policy_rollouts, 1892.253901, 268539.4732, 561]
    - [expert_policy_rollouts, 3342.698954, 485367.1989, 1000]
    - [expert_policy_rollouts, 2858.172387, 404001.8524, 827]
    - [expert_policy_rollouts, 2063.049775, 289345.2053, 603]
    - [expert_policy_rollouts, 2754.524868, 391049.1069, 803]
    - [expert_policy_rollouts, 1902.00548, 269827.234, 563]
    - [expert_policy_rollouts, 2355.665594, 331758.9741, 690]
    - [expert_policy_rollouts, 3411.334743, 488466.4523, 1000]
    - [expert_policy_rollouts, 3313.238531, 483193.5927, 1000]
    - [expert_policy_rollouts, 3347.450402, 487564.8211, 1000]
    - [expert_policy_rollouts, 2111.066679, 296547.7467, 617]
    - [expert_policy_rollouts, 2801.170187, 397478.6533, 814]
    - [expert_policy_rollouts, 1902.301164, 270030.9928, 564]
    - [expert_policy_rollouts, 2198.966202, 309767.5333, 640]
    - [expert_policy_rollouts, 3354.748848, 488645.1741, 1000]
    - [expert_policy_rollouts, 3388.446619, 490620.2847, 1000]
    - [expert_policy_rollouts, 3355.262676, 486711.0399, 1000]
    - [expert_policy_rollouts, 2391.464557, 335930.4322, 693]
    - [expert_policy_rollouts, 2804.322816, 399947.7207, 819]
    - [expert_policy_rollouts, 2843.594141, 405492.6482, 830]
    - [expert_policy_rollouts, 1939.166559, 274613.9059, 573]
    - [expert_policy_rollouts, 3377.31092, 488612.3638, 1000]
    - [expert_policy_rollouts, 2817.246567, 402759.0948, 824]
    - [expert_policy_rollouts, 2829.605766, 404002.6585, 826]
    - [expert_policy_rollouts, 2195.366114, 309872.5384, 640]
    - [expert_policy_rollouts, 1964.933583, 278779.4196, 578]
    - [expert_policy_rollouts, 1925.718408, 273110.5134, 570]
    - [expert_policy_rollouts, 3336.98401, 483878.8397, 1000]
    - [expert_policy_rollouts, 1969.879389, 279244.4279, 578]
    - [expert_policy_rollouts, 3339.269664, 486718.4042, 1000]
    - [expert_policy_rollouts, 2613.449208, 361440.0093, 744]
    - [expert_policy_rollouts, 2115.782163, 295726.8389, 614]
    - [expert_policy_rollouts, 3026.759532, 433555.3945, 886]
    - [expert_policy_rollouts, 1909.161281, 270933.9034, 564]
    - [expert_policy_rollouts, 3377.520915, 487949.3832, 1000]
    - [expert_policy_rollouts, 3404.78196, 491493.4328, 1000]
    - [expert_policy_rollouts, 1950.96442, 277297.8304, 575]
    - [expert_policy_rollouts, 1898.119469, 269525.687, 562]
    - [expert_policy_rollouts, 1970.540393, 279213.1445, 582]
    - [expert_policy_rollouts, 3020.859916, 432284.4945, 884]
    - [expert_policy_rollouts, 3381.750612, 489206.69, 1000]
    - [non_expert_demos, 356.8176428, 43183.28494, 138]
    - [non_expert_demos, 524.5630916, 55127.32484, 175]
    - [non_expert_demos, 539.4126617, 59394.20706, 177]
    - [non_expert_demos, 16.02808935, 5129.85507, 23]
    - [non_expert_demos, 48.0373694, 15569.291, 69]
    - [non_expert_demos, 548.4131757, 58091.30268, 178]
    - [non_expert_demos, 549.3959249, 57413.85138, 181]
    - [non_expert_demos, 624.7874542, 71766.93258, 207]
    - [non_expert_demos, 549.0829718, 59689.06758, 179]
    - [non_expert_demos, 552.783422, 59772.95686, 178]
    - [non_expert_demos, 19.10565975, 5495.52491, 24]
    - [non_expert_demos, 39.56042605, 12335.29623, 55]
    - [non_expert_demos, 557.0191899, 58434.05512, 180]
    - [non_expert_demos, 558.5926988, 59640.31467, 180]
    - [non_expert_demos, 502.0277962, 49885.39591, 167]
    - [non_expert_demos, 573.8676708, 56790.80775, 184]
    - [non_expert_demos, 349.484184, 38758.52303, 137]
    - [non_expert_demos, 358.5263713, 42142.01274, 140]
    - [non_expert_demos, 542.6291692, 57970.32691, 177]
    - [non_expert_demos, 553.5837508, 59593.67966, 178]
    - [learner_rollouts, 2247.730966, 402960.0506, 1000]
    - [learner_rollouts, 2219.413243, 397918.671, 1000]
    - [learner_rollouts, 2186.802803, 391453.2413, 1000]
    - [learner_rollouts, 2263.002434, 402577.503, 1000]
    - [learner_rollouts, 2043.76468, 368829.6333, 1000]
    - [learner_rollouts, 2296.564393, 408450.4747, 1000]
    - [learner_rollouts, 1991.845386, 362862.0166, 1000]
    - [learner_rollouts, 2177.238076, 390928.1853, 1000]
    - [learner_rollouts, 2232.63318, 400069.4683, 1000]
    - [learner_rollouts, 2053.451941, 378136.4604, 1000]
    - [learner_rollouts, 2230.91239, 398006.9939, 1000]
    - [learner_rollouts, 2272.295357, 406033.5038, 1000]
    - [learner_rollouts, 2281.999482, 405969.4196, 1000]
    - [learner_rollouts, 2265.600712, 403588.8608, 1000]
    - [learner_rollouts, 1680.398093, 322782.5252, 1000]
    - [learner_rollouts, 2157.462967, 385859.6538, 1000]
    - [learner_rollouts, 2267.46541, 404146.8337, 1000]
    - [learner_rollouts, 2243.044837, 400432.1621, 1000]
    - [learner_rollouts, 2291.446107, 406887.4976, 1000]
    - [learner_rollouts, 2287.511734, 406942.8415, 1000]
    - [learner_rollouts, 2221.256712, 398287.0086, 1000]
    - [learner_rollouts, 1882.925339, 338957.1265, 883]
    - [learner_rollouts, 2206.908718, 392985.2597, 1000]
    - [learner_rollouts, 2212.066073, 397025.9408, 1000]
    - [learner_rollouts, 2082.595061, 374282.2276, 1000]
    - [learner_rollouts, 2183.279332, 390351.8554, 1000]
    - [learner_rollouts, 2212.230639, 398460.261, 1000]
    - [learner_rollouts, 2185.271959, 396760.7073, 1000]
    - [learner_rollouts, 2254.633552, 402193.9007, 1000]
    - [learner_rollouts, 2154.832961, 387052.416, 1000]
    - [learner_rollouts, 1778.775828, 336711.9663, 1000]
    - [learner_rollouts, 2028.747874, 368913.4359, 1000]
    - [learner_rollouts, 2089.81805, 379783.6341, 1000]
    - [learner_rollouts, 2285.24614, 406408.0845, 1000]
    - [learner_rollouts, 2227.370051, 394139.0256, 1000]
    - [learner_rollouts, 2223.323105, 399830.4111, 1000]
    - [learner_rollouts, 1907.367908, 354029.6865, 1000]
    - [learner_rollouts, 2260.459373, 403134.7483, 1000]
    - [learner_rollouts, 2251.149378, 402495.801, 1000]
    - [learner_rollouts, 2244.647854, 401704.8198, 1000]
    - [learner_rollouts, 2231.282381, 398633.4694, 1000]
    - [learner_rollouts, 2257.493511, 403233.7538, 1000]
    - [learner_rollouts, 2276.081121, 407117.1335, 1000]
    - [learner_rollouts, 2241.994219, 401024.8982, 1000]
    - [learner_rollouts, 2152.104486, 387278.2912, 1000]
    - [learner_rollouts, 2273.203634, 406492.5485, 1000]
    - [learner_rollouts, 2250.282818, 403261.3904, 1000]
    - [learner_rollouts, 2155.536851, 385555.2234, 1000]
    - [learner_rollouts, 2243.280971, 400137.5212, 1000]
    - [learner_rollouts, 2239.605565, 399807.9144, 1000]
    - [learner_rollouts, 2221.227586, 400752.8158, 1000]
    - [learner_rollouts, 2160.181614, 389786.0672, 1000]
    - [learner_rollouts, 2283.032488, 408522.3607, 1000]
    - [learner_rollouts, 2101.674408, 381028.5066, 1000]
    - [learner_rollouts, 2147.041929, 391684.9759, 1000]
    - [learner_rollouts, 2095.986376, 377091.5231, 1000]
    - [learner_rollouts, 2221.922892, 398693.8227, 1000]
    - [learner_rollouts, 2195.846786, 394684.8739, 1000]
    - [learner_rollouts, 2275.170421, 406302.0597, 1000]
    - [learner_rollouts, 2271.203402, 407253.1819, 1000]
    - [learner_rollouts, 2297.025544, 408596.7084, 1000]
    - [learner_rollouts, 2155.843773, 390993.0637, 1000]
    - [learner_rollouts, 2093.515165, 377877.3866, 1000]
    - [learner_rollouts, 2257.783367, 402571.667, 1000]
    - [learner_rollouts, 2297.100186, 408587.575, 1000]
    - [learner_rollouts, 2107.115559, 383237.1385, 1000]
    - [learner_rollouts, 1594.844702, 291586.0587, 754]
    - [learner_rollouts, 2153.933939, 388060.3214, 1000]
    - [learner_rollouts, 2258.984273, 401445.5552, 1000]
    - [learner_rollouts, 2285.713237, 407626.9589, 1000]
    - [learner_rollouts, 2287.698206, 407435.7812, 1000]
    - [learner_rollouts, 2198.508612, 391294.0152, 1000]
    - [learner_rollouts, 1974.227754, 363704.7687, 1000]
    - [learner_rollouts, 2154.176088, 391581.1093, 1000]
    - [learner_rollouts, 2279.238942, 406500.5857, 1000]
    - [learner_rollouts, 2271.702517, 404345.1611, 1000]
    - [learner_rollouts, 2025.174606, 370291.1916, 1000]
    - [learner_rollouts, 2123.63241, 384907.925, 960]
    - [learner_rollouts, 2225.882645, 399673.5565, 1000]
    - [learner_rollouts, 2094.431904, 378982.7625, 1000]
wasserstein:
  w1: 0.3748553107
  w2: 0.3884793117
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 13.26031695

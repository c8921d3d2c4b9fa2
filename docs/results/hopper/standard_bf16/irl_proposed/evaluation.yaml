# treward evaluate --reward runs/hopper_bf16_seed0/reward.yaml --policy runs/hopper_bf16_seed0/policy.bin --bag bags/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 2.579*foot_joint + 0.5167*rootz_vel - 99.42*foot_joint*rootz_vel + 338.3*rootz + 4.868*rootz*foot_joint + 0.8939*rootz*rootz_vel - 190.9*rootz*foot_joint*rootz_vel + 285.7*rootx_vel + 467.3*rootz*rootx_vel + 8.183*foot_joint*rootx_vel + 14.4*rootz*foot_joint*rootx_vel + 167.7*rootz^2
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
  policy_file: runs/hopper_bf16_seed0/policy.bin
  pooled:
    episodes: 30
    return_mean: 985.0146167
    return_std: 0.6668181686
    mean_x_velocity: -0.01401988788
    mean_length: 1000
  std_of_seed_means: 0.2224709076
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 985.3152104
        return_std: 0.7163029266
        mean_x_velocity: -0.01371921584
        mean_length: 1000
        returns: [985.3633442, 984.576343, 985.2656154, 986.1737874, 986.2339963, 984.5928508, 984.2649657, 984.9405044, 985.3147871, 986.4259098]
        x_velocities: [-0.01367080598, -0.01445841788, -0.01376878154, -0.01285927933, -0.01280004778, -0.01444226564, -0.01477029121, -0.01409413543, -0.01372044376, -0.01260768981]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 984.7838679
        return_std: 0.5040144726
        mean_x_velocity: -0.0142505884
        mean_length: 1000
        returns: [984.9560369, 984.2443669, 985.251874, 984.5211837, 984.7622548, 983.9666043, 985.6051559, 984.8275703, 984.3144499, 985.3891824]
        x_velocities: [-0.01407801684, -0.01479066348, -0.01378197593, -0.01451350945, -0.01427243048, -0.01506847309, -0.01342900659, -0.01420692028, -0.01472024876, -0.01364463911]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 984.9447717
        return_std: 0.64679133
        mean_x_velocity: -0.0140898594
        mean_length: 1000
        returns: [984.7524333, 984.3016291, 985.4520711, 984.871358, 985.5444989, 984.4789177, 986.0508673, 985.3775004, 983.7283691, 984.8900717]
        x_velocities: [-0.01428240189, -0.01473373838, -0.01358269267, -0.01416343401, -0.01348857378, -0.01455635554, -0.012983059, -0.01365763568, -0.01530666818, -0.01414403488]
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
return_ratio: 0.3400965929
learned_return_gap: 148136.3173
correlation:
  pearson: 0.9207266329
  pearson_without_learner: 0.9994846361
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 256179.5862, 615]
    - [expert_policy_rollouts, 2415.016147, 290309.1509, 694]
    - [expert_policy_rollouts, 3387.591443, 424876.5384, 1000]
    - [expert_policy_rollouts, 2084.353348, 253023.2401, 609]
    - [expert_policy_rollouts, 3296.192459, 416523.1719, 1000]
    - [expert_policy_rollouts, 2962.441948, 360956.6661, 857]
    - [expert_policy_rollouts, 2101.138328, 255322.7304, 615]
    - [expert_policy_rollouts, 3376.881325, 423761.6903, 1000]
    - [expert_policy_rollouts, 1881.148712, 230975.8564, 558]
    - [expert_policy_rollouts, 1892.253901, 232054.2288, 561]
    - [expert_policy_rollouts, 3342.698954, 419119.2217, 1000]
    - [expert_policy_rollouts, 2858.172387, 348899.3015, 827]
    - [expert_policy_rollouts, 2063.049775, 250000.291, 603]
    - [expert_policy_rollouts, 2754.524868, 337838.6523, 803]
    - [expert_policy_rollouts, 1902.00548, 233015.5844, 563]
    - [expert_policy_rollouts, 2355.665594, 286903.4334, 690]
    - [expert_policy_rollouts, 3411.334743, 421588.2344, 1000]
    - [expert_policy_rollouts, 3313.238531, 417242.8312, 1000]
    - [expert_policy_rollouts, 3347.450402, 420933.0403, 1000]
    - [expert_policy_rollouts, 2111.066679, 256854.3888, 617]
    - [expert_policy_rollouts, 2801.170187, 343210.8777, 814]
    - [expert_policy_rollouts, 1902.301164, 233219.0513, 564]
    - [expert_policy_rollouts, 2198.966202, 267582.5772, 640]
    - [expert_policy_rollouts, 3354.748848, 421708.5931, 1000]
    - [expert_policy_rollouts, 3388.446619, 423613.044, 1000]
    - [expert_policy_rollouts, 3355.262676, 420315.5314, 1000]
    - [expert_policy_rollouts, 2391.464557, 290084.2544, 693]
    - [expert_policy_rollouts, 2804.322816, 345314.9042, 819]
    - [expert_policy_rollouts, 2843.594141, 350881.4571, 830]
    - [expert_policy_rollouts, 1939.166559, 237057.0357, 573]
    - [expert_policy_rollouts, 3377.31092, 422031.1193, 1000]
    - [expert_policy_rollouts, 2817.246567, 347767.3896, 824]
    - [expert_policy_rollouts, 2829.605766, 348872.6072, 826]
    - [expert_policy_rollouts, 2195.366114, 267676.0203, 640]
    - [expert_policy_rollouts, 1964.933583, 240660.0149, 578]
    - [expert_policy_rollouts, 1925.718408, 235818.7001, 570]
    - [expert_policy_rollouts, 3336.98401, 417856.792, 1000]
    - [expert_policy_rollouts, 1969.879389, 241134.0007, 578]
    - [expert_policy_rollouts, 3339.269664, 420162.4451, 1000]
    - [expert_policy_rollouts, 2613.449208, 312227.5576, 744]
    - [expert_policy_rollouts, 2115.782163, 256475.9192, 614]
    - [expert_policy_rollouts, 3026.759532, 374289.091, 886]
    - [expert_policy_rollouts, 1909.161281, 233952.8072, 564]
    - [expert_policy_rollouts, 3377.520915, 421438.303, 1000]
    - [expert_policy_rollouts, 3404.78196, 424698.6619, 1000]
    - [expert_policy_rollouts, 1950.96442, 239437.0603, 575]
    - [expert_policy_rollouts, 1898.119469, 232770.1063, 562]
    - [expert_policy_rollouts, 1970.540393, 241442.1629, 582]
    - [expert_policy_rollouts, 3020.859916, 373388.0215, 884]
    - [expert_policy_rollouts, 3381.750612, 422553.1166, 1000]
    - [non_expert_demos, 356.8176428, 39822.90219, 138]
    - [non_expert_demos, 524.5630916, 54065.37228, 175]
    - [non_expert_demos, 539.4126617, 57310.22862, 177]
    - [non_expert_demos, 16.02808935, 4477.152009, 23]
    - [non_expert_demos, 48.0373694, 13325.52794, 69]
    - [non_expert_demos, 548.4131757, 57665.02242, 178]
    - [non_expert_demos, 549.3959249, 56778.9536, 181]
    - [non_expert_demos, 624.7874542, 67683.43524, 207]
    - [non_expert_demos, 549.0829718, 58418.36423, 179]
    - [non_expert_demos, 552.783422, 58340.25185, 178]
    - [non_expert_demos, 19.10565975, 4836.061112, 24]
    - [non_expert_demos, 39.56042605, 10691.35009, 55]
    - [non_expert_demos, 557.0191899, 59169.45311, 180]
    - [non_expert_demos, 558.5926988, 58688.31316, 180]
    - [non_expert_demos, 502.0277962, 52274.09031, 167]
    - [non_expert_demos, 573.8676708, 58871.69154, 184]
    - [non_expert_demos, 349.484184, 38172.04395, 137]
    - [non_expert_demos, 358.5263713, 40183.48004, 140]
    - [non_expert_demos, 542.6291692, 57733.07231, 177]
    - [non_expert_demos, 553.5837508, 58472.75082, 178]
    - [learner_rollouts, 985.2703781, 209650.5569, 1000]
    - [learner_rollouts, 985.4003521, 209664.5665, 1000]
    - [learner_rollouts, 986.043208, 209697.7096, 1000]
    - [learner_rollouts, 985.1609811, 209645.005, 1000]
    - [learner_rollouts, 984.8530413, 209632.4627, 1000]
    - [learner_rollouts, 985.4182275, 209674.0386, 1000]
    - [learner_rollouts, 985.8591945, 209695.8441, 1000]
    - [learner_rollouts, 984.253594, 209595.8689, 1000]
    - [learner_rollouts, 985.6740227, 209686.1853, 1000]
    - [learner_rollouts, 985.1904498, 209652.3921, 1000]
    - [learner_rollouts, 984.6618724, 209615.6313, 1000]
    - [learner_rollouts, 984.6002225, 209624.1251, 1000]
    - [learner_rollouts, 984.0491494, 209580.5672, 1000]
    - [learner_rollouts, 985.6111957, 209672.1229, 1000]
    - [learner_rollouts, 984.8542123, 209626.7498, 1000]
    - [learner_rollouts, 984.65842, 209625.5476, 1000]
    - [learner_rollouts, 985.4999354, 209674.98, 1000]
    - [learner_rollouts, 984.8704817, 209626.0302, 1000]
    - [learner_rollouts, 985.5396556, 209673.3111, 1000]
    - [learner_rollouts, 985.8507863, 209691.0647, 1000]
    - [learner_rollouts, 984.6993973, 209627.5773, 1000]
    - [learner_rollouts, 985.3085018, 209653.423, 1000]
    - [learner_rollouts, 985.0746341, 209643.2724, 1000]
    - [learner_rollouts, 985.125095, 209656.2274, 1000]
    - [learner_rollouts, 985.6791744, 209682.2521, 1000]
    - [learner_rollouts, 985.6061086, 209674.1216, 1000]
    - [learner_rollouts, 984.7608359, 209621.9106, 1000]
    - [learner_rollouts, 984.4052827, 209603.7054, 1000]
    - [learner_rollouts, 984.6135006, 209625.634, 1000]
    - [learner_rollouts, 985.2036816, 209642.4823, 1000]
    - [learner_rollouts, 984.8615893, 209630.6089, 1000]
    - [learner_rollouts, 985.9242455, 209689.1378, 1000]
    - [learner_rollouts, 985.569738, 209673.2729, 1000]
    - [learner_rollouts, 984.5845761, 209600.4761, 1000]
    - [learner_rollouts, 984.674874, 209614.0233, 1000]
    - [learner_rollouts, 985.4578836, 209677.0949, 1000]
    - [learner_rollouts, 985.167463, 209647.4401, 1000]
    - [learner_rollouts, 983.9604926, 209562.2582, 1000]
    - [learner_rollouts, 983.9679519, 209563.9131, 1000]
    - [learner_rollouts, 985.8138862, 209692.5786, 1000]
    - [learner_rollouts, 985.3232471, 209674.5531, 1000]
    - [learner_rollouts, 985.4981706, 209668.7251, 1000]
    - [learner_rollouts, 984.4656525, 209607.004, 1000]
    - [learner_rollouts, 984.8789816, 209624.9481, 1000]
    - [learner_rollouts, 984.7218403, 209610.5091, 1000]
    - [learner_rollouts, 985.9182903, 209698.3769, 1000]
    - [learner_rollouts, 984.3609521, 209608.9152, 1000]
    - [learner_rollouts, 984.4881326, 209618.957, 1000]
    - [learner_rollouts, 984.2452078, 209583.2162, 1000]
    - [learner_rollouts, 984.5370473, 209614.486, 1000]
    - [learner_rollouts, 984.8622919, 209635.4876, 1000]
    - [learner_rollouts, 985.1859997, 209642.5014, 1000]
    - [learner_rollouts, 986.0030578, 209692.2744, 1000]
    - [learner_rollouts, 984.8411417, 209619.4971, 1000]
    - [learner_rollouts, 985.1657675, 209648.2054, 1000]
    - [learner_rollouts, 985.8214661, 209680.6259, 1000]
    - [learner_rollouts, 984.8223959, 209641.0736, 1000]
    - [learner_rollouts, 984.5044724, 209619.6271, 1000]
    - [learner_rollouts, 984.4782629, 209607.8574, 1000]
    - [learner_rollouts, 984.1663762, 209591.8446, 1000]
    - [learner_rollouts, 985.8810245, 209687.2972, 1000]
    - [learner_rollouts, 984.4667894, 209616.53, 1000]
    - [learner_rollouts, 983.6941905, 209561.7039, 1000]
    - [learner_rollouts, 986.4558873, 209718.1646, 1000]
    - [learner_rollouts, 985.8777723, 209687.3382, 1000]
    - [learner_rollouts, 984.4564117, 209608.7551, 1000]
    - [learner_rollouts, 985.3431103, 209650.736, 1000]
    - [learner_rollouts, 985.2721261, 209665.7972, 1000]
    - [learner_rollouts, 985.3498534, 209656.1379, 1000]
    - [learner_rollouts, 985.677332, 209672.0434, 1000]
    - [learner_rollouts, 985.5966467, 209675.5122, 1000]
    - [learner_rollouts, 985.1841677, 209653.7662, 1000]
    - [learner_rollouts, 984.6136477, 209623.9682, 1000]
    - [learner_rollouts, 985.3222848, 209656.2585, 1000]
    - [learner_rollouts, 984.9095982, 209639.5802, 1000]
    - [learner_rollouts, 984.76443, 209623.0811, 1000]
    - [learner_rollouts, 985.3221092, 209669.2671, 1000]
    - [learner_rollouts, 985.9531074, 209699.9513, 1000]
    - [learner_rollouts, 986.3522546, 209717.3004, 1000]
    - [learner_rollouts, 986.5966254, 209730.9563, 1000]
wasserstein:
  w1: 0.8349872775
  w2: 0.8433035412
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 17.35333689

# treward evaluate --reward hopper_bf16_s2_kept/reward_iter_075.yaml --policy hopper_bf16_s2_kept/policy_last.bin --bag runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 2.816*foot_joint + 0.7991*rootz_vel - 105.3*foot_joint*rootz_vel + 472.2*rootz + 5.403*rootz*foot_joint + 1.4*rootz*rootz_vel - 205.7*rootz*foot_joint*rootz_vel + 284.3*rootx_vel + 471.1*rootz*rootx_vel + 8.879*foot_joint*rootx_vel + 16.15*rootz*foot_joint*rootx_vel + 237.5*rootz^2 - 361.5*thigh_joint*rootx_vel - 406.8*rootz*thigh_joint - 771.5*rootz*thigh_joint*rootx_vel + 179.4*thigh_joint^2 + 349*rootx_vel*rootz_vel^2 - 208.5*foot_joint*rootx_vel*rootz_vel + 91.08*foot_joint^2*rootx_vel + 72.38*rootx_vel*foot_joint_vel^2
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
  policy_file: hopper_bf16_s2_kept/policy_last.bin
  pooled:
    episodes: 30
    return_mean: 1048.766421
    return_std: 0.6130924044
    mean_x_velocity: 0.04943720622
    mean_length: 1000
  std_of_seed_means: 0.1947809712
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1049.027193
        return_std: 0.6536038063
        mean_x_velocity: 0.04969864503
        mean_length: 1000
        returns: [1048.986403, 1048.399417, 1048.975503, 1049.937666, 1049.834181, 1048.392232, 1048.078612, 1048.661528, 1049.001443, 1050.004944]
        x_velocities: [0.04965598973, 0.0490724091, 0.04964741542, 0.05060241302, 0.05050714087, 0.04906601843, 0.04875059456, 0.0493335641, 0.04967317722, 0.05067772786]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1048.559172
        return_std: 0.4907448405
        mean_x_velocity: 0.04923037629
        mean_length: 1000
        returns: [1048.721233, 1048.002047, 1049.041618, 1048.163462, 1048.478197, 1047.792697, 1049.370709, 1048.617527, 1048.263131, 1049.141095]
        x_velocities: [0.04939167083, 0.04867280649, 0.04971214086, 0.04883676584, 0.04914992291, 0.04846754322, 0.05004120876, 0.04928787456, 0.04893584887, 0.04980798056]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1048.712899
        return_std: 0.5880472554
        mean_x_velocity: 0.04938259734
        mean_length: 1000
        returns: [1048.521332, 1048.027534, 1049.227349, 1048.680538, 1049.264088, 1048.360588, 1049.648987, 1049.078389, 1047.595779, 1048.724404]
        x_velocities: [0.04918692667, 0.04869906097, 0.04989748947, 0.04935285659, 0.04992852795, 0.04903249202, 0.05031752398, 0.04974532207, 0.04827009181, 0.04939568183]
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
return_ratio: 0.3621082171
learned_return_gap: 231519.0001
correlation:
  pearson: 0.9392227484
  pearson_without_learner: 0.9996926735
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 395276.7042, 615]
    - [expert_policy_rollouts, 2415.016147, 451220.1382, 694]
    - [expert_policy_rollouts, 3387.591443, 638579.5214, 1000]
    - [expert_policy_rollouts, 2084.353348, 390270.7001, 609]
    - [expert_policy_rollouts, 3296.192459, 625495.9551, 1000]
    - [expert_policy_rollouts, 2962.441948, 554364.2364, 857]
    - [expert_policy_rollouts, 2101.138328, 393447.9853, 615]
    - [expert_policy_rollouts, 3376.881325, 636650.2526, 1000]
    - [expert_policy_rollouts, 1881.148712, 356849.2656, 558]
    - [expert_policy_rollouts, 1892.253901, 358595.3355, 561]
    - [expert_policy_rollouts, 3342.698954, 630721.4986, 1000]
    - [expert_policy_rollouts, 2858.172387, 535943.727, 827]
    - [expert_policy_rollouts, 2063.049775, 387103.7577, 603]
    - [expert_policy_rollouts, 2754.524868, 518998.3055, 803]
    - [expert_policy_rollouts, 1902.00548, 360013.0708, 563]
    - [expert_policy_rollouts, 2355.665594, 443370.133, 690]
    - [expert_policy_rollouts, 3411.334743, 643364.2193, 1000]
    - [expert_policy_rollouts, 3313.238531, 626148.5594, 1000]
    - [expert_policy_rollouts, 3347.450402, 633437.3396, 1000]
    - [expert_policy_rollouts, 2111.066679, 395823.6726, 617]
    - [expert_policy_rollouts, 2801.170187, 527052.8971, 814]
    - [expert_policy_rollouts, 1902.301164, 360481.6961, 564]
    - [expert_policy_rollouts, 2198.966202, 413334.5339, 640]
    - [expert_policy_rollouts, 3354.748848, 636508.7851, 1000]
    - [expert_policy_rollouts, 3388.446619, 638650.767, 1000]
    - [expert_policy_rollouts, 3355.262676, 633887.4465, 1000]
    - [expert_policy_rollouts, 2391.464557, 449430.3339, 693]
    - [expert_policy_rollouts, 2804.322816, 528104.1838, 819]
    - [expert_policy_rollouts, 2843.594141, 533654.1396, 830]
    - [expert_policy_rollouts, 1939.166559, 365955.7091, 573]
    - [expert_policy_rollouts, 3377.31092, 634877.5488, 1000]
    - [expert_policy_rollouts, 2817.246567, 530706.9541, 824]
    - [expert_policy_rollouts, 2829.605766, 532011.7842, 826]
    - [expert_policy_rollouts, 2195.366114, 413514.6679, 640]
    - [expert_policy_rollouts, 1964.933583, 369925.0529, 578]
    - [expert_policy_rollouts, 1925.718408, 363650.3855, 570]
    - [expert_policy_rollouts, 3336.98401, 629284.8457, 1000]
    - [expert_policy_rollouts, 1969.879389, 370436.1429, 578]
    - [expert_policy_rollouts, 3339.269664, 633869.4828, 1000]
    - [expert_policy_rollouts, 2613.449208, 486112.0183, 744]
    - [expert_policy_rollouts, 2115.782163, 395382.1486, 614]
    - [expert_policy_rollouts, 3026.759532, 573482.2902, 886]
    - [expert_policy_rollouts, 1909.161281, 361235.3234, 564]
    - [expert_policy_rollouts, 3377.520915, 634445.3077, 1000]
    - [expert_policy_rollouts, 3404.78196, 639068.1657, 1000]
    - [expert_policy_rollouts, 1950.96442, 367977.263, 575]
    - [expert_policy_rollouts, 1898.119469, 359716.6933, 562]
    - [expert_policy_rollouts, 1970.540393, 370361.7961, 582]
    - [expert_policy_rollouts, 3020.859916, 572964.4722, 884]
    - [expert_policy_rollouts, 3381.750612, 635243.3371, 1000]
    - [non_expert_demos, 356.8176428, 63741.88086, 138]
    - [non_expert_demos, 524.5630916, 84808.25681, 175]
    - [non_expert_demos, 539.4126617, 89102.71636, 177]
    - [non_expert_demos, 16.02808935, 6433.259868, 23]
    - [non_expert_demos, 48.0373694, 19178.60426, 69]
    - [non_expert_demos, 548.4131757, 89175.47312, 178]
    - [non_expert_demos, 549.3959249, 88656.59945, 181]
    - [non_expert_demos, 624.7874542, 104496.1118, 207]
    - [non_expert_demos, 549.0829718, 90260.69433, 179]
    - [non_expert_demos, 552.783422, 90166.33131, 178]
    - [non_expert_demos, 19.10565975, 6880.101478, 24]
    - [non_expert_demos, 39.56042605, 15344.26309, 55]
    - [non_expert_demos, 557.0191899, 89961.24236, 180]
    - [non_expert_demos, 558.5926988, 90929.01916, 180]
    - [non_expert_demos, 502.0277962, 80165.32294, 167]
    - [non_expert_demos, 573.8676708, 90320.68984, 184]
    - [non_expert_demos, 349.484184, 58730.5681, 137]
    - [non_expert_demos, 358.5263713, 63411.30049, 140]
    - [non_expert_demos, 542.6291692, 88317.07886, 177]
    - [non_expert_demos, 553.5837508, 90212.60319, 178]
    - [learner_rollouts, 1048.962116, 314227.8703, 1000]
    - [learner_rollouts, 1049.199882, 314249.7094, 1000]
    - [learner_rollouts, 1049.683924, 314248.2436, 1000]
    - [learner_rollouts, 1048.863677, 314232.0781, 1000]
    - [learner_rollouts, 1048.647326, 314234.1416, 1000]
    - [learner_rollouts, 1049.284262, 314255.0375, 1000]
    - [learner_rollouts, 1049.572673, 314231.4642, 1000]
    - [learner_rollouts, 1048.065198, 314232.213, 1000]
    - [learner_rollouts, 1049.434842, 314248.9658, 1000]
    - [learner_rollouts, 1048.958842, 314242.1206, 1000]
    - [learner_rollouts, 1048.431212, 314223.593, 1000]
    - [learner_rollouts, 1048.464893, 314242.6482, 1000]
    - [learner_rollouts, 1047.883222, 314219.0639, 1000]
    - [learner_rollouts, 1049.31688, 314238.1063, 1000]
    - [learner_rollouts, 1048.581864, 314218.9474, 1000]
    - [learner_rollouts, 1048.461555, 314234.2345, 1000]
    - [learner_rollouts, 1049.278759, 314252.4711, 1000]
    - [learner_rollouts, 1048.583426, 314223.3448, 1000]
    - [learner_rollouts, 1049.29221, 314240.9895, 1000]
    - [learner_rollouts, 1049.580947, 314248.6838, 1000]
    - [learner_rollouts, 1048.559127, 314242.931, 1000]
    - [learner_rollouts, 1049.004121, 314226.9936, 1000]
    - [learner_rollouts, 1048.849115, 314223.0599, 1000]
    - [learner_rollouts, 1048.964523, 314257.2524, 1000]
    - [learner_rollouts, 1049.436785, 314243.6633, 1000]
    - [learner_rollouts, 1049.31885, 314247.0842, 1000]
    - [learner_rollouts, 1048.549543, 314237.1147, 1000]
    - [learner_rollouts, 1048.209415, 314228.2309, 1000]
    - [learner_rollouts, 1048.474296, 314235.4942, 1000]
    - [learner_rollouts, 1048.817751, 314225.4961, 1000]
    - [learner_rollouts, 1048.592773, 314225.4535, 1000]
    - [learner_rollouts, 1049.591816, 314245.5857, 1000]
    - [learner_rollouts, 1049.200257, 314233.3759, 1000]
    - [learner_rollouts, 1048.261275, 314212.4169, 1000]
    - [learner_rollouts, 1048.387706, 314219.8985, 1000]
    - [learner_rollouts, 1049.272449, 314255.8379, 1000]
    - [learner_rollouts, 1048.858089, 314226.4352, 1000]
    - [learner_rollouts, 1047.706868, 314206.0179, 1000]
    - [learner_rollouts, 1047.695767, 314200.9262, 1000]
    - [learner_rollouts, 1049.529163, 314247.3973, 1000]
    - [learner_rollouts, 1049.203207, 314261.233, 1000]
    - [learner_rollouts, 1049.222719, 314228.8651, 1000]
    - [learner_rollouts, 1048.24535, 314227.9795, 1000]
    - [learner_rollouts, 1048.597914, 314224.4625, 1000]
    - [learner_rollouts, 1048.388309, 314225.2546, 1000]
    - [learner_rollouts, 1049.69542, 314250.751, 1000]
    - [learner_rollouts, 1048.262132, 314250.6963, 1000]
    - [learner_rollouts, 1048.343787, 314240.4774, 1000]
    - [learner_rollouts, 1047.925113, 314208.3981, 1000]
    - [learner_rollouts, 1048.39703, 314215.5519, 1000]
    - [learner_rollouts, 1048.67433, 314246.9031, 1000]
    - [learner_rollouts, 1048.886264, 314235.8804, 1000]
    - [learner_rollouts, 1049.588844, 314235.2628, 1000]
    - [learner_rollouts, 1048.51781, 314218.5256, 1000]
    - [learner_rollouts, 1048.885972, 314232.0076, 1000]
    - [learner_rollouts, 1049.476374, 314241.854, 1000]
    - [learner_rollouts, 1048.675547, 314246.1956, 1000]
    - [learner_rollouts, 1048.380508, 314248.8531, 1000]
    - [learner_rollouts, 1048.231323, 314221.339, 1000]
    - [learner_rollouts, 1048.020657, 314218.1038, 1000]
    - [learner_rollouts, 1049.512901, 314251.9691, 1000]
    - [learner_rollouts, 1048.31932, 314240.6759, 1000]
    - [learner_rollouts, 1047.580508, 314221.8809, 1000]
    - [learner_rollouts, 1050.060505, 314249.9796, 1000]
    - [learner_rollouts, 1049.57928, 314234.0462, 1000]
    - [learner_rollouts, 1048.281849, 314240.6032, 1000]
    - [learner_rollouts, 1049.00106, 314215.9467, 1000]
    - [learner_rollouts, 1049.125278, 314256.422, 1000]
    - [learner_rollouts, 1048.967532, 314227.2106, 1000]
    - [learner_rollouts, 1049.341494, 314242.5355, 1000]
    - [learner_rollouts, 1049.302556, 314237.6033, 1000]
    - [learner_rollouts, 1048.919477, 314245.6418, 1000]
    - [learner_rollouts, 1048.463579, 314237.892, 1000]
    - [learner_rollouts, 1049.000176, 314235.8648, 1000]
    - [learner_rollouts, 1048.687215, 314236.5288, 1000]
    - [learner_rollouts, 1048.540406, 314227.2343, 1000]
    - [learner_rollouts, 1049.174501, 314252.2608, 1000]
    - [learner_rollouts, 1049.658414, 314250.3983, 1000]
    - [learner_rollouts, 1049.914839, 314250.132, 1000]
    - [learner_rollouts, 1050.149396, 314255.0423, 1000]
wasserstein:
  w1: 0.7142891045
  w2: 0.7375487795
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.02 x the demos' distance per episode (rootx_vel 0.05, the demos' 2.39), below 0.80; largest gap rootx_vel 3.93 spreads, beyond 2.00: it moves otherwise than the demos; next rootz 1.38, rooty 1.16; demos against demos 0.03"
  largest_gap: 3.929820968
  largest_gap_state: rootx_vel
  mean_gap: 1.147666212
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
  speed: 0.04943131723
  progress_ratio: 0.0242135659
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootx_vel, 3.929820968, 0.04943131723, 2.389922755, 0.5956471146]
    - [rootz, 1.380055504, 1.138953071, 1.34340452, 0.1553318067]
    - [rooty, 1.164726245, 0.03219310606, -0.009687211303, 0.04098279319]
    - [foot_joint_vel, 0.8430401577, 0.05002800075, 0.1008727531, 5.888193858]
    - [rootz_vel, 0.837792509, -0.01542050216, -0.02040184712, 1.469979923]
    - [thigh_joint, 0.8203931277, -0.336882484, -0.4693879384, 0.1635015769]
    - [foot_joint, 0.8164054072, 0.3552326731, 0.1365215292, 0.5765529564]
    - [rooty_vel, 0.7303779317, 0.005087172946, -0.0006983582363, 0.7271889614]
    - [leg_joint, 0.7225651664, 0.001297823564, -0.04939407617, 0.07530304225]
    - [thigh_joint_vel, 0.7134665355, -0.04710268124, -0.1344069042, 1.646463046]
    - [leg_joint_vel, 0.6656847797, 0.0004325034426, -0.02706104889, 1.684594686]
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
wall_s: 20.70476643

# treward evaluate --reward hopper_s7000_kept/reward.yaml --policy hopper_s7000_kept/policy.bin --bag bags/hopper_s7000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 3.345*rootz_vel + 0.2824*foot_joint_vel - 3.401*rootz_vel*foot_joint_vel + 32.54*foot_joint_vel^2 + 25.19*rootz_vel*foot_joint_vel^2 + 1.013*foot_joint + 193.2*rootx_vel + 5.062*foot_joint*rootx_vel + 4.798*thigh_joint_vel + 37.15*thigh_joint_vel^2 + 0.3606*thigh_joint_vel*foot_joint_vel - 91.66*thigh_joint_vel^2*foot_joint_vel + 266.1*rootz^2*rootx_vel - 20.23*rooty + 61.22*rooty*thigh_joint - 93.82*rooty*foot_joint^2 - 345.3*rooty*rootz_vel^2 - 232.9*rootz^2*thigh_joint + 169.2*rooty*foot_joint*rootz_vel
reward_parameters: 19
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
  policy_file: hopper_s7000_kept/policy.bin
  pooled:
    episodes: 30
    return_mean: 2625.702892
    return_std: 578.5637289
    mean_x_velocity: 2.190556362
    mean_length: 827.2
  std_of_seed_means: 127.5217583
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2487.029157
        return_std: 630.0238224
        mean_x_velocity: 2.140598578
        mean_length: 798.3
        returns: [1511.886934, 3023.556181, 3030.336169, 2228.103659, 3110.067193, 1727.234489, 1683.795781, 2363.06304, 3083.822744, 3108.425382]
        x_velocities: [2.266304869, 2.024520915, 2.031323842, 1.952061392, 2.111059733, 2.235446517, 2.335179564, 2.255886732, 2.084802586, 2.109399627]
        lengths: [463, 1000, 1000, 755, 1000, 534, 505, 726, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2794.889119
        return_std: 443.8461022
        mean_x_velocity: 2.23323469
        mean_length: 867.3
        returns: [2886.556214, 2319.183808, 3250.108049, 2806.824966, 3249.831574, 2703.778686, 1713.135906, 3042.383868, 3044.251331, 2932.836792]
        x_velocities: [2.284915672, 2.271994348, 2.251107197, 2.314822733, 2.250800482, 2.310367792, 2.314528232, 2.043334047, 2.045237955, 2.245238439]
        lengths: [879, 709, 1000, 847, 1000, 817, 517, 1000, 1000, 904]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2595.190399
        return_std: 601.2430371
        mean_x_velocity: 2.197835819
        mean_length: 816
        returns: [1996.518574, 1699.147068, 1771.553118, 3208.79281, 3042.655201, 3100.565122, 3018.020015, 2009.473883, 3090.270552, 3014.907642]
        x_velocities: [2.334035434, 2.262249613, 2.251519687, 2.258674334, 2.237810454, 2.101521921, 2.01898751, 2.257769784, 2.091250148, 2.164539308]
        lengths: [599, 521, 545, 985, 940, 1000, 1000, 617, 1000, 953]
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
  return_mean: 2801.960399
  return_std: 621.9505847
expert_reference: expert_demos
expert_return: 2801.960399
return_ratio: 0.9370949328
learned_return_gap: 16009.50329
correlation:
  pearson: 0.9877405982
  pearson_without_learner: 0.9992867515
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 71371.0614, 615]
    - [expert_policy_rollouts, 2415.016147, 81624.4308, 694]
    - [expert_policy_rollouts, 3387.591443, 116269.0914, 1000]
    - [expert_policy_rollouts, 2084.353348, 70197.10381, 609]
    - [expert_policy_rollouts, 3296.192459, 111863.8018, 1000]
    - [expert_policy_rollouts, 2962.441948, 101091.3033, 857]
    - [expert_policy_rollouts, 2101.138328, 70596.43558, 615]
    - [expert_policy_rollouts, 3376.881325, 115808.0464, 1000]
    - [expert_policy_rollouts, 1881.148712, 65558.74639, 558]
    - [expert_policy_rollouts, 1892.253901, 65682.4012, 561]
    - [expert_policy_rollouts, 3342.698954, 113988.4298, 1000]
    - [expert_policy_rollouts, 2858.172387, 98434.54759, 827]
    - [expert_policy_rollouts, 2063.049775, 69851.62017, 603]
    - [expert_policy_rollouts, 2754.524868, 95922.51234, 803]
    - [expert_policy_rollouts, 1902.00548, 65359.87269, 563]
    - [expert_policy_rollouts, 2355.665594, 79895.78358, 690]
    - [expert_policy_rollouts, 3411.334743, 117209.1875, 1000]
    - [expert_policy_rollouts, 3313.238531, 112555.1709, 1000]
    - [expert_policy_rollouts, 3347.450402, 114994.9684, 1000]
    - [expert_policy_rollouts, 2111.066679, 71200.49233, 617]
    - [expert_policy_rollouts, 2801.170187, 96927.63885, 814]
    - [expert_policy_rollouts, 1902.301164, 65538.43576, 564]
    - [expert_policy_rollouts, 2198.966202, 74899.29976, 640]
    - [expert_policy_rollouts, 3354.748848, 115119.6339, 1000]
    - [expert_policy_rollouts, 3388.446619, 116438.1455, 1000]
    - [expert_policy_rollouts, 3355.262676, 114537.0592, 1000]
    - [expert_policy_rollouts, 2391.464557, 80927.38644, 693]
    - [expert_policy_rollouts, 2804.322816, 96467.90393, 819]
    - [expert_policy_rollouts, 2843.594141, 96737.17062, 830]
    - [expert_policy_rollouts, 1939.166559, 66193.71533, 573]
    - [expert_policy_rollouts, 3377.31092, 115705.7588, 1000]
    - [expert_policy_rollouts, 2817.246567, 96629.71187, 824]
    - [expert_policy_rollouts, 2829.605766, 96669.38265, 826]
    - [expert_policy_rollouts, 2195.366114, 74913.81828, 640]
    - [expert_policy_rollouts, 1964.933583, 66977.53612, 578]
    - [expert_policy_rollouts, 1925.718408, 65795.04994, 570]
    - [expert_policy_rollouts, 3336.98401, 113221.0256, 1000]
    - [expert_policy_rollouts, 1969.879389, 67023.38841, 578]
    - [expert_policy_rollouts, 3339.269664, 113056.9393, 1000]
    - [expert_policy_rollouts, 2613.449208, 88756.98933, 744]
    - [expert_policy_rollouts, 2115.782163, 71842.01659, 614]
    - [expert_policy_rollouts, 3026.759532, 104150.7433, 886]
    - [expert_policy_rollouts, 1909.161281, 65707.3316, 564]
    - [expert_policy_rollouts, 3377.520915, 115454.4949, 1000]
    - [expert_policy_rollouts, 3404.78196, 116803.7914, 1000]
    - [expert_policy_rollouts, 1950.96442, 66543.28435, 575]
    - [expert_policy_rollouts, 1898.119469, 65435.03288, 562]
    - [expert_policy_rollouts, 1970.540393, 66393.25323, 582]
    - [expert_policy_rollouts, 3020.859916, 105014.9206, 884]
    - [expert_policy_rollouts, 3381.750612, 115767.3769, 1000]
    - [non_expert_demos, 544.1909928, 12807.04827, 179]
    - [non_expert_demos, 549.7358314, 13335.43016, 176]
    - [non_expert_demos, 554.2219553, 13088.20035, 181]
    - [non_expert_demos, 543.9019152, 13016.11978, 176]
    - [non_expert_demos, 555.9030982, 13641.86796, 180]
    - [non_expert_demos, 560.1882803, 13852.20495, 180]
    - [non_expert_demos, 546.2071957, 13072.08435, 176]
    - [non_expert_demos, 569.338916, 13638.91286, 190]
    - [non_expert_demos, 565.7213591, 14029.44741, 183]
    - [non_expert_demos, 372.5905164, 8077.147891, 145]
    - [non_expert_demos, 16.8600274, -72.24854391, 24]
    - [non_expert_demos, 535.5063291, 12957.38116, 172]
    - [non_expert_demos, 312.7925886, 5988.416195, 147]
    - [non_expert_demos, 564.5289966, 13784.57577, 184]
    - [non_expert_demos, 18.7617375, -58.00597824, 26]
    - [non_expert_demos, 344.598405, 6452.093165, 139]
    - [non_expert_demos, 541.2179774, 13119.68966, 174]
    - [non_expert_demos, 38.00708061, -153.4785295, 54]
    - [non_expert_demos, 14.90285121, -119.5821471, 23]
    - [non_expert_demos, 458.7304279, 11028.61391, 156]
    - [learner_rollouts, 1843.082107, 55765.76224, 562]
    - [learner_rollouts, 3063.913625, 92320.36353, 1000]
    - [learner_rollouts, 2044.30751, 61780.18469, 629]
    - [learner_rollouts, 2740.93142, 84932.58841, 817]
    - [learner_rollouts, 3079.866066, 92853.54372, 1000]
    - [learner_rollouts, 2733.545448, 82862.41219, 840]
    - [learner_rollouts, 2638.737111, 79935.15728, 810]
    - [learner_rollouts, 3018.262512, 89728.3822, 1000]
    - [learner_rollouts, 1755.021617, 52826.28834, 541]
    - [learner_rollouts, 2476.903256, 76029.79293, 742]
    - [learner_rollouts, 1729.874944, 51876.92808, 535]
    - [learner_rollouts, 1880.486979, 56412.24925, 575]
    - [learner_rollouts, 2004.64037, 60869.88469, 607]
    - [learner_rollouts, 3064.742957, 92153.37708, 1000]
    - [learner_rollouts, 2199.170652, 67426.1155, 659]
    - [learner_rollouts, 3152.279789, 95662.24923, 1000]
    - [learner_rollouts, 3147.668122, 96011.10663, 1000]
    - [learner_rollouts, 1888.625848, 56723.37891, 576]
    - [learner_rollouts, 3128.041462, 95450.2087, 1000]
    - [learner_rollouts, 2026.275825, 61907.00551, 619]
    - [learner_rollouts, 3115.09272, 95145.0634, 1000]
    - [learner_rollouts, 3044.02823, 90979.14327, 1000]
    - [learner_rollouts, 3164.087435, 97382.43668, 1000]
    - [learner_rollouts, 3081.179215, 93145.62397, 1000]
    - [learner_rollouts, 2245.103599, 68928.28461, 681]
    - [learner_rollouts, 1995.987094, 60814.10182, 599]
    - [learner_rollouts, 2244.282129, 68788.94116, 684]
    - [learner_rollouts, 2208.540492, 67368.72752, 671]
    - [learner_rollouts, 3127.354581, 95292.98894, 1000]
    - [learner_rollouts, 3076.28937, 92690.50277, 1000]
    - [learner_rollouts, 2885.898352, 86955.23944, 892]
    - [learner_rollouts, 3060.79705, 91960.99195, 1000]
    - [learner_rollouts, 2993.206908, 91122.2257, 917]
    - [learner_rollouts, 3154.540926, 95783.52533, 1000]
    - [learner_rollouts, 2181.053733, 66040.97599, 659]
    - [learner_rollouts, 2515.557165, 76920.91971, 764]
    - [learner_rollouts, 3137.105249, 95532.10985, 1000]
    - [learner_rollouts, 2025.445594, 61401.64903, 621]
    - [learner_rollouts, 3055.389557, 91868.81157, 1000]
    - [learner_rollouts, 1738.672761, 52232.83656, 536]
    - [learner_rollouts, 2533.907645, 76301.59072, 796]
    - [learner_rollouts, 3004.461821, 89216.47672, 1000]
    - [learner_rollouts, 3135.528073, 95879.13704, 1000]
    - [learner_rollouts, 2018.489188, 61073.93275, 617]
    - [learner_rollouts, 3044.334733, 91182.11797, 1000]
    - [learner_rollouts, 3159.06137, 96829.11326, 1000]
    - [learner_rollouts, 3013.035977, 89659.86811, 1000]
    - [learner_rollouts, 3150.511163, 96560.71066, 1000]
    - [learner_rollouts, 3207.573119, 97783.95754, 1000]
    - [learner_rollouts, 1731.16558, 51884.69815, 533]
    - [learner_rollouts, 1999.2802, 60463.06621, 616]
    - [learner_rollouts, 1720.411255, 51729.10615, 529]
    - [learner_rollouts, 3044.574089, 91258.23577, 1000]
    - [learner_rollouts, 3062.157102, 91937.346, 1000]
    - [learner_rollouts, 1878.276748, 56989.34042, 568]
    - [learner_rollouts, 2209.305966, 67359.04218, 673]
    - [learner_rollouts, 1741.816145, 52392.74265, 538]
    - [learner_rollouts, 1665.633059, 50239.31161, 500]
    - [learner_rollouts, 2473.575504, 74702.65539, 770]
    - [learner_rollouts, 3078.996919, 93951.94419, 945]
    - [learner_rollouts, 2004.805223, 60967.69195, 604]
    - [learner_rollouts, 3107.927323, 94343.97592, 1000]
    - [learner_rollouts, 3169.541887, 97431.40388, 1000]
    - [learner_rollouts, 3079.81162, 93297.19905, 1000]
    - [learner_rollouts, 1994.816696, 60447.64447, 604]
    - [learner_rollouts, 1941.695167, 59021.01391, 583]
    - [learner_rollouts, 1880.502057, 56518.47715, 568]
    - [learner_rollouts, 2048.308434, 61604.06627, 632]
    - [learner_rollouts, 1720.527917, 51671.04362, 528]
    - [learner_rollouts, 3024.767522, 90154.85663, 1000]
    - [learner_rollouts, 1702.105282, 51090.93169, 521]
    - [learner_rollouts, 1980.924494, 60186.81448, 597]
    - [learner_rollouts, 3229.064393, 100099.3193, 1000]
    - [learner_rollouts, 3076.459953, 92723.34116, 1000]
    - [learner_rollouts, 3154.304116, 96961.72865, 1000]
    - [learner_rollouts, 3093.161252, 93889.57474, 1000]
    - [learner_rollouts, 2269.112566, 69031.80645, 689]
    - [learner_rollouts, 3158.145489, 95400.49069, 981]
    - [learner_rollouts, 3077.644334, 92580.85679, 1000]
    - [learner_rollouts, 2524.946662, 76562.10487, 789]
wasserstein:
  w1: 0.2979940864
  w2: 0.3165633988
  states_per_set: 1000
  expert_states_available: 82566
  learner_states_available: 24816
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does
  summary: does what the demos do (its base covers 0.91 x the demos' distance per episode (rootx_vel 2.17, the demos' 2.39); episodes 827 steps, the demos' 826; largest gap thigh_joint 0.97 spreads)
  largest_gap: 0.9667527778
  largest_gap_state: thigh_joint
  mean_gap: 0.3132935579
  demos_against_demos_gap: 0.01911692978
  gap_limit: 2
  episode_length: 827.2
  demo_episode_length: 825.66
  length_ratio: 1.001865175
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.39284875
  speed: 2.173237033
  progress_ratio: 0.909915639
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [thigh_joint, 0.9667527778, -0.3129600297, -0.4716525035, 0.1693962784]
    - [leg_joint, 0.710756754, -0.1030564014, -0.04962141601, 0.07618789904]
    - [rooty, 0.5589563329, 0.01006772896, -0.009227860017, 0.04113310452]
    - [rootx_vel, 0.3759108785, 2.173237033, 2.39284875, 0.606624169]
    - [leg_joint_vel, 0.2954508535, -0.0282739233, -0.03396665041, 1.699351039]
    - [thigh_joint_vel, 0.1598253747, -0.1493154608, -0.1481814916, 1.654041984]
    - [rootz, 0.117496627, 1.354259093, 1.341810507, 0.1567811241]
    - [rootz_vel, 0.08068886177, -0.05488277122, -0.02985220484, 1.469811647]
    - [foot_joint_vel, 0.06975995125, 0.1277786389, 0.1156407396, 5.888846151]
    - [foot_joint, 0.0693273023, 0.1736929193, 0.1345784011, 0.5774008151]
    - [rooty_vel, 0.04130342314, 0.0007714018583, -0.0002836612124, 0.7349060982]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.13 x the demos' distance per episode (rootx_vel 1.86, the demos' 2.39), below 0.80; its episodes last 143 steps, the demos' 826 (below 0.80 of them); largest gap leg_joint 2.86 spreads, beyond 2.00: it moves otherwise than the demos; next rootz 1.51, rootx_vel 1.09; demos against demos 0.02"
  largest_gap: 2.857996997
  largest_gap_state: leg_joint
  mean_gap: 0.8194692348
  demos_against_demos_gap: 0.01911692978
  gap_limit: 2
  episode_length: 143.25
  demo_episode_length: 825.66
  length_ratio: 0.1734975656
  min_length_ratio: 0.8
  episodes: 20
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.39284875
  speed: 1.858533657
  progress_ratio: 0.1347561416
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [leg_joint, 2.857996997, -0.2673133653, -0.04962141601, 0.07618789904]
    - [rootz, 1.510983747, 1.104916798, 1.341810507, 0.1567811241]
    - [rootx_vel, 1.093818728, 1.858533657, 2.39284875, 0.606624169]
    - [rooty, 0.9898827324, 0.02680032409, -0.009227860017, 0.04113310452]
    - [thigh_joint, 0.8494239383, -0.4305388849, -0.4716525035, 0.1693962784]
    - [thigh_joint_vel, 0.4411543898, -0.8740634646, -0.1481814916, 1.654041984]
    - [leg_joint_vel, 0.3862698057, -0.2081017274, -0.03396665041, 1.699351039]
    - [rootz_vel, 0.349889575, -0.395595195, -0.02985220484, 1.469811647]
    - [foot_joint_vel, 0.2177767189, 0.09678758772, 0.1156407396, 5.888846151]
    - [rooty_vel, 0.180802492, 0.009611521859, -0.0002836612124, 0.7349060982]
    - [foot_joint, 0.1361624582, 0.2076158219, 0.1345784011, 0.5774008151]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
expert_policy_verdict:
  verdict: does
  summary: does what the demos do (its base covers 0.88 x the demos' distance per episode (rootx_vel 2.42, the demos' 2.39); episodes 721 steps, the demos' 826; largest gap thigh_joint 0.12 spreads)
  largest_gap: 0.1171143873
  largest_gap_state: thigh_joint
  mean_gap: 0.05167852246
  demos_against_demos_gap: 0.01911692978
  gap_limit: 2
  episode_length: 721.2
  demo_episode_length: 825.66
  length_ratio: 0.8734830318
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.39284875
  speed: 2.415180731
  progress_ratio: 0.8816350753
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [thigh_joint, 0.1171143873, -0.4769829463, -0.4716525035, 0.1693962784]
    - [rooty, 0.1023442492, -0.009050277264, -0.009227860017, 0.04113310452]
    - [rootx_vel, 0.09926011482, 2.415180731, 2.39284875, 0.606624169]
    - [rooty_vel, 0.05498705973, 0.001677083084, -0.0002836612124, 0.7349060982]
    - [rootz, 0.04624575683, 1.339682843, 1.341810507, 0.1567811241]
    - [thigh_joint_vel, 0.03629419019, -0.2045123459, -0.1481814916, 1.654041984]
    - [rootz_vel, 0.03010568733, -0.07190447306, -0.02985220484, 1.469811647]
    - [leg_joint_vel, 0.02642015613, -0.04760003132, -0.03396665041, 1.699351039]
    - [leg_joint, 0.02396082197, -0.05136836193, -0.04962141601, 0.07618789904]
    - [foot_joint_vel, 0.01891912019, 0.1000758131, 0.1156407396, 5.888846151]
    - [foot_joint, 0.01281220338, 0.1406541498, 0.1345784011, 0.5774008151]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
wall_s: 19.24024318
evaluated_run:
  directory: hopper_s7000_kept
  state: done
  completed_iterations: 75

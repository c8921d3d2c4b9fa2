# treward evaluate --reward runs/hopper_s7000/reward.yaml --policy runs/hopper_s7000/policy.bin --bag bags/hopper_s7000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 4.04*rootz_vel + 0.4343*foot_joint_vel - 7.296*rootz_vel*foot_joint_vel + 53.12*foot_joint_vel^2 + 40.08*rootz_vel*foot_joint_vel^2 + 2.265*foot_joint + 309.3*rootx_vel + 8.623*foot_joint*rootx_vel + 5.547*thigh_joint_vel + 56.13*thigh_joint_vel^2 - 3.868*thigh_joint_vel*foot_joint_vel - 101.6*thigh_joint_vel^2*foot_joint_vel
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
  policy_file: runs/hopper_s7000/policy.bin
  pooled:
    episodes: 30
    return_mean: 983.374466
    return_std: 24.79273869
    mean_x_velocity: 2.436465754
    mean_length: 286.2333333
  std_of_seed_means: 6.830542161
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 973.7171964
        return_std: 28.68396219
        mean_x_velocity: 2.418685731
        mean_length: 284.9
        returns: [993.2883323, 982.3228959, 927.5284326, 973.8255258, 1014.226218, 961.9371878, 1003.740612, 925.3239509, 994.6019094, 960.3768998]
        x_velocities: [2.368165024, 2.435822132, 2.386304078, 2.406114163, 2.439177434, 2.412276319, 2.450397294, 2.390643419, 2.45459288, 2.443364571]
        lengths: [295, 286, 274, 286, 295, 282, 291, 273, 288, 279]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 988.009926
        return_std: 25.48932339
        mean_x_velocity: 2.445820049
        mean_length: 286.8
        returns: [973.2550478, 1015.568925, 1007.757604, 1007.011565, 982.6830713, 1022.705533, 988.7188011, 985.251478, 934.1150359, 963.0321983]
        x_velocities: [2.440210982, 2.46725748, 2.45233547, 2.473605185, 2.449138201, 2.456226828, 2.422293271, 2.458172074, 2.422819151, 2.416141853]
        lengths: [283, 293, 292, 290, 285, 296, 289, 285, 273, 282]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 988.3962757
        return_std: 15.21826083
        mean_x_velocity: 2.44489148
        mean_length: 287
        returns: [990.8922231, 1007.579441, 986.6796239, 983.0629493, 978.2913967, 979.2792279, 1012.655695, 968.4109961, 1007.753636, 969.3575676]
        x_velocities: [2.453709073, 2.463616745, 2.451076397, 2.426426764, 2.445826173, 2.437185179, 2.457315474, 2.435228836, 2.464178647, 2.414351511]
        lengths: [287, 291, 286, 287, 284, 285, 293, 282, 291, 284]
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
return_ratio: 0.3509594448
learned_return_gap: 59200.74215
correlation:
  pearson: 0.9995730776
  pearson_without_learner: 0.9999378805
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 69869.9276, 615]
    - [expert_policy_rollouts, 2415.016147, 80333.056, 694]
    - [expert_policy_rollouts, 3387.591443, 112562.3599, 1000]
    - [expert_policy_rollouts, 2084.353348, 68918.00347, 609]
    - [expert_policy_rollouts, 3296.192459, 108360.27, 1000]
    - [expert_policy_rollouts, 2962.441948, 98594.38632, 857]
    - [expert_policy_rollouts, 2101.138328, 69434.42917, 615]
    - [expert_policy_rollouts, 3376.881325, 112006.5286, 1000]
    - [expert_policy_rollouts, 1881.148712, 62193.77273, 558]
    - [expert_policy_rollouts, 1892.253901, 62488.99332, 561]
    - [expert_policy_rollouts, 3342.698954, 110623.1005, 1000]
    - [expert_policy_rollouts, 2858.172387, 95275.72842, 827]
    - [expert_policy_rollouts, 2063.049775, 68141.40081, 603]
    - [expert_policy_rollouts, 2754.524868, 91738.46892, 803]
    - [expert_policy_rollouts, 1902.00548, 62748.57253, 563]
    - [expert_policy_rollouts, 2355.665594, 77837.72689, 690]
    - [expert_policy_rollouts, 3411.334743, 113091.8455, 1000]
    - [expert_policy_rollouts, 3313.238531, 109199.9922, 1000]
    - [expert_policy_rollouts, 3347.450402, 110692.7165, 1000]
    - [expert_policy_rollouts, 2111.066679, 69804.62618, 617]
    - [expert_policy_rollouts, 2801.170187, 93239.5494, 814]
    - [expert_policy_rollouts, 1902.301164, 62762.10928, 564]
    - [expert_policy_rollouts, 2198.966202, 73024.94145, 640]
    - [expert_policy_rollouts, 3354.748848, 111018.7964, 1000]
    - [expert_policy_rollouts, 3388.446619, 112497.795, 1000]
    - [expert_policy_rollouts, 3355.262676, 111146.8838, 1000]
    - [expert_policy_rollouts, 2391.464557, 79418.89421, 693]
    - [expert_policy_rollouts, 2804.322816, 93218.97293, 819]
    - [expert_policy_rollouts, 2843.594141, 94556.2583, 830]
    - [expert_policy_rollouts, 1939.166559, 63985.60371, 573]
    - [expert_policy_rollouts, 3377.31092, 112244.1266, 1000]
    - [expert_policy_rollouts, 2817.246567, 93574.38231, 824]
    - [expert_policy_rollouts, 2829.605766, 94102.01593, 826]
    - [expert_policy_rollouts, 2195.366114, 72858.03349, 640]
    - [expert_policy_rollouts, 1964.933583, 65010.39765, 578]
    - [expert_policy_rollouts, 1925.718408, 63504.91669, 570]
    - [expert_policy_rollouts, 3336.98401, 110410.2963, 1000]
    - [expert_policy_rollouts, 1969.879389, 65239.60544, 578]
    - [expert_policy_rollouts, 3339.269664, 110326.495, 1000]
    - [expert_policy_rollouts, 2613.449208, 87087.25376, 744]
    - [expert_policy_rollouts, 2115.782163, 70114.43555, 614]
    - [expert_policy_rollouts, 3026.759532, 100474.8654, 886]
    - [expert_policy_rollouts, 1909.161281, 63027.42299, 564]
    - [expert_policy_rollouts, 3377.520915, 112248.3434, 1000]
    - [expert_policy_rollouts, 3404.78196, 113489.3003, 1000]
    - [expert_policy_rollouts, 1950.96442, 64507.43514, 575]
    - [expert_policy_rollouts, 1898.119469, 62655.68163, 562]
    - [expert_policy_rollouts, 1970.540393, 65081.5327, 582]
    - [expert_policy_rollouts, 3020.859916, 100312.3814, 884]
    - [expert_policy_rollouts, 3381.750612, 112492.529, 1000]
    - [non_expert_demos, 544.1909928, 16894.88875, 179]
    - [non_expert_demos, 549.7358314, 17241.72399, 176]
    - [non_expert_demos, 554.2219553, 17200.83599, 181]
    - [non_expert_demos, 543.9019152, 16973.10353, 176]
    - [non_expert_demos, 555.9030982, 17331.98227, 180]
    - [non_expert_demos, 560.1882803, 17562.69229, 180]
    - [non_expert_demos, 546.2071957, 17087.54908, 176]
    - [non_expert_demos, 569.338916, 17664.02836, 190]
    - [non_expert_demos, 565.7213591, 17759.54859, 183]
    - [non_expert_demos, 372.5905164, 10657.15841, 145]
    - [non_expert_demos, 16.8600274, -280.05321, 24]
    - [non_expert_demos, 535.5063291, 16760.47935, 172]
    - [non_expert_demos, 312.7925886, 7261.920808, 147]
    - [non_expert_demos, 564.5289966, 17542.90797, 184]
    - [non_expert_demos, 18.7617375, -285.5263082, 26]
    - [non_expert_demos, 344.598405, 9155.471673, 139]
    - [non_expert_demos, 541.2179774, 16933.74287, 174]
    - [non_expert_demos, 38.00708061, -618.0698014, 54]
    - [non_expert_demos, 14.90285121, -320.1258779, 23]
    - [non_expert_demos, 458.7304279, 13898.98236, 156]
    - [learner_rollouts, 985.5440034, 33900.32856, 285]
    - [learner_rollouts, 998.3928508, 34355.9302, 289]
    - [learner_rollouts, 946.4978438, 32638.22534, 276]
    - [learner_rollouts, 962.9044469, 33228.86266, 281]
    - [learner_rollouts, 940.2776996, 32143.37159, 278]
    - [learner_rollouts, 981.9330931, 33701.61457, 286]
    - [learner_rollouts, 957.8910662, 33076.73713, 280]
    - [learner_rollouts, 991.1849632, 33986.78733, 288]
    - [learner_rollouts, 991.0822538, 34084.25262, 288]
    - [learner_rollouts, 988.9716809, 33963.03458, 288]
    - [learner_rollouts, 1015.52335, 34775.66451, 293]
    - [learner_rollouts, 1001.797417, 34413.74983, 290]
    - [learner_rollouts, 1003.878202, 34333.78775, 291]
    - [learner_rollouts, 994.5649554, 34050.14969, 287]
    - [learner_rollouts, 1005.281872, 34504.4887, 289]
    - [learner_rollouts, 1004.874682, 34490.02094, 290]
    - [learner_rollouts, 1022.942134, 35005.3625, 296]
    - [learner_rollouts, 972.1146812, 33538.13553, 283]
    - [learner_rollouts, 1011.156584, 34615.28554, 292]
    - [learner_rollouts, 957.1604593, 32974.31666, 280]
    - [learner_rollouts, 1004.22595, 34453.70798, 291]
    - [learner_rollouts, 1019.797544, 34979.8818, 295]
    - [learner_rollouts, 1017.770833, 34808.35243, 294]
    - [learner_rollouts, 959.9962197, 32906.4301, 281]
    - [learner_rollouts, 1026.698011, 35163.5988, 297]
    - [learner_rollouts, 1008.79859, 34601.28546, 291]
    - [learner_rollouts, 968.5354616, 33355.38265, 282]
    - [learner_rollouts, 975.3062198, 33556.44659, 285]
    - [learner_rollouts, 974.9666223, 33583.37805, 284]
    - [learner_rollouts, 918.2721526, 31169.26289, 271]
    - [learner_rollouts, 983.5379927, 33776.15508, 286]
    - [learner_rollouts, 978.824905, 33654.52733, 283]
    - [learner_rollouts, 1012.204168, 34598.02555, 294]
    - [learner_rollouts, 1013.174253, 34751.62881, 293]
    - [learner_rollouts, 981.6104631, 33698.95661, 284]
    - [learner_rollouts, 946.2324166, 32174.74414, 278]
    - [learner_rollouts, 990.1479384, 33655.95825, 294]
    - [learner_rollouts, 960.2256576, 33255.16726, 278]
    - [learner_rollouts, 1006.792735, 34567.57722, 289]
    - [learner_rollouts, 1009.524468, 34508.16679, 293]
    - [learner_rollouts, 936.5120289, 31756.39444, 274]
    - [learner_rollouts, 971.6969603, 33446.16665, 283]
    - [learner_rollouts, 997.208862, 34237.69052, 289]
    - [learner_rollouts, 994.7169201, 34067.74629, 288]
    - [learner_rollouts, 1009.454393, 34671.83529, 290]
    - [learner_rollouts, 981.8837908, 33793.47467, 287]
    - [learner_rollouts, 942.6954738, 31981.00953, 275]
    - [learner_rollouts, 988.5613787, 33912.47415, 289]
    - [learner_rollouts, 947.5160465, 32717.15601, 276]
    - [learner_rollouts, 996.5028073, 34222.04739, 289]
    - [learner_rollouts, 984.0944592, 33882.82675, 287]
    - [learner_rollouts, 970.9617353, 33519.06633, 282]
    - [learner_rollouts, 971.7146545, 33454.69247, 281]
    - [learner_rollouts, 1006.280604, 34508.8373, 290]
    - [learner_rollouts, 952.4036214, 32887.1307, 277]
    - [learner_rollouts, 954.864427, 32956.86615, 277]
    - [learner_rollouts, 978.0184903, 33623.67742, 285]
    - [learner_rollouts, 987.6267165, 33981.02901, 288]
    - [learner_rollouts, 999.9985882, 34252.34725, 289]
    - [learner_rollouts, 1023.875905, 35027.20691, 297]
    - [learner_rollouts, 976.6431902, 33673.7751, 284]
    - [learner_rollouts, 955.0681311, 32506.56408, 281]
    - [learner_rollouts, 983.3403563, 33780.41487, 286]
    - [learner_rollouts, 991.3476498, 34038.63243, 287]
    - [learner_rollouts, 959.8371759, 33140.59884, 279]
    - [learner_rollouts, 988.9584776, 34007.73782, 287]
    - [learner_rollouts, 1009.058677, 34600.80957, 291]
    - [learner_rollouts, 988.1324609, 33782.08248, 288]
    - [learner_rollouts, 989.1572862, 33504.09773, 295]
    - [learner_rollouts, 1008.326924, 34588.56135, 290]
    - [learner_rollouts, 992.2705472, 34062.65087, 288]
    - [learner_rollouts, 1014.635191, 34756.2535, 293]
    - [learner_rollouts, 1012.434445, 34676.07755, 293]
    - [learner_rollouts, 942.3734475, 32559.8362, 275]
    - [learner_rollouts, 972.4062762, 33466.96042, 285]
    - [learner_rollouts, 987.525926, 33795.36005, 288]
    - [learner_rollouts, 1010.598517, 34544.2157, 293]
    - [learner_rollouts, 985.3043603, 33820.18305, 285]
    - [learner_rollouts, 988.4726726, 33905.33, 285]
    - [learner_rollouts, 1010.158894, 34505.9936, 294]
wasserstein:
  w1: 0.4464087796
  w2: 0.4764688057
  states_per_set: 1000
  expert_states_available: 82566
  learner_states_available: 8587
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: its episodes last 286 steps, the demos' 826 (below 0.80 of them); largest gap leg_joint 2.13 spreads (limit 2.00); next rooty 1.33, rootx_vel 1.04; demos against demos 0.02"
  largest_gap: 2.130597905
  largest_gap_state: leg_joint
  mean_gap: 0.7015229954
  demos_against_demos_gap: 0.01911692978
  gap_limit: 2
  episode_length: 286.2333333
  demo_episode_length: 825.66
  length_ratio: 0.3466721572
  min_length_ratio: 0.8
  episodes: 30
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [leg_joint, 2.130597905, -0.2091969518, -0.04962141601, 0.07618789904]
    - [rooty, 1.328412545, 0.0454010244, -0.009227860017, 0.04113310452]
    - [rootx_vel, 1.040734109, 2.430647309, 2.39284875, 0.606624169]
    - [thigh_joint, 0.9220295341, -0.4955164164, -0.4716525035, 0.1693962784]
    - [rootz, 0.6976472762, 1.232433231, 1.341810507, 0.1567811241]
    - [thigh_joint_vel, 0.5354732555, -0.6560551345, -0.1481814916, 1.654041984]
    - [leg_joint_vel, 0.476880078, -0.04560025744, -0.03396665041, 1.699351039]
    - [rooty_vel, 0.169970252, 0.001406662139, -0.0002836612124, 0.7349060982]
    - [foot_joint_vel, 0.1514463217, 0.03258960923, 0.1156407396, 5.888846151]
    - [rootz_vel, 0.1428160975, -0.2380629793, -0.02985220484, 1.469811647]
    - [foot_joint, 0.1207455752, 0.2007307737, 0.1345784011, 0.5774008151]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: its episodes last 143 steps, the demos' 826 (below 0.80 of them); largest gap leg_joint 2.86 spreads (limit 2.00); next rootz 1.51, rootx_vel 1.09; demos against demos 0.02"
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
  summary: does what the demos do (largest gap thigh_joint 0.12 spreads, limit 2.00; demos against demos 0.02; episodes 721 steps, the demos' 826)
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
wall_s: 6.817850763
evaluated_run:
  directory: runs/hopper_s7000
  state: done
  completed_iterations: 75

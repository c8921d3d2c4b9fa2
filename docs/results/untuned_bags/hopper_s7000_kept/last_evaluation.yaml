# treward evaluate --reward hopper_s7000_kept/reward_iter_075.yaml --policy hopper_s7000_kept/policy_last.bin --bag bags/hopper_s7000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 3.7*rootz_vel + 0.3468*foot_joint_vel - 6.383*rootz_vel*foot_joint_vel + 42.83*foot_joint_vel^2 + 28.76*rootz_vel*foot_joint_vel^2 + 1.173*foot_joint + 246.5*rootx_vel + 5.186*foot_joint*rootx_vel + 5.069*thigh_joint_vel + 37.77*thigh_joint_vel^2 + 3.874*thigh_joint_vel*foot_joint_vel - 115.8*thigh_joint_vel^2*foot_joint_vel + 375.3*rootz^2*rootx_vel - 27.46*rooty + 89.7*rooty*thigh_joint - 149.7*rooty*foot_joint^2 - 629*rooty*rootz_vel^2 - 437.9*rootz^2*thigh_joint + 356*rooty*foot_joint*rootz_vel - 15.79*foot_joint*leg_joint_vel*foot_joint_vel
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
  policy_file: hopper_s7000_kept/policy_last.bin
  pooled:
    episodes: 30
    return_mean: 878.7261534
    return_std: 101.3157377
    mean_x_velocity: 2.249307589
    mean_length: 270.2
  std_of_seed_means: 14.56473244
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 897.2838636
        return_std: 115.7817264
        mean_x_velocity: 2.260860417
        mean_length: 274.8
        returns: [1048.246818, 810.1914164, 845.2352498, 1086.334047, 847.0603403, 806.6800858, 763.8859797, 828.7301313, 863.5107074, 1072.96386]
        x_velocities: [2.350166344, 2.229007041, 2.214940782, 2.343668342, 2.234163729, 2.227875504, 2.251795599, 2.22577037, 2.187533035, 2.343683423]
        lengths: [313, 251, 263, 325, 262, 250, 235, 257, 271, 321]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 861.7074216
        return_std: 76.12983042
        mean_x_velocity: 2.242603002
        mean_length: 265.7
        returns: [839.4893313, 826.2047318, 971.3938099, 781.3336608, 850.9411011, 764.1742199, 837.6290785, 856.7871804, 861.6434707, 1027.477632]
        x_velocities: [2.217564527, 2.228497358, 2.294031768, 2.256738284, 2.212219719, 2.26691747, 2.21044725, 2.210088769, 2.192418029, 2.337106839]
        lengths: [261, 256, 295, 240, 265, 234, 261, 267, 270, 308]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 877.187175
        return_std: 104.676084
        mean_x_velocity: 2.244459348
        mean_length: 270.1
        returns: [800.0397357, 806.6926317, 831.4285307, 859.7373827, 1066.012446, 861.1439218, 1097.960984, 808.2410352, 806.6387937, 833.9762881]
        x_velocities: [2.240192913, 2.227934851, 2.223736307, 2.209133607, 2.34284643, 2.20242251, 2.328237706, 2.221239763, 2.227720421, 2.221128973]
        lengths: [247, 250, 258, 268, 319, 269, 330, 251, 250, 259]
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
return_ratio: 0.3136111965
learned_return_gap: 97007.6375
correlation:
  pearson: 0.9993567612
  pearson_without_learner: 0.9991095928
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 99557.16075, 615]
    - [expert_policy_rollouts, 2415.016147, 113873.7336, 694]
    - [expert_policy_rollouts, 3387.591443, 162194.6481, 1000]
    - [expert_policy_rollouts, 2084.353348, 97857.9275, 609]
    - [expert_policy_rollouts, 3296.192459, 156122.2555, 1000]
    - [expert_policy_rollouts, 2962.441948, 141023.5032, 857]
    - [expert_policy_rollouts, 2101.138328, 98410.02559, 615]
    - [expert_policy_rollouts, 3376.881325, 161564.2307, 1000]
    - [expert_policy_rollouts, 1881.148712, 91853.0373, 558]
    - [expert_policy_rollouts, 1892.253901, 91983.98022, 561]
    - [expert_policy_rollouts, 3342.698954, 158989.6068, 1000]
    - [expert_policy_rollouts, 2858.172387, 137512.4679, 827]
    - [expert_policy_rollouts, 2063.049775, 97499.7472, 603]
    - [expert_policy_rollouts, 2754.524868, 134185.8919, 803]
    - [expert_policy_rollouts, 1902.00548, 91489.46107, 563]
    - [expert_policy_rollouts, 2355.665594, 111626.2624, 690]
    - [expert_policy_rollouts, 3411.334743, 163811.6641, 1000]
    - [expert_policy_rollouts, 3313.238531, 157010.5386, 1000]
    - [expert_policy_rollouts, 3347.450402, 160596.2721, 1000]
    - [expert_policy_rollouts, 2111.066679, 99304.37911, 617]
    - [expert_policy_rollouts, 2801.170187, 135551.4849, 814]
    - [expert_policy_rollouts, 1902.301164, 91749.59044, 564]
    - [expert_policy_rollouts, 2198.966202, 104608.3079, 640]
    - [expert_policy_rollouts, 3354.748848, 160824.3383, 1000]
    - [expert_policy_rollouts, 3388.446619, 162535.5009, 1000]
    - [expert_policy_rollouts, 3355.262676, 159815.7888, 1000]
    - [expert_policy_rollouts, 2391.464557, 112933.1909, 693]
    - [expert_policy_rollouts, 2804.322816, 134784.1064, 819]
    - [expert_policy_rollouts, 2843.594141, 134872.263, 830]
    - [expert_policy_rollouts, 1939.166559, 92568.01185, 573]
    - [expert_policy_rollouts, 3377.31092, 161361.0561, 1000]
    - [expert_policy_rollouts, 2817.246567, 134950.1949, 824]
    - [expert_policy_rollouts, 2829.605766, 134870.1701, 826]
    - [expert_policy_rollouts, 2195.366114, 104666.3715, 640]
    - [expert_policy_rollouts, 1964.933583, 93571.15, 578]
    - [expert_policy_rollouts, 1925.718408, 92020.59828, 570]
    - [expert_policy_rollouts, 3336.98401, 157833.7068, 1000]
    - [expert_policy_rollouts, 1969.879389, 93576.97595, 578]
    - [expert_policy_rollouts, 3339.269664, 157648.4356, 1000]
    - [expert_policy_rollouts, 2613.449208, 123860.4125, 744]
    - [expert_policy_rollouts, 2115.782163, 100242.823, 614]
    - [expert_policy_rollouts, 3026.759532, 145588.7518, 886]
    - [expert_policy_rollouts, 1909.161281, 91978.85225, 564]
    - [expert_policy_rollouts, 3377.520915, 160971.1157, 1000]
    - [expert_policy_rollouts, 3404.78196, 162869.6896, 1000]
    - [expert_policy_rollouts, 1950.96442, 92986.98355, 575]
    - [expert_policy_rollouts, 1898.119469, 91623.46855, 562]
    - [expert_policy_rollouts, 1970.540393, 92611.25899, 582]
    - [expert_policy_rollouts, 3020.859916, 146985.981, 884]
    - [expert_policy_rollouts, 3381.750612, 161381.8112, 1000]
    - [non_expert_demos, 544.1909928, 17117.3704, 179]
    - [non_expert_demos, 549.7358314, 17864.68021, 176]
    - [non_expert_demos, 554.2219553, 17496.95796, 181]
    - [non_expert_demos, 543.9019152, 17393.63915, 176]
    - [non_expert_demos, 555.9030982, 18280.44393, 180]
    - [non_expert_demos, 560.1882803, 18624.58803, 180]
    - [non_expert_demos, 546.2071957, 17480.58482, 176]
    - [non_expert_demos, 569.338916, 18318.22038, 190]
    - [non_expert_demos, 565.7213591, 18800.88478, 183]
    - [non_expert_demos, 372.5905164, 10852.10681, 145]
    - [non_expert_demos, 16.8600274, -80.15356123, 24]
    - [non_expert_demos, 535.5063291, 17332.41773, 172]
    - [non_expert_demos, 312.7925886, 8442.312739, 147]
    - [non_expert_demos, 564.5289966, 18555.30391, 184]
    - [non_expert_demos, 18.7617375, -61.48436748, 26]
    - [non_expert_demos, 344.598405, 8720.838452, 139]
    - [non_expert_demos, 541.2179774, 17582.68917, 174]
    - [non_expert_demos, 38.00708061, -177.458338, 54]
    - [non_expert_demos, 14.90285121, -144.3283819, 23]
    - [non_expert_demos, 458.7304279, 14913.85466, 156]
    - [learner_rollouts, 850.0812321, 34870.13004, 265]
    - [learner_rollouts, 865.1248995, 35485.73367, 270]
    - [learner_rollouts, 1046.798956, 43649.5013, 314]
    - [learner_rollouts, 950.8257967, 39577.20843, 290]
    - [learner_rollouts, 805.0894949, 33025.3447, 249]
    - [learner_rollouts, 1093.270921, 45716.44653, 328]
    - [learner_rollouts, 842.0876174, 34488.73281, 262]
    - [learner_rollouts, 861.7782881, 36064.32895, 270]
    - [learner_rollouts, 943.4406428, 39137.52825, 289]
    - [learner_rollouts, 944.875705, 39353.97202, 289]
    - [learner_rollouts, 772.9037849, 31737.08731, 238]
    - [learner_rollouts, 856.5963614, 35328.21902, 267]
    - [learner_rollouts, 798.8427715, 32819.9392, 246]
    - [learner_rollouts, 1073.038297, 44887.87412, 321]
    - [learner_rollouts, 845.5527359, 34650.78324, 263]
    - [learner_rollouts, 822.2603773, 33805.3521, 255]
    - [learner_rollouts, 865.3338204, 35501.71623, 270]
    - [learner_rollouts, 816.0590958, 33501.0335, 253]
    - [learner_rollouts, 816.345271, 33427.35233, 254]
    - [learner_rollouts, 820.8853737, 33646.35529, 255]
    - [learner_rollouts, 850.3786484, 34904.61732, 265]
    - [learner_rollouts, 825.0992494, 33808.99716, 257]
    - [learner_rollouts, 867.3450012, 36363.48535, 273]
    - [learner_rollouts, 979.7907211, 40760.62382, 297]
    - [learner_rollouts, 819.9269787, 33578.93128, 255]
    - [learner_rollouts, 872.7037051, 36821.1785, 275]
    - [learner_rollouts, 773.8506826, 31793.90626, 238]
    - [learner_rollouts, 778.5441309, 32035.07921, 240]
    - [learner_rollouts, 819.0240974, 33645.06058, 254]
    - [learner_rollouts, 837.2978747, 34331.33098, 260]
    - [learner_rollouts, 842.8977309, 34638.29559, 262]
    - [learner_rollouts, 835.0044964, 34165.9565, 260]
    - [learner_rollouts, 861.8418201, 35875.63392, 271]
    - [learner_rollouts, 769.549396, 31551.95287, 236]
    - [learner_rollouts, 795.9724785, 32671.75631, 246]
    - [learner_rollouts, 1107.328457, 46327.64626, 335]
    - [learner_rollouts, 844.5097316, 34604.01209, 263]
    - [learner_rollouts, 784.3667585, 32300.54702, 241]
    - [learner_rollouts, 776.4794293, 31931.2109, 238]
    - [learner_rollouts, 868.6826297, 36414.44976, 274]
    - [learner_rollouts, 1103.244564, 46171.20051, 332]
    - [learner_rollouts, 823.236998, 33709.49669, 256]
    - [learner_rollouts, 800.9346827, 32860.75664, 247]
    - [learner_rollouts, 843.1347729, 34518.59996, 262]
    - [learner_rollouts, 784.9729909, 32240.49804, 242]
    - [learner_rollouts, 856.8880058, 35175.77995, 268]
    - [learner_rollouts, 900.6278473, 37630.60686, 279]
    - [learner_rollouts, 835.3189154, 34334.07727, 259]
    - [learner_rollouts, 783.8504451, 32238.68901, 241]
    - [learner_rollouts, 800.4128645, 32882.44824, 247]
    - [learner_rollouts, 844.2441455, 34700.20165, 262]
    - [learner_rollouts, 794.1153382, 32564.74199, 245]
    - [learner_rollouts, 1047.17546, 43655.37627, 314]
    - [learner_rollouts, 833.8234761, 34166.85571, 259]
    - [learner_rollouts, 777.1804115, 31909.21677, 239]
    - [learner_rollouts, 913.4459869, 38118.96008, 283]
    - [learner_rollouts, 854.1382735, 35138.14343, 266]
    - [learner_rollouts, 778.3846848, 31991.51963, 239]
    - [learner_rollouts, 771.3405323, 31676.91248, 237]
    - [learner_rollouts, 777.9609556, 31999.07226, 240]
    - [learner_rollouts, 843.6764472, 34533.82449, 263]
    - [learner_rollouts, 784.9478354, 32297.4689, 242]
    - [learner_rollouts, 787.7593882, 32442.83265, 242]
    - [learner_rollouts, 1072.030982, 44791.23483, 321]
    - [learner_rollouts, 1074.227903, 44958.70622, 322]
    - [learner_rollouts, 770.5804516, 31611.68871, 237]
    - [learner_rollouts, 830.714016, 34036.24828, 258]
    - [learner_rollouts, 914.2104885, 37924.43327, 283]
    - [learner_rollouts, 854.0098339, 34990.81724, 266]
    - [learner_rollouts, 876.1629284, 37177.00534, 275]
    - [learner_rollouts, 847.0958889, 34719.91763, 264]
    - [learner_rollouts, 908.8779179, 37778.13984, 281]
    - [learner_rollouts, 775.966722, 31893.6578, 239]
    - [learner_rollouts, 835.8170566, 34200.71627, 260]
    - [learner_rollouts, 843.06082, 34651.12574, 262]
    - [learner_rollouts, 773.048663, 31696.13729, 238]
    - [learner_rollouts, 1094.014474, 45759.34986, 328]
    - [learner_rollouts, 816.6758197, 33449.29416, 254]
    - [learner_rollouts, 865.44965, 35710.80526, 269]
    - [learner_rollouts, 851.1778622, 34784.35232, 266]
wasserstein:
  w1: 0.3577023371
  w2: 0.3815035607
  states_per_set: 1000
  expert_states_available: 82566
  learner_states_available: 8106
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.31 x the demos' distance per episode (rootx_vel 2.25, the demos' 2.39), below 0.80; its episodes last 270 steps, the demos' 826 (below 0.80 of them); largest gap thigh_joint 1.67 spreads; demos against demos 0.02"
  largest_gap: 1.669592308
  largest_gap_state: thigh_joint
  mean_gap: 0.5389081098
  demos_against_demos_gap: 0.01911692978
  gap_limit: 2
  episode_length: 270.2
  demo_episode_length: 825.66
  length_ratio: 0.3272533488
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.39284875
  speed: 2.247042438
  progress_ratio: 0.3073124296
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [thigh_joint, 1.669592308, -0.7227619514, -0.4716525035, 0.1693962784]
    - [rootz, 1.211548531, 1.151862614, 1.341810507, 0.1567811241]
    - [leg_joint, 0.669651856, -0.0005905526033, -0.04962141601, 0.07618789904]
    - [leg_joint_vel, 0.559432516, -0.01756261023, -0.03396665041, 1.699351039]
    - [rootx_vel, 0.4828438871, 2.247042438, 2.39284875, 0.606624169]
    - [rooty, 0.4667988059, 0.00719513786, -0.009227860017, 0.04113310452]
    - [thigh_joint_vel, 0.3650086947, -0.7151339092, -0.1481814916, 1.654041984]
    - [rootz_vel, 0.1927962924, -0.2540481319, -0.02985220484, 1.469811647]
    - [rooty_vel, 0.1423976021, -0.01899183739, -0.0002836612124, 0.7349060982]
    - [foot_joint_vel, 0.08826784737, 0.2274095132, 0.1156407396, 5.888846151]
    - [foot_joint, 0.07965086765, 0.1091081409, 0.1345784011, 0.5774008151]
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
wall_s: 10.89552961

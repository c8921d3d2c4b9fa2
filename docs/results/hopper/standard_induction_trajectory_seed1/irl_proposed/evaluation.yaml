# treward evaluate --reward runs/hopper_induction_trajectory_seed1/reward.yaml --policy runs/hopper_induction_trajectory_seed1/policy.bin --bag bags/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
reward_expression: 0.1639*foot_joint - 0.433*rootz_vel - 47.48*foot_joint*rootz_vel + 78.07*rootz + 0.3398*rootz*foot_joint - 0.6712*rootz*rootz_vel - 82.45*rootz*foot_joint*rootz_vel + 216.1*rootx_vel + 343.3*rootz*rootx_vel + 4.086*foot_joint*rootx_vel + 6.996*rootz*foot_joint*rootx_vel + 26.48*rootz^2 + 411.2*leg_joint^3 - 306.3*leg_joint^2 - 668.8*rootz*leg_joint^2 - 64.77*thigh_joint_vel^2*leg_joint_vel + 106.7*foot_joint*thigh_joint_vel*leg_joint_vel - 5.494*foot_joint_vel^3 - 490.7*rooty*leg_joint + 1595*rooty*leg_joint^2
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
  policy_file: runs/hopper_induction_trajectory_seed1/policy.bin
  pooled:
    episodes: 30
    return_mean: 2949.982659
    return_std: 53.41679875
    mean_x_velocity: 1.95075387
    mean_length: 1000
  std_of_seed_means: 11.03370796
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2961.218858
        return_std: 45.05183705
        mean_x_velocity: 1.961996015
        mean_length: 1000
        returns: [2874.368873, 2987.505529, 2991.52163, 2990.668248, 2932.097511, 2940.961109, 2904.014399, 2987.681501, 3031.443891, 2971.92589]
        x_velocities: [1.875163327, 1.988271007, 1.992290303, 1.99144962, 1.932875429, 1.941721184, 1.904778497, 1.988479171, 2.032239237, 1.97269238]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2934.987729
        return_std: 65.2825885
        mean_x_velocity: 1.935753616
        mean_length: 1000
        returns: [2966.99526, 2920.72542, 2996.476959, 2777.791306, 2942.775356, 2900.092219, 3011.744766, 2987.44073, 2959.564257, 2886.271021]
        x_velocities: [1.967780116, 1.921496613, 1.997249494, 1.778525083, 1.943543447, 1.900825777, 2.012522448, 1.988213942, 1.960341892, 1.887037343]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2953.741388
        return_std: 43.62740709
        mean_x_velocity: 1.954511978
        mean_length: 1000
        returns: [2918.137976, 2895.993265, 3016.80315, 2931.320159, 2959.401712, 2992.770756, 2921.066466, 2937.739821, 2929.815971, 3034.364607]
        x_velocities: [1.91891939, 1.896794746, 2.017585771, 1.932094722, 1.960165122, 1.993528383, 1.921807099, 1.938502212, 1.930588013, 2.03513432]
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
return_ratio: 1.018542298
correlation:
  pearson: 0.9992494111
  pearson_without_learner: 0.9997635576
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 106717.5997, 615]
    - [expert_policy_rollouts, 2415.016147, 124189.4263, 694]
    - [expert_policy_rollouts, 3387.591443, 178357.8754, 1000]
    - [expert_policy_rollouts, 2084.353348, 106688.8611, 609]
    - [expert_policy_rollouts, 3296.192459, 173491.5621, 1000]
    - [expert_policy_rollouts, 2962.441948, 151725.519, 857]
    - [expert_policy_rollouts, 2101.138328, 105820.6389, 615]
    - [expert_policy_rollouts, 3376.881325, 177469.2681, 1000]
    - [expert_policy_rollouts, 1881.148712, 95377.96159, 558]
    - [expert_policy_rollouts, 1892.253901, 96406.57293, 561]
    - [expert_policy_rollouts, 3342.698954, 175386.6155, 1000]
    - [expert_policy_rollouts, 2858.172387, 148194.4129, 827]
    - [expert_policy_rollouts, 2063.049775, 106157.3969, 603]
    - [expert_policy_rollouts, 2754.524868, 141919.0096, 803]
    - [expert_policy_rollouts, 1902.00548, 98343.90521, 563]
    - [expert_policy_rollouts, 2355.665594, 119577.9572, 690]
    - [expert_policy_rollouts, 3411.334743, 178334.1713, 1000]
    - [expert_policy_rollouts, 3313.238531, 173984.1449, 1000]
    - [expert_policy_rollouts, 3347.450402, 176101.1628, 1000]
    - [expert_policy_rollouts, 2111.066679, 107017.7997, 617]
    - [expert_policy_rollouts, 2801.170187, 145422.043, 814]
    - [expert_policy_rollouts, 1902.301164, 98398.93958, 564]
    - [expert_policy_rollouts, 2198.966202, 113937.3058, 640]
    - [expert_policy_rollouts, 3354.748848, 176775.0494, 1000]
    - [expert_policy_rollouts, 3388.446619, 177977.8604, 1000]
    - [expert_policy_rollouts, 3355.262676, 175988.6444, 1000]
    - [expert_policy_rollouts, 2391.464557, 123567.1797, 693]
    - [expert_policy_rollouts, 2804.322816, 146130.6763, 819]
    - [expert_policy_rollouts, 2843.594141, 147913.8741, 830]
    - [expert_policy_rollouts, 1939.166559, 100392.7258, 573]
    - [expert_policy_rollouts, 3377.31092, 176982.5544, 1000]
    - [expert_policy_rollouts, 2817.246567, 147006.6531, 824]
    - [expert_policy_rollouts, 2829.605766, 147540.0585, 826]
    - [expert_policy_rollouts, 2195.366114, 113865.0511, 640]
    - [expert_policy_rollouts, 1964.933583, 101871.0147, 578]
    - [expert_policy_rollouts, 1925.718408, 99563.7513, 570]
    - [expert_policy_rollouts, 3336.98401, 174788.6627, 1000]
    - [expert_policy_rollouts, 1969.879389, 102073.7536, 578]
    - [expert_policy_rollouts, 3339.269664, 176042.6509, 1000]
    - [expert_policy_rollouts, 2613.449208, 133133.6094, 744]
    - [expert_policy_rollouts, 2115.782163, 106290.9092, 614]
    - [expert_policy_rollouts, 3026.759532, 158481.1498, 886]
    - [expert_policy_rollouts, 1909.161281, 98825.10837, 564]
    - [expert_policy_rollouts, 3377.520915, 177017.5303, 1000]
    - [expert_policy_rollouts, 3404.78196, 178256.2138, 1000]
    - [expert_policy_rollouts, 1950.96442, 101172.2623, 575]
    - [expert_policy_rollouts, 1898.119469, 98168.8967, 562]
    - [expert_policy_rollouts, 1970.540393, 101758.9689, 582]
    - [expert_policy_rollouts, 3020.859916, 156753.8168, 884]
    - [expert_policy_rollouts, 3381.750612, 177362.334, 1000]
    - [non_expert_demos, 356.8176428, 16236.44932, 138]
    - [non_expert_demos, 524.5630916, 25075.35892, 175]
    - [non_expert_demos, 539.4126617, 23750.44606, 177]
    - [non_expert_demos, 16.02808935, -681.6762743, 23]
    - [non_expert_demos, 48.0373694, 67.84067568, 69]
    - [non_expert_demos, 548.4131757, 23687.23898, 178]
    - [non_expert_demos, 549.3959249, 25364.4449, 181]
    - [non_expert_demos, 624.7874542, 27255.92637, 207]
    - [non_expert_demos, 549.0829718, 23821.21749, 179]
    - [non_expert_demos, 552.783422, 23741.04272, 178]
    - [non_expert_demos, 19.10565975, -695.1397474, 24]
    - [non_expert_demos, 39.56042605, -1370.412725, 55]
    - [non_expert_demos, 557.0191899, 22455.89045, 180]
    - [non_expert_demos, 558.5926988, 24424.87891, 180]
    - [non_expert_demos, 502.0277962, 22597.92075, 167]
    - [non_expert_demos, 573.8676708, 26731.25942, 184]
    - [non_expert_demos, 349.484184, 14500.59116, 137]
    - [non_expert_demos, 358.5263713, 16806.03482, 140]
    - [non_expert_demos, 542.6291692, 22409.23031, 177]
    - [non_expert_demos, 553.5837508, 23105.13619, 178]
    - [learner_rollouts, 2878.060067, 150778.3206, 1000]
    - [learner_rollouts, 2924.629855, 152741.3491, 1000]
    - [learner_rollouts, 2934.455359, 155273.1472, 1000]
    - [learner_rollouts, 2934.608511, 154129.0338, 1000]
    - [learner_rollouts, 3009.356392, 157516.0313, 1000]
    - [learner_rollouts, 2986.030281, 154804.6014, 1000]
    - [learner_rollouts, 2997.163048, 157305.2921, 1000]
    - [learner_rollouts, 2945.655083, 155038.3294, 1000]
    - [learner_rollouts, 1812.199686, 87251.17055, 581]
    - [learner_rollouts, 2941.185462, 154761.1572, 1000]
    - [learner_rollouts, 2870.513819, 150856.7501, 1000]
    - [learner_rollouts, 2890.714005, 150602.6627, 1000]
    - [learner_rollouts, 2947.452624, 156901.7973, 1000]
    - [learner_rollouts, 2970.162903, 156516.5631, 1000]
    - [learner_rollouts, 2945.665332, 155600.6738, 1000]
    - [learner_rollouts, 2951.597249, 156142.9484, 1000]
    - [learner_rollouts, 2948.474709, 156341.5538, 1000]
    - [learner_rollouts, 2953.198789, 156302.4661, 1000]
    - [learner_rollouts, 3051.62031, 159842.5071, 1000]
    - [learner_rollouts, 2900.3469, 151503.9406, 1000]
    - [learner_rollouts, 2953.269724, 155649.1912, 1000]
    - [learner_rollouts, 2928.923116, 153932.7922, 1000]
    - [learner_rollouts, 2954.948991, 156100.7438, 1000]
    - [learner_rollouts, 2984.328397, 155944.5948, 1000]
    - [learner_rollouts, 2920.303042, 151116.3581, 1000]
    - [learner_rollouts, 2943.078167, 155202.6578, 1000]
    - [learner_rollouts, 2925.321936, 153551.3771, 1000]
    - [learner_rollouts, 2998.053883, 158563.979, 1000]
    - [learner_rollouts, 2924.998839, 153414.1441, 1000]
    - [learner_rollouts, 2934.963657, 155784.6448, 1000]
    - [learner_rollouts, 2887.071295, 151079.2516, 1000]
    - [learner_rollouts, 2303.874451, 118099.2909, 753]
    - [learner_rollouts, 2989.720898, 157704.5444, 1000]
    - [learner_rollouts, 2945.918311, 151248.2377, 1000]
    - [learner_rollouts, 2891.786852, 152064.656, 1000]
    - [learner_rollouts, 2556.21401, 133816.1851, 858]
    - [learner_rollouts, 2974.767007, 154175.5096, 1000]
    - [learner_rollouts, 2947.179802, 153567.4536, 1000]
    - [learner_rollouts, 2950.20575, 157200.941, 1000]
    - [learner_rollouts, 3045.095856, 159536.6002, 1000]
    - [learner_rollouts, 3026.69007, 158457.299, 1000]
    - [learner_rollouts, 2987.018522, 155648.0586, 1000]
    - [learner_rollouts, 2974.545155, 158057.4534, 1000]
    - [learner_rollouts, 2955.196462, 156105.1017, 1000]
    - [learner_rollouts, 2955.110102, 155712.733, 1000]
    - [learner_rollouts, 2008.444436, 90426.26787, 633]
    - [learner_rollouts, 2951.456978, 155175.2523, 1000]
    - [learner_rollouts, 2893.844642, 151708.7204, 1000]
    - [learner_rollouts, 2928.725584, 154329.2204, 1000]
    - [learner_rollouts, 2962.638753, 156496.9709, 1000]
    - [learner_rollouts, 2933.620343, 153509.8801, 1000]
    - [learner_rollouts, 2879.649867, 149319.7094, 1000]
    - [learner_rollouts, 3018.612552, 157712.5837, 1000]
    - [learner_rollouts, 2904.873666, 152701.6127, 1000]
    - [learner_rollouts, 959.3173439, 45706.70716, 321]
    - [learner_rollouts, 2980.467866, 155126.3625, 1000]
    - [learner_rollouts, 2963.390944, 156143.9798, 1000]
    - [learner_rollouts, 2909.938916, 155434.5243, 1000]
    - [learner_rollouts, 2997.109953, 158057.4297, 1000]
    - [learner_rollouts, 2936.538611, 154462.6018, 1000]
    - [learner_rollouts, 2991.750466, 155452.5365, 1000]
    - [learner_rollouts, 2977.737293, 155349.324, 1000]
    - [learner_rollouts, 2975.194612, 155704.4344, 1000]
    - [learner_rollouts, 3068.950003, 161478.8424, 1000]
    - [learner_rollouts, 1913.980582, 89608.24222, 627]
    - [learner_rollouts, 2971.269889, 155001.114, 1000]
    - [learner_rollouts, 2874.837814, 150042.4099, 1000]
    - [learner_rollouts, 2970.926393, 154611.44, 1000]
    - [learner_rollouts, 2999.198584, 158765.6167, 1000]
    - [learner_rollouts, 2946.941304, 154729.1698, 1000]
    - [learner_rollouts, 3034.983798, 156567.2698, 1000]
    - [learner_rollouts, 2987.273796, 158358.9216, 1000]
    - [learner_rollouts, 2957.375181, 156448.5086, 1000]
    - [learner_rollouts, 2996.754888, 155841.1877, 1000]
    - [learner_rollouts, 2999.101513, 159338.1158, 1000]
    - [learner_rollouts, 2940.570739, 154881.7426, 1000]
    - [learner_rollouts, 2974.699469, 157514.5206, 1000]
    - [learner_rollouts, 3004.140923, 156904.5328, 1000]
    - [learner_rollouts, 2926.082001, 151879.6938, 1000]
    - [learner_rollouts, 2928.870285, 153569.8176, 1000]
wasserstein:
  w1: 0.3081099201
  w2: 0.3294347446
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 10.80126791

# treward evaluate --reward runs/w2_second_bag_drop_unhealthy/reward.yaml --policy runs/w2_second_bag_drop_unhealthy/policy.bin --bag bags/walker2d_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
task_file: tasks/walker2d.yaml
ground_truth: true
reward_expression: 156.2*rootz + 176.3*rootx_vel + 4.611*foot_left_joint_vel + 322.6*rootz*rootx_vel + 12.73*rootz*foot_left_joint_vel + 28.28*rootx_vel*foot_left_joint_vel + 61.92*rootz*rootx_vel*foot_left_joint_vel + 475*rootx_vel^2 + 103.5*rootx_vel^2*foot_left_joint_vel + 3.93*foot_joint - 1.85*thigh_joint_vel - 0.9955*foot_joint_vel - 13.49*foot_joint*thigh_joint_vel - 18.91*foot_joint*foot_joint_vel + 4.872*thigh_joint_vel*foot_joint_vel + 71.81*foot_joint*thigh_joint_vel*foot_joint_vel
reward_parameters: 16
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
  policy_file: runs/w2_second_bag_drop_unhealthy/policy.bin
  pooled:
    episodes: 30
    return_mean: 1421.874428
    return_std: 797.8756508
    mean_x_velocity: 1.033569174
    mean_length: 686.4
  std_of_seed_means: 292.7909515
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1095.464837
        return_std: 874.160285
        mean_x_velocity: 0.7668784661
        mean_length: 577.5
        returns: [376.3858438, 485.5998959, 507.3848982, 1249.93039, 2442.382255, 569.8618077, 303.5477415, 342.9345286, 2268.869027, 2407.751983]
        x_velocities: [0.5457711192, 0.8016911385, 0.6505285249, 0.2531191155, 1.445436754, 0.5389600567, -0.2580300697, 1.008700707, 1.271864087, 1.410743228]
        lengths: [244, 270, 308, 1000, 1000, 371, 411, 171, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1364.438347
        return_std: 688.3657693
        mean_x_velocity: 1.053507404
        mean_length: 656.7
        returns: [2339.626003, 1606.665819, 1239.359536, 860.3189767, 2600.829245, 335.2608325, 1512.382261, 1248.535041, 1447.434346, 453.9714118]
        x_velocities: [1.557241699, 1.372702583, 0.4731857057, 0.7446992387, 1.755352782, 1.268557946, 0.5152095549, 1.01386353, 1.37595022, 0.4583107842]
        lengths: [916, 678, 843, 494, 945, 148, 1000, 621, 610, 312]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1805.720099
        return_std: 643.9203383
        mean_x_velocity: 1.280321651
        mean_length: 825
        returns: [1181.018779, 2560.525801, 1094.479274, 1264.171182, 2451.410911, 2178.138878, 2207.666358, 2282.623648, 662.655972, 2174.510192]
        x_velocities: [0.8427294497, 1.563524191, 1.846095266, 0.2664028991, 1.454510909, 1.181194925, 1.210583806, 1.285587403, 1.97502803, 1.177559634]
        lengths: [642, 1000, 385, 1000, 1000, 1000, 1000, 1000, 223, 1000]
expert_demos:
  episodes: 140
  return_mean: 3966.982341
  return_std: 84.73846954
expert_reference: expert_demos
expert_return: 3966.982341
return_ratio: 0.3584272138
learned_return_gap: 96851.38278
correlation:
  pearson: 0.9907602478
  pearson_without_learner: 0.9935083092
  trajectories: 150
  mix:
    expert_demos: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_demos, 4015.211292, 175780.3114, 1000]
    - [expert_demos, 4028.937345, 177086.4426, 1000]
    - [expert_demos, 3823.962645, 168100.3973, 1000]
    - [expert_demos, 4003.853537, 176003.0093, 1000]
    - [expert_demos, 3945.853528, 174535.4295, 1000]
    - [expert_demos, 4009.855825, 176761.3904, 1000]
    - [expert_demos, 3995.608798, 176175.1129, 1000]
    - [expert_demos, 4002.115111, 175835.6147, 1000]
    - [expert_demos, 3964.238662, 175102.6125, 1000]
    - [expert_demos, 3779.241678, 167372.5922, 1000]
    - [expert_demos, 4016.281232, 176175.4062, 1000]
    - [expert_demos, 4010.120352, 176024.6012, 1000]
    - [expert_demos, 3852.417361, 171934.8929, 1000]
    - [expert_demos, 4006.620749, 175400.9631, 1000]
    - [expert_demos, 3981.791242, 175921.0208, 1000]
    - [expert_demos, 3691.271448, 163942.5641, 1000]
    - [expert_demos, 4098.777486, 178614.9473, 1000]
    - [expert_demos, 3910.265784, 172491.6105, 1000]
    - [expert_demos, 4025.788028, 176986.5606, 1000]
    - [expert_demos, 3942.592391, 173277.4475, 1000]
    - [expert_demos, 4011.098636, 176443.4081, 1000]
    - [expert_demos, 3958.928479, 173924.9083, 1000]
    - [expert_demos, 4004.273185, 176187.6329, 1000]
    - [expert_demos, 4013.913655, 176511.0052, 1000]
    - [expert_demos, 3977.661248, 175644.7828, 1000]
    - [expert_demos, 3971.186612, 174458.5493, 1000]
    - [expert_demos, 4068.836581, 178540.944, 1000]
    - [expert_demos, 3834.946914, 171299.6609, 1000]
    - [expert_demos, 4012.361911, 176604.2527, 1000]
    - [expert_demos, 4048.568583, 177790.3869, 1000]
    - [expert_demos, 4122.52126, 180446.1518, 1000]
    - [expert_demos, 3828.455333, 166706.2299, 1000]
    - [expert_demos, 3964.665819, 173949.938, 1000]
    - [expert_demos, 3965.111547, 174395.56, 1000]
    - [expert_demos, 3997.008845, 175737.4442, 1000]
    - [expert_demos, 4071.290628, 178594.9255, 1000]
    - [expert_demos, 4008.222116, 175901.5163, 1000]
    - [expert_demos, 4041.689763, 176657.8963, 1000]
    - [expert_demos, 3959.447837, 174959.7588, 1000]
    - [expert_demos, 3720.210078, 166444.4001, 1000]
    - [expert_demos, 4018.686021, 176781.1408, 1000]
    - [expert_demos, 4036.523945, 177250.514, 1000]
    - [expert_demos, 3960.837918, 174501.3205, 1000]
    - [expert_demos, 3983.282702, 175417.0797, 1000]
    - [expert_demos, 3901.460992, 173060.8364, 1000]
    - [expert_demos, 3924.257903, 172987.4367, 1000]
    - [expert_demos, 3985.217196, 175473.0608, 1000]
    - [expert_demos, 4002.025639, 175916.0944, 1000]
    - [expert_demos, 4026.655094, 177161.1391, 1000]
    - [expert_demos, 3961.686537, 174174.8, 1000]
    - [non_expert_demos, 637.7768632, 33880.71562, 1000]
    - [non_expert_demos, 1060.184176, 47660.06295, 1000]
    - [non_expert_demos, 1426.068846, 70886.62948, 1000]
    - [non_expert_demos, 874.5320589, 47109.12032, 1000]
    - [non_expert_demos, 706.3708035, 36556.64282, 1000]
    - [non_expert_demos, 944.2946878, 53946.22982, 1000]
    - [non_expert_demos, 767.8852687, 48519.13333, 1000]
    - [non_expert_demos, 754.2299345, 43872.32263, 1000]
    - [non_expert_demos, 695.3990971, 39422.12225, 1000]
    - [non_expert_demos, 1048.271995, 60975.99325, 1000]
    - [non_expert_demos, 791.9658636, 41326.44629, 1000]
    - [non_expert_demos, 1125.981199, 59136.97488, 1000]
    - [non_expert_demos, 921.024478, 51078.03851, 1000]
    - [non_expert_demos, 88.64664851, 41289.14499, 1000]
    - [non_expert_demos, 629.640747, 30304.08047, 1000]
    - [non_expert_demos, 1214.335485, 71605.98422, 1000]
    - [non_expert_demos, 916.0769181, 75446.86851, 1000]
    - [non_expert_demos, 1353.088535, 82448.95717, 1000]
    - [non_expert_demos, 701.1241979, 41463.65231, 1000]
    - [non_expert_demos, 559.0304141, 65472.53805, 1000]
    - [non_expert_demos, 583.2503592, 37670.50814, 1000]
    - [non_expert_demos, 502.1813656, 46343.3013, 1000]
    - [non_expert_demos, 1014.326157, 48417.22599, 1000]
    - [non_expert_demos, 1150.82898, 55761.19509, 1000]
    - [non_expert_demos, 911.0215211, 76018.78925, 1000]
    - [non_expert_demos, 908.1525391, 57791.18533, 1000]
    - [non_expert_demos, 565.3309964, 31612.11473, 1000]
    - [non_expert_demos, 793.051871, 44337.88892, 1000]
    - [non_expert_demos, 803.6180516, 39545.17713, 1000]
    - [non_expert_demos, 842.0524987, 43255.44051, 1000]
    - [non_expert_demos, 1070.653039, 52932.05025, 1000]
    - [non_expert_demos, 976.4475132, 50961.14821, 1000]
    - [non_expert_demos, 937.022553, 52914.93084, 1000]
    - [non_expert_demos, 867.5024764, 51531.33461, 1000]
    - [non_expert_demos, 735.3838048, 41201.05181, 1000]
    - [non_expert_demos, 1004.253359, 54346.91084, 1000]
    - [non_expert_demos, 1106.532552, 54789.08946, 1000]
    - [non_expert_demos, 530.5193767, 48387.41929, 1000]
    - [non_expert_demos, 940.4194778, 62450.47798, 1000]
    - [non_expert_demos, 607.9962089, 62399.65048, 1000]
    - [non_expert_demos, 1129.796698, 52050.61473, 1000]
    - [non_expert_demos, 1126.581694, 65054.17334, 1000]
    - [non_expert_demos, 1032.778957, 50414.60457, 1000]
    - [non_expert_demos, 944.6373431, 57366.32881, 1000]
    - [non_expert_demos, 1258.248055, 57965.43216, 1000]
    - [non_expert_demos, 500.116603, 32746.12296, 1000]
    - [non_expert_demos, 859.5357006, 72631.12801, 1000]
    - [non_expert_demos, 1118.664563, 51577.96293, 1000]
    - [non_expert_demos, 1087.439585, 64087.93059, 1000]
    - [non_expert_demos, 825.7445709, 45794.52628, 1000]
    - [learner_rollouts, 330.3080441, 19094.35156, 169]
    - [learner_rollouts, 1505.767309, 78014.47102, 624]
    - [learner_rollouts, 1188.068701, 60239.51641, 461]
    - [learner_rollouts, 1596.30237, 82839.07217, 652]
    - [learner_rollouts, 369.8120074, 20920.4179, 177]
    - [learner_rollouts, 338.254076, 19693.72857, 172]
    - [learner_rollouts, 408.8338064, 23555.89751, 217]
    - [learner_rollouts, 2007.945651, 105781.6475, 878]
    - [learner_rollouts, 853.8631223, 47268.4387, 431]
    - [learner_rollouts, 311.0969456, 18625.13234, 167]
    - [learner_rollouts, 635.8589402, 35065.96218, 295]
    - [learner_rollouts, 1152.448153, 64490.66896, 604]
    - [learner_rollouts, 1761.571979, 106110.3346, 1000]
    - [learner_rollouts, 802.140233, 44724.63348, 399]
    - [learner_rollouts, 1640.914897, 84692.26977, 671]
    - [learner_rollouts, 2029.64781, 101751.2487, 796]
    - [learner_rollouts, 1637.366148, 90016.34085, 767]
    - [learner_rollouts, 2339.35834, 121728.2651, 1000]
    - [learner_rollouts, 2311.855744, 123327.4066, 1000]
    - [learner_rollouts, 2322.250978, 119444.8773, 937]
    - [learner_rollouts, 497.3890801, 26483.44145, 227]
    - [learner_rollouts, 902.4563967, 45629.01071, 348]
    - [learner_rollouts, 1813.459387, 98074.77611, 833]
    - [learner_rollouts, 1648.773432, 86571.94113, 723]
    - [learner_rollouts, 2184.69429, 117109.9744, 1000]
    - [learner_rollouts, 532.6079996, 27852.72982, 231]
    - [learner_rollouts, 2519.015004, 124749.9708, 977]
    - [learner_rollouts, 289.4998129, 17032.47099, 163]
    - [learner_rollouts, 355.7330393, 19586.04141, 175]
    - [learner_rollouts, 1492.627035, 80069.88471, 660]
    - [learner_rollouts, 444.8413898, 26860.52402, 259]
    - [learner_rollouts, 634.371543, 39905.80763, 397]
    - [learner_rollouts, 665.0486883, 41571.81852, 428]
    - [learner_rollouts, 408.123704, 22660.81112, 202]
    - [learner_rollouts, 2466.091958, 126818.8986, 1000]
    - [learner_rollouts, 2518.287675, 129005.6814, 1000]
    - [learner_rollouts, 1813.879181, 108065.2144, 1000]
    - [learner_rollouts, 1016.392805, 68512.99226, 693]
    - [learner_rollouts, 1952.649122, 96690.04748, 721]
    - [learner_rollouts, 1530.457852, 82864.75483, 708]
    - [learner_rollouts, 311.3583595, 17706.71563, 166]
    - [learner_rollouts, 739.7574236, 39197.41531, 316]
    - [learner_rollouts, 2373.802606, 124155.5936, 1000]
    - [learner_rollouts, 1004.079411, 54785.62913, 454]
    - [learner_rollouts, 2488.050009, 126910.6837, 1000]
    - [learner_rollouts, 2078.372481, 114491.9023, 1000]
    - [learner_rollouts, 365.0392589, 19069.44022, 153]
    - [learner_rollouts, 944.3416341, 70952.94059, 757]
    - [learner_rollouts, 2575.087415, 131000.5673, 1000]
    - [learner_rollouts, 1637.251154, 89036.33523, 790]
wasserstein:
  w1: 0.7543288928
  w2: 0.8131151059
  states_per_set: 1000
  expert_states_available: 140000
  learner_states_available: 20592
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 8.184042936

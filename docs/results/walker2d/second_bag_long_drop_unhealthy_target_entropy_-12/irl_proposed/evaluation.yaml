# treward evaluate --reward runs/w2_second_bag_long_drop_unhealthy_target_entropy_-12/reward.yaml --policy runs/w2_second_bag_long_drop_unhealthy_target_entropy_-12/policy.bin --bag bags/walker2d_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 200.3*rootz + 250.4*rootx_vel + 6.16*foot_left_joint_vel + 454.7*rootz*rootx_vel + 16.86*rootz*foot_left_joint_vel + 42.82*rootx_vel*foot_left_joint_vel + 94.58*rootz*rootx_vel*foot_left_joint_vel + 672.7*rootx_vel^2 + 175.9*rootx_vel^2*foot_left_joint_vel + 7.196*foot_joint - 1.679*thigh_joint_vel - 1.092*foot_joint_vel - 9.476*foot_joint*thigh_joint_vel - 25.58*foot_joint*foot_joint_vel + 6.639*thigh_joint_vel*foot_joint_vel + 105.6*foot_joint*thigh_joint_vel*foot_joint_vel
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
  policy_file: runs/w2_second_bag_long_drop_unhealthy_target_entropy_-12/policy.bin
  pooled:
    episodes: 30
    return_mean: 2561.296847
    return_std: 1095.372336
    mean_x_velocity: 1.763626887
    mean_length: 853.0333333
  std_of_seed_means: 366.0651335
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2249.568972
        return_std: 1314.660038
        mean_x_velocity: 1.574737065
        mean_length: 758.1
        returns: [225.7423955, 2765.999301, 3086.025067, 242.4751686, 2978.794269, 3214.176263, 3274.795944, 291.6484701, 3273.700081, 3142.332763]
        x_velocities: [0.3243654503, 1.769661429, 2.089674592, 0.08187382384, 1.982376288, 2.217677799, 2.278219041, 0.5806613155, 2.277002361, 2.145858549]
        lengths: [171, 1000, 1000, 225, 1000, 1000, 1000, 185, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3075.106063
        return_std: 287.517288
        mean_x_velocity: 2.078621504
        mean_length: 1000
        returns: [2630.688217, 3013.809721, 2842.967583, 3189.463407, 3459.523579, 2829.33224, 2857.912295, 3487.52833, 3433.276403, 3006.558852]
        x_velocities: [1.634374362, 2.017299575, 1.846600883, 2.192979938, 2.462918206, 1.832948649, 1.861115663, 2.491109162, 2.436984906, 2.009883695]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2359.215507
        return_std: 1177.503041
        mean_x_velocity: 1.637522091
        mean_length: 801
        returns: [3164.331807, 3257.594182, 176.6745859, 304.6746197, 3063.453018, 1427.759953, 2825.060291, 3035.027471, 2972.446679, 3365.132467]
        x_velocities: [2.167566851, 2.260988081, -0.0253853785, 0.1362885982, 2.067026525, 1.557446347, 1.828303143, 2.038325927, 1.975853859, 2.368806958]
        lengths: [1000, 1000, 182, 269, 1000, 559, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/walker2d_expert.bin
  pooled:
    episodes: 30
    return_mean: 4014.237629
    return_std: 36.99072947
    mean_x_velocity: 3.01713869
    mean_length: 1000
  std_of_seed_means: 2.327986581
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 4015.879279
        return_std: 42.12125595
        mean_x_velocity: 3.018781949
        mean_length: 1000
        returns: [3954.16802, 4098.516952, 4017.603551, 3990.573755, 4045.392391, 4040.92479, 3976.709723, 4007.164682, 3972.974374, 4054.764548]
        x_velocities: [2.957076965, 3.101510452, 3.0204929, 2.993473695, 3.04833921, 3.043851599, 2.979565839, 3.010015123, 2.975802517, 3.057691191]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 4015.888245
        return_std: 40.77869778
        mean_x_velocity: 3.018789515
        mean_length: 1000
        returns: [4037.880432, 3960.962581, 4039.958877, 3965.412493, 3968.140936, 4005.220149, 4093.957545, 4026.491895, 4052.537815, 4008.319725]
        x_velocities: [3.040823129, 2.963859319, 3.042886207, 2.968307545, 2.970990955, 3.008119851, 3.09690061, 3.029393426, 3.055401442, 3.011212663]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 4010.945363
        return_std: 25.52608942
        mean_x_velocity: 3.013844605
        mean_length: 1000
        returns: [3995.727452, 3974.533212, 3975.949948, 4006.950285, 4036.679596, 4031.375511, 4039.878654, 4044.40265, 4018.114369, 3985.841949]
        x_velocities: [2.998604324, 2.977473305, 2.978807998, 3.009837415, 3.039599336, 3.034285021, 3.042843004, 3.047331757, 3.020987905, 2.988675984]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 140
  return_mean: 3966.982341
  return_std: 84.73846954
expert_reference: expert_demos
expert_return: 3966.982341
return_ratio: 0.6456537053
learned_return_gap: 66590.68543
correlation:
  pearson: 0.992247764
  pearson_without_learner: 0.9946974867
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 239997.6544, 1000]
    - [expert_policy_rollouts, 4048.83688, 241409.1293, 1000]
    - [expert_policy_rollouts, 4053.739877, 242201.686, 1000]
    - [expert_policy_rollouts, 3987.177222, 237784.4873, 1000]
    - [expert_policy_rollouts, 4065.961421, 242953.3128, 1000]
    - [expert_policy_rollouts, 4028.249693, 240495.4226, 1000]
    - [expert_policy_rollouts, 3982.894051, 237972.1807, 1000]
    - [expert_policy_rollouts, 4002.251265, 238758.3066, 1000]
    - [expert_policy_rollouts, 4014.063106, 239307.9816, 1000]
    - [expert_policy_rollouts, 4052.409166, 241438.2051, 1000]
    - [expert_policy_rollouts, 3962.09528, 236405.1871, 1000]
    - [expert_policy_rollouts, 4063.423989, 241821.138, 1000]
    - [expert_policy_rollouts, 4010.436724, 239804.1076, 1000]
    - [expert_policy_rollouts, 3930.593707, 235663.0895, 1000]
    - [expert_policy_rollouts, 4070.143932, 242148.145, 1000]
    - [expert_policy_rollouts, 4016.739864, 239632.5129, 1000]
    - [expert_policy_rollouts, 3961.943453, 236363.3784, 1000]
    - [expert_policy_rollouts, 4006.988812, 239419.6205, 1000]
    - [expert_policy_rollouts, 4045.281598, 241481.13, 1000]
    - [expert_policy_rollouts, 4100.162949, 244415.1638, 1000]
    - [expert_policy_rollouts, 3956.858125, 236648.2188, 1000]
    - [expert_policy_rollouts, 4035.380463, 239860.2124, 1000]
    - [expert_policy_rollouts, 4046.900368, 241252.8287, 1000]
    - [expert_policy_rollouts, 4051.313586, 241893.5257, 1000]
    - [expert_policy_rollouts, 4014.125316, 239118.2925, 1000]
    - [expert_policy_rollouts, 4092.590881, 243579.0913, 1000]
    - [expert_policy_rollouts, 4025.654182, 240220.074, 1000]
    - [expert_policy_rollouts, 4041.784137, 240516.7876, 1000]
    - [expert_policy_rollouts, 4029.548184, 239764.3225, 1000]
    - [expert_policy_rollouts, 4052.981994, 240757.2914, 1000]
    - [expert_policy_rollouts, 4033.013824, 240092.9521, 1000]
    - [expert_policy_rollouts, 4046.21099, 241084.5824, 1000]
    - [expert_policy_rollouts, 4001.231432, 238899.4089, 1000]
    - [expert_policy_rollouts, 4016.972984, 239335.3227, 1000]
    - [expert_policy_rollouts, 4044.068936, 241074.8568, 1000]
    - [expert_policy_rollouts, 3979.044438, 237254.4137, 1000]
    - [expert_policy_rollouts, 4005.635159, 238887.9328, 1000]
    - [expert_policy_rollouts, 4065.203026, 242891.6983, 1000]
    - [expert_policy_rollouts, 3986.72055, 237648.267, 1000]
    - [expert_policy_rollouts, 4004.530761, 238863.3974, 1000]
    - [expert_policy_rollouts, 3989.665755, 237861.5413, 1000]
    - [expert_policy_rollouts, 4016.834086, 238880.2491, 1000]
    - [expert_policy_rollouts, 4002.071921, 238516.4907, 1000]
    - [expert_policy_rollouts, 4096.994205, 244657.2599, 1000]
    - [expert_policy_rollouts, 4064.99352, 242365.8333, 1000]
    - [expert_policy_rollouts, 4049.110631, 241378.7603, 1000]
    - [expert_policy_rollouts, 4070.198575, 242326.5726, 1000]
    - [expert_policy_rollouts, 3987.933218, 238105.2388, 1000]
    - [expert_policy_rollouts, 3994.965658, 238450.0684, 1000]
    - [expert_policy_rollouts, 4056.674163, 241543.1138, 1000]
    - [non_expert_demos, 637.7768632, 44611.69387, 1000]
    - [non_expert_demos, 1060.184176, 63667.92828, 1000]
    - [non_expert_demos, 1426.068846, 94916.17333, 1000]
    - [non_expert_demos, 874.5320589, 62393.3169, 1000]
    - [non_expert_demos, 706.3708035, 48417.21102, 1000]
    - [non_expert_demos, 944.2946878, 71260.50302, 1000]
    - [non_expert_demos, 767.8852687, 64336.44933, 1000]
    - [non_expert_demos, 754.2299345, 57994.61193, 1000]
    - [non_expert_demos, 695.3990971, 51980.05052, 1000]
    - [non_expert_demos, 1048.271995, 79972.8668, 1000]
    - [non_expert_demos, 791.9658636, 54764.31734, 1000]
    - [non_expert_demos, 1125.981199, 79062.71811, 1000]
    - [non_expert_demos, 921.024478, 67332.5932, 1000]
    - [non_expert_demos, 88.64664851, 53132.01372, 1000]
    - [non_expert_demos, 629.640747, 40116.52213, 1000]
    - [non_expert_demos, 1214.335485, 94076.80112, 1000]
    - [non_expert_demos, 916.0769181, 97211.89344, 1000]
    - [non_expert_demos, 1353.088535, 108126.4496, 1000]
    - [non_expert_demos, 701.1241979, 54791.52915, 1000]
    - [non_expert_demos, 559.0304141, 85941.96529, 1000]
    - [non_expert_demos, 583.2503592, 49309.35138, 1000]
    - [non_expert_demos, 502.1813656, 59897.26929, 1000]
    - [non_expert_demos, 1014.326157, 64708.61106, 1000]
    - [non_expert_demos, 1150.82898, 74479.14598, 1000]
    - [non_expert_demos, 911.0215211, 97903.20722, 1000]
    - [non_expert_demos, 908.1525391, 76448.51837, 1000]
    - [non_expert_demos, 565.3309964, 41887.91821, 1000]
    - [non_expert_demos, 793.051871, 58934.93647, 1000]
    - [non_expert_demos, 803.6180516, 52351.00776, 1000]
    - [non_expert_demos, 842.0524987, 57230.58833, 1000]
    - [non_expert_demos, 1070.653039, 70178.3493, 1000]
    - [non_expert_demos, 976.4475132, 67836.39478, 1000]
    - [non_expert_demos, 937.022553, 69549.09191, 1000]
    - [non_expert_demos, 867.5024764, 68455.83025, 1000]
    - [non_expert_demos, 735.3838048, 54656.3688, 1000]
    - [non_expert_demos, 1004.253359, 72104.64194, 1000]
    - [non_expert_demos, 1106.532552, 73143.67325, 1000]
    - [non_expert_demos, 530.5193767, 63350.4268, 1000]
    - [non_expert_demos, 940.4194778, 81637.57129, 1000]
    - [non_expert_demos, 607.9962089, 80319.78679, 1000]
    - [non_expert_demos, 1129.796698, 69398.89932, 1000]
    - [non_expert_demos, 1126.581694, 86894.2722, 1000]
    - [non_expert_demos, 1032.778957, 67364.83567, 1000]
    - [non_expert_demos, 944.6373431, 76148.73092, 1000]
    - [non_expert_demos, 1258.248055, 77500.2241, 1000]
    - [non_expert_demos, 500.116603, 42678.17449, 1000]
    - [non_expert_demos, 859.5357006, 93485.39516, 1000]
    - [non_expert_demos, 1118.664563, 69089.53973, 1000]
    - [non_expert_demos, 1087.439585, 85307.2911, 1000]
    - [non_expert_demos, 825.7445709, 60575.47277, 1000]
    - [learner_rollouts, 3126.285511, 202692.8396, 1000]
    - [learner_rollouts, 3432.815121, 219957.0605, 1000]
    - [learner_rollouts, 2901.962104, 193198.1091, 1000]
    - [learner_rollouts, 1924.958956, 122990.804, 649]
    - [learner_rollouts, 3605.621337, 224852.4263, 1000]
    - [learner_rollouts, 137.9392537, 12637.32041, 100]
    - [learner_rollouts, 3024.940201, 197449.3605, 1000]
    - [learner_rollouts, 2991.589886, 200096.9765, 1000]
    - [learner_rollouts, 2812.356203, 191616.4122, 1000]
    - [learner_rollouts, 155.6778572, 15567.11505, 129]
    - [learner_rollouts, 2893.33684, 188783.7196, 1000]
    - [learner_rollouts, 2906.604406, 194053.4792, 1000]
    - [learner_rollouts, 3266.318531, 210156.8444, 1000]
    - [learner_rollouts, 2963.800745, 194685.0397, 1000]
    - [learner_rollouts, 3032.773893, 201972.5, 1000]
    - [learner_rollouts, 2958.802671, 195732.4694, 1000]
    - [learner_rollouts, 3024.506476, 199907.0784, 1000]
    - [learner_rollouts, 3530.034202, 222617.9612, 1000]
    - [learner_rollouts, 3408.75918, 215237.6008, 1000]
    - [learner_rollouts, 1717.496356, 121972.6175, 1000]
    - [learner_rollouts, 3404.271352, 216908.8204, 1000]
    - [learner_rollouts, 1057.811565, 78265.25293, 514]
    - [learner_rollouts, 3332.610471, 215336.3808, 1000]
    - [learner_rollouts, 3056.233029, 199010.1439, 1000]
    - [learner_rollouts, 2858.577715, 191634.2389, 1000]
    - [learner_rollouts, 3378.321035, 217535.1193, 1000]
    - [learner_rollouts, 3363.967638, 214865.5034, 1000]
    - [learner_rollouts, 189.4407318, 20731.29703, 180]
    - [learner_rollouts, 3006.440878, 199595.0803, 1000]
    - [learner_rollouts, 2783.075952, 188512.1882, 1000]
    - [learner_rollouts, 2723.793725, 187221.264, 1000]
    - [learner_rollouts, 3058.912153, 200496.8954, 1000]
    - [learner_rollouts, 2617.942075, 178007.3107, 1000]
    - [learner_rollouts, 2790.2252, 187033.2456, 1000]
    - [learner_rollouts, 3204.386198, 208776.401, 1000]
    - [learner_rollouts, 183.7050488, 15807.70047, 128]
    - [learner_rollouts, 3080.096006, 202833.7558, 1000]
    - [learner_rollouts, 3405.501009, 217777.5775, 1000]
    - [learner_rollouts, 3166.073336, 205108.232, 1000]
    - [learner_rollouts, 3227.029992, 207072.3057, 1000]
    - [learner_rollouts, 2610.58675, 183615.1845, 1000]
    - [learner_rollouts, 3444.194361, 220530.6745, 1000]
    - [learner_rollouts, 1471.168808, 97794.15871, 534]
    - [learner_rollouts, 3371.729534, 217386.4594, 1000]
    - [learner_rollouts, 143.9565008, 11394.99919, 91]
    - [learner_rollouts, 2442.350023, 172781.2811, 1000]
    - [learner_rollouts, 171.7009319, 13862.9921, 116]
    - [learner_rollouts, 3121.608451, 205364.1106, 1000]
    - [learner_rollouts, 3474.006735, 220531.1484, 1000]
    - [learner_rollouts, 2618.229686, 184891.5707, 1000]
wasserstein:
  w1: 0.6810777486
  w2: 0.7548009187
  states_per_set: 1000
  expert_states_available: 140000
  learner_states_available: 25591
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 15.27182154

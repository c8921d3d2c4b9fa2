# treward evaluate --reward runs/w2_second_bag_long_drop_unhealthy_target_entropy_-12/reward.yaml --policy runs/w2_second_bag_long_drop_unhealthy_target_entropy_-12/policy.bin --bag bags/walker2d_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 200.3*rootz + 250.4*rootx_vel + 6.16*foot_left_joint_vel + 454.7*rootz*rootx_vel + 16.86*rootz*foot_left_joint_vel + 42.82*rootx_vel*foot_left_joint_vel + 94.58*rootz*rootx_vel*foot_left_joint_vel + 672.7*rootx_vel^2 + 175.9*rootx_vel^2*foot_left_joint_vel + 7.196*foot_joint - 1.679*thigh_joint_vel - 1.092*foot_joint_vel - 9.476*foot_joint*thigh_joint_vel - 25.58*foot_joint*foot_joint_vel + 6.639*thigh_joint_vel*foot_joint_vel + 105.6*foot_joint*thigh_joint_vel*foot_joint_vel
reward_parameters: 16
config:
  protocol: paper
  episodes: 5
  seeds: 1
  seed_base: 3000000
  correlation_trajectories: 150
  wasserstein_states: 1000
  wasserstein_seed: 0
  max_episode_steps: 1000
  terminate_when_unhealthy: false
  actions: stochastic
learner:
  policy_file: runs/w2_second_bag_long_drop_unhealthy_target_entropy_-12/policy.bin
  pooled:
    episodes: 5
    return_mean: 2780.51566
    return_std: 262.4118678
    mean_x_velocity: 1.864778638
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 2780.51566
        return_std: 262.4118678
        mean_x_velocity: 1.864778638
        mean_length: 1000
        returns: [2987.241108, 2327.013308, 2987.969182, 2638.792687, 2961.562016]
        x_velocities: [1.990622364, 1.576259563, 1.991428014, 1.800350011, 1.96523324]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/walker2d_expert.bin
  pooled:
    episodes: 5
    return_mean: 3922.563306
    return_std: 128.7411629
    mean_x_velocity: 2.934419496
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 3922.563306
        return_std: 128.7411629
        mean_x_velocity: 2.934419496
        mean_length: 1000
        returns: [3967.516169, 3977.583326, 3974.111679, 4025.25, 3668.355358]
        x_velocities: [2.970523203, 2.980584019, 2.977105562, 3.02824487, 2.715639827]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 140
  return_mean: 3966.982341
  return_std: 84.73846954
expert_reference: expert_demos
expert_return: 3966.982341
return_ratio: 0.7009145543
learned_return_gap: 49588.53693
correlation:
  pearson: 0.9928813774
  pearson_without_learner: 0.9945414339
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 236472.3657, 1000]
    - [expert_policy_rollouts, 4050.522506, 240826.1425, 1000]
    - [expert_policy_rollouts, 4010.569142, 239081.7129, 1000]
    - [expert_policy_rollouts, 4047.351904, 240710.6179, 1000]
    - [expert_policy_rollouts, 328.8863782, 44967.25541, 1000]
    - [expert_policy_rollouts, 3809.318722, 231133.3069, 1000]
    - [expert_policy_rollouts, 3953.900277, 236510.2795, 1000]
    - [expert_policy_rollouts, 4059.816216, 241921.8932, 1000]
    - [expert_policy_rollouts, 3920.216514, 233999.9894, 1000]
    - [expert_policy_rollouts, -2.757472406, 30742.56516, 1000]
    - [expert_policy_rollouts, 4013.680264, 239809.2045, 1000]
    - [expert_policy_rollouts, 3974.038183, 236506.8233, 1000]
    - [expert_policy_rollouts, 4011.498884, 239464.4718, 1000]
    - [expert_policy_rollouts, 3944.35213, 235173.9885, 1000]
    - [expert_policy_rollouts, 3895.089067, 229827.0431, 1000]
    - [expert_policy_rollouts, 3852.025176, 229657.1654, 1000]
    - [expert_policy_rollouts, 3985.930231, 237774.2076, 1000]
    - [expert_policy_rollouts, 3933.24386, 233421.6015, 1000]
    - [expert_policy_rollouts, 3948.465411, 235709.2714, 1000]
    - [expert_policy_rollouts, 122.7382898, 26992.76719, 1000]
    - [expert_policy_rollouts, 3961.050537, 236342.8433, 1000]
    - [expert_policy_rollouts, 3967.605994, 236624.7183, 1000]
    - [expert_policy_rollouts, 4025.30083, 239428.6597, 1000]
    - [expert_policy_rollouts, 4038.710449, 239812.8141, 1000]
    - [expert_policy_rollouts, 3841.864613, 231011.3503, 1000]
    - [expert_policy_rollouts, 3983.674712, 237560.1638, 1000]
    - [expert_policy_rollouts, 3308.229192, 200428.7815, 1000]
    - [expert_policy_rollouts, 219.944023, 33308.23005, 1000]
    - [expert_policy_rollouts, 3982.719011, 237540.1117, 1000]
    - [expert_policy_rollouts, 3763.879409, 227317.4186, 1000]
    - [expert_policy_rollouts, 3990.146662, 237248.2156, 1000]
    - [expert_policy_rollouts, 90.78321268, 26925.15409, 1000]
    - [expert_policy_rollouts, 3975.686563, 236576.5256, 1000]
    - [expert_policy_rollouts, 3939.644988, 235171.1285, 1000]
    - [expert_policy_rollouts, 4021.606339, 239336.8981, 1000]
    - [expert_policy_rollouts, 3863.536949, 232632.0614, 1000]
    - [expert_policy_rollouts, 3887.758608, 233083.1482, 1000]
    - [expert_policy_rollouts, 4052.26412, 240508.8202, 1000]
    - [expert_policy_rollouts, 3946.702148, 235844.0657, 1000]
    - [expert_policy_rollouts, 4035.719208, 240861.7898, 1000]
    - [expert_policy_rollouts, 4089.728085, 242826.0384, 1000]
    - [expert_policy_rollouts, 4035.218804, 240321.2184, 1000]
    - [expert_policy_rollouts, 4031.727799, 240193.1853, 1000]
    - [expert_policy_rollouts, 4036.115469, 239821.8894, 1000]
    - [expert_policy_rollouts, 3646.560069, 219590.1768, 1000]
    - [expert_policy_rollouts, 3977.885922, 237260.9795, 1000]
    - [expert_policy_rollouts, 4031.24677, 239631.5716, 1000]
    - [expert_policy_rollouts, 3952.984449, 236214.8773, 1000]
    - [expert_policy_rollouts, 4007.579286, 238813.1722, 1000]
    - [expert_policy_rollouts, 3952.079269, 235519.6863, 1000]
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
    - [learner_rollouts, 2783.11241, 187160.7808, 1000]
    - [learner_rollouts, 2377.195117, 171981.1376, 1000]
    - [learner_rollouts, 3209.719791, 209817.5368, 1000]
    - [learner_rollouts, 2722.425738, 187147.3269, 1000]
    - [learner_rollouts, 3330.22857, 213605.9265, 1000]
    - [learner_rollouts, 3473.052672, 215585.1635, 1000]
    - [learner_rollouts, 2618.315339, 182629.2619, 1000]
    - [learner_rollouts, 3171.648898, 202395.8189, 1000]
    - [learner_rollouts, 3047.494764, 202745.0838, 1000]
    - [learner_rollouts, 3283.711518, 211006.2034, 1000]
    - [learner_rollouts, 2998.684591, 198332.7126, 1000]
    - [learner_rollouts, 3601.388274, 226701.1367, 1000]
    - [learner_rollouts, 1927.190557, 134896.4395, 1000]
    - [learner_rollouts, 2996.128128, 197508.706, 1000]
    - [learner_rollouts, 3321.415418, 211798.172, 1000]
    - [learner_rollouts, 1712.547589, 114481.3893, 1000]
    - [learner_rollouts, 3003.867559, 201792.7345, 1000]
    - [learner_rollouts, 3461.266052, 218987.1842, 1000]
    - [learner_rollouts, 3367.069847, 215822.5633, 1000]
    - [learner_rollouts, 3505.228846, 222449.1948, 1000]
    - [learner_rollouts, 385.1733349, 34293.65829, 1000]
    - [learner_rollouts, 2932.013495, 191576.4068, 1000]
    - [learner_rollouts, 2825.125543, 189861.9297, 1000]
    - [learner_rollouts, 3286.55909, 210673.3619, 1000]
    - [learner_rollouts, 1710.464018, 112216.1216, 1000]
    - [learner_rollouts, 2424.959253, 164451.302, 1000]
    - [learner_rollouts, 3285.705896, 215217.3178, 1000]
    - [learner_rollouts, 2875.551507, 190889.3099, 1000]
    - [learner_rollouts, 296.2074942, 38478.3264, 1000]
    - [learner_rollouts, 3249.688317, 211210.6052, 1000]
    - [learner_rollouts, 3285.983224, 211183.5396, 1000]
    - [learner_rollouts, 3130.073301, 202508.1164, 1000]
    - [learner_rollouts, 3209.859448, 207404.041, 1000]
    - [learner_rollouts, 3346.222029, 213257.4379, 1000]
    - [learner_rollouts, 3271.599491, 212000.1794, 1000]
    - [learner_rollouts, 2981.621323, 191055.6982, 1000]
    - [learner_rollouts, 3513.014151, 221990.901, 1000]
    - [learner_rollouts, 3023.635527, 199322.1022, 1000]
    - [learner_rollouts, 2977.970112, 193516.1231, 1000]
    - [learner_rollouts, 3235.741887, 208480.1718, 1000]
    - [learner_rollouts, 2971.743068, 198384.2072, 1000]
    - [learner_rollouts, 431.8882995, 44261.03385, 1000]
    - [learner_rollouts, 3304.003446, 211549.1346, 1000]
    - [learner_rollouts, 3256.434326, 208279.8328, 1000]
    - [learner_rollouts, 3416.747578, 217133.1741, 1000]
    - [learner_rollouts, 3420.030341, 216210.6646, 1000]
    - [learner_rollouts, 398.383941, 43903.47079, 1000]
    - [learner_rollouts, 2506.885661, 165145.2869, 1000]
    - [learner_rollouts, 801.5494691, 67829.37879, 1000]
    - [learner_rollouts, 2442.876166, 173087.5555, 1000]
wasserstein:
  w1: 0.7346229356
  w2: 0.8155341851
  states_per_set: 1000
  expert_states_available: 140000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 10.93148829

# treward evaluate --reward runs/walker2d_bag2_s0/reward.yaml --policy runs/walker2d_bag2_s0/policy.bin --bag walker2d_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 4.04*foot_joint + 169.5*rootx_vel + 0.08008*leg_joint_vel + 10.9*foot_joint*rootx_vel - 38.99*foot_joint*leg_joint_vel + 22.01*rootx_vel*leg_joint_vel - 233.9*foot_joint*rootx_vel*leg_joint_vel - 2.563*rooty_vel - 49.7*foot_joint*rooty_vel + 5.925*rootx_vel*rooty_vel - 281.4*foot_joint*rootx_vel*rooty_vel - 20.13*foot_left_joint - 151*foot_left_joint*rootx_vel + 474.2*rootx_vel^2 - 516.9*foot_left_joint*rootx_vel^2 + 958.5*rootx_vel^3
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
  policy_file: runs/walker2d_bag2_s0/policy.bin
  pooled:
    episodes: 5
    return_mean: 381.7885626
    return_std: 157.7691127
    mean_x_velocity: 0.2432738525
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 381.7885626
        return_std: 157.7691127
        mean_x_velocity: 0.2432738525
        mean_length: 1000
        returns: [268.9133734, 365.9893138, 298.4342088, 285.2702605, 690.3356564]
        x_velocities: [0.1729588823, 0.2182248232, 0.2104569428, 0.1273347558, 0.4873938586]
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
  episodes: 150
  return_mean: 3757.97561
  return_std: 845.6412371
expert_reference: expert_demos
expert_return: 3757.97561
return_ratio: 0.1015942098
correlation:
  pearson: 0.9667686782
  pearson_without_learner: 0.9904282035
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 94323.17399, 1000]
    - [expert_policy_rollouts, 4050.522506, 97120.09116, 1000]
    - [expert_policy_rollouts, 4010.569142, 96077.23597, 1000]
    - [expert_policy_rollouts, 4047.351904, 97308.09565, 1000]
    - [expert_policy_rollouts, 328.8863782, 1527.413548, 1000]
    - [expert_policy_rollouts, 3809.318722, 88883.60959, 1000]
    - [expert_policy_rollouts, 3953.900277, 92012.30274, 1000]
    - [expert_policy_rollouts, 4059.816216, 97756.38715, 1000]
    - [expert_policy_rollouts, 3920.216514, 91552.37836, 1000]
    - [expert_policy_rollouts, -2.757472406, -969.2751919, 1000]
    - [expert_policy_rollouts, 4013.680264, 96342.99298, 1000]
    - [expert_policy_rollouts, 3974.038183, 95022.11551, 1000]
    - [expert_policy_rollouts, 4011.498884, 95651.82124, 1000]
    - [expert_policy_rollouts, 3944.35213, 93533.49632, 1000]
    - [expert_policy_rollouts, 3895.089067, 89029.56621, 1000]
    - [expert_policy_rollouts, 3852.025176, 90675.07157, 1000]
    - [expert_policy_rollouts, 3985.930231, 95130.81048, 1000]
    - [expert_policy_rollouts, 3933.24386, 91323.14352, 1000]
    - [expert_policy_rollouts, 3948.465411, 91924.91974, 1000]
    - [expert_policy_rollouts, 122.7382898, 5165.219047, 1000]
    - [expert_policy_rollouts, 3961.050537, 94399.3665, 1000]
    - [expert_policy_rollouts, 3967.605994, 95197.75529, 1000]
    - [expert_policy_rollouts, 4025.30083, 96100.22774, 1000]
    - [expert_policy_rollouts, 4038.710449, 97999.33538, 1000]
    - [expert_policy_rollouts, 3841.864613, 90090.07105, 1000]
    - [expert_policy_rollouts, 3983.674712, 95005.66891, 1000]
    - [expert_policy_rollouts, 3308.229192, 71399.9372, 1000]
    - [expert_policy_rollouts, 219.944023, 7145.757642, 1000]
    - [expert_policy_rollouts, 3982.719011, 95443.87961, 1000]
    - [expert_policy_rollouts, 3763.879409, 86796.37173, 1000]
    - [expert_policy_rollouts, 3990.146662, 94909.26312, 1000]
    - [expert_policy_rollouts, 90.78321268, 5896.955581, 1000]
    - [expert_policy_rollouts, 3975.686563, 93950.59939, 1000]
    - [expert_policy_rollouts, 3939.644988, 93182.55698, 1000]
    - [expert_policy_rollouts, 4021.606339, 96836.12036, 1000]
    - [expert_policy_rollouts, 3863.536949, 88868.13269, 1000]
    - [expert_policy_rollouts, 3887.758608, 91135.25983, 1000]
    - [expert_policy_rollouts, 4052.26412, 97561.34195, 1000]
    - [expert_policy_rollouts, 3946.702148, 94381.10439, 1000]
    - [expert_policy_rollouts, 4035.719208, 98011.18361, 1000]
    - [expert_policy_rollouts, 4089.728085, 99025.47423, 1000]
    - [expert_policy_rollouts, 4035.218804, 96442.35288, 1000]
    - [expert_policy_rollouts, 4031.727799, 96037.64542, 1000]
    - [expert_policy_rollouts, 4036.115469, 96927.60074, 1000]
    - [expert_policy_rollouts, 3646.560069, 76698.05336, 1000]
    - [expert_policy_rollouts, 3977.885922, 95330.14594, 1000]
    - [expert_policy_rollouts, 4031.24677, 97599.58825, 1000]
    - [expert_policy_rollouts, 3952.984449, 93738.9164, 1000]
    - [expert_policy_rollouts, 4007.579286, 97094.61496, 1000]
    - [expert_policy_rollouts, 3952.079269, 93562.52728, 1000]
    - [non_expert_demos, 637.7768632, 3840.766535, 1000]
    - [non_expert_demos, 1060.184176, 13195.89858, 1000]
    - [non_expert_demos, 1426.068846, 33141.798, 1000]
    - [non_expert_demos, 874.5320589, 8235.953805, 1000]
    - [non_expert_demos, 706.3708035, 7211.526554, 1000]
    - [non_expert_demos, 944.2946878, 9437.870855, 1000]
    - [non_expert_demos, 767.8852687, 8966.351571, 1000]
    - [non_expert_demos, 754.2299345, 4812.468477, 1000]
    - [non_expert_demos, 695.3990971, 5523.863215, 1000]
    - [non_expert_demos, 1048.271995, 5144.977374, 1000]
    - [non_expert_demos, 791.9658636, 6501.108432, 1000]
    - [non_expert_demos, 1125.981199, 21844.58675, 1000]
    - [non_expert_demos, 921.024478, 7030.743057, 1000]
    - [non_expert_demos, 88.64664851, -6365.473269, 1000]
    - [non_expert_demos, 629.640747, 6618.1253, 1000]
    - [non_expert_demos, 1214.335485, 6696.305993, 1000]
    - [non_expert_demos, 916.0769181, -5861.814475, 1000]
    - [non_expert_demos, 1353.088535, 8144.531302, 1000]
    - [non_expert_demos, 701.1241979, 7784.752696, 1000]
    - [non_expert_demos, 559.0304141, 19833.61716, 1000]
    - [non_expert_demos, 583.2503592, 3964.773209, 1000]
    - [non_expert_demos, 502.1813656, -1059.367424, 1000]
    - [non_expert_demos, 1014.326157, 14661.05767, 1000]
    - [non_expert_demos, 1150.82898, 13537.58576, 1000]
    - [non_expert_demos, 911.0215211, -6076.749329, 1000]
    - [non_expert_demos, 908.1525391, 22463.8284, 1000]
    - [non_expert_demos, 565.3309964, 4053.177197, 1000]
    - [non_expert_demos, 793.051871, 8270.149324, 1000]
    - [non_expert_demos, 803.6180516, 7364.237028, 1000]
    - [non_expert_demos, 842.0524987, 6857.445718, 1000]
    - [non_expert_demos, 1070.653039, 11651.33685, 1000]
    - [non_expert_demos, 976.4475132, 11225.61258, 1000]
    - [non_expert_demos, 937.022553, 5731.995359, 1000]
    - [non_expert_demos, 867.5024764, 14564.71177, 1000]
    - [non_expert_demos, 735.3838048, 9205.125851, 1000]
    - [non_expert_demos, 1004.253359, 10789.14403, 1000]
    - [non_expert_demos, 1106.532552, 18850.25135, 1000]
    - [non_expert_demos, 530.5193767, 8270.704273, 1000]
    - [non_expert_demos, 940.4194778, 4321.809283, 1000]
    - [non_expert_demos, 607.9962089, -5476.952326, 1000]
    - [non_expert_demos, 1129.796698, 12718.92011, 1000]
    - [non_expert_demos, 1126.581694, 21031.51767, 1000]
    - [non_expert_demos, 1032.778957, 13277.77174, 1000]
    - [non_expert_demos, 944.6373431, 17353.61261, 1000]
    - [non_expert_demos, 1258.248055, 16775.16015, 1000]
    - [non_expert_demos, 500.116603, 872.8777287, 1000]
    - [non_expert_demos, 859.5357006, -6040.713598, 1000]
    - [non_expert_demos, 1118.664563, 12842.71421, 1000]
    - [non_expert_demos, 1087.439585, 19289.0252, 1000]
    - [non_expert_demos, 825.7445709, 14253.31548, 1000]
    - [learner_rollouts, 157.4698188, 14802.32856, 1000]
    - [learner_rollouts, 330.8701436, 18889.92349, 1000]
    - [learner_rollouts, 502.8318458, 25398.93233, 1000]
    - [learner_rollouts, 216.4480464, 15239.64483, 1000]
    - [learner_rollouts, 242.9587865, 16778.26976, 1000]
    - [learner_rollouts, 373.2155435, 19760.61148, 1000]
    - [learner_rollouts, 558.4161985, 21236.43565, 1000]
    - [learner_rollouts, 634.2464841, 27057.17354, 1000]
    - [learner_rollouts, 529.8304544, 19524.08028, 1000]
    - [learner_rollouts, 169.893026, 13995.91858, 1000]
    - [learner_rollouts, 520.0597601, 23531.2748, 1000]
    - [learner_rollouts, 219.1023974, 11973.31842, 1000]
    - [learner_rollouts, 132.6373235, 15349.71777, 1000]
    - [learner_rollouts, 481.4469235, 24379.42066, 1000]
    - [learner_rollouts, 518.4099105, 20381.99096, 1000]
    - [learner_rollouts, 648.1154799, 24646.33437, 1000]
    - [learner_rollouts, 155.0094486, 17097.46937, 1000]
    - [learner_rollouts, 246.8446579, 16988.36378, 1000]
    - [learner_rollouts, 150.3464963, 9168.614629, 1000]
    - [learner_rollouts, 135.1701561, 11938.30161, 1000]
    - [learner_rollouts, 192.0345502, 11177.02366, 1000]
    - [learner_rollouts, 323.5390361, 17369.23312, 1000]
    - [learner_rollouts, 297.1756848, 13321.81045, 1000]
    - [learner_rollouts, 98.68151775, 15194.83897, 1000]
    - [learner_rollouts, 124.4973909, 9996.609082, 1000]
    - [learner_rollouts, 141.0609706, 13207.5568, 1000]
    - [learner_rollouts, 131.0864299, 14365.69661, 1000]
    - [learner_rollouts, 65.49160248, 5331.77843, 1000]
    - [learner_rollouts, 138.059188, 13249.12245, 1000]
    - [learner_rollouts, 414.188056, 19860.52546, 1000]
    - [learner_rollouts, 284.6313178, 13424.71777, 1000]
    - [learner_rollouts, 109.5495697, 16309.16718, 1000]
    - [learner_rollouts, 322.7167711, 19288.71662, 1000]
    - [learner_rollouts, 330.31653, 19114.20287, 1000]
    - [learner_rollouts, 476.0984855, 20019.51846, 1000]
    - [learner_rollouts, 110.8874741, 9025.589017, 1000]
    - [learner_rollouts, 289.089226, 18260.77829, 1000]
    - [learner_rollouts, 131.9250517, 14414.51765, 1000]
    - [learner_rollouts, 185.3491247, 15494.99325, 1000]
    - [learner_rollouts, 46.48886913, 12518.75737, 1000]
    - [learner_rollouts, 289.7763065, 13989.93482, 1000]
    - [learner_rollouts, 308.6501325, 18993.25018, 1000]
    - [learner_rollouts, 209.9715933, 13387.11763, 1000]
    - [learner_rollouts, -78.01383946, 4925.977161, 1000]
    - [learner_rollouts, 105.8507765, 13950.82889, 1000]
    - [learner_rollouts, 139.0353071, 12941.08399, 1000]
    - [learner_rollouts, 575.2366962, 19908.06073, 1000]
    - [learner_rollouts, 552.3401024, 18054.53121, 1000]
    - [learner_rollouts, 279.5788165, 16615.7146, 1000]
    - [learner_rollouts, 112.8615499, 14794.53998, 1000]
wasserstein:
  w1: 0.9190692018
  w2: 0.9394769212
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 19.67260627

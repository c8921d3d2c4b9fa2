# treward evaluate --reward runs/w2_second_bag_induction_trajectory_seed1/reward.yaml --policy runs/w2_second_bag_induction_trajectory_seed1/policy.bin --bag bags/walker2d_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 4.457*foot_joint + 172.9*rootx_vel + 0.4664*leg_joint_vel + 14.8*foot_joint*rootx_vel - 32.99*foot_joint*leg_joint_vel + 19.68*rootx_vel*leg_joint_vel - 238.3*foot_joint*rootx_vel*leg_joint_vel - 2.008*rooty_vel - 42.84*foot_joint*rooty_vel - 0.02383*rootx_vel*rooty_vel - 278.8*foot_joint*rootx_vel*rooty_vel - 20.34*foot_left_joint - 146.1*foot_left_joint*rootx_vel + 468.6*rootx_vel^2 - 521.3*foot_left_joint*rootx_vel^2 + 969.9*rootx_vel^3 + 184.9*foot_left_joint^2 + 176.4*foot_joint^2 - 104*rootz*thigh_left_joint + 21.11*thigh_joint_vel^2 + 23.49*thigh_left_joint_vel^2 + 19.83*foot_left_joint_vel^2 - 7.781*foot_left_joint*foot_left_joint_vel - 91.66*thigh_left_joint*rooty_vel*thigh_joint_vel
reward_parameters: 24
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
  policy_file: runs/w2_second_bag_induction_trajectory_seed1/policy.bin
  pooled:
    episodes: 5
    return_mean: 277.1036414
    return_std: 194.959822
    mean_x_velocity: -0.01464559347
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 277.1036414
        return_std: 194.959822
        mean_x_velocity: -0.01464559347
        mean_length: 1000
        returns: [459.6055853, 219.4254397, 125.0242011, 35.86551217, 545.5974686]
        x_velocities: [0.1762473626, 0.1163478401, -0.1267303751, -0.07032815848, -0.1687646365]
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
return_ratio: 0.07373747733
correlation:
  pearson: 0.9753514662
  pearson_without_learner: 0.9831597662
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 145103.4628, 1000]
    - [expert_policy_rollouts, 4050.522506, 148420.3964, 1000]
    - [expert_policy_rollouts, 4010.569142, 146838.0983, 1000]
    - [expert_policy_rollouts, 4047.351904, 147918.5033, 1000]
    - [expert_policy_rollouts, 328.8863782, 57192.05482, 1000]
    - [expert_policy_rollouts, 3809.318722, 138277.3426, 1000]
    - [expert_policy_rollouts, 3953.900277, 142085.6729, 1000]
    - [expert_policy_rollouts, 4059.816216, 148093.675, 1000]
    - [expert_policy_rollouts, 3920.216514, 142502.4756, 1000]
    - [expert_policy_rollouts, -2.757472406, 55140.45486, 1000]
    - [expert_policy_rollouts, 4013.680264, 147111.6919, 1000]
    - [expert_policy_rollouts, 3974.038183, 146182.3932, 1000]
    - [expert_policy_rollouts, 4011.498884, 146363.4451, 1000]
    - [expert_policy_rollouts, 3944.35213, 144802.1354, 1000]
    - [expert_policy_rollouts, 3895.089067, 141354.8932, 1000]
    - [expert_policy_rollouts, 3852.025176, 143961.6924, 1000]
    - [expert_policy_rollouts, 3985.930231, 146415.2548, 1000]
    - [expert_policy_rollouts, 3933.24386, 143400.7928, 1000]
    - [expert_policy_rollouts, 3948.465411, 141484.7017, 1000]
    - [expert_policy_rollouts, 122.7382898, 54436.16945, 1000]
    - [expert_policy_rollouts, 3961.050537, 145677.6622, 1000]
    - [expert_policy_rollouts, 3967.605994, 146861.7553, 1000]
    - [expert_policy_rollouts, 4025.30083, 147115.8034, 1000]
    - [expert_policy_rollouts, 4038.710449, 150321.293, 1000]
    - [expert_policy_rollouts, 3841.864613, 140566.1013, 1000]
    - [expert_policy_rollouts, 3983.674712, 145646.6597, 1000]
    - [expert_policy_rollouts, 3308.229192, 122206.6859, 1000]
    - [expert_policy_rollouts, 219.944023, 56574.73543, 1000]
    - [expert_policy_rollouts, 3982.719011, 146577.549, 1000]
    - [expert_policy_rollouts, 3763.879409, 138584.8853, 1000]
    - [expert_policy_rollouts, 3990.146662, 146521.4036, 1000]
    - [expert_policy_rollouts, 90.78321268, 54006.00924, 1000]
    - [expert_policy_rollouts, 3975.686563, 144277.4831, 1000]
    - [expert_policy_rollouts, 3939.644988, 144526.2924, 1000]
    - [expert_policy_rollouts, 4021.606339, 147516.563, 1000]
    - [expert_policy_rollouts, 3863.536949, 140167.9725, 1000]
    - [expert_policy_rollouts, 3887.758608, 142394.4777, 1000]
    - [expert_policy_rollouts, 4052.26412, 149024.1906, 1000]
    - [expert_policy_rollouts, 3946.702148, 146175.2777, 1000]
    - [expert_policy_rollouts, 4035.719208, 149293.7096, 1000]
    - [expert_policy_rollouts, 4089.728085, 150965.3973, 1000]
    - [expert_policy_rollouts, 4035.218804, 146745.3702, 1000]
    - [expert_policy_rollouts, 4031.727799, 147312.9975, 1000]
    - [expert_policy_rollouts, 4036.115469, 148119.2602, 1000]
    - [expert_policy_rollouts, 3646.560069, 127542.2572, 1000]
    - [expert_policy_rollouts, 3977.885922, 146628.3939, 1000]
    - [expert_policy_rollouts, 4031.24677, 149321.8158, 1000]
    - [expert_policy_rollouts, 3952.984449, 144507.7607, 1000]
    - [expert_policy_rollouts, 4007.579286, 148985.6057, 1000]
    - [expert_policy_rollouts, 3952.079269, 143932.5919, 1000]
    - [non_expert_demos, 637.7768632, 54798.87789, 1000]
    - [non_expert_demos, 1060.184176, 68983.63682, 1000]
    - [non_expert_demos, 1426.068846, 98133.51074, 1000]
    - [non_expert_demos, 874.5320589, 60914.45158, 1000]
    - [non_expert_demos, 706.3708035, 62141.39357, 1000]
    - [non_expert_demos, 944.2946878, 65039.92345, 1000]
    - [non_expert_demos, 767.8852687, 69402.6162, 1000]
    - [non_expert_demos, 754.2299345, 58089.96238, 1000]
    - [non_expert_demos, 695.3990971, 57042.0879, 1000]
    - [non_expert_demos, 1048.271995, 56148.6263, 1000]
    - [non_expert_demos, 791.9658636, 61885.24415, 1000]
    - [non_expert_demos, 1125.981199, 78930.40825, 1000]
    - [non_expert_demos, 921.024478, 60093.982, 1000]
    - [non_expert_demos, 88.64664851, 32063.86282, 1000]
    - [non_expert_demos, 629.640747, 61770.15617, 1000]
    - [non_expert_demos, 1214.335485, 54919.98525, 1000]
    - [non_expert_demos, 916.0769181, 45224.66337, 1000]
    - [non_expert_demos, 1353.088535, 57102.4714, 1000]
    - [non_expert_demos, 701.1241979, 64393.97341, 1000]
    - [non_expert_demos, 559.0304141, 81670.7813, 1000]
    - [non_expert_demos, 583.2503592, 55036.6074, 1000]
    - [non_expert_demos, 502.1813656, 50132.87408, 1000]
    - [non_expert_demos, 1014.326157, 71783.197, 1000]
    - [non_expert_demos, 1150.82898, 69437.88153, 1000]
    - [non_expert_demos, 911.0215211, 38825.83669, 1000]
    - [non_expert_demos, 908.1525391, 80441.85081, 1000]
    - [non_expert_demos, 565.3309964, 58390.81503, 1000]
    - [non_expert_demos, 793.051871, 61948.29687, 1000]
    - [non_expert_demos, 803.6180516, 61233.26262, 1000]
    - [non_expert_demos, 842.0524987, 61067.55364, 1000]
    - [non_expert_demos, 1070.653039, 66808.49675, 1000]
    - [non_expert_demos, 976.4475132, 68766.11213, 1000]
    - [non_expert_demos, 937.022553, 59264.87863, 1000]
    - [non_expert_demos, 867.5024764, 69645.67573, 1000]
    - [non_expert_demos, 735.3838048, 65720.11051, 1000]
    - [non_expert_demos, 1004.253359, 66623.96051, 1000]
    - [non_expert_demos, 1106.532552, 81354.54401, 1000]
    - [non_expert_demos, 530.5193767, 61453.27835, 1000]
    - [non_expert_demos, 940.4194778, 57642.07848, 1000]
    - [non_expert_demos, 607.9962089, 39071.03712, 1000]
    - [non_expert_demos, 1129.796698, 67457.50191, 1000]
    - [non_expert_demos, 1126.581694, 80893.1168, 1000]
    - [non_expert_demos, 1032.778957, 70341.32232, 1000]
    - [non_expert_demos, 944.6373431, 81347.1623, 1000]
    - [non_expert_demos, 1258.248055, 72300.53651, 1000]
    - [non_expert_demos, 500.116603, 54453.44007, 1000]
    - [non_expert_demos, 859.5357006, 48383.53984, 1000]
    - [non_expert_demos, 1118.664563, 71895.34499, 1000]
    - [non_expert_demos, 1087.439585, 76859.8239, 1000]
    - [non_expert_demos, 825.7445709, 71070.3474, 1000]
    - [learner_rollouts, -103.5221295, 52953.58277, 1000]
    - [learner_rollouts, 265.8405994, 56972.78299, 1000]
    - [learner_rollouts, -343.5319739, 52776.6356, 1000]
    - [learner_rollouts, 956.791702, 75281.8912, 1000]
    - [learner_rollouts, -24.6314042, 51780.62503, 1000]
    - [learner_rollouts, 276.3840508, 47861.96394, 1000]
    - [learner_rollouts, 174.1557288, 62129.11846, 1000]
    - [learner_rollouts, 688.0978301, 65493.32533, 1000]
    - [learner_rollouts, 77.91988415, 67690.89179, 1000]
    - [learner_rollouts, 1.454075183, 59265.91734, 1000]
    - [learner_rollouts, 815.3248859, 66970.73378, 1000]
    - [learner_rollouts, 116.483899, 58738.41357, 1000]
    - [learner_rollouts, -299.5248498, 57035.07344, 1000]
    - [learner_rollouts, 298.9314763, 52415.3584, 1000]
    - [learner_rollouts, 81.31241071, 62934.11897, 1000]
    - [learner_rollouts, 26.53327554, 51464.2858, 1000]
    - [learner_rollouts, -242.6705748, 58604.51115, 1000]
    - [learner_rollouts, 259.9277487, 70863.6535, 1000]
    - [learner_rollouts, 12.99550292, 51400.4305, 1000]
    - [learner_rollouts, -46.88615167, 65606.9035, 1000]
    - [learner_rollouts, 513.1180163, 67019.23431, 1000]
    - [learner_rollouts, 160.2888867, 60394.68438, 1000]
    - [learner_rollouts, 207.208065, 55624.10843, 1000]
    - [learner_rollouts, 1161.102892, 80589.52583, 1000]
    - [learner_rollouts, 34.71372299, 51332.61982, 1000]
    - [learner_rollouts, 375.4178376, 58959.51145, 1000]
    - [learner_rollouts, -174.5638949, 57199.66587, 1000]
    - [learner_rollouts, -106.2394846, 61437.74482, 1000]
    - [learner_rollouts, 35.9449442, 64360.05197, 1000]
    - [learner_rollouts, -136.6270804, 62099.06831, 1000]
    - [learner_rollouts, -1.912481325, 55843.56001, 1000]
    - [learner_rollouts, 357.6283048, 58315.20351, 1000]
    - [learner_rollouts, 64.78531574, 56527.82021, 1000]
    - [learner_rollouts, 605.6367522, 72215.13649, 1000]
    - [learner_rollouts, 179.5806684, 57425.0277, 1000]
    - [learner_rollouts, -65.7678023, 49053.6624, 1000]
    - [learner_rollouts, 601.7132008, 65383.61108, 1000]
    - [learner_rollouts, -200.135106, 54475.06279, 1000]
    - [learner_rollouts, 96.89880846, 61436.18932, 1000]
    - [learner_rollouts, 617.2339516, 72871.57806, 1000]
    - [learner_rollouts, 941.5621385, 79656.90547, 1000]
    - [learner_rollouts, 452.017954, 74935.58677, 1000]
    - [learner_rollouts, -0.643210049, 46645.76303, 1000]
    - [learner_rollouts, 100.9786116, 56155.98664, 1000]
    - [learner_rollouts, 134.3227361, 50014.81357, 1000]
    - [learner_rollouts, 252.94123, 53399.85106, 1000]
    - [learner_rollouts, 154.3322558, 51744.46302, 1000]
    - [learner_rollouts, 292.9826237, 58557.88658, 1000]
    - [learner_rollouts, 319.6984908, 63954.8583, 1000]
    - [learner_rollouts, 272.545221, 51833.44503, 1000]
wasserstein:
  w1: 1.137677762
  w2: 1.18163428
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 11.24910852

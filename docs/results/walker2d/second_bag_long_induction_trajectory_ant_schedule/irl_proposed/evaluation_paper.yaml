# treward evaluate --reward runs/w2_second_bag_long_induction_trajectory_ant_schedule/reward.yaml --policy runs/w2_second_bag_long_induction_trajectory_ant_schedule/policy.bin --bag bags/walker2d_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 3.688*foot_joint + 211.6*rootx_vel + 0.4591*leg_joint_vel + 18.66*foot_joint*rootx_vel - 15.72*foot_joint*leg_joint_vel + 9.57*rootx_vel*leg_joint_vel - 182.9*foot_joint*rootx_vel*leg_joint_vel - 5.458*rooty_vel - 41.86*foot_joint*rooty_vel - 12.62*rootx_vel*rooty_vel - 274*foot_joint*rootx_vel*rooty_vel - 19.36*foot_left_joint - 176.7*foot_left_joint*rootx_vel + 605.4*rootx_vel^2 - 639.2*foot_left_joint*rootx_vel^2 + 1190*rootx_vel^3 + 260.2*foot_left_joint^2 + 207.1*foot_joint^2 + 45.32*thigh_joint_vel^2 - 131.4*rootz*thigh_left_joint + 95.68*leg_joint*rooty_vel*foot_joint_vel + 46.44*foot_left_joint_vel^2 + 33.75*thigh_left_joint_vel^2 - 228.2*thigh_left_joint*rooty_vel*thigh_joint_vel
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
  policy_file: runs/w2_second_bag_long_induction_trajectory_ant_schedule/policy.bin
  pooled:
    episodes: 5
    return_mean: 1899.910717
    return_std: 617.508489
    mean_x_velocity: 1.296042552
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 1899.910717
        return_std: 617.508489
        mean_x_velocity: 1.296042552
        mean_length: 1000
        returns: [2741.793436, 1956.16037, 1935.652345, 2048.325384, 817.622051]
        x_velocities: [1.926422205, 1.423241619, 1.290377453, 1.512533405, 0.3276380744]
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
return_ratio: 0.4789309741
learned_return_gap: 46762.89025
correlation:
  pearson: 0.9707063211
  pearson_without_learner: 0.977044263
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 184014.289, 1000]
    - [expert_policy_rollouts, 4050.522506, 188145.2138, 1000]
    - [expert_policy_rollouts, 4010.569142, 185945.1962, 1000]
    - [expert_policy_rollouts, 4047.351904, 187358.5346, 1000]
    - [expert_policy_rollouts, 328.8863782, 84884.9045, 1000]
    - [expert_policy_rollouts, 3809.318722, 175717.2332, 1000]
    - [expert_policy_rollouts, 3953.900277, 180501.0141, 1000]
    - [expert_policy_rollouts, 4059.816216, 187606.329, 1000]
    - [expert_policy_rollouts, 3920.216514, 180868.8682, 1000]
    - [expert_policy_rollouts, -2.757472406, 79648.66355, 1000]
    - [expert_policy_rollouts, 4013.680264, 186438.7518, 1000]
    - [expert_policy_rollouts, 3974.038183, 185317.6968, 1000]
    - [expert_policy_rollouts, 4011.498884, 185577.7206, 1000]
    - [expert_policy_rollouts, 3944.35213, 183948.0196, 1000]
    - [expert_policy_rollouts, 3895.089067, 180363.6392, 1000]
    - [expert_policy_rollouts, 3852.025176, 183282.6763, 1000]
    - [expert_policy_rollouts, 3985.930231, 185649.9692, 1000]
    - [expert_policy_rollouts, 3933.24386, 182952.8496, 1000]
    - [expert_policy_rollouts, 3948.465411, 179346.9655, 1000]
    - [expert_policy_rollouts, 122.7382898, 73868.98875, 1000]
    - [expert_policy_rollouts, 3961.050537, 184627.7855, 1000]
    - [expert_policy_rollouts, 3967.605994, 186424.7771, 1000]
    - [expert_policy_rollouts, 4025.30083, 186470.4235, 1000]
    - [expert_policy_rollouts, 4038.710449, 190663.2053, 1000]
    - [expert_policy_rollouts, 3841.864613, 178802.0976, 1000]
    - [expert_policy_rollouts, 3983.674712, 184368.2123, 1000]
    - [expert_policy_rollouts, 3308.229192, 157750.1799, 1000]
    - [expert_policy_rollouts, 219.944023, 74934.8516, 1000]
    - [expert_policy_rollouts, 3982.719011, 185695.0635, 1000]
    - [expert_policy_rollouts, 3763.879409, 176877.7612, 1000]
    - [expert_policy_rollouts, 3990.146662, 186046.7061, 1000]
    - [expert_policy_rollouts, 90.78321268, 71207.20138, 1000]
    - [expert_policy_rollouts, 3975.686563, 182927.2025, 1000]
    - [expert_policy_rollouts, 3939.644988, 183675.6915, 1000]
    - [expert_policy_rollouts, 4021.606339, 186814.1099, 1000]
    - [expert_policy_rollouts, 3863.536949, 178330.246, 1000]
    - [expert_policy_rollouts, 3887.758608, 181149.9328, 1000]
    - [expert_policy_rollouts, 4052.26412, 188865.0092, 1000]
    - [expert_policy_rollouts, 3946.702148, 185452.8259, 1000]
    - [expert_policy_rollouts, 4035.719208, 189141.3875, 1000]
    - [expert_policy_rollouts, 4089.728085, 191463.9945, 1000]
    - [expert_policy_rollouts, 4035.218804, 185843.0109, 1000]
    - [expert_policy_rollouts, 4031.727799, 186926.1479, 1000]
    - [expert_policy_rollouts, 4036.115469, 187554.2289, 1000]
    - [expert_policy_rollouts, 3646.560069, 163551.9702, 1000]
    - [expert_policy_rollouts, 3977.885922, 185757.5826, 1000]
    - [expert_policy_rollouts, 4031.24677, 189115.626, 1000]
    - [expert_policy_rollouts, 3952.984449, 183196.9624, 1000]
    - [expert_policy_rollouts, 4007.579286, 188787.2764, 1000]
    - [expert_policy_rollouts, 3952.079269, 182413.9925, 1000]
    - [non_expert_demos, 637.7768632, 79789.19582, 1000]
    - [non_expert_demos, 1060.184176, 99131.14378, 1000]
    - [non_expert_demos, 1426.068846, 137435.4744, 1000]
    - [non_expert_demos, 874.5320589, 87312.02775, 1000]
    - [non_expert_demos, 706.3708035, 90212.54792, 1000]
    - [non_expert_demos, 944.2946878, 93250.60212, 1000]
    - [non_expert_demos, 767.8852687, 100569.9195, 1000]
    - [non_expert_demos, 754.2299345, 84739.0484, 1000]
    - [non_expert_demos, 695.3990971, 82448.71927, 1000]
    - [non_expert_demos, 1048.271995, 79500.52833, 1000]
    - [non_expert_demos, 791.9658636, 90383.69814, 1000]
    - [non_expert_demos, 1125.981199, 111448.8171, 1000]
    - [non_expert_demos, 921.024478, 86521.36048, 1000]
    - [non_expert_demos, 88.64664851, 45785.94436, 1000]
    - [non_expert_demos, 629.640747, 90202.27412, 1000]
    - [non_expert_demos, 1214.335485, 77576.981, 1000]
    - [non_expert_demos, 916.0769181, 66160.63316, 1000]
    - [non_expert_demos, 1353.088535, 80886.70853, 1000]
    - [non_expert_demos, 701.1241979, 91920.20677, 1000]
    - [non_expert_demos, 559.0304141, 115351.5176, 1000]
    - [non_expert_demos, 583.2503592, 80863.86297, 1000]
    - [non_expert_demos, 502.1813656, 74382.2829, 1000]
    - [non_expert_demos, 1014.326157, 103167.3339, 1000]
    - [non_expert_demos, 1150.82898, 99511.75845, 1000]
    - [non_expert_demos, 911.0215211, 55738.206, 1000]
    - [non_expert_demos, 908.1525391, 110812.5276, 1000]
    - [non_expert_demos, 565.3309964, 85707.35593, 1000]
    - [non_expert_demos, 793.051871, 89858.48446, 1000]
    - [non_expert_demos, 803.6180516, 89342.12492, 1000]
    - [non_expert_demos, 842.0524987, 87962.8652, 1000]
    - [non_expert_demos, 1070.653039, 94662.35603, 1000]
    - [non_expert_demos, 976.4475132, 99923.07246, 1000]
    - [non_expert_demos, 937.022553, 86270.25587, 1000]
    - [non_expert_demos, 867.5024764, 99480.43071, 1000]
    - [non_expert_demos, 735.3838048, 94746.9716, 1000]
    - [non_expert_demos, 1004.253359, 95512.0449, 1000]
    - [non_expert_demos, 1106.532552, 117333.1977, 1000]
    - [non_expert_demos, 530.5193767, 87987.93161, 1000]
    - [non_expert_demos, 940.4194778, 82823.03348, 1000]
    - [non_expert_demos, 607.9962089, 56683.49123, 1000]
    - [non_expert_demos, 1129.796698, 96891.95429, 1000]
    - [non_expert_demos, 1126.581694, 115118.6914, 1000]
    - [non_expert_demos, 1032.778957, 101077.228, 1000]
    - [non_expert_demos, 944.6373431, 116285.0233, 1000]
    - [non_expert_demos, 1258.248055, 102815.4788, 1000]
    - [non_expert_demos, 500.116603, 81371.74311, 1000]
    - [non_expert_demos, 859.5357006, 70887.63811, 1000]
    - [non_expert_demos, 1118.664563, 105355.1391, 1000]
    - [non_expert_demos, 1087.439585, 107820.3041, 1000]
    - [non_expert_demos, 825.7445709, 100087.3407, 1000]
    - [learner_rollouts, 1305.375411, 118067.6653, 1000]
    - [learner_rollouts, 3118.862661, 173796.5996, 1000]
    - [learner_rollouts, 2049.514845, 136118.6913, 1000]
    - [learner_rollouts, 1373.61574, 120650.5588, 1000]
    - [learner_rollouts, 2984.316005, 164227.376, 1000]
    - [learner_rollouts, 2066.517734, 131581.5719, 1000]
    - [learner_rollouts, 3170.551689, 167337.0409, 1000]
    - [learner_rollouts, 2991.213969, 172760.2763, 1000]
    - [learner_rollouts, 2588.616702, 140634.4911, 1000]
    - [learner_rollouts, 1347.411853, 115163.9945, 1000]
    - [learner_rollouts, 865.1262376, 103833.7977, 1000]
    - [learner_rollouts, 3273.341648, 175603.4105, 1000]
    - [learner_rollouts, 1633.766162, 133277.3584, 1000]
    - [learner_rollouts, 2843.471899, 165991.0712, 1000]
    - [learner_rollouts, 1338.129186, 116025.0065, 1000]
    - [learner_rollouts, 1277.030867, 113838.8764, 1000]
    - [learner_rollouts, 2016.545678, 135524.0731, 1000]
    - [learner_rollouts, 3079.498729, 158074.2542, 1000]
    - [learner_rollouts, 783.8805157, 102649.5145, 1000]
    - [learner_rollouts, 2528.87735, 153688.2088, 1000]
    - [learner_rollouts, 1899.97964, 137217.9897, 1000]
    - [learner_rollouts, 3923.345905, 187262.0673, 1000]
    - [learner_rollouts, 2352.231719, 145898.9325, 1000]
    - [learner_rollouts, 2221.017749, 145127.1123, 1000]
    - [learner_rollouts, 3514.592838, 172393.748, 1000]
    - [learner_rollouts, 1885.574455, 125282.8567, 1000]
    - [learner_rollouts, 1627.873672, 122137.8343, 1000]
    - [learner_rollouts, 1812.327753, 124761.3971, 1000]
    - [learner_rollouts, 2111.513931, 139508.5654, 1000]
    - [learner_rollouts, 1035.417836, 112105.6731, 1000]
    - [learner_rollouts, 1800.679824, 133427.3031, 1000]
    - [learner_rollouts, 792.1155336, 96535.64989, 1000]
    - [learner_rollouts, 1503.759483, 133126.4312, 1000]
    - [learner_rollouts, 3627.008751, 183161.2298, 1000]
    - [learner_rollouts, 3610.79009, 186736.2304, 1000]
    - [learner_rollouts, 2332.547071, 145151.1994, 1000]
    - [learner_rollouts, 1281.77431, 120208.9136, 1000]
    - [learner_rollouts, 1599.366688, 127990.2465, 1000]
    - [learner_rollouts, 839.4377713, 104536.1302, 1000]
    - [learner_rollouts, 1448.304945, 119383.7885, 1000]
    - [learner_rollouts, 960.5676791, 112443.2605, 1000]
    - [learner_rollouts, 3027.541973, 165711.347, 1000]
    - [learner_rollouts, 1770.856242, 124706.3778, 1000]
    - [learner_rollouts, 4082.666779, 205171.763, 1000]
    - [learner_rollouts, 2613.42648, 146287.4768, 1000]
    - [learner_rollouts, 1814.677626, 129937.0954, 1000]
    - [learner_rollouts, 1488.376151, 121411.8367, 1000]
    - [learner_rollouts, 2424.476779, 148792.6916, 1000]
    - [learner_rollouts, 3403.792511, 168800.4482, 1000]
    - [learner_rollouts, 2115.228611, 139108.0711, 1000]
wasserstein:
  w1: 0.9396477641
  w2: 0.9803579528
  states_per_set: 1000
  expert_states_available: 140000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 17.64022531

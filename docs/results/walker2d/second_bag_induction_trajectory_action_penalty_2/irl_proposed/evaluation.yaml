# treward evaluate --reward runs/w2_second_bag_induction_trajectory_action_penalty_2/reward.yaml --policy runs/w2_second_bag_induction_trajectory_action_penalty_2/policy.bin --bag bags/walker2d_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 3.403*foot_joint + 166.6*rootx_vel + 0.5002*leg_joint_vel + 12.5*foot_joint*rootx_vel - 30.97*foot_joint*leg_joint_vel + 20.69*rootx_vel*leg_joint_vel - 222.6*foot_joint*rootx_vel*leg_joint_vel - 2.208*rooty_vel - 44.24*foot_joint*rooty_vel + 4.964*rootx_vel*rooty_vel - 271.8*foot_joint*rootx_vel*rooty_vel - 19.46*foot_left_joint - 145.2*foot_left_joint*rootx_vel + 466.2*rootx_vel^2 - 505.2*foot_left_joint*rootx_vel^2 + 947.4*rootx_vel^3 + 183.8*foot_left_joint^2 + 171*foot_joint^2 + 23.01*thigh_joint_vel^2 - 92.66*rootz*thigh_left_joint + 23.87*thigh_left_joint_vel^2 + 21.84*foot_left_joint_vel^2 + 1115*rootz^2*rooty - 931.1*rooty*foot_joint*foot_joint_vel
reward_parameters: 24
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
  policy_file: runs/w2_second_bag_induction_trajectory_action_penalty_2/policy.bin
  pooled:
    episodes: 30
    return_mean: 784.9578805
    return_std: 724.7577219
    mean_x_velocity: 1.127252175
    mean_length: 332.5333333
  std_of_seed_means: 137.1095358
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 835.9221801
        return_std: 803.3804889
        mean_x_velocity: 1.082369068
        mean_length: 363.4
        returns: [625.0871096, 404.302833, 463.7817625, 1209.19613, 696.3397029, 307.679311, 3093.241418, 280.6093286, 351.327543, 927.6566624]
        x_velocities: [1.284020748, 0.9369346192, 1.11050076, 1.619725075, 0.6762413277, 0.8119782348, 2.095144484, 0.544627357, 0.9648554183, 0.7796626562]
        lengths: [274, 209, 220, 462, 416, 170, 1000, 182, 179, 522]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 921.4958447
        return_std: 864.1414502
        mean_x_velocity: 1.202323491
        mean_length: 362.6
        returns: [290.0879667, 1243.952795, 2967.140073, 570.6256823, 2025.090859, 794.3669955, 273.3112894, 251.5896045, 333.0515235, 465.7416578]
        x_velocities: [0.6695189261, 1.901627055, 1.969035555, 1.275897731, 2.17100713, 1.581012551, 0.4336611306, 0.4912189714, 0.9385203561, 0.591735504]
        lengths: [174, 429, 1000, 251, 639, 308, 191, 169, 172, 293]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 597.4556167
        return_std: 356.7401522
        mean_x_velocity: 1.097063965
        mean_length: 271.6
        returns: [482.7058397, 287.2120361, 916.4817865, 231.8969052, 688.0388363, 303.8266119, 1284.039257, 298.8577212, 1081.159399, 400.3377746]
        x_velocities: [1.039218719, 0.5805980851, 2.057042855, 0.5588833109, 1.541274032, 0.8324912176, 1.988333892, 0.8469546991, 0.8825305848, 0.6433122515]
        lengths: [237, 182, 300, 149, 271, 166, 430, 162, 575, 244]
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
  episodes: 150
  return_mean: 3757.97561
  return_std: 845.6412371
expert_reference: expert_demos
expert_return: 3757.97561
return_ratio: 0.2088778539
learned_return_gap: 107771.6593
correlation:
  pearson: 0.9518041993
  pearson_without_learner: 0.9699285143
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 147027.1841, 1000]
    - [expert_policy_rollouts, 4048.83688, 146792.265, 1000]
    - [expert_policy_rollouts, 4053.739877, 147648.5801, 1000]
    - [expert_policy_rollouts, 3987.177222, 145196.6855, 1000]
    - [expert_policy_rollouts, 4065.961421, 146341.5404, 1000]
    - [expert_policy_rollouts, 4028.249693, 146644.6307, 1000]
    - [expert_policy_rollouts, 3982.894051, 144474.7434, 1000]
    - [expert_policy_rollouts, 4002.251265, 145702.6686, 1000]
    - [expert_policy_rollouts, 4014.063106, 145732.9047, 1000]
    - [expert_policy_rollouts, 4052.409166, 148218.2335, 1000]
    - [expert_policy_rollouts, 3962.09528, 143472.5166, 1000]
    - [expert_policy_rollouts, 4063.423989, 149800.2608, 1000]
    - [expert_policy_rollouts, 4010.436724, 146026.9329, 1000]
    - [expert_policy_rollouts, 3930.593707, 142822.0433, 1000]
    - [expert_policy_rollouts, 4070.143932, 148310.6856, 1000]
    - [expert_policy_rollouts, 4016.739864, 143132.4817, 1000]
    - [expert_policy_rollouts, 3961.943453, 143773.016, 1000]
    - [expert_policy_rollouts, 4006.988812, 145846.2749, 1000]
    - [expert_policy_rollouts, 4045.281598, 148553.85, 1000]
    - [expert_policy_rollouts, 4100.162949, 148944.4435, 1000]
    - [expert_policy_rollouts, 3956.858125, 143363.7697, 1000]
    - [expert_policy_rollouts, 4035.380463, 147716.8668, 1000]
    - [expert_policy_rollouts, 4046.900368, 148222.7004, 1000]
    - [expert_policy_rollouts, 4051.313586, 147010.5836, 1000]
    - [expert_policy_rollouts, 4014.125316, 148358.3925, 1000]
    - [expert_policy_rollouts, 4092.590881, 150168.2301, 1000]
    - [expert_policy_rollouts, 4025.654182, 145897.4125, 1000]
    - [expert_policy_rollouts, 4041.784137, 148206.2274, 1000]
    - [expert_policy_rollouts, 4029.548184, 148575.9143, 1000]
    - [expert_policy_rollouts, 4052.981994, 147528.6731, 1000]
    - [expert_policy_rollouts, 4033.013824, 148787.2615, 1000]
    - [expert_policy_rollouts, 4046.21099, 146695.8893, 1000]
    - [expert_policy_rollouts, 4001.231432, 144259.9313, 1000]
    - [expert_policy_rollouts, 4016.972984, 146609.5135, 1000]
    - [expert_policy_rollouts, 4044.068936, 146899.0498, 1000]
    - [expert_policy_rollouts, 3979.044438, 143338.402, 1000]
    - [expert_policy_rollouts, 4005.635159, 146545.3749, 1000]
    - [expert_policy_rollouts, 4065.203026, 148003.8523, 1000]
    - [expert_policy_rollouts, 3986.72055, 144231.011, 1000]
    - [expert_policy_rollouts, 4004.530761, 146098.1225, 1000]
    - [expert_policy_rollouts, 3989.665755, 143972.6779, 1000]
    - [expert_policy_rollouts, 4016.834086, 147671.0654, 1000]
    - [expert_policy_rollouts, 4002.071921, 145936.1669, 1000]
    - [expert_policy_rollouts, 4096.994205, 149624.5425, 1000]
    - [expert_policy_rollouts, 4064.99352, 147928.0292, 1000]
    - [expert_policy_rollouts, 4049.110631, 147886.2798, 1000]
    - [expert_policy_rollouts, 4070.198575, 149405.4614, 1000]
    - [expert_policy_rollouts, 3987.933218, 143916.925, 1000]
    - [expert_policy_rollouts, 3994.965658, 146043.047, 1000]
    - [expert_policy_rollouts, 4056.674163, 147352.0099, 1000]
    - [non_expert_demos, 637.7768632, 55841.06255, 1000]
    - [non_expert_demos, 1060.184176, 69618.60561, 1000]
    - [non_expert_demos, 1426.068846, 104590.2124, 1000]
    - [non_expert_demos, 874.5320589, 61180.87447, 1000]
    - [non_expert_demos, 706.3708035, 62237.45962, 1000]
    - [non_expert_demos, 944.2946878, 64584.92555, 1000]
    - [non_expert_demos, 767.8852687, 70533.38725, 1000]
    - [non_expert_demos, 754.2299345, 58372.26651, 1000]
    - [non_expert_demos, 695.3990971, 57782.22881, 1000]
    - [non_expert_demos, 1048.271995, 56487.59381, 1000]
    - [non_expert_demos, 791.9658636, 62741.36987, 1000]
    - [non_expert_demos, 1125.981199, 79652.04136, 1000]
    - [non_expert_demos, 921.024478, 60697.46388, 1000]
    - [non_expert_demos, 88.64664851, 28774.78801, 1000]
    - [non_expert_demos, 629.640747, 62556.93215, 1000]
    - [non_expert_demos, 1214.335485, 55447.91651, 1000]
    - [non_expert_demos, 916.0769181, 41086.17532, 1000]
    - [non_expert_demos, 1353.088535, 55776.5145, 1000]
    - [non_expert_demos, 701.1241979, 65657.54204, 1000]
    - [non_expert_demos, 559.0304141, 114737.2865, 1000]
    - [non_expert_demos, 583.2503592, 56045.2671, 1000]
    - [non_expert_demos, 502.1813656, 48824.8614, 1000]
    - [non_expert_demos, 1014.326157, 72470.10197, 1000]
    - [non_expert_demos, 1150.82898, 71140.59526, 1000]
    - [non_expert_demos, 911.0215211, 36580.50876, 1000]
    - [non_expert_demos, 908.1525391, 92925.76866, 1000]
    - [non_expert_demos, 565.3309964, 59071.78093, 1000]
    - [non_expert_demos, 793.051871, 63078.22334, 1000]
    - [non_expert_demos, 803.6180516, 62415.09215, 1000]
    - [non_expert_demos, 842.0524987, 62479.34933, 1000]
    - [non_expert_demos, 1070.653039, 66781.3654, 1000]
    - [non_expert_demos, 976.4475132, 70468.37792, 1000]
    - [non_expert_demos, 937.022553, 58933.31585, 1000]
    - [non_expert_demos, 867.5024764, 70305.35891, 1000]
    - [non_expert_demos, 735.3838048, 66618.38665, 1000]
    - [non_expert_demos, 1004.253359, 71172.48143, 1000]
    - [non_expert_demos, 1106.532552, 86368.87008, 1000]
    - [non_expert_demos, 530.5193767, 74251.13295, 1000]
    - [non_expert_demos, 940.4194778, 56321.62573, 1000]
    - [non_expert_demos, 607.9962089, 36138.99545, 1000]
    - [non_expert_demos, 1129.796698, 68139.42223, 1000]
    - [non_expert_demos, 1126.581694, 83018.83816, 1000]
    - [non_expert_demos, 1032.778957, 71318.93416, 1000]
    - [non_expert_demos, 944.6373431, 89003.25934, 1000]
    - [non_expert_demos, 1258.248055, 74050.33111, 1000]
    - [non_expert_demos, 500.116603, 53366.91348, 1000]
    - [non_expert_demos, 859.5357006, 42806.12845, 1000]
    - [non_expert_demos, 1118.664563, 71861.96275, 1000]
    - [non_expert_demos, 1087.439585, 77682.8939, 1000]
    - [non_expert_demos, 825.7445709, 76826.60742, 1000]
    - [learner_rollouts, 1468.20367, 58015.97918, 693]
    - [learner_rollouts, 404.5956432, 20910.6405, 258]
    - [learner_rollouts, 361.8990691, 18310.51076, 244]
    - [learner_rollouts, 544.2441316, 24542.3289, 238]
    - [learner_rollouts, 339.3864101, 13929.50582, 174]
    - [learner_rollouts, 621.3896704, 25357.53013, 266]
    - [learner_rollouts, 1144.422382, 40851.55491, 376]
    - [learner_rollouts, 384.0301181, 16801.96453, 188]
    - [learner_rollouts, 1608.418967, 55577.04551, 521]
    - [learner_rollouts, 281.8813533, 13332.38621, 160]
    - [learner_rollouts, 474.7105638, 20342.50178, 218]
    - [learner_rollouts, 995.5235201, 39410.96977, 366]
    - [learner_rollouts, 482.8013391, 25057.85418, 319]
    - [learner_rollouts, 1759.997522, 66385.24661, 612]
    - [learner_rollouts, 562.5573776, 23317.488, 250]
    - [learner_rollouts, 3488.03736, 113210.0795, 1000]
    - [learner_rollouts, 322.7247271, 13503.59624, 174]
    - [learner_rollouts, 1263.737146, 48632.87672, 536]
    - [learner_rollouts, 1685.693302, 67365.43491, 581]
    - [learner_rollouts, 337.9985894, 19075.27118, 276]
    - [learner_rollouts, 648.0917239, 24988.9657, 246]
    - [learner_rollouts, 403.8419475, 19411.81899, 243]
    - [learner_rollouts, 335.9282504, 13821.06559, 174]
    - [learner_rollouts, 2277.604381, 88979.75219, 918]
    - [learner_rollouts, 477.3593602, 23753.42491, 264]
    - [learner_rollouts, 352.6384387, 14972.49059, 184]
    - [learner_rollouts, 584.7062027, 24348.68062, 255]
    - [learner_rollouts, 3195.101664, 111615.9897, 1000]
    - [learner_rollouts, 589.1496179, 21267.25205, 245]
    - [learner_rollouts, 528.0598329, 22290.33301, 243]
    - [learner_rollouts, 1241.209542, 42560.81472, 422]
    - [learner_rollouts, 1510.437399, 58329.50681, 593]
    - [learner_rollouts, 2840.469581, 105571.369, 1000]
    - [learner_rollouts, 736.7462807, 30257.90172, 297]
    - [learner_rollouts, 310.3982027, 13022.66442, 166]
    - [learner_rollouts, 734.64441, 26668.04179, 280]
    - [learner_rollouts, 1803.61331, 62741.47392, 568]
    - [learner_rollouts, 716.802249, 29237.55113, 285]
    - [learner_rollouts, 574.3494731, 23145.40318, 252]
    - [learner_rollouts, 448.9037591, 25161.51703, 301]
    - [learner_rollouts, 316.4635095, 13103.67349, 167]
    - [learner_rollouts, 538.6849086, 21636.27446, 228]
    - [learner_rollouts, 1254.490865, 49086.71929, 456]
    - [learner_rollouts, 281.3851051, 13860.10227, 175]
    - [learner_rollouts, 2151.087699, 76610.89157, 678]
    - [learner_rollouts, 204.0585118, 25149.34062, 506]
    - [learner_rollouts, 3476.368776, 115205.4461, 1000]
    - [learner_rollouts, 319.1981461, 13549.39066, 168]
    - [learner_rollouts, 470.4885925, 19967.39678, 217]
    - [learner_rollouts, 1268.031666, 48447.53146, 492]
wasserstein:
  w1: 0.6386226983
  w2: 0.7041902523
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 9976
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 17.76034133

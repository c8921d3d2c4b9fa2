# treward evaluate --reward runs/w2_second_bag_induction_trajectory/reward.yaml --policy runs/w2_second_bag_induction_trajectory/policy.bin --bag bags/walker2d_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 2.9*foot_joint + 164.3*rootx_vel + 0.8667*leg_joint_vel + 13.45*foot_joint*rootx_vel - 29.5*foot_joint*leg_joint_vel + 19.6*rootx_vel*leg_joint_vel - 216.9*foot_joint*rootx_vel*leg_joint_vel - 2.283*rooty_vel - 43.11*foot_joint*rooty_vel + 2.121*rootx_vel*rooty_vel - 264*foot_joint*rootx_vel*rooty_vel - 19.22*foot_left_joint - 142.9*foot_left_joint*rootx_vel + 460.6*rootx_vel^2 - 505.3*foot_left_joint*rootx_vel^2 + 943.4*rootx_vel^3 + 172.1*foot_left_joint^2 + 157.2*foot_joint^2 - 75.24*rootz*thigh_left_joint + 19.73*thigh_joint_vel^2 + 21.16*thigh_left_joint_vel^2 + 20.17*foot_left_joint_vel^2 + 1159*rootz^2*rooty + 9.329*foot_left_joint*thigh_left_joint_vel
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
  policy_file: runs/w2_second_bag_induction_trajectory/policy.bin
  pooled:
    episodes: 5
    return_mean: 1365.828118
    return_std: 180.8316267
    mean_x_velocity: 0.8364179352
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 1365.828118
        return_std: 180.8316267
        mean_x_velocity: 0.8364179352
        mean_length: 1000
        returns: [1179.113639, 1345.220731, 1427.068943, 1200.338608, 1677.39867]
        x_velocities: [0.7503186267, 0.8894743444, 1.02721065, 0.6963085193, 0.8187775356]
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
return_ratio: 0.36344784
correlation:
  pearson: 0.9673104463
  pearson_without_learner: 0.9688740471
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 138759.0562, 1000]
    - [expert_policy_rollouts, 4050.522506, 141643.0595, 1000]
    - [expert_policy_rollouts, 4010.569142, 140542.125, 1000]
    - [expert_policy_rollouts, 4047.351904, 141456.3222, 1000]
    - [expert_policy_rollouts, 328.8863782, 52980.16432, 1000]
    - [expert_policy_rollouts, 3809.318722, 132802.5635, 1000]
    - [expert_policy_rollouts, 3953.900277, 135887.1179, 1000]
    - [expert_policy_rollouts, 4059.816216, 141622.3411, 1000]
    - [expert_policy_rollouts, 3920.216514, 136183.478, 1000]
    - [expert_policy_rollouts, -2.757472406, 51557.01771, 1000]
    - [expert_policy_rollouts, 4013.680264, 140771.0556, 1000]
    - [expert_policy_rollouts, 3974.038183, 139756.4229, 1000]
    - [expert_policy_rollouts, 4011.498884, 139663.1617, 1000]
    - [expert_policy_rollouts, 3944.35213, 138347.9342, 1000]
    - [expert_policy_rollouts, 3895.089067, 134647.0366, 1000]
    - [expert_policy_rollouts, 3852.025176, 137668.8485, 1000]
    - [expert_policy_rollouts, 3985.930231, 140098.2796, 1000]
    - [expert_policy_rollouts, 3933.24386, 136865.6074, 1000]
    - [expert_policy_rollouts, 3948.465411, 135328.2483, 1000]
    - [expert_policy_rollouts, 122.7382898, 49311.77559, 1000]
    - [expert_policy_rollouts, 3961.050537, 139348.3197, 1000]
    - [expert_policy_rollouts, 3967.605994, 140222.987, 1000]
    - [expert_policy_rollouts, 4025.30083, 140801.2725, 1000]
    - [expert_policy_rollouts, 4038.710449, 143611.7112, 1000]
    - [expert_policy_rollouts, 3841.864613, 134636.2674, 1000]
    - [expert_policy_rollouts, 3983.674712, 139385.0188, 1000]
    - [expert_policy_rollouts, 3308.229192, 116217.4177, 1000]
    - [expert_policy_rollouts, 219.944023, 51423.93109, 1000]
    - [expert_policy_rollouts, 3982.719011, 140164.4616, 1000]
    - [expert_policy_rollouts, 3763.879409, 132634.8797, 1000]
    - [expert_policy_rollouts, 3990.146662, 139928.752, 1000]
    - [expert_policy_rollouts, 90.78321268, 49166.74534, 1000]
    - [expert_policy_rollouts, 3975.686563, 137789.7467, 1000]
    - [expert_policy_rollouts, 3939.644988, 137959.6408, 1000]
    - [expert_policy_rollouts, 4021.606339, 141139.1127, 1000]
    - [expert_policy_rollouts, 3863.536949, 134376.9197, 1000]
    - [expert_policy_rollouts, 3887.758608, 136073.9626, 1000]
    - [expert_policy_rollouts, 4052.26412, 142546.937, 1000]
    - [expert_policy_rollouts, 3946.702148, 139728.4854, 1000]
    - [expert_policy_rollouts, 4035.719208, 142767.1608, 1000]
    - [expert_policy_rollouts, 4089.728085, 144218.117, 1000]
    - [expert_policy_rollouts, 4035.218804, 140231.0322, 1000]
    - [expert_policy_rollouts, 4031.727799, 140729.1009, 1000]
    - [expert_policy_rollouts, 4036.115469, 141547.5476, 1000]
    - [expert_policy_rollouts, 3646.560069, 121816.4014, 1000]
    - [expert_policy_rollouts, 3977.885922, 140345.0538, 1000]
    - [expert_policy_rollouts, 4031.24677, 142745.0227, 1000]
    - [expert_policy_rollouts, 3952.984449, 138252.7149, 1000]
    - [expert_policy_rollouts, 4007.579286, 142570.8751, 1000]
    - [expert_policy_rollouts, 3952.079269, 137630.2908, 1000]
    - [non_expert_demos, 637.7768632, 51027.23992, 1000]
    - [non_expert_demos, 1060.184176, 64377.14932, 1000]
    - [non_expert_demos, 1426.068846, 97932.761, 1000]
    - [non_expert_demos, 874.5320589, 55773.04137, 1000]
    - [non_expert_demos, 706.3708035, 56940.956, 1000]
    - [non_expert_demos, 944.2946878, 59060.27673, 1000]
    - [non_expert_demos, 767.8852687, 64075.20258, 1000]
    - [non_expert_demos, 754.2299345, 53480.55046, 1000]
    - [non_expert_demos, 695.3990971, 52863.00713, 1000]
    - [non_expert_demos, 1048.271995, 51969.5107, 1000]
    - [non_expert_demos, 791.9658636, 57077.52917, 1000]
    - [non_expert_demos, 1125.981199, 74183.46704, 1000]
    - [non_expert_demos, 921.024478, 55906.81276, 1000]
    - [non_expert_demos, 88.64664851, 25789.90333, 1000]
    - [non_expert_demos, 629.640747, 57343.05589, 1000]
    - [non_expert_demos, 1214.335485, 50962.72502, 1000]
    - [non_expert_demos, 916.0769181, 36540.98129, 1000]
    - [non_expert_demos, 1353.088535, 51673.56669, 1000]
    - [non_expert_demos, 701.1241979, 60186.1808, 1000]
    - [non_expert_demos, 559.0304141, 108335.1393, 1000]
    - [non_expert_demos, 583.2503592, 51490.08298, 1000]
    - [non_expert_demos, 502.1813656, 43926.72453, 1000]
    - [non_expert_demos, 1014.326157, 66702.43282, 1000]
    - [non_expert_demos, 1150.82898, 65073.6797, 1000]
    - [non_expert_demos, 911.0215211, 32872.64471, 1000]
    - [non_expert_demos, 908.1525391, 87738.75256, 1000]
    - [non_expert_demos, 565.3309964, 53536.5562, 1000]
    - [non_expert_demos, 793.051871, 57916.51705, 1000]
    - [non_expert_demos, 803.6180516, 56985.52729, 1000]
    - [non_expert_demos, 842.0524987, 57288.0025, 1000]
    - [non_expert_demos, 1070.653039, 61864.17398, 1000]
    - [non_expert_demos, 976.4475132, 64635.74175, 1000]
    - [non_expert_demos, 937.022553, 53833.94666, 1000]
    - [non_expert_demos, 867.5024764, 65077.8377, 1000]
    - [non_expert_demos, 735.3838048, 60979.83462, 1000]
    - [non_expert_demos, 1004.253359, 65302.12603, 1000]
    - [non_expert_demos, 1106.532552, 80421.26256, 1000]
    - [non_expert_demos, 530.5193767, 68609.93437, 1000]
    - [non_expert_demos, 940.4194778, 51280.4477, 1000]
    - [non_expert_demos, 607.9962089, 32370.32149, 1000]
    - [non_expert_demos, 1129.796698, 62588.49568, 1000]
    - [non_expert_demos, 1126.581694, 76595.18998, 1000]
    - [non_expert_demos, 1032.778957, 65612.89402, 1000]
    - [non_expert_demos, 944.6373431, 82228.64735, 1000]
    - [non_expert_demos, 1258.248055, 68694.42323, 1000]
    - [non_expert_demos, 500.116603, 48526.37313, 1000]
    - [non_expert_demos, 859.5357006, 37727.63219, 1000]
    - [non_expert_demos, 1118.664563, 65881.96112, 1000]
    - [non_expert_demos, 1087.439585, 71892.58135, 1000]
    - [non_expert_demos, 825.7445709, 70963.68231, 1000]
    - [learner_rollouts, 710.1328613, 50912.89649, 1000]
    - [learner_rollouts, 945.7649334, 58416.35286, 1000]
    - [learner_rollouts, 1853.900693, 76699.98122, 1000]
    - [learner_rollouts, 1667.506149, 70037.20932, 1000]
    - [learner_rollouts, 865.4572847, 51358.76648, 1000]
    - [learner_rollouts, 1267.214224, 55320.92489, 1000]
    - [learner_rollouts, 1132.65449, 73264.41017, 1000]
    - [learner_rollouts, 2507.923994, 95900.92503, 1000]
    - [learner_rollouts, 1248.425595, 62635.34933, 1000]
    - [learner_rollouts, 2135.106346, 78591.68216, 1000]
    - [learner_rollouts, 1046.554865, 61795.08135, 1000]
    - [learner_rollouts, 2301.658681, 94342.32084, 1000]
    - [learner_rollouts, 481.5618936, 45082.96456, 1000]
    - [learner_rollouts, 1057.734885, 59893.66907, 1000]
    - [learner_rollouts, 2209.555165, 86396.73813, 1000]
    - [learner_rollouts, 730.3688539, 55294.31568, 1000]
    - [learner_rollouts, 1700.764218, 72189.61891, 1000]
    - [learner_rollouts, 1340.541741, 65656.28684, 1000]
    - [learner_rollouts, 801.747527, 50357.87808, 1000]
    - [learner_rollouts, 1745.21795, 74132.59077, 1000]
    - [learner_rollouts, 1108.754724, 59741.43247, 1000]
    - [learner_rollouts, 302.2579639, 42284.49633, 1000]
    - [learner_rollouts, 843.4812812, 52067.56937, 1000]
    - [learner_rollouts, 1872.132244, 76856.98182, 1000]
    - [learner_rollouts, 539.6507686, 45980.03418, 1000]
    - [learner_rollouts, 656.1673908, 51501.36562, 1000]
    - [learner_rollouts, 1127.240565, 61916.55646, 1000]
    - [learner_rollouts, 2365.177176, 85800.72173, 1000]
    - [learner_rollouts, 2496.84863, 90002.2026, 1000]
    - [learner_rollouts, 1938.307312, 75748.8114, 1000]
    - [learner_rollouts, 1796.869695, 72084.70597, 1000]
    - [learner_rollouts, 1204.149026, 64489.45663, 1000]
    - [learner_rollouts, 939.6186915, 58415.3016, 1000]
    - [learner_rollouts, 1078.009029, 48514.90049, 1000]
    - [learner_rollouts, 2610.107083, 93572.14815, 1000]
    - [learner_rollouts, 1563.013119, 66761.48203, 1000]
    - [learner_rollouts, 710.9336626, 50093.51252, 1000]
    - [learner_rollouts, 808.5095602, 50074.26838, 1000]
    - [learner_rollouts, 1362.989864, 70941.13189, 1000]
    - [learner_rollouts, 1126.985577, 62263.14828, 1000]
    - [learner_rollouts, 2710.906768, 93056.52871, 1000]
    - [learner_rollouts, 921.5551029, 54095.0952, 1000]
    - [learner_rollouts, 2156.087215, 82349.6447, 1000]
    - [learner_rollouts, 1864.056946, 82025.01902, 1000]
    - [learner_rollouts, 2625.911151, 96126.01033, 1000]
    - [learner_rollouts, 2199.193596, 85994.53946, 1000]
    - [learner_rollouts, 2146.177547, 83358.96533, 1000]
    - [learner_rollouts, 1775.950678, 78788.64241, 1000]
    - [learner_rollouts, 1284.2524, 67563.93811, 1000]
    - [learner_rollouts, 1072.881288, 52000.98415, 1000]
wasserstein:
  w1: 0.9817924077
  w2: 1.044639467
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 11.07891556

# treward evaluate --reward runs/w2_second_bag_induction_trajectory_action_penalty_2/reward.yaml --policy runs/w2_second_bag_induction_trajectory_action_penalty_2/policy.bin --bag bags/walker2d_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 3.403*foot_joint + 166.6*rootx_vel + 0.5002*leg_joint_vel + 12.5*foot_joint*rootx_vel - 30.97*foot_joint*leg_joint_vel + 20.69*rootx_vel*leg_joint_vel - 222.6*foot_joint*rootx_vel*leg_joint_vel - 2.208*rooty_vel - 44.24*foot_joint*rooty_vel + 4.964*rootx_vel*rooty_vel - 271.8*foot_joint*rootx_vel*rooty_vel - 19.46*foot_left_joint - 145.2*foot_left_joint*rootx_vel + 466.2*rootx_vel^2 - 505.2*foot_left_joint*rootx_vel^2 + 947.4*rootx_vel^3 + 183.8*foot_left_joint^2 + 171*foot_joint^2 + 23.01*thigh_joint_vel^2 - 92.66*rootz*thigh_left_joint + 23.87*thigh_left_joint_vel^2 + 21.84*foot_left_joint_vel^2 + 1115*rootz^2*rooty - 931.1*rooty*foot_joint*foot_joint_vel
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
  policy_file: runs/w2_second_bag_induction_trajectory_action_penalty_2/policy.bin
  pooled:
    episodes: 5
    return_mean: 861.7327419
    return_std: 520.7128762
    mean_x_velocity: 0.5348166623
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 861.7327419
        return_std: 520.7128762
        mean_x_velocity: 0.5348166623
        mean_length: 1000
        returns: [437.9555982, 1259.423406, 389.0378422, 532.2742867, 1689.972577]
        x_velocities: [0.2584114868, 0.7962961476, 0.2249824083, 0.3114901652, 1.082903104]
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
return_ratio: 0.2293076995
learned_return_gap: 70776.53792
correlation:
  pearson: 0.9693140094
  pearson_without_learner: 0.9671656925
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 144270.0999, 1000]
    - [expert_policy_rollouts, 4050.522506, 147325.7271, 1000]
    - [expert_policy_rollouts, 4010.569142, 146041.583, 1000]
    - [expert_policy_rollouts, 4047.351904, 147032.0404, 1000]
    - [expert_policy_rollouts, 328.8863782, 57950.65804, 1000]
    - [expert_policy_rollouts, 3809.318722, 138078.8764, 1000]
    - [expert_policy_rollouts, 3953.900277, 141327.5521, 1000]
    - [expert_policy_rollouts, 4059.816216, 147156.8145, 1000]
    - [expert_policy_rollouts, 3920.216514, 141738.8845, 1000]
    - [expert_policy_rollouts, -2.757472406, 56043.13842, 1000]
    - [expert_policy_rollouts, 4013.680264, 146244.3011, 1000]
    - [expert_policy_rollouts, 3974.038183, 145378.2988, 1000]
    - [expert_policy_rollouts, 4011.498884, 145205.7757, 1000]
    - [expert_policy_rollouts, 3944.35213, 143966.7362, 1000]
    - [expert_policy_rollouts, 3895.089067, 140309.9951, 1000]
    - [expert_policy_rollouts, 3852.025176, 143427.966, 1000]
    - [expert_policy_rollouts, 3985.930231, 145686.8017, 1000]
    - [expert_policy_rollouts, 3933.24386, 142530.7085, 1000]
    - [expert_policy_rollouts, 3948.465411, 140679.5015, 1000]
    - [expert_policy_rollouts, 122.7382898, 53104.91416, 1000]
    - [expert_policy_rollouts, 3961.050537, 144916.5436, 1000]
    - [expert_policy_rollouts, 3967.605994, 145892.2513, 1000]
    - [expert_policy_rollouts, 4025.30083, 146344.7551, 1000]
    - [expert_policy_rollouts, 4038.710449, 149436.5418, 1000]
    - [expert_policy_rollouts, 3841.864613, 140074.135, 1000]
    - [expert_policy_rollouts, 3983.674712, 144868.8156, 1000]
    - [expert_policy_rollouts, 3308.229192, 121164.735, 1000]
    - [expert_policy_rollouts, 219.944023, 55319.06519, 1000]
    - [expert_policy_rollouts, 3982.719011, 145803.7054, 1000]
    - [expert_policy_rollouts, 3763.879409, 138108.6656, 1000]
    - [expert_policy_rollouts, 3990.146662, 145579.5066, 1000]
    - [expert_policy_rollouts, 90.78321268, 52886.74633, 1000]
    - [expert_policy_rollouts, 3975.686563, 143280.8374, 1000]
    - [expert_policy_rollouts, 3939.644988, 143530.7441, 1000]
    - [expert_policy_rollouts, 4021.606339, 146725.7586, 1000]
    - [expert_policy_rollouts, 3863.536949, 139793.0291, 1000]
    - [expert_policy_rollouts, 3887.758608, 141595.9312, 1000]
    - [expert_policy_rollouts, 4052.26412, 148220.5499, 1000]
    - [expert_policy_rollouts, 3946.702148, 145409.5269, 1000]
    - [expert_policy_rollouts, 4035.719208, 148400.0767, 1000]
    - [expert_policy_rollouts, 4089.728085, 149922.4119, 1000]
    - [expert_policy_rollouts, 4035.218804, 145742.4482, 1000]
    - [expert_policy_rollouts, 4031.727799, 146360.9959, 1000]
    - [expert_policy_rollouts, 4036.115469, 147168.8012, 1000]
    - [expert_policy_rollouts, 3646.560069, 126960.6594, 1000]
    - [expert_policy_rollouts, 3977.885922, 145984.5483, 1000]
    - [expert_policy_rollouts, 4031.24677, 148471.5542, 1000]
    - [expert_policy_rollouts, 3952.984449, 143732.9374, 1000]
    - [expert_policy_rollouts, 4007.579286, 148313.6803, 1000]
    - [expert_policy_rollouts, 3952.079269, 143119.9729, 1000]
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
    - [learner_rollouts, 273.546324, 58785.15708, 1000]
    - [learner_rollouts, 362.9722481, 60961.45546, 1000]
    - [learner_rollouts, 1840.239223, 84109.89474, 1000]
    - [learner_rollouts, 619.4987964, 64119.39924, 1000]
    - [learner_rollouts, 2121.208562, 97429.64011, 1000]
    - [learner_rollouts, 539.4119753, 68043.23968, 1000]
    - [learner_rollouts, 780.2194111, 66861.6155, 1000]
    - [learner_rollouts, 292.1657552, 52241.38999, 1000]
    - [learner_rollouts, 488.8701811, 64349.58972, 1000]
    - [learner_rollouts, 3384.132331, 114975.9436, 1000]
    - [learner_rollouts, 221.5919156, 54557.78033, 1000]
    - [learner_rollouts, 438.9736229, 62304.67484, 1000]
    - [learner_rollouts, 400.0478397, 62275.54124, 1000]
    - [learner_rollouts, 595.1541818, 65553.10827, 1000]
    - [learner_rollouts, 201.2895053, 58212.00811, 1000]
    - [learner_rollouts, 2300.82033, 96179.43996, 1000]
    - [learner_rollouts, 836.4633253, 69788.12078, 1000]
    - [learner_rollouts, 2005.29411, 88534.21802, 1000]
    - [learner_rollouts, 489.8118554, 63330.31743, 1000]
    - [learner_rollouts, 928.113151, 69838.20017, 1000]
    - [learner_rollouts, 336.869674, 60326.79827, 1000]
    - [learner_rollouts, 592.3468502, 64840.26107, 1000]
    - [learner_rollouts, 596.9328403, 63760.54749, 1000]
    - [learner_rollouts, 1136.537913, 75035.40315, 1000]
    - [learner_rollouts, 283.6346363, 38950.18913, 1000]
    - [learner_rollouts, 397.3984876, 42733.52055, 1000]
    - [learner_rollouts, 302.4728898, 56932.31893, 1000]
    - [learner_rollouts, 380.5440727, 61888.08082, 1000]
    - [learner_rollouts, 491.8979687, 61008.60465, 1000]
    - [learner_rollouts, 2624.993181, 102497.5537, 1000]
    - [learner_rollouts, 458.8383358, 61587.67915, 1000]
    - [learner_rollouts, 414.6086297, 62236.5372, 1000]
    - [learner_rollouts, 1127.886291, 77024.63256, 1000]
    - [learner_rollouts, 959.716681, 72121.4365, 1000]
    - [learner_rollouts, 1194.363398, 76878.89333, 1000]
    - [learner_rollouts, 264.6051485, 57539.20291, 1000]
    - [learner_rollouts, 1124.93308, 77946.37494, 1000]
    - [learner_rollouts, 519.346963, 61435.89991, 1000]
    - [learner_rollouts, 1819.029499, 89397.94053, 1000]
    - [learner_rollouts, 331.1374256, 59265.11652, 1000]
    - [learner_rollouts, 1525.073006, 80524.43503, 1000]
    - [learner_rollouts, 724.9694343, 69457.29675, 1000]
    - [learner_rollouts, 1115.844459, 72344.86873, 1000]
    - [learner_rollouts, 3095.128777, 111462.1415, 1000]
    - [learner_rollouts, 635.6936776, 64966.86617, 1000]
    - [learner_rollouts, 748.9835329, 71375.99885, 1000]
    - [learner_rollouts, 3512.116293, 121070.8703, 1000]
    - [learner_rollouts, 246.295106, 58384.00581, 1000]
    - [learner_rollouts, 111.8807618, 39347.5668, 1000]
    - [learner_rollouts, 106.3264892, 57040.08459, 1000]
wasserstein:
  w1: 0.9668590404
  w2: 1.029299016
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 15.73302921

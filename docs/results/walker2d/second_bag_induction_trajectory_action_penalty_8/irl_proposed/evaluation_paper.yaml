# treward evaluate --reward runs/w2_second_bag_induction_trajectory_action_penalty_8/reward.yaml --policy runs/w2_second_bag_induction_trajectory_action_penalty_8/policy.bin --bag bags/walker2d_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 3.789*foot_joint + 169.3*rootx_vel - 0.02768*leg_joint_vel + 9.693*foot_joint*rootx_vel - 40.44*foot_joint*leg_joint_vel + 24.04*rootx_vel*leg_joint_vel - 231.8*foot_joint*rootx_vel*leg_joint_vel - 2.189*rooty_vel - 50.26*foot_joint*rooty_vel + 8.466*rootx_vel*rooty_vel - 281*foot_joint*rootx_vel*rooty_vel - 21.53*foot_left_joint - 151.5*foot_left_joint*rootx_vel + 479*rootx_vel^2 - 520.1*foot_left_joint*rootx_vel^2 + 962.7*rootx_vel^3 + 199.8*foot_left_joint^2 + 192.2*foot_joint^2 + 24.51*thigh_joint_vel^2 - 104.2*rootz*thigh_left_joint + 22.97*foot_left_joint_vel^2 + 24.77*thigh_left_joint_vel^2 + 1151*rootz^2*rooty - 9.052*foot_left_joint*foot_left_joint_vel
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
  policy_file: runs/w2_second_bag_induction_trajectory_action_penalty_8/policy.bin
  pooled:
    episodes: 5
    return_mean: 169.1176296
    return_std: 77.12057665
    mean_x_velocity: 0.06138526339
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 169.1176296
        return_std: 77.12057665
        mean_x_velocity: 0.06138526339
        mean_length: 1000
        returns: [24.17635245, 159.5836689, 231.4931588, 199.2432621, 231.0917058]
        x_velocities: [-0.07169487237, 0.03226844033, 0.1263973245, 0.08997635767, 0.1299790668]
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
return_ratio: 0.0450023223
learned_return_gap: 86318.11068
correlation:
  pearson: 0.9675396256
  pearson_without_learner: 0.9685903913
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 152093.2036, 1000]
    - [expert_policy_rollouts, 4050.522506, 155209.7052, 1000]
    - [expert_policy_rollouts, 4010.569142, 153994.7806, 1000]
    - [expert_policy_rollouts, 4047.351904, 154955.3497, 1000]
    - [expert_policy_rollouts, 328.8863782, 62118.25885, 1000]
    - [expert_policy_rollouts, 3809.318722, 145740.6117, 1000]
    - [expert_policy_rollouts, 3953.900277, 148959.5919, 1000]
    - [expert_policy_rollouts, 4059.816216, 155038.7767, 1000]
    - [expert_policy_rollouts, 3920.216514, 149442.9889, 1000]
    - [expert_policy_rollouts, -2.757472406, 61207.82445, 1000]
    - [expert_policy_rollouts, 4013.680264, 154234.0104, 1000]
    - [expert_policy_rollouts, 3974.038183, 153247.8142, 1000]
    - [expert_policy_rollouts, 4011.498884, 153094.4709, 1000]
    - [expert_policy_rollouts, 3944.35213, 151806.6927, 1000]
    - [expert_policy_rollouts, 3895.089067, 147967.9245, 1000]
    - [expert_policy_rollouts, 3852.025176, 151391.1675, 1000]
    - [expert_policy_rollouts, 3985.930231, 153580.1384, 1000]
    - [expert_policy_rollouts, 3933.24386, 150206.2277, 1000]
    - [expert_policy_rollouts, 3948.465411, 148321.17, 1000]
    - [expert_policy_rollouts, 122.7382898, 58450.36737, 1000]
    - [expert_policy_rollouts, 3961.050537, 152843.1875, 1000]
    - [expert_policy_rollouts, 3967.605994, 153869.5463, 1000]
    - [expert_policy_rollouts, 4025.30083, 154287.3297, 1000]
    - [expert_policy_rollouts, 4038.710449, 157488.8851, 1000]
    - [expert_policy_rollouts, 3841.864613, 147794.1008, 1000]
    - [expert_policy_rollouts, 3983.674712, 152768.2719, 1000]
    - [expert_policy_rollouts, 3308.229192, 128206.6632, 1000]
    - [expert_policy_rollouts, 219.944023, 60936.64132, 1000]
    - [expert_policy_rollouts, 3982.719011, 153699.3863, 1000]
    - [expert_policy_rollouts, 3763.879409, 145858.0844, 1000]
    - [expert_policy_rollouts, 3990.146662, 153486.1305, 1000]
    - [expert_policy_rollouts, 90.78321268, 58293.69815, 1000]
    - [expert_policy_rollouts, 3975.686563, 151108.7251, 1000]
    - [expert_policy_rollouts, 3939.644988, 151433.8154, 1000]
    - [expert_policy_rollouts, 4021.606339, 154581.8479, 1000]
    - [expert_policy_rollouts, 3863.536949, 147507.0433, 1000]
    - [expert_policy_rollouts, 3887.758608, 149413.5844, 1000]
    - [expert_policy_rollouts, 4052.26412, 156162.0707, 1000]
    - [expert_policy_rollouts, 3946.702148, 153315.4486, 1000]
    - [expert_policy_rollouts, 4035.719208, 156382.0744, 1000]
    - [expert_policy_rollouts, 4089.728085, 157970.6713, 1000]
    - [expert_policy_rollouts, 4035.218804, 153645.0448, 1000]
    - [expert_policy_rollouts, 4031.727799, 154243.1326, 1000]
    - [expert_policy_rollouts, 4036.115469, 155105.359, 1000]
    - [expert_policy_rollouts, 3646.560069, 134254.1709, 1000]
    - [expert_policy_rollouts, 3977.885922, 153906.9164, 1000]
    - [expert_policy_rollouts, 4031.24677, 156496.9369, 1000]
    - [expert_policy_rollouts, 3952.984449, 151654.5965, 1000]
    - [expert_policy_rollouts, 4007.579286, 156325.7167, 1000]
    - [expert_policy_rollouts, 3952.079269, 150953.4291, 1000]
    - [non_expert_demos, 637.7768632, 59729.1919, 1000]
    - [non_expert_demos, 1060.184176, 74245.53947, 1000]
    - [non_expert_demos, 1426.068846, 109795.5103, 1000]
    - [non_expert_demos, 874.5320589, 64920.03228, 1000]
    - [non_expert_demos, 706.3708035, 66763.40435, 1000]
    - [non_expert_demos, 944.2946878, 69114.11713, 1000]
    - [non_expert_demos, 767.8852687, 75003.67192, 1000]
    - [non_expert_demos, 754.2299345, 62536.2927, 1000]
    - [non_expert_demos, 695.3990971, 61859.49965, 1000]
    - [non_expert_demos, 1048.271995, 60925.65126, 1000]
    - [non_expert_demos, 791.9658636, 66714.45649, 1000]
    - [non_expert_demos, 1125.981199, 84678.80685, 1000]
    - [non_expert_demos, 921.024478, 65186.23476, 1000]
    - [non_expert_demos, 88.64664851, 32105.18285, 1000]
    - [non_expert_demos, 629.640747, 66972.2152, 1000]
    - [non_expert_demos, 1214.335485, 59631.1483, 1000]
    - [non_expert_demos, 916.0769181, 45471.82612, 1000]
    - [non_expert_demos, 1353.088535, 60291.00847, 1000]
    - [non_expert_demos, 701.1241979, 70258.80474, 1000]
    - [non_expert_demos, 559.0304141, 119306.6969, 1000]
    - [non_expert_demos, 583.2503592, 60252.201, 1000]
    - [non_expert_demos, 502.1813656, 52911.20446, 1000]
    - [non_expert_demos, 1014.326157, 77005.19199, 1000]
    - [non_expert_demos, 1150.82898, 74943.63946, 1000]
    - [non_expert_demos, 911.0215211, 40371.31156, 1000]
    - [non_expert_demos, 908.1525391, 98710.7555, 1000]
    - [non_expert_demos, 565.3309964, 62993.56388, 1000]
    - [non_expert_demos, 793.051871, 67227.44738, 1000]
    - [non_expert_demos, 803.6180516, 66307.8412, 1000]
    - [non_expert_demos, 842.0524987, 66745.61906, 1000]
    - [non_expert_demos, 1070.653039, 71834.07388, 1000]
    - [non_expert_demos, 976.4475132, 74687.96839, 1000]
    - [non_expert_demos, 937.022553, 63211.89223, 1000]
    - [non_expert_demos, 867.5024764, 75383.7067, 1000]
    - [non_expert_demos, 735.3838048, 70917.46268, 1000]
    - [non_expert_demos, 1004.253359, 75063.19156, 1000]
    - [non_expert_demos, 1106.532552, 91491.70446, 1000]
    - [non_expert_demos, 530.5193767, 77810.90374, 1000]
    - [non_expert_demos, 940.4194778, 60736.58248, 1000]
    - [non_expert_demos, 607.9962089, 40080.39807, 1000]
    - [non_expert_demos, 1129.796698, 72328.9492, 1000]
    - [non_expert_demos, 1126.581694, 87425.32909, 1000]
    - [non_expert_demos, 1032.778957, 75507.1393, 1000]
    - [non_expert_demos, 944.6373431, 93589.49846, 1000]
    - [non_expert_demos, 1258.248055, 78489.43506, 1000]
    - [non_expert_demos, 500.116603, 57597.49952, 1000]
    - [non_expert_demos, 859.5357006, 47563.61477, 1000]
    - [non_expert_demos, 1118.664563, 75846.74099, 1000]
    - [non_expert_demos, 1087.439585, 82715.68393, 1000]
    - [non_expert_demos, 825.7445709, 81058.04603, 1000]
    - [learner_rollouts, 98.8958653, 59770.51785, 1000]
    - [learner_rollouts, 226.8247227, 58198.83898, 1000]
    - [learner_rollouts, 161.2011738, 65852.54417, 1000]
    - [learner_rollouts, 253.8366251, 74113.49624, 1000]
    - [learner_rollouts, -100.7992084, 39188.91312, 1000]
    - [learner_rollouts, 85.85052184, 57806.14899, 1000]
    - [learner_rollouts, 192.8654329, 64689.17706, 1000]
    - [learner_rollouts, 149.8585598, 66234.5505, 1000]
    - [learner_rollouts, 170.7408267, 71611.3441, 1000]
    - [learner_rollouts, -13.155539, 56030.67266, 1000]
    - [learner_rollouts, 134.5973117, 56561.91321, 1000]
    - [learner_rollouts, 408.0973845, 61801.63583, 1000]
    - [learner_rollouts, 213.5084042, 68249.39777, 1000]
    - [learner_rollouts, 212.9138925, 65805.86404, 1000]
    - [learner_rollouts, 345.5704447, 68848.46676, 1000]
    - [learner_rollouts, 139.7152745, 66244.26468, 1000]
    - [learner_rollouts, 209.2283659, 69515.0861, 1000]
    - [learner_rollouts, 25.53680404, 57020.49159, 1000]
    - [learner_rollouts, 270.5988712, 59863.14526, 1000]
    - [learner_rollouts, 308.9625907, 65109.97052, 1000]
    - [learner_rollouts, 189.0184363, 68519.62746, 1000]
    - [learner_rollouts, 118.917628, 68625.01659, 1000]
    - [learner_rollouts, 53.13726399, 55803.64497, 1000]
    - [learner_rollouts, -20.73272976, 63820.37979, 1000]
    - [learner_rollouts, 324.3588864, 62967.61122, 1000]
    - [learner_rollouts, 126.4771493, 58811.08988, 1000]
    - [learner_rollouts, 1066.256308, 56292.1941, 1000]
    - [learner_rollouts, 197.0332712, 71668.68877, 1000]
    - [learner_rollouts, 325.4645235, 71362.08579, 1000]
    - [learner_rollouts, 104.3811659, 64089.66721, 1000]
    - [learner_rollouts, 232.6824307, 62326.59192, 1000]
    - [learner_rollouts, 88.43914645, 67760.23598, 1000]
    - [learner_rollouts, 503.0208068, 67530.11999, 1000]
    - [learner_rollouts, 162.9930184, 57620.11283, 1000]
    - [learner_rollouts, 145.6219823, 61291.36289, 1000]
    - [learner_rollouts, 205.4470903, 62237.40164, 1000]
    - [learner_rollouts, 418.1418357, 69626.82098, 1000]
    - [learner_rollouts, 127.7659413, 54558.0698, 1000]
    - [learner_rollouts, 182.1785734, 60646.34691, 1000]
    - [learner_rollouts, 137.5283732, 61665.54474, 1000]
    - [learner_rollouts, 363.9851536, 63368.33872, 1000]
    - [learner_rollouts, 150.044113, 65111.72038, 1000]
    - [learner_rollouts, 358.654851, 74989.03408, 1000]
    - [learner_rollouts, 260.0799178, 66110.45974, 1000]
    - [learner_rollouts, 158.4723266, 69373.57057, 1000]
    - [learner_rollouts, 294.6273117, 57783.49658, 1000]
    - [learner_rollouts, 113.0229606, 61692.33996, 1000]
    - [learner_rollouts, 134.6446104, 59254.19983, 1000]
    - [learner_rollouts, 248.7200586, 60876.63414, 1000]
    - [learner_rollouts, 110.0572129, 69987.62228, 1000]
wasserstein:
  w1: 1.166057238
  w2: 1.192231266
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 10.99074667

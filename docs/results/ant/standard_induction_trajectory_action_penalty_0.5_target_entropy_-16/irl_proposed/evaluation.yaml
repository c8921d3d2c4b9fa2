# treward evaluate --reward runs/ant_standard_induction_trajectory_action_penalty_0.5_target_entropy_-16/reward.yaml --policy runs/ant_standard_induction_trajectory_action_penalty_0.5_target_entropy_-16/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -3.657*ankle_3_vel + 0.4652*ankle_4_vel - 311.1*ankle_3_vel^2 + 47.93*ankle_3_vel*ankle_4_vel - 17.2*ankle_3_vel^2*ankle_4_vel - 24.35*ankle_1 + 0.09362*torso_vz + 0.6594*torso_wx + 10.7*ankle_1*torso_vz + 12.33*ankle_1*torso_wx + 150*torso_vz*torso_wx + 454.9*ankle_1*torso_vz*torso_wx + 162*torso_z + 0.05011*torso_z*torso_vz + 2.838*torso_z*torso_wx + 427.6*torso_z*torso_vz*torso_wx + 4.378*hip_2 + 163.3*torso_vx - 8.087*hip_2*torso_vx - 12.97*torso_z*ankle_4_vel + 1.219*torso_qy*hip_1_vel^2 - 33.94*torso_qx*ankle_2_vel*hip_3_vel + 7.807*torso_qz*hip_2*ankle_4 - 6.342*torso_qz^2*hip_4 - 32.62*torso_qx*hip_3_vel*ankle_4_vel - 2.98*torso_qz*hip_4*ankle_4 + 0.168*torso_qw*hip_4*ankle_4 + 4.694*torso_qw*hip_2*ankle_4
reward_parameters: 28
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
  policy_file: runs/ant_standard_induction_trajectory_action_penalty_0.5_target_entropy_-16/policy.bin
  pooled:
    episodes: 30
    return_mean: -254.2399261
    return_std: 368.3306739
    mean_x_velocity: 0.09962812109
    mean_length: 768.0333333
  std_of_seed_means: 99.65763725
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: -394.9724074
        return_std: 410.1081776
        mean_x_velocity: 0.1301052764
        mean_length: 727.6
        returns: [-10.36858444, -1004.653335, -739.4606498, -1147.072608, -14.11294272, -98.62847399, -179.2443381, -520.5595511, 2.830192909, -238.4537831]
        x_velocities: [0.2572863171, 0.04854519136, 0.0380222711, 0.08211966832, 0.244030376, 0.0374855765, 0.05132885961, 0.06169294138, 0.4948414117, -0.01429984941]
        lengths: [149, 1000, 1000, 1000, 66, 1000, 1000, 1000, 61, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -177.2977051
        return_std: 283.375088
        mean_x_velocity: 0.09197525368
        mean_length: 819.1
        returns: [-161.8237874, -66.43592804, -70.85289686, -20.33959344, -149.3974444, -205.2498807, 2.010964963, 25.40154152, -1000.159693, -126.1303334]
        x_velocities: [0.04673257872, 0.03100102591, 0.08311332706, 0.25590387, 0.03337778233, 0.02029532423, 0.3253766437, 0.1193421706, 0.005192867246, -0.0005830529817]
        lengths: [1000, 1000, 1000, 146, 1000, 1000, 45, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: -190.4496657
        return_std: 358.7720225
        mean_x_velocity: 0.07680383324
        mean_length: 757.4
        returns: [-478.6685253, -1072.663325, 6.287462901, -60.87349581, -77.01956811, 328.6438878, -374.3979228, -65.67522869, -24.08955932, -86.0403835]
        x_velocities: [0.06523489636, 0.02454982334, 0.4214183587, 0.2529004571, 0.04524265073, 0.02360238739, 0.09438631175, 0.03238204952, -0.1987406587, 0.007062056223]
        lengths: [1000, 1000, 79, 468, 1000, 1000, 1000, 1000, 27, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/ant_expert.bin
  pooled:
    episodes: 30
    return_mean: 3971.786667
    return_std: 1260.802853
    mean_x_velocity: 4.44235724
    mean_length: 893.8333333
  std_of_seed_means: 177.3782882
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 4123.129095
        return_std: 1295.192082
        mean_x_velocity: 4.542206494
        mean_length: 907.4
        returns: [4673.239951, 4418.721293, 4502.436824, 4494.263598, 4424.756253, 4491.066021, 4686.64126, 251.8876908, 4521.057298, 4767.220759]
        x_velocities: [4.766360795, 4.505217154, 4.59977049, 4.591398772, 4.526891506, 4.609735861, 4.786866448, 3.516068366, 4.633664397, 4.886091151]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 74, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 4069.367258
        return_std: 1326.044512
        mean_x_velocity: 4.408859417
        mean_length: 904.6
        returns: [4627.932662, 4294.048028, 4675.897827, 4554.978623, 4246.858779, 4607.629445, 4489.296593, 4525.95675, 110.7462966, 4560.32758]
        x_velocities: [4.755110561, 4.432256646, 4.787821658, 4.659059517, 4.36442976, 4.717197077, 4.580733726, 4.659234692, 2.470566588, 4.662183942]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 46, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3722.863648
        return_std: 1112.908692
        mean_x_velocity: 4.376005811
        mean_length: 869.5
        returns: [4353.910998, 2232.39073, 1672.717601, 4604.761616, 4699.860615, 4577.386687, 2943.9527, 2877.836417, 4881.114456, 4384.704665]
        x_velocities: [4.468562544, 1.948925682, 4.604459881, 4.697922397, 4.786643065, 4.699393628, 4.557434541, 4.51137744, 4.992246964, 4.493091964]
        lengths: [1000, 1000, 374, 1000, 1000, 1000, 665, 656, 1000, 1000]
expert_demos:
  episodes: 150
  return_mean: 4082.627527
  return_std: 942.6007656
expert_reference: expert_demos
expert_return: 4082.627527
return_ratio: -0.06227360306
learned_return_gap: 69758.09731
correlation:
  pearson: 0.8766123957
  pearson_without_learner: 0.9850216959
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 120118.181, 1000]
    - [expert_policy_rollouts, 4618.571769, 121513.4366, 1000]
    - [expert_policy_rollouts, 4713.150117, 122782.2394, 1000]
    - [expert_policy_rollouts, 4584.819919, 119387.5181, 1000]
    - [expert_policy_rollouts, 3115.990905, 90103.62107, 1000]
    - [expert_policy_rollouts, 4323.493769, 117871.2212, 1000]
    - [expert_policy_rollouts, 1426.172141, 39042.22373, 344]
    - [expert_policy_rollouts, 4687.118011, 121226.5624, 1000]
    - [expert_policy_rollouts, 4526.001707, 120836.9762, 1000]
    - [expert_policy_rollouts, 4421.071121, 119934.0265, 1000]
    - [expert_policy_rollouts, 4721.75916, 122528.4698, 1000]
    - [expert_policy_rollouts, 4462.975749, 119750.3161, 1000]
    - [expert_policy_rollouts, 4487.33758, 118672.2797, 1000]
    - [expert_policy_rollouts, 4743.405292, 122693.6694, 1000]
    - [expert_policy_rollouts, 1663.398642, 47253.88109, 415]
    - [expert_policy_rollouts, 4503.060514, 119255.2046, 1000]
    - [expert_policy_rollouts, 4874.589955, 126022.9947, 1000]
    - [expert_policy_rollouts, 4596.771937, 121704.5365, 1000]
    - [expert_policy_rollouts, 4438.499485, 120886.5282, 1000]
    - [expert_policy_rollouts, 4386.935092, 117545.232, 1000]
    - [expert_policy_rollouts, 4715.277705, 122649.8443, 1000]
    - [expert_policy_rollouts, 4710.338422, 122737.8292, 1000]
    - [expert_policy_rollouts, 4475.328624, 118739.4747, 1000]
    - [expert_policy_rollouts, 4564.392425, 120388.945, 1000]
    - [expert_policy_rollouts, 4239.173107, 113783.3044, 1000]
    - [expert_policy_rollouts, 4559.725431, 120951.3343, 1000]
    - [expert_policy_rollouts, 4430.643557, 119208.0745, 1000]
    - [expert_policy_rollouts, 4546.42194, 120395.4021, 1000]
    - [expert_policy_rollouts, 4338.351627, 118101.9865, 1000]
    - [expert_policy_rollouts, 4547.180916, 121124.1053, 1000]
    - [expert_policy_rollouts, 4686.01603, 123244.469, 1000]
    - [expert_policy_rollouts, 4269.014017, 115915.4632, 1000]
    - [expert_policy_rollouts, 4401.10552, 119789.7584, 1000]
    - [expert_policy_rollouts, 4451.760018, 118805.6173, 1000]
    - [expert_policy_rollouts, 4457.259455, 118092.362, 1000]
    - [expert_policy_rollouts, 4158.123039, 114947.8186, 1000]
    - [expert_policy_rollouts, 4537.628368, 118812.7917, 1000]
    - [expert_policy_rollouts, 4385.821469, 117848.2302, 1000]
    - [expert_policy_rollouts, 4428.636578, 119475.5421, 1000]
    - [expert_policy_rollouts, 4426.368508, 119891.9778, 1000]
    - [expert_policy_rollouts, 4567.278251, 120427.1134, 1000]
    - [expert_policy_rollouts, 4564.998239, 119491.2563, 1000]
    - [expert_policy_rollouts, 4654.572562, 122204.2053, 1000]
    - [expert_policy_rollouts, 1063.799356, 29253.12085, 252]
    - [expert_policy_rollouts, 2925.405078, 79038.49124, 1000]
    - [expert_policy_rollouts, 4642.035398, 119591.5074, 1000]
    - [expert_policy_rollouts, 4451.679536, 119352.4449, 1000]
    - [expert_policy_rollouts, 4328.118637, 117537.7755, 1000]
    - [expert_policy_rollouts, 4492.387946, 119447.2475, 1000]
    - [expert_policy_rollouts, 4689.797765, 122558.3668, 1000]
    - [non_expert_demos, 560.291428, 53207.77654, 1000]
    - [non_expert_demos, 851.0480317, 53614.08536, 1000]
    - [non_expert_demos, 295.8808268, 53181.39912, 1000]
    - [non_expert_demos, 841.5335258, 53480.23065, 1000]
    - [non_expert_demos, 851.8970256, 53369.32957, 1000]
    - [non_expert_demos, 852.7809493, 53713.95529, 1000]
    - [non_expert_demos, 451.744037, 53872.74355, 1000]
    - [non_expert_demos, 824.6002671, 53537.96945, 1000]
    - [non_expert_demos, 842.6573053, 53877.38861, 1000]
    - [non_expert_demos, 825.3701471, 52994.75976, 1000]
    - [non_expert_demos, 839.8825528, 53295.31782, 1000]
    - [non_expert_demos, 813.6113791, 52892.60604, 1000]
    - [non_expert_demos, 829.7060302, 53101.53552, 1000]
    - [non_expert_demos, 846.6551972, 53660.92247, 1000]
    - [non_expert_demos, 817.6618984, 53548.23567, 1000]
    - [non_expert_demos, 845.9031692, 53381.54298, 1000]
    - [non_expert_demos, 845.2692949, 53439.39528, 1000]
    - [non_expert_demos, 821.2874739, 53915.61577, 1000]
    - [non_expert_demos, 829.1927565, 53036.47713, 1000]
    - [non_expert_demos, 845.245289, 53520.01301, 1000]
    - [learner_rollouts, -1016.419078, 61191.82901, 1000]
    - [learner_rollouts, -3.78095026, 1526.990803, 19]
    - [learner_rollouts, 207.1730301, 59715.86544, 1000]
    - [learner_rollouts, 13.56755826, 61307.10703, 1000]
    - [learner_rollouts, -23.49401438, 8206.604284, 114]
    - [learner_rollouts, -134.5031473, 57807.79239, 1000]
    - [learner_rollouts, -13.12315007, 2352.429242, 30]
    - [learner_rollouts, 64.527002, 55994.75845, 1000]
    - [learner_rollouts, -60.1727917, 56939.74265, 1000]
    - [learner_rollouts, -698.526954, 59998.14395, 1000]
    - [learner_rollouts, -41.71410041, 63069.36898, 1000]
    - [learner_rollouts, -543.261751, 61181.48973, 1000]
    - [learner_rollouts, -871.1975503, 59322.46353, 1000]
    - [learner_rollouts, -208.6643049, 61103.39066, 1000]
    - [learner_rollouts, -314.0321949, 60384.75997, 1000]
    - [learner_rollouts, -342.7144821, 60178.64094, 1000]
    - [learner_rollouts, -205.8612565, 56991.80799, 1000]
    - [learner_rollouts, -185.7873196, 59841.5646, 1000]
    - [learner_rollouts, -15.2618978, 889.1753895, 15]
    - [learner_rollouts, -5.959240988, 16674.81625, 223]
    - [learner_rollouts, -157.4195008, 59235.55883, 1000]
    - [learner_rollouts, -10.01813937, 12140.2109, 171]
    - [learner_rollouts, -651.6451716, 62446.33077, 1000]
    - [learner_rollouts, -292.6256742, 61685.00579, 1000]
    - [learner_rollouts, 176.4425017, 54066.96796, 1000]
    - [learner_rollouts, -1233.747936, 61928.63711, 1000]
    - [learner_rollouts, 5.516037966, 6564.949233, 89]
    - [learner_rollouts, -12.29566301, 57632.84576, 1000]
    - [learner_rollouts, -885.6523715, 25759.3809, 1000]
    - [learner_rollouts, 103.96975, 64662.67619, 1000]
    - [learner_rollouts, -60.66282507, 59227.54759, 1000]
    - [learner_rollouts, -335.0946071, 60213.14502, 1000]
    - [learner_rollouts, -27.00068169, 1886.417162, 22]
    - [learner_rollouts, -7.76059105, 2610.289445, 36]
    - [learner_rollouts, -549.7685805, 59352.85675, 1000]
    - [learner_rollouts, -761.2131868, 60844.37901, 1000]
    - [learner_rollouts, -354.6550396, 28415.78414, 1000]
    - [learner_rollouts, 281.2899441, 55309.28214, 1000]
    - [learner_rollouts, -91.12082526, 59567.56297, 1000]
    - [learner_rollouts, 113.5841847, 61644.55338, 1000]
    - [learner_rollouts, 241.5544067, 57542.79067, 1000]
    - [learner_rollouts, 197.5017051, 54192.88168, 1000]
    - [learner_rollouts, -332.3099957, 25444.55505, 1000]
    - [learner_rollouts, 225.9441015, 58039.49771, 1000]
    - [learner_rollouts, -1067.881182, 23516.93379, 1000]
    - [learner_rollouts, -22.93053735, 7626.391191, 113]
    - [learner_rollouts, 97.73407438, 62730.61526, 1000]
    - [learner_rollouts, -24.20502519, 1647.074401, 24]
    - [learner_rollouts, -193.2977492, 57532.26488, 1000]
    - [learner_rollouts, -497.7119924, 21856.21205, 1000]
    - [learner_rollouts, -36.55546332, 63691.06638, 1000]
    - [learner_rollouts, -135.5535092, 58969.02076, 1000]
    - [learner_rollouts, -689.4105059, 60764.6589, 1000]
    - [learner_rollouts, -121.7954397, 60134.87378, 1000]
    - [learner_rollouts, 144.9007061, 55764.94925, 1000]
    - [learner_rollouts, -596.4982222, 58663.51311, 1000]
    - [learner_rollouts, -708.7346778, 27151.1418, 1000]
    - [learner_rollouts, -411.39335, 57504.33259, 1000]
    - [learner_rollouts, -21.73100611, 5959.755124, 84]
    - [learner_rollouts, -6.898802799, 4883.701501, 66]
    - [learner_rollouts, 239.5122846, 57675.85948, 1000]
    - [learner_rollouts, -98.91966927, 61330.70751, 1000]
    - [learner_rollouts, -197.3345858, 60423.9959, 1000]
    - [learner_rollouts, -90.13805751, 58307.97582, 1000]
    - [learner_rollouts, 17.70745688, 7475.339262, 104]
    - [learner_rollouts, 294.5018797, 57661.05435, 1000]
    - [learner_rollouts, -46.17667486, 59432.93852, 1000]
    - [learner_rollouts, -246.4759882, 58294.61766, 1000]
    - [learner_rollouts, 8.052406103, 62843.44239, 1000]
    - [learner_rollouts, -677.7417663, 61855.2602, 1000]
    - [learner_rollouts, -101.7062778, 58735.10975, 1000]
    - [learner_rollouts, -162.8882015, 57720.86834, 1000]
    - [learner_rollouts, 76.27271654, 61605.5192, 1000]
    - [learner_rollouts, -537.2919643, 60628.29635, 1000]
    - [learner_rollouts, -351.3205343, 60896.71147, 1000]
    - [learner_rollouts, 158.54188, 61099.64187, 1000]
    - [learner_rollouts, -0.5969092619, 1798.637785, 20]
    - [learner_rollouts, -97.01257916, 59244.98963, 1000]
    - [learner_rollouts, 203.1662581, 58670.44807, 1000]
    - [learner_rollouts, 292.5980557, 57340.19181, 1000]
wasserstein:
  w1: 1.510504014
  w2: 1.539426972
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 23041
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 50.47046968

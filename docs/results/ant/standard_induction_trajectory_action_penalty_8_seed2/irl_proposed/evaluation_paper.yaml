# treward evaluate --reward runs/ant_standard_induction_trajectory_action_penalty_8_seed2/reward.yaml --policy runs/ant_standard_induction_trajectory_action_penalty_8_seed2/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -3.987*ankle_3_vel + 0.5313*ankle_4_vel - 282.9*ankle_3_vel^2 + 48.87*ankle_3_vel*ankle_4_vel - 65.9*ankle_3_vel^2*ankle_4_vel - 9.976*ankle_1 + 0.1138*torso_vz - 0.2659*torso_wx + 6.205*ankle_1*torso_vz - 3.633*ankle_1*torso_wx + 113.6*torso_vz*torso_wx + 291.4*ankle_1*torso_vz*torso_wx + 74.79*torso_z + 0.1169*torso_z*torso_vz - 1.273*torso_z*torso_wx + 295.6*torso_z*torso_vz*torso_wx - 0.9792*hip_2 + 157.2*torso_vx - 8.088*hip_2*torso_vx - 12.55*torso_z*ankle_4_vel - 1.22*torso_qw*hip_2*ankle_4 + 3.618*torso_qw*hip_2*ankle_3 + 0.7641*torso_qw*hip_4*ankle_4 - 1.849*hip_4*ankle_4^2 + 5.322*torso_qw*hip_2*ankle_2 + 9.84*hip_2*ankle_4^2 + 0.7498*torso_qw*ankle_3*hip_4 - 3.303*torso_qw*ankle_2*hip_4
reward_parameters: 28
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
  policy_file: runs/ant_standard_induction_trajectory_action_penalty_8_seed2/policy.bin
  pooled:
    episodes: 5
    return_mean: 1095.468196
    return_std: 262.2666088
    mean_x_velocity: 0.6007400263
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 1095.468196
        return_std: 262.2666088
        mean_x_velocity: 0.6007400263
        mean_length: 1000
        returns: [1145.163747, 1188.641038, 1467.46244, 662.1867146, 1013.887041]
        x_velocities: [0.6952930812, 0.7785036139, 1.015715511, 0.05940324008, 0.4547846853]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/ant_expert.bin
  pooled:
    episodes: 5
    return_mean: 4362.108686
    return_std: 152.3521516
    mean_x_velocity: 4.484587773
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 4362.108686
        return_std: 152.3521516
        mean_x_velocity: 4.484587773
        mean_length: 1000
        returns: [4469.453649, 4083.194095, 4364.708893, 4367.670946, 4525.515848]
        x_velocities: [4.587168485, 4.203450928, 4.475345429, 4.496114976, 4.660859047]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 150
  return_mean: 4082.627527
  return_std: 942.6007656
expert_reference: expert_demos
expert_return: 4082.627527
return_ratio: 0.2683243055
learned_return_gap: 47705.26907
correlation:
  pearson: 0.9747713027
  pearson_without_learner: 0.996876079
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 90233.67656, 1000]
    - [expert_policy_rollouts, 4069.085201, 82823.05368, 1000]
    - [expert_policy_rollouts, 4466.268593, 86518.52502, 1000]
    - [expert_policy_rollouts, 4616.9704, 90890.20606, 1000]
    - [expert_policy_rollouts, 4462.268195, 86708.59835, 1000]
    - [expert_policy_rollouts, 4257.440553, 85057.68234, 1000]
    - [expert_policy_rollouts, 4619.037987, 89964.0392, 1000]
    - [expert_policy_rollouts, 4612.49619, 89889.89499, 1000]
    - [expert_policy_rollouts, 4530.145487, 88771.93488, 1000]
    - [expert_policy_rollouts, 4289.379547, 85317.94218, 1000]
    - [expert_policy_rollouts, 4484.455314, 87689.95971, 1000]
    - [expert_policy_rollouts, 4718.360772, 90797.83927, 1000]
    - [expert_policy_rollouts, 1652.869029, 33125.99852, 1000]
    - [expert_policy_rollouts, 4364.07619, 86799.54782, 1000]
    - [expert_policy_rollouts, 4312.233515, 86647.36507, 1000]
    - [expert_policy_rollouts, 4344.440161, 86111.57002, 1000]
    - [expert_policy_rollouts, 4411.372583, 87399.16818, 1000]
    - [expert_policy_rollouts, 4643.455105, 89990.65258, 1000]
    - [expert_policy_rollouts, 4459.851667, 87805.2404, 1000]
    - [expert_policy_rollouts, 4601.949527, 88082.26599, 1000]
    - [expert_policy_rollouts, 4441.343103, 85638.29382, 1000]
    - [expert_policy_rollouts, 1277.101644, 23742.71606, 1000]
    - [expert_policy_rollouts, 4156.022265, 83948.38721, 1000]
    - [expert_policy_rollouts, 3389.34695, 65726.19472, 1000]
    - [expert_policy_rollouts, 4432.937146, 87312.65289, 1000]
    - [expert_policy_rollouts, 4652.391334, 89402.28715, 1000]
    - [expert_policy_rollouts, 1010.821529, 20147.6152, 1000]
    - [expert_policy_rollouts, 4433.250959, 86739.88731, 1000]
    - [expert_policy_rollouts, 4094.084297, 82528.78297, 1000]
    - [expert_policy_rollouts, 444.3483421, 25137.84678, 1000]
    - [expert_policy_rollouts, 4540.199873, 88847.69184, 1000]
    - [expert_policy_rollouts, 4416.78171, 85998.31235, 1000]
    - [expert_policy_rollouts, 4461.865316, 87826.48299, 1000]
    - [expert_policy_rollouts, 4540.590248, 88556.69641, 1000]
    - [expert_policy_rollouts, 4449.174856, 87999.73795, 1000]
    - [expert_policy_rollouts, 4448.870466, 87526.06087, 1000]
    - [expert_policy_rollouts, 4274.71491, 85042.23603, 1000]
    - [expert_policy_rollouts, 4430.16955, 87419.34402, 1000]
    - [expert_policy_rollouts, 4200.811188, 83610.48991, 1000]
    - [expert_policy_rollouts, 4451.323994, 87833.03539, 1000]
    - [expert_policy_rollouts, 4276.818287, 85858.38552, 1000]
    - [expert_policy_rollouts, 4401.359936, 86314.17862, 1000]
    - [expert_policy_rollouts, 4199.009764, 83931.07433, 1000]
    - [expert_policy_rollouts, 4623.23815, 89427.25929, 1000]
    - [expert_policy_rollouts, 4536.825867, 88545.01464, 1000]
    - [expert_policy_rollouts, 4462.352222, 87185.57424, 1000]
    - [expert_policy_rollouts, 4524.842645, 87230.41416, 1000]
    - [expert_policy_rollouts, 4264.799302, 84316.39995, 1000]
    - [expert_policy_rollouts, 2949.879662, 57163.50188, 1000]
    - [expert_policy_rollouts, 4414.216822, 87274.68053, 1000]
    - [non_expert_demos, 560.291428, 23878.92577, 1000]
    - [non_expert_demos, 851.0480317, 23978.71459, 1000]
    - [non_expert_demos, 295.8808268, 22894.08275, 1000]
    - [non_expert_demos, 841.5335258, 23943.82568, 1000]
    - [non_expert_demos, 851.8970256, 24108.96424, 1000]
    - [non_expert_demos, 852.7809493, 24058.98532, 1000]
    - [non_expert_demos, 451.744037, 23016.50429, 1000]
    - [non_expert_demos, 824.6002671, 24212.48427, 1000]
    - [non_expert_demos, 842.6573053, 24118.67123, 1000]
    - [non_expert_demos, 825.3701471, 24094.56429, 1000]
    - [non_expert_demos, 839.8825528, 24216.31798, 1000]
    - [non_expert_demos, 813.6113791, 24051.27926, 1000]
    - [non_expert_demos, 829.7060302, 24014.16817, 1000]
    - [non_expert_demos, 846.6551972, 23959.61536, 1000]
    - [non_expert_demos, 817.6618984, 24037.59963, 1000]
    - [non_expert_demos, 845.9031692, 24241.25244, 1000]
    - [non_expert_demos, 845.2692949, 23863.42094, 1000]
    - [non_expert_demos, 821.2874739, 23836.93292, 1000]
    - [non_expert_demos, 829.1927565, 23896.60322, 1000]
    - [non_expert_demos, 845.245289, 23949.89475, 1000]
    - [learner_rollouts, 496.7632471, 11909.79936, 1000]
    - [learner_rollouts, 1310.884516, 44876.14119, 1000]
    - [learner_rollouts, 770.1100442, 24862.66083, 1000]
    - [learner_rollouts, 1468.782365, 47340.80957, 1000]
    - [learner_rollouts, 1237.719835, 37216.14538, 1000]
    - [learner_rollouts, 1340.618148, 46069.44937, 1000]
    - [learner_rollouts, 1526.930726, 48374.50762, 1000]
    - [learner_rollouts, 431.1888395, 18183.90964, 1000]
    - [learner_rollouts, 675.2032658, 29736.00137, 1000]
    - [learner_rollouts, 176.5106407, 19854.21414, 1000]
    - [learner_rollouts, 1233.332785, 37029.17968, 1000]
    - [learner_rollouts, 948.2562006, 29085.5014, 1000]
    - [learner_rollouts, 743.2707787, 18255.98779, 1000]
    - [learner_rollouts, 673.7204654, 15711.78218, 1000]
    - [learner_rollouts, 599.2841521, 18107.1705, 1000]
    - [learner_rollouts, 668.0889406, 11997.06263, 1000]
    - [learner_rollouts, 1235.802164, 44564.16256, 1000]
    - [learner_rollouts, 646.7322036, 13516.88968, 1000]
    - [learner_rollouts, 1505.924895, 48567.11311, 1000]
    - [learner_rollouts, 433.7599451, 11881.32761, 1000]
    - [learner_rollouts, 1113.18558, 46137.24107, 1000]
    - [learner_rollouts, 1469.064636, 48079.20368, 1000]
    - [learner_rollouts, 630.6225604, 19538.80732, 1000]
    - [learner_rollouts, 120.275005, 15394.93214, 1000]
    - [learner_rollouts, 853.54216, 28198.16039, 1000]
    - [learner_rollouts, 735.2826845, 21885.82317, 1000]
    - [learner_rollouts, 823.8609348, 26124.9574, 1000]
    - [learner_rollouts, 583.7650293, 21722.41457, 1000]
    - [learner_rollouts, 1212.195975, 43938.23392, 1000]
    - [learner_rollouts, 996.1415328, 36003.51364, 1000]
    - [learner_rollouts, 1415.283329, 46505.59354, 1000]
    - [learner_rollouts, 650.7099878, 19014.3274, 1000]
    - [learner_rollouts, 407.4753119, 14812.18134, 1000]
    - [learner_rollouts, 1195.017685, 43851.91351, 1000]
    - [learner_rollouts, 637.6828341, 15393.96962, 1000]
    - [learner_rollouts, 816.8194263, 22020.14454, 1000]
    - [learner_rollouts, 1471.95344, 47242.37532, 1000]
    - [learner_rollouts, 1369.697309, 46440.04523, 1000]
    - [learner_rollouts, 612.6897762, 33542.26548, 1000]
    - [learner_rollouts, 1385.078544, 46160.48475, 1000]
    - [learner_rollouts, 1451.367692, 47401.80408, 1000]
    - [learner_rollouts, 1260.027002, 38390.23526, 1000]
    - [learner_rollouts, 1042.300947, 33018.06794, 1000]
    - [learner_rollouts, 1339.003923, 45273.41596, 1000]
    - [learner_rollouts, 1174.230522, 40517.85152, 1000]
    - [learner_rollouts, 1638.980793, 49180.47328, 1000]
    - [learner_rollouts, 1462.357064, 46981.01904, 1000]
    - [learner_rollouts, 1484.38354, 46875.03784, 1000]
    - [learner_rollouts, 1019.715443, 41466.93829, 1000]
    - [learner_rollouts, 777.8160782, 21801.31557, 1000]
    - [learner_rollouts, 624.6538441, 37797.43557, 1000]
    - [learner_rollouts, 615.2812194, 15100.73027, 1000]
    - [learner_rollouts, 692.4432819, 15086.45265, 1000]
    - [learner_rollouts, 199.0440879, 17782.09949, 1000]
    - [learner_rollouts, 252.0115635, 13952.47744, 1000]
    - [learner_rollouts, 1388.723479, 45743.41662, 1000]
    - [learner_rollouts, 533.5177021, 17039.32052, 1000]
    - [learner_rollouts, 1010.215229, 33499.49415, 1000]
    - [learner_rollouts, 621.351433, 10327.64903, 1000]
    - [learner_rollouts, 1470.910437, 47881.61214, 1000]
    - [learner_rollouts, 1497.823624, 47427.12296, 1000]
    - [learner_rollouts, 936.4075531, 31670.40547, 1000]
    - [learner_rollouts, 135.4639446, 16014.01196, 1000]
    - [learner_rollouts, 373.5465234, 17437.97113, 1000]
    - [learner_rollouts, 1373.963567, 46106.54454, 1000]
    - [learner_rollouts, 538.112849, 26568.55435, 1000]
    - [learner_rollouts, 512.0463703, 16277.26556, 1000]
    - [learner_rollouts, 856.8700739, 13578.15331, 1000]
    - [learner_rollouts, 563.266599, 22807.51542, 1000]
    - [learner_rollouts, 1200.821781, 43393.58628, 1000]
    - [learner_rollouts, 1393.044268, 46409.30448, 1000]
    - [learner_rollouts, 1282.93272, 44804.74275, 1000]
    - [learner_rollouts, 636.4806433, 14445.15093, 1000]
    - [learner_rollouts, 1345.771516, 46400.24455, 1000]
    - [learner_rollouts, 1339.704085, 45473.10477, 1000]
    - [learner_rollouts, 1369.067788, 46204.44344, 1000]
    - [learner_rollouts, 810.9765975, 30324.23445, 1000]
    - [learner_rollouts, 776.5490496, 24026.84254, 1000]
    - [learner_rollouts, 488.0098727, 11895.12639, 1000]
    - [learner_rollouts, 1036.33585, 44484.97921, 1000]
wasserstein:
  w1: 1.43683093
  w2: 1.472656657
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 47.0977121

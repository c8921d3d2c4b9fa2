# treward evaluate --reward runs/ant_standard_induction_trajectory_action_penalty_2/reward.yaml --policy runs/ant_standard_induction_trajectory_action_penalty_2/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -5.374*ankle_3_vel + 0.5736*ankle_4_vel - 213*ankle_3_vel^2 + 90.33*ankle_3_vel*ankle_4_vel - 30.28*ankle_3_vel^2*ankle_4_vel - 8.824*ankle_1 + 0.08182*torso_vz + 0.212*torso_wx + 8.802*ankle_1*torso_vz + 5.566*ankle_1*torso_wx + 142.4*torso_vz*torso_wx + 413.4*ankle_1*torso_vz*torso_wx + 123.6*torso_z + 0.006662*torso_z*torso_vz + 0.6888*torso_z*torso_wx + 398.8*torso_z*torso_vz*torso_wx + 0.8141*hip_2 + 162*torso_vx - 7.923*hip_2*torso_vx - 12.2*torso_z*ankle_4_vel - 3.562*torso_qz^2*hip_4 + 12.17*torso_qz^2*hip_2 - 8.024*torso_qz*hip_2*ankle_4 + 17*torso_qz*ankle_1*hip_2 - 11.74*torso_qz*ankle_2_vel^2 - 265*ankle_4*ankle_2_vel^2 - 1.794*torso_qw*hip_2*ankle_4 + 0.6434*torso_qw*hip_2*ankle_3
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
  policy_file: runs/ant_standard_induction_trajectory_action_penalty_2/policy.bin
  pooled:
    episodes: 5
    return_mean: 265.0191313
    return_std: 126.8970621
    mean_x_velocity: 0.4819543912
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 265.0191313
        return_std: 126.8970621
        mean_x_velocity: 0.4819543912
        mean_length: 1000
        returns: [260.1678611, 318.866637, 213.332629, 72.8234165, 459.9051128]
        x_velocities: [0.4036320633, 0.609967653, 0.4877692704, 0.1176742955, 0.7907286738]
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
return_ratio: 0.06491386479
learned_return_gap: 44687.23148
correlation:
  pearson: 0.9307812605
  pearson_without_learner: 0.992192447
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 111635.6818, 1000]
    - [expert_policy_rollouts, 4069.085201, 104318.5843, 1000]
    - [expert_policy_rollouts, 4466.268593, 107148.7102, 1000]
    - [expert_policy_rollouts, 4616.9704, 112601.5188, 1000]
    - [expert_policy_rollouts, 4462.268195, 107785.3761, 1000]
    - [expert_policy_rollouts, 4257.440553, 106209.7937, 1000]
    - [expert_policy_rollouts, 4619.037987, 111372.4624, 1000]
    - [expert_policy_rollouts, 4612.49619, 111331.842, 1000]
    - [expert_policy_rollouts, 4530.145487, 110082.9486, 1000]
    - [expert_policy_rollouts, 4289.379547, 106475.4772, 1000]
    - [expert_policy_rollouts, 4484.455314, 108683.4209, 1000]
    - [expert_policy_rollouts, 4718.360772, 112009.625, 1000]
    - [expert_policy_rollouts, 1652.869029, 46666.13515, 1000]
    - [expert_policy_rollouts, 4364.07619, 108342.4467, 1000]
    - [expert_policy_rollouts, 4312.233515, 108097.938, 1000]
    - [expert_policy_rollouts, 4344.440161, 107482.21, 1000]
    - [expert_policy_rollouts, 4411.372583, 108641.9792, 1000]
    - [expert_policy_rollouts, 4643.455105, 111271.5573, 1000]
    - [expert_policy_rollouts, 4459.851667, 109134.0539, 1000]
    - [expert_policy_rollouts, 4601.949527, 108908.1896, 1000]
    - [expert_policy_rollouts, 4441.343103, 106119.199, 1000]
    - [expert_policy_rollouts, 1277.101644, 35695.02966, 1000]
    - [expert_policy_rollouts, 4156.022265, 105041.8919, 1000]
    - [expert_policy_rollouts, 3389.34695, 83768.6254, 1000]
    - [expert_policy_rollouts, 4432.937146, 108424.7059, 1000]
    - [expert_policy_rollouts, 4652.391334, 110394.0491, 1000]
    - [expert_policy_rollouts, 1010.821529, 31085.55751, 1000]
    - [expert_policy_rollouts, 4433.250959, 107734.1776, 1000]
    - [expert_policy_rollouts, 4094.084297, 103543.2213, 1000]
    - [expert_policy_rollouts, 444.3483421, 36775.58841, 1000]
    - [expert_policy_rollouts, 4540.199873, 110303.7924, 1000]
    - [expert_policy_rollouts, 4416.78171, 106857.4747, 1000]
    - [expert_policy_rollouts, 4461.865316, 109189.2697, 1000]
    - [expert_policy_rollouts, 4540.590248, 109974.9052, 1000]
    - [expert_policy_rollouts, 4449.174856, 109133.0011, 1000]
    - [expert_policy_rollouts, 4448.870466, 108919.2768, 1000]
    - [expert_policy_rollouts, 4274.71491, 106159.0725, 1000]
    - [expert_policy_rollouts, 4430.16955, 108893.2339, 1000]
    - [expert_policy_rollouts, 4200.811188, 104460.7433, 1000]
    - [expert_policy_rollouts, 4451.323994, 109328.3797, 1000]
    - [expert_policy_rollouts, 4276.818287, 107274.1892, 1000]
    - [expert_policy_rollouts, 4401.359936, 107252.6455, 1000]
    - [expert_policy_rollouts, 4199.009764, 104596.0266, 1000]
    - [expert_policy_rollouts, 4623.23815, 110477.4418, 1000]
    - [expert_policy_rollouts, 4536.825867, 109797.9686, 1000]
    - [expert_policy_rollouts, 4462.352222, 108221.0359, 1000]
    - [expert_policy_rollouts, 4524.842645, 107992.8979, 1000]
    - [expert_policy_rollouts, 4264.799302, 105428.9001, 1000]
    - [expert_policy_rollouts, 2949.879662, 73574.2123, 1000]
    - [expert_policy_rollouts, 4414.216822, 108662.9544, 1000]
    - [non_expert_demos, 560.291428, 43962.45063, 1000]
    - [non_expert_demos, 851.0480317, 44261.63028, 1000]
    - [non_expert_demos, 295.8808268, 45847.17975, 1000]
    - [non_expert_demos, 841.5335258, 44136.71702, 1000]
    - [non_expert_demos, 851.8970256, 44269.43194, 1000]
    - [non_expert_demos, 852.7809493, 44341.79369, 1000]
    - [non_expert_demos, 451.744037, 45221.57363, 1000]
    - [non_expert_demos, 824.6002671, 44333.11099, 1000]
    - [non_expert_demos, 842.6573053, 44380.4682, 1000]
    - [non_expert_demos, 825.3701471, 44396.63581, 1000]
    - [non_expert_demos, 839.8825528, 44482.60217, 1000]
    - [non_expert_demos, 813.6113791, 44359.81417, 1000]
    - [non_expert_demos, 829.7060302, 44290.65355, 1000]
    - [non_expert_demos, 846.6551972, 44279.76209, 1000]
    - [non_expert_demos, 817.6618984, 44149.06267, 1000]
    - [non_expert_demos, 845.9031692, 44465.93137, 1000]
    - [non_expert_demos, 845.2692949, 44014.26774, 1000]
    - [non_expert_demos, 821.2874739, 44392.6087, 1000]
    - [non_expert_demos, 829.1927565, 44088.53524, 1000]
    - [non_expert_demos, 845.245289, 44233.56867, 1000]
    - [learner_rollouts, 127.4290089, 34394.61238, 1000]
    - [learner_rollouts, 526.0480856, 64873.15772, 1000]
    - [learner_rollouts, -84.07177576, 54743.44599, 1000]
    - [learner_rollouts, 240.1051211, 59113.31003, 1000]
    - [learner_rollouts, 367.3126767, 60992.17839, 1000]
    - [learner_rollouts, 342.6006397, 62627.17892, 1000]
    - [learner_rollouts, 368.4114857, 59486.62841, 1000]
    - [learner_rollouts, 196.7406034, 53303.29512, 1000]
    - [learner_rollouts, 501.718642, 65420.14466, 1000]
    - [learner_rollouts, 392.6623762, 62425.42848, 1000]
    - [learner_rollouts, -56.79911153, 34105.05172, 1000]
    - [learner_rollouts, 396.7879166, 60855.18694, 1000]
    - [learner_rollouts, 484.6296031, 64565.21404, 1000]
    - [learner_rollouts, 265.7117625, 58581.38924, 1000]
    - [learner_rollouts, 207.7974695, 57520.29388, 1000]
    - [learner_rollouts, 336.9232206, 61195.29435, 1000]
    - [learner_rollouts, 350.6157299, 61504.31651, 1000]
    - [learner_rollouts, 372.5795273, 60504.13435, 1000]
    - [learner_rollouts, 273.3124986, 56845.01588, 1000]
    - [learner_rollouts, 233.0200805, 58984.00168, 1000]
    - [learner_rollouts, 173.2092163, 55370.69402, 1000]
    - [learner_rollouts, 418.7009946, 62025.91132, 1000]
    - [learner_rollouts, 332.1723612, 60490.53032, 1000]
    - [learner_rollouts, 369.7333562, 61323.23387, 1000]
    - [learner_rollouts, 287.1653178, 60287.21316, 1000]
    - [learner_rollouts, 270.2471815, 60041.0722, 1000]
    - [learner_rollouts, 115.3157752, 54821.88325, 1000]
    - [learner_rollouts, 234.8559597, 58280.94584, 1000]
    - [learner_rollouts, 229.0102708, 59735.21664, 1000]
    - [learner_rollouts, 315.5476848, 59322.89032, 1000]
    - [learner_rollouts, 127.0317243, 57986.92514, 1000]
    - [learner_rollouts, 253.1014187, 60943.66478, 1000]
    - [learner_rollouts, 309.170723, 60517.95629, 1000]
    - [learner_rollouts, 345.3506887, 58456.74279, 1000]
    - [learner_rollouts, 364.9404338, 61116.3578, 1000]
    - [learner_rollouts, 346.3767222, 59240.83544, 1000]
    - [learner_rollouts, 253.9882636, 46146.85247, 1000]
    - [learner_rollouts, 358.4873177, 53116.90292, 1000]
    - [learner_rollouts, 517.7919321, 64424.90096, 1000]
    - [learner_rollouts, 325.4411314, 47252.87598, 1000]
    - [learner_rollouts, 241.5905247, 59288.259, 1000]
    - [learner_rollouts, 339.9400952, 61224.97081, 1000]
    - [learner_rollouts, 334.4777826, 61157.72568, 1000]
    - [learner_rollouts, 249.3923212, 60780.98242, 1000]
    - [learner_rollouts, 385.3564532, 62065.11677, 1000]
    - [learner_rollouts, 269.4696138, 60175.6095, 1000]
    - [learner_rollouts, 249.6377461, 58002.73225, 1000]
    - [learner_rollouts, 378.9176985, 62551.59598, 1000]
    - [learner_rollouts, 420.0688522, 62340.78494, 1000]
    - [learner_rollouts, 43.53501544, 57788.6502, 1000]
    - [learner_rollouts, 68.19133654, 27484.81001, 1000]
    - [learner_rollouts, 81.88128775, 34395.33482, 1000]
    - [learner_rollouts, 50.73866295, 56683.20366, 1000]
    - [learner_rollouts, 147.316071, 59837.84626, 1000]
    - [learner_rollouts, 164.4304193, 44419.49985, 1000]
    - [learner_rollouts, 269.231228, 60463.35898, 1000]
    - [learner_rollouts, 279.0946807, 60598.79655, 1000]
    - [learner_rollouts, 216.4817842, 59896.9976, 1000]
    - [learner_rollouts, 286.2353266, 60103.3268, 1000]
    - [learner_rollouts, 292.738876, 60953.17782, 1000]
    - [learner_rollouts, 320.2805703, 61868.34807, 1000]
    - [learner_rollouts, 231.3935899, 57439.64412, 1000]
    - [learner_rollouts, 387.7026183, 61867.2197, 1000]
    - [learner_rollouts, 186.6851996, 58615.42184, 1000]
    - [learner_rollouts, 340.3699173, 24865.18685, 1000]
    - [learner_rollouts, 191.1766379, 55262.74822, 1000]
    - [learner_rollouts, -8.250477154, 40869.91165, 1000]
    - [learner_rollouts, 215.2592005, 53686.61913, 1000]
    - [learner_rollouts, 618.1739779, 65541.15524, 1000]
    - [learner_rollouts, 134.492606, 56863.84594, 1000]
    - [learner_rollouts, 207.5146477, 58758.11344, 1000]
    - [learner_rollouts, 305.5698427, 61699.53213, 1000]
    - [learner_rollouts, 136.3012302, 55967.32717, 1000]
    - [learner_rollouts, -163.5797549, 36254.80979, 1000]
    - [learner_rollouts, 441.6473398, 64402.99615, 1000]
    - [learner_rollouts, 183.6992448, 56333.82803, 1000]
    - [learner_rollouts, 428.1156162, 63537.3004, 1000]
    - [learner_rollouts, 166.291258, 58397.47614, 1000]
    - [learner_rollouts, 269.7379123, 61181.20621, 1000]
    - [learner_rollouts, 262.1330442, 56164.59711, 1000]
wasserstein:
  w1: 1.601242295
  w2: 1.612066678
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 45.49589758

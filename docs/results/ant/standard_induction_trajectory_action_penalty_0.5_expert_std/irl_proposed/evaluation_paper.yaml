# treward evaluate --reward runs/ant_standard_induction_trajectory_action_penalty_0.5_expert_std/reward.yaml --policy runs/ant_standard_induction_trajectory_action_penalty_0.5_expert_std/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -2.84*ankle_3_vel + 0.454*ankle_4_vel - 207.2*ankle_3_vel^2 + 47.16*ankle_3_vel*ankle_4_vel - 59.46*ankle_3_vel^2*ankle_4_vel - 14.67*ankle_1 + 0.07348*torso_vz + 0.7457*torso_wx + 11.13*ankle_1*torso_vz + 14.77*ankle_1*torso_wx + 157.7*torso_vz*torso_wx + 485.8*ankle_1*torso_vz*torso_wx + 96.58*torso_z + 0.02758*torso_z*torso_vz + 3.13*torso_z*torso_wx + 456.1*torso_z*torso_vz*torso_wx + 0.164*hip_2 + 163.6*torso_vx - 8.02*hip_2*torso_vx - 12.82*torso_z*ankle_4_vel + 14.31*torso_qz*hip_2*ankle_4 + 9.564*torso_qw*hip_2*ankle_4 - 92.18*torso_qy*ankle_1_vel*ankle_2_vel - 2.417*torso_qy*ankle_2_vel^2 + 22.34*torso_qz*hip_4*ankle_4 - 11.23*torso_qz*ankle_1*hip_2 + 49.77*ankle_4*hip_1_vel*ankle_2_vel - 194.1*ankle_4*ankle_2_vel^2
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
  policy_file: runs/ant_standard_induction_trajectory_action_penalty_0.5_expert_std/policy.bin
  pooled:
    episodes: 5
    return_mean: 847.1128063
    return_std: 24.34198157
    mean_x_velocity: 0.0005738841842
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 847.1128063
        return_std: 24.34198157
        mean_x_velocity: 0.0005738841842
        mean_length: 1000
        returns: [837.0096193, 804.9005056, 855.0075917, 873.1819521, 865.4643627]
        x_velocities: [0.0046597181, -0.004908347995, 0.0109820375, 2.93495345e-05, -0.007893336218]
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
return_ratio: 0.2074920626
learned_return_gap: 54875.72204
correlation:
  pearson: 0.9946437802
  pearson_without_learner: 0.9951452932
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 100739.467, 1000]
    - [expert_policy_rollouts, 4069.085201, 92992.51158, 1000]
    - [expert_policy_rollouts, 4466.268593, 96113.71173, 1000]
    - [expert_policy_rollouts, 4616.9704, 101614.4273, 1000]
    - [expert_policy_rollouts, 4462.268195, 96600.39465, 1000]
    - [expert_policy_rollouts, 4257.440553, 95251.4068, 1000]
    - [expert_policy_rollouts, 4619.037987, 100570.4932, 1000]
    - [expert_policy_rollouts, 4612.49619, 100410.4782, 1000]
    - [expert_policy_rollouts, 4530.145487, 99183.80001, 1000]
    - [expert_policy_rollouts, 4289.379547, 95418.651, 1000]
    - [expert_policy_rollouts, 4484.455314, 97670.08185, 1000]
    - [expert_policy_rollouts, 4718.360772, 101047.1103, 1000]
    - [expert_policy_rollouts, 1652.869029, 38159.51155, 1000]
    - [expert_policy_rollouts, 4364.07619, 97436.82396, 1000]
    - [expert_policy_rollouts, 4312.233515, 97080.61919, 1000]
    - [expert_policy_rollouts, 4344.440161, 96126.43093, 1000]
    - [expert_policy_rollouts, 4411.372583, 97709.69059, 1000]
    - [expert_policy_rollouts, 4643.455105, 100212.8154, 1000]
    - [expert_policy_rollouts, 4459.851667, 97966.69078, 1000]
    - [expert_policy_rollouts, 4601.949527, 97870.59263, 1000]
    - [expert_policy_rollouts, 4441.343103, 95112.89455, 1000]
    - [expert_policy_rollouts, 1277.101644, 27814.62506, 1000]
    - [expert_policy_rollouts, 4156.022265, 93967.39535, 1000]
    - [expert_policy_rollouts, 3389.34695, 73467.15031, 1000]
    - [expert_policy_rollouts, 4432.937146, 97436.45264, 1000]
    - [expert_policy_rollouts, 4652.391334, 99454.9076, 1000]
    - [expert_policy_rollouts, 1010.821529, 23787.57285, 1000]
    - [expert_policy_rollouts, 4433.250959, 96617.24233, 1000]
    - [expert_policy_rollouts, 4094.084297, 92215.22625, 1000]
    - [expert_policy_rollouts, 444.3483421, 29366.73486, 1000]
    - [expert_policy_rollouts, 4540.199873, 99313.26632, 1000]
    - [expert_policy_rollouts, 4416.78171, 95735.68577, 1000]
    - [expert_policy_rollouts, 4461.865316, 98114.6761, 1000]
    - [expert_policy_rollouts, 4540.590248, 98978.97137, 1000]
    - [expert_policy_rollouts, 4449.174856, 98192.89462, 1000]
    - [expert_policy_rollouts, 4448.870466, 97913.23374, 1000]
    - [expert_policy_rollouts, 4274.71491, 95029.66265, 1000]
    - [expert_policy_rollouts, 4430.16955, 97802.68814, 1000]
    - [expert_policy_rollouts, 4200.811188, 93258.10599, 1000]
    - [expert_policy_rollouts, 4451.323994, 98262.10324, 1000]
    - [expert_policy_rollouts, 4276.818287, 96173.73972, 1000]
    - [expert_policy_rollouts, 4401.359936, 96288.97496, 1000]
    - [expert_policy_rollouts, 4199.009764, 93668.70711, 1000]
    - [expert_policy_rollouts, 4623.23815, 99543.08791, 1000]
    - [expert_policy_rollouts, 4536.825867, 98939.7902, 1000]
    - [expert_policy_rollouts, 4462.352222, 97202.99936, 1000]
    - [expert_policy_rollouts, 4524.842645, 96907.53245, 1000]
    - [expert_policy_rollouts, 4264.799302, 94264.51388, 1000]
    - [expert_policy_rollouts, 2949.879662, 63898.71249, 1000]
    - [expert_policy_rollouts, 4414.216822, 97813.43404, 1000]
    - [non_expert_demos, 560.291428, 29914.85087, 1000]
    - [non_expert_demos, 851.0480317, 32425.92919, 1000]
    - [non_expert_demos, 295.8808268, 31232.49084, 1000]
    - [non_expert_demos, 841.5335258, 32628.73362, 1000]
    - [non_expert_demos, 851.8970256, 33390.86339, 1000]
    - [non_expert_demos, 852.7809493, 32671.41582, 1000]
    - [non_expert_demos, 451.744037, 31436.99647, 1000]
    - [non_expert_demos, 824.6002671, 33403.49131, 1000]
    - [non_expert_demos, 842.6573053, 32485.54926, 1000]
    - [non_expert_demos, 825.3701471, 33849.04588, 1000]
    - [non_expert_demos, 839.8825528, 33806.48848, 1000]
    - [non_expert_demos, 813.6113791, 33871.15095, 1000]
    - [non_expert_demos, 829.7060302, 33618.70977, 1000]
    - [non_expert_demos, 846.6551972, 32500.81438, 1000]
    - [non_expert_demos, 817.6618984, 32987.8513, 1000]
    - [non_expert_demos, 845.9031692, 33708.21166, 1000]
    - [non_expert_demos, 845.2692949, 32521.69414, 1000]
    - [non_expert_demos, 821.2874739, 31601.81269, 1000]
    - [non_expert_demos, 829.1927565, 33238.65985, 1000]
    - [non_expert_demos, 845.245289, 32672.81467, 1000]
    - [learner_rollouts, 700.8904483, 34435.61833, 1000]
    - [learner_rollouts, 594.4964068, 34658.22254, 1000]
    - [learner_rollouts, 866.5497863, 33528.58228, 1000]
    - [learner_rollouts, 863.1741435, 33425.35455, 1000]
    - [learner_rollouts, 862.6838491, 33445.95291, 1000]
    - [learner_rollouts, 801.5387951, 33886.71452, 1000]
    - [learner_rollouts, 870.5281105, 34064.38915, 1000]
    - [learner_rollouts, 872.206632, 34044.55356, 1000]
    - [learner_rollouts, 812.217214, 37969.80664, 1000]
    - [learner_rollouts, 857.25705, 33461.58429, 1000]
    - [learner_rollouts, 852.5060848, 33424.49062, 1000]
    - [learner_rollouts, 867.485843, 34029.18597, 1000]
    - [learner_rollouts, 858.6339257, 33488.95175, 1000]
    - [learner_rollouts, 874.0162814, 33761.53903, 1000]
    - [learner_rollouts, -32.57931818, 29066.64137, 1000]
    - [learner_rollouts, 847.2722646, 37150.63801, 1000]
    - [learner_rollouts, 638.0149077, 35078.14082, 1000]
    - [learner_rollouts, 256.6781992, 14042.98782, 1000]
    - [learner_rollouts, 863.9373547, 33925.18367, 1000]
    - [learner_rollouts, 868.9665546, 33785.09137, 1000]
    - [learner_rollouts, 784.3381424, 34727.34615, 1000]
    - [learner_rollouts, 859.6632511, 33588.79146, 1000]
    - [learner_rollouts, 872.949766, 33730.79734, 1000]
    - [learner_rollouts, 842.2172423, 36529.88163, 1000]
    - [learner_rollouts, 875.4119908, 34136.37671, 1000]
    - [learner_rollouts, 871.9429404, 34147.7465, 1000]
    - [learner_rollouts, 837.6309463, 36988.55848, 1000]
    - [learner_rollouts, 863.6881399, 33412.98546, 1000]
    - [learner_rollouts, 858.1576799, 33609.70283, 1000]
    - [learner_rollouts, 870.9810075, 34055.74201, 1000]
    - [learner_rollouts, 794.1292711, 25225.11686, 1000]
    - [learner_rollouts, 874.7565105, 33776.01627, 1000]
    - [learner_rollouts, 761.2827995, 34398.75024, 1000]
    - [learner_rollouts, 859.8540797, 33661.36454, 1000]
    - [learner_rollouts, 787.5147775, 25970.09971, 1000]
    - [learner_rollouts, 876.0636768, 33825.36074, 1000]
    - [learner_rollouts, 643.2574103, 34953.67961, 1000]
    - [learner_rollouts, 863.9909106, 33822.37705, 1000]
    - [learner_rollouts, 779.1362835, 33432.9359, 1000]
    - [learner_rollouts, 867.3495187, 33734.19526, 1000]
    - [learner_rollouts, 869.5989441, 33864.86044, 1000]
    - [learner_rollouts, 784.7930955, 25258.45298, 1000]
    - [learner_rollouts, 871.336014, 33842.16821, 1000]
    - [learner_rollouts, 867.266004, 33902.80259, 1000]
    - [learner_rollouts, 869.7216251, 33879.87438, 1000]
    - [learner_rollouts, 291.0572033, 31461.12123, 1000]
    - [learner_rollouts, 872.1938598, 33832.26238, 1000]
    - [learner_rollouts, 868.2016878, 33977.36103, 1000]
    - [learner_rollouts, 859.7067164, 33486.98354, 1000]
    - [learner_rollouts, 857.5215878, 36502.09114, 1000]
    - [learner_rollouts, 864.524398, 33489.44051, 1000]
    - [learner_rollouts, 827.9958023, 37226.25958, 1000]
    - [learner_rollouts, 871.3640312, 33998.77631, 1000]
    - [learner_rollouts, 875.2949336, 33992.99291, 1000]
    - [learner_rollouts, 856.7944467, 33839.28939, 1000]
    - [learner_rollouts, 860.4792417, 33376.12164, 1000]
    - [learner_rollouts, 871.0310312, 33835.99435, 1000]
    - [learner_rollouts, 834.2307622, 36808.573, 1000]
    - [learner_rollouts, 866.5707428, 33606.91432, 1000]
    - [learner_rollouts, 612.9474404, 35280.34532, 1000]
    - [learner_rollouts, 828.1167082, 37346.28074, 1000]
    - [learner_rollouts, 855.5704682, 33871.26622, 1000]
    - [learner_rollouts, 860.6613838, 33486.24724, 1000]
    - [learner_rollouts, 859.483782, 33838.53805, 1000]
    - [learner_rollouts, 859.1556969, 33301.61697, 1000]
    - [learner_rollouts, 871.0941172, 33677.60944, 1000]
    - [learner_rollouts, 872.513682, 33979.66725, 1000]
    - [learner_rollouts, 869.5456091, 33607.52008, 1000]
    - [learner_rollouts, 838.6638406, 36942.90683, 1000]
    - [learner_rollouts, 874.2181089, 33929.29727, 1000]
    - [learner_rollouts, 872.1888623, 33772.35705, 1000]
    - [learner_rollouts, 831.290868, 37184.31072, 1000]
    - [learner_rollouts, 720.7638362, 33267.6014, 1000]
    - [learner_rollouts, 817.4450783, 34181.00226, 1000]
    - [learner_rollouts, 873.5147816, 34159.98198, 1000]
    - [learner_rollouts, 752.106751, 34049.3543, 1000]
    - [learner_rollouts, 363.4821908, 29505.52769, 1000]
    - [learner_rollouts, 871.7786168, 33915.5544, 1000]
    - [learner_rollouts, 872.5790723, 34127.86584, 1000]
    - [learner_rollouts, 868.5680406, 33702.59478, 1000]
wasserstein:
  w1: 1.110871051
  w2: 1.135265414
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 50.90256553

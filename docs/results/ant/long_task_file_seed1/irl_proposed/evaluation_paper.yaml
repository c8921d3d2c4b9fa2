# treward evaluate --reward runs/ant_long_ext_task_file_seed1/reward.yaml --policy runs/ant_long_ext_task_file_seed1/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -7.478*ankle_3_vel + 0.9615*ankle_4_vel - 382.7*ankle_3_vel^2 + 211.3*ankle_3_vel*ankle_4_vel - 75.28*ankle_3_vel^2*ankle_4_vel - 20.63*ankle_1 + 0.01857*torso_vz + 1.239*torso_wx - 9.576*ankle_1*torso_vz - 45.09*ankle_1*torso_wx + 69.05*torso_vz*torso_wx - 59.74*ankle_1*torso_vz*torso_wx + 14.45*torso_z - 0.3564*torso_z*torso_vz - 0.4824*torso_z*torso_wx + 57.74*torso_z*torso_vz*torso_wx - 2.812*hip_2 + 203.6*torso_vx - 15.79*hip_2*torso_vx - 17.74*torso_z*ankle_4_vel + 17.68*torso_qw*hip_4*ankle_4 - 12.78*torso_qw*hip_2*ankle_4 + 96.62*torso_qz*ankle_2_vel*ankle_3_vel + 445.4*torso_qz*ankle_2_vel^2 + 15.19*hip_2*ankle_4*ankle_2_vel - 12.09*hip_2*ankle_3*ankle_2_vel + 80.15*ankle_2_vel^3 - 51.67*ankle_1_vel*ankle_2_vel^2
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
  policy_file: runs/ant_long_ext_task_file_seed1/policy.bin
  pooled:
    episodes: 5
    return_mean: 3506.139051
    return_std: 268.7904759
    mean_x_velocity: 3.130285874
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 3506.139051
        return_std: 268.7904759
        mean_x_velocity: 3.130285874
        mean_length: 1000
        returns: [3594.622914, 3042.17872, 3429.773864, 3609.094573, 3855.025186]
        x_velocities: [3.18619625, 2.719012017, 3.057840518, 3.228552567, 3.459828016]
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
return_ratio: 0.8587947414
learned_return_gap: 18614.93282
correlation:
  pearson: 0.9217995316
  pearson_without_learner: 0.9911875522
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 80607.05599, 1000]
    - [expert_policy_rollouts, 4069.085201, 70292.629, 1000]
    - [expert_policy_rollouts, 4466.268593, 77342.67702, 1000]
    - [expert_policy_rollouts, 4616.9704, 80677.77191, 1000]
    - [expert_policy_rollouts, 4462.268195, 76749.62501, 1000]
    - [expert_policy_rollouts, 4257.440553, 74097.76885, 1000]
    - [expert_policy_rollouts, 4619.037987, 80048.74308, 1000]
    - [expert_policy_rollouts, 4612.49619, 79801.03745, 1000]
    - [expert_policy_rollouts, 4530.145487, 78607.11023, 1000]
    - [expert_policy_rollouts, 4289.379547, 74181.13448, 1000]
    - [expert_policy_rollouts, 4484.455314, 78082.59289, 1000]
    - [expert_policy_rollouts, 4718.360772, 81906.9817, 1000]
    - [expert_policy_rollouts, 1652.869029, 18802.9351, 1000]
    - [expert_policy_rollouts, 4364.07619, 75379.69154, 1000]
    - [expert_policy_rollouts, 4312.233515, 75338.2597, 1000]
    - [expert_policy_rollouts, 4344.440161, 75259.27506, 1000]
    - [expert_policy_rollouts, 4411.372583, 76691.56056, 1000]
    - [expert_policy_rollouts, 4643.455105, 80515.60031, 1000]
    - [expert_policy_rollouts, 4459.851667, 77493.42545, 1000]
    - [expert_policy_rollouts, 4601.949527, 79155.8091, 1000]
    - [expert_policy_rollouts, 4441.343103, 76582.62949, 1000]
    - [expert_policy_rollouts, 1277.101644, 9311.454688, 1000]
    - [expert_policy_rollouts, 4156.022265, 72494.15003, 1000]
    - [expert_policy_rollouts, 3389.34695, 53009.06737, 1000]
    - [expert_policy_rollouts, 4432.937146, 77221.21202, 1000]
    - [expert_policy_rollouts, 4652.391334, 80433.10922, 1000]
    - [expert_policy_rollouts, 1010.821529, 4836.210464, 1000]
    - [expert_policy_rollouts, 4433.250959, 76807.39814, 1000]
    - [expert_policy_rollouts, 4094.084297, 70881.54964, 1000]
    - [expert_policy_rollouts, 444.3483421, 11830.94163, 1000]
    - [expert_policy_rollouts, 4540.199873, 78584.13933, 1000]
    - [expert_policy_rollouts, 4416.78171, 76300.46242, 1000]
    - [expert_policy_rollouts, 4461.865316, 77545.84882, 1000]
    - [expert_policy_rollouts, 4540.590248, 78198.51644, 1000]
    - [expert_policy_rollouts, 4449.174856, 78049.85827, 1000]
    - [expert_policy_rollouts, 4448.870466, 76948.95388, 1000]
    - [expert_policy_rollouts, 4274.71491, 74064.71459, 1000]
    - [expert_policy_rollouts, 4430.16955, 76665.43651, 1000]
    - [expert_policy_rollouts, 4200.811188, 72961.17076, 1000]
    - [expert_policy_rollouts, 4451.323994, 77205.33535, 1000]
    - [expert_policy_rollouts, 4276.818287, 74376.70401, 1000]
    - [expert_policy_rollouts, 4401.359936, 76316.2774, 1000]
    - [expert_policy_rollouts, 4199.009764, 73563.57052, 1000]
    - [expert_policy_rollouts, 4623.23815, 80221.44895, 1000]
    - [expert_policy_rollouts, 4536.825867, 78526.44944, 1000]
    - [expert_policy_rollouts, 4462.352222, 77312.91842, 1000]
    - [expert_policy_rollouts, 4524.842645, 78106.2791, 1000]
    - [expert_policy_rollouts, 4264.799302, 73117.80519, 1000]
    - [expert_policy_rollouts, 2949.879662, 44653.52781, 1000]
    - [expert_policy_rollouts, 4414.216822, 76462.89551, 1000]
    - [non_expert_demos, 560.291428, -7546.683835, 1000]
    - [non_expert_demos, 851.0480317, -14579.37519, 1000]
    - [non_expert_demos, 295.8808268, -7638.711827, 1000]
    - [non_expert_demos, 841.5335258, -14632.21938, 1000]
    - [non_expert_demos, 851.8970256, -14328.63453, 1000]
    - [non_expert_demos, 852.7809493, -14519.13418, 1000]
    - [non_expert_demos, 451.744037, -8011.571918, 1000]
    - [non_expert_demos, 824.6002671, -13849.68629, 1000]
    - [non_expert_demos, 842.6573053, -14360.75132, 1000]
    - [non_expert_demos, 825.3701471, -14103.57976, 1000]
    - [non_expert_demos, 839.8825528, -14037.14882, 1000]
    - [non_expert_demos, 813.6113791, -14217.53136, 1000]
    - [non_expert_demos, 829.7060302, -14391.71621, 1000]
    - [non_expert_demos, 846.6551972, -14673.13772, 1000]
    - [non_expert_demos, 817.6618984, -14264.86728, 1000]
    - [non_expert_demos, 845.9031692, -14067.16323, 1000]
    - [non_expert_demos, 845.2692949, -14761.80561, 1000]
    - [non_expert_demos, 821.2874739, -14689.86354, 1000]
    - [non_expert_demos, 829.1927565, -14514.09645, 1000]
    - [non_expert_demos, 845.245289, -14499.15011, 1000]
    - [learner_rollouts, 3601.295698, 54090.72711, 1000]
    - [learner_rollouts, 3671.888531, 55210.76615, 1000]
    - [learner_rollouts, 3773.412272, 56313.71831, 1000]
    - [learner_rollouts, 3804.416443, 56316.78749, 1000]
    - [learner_rollouts, 3246.188778, 52040.49029, 1000]
    - [learner_rollouts, 3712.217006, 55462.04837, 1000]
    - [learner_rollouts, 962.7536393, 5856.182614, 1000]
    - [learner_rollouts, 3524.846685, 53171.42387, 1000]
    - [learner_rollouts, 3610.469946, 53639.15938, 1000]
    - [learner_rollouts, -117.3433534, 61660.05462, 1000]
    - [learner_rollouts, -410.5525803, 55894.05925, 1000]
    - [learner_rollouts, 3479.516997, 51838.04637, 1000]
    - [learner_rollouts, 3666.792058, 54511.80923, 1000]
    - [learner_rollouts, 2206.741407, 30069.25225, 1000]
    - [learner_rollouts, 342.3952589, -3849.55077, 1000]
    - [learner_rollouts, 3583.637461, 53926.99041, 1000]
    - [learner_rollouts, 3594.196242, 53258.61054, 1000]
    - [learner_rollouts, 3573.681108, 52773.54908, 1000]
    - [learner_rollouts, 3615.544363, 53776.31985, 1000]
    - [learner_rollouts, 2650.371482, 37110.85998, 1000]
    - [learner_rollouts, 3208.277377, 47269.8729, 1000]
    - [learner_rollouts, 1063.020737, 19828.80148, 1000]
    - [learner_rollouts, 1026.486413, 29078.12311, 1000]
    - [learner_rollouts, 3499.015225, 51749.77808, 1000]
    - [learner_rollouts, 3766.915524, 56485.086, 1000]
    - [learner_rollouts, 3623.847334, 54084.2797, 1000]
    - [learner_rollouts, -282.8051074, -345.2199389, 1000]
    - [learner_rollouts, 3108.706016, 46239.3345, 1000]
    - [learner_rollouts, 3818.456466, 56987.67235, 1000]
    - [learner_rollouts, 3824.317297, 57739.74437, 1000]
    - [learner_rollouts, 1198.52534, 19032.65548, 1000]
    - [learner_rollouts, 1414.30203, 15427.69532, 1000]
    - [learner_rollouts, 1437.176359, 56106.34783, 1000]
    - [learner_rollouts, 3660.207662, 54319.49674, 1000]
    - [learner_rollouts, 3654.979259, 54259.25953, 1000]
    - [learner_rollouts, 749.3350885, 2263.335789, 1000]
    - [learner_rollouts, 3695.255941, 55471.81108, 1000]
    - [learner_rollouts, 550.2042876, -3022.095478, 1000]
    - [learner_rollouts, 426.6414758, 5251.036839, 1000]
    - [learner_rollouts, 3493.977854, 51702.54299, 1000]
    - [learner_rollouts, 3663.644766, 54110.2517, 1000]
    - [learner_rollouts, 3762.823136, 56167.48176, 1000]
    - [learner_rollouts, 3554.360945, 52914.35276, 1000]
    - [learner_rollouts, 2946.155948, 42587.6683, 1000]
    - [learner_rollouts, 767.0051453, 2357.167188, 1000]
    - [learner_rollouts, 3541.048636, 52700.77896, 1000]
    - [learner_rollouts, 1282.825185, 16800.65075, 1000]
    - [learner_rollouts, 2944.74853, 41674.31435, 1000]
    - [learner_rollouts, 2876.591861, 41823.0009, 1000]
    - [learner_rollouts, 3687.759367, 55215.74379, 1000]
    - [learner_rollouts, 3569.228994, 53530.58155, 1000]
    - [learner_rollouts, 971.465937, 14313.30807, 1000]
    - [learner_rollouts, 3687.153247, 54904.06259, 1000]
    - [learner_rollouts, 3480.717845, 51343.72722, 1000]
    - [learner_rollouts, 3831.708817, 57415.67021, 1000]
    - [learner_rollouts, 3658.506788, 54931.82692, 1000]
    - [learner_rollouts, 1088.02929, 8317.205729, 1000]
    - [learner_rollouts, 3725.989045, 55430.46594, 1000]
    - [learner_rollouts, 3648.267656, 53952.537, 1000]
    - [learner_rollouts, 1276.552223, 20546.95579, 1000]
    - [learner_rollouts, 1722.425089, 19489.92429, 1000]
    - [learner_rollouts, 3897.086564, 58216.77781, 1000]
    - [learner_rollouts, 3581.275519, 53277.76071, 1000]
    - [learner_rollouts, 3314.672073, 48570.69731, 1000]
    - [learner_rollouts, 1160.646929, 13936.68699, 1000]
    - [learner_rollouts, 3697.945427, 55120.96417, 1000]
    - [learner_rollouts, 3832.016049, 57923.17217, 1000]
    - [learner_rollouts, 1971.416289, 28710.65361, 1000]
    - [learner_rollouts, 3648.606441, 54550.10445, 1000]
    - [learner_rollouts, 2986.512557, 50953.35293, 1000]
    - [learner_rollouts, 3445.392401, 50914.3297, 1000]
    - [learner_rollouts, 3723.24896, 56004.81442, 1000]
    - [learner_rollouts, 3843.921102, 58075.7627, 1000]
    - [learner_rollouts, 3686.458569, 55202.29723, 1000]
    - [learner_rollouts, 3623.892759, 53388.9949, 1000]
    - [learner_rollouts, 3008.029598, 45855.56567, 1000]
    - [learner_rollouts, 1630.639491, 26768.97561, 1000]
    - [learner_rollouts, 3555.907859, 52795.59558, 1000]
    - [learner_rollouts, 3742.665783, 56029.42857, 1000]
    - [learner_rollouts, 3632.747682, 54333.68147, 1000]
wasserstein:
  w1: 0.8980981079
  w2: 0.9277521282
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 29.11193301

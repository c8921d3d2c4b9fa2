# treward evaluate --reward runs/ant_standard_induction_trajectory_action_penalty_4_seed1/reward.yaml --policy runs/ant_standard_induction_trajectory_action_penalty_4_seed1/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -4.967*ankle_3_vel + 0.5194*ankle_4_vel - 220.8*ankle_3_vel^2 + 68.34*ankle_3_vel*ankle_4_vel - 80.88*ankle_3_vel^2*ankle_4_vel - 6.806*ankle_1 + 0.1157*torso_vz + 0.2782*torso_wx + 3.378*ankle_1*torso_vz - 4.013*ankle_1*torso_wx + 103*torso_vz*torso_wx + 224.3*ankle_1*torso_vz*torso_wx + 91.45*torso_z + 0.1145*torso_z*torso_vz + 2.295*torso_z*torso_wx + 256.5*torso_z*torso_vz*torso_wx - 0.457*hip_2 + 159.8*torso_vx - 6.998*hip_2*torso_vx - 13.68*torso_z*ankle_4_vel + 0.5314*torso_qw*hip_2*ankle_4 + 14.08*torso_qw*hip_4*ankle_4 - 3.543*hip_4*ankle_4^2 + 7.609*hip_2*ankle_4^2 - 7.633*torso_qw*hip_2*ankle_3 + 6.375*torso_qw*hip_2*ankle_2 + 2.028*torso_qz^2*hip_4 + 3.025*torso_qz*hip_2*ankle_4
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
  policy_file: runs/ant_standard_induction_trajectory_action_penalty_4_seed1/policy.bin
  pooled:
    episodes: 5
    return_mean: 244.1278433
    return_std: 366.2099425
    mean_x_velocity: 0.1133940684
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 244.1278433
        return_std: 366.2099425
        mean_x_velocity: 0.1133940684
        mean_length: 1000
        returns: [285.5992928, 107.4996171, -379.0255679, 559.3709831, 647.1948914]
        x_velocities: [0.2067090168, 0.05781916247, 0.03622501962, 0.1651355919, 0.1010815511]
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
return_ratio: 0.05979674651
learned_return_gap: 63671.78475
correlation:
  pearson: 0.9700897253
  pearson_without_learner: 0.9941759382
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 98098.40449, 1000]
    - [expert_policy_rollouts, 4069.085201, 90859.20931, 1000]
    - [expert_policy_rollouts, 4466.268593, 94411.29505, 1000]
    - [expert_policy_rollouts, 4616.9704, 98846.32243, 1000]
    - [expert_policy_rollouts, 4462.268195, 94703.74084, 1000]
    - [expert_policy_rollouts, 4257.440553, 92954.53301, 1000]
    - [expert_policy_rollouts, 4619.037987, 97776.91659, 1000]
    - [expert_policy_rollouts, 4612.49619, 97745.53757, 1000]
    - [expert_policy_rollouts, 4530.145487, 96608.9817, 1000]
    - [expert_policy_rollouts, 4289.379547, 93160.91376, 1000]
    - [expert_policy_rollouts, 4484.455314, 95546.1332, 1000]
    - [expert_policy_rollouts, 4718.360772, 98734.8149, 1000]
    - [expert_policy_rollouts, 1652.869029, 38860.74301, 1000]
    - [expert_policy_rollouts, 4364.07619, 94582.98391, 1000]
    - [expert_policy_rollouts, 4312.233515, 94461.56378, 1000]
    - [expert_policy_rollouts, 4344.440161, 94162.82937, 1000]
    - [expert_policy_rollouts, 4411.372583, 95194.7316, 1000]
    - [expert_policy_rollouts, 4643.455105, 97900.74786, 1000]
    - [expert_policy_rollouts, 4459.851667, 95770.46061, 1000]
    - [expert_policy_rollouts, 4601.949527, 95991.03778, 1000]
    - [expert_policy_rollouts, 4441.343103, 93503.9199, 1000]
    - [expert_policy_rollouts, 1277.101644, 28936.28806, 1000]
    - [expert_policy_rollouts, 4156.022265, 91829.80135, 1000]
    - [expert_policy_rollouts, 3389.34695, 72762.88008, 1000]
    - [expert_policy_rollouts, 4432.937146, 95175.47446, 1000]
    - [expert_policy_rollouts, 4652.391334, 97348.88703, 1000]
    - [expert_policy_rollouts, 1010.821529, 24576.78764, 1000]
    - [expert_policy_rollouts, 4433.250959, 94654.93916, 1000]
    - [expert_policy_rollouts, 4094.084297, 90623.80631, 1000]
    - [expert_policy_rollouts, 444.3483421, 30502.13367, 1000]
    - [expert_policy_rollouts, 4540.199873, 96712.90447, 1000]
    - [expert_policy_rollouts, 4416.78171, 93907.22827, 1000]
    - [expert_policy_rollouts, 4461.865316, 95763.28116, 1000]
    - [expert_policy_rollouts, 4540.590248, 96445.96914, 1000]
    - [expert_policy_rollouts, 4449.174856, 95792.46736, 1000]
    - [expert_policy_rollouts, 4448.870466, 95390.66862, 1000]
    - [expert_policy_rollouts, 4274.71491, 92939.41969, 1000]
    - [expert_policy_rollouts, 4430.16955, 95359.57435, 1000]
    - [expert_policy_rollouts, 4200.811188, 91575.68424, 1000]
    - [expert_policy_rollouts, 4451.323994, 95784.53018, 1000]
    - [expert_policy_rollouts, 4276.818287, 93782.79052, 1000]
    - [expert_policy_rollouts, 4401.359936, 94139.67953, 1000]
    - [expert_policy_rollouts, 4199.009764, 91701.31795, 1000]
    - [expert_policy_rollouts, 4623.23815, 97310.46131, 1000]
    - [expert_policy_rollouts, 4536.825867, 96389.24363, 1000]
    - [expert_policy_rollouts, 4462.352222, 95112.47217, 1000]
    - [expert_policy_rollouts, 4524.842645, 95129.76854, 1000]
    - [expert_policy_rollouts, 4264.799302, 92238.304, 1000]
    - [expert_policy_rollouts, 2949.879662, 63618.2169, 1000]
    - [expert_policy_rollouts, 4414.216822, 95073.39523, 1000]
    - [non_expert_demos, 560.291428, 36774.82981, 1000]
    - [non_expert_demos, 851.0480317, 32737.93192, 1000]
    - [non_expert_demos, 295.8808268, 34454.89603, 1000]
    - [non_expert_demos, 841.5335258, 32627.89723, 1000]
    - [non_expert_demos, 851.8970256, 32699.43645, 1000]
    - [non_expert_demos, 852.7809493, 32828.47059, 1000]
    - [non_expert_demos, 451.744037, 35170.1244, 1000]
    - [non_expert_demos, 824.6002671, 32847.53733, 1000]
    - [non_expert_demos, 842.6573053, 32885.51939, 1000]
    - [non_expert_demos, 825.3701471, 32526.1366, 1000]
    - [non_expert_demos, 839.8825528, 32731.42857, 1000]
    - [non_expert_demos, 813.6113791, 32428.70858, 1000]
    - [non_expert_demos, 829.7060302, 32526.6216, 1000]
    - [non_expert_demos, 846.6551972, 32722.86699, 1000]
    - [non_expert_demos, 817.6618984, 32654.62331, 1000]
    - [non_expert_demos, 845.9031692, 32778.38124, 1000]
    - [non_expert_demos, 845.2692949, 32607.45769, 1000]
    - [non_expert_demos, 821.2874739, 32754.5469, 1000]
    - [non_expert_demos, 829.1927565, 32469.19889, 1000]
    - [non_expert_demos, 845.245289, 32726.39816, 1000]
    - [learner_rollouts, 657.0274322, 39691.35566, 1000]
    - [learner_rollouts, 617.9687367, 41733.68999, 1000]
    - [learner_rollouts, 884.2298467, 52149.1086, 1000]
    - [learner_rollouts, 877.7812159, 51267.05033, 1000]
    - [learner_rollouts, 642.0324587, 37766.55875, 1000]
    - [learner_rollouts, 566.0019779, 40348.98446, 1000]
    - [learner_rollouts, 681.2341159, 42705.37512, 1000]
    - [learner_rollouts, 692.0920686, 43659.65661, 1000]
    - [learner_rollouts, 848.1748488, 50697.01651, 1000]
    - [learner_rollouts, 620.6893039, 45966.95398, 1000]
    - [learner_rollouts, 644.4352906, 22293.84478, 1000]
    - [learner_rollouts, 383.8454787, 22324.79181, 1000]
    - [learner_rollouts, 559.3818386, 29790.92405, 1000]
    - [learner_rollouts, 457.86988, 34090.89916, 1000]
    - [learner_rollouts, 461.0385129, 38101.04885, 1000]
    - [learner_rollouts, 913.3840165, 51964.75288, 1000]
    - [learner_rollouts, -293.6995303, 18411.42162, 1000]
    - [learner_rollouts, 453.5417885, 20362.08806, 1000]
    - [learner_rollouts, 295.6826229, 24756.34367, 1000]
    - [learner_rollouts, 409.9863804, 17230.14694, 1000]
    - [learner_rollouts, 523.2271778, 20158.67204, 1000]
    - [learner_rollouts, 936.5094534, 53516.24262, 1000]
    - [learner_rollouts, 634.3863422, 36639.43363, 1000]
    - [learner_rollouts, 625.6610144, 37954.00709, 1000]
    - [learner_rollouts, 409.3213304, 30864.50429, 1000]
    - [learner_rollouts, 715.3540321, 47822.58928, 1000]
    - [learner_rollouts, 865.780661, 50530.91583, 1000]
    - [learner_rollouts, 301.6720892, 21326.23471, 1000]
    - [learner_rollouts, 370.395904, 25863.4511, 1000]
    - [learner_rollouts, 899.1259265, 50744.12217, 1000]
    - [learner_rollouts, 537.2518229, 29400.59904, 1000]
    - [learner_rollouts, 59.05189153, 33495.83837, 1000]
    - [learner_rollouts, 759.1032837, 29519.09073, 1000]
    - [learner_rollouts, 128.7181215, 16329.29503, 1000]
    - [learner_rollouts, 520.9446113, 18105.99945, 1000]
    - [learner_rollouts, 545.5558813, 25820.83255, 1000]
    - [learner_rollouts, 167.6832106, 32928.2573, 1000]
    - [learner_rollouts, 308.8142732, 31406.11111, 1000]
    - [learner_rollouts, 189.9752115, 18657.44216, 1000]
    - [learner_rollouts, 770.1475873, 50145.54499, 1000]
    - [learner_rollouts, 182.1808641, 15805.06221, 1000]
    - [learner_rollouts, 927.8508133, 53426.21238, 1000]
    - [learner_rollouts, 625.520583, 40301.21905, 1000]
    - [learner_rollouts, 583.2482165, 25822.3785, 1000]
    - [learner_rollouts, 183.7228972, 26966.67794, 1000]
    - [learner_rollouts, 786.9131287, 45796.45582, 1000]
    - [learner_rollouts, 596.4700862, 25471.50064, 1000]
    - [learner_rollouts, 745.6854987, 43173.56206, 1000]
    - [learner_rollouts, 635.8853621, 39308.71206, 1000]
    - [learner_rollouts, 685.9231582, 41816.12126, 1000]
    - [learner_rollouts, 686.0749578, 40851.14642, 1000]
    - [learner_rollouts, 369.7462439, 28227.36442, 1000]
    - [learner_rollouts, 159.8101269, 16227.96363, 1000]
    - [learner_rollouts, 550.7649962, 36769.97969, 1000]
    - [learner_rollouts, 735.6328924, 44850.2309, 1000]
    - [learner_rollouts, 719.2710589, 41539.44345, 1000]
    - [learner_rollouts, 647.1383543, 43648.60034, 1000]
    - [learner_rollouts, 636.4800702, 38467.61133, 1000]
    - [learner_rollouts, 345.9748435, 20339.35655, 1000]
    - [learner_rollouts, 756.8613942, 42793.74923, 1000]
    - [learner_rollouts, 633.6878922, 40541.2749, 1000]
    - [learner_rollouts, 821.135659, 51456.24257, 1000]
    - [learner_rollouts, 298.9704008, 18633.09633, 1000]
    - [learner_rollouts, 782.2573335, 50325.73834, 1000]
    - [learner_rollouts, 575.1822441, 37477.10517, 1000]
    - [learner_rollouts, 179.1953976, 16324.35079, 1000]
    - [learner_rollouts, 687.4427753, 44496.73495, 1000]
    - [learner_rollouts, 526.9096695, 39289.07343, 1000]
    - [learner_rollouts, 749.5649563, 47819.35021, 1000]
    - [learner_rollouts, 758.2270785, 49287.31747, 1000]
    - [learner_rollouts, 197.6460784, 13669.24918, 1000]
    - [learner_rollouts, 483.3850204, 26316.27943, 1000]
    - [learner_rollouts, 617.8963545, 36919.1132, 1000]
    - [learner_rollouts, 226.965364, 16711.13484, 1000]
    - [learner_rollouts, 711.1829093, 41504.49157, 1000]
    - [learner_rollouts, 668.1108936, 42109.84029, 1000]
    - [learner_rollouts, 469.2890221, 28074.44463, 1000]
    - [learner_rollouts, 204.2131344, 19688.65297, 1000]
    - [learner_rollouts, 478.7174568, 29913.89532, 1000]
    - [learner_rollouts, -226.1336189, 17602.40983, 1000]
wasserstein:
  w1: 1.423176887
  w2: 1.451511027
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 31.55350793

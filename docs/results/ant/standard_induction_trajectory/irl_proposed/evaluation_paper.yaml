# treward evaluate --reward runs/ant_induction_trajectory_seed0/reward.yaml --policy runs/ant_induction_trajectory_seed0/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
reward_expression: -3.882*ankle_3_vel + 0.5459*ankle_4_vel - 194.2*ankle_3_vel^2 + 78.1*ankle_3_vel*ankle_4_vel - 7.749*ankle_3_vel^2*ankle_4_vel - 12.09*ankle_1 + 0.08033*torso_vz + 0.4965*torso_wx + 6.896*ankle_1*torso_vz + 3.702*ankle_1*torso_wx + 135.1*torso_vz*torso_wx + 375.5*ankle_1*torso_vz*torso_wx + 89.03*torso_z + 0.03235*torso_z*torso_vz + 2.142*torso_z*torso_wx + 371.5*torso_z*torso_vz*torso_wx + 0.4493*hip_2 + 162.3*torso_vx - 8.102*hip_2*torso_vx - 12.46*torso_z*ankle_4_vel - 2.71*torso_qw*hip_2*ankle_4 + 6.057*torso_qw*hip_4*ankle_4 - 119.5*ankle_4*ankle_2_vel^2 + 141*ankle_2*ankle_2_vel^2 - 60.53*torso_qy*torso_wz*hip_1_vel + 2.217*torso_qy*hip_1_vel^2 + 6.089*torso_qz^2*hip_2 - 37.38*torso_qz*ankle_2_vel^2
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
  policy_file: runs/ant_induction_trajectory_seed0/policy.bin
  pooled:
    episodes: 5
    return_mean: -775.7859344
    return_std: 103.267871
    mean_x_velocity: 0.285168976
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: -775.7859344
        return_std: 103.267871
        mean_x_velocity: 0.285168976
        mean_length: 1000
        returns: [-790.2922572, -961.2218581, -755.5104372, -652.9890614, -718.9160579]
        x_velocities: [0.3099601808, 0.02452058531, 0.2907145963, 0.4414214743, 0.3592280432]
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
return_ratio: -0.1900212374
correlation:
  pearson: 0.9095131482
  pearson_without_learner: 0.9958785494
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 97538.05786, 1000]
    - [expert_policy_rollouts, 4069.085201, 89850.83753, 1000]
    - [expert_policy_rollouts, 4466.268593, 93295.37108, 1000]
    - [expert_policy_rollouts, 4616.9704, 98297.08845, 1000]
    - [expert_policy_rollouts, 4462.268195, 93667.99644, 1000]
    - [expert_policy_rollouts, 4257.440553, 92121.6096, 1000]
    - [expert_policy_rollouts, 4619.037987, 97294.96657, 1000]
    - [expert_policy_rollouts, 4612.49619, 97145.60224, 1000]
    - [expert_policy_rollouts, 4530.145487, 95958.87737, 1000]
    - [expert_policy_rollouts, 4289.379547, 92309.94104, 1000]
    - [expert_policy_rollouts, 4484.455314, 94685.04022, 1000]
    - [expert_policy_rollouts, 4718.360772, 97977.25344, 1000]
    - [expert_policy_rollouts, 1652.869029, 37058.47368, 1000]
    - [expert_policy_rollouts, 4364.07619, 94084.06659, 1000]
    - [expert_policy_rollouts, 4312.233515, 93811.13184, 1000]
    - [expert_policy_rollouts, 4344.440161, 93108.57632, 1000]
    - [expert_policy_rollouts, 4411.372583, 94504.63076, 1000]
    - [expert_policy_rollouts, 4643.455105, 97132.85374, 1000]
    - [expert_policy_rollouts, 4459.851667, 94891.63839, 1000]
    - [expert_policy_rollouts, 4601.949527, 94975.34621, 1000]
    - [expert_policy_rollouts, 4441.343103, 92347.00516, 1000]
    - [expert_policy_rollouts, 1277.101644, 27089.27232, 1000]
    - [expert_policy_rollouts, 4156.022265, 90875.50709, 1000]
    - [expert_policy_rollouts, 3389.34695, 71151.45856, 1000]
    - [expert_policy_rollouts, 4432.937146, 94362.50946, 1000]
    - [expert_policy_rollouts, 4652.391334, 96462.77684, 1000]
    - [expert_policy_rollouts, 1010.821529, 22864.0019, 1000]
    - [expert_policy_rollouts, 4433.250959, 93665.33477, 1000]
    - [expert_policy_rollouts, 4094.084297, 89264.29867, 1000]
    - [expert_policy_rollouts, 444.3483421, 27647.48501, 1000]
    - [expert_policy_rollouts, 4540.199873, 96096.92992, 1000]
    - [expert_policy_rollouts, 4416.78171, 92867.22176, 1000]
    - [expert_policy_rollouts, 4461.865316, 95000.95189, 1000]
    - [expert_policy_rollouts, 4540.590248, 95778.78772, 1000]
    - [expert_policy_rollouts, 4449.174856, 95097.94206, 1000]
    - [expert_policy_rollouts, 4448.870466, 94726.8631, 1000]
    - [expert_policy_rollouts, 4274.71491, 91997.2585, 1000]
    - [expert_policy_rollouts, 4430.16955, 94621.5934, 1000]
    - [expert_policy_rollouts, 4200.811188, 90377.03726, 1000]
    - [expert_policy_rollouts, 4451.323994, 95047.94059, 1000]
    - [expert_policy_rollouts, 4276.818287, 92963.02273, 1000]
    - [expert_policy_rollouts, 4401.359936, 93279.04895, 1000]
    - [expert_policy_rollouts, 4199.009764, 90737.65458, 1000]
    - [expert_policy_rollouts, 4623.23815, 96480.67874, 1000]
    - [expert_policy_rollouts, 4536.825867, 95736.34089, 1000]
    - [expert_policy_rollouts, 4462.352222, 94200.80572, 1000]
    - [expert_policy_rollouts, 4524.842645, 94060.36036, 1000]
    - [expert_policy_rollouts, 4264.799302, 91228.04281, 1000]
    - [expert_policy_rollouts, 2949.879662, 61953.79629, 1000]
    - [expert_policy_rollouts, 4414.216822, 94528.05917, 1000]
    - [non_expert_demos, 560.291428, 29564.62716, 1000]
    - [non_expert_demos, 851.0480317, 27008.97689, 1000]
    - [non_expert_demos, 295.8808268, 29020.69304, 1000]
    - [non_expert_demos, 841.5335258, 26964.08825, 1000]
    - [non_expert_demos, 851.8970256, 27243.12562, 1000]
    - [non_expert_demos, 852.7809493, 27106.11902, 1000]
    - [non_expert_demos, 451.744037, 29322.93974, 1000]
    - [non_expert_demos, 824.6002671, 27393.24127, 1000]
    - [non_expert_demos, 842.6573053, 27092.94499, 1000]
    - [non_expert_demos, 825.3701471, 27471.81538, 1000]
    - [non_expert_demos, 839.8825528, 27539.69833, 1000]
    - [non_expert_demos, 813.6113791, 27442.86523, 1000]
    - [non_expert_demos, 829.7060302, 27334.39992, 1000]
    - [non_expert_demos, 846.6551972, 27009.74048, 1000]
    - [non_expert_demos, 817.6618984, 27072.96187, 1000]
    - [non_expert_demos, 845.9031692, 27484.62548, 1000]
    - [non_expert_demos, 845.2692949, 26846.67449, 1000]
    - [non_expert_demos, 821.2874739, 26845.39199, 1000]
    - [non_expert_demos, 829.1927565, 27103.79465, 1000]
    - [non_expert_demos, 845.245289, 27072.40004, 1000]
    - [learner_rollouts, -881.0305687, 12847.64815, 1000]
    - [learner_rollouts, -683.6102714, 35069.30753, 1000]
    - [learner_rollouts, -844.1249993, 39007.14426, 1000]
    - [learner_rollouts, -1002.937304, 35261.73733, 1000]
    - [learner_rollouts, -903.1053498, 38625.2062, 1000]
    - [learner_rollouts, -696.6637973, 45869.69131, 1000]
    - [learner_rollouts, -826.8382054, 28900.43408, 1000]
    - [learner_rollouts, -703.4802796, 42775.71598, 1000]
    - [learner_rollouts, -926.9988195, 37759.53298, 1000]
    - [learner_rollouts, -726.5523307, 26669.2495, 1000]
    - [learner_rollouts, -775.898099, 44254.23387, 1000]
    - [learner_rollouts, -1051.08271, 24670.2623, 1000]
    - [learner_rollouts, -820.9621987, 38479.24432, 1000]
    - [learner_rollouts, -843.7609591, 40446.85593, 1000]
    - [learner_rollouts, -702.681891, 44889.86565, 1000]
    - [learner_rollouts, -872.8534229, 16259.59268, 1000]
    - [learner_rollouts, -770.0412242, 36400.80134, 1000]
    - [learner_rollouts, -887.062455, 36881.09213, 1000]
    - [learner_rollouts, -854.9978477, 40000.32946, 1000]
    - [learner_rollouts, -809.0625546, 13543.14511, 1000]
    - [learner_rollouts, -716.5324882, 45488.68438, 1000]
    - [learner_rollouts, -755.1175964, 44972.40027, 1000]
    - [learner_rollouts, -793.3213908, 33951.43652, 1000]
    - [learner_rollouts, -818.1966194, 41707.27097, 1000]
    - [learner_rollouts, -918.908384, 38835.00139, 1000]
    - [learner_rollouts, -762.3876681, 19994.27709, 1000]
    - [learner_rollouts, -591.430653, 16945.85589, 1000]
    - [learner_rollouts, -816.8920471, 37234.76014, 1000]
    - [learner_rollouts, -764.3292013, 45121.67924, 1000]
    - [learner_rollouts, -855.6947723, 35313.26714, 1000]
    - [learner_rollouts, -841.2600115, 30972.46435, 1000]
    - [learner_rollouts, -672.4222898, 27649.14712, 1000]
    - [learner_rollouts, -860.0242829, 42934.06804, 1000]
    - [learner_rollouts, -924.0386492, 36955.08952, 1000]
    - [learner_rollouts, -944.1682506, 38655.08402, 1000]
    - [learner_rollouts, -1005.855419, 35384.28151, 1000]
    - [learner_rollouts, -644.6024351, 19695.86613, 1000]
    - [learner_rollouts, -964.9083118, 36721.9924, 1000]
    - [learner_rollouts, -853.1903015, 30096.74782, 1000]
    - [learner_rollouts, -764.162047, 38859.62147, 1000]
    - [learner_rollouts, -562.3126744, 19347.37986, 1000]
    - [learner_rollouts, -887.6895179, 27103.10302, 1000]
    - [learner_rollouts, -537.5284264, 16067.90597, 1000]
    - [learner_rollouts, -808.1567326, 39536.43123, 1000]
    - [learner_rollouts, -1008.665732, 35831.15833, 1000]
    - [learner_rollouts, -817.0660335, 42663.68185, 1000]
    - [learner_rollouts, -771.2500165, 46199.57223, 1000]
    - [learner_rollouts, -941.342211, 37692.58635, 1000]
    - [learner_rollouts, -880.6138035, 37693.45574, 1000]
    - [learner_rollouts, -850.6942357, 40420.19119, 1000]
    - [learner_rollouts, -930.1509959, 30643.01957, 1000]
    - [learner_rollouts, -881.1867294, 37381.38387, 1000]
    - [learner_rollouts, -912.7827778, 38979.27659, 1000]
    - [learner_rollouts, -688.0985467, 45608.58351, 1000]
    - [learner_rollouts, -760.1065702, 44626.00139, 1000]
    - [learner_rollouts, -691.3607897, 45090.00244, 1000]
    - [learner_rollouts, -992.8444712, 17276.02765, 1000]
    - [learner_rollouts, -808.0697058, 23985.81098, 1000]
    - [learner_rollouts, -898.781853, 34332.22524, 1000]
    - [learner_rollouts, -750.9079436, 43343.59894, 1000]
    - [learner_rollouts, -778.1705283, 14625.89772, 1000]
    - [learner_rollouts, -728.3478044, 40710.10286, 1000]
    - [learner_rollouts, -718.4997759, 43003.24359, 1000]
    - [learner_rollouts, -622.9858468, 14467.12477, 1000]
    - [learner_rollouts, -665.0183396, 45358.13167, 1000]
    - [learner_rollouts, -976.7538294, 35663.82224, 1000]
    - [learner_rollouts, -856.1464697, 39629.78169, 1000]
    - [learner_rollouts, -719.8583517, 45970.8458, 1000]
    - [learner_rollouts, -843.6970419, 35877.05828, 1000]
    - [learner_rollouts, -1003.00684, 21500.12588, 1000]
    - [learner_rollouts, -924.8702448, 38933.74046, 1000]
    - [learner_rollouts, -722.0019765, 36485.57621, 1000]
    - [learner_rollouts, -907.0244933, 40502.8458, 1000]
    - [learner_rollouts, -666.6532695, 43971.0552, 1000]
    - [learner_rollouts, -582.4051807, 14782.11891, 1000]
    - [learner_rollouts, -779.9558272, 44424.29902, 1000]
    - [learner_rollouts, -1019.665285, 37369.22366, 1000]
    - [learner_rollouts, -742.7918242, 44470.1012, 1000]
    - [learner_rollouts, -718.1661476, 45992.07055, 1000]
    - [learner_rollouts, -745.2746691, 34867.70339, 1000]
wasserstein:
  w1: 1.387370549
  w2: 1.420040913
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 76.68595163

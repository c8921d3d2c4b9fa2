# treward evaluate --reward runs/ant_s5000/reward.yaml --policy runs/ant_s5000/policy.bin --bag bags/ant_s5000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: 1.812*torso_qw - 4.227*ankle_3_vel + 0.4393*ankle_4_vel - 7.591*torso_qw*ankle_3_vel + 0.9386*torso_qw*ankle_4_vel + 45.01*ankle_3_vel*ankle_4_vel + 80.51*torso_qw*ankle_3_vel*ankle_4_vel + 0.9666*torso_z + 6.93*hip_1 + 0.1284*torso_vz - 4.536*torso_z*hip_1 + 0.2632*torso_z*torso_vz - 7.597*hip_1*torso_vz - 23.17*torso_z*hip_1*torso_vz - 1.232*ankle_4 - 0.9581*hip_1_vel - 3.125*torso_qw*ankle_4 - 1.86*torso_qw*hip_1_vel - 32*ankle_4*hip_1_vel - 57.32*torso_qw*ankle_4*hip_1_vel - 1.949*torso_qw*ankle_1*hip_2 + 0.9735*torso_qw*ankle_1*hip_4 - 3.378*torso_qw*ankle_3*hip_4 - 0.05021*torso_qw*ankle_2*hip_4 + 0.3224*torso_qw*hip_2*ankle_2 + 0.9628*torso_qw*hip_2*ankle_3 - 1.388*torso_qw*hip_2*hip_3 - 1.712*torso_qw*hip_2*ankle_4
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
  policy_file: runs/ant_s5000/policy.bin
  pooled:
    episodes: 30
    return_mean: 987.9876985
    return_std: 9.368992271
    mean_x_velocity: 0.004326847607
    mean_length: 1000
  std_of_seed_means: 0.1941418927
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 988.2621502
        return_std: 7.845350368
        mean_x_velocity: 0.004355305523
        mean_length: 1000
        returns: [995.0957947, 993.0740662, 979.6464593, 992.1624385, 990.397055, 987.1126153, 978.2098354, 997.4078921, 973.7789659, 995.7363799]
        x_velocities: [0.007983829332, 0.006788366531, -0.0006042621217, 0.00156532174, 0.003446423492, 0.01106063811, -0.001461297287, 0.009879334184, -0.002741291759, 0.007635993014]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 987.8438546
        return_std: 11.94564912
        mean_x_velocity: 0.004754237608
        mean_length: 1000
        returns: [1002.710854, 970.1599314, 994.0334602, 995.3221354, 993.6128763, 963.2555337, 979.9450432, 994.7029629, 989.9896449, 994.7061037]
        x_velocities: [0.01666381545, -0.008961338213, 0.006744140566, 0.008496440282, 0.004750550706, -0.01109508794, 0.01736454495, 0.00375401052, 0.002973045735, 0.006852254019]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 987.8570906
        return_std: 7.679382795
        mean_x_velocity: 0.00387099969
        mean_length: 1000
        returns: [993.9035714, 972.0141259, 989.9689626, 989.2280023, 995.0337459, 991.9694697, 990.9695938, 976.8909544, 982.4651285, 996.1273518]
        x_velocities: [0.005394264816, -0.005630038544, -0.0003929972824, 0.004703419168, 0.007958123503, 0.004132168863, 0.00176787237, 0.004469613881, 0.00860947726, 0.007698092863]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: data/policies/ant_expert.bin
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
  return_mean: 4024.780958
  return_std: 938.4406496
expert_reference: expert_demos
expert_return: 4024.780958
return_ratio: 0.2454761412
learned_return_gap: 2430.26945
correlation:
  pearson: 0.6576063773
  pearson_without_learner: 0.8492823437
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 3644.886016, 1000]
    - [expert_policy_rollouts, 4618.571769, 3613.234051, 1000]
    - [expert_policy_rollouts, 4713.150117, 3610.681132, 1000]
    - [expert_policy_rollouts, 4584.819919, 3636.649298, 1000]
    - [expert_policy_rollouts, 3115.990905, 3239.481272, 1000]
    - [expert_policy_rollouts, 4323.493769, 3549.930537, 1000]
    - [expert_policy_rollouts, 1426.172141, 1165.726125, 344]
    - [expert_policy_rollouts, 4687.118011, 3651.491511, 1000]
    - [expert_policy_rollouts, 4526.001707, 3596.789272, 1000]
    - [expert_policy_rollouts, 4421.071121, 3625.6872, 1000]
    - [expert_policy_rollouts, 4721.75916, 3640.860008, 1000]
    - [expert_policy_rollouts, 4462.975749, 3568.41821, 1000]
    - [expert_policy_rollouts, 4487.33758, 3594.260764, 1000]
    - [expert_policy_rollouts, 4743.405292, 3629.729662, 1000]
    - [expert_policy_rollouts, 1663.398642, 1481.089196, 415]
    - [expert_policy_rollouts, 4503.060514, 3639.587677, 1000]
    - [expert_policy_rollouts, 4874.589955, 3643.195467, 1000]
    - [expert_policy_rollouts, 4596.771937, 3616.564636, 1000]
    - [expert_policy_rollouts, 4438.499485, 3624.723267, 1000]
    - [expert_policy_rollouts, 4386.935092, 3579.290185, 1000]
    - [expert_policy_rollouts, 4715.277705, 3651.251992, 1000]
    - [expert_policy_rollouts, 4710.338422, 3645.353701, 1000]
    - [expert_policy_rollouts, 4475.328624, 3611.981168, 1000]
    - [expert_policy_rollouts, 4564.392425, 3614.779068, 1000]
    - [expert_policy_rollouts, 4239.173107, 3595.784017, 1000]
    - [expert_policy_rollouts, 4559.725431, 3584.846487, 1000]
    - [expert_policy_rollouts, 4430.643557, 3611.287235, 1000]
    - [expert_policy_rollouts, 4546.42194, 3606.108936, 1000]
    - [expert_policy_rollouts, 4338.351627, 3592.312842, 1000]
    - [expert_policy_rollouts, 4547.180916, 3612.455837, 1000]
    - [expert_policy_rollouts, 4686.01603, 3615.835425, 1000]
    - [expert_policy_rollouts, 4269.014017, 3547.22878, 1000]
    - [expert_policy_rollouts, 4401.10552, 3591.26502, 1000]
    - [expert_policy_rollouts, 4451.760018, 3561.63903, 1000]
    - [expert_policy_rollouts, 4457.259455, 3628.326731, 1000]
    - [expert_policy_rollouts, 4158.123039, 3603.616044, 1000]
    - [expert_policy_rollouts, 4537.628368, 3626.140125, 1000]
    - [expert_policy_rollouts, 4385.821469, 3559.931721, 1000]
    - [expert_policy_rollouts, 4428.636578, 3607.399377, 1000]
    - [expert_policy_rollouts, 4426.368508, 3571.803349, 1000]
    - [expert_policy_rollouts, 4567.278251, 3580.709004, 1000]
    - [expert_policy_rollouts, 4564.998239, 3671.659794, 1000]
    - [expert_policy_rollouts, 4654.572562, 3604.689167, 1000]
    - [expert_policy_rollouts, 1063.799356, 849.8149653, 252]
    - [expert_policy_rollouts, 2925.405078, 3488.617868, 1000]
    - [expert_policy_rollouts, 4642.035398, 3621.968265, 1000]
    - [expert_policy_rollouts, 4451.679536, 3578.497483, 1000]
    - [expert_policy_rollouts, 4328.118637, 3599.194024, 1000]
    - [expert_policy_rollouts, 4492.387946, 3585.926549, 1000]
    - [expert_policy_rollouts, 4689.797765, 3627.062722, 1000]
    - [non_expert_demos, 718.6492451, -4240.28656, 1000]
    - [non_expert_demos, 800.6878742, 244.4261361, 1000]
    - [non_expert_demos, 834.2542059, 344.6644602, 1000]
    - [non_expert_demos, 274.3523682, -1297.594427, 1000]
    - [non_expert_demos, 789.13196, 564.493762, 1000]
    - [non_expert_demos, 776.0291756, 475.9759695, 1000]
    - [non_expert_demos, 775.7489393, 516.587808, 1000]
    - [non_expert_demos, 851.5053553, 307.4401529, 1000]
    - [non_expert_demos, 850.4903572, 215.5480006, 1000]
    - [non_expert_demos, 852.714052, 237.7849527, 1000]
    - [non_expert_demos, 338.3787263, 3220.234936, 1000]
    - [non_expert_demos, 855.995901, 254.6268571, 1000]
    - [non_expert_demos, 800.8109008, 417.2400266, 1000]
    - [non_expert_demos, 756.5805434, 178.5505476, 1000]
    - [non_expert_demos, 835.2959322, 174.1465234, 1000]
    - [non_expert_demos, 841.4853354, 266.5676034, 1000]
    - [non_expert_demos, 843.0533895, 262.7879621, 1000]
    - [non_expert_demos, 408.6137453, 3271.376205, 1000]
    - [non_expert_demos, 460.45838, 3042.250828, 1000]
    - [non_expert_demos, 841.4471769, 230.0234121, 1000]
    - [learner_rollouts, 996.9171258, 2548.026121, 1000]
    - [learner_rollouts, 991.9267448, 2292.705383, 1000]
    - [learner_rollouts, 995.7999141, 2569.0194, 1000]
    - [learner_rollouts, 995.2336635, 2502.55378, 1000]
    - [learner_rollouts, 991.432957, 2568.398777, 1000]
    - [learner_rollouts, 995.5086776, 1568.759861, 1000]
    - [learner_rollouts, 984.7222115, -1831.695903, 1000]
    - [learner_rollouts, 979.1262701, 155.4342753, 1000]
    - [learner_rollouts, 991.2608739, 2571.119011, 1000]
    - [learner_rollouts, 976.8379341, -1982.442578, 1000]
    - [learner_rollouts, 992.3244899, -2122.349282, 1000]
    - [learner_rollouts, 993.7638083, 139.7319444, 1000]
    - [learner_rollouts, 982.0121115, -1045.977106, 1000]
    - [learner_rollouts, 979.6718935, -2105.334142, 1000]
    - [learner_rollouts, 993.5274132, 1894.020984, 1000]
    - [learner_rollouts, 984.8735579, 963.6513741, 1000]
    - [learner_rollouts, 999.5545375, -232.351398, 1000]
    - [learner_rollouts, 978.7134891, 145.0245539, 1000]
    - [learner_rollouts, 989.7436169, 2573.785133, 1000]
    - [learner_rollouts, 1001.197635, 2195.411335, 1000]
    - [learner_rollouts, 976.064656, -2153.039332, 1000]
    - [learner_rollouts, 977.2180426, -1499.234837, 1000]
    - [learner_rollouts, 991.8766078, 2554.039623, 1000]
    - [learner_rollouts, 985.8905564, 2554.061838, 1000]
    - [learner_rollouts, 993.4086201, 2554.538381, 1000]
    - [learner_rollouts, 996.893954, 2224.277701, 1000]
    - [learner_rollouts, 988.8485021, 2199.991575, 1000]
    - [learner_rollouts, 989.4481492, 2576.502865, 1000]
    - [learner_rollouts, 993.0998994, 2527.595683, 1000]
    - [learner_rollouts, 991.8214442, 1620.827012, 1000]
    - [learner_rollouts, 994.073851, 2373.507836, 1000]
    - [learner_rollouts, 964.0305775, -2319.240113, 1000]
    - [learner_rollouts, 990.0159813, 2551.220231, 1000]
    - [learner_rollouts, 984.9694765, -2132.587739, 1000]
    - [learner_rollouts, 977.3768864, -1600.193072, 1000]
    - [learner_rollouts, 969.2939475, -2268.741397, 1000]
    - [learner_rollouts, 968.254051, 118.1619381, 1000]
    - [learner_rollouts, 981.9500144, -1156.020955, 1000]
    - [learner_rollouts, 971.0615584, -1469.08596, 1000]
    - [learner_rollouts, 994.1922216, 249.1207867, 1000]
    - [learner_rollouts, 994.253893, 2559.115012, 1000]
    - [learner_rollouts, 988.2598836, 1996.343058, 1000]
    - [learner_rollouts, 1000.91771, 2209.904985, 1000]
    - [learner_rollouts, 975.9525029, -2179.841867, 1000]
    - [learner_rollouts, 996.1816443, 1710.384671, 1000]
    - [learner_rollouts, 997.9955239, 2530.747136, 1000]
    - [learner_rollouts, 1001.029226, 2114.522287, 1000]
    - [learner_rollouts, 992.2188284, 2167.401203, 1000]
    - [learner_rollouts, 989.6073352, 2550.801691, 1000]
    - [learner_rollouts, 966.0527961, 1318.112054, 1000]
    - [learner_rollouts, 997.6076635, 2551.06078, 1000]
    - [learner_rollouts, 991.9500672, 2401.740001, 1000]
    - [learner_rollouts, 990.6895705, -2105.413523, 1000]
    - [learner_rollouts, 996.1682397, 2239.615227, 1000]
    - [learner_rollouts, 992.215182, 2188.756814, 1000]
    - [learner_rollouts, 990.5344879, 2319.36798, 1000]
    - [learner_rollouts, 992.446273, 2187.484225, 1000]
    - [learner_rollouts, 999.1716591, 2181.052586, 1000]
    - [learner_rollouts, 993.0347516, 2556.509375, 1000]
    - [learner_rollouts, 994.6268258, 2536.75402, 1000]
    - [learner_rollouts, 993.8958283, 2161.679559, 1000]
    - [learner_rollouts, 991.003682, 2169.191295, 1000]
    - [learner_rollouts, 971.0356248, -1679.695298, 1000]
    - [learner_rollouts, 992.3689733, 2575.306739, 1000]
    - [learner_rollouts, 995.1114581, 2563.052515, 1000]
    - [learner_rollouts, 987.9805527, 201.7201745, 1000]
    - [learner_rollouts, 991.3755889, 2193.638905, 1000]
    - [learner_rollouts, 974.1964638, -1431.42361, 1000]
    - [learner_rollouts, 992.0873789, 2175.886503, 1000]
    - [learner_rollouts, 991.7091854, 2165.696952, 1000]
    - [learner_rollouts, 997.7421433, 2522.543471, 1000]
    - [learner_rollouts, 992.8882055, 2191.512162, 1000]
    - [learner_rollouts, 973.4377774, -2180.232644, 1000]
    - [learner_rollouts, 990.7905214, 2561.6649, 1000]
    - [learner_rollouts, 978.036651, -1228.317919, 1000]
    - [learner_rollouts, 996.2272726, 1529.457575, 1000]
    - [learner_rollouts, 1000.89854, 1381.643476, 1000]
    - [learner_rollouts, 965.9720344, -1958.365148, 1000]
    - [learner_rollouts, 988.7317219, 443.6281129, 1000]
    - [learner_rollouts, 975.567484, 544.0106109, 1000]
wasserstein:
  w1: 1.55176402
  w2: 1.589038758
  states_per_set: 1000
  expert_states_available: 141809
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: largest gap ankle_3 5.29 spreads (limit 2.00); next ankle_2 3.62, torso_vx 3.18; demos against demos 0.25"
  largest_gap: 5.28566649
  largest_gap_state: ankle_3
  mean_gap: 1.202533422
  demos_against_demos_gap: 0.2502816266
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 945.3933333
  length_ratio: 1.057760791
  min_length_ratio: 0.8
  episodes: 30
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [ankle_3, 5.28566649, -1.18592504, -0.5477775004, 0.120744481]
    - [ankle_2, 3.620893626, -0.9655317204, -0.5436556633, 0.1165197722]
    - [torso_vx, 3.175765677, 0.004270679294, 4.361261825, 1.371979338]
    - [hip_3, 2.406837803, -0.3330709719, 0.3412804181, 0.2803640517]
    - [hip_1, 2.121741502, 0.2810836319, 0.4832453033, 0.09528108061]
    - [ankle_1, 1.898216538, 0.9199088736, 0.591682138, 0.1735786946]
    - [torso_qz, 1.664009956, -0.1650222793, -0.3232801768, 0.1177105791]
    - [hip_4, 1.381548851, -0.4913438203, 0.08488149263, 0.4258034302]
    - [hip_2, 1.330917064, 0.5212042325, -0.05397460884, 0.4399711946]
    - [torso_qy, 0.8139453543, 0.05635348541, -0.02459899492, 0.1408522985]
    - [torso_vz, 0.8085660189, -0.00490673192, -6.671019255e-05, 1.07726699]
    - [torso_vy, 0.7866064571, -0.01222530742, 0.1769929321, 0.8661827611]
    - [hip_4_vel, 0.7403274616, -0.009697055911, 0.04450282067, 5.805764689]
    - [hip_2_vel, 0.7395896013, 0.01009422961, 0.0210652699, 5.918889482]
    - [torso_wz, 0.7269266673, -0.00935527559, -0.02727260001, 0.9339403828]
    - [torso_wy, 0.6948386242, 0.003062915344, -0.01119434483, 1.268328066]
    - [torso_wx, 0.6924552447, -0.001809261313, 0.007392855199, 1.150471362]
    - [hip_3_vel, 0.5962184645, -0.00640768504, -0.004364371586, 2.685813019]
    - [ankle_4_vel, 0.5504962036, 0.008093949088, 0.02707798033, 2.658547183]
    - [hip_1_vel, 0.4375500861, 0.006003348719, -0.004588067, 1.448174716]
    - [ankle_1_vel, 0.403880394, 0.01517331462, 0.0393410722, 2.359641435]
    - [torso_z, 0.4020020565, 0.5242997281, 0.5624777662, 0.1162872199]
    - [torso_qx, 0.3620986367, -0.03883404277, -0.01194339343, 0.1311486915]
    - [ankle_3_vel, 0.2177639606, -0.02041501404, -0.02092848612, 0.5999278266]
    - [ankle_4, 0.2169511496, 0.6239816534, 0.6029432449, 0.1459700233]
    - [torso_qw, 0.2165951411, 0.9133678076, 0.9009639679, 0.1791953431]
    - [ankle_2_vel, 0.1759933624, -0.01561599185, -0.01961181389, 0.5228525854]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: largest gap ankle_3 5.37 spreads (limit 2.00); next ankle_1 3.43, ankle_4 3.42; demos against demos 0.25"
  largest_gap: 5.365778949
  largest_gap_state: ankle_3
  mean_gap: 1.130485871
  demos_against_demos_gap: 0.2502816266
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 945.3933333
  length_ratio: 1.057760791
  min_length_ratio: 0.8
  episodes: 20
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [ankle_3, 5.365778949, -1.195587437, -0.5477775004, 0.120744481]
    - [ankle_1, 3.431827808, 1.186456258, 0.591682138, 0.1735786946]
    - [ankle_4, 3.421919575, 1.102419898, 0.6029432449, 0.1459700233]
    - [torso_vx, 3.169522319, 0.01275324681, 4.361261825, 1.371979338]
    - [torso_qz, 2.01867564, -0.1979066177, -0.3232801768, 0.1177105791]
    - [hip_2, 1.242480398, 0.4832412815, -0.05397460884, 0.4399711946]
    - [hip_4, 1.032861625, -0.3437095216, 0.08488149263, 0.4258034302]
    - [hip_1, 0.8482044945, 0.4172910898, 0.4832453033, 0.09528108061]
    - [torso_vz, 0.8007138905, -0.00369705631, -6.671019255e-05, 1.07726699]
    - [torso_qx, 0.7958138051, -0.02817617334, -0.01194339343, 0.1311486915]
    - [torso_vy, 0.7641114536, 0.006852961283, 0.1769929321, 0.8661827611]
    - [hip_4_vel, 0.7070625687, -0.004611613343, 0.04450282067, 5.805764689]
    - [torso_z, 0.6992365421, 0.5889701677, 0.5624777662, 0.1162872199]
    - [hip_2_vel, 0.6969510098, 0.01105577448, 0.0210652699, 5.918889482]
    - [torso_wx, 0.6605909407, -0.002178228151, 0.007392855199, 1.150471362]
    - [torso_wy, 0.6489504179, 9.155201885e-05, -0.01119434483, 1.268328066]
    - [torso_wz, 0.6362221386, -0.007887357525, -0.02727260001, 0.9339403828]
    - [hip_3_vel, 0.5289804779, 0.009965037311, -0.004364371586, 2.685813019]
    - [ankle_4_vel, 0.5113470497, 0.01319146905, 0.02707798033, 2.658547183]
    - [torso_qy, 0.4821414267, -0.09054004577, -0.02459899492, 0.1408522985]
    - [hip_3, 0.4487445654, 0.4617586348, 0.3412804181, 0.2803640517]
    - [torso_qw, 0.4201363824, 0.8648419642, 0.9009639679, 0.1791953431]
    - [hip_1_vel, 0.360703736, 0.008863703241, -0.004588067, 1.448174716]
    - [ankle_1_vel, 0.3554073319, 0.02051683866, 0.0393410722, 2.359641435]
    - [ankle_3_vel, 0.1797069854, -0.01792298418, -0.02092848612, 0.5999278266]
    - [ankle_2, 0.1494549305, -0.5608989802, -0.5436556633, 0.1165197722]
    - [ankle_2_vel, 0.145572062, -0.005353115463, -0.01961181389, 0.5228525854]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
expert_policy_verdict:
  verdict: does
  summary: does what the demos do (largest gap torso_vx 0.13 spreads, limit 2.00; demos against demos 0.25; episodes 894 steps, the demos' 945)
  largest_gap: 0.130700836
  largest_gap_state: torso_vx
  mean_gap: 0.04069225126
  demos_against_demos_gap: 0.2502816266
  gap_limit: 2
  episode_length: 893.8333333
  demo_episode_length: 945.3933333
  length_ratio: 0.9454618536
  min_length_ratio: 0.8
  episodes: 30
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [torso_vx, 0.130700836, 4.540547307, 4.361261825, 1.371979338]
    - [torso_qy, 0.1109162164, -0.03939029582, -0.02459899492, 0.1408522985]
    - [ankle_2_vel, 0.08879760595, -0.01499764309, -0.01961181389, 0.5228525854]
    - [ankle_3_vel, 0.08672895089, -0.01716557418, -0.02092848612, 0.5999278266]
    - [hip_3, 0.08042108028, 0.3637034562, 0.3412804181, 0.2803640517]
    - [ankle_3, 0.06749341581, -0.5399974948, -0.5477775004, 0.120744481]
    - [torso_qz, 0.05418685776, -0.3292982868, -0.3232801768, 0.1177105791]
    - [torso_qx, 0.05355010142, -0.01255824621, -0.01194339343, 0.1311486915]
    - [torso_qw, 0.05277438123, 0.9099063255, 0.9009639679, 0.1791953431]
    - [ankle_2, 0.05129961839, -0.5380754275, -0.5436556633, 0.1165197722]
    - [ankle_1, 0.03871104915, 0.5977625611, 0.591682138, 0.1735786946]
    - [hip_3_vel, 0.03413908102, -0.004467640091, -0.004364371586, 2.685813019]
    - [ankle_4, 0.03136589298, 0.5983851017, 0.6029432449, 0.1459700233]
    - [torso_z, 0.02903665315, 0.5650574722, 0.5624777662, 0.1162872199]
    - [torso_wz, 0.02730678842, -0.031111109, -0.02727260001, 0.9339403828]
    - [ankle_1_vel, 0.02603340566, 0.03756843349, 0.0393410722, 2.359641435]
    - [torso_vy, 0.01884173246, 0.1858335253, 0.1769929321, 0.8661827611]
    - [hip_1_vel, 0.01819279206, -0.003751954042, -0.004588067, 1.448174716]
    - [hip_4_vel, 0.01493549963, 0.05318104809, 0.04450282067, 5.805764689]
    - [hip_1, 0.01485975782, 0.4844841531, 0.4832453033, 0.09528108061]
    - [torso_wx, 0.01391517679, 0.005189973966, 0.007392855199, 1.150471362]
    - [torso_vz, 0.01187040043, -0.0002253703084, -6.671019255e-05, 1.07726699]
    - [hip_2_vel, 0.01081663693, 0.02177415349, 0.0210652699, 5.918889482]
    - [torso_wy, 0.0102285665, -0.01719138125, -0.01119434483, 1.268328066]
    - [hip_2, 0.009695310916, -0.05751637875, -0.05397460884, 0.4399711946]
    - [ankle_4_vel, 0.007139199809, 0.02866698424, 0.02707798033, 2.658547183]
    - [hip_4, 0.00473377635, 0.08353418397, 0.08488149263, 0.4258034302]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
wall_s: 66.6933895
evaluated_run:
  directory: runs/ant_s5000
  state: done
  completed_iterations: 75

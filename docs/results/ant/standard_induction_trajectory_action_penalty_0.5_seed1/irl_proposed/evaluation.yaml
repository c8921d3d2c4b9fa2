# treward evaluate --reward runs/ant_standard_induction_trajectory_action_penalty_0.5_seed1/reward.yaml --policy runs/ant_standard_induction_trajectory_action_penalty_0.5_seed1/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -5.315*ankle_3_vel + 0.518*ankle_4_vel - 210*ankle_3_vel^2 + 76.11*ankle_3_vel*ankle_4_vel - 36.83*ankle_3_vel^2*ankle_4_vel - 7.797*ankle_1 + 0.07127*torso_vz + 0.3175*torso_wx + 5.726*ankle_1*torso_vz + 0.6296*ankle_1*torso_wx + 130.4*torso_vz*torso_wx + 342.5*ankle_1*torso_vz*torso_wx + 100.2*torso_z - 0.02761*torso_z*torso_vz + 1.144*torso_z*torso_wx + 355.3*torso_z*torso_vz*torso_wx + 0.696*hip_2 + 160.2*torso_vx - 8.031*hip_2*torso_vx - 12.84*torso_z*ankle_4_vel + 3.734*torso_qy*hip_1_vel*ankle_2_vel + 26.26*torso_qx*hip_1_vel^2 - 148.4*ankle_4*ankle_2_vel^2 + 118.3*ankle_3*ankle_2_vel^2 - 97.28*torso_qz*hip_1_vel*ankle_2_vel + 42.1*ankle_3*hip_1_vel*ankle_2_vel + 0.7881*torso_qw*hip_2*ankle_4 + 1.199*torso_qw*hip_2*ankle_3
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
  policy_file: runs/ant_standard_induction_trajectory_action_penalty_0.5_seed1/policy.bin
  pooled:
    episodes: 30
    return_mean: 21.7733907
    return_std: 178.1406257
    mean_x_velocity: 0.8402290694
    mean_length: 845.5666667
  std_of_seed_means: 27.30652141
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: -0.5578403646
        return_std: 119.0575083
        mean_x_velocity: 0.7797081414
        mean_length: 851.9
        returns: [-163.8056869, 133.5088469, 11.75741746, 55.87480699, 78.49039537, -75.16857469, 70.68094226, -252.348322, 22.02421121, 113.4075597]
        x_velocities: [0.6323123214, 1.135466201, 1.223368847, 0.6825510315, 0.7353903065, 0.3694621391, 0.9644712307, 0.06192264541, 0.9904645658, 1.001672125]
        lengths: [1000, 1000, 29, 1000, 1000, 1000, 1000, 1000, 651, 839]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 5.654280533
        return_std: 233.7701476
        mean_x_velocity: 0.8774841435
        mean_length: 782.6
        returns: [-51.9624725, 164.67244, 10.5305803, -648.2958184, 173.2944697, 178.3252752, 145.3480831, 113.9477917, -4.212356816, -25.10518707]
        x_velocities: [0.7194255783, 1.134909283, 0.9051984793, 0.08547837539, 1.123427726, 1.089950573, 1.016879723, 1.015873039, 0.7932530264, 0.8904456309]
        lengths: [274, 1000, 491, 1000, 1000, 1000, 1000, 880, 181, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 60.22373193
        return_std: 155.377402
        mean_x_velocity: 0.8634949234
        mean_length: 902.2
        returns: [188.3225221, 139.8949845, 135.8191895, 225.0455081, 0.141519486, -332.1239455, 123.0829832, -75.20209641, 59.92540483, 137.3312494]
        x_velocities: [1.063745356, 1.05533524, 1.044216367, 1.131754885, 0.6177927433, 0.07239805752, 1.026191047, 0.6368094557, 0.9972268736, 0.9894792094]
        lengths: [1000, 1000, 1000, 1000, 22, 1000, 1000, 1000, 1000, 1000]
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
return_ratio: 0.00533318079
learned_return_gap: 46957.31588
correlation:
  pearson: 0.8756707499
  pearson_without_learner: 0.9935407091
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 99928.42663, 1000]
    - [expert_policy_rollouts, 4618.571769, 101196.3614, 1000]
    - [expert_policy_rollouts, 4713.150117, 102716.8899, 1000]
    - [expert_policy_rollouts, 4584.819919, 99514.66567, 1000]
    - [expert_policy_rollouts, 3115.990905, 73945.93067, 1000]
    - [expert_policy_rollouts, 4323.493769, 97482.66898, 1000]
    - [expert_policy_rollouts, 1426.172141, 32072.0086, 344]
    - [expert_policy_rollouts, 4687.118011, 101137.0191, 1000]
    - [expert_policy_rollouts, 4526.001707, 100145.0936, 1000]
    - [expert_policy_rollouts, 4421.071121, 99340.36565, 1000]
    - [expert_policy_rollouts, 4721.75916, 102460.479, 1000]
    - [expert_policy_rollouts, 4462.975749, 99199.73382, 1000]
    - [expert_policy_rollouts, 4487.33758, 98939.83245, 1000]
    - [expert_policy_rollouts, 4743.405292, 102621.9128, 1000]
    - [expert_policy_rollouts, 1663.398642, 38505.6139, 415]
    - [expert_policy_rollouts, 4503.060514, 98887.33353, 1000]
    - [expert_policy_rollouts, 4874.589955, 105351.8736, 1000]
    - [expert_policy_rollouts, 4596.771937, 101321.2428, 1000]
    - [expert_policy_rollouts, 4438.499485, 100349.5163, 1000]
    - [expert_policy_rollouts, 4386.935092, 97651.17718, 1000]
    - [expert_policy_rollouts, 4715.277705, 102334.9659, 1000]
    - [expert_policy_rollouts, 4710.338422, 102334.1647, 1000]
    - [expert_policy_rollouts, 4475.328624, 98789.41474, 1000]
    - [expert_policy_rollouts, 4564.392425, 100123.0522, 1000]
    - [expert_policy_rollouts, 4239.173107, 94278.69099, 1000]
    - [expert_policy_rollouts, 4559.725431, 100656.003, 1000]
    - [expert_policy_rollouts, 4430.643557, 98875.26958, 1000]
    - [expert_policy_rollouts, 4546.42194, 100007.0836, 1000]
    - [expert_policy_rollouts, 4338.351627, 97710.76548, 1000]
    - [expert_policy_rollouts, 4547.180916, 100763.8737, 1000]
    - [expert_policy_rollouts, 4686.01603, 102647.2328, 1000]
    - [expert_policy_rollouts, 4269.014017, 95931.95004, 1000]
    - [expert_policy_rollouts, 4401.10552, 99008.90237, 1000]
    - [expert_policy_rollouts, 4451.760018, 98519.19668, 1000]
    - [expert_policy_rollouts, 4457.259455, 98070.80031, 1000]
    - [expert_policy_rollouts, 4158.123039, 95052.71855, 1000]
    - [expert_policy_rollouts, 4537.628368, 99278.6499, 1000]
    - [expert_policy_rollouts, 4385.821469, 97982.40604, 1000]
    - [expert_policy_rollouts, 4428.636578, 99173.67909, 1000]
    - [expert_policy_rollouts, 4426.368508, 99203.76499, 1000]
    - [expert_policy_rollouts, 4567.278251, 100409.0601, 1000]
    - [expert_policy_rollouts, 4564.998239, 99730.35094, 1000]
    - [expert_policy_rollouts, 4654.572562, 101849.3792, 1000]
    - [expert_policy_rollouts, 1063.799356, 24044.60902, 252]
    - [expert_policy_rollouts, 2925.405078, 63682.2598, 1000]
    - [expert_policy_rollouts, 4642.035398, 100107.9557, 1000]
    - [expert_policy_rollouts, 4451.679536, 99004.76517, 1000]
    - [expert_policy_rollouts, 4328.118637, 97184.32244, 1000]
    - [expert_policy_rollouts, 4492.387946, 99329.44964, 1000]
    - [expert_policy_rollouts, 4689.797765, 102099.3507, 1000]
    - [non_expert_demos, 560.291428, 35853.24397, 1000]
    - [non_expert_demos, 851.0480317, 35914.77635, 1000]
    - [non_expert_demos, 295.8808268, 35320.99696, 1000]
    - [non_expert_demos, 841.5335258, 35833.84578, 1000]
    - [non_expert_demos, 851.8970256, 35974.25573, 1000]
    - [non_expert_demos, 852.7809493, 36010.11368, 1000]
    - [non_expert_demos, 451.744037, 36111.89348, 1000]
    - [non_expert_demos, 824.6002671, 35993.11078, 1000]
    - [non_expert_demos, 842.6573053, 36000.39072, 1000]
    - [non_expert_demos, 825.3701471, 35903.26025, 1000]
    - [non_expert_demos, 839.8825528, 36087.47966, 1000]
    - [non_expert_demos, 813.6113791, 35827.54778, 1000]
    - [non_expert_demos, 829.7060302, 35901.9538, 1000]
    - [non_expert_demos, 846.6551972, 35917.7238, 1000]
    - [non_expert_demos, 817.6618984, 35826.38228, 1000]
    - [non_expert_demos, 845.9031692, 36114.02847, 1000]
    - [non_expert_demos, 845.2692949, 35723.40198, 1000]
    - [non_expert_demos, 821.2874739, 35729.23699, 1000]
    - [non_expert_demos, 829.1927565, 35775.76439, 1000]
    - [non_expert_demos, 845.245289, 35921.85968, 1000]
    - [learner_rollouts, -59.1918746, 58613.28935, 1000]
    - [learner_rollouts, 186.1063594, 60982.86348, 1000]
    - [learner_rollouts, 105.1490275, 20199.14217, 319]
    - [learner_rollouts, -114.4067119, 19020.61142, 1000]
    - [learner_rollouts, 80.89998167, 60527.41054, 1000]
    - [learner_rollouts, -11.81833987, 58101.34733, 1000]
    - [learner_rollouts, 183.5646847, 60855.81431, 1000]
    - [learner_rollouts, -255.8332538, 29804.85972, 1000]
    - [learner_rollouts, -93.81547018, 22415.55822, 408]
    - [learner_rollouts, -880.9691496, 17935.83888, 1000]
    - [learner_rollouts, 22.16713315, 8952.656847, 142]
    - [learner_rollouts, 121.9568493, 61155.46094, 1000]
    - [learner_rollouts, -0.5871207119, 44540.3981, 1000]
    - [learner_rollouts, -499.7259073, 30595.25163, 1000]
    - [learner_rollouts, -798.5705541, 23574.9518, 1000]
    - [learner_rollouts, -137.9760932, 45690.52643, 1000]
    - [learner_rollouts, 36.72210264, 59027.83991, 1000]
    - [learner_rollouts, 26.17596517, 36262.177, 609]
    - [learner_rollouts, 79.34649753, 60337.77481, 1000]
    - [learner_rollouts, 169.9392646, 59647.8395, 1000]
    - [learner_rollouts, 130.1884161, 61411.83447, 1000]
    - [learner_rollouts, 101.863859, 60889.8235, 1000]
    - [learner_rollouts, 178.177174, 61413.27836, 1000]
    - [learner_rollouts, 154.4387084, 58135.15979, 959]
    - [learner_rollouts, -320.9308842, 38987.95242, 1000]
    - [learner_rollouts, -236.3055866, 55349.99645, 1000]
    - [learner_rollouts, 218.2520744, 52736.66912, 844]
    - [learner_rollouts, 109.3633033, 60021.72681, 1000]
    - [learner_rollouts, 92.00807087, 23692.8468, 369]
    - [learner_rollouts, -279.0148299, 55051.43553, 1000]
    - [learner_rollouts, -397.2436226, 26566.96149, 1000]
    - [learner_rollouts, -3.194470955, 343.0439427, 9]
    - [learner_rollouts, -54.53045278, 58720.85244, 1000]
    - [learner_rollouts, -58.5383321, 59183.93552, 1000]
    - [learner_rollouts, 130.3710458, 27671.30234, 438]
    - [learner_rollouts, 74.5001799, 60299.28206, 1000]
    - [learner_rollouts, -596.2405519, 25375.74894, 1000]
    - [learner_rollouts, -225.4118927, 30512.21175, 1000]
    - [learner_rollouts, -1033.995548, 16738.79981, 1000]
    - [learner_rollouts, -319.6500488, 16872.63574, 1000]
    - [learner_rollouts, -176.8634861, 36570.43085, 1000]
    - [learner_rollouts, -175.0838923, 56164.02997, 1000]
    - [learner_rollouts, 108.0128004, 60457.98762, 1000]
    - [learner_rollouts, 97.80050339, 60420.06725, 1000]
    - [learner_rollouts, 124.1807976, 51297.131, 828]
    - [learner_rollouts, 53.42054958, 50515.55194, 1000]
    - [learner_rollouts, 87.49296861, 59485.83471, 1000]
    - [learner_rollouts, -108.1175757, 36298.26138, 646]
    - [learner_rollouts, -305.6289631, 33190.0656, 1000]
    - [learner_rollouts, 176.4428191, 62240.35925, 1000]
    - [learner_rollouts, -82.9442213, 48712.96092, 842]
    - [learner_rollouts, -69.11494256, 44046.52744, 1000]
    - [learner_rollouts, 9.070481661, 923.4456343, 16]
    - [learner_rollouts, 149.1834078, 61757.87504, 1000]
    - [learner_rollouts, -545.5462365, 45024.57487, 1000]
    - [learner_rollouts, 103.1448079, 59585.64067, 1000]
    - [learner_rollouts, 74.06201009, 48861.25848, 1000]
    - [learner_rollouts, 170.7481649, 61341.74123, 1000]
    - [learner_rollouts, 51.02448195, 49630.20822, 830]
    - [learner_rollouts, -262.2389776, 29312.0286, 1000]
    - [learner_rollouts, -173.6167708, 42672.68962, 1000]
    - [learner_rollouts, 110.4567529, 61406.18021, 1000]
    - [learner_rollouts, 144.7087942, 59908.08396, 1000]
    - [learner_rollouts, 138.1691488, 60732.5782, 1000]
    - [learner_rollouts, 75.56558889, 58653.22837, 1000]
    - [learner_rollouts, 9.83267116, 59161.27088, 1000]
    - [learner_rollouts, 175.6892786, 60433.16337, 1000]
    - [learner_rollouts, -218.0723291, 29261.02628, 1000]
    - [learner_rollouts, 20.3183857, 43711.47061, 741]
    - [learner_rollouts, 46.21400814, 59803.67606, 1000]
    - [learner_rollouts, 92.12855692, 60754.98284, 1000]
    - [learner_rollouts, 199.6795841, 62613.54257, 1000]
    - [learner_rollouts, 36.5313658, 59937.03506, 1000]
    - [learner_rollouts, 210.177062, 62623.68115, 1000]
    - [learner_rollouts, 332.3604611, 63480.21022, 1000]
    - [learner_rollouts, 118.8887486, 47881.87007, 791]
    - [learner_rollouts, 60.36798654, 60832.85904, 1000]
    - [learner_rollouts, 68.22443633, 57263.78535, 1000]
    - [learner_rollouts, 110.3293337, 60035.20407, 1000]
    - [learner_rollouts, 32.31978948, 36779.15043, 606]
wasserstein:
  w1: 1.305353434
  w2: 1.34268698
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 25367
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 62.00834871

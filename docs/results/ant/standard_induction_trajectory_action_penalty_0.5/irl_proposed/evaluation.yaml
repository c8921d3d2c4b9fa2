# treward evaluate --reward runs/ant_induction_trajectory_ap05/reward.yaml --policy runs/ant_induction_trajectory_ap05/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -6.06*ankle_3_vel + 0.5708*ankle_4_vel - 286.1*ankle_3_vel^2 + 51.04*ankle_3_vel*ankle_4_vel - 21.78*ankle_3_vel^2*ankle_4_vel - 18.37*ankle_1 + 0.03796*torso_vz - 0.2209*torso_wx + 0.2686*ankle_1*torso_vz - 14.8*ankle_1*torso_wx + 90.45*torso_vz*torso_wx + 166.8*ankle_1*torso_vz*torso_wx + 72.42*torso_z - 0.1257*torso_z*torso_vz - 1.329*torso_z*torso_wx + 207.3*torso_z*torso_vz*torso_wx - 1.069*hip_2 + 157.2*torso_vx - 9.32*hip_2*torso_vx - 12.25*torso_z*ankle_4_vel + 32.94*torso_qx*hip_1_vel*ankle_2_vel - 230.3*ankle_4*ankle_2_vel^2 + 97.94*torso_qx*hip_1_vel*ankle_4_vel - 204.9*ankle_3*torso_wz*hip_1_vel + 17.9*torso_qz*hip_2*ankle_4 + 16.94*torso_qz^2*hip_2 + 14.55*hip_4*ankle_4^2 + 0.3421*torso_qz*hip_4*ankle_4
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
  policy_file: runs/ant_induction_trajectory_ap05/policy.bin
  pooled:
    episodes: 30
    return_mean: 59.23195346
    return_std: 358.0247841
    mean_x_velocity: 0.8607755805
    mean_length: 861.7666667
  std_of_seed_means: 95.53557172
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: -8.547826501
        return_std: 464.8660557
        mean_x_velocity: 0.8412644778
        mean_length: 864
        returns: [-747.703348, 270.9929272, 195.8613911, 321.476486, 295.912242, -1087.670146, 114.1737591, 183.3644067, 219.5981924, 148.515825]
        x_velocities: [0.09248472596, 0.996691923, 0.957298025, 1.089080691, 1.012926361, 0.2825104725, 1.019098918, 0.9413620574, 0.9826822467, 1.038509357]
        lengths: [1000, 1000, 1000, 922, 1000, 1000, 437, 1000, 806, 475]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -8.095715648
        return_std: 361.8790102
        mean_x_velocity: 0.7622329437
        mean_length: 956.8
        returns: [-580.6174956, 140.0374412, 205.5710739, 174.9747655, -783.1745463, 232.8984856, 235.7802709, -165.8759764, 119.3638012, 340.0850235]
        x_velocities: [0.04668777087, 0.965099645, 0.9706554608, 0.9310896983, 0.3667481264, 0.9548855272, 0.9699553218, 0.4955413977, 0.878617487, 1.043049002]
        lengths: [1000, 568, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 194.3394025
        return_std: 100.5347404
        mean_x_velocity: 0.9788293199
        mean_length: 764.5
        returns: [191.1244877, 241.7622553, 369.3102464, 95.98580313, 139.6488325, 243.7496992, 30.44761996, 80.43276811, 268.6077023, 282.3246108]
        x_velocities: [0.8767881595, 0.9995481277, 1.05311722, 1.084819939, 0.9832378268, 0.9748921521, 0.8981592767, 0.9221751776, 0.9952262759, 1.000329044]
        lengths: [933, 1000, 1000, 276, 682, 984, 266, 504, 1000, 1000]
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
return_ratio: 0.01450829229
learned_return_gap: 41483.32139
correlation:
  pearson: 0.8684567807
  pearson_without_learner: 0.9968424134
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 84186.57702, 1000]
    - [expert_policy_rollouts, 4618.571769, 85479.74196, 1000]
    - [expert_policy_rollouts, 4713.150117, 86765.15252, 1000]
    - [expert_policy_rollouts, 4584.819919, 83939.68943, 1000]
    - [expert_policy_rollouts, 3115.990905, 59989.1033, 1000]
    - [expert_policy_rollouts, 4323.493769, 81576.70722, 1000]
    - [expert_policy_rollouts, 1426.172141, 26881.12378, 344]
    - [expert_policy_rollouts, 4687.118011, 85459.71973, 1000]
    - [expert_policy_rollouts, 4526.001707, 84051.96395, 1000]
    - [expert_policy_rollouts, 4421.071121, 83264.77435, 1000]
    - [expert_policy_rollouts, 4721.75916, 86521.84057, 1000]
    - [expert_policy_rollouts, 4462.975749, 83333.55924, 1000]
    - [expert_policy_rollouts, 4487.33758, 83061.63212, 1000]
    - [expert_policy_rollouts, 4743.405292, 86691.94043, 1000]
    - [expert_policy_rollouts, 1663.398642, 31971.22878, 415]
    - [expert_policy_rollouts, 4503.060514, 83245.67818, 1000]
    - [expert_policy_rollouts, 4874.589955, 89213.24769, 1000]
    - [expert_policy_rollouts, 4596.771937, 85236.67912, 1000]
    - [expert_policy_rollouts, 4438.499485, 84028.22857, 1000]
    - [expert_policy_rollouts, 4386.935092, 81811.125, 1000]
    - [expert_policy_rollouts, 4715.277705, 86582.61066, 1000]
    - [expert_policy_rollouts, 4710.338422, 86549.15835, 1000]
    - [expert_policy_rollouts, 4475.328624, 83011.26501, 1000]
    - [expert_policy_rollouts, 4564.392425, 84354.27834, 1000]
    - [expert_policy_rollouts, 4239.173107, 78973.38015, 1000]
    - [expert_policy_rollouts, 4559.725431, 84675.05689, 1000]
    - [expert_policy_rollouts, 4430.643557, 82957.66893, 1000]
    - [expert_policy_rollouts, 4546.42194, 84012.28094, 1000]
    - [expert_policy_rollouts, 4338.351627, 81672.82181, 1000]
    - [expert_policy_rollouts, 4547.180916, 84627.97407, 1000]
    - [expert_policy_rollouts, 4686.01603, 86482.45633, 1000]
    - [expert_policy_rollouts, 4269.014017, 80187.12693, 1000]
    - [expert_policy_rollouts, 4401.10552, 82864.21413, 1000]
    - [expert_policy_rollouts, 4451.760018, 82634.11322, 1000]
    - [expert_policy_rollouts, 4457.259455, 82476.07654, 1000]
    - [expert_policy_rollouts, 4158.123039, 79149.07061, 1000]
    - [expert_policy_rollouts, 4537.628368, 83691.33772, 1000]
    - [expert_policy_rollouts, 4385.821469, 82136.67935, 1000]
    - [expert_policy_rollouts, 4428.636578, 82999.63213, 1000]
    - [expert_policy_rollouts, 4426.368508, 83072.43224, 1000]
    - [expert_policy_rollouts, 4567.278251, 84661.87317, 1000]
    - [expert_policy_rollouts, 4564.998239, 84067.61302, 1000]
    - [expert_policy_rollouts, 4654.572562, 86017.79276, 1000]
    - [expert_policy_rollouts, 1063.799356, 20060.95416, 252]
    - [expert_policy_rollouts, 2925.405078, 50824.80734, 1000]
    - [expert_policy_rollouts, 4642.035398, 84600.88338, 1000]
    - [expert_policy_rollouts, 4451.679536, 82976.72453, 1000]
    - [expert_policy_rollouts, 4328.118637, 81272.80462, 1000]
    - [expert_policy_rollouts, 4492.387946, 83347.0894, 1000]
    - [expert_policy_rollouts, 4689.797765, 86138.50249, 1000]
    - [non_expert_demos, 560.291428, 19210.56088, 1000]
    - [non_expert_demos, 851.0480317, 14393.24879, 1000]
    - [non_expert_demos, 295.8808268, 19278.61236, 1000]
    - [non_expert_demos, 841.5335258, 14169.32675, 1000]
    - [non_expert_demos, 851.8970256, 13970.31658, 1000]
    - [non_expert_demos, 852.7809493, 14387.06733, 1000]
    - [non_expert_demos, 451.744037, 18310.21778, 1000]
    - [non_expert_demos, 824.6002671, 14129.81438, 1000]
    - [non_expert_demos, 842.6573053, 14518.2128, 1000]
    - [non_expert_demos, 825.3701471, 13802.69395, 1000]
    - [non_expert_demos, 839.8825528, 14036.68395, 1000]
    - [non_expert_demos, 813.6113791, 13684.42768, 1000]
    - [non_expert_demos, 829.7060302, 13821.20259, 1000]
    - [non_expert_demos, 846.6551972, 14384.5421, 1000]
    - [non_expert_demos, 817.6618984, 13888.5484, 1000]
    - [non_expert_demos, 845.9031692, 14074.98992, 1000]
    - [non_expert_demos, 845.2692949, 14046.65115, 1000]
    - [non_expert_demos, 821.2874739, 14853.81255, 1000]
    - [non_expert_demos, 829.1927565, 13753.79908, 1000]
    - [non_expert_demos, 845.245289, 14321.08848, 1000]
    - [learner_rollouts, 146.9390221, 44328.54982, 1000]
    - [learner_rollouts, 296.7995303, 45760.70851, 1000]
    - [learner_rollouts, 268.467482, 46239.66473, 1000]
    - [learner_rollouts, 181.9545615, 44473.38929, 1000]
    - [learner_rollouts, -601.8207704, 22381.33977, 1000]
    - [learner_rollouts, -1452.741941, 26550.90962, 1000]
    - [learner_rollouts, 267.7023816, 36833.52734, 793]
    - [learner_rollouts, 91.5958433, 33424.53493, 751]
    - [learner_rollouts, 293.9305467, 46233.96582, 1000]
    - [learner_rollouts, 18.00717375, 39952.94339, 1000]
    - [learner_rollouts, 120.4709852, 19709.37316, 434]
    - [learner_rollouts, 333.6680043, 46927.59323, 1000]
    - [learner_rollouts, 213.7257415, 45008.5157, 1000]
    - [learner_rollouts, 200.2513315, 45248.3247, 1000]
    - [learner_rollouts, 14.48501463, 1563.144627, 37]
    - [learner_rollouts, -4.958192937, 1421.394915, 35]
    - [learner_rollouts, 278.2224967, 46133.45871, 1000]
    - [learner_rollouts, -7.045966801, 3313.931935, 85]
    - [learner_rollouts, 124.6096513, 24784.47393, 562]
    - [learner_rollouts, 110.8556465, 22794.79891, 501]
    - [learner_rollouts, 229.2101531, 45463.34461, 1000]
    - [learner_rollouts, 183.2898378, 37882.48747, 849]
    - [learner_rollouts, 269.7376726, 46186.61289, 1000]
    - [learner_rollouts, 175.0113905, 44488.02853, 1000]
    - [learner_rollouts, 335.3460842, 46622.84055, 1000]
    - [learner_rollouts, 42.11851528, 41109.25765, 1000]
    - [learner_rollouts, -251.8711148, 26822.714, 1000]
    - [learner_rollouts, 277.2465194, 45804.53428, 1000]
    - [learner_rollouts, 197.0186735, 45191.77923, 1000]
    - [learner_rollouts, -10.25919762, 467.9972882, 16]
    - [learner_rollouts, -225.5928501, 27428.17175, 1000]
    - [learner_rollouts, 347.1045274, 47019.62845, 1000]
    - [learner_rollouts, 126.1113722, 44551.76134, 1000]
    - [learner_rollouts, 311.5353338, 46713.6001, 1000]
    - [learner_rollouts, 354.2487598, 46208.86402, 1000]
    - [learner_rollouts, 42.78508186, 14038.88865, 319]
    - [learner_rollouts, 270.1849187, 31755.47997, 665]
    - [learner_rollouts, -8.930530912, 6920.295715, 166]
    - [learner_rollouts, -1.519060966, 666.0588342, 20]
    - [learner_rollouts, 66.50337961, 16504.53509, 370]
    - [learner_rollouts, 321.3378967, 46495.49913, 1000]
    - [learner_rollouts, 3.681251882, 2677.282751, 64]
    - [learner_rollouts, -29.46668524, 43099.7908, 1000]
    - [learner_rollouts, 254.7827458, 45984.52025, 1000]
    - [learner_rollouts, -1172.68987, 26487.9812, 1000]
    - [learner_rollouts, 221.3840862, 45808.73479, 1000]
    - [learner_rollouts, 110.0187232, 26228.02744, 576]
    - [learner_rollouts, 183.6911509, 45543.03634, 1000]
    - [learner_rollouts, 291.1834324, 38388.06147, 815]
    - [learner_rollouts, 159.8190557, 26563.62909, 572]
    - [learner_rollouts, -1055.699555, 14899.34812, 1000]
    - [learner_rollouts, 129.0099694, 33772.21693, 762]
    - [learner_rollouts, 113.7149616, 14654.3192, 319]
    - [learner_rollouts, 169.8981891, 44607.95458, 1000]
    - [learner_rollouts, 2.675561334, 1088.210908, 29]
    - [learner_rollouts, -170.6902606, 30945.64458, 1000]
    - [learner_rollouts, 302.1032702, 46359.23364, 1000]
    - [learner_rollouts, 179.8683582, 32365.80571, 1000]
    - [learner_rollouts, 237.4887003, 30361.65268, 651]
    - [learner_rollouts, 136.0438595, 23646.53429, 516]
    - [learner_rollouts, 306.1316859, 46708.5981, 1000]
    - [learner_rollouts, 279.6608315, 45536.25648, 1000]
    - [learner_rollouts, 250.8116596, 45580.61918, 1000]
    - [learner_rollouts, -7.66207912, 221.8282191, 12]
    - [learner_rollouts, -1223.306903, 20410.18171, 1000]
    - [learner_rollouts, 265.1965729, 45466.2502, 995]
    - [learner_rollouts, -7.728724124, 9159.222773, 216]
    - [learner_rollouts, 145.9671456, 22955.14074, 502]
    - [learner_rollouts, 283.8082867, 46278.30754, 1000]
    - [learner_rollouts, 232.7310932, 45523.56732, 1000]
    - [learner_rollouts, 245.5899198, 45547.79767, 1000]
    - [learner_rollouts, -615.2172267, 36569.03308, 1000]
    - [learner_rollouts, -9.62717613, 483.3508364, 15]
    - [learner_rollouts, 254.2565538, 45855.67679, 1000]
    - [learner_rollouts, 279.532854, 45749.86984, 1000]
    - [learner_rollouts, 254.4473769, 46222.93562, 1000]
    - [learner_rollouts, 268.4702, 45981.10476, 1000]
    - [learner_rollouts, 264.8599841, 45895.47373, 1000]
    - [learner_rollouts, 40.52484421, 34606.5506, 1000]
    - [learner_rollouts, 200.9980622, 33066.58001, 723]
wasserstein:
  w1: 1.496717139
  w2: 1.512738475
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 25853
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 50.99984646

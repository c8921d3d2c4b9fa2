# treward evaluate --reward runs/ant_induction_seed0/reward.yaml --policy runs/ant_induction_seed0/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
reward_expression: -3.893*ankle_3_vel + 0.4555*ankle_4_vel - 308.9*ankle_3_vel^2 + 42.07*ankle_3_vel*ankle_4_vel + 8.479*ankle_3_vel^2*ankle_4_vel + 17.62*ankle_1 - 0.01452*torso_vz + 0.3543*torso_wx + 9.133*ankle_1*torso_vz + 10.51*ankle_1*torso_wx + 140.1*torso_vz*torso_wx + 424.2*ankle_1*torso_vz*torso_wx + 181.5*torso_z - 0.2185*torso_z*torso_vz + 1.621*torso_z*torso_wx + 401.4*torso_z*torso_vz*torso_wx - 1.185*hip_2 + 162.7*torso_vx - 8.475*hip_2*torso_vx - 12.24*torso_z*ankle_4_vel + 180.5*ankle_1*ankle_3*ankle_4 + 198.9*ankle_1*ankle_2*ankle_4 + 20.28*torso_qz*ankle_3^2 + 42.92*torso_qz*ankle_3*ankle_4 - 12.27*torso_qw*ankle_3^2 - 25.89*torso_qw*hip_1*ankle_3 + 3.255*torso_qz*ankle_2*ankle_3 + 3.444*torso_qz*ankle_2^2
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
  policy_file: runs/ant_induction_seed0/policy.bin
  pooled:
    episodes: 30
    return_mean: -841.9087221
    return_std: 596.85165
    mean_x_velocity: 0.1874691305
    mean_length: 691.6666667
  std_of_seed_means: 64.24657836
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: -805.3977944
        return_std: 445.1328345
        mean_x_velocity: 0.1922158148
        mean_length: 773.1
        returns: [-1168.038485, -575.6910703, -1405.102125, -1233.435947, -305.5798836, -968.2541976, -911.4062742, -207.8004175, -1165.852853, -112.8166906]
        x_velocities: [0.05943019544, 0.2111498168, 0.145879135, 0.01216322555, 0.3111854011, 0.2079998015, 0.07169534556, 0.3706956425, 0.06992128885, 0.4620382959]
        lengths: [1000, 1000, 1000, 1000, 345, 1000, 1000, 241, 1000, 145]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -932.21728
        return_std: 597.7193413
        mean_x_velocity: 0.1346576089
        mean_length: 736
        returns: [-23.81371509, -1515.906197, -69.69325855, -1243.703313, -879.2193052, -1319.648845, -1341.861637, -1809.428891, -873.8448438, -245.0527942]
        x_velocities: [0.274125071, 0.04818563522, 0.4582014191, 0.03007265421, -0.01688281379, 0.1172299997, 0.03057561417, 0.08575620693, 0.06034043336, 0.2589718696]
        lengths: [21, 1000, 80, 1000, 1000, 1000, 1000, 1000, 1000, 259]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: -788.1110918
        return_std: 707.7437083
        mean_x_velocity: 0.2355339677
        mean_length: 565.9
        returns: [-89.70065887, -193.1233771, -1822.156895, -1777.507307, -50.74806818, -1140.183057, -1286.28498, -147.0582366, -65.9225889, -1308.42575]
        x_velocities: [0.4952804005, 0.3211629617, -0.01495207773, 0.03208725476, 0.3062057942, 0.06946569439, 0.1769966939, 0.5361512512, 0.4017411916, 0.03120051248]
        lengths: [112, 226, 1000, 1000, 48, 1000, 1000, 193, 80, 1000]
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
return_ratio: -0.2062173726
correlation:
  pearson: 0.8435459696
  pearson_without_learner: 0.9883986771
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 133249.1658, 1000]
    - [expert_policy_rollouts, 4618.571769, 134545.7942, 1000]
    - [expert_policy_rollouts, 4713.150117, 135775.2371, 1000]
    - [expert_policy_rollouts, 4584.819919, 132215.5536, 1000]
    - [expert_policy_rollouts, 3115.990905, 87006.02715, 1000]
    - [expert_policy_rollouts, 4323.493769, 130806.5154, 1000]
    - [expert_policy_rollouts, 1426.172141, 43458.22179, 344]
    - [expert_policy_rollouts, 4687.118011, 134029.7259, 1000]
    - [expert_policy_rollouts, 4526.001707, 133754.0913, 1000]
    - [expert_policy_rollouts, 4421.071121, 133044.3158, 1000]
    - [expert_policy_rollouts, 4721.75916, 135610.4916, 1000]
    - [expert_policy_rollouts, 4462.975749, 132880.7884, 1000]
    - [expert_policy_rollouts, 4487.33758, 131478.692, 1000]
    - [expert_policy_rollouts, 4743.405292, 135657.1913, 1000]
    - [expert_policy_rollouts, 1663.398642, 52643.04914, 415]
    - [expert_policy_rollouts, 4503.060514, 131980.1272, 1000]
    - [expert_policy_rollouts, 4874.589955, 138953.2645, 1000]
    - [expert_policy_rollouts, 4596.771937, 135133.8097, 1000]
    - [expert_policy_rollouts, 4438.499485, 134004.0569, 1000]
    - [expert_policy_rollouts, 4386.935092, 130480.0311, 1000]
    - [expert_policy_rollouts, 4715.277705, 135562.9222, 1000]
    - [expert_policy_rollouts, 4710.338422, 135850.3259, 1000]
    - [expert_policy_rollouts, 4475.328624, 131608.7952, 1000]
    - [expert_policy_rollouts, 4564.392425, 133300.4232, 1000]
    - [expert_policy_rollouts, 4239.173107, 126623.1489, 1000]
    - [expert_policy_rollouts, 4559.725431, 134054.0465, 1000]
    - [expert_policy_rollouts, 4430.643557, 131983.8606, 1000]
    - [expert_policy_rollouts, 4546.42194, 133489.0311, 1000]
    - [expert_policy_rollouts, 4338.351627, 131142.4233, 1000]
    - [expert_policy_rollouts, 4547.180916, 134334.3211, 1000]
    - [expert_policy_rollouts, 4686.01603, 135927.7577, 1000]
    - [expert_policy_rollouts, 4269.014017, 129263.5363, 1000]
    - [expert_policy_rollouts, 4401.10552, 132489.9051, 1000]
    - [expert_policy_rollouts, 4451.760018, 131805.2443, 1000]
    - [expert_policy_rollouts, 4457.259455, 131255.1653, 1000]
    - [expert_policy_rollouts, 4158.123039, 127771.9744, 1000]
    - [expert_policy_rollouts, 4537.628368, 131862.2346, 1000]
    - [expert_policy_rollouts, 4385.821469, 131340.3595, 1000]
    - [expert_policy_rollouts, 4428.636578, 132477.3829, 1000]
    - [expert_policy_rollouts, 4426.368508, 132992.9525, 1000]
    - [expert_policy_rollouts, 4567.278251, 133301.7615, 1000]
    - [expert_policy_rollouts, 4564.998239, 132489.37, 1000]
    - [expert_policy_rollouts, 4654.572562, 135100.3475, 1000]
    - [expert_policy_rollouts, 1063.799356, 32487.20891, 252]
    - [expert_policy_rollouts, 2925.405078, 84233.60007, 1000]
    - [expert_policy_rollouts, 4642.035398, 132696.7326, 1000]
    - [expert_policy_rollouts, 4451.679536, 132304.9623, 1000]
    - [expert_policy_rollouts, 4328.118637, 130412.7357, 1000]
    - [expert_policy_rollouts, 4492.387946, 132510.3216, 1000]
    - [expert_policy_rollouts, 4689.797765, 135499.7669, 1000]
    - [non_expert_demos, 560.291428, 28894.61082, 1000]
    - [non_expert_demos, 851.0480317, 27510.91039, 1000]
    - [non_expert_demos, 295.8808268, 56574.15712, 1000]
    - [non_expert_demos, 841.5335258, 27886.18411, 1000]
    - [non_expert_demos, 851.8970256, 28225.82553, 1000]
    - [non_expert_demos, 852.7809493, 27606.56937, 1000]
    - [non_expert_demos, 451.744037, 59316.367, 1000]
    - [non_expert_demos, 824.6002671, 29341.71948, 1000]
    - [non_expert_demos, 842.6573053, 27816.46592, 1000]
    - [non_expert_demos, 825.3701471, 29160.9561, 1000]
    - [non_expert_demos, 839.8825528, 29138.49694, 1000]
    - [non_expert_demos, 813.6113791, 29287.78651, 1000]
    - [non_expert_demos, 829.7060302, 28890.08792, 1000]
    - [non_expert_demos, 846.6551972, 27438.80894, 1000]
    - [non_expert_demos, 817.6618984, 29423.63357, 1000]
    - [non_expert_demos, 845.9031692, 29095.05738, 1000]
    - [non_expert_demos, 845.2692949, 27369.13685, 1000]
    - [non_expert_demos, 821.2874739, 27263.09663, 1000]
    - [non_expert_demos, 829.1927565, 28725.32129, 1000]
    - [non_expert_demos, 845.245289, 27828.87947, 1000]
    - [learner_rollouts, -959.1448412, 52886.58401, 1000]
    - [learner_rollouts, -1187.002304, 56847.86651, 1000]
    - [learner_rollouts, -1085.24185, 57968.65794, 1000]
    - [learner_rollouts, -29.00251222, 5016.644264, 58]
    - [learner_rollouts, -54.09373608, 4777.420423, 60]
    - [learner_rollouts, -409.3935609, 37000.10052, 489]
    - [learner_rollouts, -435.1069602, 50998.17295, 636]
    - [learner_rollouts, -90.61199419, 11870.87039, 142]
    - [learner_rollouts, -107.7241931, 17496.16622, 204]
    - [learner_rollouts, -1075.711033, 54347.31249, 1000]
    - [learner_rollouts, -1370.062071, 46888.94951, 1000]
    - [learner_rollouts, -884.8200295, 60431.34567, 1000]
    - [learner_rollouts, -199.8209824, 12838.63789, 185]
    - [learner_rollouts, -156.2399889, 15221.50503, 191]
    - [learner_rollouts, -686.9875615, 61645.81376, 1000]
    - [learner_rollouts, -1813.010561, 36091.33124, 1000]
    - [learner_rollouts, -60.91535977, 14465.63873, 175]
    - [learner_rollouts, -90.49407293, 15466.31913, 177]
    - [learner_rollouts, -137.5640311, 15538.35102, 204]
    - [learner_rollouts, -670.8039721, 58817.29106, 1000]
    - [learner_rollouts, -1224.143156, 39395.78598, 1000]
    - [learner_rollouts, -1192.528051, 53636.74585, 1000]
    - [learner_rollouts, -1221.642872, 55790.94265, 1000]
    - [learner_rollouts, -893.6461423, 53739.69824, 1000]
    - [learner_rollouts, -74.06785028, 8173.854925, 101]
    - [learner_rollouts, -1168.240152, 53828.2751, 1000]
    - [learner_rollouts, -27.96639834, 5387.817189, 59]
    - [learner_rollouts, -1200.630164, 56181.29398, 1000]
    - [learner_rollouts, -1115.173322, 56600.49198, 1000]
    - [learner_rollouts, -1.143344263, 3446.292035, 37]
    - [learner_rollouts, -1462.737471, 55582.29367, 1000]
    - [learner_rollouts, -441.3839064, 49453.01015, 1000]
    - [learner_rollouts, -472.8230207, 47288.96128, 627]
    - [learner_rollouts, -1094.871106, 58433.33216, 1000]
    - [learner_rollouts, -1485.596013, 57020.63602, 1000]
    - [learner_rollouts, -122.5333524, 15219.20318, 183]
    - [learner_rollouts, -996.6253018, 62380.87142, 1000]
    - [learner_rollouts, -1215.845892, 53654.51489, 1000]
    - [learner_rollouts, -69.21045137, 9719.630154, 118]
    - [learner_rollouts, -81.47563595, 5343.657884, 71]
    - [learner_rollouts, 9.125977573, 1672.843074, 14]
    - [learner_rollouts, -14.93467977, 4932.927127, 57]
    - [learner_rollouts, -748.2937892, 61851.36939, 1000]
    - [learner_rollouts, -51.63130011, 4325.310932, 55]
    - [learner_rollouts, -1510.017429, 53616.79461, 1000]
    - [learner_rollouts, -1480.281092, 57281.17238, 1000]
    - [learner_rollouts, -20.10346391, 2659.577982, 32]
    - [learner_rollouts, -1202.48339, 56756.50523, 1000]
    - [learner_rollouts, -17.87563394, 1840.27408, 19]
    - [learner_rollouts, -1491.141811, 39223.13401, 1000]
    - [learner_rollouts, -41.59028029, 5032.375991, 68]
    - [learner_rollouts, -138.2799508, 15762.90639, 216]
    - [learner_rollouts, -1188.710321, 56508.32579, 1000]
    - [learner_rollouts, -95.76369086, 9626.690055, 127]
    - [learner_rollouts, -77.56368971, 5291.266559, 73]
    - [learner_rollouts, -293.3047253, 23847.74186, 333]
    - [learner_rollouts, -1176.857291, 57665.25256, 1000]
    - [learner_rollouts, -13.67750293, 3170.143975, 30]
    - [learner_rollouts, -758.7838151, 58116.43757, 1000]
    - [learner_rollouts, -1404.353567, 33161.65754, 1000]
    - [learner_rollouts, -1356.7665, 57923.15381, 1000]
    - [learner_rollouts, -96.13805359, 9954.385968, 127]
    - [learner_rollouts, -1254.802722, 51782.13426, 1000]
    - [learner_rollouts, -321.2256953, 29664.2565, 418]
    - [learner_rollouts, -451.1542145, 32079.91851, 464]
    - [learner_rollouts, -1788.180227, 33481.47761, 1000]
    - [learner_rollouts, -1581.852768, 43841.40635, 1000]
    - [learner_rollouts, -1034.226743, 58338.00136, 1000]
    - [learner_rollouts, -1191.616257, 39595.12255, 1000]
    - [learner_rollouts, -912.542652, 62992.27734, 1000]
    - [learner_rollouts, -1481.783793, 43503.32811, 1000]
    - [learner_rollouts, -1783.883017, 37584.81755, 1000]
    - [learner_rollouts, -60.52812486, 5935.815919, 74]
    - [learner_rollouts, -10.47134881, 1862.071155, 20]
    - [learner_rollouts, -32.80926081, 3429.379994, 45]
    - [learner_rollouts, -1.146028577, 951.1735398, 14]
    - [learner_rollouts, -192.0434082, 18396.30766, 226]
    - [learner_rollouts, -1365.372726, 59485.93815, 1000]
    - [learner_rollouts, -782.797192, 59669.18557, 1000]
    - [learner_rollouts, -701.2277789, 58254.01497, 1000]
wasserstein:
  w1: 1.288656338
  w2: 1.317904867
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 20750
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 71.16190842

# treward evaluate --reward /work/main/runs/results_ant_seed1/irl_proposed/reward.yaml --policy /work/main/runs/results_ant_seed1/irl_proposed/policy.bin --bag runs/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
reward_expression: -3.759*ankle_3_vel + 0.5831*ankle_4_vel - 187.2*ankle_3_vel^2 + 68.76*ankle_3_vel*ankle_4_vel - 23.16*ankle_3_vel^2*ankle_4_vel - 16.53*ankle_1 + 0.01856*torso_vz - 0.08571*torso_wx + 7.827*ankle_1*torso_vz + 4.343*ankle_1*torso_wx + 136.2*torso_vz*torso_wx + 386.6*ankle_1*torso_vz*torso_wx + 78.52*torso_z - 0.1371*torso_z*torso_vz + 0.7318*torso_z*torso_wx + 377.8*torso_z*torso_vz*torso_wx + 0.6829*hip_2 + 161.3*torso_vx - 8.59*hip_2*torso_vx - 12.77*torso_z*ankle_4_vel
reward_parameters: 20
config:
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
  policy_file: /work/main/runs/results_ant_seed1/irl_proposed/policy.bin
  pooled:
    episodes: 30
    return_mean: -862.951038
    return_std: 258.1804871
    mean_x_velocity: 0.4266357323
    mean_length: 982.6
  std_of_seed_means: 35.80608064
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: -912.3142565
        return_std: 285.6508964
        mean_x_velocity: 0.4543992279
        mean_length: 1000
        returns: [-942.7521347, -1543.843426, -633.7946752, -797.595042, -841.792075, -747.6332599, -528.7153961, -818.0027306, -995.5824307, -1273.431394]
        x_velocities: [0.4556690946, 0.2932779785, 0.6906190997, 0.561754535, 0.4096092455, 0.4872624946, 0.8017081287, 0.2852316154, 0.3908252717, 0.1680348158]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -848.0452975
        return_std: 298.5134126
        mean_x_velocity: 0.4619078451
        mean_length: 947.8
        returns: [-1168.966787, -1237.82833, -663.1591923, -955.0863476, -389.1231354, -549.5936989, -656.7513698, -587.8986214, -1237.821353, -1034.224139]
        x_velocities: [0.1058694035, 0.2853194889, 0.7058727314, 0.3697871084, 0.5528378687, 0.8105338551, 0.654028583, 0.7807187859, 0.07548616856, 0.2786244576]
        lengths: [1000, 1000, 1000, 1000, 478, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: -828.49356
        return_std: 159.4320336
        mean_x_velocity: 0.3636001239
        mean_length: 1000
        returns: [-692.980697, -1038.403706, -788.0456949, -1049.539368, -734.624139, -847.1460345, -947.2419506, -971.3133351, -597.5476836, -618.0929906]
        x_velocities: [0.6736719806, 0.007823772138, 0.55493709, 0.1955063532, 0.2094558806, 0.125880712, 0.3305363081, 0.1802128189, 0.7666793226, 0.5912970008]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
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
return_ratio: -0.2113714837
correlation:
  pearson: 0.8757474499
  pearson_without_learner: 0.9970973309
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 89857.32423, 1000]
    - [expert_policy_rollouts, 4618.571769, 91183.83504, 1000]
    - [expert_policy_rollouts, 4713.150117, 92840.89895, 1000]
    - [expert_policy_rollouts, 4584.819919, 89606.96928, 1000]
    - [expert_policy_rollouts, 3115.990905, 64536.85412, 1000]
    - [expert_policy_rollouts, 4323.493769, 87260.17918, 1000]
    - [expert_policy_rollouts, 1426.172141, 28568.35661, 344]
    - [expert_policy_rollouts, 4687.118011, 91243.74153, 1000]
    - [expert_policy_rollouts, 4526.001707, 89993.1472, 1000]
    - [expert_policy_rollouts, 4421.071121, 89146.20045, 1000]
    - [expert_policy_rollouts, 4721.75916, 92501.8148, 1000]
    - [expert_policy_rollouts, 4462.975749, 88931.48889, 1000]
    - [expert_policy_rollouts, 4487.33758, 88951.24134, 1000]
    - [expert_policy_rollouts, 4743.405292, 92720.08537, 1000]
    - [expert_policy_rollouts, 1663.398642, 34199.18437, 415]
    - [expert_policy_rollouts, 4503.060514, 88875.8709, 1000]
    - [expert_policy_rollouts, 4874.589955, 95354.35144, 1000]
    - [expert_policy_rollouts, 4596.771937, 91038.81946, 1000]
    - [expert_policy_rollouts, 4438.499485, 90163.62617, 1000]
    - [expert_policy_rollouts, 4386.935092, 87614.04344, 1000]
    - [expert_policy_rollouts, 4715.277705, 92403.39517, 1000]
    - [expert_policy_rollouts, 4710.338422, 92241.16804, 1000]
    - [expert_policy_rollouts, 4475.328624, 88785.01688, 1000]
    - [expert_policy_rollouts, 4564.392425, 90133.1806, 1000]
    - [expert_policy_rollouts, 4239.173107, 84213.84257, 1000]
    - [expert_policy_rollouts, 4559.725431, 90564.97926, 1000]
    - [expert_policy_rollouts, 4430.643557, 88812.99594, 1000]
    - [expert_policy_rollouts, 4546.42194, 89835.88273, 1000]
    - [expert_policy_rollouts, 4338.351627, 87499.04259, 1000]
    - [expert_policy_rollouts, 4547.180916, 90549.19157, 1000]
    - [expert_policy_rollouts, 4686.01603, 92707.05559, 1000]
    - [expert_policy_rollouts, 4269.014017, 85597.37591, 1000]
    - [expert_policy_rollouts, 4401.10552, 88888.23139, 1000]
    - [expert_policy_rollouts, 4451.760018, 88329.00693, 1000]
    - [expert_policy_rollouts, 4457.259455, 87924.36713, 1000]
    - [expert_policy_rollouts, 4158.123039, 85018.45555, 1000]
    - [expert_policy_rollouts, 4537.628368, 89365.08513, 1000]
    - [expert_policy_rollouts, 4385.821469, 87700.80658, 1000]
    - [expert_policy_rollouts, 4428.636578, 89017.43808, 1000]
    - [expert_policy_rollouts, 4426.368508, 88893.39787, 1000]
    - [expert_policy_rollouts, 4567.278251, 90406.00545, 1000]
    - [expert_policy_rollouts, 4564.998239, 89809.4786, 1000]
    - [expert_policy_rollouts, 4654.572562, 91876.68888, 1000]
    - [expert_policy_rollouts, 1063.799356, 21452.87391, 252]
    - [expert_policy_rollouts, 2925.405078, 55275.61384, 1000]
    - [expert_policy_rollouts, 4642.035398, 90220.94579, 1000]
    - [expert_policy_rollouts, 4451.679536, 88928.10135, 1000]
    - [expert_policy_rollouts, 4328.118637, 87099.36608, 1000]
    - [expert_policy_rollouts, 4492.387946, 89229.53342, 1000]
    - [expert_policy_rollouts, 4689.797765, 92086.31996, 1000]
    - [non_expert_policy_rollouts, 820.5572734, 22114.91116, 1000]
    - [non_expert_policy_rollouts, 665.1884675, 20403.73579, 1000]
    - [non_expert_policy_rollouts, 839.8616272, 22305.3944, 1000]
    - [non_expert_policy_rollouts, 493.4497837, 21939.96053, 1000]
    - [non_expert_policy_rollouts, 822.5158354, 22244.5569, 1000]
    - [non_expert_policy_rollouts, 859.6828569, 22148.00778, 1000]
    - [non_expert_policy_rollouts, 840.6451451, 22365.95085, 1000]
    - [non_expert_policy_rollouts, 450.5923454, 6151.313228, 1000]
    - [non_expert_policy_rollouts, 666.17121, 19879.81841, 1000]
    - [non_expert_policy_rollouts, 845.8402159, 18918.14386, 1000]
    - [non_expert_policy_rollouts, 833.8819231, 22031.86958, 1000]
    - [non_expert_policy_rollouts, 838.1905598, 22056.91376, 1000]
    - [non_expert_policy_rollouts, 836.2307477, 22179.62296, 1000]
    - [non_expert_policy_rollouts, 436.3356702, 22618.22301, 1000]
    - [non_expert_policy_rollouts, 501.7621489, 10368.11913, 1000]
    - [non_expert_policy_rollouts, 859.3977794, 22078.80898, 1000]
    - [non_expert_policy_rollouts, 830.1788231, 22240.68059, 1000]
    - [non_expert_policy_rollouts, 858.0933623, 22062.66907, 1000]
    - [non_expert_policy_rollouts, 846.1078423, 22524.69605, 1000]
    - [non_expert_policy_rollouts, 671.9733438, 15039.12954, 1000]
    - [non_expert_policy_rollouts, 324.230898, 22040.18926, 1000]
    - [non_expert_policy_rollouts, 383.6621064, 8338.848654, 1000]
    - [non_expert_policy_rollouts, 818.6221998, 21850.1282, 1000]
    - [non_expert_policy_rollouts, 837.5794426, 22008.79078, 1000]
    - [non_expert_policy_rollouts, 851.2356428, 21940.08033, 1000]
    - [non_expert_policy_rollouts, 849.8740072, 21973.51207, 1000]
    - [non_expert_policy_rollouts, 450.712607, 21955.59335, 1000]
    - [non_expert_policy_rollouts, 824.8736475, 22178.1209, 1000]
    - [non_expert_policy_rollouts, 821.2058553, 22248.68492, 1000]
    - [non_expert_policy_rollouts, 826.3286495, 21940.16052, 1000]
    - [non_expert_policy_rollouts, 723.086977, 21413.05488, 1000]
    - [non_expert_policy_rollouts, 854.1066147, 22140.36627, 1000]
    - [non_expert_policy_rollouts, 838.544807, 22198.50856, 1000]
    - [non_expert_policy_rollouts, 864.8085011, 22134.69132, 1000]
    - [non_expert_policy_rollouts, 852.6646977, 22119.21156, 1000]
    - [non_expert_policy_rollouts, 810.4984037, 22189.58243, 1000]
    - [non_expert_policy_rollouts, 854.187214, 22071.85817, 1000]
    - [non_expert_policy_rollouts, 832.4751313, 22141.82014, 1000]
    - [non_expert_policy_rollouts, 855.3347233, 21957.96607, 1000]
    - [non_expert_policy_rollouts, 848.6498995, 22042.05342, 1000]
    - [non_expert_policy_rollouts, 541.3894613, 22184.66975, 1000]
    - [non_expert_policy_rollouts, 862.0983079, 22155.82224, 1000]
    - [non_expert_policy_rollouts, 858.9013494, 22169.1112, 1000]
    - [non_expert_policy_rollouts, 384.6296104, 22697.52836, 1000]
    - [non_expert_policy_rollouts, 483.5144245, 21950.35892, 1000]
    - [non_expert_policy_rollouts, 850.9709165, 22126.00069, 1000]
    - [non_expert_policy_rollouts, 859.5083694, 22158.75354, 1000]
    - [non_expert_policy_rollouts, 805.9670199, 22038.2561, 1000]
    - [non_expert_policy_rollouts, 854.5323475, 22153.16063, 1000]
    - [non_expert_policy_rollouts, 865.1487311, 22171.63594, 1000]
    - [learner_rollouts, -780.7459404, 13421.22919, 1000]
    - [learner_rollouts, -632.0567067, 43465.24712, 1000]
    - [learner_rollouts, -1079.784028, 35630.23658, 1000]
    - [learner_rollouts, -930.3934666, 17821.31562, 1000]
    - [learner_rollouts, -878.9675782, 24287.97539, 1000]
    - [learner_rollouts, -639.5415935, 42855.6017, 1000]
    - [learner_rollouts, -909.845141, 38174.85523, 1000]
    - [learner_rollouts, -1088.404222, 36110.89, 1000]
    - [learner_rollouts, -1067.947621, 35621.7179, 1000]
    - [learner_rollouts, -1331.326118, 32973.08596, 1000]
    - [learner_rollouts, -706.2390812, 42837.10472, 1000]
    - [learner_rollouts, -917.8755009, 18504.59485, 1000]
    - [learner_rollouts, -705.9994223, 30249.97214, 1000]
    - [learner_rollouts, -563.406519, 45023.97744, 1000]
    - [learner_rollouts, -1119.26116, 36038.33502, 1000]
    - [learner_rollouts, -615.0448317, 44605.66576, 1000]
    - [learner_rollouts, -860.5011727, 20339.89681, 1000]
    - [learner_rollouts, -895.8097628, 13504.01438, 1000]
    - [learner_rollouts, -566.9494454, 39493.71861, 1000]
    - [learner_rollouts, -897.9277482, 37605.58073, 1000]
    - [learner_rollouts, -971.5103721, 21107.61905, 1000]
    - [learner_rollouts, -826.8429019, 38622.77735, 1000]
    - [learner_rollouts, -545.3740837, 44854.61825, 1000]
    - [learner_rollouts, -1134.189632, 29626.89987, 1000]
    - [learner_rollouts, -684.4438097, 10551.69437, 1000]
    - [learner_rollouts, -1193.050742, 11369.19605, 1000]
    - [learner_rollouts, -655.2022039, 43447.78331, 1000]
    - [learner_rollouts, -1326.759272, 29522.54135, 1000]
    - [learner_rollouts, -51.28531657, 1641.479622, 43]
    - [learner_rollouts, -566.1610395, 27436.41273, 662]
    - [learner_rollouts, -626.6881386, 42876.69022, 1000]
    - [learner_rollouts, -561.5381411, 44354.67629, 1000]
    - [learner_rollouts, -937.3440165, 36325.54687, 1000]
    - [learner_rollouts, -1375.078063, 31677.14212, 1000]
    - [learner_rollouts, -773.7641154, 18089.95837, 1000]
    - [learner_rollouts, -475.9487584, 30361.79157, 1000]
    - [learner_rollouts, -608.5938124, 28411.29123, 1000]
    - [learner_rollouts, -637.1923682, 43868.87581, 1000]
    - [learner_rollouts, -937.1912793, 35895.75341, 1000]
    - [learner_rollouts, -1019.713441, 10213.75716, 1000]
    - [learner_rollouts, -591.2369656, 42982.10785, 1000]
    - [learner_rollouts, -627.9959549, 43392.0356, 1000]
    - [learner_rollouts, -802.3758249, 30062.63792, 1000]
    - [learner_rollouts, -1416.447888, 29556.65079, 1000]
    - [learner_rollouts, -938.2281836, 37053.17529, 1000]
    - [learner_rollouts, -109.7262183, 7282.617793, 163]
    - [learner_rollouts, -1015.634815, 22131.73496, 1000]
    - [learner_rollouts, -648.5302968, 26055.95546, 1000]
    - [learner_rollouts, -991.4146405, 38607.48929, 1000]
    - [learner_rollouts, -695.8580336, 41836.49535, 1000]
wasserstein:
  w1: 1.340181133
  w2: 1.368294575
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 29478
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 52.47448822

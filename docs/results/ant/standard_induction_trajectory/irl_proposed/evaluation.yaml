# treward evaluate --reward runs/ant_induction_trajectory_seed0/reward.yaml --policy runs/ant_induction_trajectory_seed0/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
reward_expression: -3.882*ankle_3_vel + 0.5459*ankle_4_vel - 194.2*ankle_3_vel^2 + 78.1*ankle_3_vel*ankle_4_vel - 7.749*ankle_3_vel^2*ankle_4_vel - 12.09*ankle_1 + 0.08033*torso_vz + 0.4965*torso_wx + 6.896*ankle_1*torso_vz + 3.702*ankle_1*torso_wx + 135.1*torso_vz*torso_wx + 375.5*ankle_1*torso_vz*torso_wx + 89.03*torso_z + 0.03235*torso_z*torso_vz + 2.142*torso_z*torso_wx + 371.5*torso_z*torso_vz*torso_wx + 0.4493*hip_2 + 162.3*torso_vx - 8.102*hip_2*torso_vx - 12.46*torso_z*ankle_4_vel - 2.71*torso_qw*hip_2*ankle_4 + 6.057*torso_qw*hip_4*ankle_4 - 119.5*ankle_4*ankle_2_vel^2 + 141*ankle_2*ankle_2_vel^2 - 60.53*torso_qy*torso_wz*hip_1_vel + 2.217*torso_qy*hip_1_vel^2 + 6.089*torso_qz^2*hip_2 - 37.38*torso_qz*ankle_2_vel^2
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
  policy_file: runs/ant_induction_trajectory_seed0/policy.bin
  pooled:
    episodes: 30
    return_mean: -741.186798
    return_std: 271.0344973
    mean_x_velocity: 0.1798605555
    mean_length: 877.1333333
  std_of_seed_means: 50.02293019
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: -799.1920366
        return_std: 258.5602677
        mean_x_velocity: 0.1228735176
        mean_length: 911
        returns: [-782.495756, -810.508928, -904.357015, -770.5820782, -885.1359482, -1065.457482, -81.55981475, -1042.386732, -860.2330239, -789.203588]
        x_velocities: [0.3272623661, 0.0244650641, 0.04802401304, 0.01069496309, 0.01222101859, 0.02087900468, 0.3101341388, 0.03853418996, 0.2198936089, 0.2166268085]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 110, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -677.1130433
        return_std: 267.4669081
        mean_x_velocity: 0.2322132633
        mean_length: 818.8
        returns: [-673.5156989, -781.8679659, -650.8404511, -87.25955189, -491.4606286, -484.827139, -939.1553386, -1022.790051, -986.3143327, -653.0992753]
        x_velocities: [0.3495383593, 0.2275157924, 0.4112087081, 0.4370857171, 0.2416615573, 0.2327935421, 0.1465767189, 0.005740334594, 0.01446448417, 0.2555474185]
        lengths: [1000, 1000, 1000, 161, 671, 513, 1000, 1000, 1000, 843]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: -747.255314
        return_std: 272.9107118
        mean_x_velocity: 0.1844948857
        mean_length: 901.6
        returns: [-642.004756, -966.0573254, -672.4372855, -769.648813, -58.5249912, -783.9523621, -1009.454781, -1030.510748, -934.3588207, -605.6032574]
        x_velocities: [0.3639937171, 0.1541105702, 0.03426544898, 0.2596336599, 0.4442252518, 0.3525751532, 0.02737019213, 0.009880617792, 0.1919299885, 0.006964256914]
        lengths: [1000, 1000, 1000, 922, 94, 1000, 1000, 1000, 1000, 1000]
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
return_ratio: -0.1815465146
correlation:
  pearson: 0.8977708988
  pearson_without_learner: 0.9963141794
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 95511.72661, 1000]
    - [expert_policy_rollouts, 4618.571769, 96829.23891, 1000]
    - [expert_policy_rollouts, 4713.150117, 98407.29132, 1000]
    - [expert_policy_rollouts, 4584.819919, 95174.98027, 1000]
    - [expert_policy_rollouts, 3115.990905, 69491.76057, 1000]
    - [expert_policy_rollouts, 4323.493769, 92956.91802, 1000]
    - [expert_policy_rollouts, 1426.172141, 30490.5318, 344]
    - [expert_policy_rollouts, 4687.118011, 96815.01147, 1000]
    - [expert_policy_rollouts, 4526.001707, 95701.10486, 1000]
    - [expert_policy_rollouts, 4421.071121, 94821.91202, 1000]
    - [expert_policy_rollouts, 4721.75916, 98131.39518, 1000]
    - [expert_policy_rollouts, 4462.975749, 94652.1295, 1000]
    - [expert_policy_rollouts, 4487.33758, 94539.92622, 1000]
    - [expert_policy_rollouts, 4743.405292, 98285.751, 1000]
    - [expert_policy_rollouts, 1663.398642, 36558.11338, 415]
    - [expert_policy_rollouts, 4503.060514, 94486.62004, 1000]
    - [expert_policy_rollouts, 4874.589955, 101018.3516, 1000]
    - [expert_policy_rollouts, 4596.771937, 96789.20755, 1000]
    - [expert_policy_rollouts, 4438.499485, 95861.33142, 1000]
    - [expert_policy_rollouts, 4386.935092, 93222.11031, 1000]
    - [expert_policy_rollouts, 4715.277705, 98015.459, 1000]
    - [expert_policy_rollouts, 4710.338422, 97936.72745, 1000]
    - [expert_policy_rollouts, 4475.328624, 94383.44113, 1000]
    - [expert_policy_rollouts, 4564.392425, 95729.85765, 1000]
    - [expert_policy_rollouts, 4239.173107, 89817.14305, 1000]
    - [expert_policy_rollouts, 4559.725431, 96228.92278, 1000]
    - [expert_policy_rollouts, 4430.643557, 94472.52083, 1000]
    - [expert_policy_rollouts, 4546.42194, 95520.52789, 1000]
    - [expert_policy_rollouts, 4338.351627, 93167.28309, 1000]
    - [expert_policy_rollouts, 4547.180916, 96265.52254, 1000]
    - [expert_policy_rollouts, 4686.01603, 98326.43949, 1000]
    - [expert_policy_rollouts, 4269.014017, 91282.88385, 1000]
    - [expert_policy_rollouts, 4401.10552, 94566.38607, 1000]
    - [expert_policy_rollouts, 4451.760018, 94014.03757, 1000]
    - [expert_policy_rollouts, 4457.259455, 93600.40606, 1000]
    - [expert_policy_rollouts, 4158.123039, 90596.67985, 1000]
    - [expert_policy_rollouts, 4537.628368, 94927.8795, 1000]
    - [expert_policy_rollouts, 4385.821469, 93411.97776, 1000]
    - [expert_policy_rollouts, 4428.636578, 94653.62927, 1000]
    - [expert_policy_rollouts, 4426.368508, 94637.03951, 1000]
    - [expert_policy_rollouts, 4567.278251, 96014.64323, 1000]
    - [expert_policy_rollouts, 4564.998239, 95388.57873, 1000]
    - [expert_policy_rollouts, 4654.572562, 97494.2179, 1000]
    - [expert_policy_rollouts, 1063.799356, 22883.36679, 252]
    - [expert_policy_rollouts, 2925.405078, 59751.77922, 1000]
    - [expert_policy_rollouts, 4642.035398, 95759.74769, 1000]
    - [expert_policy_rollouts, 4451.679536, 94552.05181, 1000]
    - [expert_policy_rollouts, 4328.118637, 92698.98236, 1000]
    - [expert_policy_rollouts, 4492.387946, 94886.96733, 1000]
    - [expert_policy_rollouts, 4689.797765, 97722.98177, 1000]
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
    - [learner_rollouts, -200.879069, 11126.38534, 258]
    - [learner_rollouts, -939.3529105, 36243.85475, 1000]
    - [learner_rollouts, -19.86781439, 3708.24125, 77]
    - [learner_rollouts, -699.153924, 39648.99861, 1000]
    - [learner_rollouts, -772.1237714, 44397.57509, 1000]
    - [learner_rollouts, -867.5447745, 39612.31655, 1000]
    - [learner_rollouts, -1082.487859, 33182.45035, 1000]
    - [learner_rollouts, -917.6056869, 40833.40143, 1000]
    - [learner_rollouts, -821.4035044, 45113.74655, 1000]
    - [learner_rollouts, -79.62043427, 6666.583639, 150]
    - [learner_rollouts, -745.4774104, 41436.96094, 1000]
    - [learner_rollouts, -919.6754221, 33775.27347, 1000]
    - [learner_rollouts, -1085.51871, 35939.83061, 1000]
    - [learner_rollouts, -547.9172283, 35162.28661, 1000]
    - [learner_rollouts, -1006.480899, 35229.78335, 1000]
    - [learner_rollouts, -806.4000452, 17070.60987, 1000]
    - [learner_rollouts, -16.15321473, 1349.80861, 29]
    - [learner_rollouts, -796.353488, 36373.17752, 1000]
    - [learner_rollouts, -674.8275545, 41274.33584, 922]
    - [learner_rollouts, -744.9699462, 44769.99277, 1000]
    - [learner_rollouts, -530.6706297, 17254.73158, 1000]
    - [learner_rollouts, -709.0367521, 43685.98962, 1000]
    - [learner_rollouts, -963.2703982, 36178.35034, 1000]
    - [learner_rollouts, -575.172713, 35960.26066, 1000]
    - [learner_rollouts, -459.5784019, 14214.61049, 1000]
    - [learner_rollouts, -1096.997707, 33265.98766, 1000]
    - [learner_rollouts, -785.898146, 44433.45806, 1000]
    - [learner_rollouts, -831.109324, 42118.6884, 1000]
    - [learner_rollouts, -999.2577216, 35646.58511, 1000]
    - [learner_rollouts, -925.6865575, 33940.79715, 1000]
    - [learner_rollouts, -1165.586401, 13665.96588, 1000]
    - [learner_rollouts, -500.9181387, 34139.03844, 1000]
    - [learner_rollouts, -40.27005368, 2173.747647, 50]
    - [learner_rollouts, -984.4732741, 36913.25142, 1000]
    - [learner_rollouts, -700.5664024, 44742.3767, 1000]
    - [learner_rollouts, -640.3699564, 45986.23646, 1000]
    - [learner_rollouts, -864.0106287, 43065.22446, 1000]
    - [learner_rollouts, -1151.071865, 35353.93729, 1000]
    - [learner_rollouts, -1003.745669, 12654.48885, 1000]
    - [learner_rollouts, -708.0790865, 45408.09352, 1000]
    - [learner_rollouts, -713.6647481, 43568.81719, 1000]
    - [learner_rollouts, -1000.8578, 38094.36301, 1000]
    - [learner_rollouts, -1024.679798, 36309.78456, 1000]
    - [learner_rollouts, -719.9414476, 40627.15875, 910]
    - [learner_rollouts, -1013.983823, 35257.13296, 1000]
    - [learner_rollouts, -773.8486532, 34971.52299, 1000]
    - [learner_rollouts, -941.4075216, 35322.82821, 1000]
    - [learner_rollouts, -1038.20035, 35627.82343, 1000]
    - [learner_rollouts, -1368.99812, 19587.56047, 1000]
    - [learner_rollouts, -664.6247732, 35566.62607, 1000]
    - [learner_rollouts, -723.7895978, 44125.45928, 1000]
    - [learner_rollouts, -394.8270875, 19171.2744, 437]
    - [learner_rollouts, -765.5914234, 38254.41948, 1000]
    - [learner_rollouts, -841.2494544, 41937.88045, 1000]
    - [learner_rollouts, -640.7114217, 45766.76648, 1000]
    - [learner_rollouts, -782.0896914, 45457.80465, 1000]
    - [learner_rollouts, -784.9544749, 44441.17834, 1000]
    - [learner_rollouts, -938.705912, 38262.99908, 1000]
    - [learner_rollouts, -801.5292477, 43689.97481, 1000]
    - [learner_rollouts, -1014.594442, 38826.5895, 1000]
    - [learner_rollouts, -1134.808186, 35069.45522, 1000]
    - [learner_rollouts, -1084.989529, 33406.81437, 1000]
    - [learner_rollouts, -565.0949144, 34877.92855, 1000]
    - [learner_rollouts, -1351.930328, 14498.47252, 1000]
    - [learner_rollouts, -881.9809851, 37973.61056, 1000]
    - [learner_rollouts, -808.4149292, 43140.1666, 1000]
    - [learner_rollouts, -741.6452544, 43200.70624, 1000]
    - [learner_rollouts, -916.9004788, 14304.96091, 1000]
    - [learner_rollouts, -989.542759, 38718.09024, 1000]
    - [learner_rollouts, -817.7819426, 26233.75882, 1000]
    - [learner_rollouts, -1004.481349, 36289.29823, 1000]
    - [learner_rollouts, -1079.79594, 33146.55897, 1000]
    - [learner_rollouts, -816.5580157, 41341.35538, 1000]
    - [learner_rollouts, -1070.443294, 35892.65314, 1000]
    - [learner_rollouts, -1084.279673, 33247.56774, 1000]
    - [learner_rollouts, -787.253687, 33110.64171, 1000]
    - [learner_rollouts, -799.3017613, 34621.8174, 1000]
    - [learner_rollouts, -654.1798274, 44913.96523, 1000]
    - [learner_rollouts, -898.0508651, 35455.52891, 1000]
    - [learner_rollouts, -105.3601651, 6582.896346, 140]
wasserstein:
  w1: 1.440741764
  w2: 1.466101076
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 26314
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 63.89187243

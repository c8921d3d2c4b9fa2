# treward evaluate --reward runs/ant_standard_induction_trajectory_action_penalty_4/reward.yaml --policy runs/ant_standard_induction_trajectory_action_penalty_4/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -3.082*ankle_3_vel + 0.5992*ankle_4_vel - 144.9*ankle_3_vel^2 + 100.3*ankle_3_vel*ankle_4_vel - 22.43*ankle_3_vel^2*ankle_4_vel - 14.14*ankle_1 + 0.0854*torso_vz + 0.3585*torso_wx + 1.573*ankle_1*torso_vz - 8.115*ankle_1*torso_wx + 104.5*torso_vz*torso_wx + 240*ankle_1*torso_vz*torso_wx + 78.18*torso_z + 0.02396*torso_z*torso_vz + 0.3489*torso_z*torso_wx + 256.4*torso_z*torso_vz*torso_wx - 1.798*hip_2 + 158.6*torso_vx - 8.586*hip_2*torso_vx - 12.8*torso_z*ankle_4_vel + 7.113*hip_1*ankle_3*ankle_2_vel - 20.94*hip_1*ankle_1*ankle_2_vel - 59.2*torso_qz*ankle_2_vel^2 + 2.238*torso_qz*ankle_1*hip_2 - 149.9*ankle_4*ankle_2_vel^2 + 118.7*ankle_3*ankle_2_vel^2 + 14.51*torso_qw*hip_4*ankle_4 + 0.8284*hip_4*ankle_4^2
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
  policy_file: runs/ant_standard_induction_trajectory_action_penalty_4/policy.bin
  pooled:
    episodes: 5
    return_mean: 1066.920911
    return_std: 389.7242954
    mean_x_velocity: 0.8306083074
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 1066.920911
        return_std: 389.7242954
        mean_x_velocity: 0.8306083074
        mean_length: 1000
        returns: [1214.237251, 293.4802425, 1246.981657, 1351.614394, 1228.29101]
        x_velocities: [0.9427779649, 0.1155646235, 1.009119704, 1.086572061, 0.9990071831]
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
return_ratio: 0.2613319251
learned_return_gap: 39111.36975
correlation:
  pearson: 0.945894603
  pearson_without_learner: 0.9953831643
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 90662.54479, 1000]
    - [expert_policy_rollouts, 4069.085201, 83188.38571, 1000]
    - [expert_policy_rollouts, 4466.268593, 86944.97245, 1000]
    - [expert_policy_rollouts, 4616.9704, 91270.58499, 1000]
    - [expert_policy_rollouts, 4462.268195, 87126.65839, 1000]
    - [expert_policy_rollouts, 4257.440553, 85478.45256, 1000]
    - [expert_policy_rollouts, 4619.037987, 90322.44022, 1000]
    - [expert_policy_rollouts, 4612.49619, 90199.94212, 1000]
    - [expert_policy_rollouts, 4530.145487, 89085.39409, 1000]
    - [expert_policy_rollouts, 4289.379547, 85602.39057, 1000]
    - [expert_policy_rollouts, 4484.455314, 88114.21484, 1000]
    - [expert_policy_rollouts, 4718.360772, 91273.44541, 1000]
    - [expert_policy_rollouts, 1652.869029, 32651.91425, 1000]
    - [expert_policy_rollouts, 4364.07619, 87058.67392, 1000]
    - [expert_policy_rollouts, 4312.233515, 86918.10003, 1000]
    - [expert_policy_rollouts, 4344.440161, 86529.35577, 1000]
    - [expert_policy_rollouts, 4411.372583, 87659.33215, 1000]
    - [expert_policy_rollouts, 4643.455105, 90364.4707, 1000]
    - [expert_policy_rollouts, 4459.851667, 88199.27725, 1000]
    - [expert_policy_rollouts, 4601.949527, 88542.66319, 1000]
    - [expert_policy_rollouts, 4441.343103, 86090.8341, 1000]
    - [expert_policy_rollouts, 1277.101644, 23098.89663, 1000]
    - [expert_policy_rollouts, 4156.022265, 84212.77549, 1000]
    - [expert_policy_rollouts, 3389.34695, 65048.76872, 1000]
    - [expert_policy_rollouts, 4432.937146, 87678.16847, 1000]
    - [expert_policy_rollouts, 4652.391334, 89867.79303, 1000]
    - [expert_policy_rollouts, 1010.821529, 18709.2204, 1000]
    - [expert_policy_rollouts, 4433.250959, 87161.35606, 1000]
    - [expert_policy_rollouts, 4094.084297, 82905.08815, 1000]
    - [expert_policy_rollouts, 444.3483421, 24338.2148, 1000]
    - [expert_policy_rollouts, 4540.199873, 89205.50256, 1000]
    - [expert_policy_rollouts, 4416.78171, 86488.51211, 1000]
    - [expert_policy_rollouts, 4461.865316, 88238.99993, 1000]
    - [expert_policy_rollouts, 4540.590248, 88895.00364, 1000]
    - [expert_policy_rollouts, 4449.174856, 88395.38043, 1000]
    - [expert_policy_rollouts, 4448.870466, 87904.80131, 1000]
    - [expert_policy_rollouts, 4274.71491, 85403.50106, 1000]
    - [expert_policy_rollouts, 4430.16955, 87807.20935, 1000]
    - [expert_policy_rollouts, 4200.811188, 84064.87761, 1000]
    - [expert_policy_rollouts, 4451.323994, 88215.84905, 1000]
    - [expert_policy_rollouts, 4276.818287, 86121.21123, 1000]
    - [expert_policy_rollouts, 4401.359936, 86713.83571, 1000]
    - [expert_policy_rollouts, 4199.009764, 84279.56425, 1000]
    - [expert_policy_rollouts, 4623.23815, 89809.27098, 1000]
    - [expert_policy_rollouts, 4536.825867, 88894.23662, 1000]
    - [expert_policy_rollouts, 4462.352222, 87626.96009, 1000]
    - [expert_policy_rollouts, 4524.842645, 87708.29965, 1000]
    - [expert_policy_rollouts, 4264.799302, 84585.60115, 1000]
    - [expert_policy_rollouts, 2949.879662, 56515.08885, 1000]
    - [expert_policy_rollouts, 4414.216822, 87624.64339, 1000]
    - [non_expert_demos, 560.291428, 24745.25676, 1000]
    - [non_expert_demos, 851.0480317, 18877.5301, 1000]
    - [non_expert_demos, 295.8808268, 23050.21928, 1000]
    - [non_expert_demos, 841.5335258, 18771.93568, 1000]
    - [non_expert_demos, 851.8970256, 18894.94505, 1000]
    - [non_expert_demos, 852.7809493, 18937.94751, 1000]
    - [non_expert_demos, 451.744037, 23466.69826, 1000]
    - [non_expert_demos, 824.6002671, 19165.59246, 1000]
    - [non_expert_demos, 842.6573053, 18965.536, 1000]
    - [non_expert_demos, 825.3701471, 18948.85955, 1000]
    - [non_expert_demos, 839.8825528, 19103.65615, 1000]
    - [non_expert_demos, 813.6113791, 18853.14219, 1000]
    - [non_expert_demos, 829.7060302, 18891.06156, 1000]
    - [non_expert_demos, 846.6551972, 18843.86469, 1000]
    - [non_expert_demos, 817.6618984, 18853.96756, 1000]
    - [non_expert_demos, 845.9031692, 19066.21481, 1000]
    - [non_expert_demos, 845.2692949, 18665.22414, 1000]
    - [non_expert_demos, 821.2874739, 18837.47191, 1000]
    - [non_expert_demos, 829.1927565, 18775.81809, 1000]
    - [non_expert_demos, 845.245289, 18947.47214, 1000]
    - [learner_rollouts, 1308.024795, 49469.47467, 1000]
    - [learner_rollouts, 696.654858, 31796.81801, 1000]
    - [learner_rollouts, 1093.309513, 47907.5441, 1000]
    - [learner_rollouts, 1346.273285, 49394.78769, 1000]
    - [learner_rollouts, 889.3241642, 39666.83052, 1000]
    - [learner_rollouts, 1279.094186, 49032.08318, 1000]
    - [learner_rollouts, 1399.360787, 49556.96056, 1000]
    - [learner_rollouts, 1274.035034, 49488.6493, 1000]
    - [learner_rollouts, 1213.22453, 48044.00414, 1000]
    - [learner_rollouts, 1255.260082, 48571.39724, 1000]
    - [learner_rollouts, 716.9664211, 30230.74174, 1000]
    - [learner_rollouts, 1198.054961, 47988.26413, 1000]
    - [learner_rollouts, 1135.454969, 47234.31742, 1000]
    - [learner_rollouts, 1255.607012, 48478.01735, 1000]
    - [learner_rollouts, 1077.556805, 47123.02462, 1000]
    - [learner_rollouts, 1235.44937, 48383.80375, 1000]
    - [learner_rollouts, 1193.704566, 47330.17045, 1000]
    - [learner_rollouts, 419.9910742, 20701.41344, 1000]
    - [learner_rollouts, 285.569041, 15139.57066, 1000]
    - [learner_rollouts, 1276.491116, 49393.92484, 1000]
    - [learner_rollouts, 1282.029102, 48587.73007, 1000]
    - [learner_rollouts, 1292.122397, 49056.259, 1000]
    - [learner_rollouts, 1268.329867, 49016.68903, 1000]
    - [learner_rollouts, 200.0106227, 11283.88607, 1000]
    - [learner_rollouts, 1184.361101, 46675.66851, 1000]
    - [learner_rollouts, 1339.435599, 48915.78214, 1000]
    - [learner_rollouts, 843.9054673, 33575.42688, 1000]
    - [learner_rollouts, 776.7115178, 30061.25842, 1000]
    - [learner_rollouts, 1300.527313, 49242.30307, 1000]
    - [learner_rollouts, 799.65408, 32873.72207, 1000]
    - [learner_rollouts, 1371.807315, 49845.66861, 1000]
    - [learner_rollouts, 943.5214485, 35398.46461, 1000]
    - [learner_rollouts, 1212.636293, 48605.92313, 1000]
    - [learner_rollouts, 190.1623161, 16201.408, 1000]
    - [learner_rollouts, 1173.701442, 48338.49157, 1000]
    - [learner_rollouts, 1270.97543, 48774.60356, 1000]
    - [learner_rollouts, 1128.962878, 42318.89969, 1000]
    - [learner_rollouts, 1172.606347, 47629.3701, 1000]
    - [learner_rollouts, 1266.521904, 49065.76771, 1000]
    - [learner_rollouts, 1337.510155, 49174.24814, 1000]
    - [learner_rollouts, 1340.965809, 49490.11643, 1000]
    - [learner_rollouts, 158.6131756, 12527.89829, 1000]
    - [learner_rollouts, 1238.261414, 48407.74039, 1000]
    - [learner_rollouts, 582.1692064, 23914.34249, 1000]
    - [learner_rollouts, 654.5938235, 28518.63981, 1000]
    - [learner_rollouts, 318.1159867, 21024.60176, 1000]
    - [learner_rollouts, 1276.709876, 49379.56899, 1000]
    - [learner_rollouts, 1191.268221, 48387.43766, 1000]
    - [learner_rollouts, 1270.034523, 48885.78869, 1000]
    - [learner_rollouts, 1211.300961, 48667.38197, 1000]
    - [learner_rollouts, 629.9735589, 22601.70062, 1000]
    - [learner_rollouts, 1199.1481, 47673.39706, 1000]
    - [learner_rollouts, 1276.852385, 49127.81846, 1000]
    - [learner_rollouts, 1264.512791, 48823.14603, 1000]
    - [learner_rollouts, 1246.02883, 48441.26079, 1000]
    - [learner_rollouts, 1118.831178, 47004.75202, 1000]
    - [learner_rollouts, 1225.59524, 49316.29243, 1000]
    - [learner_rollouts, 924.0257221, 41428.48212, 1000]
    - [learner_rollouts, 1272.974897, 49297.14583, 1000]
    - [learner_rollouts, 1305.197481, 49725.83158, 1000]
    - [learner_rollouts, 705.5405869, 26809.31253, 1000]
    - [learner_rollouts, 260.4065358, 12250.85738, 1000]
    - [learner_rollouts, 1206.175861, 47911.13264, 1000]
    - [learner_rollouts, 1204.889014, 49292.72623, 1000]
    - [learner_rollouts, 1271.476869, 49591.95482, 1000]
    - [learner_rollouts, 1155.759676, 47806.03933, 1000]
    - [learner_rollouts, 1306.075748, 48938.39233, 1000]
    - [learner_rollouts, 1279.71708, 48220.84635, 1000]
    - [learner_rollouts, 1270.071828, 48305.44247, 1000]
    - [learner_rollouts, 1290.244012, 49640.15639, 1000]
    - [learner_rollouts, 1221.742546, 47372.3413, 1000]
    - [learner_rollouts, 838.5708342, 39228.06579, 1000]
    - [learner_rollouts, 1198.796203, 48413.18925, 1000]
    - [learner_rollouts, 1293.161442, 49616.89526, 1000]
    - [learner_rollouts, 1177.849673, 49463.3946, 1000]
    - [learner_rollouts, 1116.032203, 47376.58349, 1000]
    - [learner_rollouts, 1294.726882, 49098.7438, 1000]
    - [learner_rollouts, 852.615988, 33136.8768, 1000]
    - [learner_rollouts, 1214.773878, 48669.3984, 1000]
    - [learner_rollouts, 1361.388746, 50098.70005, 1000]
wasserstein:
  w1: 1.384160371
  w2: 1.403705231
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 30.57197132

# treward evaluate --reward runs/norm_ant_s0/reward.yaml --policy runs/norm_ant_s0/policy.bin --bag ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
reward_expression: -3.892*ankle_3_vel + 0.4868*ankle_4_vel - 237.6*ankle_3_vel^2 + 91.62*ankle_3_vel*ankle_4_vel - 37.2*ankle_3_vel^2*ankle_4_vel - 9.888*ankle_1 + 0.04842*torso_vz + 0.3217*torso_wx + 10.35*ankle_1*torso_vz + 11.04*ankle_1*torso_wx + 150.6*torso_vz*torso_wx + 451.6*ankle_1*torso_vz*torso_wx + 101.5*torso_z - 0.05316*torso_z*torso_vz + 1.526*torso_z*torso_wx + 429.6*torso_z*torso_vz*torso_wx + 1.601*hip_2 + 163.3*torso_vx - 8.131*hip_2*torso_vx - 12.86*torso_z*ankle_4_vel
reward_parameters: 20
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
  policy_file: runs/norm_ant_s0/policy.bin
  pooled:
    episodes: 5
    return_mean: -957.9992961
    return_std: 379.6901058
    mean_x_velocity: 0.05045789444
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: -957.9992961
        return_std: 379.6901058
        mean_x_velocity: 0.05045789444
        mean_length: 1000
        returns: [-1181.516703, -1043.045816, -208.120986, -1223.003235, -1134.309742]
        x_velocities: [0.05986929532, 0.008411233761, 0.08240122607, 0.05126853712, 0.05033917994]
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
return_ratio: -0.2346526324
correlation:
  pearson: 0.9403568551
  pearson_without_learner: 0.9948118304
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 103700.3417, 1000]
    - [expert_policy_rollouts, 4069.085201, 96087.51864, 1000]
    - [expert_policy_rollouts, 4466.268593, 99202.72479, 1000]
    - [expert_policy_rollouts, 4616.9704, 104610.2843, 1000]
    - [expert_policy_rollouts, 4462.268195, 99721.40498, 1000]
    - [expert_policy_rollouts, 4257.440553, 98225.90268, 1000]
    - [expert_policy_rollouts, 4619.037987, 103509.866, 1000]
    - [expert_policy_rollouts, 4612.49619, 103406.5839, 1000]
    - [expert_policy_rollouts, 4530.145487, 102155.0461, 1000]
    - [expert_policy_rollouts, 4289.379547, 98479.76761, 1000]
    - [expert_policy_rollouts, 4484.455314, 100712.9335, 1000]
    - [expert_policy_rollouts, 4718.360772, 104055.7699, 1000]
    - [expert_policy_rollouts, 1652.869029, 41428.99881, 1000]
    - [expert_policy_rollouts, 4364.07619, 100406.0725, 1000]
    - [expert_policy_rollouts, 4312.233515, 100081.2343, 1000]
    - [expert_policy_rollouts, 4344.440161, 99246.45177, 1000]
    - [expert_policy_rollouts, 4411.372583, 100741.4018, 1000]
    - [expert_policy_rollouts, 4643.455105, 103274.5085, 1000]
    - [expert_policy_rollouts, 4459.851667, 101045.527, 1000]
    - [expert_policy_rollouts, 4601.949527, 100909.8364, 1000]
    - [expert_policy_rollouts, 4441.343103, 98187.0521, 1000]
    - [expert_policy_rollouts, 1277.101644, 31098.52382, 1000]
    - [expert_policy_rollouts, 4156.022265, 97021.92966, 1000]
    - [expert_policy_rollouts, 3389.34695, 76908.33934, 1000]
    - [expert_policy_rollouts, 4432.937146, 100469.3495, 1000]
    - [expert_policy_rollouts, 4652.391334, 102482.9094, 1000]
    - [expert_policy_rollouts, 1010.821529, 26674.16809, 1000]
    - [expert_policy_rollouts, 4433.250959, 99697.42045, 1000]
    - [expert_policy_rollouts, 4094.084297, 95388.19514, 1000]
    - [expert_policy_rollouts, 444.3483421, 32643.88803, 1000]
    - [expert_policy_rollouts, 4540.199873, 102302.5129, 1000]
    - [expert_policy_rollouts, 4416.78171, 98782.58219, 1000]
    - [expert_policy_rollouts, 4461.865316, 101133.4767, 1000]
    - [expert_policy_rollouts, 4540.590248, 101982.051, 1000]
    - [expert_policy_rollouts, 4449.174856, 101204.1704, 1000]
    - [expert_policy_rollouts, 4448.870466, 100899.6351, 1000]
    - [expert_policy_rollouts, 4274.71491, 98108.56647, 1000]
    - [expert_policy_rollouts, 4430.16955, 100800.6656, 1000]
    - [expert_policy_rollouts, 4200.811188, 96395.06528, 1000]
    - [expert_policy_rollouts, 4451.323994, 101277.1994, 1000]
    - [expert_policy_rollouts, 4276.818287, 99225.98228, 1000]
    - [expert_policy_rollouts, 4401.359936, 99293.71422, 1000]
    - [expert_policy_rollouts, 4199.009764, 96687.15473, 1000]
    - [expert_policy_rollouts, 4623.23815, 102565.2106, 1000]
    - [expert_policy_rollouts, 4536.825867, 101899.0624, 1000]
    - [expert_policy_rollouts, 4462.352222, 100242.8707, 1000]
    - [expert_policy_rollouts, 4524.842645, 99973.69287, 1000]
    - [expert_policy_rollouts, 4264.799302, 97359.22821, 1000]
    - [expert_policy_rollouts, 2949.879662, 67221.78686, 1000]
    - [expert_policy_rollouts, 4414.216822, 100724.7844, 1000]
    - [non_expert_demos, 560.291428, 35673.51219, 1000]
    - [non_expert_demos, 851.0480317, 35761.03072, 1000]
    - [non_expert_demos, 295.8808268, 35616.16101, 1000]
    - [non_expert_demos, 841.5335258, 35706.57913, 1000]
    - [non_expert_demos, 851.8970256, 35845.33196, 1000]
    - [non_expert_demos, 852.7809493, 35863.57256, 1000]
    - [non_expert_demos, 451.744037, 36125.39912, 1000]
    - [non_expert_demos, 824.6002671, 35946.98102, 1000]
    - [non_expert_demos, 842.6573053, 35941.50831, 1000]
    - [non_expert_demos, 825.3701471, 35734.36307, 1000]
    - [non_expert_demos, 839.8825528, 35917.61812, 1000]
    - [non_expert_demos, 813.6113791, 35674.19964, 1000]
    - [non_expert_demos, 829.7060302, 35718.89002, 1000]
    - [non_expert_demos, 846.6551972, 35758.88684, 1000]
    - [non_expert_demos, 817.6618984, 35818.73907, 1000]
    - [non_expert_demos, 845.9031692, 35955.568, 1000]
    - [non_expert_demos, 845.2692949, 35654.64716, 1000]
    - [non_expert_demos, 821.2874739, 35683.22052, 1000]
    - [non_expert_demos, 829.1927565, 35581.4512, 1000]
    - [non_expert_demos, 845.245289, 35734.83671, 1000]
    - [learner_rollouts, -1362.909636, 39209.48217, 1000]
    - [learner_rollouts, -1736.660891, 23099.50794, 1000]
    - [learner_rollouts, -1124.819638, 40448.15467, 1000]
    - [learner_rollouts, -923.5752335, 43415.72527, 1000]
    - [learner_rollouts, -1051.835763, 39791.23909, 1000]
    - [learner_rollouts, -930.4863435, 38153.94469, 1000]
    - [learner_rollouts, -1323.690106, 39596.48307, 1000]
    - [learner_rollouts, -1078.147217, 39209.41083, 1000]
    - [learner_rollouts, -1074.428725, 39076.48533, 1000]
    - [learner_rollouts, -541.2657361, 42610.4755, 1000]
    - [learner_rollouts, -1080.019825, 38865.46093, 1000]
    - [learner_rollouts, -1295.884652, 39599.96055, 1000]
    - [learner_rollouts, -803.3428074, 26145.27807, 1000]
    - [learner_rollouts, -1216.033813, 40234.71753, 1000]
    - [learner_rollouts, -904.8753783, 39768.60357, 1000]
    - [learner_rollouts, -1248.842547, 40219.20579, 1000]
    - [learner_rollouts, -872.2535518, 27471.44593, 1000]
    - [learner_rollouts, -409.0965453, 39795.90613, 1000]
    - [learner_rollouts, -1855.889958, 18587.33297, 1000]
    - [learner_rollouts, -1144.871087, 39481.65658, 1000]
    - [learner_rollouts, -929.5283835, 41429.77695, 1000]
    - [learner_rollouts, -1066.46937, 39175.64291, 1000]
    - [learner_rollouts, -939.0313239, 38867.86695, 1000]
    - [learner_rollouts, -1955.391672, 15851.83584, 1000]
    - [learner_rollouts, -983.0624273, 39969.42074, 1000]
    - [learner_rollouts, -1357.185402, 39475.56106, 1000]
    - [learner_rollouts, -1360.947998, 20194.2971, 1000]
    - [learner_rollouts, -513.5542423, 41638.40005, 1000]
    - [learner_rollouts, -1455.41026, 23931.03567, 1000]
    - [learner_rollouts, -499.9423857, 38707.97924, 1000]
    - [learner_rollouts, -1431.022947, 13700.50182, 1000]
    - [learner_rollouts, -1568.862113, 26167.78555, 1000]
    - [learner_rollouts, -868.0942598, 41487.01511, 1000]
    - [learner_rollouts, -554.0928267, 40361.06006, 1000]
    - [learner_rollouts, -1044.418081, 39711.83568, 1000]
    - [learner_rollouts, -1128.881043, 24676.90754, 1000]
    - [learner_rollouts, -1272.270822, 40423.39507, 1000]
    - [learner_rollouts, -875.1916346, 40648.73192, 1000]
    - [learner_rollouts, -1048.228166, 40785.41566, 1000]
    - [learner_rollouts, -1030.352615, 39088.89497, 1000]
    - [learner_rollouts, -973.2849813, 40390.97299, 1000]
    - [learner_rollouts, -1016.978221, 39433.64223, 1000]
    - [learner_rollouts, -1248.23062, 40166.17192, 1000]
    - [learner_rollouts, -1312.914426, 39687.4624, 1000]
    - [learner_rollouts, -941.944559, 39578.48378, 1000]
    - [learner_rollouts, -1102.389025, 39224.72883, 1000]
    - [learner_rollouts, -1233.927713, 40210.89423, 1000]
    - [learner_rollouts, -1301.505298, 39485.45541, 1000]
    - [learner_rollouts, -1299.872709, 40303.58224, 1000]
    - [learner_rollouts, -530.3113062, 40959.07869, 1000]
    - [learner_rollouts, -1306.087954, 39390.52237, 1000]
    - [learner_rollouts, -954.6536403, 40576.23169, 1000]
    - [learner_rollouts, -1056.444033, 39560.2245, 1000]
    - [learner_rollouts, -1005.512477, 39858.8029, 1000]
    - [learner_rollouts, -1255.128926, 39674.59152, 1000]
    - [learner_rollouts, -1213.317348, 40239.8212, 1000]
    - [learner_rollouts, -1288.929231, 39723.891, 1000]
    - [learner_rollouts, -1338.285479, 39698.1313, 1000]
    - [learner_rollouts, -1053.860696, 39323.40346, 1000]
    - [learner_rollouts, -1171.957092, 39895.80438, 1000]
    - [learner_rollouts, -1573.143961, 38854.13958, 1000]
    - [learner_rollouts, -1013.249941, 42240.76979, 1000]
    - [learner_rollouts, -1219.418757, 15227.03403, 1000]
    - [learner_rollouts, -1583.920589, 38113.74736, 1000]
    - [learner_rollouts, -211.3555413, 40063.02696, 1000]
    - [learner_rollouts, -782.7792675, 19694.78746, 1000]
    - [learner_rollouts, -1247.835323, 39557.18663, 1000]
    - [learner_rollouts, -1308.337149, 39991.50088, 1000]
    - [learner_rollouts, -264.8744163, 39353.22443, 1000]
    - [learner_rollouts, -1113.50833, 40859.93158, 1000]
    - [learner_rollouts, -1088.675958, 39241.25028, 1000]
    - [learner_rollouts, -938.2630711, 40456.44026, 1000]
    - [learner_rollouts, -1072.335966, 29723.02118, 1000]
    - [learner_rollouts, -178.834697, 35612.30969, 1000]
    - [learner_rollouts, -1062.186324, 40842.67617, 1000]
    - [learner_rollouts, -194.993647, 39314.82228, 1000]
    - [learner_rollouts, -236.14468, 40828.05803, 1000]
    - [learner_rollouts, -1041.466336, 41928.21387, 1000]
    - [learner_rollouts, -951.987251, 39919.52803, 1000]
    - [learner_rollouts, -373.7477213, 39523.49629, 1000]
wasserstein:
  w1: 1.291673128
  w2: 1.349814578
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 32.08690517

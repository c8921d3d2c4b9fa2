# treward evaluate --reward runs/ant_te16_s0/reward.yaml --policy runs/ant_te16_s0/policy.bin --bag ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
reward_expression: -3.931*ankle_3_vel + 0.4941*ankle_4_vel - 232.1*ankle_3_vel^2 + 78.74*ankle_3_vel*ankle_4_vel - 9.722*ankle_3_vel^2*ankle_4_vel - 13.46*ankle_1 + 0.1085*torso_vz + 0.273*torso_wx + 7.059*ankle_1*torso_vz + 3.979*ankle_1*torso_wx + 130.9*torso_vz*torso_wx + 361.5*ankle_1*torso_vz*torso_wx + 87.82*torso_z + 0.1425*torso_z*torso_vz + 1.76*torso_z*torso_wx + 357.2*torso_z*torso_vz*torso_wx + 0.6226*hip_2 + 161.6*torso_vx - 8.719*hip_2*torso_vx - 13.16*torso_z*ankle_4_vel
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
  policy_file: runs/ant_te16_s0/policy.bin
  pooled:
    episodes: 5
    return_mean: -1372.17803
    return_std: 274.6211416
    mean_x_velocity: 0.1668286845
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: -1372.17803
        return_std: 274.6211416
        mean_x_velocity: 0.1668286845
        mean_length: 1000
        returns: [-1293.397237, -1682.957355, -1068.96062, -1707.634759, -1107.940182]
        x_velocities: [0.3174282428, 0.006301463053, 0.2875706245, 0.04624473265, 0.1765983594]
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
return_ratio: -0.3361016946
correlation:
  pearson: 0.9031818122
  pearson_without_learner: 0.9962419646
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 96247.97541, 1000]
    - [expert_policy_rollouts, 4069.085201, 88622.89892, 1000]
    - [expert_policy_rollouts, 4466.268593, 92081.85868, 1000]
    - [expert_policy_rollouts, 4616.9704, 97016.18853, 1000]
    - [expert_policy_rollouts, 4462.268195, 92434.05682, 1000]
    - [expert_policy_rollouts, 4257.440553, 90873.72018, 1000]
    - [expert_policy_rollouts, 4619.037987, 96020.86573, 1000]
    - [expert_policy_rollouts, 4612.49619, 95893.53275, 1000]
    - [expert_policy_rollouts, 4530.145487, 94708.3342, 1000]
    - [expert_policy_rollouts, 4289.379547, 91068.18735, 1000]
    - [expert_policy_rollouts, 4484.455314, 93442.7025, 1000]
    - [expert_policy_rollouts, 4718.360772, 96722.49832, 1000]
    - [expert_policy_rollouts, 1652.869029, 36401.02236, 1000]
    - [expert_policy_rollouts, 4364.07619, 92831.96183, 1000]
    - [expert_policy_rollouts, 4312.233515, 92546.56209, 1000]
    - [expert_policy_rollouts, 4344.440161, 91884.53728, 1000]
    - [expert_policy_rollouts, 4411.372583, 93267.1289, 1000]
    - [expert_policy_rollouts, 4643.455105, 95851.47233, 1000]
    - [expert_policy_rollouts, 4459.851667, 93632.00447, 1000]
    - [expert_policy_rollouts, 4601.949527, 93762.09941, 1000]
    - [expert_policy_rollouts, 4441.343103, 91158.01716, 1000]
    - [expert_policy_rollouts, 1277.101644, 26517.24444, 1000]
    - [expert_policy_rollouts, 4156.022265, 89646.75992, 1000]
    - [expert_policy_rollouts, 3389.34695, 70154.33759, 1000]
    - [expert_policy_rollouts, 4432.937146, 93114.47934, 1000]
    - [expert_policy_rollouts, 4652.391334, 95213.38443, 1000]
    - [expert_policy_rollouts, 1010.821529, 22173.82531, 1000]
    - [expert_policy_rollouts, 4433.250959, 92439.83385, 1000]
    - [expert_policy_rollouts, 4094.084297, 88118.97472, 1000]
    - [expert_policy_rollouts, 444.3483421, 27721.80338, 1000]
    - [expert_policy_rollouts, 4540.199873, 94826.52601, 1000]
    - [expert_policy_rollouts, 4416.78171, 91634.29278, 1000]
    - [expert_policy_rollouts, 4461.865316, 93701.0505, 1000]
    - [expert_policy_rollouts, 4540.590248, 94484.7221, 1000]
    - [expert_policy_rollouts, 4449.174856, 93843.63981, 1000]
    - [expert_policy_rollouts, 4448.870466, 93458.79732, 1000]
    - [expert_policy_rollouts, 4274.71491, 90764.55091, 1000]
    - [expert_policy_rollouts, 4430.16955, 93334.7635, 1000]
    - [expert_policy_rollouts, 4200.811188, 89211.86419, 1000]
    - [expert_policy_rollouts, 4451.323994, 93803.6514, 1000]
    - [expert_policy_rollouts, 4276.818287, 91713.28981, 1000]
    - [expert_policy_rollouts, 4401.359936, 92046.41102, 1000]
    - [expert_policy_rollouts, 4199.009764, 89503.45801, 1000]
    - [expert_policy_rollouts, 4623.23815, 95251.36941, 1000]
    - [expert_policy_rollouts, 4536.825867, 94489.88533, 1000]
    - [expert_policy_rollouts, 4462.352222, 92969.64697, 1000]
    - [expert_policy_rollouts, 4524.842645, 92860.24958, 1000]
    - [expert_policy_rollouts, 4264.799302, 90003.62985, 1000]
    - [expert_policy_rollouts, 2949.879662, 61106.91211, 1000]
    - [expert_policy_rollouts, 4414.216822, 93261.1227, 1000]
    - [non_expert_demos, 560.291428, 27498.67657, 1000]
    - [non_expert_demos, 851.0480317, 27588.39633, 1000]
    - [non_expert_demos, 295.8808268, 27620.35748, 1000]
    - [non_expert_demos, 841.5335258, 27532.22286, 1000]
    - [non_expert_demos, 851.8970256, 27661.67234, 1000]
    - [non_expert_demos, 852.7809493, 27670.12254, 1000]
    - [non_expert_demos, 451.744037, 27883.79996, 1000]
    - [non_expert_demos, 824.6002671, 27800.58517, 1000]
    - [non_expert_demos, 842.6573053, 27755.74139, 1000]
    - [non_expert_demos, 825.3701471, 27556.52807, 1000]
    - [non_expert_demos, 839.8825528, 27725.92611, 1000]
    - [non_expert_demos, 813.6113791, 27488.9364, 1000]
    - [non_expert_demos, 829.7060302, 27532.52089, 1000]
    - [non_expert_demos, 846.6551972, 27570.40485, 1000]
    - [non_expert_demos, 817.6618984, 27662.50152, 1000]
    - [non_expert_demos, 845.9031692, 27762.79445, 1000]
    - [non_expert_demos, 845.2692949, 27479.07487, 1000]
    - [non_expert_demos, 821.2874739, 27509.44026, 1000]
    - [non_expert_demos, 829.1927565, 27422.4812, 1000]
    - [non_expert_demos, 845.245289, 27553.32664, 1000]
    - [learner_rollouts, -1223.101533, 40038.5289, 1000]
    - [learner_rollouts, -1875.872967, 19949.74449, 1000]
    - [learner_rollouts, -2176.077129, 15615.1222, 1000]
    - [learner_rollouts, -1349.908934, 44543.30253, 1000]
    - [learner_rollouts, -1286.842016, 31829.05504, 1000]
    - [learner_rollouts, -1426.77774, 42514.95293, 1000]
    - [learner_rollouts, -1311.224131, 39499.79274, 1000]
    - [learner_rollouts, -1171.129983, 44198.41331, 1000]
    - [learner_rollouts, -1552.783378, 27221.91812, 1000]
    - [learner_rollouts, -1302.321931, 44799.33829, 1000]
    - [learner_rollouts, -1096.347591, 47935.81206, 1000]
    - [learner_rollouts, -1765.496717, 27161.73194, 1000]
    - [learner_rollouts, -1705.310023, 21515.26443, 1000]
    - [learner_rollouts, -1223.05077, 34653.92292, 1000]
    - [learner_rollouts, -1604.644049, 39046.33326, 1000]
    - [learner_rollouts, -2189.149671, 13645.36368, 1000]
    - [learner_rollouts, -1830.904816, 15043.11687, 1000]
    - [learner_rollouts, -1275.774387, 17788.64895, 1000]
    - [learner_rollouts, -1578.324726, 33154.84638, 1000]
    - [learner_rollouts, -1602.675868, 22621.00025, 1000]
    - [learner_rollouts, -1136.439619, 43503.77025, 1000]
    - [learner_rollouts, -1271.867563, 33015.05931, 1000]
    - [learner_rollouts, -1261.796617, 47278.75489, 1000]
    - [learner_rollouts, -1234.55711, 44235.44644, 1000]
    - [learner_rollouts, -2199.049381, 17615.06333, 1000]
    - [learner_rollouts, -1404.559903, 30721.90615, 1000]
    - [learner_rollouts, -1919.183812, 34111.077, 1000]
    - [learner_rollouts, -2066.301107, 21329.67073, 1000]
    - [learner_rollouts, -1745.676921, 28464.94734, 1000]
    - [learner_rollouts, -1130.571067, 38884.95104, 1000]
    - [learner_rollouts, -1171.58716, 44205.86827, 1000]
    - [learner_rollouts, -1029.155702, 48594.83372, 1000]
    - [learner_rollouts, -1643.621944, 33146.54373, 1000]
    - [learner_rollouts, -1140.933591, 44309.11985, 1000]
    - [learner_rollouts, -1474.950655, 39614.15335, 1000]
    - [learner_rollouts, -1351.010255, 40003.44324, 1000]
    - [learner_rollouts, -1072.603436, 46276.58836, 1000]
    - [learner_rollouts, -1040.367729, 45757.91908, 1000]
    - [learner_rollouts, -1453.485879, 33578.72663, 1000]
    - [learner_rollouts, -1211.388863, 49694.31261, 1000]
    - [learner_rollouts, -1150.697233, 41128.06837, 1000]
    - [learner_rollouts, -1573.738917, 22655.31898, 1000]
    - [learner_rollouts, -2235.301835, 13603.47395, 1000]
    - [learner_rollouts, -1272.206447, 34641.21953, 1000]
    - [learner_rollouts, -1196.019132, 42600.39202, 1000]
    - [learner_rollouts, -1347.863908, 43869.27917, 1000]
    - [learner_rollouts, -2043.139677, 14602.45758, 1000]
    - [learner_rollouts, -1021.583103, 43959.15367, 1000]
    - [learner_rollouts, -1372.42635, 42006.30526, 1000]
    - [learner_rollouts, -1360.907089, 39025.48778, 1000]
    - [learner_rollouts, -1597.431278, 22564.41217, 1000]
    - [learner_rollouts, -1948.205928, 24072.53488, 1000]
    - [learner_rollouts, -2112.99365, 16373.93604, 1000]
    - [learner_rollouts, -1228.467555, 40272.28294, 1000]
    - [learner_rollouts, -1237.647928, 43367.81024, 1000]
    - [learner_rollouts, -1763.862314, 15304.88846, 1000]
    - [learner_rollouts, -1932.760681, 33496.59176, 1000]
    - [learner_rollouts, -1270.514448, 32808.30101, 1000]
    - [learner_rollouts, -1951.003433, 18107.56653, 1000]
    - [learner_rollouts, -1294.337911, 39510.01787, 1000]
    - [learner_rollouts, -1471.526455, 38078.23619, 1000]
    - [learner_rollouts, -1333.56013, 45262.21885, 1000]
    - [learner_rollouts, -1369.809746, 41491.35239, 1000]
    - [learner_rollouts, -1827.586045, 35869.13249, 1000]
    - [learner_rollouts, -1379.084649, 37613.42246, 1000]
    - [learner_rollouts, -1602.942214, 33332.37745, 1000]
    - [learner_rollouts, -1823.961182, 21279.44787, 1000]
    - [learner_rollouts, -1430.816722, 31340.73658, 1000]
    - [learner_rollouts, -1509.186849, 33815.61159, 1000]
    - [learner_rollouts, -1832.32868, 14528.98054, 1000]
    - [learner_rollouts, -1307.547825, 43508.97985, 1000]
    - [learner_rollouts, -1865.876184, 15810.45145, 1000]
    - [learner_rollouts, -2154.072381, 14141.02183, 1000]
    - [learner_rollouts, -1201.107463, 34621.96813, 1000]
    - [learner_rollouts, -1430.43198, 39634.63352, 1000]
    - [learner_rollouts, -1124.325194, 44639.14246, 1000]
    - [learner_rollouts, -1172.17271, 45517.67919, 1000]
    - [learner_rollouts, -1230.668557, 44170.64956, 1000]
    - [learner_rollouts, -1243.914209, 42513.95598, 1000]
    - [learner_rollouts, -1317.438161, 33229.01488, 1000]
wasserstein:
  w1: 1.504904521
  w2: 1.523092926
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 64.15321875

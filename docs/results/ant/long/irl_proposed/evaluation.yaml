# treward evaluate --reward runs/ant_long_s0/reward.yaml --policy runs/ant_long_s0/policy.bin --bag ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
reward_expression: -8.424*ankle_3_vel + 1.1*ankle_4_vel - 297.6*ankle_3_vel^2 + 197.1*ankle_3_vel*ankle_4_vel - 18.2*ankle_3_vel^2*ankle_4_vel - 30.87*ankle_1 + 0.1344*torso_vz - 0.6416*torso_wx + 3.186*ankle_1*torso_vz - 26.81*ankle_1*torso_wx + 153.2*torso_vz*torso_wx + 304.1*ankle_1*torso_vz*torso_wx + 64.26*torso_z + 0.08326*torso_z*torso_vz - 0.8698*torso_z*torso_wx + 362.9*torso_z*torso_vz*torso_wx - 4.245*hip_2 + 251.6*torso_vx - 17.21*hip_2*torso_vx - 20.27*torso_z*ankle_4_vel
reward_parameters: 20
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
  policy_file: runs/ant_long_s0/policy.bin
  pooled:
    episodes: 30
    return_mean: -17.36642571
    return_std: 63.9093729
    mean_x_velocity: 1.292171337
    mean_length: 966.2666667
  std_of_seed_means: 20.54770593
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: -2.931187282
        return_std: 73.86196222
        mean_x_velocity: 1.31146817
        mean_length: 978.5
        returns: [25.65517429, 73.5951085, -24.31979895, 47.83273666, -7.505424588, 87.83709578, -81.25348829, -132.7689612, -91.4039487, 73.01963366]
        x_velocities: [1.316304362, 1.380068895, 1.301537514, 1.351090552, 1.299314847, 1.404881567, 1.246958516, 1.238300175, 1.240734061, 1.33549121]
        lengths: [1000, 1000, 1000, 1000, 1000, 785, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -2.743022802
        return_std: 51.54161274
        mean_x_velocity: 1.304839203
        mean_length: 1000
        returns: [-49.14924658, -30.2736174, 101.5737027, -8.381836961, 26.24261621, 44.65889674, -95.39001675, 2.992426864, 11.77709166, -31.48024451]
        x_velocities: [1.294939735, 1.260249054, 1.410764881, 1.300802734, 1.329254954, 1.342948324, 1.1877775, 1.316738342, 1.316982351, 1.287934151]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: -46.42506704
        return_std: 53.61410141
        mean_x_velocity: 1.260206637
        mean_length: 920.3
        returns: [-40.94434945, -51.64102241, 15.6988373, -8.965005559, 24.5168453, -135.0100869, -37.46696881, -116.0637773, -109.0687692, -5.306373386]
        x_velocities: [1.283817834, 1.275793156, 1.323948752, 1.271334886, 1.309130227, 1.207908517, 1.266470975, 1.214295488, 1.18466083, 1.264705707]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 203]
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
return_ratio: -0.004253737475
correlation:
  pearson: 0.8592290997
  pearson_without_learner: 0.9973856148
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 115374.6473, 1000]
    - [expert_policy_rollouts, 4618.571769, 117381.6548, 1000]
    - [expert_policy_rollouts, 4713.150117, 119880.0762, 1000]
    - [expert_policy_rollouts, 4584.819919, 115265.9345, 1000]
    - [expert_policy_rollouts, 3115.990905, 78151.71679, 1000]
    - [expert_policy_rollouts, 4323.493769, 110938.5729, 1000]
    - [expert_policy_rollouts, 1426.172141, 36217.42347, 344]
    - [expert_policy_rollouts, 4687.118011, 117636.7102, 1000]
    - [expert_policy_rollouts, 4526.001707, 114819.8389, 1000]
    - [expert_policy_rollouts, 4421.071121, 113647.3889, 1000]
    - [expert_policy_rollouts, 4721.75916, 119297.9916, 1000]
    - [expert_policy_rollouts, 4462.975749, 113604.0811, 1000]
    - [expert_policy_rollouts, 4487.33758, 113950.12, 1000]
    - [expert_policy_rollouts, 4743.405292, 119665.5214, 1000]
    - [expert_policy_rollouts, 1663.398642, 42797.11484, 415]
    - [expert_policy_rollouts, 4503.060514, 113810.9699, 1000]
    - [expert_policy_rollouts, 4874.589955, 123345.4129, 1000]
    - [expert_policy_rollouts, 4596.771937, 116765.8929, 1000]
    - [expert_policy_rollouts, 4438.499485, 114968.1195, 1000]
    - [expert_policy_rollouts, 4386.935092, 111794.7325, 1000]
    - [expert_policy_rollouts, 4715.277705, 119306.8181, 1000]
    - [expert_policy_rollouts, 4710.338422, 118990.8169, 1000]
    - [expert_policy_rollouts, 4475.328624, 113677.4334, 1000]
    - [expert_policy_rollouts, 4564.392425, 115729.6895, 1000]
    - [expert_policy_rollouts, 4239.173107, 107255.1978, 1000]
    - [expert_policy_rollouts, 4559.725431, 116123.3015, 1000]
    - [expert_policy_rollouts, 4430.643557, 113359.1679, 1000]
    - [expert_policy_rollouts, 4546.42194, 114912.5664, 1000]
    - [expert_policy_rollouts, 4338.351627, 111220.6809, 1000]
    - [expert_policy_rollouts, 4547.180916, 115910.2704, 1000]
    - [expert_policy_rollouts, 4686.01603, 119057.9803, 1000]
    - [expert_policy_rollouts, 4269.014017, 108847.3246, 1000]
    - [expert_policy_rollouts, 4401.10552, 112960.6203, 1000]
    - [expert_policy_rollouts, 4451.760018, 112736.2792, 1000]
    - [expert_policy_rollouts, 4457.259455, 112553.5645, 1000]
    - [expert_policy_rollouts, 4158.123039, 107621.5714, 1000]
    - [expert_policy_rollouts, 4537.628368, 115075.3127, 1000]
    - [expert_policy_rollouts, 4385.821469, 111975.7649, 1000]
    - [expert_policy_rollouts, 4428.636578, 113495.8957, 1000]
    - [expert_policy_rollouts, 4426.368508, 113095.8263, 1000]
    - [expert_policy_rollouts, 4567.278251, 116301.466, 1000]
    - [expert_policy_rollouts, 4564.998239, 115538.3813, 1000]
    - [expert_policy_rollouts, 4654.572562, 118336.4243, 1000]
    - [expert_policy_rollouts, 1063.799356, 27081.39373, 252]
    - [expert_policy_rollouts, 2925.405078, 65900.05674, 1000]
    - [expert_policy_rollouts, 4642.035398, 116608.1314, 1000]
    - [expert_policy_rollouts, 4451.679536, 113368.0133, 1000]
    - [expert_policy_rollouts, 4328.118637, 110687.5276, 1000]
    - [expert_policy_rollouts, 4492.387946, 114074.4594, 1000]
    - [expert_policy_rollouts, 4689.797765, 118445.7703, 1000]
    - [non_expert_demos, 560.291428, 4849.491169, 1000]
    - [non_expert_demos, 851.0480317, 5028.318457, 1000]
    - [non_expert_demos, 295.8808268, 5786.136385, 1000]
    - [non_expert_demos, 841.5335258, 4940.31317, 1000]
    - [non_expert_demos, 851.8970256, 5070.78603, 1000]
    - [non_expert_demos, 852.7809493, 5092.696486, 1000]
    - [non_expert_demos, 451.744037, 5238.11503, 1000]
    - [non_expert_demos, 824.6002671, 5451.453486, 1000]
    - [non_expert_demos, 842.6573053, 5282.758041, 1000]
    - [non_expert_demos, 825.3701471, 4961.701694, 1000]
    - [non_expert_demos, 839.8825528, 5177.892027, 1000]
    - [non_expert_demos, 813.6113791, 4809.62756, 1000]
    - [non_expert_demos, 829.7060302, 4859.514532, 1000]
    - [non_expert_demos, 846.6551972, 4923.886146, 1000]
    - [non_expert_demos, 817.6618984, 5146.100036, 1000]
    - [non_expert_demos, 845.9031692, 5229.268049, 1000]
    - [non_expert_demos, 845.2692949, 4825.80559, 1000]
    - [non_expert_demos, 821.2874739, 4901.419022, 1000]
    - [non_expert_demos, 829.1927565, 4759.006506, 1000]
    - [non_expert_demos, 845.245289, 4946.679583, 1000]
    - [learner_rollouts, 32.31218152, 49588.29636, 1000]
    - [learner_rollouts, -3.931328366, 39453.11763, 791]
    - [learner_rollouts, -37.35382512, 48719.68184, 1000]
    - [learner_rollouts, -82.01462967, 47529.64796, 1000]
    - [learner_rollouts, -68.28927097, 49190.64511, 1000]
    - [learner_rollouts, -8.981910494, 49616.73339, 1000]
    - [learner_rollouts, -13.31324553, 49680.78758, 1000]
    - [learner_rollouts, -93.59312847, 48511.81161, 1000]
    - [learner_rollouts, 165.9916951, 51353.6037, 981]
    - [learner_rollouts, 128.5043982, 51338.77781, 1000]
    - [learner_rollouts, -70.57547502, 49708.70604, 1000]
    - [learner_rollouts, 32.3213813, 49883.61628, 1000]
    - [learner_rollouts, -1.066151319, 22055.96602, 445]
    - [learner_rollouts, -37.07409868, 30485.3182, 632]
    - [learner_rollouts, -83.57485742, 47553.5772, 1000]
    - [learner_rollouts, 143.3693455, 52550.62749, 1000]
    - [learner_rollouts, 91.56700023, 51891.65815, 1000]
    - [learner_rollouts, 174.5078854, 53032.20112, 1000]
    - [learner_rollouts, 35.95641299, 50472.32865, 1000]
    - [learner_rollouts, 3.152225132, 48879.04468, 1000]
    - [learner_rollouts, 33.17177049, 50522.72593, 1000]
    - [learner_rollouts, -15.61012872, 50416.18982, 1000]
    - [learner_rollouts, 75.08981907, 50889.03614, 1000]
    - [learner_rollouts, -15.98937349, 49780.80176, 1000]
    - [learner_rollouts, 30.22382471, 51321.79546, 1000]
    - [learner_rollouts, 96.78984689, 51694.22852, 1000]
    - [learner_rollouts, 4.725297472, 50073.89889, 1000]
    - [learner_rollouts, 65.86981258, 51104.29345, 1000]
    - [learner_rollouts, -74.28539069, 48338.20557, 1000]
    - [learner_rollouts, -29.53863025, 49512.86785, 1000]
    - [learner_rollouts, -29.07369318, 49484.2748, 1000]
    - [learner_rollouts, -1120.698438, 7502.965399, 1000]
    - [learner_rollouts, -88.36239872, 49166.09675, 1000]
    - [learner_rollouts, -60.93784615, 49324.27522, 1000]
    - [learner_rollouts, 78.33048833, 51750.36864, 1000]
    - [learner_rollouts, -41.03573942, 48930.03533, 1000]
    - [learner_rollouts, -778.2632366, 18584.77641, 1000]
    - [learner_rollouts, 25.80439611, 51156.82687, 1000]
    - [learner_rollouts, -3.879550244, 951.2656864, 20]
    - [learner_rollouts, -4.299031911, 376.676972, 10]
    - [learner_rollouts, 51.18084433, 50798.14539, 1000]
    - [learner_rollouts, 32.10604916, 49955.64897, 1000]
    - [learner_rollouts, -669.3522088, 16334.41778, 1000]
    - [learner_rollouts, -8.144977244, 49107.32565, 1000]
    - [learner_rollouts, -113.0173445, 47866.43209, 1000]
    - [learner_rollouts, 74.43706491, 51056.50489, 1000]
    - [learner_rollouts, -33.92045957, 49777.03327, 1000]
    - [learner_rollouts, -62.97256257, 48575.21978, 1000]
    - [learner_rollouts, -120.2234396, 47388.73508, 1000]
    - [learner_rollouts, 148.5508149, 52289.01515, 1000]
    - [learner_rollouts, -81.66433529, 49496.67684, 1000]
    - [learner_rollouts, 81.77850605, 51609.0479, 1000]
    - [learner_rollouts, -157.3469398, 47063.00737, 1000]
    - [learner_rollouts, 128.4848576, 52335.16435, 1000]
    - [learner_rollouts, 27.79906992, 50295.53513, 1000]
    - [learner_rollouts, 10.88767616, 45565.34837, 915]
    - [learner_rollouts, 48.57628946, 50994.48751, 1000]
    - [learner_rollouts, 73.62140315, 51066.96055, 1000]
    - [learner_rollouts, 12.28073817, 49628.94435, 1000]
    - [learner_rollouts, 60.23301301, 51410.23555, 1000]
    - [learner_rollouts, 49.95535789, 51094.64713, 1000]
    - [learner_rollouts, 52.45694331, 50705.00322, 1000]
    - [learner_rollouts, -148.8308575, 47240.86534, 1000]
    - [learner_rollouts, 82.29127312, 51347.65504, 1000]
    - [learner_rollouts, 169.2152126, 52433.88321, 1000]
    - [learner_rollouts, 42.13892731, 50144.54474, 1000]
    - [learner_rollouts, 49.61697771, 50918.27209, 1000]
    - [learner_rollouts, 143.1700486, 52126.58107, 1000]
    - [learner_rollouts, 47.76706092, 51487.56013, 1000]
    - [learner_rollouts, 96.90060843, 51805.36925, 1000]
    - [learner_rollouts, -113.570917, 47195.66417, 1000]
    - [learner_rollouts, -64.39678136, 48545.40506, 1000]
    - [learner_rollouts, -29.93694925, 48865.79823, 1000]
    - [learner_rollouts, -119.2215488, 47229.58728, 1000]
    - [learner_rollouts, -1.607704831, 48770.82846, 1000]
    - [learner_rollouts, 46.9136675, 51710.21224, 1000]
    - [learner_rollouts, -14.98099578, 50414.88694, 1000]
    - [learner_rollouts, 48.87441747, 51639.23689, 1000]
    - [learner_rollouts, 102.241209, 52128.34737, 1000]
    - [learner_rollouts, 4.491061499, 49240.87788, 1000]
wasserstein:
  w1: 1.145280378
  w2: 1.163655531
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 28988
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 40.27894134

# treward evaluate --reward runs/ant_ap05_task_schedule/reward.yaml --policy runs/ant_ap05_task_schedule/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -6.563*ankle_3_vel + 0.6566*ankle_4_vel - 291.5*ankle_3_vel^2 + 53.69*ankle_3_vel*ankle_4_vel - 28.22*ankle_3_vel^2*ankle_4_vel - 14.3*ankle_1 + 0.009523*torso_vz - 0.8877*torso_wx - 2.223*ankle_1*torso_vz - 21.87*ankle_1*torso_wx + 62.2*torso_vz*torso_wx + 57.56*ankle_1*torso_vz*torso_wx + 87.96*torso_z - 0.2318*torso_z*torso_vz - 2.728*torso_z*torso_wx + 97.4*torso_z*torso_vz*torso_wx - 4.32*hip_2 + 155.3*torso_vx - 11.94*hip_2*torso_vx - 12.46*torso_z*ankle_4_vel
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
  policy_file: runs/ant_ap05_task_schedule/policy.bin
  pooled:
    episodes: 30
    return_mean: -0.8266148768
    return_std: 228.7552689
    mean_x_velocity: 0.8420375334
    mean_length: 706.6
  std_of_seed_means: 36.14293754
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 4.068800905
        return_std: 188.4855307
        mean_x_velocity: 0.7304095484
        mean_length: 617.3
        returns: [2.687936526, 175.3051601, -420.568541, 131.4400916, 252.2203588, 71.455532, -224.8634701, 99.12429638, -36.59468407, -9.518671016]
        x_velocities: [0.9940073683, 1.139079561, 0.0342471271, 1.159911355, 1.12784147, 1.191591279, 0.1980168776, 1.334903816, -0.1995180127, 0.3240146414]
        lengths: [530, 1000, 1000, 1000, 1000, 326, 1000, 273, 34, 10]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -47.33671125
        return_std: 319.349307
        mean_x_velocity: 0.8651300269
        mean_length: 573.8
        returns: [0.1034645534, 67.28871233, 45.17948429, 46.26142674, 212.7515796, -82.94668422, 52.87325427, -975.8671395, 162.1155227, -1.126733333]
        x_velocities: [0.9301173321, 1.037219652, 1.172356444, 1.045546547, 1.179970113, 0.5112824857, 0.9723571255, -0.0663751327, 1.096233326, 0.7725923766]
        lengths: [50, 430, 384, 666, 1000, 1000, 300, 1000, 781, 127]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 40.78806572
        return_std: 124.7285382
        mean_x_velocity: 0.9305730251
        mean_length: 928.7
        returns: [-186.8995347, 14.29429694, 112.5105276, 238.5246381, -84.05708281, 143.9853417, -17.33839116, -38.63938462, 191.8203024, 33.67994372]
        x_velocities: [0.7819598235, 0.9863992491, 1.06499756, 1.176140051, 0.3844668153, 1.132794677, 0.8484582091, 0.8000484818, 1.13952296, 0.9909424238]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 287, 1000, 1000, 1000]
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
return_ratio: -0.0002024712936
learned_return_gap: 50831.70465
correlation:
  pearson: 0.8765296072
  pearson_without_learner: 0.9973905295
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 90197.30059, 1000]
    - [expert_policy_rollouts, 4618.571769, 91360.76666, 1000]
    - [expert_policy_rollouts, 4713.150117, 92529.57641, 1000]
    - [expert_policy_rollouts, 4584.819919, 89741.39834, 1000]
    - [expert_policy_rollouts, 3115.990905, 64906.23932, 1000]
    - [expert_policy_rollouts, 4323.493769, 87644.74302, 1000]
    - [expert_policy_rollouts, 1426.172141, 29120.08538, 344]
    - [expert_policy_rollouts, 4687.118011, 91204.87398, 1000]
    - [expert_policy_rollouts, 4526.001707, 89880.08836, 1000]
    - [expert_policy_rollouts, 4421.071121, 89314.70835, 1000]
    - [expert_policy_rollouts, 4721.75916, 92244.38532, 1000]
    - [expert_policy_rollouts, 4462.975749, 89541.61491, 1000]
    - [expert_policy_rollouts, 4487.33758, 88861.32737, 1000]
    - [expert_policy_rollouts, 4743.405292, 92383.48405, 1000]
    - [expert_policy_rollouts, 1663.398642, 34639.42495, 415]
    - [expert_policy_rollouts, 4503.060514, 89142.36369, 1000]
    - [expert_policy_rollouts, 4874.589955, 94907.90668, 1000]
    - [expert_policy_rollouts, 4596.771937, 91359.41812, 1000]
    - [expert_policy_rollouts, 4438.499485, 89936.19701, 1000]
    - [expert_policy_rollouts, 4386.935092, 87779.3163, 1000]
    - [expert_policy_rollouts, 4715.277705, 92400.2385, 1000]
    - [expert_policy_rollouts, 4710.338422, 92529.17541, 1000]
    - [expert_policy_rollouts, 4475.328624, 88871.30794, 1000]
    - [expert_policy_rollouts, 4564.392425, 90260.24429, 1000]
    - [expert_policy_rollouts, 4239.173107, 85101.47766, 1000]
    - [expert_policy_rollouts, 4559.725431, 90622.01649, 1000]
    - [expert_policy_rollouts, 4430.643557, 88796.28928, 1000]
    - [expert_policy_rollouts, 4546.42194, 89995.4233, 1000]
    - [expert_policy_rollouts, 4338.351627, 87796.74427, 1000]
    - [expert_policy_rollouts, 4547.180916, 90645.98247, 1000]
    - [expert_policy_rollouts, 4686.01603, 92020.36113, 1000]
    - [expert_policy_rollouts, 4269.014017, 86719.89435, 1000]
    - [expert_policy_rollouts, 4401.10552, 88632.56033, 1000]
    - [expert_policy_rollouts, 4451.760018, 88771.3344, 1000]
    - [expert_policy_rollouts, 4457.259455, 88603.00138, 1000]
    - [expert_policy_rollouts, 4158.123039, 85110.66601, 1000]
    - [expert_policy_rollouts, 4537.628368, 89590.90348, 1000]
    - [expert_policy_rollouts, 4385.821469, 88387.24692, 1000]
    - [expert_policy_rollouts, 4428.636578, 89053.99803, 1000]
    - [expert_policy_rollouts, 4426.368508, 89100.1014, 1000]
    - [expert_policy_rollouts, 4567.278251, 90558.07796, 1000]
    - [expert_policy_rollouts, 4564.998239, 89871.93157, 1000]
    - [expert_policy_rollouts, 4654.572562, 91794.67349, 1000]
    - [expert_policy_rollouts, 1063.799356, 21627.03547, 252]
    - [expert_policy_rollouts, 2925.405078, 55736.42559, 1000]
    - [expert_policy_rollouts, 4642.035398, 90575.98977, 1000]
    - [expert_policy_rollouts, 4451.679536, 88769.20255, 1000]
    - [expert_policy_rollouts, 4328.118637, 87214.264, 1000]
    - [expert_policy_rollouts, 4492.387946, 89246.60534, 1000]
    - [expert_policy_rollouts, 4689.797765, 91911.15061, 1000]
    - [non_expert_demos, 560.291428, 24548.78768, 1000]
    - [non_expert_demos, 851.0480317, 24587.1404, 1000]
    - [non_expert_demos, 295.8808268, 24735.85434, 1000]
    - [non_expert_demos, 841.5335258, 24520.64528, 1000]
    - [non_expert_demos, 851.8970256, 24685.11303, 1000]
    - [non_expert_demos, 852.7809493, 24638.29208, 1000]
    - [non_expert_demos, 451.744037, 24749.79569, 1000]
    - [non_expert_demos, 824.6002671, 24903.35384, 1000]
    - [non_expert_demos, 842.6573053, 24748.85617, 1000]
    - [non_expert_demos, 825.3701471, 24557.84743, 1000]
    - [non_expert_demos, 839.8825528, 24697.05798, 1000]
    - [non_expert_demos, 813.6113791, 24453.99173, 1000]
    - [non_expert_demos, 829.7060302, 24506.6194, 1000]
    - [non_expert_demos, 846.6551972, 24545.29336, 1000]
    - [non_expert_demos, 817.6618984, 24774.74147, 1000]
    - [non_expert_demos, 845.9031692, 24765.82509, 1000]
    - [non_expert_demos, 845.2692949, 24447.69699, 1000]
    - [non_expert_demos, 821.2874739, 24540.12973, 1000]
    - [non_expert_demos, 829.1927565, 24513.93921, 1000]
    - [non_expert_demos, 845.245289, 24544.43338, 1000]
    - [learner_rollouts, -17.35793824, 585.4769527, 18]
    - [learner_rollouts, 78.33133725, 50598.36078, 1000]
    - [learner_rollouts, 162.7152405, 50079.78884, 1000]
    - [learner_rollouts, -170.4587127, 29363.33843, 1000]
    - [learner_rollouts, -102.540638, 47285.89905, 1000]
    - [learner_rollouts, 253.4112872, 52828.35985, 1000]
    - [learner_rollouts, 12.48165855, 49941.20545, 1000]
    - [learner_rollouts, 128.9868129, 39890.52148, 758]
    - [learner_rollouts, 34.83192753, 7774.59493, 149]
    - [learner_rollouts, 224.7751824, 53159.55791, 1000]
    - [learner_rollouts, 15.11325015, 38105.31314, 1000]
    - [learner_rollouts, 22.18522015, 49979.36231, 1000]
    - [learner_rollouts, 13.51741939, 4902.322342, 95]
    - [learner_rollouts, -276.5400171, 15146.80453, 1000]
    - [learner_rollouts, 117.4678446, 35553.92186, 691]
    - [learner_rollouts, 41.36201436, 46603.87904, 1000]
    - [learner_rollouts, 149.9761161, 48942.39884, 956]
    - [learner_rollouts, 7.924546885, 40958.94406, 1000]
    - [learner_rollouts, 134.8836848, 51241.48437, 1000]
    - [learner_rollouts, -207.0146028, 39479.79882, 1000]
    - [learner_rollouts, 102.4148737, 50819.87734, 1000]
    - [learner_rollouts, 200.5778818, 53148.32558, 1000]
    - [learner_rollouts, 86.26667872, 48937.34755, 1000]
    - [learner_rollouts, -235.9372419, 40475.63593, 1000]
    - [learner_rollouts, 116.7488033, 51605.07022, 1000]
    - [learner_rollouts, 163.0548214, 51419.93585, 1000]
    - [learner_rollouts, -80.759563, 33117.63303, 1000]
    - [learner_rollouts, -145.4741339, 38138.50271, 1000]
    - [learner_rollouts, 141.245732, 31181.14582, 569]
    - [learner_rollouts, -140.983838, 42220.35231, 1000]
    - [learner_rollouts, 0.3805459189, 7824.069732, 157]
    - [learner_rollouts, -35.51918003, 41400.18921, 1000]
    - [learner_rollouts, -760.9448, 22021.98643, 1000]
    - [learner_rollouts, -971.9585102, 35103.41137, 1000]
    - [learner_rollouts, -4.590263224, 3642.219813, 75]
    - [learner_rollouts, 272.1012618, 52585.61264, 1000]
    - [learner_rollouts, 146.8561962, 51826.0009, 1000]
    - [learner_rollouts, 122.6555363, 51210.7972, 1000]
    - [learner_rollouts, -796.9402184, 42274.09648, 1000]
    - [learner_rollouts, -379.3693967, 43958.71635, 1000]
    - [learner_rollouts, -221.9802533, 35811.27478, 1000]
    - [learner_rollouts, 49.91745586, 10919.12664, 205]
    - [learner_rollouts, 60.12468682, 47687.9874, 1000]
    - [learner_rollouts, -1170.058536, 21745.57514, 1000]
    - [learner_rollouts, -101.8344426, 41693.49288, 1000]
    - [learner_rollouts, 140.5691933, 52303.8941, 1000]
    - [learner_rollouts, 163.1144948, 52156.17208, 1000]
    - [learner_rollouts, -486.4437235, 22439.45122, 1000]
    - [learner_rollouts, 125.0073635, 52229.71469, 1000]
    - [learner_rollouts, 85.56533393, 49192.3166, 1000]
    - [learner_rollouts, 238.684627, 52931.02176, 1000]
    - [learner_rollouts, 92.42655269, 44710.27475, 1000]
    - [learner_rollouts, 123.8688805, 52171.21079, 1000]
    - [learner_rollouts, 66.05066732, 50358.01708, 1000]
    - [learner_rollouts, -387.3701282, 35018.72017, 1000]
    - [learner_rollouts, 28.97887423, 6926.213, 138]
    - [learner_rollouts, -665.9832747, 20921.93711, 1000]
    - [learner_rollouts, -541.1857867, 27668.68838, 1000]
    - [learner_rollouts, -342.1622511, 28852.17309, 1000]
    - [learner_rollouts, -86.10810349, 17903.31423, 1000]
    - [learner_rollouts, 70.16896623, 50645.23226, 1000]
    - [learner_rollouts, 158.5694502, 52474.84332, 1000]
    - [learner_rollouts, 142.4842511, 51963.60295, 1000]
    - [learner_rollouts, 85.08427054, 51504.65942, 1000]
    - [learner_rollouts, -166.0648552, 27362.09428, 1000]
    - [learner_rollouts, 34.38048084, 15638.52581, 317]
    - [learner_rollouts, 119.2087941, 50829.35852, 1000]
    - [learner_rollouts, 122.2858296, 42755.28563, 828]
    - [learner_rollouts, -280.7251725, 23249.20098, 1000]
    - [learner_rollouts, 27.248721, 17879.3655, 348]
    - [learner_rollouts, -32.51605691, 38499.40837, 1000]
    - [learner_rollouts, 3.520127171, 13401.02706, 275]
    - [learner_rollouts, -140.5987973, 34135.03632, 1000]
    - [learner_rollouts, 90.55687701, 50629.9653, 1000]
    - [learner_rollouts, 47.34768167, 11286.91559, 229]
    - [learner_rollouts, 137.1885555, 52155.8774, 1000]
    - [learner_rollouts, 172.4734129, 51661.16888, 1000]
    - [learner_rollouts, -542.2475627, 19093.68657, 1000]
    - [learner_rollouts, 101.6357681, 51703.7892, 1000]
    - [learner_rollouts, 106.5736387, 51332.82004, 1000]
wasserstein:
  w1: 1.630179252
  w2: 1.649995753
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 21198
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 60.44402004

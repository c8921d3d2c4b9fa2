# treward evaluate --reward /work/main/runs/results_ant_standard/irl_linear/reward.yaml --policy /work/main/runs/results_ant_standard/irl_linear/policy.bin --bag /work/main/runs/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
reward_expression: 169*torso_z + 103.7*torso_qw - 13.88*torso_qx - 13.91*torso_qy - 41.28*torso_qz + 21.62*hip_1 - 46.12*ankle_1 + 1.138*hip_2 + 59.57*ankle_2 + 5.637*hip_3 + 20.96*ankle_3 + 5.479*hip_4 - 19.73*ankle_4 + 158.3*torso_vx + 14.73*torso_vy - 0.1173*torso_vz + 0.3426*torso_wx - 0.4841*torso_wy - 2.268*torso_wz - 0.7477*hip_1_vel + 0.8119*ankle_1_vel + 0.1635*hip_2_vel - 1.766*ankle_2_vel - 0.05824*hip_3_vel + 0.1114*ankle_3_vel + 0.4028*hip_4_vel + 0.3093*ankle_4_vel
reward_parameters: 27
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
  policy_file: /work/main/runs/results_ant_standard/irl_linear/policy.bin
  pooled:
    episodes: 30
    return_mean: -564.825701
    return_std: 410.209942
    mean_x_velocity: 0.3264100189
    mean_length: 1000
  std_of_seed_means: 55.96113915
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: -488.9628613
        return_std: 341.8394403
        mean_x_velocity: 0.3435806078
        mean_length: 1000
        returns: [-377.2628189, -399.2145006, -324.8121965, -446.879632, -456.159593, -344.7625613, -350.0285519, -360.5918552, -323.9010106, -1506.015893]
        x_velocities: [0.3976328463, 0.4517753522, 0.4507679804, 0.3412235347, 0.4579256184, 0.05055623772, 0.4700457299, 0.2332469322, 0.4405961819, 0.1420356646]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -583.2354455
        return_std: 386.5905461
        mean_x_velocity: 0.3103324546
        mean_length: 1000
        returns: [-1291.659139, -564.0300161, -1386.783405, -324.6693973, -319.9971522, -489.2557691, -294.6385848, -388.6016343, -424.6129068, -348.1064503]
        x_velocities: [0.1633354508, 0.3000679961, 0.1242433711, 0.09725893156, 0.3682895404, 0.3672111446, 0.4056848256, 0.3592760256, 0.479459751, 0.4384975096]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: -622.2787962
        return_std: 478.6597841
        mean_x_velocity: 0.3253169941
        mean_length: 1000
        returns: [-432.7782251, -2020.168546, -676.3162274, -363.7391561, -584.2448714, -356.8620648, -350.4326851, -392.0099024, -603.4316474, -442.8046366]
        x_velocities: [0.4723503153, 0.03147368501, 0.3168795432, 0.3589657952, 0.2224952933, 0.4697869037, 0.4095224546, 0.4219966393, 0.3022661362, 0.2474331752]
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
return_ratio: -0.1383485751
correlation:
  pearson: 0.7859520864
  pearson_without_learner: 0.8825806491
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 174867.485, 1000]
    - [expert_policy_rollouts, 4618.571769, 176525.6539, 1000]
    - [expert_policy_rollouts, 4713.150117, 175315.4502, 1000]
    - [expert_policy_rollouts, 4584.819919, 173942.8483, 1000]
    - [expert_policy_rollouts, 3115.990905, 110460.812, 1000]
    - [expert_policy_rollouts, 4323.493769, 171899.3955, 1000]
    - [expert_policy_rollouts, 1426.172141, 58159.52903, 344]
    - [expert_policy_rollouts, 4687.118011, 175852.1076, 1000]
    - [expert_policy_rollouts, 4526.001707, 175778.0658, 1000]
    - [expert_policy_rollouts, 4421.071121, 173399.1968, 1000]
    - [expert_policy_rollouts, 4721.75916, 176007.4378, 1000]
    - [expert_policy_rollouts, 4462.975749, 173368.4641, 1000]
    - [expert_policy_rollouts, 4487.33758, 171201.9092, 1000]
    - [expert_policy_rollouts, 4743.405292, 175122.6371, 1000]
    - [expert_policy_rollouts, 1663.398642, 70022.46993, 415]
    - [expert_policy_rollouts, 4503.060514, 174771.3735, 1000]
    - [expert_policy_rollouts, 4874.589955, 179436.0622, 1000]
    - [expert_policy_rollouts, 4596.771937, 175065.4632, 1000]
    - [expert_policy_rollouts, 4438.499485, 173511.8211, 1000]
    - [expert_policy_rollouts, 4386.935092, 171196.1545, 1000]
    - [expert_policy_rollouts, 4715.277705, 176886.7239, 1000]
    - [expert_policy_rollouts, 4710.338422, 177030.3403, 1000]
    - [expert_policy_rollouts, 4475.328624, 171844.5602, 1000]
    - [expert_policy_rollouts, 4564.392425, 174696.6773, 1000]
    - [expert_policy_rollouts, 4239.173107, 169121.453, 1000]
    - [expert_policy_rollouts, 4559.725431, 174374.5324, 1000]
    - [expert_policy_rollouts, 4430.643557, 173810.8226, 1000]
    - [expert_policy_rollouts, 4546.42194, 174445.6309, 1000]
    - [expert_policy_rollouts, 4338.351627, 171525.6576, 1000]
    - [expert_policy_rollouts, 4547.180916, 174391.3443, 1000]
    - [expert_policy_rollouts, 4686.01603, 177041.6772, 1000]
    - [expert_policy_rollouts, 4269.014017, 169324.7377, 1000]
    - [expert_policy_rollouts, 4401.10552, 173850.2795, 1000]
    - [expert_policy_rollouts, 4451.760018, 172736.709, 1000]
    - [expert_policy_rollouts, 4457.259455, 172431.9546, 1000]
    - [expert_policy_rollouts, 4158.123039, 168590.29, 1000]
    - [expert_policy_rollouts, 4537.628368, 172996.458, 1000]
    - [expert_policy_rollouts, 4385.821469, 170297.0096, 1000]
    - [expert_policy_rollouts, 4428.636578, 171604.9977, 1000]
    - [expert_policy_rollouts, 4426.368508, 173854.128, 1000]
    - [expert_policy_rollouts, 4567.278251, 174646.6283, 1000]
    - [expert_policy_rollouts, 4564.998239, 173566.6936, 1000]
    - [expert_policy_rollouts, 4654.572562, 175908.581, 1000]
    - [expert_policy_rollouts, 1063.799356, 43345.19122, 252]
    - [expert_policy_rollouts, 2925.405078, 87662.61244, 1000]
    - [expert_policy_rollouts, 4642.035398, 172623.2753, 1000]
    - [expert_policy_rollouts, 4451.679536, 172038.1873, 1000]
    - [expert_policy_rollouts, 4328.118637, 171177.0941, 1000]
    - [expert_policy_rollouts, 4492.387946, 172647.8296, 1000]
    - [expert_policy_rollouts, 4689.797765, 176269.8822, 1000]
    - [non_expert_policy_rollouts, 820.5572734, 88257.12439, 1000]
    - [non_expert_policy_rollouts, 665.1884675, 56523.15782, 1000]
    - [non_expert_policy_rollouts, 839.8616272, 83292.8393, 1000]
    - [non_expert_policy_rollouts, 493.4497837, 96777.0664, 1000]
    - [non_expert_policy_rollouts, 822.5158354, 89645.75299, 1000]
    - [non_expert_policy_rollouts, 859.6828569, 86225.03876, 1000]
    - [non_expert_policy_rollouts, 840.6451451, 81664.06756, 1000]
    - [non_expert_policy_rollouts, 450.5923454, -35764.58314, 1000]
    - [non_expert_policy_rollouts, 666.17121, 57217.61548, 1000]
    - [non_expert_policy_rollouts, 845.8402159, 79944.04749, 1000]
    - [non_expert_policy_rollouts, 833.8819231, 79734.92623, 1000]
    - [non_expert_policy_rollouts, 838.1905598, 90106.55053, 1000]
    - [non_expert_policy_rollouts, 836.2307477, 90098.80762, 1000]
    - [non_expert_policy_rollouts, 436.3356702, 83911.14602, 1000]
    - [non_expert_policy_rollouts, 501.7621489, -23972.88146, 1000]
    - [non_expert_policy_rollouts, 859.3977794, 89556.8827, 1000]
    - [non_expert_policy_rollouts, 830.1788231, 88931.26428, 1000]
    - [non_expert_policy_rollouts, 858.0933623, 89508.17809, 1000]
    - [non_expert_policy_rollouts, 846.1078423, 87687.69279, 1000]
    - [non_expert_policy_rollouts, 671.9733438, -89785.73662, 1000]
    - [non_expert_policy_rollouts, 324.230898, 75037.33298, 1000]
    - [non_expert_policy_rollouts, 383.6621064, -29446.19626, 1000]
    - [non_expert_policy_rollouts, 818.6221998, 89205.17526, 1000]
    - [non_expert_policy_rollouts, 837.5794426, 89762.98319, 1000]
    - [non_expert_policy_rollouts, 851.2356428, 85311.51199, 1000]
    - [non_expert_policy_rollouts, 849.8740072, 84424.76641, 1000]
    - [non_expert_policy_rollouts, 450.712607, 93034.49081, 1000]
    - [non_expert_policy_rollouts, 824.8736475, 89888.69096, 1000]
    - [non_expert_policy_rollouts, 821.2058553, 78222.34016, 1000]
    - [non_expert_policy_rollouts, 826.3286495, 89786.0718, 1000]
    - [non_expert_policy_rollouts, 723.086977, 24502.46737, 1000]
    - [non_expert_policy_rollouts, 854.1066147, 84712.83135, 1000]
    - [non_expert_policy_rollouts, 838.544807, 90353.19517, 1000]
    - [non_expert_policy_rollouts, 864.8085011, 85541.02977, 1000]
    - [non_expert_policy_rollouts, 852.6646977, 81607.67587, 1000]
    - [non_expert_policy_rollouts, 810.4984037, 88463.05498, 1000]
    - [non_expert_policy_rollouts, 854.187214, 88573.69304, 1000]
    - [non_expert_policy_rollouts, 832.4751313, 90194.28334, 1000]
    - [non_expert_policy_rollouts, 855.3347233, 83556.74642, 1000]
    - [non_expert_policy_rollouts, 848.6498995, 83907.12789, 1000]
    - [non_expert_policy_rollouts, 541.3894613, 94004.96748, 1000]
    - [non_expert_policy_rollouts, 862.0983079, 85866.34364, 1000]
    - [non_expert_policy_rollouts, 858.9013494, 87423.30091, 1000]
    - [non_expert_policy_rollouts, 384.6296104, 81441.94193, 1000]
    - [non_expert_policy_rollouts, 483.5144245, 96208.87408, 1000]
    - [non_expert_policy_rollouts, 850.9709165, 90089.86331, 1000]
    - [non_expert_policy_rollouts, 859.5083694, 88844.69856, 1000]
    - [non_expert_policy_rollouts, 805.9670199, 88103.4299, 1000]
    - [non_expert_policy_rollouts, 854.5323475, 89603.07699, 1000]
    - [non_expert_policy_rollouts, 865.1487311, 85650.65715, 1000]
    - [learner_rollouts, -681.2194086, 92120.9577, 1000]
    - [learner_rollouts, -382.7059611, 103904.0569, 1000]
    - [learner_rollouts, -675.4116108, 88606.78631, 1000]
    - [learner_rollouts, -1040.366402, 77061.58002, 1000]
    - [learner_rollouts, -1366.247866, 59612.11156, 1000]
    - [learner_rollouts, -309.3962653, 107215.1069, 1000]
    - [learner_rollouts, -283.892871, 87853.72242, 1000]
    - [learner_rollouts, -365.5720763, 103249.7765, 1000]
    - [learner_rollouts, -417.2466115, 107532.772, 1000]
    - [learner_rollouts, -382.22374, 108157.2691, 1000]
    - [learner_rollouts, -416.4785918, 107682.8454, 1000]
    - [learner_rollouts, -375.4767789, 100395.4991, 1000]
    - [learner_rollouts, -920.4060651, 78017.13922, 1000]
    - [learner_rollouts, -1270.778863, 5008.833424, 1000]
    - [learner_rollouts, -1334.267585, 42666.25331, 1000]
    - [learner_rollouts, -285.4715169, 106059.3798, 1000]
    - [learner_rollouts, -327.3183839, 90727.95178, 1000]
    - [learner_rollouts, -300.6544236, 106672.4975, 1000]
    - [learner_rollouts, -971.9444927, 77235.93044, 1000]
    - [learner_rollouts, -695.062756, 64812.81105, 1000]
    - [learner_rollouts, -363.1050057, 100646.4597, 1000]
    - [learner_rollouts, -362.9914922, 103747.0223, 1000]
    - [learner_rollouts, -1529.946965, 58822.85739, 1000]
    - [learner_rollouts, -318.1097892, 104780.3015, 1000]
    - [learner_rollouts, -298.9569242, 104937.4837, 1000]
    - [learner_rollouts, -421.861778, 102426.4153, 1000]
    - [learner_rollouts, -307.7657278, 104994.7608, 1000]
    - [learner_rollouts, -423.0587379, 105757.3933, 1000]
    - [learner_rollouts, -782.2603918, 83125.83504, 1000]
    - [learner_rollouts, -477.9036605, 104279.0089, 1000]
    - [learner_rollouts, -401.245677, 101172.4702, 1000]
    - [learner_rollouts, -332.531533, 106011.281, 1000]
    - [learner_rollouts, -367.7482423, 94969.16681, 1000]
    - [learner_rollouts, -291.2486352, 106715.9072, 1000]
    - [learner_rollouts, -346.5790355, 101347.6533, 1000]
    - [learner_rollouts, -251.8500476, 105190.275, 1000]
    - [learner_rollouts, -322.7955556, 108683.2672, 1000]
    - [learner_rollouts, -272.4752964, 81897.38376, 789]
    - [learner_rollouts, -518.0478436, 94142.41726, 1000]
    - [learner_rollouts, -292.3494436, 106896.6941, 1000]
    - [learner_rollouts, -371.0409617, 106930.2389, 1000]
    - [learner_rollouts, -799.0446332, 79380.22755, 1000]
    - [learner_rollouts, -455.3903688, 105350.9889, 1000]
    - [learner_rollouts, -323.0184764, 94520.60117, 1000]
    - [learner_rollouts, -353.9612997, 104372.6278, 1000]
    - [learner_rollouts, -379.004996, 100875.2053, 1000]
    - [learner_rollouts, -410.6217621, 105850.5501, 1000]
    - [learner_rollouts, -336.0038239, 84097.01893, 1000]
    - [learner_rollouts, -331.9351188, 102293.9016, 1000]
    - [learner_rollouts, -373.7718968, 103338.2326, 1000]
wasserstein:
  w1: 1.153112207
  w2: 1.170399688
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 56.0358742

# treward evaluate --reward runs/ant_standard_induction_trajectory_action_penalty_8_max_added_12_seed1/reward.yaml --policy runs/ant_standard_induction_trajectory_action_penalty_8_max_added_12_seed1/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -5.996*ankle_3_vel + 0.6059*ankle_4_vel - 220.7*ankle_3_vel^2 + 83.67*ankle_3_vel*ankle_4_vel - 104.7*ankle_3_vel^2*ankle_4_vel - 20.3*ankle_1 + 0.1032*torso_vz - 0.07071*torso_wx - 0.4934*ankle_1*torso_vz - 14.97*ankle_1*torso_wx + 76.91*torso_vz*torso_wx + 112.6*ankle_1*torso_vz*torso_wx + 30.89*torso_z + 0.09223*torso_z*torso_vz - 0.03318*torso_z*torso_wx + 165.6*torso_z*torso_vz*torso_wx - 1.308*hip_2 + 149.9*torso_vx - 9.68*hip_2*torso_vx - 12.75*torso_z*ankle_4_vel + 6.098*torso_qw*hip_4*ankle_4 - 11.91*torso_qw*hip_2*ankle_4 + 47.65*torso_qz*ankle_2_vel*ankle_3_vel + 169.8*torso_qz*ankle_2_vel^2 - 49.02*hip_2*ankle_4*ankle_2_vel + 24.67*hip_2*ankle_3*ankle_2_vel + 63.38*ankle_2_vel^3 - 14.41*ankle_1_vel*ankle_2_vel^2 + 65.23*torso_qx*hip_1_vel*hip_4_vel - 41.18*torso_qx*torso_wz*hip_1_vel - 65.18*hip_4*ankle_2_vel^2 - 245.8*ankle_4*ankle_2_vel^2
reward_parameters: 32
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
  policy_file: runs/ant_standard_induction_trajectory_action_penalty_8_max_added_12_seed1/policy.bin
  pooled:
    episodes: 30
    return_mean: 1390.886028
    return_std: 840.9823126
    mean_x_velocity: 1.283835462
    mean_length: 706.3333333
  std_of_seed_means: 91.18404777
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1450.638266
        return_std: 714.9409859
        mean_x_velocity: 1.464831928
        mean_length: 716.2
        returns: [1301.311946, 393.268831, 2301.59666, 2010.922962, 670.087828, 676.3984855, 2270.639327, 1536.944291, 984.8808046, 2360.331525]
        x_velocities: [1.658453583, 1.589598508, 1.654475115, 1.432992904, 0.08409891276, 1.633578526, 1.612367133, 1.700269762, 1.568777916, 1.713706922]
        lengths: [569, 193, 1000, 1000, 1000, 299, 1000, 655, 446, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1262.045024
        return_std: 1028.29275
        mean_x_velocity: 1.303080436
        mean_length: 547.1
        returns: [1837.610069, 2391.458314, 2215.485798, 1150.077971, 9.458601234, 16.25120168, 2344.08684, 2373.876422, 94.6662562, 187.478767]
        x_velocities: [1.735444018, 1.752614826, 1.564665378, 1.643901567, 0.1409135895, 0.3402136275, 1.702030274, 1.723304849, 0.8892025928, 1.538513636]
        lengths: [775, 1000, 1000, 504, 20, 20, 1000, 1000, 64, 88]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1459.974793
        return_std: 726.8311806
        mean_x_velocity: 1.083594022
        mean_length: 855.7
        returns: [2371.699886, 1125.611625, 2001.604231, 20.22133104, 1788.853584, 2026.375748, 1203.933557, 788.642996, 2331.410953, 941.3940178]
        x_velocities: [1.725065606, 0.3349275369, 1.730459956, 0.5744568512, 1.622037802, 1.606490308, 0.55489826, 0.2008273851, 1.669167824, 0.8176086937]
        lengths: [1000, 1000, 843, 20, 792, 902, 1000, 1000, 1000, 1000]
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
return_ratio: 0.3406840371
learned_return_gap: 42251.0797
correlation:
  pearson: 0.9855563867
  pearson_without_learner: 0.994460348
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 64968.93588, 1000]
    - [expert_policy_rollouts, 4618.571769, 66165.8443, 1000]
    - [expert_policy_rollouts, 4713.150117, 67500.7042, 1000]
    - [expert_policy_rollouts, 4584.819919, 64946.26649, 1000]
    - [expert_policy_rollouts, 3115.990905, 43133.13735, 1000]
    - [expert_policy_rollouts, 4323.493769, 62242.57903, 1000]
    - [expert_policy_rollouts, 1426.172141, 20288.4813, 344]
    - [expert_policy_rollouts, 4687.118011, 66315.42617, 1000]
    - [expert_policy_rollouts, 4526.001707, 64514.07776, 1000]
    - [expert_policy_rollouts, 4421.071121, 63766.34127, 1000]
    - [expert_policy_rollouts, 4721.75916, 67237.32283, 1000]
    - [expert_policy_rollouts, 4462.975749, 63822.35123, 1000]
    - [expert_policy_rollouts, 4487.33758, 64076.60963, 1000]
    - [expert_policy_rollouts, 4743.405292, 67419.01874, 1000]
    - [expert_policy_rollouts, 1663.398642, 23853.75622, 415]
    - [expert_policy_rollouts, 4503.060514, 64018.4142, 1000]
    - [expert_policy_rollouts, 4874.589955, 69596.78228, 1000]
    - [expert_policy_rollouts, 4596.771937, 65706.88289, 1000]
    - [expert_policy_rollouts, 4438.499485, 64525.27879, 1000]
    - [expert_policy_rollouts, 4386.935092, 62781.78514, 1000]
    - [expert_policy_rollouts, 4715.277705, 67307.19378, 1000]
    - [expert_policy_rollouts, 4710.338422, 67138.68166, 1000]
    - [expert_policy_rollouts, 4475.328624, 63906.96879, 1000]
    - [expert_policy_rollouts, 4564.392425, 65124.14664, 1000]
    - [expert_policy_rollouts, 4239.173107, 60223.40126, 1000]
    - [expert_policy_rollouts, 4559.725431, 65311.88017, 1000]
    - [expert_policy_rollouts, 4430.643557, 63705.6612, 1000]
    - [expert_policy_rollouts, 4546.42194, 64597.05554, 1000]
    - [expert_policy_rollouts, 4338.351627, 62350.31489, 1000]
    - [expert_policy_rollouts, 4547.180916, 65131.59597, 1000]
    - [expert_policy_rollouts, 4686.01603, 67008.12659, 1000]
    - [expert_policy_rollouts, 4269.014017, 60917.99093, 1000]
    - [expert_policy_rollouts, 4401.10552, 63397.00298, 1000]
    - [expert_policy_rollouts, 4451.760018, 63339.21982, 1000]
    - [expert_policy_rollouts, 4457.259455, 63321.97618, 1000]
    - [expert_policy_rollouts, 4158.123039, 60199.2248, 1000]
    - [expert_policy_rollouts, 4537.628368, 64810.75513, 1000]
    - [expert_policy_rollouts, 4385.821469, 62909.18354, 1000]
    - [expert_policy_rollouts, 4428.636578, 63630.11991, 1000]
    - [expert_policy_rollouts, 4426.368508, 63478.46091, 1000]
    - [expert_policy_rollouts, 4567.278251, 65511.13556, 1000]
    - [expert_policy_rollouts, 4564.998239, 65070.474, 1000]
    - [expert_policy_rollouts, 4654.572562, 66694.91004, 1000]
    - [expert_policy_rollouts, 1063.799356, 15141.62714, 252]
    - [expert_policy_rollouts, 2925.405078, 36589.83129, 1000]
    - [expert_policy_rollouts, 4642.035398, 65714.47153, 1000]
    - [expert_policy_rollouts, 4451.679536, 63623.94999, 1000]
    - [expert_policy_rollouts, 4328.118637, 62039.76275, 1000]
    - [expert_policy_rollouts, 4492.387946, 64117.50954, 1000]
    - [expert_policy_rollouts, 4689.797765, 66721.94564, 1000]
    - [non_expert_demos, 560.291428, -1844.002796, 1000]
    - [non_expert_demos, 851.0480317, -4313.517316, 1000]
    - [non_expert_demos, 295.8808268, -910.5915538, 1000]
    - [non_expert_demos, 841.5335258, -4359.091518, 1000]
    - [non_expert_demos, 851.8970256, -4199.960922, 1000]
    - [non_expert_demos, 852.7809493, -4266.691262, 1000]
    - [non_expert_demos, 451.744037, -1133.289277, 1000]
    - [non_expert_demos, 824.6002671, -3917.586515, 1000]
    - [non_expert_demos, 842.6573053, -4255.173038, 1000]
    - [non_expert_demos, 825.3701471, -4024.213171, 1000]
    - [non_expert_demos, 839.8825528, -3942.816248, 1000]
    - [non_expert_demos, 813.6113791, -4114.314757, 1000]
    - [non_expert_demos, 829.7060302, -4172.990829, 1000]
    - [non_expert_demos, 846.6551972, -4363.462901, 1000]
    - [non_expert_demos, 817.6618984, -4191.525256, 1000]
    - [non_expert_demos, 845.9031692, -3967.735932, 1000]
    - [non_expert_demos, 845.2692949, -4541.250315, 1000]
    - [non_expert_demos, 821.2874739, -4479.435439, 1000]
    - [non_expert_demos, 829.1927565, -4269.256005, 1000]
    - [non_expert_demos, 845.245289, -4252.97883, 1000]
    - [learner_rollouts, 67.8104822, 832.1006132, 42]
    - [learner_rollouts, 1568.368239, 19368.26269, 647]
    - [learner_rollouts, 2280.484146, 27570.66629, 1000]
    - [learner_rollouts, 2367.773787, 29059.125, 1000]
    - [learner_rollouts, 2340.209911, 28586.56169, 1000]
    - [learner_rollouts, 297.2016153, 5801.324054, 1000]
    - [learner_rollouts, 2237.648707, 27076.50159, 1000]
    - [learner_rollouts, 368.1693436, 4394.734315, 167]
    - [learner_rollouts, 35.47500231, 461.8359856, 24]
    - [learner_rollouts, 2357.917336, 29252.63102, 1000]
    - [learner_rollouts, 1566.476791, 19168.95884, 760]
    - [learner_rollouts, 2330.539655, 28586.06581, 1000]
    - [learner_rollouts, 2430.482232, 29455.20444, 1000]
    - [learner_rollouts, 29.16037609, 300.6656743, 20]
    - [learner_rollouts, 1478.468592, 18709.05698, 636]
    - [learner_rollouts, 2050.886505, 25027.55983, 894]
    - [learner_rollouts, 2310.429509, 28465.31674, 1000]
    - [learner_rollouts, 2316.015745, 28347.32518, 1000]
    - [learner_rollouts, 2114.793865, 25975.96975, 865]
    - [learner_rollouts, 2346.359948, 28349.63122, 967]
    - [learner_rollouts, 2307.6007, 27716.05132, 1000]
    - [learner_rollouts, 2296.531554, 27809.00982, 1000]
    - [learner_rollouts, 310.8746667, 3960.658553, 145]
    - [learner_rollouts, 1255.277313, 10258.58453, 1000]
    - [learner_rollouts, 2264.774773, 27347.58927, 1000]
    - [learner_rollouts, 2228.262543, 27454.51452, 1000]
    - [learner_rollouts, 2189.759173, 26512.18106, 1000]
    - [learner_rollouts, 264.0645141, 3306.068146, 127]
    - [learner_rollouts, 108.6851476, 1416.124639, 51]
    - [learner_rollouts, 936.3229939, 5368.144273, 1000]
    - [learner_rollouts, 1954.114332, 24670.21954, 1000]
    - [learner_rollouts, 2448.558965, 29512.50901, 1000]
    - [learner_rollouts, 2364.989306, 28705.60596, 1000]
    - [learner_rollouts, 2271.005927, 27986.99331, 1000]
    - [learner_rollouts, 2114.698873, 25622.29223, 1000]
    - [learner_rollouts, 2035.780381, 25263.15131, 890]
    - [learner_rollouts, 2026.180333, 24742.40706, 936]
    - [learner_rollouts, 612.0118429, 7397.398909, 271]
    - [learner_rollouts, 564.4169262, 7650.763082, 1000]
    - [learner_rollouts, 201.7644941, 2464.337574, 98]
    - [learner_rollouts, 2342.627737, 28675.73382, 1000]
    - [learner_rollouts, 619.8609857, 5184.591113, 1000]
    - [learner_rollouts, 2176.512033, 26435.97002, 1000]
    - [learner_rollouts, 727.9903986, 8049.656426, 483]
    - [learner_rollouts, 2024.397295, 24549.89271, 898]
    - [learner_rollouts, 2276.860844, 27414.84858, 1000]
    - [learner_rollouts, 2133.857733, 26124.88179, 1000]
    - [learner_rollouts, 2235.389046, 27245.35075, 1000]
    - [learner_rollouts, 2117.060646, 25426.52425, 1000]
    - [learner_rollouts, 17.33364405, 180.4669872, 17]
    - [learner_rollouts, 18.58488002, 136.5563259, 22]
    - [learner_rollouts, 1625.854088, 19758.36833, 688]
    - [learner_rollouts, 2219.350621, 26910.90477, 1000]
    - [learner_rollouts, 2146.966945, 25621.09205, 1000]
    - [learner_rollouts, 2339.697618, 28348.85139, 1000]
    - [learner_rollouts, 1326.387399, 16159.75412, 594]
    - [learner_rollouts, 2405.009002, 29531.6323, 1000]
    - [learner_rollouts, 2280.928547, 27673.44161, 1000]
    - [learner_rollouts, 2246.933825, 27789.89666, 954]
    - [learner_rollouts, 2402.442782, 29214.77653, 1000]
    - [learner_rollouts, 1762.516813, 22401.86956, 1000]
    - [learner_rollouts, 2254.246795, 27219.34403, 1000]
    - [learner_rollouts, 984.8492227, 8585.803348, 1000]
    - [learner_rollouts, 2392.747167, 29211.17677, 1000]
    - [learner_rollouts, 2259.355559, 28099.57032, 1000]
    - [learner_rollouts, 2210.489684, 27149.06343, 1000]
    - [learner_rollouts, 2275.219927, 27743.50143, 1000]
    - [learner_rollouts, 2298.037607, 27989.4259, 1000]
    - [learner_rollouts, 2308.894093, 27699.66093, 1000]
    - [learner_rollouts, 2068.720976, 25510.57795, 907]
    - [learner_rollouts, 1585.700132, 18091.13065, 1000]
    - [learner_rollouts, 2328.745491, 28533.60652, 1000]
    - [learner_rollouts, 180.0373391, 2219.551255, 78]
    - [learner_rollouts, 2309.223239, 28172.56165, 1000]
    - [learner_rollouts, 2297.024297, 28195.89437, 986]
    - [learner_rollouts, 2150.646341, 26080.64474, 937]
    - [learner_rollouts, 2382.412215, 28671.53275, 1000]
    - [learner_rollouts, 645.2612218, 10394.24186, 1000]
    - [learner_rollouts, 2374.140722, 28943.61394, 1000]
    - [learner_rollouts, 2289.787948, 27852.29736, 1000]
wasserstein:
  w1: 1.127209129
  w2: 1.184038031
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 21190
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 39.71463758

# treward evaluate --reward /work/main/runs/results_half_cheetah_standard/irl_random/reward.yaml --policy /work/main/runs/results_half_cheetah_standard/irl_random/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: 1.093*fthigh + 0.5821*bthigh*fshin + 25.46*rooty*bshin*rootz_vel - 26.25*rooty*rootx_vel*rootz_vel + 8.912*rooty*rootx_vel*bshin_vel - 2.961*bthigh*fshin*bshin_vel - 0.6533*bshin*fthigh_vel*ffoot_vel + 3.46*bfoot*fshin*rootz_vel - 0.1347*bfoot*fshin*bshin_vel + 6.775*fshin*rootx_vel*bshin_vel - 9.844*rootx_vel*bthigh_vel*bshin_vel + 8.115*bshin_vel*fthigh_vel^2
reward_parameters: 12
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
  policy_file: /work/main/runs/results_half_cheetah_standard/irl_random/policy.bin
  pooled:
    episodes: 30
    return_mean: -605.9888003
    return_std: 88.21868994
    mean_x_velocity: -0.2145119928
    mean_length: 1000
  std_of_seed_means: 30.72048883
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: -643.4471635
        return_std: 98.70516058
        mean_x_velocity: -0.2513710575
        mean_length: 1000
        returns: [-621.9045382, -772.2675278, -576.5184268, -585.7953623, -532.0052014, -723.3113014, -538.1231907, -760.5782817, -543.0984965, -780.8693081]
        x_velocities: [-0.2299053293, -0.379304248, -0.1857678044, -0.1945054832, -0.1385320326, -0.334496001, -0.1436306526, -0.3715855541, -0.148330865, -0.3876526053]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -568.1998201
        return_std: 56.53174227
        mean_x_velocity: -0.1775231203
        mean_length: 1000
        returns: [-534.7876058, -606.0322346, -649.9299537, -523.5587332, -603.8112498, -616.7337917, -504.372686, -573.9310577, -607.6512677, -461.1896213]
        x_velocities: [-0.1467555203, -0.2160810305, -0.2597834978, -0.1323862758, -0.213495847, -0.2244004069, -0.1141861356, -0.1798431044, -0.216266284, -0.07203310094]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: -606.3194174
        return_std: 87.05067407
        mean_x_velocity: -0.2146418007
        mean_length: 1000
        returns: [-516.4878575, -586.7011823, -529.317081, -611.2146956, -599.7431227, -504.2979529, -582.6470513, -684.5380506, -814.9103792, -633.3368005]
        x_velocities: [-0.1256567663, -0.1944435007, -0.1370334141, -0.2199815861, -0.2084685193, -0.1149463201, -0.1906258219, -0.2901430731, -0.4242649613, -0.2408540438]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/half_cheetah_expert.bin
  pooled:
    episodes: 30
    return_mean: 5638.136675
    return_std: 62.09803982
    mean_x_velocity: 6.056317088
    mean_length: 1000
  std_of_seed_means: 29.96361454
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 5651.374388
        return_std: 56.24494592
        mean_x_velocity: 6.069762902
        mean_length: 1000
        returns: [5676.593811, 5643.318807, 5496.999396, 5622.574324, 5657.449815, 5700.364115, 5682.694881, 5687.123737, 5655.784072, 5690.840922]
        x_velocities: [6.095223524, 6.061172098, 5.914002176, 6.039285093, 6.080414131, 6.116858028, 6.101440383, 6.105378677, 6.074576736, 6.109278173]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 5596.656673
        return_std: 41.47044008
        mean_x_velocity: 6.014246604
        mean_length: 1000
        returns: [5576.627735, 5612.168546, 5536.456805, 5562.307594, 5640.456278, 5586.047166, 5612.113418, 5664.252791, 5539.253869, 5636.882523]
        x_velocities: [5.990944153, 6.029763131, 5.954547227, 5.978321094, 6.062438574, 6.004288572, 6.028139615, 6.082491136, 5.959299591, 6.052232947]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 5666.378965
        return_std: 63.18032699
        mean_x_velocity: 6.084941756
        mean_length: 1000
        returns: [5664.658684, 5593.942654, 5787.609218, 5549.674952, 5664.470317, 5666.862458, 5693.29053, 5699.941627, 5718.788679, 5624.550528]
        x_velocities: [6.085056786, 6.012900454, 6.206409823, 5.967540482, 6.08554525, 6.083151343, 6.110857548, 6.119938661, 6.13742603, 6.040591188]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 100
  return_mean: 5260.170677
  return_std: 68.52549585
expert_reference: expert_demos
expert_return: 5260.170677
return_ratio: -0.1152032581
correlation:
  pearson: 0.9757609606
  pearson_without_learner: 0.9973551193
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 778.8060717, 1000]
    - [expert_policy_rollouts, 5516.444315, 785.8040263, 1000]
    - [expert_policy_rollouts, 5705.221824, 774.4374483, 1000]
    - [expert_policy_rollouts, 5535.580375, 771.8695624, 1000]
    - [expert_policy_rollouts, 5693.466849, 777.1634841, 1000]
    - [expert_policy_rollouts, 5525.734575, 787.5529916, 1000]
    - [expert_policy_rollouts, 5495.14379, 755.9259207, 1000]
    - [expert_policy_rollouts, 5663.237617, 786.4645387, 1000]
    - [expert_policy_rollouts, 5574.007402, 771.9558663, 1000]
    - [expert_policy_rollouts, 5575.568602, 771.7669065, 1000]
    - [expert_policy_rollouts, 5382.354018, 765.2816907, 1000]
    - [expert_policy_rollouts, 5637.947771, 768.5112079, 1000]
    - [expert_policy_rollouts, 5633.585168, 779.6561764, 1000]
    - [expert_policy_rollouts, 5714.946025, 783.0901197, 1000]
    - [expert_policy_rollouts, 5591.384995, 786.7746337, 1000]
    - [expert_policy_rollouts, 5620.163879, 779.2065251, 1000]
    - [expert_policy_rollouts, 5685.453349, 777.4806026, 1000]
    - [expert_policy_rollouts, 5700.89128, 783.0814315, 1000]
    - [expert_policy_rollouts, 5620.805973, 783.1131823, 1000]
    - [expert_policy_rollouts, 5675.758826, 772.683469, 1000]
    - [expert_policy_rollouts, 5658.891706, 795.6695512, 1000]
    - [expert_policy_rollouts, 5682.468694, 782.8026777, 1000]
    - [expert_policy_rollouts, 5630.423941, 777.6656951, 1000]
    - [expert_policy_rollouts, 5615.643035, 776.062201, 1000]
    - [expert_policy_rollouts, 5527.276105, 759.8754045, 1000]
    - [expert_policy_rollouts, 5542.543462, 771.8645486, 1000]
    - [expert_policy_rollouts, 5606.505707, 773.5202281, 1000]
    - [expert_policy_rollouts, 5593.955701, 775.4297026, 1000]
    - [expert_policy_rollouts, 5660.693622, 789.6204291, 1000]
    - [expert_policy_rollouts, 5607.383154, 773.2700638, 1000]
    - [expert_policy_rollouts, 5701.912259, 791.3802197, 1000]
    - [expert_policy_rollouts, 5587.315214, 774.7392881, 1000]
    - [expert_policy_rollouts, 5580.017276, 779.0341228, 1000]
    - [expert_policy_rollouts, 5577.410829, 769.5148269, 1000]
    - [expert_policy_rollouts, 5658.118261, 771.6626149, 1000]
    - [expert_policy_rollouts, 5626.344991, 777.8327493, 1000]
    - [expert_policy_rollouts, 5572.835391, 765.9445933, 1000]
    - [expert_policy_rollouts, 5649.156632, 774.5193588, 1000]
    - [expert_policy_rollouts, 5675.92379, 775.2080352, 1000]
    - [expert_policy_rollouts, 5651.796395, 787.057759, 1000]
    - [expert_policy_rollouts, 5651.299773, 778.2766131, 1000]
    - [expert_policy_rollouts, 5563.935557, 786.2425736, 1000]
    - [expert_policy_rollouts, 5715.930951, 772.2644631, 1000]
    - [expert_policy_rollouts, 5585.651744, 778.6705634, 1000]
    - [expert_policy_rollouts, 5588.122432, 770.3088227, 1000]
    - [expert_policy_rollouts, 5644.324053, 791.1785964, 1000]
    - [expert_policy_rollouts, 5592.972003, 776.8475551, 1000]
    - [expert_policy_rollouts, 5644.175305, 792.37545, 1000]
    - [expert_policy_rollouts, 5653.833459, 780.7139528, 1000]
    - [expert_policy_rollouts, 5665.017827, 772.9992898, 1000]
    - [non_expert_policy_rollouts, 2253.048671, 348.4423161, 1000]
    - [non_expert_policy_rollouts, 2483.141071, 337.1010559, 1000]
    - [non_expert_policy_rollouts, 2309.817851, 300.8840258, 1000]
    - [non_expert_policy_rollouts, 2513.220534, 377.8665608, 1000]
    - [non_expert_policy_rollouts, 2465.522603, 325.4073522, 1000]
    - [non_expert_policy_rollouts, 2499.323622, 356.4936012, 1000]
    - [non_expert_policy_rollouts, 2344.729081, 364.9105577, 1000]
    - [non_expert_policy_rollouts, 2428.871368, 348.6305531, 1000]
    - [non_expert_policy_rollouts, 2145.040223, 308.5782042, 1000]
    - [non_expert_policy_rollouts, 2074.018536, 283.3322409, 1000]
    - [non_expert_policy_rollouts, 2282.095231, 323.5732853, 1000]
    - [non_expert_policy_rollouts, 2145.208294, 299.5327983, 1000]
    - [non_expert_policy_rollouts, 2158.284768, 311.4891608, 1000]
    - [non_expert_policy_rollouts, 2288.684121, 329.2483594, 1000]
    - [non_expert_policy_rollouts, 2196.601662, 274.1628168, 1000]
    - [non_expert_policy_rollouts, 2318.664154, 329.4562702, 1000]
    - [non_expert_policy_rollouts, 2517.207544, 356.2524255, 1000]
    - [non_expert_policy_rollouts, 2461.692137, 333.2104492, 1000]
    - [non_expert_policy_rollouts, 2386.111393, 324.3529028, 1000]
    - [non_expert_policy_rollouts, 2273.439479, 323.9168926, 1000]
    - [non_expert_policy_rollouts, 2242.363703, 322.4171867, 1000]
    - [non_expert_policy_rollouts, 2142.991051, 268.0747119, 1000]
    - [non_expert_policy_rollouts, 2438.816749, 397.3913359, 1000]
    - [non_expert_policy_rollouts, 2454.872169, 326.8366342, 1000]
    - [non_expert_policy_rollouts, 2418.473596, 340.0802884, 1000]
    - [non_expert_policy_rollouts, 2325.415514, 360.1597685, 1000]
    - [non_expert_policy_rollouts, 2312.599291, 314.3499292, 1000]
    - [non_expert_policy_rollouts, 2246.085948, 326.8824894, 1000]
    - [non_expert_policy_rollouts, 2529.234624, 410.9888958, 1000]
    - [non_expert_policy_rollouts, 2019.626094, 252.0820401, 1000]
    - [non_expert_policy_rollouts, 2448.147397, 358.8227645, 1000]
    - [non_expert_policy_rollouts, 2373.906265, 346.3706085, 1000]
    - [non_expert_policy_rollouts, 2512.893303, 362.8637654, 1000]
    - [non_expert_policy_rollouts, 2567.304522, 374.8203914, 1000]
    - [non_expert_policy_rollouts, 2393.302011, 321.3320384, 1000]
    - [non_expert_policy_rollouts, 2209.172466, 320.5076686, 1000]
    - [non_expert_policy_rollouts, 2268.69878, 304.0031543, 1000]
    - [non_expert_policy_rollouts, 2368.124592, 346.9124082, 1000]
    - [non_expert_policy_rollouts, 2257.219707, 313.2881346, 1000]
    - [non_expert_policy_rollouts, 2162.927422, 289.0522267, 1000]
    - [non_expert_policy_rollouts, 2493.436446, 374.9556839, 1000]
    - [non_expert_policy_rollouts, 2439.904089, 311.3994531, 1000]
    - [non_expert_policy_rollouts, 2346.71562, 344.0503583, 1000]
    - [non_expert_policy_rollouts, 2524.365043, 376.4297427, 1000]
    - [non_expert_policy_rollouts, 2300.059187, 347.5913396, 1000]
    - [non_expert_policy_rollouts, 2361.521203, 331.3959034, 1000]
    - [non_expert_policy_rollouts, 2215.7994, 282.2031543, 1000]
    - [non_expert_policy_rollouts, 2430.059884, 345.036375, 1000]
    - [non_expert_policy_rollouts, 2502.801995, 385.1005866, 1000]
    - [non_expert_policy_rollouts, 2230.398827, 303.5885057, 1000]
    - [learner_rollouts, -544.1448651, -500.8843578, 1000]
    - [learner_rollouts, -651.3085949, -568.3178561, 1000]
    - [learner_rollouts, -607.5881656, -574.9192073, 1000]
    - [learner_rollouts, -677.011328, -330.0887388, 1000]
    - [learner_rollouts, -493.6630037, -405.5181766, 1000]
    - [learner_rollouts, -555.7839501, -568.6657066, 1000]
    - [learner_rollouts, -577.0664656, -437.8134455, 1000]
    - [learner_rollouts, -591.3506533, -518.4666535, 1000]
    - [learner_rollouts, -584.9078543, -373.0960524, 1000]
    - [learner_rollouts, -645.5806919, -563.2384308, 1000]
    - [learner_rollouts, -564.0284611, -495.910334, 1000]
    - [learner_rollouts, -614.4371065, -428.559275, 1000]
    - [learner_rollouts, -616.7583695, -536.7017509, 1000]
    - [learner_rollouts, -641.7018187, -514.965414, 1000]
    - [learner_rollouts, -651.2286794, -540.690758, 1000]
    - [learner_rollouts, -487.5389564, -502.7027146, 1000]
    - [learner_rollouts, -645.5898716, -530.3263341, 1000]
    - [learner_rollouts, -690.5604606, -468.9622635, 1000]
    - [learner_rollouts, -544.3923678, -431.4512875, 1000]
    - [learner_rollouts, -621.1222421, -385.2899482, 1000]
    - [learner_rollouts, -573.9020036, -438.1236632, 1000]
    - [learner_rollouts, -588.072012, -473.1453413, 1000]
    - [learner_rollouts, -607.4227427, -442.2503957, 1000]
    - [learner_rollouts, -749.2395287, -370.9614049, 1000]
    - [learner_rollouts, -695.9967034, -477.4399736, 1000]
    - [learner_rollouts, -601.1211891, -502.2211449, 1000]
    - [learner_rollouts, -530.4804683, -455.3433821, 1000]
    - [learner_rollouts, -784.2449601, -96.87205352, 1000]
    - [learner_rollouts, -831.7482502, -213.9423928, 1000]
    - [learner_rollouts, -600.3826004, -576.0150299, 1000]
    - [learner_rollouts, -677.2323414, -328.3625107, 1000]
    - [learner_rollouts, -596.4751429, -489.5638726, 1000]
    - [learner_rollouts, -600.8899028, -451.7859538, 1000]
    - [learner_rollouts, -610.0045491, -582.5330121, 1000]
    - [learner_rollouts, -536.5303806, -501.2214868, 1000]
    - [learner_rollouts, -668.7946987, -463.8804522, 1000]
    - [learner_rollouts, -702.4853018, -293.3590146, 1000]
    - [learner_rollouts, -672.3039638, -377.5952507, 1000]
    - [learner_rollouts, -655.3703876, -467.3065278, 1000]
    - [learner_rollouts, -555.2508321, -474.3163693, 1000]
    - [learner_rollouts, -622.17855, -489.199575, 1000]
    - [learner_rollouts, -663.7688336, -504.338738, 1000]
    - [learner_rollouts, -605.9093442, -444.89334, 1000]
    - [learner_rollouts, -546.9020548, -489.7886307, 1000]
    - [learner_rollouts, -560.5606438, -454.4462293, 1000]
    - [learner_rollouts, -587.6619072, -440.4201687, 1000]
    - [learner_rollouts, -642.8011366, -401.6615192, 1000]
    - [learner_rollouts, -652.0968226, -336.1212445, 1000]
    - [learner_rollouts, -573.6103655, -484.621417, 1000]
    - [learner_rollouts, -495.8530202, -520.2606593, 1000]
wasserstein:
  w1: 2.051552309
  w2: 2.064461248
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 10.30128674

# treward evaluate --reward runs/ant_te16_s0/reward.yaml --policy runs/ant_te16_s0/policy.bin --bag ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
reward_expression: -3.931*ankle_3_vel + 0.4941*ankle_4_vel - 232.1*ankle_3_vel^2 + 78.74*ankle_3_vel*ankle_4_vel - 9.722*ankle_3_vel^2*ankle_4_vel - 13.46*ankle_1 + 0.1085*torso_vz + 0.273*torso_wx + 7.059*ankle_1*torso_vz + 3.979*ankle_1*torso_wx + 130.9*torso_vz*torso_wx + 361.5*ankle_1*torso_vz*torso_wx + 87.82*torso_z + 0.1425*torso_z*torso_vz + 1.76*torso_z*torso_wx + 357.2*torso_z*torso_vz*torso_wx + 0.6226*hip_2 + 161.6*torso_vx - 8.719*hip_2*torso_vx - 13.16*torso_z*ankle_4_vel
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
  policy_file: runs/ant_te16_s0/policy.bin
  pooled:
    episodes: 30
    return_mean: -1180.082872
    return_std: 390.3592562
    mean_x_velocity: 0.2291899939
    mean_length: 900.1666667
  std_of_seed_means: 103.59114
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: -1325.223929
        return_std: 262.0100598
        mean_x_velocity: 0.1770583667
        mean_length: 1000
        returns: [-1212.533565, -1390.721365, -754.1490961, -1831.250066, -1427.158741, -1229.733144, -1487.119145, -1458.805095, -1284.0621, -1176.706975]
        x_velocities: [0.5073615681, 0.1913951277, 0.1160102975, 0.04682884857, 0.01910675567, 0.08202244071, 0.1748163535, 0.0420485015, 0.4797073671, 0.1112864068]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -1124.753041
        return_std: 418.7134002
        mean_x_velocity: 0.2601464379
        mean_length: 871.5
        returns: [-1363.135918, -1318.410144, -233.7178285, -1097.05209, -1122.49527, -1276.102617, -1025.714145, -1912.376829, -1222.67014, -675.8554267]
        x_velocities: [0.02362911632, 0.1482397988, 0.4290793641, 0.2923921671, 0.4432293688, 0.2720894301, 0.4972581265, 0.09684019444, 0.0711560995, 0.3275507134]
        lengths: [1000, 1000, 157, 1000, 1000, 1000, 1000, 1000, 1000, 558]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: -1090.271647
        return_std: 425.414493
        mean_x_velocity: 0.2503651772
        mean_length: 829
        returns: [-1082.123489, -1130.57065, -1327.057829, -333.3564299, -1515.82302, -1255.671417, -1549.257069, -1250.417899, -1215.847076, -242.5915884]
        x_velocities: [0.471732014, 0.1044268592, 0.02968667605, 0.5344065479, 0.2356552749, 0.4562889306, 0.1377348249, 0.2929709129, 0.1192519242, 0.1214978077]
        lengths: [949, 1000, 1000, 276, 1000, 1000, 1000, 904, 1000, 161]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/ant_expert.bin
  pooled:
    episodes: 30
    return_mean: 3917.287149
    return_std: 1308.527169
    mean_x_velocity: 4.355190023
    mean_length: 900.6
  std_of_seed_means: 341.5534028
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3454.405322
        return_std: 1590.059424
        mean_x_velocity: 4.145288285
        mean_length: 844.3
        returns: [1290.036614, 4499.125944, 4573.688897, 4616.167964, 4398.650099, 4514.403568, 4342.467761, 767.0768909, 4495.368904, 1047.066581]
        x_velocities: [0.8051739005, 4.590640529, 4.720586069, 4.712740242, 4.529473474, 4.62307662, 4.453785264, 3.707499711, 4.618765415, 4.691141624]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 214, 1000, 229]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 4029.173049
        return_std: 1325.535181
        mean_x_velocity: 4.342969744
        mean_length: 904.6
        returns: [4416.690493, 4597.881494, 4684.493091, 4553.54149, 4460.385432, 3841.689211, 4445.116659, 4674.019203, 110.7516435, 4507.161773]
        x_velocities: [4.510911049, 4.714410483, 4.775936391, 4.624576217, 4.551267932, 3.843404991, 4.552738538, 4.786998099, 2.470781789, 4.598671948]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 46, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 4268.283076
        return_std: 708.11114
        mean_x_velocity: 4.577312041
        mean_length: 952.9
        returns: [4350.369507, 4593.006686, 4582.960101, 2201.214532, 4328.385974, 4315.787617, 4629.209341, 4275.569246, 4614.271416, 4792.056343]
        x_velocities: [4.450414161, 4.689505164, 4.724387448, 4.291836848, 4.439533174, 4.411121195, 4.732244428, 4.416820214, 4.726161299, 4.891096483]
        lengths: [1000, 1000, 1000, 529, 1000, 1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 150
  return_mean: 4082.627527
  return_std: 942.6007656
expert_reference: expert_demos
expert_return: 4082.627527
return_ratio: -0.2890498495
correlation:
  pearson: 0.8691600821
  pearson_without_learner: 0.9958983966
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4315.911937, 89084.40467, 1000]
    - [expert_policy_rollouts, 4563.197443, 94724.14089, 1000]
    - [expert_policy_rollouts, 4516.161573, 93373.49135, 1000]
    - [expert_policy_rollouts, 4520.276853, 92672.33214, 1000]
    - [expert_policy_rollouts, 4370.431411, 90982.42065, 1000]
    - [expert_policy_rollouts, 4508.177402, 94113.40961, 1000]
    - [expert_policy_rollouts, 4302.219049, 90317.07597, 1000]
    - [expert_policy_rollouts, 4429.066467, 93568.51706, 1000]
    - [expert_policy_rollouts, 4241.386668, 90679.88001, 1000]
    - [expert_policy_rollouts, 1339.202778, 28404.50036, 319]
    - [expert_policy_rollouts, 4311.148402, 89916.78731, 1000]
    - [expert_policy_rollouts, 3368.184566, 69269.26949, 747]
    - [expert_policy_rollouts, 4094.234938, 88362.79921, 1000]
    - [expert_policy_rollouts, 3540.47487, 73145.42399, 775]
    - [expert_policy_rollouts, 4512.503732, 93624.74373, 1000]
    - [expert_policy_rollouts, 4614.189391, 95017.47902, 1000]
    - [expert_policy_rollouts, 4417.324154, 93325.93865, 1000]
    - [expert_policy_rollouts, 4564.037196, 94144.10549, 1000]
    - [expert_policy_rollouts, 4504.886234, 95088.95889, 1000]
    - [expert_policy_rollouts, 1934.389669, 41536.33865, 465]
    - [expert_policy_rollouts, 447.5616652, 10313.4467, 130]
    - [expert_policy_rollouts, 4201.047003, 90181.31411, 1000]
    - [expert_policy_rollouts, 4396.625769, 93187.42397, 1000]
    - [expert_policy_rollouts, 570.496517, 12271.66063, 136]
    - [expert_policy_rollouts, 4373.645484, 91046.9577, 1000]
    - [expert_policy_rollouts, 4469.325899, 94079.86188, 1000]
    - [expert_policy_rollouts, 3086.47385, 64875.71132, 715]
    - [expert_policy_rollouts, 4653.07835, 95306.70053, 1000]
    - [expert_policy_rollouts, 4574.91696, 95445.22979, 1000]
    - [expert_policy_rollouts, 4405.796619, 91810.67651, 1000]
    - [expert_policy_rollouts, 4669.394636, 96031.15929, 1000]
    - [expert_policy_rollouts, 4113.047238, 88274.60677, 1000]
    - [expert_policy_rollouts, 4407.030215, 92406.56868, 1000]
    - [expert_policy_rollouts, 4541.982672, 93563.64771, 1000]
    - [expert_policy_rollouts, 4785.060271, 98314.45763, 1000]
    - [expert_policy_rollouts, 4540.063093, 94854.14274, 1000]
    - [expert_policy_rollouts, 4532.811046, 93779.83754, 1000]
    - [expert_policy_rollouts, 4414.427876, 92432.62499, 1000]
    - [expert_policy_rollouts, 4501.468974, 94439.85065, 1000]
    - [expert_policy_rollouts, 4643.214232, 94825.4883, 1000]
    - [expert_policy_rollouts, 4638.316551, 95034.22062, 1000]
    - [expert_policy_rollouts, 4677.38975, 95626.42535, 1000]
    - [expert_policy_rollouts, 4484.199547, 92859.38554, 1000]
    - [expert_policy_rollouts, 4524.08172, 94845.38113, 1000]
    - [expert_policy_rollouts, 4380.939875, 92390.13988, 1000]
    - [expert_policy_rollouts, 4338.52342, 90572.14165, 1000]
    - [expert_policy_rollouts, 4343.510008, 91184.34792, 1000]
    - [expert_policy_rollouts, 4259.270295, 90314.59937, 1000]
    - [expert_policy_rollouts, 4585.108332, 94433.09958, 1000]
    - [expert_policy_rollouts, 4529.999263, 93745.7432, 1000]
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
    - [learner_rollouts, -850.8806826, 23951.22658, 541]
    - [learner_rollouts, -426.0157436, 15096.87176, 371]
    - [learner_rollouts, -1269.915138, 45894.3054, 1000]
    - [learner_rollouts, -1215.760348, 40293.90622, 1000]
    - [learner_rollouts, -187.1254475, 7024.697955, 170]
    - [learner_rollouts, -1814.906323, 35720.70656, 1000]
    - [learner_rollouts, -342.9659919, 13354.76433, 274]
    - [learner_rollouts, -1139.51777, 35829.90904, 1000]
    - [learner_rollouts, -1082.583608, 46909.83617, 1000]
    - [learner_rollouts, -1190.118163, 36122.41469, 1000]
    - [learner_rollouts, -2033.733494, 24710.01179, 1000]
    - [learner_rollouts, -1738.975945, 20306.3991, 1000]
    - [learner_rollouts, -1316.950357, 44020.84388, 1000]
    - [learner_rollouts, -1272.202685, 33124.04629, 1000]
    - [learner_rollouts, -1302.597013, 35690.62587, 1000]
    - [learner_rollouts, -622.2870754, 19456.84395, 432]
    - [learner_rollouts, -133.3195102, 4319.433024, 93]
    - [learner_rollouts, -1357.259172, 34690.12279, 1000]
    - [learner_rollouts, -1016.013584, 31720.50224, 748]
    - [learner_rollouts, -1449.792654, 43000.30175, 1000]
    - [learner_rollouts, -156.2487104, 6350.587599, 130]
    - [learner_rollouts, -1205.341931, 41911.75091, 1000]
    - [learner_rollouts, -1886.925995, 14528.14624, 1000]
    - [learner_rollouts, -2232.097268, 17361.9661, 1000]
    - [learner_rollouts, -1280.837271, 39985.13067, 1000]
    - [learner_rollouts, -1163.00067, 34235.63887, 1000]
    - [learner_rollouts, -1226.158271, 39629.47285, 1000]
    - [learner_rollouts, -1297.898833, 37922.6167, 1000]
    - [learner_rollouts, -1150.891492, 45095.99572, 1000]
    - [learner_rollouts, -1604.103143, 27037.2778, 1000]
    - [learner_rollouts, -337.1946773, 7815.582516, 198]
    - [learner_rollouts, -56.34868947, 2207.801051, 51]
    - [learner_rollouts, -894.4278425, 24004.4633, 548]
    - [learner_rollouts, -126.0149781, 5751.893836, 114]
    - [learner_rollouts, -1216.683002, 32306.91897, 1000]
    - [learner_rollouts, -1772.434754, 19395.9495, 1000]
    - [learner_rollouts, -549.4414612, 21612.42428, 450]
    - [learner_rollouts, -162.3178902, 3894.503234, 99]
    - [learner_rollouts, -1594.963257, 29652.44454, 1000]
    - [learner_rollouts, -1329.177227, 41053.47821, 1000]
    - [learner_rollouts, -464.690312, 13737.8685, 331]
    - [learner_rollouts, -1167.154037, 45837.11439, 1000]
    - [learner_rollouts, -2072.604625, 16885.31582, 1000]
    - [learner_rollouts, -1148.910944, 43260.6175, 1000]
    - [learner_rollouts, -117.6283541, 3878.634676, 81]
    - [learner_rollouts, -1018.874167, 41332.6143, 1000]
    - [learner_rollouts, -382.9643702, 8611.847675, 217]
    - [learner_rollouts, -1313.502057, 46216.98599, 1000]
    - [learner_rollouts, -1225.038942, 38129.7195, 1000]
    - [learner_rollouts, -1078.051048, 31105.39155, 1000]
    - [learner_rollouts, -1280.202228, 40960.87327, 1000]
    - [learner_rollouts, -1101.738622, 43909.79336, 1000]
    - [learner_rollouts, -1198.152786, 38849.43276, 1000]
    - [learner_rollouts, -1298.130709, 35387.8545, 1000]
    - [learner_rollouts, -1566.805561, 36655.16476, 1000]
    - [learner_rollouts, -249.8013669, 8723.156899, 176]
    - [learner_rollouts, -795.5654818, 26781.01298, 591]
    - [learner_rollouts, -1353.981704, 38826.31258, 1000]
    - [learner_rollouts, -1861.068009, 26065.86964, 1000]
    - [learner_rollouts, -563.9779669, 19558.8597, 480]
    - [learner_rollouts, -631.5960924, 17549.6483, 438]
    - [learner_rollouts, -1218.923015, 32573.08947, 1000]
    - [learner_rollouts, -1375.59513, 39223.98303, 1000]
    - [learner_rollouts, -1330.68904, 35175.36079, 1000]
    - [learner_rollouts, -1956.553652, 34247.5391, 1000]
    - [learner_rollouts, -1242.319328, 34854.64973, 1000]
    - [learner_rollouts, -499.801849, 24160.57791, 515]
    - [learner_rollouts, -217.7308172, 9061.61472, 178]
    - [learner_rollouts, -1310.662521, 35166.8965, 867]
    - [learner_rollouts, -1724.815139, 15843.19489, 1000]
    - [learner_rollouts, -1195.829531, 40591.47082, 1000]
    - [learner_rollouts, -213.8759153, 5585.023801, 134]
    - [learner_rollouts, -1286.160333, 35166.28771, 1000]
    - [learner_rollouts, -292.8161519, 7690.988456, 182]
    - [learner_rollouts, -596.4389443, 23482.9288, 488]
    - [learner_rollouts, -1535.248088, 35794.75802, 1000]
    - [learner_rollouts, -336.4678082, 12937.77891, 261]
    - [learner_rollouts, -308.0378409, 8211.971035, 188]
    - [learner_rollouts, -1269.458318, 33455.23524, 1000]
    - [learner_rollouts, -1002.206748, 27148.43477, 648]
wasserstein:
  w1: 1.422507714
  w2: 1.438892319
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 27005
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 73.78608725

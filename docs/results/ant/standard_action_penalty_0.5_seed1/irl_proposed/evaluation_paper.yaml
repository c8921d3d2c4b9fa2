# treward evaluate --reward runs/ant_ap05_s1/reward.yaml --policy runs/ant_ap05_s1/policy.bin --bag ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
reward_expression: -5.196*ankle_3_vel + 0.6128*ankle_4_vel - 282.7*ankle_3_vel^2 + 84.04*ankle_3_vel*ankle_4_vel - 51.97*ankle_3_vel^2*ankle_4_vel - 21.53*ankle_1 + 0.08267*torso_vz - 0.1204*torso_wx + 9.602*ankle_1*torso_vz + 8.395*ankle_1*torso_wx + 145.3*torso_vz*torso_wx + 421.4*ankle_1*torso_vz*torso_wx + 116.3*torso_z + 0.007112*torso_z*torso_vz + 0.06468*torso_z*torso_wx + 409.7*torso_z*torso_vz*torso_wx + 1.913*hip_2 + 162.1*torso_vx - 8.114*hip_2*torso_vx - 12*torso_z*ankle_4_vel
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
  policy_file: runs/ant_ap05_s1/policy.bin
  pooled:
    episodes: 5
    return_mean: -273.060611
    return_std: 113.1028399
    mean_x_velocity: 0.1000885086
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: -273.060611
        return_std: 113.1028399
        mean_x_velocity: 0.1000885086
        mean_length: 1000
        returns: [-276.8882693, -289.2741601, -106.5846521, -458.6343812, -233.9215924]
        x_velocities: [0.09341310148, 0.1635873881, 0.1323976568, 0.05063594344, 0.06040845333]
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
return_ratio: -0.06688354723
correlation:
  pearson: 0.944551886
  pearson_without_learner: 0.9952770739
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 105291.2159, 1000]
    - [expert_policy_rollouts, 4069.085201, 97749.47486, 1000]
    - [expert_policy_rollouts, 4466.268593, 100641.6457, 1000]
    - [expert_policy_rollouts, 4616.9704, 106241.4745, 1000]
    - [expert_policy_rollouts, 4462.268195, 101253.8304, 1000]
    - [expert_policy_rollouts, 4257.440553, 99903.80923, 1000]
    - [expert_policy_rollouts, 4619.037987, 105086.3325, 1000]
    - [expert_policy_rollouts, 4612.49619, 104934.3731, 1000]
    - [expert_policy_rollouts, 4530.145487, 103689.6531, 1000]
    - [expert_policy_rollouts, 4289.379547, 99903.81435, 1000]
    - [expert_policy_rollouts, 4484.455314, 102227.6797, 1000]
    - [expert_policy_rollouts, 4718.360772, 105667.5261, 1000]
    - [expert_policy_rollouts, 1652.869029, 41841.68432, 1000]
    - [expert_policy_rollouts, 4364.07619, 101992.1604, 1000]
    - [expert_policy_rollouts, 4312.233515, 101567.3173, 1000]
    - [expert_policy_rollouts, 4344.440161, 100933.8621, 1000]
    - [expert_policy_rollouts, 4411.372583, 102209.5032, 1000]
    - [expert_policy_rollouts, 4643.455105, 104712.9778, 1000]
    - [expert_policy_rollouts, 4459.851667, 102640.4004, 1000]
    - [expert_policy_rollouts, 4601.949527, 102499.656, 1000]
    - [expert_policy_rollouts, 4441.343103, 99711.60927, 1000]
    - [expert_policy_rollouts, 1277.101644, 31163.79552, 1000]
    - [expert_policy_rollouts, 4156.022265, 98514.31238, 1000]
    - [expert_policy_rollouts, 3389.34695, 77009.85517, 1000]
    - [expert_policy_rollouts, 4432.937146, 101977.5224, 1000]
    - [expert_policy_rollouts, 4652.391334, 103960.893, 1000]
    - [expert_policy_rollouts, 1010.821529, 26427.92252, 1000]
    - [expert_policy_rollouts, 4433.250959, 101250.0976, 1000]
    - [expert_policy_rollouts, 4094.084297, 97017.88677, 1000]
    - [expert_policy_rollouts, 444.3483421, 29625.45646, 1000]
    - [expert_policy_rollouts, 4540.199873, 103907.8329, 1000]
    - [expert_policy_rollouts, 4416.78171, 100454.5219, 1000]
    - [expert_policy_rollouts, 4461.865316, 102660.8013, 1000]
    - [expert_policy_rollouts, 4540.590248, 103467.6678, 1000]
    - [expert_policy_rollouts, 4449.174856, 102764.0995, 1000]
    - [expert_policy_rollouts, 4448.870466, 102534.8363, 1000]
    - [expert_policy_rollouts, 4274.71491, 99638.72744, 1000]
    - [expert_policy_rollouts, 4430.16955, 102453.9584, 1000]
    - [expert_policy_rollouts, 4200.811188, 98012.3488, 1000]
    - [expert_policy_rollouts, 4451.323994, 102973.1477, 1000]
    - [expert_policy_rollouts, 4276.818287, 100728.4856, 1000]
    - [expert_policy_rollouts, 4401.359936, 100879.9283, 1000]
    - [expert_policy_rollouts, 4199.009764, 98119.18629, 1000]
    - [expert_policy_rollouts, 4623.23815, 104064.0854, 1000]
    - [expert_policy_rollouts, 4536.825867, 103469.0532, 1000]
    - [expert_policy_rollouts, 4462.352222, 101812.3983, 1000]
    - [expert_policy_rollouts, 4524.842645, 101585.3666, 1000]
    - [expert_policy_rollouts, 4264.799302, 98825.04667, 1000]
    - [expert_policy_rollouts, 2949.879662, 67494.96154, 1000]
    - [expert_policy_rollouts, 4414.216822, 102360.1131, 1000]
    - [non_expert_demos, 560.291428, 34781.93422, 1000]
    - [non_expert_demos, 851.0480317, 34834.40301, 1000]
    - [non_expert_demos, 295.8808268, 35022.65701, 1000]
    - [non_expert_demos, 841.5335258, 34815.64983, 1000]
    - [non_expert_demos, 851.8970256, 34952.4668, 1000]
    - [non_expert_demos, 852.7809493, 34956.26582, 1000]
    - [non_expert_demos, 451.744037, 35231.95709, 1000]
    - [non_expert_demos, 824.6002671, 35146.95345, 1000]
    - [non_expert_demos, 842.6573053, 35058.40615, 1000]
    - [non_expert_demos, 825.3701471, 34832.15719, 1000]
    - [non_expert_demos, 839.8825528, 35028.41107, 1000]
    - [non_expert_demos, 813.6113791, 34751.883, 1000]
    - [non_expert_demos, 829.7060302, 34817.47292, 1000]
    - [non_expert_demos, 846.6551972, 34857.1467, 1000]
    - [non_expert_demos, 817.6618984, 35016.4357, 1000]
    - [non_expert_demos, 845.9031692, 35063.42391, 1000]
    - [non_expert_demos, 845.2692949, 34745.35382, 1000]
    - [non_expert_demos, 821.2874739, 34775.93561, 1000]
    - [non_expert_demos, 829.1927565, 34681.15648, 1000]
    - [non_expert_demos, 845.245289, 34837.43292, 1000]
    - [learner_rollouts, -391.7400258, 44434.19962, 1000]
    - [learner_rollouts, -395.2322835, 45264.83896, 1000]
    - [learner_rollouts, -447.8288417, 44415.40198, 1000]
    - [learner_rollouts, -118.448666, 44016.22562, 1000]
    - [learner_rollouts, -371.4943071, 46207.42431, 1000]
    - [learner_rollouts, -402.4380002, 44637.34751, 1000]
    - [learner_rollouts, -590.6273267, 44386.52819, 1000]
    - [learner_rollouts, -461.6050379, 45418.08833, 1000]
    - [learner_rollouts, -398.2629318, 44833.50975, 1000]
    - [learner_rollouts, -286.5929877, 44140.59532, 1000]
    - [learner_rollouts, -253.3786096, 43833.88313, 1000]
    - [learner_rollouts, -280.3806229, 42889.06564, 1000]
    - [learner_rollouts, -152.2517221, 45544.66234, 1000]
    - [learner_rollouts, -470.0565224, 44710.58128, 1000]
    - [learner_rollouts, -1057.00589, 27916.09908, 1000]
    - [learner_rollouts, -314.9203745, 43788.77025, 1000]
    - [learner_rollouts, -583.3008265, 43841.92159, 1000]
    - [learner_rollouts, -570.2686383, 43538.89023, 1000]
    - [learner_rollouts, -161.8875015, 43826.95573, 1000]
    - [learner_rollouts, -358.4472628, 45850.54732, 1000]
    - [learner_rollouts, -343.6826192, 43821.94504, 1000]
    - [learner_rollouts, -186.435504, 44253.91076, 1000]
    - [learner_rollouts, -218.3292429, 43715.73598, 1000]
    - [learner_rollouts, -746.5023949, 35607.24545, 1000]
    - [learner_rollouts, -381.2675532, 44819.93261, 1000]
    - [learner_rollouts, -263.2517507, 42974.72263, 1000]
    - [learner_rollouts, -353.8054351, 45448.16595, 1000]
    - [learner_rollouts, -324.4185675, 43989.80765, 1000]
    - [learner_rollouts, -294.7321323, 44967.8748, 1000]
    - [learner_rollouts, -328.6069007, 44231.15373, 1000]
    - [learner_rollouts, -434.2636746, 45669.65146, 1000]
    - [learner_rollouts, -149.6914761, 43853.04755, 1000]
    - [learner_rollouts, -386.0569709, 44067.16196, 1000]
    - [learner_rollouts, -295.7943929, 44690.37955, 1000]
    - [learner_rollouts, -531.8311836, 44433.22692, 1000]
    - [learner_rollouts, -370.1694111, 46222.42223, 1000]
    - [learner_rollouts, -304.770152, 46159.5411, 1000]
    - [learner_rollouts, -388.1719388, 44326.85402, 1000]
    - [learner_rollouts, -176.4931611, 46564.23315, 1000]
    - [learner_rollouts, -258.8415215, 43076.21701, 1000]
    - [learner_rollouts, -386.0213235, 45312.19347, 1000]
    - [learner_rollouts, -196.7641413, 44517.7937, 1000]
    - [learner_rollouts, -241.1124035, 43364.63398, 1000]
    - [learner_rollouts, -486.1791902, 44145.49641, 1000]
    - [learner_rollouts, -419.6811976, 46045.70627, 1000]
    - [learner_rollouts, -331.3228862, 45200.30369, 1000]
    - [learner_rollouts, -292.5869535, 46771.56424, 1000]
    - [learner_rollouts, -242.3242931, 43401.76508, 1000]
    - [learner_rollouts, -323.4536292, 44140.17233, 1000]
    - [learner_rollouts, -288.2601302, 44254.58449, 1000]
    - [learner_rollouts, -267.2449356, 46117.28966, 1000]
    - [learner_rollouts, -216.5301376, 43979.53898, 1000]
    - [learner_rollouts, -344.4214742, 46400.90556, 1000]
    - [learner_rollouts, -251.5615015, 44931.10818, 1000]
    - [learner_rollouts, -440.0618413, 44532.17034, 1000]
    - [learner_rollouts, -249.7860723, 44375.40522, 1000]
    - [learner_rollouts, -138.4319604, 43737.2276, 1000]
    - [learner_rollouts, -341.5090231, 46517.48478, 1000]
    - [learner_rollouts, -542.0345261, 43293.94466, 1000]
    - [learner_rollouts, -219.7136436, 43497.97279, 1000]
    - [learner_rollouts, -1367.118611, 19210.53402, 1000]
    - [learner_rollouts, -466.5735151, 44905.209, 1000]
    - [learner_rollouts, -140.3423316, 43098.03279, 1000]
    - [learner_rollouts, -418.6019117, 41094.22513, 1000]
    - [learner_rollouts, -497.155745, 45019.22668, 1000]
    - [learner_rollouts, -195.3557696, 44517.64447, 1000]
    - [learner_rollouts, -438.8286047, 43469.83792, 1000]
    - [learner_rollouts, -439.2667434, 43782.78553, 1000]
    - [learner_rollouts, -312.2678406, 44186.61769, 1000]
    - [learner_rollouts, -525.9087465, 44955.29015, 1000]
    - [learner_rollouts, -175.8704044, 45578.23158, 1000]
    - [learner_rollouts, -152.0273628, 43402.82129, 1000]
    - [learner_rollouts, -574.7756805, 44170.40944, 1000]
    - [learner_rollouts, -207.942884, 43878.41663, 1000]
    - [learner_rollouts, -557.9727249, 44021.4565, 1000]
    - [learner_rollouts, -563.4193773, 44023.43566, 1000]
    - [learner_rollouts, -569.8069326, 44036.92802, 1000]
    - [learner_rollouts, -373.2693626, 44426.52618, 1000]
    - [learner_rollouts, -149.6491828, 43850.69804, 1000]
    - [learner_rollouts, -442.9861336, 44552.63285, 1000]
wasserstein:
  w1: 1.259065508
  w2: 1.268236468
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 59.25932243

# treward evaluate --reward runs/ant_ap05_s0/reward.yaml --policy runs/ant_ap05_s0/policy.bin --bag ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
reward_expression: -3.856*ankle_3_vel + 0.5151*ankle_4_vel - 234.5*ankle_3_vel^2 + 86.71*ankle_3_vel*ankle_4_vel - 25.22*ankle_3_vel^2*ankle_4_vel - 17.46*ankle_1 + 0.0836*torso_vz + 0.8658*torso_wx + 10.38*ankle_1*torso_vz + 10.59*ankle_1*torso_wx + 139.7*torso_vz*torso_wx + 400.7*ankle_1*torso_vz*torso_wx + 92.12*torso_z + 0.0459*torso_z*torso_vz + 3.109*torso_z*torso_wx + 391*torso_z*torso_vz*torso_wx + 2.055*hip_2 + 162*torso_vx - 8.466*hip_2*torso_vx - 12.42*torso_z*ankle_4_vel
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
  policy_file: runs/ant_ap05_s0/policy.bin
  pooled:
    episodes: 5
    return_mean: -573.6580315
    return_std: 18.8956959
    mean_x_velocity: 0.08336450509
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: -573.6580315
        return_std: 18.8956959
        mean_x_velocity: 0.08336450509
        mean_length: 1000
        returns: [-556.1710854, -582.5768491, -601.247674, -549.0178222, -579.2767268]
        x_velocities: [0.07751730701, 0.06858814741, 0.08597228517, 0.08447360135, 0.1002711845]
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
return_ratio: -0.1405119688
correlation:
  pearson: 0.9487049608
  pearson_without_learner: 0.9964706382
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 97115.39939, 1000]
    - [expert_policy_rollouts, 4069.085201, 89427.34197, 1000]
    - [expert_policy_rollouts, 4466.268593, 92723.62836, 1000]
    - [expert_policy_rollouts, 4616.9704, 97933.75767, 1000]
    - [expert_policy_rollouts, 4462.268195, 93153.71681, 1000]
    - [expert_policy_rollouts, 4257.440553, 91718.86412, 1000]
    - [expert_policy_rollouts, 4619.037987, 96920.58424, 1000]
    - [expert_policy_rollouts, 4612.49619, 96757.80297, 1000]
    - [expert_policy_rollouts, 4530.145487, 95551.33692, 1000]
    - [expert_policy_rollouts, 4289.379547, 91812.57749, 1000]
    - [expert_policy_rollouts, 4484.455314, 94172.01537, 1000]
    - [expert_policy_rollouts, 4718.360772, 97530.85185, 1000]
    - [expert_policy_rollouts, 1652.869029, 36887.08521, 1000]
    - [expert_policy_rollouts, 4364.07619, 93749.29541, 1000]
    - [expert_policy_rollouts, 4312.233515, 93367.77112, 1000]
    - [expert_policy_rollouts, 4344.440161, 92636.33856, 1000]
    - [expert_policy_rollouts, 4411.372583, 94082.85774, 1000]
    - [expert_policy_rollouts, 4643.455105, 96610.30732, 1000]
    - [expert_policy_rollouts, 4459.851667, 94409.96373, 1000]
    - [expert_policy_rollouts, 4601.949527, 94461.26205, 1000]
    - [expert_policy_rollouts, 4441.343103, 91802.67455, 1000]
    - [expert_policy_rollouts, 1277.101644, 26967.51307, 1000]
    - [expert_policy_rollouts, 4156.022265, 90404.81405, 1000]
    - [expert_policy_rollouts, 3389.34695, 70525.06728, 1000]
    - [expert_policy_rollouts, 4432.937146, 93888.26996, 1000]
    - [expert_policy_rollouts, 4652.391334, 95956.51124, 1000]
    - [expert_policy_rollouts, 1010.821529, 22594.78836, 1000]
    - [expert_policy_rollouts, 4433.250959, 93152.86004, 1000]
    - [expert_policy_rollouts, 4094.084297, 88818.36311, 1000]
    - [expert_policy_rollouts, 444.3483421, 26198.5607, 1000]
    - [expert_policy_rollouts, 4540.199873, 95688.80833, 1000]
    - [expert_policy_rollouts, 4416.78171, 92346.38091, 1000]
    - [expert_policy_rollouts, 4461.865316, 94501.46542, 1000]
    - [expert_policy_rollouts, 4540.590248, 95306.88372, 1000]
    - [expert_policy_rollouts, 4449.174856, 94643.12924, 1000]
    - [expert_policy_rollouts, 4448.870466, 94313.71657, 1000]
    - [expert_policy_rollouts, 4274.71491, 91505.27843, 1000]
    - [expert_policy_rollouts, 4430.16955, 94183.89133, 1000]
    - [expert_policy_rollouts, 4200.811188, 89905.6886, 1000]
    - [expert_policy_rollouts, 4451.323994, 94676.47692, 1000]
    - [expert_policy_rollouts, 4276.818287, 92523.04835, 1000]
    - [expert_policy_rollouts, 4401.359936, 92810.44617, 1000]
    - [expert_policy_rollouts, 4199.009764, 90207.09362, 1000]
    - [expert_policy_rollouts, 4623.23815, 96008.77136, 1000]
    - [expert_policy_rollouts, 4536.825867, 95353.30583, 1000]
    - [expert_policy_rollouts, 4462.352222, 93735.20114, 1000]
    - [expert_policy_rollouts, 4524.842645, 93544.24157, 1000]
    - [expert_policy_rollouts, 4264.799302, 90721.77605, 1000]
    - [expert_policy_rollouts, 2949.879662, 61429.5346, 1000]
    - [expert_policy_rollouts, 4414.216822, 94164.49172, 1000]
    - [non_expert_demos, 560.291428, 27545.22924, 1000]
    - [non_expert_demos, 851.0480317, 27630.7174, 1000]
    - [non_expert_demos, 295.8808268, 27742.36899, 1000]
    - [non_expert_demos, 841.5335258, 27591.13111, 1000]
    - [non_expert_demos, 851.8970256, 27717.1747, 1000]
    - [non_expert_demos, 852.7809493, 27731.9846, 1000]
    - [non_expert_demos, 451.744037, 27963.61785, 1000]
    - [non_expert_demos, 824.6002671, 27869.6133, 1000]
    - [non_expert_demos, 842.6573053, 27817.11986, 1000]
    - [non_expert_demos, 825.3701471, 27609.74083, 1000]
    - [non_expert_demos, 839.8825528, 27788.8437, 1000]
    - [non_expert_demos, 813.6113791, 27540.28479, 1000]
    - [non_expert_demos, 829.7060302, 27588.23325, 1000]
    - [non_expert_demos, 846.6551972, 27629.04357, 1000]
    - [non_expert_demos, 817.6618984, 27719.23511, 1000]
    - [non_expert_demos, 845.9031692, 27821.07697, 1000]
    - [non_expert_demos, 845.2692949, 27537.68672, 1000]
    - [non_expert_demos, 821.2874739, 27551.97462, 1000]
    - [non_expert_demos, 829.1927565, 27456.90253, 1000]
    - [non_expert_demos, 845.245289, 27612.22841, 1000]
    - [learner_rollouts, -550.1696341, 34912.11726, 1000]
    - [learner_rollouts, -516.6658053, 35581.04729, 1000]
    - [learner_rollouts, -558.4508984, 35693.74268, 1000]
    - [learner_rollouts, -528.5277731, 34847.58165, 1000]
    - [learner_rollouts, -582.6246382, 34759.26713, 1000]
    - [learner_rollouts, -599.8003265, 33638.19987, 1000]
    - [learner_rollouts, -1393.898325, 11542.73137, 1000]
    - [learner_rollouts, -575.6097769, 34756.8718, 1000]
    - [learner_rollouts, -545.8792243, 35270.6036, 1000]
    - [learner_rollouts, -610.1686029, 34708.26044, 1000]
    - [learner_rollouts, -585.2455114, 34681.6276, 1000]
    - [learner_rollouts, -596.4682739, 34650.41596, 1000]
    - [learner_rollouts, -555.2638796, 35330.77339, 1000]
    - [learner_rollouts, -564.9451269, 34563.54066, 1000]
    - [learner_rollouts, -581.092331, 34563.44355, 1000]
    - [learner_rollouts, -585.1883372, 34554.859, 1000]
    - [learner_rollouts, -589.8369102, 33918.92329, 1000]
    - [learner_rollouts, -581.0503486, 34930.59196, 1000]
    - [learner_rollouts, -572.367865, 35396.86814, 1000]
    - [learner_rollouts, -613.3892308, 33989.79258, 1000]
    - [learner_rollouts, -595.5398477, 34878.76329, 1000]
    - [learner_rollouts, -583.9665447, 34850.76342, 1000]
    - [learner_rollouts, -584.4669068, 34577.92464, 1000]
    - [learner_rollouts, -590.1486158, 34856.18642, 1000]
    - [learner_rollouts, -550.343369, 35365.86909, 1000]
    - [learner_rollouts, -554.023689, 35615.92193, 1000]
    - [learner_rollouts, -618.6088247, 33829.47186, 1000]
    - [learner_rollouts, -599.0298231, 34629.50613, 1000]
    - [learner_rollouts, -540.1008548, 35629.52163, 1000]
    - [learner_rollouts, -516.1101855, 36237.57114, 1000]
    - [learner_rollouts, -555.3796672, 35171.15093, 1000]
    - [learner_rollouts, -556.0086535, 35079.92336, 1000]
    - [learner_rollouts, -553.1480628, 35410.3727, 1000]
    - [learner_rollouts, -583.530545, 35185.52516, 1000]
    - [learner_rollouts, -604.3357621, 34463.25763, 1000]
    - [learner_rollouts, -588.0181689, 34465.0661, 1000]
    - [learner_rollouts, -563.8520978, 35090.33604, 1000]
    - [learner_rollouts, -623.9350845, 32970.04472, 1000]
    - [learner_rollouts, -596.5283467, 34338.11477, 1000]
    - [learner_rollouts, -572.4413562, 35188.15983, 1000]
    - [learner_rollouts, -592.7829924, 34605.95541, 1000]
    - [learner_rollouts, -576.3782637, 35046.99156, 1000]
    - [learner_rollouts, -591.3180068, 34370.17871, 1000]
    - [learner_rollouts, -570.5901864, 34596.91361, 1000]
    - [learner_rollouts, -581.9337127, 35114.0896, 1000]
    - [learner_rollouts, -518.9852111, 35829.17178, 1000]
    - [learner_rollouts, -583.6486904, 34328.59716, 1000]
    - [learner_rollouts, -536.6612812, 35461.85228, 1000]
    - [learner_rollouts, -619.2921861, 34443.11628, 1000]
    - [learner_rollouts, -608.5751253, 34448.58026, 1000]
    - [learner_rollouts, -592.1244449, 35015.20182, 1000]
    - [learner_rollouts, -575.1631882, 35076.99445, 1000]
    - [learner_rollouts, 85.90631621, 33722.79247, 1000]
    - [learner_rollouts, -564.4209038, 34820.3813, 1000]
    - [learner_rollouts, -560.948802, 34777.68922, 1000]
    - [learner_rollouts, -590.6492497, 34737.99843, 1000]
    - [learner_rollouts, -536.2379476, 35175.32967, 1000]
    - [learner_rollouts, -596.0264502, 34289.95767, 1000]
    - [learner_rollouts, -617.7401394, 34432.19042, 1000]
    - [learner_rollouts, -559.1701819, 34989.15185, 1000]
    - [learner_rollouts, -556.3566475, 35346.02379, 1000]
    - [learner_rollouts, -602.516904, 34341.85977, 1000]
    - [learner_rollouts, -586.7668624, 34705.8905, 1000]
    - [learner_rollouts, -600.3840083, 34227.36609, 1000]
    - [learner_rollouts, -556.7586784, 35172.9203, 1000]
    - [learner_rollouts, -614.6703874, 34593.57274, 1000]
    - [learner_rollouts, -601.0073322, 34348.77196, 1000]
    - [learner_rollouts, -558.2043807, 35495.1909, 1000]
    - [learner_rollouts, -576.6163693, 35127.49422, 1000]
    - [learner_rollouts, -575.8452282, 34637.59929, 1000]
    - [learner_rollouts, -564.449604, 35226.94022, 1000]
    - [learner_rollouts, -571.1437154, 34847.54354, 1000]
    - [learner_rollouts, -594.1408208, 34386.37827, 1000]
    - [learner_rollouts, -579.9366157, 34820.12144, 1000]
    - [learner_rollouts, -566.8279088, 34967.37876, 1000]
    - [learner_rollouts, -582.8943692, 34834.05435, 1000]
    - [learner_rollouts, -592.3374415, 34678.61074, 1000]
    - [learner_rollouts, -577.879514, 34757.90095, 1000]
    - [learner_rollouts, -555.9453766, 35433.79401, 1000]
    - [learner_rollouts, -571.1005268, 34716.25747, 1000]
wasserstein:
  w1: 1.339992298
  w2: 1.354625104
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 233.9921452

# treward evaluate --reward runs/ant_standard_induction_trajectory_action_penalty_0.5_seed2/reward.yaml --policy runs/ant_standard_induction_trajectory_action_penalty_0.5_seed2/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -4.18*ankle_3_vel + 0.4456*ankle_4_vel - 302.6*ankle_3_vel^2 + 45.7*ankle_3_vel*ankle_4_vel - 13.37*ankle_3_vel^2*ankle_4_vel - 16.75*ankle_1 + 0.1119*torso_vz + 0.4787*torso_wx + 7.344*ankle_1*torso_vz + 6.818*ankle_1*torso_wx + 134.4*torso_vz*torso_wx + 381.6*ankle_1*torso_vz*torso_wx + 191.1*torso_z + 0.0812*torso_z*torso_vz + 2.289*torso_z*torso_wx + 376.3*torso_z*torso_vz*torso_wx + 0.2322*hip_2 + 161.8*torso_vx - 8.332*hip_2*torso_vx - 12.5*torso_z*ankle_4_vel - 2.582*torso_qz^2*hip_2 - 317.1*ankle_4*ankle_2_vel^2 - 43.37*torso_qz*ankle_2*ankle_4 + 12.15*torso_qz*ankle_3*ankle_4 - 2.11*ankle_1^2*hip_4 + 1.982*ankle_1^2*hip_2 - 8.55*torso_qz*hip_4*ankle_4 + 127.4*ankle_3*ankle_4^2
reward_parameters: 28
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
  policy_file: runs/ant_standard_induction_trajectory_action_penalty_0.5_seed2/policy.bin
  pooled:
    episodes: 5
    return_mean: -502.8097546
    return_std: 46.81672168
    mean_x_velocity: 0.4778355932
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: -502.8097546
        return_std: 46.81672168
        mean_x_velocity: 0.4778355932
        mean_length: 1000
        returns: [-535.3828415, -547.6513412, -420.0290164, -482.9073345, -528.0782393]
        x_velocities: [0.4896908946, 0.4984446811, 0.412662622, 0.5017780433, 0.4866017251]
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
return_ratio: -0.1231583707
learned_return_gap: 42733.42902
correlation:
  pearson: 0.7997455249
  pearson_without_learner: 0.9901705788
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 131189.3285, 1000]
    - [expert_policy_rollouts, 4069.085201, 124041.3955, 1000]
    - [expert_policy_rollouts, 4466.268593, 126061.4148, 1000]
    - [expert_policy_rollouts, 4616.9704, 132345.011, 1000]
    - [expert_policy_rollouts, 4462.268195, 127141.8937, 1000]
    - [expert_policy_rollouts, 4257.440553, 125553.6785, 1000]
    - [expert_policy_rollouts, 4619.037987, 130753.3552, 1000]
    - [expert_policy_rollouts, 4612.49619, 130827.5776, 1000]
    - [expert_policy_rollouts, 4530.145487, 129400.4333, 1000]
    - [expert_policy_rollouts, 4289.379547, 125749.3066, 1000]
    - [expert_policy_rollouts, 4484.455314, 127927.142, 1000]
    - [expert_policy_rollouts, 4718.360772, 131547.5822, 1000]
    - [expert_policy_rollouts, 1652.869029, 55599.27415, 1000]
    - [expert_policy_rollouts, 4364.07619, 127634.4527, 1000]
    - [expert_policy_rollouts, 4312.233515, 127441.7835, 1000]
    - [expert_policy_rollouts, 4344.440161, 127390.7349, 1000]
    - [expert_policy_rollouts, 4411.372583, 127927.2826, 1000]
    - [expert_policy_rollouts, 4643.455105, 130654.5503, 1000]
    - [expert_policy_rollouts, 4459.851667, 128764.2517, 1000]
    - [expert_policy_rollouts, 4601.949527, 128244.8455, 1000]
    - [expert_policy_rollouts, 4441.343103, 125166.8411, 1000]
    - [expert_policy_rollouts, 1277.101644, 42696.09761, 1000]
    - [expert_policy_rollouts, 4156.022265, 124351.4582, 1000]
    - [expert_policy_rollouts, 3389.34695, 97784.29782, 1000]
    - [expert_policy_rollouts, 4432.937146, 127623.3626, 1000]
    - [expert_policy_rollouts, 4652.391334, 129573.6779, 1000]
    - [expert_policy_rollouts, 1010.821529, 36817.15931, 1000]
    - [expert_policy_rollouts, 4433.250959, 127199.5502, 1000]
    - [expert_policy_rollouts, 4094.084297, 123078.4809, 1000]
    - [expert_policy_rollouts, 444.3483421, 26900.40972, 1000]
    - [expert_policy_rollouts, 4540.199873, 129772.0305, 1000]
    - [expert_policy_rollouts, 4416.78171, 126376.0352, 1000]
    - [expert_policy_rollouts, 4461.865316, 128667.3951, 1000]
    - [expert_policy_rollouts, 4540.590248, 129433.4553, 1000]
    - [expert_policy_rollouts, 4449.174856, 128411.7754, 1000]
    - [expert_policy_rollouts, 4448.870466, 128365.6274, 1000]
    - [expert_policy_rollouts, 4274.71491, 125634.4238, 1000]
    - [expert_policy_rollouts, 4430.16955, 128582.4303, 1000]
    - [expert_policy_rollouts, 4200.811188, 123786.139, 1000]
    - [expert_policy_rollouts, 4451.323994, 129117.7265, 1000]
    - [expert_policy_rollouts, 4276.818287, 126839.627, 1000]
    - [expert_policy_rollouts, 4401.359936, 126600.2522, 1000]
    - [expert_policy_rollouts, 4199.009764, 123272.2522, 1000]
    - [expert_policy_rollouts, 4623.23815, 129685.3518, 1000]
    - [expert_policy_rollouts, 4536.825867, 129143.975, 1000]
    - [expert_policy_rollouts, 4462.352222, 127616.927, 1000]
    - [expert_policy_rollouts, 4524.842645, 127403.713, 1000]
    - [expert_policy_rollouts, 4264.799302, 124812.586, 1000]
    - [expert_policy_rollouts, 2949.879662, 86293.81749, 1000]
    - [expert_policy_rollouts, 4414.216822, 128012.2639, 1000]
    - [non_expert_demos, 560.291428, 39179.56146, 1000]
    - [non_expert_demos, 851.0480317, 39674.59994, 1000]
    - [non_expert_demos, 295.8808268, 58708.31682, 1000]
    - [non_expert_demos, 841.5335258, 39455.03516, 1000]
    - [non_expert_demos, 851.8970256, 38884.68921, 1000]
    - [non_expert_demos, 852.7809493, 39607.1589, 1000]
    - [non_expert_demos, 451.744037, 61306.40703, 1000]
    - [non_expert_demos, 824.6002671, 39215.91629, 1000]
    - [non_expert_demos, 842.6573053, 39953.40526, 1000]
    - [non_expert_demos, 825.3701471, 38079.36563, 1000]
    - [non_expert_demos, 839.8825528, 38559.78493, 1000]
    - [non_expert_demos, 813.6113791, 37979.09681, 1000]
    - [non_expert_demos, 829.7060302, 38418.10566, 1000]
    - [non_expert_demos, 846.6551972, 39560.81605, 1000]
    - [non_expert_demos, 817.6618984, 39737.30312, 1000]
    - [non_expert_demos, 845.9031692, 38839.76772, 1000]
    - [non_expert_demos, 845.2692949, 39148.19942, 1000]
    - [non_expert_demos, 821.2874739, 40657.56284, 1000]
    - [non_expert_demos, 829.1927565, 38730.51746, 1000]
    - [non_expert_demos, 845.245289, 39472.21478, 1000]
    - [learner_rollouts, -592.7063278, 74632.98224, 1000]
    - [learner_rollouts, -518.7728914, 76290.92991, 1000]
    - [learner_rollouts, -580.404991, 74442.1699, 1000]
    - [learner_rollouts, -537.2830433, 76942.98674, 1000]
    - [learner_rollouts, -564.1993038, 76373.32686, 1000]
    - [learner_rollouts, -556.139932, 74721.56355, 1000]
    - [learner_rollouts, -305.9967629, 73808.31604, 1000]
    - [learner_rollouts, -573.9301429, 74756.58173, 1000]
    - [learner_rollouts, -506.0254428, 77506.92353, 1000]
    - [learner_rollouts, -615.9860778, 74614.93952, 1000]
    - [learner_rollouts, -507.5092187, 75334.4516, 1000]
    - [learner_rollouts, -481.3588152, 72989.23162, 1000]
    - [learner_rollouts, -606.571917, 74308.25634, 1000]
    - [learner_rollouts, -473.6632756, 76517.20415, 1000]
    - [learner_rollouts, -568.6556249, 74819.05466, 1000]
    - [learner_rollouts, -493.4062225, 75138.68904, 1000]
    - [learner_rollouts, -518.9104811, 75174.23248, 1000]
    - [learner_rollouts, -649.6371978, 74426.95732, 1000]
    - [learner_rollouts, -472.9013651, 76924.67219, 1000]
    - [learner_rollouts, -504.5710896, 76444.34512, 1000]
    - [learner_rollouts, -454.3203084, 73044.26071, 1000]
    - [learner_rollouts, -580.4045522, 75529.01559, 1000]
    - [learner_rollouts, -1387.702608, 69950.79938, 1000]
    - [learner_rollouts, -520.2187594, 76951.64571, 1000]
    - [learner_rollouts, -575.4989866, 75905.92821, 1000]
    - [learner_rollouts, -542.9134296, 64743.65655, 1000]
    - [learner_rollouts, -636.4524492, 74776.74982, 1000]
    - [learner_rollouts, -559.6728406, 75478.25954, 1000]
    - [learner_rollouts, -556.6608045, 76106.17898, 1000]
    - [learner_rollouts, -527.9645875, 74154.9777, 1000]
    - [learner_rollouts, -479.8752039, 75222.50474, 1000]
    - [learner_rollouts, -491.4180561, 75165.84188, 1000]
    - [learner_rollouts, -797.251941, 27888.07733, 1000]
    - [learner_rollouts, -601.6715477, 75428.21954, 1000]
    - [learner_rollouts, -609.0957013, 74933.22758, 1000]
    - [learner_rollouts, -479.8972001, 74009.85996, 1000]
    - [learner_rollouts, -537.3942219, 76629.64838, 1000]
    - [learner_rollouts, -452.2177659, 75721.3818, 1000]
    - [learner_rollouts, -582.2200815, 75175.42264, 1000]
    - [learner_rollouts, -502.9110529, 76279.66373, 1000]
    - [learner_rollouts, -568.8853953, 72228.14722, 1000]
    - [learner_rollouts, -544.6372594, 76206.13973, 1000]
    - [learner_rollouts, -484.1446092, 75404.71557, 1000]
    - [learner_rollouts, -539.2840839, 75921.3875, 1000]
    - [learner_rollouts, -501.0681807, 76486.94164, 1000]
    - [learner_rollouts, -564.4072066, 73239.37489, 1000]
    - [learner_rollouts, -474.374286, 76132.17818, 1000]
    - [learner_rollouts, -502.9263022, 75532.7442, 1000]
    - [learner_rollouts, -388.1485238, 76209.67149, 1000]
    - [learner_rollouts, -553.4137258, 75988.6159, 1000]
    - [learner_rollouts, -620.8877512, 74401.21882, 1000]
    - [learner_rollouts, -514.4970853, 75231.7853, 1000]
    - [learner_rollouts, -1002.160191, 71782.92601, 1000]
    - [learner_rollouts, -530.5866036, 33978.78771, 1000]
    - [learner_rollouts, -417.4440609, 73951.53165, 1000]
    - [learner_rollouts, -472.1184538, 76214.11101, 1000]
    - [learner_rollouts, -497.413469, 73170.91195, 1000]
    - [learner_rollouts, -373.5758795, 72749.55336, 1000]
    - [learner_rollouts, -503.9361091, 75264.63182, 1000]
    - [learner_rollouts, -565.5681035, 76418.47099, 1000]
    - [learner_rollouts, -596.7120392, 73828.3703, 1000]
    - [learner_rollouts, -553.2398543, 71798.64113, 1000]
    - [learner_rollouts, -587.2187478, 74931.20945, 1000]
    - [learner_rollouts, -624.2205145, 73348.49485, 1000]
    - [learner_rollouts, -626.3426503, 74352.9984, 1000]
    - [learner_rollouts, -646.4065262, 74421.5014, 1000]
    - [learner_rollouts, -465.1446221, 32713.01868, 1000]
    - [learner_rollouts, -500.5382002, 77449.33011, 1000]
    - [learner_rollouts, -500.5350458, 76847.19977, 1000]
    - [learner_rollouts, -517.4828895, 76598.51272, 1000]
    - [learner_rollouts, -481.889992, 75537.80466, 1000]
    - [learner_rollouts, -453.7921966, 71739.75227, 1000]
    - [learner_rollouts, -519.3789448, 76933.62905, 1000]
    - [learner_rollouts, -593.3108557, 75432.40485, 1000]
    - [learner_rollouts, -390.0465232, 74937.61536, 1000]
    - [learner_rollouts, -562.1236389, 75588.35526, 1000]
    - [learner_rollouts, -411.4026654, 74258.89918, 1000]
    - [learner_rollouts, -550.3087139, 75833.12803, 1000]
    - [learner_rollouts, -530.3399349, 75380.92991, 1000]
    - [learner_rollouts, -477.3456215, 76431.00198, 1000]
wasserstein:
  w1: 1.638376238
  w2: 1.669335786
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 30.78456849

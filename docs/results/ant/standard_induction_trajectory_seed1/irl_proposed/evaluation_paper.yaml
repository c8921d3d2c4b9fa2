# treward evaluate --reward runs/ant_induction_trajectory_seed1/reward.yaml --policy runs/ant_induction_trajectory_seed1/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -4.541*ankle_3_vel + 0.7008*ankle_4_vel - 295.3*ankle_3_vel^2 + 92.06*ankle_3_vel*ankle_4_vel - 17.34*ankle_3_vel^2*ankle_4_vel - 16.16*ankle_1 + 0.006252*torso_vz + 0.252*torso_wx + 7.142*ankle_1*torso_vz + 4.509*ankle_1*torso_wx + 139.4*torso_vz*torso_wx + 395.1*ankle_1*torso_vz*torso_wx + 121.6*torso_z - 0.2274*torso_z*torso_vz + 0.998*torso_z*torso_wx + 387.8*torso_z*torso_vz*torso_wx + 1.072*hip_2 + 161.5*torso_vx - 8.258*hip_2*torso_vx - 12.11*torso_z*ankle_4_vel + 12.17*torso_qy*torso_wz*hip_1_vel + 8.899*torso_qy*hip_1_vel^2 - 1.941*torso_qw*hip_2*ankle_4 - 6.043*torso_qw*ankle_1*hip_2 + 2.313*torso_qz*hip_2*ankle_4 - 12.44*torso_qz^2*hip_4 - 38.23*torso_qz*ankle_2_vel^2 - 236.9*ankle_3*torso_wz*hip_1_vel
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
  policy_file: runs/ant_induction_trajectory_seed1/policy.bin
  pooled:
    episodes: 5
    return_mean: -1117.379045
    return_std: 202.8891803
    mean_x_velocity: 0.2780374267
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: -1117.379045
        return_std: 202.8891803
        mean_x_velocity: 0.2780374267
        mean_length: 1000
        returns: [-1001.226766, -1247.852736, -883.1404813, -1007.956811, -1446.718432]
        x_velocities: [0.3893513506, 0.2480220482, 0.4622391671, 0.2229862887, 0.06758827869]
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
return_ratio: -0.2736911555
learned_return_gap: 50875.06785
correlation:
  pearson: 0.8805155493
  pearson_without_learner: 0.9947993372
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 108419.7102, 1000]
    - [expert_policy_rollouts, 4069.085201, 101073.3779, 1000]
    - [expert_policy_rollouts, 4466.268593, 103966.904, 1000]
    - [expert_policy_rollouts, 4616.9704, 109376.8016, 1000]
    - [expert_policy_rollouts, 4462.268195, 104537.1802, 1000]
    - [expert_policy_rollouts, 4257.440553, 103036.2589, 1000]
    - [expert_policy_rollouts, 4619.037987, 108171.658, 1000]
    - [expert_policy_rollouts, 4612.49619, 108081.2009, 1000]
    - [expert_policy_rollouts, 4530.145487, 106852.2321, 1000]
    - [expert_policy_rollouts, 4289.379547, 103227.3445, 1000]
    - [expert_policy_rollouts, 4484.455314, 105509.4852, 1000]
    - [expert_policy_rollouts, 4718.360772, 108820.0538, 1000]
    - [expert_policy_rollouts, 1652.869029, 44004.10262, 1000]
    - [expert_policy_rollouts, 4364.07619, 105136.7534, 1000]
    - [expert_policy_rollouts, 4312.233515, 104834.9652, 1000]
    - [expert_policy_rollouts, 4344.440161, 104299.9367, 1000]
    - [expert_policy_rollouts, 4411.372583, 105469.106, 1000]
    - [expert_policy_rollouts, 4643.455105, 107977.2296, 1000]
    - [expert_policy_rollouts, 4459.851667, 105918.7233, 1000]
    - [expert_policy_rollouts, 4601.949527, 105769.1371, 1000]
    - [expert_policy_rollouts, 4441.343103, 103009.7143, 1000]
    - [expert_policy_rollouts, 1277.101644, 33325.94581, 1000]
    - [expert_policy_rollouts, 4156.022265, 101769.6311, 1000]
    - [expert_policy_rollouts, 3389.34695, 80339.08499, 1000]
    - [expert_policy_rollouts, 4432.937146, 105232.224, 1000]
    - [expert_policy_rollouts, 4652.391334, 107183.0351, 1000]
    - [expert_policy_rollouts, 1010.821529, 28740.05181, 1000]
    - [expert_policy_rollouts, 4433.250959, 104521.9102, 1000]
    - [expert_policy_rollouts, 4094.084297, 100356.0588, 1000]
    - [expert_policy_rollouts, 444.3483421, 33530.65627, 1000]
    - [expert_policy_rollouts, 4540.199873, 107096.4313, 1000]
    - [expert_policy_rollouts, 4416.78171, 103719.9176, 1000]
    - [expert_policy_rollouts, 4461.865316, 105903.8898, 1000]
    - [expert_policy_rollouts, 4540.590248, 106691.0341, 1000]
    - [expert_policy_rollouts, 4449.174856, 105955.7147, 1000]
    - [expert_policy_rollouts, 4448.870466, 105702.3942, 1000]
    - [expert_policy_rollouts, 4274.71491, 102904.344, 1000]
    - [expert_policy_rollouts, 4430.16955, 105665.0218, 1000]
    - [expert_policy_rollouts, 4200.811188, 101330.443, 1000]
    - [expert_policy_rollouts, 4451.323994, 106171.3793, 1000]
    - [expert_policy_rollouts, 4276.818287, 103979.3438, 1000]
    - [expert_policy_rollouts, 4401.359936, 104069.4685, 1000]
    - [expert_policy_rollouts, 4199.009764, 101360.621, 1000]
    - [expert_policy_rollouts, 4623.23815, 107305.6002, 1000]
    - [expert_policy_rollouts, 4536.825867, 106614.1028, 1000]
    - [expert_policy_rollouts, 4462.352222, 105004.6792, 1000]
    - [expert_policy_rollouts, 4524.842645, 104904.2366, 1000]
    - [expert_policy_rollouts, 4264.799302, 102160.3033, 1000]
    - [expert_policy_rollouts, 2949.879662, 70598.84779, 1000]
    - [expert_policy_rollouts, 4414.216822, 105436.3054, 1000]
    - [non_expert_demos, 560.291428, 37568.48228, 1000]
    - [non_expert_demos, 851.0480317, 38116.50336, 1000]
    - [non_expert_demos, 295.8808268, 37880.39801, 1000]
    - [non_expert_demos, 841.5335258, 38084.44233, 1000]
    - [non_expert_demos, 851.8970256, 38463.84839, 1000]
    - [non_expert_demos, 852.7809493, 38226.96218, 1000]
    - [non_expert_demos, 451.744037, 38731.48127, 1000]
    - [non_expert_demos, 824.6002671, 38603.85721, 1000]
    - [non_expert_demos, 842.6573053, 38339.17476, 1000]
    - [non_expert_demos, 825.3701471, 38717.05037, 1000]
    - [non_expert_demos, 839.8825528, 38712.85697, 1000]
    - [non_expert_demos, 813.6113791, 38696.90673, 1000]
    - [non_expert_demos, 829.7060302, 38515.35776, 1000]
    - [non_expert_demos, 846.6551972, 38142.01948, 1000]
    - [non_expert_demos, 817.6618984, 38401.2413, 1000]
    - [non_expert_demos, 845.9031692, 38691.73812, 1000]
    - [non_expert_demos, 845.2692949, 38025.84743, 1000]
    - [non_expert_demos, 821.2874739, 38171.47399, 1000]
    - [non_expert_demos, 829.1927565, 38240.90279, 1000]
    - [non_expert_demos, 845.245289, 38126.22702, 1000]
    - [learner_rollouts, -1345.802791, 20243.98704, 1000]
    - [learner_rollouts, -1044.072269, 53502.51737, 1000]
    - [learner_rollouts, -1080.540057, 54332.44643, 1000]
    - [learner_rollouts, -967.1179957, 55225.46074, 1000]
    - [learner_rollouts, -1011.788545, 55242.55944, 1000]
    - [learner_rollouts, -1095.207732, 53836.1244, 1000]
    - [learner_rollouts, -948.3216151, 56058.29731, 1000]
    - [learner_rollouts, -989.5242737, 55197.95696, 1000]
    - [learner_rollouts, -1685.455152, 18464.58754, 1000]
    - [learner_rollouts, -992.7606628, 54113.37955, 1000]
    - [learner_rollouts, -1010.575294, 55188.10105, 1000]
    - [learner_rollouts, -963.5917277, 56432.43253, 1000]
    - [learner_rollouts, -1001.944913, 55180.633, 1000]
    - [learner_rollouts, -1028.215344, 55350.95005, 1000]
    - [learner_rollouts, -923.4227019, 56260.48891, 1000]
    - [learner_rollouts, -1435.847453, 20154.50523, 1000]
    - [learner_rollouts, -966.0668077, 56033.57314, 1000]
    - [learner_rollouts, -896.4092807, 48504.71996, 1000]
    - [learner_rollouts, -1224.517946, 44368.69054, 1000]
    - [learner_rollouts, -1005.401684, 55427.3127, 1000]
    - [learner_rollouts, -1000.298431, 55223.61965, 1000]
    - [learner_rollouts, -1023.705862, 55821.75794, 1000]
    - [learner_rollouts, -1001.167634, 55222.18498, 1000]
    - [learner_rollouts, -984.6108177, 55783.93241, 1000]
    - [learner_rollouts, -1093.886765, 42641.33981, 1000]
    - [learner_rollouts, -968.2100265, 55232.9779, 1000]
    - [learner_rollouts, -916.7005124, 55303.92502, 1000]
    - [learner_rollouts, -996.7548981, 55044.29381, 1000]
    - [learner_rollouts, -1388.683757, 30029.12973, 1000]
    - [learner_rollouts, -1054.279734, 50765.12245, 1000]
    - [learner_rollouts, -994.8947692, 54856.49483, 1000]
    - [learner_rollouts, -783.6160326, 48596.16797, 1000]
    - [learner_rollouts, -1244.117747, 37510.36461, 1000]
    - [learner_rollouts, -955.871416, 54956.32741, 1000]
    - [learner_rollouts, -986.8193254, 56329.79206, 1000]
    - [learner_rollouts, -947.6467608, 56008.7609, 1000]
    - [learner_rollouts, -943.4203284, 57187.6977, 1000]
    - [learner_rollouts, -1056.534918, 54656.37868, 1000]
    - [learner_rollouts, -1307.279385, 32484.94769, 1000]
    - [learner_rollouts, -974.0307661, 56263.26041, 1000]
    - [learner_rollouts, -1321.277392, 30457.95264, 1000]
    - [learner_rollouts, -984.4063523, 54277.61083, 1000]
    - [learner_rollouts, -996.7226721, 54821.13562, 1000]
    - [learner_rollouts, -1243.480731, 37531.82297, 1000]
    - [learner_rollouts, -1241.963763, 42110.99693, 1000]
    - [learner_rollouts, -1011.094148, 54286.51727, 1000]
    - [learner_rollouts, -994.4101761, 54593.06604, 1000]
    - [learner_rollouts, -1008.041443, 55077.28148, 1000]
    - [learner_rollouts, -988.709201, 55812.99671, 1000]
    - [learner_rollouts, -984.4913196, 56279.45931, 1000]
    - [learner_rollouts, -1037.286119, 54279.04939, 1000]
    - [learner_rollouts, -1013.621641, 54202.58546, 1000]
    - [learner_rollouts, -1068.380353, 41705.39855, 1000]
    - [learner_rollouts, -1311.780886, 31556.0993, 1000]
    - [learner_rollouts, -1442.186341, 30673.63235, 1000]
    - [learner_rollouts, -945.3019505, 55155.37559, 1000]
    - [learner_rollouts, -1816.16126, 18963.38124, 1000]
    - [learner_rollouts, -939.0827969, 56430.72771, 1000]
    - [learner_rollouts, -944.7069643, 55496.39884, 1000]
    - [learner_rollouts, -1465.505433, 25276.591, 1000]
    - [learner_rollouts, -971.9206274, 55884.41895, 1000]
    - [learner_rollouts, -971.6307004, 52209.3816, 1000]
    - [learner_rollouts, -1072.286818, 54048.91125, 1000]
    - [learner_rollouts, -1019.42441, 56107.19019, 1000]
    - [learner_rollouts, -1177.642788, 47965.94471, 1000]
    - [learner_rollouts, -918.0754069, 56376.23404, 1000]
    - [learner_rollouts, -1479.414418, 30645.89054, 1000]
    - [learner_rollouts, -936.5982954, 55812.35728, 1000]
    - [learner_rollouts, -978.9716898, 56598.74237, 1000]
    - [learner_rollouts, -952.8764382, 57372.73312, 1000]
    - [learner_rollouts, -1074.877129, 49171.47914, 1000]
    - [learner_rollouts, -1042.190993, 54556.07255, 1000]
    - [learner_rollouts, -1303.919675, 18896.94873, 1000]
    - [learner_rollouts, -956.5889367, 55502.98868, 1000]
    - [learner_rollouts, -920.9978565, 56951.78613, 1000]
    - [learner_rollouts, -1046.682038, 53207.9519, 1000]
    - [learner_rollouts, -1300.282926, 36035.17549, 1000]
    - [learner_rollouts, -1084.309394, 54793.25476, 1000]
    - [learner_rollouts, -947.6838705, 56423.82081, 1000]
    - [learner_rollouts, -983.5780342, 57394.70792, 1000]
wasserstein:
  w1: 1.467527903
  w2: 1.477497041
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 30.25370476

# treward evaluate --reward runs/ant_induction_seed0/reward.yaml --policy runs/ant_induction_seed0/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
reward_expression: -3.893*ankle_3_vel + 0.4555*ankle_4_vel - 308.9*ankle_3_vel^2 + 42.07*ankle_3_vel*ankle_4_vel + 8.479*ankle_3_vel^2*ankle_4_vel + 17.62*ankle_1 - 0.01452*torso_vz + 0.3543*torso_wx + 9.133*ankle_1*torso_vz + 10.51*ankle_1*torso_wx + 140.1*torso_vz*torso_wx + 424.2*ankle_1*torso_vz*torso_wx + 181.5*torso_z - 0.2185*torso_z*torso_vz + 1.621*torso_z*torso_wx + 401.4*torso_z*torso_vz*torso_wx - 1.185*hip_2 + 162.7*torso_vx - 8.475*hip_2*torso_vx - 12.24*torso_z*ankle_4_vel + 180.5*ankle_1*ankle_3*ankle_4 + 198.9*ankle_1*ankle_2*ankle_4 + 20.28*torso_qz*ankle_3^2 + 42.92*torso_qz*ankle_3*ankle_4 - 12.27*torso_qw*ankle_3^2 - 25.89*torso_qw*hip_1*ankle_3 + 3.255*torso_qz*ankle_2*ankle_3 + 3.444*torso_qz*ankle_2^2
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
  policy_file: runs/ant_induction_seed0/policy.bin
  pooled:
    episodes: 5
    return_mean: -1367.84355
    return_std: 213.686248
    mean_x_velocity: 0.1169217172
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: -1367.84355
        return_std: 213.686248
        mean_x_velocity: 0.1169217172
        mean_length: 1000
        returns: [-1315.18196, -1361.756539, -1001.203383, -1597.799935, -1563.275935]
        x_velocities: [0.1473218793, 0.07999092265, 0.3006844187, 0.01605030305, 0.04056106213]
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
return_ratio: -0.3350400058
correlation:
  pearson: 0.8643119958
  pearson_without_learner: 0.9877354723
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 135375.2782, 1000]
    - [expert_policy_rollouts, 4069.085201, 128013.7647, 1000]
    - [expert_policy_rollouts, 4466.268593, 130255.7074, 1000]
    - [expert_policy_rollouts, 4616.9704, 136507.5775, 1000]
    - [expert_policy_rollouts, 4462.268195, 131342.6783, 1000]
    - [expert_policy_rollouts, 4257.440553, 129557.4803, 1000]
    - [expert_policy_rollouts, 4619.037987, 134889.6525, 1000]
    - [expert_policy_rollouts, 4612.49619, 135007.0109, 1000]
    - [expert_policy_rollouts, 4530.145487, 133557.1734, 1000]
    - [expert_policy_rollouts, 4289.379547, 130095.7153, 1000]
    - [expert_policy_rollouts, 4484.455314, 132164.2281, 1000]
    - [expert_policy_rollouts, 4718.360772, 135636.7618, 1000]
    - [expert_policy_rollouts, 1652.869029, 54486.17298, 1000]
    - [expert_policy_rollouts, 4364.07619, 131800.6739, 1000]
    - [expert_policy_rollouts, 4312.233515, 131688.9993, 1000]
    - [expert_policy_rollouts, 4344.440161, 131419.9906, 1000]
    - [expert_policy_rollouts, 4411.372583, 132227.0037, 1000]
    - [expert_policy_rollouts, 4643.455105, 134872.1177, 1000]
    - [expert_policy_rollouts, 4459.851667, 132899.3599, 1000]
    - [expert_policy_rollouts, 4601.949527, 132366.6166, 1000]
    - [expert_policy_rollouts, 4441.343103, 129264.0292, 1000]
    - [expert_policy_rollouts, 1277.101644, 39989.60421, 1000]
    - [expert_policy_rollouts, 4156.022265, 128502.3256, 1000]
    - [expert_policy_rollouts, 3389.34695, 97175.38305, 1000]
    - [expert_policy_rollouts, 4432.937146, 131806.8336, 1000]
    - [expert_policy_rollouts, 4652.391334, 133784.3098, 1000]
    - [expert_policy_rollouts, 1010.821529, 33393.98889, 1000]
    - [expert_policy_rollouts, 4433.250959, 131311.8412, 1000]
    - [expert_policy_rollouts, 4094.084297, 127096.8415, 1000]
    - [expert_policy_rollouts, 444.3483421, 4517.851269, 1000]
    - [expert_policy_rollouts, 4540.199873, 133915.3845, 1000]
    - [expert_policy_rollouts, 4416.78171, 130416.1138, 1000]
    - [expert_policy_rollouts, 4461.865316, 132748.7052, 1000]
    - [expert_policy_rollouts, 4540.590248, 133699.2188, 1000]
    - [expert_policy_rollouts, 4449.174856, 132647.288, 1000]
    - [expert_policy_rollouts, 4448.870466, 132468.2393, 1000]
    - [expert_policy_rollouts, 4274.71491, 129760.877, 1000]
    - [expert_policy_rollouts, 4430.16955, 132626.2116, 1000]
    - [expert_policy_rollouts, 4200.811188, 127827.486, 1000]
    - [expert_policy_rollouts, 4451.323994, 133120.7575, 1000]
    - [expert_policy_rollouts, 4276.818287, 131006.5493, 1000]
    - [expert_policy_rollouts, 4401.359936, 130687.2659, 1000]
    - [expert_policy_rollouts, 4199.009764, 127507.6839, 1000]
    - [expert_policy_rollouts, 4623.23815, 133918.5027, 1000]
    - [expert_policy_rollouts, 4536.825867, 133309.1235, 1000]
    - [expert_policy_rollouts, 4462.352222, 131753.8049, 1000]
    - [expert_policy_rollouts, 4524.842645, 131578.0983, 1000]
    - [expert_policy_rollouts, 4264.799302, 128988.4459, 1000]
    - [expert_policy_rollouts, 2949.879662, 86427.35853, 1000]
    - [expert_policy_rollouts, 4414.216822, 132072.7217, 1000]
    - [non_expert_demos, 560.291428, 28894.61082, 1000]
    - [non_expert_demos, 851.0480317, 27510.91039, 1000]
    - [non_expert_demos, 295.8808268, 56574.15712, 1000]
    - [non_expert_demos, 841.5335258, 27886.18411, 1000]
    - [non_expert_demos, 851.8970256, 28225.82553, 1000]
    - [non_expert_demos, 852.7809493, 27606.56937, 1000]
    - [non_expert_demos, 451.744037, 59316.367, 1000]
    - [non_expert_demos, 824.6002671, 29341.71948, 1000]
    - [non_expert_demos, 842.6573053, 27816.46592, 1000]
    - [non_expert_demos, 825.3701471, 29160.9561, 1000]
    - [non_expert_demos, 839.8825528, 29138.49694, 1000]
    - [non_expert_demos, 813.6113791, 29287.78651, 1000]
    - [non_expert_demos, 829.7060302, 28890.08792, 1000]
    - [non_expert_demos, 846.6551972, 27438.80894, 1000]
    - [non_expert_demos, 817.6618984, 29423.63357, 1000]
    - [non_expert_demos, 845.9031692, 29095.05738, 1000]
    - [non_expert_demos, 845.2692949, 27369.13685, 1000]
    - [non_expert_demos, 821.2874739, 27263.09663, 1000]
    - [non_expert_demos, 829.1927565, 28725.32129, 1000]
    - [non_expert_demos, 845.245289, 27828.87947, 1000]
    - [learner_rollouts, -1033.330385, 68610.38574, 1000]
    - [learner_rollouts, -1652.443012, 32212.52192, 1000]
    - [learner_rollouts, -1398.308808, 40387.96551, 1000]
    - [learner_rollouts, -1245.131282, 54862.28118, 1000]
    - [learner_rollouts, -1492.724673, 42434.13177, 1000]
    - [learner_rollouts, -1119.463573, 65820.1988, 1000]
    - [learner_rollouts, -1076.735515, 65224.79176, 1000]
    - [learner_rollouts, -1330.788891, 62087.34072, 1000]
    - [learner_rollouts, -1482.1226, 33351.07378, 1000]
    - [learner_rollouts, -1512.365281, 41195.502, 1000]
    - [learner_rollouts, -1299.269794, 48830.12902, 1000]
    - [learner_rollouts, -1867.013451, 59982.68738, 1000]
    - [learner_rollouts, -1181.188221, 63612.2636, 1000]
    - [learner_rollouts, -1475.401193, 59990.78479, 1000]
    - [learner_rollouts, -1631.832528, 59818.66176, 1000]
    - [learner_rollouts, -1392.611596, 66480.85166, 1000]
    - [learner_rollouts, -929.5331376, 72890.25966, 1000]
    - [learner_rollouts, -1502.245285, 37520.92595, 1000]
    - [learner_rollouts, -1523.545575, 39210.8127, 1000]
    - [learner_rollouts, -1327.213712, 64172.02515, 1000]
    - [learner_rollouts, -1522.672235, 53189.00747, 1000]
    - [learner_rollouts, -1535.092682, 37147.55736, 1000]
    - [learner_rollouts, -1068.700965, 71307.80081, 1000]
    - [learner_rollouts, -1349.52313, 46753.59502, 1000]
    - [learner_rollouts, -1570.475118, 32841.34931, 1000]
    - [learner_rollouts, -1362.69938, 51807.9805, 1000]
    - [learner_rollouts, -1430.735369, 45556.03818, 1000]
    - [learner_rollouts, -1428.737876, 35754.61414, 1000]
    - [learner_rollouts, -1307.987371, 60504.37273, 1000]
    - [learner_rollouts, -1480.090517, 35772.20121, 1000]
    - [learner_rollouts, -1358.297962, 40683.82468, 1000]
    - [learner_rollouts, -1720.724547, 60008.34287, 1000]
    - [learner_rollouts, -1465.000213, 40267.93696, 1000]
    - [learner_rollouts, -1434.80671, 33660.05179, 1000]
    - [learner_rollouts, -1490.618596, 37385.5634, 1000]
    - [learner_rollouts, -1327.5198, 47100.52094, 1000]
    - [learner_rollouts, -1550.601362, 52011.8943, 1000]
    - [learner_rollouts, -1219.75397, 56092.83086, 1000]
    - [learner_rollouts, -1277.395931, 44311.91333, 1000]
    - [learner_rollouts, -1308.454071, 51548.55849, 1000]
    - [learner_rollouts, -974.0200815, 71796.08583, 1000]
    - [learner_rollouts, -1394.358558, 59945.65439, 1000]
    - [learner_rollouts, -1531.945669, 31261.91662, 1000]
    - [learner_rollouts, -1156.101085, 70223.03433, 1000]
    - [learner_rollouts, -1222.04798, 54981.49393, 1000]
    - [learner_rollouts, -988.6360334, 66163.93626, 1000]
    - [learner_rollouts, -1378.643202, 70315.91, 1000]
    - [learner_rollouts, -1535.968918, 31379.09461, 1000]
    - [learner_rollouts, -906.3407998, 64046.7165, 1000]
    - [learner_rollouts, -1207.611293, 63738.65282, 1000]
    - [learner_rollouts, -1318.689297, 42851.16033, 1000]
    - [learner_rollouts, -1373.366844, 36424.06963, 1000]
    - [learner_rollouts, -1242.115036, 52850.63138, 1000]
    - [learner_rollouts, -1356.355112, 47877.59979, 1000]
    - [learner_rollouts, -1409.839993, 60132.85629, 1000]
    - [learner_rollouts, -1355.352577, 66184.7915, 1000]
    - [learner_rollouts, -934.707432, 69386.37922, 1000]
    - [learner_rollouts, -1270.901644, 61663.49099, 1000]
    - [learner_rollouts, -1548.094015, 32143.67645, 1000]
    - [learner_rollouts, -903.0554274, 66362.53111, 1000]
    - [learner_rollouts, -1213.792492, 64948.88965, 1000]
    - [learner_rollouts, -1216.648939, 64637.69495, 1000]
    - [learner_rollouts, -1617.21022, 33469.63202, 1000]
    - [learner_rollouts, -1552.24647, 30412.20448, 1000]
    - [learner_rollouts, -1354.46139, 63927.67277, 1000]
    - [learner_rollouts, -1413.23079, 39726.80699, 1000]
    - [learner_rollouts, -1607.518315, 51077.6177, 1000]
    - [learner_rollouts, -1413.454317, 39486.27032, 1000]
    - [learner_rollouts, -1572.101842, 30270.11047, 1000]
    - [learner_rollouts, -1460.011242, 40660.81831, 1000]
    - [learner_rollouts, -1631.836917, 32125.65845, 1000]
    - [learner_rollouts, -1586.686907, 33532.68832, 1000]
    - [learner_rollouts, -1429.050828, 36678.69981, 1000]
    - [learner_rollouts, -1389.526423, 39543.50028, 1000]
    - [learner_rollouts, -1417.501897, 40333.46924, 1000]
    - [learner_rollouts, -1522.396373, 30037.17717, 1000]
    - [learner_rollouts, -1227.335198, 71385.86859, 1000]
    - [learner_rollouts, -1559.596252, 29854.53333, 1000]
    - [learner_rollouts, -1381.551453, 61178.04078, 1000]
    - [learner_rollouts, -1423.311751, 51884.84856, 1000]
wasserstein:
  w1: 1.400893818
  w2: 1.442374366
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 30.98917667

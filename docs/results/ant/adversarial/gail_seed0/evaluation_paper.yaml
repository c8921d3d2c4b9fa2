# treward evaluate --reward runs/ant_gail_s0/discriminator.bin --policy runs/ant_gail_s0/policy.bin --bag ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
reward_expression: GAIL discriminator D(s, s'), MLP 54-64-64-1, reward -log(1 - D), 7745 parameters
reward_parameters: 7745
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
  policy_file: runs/ant_gail_s0/policy.bin
  pooled:
    episodes: 5
    return_mean: 2176.080134
    return_std: 1750.615069
    mean_x_velocity: 2.846772926
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 2176.080134
        return_std: 1750.615069
        mean_x_velocity: 2.846772926
        mean_length: 1000
        returns: [-162.5801607, 1540.562083, 4172.696341, 4243.746932, 1085.975473]
        x_velocities: [0.9191181218, 2.381442339, 4.55238157, 4.626451091, 1.754471505]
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
return_ratio: 0.5330097147
correlation:
  pearson: 0.8449596485
  pearson_without_learner: 0.9869745944
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's (s, s') pairs of the GAIL reward -log(1 - D(s, s'))
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 1376.57514, 1000]
    - [expert_policy_rollouts, 4069.085201, 1235.517544, 1000]
    - [expert_policy_rollouts, 4466.268593, 1258.677414, 1000]
    - [expert_policy_rollouts, 4616.9704, 1403.359677, 1000]
    - [expert_policy_rollouts, 4462.268195, 1353.748125, 1000]
    - [expert_policy_rollouts, 4257.440553, 1236.222202, 1000]
    - [expert_policy_rollouts, 4619.037987, 1341.68104, 1000]
    - [expert_policy_rollouts, 4612.49619, 1369.809357, 1000]
    - [expert_policy_rollouts, 4530.145487, 1356.112417, 1000]
    - [expert_policy_rollouts, 4289.379547, 1187.096959, 1000]
    - [expert_policy_rollouts, 4484.455314, 1384.614171, 1000]
    - [expert_policy_rollouts, 4718.360772, 1391.142339, 1000]
    - [expert_policy_rollouts, 1652.869029, 410.2698388, 1000]
    - [expert_policy_rollouts, 4364.07619, 1329.546781, 1000]
    - [expert_policy_rollouts, 4312.233515, 1250.975142, 1000]
    - [expert_policy_rollouts, 4344.440161, 1264.944854, 1000]
    - [expert_policy_rollouts, 4411.372583, 1256.720975, 1000]
    - [expert_policy_rollouts, 4643.455105, 1363.074744, 1000]
    - [expert_policy_rollouts, 4459.851667, 1335.624617, 1000]
    - [expert_policy_rollouts, 4601.949527, 1355.774712, 1000]
    - [expert_policy_rollouts, 4441.343103, 1264.611603, 1000]
    - [expert_policy_rollouts, 1277.101644, 296.1151528, 1000]
    - [expert_policy_rollouts, 4156.022265, 1238.051962, 1000]
    - [expert_policy_rollouts, 3389.34695, 1034.683705, 1000]
    - [expert_policy_rollouts, 4432.937146, 1205.752015, 1000]
    - [expert_policy_rollouts, 4652.391334, 1380.766619, 1000]
    - [expert_policy_rollouts, 1010.821529, 648.9812771, 1000]
    - [expert_policy_rollouts, 4433.250959, 1237.027177, 1000]
    - [expert_policy_rollouts, 4094.084297, 1230.760058, 1000]
    - [expert_policy_rollouts, 444.3483421, 470.648974, 1000]
    - [expert_policy_rollouts, 4540.199873, 1404.468095, 1000]
    - [expert_policy_rollouts, 4416.78171, 1318.592195, 1000]
    - [expert_policy_rollouts, 4461.865316, 1261.116646, 1000]
    - [expert_policy_rollouts, 4540.590248, 1343.059689, 1000]
    - [expert_policy_rollouts, 4449.174856, 1291.342523, 1000]
    - [expert_policy_rollouts, 4448.870466, 1361.533865, 1000]
    - [expert_policy_rollouts, 4274.71491, 1244.356097, 1000]
    - [expert_policy_rollouts, 4430.16955, 1355.689049, 1000]
    - [expert_policy_rollouts, 4200.811188, 1231.589515, 1000]
    - [expert_policy_rollouts, 4451.323994, 1364.597944, 1000]
    - [expert_policy_rollouts, 4276.818287, 1203.167193, 1000]
    - [expert_policy_rollouts, 4401.359936, 1254.238848, 1000]
    - [expert_policy_rollouts, 4199.009764, 1168.270785, 1000]
    - [expert_policy_rollouts, 4623.23815, 1336.995251, 1000]
    - [expert_policy_rollouts, 4536.825867, 1328.783637, 1000]
    - [expert_policy_rollouts, 4462.352222, 1284.477072, 1000]
    - [expert_policy_rollouts, 4524.842645, 1360.543856, 1000]
    - [expert_policy_rollouts, 4264.799302, 1248.783265, 1000]
    - [expert_policy_rollouts, 2949.879662, 869.6891714, 1000]
    - [expert_policy_rollouts, 4414.216822, 1347.967618, 1000]
    - [non_expert_demos, 560.291428, 72.24348673, 1000]
    - [non_expert_demos, 851.0480317, 144.5153685, 1000]
    - [non_expert_demos, 295.8808268, 179.0623774, 1000]
    - [non_expert_demos, 841.5335258, 132.1851406, 1000]
    - [non_expert_demos, 851.8970256, 113.5103714, 1000]
    - [non_expert_demos, 852.7809493, 137.9786425, 1000]
    - [non_expert_demos, 451.744037, 197.0068569, 1000]
    - [non_expert_demos, 824.6002671, 124.1802152, 1000]
    - [non_expert_demos, 842.6573053, 156.0335429, 1000]
    - [non_expert_demos, 825.3701471, 102.847024, 1000]
    - [non_expert_demos, 839.8825528, 105.6945393, 1000]
    - [non_expert_demos, 813.6113791, 104.7914743, 1000]
    - [non_expert_demos, 829.7060302, 109.3562282, 1000]
    - [non_expert_demos, 846.6551972, 141.5847298, 1000]
    - [non_expert_demos, 817.6618984, 136.4534142, 1000]
    - [non_expert_demos, 845.9031692, 110.9575633, 1000]
    - [non_expert_demos, 845.2692949, 129.6880688, 1000]
    - [non_expert_demos, 821.2874739, 213.4086584, 1000]
    - [non_expert_demos, 829.1927565, 113.1931561, 1000]
    - [non_expert_demos, 845.245289, 130.2450137, 1000]
    - [learner_rollouts, 4139.851008, 963.3318574, 1000]
    - [learner_rollouts, 4265.217618, 949.5224737, 1000]
    - [learner_rollouts, 4292.23734, 1017.139066, 1000]
    - [learner_rollouts, 4120.3147, 955.1096375, 1000]
    - [learner_rollouts, 1859.955734, 741.397571, 1000]
    - [learner_rollouts, 4318.822889, 957.3764419, 1000]
    - [learner_rollouts, 4371.218475, 935.8823308, 1000]
    - [learner_rollouts, 4430.522476, 1000.117173, 1000]
    - [learner_rollouts, 1573.011759, 583.0115892, 1000]
    - [learner_rollouts, 4141.941513, 899.2133723, 1000]
    - [learner_rollouts, 4173.523783, 901.3677517, 1000]
    - [learner_rollouts, 4164.877558, 956.313097, 1000]
    - [learner_rollouts, 3967.435477, 887.1272169, 1000]
    - [learner_rollouts, 4318.475898, 981.1609058, 1000]
    - [learner_rollouts, -587.4500499, 533.2533867, 1000]
    - [learner_rollouts, 4277.154485, 943.4517889, 1000]
    - [learner_rollouts, -519.5855548, 459.3797593, 1000]
    - [learner_rollouts, 4082.242867, 911.3872462, 1000]
    - [learner_rollouts, 273.637071, 328.2770806, 1000]
    - [learner_rollouts, 4040.25585, 900.9213916, 1000]
    - [learner_rollouts, 3010.180336, 808.8356178, 1000]
    - [learner_rollouts, 946.6189831, 423.7890454, 1000]
    - [learner_rollouts, 4351.408768, 929.2354051, 1000]
    - [learner_rollouts, 4220.303037, 968.6655661, 1000]
    - [learner_rollouts, 3664.800347, 819.2325946, 1000]
    - [learner_rollouts, 3515.640633, 874.7491244, 1000]
    - [learner_rollouts, 4589.941334, 1053.466781, 1000]
    - [learner_rollouts, 3880.160721, 910.3795039, 1000]
    - [learner_rollouts, 3897.201411, 903.4861446, 1000]
    - [learner_rollouts, 4450.430778, 974.635288, 1000]
    - [learner_rollouts, 4291.207543, 967.4383785, 1000]
    - [learner_rollouts, 4331.446854, 951.5820733, 1000]
    - [learner_rollouts, -526.4754511, 853.1075699, 1000]
    - [learner_rollouts, 1164.631314, 641.0800775, 1000]
    - [learner_rollouts, 4358.95367, 963.8240868, 1000]
    - [learner_rollouts, 4401.019048, 969.4277772, 1000]
    - [learner_rollouts, 4135.296159, 939.7152221, 1000]
    - [learner_rollouts, 150.5082379, 721.6989832, 1000]
    - [learner_rollouts, 4294.050204, 948.1168252, 1000]
    - [learner_rollouts, 289.4166272, 227.6487546, 1000]
    - [learner_rollouts, 3977.452765, 884.0933771, 1000]
    - [learner_rollouts, 2543.645261, 675.1167879, 1000]
    - [learner_rollouts, -468.4163297, 552.2308829, 1000]
    - [learner_rollouts, 4220.522158, 955.7791634, 1000]
    - [learner_rollouts, 4029.062101, 879.3232321, 1000]
    - [learner_rollouts, 4249.181854, 985.3927675, 1000]
    - [learner_rollouts, 4535.957298, 1041.981049, 1000]
    - [learner_rollouts, 4138.671164, 916.2116114, 1000]
    - [learner_rollouts, 4113.576704, 908.1877447, 1000]
    - [learner_rollouts, 2709.776291, 717.1995365, 1000]
    - [learner_rollouts, -138.9232412, 457.896868, 1000]
    - [learner_rollouts, 3945.832394, 826.115796, 1000]
    - [learner_rollouts, 4231.051967, 930.1711015, 1000]
    - [learner_rollouts, 1323.210733, 505.8864274, 1000]
    - [learner_rollouts, 1632.462218, 653.2234392, 1000]
    - [learner_rollouts, 1792.659593, 779.8917438, 1000]
    - [learner_rollouts, 4337.918452, 922.1483013, 1000]
    - [learner_rollouts, 4362.161574, 917.2958966, 1000]
    - [learner_rollouts, 4210.87152, 927.2588743, 1000]
    - [learner_rollouts, -183.1647098, 684.4285658, 1000]
    - [learner_rollouts, 4276.955457, 1017.686165, 1000]
    - [learner_rollouts, 1414.594771, 423.64974, 1000]
    - [learner_rollouts, 4066.185336, 943.1038884, 1000]
    - [learner_rollouts, -1262.363185, 765.9536169, 1000]
    - [learner_rollouts, 4415.528479, 955.2544562, 1000]
    - [learner_rollouts, 4266.461469, 935.6977034, 1000]
    - [learner_rollouts, 4304.86017, 1005.248231, 1000]
    - [learner_rollouts, 4253.760907, 952.9659208, 1000]
    - [learner_rollouts, 2434.126228, 653.3070735, 1000]
    - [learner_rollouts, 4048.589987, 907.4263357, 1000]
    - [learner_rollouts, -427.2242415, 399.8554032, 1000]
    - [learner_rollouts, 4037.180748, 919.296301, 1000]
    - [learner_rollouts, 1022.788626, 583.7764781, 1000]
    - [learner_rollouts, -252.9308428, 656.2850095, 1000]
    - [learner_rollouts, 4322.683147, 984.0820683, 1000]
    - [learner_rollouts, 4232.784549, 924.1320112, 1000]
    - [learner_rollouts, 4414.961076, 964.7649027, 1000]
    - [learner_rollouts, 4119.219515, 972.8566311, 1000]
    - [learner_rollouts, 4318.310602, 955.54714, 1000]
    - [learner_rollouts, 4042.45163, 908.4211129, 1000]
wasserstein:
  w1: 8.591630281
  w2: 11.83532526
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std (the discriminator's standardisation)
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 30.15154787

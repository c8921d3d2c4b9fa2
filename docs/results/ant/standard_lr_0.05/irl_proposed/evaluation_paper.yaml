# treward evaluate --reward runs/ant_lr005_s0/reward.yaml --policy runs/ant_lr005_s0/policy.bin --bag ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
reward_expression: -1.244*ankle_3_vel + 0.1432*ankle_4_vel - 61.62*ankle_3_vel^2 + 18.45*ankle_3_vel*ankle_4_vel - 9.204*ankle_3_vel^2*ankle_4_vel - 3.181*ankle_1 + 0.01863*torso_vz + 0.09415*torso_wx + 2.619*ankle_1*torso_vz + 2.932*ankle_1*torso_wx + 37.97*torso_vz*torso_wx + 113.8*ankle_1*torso_vz*torso_wx + 28.11*torso_z + 0.007008*torso_z*torso_vz + 0.4271*torso_z*torso_wx + 107.7*torso_z*torso_vz*torso_wx + 1.016*hip_2 + 42.39*torso_vx - 2.165*hip_2*torso_vx - 3.322*torso_z*ankle_4_vel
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
  policy_file: runs/ant_lr005_s0/policy.bin
  pooled:
    episodes: 5
    return_mean: -1120.393543
    return_std: 336.5705279
    mean_x_velocity: 0.01718264091
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: -1120.393543
        return_std: 336.5705279
        mean_x_velocity: 0.01718264091
        mean_length: 1000
        returns: [-1307.890181, -743.0167979, -1678.934756, -869.3298934, -1002.796086]
        x_velocities: [0.02246342716, 0.02295799388, 0.01625464495, 0.001836687264, 0.02240045128]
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
return_ratio: -0.2744295274
correlation:
  pearson: 0.9526881293
  pearson_without_learner: 0.9944587407
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 27345.19032, 1000]
    - [expert_policy_rollouts, 4069.085201, 25386.43274, 1000]
    - [expert_policy_rollouts, 4466.268593, 26165.85591, 1000]
    - [expert_policy_rollouts, 4616.9704, 27592.03142, 1000]
    - [expert_policy_rollouts, 4462.268195, 26316.20104, 1000]
    - [expert_policy_rollouts, 4257.440553, 25936.69057, 1000]
    - [expert_policy_rollouts, 4619.037987, 27300.19546, 1000]
    - [expert_policy_rollouts, 4612.49619, 27266.05284, 1000]
    - [expert_policy_rollouts, 4530.145487, 26946.27056, 1000]
    - [expert_policy_rollouts, 4289.379547, 25976.88063, 1000]
    - [expert_policy_rollouts, 4484.455314, 26560.0989, 1000]
    - [expert_policy_rollouts, 4718.360772, 27442.98412, 1000]
    - [expert_policy_rollouts, 1652.869029, 11216.94463, 1000]
    - [expert_policy_rollouts, 4364.07619, 26492.98334, 1000]
    - [expert_policy_rollouts, 4312.233515, 26393.96374, 1000]
    - [expert_policy_rollouts, 4344.440161, 26202.86408, 1000]
    - [expert_policy_rollouts, 4411.372583, 26562.5441, 1000]
    - [expert_policy_rollouts, 4643.455105, 27221.78729, 1000]
    - [expert_policy_rollouts, 4459.851667, 26657.44543, 1000]
    - [expert_policy_rollouts, 4601.949527, 26622.32142, 1000]
    - [expert_policy_rollouts, 4441.343103, 25909.18418, 1000]
    - [expert_policy_rollouts, 1277.101644, 8529.560283, 1000]
    - [expert_policy_rollouts, 4156.022265, 25613.08833, 1000]
    - [expert_policy_rollouts, 3389.34695, 20350.88303, 1000]
    - [expert_policy_rollouts, 4432.937146, 26501.50896, 1000]
    - [expert_policy_rollouts, 4652.391334, 27028.11865, 1000]
    - [expert_policy_rollouts, 1010.821529, 7372.05975, 1000]
    - [expert_policy_rollouts, 4433.250959, 26301.82731, 1000]
    - [expert_policy_rollouts, 4094.084297, 25204.62179, 1000]
    - [expert_policy_rollouts, 444.3483421, 8337.569796, 1000]
    - [expert_policy_rollouts, 4540.199873, 26986.35087, 1000]
    - [expert_policy_rollouts, 4416.78171, 26073.27589, 1000]
    - [expert_policy_rollouts, 4461.865316, 26678.95926, 1000]
    - [expert_policy_rollouts, 4540.590248, 26895.51368, 1000]
    - [expert_policy_rollouts, 4449.174856, 26684.81758, 1000]
    - [expert_policy_rollouts, 4448.870466, 26624.24309, 1000]
    - [expert_policy_rollouts, 4274.71491, 25888.82222, 1000]
    - [expert_policy_rollouts, 4430.16955, 26604.61896, 1000]
    - [expert_policy_rollouts, 4200.811188, 25450.32657, 1000]
    - [expert_policy_rollouts, 4451.323994, 26732.59553, 1000]
    - [expert_policy_rollouts, 4276.818287, 26187.21265, 1000]
    - [expert_policy_rollouts, 4401.359936, 26199.78906, 1000]
    - [expert_policy_rollouts, 4199.009764, 25509.82577, 1000]
    - [expert_policy_rollouts, 4623.23815, 27047.14405, 1000]
    - [expert_policy_rollouts, 4536.825867, 26884.1278, 1000]
    - [expert_policy_rollouts, 4462.352222, 26451.82622, 1000]
    - [expert_policy_rollouts, 4524.842645, 26374.27796, 1000]
    - [expert_policy_rollouts, 4264.799302, 25700.58089, 1000]
    - [expert_policy_rollouts, 2949.879662, 17817.56688, 1000]
    - [expert_policy_rollouts, 4414.216822, 26582.61687, 1000]
    - [non_expert_demos, 560.291428, 9913.492718, 1000]
    - [non_expert_demos, 851.0480317, 9934.054702, 1000]
    - [non_expert_demos, 295.8808268, 9884.451222, 1000]
    - [non_expert_demos, 841.5335258, 9921.093358, 1000]
    - [non_expert_demos, 851.8970256, 9961.296621, 1000]
    - [non_expert_demos, 852.7809493, 9964.374112, 1000]
    - [non_expert_demos, 451.744037, 10033.19431, 1000]
    - [non_expert_demos, 824.6002671, 9982.441598, 1000]
    - [non_expert_demos, 842.6573053, 9980.470998, 1000]
    - [non_expert_demos, 825.3701471, 9929.864053, 1000]
    - [non_expert_demos, 839.8825528, 9977.003441, 1000]
    - [non_expert_demos, 813.6113791, 9915.006294, 1000]
    - [non_expert_demos, 829.7060302, 9927.556182, 1000]
    - [non_expert_demos, 846.6551972, 9936.66817, 1000]
    - [non_expert_demos, 817.6618984, 9950.738477, 1000]
    - [non_expert_demos, 845.9031692, 9986.991339, 1000]
    - [non_expert_demos, 845.2692949, 9911.26358, 1000]
    - [non_expert_demos, 821.2874739, 9913.608378, 1000]
    - [non_expert_demos, 829.1927565, 9890.963978, 1000]
    - [non_expert_demos, 845.245289, 9928.899079, 1000]
    - [learner_rollouts, -972.8760997, 10632.00432, 1000]
    - [learner_rollouts, -877.0882509, 11743.24066, 1000]
    - [learner_rollouts, -1409.687912, 6165.828853, 1000]
    - [learner_rollouts, -895.4380735, 11161.82724, 1000]
    - [learner_rollouts, -835.5978176, 10251.8223, 1000]
    - [learner_rollouts, -574.9515281, 11792.60459, 1000]
    - [learner_rollouts, -975.2678815, 10841.86748, 1000]
    - [learner_rollouts, -1382.492714, 5537.638222, 1000]
    - [learner_rollouts, -1404.518923, 5679.488343, 1000]
    - [learner_rollouts, -1469.946842, 5599.727299, 1000]
    - [learner_rollouts, -865.8191993, 11445.53884, 1000]
    - [learner_rollouts, -847.4624183, 11621.45206, 1000]
    - [learner_rollouts, -1374.886681, 7959.37843, 1000]
    - [learner_rollouts, -412.7387053, 10169.98469, 1000]
    - [learner_rollouts, -658.3461557, 11058.37763, 1000]
    - [learner_rollouts, -842.3434903, 10076.8959, 1000]
    - [learner_rollouts, -575.0323753, 11151.30304, 1000]
    - [learner_rollouts, -1500.906435, 5311.126246, 1000]
    - [learner_rollouts, -1375.904321, 5737.960911, 1000]
    - [learner_rollouts, -904.4511612, 11217.21596, 1000]
    - [learner_rollouts, -1350.512695, 5348.842448, 1000]
    - [learner_rollouts, -891.7235882, 10963.58906, 1000]
    - [learner_rollouts, -1409.186616, 5737.34186, 1000]
    - [learner_rollouts, -699.2210681, 11466.23814, 1000]
    - [learner_rollouts, -920.6958839, 11232.27077, 1000]
    - [learner_rollouts, -602.4238792, 10188.91395, 1000]
    - [learner_rollouts, -428.1364434, 11041.53479, 1000]
    - [learner_rollouts, -783.1310795, 10197.07402, 1000]
    - [learner_rollouts, -573.8497345, 11686.86565, 1000]
    - [learner_rollouts, -1769.410134, 5704.19504, 1000]
    - [learner_rollouts, -1338.856626, 5706.08068, 1000]
    - [learner_rollouts, -800.0376205, 10706.60703, 1000]
    - [learner_rollouts, -983.6108159, 10651.24637, 1000]
    - [learner_rollouts, -859.8076418, 11719.6747, 1000]
    - [learner_rollouts, -921.6896094, 10915.06323, 1000]
    - [learner_rollouts, -944.5286694, 11063.02291, 1000]
    - [learner_rollouts, -685.4310192, 11117.97044, 1000]
    - [learner_rollouts, -1388.984324, 5966.394047, 1000]
    - [learner_rollouts, -1146.565686, 10674.7577, 1000]
    - [learner_rollouts, -974.4678327, 11067.15207, 1000]
    - [learner_rollouts, -932.7754066, 11286.36706, 1000]
    - [learner_rollouts, -1573.913863, 4791.356667, 1000]
    - [learner_rollouts, -1235.657903, 8641.326157, 1000]
    - [learner_rollouts, -898.8744945, 11265.62383, 1000]
    - [learner_rollouts, -744.1885126, 12294.20318, 1000]
    - [learner_rollouts, -628.7945271, 11055.04263, 1000]
    - [learner_rollouts, -1768.712488, 4773.136805, 1000]
    - [learner_rollouts, -1133.91128, 10517.92752, 1000]
    - [learner_rollouts, -627.7270372, 10201.13633, 1000]
    - [learner_rollouts, -769.0611876, 10320.33679, 1000]
    - [learner_rollouts, -961.2622072, 11150.85662, 1000]
    - [learner_rollouts, -593.7415301, 11437.06582, 1000]
    - [learner_rollouts, -845.8737891, 10245.24861, 1000]
    - [learner_rollouts, -839.6529265, 11803.51414, 1000]
    - [learner_rollouts, -1185.407721, 10284.5968, 1000]
    - [learner_rollouts, -908.4017392, 11066.87663, 1000]
    - [learner_rollouts, -909.6655714, 10847.71481, 1000]
    - [learner_rollouts, -949.7089705, 11133.29053, 1000]
    - [learner_rollouts, -890.4014245, 10080.17495, 1000]
    - [learner_rollouts, -949.1714579, 10815.17204, 1000]
    - [learner_rollouts, -734.5604809, 10885.29001, 1000]
    - [learner_rollouts, -1295.453818, 6316.912814, 1000]
    - [learner_rollouts, -994.3756049, 10567.75833, 1000]
    - [learner_rollouts, -1547.738532, 5117.395228, 1000]
    - [learner_rollouts, -759.9055926, 10046.64459, 1000]
    - [learner_rollouts, -827.9749616, 10267.93112, 1000]
    - [learner_rollouts, -407.5014894, 10091.70627, 1000]
    - [learner_rollouts, -453.9125309, 10088.88327, 1000]
    - [learner_rollouts, -790.7623066, 12419.46512, 1000]
    - [learner_rollouts, -843.2783982, 10969.3038, 1000]
    - [learner_rollouts, -792.5249025, 12019.08567, 1000]
    - [learner_rollouts, -834.712652, 10457.71925, 1000]
    - [learner_rollouts, -838.609681, 10159.66887, 1000]
    - [learner_rollouts, -1578.532669, 5825.885851, 1000]
    - [learner_rollouts, -749.6273286, 10110.84303, 1000]
    - [learner_rollouts, -1008.301085, 10223.62233, 1000]
    - [learner_rollouts, -846.3769778, 11018.28868, 1000]
    - [learner_rollouts, -824.9129114, 11718.62587, 1000]
    - [learner_rollouts, -807.1996434, 11266.41909, 1000]
    - [learner_rollouts, -871.9486302, 10127.6779, 1000]
wasserstein:
  w1: 2.066338575
  w2: 2.086290008
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 42.82525745

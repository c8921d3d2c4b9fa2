# treward evaluate --reward runs/ant_airl_s0/discriminator.bin --policy runs/ant_airl_s0/policy.bin --bag ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
reward_expression: AIRL f(s, s') = g(s) + 0.99 h(s') - h(s), g and h MLPs 27-64-64-1, recovered reward g(s), 12034 parameters
reward_parameters: 12034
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
  policy_file: runs/ant_airl_s0/policy.bin
  pooled:
    episodes: 30
    return_mean: -7.830707723
    return_std: 2.731548244
    mean_x_velocity: 0.4911214514
    mean_length: 9.133333333
  std_of_seed_means: 1.847370797
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: -5.302570513
        return_std: 2.419324347
        mean_x_velocity: 0.7456903761
        mean_length: 8.9
        returns: [-9.642058966, -8.138943845, -1.937216801, -3.810374496, -2.615029126, -5.392801176, -3.099810701, -7.272708414, -4.556536885, -6.560224716]
        x_velocities: [0.2508279479, 0.6587688513, 1.077764606, 0.9033244882, 0.8029095028, 0.8732948722, 1.109966061, 0.7390074224, 0.6015878549, 0.4394521541]
        lengths: [9, 9, 9, 8, 8, 9, 9, 9, 9, 10]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -9.66535496
        return_std: 1.031136008
        mean_x_velocity: 0.2534612113
        mean_length: 9.5
        returns: [-10.82573673, -11.09795571, -9.072019523, -7.714456135, -9.187123748, -10.13891381, -9.635533394, -8.658344911, -9.415131473, -10.90833417]
        x_velocities: [0.2455828909, 0.005452117211, 0.2903321507, 0.5589678346, 0.1202007998, 0.33693828, 0.08476874003, 0.4191639727, 0.3146624186, 0.1585429088]
        lengths: [9, 10, 9, 9, 12, 9, 10, 9, 9, 9]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: -8.524197696
        return_std: 2.286779194
        mean_x_velocity: 0.4742127666
        mean_length: 9
        returns: [-11.7706244, -9.814119856, -6.019803708, -7.966174325, -5.97575825, -8.315668632, -8.269378682, -10.83721415, -4.876741462, -11.39649349]
        x_velocities: [0.01857267947, 0.3038402702, 0.5580912399, 0.6595256719, 0.8661009073, 0.5775972789, 0.417515207, 0.06396095958, 1.028371025, 0.2485524274]
        lengths: [9, 9, 8, 9, 9, 9, 9, 10, 9, 9]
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
return_ratio: -0.001918055877
correlation:
  pearson: 0.2713180936
  pearson_without_learner: 0.9302857712
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of the AIRL recovered reward g(s)
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 8015.630725, 1000]
    - [expert_policy_rollouts, 4618.571769, 8135.238674, 1000]
    - [expert_policy_rollouts, 4713.150117, 7977.024064, 1000]
    - [expert_policy_rollouts, 4584.819919, 8010.906707, 1000]
    - [expert_policy_rollouts, 3115.990905, -6691.055566, 1000]
    - [expert_policy_rollouts, 4323.493769, 7799.101476, 1000]
    - [expert_policy_rollouts, 1426.172141, 2652.998646, 344]
    - [expert_policy_rollouts, 4687.118011, 8083.967683, 1000]
    - [expert_policy_rollouts, 4526.001707, 8121.725184, 1000]
    - [expert_policy_rollouts, 4421.071121, 8247.174495, 1000]
    - [expert_policy_rollouts, 4721.75916, 7972.384824, 1000]
    - [expert_policy_rollouts, 4462.975749, 8023.357745, 1000]
    - [expert_policy_rollouts, 4487.33758, 7487.316173, 1000]
    - [expert_policy_rollouts, 4743.405292, 8128.064751, 1000]
    - [expert_policy_rollouts, 1663.398642, 3110.805701, 415]
    - [expert_policy_rollouts, 4503.060514, 8004.601506, 1000]
    - [expert_policy_rollouts, 4874.589955, 8057.4545, 1000]
    - [expert_policy_rollouts, 4596.771937, 8177.159857, 1000]
    - [expert_policy_rollouts, 4438.499485, 8087.02343, 1000]
    - [expert_policy_rollouts, 4386.935092, 7603.134921, 1000]
    - [expert_policy_rollouts, 4715.277705, 8087.552173, 1000]
    - [expert_policy_rollouts, 4710.338422, 8172.459814, 1000]
    - [expert_policy_rollouts, 4475.328624, 7900.431461, 1000]
    - [expert_policy_rollouts, 4564.392425, 8328.334901, 1000]
    - [expert_policy_rollouts, 4239.173107, 7747.068216, 1000]
    - [expert_policy_rollouts, 4559.725431, 8102.04433, 1000]
    - [expert_policy_rollouts, 4430.643557, 8081.13737, 1000]
    - [expert_policy_rollouts, 4546.42194, 8106.418515, 1000]
    - [expert_policy_rollouts, 4338.351627, 7851.209263, 1000]
    - [expert_policy_rollouts, 4547.180916, 7941.792393, 1000]
    - [expert_policy_rollouts, 4686.01603, 8188.64735, 1000]
    - [expert_policy_rollouts, 4269.014017, 7881.730287, 1000]
    - [expert_policy_rollouts, 4401.10552, 8063.357167, 1000]
    - [expert_policy_rollouts, 4451.760018, 7492.864218, 1000]
    - [expert_policy_rollouts, 4457.259455, 7970.817427, 1000]
    - [expert_policy_rollouts, 4158.123039, 7983.780207, 1000]
    - [expert_policy_rollouts, 4537.628368, 8160.638169, 1000]
    - [expert_policy_rollouts, 4385.821469, 7765.532121, 1000]
    - [expert_policy_rollouts, 4428.636578, 7745.77512, 1000]
    - [expert_policy_rollouts, 4426.368508, 7976.318507, 1000]
    - [expert_policy_rollouts, 4567.278251, 8125.922299, 1000]
    - [expert_policy_rollouts, 4564.998239, 8108.704886, 1000]
    - [expert_policy_rollouts, 4654.572562, 8159.581854, 1000]
    - [expert_policy_rollouts, 1063.799356, 1717.81408, 252]
    - [expert_policy_rollouts, 2925.405078, 5219.246363, 1000]
    - [expert_policy_rollouts, 4642.035398, 7832.443908, 1000]
    - [expert_policy_rollouts, 4451.679536, 8138.94566, 1000]
    - [expert_policy_rollouts, 4328.118637, 7951.622641, 1000]
    - [expert_policy_rollouts, 4492.387946, 8118.77789, 1000]
    - [expert_policy_rollouts, 4689.797765, 7985.206006, 1000]
    - [non_expert_demos, 560.291428, -71669.90616, 1000]
    - [non_expert_demos, 851.0480317, -74637.25367, 1000]
    - [non_expert_demos, 295.8808268, -70411.83055, 1000]
    - [non_expert_demos, 841.5335258, -75018.89719, 1000]
    - [non_expert_demos, 851.8970256, -77367.28124, 1000]
    - [non_expert_demos, 852.7809493, -75346.03741, 1000]
    - [non_expert_demos, 451.744037, -70550.05085, 1000]
    - [non_expert_demos, 824.6002671, -76316.49458, 1000]
    - [non_expert_demos, 842.6573053, -74146.78715, 1000]
    - [non_expert_demos, 825.3701471, -78659.44501, 1000]
    - [non_expert_demos, 839.8825528, -78446.23858, 1000]
    - [non_expert_demos, 813.6113791, -78256.83766, 1000]
    - [non_expert_demos, 829.7060302, -78144.67108, 1000]
    - [non_expert_demos, 846.6551972, -75119.23849, 1000]
    - [non_expert_demos, 817.6618984, -75102.04638, 1000]
    - [non_expert_demos, 845.9031692, -77836.53025, 1000]
    - [non_expert_demos, 845.2692949, -75735.14306, 1000]
    - [non_expert_demos, 821.2874739, -72749.16717, 1000]
    - [non_expert_demos, 829.1927565, -77575.13321, 1000]
    - [non_expert_demos, 845.245289, -75439.70506, 1000]
    - [learner_rollouts, -10.3068258, -29.28534981, 11]
    - [learner_rollouts, -8.556176818, -41.48211873, 9]
    - [learner_rollouts, -5.313177302, -51.45915434, 10]
    - [learner_rollouts, -10.66459407, -46.66014743, 9]
    - [learner_rollouts, -6.829847687, -34.11520424, 9]
    - [learner_rollouts, -10.37399542, -37.99492707, 10]
    - [learner_rollouts, -5.322325351, -33.33546855, 8]
    - [learner_rollouts, -11.33114353, -27.35958236, 11]
    - [learner_rollouts, -5.969916981, -39.08314437, 9]
    - [learner_rollouts, -3.221880071, -47.50172671, 9]
    - [learner_rollouts, -6.646459246, -49.06654629, 9]
    - [learner_rollouts, -10.26574928, -31.21794348, 9]
    - [learner_rollouts, -12.84757026, -42.41348017, 9]
    - [learner_rollouts, -3.274778942, -31.96648769, 9]
    - [learner_rollouts, -6.273185092, -45.35983746, 9]
    - [learner_rollouts, -4.78230965, -29.37768353, 9]
    - [learner_rollouts, -3.857181934, -35.11571907, 9]
    - [learner_rollouts, -4.613808732, -45.27012307, 9]
    - [learner_rollouts, -9.067296833, -48.20295941, 9]
    - [learner_rollouts, -11.35938449, -44.94704891, 9]
    - [learner_rollouts, -9.630159837, -47.48696088, 9]
    - [learner_rollouts, -5.045338331, -57.49484835, 9]
    - [learner_rollouts, -6.67622372, -38.33222733, 9]
    - [learner_rollouts, -4.533379206, -35.51820928, 9]
    - [learner_rollouts, -1.939541191, -27.85055275, 8]
    - [learner_rollouts, -5.162918705, -60.7466142, 9]
    - [learner_rollouts, -10.2233217, -74.02298535, 9]
    - [learner_rollouts, -2.907622366, -40.18120629, 9]
    - [learner_rollouts, -8.392040128, -40.23737502, 9]
    - [learner_rollouts, -4.96402405, -47.24929779, 9]
    - [learner_rollouts, -4.167102981, -42.43361396, 9]
    - [learner_rollouts, -7.381596541, -48.44673977, 8]
    - [learner_rollouts, -8.189426421, -30.92571123, 9]
    - [learner_rollouts, -5.150119145, -48.42141488, 9]
    - [learner_rollouts, -4.769429345, -42.53609017, 9]
    - [learner_rollouts, -2.409400772, -50.10569341, 9]
    - [learner_rollouts, -6.864189697, -45.33398954, 9]
    - [learner_rollouts, -9.818597882, -50.52864306, 9]
    - [learner_rollouts, -1.896774332, -41.12437108, 9]
    - [learner_rollouts, -7.738482061, -48.54166222, 9]
    - [learner_rollouts, -5.893725878, -41.28368463, 8]
    - [learner_rollouts, -3.441918431, -49.90239799, 9]
    - [learner_rollouts, -9.502639824, -17.40262983, 10]
    - [learner_rollouts, -8.757604528, -44.7729807, 9]
    - [learner_rollouts, -8.427686785, -30.4474173, 9]
    - [learner_rollouts, -5.251808128, -48.40509151, 10]
    - [learner_rollouts, -11.68769543, -47.98284908, 9]
    - [learner_rollouts, -7.930985277, -28.47380565, 9]
    - [learner_rollouts, -7.303921458, -32.0046983, 9]
    - [learner_rollouts, -4.09464265, -42.15566666, 9]
    - [learner_rollouts, -9.532680384, -40.3742855, 9]
    - [learner_rollouts, -7.630825309, -39.24144189, 10]
    - [learner_rollouts, -6.592632078, -19.33824086, 9]
    - [learner_rollouts, -7.140222254, -21.51552181, 9]
    - [learner_rollouts, -4.8425568, -45.02376125, 9]
    - [learner_rollouts, -10.18639846, -32.26782336, 9]
    - [learner_rollouts, -4.720086581, -43.79495092, 10]
    - [learner_rollouts, -9.243203494, -35.64850185, 9]
    - [learner_rollouts, -8.984425266, -24.54579139, 10]
    - [learner_rollouts, -3.554085002, -33.78288194, 10]
    - [learner_rollouts, -21.3199988, -80.82057792, 46]
    - [learner_rollouts, -8.486411536, -38.09253623, 9]
    - [learner_rollouts, -12.09424404, -32.28908315, 10]
    - [learner_rollouts, -4.952325371, -44.45481863, 10]
    - [learner_rollouts, -3.84676717, -57.98543705, 10]
    - [learner_rollouts, -9.459594126, -46.80199809, 9]
    - [learner_rollouts, -7.905424762, -42.3989371, 8]
    - [learner_rollouts, -4.417105207, -32.67250101, 8]
    - [learner_rollouts, -6.207149444, -32.73100424, 9]
    - [learner_rollouts, -4.896198816, -57.91552169, 8]
    - [learner_rollouts, -8.604668574, -37.48259262, 9]
    - [learner_rollouts, -6.025822974, -27.18034066, 8]
    - [learner_rollouts, -7.763465485, -45.77991891, 9]
    - [learner_rollouts, -4.187586769, -39.74896899, 9]
    - [learner_rollouts, -8.233746161, -20.41135819, 9]
    - [learner_rollouts, -7.602505049, -25.73390603, 8]
    - [learner_rollouts, -4.549817974, -38.81621434, 9]
    - [learner_rollouts, -5.310816473, -41.19326459, 8]
    - [learner_rollouts, -5.021642833, -38.03883323, 10]
    - [learner_rollouts, -6.37068823, -47.60090892, 9]
wasserstein:
  w1: 12.07855273
  w2: 13.78927649
  states_per_set: 274
  expert_states_available: 140737
  learner_states_available: 274
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std (the discriminator's standardisation)
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 16.97619081

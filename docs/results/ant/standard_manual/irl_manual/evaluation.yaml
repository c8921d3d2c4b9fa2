# treward evaluate --reward /work/main/runs/results_ant_standard_manual/irl_manual/reward.yaml --policy /work/main/runs/results_ant_standard_manual/irl_manual/policy.bin --bag runs/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
reward_expression: 164.5*torso_vx + 8.598*torso_z + 2.916*torso_z^2 + 57.46*torso_qw + 221.5*torso_vy^2
reward_parameters: 5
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
  policy_file: /work/main/runs/results_ant_standard_manual/irl_manual/policy.bin
  pooled:
    episodes: 30
    return_mean: -666.5803499
    return_std: 335.6807947
    mean_x_velocity: 0.1176681804
    mean_length: 972.3333333
  std_of_seed_means: 156.8561389
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: -478.7912337
        return_std: 263.9608841
        mean_x_velocity: 0.1409561484
        mean_length: 917
        returns: [-157.4874453, -603.6347904, -125.0011567, -647.1266238, -129.3517813, -516.7501541, -587.988284, -432.6893264, -583.9535403, -1003.929235]
        x_velocities: [0.01805687641, 0.2877866922, 0.05586314898, 0.2403809959, 0.314525291, 0.01836684639, 0.1945841422, -0.003597340706, 0.1324620089, 0.1511328226]
        lengths: [1000, 1000, 1000, 1000, 170, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -658.2144156
        return_std: 266.0481439
        mean_x_velocity: 0.107293075
        mean_length: 1000
        returns: [-1020.588198, -744.6734753, -563.2028443, -286.4072555, -291.7354905, -658.467782, -718.7489385, -760.6688494, -1121.544074, -416.1072488]
        x_velocities: [0.07731170715, 0.04900385001, 0.2241391282, 0.09693976321, 0.05190024277, 0.1450092673, 0.2243077933, 0.04653816786, 0.02698545596, 0.1307953738]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: -862.7354005
        return_std: 351.8185323
        mean_x_velocity: 0.104755318
        mean_length: 1000
        returns: [-656.5882582, -973.0752138, -726.8055595, -1006.159295, -495.4528346, -1042.286411, -612.933337, -1618.115159, -1146.445175, -349.4927612]
        x_velocities: [0.2344876262, 0.07319752897, 0.1361941737, 0.06109529356, 0.09988276631, 0.03686681904, 0.222536263, 0.033438015, 0.017080238, 0.1327744563]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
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
return_ratio: -0.163272389
correlation:
  pearson: 0.9035419829
  pearson_without_learner: 0.9681764319
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 107531.9394, 1000]
    - [expert_policy_rollouts, 4618.571769, 109355.0077, 1000]
    - [expert_policy_rollouts, 4713.150117, 109108.7168, 1000]
    - [expert_policy_rollouts, 4584.819919, 108148.1626, 1000]
    - [expert_policy_rollouts, 3115.990905, 74429.07441, 1000]
    - [expert_policy_rollouts, 4323.493769, 105717.2948, 1000]
    - [expert_policy_rollouts, 1426.172141, 35213.98544, 344]
    - [expert_policy_rollouts, 4687.118011, 108091.6719, 1000]
    - [expert_policy_rollouts, 4526.001707, 108574.2592, 1000]
    - [expert_policy_rollouts, 4421.071121, 105755.0477, 1000]
    - [expert_policy_rollouts, 4721.75916, 110915.2334, 1000]
    - [expert_policy_rollouts, 4462.975749, 108004.5743, 1000]
    - [expert_policy_rollouts, 4487.33758, 107881.3348, 1000]
    - [expert_policy_rollouts, 4743.405292, 108817.5285, 1000]
    - [expert_policy_rollouts, 1663.398642, 40970.4275, 415]
    - [expert_policy_rollouts, 4503.060514, 108914.1286, 1000]
    - [expert_policy_rollouts, 4874.589955, 111818.5115, 1000]
    - [expert_policy_rollouts, 4596.771937, 108292.5934, 1000]
    - [expert_policy_rollouts, 4438.499485, 107196.1284, 1000]
    - [expert_policy_rollouts, 4386.935092, 105518.0219, 1000]
    - [expert_policy_rollouts, 4715.277705, 109608.7288, 1000]
    - [expert_policy_rollouts, 4710.338422, 109750.2226, 1000]
    - [expert_policy_rollouts, 4475.328624, 105922.311, 1000]
    - [expert_policy_rollouts, 4564.392425, 107174.7194, 1000]
    - [expert_policy_rollouts, 4239.173107, 105393.4623, 1000]
    - [expert_policy_rollouts, 4559.725431, 107587.2172, 1000]
    - [expert_policy_rollouts, 4430.643557, 107589.6658, 1000]
    - [expert_policy_rollouts, 4546.42194, 107443.8104, 1000]
    - [expert_policy_rollouts, 4338.351627, 104023.2232, 1000]
    - [expert_policy_rollouts, 4547.180916, 109614.9225, 1000]
    - [expert_policy_rollouts, 4686.01603, 110073.9314, 1000]
    - [expert_policy_rollouts, 4269.014017, 106217.4822, 1000]
    - [expert_policy_rollouts, 4401.10552, 106206.6241, 1000]
    - [expert_policy_rollouts, 4451.760018, 108799.8205, 1000]
    - [expert_policy_rollouts, 4457.259455, 105419.2098, 1000]
    - [expert_policy_rollouts, 4158.123039, 104146.4751, 1000]
    - [expert_policy_rollouts, 4537.628368, 106253.8964, 1000]
    - [expert_policy_rollouts, 4385.821469, 106225.0436, 1000]
    - [expert_policy_rollouts, 4428.636578, 105842.7082, 1000]
    - [expert_policy_rollouts, 4426.368508, 107632.4577, 1000]
    - [expert_policy_rollouts, 4567.278251, 107870.4824, 1000]
    - [expert_policy_rollouts, 4564.998239, 107790.8803, 1000]
    - [expert_policy_rollouts, 4654.572562, 109690.6904, 1000]
    - [expert_policy_rollouts, 1063.799356, 25678.07256, 252]
    - [expert_policy_rollouts, 2925.405078, 60503.89271, 1000]
    - [expert_policy_rollouts, 4642.035398, 107611.9535, 1000]
    - [expert_policy_rollouts, 4451.679536, 106757.6662, 1000]
    - [expert_policy_rollouts, 4328.118637, 103992.2515, 1000]
    - [expert_policy_rollouts, 4492.387946, 105873.172, 1000]
    - [expert_policy_rollouts, 4689.797765, 109026.3678, 1000]
    - [non_expert_policy_rollouts, 820.5572734, 34813.33936, 1000]
    - [non_expert_policy_rollouts, 665.1884675, 30749.19566, 1000]
    - [non_expert_policy_rollouts, 839.8616272, 42181.53441, 1000]
    - [non_expert_policy_rollouts, 493.4497837, 41949.29119, 1000]
    - [non_expert_policy_rollouts, 822.5158354, 36065.9189, 1000]
    - [non_expert_policy_rollouts, 859.6828569, 41929.04911, 1000]
    - [non_expert_policy_rollouts, 840.6451451, 42279.99555, 1000]
    - [non_expert_policy_rollouts, 450.5923454, 1681.165909, 1000]
    - [non_expert_policy_rollouts, 666.17121, 31641.61942, 1000]
    - [non_expert_policy_rollouts, 845.8402159, 38537.95147, 1000]
    - [non_expert_policy_rollouts, 833.8819231, 41954.28121, 1000]
    - [non_expert_policy_rollouts, 838.1905598, 39123.73292, 1000]
    - [non_expert_policy_rollouts, 836.2307477, 37683.26775, 1000]
    - [non_expert_policy_rollouts, 436.3356702, 41654.41798, 1000]
    - [non_expert_policy_rollouts, 501.7621489, -1191.721064, 1000]
    - [non_expert_policy_rollouts, 859.3977794, 40581.86393, 1000]
    - [non_expert_policy_rollouts, 830.1788231, 39800.99885, 1000]
    - [non_expert_policy_rollouts, 858.0933623, 40662.56002, 1000]
    - [non_expert_policy_rollouts, 846.1078423, 41569.73149, 1000]
    - [non_expert_policy_rollouts, 671.9733438, -20134.27106, 1000]
    - [non_expert_policy_rollouts, 324.230898, 38573.67296, 1000]
    - [non_expert_policy_rollouts, 383.6621064, 7939.82486, 1000]
    - [non_expert_policy_rollouts, 818.6221998, 37414.61675, 1000]
    - [non_expert_policy_rollouts, 837.5794426, 39014.47938, 1000]
    - [non_expert_policy_rollouts, 851.2356428, 42051.90306, 1000]
    - [non_expert_policy_rollouts, 849.8740072, 41881.64982, 1000]
    - [non_expert_policy_rollouts, 450.712607, 42276.03703, 1000]
    - [non_expert_policy_rollouts, 824.8736475, 37932.33503, 1000]
    - [non_expert_policy_rollouts, 821.2058553, 42000.64475, 1000]
    - [non_expert_policy_rollouts, 826.3286495, 38791.33293, 1000]
    - [non_expert_policy_rollouts, 723.086977, 4221.752885, 1000]
    - [non_expert_policy_rollouts, 854.1066147, 42002.33233, 1000]
    - [non_expert_policy_rollouts, 838.544807, 38201.72644, 1000]
    - [non_expert_policy_rollouts, 864.8085011, 41992.66011, 1000]
    - [non_expert_policy_rollouts, 852.6646977, 42042.94056, 1000]
    - [non_expert_policy_rollouts, 810.4984037, 34737.26636, 1000]
    - [non_expert_policy_rollouts, 854.187214, 41043.89298, 1000]
    - [non_expert_policy_rollouts, 832.4751313, 38359.50159, 1000]
    - [non_expert_policy_rollouts, 855.3347233, 42008.89781, 1000]
    - [non_expert_policy_rollouts, 848.6498995, 41976.52629, 1000]
    - [non_expert_policy_rollouts, 541.3894613, 41344.07575, 1000]
    - [non_expert_policy_rollouts, 862.0983079, 41939.28671, 1000]
    - [non_expert_policy_rollouts, 858.9013494, 41646.55038, 1000]
    - [non_expert_policy_rollouts, 384.6296104, 40559.47243, 1000]
    - [non_expert_policy_rollouts, 483.5144245, 42016.68324, 1000]
    - [non_expert_policy_rollouts, 850.9709165, 39544.89798, 1000]
    - [non_expert_policy_rollouts, 859.5083694, 41008.73765, 1000]
    - [non_expert_policy_rollouts, 805.9670199, 33916.03507, 1000]
    - [non_expert_policy_rollouts, 854.5323475, 40701.01001, 1000]
    - [non_expert_policy_rollouts, 865.1487311, 42004.71723, 1000]
    - [learner_rollouts, -411.0518006, 40892.7987, 1000]
    - [learner_rollouts, -154.6225011, 41705.69454, 1000]
    - [learner_rollouts, -735.2260987, 44488.48141, 1000]
    - [learner_rollouts, -1386.99505, 12815.6598, 1000]
    - [learner_rollouts, -203.4031533, 33418.68997, 1000]
    - [learner_rollouts, -616.9356326, 41098.53137, 1000]
    - [learner_rollouts, -755.5414132, 45556.74508, 1000]
    - [learner_rollouts, -551.7916642, 44785.95264, 1000]
    - [learner_rollouts, -458.2985026, 45484.88653, 1000]
    - [learner_rollouts, -615.6848764, 39315.58424, 1000]
    - [learner_rollouts, -810.7307678, 40499.50788, 1000]
    - [learner_rollouts, -957.0823471, 44572.64343, 1000]
    - [learner_rollouts, -691.5257193, 40978.04713, 1000]
    - [learner_rollouts, -733.6505354, 43680.43615, 1000]
    - [learner_rollouts, -116.2738624, 41275.18894, 1000]
    - [learner_rollouts, -427.3387025, 35484.80995, 1000]
    - [learner_rollouts, -896.6223314, 44541.16384, 1000]
    - [learner_rollouts, -857.4817224, 38270.67309, 1000]
    - [learner_rollouts, -100.8270385, 41832.32611, 1000]
    - [learner_rollouts, -1083.894061, 43848.32388, 1000]
    - [learner_rollouts, -872.849208, 42288.27907, 1000]
    - [learner_rollouts, -123.1798117, 41000.9608, 1000]
    - [learner_rollouts, -757.7891872, 42991.22172, 1000]
    - [learner_rollouts, -297.3872833, 24791.53143, 522]
    - [learner_rollouts, -885.5682178, 44463.56543, 1000]
    - [learner_rollouts, -103.1766513, 6132.878131, 134]
    - [learner_rollouts, -714.4112611, 43551.45416, 1000]
    - [learner_rollouts, -860.393254, 41119.41916, 1000]
    - [learner_rollouts, -88.90501178, 31298.22296, 1000]
    - [learner_rollouts, -232.8969601, 42023.24362, 1000]
    - [learner_rollouts, -521.4155649, 48604.70209, 1000]
    - [learner_rollouts, -603.2852738, 47483.02759, 1000]
    - [learner_rollouts, -876.9935668, 38759.50964, 1000]
    - [learner_rollouts, -786.7168546, 45814.70378, 1000]
    - [learner_rollouts, -675.539518, 44539.64811, 1000]
    - [learner_rollouts, -659.8715882, 45530.5, 1000]
    - [learner_rollouts, -1035.039662, 43353.08618, 1000]
    - [learner_rollouts, -553.74465, 46626.84888, 1000]
    - [learner_rollouts, -725.0968514, 44231.61218, 1000]
    - [learner_rollouts, -1113.215895, 42712.04931, 1000]
    - [learner_rollouts, -607.0962606, 47466.26439, 1000]
    - [learner_rollouts, -687.9152948, 40180.61626, 1000]
    - [learner_rollouts, -133.4189972, 41458.75787, 1000]
    - [learner_rollouts, -1088.870214, 42633.56225, 1000]
    - [learner_rollouts, -848.9548792, 39563.72241, 1000]
    - [learner_rollouts, -617.8656032, 37508.13131, 1000]
    - [learner_rollouts, -475.3024784, 40674.51759, 1000]
    - [learner_rollouts, -685.4534297, 41060.6037, 1000]
    - [learner_rollouts, -726.8262054, 43550.30216, 1000]
    - [learner_rollouts, -1054.700027, 24154.63149, 1000]
wasserstein:
  w1: 1.449179439
  w2: 1.493351598
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 29170
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 152.1107396

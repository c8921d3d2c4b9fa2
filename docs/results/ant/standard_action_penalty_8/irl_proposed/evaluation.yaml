# treward evaluate --reward runs/ant_standard_action_penalty_8/reward.yaml --policy runs/ant_standard_action_penalty_8/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -5.148*ankle_3_vel + 0.6152*ankle_4_vel - 153.1*ankle_3_vel^2 + 107.1*ankle_3_vel*ankle_4_vel - 95.43*ankle_3_vel^2*ankle_4_vel - 16.3*ankle_1 + 0.08386*torso_vz + 0.533*torso_wx - 1.783*ankle_1*torso_vz - 12.32*ankle_1*torso_wx + 75.2*torso_vz*torso_wx + 120.1*ankle_1*torso_vz*torso_wx + 67.26*torso_z + 0.005852*torso_z*torso_vz + 1.653*torso_z*torso_wx + 153.4*torso_z*torso_vz*torso_wx - 0.425*hip_2 + 152.9*torso_vx - 8.388*hip_2*torso_vx - 12.2*torso_z*ankle_4_vel
reward_parameters: 20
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
  policy_file: runs/ant_standard_action_penalty_8/policy.bin
  pooled:
    episodes: 30
    return_mean: 1492.679927
    return_std: 451.6858702
    mean_x_velocity: 1.151955276
    mean_length: 872.9666667
  std_of_seed_means: 118.7548313
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1405.223825
        return_std: 429.5706763
        mean_x_velocity: 1.155492094
        mean_length: 829.2
        returns: [1700.373167, 1661.830695, 517.3170048, 1759.977941, 1661.158713, 1675.108194, 967.9319594, 1664.365556, 1618.523992, 825.6510314]
        x_velocities: [1.137996733, 1.122351874, 1.27877205, 1.190957068, 1.089645348, 1.121917312, 1.209020116, 1.116113173, 1.059199905, 1.228947365]
        lengths: [1000, 1000, 282, 1000, 1000, 1000, 549, 1000, 1000, 461]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1412.240198
        return_std: 567.9283263
        mean_x_velocity: 1.126072667
        mean_length: 834.5
        returns: [1753.048944, 139.0583705, 1635.732535, 1774.232764, 438.2948379, 1676.662273, 1602.383885, 1705.717236, 1663.427473, 1733.843663]
        x_velocities: [1.195522234, 1.085088277, 1.078781085, 1.216943284, 1.113961936, 1.114375456, 1.040533524, 1.135284022, 1.102310537, 1.177926316]
        lengths: [1000, 85, 1000, 1000, 260, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1660.575758
        return_std: 250.3571373
        mean_x_velocity: 1.174301066
        mean_length: 955.2
        returns: [1702.665988, 1789.073476, 1703.240262, 1706.376694, 1793.854135, 1711.24133, 1728.858064, 1802.642064, 917.9822229, 1749.823348]
        x_velocities: [1.140120729, 1.214592512, 1.139224136, 1.154103253, 1.233063, 1.156909697, 1.159114624, 1.237101486, 1.126385387, 1.182395833]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 552, 1000]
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
return_ratio: 0.3656174651
learned_return_gap: 36624.87367
correlation:
  pearson: 0.981868647
  pearson_without_learner: 0.9984372042
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 80900.87894, 1000]
    - [expert_policy_rollouts, 4618.571769, 82096.23911, 1000]
    - [expert_policy_rollouts, 4713.150117, 83403.15942, 1000]
    - [expert_policy_rollouts, 4584.819919, 80638.93798, 1000]
    - [expert_policy_rollouts, 3115.990905, 57441.97956, 1000]
    - [expert_policy_rollouts, 4323.493769, 78396.40638, 1000]
    - [expert_policy_rollouts, 1426.172141, 25889.2159, 344]
    - [expert_policy_rollouts, 4687.118011, 82118.22389, 1000]
    - [expert_policy_rollouts, 4526.001707, 80702.37577, 1000]
    - [expert_policy_rollouts, 4421.071121, 80004.78994, 1000]
    - [expert_policy_rollouts, 4721.75916, 83071.92155, 1000]
    - [expert_policy_rollouts, 4462.975749, 80070.5814, 1000]
    - [expert_policy_rollouts, 4487.33758, 79833.75983, 1000]
    - [expert_policy_rollouts, 4743.405292, 83256.78933, 1000]
    - [expert_policy_rollouts, 1663.398642, 30746.68141, 415]
    - [expert_policy_rollouts, 4503.060514, 80013.15941, 1000]
    - [expert_policy_rollouts, 4874.589955, 85694.66836, 1000]
    - [expert_policy_rollouts, 4596.771937, 81877.20289, 1000]
    - [expert_policy_rollouts, 4438.499485, 80676.03962, 1000]
    - [expert_policy_rollouts, 4386.935092, 78615.37006, 1000]
    - [expert_policy_rollouts, 4715.277705, 83180.3327, 1000]
    - [expert_policy_rollouts, 4710.338422, 83136.32428, 1000]
    - [expert_policy_rollouts, 4475.328624, 79750.45286, 1000]
    - [expert_policy_rollouts, 4564.392425, 81065.44777, 1000]
    - [expert_policy_rollouts, 4239.173107, 75947.16279, 1000]
    - [expert_policy_rollouts, 4559.725431, 81351.98866, 1000]
    - [expert_policy_rollouts, 4430.643557, 79705.88674, 1000]
    - [expert_policy_rollouts, 4546.42194, 80731.96176, 1000]
    - [expert_policy_rollouts, 4338.351627, 78512.99035, 1000]
    - [expert_policy_rollouts, 4547.180916, 81345.09534, 1000]
    - [expert_policy_rollouts, 4686.01603, 83020.23319, 1000]
    - [expert_policy_rollouts, 4269.014017, 77224.77362, 1000]
    - [expert_policy_rollouts, 4401.10552, 79517.52763, 1000]
    - [expert_policy_rollouts, 4451.760018, 79442.52597, 1000]
    - [expert_policy_rollouts, 4457.259455, 79235.48963, 1000]
    - [expert_policy_rollouts, 4158.123039, 76115.38304, 1000]
    - [expert_policy_rollouts, 4537.628368, 80433.47748, 1000]
    - [expert_policy_rollouts, 4385.821469, 78947.70641, 1000]
    - [expert_policy_rollouts, 4428.636578, 79791.64947, 1000]
    - [expert_policy_rollouts, 4426.368508, 79810.05152, 1000]
    - [expert_policy_rollouts, 4567.278251, 81392.50348, 1000]
    - [expert_policy_rollouts, 4564.998239, 80768.41376, 1000]
    - [expert_policy_rollouts, 4654.572562, 82597.48474, 1000]
    - [expert_policy_rollouts, 1063.799356, 19301.95916, 252]
    - [expert_policy_rollouts, 2925.405078, 49362.87244, 1000]
    - [expert_policy_rollouts, 4642.035398, 81385.47934, 1000]
    - [expert_policy_rollouts, 4451.679536, 79663.77072, 1000]
    - [expert_policy_rollouts, 4328.118637, 78100.44889, 1000]
    - [expert_policy_rollouts, 4492.387946, 80064.00389, 1000]
    - [expert_policy_rollouts, 4689.797765, 82727.26751, 1000]
    - [non_expert_demos, 560.291428, 16972.9902, 1000]
    - [non_expert_demos, 851.0480317, 17049.68087, 1000]
    - [non_expert_demos, 295.8808268, 17267.20889, 1000]
    - [non_expert_demos, 841.5335258, 16990.30472, 1000]
    - [non_expert_demos, 851.8970256, 17133.41114, 1000]
    - [non_expert_demos, 852.7809493, 17127.28734, 1000]
    - [non_expert_demos, 451.744037, 17205.01645, 1000]
    - [non_expert_demos, 824.6002671, 17351.12556, 1000]
    - [non_expert_demos, 842.6573053, 17219.22202, 1000]
    - [non_expert_demos, 825.3701471, 17044.92527, 1000]
    - [non_expert_demos, 839.8825528, 17160.6902, 1000]
    - [non_expert_demos, 813.6113791, 16940.0805, 1000]
    - [non_expert_demos, 829.7060302, 16976.53981, 1000]
    - [non_expert_demos, 846.6551972, 17002.86793, 1000]
    - [non_expert_demos, 817.6618984, 17183.98115, 1000]
    - [non_expert_demos, 845.9031692, 17207.54568, 1000]
    - [non_expert_demos, 845.2692949, 16949.37958, 1000]
    - [non_expert_demos, 821.2874739, 17013.98574, 1000]
    - [non_expert_demos, 829.1927565, 16943.72798, 1000]
    - [non_expert_demos, 845.245289, 17015.73528, 1000]
    - [learner_rollouts, 893.6968946, 15775.16419, 1000]
    - [learner_rollouts, 1764.381543, 42919.57376, 1000]
    - [learner_rollouts, 1690.390785, 42549.37719, 1000]
    - [learner_rollouts, 1713.865063, 42038.93051, 1000]
    - [learner_rollouts, 1740.117744, 42574.88411, 1000]
    - [learner_rollouts, 1681.556473, 41600.69015, 979]
    - [learner_rollouts, 1754.270502, 42197.50257, 1000]
    - [learner_rollouts, 1787.150316, 42908.09402, 1000]
    - [learner_rollouts, 1751.231874, 43103.81225, 1000]
    - [learner_rollouts, 1762.612278, 42795.56784, 1000]
    - [learner_rollouts, 1734.519927, 42655.13461, 1000]
    - [learner_rollouts, 271.4158987, 7141.245708, 176]
    - [learner_rollouts, 1708.051106, 42588.21934, 1000]
    - [learner_rollouts, 1711.913015, 41856.99991, 1000]
    - [learner_rollouts, 395.2677228, 9849.340145, 232]
    - [learner_rollouts, 1735.803642, 42816.57058, 1000]
    - [learner_rollouts, 1712.101137, 42180.92173, 1000]
    - [learner_rollouts, 1075.490153, 25854.07236, 605]
    - [learner_rollouts, 1251.132788, 30460.95149, 703]
    - [learner_rollouts, 1782.739498, 42913.57139, 1000]
    - [learner_rollouts, 1762.129327, 42647.63834, 1000]
    - [learner_rollouts, 1680.689516, 42028.6595, 1000]
    - [learner_rollouts, 1698.219579, 42180.02601, 1000]
    - [learner_rollouts, 982.8356905, 16551.00677, 1000]
    - [learner_rollouts, 1718.774623, 42441.26894, 1000]
    - [learner_rollouts, 1737.438163, 42404.79807, 1000]
    - [learner_rollouts, 1685.674973, 41584.46552, 1000]
    - [learner_rollouts, 1717.115947, 42311.07647, 1000]
    - [learner_rollouts, 1785.61143, 42893.14338, 1000]
    - [learner_rollouts, 1719.567661, 42772.97084, 1000]
    - [learner_rollouts, 1772.911923, 42856.74502, 1000]
    - [learner_rollouts, 1707.995035, 42117.44059, 1000]
    - [learner_rollouts, 1715.150587, 42026.62651, 1000]
    - [learner_rollouts, 1752.79437, 42835.22, 1000]
    - [learner_rollouts, 1692.868235, 41835.23003, 1000]
    - [learner_rollouts, 1777.82672, 43567.77594, 1000]
    - [learner_rollouts, 1708.046439, 42769.39723, 1000]
    - [learner_rollouts, 1730.810955, 42457.9234, 1000]
    - [learner_rollouts, 1758.458615, 43315.48463, 1000]
    - [learner_rollouts, 1715.714508, 41736.61265, 1000]
    - [learner_rollouts, 1657.680017, 41491.36774, 1000]
    - [learner_rollouts, 1748.077023, 42433.98041, 1000]
    - [learner_rollouts, 1769.336013, 42605.89394, 1000]
    - [learner_rollouts, 1753.407611, 42439.30286, 1000]
    - [learner_rollouts, 1720.948335, 42316.86353, 1000]
    - [learner_rollouts, 1686.125195, 41567.05503, 1000]
    - [learner_rollouts, 1680.381141, 41835.20535, 1000]
    - [learner_rollouts, 1703.771529, 42071.9044, 1000]
    - [learner_rollouts, 1776.841677, 42561.52509, 1000]
    - [learner_rollouts, 1796.723732, 43403.80798, 1000]
    - [learner_rollouts, 1658.023015, 42047.44339, 1000]
    - [learner_rollouts, 1719.48037, 42590.2278, 1000]
    - [learner_rollouts, 1727.415476, 42591.6628, 1000]
    - [learner_rollouts, 1699.078801, 42022.39792, 1000]
    - [learner_rollouts, 1728.337784, 42707.89914, 1000]
    - [learner_rollouts, 1682.52498, 41494.55811, 1000]
    - [learner_rollouts, 1709.638895, 42418.74119, 1000]
    - [learner_rollouts, 1704.198493, 41924.82447, 1000]
    - [learner_rollouts, 1753.347519, 42708.62953, 1000]
    - [learner_rollouts, 1700.295172, 41928.6188, 1000]
    - [learner_rollouts, 364.1180702, 8761.451674, 216]
    - [learner_rollouts, 1715.718329, 42298.91473, 1000]
    - [learner_rollouts, 1740.32843, 42623.65884, 1000]
    - [learner_rollouts, 1737.761583, 42662.74548, 1000]
    - [learner_rollouts, 1846.349853, 43731.52448, 1000]
    - [learner_rollouts, 137.852689, 3584.444023, 89]
    - [learner_rollouts, 1707.628272, 41544.52221, 1000]
    - [learner_rollouts, 1710.732934, 41737.85143, 1000]
    - [learner_rollouts, 1720.479249, 42330.80988, 1000]
    - [learner_rollouts, 1707.81876, 41957.91935, 1000]
    - [learner_rollouts, 1764.233658, 42656.47681, 1000]
    - [learner_rollouts, 1798.827801, 43475.93954, 1000]
    - [learner_rollouts, 614.8904155, 14828.47282, 341]
    - [learner_rollouts, 1722.245943, 42278.16366, 1000]
    - [learner_rollouts, 1737.735174, 42770.13407, 1000]
    - [learner_rollouts, 1747.323892, 42908.48466, 1000]
    - [learner_rollouts, 455.4910362, 11736.44921, 280]
    - [learner_rollouts, 1188.256385, 28944.09848, 682]
    - [learner_rollouts, 1722.202758, 42560.04027, 1000]
    - [learner_rollouts, 1752.466318, 42209.28448, 1000]
wasserstein:
  w1: 1.544258794
  w2: 1.557576293
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 26189
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 39.31463752

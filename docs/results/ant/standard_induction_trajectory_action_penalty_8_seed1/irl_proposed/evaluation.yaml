# treward evaluate --reward runs/ant_standard_induction_trajectory_action_penalty_8_seed1/reward.yaml --policy runs/ant_standard_induction_trajectory_action_penalty_8_seed1/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -5.556*ankle_3_vel + 0.6309*ankle_4_vel - 263.7*ankle_3_vel^2 + 102.6*ankle_3_vel*ankle_4_vel - 84.35*ankle_3_vel^2*ankle_4_vel - 15.56*ankle_1 + 0.07548*torso_vz + 0.3531*torso_wx + 0.4688*ankle_1*torso_vz - 13.67*ankle_1*torso_wx + 73.3*torso_vz*torso_wx + 113.7*ankle_1*torso_vz*torso_wx + 39.94*torso_z - 0.01174*torso_z*torso_vz + 0.9939*torso_z*torso_wx + 150*torso_z*torso_vz*torso_wx - 1.756*hip_2 + 148*torso_vx - 10.04*hip_2*torso_vx - 12.28*torso_z*ankle_4_vel + 2.236*torso_qw*hip_4*ankle_4 - 13.8*torso_qw*hip_2*ankle_4 + 23.44*torso_qz*ankle_2_vel*ankle_3_vel + 224.6*torso_qz*ankle_2_vel^2 - 7.72*hip_2*ankle_4*ankle_2_vel - 9.49*hip_2*ankle_3*ankle_2_vel + 78.18*ankle_2_vel^3 - 50.84*ankle_1_vel*ankle_2_vel^2
reward_parameters: 28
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
  policy_file: runs/ant_standard_induction_trajectory_action_penalty_8_seed1/policy.bin
  pooled:
    episodes: 30
    return_mean: 1628.709674
    return_std: 807.3247642
    mean_x_velocity: 1.545803894
    mean_length: 775.7
  std_of_seed_means: 296.3180757
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1887.732847
        return_std: 610.7178239
        mean_x_velocity: 1.59642224
        mean_length: 862.1
        returns: [1970.950912, 2368.967965, 2479.00464, 2510.459743, 1879.120835, 2044.002833, 1093.593325, 2552.677029, 1134.370907, 844.1802774]
        x_velocities: [1.802837838, 1.76228776, 1.846114933, 1.911068587, 1.274611417, 1.418509341, 1.836632639, 1.954896409, 0.4041107106, 1.753152766]
        lengths: [812, 1000, 1000, 1000, 1000, 1000, 450, 1000, 1000, 359]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1784.481894
        return_std: 848.6411108
        mean_x_velocity: 1.461478728
        mean_length: 879.3
        returns: [2417.558375, 372.5734816, 2297.126401, 2467.4764, 796.6559712, 2347.348749, 2491.291221, 421.3298639, 2438.600051, 1794.858424]
        x_velocities: [1.802267481, 0.04152715554, 2.040029494, 1.849453304, 0.02370266777, 1.747600456, 1.896850092, 1.530855538, 1.816284817, 1.866216277]
        lengths: [1000, 1000, 873, 1000, 1000, 1000, 1000, 195, 1000, 725]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1213.914282
        return_std: 773.7820259
        mean_x_velocity: 1.579510713
        mean_length: 585.7
        returns: [361.941083, 1948.329439, 236.9084673, 1300.205089, 351.4600727, 2430.277388, 1536.683166, 1182.151969, 569.2740092, 2221.912133]
        x_velocities: [1.878393469, 1.951935328, 1.628239661, 1.764177252, 1.785791313, 1.827855576, 0.8433537994, 0.5311157132, 1.739946034, 1.844298983]
        lengths: [147, 763, 109, 547, 153, 1000, 1000, 1000, 239, 899]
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
return_ratio: 0.3989366317
learned_return_gap: 39311.15566
correlation:
  pearson: 0.9914071171
  pearson_without_learner: 0.9966568026
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 68999.32072, 1000]
    - [expert_policy_rollouts, 4618.571769, 70137.95616, 1000]
    - [expert_policy_rollouts, 4713.150117, 71486.64641, 1000]
    - [expert_policy_rollouts, 4584.819919, 68899.94319, 1000]
    - [expert_policy_rollouts, 3115.990905, 47410.23204, 1000]
    - [expert_policy_rollouts, 4323.493769, 66346.70671, 1000]
    - [expert_policy_rollouts, 1426.172141, 21742.32138, 344]
    - [expert_policy_rollouts, 4687.118011, 70248.79291, 1000]
    - [expert_policy_rollouts, 4526.001707, 68568.96221, 1000]
    - [expert_policy_rollouts, 4421.071121, 67922.02194, 1000]
    - [expert_policy_rollouts, 4721.75916, 71217.9978, 1000]
    - [expert_policy_rollouts, 4462.975749, 67988.58058, 1000]
    - [expert_policy_rollouts, 4487.33758, 68082.92282, 1000]
    - [expert_policy_rollouts, 4743.405292, 71386.68721, 1000]
    - [expert_policy_rollouts, 1663.398642, 25628.7016, 415]
    - [expert_policy_rollouts, 4503.060514, 68023.40767, 1000]
    - [expert_policy_rollouts, 4874.589955, 73531.64913, 1000]
    - [expert_policy_rollouts, 4596.771937, 69847.61838, 1000]
    - [expert_policy_rollouts, 4438.499485, 68631.31485, 1000]
    - [expert_policy_rollouts, 4386.935092, 66828.66389, 1000]
    - [expert_policy_rollouts, 4715.277705, 71252.1005, 1000]
    - [expert_policy_rollouts, 4710.338422, 71153.44286, 1000]
    - [expert_policy_rollouts, 4475.328624, 67928.95871, 1000]
    - [expert_policy_rollouts, 4564.392425, 69133.08143, 1000]
    - [expert_policy_rollouts, 4239.173107, 64301.30152, 1000]
    - [expert_policy_rollouts, 4559.725431, 69391.53, 1000]
    - [expert_policy_rollouts, 4430.643557, 67725.9396, 1000]
    - [expert_policy_rollouts, 4546.42194, 68680.96103, 1000]
    - [expert_policy_rollouts, 4338.351627, 66497.0413, 1000]
    - [expert_policy_rollouts, 4547.180916, 69252.54052, 1000]
    - [expert_policy_rollouts, 4686.01603, 70937.911, 1000]
    - [expert_policy_rollouts, 4269.014017, 65223.6008, 1000]
    - [expert_policy_rollouts, 4401.10552, 67424.76872, 1000]
    - [expert_policy_rollouts, 4451.760018, 67472.853, 1000]
    - [expert_policy_rollouts, 4457.259455, 67409.85419, 1000]
    - [expert_policy_rollouts, 4158.123039, 64293.46009, 1000]
    - [expert_policy_rollouts, 4537.628368, 68804.03642, 1000]
    - [expert_policy_rollouts, 4385.821469, 67127.92285, 1000]
    - [expert_policy_rollouts, 4428.636578, 67822.18043, 1000]
    - [expert_policy_rollouts, 4426.368508, 67604.78354, 1000]
    - [expert_policy_rollouts, 4567.278251, 69500.80426, 1000]
    - [expert_policy_rollouts, 4564.998239, 69048.23791, 1000]
    - [expert_policy_rollouts, 4654.572562, 70641.13407, 1000]
    - [expert_policy_rollouts, 1063.799356, 16177.77171, 252]
    - [expert_policy_rollouts, 2925.405078, 40175.61695, 1000]
    - [expert_policy_rollouts, 4642.035398, 69713.64961, 1000]
    - [expert_policy_rollouts, 4451.679536, 67681.40674, 1000]
    - [expert_policy_rollouts, 4328.118637, 66141.36663, 1000]
    - [expert_policy_rollouts, 4492.387946, 68183.59531, 1000]
    - [expert_policy_rollouts, 4689.797765, 70699.76806, 1000]
    - [non_expert_demos, 560.291428, 3347.910536, 1000]
    - [non_expert_demos, 851.0480317, 2398.058028, 1000]
    - [non_expert_demos, 295.8808268, 5118.832899, 1000]
    - [non_expert_demos, 841.5335258, 2353.938568, 1000]
    - [non_expert_demos, 851.8970256, 2535.044504, 1000]
    - [non_expert_demos, 852.7809493, 2433.20526, 1000]
    - [non_expert_demos, 451.744037, 4698.511036, 1000]
    - [non_expert_demos, 824.6002671, 2841.005344, 1000]
    - [non_expert_demos, 842.6573053, 2558.088735, 1000]
    - [non_expert_demos, 825.3701471, 2636.427031, 1000]
    - [non_expert_demos, 839.8825528, 2703.029477, 1000]
    - [non_expert_demos, 813.6113791, 2557.381071, 1000]
    - [non_expert_demos, 829.7060302, 2473.022909, 1000]
    - [non_expert_demos, 846.6551972, 2334.232164, 1000]
    - [non_expert_demos, 817.6618984, 2648.639905, 1000]
    - [non_expert_demos, 845.9031692, 2708.581506, 1000]
    - [non_expert_demos, 845.2692949, 2243.42123, 1000]
    - [non_expert_demos, 821.2874739, 2325.425113, 1000]
    - [non_expert_demos, 829.1927565, 2399.077496, 1000]
    - [non_expert_demos, 845.245289, 2390.083739, 1000]
    - [learner_rollouts, 2401.302735, 34749.95499, 1000]
    - [learner_rollouts, 34.50661519, 537.0107675, 21]
    - [learner_rollouts, 209.496283, 3224.125207, 96]
    - [learner_rollouts, 2406.588234, 34837.2839, 1000]
    - [learner_rollouts, 2542.397377, 36378.66473, 1000]
    - [learner_rollouts, 2490.768344, 36256.81975, 1000]
    - [learner_rollouts, 1441.907207, 17543.29216, 1000]
    - [learner_rollouts, 1295.878529, 14433.67438, 1000]
    - [learner_rollouts, 2473.661651, 36162.96216, 1000]
    - [learner_rollouts, 1383.579675, 15876.75231, 1000]
    - [learner_rollouts, 1471.800742, 18295.14368, 1000]
    - [learner_rollouts, 1574.732029, 22486.93991, 653]
    - [learner_rollouts, 2416.11452, 35213.96735, 1000]
    - [learner_rollouts, 2401.886386, 34983.27011, 1000]
    - [learner_rollouts, 2336.069554, 33657.16049, 1000]
    - [learner_rollouts, 2383.910476, 34360.40531, 1000]
    - [learner_rollouts, 2484.013582, 35728.3719, 1000]
    - [learner_rollouts, 2139.766331, 31478.01315, 1000]
    - [learner_rollouts, 2103.12687, 28898.78019, 1000]
    - [learner_rollouts, 2500.104206, 36504.71998, 1000]
    - [learner_rollouts, 1546.984534, 23239.36791, 1000]
    - [learner_rollouts, 2481.573084, 35980.08713, 1000]
    - [learner_rollouts, 620.8493526, 8797.968468, 258]
    - [learner_rollouts, 2507.139618, 36342.13978, 1000]
    - [learner_rollouts, 2343.524838, 34322.44547, 1000]
    - [learner_rollouts, 2380.641994, 35116.79146, 1000]
    - [learner_rollouts, 2415.895715, 35053.35117, 1000]
    - [learner_rollouts, 1042.339355, 17621.62792, 1000]
    - [learner_rollouts, 2374.812293, 34828.29071, 1000]
    - [learner_rollouts, 954.0429564, 5599.796728, 1000]
    - [learner_rollouts, 2172.525541, 32071.30169, 1000]
    - [learner_rollouts, 1388.673132, 14477.01298, 1000]
    - [learner_rollouts, 1941.460956, 28275.02425, 782]
    - [learner_rollouts, 1006.842925, 17447.85508, 1000]
    - [learner_rollouts, 2354.991201, 34331.30239, 1000]
    - [learner_rollouts, 1298.177743, 24131.94826, 1000]
    - [learner_rollouts, 2394.082416, 34851.09419, 1000]
    - [learner_rollouts, 1516.179295, 21980.37205, 652]
    - [learner_rollouts, 2313.654328, 33488.10137, 1000]
    - [learner_rollouts, 2515.807795, 36247.8522, 1000]
    - [learner_rollouts, 29.36056123, 435.6903537, 15]
    - [learner_rollouts, 2592.906002, 37323.92961, 1000]
    - [learner_rollouts, 2226.598342, 32664.51272, 1000]
    - [learner_rollouts, 2496.612349, 36296.17729, 1000]
    - [learner_rollouts, 2605.643555, 37233.17062, 1000]
    - [learner_rollouts, 718.9036893, 13519.27429, 1000]
    - [learner_rollouts, 2367.810861, 34306.2458, 1000]
    - [learner_rollouts, 1167.523246, 11747.46427, 1000]
    - [learner_rollouts, 2424.534754, 35221.6721, 1000]
    - [learner_rollouts, 2555.448147, 36814.53431, 1000]
    - [learner_rollouts, 2389.276407, 34462.69595, 1000]
    - [learner_rollouts, 2564.719611, 36486.16589, 1000]
    - [learner_rollouts, 286.0962183, 4003.119912, 116]
    - [learner_rollouts, 1672.903175, 20738.61036, 1000]
    - [learner_rollouts, 2431.813461, 35393.79605, 1000]
    - [learner_rollouts, 1912.882997, 27818.77671, 794]
    - [learner_rollouts, 2437.978491, 35528.74235, 1000]
    - [learner_rollouts, 2323.838608, 33867.98354, 1000]
    - [learner_rollouts, 2440.75749, 35071.91772, 1000]
    - [learner_rollouts, 2004.230227, 28058.23772, 1000]
    - [learner_rollouts, 385.096688, 6092.041492, 1000]
    - [learner_rollouts, 229.3743986, 14775.08037, 1000]
    - [learner_rollouts, 2317.666942, 34128.48544, 1000]
    - [learner_rollouts, 665.0001391, 9361.096426, 275]
    - [learner_rollouts, 1908.002411, 26253.82665, 1000]
    - [learner_rollouts, 859.3344346, 12224.40929, 340]
    - [learner_rollouts, 2399.07469, 34445.99617, 1000]
    - [learner_rollouts, 871.4330443, 12666.01067, 371]
    - [learner_rollouts, 909.2686371, 7796.309778, 1000]
    - [learner_rollouts, 2309.436398, 33754.83194, 1000]
    - [learner_rollouts, 1652.076025, 23742.24256, 655]
    - [learner_rollouts, 2540.684664, 36495.80039, 1000]
    - [learner_rollouts, 2392.506953, 34909.48932, 1000]
    - [learner_rollouts, 1294.457803, 13619.03211, 1000]
    - [learner_rollouts, 2337.768853, 34668.36977, 1000]
    - [learner_rollouts, 1322.158154, 19389.20955, 566]
    - [learner_rollouts, 1194.321072, 20803.60055, 631]
    - [learner_rollouts, 2515.091313, 36176.45244, 1000]
    - [learner_rollouts, 2515.303824, 36267.63348, 1000]
    - [learner_rollouts, 2601.879064, 37019.05485, 1000]
wasserstein:
  w1: 0.9758326649
  w2: 1.0101586
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 23271
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 58.88203039

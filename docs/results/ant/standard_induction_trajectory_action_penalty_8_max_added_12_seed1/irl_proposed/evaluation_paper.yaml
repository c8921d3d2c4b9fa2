# treward evaluate --reward runs/ant_standard_induction_trajectory_action_penalty_8_max_added_12_seed1/reward.yaml --policy runs/ant_standard_induction_trajectory_action_penalty_8_max_added_12_seed1/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -5.996*ankle_3_vel + 0.6059*ankle_4_vel - 220.7*ankle_3_vel^2 + 83.67*ankle_3_vel*ankle_4_vel - 104.7*ankle_3_vel^2*ankle_4_vel - 20.3*ankle_1 + 0.1032*torso_vz - 0.07071*torso_wx - 0.4934*ankle_1*torso_vz - 14.97*ankle_1*torso_wx + 76.91*torso_vz*torso_wx + 112.6*ankle_1*torso_vz*torso_wx + 30.89*torso_z + 0.09223*torso_z*torso_vz - 0.03318*torso_z*torso_wx + 165.6*torso_z*torso_vz*torso_wx - 1.308*hip_2 + 149.9*torso_vx - 9.68*hip_2*torso_vx - 12.75*torso_z*ankle_4_vel + 6.098*torso_qw*hip_4*ankle_4 - 11.91*torso_qw*hip_2*ankle_4 + 47.65*torso_qz*ankle_2_vel*ankle_3_vel + 169.8*torso_qz*ankle_2_vel^2 - 49.02*hip_2*ankle_4*ankle_2_vel + 24.67*hip_2*ankle_3*ankle_2_vel + 63.38*ankle_2_vel^3 - 14.41*ankle_1_vel*ankle_2_vel^2 + 65.23*torso_qx*hip_1_vel*hip_4_vel - 41.18*torso_qx*torso_wz*hip_1_vel - 65.18*hip_4*ankle_2_vel^2 - 245.8*ankle_4*ankle_2_vel^2
reward_parameters: 32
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
  policy_file: runs/ant_standard_induction_trajectory_action_penalty_8_max_added_12_seed1/policy.bin
  pooled:
    episodes: 5
    return_mean: 1943.269114
    return_std: 465.1886255
    mean_x_velocity: 1.374850384
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 1943.269114
        return_std: 465.1886255
        mean_x_velocity: 1.374850384
        mean_length: 1000
        returns: [2329.843394, 2094.062428, 2170.276856, 1029.030392, 2093.132497]
        x_velocities: [1.725069518, 1.50487211, 1.544523554, 0.6124740957, 1.487312644]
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
return_ratio: 0.4759849143
learned_return_gap: 35006.8255
correlation:
  pearson: 0.9856021502
  pearson_without_learner: 0.9945919439
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 66479.91233, 1000]
    - [expert_policy_rollouts, 4069.085201, 58912.01957, 1000]
    - [expert_policy_rollouts, 4466.268593, 63446.61386, 1000]
    - [expert_policy_rollouts, 4616.9704, 66716.90064, 1000]
    - [expert_policy_rollouts, 4462.268195, 63247.71902, 1000]
    - [expert_policy_rollouts, 4257.440553, 61550.45864, 1000]
    - [expert_policy_rollouts, 4619.037987, 66159.06394, 1000]
    - [expert_policy_rollouts, 4612.49619, 65917.19386, 1000]
    - [expert_policy_rollouts, 4530.145487, 64977.82637, 1000]
    - [expert_policy_rollouts, 4289.379547, 61611.52859, 1000]
    - [expert_policy_rollouts, 4484.455314, 64326.36295, 1000]
    - [expert_policy_rollouts, 4718.360772, 67237.76664, 1000]
    - [expert_policy_rollouts, 1652.869029, 17721.03125, 1000]
    - [expert_policy_rollouts, 4364.07619, 62834.81545, 1000]
    - [expert_policy_rollouts, 4312.233515, 62659.39442, 1000]
    - [expert_policy_rollouts, 4344.440161, 62350.29148, 1000]
    - [expert_policy_rollouts, 4411.372583, 63546.40306, 1000]
    - [expert_policy_rollouts, 4643.455105, 66225.6042, 1000]
    - [expert_policy_rollouts, 4459.851667, 64007.51975, 1000]
    - [expert_policy_rollouts, 4601.949527, 64913.19371, 1000]
    - [expert_policy_rollouts, 4441.343103, 62811.12568, 1000]
    - [expert_policy_rollouts, 1277.101644, 10045.57295, 1000]
    - [expert_policy_rollouts, 4156.022265, 60316.83988, 1000]
    - [expert_policy_rollouts, 3389.34695, 44449.65359, 1000]
    - [expert_policy_rollouts, 4432.937146, 63767.49002, 1000]
    - [expert_policy_rollouts, 4652.391334, 65984.89802, 1000]
    - [expert_policy_rollouts, 1010.821529, 6791.445585, 1000]
    - [expert_policy_rollouts, 4433.250959, 63328.56039, 1000]
    - [expert_policy_rollouts, 4094.084297, 58881.77435, 1000]
    - [expert_policy_rollouts, 444.3483421, 9174.991211, 1000]
    - [expert_policy_rollouts, 4540.199873, 65008.08824, 1000]
    - [expert_policy_rollouts, 4416.78171, 62873.48926, 1000]
    - [expert_policy_rollouts, 4461.865316, 64128.42304, 1000]
    - [expert_policy_rollouts, 4540.590248, 64692.0775, 1000]
    - [expert_policy_rollouts, 4449.174856, 64463.07249, 1000]
    - [expert_policy_rollouts, 4448.870466, 63803.64408, 1000]
    - [expert_policy_rollouts, 4274.71491, 61468.97487, 1000]
    - [expert_policy_rollouts, 4430.16955, 63588.10631, 1000]
    - [expert_policy_rollouts, 4200.811188, 60361.34112, 1000]
    - [expert_policy_rollouts, 4451.323994, 63964.56004, 1000]
    - [expert_policy_rollouts, 4276.818287, 61897.12728, 1000]
    - [expert_policy_rollouts, 4401.359936, 63047.20823, 1000]
    - [expert_policy_rollouts, 4199.009764, 60854.22576, 1000]
    - [expert_policy_rollouts, 4623.23815, 65913.297, 1000]
    - [expert_policy_rollouts, 4536.825867, 64905.4069, 1000]
    - [expert_policy_rollouts, 4462.352222, 63801.47214, 1000]
    - [expert_policy_rollouts, 4524.842645, 64130.01116, 1000]
    - [expert_policy_rollouts, 4264.799302, 60694.67415, 1000]
    - [expert_policy_rollouts, 2949.879662, 37818.33406, 1000]
    - [expert_policy_rollouts, 4414.216822, 63552.53418, 1000]
    - [non_expert_demos, 560.291428, -1844.002796, 1000]
    - [non_expert_demos, 851.0480317, -4313.517316, 1000]
    - [non_expert_demos, 295.8808268, -910.5915538, 1000]
    - [non_expert_demos, 841.5335258, -4359.091518, 1000]
    - [non_expert_demos, 851.8970256, -4199.960922, 1000]
    - [non_expert_demos, 852.7809493, -4266.691262, 1000]
    - [non_expert_demos, 451.744037, -1133.289277, 1000]
    - [non_expert_demos, 824.6002671, -3917.586515, 1000]
    - [non_expert_demos, 842.6573053, -4255.173038, 1000]
    - [non_expert_demos, 825.3701471, -4024.213171, 1000]
    - [non_expert_demos, 839.8825528, -3942.816248, 1000]
    - [non_expert_demos, 813.6113791, -4114.314757, 1000]
    - [non_expert_demos, 829.7060302, -4172.990829, 1000]
    - [non_expert_demos, 846.6551972, -4363.462901, 1000]
    - [non_expert_demos, 817.6618984, -4191.525256, 1000]
    - [non_expert_demos, 845.9031692, -3967.735932, 1000]
    - [non_expert_demos, 845.2692949, -4541.250315, 1000]
    - [non_expert_demos, 821.2874739, -4479.435439, 1000]
    - [non_expert_demos, 829.1927565, -4269.256005, 1000]
    - [non_expert_demos, 845.245289, -4252.97883, 1000]
    - [learner_rollouts, 2211.335145, 27255.90413, 1000]
    - [learner_rollouts, 2379.343748, 28673.40657, 1000]
    - [learner_rollouts, 2305.421143, 28098.55686, 1000]
    - [learner_rollouts, 2181.198764, 26905.19425, 1000]
    - [learner_rollouts, 2283.564205, 28100.89621, 1000]
    - [learner_rollouts, 551.2084802, 181.9340983, 1000]
    - [learner_rollouts, 1775.707818, 19443.4574, 1000]
    - [learner_rollouts, 1578.119691, 19334.26533, 1000]
    - [learner_rollouts, 2274.331004, 28163.60902, 1000]
    - [learner_rollouts, 2244.541213, 27965.79322, 1000]
    - [learner_rollouts, 2053.173101, 25327.26732, 1000]
    - [learner_rollouts, 2210.001887, 27379.22989, 1000]
    - [learner_rollouts, 1913.560482, 24398.70776, 1000]
    - [learner_rollouts, 2212.822408, 26965.47146, 1000]
    - [learner_rollouts, 711.5933304, 1293.261589, 1000]
    - [learner_rollouts, 2335.120798, 28612.25671, 1000]
    - [learner_rollouts, 2162.835716, 26411.19386, 1000]
    - [learner_rollouts, 770.7132741, 1432.658326, 1000]
    - [learner_rollouts, 2289.145202, 28010.30804, 1000]
    - [learner_rollouts, 729.9865114, 12112.32569, 1000]
    - [learner_rollouts, 2193.11716, 26810.40842, 1000]
    - [learner_rollouts, 2430.347002, 30361.41983, 1000]
    - [learner_rollouts, 2219.799989, 27998.07187, 1000]
    - [learner_rollouts, 2173.30295, 27042.94295, 1000]
    - [learner_rollouts, -78.25267085, 1309.601428, 1000]
    - [learner_rollouts, 1937.701992, 23452.37262, 1000]
    - [learner_rollouts, 1379.976589, 17698.90313, 1000]
    - [learner_rollouts, 2304.956821, 28671.0874, 1000]
    - [learner_rollouts, 2274.546497, 27850.14108, 1000]
    - [learner_rollouts, 2255.96941, 27989.08782, 1000]
    - [learner_rollouts, 2130.756204, 26376.91114, 1000]
    - [learner_rollouts, 1365.119222, 12376.43676, 1000]
    - [learner_rollouts, -341.3719103, 1482.243876, 1000]
    - [learner_rollouts, 2224.696066, 27396.59549, 1000]
    - [learner_rollouts, 2259.239464, 27764.89193, 1000]
    - [learner_rollouts, 834.8040706, 9768.924913, 1000]
    - [learner_rollouts, 2278.780621, 27814.97543, 1000]
    - [learner_rollouts, 1234.192107, 10744.70777, 1000]
    - [learner_rollouts, 2059.152997, 25097.06468, 1000]
    - [learner_rollouts, 2216.661537, 27252.05576, 1000]
    - [learner_rollouts, 2237.569514, 27348.22245, 1000]
    - [learner_rollouts, 2165.126367, 26791.08817, 1000]
    - [learner_rollouts, 2171.511132, 26674.99162, 1000]
    - [learner_rollouts, 1146.821476, 11724.51013, 1000]
    - [learner_rollouts, 2212.622769, 27148.13207, 1000]
    - [learner_rollouts, 2265.434469, 27340.66401, 1000]
    - [learner_rollouts, 2257.254881, 28041.09541, 1000]
    - [learner_rollouts, 2331.546767, 29026.18332, 1000]
    - [learner_rollouts, 2263.07081, 27927.77918, 1000]
    - [learner_rollouts, 2220.960846, 27327.82766, 1000]
    - [learner_rollouts, 2105.240544, 26126.81402, 1000]
    - [learner_rollouts, 2195.381822, 27183.62369, 1000]
    - [learner_rollouts, 2301.213788, 28956.38384, 1000]
    - [learner_rollouts, 2076.482789, 26112.86791, 1000]
    - [learner_rollouts, 486.9146068, 10240.61291, 1000]
    - [learner_rollouts, -29.33028543, 317.8908493, 1000]
    - [learner_rollouts, 1865.549873, 21541.14785, 1000]
    - [learner_rollouts, 2220.675431, 27456.88958, 1000]
    - [learner_rollouts, 1733.78624, 19698.2072, 1000]
    - [learner_rollouts, 377.3661767, 8448.983608, 1000]
    - [learner_rollouts, 2241.272731, 27749.712, 1000]
    - [learner_rollouts, 1671.19793, 22223.54149, 1000]
    - [learner_rollouts, 2160.165792, 26884.58488, 1000]
    - [learner_rollouts, 2206.027356, 27003.47229, 1000]
    - [learner_rollouts, 743.5715205, 7369.366248, 1000]
    - [learner_rollouts, 2155.979011, 26765.72173, 1000]
    - [learner_rollouts, 1279.283259, 10816.75134, 1000]
    - [learner_rollouts, 2127.001104, 26673.02903, 1000]
    - [learner_rollouts, 2253.037958, 28296.45988, 1000]
    - [learner_rollouts, 2157.15965, 27149.96357, 1000]
    - [learner_rollouts, 1564.181119, 17733.6175, 1000]
    - [learner_rollouts, 1694.74937, 20752.65094, 1000]
    - [learner_rollouts, 1771.486786, 22947.96016, 1000]
    - [learner_rollouts, 1363.043827, 18074.15229, 1000]
    - [learner_rollouts, 2243.441194, 27559.53619, 1000]
    - [learner_rollouts, 597.3477706, 1111.11823, 1000]
    - [learner_rollouts, 710.2416222, 2221.710804, 1000]
    - [learner_rollouts, 505.6248999, 1150.242682, 1000]
    - [learner_rollouts, 2271.983104, 27549.80676, 1000]
    - [learner_rollouts, 2211.295262, 27093.52598, 1000]
wasserstein:
  w1: 1.050477195
  w2: 1.076259065
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 30.23315083

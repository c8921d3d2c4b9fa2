# treward evaluate --reward runs/ant_standard_induction_trajectory_action_penalty_16/reward.yaml --policy runs/ant_standard_induction_trajectory_action_penalty_16/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -4.759*ankle_3_vel + 0.5333*ankle_4_vel - 81.04*ankle_3_vel^2 + 107.6*ankle_3_vel*ankle_4_vel - 130.6*ankle_3_vel^2*ankle_4_vel - 6.903*ankle_1 + 0.1053*torso_vz + 0.2593*torso_wx + 8.907*ankle_1*torso_vz + 5.522*ankle_1*torso_wx + 134.5*torso_vz*torso_wx + 386.1*ankle_1*torso_vz*torso_wx + 64.48*torso_z + 0.1443*torso_z*torso_vz + 0.4874*torso_z*torso_wx + 375.9*torso_z*torso_vz*torso_wx - 1.539*hip_2 + 162*torso_vx - 8.034*hip_2*torso_vx - 12.3*torso_z*ankle_4_vel + 42.4*torso_qz*hip_1_vel*ankle_2_vel - 8.285*torso_qz*ankle_2_vel*ankle_3_vel - 1.325*torso_qw*hip_2*ankle_4 + 0.8935*torso_qw*hip_4*ankle_4 - 12.26*hip_4*ankle_4^2 - 0.5138*torso_qw*ankle_3*hip_4 + 3.069*torso_qw*hip_2*ankle_3 + 10.41*hip_2*ankle_4^2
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
  policy_file: runs/ant_standard_induction_trajectory_action_penalty_16/policy.bin
  pooled:
    episodes: 5
    return_mean: 1061.842094
    return_std: 149.1704761
    mean_x_velocity: 0.3383541997
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 1061.842094
        return_std: 149.1704761
        mean_x_velocity: 0.3383541997
        mean_length: 1000
        returns: [1218.165512, 1150.20712, 849.76102, 916.1093472, 1174.967469]
        x_velocities: [0.5410804247, 0.4610458838, 0.06674194966, 0.1465293211, 0.4763734193]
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
return_ratio: 0.260087918
learned_return_gap: 50422.68154
correlation:
  pearson: 0.9746825733
  pearson_without_learner: 0.9971863131
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 89787.99035, 1000]
    - [expert_policy_rollouts, 4069.085201, 82056.25426, 1000]
    - [expert_policy_rollouts, 4466.268593, 85796.21063, 1000]
    - [expert_policy_rollouts, 4616.9704, 90457.83289, 1000]
    - [expert_policy_rollouts, 4462.268195, 85971.28084, 1000]
    - [expert_policy_rollouts, 4257.440553, 84370.89206, 1000]
    - [expert_policy_rollouts, 4619.037987, 89574.46217, 1000]
    - [expert_policy_rollouts, 4612.49619, 89479.03279, 1000]
    - [expert_policy_rollouts, 4530.145487, 88323.13154, 1000]
    - [expert_policy_rollouts, 4289.379547, 84785.29096, 1000]
    - [expert_policy_rollouts, 4484.455314, 87087.58464, 1000]
    - [expert_policy_rollouts, 4718.360772, 90249.57125, 1000]
    - [expert_policy_rollouts, 1652.869029, 31847.42901, 1000]
    - [expert_policy_rollouts, 4364.07619, 86350.92242, 1000]
    - [expert_policy_rollouts, 4312.233515, 86198.22129, 1000]
    - [expert_policy_rollouts, 4344.440161, 85291.61307, 1000]
    - [expert_policy_rollouts, 4411.372583, 86927.82406, 1000]
    - [expert_policy_rollouts, 4643.455105, 89490.28839, 1000]
    - [expert_policy_rollouts, 4459.851667, 87113.78669, 1000]
    - [expert_policy_rollouts, 4601.949527, 87356.70497, 1000]
    - [expert_policy_rollouts, 4441.343103, 84819.75131, 1000]
    - [expert_policy_rollouts, 1277.101644, 22298.80416, 1000]
    - [expert_policy_rollouts, 4156.022265, 83258.19383, 1000]
    - [expert_policy_rollouts, 3389.34695, 65378.83633, 1000]
    - [expert_policy_rollouts, 4432.937146, 86738.54097, 1000]
    - [expert_policy_rollouts, 4652.391334, 88890.61154, 1000]
    - [expert_policy_rollouts, 1010.821529, 19259.47463, 1000]
    - [expert_policy_rollouts, 4433.250959, 86046.3405, 1000]
    - [expert_policy_rollouts, 4094.084297, 81588.05005, 1000]
    - [expert_policy_rollouts, 444.3483421, 23797.27449, 1000]
    - [expert_policy_rollouts, 4540.199873, 88331.16819, 1000]
    - [expert_policy_rollouts, 4416.78171, 85140.19969, 1000]
    - [expert_policy_rollouts, 4461.865316, 87259.22746, 1000]
    - [expert_policy_rollouts, 4540.590248, 88078.39684, 1000]
    - [expert_policy_rollouts, 4449.174856, 87466.76297, 1000]
    - [expert_policy_rollouts, 4448.870466, 86943.77131, 1000]
    - [expert_policy_rollouts, 4274.71491, 84389.1853, 1000]
    - [expert_policy_rollouts, 4430.16955, 86764.13634, 1000]
    - [expert_policy_rollouts, 4200.811188, 82758.1492, 1000]
    - [expert_policy_rollouts, 4451.323994, 87180.86166, 1000]
    - [expert_policy_rollouts, 4276.818287, 85278.09579, 1000]
    - [expert_policy_rollouts, 4401.359936, 85624.09192, 1000]
    - [expert_policy_rollouts, 4199.009764, 83301.26196, 1000]
    - [expert_policy_rollouts, 4623.23815, 88893.67935, 1000]
    - [expert_policy_rollouts, 4536.825867, 88067.29805, 1000]
    - [expert_policy_rollouts, 4462.352222, 86561.10772, 1000]
    - [expert_policy_rollouts, 4524.842645, 86451.16287, 1000]
    - [expert_policy_rollouts, 4264.799302, 83626.32319, 1000]
    - [expert_policy_rollouts, 2949.879662, 56615.34752, 1000]
    - [expert_policy_rollouts, 4414.216822, 86791.06376, 1000]
    - [non_expert_demos, 560.291428, 20031.63196, 1000]
    - [non_expert_demos, 851.0480317, 24152.56292, 1000]
    - [non_expert_demos, 295.8808268, 20772.27161, 1000]
    - [non_expert_demos, 841.5335258, 24089.0097, 1000]
    - [non_expert_demos, 851.8970256, 24241.24393, 1000]
    - [non_expert_demos, 852.7809493, 24229.14346, 1000]
    - [non_expert_demos, 451.744037, 20733.22182, 1000]
    - [non_expert_demos, 824.6002671, 24289.40686, 1000]
    - [non_expert_demos, 842.6573053, 24293.33415, 1000]
    - [non_expert_demos, 825.3701471, 24234.58216, 1000]
    - [non_expert_demos, 839.8825528, 24304.86866, 1000]
    - [non_expert_demos, 813.6113791, 24188.99206, 1000]
    - [non_expert_demos, 829.7060302, 24139.51951, 1000]
    - [non_expert_demos, 846.6551972, 24092.85873, 1000]
    - [non_expert_demos, 817.6618984, 24188.71036, 1000]
    - [non_expert_demos, 845.9031692, 24333.72875, 1000]
    - [non_expert_demos, 845.2692949, 24049.63546, 1000]
    - [non_expert_demos, 821.2874739, 24013.17348, 1000]
    - [non_expert_demos, 829.1927565, 24011.5326, 1000]
    - [non_expert_demos, 845.245289, 24046.41661, 1000]
    - [learner_rollouts, 863.8656563, 17413.29902, 1000]
    - [learner_rollouts, 1201.862675, 38135.09435, 1000]
    - [learner_rollouts, 1128.192785, 38587.44262, 1000]
    - [learner_rollouts, 1049.620286, 26307.25943, 1000]
    - [learner_rollouts, 898.2675839, 14926.80731, 1000]
    - [learner_rollouts, 869.4875638, 30261.68693, 1000]
    - [learner_rollouts, 1056.739089, 29246.52682, 1000]
    - [learner_rollouts, 1193.823507, 40838.60276, 1000]
    - [learner_rollouts, 917.4628438, 20585.44273, 1000]
    - [learner_rollouts, 1212.281593, 40687.30991, 1000]
    - [learner_rollouts, 1211.040249, 42452.90538, 1000]
    - [learner_rollouts, 902.0222059, 29411.42949, 1000]
    - [learner_rollouts, 1096.882737, 36783.21505, 1000]
    - [learner_rollouts, 852.5504679, 12476.4031, 1000]
    - [learner_rollouts, 918.8313524, 21979.0205, 1000]
    - [learner_rollouts, 1258.843244, 40446.71682, 1000]
    - [learner_rollouts, 1104.495015, 31619.55632, 1000]
    - [learner_rollouts, 822.9465387, 12288.14295, 1000]
    - [learner_rollouts, 1043.164169, 35790.47427, 1000]
    - [learner_rollouts, 1186.133419, 41267.05591, 1000]
    - [learner_rollouts, 1127.127542, 41387.07568, 1000]
    - [learner_rollouts, 1101.461427, 36676.94683, 1000]
    - [learner_rollouts, 1137.938792, 33168.25635, 1000]
    - [learner_rollouts, 842.0501326, 10224.8431, 1000]
    - [learner_rollouts, 838.4633103, 9988.166056, 1000]
    - [learner_rollouts, 810.9842791, 10688.68921, 1000]
    - [learner_rollouts, 925.7265916, 30202.4734, 1000]
    - [learner_rollouts, 1169.660132, 37780.14376, 1000]
    - [learner_rollouts, 1220.0839, 40988.31682, 1000]
    - [learner_rollouts, 1199.085994, 37176.07925, 1000]
    - [learner_rollouts, 964.4360219, 25522.97619, 1000]
    - [learner_rollouts, 1143.41609, 39069.71492, 1000]
    - [learner_rollouts, 948.4479795, 31199.11553, 1000]
    - [learner_rollouts, 943.8998923, 18940.55885, 1000]
    - [learner_rollouts, 857.5263882, 18934.23946, 1000]
    - [learner_rollouts, 894.3015426, 29177.59901, 1000]
    - [learner_rollouts, 986.4660917, 20568.16961, 1000]
    - [learner_rollouts, 888.8962434, 19181.57129, 1000]
    - [learner_rollouts, 829.2842481, 16975.15083, 1000]
    - [learner_rollouts, 826.3183386, 15536.63787, 1000]
    - [learner_rollouts, 934.5483303, 20014.58653, 1000]
    - [learner_rollouts, 1283.342325, 42572.93714, 1000]
    - [learner_rollouts, 880.2472271, 12192.12661, 1000]
    - [learner_rollouts, 918.2213253, 18675.81632, 1000]
    - [learner_rollouts, 830.656184, 14695.91156, 1000]
    - [learner_rollouts, 1234.734122, 39842.87588, 1000]
    - [learner_rollouts, 934.7876473, 22982.72213, 1000]
    - [learner_rollouts, 1114.37668, 35486.94788, 1000]
    - [learner_rollouts, 876.7130396, 15156.60338, 1000]
    - [learner_rollouts, 1102.692127, 42179.1165, 1000]
    - [learner_rollouts, 832.9030776, 11584.61268, 1000]
    - [learner_rollouts, 1010.731521, 26853.04865, 1000]
    - [learner_rollouts, 1152.300498, 41539.06048, 1000]
    - [learner_rollouts, 842.645391, 11540.36025, 1000]
    - [learner_rollouts, 1142.354974, 39212.7111, 1000]
    - [learner_rollouts, 875.2428779, 12681.64913, 1000]
    - [learner_rollouts, 954.7644433, 25116.3832, 1000]
    - [learner_rollouts, 1024.893765, 22068.66274, 1000]
    - [learner_rollouts, 876.4272432, 15014.82042, 1000]
    - [learner_rollouts, 934.2461394, 17314.71562, 1000]
    - [learner_rollouts, 1167.544011, 39885.98895, 1000]
    - [learner_rollouts, 1182.534877, 42587.60074, 1000]
    - [learner_rollouts, 853.9640345, 12856.12376, 1000]
    - [learner_rollouts, 782.1542874, 8347.191438, 1000]
    - [learner_rollouts, 1197.17339, 38686.27419, 1000]
    - [learner_rollouts, 877.6642735, 15893.04098, 1000]
    - [learner_rollouts, 1018.069009, 22579.36468, 1000]
    - [learner_rollouts, 970.8509999, 26850.9712, 1000]
    - [learner_rollouts, 992.9382931, 26354.16264, 1000]
    - [learner_rollouts, 1140.083583, 39547.19844, 1000]
    - [learner_rollouts, 980.4792739, 22994.25835, 1000]
    - [learner_rollouts, 1034.032824, 25114.69274, 1000]
    - [learner_rollouts, 982.8767938, 27044.20987, 1000]
    - [learner_rollouts, 1148.043484, 32925.32599, 1000]
    - [learner_rollouts, 1090.198253, 30835.17239, 1000]
    - [learner_rollouts, 1096.119551, 31610.89316, 1000]
    - [learner_rollouts, 823.2752608, 16210.14409, 1000]
    - [learner_rollouts, 1093.453352, 37655.40175, 1000]
    - [learner_rollouts, 850.1459901, 14732.18165, 1000]
    - [learner_rollouts, 1161.376804, 38635.08691, 1000]
wasserstein:
  w1: 1.475456057
  w2: 1.502278125
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 45.7420834

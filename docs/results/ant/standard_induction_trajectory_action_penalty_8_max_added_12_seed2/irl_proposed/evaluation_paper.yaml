# treward evaluate --reward runs/ant_standard_induction_trajectory_action_penalty_8_max_added_12_seed2/reward.yaml --policy runs/ant_standard_induction_trajectory_action_penalty_8_max_added_12_seed2/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -3.71*ankle_3_vel + 0.5217*ankle_4_vel - 196.4*ankle_3_vel^2 + 52.63*ankle_3_vel*ankle_4_vel - 68.66*ankle_3_vel^2*ankle_4_vel - 7.89*ankle_1 + 0.1212*torso_vz - 0.2249*torso_wx + 9.009*ankle_1*torso_vz + 2.199*ankle_1*torso_wx + 134*torso_vz*torso_wx + 375.3*ankle_1*torso_vz*torso_wx + 92.53*torso_z + 0.143*torso_z*torso_vz - 0.6865*torso_z*torso_wx + 368*torso_z*torso_vz*torso_wx - 1.441*hip_2 + 160.1*torso_vx - 8.264*hip_2*torso_vx - 12.75*torso_z*ankle_4_vel - 2.126*torso_qw*hip_2*ankle_4 + 1.866*torso_qw*hip_2*ankle_3 + 1.135*torso_qw*hip_4*ankle_4 - 2.021*hip_4*ankle_4^2 + 4.701*torso_qw*hip_2*ankle_2 + 1.907*hip_2*ankle_4^2 + 1.773*torso_qw*ankle_3*hip_4 - 3.444*torso_qw*ankle_2*hip_4 + 142.6*torso_qz*ankle_2_vel^2 - 110.5*torso_qz*torso_vz*ankle_2_vel - 4.757*torso_qw*ankle_1*hip_2 + 2.242*torso_qw*ankle_1*hip_4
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
  policy_file: runs/ant_standard_induction_trajectory_action_penalty_8_max_added_12_seed2/policy.bin
  pooled:
    episodes: 5
    return_mean: 927.3543573
    return_std: 236.1654821
    mean_x_velocity: 0.4709251956
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 927.3543573
        return_std: 236.1654821
        mean_x_velocity: 0.4709251956
        mean_length: 1000
        returns: [1028.760045, 530.6276286, 1047.168187, 1216.898349, 813.3175775]
        x_velocities: [0.5479941959, 0.0420986723, 0.6310570671, 0.7239473753, 0.4095286672]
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
return_ratio: 0.2271464519
learned_return_gap: 52231.63573
correlation:
  pearson: 0.9745728584
  pearson_without_learner: 0.9956756128
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 99486.85589, 1000]
    - [expert_policy_rollouts, 4069.085201, 92017.30291, 1000]
    - [expert_policy_rollouts, 4466.268593, 95363.65245, 1000]
    - [expert_policy_rollouts, 4616.9704, 100246.6097, 1000]
    - [expert_policy_rollouts, 4462.268195, 95722.42634, 1000]
    - [expert_policy_rollouts, 4257.440553, 94105.83094, 1000]
    - [expert_policy_rollouts, 4619.037987, 99189.04101, 1000]
    - [expert_policy_rollouts, 4612.49619, 99158.16489, 1000]
    - [expert_policy_rollouts, 4530.145487, 97930.76977, 1000]
    - [expert_policy_rollouts, 4289.379547, 94457.2313, 1000]
    - [expert_policy_rollouts, 4484.455314, 96744.84605, 1000]
    - [expert_policy_rollouts, 4718.360772, 99909.48032, 1000]
    - [expert_policy_rollouts, 1652.869029, 38315.72512, 1000]
    - [expert_policy_rollouts, 4364.07619, 96088.60289, 1000]
    - [expert_policy_rollouts, 4312.233515, 95952.48281, 1000]
    - [expert_policy_rollouts, 4344.440161, 95234.70807, 1000]
    - [expert_policy_rollouts, 4411.372583, 96604.70108, 1000]
    - [expert_policy_rollouts, 4643.455105, 99200.31179, 1000]
    - [expert_policy_rollouts, 4459.851667, 96993.69051, 1000]
    - [expert_policy_rollouts, 4601.949527, 96981.79307, 1000]
    - [expert_policy_rollouts, 4441.343103, 94392.31295, 1000]
    - [expert_policy_rollouts, 1277.101644, 28106.57174, 1000]
    - [expert_policy_rollouts, 4156.022265, 92953.74345, 1000]
    - [expert_policy_rollouts, 3389.34695, 73456.75608, 1000]
    - [expert_policy_rollouts, 4432.937146, 96410.28113, 1000]
    - [expert_policy_rollouts, 4652.391334, 98425.43536, 1000]
    - [expert_policy_rollouts, 1010.821529, 24348.90494, 1000]
    - [expert_policy_rollouts, 4433.250959, 95770.00017, 1000]
    - [expert_policy_rollouts, 4094.084297, 91483.21986, 1000]
    - [expert_policy_rollouts, 444.3483421, 31875.61716, 1000]
    - [expert_policy_rollouts, 4540.199873, 98070.35717, 1000]
    - [expert_policy_rollouts, 4416.78171, 94909.6318, 1000]
    - [expert_policy_rollouts, 4461.865316, 97002.90641, 1000]
    - [expert_policy_rollouts, 4540.590248, 97787.32968, 1000]
    - [expert_policy_rollouts, 4449.174856, 97168.90256, 1000]
    - [expert_policy_rollouts, 4448.870466, 96709.01903, 1000]
    - [expert_policy_rollouts, 4274.71491, 94144.72181, 1000]
    - [expert_policy_rollouts, 4430.16955, 96632.46159, 1000]
    - [expert_policy_rollouts, 4200.811188, 92531.56333, 1000]
    - [expert_policy_rollouts, 4451.323994, 97048.81171, 1000]
    - [expert_policy_rollouts, 4276.818287, 95050.86499, 1000]
    - [expert_policy_rollouts, 4401.359936, 95286.43871, 1000]
    - [expert_policy_rollouts, 4199.009764, 92806.73987, 1000]
    - [expert_policy_rollouts, 4623.23815, 98473.51597, 1000]
    - [expert_policy_rollouts, 4536.825867, 97641.4445, 1000]
    - [expert_policy_rollouts, 4462.352222, 96199.66282, 1000]
    - [expert_policy_rollouts, 4524.842645, 96158.27585, 1000]
    - [expert_policy_rollouts, 4264.799302, 93329.03887, 1000]
    - [expert_policy_rollouts, 2949.879662, 64246.34666, 1000]
    - [expert_policy_rollouts, 4414.216822, 96452.78083, 1000]
    - [non_expert_demos, 560.291428, 30221.92996, 1000]
    - [non_expert_demos, 851.0480317, 29707.12329, 1000]
    - [non_expert_demos, 295.8808268, 30734.13845, 1000]
    - [non_expert_demos, 841.5335258, 29651.75223, 1000]
    - [non_expert_demos, 851.8970256, 29831.47619, 1000]
    - [non_expert_demos, 852.7809493, 29759.6702, 1000]
    - [non_expert_demos, 451.744037, 30588.71689, 1000]
    - [non_expert_demos, 824.6002671, 30084.92764, 1000]
    - [non_expert_demos, 842.6573053, 29864.50051, 1000]
    - [non_expert_demos, 825.3701471, 29930.32579, 1000]
    - [non_expert_demos, 839.8825528, 30012.73009, 1000]
    - [non_expert_demos, 813.6113791, 29878.77454, 1000]
    - [non_expert_demos, 829.7060302, 29813.39939, 1000]
    - [non_expert_demos, 846.6551972, 29662.17939, 1000]
    - [non_expert_demos, 817.6618984, 29976.57112, 1000]
    - [non_expert_demos, 845.9031692, 30002.33227, 1000]
    - [non_expert_demos, 845.2692949, 29585.30241, 1000]
    - [non_expert_demos, 821.2874739, 29658.42804, 1000]
    - [non_expert_demos, 829.1927565, 29683.46189, 1000]
    - [non_expert_demos, 845.245289, 29680.20502, 1000]
    - [learner_rollouts, 763.1472252, 25220.09747, 1000]
    - [learner_rollouts, 840.764809, 26690.96781, 1000]
    - [learner_rollouts, 507.6054079, 19923.55432, 1000]
    - [learner_rollouts, 677.7643477, 29457.58855, 1000]
    - [learner_rollouts, 723.1106606, 24837.78791, 1000]
    - [learner_rollouts, 1095.492256, 47372.70589, 1000]
    - [learner_rollouts, 1349.887515, 51266.43067, 1000]
    - [learner_rollouts, 1084.954034, 43929.42712, 1000]
    - [learner_rollouts, 687.2609555, 18379.0278, 1000]
    - [learner_rollouts, 1279.775906, 50518.16627, 1000]
    - [learner_rollouts, 992.1049626, 40491.05892, 1000]
    - [learner_rollouts, 739.5568271, 24834.03794, 1000]
    - [learner_rollouts, 1036.018273, 47146.19351, 1000]
    - [learner_rollouts, 640.4836196, 31154.02971, 1000]
    - [learner_rollouts, 1152.843498, 46223.08253, 1000]
    - [learner_rollouts, 603.6655544, 43936.08185, 1000]
    - [learner_rollouts, 1302.559179, 51607.16492, 1000]
    - [learner_rollouts, 757.3375942, 20655.86529, 1000]
    - [learner_rollouts, 1342.014585, 52576.67118, 1000]
    - [learner_rollouts, 1190.928172, 49624.63176, 1000]
    - [learner_rollouts, 1023.769877, 41568.6595, 1000]
    - [learner_rollouts, 536.4478904, 21860.43938, 1000]
    - [learner_rollouts, 765.8897506, 22306.20508, 1000]
    - [learner_rollouts, 1110.869552, 47706.8873, 1000]
    - [learner_rollouts, 924.406041, 36188.09408, 1000]
    - [learner_rollouts, 983.4727431, 32947.9955, 1000]
    - [learner_rollouts, 870.406368, 35791.7778, 1000]
    - [learner_rollouts, 1295.183665, 51384.24334, 1000]
    - [learner_rollouts, 478.6539195, 19065.61829, 1000]
    - [learner_rollouts, 1159.78443, 48702.58666, 1000]
    - [learner_rollouts, 1148.225486, 48250.10303, 1000]
    - [learner_rollouts, 624.0592993, 18859.62665, 1000]
    - [learner_rollouts, 1149.252751, 49707.96463, 1000]
    - [learner_rollouts, 1267.413288, 50856.01685, 1000]
    - [learner_rollouts, 1191.677253, 49547.94981, 1000]
    - [learner_rollouts, 370.2474989, 16283.18501, 1000]
    - [learner_rollouts, 757.6348279, 36043.89265, 1000]
    - [learner_rollouts, 662.21022, 41483.42991, 1000]
    - [learner_rollouts, 1263.530435, 48963.20479, 1000]
    - [learner_rollouts, 1245.183653, 50155.22334, 1000]
    - [learner_rollouts, 867.0944198, 34493.45561, 1000]
    - [learner_rollouts, 1178.789694, 49528.19377, 1000]
    - [learner_rollouts, 549.0858612, 26494.02085, 1000]
    - [learner_rollouts, 583.0582806, 17289.97404, 1000]
    - [learner_rollouts, 1040.204484, 40661.0305, 1000]
    - [learner_rollouts, 815.1638632, 38051.76865, 1000]
    - [learner_rollouts, 725.4130913, 21774.97192, 1000]
    - [learner_rollouts, 1126.203185, 48222.44402, 1000]
    - [learner_rollouts, 756.5335898, 25966.50964, 1000]
    - [learner_rollouts, 1229.871645, 51262.61406, 1000]
    - [learner_rollouts, 656.3040069, 39213.62814, 1000]
    - [learner_rollouts, 1298.779132, 51239.22651, 1000]
    - [learner_rollouts, 1318.04276, 51028.15173, 1000]
    - [learner_rollouts, 764.3601863, 43432.12159, 1000]
    - [learner_rollouts, 1320.699435, 51214.34189, 1000]
    - [learner_rollouts, 986.2818963, 46725.96417, 1000]
    - [learner_rollouts, 1141.549377, 48101.23245, 1000]
    - [learner_rollouts, 569.4145011, 15809.47449, 1000]
    - [learner_rollouts, 1232.384131, 50217.35791, 1000]
    - [learner_rollouts, 943.684142, 39171.01788, 1000]
    - [learner_rollouts, 1311.308859, 51705.59316, 1000]
    - [learner_rollouts, 708.3720544, 18543.32394, 1000]
    - [learner_rollouts, 640.8383765, 30379.17129, 1000]
    - [learner_rollouts, 979.0068258, 44607.16434, 1000]
    - [learner_rollouts, 761.730707, 23130.29082, 1000]
    - [learner_rollouts, 858.675433, 26935.50865, 1000]
    - [learner_rollouts, 485.7897899, 19655.77037, 1000]
    - [learner_rollouts, 794.0015821, 32693.81528, 1000]
    - [learner_rollouts, 820.2909011, 29857.67781, 1000]
    - [learner_rollouts, 1065.3789, 46911.15461, 1000]
    - [learner_rollouts, 589.9220887, 17276.17573, 1000]
    - [learner_rollouts, 740.0856529, 22916.50336, 1000]
    - [learner_rollouts, 769.0282917, 41569.41381, 1000]
    - [learner_rollouts, 1181.081931, 48958.22179, 1000]
    - [learner_rollouts, 441.7102205, 19588.4518, 1000]
    - [learner_rollouts, 596.1313345, 25701.35236, 1000]
    - [learner_rollouts, 823.8764517, 32163.10376, 1000]
    - [learner_rollouts, 757.508298, 24922.20593, 1000]
    - [learner_rollouts, 1039.383868, 38125.52181, 1000]
    - [learner_rollouts, 1010.953934, 34110.8412, 1000]
wasserstein:
  w1: 1.258095883
  w2: 1.290535968
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 31.69537815

# treward evaluate --reward runs/ant_induction_trajectory_ap05/reward.yaml --policy runs/ant_induction_trajectory_ap05/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -6.06*ankle_3_vel + 0.5708*ankle_4_vel - 286.1*ankle_3_vel^2 + 51.04*ankle_3_vel*ankle_4_vel - 21.78*ankle_3_vel^2*ankle_4_vel - 18.37*ankle_1 + 0.03796*torso_vz - 0.2209*torso_wx + 0.2686*ankle_1*torso_vz - 14.8*ankle_1*torso_wx + 90.45*torso_vz*torso_wx + 166.8*ankle_1*torso_vz*torso_wx + 72.42*torso_z - 0.1257*torso_z*torso_vz - 1.329*torso_z*torso_wx + 207.3*torso_z*torso_vz*torso_wx - 1.069*hip_2 + 157.2*torso_vx - 9.32*hip_2*torso_vx - 12.25*torso_z*ankle_4_vel + 32.94*torso_qx*hip_1_vel*ankle_2_vel - 230.3*ankle_4*ankle_2_vel^2 + 97.94*torso_qx*hip_1_vel*ankle_4_vel - 204.9*ankle_3*torso_wz*hip_1_vel + 17.9*torso_qz*hip_2*ankle_4 + 16.94*torso_qz^2*hip_2 + 14.55*hip_4*ankle_4^2 + 0.3421*torso_qz*hip_4*ankle_4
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
  policy_file: runs/ant_induction_trajectory_ap05/policy.bin
  pooled:
    episodes: 5
    return_mean: -101.3949698
    return_std: 364.0069506
    mean_x_velocity: 0.645281417
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: -101.3949698
        return_std: 364.0069506
        mean_x_velocity: 0.645281417
        mean_length: 1000
        returns: [-337.1800594, -196.5614542, 328.7245405, -602.6060515, 300.6481755]
        x_velocities: [0.2882502197, 0.4056659245, 1.0324965, 0.4669462302, 1.033048211]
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
return_ratio: -0.02483571404
learned_return_gap: 42645.79051
correlation:
  pearson: 0.8679805048
  pearson_without_learner: 0.9953265243
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 85860.49977, 1000]
    - [expert_policy_rollouts, 4069.085201, 78361.41584, 1000]
    - [expert_policy_rollouts, 4466.268593, 82351.90556, 1000]
    - [expert_policy_rollouts, 4616.9704, 86392.13831, 1000]
    - [expert_policy_rollouts, 4462.268195, 82448.76191, 1000]
    - [expert_policy_rollouts, 4257.440553, 80733.87753, 1000]
    - [expert_policy_rollouts, 4619.037987, 85538.67713, 1000]
    - [expert_policy_rollouts, 4612.49619, 85338.88532, 1000]
    - [expert_policy_rollouts, 4530.145487, 84316.60571, 1000]
    - [expert_policy_rollouts, 4289.379547, 80812.78004, 1000]
    - [expert_policy_rollouts, 4484.455314, 83443.41313, 1000]
    - [expert_policy_rollouts, 4718.360772, 86566.0739, 1000]
    - [expert_policy_rollouts, 1652.869029, 29729.99245, 1000]
    - [expert_policy_rollouts, 4364.07619, 82240.00528, 1000]
    - [expert_policy_rollouts, 4312.233515, 82031.128, 1000]
    - [expert_policy_rollouts, 4344.440161, 81828.63815, 1000]
    - [expert_policy_rollouts, 4411.372583, 82835.73744, 1000]
    - [expert_policy_rollouts, 4643.455105, 85560.61236, 1000]
    - [expert_policy_rollouts, 4459.851667, 83443.74201, 1000]
    - [expert_policy_rollouts, 4601.949527, 84004.2104, 1000]
    - [expert_policy_rollouts, 4441.343103, 81632.6935, 1000]
    - [expert_policy_rollouts, 1277.101644, 20824.37374, 1000]
    - [expert_policy_rollouts, 4156.022265, 79472.58472, 1000]
    - [expert_policy_rollouts, 3389.34695, 60700.78513, 1000]
    - [expert_policy_rollouts, 4432.937146, 82971.90661, 1000]
    - [expert_policy_rollouts, 4652.391334, 85166.92434, 1000]
    - [expert_policy_rollouts, 1010.821529, 15642.06696, 1000]
    - [expert_policy_rollouts, 4433.250959, 82470.88609, 1000]
    - [expert_policy_rollouts, 4094.084297, 78203.3426, 1000]
    - [expert_policy_rollouts, 444.3483421, 21934.64754, 1000]
    - [expert_policy_rollouts, 4540.199873, 84439.38046, 1000]
    - [expert_policy_rollouts, 4416.78171, 81934.98345, 1000]
    - [expert_policy_rollouts, 4461.865316, 83452.62143, 1000]
    - [expert_policy_rollouts, 4540.590248, 84079.00269, 1000]
    - [expert_policy_rollouts, 4449.174856, 83631.6978, 1000]
    - [expert_policy_rollouts, 4448.870466, 83148.32193, 1000]
    - [expert_policy_rollouts, 4274.71491, 80615.48683, 1000]
    - [expert_policy_rollouts, 4430.16955, 83058.38917, 1000]
    - [expert_policy_rollouts, 4200.811188, 79422.75143, 1000]
    - [expert_policy_rollouts, 4451.323994, 83484.74702, 1000]
    - [expert_policy_rollouts, 4276.818287, 81298.48289, 1000]
    - [expert_policy_rollouts, 4401.359936, 82081.83041, 1000]
    - [expert_policy_rollouts, 4199.009764, 79619.8364, 1000]
    - [expert_policy_rollouts, 4623.23815, 85141.83764, 1000]
    - [expert_policy_rollouts, 4536.825867, 84173.11943, 1000]
    - [expert_policy_rollouts, 4462.352222, 82936.69241, 1000]
    - [expert_policy_rollouts, 4524.842645, 83175.30201, 1000]
    - [expert_policy_rollouts, 4264.799302, 79906.74055, 1000]
    - [expert_policy_rollouts, 2949.879662, 52416.76984, 1000]
    - [expert_policy_rollouts, 4414.216822, 82843.13289, 1000]
    - [non_expert_demos, 560.291428, 19210.56088, 1000]
    - [non_expert_demos, 851.0480317, 14393.24879, 1000]
    - [non_expert_demos, 295.8808268, 19278.61236, 1000]
    - [non_expert_demos, 841.5335258, 14169.32675, 1000]
    - [non_expert_demos, 851.8970256, 13970.31658, 1000]
    - [non_expert_demos, 852.7809493, 14387.06733, 1000]
    - [non_expert_demos, 451.744037, 18310.21778, 1000]
    - [non_expert_demos, 824.6002671, 14129.81438, 1000]
    - [non_expert_demos, 842.6573053, 14518.2128, 1000]
    - [non_expert_demos, 825.3701471, 13802.69395, 1000]
    - [non_expert_demos, 839.8825528, 14036.68395, 1000]
    - [non_expert_demos, 813.6113791, 13684.42768, 1000]
    - [non_expert_demos, 829.7060302, 13821.20259, 1000]
    - [non_expert_demos, 846.6551972, 14384.5421, 1000]
    - [non_expert_demos, 817.6618984, 13888.5484, 1000]
    - [non_expert_demos, 845.9031692, 14074.98992, 1000]
    - [non_expert_demos, 845.2692949, 14046.65115, 1000]
    - [non_expert_demos, 821.2874739, 14853.81255, 1000]
    - [non_expert_demos, 829.1927565, 13753.79908, 1000]
    - [non_expert_demos, 845.245289, 14321.08848, 1000]
    - [learner_rollouts, -1118.11958, 8402.05158, 1000]
    - [learner_rollouts, 193.3226571, 45005.24649, 1000]
    - [learner_rollouts, -1237.413622, 18021.73864, 1000]
    - [learner_rollouts, 289.3186327, 45862.28492, 1000]
    - [learner_rollouts, 205.7146923, 45252.00281, 1000]
    - [learner_rollouts, 125.4124614, 43835.7895, 1000]
    - [learner_rollouts, -893.066764, 17457.10021, 1000]
    - [learner_rollouts, -941.389465, 17027.02298, 1000]
    - [learner_rollouts, 211.9595116, 45200.13117, 1000]
    - [learner_rollouts, 226.0759015, 45095.3422, 1000]
    - [learner_rollouts, -210.1708479, 29118.03422, 1000]
    - [learner_rollouts, 306.1761583, 46656.21202, 1000]
    - [learner_rollouts, -211.4286365, 32134.68089, 1000]
    - [learner_rollouts, 261.6781766, 45754.59205, 1000]
    - [learner_rollouts, 237.8712685, 45197.65896, 1000]
    - [learner_rollouts, 270.7595488, 45773.85237, 1000]
    - [learner_rollouts, 383.0785759, 47029.63725, 1000]
    - [learner_rollouts, -382.878006, 21232.11165, 1000]
    - [learner_rollouts, 282.5409891, 46338.30722, 1000]
    - [learner_rollouts, -343.8398972, 19476.03826, 1000]
    - [learner_rollouts, 296.1621495, 46029.15666, 1000]
    - [learner_rollouts, 212.0174605, 44994.3509, 1000]
    - [learner_rollouts, 224.5325105, 45437.28778, 1000]
    - [learner_rollouts, -905.9227868, 17391.45504, 1000]
    - [learner_rollouts, 321.736572, 45362.97498, 1000]
    - [learner_rollouts, 55.11214841, 42840.30505, 1000]
    - [learner_rollouts, 242.9174776, 45413.16768, 1000]
    - [learner_rollouts, 311.8494336, 45888.03456, 1000]
    - [learner_rollouts, -590.030613, 24351.16579, 1000]
    - [learner_rollouts, -796.3905269, 14891.3147, 1000]
    - [learner_rollouts, -170.3538755, 36252.3967, 1000]
    - [learner_rollouts, 338.0075648, 46926.56999, 1000]
    - [learner_rollouts, 283.1827676, 45830.05475, 1000]
    - [learner_rollouts, 202.8168816, 45395.36056, 1000]
    - [learner_rollouts, 190.1684507, 45035.14049, 1000]
    - [learner_rollouts, 216.5674354, 45311.38157, 1000]
    - [learner_rollouts, 239.3311421, 45854.51095, 1000]
    - [learner_rollouts, 196.6317306, 44896.57071, 1000]
    - [learner_rollouts, 292.8198459, 46228.55993, 1000]
    - [learner_rollouts, 134.2661076, 44048.77926, 1000]
    - [learner_rollouts, -739.7992465, 21902.8261, 1000]
    - [learner_rollouts, 262.6683352, 46035.37878, 1000]
    - [learner_rollouts, 227.3602691, 45335.25963, 1000]
    - [learner_rollouts, 10.29153585, 23362.75778, 1000]
    - [learner_rollouts, -0.1129441883, 43644.90408, 1000]
    - [learner_rollouts, 295.798137, 45581.69293, 1000]
    - [learner_rollouts, 272.2781297, 45743.51892, 1000]
    - [learner_rollouts, 282.3982963, 46444.26182, 1000]
    - [learner_rollouts, 203.501332, 45566.55507, 1000]
    - [learner_rollouts, 224.644099, 45222.2527, 1000]
    - [learner_rollouts, -257.9503387, 32043.66187, 1000]
    - [learner_rollouts, 206.4016487, 45321.51835, 1000]
    - [learner_rollouts, 339.9303045, 47212.62161, 1000]
    - [learner_rollouts, 241.1344804, 45892.55323, 1000]
    - [learner_rollouts, -380.1630887, 32789.69835, 1000]
    - [learner_rollouts, -665.6787994, 10334.77165, 1000]
    - [learner_rollouts, 269.090457, 45887.93528, 1000]
    - [learner_rollouts, 156.8897589, 44277.94712, 1000]
    - [learner_rollouts, -921.2596017, 7808.986217, 1000]
    - [learner_rollouts, 150.4751469, 43658.9438, 1000]
    - [learner_rollouts, 214.470045, 44988.03529, 1000]
    - [learner_rollouts, 269.4738549, 46234.63503, 1000]
    - [learner_rollouts, 273.5896978, 46519.5099, 1000]
    - [learner_rollouts, 232.7699871, 45024.47178, 1000]
    - [learner_rollouts, 223.7925899, 44510.37043, 1000]
    - [learner_rollouts, 357.3426349, 46652.17482, 1000]
    - [learner_rollouts, 164.2935247, 44432.39928, 1000]
    - [learner_rollouts, 23.95805573, 39982.81271, 1000]
    - [learner_rollouts, 176.8024196, 44670.34447, 1000]
    - [learner_rollouts, 119.3239994, 44367.37032, 1000]
    - [learner_rollouts, -1519.795494, 13533.92668, 1000]
    - [learner_rollouts, 269.1166905, 45904.8876, 1000]
    - [learner_rollouts, 293.8447878, 46481.47688, 1000]
    - [learner_rollouts, 133.6402144, 43041.08905, 1000]
    - [learner_rollouts, 207.3185805, 45394.6355, 1000]
    - [learner_rollouts, 224.9591603, 45504.40491, 1000]
    - [learner_rollouts, 368.869997, 46620.80685, 1000]
    - [learner_rollouts, -1035.856758, 16499.0677, 1000]
    - [learner_rollouts, -372.5882159, 25219.35912, 1000]
    - [learner_rollouts, -307.2308996, 35031.51435, 1000]
wasserstein:
  w1: 1.496078348
  w2: 1.514937148
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 40.95952339

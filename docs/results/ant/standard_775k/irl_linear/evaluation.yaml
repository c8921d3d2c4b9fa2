# treward evaluate --reward /work/main/runs/results_ant_775k/irl_linear/reward.yaml --policy /work/main/runs/results_ant_775k/irl_linear/policy.bin --bag runs/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
reward_expression: 213.9*torso_z + 108.7*torso_qw - 6.93*torso_qx + 5.15*torso_qy - 39.82*torso_qz + 6.365*hip_1 - 48.25*ankle_1 + 2.363*hip_2 + 67.78*ankle_2 - 2.733*hip_3 + 25.72*ankle_3 + 4.379*hip_4 - 33.12*ankle_4 + 226.3*torso_vx + 18.96*torso_vy - 0.166*torso_vz + 0.908*torso_wx - 0.391*torso_wy - 2.813*torso_wz - 0.8087*hip_1_vel + 0.2395*ankle_1_vel + 0.285*hip_2_vel - 2.541*ankle_2_vel - 0.09091*hip_3_vel + 1.685*ankle_3_vel + 0.6278*hip_4_vel + 0.2806*ankle_4_vel
reward_parameters: 27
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
  policy_file: /work/main/runs/results_ant_775k/irl_linear/policy.bin
  pooled:
    episodes: 30
    return_mean: -396.859428
    return_std: 97.68627482
    mean_x_velocity: 0.8087569699
    mean_length: 973.5666667
  std_of_seed_means: 14.17271761
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: -414.2210733
        return_std: 118.2531114
        mean_x_velocity: 0.8096165485
        mean_length: 1000
        returns: [-449.2360847, -454.1655354, -462.6812901, -351.5251738, -398.4719575, -695.3498054, -381.9810327, -235.3135035, -433.5580473, -279.9283029]
        x_velocities: [0.7779237998, 0.7763854387, 0.7721808391, 0.836383598, 0.8142239931, 0.5562142586, 0.8657966512, 0.9866499498, 0.7986790131, 0.9117279432]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -379.5051492
        return_std: 98.82450916
        mean_x_velocity: 0.8136434277
        mean_length: 945.5
        returns: [-465.9577223, -351.3213283, -392.0524623, -536.247398, -422.4752015, -385.3664356, -133.1755291, -399.679326, -369.2389073, -339.537182]
        x_velocities: [0.7305875247, 0.8583203932, 0.7971201905, 0.6798782276, 0.8181071184, 0.8417344873, 0.8877461243, 0.8024853134, 0.8583591168, 0.8620957803]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 455, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: -396.8520616
        return_std: 65.38459387
        mean_x_velocity: 0.8030109336
        mean_length: 975.2
        returns: [-409.2110477, -317.3792283, -301.4327745, -366.5434014, -455.0625588, -348.4531984, -521.5737082, -382.9670762, -465.9198258, -399.9777962]
        x_velocities: [0.6779728855, 0.9093671119, 0.8748169233, 0.8342758707, 0.7654935035, 0.8577794408, 0.6953105909, 0.8399916408, 0.7931479787, 0.7819533904]
        lengths: [752, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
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
return_ratio: -0.09720686627
correlation:
  pearson: 0.7481453009
  pearson_without_learner: 0.9290053438
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 200816.2487, 1000]
    - [expert_policy_rollouts, 4618.571769, 203436.4178, 1000]
    - [expert_policy_rollouts, 4713.150117, 202624.2963, 1000]
    - [expert_policy_rollouts, 4584.819919, 200014.8403, 1000]
    - [expert_policy_rollouts, 3115.990905, 122237.9755, 1000]
    - [expert_policy_rollouts, 4323.493769, 197299.8494, 1000]
    - [expert_policy_rollouts, 1426.172141, 66862.18302, 344]
    - [expert_policy_rollouts, 4687.118011, 202192.8791, 1000]
    - [expert_policy_rollouts, 4526.001707, 201770.9184, 1000]
    - [expert_policy_rollouts, 4421.071121, 198933.3991, 1000]
    - [expert_policy_rollouts, 4721.75916, 202925.9298, 1000]
    - [expert_policy_rollouts, 4462.975749, 199384.0357, 1000]
    - [expert_policy_rollouts, 4487.33758, 196956.5485, 1000]
    - [expert_policy_rollouts, 4743.405292, 202124.9843, 1000]
    - [expert_policy_rollouts, 1663.398642, 79703.49355, 415]
    - [expert_policy_rollouts, 4503.060514, 200778.7012, 1000]
    - [expert_policy_rollouts, 4874.589955, 207640.2082, 1000]
    - [expert_policy_rollouts, 4596.771937, 201913.225, 1000]
    - [expert_policy_rollouts, 4438.499485, 199475.3767, 1000]
    - [expert_policy_rollouts, 4386.935092, 196279.1981, 1000]
    - [expert_policy_rollouts, 4715.277705, 203843.9646, 1000]
    - [expert_policy_rollouts, 4710.338422, 203915.2126, 1000]
    - [expert_policy_rollouts, 4475.328624, 197491.2903, 1000]
    - [expert_policy_rollouts, 4564.392425, 200799.7822, 1000]
    - [expert_policy_rollouts, 4239.173107, 193116.1575, 1000]
    - [expert_policy_rollouts, 4559.725431, 201044.7182, 1000]
    - [expert_policy_rollouts, 4430.643557, 199363.5854, 1000]
    - [expert_policy_rollouts, 4546.42194, 200688.0484, 1000]
    - [expert_policy_rollouts, 4338.351627, 196823.0862, 1000]
    - [expert_policy_rollouts, 4547.180916, 200827.0218, 1000]
    - [expert_policy_rollouts, 4686.01603, 203811.7531, 1000]
    - [expert_policy_rollouts, 4269.014017, 194684.2395, 1000]
    - [expert_policy_rollouts, 4401.10552, 199235.0454, 1000]
    - [expert_policy_rollouts, 4451.760018, 198168.188, 1000]
    - [expert_policy_rollouts, 4457.259455, 197694.993, 1000]
    - [expert_policy_rollouts, 4158.123039, 192559.2583, 1000]
    - [expert_policy_rollouts, 4537.628368, 198919.796, 1000]
    - [expert_policy_rollouts, 4385.821469, 196155.0668, 1000]
    - [expert_policy_rollouts, 4428.636578, 197196.9002, 1000]
    - [expert_policy_rollouts, 4426.368508, 200036.8957, 1000]
    - [expert_policy_rollouts, 4567.278251, 201092.2168, 1000]
    - [expert_policy_rollouts, 4564.998239, 199457.395, 1000]
    - [expert_policy_rollouts, 4654.572562, 202641.8856, 1000]
    - [expert_policy_rollouts, 1063.799356, 49500.68981, 252]
    - [expert_policy_rollouts, 2925.405078, 98152.30867, 1000]
    - [expert_policy_rollouts, 4642.035398, 199079.7673, 1000]
    - [expert_policy_rollouts, 4451.679536, 198005.7563, 1000]
    - [expert_policy_rollouts, 4328.118637, 196343.696, 1000]
    - [expert_policy_rollouts, 4492.387946, 198441.5551, 1000]
    - [expert_policy_rollouts, 4689.797765, 203486.8342, 1000]
    - [non_expert_policy_rollouts, 820.5572734, 81409.1425, 1000]
    - [non_expert_policy_rollouts, 665.1884675, 64657.74633, 1000]
    - [non_expert_policy_rollouts, 839.8616272, 77282.11707, 1000]
    - [non_expert_policy_rollouts, 493.4497837, 93595.47051, 1000]
    - [non_expert_policy_rollouts, 822.5158354, 82663.16186, 1000]
    - [non_expert_policy_rollouts, 859.6828569, 79996.2966, 1000]
    - [non_expert_policy_rollouts, 840.6451451, 75684.02499, 1000]
    - [non_expert_policy_rollouts, 450.5923454, -48156.48733, 1000]
    - [non_expert_policy_rollouts, 666.17121, 66011.9326, 1000]
    - [non_expert_policy_rollouts, 845.8402159, 80349.10337, 1000]
    - [non_expert_policy_rollouts, 833.8819231, 73629.84009, 1000]
    - [non_expert_policy_rollouts, 838.1905598, 83507.03693, 1000]
    - [non_expert_policy_rollouts, 836.2307477, 83326.94926, 1000]
    - [non_expert_policy_rollouts, 436.3356702, 81924.60907, 1000]
    - [non_expert_policy_rollouts, 501.7621489, -41858.97939, 1000]
    - [non_expert_policy_rollouts, 859.3977794, 82904.77914, 1000]
    - [non_expert_policy_rollouts, 830.1788231, 82795.38396, 1000]
    - [non_expert_policy_rollouts, 858.0933623, 82894.8041, 1000]
    - [non_expert_policy_rollouts, 846.1078423, 81963.055, 1000]
    - [non_expert_policy_rollouts, 671.9733438, -84268.46812, 1000]
    - [non_expert_policy_rollouts, 324.230898, 72328.5627, 1000]
    - [non_expert_policy_rollouts, 383.6621064, -34098.37913, 1000]
    - [non_expert_policy_rollouts, 818.6221998, 82777.86819, 1000]
    - [non_expert_policy_rollouts, 837.5794426, 83263.31311, 1000]
    - [non_expert_policy_rollouts, 851.2356428, 79277.22, 1000]
    - [non_expert_policy_rollouts, 849.8740072, 78046.64671, 1000]
    - [non_expert_policy_rollouts, 450.712607, 90496.24912, 1000]
    - [non_expert_policy_rollouts, 824.8736475, 83114.98468, 1000]
    - [non_expert_policy_rollouts, 821.2058553, 72486.8336, 1000]
    - [non_expert_policy_rollouts, 826.3286495, 83183.56554, 1000]
    - [non_expert_policy_rollouts, 723.086977, 40935.94285, 1000]
    - [non_expert_policy_rollouts, 854.1066147, 78684.1609, 1000]
    - [non_expert_policy_rollouts, 838.544807, 83501.39156, 1000]
    - [non_expert_policy_rollouts, 864.8085011, 79255.4224, 1000]
    - [non_expert_policy_rollouts, 852.6646977, 75556.20102, 1000]
    - [non_expert_policy_rollouts, 810.4984037, 81598.29435, 1000]
    - [non_expert_policy_rollouts, 854.187214, 81979.94522, 1000]
    - [non_expert_policy_rollouts, 832.4751313, 83596.83258, 1000]
    - [non_expert_policy_rollouts, 855.3347233, 77146.35229, 1000]
    - [non_expert_policy_rollouts, 848.6498995, 77662.67597, 1000]
    - [non_expert_policy_rollouts, 541.3894613, 86557.06853, 1000]
    - [non_expert_policy_rollouts, 862.0983079, 79701.47712, 1000]
    - [non_expert_policy_rollouts, 858.9013494, 81230.24194, 1000]
    - [non_expert_policy_rollouts, 384.6296104, 78945.0641, 1000]
    - [non_expert_policy_rollouts, 483.5144245, 93212.91148, 1000]
    - [non_expert_policy_rollouts, 850.9709165, 83438.56624, 1000]
    - [non_expert_policy_rollouts, 859.5083694, 82555.9376, 1000]
    - [non_expert_policy_rollouts, 805.9670199, 80919.59319, 1000]
    - [non_expert_policy_rollouts, 854.5323475, 83081.19345, 1000]
    - [non_expert_policy_rollouts, 865.1487311, 79306.52083, 1000]
    - [learner_rollouts, -445.8065228, 119431.236, 1000]
    - [learner_rollouts, -356.0226981, 122745.1493, 1000]
    - [learner_rollouts, -348.9154738, 120211.6067, 1000]
    - [learner_rollouts, -458.207585, 120194.6019, 1000]
    - [learner_rollouts, -9.481548482, 8548.700128, 68]
    - [learner_rollouts, -161.3377849, 95914.57569, 767]
    - [learner_rollouts, -467.904298, 118577.4308, 1000]
    - [learner_rollouts, -414.3010676, 120998.8747, 1000]
    - [learner_rollouts, -394.2280135, 120444.5145, 1000]
    - [learner_rollouts, -305.6286493, 121973.7232, 1000]
    - [learner_rollouts, -281.6890778, 122377.2397, 1000]
    - [learner_rollouts, -449.3785963, 117993.9353, 1000]
    - [learner_rollouts, -381.1991006, 120647.9292, 1000]
    - [learner_rollouts, -309.7118198, 96373.25388, 805]
    - [learner_rollouts, -430.5593651, 119168.6509, 1000]
    - [learner_rollouts, -406.3305535, 119681.7109, 1000]
    - [learner_rollouts, -288.3408473, 121287.6975, 1000]
    - [learner_rollouts, -335.0883908, 122039.1521, 1000]
    - [learner_rollouts, -345.2451787, 121085.3549, 1000]
    - [learner_rollouts, -799.8106078, 93759.75833, 1000]
    - [learner_rollouts, -430.5417677, 119884.9039, 1000]
    - [learner_rollouts, -489.3942895, 118306.061, 1000]
    - [learner_rollouts, -461.4128862, 119805.8617, 1000]
    - [learner_rollouts, -594.9316092, 100535.3663, 1000]
    - [learner_rollouts, -426.153875, 120462.5257, 1000]
    - [learner_rollouts, -376.4690132, 120813.1823, 1000]
    - [learner_rollouts, -420.2212288, 119220.3851, 1000]
    - [learner_rollouts, -160.1951287, 45090.1007, 377]
    - [learner_rollouts, -432.8626273, 119378.1922, 1000]
    - [learner_rollouts, -358.5152591, 121257.4878, 1000]
    - [learner_rollouts, -329.9772062, 121046.9185, 1000]
    - [learner_rollouts, -396.7868566, 119392.3016, 1000]
    - [learner_rollouts, -340.4015946, 122544.9325, 1000]
    - [learner_rollouts, -356.9075569, 121007.0673, 1000]
    - [learner_rollouts, -325.4824059, 121381.5115, 1000]
    - [learner_rollouts, -165.166644, 61623.00794, 516]
    - [learner_rollouts, -370.6813872, 118801.882, 1000]
    - [learner_rollouts, -403.1739948, 119439.0195, 1000]
    - [learner_rollouts, -349.5768776, 122204.2329, 1000]
    - [learner_rollouts, -397.4131052, 120725.2849, 1000]
    - [learner_rollouts, -428.1651504, 119943.038, 1000]
    - [learner_rollouts, -377.3074756, 121005.0795, 1000]
    - [learner_rollouts, -304.987291, 121033.2516, 1000]
    - [learner_rollouts, -439.8259444, 119419.7557, 1000]
    - [learner_rollouts, -349.1307078, 120111.5377, 1000]
    - [learner_rollouts, -331.4687444, 121720.6431, 1000]
    - [learner_rollouts, -415.8684591, 119139.1434, 1000]
    - [learner_rollouts, -452.645156, 117493.1837, 1000]
    - [learner_rollouts, -416.2345336, 120776.2036, 1000]
    - [learner_rollouts, -402.5057134, 121159.2557, 1000]
wasserstein:
  w1: 0.9155068646
  w2: 0.963088196
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 29207
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 76.23562026

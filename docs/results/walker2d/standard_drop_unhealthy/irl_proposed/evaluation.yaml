# treward evaluate --reward runs/w2_standard_drop_unhealthy/reward.yaml --policy runs/w2_standard_drop_unhealthy/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 195.1*rootz + 184.9*rootx_vel + 4.668*foot_left_joint_vel + 355.1*rootz*rootx_vel + 13.09*rootz*foot_left_joint_vel + 30.72*rootx_vel*foot_left_joint_vel + 70.32*rootz*rootx_vel*foot_left_joint_vel + 487.2*rootx_vel^2 + 115.6*rootx_vel^2*foot_left_joint_vel - 19.84*foot_left_joint - 1.705*foot_joint_vel + 1.826*leg_left_joint_vel - 16.39*foot_left_joint*foot_joint_vel - 30.48*foot_left_joint*leg_left_joint_vel + 37.56*foot_joint_vel*leg_left_joint_vel - 32.18*foot_left_joint*foot_joint_vel*leg_left_joint_vel
reward_parameters: 16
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
  policy_file: runs/w2_standard_drop_unhealthy/policy.bin
  pooled:
    episodes: 30
    return_mean: 314.1913868
    return_std: 317.3606232
    mean_x_velocity: 0.01924873193
    mean_length: 319.4666667
  std_of_seed_means: 27.89493703
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 319.8403106
        return_std: 373.8361197
        mean_x_velocity: 0.05046113691
        mean_length: 291.9
        returns: [1383.279345, 249.9759174, 136.031828, 236.1984366, 338.0476853, 104.0470184, -27.85848944, 419.5145987, 135.438023, 223.7287435]
        x_velocities: [0.9514769819, 0.7756786271, -0.2413294594, -0.4371452701, -0.03129085765, -0.2889892174, -1.068826784, 0.5920663752, -0.1397066143, 0.3926775872]
        lengths: [710, 141, 180, 422, 350, 147, 386, 264, 158, 161]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 345.1790308
        return_std: 284.1483645
        mean_x_velocity: -0.004144471039
        mean_length: 333.1
        returns: [164.5152687, 1104.58256, 444.0085129, 349.1362591, 158.0311104, 137.9889591, 136.8165371, 291.6486034, 154.0173127, 511.0451844]
        x_velocities: [0.145316796, 0.1076696694, 0.566261696, 0.1045170214, -0.2478867522, -0.2080594069, -0.1309215279, -0.2043260749, -0.3440395022, 0.170023371]
        lengths: [144, 1000, 284, 317, 211, 175, 158, 368, 236, 438]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 277.5548188
        return_std: 281.6472537
        mean_x_velocity: 0.01142952992
        mean_length: 333.4
        returns: [221.0103599, 199.7946739, 725.9078344, 38.62106388, 318.3893137, 255.5994392, 766.1250097, -252.980909, 218.1781446, 284.903258]
        x_velocities: [0.2878852344, -0.08039153972, 0.7152757395, -0.7425736775, 0.1483987906, -0.3546169745, 0.3909568273, -1.315166849, 0.0832883878, 0.9812393605]
        lengths: [172, 218, 424, 152, 278, 398, 552, 794, 202, 144]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/walker2d_expert.bin
  pooled:
    episodes: 30
    return_mean: 4014.237629
    return_std: 36.99072947
    mean_x_velocity: 3.01713869
    mean_length: 1000
  std_of_seed_means: 2.327986581
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 4015.879279
        return_std: 42.12125595
        mean_x_velocity: 3.018781949
        mean_length: 1000
        returns: [3954.16802, 4098.516952, 4017.603551, 3990.573755, 4045.392391, 4040.92479, 3976.709723, 4007.164682, 3972.974374, 4054.764548]
        x_velocities: [2.957076965, 3.101510452, 3.0204929, 2.993473695, 3.04833921, 3.043851599, 2.979565839, 3.010015123, 2.975802517, 3.057691191]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 4015.888245
        return_std: 40.77869778
        mean_x_velocity: 3.018789515
        mean_length: 1000
        returns: [4037.880432, 3960.962581, 4039.958877, 3965.412493, 3968.140936, 4005.220149, 4093.957545, 4026.491895, 4052.537815, 4008.319725]
        x_velocities: [3.040823129, 2.963859319, 3.042886207, 2.968307545, 2.970990955, 3.008119851, 3.09690061, 3.029393426, 3.055401442, 3.011212663]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 4010.945363
        return_std: 25.52608942
        mean_x_velocity: 3.013844605
        mean_length: 1000
        returns: [3995.727452, 3974.533212, 3975.949948, 4006.950285, 4036.679596, 4031.375511, 4039.878654, 4044.40265, 4018.114369, 3985.841949]
        x_velocities: [2.998604324, 2.977473305, 2.978807998, 3.009837415, 3.039599336, 3.034285021, 3.042843004, 3.047331757, 3.020987905, 2.988675984]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 139
  return_mean: 3963.528701
  return_std: 80.82757376
expert_reference: expert_demos
expert_return: 3963.528701
return_ratio: 0.07927062232
learned_return_gap: 167057.5834
correlation:
  pearson: 0.9923312693
  pearson_without_learner: 0.9950253151
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 205261.6767, 1000]
    - [expert_policy_rollouts, 4048.83688, 206327.6811, 1000]
    - [expert_policy_rollouts, 4053.739877, 207056.9984, 1000]
    - [expert_policy_rollouts, 3987.177222, 203554.9652, 1000]
    - [expert_policy_rollouts, 4065.961421, 207354.9391, 1000]
    - [expert_policy_rollouts, 4028.249693, 205611.8262, 1000]
    - [expert_policy_rollouts, 3982.894051, 203949.1759, 1000]
    - [expert_policy_rollouts, 4002.251265, 204311.4368, 1000]
    - [expert_policy_rollouts, 4014.063106, 204630.2506, 1000]
    - [expert_policy_rollouts, 4052.409166, 206302.7032, 1000]
    - [expert_policy_rollouts, 3962.09528, 202769.6237, 1000]
    - [expert_policy_rollouts, 4063.423989, 206783.356, 1000]
    - [expert_policy_rollouts, 4010.436724, 205480.9554, 1000]
    - [expert_policy_rollouts, 3930.593707, 202352.9461, 1000]
    - [expert_policy_rollouts, 4070.143932, 206974.1888, 1000]
    - [expert_policy_rollouts, 4016.739864, 204731.3161, 1000]
    - [expert_policy_rollouts, 3961.943453, 202535.0405, 1000]
    - [expert_policy_rollouts, 4006.988812, 204802.6053, 1000]
    - [expert_policy_rollouts, 4045.281598, 206493.1499, 1000]
    - [expert_policy_rollouts, 4100.162949, 208742.7879, 1000]
    - [expert_policy_rollouts, 3956.858125, 202949.286, 1000]
    - [expert_policy_rollouts, 4035.380463, 205131.24, 1000]
    - [expert_policy_rollouts, 4046.900368, 206103.1743, 1000]
    - [expert_policy_rollouts, 4051.313586, 206634.9386, 1000]
    - [expert_policy_rollouts, 4014.125316, 204297.9928, 1000]
    - [expert_policy_rollouts, 4092.590881, 207831.7869, 1000]
    - [expert_policy_rollouts, 4025.654182, 205351.184, 1000]
    - [expert_policy_rollouts, 4041.784137, 205671.9037, 1000]
    - [expert_policy_rollouts, 4029.548184, 205044.2103, 1000]
    - [expert_policy_rollouts, 4052.981994, 205760.858, 1000]
    - [expert_policy_rollouts, 4033.013824, 205165.9484, 1000]
    - [expert_policy_rollouts, 4046.21099, 206057.9193, 1000]
    - [expert_policy_rollouts, 4001.231432, 204549.768, 1000]
    - [expert_policy_rollouts, 4016.972984, 204708.242, 1000]
    - [expert_policy_rollouts, 4044.068936, 206222.5967, 1000]
    - [expert_policy_rollouts, 3979.044438, 202937.4219, 1000]
    - [expert_policy_rollouts, 4005.635159, 204324.4597, 1000]
    - [expert_policy_rollouts, 4065.203026, 207446.2028, 1000]
    - [expert_policy_rollouts, 3986.72055, 203607.8576, 1000]
    - [expert_policy_rollouts, 4004.530761, 204325.4858, 1000]
    - [expert_policy_rollouts, 3989.665755, 203336.9786, 1000]
    - [expert_policy_rollouts, 4016.834086, 204236.9992, 1000]
    - [expert_policy_rollouts, 4002.071921, 203860.3421, 1000]
    - [expert_policy_rollouts, 4096.994205, 209070.8148, 1000]
    - [expert_policy_rollouts, 4064.99352, 207154.6026, 1000]
    - [expert_policy_rollouts, 4049.110631, 206221.805, 1000]
    - [expert_policy_rollouts, 4070.198575, 207017.5337, 1000]
    - [expert_policy_rollouts, 3987.933218, 203447.4462, 1000]
    - [expert_policy_rollouts, 3994.965658, 203921.2551, 1000]
    - [expert_policy_rollouts, 4056.674163, 206466.9332, 1000]
    - [non_expert_demos, 1120.359104, 67835.55823, 1000]
    - [non_expert_demos, 278.0873761, 46767.40661, 1000]
    - [non_expert_demos, 943.4826739, 69784.93696, 1000]
    - [non_expert_demos, 1664.709049, 88217.84059, 1000]
    - [non_expert_demos, 904.8202862, 49630.0889, 1000]
    - [non_expert_demos, 703.5976451, 46517.15002, 1000]
    - [non_expert_demos, 57.64397279, 28970.35535, 1000]
    - [non_expert_demos, 1178.809541, 78208.6044, 1000]
    - [non_expert_demos, 983.7467352, 67687.46519, 1000]
    - [non_expert_demos, 159.695959, 40934.74612, 1000]
    - [non_expert_demos, 854.2715026, 60487.32425, 1000]
    - [non_expert_demos, 1263.081185, 72249.80604, 1000]
    - [non_expert_demos, 790.5053699, 50842.60408, 1000]
    - [non_expert_demos, 864.2927702, 44697.28351, 1000]
    - [non_expert_demos, 680.0138701, 42893.15765, 1000]
    - [non_expert_demos, 1306.722745, 78502.90507, 1000]
    - [non_expert_demos, 831.3384096, 60891.88629, 1000]
    - [non_expert_demos, 1011.817843, 57808.22487, 1000]
    - [non_expert_demos, 976.5769086, 50824.54101, 1000]
    - [non_expert_demos, 1313.924461, 80065.66435, 1000]
    - [non_expert_demos, 950.5543833, 61236.8692, 1000]
    - [non_expert_demos, 886.2406551, 72613.18617, 1000]
    - [non_expert_demos, 909.4759795, 60823.48363, 1000]
    - [non_expert_demos, 694.931311, 49823.57908, 1000]
    - [non_expert_demos, 1028.806988, 57647.64252, 1000]
    - [non_expert_demos, 1031.115207, 85776.11034, 1000]
    - [non_expert_demos, 875.0306982, 45193.88588, 1000]
    - [non_expert_demos, 887.1259189, 49878.32629, 1000]
    - [non_expert_demos, 1163.803653, 61432.63387, 1000]
    - [non_expert_demos, 883.1051273, 58448.02598, 1000]
    - [non_expert_demos, 804.2867271, 46493.23841, 1000]
    - [non_expert_demos, 522.3901396, 54172.58614, 1000]
    - [non_expert_demos, 228.4655711, 49169.3329, 1000]
    - [non_expert_demos, 83.27403145, 45887.73579, 1000]
    - [non_expert_demos, 183.4977151, 42961.05102, 1000]
    - [non_expert_demos, 865.8041401, 48648.72987, 1000]
    - [non_expert_demos, 924.2214697, 46282.31674, 1000]
    - [non_expert_demos, 443.7344638, 57326.73686, 1000]
    - [non_expert_demos, 219.4157856, 44572.06492, 1000]
    - [non_expert_demos, 722.5765014, 45210.76256, 1000]
    - [non_expert_demos, 821.9534999, 67861.5357, 1000]
    - [non_expert_demos, 995.8941649, 53434.59525, 1000]
    - [non_expert_demos, 917.2041509, 52981.34841, 1000]
    - [non_expert_demos, 1038.934101, 62577.57257, 1000]
    - [non_expert_demos, 1173.567872, 57930.90135, 1000]
    - [non_expert_demos, 543.2635738, 44913.7129, 1000]
    - [non_expert_demos, 914.2767352, 56543.45195, 1000]
    - [non_expert_demos, 817.162339, 61419.67112, 1000]
    - [non_expert_demos, 1190.050936, 63392.47062, 1000]
    - [non_expert_demos, 761.1889444, 63180.71119, 1000]
    - [learner_rollouts, 917.248611, 86870.66049, 753]
    - [learner_rollouts, 167.0861228, 17736.92061, 156]
    - [learner_rollouts, 137.5308757, 16427.85798, 163]
    - [learner_rollouts, 209.8917078, 21818.01739, 201]
    - [learner_rollouts, 265.0549515, 29685.64452, 266]
    - [learner_rollouts, 1714.900124, 128851.6752, 1000]
    - [learner_rollouts, 231.6724085, 22831.00672, 203]
    - [learner_rollouts, 138.3287053, 16892.83263, 166]
    - [learner_rollouts, 133.8199224, 17054.98266, 162]
    - [learner_rollouts, 156.7750167, 19436.40781, 172]
    - [learner_rollouts, 272.0750414, 23132.6561, 191]
    - [learner_rollouts, 377.2917564, 51677.27289, 478]
    - [learner_rollouts, 158.667252, 16868.52349, 172]
    - [learner_rollouts, 109.9741856, 17367.15158, 164]
    - [learner_rollouts, 224.6646733, 20558.73056, 184]
    - [learner_rollouts, 1026.725245, 113477.4717, 1000]
    - [learner_rollouts, 175.5327746, 16607.51018, 151]
    - [learner_rollouts, 174.0986628, 21164.06283, 192]
    - [learner_rollouts, 131.1360725, 14514.53251, 132]
    - [learner_rollouts, 150.8678591, 22966.62492, 222]
    - [learner_rollouts, 597.7801993, 51011.17995, 420]
    - [learner_rollouts, 1277.651048, 92075.66472, 717]
    - [learner_rollouts, 299.4515821, 35659.81308, 336]
    - [learner_rollouts, 647.1764572, 57719.44835, 469]
    - [learner_rollouts, 301.1823481, 30783.9038, 280]
    - [learner_rollouts, 224.7185459, 24798.17892, 234]
    - [learner_rollouts, 74.3564862, 13581.28735, 140]
    - [learner_rollouts, 95.36972724, 20577.2933, 218]
    - [learner_rollouts, 293.8148578, 30041.00464, 280]
    - [learner_rollouts, 229.9112592, 18362.44206, 178]
    - [learner_rollouts, 114.4378788, 27350.82023, 266]
    - [learner_rollouts, 257.4868607, 18772.02434, 141]
    - [learner_rollouts, 356.4937569, 25244.62659, 209]
    - [learner_rollouts, 189.6252882, 27280.75515, 257]
    - [learner_rollouts, 1432.37027, 101992.0891, 777]
    - [learner_rollouts, 161.1753188, 14620.24219, 134]
    - [learner_rollouts, 195.6026468, 53945.14569, 555]
    - [learner_rollouts, 109.7797537, 25887.05351, 273]
    - [learner_rollouts, 172.5205153, 18328.46409, 167]
    - [learner_rollouts, 408.390469, 25997.81592, 203]
    - [learner_rollouts, -5.679819031, 28392.13311, 308]
    - [learner_rollouts, 251.3138367, 16787.48249, 133]
    - [learner_rollouts, 139.5437237, 19602.60996, 186]
    - [learner_rollouts, 153.7014499, 16400.6382, 155]
    - [learner_rollouts, 531.3891286, 39419.54431, 361]
    - [learner_rollouts, 1169.885953, 71909.08312, 497]
    - [learner_rollouts, 240.0589611, 39488.84586, 409]
    - [learner_rollouts, -157.5081957, 32666.55419, 407]
    - [learner_rollouts, 231.5409974, 19432.14775, 188]
    - [learner_rollouts, 1111.458085, 74936.84111, 573]
wasserstein:
  w1: 0.8519700486
  w2: 0.8938881313
  states_per_set: 1000
  expert_states_available: 139000
  learner_states_available: 9584
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 12.56510734

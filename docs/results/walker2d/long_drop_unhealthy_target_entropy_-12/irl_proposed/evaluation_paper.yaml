# treward evaluate --reward runs/w2_long_drop_unhealthy_target_entropy_-12_seed0/reward.yaml --policy runs/w2_long_drop_unhealthy_target_entropy_-12_seed0/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 225.5*rootz + 260.2*rootx_vel + 6.894*foot_left_joint_vel + 497.3*rootz*rootx_vel + 19.14*rootz*foot_left_joint_vel + 43.23*rootx_vel*foot_left_joint_vel + 97.4*rootz*rootx_vel*foot_left_joint_vel + 705.7*rootx_vel^2 + 154*rootx_vel^2*foot_left_joint_vel - 29.42*foot_left_joint - 1.081*foot_joint_vel + 5.868*leg_left_joint_vel - 27.34*foot_left_joint*foot_joint_vel - 49.1*foot_left_joint*leg_left_joint_vel + 50.26*foot_joint_vel*leg_left_joint_vel - 53.5*foot_left_joint*foot_joint_vel*leg_left_joint_vel
reward_parameters: 16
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
  policy_file: runs/w2_long_drop_unhealthy_target_entropy_-12_seed0/policy.bin
  pooled:
    episodes: 5
    return_mean: 2220.791775
    return_std: 669.8969596
    mean_x_velocity: 1.225409927
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 2220.791775
        return_std: 669.8969596
        mean_x_velocity: 1.225409927
        mean_length: 1000
        returns: [2249.007725, 3274.358414, 1162.501597, 2288.91056, 2129.180581]
        x_velocities: [1.252839389, 2.278268121, 0.1663518011, 1.29671807, 1.132872252]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/walker2d_expert.bin
  pooled:
    episodes: 5
    return_mean: 3922.563306
    return_std: 128.7411629
    mean_x_velocity: 2.934419496
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 3922.563306
        return_std: 128.7411629
        mean_x_velocity: 2.934419496
        mean_length: 1000
        returns: [3967.516169, 3977.583326, 3974.111679, 4025.25, 3668.355358]
        x_velocities: [2.970523203, 2.980584019, 2.977105562, 3.02824487, 2.715639827]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 139
  return_mean: 3963.528701
  return_std: 80.82757376
expert_reference: expert_demos
expert_return: 3963.528701
return_ratio: 0.5603067223
learned_return_gap: 89537.14905
correlation:
  pearson: 0.9929308758
  pearson_without_learner: 0.995710255
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 262015.0604, 1000]
    - [expert_policy_rollouts, 4050.522506, 265789.8394, 1000]
    - [expert_policy_rollouts, 4010.569142, 264777.913, 1000]
    - [expert_policy_rollouts, 4047.351904, 266168.8979, 1000]
    - [expert_policy_rollouts, 328.8863782, 46506.6463, 1000]
    - [expert_policy_rollouts, 3809.318722, 256760.5827, 1000]
    - [expert_policy_rollouts, 3953.900277, 261522.9421, 1000]
    - [expert_policy_rollouts, 4059.816216, 267960.0267, 1000]
    - [expert_policy_rollouts, 3920.216514, 258082.5241, 1000]
    - [expert_policy_rollouts, -2.757472406, 35453.9216, 1000]
    - [expert_policy_rollouts, 4013.680264, 265994.094, 1000]
    - [expert_policy_rollouts, 3974.038183, 261014.6697, 1000]
    - [expert_policy_rollouts, 4011.498884, 265326.8321, 1000]
    - [expert_policy_rollouts, 3944.35213, 260700.6332, 1000]
    - [expert_policy_rollouts, 3895.089067, 253272.2738, 1000]
    - [expert_policy_rollouts, 3852.025176, 255115.2898, 1000]
    - [expert_policy_rollouts, 3985.930231, 263458.0725, 1000]
    - [expert_policy_rollouts, 3933.24386, 258419.7004, 1000]
    - [expert_policy_rollouts, 3948.465411, 260028.9726, 1000]
    - [expert_policy_rollouts, 122.7382898, 37331.27165, 1000]
    - [expert_policy_rollouts, 3961.050537, 262074.6689, 1000]
    - [expert_policy_rollouts, 3967.605994, 262804.3156, 1000]
    - [expert_policy_rollouts, 4025.30083, 265081.4088, 1000]
    - [expert_policy_rollouts, 4038.710449, 266090.866, 1000]
    - [expert_policy_rollouts, 3841.864613, 256268.0377, 1000]
    - [expert_policy_rollouts, 3983.674712, 263510.0087, 1000]
    - [expert_policy_rollouts, 3308.229192, 220264.7149, 1000]
    - [expert_policy_rollouts, 219.944023, 45946.50636, 1000]
    - [expert_policy_rollouts, 3982.719011, 262949.4202, 1000]
    - [expert_policy_rollouts, 3763.879409, 252757.8808, 1000]
    - [expert_policy_rollouts, 3990.146662, 262738.4512, 1000]
    - [expert_policy_rollouts, 90.78321268, 38916.21043, 1000]
    - [expert_policy_rollouts, 3975.686563, 261977.4057, 1000]
    - [expert_policy_rollouts, 3939.644988, 260579.0334, 1000]
    - [expert_policy_rollouts, 4021.606339, 265170.0669, 1000]
    - [expert_policy_rollouts, 3863.536949, 258085.5608, 1000]
    - [expert_policy_rollouts, 3887.758608, 258920.8315, 1000]
    - [expert_policy_rollouts, 4052.26412, 266220.6952, 1000]
    - [expert_policy_rollouts, 3946.702148, 261450.2986, 1000]
    - [expert_policy_rollouts, 4035.719208, 266849.2971, 1000]
    - [expert_policy_rollouts, 4089.728085, 268765.4544, 1000]
    - [expert_policy_rollouts, 4035.218804, 265777.5194, 1000]
    - [expert_policy_rollouts, 4031.727799, 266178.1576, 1000]
    - [expert_policy_rollouts, 4036.115469, 265701.8999, 1000]
    - [expert_policy_rollouts, 3646.560069, 241278.015, 1000]
    - [expert_policy_rollouts, 3977.885922, 262682.233, 1000]
    - [expert_policy_rollouts, 4031.24677, 264872.2843, 1000]
    - [expert_policy_rollouts, 3952.984449, 262034.0847, 1000]
    - [expert_policy_rollouts, 4007.579286, 264793.3957, 1000]
    - [expert_policy_rollouts, 3952.079269, 260713.6516, 1000]
    - [non_expert_demos, 1120.359104, 81054.96667, 1000]
    - [non_expert_demos, 278.0873761, 51803.36045, 1000]
    - [non_expert_demos, 943.4826739, 85220.71763, 1000]
    - [non_expert_demos, 1664.709049, 109071.8598, 1000]
    - [non_expert_demos, 904.8202862, 60216.03584, 1000]
    - [non_expert_demos, 703.5976451, 55460.86562, 1000]
    - [non_expert_demos, 57.64397279, 31826.62077, 1000]
    - [non_expert_demos, 1178.809541, 91545.68367, 1000]
    - [non_expert_demos, 983.7467352, 84128.40957, 1000]
    - [non_expert_demos, 159.695959, 45058.43786, 1000]
    - [non_expert_demos, 854.2715026, 71015.11915, 1000]
    - [non_expert_demos, 1263.081185, 90780.91007, 1000]
    - [non_expert_demos, 790.5053699, 60673.68361, 1000]
    - [non_expert_demos, 864.2927702, 54380.52329, 1000]
    - [non_expert_demos, 680.0138701, 51715.98267, 1000]
    - [non_expert_demos, 1306.722745, 94310.26345, 1000]
    - [non_expert_demos, 831.3384096, 75224.56895, 1000]
    - [non_expert_demos, 1011.817843, 70274.86606, 1000]
    - [non_expert_demos, 976.5769086, 61421.97984, 1000]
    - [non_expert_demos, 1313.924461, 99851.91892, 1000]
    - [non_expert_demos, 950.5543833, 75167.8808, 1000]
    - [non_expert_demos, 886.2406551, 84914.09885, 1000]
    - [non_expert_demos, 909.4759795, 73505.86786, 1000]
    - [non_expert_demos, 694.931311, 58317.59182, 1000]
    - [non_expert_demos, 1028.806988, 68852.09633, 1000]
    - [non_expert_demos, 1031.115207, 98756.07844, 1000]
    - [non_expert_demos, 875.0306982, 55176.90584, 1000]
    - [non_expert_demos, 887.1259189, 61030.04703, 1000]
    - [non_expert_demos, 1163.803653, 77807.80838, 1000]
    - [non_expert_demos, 883.1051273, 68622.65332, 1000]
    - [non_expert_demos, 804.2867271, 56368.77868, 1000]
    - [non_expert_demos, 522.3901396, 61894.99331, 1000]
    - [non_expert_demos, 228.4655711, 53954.10082, 1000]
    - [non_expert_demos, 83.27403145, 49727.48387, 1000]
    - [non_expert_demos, 183.4977151, 47331.58044, 1000]
    - [non_expert_demos, 865.8041401, 59134.83843, 1000]
    - [non_expert_demos, 924.2214697, 56852.19335, 1000]
    - [non_expert_demos, 443.7344638, 63800.33101, 1000]
    - [non_expert_demos, 219.4157856, 49277.87586, 1000]
    - [non_expert_demos, 722.5765014, 54581.56843, 1000]
    - [non_expert_demos, 821.9534999, 81896.82721, 1000]
    - [non_expert_demos, 995.8941649, 65323.10516, 1000]
    - [non_expert_demos, 917.2041509, 64613.15687, 1000]
    - [non_expert_demos, 1038.934101, 74113.41239, 1000]
    - [non_expert_demos, 1173.567872, 71269.56043, 1000]
    - [non_expert_demos, 543.2635738, 52699.49646, 1000]
    - [non_expert_demos, 914.2767352, 68388.86586, 1000]
    - [non_expert_demos, 817.162339, 74446.18866, 1000]
    - [non_expert_demos, 1190.050936, 77171.35372, 1000]
    - [non_expert_demos, 761.1889444, 73463.96656, 1000]
    - [learner_rollouts, 2365.541359, 181266.0974, 1000]
    - [learner_rollouts, 2199.745665, 170497.2378, 1000]
    - [learner_rollouts, 2856.579819, 200024.7687, 1000]
    - [learner_rollouts, 2713.963386, 196118.1999, 1000]
    - [learner_rollouts, 3359.036632, 216393.4832, 1000]
    - [learner_rollouts, 2660.535638, 193245.517, 1000]
    - [learner_rollouts, 3424.654794, 221067.6229, 1000]
    - [learner_rollouts, 2998.658034, 205167.3222, 1000]
    - [learner_rollouts, 1871.216, 158847.0872, 1000]
    - [learner_rollouts, 2425.350115, 185930.8141, 1000]
    - [learner_rollouts, 2786.343441, 201338.5814, 1000]
    - [learner_rollouts, 3091.637931, 211985.1938, 1000]
    - [learner_rollouts, 2988.220992, 205635.8331, 1000]
    - [learner_rollouts, 3262.83922, 212902.8245, 1000]
    - [learner_rollouts, 3398.874042, 218837.9176, 1000]
    - [learner_rollouts, 3340.175774, 217048.1976, 1000]
    - [learner_rollouts, 2939.878785, 203031.979, 1000]
    - [learner_rollouts, 2376.683614, 183439.3335, 1000]
    - [learner_rollouts, 3108.360652, 212756.9842, 1000]
    - [learner_rollouts, 2988.300091, 210643.6516, 1000]
    - [learner_rollouts, 3364.933736, 222066.2898, 1000]
    - [learner_rollouts, 2740.685515, 196467.9798, 1000]
    - [learner_rollouts, 3216.149101, 210424.3733, 1000]
    - [learner_rollouts, 3431.476834, 226741.342, 1000]
    - [learner_rollouts, 3002.777773, 205870.4685, 1000]
    - [learner_rollouts, 3221.59175, 219935.1859, 1000]
    - [learner_rollouts, 1764.965921, 139694.3128, 1000]
    - [learner_rollouts, 1856.493371, 162762.6617, 1000]
    - [learner_rollouts, 2877.673104, 204960.7535, 1000]
    - [learner_rollouts, 1017.298266, 103823.8009, 1000]
    - [learner_rollouts, 2627.899165, 193564.0819, 1000]
    - [learner_rollouts, 3300.516241, 221766.8343, 1000]
    - [learner_rollouts, 2421.132637, 186391.93, 1000]
    - [learner_rollouts, 1750.82891, 156082.9979, 1000]
    - [learner_rollouts, 3076.093044, 208473.7597, 1000]
    - [learner_rollouts, 3019.865125, 211421.9058, 1000]
    - [learner_rollouts, 1707.634867, 132799.8691, 1000]
    - [learner_rollouts, 2580.971256, 192406.5017, 1000]
    - [learner_rollouts, 1114.54157, 96744.67686, 1000]
    - [learner_rollouts, 2356.049248, 182144.6273, 1000]
    - [learner_rollouts, 2943.771403, 200691.4459, 1000]
    - [learner_rollouts, 3495.343247, 222820.8981, 1000]
    - [learner_rollouts, 2531.206667, 187797.6534, 1000]
    - [learner_rollouts, 2890.442606, 204172.5133, 1000]
    - [learner_rollouts, 2425.457976, 178856.6181, 1000]
    - [learner_rollouts, 3160.216923, 217109.0128, 1000]
    - [learner_rollouts, 3237.143152, 219388.7272, 1000]
    - [learner_rollouts, 2970.807373, 207430.7103, 1000]
    - [learner_rollouts, 2607.233262, 191060.4412, 1000]
    - [learner_rollouts, 2593.739898, 190687.0077, 1000]
wasserstein:
  w1: 0.82576396
  w2: 0.8819387667
  states_per_set: 1000
  expert_states_available: 139000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 10.74854086

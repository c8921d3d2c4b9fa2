# treward evaluate --reward runs/w2_long_ext_induction_trajectory_seed2/reward.yaml --policy runs/w2_long_ext_induction_trajectory_seed2/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 211.1*rootx_vel + 4.015*rootz_vel - 2.614*rooty_vel + 57.87*rootx_vel*rootz_vel - 13.62*rootx_vel*rooty_vel + 112*rootz_vel*rooty_vel + 641*rootx_vel*rootz_vel*rooty_vel - 10.41*foot_left_joint - 174*foot_left_joint*rootx_vel + 132.2*rootz - 2.27*thigh_joint_vel + 7.34*foot_left_joint_vel - 3.744*rootz*thigh_joint_vel + 21.18*rootz*foot_left_joint_vel - 22.61*thigh_joint_vel*foot_left_joint_vel - 62.26*rootz*thigh_joint_vel*foot_left_joint_vel + 168.8*foot_left_joint^2 + 132.5*foot_joint^2 + 11.38*rootz*foot_joint*foot_left_joint_vel + 1648*rootz^2*rooty - 182.5*thigh_left_joint*rooty_vel*thigh_joint_vel + 12.99*leg_joint_vel*foot_joint_vel*leg_left_joint_vel + 10.4*rootz*thigh_joint_vel*foot_joint_vel + 5.358*thigh_joint_vel*foot_joint_vel
reward_parameters: 24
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
  policy_file: runs/w2_long_ext_induction_trajectory_seed2/policy.bin
  pooled:
    episodes: 5
    return_mean: 2822.227004
    return_std: 222.9447254
    mean_x_velocity: 1.82849651
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 2822.227004
        return_std: 222.9447254
        mean_x_velocity: 1.82849651
        mean_length: 1000
        returns: [2804.192378, 3115.347889, 3032.51195, 2568.045943, 2591.036861]
        x_velocities: [1.80747636, 2.133676731, 2.035703147, 1.571322134, 1.594304177]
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
  episodes: 150
  return_mean: 3757.410198
  return_std: 795.5161356
expert_reference: expert_demos
expert_return: 3757.410198
return_ratio: 0.7511096355
learned_return_gap: 21537.45741
correlation:
  pearson: 0.9838962262
  pearson_without_learner: 0.9833733327
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 164071.4424, 1000]
    - [expert_policy_rollouts, 4050.522506, 165044.3038, 1000]
    - [expert_policy_rollouts, 4010.569142, 165911.5528, 1000]
    - [expert_policy_rollouts, 4047.351904, 165276.4677, 1000]
    - [expert_policy_rollouts, 328.8863782, 55910.99579, 1000]
    - [expert_policy_rollouts, 3809.318722, 162756.039, 1000]
    - [expert_policy_rollouts, 3953.900277, 163421.1021, 1000]
    - [expert_policy_rollouts, 4059.816216, 165946.7257, 1000]
    - [expert_policy_rollouts, 3920.216514, 162743.0942, 1000]
    - [expert_policy_rollouts, -2.757472406, 51162.27297, 1000]
    - [expert_policy_rollouts, 4013.680264, 166022.6493, 1000]
    - [expert_policy_rollouts, 3974.038183, 164111.3841, 1000]
    - [expert_policy_rollouts, 4011.498884, 164829.309, 1000]
    - [expert_policy_rollouts, 3944.35213, 164007.1867, 1000]
    - [expert_policy_rollouts, 3895.089067, 159221.2166, 1000]
    - [expert_policy_rollouts, 3852.025176, 163097.864, 1000]
    - [expert_policy_rollouts, 3985.930231, 165241.8775, 1000]
    - [expert_policy_rollouts, 3933.24386, 160795.8589, 1000]
    - [expert_policy_rollouts, 3948.465411, 162793.4495, 1000]
    - [expert_policy_rollouts, 122.7382898, 52622.9227, 1000]
    - [expert_policy_rollouts, 3961.050537, 165248.4901, 1000]
    - [expert_policy_rollouts, 3967.605994, 165324.516, 1000]
    - [expert_policy_rollouts, 4025.30083, 165883.4592, 1000]
    - [expert_policy_rollouts, 4038.710449, 166556.9669, 1000]
    - [expert_policy_rollouts, 3841.864613, 162461.9678, 1000]
    - [expert_policy_rollouts, 3983.674712, 165366.664, 1000]
    - [expert_policy_rollouts, 3308.229192, 143072.5057, 1000]
    - [expert_policy_rollouts, 219.944023, 57838.2527, 1000]
    - [expert_policy_rollouts, 3982.719011, 164758.6363, 1000]
    - [expert_policy_rollouts, 3763.879409, 160940.6441, 1000]
    - [expert_policy_rollouts, 3990.146662, 164950.838, 1000]
    - [expert_policy_rollouts, 90.78321268, 53994.1793, 1000]
    - [expert_policy_rollouts, 3975.686563, 164131.5147, 1000]
    - [expert_policy_rollouts, 3939.644988, 164548.5559, 1000]
    - [expert_policy_rollouts, 4021.606339, 165139.2534, 1000]
    - [expert_policy_rollouts, 3863.536949, 162650.8014, 1000]
    - [expert_policy_rollouts, 3887.758608, 163175.1719, 1000]
    - [expert_policy_rollouts, 4052.26412, 165973.4633, 1000]
    - [expert_policy_rollouts, 3946.702148, 165238.7162, 1000]
    - [expert_policy_rollouts, 4035.719208, 166207.7461, 1000]
    - [expert_policy_rollouts, 4089.728085, 167024.5578, 1000]
    - [expert_policy_rollouts, 4035.218804, 165385.1902, 1000]
    - [expert_policy_rollouts, 4031.727799, 165418.4445, 1000]
    - [expert_policy_rollouts, 4036.115469, 165607.3407, 1000]
    - [expert_policy_rollouts, 3646.560069, 154827.7952, 1000]
    - [expert_policy_rollouts, 3977.885922, 165253.9903, 1000]
    - [expert_policy_rollouts, 4031.24677, 165755.7295, 1000]
    - [expert_policy_rollouts, 3952.984449, 165108.2353, 1000]
    - [expert_policy_rollouts, 4007.579286, 166087.9123, 1000]
    - [expert_policy_rollouts, 3952.079269, 163877.6232, 1000]
    - [non_expert_demos, 1120.359104, 79257.22545, 1000]
    - [non_expert_demos, 278.0873761, 56555.12231, 1000]
    - [non_expert_demos, 943.4826739, 119297.7676, 1000]
    - [non_expert_demos, 1664.709049, 94479.44536, 1000]
    - [non_expert_demos, 904.8202862, 69623.83528, 1000]
    - [non_expert_demos, 703.5976451, 67142.91852, 1000]
    - [non_expert_demos, 57.64397279, 39207.56694, 1000]
    - [non_expert_demos, 1178.809541, 85494.40594, 1000]
    - [non_expert_demos, 983.7467352, 111441.6929, 1000]
    - [non_expert_demos, 159.695959, 53970.92516, 1000]
    - [non_expert_demos, 854.2715026, 73134.7427, 1000]
    - [non_expert_demos, 1263.081185, 104054.779, 1000]
    - [non_expert_demos, 790.5053699, 70522.63006, 1000]
    - [non_expert_demos, 864.2927702, 66126.02901, 1000]
    - [non_expert_demos, 680.0138701, 63912.84462, 1000]
    - [non_expert_demos, 1306.722745, 88527.72903, 1000]
    - [non_expert_demos, 831.3384096, 105501.1688, 1000]
    - [non_expert_demos, 1011.817843, 74667.79343, 1000]
    - [non_expert_demos, 976.5769086, 72298.6226, 1000]
    - [non_expert_demos, 1313.924461, 113544.0851, 1000]
    - [non_expert_demos, 950.5543833, 82442.13362, 1000]
    - [non_expert_demos, 886.2406551, 78773.79829, 1000]
    - [non_expert_demos, 909.4759795, 79802.09777, 1000]
    - [non_expert_demos, 694.931311, 69540.63413, 1000]
    - [non_expert_demos, 1028.806988, 77416.48663, 1000]
    - [non_expert_demos, 1031.115207, 87986.86744, 1000]
    - [non_expert_demos, 875.0306982, 69831.0634, 1000]
    - [non_expert_demos, 887.1259189, 73686.94163, 1000]
    - [non_expert_demos, 1163.803653, 90445.033, 1000]
    - [non_expert_demos, 883.1051273, 72502.63658, 1000]
    - [non_expert_demos, 804.2867271, 69872.60835, 1000]
    - [non_expert_demos, 522.3901396, 66978.6653, 1000]
    - [non_expert_demos, 228.4655711, 58406.47486, 1000]
    - [non_expert_demos, 83.27403145, 55852.20647, 1000]
    - [non_expert_demos, 183.4977151, 54050.07291, 1000]
    - [non_expert_demos, 865.8041401, 70066.83782, 1000]
    - [non_expert_demos, 924.2214697, 67369.37823, 1000]
    - [non_expert_demos, 443.7344638, 64586.93226, 1000]
    - [non_expert_demos, 219.4157856, 56519.1873, 1000]
    - [non_expert_demos, 722.5765014, 68555.59107, 1000]
    - [non_expert_demos, 821.9534999, 104898.4362, 1000]
    - [non_expert_demos, 995.8941649, 71029.74858, 1000]
    - [non_expert_demos, 917.2041509, 73129.22028, 1000]
    - [non_expert_demos, 1038.934101, 75431.92153, 1000]
    - [non_expert_demos, 1173.567872, 75331.11855, 1000]
    - [non_expert_demos, 543.2635738, 65308.1273, 1000]
    - [non_expert_demos, 914.2767352, 74332.43636, 1000]
    - [non_expert_demos, 817.162339, 94491.3691, 1000]
    - [non_expert_demos, 1190.050936, 79383.75959, 1000]
    - [non_expert_demos, 761.1889444, 72531.84402, 1000]
    - [learner_rollouts, 3123.116557, 142003.4809, 1000]
    - [learner_rollouts, 2766.576692, 135291.3652, 1000]
    - [learner_rollouts, 3140.216752, 141319.204, 1000]
    - [learner_rollouts, 2826.594403, 136671.5613, 1000]
    - [learner_rollouts, -656.8205318, 41114.93115, 1000]
    - [learner_rollouts, 2787.581528, 136422.3197, 1000]
    - [learner_rollouts, 3021.21503, 139798.6877, 1000]
    - [learner_rollouts, 2893.482275, 137599.9436, 1000]
    - [learner_rollouts, 2788.978344, 135598.2468, 1000]
    - [learner_rollouts, 3083.355868, 142093.9351, 1000]
    - [learner_rollouts, 2915.653639, 138458.6694, 1000]
    - [learner_rollouts, 2954.229265, 139944.4206, 1000]
    - [learner_rollouts, 2634.286923, 133058.3763, 1000]
    - [learner_rollouts, 3243.423597, 144110.3639, 1000]
    - [learner_rollouts, 2648.331004, 133347.9623, 1000]
    - [learner_rollouts, 2689.180132, 134983.0136, 1000]
    - [learner_rollouts, 2944.087845, 139269.6234, 1000]
    - [learner_rollouts, 2899.034786, 136854.2073, 1000]
    - [learner_rollouts, 2843.697344, 136281.6276, 1000]
    - [learner_rollouts, 3123.70826, 142475.4315, 1000]
    - [learner_rollouts, 2182.377607, 122837.2148, 1000]
    - [learner_rollouts, 3001.992405, 138833.4513, 1000]
    - [learner_rollouts, 2761.001196, 135390.8107, 1000]
    - [learner_rollouts, 3132.536131, 140848.1944, 1000]
    - [learner_rollouts, 3012.201846, 140469.9407, 1000]
    - [learner_rollouts, 2952.229245, 138679.2205, 1000]
    - [learner_rollouts, 2776.200543, 136779.996, 1000]
    - [learner_rollouts, 2741.05851, 136074.8316, 1000]
    - [learner_rollouts, 2918.183728, 139229.5935, 1000]
    - [learner_rollouts, 3213.221533, 143567.1658, 1000]
    - [learner_rollouts, 2102.254402, 122872.253, 1000]
    - [learner_rollouts, 3414.354237, 145800.6653, 1000]
    - [learner_rollouts, 2806.046717, 136025.027, 1000]
    - [learner_rollouts, 3043.706514, 140246.9075, 1000]
    - [learner_rollouts, 3056.826786, 140212.2341, 1000]
    - [learner_rollouts, 2859.622451, 138952.83, 1000]
    - [learner_rollouts, 2857.395165, 137017.7971, 1000]
    - [learner_rollouts, -605.808184, 39871.62979, 1000]
    - [learner_rollouts, 2754.172621, 134951.6012, 1000]
    - [learner_rollouts, 2945.963986, 140070.0012, 1000]
    - [learner_rollouts, 3032.857819, 140295.8888, 1000]
    - [learner_rollouts, 2651.417789, 132608.7328, 1000]
    - [learner_rollouts, 2821.229639, 137169.2926, 1000]
    - [learner_rollouts, 3053.568196, 140099.1764, 1000]
    - [learner_rollouts, 2483.916245, 131677.3453, 1000]
    - [learner_rollouts, 2879.71701, 136844.0346, 1000]
    - [learner_rollouts, 2970.897098, 139129.2717, 1000]
    - [learner_rollouts, 3090.670691, 141182.3026, 1000]
    - [learner_rollouts, 3119.883823, 141844.0285, 1000]
    - [learner_rollouts, 2738.048083, 134793.8945, 1000]
wasserstein:
  w1: 0.728317088
  w2: 0.8291977162
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 15.46039106

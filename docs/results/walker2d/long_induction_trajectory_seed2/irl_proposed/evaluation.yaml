# treward evaluate --reward runs/w2_long_ext_induction_trajectory_seed2/reward.yaml --policy runs/w2_long_ext_induction_trajectory_seed2/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 211.1*rootx_vel + 4.015*rootz_vel - 2.614*rooty_vel + 57.87*rootx_vel*rootz_vel - 13.62*rootx_vel*rooty_vel + 112*rootz_vel*rooty_vel + 641*rootx_vel*rootz_vel*rooty_vel - 10.41*foot_left_joint - 174*foot_left_joint*rootx_vel + 132.2*rootz - 2.27*thigh_joint_vel + 7.34*foot_left_joint_vel - 3.744*rootz*thigh_joint_vel + 21.18*rootz*foot_left_joint_vel - 22.61*thigh_joint_vel*foot_left_joint_vel - 62.26*rootz*thigh_joint_vel*foot_left_joint_vel + 168.8*foot_left_joint^2 + 132.5*foot_joint^2 + 11.38*rootz*foot_joint*foot_left_joint_vel + 1648*rootz^2*rooty - 182.5*thigh_left_joint*rooty_vel*thigh_joint_vel + 12.99*leg_joint_vel*foot_joint_vel*leg_left_joint_vel + 10.4*rootz*thigh_joint_vel*foot_joint_vel + 5.358*thigh_joint_vel*foot_joint_vel
reward_parameters: 24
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
  policy_file: runs/w2_long_ext_induction_trajectory_seed2/policy.bin
  pooled:
    episodes: 30
    return_mean: 2860.506135
    return_std: 148.4937849
    mean_x_velocity: 1.863732554
    mean_length: 1000
  std_of_seed_means: 14.73583255
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2858.659805
        return_std: 134.3930295
        mean_x_velocity: 1.861870637
        mean_length: 1000
        returns: [2807.584714, 2976.177625, 2921.150246, 2976.092384, 2645.011059, 2846.795719, 2953.859168, 2680.268954, 3059.953292, 2719.704886]
        x_velocities: [1.810818039, 1.979379667, 1.924320049, 1.979369205, 1.648276838, 1.849985522, 1.957034769, 1.683495579, 2.063113569, 1.722913135]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2843.452636
        return_std: 166.3490952
        mean_x_velocity: 1.846697056
        mean_length: 1000
        returns: [2848.185453, 3019.740077, 2877.349315, 2737.430308, 2866.389379, 2766.507684, 2714.452207, 2978.410255, 3121.315266, 2504.746416]
        x_velocities: [1.851365348, 2.022934349, 1.880655649, 1.740589358, 1.869566457, 1.769712256, 1.717670281, 1.981777015, 2.12463804, 1.508061808]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2879.405964
        return_std: 140.5925684
        mean_x_velocity: 1.88262997
        mean_length: 1000
        returns: [2911.510497, 2945.214151, 2689.318092, 2761.643201, 2830.507008, 3201.828017, 2782.705058, 2792.13694, 2862.98392, 3016.212752]
        x_velocities: [1.914700946, 1.948366119, 1.692546753, 1.764888928, 1.833765225, 2.205075771, 1.785959628, 1.795334226, 1.866177226, 2.019484877]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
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
  episodes: 150
  return_mean: 3757.410198
  return_std: 795.5161356
expert_reference: expert_demos
expert_return: 3757.410198
return_ratio: 0.7612972723
learned_return_gap: 20555.24781
correlation:
  pearson: 0.981141224
  pearson_without_learner: 0.9836522092
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 166314.3781, 1000]
    - [expert_policy_rollouts, 4048.83688, 166299.8586, 1000]
    - [expert_policy_rollouts, 4053.739877, 166957.5171, 1000]
    - [expert_policy_rollouts, 3987.177222, 165335.0726, 1000]
    - [expert_policy_rollouts, 4065.961421, 165918.0396, 1000]
    - [expert_policy_rollouts, 4028.249693, 166205.4551, 1000]
    - [expert_policy_rollouts, 3982.894051, 165609.2818, 1000]
    - [expert_policy_rollouts, 4002.251265, 165626.2531, 1000]
    - [expert_policy_rollouts, 4014.063106, 165652.9834, 1000]
    - [expert_policy_rollouts, 4052.409166, 166673.9694, 1000]
    - [expert_policy_rollouts, 3962.09528, 164909.5943, 1000]
    - [expert_policy_rollouts, 4063.423989, 167411.4273, 1000]
    - [expert_policy_rollouts, 4010.436724, 166207.0572, 1000]
    - [expert_policy_rollouts, 3930.593707, 164742.2644, 1000]
    - [expert_policy_rollouts, 4070.143932, 166388.3923, 1000]
    - [expert_policy_rollouts, 4016.739864, 164409.5164, 1000]
    - [expert_policy_rollouts, 3961.943453, 164814.7436, 1000]
    - [expert_policy_rollouts, 4006.988812, 166035.692, 1000]
    - [expert_policy_rollouts, 4045.281598, 167066.686, 1000]
    - [expert_policy_rollouts, 4100.162949, 167037.4035, 1000]
    - [expert_policy_rollouts, 3956.858125, 164931.7062, 1000]
    - [expert_policy_rollouts, 4035.380463, 166423.7387, 1000]
    - [expert_policy_rollouts, 4046.900368, 166429.4101, 1000]
    - [expert_policy_rollouts, 4051.313586, 166661.3498, 1000]
    - [expert_policy_rollouts, 4014.125316, 166456.7886, 1000]
    - [expert_policy_rollouts, 4092.590881, 167395.8103, 1000]
    - [expert_policy_rollouts, 4025.654182, 165902.66, 1000]
    - [expert_policy_rollouts, 4041.784137, 166585.1437, 1000]
    - [expert_policy_rollouts, 4029.548184, 166726.5947, 1000]
    - [expert_policy_rollouts, 4052.981994, 166431.4192, 1000]
    - [expert_policy_rollouts, 4033.013824, 166941.0884, 1000]
    - [expert_policy_rollouts, 4046.21099, 166260.1365, 1000]
    - [expert_policy_rollouts, 4001.231432, 165370.8073, 1000]
    - [expert_policy_rollouts, 4016.972984, 166178.4581, 1000]
    - [expert_policy_rollouts, 4044.068936, 166315.4119, 1000]
    - [expert_policy_rollouts, 3979.044438, 164352.6914, 1000]
    - [expert_policy_rollouts, 4005.635159, 165991.13, 1000]
    - [expert_policy_rollouts, 4065.203026, 167020.0131, 1000]
    - [expert_policy_rollouts, 3986.72055, 165103.5701, 1000]
    - [expert_policy_rollouts, 4004.530761, 165809.3243, 1000]
    - [expert_policy_rollouts, 3989.665755, 164598.6692, 1000]
    - [expert_policy_rollouts, 4016.834086, 166038.2122, 1000]
    - [expert_policy_rollouts, 4002.071921, 165234.013, 1000]
    - [expert_policy_rollouts, 4096.994205, 167616.5469, 1000]
    - [expert_policy_rollouts, 4064.99352, 166888.1784, 1000]
    - [expert_policy_rollouts, 4049.110631, 166400.2022, 1000]
    - [expert_policy_rollouts, 4070.198575, 167239.6781, 1000]
    - [expert_policy_rollouts, 3987.933218, 164876.0774, 1000]
    - [expert_policy_rollouts, 3994.965658, 165785.017, 1000]
    - [expert_policy_rollouts, 4056.674163, 166424.498, 1000]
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
    - [learner_rollouts, 2695.586006, 134158.2792, 1000]
    - [learner_rollouts, 2744.269994, 134870.0399, 1000]
    - [learner_rollouts, 2822.832083, 136109.4555, 1000]
    - [learner_rollouts, 2833.482085, 136998.3871, 1000]
    - [learner_rollouts, 2819.31709, 137193.2421, 1000]
    - [learner_rollouts, 2854.806253, 136629.2272, 1000]
    - [learner_rollouts, 2837.977915, 137107.011, 1000]
    - [learner_rollouts, 2604.53605, 131646.9254, 1000]
    - [learner_rollouts, 2690.054004, 134317.0274, 1000]
    - [learner_rollouts, 2581.278363, 132453.1006, 1000]
    - [learner_rollouts, 2886.032992, 137727.6467, 1000]
    - [learner_rollouts, 2704.444549, 134492.7784, 1000]
    - [learner_rollouts, 3112.898872, 141968.9766, 1000]
    - [learner_rollouts, 2637.203371, 133837.0833, 1000]
    - [learner_rollouts, 2784.576912, 135907.72, 1000]
    - [learner_rollouts, 2791.936693, 135934.1728, 1000]
    - [learner_rollouts, 2814.055992, 136107.473, 1000]
    - [learner_rollouts, 2765.778111, 135688.8599, 1000]
    - [learner_rollouts, 2865.110753, 137566.7496, 1000]
    - [learner_rollouts, 2823.558322, 136642.7893, 1000]
    - [learner_rollouts, 3310.747479, 144791.3624, 1000]
    - [learner_rollouts, 2925.952985, 138393.2553, 1000]
    - [learner_rollouts, 2577.609253, 133206.5671, 1000]
    - [learner_rollouts, 2822.643664, 136884.3656, 1000]
    - [learner_rollouts, 2860.492223, 136830.214, 1000]
    - [learner_rollouts, 2690.238292, 134236.5998, 1000]
    - [learner_rollouts, 2840.121828, 138251.5374, 1000]
    - [learner_rollouts, 2792.639955, 135644.5849, 1000]
    - [learner_rollouts, 2860.659851, 137349.1957, 1000]
    - [learner_rollouts, 215.6515958, 30520.92467, 309]
    - [learner_rollouts, 2685.349961, 134123.7986, 1000]
    - [learner_rollouts, 2419.252105, 131164.7914, 1000]
    - [learner_rollouts, 2778.623104, 135201.5673, 1000]
    - [learner_rollouts, 2945.73373, 138619.292, 1000]
    - [learner_rollouts, 2715.483575, 135414.1889, 1000]
    - [learner_rollouts, 2951.725879, 138733.781, 1000]
    - [learner_rollouts, 2814.845226, 136930.727, 1000]
    - [learner_rollouts, 2727.284471, 134475.6013, 1000]
    - [learner_rollouts, 2789.935029, 136367.3201, 1000]
    - [learner_rollouts, 2674.717564, 133709.2958, 1000]
    - [learner_rollouts, 2829.909922, 136503.9947, 1000]
    - [learner_rollouts, 2877.648333, 138408.2468, 1000]
    - [learner_rollouts, 2644.515851, 133118.2781, 1000]
    - [learner_rollouts, 2900.733307, 138161.8473, 1000]
    - [learner_rollouts, 2722.056366, 134386.3947, 1000]
    - [learner_rollouts, 2786.663179, 136986.4839, 1000]
    - [learner_rollouts, 2754.900523, 135554.9571, 1000]
    - [learner_rollouts, 2764.384102, 135581.1693, 1000]
    - [learner_rollouts, 2879.337303, 138114.4413, 1000]
    - [learner_rollouts, 2717.029431, 134995.6616, 1000]
wasserstein:
  w1: 0.7498054939
  w2: 0.8493361501
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 22.25675908

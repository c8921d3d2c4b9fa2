# treward evaluate --reward runs/w2_induction_trajectory_seed0/reward.yaml --policy runs/w2_induction_trajectory_seed0/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 167.5*rootx_vel + 4.384*rootz_vel - 1.902*rooty_vel + 42.95*rootx_vel*rootz_vel - 1.577*rootx_vel*rooty_vel + 78.4*rootz_vel*rooty_vel + 454*rootx_vel*rootz_vel*rooty_vel - 12.76*foot_left_joint - 149.2*foot_left_joint*rootx_vel + 129.1*rootz - 1.677*thigh_joint_vel + 4.397*foot_left_joint_vel - 2.156*rootz*thigh_joint_vel + 12.64*rootz*foot_left_joint_vel - 15.03*thigh_joint_vel*foot_left_joint_vel - 41.81*rootz*thigh_joint_vel*foot_left_joint_vel + 140.5*foot_left_joint^2 + 125.8*foot_joint^2 + 1104*rootz^2*rooty + 26.02*foot_joint*foot_left_joint*foot_left_joint_vel + 297.7*rootz_vel^2 + 4363*rooty*rootx_vel^2 - 6.727*foot_left_joint*foot_left_joint_vel - 78*thigh_left_joint*rooty_vel*thigh_joint_vel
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
  policy_file: runs/w2_induction_trajectory_seed0/policy.bin
  pooled:
    episodes: 30
    return_mean: 2086.913143
    return_std: 523.3506778
    mean_x_velocity: 1.276766304
    mean_length: 917.2333333
  std_of_seed_means: 151.2527977
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2107.311426
        return_std: 502.8553567
        mean_x_velocity: 1.310717197
        mean_length: 911
        returns: [1583.231567, 1913.67672, 2376.001571, 2516.833924, 2616.698385, 2446.457486, 1002.389419, 2185.388956, 2635.391547, 1797.044688]
        x_velocities: [0.5863149915, 1.207812598, 1.37913263, 1.519743677, 1.619715852, 1.449510158, 1.265817737, 1.188467281, 1.638373535, 1.252283506]
        lengths: [1000, 868, 1000, 1000, 1000, 1000, 443, 1000, 1000, 799]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2261.115861
        return_std: 273.6788223
        mean_x_velocity: 1.264217463
        mean_length: 1000
        returns: [1582.287156, 2514.805799, 2142.027963, 2192.631476, 2050.188003, 2520.601305, 2387.175928, 2495.619822, 2390.579242, 2335.241916]
        x_velocities: [0.5852835694, 1.517794612, 1.145218282, 1.195795234, 1.053392733, 1.523643296, 1.390328599, 1.498752202, 1.393523721, 1.338442385]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1892.312142
        return_std: 652.1441267
        mean_x_velocity: 1.25536425
        mean_length: 840.7
        returns: [1068.664561, 1353.59479, 665.9383771, 2372.105653, 2280.559001, 1471.771338, 2420.470112, 2648.77007, 2367.752082, 2273.49544]
        x_velocities: [0.9357864684, 1.344863749, 1.416250339, 1.375253889, 1.283616871, 0.4750182794, 1.42353185, 1.652041891, 1.370745847, 1.276533321]
        lengths: [553, 578, 276, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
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
return_ratio: 0.5554126468
correlation:
  pearson: 0.9460955892
  pearson_without_learner: 0.9699062859
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 150425.544, 1000]
    - [expert_policy_rollouts, 4048.83688, 150417.7452, 1000]
    - [expert_policy_rollouts, 4053.739877, 151111.4512, 1000]
    - [expert_policy_rollouts, 3987.177222, 149656.3203, 1000]
    - [expert_policy_rollouts, 4065.961421, 150194.009, 1000]
    - [expert_policy_rollouts, 4028.249693, 150368.9604, 1000]
    - [expert_policy_rollouts, 3982.894051, 149764.624, 1000]
    - [expert_policy_rollouts, 4002.251265, 149831.0198, 1000]
    - [expert_policy_rollouts, 4014.063106, 149884.3981, 1000]
    - [expert_policy_rollouts, 4052.409166, 150855.0281, 1000]
    - [expert_policy_rollouts, 3962.09528, 149220.8317, 1000]
    - [expert_policy_rollouts, 4063.423989, 151632.765, 1000]
    - [expert_policy_rollouts, 4010.436724, 150500.7196, 1000]
    - [expert_policy_rollouts, 3930.593707, 148973.0763, 1000]
    - [expert_policy_rollouts, 4070.143932, 150487.0621, 1000]
    - [expert_policy_rollouts, 4016.739864, 148637.2347, 1000]
    - [expert_policy_rollouts, 3961.943453, 149061.9106, 1000]
    - [expert_policy_rollouts, 4006.988812, 150196.4966, 1000]
    - [expert_policy_rollouts, 4045.281598, 151303.7988, 1000]
    - [expert_policy_rollouts, 4100.162949, 151179.81, 1000]
    - [expert_policy_rollouts, 3956.858125, 149087.2923, 1000]
    - [expert_policy_rollouts, 4035.380463, 150638.5454, 1000]
    - [expert_policy_rollouts, 4046.900368, 150764.4949, 1000]
    - [expert_policy_rollouts, 4051.313586, 150787.2888, 1000]
    - [expert_policy_rollouts, 4014.125316, 150685.2473, 1000]
    - [expert_policy_rollouts, 4092.590881, 151512.4688, 1000]
    - [expert_policy_rollouts, 4025.654182, 150036.5305, 1000]
    - [expert_policy_rollouts, 4041.784137, 150835.0952, 1000]
    - [expert_policy_rollouts, 4029.548184, 151053.1544, 1000]
    - [expert_policy_rollouts, 4052.981994, 150549.3877, 1000]
    - [expert_policy_rollouts, 4033.013824, 151085.6534, 1000]
    - [expert_policy_rollouts, 4046.21099, 150242.055, 1000]
    - [expert_policy_rollouts, 4001.231432, 149510.1966, 1000]
    - [expert_policy_rollouts, 4016.972984, 150328.9411, 1000]
    - [expert_policy_rollouts, 4044.068936, 150452.9896, 1000]
    - [expert_policy_rollouts, 3979.044438, 148798.4395, 1000]
    - [expert_policy_rollouts, 4005.635159, 150300.1154, 1000]
    - [expert_policy_rollouts, 4065.203026, 151132.597, 1000]
    - [expert_policy_rollouts, 3986.72055, 149414.6011, 1000]
    - [expert_policy_rollouts, 4004.530761, 149959.255, 1000]
    - [expert_policy_rollouts, 3989.665755, 148952.8242, 1000]
    - [expert_policy_rollouts, 4016.834086, 150305.0242, 1000]
    - [expert_policy_rollouts, 4002.071921, 149497.2743, 1000]
    - [expert_policy_rollouts, 4096.994205, 151742.6965, 1000]
    - [expert_policy_rollouts, 4064.99352, 151033.4513, 1000]
    - [expert_policy_rollouts, 4049.110631, 150601.8479, 1000]
    - [expert_policy_rollouts, 4070.198575, 151389.7755, 1000]
    - [expert_policy_rollouts, 3987.933218, 149209.1064, 1000]
    - [expert_policy_rollouts, 3994.965658, 149959.802, 1000]
    - [expert_policy_rollouts, 4056.674163, 150524.2551, 1000]
    - [non_expert_demos, 1120.359104, 75877.94198, 1000]
    - [non_expert_demos, 278.0873761, 53352.09338, 1000]
    - [non_expert_demos, 943.4826739, 112541.8936, 1000]
    - [non_expert_demos, 1664.709049, 94562.85623, 1000]
    - [non_expert_demos, 904.8202862, 66717.69491, 1000]
    - [non_expert_demos, 703.5976451, 62628.38275, 1000]
    - [non_expert_demos, 57.64397279, 38063.93607, 1000]
    - [non_expert_demos, 1178.809541, 80809.95438, 1000]
    - [non_expert_demos, 983.7467352, 116005.5204, 1000]
    - [non_expert_demos, 159.695959, 51412.19156, 1000]
    - [non_expert_demos, 854.2715026, 71303.88093, 1000]
    - [non_expert_demos, 1263.081185, 109955.3965, 1000]
    - [non_expert_demos, 790.5053699, 66907.90692, 1000]
    - [non_expert_demos, 864.2927702, 62377.68145, 1000]
    - [non_expert_demos, 680.0138701, 59360.83977, 1000]
    - [non_expert_demos, 1306.722745, 88162.44544, 1000]
    - [non_expert_demos, 831.3384096, 109444.341, 1000]
    - [non_expert_demos, 1011.817843, 69538.96855, 1000]
    - [non_expert_demos, 976.5769086, 67391.16091, 1000]
    - [non_expert_demos, 1313.924461, 120181.8026, 1000]
    - [non_expert_demos, 950.5543833, 81690.18173, 1000]
    - [non_expert_demos, 886.2406551, 75174.77267, 1000]
    - [non_expert_demos, 909.4759795, 84197.60626, 1000]
    - [non_expert_demos, 694.931311, 64763.15692, 1000]
    - [non_expert_demos, 1028.806988, 72333.56284, 1000]
    - [non_expert_demos, 1031.115207, 82938.43231, 1000]
    - [non_expert_demos, 875.0306982, 65136.58397, 1000]
    - [non_expert_demos, 887.1259189, 71359.00689, 1000]
    - [non_expert_demos, 1163.803653, 100696.875, 1000]
    - [non_expert_demos, 883.1051273, 67695.65793, 1000]
    - [non_expert_demos, 804.2867271, 65270.34517, 1000]
    - [non_expert_demos, 522.3901396, 63810.05396, 1000]
    - [non_expert_demos, 228.4655711, 55948.45259, 1000]
    - [non_expert_demos, 83.27403145, 52848.76247, 1000]
    - [non_expert_demos, 183.4977151, 50839.84067, 1000]
    - [non_expert_demos, 865.8041401, 67784.35923, 1000]
    - [non_expert_demos, 924.2214697, 63958.2241, 1000]
    - [non_expert_demos, 443.7344638, 61358.88196, 1000]
    - [non_expert_demos, 219.4157856, 53348.49789, 1000]
    - [non_expert_demos, 722.5765014, 64035.39803, 1000]
    - [non_expert_demos, 821.9534999, 99998.83428, 1000]
    - [non_expert_demos, 995.8941649, 65708.42881, 1000]
    - [non_expert_demos, 917.2041509, 70882.91458, 1000]
    - [non_expert_demos, 1038.934101, 70814.60327, 1000]
    - [non_expert_demos, 1173.567872, 72280.95529, 1000]
    - [non_expert_demos, 543.2635738, 62107.38661, 1000]
    - [non_expert_demos, 914.2767352, 70899.03944, 1000]
    - [non_expert_demos, 817.162339, 92310.944, 1000]
    - [non_expert_demos, 1190.050936, 73673.26365, 1000]
    - [non_expert_demos, 761.1889444, 69293.99806, 1000]
    - [learner_rollouts, 1975.766811, 115635.1767, 1000]
    - [learner_rollouts, 2661.200718, 126188.5479, 1000]
    - [learner_rollouts, 2680.595516, 122180.8736, 948]
    - [learner_rollouts, 2487.112483, 122661.0347, 1000]
    - [learner_rollouts, 2525.366139, 125280.4757, 1000]
    - [learner_rollouts, 247.402204, 13238.44866, 124]
    - [learner_rollouts, 1160.612719, 57495.38442, 497]
    - [learner_rollouts, 520.2816993, 33207.40429, 294]
    - [learner_rollouts, 2252.344366, 120566.0976, 1000]
    - [learner_rollouts, 2459.847254, 122850.6237, 1000]
    - [learner_rollouts, 1455.695216, 73594.04626, 608]
    - [learner_rollouts, 2269.943342, 119133.041, 1000]
    - [learner_rollouts, 1117.355003, 55343.88032, 455]
    - [learner_rollouts, 1083.211431, 61227.95659, 529]
    - [learner_rollouts, 2110.057783, 114772.1374, 1000]
    - [learner_rollouts, 2069.544759, 117147.0693, 1000]
    - [learner_rollouts, 2368.580064, 121414.5053, 1000]
    - [learner_rollouts, 1808.999926, 93420.50814, 775]
    - [learner_rollouts, 2276.956963, 117791.0635, 1000]
    - [learner_rollouts, 776.2151972, 44493.06113, 395]
    - [learner_rollouts, 2434.867698, 118715.4294, 974]
    - [learner_rollouts, 2662.226122, 126612.5852, 1000]
    - [learner_rollouts, 1359.44799, 70710.4237, 585]
    - [learner_rollouts, 1350.991629, 64391.78722, 524]
    - [learner_rollouts, 2446.164491, 122676.5547, 1000]
    - [learner_rollouts, 1897.650847, 115444.0056, 1000]
    - [learner_rollouts, 378.9033412, 29963.97422, 286]
    - [learner_rollouts, 561.5047693, 59244.82899, 608]
    - [learner_rollouts, 2273.335259, 119301.5185, 1000]
    - [learner_rollouts, 2725.839266, 126294.8986, 1000]
    - [learner_rollouts, 1536.263266, 102335.4116, 936]
    - [learner_rollouts, 2263.522581, 117291.4988, 966]
    - [learner_rollouts, 550.8004738, 32879.44053, 288]
    - [learner_rollouts, 2190.809636, 119584.6507, 1000]
    - [learner_rollouts, 2447.357182, 121869.2681, 1000]
    - [learner_rollouts, 2329.68295, 119976.6968, 1000]
    - [learner_rollouts, 1585.444856, 82283.60389, 671]
    - [learner_rollouts, 2381.114199, 121077.9501, 1000]
    - [learner_rollouts, 2511.009889, 123459.8906, 1000]
    - [learner_rollouts, 1600.124542, 87865.29394, 738]
    - [learner_rollouts, 1062.743279, 57991.4962, 490]
    - [learner_rollouts, 1887.995616, 114217.1318, 1000]
    - [learner_rollouts, 78.84723095, 13834.58323, 168]
    - [learner_rollouts, 1750.785684, 85371.14989, 704]
    - [learner_rollouts, 2223.6551, 118076.582, 1000]
    - [learner_rollouts, 86.92298834, 13862.7935, 164]
    - [learner_rollouts, 1693.12113, 109208.8528, 1000]
    - [learner_rollouts, 2520.416352, 123436.8693, 1000]
    - [learner_rollouts, 2560.018648, 123657.4801, 1000]
    - [learner_rollouts, 2046.093099, 116275.3317, 1000]
wasserstein:
  w1: 0.7100452028
  w2: 0.8053451473
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 27517
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 21.32420641

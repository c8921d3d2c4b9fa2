# treward evaluate --reward runs/w2_long_drop_unhealthy_target_entropy_-12_seed2/reward.yaml --policy runs/w2_long_drop_unhealthy_target_entropy_-12_seed2/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 260*rootz + 264.7*rootx_vel + 7.009*foot_left_joint_vel + 507.6*rootz*rootx_vel + 19.29*rootz*foot_left_joint_vel + 46.87*rootx_vel*foot_left_joint_vel + 105.9*rootz*rootx_vel*foot_left_joint_vel + 693.5*rootx_vel^2 + 158.6*rootx_vel^2*foot_left_joint_vel - 33.57*foot_left_joint - 1.106*foot_joint_vel + 5.333*leg_left_joint_vel - 27.69*foot_left_joint*foot_joint_vel - 40.17*foot_left_joint*leg_left_joint_vel + 56.63*foot_joint_vel*leg_left_joint_vel - 54.9*foot_left_joint*foot_joint_vel*leg_left_joint_vel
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
  policy_file: runs/w2_long_drop_unhealthy_target_entropy_-12_seed2/policy.bin
  pooled:
    episodes: 30
    return_mean: 1276.568435
    return_std: 1394.261565
    mean_x_velocity: 0.7860249338
    mean_length: 467.8666667
  std_of_seed_means: 280.9141192
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1005.188031
        return_std: 1388.58688
        mean_x_velocity: 0.4343112836
        mean_length: 393.2
        returns: [72.28437094, 3332.982149, 73.95655874, 3191.618191, 248.4264937, 2827.493258, 65.70090979, 81.34615, 76.51956221, 81.55266451]
        x_velocities: [-0.4178227681, 2.336395405, -0.3999104129, 2.19537246, 0.2772775951, 1.831202359, -0.4703718212, -0.3239669837, -0.374123169, -0.3109398279]
        lengths: [125, 1000, 124, 1000, 195, 1000, 125, 121, 123, 119]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1160.994592
        return_std: 1353.027557
        mean_x_velocity: 0.6701348425
        mean_length: 448.3
        returns: [3305.921421, 70.97320877, 2888.72392, 81.26977546, 949.2553898, 3318.254119, 76.56963111, 754.3894479, 86.07143098, 78.51757885]
        x_velocities: [2.309499075, -0.4144547301, 1.892405951, -0.3132507617, 1.196203725, 2.321946754, -0.358038251, 0.6766014981, -0.2731250665, -0.3364397681]
        lengths: [1000, 122, 1000, 119, 433, 1000, 120, 451, 119, 119]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1663.522683
        return_std: 1355.101699
        mean_x_velocity: 1.253628675
        mean_length: 562.1
        returns: [75.92576786, 81.07124539, 2770.606898, 281.0645535, 3190.803572, 1333.298538, 85.1389431, 3381.804149, 2933.77062, 2501.742545]
        x_velocities: [-0.3685877452, -0.3150753982, 2.137786765, 0.6567176283, 2.194306301, 1.908405265, -0.2807943213, 2.385423494, 2.144851271, 2.073253493]
        lengths: [121, 119, 884, 170, 1000, 459, 119, 1000, 934, 815]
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
return_ratio: 0.3220787666
learned_return_gap: 179278.2998
correlation:
  pearson: 0.9965379385
  pearson_without_learner: 0.9956518753
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 285581.293, 1000]
    - [expert_policy_rollouts, 4048.83688, 287063.4253, 1000]
    - [expert_policy_rollouts, 4053.739877, 288126.7398, 1000]
    - [expert_policy_rollouts, 3987.177222, 283135.3064, 1000]
    - [expert_policy_rollouts, 4065.961421, 288430.9239, 1000]
    - [expert_policy_rollouts, 4028.249693, 286052.6807, 1000]
    - [expert_policy_rollouts, 3982.894051, 283746.6534, 1000]
    - [expert_policy_rollouts, 4002.251265, 284195.7699, 1000]
    - [expert_policy_rollouts, 4014.063106, 284613.0366, 1000]
    - [expert_policy_rollouts, 4052.409166, 287040.2409, 1000]
    - [expert_policy_rollouts, 3962.09528, 282056.8375, 1000]
    - [expert_policy_rollouts, 4063.423989, 287775.7326, 1000]
    - [expert_policy_rollouts, 4010.436724, 285857.7367, 1000]
    - [expert_policy_rollouts, 3930.593707, 281486.0921, 1000]
    - [expert_policy_rollouts, 4070.143932, 287957.5348, 1000]
    - [expert_policy_rollouts, 4016.739864, 284721.6851, 1000]
    - [expert_policy_rollouts, 3961.943453, 281699.6009, 1000]
    - [expert_policy_rollouts, 4006.988812, 284882.7767, 1000]
    - [expert_policy_rollouts, 4045.281598, 287332.0536, 1000]
    - [expert_policy_rollouts, 4100.162949, 290489.427, 1000]
    - [expert_policy_rollouts, 3956.858125, 282300.5582, 1000]
    - [expert_policy_rollouts, 4035.380463, 285407.8494, 1000]
    - [expert_policy_rollouts, 4046.900368, 286727.5195, 1000]
    - [expert_policy_rollouts, 4051.313586, 287484.1039, 1000]
    - [expert_policy_rollouts, 4014.125316, 284177.381, 1000]
    - [expert_policy_rollouts, 4092.590881, 289227.2358, 1000]
    - [expert_policy_rollouts, 4025.654182, 285656.0114, 1000]
    - [expert_policy_rollouts, 4041.784137, 286179.7941, 1000]
    - [expert_policy_rollouts, 4029.548184, 285268.3566, 1000]
    - [expert_policy_rollouts, 4052.981994, 286301.5116, 1000]
    - [expert_policy_rollouts, 4033.013824, 285442.7032, 1000]
    - [expert_policy_rollouts, 4046.21099, 286668.0645, 1000]
    - [expert_policy_rollouts, 4001.231432, 284577.5787, 1000]
    - [expert_policy_rollouts, 4016.972984, 284778.7168, 1000]
    - [expert_policy_rollouts, 4044.068936, 286955.0614, 1000]
    - [expert_policy_rollouts, 3979.044438, 282176.6289, 1000]
    - [expert_policy_rollouts, 4005.635159, 284223.286, 1000]
    - [expert_policy_rollouts, 4065.203026, 288667.2317, 1000]
    - [expert_policy_rollouts, 3986.72055, 283243.5985, 1000]
    - [expert_policy_rollouts, 4004.530761, 284227.7792, 1000]
    - [expert_policy_rollouts, 3989.665755, 282736.4641, 1000]
    - [expert_policy_rollouts, 4016.834086, 284089.5254, 1000]
    - [expert_policy_rollouts, 4002.071921, 283507.9397, 1000]
    - [expert_policy_rollouts, 4096.994205, 291000.236, 1000]
    - [expert_policy_rollouts, 4064.99352, 288262.9441, 1000]
    - [expert_policy_rollouts, 4049.110631, 286862.0136, 1000]
    - [expert_policy_rollouts, 4070.198575, 288071.8679, 1000]
    - [expert_policy_rollouts, 3987.933218, 282897.0476, 1000]
    - [expert_policy_rollouts, 3994.965658, 283627.3831, 1000]
    - [expert_policy_rollouts, 4056.674163, 287341.1613, 1000]
    - [non_expert_demos, 1120.359104, 90461.54168, 1000]
    - [non_expert_demos, 278.0873761, 60023.30081, 1000]
    - [non_expert_demos, 943.4826739, 94629.72847, 1000]
    - [non_expert_demos, 1664.709049, 119435.54, 1000]
    - [non_expert_demos, 904.8202862, 66520.42697, 1000]
    - [non_expert_demos, 703.5976451, 61962.29305, 1000]
    - [non_expert_demos, 57.64397279, 37529.36356, 1000]
    - [non_expert_demos, 1178.809541, 103655.4204, 1000]
    - [non_expert_demos, 983.7467352, 92454.21282, 1000]
    - [non_expert_demos, 159.695959, 52309.75945, 1000]
    - [non_expert_demos, 854.2715026, 80248.75749, 1000]
    - [non_expert_demos, 1263.081185, 99502.60088, 1000]
    - [non_expert_demos, 790.5053699, 67581.18036, 1000]
    - [non_expert_demos, 864.2927702, 60228.03966, 1000]
    - [non_expert_demos, 680.0138701, 57685.1515, 1000]
    - [non_expert_demos, 1306.722745, 105104.2933, 1000]
    - [non_expert_demos, 831.3384096, 83305.80239, 1000]
    - [non_expert_demos, 1011.817843, 77966.13718, 1000]
    - [non_expert_demos, 976.5769086, 68095.37102, 1000]
    - [non_expert_demos, 1313.924461, 109695.5402, 1000]
    - [non_expert_demos, 950.5543833, 82825.68239, 1000]
    - [non_expert_demos, 886.2406551, 96372.19469, 1000]
    - [non_expert_demos, 909.4759795, 81738.61641, 1000]
    - [non_expert_demos, 694.931311, 66119.48053, 1000]
    - [non_expert_demos, 1028.806988, 77085.55961, 1000]
    - [non_expert_demos, 1031.115207, 112903.3392, 1000]
    - [non_expert_demos, 875.0306982, 60937.55565, 1000]
    - [non_expert_demos, 887.1259189, 67223.45, 1000]
    - [non_expert_demos, 1163.803653, 84599.43748, 1000]
    - [non_expert_demos, 883.1051273, 77473.85791, 1000]
    - [non_expert_demos, 804.2867271, 62463.91047, 1000]
    - [non_expert_demos, 522.3901396, 71130.30615, 1000]
    - [non_expert_demos, 228.4655711, 63037.9797, 1000]
    - [non_expert_demos, 83.27403145, 58465.42123, 1000]
    - [non_expert_demos, 183.4977151, 54911.01663, 1000]
    - [non_expert_demos, 865.8041401, 65496.82427, 1000]
    - [non_expert_demos, 924.2214697, 62443.56151, 1000]
    - [non_expert_demos, 443.7344638, 74026.97569, 1000]
    - [non_expert_demos, 219.4157856, 57152.04221, 1000]
    - [non_expert_demos, 722.5765014, 60681.14185, 1000]
    - [non_expert_demos, 821.9534999, 91447.30642, 1000]
    - [non_expert_demos, 995.8941649, 72058.60553, 1000]
    - [non_expert_demos, 917.2041509, 71196.96157, 1000]
    - [non_expert_demos, 1038.934101, 83179.77323, 1000]
    - [non_expert_demos, 1173.567872, 78186.77183, 1000]
    - [non_expert_demos, 543.2635738, 59573.95742, 1000]
    - [non_expert_demos, 914.2767352, 75768.51791, 1000]
    - [non_expert_demos, 817.162339, 82845.54235, 1000]
    - [non_expert_demos, 1190.050936, 85296.81618, 1000]
    - [non_expert_demos, 761.1889444, 83493.30914, 1000]
    - [learner_rollouts, 75.17217418, 17376.33366, 123]
    - [learner_rollouts, 3227.431796, 244151.782, 1000]
    - [learner_rollouts, 3280.870715, 239925.9369, 1000]
    - [learner_rollouts, 2993.809676, 218924.5868, 855]
    - [learner_rollouts, 3251.735716, 239825.4459, 1000]
    - [learner_rollouts, 3368.241882, 249267.5693, 1000]
    - [learner_rollouts, 2804.749666, 220216.3237, 1000]
    - [learner_rollouts, 3389.436642, 249904.1465, 1000]
    - [learner_rollouts, 79.57456347, 17200.95897, 120]
    - [learner_rollouts, 82.25849455, 16992.53347, 119]
    - [learner_rollouts, 80.0038378, 17185.10711, 121]
    - [learner_rollouts, 3004.308477, 233098.0739, 1000]
    - [learner_rollouts, 3342.446987, 249188.3324, 1000]
    - [learner_rollouts, 79.94993149, 17002.54018, 120]
    - [learner_rollouts, 74.55328732, 17459.03188, 124]
    - [learner_rollouts, 3181.768489, 237433.4221, 1000]
    - [learner_rollouts, 379.414051, 35246.96476, 212]
    - [learner_rollouts, 75.78232738, 17167.52094, 122]
    - [learner_rollouts, 71.16862234, 16840.55514, 121]
    - [learner_rollouts, 3388.265125, 245146.2573, 1000]
    - [learner_rollouts, 2375.246634, 180573.0475, 794]
    - [learner_rollouts, 81.7262159, 16819.40551, 120]
    - [learner_rollouts, 81.5706658, 16389.10832, 121]
    - [learner_rollouts, 3715.970938, 262418.7657, 1000]
    - [learner_rollouts, 2483.622229, 182799.5392, 790]
    - [learner_rollouts, 3413.009617, 251710.6843, 1000]
    - [learner_rollouts, 68.37482498, 21127.25998, 188]
    - [learner_rollouts, 77.24110074, 16586.1657, 121]
    - [learner_rollouts, 77.78911529, 15977.20695, 116]
    - [learner_rollouts, 103.2442153, 17683.19106, 128]
    - [learner_rollouts, 78.74426502, 16601.38626, 120]
    - [learner_rollouts, 82.13226348, 16918.07753, 119]
    - [learner_rollouts, 84.98595034, 18717.11532, 131]
    - [learner_rollouts, 70.02018982, 16729.3612, 121]
    - [learner_rollouts, 79.52949863, 18157.25118, 126]
    - [learner_rollouts, 3108.703312, 238197.6048, 1000]
    - [learner_rollouts, 76.91800464, 18018.54106, 125]
    - [learner_rollouts, 80.55725772, 17629.03508, 122]
    - [learner_rollouts, 70.88106526, 17023.02784, 122]
    - [learner_rollouts, 75.54629652, 17492.84251, 123]
    - [learner_rollouts, 3017.943566, 222139.6168, 1000]
    - [learner_rollouts, 75.41315757, 17435.90521, 123]
    - [learner_rollouts, 1074.757032, 84777.57703, 419]
    - [learner_rollouts, 68.39180247, 17199.51592, 123]
    - [learner_rollouts, 84.53814244, 17099.15315, 121]
    - [learner_rollouts, 1960.068837, 156812.0179, 669]
    - [learner_rollouts, 243.6486409, 24322.56997, 170]
    - [learner_rollouts, 3284.60284, 241080.2766, 1000]
    - [learner_rollouts, 82.29097085, 16827.1369, 120]
    - [learner_rollouts, 72.24990121, 17472.92747, 123]
wasserstein:
  w1: 0.8396057494
  w2: 0.8865625438
  states_per_set: 1000
  expert_states_available: 139000
  learner_states_available: 14036
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 13.65459684

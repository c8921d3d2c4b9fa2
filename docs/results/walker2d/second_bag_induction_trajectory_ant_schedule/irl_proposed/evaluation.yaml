# treward evaluate --reward runs/w2_second_bag_induction_trajectory_ant_schedule/reward.yaml --policy runs/w2_second_bag_induction_trajectory_ant_schedule/policy.bin --bag bags/walker2d_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 5.324*foot_joint + 154.1*rootx_vel + 0.5937*leg_joint_vel + 15.34*foot_joint*rootx_vel - 20.13*foot_joint*leg_joint_vel + 14.07*rootx_vel*leg_joint_vel - 166.2*foot_joint*rootx_vel*leg_joint_vel - 3.503*rooty_vel - 37.28*foot_joint*rooty_vel - 0.6439*rootx_vel*rooty_vel - 217.5*foot_joint*rootx_vel*rooty_vel - 16.35*foot_left_joint - 134.8*foot_left_joint*rootx_vel + 439.4*rootx_vel^2 - 472.4*foot_left_joint*rootx_vel^2 + 886.8*rootx_vel^3 + 176.2*foot_left_joint^2 + 154.3*foot_joint^2 + 25.51*thigh_joint_vel^2 - 95.37*rootz*thigh_left_joint + 59.6*leg_joint*rooty_vel*foot_joint_vel + 24.52*foot_left_joint_vel^2 + 20.2*thigh_left_joint_vel^2 - 112.4*thigh_left_joint*rooty_vel*thigh_joint_vel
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
  policy_file: runs/w2_second_bag_induction_trajectory_ant_schedule/policy.bin
  pooled:
    episodes: 30
    return_mean: 1550.488321
    return_std: 520.034135
    mean_x_velocity: 2.21178882
    mean_length: 488.9
  std_of_seed_means: 25.92613724
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1514.345641
        return_std: 307.9114142
        mean_x_velocity: 2.168365534
        mean_length: 483.7
        returns: [1452.072072, 1622.723801, 2259.126333, 1624.084934, 1584.206627, 1556.427836, 1196.661108, 1529.12412, 1104.168724, 1214.860855]
        x_velocities: [1.919103074, 2.275070679, 2.221444402, 1.564955134, 2.324503598, 2.329017601, 2.651873964, 2.182600679, 2.319245473, 1.895840732]
        lengths: [498, 496, 702, 634, 477, 468, 328, 481, 333, 420]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1563.218601
        return_std: 545.8138618
        mean_x_velocity: 2.240618852
        mean_length: 487.5
        returns: [1417.849423, 892.1283974, 2618.908088, 1732.698356, 1662.353075, 1855.86505, 1099.46399, 1226.097409, 877.7577449, 2249.064479]
        x_velocities: [1.957269179, 2.488352354, 2.201010443, 2.297384165, 2.20001788, 2.117071531, 2.118020211, 2.428227888, 2.432285059, 2.166549809]
        lengths: [480, 256, 819, 526, 520, 596, 353, 358, 256, 711]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1573.90072
        return_std: 645.4206381
        mean_x_velocity: 2.226382076
        mean_length: 495.5
        returns: [1289.728895, 848.1172537, 1560.679069, 1561.79873, 2505.190744, 861.8437094, 1092.373479, 2954.898238, 1388.988106, 1675.388973]
        x_velocities: [2.293606336, 2.493542333, 2.316865641, 2.177871176, 2.202808306, 2.38314497, 2.063372237, 1.958178993, 2.167568121, 2.206862647]
        lengths: [392, 243, 471, 492, 783, 255, 357, 1000, 439, 523]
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
  return_mean: 3757.97561
  return_std: 845.6412371
expert_reference: expert_demos
expert_return: 3757.97561
return_ratio: 0.412586052
learned_return_gap: 72566.51951
correlation:
  pearson: 0.9552132514
  pearson_without_learner: 0.984565353
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 134886.1613, 1000]
    - [expert_policy_rollouts, 4048.83688, 134701.4064, 1000]
    - [expert_policy_rollouts, 4053.739877, 135281.2463, 1000]
    - [expert_policy_rollouts, 3987.177222, 132958.9185, 1000]
    - [expert_policy_rollouts, 4065.961421, 134315.7878, 1000]
    - [expert_policy_rollouts, 4028.249693, 134364.9196, 1000]
    - [expert_policy_rollouts, 3982.894051, 132511.1611, 1000]
    - [expert_policy_rollouts, 4002.251265, 133485.4359, 1000]
    - [expert_policy_rollouts, 4014.063106, 133723.4704, 1000]
    - [expert_policy_rollouts, 4052.409166, 135701.261, 1000]
    - [expert_policy_rollouts, 3962.09528, 131503.5989, 1000]
    - [expert_policy_rollouts, 4063.423989, 137174.6293, 1000]
    - [expert_policy_rollouts, 4010.436724, 133848.6609, 1000]
    - [expert_policy_rollouts, 3930.593707, 130965.1215, 1000]
    - [expert_policy_rollouts, 4070.143932, 136233.9323, 1000]
    - [expert_policy_rollouts, 4016.739864, 131497.9612, 1000]
    - [expert_policy_rollouts, 3961.943453, 131710.6936, 1000]
    - [expert_policy_rollouts, 4006.988812, 133657.871, 1000]
    - [expert_policy_rollouts, 4045.281598, 135931.6155, 1000]
    - [expert_policy_rollouts, 4100.162949, 136572.9539, 1000]
    - [expert_policy_rollouts, 3956.858125, 131410.4449, 1000]
    - [expert_policy_rollouts, 4035.380463, 135336.8, 1000]
    - [expert_policy_rollouts, 4046.900368, 135722.1498, 1000]
    - [expert_policy_rollouts, 4051.313586, 134805.4627, 1000]
    - [expert_policy_rollouts, 4014.125316, 135737.9267, 1000]
    - [expert_policy_rollouts, 4092.590881, 137737.6469, 1000]
    - [expert_policy_rollouts, 4025.654182, 133994.8962, 1000]
    - [expert_policy_rollouts, 4041.784137, 135737.7441, 1000]
    - [expert_policy_rollouts, 4029.548184, 135956.3098, 1000]
    - [expert_policy_rollouts, 4052.981994, 135311.4789, 1000]
    - [expert_policy_rollouts, 4033.013824, 136176.1172, 1000]
    - [expert_policy_rollouts, 4046.21099, 134738.9741, 1000]
    - [expert_policy_rollouts, 4001.231432, 132420.8567, 1000]
    - [expert_policy_rollouts, 4016.972984, 134256.599, 1000]
    - [expert_policy_rollouts, 4044.068936, 134829.6965, 1000]
    - [expert_policy_rollouts, 3979.044438, 131463.5278, 1000]
    - [expert_policy_rollouts, 4005.635159, 134078.9518, 1000]
    - [expert_policy_rollouts, 4065.203026, 135632.3863, 1000]
    - [expert_policy_rollouts, 3986.72055, 132176.1592, 1000]
    - [expert_policy_rollouts, 4004.530761, 133845.0709, 1000]
    - [expert_policy_rollouts, 3989.665755, 132048.6595, 1000]
    - [expert_policy_rollouts, 4016.834086, 135291.4212, 1000]
    - [expert_policy_rollouts, 4002.071921, 133854.9982, 1000]
    - [expert_policy_rollouts, 4096.994205, 137138.7517, 1000]
    - [expert_policy_rollouts, 4064.99352, 135571.3803, 1000]
    - [expert_policy_rollouts, 4049.110631, 135600.8351, 1000]
    - [expert_policy_rollouts, 4070.198575, 136973.3278, 1000]
    - [expert_policy_rollouts, 3987.933218, 131963.6126, 1000]
    - [expert_policy_rollouts, 3994.965658, 133802.3715, 1000]
    - [expert_policy_rollouts, 4056.674163, 135110.296, 1000]
    - [non_expert_demos, 637.7768632, 52630.88818, 1000]
    - [non_expert_demos, 1060.184176, 65896.02534, 1000]
    - [non_expert_demos, 1426.068846, 92671.19079, 1000]
    - [non_expert_demos, 874.5320589, 58290.61586, 1000]
    - [non_expert_demos, 706.3708035, 59393.5299, 1000]
    - [non_expert_demos, 944.2946878, 62256.94163, 1000]
    - [non_expert_demos, 767.8852687, 66458.79254, 1000]
    - [non_expert_demos, 754.2299345, 55958.42868, 1000]
    - [non_expert_demos, 695.3990971, 54715.70773, 1000]
    - [non_expert_demos, 1048.271995, 53630.41656, 1000]
    - [non_expert_demos, 791.9658636, 59534.77898, 1000]
    - [non_expert_demos, 1125.981199, 74836.53137, 1000]
    - [non_expert_demos, 921.024478, 57625.35322, 1000]
    - [non_expert_demos, 88.64664851, 31213.86557, 1000]
    - [non_expert_demos, 629.640747, 59286.56028, 1000]
    - [non_expert_demos, 1214.335485, 52555.97108, 1000]
    - [non_expert_demos, 916.0769181, 44295.70413, 1000]
    - [non_expert_demos, 1353.088535, 54931.26811, 1000]
    - [non_expert_demos, 701.1241979, 61225.83341, 1000]
    - [non_expert_demos, 559.0304141, 77077.09574, 1000]
    - [non_expert_demos, 583.2503592, 53106.64496, 1000]
    - [non_expert_demos, 502.1813656, 48844.44464, 1000]
    - [non_expert_demos, 1014.326157, 68585.57128, 1000]
    - [non_expert_demos, 1150.82898, 66400.78037, 1000]
    - [non_expert_demos, 911.0215211, 37776.09701, 1000]
    - [non_expert_demos, 908.1525391, 75412.24704, 1000]
    - [non_expert_demos, 565.3309964, 56213.02464, 1000]
    - [non_expert_demos, 793.051871, 59545.39204, 1000]
    - [non_expert_demos, 803.6180516, 58820.50673, 1000]
    - [non_expert_demos, 842.0524987, 58462.83463, 1000]
    - [non_expert_demos, 1070.653039, 63341.165, 1000]
    - [non_expert_demos, 976.4475132, 66176.59649, 1000]
    - [non_expert_demos, 937.022553, 57127.40998, 1000]
    - [non_expert_demos, 867.5024764, 66471.42772, 1000]
    - [non_expert_demos, 735.3838048, 62912.37033, 1000]
    - [non_expert_demos, 1004.253359, 63658.3323, 1000]
    - [non_expert_demos, 1106.532552, 77707.12324, 1000]
    - [non_expert_demos, 530.5193767, 58407.30534, 1000]
    - [non_expert_demos, 940.4194778, 55444.97251, 1000]
    - [non_expert_demos, 607.9962089, 38189.98611, 1000]
    - [non_expert_demos, 1129.796698, 64422.24962, 1000]
    - [non_expert_demos, 1126.581694, 77246.66322, 1000]
    - [non_expert_demos, 1032.778957, 67220.35436, 1000]
    - [non_expert_demos, 944.6373431, 77318.80286, 1000]
    - [non_expert_demos, 1258.248055, 68876.27111, 1000]
    - [non_expert_demos, 500.116603, 52960.91053, 1000]
    - [non_expert_demos, 859.5357006, 47405.13728, 1000]
    - [non_expert_demos, 1118.664563, 69252.01648, 1000]
    - [non_expert_demos, 1087.439585, 72679.91201, 1000]
    - [non_expert_demos, 825.7445709, 67124.71817, 1000]
    - [learner_rollouts, 1535.969592, 54119.80418, 473]
    - [learner_rollouts, 2692.912542, 94262.7842, 854]
    - [learner_rollouts, 1741.166596, 61550.26589, 591]
    - [learner_rollouts, 1333.244694, 46697.43034, 401]
    - [learner_rollouts, 1406.147841, 50609.85541, 434]
    - [learner_rollouts, 1328.818024, 48189.80485, 441]
    - [learner_rollouts, 1088.464053, 38789.77002, 326]
    - [learner_rollouts, 893.3322421, 31575.08743, 260]
    - [learner_rollouts, 1243.713169, 44146.67006, 337]
    - [learner_rollouts, 874.7773872, 31244.55323, 259]
    - [learner_rollouts, 1248.16245, 45512.18693, 388]
    - [learner_rollouts, 1329.975197, 47349.06694, 400]
    - [learner_rollouts, 2240.976298, 77257.7752, 655]
    - [learner_rollouts, 1448.658888, 54766.91402, 527]
    - [learner_rollouts, 1338.218901, 46383.89445, 399]
    - [learner_rollouts, 929.4772964, 33554.70476, 269]
    - [learner_rollouts, 2279.210172, 81758.93721, 739]
    - [learner_rollouts, 2409.516064, 81875.23498, 713]
    - [learner_rollouts, 1842.01658, 63487.63247, 596]
    - [learner_rollouts, 1191.277664, 45274.24074, 407]
    - [learner_rollouts, 1258.991999, 45370.42536, 393]
    - [learner_rollouts, 1448.833179, 53425.61056, 508]
    - [learner_rollouts, 3169.954615, 107255.3568, 1000]
    - [learner_rollouts, 2492.316483, 83908.77915, 781]
    - [learner_rollouts, 1335.618796, 47926.55974, 418]
    - [learner_rollouts, 1276.379289, 46677.13255, 412]
    - [learner_rollouts, 886.8477509, 31449.53316, 258]
    - [learner_rollouts, 1911.304158, 71295.50022, 639]
    - [learner_rollouts, 1460.00348, 51556.60322, 389]
    - [learner_rollouts, 1464.58699, 52940.05309, 481]
    - [learner_rollouts, 1773.400273, 62298.14911, 534]
    - [learner_rollouts, 1308.30799, 46336.11848, 415]
    - [learner_rollouts, 869.2370333, 30976.91323, 257]
    - [learner_rollouts, 2069.159411, 70172.14061, 607]
    - [learner_rollouts, 1230.19517, 44608.83891, 374]
    - [learner_rollouts, 1147.585239, 40698.61818, 357]
    - [learner_rollouts, 945.8991469, 34097.94264, 275]
    - [learner_rollouts, 1902.052664, 65504.30829, 570]
    - [learner_rollouts, 1375.060051, 47348.6851, 409]
    - [learner_rollouts, 954.8175264, 34535.8374, 277]
    - [learner_rollouts, 867.1887867, 34488.55932, 302]
    - [learner_rollouts, 1473.401451, 56459.85843, 539]
    - [learner_rollouts, 1363.046363, 46974.45707, 379]
    - [learner_rollouts, 1371.125782, 47756.7503, 423]
    - [learner_rollouts, 2455.203607, 83753.18057, 726]
    - [learner_rollouts, 1451.41928, 54889.21935, 512]
    - [learner_rollouts, 1919.770231, 66251.32525, 601]
    - [learner_rollouts, 3277.081836, 111695.5781, 906]
    - [learner_rollouts, 3326.32432, 111113.8327, 1000]
    - [learner_rollouts, 2976.939315, 106816.5517, 1000]
wasserstein:
  w1: 0.7724859558
  w2: 0.8292340765
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 14667
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 12.64971725

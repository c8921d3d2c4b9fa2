# treward evaluate --reward runs/walker2d_s5000/reward.yaml --policy runs/walker2d_s5000/policy.bin --bag bags/walker2d_s5000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 203.4*rootz + 184.1*rootx_vel + 5.307*foot_left_joint_vel + 427.4*rootz*rootx_vel + 18.16*rootz*foot_left_joint_vel + 31.12*rootx_vel*foot_left_joint_vel + 87.87*rootz*rootx_vel*foot_left_joint_vel - 15.71*foot_left_joint - 53.7*rootz*foot_left_joint - 153.7*foot_left_joint*rootx_vel - 412.9*rootz*foot_left_joint*rootx_vel + 467.7*rootx_vel^2 - 540*foot_left_joint*rootx_vel^2 + 114.9*rootx_vel^2*foot_left_joint_vel + 318.2*rootz^2 + 49.01*rootz^2*foot_left_joint_vel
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
  policy_file: runs/walker2d_s5000/policy.bin
  pooled:
    episodes: 30
    return_mean: 628.851991
    return_std: 638.1446184
    mean_x_velocity: 0.5952358517
    mean_length: 349.7
  std_of_seed_means: 65.12241794
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 628.7527755
        return_std: 696.1962256
        mean_x_velocity: 0.7821151984
        mean_length: 308.8
        returns: [99.60024313, 214.3830339, 537.5529532, 1247.732297, 454.9449137, 511.6278296, 136.8510878, 2482.78143, 119.9071786, 482.1467883]
        x_velocities: [-0.02049909012, -0.3412935642, 1.031675648, 1.150170787, 1.373047619, 1.134902695, 0.2468990062, 1.543977493, 0.3351986485, 1.367072743]
        lengths: [102, 327, 265, 581, 192, 240, 110, 977, 90, 204]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 708.6598998
        return_std: 723.8832197
        mean_x_velocity: 0.5068156711
        mean_length: 404
        returns: [375.9635695, 118.2881497, 2341.717042, 965.657275, 231.679665, 935.9527779, 146.819077, 348.1917244, 4.278534811, 1618.051182]
        x_velocities: [1.002679492, 0.3172763558, 1.344423394, 0.5632436547, 0.4885410829, 0.3975407533, 0.4859672975, 0.04828072907, -0.976227933, 1.396431885]
        lengths: [188, 90, 1000, 619, 156, 671, 99, 333, 208, 676]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 549.1432976
        return_std: 447.5117583
        mean_x_velocity: 0.4967766855
        mean_length: 336.3
        returns: [112.9616149, 671.3493508, 723.6690909, 434.607486, 111.753285, 252.624973, 190.7524575, 400.1757251, 1617.816935, 975.7220581]
        x_velocities: [0.258101016, 0.528691241, 0.3137673591, 0.1258315262, 0.1920311922, 0.005090564859, 0.6196804246, 0.2339342625, 1.364529559, 1.32610971]
        lengths: [90, 440, 552, 387, 94, 252, 118, 325, 685, 420]
expert_policy:
  policy_file: data/policies/walker2d_expert.bin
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
  episodes: 145
  return_mean: 3967.94528
  return_std: 82.79400462
expert_reference: expert_demos
expert_return: 3967.94528
return_ratio: 0.15848303
learned_return_gap: 202346.4057
correlation:
  pearson: 0.9854190503
  pearson_without_learner: 0.9917111369
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 266850.5048, 1000]
    - [expert_policy_rollouts, 4048.83688, 268669.1563, 1000]
    - [expert_policy_rollouts, 4053.739877, 269553.3503, 1000]
    - [expert_policy_rollouts, 3987.177222, 264623.5859, 1000]
    - [expert_policy_rollouts, 4065.961421, 269934.1631, 1000]
    - [expert_policy_rollouts, 4028.249693, 267367.3463, 1000]
    - [expert_policy_rollouts, 3982.894051, 265499.1455, 1000]
    - [expert_policy_rollouts, 4002.251265, 265534.3831, 1000]
    - [expert_policy_rollouts, 4014.063106, 266436.4305, 1000]
    - [expert_policy_rollouts, 4052.409166, 268130.9103, 1000]
    - [expert_policy_rollouts, 3962.09528, 263741.0116, 1000]
    - [expert_policy_rollouts, 4063.423989, 269107.8593, 1000]
    - [expert_policy_rollouts, 4010.436724, 267525.1547, 1000]
    - [expert_policy_rollouts, 3930.593707, 263820.1887, 1000]
    - [expert_policy_rollouts, 4070.143932, 268912.2554, 1000]
    - [expert_policy_rollouts, 4016.739864, 266099.8002, 1000]
    - [expert_policy_rollouts, 3961.943453, 263138.092, 1000]
    - [expert_policy_rollouts, 4006.988812, 266224.6307, 1000]
    - [expert_policy_rollouts, 4045.281598, 268754.059, 1000]
    - [expert_policy_rollouts, 4100.162949, 271606.3277, 1000]
    - [expert_policy_rollouts, 3956.858125, 264332.1243, 1000]
    - [expert_policy_rollouts, 4035.380463, 266766.6536, 1000]
    - [expert_policy_rollouts, 4046.900368, 267738.4081, 1000]
    - [expert_policy_rollouts, 4051.313586, 269075.6686, 1000]
    - [expert_policy_rollouts, 4014.125316, 265279.3053, 1000]
    - [expert_policy_rollouts, 4092.590881, 270474.5042, 1000]
    - [expert_policy_rollouts, 4025.654182, 267243.6038, 1000]
    - [expert_policy_rollouts, 4041.784137, 267339.5196, 1000]
    - [expert_policy_rollouts, 4029.548184, 266646.4165, 1000]
    - [expert_policy_rollouts, 4052.981994, 267675.9195, 1000]
    - [expert_policy_rollouts, 4033.013824, 266622.7778, 1000]
    - [expert_policy_rollouts, 4046.21099, 267948.4915, 1000]
    - [expert_policy_rollouts, 4001.231432, 266104.9573, 1000]
    - [expert_policy_rollouts, 4016.972984, 266172.6565, 1000]
    - [expert_policy_rollouts, 4044.068936, 268601.0222, 1000]
    - [expert_policy_rollouts, 3979.044438, 263942.5879, 1000]
    - [expert_policy_rollouts, 4005.635159, 265791.71, 1000]
    - [expert_policy_rollouts, 4065.203026, 269819.7664, 1000]
    - [expert_policy_rollouts, 3986.72055, 264772.383, 1000]
    - [expert_policy_rollouts, 4004.530761, 265628.658, 1000]
    - [expert_policy_rollouts, 3989.665755, 264438.2264, 1000]
    - [expert_policy_rollouts, 4016.834086, 264756.8125, 1000]
    - [expert_policy_rollouts, 4002.071921, 265033.0744, 1000]
    - [expert_policy_rollouts, 4096.994205, 272100.0403, 1000]
    - [expert_policy_rollouts, 4064.99352, 269396.435, 1000]
    - [expert_policy_rollouts, 4049.110631, 268375.0558, 1000]
    - [expert_policy_rollouts, 4070.198575, 269525.7761, 1000]
    - [expert_policy_rollouts, 3987.933218, 264818.7291, 1000]
    - [expert_policy_rollouts, 3994.965658, 265181.2966, 1000]
    - [expert_policy_rollouts, 4056.674163, 268403.19, 1000]
    - [non_expert_demos, 1004.023947, 53438.76458, 1000]
    - [non_expert_demos, 1426.038802, 82185.81984, 1000]
    - [non_expert_demos, 770.1452222, 54582.1906, 1000]
    - [non_expert_demos, 653.1145581, 79258.77961, 1000]
    - [non_expert_demos, 1116.030618, 64326.49558, 1000]
    - [non_expert_demos, 800.2824836, 67905.77887, 1000]
    - [non_expert_demos, 738.1743557, 48177.2086, 1000]
    - [non_expert_demos, 116.3725304, 56907.75492, 1000]
    - [non_expert_demos, 608.6344687, 61420.15313, 1000]
    - [non_expert_demos, 1231.311419, 82226.94795, 1000]
    - [non_expert_demos, 1121.560765, 68053.20096, 1000]
    - [non_expert_demos, 1431.976223, 76413.71012, 1000]
    - [non_expert_demos, 968.2301056, 55318.14081, 1000]
    - [non_expert_demos, 1242.084359, 95190.41131, 1000]
    - [non_expert_demos, 912.2611668, 77617.32565, 1000]
    - [non_expert_demos, 1109.821105, 97970.73896, 1000]
    - [non_expert_demos, 1408.3855, 85170.07578, 1000]
    - [non_expert_demos, 760.2568148, 59009.72696, 1000]
    - [non_expert_demos, 785.1861523, 51762.58275, 1000]
    - [non_expert_demos, 532.8104609, 45714.35284, 1000]
    - [non_expert_demos, 1013.490368, 95622.8252, 1000]
    - [non_expert_demos, 970.8891805, 106155.2049, 1000]
    - [non_expert_demos, 979.2819677, 70567.51664, 1000]
    - [non_expert_demos, 855.1520335, 62447.4813, 1000]
    - [non_expert_demos, 789.5556229, 57425.44623, 1000]
    - [non_expert_demos, 666.1133683, 74949.49582, 1000]
    - [non_expert_demos, 845.1116822, 72897.8634, 1000]
    - [non_expert_demos, 1412.807122, 84155.32903, 1000]
    - [non_expert_demos, 1059.999603, 81545.79844, 1000]
    - [non_expert_demos, 781.6500007, 117910.5752, 1000]
    - [non_expert_demos, 626.7591033, 65531.57506, 1000]
    - [non_expert_demos, 901.5197208, 60656.911, 1000]
    - [non_expert_demos, 771.222654, 53938.12652, 1000]
    - [non_expert_demos, 1094.210036, 81105.07082, 1000]
    - [non_expert_demos, 930.8104272, 55504.73521, 1000]
    - [non_expert_demos, 1154.794478, 83044.75923, 1000]
    - [non_expert_demos, 1627.626064, 100367.632, 1000]
    - [non_expert_demos, 562.015312, 81168.71072, 1000]
    - [non_expert_demos, 929.3232533, 74764.24497, 1000]
    - [non_expert_demos, 1133.560514, 83135.53116, 1000]
    - [non_expert_demos, 714.3601371, 60939.79964, 1000]
    - [non_expert_demos, 764.2080192, 71974.31111, 1000]
    - [non_expert_demos, 896.8900518, 58930.12766, 1000]
    - [non_expert_demos, 758.7046049, 109640.3287, 1000]
    - [non_expert_demos, 985.6049359, 60391.82811, 1000]
    - [non_expert_demos, 951.2795171, 70847.13816, 1000]
    - [non_expert_demos, 894.6997899, 82614.20152, 1000]
    - [non_expert_demos, 739.747333, 52957.1019, 1000]
    - [non_expert_demos, 938.4308359, 67454.41189, 1000]
    - [non_expert_demos, 1290.40211, 96885.87406, 1000]
    - [learner_rollouts, 111.7004836, 13032.42495, 91]
    - [learner_rollouts, 125.7853492, 14601.70439, 110]
    - [learner_rollouts, 2096.842777, 189688.2007, 1000]
    - [learner_rollouts, 175.3483644, 19674.92235, 136]
    - [learner_rollouts, 516.5072777, 40766.19298, 230]
    - [learner_rollouts, 153.749502, 31875.70838, 244]
    - [learner_rollouts, 172.4540928, 17089.20198, 118]
    - [learner_rollouts, 2289.820021, 190892.2258, 936]
    - [learner_rollouts, 163.6510326, 16969.27747, 113]
    - [learner_rollouts, 1082.212211, 92693.35107, 468]
    - [learner_rollouts, 122.6202213, 13384.92371, 91]
    - [learner_rollouts, 175.7241583, 16453.58674, 119]
    - [learner_rollouts, 191.1308719, 35506.24774, 261]
    - [learner_rollouts, 107.1137474, 13576.845, 96]
    - [learner_rollouts, 1347.624942, 102792.2654, 529]
    - [learner_rollouts, -38.01569472, 32552.79757, 283]
    - [learner_rollouts, 2214.545447, 194573.7189, 1000]
    - [learner_rollouts, 1891.823601, 178278.7497, 952]
    - [learner_rollouts, 196.8712023, 19913.06541, 132]
    - [learner_rollouts, 106.6775701, 12844.61946, 91]
    - [learner_rollouts, 528.1698859, 47389.53692, 272]
    - [learner_rollouts, 106.906035, 13218.81079, 92]
    - [learner_rollouts, 12.89725776, 18229.93101, 163]
    - [learner_rollouts, 190.6035121, 46883.53943, 332]
    - [learner_rollouts, 132.3777313, 15509.09433, 117]
    - [learner_rollouts, 647.8487968, 50856.31518, 282]
    - [learner_rollouts, 451.6925866, 98228.44306, 694]
    - [learner_rollouts, 1372.37, 164236.2802, 1000]
    - [learner_rollouts, 106.7387056, 13374.88791, 97]
    - [learner_rollouts, 2345.084057, 193307.097, 1000]
    - [learner_rollouts, 398.568433, 32567.29552, 200]
    - [learner_rollouts, 122.8994079, 14427.20641, 95]
    - [learner_rollouts, 117.9861324, 13428.40001, 92]
    - [learner_rollouts, 1519.81092, 144641.5052, 794]
    - [learner_rollouts, 1440.825066, 128608.1474, 666]
    - [learner_rollouts, 702.0365065, 60187.90617, 328]
    - [learner_rollouts, 108.5505683, 13399.6037, 93]
    - [learner_rollouts, 1801.763682, 148392.5135, 741]
    - [learner_rollouts, 8.13406895, 21816.91677, 186]
    - [learner_rollouts, 2529.428878, 205086.4428, 1000]
    - [learner_rollouts, 338.9534139, 32078.1184, 204]
    - [learner_rollouts, 124.3726755, 12973.01063, 92]
    - [learner_rollouts, 268.9498335, 25912.49649, 166]
    - [learner_rollouts, 434.5411079, 60837.6377, 404]
    - [learner_rollouts, 117.6435774, 13312.38408, 91]
    - [learner_rollouts, 172.9542171, 16930.1908, 114]
    - [learner_rollouts, 1168.615026, 157262.2478, 973]
    - [learner_rollouts, 1744.593023, 183178.0266, 1000]
    - [learner_rollouts, 2316.401376, 181009.184, 805]
    - [learner_rollouts, 1098.468188, 81744.32241, 408]
wasserstein:
  w1: 0.7434389373
  w2: 0.7898728343
  states_per_set: 1000
  expert_states_available: 145000
  learner_states_available: 10491
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.09 x the demos' distance per episode (rootx_vel 0.80, the demos' 2.97), below 0.80; its episodes last 350 steps, the demos' 1000 (below 0.80 of them); largest gap rootx_vel 1.96 spreads; demos against demos 0.01"
  largest_gap: 1.962249974
  largest_gap_state: rootx_vel
  mean_gap: 0.4415251558
  demos_against_demos_gap: 0.01412443454
  gap_limit: 2
  episode_length: 349.7
  demo_episode_length: 1000
  length_ratio: 0.3497
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.969176026
  speed: 0.8008405688
  progress_ratio: 0.09432042576
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootx_vel, 1.962249974, 0.8008405688, 2.969176026, 1.105025092]
    - [rooty, 0.9875760409, -0.1301504209, 0.1516996852, 0.2878663167]
    - [thigh_left_joint, 0.7809506296, -0.6868348345, -0.3354293248, 0.4501294642]
    - [thigh_joint, 0.6568879872, -0.3297941267, -0.1792092048, 0.2326212343]
    - [leg_left_joint, 0.5902592084, -0.5457728389, -0.335743671, 0.3786590823]
    - [rootz, 0.4645077304, 1.265338466, 1.271717599, 0.09498763887]
    - [leg_joint, 0.3499217415, -0.2170594871, -0.1392585687, 0.247709792]
    - [foot_joint, 0.33586185, -0.05711645714, 0.1784332892, 0.7078418598]
    - [thigh_left_joint_vel, 0.2383758121, -0.5024043074, -1.149470237, 5.040196432]
    - [leg_left_joint_vel, 0.2024480779, -0.5472405066, 0.09504646063, 5.092350582]
    - [foot_left_joint_vel, 0.1894205374, 0.2402381397, 1.302892275, 5.744332841]
    - [rootz_vel, 0.1698261554, -0.1257921841, 0.002001835579, 1.182050178]
    - [foot_joint_vel, 0.1525511581, 0.629327402, -0.2179762699, 6.330971773]
    - [leg_joint_vel, 0.1404330986, -0.5570579858, -0.1083784307, 4.461253559]
    - [rooty_vel, 0.1284669074, -0.207466824, -0.4561933646, 4.167894123]
    - [foot_left_joint, 0.08516097795, -0.4930113656, -0.5020826574, 0.6801440105]
    - [thigh_joint_vel, 0.07102976171, -0.291885731, -0.4438044319, 4.268751474]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.20 x the demos' distance per episode (rootx_vel 0.59, the demos' 2.97), below 0.80; largest gap rootz 6.74 spreads, beyond 2.00: it moves otherwise than the demos; next rooty 4.60, leg_joint 2.24; demos against demos 0.01"
  largest_gap: 6.7390644
  largest_gap_state: rootz
  mean_gap: 1.357095239
  demos_against_demos_gap: 0.01412443454
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 1000
  length_ratio: 1
  min_length_ratio: 0.8
  episodes: 50
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.969176026
  speed: 0.5913691696
  progress_ratio: 0.1991694546
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootz, 6.7390644, 0.6333839492, 1.271717599, 0.09498763887]
    - [rooty, 4.602657563, 1.397238165, 0.1516996852, 0.2878663167]
    - [leg_joint, 2.241356388, -0.6706848026, -0.1392585687, 0.247709792]
    - [rootx_vel, 2.177594044, 0.5913691696, 2.969176026, 1.105025092]
    - [leg_left_joint, 1.773721384, -0.9693261155, -0.335743671, 0.3786590823]
    - [thigh_joint, 1.761502566, -0.5784890415, -0.1792092048, 0.2326212343]
    - [foot_left_joint, 1.105366944, 0.2496576697, -0.5020826574, 0.6801440105]
    - [thigh_left_joint, 0.6172234378, -0.6122495476, -0.3354293248, 0.4501294642]
    - [foot_left_joint_vel, 0.3018570878, -0.431075308, 1.302892275, 5.744332841]
    - [leg_joint_vel, 0.3016235941, -0.5263641693, -0.1083784307, 4.461253559]
    - [thigh_joint_vel, 0.2828143881, -0.02963672938, -0.4438044319, 4.268751474]
    - [rootz_vel, 0.2505598588, -0.1021849628, 0.002001835579, 1.182050178]
    - [thigh_left_joint_vel, 0.2314814374, -0.3200400682, -1.149470237, 5.040196432]
    - [rooty_vel, 0.2309873703, 0.1159193417, -0.4561933646, 4.167894123]
    - [foot_joint_vel, 0.1633354308, 0.08127324593, -0.2179762699, 6.330971773]
    - [foot_joint, 0.1627908765, 0.09208107233, 0.1784332892, 0.7078418598]
    - [leg_left_joint_vel, 0.1266822954, -0.1664338569, 0.09504646063, 5.092350582]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
expert_policy_verdict:
  verdict: does
  summary: does what the demos do (its base covers 1.02 x the demos' distance per episode (rootx_vel 3.02, the demos' 2.97); episodes 1000 steps, the demos' 1000; largest gap leg_left_joint 0.06 spreads)
  largest_gap: 0.05596396575
  largest_gap_state: leg_left_joint
  mean_gap: 0.02873121041
  demos_against_demos_gap: 0.01412443454
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 1000
  length_ratio: 1
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.969176026
  speed: 3.015595173
  progress_ratio: 1.01563368
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [leg_left_joint, 0.05596396575, -0.3160704834, -0.335743671, 0.3786590823]
    - [rootx_vel, 0.05139926545, 3.015595173, 2.969176026, 1.105025092]
    - [thigh_joint, 0.04922120761, -0.1685056349, -0.1792092048, 0.2326212343]
    - [rootz, 0.0477780034, 1.275361776, 1.271717599, 0.09498763887]
    - [leg_left_joint_vel, 0.03760329816, 0.08001631525, 0.09504646063, 5.092350582]
    - [thigh_joint_vel, 0.03226113639, -0.4688381407, -0.4438044319, 4.268751474]
    - [thigh_left_joint_vel, 0.02816157824, -1.187987094, -1.149470237, 5.040196432]
    - [rooty_vel, 0.02461295475, -0.4771763011, -0.4561933646, 4.167894123]
    - [foot_joint_vel, 0.02265363687, -0.1608122562, -0.2179762699, 6.330971773]
    - [leg_joint, 0.02137993521, -0.1348435604, -0.1392585687, 0.247709792]
    - [foot_left_joint, 0.01831098627, -0.5145278816, -0.5020826574, 0.6801440105]
    - [thigh_left_joint, 0.01794196509, -0.3283506165, -0.3354293248, 0.4501294642]
    - [rooty, 0.01774240801, 0.1510726889, 0.1516996852, 0.2878663167]
    - [foot_left_joint_vel, 0.01754177556, 1.346943311, 1.302892275, 5.744332841]
    - [leg_joint_vel, 0.01733204203, -0.1043052701, -0.1083784307, 4.461253559]
    - [foot_joint, 0.01640158616, 0.1893886058, 0.1784332892, 0.7078418598]
    - [rootz_vel, 0.01212483193, 0.003531533732, 0.002001835579, 1.182050178]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
wall_s: 23.41961639
evaluated_run:
  directory: runs/walker2d_s5000
  state: done
  completed_iterations: 75

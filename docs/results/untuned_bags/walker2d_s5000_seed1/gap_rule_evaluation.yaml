# treward evaluate --reward runs/walker2d_s5000_seed1/reward.yaml --policy runs/walker2d_s5000_seed1/policy.bin --bag bags/walker2d_s5000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 213.2*rootz + 185.2*rootx_vel + 5.2*foot_left_joint_vel + 430.2*rootz*rootx_vel + 17.84*rootz*foot_left_joint_vel + 33.51*rootx_vel*foot_left_joint_vel + 94.26*rootz*rootx_vel*foot_left_joint_vel - 16.16*foot_left_joint - 55.53*rootz*foot_left_joint - 150.9*foot_left_joint*rootx_vel - 404.9*rootz*foot_left_joint*rootx_vel + 463*rootx_vel^2 - 541.2*foot_left_joint*rootx_vel^2 + 114.1*rootx_vel^2*foot_left_joint_vel + 331.6*rootz^2 + 48.23*rootz^2*foot_left_joint_vel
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
  policy_file: runs/walker2d_s5000_seed1/policy.bin
  pooled:
    episodes: 30
    return_mean: 1330.746139
    return_std: 950.9989695
    mean_x_velocity: 1.008497333
    mean_length: 613.3333333
  std_of_seed_means: 477.5654351
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1556.994253
        return_std: 837.0952385
        mean_x_velocity: 1.092594704
        mean_length: 720.6
        returns: [366.1818619, 2182.772443, 272.2174026, 2455.081716, 551.0984985, 2303.449352, 2212.822228, 1094.25989, 2132.926627, 1999.132508]
        x_velocities: [1.263556501, 1.185719075, 0.3637388463, 1.458005884, 1.114657151, 1.306391168, 1.21577715, 0.8800731895, 1.135917678, 1.002110401]
        lengths: [162, 1000, 200, 1000, 261, 1000, 1000, 583, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1768.722764
        return_std: 832.0403764
        mean_x_velocity: 1.184209208
        mean_length: 783.9
        returns: [2245.634323, 1232.755781, 2438.387904, 1761.794119, 201.6763168, 2197.221408, 2003.695228, 2375.346157, 2809.137117, 421.5792857]
        x_velocities: [1.248626559, 1.260684119, 1.545627299, 0.7646396019, 0.4030946067, 1.200207531, 1.006650801, 1.37833572, 1.812139368, 1.222086478]
        lengths: [1000, 546, 959, 1000, 144, 1000, 1000, 1000, 1000, 190]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 666.5214018
        return_std: 797.4780618
        mean_x_velocity: 0.7486880848
        mean_length: 335.5
        returns: [142.3149627, 207.4075183, 336.2945242, 2274.524259, 198.8104803, 347.0594191, 198.2500465, 260.8094014, 2227.592227, 472.1511784]
        x_velocities: [0.01940891129, 0.4533490165, 1.186891473, 1.277566507, 0.277393465, 1.213550153, -0.1908543514, 0.8399884347, 1.23059656, 1.178990678]
        lengths: [140, 143, 154, 1000, 156, 157, 246, 142, 1000, 217]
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
return_ratio: 0.3353741158
learned_return_gap: 145612.6226
correlation:
  pearson: 0.9689847201
  pearson_without_learner: 0.991301727
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 273308.1048, 1000]
    - [expert_policy_rollouts, 4048.83688, 275162.1924, 1000]
    - [expert_policy_rollouts, 4053.739877, 276063.1966, 1000]
    - [expert_policy_rollouts, 3987.177222, 271079.0481, 1000]
    - [expert_policy_rollouts, 4065.961421, 276462.8823, 1000]
    - [expert_policy_rollouts, 4028.249693, 273846.6177, 1000]
    - [expert_policy_rollouts, 3982.894051, 271983.6277, 1000]
    - [expert_policy_rollouts, 4002.251265, 272000.6989, 1000]
    - [expert_policy_rollouts, 4014.063106, 272914.0021, 1000]
    - [expert_policy_rollouts, 4052.409166, 274601.5356, 1000]
    - [expert_policy_rollouts, 3962.09528, 270214.3152, 1000]
    - [expert_policy_rollouts, 4063.423989, 275571.7041, 1000]
    - [expert_policy_rollouts, 4010.436724, 274040.8043, 1000]
    - [expert_policy_rollouts, 3930.593707, 270321.0459, 1000]
    - [expert_policy_rollouts, 4070.143932, 275382.6294, 1000]
    - [expert_policy_rollouts, 4016.739864, 272588.2098, 1000]
    - [expert_policy_rollouts, 3961.943453, 269592.5323, 1000]
    - [expert_policy_rollouts, 4006.988812, 272708.0382, 1000]
    - [expert_policy_rollouts, 4045.281598, 275240.7759, 1000]
    - [expert_policy_rollouts, 4100.162949, 278114.5956, 1000]
    - [expert_policy_rollouts, 3956.858125, 270818.6495, 1000]
    - [expert_policy_rollouts, 4035.380463, 273205.0837, 1000]
    - [expert_policy_rollouts, 4046.900368, 274198.8975, 1000]
    - [expert_policy_rollouts, 4051.313586, 275576.9061, 1000]
    - [expert_policy_rollouts, 4014.125316, 271704.8543, 1000]
    - [expert_policy_rollouts, 4092.590881, 276940.7146, 1000]
    - [expert_policy_rollouts, 4025.654182, 273733.6224, 1000]
    - [expert_policy_rollouts, 4041.784137, 273794.5444, 1000]
    - [expert_policy_rollouts, 4029.548184, 273094.5088, 1000]
    - [expert_policy_rollouts, 4052.981994, 274126.1901, 1000]
    - [expert_policy_rollouts, 4033.013824, 273060.316, 1000]
    - [expert_policy_rollouts, 4046.21099, 274424.6314, 1000]
    - [expert_policy_rollouts, 4001.231432, 272594.6852, 1000]
    - [expert_policy_rollouts, 4016.972984, 272632.1753, 1000]
    - [expert_policy_rollouts, 4044.068936, 275096.5901, 1000]
    - [expert_policy_rollouts, 3979.044438, 270421.3083, 1000]
    - [expert_policy_rollouts, 4005.635159, 272256.5262, 1000]
    - [expert_policy_rollouts, 4065.203026, 276326.2204, 1000]
    - [expert_policy_rollouts, 3986.72055, 271238.5427, 1000]
    - [expert_policy_rollouts, 4004.530761, 272089.4696, 1000]
    - [expert_policy_rollouts, 3989.665755, 270913.3991, 1000]
    - [expert_policy_rollouts, 4016.834086, 271172.7986, 1000]
    - [expert_policy_rollouts, 4002.071921, 271487.587, 1000]
    - [expert_policy_rollouts, 4096.994205, 278618.0241, 1000]
    - [expert_policy_rollouts, 4064.99352, 275883.9087, 1000]
    - [expert_policy_rollouts, 4049.110631, 274856.9244, 1000]
    - [expert_policy_rollouts, 4070.198575, 275999.6523, 1000]
    - [expert_policy_rollouts, 3987.933218, 271302.6855, 1000]
    - [expert_policy_rollouts, 3994.965658, 271638.0852, 1000]
    - [expert_policy_rollouts, 4056.674163, 274866.4408, 1000]
    - [non_expert_demos, 1004.023947, 55155.24367, 1000]
    - [non_expert_demos, 1426.038802, 84648.71614, 1000]
    - [non_expert_demos, 770.1452222, 56655.16049, 1000]
    - [non_expert_demos, 653.1145581, 82835.80549, 1000]
    - [non_expert_demos, 1116.030618, 66536.14433, 1000]
    - [non_expert_demos, 800.2824836, 70717.82907, 1000]
    - [non_expert_demos, 738.1743557, 49903.75223, 1000]
    - [non_expert_demos, 116.3725304, 59750.83222, 1000]
    - [non_expert_demos, 608.6344687, 63972.02192, 1000]
    - [non_expert_demos, 1231.311419, 85406.46087, 1000]
    - [non_expert_demos, 1121.560765, 70297.52643, 1000]
    - [non_expert_demos, 1431.976223, 78455.67853, 1000]
    - [non_expert_demos, 968.2301056, 57026.21374, 1000]
    - [non_expert_demos, 1242.084359, 98592.60708, 1000]
    - [non_expert_demos, 912.2611668, 80156.48879, 1000]
    - [non_expert_demos, 1109.821105, 101768.2771, 1000]
    - [non_expert_demos, 1408.3855, 87800.65383, 1000]
    - [non_expert_demos, 760.2568148, 61197.76689, 1000]
    - [non_expert_demos, 785.1861523, 53676.34085, 1000]
    - [non_expert_demos, 532.8104609, 47449.86118, 1000]
    - [non_expert_demos, 1013.490368, 99654.09441, 1000]
    - [non_expert_demos, 970.8891805, 111156.5713, 1000]
    - [non_expert_demos, 979.2819677, 73197.26563, 1000]
    - [non_expert_demos, 855.1520335, 64185.33579, 1000]
    - [non_expert_demos, 789.5556229, 59607.91386, 1000]
    - [non_expert_demos, 666.1133683, 77540.7964, 1000]
    - [non_expert_demos, 845.1116822, 75736.76195, 1000]
    - [non_expert_demos, 1412.807122, 86749.18964, 1000]
    - [non_expert_demos, 1059.999603, 84083.5057, 1000]
    - [non_expert_demos, 781.6500007, 122318.3146, 1000]
    - [non_expert_demos, 626.7591033, 68251.6086, 1000]
    - [non_expert_demos, 901.5197208, 62834.65945, 1000]
    - [non_expert_demos, 771.222654, 56051.01438, 1000]
    - [non_expert_demos, 1094.210036, 84364.79872, 1000]
    - [non_expert_demos, 930.8104272, 57463.31432, 1000]
    - [non_expert_demos, 1154.794478, 85554.50595, 1000]
    - [non_expert_demos, 1627.626064, 103108.3387, 1000]
    - [non_expert_demos, 562.015312, 84529.885, 1000]
    - [non_expert_demos, 929.3232533, 77395.31735, 1000]
    - [non_expert_demos, 1133.560514, 86256.44429, 1000]
    - [non_expert_demos, 714.3601371, 63359.76174, 1000]
    - [non_expert_demos, 764.2080192, 74368.06769, 1000]
    - [non_expert_demos, 896.8900518, 60983.49928, 1000]
    - [non_expert_demos, 758.7046049, 114923.2387, 1000]
    - [non_expert_demos, 985.6049359, 62579.5162, 1000]
    - [non_expert_demos, 951.2795171, 73594.64369, 1000]
    - [non_expert_demos, 894.6997899, 86172.09559, 1000]
    - [non_expert_demos, 739.747333, 54893.14089, 1000]
    - [non_expert_demos, 938.4308359, 70238.23542, 1000]
    - [non_expert_demos, 1290.40211, 99997.0929, 1000]
    - [learner_rollouts, 1613.967432, 188844.426, 1000]
    - [learner_rollouts, 635.2858053, 75755.10756, 437]
    - [learner_rollouts, 521.9299344, 46074.25987, 231]
    - [learner_rollouts, 435.0909283, 37769.75545, 216]
    - [learner_rollouts, 2185.148501, 207048.8329, 1000]
    - [learner_rollouts, 2332.88171, 210411.8786, 1000]
    - [learner_rollouts, 2248.53834, 210625.0151, 1000]
    - [learner_rollouts, 2136.793557, 204172.7266, 1000]
    - [learner_rollouts, 2882.52676, 234574.0825, 1000]
    - [learner_rollouts, 652.6712847, 52919.03539, 275]
    - [learner_rollouts, 2386.356148, 214976.7305, 1000]
    - [learner_rollouts, 2029.343032, 193263.6872, 982]
    - [learner_rollouts, 597.8292592, 63612.12771, 376]
    - [learner_rollouts, 377.5477708, 52879.81561, 336]
    - [learner_rollouts, 341.3905198, 28533.11784, 155]
    - [learner_rollouts, 228.9072627, 20567.52685, 132]
    - [learner_rollouts, 2530.498834, 211964.1256, 1000]
    - [learner_rollouts, 2201.881087, 205209.7521, 1000]
    - [learner_rollouts, 2271.861963, 211379.1508, 1000]
    - [learner_rollouts, 507.1686747, 45974.50536, 241]
    - [learner_rollouts, 980.5768027, 127629.7717, 1000]
    - [learner_rollouts, 2307.240203, 212634.8187, 1000]
    - [learner_rollouts, 409.4275419, 34350.61584, 207]
    - [learner_rollouts, 2199.586369, 211032.6782, 1000]
    - [learner_rollouts, 1663.728577, 155173.8788, 812]
    - [learner_rollouts, 284.2144391, 28933.14482, 173]
    - [learner_rollouts, 2315.379797, 188925.6675, 861]
    - [learner_rollouts, 998.4034707, 128438.3174, 1000]
    - [learner_rollouts, 2248.163273, 208765.1667, 1000]
    - [learner_rollouts, 2269.961439, 208873.5024, 1000]
    - [learner_rollouts, 2109.39397, 204329.4544, 1000]
    - [learner_rollouts, 2142.920337, 204522.278, 1000]
    - [learner_rollouts, 2060.082609, 202140.992, 1000]
    - [learner_rollouts, 2086.440043, 200987.2767, 1000]
    - [learner_rollouts, 2179.839546, 205044.277, 1000]
    - [learner_rollouts, 1924.849756, 193081.3172, 1000]
    - [learner_rollouts, 2215.13606, 205413.8704, 1000]
    - [learner_rollouts, 2399.215249, 216566.29, 1000]
    - [learner_rollouts, 2181.174333, 204221.6141, 1000]
    - [learner_rollouts, 2252.958543, 211660.1446, 1000]
    - [learner_rollouts, 1323.702034, 95037.51814, 425]
    - [learner_rollouts, 2158.266281, 204826.6148, 1000]
    - [learner_rollouts, 1031.475658, 86458.06032, 418]
    - [learner_rollouts, 290.7712456, 30833.69431, 189]
    - [learner_rollouts, 2150.323407, 204975.7062, 1000]
    - [learner_rollouts, 2162.169124, 205872.1382, 1000]
    - [learner_rollouts, 145.7467739, 20312.40101, 128]
    - [learner_rollouts, 573.1103978, 51869.96216, 260]
    - [learner_rollouts, 1491.515991, 127516.0057, 585]
    - [learner_rollouts, 434.9916474, 37653.21418, 208]
wasserstein:
  w1: 0.7132624452
  w2: 0.7893852251
  states_per_set: 1000
  expert_states_available: 145000
  learner_states_available: 18400
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: its episodes last 613 steps, the demos' 1000 (below 0.80 of them); next leg_left_joint 0.99, leg_joint 0.54; demos against demos 0.01"
  largest_gap: 1.632849855
  largest_gap_state: rootx_vel
  mean_gap: 0.4440108712
  demos_against_demos_gap: 0.01412443454
  gap_limit: 2
  episode_length: 613.3333333
  demo_episode_length: 1000
  length_ratio: 0.6133333333
  min_length_ratio: 0.8
  episodes: 30
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootx_vel, 1.632849855, 1.170762078, 2.969176026, 1.105025092]
    - [leg_left_joint, 0.9884039914, -0.6980105241, -0.335743671, 0.3786590823]
    - [leg_joint, 0.5383034332, -0.01336765062, -0.1392585687, 0.247709792]
    - [rootz, 0.5000254855, 1.308181184, 1.271717599, 0.09498763887]
    - [thigh_left_joint, 0.4953411746, -0.1480377482, -0.3354293248, 0.4501294642]
    - [rooty, 0.4436849994, 0.06705724363, 0.1516996852, 0.2878663167]
    - [leg_joint_vel, 0.4173137593, -0.1110609382, -0.1083784307, 4.461253559]
    - [thigh_left_joint_vel, 0.3813022737, -0.1789425531, -1.149470237, 5.040196432]
    - [foot_left_joint_vel, 0.3738907899, 0.1811811922, 1.302892275, 5.744332841]
    - [foot_left_joint, 0.370261193, -0.6643713419, -0.5020826574, 0.6801440105]
    - [leg_left_joint_vel, 0.3064235281, -0.8206809842, 0.09504646063, 5.092350582]
    - [foot_joint, 0.3036475338, 0.3798604983, 0.1784332892, 0.7078418598]
    - [rooty_vel, 0.1949582058, -0.2033320202, -0.4561933646, 4.167894123]
    - [foot_joint_vel, 0.1920936707, -0.1209633151, -0.2179762699, 6.330971773]
    - [rootz_vel, 0.1537348317, -0.03498543, 0.002001835579, 1.182050178]
    - [thigh_joint_vel, 0.1393953336, -0.308927022, -0.4438044319, 4.268751474]
    - [thigh_joint, 0.1165547527, -0.1775430925, -0.1792092048, 0.2326212343]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: largest gap rootz 6.74 spreads (limit 2.00); next rooty 4.60, leg_joint 2.24; demos against demos 0.01"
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
  summary: does what the demos do (largest gap leg_left_joint 0.06 spreads, limit 2.00; demos against demos 0.01; episodes 1000 steps, the demos' 1000)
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
wall_s: 15.31973495
evaluated_run:
  directory: runs/walker2d_s5000_seed1
  state: done
  completed_iterations: 75

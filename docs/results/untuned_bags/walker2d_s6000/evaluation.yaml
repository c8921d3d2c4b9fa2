# treward evaluate --reward runs/walker2d_s6000/reward.yaml --policy runs/walker2d_s6000/policy.bin --bag bags/walker2d_s6000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 171.6*rootz + 183*rootx_vel + 5.554*foot_left_joint_vel + 331*rootz*rootx_vel + 15.06*rootz*foot_left_joint_vel + 32.55*rootx_vel*foot_left_joint_vel + 70.42*rootz*rootx_vel*foot_left_joint_vel - 18.55*foot_left_joint - 50.12*rootz*foot_left_joint - 153.4*foot_left_joint*rootx_vel - 319.3*rootz*foot_left_joint*rootx_vel + 478.3*rootx_vel^2 - 536.2*foot_left_joint*rootx_vel^2 + 116.7*rootx_vel^2*foot_left_joint_vel + 900.3*rootz*rootx_vel^2 + 968.2*rootx_vel^3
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
  policy_file: runs/walker2d_s6000/policy.bin
  pooled:
    episodes: 30
    return_mean: 278.7202891
    return_std: 211.4053596
    mean_x_velocity: 1.719570053
    mean_length: 100.7
  std_of_seed_means: 72.76304779
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 381.6163723
        return_std: 343.772156
        mean_x_velocity: 1.768375762
        mean_length: 133.2
        returns: [643.1193126, 229.352641, 231.2372993, 223.8056384, 226.3201096, 1343.975433, 227.8800497, 230.025405, 230.8972204, 229.5506143]
        x_velocities: [2.110255907, 1.733396777, 1.660913111, 1.766030922, 1.634793653, 2.023486287, 1.652846158, 1.74143076, 1.657040885, 1.703563158]
        lengths: [207, 84, 87, 81, 86, 445, 86, 84, 87, 85]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 226.2779044
        return_std: 2.986215337
        mean_x_velocity: 1.694721577
        mean_length: 84.1
        returns: [222.8250316, 222.3977451, 223.3470409, 229.2172233, 225.8975444, 227.9407631, 224.4108886, 227.7778585, 232.2916893, 226.6732591]
        x_velocities: [1.655914728, 1.530328505, 1.693886084, 1.699802112, 1.724859892, 1.74938883, 1.643055268, 1.747522717, 1.76836324, 1.734094392]
        lengths: [84, 88, 83, 85, 83, 83, 85, 83, 84, 83]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 228.2665904
        return_std: 2.254358377
        mean_x_velocity: 1.695612819
        mean_length: 84.8
        returns: [231.7879207, 226.0735103, 227.9012356, 225.7506293, 231.1784208, 224.9946146, 228.5398896, 229.5954738, 226.6792865, 230.1649229]
        x_velocities: [1.698136808, 1.6319201, 1.716075144, 1.690701177, 1.75512351, 1.681565364, 1.756621834, 1.704090523, 1.578788346, 1.743105385]
        lengths: [86, 86, 84, 84, 84, 84, 83, 85, 88, 84]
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
  episodes: 140
  return_mean: 3965.687652
  return_std: 86.2802453
expert_reference: expert_demos
expert_return: 3965.687652
return_ratio: 0.07028296566
learned_return_gap: 233262.6584
correlation:
  pearson: 0.9975271877
  pearson_without_learner: 0.9959794612
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 255802.2816, 1000]
    - [expert_policy_rollouts, 4048.83688, 257613.1779, 1000]
    - [expert_policy_rollouts, 4053.739877, 258612.7725, 1000]
    - [expert_policy_rollouts, 3987.177222, 252827.012, 1000]
    - [expert_policy_rollouts, 4065.961421, 259253.084, 1000]
    - [expert_policy_rollouts, 4028.249693, 256256.3731, 1000]
    - [expert_policy_rollouts, 3982.894051, 253053.1292, 1000]
    - [expert_policy_rollouts, 4002.251265, 253950.4317, 1000]
    - [expert_policy_rollouts, 4014.063106, 254919.8495, 1000]
    - [expert_policy_rollouts, 4052.409166, 257583.4723, 1000]
    - [expert_policy_rollouts, 3962.09528, 250880.0569, 1000]
    - [expert_policy_rollouts, 4063.423989, 258924.0257, 1000]
    - [expert_policy_rollouts, 4010.436724, 255805.9594, 1000]
    - [expert_policy_rollouts, 3930.593707, 250799.8153, 1000]
    - [expert_policy_rollouts, 4070.143932, 258812.4505, 1000]
    - [expert_policy_rollouts, 4016.739864, 254391.6587, 1000]
    - [expert_policy_rollouts, 3961.943453, 250612.415, 1000]
    - [expert_policy_rollouts, 4006.988812, 254478.4205, 1000]
    - [expert_policy_rollouts, 4045.281598, 258080.1428, 1000]
    - [expert_policy_rollouts, 4100.162949, 261855.1734, 1000]
    - [expert_policy_rollouts, 3956.858125, 251774.1781, 1000]
    - [expert_policy_rollouts, 4035.380463, 256037.484, 1000]
    - [expert_policy_rollouts, 4046.900368, 257478.9948, 1000]
    - [expert_policy_rollouts, 4051.313586, 258153.9366, 1000]
    - [expert_policy_rollouts, 4014.125316, 254587.9137, 1000]
    - [expert_policy_rollouts, 4092.590881, 260950.8767, 1000]
    - [expert_policy_rollouts, 4025.654182, 255750.9143, 1000]
    - [expert_policy_rollouts, 4041.784137, 256586.6745, 1000]
    - [expert_policy_rollouts, 4029.548184, 255873.2804, 1000]
    - [expert_policy_rollouts, 4052.981994, 257014.3757, 1000]
    - [expert_policy_rollouts, 4033.013824, 256031.7555, 1000]
    - [expert_policy_rollouts, 4046.21099, 256922.4113, 1000]
    - [expert_policy_rollouts, 4001.231432, 253829.3289, 1000]
    - [expert_policy_rollouts, 4016.972984, 254847.5667, 1000]
    - [expert_policy_rollouts, 4044.068936, 257515.8461, 1000]
    - [expert_policy_rollouts, 3979.044438, 251559.4705, 1000]
    - [expert_policy_rollouts, 4005.635159, 254329.5814, 1000]
    - [expert_policy_rollouts, 4065.203026, 259151.2562, 1000]
    - [expert_policy_rollouts, 3986.72055, 252522.5395, 1000]
    - [expert_policy_rollouts, 4004.530761, 254077.2584, 1000]
    - [expert_policy_rollouts, 3989.665755, 252365.8431, 1000]
    - [expert_policy_rollouts, 4016.834086, 253988.6292, 1000]
    - [expert_policy_rollouts, 4002.071921, 253657.4136, 1000]
    - [expert_policy_rollouts, 4096.994205, 262296.6789, 1000]
    - [expert_policy_rollouts, 4064.99352, 258897.8624, 1000]
    - [expert_policy_rollouts, 4049.110631, 257894.1661, 1000]
    - [expert_policy_rollouts, 4070.198575, 259410.1002, 1000]
    - [expert_policy_rollouts, 3987.933218, 252554.4769, 1000]
    - [expert_policy_rollouts, 3994.965658, 253599.7105, 1000]
    - [expert_policy_rollouts, 4056.674163, 257732.6064, 1000]
    - [non_expert_demos, 776.2577773, 42756.09894, 1000]
    - [non_expert_demos, 1170.043758, 70455.89996, 1000]
    - [non_expert_demos, 1000.869947, 55104.09038, 1000]
    - [non_expert_demos, 503.923115, 36933.35586, 1000]
    - [non_expert_demos, 802.2753807, 51207.48659, 1000]
    - [non_expert_demos, 940.082802, 73949.50202, 1000]
    - [non_expert_demos, 934.4904517, 57291.59265, 1000]
    - [non_expert_demos, 1255.197388, 67491.94082, 1000]
    - [non_expert_demos, 155.9757595, 41516.69082, 1000]
    - [non_expert_demos, 930.3245416, 47615.62122, 1000]
    - [non_expert_demos, 758.7961451, 42231.87517, 1000]
    - [non_expert_demos, 1293.423113, 80196.91587, 1000]
    - [non_expert_demos, 794.3466006, 56162.02742, 1000]
    - [non_expert_demos, 881.9214397, 59637.53426, 1000]
    - [non_expert_demos, 426.6529173, 73601.38702, 1000]
    - [non_expert_demos, 1098.662083, 53067.12262, 1000]
    - [non_expert_demos, 1015.091453, 56453.44512, 1000]
    - [non_expert_demos, 951.6226395, 50425.82342, 1000]
    - [non_expert_demos, 975.4384158, 56749.75523, 1000]
    - [non_expert_demos, 846.1984542, 47823.9729, 1000]
    - [non_expert_demos, 787.7235862, 45296.30706, 1000]
    - [non_expert_demos, 973.1556598, 67731.91071, 1000]
    - [non_expert_demos, 215.5912303, 32401.51252, 1000]
    - [non_expert_demos, 914.8580514, 48031.11041, 1000]
    - [non_expert_demos, 852.9235318, 50678.04679, 1000]
    - [non_expert_demos, 619.6886455, 36841.26883, 1000]
    - [non_expert_demos, 884.6998256, 49204.34474, 1000]
    - [non_expert_demos, 1161.880563, 58509.262, 1000]
    - [non_expert_demos, 1093.444964, 57806.02345, 1000]
    - [non_expert_demos, 165.8249704, 32458.03336, 1000]
    - [non_expert_demos, 991.1915023, 52330.55518, 1000]
    - [non_expert_demos, 917.1754525, 74435.65497, 1000]
    - [non_expert_demos, 847.6804944, 54630.62721, 1000]
    - [non_expert_demos, 870.3028729, 50146.54098, 1000]
    - [non_expert_demos, 927.0776004, 81971.72618, 1000]
    - [non_expert_demos, 1472.350663, 73752.52004, 1000]
    - [non_expert_demos, 775.6539801, 45742.40739, 1000]
    - [non_expert_demos, 606.0376788, 37662.95424, 1000]
    - [non_expert_demos, 1233.169908, 89827.32655, 1000]
    - [non_expert_demos, 1172.603319, 63607.29047, 1000]
    - [non_expert_demos, 713.0091582, 60145.93474, 1000]
    - [non_expert_demos, 560.7173901, 38224.80802, 1000]
    - [non_expert_demos, 907.9539006, 55033.43465, 1000]
    - [non_expert_demos, 486.2082423, 50022.42993, 1000]
    - [non_expert_demos, 997.2662051, 57438.90787, 1000]
    - [non_expert_demos, 1016.381608, 74679.1233, 1000]
    - [non_expert_demos, 852.1742544, 60360.37295, 1000]
    - [non_expert_demos, 573.5510303, 43408.64918, 1000]
    - [non_expert_demos, 997.5479394, 60561.29231, 1000]
    - [non_expert_demos, 754.1075157, 44448.38222, 1000]
    - [learner_rollouts, 230.7856591, 14699.29202, 85]
    - [learner_rollouts, 218.7039817, 13976.59044, 83]
    - [learner_rollouts, 229.580082, 14693.17593, 84]
    - [learner_rollouts, 226.1060039, 14623.69365, 84]
    - [learner_rollouts, 229.1373986, 14677.15765, 84]
    - [learner_rollouts, 224.8537547, 14397.56395, 84]
    - [learner_rollouts, 222.1635645, 14014.38632, 82]
    - [learner_rollouts, 232.0095674, 14837.54725, 85]
    - [learner_rollouts, 229.0632402, 14885.04118, 85]
    - [learner_rollouts, 225.3278322, 14577.83497, 86]
    - [learner_rollouts, 227.565348, 14591.19523, 84]
    - [learner_rollouts, 228.697024, 14628.56222, 84]
    - [learner_rollouts, 224.3343762, 14628.01838, 86]
    - [learner_rollouts, 225.2420464, 14684.74495, 85]
    - [learner_rollouts, 231.3282894, 14913.4568, 86]
    - [learner_rollouts, 221.3745987, 14050.55411, 79]
    - [learner_rollouts, 223.9076599, 14320.6092, 83]
    - [learner_rollouts, 231.5268703, 14958.76859, 87]
    - [learner_rollouts, 226.3981244, 14592.16119, 84]
    - [learner_rollouts, 215.1890941, 13797.55995, 82]
    - [learner_rollouts, 226.5438712, 14542.33918, 85]
    - [learner_rollouts, 232.702326, 15288.98426, 88]
    - [learner_rollouts, 228.7113997, 14810.12017, 85]
    - [learner_rollouts, 228.5868195, 14558.84391, 83]
    - [learner_rollouts, 226.901136, 14466.46241, 83]
    - [learner_rollouts, 231.696094, 14870.25088, 85]
    - [learner_rollouts, 215.9524196, 13981.92117, 82]
    - [learner_rollouts, 229.5667392, 14745.88786, 84]
    - [learner_rollouts, 227.2686001, 14612.37282, 83]
    - [learner_rollouts, 232.2503645, 14775.35556, 85]
    - [learner_rollouts, 230.0280203, 14784.76851, 85]
    - [learner_rollouts, 208.2807788, 13879.63745, 81]
    - [learner_rollouts, 400.9451209, 23496.64313, 144]
    - [learner_rollouts, 228.4320368, 14793.49917, 85]
    - [learner_rollouts, 504.4326972, 30225.08639, 166]
    - [learner_rollouts, 228.8174177, 14855.98035, 84]
    - [learner_rollouts, 231.198899, 14867.95622, 85]
    - [learner_rollouts, 230.8270862, 14753.47006, 84]
    - [learner_rollouts, 220.562432, 14461.55856, 86]
    - [learner_rollouts, 489.0844057, 28809.4738, 163]
    - [learner_rollouts, 234.5158256, 15003.68549, 84]
    - [learner_rollouts, 505.7821016, 30839.20814, 177]
    - [learner_rollouts, 227.3413472, 14480.79922, 84]
    - [learner_rollouts, 233.9234168, 15346.98755, 88]
    - [learner_rollouts, 228.3644927, 14614.50728, 84]
    - [learner_rollouts, 233.4352944, 15115.67664, 86]
    - [learner_rollouts, 228.8558041, 14694.96568, 83]
    - [learner_rollouts, 226.3818387, 14345.73999, 82]
    - [learner_rollouts, 230.5747287, 14832.82012, 85]
    - [learner_rollouts, 224.7771194, 14655.29344, 86]
wasserstein:
  w1: 0.8844148362
  w2: 0.9374250436
  states_per_set: 1000
  expert_states_available: 140000
  learner_states_available: 3021
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.06 x the demos' distance per episode (rootx_vel 1.77, the demos' 2.97), below 0.80; its episodes last 101 steps, the demos' 1000 (below 0.80 of them); largest gap rootz 1.51 spreads; demos against demos 0.01"
  largest_gap: 1.506153459
  largest_gap_state: rootz
  mean_gap: 0.5480636629
  demos_against_demos_gap: 0.01459852354
  gap_limit: 2
  episode_length: 100.7
  demo_episode_length: 1000
  length_ratio: 0.1007
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.966847827
  speed: 1.766795002
  progress_ratio: 0.05996810994
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootz, 1.506153459, 1.12823798, 1.271805339, 0.09532053892]
    - [thigh_joint, 1.217081537, -0.4621506638, -0.1786787477, 0.2332551529]
    - [rootx_vel, 1.178894117, 1.766795002, 2.966847827, 1.110268757]
    - [rooty, 0.7861445613, 0.02223239159, 0.1515802634, 0.2885506977]
    - [leg_joint, 0.6313492423, -0.2938529784, -0.1402776274, 0.2489511553]
    - [leg_left_joint, 0.6270240504, -0.4982390687, -0.3372885928, 0.3807699945]
    - [rootz_vel, 0.51543273, -0.5602283532, 0.003357659663, 1.182278284]
    - [thigh_left_joint, 0.4813489812, -0.5349905449, -0.3345973096, 0.4477995492]
    - [leg_left_joint_vel, 0.391457254, -1.445075368, 0.08966884418, 5.093079732]
    - [foot_joint, 0.3802379386, -0.09039153854, 0.1784667262, 0.7080232401]
    - [thigh_left_joint_vel, 0.3402348519, -1.266289818, -1.138800556, 5.032143789]
    - [leg_joint_vel, 0.2680837079, -0.7844448899, -0.1073205745, 4.472159104]
    - [rooty_vel, 0.2651427733, 0.5763437831, -0.4531236343, 4.164422739]
    - [foot_left_joint, 0.2620621769, -0.3512795264, -0.5046705227, 0.6782983915]
    - [thigh_joint_vel, 0.2058934792, -0.4829778699, -0.4382129639, 4.258545598]
    - [foot_joint_vel, 0.1879464275, 0.2864901365, -0.2217956431, 6.324545486]
    - [foot_left_joint_vel, 0.07259498102, 1.130706284, 1.301314544, 5.745159082]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.18 x the demos' distance per episode (rootx_vel 0.54, the demos' 2.97), below 0.80; largest gap rootz 7.19 spreads, beyond 2.00: it moves otherwise than the demos; next rooty 4.83, leg_joint 2.68; demos against demos 0.01"
  largest_gap: 7.191759288
  largest_gap_state: rootz
  mean_gap: 1.386980534
  demos_against_demos_gap: 0.01459852354
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 1000
  length_ratio: 1
  min_length_ratio: 0.8
  episodes: 50
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.966847827
  speed: 0.5414100238
  progress_ratio: 0.1824866172
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootz, 7.191759288, 0.5862829683, 1.271805339, 0.09532053892]
    - [rooty, 4.832388864, 1.389233074, 0.1515802634, 0.2885506977]
    - [leg_joint, 2.683254078, -0.7864178734, -0.1402776274, 0.2489511553]
    - [rootx_vel, 2.20142903, 0.5414100238, 2.966847827, 1.110268757]
    - [leg_left_joint, 1.564680363, -0.8816561735, -0.3372885928, 0.3807699945]
    - [thigh_joint, 1.428605976, -0.5003978019, -0.1786787477, 0.2332551529]
    - [foot_left_joint, 1.127216048, 0.2599010673, -0.5046705227, 0.6782983915]
    - [thigh_left_joint, 0.4966930564, -0.5562808035, -0.3345973096, 0.4477995492]
    - [foot_left_joint_vel, 0.2967779806, -0.4037221665, 1.301314544, 5.745159082]
    - [leg_joint_vel, 0.2804545727, -0.5322750768, -0.1073205745, 4.472159104]
    - [thigh_joint_vel, 0.2783738093, 0.01223818942, -0.4382129639, 4.258545598]
    - [rootz_vel, 0.2578162992, -0.1094790849, 0.003357659663, 1.182278284]
    - [thigh_left_joint_vel, 0.240086105, -0.2619577138, -1.138800556, 5.032143789]
    - [rooty_vel, 0.2147679936, 0.1622122055, -0.4531236343, 4.164422739]
    - [foot_joint, 0.1814803495, 0.062584148, 0.1784667262, 0.7080232401]
    - [foot_joint_vel, 0.1676401324, 0.09607027667, -0.2217956431, 6.324545486]
    - [leg_left_joint_vel, 0.135245131, -0.1722124219, 0.08966884418, 5.093079732]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
expert_policy_verdict:
  verdict: does
  summary: does what the demos do (its base covers 1.02 x the demos' distance per episode (rootx_vel 3.02, the demos' 2.97); episodes 1000 steps, the demos' 1000; largest gap leg_left_joint 0.06 spreads)
  largest_gap: 0.06016773348
  largest_gap_state: leg_left_joint
  mean_gap: 0.02865403519
  demos_against_demos_gap: 0.01459852354
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 1000
  length_ratio: 1
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.966847827
  speed: 3.015595173
  progress_ratio: 1.016430686
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [leg_left_joint, 0.06016773348, -0.3160704834, -0.3372885928, 0.3807699945]
    - [rootx_vel, 0.05184589217, 3.015595173, 2.966847827, 1.110268757]
    - [rootz, 0.0488841654, 1.275361776, 1.271805339, 0.09532053892]
    - [thigh_joint, 0.04696730807, -0.1685056349, -0.1786787477, 0.2332551529]
    - [leg_left_joint_vel, 0.03745636961, 0.08001631525, 0.08966884418, 5.093079732]
    - [thigh_joint_vel, 0.02908971528, -0.4688381407, -0.4382129639, 4.258545598]
    - [thigh_left_joint_vel, 0.02768506168, -1.187987094, -1.138800556, 5.032143789]
    - [leg_joint, 0.02435600324, -0.1348435604, -0.1402776274, 0.2489511553]
    - [foot_joint_vel, 0.02283490704, -0.1608122562, -0.2217956431, 6.324545486]
    - [rooty_vel, 0.0223758529, -0.4771763011, -0.4531236343, 4.164422739]
    - [rooty, 0.02042670596, 0.1510726889, 0.1515802634, 0.2885506977]
    - [leg_joint_vel, 0.01869572606, -0.1043052701, -0.1073205745, 4.472159104]
    - [foot_left_joint_vel, 0.01736980589, 1.346943311, 1.301314544, 5.745159082]
    - [thigh_left_joint, 0.01653567764, -0.3283506165, -0.3345973096, 0.4477995492]
    - [foot_joint, 0.01620691596, 0.1893886058, 0.1784667262, 0.7080232401]
    - [foot_left_joint, 0.01456951288, -0.5145278816, -0.5046705227, 0.6782983915]
    - [rootz_vel, 0.01165124503, 0.003531533732, 0.003357659663, 1.182278284]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
wall_s: 19.57364941
evaluated_run:
  directory: runs/walker2d_s6000
  state: done
  completed_iterations: 75

# treward evaluate --reward runs/walker2d_s7000/reward.yaml --policy runs/walker2d_s7000/policy.bin --bag bags/walker2d_s7000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 5.289*foot_joint - 2.43*thigh_joint_vel - 0.9569*foot_joint_vel - 17.02*foot_joint*thigh_joint_vel - 17.17*foot_joint*foot_joint_vel + 7.347*thigh_joint_vel*foot_joint_vel + 72.17*foot_joint*thigh_joint_vel*foot_joint_vel + 165.2*rootz + 178.6*rootx_vel + 4.875*foot_left_joint_vel + 326.1*rootz*rootx_vel + 13.72*rootz*foot_left_joint_vel + 32.64*rootx_vel*foot_left_joint_vel + 71.53*rootz*rootx_vel*foot_left_joint_vel + 475.4*rootx_vel^2 + 115.4*rootx_vel^2*foot_left_joint_vel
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
  policy_file: runs/walker2d_s7000/policy.bin
  pooled:
    episodes: 30
    return_mean: 1459.253514
    return_std: 731.6968008
    mean_x_velocity: 1.467758714
    mean_length: 595.3
  std_of_seed_means: 152.848943
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1637.22787
        return_std: 859.6402805
        mean_x_velocity: 1.49843337
        mean_length: 648.4
        returns: [2831.487283, 1955.039195, 637.5385785, 2851.813527, 311.480637, 1764.061641, 1704.940373, 592.3774731, 2318.458805, 1405.081183]
        x_velocities: [1.980006471, 0.9579146968, 1.552982458, 1.854364511, 0.7627371812, 0.7669229501, 1.71350474, 1.213365419, 2.057398429, 2.125136842]
        lengths: [951, 1000, 250, 1000, 177, 1000, 629, 268, 759, 450]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1476.511551
        return_std: 689.7618748
        mean_x_velocity: 1.350845442
        mean_length: 641.7
        returns: [2464.777018, 376.88347, 737.29627, 1688.73402, 1689.44415, 1914.717976, 2554.004578, 831.3324616, 1071.318417, 1436.607153]
        x_velocities: [1.46753747, 1.018435237, 1.127703782, 0.6915615659, 0.6916912569, 2.355917717, 1.772811064, 1.537490603, 0.8371800418, 2.008125678]
        lengths: [1000, 187, 347, 1000, 1000, 571, 922, 328, 584, 478]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1264.021122
        return_std: 566.8327539
        mean_x_velocity: 1.553997329
        mean_length: 495.8
        returns: [1268.467698, 1706.621163, 1406.684098, 561.4504379, 951.8463761, 931.6294993, 552.9620029, 2541.469565, 1095.479392, 1623.600985]
        x_velocities: [1.544831901, 1.640504264, 1.788244609, 1.543325661, 0.7720553012, 1.932503106, 1.345980191, 1.544186566, 1.521141107, 1.907200588]
        lengths: [499, 647, 505, 221, 538, 318, 236, 1000, 435, 559]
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
  episodes: 144
  return_mean: 3958.002544
  return_std: 124.7176899
expert_reference: expert_demos
expert_return: 3958.002544
return_ratio: 0.3686843295
learned_return_gap: 103849.1814
correlation:
  pearson: 0.9932876091
  pearson_without_learner: 0.9948989168
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 182982.9542, 1000]
    - [expert_policy_rollouts, 4048.83688, 184026.0015, 1000]
    - [expert_policy_rollouts, 4053.739877, 184665.1626, 1000]
    - [expert_policy_rollouts, 3987.177222, 181418.2443, 1000]
    - [expert_policy_rollouts, 4065.961421, 185184.8306, 1000]
    - [expert_policy_rollouts, 4028.249693, 183389.5187, 1000]
    - [expert_policy_rollouts, 3982.894051, 181583.8871, 1000]
    - [expert_policy_rollouts, 4002.251265, 182123.8881, 1000]
    - [expert_policy_rollouts, 4014.063106, 182522.2498, 1000]
    - [expert_policy_rollouts, 4052.409166, 184059.2176, 1000]
    - [expert_policy_rollouts, 3962.09528, 180441.2736, 1000]
    - [expert_policy_rollouts, 4063.423989, 184339.1655, 1000]
    - [expert_policy_rollouts, 4010.436724, 182951.5613, 1000]
    - [expert_policy_rollouts, 3930.593707, 179915.8489, 1000]
    - [expert_policy_rollouts, 4070.143932, 184546.0833, 1000]
    - [expert_policy_rollouts, 4016.739864, 182760.5627, 1000]
    - [expert_policy_rollouts, 3961.943453, 180407.5372, 1000]
    - [expert_policy_rollouts, 4006.988812, 182633.2977, 1000]
    - [expert_policy_rollouts, 4045.281598, 184142.7158, 1000]
    - [expert_policy_rollouts, 4100.162949, 186223.251, 1000]
    - [expert_policy_rollouts, 3956.858125, 180624.1341, 1000]
    - [expert_policy_rollouts, 4035.380463, 182874.5662, 1000]
    - [expert_policy_rollouts, 4046.900368, 183909.0247, 1000]
    - [expert_policy_rollouts, 4051.313586, 184409.0705, 1000]
    - [expert_policy_rollouts, 4014.125316, 182374.8803, 1000]
    - [expert_policy_rollouts, 4092.590881, 185551.7907, 1000]
    - [expert_policy_rollouts, 4025.654182, 183189.3141, 1000]
    - [expert_policy_rollouts, 4041.784137, 183386.9763, 1000]
    - [expert_policy_rollouts, 4029.548184, 182823.8671, 1000]
    - [expert_policy_rollouts, 4052.981994, 183511.4765, 1000]
    - [expert_policy_rollouts, 4033.013824, 183082.3626, 1000]
    - [expert_policy_rollouts, 4046.21099, 183791.6039, 1000]
    - [expert_policy_rollouts, 4001.231432, 182252.128, 1000]
    - [expert_policy_rollouts, 4016.972984, 182535.1768, 1000]
    - [expert_policy_rollouts, 4044.068936, 183814.0546, 1000]
    - [expert_policy_rollouts, 3979.044438, 181059.398, 1000]
    - [expert_policy_rollouts, 4005.635159, 182221.2001, 1000]
    - [expert_policy_rollouts, 4065.203026, 185153.0957, 1000]
    - [expert_policy_rollouts, 3986.72055, 181325.818, 1000]
    - [expert_policy_rollouts, 4004.530761, 182208.6467, 1000]
    - [expert_policy_rollouts, 3989.665755, 181500.2419, 1000]
    - [expert_policy_rollouts, 4016.834086, 182176.7938, 1000]
    - [expert_policy_rollouts, 4002.071921, 181946.355, 1000]
    - [expert_policy_rollouts, 4096.994205, 186434.0337, 1000]
    - [expert_policy_rollouts, 4064.99352, 184718.8215, 1000]
    - [expert_policy_rollouts, 4049.110631, 184028.4277, 1000]
    - [expert_policy_rollouts, 4070.198575, 184695.4611, 1000]
    - [expert_policy_rollouts, 3987.933218, 181665.0453, 1000]
    - [expert_policy_rollouts, 3994.965658, 181900.1843, 1000]
    - [expert_policy_rollouts, 4056.674163, 184103.6949, 1000]
    - [non_expert_demos, 673.5878931, 38557.93806, 1000]
    - [non_expert_demos, 845.0793224, 43973.33153, 1000]
    - [non_expert_demos, 579.7687268, 34671.68267, 1000]
    - [non_expert_demos, 1074.193555, 55185.40581, 1000]
    - [non_expert_demos, 985.8418101, 51816.05253, 1000]
    - [non_expert_demos, 723.1165823, 45390.01531, 1000]
    - [non_expert_demos, 852.570599, 43331.93321, 1000]
    - [non_expert_demos, 872.9736605, 56841.93249, 1000]
    - [non_expert_demos, 1179.759293, 66987.61872, 1000]
    - [non_expert_demos, 741.1724064, 42554.43208, 1000]
    - [non_expert_demos, 916.5879784, 54508.31477, 1000]
    - [non_expert_demos, 947.9934429, 46345.44217, 1000]
    - [non_expert_demos, 1161.449192, 55532.34912, 1000]
    - [non_expert_demos, 803.1169775, 45216.87241, 1000]
    - [non_expert_demos, 1924.640724, 91366.22963, 1000]
    - [non_expert_demos, 1026.965085, 51284.15327, 1000]
    - [non_expert_demos, 357.3508895, 46026.53254, 1000]
    - [non_expert_demos, 1129.859791, 58096.04735, 1000]
    - [non_expert_demos, 13.7801596, 45817.20302, 1000]
    - [non_expert_demos, 1168.177694, 58875.81139, 1000]
    - [non_expert_demos, 1097.733295, 53234.50479, 1000]
    - [non_expert_demos, 760.4303138, 53697.82542, 1000]
    - [non_expert_demos, 458.9956355, 57408.84672, 1000]
    - [non_expert_demos, 1021.625523, 48693.73556, 1000]
    - [non_expert_demos, 550.0097426, 48929.98201, 1000]
    - [non_expert_demos, 941.1900297, 53472.15624, 1000]
    - [non_expert_demos, 1116.713224, 52356.17548, 1000]
    - [non_expert_demos, 666.8483056, 42154.05336, 1000]
    - [non_expert_demos, 1064.558969, 57919.50824, 1000]
    - [non_expert_demos, 770.2610781, 43517.93928, 1000]
    - [non_expert_demos, 1028.190797, 46459.08996, 1000]
    - [non_expert_demos, 1093.099753, 51513.78378, 1000]
    - [non_expert_demos, 474.8773782, 40171.01133, 1000]
    - [non_expert_demos, 914.9977115, 42890.27617, 1000]
    - [non_expert_demos, 1211.773513, 80959.51238, 1000]
    - [non_expert_demos, 776.7791437, 46511.41615, 1000]
    - [non_expert_demos, 581.4430909, 66881.01904, 1000]
    - [non_expert_demos, 1062.857755, 73764.16808, 1000]
    - [non_expert_demos, 871.7733399, 47235.09915, 1000]
    - [non_expert_demos, 715.6881948, 41065.49659, 1000]
    - [non_expert_demos, 809.8060022, 50657.81496, 1000]
    - [non_expert_demos, 880.3996325, 44805.8009, 1000]
    - [non_expert_demos, 965.60281, 50006.46324, 1000]
    - [non_expert_demos, 963.1124313, 61214.28705, 1000]
    - [non_expert_demos, 639.2443269, 44114.86772, 1000]
    - [non_expert_demos, 1207.817929, 74479.57662, 1000]
    - [non_expert_demos, 686.646507, 43472.66629, 1000]
    - [non_expert_demos, 815.655132, 56288.19975, 1000]
    - [non_expert_demos, 1127.271158, 60965.35812, 1000]
    - [non_expert_demos, 1242.7756, 68842.64828, 1000]
    - [learner_rollouts, 1004.81254, 48651.98022, 359]
    - [learner_rollouts, 953.4037151, 50419.79637, 408]
    - [learner_rollouts, 340.9202857, 20750.35694, 191]
    - [learner_rollouts, 2620.936322, 132266.2173, 939]
    - [learner_rollouts, 2284.246637, 108106.6125, 721]
    - [learner_rollouts, 269.2868942, 17720.8588, 164]
    - [learner_rollouts, 2800.039812, 139675.6419, 1000]
    - [learner_rollouts, 2280.411608, 108259.2979, 747]
    - [learner_rollouts, 1566.234205, 82899.14498, 658]
    - [learner_rollouts, 2565.817763, 124142.5582, 891]
    - [learner_rollouts, 788.3256893, 41298.63939, 354]
    - [learner_rollouts, 1108.757439, 56816.00432, 408]
    - [learner_rollouts, 1215.739955, 61839.80409, 472]
    - [learner_rollouts, 1240.378849, 60920.06335, 461]
    - [learner_rollouts, 1843.927928, 86822.21532, 593]
    - [learner_rollouts, 1522.687903, 76895.04489, 593]
    - [learner_rollouts, 401.5116178, 21862.11908, 181]
    - [learner_rollouts, 2048.656005, 102555.9709, 738]
    - [learner_rollouts, 1767.855849, 89239.02885, 661]
    - [learner_rollouts, 929.9018603, 47003.1368, 376]
    - [learner_rollouts, 1085.58902, 60344.16315, 495]
    - [learner_rollouts, 2547.060404, 132680.7392, 1000]
    - [learner_rollouts, 1695.997985, 78808.72495, 515]
    - [learner_rollouts, 1982.217093, 89941.41791, 562]
    - [learner_rollouts, 2026.383811, 116130.9195, 1000]
    - [learner_rollouts, 3009.179185, 147051.3897, 1000]
    - [learner_rollouts, 2765.0867, 135210.1092, 1000]
    - [learner_rollouts, 456.1312825, 27929.36251, 261]
    - [learner_rollouts, 1253.917365, 62921.16606, 487]
    - [learner_rollouts, 624.218299, 34070.28816, 275]
    - [learner_rollouts, 2454.052644, 128322.0823, 1000]
    - [learner_rollouts, 2213.682432, 121331.5902, 1000]
    - [learner_rollouts, 1205.35969, 62132.17795, 459]
    - [learner_rollouts, 2051.053414, 99937.56416, 688]
    - [learner_rollouts, 2501.270856, 130733.1825, 1000]
    - [learner_rollouts, 2044.110943, 104317.0836, 803]
    - [learner_rollouts, 2750.358525, 139045.4774, 1000]
    - [learner_rollouts, 1444.779097, 78827.39696, 663]
    - [learner_rollouts, 875.2733185, 46904.98613, 361]
    - [learner_rollouts, 1813.607532, 89490.14009, 665]
    - [learner_rollouts, 1932.260117, 87064.16592, 570]
    - [learner_rollouts, 253.9981869, 17697.67395, 165]
    - [learner_rollouts, 1913.817357, 95942.43405, 665]
    - [learner_rollouts, 1473.133133, 81510.85716, 693]
    - [learner_rollouts, 2129.146928, 105939.9493, 785]
    - [learner_rollouts, 1732.32227, 88642.53369, 671]
    - [learner_rollouts, 1528.200528, 100465.0503, 959]
    - [learner_rollouts, 2646.585528, 135340.4022, 1000]
    - [learner_rollouts, 1781.753676, 83131.98519, 553]
    - [learner_rollouts, 322.8738848, 19230.72952, 187]
wasserstein:
  w1: 0.7493395536
  w2: 0.7903151546
  states_per_set: 1000
  expert_states_available: 144000
  learner_states_available: 17859
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: its episodes last 595 steps, the demos' 1000 (below 0.80 of them); next rootx_vel 1.35, rooty 0.94; demos against demos 0.01"
  largest_gap: 1.436329113
  largest_gap_state: leg_joint
  mean_gap: 0.4317685039
  demos_against_demos_gap: 0.01376288899
  gap_limit: 2
  episode_length: 595.3
  demo_episode_length: 1000
  length_ratio: 0.5953
  min_length_ratio: 0.8
  episodes: 30
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [leg_joint, 1.436329113, -0.48942753, -0.1405745693, 0.248789521]
    - [rootx_vel, 1.346181068, 1.451365249, 2.959146859, 1.122317503]
    - [rooty, 0.9409756684, -0.1198707356, 0.1519421542, 0.2894987018]
    - [leg_left_joint, 0.6416718496, -0.5701275782, -0.3371710466, 0.379578101]
    - [rootz, 0.6368389394, 1.247631483, 1.271199578, 0.09467332932]
    - [foot_left_joint, 0.4453334334, -0.1968495568, -0.5004683839, 0.6820974457]
    - [foot_joint, 0.3076267255, 0.3820375089, 0.1783423303, 0.7074375306]
    - [foot_left_joint_vel, 0.2613418445, 0.9198540414, 1.302205515, 5.76108952]
    - [thigh_left_joint_vel, 0.201661967, -0.53574067, -1.142128844, 5.055807978]
    - [leg_left_joint_vel, 0.2000028104, -0.4860747314, 0.08244077954, 5.093206032]
    - [leg_joint_vel, 0.1994686963, -0.5030923325, -0.1031578544, 4.485387961]
    - [foot_joint_vel, 0.138373809, -0.3910423103, -0.2200935128, 6.338527674]
    - [rooty_vel, 0.1381718898, -0.2476919708, -0.4538105631, 4.180879572]
    - [thigh_joint, 0.130674611, -0.1780175217, -0.1769782053, 0.2322281326]
    - [thigh_left_joint, 0.1285105291, -0.3737371258, -0.3353644194, 0.4482292656]
    - [rootz_vel, 0.0961904526, -0.07052010715, 0.004214855683, 1.182925262]
    - [thigh_joint_vel, 0.09071116035, -0.3176799377, -0.4460639167, 4.263518616]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: largest gap rootz 7.45 spreads (limit 2.00); next rooty 3.65, leg_joint 2.47; demos against demos 0.01"
  largest_gap: 7.44536206
  largest_gap_state: rootz
  mean_gap: 1.339746766
  demos_against_demos_gap: 0.01376288899
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 1000
  length_ratio: 1
  min_length_ratio: 0.8
  episodes: 50
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootz, 7.44536206, 0.5663652237, 1.271199578, 0.09467332932]
    - [rooty, 3.653074116, 1.132738205, 0.1519421542, 0.2894987018]
    - [leg_joint, 2.474615786, -0.731235845, -0.1405745693, 0.248789521]
    - [rootx_vel, 2.132051516, 0.5861320607, 2.959146859, 1.122317503]
    - [leg_left_joint, 1.846393843, -1.010735824, -0.3371710466, 0.379578101]
    - [thigh_joint, 1.505998056, -0.515970132, -0.1769782053, 0.2322281326]
    - [foot_left_joint, 1.144007133, 0.2798123547, -0.5004683839, 0.6820974457]
    - [thigh_left_joint, 0.5407369081, -0.5770160861, -0.3353644194, 0.4482292656]
    - [leg_joint_vel, 0.3468891304, -0.6029942864, -0.1031578544, 4.485387961]
    - [foot_left_joint_vel, 0.3286561734, -0.5664449394, 1.302205515, 5.76108952]
    - [thigh_joint_vel, 0.2963685414, 0.002977505936, -0.4460639167, 4.263518616]
    - [thigh_left_joint_vel, 0.2417441584, -0.2963657438, -1.142128844, 5.055807978]
    - [rootz_vel, 0.2273655289, -0.1058917805, 0.004214855683, 1.182925262]
    - [rooty_vel, 0.2045616011, 0.08952656932, -0.4538105631, 4.180879572]
    - [foot_joint, 0.1578171629, 0.0722991865, 0.1783423303, 0.7074375306]
    - [leg_left_joint_vel, 0.1439925573, -0.2055085521, 0.08244077954, 5.093206032]
    - [foot_joint_vel, 0.08606074631, 0.06812242294, -0.2200935128, 6.338527674]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
expert_policy_verdict:
  verdict: does
  summary: does what the demos do (largest gap rootx_vel 0.06 spreads, limit 2.00; demos against demos 0.01; episodes 1000 steps, the demos' 1000)
  largest_gap: 0.06109699752
  largest_gap_state: rootx_vel
  mean_gap: 0.03060704278
  demos_against_demos_gap: 0.01376288899
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 1000
  length_ratio: 1
  min_length_ratio: 0.8
  episodes: 30
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootx_vel, 0.06109699752, 3.015595173, 2.959146859, 1.122317503]
    - [leg_left_joint, 0.0599048228, -0.3160704834, -0.3371710466, 0.379578101]
    - [rootz, 0.05313129962, 1.275361776, 1.271199578, 0.09467332932]
    - [thigh_joint, 0.04024101455, -0.1685056349, -0.1769782053, 0.2322281326]
    - [leg_left_joint_vel, 0.03769398017, 0.08001631525, 0.08244077954, 5.093206032]
    - [thigh_left_joint_vel, 0.03175350222, -1.187987094, -1.142128844, 5.055807978]
    - [thigh_joint_vel, 0.03022055515, -0.4688381407, -0.4460639167, 4.263518616]
    - [leg_joint, 0.02668348745, -0.1348435604, -0.1405745693, 0.248789521]
    - [rooty_vel, 0.02586643573, -0.4771763011, -0.4538105631, 4.180879572]
    - [foot_joint_vel, 0.02340792307, -0.1608122562, -0.2200935128, 6.338527674]
    - [rooty, 0.02136630728, 0.1510726889, 0.1519421542, 0.2894987018]
    - [leg_joint_vel, 0.02126519521, -0.1043052701, -0.1031578544, 4.485387961]
    - [foot_left_joint_vel, 0.02080074724, 1.346943311, 1.302205515, 5.76108952]
    - [foot_left_joint, 0.0206241405, -0.5145278816, -0.5004683839, 0.6820974457]
    - [thigh_left_joint, 0.01758066967, -0.3283506165, -0.3353644194, 0.4482292656]
    - [foot_joint, 0.01614032965, 0.1893886058, 0.1783423303, 0.7074375306]
    - [rootz_vel, 0.0125423194, 0.003531533732, 0.004214855683, 1.182925262]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
wall_s: 21.19531278
evaluated_run:
  directory: runs/walker2d_s7000
  state: done
  completed_iterations: 75

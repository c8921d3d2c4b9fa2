# treward evaluate --reward runs/walker2d_s5000_L3/reward.yaml --policy runs/walker2d_s5000_L3/policy.bin --bag bags/walker2d_s5000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 207.1*rootz + 186*rootx_vel + 5.391*foot_left_joint_vel + 431.9*rootz*rootx_vel + 18.33*rootz*foot_left_joint_vel + 32.09*rootx_vel*foot_left_joint_vel + 90.56*rootz*rootx_vel*foot_left_joint_vel - 16.81*foot_left_joint - 57.29*rootz*foot_left_joint - 154.6*foot_left_joint*rootx_vel - 415.2*rootz*foot_left_joint*rootx_vel + 466.2*rootx_vel^2 - 542.2*foot_left_joint*rootx_vel^2 + 114.1*rootx_vel^2*foot_left_joint_vel + 323.7*rootz^2 + 49.13*rootz^2*foot_left_joint_vel + 167.4*leg_joint*thigh_left_joint + 227.1*thigh_joint*thigh_left_joint + 1164*thigh_left_joint^2*rootx_vel - 237.6*leg_left_joint*rootx_vel + 320.8*foot_left_joint^2*rootx_vel + 460*foot_joint^2*rootx_vel - 962.6*foot_joint*rootx_vel*rootz_vel + 4592*rooty*rootx_vel*leg_left_joint_vel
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
  policy_file: runs/walker2d_s5000_L3/policy.bin
  pooled:
    episodes: 30
    return_mean: 1112.580177
    return_std: 500.7681087
    mean_x_velocity: 1.002878886
    mean_length: 564.1333333
  std_of_seed_means: 122.4209763
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 951.8166588
        return_std: 510.3301568
        mean_x_velocity: 0.8918760662
        mean_length: 508.7
        returns: [686.0220042, 2072.310807, 1067.011498, 726.8538224, 402.297289, 1069.391881, 786.7432604, 351.7680839, 725.6557222, 1630.112219]
        x_velocities: [1.418722328, 1.310392562, 1.244810515, 0.2712513091, 1.014523791, 0.6086437734, 1.33078737, -0.2989806777, 0.8682326774, 1.150377014]
        lengths: [284, 898, 476, 573, 200, 666, 338, 504, 389, 759]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1248.609592
        return_std: 360.0933987
        mean_x_velocity: 1.009126827
        mean_length: 638.3
        returns: [2001.147634, 736.3212749, 1568.535076, 1356.851067, 978.0260871, 978.4363664, 1132.106376, 946.1375273, 1567.685157, 1220.84935]
        x_velocities: [1.074413375, 1.386165271, 0.5714260059, 0.9002737934, 1.044533525, 1.191815387, 0.7155308884, 0.548570618, 1.475529973, 1.183009435]
        lengths: [966, 309, 1000, 715, 479, 447, 661, 612, 634, 560]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1137.314281
        return_std: 563.2417643
        mean_x_velocity: 1.107633764
        mean_length: 545.4
        returns: [681.6557227, 676.7193277, 1725.813604, 488.7214145, 2250.882361, 1733.828268, 729.5881978, 1166.942279, 1241.822107, 677.1695317]
        x_velocities: [1.395115912, 1.420144396, 1.220903445, 1.074066487, 1.253407958, 1.178391476, 1.063830987, 1.346027171, 1.002403175, 0.1220466369]
        lengths: [285, 280, 778, 236, 1000, 797, 354, 498, 621, 605]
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
return_ratio: 0.2803920162
learned_return_gap: 189373.3013
correlation:
  pearson: 0.9871708881
  pearson_without_learner: 0.9912367142
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 304870.745, 1000]
    - [expert_policy_rollouts, 4048.83688, 306072.7376, 1000]
    - [expert_policy_rollouts, 4053.739877, 307792.8784, 1000]
    - [expert_policy_rollouts, 3987.177222, 302239.0727, 1000]
    - [expert_policy_rollouts, 4065.961421, 307595.1157, 1000]
    - [expert_policy_rollouts, 4028.249693, 305287.7455, 1000]
    - [expert_policy_rollouts, 3982.894051, 302709.4891, 1000]
    - [expert_policy_rollouts, 4002.251265, 303371.2144, 1000]
    - [expert_policy_rollouts, 4014.063106, 303962.8488, 1000]
    - [expert_policy_rollouts, 4052.409166, 306726.8259, 1000]
    - [expert_policy_rollouts, 3962.09528, 300807.0706, 1000]
    - [expert_policy_rollouts, 4063.423989, 308673.3778, 1000]
    - [expert_policy_rollouts, 4010.436724, 305591.1612, 1000]
    - [expert_policy_rollouts, 3930.593707, 300504.5882, 1000]
    - [expert_policy_rollouts, 4070.143932, 307984.4048, 1000]
    - [expert_policy_rollouts, 4016.739864, 302082.1758, 1000]
    - [expert_policy_rollouts, 3961.943453, 300506.5126, 1000]
    - [expert_policy_rollouts, 4006.988812, 304319.2934, 1000]
    - [expert_policy_rollouts, 4045.281598, 307888.5368, 1000]
    - [expert_policy_rollouts, 4100.162949, 309939.1788, 1000]
    - [expert_policy_rollouts, 3956.858125, 301096.8973, 1000]
    - [expert_policy_rollouts, 4035.380463, 305284.3601, 1000]
    - [expert_policy_rollouts, 4046.900368, 306658.8337, 1000]
    - [expert_policy_rollouts, 4051.313586, 306644.2344, 1000]
    - [expert_policy_rollouts, 4014.125316, 304698.1028, 1000]
    - [expert_policy_rollouts, 4092.590881, 309755.8054, 1000]
    - [expert_policy_rollouts, 4025.654182, 305051.8241, 1000]
    - [expert_policy_rollouts, 4041.784137, 305995.4877, 1000]
    - [expert_policy_rollouts, 4029.548184, 305586.7031, 1000]
    - [expert_policy_rollouts, 4052.981994, 305717.1086, 1000]
    - [expert_policy_rollouts, 4033.013824, 305903.7679, 1000]
    - [expert_policy_rollouts, 4046.21099, 305825.6984, 1000]
    - [expert_policy_rollouts, 4001.231432, 302900.6001, 1000]
    - [expert_policy_rollouts, 4016.972984, 304346.6391, 1000]
    - [expert_policy_rollouts, 4044.068936, 306469.0208, 1000]
    - [expert_policy_rollouts, 3979.044438, 300998.0278, 1000]
    - [expert_policy_rollouts, 4005.635159, 303936.9332, 1000]
    - [expert_policy_rollouts, 4065.203026, 308325.2224, 1000]
    - [expert_policy_rollouts, 3986.72055, 302098.5462, 1000]
    - [expert_policy_rollouts, 4004.530761, 303835.5302, 1000]
    - [expert_policy_rollouts, 3989.665755, 301494.2272, 1000]
    - [expert_policy_rollouts, 4016.834086, 303956.5871, 1000]
    - [expert_policy_rollouts, 4002.071921, 303175.2026, 1000]
    - [expert_policy_rollouts, 4096.994205, 310968.1283, 1000]
    - [expert_policy_rollouts, 4064.99352, 307417.4434, 1000]
    - [expert_policy_rollouts, 4049.110631, 306866.7964, 1000]
    - [expert_policy_rollouts, 4070.198575, 308722.4256, 1000]
    - [expert_policy_rollouts, 3987.933218, 301698.4056, 1000]
    - [expert_policy_rollouts, 3994.965658, 303419.6865, 1000]
    - [expert_policy_rollouts, 4056.674163, 306157.0569, 1000]
    - [non_expert_demos, 1004.023947, 72690.17284, 1000]
    - [non_expert_demos, 1426.038802, 127888.9074, 1000]
    - [non_expert_demos, 770.1452222, 66095.15494, 1000]
    - [non_expert_demos, 653.1145581, 83084.79975, 1000]
    - [non_expert_demos, 1116.030618, 85051.74106, 1000]
    - [non_expert_demos, 800.2824836, 78385.46674, 1000]
    - [non_expert_demos, 738.1743557, 61963.27124, 1000]
    - [non_expert_demos, 116.3725304, 57231.83922, 1000]
    - [non_expert_demos, 608.6344687, 69133.0931, 1000]
    - [non_expert_demos, 1231.311419, 98224.89809, 1000]
    - [non_expert_demos, 1121.560765, 88106.60463, 1000]
    - [non_expert_demos, 1431.976223, 109300.72, 1000]
    - [non_expert_demos, 968.2301056, 71931.69115, 1000]
    - [non_expert_demos, 1242.084359, 118914.3715, 1000]
    - [non_expert_demos, 912.2611668, 97522.10598, 1000]
    - [non_expert_demos, 1109.821105, 110441.5149, 1000]
    - [non_expert_demos, 1408.3855, 129339.9774, 1000]
    - [non_expert_demos, 760.2568148, 72220.86662, 1000]
    - [non_expert_demos, 785.1861523, 62905.78998, 1000]
    - [non_expert_demos, 532.8104609, 60523.44028, 1000]
    - [non_expert_demos, 1013.490368, 107553.2478, 1000]
    - [non_expert_demos, 970.8891805, 107186.8955, 1000]
    - [non_expert_demos, 979.2819677, 88194.68982, 1000]
    - [non_expert_demos, 855.1520335, 81898.45825, 1000]
    - [non_expert_demos, 789.5556229, 70154.92263, 1000]
    - [non_expert_demos, 666.1133683, 83806.5662, 1000]
    - [non_expert_demos, 845.1116822, 84864.75262, 1000]
    - [non_expert_demos, 1412.807122, 116020.9456, 1000]
    - [non_expert_demos, 1059.999603, 131476.198, 1000]
    - [non_expert_demos, 781.6500007, 161333.3502, 1000]
    - [non_expert_demos, 626.7591033, 70439.86232, 1000]
    - [non_expert_demos, 901.5197208, 74724.11527, 1000]
    - [non_expert_demos, 771.222654, 72565.99934, 1000]
    - [non_expert_demos, 1094.210036, 93042.59528, 1000]
    - [non_expert_demos, 930.8104272, 73038.17691, 1000]
    - [non_expert_demos, 1154.794478, 147405.1048, 1000]
    - [non_expert_demos, 1627.626064, 157038.4487, 1000]
    - [non_expert_demos, 562.015312, 88448.98634, 1000]
    - [non_expert_demos, 929.3232533, 92319.83031, 1000]
    - [non_expert_demos, 1133.560514, 100184.7363, 1000]
    - [non_expert_demos, 714.3601371, 71943.44528, 1000]
    - [non_expert_demos, 764.2080192, 135412.3868, 1000]
    - [non_expert_demos, 896.8900518, 76445.86557, 1000]
    - [non_expert_demos, 758.7046049, 110299.7603, 1000]
    - [non_expert_demos, 985.6049359, 75129.70025, 1000]
    - [non_expert_demos, 951.2795171, 83215.84845, 1000]
    - [non_expert_demos, 894.6997899, 92929.81718, 1000]
    - [non_expert_demos, 739.747333, 64224.1687, 1000]
    - [non_expert_demos, 938.4308359, 79256.66014, 1000]
    - [non_expert_demos, 1290.40211, 128421.5392, 1000]
    - [learner_rollouts, 1666.963163, 155386.7737, 748]
    - [learner_rollouts, 1154.20214, 126346.8554, 699]
    - [learner_rollouts, 588.4794503, 51894.19335, 253]
    - [learner_rollouts, 1295.787397, 120968.6967, 594]
    - [learner_rollouts, 628.0478164, 69039.61294, 400]
    - [learner_rollouts, 1201.475748, 140006.6486, 830]
    - [learner_rollouts, 376.3142526, 56796.71199, 385]
    - [learner_rollouts, 410.101876, 37637.79348, 198]
    - [learner_rollouts, 2294.193605, 213041.6673, 1000]
    - [learner_rollouts, 1714.12251, 183849.0863, 1000]
    - [learner_rollouts, 459.117919, 40677.56356, 205]
    - [learner_rollouts, 995.4577044, 128788.3365, 767]
    - [learner_rollouts, 273.9342887, 33475.57208, 229]
    - [learner_rollouts, 576.6668884, 57112.00364, 293]
    - [learner_rollouts, 2292.051993, 210447.5097, 1000]
    - [learner_rollouts, 844.9998396, 94829.86193, 564]
    - [learner_rollouts, 1307.614765, 113588.3993, 521]
    - [learner_rollouts, 639.7561394, 60065.82595, 281]
    - [learner_rollouts, 668.456753, 77889.66377, 454]
    - [learner_rollouts, 586.9267146, 66488.23445, 390]
    - [learner_rollouts, 483.7452471, 54546.6384, 324]
    - [learner_rollouts, 1260.412287, 129726.6449, 666]
    - [learner_rollouts, 1203.506737, 106973.4504, 493]
    - [learner_rollouts, 1706.697877, 182109.0031, 1000]
    - [learner_rollouts, 625.3409185, 79068.23464, 482]
    - [learner_rollouts, 1911.888292, 176989.9326, 827]
    - [learner_rollouts, 1769.433883, 168269.0394, 819]
    - [learner_rollouts, 902.4091776, 86181.53689, 406]
    - [learner_rollouts, 718.3380688, 73183.38081, 378]
    - [learner_rollouts, 171.3936487, 30148.51968, 214]
    - [learner_rollouts, 839.3103237, 106625.3628, 623]
    - [learner_rollouts, 355.3704906, 39174.57238, 228]
    - [learner_rollouts, 459.0751035, 54404.32329, 342]
    - [learner_rollouts, 1475.00029, 167120.0347, 983]
    - [learner_rollouts, 1295.00423, 126975.4335, 634]
    - [learner_rollouts, 2177.227989, 209153.995, 1000]
    - [learner_rollouts, 1093.692159, 144670.2437, 1000]
    - [learner_rollouts, 1604.832452, 152829.1702, 765]
    - [learner_rollouts, 1449.197311, 138943.8618, 675]
    - [learner_rollouts, 1546.948383, 172110.397, 1000]
    - [learner_rollouts, 916.703105, 85627.11748, 414]
    - [learner_rollouts, 1141.088859, 158516.9803, 1000]
    - [learner_rollouts, 2284.931479, 214812.8481, 1000]
    - [learner_rollouts, 1997.472465, 183667.7098, 819]
    - [learner_rollouts, 1777.972913, 170115.2349, 767]
    - [learner_rollouts, 783.623833, 80859.83016, 412]
    - [learner_rollouts, 912.2992125, 94965.51892, 526]
    - [learner_rollouts, 997.5132248, 120841.2607, 722]
    - [learner_rollouts, 815.3857966, 79845.87244, 377]
    - [learner_rollouts, 364.7907038, 37687.79673, 216]
wasserstein:
  w1: 0.7209951298
  w2: 0.7714891608
  states_per_set: 1000
  expert_states_available: 145000
  learner_states_available: 16924
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.18 x the demos' distance per episode (rootx_vel 0.97, the demos' 2.97), below 0.80; its episodes last 564 steps, the demos' 1000 (below 0.80 of them); largest gap rootx_vel 1.81 spreads; demos against demos 0.01"
  largest_gap: 1.805988247
  largest_gap_state: rootx_vel
  mean_gap: 0.3563407288
  demos_against_demos_gap: 0.01412443454
  gap_limit: 2
  episode_length: 564.1333333
  demo_episode_length: 1000
  length_ratio: 0.5641333333
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.969176026
  speed: 0.9735136977
  progress_ratio: 0.1849642873
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootx_vel, 1.805988247, 0.9735136977, 2.969176026, 1.105025092]
    - [rooty, 0.7982772242, -0.07401576572, 0.1516996852, 0.2878663167]
    - [thigh_left_joint, 0.6645023952, -0.6343043739, -0.3354293248, 0.4501294642]
    - [thigh_joint, 0.5053904877, -0.2757836378, -0.1792092048, 0.2326212343]
    - [rootz, 0.3441526952, 1.268858246, 1.271717599, 0.09498763887]
    - [leg_left_joint, 0.2665163343, -0.4280249564, -0.335743671, 0.3786590823]
    - [leg_left_joint_vel, 0.244334348, -0.6119325307, 0.09504646063, 5.092350582]
    - [leg_joint, 0.2078547753, -0.1780396911, -0.1392585687, 0.247709792]
    - [thigh_left_joint_vel, 0.2007974351, -0.7260542943, -1.149470237, 5.040196432]
    - [foot_left_joint_vel, 0.1882601428, 0.3240404719, 1.302892275, 5.744332841]
    - [rootz_vel, 0.1567561295, -0.08163023319, 0.002001835579, 1.182050178]
    - [leg_joint_vel, 0.146872653, -0.4496749826, -0.1083784307, 4.461253559]
    - [rooty_vel, 0.1455950822, -0.4165322263, -0.4561933646, 4.167894123]
    - [foot_joint, 0.1122767999, 0.1109231913, 0.1784332892, 0.7078418598]
    - [thigh_joint_vel, 0.1020647589, -0.537023439, -0.4438044319, 4.268751474]
    - [foot_left_joint, 0.09900990133, -0.4795287753, -0.5020826574, 0.6801440105]
    - [foot_joint_vel, 0.06914298057, 0.2197659885, -0.2179762699, 6.330971773]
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
wall_s: 14.53110851
evaluated_run:
  directory: runs/walker2d_s5000_L3
  state: done
  completed_iterations: 75

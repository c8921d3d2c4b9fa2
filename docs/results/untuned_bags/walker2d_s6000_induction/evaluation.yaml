# treward evaluate --reward runs/walker2d_s6000_L3/reward.yaml --policy runs/walker2d_s6000_L3/policy.bin --bag bags/walker2d_s6000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 175.3*rootz + 185.1*rootx_vel + 5.541*foot_left_joint_vel + 335*rootz*rootx_vel + 15.06*rootz*foot_left_joint_vel + 32.72*rootx_vel*foot_left_joint_vel + 71.16*rootz*rootx_vel*foot_left_joint_vel - 18.92*foot_left_joint - 51.15*rootz*foot_left_joint - 155.8*foot_left_joint*rootx_vel - 324.3*rootz*foot_left_joint*rootx_vel + 481.4*rootx_vel^2 - 540.4*foot_left_joint*rootx_vel^2 + 118.1*rootx_vel^2*foot_left_joint_vel + 906.5*rootz*rootx_vel^2 + 975.5*rootx_vel^3 - 261.2*leg_left_joint*rootx_vel + 83.45*leg_left_joint*foot_left_joint + 1365*thigh_left_joint^2*rootx_vel + 158.5*thigh_left_joint^2 - 1148*thigh_left_joint*rootx_vel^2 + 453.4*thigh_left_joint*rootx_vel*foot_joint_vel + 232*leg_left_joint*foot_left_joint*rootx_vel + 277.4*foot_left_joint^2*rootx_vel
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
  policy_file: runs/walker2d_s6000_L3/policy.bin
  pooled:
    episodes: 30
    return_mean: 510.8493657
    return_std: 405.6680209
    mean_x_velocity: 0.9640217679
    mean_length: 248.7666667
  std_of_seed_means: 105.2901363
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 541.8294099
        return_std: 455.2075763
        mean_x_velocity: 0.8727269134
        mean_length: 280
        returns: [879.3075491, 477.6346756, 160.0177689, 262.4766535, 1239.087314, 1464.767803, 166.0088815, 294.7487569, 190.5269802, 283.7177158]
        x_velocities: [0.9231813036, 1.135498178, 0.9081183971, 0.6749675872, 1.428283436, 0.8639819567, 0.911182561, 0.8451369816, 0.7674790905, 0.2694396429]
        lengths: [458, 224, 84, 157, 511, 787, 87, 160, 108, 224]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 369.2276789
        return_std: 214.1358136
        mean_x_velocity: 0.9358576671
        mean_length: 185.6
        returns: [655.4874555, 157.8066093, 247.2741889, 162.2209988, 284.1063277, 363.3246397, 856.2997784, 293.1626354, 232.1360031, 440.4581521]
        x_velocities: [1.159348956, 0.7761609562, 0.6089675677, 0.8465945954, 1.188530527, 1.067376279, 1.244822747, 0.9062945035, 0.7883077643, 0.7721727752]
        lengths: [304, 89, 154, 88, 130, 176, 382, 154, 130, 249]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 621.4910084
        return_std: 455.3828137
        mean_x_velocity: 1.083480723
        mean_length: 280.7
        returns: [159.9676736, 163.1351467, 357.1401957, 656.9277791, 656.0166062, 159.8104597, 1360.19087, 734.8119531, 461.6268678, 1505.282532]
        x_velocities: [0.8417285833, 0.8782669707, 1.043965128, 0.9184418147, 0.8827829169, 0.8613110937, 1.436644196, 1.314171255, 1.045576599, 1.611918674]
        lengths: [87, 87, 175, 343, 349, 86, 559, 318, 226, 577]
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
return_ratio: 0.1288173479
learned_return_gap: 237198.6512
correlation:
  pearson: 0.9962195129
  pearson_without_learner: 0.9954230501
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 283924.868, 1000]
    - [expert_policy_rollouts, 4048.83688, 285231.3826, 1000]
    - [expert_policy_rollouts, 4053.739877, 287066.0621, 1000]
    - [expert_policy_rollouts, 3987.177222, 281000.2409, 1000]
    - [expert_policy_rollouts, 4065.961421, 287263.7879, 1000]
    - [expert_policy_rollouts, 4028.249693, 284606.0819, 1000]
    - [expert_policy_rollouts, 3982.894051, 280852.5209, 1000]
    - [expert_policy_rollouts, 4002.251265, 282224.0672, 1000]
    - [expert_policy_rollouts, 4014.063106, 282962.1336, 1000]
    - [expert_policy_rollouts, 4052.409166, 286501.9171, 1000]
    - [expert_policy_rollouts, 3962.09528, 278476.589, 1000]
    - [expert_policy_rollouts, 4063.423989, 289090.4397, 1000]
    - [expert_policy_rollouts, 4010.436724, 284661.2472, 1000]
    - [expert_policy_rollouts, 3930.593707, 278192.5423, 1000]
    - [expert_policy_rollouts, 4070.143932, 288555.8167, 1000]
    - [expert_policy_rollouts, 4016.739864, 280798.311, 1000]
    - [expert_policy_rollouts, 3961.943453, 278599.7204, 1000]
    - [expert_policy_rollouts, 4006.988812, 283131.1721, 1000]
    - [expert_policy_rollouts, 4045.281598, 287837.3326, 1000]
    - [expert_policy_rollouts, 4100.162949, 290521.015, 1000]
    - [expert_policy_rollouts, 3956.858125, 278931.1675, 1000]
    - [expert_policy_rollouts, 4035.380463, 285037.0483, 1000]
    - [expert_policy_rollouts, 4046.900368, 286998.7246, 1000]
    - [expert_policy_rollouts, 4051.313586, 285898.0065, 1000]
    - [expert_policy_rollouts, 4014.125316, 284578.8951, 1000]
    - [expert_policy_rollouts, 4092.590881, 290366.5142, 1000]
    - [expert_policy_rollouts, 4025.654182, 284112.5519, 1000]
    - [expert_policy_rollouts, 4041.784137, 285509.5017, 1000]
    - [expert_policy_rollouts, 4029.548184, 285164.3324, 1000]
    - [expert_policy_rollouts, 4052.981994, 285258.278, 1000]
    - [expert_policy_rollouts, 4033.013824, 285989.2461, 1000]
    - [expert_policy_rollouts, 4046.21099, 285132.3359, 1000]
    - [expert_policy_rollouts, 4001.231432, 280841.5162, 1000]
    - [expert_policy_rollouts, 4016.972984, 283507.519, 1000]
    - [expert_policy_rollouts, 4044.068936, 286058.9303, 1000]
    - [expert_policy_rollouts, 3979.044438, 279494.8649, 1000]
    - [expert_policy_rollouts, 4005.635159, 283034.6579, 1000]
    - [expert_policy_rollouts, 4065.203026, 288222.6969, 1000]
    - [expert_policy_rollouts, 3986.72055, 280483.3666, 1000]
    - [expert_policy_rollouts, 4004.530761, 282988.1838, 1000]
    - [expert_policy_rollouts, 3989.665755, 280248.8889, 1000]
    - [expert_policy_rollouts, 4016.834086, 283909.0212, 1000]
    - [expert_policy_rollouts, 4002.071921, 282641.1429, 1000]
    - [expert_policy_rollouts, 4096.994205, 291482.6472, 1000]
    - [expert_policy_rollouts, 4064.99352, 286997.6403, 1000]
    - [expert_policy_rollouts, 4049.110631, 286803.848, 1000]
    - [expert_policy_rollouts, 4070.198575, 289063.3122, 1000]
    - [expert_policy_rollouts, 3987.933218, 280242.1789, 1000]
    - [expert_policy_rollouts, 3994.965658, 282464.4733, 1000]
    - [expert_policy_rollouts, 4056.674163, 285498.8691, 1000]
    - [non_expert_demos, 776.2577773, 52395.69667, 1000]
    - [non_expert_demos, 1170.043758, 109707.9286, 1000]
    - [non_expert_demos, 1000.869947, 67802.77942, 1000]
    - [non_expert_demos, 503.923115, 39582.82365, 1000]
    - [non_expert_demos, 802.2753807, 84142.60949, 1000]
    - [non_expert_demos, 940.082802, 102032.145, 1000]
    - [non_expert_demos, 934.4904517, 63674.81851, 1000]
    - [non_expert_demos, 1255.197388, 93763.90544, 1000]
    - [non_expert_demos, 155.9757595, 42221.68098, 1000]
    - [non_expert_demos, 930.3245416, 65243.58871, 1000]
    - [non_expert_demos, 758.7961451, 55087.47144, 1000]
    - [non_expert_demos, 1293.423113, 84877.01823, 1000]
    - [non_expert_demos, 794.3466006, 62606.10807, 1000]
    - [non_expert_demos, 881.9214397, 73940.61565, 1000]
    - [non_expert_demos, 426.6529173, 90313.32136, 1000]
    - [non_expert_demos, 1098.662083, 64104.20658, 1000]
    - [non_expert_demos, 1015.091453, 74695.50854, 1000]
    - [non_expert_demos, 951.6226395, 70705.87001, 1000]
    - [non_expert_demos, 975.4384158, 71285.55415, 1000]
    - [non_expert_demos, 846.1984542, 64487.97458, 1000]
    - [non_expert_demos, 787.7235862, 57171.92889, 1000]
    - [non_expert_demos, 973.1556598, 73378.55808, 1000]
    - [non_expert_demos, 215.5912303, 34010.61625, 1000]
    - [non_expert_demos, 914.8580514, 64166.9505, 1000]
    - [non_expert_demos, 852.9235318, 61741.90074, 1000]
    - [non_expert_demos, 619.6886455, 45272.44375, 1000]
    - [non_expert_demos, 884.6998256, 58870.56705, 1000]
    - [non_expert_demos, 1161.880563, 85800.85029, 1000]
    - [non_expert_demos, 1093.444964, 83328.21108, 1000]
    - [non_expert_demos, 165.8249704, 33560.31333, 1000]
    - [non_expert_demos, 991.1915023, 63511.48474, 1000]
    - [non_expert_demos, 917.1754525, 112851.4189, 1000]
    - [non_expert_demos, 847.6804944, 77681.9103, 1000]
    - [non_expert_demos, 870.3028729, 63078.85183, 1000]
    - [non_expert_demos, 927.0776004, 93100.05787, 1000]
    - [non_expert_demos, 1472.350663, 98620.45849, 1000]
    - [non_expert_demos, 775.6539801, 55401.77733, 1000]
    - [non_expert_demos, 606.0376788, 47601.72337, 1000]
    - [non_expert_demos, 1233.169908, 111409.4294, 1000]
    - [non_expert_demos, 1172.603319, 95569.77917, 1000]
    - [non_expert_demos, 713.0091582, 83151.55271, 1000]
    - [non_expert_demos, 560.7173901, 49269.6562, 1000]
    - [non_expert_demos, 907.9539006, 71950.84283, 1000]
    - [non_expert_demos, 486.2082423, 56092.57177, 1000]
    - [non_expert_demos, 997.2662051, 68637.85264, 1000]
    - [non_expert_demos, 1016.381608, 103001.0778, 1000]
    - [non_expert_demos, 852.1742544, 79436.80132, 1000]
    - [non_expert_demos, 573.5510303, 49941.42536, 1000]
    - [non_expert_demos, 997.5479394, 83563.78898, 1000]
    - [non_expert_demos, 754.1075157, 53199.24781, 1000]
    - [learner_rollouts, 305.8329128, 24637.80629, 179]
    - [learner_rollouts, 785.371504, 65942.33629, 339]
    - [learner_rollouts, 430.0800069, 37286.24989, 266]
    - [learner_rollouts, 944.3238132, 72370.33857, 407]
    - [learner_rollouts, 1164.345688, 95195.5945, 433]
    - [learner_rollouts, 639.8857156, 51074.14913, 290]
    - [learner_rollouts, 573.8998719, 47607.75114, 305]
    - [learner_rollouts, 2395.489397, 180711.461, 926]
    - [learner_rollouts, 1306.016697, 101938.3687, 507]
    - [learner_rollouts, 163.4690154, 12900.47167, 91]
    - [learner_rollouts, 994.1577763, 84929.80397, 586]
    - [learner_rollouts, 323.0448314, 25097.47096, 192]
    - [learner_rollouts, 159.7731246, 12212.05638, 87]
    - [learner_rollouts, 210.6686278, 18319.49758, 149]
    - [learner_rollouts, 163.1459783, 12300.49776, 86]
    - [learner_rollouts, 233.4171043, 16642.29343, 139]
    - [learner_rollouts, 897.0344546, 71910.38473, 391]
    - [learner_rollouts, 1081.681197, 84532.59209, 490]
    - [learner_rollouts, 664.6702807, 54285.77127, 333]
    - [learner_rollouts, 837.2774056, 69537.44611, 373]
    - [learner_rollouts, 277.8032012, 20688.21541, 149]
    - [learner_rollouts, 502.9584921, 40987.28243, 273]
    - [learner_rollouts, 532.9604154, 39721.18032, 217]
    - [learner_rollouts, 1802.841253, 137603.0028, 668]
    - [learner_rollouts, 538.6854954, 43364.89625, 277]
    - [learner_rollouts, 268.6583535, 22131.9629, 169]
    - [learner_rollouts, 941.2973605, 79518.68452, 354]
    - [learner_rollouts, 854.8363278, 76506.80505, 325]
    - [learner_rollouts, 303.9922964, 23506.79769, 154]
    - [learner_rollouts, 1536.347581, 126507.2665, 734]
    - [learner_rollouts, 690.5579667, 54778.74409, 315]
    - [learner_rollouts, 761.5858047, 62787.67877, 344]
    - [learner_rollouts, 214.9919564, 18748.70704, 153]
    - [learner_rollouts, 1219.771189, 93536.01289, 468]
    - [learner_rollouts, 214.7396527, 15871.279, 100]
    - [learner_rollouts, 1002.803527, 83577.13726, 518]
    - [learner_rollouts, 926.5490366, 79081.24897, 580]
    - [learner_rollouts, 167.3369537, 12563.5015, 90]
    - [learner_rollouts, 181.8669827, 14354.66002, 91]
    - [learner_rollouts, 708.6435796, 55511.26635, 324]
    - [learner_rollouts, 1402.030642, 108758.6808, 576]
    - [learner_rollouts, 430.5469738, 35006.16426, 225]
    - [learner_rollouts, 381.1788054, 33665.02104, 262]
    - [learner_rollouts, 708.239013, 54100.76039, 306]
    - [learner_rollouts, 439.9345326, 36703.27172, 263]
    - [learner_rollouts, 2174.245077, 177661.1057, 865]
    - [learner_rollouts, 1172.37143, 91478.91924, 521]
    - [learner_rollouts, 195.6553375, 14573.58339, 103]
    - [learner_rollouts, 1323.518031, 99969.62909, 506]
    - [learner_rollouts, 368.6851526, 30219.34068, 204]
wasserstein:
  w1: 0.7502753727
  w2: 0.8087059348
  states_per_set: 1000
  expert_states_available: 140000
  learner_states_available: 7463
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.09 x the demos' distance per episode (rootx_vel 1.05, the demos' 2.97), below 0.80; its episodes last 249 steps, the demos' 1000 (below 0.80 of them); largest gap rootx_vel 1.73 spreads; demos against demos 0.01"
  largest_gap: 1.726512669
  largest_gap_state: rootx_vel
  mean_gap: 0.4253235564
  demos_against_demos_gap: 0.01459852354
  gap_limit: 2
  episode_length: 248.7666667
  demo_episode_length: 1000
  length_ratio: 0.2487666667
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.966847827
  speed: 1.050628755
  progress_ratio: 0.08809397329
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootx_vel, 1.726512669, 1.050628755, 2.966847827, 1.110268757]
    - [leg_left_joint, 1.020237509, -0.7005651582, -0.3372885928, 0.3807699945]
    - [rootz, 0.6826798587, 1.2179233, 1.271805339, 0.09532053892]
    - [rooty, 0.6526151872, 0.005077383496, 0.1515802634, 0.2885506977]
    - [thigh_left_joint, 0.4732594847, -0.5464821684, -0.3345973096, 0.4477995492]
    - [thigh_joint, 0.4341735342, -0.2503573858, -0.1786787477, 0.2332551529]
    - [leg_left_joint_vel, 0.3309674851, -1.184191628, 0.08966884418, 5.093079732]
    - [foot_left_joint_vel, 0.2912898407, -0.1066902556, 1.301314544, 5.745159082]
    - [leg_joint, 0.2534579178, -0.1829770648, -0.1402776274, 0.2489511553]
    - [foot_joint, 0.2064894608, 0.297759924, 0.1784667262, 0.7080232401]
    - [rootz_vel, 0.1943559452, -0.2166272352, 0.003357659663, 1.182278284]
    - [thigh_left_joint_vel, 0.1902307305, -0.7709258699, -1.138800556, 5.032143789]
    - [foot_left_joint, 0.1877496081, -0.5495723371, -0.5046705227, 0.6782983915]
    - [thigh_joint_vel, 0.1774977252, -0.8352083884, -0.4382129639, 4.258545598]
    - [rooty_vel, 0.1706194328, -0.3847129572, -0.4531236343, 4.164422739]
    - [foot_joint_vel, 0.1562450422, 0.1848557485, -0.2217956431, 6.324545486]
    - [leg_joint_vel, 0.0821190278, -0.3393296973, -0.1073205745, 4.472159104]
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
wall_s: 17.49398667
evaluated_run:
  directory: runs/walker2d_s6000_L3
  state: done
  completed_iterations: 75

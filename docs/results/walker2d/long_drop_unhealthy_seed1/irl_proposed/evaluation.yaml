# treward evaluate --reward runs/w2_long_drop_unhealthy_seed1/reward.yaml --policy runs/w2_long_drop_unhealthy_seed1/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 193.7*rootz + 213.1*rootx_vel + 7.962*foot_left_joint_vel + 409*rootz*rootx_vel + 22.39*rootz*foot_left_joint_vel + 49.6*rootx_vel*foot_left_joint_vel + 113.2*rootz*rootx_vel*foot_left_joint_vel + 620.9*rootx_vel^2 + 173.2*rootx_vel^2*foot_left_joint_vel - 15.25*foot_left_joint - 1.188*foot_joint_vel + 4.821*leg_left_joint_vel - 34.44*foot_left_joint*foot_joint_vel - 58.56*foot_left_joint*leg_left_joint_vel + 40.84*foot_joint_vel*leg_left_joint_vel - 2.03*foot_left_joint*foot_joint_vel*leg_left_joint_vel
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
  policy_file: runs/w2_long_drop_unhealthy_seed1/policy.bin
  pooled:
    episodes: 30
    return_mean: 3206.51521
    return_std: 859.5329893
    mean_x_velocity: 2.342584051
    mean_length: 930.9
  std_of_seed_means: 162.8964712
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3435.639015
        return_std: 160.6967153
        mean_x_velocity: 2.438029987
        mean_length: 1000
        returns: [3407.039191, 3344.513682, 3514.138587, 3641.158965, 3581.910081, 3109.722596, 3648.510347, 3453.702191, 3373.763419, 3281.931092]
        x_velocities: [2.409731853, 2.346817582, 2.516542001, 2.643419421, 2.584323695, 2.112252508, 2.650834685, 2.455997423, 2.37599675, 2.284383952]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3071.226466
        return_std: 978.1367256
        mean_x_velocity: 2.22550894
        mean_length: 913.9
        returns: [3278.315142, 3293.664102, 3512.660531, 2755.393439, 3748.248187, 245.0473397, 3369.955556, 3622.95781, 3623.003612, 3263.018943]
        x_velocities: [2.281007508, 2.296111613, 2.514873609, 1.758201326, 2.750494881, 0.7662711317, 2.372247613, 2.625210893, 2.625333684, 2.265337142]
        lengths: [1000, 1000, 1000, 1000, 1000, 139, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3112.680149
        return_std: 1074.341756
        mean_x_velocity: 2.364213224
        mean_length: 878.8
        returns: [3346.073048, 3636.828076, 3624.339718, 3733.857119, 3754.768069, 175.9114246, 3309.577641, 3526.631065, 3814.671789, 2204.143537]
        x_velocities: [2.348654143, 2.639021926, 2.626629903, 2.736129809, 2.756974594, 0.6321830267, 2.312203749, 2.528860982, 2.817252502, 2.244221611]
        lengths: [1000, 1000, 1000, 1000, 1000, 108, 1000, 1000, 1000, 680]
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
return_ratio: 0.8090051698
learned_return_gap: 40715.75695
correlation:
  pearson: 0.9958566871
  pearson_without_learner: 0.9955422688
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 224780.3664, 1000]
    - [expert_policy_rollouts, 4048.83688, 225816.0635, 1000]
    - [expert_policy_rollouts, 4053.739877, 226856.4942, 1000]
    - [expert_policy_rollouts, 3987.177222, 222704.4293, 1000]
    - [expert_policy_rollouts, 4065.961421, 227029.9728, 1000]
    - [expert_policy_rollouts, 4028.249693, 225207.5263, 1000]
    - [expert_policy_rollouts, 3982.894051, 223120.0119, 1000]
    - [expert_policy_rollouts, 4002.251265, 223592.5742, 1000]
    - [expert_policy_rollouts, 4014.063106, 223860.9493, 1000]
    - [expert_policy_rollouts, 4052.409166, 226044.7932, 1000]
    - [expert_policy_rollouts, 3962.09528, 221628.9425, 1000]
    - [expert_policy_rollouts, 4063.423989, 226517.9298, 1000]
    - [expert_policy_rollouts, 4010.436724, 224782.5251, 1000]
    - [expert_policy_rollouts, 3930.593707, 221098.8223, 1000]
    - [expert_policy_rollouts, 4070.143932, 226718.3098, 1000]
    - [expert_policy_rollouts, 4016.739864, 223994.6576, 1000]
    - [expert_policy_rollouts, 3961.943453, 221507.3806, 1000]
    - [expert_policy_rollouts, 4006.988812, 224232.7617, 1000]
    - [expert_policy_rollouts, 4045.281598, 226248.5177, 1000]
    - [expert_policy_rollouts, 4100.162949, 228797.669, 1000]
    - [expert_policy_rollouts, 3956.858125, 221995.2303, 1000]
    - [expert_policy_rollouts, 4035.380463, 224636.5877, 1000]
    - [expert_policy_rollouts, 4046.900368, 225848.8137, 1000]
    - [expert_policy_rollouts, 4051.313586, 226288.3536, 1000]
    - [expert_policy_rollouts, 4014.125316, 223768.9447, 1000]
    - [expert_policy_rollouts, 4092.590881, 227813.2154, 1000]
    - [expert_policy_rollouts, 4025.654182, 224656.5002, 1000]
    - [expert_policy_rollouts, 4041.784137, 225184.7427, 1000]
    - [expert_policy_rollouts, 4029.548184, 224400.5786, 1000]
    - [expert_policy_rollouts, 4052.981994, 225260.2084, 1000]
    - [expert_policy_rollouts, 4033.013824, 224776.695, 1000]
    - [expert_policy_rollouts, 4046.21099, 225687.8259, 1000]
    - [expert_policy_rollouts, 4001.231432, 223876.8107, 1000]
    - [expert_policy_rollouts, 4016.972984, 224127.5487, 1000]
    - [expert_policy_rollouts, 4044.068936, 225658.0057, 1000]
    - [expert_policy_rollouts, 3979.044438, 221690.5434, 1000]
    - [expert_policy_rollouts, 4005.635159, 223633.4753, 1000]
    - [expert_policy_rollouts, 4065.203026, 227414.5738, 1000]
    - [expert_policy_rollouts, 3986.72055, 222584.4238, 1000]
    - [expert_policy_rollouts, 4004.530761, 223796.0246, 1000]
    - [expert_policy_rollouts, 3989.665755, 222284.142, 1000]
    - [expert_policy_rollouts, 4016.834086, 223764.8581, 1000]
    - [expert_policy_rollouts, 4002.071921, 223036.2135, 1000]
    - [expert_policy_rollouts, 4096.994205, 229248.3448, 1000]
    - [expert_policy_rollouts, 4064.99352, 226973.1587, 1000]
    - [expert_policy_rollouts, 4049.110631, 225828.3583, 1000]
    - [expert_policy_rollouts, 4070.198575, 226743.2596, 1000]
    - [expert_policy_rollouts, 3987.933218, 222396.0598, 1000]
    - [expert_policy_rollouts, 3994.965658, 223239.7533, 1000]
    - [expert_policy_rollouts, 4056.674163, 226215.9977, 1000]
    - [non_expert_demos, 1120.359104, 70589.99751, 1000]
    - [non_expert_demos, 278.0873761, 47727.97967, 1000]
    - [non_expert_demos, 943.4826739, 72279.53837, 1000]
    - [non_expert_demos, 1664.709049, 93533.77046, 1000]
    - [non_expert_demos, 904.8202862, 52387.3278, 1000]
    - [non_expert_demos, 703.5976451, 47709.38395, 1000]
    - [non_expert_demos, 57.64397279, 28515.50606, 1000]
    - [non_expert_demos, 1178.809541, 79728.09944, 1000]
    - [non_expert_demos, 983.7467352, 71012.63349, 1000]
    - [non_expert_demos, 159.695959, 41721.85033, 1000]
    - [non_expert_demos, 854.2715026, 62053.69624, 1000]
    - [non_expert_demos, 1263.081185, 75908.05009, 1000]
    - [non_expert_demos, 790.5053699, 52868.24195, 1000]
    - [non_expert_demos, 864.2927702, 46349.58978, 1000]
    - [non_expert_demos, 680.0138701, 43540.68834, 1000]
    - [non_expert_demos, 1306.722745, 81871.91149, 1000]
    - [non_expert_demos, 831.3384096, 62819.35298, 1000]
    - [non_expert_demos, 1011.817843, 59741.15101, 1000]
    - [non_expert_demos, 976.5769086, 52579.23396, 1000]
    - [non_expert_demos, 1313.924461, 83970.49977, 1000]
    - [non_expert_demos, 950.5543833, 64167.50069, 1000]
    - [non_expert_demos, 886.2406551, 73984.72458, 1000]
    - [non_expert_demos, 909.4759795, 63453.76769, 1000]
    - [non_expert_demos, 694.931311, 50281.59865, 1000]
    - [non_expert_demos, 1028.806988, 59279.73994, 1000]
    - [non_expert_demos, 1031.115207, 87149.15691, 1000]
    - [non_expert_demos, 875.0306982, 46773.85415, 1000]
    - [non_expert_demos, 887.1259189, 52093.21897, 1000]
    - [non_expert_demos, 1163.803653, 65166.48818, 1000]
    - [non_expert_demos, 883.1051273, 59951.72619, 1000]
    - [non_expert_demos, 804.2867271, 48503.00712, 1000]
    - [non_expert_demos, 522.3901396, 54481.99691, 1000]
    - [non_expert_demos, 228.4655711, 49735.95034, 1000]
    - [non_expert_demos, 83.27403145, 46128.05768, 1000]
    - [non_expert_demos, 183.4977151, 43937.4974, 1000]
    - [non_expert_demos, 865.8041401, 50462.22627, 1000]
    - [non_expert_demos, 924.2214697, 48739.38932, 1000]
    - [non_expert_demos, 443.7344638, 58006.43132, 1000]
    - [non_expert_demos, 219.4157856, 45356.60868, 1000]
    - [non_expert_demos, 722.5765014, 46702.91069, 1000]
    - [non_expert_demos, 821.9534999, 69987.94418, 1000]
    - [non_expert_demos, 995.8941649, 55840.17377, 1000]
    - [non_expert_demos, 917.2041509, 55523.2674, 1000]
    - [non_expert_demos, 1038.934101, 64475.75806, 1000]
    - [non_expert_demos, 1173.567872, 61278.3138, 1000]
    - [non_expert_demos, 543.2635738, 45404.21813, 1000]
    - [non_expert_demos, 914.2767352, 58704.80817, 1000]
    - [non_expert_demos, 817.162339, 63240.42732, 1000]
    - [non_expert_demos, 1190.050936, 66132.7915, 1000]
    - [non_expert_demos, 761.1889444, 64502.93089, 1000]
    - [learner_rollouts, 2058.743473, 116658.7614, 608]
    - [learner_rollouts, 3436.633423, 192657.8533, 1000]
    - [learner_rollouts, 3340.533093, 187443.8369, 1000]
    - [learner_rollouts, 3470.799463, 195021.3435, 1000]
    - [learner_rollouts, 3731.212879, 204438.0962, 1000]
    - [learner_rollouts, 3609.110204, 202206.0044, 1000]
    - [learner_rollouts, 3738.661922, 204745.7837, 1000]
    - [learner_rollouts, 3559.021794, 199956.5291, 1000]
    - [learner_rollouts, 3276.065608, 186407.9284, 1000]
    - [learner_rollouts, 309.4924765, 28410.04726, 225]
    - [learner_rollouts, 3514.251282, 196246.5998, 1000]
    - [learner_rollouts, 316.0909072, 29899.80693, 233]
    - [learner_rollouts, 3718.88855, 203848.5702, 1000]
    - [learner_rollouts, 3263.458993, 188618.6673, 1000]
    - [learner_rollouts, 156.761201, 11729.42724, 96]
    - [learner_rollouts, 3392.159752, 191008.0662, 1000]
    - [learner_rollouts, 3663.31956, 201575.6214, 1000]
    - [learner_rollouts, 3691.131352, 203419.7862, 1000]
    - [learner_rollouts, 3728.913755, 205446.5162, 1000]
    - [learner_rollouts, 3458.594633, 195395.4011, 1000]
    - [learner_rollouts, 2894.169886, 177818.5638, 1000]
    - [learner_rollouts, 3501.251496, 196936.7306, 1000]
    - [learner_rollouts, 3532.662762, 197173.1343, 1000]
    - [learner_rollouts, 3608.947597, 201111.6191, 1000]
    - [learner_rollouts, 3339.017551, 188698.2976, 1000]
    - [learner_rollouts, 3526.707307, 195939.4497, 1000]
    - [learner_rollouts, 3589.495044, 196292.9879, 1000]
    - [learner_rollouts, 3641.540837, 199143.7833, 1000]
    - [learner_rollouts, 3661.845116, 201147.2689, 1000]
    - [learner_rollouts, 3383.592721, 191060.4442, 1000]
    - [learner_rollouts, 3706.382281, 207793.7058, 1000]
    - [learner_rollouts, 3175.406082, 185407.7865, 1000]
    - [learner_rollouts, 3388.801343, 190551.7528, 1000]
    - [learner_rollouts, 527.5628623, 34606.04727, 239]
    - [learner_rollouts, 3638.971871, 200905.0495, 1000]
    - [learner_rollouts, 3634.143903, 200533.4794, 1000]
    - [learner_rollouts, 370.1957951, 24384.95574, 172]
    - [learner_rollouts, 2640.676698, 163072.5364, 1000]
    - [learner_rollouts, 3381.031814, 191203.0036, 1000]
    - [learner_rollouts, 3501.484964, 195056.2188, 1000]
    - [learner_rollouts, 3645.804657, 201665.4865, 1000]
    - [learner_rollouts, 3321.962077, 190170.3282, 1000]
    - [learner_rollouts, 3511.05659, 196435.1556, 1000]
    - [learner_rollouts, 2437.580511, 142408.3568, 814]
    - [learner_rollouts, 3152.057123, 185976.7828, 1000]
    - [learner_rollouts, 3492.973938, 194138.4201, 1000]
    - [learner_rollouts, 3289.229922, 188750.9609, 1000]
    - [learner_rollouts, 1131.75388, 71087.69389, 449]
    - [learner_rollouts, 3491.527034, 197229.1848, 1000]
    - [learner_rollouts, 3589.40564, 198394.9824, 1000]
wasserstein:
  w1: 0.654399943
  w2: 0.7213966486
  states_per_set: 1000
  expert_states_available: 139000
  learner_states_available: 27927
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 15.35588635

# treward evaluate --reward /work/main/runs/results_walker2d_noterm/irl_manual/reward.yaml --policy /work/main/runs/results_walker2d_noterm/irl_manual/policy.bin --bag runs/walker2d_demo_noterm.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 210.1*rootx_vel + 80.67*rootz + 100.5*rootz^2 + 25.74*rooty^2
reward_parameters: 4
config:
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
  policy_file: /work/main/runs/results_walker2d_noterm/irl_manual/policy.bin
  pooled:
    episodes: 30
    return_mean: 1148.322697
    return_std: 197.1623043
    mean_x_velocity: 0.1512528136
    mean_length: 1000
  std_of_seed_means: 73.25083807
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1250.437748
        return_std: 183.0942605
        mean_x_velocity: 0.2534514921
        mean_length: 1000
        returns: [1113.68342, 1092.614293, 907.3531904, 1140.479802, 1371.044953, 1462.21711, 1206.254472, 1384.647977, 1291.413702, 1534.668565]
        x_velocities: [0.1166609751, 0.09563503923, -0.08999322, 0.1435144649, 0.3742105374, 0.465302315, 0.2091847504, 0.3877531132, 0.294466392, 0.5377805535]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1112.362029
        return_std: 182.3983986
        mean_x_velocity: 0.1152765806
        mean_length: 1000
        returns: [1085.804293, 837.0986215, 1352.399635, 1175.15059, 1287.001217, 918.1748355, 1226.6267, 1201.755741, 1229.884105, 809.7245488]
        x_velocities: [0.08885640476, -0.1602298752, 0.3554377187, 0.178224576, 0.2899579479, -0.07916060214, 0.2296499121, 0.2046526666, 0.2330930849, -0.1877160275]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1082.168313
        return_std: 183.6550647
        mean_x_velocity: 0.08503036806
        mean_length: 1000
        returns: [972.1007184, 852.4202484, 1425.143079, 1009.205255, 1067.351286, 919.560369, 902.0471699, 1232.042497, 1099.71578, 1342.096732]
        x_velocities: [-0.02521463974, -0.1450041715, 0.42837303, 0.01190205279, 0.07038577837, -0.07786320074, -0.09538910025, 0.2350679149, 0.1028587576, 0.3451872593]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/walker2d_expert.bin
  pooled:
    episodes: 30
    return_mean: 3729.958311
    return_std: 100.3376448
    mean_x_velocity: 2.732483992
    mean_length: 1000
  std_of_seed_means: 5.235725354
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3723.601456
        return_std: 70.07583651
        mean_x_velocity: 2.726158327
        mean_length: 1000
        returns: [3633.588039, 3639.796262, 3845.392102, 3697.500442, 3693.7233, 3724.156626, 3830.540716, 3676.518673, 3710.064186, 3784.734219]
        x_velocities: [2.636022067, 2.64228472, 2.848094622, 2.699976933, 2.696192666, 2.726804933, 2.833011641, 2.678979703, 2.712701671, 2.787514314]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3736.424903
        return_std: 132.7313444
        mean_x_velocity: 2.738919052
        mean_length: 1000
        returns: [3729.287758, 3805.236652, 3845.877049, 3823.492074, 3648.123358, 3795.057985, 3846.417985, 3801.081697, 3388.139447, 3681.535029]
        x_velocities: [2.73175094, 2.80777578, 2.848456706, 2.825962979, 2.650608407, 2.797716101, 2.848869069, 2.803545375, 2.390566529, 2.683938631]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3729.848573
        return_std: 87.1347104
        mean_x_velocity: 2.732374598
        mean_length: 1000
        returns: [3712.467145, 3768.341814, 3716.224079, 3662.232256, 3627.448839, 3693.40848, 3809.857361, 3594.307506, 3871.440695, 3842.757557]
        x_velocities: [2.715310688, 2.77075121, 2.718882749, 2.66474858, 2.62990125, 2.695882722, 2.812336935, 2.596730046, 2.873985292, 2.845216508]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 150
  return_mean: 3556.460109
  return_std: 750.3027981
expert_reference: expert_demos
expert_return: 3556.460109
return_ratio: 0.3228836151
correlation:
  pearson: 0.8861550418
  pearson_without_learner: 0.9995130042
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3789.444872, 94456.79882, 1000]
    - [expert_policy_rollouts, 3585.416532, 92181.62668, 1000]
    - [expert_policy_rollouts, 3602.703501, 92610.09809, 1000]
    - [expert_policy_rollouts, 3867.896572, 94003.3003, 1000]
    - [expert_policy_rollouts, 3872.42594, 94939.42249, 1000]
    - [expert_policy_rollouts, 3499.215675, 90475.80499, 1000]
    - [expert_policy_rollouts, 3807.48471, 94239.00344, 1000]
    - [expert_policy_rollouts, 3756.19826, 96383.40453, 1000]
    - [expert_policy_rollouts, 3720.659208, 93955.42743, 1000]
    - [expert_policy_rollouts, 3622.997194, 92296.35401, 1000]
    - [expert_policy_rollouts, 3862.621837, 96625.29544, 1000]
    - [expert_policy_rollouts, 3626.73335, 92384.13501, 1000]
    - [expert_policy_rollouts, 3762.251251, 95046.70362, 1000]
    - [expert_policy_rollouts, 3661.470997, 91910.51639, 1000]
    - [expert_policy_rollouts, 3836.775414, 95351.72438, 1000]
    - [expert_policy_rollouts, 3806.850314, 94423.9518, 1000]
    - [expert_policy_rollouts, 3586.072331, 92048.08665, 1000]
    - [expert_policy_rollouts, 3056.328835, 75484.26721, 797]
    - [expert_policy_rollouts, 3740.233036, 95194.21208, 1000]
    - [expert_policy_rollouts, 3850.957875, 94738.36596, 1000]
    - [expert_policy_rollouts, 3973.939342, 100539.4804, 1000]
    - [expert_policy_rollouts, 3760.04681, 94729.63545, 1000]
    - [expert_policy_rollouts, 3702.558539, 92263.80141, 1000]
    - [expert_policy_rollouts, 3826.845157, 94893.09948, 1000]
    - [expert_policy_rollouts, 3794.380049, 93746.93253, 1000]
    - [expert_policy_rollouts, 3714.327486, 93058.78693, 1000]
    - [expert_policy_rollouts, 3928.928679, 97445.89082, 1000]
    - [expert_policy_rollouts, 3570.713343, 91199.77402, 1000]
    - [expert_policy_rollouts, 3797.878482, 94891.06923, 1000]
    - [expert_policy_rollouts, 3725.397254, 93861.98578, 1000]
    - [expert_policy_rollouts, 3874.442595, 95102.65591, 1000]
    - [expert_policy_rollouts, 3839.135976, 93601.79117, 1000]
    - [expert_policy_rollouts, 3603.572633, 92424.69236, 1000]
    - [expert_policy_rollouts, 3559.367261, 91710.9444, 1000]
    - [expert_policy_rollouts, 3877.272544, 94755.48334, 1000]
    - [expert_policy_rollouts, 3820.876926, 94368.80291, 1000]
    - [expert_policy_rollouts, 3881.411849, 97927.65516, 1000]
    - [expert_policy_rollouts, 3787.499032, 96057.16316, 1000]
    - [expert_policy_rollouts, 3870.859177, 97940.78174, 1000]
    - [expert_policy_rollouts, 3858.883509, 95182.72061, 1000]
    - [expert_policy_rollouts, 3731.88489, 91689.46251, 1000]
    - [expert_policy_rollouts, 3573.83583, 92254.15125, 1000]
    - [expert_policy_rollouts, 3769.456665, 95302.64487, 1000]
    - [expert_policy_rollouts, 3499.757888, 89928.03678, 1000]
    - [expert_policy_rollouts, 3791.891388, 95380.07338, 1000]
    - [expert_policy_rollouts, 3616.37997, 93033.77648, 1000]
    - [expert_policy_rollouts, 3680.236519, 92623.44644, 1000]
    - [expert_policy_rollouts, 3781.688918, 94031.47094, 1000]
    - [expert_policy_rollouts, 3909.690533, 95303.34383, 1000]
    - [expert_policy_rollouts, 3897.251891, 95693.98353, 1000]
    - [non_expert_policy_rollouts, 345.5126983, 13249.47508, 191]
    - [non_expert_policy_rollouts, 334.9382139, 12695.43348, 192]
    - [non_expert_policy_rollouts, 354.8013995, 13008.0274, 186]
    - [non_expert_policy_rollouts, 413.2006534, 16404.60188, 246]
    - [non_expert_policy_rollouts, 447.0575496, 16314.44103, 231]
    - [non_expert_policy_rollouts, 368.1791071, 13065.13061, 193]
    - [non_expert_policy_rollouts, 291.8067445, 10985.87027, 172]
    - [non_expert_policy_rollouts, 321.1917844, 12628.54218, 180]
    - [non_expert_policy_rollouts, 383.7453108, 14247.96747, 213]
    - [non_expert_policy_rollouts, 301.9031611, 11517.56806, 175]
    - [non_expert_policy_rollouts, 322.4029797, 12531.14728, 189]
    - [non_expert_policy_rollouts, 336.3939795, 13135.6131, 198]
    - [non_expert_policy_rollouts, 351.2443354, 13066.36667, 188]
    - [non_expert_policy_rollouts, 447.0592041, 14951.20101, 200]
    - [non_expert_policy_rollouts, 404.7381421, 14636.88056, 206]
    - [non_expert_policy_rollouts, 454.8417796, 16625.96445, 246]
    - [non_expert_policy_rollouts, 364.4562924, 13705.18522, 210]
    - [non_expert_policy_rollouts, 314.7236425, 12120.41779, 185]
    - [non_expert_policy_rollouts, 330.0150789, 12539.24779, 190]
    - [non_expert_policy_rollouts, 280.0930396, 11086.32591, 174]
    - [non_expert_policy_rollouts, 402.9905724, 15604.87737, 224]
    - [non_expert_policy_rollouts, 369.8487032, 13726.79834, 201]
    - [non_expert_policy_rollouts, 353.7398677, 13350.34012, 202]
    - [non_expert_policy_rollouts, 328.6477941, 12533.93249, 177]
    - [non_expert_policy_rollouts, 350.9136882, 13586.79788, 204]
    - [non_expert_policy_rollouts, 288.6752103, 11173.766, 169]
    - [non_expert_policy_rollouts, 335.8241401, 12106.80168, 172]
    - [non_expert_policy_rollouts, 360.4070846, 13363.8539, 196]
    - [non_expert_policy_rollouts, 371.6985301, 13497.80373, 194]
    - [non_expert_policy_rollouts, 93.26882785, 9388.804989, 177]
    - [non_expert_policy_rollouts, 381.2488733, 14226.44529, 209]
    - [non_expert_policy_rollouts, 405.901833, 14561.56975, 212]
    - [non_expert_policy_rollouts, 338.6504545, 12706.9337, 183]
    - [non_expert_policy_rollouts, 302.4537179, 11848.82625, 179]
    - [non_expert_policy_rollouts, 255.2811485, 10011.04573, 159]
    - [non_expert_policy_rollouts, 299.0126064, 11936.29413, 175]
    - [non_expert_policy_rollouts, 314.7803167, 10923.08678, 157]
    - [non_expert_policy_rollouts, 398.6765258, 15103.30508, 220]
    - [non_expert_policy_rollouts, 336.9272419, 12686.71068, 183]
    - [non_expert_policy_rollouts, 485.1083506, 16462.45201, 216]
    - [non_expert_policy_rollouts, 401.8530205, 14941.78046, 216]
    - [non_expert_policy_rollouts, 513.5366219, 17869.66426, 258]
    - [non_expert_policy_rollouts, 447.0419262, 20130.87271, 312]
    - [non_expert_policy_rollouts, 336.8261697, 12984.63196, 198]
    - [non_expert_policy_rollouts, 403.6900176, 14308.74163, 209]
    - [non_expert_policy_rollouts, 327.4753844, 12520.18138, 175]
    - [non_expert_policy_rollouts, 330.5806921, 12539.66205, 189]
    - [non_expert_policy_rollouts, 374.265342, 13821.51817, 205]
    - [non_expert_policy_rollouts, 304.7330905, 11891.31909, 180]
    - [non_expert_policy_rollouts, 405.1439795, 14635.91039, 221]
    - [learner_rollouts, 1190.918803, 67029.86364, 1000]
    - [learner_rollouts, 1048.962566, 67202.73249, 1000]
    - [learner_rollouts, 1237.214637, 67319.21277, 1000]
    - [learner_rollouts, 1297.200738, 66895.92817, 1000]
    - [learner_rollouts, 1214.875107, 66515.89801, 1000]
    - [learner_rollouts, 1124.50474, 68088.02654, 1000]
    - [learner_rollouts, 962.3282149, 66822.50276, 1000]
    - [learner_rollouts, 1239.764436, 68443.21941, 1000]
    - [learner_rollouts, 838.7532099, 66313.56905, 1000]
    - [learner_rollouts, 971.1855378, 43905.17903, 596]
    - [learner_rollouts, 1051.174518, 66089.58051, 1000]
    - [learner_rollouts, 1552.354226, 69796.67111, 1000]
    - [learner_rollouts, 1371.069429, 68949.2546, 1000]
    - [learner_rollouts, 807.4370393, 67056.68947, 1000]
    - [learner_rollouts, 941.2031544, 68664.35905, 1000]
    - [learner_rollouts, 1113.468757, 65241.98755, 1000]
    - [learner_rollouts, 1483.088113, 59082.53029, 802]
    - [learner_rollouts, 952.267254, 68342.69923, 1000]
    - [learner_rollouts, 831.401, 66859.45353, 1000]
    - [learner_rollouts, 1201.397074, 67269.00735, 1000]
    - [learner_rollouts, 1168.092069, 66361.53657, 1000]
    - [learner_rollouts, 923.91529, 68675.816, 1000]
    - [learner_rollouts, 1189.335792, 65046.40825, 1000]
    - [learner_rollouts, 694.6162835, 40546.29645, 620]
    - [learner_rollouts, 909.7058677, 68517.20432, 1000]
    - [learner_rollouts, 777.7715016, 63008.30349, 1000]
    - [learner_rollouts, 1294.478323, 68767.67586, 1000]
    - [learner_rollouts, 1306.803638, 67574.28266, 1000]
    - [learner_rollouts, 1300.367958, 66277.65511, 1000]
    - [learner_rollouts, 429.2266821, 29277.88078, 445]
    - [learner_rollouts, 453.4879525, 30148.5532, 451]
    - [learner_rollouts, 1355.44908, 67092.66068, 1000]
    - [learner_rollouts, 971.4315377, 68521.70054, 1000]
    - [learner_rollouts, 1313.513486, 65969.53979, 1000]
    - [learner_rollouts, 1468.458488, 72589.59041, 1000]
    - [learner_rollouts, 1049.158742, 68856.32413, 1000]
    - [learner_rollouts, 1419.897896, 69168.55569, 1000]
    - [learner_rollouts, 1144.132595, 67025.41298, 1000]
    - [learner_rollouts, 1150.621536, 58196.12603, 860]
    - [learner_rollouts, 1323.408978, 69091.25306, 1000]
    - [learner_rollouts, 904.4875856, 68508.11419, 1000]
    - [learner_rollouts, 843.5872287, 64435.56529, 1000]
    - [learner_rollouts, 1393.58822, 69369.7887, 1000]
    - [learner_rollouts, 1256.41583, 68266.92475, 1000]
    - [learner_rollouts, 789.0203367, 66935.1107, 1000]
    - [learner_rollouts, 737.3958112, 64016.41224, 1000]
    - [learner_rollouts, 1210.680984, 66251.81522, 1000]
    - [learner_rollouts, 1408.101947, 67960.15542, 1000]
    - [learner_rollouts, 731.2965745, 53730.18247, 857]
    - [learner_rollouts, 923.7939336, 67554.51948, 1000]
wasserstein:
  w1: 0.7107903071
  w2: 0.7413315374
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 20.43076957

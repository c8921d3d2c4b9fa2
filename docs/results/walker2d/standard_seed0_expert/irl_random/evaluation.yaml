# treward evaluate --reward /work/main/runs/results_walker2d_noterm/irl_random/reward.yaml --policy /work/main/runs/results_walker2d_noterm/irl_random/policy.bin --bag runs/walker2d_demo_noterm.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: -50.1*thigh_left_joint + 6.826*thigh_joint*leg_left_joint + 5.426*leg_left_joint*leg_joint_vel + 198.1*rooty*leg_joint*rootz_vel - 620.6*rooty*rootx_vel*rootz_vel - 102.5*rooty*rootx_vel*leg_joint_vel - 18.63*thigh_joint*leg_joint*thigh_joint_vel - 46.65*thigh_joint*foot_joint*foot_left_joint_vel - 57.32*thigh_joint*leg_left_joint*leg_joint_vel - 171.2*leg_joint*rootx_vel*foot_left_joint_vel - 14.32*leg_joint*thigh_left_joint_vel*foot_left_joint_vel - 95.79*foot_joint*leg_left_joint*rootz_vel - 90.77*foot_joint*leg_left_joint*leg_joint_vel - 2.527*leg_left_joint*rootx_vel*leg_joint_vel + 295.9*rootx_vel*thigh_joint_vel*leg_joint_vel - 25.82*leg_joint_vel*thigh_left_joint_vel^2
reward_parameters: 16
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
  policy_file: /work/main/runs/results_walker2d_noterm/irl_random/policy.bin
  pooled:
    episodes: 30
    return_mean: 959.2281474
    return_std: 3.543431942
    mean_x_velocity: -0.03830751469
    mean_length: 1000
  std_of_seed_means: 0.8109345816
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 958.1195606
        return_std: 1.590264642
        mean_x_velocity: -0.03941368642
        mean_length: 1000
        returns: [958.2388365, 960.258417, 959.7060235, 961.0715621, 957.1280651, 957.1065274, 957.1678209, 957.2037871, 955.8090363, 957.5055297]
        x_velocities: [-0.03929684894, -0.03726424767, -0.03781894675, -0.03645203769, -0.04040402569, -0.04042072226, -0.04037272744, -0.04032150457, -0.04175383745, -0.04003196569]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 960.0368004
        return_std: 4.733969588
        mean_x_velocity: -0.03750496012
        mean_length: 1000
        returns: [957.4082326, 953.2365393, 962.70225, 955.4494274, 955.5447825, 960.5745921, 964.3327235, 961.2384739, 970.1531854, 959.7277969]
        x_velocities: [-0.04011894762, -0.04428672056, -0.03482786219, -0.04211159172, -0.04203544859, -0.03696122514, -0.03320911441, -0.03629619707, -0.0274114115, -0.03779108238]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 959.5280813
        return_std: 3.279554146
        mean_x_velocity: -0.03800389755
        mean_length: 1000
        returns: [956.7592642, 955.5623652, 957.4135425, 959.6783253, 958.5432227, 963.9855359, 958.1992038, 956.9473688, 962.0137825, 966.1782018]
        x_velocities: [-0.04078046895, -0.04195402048, -0.04012102751, -0.03784101913, -0.03898991674, -0.03354008488, -0.03933439477, -0.04060613653, -0.03551207953, -0.03135982699]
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
return_ratio: 0.2697142996
correlation:
  pearson: 0.4714960383
  pearson_without_learner: 0.9968136263
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3789.444872, 14570.60273, 1000]
    - [expert_policy_rollouts, 3585.416532, 13869.24814, 1000]
    - [expert_policy_rollouts, 3602.703501, 13584.87522, 1000]
    - [expert_policy_rollouts, 3867.896572, 16620.32542, 1000]
    - [expert_policy_rollouts, 3872.42594, 15394.44805, 1000]
    - [expert_policy_rollouts, 3499.215675, 12873.53837, 1000]
    - [expert_policy_rollouts, 3807.48471, 15742.57097, 1000]
    - [expert_policy_rollouts, 3756.19826, 13957.7575, 1000]
    - [expert_policy_rollouts, 3720.659208, 15652.63127, 1000]
    - [expert_policy_rollouts, 3622.997194, 14167.63005, 1000]
    - [expert_policy_rollouts, 3862.621837, 14559.81409, 1000]
    - [expert_policy_rollouts, 3626.73335, 13492.21194, 1000]
    - [expert_policy_rollouts, 3762.251251, 13798.86729, 1000]
    - [expert_policy_rollouts, 3661.470997, 15545.75331, 1000]
    - [expert_policy_rollouts, 3836.775414, 14170.64675, 1000]
    - [expert_policy_rollouts, 3806.850314, 14582.52765, 1000]
    - [expert_policy_rollouts, 3586.072331, 14634.11993, 1000]
    - [expert_policy_rollouts, 3056.328835, 13390.59468, 797]
    - [expert_policy_rollouts, 3740.233036, 14535.09604, 1000]
    - [expert_policy_rollouts, 3850.957875, 15506.39385, 1000]
    - [expert_policy_rollouts, 3973.939342, 15138.81981, 1000]
    - [expert_policy_rollouts, 3760.04681, 15263.8947, 1000]
    - [expert_policy_rollouts, 3702.558539, 15414.99871, 1000]
    - [expert_policy_rollouts, 3826.845157, 14458.43847, 1000]
    - [expert_policy_rollouts, 3794.380049, 15048.9125, 1000]
    - [expert_policy_rollouts, 3714.327486, 15304.4157, 1000]
    - [expert_policy_rollouts, 3928.928679, 15329.37801, 1000]
    - [expert_policy_rollouts, 3570.713343, 14374.33423, 1000]
    - [expert_policy_rollouts, 3797.878482, 15945.3232, 1000]
    - [expert_policy_rollouts, 3725.397254, 15195.46685, 1000]
    - [expert_policy_rollouts, 3874.442595, 15715.24959, 1000]
    - [expert_policy_rollouts, 3839.135976, 15983.6274, 1000]
    - [expert_policy_rollouts, 3603.572633, 13503.34755, 1000]
    - [expert_policy_rollouts, 3559.367261, 13453.91316, 1000]
    - [expert_policy_rollouts, 3877.272544, 15616.22862, 1000]
    - [expert_policy_rollouts, 3820.876926, 16223.29223, 1000]
    - [expert_policy_rollouts, 3881.411849, 14961.21583, 1000]
    - [expert_policy_rollouts, 3787.499032, 13527.39751, 1000]
    - [expert_policy_rollouts, 3870.859177, 15085.26671, 1000]
    - [expert_policy_rollouts, 3858.883509, 14799.66415, 1000]
    - [expert_policy_rollouts, 3731.88489, 16930.91941, 1000]
    - [expert_policy_rollouts, 3573.83583, 13938.70894, 1000]
    - [expert_policy_rollouts, 3769.456665, 13681.57602, 1000]
    - [expert_policy_rollouts, 3499.757888, 14333.06753, 1000]
    - [expert_policy_rollouts, 3791.891388, 14728.21033, 1000]
    - [expert_policy_rollouts, 3616.37997, 13032.04832, 1000]
    - [expert_policy_rollouts, 3680.236519, 15289.73843, 1000]
    - [expert_policy_rollouts, 3781.688918, 14939.27019, 1000]
    - [expert_policy_rollouts, 3909.690533, 15818.78396, 1000]
    - [expert_policy_rollouts, 3897.251891, 15356.44353, 1000]
    - [non_expert_policy_rollouts, 345.5126983, 380.3233938, 191]
    - [non_expert_policy_rollouts, 334.9382139, 374.3559559, 192]
    - [non_expert_policy_rollouts, 354.8013995, 506.5590636, 186]
    - [non_expert_policy_rollouts, 413.2006534, 417.8737913, 246]
    - [non_expert_policy_rollouts, 447.0575496, 453.8176746, 231]
    - [non_expert_policy_rollouts, 368.1791071, 383.2345619, 193]
    - [non_expert_policy_rollouts, 291.8067445, 253.3618576, 172]
    - [non_expert_policy_rollouts, 321.1917844, 238.8092011, 180]
    - [non_expert_policy_rollouts, 383.7453108, 215.6992078, 213]
    - [non_expert_policy_rollouts, 301.9031611, 337.3677106, 175]
    - [non_expert_policy_rollouts, 322.4029797, 343.5671672, 189]
    - [non_expert_policy_rollouts, 336.3939795, 341.0035085, 198]
    - [non_expert_policy_rollouts, 351.2443354, 392.5795261, 188]
    - [non_expert_policy_rollouts, 447.0592041, 633.4455532, 200]
    - [non_expert_policy_rollouts, 404.7381421, 437.336497, 206]
    - [non_expert_policy_rollouts, 454.8417796, 660.1694587, 246]
    - [non_expert_policy_rollouts, 364.4562924, 351.8521681, 210]
    - [non_expert_policy_rollouts, 314.7236425, 352.9417254, 185]
    - [non_expert_policy_rollouts, 330.0150789, 303.8162545, 190]
    - [non_expert_policy_rollouts, 280.0930396, 64.06218724, 174]
    - [non_expert_policy_rollouts, 402.9905724, 321.3640253, 224]
    - [non_expert_policy_rollouts, 369.8487032, 461.2468259, 201]
    - [non_expert_policy_rollouts, 353.7398677, 368.944505, 202]
    - [non_expert_policy_rollouts, 328.6477941, 498.9245918, 177]
    - [non_expert_policy_rollouts, 350.9136882, 331.3951708, 204]
    - [non_expert_policy_rollouts, 288.6752103, 306.9682445, 169]
    - [non_expert_policy_rollouts, 335.8241401, 516.0519684, 172]
    - [non_expert_policy_rollouts, 360.4070846, 461.0988824, 196]
    - [non_expert_policy_rollouts, 371.6985301, 432.0192942, 194]
    - [non_expert_policy_rollouts, 93.26882785, 389.425711, 177]
    - [non_expert_policy_rollouts, 381.2488733, 483.7995777, 209]
    - [non_expert_policy_rollouts, 405.901833, 485.1543827, 212]
    - [non_expert_policy_rollouts, 338.6504545, 477.2616543, 183]
    - [non_expert_policy_rollouts, 302.4537179, 305.5929777, 179]
    - [non_expert_policy_rollouts, 255.2811485, 126.5997364, 159]
    - [non_expert_policy_rollouts, 299.0126064, 282.122623, 175]
    - [non_expert_policy_rollouts, 314.7803167, 215.8367166, 157]
    - [non_expert_policy_rollouts, 398.6765258, 526.9129014, 220]
    - [non_expert_policy_rollouts, 336.9272419, 425.0103529, 183]
    - [non_expert_policy_rollouts, 485.1083506, 762.2334014, 216]
    - [non_expert_policy_rollouts, 401.8530205, 469.2139396, 216]
    - [non_expert_policy_rollouts, 513.5366219, 257.0777169, 258]
    - [non_expert_policy_rollouts, 447.0419262, 603.8172517, 312]
    - [non_expert_policy_rollouts, 336.8261697, 395.8683201, 198]
    - [non_expert_policy_rollouts, 403.6900176, 401.509706, 209]
    - [non_expert_policy_rollouts, 327.4753844, 225.8605053, 175]
    - [non_expert_policy_rollouts, 330.5806921, 337.789598, 189]
    - [non_expert_policy_rollouts, 374.265342, 518.6410792, 205]
    - [non_expert_policy_rollouts, 304.7330905, 278.8786362, 180]
    - [non_expert_policy_rollouts, 405.1439795, 322.7934731, 221]
    - [learner_rollouts, 959.4811571, 18619.76784, 1000]
    - [learner_rollouts, 958.7639413, 18638.51992, 1000]
    - [learner_rollouts, 956.9698938, 18641.39751, 1000]
    - [learner_rollouts, 957.7740425, 18647.72503, 1000]
    - [learner_rollouts, 956.8046318, 18655.52484, 1000]
    - [learner_rollouts, 963.2825677, 18586.82271, 1000]
    - [learner_rollouts, 961.2317042, 18619.92702, 1000]
    - [learner_rollouts, 955.6333872, 18627.58744, 1000]
    - [learner_rollouts, 964.9952435, 18596.58603, 1000]
    - [learner_rollouts, 960.2721603, 18631.29927, 1000]
    - [learner_rollouts, 958.7554248, 18619.55016, 1000]
    - [learner_rollouts, 958.9535294, 18646.01453, 1000]
    - [learner_rollouts, 958.0168837, 18632.58092, 1000]
    - [learner_rollouts, 959.4643253, 18624.16432, 1000]
    - [learner_rollouts, 958.6484119, 18631.88761, 1000]
    - [learner_rollouts, 960.0614429, 18634.91975, 1000]
    - [learner_rollouts, 963.815566, 18599.94218, 1000]
    - [learner_rollouts, 957.4262366, 18632.64293, 1000]
    - [learner_rollouts, 959.7044506, 18627.33872, 1000]
    - [learner_rollouts, 961.0372751, 18618.47956, 1000]
    - [learner_rollouts, 960.4421936, 18618.25742, 1000]
    - [learner_rollouts, 960.3168852, 18615.60693, 1000]
    - [learner_rollouts, 956.800475, 18638.06537, 1000]
    - [learner_rollouts, 964.5472432, 18580.20108, 1000]
    - [learner_rollouts, 958.7569544, 18631.94514, 1000]
    - [learner_rollouts, 957.6818619, 18651.82544, 1000]
    - [learner_rollouts, 957.6307456, 18601.45029, 1000]
    - [learner_rollouts, 958.8701506, 18631.71153, 1000]
    - [learner_rollouts, 966.9735061, 18558.92229, 1000]
    - [learner_rollouts, 953.7826363, 18651.9082, 1000]
    - [learner_rollouts, 959.516465, 18629.21981, 1000]
    - [learner_rollouts, 956.4375324, 18651.61731, 1000]
    - [learner_rollouts, 959.8242197, 18615.00901, 1000]
    - [learner_rollouts, 956.3738962, 18623.91349, 1000]
    - [learner_rollouts, 957.1359255, 18647.87268, 1000]
    - [learner_rollouts, 966.644971, 18566.74363, 1000]
    - [learner_rollouts, 959.3546072, 18622.98352, 1000]
    - [learner_rollouts, 952.4665311, 18620.82847, 1000]
    - [learner_rollouts, 954.7602019, 18629.71627, 1000]
    - [learner_rollouts, 961.9662747, 18598.47036, 1000]
    - [learner_rollouts, 965.7718872, 18603.38223, 1000]
    - [learner_rollouts, 962.7227669, 18599.60088, 1000]
    - [learner_rollouts, 958.1455874, 18635.40124, 1000]
    - [learner_rollouts, 957.2289256, 18581.56446, 1000]
    - [learner_rollouts, 954.5100892, 18608.29837, 1000]
    - [learner_rollouts, 962.9102466, 18614.88808, 1000]
    - [learner_rollouts, 959.2540772, 18621.29425, 1000]
    - [learner_rollouts, 964.9862856, 18582.40271, 1000]
    - [learner_rollouts, 956.3254929, 18604.58966, 1000]
    - [learner_rollouts, 960.6507878, 18613.14119, 1000]
wasserstein:
  w1: 0.8524439336
  w2: 0.8776371041
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 20.28907931

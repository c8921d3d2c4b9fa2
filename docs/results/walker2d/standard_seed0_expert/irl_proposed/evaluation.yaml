# treward evaluate --reward /work/main/runs/results_walker2d_noterm/irl_proposed/reward.yaml --policy /work/main/runs/results_walker2d_noterm/irl_proposed/policy.bin --bag runs/walker2d_demo_noterm.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: -83.61*thigh_joint - 28.79*foot_left_joint + 203.8*rootx_vel + 93.47*thigh_joint*foot_left_joint - 745.1*thigh_joint*rootx_vel - 370.4*foot_left_joint*rootx_vel + 1712*thigh_joint*foot_left_joint*rootx_vel + 119.6*rootz + 11.45*foot_joint + 1.893*foot_joint_vel + 53.43*rootz*foot_joint + 6.288*rootz*foot_joint_vel + 1.847*foot_joint*foot_joint_vel + 9.493*rootz*foot_joint*foot_joint_vel + 30.8*foot_joint^2 - 76.14*rootz*foot_left_joint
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
  policy_file: /work/main/runs/results_walker2d_noterm/irl_proposed/policy.bin
  pooled:
    episodes: 30
    return_mean: 1570.077431
    return_std: 1012.386889
    mean_x_velocity: 1.446043929
    mean_length: 631.9333333
  std_of_seed_means: 262.0954027
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1488.654167
        return_std: 954.088164
        mean_x_velocity: 1.405301151
        mean_length: 618.8
        returns: [1113.587746, 2557.712118, 2618.475665, 590.6505053, 424.1060415, 2577.19703, 1989.081918, 407.727842, 2286.641753, 321.3610534]
        x_velocities: [1.362400225, 1.560933067, 1.621635873, 1.737829735, 1.427015769, 1.580413556, 0.9923925446, 1.3199391, 1.290003946, 1.160447694]
        lengths: [472, 1000, 1000, 216, 175, 1000, 1000, 176, 1000, 149]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1923.94827
        return_std: 976.6588144
        mean_x_velocity: 1.563899716
        mean_length: 747.2
        returns: [2361.329528, 2527.933874, 2902.098998, 2291.050577, 2733.831219, 518.9717735, 454.510306, 2596.850868, 2464.25376, 388.6517952]
        x_velocities: [1.364399289, 1.689667585, 1.905323774, 1.293962133, 1.737201942, 1.624606529, 1.500886888, 1.60012562, 1.490054082, 1.432769313]
        lengths: [1000, 941, 1000, 1000, 1000, 198, 182, 1000, 991, 160]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1297.629855
        return_std: 1002.273901
        mean_x_velocity: 1.368930921
        mean_length: 529.8
        returns: [518.9504121, 1147.86929, 323.7072095, 2853.720734, 371.6779816, 636.6863514, 2708.648288, 205.0197639, 2468.388994, 1741.629521]
        x_velocities: [1.486665154, 0.5820314356, 1.190803471, 1.856904748, 1.283913939, 1.689964704, 1.712088028, 0.9559441128, 1.471521043, 1.459472574]
        lengths: [209, 727, 148, 1000, 163, 237, 1000, 105, 1000, 709]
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
return_ratio: 0.4414719644
correlation:
  pearson: 0.984125613
  pearson_without_learner: 0.9992377424
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3789.444872, 187063.7016, 1000]
    - [expert_policy_rollouts, 3585.416532, 179943.8112, 1000]
    - [expert_policy_rollouts, 3602.703501, 180662.2684, 1000]
    - [expert_policy_rollouts, 3867.896572, 192003.743, 1000]
    - [expert_policy_rollouts, 3872.42594, 190433.5189, 1000]
    - [expert_policy_rollouts, 3499.215675, 171258.3329, 1000]
    - [expert_policy_rollouts, 3807.48471, 186012.7797, 1000]
    - [expert_policy_rollouts, 3756.19826, 176117.6156, 1000]
    - [expert_policy_rollouts, 3720.659208, 182312.5581, 1000]
    - [expert_policy_rollouts, 3622.997194, 184223.8384, 1000]
    - [expert_policy_rollouts, 3862.621837, 187128.1236, 1000]
    - [expert_policy_rollouts, 3626.73335, 179985.9739, 1000]
    - [expert_policy_rollouts, 3762.251251, 184204.5864, 1000]
    - [expert_policy_rollouts, 3661.470997, 178904.5142, 1000]
    - [expert_policy_rollouts, 3836.775414, 192225.3914, 1000]
    - [expert_policy_rollouts, 3806.850314, 188093.0619, 1000]
    - [expert_policy_rollouts, 3586.072331, 173384.9704, 1000]
    - [expert_policy_rollouts, 3056.328835, 137596.9028, 797]
    - [expert_policy_rollouts, 3740.233036, 177114.2397, 1000]
    - [expert_policy_rollouts, 3850.957875, 183753.5059, 1000]
    - [expert_policy_rollouts, 3973.939342, 183079.3803, 1000]
    - [expert_policy_rollouts, 3760.04681, 187660.0039, 1000]
    - [expert_policy_rollouts, 3702.558539, 183875.4988, 1000]
    - [expert_policy_rollouts, 3826.845157, 190240.136, 1000]
    - [expert_policy_rollouts, 3794.380049, 185860.6328, 1000]
    - [expert_policy_rollouts, 3714.327486, 186804.4001, 1000]
    - [expert_policy_rollouts, 3928.928679, 189144.0349, 1000]
    - [expert_policy_rollouts, 3570.713343, 177648.0302, 1000]
    - [expert_policy_rollouts, 3797.878482, 187804.701, 1000]
    - [expert_policy_rollouts, 3725.397254, 182437.6654, 1000]
    - [expert_policy_rollouts, 3874.442595, 191859.2751, 1000]
    - [expert_policy_rollouts, 3839.135976, 187955.0509, 1000]
    - [expert_policy_rollouts, 3603.572633, 178287.0637, 1000]
    - [expert_policy_rollouts, 3559.367261, 175878.0885, 1000]
    - [expert_policy_rollouts, 3877.272544, 193372.7807, 1000]
    - [expert_policy_rollouts, 3820.876926, 189272.1359, 1000]
    - [expert_policy_rollouts, 3881.411849, 183207.2599, 1000]
    - [expert_policy_rollouts, 3787.499032, 186179.9799, 1000]
    - [expert_policy_rollouts, 3870.859177, 177542.632, 1000]
    - [expert_policy_rollouts, 3858.883509, 192692.3538, 1000]
    - [expert_policy_rollouts, 3731.88489, 185542.8178, 1000]
    - [expert_policy_rollouts, 3573.83583, 178700.2093, 1000]
    - [expert_policy_rollouts, 3769.456665, 185491.87, 1000]
    - [expert_policy_rollouts, 3499.757888, 170961.7197, 1000]
    - [expert_policy_rollouts, 3791.891388, 188973.5573, 1000]
    - [expert_policy_rollouts, 3616.37997, 176121.7446, 1000]
    - [expert_policy_rollouts, 3680.236519, 185684.757, 1000]
    - [expert_policy_rollouts, 3781.688918, 191819.2548, 1000]
    - [expert_policy_rollouts, 3909.690533, 186750.2969, 1000]
    - [expert_policy_rollouts, 3897.251891, 187345.6655, 1000]
    - [non_expert_policy_rollouts, 345.5126983, 13886.55817, 191]
    - [non_expert_policy_rollouts, 334.9382139, 14383.37187, 192]
    - [non_expert_policy_rollouts, 354.8013995, 14165.00897, 186]
    - [non_expert_policy_rollouts, 413.2006534, 17598.46685, 246]
    - [non_expert_policy_rollouts, 447.0575496, 18352.54717, 231]
    - [non_expert_policy_rollouts, 368.1791071, 13793.5392, 193]
    - [non_expert_policy_rollouts, 291.8067445, 11560.42444, 172]
    - [non_expert_policy_rollouts, 321.1917844, 13095.4385, 180]
    - [non_expert_policy_rollouts, 383.7453108, 15557.11856, 213]
    - [non_expert_policy_rollouts, 301.9031611, 13171.38201, 175]
    - [non_expert_policy_rollouts, 322.4029797, 14282.92293, 189]
    - [non_expert_policy_rollouts, 336.3939795, 14522.25301, 198]
    - [non_expert_policy_rollouts, 351.2443354, 14366.73473, 188]
    - [non_expert_policy_rollouts, 447.0592041, 18376.68936, 200]
    - [non_expert_policy_rollouts, 404.7381421, 16457.75257, 206]
    - [non_expert_policy_rollouts, 454.8417796, 18378.81055, 246]
    - [non_expert_policy_rollouts, 364.4562924, 15105.47531, 210]
    - [non_expert_policy_rollouts, 314.7236425, 13758.70976, 185]
    - [non_expert_policy_rollouts, 330.0150789, 14307.61623, 190]
    - [non_expert_policy_rollouts, 280.0930396, 10959.18713, 174]
    - [non_expert_policy_rollouts, 402.9905724, 16311.72653, 224]
    - [non_expert_policy_rollouts, 369.8487032, 16208.10304, 201]
    - [non_expert_policy_rollouts, 353.7398677, 14997.30563, 202]
    - [non_expert_policy_rollouts, 328.6477941, 13788.95134, 177]
    - [non_expert_policy_rollouts, 350.9136882, 14653.74143, 204]
    - [non_expert_policy_rollouts, 288.6752103, 13098.54873, 169]
    - [non_expert_policy_rollouts, 335.8241401, 13118.43493, 172]
    - [non_expert_policy_rollouts, 360.4070846, 15672.2714, 196]
    - [non_expert_policy_rollouts, 371.6985301, 15360.81667, 194]
    - [non_expert_policy_rollouts, 93.26882785, 9728.7961, 177]
    - [non_expert_policy_rollouts, 381.2488733, 15984.77068, 209]
    - [non_expert_policy_rollouts, 405.901833, 17179.6223, 212]
    - [non_expert_policy_rollouts, 338.6504545, 13985.95908, 183]
    - [non_expert_policy_rollouts, 302.4537179, 13614.74154, 179]
    - [non_expert_policy_rollouts, 255.2811485, 9975.863086, 159]
    - [non_expert_policy_rollouts, 299.0126064, 13093.12275, 175]
    - [non_expert_policy_rollouts, 314.7803167, 11882.96483, 157]
    - [non_expert_policy_rollouts, 398.6765258, 17643.53019, 220]
    - [non_expert_policy_rollouts, 336.9272419, 13952.54129, 183]
    - [non_expert_policy_rollouts, 485.1083506, 18026.59505, 216]
    - [non_expert_policy_rollouts, 401.8530205, 17376.07234, 216]
    - [non_expert_policy_rollouts, 513.5366219, 21146.96528, 258]
    - [non_expert_policy_rollouts, 447.0419262, 20803.27748, 312]
    - [non_expert_policy_rollouts, 336.8261697, 14223.61025, 198]
    - [non_expert_policy_rollouts, 403.6900176, 16224.62583, 209]
    - [non_expert_policy_rollouts, 327.4753844, 13020.2108, 175]
    - [non_expert_policy_rollouts, 330.5806921, 14366.61134, 189]
    - [non_expert_policy_rollouts, 374.265342, 14301.24429, 205]
    - [non_expert_policy_rollouts, 304.7330905, 13784.50224, 180]
    - [non_expert_policy_rollouts, 405.1439795, 16628.22842, 221]
    - [learner_rollouts, 584.0956628, 37432.88269, 214]
    - [learner_rollouts, 537.2001086, 32478.77272, 208]
    - [learner_rollouts, 466.1163239, 28176.56012, 186]
    - [learner_rollouts, 424.4844397, 26012.2148, 176]
    - [learner_rollouts, 539.5327193, 34203.7956, 204]
    - [learner_rollouts, 2594.928883, 166045.3257, 1000]
    - [learner_rollouts, 508.2236858, 30341.78569, 194]
    - [learner_rollouts, 390.7146911, 24126.07817, 167]
    - [learner_rollouts, 462.9633096, 27596.84658, 184]
    - [learner_rollouts, 2616.78556, 169734.5509, 1000]
    - [learner_rollouts, 1110.047017, 69795.63989, 418]
    - [learner_rollouts, 2590.931294, 168115.401, 1000]
    - [learner_rollouts, 2433.176023, 162596.9156, 1000]
    - [learner_rollouts, 2566.021015, 163418.6924, 1000]
    - [learner_rollouts, 2223.098031, 151250.0436, 1000]
    - [learner_rollouts, 2019.935959, 128088.4351, 784]
    - [learner_rollouts, 2560.224782, 167714.8555, 1000]
    - [learner_rollouts, 2529.668587, 161454.3078, 960]
    - [learner_rollouts, 328.6868118, 21189.27071, 149]
    - [learner_rollouts, 2605.328008, 166935.7132, 1000]
    - [learner_rollouts, 538.0099989, 33832.97591, 203]
    - [learner_rollouts, 349.0738527, 21917.61483, 156]
    - [learner_rollouts, 400.0983554, 24592.0582, 172]
    - [learner_rollouts, 680.1276552, 41701.98107, 253]
    - [learner_rollouts, 2730.695087, 173991.6755, 1000]
    - [learner_rollouts, 347.5262901, 21959.30637, 153]
    - [learner_rollouts, 586.610213, 36689.14468, 225]
    - [learner_rollouts, 171.8459533, 11771.41313, 91]
    - [learner_rollouts, 375.1511838, 23825.18138, 174]
    - [learner_rollouts, 182.5611926, 12367.09045, 96]
    - [learner_rollouts, 478.324992, 35543.12934, 274]
    - [learner_rollouts, 366.0548593, 23377.08873, 162]
    - [learner_rollouts, 2436.242452, 162635.2789, 1000]
    - [learner_rollouts, 2199.190086, 133480.8134, 706]
    - [learner_rollouts, 2674.354, 170616.0401, 1000]
    - [learner_rollouts, 2809.03644, 176985.3988, 1000]
    - [learner_rollouts, 584.6837695, 35460.93699, 222]
    - [learner_rollouts, 510.4009482, 31584.30983, 205]
    - [learner_rollouts, 2326.216494, 154767.4851, 1000]
    - [learner_rollouts, 412.8162498, 25599.60585, 178]
    - [learner_rollouts, 392.8292165, 24342.29676, 167]
    - [learner_rollouts, 414.8097119, 25590.13362, 179]
    - [learner_rollouts, 3150.068933, 190520.1233, 996]
    - [learner_rollouts, 1663.035979, 126898.8229, 1000]
    - [learner_rollouts, 411.0506988, 25649.52402, 172]
    - [learner_rollouts, 1556.087316, 100755.8619, 602]
    - [learner_rollouts, 417.7894858, 25821.26443, 182]
    - [learner_rollouts, 2314.431451, 155030.4671, 1000]
    - [learner_rollouts, 2595.89546, 169266.6177, 1000]
    - [learner_rollouts, 1334.678729, 87328.44825, 578]
wasserstein:
  w1: 0.5247102714
  w2: 0.5894881715
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 18958
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 16.59248963

# treward evaluate --reward /work/main/runs/results_walker2d_noterm_linear/irl_linear/reward.yaml --policy /work/main/runs/results_walker2d_noterm_linear/irl_linear/policy.bin --bag runs/walker2d_demo_noterm.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 98.82*rootz + 7.719*rooty - 82.39*thigh_joint - 15.13*leg_joint + 14.87*foot_joint - 92.75*thigh_left_joint - 12.51*leg_left_joint - 27.97*foot_left_joint + 213.3*rootx_vel + 5.184*rootz_vel + 1.407*rooty_vel + 0.485*thigh_joint_vel + 0.2094*leg_joint_vel + 1.642*foot_joint_vel + 0.7392*thigh_left_joint_vel + 0.9917*leg_left_joint_vel + 4.561*foot_left_joint_vel
reward_parameters: 17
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
  policy_file: /work/main/runs/results_walker2d_noterm_linear/irl_linear/policy.bin
  pooled:
    episodes: 30
    return_mean: 457.0162601
    return_std: 426.4923709
    mean_x_velocity: -0.2206503432
    mean_length: 458.6666667
  std_of_seed_means: 123.937162
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 623.4599761
        return_std: 513.0600548
        mean_x_velocity: -0.2068319312
        mean_length: 626.1
        returns: [17.93762202, 1006.084617, 24.08205094, 89.28521468, 1034.059729, 1512.229798, 1000.036079, 582.310316, 75.68850211, 892.8858323]
        x_velocities: [-0.8503030863, 0.2221299965, -0.7805071888, -0.3208708775, 0.2135710406, 0.5150868412, 0.002546300025, -0.1014628701, -0.8635538943, -0.1049555737]
        lengths: [122, 825, 111, 132, 854, 1000, 1000, 650, 567, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 421.3653728
        return_std: 328.8163632
        mean_x_velocity: -0.09492938138
        mean_length: 388.2
        returns: [350.5163528, 287.858582, 886.4054025, 341.8384738, 759.0525457, 44.37852695, 17.31188471, 872.2569438, 14.5639708, 639.4710447]
        x_velocities: [0.1830385928, -0.3617869239, 0.5915190897, 0.6151495444, 0.2529959158, -0.7639926302, -0.8454088395, 0.2155995797, -0.8573751666, 0.02096702409]
        lengths: [297, 453, 558, 212, 607, 190, 114, 719, 104, 628]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 326.2234316
        return_std: 358.1272768
        mean_x_velocity: -0.3601897171
        mean_length: 361.7
        returns: [21.6412388, 232.0223609, 36.15514661, 11.96348712, 77.67852511, 935.0302531, 511.5100798, 444.9079265, 16.20898934, 975.1163082]
        x_velocities: [-0.8155056396, -0.4525032471, -0.7916061134, -0.8941818329, -0.3905789769, 0.3796206409, 0.2089731616, 0.03747112852, -0.8611041828, -0.022482109]
        lengths: [119, 426, 176, 116, 128, 679, 424, 430, 119, 1000]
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
return_ratio: 0.1285031312
correlation:
  pearson: 0.9651082109
  pearson_without_learner: 0.9996483878
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3789.444872, 129558.4245, 1000]
    - [expert_policy_rollouts, 3585.416532, 125825.6197, 1000]
    - [expert_policy_rollouts, 3602.703501, 125655.776, 1000]
    - [expert_policy_rollouts, 3867.896572, 134499.4697, 1000]
    - [expert_policy_rollouts, 3872.42594, 131713.572, 1000]
    - [expert_policy_rollouts, 3499.215675, 120177.2716, 1000]
    - [expert_policy_rollouts, 3807.48471, 131605.3814, 1000]
    - [expert_policy_rollouts, 3756.19826, 127843.6924, 1000]
    - [expert_policy_rollouts, 3720.659208, 131267.1826, 1000]
    - [expert_policy_rollouts, 3622.997194, 127678.9307, 1000]
    - [expert_policy_rollouts, 3862.621837, 130615.8492, 1000]
    - [expert_policy_rollouts, 3626.73335, 125403.2962, 1000]
    - [expert_policy_rollouts, 3762.251251, 127879.4217, 1000]
    - [expert_policy_rollouts, 3661.470997, 128605.8296, 1000]
    - [expert_policy_rollouts, 3836.775414, 130373.4441, 1000]
    - [expert_policy_rollouts, 3806.850314, 129796.2052, 1000]
    - [expert_policy_rollouts, 3586.072331, 126275.598, 1000]
    - [expert_policy_rollouts, 3056.328835, 103576.5258, 797]
    - [expert_policy_rollouts, 3740.233036, 128167.6773, 1000]
    - [expert_policy_rollouts, 3850.957875, 130557.1196, 1000]
    - [expert_policy_rollouts, 3973.939342, 133621.8378, 1000]
    - [expert_policy_rollouts, 3760.04681, 131195.395, 1000]
    - [expert_policy_rollouts, 3702.558539, 129387.442, 1000]
    - [expert_policy_rollouts, 3826.845157, 130284.594, 1000]
    - [expert_policy_rollouts, 3794.380049, 129990.1178, 1000]
    - [expert_policy_rollouts, 3714.327486, 130483.7464, 1000]
    - [expert_policy_rollouts, 3928.928679, 133102.9516, 1000]
    - [expert_policy_rollouts, 3570.713343, 126039.9107, 1000]
    - [expert_policy_rollouts, 3797.878482, 133544.4952, 1000]
    - [expert_policy_rollouts, 3725.397254, 130057.8265, 1000]
    - [expert_policy_rollouts, 3874.442595, 133243.8272, 1000]
    - [expert_policy_rollouts, 3839.135976, 131625.6013, 1000]
    - [expert_policy_rollouts, 3603.572633, 124793.7411, 1000]
    - [expert_policy_rollouts, 3559.367261, 123950.5052, 1000]
    - [expert_policy_rollouts, 3877.272544, 133131.4472, 1000]
    - [expert_policy_rollouts, 3820.876926, 133811.4947, 1000]
    - [expert_policy_rollouts, 3881.411849, 131688.4006, 1000]
    - [expert_policy_rollouts, 3787.499032, 128466.9567, 1000]
    - [expert_policy_rollouts, 3870.859177, 130293.1628, 1000]
    - [expert_policy_rollouts, 3858.883509, 131551.9056, 1000]
    - [expert_policy_rollouts, 3731.88489, 132790.6595, 1000]
    - [expert_policy_rollouts, 3573.83583, 126169.3589, 1000]
    - [expert_policy_rollouts, 3769.456665, 128217.857, 1000]
    - [expert_policy_rollouts, 3499.757888, 123172.5913, 1000]
    - [expert_policy_rollouts, 3791.891388, 130942.8441, 1000]
    - [expert_policy_rollouts, 3616.37997, 123549.7803, 1000]
    - [expert_policy_rollouts, 3680.236519, 130074.1349, 1000]
    - [expert_policy_rollouts, 3781.688918, 131255.1845, 1000]
    - [expert_policy_rollouts, 3909.690533, 132319.2975, 1000]
    - [expert_policy_rollouts, 3897.251891, 131469.4914, 1000]
    - [non_expert_policy_rollouts, 345.5126983, 12168.2558, 191]
    - [non_expert_policy_rollouts, 334.9382139, 12500.8483, 192]
    - [non_expert_policy_rollouts, 354.8013995, 12311.8754, 186]
    - [non_expert_policy_rollouts, 413.2006534, 15402.95037, 246]
    - [non_expert_policy_rollouts, 447.0575496, 15411.00406, 231]
    - [non_expert_policy_rollouts, 368.1791071, 12605.2375, 193]
    - [non_expert_policy_rollouts, 291.8067445, 10520.3325, 172]
    - [non_expert_policy_rollouts, 321.1917844, 11771.42237, 180]
    - [non_expert_policy_rollouts, 383.7453108, 13787.29756, 213]
    - [non_expert_policy_rollouts, 301.9031611, 11371.11339, 175]
    - [non_expert_policy_rollouts, 322.4029797, 12217.78517, 189]
    - [non_expert_policy_rollouts, 336.3939795, 12549.06046, 198]
    - [non_expert_policy_rollouts, 351.2443354, 12591.09335, 188]
    - [non_expert_policy_rollouts, 447.0592041, 15514.72316, 200]
    - [non_expert_policy_rollouts, 404.7381421, 13736.21119, 206]
    - [non_expert_policy_rollouts, 454.8417796, 16367.67722, 246]
    - [non_expert_policy_rollouts, 364.4562924, 13424.4268, 210]
    - [non_expert_policy_rollouts, 314.7236425, 11921.15164, 185]
    - [non_expert_policy_rollouts, 330.0150789, 12274.60018, 190]
    - [non_expert_policy_rollouts, 280.0930396, 9799.980104, 174]
    - [non_expert_policy_rollouts, 402.9905724, 14134.44759, 224]
    - [non_expert_policy_rollouts, 369.8487032, 13614.6599, 201]
    - [non_expert_policy_rollouts, 353.7398677, 13067.63103, 202]
    - [non_expert_policy_rollouts, 328.6477941, 11898.85958, 177]
    - [non_expert_policy_rollouts, 350.9136882, 12864.86606, 204]
    - [non_expert_policy_rollouts, 288.6752103, 11029.56597, 169]
    - [non_expert_policy_rollouts, 335.8241401, 11543.81405, 172]
    - [non_expert_policy_rollouts, 360.4070846, 13264.50325, 196]
    - [non_expert_policy_rollouts, 371.6985301, 12927.03275, 194]
    - [non_expert_policy_rollouts, 93.26882785, 8169.328547, 177]
    - [non_expert_policy_rollouts, 381.2488733, 13737.9124, 209]
    - [non_expert_policy_rollouts, 405.901833, 14455.35293, 212]
    - [non_expert_policy_rollouts, 338.6504545, 12043.99148, 183]
    - [non_expert_policy_rollouts, 302.4537179, 11518.28951, 179]
    - [non_expert_policy_rollouts, 255.2811485, 9053.662659, 159]
    - [non_expert_policy_rollouts, 299.0126064, 11087.17907, 175]
    - [non_expert_policy_rollouts, 314.7803167, 10394.14313, 157]
    - [non_expert_policy_rollouts, 398.6765258, 14883.7018, 220]
    - [non_expert_policy_rollouts, 336.9272419, 12042.89873, 183]
    - [non_expert_policy_rollouts, 485.1083506, 16570.46714, 216]
    - [non_expert_policy_rollouts, 401.8530205, 14601.83712, 216]
    - [non_expert_policy_rollouts, 513.5366219, 18123.09046, 258]
    - [non_expert_policy_rollouts, 447.0419262, 17918.60965, 312]
    - [non_expert_policy_rollouts, 336.8261697, 12489.34029, 198]
    - [non_expert_policy_rollouts, 403.6900176, 14068.33753, 209]
    - [non_expert_policy_rollouts, 327.4753844, 11250.81706, 175]
    - [non_expert_policy_rollouts, 330.5806921, 12297.96515, 189]
    - [non_expert_policy_rollouts, 374.265342, 13022.16198, 205]
    - [non_expert_policy_rollouts, 304.7330905, 11667.57247, 180]
    - [non_expert_policy_rollouts, 405.1439795, 14595.20051, 221]
    - [learner_rollouts, 1580.666947, 102250.8886, 1000]
    - [learner_rollouts, 65.18399506, 9652.968015, 137]
    - [learner_rollouts, 902.3982965, 66788.55068, 1000]
    - [learner_rollouts, 307.4357746, 28923.90923, 379]
    - [learner_rollouts, 671.6930886, 58355.75046, 643]
    - [learner_rollouts, 308.1452213, 34951.77832, 485]
    - [learner_rollouts, 105.1001399, 12277.92666, 186]
    - [learner_rollouts, 498.2628278, 28559.65962, 288]
    - [learner_rollouts, 59.93124323, 8823.921472, 153]
    - [learner_rollouts, 97.17121765, 9994.877273, 175]
    - [learner_rollouts, 1424.568713, 93992.00794, 1000]
    - [learner_rollouts, 120.5348333, 8192.104478, 102]
    - [learner_rollouts, 22.05772463, 6905.839673, 130]
    - [learner_rollouts, 1133.351069, 101963.5059, 1000]
    - [learner_rollouts, 305.4037872, 22438.98504, 322]
    - [learner_rollouts, 1462.390992, 105671.6327, 1000]
    - [learner_rollouts, 50.77243842, 9330.534932, 189]
    - [learner_rollouts, 984.8051708, 84265.29524, 1000]
    - [learner_rollouts, 19.3342669, 5880.544952, 108]
    - [learner_rollouts, 759.1797081, 55086.13013, 575]
    - [learner_rollouts, 10.06211861, 5984.465195, 112]
    - [learner_rollouts, 20.83885406, 6423.574919, 117]
    - [learner_rollouts, 260.7743316, 22313.65627, 301]
    - [learner_rollouts, 735.8265996, 49123.52606, 712]
    - [learner_rollouts, 18.9099835, 5935.632893, 107]
    - [learner_rollouts, 415.7445423, 30313.30524, 374]
    - [learner_rollouts, 73.79442858, 9394.893856, 129]
    - [learner_rollouts, 930.6398237, 83515.79553, 1000]
    - [learner_rollouts, 14.75566701, 6127.030886, 114]
    - [learner_rollouts, 451.8926121, 35576.34871, 434]
    - [learner_rollouts, 1403.925645, 79710.43871, 927]
    - [learner_rollouts, 204.5701025, 22740.71678, 293]
    - [learner_rollouts, 85.47621692, 9368.107526, 165]
    - [learner_rollouts, 275.9806532, 29343.00726, 382]
    - [learner_rollouts, 1060.736355, 89927.40385, 1000]
    - [learner_rollouts, 916.0205519, 82924.28179, 1000]
    - [learner_rollouts, 1309.204269, 83056.37008, 1000]
    - [learner_rollouts, 927.1701697, 67837.99182, 1000]
    - [learner_rollouts, 313.9936189, 19359.99604, 209]
    - [learner_rollouts, 21.00170795, 6004.796877, 108]
    - [learner_rollouts, 81.91922352, 8485.14715, 149]
    - [learner_rollouts, 15.60864022, 6250.671097, 116]
    - [learner_rollouts, 74.55461568, 9655.162195, 135]
    - [learner_rollouts, 113.1235044, 18542.85893, 257]
    - [learner_rollouts, 1264.36584, 102744.5795, 1000]
    - [learner_rollouts, 221.0804318, 25032.37112, 371]
    - [learner_rollouts, 44.26736443, 11270.608, 170]
    - [learner_rollouts, 45.94891469, 10907.1389, 183]
    - [learner_rollouts, 111.7308627, 20949.66111, 255]
    - [learner_rollouts, 865.3225011, 72746.09511, 744]
wasserstein:
  w1: 0.7084799046
  w2: 0.7408458309
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 13760
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 15.97431158

# treward evaluate --reward /work/main/runs/results_walker2d_775k/irl_proposed/reward.yaml --policy /work/main/runs/results_walker2d_775k/irl_proposed/policy.bin --bag runs/walker2d_demo_noterm.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: -87.48*thigh_joint - 27.31*foot_left_joint + 244.3*rootx_vel + 76.34*thigh_joint*foot_left_joint - 839*thigh_joint*rootx_vel - 426.1*foot_left_joint*rootx_vel + 1838*thigh_joint*foot_left_joint*rootx_vel + 133.8*rootz + 8.042*foot_joint + 2.463*foot_joint_vel + 42.85*rootz*foot_joint + 7.909*rootz*foot_joint_vel + 2.392*foot_joint*foot_joint_vel + 11.81*rootz*foot_joint*foot_joint_vel + 27.37*foot_joint^2 - 71.14*rootz*foot_left_joint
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
  policy_file: /work/main/runs/results_walker2d_775k/irl_proposed/policy.bin
  pooled:
    episodes: 30
    return_mean: 3058.302114
    return_std: 279.7904528
    mean_x_velocity: 2.137508253
    mean_length: 975.9666667
  std_of_seed_means: 52.70765609
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3121.83484
        return_std: 48.71718249
        mean_x_velocity: 2.124408054
        mean_length: 1000
        returns: [3093.662087, 3082.430869, 3069.007381, 3105.542496, 3099.598317, 3065.692639, 3155.568523, 3209.982472, 3195.210064, 3141.653552]
        x_velocities: [2.096226981, 2.084952134, 2.071494545, 2.108165121, 2.102138034, 2.06820205, 2.15809761, 2.212703215, 2.19784189, 2.144258961]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2992.774233
        return_std: 395.9603833
        mean_x_velocity: 2.128067631
        mean_length: 957.7
        returns: [3134.89432, 3088.687998, 1809.649191, 3108.677994, 3158.703136, 3051.353026, 3159.998237, 3139.765752, 3173.440474, 3102.572207]
        x_velocities: [2.13749094, 2.091265649, 2.139267107, 2.111257064, 2.161307471, 2.053831931, 2.162600079, 2.142427412, 2.176127193, 2.105101465]
        lengths: [1000, 1000, 577, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3060.297267
        return_std: 259.5299836
        mean_x_velocity: 2.160049074
        mean_length: 970.2
        returns: [3176.073839, 3179.011068, 3135.504945, 2287.446655, 3170.01752, 3091.380381, 3105.743096, 3116.276865, 3186.559307, 3154.958999]
        x_velocities: [2.178946545, 2.18159489, 2.138114709, 2.261420443, 2.172631628, 2.093935893, 2.108271248, 2.118856117, 2.189187415, 2.157531851]
        lengths: [1000, 1000, 1000, 702, 1000, 1000, 1000, 1000, 1000, 1000]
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
return_ratio: 0.8599286987
correlation:
  pearson: 0.983181435
  pearson_without_learner: 0.9993018224
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3789.444872, 205845.1262, 1000]
    - [expert_policy_rollouts, 3585.416532, 197725.8361, 1000]
    - [expert_policy_rollouts, 3602.703501, 198830.3556, 1000]
    - [expert_policy_rollouts, 3867.896572, 211279.5687, 1000]
    - [expert_policy_rollouts, 3872.42594, 209622.4908, 1000]
    - [expert_policy_rollouts, 3499.215675, 188500.5574, 1000]
    - [expert_policy_rollouts, 3807.48471, 204808.9107, 1000]
    - [expert_policy_rollouts, 3756.19826, 194181.6308, 1000]
    - [expert_policy_rollouts, 3720.659208, 200683.3546, 1000]
    - [expert_policy_rollouts, 3622.997194, 202513.8703, 1000]
    - [expert_policy_rollouts, 3862.621837, 206078.1542, 1000]
    - [expert_policy_rollouts, 3626.73335, 197719.269, 1000]
    - [expert_policy_rollouts, 3762.251251, 202644.996, 1000]
    - [expert_policy_rollouts, 3661.470997, 196714.1379, 1000]
    - [expert_policy_rollouts, 3836.775414, 211466.9475, 1000]
    - [expert_policy_rollouts, 3806.850314, 206951.0608, 1000]
    - [expert_policy_rollouts, 3586.072331, 190998.1508, 1000]
    - [expert_policy_rollouts, 3056.328835, 151966.9836, 797]
    - [expert_policy_rollouts, 3740.233036, 195331.4702, 1000]
    - [expert_policy_rollouts, 3850.957875, 202320.2252, 1000]
    - [expert_policy_rollouts, 3973.939342, 202291.9801, 1000]
    - [expert_policy_rollouts, 3760.04681, 206679.7554, 1000]
    - [expert_policy_rollouts, 3702.558539, 202009.5885, 1000]
    - [expert_policy_rollouts, 3826.845157, 209362.5532, 1000]
    - [expert_policy_rollouts, 3794.380049, 204418.542, 1000]
    - [expert_policy_rollouts, 3714.327486, 205490.9541, 1000]
    - [expert_policy_rollouts, 3928.928679, 208445.2163, 1000]
    - [expert_policy_rollouts, 3570.713343, 195511.4335, 1000]
    - [expert_policy_rollouts, 3797.878482, 206830.8278, 1000]
    - [expert_policy_rollouts, 3725.397254, 200852.3895, 1000]
    - [expert_policy_rollouts, 3874.442595, 210870.425, 1000]
    - [expert_policy_rollouts, 3839.135976, 206550.5342, 1000]
    - [expert_policy_rollouts, 3603.572633, 196075.2482, 1000]
    - [expert_policy_rollouts, 3559.367261, 193374.4716, 1000]
    - [expert_policy_rollouts, 3877.272544, 212662.0666, 1000]
    - [expert_policy_rollouts, 3820.876926, 208395.7363, 1000]
    - [expert_policy_rollouts, 3881.411849, 202076.0166, 1000]
    - [expert_policy_rollouts, 3787.499032, 204805.4104, 1000]
    - [expert_policy_rollouts, 3870.859177, 196059.3103, 1000]
    - [expert_policy_rollouts, 3858.883509, 211953.6797, 1000]
    - [expert_policy_rollouts, 3731.88489, 204047.0739, 1000]
    - [expert_policy_rollouts, 3573.83583, 196613.4279, 1000]
    - [expert_policy_rollouts, 3769.456665, 203988.9644, 1000]
    - [expert_policy_rollouts, 3499.757888, 188026.4034, 1000]
    - [expert_policy_rollouts, 3791.891388, 208030.2414, 1000]
    - [expert_policy_rollouts, 3616.37997, 193823.8573, 1000]
    - [expert_policy_rollouts, 3680.236519, 204154.7523, 1000]
    - [expert_policy_rollouts, 3781.688918, 210835.7545, 1000]
    - [expert_policy_rollouts, 3909.690533, 205749.1187, 1000]
    - [expert_policy_rollouts, 3897.251891, 206331.2762, 1000]
    - [non_expert_policy_rollouts, 345.5126983, 15157.15875, 191]
    - [non_expert_policy_rollouts, 334.9382139, 15603.39415, 192]
    - [non_expert_policy_rollouts, 354.8013995, 15496.82683, 186]
    - [non_expert_policy_rollouts, 413.2006534, 19284.67172, 246]
    - [non_expert_policy_rollouts, 447.0575496, 20170.31107, 231]
    - [non_expert_policy_rollouts, 368.1791071, 15143.69963, 193]
    - [non_expert_policy_rollouts, 291.8067445, 12597.34178, 172]
    - [non_expert_policy_rollouts, 321.1917844, 14435.88218, 180]
    - [non_expert_policy_rollouts, 383.7453108, 17003.82146, 213]
    - [non_expert_policy_rollouts, 301.9031611, 14343.70175, 175]
    - [non_expert_policy_rollouts, 322.4029797, 15533.77661, 189]
    - [non_expert_policy_rollouts, 336.3939795, 15800.72258, 198]
    - [non_expert_policy_rollouts, 351.2443354, 15696.87711, 188]
    - [non_expert_policy_rollouts, 447.0592041, 20249.10745, 200]
    - [non_expert_policy_rollouts, 404.7381421, 18024.44313, 206]
    - [non_expert_policy_rollouts, 454.8417796, 20220.0246, 246]
    - [non_expert_policy_rollouts, 364.4562924, 16481.82957, 210]
    - [non_expert_policy_rollouts, 314.7236425, 14917.07713, 185]
    - [non_expert_policy_rollouts, 330.0150789, 15550.01343, 190]
    - [non_expert_policy_rollouts, 280.0930396, 11964.07172, 174]
    - [non_expert_policy_rollouts, 402.9905724, 17828.59945, 224]
    - [non_expert_policy_rollouts, 369.8487032, 17690.11696, 201]
    - [non_expert_policy_rollouts, 353.7398677, 16292.68928, 202]
    - [non_expert_policy_rollouts, 328.6477941, 14968.68612, 177]
    - [non_expert_policy_rollouts, 350.9136882, 16056.6289, 204]
    - [non_expert_policy_rollouts, 288.6752103, 14180.3264, 169]
    - [non_expert_policy_rollouts, 335.8241401, 14358.13011, 172]
    - [non_expert_policy_rollouts, 360.4070846, 17144.3087, 196]
    - [non_expert_policy_rollouts, 371.6985301, 16793.03233, 194]
    - [non_expert_policy_rollouts, 93.26882785, 10313.07499, 177]
    - [non_expert_policy_rollouts, 381.2488733, 17445.86933, 209]
    - [non_expert_policy_rollouts, 405.901833, 18831.16513, 212]
    - [non_expert_policy_rollouts, 338.6504545, 15264.14926, 183]
    - [non_expert_policy_rollouts, 302.4537179, 14753.85511, 179]
    - [non_expert_policy_rollouts, 255.2811485, 10888.01259, 159]
    - [non_expert_policy_rollouts, 299.0126064, 14238.09381, 175]
    - [non_expert_policy_rollouts, 314.7803167, 12970.72957, 157]
    - [non_expert_policy_rollouts, 398.6765258, 19289.46806, 220]
    - [non_expert_policy_rollouts, 336.9272419, 15183.80609, 183]
    - [non_expert_policy_rollouts, 485.1083506, 19971.53082, 216]
    - [non_expert_policy_rollouts, 401.8530205, 19023.65812, 216]
    - [non_expert_policy_rollouts, 513.5366219, 23111.3422, 258]
    - [non_expert_policy_rollouts, 447.0419262, 22644.31049, 312]
    - [non_expert_policy_rollouts, 336.8261697, 15485.74936, 198]
    - [non_expert_policy_rollouts, 403.6900176, 17738.33347, 209]
    - [non_expert_policy_rollouts, 327.4753844, 14345.15039, 175]
    - [non_expert_policy_rollouts, 330.5806921, 15597.37338, 189]
    - [non_expert_policy_rollouts, 374.265342, 15684.35984, 205]
    - [non_expert_policy_rollouts, 304.7330905, 14934.21333, 180]
    - [non_expert_policy_rollouts, 405.1439795, 18170.26012, 221]
    - [learner_rollouts, 3186.347749, 207019.1932, 1000]
    - [learner_rollouts, 3150.509882, 204638.0649, 1000]
    - [learner_rollouts, 3172.999514, 205970.9212, 1000]
    - [learner_rollouts, 3134.186748, 203972.6658, 1000]
    - [learner_rollouts, 3182.652402, 207566.4317, 1000]
    - [learner_rollouts, 3128.036113, 204334.859, 1000]
    - [learner_rollouts, 3086.983478, 202462.3355, 1000]
    - [learner_rollouts, 3074.463713, 202103.2901, 1000]
    - [learner_rollouts, 3157.14247, 205052.6838, 1000]
    - [learner_rollouts, 3132.413876, 203853.0595, 1000]
    - [learner_rollouts, 3109.805914, 203197.6266, 1000]
    - [learner_rollouts, 3194.129437, 207045.4762, 1000]
    - [learner_rollouts, 3103.172865, 203015.7551, 1000]
    - [learner_rollouts, 3197.874343, 208656.9734, 1000]
    - [learner_rollouts, 3101.877788, 203066.0092, 1000]
    - [learner_rollouts, 3193.600301, 207632.6004, 1000]
    - [learner_rollouts, 3200.671491, 208547.4376, 1000]
    - [learner_rollouts, 3155.638738, 206009.8607, 1000]
    - [learner_rollouts, 3181.228438, 206221.7391, 1000]
    - [learner_rollouts, 3164.091123, 206038.0928, 1000]
    - [learner_rollouts, 3157.020312, 205950.214, 1000]
    - [learner_rollouts, 3049.276833, 199961.288, 1000]
    - [learner_rollouts, 3044.867526, 200087.3932, 1000]
    - [learner_rollouts, 3068.688154, 201480.2265, 1000]
    - [learner_rollouts, 3245.444478, 210785.7026, 1000]
    - [learner_rollouts, 3104.360124, 202673.5594, 1000]
    - [learner_rollouts, 3141.272807, 204586.0445, 1000]
    - [learner_rollouts, 3155.233742, 204860.1869, 1000]
    - [learner_rollouts, 3157.580528, 205188.3872, 1000]
    - [learner_rollouts, 3250.372664, 209609.8926, 1000]
    - [learner_rollouts, 3147.087984, 204836.4972, 1000]
    - [learner_rollouts, 3212.041059, 208229.4324, 1000]
    - [learner_rollouts, 3149.491761, 205304.345, 1000]
    - [learner_rollouts, 3320.148739, 214086.3576, 1000]
    - [learner_rollouts, 2840.941393, 185920.2572, 883]
    - [learner_rollouts, 3058.08423, 201292.7467, 1000]
    - [learner_rollouts, 3043.916458, 200630.0134, 1000]
    - [learner_rollouts, 3077.138567, 202319.3157, 1000]
    - [learner_rollouts, 3062.142101, 201291.0418, 1000]
    - [learner_rollouts, 3124.586451, 203560.2197, 1000]
    - [learner_rollouts, 3113.584881, 203343.2503, 1000]
    - [learner_rollouts, 3082.082995, 202311.3927, 1000]
    - [learner_rollouts, 3183.775666, 207399.6418, 1000]
    - [learner_rollouts, 3111.444492, 203225.019, 1000]
    - [learner_rollouts, 3240.836588, 209319.8853, 1000]
    - [learner_rollouts, 3191.191103, 207236.636, 1000]
    - [learner_rollouts, 3206.134063, 207837.6232, 1000]
    - [learner_rollouts, 3066.132779, 201426.4992, 1000]
    - [learner_rollouts, 3074.879873, 201323.2868, 1000]
    - [learner_rollouts, 3112.003558, 202301.2101, 1000]
wasserstein:
  w1: 0.4955146176
  w2: 0.5770401246
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 29279
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 20.71854857

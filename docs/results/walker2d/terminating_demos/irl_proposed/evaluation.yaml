# treward evaluate --reward /work/main/runs/results_walker2d_standard/irl_proposed/reward.yaml --policy /work/main/runs/results_walker2d_standard/irl_proposed/policy.bin --bag /work/main/runs/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 47.33*foot_joint + 2.001*foot_joint_vel - 0.4574*foot_joint*foot_joint_vel + 63.95*foot_joint_vel^2 + 66.25*foot_joint*foot_joint_vel^2 + 5221*rootz - 14.34*rooty - 32.05*foot_left_joint - 21.86*rootz*rooty - 56.1*rootz*foot_left_joint + 48.22*rooty*foot_left_joint + 70.91*rootz*rooty*foot_left_joint - 107.2*thigh_joint + 137.9*thigh_joint*foot_left_joint - 188.8*rootz*thigh_joint + 244.6*rootz*thigh_joint*foot_left_joint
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
  policy_file: /work/main/runs/results_walker2d_standard/irl_proposed/policy.bin
  pooled:
    episodes: 30
    return_mean: 660.7656107
    return_std: 451.4845132
    mean_x_velocity: -0.3691205243
    mean_length: 765.8
  std_of_seed_means: 79.7005491
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 770.0175445
        return_std: 410.1677082
        mean_x_velocity: -0.2659051675
        mean_length: 843.2
        returns: [-32.56709222, 983.6902164, 996.4718111, 964.1424136, 960.4395768, 984.9923624, -67.21663777, 962.2788643, 976.831496, 971.1124347]
        x_velocities: [-1.133506878, -0.01398073646, -0.00130195245, -0.03384650092, -0.03757792659, -0.01279736302, -1.342761878, -0.03569386313, -0.02086043785, -0.02672413875]
        lengths: [238, 1000, 1000, 1000, 1000, 1000, 194, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 630.1454246
        return_std: 441.1798191
        mean_x_velocity: -0.4072706011
        mean_length: 760.7
        returns: [-51.13354716, 985.5994198, 980.3544366, 733.5656397, 795.5417816, 965.2680766, 963.6126291, 2.573455208, 973.9199968, -47.84764212]
        x_velocities: [-1.264187896, -0.01217842429, -0.01730527775, -0.2626971751, -0.2015099379, -0.03268395794, -0.03442043416, -0.984774378, -0.02368119245, -1.239267337]
        lengths: [191, 1000, 1000, 1000, 1000, 1000, 1000, 219, 1000, 197]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 582.1338631
        return_std: 479.1462018
        mean_x_velocity: -0.4341858042
        mean_length: 693.5
        returns: [973.8936099, -46.89393099, 960.2688369, 994.7225726, -79.61786455, 961.8889586, 78.70636772, 37.6924889, 975.4664688, 965.2111226]
        x_velocities: [-0.02386249006, -1.234501569, -0.0377625004, -0.003046220009, -1.384834199, -0.03613925149, -0.7230550231, -0.8438181657, -0.02225709727, -0.03258152579]
        lengths: [1000, 197, 1000, 1000, 205, 1000, 287, 246, 1000, 1000]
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
  return_mean: 3609.582995
  return_std: 581.9921447
expert_reference: expert_demos
expert_return: 3609.582995
return_ratio: 0.1830587111
correlation:
  pearson: 0.6360057642
  pearson_without_learner: 0.9980435424
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3789.444872, 2827591.641, 1000]
    - [expert_policy_rollouts, 3585.416532, 2845997.315, 1000]
    - [expert_policy_rollouts, 3602.703501, 2854762.172, 1000]
    - [expert_policy_rollouts, 3867.896572, 2780300.108, 1000]
    - [expert_policy_rollouts, 3872.42594, 2804698.337, 1000]
    - [expert_policy_rollouts, 3499.215675, 2817421.778, 1000]
    - [expert_policy_rollouts, 3807.48471, 2808714.424, 1000]
    - [expert_policy_rollouts, 3756.19826, 2896006.634, 1000]
    - [expert_policy_rollouts, 3720.659208, 2840537.969, 1000]
    - [expert_policy_rollouts, 3622.997194, 2836707.256, 1000]
    - [expert_policy_rollouts, 3862.621837, 2864313.377, 1000]
    - [expert_policy_rollouts, 3626.73335, 2830367.583, 1000]
    - [expert_policy_rollouts, 3762.251251, 2855713.321, 1000]
    - [expert_policy_rollouts, 3661.470997, 2794438.686, 1000]
    - [expert_policy_rollouts, 3836.775414, 2842027.919, 1000]
    - [expert_policy_rollouts, 3806.850314, 2819239.929, 1000]
    - [expert_policy_rollouts, 3586.072331, 2834728.084, 1000]
    - [expert_policy_rollouts, 3056.328835, 2218140.532, 797]
    - [expert_policy_rollouts, 3740.233036, 2866700.452, 1000]
    - [expert_policy_rollouts, 3850.957875, 2797382.735, 1000]
    - [expert_policy_rollouts, 3973.939342, 2936295.004, 1000]
    - [expert_policy_rollouts, 3760.04681, 2854775.619, 1000]
    - [expert_policy_rollouts, 3702.558539, 2789859.472, 1000]
    - [expert_policy_rollouts, 3826.845157, 2828354.193, 1000]
    - [expert_policy_rollouts, 3794.380049, 2796100.558, 1000]
    - [expert_policy_rollouts, 3714.327486, 2819911.013, 1000]
    - [expert_policy_rollouts, 3928.928679, 2861874.205, 1000]
    - [expert_policy_rollouts, 3570.713343, 2819880.35, 1000]
    - [expert_policy_rollouts, 3797.878482, 2843992.191, 1000]
    - [expert_policy_rollouts, 3725.397254, 2834217.583, 1000]
    - [expert_policy_rollouts, 3874.442595, 2811147.259, 1000]
    - [expert_policy_rollouts, 3839.135976, 2770028.658, 1000]
    - [expert_policy_rollouts, 3603.572633, 2841649.849, 1000]
    - [expert_policy_rollouts, 3559.367261, 2836102.866, 1000]
    - [expert_policy_rollouts, 3877.272544, 2800997.706, 1000]
    - [expert_policy_rollouts, 3820.876926, 2814014.017, 1000]
    - [expert_policy_rollouts, 3881.411849, 2894924.643, 1000]
    - [expert_policy_rollouts, 3787.499032, 2881294.823, 1000]
    - [expert_policy_rollouts, 3870.859177, 2890431.149, 1000]
    - [expert_policy_rollouts, 3858.883509, 2824765.157, 1000]
    - [expert_policy_rollouts, 3731.88489, 2760156.134, 1000]
    - [expert_policy_rollouts, 3573.83583, 2855470.456, 1000]
    - [expert_policy_rollouts, 3769.456665, 2863092.608, 1000]
    - [expert_policy_rollouts, 3499.757888, 2798520.121, 1000]
    - [expert_policy_rollouts, 3791.891388, 2863189.071, 1000]
    - [expert_policy_rollouts, 3616.37997, 2850541.095, 1000]
    - [expert_policy_rollouts, 3680.236519, 2819982.957, 1000]
    - [expert_policy_rollouts, 3781.688918, 2824974.156, 1000]
    - [expert_policy_rollouts, 3909.690533, 2792783.048, 1000]
    - [expert_policy_rollouts, 3897.251891, 2812549.909, 1000]
    - [non_expert_policy_rollouts, 345.5126983, 535612.5803, 191]
    - [non_expert_policy_rollouts, 334.9382139, 524427.9616, 192]
    - [non_expert_policy_rollouts, 354.8013995, 517080.6973, 186]
    - [non_expert_policy_rollouts, 413.2006534, 683795.8975, 246]
    - [non_expert_policy_rollouts, 447.0575496, 644890.7386, 231]
    - [non_expert_policy_rollouts, 368.1791071, 521394.3915, 193]
    - [non_expert_policy_rollouts, 291.8067445, 458147.0229, 172]
    - [non_expert_policy_rollouts, 321.1917844, 514274.9115, 180]
    - [non_expert_policy_rollouts, 383.7453108, 581452.5199, 213]
    - [non_expert_policy_rollouts, 301.9031611, 478815.4596, 175]
    - [non_expert_policy_rollouts, 322.4029797, 521982.3326, 189]
    - [non_expert_policy_rollouts, 336.3939795, 546120.7476, 198]
    - [non_expert_policy_rollouts, 351.2443354, 525443.2291, 188]
    - [non_expert_policy_rollouts, 447.0592041, 562070.2345, 200]
    - [non_expert_policy_rollouts, 404.7381421, 575429.0182, 206]
    - [non_expert_policy_rollouts, 454.8417796, 670302.5638, 246]
    - [non_expert_policy_rollouts, 364.4562924, 567957.7796, 210]
    - [non_expert_policy_rollouts, 314.7236425, 505361.1012, 185]
    - [non_expert_policy_rollouts, 330.0150789, 519182.7951, 190]
    - [non_expert_policy_rollouts, 280.0930396, 468895.7598, 174]
    - [non_expert_policy_rollouts, 402.9905724, 631967.9851, 224]
    - [non_expert_policy_rollouts, 369.8487032, 555572.8968, 201]
    - [non_expert_policy_rollouts, 353.7398677, 550422.6146, 202]
    - [non_expert_policy_rollouts, 328.6477941, 502522.6123, 177]
    - [non_expert_policy_rollouts, 350.9136882, 562968.9135, 204]
    - [non_expert_policy_rollouts, 288.6752103, 465887.8046, 169]
    - [non_expert_policy_rollouts, 335.8241401, 477921.4535, 172]
    - [non_expert_policy_rollouts, 360.4070846, 541151.4114, 196]
    - [non_expert_policy_rollouts, 371.6985301, 536477.5773, 194]
    - [non_expert_policy_rollouts, 93.26882785, 507724.0746, 177]
    - [non_expert_policy_rollouts, 381.2488733, 577142.8552, 209]
    - [non_expert_policy_rollouts, 405.901833, 580509.5789, 212]
    - [non_expert_policy_rollouts, 338.6504545, 511025.8329, 183]
    - [non_expert_policy_rollouts, 302.4537179, 495026.2023, 179]
    - [non_expert_policy_rollouts, 255.2811485, 424719.8164, 159]
    - [non_expert_policy_rollouts, 299.0126064, 494679.5498, 175]
    - [non_expert_policy_rollouts, 314.7803167, 426644.7201, 157]
    - [non_expert_policy_rollouts, 398.6765258, 613937.18, 220]
    - [non_expert_policy_rollouts, 336.9272419, 511743.6817, 183]
    - [non_expert_policy_rollouts, 485.1083506, 615195.2727, 216]
    - [non_expert_policy_rollouts, 401.8530205, 600860.5638, 216]
    - [non_expert_policy_rollouts, 513.5366219, 703286.3872, 258]
    - [non_expert_policy_rollouts, 447.0419262, 878622.3427, 312]
    - [non_expert_policy_rollouts, 336.8261697, 540639.9673, 198]
    - [non_expert_policy_rollouts, 403.6900176, 568494.6834, 209]
    - [non_expert_policy_rollouts, 327.4753844, 499963.2292, 175]
    - [non_expert_policy_rollouts, 330.5806921, 517655.7988, 189]
    - [non_expert_policy_rollouts, 374.265342, 559405.838, 205]
    - [non_expert_policy_rollouts, 304.7330905, 497011.3819, 180]
    - [non_expert_policy_rollouts, 405.1439795, 595873.7151, 221]
    - [learner_rollouts, 961.6874514, 3234012.943, 1000]
    - [learner_rollouts, 964.8978725, 3244765.461, 1000]
    - [learner_rollouts, 998.0294352, 3202066.448, 1000]
    - [learner_rollouts, 963.1911545, 3226904.475, 1000]
    - [learner_rollouts, 966.4880568, 3192916.393, 1000]
    - [learner_rollouts, 970.6458359, 3196525.486, 1000]
    - [learner_rollouts, 966.550962, 3215093.644, 1000]
    - [learner_rollouts, 42.96358293, 807490.478, 258]
    - [learner_rollouts, 13.72152287, 709332.8668, 228]
    - [learner_rollouts, -49.76344704, 574294.5364, 189]
    - [learner_rollouts, 964.1703525, 3230100.602, 1000]
    - [learner_rollouts, 966.4042908, 3201099.67, 1000]
    - [learner_rollouts, 967.0487911, 3218190.779, 1000]
    - [learner_rollouts, 983.6524378, 3196164.771, 1000]
    - [learner_rollouts, -33.14658677, 626852.1885, 203]
    - [learner_rollouts, 997.2698205, 3197969.886, 1000]
    - [learner_rollouts, 962.9961574, 3231555.526, 1000]
    - [learner_rollouts, 999.4944995, 3194266.845, 1000]
    - [learner_rollouts, -32.91915065, 645300.0491, 208]
    - [learner_rollouts, 981.885783, 3194419.459, 1000]
    - [learner_rollouts, 966.2647893, 3207869.702, 1000]
    - [learner_rollouts, 962.8934451, 3229799.244, 1000]
    - [learner_rollouts, -51.98693935, 575568.4113, 191]
    - [learner_rollouts, 994.3321538, 3209115.126, 1000]
    - [learner_rollouts, 997.3218604, 3204536.454, 1000]
    - [learner_rollouts, 980.2123504, 3162657.796, 1000]
    - [learner_rollouts, 978.409702, 3160250.288, 1000]
    - [learner_rollouts, -5.456785013, 664218.0989, 214]
    - [learner_rollouts, 965.6650809, 3218031.754, 1000]
    - [learner_rollouts, 996.8855217, 3205210.843, 1000]
    - [learner_rollouts, 973.0483286, 3172554.141, 1000]
    - [learner_rollouts, 980.5603691, 3161684.424, 1000]
    - [learner_rollouts, 74.35203272, 892332.7356, 284]
    - [learner_rollouts, 991.9468448, 3196127.16, 1000]
    - [learner_rollouts, -71.49958746, 696503.5099, 230]
    - [learner_rollouts, 971.768935, 3201711.5, 1000]
    - [learner_rollouts, 965.2161023, 3222954.892, 1000]
    - [learner_rollouts, -54.15485132, 631838.4652, 210]
    - [learner_rollouts, 984.2079209, 3195988.989, 1000]
    - [learner_rollouts, 997.4151175, 3208053.344, 1000]
    - [learner_rollouts, 962.8326507, 3241176.969, 1000]
    - [learner_rollouts, 42.00338861, 791323.3744, 253]
    - [learner_rollouts, 983.2135564, 3194488.679, 1000]
    - [learner_rollouts, 962.6039064, 3232147.984, 1000]
    - [learner_rollouts, -38.87026657, 648147.5822, 211]
    - [learner_rollouts, 994.8490638, 3195746.443, 1000]
    - [learner_rollouts, 966.9260811, 3212653.442, 1000]
    - [learner_rollouts, 967.1743491, 3220751.333, 1000]
    - [learner_rollouts, 979.847972, 3163589.836, 1000]
    - [learner_rollouts, 971.876191, 3172888.075, 1000]
wasserstein:
  w1: 0.9972800084
  w2: 1.020269544
  states_per_set: 1000
  expert_states_available: 144840
  learner_states_available: 22974
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 20.65895508

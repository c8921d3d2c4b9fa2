# treward evaluate --reward /root/.ros/treward/sweep/bounder_seeds/bounder/proposed/seed_2/run/reward.yaml --policy /root/.ros/treward/sweep/bounder_seeds/bounder/proposed/seed_2/run/policy.bin --bag bags/bounder_s5000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: bounder
task_file: examples/robots/bounder_description/config/bounder.yaml
ground_truth: true
reward_expression: 0.4466*back_left_knee - 4.17*back_left_knee^2 + 3.146*front_right_hip - 6.214*front_right_hip^2 + 7.004*front_right_hip*back_left_knee - 2.165*front_right_hip^2*back_left_knee - 7.642*back_left_knee^3 + 0.7041*back_right_knee + 6.202*front_right_hip*back_right_knee - 7.936*front_right_hip^2*back_right_knee - 0.01392*back_right_knee^2 - 1.413*back_right_knee^3 + 104.8*rootx_vel - 0.6335*front_right_hip^2*back_left_hip - 50.72*back_right_hip*rootx_vel + 46.55*back_left_knee*rootx_vel - 120.7*rootz*rootx_vel - 71.41*rootx_vel*back_left_hip_vel*back_left_knee_vel + 15.39*front_left_knee*rootx_vel + 51.05*front_right_hip^2*rootx_vel
reward_parameters: 20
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
  policy_file: /root/.ros/treward/sweep/bounder_seeds/bounder/proposed/seed_2/run/policy.bin
  pooled:
    episodes: 30
    return_mean: 2332.05013
    return_std: 1797.893527
    mean_x_velocity: 3.019335415
    mean_length: 1000
  std_of_seed_means: 424.6405881
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2488.568108
        return_std: 1748.756879
        mean_x_velocity: 3.117140803
        mean_length: 1000
        returns: [3289.614662, -2263.051335, 3345.301193, 3313.329156, 3225.473543, 3227.172563, 3380.55263, 3188.466634, 3365.147608, 813.6744291]
        x_velocities: [3.612625683, 0.1585462841, 3.668461549, 3.640510444, 3.551684201, 3.553542646, 3.707900238, 3.518422611, 3.695481331, 2.064233045]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1751.689522
        return_std: 2155.119816
        mean_x_velocity: 2.67123683
        mean_length: 1000
        returns: [-1511.87035, 3187.366438, 3478.892453, 1557.432834, 3153.214329, -2208.379305, 3471.765603, 3433.350508, -410.4405701, 3365.563279]
        x_velocities: [0.6544303843, 3.51504223, 3.806364857, 2.512604092, 3.478574842, 0.1882254337, 3.799139002, 3.760359936, 1.302130237, 3.695497283]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2755.892759
        return_std: 1205.658521
        mean_x_velocity: 3.269628613
        mean_length: 1000
        returns: [3404.316932, 3451.782562, 3023.865745, 3137.398447, 3346.849769, 3088.757537, 2469.381967, 3118.154352, 3291.522038, -773.1017566]
        x_velocities: [3.730591604, 3.779627639, 3.351674288, 3.460251977, 3.671783178, 3.416587159, 3.109883433, 3.444150711, 3.618153993, 1.11358215]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: .ws/src/treward/data/policies/bounder_expert.bin
  pooled:
    episodes: 30
    return_mean: 3650.926225
    return_std: 441.0889408
    mean_x_velocity: 3.959259937
    mean_length: 1000
  std_of_seed_means: 109.5034223
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3720.765509
        return_std: 55.73711786
        mean_x_velocity: 4.00153226
        mean_length: 1000
        returns: [3725.963943, 3678.208351, 3726.156396, 3753.283455, 3692.598629, 3856.201507, 3635.04117, 3685.333625, 3739.93097, 3714.937048]
        x_velocities: [4.006258523, 3.958850188, 4.008053791, 4.033325833, 3.973509821, 4.137011354, 3.914490274, 3.966133478, 4.023364905, 3.994324434]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3735.70769
        return_std: 37.02687475
        mean_x_velocity: 4.016372478
        mean_length: 1000
        returns: [3731.438436, 3755.271632, 3764.651097, 3697.678237, 3803.13512, 3774.921557, 3679.190908, 3695.626586, 3725.573143, 3729.590187]
        x_velocities: [4.012127791, 4.036453002, 4.046549357, 3.978984155, 4.084344877, 4.055392746, 3.959211524, 3.975407989, 4.004987726, 4.010265615]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3496.305476
        return_std: 737.0398543
        mean_x_velocity: 3.859875072
        mean_length: 1000
        returns: [3815.798935, 1294.167779, 3657.262598, 3627.537375, 3765.44726, 3770.840785, 3694.357014, 3802.250076, 3697.974279, 3837.418659]
        x_velocities: [4.099052094, 2.402542908, 3.936853498, 3.905574002, 4.044638816, 4.052037986, 3.976285331, 4.084449146, 3.979164886, 4.118152055]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_reference: expert_policy
expert_return: 3650.926225
return_ratio: 0.6387557529
learned_return_gap: 17973.83129
correlation:
  pearson: 0.9837121187
  pearson_without_learner: 0.9873677618
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    learner_rollouts: 100
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3753.438867, 72604.9408, 1000]
    - [expert_policy_rollouts, 3741.245196, 72456.89131, 1000]
    - [expert_policy_rollouts, 3796.403653, 73577.71926, 1000]
    - [expert_policy_rollouts, 3628.736007, 70156.34444, 1000]
    - [expert_policy_rollouts, 3744.769974, 72116.88575, 1000]
    - [expert_policy_rollouts, 3789.616461, 73376.67137, 1000]
    - [expert_policy_rollouts, 3690.768454, 71097.88858, 1000]
    - [expert_policy_rollouts, 3756.534538, 72507.08964, 1000]
    - [expert_policy_rollouts, 3613.972319, 69914.69849, 1000]
    - [expert_policy_rollouts, 3755.74318, 72770.13179, 1000]
    - [expert_policy_rollouts, 3716.42568, 71848.04538, 1000]
    - [expert_policy_rollouts, 3718.106421, 72109.06137, 1000]
    - [expert_policy_rollouts, 3764.606204, 73021.38702, 1000]
    - [expert_policy_rollouts, 3740.885747, 72343.50019, 1000]
    - [expert_policy_rollouts, 3843.416859, 74787.62335, 1000]
    - [expert_policy_rollouts, 3756.666282, 72798.46812, 1000]
    - [expert_policy_rollouts, 3687.391492, 70898.49006, 1000]
    - [expert_policy_rollouts, 3800.829224, 73280.6296, 1000]
    - [expert_policy_rollouts, 3747.596568, 72417.02618, 1000]
    - [expert_policy_rollouts, 3794.476267, 73284.25632, 1000]
    - [expert_policy_rollouts, 3652.028316, 70635.9141, 1000]
    - [expert_policy_rollouts, 3858.470539, 74570.04913, 1000]
    - [expert_policy_rollouts, 3637.071262, 70353.50764, 1000]
    - [expert_policy_rollouts, 3687.854104, 70865.52122, 1000]
    - [expert_policy_rollouts, 3774.110453, 73173.15415, 1000]
    - [expert_policy_rollouts, 3699.558544, 71132.64917, 1000]
    - [expert_policy_rollouts, 3708.009785, 71340.27485, 1000]
    - [expert_policy_rollouts, 3760.876695, 72485.92378, 1000]
    - [expert_policy_rollouts, 3767.214773, 73359.02943, 1000]
    - [expert_policy_rollouts, 3601.881348, 68967.47897, 1000]
    - [expert_policy_rollouts, 3795.898248, 73464.11702, 1000]
    - [expert_policy_rollouts, 3689.658693, 71466.50767, 1000]
    - [expert_policy_rollouts, 3686.942365, 71380.17019, 1000]
    - [expert_policy_rollouts, 3757.606124, 72926.6197, 1000]
    - [expert_policy_rollouts, 3746.069258, 72454.35149, 1000]
    - [expert_policy_rollouts, 3744.512177, 72442.36855, 1000]
    - [expert_policy_rollouts, 3755.935632, 72612.683, 1000]
    - [expert_policy_rollouts, 3753.666212, 72629.76362, 1000]
    - [expert_policy_rollouts, 3716.267782, 71713.22634, 1000]
    - [expert_policy_rollouts, 3741.786174, 72738.97731, 1000]
    - [expert_policy_rollouts, 3841.243582, 74206.56684, 1000]
    - [expert_policy_rollouts, 3833.589847, 73870.26762, 1000]
    - [expert_policy_rollouts, 3820.585559, 74359.91356, 1000]
    - [expert_policy_rollouts, 3411.396208, 65927.62794, 1000]
    - [expert_policy_rollouts, 3763.269751, 72493.22514, 1000]
    - [expert_policy_rollouts, 3714.550589, 72126.83388, 1000]
    - [expert_policy_rollouts, 3747.198373, 72669.94296, 1000]
    - [expert_policy_rollouts, 3708.873252, 71908.6918, 1000]
    - [expert_policy_rollouts, 3838.745346, 74015.71379, 1000]
    - [expert_policy_rollouts, 3693.438366, 71547.42481, 1000]
    - [learner_rollouts, 3235.486491, 62781.62824, 1000]
    - [learner_rollouts, 3106.784724, 60860.98456, 1000]
    - [learner_rollouts, 3230.631349, 62724.88438, 1000]
    - [learner_rollouts, 3376.794692, 65620.75504, 1000]
    - [learner_rollouts, 3284.782718, 63843.8301, 1000]
    - [learner_rollouts, -1726.762976, 7779.120172, 1000]
    - [learner_rollouts, -1931.133507, 8121.804627, 1000]
    - [learner_rollouts, 3094.867881, 59975.50058, 1000]
    - [learner_rollouts, 3231.86976, 63331.61115, 1000]
    - [learner_rollouts, 2932.289634, 58385.32011, 1000]
    - [learner_rollouts, 3123.547383, 61091.06458, 1000]
    - [learner_rollouts, 1735.494844, 47561.01681, 1000]
    - [learner_rollouts, 2840.441711, 55414.7811, 1000]
    - [learner_rollouts, 3051.180848, 58907.79372, 1000]
    - [learner_rollouts, 1984.082705, 48368.77616, 1000]
    - [learner_rollouts, 1159.557992, 40649.60651, 1000]
    - [learner_rollouts, 3404.844749, 66663.28121, 1000]
    - [learner_rollouts, 3348.284984, 65057.64871, 1000]
    - [learner_rollouts, 3400.419929, 65511.91847, 1000]
    - [learner_rollouts, 3272.006948, 63545.87873, 1000]
    - [learner_rollouts, 3122.598714, 60491.52564, 1000]
    - [learner_rollouts, 3302.150794, 63934.16566, 1000]
    - [learner_rollouts, 470.6167917, 33591.55558, 1000]
    - [learner_rollouts, 3322.875631, 64791.58979, 1000]
    - [learner_rollouts, -1654.45526, 9848.870308, 1000]
    - [learner_rollouts, -89.00298051, 26758.62228, 1000]
    - [learner_rollouts, 3010.902181, 58924.26637, 1000]
    - [learner_rollouts, 3430.719642, 67000.87577, 1000]
    - [learner_rollouts, 3172.490254, 61741.95882, 1000]
    - [learner_rollouts, 3030.860225, 59411.06452, 1000]
    - [learner_rollouts, 3035.735274, 58891.57168, 1000]
    - [learner_rollouts, 3188.955208, 62105.0528, 1000]
    - [learner_rollouts, 3346.843304, 65480.75655, 1000]
    - [learner_rollouts, -542.7508795, 311.0099959, 1000]
    - [learner_rollouts, 3227.467846, 62537.55648, 1000]
    - [learner_rollouts, 3382.218327, 65647.62532, 1000]
    - [learner_rollouts, 3248.930899, 63536.89279, 1000]
    - [learner_rollouts, -2677.257992, -613.0052875, 1000]
    - [learner_rollouts, -521.6873119, 575.7442553, 1000]
    - [learner_rollouts, 3318.017431, 64219.41628, 1000]
    - [learner_rollouts, 2015.728114, 47650.67771, 1000]
    - [learner_rollouts, -984.5983833, 17051.1055, 1000]
    - [learner_rollouts, -258.0714522, 23812.66567, 1000]
    - [learner_rollouts, 2998.160678, 61156.33523, 1000]
    - [learner_rollouts, -1701.900054, 9973.762201, 1000]
    - [learner_rollouts, 3254.808005, 63736.44975, 1000]
    - [learner_rollouts, 3390.623247, 65800.53201, 1000]
    - [learner_rollouts, 3152.177568, 61180.60982, 1000]
    - [learner_rollouts, -522.032041, 483.7374828, 1000]
    - [learner_rollouts, 3531.885902, 68280.47716, 1000]
    - [learner_rollouts, 3200.751303, 61695.9193, 1000]
    - [learner_rollouts, 3332.523001, 64765.65627, 1000]
    - [learner_rollouts, 741.0997095, 36335.64547, 1000]
    - [learner_rollouts, 3322.228132, 63678.39267, 1000]
    - [learner_rollouts, 3364.467454, 65158.78418, 1000]
    - [learner_rollouts, 3491.01938, 67938.1571, 1000]
    - [learner_rollouts, 3291.645924, 64272.18711, 1000]
    - [learner_rollouts, 3292.127983, 63936.47463, 1000]
    - [learner_rollouts, 3044.412702, 58960.58002, 1000]
    - [learner_rollouts, -956.8303892, 17204.89392, 1000]
    - [learner_rollouts, 3172.956064, 61381.44221, 1000]
    - [learner_rollouts, 3272.664363, 63345.06409, 1000]
    - [learner_rollouts, 3324.622685, 64374.03095, 1000]
    - [learner_rollouts, 3476.942026, 68132.58028, 1000]
    - [learner_rollouts, 3196.450128, 62475.1507, 1000]
    - [learner_rollouts, 3216.360358, 62618.1869, 1000]
    - [learner_rollouts, 3204.550982, 61794.95865, 1000]
    - [learner_rollouts, 3346.515328, 64893.47349, 1000]
    - [learner_rollouts, 3504.262385, 68616.8904, 1000]
    - [learner_rollouts, 121.4966106, 28225.8853, 1000]
    - [learner_rollouts, 3133.661307, 60710.00473, 1000]
    - [learner_rollouts, 2772.504543, 58724.89745, 1000]
    - [learner_rollouts, 435.6577836, 31165.46185, 1000]
    - [learner_rollouts, 938.5643923, 34641.00396, 1000]
    - [learner_rollouts, 3029.676375, 58987.97151, 1000]
    - [learner_rollouts, 3047.733094, 59292.98253, 1000]
    - [learner_rollouts, 3241.647944, 63460.93399, 1000]
    - [learner_rollouts, 3244.900336, 62431.19991, 1000]
    - [learner_rollouts, 3001.906613, 57715.6777, 1000]
    - [learner_rollouts, -781.5297253, 18902.7314, 1000]
    - [learner_rollouts, 3267.085915, 63342.83915, 1000]
    - [learner_rollouts, 3222.360849, 62499.45032, 1000]
    - [learner_rollouts, 3369.498477, 65479.5731, 1000]
    - [learner_rollouts, 3036.460021, 60090.06084, 1000]
    - [learner_rollouts, 1763.140333, 48098.78096, 1000]
    - [learner_rollouts, 3320.478505, 64703.54927, 1000]
    - [learner_rollouts, 3337.453352, 65153.39025, 1000]
    - [learner_rollouts, 3452.864225, 67306.15928, 1000]
    - [learner_rollouts, 3235.783229, 62744.24681, 1000]
    - [learner_rollouts, 3369.900727, 65567.86486, 1000]
    - [learner_rollouts, -1811.190125, 7147.278993, 1000]
    - [learner_rollouts, 3182.837459, 62087.48807, 1000]
    - [learner_rollouts, 3334.696395, 65268.5835, 1000]
    - [learner_rollouts, 3146.06436, 61497.56634, 1000]
    - [learner_rollouts, 3423.512146, 66761.16585, 1000]
    - [learner_rollouts, 1322.352211, 41696.28426, 1000]
    - [learner_rollouts, 3109.626891, 61023.77413, 1000]
    - [learner_rollouts, 2938.823815, 58133.22806, 1000]
    - [learner_rollouts, 553.2390369, 33966.99011, 1000]
    - [learner_rollouts, -1095.308151, 15691.20676, 1000]
wasserstein:
  w1: 0.50986031
  w2: 0.6174734971
  states_per_set: 1000
  expert_states_available: 49824
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.76 x the demos' distance per episode (rootx_vel 3.02, the demos' 4.00), below 0.80; largest gap rooty 4.79 spreads, beyond 2.00: it moves otherwise than the demos; next rootx_vel 1.37, rootz 1.28; demos against demos 0.03"
  largest_gap: 4.792195038
  largest_gap_state: rooty
  mean_gap: 0.5186600352
  demos_against_demos_gap: 0.03259843446
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 996.48
  length_ratio: 1.003532434
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 4.001358172
  speed: 3.018316877
  progress_ratio: 0.7569876907
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rooty, 4.792195038, 0.5193883716, 0.008182152709, 0.1117766212]
    - [rootx_vel, 1.372853534, 3.018316877, 4.001358172, 0.7161109509]
    - [rootz, 1.276525827, -0.1255630639, -0.07966674557, 0.05765551543]
    - [back_right_hip, 0.4759093598, -0.7344158028, -0.7706808378, 0.3733582851]
    - [back_left_hip, 0.3777794855, 0.04015642082, -0.2407364348, 0.7435825873]
    - [back_right_hip_vel, 0.3770609936, 0.004508611885, 0.07154378556, 9.008892214]
    - [front_left_hip, 0.3270405854, 0.956308119, 0.9840625602, 0.08749643859]
    - [front_right_knee, 0.2777842747, -1.563560772, -1.596991004, 0.1262698172]
    - [front_right_hip_vel, 0.2269145568, 0.2281727631, 0.3921315623, 16.96584242]
    - [back_right_knee_vel, 0.2158751152, 0.005140573059, -0.04832121613, 3.451819909]
    - [front_right_knee_vel, 0.182780454, -0.01925514674, -0.2870040372, 4.378749867]
    - [rooty_vel, 0.1767633024, -0.009825358644, -0.001107480123, 1.573917309]
    - [back_right_knee, 0.1563270703, 1.603034959, 1.590347893, 0.120322257]
    - [front_right_hip, 0.1514540782, -0.002364495695, -0.1202723545, 0.8483132099]
    - [rootz_vel, 0.1307473925, -0.006007267855, -0.001450381495, 0.6696231545]
    - [back_left_hip_vel, 0.09506915289, 0.266438833, 0.1245223439, 17.21914665]
    - [front_left_hip_vel, 0.08295308267, -0.08581338478, -0.02603389985, 2.848229019]
    - [back_left_knee_vel, 0.07401872921, -0.3557836176, -0.4226247623, 16.87916184]
    - [back_left_knee, 0.0707170498, 1.038686563, 1.058535822, 0.6656317108]
    - [front_left_knee, 0.02965645141, 0.1539261384, 0.1490091974, 0.2299737575]
    - [front_left_knee_vel, 0.02143520572, -0.0853219898, -0.06803064893, 5.287017502]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.10 x the demos' distance per episode (rootx_vel 0.40, the demos' 4.00), below 0.80; largest gap back_right_knee 5.18 spreads, beyond 2.00: it moves otherwise than the demos; next rootx_vel 5.03, front_right_knee 3.81; demos against demos 0.03"
  largest_gap: 5.176699259
  largest_gap_state: back_right_knee
  mean_gap: 1.592325028
  demos_against_demos_gap: 0.03259843446
  gap_limit: 2
  episode_length: 989.9
  demo_episode_length: 996.48
  length_ratio: 0.9933967566
  min_length_ratio: 0.8
  episodes: 20
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 4.001358172
  speed: 0.4021824281
  progress_ratio: 0.09984777729
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [back_right_knee, 5.176699259, 0.9727341266, 1.590347893, 0.120322257]
    - [rootx_vel, 5.02600294, 0.4021824281, 4.001358172, 0.7161109509]
    - [front_right_knee, 3.806786593, -1.116308757, -1.596991004, 0.1262698172]
    - [front_left_hip, 3.688698072, 0.6641548148, 0.9840625602, 0.08749643859]
    - [back_right_hip, 2.65441224, 0.2203659639, -0.7706808378, 0.3733582851]
    - [front_left_knee, 2.445584262, -0.4109405988, 0.1490091974, 0.2299737575]
    - [rooty, 1.665779044, -0.09315652557, 0.008182152709, 0.1117766212]
    - [back_right_knee_vel, 1.643890119, -0.03404568592, -0.04832121613, 3.451819909]
    - [rootz, 1.585569894, -0.1710832379, -0.07966674557, 0.05765551543]
    - [back_left_hip, 1.017584597, 0.5150235394, -0.2407364348, 0.7435825873]
    - [front_left_hip_vel, 0.8797234554, -0.01901315892, -0.02603389985, 2.848229019]
    - [back_left_knee, 0.7274566481, 0.5756431838, 1.058535822, 0.6656317108]
    - [front_right_knee_vel, 0.4946986589, 0.009927734755, -0.2870040372, 4.378749867]
    - [back_left_hip_vel, 0.4908190759, -0.03307614727, 0.1245223439, 17.21914665]
    - [front_left_knee_vel, 0.4324138595, -0.0432385076, -0.06803064893, 5.287017502]
    - [front_right_hip_vel, 0.41566586, -0.03882538533, 0.3921315623, 16.96584242]
    - [rootz_vel, 0.3820016685, -0.003177183219, -0.001450381495, 0.6696231545]
    - [back_left_knee_vel, 0.329719933, 0.09942171357, -0.4226247623, 16.87916184]
    - [rooty_vel, 0.2424842053, -0.001494035825, -0.001107480123, 1.573917309]
    - [back_right_hip_vel, 0.1791467425, 0.003352829648, 0.07154378556, 9.008892214]
    - [front_right_hip, 0.1536884621, -0.01093552875, -0.1202723545, 0.8483132099]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
expert_policy_verdict:
  verdict: does
  summary: does what the demos do (its base covers 0.99 x the demos' distance per episode (rootx_vel 3.96, the demos' 4.00); episodes 1000 steps, the demos' 996; largest gap rooty 0.34 spreads)
  largest_gap: 0.3360791299
  largest_gap_state: rooty
  mean_gap: 0.0443341124
  demos_against_demos_gap: 0.03259843446
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 996.48
  length_ratio: 1.003532434
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 4.001358172
  speed: 3.963473723
  progress_ratio: 0.994031092
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rooty, 0.3360791299, 0.04561486717, 0.008182152709, 0.1117766212]
    - [rootz, 0.1026106383, -0.08556748807, -0.07966674557, 0.05765551543]
    - [rootx_vel, 0.08640106863, 3.963473723, 4.001358172, 0.7161109509]
    - [rooty_vel, 0.08449576347, 0.001937029819, -0.001107480123, 1.573917309]
    - [back_right_hip, 0.06404462952, -0.7468708302, -0.7706808378, 0.3733582851]
    - [rootz_vel, 0.04035284933, -0.001667982343, -0.001450381495, 0.6696231545]
    - [back_right_knee, 0.02860256312, 1.587102163, 1.590347893, 0.120322257]
    - [front_right_knee, 0.0259718935, -1.593846762, -1.596991004, 0.1262698172]
    - [front_right_hip, 0.02429743934, -0.09985108858, -0.1202723545, 0.8483132099]
    - [back_left_knee, 0.02046975098, 1.045676517, 1.058535822, 0.6656317108]
    - [back_left_hip, 0.02018574638, -0.2258985231, -0.2407364348, 0.7435825873]
    - [front_left_hip, 0.01864964623, 0.982733687, 0.9840625602, 0.08749643859]
    - [front_left_knee_vel, 0.01109570853, -0.04841530734, -0.06803064893, 5.287017502]
    - [back_right_knee_vel, 0.01094734891, -0.04615383639, -0.04832121613, 3.451819909]
    - [front_left_hip_vel, 0.01092114059, -0.03967688344, -0.02603389985, 2.848229019]
    - [back_left_hip_vel, 0.009576356319, 0.1050272976, 0.1245223439, 17.21914665]
    - [front_right_knee_vel, 0.008552567863, -0.2906748702, -0.2870040372, 4.378749867]
    - [back_left_knee_vel, 0.008266196313, -0.4132297623, -0.4226247623, 16.87916184]
    - [front_left_knee, 0.00753022483, 0.1476005204, 0.1490091974, 0.2299737575]
    - [front_right_hip_vel, 0.006610099255, 0.3549535878, 0.3921315623, 16.96584242]
    - [back_right_hip_vel, 0.005355599149, 0.07008005927, 0.07154378556, 9.008892214]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
wall_s: 17.31993718
evaluated_run:
  directory: /root/.ros/treward/sweep/bounder_seeds/bounder/proposed/seed_2/run
  state: done
  completed_iterations: 75

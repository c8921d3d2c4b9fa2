# treward evaluate --reward run/reward.yaml --policy run/policy.bin --bag bags/bounder_s5000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: bounder
task_file: bounder.yaml
ground_truth: true
reward_expression: 0.5067*back_left_knee - 5.479*back_left_knee^2 - 0.1313*front_right_hip + 1.723*front_right_hip^2 - 4.882*front_right_hip*back_left_knee + 8.57*front_right_hip^2*back_left_knee - 10.77*back_left_knee^3 + 2.127*back_right_knee + 0.004418*front_right_hip*back_right_knee + 6.642*front_right_hip^2*back_right_knee + 2.145*back_right_knee^2 + 1.986*back_right_knee^3 - 11.2*front_right_knee + 101.1*rootx_vel + 43.48*back_left_knee*rootx_vel - 59.33*back_right_hip*rootx_vel - 104.6*rootz*rootx_vel + 81.01*front_right_hip^2*rootx_vel + 72.72*front_left_knee*rootx_vel + 49.48*back_left_hip^2*rootx_vel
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
  policy_file: run/policy.bin
  pooled:
    episodes: 30
    return_mean: 3973.090597
    return_std: 909.9563377
    mean_x_velocity: 4.352686965
    mean_length: 1000
  std_of_seed_means: 236.981031
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 4122.029592
        return_std: 108.958193
        mean_x_velocity: 4.445746909
        mean_length: 1000
        returns: [4035.03993, 4340.844787, 4164.245825, 4056.400338, 4118.911214, 4089.498424, 4276.829294, 3948.797933, 4113.113642, 4076.614539]
        x_velocities: [4.359197481, 4.665460047, 4.487244684, 4.379533359, 4.442721264, 4.412659739, 4.602713074, 4.273039178, 4.436425779, 4.398474491]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3638.615531
        return_std: 1512.816338
        mean_x_velocity: 4.129937288
        mean_length: 1000
        returns: [4074.053593, 4141.034768, 4084.810772, 4127.02458, 4004.476047, -891.5607899, 4260.050161, 4080.923911, 4168.498584, 4336.843685]
        x_velocities: [4.397177231, 4.465264785, 4.407850661, 4.451785228, 4.326726492, 1.108050155, 4.583912492, 4.403334147, 4.492695309, 4.662576377]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 4158.626667
        return_std: 122.8675044
        mean_x_velocity: 4.482376697
        mean_length: 1000
        returns: [4221.101889, 4219.885277, 4339.127746, 4345.234346, 4141.35653, 4025.318968, 4018.279545, 4120.772642, 4186.162007, 3969.027714]
        x_velocities: [4.544942967, 4.543792064, 4.664595492, 4.67071723, 4.465195684, 4.346468797, 4.340544798, 4.444924291, 4.509951404, 4.29263424]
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
return_ratio: 1.088241819
learned_return_gap: -4572.720661
correlation:
  pearson: 0.9934146175
  pearson_without_learner: 0.9733122981
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    learner_rollouts: 100
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3753.438867, 89381.22564, 1000]
    - [expert_policy_rollouts, 3741.245196, 88795.64095, 1000]
    - [expert_policy_rollouts, 3796.403653, 90471.59689, 1000]
    - [expert_policy_rollouts, 3628.736007, 86846.23372, 1000]
    - [expert_policy_rollouts, 3744.769974, 88906.42814, 1000]
    - [expert_policy_rollouts, 3789.616461, 89996.95653, 1000]
    - [expert_policy_rollouts, 3690.768454, 87907.96264, 1000]
    - [expert_policy_rollouts, 3756.534538, 89479.51482, 1000]
    - [expert_policy_rollouts, 3613.972319, 86840.34908, 1000]
    - [expert_policy_rollouts, 3755.74318, 89395.39454, 1000]
    - [expert_policy_rollouts, 3716.42568, 88487.11099, 1000]
    - [expert_policy_rollouts, 3718.106421, 89007.46785, 1000]
    - [expert_policy_rollouts, 3764.606204, 89581.97325, 1000]
    - [expert_policy_rollouts, 3740.885747, 89082.88425, 1000]
    - [expert_policy_rollouts, 3843.416859, 91921.50295, 1000]
    - [expert_policy_rollouts, 3756.666282, 89484.23709, 1000]
    - [expert_policy_rollouts, 3687.391492, 87399.78856, 1000]
    - [expert_policy_rollouts, 3800.829224, 90160.20317, 1000]
    - [expert_policy_rollouts, 3747.596568, 88841.24365, 1000]
    - [expert_policy_rollouts, 3794.476267, 89554.507, 1000]
    - [expert_policy_rollouts, 3652.028316, 86726.26471, 1000]
    - [expert_policy_rollouts, 3858.470539, 90862.81116, 1000]
    - [expert_policy_rollouts, 3637.071262, 87008.89595, 1000]
    - [expert_policy_rollouts, 3687.854104, 87479.80682, 1000]
    - [expert_policy_rollouts, 3774.110453, 89813.99972, 1000]
    - [expert_policy_rollouts, 3699.558544, 87549.48763, 1000]
    - [expert_policy_rollouts, 3708.009785, 88046.38195, 1000]
    - [expert_policy_rollouts, 3760.876695, 88891.76101, 1000]
    - [expert_policy_rollouts, 3767.214773, 90128.57903, 1000]
    - [expert_policy_rollouts, 3601.881348, 85587.26991, 1000]
    - [expert_policy_rollouts, 3795.898248, 89884.97727, 1000]
    - [expert_policy_rollouts, 3689.658693, 88329.95689, 1000]
    - [expert_policy_rollouts, 3686.942365, 87762.12392, 1000]
    - [expert_policy_rollouts, 3757.606124, 89486.01033, 1000]
    - [expert_policy_rollouts, 3746.069258, 89012.43843, 1000]
    - [expert_policy_rollouts, 3744.512177, 88924.71984, 1000]
    - [expert_policy_rollouts, 3755.935632, 89159.10297, 1000]
    - [expert_policy_rollouts, 3753.666212, 88745.60831, 1000]
    - [expert_policy_rollouts, 3716.267782, 88313.41914, 1000]
    - [expert_policy_rollouts, 3741.786174, 89519.46027, 1000]
    - [expert_policy_rollouts, 3841.243582, 90583.22234, 1000]
    - [expert_policy_rollouts, 3833.589847, 90600.13186, 1000]
    - [expert_policy_rollouts, 3820.585559, 90456.77311, 1000]
    - [expert_policy_rollouts, 3411.396208, 82542.28668, 1000]
    - [expert_policy_rollouts, 3763.269751, 89566.6517, 1000]
    - [expert_policy_rollouts, 3714.550589, 88678.96915, 1000]
    - [expert_policy_rollouts, 3747.198373, 89573.26236, 1000]
    - [expert_policy_rollouts, 3708.873252, 88590.26176, 1000]
    - [expert_policy_rollouts, 3838.745346, 90384.57489, 1000]
    - [expert_policy_rollouts, 3693.438366, 88307.68493, 1000]
    - [learner_rollouts, 4100.594147, 93876.31945, 1000]
    - [learner_rollouts, 4158.636635, 94664.01066, 1000]
    - [learner_rollouts, 4244.393114, 95991.61775, 1000]
    - [learner_rollouts, 4201.424869, 96130.38594, 1000]
    - [learner_rollouts, 4198.511259, 95644.87193, 1000]
    - [learner_rollouts, 4174.439465, 95457.04311, 1000]
    - [learner_rollouts, 4202.737746, 96082.30408, 1000]
    - [learner_rollouts, 4298.028966, 96997.34445, 1000]
    - [learner_rollouts, 4164.70679, 95096.8956, 1000]
    - [learner_rollouts, 4174.786818, 94932.18351, 1000]
    - [learner_rollouts, 4065.617495, 93751.59462, 1000]
    - [learner_rollouts, 4147.808548, 94880.32104, 1000]
    - [learner_rollouts, 4163.14053, 95036.96343, 1000]
    - [learner_rollouts, 4195.052235, 95242.347, 1000]
    - [learner_rollouts, 350.7045296, 45862.17931, 1000]
    - [learner_rollouts, 4126.757464, 94653.98344, 1000]
    - [learner_rollouts, 4135.622904, 94585.35904, 1000]
    - [learner_rollouts, 4152.849779, 94951.1989, 1000]
    - [learner_rollouts, 4193.19267, 95314.41966, 1000]
    - [learner_rollouts, 4178.49616, 95277.82924, 1000]
    - [learner_rollouts, 4170.510813, 94659.2757, 1000]
    - [learner_rollouts, 4254.103063, 96065.79247, 1000]
    - [learner_rollouts, 4215.468177, 95877.46013, 1000]
    - [learner_rollouts, 4090.508816, 93778.24011, 1000]
    - [learner_rollouts, 4198.441209, 96035.33555, 1000]
    - [learner_rollouts, 4131.002154, 95010.5333, 1000]
    - [learner_rollouts, 4174.421904, 94985.84317, 1000]
    - [learner_rollouts, 4150.687164, 94930.0587, 1000]
    - [learner_rollouts, 4175.854267, 95976.07171, 1000]
    - [learner_rollouts, 4096.01231, 93876.86378, 1000]
    - [learner_rollouts, 4114.643321, 94064.39332, 1000]
    - [learner_rollouts, 4202.788152, 96297.45626, 1000]
    - [learner_rollouts, 4176.695959, 94382.64319, 1000]
    - [learner_rollouts, 4043.867697, 92571.54697, 1000]
    - [learner_rollouts, 4080.835498, 94141.35463, 1000]
    - [learner_rollouts, 4193.075896, 95957.74074, 1000]
    - [learner_rollouts, 4070.36791, 93326.9757, 1000]
    - [learner_rollouts, 4167.003468, 94799.5641, 1000]
    - [learner_rollouts, 4136.981718, 94996.50778, 1000]
    - [learner_rollouts, 4108.606993, 94222.26792, 1000]
    - [learner_rollouts, 4167.22606, 94990.08234, 1000]
    - [learner_rollouts, 3931.998216, 90452.72605, 1000]
    - [learner_rollouts, 4079.092565, 93629.71416, 1000]
    - [learner_rollouts, 3953.047831, 90961.1157, 1000]
    - [learner_rollouts, 4074.012026, 94029.05913, 1000]
    - [learner_rollouts, 4273.554404, 96622.58439, 1000]
    - [learner_rollouts, 4044.835836, 93123.09845, 1000]
    - [learner_rollouts, 4148.078034, 94961.66484, 1000]
    - [learner_rollouts, 4202.709728, 95164.17261, 1000]
    - [learner_rollouts, 4194.145987, 95329.45286, 1000]
    - [learner_rollouts, 3969.797564, 91775.51588, 1000]
    - [learner_rollouts, 4163.924061, 95129.64482, 1000]
    - [learner_rollouts, 4104.717484, 93426.74449, 1000]
    - [learner_rollouts, 4113.78992, 94344.56369, 1000]
    - [learner_rollouts, 4020.256513, 92962.80511, 1000]
    - [learner_rollouts, 4029.304521, 93198.17183, 1000]
    - [learner_rollouts, 4146.077548, 95164.04753, 1000]
    - [learner_rollouts, 4125.636207, 95118.38436, 1000]
    - [learner_rollouts, 4123.226889, 94669.88438, 1000]
    - [learner_rollouts, 4234.975309, 95954.73329, 1000]
    - [learner_rollouts, 4146.968756, 95129.87209, 1000]
    - [learner_rollouts, 4198.97943, 95122.06007, 1000]
    - [learner_rollouts, 4068.391974, 93494.79238, 1000]
    - [learner_rollouts, 4233.27401, 95794.23562, 1000]
    - [learner_rollouts, 4078.863331, 93996.5619, 1000]
    - [learner_rollouts, 4247.466294, 96414.44079, 1000]
    - [learner_rollouts, 4063.559069, 94063.14696, 1000]
    - [learner_rollouts, 4089.429678, 93707.56258, 1000]
    - [learner_rollouts, 4192.848031, 95328.63604, 1000]
    - [learner_rollouts, 4188.174694, 95452.84059, 1000]
    - [learner_rollouts, 4004.067069, 91731.51414, 1000]
    - [learner_rollouts, 4210.143085, 96143.84426, 1000]
    - [learner_rollouts, 4142.152028, 94939.66524, 1000]
    - [learner_rollouts, 4127.640739, 94522.75031, 1000]
    - [learner_rollouts, 3959.771424, 91515.24403, 1000]
    - [learner_rollouts, 4217.801873, 95416.85021, 1000]
    - [learner_rollouts, 4204.788, 95907.44534, 1000]
    - [learner_rollouts, 4186.862101, 95023.07569, 1000]
    - [learner_rollouts, 4021.875208, 93388.00531, 1000]
    - [learner_rollouts, 4006.967855, 92982.51424, 1000]
    - [learner_rollouts, 4284.83315, 97131.64192, 1000]
    - [learner_rollouts, 4103.74305, 93738.61352, 1000]
    - [learner_rollouts, 4165.640162, 95355.86058, 1000]
    - [learner_rollouts, 4257.621355, 97428.91224, 1000]
    - [learner_rollouts, 4062.274034, 93340.47749, 1000]
    - [learner_rollouts, 4180.029435, 94941.59955, 1000]
    - [learner_rollouts, 4087.556631, 93187.5106, 1000]
    - [learner_rollouts, 4202.553566, 95693.75076, 1000]
    - [learner_rollouts, 4214.640327, 95496.28597, 1000]
    - [learner_rollouts, 4134.192095, 94242.94594, 1000]
    - [learner_rollouts, 3983.484788, 91598.35908, 1000]
    - [learner_rollouts, 4124.350797, 94111.4802, 1000]
    - [learner_rollouts, 4241.420258, 96473.72808, 1000]
    - [learner_rollouts, 4223.541031, 96762.42759, 1000]
    - [learner_rollouts, 4092.714213, 94768.92296, 1000]
    - [learner_rollouts, 4038.67753, 93337.61657, 1000]
    - [learner_rollouts, 4316.491725, 97292.33405, 1000]
    - [learner_rollouts, 4077.936855, 93752.50658, 1000]
    - [learner_rollouts, 3957.516683, 92000.06388, 1000]
    - [learner_rollouts, 4105.491296, 94650.23508, 1000]
wasserstein:
  w1: 0.5631344034
  w2: 0.607361421
  states_per_set: 1000
  expert_states_available: 49824
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does
  summary: does what the demos do (its base covers 1.09 x the demos' distance per episode (rootx_vel 4.36, the demos' 4.00); episodes 1000 steps, the demos' 996; largest gap front_right_knee 1.23 spreads)
  largest_gap: 1.225014854
  largest_gap_state: front_right_knee
  mean_gap: 0.3540009736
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
  speed: 4.3557423
  progress_ratio: 1.092411248
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [front_right_knee, 1.225014854, -1.451641992, -1.596991004, 0.1262698172]
    - [front_right_knee_vel, 0.780086885, -0.2864892972, -0.2870040372, 4.378749867]
    - [rooty, 0.7555931907, 0.08869977298, 0.008182152709, 0.1117766212]
    - [rootx_vel, 0.6877554296, 4.3557423, 4.001358172, 0.7161109509]
    - [front_left_knee, 0.5999221213, 0.02174308827, 0.1490091974, 0.2299737575]
    - [front_left_knee_vel, 0.5828974973, -0.2932460327, -0.06803064893, 5.287017502]
    - [rootz, 0.4128905124, -0.07583295539, -0.07966674557, 0.05765551543]
    - [front_left_hip_vel, 0.3150292621, 0.02329337188, -0.02603389985, 2.848229019]
    - [front_left_hip, 0.2959925866, 1.002137104, 0.9840625602, 0.08749643859]
    - [back_right_knee_vel, 0.291531979, 0.0477679526, -0.04832121613, 3.451819909]
    - [back_right_knee, 0.2265460895, 1.609643014, 1.590347893, 0.120322257]
    - [rooty_vel, 0.2089097708, -0.05363498226, -0.001107480123, 1.573917309]
    - [front_right_hip_vel, 0.1794797031, 0.389251288, 0.3921315623, 16.96584242]
    - [rootz_vel, 0.1714578144, 0.009891146079, -0.001450381495, 0.6696231545]
    - [back_right_hip, 0.1656475663, -0.804336801, -0.7706808378, 0.3733582851]
    - [front_right_hip, 0.1345353614, -0.01874918157, -0.1202723545, 0.8483132099]
    - [back_right_hip_vel, 0.1326135865, 0.1496688849, 0.07154378556, 9.008892214]
    - [back_left_hip, 0.1033990137, -0.2613475892, -0.2407364348, 0.7435825873]
    - [back_left_hip_vel, 0.07575239104, 0.08076565948, 0.1245223439, 17.21914665]
    - [back_left_knee, 0.05337918555, 1.041060569, 1.058535822, 0.6656317108]
    - [back_left_knee_vel, 0.03558564477, -0.351471626, -0.4226247623, 16.87916184]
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
wall_s: 168.6681578
evaluated_run:
  directory: run
  state: done
  completed_iterations: 75

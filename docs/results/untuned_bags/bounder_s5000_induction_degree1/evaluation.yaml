# treward evaluate --reward runs/bounder_s5000_L1/reward.yaml --policy runs/bounder_s5000_L1/policy.bin --bag bags/bounder_s5000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: bounder
task_file: examples/robots/bounder_description/config/bounder.yaml
ground_truth: true
reward_expression: 1.6*back_left_knee - 3.345*back_left_knee^2 - 0.5779*front_right_hip - 1.2*front_right_hip^2 - 6.948*front_right_hip*back_left_knee + 11.14*front_right_hip^2*back_left_knee - 6.874*back_left_knee^3 + 3.591*back_right_knee - 0.6405*front_right_hip*back_right_knee + 3.48*front_right_hip^2*back_right_knee + 7.428*back_right_knee^2 + 12.33*back_right_knee^3 + 117.3*rootx_vel - 11.44*front_right_knee
reward_parameters: 14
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
  policy_file: runs/bounder_s5000_L1/policy.bin
  pooled:
    episodes: 30
    return_mean: 3443.60162
    return_std: 1709.905919
    mean_x_velocity: 4.019792896
    mean_length: 1000
  std_of_seed_means: 183.501668
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3195.568942
        return_std: 1947.795917
        mean_x_velocity: 3.853733827
        mean_length: 1000
        returns: [4007.642038, 887.3865556, 4137.36451, 4120.084572, 4141.367667, 4224.197984, 4006.226411, 4222.650331, 4087.624087, -1878.854731]
        x_velocities: [4.34529869, 2.308401103, 4.47430543, 4.453262605, 4.469457615, 4.557540832, 4.338527182, 4.55957082, 4.466062936, 0.5649110561]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3501.518518
        return_std: 1840.428283
        mean_x_velocity: 4.051693849
        mean_length: 1000
        returns: [4176.911573, 4181.420738, 4107.648688, 4249.947239, 3830.89124, 4226.784858, 4135.354026, -2009.39263, 4042.095161, 4073.524284]
        x_velocities: [4.509165, 4.515608486, 4.440445943, 4.586299608, 4.165001953, 4.557127683, 4.473076549, 0.4875299408, 4.376494459, 4.406188867]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3633.717401
        return_std: 1220.340515
        mean_x_velocity: 4.153951011
        mean_length: 1000
        returns: [154.1293777, 3936.273755, 4182.05784, 4180.001041, 4187.211953, 4289.653911, 4231.477307, 4214.106691, 2925.797481, 4036.464655]
        x_velocities: [1.917527331, 4.268001988, 4.512185249, 4.512898583, 4.517332454, 4.62447281, 4.562558095, 4.546286407, 3.709155346, 4.369091844]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: data/policies/bounder_expert.bin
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
return_ratio: 0.9432131486
learned_return_gap: 1016.601089
correlation:
  pearson: 0.9971492965
  pearson_without_learner: 0.9970603212
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    learner_rollouts: 100
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3753.438867, 66837.45671, 1000]
    - [expert_policy_rollouts, 3741.245196, 66642.48213, 1000]
    - [expert_policy_rollouts, 3796.403653, 67449.81338, 1000]
    - [expert_policy_rollouts, 3628.736007, 65225.66477, 1000]
    - [expert_policy_rollouts, 3744.769974, 66754.26432, 1000]
    - [expert_policy_rollouts, 3789.616461, 67300.32118, 1000]
    - [expert_policy_rollouts, 3690.768454, 65930.51418, 1000]
    - [expert_policy_rollouts, 3756.534538, 66889.45445, 1000]
    - [expert_policy_rollouts, 3613.972319, 65016.0854, 1000]
    - [expert_policy_rollouts, 3755.74318, 66974.64974, 1000]
    - [expert_policy_rollouts, 3716.42568, 66224.48331, 1000]
    - [expert_policy_rollouts, 3718.106421, 66393.62344, 1000]
    - [expert_policy_rollouts, 3764.606204, 66916.52265, 1000]
    - [expert_policy_rollouts, 3740.885747, 66616.77852, 1000]
    - [expert_policy_rollouts, 3843.416859, 68154.10526, 1000]
    - [expert_policy_rollouts, 3756.666282, 66863.11192, 1000]
    - [expert_policy_rollouts, 3687.391492, 65848.1553, 1000]
    - [expert_policy_rollouts, 3800.829224, 67480.48363, 1000]
    - [expert_policy_rollouts, 3747.596568, 66659.34862, 1000]
    - [expert_policy_rollouts, 3794.476267, 67246.30553, 1000]
    - [expert_policy_rollouts, 3652.028316, 65283.64087, 1000]
    - [expert_policy_rollouts, 3858.470539, 68129.06568, 1000]
    - [expert_policy_rollouts, 3637.071262, 65221.66257, 1000]
    - [expert_policy_rollouts, 3687.854104, 65879.34626, 1000]
    - [expert_policy_rollouts, 3774.110453, 67100.36946, 1000]
    - [expert_policy_rollouts, 3699.558544, 66000.62678, 1000]
    - [expert_policy_rollouts, 3708.009785, 66198.54614, 1000]
    - [expert_policy_rollouts, 3760.876695, 66852.69985, 1000]
    - [expert_policy_rollouts, 3767.214773, 66969.16569, 1000]
    - [expert_policy_rollouts, 3601.881348, 64818.57004, 1000]
    - [expert_policy_rollouts, 3795.898248, 67280.09737, 1000]
    - [expert_policy_rollouts, 3689.658693, 66103.61744, 1000]
    - [expert_policy_rollouts, 3686.942365, 65897.46602, 1000]
    - [expert_policy_rollouts, 3757.606124, 66897.08241, 1000]
    - [expert_policy_rollouts, 3746.069258, 66692.87452, 1000]
    - [expert_policy_rollouts, 3744.512177, 66638.25951, 1000]
    - [expert_policy_rollouts, 3755.935632, 66880.08569, 1000]
    - [expert_policy_rollouts, 3753.666212, 66655.29539, 1000]
    - [expert_policy_rollouts, 3716.267782, 66268.90655, 1000]
    - [expert_policy_rollouts, 3741.786174, 66708.13493, 1000]
    - [expert_policy_rollouts, 3841.243582, 67865.50755, 1000]
    - [expert_policy_rollouts, 3833.589847, 67827.74401, 1000]
    - [expert_policy_rollouts, 3820.585559, 67568.97546, 1000]
    - [expert_policy_rollouts, 3411.396208, 62302.70514, 1000]
    - [expert_policy_rollouts, 3763.269751, 67050.49016, 1000]
    - [expert_policy_rollouts, 3714.550589, 66262.27659, 1000]
    - [expert_policy_rollouts, 3747.198373, 66831.21144, 1000]
    - [expert_policy_rollouts, 3708.873252, 66161.76666, 1000]
    - [expert_policy_rollouts, 3838.745346, 67952.74697, 1000]
    - [expert_policy_rollouts, 3693.438366, 66079.84408, 1000]
    - [learner_rollouts, 4199.27231, 71525.1227, 1000]
    - [learner_rollouts, 4045.62816, 69691.43087, 1000]
    - [learner_rollouts, 3943.695343, 68167.60718, 1000]
    - [learner_rollouts, 4187.869868, 71548.09321, 1000]
    - [learner_rollouts, 4013.75276, 69185.5317, 1000]
    - [learner_rollouts, 4225.384038, 71985.49833, 1000]
    - [learner_rollouts, 4079.965293, 70196.53348, 1000]
    - [learner_rollouts, 2761.43655, 58410.20353, 1000]
    - [learner_rollouts, 4341.376554, 73585.97517, 1000]
    - [learner_rollouts, 4189.007417, 71611.94998, 1000]
    - [learner_rollouts, 4204.217823, 71708.95944, 1000]
    - [learner_rollouts, 4228.958805, 72198.95403, 1000]
    - [learner_rollouts, 4067.142344, 70060.95771, 1000]
    - [learner_rollouts, 4131.187465, 70797.9086, 1000]
    - [learner_rollouts, 4047.202451, 69800.58081, 1000]
    - [learner_rollouts, 1022.825129, 44500.37926, 1000]
    - [learner_rollouts, 4147.875349, 71069.54868, 1000]
    - [learner_rollouts, 4287.496225, 72736.06499, 1000]
    - [learner_rollouts, 3797.283771, 66613.63904, 1000]
    - [learner_rollouts, 4088.971639, 70529.68529, 1000]
    - [learner_rollouts, 4298.6564, 72972.58346, 1000]
    - [learner_rollouts, 4182.586265, 71412.40666, 1000]
    - [learner_rollouts, 4172.828365, 71387.86816, 1000]
    - [learner_rollouts, 4003.272032, 69133.73028, 1000]
    - [learner_rollouts, -1427.72649, 25200.9888, 1000]
    - [learner_rollouts, 4212.70988, 71976.97002, 1000]
    - [learner_rollouts, 4013.533929, 69348.05458, 1000]
    - [learner_rollouts, 4192.001233, 71735.92273, 1000]
    - [learner_rollouts, 4277.406298, 72857.20342, 1000]
    - [learner_rollouts, 3967.419796, 68565.04662, 1000]
    - [learner_rollouts, 3884.717981, 69407.90841, 1000]
    - [learner_rollouts, 4108.327413, 70532.24101, 1000]
    - [learner_rollouts, 3678.323774, 64962.37473, 1000]
    - [learner_rollouts, 3847.822624, 67282.58427, 1000]
    - [learner_rollouts, 3849.066407, 67362.49797, 1000]
    - [learner_rollouts, 3967.495274, 68752.82148, 1000]
    - [learner_rollouts, 4082.308258, 70054.14658, 1000]
    - [learner_rollouts, 4294.224901, 72886.89533, 1000]
    - [learner_rollouts, 4077.65137, 70119.13856, 1000]
    - [learner_rollouts, 4158.172409, 71134.94733, 1000]
    - [learner_rollouts, 4196.996704, 71985.14118, 1000]
    - [learner_rollouts, 4221.781364, 71935.79547, 1000]
    - [learner_rollouts, 3979.241928, 69005.27203, 1000]
    - [learner_rollouts, 4315.948239, 73344.39852, 1000]
    - [learner_rollouts, 3945.660459, 68555.52816, 1000]
    - [learner_rollouts, 4065.17486, 70091.41376, 1000]
    - [learner_rollouts, 4288.091757, 72949.84446, 1000]
    - [learner_rollouts, 3384.618159, 65234.59214, 1000]
    - [learner_rollouts, -1589.072074, 21992.28083, 1000]
    - [learner_rollouts, 3991.640515, 69151.78605, 1000]
    - [learner_rollouts, 4264.430347, 72630.17175, 1000]
    - [learner_rollouts, 104.7961167, 37164.85792, 1000]
    - [learner_rollouts, 4318.225008, 73146.15727, 1000]
    - [learner_rollouts, 4206.265232, 71719.75696, 1000]
    - [learner_rollouts, -59.21385543, 36514.0667, 1000]
    - [learner_rollouts, 3884.690358, 67741.25053, 1000]
    - [learner_rollouts, 3981.790109, 68974.84495, 1000]
    - [learner_rollouts, 4066.681868, 69954.05973, 1000]
    - [learner_rollouts, 4143.466077, 71193.85319, 1000]
    - [learner_rollouts, 3757.061082, 66040.82861, 1000]
    - [learner_rollouts, 4214.199934, 72006.28275, 1000]
    - [learner_rollouts, -128.4801798, 35202.37771, 1000]
    - [learner_rollouts, 4068.163283, 70101.18933, 1000]
    - [learner_rollouts, 3457.627127, 61978.04016, 1000]
    - [learner_rollouts, 4194.509504, 71617.76135, 1000]
    - [learner_rollouts, 3898.527063, 67982.8565, 1000]
    - [learner_rollouts, 4035.674711, 69556.29052, 1000]
    - [learner_rollouts, 3882.076524, 67608.72175, 1000]
    - [learner_rollouts, 4111.306411, 70476.73507, 1000]
    - [learner_rollouts, 4169.631798, 71271.17682, 1000]
    - [learner_rollouts, 520.7216319, 41089.90505, 1000]
    - [learner_rollouts, 4037.414194, 69738.96812, 1000]
    - [learner_rollouts, 4191.393938, 71537.57416, 1000]
    - [learner_rollouts, -708.8277886, 30159.34969, 1000]
    - [learner_rollouts, 4102.118743, 70300.68712, 1000]
    - [learner_rollouts, 4014.492809, 69215.96421, 1000]
    - [learner_rollouts, 4317.428313, 73203.37786, 1000]
    - [learner_rollouts, 4360.342758, 73791.66462, 1000]
    - [learner_rollouts, 3934.631165, 68054.59498, 1000]
    - [learner_rollouts, 4203.326829, 71870.15974, 1000]
    - [learner_rollouts, 4181.692031, 71653.59304, 1000]
    - [learner_rollouts, 3992.773505, 68950.37695, 1000]
    - [learner_rollouts, 3965.319795, 68302.89455, 1000]
    - [learner_rollouts, 4201.927955, 71691.41789, 1000]
    - [learner_rollouts, 4233.760124, 72334.03499, 1000]
    - [learner_rollouts, 4177.592798, 71713.77826, 1000]
    - [learner_rollouts, 4169.309921, 71072.88535, 1000]
    - [learner_rollouts, 4156.513502, 71249.52895, 1000]
    - [learner_rollouts, 4361.200822, 73848.18955, 1000]
    - [learner_rollouts, 4050.996049, 69897.13295, 1000]
    - [learner_rollouts, 774.6287742, 43089.7939, 1000]
    - [learner_rollouts, 4107.375539, 70482.1354, 1000]
    - [learner_rollouts, 4345.201691, 73550.8345, 1000]
    - [learner_rollouts, 4154.411537, 71056.52923, 1000]
    - [learner_rollouts, 3951.261212, 68166.72709, 1000]
    - [learner_rollouts, 4256.83482, 72392.08442, 1000]
    - [learner_rollouts, 4013.271739, 69212.21654, 1000]
    - [learner_rollouts, -1112.643155, 26220.38778, 1000]
    - [learner_rollouts, 4382.5662, 74053.92339, 1000]
    - [learner_rollouts, -2065.569303, 17887.16666, 1000]
wasserstein:
  w1: 0.8358542275
  w2: 0.9032790982
  states_per_set: 1000
  expert_states_available: 49824
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does
  summary: "does what the demos do (its base covers 1.01 x the demos' distance per episode (rootx_vel 4.01, the demos' 4.00); episodes 1000 steps, the demos' 996; largest gap rooty 3.39 spreads, beyond 2.00: it moves otherwise than the demos; next back_right_hip 2.07, rootz 1.38)"
  largest_gap: 3.387873602
  largest_gap_state: rooty
  mean_gap: 0.7861770102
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
  speed: 4.009829085
  progress_ratio: 1.005656922
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rooty, 3.387873602, -0.3481922793, 0.008182152709, 0.1117766212]
    - [back_right_hip, 2.072679191, -0.01541702477, -0.7706808378, 0.3733582851]
    - [rootz, 1.378678219, -0.0661236693, -0.07966674557, 0.05765551543]
    - [front_right_knee, 1.200428696, -1.453220745, -1.596991004, 0.1262698172]
    - [front_left_knee_vel, 1.048681792, -0.1297600379, -0.06803064893, 5.287017502]
    - [rootx_vel, 1.013530611, 4.009829085, 4.001358172, 0.7161109509]
    - [front_left_knee, 0.9771013203, -0.05962745887, 0.1490091974, 0.2299737575]
    - [back_right_hip_vel, 0.969942439, -0.1624222086, 0.07154378556, 9.008892214]
    - [front_left_hip, 0.8016953277, 0.9256760838, 0.9840625602, 0.08749643859]
    - [front_right_knee_vel, 0.6439611993, -0.2299509901, -0.2870040372, 4.378749867]
    - [front_left_hip_vel, 0.6048345047, -0.04461151828, -0.02603389985, 2.848229019]
    - [rooty_vel, 0.5076744397, -0.04329895088, -0.001107480123, 1.573917309]
    - [back_right_knee, 0.4172176128, 1.550099627, 1.590347893, 0.120322257]
    - [back_right_knee_vel, 0.3964073805, -0.07694602167, -0.04832121613, 3.451819909]
    - [front_right_hip, 0.2599273581, 0.09875221146, -0.1202723545, 0.8483132099]
    - [back_left_hip, 0.2371209843, -0.06464072649, -0.2407364348, 0.7435825873]
    - [back_left_knee, 0.2010392166, 0.9277420043, 1.058535822, 0.6656317108]
    - [rootz_vel, 0.1387808905, 0.0009228505051, -0.001450381495, 0.6696231545]
    - [front_right_hip_vel, 0.1068682491, -0.05777503861, 0.3921315623, 16.96584242]
    - [back_left_hip_vel, 0.07348248076, 0.1608381189, 0.1245223439, 17.21914665]
    - [back_left_knee_vel, 0.07179170014, -0.3799296935, -0.4226247623, 16.87916184]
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
wall_s: 12.81823005
evaluated_run:
  directory: runs/bounder_s5000_L1
  state: done
  completed_iterations: 75

# treward evaluate --reward /root/.ros/treward/sweep/bounder_seeds/bounder/proposed/seed_1/run/reward.yaml --policy /root/.ros/treward/sweep/bounder_seeds/bounder/proposed/seed_1/run/policy.bin --bag bags/bounder_s5000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: bounder
task_file: examples/robots/bounder_description/config/bounder.yaml
ground_truth: true
reward_expression: -5.27*back_left_knee - 12.21*back_left_knee^2 + 2.859*front_right_hip - 4.87*front_right_hip^2 + 0.3109*front_right_hip*back_left_knee - 12.49*front_right_hip^2*back_left_knee - 19.49*back_left_knee^3 + 0.9604*back_right_knee + 5.506*front_right_hip*back_right_knee - 5.143*front_right_hip^2*back_right_knee + 0.7285*back_right_knee^2 - 0.1495*back_right_knee^3 + 107.6*rootx_vel + 3.163*front_left_knee - 62.97*back_right_hip*rootx_vel + 41.77*back_left_knee*rootx_vel - 281.2*rootz*rootx_vel^2 - 40.12*back_left_knee*back_right_hip*rootx_vel + 52.28*front_left_knee*rootx_vel + 51.04*back_right_hip^2*rootx_vel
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
  policy_file: /root/.ros/treward/sweep/bounder_seeds/bounder/proposed/seed_1/run/policy.bin
  pooled:
    episodes: 30
    return_mean: 3081.865788
    return_std: 938.6157247
    mean_x_velocity: 3.471526926
    mean_length: 1000
  std_of_seed_means: 223.4826206
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2771.778531
        return_std: 1555.799449
        mean_x_velocity: 3.283966139
        mean_length: 1000
        returns: [-1894.022625, 3260.991885, 3293.012247, 3330.876322, 3250.23179, 3306.785842, 3226.680511, 3354.843581, 3338.51947, 3249.866284]
        x_velocities: [0.4077327197, 3.574648138, 3.606916976, 3.645189461, 3.563635086, 3.619648255, 3.540200435, 3.668116917, 3.652527985, 3.561045417]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3183.9836
        return_std: 265.9467668
        mean_x_velocity: 3.52790257
        mean_length: 1000
        returns: [3335.395693, 3044.858945, 3416.138051, 3110.37889, 3243.126771, 3269.707919, 3285.341039, 2452.496357, 3335.851948, 3346.540385]
        x_velocities: [3.648055313, 3.357450318, 3.730136518, 3.422920396, 3.55621787, 3.581561276, 3.597480351, 3.075586477, 3.649072811, 3.660544368]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3289.835234
        return_std: 43.87917833
        mean_x_velocity: 3.602712068
        mean_length: 1000
        returns: [3312.981102, 3276.934571, 3302.374703, 3376.04177, 3203.749226, 3248.770351, 3313.614113, 3308.975841, 3259.74358, 3295.167085]
        x_velocities: [3.625932348, 3.590014255, 3.616467986, 3.688935258, 3.51610288, 3.561772755, 3.625933354, 3.62175331, 3.573147671, 3.607060862]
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
return_ratio: 0.8441325839
learned_return_gap: 8509.264264
correlation:
  pearson: 0.9831509101
  pearson_without_learner: 0.976880266
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    learner_rollouts: 100
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3753.438867, 74890.39027, 1000]
    - [expert_policy_rollouts, 3741.245196, 74632.13909, 1000]
    - [expert_policy_rollouts, 3796.403653, 76084.51083, 1000]
    - [expert_policy_rollouts, 3628.736007, 72585.89481, 1000]
    - [expert_policy_rollouts, 3744.769974, 74583.63549, 1000]
    - [expert_policy_rollouts, 3789.616461, 75784.96613, 1000]
    - [expert_policy_rollouts, 3690.768454, 73443.98421, 1000]
    - [expert_policy_rollouts, 3756.534538, 75178.06663, 1000]
    - [expert_policy_rollouts, 3613.972319, 72229.20058, 1000]
    - [expert_policy_rollouts, 3755.74318, 75016.94458, 1000]
    - [expert_policy_rollouts, 3716.42568, 74035.4628, 1000]
    - [expert_policy_rollouts, 3718.106421, 74604.45702, 1000]
    - [expert_policy_rollouts, 3764.606204, 75396.1203, 1000]
    - [expert_policy_rollouts, 3740.885747, 74731.60928, 1000]
    - [expert_policy_rollouts, 3843.416859, 77831.77004, 1000]
    - [expert_policy_rollouts, 3756.666282, 75143.57138, 1000]
    - [expert_policy_rollouts, 3687.391492, 73059.76128, 1000]
    - [expert_policy_rollouts, 3800.829224, 75987.04498, 1000]
    - [expert_policy_rollouts, 3747.596568, 74657.72697, 1000]
    - [expert_policy_rollouts, 3794.476267, 75553.66134, 1000]
    - [expert_policy_rollouts, 3652.028316, 72588.24572, 1000]
    - [expert_policy_rollouts, 3858.470539, 76862.60463, 1000]
    - [expert_policy_rollouts, 3637.071262, 72418.01882, 1000]
    - [expert_policy_rollouts, 3687.854104, 72926.7511, 1000]
    - [expert_policy_rollouts, 3774.110453, 75621.67435, 1000]
    - [expert_policy_rollouts, 3699.558544, 73210.00499, 1000]
    - [expert_policy_rollouts, 3708.009785, 73293.3059, 1000]
    - [expert_policy_rollouts, 3760.876695, 74689.55212, 1000]
    - [expert_policy_rollouts, 3767.214773, 76117.22255, 1000]
    - [expert_policy_rollouts, 3601.881348, 70899.55672, 1000]
    - [expert_policy_rollouts, 3795.898248, 75831.35751, 1000]
    - [expert_policy_rollouts, 3689.658693, 73431.03149, 1000]
    - [expert_policy_rollouts, 3686.942365, 73434.65566, 1000]
    - [expert_policy_rollouts, 3757.606124, 75258.62893, 1000]
    - [expert_policy_rollouts, 3746.069258, 75082.14847, 1000]
    - [expert_policy_rollouts, 3744.512177, 74686.45925, 1000]
    - [expert_policy_rollouts, 3755.935632, 75119.97217, 1000]
    - [expert_policy_rollouts, 3753.666212, 74922.43199, 1000]
    - [expert_policy_rollouts, 3716.267782, 73929.14109, 1000]
    - [expert_policy_rollouts, 3741.786174, 75068.58137, 1000]
    - [expert_policy_rollouts, 3841.243582, 76442.98929, 1000]
    - [expert_policy_rollouts, 3833.589847, 76249.59772, 1000]
    - [expert_policy_rollouts, 3820.585559, 76745.98277, 1000]
    - [expert_policy_rollouts, 3411.396208, 67808.67587, 1000]
    - [expert_policy_rollouts, 3763.269751, 75308.0397, 1000]
    - [expert_policy_rollouts, 3714.550589, 74479.37581, 1000]
    - [expert_policy_rollouts, 3747.198373, 75423.95837, 1000]
    - [expert_policy_rollouts, 3708.873252, 74146.68614, 1000]
    - [expert_policy_rollouts, 3838.745346, 76443.22223, 1000]
    - [expert_policy_rollouts, 3693.438366, 73896.10187, 1000]
    - [learner_rollouts, 3316.735168, 68061.6713, 1000]
    - [learner_rollouts, 3328.783061, 68335.38587, 1000]
    - [learner_rollouts, -694.9448901, 22142.38948, 1000]
    - [learner_rollouts, 3142.583052, 64512.04566, 1000]
    - [learner_rollouts, 3111.588304, 63879.17603, 1000]
    - [learner_rollouts, 3247.863746, 66441.58139, 1000]
    - [learner_rollouts, 3057.934564, 63056.46192, 1000]
    - [learner_rollouts, 3335.420434, 69129.30066, 1000]
    - [learner_rollouts, 3283.341351, 67825.71574, 1000]
    - [learner_rollouts, 3289.696562, 67510.22979, 1000]
    - [learner_rollouts, 2964.859314, 61045.40729, 1000]
    - [learner_rollouts, -682.9080404, 22506.16407, 1000]
    - [learner_rollouts, 3279.90854, 67344.4574, 1000]
    - [learner_rollouts, 3313.375171, 68147.09557, 1000]
    - [learner_rollouts, 3200.29186, 65420.46884, 1000]
    - [learner_rollouts, 3229.26793, 65672.22137, 1000]
    - [learner_rollouts, 3411.02772, 70366.81686, 1000]
    - [learner_rollouts, 3258.722792, 66666.42755, 1000]
    - [learner_rollouts, 3232.596197, 66082.24672, 1000]
    - [learner_rollouts, 3445.347647, 70811.44455, 1000]
    - [learner_rollouts, 3334.208052, 67781.10835, 1000]
    - [learner_rollouts, 3252.491782, 66553.362, 1000]
    - [learner_rollouts, 3344.128688, 68897.55035, 1000]
    - [learner_rollouts, 3106.528255, 63931.78554, 1000]
    - [learner_rollouts, 3164.900429, 64992.54054, 1000]
    - [learner_rollouts, 3217.426316, 66237.78544, 1000]
    - [learner_rollouts, 3198.607156, 66193.39226, 1000]
    - [learner_rollouts, 3301.292246, 67993.40773, 1000]
    - [learner_rollouts, -1883.573871, 9483.510591, 1000]
    - [learner_rollouts, 3262.875376, 67401.59401, 1000]
    - [learner_rollouts, 3272.526364, 67166.16295, 1000]
    - [learner_rollouts, 3254.249455, 66370.43371, 1000]
    - [learner_rollouts, 3312.570166, 68085.15082, 1000]
    - [learner_rollouts, 3281.186005, 67709.6094, 1000]
    - [learner_rollouts, 3267.659785, 66634.0602, 1000]
    - [learner_rollouts, 3264.303146, 67129.65274, 1000]
    - [learner_rollouts, 3343.594072, 68578.35241, 1000]
    - [learner_rollouts, 3280.883755, 67358.92726, 1000]
    - [learner_rollouts, 3212.672433, 65550.4696, 1000]
    - [learner_rollouts, 3032.465536, 62216.18532, 1000]
    - [learner_rollouts, 3278.887669, 67500.12619, 1000]
    - [learner_rollouts, 3312.151024, 67990.83906, 1000]
    - [learner_rollouts, 405.9837474, 13804.34191, 1000]
    - [learner_rollouts, 3360.959445, 68927.64101, 1000]
    - [learner_rollouts, 3180.949712, 65078.3791, 1000]
    - [learner_rollouts, 3397.236282, 70173.49607, 1000]
    - [learner_rollouts, 3362.415569, 69434.04562, 1000]
    - [learner_rollouts, 3040.956429, 62615.77004, 1000]
    - [learner_rollouts, 3242.379928, 66316.58837, 1000]
    - [learner_rollouts, 3356.538482, 69555.42147, 1000]
    - [learner_rollouts, 3346.48966, 68841.0276, 1000]
    - [learner_rollouts, 3307.503609, 67727.81814, 1000]
    - [learner_rollouts, 3189.423735, 65193.12647, 1000]
    - [learner_rollouts, 3226.648205, 66292.82577, 1000]
    - [learner_rollouts, 3348.009228, 68761.16343, 1000]
    - [learner_rollouts, 3239.202811, 66498.85199, 1000]
    - [learner_rollouts, -1539.446965, 13304.14486, 1000]
    - [learner_rollouts, 1991.787296, 52058.87382, 1000]
    - [learner_rollouts, 3377.480032, 69589.05467, 1000]
    - [learner_rollouts, 3209.825356, 65579.95062, 1000]
    - [learner_rollouts, 3214.119493, 65649.91205, 1000]
    - [learner_rollouts, 3410.628385, 69846.45921, 1000]
    - [learner_rollouts, 3296.837435, 68067.65389, 1000]
    - [learner_rollouts, 3325.868069, 68387.3492, 1000]
    - [learner_rollouts, 3304.936763, 68075.06437, 1000]
    - [learner_rollouts, 3328.281438, 68102.99571, 1000]
    - [learner_rollouts, 3168.513127, 64487.81825, 1000]
    - [learner_rollouts, 3261.565167, 67051.4577, 1000]
    - [learner_rollouts, 3330.198255, 68471.24406, 1000]
    - [learner_rollouts, 3315.536339, 68365.18306, 1000]
    - [learner_rollouts, 3285.007439, 67855.50438, 1000]
    - [learner_rollouts, 3332.417236, 68435.03401, 1000]
    - [learner_rollouts, 3378.529512, 69333.78993, 1000]
    - [learner_rollouts, 3392.304258, 69374.85695, 1000]
    - [learner_rollouts, 3303.703573, 67027.55806, 1000]
    - [learner_rollouts, 3106.814072, 64138.94387, 1000]
    - [learner_rollouts, 3243.557395, 66265.41417, 1000]
    - [learner_rollouts, 3288.73466, 67545.85854, 1000]
    - [learner_rollouts, 3274.919958, 67050.07739, 1000]
    - [learner_rollouts, 3382.823072, 69918.27036, 1000]
    - [learner_rollouts, 3155.441306, 65080.45394, 1000]
    - [learner_rollouts, 3282.795132, 67628.85294, 1000]
    - [learner_rollouts, 3249.996371, 66666.67257, 1000]
    - [learner_rollouts, -711.484315, 21965.10138, 1000]
    - [learner_rollouts, 3274.629935, 67293.17263, 1000]
    - [learner_rollouts, 3306.090122, 67884.37072, 1000]
    - [learner_rollouts, 2925.116027, 63073.33952, 1000]
    - [learner_rollouts, 3221.214731, 66003.4094, 1000]
    - [learner_rollouts, 3304.261793, 67907.44825, 1000]
    - [learner_rollouts, 3266.357884, 67010.65473, 1000]
    - [learner_rollouts, 1093.55441, 42067.89663, 1000]
    - [learner_rollouts, 3242.07701, 66614.52716, 1000]
    - [learner_rollouts, 3191.990206, 65857.4617, 1000]
    - [learner_rollouts, 3282.591462, 67420.53281, 1000]
    - [learner_rollouts, 3164.966814, 64634.15675, 1000]
    - [learner_rollouts, 3304.066998, 67848.28058, 1000]
    - [learner_rollouts, 3302.038416, 67694.70736, 1000]
    - [learner_rollouts, 3221.436279, 66930.5543, 1000]
    - [learner_rollouts, 3189.094321, 65141.62462, 1000]
    - [learner_rollouts, 2566.388738, 53521.03244, 1000]
wasserstein:
  w1: 0.5050304859
  w2: 0.6216365534
  states_per_set: 1000
  expert_states_available: 49824
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does
  summary: does what the demos do (its base covers 0.87 x the demos' distance per episode (rootx_vel 3.47, the demos' 4.00); episodes 1000 steps, the demos' 996; largest gap front_right_knee 1.15 spreads)
  largest_gap: 1.149686071
  largest_gap_state: front_right_knee
  mean_gap: 0.3709410595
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
  speed: 3.474586828
  progress_ratio: 0.87141926
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [front_right_knee, 1.149686071, -1.453065809, -1.596991004, 0.1262698172]
    - [rooty, 0.9885398108, 0.1095944989, 0.008182152709, 0.1117766212]
    - [front_left_hip, 0.7950866294, 0.9359509661, 0.9840625602, 0.08749643859]
    - [rootx_vel, 0.7356001793, 3.474586828, 4.001358172, 0.7161109509]
    - [front_left_knee_vel, 0.4132822028, -0.1090326964, -0.06803064893, 5.287017502]
    - [back_left_knee, 0.358257998, 1.289862827, 1.058535822, 0.6656317108]
    - [back_left_hip, 0.3571847475, -0.5046534441, -0.2407364348, 0.7435825873]
    - [rootz, 0.3209418904, -0.08624461676, -0.07966674557, 0.05765551543]
    - [back_right_hip, 0.3165056934, -0.8381569494, -0.7706808378, 0.3733582851]
    - [front_left_hip_vel, 0.2978326217, 0.008746703407, -0.02603389985, 2.848229019]
    - [back_right_hip_vel, 0.2623805794, -0.06607680777, 0.07154378556, 9.008892214]
    - [back_right_knee_vel, 0.2573013597, 0.0339795794, -0.04832121613, 3.451819909]
    - [front_left_knee, 0.2507938163, 0.1206878947, 0.1490091974, 0.2299737575]
    - [back_left_knee_vel, 0.2396313167, -0.3217911239, -0.4226247623, 16.87916184]
    - [front_right_knee_vel, 0.2131564554, 0.01829274114, -0.2870040372, 4.378749867]
    - [back_left_hip_vel, 0.198724305, 0.2868696806, 0.1245223439, 17.21914665]
    - [back_right_knee, 0.1873780594, 1.605638156, 1.590347893, 0.120322257]
    - [rooty_vel, 0.150656805, 0.001487493538, -0.001107480123, 1.573917309]
    - [front_right_hip, 0.1375373909, -0.2309765237, -0.1202723545, 0.8483132099]
    - [front_right_hip_vel, 0.09001142713, 0.09826914299, 0.3921315623, 16.96584242]
    - [rootz_vel, 0.0692728907, 0.0006863490656, -0.001450381495, 0.6696231545]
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
wall_s: 12.71271171
evaluated_run:
  directory: /root/.ros/treward/sweep/bounder_seeds/bounder/proposed/seed_1/run
  state: done
  completed_iterations: 75

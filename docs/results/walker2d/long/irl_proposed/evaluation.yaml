# treward evaluate --reward runs/walker2d_1m_s0/reward.yaml --policy runs/walker2d_1m_s0/policy.bin --bag walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 224.7*rootx_vel + 4.514*rootz_vel - 2.802*rooty_vel + 73.3*rootx_vel*rootz_vel - 5.715*rootx_vel*rooty_vel + 130.5*rootz_vel*rooty_vel + 717.1*rootx_vel*rootz_vel*rooty_vel - 11.88*foot_left_joint - 187.4*foot_left_joint*rootx_vel + 141.8*rootz - 2.889*thigh_joint_vel + 6.438*foot_left_joint_vel - 6.229*rootz*thigh_joint_vel + 18.67*rootz*foot_left_joint_vel - 23.08*thigh_joint_vel*foot_left_joint_vel - 64.16*rootz*thigh_joint_vel*foot_left_joint_vel
reward_parameters: 16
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
  policy_file: runs/walker2d_1m_s0/policy.bin
  pooled:
    episodes: 30
    return_mean: 3113.358386
    return_std: 857.3466512
    mean_x_velocity: 2.234444681
    mean_length: 928.8333333
  std_of_seed_means: 128.2412465
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3094.158754
        return_std: 992.8504015
        mean_x_velocity: 2.223742801
        mean_length: 909.5
        returns: [3410.081655, 3511.280975, 3427.722514, 3473.294091, 133.4207438, 3231.667048, 3236.391798, 3419.469957, 3505.653342, 3592.605416]
        x_velocities: [2.412466874, 2.513634092, 2.430133021, 2.47558453, 0.4077650989, 2.234090295, 2.238865056, 2.421812618, 2.507998062, 2.595078359]
        lengths: [1000, 1000, 1000, 1000, 95, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3279.138407
        return_std: 344.9503201
        mean_x_velocity: 2.281585891
        mean_length: 1000
        returns: [3246.115874, 2274.350521, 3396.677383, 3481.260983, 3494.357776, 3383.708105, 3464.755212, 3403.279151, 3405.613748, 3241.26532]
        x_velocities: [2.248499945, 1.277142035, 2.39900179, 2.483670297, 2.496734846, 2.386014226, 2.467224943, 2.405732624, 2.408057418, 2.243780785]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2966.777997
        return_std: 1025.207172
        mean_x_velocity: 2.198005351
        mean_length: 877
        returns: [3575.544725, 3534.037686, 194.3498791, 3550.615472, 3367.811978, 3255.460473, 3387.845232, 3488.288521, 3329.751693, 1984.074309]
        x_velocities: [2.577836882, 2.536469056, 0.2101423095, 2.553106098, 2.370261526, 2.257937071, 2.390275853, 2.490681947, 2.332217678, 2.261125092]
        lengths: [1000, 1000, 161, 1000, 1000, 1000, 1000, 1000, 1000, 609]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/walker2d_expert.bin
  pooled:
    episodes: 30
    return_mean: 4018.965444
    return_std: 29.67589132
    mean_x_velocity: 3.021855501
    mean_length: 1000
  std_of_seed_means: 2.556188331
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 4015.359786
        return_std: 25.6836677
        mean_x_velocity: 3.018262418
        mean_length: 1000
        returns: [3987.47126, 4066.244943, 4041.590489, 3977.083053, 4013.603465, 4022.434405, 3992.68951, 4010.386398, 4006.559637, 4035.534702]
        x_velocities: [2.990417399, 3.069207181, 3.044540409, 2.979953926, 3.016476371, 3.025299582, 2.995547691, 3.013286608, 3.009426591, 3.038468418]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 4020.993157
        return_std: 36.57201999
        mean_x_velocity: 3.023882717
        mean_length: 1000
        returns: [4053.49653, 3976.779191, 4044.868042, 3960.278907, 4008.556866, 3971.220111, 4033.066271, 4046.650383, 4055.947632, 4059.067637]
        x_velocities: [3.0564147, 2.979680217, 3.047797179, 2.963124069, 3.011431683, 2.974087854, 3.0359325, 3.049577959, 3.058841072, 3.061939935]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 4020.543388
        return_std: 25.00419659
        mean_x_velocity: 3.023421369
        mean_length: 1000
        returns: [3970.152458, 3984.547812, 4028.354937, 4045.898369, 4034.762471, 4046.680264, 4042.39284, 4025.586934, 4024.175851, 4002.881947]
        x_velocities: [2.973001874, 2.987491797, 3.031198921, 3.048779041, 3.037637975, 3.049566835, 3.045277399, 3.028456135, 3.027026798, 3.00577691]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 150
  return_mean: 3757.410198
  return_std: 795.5161356
expert_reference: expert_demos
expert_return: 3757.410198
return_ratio: 0.8285915623
correlation:
  pearson: 0.9923597455
  pearson_without_learner: 0.9931852997
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4045.953301, 137365.7489, 1000]
    - [expert_policy_rollouts, 4054.00865, 137233.0029, 1000]
    - [expert_policy_rollouts, 4031.742455, 136983.6163, 1000]
    - [expert_policy_rollouts, 3981.842313, 136150.126, 1000]
    - [expert_policy_rollouts, 4060.853041, 137270.3924, 1000]
    - [expert_policy_rollouts, 4005.333509, 136200.3098, 1000]
    - [expert_policy_rollouts, 4013.907606, 136865.885, 1000]
    - [expert_policy_rollouts, 4009.013985, 136176.8831, 1000]
    - [expert_policy_rollouts, 3982.798999, 135934.8554, 1000]
    - [expert_policy_rollouts, 4055.262598, 137025.9906, 1000]
    - [expert_policy_rollouts, 3985.191959, 136233.0677, 1000]
    - [expert_policy_rollouts, 4043.207141, 137057.9051, 1000]
    - [expert_policy_rollouts, 4062.52528, 137781.49, 1000]
    - [expert_policy_rollouts, 3950.224562, 136341.7534, 1000]
    - [expert_policy_rollouts, 4037.345345, 136664.8507, 1000]
    - [expert_policy_rollouts, 4018.180779, 136830.0983, 1000]
    - [expert_policy_rollouts, 4014.791634, 136300.9047, 1000]
    - [expert_policy_rollouts, 4035.018343, 136868.8062, 1000]
    - [expert_policy_rollouts, 3979.93844, 135969.5512, 1000]
    - [expert_policy_rollouts, 4045.03225, 137235.2707, 1000]
    - [expert_policy_rollouts, 3966.000724, 136105.0994, 1000]
    - [expert_policy_rollouts, 4036.632032, 136960.759, 1000]
    - [expert_policy_rollouts, 3928.970546, 132721.7932, 1000]
    - [expert_policy_rollouts, 3986.854434, 135909.4914, 1000]
    - [expert_policy_rollouts, 4007.5295, 136303.5409, 1000]
    - [expert_policy_rollouts, 4011.67417, 136400.3727, 1000]
    - [expert_policy_rollouts, 4032.77533, 137146.061, 1000]
    - [expert_policy_rollouts, 4029.833154, 136719.6763, 1000]
    - [expert_policy_rollouts, 3997.023582, 135988.6334, 1000]
    - [expert_policy_rollouts, 4019.279167, 136776.8941, 1000]
    - [expert_policy_rollouts, 4073.99987, 136822.2078, 1000]
    - [expert_policy_rollouts, 4022.617079, 136748.8314, 1000]
    - [expert_policy_rollouts, 4039.039212, 137402.8966, 1000]
    - [expert_policy_rollouts, 4024.1192, 136608.5535, 1000]
    - [expert_policy_rollouts, 4020.283574, 136924.2573, 1000]
    - [expert_policy_rollouts, 4019.665821, 136114.0133, 1000]
    - [expert_policy_rollouts, 4069.395052, 137199.6424, 1000]
    - [expert_policy_rollouts, 4049.513388, 136480.9702, 1000]
    - [expert_policy_rollouts, 4007.130887, 136517.12, 1000]
    - [expert_policy_rollouts, 4050.929445, 137001.3103, 1000]
    - [expert_policy_rollouts, 3980.533818, 135458.2874, 1000]
    - [expert_policy_rollouts, 4011.048945, 136268.3511, 1000]
    - [expert_policy_rollouts, 4000.481475, 136341.8322, 1000]
    - [expert_policy_rollouts, 4034.727519, 137197.952, 1000]
    - [expert_policy_rollouts, 4034.055701, 137224.5136, 1000]
    - [expert_policy_rollouts, 3985.88706, 135997.0715, 1000]
    - [expert_policy_rollouts, 4020.685043, 137089.0715, 1000]
    - [expert_policy_rollouts, 3856.45903, 130360.2653, 1000]
    - [expert_policy_rollouts, 4040.762838, 136487.6852, 1000]
    - [expert_policy_rollouts, 4032.593845, 136961.2777, 1000]
    - [non_expert_demos, 1120.359104, 46103.74357, 1000]
    - [non_expert_demos, 278.0873761, 35291.51324, 1000]
    - [non_expert_demos, 943.4826739, 51173.42664, 1000]
    - [non_expert_demos, 1664.709049, 58965.73452, 1000]
    - [non_expert_demos, 904.8202862, 34608.90504, 1000]
    - [non_expert_demos, 703.5976451, 31868.14462, 1000]
    - [non_expert_demos, 57.64397279, 21554.88286, 1000]
    - [non_expert_demos, 1178.809541, 57107.33863, 1000]
    - [non_expert_demos, 983.7467352, 48764.78967, 1000]
    - [non_expert_demos, 159.695959, 31641.28559, 1000]
    - [non_expert_demos, 854.2715026, 44008.95729, 1000]
    - [non_expert_demos, 1263.081185, 52033.46501, 1000]
    - [non_expert_demos, 790.5053699, 36223.03302, 1000]
    - [non_expert_demos, 864.2927702, 31913.448, 1000]
    - [non_expert_demos, 680.0138701, 30075.2266, 1000]
    - [non_expert_demos, 1306.722745, 54127.06068, 1000]
    - [non_expert_demos, 831.3384096, 42986.308, 1000]
    - [non_expert_demos, 1011.817843, 40214.19339, 1000]
    - [non_expert_demos, 976.5769086, 36147.86979, 1000]
    - [non_expert_demos, 1313.924461, 55864.83317, 1000]
    - [non_expert_demos, 950.5543833, 43778.04176, 1000]
    - [non_expert_demos, 886.2406551, 52276.10065, 1000]
    - [non_expert_demos, 909.4759795, 44831.18625, 1000]
    - [non_expert_demos, 694.931311, 36124.99017, 1000]
    - [non_expert_demos, 1028.806988, 41793.2519, 1000]
    - [non_expert_demos, 1031.115207, 63812.80155, 1000]
    - [non_expert_demos, 875.0306982, 32584.36961, 1000]
    - [non_expert_demos, 887.1259189, 34882.5462, 1000]
    - [non_expert_demos, 1163.803653, 43263.31359, 1000]
    - [non_expert_demos, 883.1051273, 42366.64903, 1000]
    - [non_expert_demos, 804.2867271, 32967.07572, 1000]
    - [non_expert_demos, 522.3901396, 40533.66314, 1000]
    - [non_expert_demos, 228.4655711, 37152.5943, 1000]
    - [non_expert_demos, 83.27403145, 34877.20804, 1000]
    - [non_expert_demos, 183.4977151, 32045.22427, 1000]
    - [non_expert_demos, 865.8041401, 35022.93541, 1000]
    - [non_expert_demos, 924.2214697, 31777.46971, 1000]
    - [non_expert_demos, 443.7344638, 42920.93634, 1000]
    - [non_expert_demos, 219.4157856, 33862.97761, 1000]
    - [non_expert_demos, 722.5765014, 32304.12493, 1000]
    - [non_expert_demos, 821.9534999, 49578.27546, 1000]
    - [non_expert_demos, 995.8941649, 35543.14741, 1000]
    - [non_expert_demos, 917.2041509, 36606.54803, 1000]
    - [non_expert_demos, 1038.934101, 43453.52559, 1000]
    - [non_expert_demos, 1173.567872, 41365.42384, 1000]
    - [non_expert_demos, 543.2635738, 30229.45283, 1000]
    - [non_expert_demos, 914.2767352, 38569.49027, 1000]
    - [non_expert_demos, 817.162339, 45199.5638, 1000]
    - [non_expert_demos, 1190.050936, 43962.599, 1000]
    - [non_expert_demos, 761.1889444, 46001.02401, 1000]
    - [learner_rollouts, 3627.756662, 126134.4876, 1000]
    - [learner_rollouts, 1840.51685, 58838.753, 486]
    - [learner_rollouts, 462.098793, 28992.14144, 325]
    - [learner_rollouts, 3561.23832, 124864.6043, 1000]
    - [learner_rollouts, 3452.947888, 123507.0532, 1000]
    - [learner_rollouts, 3412.042634, 121843.5361, 1000]
    - [learner_rollouts, 3469.995412, 122318.0869, 1000]
    - [learner_rollouts, 3269.617221, 119369.0165, 1000]
    - [learner_rollouts, 3533.650555, 124463.7986, 1000]
    - [learner_rollouts, 3574.119372, 125320.3301, 1000]
    - [learner_rollouts, 3417.480022, 121749.2243, 1000]
    - [learner_rollouts, 3572.971003, 124919.7415, 1000]
    - [learner_rollouts, 3388.992036, 121094.2007, 1000]
    - [learner_rollouts, 3320.430479, 119644.7469, 1000]
    - [learner_rollouts, 3702.107742, 127179.3014, 1000]
    - [learner_rollouts, 3351.449898, 121203.7818, 1000]
    - [learner_rollouts, 3334.97163, 121048.4733, 1000]
    - [learner_rollouts, 230.9327071, 14228.99758, 174]
    - [learner_rollouts, 3387.20079, 121398.7204, 1000]
    - [learner_rollouts, 3505.103106, 124011.2525, 1000]
    - [learner_rollouts, 3380.097677, 122233.1543, 1000]
    - [learner_rollouts, 3485.877748, 123622.2743, 1000]
    - [learner_rollouts, 3393.165658, 121162.8341, 1000]
    - [learner_rollouts, 3570.863308, 124496.0666, 1000]
    - [learner_rollouts, 3440.559947, 122868.5801, 1000]
    - [learner_rollouts, 208.4845797, 12001.96104, 142]
    - [learner_rollouts, 3389.792168, 121608.008, 1000]
    - [learner_rollouts, 3405.731986, 121326.9401, 1000]
    - [learner_rollouts, 3431.800921, 122145.0682, 1000]
    - [learner_rollouts, 3507.093804, 123880.7446, 1000]
    - [learner_rollouts, 3435.155824, 121823.6116, 1000]
    - [learner_rollouts, 3727.516492, 127146.4075, 1000]
    - [learner_rollouts, 2880.767973, 111202.6334, 1000]
    - [learner_rollouts, 3292.341762, 119500.1064, 1000]
    - [learner_rollouts, 2384.134088, 102552.0893, 1000]
    - [learner_rollouts, 3340.037362, 121920.967, 1000]
    - [learner_rollouts, 3460.748754, 123529.3671, 1000]
    - [learner_rollouts, 3459.341128, 122793.3444, 1000]
    - [learner_rollouts, 3608.222214, 124889.8305, 1000]
    - [learner_rollouts, 3522.341856, 123939.2325, 1000]
    - [learner_rollouts, 3458.745656, 122778.7034, 1000]
    - [learner_rollouts, 3071.316877, 116239.9402, 1000]
    - [learner_rollouts, 3461.24476, 123240.2994, 1000]
    - [learner_rollouts, 4056.422076, 132545.6779, 1000]
    - [learner_rollouts, 813.4330516, 29529.10707, 276]
    - [learner_rollouts, 3158.539444, 115950.2598, 1000]
    - [learner_rollouts, 3181.284893, 117937.1202, 1000]
    - [learner_rollouts, 3599.103488, 125900.4243, 1000]
    - [learner_rollouts, 3016.979868, 114463.2641, 1000]
    - [learner_rollouts, 3421.203546, 121372.4598, 1000]
wasserstein:
  w1: 0.7248193378
  w2: 0.8145228991
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 27865
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 25.57823205

# treward evaluate --reward runs/hopper_bf16_seed0/reward.yaml --policy runs/hopper_bf16_seed0/policy.bin --bag bags/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 2.579*foot_joint + 0.5167*rootz_vel - 99.42*foot_joint*rootz_vel + 338.3*rootz + 4.868*rootz*foot_joint + 0.8939*rootz*rootz_vel - 190.9*rootz*foot_joint*rootz_vel + 285.7*rootx_vel + 467.3*rootz*rootx_vel + 8.183*foot_joint*rootx_vel + 14.4*rootz*foot_joint*rootx_vel + 167.7*rootz^2
reward_parameters: 12
config:
  protocol: paper
  episodes: 5
  seeds: 1
  seed_base: 3000000
  correlation_trajectories: 150
  wasserstein_states: 1000
  wasserstein_seed: 0
  max_episode_steps: 1000
  terminate_when_unhealthy: false
  actions: stochastic
learner:
  policy_file: runs/hopper_bf16_seed0/policy.bin
  pooled:
    episodes: 5
    return_mean: 985.0654128
    return_std: 0.6065046937
    mean_x_velocity: -0.01358242958
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 985.0654128
        return_std: 0.6065046937
        mean_x_velocity: -0.01358242958
        mean_length: 1000
        returns: [984.8758752, 984.0900384, 985.5019839, 984.9845408, 985.8746256]
        x_velocities: [-0.01376722256, -0.01456234275, -0.01315165584, -0.01367667411, -0.01275425263]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/hopper_expert.bin
  pooled:
    episodes: 5
    return_mean: 3382.104647
    return_std: 29.9111895
    mean_x_velocity: 2.383005656
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 3382.104647
        return_std: 29.9111895
        mean_x_velocity: 2.383005656
        mean_length: 1000
        returns: [3371.416126, 3369.123878, 3440.26276, 3375.193335, 3354.527137]
        x_velocities: [2.372313484, 2.370037219, 2.441166063, 2.376114797, 2.355396719]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 100
  return_mean: 2896.27899
  return_std: 627.2191142
expert_reference: expert_demos
expert_return: 2896.27899
return_ratio: 0.3401141314
learned_return_gap: 147869.2405
correlation:
  pearson: 0.9480296209
  pearson_without_learner: 0.9956331106
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3376.673001, 422039.4886, 1000]
    - [expert_policy_rollouts, 2278.574177, 289875.874, 1000]
    - [expert_policy_rollouts, 3329.538441, 416914.6784, 1000]
    - [expert_policy_rollouts, 3337.329445, 418523.5653, 1000]
    - [expert_policy_rollouts, 3093.901403, 379674.824, 1000]
    - [expert_policy_rollouts, 2153.162503, 260453.2637, 1000]
    - [expert_policy_rollouts, 2282.471357, 271165.1892, 1000]
    - [expert_policy_rollouts, 3341.770482, 417006.1846, 1000]
    - [expert_policy_rollouts, 3326.727627, 416330.8611, 1000]
    - [expert_policy_rollouts, 3355.139139, 421151.3674, 1000]
    - [expert_policy_rollouts, 1960.100934, 270794.0912, 1000]
    - [expert_policy_rollouts, 2185.099435, 266694.3345, 1000]
    - [expert_policy_rollouts, 1164.691329, 158759.3162, 1000]
    - [expert_policy_rollouts, 2442.455381, 297398.6156, 1000]
    - [expert_policy_rollouts, 2221.794183, 272648.3868, 1000]
    - [expert_policy_rollouts, 3195.925888, 374951.3354, 1000]
    - [expert_policy_rollouts, 1628.532155, 243944.5863, 1000]
    - [expert_policy_rollouts, 1652.902303, 197100.1189, 1000]
    - [expert_policy_rollouts, 3424.772644, 421093.2566, 1000]
    - [expert_policy_rollouts, 2252.969267, 287513.9421, 1000]
    - [expert_policy_rollouts, 2760.611227, 322441.6427, 1000]
    - [expert_policy_rollouts, 2745.665769, 329430.0913, 1000]
    - [expert_policy_rollouts, 3339.678877, 416608.0508, 1000]
    - [expert_policy_rollouts, 3360.12172, 398050.7242, 1000]
    - [expert_policy_rollouts, 3311.968012, 414901.0238, 1000]
    - [expert_policy_rollouts, 3385.48181, 423473.237, 1000]
    - [expert_policy_rollouts, 3359.814318, 418729.8053, 1000]
    - [expert_policy_rollouts, 3353.994761, 389440.8029, 1000]
    - [expert_policy_rollouts, 3354.721754, 419953.9267, 1000]
    - [expert_policy_rollouts, 1970.421182, 269072.8817, 1000]
    - [expert_policy_rollouts, 1930.886887, 241145.338, 1000]
    - [expert_policy_rollouts, 3358.551798, 419624.3839, 1000]
    - [expert_policy_rollouts, 3353.835719, 419926.123, 1000]
    - [expert_policy_rollouts, 3224.602785, 394409.373, 1000]
    - [expert_policy_rollouts, 3300.719281, 397444.4999, 1000]
    - [expert_policy_rollouts, 3464.449671, 415667.7995, 1000]
    - [expert_policy_rollouts, 2813.686007, 333617.9968, 1000]
    - [expert_policy_rollouts, 3357.226103, 419337.9115, 1000]
    - [expert_policy_rollouts, 3359.154847, 419156.6843, 1000]
    - [expert_policy_rollouts, 3380.636509, 420488.7793, 1000]
    - [expert_policy_rollouts, 2060.282849, 254467.6035, 1000]
    - [expert_policy_rollouts, 2859.716902, 341074.401, 1000]
    - [expert_policy_rollouts, 2478.485975, 309337.2443, 1000]
    - [expert_policy_rollouts, 1892.086776, 274633.8758, 1000]
    - [expert_policy_rollouts, 2862.075432, 332151.1123, 1000]
    - [expert_policy_rollouts, 3367.811842, 420512.3504, 1000]
    - [expert_policy_rollouts, 1280.36026, 217380.4098, 1000]
    - [expert_policy_rollouts, 3336.548365, 417123.6782, 1000]
    - [expert_policy_rollouts, 2993.684184, 356749.1958, 1000]
    - [expert_policy_rollouts, 3318.432884, 417119.5242, 1000]
    - [non_expert_demos, 356.8176428, 39822.90219, 138]
    - [non_expert_demos, 524.5630916, 54065.37228, 175]
    - [non_expert_demos, 539.4126617, 57310.22862, 177]
    - [non_expert_demos, 16.02808935, 4477.152009, 23]
    - [non_expert_demos, 48.0373694, 13325.52794, 69]
    - [non_expert_demos, 548.4131757, 57665.02242, 178]
    - [non_expert_demos, 549.3959249, 56778.9536, 181]
    - [non_expert_demos, 624.7874542, 67683.43524, 207]
    - [non_expert_demos, 549.0829718, 58418.36423, 179]
    - [non_expert_demos, 552.783422, 58340.25185, 178]
    - [non_expert_demos, 19.10565975, 4836.061112, 24]
    - [non_expert_demos, 39.56042605, 10691.35009, 55]
    - [non_expert_demos, 557.0191899, 59169.45311, 180]
    - [non_expert_demos, 558.5926988, 58688.31316, 180]
    - [non_expert_demos, 502.0277962, 52274.09031, 167]
    - [non_expert_demos, 573.8676708, 58871.69154, 184]
    - [non_expert_demos, 349.484184, 38172.04395, 137]
    - [non_expert_demos, 358.5263713, 40183.48004, 140]
    - [non_expert_demos, 542.6291692, 57733.07231, 177]
    - [non_expert_demos, 553.5837508, 58472.75082, 178]
    - [learner_rollouts, 2833.632131, 394388.429, 1000]
    - [learner_rollouts, 984.2618613, 209852.8348, 1000]
    - [learner_rollouts, 2906.955084, 401701.0237, 1000]
    - [learner_rollouts, 984.4657803, 209847.1865, 1000]
    - [learner_rollouts, 984.5474914, 209871.1942, 1000]
    - [learner_rollouts, 985.1872919, 209946.5166, 1000]
    - [learner_rollouts, 985.2081931, 209964.5429, 1000]
    - [learner_rollouts, 984.5183711, 209886.4214, 1000]
    - [learner_rollouts, 985.1690827, 209923.8599, 1000]
    - [learner_rollouts, 983.974254, 209828.9086, 1000]
    - [learner_rollouts, 984.047454, 209852.0527, 1000]
    - [learner_rollouts, 984.3901132, 209879.2104, 1000]
    - [learner_rollouts, 983.47739, 209785.33, 1000]
    - [learner_rollouts, 2767.690539, 392692.0796, 1000]
    - [learner_rollouts, 984.1266879, 209832.4306, 1000]
    - [learner_rollouts, 984.5206859, 209867.1387, 1000]
    - [learner_rollouts, 985.3368825, 209936.2836, 1000]
    - [learner_rollouts, 984.356439, 209835.4653, 1000]
    - [learner_rollouts, 984.258241, 209864.239, 1000]
    - [learner_rollouts, 2792.763466, 394748.7681, 1000]
    - [learner_rollouts, 984.0229696, 209852.0388, 1000]
    - [learner_rollouts, 984.7730056, 209881.9838, 1000]
    - [learner_rollouts, 2872.089594, 400696.1855, 1000]
    - [learner_rollouts, 984.3506709, 209871.2162, 1000]
    - [learner_rollouts, 985.4023507, 209932.1485, 1000]
    - [learner_rollouts, 985.0485393, 209907.381, 1000]
    - [learner_rollouts, 2761.003272, 393230.3872, 1000]
    - [learner_rollouts, 984.4145375, 209869.062, 1000]
    - [learner_rollouts, 2787.196871, 393010.3407, 1000]
    - [learner_rollouts, 2838.167207, 398757.0797, 1000]
    - [learner_rollouts, 984.8272799, 209903.256, 1000]
    - [learner_rollouts, 985.1026615, 209944.986, 1000]
    - [learner_rollouts, 2873.653647, 398520.3174, 1000]
    - [learner_rollouts, 984.514509, 209878.7772, 1000]
    - [learner_rollouts, 2724.354477, 385295.5398, 1000]
    - [learner_rollouts, 985.3400029, 209948.7616, 1000]
    - [learner_rollouts, 984.712055, 209918.5609, 1000]
    - [learner_rollouts, 983.4428749, 209804.6993, 1000]
    - [learner_rollouts, 983.6892996, 209823.6809, 1000]
    - [learner_rollouts, 2846.654932, 398018.242, 1000]
    - [learner_rollouts, 984.3573772, 209896.5687, 1000]
    - [learner_rollouts, 2759.667252, 390636.3116, 1000]
    - [learner_rollouts, 983.6989945, 209810.0496, 1000]
    - [learner_rollouts, 984.5661842, 209886.7856, 1000]
    - [learner_rollouts, 983.9934739, 209840.861, 1000]
    - [learner_rollouts, 985.1461244, 209912.7897, 1000]
    - [learner_rollouts, 984.0093903, 209838.2657, 1000]
    - [learner_rollouts, 984.1146404, 209884.3738, 1000]
    - [learner_rollouts, 982.735184, 209720.223, 1000]
    - [learner_rollouts, 984.5449265, 209882.4263, 1000]
    - [learner_rollouts, 984.7560788, 209890.9881, 1000]
    - [learner_rollouts, 985.1021381, 209907.8019, 1000]
    - [learner_rollouts, 985.4796549, 209956.7495, 1000]
    - [learner_rollouts, 983.7285025, 209780.4045, 1000]
    - [learner_rollouts, 984.7195317, 209860.5088, 1000]
    - [learner_rollouts, 985.297339, 209907.8086, 1000]
    - [learner_rollouts, 983.9864983, 209890.0645, 1000]
    - [learner_rollouts, 984.6288075, 209897.9522, 1000]
    - [learner_rollouts, 984.3780778, 209856.3253, 1000]
    - [learner_rollouts, 982.2175391, 209759.9713, 1000]
    - [learner_rollouts, 2754.231903, 387502.175, 1000]
    - [learner_rollouts, 984.0245338, 209833.6104, 1000]
    - [learner_rollouts, 2712.408792, 385580.2376, 1000]
    - [learner_rollouts, 985.959668, 209967.1048, 1000]
    - [learner_rollouts, 984.7840592, 209895.9237, 1000]
    - [learner_rollouts, 2723.800317, 381891.4506, 1000]
    - [learner_rollouts, 985.4653098, 209915.4653, 1000]
    - [learner_rollouts, 984.5699229, 209877.3681, 1000]
    - [learner_rollouts, 2867.469125, 398306.0392, 1000]
    - [learner_rollouts, 984.7694063, 209905.5532, 1000]
    - [learner_rollouts, 2889.801035, 399368.7722, 1000]
    - [learner_rollouts, 984.6471534, 209905.1366, 1000]
    - [learner_rollouts, 983.5757469, 209790.5771, 1000]
    - [learner_rollouts, 984.4199854, 209857.9062, 1000]
    - [learner_rollouts, 984.7805701, 209930.7174, 1000]
    - [learner_rollouts, 984.3916781, 209884.0882, 1000]
    - [learner_rollouts, 985.706667, 209985.2955, 1000]
    - [learner_rollouts, 2759.769379, 387440.1452, 1000]
    - [learner_rollouts, 985.4752636, 209920.1893, 1000]
    - [learner_rollouts, 986.1208956, 209987.2043, 1000]
wasserstein:
  w1: 0.8124471326
  w2: 0.8205593838
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 13.82777242

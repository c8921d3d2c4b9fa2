# treward evaluate --reward runs/hopper_bf16_seed2/reward.yaml --policy runs/hopper_bf16_seed2/policy.bin --bag bags/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 1.305*foot_joint + 0.03572*rootz_vel - 73.18*foot_joint*rootz_vel + 228.5*rootz + 2.788*rootz*foot_joint + 0.1752*rootz*rootz_vel - 139*rootz*foot_joint*rootz_vel + 235.6*rootx_vel + 383.9*rootz*rootx_vel + 4.979*foot_joint*rootx_vel + 9.46*rootz*foot_joint*rootx_vel + 111.6*rootz^2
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
  policy_file: runs/hopper_bf16_seed2/policy.bin
  pooled:
    episodes: 5
    return_mean: 3066.642893
    return_std: 34.13748745
    mean_x_velocity: 2.067576278
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 3066.642893
        return_std: 34.13748745
        mean_x_velocity: 2.067576278
        mean_length: 1000
        returns: [3066.776164, 3057.316757, 3009.525201, 3087.989912, 3111.606431]
        x_velocities: [2.067722834, 2.058244061, 2.010466278, 2.088917869, 2.112530349]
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
return_ratio: 1.058821648
learned_return_gap: -31902.31717
correlation:
  pearson: 0.9939534871
  pearson_without_learner: 0.9962510987
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3376.673001, 309383.5413, 1000]
    - [expert_policy_rollouts, 2278.574177, 211987.3357, 1000]
    - [expert_policy_rollouts, 3329.538441, 305396.5232, 1000]
    - [expert_policy_rollouts, 3337.329445, 306585.0873, 1000]
    - [expert_policy_rollouts, 3093.901403, 278720.5606, 1000]
    - [expert_policy_rollouts, 2153.162503, 191165.9578, 1000]
    - [expert_policy_rollouts, 2282.471357, 199318.7407, 1000]
    - [expert_policy_rollouts, 3341.770482, 305543.9289, 1000]
    - [expert_policy_rollouts, 3326.727627, 304951.7173, 1000]
    - [expert_policy_rollouts, 3355.139139, 308582.0966, 1000]
    - [expert_policy_rollouts, 1960.100934, 196827.3483, 1000]
    - [expert_policy_rollouts, 2185.099435, 195712.4169, 1000]
    - [expert_policy_rollouts, 1164.691329, 115528.7012, 1000]
    - [expert_policy_rollouts, 2442.455381, 218240.7323, 1000]
    - [expert_policy_rollouts, 2221.794183, 200180.4646, 1000]
    - [expert_policy_rollouts, 3195.925888, 276134.9275, 1000]
    - [expert_policy_rollouts, 1628.532155, 176364.0643, 1000]
    - [expert_policy_rollouts, 1652.902303, 144600.9605, 1000]
    - [expert_policy_rollouts, 3424.772644, 309083.1708, 1000]
    - [expert_policy_rollouts, 2252.969267, 210259.1501, 1000]
    - [expert_policy_rollouts, 2760.611227, 237497.7554, 1000]
    - [expert_policy_rollouts, 2745.665769, 242249.5352, 1000]
    - [expert_policy_rollouts, 3339.678877, 305254.4963, 1000]
    - [expert_policy_rollouts, 3360.12172, 293024.3413, 1000]
    - [expert_policy_rollouts, 3311.968012, 303835.5469, 1000]
    - [expert_policy_rollouts, 3385.48181, 310468.3149, 1000]
    - [expert_policy_rollouts, 3359.814318, 306902.8477, 1000]
    - [expert_policy_rollouts, 3353.994761, 287115.5752, 1000]
    - [expert_policy_rollouts, 3354.721754, 307723.6532, 1000]
    - [expert_policy_rollouts, 1970.421182, 195746.153, 1000]
    - [expert_policy_rollouts, 1930.886887, 176702.5479, 1000]
    - [expert_policy_rollouts, 3358.551798, 307535.8301, 1000]
    - [expert_policy_rollouts, 3353.835719, 307706.8886, 1000]
    - [expert_policy_rollouts, 3224.602785, 289612.9514, 1000]
    - [expert_policy_rollouts, 3300.719281, 292141.3233, 1000]
    - [expert_policy_rollouts, 3464.449671, 305624.9678, 1000]
    - [expert_policy_rollouts, 2813.686007, 245266.7604, 1000]
    - [expert_policy_rollouts, 3357.226103, 307316.8707, 1000]
    - [expert_policy_rollouts, 3359.154847, 307212.3231, 1000]
    - [expert_policy_rollouts, 3380.636509, 308322.4906, 1000]
    - [expert_policy_rollouts, 2060.282849, 186487.2744, 1000]
    - [expert_policy_rollouts, 2859.716902, 250877.3502, 1000]
    - [expert_policy_rollouts, 2478.485975, 226639.0149, 1000]
    - [expert_policy_rollouts, 1892.086776, 199160.5281, 1000]
    - [expert_policy_rollouts, 2862.075432, 244820.1033, 1000]
    - [expert_policy_rollouts, 3367.811842, 308226.9301, 1000]
    - [expert_policy_rollouts, 1280.36026, 155988.1318, 1000]
    - [expert_policy_rollouts, 3336.548365, 305597.6951, 1000]
    - [expert_policy_rollouts, 2993.684184, 262541.8033, 1000]
    - [expert_policy_rollouts, 3318.432884, 305448.8134, 1000]
    - [non_expert_demos, 356.8176428, 28828.75143, 138]
    - [non_expert_demos, 524.5630916, 39592.77838, 175]
    - [non_expert_demos, 539.4126617, 41968.01783, 177]
    - [non_expert_demos, 16.02808935, 2949.820225, 23]
    - [non_expert_demos, 48.0373694, 8770.643828, 69]
    - [non_expert_demos, 548.4131757, 42268.26921, 178]
    - [non_expert_demos, 549.3959249, 41617.29731, 181]
    - [non_expert_demos, 624.7874542, 49515.90045, 207]
    - [non_expert_demos, 549.0829718, 42785.40421, 179]
    - [non_expert_demos, 552.783422, 42776.41832, 178]
    - [non_expert_demos, 19.10565975, 3211.702137, 24]
    - [non_expert_demos, 39.56042605, 7050.502329, 55]
    - [non_expert_demos, 557.0191899, 43361.62927, 180]
    - [non_expert_demos, 558.5926988, 43038.84318, 180]
    - [non_expert_demos, 502.0277962, 38270.07685, 167]
    - [non_expert_demos, 573.8676708, 43227.10832, 184]
    - [non_expert_demos, 349.484184, 27633.73502, 137]
    - [non_expert_demos, 358.5263713, 29074.35857, 140]
    - [non_expert_demos, 542.6291692, 42283.50885, 177]
    - [non_expert_demos, 553.5837508, 42878.40898, 178]
    - [learner_rollouts, 2990.031934, 289057.8852, 1000]
    - [learner_rollouts, 3071.48371, 294321.1628, 1000]
    - [learner_rollouts, 3020.826488, 291090.6163, 1000]
    - [learner_rollouts, 3084.123189, 294448.6199, 1000]
    - [learner_rollouts, 3030.590381, 290847.3077, 1000]
    - [learner_rollouts, 3111.253994, 298268.878, 1000]
    - [learner_rollouts, 3093.30975, 295738.9407, 1000]
    - [learner_rollouts, 3077.124108, 296288.0966, 1000]
    - [learner_rollouts, 2905.78083, 280258.8394, 1000]
    - [learner_rollouts, 3021.980984, 291026.9062, 1000]
    - [learner_rollouts, 3084.08256, 295745.6762, 1000]
    - [learner_rollouts, 3058.479566, 293867.1012, 1000]
    - [learner_rollouts, 3074.42531, 294833.7727, 1000]
    - [learner_rollouts, 3019.301745, 291160.8697, 1000]
    - [learner_rollouts, 2968.309137, 286530.9247, 1000]
    - [learner_rollouts, 2948.400871, 283769.3956, 1000]
    - [learner_rollouts, 3099.055593, 296739.6101, 1000]
    - [learner_rollouts, 3060.476377, 293981.8032, 1000]
    - [learner_rollouts, 3065.869028, 294200.5767, 1000]
    - [learner_rollouts, 3068.701614, 294417.5679, 1000]
    - [learner_rollouts, 2995.74137, 286917.5664, 1000]
    - [learner_rollouts, 3036.125227, 292948.9397, 1000]
    - [learner_rollouts, 3106.465787, 297779.0928, 1000]
    - [learner_rollouts, 2964.511658, 285746.2151, 1000]
    - [learner_rollouts, 3015.519672, 290101.0586, 1000]
    - [learner_rollouts, 2961.381369, 286228.5515, 1000]
    - [learner_rollouts, 3074.442692, 294608.9465, 1000]
    - [learner_rollouts, 3052.637406, 293445.7268, 1000]
    - [learner_rollouts, 3038.197447, 292514.0026, 1000]
    - [learner_rollouts, 3032.006407, 292877.4644, 1000]
    - [learner_rollouts, 3089.69451, 297416.268, 1000]
    - [learner_rollouts, 2982.227314, 287312.3971, 1000]
    - [learner_rollouts, 2936.239005, 283310.2578, 1000]
    - [learner_rollouts, 3066.483426, 294144.811, 1000]
    - [learner_rollouts, 3080.573392, 297221.1475, 1000]
    - [learner_rollouts, 3094.594632, 300225.7731, 1000]
    - [learner_rollouts, 3042.559758, 293730.619, 1000]
    - [learner_rollouts, 3005.42384, 289767.5405, 1000]
    - [learner_rollouts, 3009.821504, 287844.6446, 1000]
    - [learner_rollouts, 2979.751915, 287634.3837, 1000]
    - [learner_rollouts, 3045.413785, 292223.3859, 1000]
    - [learner_rollouts, 3061.739933, 293256.5919, 1000]
    - [learner_rollouts, 3028.413317, 292376.5814, 1000]
    - [learner_rollouts, 3049.03183, 293251.1212, 1000]
    - [learner_rollouts, 3045.803679, 293302.4452, 1000]
    - [learner_rollouts, 3014.853695, 289283.2635, 1000]
    - [learner_rollouts, 3003.727274, 288558.9672, 1000]
    - [learner_rollouts, 3093.336197, 295371.3161, 1000]
    - [learner_rollouts, 3032.771892, 291388.6609, 1000]
    - [learner_rollouts, 3049.011727, 291378.3023, 1000]
    - [learner_rollouts, 3030.840058, 291988.9365, 1000]
    - [learner_rollouts, 3071.801313, 293025.2387, 1000]
    - [learner_rollouts, 3009.534593, 289450.6997, 1000]
    - [learner_rollouts, 3016.867942, 288992.4785, 1000]
    - [learner_rollouts, 3080.27326, 296255.0046, 1000]
    - [learner_rollouts, 2948.999332, 284547.9374, 1000]
    - [learner_rollouts, 3074.790408, 295787.3056, 1000]
    - [learner_rollouts, 3033.554127, 292282.3842, 1000]
    - [learner_rollouts, 3057.505969, 292796.7498, 1000]
    - [learner_rollouts, 3077.410545, 294612.7555, 1000]
    - [learner_rollouts, 2969.288545, 287673.2351, 1000]
    - [learner_rollouts, 2967.989709, 285735.1903, 1000]
    - [learner_rollouts, 2941.234748, 284900.0238, 1000]
    - [learner_rollouts, 2992.454829, 288723.7035, 1000]
    - [learner_rollouts, 2975.234506, 287850.5015, 1000]
    - [learner_rollouts, 3088.897918, 296385.8063, 1000]
    - [learner_rollouts, 2943.759956, 284816.7842, 1000]
    - [learner_rollouts, 3042.991229, 293630.6431, 1000]
    - [learner_rollouts, 3034.15344, 292331.1031, 1000]
    - [learner_rollouts, 2987.105018, 287862.6947, 1000]
    - [learner_rollouts, 3026.021232, 291822.5573, 1000]
    - [learner_rollouts, 3027.060955, 293404.2812, 1000]
    - [learner_rollouts, 3048.759122, 292422.8957, 1000]
    - [learner_rollouts, 3002.501669, 290060.7841, 1000]
    - [learner_rollouts, 3054.59124, 295834.7993, 1000]
    - [learner_rollouts, 3108.327451, 298715.0787, 1000]
    - [learner_rollouts, 2984.834388, 287706.9427, 1000]
    - [learner_rollouts, 2998.36064, 287339.5673, 1000]
    - [learner_rollouts, 2961.194723, 286739.2312, 1000]
    - [learner_rollouts, 3012.394852, 290726.2164, 1000]
wasserstein:
  w1: 0.297756211
  w2: 0.321949198
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 8.156272385

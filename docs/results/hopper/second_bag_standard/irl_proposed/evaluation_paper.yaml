# treward evaluate --reward runs/hopper_second_bag_seed0/reward.yaml --policy runs/hopper_second_bag_seed0/policy.bin --bag bags/hopper_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 363.5*rootz + 0.4028*foot_joint + 277.2*rootx_vel + 0.4358*rootz*foot_joint + 455.4*rootz*rootx_vel + 3.204*foot_joint*rootx_vel + 4.692*rootz*foot_joint*rootx_vel + 0.5043*rootz_vel + 0.4511*foot_joint_vel - 4.239*rootz_vel*foot_joint_vel + 33.28*foot_joint_vel^2 + 18.81*rootz_vel*foot_joint_vel^2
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
  policy_file: runs/hopper_second_bag_seed0/policy.bin
  pooled:
    episodes: 5
    return_mean: 2703.99171
    return_std: 28.55904344
    mean_x_velocity: 1.705198564
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 2703.99171
        return_std: 28.55904344
        mean_x_velocity: 1.705198564
        mean_length: 1000
        returns: [2713.412483, 2721.838025, 2648.719705, 2707.417763, 2728.570573]
        x_velocities: [1.714546233, 1.723065415, 1.649947568, 1.708665576, 1.729768029]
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
  return_mean: 2957.902857
  return_std: 559.2733378
expert_reference: expert_demos
expert_return: 2957.902857
return_ratio: 0.9141583886
learned_return_gap: -10528.53392
correlation:
  pearson: 0.9814224811
  pearson_without_learner: 0.9952028736
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3376.673001, 374127.6313, 1000]
    - [expert_policy_rollouts, 2278.574177, 262776.0257, 1000]
    - [expert_policy_rollouts, 3329.538441, 369627.4519, 1000]
    - [expert_policy_rollouts, 3337.329445, 370983.5496, 1000]
    - [expert_policy_rollouts, 3093.901403, 339729.5509, 1000]
    - [expert_policy_rollouts, 2153.162503, 235754.7654, 1000]
    - [expert_policy_rollouts, 2282.471357, 245755.6831, 1000]
    - [expert_policy_rollouts, 3341.770482, 369858.5715, 1000]
    - [expert_policy_rollouts, 3326.727627, 369006.0611, 1000]
    - [expert_policy_rollouts, 3355.139139, 373155.3048, 1000]
    - [expert_policy_rollouts, 1960.100934, 245431.3897, 1000]
    - [expert_policy_rollouts, 2185.099435, 241455.5936, 1000]
    - [expert_policy_rollouts, 1164.691329, 147404.687, 1000]
    - [expert_policy_rollouts, 2442.455381, 269063.2239, 1000]
    - [expert_policy_rollouts, 2221.794183, 246798.2648, 1000]
    - [expert_policy_rollouts, 3195.925888, 337791.2891, 1000]
    - [expert_policy_rollouts, 1628.532155, 220752.2931, 1000]
    - [expert_policy_rollouts, 1652.902303, 181038.1575, 1000]
    - [expert_policy_rollouts, 3424.772644, 375157.6509, 1000]
    - [expert_policy_rollouts, 2252.969267, 260697.0285, 1000]
    - [expert_policy_rollouts, 2760.611227, 291565.5927, 1000]
    - [expert_policy_rollouts, 2745.665769, 296202.7185, 1000]
    - [expert_policy_rollouts, 3339.678877, 369631.5323, 1000]
    - [expert_policy_rollouts, 3360.12172, 358163.9514, 1000]
    - [expert_policy_rollouts, 3311.968012, 368236.8836, 1000]
    - [expert_policy_rollouts, 3385.48181, 375547.4093, 1000]
    - [expert_policy_rollouts, 3359.814318, 371356.4179, 1000]
    - [expert_policy_rollouts, 3353.994761, 350621.8262, 1000]
    - [expert_policy_rollouts, 3354.721754, 372071.0721, 1000]
    - [expert_policy_rollouts, 1970.421182, 243931.2443, 1000]
    - [expert_policy_rollouts, 1930.886887, 218705.6009, 1000]
    - [expert_policy_rollouts, 3358.551798, 372406.947, 1000]
    - [expert_policy_rollouts, 3353.835719, 372105.5065, 1000]
    - [expert_policy_rollouts, 3224.602785, 353209.6218, 1000]
    - [expert_policy_rollouts, 3300.719281, 356557.3237, 1000]
    - [expert_policy_rollouts, 3464.449671, 371953.2684, 1000]
    - [expert_policy_rollouts, 2813.686007, 299986.232, 1000]
    - [expert_policy_rollouts, 3357.226103, 371786.34, 1000]
    - [expert_policy_rollouts, 3359.154847, 371684.0286, 1000]
    - [expert_policy_rollouts, 3380.636509, 372979.3762, 1000]
    - [expert_policy_rollouts, 2060.282849, 230101.9485, 1000]
    - [expert_policy_rollouts, 2859.716902, 307166.1532, 1000]
    - [expert_policy_rollouts, 2478.485975, 280599.372, 1000]
    - [expert_policy_rollouts, 1892.086776, 248730.1675, 1000]
    - [expert_policy_rollouts, 2862.075432, 299666.8328, 1000]
    - [expert_policy_rollouts, 3367.811842, 372777.3376, 1000]
    - [expert_policy_rollouts, 1280.36026, 199622.5664, 1000]
    - [expert_policy_rollouts, 3336.548365, 369902.3981, 1000]
    - [expert_policy_rollouts, 2993.684184, 320685.4792, 1000]
    - [expert_policy_rollouts, 3318.432884, 369841.775, 1000]
    - [non_expert_demos, 556.9977292, 53893.58675, 179]
    - [non_expert_demos, 563.5390463, 54586.01262, 181]
    - [non_expert_demos, 532.4184912, 50895.98039, 173]
    - [non_expert_demos, 548.6035518, 53146.07924, 178]
    - [non_expert_demos, 555.0087497, 53966.44031, 180]
    - [non_expert_demos, 545.3629629, 52322.07307, 176]
    - [non_expert_demos, 550.9247233, 53129.98004, 179]
    - [non_expert_demos, 533.737615, 51526.32476, 173]
    - [non_expert_demos, 578.5593362, 56632.79682, 194]
    - [non_expert_demos, 547.7596433, 53013.81906, 177]
    - [non_expert_demos, 538.8421734, 51568.51879, 173]
    - [non_expert_demos, 579.2715166, 56221.61636, 190]
    - [non_expert_demos, 541.9794559, 52669.70141, 177]
    - [non_expert_demos, 511.3790429, 48837.75768, 171]
    - [non_expert_demos, 18.39874232, 4076.674987, 24]
    - [non_expert_demos, 40.88696876, 9312.153958, 56]
    - [non_expert_demos, 547.7868048, 52476.60065, 178]
    - [non_expert_demos, 557.0177195, 54043.6992, 180]
    - [non_expert_demos, 547.3654577, 53237.98499, 178]
    - [non_expert_demos, 60.93454489, 13480.97614, 80]
    - [learner_rollouts, 2701.391339, 334685.2086, 1000]
    - [learner_rollouts, 2748.591298, 339894.4765, 1000]
    - [learner_rollouts, 2743.416872, 339099.3312, 1000]
    - [learner_rollouts, 2749.611039, 340313.1256, 1000]
    - [learner_rollouts, 2689.152405, 336844.8536, 1000]
    - [learner_rollouts, 2762.961475, 340981.599, 1000]
    - [learner_rollouts, 2684.305353, 335098.0565, 1000]
    - [learner_rollouts, 2687.708284, 335332.4936, 1000]
    - [learner_rollouts, 2749.669709, 339552.9131, 1000]
    - [learner_rollouts, 2716.896897, 337118.4892, 1000]
    - [learner_rollouts, 2697.625513, 336869.4938, 1000]
    - [learner_rollouts, 2659.2589, 331217.5773, 1000]
    - [learner_rollouts, 2739.249351, 337617.5697, 1000]
    - [learner_rollouts, 2682.472969, 336307.3756, 1000]
    - [learner_rollouts, 2778.786518, 342414.5121, 1000]
    - [learner_rollouts, 2762.354568, 341475.8597, 1000]
    - [learner_rollouts, 2701.197116, 335302.1558, 1000]
    - [learner_rollouts, 2637.697942, 331884.0928, 1000]
    - [learner_rollouts, 2738.690406, 336745.8979, 1000]
    - [learner_rollouts, 2758.862051, 341606.5912, 1000]
    - [learner_rollouts, 2693.597046, 333705.9933, 1000]
    - [learner_rollouts, 2710.444129, 336605.6354, 1000]
    - [learner_rollouts, 2745.476268, 337042.7524, 1000]
    - [learner_rollouts, 2714.861574, 336027.638, 1000]
    - [learner_rollouts, 2718.75699, 338135.6764, 1000]
    - [learner_rollouts, 2695.67138, 335615.2582, 1000]
    - [learner_rollouts, 2683.945199, 334891.5623, 1000]
    - [learner_rollouts, 2728.120475, 338757.8646, 1000]
    - [learner_rollouts, 2743.878875, 338494.6699, 1000]
    - [learner_rollouts, 2685.101707, 335296.0787, 1000]
    - [learner_rollouts, 2687.184155, 334735.646, 1000]
    - [learner_rollouts, 2653.656837, 332519.7505, 1000]
    - [learner_rollouts, 2711.893455, 337549.2652, 1000]
    - [learner_rollouts, 2724.260277, 337976.826, 1000]
    - [learner_rollouts, 2674.375898, 335014.5766, 1000]
    - [learner_rollouts, 2734.70161, 338887.7796, 1000]
    - [learner_rollouts, 2744.301197, 339819.0079, 1000]
    - [learner_rollouts, 2609.386499, 328765.8657, 1000]
    - [learner_rollouts, 2677.303325, 334890.2774, 1000]
    - [learner_rollouts, 2765.503499, 341611.7714, 1000]
    - [learner_rollouts, 2645.805908, 332517.7131, 1000]
    - [learner_rollouts, 2678.557824, 334159.6091, 1000]
    - [learner_rollouts, 2740.905553, 339383.1001, 1000]
    - [learner_rollouts, 2753.911853, 339020.4248, 1000]
    - [learner_rollouts, 2690.537129, 335106.3086, 1000]
    - [learner_rollouts, 2640.553723, 331412.857, 1000]
    - [learner_rollouts, 2717.394347, 336031.9554, 1000]
    - [learner_rollouts, 2701.726252, 334682.3047, 1000]
    - [learner_rollouts, 2753.436721, 339915.2787, 1000]
    - [learner_rollouts, 2713.532445, 335338.9459, 1000]
    - [learner_rollouts, 2693.565843, 336096.6178, 1000]
    - [learner_rollouts, 2712.992013, 337918.2044, 1000]
    - [learner_rollouts, 2720.008328, 338262.8574, 1000]
    - [learner_rollouts, 2768.876464, 341722.7032, 1000]
    - [learner_rollouts, 2685.432461, 334278.2736, 1000]
    - [learner_rollouts, 2740.567225, 338823.0513, 1000]
    - [learner_rollouts, 2653.747012, 332402.3348, 1000]
    - [learner_rollouts, 2698.870299, 336842.203, 1000]
    - [learner_rollouts, 2650.368087, 331549.2889, 1000]
    - [learner_rollouts, 2616.018688, 326978.2028, 1000]
    - [learner_rollouts, 2729.037154, 338915.1969, 1000]
    - [learner_rollouts, 2634.333446, 331977.5904, 1000]
    - [learner_rollouts, 2751.440474, 340977.7079, 1000]
    - [learner_rollouts, 2761.451437, 340415.8652, 1000]
    - [learner_rollouts, 2715.933507, 337981.3388, 1000]
    - [learner_rollouts, 2681.675753, 334084.521, 1000]
    - [learner_rollouts, 2707.17615, 336568.9466, 1000]
    - [learner_rollouts, 2663.431897, 333574.228, 1000]
    - [learner_rollouts, 2778.702534, 343088.5184, 1000]
    - [learner_rollouts, 2680.034854, 335333.6683, 1000]
    - [learner_rollouts, 2729.014673, 337173.8968, 1000]
    - [learner_rollouts, 2704.107127, 336134.4144, 1000]
    - [learner_rollouts, 2733.254664, 338355.0229, 1000]
    - [learner_rollouts, 2744.360992, 338527.6946, 1000]
    - [learner_rollouts, 2637.034445, 332024.2734, 1000]
    - [learner_rollouts, 2706.390302, 335558.2202, 1000]
    - [learner_rollouts, 2622.21788, 328629.5375, 1000]
    - [learner_rollouts, 2748.93003, 340574.218, 1000]
    - [learner_rollouts, 2733.090257, 337466.961, 1000]
    - [learner_rollouts, 2761.335185, 340322.9918, 1000]
wasserstein:
  w1: 0.3904219288
  w2: 0.417115472
  states_per_set: 1000
  expert_states_available: 87128
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 8.625623896

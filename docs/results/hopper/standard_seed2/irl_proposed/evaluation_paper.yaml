# treward evaluate --reward runs/hopper_s2/reward.yaml --policy runs/hopper_s2/policy.bin --bag hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
reward_expression: -0.04404*foot_joint + 0.2012*rootz_vel - 96.82*foot_joint*rootz_vel + 313.7*rootz + 0.2293*rootz*foot_joint + 0.4461*rootz*rootz_vel - 186.2*rootz*foot_joint*rootz_vel + 294.8*rootx_vel + 482.9*rootz*rootx_vel + 5.921*foot_joint*rootx_vel + 10.18*rootz*foot_joint*rootx_vel + 158.9*rootz^2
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
  policy_file: runs/hopper_s2/policy.bin
  pooled:
    episodes: 5
    return_mean: 2716.89945
    return_std: 34.99982085
    mean_x_velocity: 1.717988643
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 2716.89945
        return_std: 34.99982085
        mean_x_velocity: 1.717988643
        mean_length: 1000
        returns: [2688.597242, 2691.602751, 2738.854022, 2775.740882, 2689.702354]
        x_velocities: [1.689704863, 1.692707424, 1.739908862, 1.77683726, 1.690784807]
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
return_ratio: 0.9380655178
correlation:
  pearson: 0.9805665746
  pearson_without_learner: 0.9958837386
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3376.673001, 409735.0701, 1000]
    - [expert_policy_rollouts, 2278.574177, 280881.7212, 1000]
    - [expert_policy_rollouts, 3329.538441, 404592.2379, 1000]
    - [expert_policy_rollouts, 3337.329445, 406184.7138, 1000]
    - [expert_policy_rollouts, 3093.901403, 368995.5832, 1000]
    - [expert_policy_rollouts, 2153.162503, 252545.9846, 1000]
    - [expert_policy_rollouts, 2282.471357, 263136.9025, 1000]
    - [expert_policy_rollouts, 3341.770482, 404736.7082, 1000]
    - [expert_policy_rollouts, 3326.727627, 404015.7978, 1000]
    - [expert_policy_rollouts, 3355.139139, 408774.2635, 1000]
    - [expert_policy_rollouts, 1960.100934, 261432.9098, 1000]
    - [expert_policy_rollouts, 2185.099435, 258626.9864, 1000]
    - [expert_policy_rollouts, 1164.691329, 154076.6573, 1000]
    - [expert_policy_rollouts, 2442.455381, 288489.6406, 1000]
    - [expert_policy_rollouts, 2221.794183, 265219.0207, 1000]
    - [expert_policy_rollouts, 3195.925888, 364770.6622, 1000]
    - [expert_policy_rollouts, 1628.532155, 234850.7362, 1000]
    - [expert_policy_rollouts, 1652.902303, 190709.8295, 1000]
    - [expert_policy_rollouts, 3424.772644, 409166.7882, 1000]
    - [expert_policy_rollouts, 2252.969267, 278320.1851, 1000]
    - [expert_policy_rollouts, 2760.611227, 313512.2776, 1000]
    - [expert_policy_rollouts, 2745.665769, 320093.0098, 1000]
    - [expert_policy_rollouts, 3339.678877, 404372.5922, 1000]
    - [expert_policy_rollouts, 3360.12172, 387301.6783, 1000]
    - [expert_policy_rollouts, 3311.968012, 402629.7889, 1000]
    - [expert_policy_rollouts, 3385.48181, 411141.8066, 1000]
    - [expert_policy_rollouts, 3359.814318, 406452.0932, 1000]
    - [expert_policy_rollouts, 3353.994761, 379134.454, 1000]
    - [expert_policy_rollouts, 3354.721754, 407579.638, 1000]
    - [expert_policy_rollouts, 1970.421182, 259860.225, 1000]
    - [expert_policy_rollouts, 1930.886887, 234514.5597, 1000]
    - [expert_policy_rollouts, 3358.551798, 407347.1744, 1000]
    - [expert_policy_rollouts, 3353.835719, 407587.0486, 1000]
    - [expert_policy_rollouts, 3224.602785, 383411.2356, 1000]
    - [expert_policy_rollouts, 3300.719281, 386405.2959, 1000]
    - [expert_policy_rollouts, 3464.449671, 404223.0405, 1000]
    - [expert_policy_rollouts, 2813.686007, 324082.6912, 1000]
    - [expert_policy_rollouts, 3357.226103, 407033.7498, 1000]
    - [expert_policy_rollouts, 3359.154847, 406883.8875, 1000]
    - [expert_policy_rollouts, 3380.636509, 408256.9548, 1000]
    - [expert_policy_rollouts, 2060.282849, 246487.8156, 1000]
    - [expert_policy_rollouts, 2859.716902, 331516.6866, 1000]
    - [expert_policy_rollouts, 2478.485975, 300190.5048, 1000]
    - [expert_policy_rollouts, 1892.086776, 265907.588, 1000]
    - [expert_policy_rollouts, 2862.075432, 323037.3924, 1000]
    - [expert_policy_rollouts, 3367.811842, 408185.8501, 1000]
    - [expert_policy_rollouts, 1280.36026, 209785.2591, 1000]
    - [expert_policy_rollouts, 3336.548365, 404831.8045, 1000]
    - [expert_policy_rollouts, 2993.684184, 346847.1596, 1000]
    - [expert_policy_rollouts, 3318.432884, 404759.2806, 1000]
    - [non_expert_demos, 356.8176428, 38299.90904, 138]
    - [non_expert_demos, 524.5630916, 52354.58208, 175]
    - [non_expert_demos, 539.4126617, 55507.91986, 177]
    - [non_expert_demos, 16.02808935, 4119.088899, 23]
    - [non_expert_demos, 48.0373694, 12262.38802, 69]
    - [non_expert_demos, 548.4131757, 55884.15621, 178]
    - [non_expert_demos, 549.3959249, 55033.61024, 181]
    - [non_expert_demos, 624.7874542, 65592.50557, 207]
    - [non_expert_demos, 549.0829718, 56569.78294, 179]
    - [non_expert_demos, 552.783422, 56540.50757, 178]
    - [non_expert_demos, 19.10565975, 4465.0811, 24]
    - [non_expert_demos, 39.56042605, 9842.267725, 55]
    - [non_expert_demos, 557.0191899, 57324.0978, 180]
    - [non_expert_demos, 558.5926988, 56884.72059, 180]
    - [non_expert_demos, 502.0277962, 50608.52568, 167]
    - [non_expert_demos, 573.8676708, 57130.76678, 184]
    - [non_expert_demos, 349.484184, 36780.44449, 137]
    - [non_expert_demos, 358.5263713, 38640.2801, 140]
    - [non_expert_demos, 542.6291692, 55923.15635, 177]
    - [non_expert_demos, 553.5837508, 56678.45559, 178]
    - [learner_rollouts, 2766.985249, 378572.6953, 1000]
    - [learner_rollouts, 2706.461438, 372229.3763, 1000]
    - [learner_rollouts, 2785.759076, 382643.4162, 1000]
    - [learner_rollouts, 2672.650886, 366184.4701, 1000]
    - [learner_rollouts, 2749.958575, 376627.1633, 1000]
    - [learner_rollouts, 2707.535687, 371836.7132, 1000]
    - [learner_rollouts, 2717.220377, 370257.4593, 1000]
    - [learner_rollouts, 2743.809559, 376136.7824, 1000]
    - [learner_rollouts, 2756.86923, 379509.8528, 1000]
    - [learner_rollouts, 2735.259981, 375609.8185, 1000]
    - [learner_rollouts, 2727.206305, 376011.2472, 1000]
    - [learner_rollouts, 2677.929196, 369341.3765, 1000]
    - [learner_rollouts, 2705.086387, 372035.7341, 1000]
    - [learner_rollouts, 2692.280663, 369187.6365, 1000]
    - [learner_rollouts, 2675.383408, 370407.5881, 1000]
    - [learner_rollouts, 2666.824329, 367282.3647, 1000]
    - [learner_rollouts, 2753.984487, 377097.4997, 1000]
    - [learner_rollouts, 2727.686851, 374756.6138, 1000]
    - [learner_rollouts, 2695.473987, 369534.9993, 1000]
    - [learner_rollouts, 2721.387986, 373227.0412, 1000]
    - [learner_rollouts, 1013.357975, 118059.497, 1000]
    - [learner_rollouts, 2651.546265, 365608.6133, 1000]
    - [learner_rollouts, 2737.835322, 371953.1875, 1000]
    - [learner_rollouts, 2719.352728, 373945.6798, 1000]
    - [learner_rollouts, 403.0497748, 87376.1803, 1000]
    - [learner_rollouts, 2727.737057, 374278.6946, 1000]
    - [learner_rollouts, 2782.300246, 381086.8279, 1000]
    - [learner_rollouts, 2694.396299, 366999.8371, 1000]
    - [learner_rollouts, 2720.348802, 371516.2935, 1000]
    - [learner_rollouts, 2727.269875, 370089.4748, 1000]
    - [learner_rollouts, 2716.062333, 371449.0329, 1000]
    - [learner_rollouts, 2704.945416, 371186.0284, 1000]
    - [learner_rollouts, 2737.246509, 375170.3771, 1000]
    - [learner_rollouts, 2698.015898, 372783.8137, 1000]
    - [learner_rollouts, 2747.676938, 373637.5157, 1000]
    - [learner_rollouts, 2713.985632, 374106.5314, 1000]
    - [learner_rollouts, 2698.835097, 372342.1834, 1000]
    - [learner_rollouts, 2712.010515, 371274.2646, 1000]
    - [learner_rollouts, 2703.572621, 367306.9767, 1000]
    - [learner_rollouts, 2720.266943, 372760.2467, 1000]
    - [learner_rollouts, 2669.758578, 368508.4217, 1000]
    - [learner_rollouts, 2634.89767, 364358.9609, 1000]
    - [learner_rollouts, 2693.289942, 368771.6561, 1000]
    - [learner_rollouts, 2747.174744, 377128.2238, 1000]
    - [learner_rollouts, 2610.355658, 364283.2885, 1000]
    - [learner_rollouts, 2700.400275, 372465.219, 1000]
    - [learner_rollouts, 2659.350975, 369027.682, 1000]
    - [learner_rollouts, 2751.238869, 372071.0608, 1000]
    - [learner_rollouts, 744.931858, 94134.71747, 1000]
    - [learner_rollouts, 2666.929269, 367425.231, 1000]
    - [learner_rollouts, 2779.151384, 379888.5893, 1000]
    - [learner_rollouts, 2780.92375, 376182.4035, 1000]
    - [learner_rollouts, 1162.426071, 137429.8258, 1000]
    - [learner_rollouts, 2750.035059, 366082.0618, 1000]
    - [learner_rollouts, 2672.224697, 368857.4815, 1000]
    - [learner_rollouts, 2675.905746, 369956.9507, 1000]
    - [learner_rollouts, 930.3050511, 114310.9523, 1000]
    - [learner_rollouts, 2731.654328, 375279.9467, 1000]
    - [learner_rollouts, 2673.29359, 369883.6397, 1000]
    - [learner_rollouts, 2613.325729, 363772.3857, 1000]
    - [learner_rollouts, 2724.816568, 373452.8683, 1000]
    - [learner_rollouts, 2729.190049, 374029.9277, 1000]
    - [learner_rollouts, 2798.963453, 380744.6157, 1000]
    - [learner_rollouts, 333.8759961, 80919.85631, 1000]
    - [learner_rollouts, 2665.776967, 371185.5383, 1000]
    - [learner_rollouts, 405.8793766, 95483.45688, 1000]
    - [learner_rollouts, 2662.145904, 368722.4652, 1000]
    - [learner_rollouts, 2649.912487, 368239.2993, 1000]
    - [learner_rollouts, 2657.051471, 366421.8707, 1000]
    - [learner_rollouts, 2689.264694, 373768.756, 1000]
    - [learner_rollouts, 2648.363796, 367189.1919, 1000]
    - [learner_rollouts, 2554.962926, 359090.2859, 1000]
    - [learner_rollouts, 2683.241568, 369017.2804, 1000]
    - [learner_rollouts, 2667.411583, 363911.9556, 1000]
    - [learner_rollouts, 2731.810053, 374592.5169, 1000]
    - [learner_rollouts, 2608.358247, 361138.1815, 1000]
    - [learner_rollouts, 2575.285756, 358495.8408, 1000]
    - [learner_rollouts, 2646.75456, 362608.9266, 1000]
    - [learner_rollouts, 2716.616357, 368883.489, 1000]
    - [learner_rollouts, 2711.258017, 371946.156, 1000]
wasserstein:
  w1: 0.3613985534
  w2: 0.3828032994
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 11.43269724

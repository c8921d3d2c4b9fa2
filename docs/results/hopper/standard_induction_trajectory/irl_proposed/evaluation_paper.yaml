# treward evaluate --reward runs/hopper_induction_trajectory_seed0/reward.yaml --policy runs/hopper_induction_trajectory_seed0/policy.bin --bag bags/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
reward_expression: 0.04974*foot_joint + 0.1415*rootz_vel - 81.51*foot_joint*rootz_vel + 307*rootz - 0.03717*rootz*foot_joint + 0.3145*rootz*rootz_vel - 154.5*rootz*foot_joint*rootz_vel + 272*rootx_vel + 440.3*rootz*rootx_vel + 4.459*foot_joint*rootx_vel + 7.464*rootz*foot_joint*rootx_vel + 146.9*rootz^2 + 204.7*thigh_joint^2 + 403*thigh_joint^2*rootx_vel + 284.8*leg_joint^3 - 124.1*leg_joint^2*foot_joint + 78.97*leg_joint*foot_joint - 474.7*thigh_joint*rootx_vel^2 + 178.8*leg_joint*foot_joint*rootx_vel + 372.2*rootz*thigh_joint^2
reward_parameters: 20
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
  policy_file: runs/hopper_induction_trajectory_seed0/policy.bin
  pooled:
    episodes: 5
    return_mean: 2944.120006
    return_std: 7.044202207
    mean_x_velocity: 1.945200331
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 2944.120006
        return_std: 7.044202207
        mean_x_velocity: 1.945200331
        mean_length: 1000
        returns: [2940.458388, 2933.841474, 2944.741548, 2946.308893, 2955.249728]
        x_velocities: [1.941557751, 1.934928982, 1.945803223, 1.947411157, 1.956300543]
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
return_ratio: 1.016518097
correlation:
  pearson: 0.9900626781
  pearson_without_learner: 0.9937374183
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3376.673001, 417489.6037, 1000]
    - [expert_policy_rollouts, 2278.574177, 265046.6351, 1000]
    - [expert_policy_rollouts, 3329.538441, 413268.5326, 1000]
    - [expert_policy_rollouts, 3337.329445, 414250.1074, 1000]
    - [expert_policy_rollouts, 3093.901403, 380567.9995, 1000]
    - [expert_policy_rollouts, 2153.162503, 211185.5794, 1000]
    - [expert_policy_rollouts, 2282.471357, 230593.9251, 1000]
    - [expert_policy_rollouts, 3341.770482, 412979.4467, 1000]
    - [expert_policy_rollouts, 3326.727627, 411882.223, 1000]
    - [expert_policy_rollouts, 3355.139139, 415804.8541, 1000]
    - [expert_policy_rollouts, 1960.100934, 230715.6487, 1000]
    - [expert_policy_rollouts, 2185.099435, 221380.6193, 1000]
    - [expert_policy_rollouts, 1164.691329, 165846.3372, 1000]
    - [expert_policy_rollouts, 2442.455381, 266453.8172, 1000]
    - [expert_policy_rollouts, 2221.794183, 274771.2589, 1000]
    - [expert_policy_rollouts, 3195.925888, 378661.6245, 1000]
    - [expert_policy_rollouts, 1628.532155, 207945.0979, 1000]
    - [expert_policy_rollouts, 1652.902303, 135908.635, 1000]
    - [expert_policy_rollouts, 3424.772644, 425095.5936, 1000]
    - [expert_policy_rollouts, 2252.969267, 255527.2122, 1000]
    - [expert_policy_rollouts, 2760.611227, 305803.7274, 1000]
    - [expert_policy_rollouts, 2745.665769, 312308.7513, 1000]
    - [expert_policy_rollouts, 3339.678877, 412895.043, 1000]
    - [expert_policy_rollouts, 3360.12172, 403822.6461, 1000]
    - [expert_policy_rollouts, 3311.968012, 411632.1852, 1000]
    - [expert_policy_rollouts, 3385.48181, 419739.1991, 1000]
    - [expert_policy_rollouts, 3359.814318, 414837.6226, 1000]
    - [expert_policy_rollouts, 3353.994761, 400458.9302, 1000]
    - [expert_policy_rollouts, 3354.721754, 415339.9681, 1000]
    - [expert_policy_rollouts, 1970.421182, 228282.9023, 1000]
    - [expert_policy_rollouts, 1930.886887, 257722.0023, 1000]
    - [expert_policy_rollouts, 3358.551798, 416596.8414, 1000]
    - [expert_policy_rollouts, 3353.835719, 414883.9989, 1000]
    - [expert_policy_rollouts, 3224.602785, 392533.1906, 1000]
    - [expert_policy_rollouts, 3300.719281, 402045.9141, 1000]
    - [expert_policy_rollouts, 3464.449671, 425769.7287, 1000]
    - [expert_policy_rollouts, 2813.686007, 317139.8522, 1000]
    - [expert_policy_rollouts, 3357.226103, 414785.9793, 1000]
    - [expert_policy_rollouts, 3359.154847, 415482.3506, 1000]
    - [expert_policy_rollouts, 3380.636509, 416802.4361, 1000]
    - [expert_policy_rollouts, 2060.282849, 200616.9095, 1000]
    - [expert_policy_rollouts, 2859.716902, 326632.3244, 1000]
    - [expert_policy_rollouts, 2478.485975, 287267.964, 1000]
    - [expert_policy_rollouts, 1892.086776, 212393.4206, 1000]
    - [expert_policy_rollouts, 2862.075432, 322034.27, 1000]
    - [expert_policy_rollouts, 3367.811842, 415976.7249, 1000]
    - [expert_policy_rollouts, 1280.36026, 123145.5503, 1000]
    - [expert_policy_rollouts, 3336.548365, 413358.412, 1000]
    - [expert_policy_rollouts, 2993.684184, 345430.4424, 1000]
    - [expert_policy_rollouts, 3318.432884, 413587.6449, 1000]
    - [non_expert_demos, 356.8176428, 41166.35235, 138]
    - [non_expert_demos, 524.5630916, 55177.62933, 175]
    - [non_expert_demos, 539.4126617, 58394.14397, 177]
    - [non_expert_demos, 16.02808935, 3954.91988, 23]
    - [non_expert_demos, 48.0373694, 11885.44885, 69]
    - [non_expert_demos, 548.4131757, 58292.53841, 178]
    - [non_expert_demos, 549.3959249, 57965.21591, 181]
    - [non_expert_demos, 624.7874542, 68701.04757, 207]
    - [non_expert_demos, 549.0829718, 58616.13703, 179]
    - [non_expert_demos, 552.783422, 58937.52184, 178]
    - [non_expert_demos, 19.10565975, 4261.397366, 24]
    - [non_expert_demos, 39.56042605, 9469.570056, 55]
    - [non_expert_demos, 557.0191899, 58406.44084, 180]
    - [non_expert_demos, 558.5926988, 59434.94455, 180]
    - [non_expert_demos, 502.0277962, 51242.92694, 167]
    - [non_expert_demos, 573.8676708, 58764.62258, 184]
    - [non_expert_demos, 349.484184, 37797.83001, 137]
    - [non_expert_demos, 358.5263713, 40408.78224, 140]
    - [non_expert_demos, 542.6291692, 57352.24857, 177]
    - [non_expert_demos, 553.5837508, 58947.67873, 178]
    - [learner_rollouts, 2960.197103, 383252.6859, 1000]
    - [learner_rollouts, 2971.286958, 385471.1999, 1000]
    - [learner_rollouts, 2940.423159, 380847.1646, 1000]
    - [learner_rollouts, 2955.390745, 381671.2327, 1000]
    - [learner_rollouts, 2911.924116, 377926.5273, 1000]
    - [learner_rollouts, 2950.813817, 382969.9261, 1000]
    - [learner_rollouts, 2965.31689, 384368.6963, 1000]
    - [learner_rollouts, 2945.305615, 381740.9176, 1000]
    - [learner_rollouts, 2897.186026, 374488.4703, 1000]
    - [learner_rollouts, 2968.849678, 384669.4415, 1000]
    - [learner_rollouts, 2927.734543, 379303.5621, 1000]
    - [learner_rollouts, 2933.491633, 380501.1445, 1000]
    - [learner_rollouts, 2948.653763, 382005.3407, 1000]
    - [learner_rollouts, 2945.746089, 382429.8146, 1000]
    - [learner_rollouts, 2927.442027, 380162.9292, 1000]
    - [learner_rollouts, 2948.30401, 380230.8762, 1000]
    - [learner_rollouts, 2940.99135, 381220.1592, 1000]
    - [learner_rollouts, 2960.354587, 383866.0354, 1000]
    - [learner_rollouts, 2934.935716, 380526.3034, 1000]
    - [learner_rollouts, 2967.268949, 382422.3639, 1000]
    - [learner_rollouts, 2970.308207, 384756.28, 1000]
    - [learner_rollouts, 2954.544426, 380837.0598, 1000]
    - [learner_rollouts, 2952.371617, 382900.0408, 1000]
    - [learner_rollouts, 2953.470071, 382394.3581, 1000]
    - [learner_rollouts, 2965.091728, 384063.5468, 1000]
    - [learner_rollouts, 2957.164189, 382829.2979, 1000]
    - [learner_rollouts, 2953.075155, 382091.8853, 1000]
    - [learner_rollouts, 2959.105209, 383294.3703, 1000]
    - [learner_rollouts, 2908.644913, 376211.503, 1000]
    - [learner_rollouts, 2949.613723, 383399.0707, 1000]
    - [learner_rollouts, 2977.739855, 384220.579, 1000]
    - [learner_rollouts, 2946.223371, 383193.8726, 1000]
    - [learner_rollouts, 2904.957411, 378030.6175, 1000]
    - [learner_rollouts, 2954.853275, 382536.6232, 1000]
    - [learner_rollouts, 2922.23728, 381873.8228, 1000]
    - [learner_rollouts, 2970.200903, 383735.3337, 1000]
    - [learner_rollouts, 2925.638331, 378861.4525, 1000]
    - [learner_rollouts, 2903.435452, 378028.7006, 1000]
    - [learner_rollouts, 2928.346827, 379758.8254, 1000]
    - [learner_rollouts, 2917.958802, 380054.0837, 1000]
    - [learner_rollouts, 2952.258634, 382383.9091, 1000]
    - [learner_rollouts, 2900.961041, 375460.6071, 1000]
    - [learner_rollouts, 2946.454619, 382972.9164, 1000]
    - [learner_rollouts, 2976.548293, 384588.6817, 1000]
    - [learner_rollouts, 2924.584199, 379510.7401, 1000]
    - [learner_rollouts, 2955.263138, 382121.3111, 1000]
    - [learner_rollouts, 2927.723815, 380855.9146, 1000]
    - [learner_rollouts, 2939.559334, 381971.3374, 1000]
    - [learner_rollouts, 2940.820376, 380837.0778, 1000]
    - [learner_rollouts, 2933.879363, 380889.6302, 1000]
    - [learner_rollouts, 2897.947241, 375867.6015, 1000]
    - [learner_rollouts, 2927.471291, 378380.5916, 1000]
    - [learner_rollouts, 2910.462652, 378401.3292, 1000]
    - [learner_rollouts, 2966.794966, 383599.8271, 1000]
    - [learner_rollouts, 2926.685258, 380318.9847, 1000]
    - [learner_rollouts, 2937.175162, 379893.7634, 1000]
    - [learner_rollouts, 2901.083148, 378139.293, 1000]
    - [learner_rollouts, 2956.102589, 381210.7862, 1000]
    - [learner_rollouts, 2907.444899, 378352.6522, 1000]
    - [learner_rollouts, 2932.346138, 379994.3819, 1000]
    - [learner_rollouts, 2946.873237, 380401.7865, 1000]
    - [learner_rollouts, 2932.676833, 379995.4014, 1000]
    - [learner_rollouts, 2945.157383, 380896.4985, 1000]
    - [learner_rollouts, 2975.472283, 384028.3273, 1000]
    - [learner_rollouts, 2936.442306, 381775.7894, 1000]
    - [learner_rollouts, 2948.323233, 382878.7514, 1000]
    - [learner_rollouts, 2944.013736, 380964.7081, 1000]
    - [learner_rollouts, 2947.002521, 381888.5667, 1000]
    - [learner_rollouts, 2931.403298, 381426.4569, 1000]
    - [learner_rollouts, 2948.953612, 382991.1153, 1000]
    - [learner_rollouts, 2921.766979, 379687.8789, 1000]
    - [learner_rollouts, 2966.465896, 384048.567, 1000]
    - [learner_rollouts, 2940.653838, 380886.5701, 1000]
    - [learner_rollouts, 2939.09627, 381169.8877, 1000]
    - [learner_rollouts, 2926.55685, 378218.892, 1000]
    - [learner_rollouts, 2920.508381, 378112.1052, 1000]
    - [learner_rollouts, 2936.278645, 380966.6141, 1000]
    - [learner_rollouts, 2932.615565, 379392.1607, 1000]
    - [learner_rollouts, 2937.60038, 379455.3365, 1000]
    - [learner_rollouts, 2961.17581, 384882.1471, 1000]
wasserstein:
  w1: 0.2565424475
  w2: 0.2814490146
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 17.11997711

# treward evaluate --reward runs/hopper_second_bag_induction_trajectory_seed0/reward.yaml --policy runs/hopper_second_bag_induction_trajectory_seed0/policy.bin --bag bags/hopper_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 433*rootz - 0.4048*foot_joint + 282.6*rootx_vel - 1.436*rootz*foot_joint + 464.3*rootz*rootx_vel + 2.333*foot_joint*rootx_vel + 2.201*rootz*foot_joint*rootx_vel + 0.7148*rootz_vel + 0.4789*foot_joint_vel - 8.454*rootz_vel*foot_joint_vel + 33.26*foot_joint_vel^2 + 14.09*rootz_vel*foot_joint_vel^2 + 191.9*leg_joint*foot_joint - 151.6*foot_joint*rooty_vel*foot_joint_vel + 554.6*leg_joint^3 - 478.1*rootz*leg_joint^2 - 1231*leg_joint^2*foot_joint + 278*rootz*leg_joint*foot_joint + 291.6*leg_joint*foot_joint*rootx_vel + 136.3*thigh_joint^2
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
  policy_file: runs/hopper_second_bag_induction_trajectory_seed0/policy.bin
  pooled:
    episodes: 5
    return_mean: 2769.004844
    return_std: 10.80784299
    mean_x_velocity: 1.770001327
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 2769.004844
        return_std: 10.80784299
        mean_x_velocity: 1.770001327
        mean_length: 1000
        returns: [2761.357386, 2769.883229, 2787.429262, 2770.839073, 2755.51527]
        x_velocities: [1.762356712, 1.770881852, 1.788445851, 1.771804369, 1.756517854]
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
return_ratio: 0.9361378575
learned_return_gap: -22671.90829
correlation:
  pearson: 0.6869026638
  pearson_without_learner: 0.6322564354
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3376.673001, 425080.6657, 1000]
    - [expert_policy_rollouts, 2278.574177, 26898.28765, 1000]
    - [expert_policy_rollouts, 3329.538441, 420433.5479, 1000]
    - [expert_policy_rollouts, 3337.329445, 421827.6613, 1000]
    - [expert_policy_rollouts, 3093.901403, 370172.5649, 1000]
    - [expert_policy_rollouts, 2153.162503, -196011.2226, 1000]
    - [expert_policy_rollouts, 2282.471357, -176879.7668, 1000]
    - [expert_policy_rollouts, 3341.770482, 420633.1785, 1000]
    - [expert_policy_rollouts, 3326.727627, 420085.2115, 1000]
    - [expert_policy_rollouts, 3355.139139, 424018.1764, 1000]
    - [expert_policy_rollouts, 1960.100934, -83557.28489, 1000]
    - [expert_policy_rollouts, 2185.099435, -183496.2074, 1000]
    - [expert_policy_rollouts, 1164.691329, 198277.6857, 1000]
    - [expert_policy_rollouts, 2442.455381, -67689.99504, 1000]
    - [expert_policy_rollouts, 2221.794183, 275207.7987, 1000]
    - [expert_policy_rollouts, 3195.925888, 238757.0465, 1000]
    - [expert_policy_rollouts, 1628.532155, -83293.66341, 1000]
    - [expert_policy_rollouts, 1652.902303, -449860.3083, 1000]
    - [expert_policy_rollouts, 3424.772644, 427661.959, 1000]
    - [expert_policy_rollouts, 2252.969267, -134763.3881, 1000]
    - [expert_policy_rollouts, 2760.611227, 37025.70254, 1000]
    - [expert_policy_rollouts, 2745.665769, 62263.18358, 1000]
    - [expert_policy_rollouts, 3339.678877, 420447.1972, 1000]
    - [expert_policy_rollouts, 3360.12172, 348724.4736, 1000]
    - [expert_policy_rollouts, 3311.968012, 419540.1075, 1000]
    - [expert_policy_rollouts, 3385.48181, 426887.4087, 1000]
    - [expert_policy_rollouts, 3359.814318, 422173.6799, 1000]
    - [expert_policy_rollouts, 3353.994761, 310623.4142, 1000]
    - [expert_policy_rollouts, 3354.721754, 422832.5517, 1000]
    - [expert_policy_rollouts, 1970.421182, -87484.77502, 1000]
    - [expert_policy_rollouts, 1930.886887, 333126.4548, 1000]
    - [expert_policy_rollouts, 3358.551798, 423485.1542, 1000]
    - [expert_policy_rollouts, 3353.835719, 422922.8535, 1000]
    - [expert_policy_rollouts, 3224.602785, 399310.8641, 1000]
    - [expert_policy_rollouts, 3300.719281, 370518.8941, 1000]
    - [expert_policy_rollouts, 3464.449671, 425316.9906, 1000]
    - [expert_policy_rollouts, 2813.686007, 73616.35473, 1000]
    - [expert_policy_rollouts, 3357.226103, 422423.0338, 1000]
    - [expert_policy_rollouts, 3359.154847, 422931.3578, 1000]
    - [expert_policy_rollouts, 3380.636509, 424238.6789, 1000]
    - [expert_policy_rollouts, 2060.282849, -230562.1749, 1000]
    - [expert_policy_rollouts, 2859.716902, 117105.5158, 1000]
    - [expert_policy_rollouts, 2478.485975, 113514.7513, 1000]
    - [expert_policy_rollouts, 1892.086776, 352449.1188, 1000]
    - [expert_policy_rollouts, 2862.075432, 24318.10226, 1000]
    - [expert_policy_rollouts, 3367.811842, 423114.1504, 1000]
    - [expert_policy_rollouts, 1280.36026, 324815.6462, 1000]
    - [expert_policy_rollouts, 3336.548365, 420884.9363, 1000]
    - [expert_policy_rollouts, 2993.684184, 169111.2255, 1000]
    - [expert_policy_rollouts, 3318.432884, 420619.9961, 1000]
    - [non_expert_demos, 556.9977292, 55660.19518, 179]
    - [non_expert_demos, 563.5390463, 55600.9636, 181]
    - [non_expert_demos, 532.4184912, 53026.18369, 173]
    - [non_expert_demos, 548.6035518, 54803.3138, 178]
    - [non_expert_demos, 555.0087497, 54550.49463, 180]
    - [non_expert_demos, 545.3629629, 53832.68063, 176]
    - [non_expert_demos, 550.9247233, 54995.93464, 179]
    - [non_expert_demos, 533.737615, 52881.30525, 173]
    - [non_expert_demos, 578.5593362, 57983.15596, 194]
    - [non_expert_demos, 547.7596433, 53853.81097, 177]
    - [non_expert_demos, 538.8421734, 53634.14022, 173]
    - [non_expert_demos, 579.2715166, 57046.15891, 190]
    - [non_expert_demos, 541.9794559, 53333.03754, 177]
    - [non_expert_demos, 511.3790429, 45601.27674, 171]
    - [non_expert_demos, 18.39874232, 4601.688751, 24]
    - [non_expert_demos, 40.88696876, 10701.65596, 56]
    - [non_expert_demos, 547.7868048, 53261.9514, 178]
    - [non_expert_demos, 557.0177195, 55581.23344, 180]
    - [non_expert_demos, 547.3654577, 54868.48873, 178]
    - [non_expert_demos, 60.93454489, 15588.80938, 80]
    - [learner_rollouts, 2778.837165, 395838.9285, 1000]
    - [learner_rollouts, 2752.622815, 389744.2832, 1000]
    - [learner_rollouts, 2774.600983, 395014.7828, 1000]
    - [learner_rollouts, 2747.08619, 391529.3554, 1000]
    - [learner_rollouts, 2741.464519, 387743.3807, 1000]
    - [learner_rollouts, 2775.778347, 393156.309, 1000]
    - [learner_rollouts, 2773.347893, 392992.5647, 1000]
    - [learner_rollouts, 2735.490499, 391101.1008, 1000]
    - [learner_rollouts, 2773.738154, 393493.5053, 1000]
    - [learner_rollouts, 2750.309607, 394058.3902, 1000]
    - [learner_rollouts, 2766.019829, 391314.0149, 1000]
    - [learner_rollouts, 2790.086776, 395186.8371, 1000]
    - [learner_rollouts, 2738.581948, 390838.0384, 1000]
    - [learner_rollouts, 2749.670032, 389900.4429, 1000]
    - [learner_rollouts, 2746.649153, 391508.7138, 1000]
    - [learner_rollouts, 2758.586796, 394244.2277, 1000]
    - [learner_rollouts, 2808.783862, 397037.8084, 1000]
    - [learner_rollouts, 2789.073413, 395463.2211, 1000]
    - [learner_rollouts, 2759.932406, 390717.0496, 1000]
    - [learner_rollouts, 2823.423275, 397111.4462, 1000]
    - [learner_rollouts, 2765.673186, 392492.4803, 1000]
    - [learner_rollouts, 2781.607542, 394123.3472, 1000]
    - [learner_rollouts, 2805.934077, 395981.2192, 1000]
    - [learner_rollouts, 2813.271302, 396712.1033, 1000]
    - [learner_rollouts, 2781.33422, 395494.4219, 1000]
    - [learner_rollouts, 2753.282119, 394163.1118, 1000]
    - [learner_rollouts, 2817.354205, 397115.1287, 1000]
    - [learner_rollouts, 2783.830214, 394853.1165, 1000]
    - [learner_rollouts, 2767.126614, 392716.553, 1000]
    - [learner_rollouts, 2804.620739, 398241.3876, 1000]
    - [learner_rollouts, 2757.811504, 394009.2833, 1000]
    - [learner_rollouts, 2775.975731, 390994.3435, 1000]
    - [learner_rollouts, 2763.505287, 391061.3322, 1000]
    - [learner_rollouts, 2773.759522, 391705.0714, 1000]
    - [learner_rollouts, 2763.593253, 391273.3877, 1000]
    - [learner_rollouts, 2756.903475, 393838.4363, 1000]
    - [learner_rollouts, 2757.724627, 394536.9256, 1000]
    - [learner_rollouts, 2783.996544, 395438.484, 1000]
    - [learner_rollouts, 2748.404636, 390444.8351, 1000]
    - [learner_rollouts, 2758.279491, 393171.6234, 1000]
    - [learner_rollouts, 2800.989371, 395830.3234, 1000]
    - [learner_rollouts, 2787.822932, 394259.1182, 1000]
    - [learner_rollouts, 2752.155325, 392139.3878, 1000]
    - [learner_rollouts, 2766.304229, 392825.1812, 1000]
    - [learner_rollouts, 2784.715839, 392559.6156, 1000]
    - [learner_rollouts, 2765.738528, 391937.8015, 1000]
    - [learner_rollouts, 2822.37521, 397267.3662, 1000]
    - [learner_rollouts, 2753.616139, 392393.8556, 1000]
    - [learner_rollouts, 2759.253423, 392292.8868, 1000]
    - [learner_rollouts, 2746.628329, 391529.7782, 1000]
    - [learner_rollouts, 2745.461953, 391470.1452, 1000]
    - [learner_rollouts, 2786.096649, 395449.2644, 1000]
    - [learner_rollouts, 2783.714127, 392142.0064, 1000]
    - [learner_rollouts, 2801.73963, 399541.5182, 1000]
    - [learner_rollouts, 2776.306717, 393263.8816, 1000]
    - [learner_rollouts, 2779.648116, 396861.0614, 1000]
    - [learner_rollouts, 2762.029266, 391766.5763, 1000]
    - [learner_rollouts, 2802.683284, 395760.6955, 1000]
    - [learner_rollouts, 2777.090798, 395412.3049, 1000]
    - [learner_rollouts, 2817.217214, 394795.2949, 1000]
    - [learner_rollouts, 2772.35802, 395261.0127, 1000]
    - [learner_rollouts, 2798.501442, 397237.9075, 1000]
    - [learner_rollouts, 2783.995578, 393749.945, 1000]
    - [learner_rollouts, 2759.239309, 390543.2732, 1000]
    - [learner_rollouts, 2814.160317, 395620.5407, 1000]
    - [learner_rollouts, 2762.762317, 392152.9452, 1000]
    - [learner_rollouts, 2784.299361, 392812.9819, 1000]
    - [learner_rollouts, 2755.044969, 394522.7219, 1000]
    - [learner_rollouts, 2778.29271, 391888.8879, 1000]
    - [learner_rollouts, 2750.928561, 391495.171, 1000]
    - [learner_rollouts, 2792.673128, 397779.7291, 1000]
    - [learner_rollouts, 2778.601293, 392380.3789, 1000]
    - [learner_rollouts, 2768.564, 394616.8178, 1000]
    - [learner_rollouts, 2777.063568, 394873.2579, 1000]
    - [learner_rollouts, 2799.757327, 397339.3926, 1000]
    - [learner_rollouts, 2792.744029, 394931.6449, 1000]
    - [learner_rollouts, 2750.534442, 391436.2428, 1000]
    - [learner_rollouts, 2744.703648, 392735.3244, 1000]
    - [learner_rollouts, 2755.849756, 392955.431, 1000]
    - [learner_rollouts, 2788.160912, 397062.3518, 1000]
wasserstein:
  w1: 0.2830181063
  w2: 0.3068180576
  states_per_set: 1000
  expert_states_available: 87128
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 14.62782355

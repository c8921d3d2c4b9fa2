# treward evaluate --reward /work/main/runs/results_half_cheetah_standard/amend_x0.5.yaml --policy /work/main/runs/results_half_cheetah_standard/amend_x0.5/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: 30.86*rootx_vel - 1.915*rooty_vel + 1.025*ffoot_vel - 27.33*rootx_vel*rooty_vel - 52.46*rootx_vel*ffoot_vel - 37.91*rooty_vel*ffoot_vel - 74.71*rootx_vel*rooty_vel*ffoot_vel - 7.284*ffoot + 15.14*ffoot*rootx_vel + 53.35*rootx_vel^2 - 0.6045*ffoot*rootx_vel^2 + 156.8*rootx_vel^3
reward_parameters: 12
config:
  episodes: 10
  seeds: 3
  seed_base: 3000000
  correlation_trajectories: 3
  wasserstein_states: 1000
  wasserstein_seed: 0
  max_episode_steps: 1000
  terminate_when_unhealthy: true
  actions: deterministic
learner:
  policy_file: /work/main/runs/results_half_cheetah_standard/amend_x0.5/policy.bin
  pooled:
    episodes: 30
    return_mean: 2548.92402
    return_std: 765.1226528
    mean_x_velocity: 2.936175365
    mean_length: 1000
  std_of_seed_means: 180.3790786
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2566.218306
        return_std: 840.6914951
        mean_x_velocity: 2.953472727
        mean_length: 1000
        returns: [1593.592514, 2980.753945, 368.5285091, 3079.475293, 2928.667803, 2983.547385, 2899.253249, 2865.695781, 3034.874927, 2927.793658]
        x_velocities: [1.945052268, 3.384345676, 0.6686284247, 3.479940924, 3.333939284, 3.387544573, 3.298045238, 3.267587326, 3.437251725, 3.332391828]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2319.866807
        return_std: 895.5264092
        mean_x_velocity: 2.699502127
        mean_length: 1000
        returns: [1270.042841, 3019.607592, 1052.060137, 2943.649893, 3007.866239, 623.6474899, 2919.454123, 2768.954664, 2977.046736, 2616.338351]
        x_velocities: [1.604597639, 3.421385709, 1.377949302, 3.348327689, 3.412871095, 0.9354798722, 3.323144596, 3.173405426, 3.380439524, 3.017420414]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2760.686946
        return_std: 387.1672071
        mean_x_velocity: 3.155551243
        mean_length: 1000
        returns: [3089.134233, 2835.087462, 2489.862472, 1731.823896, 2995.595391, 2944.319232, 2822.764584, 2893.565847, 2675.299107, 3129.41723]
        x_velocities: [3.493180851, 3.233208109, 2.869327484, 2.086769892, 3.395361042, 3.351753627, 3.22206881, 3.29335606, 3.076141946, 3.534344609]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/half_cheetah_expert.bin
  pooled:
    episodes: 30
    return_mean: 5638.136675
    return_std: 62.09803982
    mean_x_velocity: 6.056317088
    mean_length: 1000
  std_of_seed_means: 29.96361454
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 5651.374388
        return_std: 56.24494592
        mean_x_velocity: 6.069762902
        mean_length: 1000
        returns: [5676.593811, 5643.318807, 5496.999396, 5622.574324, 5657.449815, 5700.364115, 5682.694881, 5687.123737, 5655.784072, 5690.840922]
        x_velocities: [6.095223524, 6.061172098, 5.914002176, 6.039285093, 6.080414131, 6.116858028, 6.101440383, 6.105378677, 6.074576736, 6.109278173]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 5596.656673
        return_std: 41.47044008
        mean_x_velocity: 6.014246604
        mean_length: 1000
        returns: [5576.627735, 5612.168546, 5536.456805, 5562.307594, 5640.456278, 5586.047166, 5612.113418, 5664.252791, 5539.253869, 5636.882523]
        x_velocities: [5.990944153, 6.029763131, 5.954547227, 5.978321094, 6.062438574, 6.004288572, 6.028139615, 6.082491136, 5.959299591, 6.052232947]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 5666.378965
        return_std: 63.18032699
        mean_x_velocity: 6.084941756
        mean_length: 1000
        returns: [5664.658684, 5593.942654, 5787.609218, 5549.674952, 5664.470317, 5666.862458, 5693.29053, 5699.941627, 5718.788679, 5624.550528]
        x_velocities: [6.085056786, 6.012900454, 6.206409823, 5.967540482, 6.08554525, 6.083151343, 6.110857548, 6.119938661, 6.13742603, 6.040591188]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 100
  return_mean: 5260.170677
  return_std: 68.52549585
expert_reference: expert_demos
expert_return: 5260.170677
return_ratio: 0.4845705921
correlation:
  pearson: 0.9995528252
  pearson_without_learner: 1
  trajectories: 3
  mix:
    expert_policy_rollouts: 1
    non_expert_policy_rollouts: 1
    learner_rollouts: 1
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 37361.80634, 1000]
    - [non_expert_policy_rollouts, 2253.048671, -2178.551178, 1000]
    - [learner_rollouts, 2941.712757, 7039.515481, 1000]
wasserstein:
  w1: 1.223636958
  w2: 1.281358107
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 5.068777102

# treward evaluate --reward /work/main/runs/results_half_cheetah_standard/amend_x2.yaml --policy /work/main/runs/results_half_cheetah_standard/amend_x2/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: 123.4*rootx_vel - 1.915*rooty_vel + 1.025*ffoot_vel - 27.33*rootx_vel*rooty_vel - 52.46*rootx_vel*ffoot_vel - 37.91*rooty_vel*ffoot_vel - 74.71*rootx_vel*rooty_vel*ffoot_vel - 7.284*ffoot + 15.14*ffoot*rootx_vel + 53.35*rootx_vel^2 - 0.6045*ffoot*rootx_vel^2 + 156.8*rootx_vel^3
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
  policy_file: /work/main/runs/results_half_cheetah_standard/amend_x2/policy.bin
  pooled:
    episodes: 30
    return_mean: 3322.642126
    return_std: 22.0905609
    mean_x_velocity: 3.650851439
    mean_length: 1000
  std_of_seed_means: 6.492978613
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3320.834171
        return_std: 24.7589987
        mean_x_velocity: 3.649068035
        mean_length: 1000
        returns: [3294.699101, 3347.779211, 3321.91202, 3353.683217, 3348.051637, 3288.433374, 3316.716505, 3332.514892, 3324.725423, 3279.826329]
        x_velocities: [3.623202708, 3.675806714, 3.650781714, 3.682511882, 3.674885856, 3.617210685, 3.644297467, 3.659762537, 3.653124776, 3.609096011]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3315.749526
        return_std: 17.27590782
        mean_x_velocity: 3.644261702
        mean_length: 1000
        returns: [3286.464306, 3311.700796, 3302.658882, 3301.676981, 3316.958865, 3333.456077, 3340.254837, 3317.085405, 3342.327816, 3304.911292]
        x_velocities: [3.614857958, 3.641016264, 3.630759023, 3.630227303, 3.644317665, 3.6626828, 3.669249879, 3.647034879, 3.669934989, 3.632536255]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3331.342682
        return_std: 20.64067153
        mean_x_velocity: 3.65922458
        mean_length: 1000
        returns: [3342.447539, 3350.680203, 3362.026808, 3303.800999, 3303.153542, 3320.56817, 3348.999229, 3317.091159, 3314.503614, 3350.155556]
        x_velocities: [3.669909677, 3.677284742, 3.689159741, 3.630609588, 3.629675894, 3.648936413, 3.677974736, 3.646635825, 3.644052998, 3.678006186]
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
return_ratio: 0.6316605164
correlation:
  pearson: 0.998279827
  pearson_without_learner: 1
  trajectories: 3
  mix:
    expert_policy_rollouts: 1
    non_expert_policy_rollouts: 1
    learner_rollouts: 1
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 73477.66987, 1000]
    - [non_expert_policy_rollouts, 2253.048671, -7154.911574, 1000]
    - [learner_rollouts, 3341.637386, 14586.30704, 1000]
wasserstein:
  w1: 1.199381225
  w2: 1.216276931
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 8.38860282

# treward evaluate --reward none --policy runs/hopper_gt_s0/policy.bin --bag hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
reward_expression: none (SAC on the task's ground-truth reward)
reward_parameters: 0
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
  policy_file: runs/hopper_gt_s0/policy.bin
  pooled:
    episodes: 5
    return_mean: 2918.498896
    return_std: 622.1023497
    mean_x_velocity: 2.051384365
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 2918.498896
        return_std: 622.1023497
        mean_x_velocity: 2.051384365
        mean_length: 1000
        returns: [3250.327612, 3224.585887, 3218.071732, 1674.489877, 3225.019369]
        x_velocities: [2.251301959, 2.225561381, 2.219044299, 1.335032069, 2.225982118]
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
return_ratio: 1.00767188
correlation:
  pearson: .nan
  note: no learned reward (a run on the ground-truth reward)
  pearson_without_learner: .nan
  note_without_learner: no learned reward (a run on the ground-truth reward)
  trajectories: 0
  mix:
    {}
  learned_return: none (no learned reward)
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    []
wasserstein:
  w1: 4.377249573
  w2: 5.080995579
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 1.749019913

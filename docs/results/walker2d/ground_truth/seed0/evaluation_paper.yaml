# treward evaluate --reward none --policy runs/walker_gt_s0/policy.bin --bag walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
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
  policy_file: runs/walker_gt_s0/policy.bin
  pooled:
    episodes: 5
    return_mean: 3038.804372
    return_std: 1332.098776
    mean_x_velocity: 2.23494431
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 3038.804372
        return_std: 1332.098776
        mean_x_velocity: 2.23494431
        mean_length: 1000
        returns: [3468.13247, 397.7061493, 3542.797916, 3877.636115, 3907.749207]
        x_velocities: [2.537880126, 0.3003478978, 2.545491327, 2.880348955, 2.910653244]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/walker2d_expert.bin
  pooled:
    episodes: 5
    return_mean: 3922.563306
    return_std: 128.7411629
    mean_x_velocity: 2.934419496
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 3922.563306
        return_std: 128.7411629
        mean_x_velocity: 2.934419496
        mean_length: 1000
        returns: [3967.516169, 3977.583326, 3974.111679, 4025.25, 3668.355358]
        x_velocities: [2.970523203, 2.980584019, 2.977105562, 3.02824487, 2.715639827]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 150
  return_mean: 3757.410198
  return_std: 795.5161356
expert_reference: expert_demos
expert_return: 3757.410198
return_ratio: 0.8087497003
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
  w1: 4.049733156
  w2: 4.46486977
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 2.19276257

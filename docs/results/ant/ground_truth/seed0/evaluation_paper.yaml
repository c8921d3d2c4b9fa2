# treward evaluate --reward none --policy runs/gt_ant_s0/policy.bin --bag ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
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
  policy_file: runs/gt_ant_s0/policy.bin
  pooled:
    episodes: 5
    return_mean: 945.1902468
    return_std: 7.865316723
    mean_x_velocity: 0.0332102303
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 945.1902468
        return_std: 7.865316723
        mean_x_velocity: 0.0332102303
        mean_length: 1000
        returns: [935.8403424, 942.8506409, 958.6514133, 940.2026398, 948.4061977]
        x_velocities: [0.05480598118, 0.02364011195, 0.03647381973, 0.02085970946, 0.03027152918]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/ant_expert.bin
  pooled:
    episodes: 5
    return_mean: 4362.108686
    return_std: 152.3521516
    mean_x_velocity: 4.484587773
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 4362.108686
        return_std: 152.3521516
        mean_x_velocity: 4.484587773
        mean_length: 1000
        returns: [4469.453649, 4083.194095, 4364.708893, 4367.670946, 4525.515848]
        x_velocities: [4.587168485, 4.203450928, 4.475345429, 4.496114976, 4.660859047]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 150
  return_mean: 4082.627527
  return_std: 942.6007656
expert_reference: expert_demos
expert_return: 4082.627527
return_ratio: 0.23151518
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
  w1: 8.365767304
  w2: 8.534488392
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 4.666720656

# treward evaluate --reward none --policy runs/hc_gt_s0/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: none (SAC on the task's ground-truth reward)
reward_parameters: 0
config:
  protocol: gymnasium
  episodes: 10
  seeds: 3
  seed_base: 3000000
  correlation_trajectories: 150
  wasserstein_states: 1000
  wasserstein_seed: 0
  max_episode_steps: 1000
  terminate_when_unhealthy: true
  actions: deterministic
learner:
  policy_file: runs/hc_gt_s0/policy.bin
  pooled:
    episodes: 30
    return_mean: 5825.26072
    return_std: 66.6376555
    mean_x_velocity: 6.25339693
    mean_length: 1000
  std_of_seed_means: 14.29336987
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 5845.293785
        return_std: 74.37694961
        mean_x_velocity: 6.274423815
        mean_length: 1000
        returns: [5975.073085, 5795.495066, 5834.056849, 5891.416317, 5956.102347, 5853.917912, 5847.491558, 5728.801994, 5767.7627, 5802.820019]
        x_velocities: [6.407740859, 6.222277901, 6.265641048, 6.320492983, 6.385169485, 6.282123512, 6.276469725, 6.154722557, 6.197341371, 6.232258714]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 5817.580398
        return_std: 67.17430246
        mean_x_velocity: 6.245107327
        mean_length: 1000
        returns: [5855.545848, 5841.344326, 5672.214365, 5879.163232, 5743.064648, 5829.714262, 5890.615409, 5847.705376, 5753.094365, 5863.342145]
        x_velocities: [6.286339656, 6.269622203, 6.096725491, 6.307607202, 6.168056366, 6.257697102, 6.318827693, 6.274860831, 6.180389049, 6.290947675]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 5812.907978
        return_std: 51.61891691
        mean_x_velocity: 6.240659649
        mean_length: 1000
        returns: [5764.813443, 5815.399546, 5889.940585, 5856.626287, 5815.685047, 5788.284509, 5833.646199, 5841.55523, 5829.914455, 5693.214477]
        x_velocities: [6.193759419, 6.245897972, 6.319231309, 6.284489494, 6.243756883, 6.215141172, 6.260005271, 6.270038725, 6.254007026, 6.120269218]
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
return_ratio: 1.107428081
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
  w1: 3.713585692
  w2: 3.78730598
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 6.071857205

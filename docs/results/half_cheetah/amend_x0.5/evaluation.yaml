# treward evaluate --reward /work/main/runs/results_half_cheetah/amend_x0.5.yaml --policy /work/main/runs/results_half_cheetah/amend_x0.5/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: 0.4394*rootz - 0.04874*rooty + 0.2716*bthigh - 0.2631*bshin - 0.2425*bfoot + 0.7987*fthigh + 0.4096*fshin + 0.5865*ffoot + 0.9782*rootx_vel + 0.5169*rootz_vel - 0.8095*rooty_vel + 0.6939*bthigh_vel + 0.5788*bshin_vel - 0.4904*bfoot_vel + 0.7409*fthigh_vel - 0.7145*fshin_vel + 0.682*ffoot_vel
reward_parameters: 17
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
  policy_file: /work/main/runs/results_half_cheetah/amend_x0.5/policy.bin
  pooled:
    episodes: 30
    return_mean: 1675.645453
    return_std: 44.34634005
    mean_x_velocity: 2.109480522
    mean_length: 1000
  std_of_seed_means: 21.99505181
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1702.831094
        return_std: 25.94543806
        mean_x_velocity: 2.137428064
        mean_length: 1000
        returns: [1723.200203, 1706.116969, 1748.158651, 1685.385938, 1710.828084, 1643.181389, 1701.721685, 1689.44248, 1714.481684, 1705.793851]
        x_velocities: [2.155016921, 2.139598683, 2.185143468, 2.119464164, 2.145208775, 2.079661701, 2.13557917, 2.12470388, 2.149913683, 2.139990194]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1648.961446
        return_std: 35.31540589
        mean_x_velocity: 2.0827257
        mean_length: 1000
        returns: [1602.973409, 1636.736102, 1604.283433, 1703.961559, 1692.980541, 1682.78176, 1637.665427, 1639.328357, 1674.814092, 1614.08978]
        x_velocities: [2.037983706, 2.070553662, 2.039166537, 2.138666615, 2.129081105, 2.114711615, 2.071362881, 2.0732994, 2.105950135, 2.046481339]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1675.143819
        return_std: 50.28024528
        mean_x_velocity: 2.108287803
        mean_length: 1000
        returns: [1581.175671, 1655.191919, 1674.203984, 1615.647821, 1664.221443, 1654.441243, 1716.257285, 1710.578404, 1757.777218, 1721.943199]
        x_velocities: [2.016109106, 2.087201401, 2.10686964, 2.046183615, 2.099307998, 2.089177799, 2.149353473, 2.143619234, 2.190666481, 2.15438928]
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
return_ratio: 0.3185534378
correlation:
  pearson: 0.3182367086
  trajectories: 3
  mix:
    expert_policy_rollouts: 1
    non_expert_policy_rollouts: 1
    learner_rollouts: 1
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 322.7202372, 1000]
    - [non_expert_policy_rollouts, 2253.048671, -3044.442248, 1000]
    - [learner_rollouts, 1552.051377, 473.3646101, 1000]
wasserstein:
  w1: 5.605061247
  w2: 5.722207723
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 4.661805969

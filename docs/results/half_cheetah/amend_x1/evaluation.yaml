# treward evaluate --reward /work/main/runs/results_half_cheetah/amend_x1.yaml --policy /work/main/runs/results_half_cheetah/amend_x1/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: 0.4394*rootz - 0.04874*rooty + 0.2716*bthigh - 0.2631*bshin - 0.2425*bfoot + 0.7987*fthigh + 0.4096*fshin + 0.5865*ffoot + 1.956*rootx_vel + 0.5169*rootz_vel - 0.8095*rooty_vel + 0.6939*bthigh_vel + 0.5788*bshin_vel - 0.4904*bfoot_vel + 0.7409*fthigh_vel - 0.7145*fshin_vel + 0.682*ffoot_vel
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
  policy_file: /work/main/runs/results_half_cheetah/amend_x1/policy.bin
  pooled:
    episodes: 30
    return_mean: 2663.425532
    return_std: 35.68026822
    mean_x_velocity: 3.043441679
    mean_length: 1000
  std_of_seed_means: 12.43246049
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2667.351775
        return_std: 39.3408011
        mean_x_velocity: 3.047551906
        mean_length: 1000
        returns: [2665.515746, 2769.996227, 2676.71697, 2633.188744, 2657.740112, 2683.04204, 2620.814633, 2668.882493, 2633.178226, 2664.442561]
        x_velocities: [3.045556184, 3.151152029, 3.054560612, 3.012207741, 3.040710151, 3.063696433, 2.999069848, 3.047910916, 3.014662979, 3.04599217]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2676.304499
        return_std: 32.12195855
        mean_x_velocity: 3.056555034
        mean_length: 1000
        returns: [2620.395429, 2660.666108, 2712.44629, 2681.098872, 2638.608649, 2662.395462, 2694.69055, 2672.790758, 2683.649892, 2736.302976]
        x_velocities: [2.999518663, 3.040917985, 3.092142463, 3.063168365, 3.018812432, 3.040544274, 3.07542745, 3.052464077, 3.065719692, 3.116834939]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2646.620323
        return_std: 27.85727101
        mean_x_velocity: 3.026218096
        mean_length: 1000
        returns: [2662.997165, 2634.12866, 2626.281045, 2603.87194, 2658.505359, 2652.0263, 2707.094115, 2625.980861, 2668.143271, 2627.174512]
        x_velocities: [3.043547503, 3.013766422, 3.004503661, 2.984445373, 3.039798504, 3.03181158, 3.085328995, 3.004200182, 3.047619746, 3.00715899]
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
return_ratio: 0.5063382342
correlation:
  pearson: 0.9101458645
  trajectories: 3
  mix:
    expert_policy_rollouts: 1
    non_expert_policy_rollouts: 1
    learner_rollouts: 1
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 623.9843738, 1000]
    - [non_expert_policy_rollouts, 2253.048671, -5474.2894, 1000]
    - [learner_rollouts, 2700.557808, -2286.657911, 1000]
wasserstein:
  w1: 4.278235045
  w2: 4.345194379
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 2.921494572

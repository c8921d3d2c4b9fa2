# treward evaluate --reward /work/main/runs/results_half_cheetah/amend_x2.yaml --policy /work/main/runs/results_half_cheetah/amend_x2/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: 0.4394*rootz - 0.04874*rooty + 0.2716*bthigh - 0.2631*bshin - 0.2425*bfoot + 0.7987*fthigh + 0.4096*fshin + 0.5865*ffoot + 3.913*rootx_vel + 0.5169*rootz_vel - 0.8095*rooty_vel + 0.6939*bthigh_vel + 0.5788*bshin_vel - 0.4904*bfoot_vel + 0.7409*fthigh_vel - 0.7145*fshin_vel + 0.682*ffoot_vel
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
  policy_file: /work/main/runs/results_half_cheetah/amend_x2/policy.bin
  pooled:
    episodes: 30
    return_mean: 2818.559805
    return_std: 43.87124298
    mean_x_velocity: 3.179864174
    mean_length: 1000
  std_of_seed_means: 3.181139867
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2820.496987
        return_std: 52.97269381
        mean_x_velocity: 3.182381193
        mean_length: 1000
        returns: [2858.878261, 2818.448821, 2801.426614, 2774.465071, 2740.405166, 2846.650848, 2736.468142, 2860.340315, 2871.630835, 2896.255796]
        x_velocities: [3.222773947, 3.182392411, 3.164436457, 3.133908612, 3.10343813, 3.207752766, 3.095993455, 3.2247068, 3.232307931, 3.256101424]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2821.1076
        return_std: 36.2836181
        mean_x_velocity: 3.182587342
        mean_length: 1000
        returns: [2888.857734, 2848.525316, 2813.496899, 2863.37564, 2752.28728, 2800.892505, 2825.415969, 2796.60251, 2809.648587, 2811.973563]
        x_velocities: [3.251600727, 3.210132108, 3.177503894, 3.228699989, 3.110835814, 3.1600674, 3.184843718, 3.161597501, 3.167715424, 3.172876843]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2814.074828
        return_std: 40.26278302
        mean_x_velocity: 3.174623986
        mean_length: 1000
        returns: [2791.464149, 2817.480998, 2743.185667, 2841.778175, 2826.621933, 2853.154252, 2874.219115, 2749.719899, 2808.529716, 2834.594377]
        x_velocities: [3.152055923, 3.1769591, 3.101904926, 3.202647458, 3.187289668, 3.213717153, 3.235175232, 3.1118914, 3.168165037, 3.196433963]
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
return_ratio: 0.535830485
correlation:
  pearson: 0.984908162
  trajectories: 3
  mix:
    expert_policy_rollouts: 1
    non_expert_policy_rollouts: 1
    learner_rollouts: 1
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 1226.512647, 1000]
    - [non_expert_policy_rollouts, 2253.048671, -10333.9837, 1000]
    - [learner_rollouts, 2787.547356, -6598.178246, 1000]
wasserstein:
  w1: 4.019010194
  w2: 4.066669534
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 2.664360862

# treward evaluate --reward /work/main/runs/results_half_cheetah_standard/amend_x1.yaml --policy /work/main/runs/results_half_cheetah_standard/amend_x1/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: 61.72*rootx_vel - 1.915*rooty_vel + 1.025*ffoot_vel - 27.33*rootx_vel*rooty_vel - 52.46*rootx_vel*ffoot_vel - 37.91*rooty_vel*ffoot_vel - 74.71*rootx_vel*rooty_vel*ffoot_vel - 7.284*ffoot + 15.14*ffoot*rootx_vel + 53.35*rootx_vel^2 - 0.6045*ffoot*rootx_vel^2 + 156.8*rootx_vel^3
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
  policy_file: /work/main/runs/results_half_cheetah_standard/amend_x1/policy.bin
  pooled:
    episodes: 30
    return_mean: 2828.320482
    return_std: 396.7163217
    mean_x_velocity: 3.195548651
    mean_length: 1000
  std_of_seed_means: 64.88492357
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2760.88507
        return_std: 445.3009338
        mean_x_velocity: 3.127572725
        mean_length: 1000
        returns: [1446.583009, 2936.136581, 2909.523114, 2967.174931, 2875.061201, 2957.02437, 2927.098708, 2945.285445, 2962.930727, 2682.032616]
        x_velocities: [1.813035577, 3.300890787, 3.2775747, 3.334978031, 3.237688116, 3.325780011, 3.295969728, 3.313363869, 3.329419651, 3.047026779]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2915.930942
        return_std: 186.9310596
        mean_x_velocity: 3.284207136
        mean_length: 1000
        returns: [3026.70006, 2921.433261, 2368.688292, 2939.738739, 2937.653927, 3054.587603, 3014.883415, 2953.808102, 2963.097, 2978.719018]
        x_velocities: [3.397621601, 3.289975995, 2.734396594, 3.310496111, 3.307529996, 3.42320062, 3.383693997, 3.318193714, 3.329848764, 3.347113971]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2808.145435
        return_std: 475.6944577
        mean_x_velocity: 3.174866092
        mean_length: 1000
        returns: [3001.896812, 2937.211198, 2912.142045, 2998.918237, 1384.802604, 2965.338268, 2927.372358, 2970.473468, 2953.455563, 3029.843798]
        x_velocities: [3.368652396, 3.301418877, 3.2796281, 3.368636906, 1.748329492, 3.334138434, 3.290272148, 3.337147407, 3.320533571, 3.39990359]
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
return_ratio: 0.5376860669
correlation:
  pearson: 0.9875671404
  pearson_without_learner: 1
  trajectories: 3
  mix:
    expert_policy_rollouts: 1
    non_expert_policy_rollouts: 1
    learner_rollouts: 1
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 49400.42752, 1000]
    - [non_expert_policy_rollouts, 2253.048671, -3837.337977, 1000]
    - [learner_rollouts, 1295.957221, -7294.007552, 1000]
wasserstein:
  w1: 1.351349548
  w2: 1.379073552
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 5.373102345

# treward evaluate --reward none --policy runs/walker_gt_s0/policy.bin --bag walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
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
  policy_file: runs/walker_gt_s0/policy.bin
  pooled:
    episodes: 30
    return_mean: 3601.385697
    return_std: 842.2034288
    mean_x_velocity: 2.803885591
    mean_length: 931.4333333
  std_of_seed_means: 140.6857274
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3456.847993
        return_std: 856.2633158
        mean_x_velocity: 2.790983623
        mean_length: 903
        returns: [3711.192921, 2114.36495, 3858.605921, 3869.82815, 4080.953732, 3852.522369, 3716.692991, 3808.810621, 4095.546671, 1459.961603]
        x_velocities: [2.713446116, 2.635409593, 2.860918829, 2.872074316, 3.083422519, 2.854785243, 2.718979741, 2.81126553, 3.098120132, 2.261414209]
        lengths: [1000, 582, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 448]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3792.062108
        return_std: 314.4575624
        mean_x_velocity: 2.86808367
        mean_length: 980.2
        returns: [3996.522217, 4021.534803, 3996.592314, 3819.291672, 3520.418267, 4012.345301, 4048.456451, 2979.893662, 3728.03652, 3797.529871]
        x_velocities: [2.999130151, 3.024078217, 2.999106883, 2.821589061, 2.52279121, 3.014743977, 3.050885726, 2.718388177, 2.730358815, 2.799764487]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 802, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3555.246991
        return_std: 1111.967626
        mean_x_velocity: 2.752589479
        mean_length: 911.1
        returns: [4105.765994, 243.3660014, 3861.370047, 3789.674955, 3804.512141, 3797.504529, 3781.388374, 3951.74227, 4146.757774, 4070.387824]
        x_velocities: [3.10823546, 1.1949504, 2.863998349, 2.79198958, 2.806802192, 2.799900767, 2.783687447, 2.954037154, 3.14932003, 3.072973408]
        lengths: [1000, 111, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/walker2d_expert.bin
  pooled:
    episodes: 30
    return_mean: 4014.237629
    return_std: 36.99072947
    mean_x_velocity: 3.01713869
    mean_length: 1000
  std_of_seed_means: 2.327986581
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 4015.879279
        return_std: 42.12125595
        mean_x_velocity: 3.018781949
        mean_length: 1000
        returns: [3954.16802, 4098.516952, 4017.603551, 3990.573755, 4045.392391, 4040.92479, 3976.709723, 4007.164682, 3972.974374, 4054.764548]
        x_velocities: [2.957076965, 3.101510452, 3.0204929, 2.993473695, 3.04833921, 3.043851599, 2.979565839, 3.010015123, 2.975802517, 3.057691191]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 4015.888245
        return_std: 40.77869778
        mean_x_velocity: 3.018789515
        mean_length: 1000
        returns: [4037.880432, 3960.962581, 4039.958877, 3965.412493, 3968.140936, 4005.220149, 4093.957545, 4026.491895, 4052.537815, 4008.319725]
        x_velocities: [3.040823129, 2.963859319, 3.042886207, 2.968307545, 2.970990955, 3.008119851, 3.09690061, 3.029393426, 3.055401442, 3.011212663]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 4010.945363
        return_std: 25.52608942
        mean_x_velocity: 3.013844605
        mean_length: 1000
        returns: [3995.727452, 3974.533212, 3975.949948, 4006.950285, 4036.679596, 4031.375511, 4039.878654, 4044.40265, 4018.114369, 3985.841949]
        x_velocities: [2.998604324, 2.977473305, 2.978807998, 3.009837415, 3.039599336, 3.034285021, 3.042843004, 3.047331757, 3.020987905, 2.988675984]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 150
  return_mean: 3757.410198
  return_std: 795.5161356
expert_reference: expert_demos
expert_return: 3757.410198
return_ratio: 0.958475521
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
  w1: 3.430313685
  w2: 3.875910687
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 27943
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 6.67111587

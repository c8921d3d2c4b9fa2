# treward evaluate --reward none --policy runs/ant_gt_seed0/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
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
  policy_file: runs/ant_gt_seed0/policy.bin
  pooled:
    episodes: 30
    return_mean: 1988.980457
    return_std: 634.2144745
    mean_x_velocity: 1.878086648
    mean_length: 909.6666667
  std_of_seed_means: 258.5349825
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2235.543374
        return_std: 574.2994326
        mean_x_velocity: 2.044084774
        mean_length: 948.6
        returns: [1192.349938, 2422.092077, 2638.29559, 2609.888631, 1249.741294, 2690.970577, 1716.979007, 2621.606253, 2610.758797, 2602.751572]
        x_velocities: [2.184042633, 2.129349102, 2.357342326, 2.323120535, 0.7813025552, 2.417597541, 1.282691729, 2.351585034, 2.332791236, 2.281025045]
        lengths: [486, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2099.505654
        return_std: 569.9499593
        mean_x_velocity: 1.889897206
        mean_length: 949.5
        returns: [2741.724733, 2598.69102, 2183.830143, 2716.398987, 2636.987592, 1784.980149, 1676.200933, 2220.794878, 1394.27647, 1041.171637]
        x_velocities: [2.489085903, 2.317986274, 1.840821585, 2.429412466, 2.36232232, 1.313183446, 1.181760238, 1.876998788, 2.533603217, 0.5537978184]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 495, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1631.892344
        return_std: 592.874517
        mean_x_velocity: 1.700277964
        mean_length: 830.9
        returns: [2665.384081, 900.8513117, 2219.523746, 1623.012025, 909.9912318, 1251.590687, 888.569906, 1978.494329, 1803.158349, 2078.347772]
        x_velocities: [2.399587677, 2.425802901, 1.860722807, 2.512161076, 0.4824069166, 0.6248529704, 0.1882378747, 2.075874915, 2.226971367, 2.206161137]
        lengths: [1000, 338, 1000, 584, 1000, 1000, 1000, 845, 712, 830]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/ant_expert.bin
  pooled:
    episodes: 30
    return_mean: 3971.786667
    return_std: 1260.802853
    mean_x_velocity: 4.44235724
    mean_length: 893.8333333
  std_of_seed_means: 177.3782882
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 4123.129095
        return_std: 1295.192082
        mean_x_velocity: 4.542206494
        mean_length: 907.4
        returns: [4673.239951, 4418.721293, 4502.436824, 4494.263598, 4424.756253, 4491.066021, 4686.64126, 251.8876908, 4521.057298, 4767.220759]
        x_velocities: [4.766360795, 4.505217154, 4.59977049, 4.591398772, 4.526891506, 4.609735861, 4.786866448, 3.516068366, 4.633664397, 4.886091151]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 74, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 4069.367258
        return_std: 1326.044512
        mean_x_velocity: 4.408859417
        mean_length: 904.6
        returns: [4627.932662, 4294.048028, 4675.897827, 4554.978623, 4246.858779, 4607.629445, 4489.296593, 4525.95675, 110.7462966, 4560.32758]
        x_velocities: [4.755110561, 4.432256646, 4.787821658, 4.659059517, 4.36442976, 4.717197077, 4.580733726, 4.659234692, 2.470566588, 4.662183942]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 46, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3722.863648
        return_std: 1112.908692
        mean_x_velocity: 4.376005811
        mean_length: 869.5
        returns: [4353.910998, 2232.39073, 1672.717601, 4604.761616, 4699.860615, 4577.386687, 2943.9527, 2877.836417, 4881.114456, 4384.704665]
        x_velocities: [4.468562544, 1.948925682, 4.604459881, 4.697922397, 4.786643065, 4.699393628, 4.557434541, 4.51137744, 4.992246964, 4.493091964]
        lengths: [1000, 1000, 374, 1000, 1000, 1000, 665, 656, 1000, 1000]
expert_demos:
  episodes: 150
  return_mean: 4082.627527
  return_std: 942.6007656
expert_reference: expert_demos
expert_return: 4082.627527
return_ratio: 0.4871814644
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
  w1: 13.86471826
  w2: 14.30263405
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 27290
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 15.04346006

# treward evaluate --reward none --policy runs/ant_gt_seed1/policy.bin --bag bags/ant_demo.bag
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
  policy_file: runs/ant_gt_seed1/policy.bin
  pooled:
    episodes: 30
    return_mean: 916.8245369
    return_std: 364.4349775
    mean_x_velocity: 0.3948869885
    mean_length: 873.8
  std_of_seed_means: 32.62757149
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 962.0751101
        return_std: 143.7173185
        mean_x_velocity: 0.1796332561
        mean_length: 1000
        returns: [1028.21202, 1036.416992, 878.9275083, 870.0127436, 975.9449043, 983.7380106, 799.4097532, 1133.180042, 707.6390315, 1207.270095]
        x_velocities: [0.1559024363, 0.2537034943, 0.1708751457, 0.05139988684, 0.0607725997, 0.1325310697, 0.173455967, 0.3503492303, 0.01084626883, 0.4364964626]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 902.0176168
        return_std: 443.751521
        mean_x_velocity: 0.5128894561
        mean_length: 811.3
        returns: [1112.019852, 1040.224661, 1216.128441, 128.6695707, 1382.560972, 772.1095076, 34.84986018, 1009.332685, 985.2263714, 1339.054247]
        x_velocities: [0.2971835624, 0.3001756237, 0.4364184556, 0.9777987203, 0.6894576711, 0.1741154386, 1.271057268, 0.1435411953, 0.1833919592, 0.6557546672]
        lengths: [1000, 1000, 1000, 87, 1000, 1000, 26, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 886.3808839
        return_std: 421.5148908
        mean_x_velocity: 0.4921382533
        mean_length: 810.1
        returns: [963.1792396, 72.11813523, 1304.897781, 1020.425881, 985.0707664, 1063.068346, 1194.455335, 110.9611614, 1305.62158, 844.0106147]
        x_velocities: [0.06378988996, 1.244071696, 0.6453452269, 0.1888526511, 0.08044986156, 0.2153030786, 0.4367758524, 1.336643396, 0.5869097236, 0.1232411573]
        lengths: [1000, 42, 1000, 1000, 1000, 1000, 1000, 59, 1000, 1000]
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
return_ratio: 0.2245672746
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
  w1: 15.03090445
  w2: 15.2865775
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 26214
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 15.86772304

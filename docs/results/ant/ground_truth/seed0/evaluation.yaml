# treward evaluate --reward none --policy runs/gt_ant_s0/policy.bin --bag ant_demo.bag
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
  policy_file: runs/gt_ant_s0/policy.bin
  pooled:
    episodes: 30
    return_mean: 948.3521819
    return_std: 167.4814264
    mean_x_velocity: 0.06249273974
    mean_length: 967.7666667
  std_of_seed_means: 43.24386583
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 974.9551528
        return_std: 11.62619778
        mean_x_velocity: 0.005013129392
        mean_length: 1000
        returns: [983.7913903, 970.5590756, 989.5991029, 978.7314605, 984.9749426, 947.9137324, 973.0333331, 980.3827764, 962.6301911, 977.9355236]
        x_velocities: [0.004616669684, 0.003896808602, 0.005377216887, 0.002872348039, 0.01017665687, 0.001808620108, 0.008502477271, 0.005887184504, 0.004130204886, 0.002863107063]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 982.7398918
        return_std: 2.829714212
        mean_x_velocity: 0.006966144628
        mean_length: 1000
        returns: [982.1670003, 987.5142151, 983.9208949, 982.4276372, 980.1335814, 982.1587891, 977.313686, 986.7258943, 981.3149084, 983.7223117]
        x_velocities: [0.006978203072, 0.004442803254, 0.005385660614, 0.02057443335, 0.005403928765, 0.00318800205, 0.001915495387, 0.005446253139, 0.004882771849, 0.0114438948]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 887.3615011
        return_std: 279.9943089
        mean_x_velocity: 0.1754989452
        mean_length: 903.3
        returns: [980.4985964, 985.5037051, 982.359693, 966.587395, 983.7772919, 47.52525429, 980.8125337, 986.6230978, 981.2070363, 978.720408]
        x_velocities: [0.002486351654, 0.001663446865, 0.006449528475, -0.0004920699581, 0.01494776136, 1.685907988, 0.001643187412, 0.004429306146, 0.03674726334, 0.001206689096]
        lengths: [1000, 1000, 1000, 1000, 1000, 33, 1000, 1000, 1000, 1000]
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
return_ratio: 0.2322896653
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
  w1: 8.647369608
  w2: 8.785837973
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 29033
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 15.94924571

# treward evaluate --reward /work/main/runs/results_hopper_standard/amend_x1.yaml --policy /work/main/runs/results_hopper_standard/amend_x1/policy.bin --bag runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
reward_expression: 0.8722*foot_joint + 0.09263*rootz_vel - 79.02*foot_joint*rootz_vel + 265.3*rootz + 1.719*rootz*foot_joint + 0.2803*rootz*rootz_vel - 148.5*rootz*foot_joint*rootz_vel + 265.6*rootx_vel + 432.7*rootz*rootx_vel + 6.83*foot_joint*rootx_vel + 11.93*rootz*foot_joint*rootx_vel + 128*rootz^2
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
  policy_file: /work/main/runs/results_hopper_standard/amend_x1/policy.bin
  pooled:
    episodes: 30
    return_mean: 860.6815698
    return_std: 161.8389775
    mean_x_velocity: 0.09554088693
    mean_length: 799.5333333
  std_of_seed_means: 27.57870082
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 885.0192249
        return_std: 155.8719735
        mean_x_velocity: 0.08156930161
        mean_length: 830.3
        returns: [981.3738624, 987.8833851, 686.8905717, 994.6993826, 992.7878197, 1020.616589, 594.6641751, 923.2979155, 674.5674606, 993.4110876]
        x_velocities: [-0.01806396877, -0.01136125679, 0.1688341957, -0.004779523841, -0.006635547712, 0.09336595947, 0.1782954221, 0.1475770155, 0.1325351517, 0.1359255687]
        lengths: [1000, 1000, 588, 1000, 1000, 934, 505, 805, 596, 875]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 822.1188791
        return_std: 167.4996506
        mean_x_velocity: 0.1126689565
        mean_length: 753.9
        returns: [987.5744936, 965.8082768, 991.4014535, 879.7051725, 726.6957841, 785.6088074, 996.6087809, 666.5266981, 458.9445077, 762.314816]
        x_velocities: [-0.01168454938, 0.1301894958, -0.008012255468, 0.1704529199, 0.1919252668, 0.1197290223, -0.002842826357, 0.1538546911, 0.2547289889, 0.1283488111]
        lengths: [1000, 855, 1000, 752, 610, 702, 1000, 578, 366, 676]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 874.9066056
        return_std: 154.7307488
        mean_x_velocity: 0.09238440272
        mean_length: 814.4
        returns: [673.5189801, 580.7657508, 978.7965566, 1008.186046, 996.5203828, 989.3042487, 716.2246411, 1002.702341, 982.0788933, 820.9682149]
        x_velocities: [0.1402991112, 0.1907943721, 0.08455160463, 0.008784854915, -0.00294318053, -0.009977842005, 0.198339809, 0.003258095395, 0.1372966325, 0.1734405699]
        lengths: [591, 488, 903, 1000, 1000, 1000, 598, 1000, 864, 700]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/hopper_expert.bin
  pooled:
    episodes: 30
    return_mean: 2463.934307
    return_std: 577.518711
    mean_x_velocity: 2.418037298
    mean_length: 721.2
  std_of_seed_means: 83.41120646
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2581.399178
        return_std: 583.5519365
        mean_x_velocity: 2.424354855
        mean_length: 754.6
        returns: [3379.653408, 1932.947694, 3445.971063, 2782.209376, 2411.215829, 2084.144846, 3360.933049, 2369.580221, 1956.855635, 2090.480656]
        x_velocities: [2.380447263, 2.380101647, 2.446761558, 2.431391836, 2.475199408, 2.428693264, 2.361713866, 2.495780048, 2.409985023, 2.433474635]
        lengths: [1000, 572, 1000, 811, 694, 608, 1000, 678, 574, 609]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2414.563876
        return_std: 558.7470996
        mean_x_velocity: 2.423980192
        mean_length: 705
        returns: [1916.121119, 1937.215737, 2324.675437, 2165.87632, 3452.093117, 2140.684079, 2770.105381, 1901.658318, 3394.744669, 2142.464586]
        x_velocities: [2.380218985, 2.399445559, 2.501846279, 2.449704604, 2.463285017, 2.420473811, 2.416475644, 2.378538454, 2.395544166, 2.434269401]
        lengths: [567, 570, 664, 628, 997, 626, 811, 563, 1000, 624]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2395.839866
        return_std: 571.821749
        mean_x_velocity: 2.405776848
        mean_length: 704
        returns: [1944.573461, 2991.053858, 2013.46254, 2325.080912, 1990.215745, 3349.412828, 2008.431155, 2060.917044, 1893.431686, 3381.819434]
        x_velocities: [2.376814659, 2.46268309, 2.419266494, 2.435202076, 2.397103371, 2.350209035, 2.416519044, 2.441425832, 2.37593357, 2.382611304]
        lengths: [576, 864, 589, 677, 586, 1000, 588, 599, 561, 1000]
expert_demos:
  episodes: 100
  return_mean: 2896.27899
  return_std: 627.2191142
expert_reference: expert_demos
expert_return: 2896.27899
return_ratio: 0.2971680466
correlation:
  pearson: 0.8707933554
  pearson_without_learner: 1
  trajectories: 3
  mix:
    expert_policy_rollouts: 1
    non_expert_policy_rollouts: 1
    learner_rollouts: 1
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 214784.6152, 615]
    - [non_expert_policy_rollouts, 540.9842744, 47198.34923, 174]
    - [learner_rollouts, 984.1678475, 170801.4189, 1000]
wasserstein:
  w1: 0.6382159122
  w2: 0.6571007869
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 23986
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 6.668968036

# treward evaluate --reward none --policy runs/hopper_gt_s0/policy.bin --bag hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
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
  policy_file: runs/hopper_gt_s0/policy.bin
  pooled:
    episodes: 30
    return_mean: 2333.334043
    return_std: 1138.051351
    mean_x_velocity: 2.289403738
    mean_length: 712.9333333
  std_of_seed_means: 186.7387866
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2351.530886
        return_std: 1111.865692
        mean_x_velocity: 2.29860149
        mean_length: 718
        returns: [3252.815837, 3259.277823, 3253.981092, 995.1807337, 999.5887257, 3255.643619, 973.4083542, 3265.776907, 3268.563625, 991.0721384]
        x_velocities: [2.253581928, 2.260070561, 2.254758831, 2.351708211, 2.355244769, 2.256427045, 2.369175885, 2.266561818, 2.269342602, 2.349143246]
        lengths: [1000, 1000, 1000, 297, 298, 1000, 289, 1000, 1000, 296]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2096.071826
        return_std: 1167.733108
        mean_x_velocity: 2.293837889
        mean_length: 639.7
        returns: [3264.99666, 3258.575379, 1003.681876, 3254.106683, 3270.892292, 1006.572241, 812.3263313, 809.0083266, 1020.415449, 3260.143021]
        x_velocities: [2.26577253, 2.259363247, 2.368979419, 2.254886533, 2.27167553, 2.378674353, 2.237214138, 2.24990545, 2.390982942, 2.260924744]
        lengths: [1000, 1000, 298, 1000, 1000, 298, 251, 249, 301, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2552.399418
        return_std: 1086.748629
        mean_x_velocity: 2.275771836
        mean_length: 781.1
        returns: [3263.613604, 3267.329604, 1021.786946, 808.4167347, 3272.948734, 3261.161162, 3255.617692, 3265.173309, 3255.653358, 852.2930393]
        x_velocities: [2.264395626, 2.26811033, 2.384310863, 2.247518699, 2.273737373, 2.261953195, 2.256400895, 2.265961012, 2.256424419, 2.27890595]
        lengths: [1000, 1000, 302, 249, 1000, 1000, 1000, 1000, 1000, 260]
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
return_ratio: 0.8056316575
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
  w1: 3.798683497
  w2: 4.06916597
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 21388
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 4.570138307

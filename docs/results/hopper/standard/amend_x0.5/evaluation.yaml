# treward evaluate --reward /work/main/runs/results_hopper_standard/amend_x0.5.yaml --policy /work/main/runs/results_hopper_standard/amend_x0.5/policy.bin --bag runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
reward_expression: 0.8722*foot_joint + 0.09263*rootz_vel - 79.02*foot_joint*rootz_vel + 265.3*rootz + 1.719*rootz*foot_joint + 0.2803*rootz*rootz_vel - 148.5*rootz*foot_joint*rootz_vel + 132.8*rootx_vel + 432.7*rootz*rootx_vel + 6.83*foot_joint*rootx_vel + 11.93*rootz*foot_joint*rootx_vel + 128*rootz^2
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
  policy_file: /work/main/runs/results_hopper_standard/amend_x0.5/policy.bin
  pooled:
    episodes: 30
    return_mean: 750.5818832
    return_std: 98.81389984
    mean_x_velocity: 0.1462016484
    mean_length: 656.9666667
  std_of_seed_means: 31.77214558
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 789.0568305
        return_std: 97.71180438
        mean_x_velocity: 0.1333510804
        mean_length: 695.3
        returns: [846.2004676, 707.0911866, 837.5839324, 823.76716, 835.64873, 853.1180053, 870.3854216, 734.5909011, 537.9859069, 844.196593]
        x_velocities: [0.1495795307, 0.1839045412, 0.1503392885, 0.155082679, 0.1540566866, 0.1480683992, 0.1436779289, 0.1731906796, -0.07591739133, 0.1515284619]
        lengths: [737, 598, 729, 714, 725, 744, 762, 627, 583, 734]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 711.2455868
        return_std: 77.96886757
        mean_x_velocity: 0.1574868032
        mean_length: 617.8
        returns: [629.3052074, 844.9185553, 668.3983281, 749.7153002, 625.4254467, 679.826636, 671.4555503, 778.8432181, 638.7348931, 825.8327327]
        x_velocities: [-0.06616628826, 0.1478269714, 0.1991207721, 0.1712678314, 0.2133452265, 0.1899488756, 0.1961898102, 0.1637104204, 0.2064863901, 0.1531380229]
        lengths: [675, 737, 558, 641, 516, 572, 562, 670, 530, 717]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 751.4432323
        return_std: 103.1378285
        mean_x_velocity: 0.1477670617
        mean_length: 657.8
        returns: [708.0552108, 635.091449, 630.8770184, 813.5558004, 842.4028797, 683.8005024, 888.2498878, 708.4395367, 671.5247257, 932.435312]
        x_velocities: [0.1836207521, 0.2087293426, -0.06654802899, 0.1553266956, 0.1506786241, 0.1906546839, 0.1446795755, 0.1839678229, 0.1920664842, 0.1344946646]
        lengths: [599, 526, 677, 705, 733, 575, 777, 599, 564, 823]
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
return_ratio: 0.2591538611
correlation:
  pearson: 0.9142211517
  pearson_without_learner: 1
  trajectories: 3
  mix:
    expert_policy_rollouts: 1
    non_expert_policy_rollouts: 1
    learner_rollouts: 1
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 189835.714, 615]
    - [non_expert_policy_rollouts, 540.9842744, 41095.79564, 174]
    - [learner_rollouts, 808.7328997, 122390.7622, 699]
wasserstein:
  w1: 0.6798614752
  w2: 0.710245222
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 19709
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 6.437731696

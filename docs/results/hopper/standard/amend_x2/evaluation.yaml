# treward evaluate --reward /work/main/runs/results_hopper_standard/amend_x2.yaml --policy /work/main/runs/results_hopper_standard/amend_x2/policy.bin --bag runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
reward_expression: 0.8722*foot_joint + 0.09263*rootz_vel - 79.02*foot_joint*rootz_vel + 265.3*rootz + 1.719*rootz*foot_joint + 0.2803*rootz*rootz_vel - 148.5*rootz*foot_joint*rootz_vel + 531.2*rootx_vel + 432.7*rootz*rootx_vel + 6.83*foot_joint*rootx_vel + 11.93*rootz*foot_joint*rootx_vel + 128*rootz^2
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
  policy_file: /work/main/runs/results_hopper_standard/amend_x2/policy.bin
  pooled:
    episodes: 30
    return_mean: 254.7207553
    return_std: 46.48237303
    mean_x_velocity: 0.6633123434
    mean_length: 153.1333333
  std_of_seed_means: 6.55243445
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 263.9484009
        return_std: 41.28261152
        mean_x_velocity: 0.6605943297
        mean_length: 160.3
        returns: [233.359266, 259.5938353, 253.9008617, 257.1028649, 244.8583695, 385.9624033, 254.6983408, 251.8865227, 251.6958016, 246.4257433]
        x_velocities: [0.7824268573, 0.6544201465, 0.6713591353, 0.6704179995, 0.678067823, 0.4911527662, 0.6548218181, 0.6690866471, 0.6568408838, 0.6773492198]
        lengths: [131, 157, 152, 154, 146, 259, 154, 151, 152, 147]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 249.3724167
        return_std: 67.46260395
        mean_x_velocity: 0.6489197514
        mean_length: 149.5
        returns: [228.9258699, 249.1253631, 241.1135891, 400.1376184, 252.6080111, 257.6527941, 255.9286298, 256.6555357, 100.650938, 250.9258177]
        x_velocities: [0.8472937538, 0.6508047251, 0.7232949689, 0.7481205443, 0.6519966166, 0.6420540752, 0.6628349787, 0.656765219, 0.2433435959, 0.6626890368]
        lengths: [124, 151, 140, 229, 153, 157, 154, 155, 81, 151]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 250.8414484
        return_std: 9.877898039
        mean_x_velocity: 0.680422949
        mean_length: 149.6
        returns: [251.7932663, 250.2124803, 256.5726351, 261.2264178, 229.3787891, 260.1687078, 246.0841141, 252.4579835, 261.6654836, 238.8546065]
        x_velocities: [0.6574464293, 0.6580152026, 0.6669911725, 0.6438382547, 0.7930889394, 0.6580748009, 0.6864895907, 0.6618536032, 0.6465978864, 0.73183361]
        lengths: [152, 151, 154, 159, 128, 157, 146, 152, 159, 138]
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
return_ratio: 0.08794758938
correlation:
  pearson: 0.9991445661
  pearson_without_learner: 1
  trajectories: 3
  mix:
    expert_policy_rollouts: 1
    non_expert_policy_rollouts: 1
    learner_rollouts: 1
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 264682.4178, 615]
    - [non_expert_policy_rollouts, 540.9842744, 59403.45641, 174]
    - [learner_rollouts, 251.4739249, 33121.62541, 150]
wasserstein:
  w1: 0.6361197259
  w2: 0.6578763498
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 4594
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 4.70772741

# treward evaluate --reward /work/main/runs/results_hopper/amend_x2.yaml --policy /work/main/runs/results_hopper/amend_x2/policy.bin --bag /work/main/runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
reward_expression: 4.098*rootz + 0.5187*rooty + 2.287*thigh_joint + 2.947*leg_joint - 0.6717*foot_joint + 4.215*rootx_vel + 0.4203*rootz_vel + 0.4457*rooty_vel - 0.2774*thigh_joint_vel + 0.589*leg_joint_vel - 0.7725*foot_joint_vel
reward_parameters: 11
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
  policy_file: /work/main/runs/results_hopper/amend_x2/policy.bin
  pooled:
    episodes: 30
    return_mean: 70.74698178
    return_std: 1.702323311
    mean_x_velocity: 0.6342743474
    mean_length: 43.3
  std_of_seed_means: 0.7052388405
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 71.74171073
        return_std: 1.716615639
        mean_x_velocity: 0.6383330944
        mean_length: 43.8
        returns: [70.16382887, 70.08370444, 72.23673986, 74.0359647, 74.06760671, 70.10440881, 70.03145511, 70.34072373, 72.27474325, 74.07793185]
        x_velocities: [0.6322449352, 0.6303792428, 0.6422660185, 0.645768067, 0.6464716494, 0.6308587359, 0.6291628575, 0.6363530067, 0.6431245019, 0.6467019291]
        lengths: [43, 43, 44, 45, 45, 43, 43, 43, 44, 45]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 70.1869398
        return_std: 1.482769738
        mean_x_velocity: 0.6326955485
        mean_length: 43
        returns: [70.23216842, 68.20447355, 72.28061823, 68.419023, 70.6312799, 68.20194985, 71.72281913, 70.08604598, 69.91329752, 72.17772244]
        x_velocities: [0.6338314484, 0.6244362866, 0.6432645206, 0.6295520729, 0.643102327, 0.6243784766, 0.6306004238, 0.6304388155, 0.6264201959, 0.6409309176]
        lengths: [43, 42, 44, 42, 43, 42, 44, 43, 43, 44]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 70.31229482
        return_std: 1.433964139
        mean_x_velocity: 0.6317943992
        mean_length: 43.1
        returns: [70.22726123, 68.17666233, 72.35985425, 69.98636037, 72.13022943, 69.83215063, 72.14360309, 70.12940611, 68.15217499, 69.98524571]
        x_velocities: [0.6337154157, 0.6237764681, 0.645060272, 0.6281189153, 0.6398506341, 0.6245352552, 0.6401564839, 0.631439507, 0.6231940734, 0.6280969673]
        lengths: [43, 42, 44, 43, 44, 43, 44, 43, 42, 43]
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
return_ratio: 0.02442685322
correlation:
  pearson: 0.2011100078
  pearson_without_learner: 1
  trajectories: 3
  mix:
    expert_policy_rollouts: 1
    non_expert_policy_rollouts: 1
    learner_rollouts: 1
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, -557.7325188, 615]
    - [non_expert_policy_rollouts, 540.9842744, -2931.138853, 174]
    - [learner_rollouts, 70.20451801, -268.9967541, 43]
wasserstein:
  w1: 5.578106482
  w2: 5.707514606
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 1299
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 3.643416796

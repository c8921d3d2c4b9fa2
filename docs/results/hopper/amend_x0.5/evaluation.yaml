# treward evaluate --reward /work/main/runs/results_hopper/amend_x0.5.yaml --policy /work/main/runs/results_hopper/amend_x0.5/policy.bin --bag /work/main/runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
reward_expression: 4.098*rootz + 0.5187*rooty + 2.287*thigh_joint + 2.947*leg_joint - 0.6717*foot_joint + 1.054*rootx_vel + 0.4203*rootz_vel + 0.4457*rooty_vel - 0.2774*thigh_joint_vel + 0.589*leg_joint_vel - 0.7725*foot_joint_vel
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
  policy_file: /work/main/runs/results_hopper/amend_x0.5/policy.bin
  pooled:
    episodes: 30
    return_mean: 100.1009426
    return_std: 2.295425399
    mean_x_velocity: 0.405657488
    mean_length: 71.23333333
  std_of_seed_means: 1.026430706
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 101.4403713
        return_std: 2.219409823
        mean_x_velocity: 0.4034202114
        mean_length: 72.3
        returns: [102.0985624, 98.56706959, 101.2161357, 103.9592247, 103.7504267, 99.45691029, 98.2625492, 100.7755436, 101.1022085, 105.215082]
        x_velocities: [0.3989724711, 0.4084503784, 0.406140731, 0.4051993898, 0.4023987482, 0.4011421418, 0.4041067479, 0.4000056236, 0.4045558399, 0.4032300428]
        lengths: [73, 70, 72, 74, 74, 71, 70, 72, 72, 75]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 98.94667883
        return_std: 1.561922562
        mean_x_velocity: 0.4078803116
        mean_length: 70.3
        returns: [100.9710897, 98.25087731, 99.92591521, 98.14859417, 98.50692921, 96.93889669, 100.4404674, 98.66294255, 96.39762994, 101.223446]
        x_velocities: [0.4027155006, 0.4039371954, 0.4077636128, 0.4024842272, 0.4075979593, 0.4052662281, 0.4150168404, 0.4098313212, 0.417967726, 0.4062225044]
        lengths: [72, 70, 71, 70, 70, 69, 71, 70, 68, 72]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 99.91577785
        return_std: 2.298014633
        mean_x_velocity: 0.4056719411
        mean_length: 71.1
        returns: [99.71631569, 98.12806719, 101.2705041, 99.85151645, 102.2253583, 97.38904078, 103.8701982, 101.2565257, 95.60591783, 99.84433423]
        x_velocities: [0.4047986091, 0.4021842878, 0.4068930623, 0.4067070585, 0.400709663, 0.4117889831, 0.4040168799, 0.4066982236, 0.4063254687, 0.4065971751]
        lengths: [71, 70, 72, 71, 73, 69, 74, 72, 68, 71]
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
return_ratio: 0.03456191306
correlation:
  pearson: 0.001559727966
  pearson_without_learner: 1
  trajectories: 3
  mix:
    expert_policy_rollouts: 1
    non_expert_policy_rollouts: 1
    learner_rollouts: 1
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, -692.4650271, 615]
    - [non_expert_policy_rollouts, 540.9842744, -2665.164649, 174]
    - [learner_rollouts, 101.0129673, 211.4439198, 72]
wasserstein:
  w1: 6.073223126
  w2: 6.20363453
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 2137
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 3.793720743

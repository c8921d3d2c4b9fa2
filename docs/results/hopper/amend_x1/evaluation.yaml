# treward evaluate --reward /work/main/runs/results_hopper/amend_x1.yaml --policy /work/main/runs/results_hopper/amend_x1/policy.bin --bag /work/main/runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
reward_expression: 4.098*rootz + 0.5187*rooty + 2.287*thigh_joint + 2.947*leg_joint - 0.6717*foot_joint + 2.107*rootx_vel + 0.4203*rootz_vel + 0.4457*rooty_vel - 0.2774*thigh_joint_vel + 0.589*leg_joint_vel - 0.7725*foot_joint_vel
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
  policy_file: /work/main/runs/results_hopper/amend_x1/policy.bin
  pooled:
    episodes: 30
    return_mean: 79.35236135
    return_std: 1.5380333
    mean_x_velocity: 0.5757447332
    mean_length: 50.36666667
  std_of_seed_means: 0.6378671138
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 80.2402506
        return_std: 1.490455714
        mean_x_velocity: 0.5766766609
        mean_length: 50.9
        returns: [80.48692933, 78.61700876, 80.36582629, 82.14336874, 82.18077243, 78.60007669, 78.55901926, 78.72001503, 80.42699068, 82.30249881]
        x_velocities: [0.578478385, 0.5726382663, 0.5761059091, 0.5799886882, 0.5807087014, 0.5723074809, 0.5714934532, 0.5746999784, 0.5772968814, 0.5830488653]
        lengths: [51, 50, 51, 52, 52, 50, 50, 50, 51, 52]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 78.77039067
        return_std: 1.349892183
        mean_x_velocity: 0.5756741067
        mean_length: 50
        returns: [78.85066098, 77.05258725, 80.49261409, 77.0972716, 78.94115368, 76.89234398, 80.44954852, 78.7485903, 78.64589261, 80.53324368]
        x_velocities: [0.5773153993, 0.5727956125, 0.5785958309, 0.5737195288, 0.5791203703, 0.5695341438, 0.5777585936, 0.5752837887, 0.5732282621, 0.5793895373]
        lengths: [50, 49, 51, 49, 50, 49, 51, 50, 50, 51]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 79.04644279
        return_std: 1.353642786
        mean_x_velocity: 0.5748834318
        mean_length: 50.2
        returns: [78.74921797, 76.97045133, 80.47704957, 78.62924563, 80.42069034, 78.48389141, 80.61661295, 80.51706536, 76.86074079, 78.73946253]
        x_velocities: [0.5752857451, 0.5711281465, 0.578277833, 0.5728934588, 0.5771818683, 0.569985056, 0.5810272361, 0.5790633242, 0.5688891558, 0.5751024938]
        lengths: [50, 49, 51, 50, 51, 50, 51, 51, 49, 50]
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
return_ratio: 0.02739803784
correlation:
  pearson: 0.07937997682
  pearson_without_learner: 1
  trajectories: 3
  mix:
    expert_policy_rollouts: 1
    non_expert_policy_rollouts: 1
    learner_rollouts: 1
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, -647.554191, 615]
    - [non_expert_policy_rollouts, 540.9842744, -2753.822717, 174]
    - [learner_rollouts, 78.90191965, -4.513006232, 50]
wasserstein:
  w1: 5.69792961
  w2: 5.824060529
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 1511
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 3.585271324

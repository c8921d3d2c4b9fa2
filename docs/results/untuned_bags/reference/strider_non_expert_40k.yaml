# treward evaluate --reward runs/strider_reduced_s5000/reward.yaml --policy data/policies/strider_non_expert_40k.bin --bag bags/strider_s5000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: strider
task_file: strider_reduced/strider.yaml
ground_truth: true
reward_expression: 182.4*rootx_vel - 0.8962*rooty_vel + 233.3*rootx_vel^2 - 33.92*rootx_vel*rooty_vel - 136.5*rootx_vel^2*rooty_vel - 143.9*back_knee - 337.9*back_knee*rootx_vel + 1.5*back_knee*rooty_vel + 56.75*back_knee*rootx_vel*rooty_vel + 0.1246*rootz_vel - 10.09*rootx_vel*rootz_vel - 45.87*rootx_vel^2*rootz_vel
reward_parameters: 12
config:
  protocol: gymnasium
  episodes: 10
  seeds: 3
  seed_base: 3000000
  correlation_trajectories: 0
  wasserstein_states: 1000
  wasserstein_seed: 0
  max_episode_steps: 1000
  terminate_when_unhealthy: true
  actions: deterministic
learner:
  policy_file: data/policies/strider_non_expert_40k.bin
  pooled:
    episodes: 30
    return_mean: 732.3484225
    return_std: 1190.508509
    mean_x_velocity: 1.432586012
    mean_length: 1000
  std_of_seed_means: 324.7850262
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 293.9401617
        return_std: 1795.721266
        mean_x_velocity: 1.330541625
        mean_length: 1000
        returns: [1161.128149, -3292.929932, 1270.63218, 1239.634089, 1296.377293, -3292.627739, 1259.514689, 948.6253872, 1180.885565, 1168.161936]
        x_velocities: [1.510662802, 0.4509049565, 1.594679844, 1.577328043, 1.612998455, 0.464117313, 1.610048477, 1.457158959, 1.51574402, 1.511773378]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1070.197475
        return_std: 423.6318419
        mean_x_velocity: 1.511475124
        mean_length: 1000
        returns: [1205.0063, 1226.181836, 1238.60285, 1206.677925, -197.0041483, 1139.302118, 1212.969065, 1207.541516, 1272.4925, 1190.20479]
        x_velocities: [1.568846512, 1.561000249, 1.580043359, 1.565479941, 1.178037951, 1.48717195, 1.535301389, 1.530412694, 1.584724524, 1.523732674]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 832.9076307
        return_std: 728.9696756
        mean_x_velocity: 1.455741288
        mean_length: 1000
        returns: [-280.8301146, 1299.682308, 1137.114899, 1088.50564, 1277.887129, -901.5623658, 1158.919801, 1182.022483, 1090.983236, 1276.353291]
        x_velocities: [1.172722617, 1.622539742, 1.531634378, 1.490561353, 1.601786707, 1.049260768, 1.50115419, 1.526522475, 1.472671408, 1.588559237]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: data/policies/strider_expert.bin
  pooled:
    episodes: 30
    return_mean: 1735.273913
    return_std: 30.19264606
    mean_x_velocity: 1.938299529
    mean_length: 1000
  std_of_seed_means: 9.869352179
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1737.67002
        return_std: 24.85709515
        mean_x_velocity: 1.938884205
        mean_length: 1000
        returns: [1715.339728, 1748.08092, 1780.995205, 1724.600859, 1713.459578, 1743.994902, 1736.070411, 1776.485261, 1700.409422, 1737.263919]
        x_velocities: [1.915561912, 1.948622325, 1.985099061, 1.928251573, 1.911941342, 1.947245314, 1.938660824, 1.974649869, 1.901077603, 1.937732224]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1745.983847
        return_std: 37.85226726
        mean_x_velocity: 1.94949938
        mean_length: 1000
        returns: [1704.703994, 1741.795491, 1725.807344, 1713.332249, 1725.553459, 1778.261368, 1695.908634, 1772.603501, 1786.474944, 1815.397488]
        x_velocities: [1.899577815, 1.952555406, 1.931051443, 1.91325716, 1.928043403, 1.987209099, 1.894710705, 1.974796556, 1.990929188, 2.022863029]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1722.167872
        return_std: 19.79661524
        mean_x_velocity: 1.926515004
        mean_length: 1000
        returns: [1743.744091, 1688.320885, 1721.984, 1703.210957, 1716.668854, 1731.179454, 1712.325917, 1718.702835, 1721.803926, 1763.737798]
        x_velocities: [1.948937532, 1.898142228, 1.928434208, 1.900444879, 1.916354073, 1.930778095, 1.915402031, 1.924221596, 1.922830725, 1.979604667]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_reference: expert_policy
expert_return: 1735.273913
return_ratio: 0.4220362082
learned_return_gap: 39936.67716
correlation:
  pearson: .nan
  note: "pearson: need at least 2 values, got 0"
  pearson_without_learner: .nan
  note_without_learner: "pearson: need at least 2 values, got 0"
  trajectories: 0
  mix:
    {}
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    []
wasserstein:
  w1: 0.3177646913
  w2: 0.4122118576
  states_per_set: 1000
  expert_states_available: 49776
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.76 x the demos' distance per episode (rootx_vel 1.44, the demos' 1.94), below 0.80; largest gap rooty 1.81 spreads; demos against demos 0.03"
  largest_gap: 1.808776391
  largest_gap_state: rooty
  mean_gap: 0.4031144962
  demos_against_demos_gap: 0.0340772319
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 976
  length_ratio: 1.024590164
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 1.935652203
  speed: 1.435228486
  progress_ratio: 0.7597031055
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rooty, 1.808776391, -0.4809435468, -0.2367516137, 0.1697842008]
    - [rootx_vel, 1.009724114, 1.435228486, 1.935652203, 0.5018643834]
    - [front_knee, 0.4986582558, -1.187851888, -1.205594954, 0.0522178347]
    - [front_knee_vel, 0.359002093, 0.008354298075, -0.008704150134, 1.335338368]
    - [rootz, 0.3325167084, -0.2308586599, -0.1927822899, 0.163578941]
    - [rooty_vel, 0.2674662904, -0.03307352457, -0.004604807535, 1.705320583]
    - [front_hip_vel, 0.2280181258, 0.04172052297, 0.001310284808, 4.500153612]
    - [front_hip, 0.1986010379, -0.7409145362, -0.761686265, 0.3315929585]
    - [rootz_vel, 0.1561193548, -0.003873253591, -0.003080021763, 1.309889375]
    - [back_hip, 0.1147258852, -0.3212662766, -0.399097119, 0.680106585]
    - [back_hip_vel, 0.09583850466, 0.1102944375, 0.03446877571, 7.774943496]
    - [back_knee_vel, 0.08573207426, 0.01148048366, 0.05490258272, 1.170819414]
    - [back_knee, 0.08530961534, -1.209872098, -1.207895317, 0.04179557332]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
expert_policy_verdict:
  verdict: does
  summary: does what the demos do (its base covers 1.03 x the demos' distance per episode (rootx_vel 1.94, the demos' 1.94); episodes 1000 steps, the demos' 976; largest gap rooty_vel 0.13 spreads)
  largest_gap: 0.1319475533
  largest_gap_state: rooty_vel
  mean_gap: 0.02299699938
  demos_against_demos_gap: 0.0340772319
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 976
  length_ratio: 1.024590164
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 1.935652203
  speed: 1.938411191
  progress_ratio: 1.026050567
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rooty_vel, 0.1319475533, -0.01909844903, -0.004604807535, 1.705320583]
    - [rootx_vel, 0.06491842506, 1.938411191, 1.935652203, 0.5018643834]
    - [rootz_vel, 0.04169359319, -0.002337684758, -0.003080021763, 1.309889375]
    - [front_knee_vel, 0.01125475798, 0.004047959032, -0.008704150134, 1.335338368]
    - [front_knee, 0.01100144181, -1.206136991, -1.205594954, 0.0522178347]
    - [rooty, 0.006993367497, -0.2365391668, -0.2367516137, 0.1697842008]
    - [back_knee_vel, 0.006678963266, 0.05965389634, 0.05490258272, 1.170819414]
    - [front_hip_vel, 0.005505292625, -0.003608473721, 0.001310284808, 4.500153612]
    - [rootz, 0.004708397352, -0.1921864107, -0.1927822899, 0.163578941]
    - [back_knee, 0.004252430458, -1.208013493, -1.207895317, 0.04179557332]
    - [front_hip, 0.004022399983, -0.7622448136, -0.761686265, 0.3315929585]
    - [back_hip_vel, 0.003734024427, 0.04533015081, 0.03446877571, 7.774943496]
    - [back_hip, 0.002250345036, -0.3979981319, -0.399097119, 0.680106585]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
wall_s: 3.291833636

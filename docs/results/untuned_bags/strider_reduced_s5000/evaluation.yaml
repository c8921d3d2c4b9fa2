# treward evaluate --reward runs/strider_reduced_s5000/reward.yaml --policy runs/strider_reduced_s5000/policy.bin --bag bags/strider_s5000.bag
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
  correlation_trajectories: 150
  wasserstein_states: 1000
  wasserstein_seed: 0
  max_episode_steps: 1000
  terminate_when_unhealthy: true
  actions: deterministic
learner:
  policy_file: runs/strider_reduced_s5000/policy.bin
  pooled:
    episodes: 30
    return_mean: 1158.057502
    return_std: 15.90360284
    mean_x_velocity: 1.490003639
    mean_length: 1000
  std_of_seed_means: 6.251799261
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1151.29162
        return_std: 11.44120666
        mean_x_velocity: 1.483217692
        mean_length: 1000
        returns: [1162.888906, 1147.105677, 1156.825724, 1145.927161, 1158.256125, 1135.23242, 1166.907351, 1131.748221, 1162.689496, 1145.335117]
        x_velocities: [1.49512374, 1.47802469, 1.489349033, 1.479266572, 1.490619965, 1.465520257, 1.498511317, 1.464290873, 1.496423863, 1.475046614]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1166.3694
        return_std: 17.83234749
        mean_x_velocity: 1.498084138
        mean_length: 1000
        returns: [1143.494876, 1161.114799, 1155.35666, 1194.567736, 1174.703074, 1174.754358, 1143.055901, 1148.133002, 1189.589889, 1178.92371]
        x_velocities: [1.475065314, 1.492899318, 1.488439725, 1.52648717, 1.505674093, 1.507695744, 1.474950867, 1.479736597, 1.520006507, 1.509886047]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1156.511486
        return_std: 13.87893875
        mean_x_velocity: 1.488709085
        mean_length: 1000
        returns: [1153.669306, 1151.98728, 1150.651228, 1186.013656, 1149.171525, 1150.68566, 1180.944258, 1152.595906, 1147.320911, 1142.075133]
        x_velocities: [1.486170368, 1.485337316, 1.482450546, 1.516620526, 1.483818906, 1.48104143, 1.512764503, 1.485570996, 1.479765602, 1.473550657]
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
return_ratio: 0.667362941
learned_return_gap: 33430.50948
correlation:
  pearson: 0.9992534532
  pearson_without_learner: 0.9613373536
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    learner_rollouts: 100
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 1746.550119, 245922.8908, 1000]
    - [expert_policy_rollouts, 1780.308999, 249653.0057, 1000]
    - [expert_policy_rollouts, 1740.708904, 244777.9125, 1000]
    - [expert_policy_rollouts, 1747.931123, 245574.7243, 1000]
    - [expert_policy_rollouts, 1739.363681, 245136.9924, 1000]
    - [expert_policy_rollouts, 1707.871246, 240864.0731, 1000]
    - [expert_policy_rollouts, 1746.486941, 247307.6126, 1000]
    - [expert_policy_rollouts, 1767.599601, 248410.087, 1000]
    - [expert_policy_rollouts, 1742.969081, 244457.7366, 1000]
    - [expert_policy_rollouts, 1738.775348, 244326.0677, 1000]
    - [expert_policy_rollouts, 1721.252583, 243619.2495, 1000]
    - [expert_policy_rollouts, 1743.054016, 244933.5111, 1000]
    - [expert_policy_rollouts, 1709.262228, 242584.3443, 1000]
    - [expert_policy_rollouts, 1751.648646, 245657.5259, 1000]
    - [expert_policy_rollouts, 1724.796756, 243517.0584, 1000]
    - [expert_policy_rollouts, 1701.490896, 240707.7168, 1000]
    - [expert_policy_rollouts, 1729.903981, 243516.6289, 1000]
    - [expert_policy_rollouts, 1741.062121, 245235.6238, 1000]
    - [expert_policy_rollouts, 1761.338775, 248701.4265, 1000]
    - [expert_policy_rollouts, 1770.421205, 248572.7183, 1000]
    - [expert_policy_rollouts, 1730.202204, 243389.381, 1000]
    - [expert_policy_rollouts, 1730.355984, 243793.1673, 1000]
    - [expert_policy_rollouts, 1732.944159, 245429.8995, 1000]
    - [expert_policy_rollouts, 1742.307095, 246666.4959, 1000]
    - [expert_policy_rollouts, 1737.142799, 244221.6446, 1000]
    - [expert_policy_rollouts, 1758.239142, 246983.9014, 1000]
    - [expert_policy_rollouts, 1738.895948, 244892.4809, 1000]
    - [expert_policy_rollouts, 1715.396972, 242677.2541, 1000]
    - [expert_policy_rollouts, 1773.38314, 248402.4045, 1000]
    - [expert_policy_rollouts, 1752.775508, 246762.6664, 1000]
    - [expert_policy_rollouts, 1746.302352, 246191.5334, 1000]
    - [expert_policy_rollouts, 1687.828562, 239557.7797, 1000]
    - [expert_policy_rollouts, 1740.93447, 244649.8809, 1000]
    - [expert_policy_rollouts, 1731.905113, 244710.7113, 1000]
    - [expert_policy_rollouts, 1741.541451, 243591.8451, 1000]
    - [expert_policy_rollouts, 1720.237773, 242398.8718, 1000]
    - [expert_policy_rollouts, 1748.168815, 246595.0208, 1000]
    - [expert_policy_rollouts, 1752.40166, 246476.2777, 1000]
    - [expert_policy_rollouts, 1708.067145, 242286.4686, 1000]
    - [expert_policy_rollouts, 1724.38355, 244426.7527, 1000]
    - [expert_policy_rollouts, 1732.064878, 244347.7096, 1000]
    - [expert_policy_rollouts, 1761.031935, 247792.4748, 1000]
    - [expert_policy_rollouts, 1778.081257, 249496.2185, 1000]
    - [expert_policy_rollouts, 1732.487998, 243215.8391, 1000]
    - [expert_policy_rollouts, 1771.695129, 248005.4353, 1000]
    - [expert_policy_rollouts, 1700.201098, 240593.8187, 1000]
    - [expert_policy_rollouts, 1751.899775, 246103.6274, 1000]
    - [expert_policy_rollouts, 1753.939288, 246686.4274, 1000]
    - [expert_policy_rollouts, 1730.084218, 243338.8404, 1000]
    - [expert_policy_rollouts, 1731.206499, 244114.1785, 1000]
    - [learner_rollouts, 1183.232109, 206309.3393, 1000]
    - [learner_rollouts, 1147.930989, 203246.9375, 1000]
    - [learner_rollouts, 1151.619064, 204113.4615, 1000]
    - [learner_rollouts, 1180.350943, 206614.575, 1000]
    - [learner_rollouts, 1158.394484, 204831.7934, 1000]
    - [learner_rollouts, 1176.311804, 206129.8597, 1000]
    - [learner_rollouts, 1152.794349, 204191.0663, 1000]
    - [learner_rollouts, 1163.605822, 204855.6773, 1000]
    - [learner_rollouts, 1104.727265, 199740.5307, 1000]
    - [learner_rollouts, 1184.78011, 207093.6164, 1000]
    - [learner_rollouts, 1165.479816, 204604.0093, 1000]
    - [learner_rollouts, 1168.672108, 205402.9171, 1000]
    - [learner_rollouts, 1194.547544, 207818.7414, 1000]
    - [learner_rollouts, 1136.696951, 202541.4123, 1000]
    - [learner_rollouts, 1201.443733, 208342.6671, 1000]
    - [learner_rollouts, 1158.038427, 204323.2065, 1000]
    - [learner_rollouts, 1147.126872, 203842.431, 1000]
    - [learner_rollouts, 1172.275415, 206012.1148, 1000]
    - [learner_rollouts, 1153.82591, 203984.5333, 1000]
    - [learner_rollouts, 1169.829485, 205546.3714, 1000]
    - [learner_rollouts, 1159.685243, 204812.0486, 1000]
    - [learner_rollouts, 1154.775271, 204057.6921, 1000]
    - [learner_rollouts, 1147.127684, 203710.6652, 1000]
    - [learner_rollouts, 1152.319653, 203649.5097, 1000]
    - [learner_rollouts, 1170.764454, 205597.709, 1000]
    - [learner_rollouts, 1159.863773, 205132.5437, 1000]
    - [learner_rollouts, 1134.646272, 202216.9959, 1000]
    - [learner_rollouts, 1134.763175, 202722.5839, 1000]
    - [learner_rollouts, 1139.087327, 202160.7547, 1000]
    - [learner_rollouts, 1158.501278, 204165.6858, 1000]
    - [learner_rollouts, 1176.607753, 205712.8397, 1000]
    - [learner_rollouts, 1171.319305, 205136.5284, 1000]
    - [learner_rollouts, 1162.618315, 204504.2818, 1000]
    - [learner_rollouts, 1153.642579, 204472.9725, 1000]
    - [learner_rollouts, 1180.978208, 206624.3712, 1000]
    - [learner_rollouts, 1171.400685, 205484.3573, 1000]
    - [learner_rollouts, 1160.044702, 204476.2398, 1000]
    - [learner_rollouts, 1168.604649, 205569.753, 1000]
    - [learner_rollouts, 1152.083005, 203796.1048, 1000]
    - [learner_rollouts, 1148.589192, 203362.1892, 1000]
    - [learner_rollouts, 1183.788356, 207337.2937, 1000]
    - [learner_rollouts, 1127.780282, 201447.359, 1000]
    - [learner_rollouts, 1181.544495, 206248.6353, 1000]
    - [learner_rollouts, 1141.934859, 203484.7592, 1000]
    - [learner_rollouts, 1144.777358, 204037.879, 1000]
    - [learner_rollouts, 1163.109701, 204994.2353, 1000]
    - [learner_rollouts, 1180.70205, 207147.4993, 1000]
    - [learner_rollouts, 1157.776454, 204121.8773, 1000]
    - [learner_rollouts, 1139.342257, 202918.9773, 1000]
    - [learner_rollouts, 1169.535596, 205139.9484, 1000]
    - [learner_rollouts, 1145.842518, 203215.5827, 1000]
    - [learner_rollouts, 1147.040402, 203276.8295, 1000]
    - [learner_rollouts, 1181.724163, 206660.21, 1000]
    - [learner_rollouts, 1184.165629, 207064.4238, 1000]
    - [learner_rollouts, 1145.495815, 203834.9172, 1000]
    - [learner_rollouts, 1147.831112, 204988.1484, 1000]
    - [learner_rollouts, 1156.97771, 203790.5893, 1000]
    - [learner_rollouts, 1168.934199, 205911.6961, 1000]
    - [learner_rollouts, 1177.905181, 205882.193, 1000]
    - [learner_rollouts, 1157.71008, 203547.7176, 1000]
    - [learner_rollouts, 1153.405152, 203553.7821, 1000]
    - [learner_rollouts, 1164.373904, 205461.1414, 1000]
    - [learner_rollouts, 1165.823193, 205500.85, 1000]
    - [learner_rollouts, 1163.914487, 204642.2908, 1000]
    - [learner_rollouts, 1154.994113, 203820.5156, 1000]
    - [learner_rollouts, 1180.826635, 206933.2513, 1000]
    - [learner_rollouts, 1154.942519, 205062.8803, 1000]
    - [learner_rollouts, 1142.593526, 202855.1046, 1000]
    - [learner_rollouts, 1177.218618, 206031.6112, 1000]
    - [learner_rollouts, 1160.496282, 203966.6474, 1000]
    - [learner_rollouts, 1190.563434, 207281.1203, 1000]
    - [learner_rollouts, 1184.453196, 206209.8634, 1000]
    - [learner_rollouts, 1179.127693, 206429.8543, 1000]
    - [learner_rollouts, 1174.404936, 205360.6138, 1000]
    - [learner_rollouts, 1150.554962, 204023.187, 1000]
    - [learner_rollouts, 1181.608345, 206364.1298, 1000]
    - [learner_rollouts, 1174.695314, 206236.5657, 1000]
    - [learner_rollouts, 1220.76984, 210575.4988, 1000]
    - [learner_rollouts, 1168.790941, 205597.0913, 1000]
    - [learner_rollouts, 1177.404922, 205993.4663, 1000]
    - [learner_rollouts, 1143.250265, 203484.6892, 1000]
    - [learner_rollouts, 1151.693534, 203349.5848, 1000]
    - [learner_rollouts, 1167.130968, 204992.5949, 1000]
    - [learner_rollouts, 1157.279923, 204856.0842, 1000]
    - [learner_rollouts, 1128.898853, 202400.6345, 1000]
    - [learner_rollouts, 1136.53627, 202558.148, 1000]
    - [learner_rollouts, 1160.162519, 204184.6637, 1000]
    - [learner_rollouts, 1168.492575, 204849.4177, 1000]
    - [learner_rollouts, 1181.60103, 206942.926, 1000]
    - [learner_rollouts, 1174.821655, 205695.2142, 1000]
    - [learner_rollouts, 1145.661635, 202739.7172, 1000]
    - [learner_rollouts, 1185.566003, 207286.2072, 1000]
    - [learner_rollouts, 1148.322374, 203470.9998, 1000]
    - [learner_rollouts, 1151.198009, 203940.0173, 1000]
    - [learner_rollouts, 1194.413757, 207258.2614, 1000]
    - [learner_rollouts, 1154.718436, 204291.6331, 1000]
    - [learner_rollouts, 1170.264187, 206405.9303, 1000]
    - [learner_rollouts, 1183.496913, 206665.7742, 1000]
    - [learner_rollouts, 1179.415144, 206231.9337, 1000]
    - [learner_rollouts, 1168.408224, 205231.0196, 1000]
wasserstein:
  w1: 0.9507509655
  w2: 0.982981214
  states_per_set: 1000
  expert_states_available: 49776
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.79 x the demos' distance per episode (rootx_vel 1.50, the demos' 1.94), below 0.80; largest gap front_knee 35.43 spreads, beyond 2.00: it moves otherwise than the demos; next front_knee_vel 4.01, rootx_vel 0.87; demos against demos 0.03"
  largest_gap: 35.42838488
  largest_gap_state: front_knee
  mean_gap: 3.326367467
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
  speed: 1.497109697
  progress_ratio: 0.7924584117
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [front_knee, 35.42838488, 0.634041049, -1.205594954, 0.0522178347]
    - [front_knee_vel, 4.009246708, -0.4582440363, -0.008704150134, 1.335338368]
    - [rootx_vel, 0.8748764122, 1.497109697, 1.935652203, 0.5018643834]
    - [front_hip, 0.7071003133, -0.9956222837, -0.761686265, 0.3315929585]
    - [rooty_vel, 0.5005914961, 0.002285511281, -0.004604807535, 1.705320583]
    - [front_hip_vel, 0.458161803, -0.04182955139, 0.001310284808, 4.500153612]
    - [rootz, 0.2754047968, -0.2332665437, -0.1927822899, 0.163578941]
    - [rootz_vel, 0.2448738481, -0.01295022017, -0.003080021763, 1.309889375]
    - [rooty, 0.2397060997, -0.2420617995, -0.2367516137, 0.1697842008]
    - [back_knee_vel, 0.1527537176, -0.01783113686, 0.05490258272, 1.170819414]
    - [back_knee, 0.147700676, -1.212292544, -1.207895317, 0.04179557332]
    - [back_hip_vel, 0.1345686466, 0.06410548217, 0.03446877571, 7.774943496]
    - [back_hip, 0.06940766872, -0.4279054457, -0.399097119, 0.680106585]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.75 x the demos' distance per episode (rootx_vel 1.43, the demos' 1.94), below 0.80; largest gap rooty 1.76 spreads; demos against demos 0.03"
  largest_gap: 1.759792166
  largest_gap_state: rooty
  mean_gap: 0.3917975735
  demos_against_demos_gap: 0.0340772319
  gap_limit: 2
  episode_length: 989
  demo_episode_length: 976
  length_ratio: 1.013319672
  min_length_ratio: 0.8
  episodes: 20
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 1.935652203
  speed: 1.425601759
  progress_ratio: 0.7463067514
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rooty, 1.759792166, -0.4724429652, -0.2367516137, 0.1697842008]
    - [rootx_vel, 1.021391303, 1.425601759, 1.935652203, 0.5018643834]
    - [front_knee, 0.4226664944, -1.191666677, -1.205594954, 0.0522178347]
    - [rootz, 0.3265234168, -0.228878715, -0.1927822899, 0.163578941]
    - [front_knee_vel, 0.3243212029, -0.009911181448, -0.008704150134, 1.335338368]
    - [rooty_vel, 0.2718644283, -0.01313738487, -0.004604807535, 1.705320583]
    - [front_hip_vel, 0.2261650417, 0.04940774258, 0.001310284808, 4.500153612]
    - [front_hip, 0.1988543923, -0.7443689121, -0.761686265, 0.3315929585]
    - [rootz_vel, 0.1485957404, -0.00476350696, -0.003080021763, 1.309889375]
    - [back_hip, 0.1261141691, -0.313474597, -0.399097119, 0.680106585]
    - [back_hip_vel, 0.0931825278, 0.1291283194, 0.03446877571, 7.774943496]
    - [back_knee_vel, 0.0880007028, 0.009570139676, 0.05490258272, 1.170819414]
    - [back_knee, 0.08589686951, -1.210004643, -1.207895317, 0.04179557332]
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
wall_s: 11.25740144
evaluated_run:
  directory: runs/strider_reduced_s5000
  state: done
  completed_iterations: 75

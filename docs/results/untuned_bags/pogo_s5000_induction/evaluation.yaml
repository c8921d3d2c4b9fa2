# treward evaluate --reward runs/pogo_s5000_L3/reward.yaml --policy runs/pogo_s5000_L3/policy.bin --bag bags/pogo_s5000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: pogo
task_file: examples/robots/pogo/pogo.yaml
ground_truth: true
reward_expression: -33.11*knee - 68.02*knee^2 + 3.84*hip_vel + 0.03648*ankle_vel + 54.94*hip_vel*ankle_vel - 213.6*knee^3 + 9.796*knee*hip_vel - 0.4921*knee*ankle_vel - 129.5*knee*hip_vel*ankle_vel - 13.23*rooty + 16.57*hip + 16.43*rooty*hip + 42.89*rootz - 56.78*rootz^2 + 107*rooty^2*knee - 13.87*rooty*hip^2 + 71.38*rootz*ankle^2 + 93.79*hip*rootx_vel - 385.5*knee*rootx_vel^2 - 342.5*knee*rootx_vel
reward_parameters: 20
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
  policy_file: runs/pogo_s5000_L3/policy.bin
  pooled:
    episodes: 30
    return_mean: 1156.250976
    return_std: 302.682589
    mean_x_velocity: 0.2964175727
    mean_length: 898.7333333
  std_of_seed_means: 87.33884424
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1277.403305
        return_std: 11.14952282
        mean_x_velocity: 0.2784094748
        mean_length: 1000
        returns: [1263.582542, 1279.473602, 1287.594054, 1259.539082, 1278.506913, 1272.244981, 1266.172513, 1285.8635, 1285.293727, 1295.762132]
        x_velocities: [0.2645327889, 0.2804758691, 0.2886431462, 0.2604683484, 0.279507971, 0.2732335024, 0.2671317246, 0.2869160033, 0.2863481019, 0.2968372921]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1074.849454
        return_std: 374.0139449
        mean_x_velocity: 0.2938379946
        mean_length: 833.4
        returns: [1291.699998, 1295.481789, 1270.531184, 1284.448494, 1270.830011, 843.459978, 853.0481682, 77.3920332, 1285.239887, 1276.362997]
        x_velocities: [0.2927421846, 0.2965677534, 0.2715177674, 0.2854525115, 0.2718093588, 0.346303964, 0.3195275366, 0.2908304293, 0.2862576537, 0.277370787]
        lengths: [1000, 1000, 1000, 1000, 1000, 627, 647, 60, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1116.50017
        return_std: 334.5971982
        mean_x_velocity: 0.3170052486
        mean_length: 862.8
        returns: [1273.2007, 1277.719237, 1291.545914, 1269.882891, 1271.659043, 1266.684194, 561.2345244, 347.9934646, 1296.855635, 1308.226096]
        x_velocities: [0.2741944379, 0.278733937, 0.2925906495, 0.2708544588, 0.272644589, 0.2676487201, 0.4365938736, 0.4695508354, 0.2979173106, 0.3093236744]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 391, 237, 1000, 1000]
expert_policy:
  policy_file: data/policies/pogo_expert.bin
  pooled:
    episodes: 30
    return_mean: 1758.097542
    return_std: 6.894516087
    mean_x_velocity: 0.7591105656
    mean_length: 1000
  std_of_seed_means: 1.793488279
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1760.595095
        return_std: 5.553132538
        mean_x_velocity: 0.7616093839
        mean_length: 1000
        returns: [1759.162086, 1752.094409, 1771.613137, 1762.5821, 1755.429572, 1755.800992, 1763.248765, 1757.119566, 1766.708679, 1762.19164]
        x_velocities: [0.7601731415, 0.7531147321, 0.7726287421, 0.7635932094, 0.7564426124, 0.7568046736, 0.7642695427, 0.7581330463, 0.767728798, 0.7632053406]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1757.231614
        return_std: 5.9348666
        mean_x_velocity: 0.7582379918
        mean_length: 1000
        returns: [1756.788135, 1759.742518, 1750.171053, 1763.240582, 1758.115455, 1755.598573, 1760.579693, 1762.502617, 1743.358836, 1762.218681]
        x_velocities: [0.7577900971, 0.7607502135, 0.7511823127, 0.7642440816, 0.7591177809, 0.7566115275, 0.7615871678, 0.763508997, 0.7443673347, 0.7632204055]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1756.465917
        return_std: 8.178834456
        mean_x_velocity: 0.7574843211
        mean_length: 1000
        returns: [1746.547489, 1759.310681, 1761.448617, 1752.591704, 1748.173965, 1757.347502, 1760.042133, 1746.206905, 1758.313097, 1774.677074]
        x_velocities: [0.747548186, 0.7603268664, 0.7624934779, 0.7535961606, 0.7491945572, 0.7583768375, 0.7610571598, 0.7472166098, 0.7593372307, 0.7756961251]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_reference: expert_policy
expert_return: 1758.097542
return_ratio: 0.6576716869
learned_return_gap: 82861.98465
correlation:
  pearson: 0.901949198
  pearson_without_learner: 0.9502163089
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    learner_rollouts: 100
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 1752.816315, 134589.9312, 1000]
    - [expert_policy_rollouts, 1750.076799, 135210.1661, 1000]
    - [expert_policy_rollouts, 1764.89748, 136675.4416, 1000]
    - [expert_policy_rollouts, 1745.276377, 133263.7868, 1000]
    - [expert_policy_rollouts, 1752.761235, 134654.5478, 1000]
    - [expert_policy_rollouts, 1760.276603, 135797.0246, 1000]
    - [expert_policy_rollouts, 1751.775248, 135044.4707, 1000]
    - [expert_policy_rollouts, 1746.775727, 134627.274, 1000]
    - [expert_policy_rollouts, 1766.480723, 137633.0935, 1000]
    - [expert_policy_rollouts, 1754.371669, 135362.7765, 1000]
    - [expert_policy_rollouts, 1769.249652, 138070.78, 1000]
    - [expert_policy_rollouts, 1767.383521, 137572.8114, 1000]
    - [expert_policy_rollouts, 1746.543446, 133630.3481, 1000]
    - [expert_policy_rollouts, 1746.375353, 133794.5248, 1000]
    - [expert_policy_rollouts, 1759.81976, 136034.7464, 1000]
    - [expert_policy_rollouts, 1760.360598, 136407.4271, 1000]
    - [expert_policy_rollouts, 1750.126444, 134489.4522, 1000]
    - [expert_policy_rollouts, 1767.811703, 138212.751, 1000]
    - [expert_policy_rollouts, 1766.053902, 137562.2731, 1000]
    - [expert_policy_rollouts, 1753.054912, 134869.0639, 1000]
    - [expert_policy_rollouts, 1757.135829, 136171.6712, 1000]
    - [expert_policy_rollouts, 1756.205215, 135210.336, 1000]
    - [expert_policy_rollouts, 1754.032284, 135294.8918, 1000]
    - [expert_policy_rollouts, 1749.663339, 134790.1394, 1000]
    - [expert_policy_rollouts, 1761.578577, 136596.1193, 1000]
    - [expert_policy_rollouts, 1756.057763, 136160.0532, 1000]
    - [expert_policy_rollouts, 1752.450422, 135356.7895, 1000]
    - [expert_policy_rollouts, 1756.264348, 135659.7327, 1000]
    - [expert_policy_rollouts, 1766.415721, 137587.7984, 1000]
    - [expert_policy_rollouts, 1750.809326, 133923.6269, 1000]
    - [expert_policy_rollouts, 1761.285125, 136356.9017, 1000]
    - [expert_policy_rollouts, 1749.912195, 134456.1321, 1000]
    - [expert_policy_rollouts, 1752.634289, 134500.7284, 1000]
    - [expert_policy_rollouts, 1769.580766, 137652.1196, 1000]
    - [expert_policy_rollouts, 1751.585538, 134897.6035, 1000]
    - [expert_policy_rollouts, 1762.333831, 135916.0585, 1000]
    - [expert_policy_rollouts, 1755.120213, 135563.4143, 1000]
    - [expert_policy_rollouts, 1748.517239, 134577.7407, 1000]
    - [expert_policy_rollouts, 1759.502965, 136527.321, 1000]
    - [expert_policy_rollouts, 1748.830537, 134071.8255, 1000]
    - [expert_policy_rollouts, 1764.012643, 137197.0262, 1000]
    - [expert_policy_rollouts, 1759.26406, 135924.1954, 1000]
    - [expert_policy_rollouts, 1751.234569, 134046.7953, 1000]
    - [expert_policy_rollouts, 1756.097874, 136588.7298, 1000]
    - [expert_policy_rollouts, 1760.907712, 136722.2687, 1000]
    - [expert_policy_rollouts, 1753.685018, 134999.7726, 1000]
    - [expert_policy_rollouts, 1753.020772, 134602.9042, 1000]
    - [expert_policy_rollouts, 1758.875794, 136042.4727, 1000]
    - [expert_policy_rollouts, 1761.161512, 135993.6978, 1000]
    - [expert_policy_rollouts, 1763.098915, 136772.6724, 1000]
    - [learner_rollouts, 661.0440709, 33953.09776, 486]
    - [learner_rollouts, 1287.839554, 58892.00918, 1000]
    - [learner_rollouts, 1297.901086, 60750.61485, 1000]
    - [learner_rollouts, 1294.989624, 60097.92682, 1000]
    - [learner_rollouts, 1292.609873, 60004.98175, 1000]
    - [learner_rollouts, 181.8527937, 13247.36396, 110]
    - [learner_rollouts, 1283.483347, 58039.90107, 1000]
    - [learner_rollouts, 1287.838127, 59182.35952, 1000]
    - [learner_rollouts, 1268.967227, 55254.56792, 1000]
    - [learner_rollouts, 1272.477349, 55539.71825, 1000]
    - [learner_rollouts, 1284.176779, 58470.9498, 1000]
    - [learner_rollouts, 1269.026263, 55235.95427, 1000]
    - [learner_rollouts, 1277.644771, 56936.8265, 1000]
    - [learner_rollouts, 1288.537196, 59279.0115, 1000]
    - [learner_rollouts, 1279.596193, 57143.69503, 1000]
    - [learner_rollouts, 1265.756962, 54600.94586, 1000]
    - [learner_rollouts, 612.5860458, 33979.11188, 440]
    - [learner_rollouts, 1275.581387, 56487.61078, 1000]
    - [learner_rollouts, 1285.221568, 58724.07648, 1000]
    - [learner_rollouts, 1263.500508, 54269.13507, 1000]
    - [learner_rollouts, 1272.548559, 56147.74846, 1000]
    - [learner_rollouts, 1296.609017, 60444.99477, 1000]
    - [learner_rollouts, 1284.185629, 58348.26641, 1000]
    - [learner_rollouts, 1297.690599, 60487.50207, 1000]
    - [learner_rollouts, 1276.35913, 56263.73792, 1000]
    - [learner_rollouts, 1292.831381, 59899.4886, 1000]
    - [learner_rollouts, 1299.449982, 60436.72601, 1000]
    - [learner_rollouts, 1271.833867, 56220.50078, 1000]
    - [learner_rollouts, 1290.52038, 59310.12691, 1000]
    - [learner_rollouts, 1295.107852, 60005.39238, 1000]
    - [learner_rollouts, 1273.619239, 56399.10194, 1000]
    - [learner_rollouts, 1273.809231, 56339.81155, 1000]
    - [learner_rollouts, 512.477374, 28579.08077, 364]
    - [learner_rollouts, 1287.921953, 58994.09139, 1000]
    - [learner_rollouts, 1310.952565, 63573.8778, 1000]
    - [learner_rollouts, 1273.920763, 56274.2113, 1000]
    - [learner_rollouts, 1273.517591, 56223.84987, 1000]
    - [learner_rollouts, 1295.809297, 60453.25459, 1000]
    - [learner_rollouts, 1306.658938, 62501.11005, 1000]
    - [learner_rollouts, 1293.674795, 59777.63115, 1000]
    - [learner_rollouts, 1301.519246, 61386.38636, 1000]
    - [learner_rollouts, 1288.24803, 59174.84043, 1000]
    - [learner_rollouts, 163.239262, 7982.926946, 117]
    - [learner_rollouts, 586.6434642, 26839.16476, 455]
    - [learner_rollouts, 1279.893153, 57615.71726, 1000]
    - [learner_rollouts, 1277.223371, 57185.93421, 1000]
    - [learner_rollouts, 1286.448867, 58368.2605, 1000]
    - [learner_rollouts, 1279.703656, 57376.16486, 1000]
    - [learner_rollouts, 1269.422948, 55595.04547, 1000]
    - [learner_rollouts, 1279.205084, 57305.81361, 1000]
    - [learner_rollouts, 198.9914369, 10930.5696, 136]
    - [learner_rollouts, 1283.153638, 57974.46147, 1000]
    - [learner_rollouts, 1278.691444, 57331.26528, 1000]
    - [learner_rollouts, 1282.152942, 58033.67552, 1000]
    - [learner_rollouts, 1278.886421, 57260.60846, 1000]
    - [learner_rollouts, 1273.339918, 56284.13538, 1000]
    - [learner_rollouts, 1296.625124, 60182.61531, 1000]
    - [learner_rollouts, 1279.977574, 57262.42037, 1000]
    - [learner_rollouts, 1273.344918, 56075.6032, 1000]
    - [learner_rollouts, 1272.916926, 55734.51056, 1000]
    - [learner_rollouts, 1288.474087, 59027.19003, 1000]
    - [learner_rollouts, 1275.474679, 55972.9471, 1000]
    - [learner_rollouts, 1276.256321, 57122.74089, 1000]
    - [learner_rollouts, 220.5529813, 10246.30388, 164]
    - [learner_rollouts, 1274.996267, 56521.8006, 1000]
    - [learner_rollouts, 1269.382472, 55495.40869, 1000]
    - [learner_rollouts, 1284.07833, 58065.60702, 1000]
    - [learner_rollouts, 1279.959884, 57378.63004, 1000]
    - [learner_rollouts, 1269.24237, 55501.91446, 1000]
    - [learner_rollouts, 1282.065037, 57465.25385, 1000]
    - [learner_rollouts, 1301.812483, 61522.02405, 1000]
    - [learner_rollouts, 1284.684671, 58579.51545, 1000]
    - [learner_rollouts, 1276.251485, 56736.33929, 1000]
    - [learner_rollouts, 886.9861533, 42440.51279, 680]
    - [learner_rollouts, 1288.395076, 59166.69259, 1000]
    - [learner_rollouts, 1275.568007, 56563.88797, 1000]
    - [learner_rollouts, 1281.401267, 57925.44298, 1000]
    - [learner_rollouts, 1272.325172, 55770.68972, 1000]
    - [learner_rollouts, 1285.361125, 58226.43151, 1000]
    - [learner_rollouts, 1282.8997, 58180.68926, 1000]
    - [learner_rollouts, 1277.671831, 57069.47846, 1000]
    - [learner_rollouts, 1279.679742, 57358.35956, 1000]
    - [learner_rollouts, 1285.010733, 58305.4333, 1000]
    - [learner_rollouts, 1275.375586, 56479.36012, 1000]
    - [learner_rollouts, 1290.878213, 59756.01546, 1000]
    - [learner_rollouts, 1279.03062, 57185.01744, 1000]
    - [learner_rollouts, 1278.050317, 57095.14473, 1000]
    - [learner_rollouts, 1281.183184, 56690.56437, 1000]
    - [learner_rollouts, 1276.689439, 56568.74328, 1000]
    - [learner_rollouts, 1284.262675, 58319.45089, 1000]
    - [learner_rollouts, 1270.864193, 55988.16414, 1000]
    - [learner_rollouts, 1281.023047, 57986.57753, 1000]
    - [learner_rollouts, 1269.78136, 55544.64197, 1000]
    - [learner_rollouts, 1288.292128, 59367.66588, 1000]
    - [learner_rollouts, 1278.77586, 57480.77452, 1000]
    - [learner_rollouts, 1291.677947, 59670.76929, 1000]
    - [learner_rollouts, 1274.276288, 56467.69357, 1000]
    - [learner_rollouts, 1276.418279, 56925.60054, 1000]
    - [learner_rollouts, 1275.76088, 56868.52498, 1000]
    - [learner_rollouts, 1275.295071, 56171.56194, 1000]
wasserstein:
  w1: 0.5800597844
  w2: 0.6094401536
  states_per_set: 1000
  expert_states_available: 49811
  learner_states_available: 26962
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.34 x the demos' distance per episode (rootx_vel 0.29, the demos' 0.76), below 0.80; largest gap rootx_vel 3.85 spreads, beyond 2.00: it moves otherwise than the demos; next knee_vel 1.29, knee 0.87; demos against demos 0.02"
  largest_gap: 3.853681686
  largest_gap_state: rootx_vel
  mean_gap: 0.8803474392
  demos_against_demos_gap: 0.0152632956
  gap_limit: 2
  episode_length: 898.7333333
  demo_episode_length: 996.22
  length_ratio: 0.9021434355
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 0.7577796934
  speed: 0.2857970289
  progress_ratio: 0.3402438938
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootx_vel, 3.853681686, 0.2857970289, 0.7577796934, 0.1236906402]
    - [knee_vel, 1.290108397, 0.0947337003, -0.002956398677, 0.4003628846]
    - [knee, 0.8690191899, -0.1052255346, -0.1066427621, 0.01275861695]
    - [rooty, 0.8065412833, -0.2318906394, -0.1540463017, 0.09729592684]
    - [rootz, 0.6701695238, 0.008696135523, 0.04071732977, 0.04822835382]
    - [hip, 0.606042224, 0.496407798, 0.3849994376, 0.1846014865]
    - [rooty_vel, 0.5522980355, -0.009845298547, -0.01013803972, 1.596425632]
    - [hip_vel, 0.4601183016, -0.02152664551, 0.01499698409, 2.691051073]
    - [ankle, 0.3047837827, -0.2594605076, -0.1114833611, 0.4862004068]
    - [rootz_vel, 0.2039310596, 0.003210963951, 0.001470852286, 0.567437183]
    - [ankle_vel, 0.06712834832, -0.03962203602, -0.01334684719, 6.474263503]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.07 x the demos' distance per episode (rootx_vel 0.06, the demos' 0.76), below 0.80; largest gap knee_vel 6.57 spreads, beyond 2.00: it moves otherwise than the demos; next rootx_vel 5.67, knee 4.44; demos against demos 0.02"
  largest_gap: 6.571756219
  largest_gap_state: knee_vel
  mean_gap: 2.458472921
  demos_against_demos_gap: 0.0152632956
  gap_limit: 2
  episode_length: 987.8
  demo_episode_length: 996.22
  length_ratio: 0.9915480516
  min_length_ratio: 0.8
  episodes: 20
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 0.7577796934
  speed: 0.0567149961
  progress_ratio: 0.07421107265
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [knee_vel, 6.571756219, 0.05030204508, -0.002956398677, 0.4003628846]
    - [rootx_vel, 5.667888018, 0.0567149961, 0.7577796934, 0.1236906402]
    - [knee, 4.436024863, -0.0563721662, -0.1066427621, 0.01275861695]
    - [rooty, 3.906342763, 0.226024938, -0.1540463017, 0.09729592684]
    - [hip, 2.691004055, -0.1117639112, 0.3849994376, 0.1846014865]
    - [rootz, 1.153201149, -0.01301190025, 0.04071732977, 0.04822835382]
    - [ankle, 0.7544186796, -0.04947921338, -0.1114833611, 0.4862004068]
    - [rootz_vel, 0.6556438432, -0.0006705355781, 0.001470852286, 0.567437183]
    - [ankle_vel, 0.5475277335, -0.03266593203, -0.01334684719, 6.474263503]
    - [rooty_vel, 0.3492737243, 0.01139904789, -0.01013803972, 1.596425632]
    - [hip_vel, 0.310121081, -0.0326169379, 0.01499698409, 2.691051073]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
expert_policy_verdict:
  verdict: does
  summary: does what the demos do (its base covers 1.01 x the demos' distance per episode (rootx_vel 0.76, the demos' 0.76); episodes 1000 steps, the demos' 996; largest gap knee 0.06 spreads)
  largest_gap: 0.06006144646
  largest_gap_state: knee
  mean_gap: 0.01883999157
  demos_against_demos_gap: 0.0152632956
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 996.22
  length_ratio: 1.003794343
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 0.7577796934
  speed: 0.7588418011
  progress_ratio: 1.005201266
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [knee, 0.06006144646, -0.1059516691, -0.1066427621, 0.01275861695]
    - [rooty_vel, 0.04034141607, -0.002396789517, -0.01013803972, 1.596425632]
    - [knee_vel, 0.03604505223, -0.003036077644, -0.002956398677, 0.4003628846]
    - [rootz_vel, 0.02273419799, 0.003228016586, 0.001470852286, 0.567437183]
    - [rootx_vel, 0.01857972296, 0.7588418011, 0.7577796934, 0.1236906402]
    - [hip_vel, 0.006563677415, 0.0133082721, 0.01499698409, 2.691051073]
    - [ankle, 0.005665320178, -0.1090541171, -0.1114833611, 0.4862004068]
    - [rooty, 0.004990764266, -0.1537815142, -0.1540463017, 0.09729592684]
    - [hip, 0.004811555877, 0.3854008925, 0.3849994376, 0.1846014865]
    - [ankle_vel, 0.003973837571, -0.01464188402, -0.01334684719, 6.474263503]
    - [rootz, 0.003472916205, 0.04059979099, 0.04071732977, 0.04822835382]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
wall_s: 8.405697811
evaluated_run:
  directory: runs/pogo_s5000_L3
  state: done
  completed_iterations: 75

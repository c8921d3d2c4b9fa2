# treward evaluate --reward runs/strider_v2_seed0/reward.yaml --policy runs/strider_v2_seed0/policy.bin --bag strider/strider_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: strider
task_file: strider/v2/strider.yaml
ground_truth: true
reward_expression: 0.1485*back_hip - 5.558*front_hip - 0.2468*rootz_vel + 0.2819*back_hip*front_hip + 14.85*back_hip*rootz_vel - 1.285*front_hip*rootz_vel - 39.68*back_hip*front_hip*rootz_vel + 32.33*rootx_vel + 0.3288*rooty_vel + 21.03*rootx_vel^2 - 70.82*rootx_vel*rooty_vel - 96.57*rootx_vel^2*rooty_vel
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
  policy_file: runs/strider_v2_seed0/policy.bin
  pooled:
    episodes: 30
    return_mean: 1752.758644
    return_std: 18.26659435
    mean_x_velocity: 2.028637479
    mean_length: 1000
  std_of_seed_means: 5.978430142
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1761.204326
        return_std: 19.69349856
        mean_x_velocity: 2.035457564
        mean_length: 1000
        returns: [1770.642611, 1756.779856, 1725.700844, 1749.803837, 1767.681453, 1787.766817, 1777.42764, 1777.237335, 1729.03774, 1769.965128]
        x_velocities: [2.05000337, 2.034618255, 1.989042533, 2.014455442, 2.050177652, 2.069426206, 2.042651728, 2.054290697, 2.008740115, 2.041169643]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1748.875339
        return_std: 15.7003052
        mean_x_velocity: 2.023448937
        mean_length: 1000
        returns: [1738.256425, 1738.872086, 1723.361352, 1742.441071, 1749.034376, 1753.740445, 1775.46143, 1773.600724, 1757.26061, 1736.724873]
        x_velocities: [2.011676656, 2.015392311, 1.986191816, 2.024994526, 2.01882365, 2.019222618, 2.051755274, 2.049068658, 2.034665429, 2.022698427]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1748.196267
        return_std: 16.10736036
        mean_x_velocity: 2.027005936
        mean_length: 1000
        returns: [1776.376174, 1749.167415, 1766.950144, 1741.008578, 1758.671549, 1733.93865, 1749.849951, 1746.455013, 1715.658624, 1743.886575]
        x_velocities: [2.054803404, 2.022633751, 2.044630702, 2.009407518, 2.03932553, 2.016100107, 2.033269832, 2.036697943, 2.006478944, 2.006711629]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: strider/expert/policy.bin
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
return_ratio: 1.010076064
learned_return_gap: -1274.795082
correlation:
  pearson: 0.6893800661
  pearson_without_learner: 0.9454336908
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    learner_rollouts: 100
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 1746.550119, 13164.37065, 1000]
    - [expert_policy_rollouts, 1780.308999, 13814.51618, 1000]
    - [expert_policy_rollouts, 1740.708904, 12979.94118, 1000]
    - [expert_policy_rollouts, 1747.931123, 13220.89173, 1000]
    - [expert_policy_rollouts, 1739.363681, 13084.80638, 1000]
    - [expert_policy_rollouts, 1707.871246, 12501.95277, 1000]
    - [expert_policy_rollouts, 1746.486941, 13526.1898, 1000]
    - [expert_policy_rollouts, 1767.599601, 13547.23137, 1000]
    - [expert_policy_rollouts, 1742.969081, 13073.70075, 1000]
    - [expert_policy_rollouts, 1738.775348, 13024.21324, 1000]
    - [expert_policy_rollouts, 1721.252583, 12937.91859, 1000]
    - [expert_policy_rollouts, 1743.054016, 13175.67295, 1000]
    - [expert_policy_rollouts, 1709.262228, 12707.11845, 1000]
    - [expert_policy_rollouts, 1751.648646, 13186.5903, 1000]
    - [expert_policy_rollouts, 1724.796756, 12822.75837, 1000]
    - [expert_policy_rollouts, 1701.490896, 12530.84384, 1000]
    - [expert_policy_rollouts, 1729.903981, 12936.87816, 1000]
    - [expert_policy_rollouts, 1741.062121, 13149.23337, 1000]
    - [expert_policy_rollouts, 1761.338775, 13521.4795, 1000]
    - [expert_policy_rollouts, 1770.421205, 13567.05708, 1000]
    - [expert_policy_rollouts, 1730.202204, 12826.19884, 1000]
    - [expert_policy_rollouts, 1730.355984, 13021.59366, 1000]
    - [expert_policy_rollouts, 1732.944159, 13076.72074, 1000]
    - [expert_policy_rollouts, 1742.307095, 13265.90683, 1000]
    - [expert_policy_rollouts, 1737.142799, 12885.97596, 1000]
    - [expert_policy_rollouts, 1758.239142, 13390.71994, 1000]
    - [expert_policy_rollouts, 1738.895948, 13195.17209, 1000]
    - [expert_policy_rollouts, 1715.396972, 12854.91223, 1000]
    - [expert_policy_rollouts, 1773.38314, 13484.59055, 1000]
    - [expert_policy_rollouts, 1752.775508, 13395.27147, 1000]
    - [expert_policy_rollouts, 1746.302352, 13272.08145, 1000]
    - [expert_policy_rollouts, 1687.828562, 12426.80336, 1000]
    - [expert_policy_rollouts, 1740.93447, 13147.27648, 1000]
    - [expert_policy_rollouts, 1731.905113, 13041.84391, 1000]
    - [expert_policy_rollouts, 1741.541451, 12922.58039, 1000]
    - [expert_policy_rollouts, 1720.237773, 12766.95486, 1000]
    - [expert_policy_rollouts, 1748.168815, 13319.51592, 1000]
    - [expert_policy_rollouts, 1752.40166, 13208.85818, 1000]
    - [expert_policy_rollouts, 1708.067145, 12797.37335, 1000]
    - [expert_policy_rollouts, 1724.38355, 13073.69567, 1000]
    - [expert_policy_rollouts, 1732.064878, 13061.50397, 1000]
    - [expert_policy_rollouts, 1761.031935, 13510.45116, 1000]
    - [expert_policy_rollouts, 1778.081257, 13634.19409, 1000]
    - [expert_policy_rollouts, 1732.487998, 12960.3989, 1000]
    - [expert_policy_rollouts, 1771.695129, 13444.0138, 1000]
    - [expert_policy_rollouts, 1700.201098, 12528.64128, 1000]
    - [expert_policy_rollouts, 1751.899775, 13334.37998, 1000]
    - [expert_policy_rollouts, 1753.939288, 13287.25616, 1000]
    - [expert_policy_rollouts, 1730.084218, 12939.86124, 1000]
    - [expert_policy_rollouts, 1731.206499, 13045.21872, 1000]
    - [learner_rollouts, 1706.652254, 13534.78138, 1000]
    - [learner_rollouts, 1756.795279, 14172.57411, 1000]
    - [learner_rollouts, 1746.770648, 14209.8947, 1000]
    - [learner_rollouts, 1777.705141, 14402.5669, 1000]
    - [learner_rollouts, 1726.694284, 14023.01905, 1000]
    - [learner_rollouts, 1760.914814, 14453.89176, 1000]
    - [learner_rollouts, 1754.805141, 14028.69264, 1000]
    - [learner_rollouts, 1732.950802, 14059.82429, 1000]
    - [learner_rollouts, 1754.475903, 13980.02993, 1000]
    - [learner_rollouts, 1773.576697, 14627.87704, 1000]
    - [learner_rollouts, 1768.696884, 14571.16154, 1000]
    - [learner_rollouts, 1761.515056, 14477.3256, 1000]
    - [learner_rollouts, 1736.694324, 14004.88953, 1000]
    - [learner_rollouts, 1763.324059, 14546.73672, 1000]
    - [learner_rollouts, 1755.169053, 14108.98173, 1000]
    - [learner_rollouts, 1749.145361, 14180.43036, 1000]
    - [learner_rollouts, 1722.155667, 13757.43359, 1000]
    - [learner_rollouts, 1747.365841, 13939.7691, 1000]
    - [learner_rollouts, 1748.353213, 14154.99603, 1000]
    - [learner_rollouts, 1766.916859, 14248.81008, 1000]
    - [learner_rollouts, 1773.122637, 14617.91759, 1000]
    - [learner_rollouts, 1775.003004, 14501.85993, 1000]
    - [learner_rollouts, 1787.666939, 14572.16795, 1000]
    - [learner_rollouts, 1754.159419, 14594.41033, 1000]
    - [learner_rollouts, 1800.115937, 14677.93638, 1000]
    - [learner_rollouts, 1734.358744, 14185.82191, 1000]
    - [learner_rollouts, 1739.867508, 13983.90599, 1000]
    - [learner_rollouts, 1770.357294, 14542.30925, 1000]
    - [learner_rollouts, 1754.400494, 14298.41167, 1000]
    - [learner_rollouts, 1774.777762, 14285.16995, 1000]
    - [learner_rollouts, 1754.847842, 14112.72957, 1000]
    - [learner_rollouts, 1776.698283, 14744.43652, 1000]
    - [learner_rollouts, 1766.856289, 14305.93154, 1000]
    - [learner_rollouts, 1727.382903, 13958.22793, 1000]
    - [learner_rollouts, 1755.880558, 14377.6911, 1000]
    - [learner_rollouts, 1808.10406, 14828.8699, 1000]
    - [learner_rollouts, 1758.265026, 14134.46209, 1000]
    - [learner_rollouts, 1765.487476, 14658.0627, 1000]
    - [learner_rollouts, 1767.44038, 14369.9859, 1000]
    - [learner_rollouts, 1760.426502, 14241.81573, 1000]
    - [learner_rollouts, 1755.749695, 14429.9951, 1000]
    - [learner_rollouts, 1724.315203, 13878.44679, 1000]
    - [learner_rollouts, 1755.574643, 14182.00056, 1000]
    - [learner_rollouts, 1788.060511, 14785.02536, 1000]
    - [learner_rollouts, 1766.181607, 14369.53808, 1000]
    - [learner_rollouts, 1757.845962, 14519.3807, 1000]
    - [learner_rollouts, 1731.010762, 13915.94984, 1000]
    - [learner_rollouts, 1760.691185, 14191.08998, 1000]
    - [learner_rollouts, 1765.334105, 14297.8045, 1000]
    - [learner_rollouts, 1747.498694, 14184.25267, 1000]
    - [learner_rollouts, 1767.183265, 14422.47532, 1000]
    - [learner_rollouts, 1703.94297, 13680.33813, 1000]
    - [learner_rollouts, 1735.531013, 14191.7584, 1000]
    - [learner_rollouts, 1748.058429, 14023.51966, 1000]
    - [learner_rollouts, 1744.656716, 14203.58093, 1000]
    - [learner_rollouts, 1745.96419, 14317.33362, 1000]
    - [learner_rollouts, 1737.393618, 13835.38034, 1000]
    - [learner_rollouts, 1738.138653, 13926.47649, 1000]
    - [learner_rollouts, 1770.367652, 14313.67419, 1000]
    - [learner_rollouts, 1772.058286, 14550.5919, 1000]
    - [learner_rollouts, 1739.377851, 13842.06001, 1000]
    - [learner_rollouts, 1750.315507, 14205.8258, 1000]
    - [learner_rollouts, 1716.848084, 13891.4952, 1000]
    - [learner_rollouts, 1707.170872, 13594.09246, 1000]
    - [learner_rollouts, 1706.353129, 13756.78768, 1000]
    - [learner_rollouts, 1744.631456, 14028.26392, 1000]
    - [learner_rollouts, 1749.787825, 14324.11379, 1000]
    - [learner_rollouts, 1766.60969, 14203.16003, 1000]
    - [learner_rollouts, 1743.50303, 13848.38755, 1000]
    - [learner_rollouts, 1767.939301, 14263.18397, 1000]
    - [learner_rollouts, 1776.636268, 14513.21373, 1000]
    - [learner_rollouts, 1705.398974, 13754.7883, 1000]
    - [learner_rollouts, 1764.748652, 14385.58538, 1000]
    - [learner_rollouts, 1755.549216, 14313.35161, 1000]
    - [learner_rollouts, 1726.028634, 13950.70944, 1000]
    - [learner_rollouts, 1746.848426, 14280.11746, 1000]
    - [learner_rollouts, 1769.448607, 14422.36477, 1000]
    - [learner_rollouts, 1756.084023, 14162.91035, 1000]
    - [learner_rollouts, 1729.868324, 13972.37306, 1000]
    - [learner_rollouts, 1697.31065, 13458.57966, 1000]
    - [learner_rollouts, 1783.38872, 14572.89647, 1000]
    - [learner_rollouts, 1716.489071, 13801.30438, 1000]
    - [learner_rollouts, 1732.464082, 13920.61973, 1000]
    - [learner_rollouts, 1771.287184, 14486.10301, 1000]
    - [learner_rollouts, 1738.278296, 13967.2255, 1000]
    - [learner_rollouts, 1769.759936, 14527.82859, 1000]
    - [learner_rollouts, 1782.251336, 14427.28983, 1000]
    - [learner_rollouts, 1751.754939, 14393.69349, 1000]
    - [learner_rollouts, 1763.857792, 14196.70096, 1000]
    - [learner_rollouts, 1763.527303, 14334.38564, 1000]
    - [learner_rollouts, 1772.773469, 14355.55973, 1000]
    - [learner_rollouts, 1767.419472, 14608.22037, 1000]
    - [learner_rollouts, 1720.712004, 13771.16589, 1000]
    - [learner_rollouts, 1768.213447, 14520.33114, 1000]
    - [learner_rollouts, 1756.094489, 14388.13636, 1000]
    - [learner_rollouts, 1736.240231, 14019.07882, 1000]
    - [learner_rollouts, 1785.143631, 14682.81931, 1000]
    - [learner_rollouts, 1788.433951, 14790.59178, 1000]
    - [learner_rollouts, 1722.888849, 13643.60444, 1000]
    - [learner_rollouts, 1785.128628, 14529.43886, 1000]
wasserstein:
  w1: 0.4511920353
  w2: 0.5956066153
  states_per_set: 1000
  expert_states_available: 49791
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 46.81707227

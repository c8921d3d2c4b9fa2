# treward evaluate --reward runs/strider_v2_seed1/reward.yaml --policy runs/strider_v2_seed1/policy.bin --bag strider/strider_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: strider
task_file: strider/v2/strider.yaml
ground_truth: true
reward_expression: 0.2279*back_hip + 0.06804*front_hip - 0.1482*rootz_vel - 7.56*back_hip*front_hip - 16.33*back_hip*rootz_vel - 11.22*front_hip*rootz_vel - 30.18*back_hip*front_hip*rootz_vel + 27.9*rootx_vel + 1.354*rooty_vel + 35.12*rootx_vel^2 - 57.22*rootx_vel*rooty_vel - 186.9*rootx_vel^2*rooty_vel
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
  policy_file: runs/strider_v2_seed1/policy.bin
  pooled:
    episodes: 30
    return_mean: 1825.264608
    return_std: 30.79075587
    mean_x_velocity: 2.108005271
    mean_length: 1000
  std_of_seed_means: 8.54622471
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1837.206751
        return_std: 16.24516629
        mean_x_velocity: 2.119742303
        mean_length: 1000
        returns: [1832.814126, 1835.471641, 1799.576421, 1838.066312, 1832.505736, 1868.973939, 1849.543129, 1841.080431, 1837.869707, 1836.166063]
        x_velocities: [2.116981707, 2.124168822, 2.091032081, 2.123193377, 2.10778258, 2.149117916, 2.122072234, 2.120470918, 2.122376481, 2.12022691]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1817.682371
        return_std: 22.64725712
        mean_x_velocity: 2.100763766
        mean_length: 1000
        returns: [1828.797742, 1821.040666, 1774.781798, 1799.520962, 1826.469147, 1840.159058, 1825.980986, 1856.516602, 1810.683695, 1792.873055]
        x_velocities: [2.112062726, 2.101391468, 2.059912303, 2.084678613, 2.105331741, 2.127510926, 2.104949748, 2.141338769, 2.093154696, 2.077306671]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1820.904702
        return_std: 42.99179443
        mean_x_velocity: 2.103509744
        mean_length: 1000
        returns: [1839.024614, 1843.948179, 1811.402006, 1801.141169, 1823.902795, 1820.114339, 1821.482596, 1710.467578, 1882.047622, 1855.516119]
        x_velocities: [2.119729648, 2.129268144, 2.100276427, 2.084300558, 2.104367273, 2.097106229, 2.105493009, 1.994537298, 2.159351839, 2.140667012]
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
return_ratio: 1.051859648
learned_return_gap: -1350.179433
correlation:
  pearson: 0.9687960639
  pearson_without_learner: 0.9414449585
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    learner_rollouts: 100
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 1746.550119, 8654.118176, 1000]
    - [expert_policy_rollouts, 1780.308999, 9151.074442, 1000]
    - [expert_policy_rollouts, 1740.708904, 8515.788309, 1000]
    - [expert_policy_rollouts, 1747.931123, 8509.635191, 1000]
    - [expert_policy_rollouts, 1739.363681, 8485.00581, 1000]
    - [expert_policy_rollouts, 1707.871246, 7980.753145, 1000]
    - [expert_policy_rollouts, 1746.486941, 8776.230014, 1000]
    - [expert_policy_rollouts, 1767.599601, 8866.626424, 1000]
    - [expert_policy_rollouts, 1742.969081, 8375.394047, 1000]
    - [expert_policy_rollouts, 1738.775348, 8534.640856, 1000]
    - [expert_policy_rollouts, 1721.252583, 8265.416286, 1000]
    - [expert_policy_rollouts, 1743.054016, 8446.359424, 1000]
    - [expert_policy_rollouts, 1709.262228, 8115.409122, 1000]
    - [expert_policy_rollouts, 1751.648646, 8601.649733, 1000]
    - [expert_policy_rollouts, 1724.796756, 8182.826546, 1000]
    - [expert_policy_rollouts, 1701.490896, 7872.923779, 1000]
    - [expert_policy_rollouts, 1729.903981, 8226.083168, 1000]
    - [expert_policy_rollouts, 1741.062121, 8583.491503, 1000]
    - [expert_policy_rollouts, 1761.338775, 9018.082481, 1000]
    - [expert_policy_rollouts, 1770.421205, 8972.363842, 1000]
    - [expert_policy_rollouts, 1730.202204, 8341.99674, 1000]
    - [expert_policy_rollouts, 1730.355984, 8255.218081, 1000]
    - [expert_policy_rollouts, 1732.944159, 8503.436059, 1000]
    - [expert_policy_rollouts, 1742.307095, 8708.366193, 1000]
    - [expert_policy_rollouts, 1737.142799, 8246.448227, 1000]
    - [expert_policy_rollouts, 1758.239142, 8717.502097, 1000]
    - [expert_policy_rollouts, 1738.895948, 8565.798524, 1000]
    - [expert_policy_rollouts, 1715.396972, 8260.004049, 1000]
    - [expert_policy_rollouts, 1773.38314, 8917.11397, 1000]
    - [expert_policy_rollouts, 1752.775508, 8694.116121, 1000]
    - [expert_policy_rollouts, 1746.302352, 8614.494588, 1000]
    - [expert_policy_rollouts, 1687.828562, 7906.717855, 1000]
    - [expert_policy_rollouts, 1740.93447, 8359.49847, 1000]
    - [expert_policy_rollouts, 1731.905113, 8408.463418, 1000]
    - [expert_policy_rollouts, 1741.541451, 8319.061793, 1000]
    - [expert_policy_rollouts, 1720.237773, 8102.747169, 1000]
    - [expert_policy_rollouts, 1748.168815, 8652.096627, 1000]
    - [expert_policy_rollouts, 1752.40166, 8658.527365, 1000]
    - [expert_policy_rollouts, 1708.067145, 8091.485183, 1000]
    - [expert_policy_rollouts, 1724.38355, 8373.772895, 1000]
    - [expert_policy_rollouts, 1732.064878, 8344.939442, 1000]
    - [expert_policy_rollouts, 1761.031935, 8907.277429, 1000]
    - [expert_policy_rollouts, 1778.081257, 9055.505339, 1000]
    - [expert_policy_rollouts, 1732.487998, 8174.695318, 1000]
    - [expert_policy_rollouts, 1771.695129, 8813.648638, 1000]
    - [expert_policy_rollouts, 1700.201098, 7954.709595, 1000]
    - [expert_policy_rollouts, 1751.899775, 8629.566201, 1000]
    - [expert_policy_rollouts, 1753.939288, 8673.345651, 1000]
    - [expert_policy_rollouts, 1730.084218, 8204.496837, 1000]
    - [expert_policy_rollouts, 1731.206499, 8414.244374, 1000]
    - [learner_rollouts, 1860.219433, 9887.47673, 1000]
    - [learner_rollouts, 1798.773105, 8850.94944, 1000]
    - [learner_rollouts, 1833.327111, 9667.754465, 1000]
    - [learner_rollouts, 1824.203308, 9454.604709, 1000]
    - [learner_rollouts, 1860.879893, 9759.590463, 1000]
    - [learner_rollouts, 1840.98162, 9555.867976, 1000]
    - [learner_rollouts, 1841.399749, 9702.466231, 1000]
    - [learner_rollouts, 1804.628579, 9231.150111, 1000]
    - [learner_rollouts, 1844.794637, 9646.71721, 1000]
    - [learner_rollouts, 1828.658379, 9552.580457, 1000]
    - [learner_rollouts, 1834.789198, 9290.150354, 1000]
    - [learner_rollouts, 1826.098561, 9320.947349, 1000]
    - [learner_rollouts, 1837.089303, 9480.807666, 1000]
    - [learner_rollouts, 1840.339736, 9494.760916, 1000]
    - [learner_rollouts, 1874.767385, 9960.335899, 1000]
    - [learner_rollouts, 1825.151714, 9494.779159, 1000]
    - [learner_rollouts, 1823.992295, 9238.886665, 1000]
    - [learner_rollouts, 1853.806205, 9663.35321, 1000]
    - [learner_rollouts, 1835.067302, 9610.865345, 1000]
    - [learner_rollouts, 1812.688976, 9089.865532, 1000]
    - [learner_rollouts, 1808.72778, 8992.762296, 1000]
    - [learner_rollouts, 1829.684659, 9574.86264, 1000]
    - [learner_rollouts, 1824.991454, 9389.139364, 1000]
    - [learner_rollouts, 1818.550196, 9436.311711, 1000]
    - [learner_rollouts, 1812.236894, 9115.401799, 1000]
    - [learner_rollouts, 1835.192001, 9522.726979, 1000]
    - [learner_rollouts, 1824.494323, 9558.136987, 1000]
    - [learner_rollouts, 1880.202769, 10029.17827, 1000]
    - [learner_rollouts, 1827.492345, 9394.059679, 1000]
    - [learner_rollouts, 1829.043392, 9371.236684, 1000]
    - [learner_rollouts, 1860.949762, 9836.235437, 1000]
    - [learner_rollouts, 1809.494976, 9119.276272, 1000]
    - [learner_rollouts, 1800.719815, 9111.598194, 1000]
    - [learner_rollouts, 1807.715138, 9118.022304, 1000]
    - [learner_rollouts, 1749.291281, 8484.002708, 1000]
    - [learner_rollouts, 1803.014233, 9089.126264, 1000]
    - [learner_rollouts, 1802.561121, 8954.333873, 1000]
    - [learner_rollouts, 1858.378538, 9913.861605, 1000]
    - [learner_rollouts, 1824.290225, 9497.555468, 1000]
    - [learner_rollouts, 1836.469316, 9384.526563, 1000]
    - [learner_rollouts, 1832.203165, 9354.900726, 1000]
    - [learner_rollouts, 1833.487001, 9460.699095, 1000]
    - [learner_rollouts, 1833.832968, 9444.711406, 1000]
    - [learner_rollouts, 1823.155866, 9478.761835, 1000]
    - [learner_rollouts, 1836.275078, 9459.601436, 1000]
    - [learner_rollouts, 1852.259789, 9643.741148, 1000]
    - [learner_rollouts, 1821.392722, 9287.328268, 1000]
    - [learner_rollouts, 1850.95095, 9736.022037, 1000]
    - [learner_rollouts, 1808.514033, 9133.033786, 1000]
    - [learner_rollouts, 1856.623522, 9688.646484, 1000]
    - [learner_rollouts, 1839.572947, 9572.889029, 1000]
    - [learner_rollouts, 1842.622942, 9484.78054, 1000]
    - [learner_rollouts, 1855.347771, 9990.138538, 1000]
    - [learner_rollouts, 1842.414264, 9522.794687, 1000]
    - [learner_rollouts, 1836.426802, 9504.952736, 1000]
    - [learner_rollouts, 1794.580799, 9157.936073, 1000]
    - [learner_rollouts, 1772.710198, 8847.799351, 1000]
    - [learner_rollouts, 1829.042133, 9247.894151, 1000]
    - [learner_rollouts, 1832.057984, 9530.606975, 1000]
    - [learner_rollouts, 1801.806236, 9263.915874, 1000]
    - [learner_rollouts, 1812.910503, 9181.556607, 1000]
    - [learner_rollouts, 1830.878047, 9505.549503, 1000]
    - [learner_rollouts, 1812.403475, 9317.634234, 1000]
    - [learner_rollouts, 1835.944921, 9767.601983, 1000]
    - [learner_rollouts, 1845.9996, 9470.313898, 1000]
    - [learner_rollouts, 1815.931399, 9398.335449, 1000]
    - [learner_rollouts, 1823.883008, 9518.879886, 1000]
    - [learner_rollouts, 1814.696935, 9272.928672, 1000]
    - [learner_rollouts, 1815.509191, 9089.125995, 1000]
    - [learner_rollouts, 1832.225483, 9487.834656, 1000]
    - [learner_rollouts, 1855.696138, 9750.073338, 1000]
    - [learner_rollouts, 1835.048732, 9396.155873, 1000]
    - [learner_rollouts, 1814.289447, 9415.510746, 1000]
    - [learner_rollouts, 1809.933897, 9321.66407, 1000]
    - [learner_rollouts, 1837.601613, 9480.02614, 1000]
    - [learner_rollouts, 1817.497914, 9595.807258, 1000]
    - [learner_rollouts, 1844.636131, 9733.037234, 1000]
    - [learner_rollouts, 1813.647066, 9353.613322, 1000]
    - [learner_rollouts, 1808.611303, 8959.722571, 1000]
    - [learner_rollouts, 1835.3615, 9599.853284, 1000]
    - [learner_rollouts, 1820.413829, 9540.464991, 1000]
    - [learner_rollouts, 1831.841611, 9276.768587, 1000]
    - [learner_rollouts, 1827.22233, 9330.897784, 1000]
    - [learner_rollouts, 1836.045786, 9381.415094, 1000]
    - [learner_rollouts, 1784.246654, 9448.082388, 1000]
    - [learner_rollouts, 1808.461266, 9314.824125, 1000]
    - [learner_rollouts, 1856.717037, 9818.490063, 1000]
    - [learner_rollouts, 1834.730711, 9667.572278, 1000]
    - [learner_rollouts, 1834.58905, 9377.572274, 1000]
    - [learner_rollouts, 1841.600786, 9429.166594, 1000]
    - [learner_rollouts, 1839.752055, 9670.133664, 1000]
    - [learner_rollouts, 1816.61792, 9343.050936, 1000]
    - [learner_rollouts, 1802.243137, 8962.750551, 1000]
    - [learner_rollouts, 1838.455137, 9327.045697, 1000]
    - [learner_rollouts, 1836.579261, 9686.443216, 1000]
    - [learner_rollouts, 1796.604625, 8932.938942, 1000]
    - [learner_rollouts, 1829.028431, 9559.107262, 1000]
    - [learner_rollouts, 1802.943634, 9395.546326, 1000]
    - [learner_rollouts, 1840.140458, 9650.28016, 1000]
    - [learner_rollouts, 1842.056016, 9794.086489, 1000]
wasserstein:
  w1: 0.6237572019
  w2: 0.7398229604
  states_per_set: 1000
  expert_states_available: 49791
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 8.945456691

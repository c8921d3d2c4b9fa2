# treward evaluate --reward runs/strider_v2_seed2/reward.yaml --policy runs/strider_v2_seed2/policy.bin --bag strider/strider_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: strider
task_file: strider/v2/strider.yaml
ground_truth: true
reward_expression: 0.6011*back_hip + 2.085*front_hip - 0.1229*rootz_vel - 1.977*back_hip*front_hip + 9.214*back_hip*rootz_vel + 3.152*front_hip*rootz_vel - 21.8*back_hip*front_hip*rootz_vel + 18.43*rootx_vel + 1.021*rooty_vel + 22.8*rootx_vel^2 - 7.453*rootx_vel*rooty_vel + 54.19*rootx_vel^2*rooty_vel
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
  policy_file: runs/strider_v2_seed2/policy.bin
  pooled:
    episodes: 30
    return_mean: 1747.903496
    return_std: 21.28624823
    mean_x_velocity: 2.018453073
    mean_length: 1000
  std_of_seed_means: 3.018537384
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1751.944797
        return_std: 23.33085323
        mean_x_velocity: 2.022772707
        mean_length: 1000
        returns: [1750.892965, 1762.106506, 1761.099875, 1724.448595, 1738.396589, 1762.148143, 1770.132226, 1780.004617, 1770.650703, 1699.567754]
        x_velocities: [2.025949411, 2.036201447, 2.036079149, 1.990819974, 1.997864314, 2.033152743, 2.043324226, 2.054941784, 2.036093431, 1.973300587]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1744.691936
        return_std: 14.37922261
        mean_x_velocity: 2.012368964
        mean_length: 1000
        returns: [1732.260116, 1740.625381, 1752.209489, 1727.398837, 1747.930765, 1736.818849, 1731.744411, 1771.55456, 1767.934181, 1738.442769]
        x_velocities: [2.007219464, 2.009892451, 2.02334768, 1.991296394, 2.00473701, 2.001222378, 2.007400042, 2.041502413, 2.031722546, 2.005349265]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1747.073756
        return_std: 24.10161058
        mean_x_velocity: 2.020217549
        mean_length: 1000
        returns: [1746.916838, 1776.524442, 1725.585267, 1753.034487, 1776.268658, 1723.198604, 1755.790842, 1706.064058, 1777.934806, 1729.419555]
        x_velocities: [2.028300074, 2.045501183, 2.006985403, 2.019373449, 2.050758608, 1.992976383, 2.026830494, 1.976120556, 2.054366881, 2.000962456]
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
return_ratio: 1.00727815
learned_return_gap: -527.2823202
correlation:
  pearson: 0.3410525714
  pearson_without_learner: 0.9294258463
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    learner_rollouts: 100
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 1746.550119, 5173.173157, 1000]
    - [expert_policy_rollouts, 1780.308999, 5331.052274, 1000]
    - [expert_policy_rollouts, 1740.708904, 5061.318333, 1000]
    - [expert_policy_rollouts, 1747.931123, 5166.922725, 1000]
    - [expert_policy_rollouts, 1739.363681, 5119.914259, 1000]
    - [expert_policy_rollouts, 1707.871246, 4878.199103, 1000]
    - [expert_policy_rollouts, 1746.486941, 5262.223299, 1000]
    - [expert_policy_rollouts, 1767.599601, 5292.445246, 1000]
    - [expert_policy_rollouts, 1742.969081, 5064.764539, 1000]
    - [expert_policy_rollouts, 1738.775348, 5035.169604, 1000]
    - [expert_policy_rollouts, 1721.252583, 5114.900943, 1000]
    - [expert_policy_rollouts, 1743.054016, 5151.899374, 1000]
    - [expert_policy_rollouts, 1709.262228, 4987.987285, 1000]
    - [expert_policy_rollouts, 1751.648646, 5158.097564, 1000]
    - [expert_policy_rollouts, 1724.796756, 5065.603561, 1000]
    - [expert_policy_rollouts, 1701.490896, 4877.92166, 1000]
    - [expert_policy_rollouts, 1729.903981, 5078.39665, 1000]
    - [expert_policy_rollouts, 1741.062121, 5108.163981, 1000]
    - [expert_policy_rollouts, 1761.338775, 5268.063277, 1000]
    - [expert_policy_rollouts, 1770.421205, 5290.403349, 1000]
    - [expert_policy_rollouts, 1730.202204, 5007.625789, 1000]
    - [expert_policy_rollouts, 1730.355984, 5096.138744, 1000]
    - [expert_policy_rollouts, 1732.944159, 5149.346084, 1000]
    - [expert_policy_rollouts, 1742.307095, 5159.788052, 1000]
    - [expert_policy_rollouts, 1737.142799, 5090.785755, 1000]
    - [expert_policy_rollouts, 1758.239142, 5245.680719, 1000]
    - [expert_policy_rollouts, 1738.895948, 5084.372086, 1000]
    - [expert_policy_rollouts, 1715.396972, 4993.635891, 1000]
    - [expert_policy_rollouts, 1773.38314, 5237.093204, 1000]
    - [expert_policy_rollouts, 1752.775508, 5227.434062, 1000]
    - [expert_policy_rollouts, 1746.302352, 5191.596233, 1000]
    - [expert_policy_rollouts, 1687.828562, 4792.07449, 1000]
    - [expert_policy_rollouts, 1740.93447, 5103.169644, 1000]
    - [expert_policy_rollouts, 1731.905113, 5089.723447, 1000]
    - [expert_policy_rollouts, 1741.541451, 4997.900526, 1000]
    - [expert_policy_rollouts, 1720.237773, 4957.078451, 1000]
    - [expert_policy_rollouts, 1748.168815, 5192.829619, 1000]
    - [expert_policy_rollouts, 1752.40166, 5190.587506, 1000]
    - [expert_policy_rollouts, 1708.067145, 4983.543239, 1000]
    - [expert_policy_rollouts, 1724.38355, 5109.337604, 1000]
    - [expert_policy_rollouts, 1732.064878, 5096.772046, 1000]
    - [expert_policy_rollouts, 1761.031935, 5255.636975, 1000]
    - [expert_policy_rollouts, 1778.081257, 5344.228577, 1000]
    - [expert_policy_rollouts, 1732.487998, 5045.06997, 1000]
    - [expert_policy_rollouts, 1771.695129, 5273.555487, 1000]
    - [expert_policy_rollouts, 1700.201098, 4847.816433, 1000]
    - [expert_policy_rollouts, 1751.899775, 5173.083974, 1000]
    - [expert_policy_rollouts, 1753.939288, 5227.659339, 1000]
    - [expert_policy_rollouts, 1730.084218, 5040.142769, 1000]
    - [expert_policy_rollouts, 1731.206499, 5021.314247, 1000]
    - [learner_rollouts, 1728.418582, 5554.270506, 1000]
    - [learner_rollouts, 1720.543975, 5596.99705, 1000]
    - [learner_rollouts, 1711.28188, 5509.674997, 1000]
    - [learner_rollouts, 1740.873964, 5664.288699, 1000]
    - [learner_rollouts, 1762.717607, 5758.824928, 1000]
    - [learner_rollouts, 1769.878436, 5751.703997, 1000]
    - [learner_rollouts, 1751.178478, 5705.853185, 1000]
    - [learner_rollouts, 1732.691202, 5576.103126, 1000]
    - [learner_rollouts, 1691.252358, 5430.128955, 1000]
    - [learner_rollouts, 1737.16045, 5611.387301, 1000]
    - [learner_rollouts, 1739.30645, 5624.045933, 1000]
    - [learner_rollouts, 1731.985948, 5639.919476, 1000]
    - [learner_rollouts, 1742.405712, 5671.746637, 1000]
    - [learner_rollouts, 1740.181282, 5649.022222, 1000]
    - [learner_rollouts, 1706.633161, 5435.996647, 1000]
    - [learner_rollouts, 1745.689922, 5673.825329, 1000]
    - [learner_rollouts, 1710.241542, 5511.189486, 1000]
    - [learner_rollouts, 1758.220449, 5818.515361, 1000]
    - [learner_rollouts, 1758.329039, 5771.809873, 1000]
    - [learner_rollouts, 1744.308715, 5674.159317, 1000]
    - [learner_rollouts, 1743.486889, 5722.611958, 1000]
    - [learner_rollouts, 1711.826622, 5540.086037, 1000]
    - [learner_rollouts, 1727.332993, 5468.406404, 1000]
    - [learner_rollouts, 1737.398916, 5588.558684, 1000]
    - [learner_rollouts, 1712.833381, 5535.302038, 1000]
    - [learner_rollouts, 1799.271288, 5961.920253, 1000]
    - [learner_rollouts, 1726.459267, 5444.617576, 1000]
    - [learner_rollouts, 1731.011, 5632.927073, 1000]
    - [learner_rollouts, 1747.879804, 5694.688853, 1000]
    - [learner_rollouts, 1739.121464, 5611.944978, 1000]
    - [learner_rollouts, 1727.536256, 5593.783236, 1000]
    - [learner_rollouts, 1780.32489, 5858.667548, 1000]
    - [learner_rollouts, 1729.402206, 5597.920056, 1000]
    - [learner_rollouts, 1715.431172, 5550.163238, 1000]
    - [learner_rollouts, 1717.718598, 5505.547117, 1000]
    - [learner_rollouts, 1712.920928, 5434.107564, 1000]
    - [learner_rollouts, 1702.707748, 5467.313803, 1000]
    - [learner_rollouts, 1725.845282, 5567.657047, 1000]
    - [learner_rollouts, 1761.877463, 5725.303626, 1000]
    - [learner_rollouts, 1735.107505, 5644.424628, 1000]
    - [learner_rollouts, 1733.664035, 5590.731434, 1000]
    - [learner_rollouts, 1749.301176, 5661.756838, 1000]
    - [learner_rollouts, 1730.615972, 5616.072506, 1000]
    - [learner_rollouts, 1762.047396, 5717.545655, 1000]
    - [learner_rollouts, 1736.056158, 5574.126795, 1000]
    - [learner_rollouts, 1717.062287, 5455.495393, 1000]
    - [learner_rollouts, 1695.839457, 5418.563343, 1000]
    - [learner_rollouts, 1727.660658, 5564.642155, 1000]
    - [learner_rollouts, 1726.558396, 5494.035166, 1000]
    - [learner_rollouts, 1749.100192, 5758.65191, 1000]
    - [learner_rollouts, 1686.375723, 5366.677898, 1000]
    - [learner_rollouts, 1726.791745, 5495.353102, 1000]
    - [learner_rollouts, 1727.603145, 5616.643494, 1000]
    - [learner_rollouts, 1731.792447, 5543.513465, 1000]
    - [learner_rollouts, 1723.182492, 5585.259332, 1000]
    - [learner_rollouts, 1753.897235, 5732.584019, 1000]
    - [learner_rollouts, 1771.195105, 5724.731201, 1000]
    - [learner_rollouts, 1741.4301, 5567.076762, 1000]
    - [learner_rollouts, 1711.620117, 5540.458521, 1000]
    - [learner_rollouts, 1758.609215, 5745.437905, 1000]
    - [learner_rollouts, 1739.888131, 5602.635018, 1000]
    - [learner_rollouts, 1744.602222, 5648.544044, 1000]
    - [learner_rollouts, 1747.92521, 5612.894537, 1000]
    - [learner_rollouts, 1696.590365, 5298.387863, 1000]
    - [learner_rollouts, 1721.811557, 5635.648135, 1000]
    - [learner_rollouts, 1720.369624, 5611.57199, 1000]
    - [learner_rollouts, 1681.154922, 5257.340184, 1000]
    - [learner_rollouts, 1682.925918, 5380.494765, 1000]
    - [learner_rollouts, 1779.350959, 5722.667052, 1000]
    - [learner_rollouts, 1717.515235, 5459.473383, 1000]
    - [learner_rollouts, 1770.43657, 5769.195186, 1000]
    - [learner_rollouts, 1726.182499, 5486.742847, 1000]
    - [learner_rollouts, 1746.534645, 5702.672087, 1000]
    - [learner_rollouts, 1740.331212, 5613.957174, 1000]
    - [learner_rollouts, 1699.552264, 5432.307933, 1000]
    - [learner_rollouts, 1768.714202, 5801.953974, 1000]
    - [learner_rollouts, 1737.490517, 5665.34776, 1000]
    - [learner_rollouts, 1766.378818, 5747.239784, 1000]
    - [learner_rollouts, 1697.516035, 5423.934438, 1000]
    - [learner_rollouts, 1739.970495, 5593.244678, 1000]
    - [learner_rollouts, 1757.76665, 5740.012276, 1000]
    - [learner_rollouts, 1732.311628, 5579.111046, 1000]
    - [learner_rollouts, 1715.711696, 5545.704029, 1000]
    - [learner_rollouts, 1754.929954, 5670.771082, 1000]
    - [learner_rollouts, 1767.316847, 5767.004846, 1000]
    - [learner_rollouts, 1732.24607, 5520.897896, 1000]
    - [learner_rollouts, 1736.611763, 5694.391114, 1000]
    - [learner_rollouts, 1736.654327, 5636.846338, 1000]
    - [learner_rollouts, 1732.658645, 5612.092724, 1000]
    - [learner_rollouts, 1735.240334, 5592.409251, 1000]
    - [learner_rollouts, 1735.275542, 5493.921439, 1000]
    - [learner_rollouts, 1734.572869, 5648.734633, 1000]
    - [learner_rollouts, 1756.562462, 5739.280798, 1000]
    - [learner_rollouts, 1737.298832, 5642.744102, 1000]
    - [learner_rollouts, 1687.915629, 5417.194895, 1000]
    - [learner_rollouts, 1712.815576, 5466.636121, 1000]
    - [learner_rollouts, 1775.618411, 5797.943618, 1000]
    - [learner_rollouts, 1718.652439, 5446.71286, 1000]
    - [learner_rollouts, 1757.752503, 5782.892482, 1000]
    - [learner_rollouts, 1720.477685, 5530.823739, 1000]
wasserstein:
  w1: 0.1886287386
  w2: 0.237828132
  states_per_set: 1000
  expert_states_available: 49791
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 29.09497244

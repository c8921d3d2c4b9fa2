# treward evaluate --reward runs/strider_v2_seed2/reward.yaml --policy runs/strider_v2_seed2/policy.bin --bag strider/strider_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: strider
task_file: strider/v2/strider.yaml
ground_truth: true
reward_expression: 0.6011*back_hip + 2.085*front_hip - 0.1229*rootz_vel - 1.977*back_hip*front_hip + 9.214*back_hip*rootz_vel + 3.152*front_hip*rootz_vel - 21.8*back_hip*front_hip*rootz_vel + 18.43*rootx_vel + 1.021*rooty_vel + 22.8*rootx_vel^2 - 7.453*rootx_vel*rooty_vel + 54.19*rootx_vel^2*rooty_vel
reward_parameters: 12
config:
  protocol: paper
  episodes: 5
  seeds: 1
  seed_base: 3000000
  correlation_trajectories: 150
  wasserstein_states: 1000
  wasserstein_seed: 0
  max_episode_steps: 1000
  terminate_when_unhealthy: false
  actions: stochastic
learner:
  policy_file: runs/strider_v2_seed2/policy.bin
  pooled:
    episodes: 5
    return_mean: 1729.921191
    return_std: 22.66820771
    mean_x_velocity: 2.002194753
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 1729.921191
        return_std: 22.66820771
        mean_x_velocity: 2.002194753
        mean_length: 1000
        returns: [1712.828837, 1761.01014, 1717.953546, 1704.768737, 1753.044695]
        x_velocities: [1.979590663, 2.034043132, 1.990224392, 1.980606806, 2.026508774]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: strider/expert/policy.bin
  pooled:
    episodes: 5
    return_mean: 1702.836908
    return_std: 11.38839741
    mean_x_velocity: 1.906586366
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 1702.836908
        return_std: 11.38839741
        mean_x_velocity: 1.906586366
        mean_length: 1000
        returns: [1699.188452, 1700.958557, 1723.794019, 1701.179436, 1689.064078]
        x_velocities: [1.905115642, 1.906616372, 1.920327378, 1.901772915, 1.899099525]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_reference: expert_policy
expert_return: 1702.836908
return_ratio: 1.015905389
learned_return_gap: -409.6132178
correlation:
  pearson: 0.761780142
  pearson_without_learner: 0.9673758559
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    learner_rollouts: 100
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 1748.373544, 5259.954304, 1000]
    - [expert_policy_rollouts, 1717.554479, 4931.27166, 1000]
    - [expert_policy_rollouts, 1704.94076, 4917.091816, 1000]
    - [expert_policy_rollouts, 1735.454438, 5103.081001, 1000]
    - [expert_policy_rollouts, 1750.783734, 5146.949775, 1000]
    - [expert_policy_rollouts, 1731.66086, 5054.861658, 1000]
    - [expert_policy_rollouts, 1729.25603, 5064.252429, 1000]
    - [expert_policy_rollouts, 1709.273634, 4982.018327, 1000]
    - [expert_policy_rollouts, 1689.173742, 4848.922971, 1000]
    - [expert_policy_rollouts, 1708.992245, 4871.405416, 1000]
    - [expert_policy_rollouts, 1679.614131, 4663.55161, 1000]
    - [expert_policy_rollouts, 1673.393322, 4736.577871, 1000]
    - [expert_policy_rollouts, 1701.07224, 4856.909136, 1000]
    - [expert_policy_rollouts, 1716.702178, 4947.913873, 1000]
    - [expert_policy_rollouts, 1726.990293, 5083.415096, 1000]
    - [expert_policy_rollouts, 1715.711091, 4991.261004, 1000]
    - [expert_policy_rollouts, 1714.983994, 4941.907921, 1000]
    - [expert_policy_rollouts, 1745.890574, 5105.785029, 1000]
    - [expert_policy_rollouts, 1676.877516, 4781.450565, 1000]
    - [expert_policy_rollouts, 1718.804676, 4967.56813, 1000]
    - [expert_policy_rollouts, 1670.624439, 4761.792158, 1000]
    - [expert_policy_rollouts, 1709.730837, 4962.081933, 1000]
    - [expert_policy_rollouts, 1702.237778, 4898.42004, 1000]
    - [expert_policy_rollouts, 1717.408837, 4976.188705, 1000]
    - [expert_policy_rollouts, 1659.917564, 4660.941174, 1000]
    - [expert_policy_rollouts, 1709.303169, 4901.823039, 1000]
    - [expert_policy_rollouts, 1672.756854, 4631.942085, 1000]
    - [expert_policy_rollouts, 1676.81167, 4740.388325, 1000]
    - [expert_policy_rollouts, 1672.915638, 4746.322665, 1000]
    - [expert_policy_rollouts, 1707.6611, 4964.734412, 1000]
    - [expert_policy_rollouts, 1698.957821, 4933.482696, 1000]
    - [expert_policy_rollouts, 1676.687214, 4669.177817, 1000]
    - [expert_policy_rollouts, 1714.736724, 4954.267872, 1000]
    - [expert_policy_rollouts, 1696.311967, 4860.250635, 1000]
    - [expert_policy_rollouts, 1659.614094, 4643.237627, 1000]
    - [expert_policy_rollouts, 1715.704902, 4995.344401, 1000]
    - [expert_policy_rollouts, 1686.995505, 4714.977436, 1000]
    - [expert_policy_rollouts, 1663.886714, 4649.050138, 1000]
    - [expert_policy_rollouts, 1679.683968, 4808.464493, 1000]
    - [expert_policy_rollouts, 1717.919501, 5020.78661, 1000]
    - [expert_policy_rollouts, 1718.702054, 4956.590789, 1000]
    - [expert_policy_rollouts, 1659.308263, 4592.905799, 1000]
    - [expert_policy_rollouts, 1694.152922, 4777.275909, 1000]
    - [expert_policy_rollouts, 1665.169561, 4678.728872, 1000]
    - [expert_policy_rollouts, 1703.647973, 4918.232948, 1000]
    - [expert_policy_rollouts, 1721.406582, 5051.388792, 1000]
    - [expert_policy_rollouts, 1661.34696, 4635.565726, 1000]
    - [expert_policy_rollouts, 1693.665958, 4885.684869, 1000]
    - [expert_policy_rollouts, 1651.738967, 4562.619446, 1000]
    - [expert_policy_rollouts, 1751.276653, 5151.956627, 1000]
    - [learner_rollouts, 1704.348729, 5370.915583, 1000]
    - [learner_rollouts, 1707.273745, 5409.900048, 1000]
    - [learner_rollouts, 1744.950687, 5741.554511, 1000]
    - [learner_rollouts, 1722.233258, 5542.089979, 1000]
    - [learner_rollouts, 1731.115867, 5539.645215, 1000]
    - [learner_rollouts, 1745.856577, 5671.839725, 1000]
    - [learner_rollouts, 1683.797286, 5308.699119, 1000]
    - [learner_rollouts, 1732.821216, 5626.754038, 1000]
    - [learner_rollouts, 1731.759138, 5520.291732, 1000]
    - [learner_rollouts, 1754.752047, 5755.117926, 1000]
    - [learner_rollouts, 1766.130351, 5688.60235, 1000]
    - [learner_rollouts, 1692.082322, 5400.869517, 1000]
    - [learner_rollouts, 1736.534506, 5493.265759, 1000]
    - [learner_rollouts, 1718.273344, 5504.408935, 1000]
    - [learner_rollouts, 1722.330416, 5626.617671, 1000]
    - [learner_rollouts, 1737.247893, 5555.382979, 1000]
    - [learner_rollouts, 1720.500256, 5512.254149, 1000]
    - [learner_rollouts, 1736.760142, 5569.459283, 1000]
    - [learner_rollouts, 1740.19331, 5616.200766, 1000]
    - [learner_rollouts, 1732.29325, 5530.377343, 1000]
    - [learner_rollouts, 1746.210492, 5668.04274, 1000]
    - [learner_rollouts, 1675.150374, 5233.519083, 1000]
    - [learner_rollouts, 1745.165958, 5649.738513, 1000]
    - [learner_rollouts, 1677.549419, 5242.180374, 1000]
    - [learner_rollouts, 1713.489596, 5520.83232, 1000]
    - [learner_rollouts, 1761.327191, 5703.604256, 1000]
    - [learner_rollouts, 1737.525045, 5627.437493, 1000]
    - [learner_rollouts, 1775.089349, 5798.167177, 1000]
    - [learner_rollouts, 1704.280182, 5427.514556, 1000]
    - [learner_rollouts, 1728.79852, 5528.881597, 1000]
    - [learner_rollouts, 1693.883055, 5323.007167, 1000]
    - [learner_rollouts, 1765.319539, 5753.118203, 1000]
    - [learner_rollouts, 1704.696899, 5415.322637, 1000]
    - [learner_rollouts, 1677.80042, 5263.167344, 1000]
    - [learner_rollouts, 1760.525296, 5643.722769, 1000]
    - [learner_rollouts, 1758.29807, 5658.473654, 1000]
    - [learner_rollouts, 1723.972134, 5545.476774, 1000]
    - [learner_rollouts, 1721.915237, 5517.262863, 1000]
    - [learner_rollouts, 1750.667196, 5630.714646, 1000]
    - [learner_rollouts, 1730.379609, 5605.264917, 1000]
    - [learner_rollouts, 1737.390291, 5563.794079, 1000]
    - [learner_rollouts, 1744.732266, 5662.141564, 1000]
    - [learner_rollouts, 1734.203958, 5658.128819, 1000]
    - [learner_rollouts, 1731.083414, 5623.939946, 1000]
    - [learner_rollouts, 1733.680206, 5559.985176, 1000]
    - [learner_rollouts, 1751.23451, 5624.443557, 1000]
    - [learner_rollouts, 1701.985487, 5396.02923, 1000]
    - [learner_rollouts, 1746.013936, 5602.799789, 1000]
    - [learner_rollouts, 1684.086006, 5344.169792, 1000]
    - [learner_rollouts, 1691.847986, 5273.071668, 1000]
    - [learner_rollouts, 1702.089314, 5362.294132, 1000]
    - [learner_rollouts, 1675.654601, 5290.157338, 1000]
    - [learner_rollouts, 1692.854662, 5461.754103, 1000]
    - [learner_rollouts, 1713.872865, 5468.101547, 1000]
    - [learner_rollouts, 1735.32268, 5712.874483, 1000]
    - [learner_rollouts, 1678.339448, 5305.303361, 1000]
    - [learner_rollouts, 1742.477686, 5606.080935, 1000]
    - [learner_rollouts, 1735.034731, 5606.744253, 1000]
    - [learner_rollouts, 1700.969184, 5374.645779, 1000]
    - [learner_rollouts, 1742.853057, 5618.748286, 1000]
    - [learner_rollouts, 1763.318991, 5746.270662, 1000]
    - [learner_rollouts, 1724.289895, 5559.49231, 1000]
    - [learner_rollouts, 1752.261861, 5580.13649, 1000]
    - [learner_rollouts, 1776.976138, 5861.129155, 1000]
    - [learner_rollouts, 1727.035571, 5576.233256, 1000]
    - [learner_rollouts, 1695.553557, 5369.965672, 1000]
    - [learner_rollouts, 1708.636051, 5492.3204, 1000]
    - [learner_rollouts, 1732.306701, 5613.556705, 1000]
    - [learner_rollouts, 1733.526567, 5587.375818, 1000]
    - [learner_rollouts, 1710.817255, 5445.792925, 1000]
    - [learner_rollouts, 1733.484129, 5651.32982, 1000]
    - [learner_rollouts, 1716.598597, 5438.302118, 1000]
    - [learner_rollouts, 1716.300741, 5458.870166, 1000]
    - [learner_rollouts, 1710.28442, 5402.021368, 1000]
    - [learner_rollouts, 1728.71056, 5556.326716, 1000]
    - [learner_rollouts, 1731.10425, 5576.125253, 1000]
    - [learner_rollouts, 1763.962165, 5707.745777, 1000]
    - [learner_rollouts, 1747.270552, 5628.174241, 1000]
    - [learner_rollouts, 1722.781055, 5559.750708, 1000]
    - [learner_rollouts, 1742.867257, 5649.714471, 1000]
    - [learner_rollouts, 1753.497833, 5639.761171, 1000]
    - [learner_rollouts, 1727.259615, 5543.297692, 1000]
    - [learner_rollouts, 1703.912367, 5438.801416, 1000]
    - [learner_rollouts, 1736.187629, 5566.304126, 1000]
    - [learner_rollouts, 1704.02568, 5339.989245, 1000]
    - [learner_rollouts, 1735.860906, 5520.012991, 1000]
    - [learner_rollouts, 1726.776068, 5538.380281, 1000]
    - [learner_rollouts, 1689.192648, 5339.204663, 1000]
    - [learner_rollouts, 1669.502761, 5332.678489, 1000]
    - [learner_rollouts, 1746.671736, 5603.753113, 1000]
    - [learner_rollouts, 1729.881628, 5502.86621, 1000]
    - [learner_rollouts, 1731.467155, 5575.131358, 1000]
    - [learner_rollouts, 1760.913527, 5712.209217, 1000]
    - [learner_rollouts, 1715.915548, 5481.353425, 1000]
    - [learner_rollouts, 1718.911934, 5525.760295, 1000]
    - [learner_rollouts, 1728.790694, 5483.637608, 1000]
    - [learner_rollouts, 1768.174941, 5761.542858, 1000]
    - [learner_rollouts, 1767.80264, 5783.300171, 1000]
    - [learner_rollouts, 1685.457314, 5275.786264, 1000]
    - [learner_rollouts, 1738.31597, 5568.590693, 1000]
wasserstein:
  w1: 0.1980252581
  w2: 0.2483831167
  states_per_set: 1000
  expert_states_available: 49791
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 12.6904255

# treward evaluate --reward runs/strider_v2_seed0/reward.yaml --policy runs/strider_v2_seed0/policy.bin --bag strider/strider_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: strider
task_file: strider/v2/strider.yaml
ground_truth: true
reward_expression: 0.1485*back_hip - 5.558*front_hip - 0.2468*rootz_vel + 0.2819*back_hip*front_hip + 14.85*back_hip*rootz_vel - 1.285*front_hip*rootz_vel - 39.68*back_hip*front_hip*rootz_vel + 32.33*rootx_vel + 0.3288*rooty_vel + 21.03*rootx_vel^2 - 70.82*rootx_vel*rooty_vel - 96.57*rootx_vel^2*rooty_vel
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
  policy_file: runs/strider_v2_seed0/policy.bin
  pooled:
    episodes: 5
    return_mean: 1737.160417
    return_std: 17.17622347
    mean_x_velocity: 2.009247962
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 1737.160417
        return_std: 17.17622347
        mean_x_velocity: 2.009247962
        mean_length: 1000
        returns: [1729.588335, 1738.11077, 1767.266333, 1714.584257, 1736.252389]
        x_velocities: [1.998602114, 2.008326554, 2.036223236, 1.998803464, 2.004284443]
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
return_ratio: 1.020156662
learned_return_gap: -1068.825329
correlation:
  pearson: 0.8587851689
  pearson_without_learner: 0.9574098729
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    learner_rollouts: 100
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 1748.373544, 13335.36913, 1000]
    - [expert_policy_rollouts, 1717.554479, 12715.91304, 1000]
    - [expert_policy_rollouts, 1704.94076, 12608.19411, 1000]
    - [expert_policy_rollouts, 1735.454438, 13114.49648, 1000]
    - [expert_policy_rollouts, 1750.783734, 13026.7326, 1000]
    - [expert_policy_rollouts, 1731.66086, 13027.18363, 1000]
    - [expert_policy_rollouts, 1729.25603, 12975.05961, 1000]
    - [expert_policy_rollouts, 1709.273634, 12927.04494, 1000]
    - [expert_policy_rollouts, 1689.173742, 12493.88839, 1000]
    - [expert_policy_rollouts, 1708.992245, 12485.34313, 1000]
    - [expert_policy_rollouts, 1679.614131, 11962.83332, 1000]
    - [expert_policy_rollouts, 1673.393322, 12396.40388, 1000]
    - [expert_policy_rollouts, 1701.07224, 12443.16964, 1000]
    - [expert_policy_rollouts, 1716.702178, 12738.98322, 1000]
    - [expert_policy_rollouts, 1726.990293, 12999.98073, 1000]
    - [expert_policy_rollouts, 1715.711091, 12745.98154, 1000]
    - [expert_policy_rollouts, 1714.983994, 12738.91236, 1000]
    - [expert_policy_rollouts, 1745.890574, 13099.03863, 1000]
    - [expert_policy_rollouts, 1676.877516, 12237.44687, 1000]
    - [expert_policy_rollouts, 1718.804676, 12825.01707, 1000]
    - [expert_policy_rollouts, 1670.624439, 12264.24573, 1000]
    - [expert_policy_rollouts, 1709.730837, 12644.6249, 1000]
    - [expert_policy_rollouts, 1702.237778, 12500.63551, 1000]
    - [expert_policy_rollouts, 1717.408837, 12787.23231, 1000]
    - [expert_policy_rollouts, 1659.917564, 12033.11065, 1000]
    - [expert_policy_rollouts, 1709.303169, 12616.75902, 1000]
    - [expert_policy_rollouts, 1672.756854, 11908.39411, 1000]
    - [expert_policy_rollouts, 1676.81167, 12192.08284, 1000]
    - [expert_policy_rollouts, 1672.915638, 12083.87075, 1000]
    - [expert_policy_rollouts, 1707.6611, 12764.18801, 1000]
    - [expert_policy_rollouts, 1698.957821, 12544.08328, 1000]
    - [expert_policy_rollouts, 1676.687214, 12165.64902, 1000]
    - [expert_policy_rollouts, 1714.736724, 12689.57221, 1000]
    - [expert_policy_rollouts, 1696.311967, 12582.36996, 1000]
    - [expert_policy_rollouts, 1659.614094, 11886.44608, 1000]
    - [expert_policy_rollouts, 1715.704902, 12876.86287, 1000]
    - [expert_policy_rollouts, 1686.995505, 12162.79421, 1000]
    - [expert_policy_rollouts, 1663.886714, 12114.65473, 1000]
    - [expert_policy_rollouts, 1679.683968, 12250.53538, 1000]
    - [expert_policy_rollouts, 1717.919501, 12908.70145, 1000]
    - [expert_policy_rollouts, 1718.702054, 12744.17559, 1000]
    - [expert_policy_rollouts, 1659.308263, 11860.33151, 1000]
    - [expert_policy_rollouts, 1694.152922, 12382.35707, 1000]
    - [expert_policy_rollouts, 1665.169561, 12155.79756, 1000]
    - [expert_policy_rollouts, 1703.647973, 12500.81884, 1000]
    - [expert_policy_rollouts, 1721.406582, 12946.74207, 1000]
    - [expert_policy_rollouts, 1661.34696, 12008.37, 1000]
    - [expert_policy_rollouts, 1693.665958, 12595.63413, 1000]
    - [expert_policy_rollouts, 1651.738967, 11686.15139, 1000]
    - [expert_policy_rollouts, 1751.276653, 13309.7968, 1000]
    - [learner_rollouts, 1769.859792, 14438.22344, 1000]
    - [learner_rollouts, 1737.883258, 13887.52575, 1000]
    - [learner_rollouts, 1743.765941, 14164.94354, 1000]
    - [learner_rollouts, 1751.097942, 14323.01749, 1000]
    - [learner_rollouts, 1733.320443, 13945.60561, 1000]
    - [learner_rollouts, 1721.912441, 13878.37601, 1000]
    - [learner_rollouts, 1726.031189, 13982.82786, 1000]
    - [learner_rollouts, 1764.35127, 14417.45467, 1000]
    - [learner_rollouts, 1762.91672, 14229.68172, 1000]
    - [learner_rollouts, 1757.58798, 14492.19314, 1000]
    - [learner_rollouts, 1725.628675, 14036.08534, 1000]
    - [learner_rollouts, 1713.102982, 14024.58591, 1000]
    - [learner_rollouts, 1740.425684, 14012.31845, 1000]
    - [learner_rollouts, 1765.809178, 14310.98476, 1000]
    - [learner_rollouts, 1741.737129, 14125.50463, 1000]
    - [learner_rollouts, 1735.249014, 13840.3304, 1000]
    - [learner_rollouts, 1766.575533, 14376.69421, 1000]
    - [learner_rollouts, 1738.765067, 13948.59299, 1000]
    - [learner_rollouts, 1738.059777, 14103.02903, 1000]
    - [learner_rollouts, 1713.917636, 13848.31928, 1000]
    - [learner_rollouts, 1732.492299, 14242.01665, 1000]
    - [learner_rollouts, 1736.05897, 13887.38273, 1000]
    - [learner_rollouts, 1755.853332, 14395.95552, 1000]
    - [learner_rollouts, 1742.007894, 14036.05489, 1000]
    - [learner_rollouts, 1771.192325, 14528.03902, 1000]
    - [learner_rollouts, 1751.752031, 14128.93414, 1000]
    - [learner_rollouts, 1743.203553, 14091.92312, 1000]
    - [learner_rollouts, 1731.251583, 14142.79627, 1000]
    - [learner_rollouts, 1699.81958, 13581.86193, 1000]
    - [learner_rollouts, 1746.710236, 14396.56832, 1000]
    - [learner_rollouts, 1730.692884, 13872.81653, 1000]
    - [learner_rollouts, 1705.246571, 13595.89084, 1000]
    - [learner_rollouts, 1745.742911, 14114.38631, 1000]
    - [learner_rollouts, 1704.165358, 13593.31248, 1000]
    - [learner_rollouts, 1734.621205, 13876.83543, 1000]
    - [learner_rollouts, 1733.180046, 13978.80099, 1000]
    - [learner_rollouts, 1742.144013, 14140.76126, 1000]
    - [learner_rollouts, 1726.223429, 13975.84776, 1000]
    - [learner_rollouts, 1734.408682, 13945.26968, 1000]
    - [learner_rollouts, 1728.405662, 13840.28702, 1000]
    - [learner_rollouts, 1741.804712, 14178.00421, 1000]
    - [learner_rollouts, 1750.829878, 14137.31321, 1000]
    - [learner_rollouts, 1751.787488, 13976.43125, 1000]
    - [learner_rollouts, 1721.510678, 13882.67388, 1000]
    - [learner_rollouts, 1747.824738, 14017.65015, 1000]
    - [learner_rollouts, 1719.022819, 13768.66817, 1000]
    - [learner_rollouts, 1747.076106, 14237.28031, 1000]
    - [learner_rollouts, 1721.274524, 13818.92414, 1000]
    - [learner_rollouts, 1728.908329, 13893.21345, 1000]
    - [learner_rollouts, 1751.426565, 14182.25759, 1000]
    - [learner_rollouts, 1750.231199, 14151.56372, 1000]
    - [learner_rollouts, 1702.662038, 13321.48667, 1000]
    - [learner_rollouts, 1718.698451, 13970.54662, 1000]
    - [learner_rollouts, 1734.12898, 14069.16396, 1000]
    - [learner_rollouts, 1742.663819, 14113.27879, 1000]
    - [learner_rollouts, 1729.048634, 14017.08214, 1000]
    - [learner_rollouts, 1736.901734, 13964.8514, 1000]
    - [learner_rollouts, 1716.540346, 13874.70797, 1000]
    - [learner_rollouts, 1757.369487, 14537.66332, 1000]
    - [learner_rollouts, 1732.635278, 13867.31358, 1000]
    - [learner_rollouts, 1729.521176, 13862.92544, 1000]
    - [learner_rollouts, 1713.302196, 13596.44888, 1000]
    - [learner_rollouts, 1741.410633, 14048.491, 1000]
    - [learner_rollouts, 1724.705954, 13792.32691, 1000]
    - [learner_rollouts, 1727.06363, 13863.13918, 1000]
    - [learner_rollouts, 1741.397892, 13939.73816, 1000]
    - [learner_rollouts, 1744.568138, 14101.05384, 1000]
    - [learner_rollouts, 1726.907434, 13937.22461, 1000]
    - [learner_rollouts, 1713.554914, 13595.45754, 1000]
    - [learner_rollouts, 1747.752291, 14261.08525, 1000]
    - [learner_rollouts, 1738.171302, 14127.4018, 1000]
    - [learner_rollouts, 1724.792181, 14043.56911, 1000]
    - [learner_rollouts, 1760.834751, 14372.54207, 1000]
    - [learner_rollouts, 1753.14449, 14241.22832, 1000]
    - [learner_rollouts, 1714.742504, 13818.56142, 1000]
    - [learner_rollouts, 1734.510687, 14008.96976, 1000]
    - [learner_rollouts, 1748.752581, 14258.76386, 1000]
    - [learner_rollouts, 1725.897545, 13894.00389, 1000]
    - [learner_rollouts, 1712.360798, 13695.33619, 1000]
    - [learner_rollouts, 1713.609659, 13673.56127, 1000]
    - [learner_rollouts, 1713.962117, 13791.56324, 1000]
    - [learner_rollouts, 1729.163864, 13981.91687, 1000]
    - [learner_rollouts, 1713.836105, 13668.54529, 1000]
    - [learner_rollouts, 1765.245862, 14321.81333, 1000]
    - [learner_rollouts, 1737.782821, 13788.47478, 1000]
    - [learner_rollouts, 1694.700717, 13582.31982, 1000]
    - [learner_rollouts, 1728.232887, 13795.77736, 1000]
    - [learner_rollouts, 1774.601072, 14482.78879, 1000]
    - [learner_rollouts, 1777.552938, 14756.44447, 1000]
    - [learner_rollouts, 1742.839937, 14119.14166, 1000]
    - [learner_rollouts, 1715.481232, 13834.08862, 1000]
    - [learner_rollouts, 1735.941015, 14083.85925, 1000]
    - [learner_rollouts, 1731.198118, 13801.57802, 1000]
    - [learner_rollouts, 1714.965125, 13675.86777, 1000]
    - [learner_rollouts, 1716.10399, 13774.04419, 1000]
    - [learner_rollouts, 1707.358733, 13660.84646, 1000]
    - [learner_rollouts, 1746.585012, 14327.72248, 1000]
    - [learner_rollouts, 1723.893914, 13716.44305, 1000]
    - [learner_rollouts, 1692.962417, 13564.73748, 1000]
    - [learner_rollouts, 1746.059066, 14292.22033, 1000]
wasserstein:
  w1: 0.4209242262
  w2: 0.5548698655
  states_per_set: 1000
  expert_states_available: 49791
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 16.8994963

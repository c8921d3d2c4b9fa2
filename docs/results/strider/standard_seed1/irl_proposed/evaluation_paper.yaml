# treward evaluate --reward runs/strider_v2_seed1/reward.yaml --policy runs/strider_v2_seed1/policy.bin --bag strider/strider_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: strider
task_file: strider/v2/strider.yaml
ground_truth: true
reward_expression: 0.2279*back_hip + 0.06804*front_hip - 0.1482*rootz_vel - 7.56*back_hip*front_hip - 16.33*back_hip*rootz_vel - 11.22*front_hip*rootz_vel - 30.18*back_hip*front_hip*rootz_vel + 27.9*rootx_vel + 1.354*rooty_vel + 35.12*rootx_vel^2 - 57.22*rootx_vel*rooty_vel - 186.9*rootx_vel^2*rooty_vel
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
  policy_file: runs/strider_v2_seed1/policy.bin
  pooled:
    episodes: 5
    return_mean: 1793.034655
    return_std: 20.113108
    mean_x_velocity: 2.081743701
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 1793.034655
        return_std: 20.113108
        mean_x_velocity: 2.081743701
        mean_length: 1000
        returns: [1781.77821, 1805.667788, 1824.690586, 1786.231923, 1766.80477]
        x_velocities: [2.072360219, 2.093692298, 2.106623279, 2.079339985, 2.056702722]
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
return_ratio: 1.052969105
learned_return_gap: -1003.43016
correlation:
  pearson: 0.980699756
  pearson_without_learner: 0.9628143673
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    learner_rollouts: 100
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 1748.373544, 8659.261839, 1000]
    - [expert_policy_rollouts, 1717.554479, 8166.650247, 1000]
    - [expert_policy_rollouts, 1704.94076, 8053.208439, 1000]
    - [expert_policy_rollouts, 1735.454438, 8439.814526, 1000]
    - [expert_policy_rollouts, 1750.783734, 8442.008795, 1000]
    - [expert_policy_rollouts, 1731.66086, 8358.071334, 1000]
    - [expert_policy_rollouts, 1729.25603, 8370.627455, 1000]
    - [expert_policy_rollouts, 1709.273634, 8224.011385, 1000]
    - [expert_policy_rollouts, 1689.173742, 7992.292489, 1000]
    - [expert_policy_rollouts, 1708.992245, 7991.68623, 1000]
    - [expert_policy_rollouts, 1679.614131, 7629.45495, 1000]
    - [expert_policy_rollouts, 1673.393322, 7707.8676, 1000]
    - [expert_policy_rollouts, 1701.07224, 8021.358893, 1000]
    - [expert_policy_rollouts, 1716.702178, 8274.043843, 1000]
    - [expert_policy_rollouts, 1726.990293, 8373.017093, 1000]
    - [expert_policy_rollouts, 1715.711091, 8310.934987, 1000]
    - [expert_policy_rollouts, 1714.983994, 8191.978817, 1000]
    - [expert_policy_rollouts, 1745.890574, 8736.076931, 1000]
    - [expert_policy_rollouts, 1676.877516, 7777.976244, 1000]
    - [expert_policy_rollouts, 1718.804676, 8187.764449, 1000]
    - [expert_policy_rollouts, 1670.624439, 7773.459194, 1000]
    - [expert_policy_rollouts, 1709.730837, 8241.843717, 1000]
    - [expert_policy_rollouts, 1702.237778, 7995.431685, 1000]
    - [expert_policy_rollouts, 1717.408837, 8069.361698, 1000]
    - [expert_policy_rollouts, 1659.917564, 7449.791666, 1000]
    - [expert_policy_rollouts, 1709.303169, 8151.288071, 1000]
    - [expert_policy_rollouts, 1672.756854, 7621.176589, 1000]
    - [expert_policy_rollouts, 1676.81167, 7829.507296, 1000]
    - [expert_policy_rollouts, 1672.915638, 7645.48869, 1000]
    - [expert_policy_rollouts, 1707.6611, 8004.399187, 1000]
    - [expert_policy_rollouts, 1698.957821, 8039.630732, 1000]
    - [expert_policy_rollouts, 1676.687214, 7599.909569, 1000]
    - [expert_policy_rollouts, 1714.736724, 8018.069156, 1000]
    - [expert_policy_rollouts, 1696.311967, 7918.566288, 1000]
    - [expert_policy_rollouts, 1659.614094, 7469.294107, 1000]
    - [expert_policy_rollouts, 1715.704902, 8284.025317, 1000]
    - [expert_policy_rollouts, 1686.995505, 7769.277321, 1000]
    - [expert_policy_rollouts, 1663.886714, 7529.170895, 1000]
    - [expert_policy_rollouts, 1679.683968, 7850.544827, 1000]
    - [expert_policy_rollouts, 1717.919501, 8511.102993, 1000]
    - [expert_policy_rollouts, 1718.702054, 8227.894199, 1000]
    - [expert_policy_rollouts, 1659.308263, 7244.603497, 1000]
    - [expert_policy_rollouts, 1694.152922, 7949.206677, 1000]
    - [expert_policy_rollouts, 1665.169561, 7620.670682, 1000]
    - [expert_policy_rollouts, 1703.647973, 8018.254113, 1000]
    - [expert_policy_rollouts, 1721.406582, 8299.752964, 1000]
    - [expert_policy_rollouts, 1661.34696, 7495.885978, 1000]
    - [expert_policy_rollouts, 1693.665958, 7910.095905, 1000]
    - [expert_policy_rollouts, 1651.738967, 7316.860684, 1000]
    - [expert_policy_rollouts, 1751.276653, 8684.735062, 1000]
    - [learner_rollouts, 1792.762514, 9246.971831, 1000]
    - [learner_rollouts, 1819.593082, 9353.225852, 1000]
    - [learner_rollouts, 1808.713884, 9311.538717, 1000]
    - [learner_rollouts, 1806.14005, 9099.071293, 1000]
    - [learner_rollouts, 1771.898239, 8997.215924, 1000]
    - [learner_rollouts, 1813.027987, 9344.9011, 1000]
    - [learner_rollouts, 1813.83011, 9352.203153, 1000]
    - [learner_rollouts, 1823.757183, 9400.557652, 1000]
    - [learner_rollouts, 1801.349692, 9245.990148, 1000]
    - [learner_rollouts, 1776.456414, 8940.769511, 1000]
    - [learner_rollouts, 1805.038896, 9320.644229, 1000]
    - [learner_rollouts, 1802.185744, 9101.798004, 1000]
    - [learner_rollouts, 1777.875525, 8998.810681, 1000]
    - [learner_rollouts, 1783.305133, 9141.683198, 1000]
    - [learner_rollouts, 1822.556672, 9421.640273, 1000]
    - [learner_rollouts, 1793.503103, 9219.820068, 1000]
    - [learner_rollouts, 1805.179802, 9193.108795, 1000]
    - [learner_rollouts, 1823.701982, 9386.381978, 1000]
    - [learner_rollouts, 1785.379857, 9068.936143, 1000]
    - [learner_rollouts, 1829.779936, 9502.840437, 1000]
    - [learner_rollouts, 1787.594144, 9115.77796, 1000]
    - [learner_rollouts, 1795.66698, 8979.205679, 1000]
    - [learner_rollouts, 1803.349029, 9265.603739, 1000]
    - [learner_rollouts, 1772.282828, 8693.643376, 1000]
    - [learner_rollouts, 1785.376696, 8822.062079, 1000]
    - [learner_rollouts, 1780.359431, 8961.323406, 1000]
    - [learner_rollouts, 1786.503158, 9081.888681, 1000]
    - [learner_rollouts, 1784.841046, 9063.222701, 1000]
    - [learner_rollouts, 1791.833675, 9211.174786, 1000]
    - [learner_rollouts, 1784.348936, 9160.560747, 1000]
    - [learner_rollouts, 1782.632608, 8918.422686, 1000]
    - [learner_rollouts, 1761.416308, 8784.896879, 1000]
    - [learner_rollouts, 1807.711182, 9110.162683, 1000]
    - [learner_rollouts, 1756.210545, 8699.259411, 1000]
    - [learner_rollouts, 1825.33058, 9730.056099, 1000]
    - [learner_rollouts, 1783.475246, 9229.861062, 1000]
    - [learner_rollouts, 1841.659972, 9667.185883, 1000]
    - [learner_rollouts, 1795.113371, 8989.60004, 1000]
    - [learner_rollouts, 1761.698567, 8782.481838, 1000]
    - [learner_rollouts, 1786.606177, 8875.25393, 1000]
    - [learner_rollouts, 1804.027087, 9217.596584, 1000]
    - [learner_rollouts, 1821.416061, 9610.714158, 1000]
    - [learner_rollouts, 1844.983611, 9728.877301, 1000]
    - [learner_rollouts, 1778.1214, 8868.501473, 1000]
    - [learner_rollouts, 1782.185663, 8916.329345, 1000]
    - [learner_rollouts, 1784.328744, 9089.511606, 1000]
    - [learner_rollouts, 1782.037063, 9194.802896, 1000]
    - [learner_rollouts, 1810.189513, 9624.111215, 1000]
    - [learner_rollouts, 1799.312363, 9168.14825, 1000]
    - [learner_rollouts, 1760.098706, 8732.172943, 1000]
    - [learner_rollouts, 1785.745108, 8925.111264, 1000]
    - [learner_rollouts, 1803.745131, 9415.966532, 1000]
    - [learner_rollouts, 1779.635153, 9031.542038, 1000]
    - [learner_rollouts, 1816.863816, 9223.138152, 1000]
    - [learner_rollouts, 1795.564945, 9175.508183, 1000]
    - [learner_rollouts, 1793.272541, 9029.048027, 1000]
    - [learner_rollouts, 1789.602478, 9136.549722, 1000]
    - [learner_rollouts, 1786.829565, 8871.398316, 1000]
    - [learner_rollouts, 1848.715672, 9614.595648, 1000]
    - [learner_rollouts, 1789.299672, 9188.481517, 1000]
    - [learner_rollouts, 1797.717299, 9342.610711, 1000]
    - [learner_rollouts, 1790.879731, 9001.584193, 1000]
    - [learner_rollouts, 1777.417538, 9158.898382, 1000]
    - [learner_rollouts, 1792.238909, 9339.772982, 1000]
    - [learner_rollouts, 1791.990638, 8879.946285, 1000]
    - [learner_rollouts, 1786.891778, 9158.445272, 1000]
    - [learner_rollouts, 1765.294218, 8663.898747, 1000]
    - [learner_rollouts, 1800.662598, 9151.599258, 1000]
    - [learner_rollouts, 1832.293519, 9654.059433, 1000]
    - [learner_rollouts, 1826.663936, 9373.636084, 1000]
    - [learner_rollouts, 1788.221277, 9126.928005, 1000]
    - [learner_rollouts, 1775.244278, 8846.763089, 1000]
    - [learner_rollouts, 1808.725791, 9092.849325, 1000]
    - [learner_rollouts, 1803.670104, 9080.939124, 1000]
    - [learner_rollouts, 1808.925974, 9126.103932, 1000]
    - [learner_rollouts, 1784.257599, 8863.442653, 1000]
    - [learner_rollouts, 1766.47036, 8647.327925, 1000]
    - [learner_rollouts, 1805.343948, 9212.878738, 1000]
    - [learner_rollouts, 1792.649566, 9162.661432, 1000]
    - [learner_rollouts, 1794.149407, 9250.539108, 1000]
    - [learner_rollouts, 1794.471038, 9111.545683, 1000]
    - [learner_rollouts, 1788.704329, 8944.342589, 1000]
    - [learner_rollouts, 1785.910497, 8922.230035, 1000]
    - [learner_rollouts, 1793.008724, 9246.959545, 1000]
    - [learner_rollouts, 1793.965502, 9365.856169, 1000]
    - [learner_rollouts, 1819.790414, 9286.474367, 1000]
    - [learner_rollouts, 1811.050733, 9418.536775, 1000]
    - [learner_rollouts, 1786.183701, 9152.643051, 1000]
    - [learner_rollouts, 1791.983049, 8900.655439, 1000]
    - [learner_rollouts, 1807.317773, 9153.748308, 1000]
    - [learner_rollouts, 1846.334919, 9758.623228, 1000]
    - [learner_rollouts, 1797.071613, 9307.332194, 1000]
    - [learner_rollouts, 1839.976047, 9556.347425, 1000]
    - [learner_rollouts, 1803.008451, 9293.577623, 1000]
    - [learner_rollouts, 1821.690015, 9637.259463, 1000]
    - [learner_rollouts, 1793.654511, 9298.137237, 1000]
    - [learner_rollouts, 1824.055375, 9398.448162, 1000]
    - [learner_rollouts, 1829.05085, 9630.444059, 1000]
    - [learner_rollouts, 1813.593755, 9154.075763, 1000]
    - [learner_rollouts, 1789.582283, 8768.130492, 1000]
wasserstein:
  w1: 0.6189447592
  w2: 0.725313613
  states_per_set: 1000
  expert_states_available: 49791
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 6.971630421

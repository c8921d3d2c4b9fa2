# treward evaluate --reward runs/ant_airl_s0/discriminator.bin --policy runs/ant_airl_s0/policy.bin --bag ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
reward_expression: AIRL f(s, s') = g(s) + 0.99 h(s') - h(s), g and h MLPs 27-64-64-1, recovered reward g(s), 12034 parameters
reward_parameters: 12034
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
  policy_file: runs/ant_airl_s0/policy.bin
  pooled:
    episodes: 5
    return_mean: -1783.231666
    return_std: 81.83571865
    mean_x_velocity: 0.02451370474
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: -1783.231666
        return_std: 81.83571865
        mean_x_velocity: 0.02451370474
        mean_length: 1000
        returns: [-1647.888258, -1886.227883, -1804.318571, -1833.86909, -1743.854526]
        x_velocities: [0.009985387483, 0.03128477745, 0.04927098334, 0.03065439089, 0.001372984518]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/ant_expert.bin
  pooled:
    episodes: 5
    return_mean: 4362.108686
    return_std: 152.3521516
    mean_x_velocity: 4.484587773
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 4362.108686
        return_std: 152.3521516
        mean_x_velocity: 4.484587773
        mean_length: 1000
        returns: [4469.453649, 4083.194095, 4364.708893, 4367.670946, 4525.515848]
        x_velocities: [4.587168485, 4.203450928, 4.475345429, 4.496114976, 4.660859047]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 150
  return_mean: 4082.627527
  return_std: 942.6007656
expert_reference: expert_demos
expert_return: 4082.627527
return_ratio: -0.4367852942
correlation:
  pearson: 0.1154475141
  pearson_without_learner: 0.9428412179
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of the AIRL recovered reward g(s)
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 7943.233744, 1000]
    - [expert_policy_rollouts, 4069.085201, 7448.741897, 1000]
    - [expert_policy_rollouts, 4466.268593, 7909.14401, 1000]
    - [expert_policy_rollouts, 4616.9704, 8029.158592, 1000]
    - [expert_policy_rollouts, 4462.268195, 7902.832023, 1000]
    - [expert_policy_rollouts, 4257.440553, 7813.599892, 1000]
    - [expert_policy_rollouts, 4619.037987, 7878.200635, 1000]
    - [expert_policy_rollouts, 4612.49619, 7903.616107, 1000]
    - [expert_policy_rollouts, 4530.145487, 7735.981082, 1000]
    - [expert_policy_rollouts, 4289.379547, 7632.445991, 1000]
    - [expert_policy_rollouts, 4484.455314, 7894.486972, 1000]
    - [expert_policy_rollouts, 4718.360772, 7998.871752, 1000]
    - [expert_policy_rollouts, 1652.869029, -20558.03527, 1000]
    - [expert_policy_rollouts, 4364.07619, 8140.815946, 1000]
    - [expert_policy_rollouts, 4312.233515, 7750.499393, 1000]
    - [expert_policy_rollouts, 4344.440161, 7896.649628, 1000]
    - [expert_policy_rollouts, 4411.372583, 7994.945977, 1000]
    - [expert_policy_rollouts, 4643.455105, 7772.320851, 1000]
    - [expert_policy_rollouts, 4459.851667, 7773.14712, 1000]
    - [expert_policy_rollouts, 4601.949527, 7930.179806, 1000]
    - [expert_policy_rollouts, 4441.343103, 7914.691378, 1000]
    - [expert_policy_rollouts, 1277.101644, -26859.83848, 1000]
    - [expert_policy_rollouts, 4156.022265, 7650.743272, 1000]
    - [expert_policy_rollouts, 3389.34695, -11631.35477, 1000]
    - [expert_policy_rollouts, 4432.937146, 7933.649396, 1000]
    - [expert_policy_rollouts, 4652.391334, 7968.507339, 1000]
    - [expert_policy_rollouts, 1010.821529, 11917.18785, 1000]
    - [expert_policy_rollouts, 4433.250959, 8176.66959, 1000]
    - [expert_policy_rollouts, 4094.084297, 7395.509144, 1000]
    - [expert_policy_rollouts, 444.3483421, -41146.70349, 1000]
    - [expert_policy_rollouts, 4540.199873, 7969.42477, 1000]
    - [expert_policy_rollouts, 4416.78171, 7994.570609, 1000]
    - [expert_policy_rollouts, 4461.865316, 8020.438058, 1000]
    - [expert_policy_rollouts, 4540.590248, 7873.88353, 1000]
    - [expert_policy_rollouts, 4449.174856, 8060.693311, 1000]
    - [expert_policy_rollouts, 4448.870466, 7840.799921, 1000]
    - [expert_policy_rollouts, 4274.71491, 7894.033661, 1000]
    - [expert_policy_rollouts, 4430.16955, 7987.111332, 1000]
    - [expert_policy_rollouts, 4200.811188, 7788.869517, 1000]
    - [expert_policy_rollouts, 4451.323994, 7825.383953, 1000]
    - [expert_policy_rollouts, 4276.818287, 7842.460566, 1000]
    - [expert_policy_rollouts, 4401.359936, 8020.662312, 1000]
    - [expert_policy_rollouts, 4199.009764, 7910.275591, 1000]
    - [expert_policy_rollouts, 4623.23815, 7848.838324, 1000]
    - [expert_policy_rollouts, 4536.825867, 8054.732627, 1000]
    - [expert_policy_rollouts, 4462.352222, 7824.444203, 1000]
    - [expert_policy_rollouts, 4524.842645, 7821.116442, 1000]
    - [expert_policy_rollouts, 4264.799302, 7822.745042, 1000]
    - [expert_policy_rollouts, 2949.879662, -10124.95037, 1000]
    - [expert_policy_rollouts, 4414.216822, 7867.978439, 1000]
    - [non_expert_demos, 560.291428, -71669.90616, 1000]
    - [non_expert_demos, 851.0480317, -74637.25367, 1000]
    - [non_expert_demos, 295.8808268, -70411.83055, 1000]
    - [non_expert_demos, 841.5335258, -75018.89719, 1000]
    - [non_expert_demos, 851.8970256, -77367.28124, 1000]
    - [non_expert_demos, 852.7809493, -75346.03741, 1000]
    - [non_expert_demos, 451.744037, -70550.05085, 1000]
    - [non_expert_demos, 824.6002671, -76316.49458, 1000]
    - [non_expert_demos, 842.6573053, -74146.78715, 1000]
    - [non_expert_demos, 825.3701471, -78659.44501, 1000]
    - [non_expert_demos, 839.8825528, -78446.23858, 1000]
    - [non_expert_demos, 813.6113791, -78256.83766, 1000]
    - [non_expert_demos, 829.7060302, -78144.67108, 1000]
    - [non_expert_demos, 846.6551972, -75119.23849, 1000]
    - [non_expert_demos, 817.6618984, -75102.04638, 1000]
    - [non_expert_demos, 845.9031692, -77836.53025, 1000]
    - [non_expert_demos, 845.2692949, -75735.14306, 1000]
    - [non_expert_demos, 821.2874739, -72749.16717, 1000]
    - [non_expert_demos, 829.1927565, -77575.13321, 1000]
    - [non_expert_demos, 845.245289, -75439.70506, 1000]
    - [learner_rollouts, -1918.436995, 2170.088473, 1000]
    - [learner_rollouts, -1705.23006, -7307.012505, 1000]
    - [learner_rollouts, -1885.731676, 7514.363259, 1000]
    - [learner_rollouts, -1940.674191, -6783.667688, 1000]
    - [learner_rollouts, -1567.921681, -757.850385, 1000]
    - [learner_rollouts, -1574.57722, -110.8693298, 1000]
    - [learner_rollouts, -1822.208871, -2507.567532, 1000]
    - [learner_rollouts, -1945.185764, 2834.3466, 1000]
    - [learner_rollouts, -1800.752592, -9981.275795, 1000]
    - [learner_rollouts, -1944.101109, 5892.381866, 1000]
    - [learner_rollouts, -1844.632044, -177.5957715, 1000]
    - [learner_rollouts, -1751.690127, 6851.040259, 1000]
    - [learner_rollouts, -1869.81398, 1249.450676, 1000]
    - [learner_rollouts, -1868.08796, -3170.514164, 1000]
    - [learner_rollouts, -1299.98992, -2920.313418, 1000]
    - [learner_rollouts, -1905.853644, -4461.472998, 1000]
    - [learner_rollouts, -1952.592386, -6290.183103, 1000]
    - [learner_rollouts, -1469.056621, -2892.042768, 1000]
    - [learner_rollouts, -1532.014208, -5521.215658, 1000]
    - [learner_rollouts, -1373.973136, -6785.184906, 1000]
    - [learner_rollouts, -1592.705827, -745.4934093, 1000]
    - [learner_rollouts, -1634.706504, 6352.226236, 1000]
    - [learner_rollouts, -1553.465165, -1647.238431, 1000]
    - [learner_rollouts, -1613.20972, -267.588691, 1000]
    - [learner_rollouts, -1799.99319, 5298.051833, 1000]
    - [learner_rollouts, -1934.070493, -9836.876844, 1000]
    - [learner_rollouts, -1697.543553, -8952.241982, 1000]
    - [learner_rollouts, -1545.124608, -5309.036062, 1000]
    - [learner_rollouts, -1767.770682, 3257.012594, 1000]
    - [learner_rollouts, -1484.956011, -1881.986336, 1000]
    - [learner_rollouts, -1601.386753, -3955.482401, 1000]
    - [learner_rollouts, -1956.166506, -11528.56159, 1000]
    - [learner_rollouts, -1931.353644, 2883.246443, 1000]
    - [learner_rollouts, -1865.871836, -1402.264096, 1000]
    - [learner_rollouts, -1695.131436, -3614.357239, 1000]
    - [learner_rollouts, -1732.292315, 2493.014893, 1000]
    - [learner_rollouts, -1828.407275, 3603.08568, 1000]
    - [learner_rollouts, -1814.068754, -13005.12994, 1000]
    - [learner_rollouts, -1672.438084, 6753.713647, 1000]
    - [learner_rollouts, -1547.653025, 328.7045589, 1000]
    - [learner_rollouts, -1566.279972, -6370.39131, 1000]
    - [learner_rollouts, -1498.998421, -4445.987297, 1000]
    - [learner_rollouts, -1808.627657, -4465.991824, 1000]
    - [learner_rollouts, -1910.469538, -7870.186776, 1000]
    - [learner_rollouts, -1777.184814, -14173.41247, 1000]
    - [learner_rollouts, -1775.860945, 7030.747172, 1000]
    - [learner_rollouts, -1876.934466, 4092.056015, 1000]
    - [learner_rollouts, -1888.251474, 979.8879775, 1000]
    - [learner_rollouts, -1909.901843, -9179.750424, 1000]
    - [learner_rollouts, -1861.630555, 2055.349991, 1000]
    - [learner_rollouts, -1673.821857, -307.4276895, 1000]
    - [learner_rollouts, -1892.895777, 7121.702588, 1000]
    - [learner_rollouts, -1785.712133, -7154.931592, 1000]
    - [learner_rollouts, -1802.708635, -7370.051602, 1000]
    - [learner_rollouts, -1879.820802, 8622.503779, 1000]
    - [learner_rollouts, -1682.051558, 6620.970729, 1000]
    - [learner_rollouts, -1794.309233, -5589.404502, 1000]
    - [learner_rollouts, -1696.978615, -1897.543218, 1000]
    - [learner_rollouts, -1888.930834, -8074.589102, 1000]
    - [learner_rollouts, -1925.983963, -7766.414891, 1000]
    - [learner_rollouts, -1921.839393, -7491.673777, 1000]
    - [learner_rollouts, -1921.334192, 7589.013366, 1000]
    - [learner_rollouts, -1422.146915, -4319.587045, 1000]
    - [learner_rollouts, -1964.796228, -11109.02788, 1000]
    - [learner_rollouts, -1838.795871, -8391.635706, 1000]
    - [learner_rollouts, -1617.275384, -6706.009225, 1000]
    - [learner_rollouts, -1894.756728, -1253.481484, 1000]
    - [learner_rollouts, -1797.600685, -8436.651628, 1000]
    - [learner_rollouts, -1707.286453, -855.2161412, 1000]
    - [learner_rollouts, -1781.225033, 959.8283581, 1000]
    - [learner_rollouts, -1821.42505, 827.2562005, 1000]
    - [learner_rollouts, -1635.029702, -563.814661, 1000]
    - [learner_rollouts, -1594.216037, -1129.981943, 1000]
    - [learner_rollouts, -1539.178972, -203.5467719, 1000]
    - [learner_rollouts, -1485.386444, -895.2829042, 1000]
    - [learner_rollouts, -1863.075068, -1101.080592, 1000]
    - [learner_rollouts, -1561.477098, -4807.314153, 1000]
    - [learner_rollouts, -1875.902102, 7563.128489, 1000]
    - [learner_rollouts, -1743.636927, -1702.57884, 1000]
    - [learner_rollouts, -1797.338741, -7270.134375, 1000]
wasserstein:
  w1: 17.05576377
  w2: 17.14907357
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: states divided by the expert's per-dimension std (the discriminator's standardisation)
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 32.68560876

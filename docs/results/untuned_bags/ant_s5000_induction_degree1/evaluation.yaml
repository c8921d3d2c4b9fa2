# treward evaluate --reward runs/ant_s5000_L1/reward.yaml --policy runs/ant_s5000_L1/policy.bin --bag bags/ant_s5000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: 48.58*torso_qw - 3.961*ankle_3_vel + 0.3897*ankle_4_vel - 7.467*torso_qw*ankle_3_vel + 0.6713*torso_qw*ankle_4_vel + 47.69*ankle_3_vel*ankle_4_vel + 85.49*torso_qw*ankle_3_vel*ankle_4_vel + 78.69*torso_z + 6.136*hip_1 + 0.09054*torso_vz + 40.66*torso_z*hip_1 + 0.141*torso_z*torso_vz - 7.91*hip_1*torso_vz - 24.22*torso_z*hip_1*torso_vz - 21.55*ankle_4 - 0.8825*hip_1_vel - 4.201*torso_qw*ankle_4 - 1.75*torso_qw*hip_1_vel - 31.32*ankle_4*hip_1_vel - 56.26*torso_qw*ankle_4*hip_1_vel + 185.2*torso_vx + 0.5547*hip_2 + 6.284*ankle_3 + 2.534*hip_4 + 8.852*ankle_2 - 15.4*torso_qx - 28.87*ankle_1 - 17.15*torso_qz
reward_parameters: 28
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
  policy_file: runs/ant_s5000_L1/policy.bin
  pooled:
    episodes: 30
    return_mean: 1719.988294
    return_std: 519.937657
    mean_x_velocity: 1.501546641
    mean_length: 937.0333333
  std_of_seed_means: 204.9764751
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1921.44922
        return_std: 295.5188576
        mean_x_velocity: 1.645272955
        mean_length: 955.4
        returns: [1929.937363, 2128.282058, 1061.155861, 1999.524296, 2028.083889, 2023.640603, 1983.906849, 1899.377284, 2141.92594, 2018.658053]
        x_velocities: [1.548548874, 1.764138591, 1.537817868, 1.673880344, 1.675761228, 1.650380913, 1.604443912, 1.547507928, 1.797043119, 1.653206778]
        lengths: [1000, 1000, 554, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1799.765877
        return_std: 459.386235
        mean_x_velocity: 1.542930603
        mean_length: 963.1
        returns: [2020.672025, 2017.757205, 1947.97293, 2024.760597, 2059.087622, 1959.488542, 623.5671048, 1228.156058, 2108.286343, 2007.910339]
        x_velocities: [1.673822721, 1.661631464, 1.57346099, 1.673158782, 1.70108871, 1.593147975, 0.5912346873, 1.583615959, 1.741402786, 1.636741952]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 631, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1438.749785
        return_std: 621.7654923
        mean_x_velocity: 1.316436366
        mean_length: 892.6
        returns: [686.8584337, 1959.284161, 424.787214, 478.0004768, 1889.297679, 1950.650797, 1743.238206, 1368.614069, 2000.343259, 1886.423557]
        x_velocities: [0.2163790416, 1.606047829, 0.4741016664, 1.568171549, 1.523647208, 1.592972599, 1.360409569, 1.66547046, 1.629023293, 1.528140442]
        lengths: [1000, 1000, 1000, 249, 1000, 1000, 1000, 677, 1000, 1000]
expert_policy:
  policy_file: data/policies/ant_expert.bin
  pooled:
    episodes: 30
    return_mean: 3971.786667
    return_std: 1260.802853
    mean_x_velocity: 4.44235724
    mean_length: 893.8333333
  std_of_seed_means: 177.3782882
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 4123.129095
        return_std: 1295.192082
        mean_x_velocity: 4.542206494
        mean_length: 907.4
        returns: [4673.239951, 4418.721293, 4502.436824, 4494.263598, 4424.756253, 4491.066021, 4686.64126, 251.8876908, 4521.057298, 4767.220759]
        x_velocities: [4.766360795, 4.505217154, 4.59977049, 4.591398772, 4.526891506, 4.609735861, 4.786866448, 3.516068366, 4.633664397, 4.886091151]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 74, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 4069.367258
        return_std: 1326.044512
        mean_x_velocity: 4.408859417
        mean_length: 904.6
        returns: [4627.932662, 4294.048028, 4675.897827, 4554.978623, 4246.858779, 4607.629445, 4489.296593, 4525.95675, 110.7462966, 4560.32758]
        x_velocities: [4.755110561, 4.432256646, 4.787821658, 4.659059517, 4.36442976, 4.717197077, 4.580733726, 4.659234692, 2.470566588, 4.662183942]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 46, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3722.863648
        return_std: 1112.908692
        mean_x_velocity: 4.376005811
        mean_length: 869.5
        returns: [4353.910998, 2232.39073, 1672.717601, 4604.761616, 4699.860615, 4577.386687, 2943.9527, 2877.836417, 4881.114456, 4384.704665]
        x_velocities: [4.468562544, 1.948925682, 4.604459881, 4.697922397, 4.786643065, 4.699393628, 4.557434541, 4.51137744, 4.992246964, 4.493091964]
        lengths: [1000, 1000, 374, 1000, 1000, 1000, 665, 656, 1000, 1000]
expert_demos:
  episodes: 150
  return_mean: 4024.780958
  return_std: 938.4406496
expert_reference: expert_demos
expert_return: 4024.780958
return_ratio: 0.4273495408
learned_return_gap: 44619.04049
correlation:
  pearson: 0.9622364574
  pearson_without_learner: 0.983544025
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 125646.8217, 1000]
    - [expert_policy_rollouts, 4618.571769, 127151.8984, 1000]
    - [expert_policy_rollouts, 4713.150117, 127991.9604, 1000]
    - [expert_policy_rollouts, 4584.819919, 125040.4095, 1000]
    - [expert_policy_rollouts, 3115.990905, 84770.27409, 1000]
    - [expert_policy_rollouts, 4323.493769, 122447.2662, 1000]
    - [expert_policy_rollouts, 1426.172141, 41098.10764, 344]
    - [expert_policy_rollouts, 4687.118011, 127000.5173, 1000]
    - [expert_policy_rollouts, 4526.001707, 125310.442, 1000]
    - [expert_policy_rollouts, 4421.071121, 124374.8588, 1000]
    - [expert_policy_rollouts, 4721.75916, 127730.4158, 1000]
    - [expert_policy_rollouts, 4462.975749, 124371.1966, 1000]
    - [expert_policy_rollouts, 4487.33758, 123487.689, 1000]
    - [expert_policy_rollouts, 4743.405292, 127781.4017, 1000]
    - [expert_policy_rollouts, 1663.398642, 49048.40618, 415]
    - [expert_policy_rollouts, 4503.060514, 124749.3609, 1000]
    - [expert_policy_rollouts, 4874.589955, 130803.2491, 1000]
    - [expert_policy_rollouts, 4596.771937, 126643.1674, 1000]
    - [expert_policy_rollouts, 4438.499485, 124724.3336, 1000]
    - [expert_policy_rollouts, 4386.935092, 122585.4996, 1000]
    - [expert_policy_rollouts, 4715.277705, 128148.1784, 1000]
    - [expert_policy_rollouts, 4710.338422, 128280.3292, 1000]
    - [expert_policy_rollouts, 4475.328624, 123825.564, 1000]
    - [expert_policy_rollouts, 4564.392425, 125669.9555, 1000]
    - [expert_policy_rollouts, 4239.173107, 119843.0828, 1000]
    - [expert_policy_rollouts, 4559.725431, 125798.8251, 1000]
    - [expert_policy_rollouts, 4430.643557, 123960.7425, 1000]
    - [expert_policy_rollouts, 4546.42194, 125186.1153, 1000]
    - [expert_policy_rollouts, 4338.351627, 122405.302, 1000]
    - [expert_policy_rollouts, 4547.180916, 125734.4727, 1000]
    - [expert_policy_rollouts, 4686.01603, 127612.8818, 1000]
    - [expert_policy_rollouts, 4269.014017, 121302.9185, 1000]
    - [expert_policy_rollouts, 4401.10552, 123500.6569, 1000]
    - [expert_policy_rollouts, 4451.760018, 123687.5702, 1000]
    - [expert_policy_rollouts, 4457.259455, 123668.2993, 1000]
    - [expert_policy_rollouts, 4158.123039, 119516.6462, 1000]
    - [expert_policy_rollouts, 4537.628368, 124789.5197, 1000]
    - [expert_policy_rollouts, 4385.821469, 123007.776, 1000]
    - [expert_policy_rollouts, 4428.636578, 123665.0642, 1000]
    - [expert_policy_rollouts, 4426.368508, 124280.1272, 1000]
    - [expert_policy_rollouts, 4567.278251, 126033.6614, 1000]
    - [expert_policy_rollouts, 4564.998239, 125220.6547, 1000]
    - [expert_policy_rollouts, 4654.572562, 127221.4367, 1000]
    - [expert_policy_rollouts, 1063.799356, 30553.87033, 252]
    - [expert_policy_rollouts, 2925.405078, 73163.98868, 1000]
    - [expert_policy_rollouts, 4642.035398, 125998.4057, 1000]
    - [expert_policy_rollouts, 4451.679536, 123591.3686, 1000]
    - [expert_policy_rollouts, 4328.118637, 121948.071, 1000]
    - [expert_policy_rollouts, 4492.387946, 124256.8558, 1000]
    - [expert_policy_rollouts, 4689.797765, 127528.537, 1000]
    - [non_expert_demos, 718.6492451, 14160.30809, 1000]
    - [non_expert_demos, 800.6878742, 36957.76337, 1000]
    - [non_expert_demos, 834.2542059, 37445.10844, 1000]
    - [non_expert_demos, 274.3523682, -21601.64411, 1000]
    - [non_expert_demos, 789.13196, 38867.01924, 1000]
    - [non_expert_demos, 776.0291756, 36996.50654, 1000]
    - [non_expert_demos, 775.7489393, 39295.86916, 1000]
    - [non_expert_demos, 851.5053553, 40292.341, 1000]
    - [non_expert_demos, 850.4903572, 38650.17069, 1000]
    - [non_expert_demos, 852.714052, 38905.34342, 1000]
    - [non_expert_demos, 338.3787263, 41847.67477, 1000]
    - [non_expert_demos, 855.995901, 40006.63421, 1000]
    - [non_expert_demos, 800.8109008, 39804.6314, 1000]
    - [non_expert_demos, 756.5805434, 34387.24443, 1000]
    - [non_expert_demos, 835.2959322, 39232.28938, 1000]
    - [non_expert_demos, 841.4853354, 39635.92358, 1000]
    - [non_expert_demos, 843.0533895, 38221.52671, 1000]
    - [non_expert_demos, 408.6137453, 46286.90068, 1000]
    - [non_expert_demos, 460.45838, 46075.13965, 1000]
    - [non_expert_demos, 841.4471769, 39757.82113, 1000]
    - [learner_rollouts, 990.5695376, 39060.3385, 493]
    - [learner_rollouts, -17.48809605, -15433.8841, 1000]
    - [learner_rollouts, 25.68981136, 1587.77672, 23]
    - [learner_rollouts, 1950.073488, 77163.80815, 1000]
    - [learner_rollouts, 2121.452428, 80357.98799, 1000]
    - [learner_rollouts, 2195.408129, 81940.35638, 1000]
    - [learner_rollouts, 2147.679944, 81051.60622, 1000]
    - [learner_rollouts, 1109.199283, 44064.2854, 563]
    - [learner_rollouts, 1990.813956, 77915.30337, 1000]
    - [learner_rollouts, 1946.635151, 77425.06224, 1000]
    - [learner_rollouts, 1988.749105, 78333.36361, 1000]
    - [learner_rollouts, 411.7777058, 11321.61983, 1000]
    - [learner_rollouts, 375.9222889, 15275.51029, 1000]
    - [learner_rollouts, 1916.548558, 77606.33351, 1000]
    - [learner_rollouts, 2011.197501, 79123.95228, 1000]
    - [learner_rollouts, 1157.768052, 41241.49736, 1000]
    - [learner_rollouts, 1916.651459, 77199.43197, 1000]
    - [learner_rollouts, 1991.66807, 78494.76945, 1000]
    - [learner_rollouts, 2142.653752, 80713.07616, 1000]
    - [learner_rollouts, 1978.542098, 77604.16256, 1000]
    - [learner_rollouts, 1425.96463, 49259.88031, 1000]
    - [learner_rollouts, 1865.974313, 74045.98631, 1000]
    - [learner_rollouts, 2021.350209, 79384.54856, 1000]
    - [learner_rollouts, 2043.533558, 79117.61338, 1000]
    - [learner_rollouts, 1741.024401, 67076.12064, 846]
    - [learner_rollouts, 2032.090106, 78911.80284, 1000]
    - [learner_rollouts, 1926.894183, 77737.97254, 1000]
    - [learner_rollouts, 1951.882565, 77533.34305, 1000]
    - [learner_rollouts, 2103.45163, 80569.39065, 1000]
    - [learner_rollouts, 1933.702009, 77939.05739, 1000]
    - [learner_rollouts, 59.07748259, 92.35484063, 1000]
    - [learner_rollouts, 1901.847748, 76723.97009, 1000]
    - [learner_rollouts, 1906.979568, 76613.56339, 1000]
    - [learner_rollouts, 2146.689534, 81363.2327, 1000]
    - [learner_rollouts, 2126.229117, 81017.44451, 1000]
    - [learner_rollouts, 1981.442288, 78475.5672, 1000]
    - [learner_rollouts, 1882.312046, 75788.31632, 981]
    - [learner_rollouts, 1719.496214, 67680.09593, 852]
    - [learner_rollouts, 125.3330401, 4585.410621, 55]
    - [learner_rollouts, 2160.919319, 80656.91904, 1000]
    - [learner_rollouts, 2083.002989, 79939.17827, 1000]
    - [learner_rollouts, 1949.170347, 77844.0179, 1000]
    - [learner_rollouts, 1881.622096, 76260.07898, 1000]
    - [learner_rollouts, 2132.996635, 80138.44949, 1000]
    - [learner_rollouts, 2069.165641, 79473.51726, 991]
    - [learner_rollouts, 1357.53418, 50606.72089, 616]
    - [learner_rollouts, 304.8201304, 10716.85658, 120]
    - [learner_rollouts, 1881.784209, 76620.0251, 1000]
    - [learner_rollouts, 1203.61761, 38340.41367, 1000]
    - [learner_rollouts, 2030.279057, 78498.84981, 1000]
    - [learner_rollouts, 1959.929164, 77916.0581, 1000]
    - [learner_rollouts, 1750.058847, 74942.58386, 1000]
    - [learner_rollouts, 2169.149354, 81598.93892, 1000]
    - [learner_rollouts, 2040.161831, 78492.68716, 1000]
    - [learner_rollouts, 1934.267266, 77360.33703, 1000]
    - [learner_rollouts, 1862.888347, 66884.29834, 1000]
    - [learner_rollouts, 2017.940151, 77973.61187, 1000]
    - [learner_rollouts, 2056.266704, 80260.12331, 1000]
    - [learner_rollouts, 2240.188034, 82653.84445, 1000]
    - [learner_rollouts, 2127.773938, 79928.42206, 1000]
    - [learner_rollouts, 2200.350441, 81615.99759, 1000]
    - [learner_rollouts, 2163.170848, 80857.43863, 1000]
    - [learner_rollouts, 1654.044005, 66215.30835, 846]
    - [learner_rollouts, 2206.767583, 82710.83702, 1000]
    - [learner_rollouts, 2018.184266, 78640.4729, 1000]
    - [learner_rollouts, 1248.108996, 50672.36584, 645]
    - [learner_rollouts, 1713.092821, 64981.84784, 1000]
    - [learner_rollouts, 264.4275029, 13767.76502, 1000]
    - [learner_rollouts, 1971.661311, 78745.43988, 1000]
    - [learner_rollouts, 2090.244669, 79862.86766, 1000]
    - [learner_rollouts, 2092.0051, 79522.51932, 1000]
    - [learner_rollouts, 2109.248852, 80500.85294, 1000]
    - [learner_rollouts, 2117.523933, 79444.46977, 1000]
    - [learner_rollouts, 2263.470781, 83027.99929, 1000]
    - [learner_rollouts, 350.3774303, 16568.35316, 221]
    - [learner_rollouts, 2108.43483, 80783.42113, 1000]
    - [learner_rollouts, 1258.735384, 45082.32467, 1000]
    - [learner_rollouts, 2099.958246, 80530.97938, 1000]
    - [learner_rollouts, 1928.087877, 76968.67295, 1000]
    - [learner_rollouts, 1982.818604, 78525.56341, 1000]
wasserstein:
  w1: 0.827211475
  w2: 0.8674004721
  states_per_set: 1000
  expert_states_available: 141809
  learner_states_available: 28111
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.34 x the demos' distance per episode (torso_vx+torso_vy 1.50, the demos' 4.36), below 0.80; largest gap torso_vx 2.09 spreads, beyond 2.00: it moves otherwise than the demos; next ankle_2_vel 0.90, ankle_1 0.83; demos against demos 0.25"
  largest_gap: 2.086687453
  largest_gap_state: torso_vx
  mean_gap: 0.4008480552
  demos_against_demos_gap: 0.2502816266
  gap_limit: 2
  episode_length: 937.0333333
  demo_episode_length: 945.3933333
  length_ratio: 0.9911571198
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: torso_vx+torso_vy
  demo_speed: 4.364851796
  speed: 1.497935698
  progress_ratio: 0.3401466308
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [torso_vx, 2.086687453, 1.498369755, 4.361261825, 1.371979338]
    - [ankle_2_vel, 0.8971220161, -0.02242118569, -0.01961181389, 0.5228525854]
    - [ankle_1, 0.8252901666, 0.7312593486, 0.591682138, 0.1735786946]
    - [ankle_1_vel, 0.580706386, 0.01639600502, 0.0393410722, 2.359641435]
    - [torso_qz, 0.5088854446, -0.3451494689, -0.3232801768, 0.1177105791]
    - [hip_3, 0.4953249866, 0.2081867425, 0.3412804181, 0.2803640517]
    - [torso_wz, 0.40112736, -0.009429662935, -0.02727260001, 0.9339403828]
    - [hip_1_vel, 0.3982891754, 0.003278392326, -0.004588067, 1.448174716]
    - [ankle_2, 0.3749022312, -0.5833054549, -0.5436556633, 0.1165197722]
    - [hip_1, 0.3692142855, 0.514048059, 0.4832453033, 0.09528108061]
    - [torso_qw, 0.353419089, 0.8389268822, 0.9009639679, 0.1791953431]
    - [hip_3_vel, 0.3485438954, -0.01333062866, -0.004364371586, 2.685813019]
    - [torso_qx, 0.3172473405, 0.01734978368, -0.01194339343, 0.1311486915]
    - [hip_4_vel, 0.3035318195, -0.006998492098, 0.04450282067, 5.805764689]
    - [torso_vz, 0.2738138129, 0.0001908138452, -6.671019255e-05, 1.07726699]
    - [ankle_4, 0.2709057094, 0.6424694766, 0.6029432449, 0.1459700233]
    - [ankle_3_vel, 0.2535359612, -0.02204858435, -0.02092848612, 0.5999278266]
    - [ankle_3, 0.2385498948, -0.5763411869, -0.5477775004, 0.120744481]
    - [torso_qy, 0.2285665227, -0.03706234087, -0.02459899492, 0.1408522985]
    - [torso_vy, 0.2261700733, 0.01968728683, 0.1769929321, 0.8661827611]
    - [torso_wy, 0.1783927485, -0.02166830183, -0.01119434483, 1.268328066]
    - [hip_2_vel, 0.1694398515, 0.001890208377, 0.0210652699, 5.918889482]
    - [torso_wx, 0.1567176976, 0.005855993954, 0.007392855199, 1.150471362]
    - [ankle_4_vel, 0.1486965132, 0.0268889325, 0.02707798033, 2.658547183]
    - [hip_4, 0.1468658183, 0.1434812707, 0.08488149263, 0.4258034302]
    - [torso_z, 0.1458257264, 0.5602295778, 0.5624777662, 0.1162872199]
    - [hip_2, 0.1251255103, -0.1039699553, -0.05397460884, 0.4399711946]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.00 x the demos' distance per episode (torso_vx+torso_vy 0.01, the demos' 4.36), below 0.80; largest gap ankle_3 5.37 spreads, beyond 2.00: it moves otherwise than the demos; next ankle_1 3.43, ankle_4 3.42; demos against demos 0.25"
  largest_gap: 5.365778949
  largest_gap_state: ankle_3
  mean_gap: 1.130485871
  demos_against_demos_gap: 0.2502816266
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 945.3933333
  length_ratio: 1.057760791
  min_length_ratio: 0.8
  episodes: 20
  base_travels: true
  travel_state: torso_vx+torso_vy
  demo_speed: 4.364851796
  speed: 0.01302064235
  progress_ratio: 0.003155370581
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [ankle_3, 5.365778949, -1.195587437, -0.5477775004, 0.120744481]
    - [ankle_1, 3.431827808, 1.186456258, 0.591682138, 0.1735786946]
    - [ankle_4, 3.421919575, 1.102419898, 0.6029432449, 0.1459700233]
    - [torso_vx, 3.169522319, 0.01275324681, 4.361261825, 1.371979338]
    - [torso_qz, 2.01867564, -0.1979066177, -0.3232801768, 0.1177105791]
    - [hip_2, 1.242480398, 0.4832412815, -0.05397460884, 0.4399711946]
    - [hip_4, 1.032861625, -0.3437095216, 0.08488149263, 0.4258034302]
    - [hip_1, 0.8482044945, 0.4172910898, 0.4832453033, 0.09528108061]
    - [torso_vz, 0.8007138905, -0.00369705631, -6.671019255e-05, 1.07726699]
    - [torso_qx, 0.7958138051, -0.02817617334, -0.01194339343, 0.1311486915]
    - [torso_vy, 0.7641114536, 0.006852961283, 0.1769929321, 0.8661827611]
    - [hip_4_vel, 0.7070625687, -0.004611613343, 0.04450282067, 5.805764689]
    - [torso_z, 0.6992365421, 0.5889701677, 0.5624777662, 0.1162872199]
    - [hip_2_vel, 0.6969510098, 0.01105577448, 0.0210652699, 5.918889482]
    - [torso_wx, 0.6605909407, -0.002178228151, 0.007392855199, 1.150471362]
    - [torso_wy, 0.6489504179, 9.155201885e-05, -0.01119434483, 1.268328066]
    - [torso_wz, 0.6362221386, -0.007887357525, -0.02727260001, 0.9339403828]
    - [hip_3_vel, 0.5289804779, 0.009965037311, -0.004364371586, 2.685813019]
    - [ankle_4_vel, 0.5113470497, 0.01319146905, 0.02707798033, 2.658547183]
    - [torso_qy, 0.4821414267, -0.09054004577, -0.02459899492, 0.1408522985]
    - [hip_3, 0.4487445654, 0.4617586348, 0.3412804181, 0.2803640517]
    - [torso_qw, 0.4201363824, 0.8648419642, 0.9009639679, 0.1791953431]
    - [hip_1_vel, 0.360703736, 0.008863703241, -0.004588067, 1.448174716]
    - [ankle_1_vel, 0.3554073319, 0.02051683866, 0.0393410722, 2.359641435]
    - [ankle_3_vel, 0.1797069854, -0.01792298418, -0.02092848612, 0.5999278266]
    - [ankle_2, 0.1494549305, -0.5608989802, -0.5436556633, 0.1165197722]
    - [ankle_2_vel, 0.145572062, -0.005353115463, -0.01961181389, 0.5228525854]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
expert_policy_verdict:
  verdict: does
  summary: does what the demos do (its base covers 0.98 x the demos' distance per episode (torso_vx+torso_vy 4.54, the demos' 4.36); episodes 894 steps, the demos' 945; largest gap torso_vx 0.13 spreads)
  largest_gap: 0.130700836
  largest_gap_state: torso_vx
  mean_gap: 0.04069225126
  demos_against_demos_gap: 0.2502816266
  gap_limit: 2
  episode_length: 893.8333333
  demo_episode_length: 945.3933333
  length_ratio: 0.9454618536
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: torso_vx+torso_vy
  demo_speed: 4.364851796
  speed: 4.544348304
  progress_ratio: 0.9843422346
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [torso_vx, 0.130700836, 4.540547307, 4.361261825, 1.371979338]
    - [torso_qy, 0.1109162164, -0.03939029582, -0.02459899492, 0.1408522985]
    - [ankle_2_vel, 0.08879760595, -0.01499764309, -0.01961181389, 0.5228525854]
    - [ankle_3_vel, 0.08672895089, -0.01716557418, -0.02092848612, 0.5999278266]
    - [hip_3, 0.08042108028, 0.3637034562, 0.3412804181, 0.2803640517]
    - [ankle_3, 0.06749341581, -0.5399974948, -0.5477775004, 0.120744481]
    - [torso_qz, 0.05418685776, -0.3292982868, -0.3232801768, 0.1177105791]
    - [torso_qx, 0.05355010142, -0.01255824621, -0.01194339343, 0.1311486915]
    - [torso_qw, 0.05277438123, 0.9099063255, 0.9009639679, 0.1791953431]
    - [ankle_2, 0.05129961839, -0.5380754275, -0.5436556633, 0.1165197722]
    - [ankle_1, 0.03871104915, 0.5977625611, 0.591682138, 0.1735786946]
    - [hip_3_vel, 0.03413908102, -0.004467640091, -0.004364371586, 2.685813019]
    - [ankle_4, 0.03136589298, 0.5983851017, 0.6029432449, 0.1459700233]
    - [torso_z, 0.02903665315, 0.5650574722, 0.5624777662, 0.1162872199]
    - [torso_wz, 0.02730678842, -0.031111109, -0.02727260001, 0.9339403828]
    - [ankle_1_vel, 0.02603340566, 0.03756843349, 0.0393410722, 2.359641435]
    - [torso_vy, 0.01884173246, 0.1858335253, 0.1769929321, 0.8661827611]
    - [hip_1_vel, 0.01819279206, -0.003751954042, -0.004588067, 1.448174716]
    - [hip_4_vel, 0.01493549963, 0.05318104809, 0.04450282067, 5.805764689]
    - [hip_1, 0.01485975782, 0.4844841531, 0.4832453033, 0.09528108061]
    - [torso_wx, 0.01391517679, 0.005189973966, 0.007392855199, 1.150471362]
    - [torso_vz, 0.01187040043, -0.0002253703084, -6.671019255e-05, 1.07726699]
    - [hip_2_vel, 0.01081663693, 0.02177415349, 0.0210652699, 5.918889482]
    - [torso_wy, 0.0102285665, -0.01719138125, -0.01119434483, 1.268328066]
    - [hip_2, 0.009695310916, -0.05751637875, -0.05397460884, 0.4399711946]
    - [ankle_4_vel, 0.007139199809, 0.02866698424, 0.02707798033, 2.658547183]
    - [hip_4, 0.00473377635, 0.08353418397, 0.08488149263, 0.4258034302]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
wall_s: 44.72994096
evaluated_run:
  directory: runs/ant_s5000_L1
  state: done
  completed_iterations: 75

# treward evaluate --reward runs/ant_s6000/reward.yaml --policy runs/ant_s6000/policy.bin --bag bags/ant_s6000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: 4.986*hip_3 + 0.15*hip_2_vel - 0.4138*hip_3_vel - 12.94*hip_3*hip_2_vel - 0.3942*hip_3*hip_3_vel + 111.8*hip_2_vel*hip_3_vel + 217*hip_3*hip_2_vel*hip_3_vel - 3.717*torso_qx - 16.85*torso_qz - 6.661*torso_qx*torso_qz - 198.6*torso_qx*hip_2_vel + 0.5622*torso_qz*hip_2_vel + 1103*torso_qx*torso_qz*hip_2_vel + 1.812*hip_2 - 1.876*hip_4 + 160.4*torso_vx - 2.522*hip_2*hip_4 - 4.759*hip_2*torso_vx + 8.445*hip_4*torso_vx - 242.2*hip_2*hip_4*torso_vx + 193.3*torso_qz*ankle_2_vel^2 - 22.66*torso_qz*hip_1_vel*ankle_2_vel - 9.981*torso_qz^2*hip_4 - 1.163*torso_qz^2*hip_2 + 1.396*torso_qz*hip_4*ankle_4 + 6.107*torso_qz*hip_3*hip_4 - 8.167*torso_qz*hip_2*hip_3 - 8.146*torso_qz*hip_4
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
  policy_file: runs/ant_s6000/policy.bin
  pooled:
    episodes: 30
    return_mean: 1993.356271
    return_std: 521.1560672
    mean_x_velocity: 1.661910681
    mean_length: 971.0666667
  std_of_seed_means: 25.73194761
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2007.604959
        return_std: 613.6237727
        mean_x_velocity: 1.855713693
        mean_length: 913.2
        returns: [2348.78851, 2472.446346, 2335.566196, 2337.901155, 2015.161995, 2308.231472, 2200.048512, 1648.160446, 2118.868186, 290.8767714]
        x_velocities: [2.040531284, 2.185623935, 2.018449689, 2.014103994, 1.639239094, 1.974517885, 1.838837555, 1.133147274, 1.76903448, 1.943651737]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 132]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1957.233119
        return_std: 465.4983248
        mean_x_velocity: 1.531849909
        mean_length: 1000
        returns: [2403.797842, 2386.916648, 2415.695777, 985.9553956, 2355.546963, 1745.951133, 2128.874597, 2097.771342, 1574.319046, 1477.502445]
        x_velocities: [2.097749912, 2.086051994, 2.103690965, 0.2572357934, 2.033883362, 1.265477771, 1.726810377, 1.737292816, 1.093910935, 0.9163951626]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2015.230735
        return_std: 468.6168104
        mean_x_velocity: 1.598168442
        mean_length: 1000
        returns: [2353.061932, 2195.615724, 2409.351503, 2111.149054, 1996.822475, 2177.146037, 2290.374658, 854.496979, 2329.263395, 1435.025588]
        x_velocities: [2.032079315, 1.819237251, 2.084261911, 1.769882567, 1.619323358, 1.795159928, 1.96149255, 0.0292293155, 2.024731389, 0.8462868355]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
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
  return_mean: 3976.398505
  return_std: 1040.184739
expert_reference: expert_demos
expert_return: 3976.398505
return_ratio: 0.5012969069
learned_return_gap: 44390.09934
correlation:
  pearson: 0.9951947308
  pearson_without_learner: 0.9972534235
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 86554.65756, 1000]
    - [expert_policy_rollouts, 4618.571769, 88352.82405, 1000]
    - [expert_policy_rollouts, 4713.150117, 91741.3975, 1000]
    - [expert_policy_rollouts, 4584.819919, 86370.19036, 1000]
    - [expert_policy_rollouts, 3115.990905, 60185.36026, 1000]
    - [expert_policy_rollouts, 4323.493769, 83356.90918, 1000]
    - [expert_policy_rollouts, 1426.172141, 27184.95087, 344]
    - [expert_policy_rollouts, 4687.118011, 88589.53682, 1000]
    - [expert_policy_rollouts, 4526.001707, 85180.87869, 1000]
    - [expert_policy_rollouts, 4421.071121, 85332.39973, 1000]
    - [expert_policy_rollouts, 4721.75916, 90289.17208, 1000]
    - [expert_policy_rollouts, 4462.975749, 85140.18963, 1000]
    - [expert_policy_rollouts, 4487.33758, 87174.67156, 1000]
    - [expert_policy_rollouts, 4743.405292, 91223.98389, 1000]
    - [expert_policy_rollouts, 1663.398642, 31285.71174, 415]
    - [expert_policy_rollouts, 4503.060514, 84792.98583, 1000]
    - [expert_policy_rollouts, 4874.589955, 92436.82649, 1000]
    - [expert_policy_rollouts, 4596.771937, 88153.26291, 1000]
    - [expert_policy_rollouts, 4438.499485, 86837.81624, 1000]
    - [expert_policy_rollouts, 4386.935092, 84761.56259, 1000]
    - [expert_policy_rollouts, 4715.277705, 89959.18562, 1000]
    - [expert_policy_rollouts, 4710.338422, 89624.71535, 1000]
    - [expert_policy_rollouts, 4475.328624, 85768.35899, 1000]
    - [expert_policy_rollouts, 4564.392425, 87374.06506, 1000]
    - [expert_policy_rollouts, 4239.173107, 81196.70673, 1000]
    - [expert_policy_rollouts, 4559.725431, 87958.93939, 1000]
    - [expert_policy_rollouts, 4430.643557, 84984.37547, 1000]
    - [expert_policy_rollouts, 4546.42194, 86244.01368, 1000]
    - [expert_policy_rollouts, 4338.351627, 83845.00765, 1000]
    - [expert_policy_rollouts, 4547.180916, 87443.10383, 1000]
    - [expert_policy_rollouts, 4686.01603, 88657.97538, 1000]
    - [expert_policy_rollouts, 4269.014017, 82680.3193, 1000]
    - [expert_policy_rollouts, 4401.10552, 83590.11731, 1000]
    - [expert_policy_rollouts, 4451.760018, 84590.44335, 1000]
    - [expert_policy_rollouts, 4457.259455, 84620.65904, 1000]
    - [expert_policy_rollouts, 4158.123039, 80731.7459, 1000]
    - [expert_policy_rollouts, 4537.628368, 87728.66813, 1000]
    - [expert_policy_rollouts, 4385.821469, 86502.19251, 1000]
    - [expert_policy_rollouts, 4428.636578, 85442.62396, 1000]
    - [expert_policy_rollouts, 4426.368508, 84726.5693, 1000]
    - [expert_policy_rollouts, 4567.278251, 88528.26499, 1000]
    - [expert_policy_rollouts, 4564.998239, 87728.41757, 1000]
    - [expert_policy_rollouts, 4654.572562, 89211.44926, 1000]
    - [expert_policy_rollouts, 1063.799356, 20220.64265, 252]
    - [expert_policy_rollouts, 2925.405078, 52644.3058, 1000]
    - [expert_policy_rollouts, 4642.035398, 88769.03536, 1000]
    - [expert_policy_rollouts, 4451.679536, 85430.18784, 1000]
    - [expert_policy_rollouts, 4328.118637, 82667.563, 1000]
    - [expert_policy_rollouts, 4492.387946, 86563.53625, 1000]
    - [expert_policy_rollouts, 4689.797765, 89164.43551, 1000]
    - [non_expert_demos, 848.2772383, 6634.073811, 1000]
    - [non_expert_demos, 834.1066477, 7973.486823, 1000]
    - [non_expert_demos, 810.60756, 13631.23214, 1000]
    - [non_expert_demos, 306.4117483, -773.713889, 1000]
    - [non_expert_demos, 846.4240372, 5726.625987, 1000]
    - [non_expert_demos, 846.1889043, 7569.20281, 1000]
    - [non_expert_demos, 832.5486142, 5014.83956, 1000]
    - [non_expert_demos, 852.5941916, 7114.500879, 1000]
    - [non_expert_demos, 858.8671704, 8369.420668, 1000]
    - [non_expert_demos, 828.5566307, 4574.142013, 1000]
    - [non_expert_demos, 830.0126948, 10576.57122, 1000]
    - [non_expert_demos, 839.534811, 5284.511661, 1000]
    - [non_expert_demos, 832.6963853, 11067.33955, 1000]
    - [non_expert_demos, 849.0347916, 7623.329535, 1000]
    - [non_expert_demos, -1.961606832, -2.642806076, 13]
    - [non_expert_demos, 847.4807694, 6617.932341, 1000]
    - [non_expert_demos, 709.7523201, 17453.18331, 1000]
    - [non_expert_demos, 825.5691551, 4620.996705, 1000]
    - [non_expert_demos, 301.8276453, 3425.152983, 1000]
    - [non_expert_demos, 844.8579614, 7657.462648, 1000]
    - [learner_rollouts, 2382.951101, 38813.78599, 1000]
    - [learner_rollouts, 2352.489879, 38072.78634, 1000]
    - [learner_rollouts, 1829.585051, 29954.6928, 1000]
    - [learner_rollouts, 2185.22811, 34935.35496, 1000]
    - [learner_rollouts, 1175.44042, 18027.25121, 1000]
    - [learner_rollouts, 1148.094078, 21025.51956, 1000]
    - [learner_rollouts, 2303.82248, 37058.72886, 1000]
    - [learner_rollouts, 2409.716484, 39096.96371, 1000]
    - [learner_rollouts, 1842.048605, 30334.66106, 1000]
    - [learner_rollouts, 1459.007317, 20156.66303, 1000]
    - [learner_rollouts, 2554.525212, 41383.14904, 1000]
    - [learner_rollouts, 1866.503024, 30778.45969, 1000]
    - [learner_rollouts, 2378.975401, 38364.5328, 1000]
    - [learner_rollouts, 1043.63996, 13380.11806, 1000]
    - [learner_rollouts, 961.9424595, 16014.8378, 1000]
    - [learner_rollouts, 1482.077924, 19795.16468, 1000]
    - [learner_rollouts, 2537.596436, 41037.66778, 1000]
    - [learner_rollouts, 2160.765343, 35440.70799, 1000]
    - [learner_rollouts, 1214.521016, 20336.04922, 1000]
    - [learner_rollouts, 2437.915702, 39448.75649, 1000]
    - [learner_rollouts, 874.6434487, 14316.4178, 406]
    - [learner_rollouts, 1476.711547, 18371.08498, 1000]
    - [learner_rollouts, 1267.975175, 20782.51374, 1000]
    - [learner_rollouts, 2344.789311, 38779.64729, 1000]
    - [learner_rollouts, 2333.523389, 37974.73816, 1000]
    - [learner_rollouts, 2247.328096, 36351.46242, 1000]
    - [learner_rollouts, 2405.693517, 39713.01121, 1000]
    - [learner_rollouts, 1356.368501, 22516.10852, 563]
    - [learner_rollouts, 2477.773449, 40302.98522, 1000]
    - [learner_rollouts, 2192.186333, 34804.81748, 959]
    - [learner_rollouts, 1848.585113, 30363.61554, 1000]
    - [learner_rollouts, 2168.408398, 36015.92193, 1000]
    - [learner_rollouts, 2034.506207, 33694.39703, 901]
    - [learner_rollouts, 2352.33404, 38798.92012, 1000]
    - [learner_rollouts, 2464.663931, 40454.28526, 1000]
    - [learner_rollouts, 1875.309185, 30978.83315, 1000]
    - [learner_rollouts, 2392.437261, 38709.11684, 1000]
    - [learner_rollouts, 2069.085848, 33813.35374, 1000]
    - [learner_rollouts, 1243.483353, 21266.09285, 1000]
    - [learner_rollouts, 743.0719908, 12371.35865, 1000]
    - [learner_rollouts, 2397.035443, 38212.12556, 1000]
    - [learner_rollouts, 2322.227454, 37421.72955, 1000]
    - [learner_rollouts, 2401.606501, 39343.81566, 1000]
    - [learner_rollouts, 1528.04094, 26960.09138, 1000]
    - [learner_rollouts, 1268.915154, 21069.63602, 1000]
    - [learner_rollouts, 1710.287519, 29097.48882, 1000]
    - [learner_rollouts, 2090.79979, 34712.95252, 1000]
    - [learner_rollouts, 1790.711024, 28777.64383, 1000]
    - [learner_rollouts, 2072.240015, 33720.62975, 1000]
    - [learner_rollouts, 2374.695956, 38735.89727, 1000]
    - [learner_rollouts, 477.8765657, 10558.51732, 1000]
    - [learner_rollouts, 2086.246964, 34060.74967, 1000]
    - [learner_rollouts, 2362.262893, 38277.16705, 1000]
    - [learner_rollouts, 1104.803069, 19945.78353, 1000]
    - [learner_rollouts, 2274.560131, 36686.90301, 1000]
    - [learner_rollouts, 2206.341575, 36681.54642, 1000]
    - [learner_rollouts, 2195.444728, 35961.57319, 1000]
    - [learner_rollouts, 1229.601926, 20591.04396, 1000]
    - [learner_rollouts, 2165.500242, 35524.03893, 1000]
    - [learner_rollouts, 2152.471623, 35167.76387, 1000]
    - [learner_rollouts, 2170.888187, 35006.36009, 1000]
    - [learner_rollouts, 2285.638186, 37003.99846, 1000]
    - [learner_rollouts, 1356.04796, 23041.46921, 1000]
    - [learner_rollouts, 2367.433569, 39019.07614, 1000]
    - [learner_rollouts, 2183.155464, 36051.09625, 1000]
    - [learner_rollouts, 2201.35177, 36423.35264, 1000]
    - [learner_rollouts, 2373.269918, 38429.70116, 1000]
    - [learner_rollouts, 2260.199092, 36260.06523, 1000]
    - [learner_rollouts, 862.6137973, 14111.28467, 1000]
    - [learner_rollouts, 2119.516343, 34911.06794, 1000]
    - [learner_rollouts, 2228.111679, 36260.75074, 1000]
    - [learner_rollouts, 2266.009433, 36732.2183, 1000]
    - [learner_rollouts, 2208.992887, 36297.32715, 1000]
    - [learner_rollouts, 1065.296981, 10556.35628, 1000]
    - [learner_rollouts, 2233.586066, 36784.53809, 1000]
    - [learner_rollouts, 2403.36191, 39227.68174, 1000]
    - [learner_rollouts, 46.66689606, 943.2178529, 28]
    - [learner_rollouts, 2286.137991, 37339.92315, 1000]
    - [learner_rollouts, 2445.004081, 40422.34245, 1000]
    - [learner_rollouts, 763.6252956, 16285.29798, 1000]
wasserstein:
  w1: 1.032299418
  w2: 1.11154495
  states_per_set: 1000
  expert_states_available: 137096
  learner_states_available: 29132
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.39 x the demos' distance per episode (torso_vx+torso_vy 1.64, the demos' 4.48), below 0.80; largest gap torso_vx 2.29 spreads, beyond 2.00: it moves otherwise than the demos; next torso_qz 1.67, hip_1 1.24; demos against demos 0.09"
  largest_gap: 2.28951624
  largest_gap_state: torso_vx
  mean_gap: 0.6723687282
  demos_against_demos_gap: 0.09066541134
  gap_limit: 2
  episode_length: 971.0666667
  demo_episode_length: 913.9733333
  length_ratio: 1.062467176
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: torso_vx+torso_vy
  demo_speed: 4.482943832
  speed: 1.641197877
  progress_ratio: 0.3889673703
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [torso_vx, 2.28951624, 1.657114654, 4.479775708, 1.232863522]
    - [torso_qz, 1.673151684, -0.257962199, -0.3280770675, 0.1188315962]
    - [hip_1, 1.242872959, 0.3177127315, 0.4736295149, 0.1269167733]
    - [torso_qw, 1.093852578, 0.8316406312, 0.9199408522, 0.1134890485]
    - [hip_4, 0.9496042446, 0.490193536, 0.09648755077, 0.422256131]
    - [ankle_2, 0.8318982837, -0.5863569689, -0.5305228832, 0.06812402665]
    - [hip_3_vel, 0.7999827875, 0.002229620996, -0.006793406098, 2.714431353]
    - [ankle_4, 0.7624068252, 0.7222594008, 0.6065577165, 0.1518072544]
    - [ankle_3, 0.72931908, -0.5933862966, -0.5347003024, 0.08050141506]
    - [hip_2, 0.7165875309, -0.3760259255, -0.07096999167, 0.4373941008]
    - [hip_4_vel, 0.669484032, -0.002862654114, 0.0471806947, 5.864890167]
    - [torso_vy, 0.6367299327, -0.3922899784, 0.1685081885, 0.8807472966]
    - [ankle_2_vel, 0.6087291133, -0.01981376791, -0.02019081777, 0.513155083]
    - [torso_qy, 0.5831977253, -0.01644867933, -0.04585543602, 0.06556961193]
    - [hip_3, 0.5582254338, 0.2061997592, 0.3486143007, 0.2703069138]
    - [hip_1_vel, 0.5453602767, -0.003029626808, -0.005134557685, 1.492024988]
    - [ankle_1, 0.5447349619, 0.6886074865, 0.593805892, 0.1765159443]
    - [hip_2_vel, 0.497580983, 0.003457306031, 0.01822628453, 5.99380059]
    - [torso_wz, 0.4825173681, -0.0158096456, -0.02722867659, 0.935575975]
    - [torso_z, 0.4154349284, 0.5231806557, 0.5683657142, 0.108849199]
    - [torso_vz, 0.3796967205, -0.000518523636, 0.000183938014, 1.08785358]
    - [ankle_1_vel, 0.3480818322, 0.01764764006, 0.03958458511, 2.380270999]
    - [torso_qx, 0.3169873916, 0.02725043078, -0.006261177813, 0.1123933119]
    - [ankle_4_vel, 0.1642813397, 0.02413623012, 0.02948293468, 2.675849039]
    - [torso_wy, 0.1429592077, -0.04781465625, -0.01430778498, 1.27525789]
    - [ankle_3_vel, 0.1035109351, -0.02127080878, -0.02127740544, 0.5726458679]
    - [torso_wx, 0.06725126531, 0.03755684192, 0.004955519695, 1.166344844]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.00 x the demos' distance per episode (torso_vx+torso_vy 0.01, the demos' 4.48), below 0.80; largest gap ankle_3 8.20 spreads, beyond 2.00: it moves otherwise than the demos; next ankle_4 3.90, torso_vx 3.63; demos against demos 0.09"
  largest_gap: 8.202666086
  largest_gap_state: ankle_3
  mean_gap: 1.354643971
  demos_against_demos_gap: 0.09066541134
  gap_limit: 2
  episode_length: 950.65
  demo_episode_length: 913.9733333
  length_ratio: 1.040128815
  min_length_ratio: 0.8
  episodes: 20
  base_travels: true
  travel_state: torso_vx+torso_vy
  demo_speed: 4.482943832
  speed: 0.008417655712
  progress_ratio: 0.001953057318
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [ankle_3, 8.202666086, -1.194967847, -0.5347003024, 0.08050141506]
    - [ankle_4, 3.896646819, 1.19809656, 0.6065577165, 0.1518072544]
    - [torso_vx, 3.627003022, 0.008175989495, 4.479775708, 1.232863522]
    - [ankle_1, 3.329774972, 1.180618063, 0.593805892, 0.1765159443]
    - [torso_qz, 1.654496206, -0.1610308888, -0.3280770675, 0.1188315962]
    - [hip_4, 1.3944443, -0.4809603497, 0.09648755077, 0.422256131]
    - [hip_2, 1.292986037, 0.4848966661, -0.07096999167, 0.4373941008]
    - [torso_qy, 1.246411252, -0.09065038843, -0.04585543602, 0.06556961193]
    - [torso_qw, 1.06599578, 0.8481931388, 0.9199408522, 0.1134890485]
    - [torso_qx, 0.949619889, -0.06514155982, -0.006261177813, 0.1123933119]
    - [hip_1, 0.8299385255, 0.3871843143, 0.4736295149, 0.1269167733]
    - [ankle_2, 0.8170420951, -0.5861038526, -0.5305228832, 0.06812402665]
    - [torso_vz, 0.812905559, -0.004100473432, 0.000183938014, 1.08785358]
    - [torso_vy, 0.7739789549, 0.006582936035, 0.1685081885, 0.8807472966]
    - [torso_z, 0.7502010518, 0.5715922899, 0.5683657142, 0.108849199]
    - [hip_4_vel, 0.7055331829, -0.009784057852, 0.0471806947, 5.864890167]
    - [hip_2_vel, 0.7017521514, 0.008520480379, 0.01822628453, 5.99380059]
    - [torso_wx, 0.6544128193, -0.006921081652, 0.004955519695, 1.166344844]
    - [torso_wy, 0.6485875717, -0.005956902978, -0.01430778498, 1.27525789]
    - [torso_wz, 0.6400547445, 0.001373281138, -0.02722867659, 0.935575975]
    - [hip_3_vel, 0.5351865356, 0.009420612932, -0.006793406098, 2.714431353]
    - [ankle_4_vel, 0.5161828664, 0.01482172605, 0.02948293468, 2.675849039]
    - [hip_3, 0.4431893243, 0.4591028784, 0.3486143007, 0.2703069138]
    - [hip_1_vel, 0.3721651587, 0.008176179663, -0.005134557685, 1.492024988]
    - [ankle_1_vel, 0.3548127448, 0.02141174482, 0.03958458511, 2.380270999]
    - [ankle_3_vel, 0.1842322486, -0.0173691249, -0.02127740544, 0.5726458679]
    - [ankle_2_vel, 0.1751673065, -0.006304523272, -0.02019081777, 0.513155083]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
expert_policy_verdict:
  verdict: does
  summary: does what the demos do (its base covers 0.99 x the demos' distance per episode (torso_vx+torso_vy 4.54, the demos' 4.48); episodes 894 steps, the demos' 914; largest gap ankle_2 0.12 spreads)
  largest_gap: 0.1185373188
  largest_gap_state: ankle_2
  mean_gap: 0.04845090982
  demos_against_demos_gap: 0.09066541134
  gap_limit: 2
  episode_length: 893.8333333
  demo_episode_length: 913.9733333
  length_ratio: 0.9779643462
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: torso_vx+torso_vy
  demo_speed: 4.482943832
  speed: 4.544323722
  progress_ratio: 0.991354508
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [ankle_2, 0.1185373188, -0.5380754275, -0.5305228832, 0.06812402665]
    - [torso_qy, 0.103536029, -0.03939029582, -0.04585543602, 0.06556961193]
    - [torso_qw, 0.09352207008, 0.9099063255, 0.9199408522, 0.1134890485]
    - [ankle_2_vel, 0.08859758578, -0.01499764309, -0.02019081777, 0.513155083]
    - [hip_1, 0.08775497071, 0.4844841531, 0.4736295149, 0.1269167733]
    - [torso_qx, 0.08153830498, -0.01255824621, -0.006261177813, 0.1123933119]
    - [ankle_3, 0.07677522902, -0.5399974948, -0.5347003024, 0.08050141506]
    - [torso_vx, 0.07430015272, 4.540547307, 4.479775708, 1.232863522]
    - [ankle_3_vel, 0.07113388644, -0.01716557418, -0.02127740544, 0.5726458679]
    - [hip_3, 0.05632014032, 0.3637034562, 0.3486143007, 0.2703069138]
    - [ankle_4, 0.05438293906, 0.5983851017, 0.6065577165, 0.1518072544]
    - [torso_qz, 0.05392849298, -0.3292982868, -0.3280770675, 0.1188315962]
    - [hip_3_vel, 0.04056084377, -0.004467640091, -0.006793406098, 2.714431353]
    - [ankle_1_vel, 0.03337483024, 0.03756843349, 0.03958458511, 2.380270999]
    - [torso_wz, 0.03206997934, -0.031111109, -0.02722867659, 0.935575975]
    - [torso_z, 0.03173787242, 0.5650574722, 0.5683657142, 0.108849199]
    - [hip_1_vel, 0.03123424919, -0.003751954042, -0.005134557685, 1.492024988]
    - [hip_2, 0.03093058796, -0.05751637875, -0.07096999167, 0.4373941008]
    - [hip_4, 0.03071275041, 0.08353418397, 0.09648755077, 0.422256131]
    - [ankle_1, 0.03070150548, 0.5977625611, 0.593805892, 0.1765159443]
    - [torso_vy, 0.02050738514, 0.1858335253, 0.1685081885, 0.8807472966]
    - [torso_wy, 0.01349558354, -0.01719138125, -0.01430778498, 1.27525789]
    - [torso_wx, 0.01296199863, 0.005189973966, 0.004955519695, 1.166344844]
    - [hip_4_vel, 0.01177661273, 0.05318104809, 0.0471806947, 5.864890167]
    - [ankle_4_vel, 0.01084667778, 0.02866698424, 0.02948293468, 2.675849039]
    - [hip_2_vel, 0.01051201551, 0.02177415349, 0.01822628453, 5.99380059]
    - [torso_vz, 0.006424553173, -0.0002253703084, 0.000183938014, 1.08785358]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
wall_s: 67.41559462
evaluated_run:
  directory: runs/ant_s6000
  state: done
  completed_iterations: 75

# treward evaluate --reward runs/ant_standard_induction_trajectory_action_penalty_8_max_added_12/reward.yaml --policy runs/ant_standard_induction_trajectory_action_penalty_8_max_added_12/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -4.212*ankle_3_vel + 0.4885*ankle_4_vel - 176.1*ankle_3_vel^2 + 110.7*ankle_3_vel*ankle_4_vel - 53.34*ankle_3_vel^2*ankle_4_vel - 11.21*ankle_1 + 0.08933*torso_vz + 0.3358*torso_wx + 7.481*ankle_1*torso_vz - 3.341*ankle_1*torso_wx + 120.2*torso_vz*torso_wx + 302.9*ankle_1*torso_vz*torso_wx + 53.72*torso_z + 0.06707*torso_z*torso_vz + 0.9109*torso_z*torso_wx + 318.4*torso_z*torso_vz*torso_wx - 1.496*hip_2 + 154.9*torso_vx - 8.708*hip_2*torso_vx - 11.7*torso_z*ankle_4_vel + 215.3*torso_qz*ankle_2_vel^2 - 386*ankle_4*ankle_2_vel^2 - 5.946*torso_qw*hip_2*ankle_4 - 0.8681*torso_qw*hip_4*ankle_4 - 3.271*hip_4*ankle_4^2 - 4.459*torso_qw*ankle_3*hip_4 - 7.105*torso_qw*ankle_2*hip_4 - 2.784*hip_2*ankle_4^2 + 1.4*torso_qw*hip_2*ankle_3 + 4.998*torso_qw*hip_2*ankle_2 - 6.526*torso_z*hip_2*ankle_4 - 4.851*torso_qw*ankle_1*hip_2
reward_parameters: 32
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
  policy_file: runs/ant_standard_induction_trajectory_action_penalty_8_max_added_12/policy.bin
  pooled:
    episodes: 30
    return_mean: 1733.113166
    return_std: 652.0494126
    mean_x_velocity: 1.582951434
    mean_length: 861.0666667
  std_of_seed_means: 85.99372868
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1839.219368
        return_std: 593.9614531
        mean_x_velocity: 1.571590665
        mean_length: 916.8
        returns: [2158.104459, 2140.862874, 2206.868585, 2109.168666, 993.1811333, 2122.316872, 381.5357017, 2052.1262, 2184.959246, 2043.069943]
        x_velocities: [1.710473995, 1.684190339, 1.766661677, 1.654910191, 0.4879864287, 1.653133023, 1.81877632, 1.611466875, 1.728206886, 1.600100912]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 168, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1731.523522
        return_std: 617.5052655
        mean_x_velocity: 1.548585388
        mean_length: 882.4
        returns: [2176.406334, 2236.786485, 2120.203979, 2221.619749, 2216.10938, 410.0862796, 1027.252658, 2191.376913, 1339.339715, 1376.053732]
        x_velocities: [1.726687755, 1.809466543, 1.669818141, 1.772657731, 1.768061411, 1.741061621, 0.605207932, 1.75810414, 1.67858202, 0.9562065916]
        lengths: [1000, 1000, 1000, 1000, 1000, 189, 1000, 1000, 635, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1628.596607
        return_std: 720.5675433
        mean_x_velocity: 1.628678249
        mean_length: 784
        returns: [2160.843044, 2288.199731, 2147.438284, 551.0677261, 364.6027512, 2185.049216, 2187.573658, 945.2802005, 1317.403043, 2138.508419]
        x_velocities: [1.72355513, 1.855182263, 1.725503661, 1.439923295, 1.490826214, 1.742074728, 1.844771269, 1.896414578, 0.8941848004, 1.674346547]
        lengths: [1000, 1000, 1000, 294, 189, 1000, 955, 402, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/ant_expert.bin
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
  return_mean: 4082.627527
  return_std: 942.6007656
expert_reference: expert_demos
expert_return: 4082.627527
return_ratio: 0.424509254
learned_return_gap: 35828.44013
correlation:
  pearson: 0.9844400622
  pearson_without_learner: 0.997348974
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 79552.17842, 1000]
    - [expert_policy_rollouts, 4618.571769, 80766.49614, 1000]
    - [expert_policy_rollouts, 4713.150117, 82310.66274, 1000]
    - [expert_policy_rollouts, 4584.819919, 79374.70293, 1000]
    - [expert_policy_rollouts, 3115.990905, 55710.49808, 1000]
    - [expert_policy_rollouts, 4323.493769, 76890.76359, 1000]
    - [expert_policy_rollouts, 1426.172141, 25018.95821, 344]
    - [expert_policy_rollouts, 4687.118011, 80850.75198, 1000]
    - [expert_policy_rollouts, 4526.001707, 79391.20882, 1000]
    - [expert_policy_rollouts, 4421.071121, 78610.4095, 1000]
    - [expert_policy_rollouts, 4721.75916, 82088.81449, 1000]
    - [expert_policy_rollouts, 4462.975749, 78500.83487, 1000]
    - [expert_policy_rollouts, 4487.33758, 78743.45871, 1000]
    - [expert_policy_rollouts, 4743.405292, 82245.49568, 1000]
    - [expert_policy_rollouts, 1663.398642, 29805.52527, 415]
    - [expert_policy_rollouts, 4503.060514, 78419.91275, 1000]
    - [expert_policy_rollouts, 4874.589955, 84580.29081, 1000]
    - [expert_policy_rollouts, 4596.771937, 80655.68141, 1000]
    - [expert_policy_rollouts, 4438.499485, 79627.12883, 1000]
    - [expert_policy_rollouts, 4386.935092, 77475.14047, 1000]
    - [expert_policy_rollouts, 4715.277705, 81974.07295, 1000]
    - [expert_policy_rollouts, 4710.338422, 81832.93686, 1000]
    - [expert_policy_rollouts, 4475.328624, 78496.86923, 1000]
    - [expert_policy_rollouts, 4564.392425, 79715.73705, 1000]
    - [expert_policy_rollouts, 4239.173107, 74307.05002, 1000]
    - [expert_policy_rollouts, 4559.725431, 80142.82657, 1000]
    - [expert_policy_rollouts, 4430.643557, 78359.3883, 1000]
    - [expert_policy_rollouts, 4546.42194, 79370.32921, 1000]
    - [expert_policy_rollouts, 4338.351627, 77122.50174, 1000]
    - [expert_policy_rollouts, 4547.180916, 80052.79523, 1000]
    - [expert_policy_rollouts, 4686.01603, 81975.83703, 1000]
    - [expert_policy_rollouts, 4269.014017, 75411.22316, 1000]
    - [expert_policy_rollouts, 4401.10552, 78260.70477, 1000]
    - [expert_policy_rollouts, 4451.760018, 78024.7053, 1000]
    - [expert_policy_rollouts, 4457.259455, 77802.54301, 1000]
    - [expert_policy_rollouts, 4158.123039, 74821.53496, 1000]
    - [expert_policy_rollouts, 4537.628368, 79298.20959, 1000]
    - [expert_policy_rollouts, 4385.821469, 77575.83402, 1000]
    - [expert_policy_rollouts, 4428.636578, 78596.83251, 1000]
    - [expert_policy_rollouts, 4426.368508, 78287.17655, 1000]
    - [expert_policy_rollouts, 4567.278251, 80070.07064, 1000]
    - [expert_policy_rollouts, 4564.998239, 79615.71206, 1000]
    - [expert_policy_rollouts, 4654.572562, 81387.07567, 1000]
    - [expert_policy_rollouts, 1063.799356, 18756.98799, 252]
    - [expert_policy_rollouts, 2925.405078, 47618.31004, 1000]
    - [expert_policy_rollouts, 4642.035398, 80147.71497, 1000]
    - [expert_policy_rollouts, 4451.679536, 78437.82301, 1000]
    - [expert_policy_rollouts, 4328.118637, 76657.97837, 1000]
    - [expert_policy_rollouts, 4492.387946, 78910.78974, 1000]
    - [expert_policy_rollouts, 4689.797765, 81502.84057, 1000]
    - [non_expert_demos, 560.291428, 10472.13652, 1000]
    - [non_expert_demos, 851.0480317, 8943.364891, 1000]
    - [non_expert_demos, 295.8808268, 12575.98675, 1000]
    - [non_expert_demos, 841.5335258, 8899.485092, 1000]
    - [non_expert_demos, 851.8970256, 9030.571087, 1000]
    - [non_expert_demos, 852.7809493, 8983.057562, 1000]
    - [non_expert_demos, 451.744037, 12610.84082, 1000]
    - [non_expert_demos, 824.6002671, 9276.897257, 1000]
    - [non_expert_demos, 842.6573053, 8978.525672, 1000]
    - [non_expert_demos, 825.3701471, 9293.744103, 1000]
    - [non_expert_demos, 839.8825528, 9377.157692, 1000]
    - [non_expert_demos, 813.6113791, 9218.540371, 1000]
    - [non_expert_demos, 829.7060302, 9147.974983, 1000]
    - [non_expert_demos, 846.6551972, 8914.452023, 1000]
    - [non_expert_demos, 817.6618984, 8997.601918, 1000]
    - [non_expert_demos, 845.9031692, 9318.921816, 1000]
    - [non_expert_demos, 845.2692949, 8688.969684, 1000]
    - [non_expert_demos, 821.2874739, 8728.984568, 1000]
    - [non_expert_demos, 829.1927565, 8975.222604, 1000]
    - [non_expert_demos, 845.245289, 9011.042666, 1000]
    - [learner_rollouts, 15.25465576, 571.8956407, 17]
    - [learner_rollouts, 1020.111579, 21627.31723, 485]
    - [learner_rollouts, 2148.031926, 45496.8413, 1000]
    - [learner_rollouts, 2215.332694, 46138.00499, 1000]
    - [learner_rollouts, 2158.954899, 45709.7506, 1000]
    - [learner_rollouts, 1343.054745, 28997.89107, 652]
    - [learner_rollouts, 750.115811, 15838.25808, 346]
    - [learner_rollouts, 2037.942721, 43687.27102, 1000]
    - [learner_rollouts, 2150.587102, 44520.752, 1000]
    - [learner_rollouts, 2187.863598, 45652.88236, 1000]
    - [learner_rollouts, 2299.523791, 47488.98969, 1000]
    - [learner_rollouts, 2063.857972, 43871.6683, 1000]
    - [learner_rollouts, 2191.956064, 45785.59933, 1000]
    - [learner_rollouts, 2204.573378, 45702.27431, 1000]
    - [learner_rollouts, 2263.600768, 46740.52789, 1000]
    - [learner_rollouts, 2099.118975, 44250.92022, 1000]
    - [learner_rollouts, 753.9044652, 15833.43706, 327]
    - [learner_rollouts, 2024.377369, 43795.89122, 1000]
    - [learner_rollouts, 2239.198318, 46881.75271, 1000]
    - [learner_rollouts, 2112.099204, 44883.8732, 1000]
    - [learner_rollouts, 2127.509703, 44499.4243, 1000]
    - [learner_rollouts, 908.4814438, 19313.36913, 1000]
    - [learner_rollouts, 8.764055428, 384.9514789, 10]
    - [learner_rollouts, 2222.052317, 45741.71611, 1000]
    - [learner_rollouts, 2187.109515, 45398.61464, 1000]
    - [learner_rollouts, 2146.937755, 45674.53626, 1000]
    - [learner_rollouts, 2232.803988, 46246.26526, 1000]
    - [learner_rollouts, 2157.26067, 44692.86504, 1000]
    - [learner_rollouts, 2175.324886, 45813.05674, 1000]
    - [learner_rollouts, 2331.57654, 47305.0795, 1000]
    - [learner_rollouts, 2207.226239, 45671.0336, 1000]
    - [learner_rollouts, 2110.95443, 44755.67073, 1000]
    - [learner_rollouts, 1623.129161, 32439.86703, 1000]
    - [learner_rollouts, 2230.056888, 45991.40726, 1000]
    - [learner_rollouts, 2111.404489, 44840.39753, 1000]
    - [learner_rollouts, 935.2452643, 19555.05019, 411]
    - [learner_rollouts, 263.2961258, 5181.958329, 111]
    - [learner_rollouts, 1190.342111, 25840.77777, 1000]
    - [learner_rollouts, 2131.871843, 45123.9104, 1000]
    - [learner_rollouts, 1524.865723, 30700.00804, 1000]
    - [learner_rollouts, 1085.776262, 22555.50982, 478]
    - [learner_rollouts, 2141.785643, 45423.66392, 1000]
    - [learner_rollouts, 1709.805695, 35824.29677, 781]
    - [learner_rollouts, 607.7048873, 8588.088292, 1000]
    - [learner_rollouts, 554.6660404, 11447.06659, 255]
    - [learner_rollouts, 2165.99083, 45130.18983, 1000]
    - [learner_rollouts, 2146.428568, 45544.68659, 1000]
    - [learner_rollouts, 2196.248857, 45718.76995, 1000]
    - [learner_rollouts, 514.9639161, 11184.34398, 251]
    - [learner_rollouts, 2167.646326, 45817.61588, 1000]
    - [learner_rollouts, 2174.954628, 45413.18405, 1000]
    - [learner_rollouts, 2168.901821, 44948.01346, 1000]
    - [learner_rollouts, 1900.368589, 41466.81527, 1000]
    - [learner_rollouts, 2192.172702, 46069.8179, 1000]
    - [learner_rollouts, 616.3815562, 12195.16877, 1000]
    - [learner_rollouts, 1937.900647, 40422.46168, 1000]
    - [learner_rollouts, 2147.790374, 45927.84125, 1000]
    - [learner_rollouts, 2143.217562, 45696.33665, 1000]
    - [learner_rollouts, 2204.11811, 45839.08109, 1000]
    - [learner_rollouts, 2140.278243, 44434.63517, 1000]
    - [learner_rollouts, 2197.356639, 45762.48025, 1000]
    - [learner_rollouts, 2171.654191, 45664.74615, 1000]
    - [learner_rollouts, 2166.891595, 45602.94921, 1000]
    - [learner_rollouts, 2214.970112, 46284.4209, 1000]
    - [learner_rollouts, 2083.07841, 43528.05634, 1000]
    - [learner_rollouts, 2202.460836, 46370.96066, 1000]
    - [learner_rollouts, 2366.666635, 47967.89798, 1000]
    - [learner_rollouts, 2255.03206, 46406.97022, 1000]
    - [learner_rollouts, 2313.053257, 47324.45419, 1000]
    - [learner_rollouts, 2205.586207, 46416.40088, 1000]
    - [learner_rollouts, 2096.936776, 44708.31504, 1000]
    - [learner_rollouts, 2178.529719, 45535.49661, 1000]
    - [learner_rollouts, 2142.845847, 45136.734, 1000]
    - [learner_rollouts, 2173.05569, 45008.47124, 1000]
    - [learner_rollouts, 2120.777203, 45126.51943, 1000]
    - [learner_rollouts, 775.4517771, 16392.75377, 348]
    - [learner_rollouts, 2143.991099, 44867.0795, 1000]
    - [learner_rollouts, 2039.912418, 43480.40932, 1000]
    - [learner_rollouts, 836.7763768, 17540.88149, 1000]
    - [learner_rollouts, 1792.880033, 37142.10472, 1000]
wasserstein:
  w1: 1.280240747
  w2: 1.333972912
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 25832
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 39.61256941

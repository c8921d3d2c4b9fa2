# treward evaluate --reward runs/ant_standard_induction_trajectory_action_penalty_0.5_seed2/reward.yaml --policy runs/ant_standard_induction_trajectory_action_penalty_0.5_seed2/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -4.18*ankle_3_vel + 0.4456*ankle_4_vel - 302.6*ankle_3_vel^2 + 45.7*ankle_3_vel*ankle_4_vel - 13.37*ankle_3_vel^2*ankle_4_vel - 16.75*ankle_1 + 0.1119*torso_vz + 0.4787*torso_wx + 7.344*ankle_1*torso_vz + 6.818*ankle_1*torso_wx + 134.4*torso_vz*torso_wx + 381.6*ankle_1*torso_vz*torso_wx + 191.1*torso_z + 0.0812*torso_z*torso_vz + 2.289*torso_z*torso_wx + 376.3*torso_z*torso_vz*torso_wx + 0.2322*hip_2 + 161.8*torso_vx - 8.332*hip_2*torso_vx - 12.5*torso_z*ankle_4_vel - 2.582*torso_qz^2*hip_2 - 317.1*ankle_4*ankle_2_vel^2 - 43.37*torso_qz*ankle_2*ankle_4 + 12.15*torso_qz*ankle_3*ankle_4 - 2.11*ankle_1^2*hip_4 + 1.982*ankle_1^2*hip_2 - 8.55*torso_qz*hip_4*ankle_4 + 127.4*ankle_3*ankle_4^2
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
  policy_file: runs/ant_standard_induction_trajectory_action_penalty_0.5_seed2/policy.bin
  pooled:
    episodes: 30
    return_mean: -512.7410672
    return_std: 100.110748
    mean_x_velocity: 0.5195178222
    mean_length: 967.0333333
  std_of_seed_means: 34.54095122
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: -539.2292457
        return_std: 16.28922871
        mean_x_velocity: 0.5061103656
        mean_length: 1000
        returns: [-528.1897477, -516.6005167, -524.6730145, -551.3272609, -535.459945, -538.256328, -527.6739359, -573.5386101, -539.0309392, -557.5421592]
        x_velocities: [0.4873615399, 0.511448643, 0.5171918894, 0.4985165756, 0.5256247595, 0.5044743332, 0.5148431904, 0.4817376795, 0.5149195081, 0.5049855373]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -463.9526639
        return_std: 160.056536
        mean_x_velocity: 0.5460703176
        mean_length: 901.1
        returns: [-504.7650862, -536.2141216, -513.8964817, -546.780263, -557.3251481, -484.156308, -567.4375704, -419.2679356, 0.7473252499, -510.4310492]
        x_velocities: [0.5087515622, 0.5278711401, 0.5234293568, 0.5031113531, 0.5041231612, 0.4684595451, 0.4855854724, 0.5009042285, 0.9031081518, 0.5353592046]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 11, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: -535.0412921
        return_std: 24.57274844
        mean_x_velocity: 0.5063727834
        mean_length: 1000
        returns: [-528.6425652, -537.6480489, -524.270264, -541.1796085, -537.6296147, -496.1501442, -575.607565, -567.1056023, -546.1348406, -496.0446679]
        x_velocities: [0.50715354, 0.516362054, 0.5045179066, 0.5021828299, 0.5100347442, 0.4803451264, 0.4944561618, 0.5028981046, 0.5115272293, 0.5342501366]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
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
return_ratio: -0.1255909494
learned_return_gap: 45109.50715
correlation:
  pearson: 0.8008431553
  pearson_without_learner: 0.9890907493
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 129148.7683, 1000]
    - [expert_policy_rollouts, 4618.571769, 130403.3812, 1000]
    - [expert_policy_rollouts, 4713.150117, 131401.2595, 1000]
    - [expert_policy_rollouts, 4584.819919, 128095.4141, 1000]
    - [expert_policy_rollouts, 3115.990905, 92100.89837, 1000]
    - [expert_policy_rollouts, 4323.493769, 126771.2603, 1000]
    - [expert_policy_rollouts, 1426.172141, 42140.50959, 344]
    - [expert_policy_rollouts, 4687.118011, 129895.7089, 1000]
    - [expert_policy_rollouts, 4526.001707, 129775.1378, 1000]
    - [expert_policy_rollouts, 4421.071121, 128899.4922, 1000]
    - [expert_policy_rollouts, 4721.75916, 131338.9586, 1000]
    - [expert_policy_rollouts, 4462.975749, 128840.5375, 1000]
    - [expert_policy_rollouts, 4487.33758, 127226.4221, 1000]
    - [expert_policy_rollouts, 4743.405292, 131323.8585, 1000]
    - [expert_policy_rollouts, 1663.398642, 51084.6621, 415]
    - [expert_policy_rollouts, 4503.060514, 128003.5617, 1000]
    - [expert_policy_rollouts, 4874.589955, 134825.4026, 1000]
    - [expert_policy_rollouts, 4596.771937, 130949.8936, 1000]
    - [expert_policy_rollouts, 4438.499485, 129813.9027, 1000]
    - [expert_policy_rollouts, 4386.935092, 126277.3836, 1000]
    - [expert_policy_rollouts, 4715.277705, 131457.3475, 1000]
    - [expert_policy_rollouts, 4710.338422, 131741.2251, 1000]
    - [expert_policy_rollouts, 4475.328624, 127382.9567, 1000]
    - [expert_policy_rollouts, 4564.392425, 129174.1607, 1000]
    - [expert_policy_rollouts, 4239.173107, 122496.8497, 1000]
    - [expert_policy_rollouts, 4559.725431, 129887.0828, 1000]
    - [expert_policy_rollouts, 4430.643557, 127921.2855, 1000]
    - [expert_policy_rollouts, 4546.42194, 129400.2218, 1000]
    - [expert_policy_rollouts, 4338.351627, 127029.7259, 1000]
    - [expert_policy_rollouts, 4547.180916, 130147.5689, 1000]
    - [expert_policy_rollouts, 4686.01603, 131776.5161, 1000]
    - [expert_policy_rollouts, 4269.014017, 125087.9214, 1000]
    - [expert_policy_rollouts, 4401.10552, 128499.0367, 1000]
    - [expert_policy_rollouts, 4451.760018, 127738.9041, 1000]
    - [expert_policy_rollouts, 4457.259455, 127088.7757, 1000]
    - [expert_policy_rollouts, 4158.123039, 123527.6377, 1000]
    - [expert_policy_rollouts, 4537.628368, 127533.5881, 1000]
    - [expert_policy_rollouts, 4385.821469, 127033.9821, 1000]
    - [expert_policy_rollouts, 4428.636578, 128309.0459, 1000]
    - [expert_policy_rollouts, 4426.368508, 128946.2906, 1000]
    - [expert_policy_rollouts, 4567.278251, 129124.9522, 1000]
    - [expert_policy_rollouts, 4564.998239, 128172.2466, 1000]
    - [expert_policy_rollouts, 4654.572562, 130974.0353, 1000]
    - [expert_policy_rollouts, 1063.799356, 31457.50665, 252]
    - [expert_policy_rollouts, 2925.405078, 83878.25521, 1000]
    - [expert_policy_rollouts, 4642.035398, 128393.548, 1000]
    - [expert_policy_rollouts, 4451.679536, 128128.6396, 1000]
    - [expert_policy_rollouts, 4328.118637, 126293.4587, 1000]
    - [expert_policy_rollouts, 4492.387946, 128279.9785, 1000]
    - [expert_policy_rollouts, 4689.797765, 131379.9954, 1000]
    - [non_expert_demos, 560.291428, 39179.56146, 1000]
    - [non_expert_demos, 851.0480317, 39674.59994, 1000]
    - [non_expert_demos, 295.8808268, 58708.31682, 1000]
    - [non_expert_demos, 841.5335258, 39455.03516, 1000]
    - [non_expert_demos, 851.8970256, 38884.68921, 1000]
    - [non_expert_demos, 852.7809493, 39607.1589, 1000]
    - [non_expert_demos, 451.744037, 61306.40703, 1000]
    - [non_expert_demos, 824.6002671, 39215.91629, 1000]
    - [non_expert_demos, 842.6573053, 39953.40526, 1000]
    - [non_expert_demos, 825.3701471, 38079.36563, 1000]
    - [non_expert_demos, 839.8825528, 38559.78493, 1000]
    - [non_expert_demos, 813.6113791, 37979.09681, 1000]
    - [non_expert_demos, 829.7060302, 38418.10566, 1000]
    - [non_expert_demos, 846.6551972, 39560.81605, 1000]
    - [non_expert_demos, 817.6618984, 39737.30312, 1000]
    - [non_expert_demos, 845.9031692, 38839.76772, 1000]
    - [non_expert_demos, 845.2692949, 39148.19942, 1000]
    - [non_expert_demos, 821.2874739, 40657.56284, 1000]
    - [non_expert_demos, 829.1927565, 38730.51746, 1000]
    - [non_expert_demos, 845.245289, 39472.21478, 1000]
    - [learner_rollouts, -530.9691285, 75236.16872, 1000]
    - [learner_rollouts, -544.4944295, 76056.2499, 1000]
    - [learner_rollouts, -586.3299346, 69766.11247, 1000]
    - [learner_rollouts, -420.7418896, 74446.67107, 1000]
    - [learner_rollouts, -543.6989079, 74419.8876, 1000]
    - [learner_rollouts, -516.6997833, 75550.3314, 1000]
    - [learner_rollouts, -526.3460221, 74681.93306, 1000]
    - [learner_rollouts, -526.0701641, 76027.70273, 1000]
    - [learner_rollouts, -590.1482899, 75054.85803, 1000]
    - [learner_rollouts, -586.9137655, 75050.41535, 1000]
    - [learner_rollouts, -520.7531407, 75458.57834, 1000]
    - [learner_rollouts, -544.296386, 74921.73118, 1000]
    - [learner_rollouts, -735.2850973, 63171.73577, 1000]
    - [learner_rollouts, -580.680158, 74683.48388, 1000]
    - [learner_rollouts, -512.8711463, 76588.2388, 1000]
    - [learner_rollouts, -564.7898366, 75536.30506, 1000]
    - [learner_rollouts, -317.6173246, 74448.82641, 1000]
    - [learner_rollouts, -483.621527, 76886.68301, 1000]
    - [learner_rollouts, -531.774263, 75666.77362, 1000]
    - [learner_rollouts, -493.8816463, 76201.37388, 1000]
    - [learner_rollouts, -783.7630656, 59234.19018, 1000]
    - [learner_rollouts, -548.2515869, 75099.92523, 1000]
    - [learner_rollouts, -478.2751707, 75005.69419, 1000]
    - [learner_rollouts, -537.329009, 75682.98888, 1000]
    - [learner_rollouts, -551.9324207, 75783.0318, 1000]
    - [learner_rollouts, -556.513521, 75619.76701, 1000]
    - [learner_rollouts, -499.7130146, 76068.70359, 1000]
    - [learner_rollouts, -547.8248398, 76052.14656, 1000]
    - [learner_rollouts, -570.8458584, 74934.29744, 1000]
    - [learner_rollouts, -500.3566922, 76121.70105, 1000]
    - [learner_rollouts, -545.9673822, 74784.88166, 1000]
    - [learner_rollouts, -509.2957339, 75365.11828, 1000]
    - [learner_rollouts, -517.1061467, 76409.43864, 1000]
    - [learner_rollouts, -514.8730315, 77356.85471, 1000]
    - [learner_rollouts, -593.0782537, 74223.62883, 1000]
    - [learner_rollouts, -478.6271316, 73557.38161, 1000]
    - [learner_rollouts, -911.821784, 72986.91203, 1000]
    - [learner_rollouts, -536.8263524, 75620.74499, 1000]
    - [learner_rollouts, -532.0968851, 74690.10173, 1000]
    - [learner_rollouts, -548.2600368, 75260.99572, 1000]
    - [learner_rollouts, -561.2282857, 75360.95262, 1000]
    - [learner_rollouts, -503.2333738, 75323.10942, 1000]
    - [learner_rollouts, -535.3058194, 75479.38642, 1000]
    - [learner_rollouts, -466.670529, 75480.9077, 1000]
    - [learner_rollouts, -529.3215266, 75684.53655, 1000]
    - [learner_rollouts, -514.4928454, 75471.45053, 1000]
    - [learner_rollouts, -583.0953945, 75142.30484, 1000]
    - [learner_rollouts, -538.6204556, 75855.88286, 1000]
    - [learner_rollouts, -522.8134462, 76230.87738, 1000]
    - [learner_rollouts, -402.3335798, 75427.93657, 1000]
    - [learner_rollouts, -536.271392, 75401.70448, 1000]
    - [learner_rollouts, -542.5091977, 74636.3408, 1000]
    - [learner_rollouts, -538.5706495, 75319.5144, 1000]
    - [learner_rollouts, -495.3826226, 75616.57927, 1000]
    - [learner_rollouts, -589.3299509, 74292.01655, 1000]
    - [learner_rollouts, -558.3725955, 74723.85232, 1000]
    - [learner_rollouts, -560.3272313, 75245.57677, 1000]
    - [learner_rollouts, -453.6227831, 75263.98184, 1000]
    - [learner_rollouts, -581.1290388, 74354.48376, 1000]
    - [learner_rollouts, -542.0159361, 76340.78625, 1000]
    - [learner_rollouts, -460.4479923, 76118.7386, 1000]
    - [learner_rollouts, -479.1624032, 76126.02717, 1000]
    - [learner_rollouts, -561.406496, 75920.02049, 1000]
    - [learner_rollouts, -460.5881862, 75877.68432, 1000]
    - [learner_rollouts, -504.9730294, 75091.32458, 1000]
    - [learner_rollouts, -528.1087338, 75911.0544, 1000]
    - [learner_rollouts, -469.4118429, 74503.35081, 1000]
    - [learner_rollouts, -545.7455352, 75249.63703, 1000]
    - [learner_rollouts, -460.1243628, 75054.00539, 1000]
    - [learner_rollouts, -540.1548812, 74197.41429, 1000]
    - [learner_rollouts, -9.543147003, 1349.265762, 17]
    - [learner_rollouts, -491.5246331, 75570.25155, 1000]
    - [learner_rollouts, -580.0369151, 75170.91835, 1000]
    - [learner_rollouts, -531.8686951, 76100.2287, 1000]
    - [learner_rollouts, -585.5934959, 74584.01948, 1000]
    - [learner_rollouts, -557.1716671, 74316.08998, 1000]
    - [learner_rollouts, -566.5585185, 74863.83981, 1000]
    - [learner_rollouts, -513.2631652, 75245.40474, 1000]
    - [learner_rollouts, -517.714527, 75623.81408, 1000]
    - [learner_rollouts, -511.5159973, 74685.84787, 1000]
wasserstein:
  w1: 1.665341089
  w2: 1.696637968
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 29011
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 41.88790135

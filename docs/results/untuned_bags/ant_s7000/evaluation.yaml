# treward evaluate --reward runs/ant_s7000/reward.yaml --policy runs/ant_s7000/policy.bin --bag bags/ant_s7000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: 16.33*hip_1 + 0.04182*torso_vz - 0.675*torso_wx - 8.172*hip_1*torso_vz - 6.841*hip_1*torso_wx + 59.02*torso_vz*torso_wx + 82.46*hip_1*torso_vz*torso_wx + 0.09062*torso_wy + 0.1578*hip_2_vel - 0.3853*hip_3_vel - 62.08*torso_wy*hip_2_vel + 16.61*torso_wy*hip_3_vel + 59.61*hip_2_vel*hip_3_vel - 219.7*torso_wy*hip_2_vel*hip_3_vel + 55.63*torso_wx^2 - 33.19*torso_vz*torso_wx^2 - 12.32*ankle_1 + 3.296*ankle_1*torso_vz - 29.64*ankle_1*torso_wx + 71.24*ankle_1*torso_vz*torso_wx - 11.36*torso_qx*hip_1_vel*ankle_2_vel - 62.18*torso_qy*hip_1_vel*ankle_2_vel - 0.8309*torso_qw*ankle_1*hip_2 - 4.437*torso_qw*hip_2*hip_3 + 1.42*torso_qw*ankle_3*hip_4 - 4.087*torso_qw*hip_4*ankle_4 - 1.346*torso_qw*ankle_1*hip_4 - 6.349*torso_qw*ankle_2*hip_4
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
  policy_file: runs/ant_s7000/policy.bin
  pooled:
    episodes: 30
    return_mean: 793.501568
    return_std: 147.9619163
    mean_x_velocity: 0.0435011534
    mean_length: 969.9666667
  std_of_seed_means: 45.59164564
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 837.3562135
        return_std: 48.47063311
        mean_x_velocity: 0.06699715125
        mean_length: 1000
        returns: [793.2857708, 950.7531682, 836.616325, 810.1362508, 869.2906528, 856.6822215, 803.5332254, 810.6359631, 867.0609671, 775.5675901]
        x_velocities: [0.04616708503, -0.001006088469, 0.08000514485, 0.06288717276, 0.1162227407, 0.1112796388, 0.05259537612, 0.0591726072, 0.1164248144, 0.02622302112]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 730.6416814
        return_std: 229.5926052
        mean_x_velocity: 0.02210709266
        mean_length: 909.9
        returns: [828.3578621, 722.4959545, 778.4469196, 805.0784553, 734.6282102, 65.78784793, 787.411862, 800.1274656, 953.2353501, 830.846887]
        x_velocities: [0.08361411609, -0.02324771006, 0.02850319372, 0.05737552994, -0.01209557532, -0.07536169836, 0.03653234986, 0.05113946859, -0.002628228491, 0.07723948063]
        lengths: [1000, 1000, 1000, 1000, 1000, 99, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 812.5068091
        return_std: 66.18326779
        mean_x_velocity: 0.0413992163
        mean_length: 1000
        returns: [749.1717228, 881.5834799, 823.6791585, 705.9939624, 790.6760568, 783.8495116, 840.5283964, 954.7953065, 777.8535618, 816.9369338]
        x_velocities: [0.0008599288784, 0.1307712896, 0.07028541042, -0.03847251686, 0.044663235, 0.03945689627, 0.08546386692, -0.0101666341, 0.02836966819, 0.06276101866]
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
  return_mean: 4083.837517
  return_std: 918.845471
expert_reference: expert_demos
expert_return: 4083.837517
return_ratio: 0.1943029234
learned_return_gap: -3771.06563
correlation:
  pearson: -0.06131554613
  pearson_without_learner: 0.8246071164
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 6984.781886, 1000]
    - [expert_policy_rollouts, 4618.571769, 7493.107914, 1000]
    - [expert_policy_rollouts, 4713.150117, 7391.562318, 1000]
    - [expert_policy_rollouts, 4584.819919, 7243.73818, 1000]
    - [expert_policy_rollouts, 3115.990905, 5723.492699, 1000]
    - [expert_policy_rollouts, 4323.493769, 7130.411339, 1000]
    - [expert_policy_rollouts, 1426.172141, 2199.000307, 344]
    - [expert_policy_rollouts, 4687.118011, 7320.261771, 1000]
    - [expert_policy_rollouts, 4526.001707, 7398.296185, 1000]
    - [expert_policy_rollouts, 4421.071121, 7155.15293, 1000]
    - [expert_policy_rollouts, 4721.75916, 7472.961931, 1000]
    - [expert_policy_rollouts, 4462.975749, 6913.416177, 1000]
    - [expert_policy_rollouts, 4487.33758, 6943.630664, 1000]
    - [expert_policy_rollouts, 4743.405292, 7437.157476, 1000]
    - [expert_policy_rollouts, 1663.398642, 2863.235673, 415]
    - [expert_policy_rollouts, 4503.060514, 7461.191545, 1000]
    - [expert_policy_rollouts, 4874.589955, 7442.886288, 1000]
    - [expert_policy_rollouts, 4596.771937, 7082.026468, 1000]
    - [expert_policy_rollouts, 4438.499485, 7393.389701, 1000]
    - [expert_policy_rollouts, 4386.935092, 7075.836036, 1000]
    - [expert_policy_rollouts, 4715.277705, 7269.97089, 1000]
    - [expert_policy_rollouts, 4710.338422, 7019.079474, 1000]
    - [expert_policy_rollouts, 4475.328624, 7256.595926, 1000]
    - [expert_policy_rollouts, 4564.392425, 7207.828725, 1000]
    - [expert_policy_rollouts, 4239.173107, 7147.158094, 1000]
    - [expert_policy_rollouts, 4559.725431, 7126.533335, 1000]
    - [expert_policy_rollouts, 4430.643557, 7381.507577, 1000]
    - [expert_policy_rollouts, 4546.42194, 6981.871091, 1000]
    - [expert_policy_rollouts, 4338.351627, 7047.940139, 1000]
    - [expert_policy_rollouts, 4547.180916, 6919.985906, 1000]
    - [expert_policy_rollouts, 4686.01603, 7764.701354, 1000]
    - [expert_policy_rollouts, 4269.014017, 6700.78796, 1000]
    - [expert_policy_rollouts, 4401.10552, 7385.618683, 1000]
    - [expert_policy_rollouts, 4451.760018, 7170.556388, 1000]
    - [expert_policy_rollouts, 4457.259455, 7043.235879, 1000]
    - [expert_policy_rollouts, 4158.123039, 7341.315758, 1000]
    - [expert_policy_rollouts, 4537.628368, 7142.731084, 1000]
    - [expert_policy_rollouts, 4385.821469, 7025.208124, 1000]
    - [expert_policy_rollouts, 4428.636578, 7129.389317, 1000]
    - [expert_policy_rollouts, 4426.368508, 7401.474191, 1000]
    - [expert_policy_rollouts, 4567.278251, 7128.130205, 1000]
    - [expert_policy_rollouts, 4564.998239, 7314.654176, 1000]
    - [expert_policy_rollouts, 4654.572562, 7506.937802, 1000]
    - [expert_policy_rollouts, 1063.799356, 1839.069423, 252]
    - [expert_policy_rollouts, 2925.405078, 6249.886108, 1000]
    - [expert_policy_rollouts, 4642.035398, 6917.597691, 1000]
    - [expert_policy_rollouts, 4451.679536, 7270.53621, 1000]
    - [expert_policy_rollouts, 4328.118637, 7180.590135, 1000]
    - [expert_policy_rollouts, 4492.387946, 7153.807836, 1000]
    - [expert_policy_rollouts, 4689.797765, 7379.27062, 1000]
    - [non_expert_demos, 700.3325244, -15659.24549, 1000]
    - [non_expert_demos, 853.1461075, 1059.898102, 1000]
    - [non_expert_demos, 827.7873625, 969.261964, 1000]
    - [non_expert_demos, 848.7559539, 967.7825027, 1000]
    - [non_expert_demos, 846.6845652, 1039.527536, 1000]
    - [non_expert_demos, 838.8960487, 1020.423111, 1000]
    - [non_expert_demos, 854.4866685, 1037.840533, 1000]
    - [non_expert_demos, 399.4626258, 4.604830863, 1000]
    - [non_expert_demos, 374.7172448, -13574.51336, 1000]
    - [non_expert_demos, 844.57603, 1091.64883, 1000]
    - [non_expert_demos, 21.22934917, -281.9189459, 57]
    - [non_expert_demos, 815.3965739, 873.9622427, 1000]
    - [non_expert_demos, 857.4533195, 1047.516973, 1000]
    - [non_expert_demos, 839.5130053, 1015.102856, 1000]
    - [non_expert_demos, 813.1294476, 582.4151349, 1000]
    - [non_expert_demos, 828.9729102, 831.4388524, 1000]
    - [non_expert_demos, 813.3577946, 999.5406987, 1000]
    - [non_expert_demos, 830.7285542, 1127.917541, 1000]
    - [non_expert_demos, 843.542146, 1087.415666, 1000]
    - [non_expert_demos, 445.6952689, -144.3850849, 1000]
    - [learner_rollouts, 927.301711, 7829.065019, 1000]
    - [learner_rollouts, 842.6974199, 11134.75661, 1000]
    - [learner_rollouts, 811.1210932, 11395.61986, 1000]
    - [learner_rollouts, 947.2425906, 5715.972573, 1000]
    - [learner_rollouts, 772.6068071, 11196.16547, 1000]
    - [learner_rollouts, 824.4844861, 11064.74498, 1000]
    - [learner_rollouts, 837.7765069, 11204.35202, 1000]
    - [learner_rollouts, 769.4184687, 11275.65016, 1000]
    - [learner_rollouts, 956.4836125, 6116.087012, 1000]
    - [learner_rollouts, 949.0926014, 6076.252163, 1000]
    - [learner_rollouts, 850.497567, 11199.86487, 1000]
    - [learner_rollouts, 744.8829388, 11360.27166, 1000]
    - [learner_rollouts, 949.1899337, 6091.250946, 1000]
    - [learner_rollouts, 837.9592832, 11204.57864, 1000]
    - [learner_rollouts, 952.4264913, 7012.608839, 1000]
    - [learner_rollouts, 846.6927483, 11043.95259, 1000]
    - [learner_rollouts, 823.2336337, 11256.39081, 1000]
    - [learner_rollouts, 804.1386716, 11150.50214, 1000]
    - [learner_rollouts, 786.8392405, 11252.15436, 1000]
    - [learner_rollouts, 816.9303974, 11081.71726, 1000]
    - [learner_rollouts, 822.0841851, 10924.52553, 1000]
    - [learner_rollouts, 771.7357471, 5443.57048, 1000]
    - [learner_rollouts, 761.8890534, 11188.68835, 1000]
    - [learner_rollouts, 763.373575, 11103.85254, 1000]
    - [learner_rollouts, 814.2274767, 11004.01458, 1000]
    - [learner_rollouts, 780.2120975, 11096.75679, 1000]
    - [learner_rollouts, 736.8584057, 11008.48127, 1000]
    - [learner_rollouts, 767.6429822, 11371.83251, 1000]
    - [learner_rollouts, 795.3824775, 10929.26873, 1000]
    - [learner_rollouts, 897.9731693, 11020.94563, 1000]
    - [learner_rollouts, 976.8753404, 7185.449108, 1000]
    - [learner_rollouts, 857.9667707, 11136.73278, 1000]
    - [learner_rollouts, 946.5743771, 6128.332029, 1000]
    - [learner_rollouts, 755.405878, 11124.09607, 1000]
    - [learner_rollouts, 791.2854318, 11265.21382, 1000]
    - [learner_rollouts, 814.856274, 11239.63393, 1000]
    - [learner_rollouts, 734.945116, 11271.34604, 1000]
    - [learner_rollouts, 777.681447, 11327.08782, 1000]
    - [learner_rollouts, 794.4614621, 11041.29319, 1000]
    - [learner_rollouts, 846.8338533, 11063.70013, 1000]
    - [learner_rollouts, 808.3780811, 11299.82914, 1000]
    - [learner_rollouts, 794.50185, 10962.58179, 1000]
    - [learner_rollouts, 879.6192084, 10788.87112, 1000]
    - [learner_rollouts, 791.9990739, 11321.36804, 1000]
    - [learner_rollouts, 779.8127031, 11106.04605, 1000]
    - [learner_rollouts, 762.2871281, 11068.86759, 1000]
    - [learner_rollouts, 779.2023544, 11428.1003, 1000]
    - [learner_rollouts, 800.5456931, 11192.52579, 1000]
    - [learner_rollouts, 777.4044565, 11163.95119, 1000]
    - [learner_rollouts, 801.1613387, 10947.8783, 1000]
    - [learner_rollouts, 847.7909329, 11034.19447, 1000]
    - [learner_rollouts, 809.0032957, 11189.1014, 1000]
    - [learner_rollouts, 813.4562605, 11396.796, 1000]
    - [learner_rollouts, 811.538946, 10926.68002, 1000]
    - [learner_rollouts, 804.6086355, 11292.93469, 1000]
    - [learner_rollouts, 868.9243143, 11120.08787, 1000]
    - [learner_rollouts, 771.852784, 11074.8973, 1000]
    - [learner_rollouts, 820.8760023, 11422.97003, 1000]
    - [learner_rollouts, 812.81445, 11080.61782, 1000]
    - [learner_rollouts, 825.4688197, 10983.04072, 1000]
    - [learner_rollouts, 783.1674854, 11335.01758, 1000]
    - [learner_rollouts, 774.4391006, 11366.79058, 1000]
    - [learner_rollouts, 752.9668963, 11249.17141, 1000]
    - [learner_rollouts, 785.4446296, 11196.00883, 1000]
    - [learner_rollouts, 792.9626398, 11095.2987, 1000]
    - [learner_rollouts, 760.5674794, 11088.90869, 1000]
    - [learner_rollouts, 796.8617663, 11145.8723, 1000]
    - [learner_rollouts, 806.670767, 11173.41117, 1000]
    - [learner_rollouts, 822.7651661, 10773.56587, 1000]
    - [learner_rollouts, 14.35758911, 194.1270523, 24]
    - [learner_rollouts, 764.5554466, 11289.86584, 1000]
    - [learner_rollouts, 727.2799348, 11273.03406, 1000]
    - [learner_rollouts, 824.048303, 11207.38963, 1000]
    - [learner_rollouts, 822.6066907, 11154.33317, 1000]
    - [learner_rollouts, 848.9843195, 11152.49777, 1000]
    - [learner_rollouts, 41.81465298, 594.3535554, 59]
    - [learner_rollouts, 823.2602701, 11137.09572, 1000]
    - [learner_rollouts, 802.1857231, 11246.28892, 1000]
    - [learner_rollouts, 799.0635084, 10908.53354, 1000]
    - [learner_rollouts, 786.5295141, 11087.87025, 1000]
wasserstein:
  w1: 1.132907202
  w2: 1.149868971
  states_per_set: 1000
  expert_states_available: 143311
  learner_states_available: 29099
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.01 x the demos' distance per episode (torso_vx+torso_vy 0.05, the demos' 4.39), below 0.80; largest gap torso_qz 6.61 spreads, beyond 2.00: it moves otherwise than the demos; next ankle_3_vel 4.13, ankle_4 3.74; demos against demos 0.10"
  largest_gap: 6.611789012
  largest_gap_state: torso_qz
  mean_gap: 1.206535716
  demos_against_demos_gap: 0.09800778361
  gap_limit: 2
  episode_length: 969.9666667
  demo_episode_length: 955.4066667
  length_ratio: 1.015239584
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: torso_vx+torso_vy
  demo_speed: 4.387838195
  speed: 0.0528478537
  progress_ratio: 0.01222771456
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [torso_qz, 6.611789012, 0.4806776761, -0.3245487581, 0.1217864685]
    - [ankle_3_vel, 4.131772269, -0.0257353816, -0.01993731303, 0.5980423311]
    - [ankle_4, 3.740052996, 1.168095062, 0.6052364498, 0.1504960845]
    - [ankle_3, 3.476394933, -0.9564010757, -0.5469104372, 0.1193461496]
    - [torso_vx, 3.191296453, 0.04550396966, 4.384684739, 1.359692161]
    - [ankle_1, 1.258214226, 0.8223844981, 0.5966350105, 0.1807775777]
    - [hip_3, 0.9436749609, 0.102912375, 0.3514504318, 0.2695256623]
    - [torso_wx, 0.9068132915, 0.04966140252, 0.007561546637, 1.152275984]
    - [hip_3_vel, 0.8328761371, 0.007852767863, -0.006010214074, 2.690970401]
    - [torso_z, 0.782038457, 0.6522983352, 0.5625223521, 0.1148831051]
    - [ankle_1_vel, 0.7010578492, -0.006587792999, 0.04059025018, 2.373738488]
    - [torso_wz, 0.6875191374, 0.1043915767, -0.02860989013, 0.9292338017]
    - [torso_qw, 0.6387718756, 0.8274754334, 0.9024393791, 0.1711965275]
    - [torso_qx, 0.5172339709, 0.04662551142, -0.01184876003, 0.1339177882]
    - [torso_vy, 0.5017504202, 0.1946034012, 0.1663242752, 0.8726024879]
    - [hip_1_vel, 0.4851493027, 0.006208799693, -0.005487187734, 1.468939439]
    - [hip_4_vel, 0.4663955066, 0.00216407036, 0.04907141299, 5.814926377]
    - [ankle_4_vel, 0.4468651992, 0.009406095277, 0.02764530555, 2.657076312]
    - [torso_qy, 0.4400306678, 0.001488543576, -0.02935498555, 0.1311296818]
    - [hip_1, 0.4272284173, 0.5231010491, 0.4776870639, 0.116814815]
    - [hip_4, 0.4156558985, 0.1941287983, 0.0925867549, 0.4238318405]
    - [torso_vz, 0.2421500183, -0.0002550478051, -0.001198882435, 1.074170433]
    - [hip_2_vel, 0.2103664674, 0.02476198581, 0.02102831153, 5.927329979]
    - [torso_wy, 0.1612613888, -0.04190652209, -0.01205586605, 1.263748955]
    - [ankle_2, 0.1578429735, -0.529274977, -0.5423955511, 0.1118604071]
    - [ankle_2_vel, 0.1352211915, -0.01583364812, -0.01962779194, 0.5135836867]
    - [hip_2, 0.0670413084, -0.03992949668, -0.05954216595, 0.4399938214]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.00 x the demos' distance per episode (torso_vx+torso_vy 0.01, the demos' 4.39), below 0.80; largest gap ankle_3 5.53 spreads, beyond 2.00: it moves otherwise than the demos; next ankle_4 3.62, ankle_1 3.39; demos against demos 0.10"
  largest_gap: 5.532371296
  largest_gap_state: ankle_3
  mean_gap: 1.123173566
  demos_against_demos_gap: 0.09800778361
  gap_limit: 2
  episode_length: 952.85
  demo_episode_length: 955.4066667
  length_ratio: 0.9973240016
  min_length_ratio: 0.8
  episodes: 20
  base_travels: true
  travel_state: torso_vx+torso_vy
  demo_speed: 4.387838195
  speed: 0.01111931734
  progress_ratio: 0.002527340703
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [ankle_3, 5.532371296, -1.207128784, -0.5469104372, 0.1193461496]
    - [ankle_4, 3.618128449, 1.149745536, 0.6052364498, 0.1504960845]
    - [ankle_1, 3.389359811, 1.208181939, 0.5966350105, 0.1807775777]
    - [torso_vx, 3.216673359, 0.01100518878, 4.384684739, 1.359692161]
    - [hip_2, 1.314222472, 0.5087636153, -0.05954216595, 0.4399938214]
    - [hip_4, 1.215902216, -0.4109990036, 0.0925867549, 0.4238318405]
    - [torso_qz, 0.8884610893, -0.2589678775, -0.3245487581, 0.1217864685]
    - [torso_vz, 0.810014877, -0.003064085195, -0.001198882435, 1.074170433]
    - [hip_1, 0.7907951243, 0.4112593731, 0.4776870639, 0.116814815]
    - [torso_vy, 0.7817021372, 0.003219506289, 0.1663242752, 0.8726024879]
    - [torso_qx, 0.7686317219, -0.1147535704, -0.01184876003, 0.1339177882]
    - [hip_4_vel, 0.7309979114, -0.005326180815, 0.04907141299, 5.814926377]
    - [hip_2_vel, 0.7233936405, 0.008998322602, 0.02102831153, 5.927329979]
    - [torso_z, 0.7101319936, 0.5879927111, 0.5625223521, 0.1148831051]
    - [torso_wz, 0.7017879884, -0.01928498114, -0.02860989013, 0.9292338017]
    - [torso_wx, 0.6920381027, -0.004153232204, 0.007561546637, 1.152275984]
    - [torso_wy, 0.6795234707, -0.001061180586, -0.01205586605, 1.263748955]
    - [hip_3, 0.5952010108, 0.5069416818, 0.3514504318, 0.2695256623]
    - [hip_3_vel, 0.5725401103, 0.008084322622, -0.006010214074, 2.690970401]
    - [ankle_4_vel, 0.5576175287, 0.01699892928, 0.02764530555, 2.657076312]
    - [hip_1_vel, 0.4484298292, 0.006358980236, -0.005487187734, 1.468939439]
    - [ankle_1_vel, 0.4009037545, 0.01991952808, 0.04059025018, 2.373738488]
    - [torso_qy, 0.3868837958, -0.07487852687, -0.02935498555, 0.1311296818]
    - [torso_qw, 0.3034803734, 0.8646471016, 0.9024393791, 0.1711965275]
    - [ankle_3_vel, 0.2045886878, -0.01985320654, -0.01993731303, 0.5980423311]
    - [ankle_2, 0.1937049079, -0.5636957314, -0.5423955511, 0.1118604071]
    - [ankle_2_vel, 0.09820063606, -0.007382510196, -0.01962779194, 0.5135836867]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
expert_policy_verdict:
  verdict: does
  summary: does what the demos do (its base covers 0.97 x the demos' distance per episode (torso_vx+torso_vy 4.54, the demos' 4.39); episodes 894 steps, the demos' 955; largest gap torso_vx 0.11 spreads)
  largest_gap: 0.1146828943
  largest_gap_state: torso_vx
  mean_gap: 0.03903046716
  demos_against_demos_gap: 0.09800778361
  gap_limit: 2
  episode_length: 893.8333333
  demo_episode_length: 955.4066667
  length_ratio: 0.9355527489
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: torso_vx+torso_vy
  demo_speed: 4.387838195
  speed: 4.544328261
  progress_ratio: 0.9689187722
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [torso_vx, 0.1146828943, 4.540547307, 4.384684739, 1.359692161]
    - [ankle_2_vel, 0.09651161119, -0.01499764309, -0.01962779194, 0.5135836867]
    - [torso_qy, 0.08575090792, -0.03939029582, -0.02935498555, 0.1311296818]
    - [ankle_3_vel, 0.08158106988, -0.01716557418, -0.01993731303, 0.5980423311]
    - [torso_qz, 0.06448616772, -0.3292982868, -0.3245487581, 0.1217864685]
    - [ankle_3, 0.06107863633, -0.5399974948, -0.5469104372, 0.1193461496]
    - [hip_1, 0.06021730769, 0.4844841531, 0.4776870639, 0.116814815]
    - [torso_qw, 0.05159473587, 0.9099063255, 0.9024393791, 0.1711965275]
    - [hip_3, 0.04598810383, 0.3637034562, 0.3514504318, 0.2695256623]
    - [ankle_4, 0.04572883389, 0.5983851017, 0.6052364498, 0.1504960845]
    - [ankle_2, 0.04242647287, -0.5380754275, -0.5423955511, 0.1118604071]
    - [torso_qx, 0.03902356052, -0.01255824621, -0.01184876003, 0.1339177882]
    - [hip_3_vel, 0.03158454081, -0.004467640091, -0.006010214074, 2.690970401]
    - [ankle_1_vel, 0.02976887302, 0.03756843349, 0.04059025018, 2.373738488]
    - [torso_z, 0.02485210581, 0.5650574722, 0.5625223521, 0.1148831051]
    - [torso_vy, 0.0231937768, 0.1858335253, 0.1663242752, 0.8726024879]
    - [torso_wz, 0.02243380297, -0.031111109, -0.02860989013, 0.9292338017]
    - [hip_4, 0.02162573842, 0.08353418397, 0.0925867549, 0.4238318405]
    - [hip_1_vel, 0.02158055628, -0.003751954042, -0.005487187734, 1.468939439]
    - [ankle_1, 0.02037500562, 0.5977625611, 0.5966350105, 0.1807775777]
    - [hip_4_vel, 0.01351971075, 0.05318104809, 0.04907141299, 5.814926377]
    - [torso_vz, 0.01351911688, -0.0002253703084, -0.001198882435, 1.074170433]
    - [torso_wx, 0.01171821275, 0.005189973966, 0.007561546637, 1.152275984]
    - [hip_2_vel, 0.009702348122, 0.02177415349, 0.02102831153, 5.927329979]
    - [torso_wy, 0.008979522038, -0.01719138125, -0.01205586605, 1.263748955]
    - [ankle_4_vel, 0.006365628915, 0.02866698424, 0.02764530555, 2.657076312]
    - [hip_2, 0.005533372123, -0.05751637875, -0.05954216595, 0.4399938214]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
wall_s: 49.57599539
evaluated_run:
  directory: runs/ant_s7000
  state: done
  completed_iterations: 75

# treward evaluate --reward runs/ant_standard_induction_trajectory_action_penalty_8_max_added_12_seed2/reward.yaml --policy runs/ant_standard_induction_trajectory_action_penalty_8_max_added_12_seed2/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -3.71*ankle_3_vel + 0.5217*ankle_4_vel - 196.4*ankle_3_vel^2 + 52.63*ankle_3_vel*ankle_4_vel - 68.66*ankle_3_vel^2*ankle_4_vel - 7.89*ankle_1 + 0.1212*torso_vz - 0.2249*torso_wx + 9.009*ankle_1*torso_vz + 2.199*ankle_1*torso_wx + 134*torso_vz*torso_wx + 375.3*ankle_1*torso_vz*torso_wx + 92.53*torso_z + 0.143*torso_z*torso_vz - 0.6865*torso_z*torso_wx + 368*torso_z*torso_vz*torso_wx - 1.441*hip_2 + 160.1*torso_vx - 8.264*hip_2*torso_vx - 12.75*torso_z*ankle_4_vel - 2.126*torso_qw*hip_2*ankle_4 + 1.866*torso_qw*hip_2*ankle_3 + 1.135*torso_qw*hip_4*ankle_4 - 2.021*hip_4*ankle_4^2 + 4.701*torso_qw*hip_2*ankle_2 + 1.907*hip_2*ankle_4^2 + 1.773*torso_qw*ankle_3*hip_4 - 3.444*torso_qw*ankle_2*hip_4 + 142.6*torso_qz*ankle_2_vel^2 - 110.5*torso_qz*torso_vz*ankle_2_vel - 4.757*torso_qw*ankle_1*hip_2 + 2.242*torso_qw*ankle_1*hip_4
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
  policy_file: runs/ant_standard_induction_trajectory_action_penalty_8_max_added_12_seed2/policy.bin
  pooled:
    episodes: 30
    return_mean: 956.8845551
    return_std: 297.6872467
    mean_x_velocity: 0.5377946331
    mean_length: 932.6
  std_of_seed_means: 77.74189875
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 974.565582
        return_std: 240.1790179
        mean_x_velocity: 0.5646012119
        mean_length: 935.1
        returns: [520.0276885, 993.5491155, 1206.556326, 552.3767934, 1075.789821, 1239.316944, 1068.067164, 868.2125429, 1099.148817, 1122.610608]
        x_velocities: [0.7136649734, 0.5839830529, 0.7608026406, 0.2778277301, 0.5549774876, 0.7141393633, 0.5777221415, 0.3026357791, 0.5677892213, 0.5924697293]
        lengths: [430, 1000, 941, 1000, 1000, 980, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 854.0693632
        return_std: 341.409635
        mean_x_velocity: 0.4970280099
        mean_length: 904.6
        returns: [857.1931748, 1102.391233, 359.7511496, 1306.826203, 1366.820495, 596.8469241, 798.58223, 1129.679337, 435.4853942, 587.1174912]
        x_velocities: [0.1858998047, 0.608526083, 0.7032902849, 0.7653890604, 0.834962604, 0.3560991551, 0.5757242134, 0.6008782803, 0.1483672173, 0.1911433958]
        lengths: [1000, 1000, 296, 1000, 1000, 1000, 750, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1042.01872
        return_std: 271.06306
        mean_x_velocity: 0.5517546775
        mean_length: 958.1
        returns: [1035.168702, 1396.374269, 908.3168622, 1268.141827, 891.185908, 1429.878764, 875.6997027, 467.5547966, 1013.785995, 1134.080376]
        x_velocities: [0.3947007935, 0.8715485793, 0.4448701583, 0.7235720103, 0.3609173782, 0.8989218079, 0.4285080194, 0.3616404217, 0.4487581151, 0.5841094916]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 581, 1000, 1000]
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
return_ratio: 0.2343795874
learned_return_gap: 50261.2905
correlation:
  pearson: 0.9762774028
  pearson_without_learner: 0.9960641986
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 97519.38378, 1000]
    - [expert_policy_rollouts, 4618.571769, 98768.21572, 1000]
    - [expert_policy_rollouts, 4713.150117, 100377.1627, 1000]
    - [expert_policy_rollouts, 4584.819919, 97106.21439, 1000]
    - [expert_policy_rollouts, 3115.990905, 71877.05318, 1000]
    - [expert_policy_rollouts, 4323.493769, 94990.58566, 1000]
    - [expert_policy_rollouts, 1426.172141, 31217.31085, 344]
    - [expert_policy_rollouts, 4687.118011, 98704.3736, 1000]
    - [expert_policy_rollouts, 4526.001707, 97633.40879, 1000]
    - [expert_policy_rollouts, 4421.071121, 96897.16431, 1000]
    - [expert_policy_rollouts, 4721.75916, 100088.6093, 1000]
    - [expert_policy_rollouts, 4462.975749, 96757.2798, 1000]
    - [expert_policy_rollouts, 4487.33758, 96535.06717, 1000]
    - [expert_policy_rollouts, 4743.405292, 100244.4447, 1000]
    - [expert_policy_rollouts, 1663.398642, 37434.38016, 415]
    - [expert_policy_rollouts, 4503.060514, 96373.4167, 1000]
    - [expert_policy_rollouts, 4874.589955, 102870.916, 1000]
    - [expert_policy_rollouts, 4596.771937, 98901.31141, 1000]
    - [expert_policy_rollouts, 4438.499485, 97928.83202, 1000]
    - [expert_policy_rollouts, 4386.935092, 95329.50884, 1000]
    - [expert_policy_rollouts, 4715.277705, 99943.85367, 1000]
    - [expert_policy_rollouts, 4710.338422, 99906.63168, 1000]
    - [expert_policy_rollouts, 4475.328624, 96381.72862, 1000]
    - [expert_policy_rollouts, 4564.392425, 97694.84675, 1000]
    - [expert_policy_rollouts, 4239.173107, 91875.06245, 1000]
    - [expert_policy_rollouts, 4559.725431, 98267.01906, 1000]
    - [expert_policy_rollouts, 4430.643557, 96398.23224, 1000]
    - [expert_policy_rollouts, 4546.42194, 97527.35424, 1000]
    - [expert_policy_rollouts, 4338.351627, 95274.83068, 1000]
    - [expert_policy_rollouts, 4547.180916, 98325.24435, 1000]
    - [expert_policy_rollouts, 4686.01603, 100157.6773, 1000]
    - [expert_policy_rollouts, 4269.014017, 93523.0371, 1000]
    - [expert_policy_rollouts, 4401.10552, 96478.69254, 1000]
    - [expert_policy_rollouts, 4451.760018, 96117.57165, 1000]
    - [expert_policy_rollouts, 4457.259455, 95686.28807, 1000]
    - [expert_policy_rollouts, 4158.123039, 92687.49366, 1000]
    - [expert_policy_rollouts, 4537.628368, 96958.23121, 1000]
    - [expert_policy_rollouts, 4385.821469, 95642.19109, 1000]
    - [expert_policy_rollouts, 4428.636578, 96839.36794, 1000]
    - [expert_policy_rollouts, 4426.368508, 96620.80122, 1000]
    - [expert_policy_rollouts, 4567.278251, 97961.03216, 1000]
    - [expert_policy_rollouts, 4564.998239, 97360.43313, 1000]
    - [expert_policy_rollouts, 4654.572562, 99411.24586, 1000]
    - [expert_policy_rollouts, 1063.799356, 23394.53153, 252]
    - [expert_policy_rollouts, 2925.405078, 61548.62628, 1000]
    - [expert_policy_rollouts, 4642.035398, 97804.61268, 1000]
    - [expert_policy_rollouts, 4451.679536, 96545.26971, 1000]
    - [expert_policy_rollouts, 4328.118637, 94710.46862, 1000]
    - [expert_policy_rollouts, 4492.387946, 96907.40111, 1000]
    - [expert_policy_rollouts, 4689.797765, 99626.17063, 1000]
    - [non_expert_demos, 560.291428, 30221.92996, 1000]
    - [non_expert_demos, 851.0480317, 29707.12329, 1000]
    - [non_expert_demos, 295.8808268, 30734.13845, 1000]
    - [non_expert_demos, 841.5335258, 29651.75223, 1000]
    - [non_expert_demos, 851.8970256, 29831.47619, 1000]
    - [non_expert_demos, 852.7809493, 29759.6702, 1000]
    - [non_expert_demos, 451.744037, 30588.71689, 1000]
    - [non_expert_demos, 824.6002671, 30084.92764, 1000]
    - [non_expert_demos, 842.6573053, 29864.50051, 1000]
    - [non_expert_demos, 825.3701471, 29930.32579, 1000]
    - [non_expert_demos, 839.8825528, 30012.73009, 1000]
    - [non_expert_demos, 813.6113791, 29878.77454, 1000]
    - [non_expert_demos, 829.7060302, 29813.39939, 1000]
    - [non_expert_demos, 846.6551972, 29662.17939, 1000]
    - [non_expert_demos, 817.6618984, 29976.57112, 1000]
    - [non_expert_demos, 845.9031692, 30002.33227, 1000]
    - [non_expert_demos, 845.2692949, 29585.30241, 1000]
    - [non_expert_demos, 821.2874739, 29658.42804, 1000]
    - [non_expert_demos, 829.1927565, 29683.46189, 1000]
    - [non_expert_demos, 845.245289, 29680.20502, 1000]
    - [learner_rollouts, 923.1745527, 42666.18911, 1000]
    - [learner_rollouts, 950.706207, 44191.86706, 1000]
    - [learner_rollouts, 506.5104796, 18617.44904, 354]
    - [learner_rollouts, 575.5011217, 24837.51336, 1000]
    - [learner_rollouts, 980.138921, 31628.75989, 1000]
    - [learner_rollouts, 1147.676831, 32538.20784, 1000]
    - [learner_rollouts, 371.8853087, 15552.22385, 303]
    - [learner_rollouts, 360.4305833, 16211.9173, 1000]
    - [learner_rollouts, 770.5291154, 34312.45175, 753]
    - [learner_rollouts, 1200.551259, 49130.6665, 1000]
    - [learner_rollouts, 967.2409882, 23988.17061, 1000]
    - [learner_rollouts, 1186.614269, 48687.98239, 1000]
    - [learner_rollouts, 1228.293378, 50371.21418, 1000]
    - [learner_rollouts, 1011.456047, 37738.51285, 1000]
    - [learner_rollouts, 1256.3567, 50159.39958, 1000]
    - [learner_rollouts, 1077.260067, 39166.85162, 1000]
    - [learner_rollouts, 533.3571243, 24777.18459, 1000]
    - [learner_rollouts, 1300.345519, 51125.56634, 1000]
    - [learner_rollouts, 426.2439307, 17599.05634, 359]
    - [learner_rollouts, 621.9258522, 19780.40936, 1000]
    - [learner_rollouts, 1078.530012, 46442.13795, 1000]
    - [learner_rollouts, 575.9114765, 35082.91402, 1000]
    - [learner_rollouts, 1233.527254, 50543.24717, 1000]
    - [learner_rollouts, 1287.623123, 50655.68501, 1000]
    - [learner_rollouts, 1348.852241, 52582.30025, 1000]
    - [learner_rollouts, 160.4865628, 7453.890738, 143]
    - [learner_rollouts, 644.3184403, 15636.6777, 1000]
    - [learner_rollouts, 433.9757936, 17859.67563, 1000]
    - [learner_rollouts, 651.119977, 37987.91632, 1000]
    - [learner_rollouts, 48.5420138, 2363.323067, 40]
    - [learner_rollouts, 1045.986111, 38105.29697, 1000]
    - [learner_rollouts, 803.2102865, 41634.37865, 1000]
    - [learner_rollouts, 876.6810938, 33130.58204, 1000]
    - [learner_rollouts, 1429.806034, 52235.49756, 1000]
    - [learner_rollouts, 1235.181971, 48809.43717, 1000]
    - [learner_rollouts, 745.1359288, 43014.57176, 928]
    - [learner_rollouts, 455.7674125, 33289.79588, 1000]
    - [learner_rollouts, 846.9229226, 27635.79928, 1000]
    - [learner_rollouts, 982.3815127, 37699.68319, 739]
    - [learner_rollouts, 459.4701145, 18721.92843, 384]
    - [learner_rollouts, 861.4262354, 26706.104, 1000]
    - [learner_rollouts, 819.3159991, 41451.71266, 1000]
    - [learner_rollouts, 846.6357707, 32712.04275, 1000]
    - [learner_rollouts, 654.6641178, 17899.58111, 1000]
    - [learner_rollouts, 728.8866768, 29853.56374, 588]
    - [learner_rollouts, 1246.944789, 49483.32116, 1000]
    - [learner_rollouts, 398.5666647, 17994.12716, 385]
    - [learner_rollouts, 985.5437661, 38081.60482, 1000]
    - [learner_rollouts, 1213.318433, 50502.10639, 1000]
    - [learner_rollouts, 1181.21809, 48838.53666, 1000]
    - [learner_rollouts, 1282.026398, 50962.14918, 1000]
    - [learner_rollouts, 1280.533599, 50276.00731, 1000]
    - [learner_rollouts, 1278.199264, 50694.43139, 1000]
    - [learner_rollouts, 786.0738005, 31270.7184, 643]
    - [learner_rollouts, 412.0476093, 18669.10572, 398]
    - [learner_rollouts, 1130.494789, 48545.01386, 1000]
    - [learner_rollouts, 979.6359323, 19793.20045, 1000]
    - [learner_rollouts, 953.4186697, 35079.7848, 1000]
    - [learner_rollouts, 769.3356352, 27884.83499, 1000]
    - [learner_rollouts, 745.0773395, 37071.35698, 1000]
    - [learner_rollouts, 599.0623852, 14453.36716, 1000]
    - [learner_rollouts, 1001.406462, 39186.41444, 782]
    - [learner_rollouts, 496.7829899, 20792.24406, 413]
    - [learner_rollouts, 630.6742798, 25236.38848, 1000]
    - [learner_rollouts, 1251.385052, 51501.08015, 1000]
    - [learner_rollouts, 89.55565853, 4773.502704, 92]
    - [learner_rollouts, 1073.873955, 46229.82187, 981]
    - [learner_rollouts, 895.5126748, 41141.88021, 1000]
    - [learner_rollouts, 654.8173634, 25715.26992, 1000]
    - [learner_rollouts, 463.5766993, 17560.7578, 1000]
    - [learner_rollouts, 597.8573841, 24250.69192, 1000]
    - [learner_rollouts, 1261.808123, 50257.89701, 1000]
    - [learner_rollouts, 38.39712455, 2134.473644, 45]
    - [learner_rollouts, 1081.376345, 45666.26899, 1000]
    - [learner_rollouts, 1271.771098, 50165.32005, 1000]
    - [learner_rollouts, 649.4185287, 39631.84043, 1000]
    - [learner_rollouts, 938.8349629, 39363.53487, 1000]
    - [learner_rollouts, 1083.648371, 43591.93605, 869]
    - [learner_rollouts, 955.7925355, 40655.45701, 1000]
    - [learner_rollouts, 590.7682563, 31349.90997, 727]
wasserstein:
  w1: 1.210141311
  w2: 1.250052297
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 27978
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 42.24540402

# treward evaluate --reward runs/ant_standard_induction_trajectory_action_penalty_8/reward.yaml --policy runs/ant_standard_induction_trajectory_action_penalty_8/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -5.665*ankle_3_vel + 0.6028*ankle_4_vel - 152.4*ankle_3_vel^2 + 97.43*ankle_3_vel*ankle_4_vel - 66.2*ankle_3_vel^2*ankle_4_vel - 10.38*ankle_1 + 0.0901*torso_vz + 0.1135*torso_wx + 3.87*ankle_1*torso_vz - 12.76*ankle_1*torso_wx + 105.3*torso_vz*torso_wx + 218.7*ankle_1*torso_vz*torso_wx + 79.19*torso_z + 0.02996*torso_z*torso_vz - 0.2833*torso_z*torso_wx + 260.8*torso_z*torso_vz*torso_wx - 1.391*hip_2 + 153.5*torso_vx - 8.826*hip_2*torso_vx - 11.54*torso_z*ankle_4_vel + 166.8*torso_qz*ankle_2_vel^2 - 418.4*ankle_4*ankle_2_vel^2 - 6.558*torso_qw*hip_2*ankle_4 + 0.1003*torso_qw*hip_4*ankle_4 - 0.6362*hip_4*ankle_4^2 - 5.906*torso_qw*ankle_3*hip_4 - 4.792*torso_qw*ankle_2*hip_4 + 1.143*hip_2*ankle_4^2
reward_parameters: 28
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
  policy_file: runs/ant_standard_induction_trajectory_action_penalty_8/policy.bin
  pooled:
    episodes: 5
    return_mean: 1768.063104
    return_std: 120.687807
    mean_x_velocity: 1.300012652
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 1768.063104
        return_std: 120.687807
        mean_x_velocity: 1.300012652
        mean_length: 1000
        returns: [1793.157181, 1535.074279, 1869.418571, 1789.980004, 1852.685487]
        x_velocities: [1.323364354, 1.025895023, 1.425830695, 1.330827471, 1.394145716]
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
return_ratio: 0.4330699023
learned_return_gap: 30425.25317
correlation:
  pearson: 0.9729594962
  pearson_without_learner: 0.995793843
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 90062.68335, 1000]
    - [expert_policy_rollouts, 4069.085201, 82838.52112, 1000]
    - [expert_policy_rollouts, 4466.268593, 86446.88267, 1000]
    - [expert_policy_rollouts, 4616.9704, 90639.12956, 1000]
    - [expert_policy_rollouts, 4462.268195, 86644.36163, 1000]
    - [expert_policy_rollouts, 4257.440553, 84997.01519, 1000]
    - [expert_policy_rollouts, 4619.037987, 89713.65727, 1000]
    - [expert_policy_rollouts, 4612.49619, 89600.69994, 1000]
    - [expert_policy_rollouts, 4530.145487, 88532.03294, 1000]
    - [expert_policy_rollouts, 4289.379547, 85204.83302, 1000]
    - [expert_policy_rollouts, 4484.455314, 87611.4779, 1000]
    - [expert_policy_rollouts, 4718.360772, 90647.81173, 1000]
    - [expert_policy_rollouts, 1652.869029, 33446.55329, 1000]
    - [expert_policy_rollouts, 4364.07619, 86575.03563, 1000]
    - [expert_policy_rollouts, 4312.233515, 86508.50508, 1000]
    - [expert_policy_rollouts, 4344.440161, 86078.5822, 1000]
    - [expert_policy_rollouts, 4411.372583, 87111.49837, 1000]
    - [expert_policy_rollouts, 4643.455105, 89845.13839, 1000]
    - [expert_policy_rollouts, 4459.851667, 87703.8678, 1000]
    - [expert_policy_rollouts, 4601.949527, 88022.79797, 1000]
    - [expert_policy_rollouts, 4441.343103, 85623.0254, 1000]
    - [expert_policy_rollouts, 1277.101644, 24153.11003, 1000]
    - [expert_policy_rollouts, 4156.022265, 83851.11567, 1000]
    - [expert_policy_rollouts, 3389.34695, 65416.8721, 1000]
    - [expert_policy_rollouts, 4432.937146, 87197.48482, 1000]
    - [expert_policy_rollouts, 4652.391334, 89254.64203, 1000]
    - [expert_policy_rollouts, 1010.821529, 20219.99777, 1000]
    - [expert_policy_rollouts, 4433.250959, 86704.52843, 1000]
    - [expert_policy_rollouts, 4094.084297, 82490.51896, 1000]
    - [expert_policy_rollouts, 444.3483421, 25220.86057, 1000]
    - [expert_policy_rollouts, 4540.199873, 88650.60547, 1000]
    - [expert_policy_rollouts, 4416.78171, 86016.90084, 1000]
    - [expert_policy_rollouts, 4461.865316, 87773.06717, 1000]
    - [expert_policy_rollouts, 4540.590248, 88403.27428, 1000]
    - [expert_policy_rollouts, 4449.174856, 87874.00355, 1000]
    - [expert_policy_rollouts, 4448.870466, 87394.83557, 1000]
    - [expert_policy_rollouts, 4274.71491, 85002.0349, 1000]
    - [expert_policy_rollouts, 4430.16955, 87333.0357, 1000]
    - [expert_policy_rollouts, 4200.811188, 83612.55865, 1000]
    - [expert_policy_rollouts, 4451.323994, 87689.29114, 1000]
    - [expert_policy_rollouts, 4276.818287, 85723.41311, 1000]
    - [expert_policy_rollouts, 4401.359936, 86244.91203, 1000]
    - [expert_policy_rollouts, 4199.009764, 83901.92101, 1000]
    - [expert_policy_rollouts, 4623.23815, 89244.02203, 1000]
    - [expert_policy_rollouts, 4536.825867, 88329.3917, 1000]
    - [expert_policy_rollouts, 4462.352222, 87120.06953, 1000]
    - [expert_policy_rollouts, 4524.842645, 87188.22136, 1000]
    - [expert_policy_rollouts, 4264.799302, 84247.36604, 1000]
    - [expert_policy_rollouts, 2949.879662, 56936.64362, 1000]
    - [expert_policy_rollouts, 4414.216822, 87113.44123, 1000]
    - [non_expert_demos, 560.291428, 25207.08401, 1000]
    - [non_expert_demos, 851.0480317, 22196.91792, 1000]
    - [non_expert_demos, 295.8808268, 25286.3955, 1000]
    - [non_expert_demos, 841.5335258, 22137.86037, 1000]
    - [non_expert_demos, 851.8970256, 22308.07228, 1000]
    - [non_expert_demos, 852.7809493, 22279.13654, 1000]
    - [non_expert_demos, 451.744037, 25969.6441, 1000]
    - [non_expert_demos, 824.6002671, 22468.3838, 1000]
    - [non_expert_demos, 842.6573053, 22222.49425, 1000]
    - [non_expert_demos, 825.3701471, 22464.29106, 1000]
    - [non_expert_demos, 839.8825528, 22578.50406, 1000]
    - [non_expert_demos, 813.6113791, 22375.64374, 1000]
    - [non_expert_demos, 829.7060302, 22374.47239, 1000]
    - [non_expert_demos, 846.6551972, 22197.0696, 1000]
    - [non_expert_demos, 817.6618984, 22202.58342, 1000]
    - [non_expert_demos, 845.9031692, 22540.50841, 1000]
    - [non_expert_demos, 845.2692949, 21965.26379, 1000]
    - [non_expert_demos, 821.2874739, 21982.25014, 1000]
    - [non_expert_demos, 829.1927565, 22225.4608, 1000]
    - [non_expert_demos, 845.245289, 22293.46796, 1000]
    - [learner_rollouts, 1926.505797, 54417.63858, 1000]
    - [learner_rollouts, 687.2662331, 15422.3593, 1000]
    - [learner_rollouts, 1963.258112, 55286.09729, 1000]
    - [learner_rollouts, 793.9761852, 27125.00793, 1000]
    - [learner_rollouts, 1931.650734, 54171.88021, 1000]
    - [learner_rollouts, 1875.700711, 53428.64567, 1000]
    - [learner_rollouts, 1921.224826, 55322.58569, 1000]
    - [learner_rollouts, 1535.629851, 40794.19854, 1000]
    - [learner_rollouts, 677.7290222, 12111.34326, 1000]
    - [learner_rollouts, 1983.251949, 54254.61074, 1000]
    - [learner_rollouts, 1819.427502, 52620.05956, 1000]
    - [learner_rollouts, 1971.176619, 53915.89378, 1000]
    - [learner_rollouts, 1957.875796, 54030.26916, 1000]
    - [learner_rollouts, 517.6612944, 14751.87898, 1000]
    - [learner_rollouts, 1939.99867, 54102.00339, 1000]
    - [learner_rollouts, 1858.383513, 52946.77149, 1000]
    - [learner_rollouts, 1248.390654, 30661.48908, 1000]
    - [learner_rollouts, 1622.787063, 48108.47413, 1000]
    - [learner_rollouts, 1948.870834, 53712.22305, 1000]
    - [learner_rollouts, 2027.531538, 55568.54855, 1000]
    - [learner_rollouts, 1457.748043, 43718.40577, 1000]
    - [learner_rollouts, 1902.522872, 53931.58888, 1000]
    - [learner_rollouts, 506.8836032, 12344.37205, 1000]
    - [learner_rollouts, 1834.228736, 53212.35021, 1000]
    - [learner_rollouts, 1491.961557, 39674.02446, 1000]
    - [learner_rollouts, 779.1345153, 13060.50149, 1000]
    - [learner_rollouts, 1265.153265, 33937.20922, 1000]
    - [learner_rollouts, 808.6009026, 17045.58468, 1000]
    - [learner_rollouts, 1885.215655, 52890.13676, 1000]
    - [learner_rollouts, 1980.263543, 54370.51182, 1000]
    - [learner_rollouts, 1813.724191, 52383.37028, 1000]
    - [learner_rollouts, 876.8238188, 19876.00797, 1000]
    - [learner_rollouts, 1929.02335, 53549.71758, 1000]
    - [learner_rollouts, 728.9435801, 15443.63822, 1000]
    - [learner_rollouts, 1919.347013, 53424.13478, 1000]
    - [learner_rollouts, 1027.635819, 30326.07527, 1000]
    - [learner_rollouts, 1452.219231, 37642.57144, 1000]
    - [learner_rollouts, 844.6727807, 23268.82228, 1000]
    - [learner_rollouts, 641.8318626, 17556.06439, 1000]
    - [learner_rollouts, 1841.145951, 52075.85011, 1000]
    - [learner_rollouts, 1274.257745, 36571.38517, 1000]
    - [learner_rollouts, 1252.461994, 40040.48259, 1000]
    - [learner_rollouts, 1096.891362, 28805.83033, 1000]
    - [learner_rollouts, 1563.489376, 49389.18537, 1000]
    - [learner_rollouts, 943.6198198, 25270.73781, 1000]
    - [learner_rollouts, 1972.827498, 54346.33812, 1000]
    - [learner_rollouts, 2023.710766, 55791.33004, 1000]
    - [learner_rollouts, 1780.749853, 50401.42669, 1000]
    - [learner_rollouts, 1956.016426, 53818.49238, 1000]
    - [learner_rollouts, 1772.503508, 51128.0027, 1000]
    - [learner_rollouts, 700.6598059, 16951.95221, 1000]
    - [learner_rollouts, 2027.669428, 56991.34497, 1000]
    - [learner_rollouts, 1839.84871, 52978.54736, 1000]
    - [learner_rollouts, 1881.003857, 53258.36535, 1000]
    - [learner_rollouts, 811.8473446, 21468.60307, 1000]
    - [learner_rollouts, 2129.396752, 56931.22463, 1000]
    - [learner_rollouts, 236.9807673, 21485.98841, 1000]
    - [learner_rollouts, 2008.943986, 54484.76229, 1000]
    - [learner_rollouts, 1380.172033, 36081.80881, 1000]
    - [learner_rollouts, 1976.793192, 54877.94241, 1000]
    - [learner_rollouts, 1439.325812, 38338.74285, 1000]
    - [learner_rollouts, 1645.91523, 47754.06441, 1000]
    - [learner_rollouts, 1391.64046, 38138.24622, 1000]
    - [learner_rollouts, 921.0575569, 18096.71444, 1000]
    - [learner_rollouts, 1854.453433, 53496.05834, 1000]
    - [learner_rollouts, 1464.238793, 44878.03518, 1000]
    - [learner_rollouts, 1859.283067, 53428.14147, 1000]
    - [learner_rollouts, 1744.133266, 50334.72701, 1000]
    - [learner_rollouts, 1955.056006, 53487.8029, 1000]
    - [learner_rollouts, 1705.587313, 48351.17326, 1000]
    - [learner_rollouts, 1485.992151, 41826.2678, 1000]
    - [learner_rollouts, 1393.087955, 36385.8355, 1000]
    - [learner_rollouts, 1778.209395, 50258.60573, 1000]
    - [learner_rollouts, 2002.8633, 55770.91811, 1000]
    - [learner_rollouts, 1884.988257, 52921.95311, 1000]
    - [learner_rollouts, 1834.6074, 52542.22639, 1000]
    - [learner_rollouts, 1092.086176, 26305.45988, 1000]
    - [learner_rollouts, 1875.157895, 52923.90526, 1000]
    - [learner_rollouts, 1900.807343, 52917.20149, 1000]
    - [learner_rollouts, 1352.245992, 35167.42596, 1000]
wasserstein:
  w1: 1.310411152
  w2: 1.342443476
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 29.81243813

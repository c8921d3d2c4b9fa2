# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 0
expression: 0.04285*foot_joint + 3.61*rootx_vel + 0.0769*leg_joint_vel + 0.1056*foot_joint*rootx_vel - 1.099*foot_joint*leg_joint_vel + 0.8212*rootx_vel*leg_joint_vel - 6.596*foot_joint*rootx_vel*leg_joint_vel - 0.1143*rooty_vel - 1.647*foot_joint*rooty_vel + 0.05641*rootx_vel*rooty_vel - 8.46*foot_joint*rootx_vel*rooty_vel - 0.8568*foot_left_joint - 3.968*foot_left_joint*rootx_vel + 10.03*rootx_vel^2 - 13.87*foot_left_joint*rootx_vel^2 + 21.41*rootx_vel^3
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.4620735852812805, -19.626032792570101, -4.7337257641953894, -4.4682325976445805, -2.3598324239603277, -4.6045351257612603, -4.5437829596367418, -2.4384931638201834, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: foot_joint
    weight: 0.042854391186723323
    index: [4]
    power: [1]
  - expr: rootx_vel
    weight: 3.6100911207048751
    index: [8]
    power: [1]
  - expr: leg_joint_vel
    weight: 0.076900693545168514
    index: [12]
    power: [1]
  - expr: foot_joint*rootx_vel
    weight: 0.10562096634026363
    index: [4, 8]
    power: [1, 1]
  - expr: foot_joint*leg_joint_vel
    weight: -1.0989967362619866
    index: [4, 12]
    power: [1, 1]
  - expr: rootx_vel*leg_joint_vel
    weight: 0.82124286228163679
    index: [8, 12]
    power: [1, 1]
  - expr: foot_joint*rootx_vel*leg_joint_vel
    weight: -6.5960922037905148
    index: [4, 8, 12]
    power: [1, 1, 1]
  - expr: rooty_vel
    weight: -0.11433731433308501
    index: [10]
    power: [1]
  - expr: foot_joint*rooty_vel
    weight: -1.6467716244521473
    index: [4, 10]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: 0.0564083851242363
    index: [8, 10]
    power: [1, 1]
  - expr: foot_joint*rootx_vel*rooty_vel
    weight: -8.4597606089745465
    index: [4, 8, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -0.85678971013909599
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -3.968281784228108
    index: [7, 8]
    power: [1, 1]
  - expr: rootx_vel^2
    weight: 10.034003162557086
    index: [8]
    power: [2]
  - expr: foot_left_joint*rootx_vel^2
    weight: -13.872342139029326
    index: [7, 8]
    power: [1, 2]
  - expr: rootx_vel^3
    weight: 21.407790755815061
    index: [8]
    power: [3]
selection:
  scores: [24.703839854671546, 468.21176837655202, 100.28511447088825, 4.8843955555226515, 363.03615156633907, 417.17428096376352, 592.9502820439385, 256.8042824780477, 371.19310712084683, 35.693720843915862, 566.24299001177792, 259.49131250738111, 520.18678899934514, 409.5288693152894, 511.1791972451951, 448.87949632276764]
  expert_feature_expectations: [55.191743537064113, 186.68400732805242, -6.5572240439555296, 2.0783700023295313, -40.051009202295468, 10.106597261676086, -9.2109583059563764, -28.048388204621229, -41.394609585121636, 5.8096175025469634, -8.9432463484558795, -198.98484342788927, -49.905840271272346, 42.310606568735793, -12.946856474946049, 10.072789003430334]
  expert_mean_length: 1000
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 1139
  mode: proposed
  feature_scale: [0.31084205159854039, 0.10850252758607555, 0.32286803433771882, 0.059894881462271315, 0.097091309459176864, 0.061252430052828773, 0.020865897068829079, 0.29131066305906073, 0.085450246263832116, 0.058288979934963243, 0.018683190164311698, 0.32331123120390742, 0.059028343925364449, 0.030530531245603506, 0.016337694475512539, 0.01055263185140818]
  selection_frequency: [0.81000000000000005, 0.97999999999999998, 0.79000000000000004, 0.78000000000000003, 0.68000000000000005, 0.72999999999999998, 0.68000000000000005, 0.54000000000000004, 0.40000000000000002, 0.46999999999999997, 0.38, 0.46000000000000002, 0.37, 0.29999999999999999, 0.089999999999999997, 0.029999999999999999]

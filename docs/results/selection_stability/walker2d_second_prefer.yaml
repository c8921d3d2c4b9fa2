# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 0
expression: 5.513*rootx_vel + 0.06545*foot_joint + 0.1174*leg_joint_vel + 0.1613*foot_joint*rootx_vel + 1.254*rootx_vel*leg_joint_vel - 1.678*foot_joint*leg_joint_vel - 10.07*foot_joint*rootx_vel*leg_joint_vel - 0.1746*rooty_vel - 0.1943*thigh_left_joint_vel + 0.08615*rootx_vel*rooty_vel - 1.309*foot_left_joint - 2.515*foot_joint*rooty_vel - 0.0498*foot_joint_vel - 12.92*foot_joint*rootx_vel*rooty_vel + 0.4439*rootz_vel - 6.06*foot_left_joint*rootx_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.4620735852812805, -19.626032792570101, -4.7337257641953894, -4.4682325976445805, -2.3598324239603277, -4.6045351257612603, -4.5437829596367418, -2.4384931638201834, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootx_vel
    weight: 5.5133995210231559
    index: [8]
    power: [1]
  - expr: foot_joint
    weight: 0.065448037720578819
    index: [4]
    power: [1]
  - expr: leg_joint_vel
    weight: 0.11744419539069616
    index: [12]
    power: [1]
  - expr: foot_joint*rootx_vel
    weight: 0.1613063398567933
    index: [4, 8]
    power: [1, 1]
  - expr: rootx_vel*leg_joint_vel
    weight: 1.2542176505127092
    index: [8, 12]
    power: [1, 1]
  - expr: foot_joint*leg_joint_vel
    weight: -1.6784086264641931
    index: [4, 12]
    power: [1, 1]
  - expr: foot_joint*rootx_vel*leg_joint_vel
    weight: -10.073676918687447
    index: [4, 8, 12]
    power: [1, 1, 1]
  - expr: rooty_vel
    weight: -0.17461811156612053
    index: [10]
    power: [1]
  - expr: thigh_left_joint_vel
    weight: -0.19427133297145857
    index: [14]
    power: [1]
  - expr: rootx_vel*rooty_vel
    weight: 0.086147953923370935
    index: [8, 10]
    power: [1, 1]
  - expr: foot_left_joint
    weight: -1.3085054696835816
    index: [7]
    power: [1]
  - expr: foot_joint*rooty_vel
    weight: -2.5149808084944532
    index: [4, 10]
    power: [1, 1]
  - expr: foot_joint_vel
    weight: -0.049803811067259257
    index: [13]
    power: [1]
  - expr: foot_joint*rootx_vel*rooty_vel
    weight: -12.919906597920969
    index: [4, 8, 10]
    power: [1, 1, 1]
  - expr: rootz_vel
    weight: 0.44391942493303899
    index: [9]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -6.0604350851333404
    index: [7, 8]
    power: [1, 1]
selection:
  scores: [468.21176837655076, 24.703839854671521, 100.2851144708881, 4.884395555522647, 417.17428096376193, 363.03615156633856, 592.95028204393668, 256.80428247804736, 445.68322127204181, 35.693720843915848, 259.49131250738026, 371.19310712084547, 118.70643059276509, 566.24299001177553, 268.94050208439, 520.18678899934298]
  expert_feature_expectations: [186.68400732805245, 55.19174353706412, -6.5572240439555296, 2.0783700023295313, 10.106597261676084, -40.051009202295468, -9.2109583059563764, -28.048388204621229, -72.351642595533207, 5.8096175025469634, -198.98484342788925, -41.394609585121643, -14.414348831805922, -8.9432463484558777, -0.30414746550135108, -49.905840271272346]
  expert_mean_length: 1000
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 1139
  mode: proposed
  feature_scale: [0.10850252758607555, 0.31084205159854039, 0.32286803433771882, 0.059894881462271315, 0.061252430052828773, 0.097091309459176864, 0.020865897068829079, 0.29131066305906073, 0.34423677823470822, 0.058288979934963243, 0.32331123120390742, 0.085450246263832116, 0.40832782023821607, 0.018683190164311698, 0.079130908729091065, 0.059028343925364449]
  selection_frequency: [0.97999999999999998, 0.81000000000000005, 0.79000000000000004, 0.78000000000000003, 0.72999999999999998, 0.68000000000000005, 0.68000000000000005, 0.54000000000000004, 0.46999999999999997, 0.46999999999999997, 0.46000000000000002, 0.40000000000000002, 0.40000000000000002, 0.38, 0.38, 0.37]

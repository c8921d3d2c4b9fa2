# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 0
expression: 1.328*rootz + 1.713*rootx_vel + 0.08334*foot_left_joint_vel + 3.441*rootz*rootx_vel + 0.1922*rootz*foot_left_joint_vel + 0.513*rootx_vel*foot_left_joint_vel + 0.9363*rootz*rootx_vel*foot_left_joint_vel - 0.3649*foot_left_joint - 0.8363*rootz*foot_left_joint - 1.811*foot_left_joint*rootx_vel - 3.77*rootz*foot_left_joint*rootx_vel + 4.47*rootx_vel^2 - 6.268*foot_left_joint*rootx_vel^2 + 1.508*rootx_vel^2*foot_left_joint_vel + 9.539*rootz*rootx_vel^2 + 9.348*rootx_vel^3
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4285290880280637, 25.23971017083629, 4.6461500568457854, 4.3475412775998743, 2.4053982733261838, 4.6321098075376277, 4.4831594842373228, 2.488225555760573, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.4285290880280637, -25.23971017083629, -4.6461500568457854, -4.3475412775998743, -2.4053982733261838, -4.6321098075376277, -4.4831594842373228, -2.488225555760573, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.4285290880280637, 25.23971017083629, 4.6461500568457854, 4.3475412775998743, 2.4053982733261838, 4.6321098075376277, 4.4831594842373228, 2.488225555760573, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootz
    weight: 1.3279536130300769
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 1.7132693132146521
    index: [8]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 0.083340327478563445
    index: [16]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 3.440757558618206
    index: [0, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 0.19217776421219349
    index: [0, 16]
    power: [1, 1]
  - expr: rootx_vel*foot_left_joint_vel
    weight: 0.51300621817412229
    index: [8, 16]
    power: [1, 1]
  - expr: rootz*rootx_vel*foot_left_joint_vel
    weight: 0.93630346837027401
    index: [0, 8, 16]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -0.36486540068899986
    index: [7]
    power: [1]
  - expr: rootz*foot_left_joint
    weight: -0.83632772022737634
    index: [0, 7]
    power: [1, 1]
  - expr: foot_left_joint*rootx_vel
    weight: -1.8114731136700961
    index: [7, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint*rootx_vel
    weight: -3.7699871193217884
    index: [0, 7, 8]
    power: [1, 1, 1]
  - expr: rootx_vel^2
    weight: 4.470037100891914
    index: [8]
    power: [2]
  - expr: foot_left_joint*rootx_vel^2
    weight: -6.2683534193635682
    index: [7, 8]
    power: [1, 2]
  - expr: rootx_vel^2*foot_left_joint_vel
    weight: 1.5080567493081831
    index: [8, 16]
    power: [2, 1]
  - expr: rootz*rootx_vel^2
    weight: 9.5389130781473064
    index: [0, 8]
    power: [1, 2]
  - expr: rootx_vel^3
    weight: 9.3484073642916456
    index: [8]
    power: [3]
selection:
  scores: [197.09902863950637, 247.00364753849735, 234.01560413540341, 253.89947129149814, 250.95596176296254, 278.92247580531597, 303.74411796256561, 191.99769526377662, 217.2275061276126, 295.77215311572775, 295.90368568442784, 263.30250483010838, 295.80588128064437, 285.29978172439024, 266.50443811711398, 261.07568389377599]
  expert_feature_expectations: [523.71796383451101, 197.58660103293391, 86.208757530396525, 105.120126362696, 44.309673012313354, 16.821362461939525, 9.0095733873699686, -201.85708445582782, -112.61184708512752, -52.549483104468642, -28.994331395331923, 44.56508819203281, -13.629816674798741, 4.1162464591130501, 23.9264307652338, 10.684252619883704]
  expert_mean_length: 1000
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 1139
  mode: proposed
  feature_scale: [0.15900123231209592, 0.10594718085462317, 0.40276007933056523, 0.057532512245209028, 0.17455774669328633, 0.073423359624287157, 0.036437020939890097, 0.3164831886095153, 0.14423908788520209, 0.058228829056902999, 0.030075011025876414, 0.030624096496803907, 0.016213481478070127, 0.019180898197432544, 0.016398206515234156, 0.01073748262762754]
  selection_frequency: [0.89000000000000001, 0.92000000000000004, 0.68999999999999995, 0.58999999999999997, 0.53000000000000003, 0.56999999999999995, 0.52000000000000002, 0.84999999999999998, 0.54000000000000004, 0.76000000000000001, 0.26000000000000001, 0.63, 0.34999999999999998, 0.25, 0.14000000000000001, 0.11]

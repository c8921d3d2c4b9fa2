# IRL inputs: the initial model (selection) and the expert feature expectations
expert_mean_length: 854.2
mu_e: [81.624336993073271, -2.1662760806391583, -50.188326560929546, 476.67032515332443, 42.956339583659243, -0.55516857856951618, -28.129494741118652, 256.50822590521824, 143.22891766758937, 19.86619452661877, 10.450490889219902, 269.55313578135087]
expectation: sum
initial_model:
  # treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
  task: hopper
  revision: 0
  expression: -0.09807*foot_joint + 0.3417*rootz_vel - 2.814*foot_joint*rootz_vel + 5.505*rootz - 0.1167*rootz*foot_joint + 0.5035*rootz*rootz_vel - 5.937*rootz*foot_joint*rootz_vel + 2.676*rootx_vel + 7.665*rootz*rootx_vel + 0.0343*foot_joint*rootx_vel + 0.1238*rootz*foot_joint*rootx_vel + 4.804*rootz^2
  state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
  normalizer:
    offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    scale: [2.4074, 0.29289999999999999, 2.2700999999999998, 1.4356, 1.4287000000000001, 7.9587000000000003, 8.0448000000000004, 7.6717000000000004, 10.195499999999999, 15, 15]
    low: [-2.4074, -0.29289999999999999, -2.2700999999999998, -1.4356, -1.4287000000000001, -7.9587000000000003, -8.0448000000000004, -7.6717000000000004, -10.195499999999999, -15, -15]
    high: [2.4074, 0.29289999999999999, 2.2700999999999998, 1.4356, 1.4287000000000001, 7.9587000000000003, 8.0448000000000004, 7.6717000000000004, 10.195499999999999, 15, 15]
  terms:
    - expr: foot_joint
      weight: -0.098074262053832059
      index: [4]
      power: [1]
    - expr: rootz_vel
      weight: 0.34166740247516286
      index: [6]
      power: [1]
    - expr: foot_joint*rootz_vel
      weight: -2.8144761699137155
      index: [4, 6]
      power: [1, 1]
    - expr: rootz
      weight: 5.5052715047119856
      index: [0]
      power: [1]
    - expr: rootz*foot_joint
      weight: -0.11674040773131299
      index: [0, 4]
      power: [1, 1]
    - expr: rootz*rootz_vel
      weight: 0.50347498450072459
      index: [0, 6]
      power: [1, 1]
    - expr: rootz*foot_joint*rootz_vel
      weight: -5.9373812328417994
      index: [0, 4, 6]
      power: [1, 1, 1]
    - expr: rootx_vel
      weight: 2.6755555584048403
      index: [5]
      power: [1]
    - expr: rootz*rootx_vel
      weight: 7.6651562391265076
      index: [0, 5]
      power: [1, 1]
    - expr: foot_joint*rootx_vel
      weight: 0.034302459224279581
      index: [4, 5]
      power: [1, 1]
    - expr: rootz*foot_joint*rootx_vel
      weight: 0.12380198704439939
      index: [0, 4, 5]
      power: [1, 1, 1]
    - expr: rootz^2
      weight: 4.8035317805306281
      index: [0]
      power: [2]

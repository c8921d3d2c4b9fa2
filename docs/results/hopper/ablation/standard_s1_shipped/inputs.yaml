# IRL inputs: the initial model (selection) and the expert feature expectations
expert_mean_length: 854.2
mu_e: [81.624374961559383, -2.1662722791606615, -50.188261833829799, 476.66414908623739, 42.955802993282994, -0.55516041120319681, -28.129093998426466, 256.50873444792234, 143.22734585177719, 19.866243153526494, 10.450381065062802, 269.54615079664637]
expectation: sum
initial_model:
  # treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
  task: hopper
  revision: 0
  expression: -0.09807*foot_joint + 0.3417*rootz_vel - 2.814*foot_joint*rootz_vel + 5.505*rootz - 0.1167*rootz*foot_joint + 0.5035*rootz*rootz_vel - 5.937*rootz*foot_joint*rootz_vel + 2.676*rootx_vel + 7.665*rootz*rootx_vel + 0.0343*foot_joint*rootx_vel + 0.1238*rootz*foot_joint*rootx_vel + 4.804*rootz^2
  state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
  normalizer:
    offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
    low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
    high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  terms:
    - expr: foot_joint
      weight: -0.098074216433495343
      index: [4]
      power: [1]
    - expr: rootz_vel
      weight: 0.34166800204949876
      index: [6]
      power: [1]
    - expr: foot_joint*rootz_vel
      weight: -2.8144797997042157
      index: [4, 6]
      power: [1, 1]
    - expr: rootz
      weight: 5.5053428357032956
      index: [0]
      power: [1]
    - expr: rootz*foot_joint
      weight: -0.11674186601575434
      index: [0, 4]
      power: [1, 1]
    - expr: rootz*rootz_vel
      weight: 0.50348239148533769
      index: [0, 6]
      power: [1, 1]
    - expr: rootz*foot_joint*rootz_vel
      weight: -5.9374658200714956
      index: [0, 4, 6]
      power: [1, 1, 1]
    - expr: rootx_vel
      weight: 2.6755502539683791
      index: [5]
      power: [1]
    - expr: rootz*rootx_vel
      weight: 7.6652403586338025
      index: [0, 5]
      power: [1, 1]
    - expr: foot_joint*rootx_vel
      weight: 0.034302375261623712
      index: [4, 5]
      power: [1, 1]
    - expr: rootz*foot_joint*rootx_vel
      weight: 0.1238032880925381
      index: [0, 4, 5]
      power: [1, 1, 1]
    - expr: rootz^2
      weight: 4.8036562586427873
      index: [0]
      power: [2]

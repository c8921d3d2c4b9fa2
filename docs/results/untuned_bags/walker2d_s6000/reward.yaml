# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 171.6*rootz + 183*rootx_vel + 5.554*foot_left_joint_vel + 331*rootz*rootx_vel + 15.06*rootz*foot_left_joint_vel + 32.55*rootx_vel*foot_left_joint_vel + 70.42*rootz*rootx_vel*foot_left_joint_vel - 18.55*foot_left_joint - 50.12*rootz*foot_left_joint - 153.4*foot_left_joint*rootx_vel - 319.3*rootz*foot_left_joint*rootx_vel + 478.3*rootx_vel^2 - 536.2*foot_left_joint*rootx_vel^2 + 116.7*rootx_vel^2*foot_left_joint_vel + 900.3*rootz*rootx_vel^2 + 968.2*rootx_vel^3
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4285290880280637, 25.23971017083629, 4.6461500568457854, 4.3475412775998743, 2.4053982733261838, 4.6321098075376277, 4.4831594842373228, 2.488225555760573, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.4285290880280637, -25.23971017083629, -4.6461500568457854, -4.3475412775998743, -2.4053982733261838, -4.6321098075376277, -4.4831594842373228, -2.488225555760573, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.4285290880280637, 25.23971017083629, 4.6461500568457854, 4.3475412775998743, 2.4053982733261838, 4.6321098075376277, 4.4831594842373228, 2.488225555760573, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootz
    weight: 171.59564951793948
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 182.95876722251415
    index: [8]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 5.5542782902351364
    index: [16]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 331.04430872434136
    index: [0, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 15.056801917446489
    index: [0, 16]
    power: [1, 1]
  - expr: rootx_vel*foot_left_joint_vel
    weight: 32.552419494664889
    index: [8, 16]
    power: [1, 1]
  - expr: rootz*rootx_vel*foot_left_joint_vel
    weight: 70.420100860570116
    index: [0, 8, 16]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -18.551360274818602
    index: [7]
    power: [1]
  - expr: rootz*foot_left_joint
    weight: -50.117216094043542
    index: [0, 7]
    power: [1, 1]
  - expr: foot_left_joint*rootx_vel
    weight: -153.39952317396853
    index: [7, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint*rootx_vel
    weight: -319.29969178423966
    index: [0, 7, 8]
    power: [1, 1, 1]
  - expr: rootx_vel^2
    weight: 478.31951117770734
    index: [8]
    power: [2]
  - expr: foot_left_joint*rootx_vel^2
    weight: -536.23091141877865
    index: [7, 8]
    power: [1, 2]
  - expr: rootx_vel^2*foot_left_joint_vel
    weight: 116.65893757361533
    index: [8, 16]
    power: [2, 1]
  - expr: rootz*rootx_vel^2
    weight: 900.28418787734256
    index: [0, 8]
    power: [1, 2]
  - expr: rootx_vel^3
    weight: 968.1785019619449
    index: [8]
    power: [3]

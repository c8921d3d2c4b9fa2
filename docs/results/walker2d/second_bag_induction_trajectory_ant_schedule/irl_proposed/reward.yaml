# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 5.324*foot_joint + 154.1*rootx_vel + 0.5937*leg_joint_vel + 15.34*foot_joint*rootx_vel - 20.13*foot_joint*leg_joint_vel + 14.07*rootx_vel*leg_joint_vel - 166.2*foot_joint*rootx_vel*leg_joint_vel - 3.503*rooty_vel - 37.28*foot_joint*rooty_vel - 0.6439*rootx_vel*rooty_vel - 217.5*foot_joint*rootx_vel*rooty_vel - 16.35*foot_left_joint - 134.8*foot_left_joint*rootx_vel + 439.4*rootx_vel^2 - 472.4*foot_left_joint*rootx_vel^2 + 886.8*rootx_vel^3 + 176.2*foot_left_joint^2 + 154.3*foot_joint^2 + 25.51*thigh_joint_vel^2 - 95.37*rootz*thigh_left_joint + 59.6*leg_joint*rooty_vel*foot_joint_vel + 24.52*foot_left_joint_vel^2 + 20.2*thigh_left_joint_vel^2 - 112.4*thigh_left_joint*rooty_vel*thigh_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.4620735852812805, -19.626032792570101, -4.7337257641953894, -4.4682325976445805, -2.3598324239603277, -4.6045351257612603, -4.5437829596367418, -2.4384931638201834, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: foot_joint
    weight: 5.3238712237445478
    index: [4]
    power: [1]
  - expr: rootx_vel
    weight: 154.0632437904747
    index: [8]
    power: [1]
  - expr: leg_joint_vel
    weight: 0.59373096584638074
    index: [12]
    power: [1]
  - expr: foot_joint*rootx_vel
    weight: 15.342289220411423
    index: [4, 8]
    power: [1, 1]
  - expr: foot_joint*leg_joint_vel
    weight: -20.13367575180845
    index: [4, 12]
    power: [1, 1]
  - expr: rootx_vel*leg_joint_vel
    weight: 14.068821479327758
    index: [8, 12]
    power: [1, 1]
  - expr: foot_joint*rootx_vel*leg_joint_vel
    weight: -166.1815916850698
    index: [4, 8, 12]
    power: [1, 1, 1]
  - expr: rooty_vel
    weight: -3.5034968545429144
    index: [10]
    power: [1]
  - expr: foot_joint*rooty_vel
    weight: -37.284257169253628
    index: [4, 10]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: -0.64391984411902969
    index: [8, 10]
    power: [1, 1]
  - expr: foot_joint*rootx_vel*rooty_vel
    weight: -217.45498648177212
    index: [4, 8, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -16.345857757527511
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -134.7962553211176
    index: [7, 8]
    power: [1, 1]
  - expr: rootx_vel^2
    weight: 439.35631404384782
    index: [8]
    power: [2]
  - expr: foot_left_joint*rootx_vel^2
    weight: -472.43062049228689
    index: [7, 8]
    power: [1, 2]
  - expr: rootx_vel^3
    weight: 886.82730324163549
    index: [8]
    power: [3]
  - expr: foot_left_joint^2
    weight: 176.19061003260433
    index: [7]
    power: [2]
  - expr: foot_joint^2
    weight: 154.32977340403514
    index: [4]
    power: [2]
  - expr: thigh_joint_vel^2
    weight: 25.505979242311263
    index: [11]
    power: [2]
  - expr: rootz*thigh_left_joint
    weight: -95.367462472649336
    index: [0, 5]
    power: [1, 1]
  - expr: leg_joint*rooty_vel*foot_joint_vel
    weight: 59.59540933190663
    index: [3, 10, 13]
    power: [1, 1, 1]
  - expr: foot_left_joint_vel^2
    weight: 24.52359097562389
    index: [16]
    power: [2]
  - expr: thigh_left_joint_vel^2
    weight: 20.202963839899144
    index: [14]
    power: [2]
  - expr: thigh_left_joint*rooty_vel*thigh_joint_vel
    weight: -112.43477774240301
    index: [5, 10, 11]
    power: [1, 1, 1]

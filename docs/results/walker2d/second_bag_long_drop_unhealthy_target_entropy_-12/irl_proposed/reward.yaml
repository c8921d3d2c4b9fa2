# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 195
expression: 200.3*rootz + 250.4*rootx_vel + 6.16*foot_left_joint_vel + 454.7*rootz*rootx_vel + 16.86*rootz*foot_left_joint_vel + 42.82*rootx_vel*foot_left_joint_vel + 94.58*rootz*rootx_vel*foot_left_joint_vel + 672.7*rootx_vel^2 + 175.9*rootx_vel^2*foot_left_joint_vel + 7.196*foot_joint - 1.679*thigh_joint_vel - 1.092*foot_joint_vel - 9.476*foot_joint*thigh_joint_vel - 25.58*foot_joint*foot_joint_vel + 6.639*thigh_joint_vel*foot_joint_vel + 105.6*foot_joint*thigh_joint_vel*foot_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.4620735852812805, -19.626032792570101, -4.7337257641953894, -4.4682325976445805, -2.3598324239603277, -4.6045351257612603, -4.5437829596367418, -2.4384931638201834, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootz
    weight: 200.27518660199388
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 250.35858425136524
    index: [8]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 6.1595092078377398
    index: [16]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 454.69617304654963
    index: [0, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 16.858142639323471
    index: [0, 16]
    power: [1, 1]
  - expr: rootx_vel*foot_left_joint_vel
    weight: 42.824969048405066
    index: [8, 16]
    power: [1, 1]
  - expr: rootz*rootx_vel*foot_left_joint_vel
    weight: 94.584805241941226
    index: [0, 8, 16]
    power: [1, 1, 1]
  - expr: rootx_vel^2
    weight: 672.68231010522834
    index: [8]
    power: [2]
  - expr: rootx_vel^2*foot_left_joint_vel
    weight: 175.9288347186309
    index: [8, 16]
    power: [2, 1]
  - expr: foot_joint
    weight: 7.1964281087838797
    index: [4]
    power: [1]
  - expr: thigh_joint_vel
    weight: -1.6790030826360605
    index: [11]
    power: [1]
  - expr: foot_joint_vel
    weight: -1.0920672212869156
    index: [13]
    power: [1]
  - expr: foot_joint*thigh_joint_vel
    weight: -9.4758338301218252
    index: [4, 11]
    power: [1, 1]
  - expr: foot_joint*foot_joint_vel
    weight: -25.578213629232398
    index: [4, 13]
    power: [1, 1]
  - expr: thigh_joint_vel*foot_joint_vel
    weight: 6.6394375757969204
    index: [11, 13]
    power: [1, 1]
  - expr: foot_joint*thigh_joint_vel*foot_joint_vel
    weight: 105.6002516498647
    index: [4, 11, 13]
    power: [1, 1, 1]

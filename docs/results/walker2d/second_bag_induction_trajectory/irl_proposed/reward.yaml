# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 2.9*foot_joint + 164.3*rootx_vel + 0.8667*leg_joint_vel + 13.45*foot_joint*rootx_vel - 29.5*foot_joint*leg_joint_vel + 19.6*rootx_vel*leg_joint_vel - 216.9*foot_joint*rootx_vel*leg_joint_vel - 2.283*rooty_vel - 43.11*foot_joint*rooty_vel + 2.121*rootx_vel*rooty_vel - 264*foot_joint*rootx_vel*rooty_vel - 19.22*foot_left_joint - 142.9*foot_left_joint*rootx_vel + 460.6*rootx_vel^2 - 505.3*foot_left_joint*rootx_vel^2 + 943.4*rootx_vel^3 + 172.1*foot_left_joint^2 + 157.2*foot_joint^2 - 75.24*rootz*thigh_left_joint + 19.73*thigh_joint_vel^2 + 21.16*thigh_left_joint_vel^2 + 20.17*foot_left_joint_vel^2 + 1159*rootz^2*rooty + 9.329*foot_left_joint*thigh_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.4620735852812805, -19.626032792570101, -4.7337257641953894, -4.4682325976445805, -2.3598324239603277, -4.6045351257612603, -4.5437829596367418, -2.4384931638201834, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: foot_joint
    weight: 2.9004975601596774
    index: [4]
    power: [1]
  - expr: rootx_vel
    weight: 164.28660841655977
    index: [8]
    power: [1]
  - expr: leg_joint_vel
    weight: 0.86672045730003233
    index: [12]
    power: [1]
  - expr: foot_joint*rootx_vel
    weight: 13.451699597746115
    index: [4, 8]
    power: [1, 1]
  - expr: foot_joint*leg_joint_vel
    weight: -29.504846404513085
    index: [4, 12]
    power: [1, 1]
  - expr: rootx_vel*leg_joint_vel
    weight: 19.603520186107669
    index: [8, 12]
    power: [1, 1]
  - expr: foot_joint*rootx_vel*leg_joint_vel
    weight: -216.87073179462683
    index: [4, 8, 12]
    power: [1, 1, 1]
  - expr: rooty_vel
    weight: -2.282750192937411
    index: [10]
    power: [1]
  - expr: foot_joint*rooty_vel
    weight: -43.106255742977126
    index: [4, 10]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: 2.1214299249967064
    index: [8, 10]
    power: [1, 1]
  - expr: foot_joint*rootx_vel*rooty_vel
    weight: -264.04667025446008
    index: [4, 8, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -19.215000648183139
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -142.92087938613528
    index: [7, 8]
    power: [1, 1]
  - expr: rootx_vel^2
    weight: 460.55246774402309
    index: [8]
    power: [2]
  - expr: foot_left_joint*rootx_vel^2
    weight: -505.28316256069718
    index: [7, 8]
    power: [1, 2]
  - expr: rootx_vel^3
    weight: 943.39787614371664
    index: [8]
    power: [3]
  - expr: foot_left_joint^2
    weight: 172.0982309103558
    index: [7]
    power: [2]
  - expr: foot_joint^2
    weight: 157.16479164802692
    index: [4]
    power: [2]
  - expr: rootz*thigh_left_joint
    weight: -75.243954413124726
    index: [0, 5]
    power: [1, 1]
  - expr: thigh_joint_vel^2
    weight: 19.726830444380383
    index: [11]
    power: [2]
  - expr: thigh_left_joint_vel^2
    weight: 21.164860044610052
    index: [14]
    power: [2]
  - expr: foot_left_joint_vel^2
    weight: 20.170617752147123
    index: [16]
    power: [2]
  - expr: rootz^2*rooty
    weight: 1158.6603153651674
    index: [0, 1]
    power: [2, 1]
  - expr: foot_left_joint*thigh_left_joint_vel
    weight: 9.3292493136729817
    index: [7, 14]
    power: [1, 1]

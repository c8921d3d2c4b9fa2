# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: tasks/walker2d.yaml
revision: 195
expression: 189.2*rootz + 238.3*rootx_vel + 5.467*foot_left_joint_vel + 436*rootz*rootx_vel + 14.93*rootz*foot_left_joint_vel + 36.32*rootx_vel*foot_left_joint_vel + 79.91*rootz*rootx_vel*foot_left_joint_vel + 663.6*rootx_vel^2 + 148.1*rootx_vel^2*foot_left_joint_vel + 1.708*foot_joint - 1.211*thigh_joint_vel - 0.4981*foot_joint_vel - 19.34*foot_joint*thigh_joint_vel - 27.28*foot_joint*foot_joint_vel + 0.9301*thigh_joint_vel*foot_joint_vel + 111.8*foot_joint*thigh_joint_vel*foot_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.4620735852812805, -19.626032792570101, -4.7337257641953894, -4.4682325976445805, -2.3598324239603277, -4.6045351257612603, -4.5437829596367418, -2.4384931638201834, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootz
    weight: 189.17657158032119
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 238.32440658719105
    index: [8]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 5.4666463126365894
    index: [16]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 435.95009350029591
    index: [0, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 14.934857730132348
    index: [0, 16]
    power: [1, 1]
  - expr: rootx_vel*foot_left_joint_vel
    weight: 36.322068999448284
    index: [8, 16]
    power: [1, 1]
  - expr: rootz*rootx_vel*foot_left_joint_vel
    weight: 79.911829348022849
    index: [0, 8, 16]
    power: [1, 1, 1]
  - expr: rootx_vel^2
    weight: 663.58333673361858
    index: [8]
    power: [2]
  - expr: rootx_vel^2*foot_left_joint_vel
    weight: 148.14825144664644
    index: [8, 16]
    power: [2, 1]
  - expr: foot_joint
    weight: 1.7076193436267111
    index: [4]
    power: [1]
  - expr: thigh_joint_vel
    weight: -1.2108536858229437
    index: [11]
    power: [1]
  - expr: foot_joint_vel
    weight: -0.49812896903766268
    index: [13]
    power: [1]
  - expr: foot_joint*thigh_joint_vel
    weight: -19.342622330875106
    index: [4, 11]
    power: [1, 1]
  - expr: foot_joint*foot_joint_vel
    weight: -27.284652333626934
    index: [4, 13]
    power: [1, 1]
  - expr: thigh_joint_vel*foot_joint_vel
    weight: 0.93006344099656124
    index: [11, 13]
    power: [1, 1]
  - expr: foot_joint*thigh_joint_vel*foot_joint_vel
    weight: 111.82996144500966
    index: [4, 11, 13]
    power: [1, 1, 1]

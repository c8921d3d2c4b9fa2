# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 4.212*foot_joint + 166.8*rootx_vel + 0.746*leg_joint_vel + 11.98*foot_joint*rootx_vel - 32.24*foot_joint*leg_joint_vel + 21.25*rootx_vel*leg_joint_vel - 215.8*foot_joint*rootx_vel*leg_joint_vel - 2.743*rooty_vel - 47.04*foot_joint*rooty_vel + 5.565*rootx_vel*rooty_vel - 261.5*foot_joint*rootx_vel*rooty_vel - 20.16*foot_left_joint - 147.7*foot_left_joint*rootx_vel + 469.7*rootx_vel^2 - 511.3*foot_left_joint*rootx_vel^2 + 951.1*rootx_vel^3 - 49.32*rootz*leg_joint^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.4620735852812805, -19.626032792570101, -4.7337257641953894, -4.4682325976445805, -2.3598324239603277, -4.6045351257612603, -4.5437829596367418, -2.4384931638201834, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: foot_joint
    weight: 4.2121944633112864
    index: [4]
    power: [1]
  - expr: rootx_vel
    weight: 166.78749039154769
    index: [8]
    power: [1]
  - expr: leg_joint_vel
    weight: 0.74596929329253336
    index: [12]
    power: [1]
  - expr: foot_joint*rootx_vel
    weight: 11.980105162980166
    index: [4, 8]
    power: [1, 1]
  - expr: foot_joint*leg_joint_vel
    weight: -32.240688805308899
    index: [4, 12]
    power: [1, 1]
  - expr: rootx_vel*leg_joint_vel
    weight: 21.247130208693157
    index: [8, 12]
    power: [1, 1]
  - expr: foot_joint*rootx_vel*leg_joint_vel
    weight: -215.83035068956102
    index: [4, 8, 12]
    power: [1, 1, 1]
  - expr: rooty_vel
    weight: -2.7429220513012167
    index: [10]
    power: [1]
  - expr: foot_joint*rooty_vel
    weight: -47.039798831397469
    index: [4, 10]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: 5.5650347208583391
    index: [8, 10]
    power: [1, 1]
  - expr: foot_joint*rootx_vel*rooty_vel
    weight: -261.52426779277158
    index: [4, 8, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -20.160221716061475
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -147.68240617807854
    index: [7, 8]
    power: [1, 1]
  - expr: rootx_vel^2
    weight: 469.67883223578781
    index: [8]
    power: [2]
  - expr: foot_left_joint*rootx_vel^2
    weight: -511.3123831194967
    index: [7, 8]
    power: [1, 2]
  - expr: rootx_vel^3
    weight: 951.12071151395185
    index: [8]
    power: [3]
  - expr: rootz*leg_joint^2
    weight: -49.324766220489714
    index: [0, 3]
    power: [1, 2]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 4.457*foot_joint + 172.9*rootx_vel + 0.4664*leg_joint_vel + 14.8*foot_joint*rootx_vel - 32.99*foot_joint*leg_joint_vel + 19.68*rootx_vel*leg_joint_vel - 238.3*foot_joint*rootx_vel*leg_joint_vel - 2.008*rooty_vel - 42.84*foot_joint*rooty_vel - 0.02383*rootx_vel*rooty_vel - 278.8*foot_joint*rootx_vel*rooty_vel - 20.34*foot_left_joint - 146.1*foot_left_joint*rootx_vel + 468.6*rootx_vel^2 - 521.3*foot_left_joint*rootx_vel^2 + 969.9*rootx_vel^3 + 184.9*foot_left_joint^2 + 176.4*foot_joint^2 - 104*rootz*thigh_left_joint + 21.11*thigh_joint_vel^2 + 23.49*thigh_left_joint_vel^2 + 19.83*foot_left_joint_vel^2 - 7.781*foot_left_joint*foot_left_joint_vel - 91.66*thigh_left_joint*rooty_vel*thigh_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.4620735852812805, -19.626032792570101, -4.7337257641953894, -4.4682325976445805, -2.3598324239603277, -4.6045351257612603, -4.5437829596367418, -2.4384931638201834, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: foot_joint
    weight: 4.4572481748807515
    index: [4]
    power: [1]
  - expr: rootx_vel
    weight: 172.94419362720447
    index: [8]
    power: [1]
  - expr: leg_joint_vel
    weight: 0.46642687232171853
    index: [12]
    power: [1]
  - expr: foot_joint*rootx_vel
    weight: 14.795403480140617
    index: [4, 8]
    power: [1, 1]
  - expr: foot_joint*leg_joint_vel
    weight: -32.989217318640023
    index: [4, 12]
    power: [1, 1]
  - expr: rootx_vel*leg_joint_vel
    weight: 19.676791181344697
    index: [8, 12]
    power: [1, 1]
  - expr: foot_joint*rootx_vel*leg_joint_vel
    weight: -238.30660538439238
    index: [4, 8, 12]
    power: [1, 1, 1]
  - expr: rooty_vel
    weight: -2.0080174037336023
    index: [10]
    power: [1]
  - expr: foot_joint*rooty_vel
    weight: -42.838416578869804
    index: [4, 10]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: -0.023834199830747322
    index: [8, 10]
    power: [1, 1]
  - expr: foot_joint*rootx_vel*rooty_vel
    weight: -278.77199079305871
    index: [4, 8, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -20.339875782924558
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -146.11924735010015
    index: [7, 8]
    power: [1, 1]
  - expr: rootx_vel^2
    weight: 468.62637924439559
    index: [8]
    power: [2]
  - expr: foot_left_joint*rootx_vel^2
    weight: -521.26082101387783
    index: [7, 8]
    power: [1, 2]
  - expr: rootx_vel^3
    weight: 969.92955188009216
    index: [8]
    power: [3]
  - expr: foot_left_joint^2
    weight: 184.90760226581745
    index: [7]
    power: [2]
  - expr: foot_joint^2
    weight: 176.3962375805238
    index: [4]
    power: [2]
  - expr: rootz*thigh_left_joint
    weight: -103.97155703589637
    index: [0, 5]
    power: [1, 1]
  - expr: thigh_joint_vel^2
    weight: 21.105451424227333
    index: [11]
    power: [2]
  - expr: thigh_left_joint_vel^2
    weight: 23.48819484780871
    index: [14]
    power: [2]
  - expr: foot_left_joint_vel^2
    weight: 19.827670784097197
    index: [16]
    power: [2]
  - expr: foot_left_joint*foot_left_joint_vel
    weight: -7.7812316835408888
    index: [7, 16]
    power: [1, 1]
  - expr: thigh_left_joint*rooty_vel*thigh_joint_vel
    weight: -91.656421300586786
    index: [5, 10, 11]
    power: [1, 1, 1]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 195
expression: 3.688*foot_joint + 211.6*rootx_vel + 0.4591*leg_joint_vel + 18.66*foot_joint*rootx_vel - 15.72*foot_joint*leg_joint_vel + 9.57*rootx_vel*leg_joint_vel - 182.9*foot_joint*rootx_vel*leg_joint_vel - 5.458*rooty_vel - 41.86*foot_joint*rooty_vel - 12.62*rootx_vel*rooty_vel - 274*foot_joint*rootx_vel*rooty_vel - 19.36*foot_left_joint - 176.7*foot_left_joint*rootx_vel + 605.4*rootx_vel^2 - 639.2*foot_left_joint*rootx_vel^2 + 1190*rootx_vel^3 + 260.2*foot_left_joint^2 + 207.1*foot_joint^2 + 45.32*thigh_joint_vel^2 - 131.4*rootz*thigh_left_joint + 95.68*leg_joint*rooty_vel*foot_joint_vel + 46.44*foot_left_joint_vel^2 + 33.75*thigh_left_joint_vel^2 - 228.2*thigh_left_joint*rooty_vel*thigh_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.4620735852812805, -19.626032792570101, -4.7337257641953894, -4.4682325976445805, -2.3598324239603277, -4.6045351257612603, -4.5437829596367418, -2.4384931638201834, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: foot_joint
    weight: 3.6877211200274278
    index: [4]
    power: [1]
  - expr: rootx_vel
    weight: 211.61491231571432
    index: [8]
    power: [1]
  - expr: leg_joint_vel
    weight: 0.45910233205530165
    index: [12]
    power: [1]
  - expr: foot_joint*rootx_vel
    weight: 18.660277212220009
    index: [4, 8]
    power: [1, 1]
  - expr: foot_joint*leg_joint_vel
    weight: -15.717925210441152
    index: [4, 12]
    power: [1, 1]
  - expr: rootx_vel*leg_joint_vel
    weight: 9.5697177012780159
    index: [8, 12]
    power: [1, 1]
  - expr: foot_joint*rootx_vel*leg_joint_vel
    weight: -182.89657748323586
    index: [4, 8, 12]
    power: [1, 1, 1]
  - expr: rooty_vel
    weight: -5.4576414823720656
    index: [10]
    power: [1]
  - expr: foot_joint*rooty_vel
    weight: -41.864507454027006
    index: [4, 10]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: -12.621774755457988
    index: [8, 10]
    power: [1, 1]
  - expr: foot_joint*rootx_vel*rooty_vel
    weight: -274.00752510461228
    index: [4, 8, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -19.362341288717346
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -176.72295835685318
    index: [7, 8]
    power: [1, 1]
  - expr: rootx_vel^2
    weight: 605.41707018756381
    index: [8]
    power: [2]
  - expr: foot_left_joint*rootx_vel^2
    weight: -639.24166118449273
    index: [7, 8]
    power: [1, 2]
  - expr: rootx_vel^3
    weight: 1190.2353158940948
    index: [8]
    power: [3]
  - expr: foot_left_joint^2
    weight: 260.15919909265881
    index: [7]
    power: [2]
  - expr: foot_joint^2
    weight: 207.08764135935556
    index: [4]
    power: [2]
  - expr: thigh_joint_vel^2
    weight: 45.316636134308837
    index: [11]
    power: [2]
  - expr: rootz*thigh_left_joint
    weight: -131.37315862901724
    index: [0, 5]
    power: [1, 1]
  - expr: leg_joint*rooty_vel*foot_joint_vel
    weight: 95.679875255963907
    index: [3, 10, 13]
    power: [1, 1, 1]
  - expr: foot_left_joint_vel^2
    weight: 46.442377679181568
    index: [16]
    power: [2]
  - expr: thigh_left_joint_vel^2
    weight: 33.748600833752207
    index: [14]
    power: [2]
  - expr: thigh_left_joint*rooty_vel*thigh_joint_vel
    weight: -228.23088992545112
    index: [5, 10, 11]
    power: [1, 1, 1]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: tasks/walker2d.yaml
revision: 75
expression: 156.2*rootz + 176.3*rootx_vel + 4.611*foot_left_joint_vel + 322.6*rootz*rootx_vel + 12.73*rootz*foot_left_joint_vel + 28.28*rootx_vel*foot_left_joint_vel + 61.92*rootz*rootx_vel*foot_left_joint_vel + 475*rootx_vel^2 + 103.5*rootx_vel^2*foot_left_joint_vel + 3.93*foot_joint - 1.85*thigh_joint_vel - 0.9955*foot_joint_vel - 13.49*foot_joint*thigh_joint_vel - 18.91*foot_joint*foot_joint_vel + 4.872*thigh_joint_vel*foot_joint_vel + 71.81*foot_joint*thigh_joint_vel*foot_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.4620735852812805, -19.626032792570101, -4.7337257641953894, -4.4682325976445805, -2.3598324239603277, -4.6045351257612603, -4.5437829596367418, -2.4384931638201834, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootz
    weight: 156.20893084226924
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 176.28101824031413
    index: [8]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 4.6106697009436433
    index: [16]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 322.61083216955757
    index: [0, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 12.73389675221671
    index: [0, 16]
    power: [1, 1]
  - expr: rootx_vel*foot_left_joint_vel
    weight: 28.276019206280239
    index: [8, 16]
    power: [1, 1]
  - expr: rootz*rootx_vel*foot_left_joint_vel
    weight: 61.917437513306233
    index: [0, 8, 16]
    power: [1, 1, 1]
  - expr: rootx_vel^2
    weight: 474.97936798810906
    index: [8]
    power: [2]
  - expr: rootx_vel^2*foot_left_joint_vel
    weight: 103.48596012111065
    index: [8, 16]
    power: [2, 1]
  - expr: foot_joint
    weight: 3.929659939228352
    index: [4]
    power: [1]
  - expr: thigh_joint_vel
    weight: -1.8504181276367764
    index: [11]
    power: [1]
  - expr: foot_joint_vel
    weight: -0.99547396166152124
    index: [13]
    power: [1]
  - expr: foot_joint*thigh_joint_vel
    weight: -13.49030081311817
    index: [4, 11]
    power: [1, 1]
  - expr: foot_joint*foot_joint_vel
    weight: -18.91315511158361
    index: [4, 13]
    power: [1, 1]
  - expr: thigh_joint_vel*foot_joint_vel
    weight: 4.8721770854462569
    index: [11, 13]
    power: [1, 1]
  - expr: foot_joint*thigh_joint_vel*foot_joint_vel
    weight: 71.810663804007703
    index: [4, 11, 13]
    power: [1, 1, 1]

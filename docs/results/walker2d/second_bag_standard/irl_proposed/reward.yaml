# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 4.04*foot_joint + 169.5*rootx_vel + 0.08008*leg_joint_vel + 10.9*foot_joint*rootx_vel - 38.99*foot_joint*leg_joint_vel + 22.01*rootx_vel*leg_joint_vel - 233.9*foot_joint*rootx_vel*leg_joint_vel - 2.563*rooty_vel - 49.7*foot_joint*rooty_vel + 5.925*rootx_vel*rooty_vel - 281.4*foot_joint*rootx_vel*rooty_vel - 20.13*foot_left_joint - 151*foot_left_joint*rootx_vel + 474.2*rootx_vel^2 - 516.9*foot_left_joint*rootx_vel^2 + 958.5*rootx_vel^3
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.4620735852812805, -19.626032792570101, -4.7337257641953894, -4.4682325976445805, -2.3598324239603277, -4.6045351257612603, -4.5437829596367418, -2.4384931638201834, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: foot_joint
    weight: 4.0397500341220605
    index: [4]
    power: [1]
  - expr: rootx_vel
    weight: 169.47946846369027
    index: [8]
    power: [1]
  - expr: leg_joint_vel
    weight: 0.080075054914103008
    index: [12]
    power: [1]
  - expr: foot_joint*rootx_vel
    weight: 10.900260081959649
    index: [4, 8]
    power: [1, 1]
  - expr: foot_joint*leg_joint_vel
    weight: -38.98914011551804
    index: [4, 12]
    power: [1, 1]
  - expr: rootx_vel*leg_joint_vel
    weight: 22.008649619050878
    index: [8, 12]
    power: [1, 1]
  - expr: foot_joint*rootx_vel*leg_joint_vel
    weight: -233.86084195566389
    index: [4, 8, 12]
    power: [1, 1, 1]
  - expr: rooty_vel
    weight: -2.5632808464444632
    index: [10]
    power: [1]
  - expr: foot_joint*rooty_vel
    weight: -49.695882873545621
    index: [4, 10]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: 5.9250673054024636
    index: [8, 10]
    power: [1, 1]
  - expr: foot_joint*rootx_vel*rooty_vel
    weight: -281.38266390015792
    index: [4, 8, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -20.133171296809078
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -151.00242328207463
    index: [7, 8]
    power: [1, 1]
  - expr: rootx_vel^2
    weight: 474.22890712306781
    index: [8]
    power: [2]
  - expr: foot_left_joint*rootx_vel^2
    weight: -516.92925679787834
    index: [7, 8]
    power: [1, 2]
  - expr: rootx_vel^3
    weight: 958.48899543304901
    index: [8]
    power: [3]

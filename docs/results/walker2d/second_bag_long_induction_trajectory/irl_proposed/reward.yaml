# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 195
expression: 3.045*foot_joint + 238.1*rootx_vel + 1.403*leg_joint_vel + 22.74*foot_joint*rootx_vel - 43.13*foot_joint*leg_joint_vel + 29.25*rootx_vel*leg_joint_vel - 319.6*foot_joint*rootx_vel*leg_joint_vel - 3.065*rooty_vel - 55.82*foot_joint*rooty_vel - 1.822*rootx_vel*rooty_vel - 353*foot_joint*rootx_vel*rooty_vel - 24.18*foot_left_joint - 203.1*foot_left_joint*rootx_vel + 681.3*rootx_vel^2 - 739.2*foot_left_joint*rootx_vel^2 + 1384*rootx_vel^3 + 263.6*foot_left_joint^2 + 235*foot_joint^2 - 55.77*rootz*thigh_left_joint + 29.58*thigh_joint_vel^2 + 35.47*thigh_left_joint_vel^2 + 40.91*foot_left_joint_vel^2 + 2026*rootz^2*rooty + 14.87*foot_left_joint*thigh_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.4620735852812805, -19.626032792570101, -4.7337257641953894, -4.4682325976445805, -2.3598324239603277, -4.6045351257612603, -4.5437829596367418, -2.4384931638201834, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: foot_joint
    weight: 3.0446973133523674
    index: [4]
    power: [1]
  - expr: rootx_vel
    weight: 238.05103902192309
    index: [8]
    power: [1]
  - expr: leg_joint_vel
    weight: 1.4025075874424571
    index: [12]
    power: [1]
  - expr: foot_joint*rootx_vel
    weight: 22.73579233863332
    index: [4, 8]
    power: [1, 1]
  - expr: foot_joint*leg_joint_vel
    weight: -43.125053203647923
    index: [4, 12]
    power: [1, 1]
  - expr: rootx_vel*leg_joint_vel
    weight: 29.245612221983897
    index: [8, 12]
    power: [1, 1]
  - expr: foot_joint*rootx_vel*leg_joint_vel
    weight: -319.60012372149595
    index: [4, 8, 12]
    power: [1, 1, 1]
  - expr: rooty_vel
    weight: -3.0646998867514821
    index: [10]
    power: [1]
  - expr: foot_joint*rooty_vel
    weight: -55.81628398337913
    index: [4, 10]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: -1.8221444393460113
    index: [8, 10]
    power: [1, 1]
  - expr: foot_joint*rootx_vel*rooty_vel
    weight: -352.98607085261278
    index: [4, 8, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -24.177875468581792
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -203.1357140071805
    index: [7, 8]
    power: [1, 1]
  - expr: rootx_vel^2
    weight: 681.27604913024516
    index: [8]
    power: [2]
  - expr: foot_left_joint*rootx_vel^2
    weight: -739.20142989268675
    index: [7, 8]
    power: [1, 2]
  - expr: rootx_vel^3
    weight: 1384.2739190619861
    index: [8]
    power: [3]
  - expr: foot_left_joint^2
    weight: 263.5913998184688
    index: [7]
    power: [2]
  - expr: foot_joint^2
    weight: 235.04865222834005
    index: [4]
    power: [2]
  - expr: rootz*thigh_left_joint
    weight: -55.768806413659178
    index: [0, 5]
    power: [1, 1]
  - expr: thigh_joint_vel^2
    weight: 29.584815633185823
    index: [11]
    power: [2]
  - expr: thigh_left_joint_vel^2
    weight: 35.471823832322087
    index: [14]
    power: [2]
  - expr: foot_left_joint_vel^2
    weight: 40.912288552465981
    index: [16]
    power: [2]
  - expr: rootz^2*rooty
    weight: 2025.9888127001332
    index: [0, 1]
    power: [2, 1]
  - expr: foot_left_joint*thigh_left_joint_vel
    weight: 14.86560940977628
    index: [7, 14]
    power: [1, 1]

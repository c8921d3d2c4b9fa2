# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 5.289*foot_joint - 2.43*thigh_joint_vel - 0.9569*foot_joint_vel - 17.02*foot_joint*thigh_joint_vel - 17.17*foot_joint*foot_joint_vel + 7.347*thigh_joint_vel*foot_joint_vel + 72.17*foot_joint*thigh_joint_vel*foot_joint_vel + 165.2*rootz + 178.6*rootx_vel + 4.875*foot_left_joint_vel + 326.1*rootz*rootx_vel + 13.72*rootz*foot_left_joint_vel + 32.64*rootx_vel*foot_left_joint_vel + 71.53*rootz*rootx_vel*foot_left_joint_vel + 475.4*rootx_vel^2 + 115.4*rootx_vel^2*foot_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4623088483504105, 19.736519818931008, 4.6469597786614276, 4.3782789424862889, 2.5080586248733976, 4.6035837651808889, 4.4898754082883281, 2.6213757927944954, 15, 14.48136701798963, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.4623088483504105, -19.736519818931008, -4.6469597786614276, -4.3782789424862889, -2.5080586248733976, -4.6035837651808889, -4.4898754082883281, -2.6213757927944954, -15, -14.48136701798963, -15, -15, -15, -15, -15, -15, -15]
  high: [2.4623088483504105, 19.736519818931008, 4.6469597786614276, 4.3782789424862889, 2.5080586248733976, 4.6035837651808889, 4.4898754082883281, 2.6213757927944954, 15, 14.48136701798963, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: foot_joint
    weight: 5.2885229064761212
    index: [4]
    power: [1]
  - expr: thigh_joint_vel
    weight: -2.4299485972590733
    index: [11]
    power: [1]
  - expr: foot_joint_vel
    weight: -0.95687338715178583
    index: [13]
    power: [1]
  - expr: foot_joint*thigh_joint_vel
    weight: -17.021150842384426
    index: [4, 11]
    power: [1, 1]
  - expr: foot_joint*foot_joint_vel
    weight: -17.17314060438957
    index: [4, 13]
    power: [1, 1]
  - expr: thigh_joint_vel*foot_joint_vel
    weight: 7.3471220876239549
    index: [11, 13]
    power: [1, 1]
  - expr: foot_joint*thigh_joint_vel*foot_joint_vel
    weight: 72.173421112376616
    index: [4, 11, 13]
    power: [1, 1, 1]
  - expr: rootz
    weight: 165.24928231635431
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 178.57474558130795
    index: [8]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 4.8753648940433409
    index: [16]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 326.10010041881168
    index: [0, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 13.723036008120758
    index: [0, 16]
    power: [1, 1]
  - expr: rootx_vel*foot_left_joint_vel
    weight: 32.641801146999001
    index: [8, 16]
    power: [1, 1]
  - expr: rootz*rootx_vel*foot_left_joint_vel
    weight: 71.53059060918801
    index: [0, 8, 16]
    power: [1, 1, 1]
  - expr: rootx_vel^2
    weight: 475.36899556397009
    index: [8]
    power: [2]
  - expr: rootx_vel^2*foot_left_joint_vel
    weight: 115.38551425476342
    index: [8, 16]
    power: [2, 1]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 195
expression: 205.1*rootx_vel + 4.188*rootz_vel - 3.462*rooty_vel + 73.99*rootx_vel*rootz_vel + 7.462*rootx_vel*rooty_vel + 134.9*rootz_vel*rooty_vel + 706.2*rootx_vel*rootz_vel*rooty_vel - 9.93*foot_left_joint - 170.7*foot_left_joint*rootx_vel + 141.8*rootz - 3.235*thigh_joint_vel + 7.665*foot_left_joint_vel - 6.26*rootz*thigh_joint_vel + 22.51*rootz*foot_left_joint_vel - 24.45*thigh_joint_vel*foot_left_joint_vel - 68.86*rootz*thigh_joint_vel*foot_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootx_vel
    weight: 205.05581425904293
    index: [8]
    power: [1]
  - expr: rootz_vel
    weight: 4.188036532455766
    index: [9]
    power: [1]
  - expr: rooty_vel
    weight: -3.4617751623238577
    index: [10]
    power: [1]
  - expr: rootx_vel*rootz_vel
    weight: 73.989738701065619
    index: [8, 9]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: 7.4618238119416898
    index: [8, 10]
    power: [1, 1]
  - expr: rootz_vel*rooty_vel
    weight: 134.8987005392103
    index: [9, 10]
    power: [1, 1]
  - expr: rootx_vel*rootz_vel*rooty_vel
    weight: 706.24065292489252
    index: [8, 9, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -9.9303790402538841
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -170.73301225596572
    index: [7, 8]
    power: [1, 1]
  - expr: rootz
    weight: 141.76969271026883
    index: [0]
    power: [1]
  - expr: thigh_joint_vel
    weight: -3.2346080919006575
    index: [11]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 7.6649980074809632
    index: [16]
    power: [1]
  - expr: rootz*thigh_joint_vel
    weight: -6.2596314139837705
    index: [0, 11]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 22.510574059805204
    index: [0, 16]
    power: [1, 1]
  - expr: thigh_joint_vel*foot_left_joint_vel
    weight: -24.449687697041007
    index: [11, 16]
    power: [1, 1]
  - expr: rootz*thigh_joint_vel*foot_left_joint_vel
    weight: -68.860276926934588
    index: [0, 11, 16]
    power: [1, 1, 1]

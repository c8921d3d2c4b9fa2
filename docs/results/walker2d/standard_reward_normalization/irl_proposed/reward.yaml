# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 153.3*rootx_vel + 3.601*rootz_vel - 0.8603*rooty_vel + 35.79*rootx_vel*rootz_vel + 1.746*rootx_vel*rooty_vel + 67.91*rootz_vel*rooty_vel + 395.1*rootx_vel*rootz_vel*rooty_vel - 10.06*foot_left_joint - 136.5*foot_left_joint*rootx_vel + 105.9*rootz - 0.4789*thigh_joint_vel + 3.751*foot_left_joint_vel + 0.7368*rootz*thigh_joint_vel + 10.79*rootz*foot_left_joint_vel - 12.25*thigh_joint_vel*foot_left_joint_vel - 34.74*rootz*thigh_joint_vel*foot_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootx_vel
    weight: 153.34216500437034
    index: [8]
    power: [1]
  - expr: rootz_vel
    weight: 3.600758823311017
    index: [9]
    power: [1]
  - expr: rooty_vel
    weight: -0.86025652778758943
    index: [10]
    power: [1]
  - expr: rootx_vel*rootz_vel
    weight: 35.79417510253213
    index: [8, 9]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: 1.7459471699586875
    index: [8, 10]
    power: [1, 1]
  - expr: rootz_vel*rooty_vel
    weight: 67.90664493726095
    index: [9, 10]
    power: [1, 1]
  - expr: rootx_vel*rootz_vel*rooty_vel
    weight: 395.14011906111955
    index: [8, 9, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -10.056582530344093
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -136.45827988701694
    index: [7, 8]
    power: [1, 1]
  - expr: rootz
    weight: 105.85440399573606
    index: [0]
    power: [1]
  - expr: thigh_joint_vel
    weight: -0.47894217141128936
    index: [11]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 3.7512143793038981
    index: [16]
    power: [1]
  - expr: rootz*thigh_joint_vel
    weight: 0.73681166456728797
    index: [0, 11]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 10.790926210129243
    index: [0, 16]
    power: [1, 1]
  - expr: thigh_joint_vel*foot_left_joint_vel
    weight: -12.246600012482698
    index: [11, 16]
    power: [1, 1]
  - expr: rootz*thigh_joint_vel*foot_left_joint_vel
    weight: -34.7395129941523
    index: [0, 11, 16]
    power: [1, 1, 1]

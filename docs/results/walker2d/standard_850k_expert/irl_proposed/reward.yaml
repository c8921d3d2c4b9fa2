# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: -17.1*foot_left_joint + 181.5*rootx_vel - 147.7*foot_left_joint*rootx_vel + 483.7*rootx_vel^2 - 538.7*foot_left_joint*rootx_vel^2 + 5.858*rootz_vel + 1.868*leg_left_joint_vel + 5.994*foot_left_joint_vel - 100.8*rootz_vel*leg_left_joint_vel - 50.46*rootz_vel*foot_left_joint_vel + 15.87*leg_left_joint_vel*foot_left_joint_vel + 199.3*rootz_vel*leg_left_joint_vel*foot_left_joint_vel + 188.3*rootz - 49.38*rootz*foot_left_joint + 345.8*rootz*rootx_vel - 322.2*rootz*foot_left_joint*rootx_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: foot_left_joint
    weight: -17.098203332005333
    index: [7]
    power: [1]
  - expr: rootx_vel
    weight: 181.47113593879865
    index: [8]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -147.67190970337847
    index: [7, 8]
    power: [1, 1]
  - expr: rootx_vel^2
    weight: 483.74590549231016
    index: [8]
    power: [2]
  - expr: foot_left_joint*rootx_vel^2
    weight: -538.72266823781638
    index: [7, 8]
    power: [1, 2]
  - expr: rootz_vel
    weight: 5.8583180285846517
    index: [9]
    power: [1]
  - expr: leg_left_joint_vel
    weight: 1.8675922731893391
    index: [15]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 5.9940587420547908
    index: [16]
    power: [1]
  - expr: rootz_vel*leg_left_joint_vel
    weight: -100.76367464036326
    index: [9, 15]
    power: [1, 1]
  - expr: rootz_vel*foot_left_joint_vel
    weight: -50.460263902914065
    index: [9, 16]
    power: [1, 1]
  - expr: leg_left_joint_vel*foot_left_joint_vel
    weight: 15.873424473944388
    index: [15, 16]
    power: [1, 1]
  - expr: rootz_vel*leg_left_joint_vel*foot_left_joint_vel
    weight: 199.25123799620349
    index: [9, 15, 16]
    power: [1, 1, 1]
  - expr: rootz
    weight: 188.28380918440311
    index: [0]
    power: [1]
  - expr: rootz*foot_left_joint
    weight: -49.376100697581833
    index: [0, 7]
    power: [1, 1]
  - expr: rootz*rootx_vel
    weight: 345.84076589604388
    index: [0, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint*rootx_vel
    weight: -322.24720297950199
    index: [0, 7, 8]
    power: [1, 1, 1]

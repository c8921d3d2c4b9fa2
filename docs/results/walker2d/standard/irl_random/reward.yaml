# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: -19.87*thigh_left_joint + 21.45*thigh_joint*leg_left_joint - 24.91*leg_left_joint*leg_joint_vel + 128.6*rooty*leg_joint*rootz_vel - 890.6*rooty*rootx_vel*rootz_vel + 254.5*rooty*rootx_vel*leg_joint_vel + 31.6*thigh_joint*leg_joint*thigh_joint_vel - 50.78*thigh_joint*foot_joint*foot_left_joint_vel - 0.1031*thigh_joint*leg_left_joint*leg_joint_vel + 42.99*leg_joint*rootx_vel*foot_left_joint_vel + 62.15*leg_joint*thigh_left_joint_vel*foot_left_joint_vel + 356*foot_joint*leg_left_joint*rootz_vel + 53.95*foot_joint*leg_left_joint*leg_joint_vel - 214.7*leg_left_joint*rootx_vel*leg_joint_vel + 93.18*rootx_vel*thigh_joint_vel*leg_joint_vel + 13.2*leg_joint_vel*thigh_left_joint_vel^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: thigh_left_joint
    weight: -19.866991984332735
    index: [5]
    power: [1]
  - expr: thigh_joint*leg_left_joint
    weight: 21.453273292346836
    index: [2, 6]
    power: [1, 1]
  - expr: leg_left_joint*leg_joint_vel
    weight: -24.913401962971619
    index: [6, 12]
    power: [1, 1]
  - expr: rooty*leg_joint*rootz_vel
    weight: 128.60989668589016
    index: [1, 3, 9]
    power: [1, 1, 1]
  - expr: rooty*rootx_vel*rootz_vel
    weight: -890.58661967441935
    index: [1, 8, 9]
    power: [1, 1, 1]
  - expr: rooty*rootx_vel*leg_joint_vel
    weight: 254.4873616864291
    index: [1, 8, 12]
    power: [1, 1, 1]
  - expr: thigh_joint*leg_joint*thigh_joint_vel
    weight: 31.598520271307589
    index: [2, 3, 11]
    power: [1, 1, 1]
  - expr: thigh_joint*foot_joint*foot_left_joint_vel
    weight: -50.778335472660466
    index: [2, 4, 16]
    power: [1, 1, 1]
  - expr: thigh_joint*leg_left_joint*leg_joint_vel
    weight: -0.10313475140321783
    index: [2, 6, 12]
    power: [1, 1, 1]
  - expr: leg_joint*rootx_vel*foot_left_joint_vel
    weight: 42.991539376504761
    index: [3, 8, 16]
    power: [1, 1, 1]
  - expr: leg_joint*thigh_left_joint_vel*foot_left_joint_vel
    weight: 62.150171941140201
    index: [3, 14, 16]
    power: [1, 1, 1]
  - expr: foot_joint*leg_left_joint*rootz_vel
    weight: 355.97724334790809
    index: [4, 6, 9]
    power: [1, 1, 1]
  - expr: foot_joint*leg_left_joint*leg_joint_vel
    weight: 53.953341941790747
    index: [4, 6, 12]
    power: [1, 1, 1]
  - expr: leg_left_joint*rootx_vel*leg_joint_vel
    weight: -214.73016452637714
    index: [6, 8, 12]
    power: [1, 1, 1]
  - expr: rootx_vel*thigh_joint_vel*leg_joint_vel
    weight: 93.177717748866399
    index: [8, 11, 12]
    power: [1, 1, 1]
  - expr: leg_joint_vel*thigh_left_joint_vel^2
    weight: 13.204988406873435
    index: [12, 14]
    power: [1, 2]

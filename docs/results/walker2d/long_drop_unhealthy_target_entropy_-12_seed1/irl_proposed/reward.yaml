# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 195
expression: 205.5*rootz + 228*rootx_vel + 6.828*foot_left_joint_vel + 438.5*rootz*rootx_vel + 19.54*rootz*foot_left_joint_vel + 44.62*rootx_vel*foot_left_joint_vel + 102.1*rootz*rootx_vel*foot_left_joint_vel + 626.5*rootx_vel^2 + 150.5*rootx_vel^2*foot_left_joint_vel - 23.2*foot_left_joint - 0.7365*foot_joint_vel + 5.233*leg_left_joint_vel - 25.65*foot_left_joint*foot_joint_vel - 46.7*foot_left_joint*leg_left_joint_vel + 52.88*foot_joint_vel*leg_left_joint_vel - 56.39*foot_left_joint*foot_joint_vel*leg_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootz
    weight: 205.4931398009189
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 228.01846184303727
    index: [8]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 6.8281694991658641
    index: [16]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 438.48475467922816
    index: [0, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 19.543954748682854
    index: [0, 16]
    power: [1, 1]
  - expr: rootx_vel*foot_left_joint_vel
    weight: 44.623079500218388
    index: [8, 16]
    power: [1, 1]
  - expr: rootz*rootx_vel*foot_left_joint_vel
    weight: 102.06537509321831
    index: [0, 8, 16]
    power: [1, 1, 1]
  - expr: rootx_vel^2
    weight: 626.50666771522697
    index: [8]
    power: [2]
  - expr: rootx_vel^2*foot_left_joint_vel
    weight: 150.47095283915678
    index: [8, 16]
    power: [2, 1]
  - expr: foot_left_joint
    weight: -23.203630254278039
    index: [7]
    power: [1]
  - expr: foot_joint_vel
    weight: -0.73648886939756264
    index: [13]
    power: [1]
  - expr: leg_left_joint_vel
    weight: 5.2326967717296196
    index: [15]
    power: [1]
  - expr: foot_left_joint*foot_joint_vel
    weight: -25.652686603929599
    index: [7, 13]
    power: [1, 1]
  - expr: foot_left_joint*leg_left_joint_vel
    weight: -46.697356006105608
    index: [7, 15]
    power: [1, 1]
  - expr: foot_joint_vel*leg_left_joint_vel
    weight: 52.879849342576051
    index: [13, 15]
    power: [1, 1]
  - expr: foot_left_joint*foot_joint_vel*leg_left_joint_vel
    weight: -56.392272767759401
    index: [7, 13, 15]
    power: [1, 1, 1]

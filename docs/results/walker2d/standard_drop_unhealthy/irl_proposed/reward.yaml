# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 195.1*rootz + 184.9*rootx_vel + 4.668*foot_left_joint_vel + 355.1*rootz*rootx_vel + 13.09*rootz*foot_left_joint_vel + 30.72*rootx_vel*foot_left_joint_vel + 70.32*rootz*rootx_vel*foot_left_joint_vel + 487.2*rootx_vel^2 + 115.6*rootx_vel^2*foot_left_joint_vel - 19.84*foot_left_joint - 1.705*foot_joint_vel + 1.826*leg_left_joint_vel - 16.39*foot_left_joint*foot_joint_vel - 30.48*foot_left_joint*leg_left_joint_vel + 37.56*foot_joint_vel*leg_left_joint_vel - 32.18*foot_left_joint*foot_joint_vel*leg_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootz
    weight: 195.09357358881991
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 184.92659898049899
    index: [8]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 4.6676438003361502
    index: [16]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 355.12031682153213
    index: [0, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 13.091548496678071
    index: [0, 16]
    power: [1, 1]
  - expr: rootx_vel*foot_left_joint_vel
    weight: 30.723656148661018
    index: [8, 16]
    power: [1, 1]
  - expr: rootz*rootx_vel*foot_left_joint_vel
    weight: 70.317885123636984
    index: [0, 8, 16]
    power: [1, 1, 1]
  - expr: rootx_vel^2
    weight: 487.2018588595451
    index: [8]
    power: [2]
  - expr: rootx_vel^2*foot_left_joint_vel
    weight: 115.55930456569152
    index: [8, 16]
    power: [2, 1]
  - expr: foot_left_joint
    weight: -19.836739281703302
    index: [7]
    power: [1]
  - expr: foot_joint_vel
    weight: -1.7053298980693985
    index: [13]
    power: [1]
  - expr: leg_left_joint_vel
    weight: 1.8256285657584375
    index: [15]
    power: [1]
  - expr: foot_left_joint*foot_joint_vel
    weight: -16.386596243209354
    index: [7, 13]
    power: [1, 1]
  - expr: foot_left_joint*leg_left_joint_vel
    weight: -30.477119475628893
    index: [7, 15]
    power: [1, 1]
  - expr: foot_joint_vel*leg_left_joint_vel
    weight: 37.563369398733975
    index: [13, 15]
    power: [1, 1]
  - expr: foot_left_joint*foot_joint_vel*leg_left_joint_vel
    weight: -32.176259690172174
    index: [7, 13, 15]
    power: [1, 1, 1]

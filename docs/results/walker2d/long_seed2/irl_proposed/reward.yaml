# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 195
expression: 207.4*rootx_vel + 4.302*rootz_vel - 1.701*rooty_vel + 48.04*rootx_vel*rootz_vel - 18.56*rootx_vel*rooty_vel + 109.9*rootz_vel*rooty_vel + 618.3*rootx_vel*rootz_vel*rooty_vel - 10.07*foot_left_joint - 176.9*foot_left_joint*rootx_vel + 127.2*rootz - 1.344*thigh_joint_vel + 6.873*foot_left_joint_vel - 1.715*rootz*thigh_joint_vel + 19.93*rootz*foot_left_joint_vel - 24.03*thigh_joint_vel*foot_left_joint_vel - 67.85*rootz*thigh_joint_vel*foot_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootx_vel
    weight: 207.35213063216386
    index: [8]
    power: [1]
  - expr: rootz_vel
    weight: 4.3020400096175804
    index: [9]
    power: [1]
  - expr: rooty_vel
    weight: -1.7014389819338935
    index: [10]
    power: [1]
  - expr: rootx_vel*rootz_vel
    weight: 48.040999020600012
    index: [8, 9]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: -18.557174674502289
    index: [8, 10]
    power: [1, 1]
  - expr: rootz_vel*rooty_vel
    weight: 109.92498485972374
    index: [9, 10]
    power: [1, 1]
  - expr: rootx_vel*rootz_vel*rooty_vel
    weight: 618.28293652112188
    index: [8, 9, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -10.065588867759118
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -176.87002364282205
    index: [7, 8]
    power: [1, 1]
  - expr: rootz
    weight: 127.20130618578533
    index: [0]
    power: [1]
  - expr: thigh_joint_vel
    weight: -1.3436689909836637
    index: [11]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 6.8729154190468353
    index: [16]
    power: [1]
  - expr: rootz*thigh_joint_vel
    weight: -1.715472795748211
    index: [0, 11]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 19.93461058936348
    index: [0, 16]
    power: [1, 1]
  - expr: thigh_joint_vel*foot_left_joint_vel
    weight: -24.026253423879798
    index: [11, 16]
    power: [1, 1]
  - expr: rootz*thigh_joint_vel*foot_left_joint_vel
    weight: -67.853280093937713
    index: [0, 11, 16]
    power: [1, 1, 1]

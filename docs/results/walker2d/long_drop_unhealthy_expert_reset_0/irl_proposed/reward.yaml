# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 195
expression: 188*rootz + 241.6*rootx_vel + 8.947*foot_left_joint_vel + 466.8*rootz*rootx_vel + 25.19*rootz*foot_left_joint_vel + 54.85*rootx_vel*foot_left_joint_vel + 124.7*rootz*rootx_vel*foot_left_joint_vel + 722.7*rootx_vel^2 + 193.5*rootx_vel^2*foot_left_joint_vel - 16.36*foot_left_joint - 2.329*foot_joint_vel + 1.964*leg_left_joint_vel - 29.76*foot_left_joint*foot_joint_vel - 52.99*foot_left_joint*leg_left_joint_vel + 67.16*foot_joint_vel*leg_left_joint_vel - 57.07*foot_left_joint*foot_joint_vel*leg_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootz
    weight: 188.03782621655853
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 241.63980220881248
    index: [8]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 8.9471601842366919
    index: [16]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 466.82051554741673
    index: [0, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 25.185238248516114
    index: [0, 16]
    power: [1, 1]
  - expr: rootx_vel*foot_left_joint_vel
    weight: 54.848221027220433
    index: [8, 16]
    power: [1, 1]
  - expr: rootz*rootx_vel*foot_left_joint_vel
    weight: 124.65531545285458
    index: [0, 8, 16]
    power: [1, 1, 1]
  - expr: rootx_vel^2
    weight: 722.73513512993054
    index: [8]
    power: [2]
  - expr: rootx_vel^2*foot_left_joint_vel
    weight: 193.52407633683643
    index: [8, 16]
    power: [2, 1]
  - expr: foot_left_joint
    weight: -16.356452019537219
    index: [7]
    power: [1]
  - expr: foot_joint_vel
    weight: -2.3285551554003687
    index: [13]
    power: [1]
  - expr: leg_left_joint_vel
    weight: 1.963999535239549
    index: [15]
    power: [1]
  - expr: foot_left_joint*foot_joint_vel
    weight: -29.756792046109773
    index: [7, 13]
    power: [1, 1]
  - expr: foot_left_joint*leg_left_joint_vel
    weight: -52.993980076801073
    index: [7, 15]
    power: [1, 1]
  - expr: foot_joint_vel*leg_left_joint_vel
    weight: 67.157820915873856
    index: [13, 15]
    power: [1, 1]
  - expr: foot_left_joint*foot_joint_vel*leg_left_joint_vel
    weight: -57.06621280341048
    index: [7, 13, 15]
    power: [1, 1, 1]

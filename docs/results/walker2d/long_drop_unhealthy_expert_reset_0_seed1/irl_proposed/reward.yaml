# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 195
expression: 203*rootz + 294.9*rootx_vel + 5.17*foot_left_joint_vel + 566*rootz*rootx_vel + 13.87*rootz*foot_left_joint_vel + 48.79*rootx_vel*foot_left_joint_vel + 111.4*rootz*rootx_vel*foot_left_joint_vel + 781.5*rootx_vel^2 + 186.1*rootx_vel^2*foot_left_joint_vel - 18.7*foot_left_joint - 1.717*foot_joint_vel + 3.903*leg_left_joint_vel - 24.49*foot_left_joint*foot_joint_vel - 38.77*foot_left_joint*leg_left_joint_vel + 43.92*foot_joint_vel*leg_left_joint_vel - 22.84*foot_left_joint*foot_joint_vel*leg_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootz
    weight: 203.02685454164973
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 294.91172123298242
    index: [8]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 5.1701438854344302
    index: [16]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 566.02082632751933
    index: [0, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 13.870409043230516
    index: [0, 16]
    power: [1, 1]
  - expr: rootx_vel*foot_left_joint_vel
    weight: 48.789442919673085
    index: [8, 16]
    power: [1, 1]
  - expr: rootz*rootx_vel*foot_left_joint_vel
    weight: 111.38788939406547
    index: [0, 8, 16]
    power: [1, 1, 1]
  - expr: rootx_vel^2
    weight: 781.47116169023718
    index: [8]
    power: [2]
  - expr: rootx_vel^2*foot_left_joint_vel
    weight: 186.12492620748304
    index: [8, 16]
    power: [2, 1]
  - expr: foot_left_joint
    weight: -18.696074029508612
    index: [7]
    power: [1]
  - expr: foot_joint_vel
    weight: -1.7171480314628378
    index: [13]
    power: [1]
  - expr: leg_left_joint_vel
    weight: 3.9031455167055031
    index: [15]
    power: [1]
  - expr: foot_left_joint*foot_joint_vel
    weight: -24.492996723931491
    index: [7, 13]
    power: [1, 1]
  - expr: foot_left_joint*leg_left_joint_vel
    weight: -38.766982316084217
    index: [7, 15]
    power: [1, 1]
  - expr: foot_joint_vel*leg_left_joint_vel
    weight: 43.924438286939733
    index: [13, 15]
    power: [1, 1]
  - expr: foot_left_joint*foot_joint_vel*leg_left_joint_vel
    weight: -22.841916636796476
    index: [7, 13, 15]
    power: [1, 1, 1]

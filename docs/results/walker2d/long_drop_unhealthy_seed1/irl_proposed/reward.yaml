# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 195
expression: 193.7*rootz + 213.1*rootx_vel + 7.962*foot_left_joint_vel + 409*rootz*rootx_vel + 22.39*rootz*foot_left_joint_vel + 49.6*rootx_vel*foot_left_joint_vel + 113.2*rootz*rootx_vel*foot_left_joint_vel + 620.9*rootx_vel^2 + 173.2*rootx_vel^2*foot_left_joint_vel - 15.25*foot_left_joint - 1.188*foot_joint_vel + 4.821*leg_left_joint_vel - 34.44*foot_left_joint*foot_joint_vel - 58.56*foot_left_joint*leg_left_joint_vel + 40.84*foot_joint_vel*leg_left_joint_vel - 2.03*foot_left_joint*foot_joint_vel*leg_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootz
    weight: 193.69573425625069
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 213.07136599470894
    index: [8]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 7.9616336079413141
    index: [16]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 409.02599564302784
    index: [0, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 22.392781601652693
    index: [0, 16]
    power: [1, 1]
  - expr: rootx_vel*foot_left_joint_vel
    weight: 49.59695853406987
    index: [8, 16]
    power: [1, 1]
  - expr: rootz*rootx_vel*foot_left_joint_vel
    weight: 113.23273227384915
    index: [0, 8, 16]
    power: [1, 1, 1]
  - expr: rootx_vel^2
    weight: 620.91446336667423
    index: [8]
    power: [2]
  - expr: rootx_vel^2*foot_left_joint_vel
    weight: 173.1806357741095
    index: [8, 16]
    power: [2, 1]
  - expr: foot_left_joint
    weight: -15.251055142644105
    index: [7]
    power: [1]
  - expr: foot_joint_vel
    weight: -1.1879461546194316
    index: [13]
    power: [1]
  - expr: leg_left_joint_vel
    weight: 4.8208728659917854
    index: [15]
    power: [1]
  - expr: foot_left_joint*foot_joint_vel
    weight: -34.440096165180464
    index: [7, 13]
    power: [1, 1]
  - expr: foot_left_joint*leg_left_joint_vel
    weight: -58.564849315961581
    index: [7, 15]
    power: [1, 1]
  - expr: foot_joint_vel*leg_left_joint_vel
    weight: 40.839967720317183
    index: [13, 15]
    power: [1, 1]
  - expr: foot_left_joint*foot_joint_vel*leg_left_joint_vel
    weight: -2.0304968161580734
    index: [7, 13, 15]
    power: [1, 1, 1]

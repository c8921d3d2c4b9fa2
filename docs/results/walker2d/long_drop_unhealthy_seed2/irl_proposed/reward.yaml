# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 195
expression: 205.8*rootz + 233.1*rootx_vel + 7.17*foot_left_joint_vel + 445.8*rootz*rootx_vel + 20*rootz*foot_left_joint_vel + 43.98*rootx_vel*foot_left_joint_vel + 100.5*rootz*rootx_vel*foot_left_joint_vel + 634.9*rootx_vel^2 + 156.3*rootx_vel^2*foot_left_joint_vel - 23.69*foot_left_joint - 0.2487*foot_joint_vel + 7.448*leg_left_joint_vel - 40.18*foot_left_joint*foot_joint_vel - 60.02*foot_left_joint*leg_left_joint_vel + 55.43*foot_joint_vel*leg_left_joint_vel - 46.13*foot_left_joint*foot_joint_vel*leg_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootz
    weight: 205.81816739367986
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 233.08580780988316
    index: [8]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 7.1700748880305634
    index: [16]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 445.77284108650343
    index: [0, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 20.004173445930537
    index: [0, 16]
    power: [1, 1]
  - expr: rootx_vel*foot_left_joint_vel
    weight: 43.977990131389269
    index: [8, 16]
    power: [1, 1]
  - expr: rootz*rootx_vel*foot_left_joint_vel
    weight: 100.47841470767352
    index: [0, 8, 16]
    power: [1, 1, 1]
  - expr: rootx_vel^2
    weight: 634.87001362979424
    index: [8]
    power: [2]
  - expr: rootx_vel^2*foot_left_joint_vel
    weight: 156.27639035286549
    index: [8, 16]
    power: [2, 1]
  - expr: foot_left_joint
    weight: -23.687963341446604
    index: [7]
    power: [1]
  - expr: foot_joint_vel
    weight: -0.24869430523486566
    index: [13]
    power: [1]
  - expr: leg_left_joint_vel
    weight: 7.4480490752049118
    index: [15]
    power: [1]
  - expr: foot_left_joint*foot_joint_vel
    weight: -40.176492472935365
    index: [7, 13]
    power: [1, 1]
  - expr: foot_left_joint*leg_left_joint_vel
    weight: -60.018073879551174
    index: [7, 15]
    power: [1, 1]
  - expr: foot_joint_vel*leg_left_joint_vel
    weight: 55.427365801224525
    index: [13, 15]
    power: [1, 1]
  - expr: foot_left_joint*foot_joint_vel*leg_left_joint_vel
    weight: -46.12825675062544
    index: [7, 13, 15]
    power: [1, 1, 1]

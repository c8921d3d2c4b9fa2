# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 195
expression: 260*rootz + 264.7*rootx_vel + 7.009*foot_left_joint_vel + 507.6*rootz*rootx_vel + 19.29*rootz*foot_left_joint_vel + 46.87*rootx_vel*foot_left_joint_vel + 105.9*rootz*rootx_vel*foot_left_joint_vel + 693.5*rootx_vel^2 + 158.6*rootx_vel^2*foot_left_joint_vel - 33.57*foot_left_joint - 1.106*foot_joint_vel + 5.333*leg_left_joint_vel - 27.69*foot_left_joint*foot_joint_vel - 40.17*foot_left_joint*leg_left_joint_vel + 56.63*foot_joint_vel*leg_left_joint_vel - 54.9*foot_left_joint*foot_joint_vel*leg_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootz
    weight: 260.03782891137888
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 264.73072910814489
    index: [8]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 7.0085225995868656
    index: [16]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 507.64804810351484
    index: [0, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 19.287815502057718
    index: [0, 16]
    power: [1, 1]
  - expr: rootx_vel*foot_left_joint_vel
    weight: 46.873506496056564
    index: [8, 16]
    power: [1, 1]
  - expr: rootz*rootx_vel*foot_left_joint_vel
    weight: 105.85828378834294
    index: [0, 8, 16]
    power: [1, 1, 1]
  - expr: rootx_vel^2
    weight: 693.46967385277537
    index: [8]
    power: [2]
  - expr: rootx_vel^2*foot_left_joint_vel
    weight: 158.55489410374238
    index: [8, 16]
    power: [2, 1]
  - expr: foot_left_joint
    weight: -33.56865662975958
    index: [7]
    power: [1]
  - expr: foot_joint_vel
    weight: -1.1060682348192574
    index: [13]
    power: [1]
  - expr: leg_left_joint_vel
    weight: 5.3332228905979333
    index: [15]
    power: [1]
  - expr: foot_left_joint*foot_joint_vel
    weight: -27.685483205083909
    index: [7, 13]
    power: [1, 1]
  - expr: foot_left_joint*leg_left_joint_vel
    weight: -40.172349743893911
    index: [7, 15]
    power: [1, 1]
  - expr: foot_joint_vel*leg_left_joint_vel
    weight: 56.625405697887146
    index: [13, 15]
    power: [1, 1]
  - expr: foot_left_joint*foot_joint_vel*leg_left_joint_vel
    weight: -54.89610821101261
    index: [7, 13, 15]
    power: [1, 1, 1]

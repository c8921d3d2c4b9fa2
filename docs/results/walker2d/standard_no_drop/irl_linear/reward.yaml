# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 119.8*rootz + 35.65*rooty - 27.33*thigh_joint - 7.52*leg_joint + 1.987*foot_joint - 23.1*thigh_left_joint - 28*leg_left_joint - 13.9*foot_left_joint + 167.1*rootx_vel + 4.19*rootz_vel - 1.935*rooty_vel - 1.71*thigh_joint_vel + 0.49*leg_joint_vel - 1.541*foot_joint_vel - 4.934*thigh_left_joint_vel + 1.489*leg_left_joint_vel + 4.185*foot_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootz
    weight: 119.82179193004487
    index: [0]
    power: [1]
  - expr: rooty
    weight: 35.654959213971445
    index: [1]
    power: [1]
  - expr: thigh_joint
    weight: -27.329527667429293
    index: [2]
    power: [1]
  - expr: leg_joint
    weight: -7.5202776799846811
    index: [3]
    power: [1]
  - expr: foot_joint
    weight: 1.9874592172225973
    index: [4]
    power: [1]
  - expr: thigh_left_joint
    weight: -23.104714838550194
    index: [5]
    power: [1]
  - expr: leg_left_joint
    weight: -28.000064627912451
    index: [6]
    power: [1]
  - expr: foot_left_joint
    weight: -13.90218644552305
    index: [7]
    power: [1]
  - expr: rootx_vel
    weight: 167.10430882324323
    index: [8]
    power: [1]
  - expr: rootz_vel
    weight: 4.190271575879895
    index: [9]
    power: [1]
  - expr: rooty_vel
    weight: -1.9354232487748384
    index: [10]
    power: [1]
  - expr: thigh_joint_vel
    weight: -1.7100786672224875
    index: [11]
    power: [1]
  - expr: leg_joint_vel
    weight: 0.49003575411544009
    index: [12]
    power: [1]
  - expr: foot_joint_vel
    weight: -1.5411963100545159
    index: [13]
    power: [1]
  - expr: thigh_left_joint_vel
    weight: -4.9335412970946209
    index: [14]
    power: [1]
  - expr: leg_left_joint_vel
    weight: 1.4893694368436479
    index: [15]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 4.1845316942747699
    index: [16]
    power: [1]

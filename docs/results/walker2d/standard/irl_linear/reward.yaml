# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 97.55*rootz + 44.1*rooty - 32.5*thigh_joint + 3.586*leg_joint - 2.739*foot_joint - 22.83*thigh_left_joint - 17.43*leg_left_joint - 8.346*foot_left_joint + 153.6*rootx_vel + 3.51*rootz_vel - 2.545*rooty_vel - 2.398*thigh_joint_vel + 0.4153*leg_joint_vel - 1.22*foot_joint_vel - 5.793*thigh_left_joint_vel + 1.928*leg_left_joint_vel + 4.307*foot_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootz
    weight: 97.553597135216549
    index: [0]
    power: [1]
  - expr: rooty
    weight: 44.100004529893347
    index: [1]
    power: [1]
  - expr: thigh_joint
    weight: -32.499924170034795
    index: [2]
    power: [1]
  - expr: leg_joint
    weight: 3.5858636624430211
    index: [3]
    power: [1]
  - expr: foot_joint
    weight: -2.7389646476115925
    index: [4]
    power: [1]
  - expr: thigh_left_joint
    weight: -22.82912093343873
    index: [5]
    power: [1]
  - expr: leg_left_joint
    weight: -17.426949687542354
    index: [6]
    power: [1]
  - expr: foot_left_joint
    weight: -8.3460705829213602
    index: [7]
    power: [1]
  - expr: rootx_vel
    weight: 153.62165674380844
    index: [8]
    power: [1]
  - expr: rootz_vel
    weight: 3.5098607601251177
    index: [9]
    power: [1]
  - expr: rooty_vel
    weight: -2.5454793208257107
    index: [10]
    power: [1]
  - expr: thigh_joint_vel
    weight: -2.3982945298497045
    index: [11]
    power: [1]
  - expr: leg_joint_vel
    weight: 0.41525897684424323
    index: [12]
    power: [1]
  - expr: foot_joint_vel
    weight: -1.2198246736541034
    index: [13]
    power: [1]
  - expr: thigh_left_joint_vel
    weight: -5.7934113057152743
    index: [14]
    power: [1]
  - expr: leg_left_joint_vel
    weight: 1.9280879313002091
    index: [15]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 4.3073494896377955
    index: [16]
    power: [1]

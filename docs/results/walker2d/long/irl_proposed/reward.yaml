# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 195
expression: 224.7*rootx_vel + 4.514*rootz_vel - 2.802*rooty_vel + 73.3*rootx_vel*rootz_vel - 5.715*rootx_vel*rooty_vel + 130.5*rootz_vel*rooty_vel + 717.1*rootx_vel*rootz_vel*rooty_vel - 11.88*foot_left_joint - 187.4*foot_left_joint*rootx_vel + 141.8*rootz - 2.889*thigh_joint_vel + 6.438*foot_left_joint_vel - 6.229*rootz*thigh_joint_vel + 18.67*rootz*foot_left_joint_vel - 23.08*thigh_joint_vel*foot_left_joint_vel - 64.16*rootz*thigh_joint_vel*foot_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootx_vel
    weight: 224.65973797288365
    index: [8]
    power: [1]
  - expr: rootz_vel
    weight: 4.5139047604406501
    index: [9]
    power: [1]
  - expr: rooty_vel
    weight: -2.8017224921892971
    index: [10]
    power: [1]
  - expr: rootx_vel*rootz_vel
    weight: 73.298882384775439
    index: [8, 9]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: -5.7154441973038121
    index: [8, 10]
    power: [1, 1]
  - expr: rootz_vel*rooty_vel
    weight: 130.51515242229902
    index: [9, 10]
    power: [1, 1]
  - expr: rootx_vel*rootz_vel*rooty_vel
    weight: 717.11624894439933
    index: [8, 9, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -11.875427952345046
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -187.38908609684094
    index: [7, 8]
    power: [1, 1]
  - expr: rootz
    weight: 141.77515328557021
    index: [0]
    power: [1]
  - expr: thigh_joint_vel
    weight: -2.8894770580362672
    index: [11]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 6.4379800887520533
    index: [16]
    power: [1]
  - expr: rootz*thigh_joint_vel
    weight: -6.2285984006006387
    index: [0, 11]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 18.674276295663347
    index: [0, 16]
    power: [1, 1]
  - expr: thigh_joint_vel*foot_left_joint_vel
    weight: -23.075489263779776
    index: [11, 16]
    power: [1, 1]
  - expr: rootz*thigh_joint_vel*foot_left_joint_vel
    weight: -64.156322795958999
    index: [0, 11, 16]
    power: [1, 1, 1]

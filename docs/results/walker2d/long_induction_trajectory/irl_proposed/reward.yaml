# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 195
expression: 217.8*rootx_vel + 4.784*rootz_vel - 3.511*rooty_vel + 63.81*rootx_vel*rootz_vel + 0.3694*rootx_vel*rooty_vel + 124.8*rootz_vel*rooty_vel + 694.7*rootx_vel*rootz_vel*rooty_vel - 9.942*foot_left_joint - 181.6*foot_left_joint*rootx_vel + 152.5*rootz - 3.033*thigh_joint_vel + 7.399*foot_left_joint_vel - 4.899*rootz*thigh_joint_vel + 21.47*rootz*foot_left_joint_vel - 27.57*thigh_joint_vel*foot_left_joint_vel - 77.37*rootz*thigh_joint_vel*foot_left_joint_vel + 187.2*foot_left_joint^2 + 161.8*foot_joint^2 + 1207*rootz^2*rooty + 50.96*foot_joint*foot_left_joint*foot_left_joint_vel + 503.1*rootz_vel^2 + 6534*rooty*rootx_vel^2 - 15.51*foot_left_joint*foot_left_joint_vel - 180*thigh_left_joint*rooty_vel*thigh_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootx_vel
    weight: 217.84269870965872
    index: [8]
    power: [1]
  - expr: rootz_vel
    weight: 4.7836365780987631
    index: [9]
    power: [1]
  - expr: rooty_vel
    weight: -3.5105460603036023
    index: [10]
    power: [1]
  - expr: rootx_vel*rootz_vel
    weight: 63.810651734752767
    index: [8, 9]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: 0.36939509057865638
    index: [8, 10]
    power: [1, 1]
  - expr: rootz_vel*rooty_vel
    weight: 124.78946368724857
    index: [9, 10]
    power: [1, 1]
  - expr: rootx_vel*rootz_vel*rooty_vel
    weight: 694.68716520186081
    index: [8, 9, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -9.9418703624906417
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -181.60164140358921
    index: [7, 8]
    power: [1, 1]
  - expr: rootz
    weight: 152.46221544297325
    index: [0]
    power: [1]
  - expr: thigh_joint_vel
    weight: -3.0326609674938498
    index: [11]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 7.3994760971917746
    index: [16]
    power: [1]
  - expr: rootz*thigh_joint_vel
    weight: -4.8986765132977359
    index: [0, 11]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 21.467441757631061
    index: [0, 16]
    power: [1, 1]
  - expr: thigh_joint_vel*foot_left_joint_vel
    weight: -27.567404597863664
    index: [11, 16]
    power: [1, 1]
  - expr: rootz*thigh_joint_vel*foot_left_joint_vel
    weight: -77.372245724965907
    index: [0, 11, 16]
    power: [1, 1, 1]
  - expr: foot_left_joint^2
    weight: 187.17806844681377
    index: [7]
    power: [2]
  - expr: foot_joint^2
    weight: 161.78588263222045
    index: [4]
    power: [2]
  - expr: rootz^2*rooty
    weight: 1207.1550633553027
    index: [0, 1]
    power: [2, 1]
  - expr: foot_joint*foot_left_joint*foot_left_joint_vel
    weight: 50.959055700465385
    index: [4, 7, 16]
    power: [1, 1, 1]
  - expr: rootz_vel^2
    weight: 503.11373027649609
    index: [9]
    power: [2]
  - expr: rooty*rootx_vel^2
    weight: 6533.5833958990852
    index: [1, 8]
    power: [1, 2]
  - expr: foot_left_joint*foot_left_joint_vel
    weight: -15.51039010060642
    index: [7, 16]
    power: [1, 1]
  - expr: thigh_left_joint*rooty_vel*thigh_joint_vel
    weight: -180.02040879663517
    index: [5, 10, 11]
    power: [1, 1, 1]

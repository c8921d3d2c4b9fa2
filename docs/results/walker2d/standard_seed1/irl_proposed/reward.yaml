# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 158*rootx_vel + 4.507*rootz_vel - 1.957*rooty_vel + 48.72*rootx_vel*rootz_vel + 4.045*rootx_vel*rooty_vel + 84.41*rootz_vel*rooty_vel + 455.1*rootx_vel*rootz_vel*rooty_vel - 13.42*foot_left_joint - 140.1*foot_left_joint*rootx_vel + 132.3*rootz - 1.846*thigh_joint_vel + 4.653*foot_left_joint_vel - 2.969*rootz*thigh_joint_vel + 13.62*rootz*foot_left_joint_vel - 13.84*thigh_joint_vel*foot_left_joint_vel - 38.78*rootz*thigh_joint_vel*foot_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootx_vel
    weight: 157.96372182670754
    index: [8]
    power: [1]
  - expr: rootz_vel
    weight: 4.5067602573937924
    index: [9]
    power: [1]
  - expr: rooty_vel
    weight: -1.9572419753115253
    index: [10]
    power: [1]
  - expr: rootx_vel*rootz_vel
    weight: 48.721866733932501
    index: [8, 9]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: 4.0448925174972397
    index: [8, 10]
    power: [1, 1]
  - expr: rootz_vel*rooty_vel
    weight: 84.411841156740749
    index: [9, 10]
    power: [1, 1]
  - expr: rootx_vel*rootz_vel*rooty_vel
    weight: 455.06989657377727
    index: [8, 9, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -13.416845533812591
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -140.10325915396999
    index: [7, 8]
    power: [1, 1]
  - expr: rootz
    weight: 132.34125074471993
    index: [0]
    power: [1]
  - expr: thigh_joint_vel
    weight: -1.8462330095097848
    index: [11]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 4.6530142082671828
    index: [16]
    power: [1]
  - expr: rootz*thigh_joint_vel
    weight: -2.969046101775128
    index: [0, 11]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 13.61545825171201
    index: [0, 16]
    power: [1, 1]
  - expr: thigh_joint_vel*foot_left_joint_vel
    weight: -13.837724009243638
    index: [11, 16]
    power: [1, 1]
  - expr: rootz*thigh_joint_vel*foot_left_joint_vel
    weight: -38.784746767207565
    index: [0, 11, 16]
    power: [1, 1, 1]

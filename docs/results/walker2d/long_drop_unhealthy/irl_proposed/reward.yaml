# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 195
expression: 234.3*rootz + 236.9*rootx_vel + 6*foot_left_joint_vel + 453.5*rootz*rootx_vel + 16.39*rootz*foot_left_joint_vel + 44.21*rootx_vel*foot_left_joint_vel + 99.23*rootz*rootx_vel*foot_left_joint_vel + 641.8*rootx_vel^2 + 176.2*rootx_vel^2*foot_left_joint_vel - 32.95*foot_left_joint - 2.607*foot_joint_vel + 2.758*leg_left_joint_vel - 20.61*foot_left_joint*foot_joint_vel - 39.59*foot_left_joint*leg_left_joint_vel + 50.34*foot_joint_vel*leg_left_joint_vel - 63.03*foot_left_joint*foot_joint_vel*leg_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootz
    weight: 234.3086342875938
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 236.94896470265161
    index: [8]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 6.0004743735267798
    index: [16]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 453.49650625263638
    index: [0, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 16.393489178991587
    index: [0, 16]
    power: [1, 1]
  - expr: rootx_vel*foot_left_joint_vel
    weight: 44.210829736192579
    index: [8, 16]
    power: [1, 1]
  - expr: rootz*rootx_vel*foot_left_joint_vel
    weight: 99.229752562678541
    index: [0, 8, 16]
    power: [1, 1, 1]
  - expr: rootx_vel^2
    weight: 641.77690333119278
    index: [8]
    power: [2]
  - expr: rootx_vel^2*foot_left_joint_vel
    weight: 176.19957132339155
    index: [8, 16]
    power: [2, 1]
  - expr: foot_left_joint
    weight: -32.951983170307514
    index: [7]
    power: [1]
  - expr: foot_joint_vel
    weight: -2.6073064909763022
    index: [13]
    power: [1]
  - expr: leg_left_joint_vel
    weight: 2.7582127434307235
    index: [15]
    power: [1]
  - expr: foot_left_joint*foot_joint_vel
    weight: -20.610037084884905
    index: [7, 13]
    power: [1, 1]
  - expr: foot_left_joint*leg_left_joint_vel
    weight: -39.588449350717362
    index: [7, 15]
    power: [1, 1]
  - expr: foot_joint_vel*leg_left_joint_vel
    weight: 50.341689912911008
    index: [13, 15]
    power: [1, 1]
  - expr: foot_left_joint*foot_joint_vel*leg_left_joint_vel
    weight: -63.026530692602314
    index: [7, 13, 15]
    power: [1, 1, 1]

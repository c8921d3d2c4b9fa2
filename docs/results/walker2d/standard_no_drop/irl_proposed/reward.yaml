# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 167.4*rootx_vel + 3.042*rootz_vel - 2.714*rooty_vel + 36.43*rootx_vel*rootz_vel + 5.036*rootx_vel*rooty_vel + 90.58*rootz_vel*rooty_vel + 453.2*rootx_vel*rootz_vel*rooty_vel - 20.39*foot_left_joint - 158.1*foot_left_joint*rootx_vel + 5.138*foot_joint + 0.3093*leg_joint_vel + 12.38*foot_joint*rootx_vel - 34.38*foot_joint*leg_joint_vel + 17.47*rootx_vel*leg_joint_vel - 230.8*foot_joint*rootx_vel*leg_joint_vel + 473.2*rootx_vel^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootx_vel
    weight: 167.39596010567254
    index: [8]
    power: [1]
  - expr: rootz_vel
    weight: 3.0418279377922151
    index: [9]
    power: [1]
  - expr: rooty_vel
    weight: -2.7138173467263371
    index: [10]
    power: [1]
  - expr: rootx_vel*rootz_vel
    weight: 36.429073551468612
    index: [8, 9]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: 5.0355660760952095
    index: [8, 10]
    power: [1, 1]
  - expr: rootz_vel*rooty_vel
    weight: 90.578363513604302
    index: [9, 10]
    power: [1, 1]
  - expr: rootx_vel*rootz_vel*rooty_vel
    weight: 453.15679361050167
    index: [8, 9, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -20.391545646224984
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -158.10875511874065
    index: [7, 8]
    power: [1, 1]
  - expr: foot_joint
    weight: 5.1384351168179014
    index: [4]
    power: [1]
  - expr: leg_joint_vel
    weight: 0.3093077789695815
    index: [12]
    power: [1]
  - expr: foot_joint*rootx_vel
    weight: 12.37607755588164
    index: [4, 8]
    power: [1, 1]
  - expr: foot_joint*leg_joint_vel
    weight: -34.383420730259232
    index: [4, 12]
    power: [1, 1]
  - expr: rootx_vel*leg_joint_vel
    weight: 17.47252018194612
    index: [8, 12]
    power: [1, 1]
  - expr: foot_joint*rootx_vel*leg_joint_vel
    weight: -230.84584927102392
    index: [4, 8, 12]
    power: [1, 1, 1]
  - expr: rootx_vel^2
    weight: 473.17215209297132
    index: [8]
    power: [2]

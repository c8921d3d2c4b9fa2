# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 195
expression: 236.6*rootx_vel + 5.015*rootz_vel - 3.556*rooty_vel + 75.64*rootx_vel*rootz_vel + 6.115*rootx_vel*rooty_vel + 140.1*rootz_vel*rooty_vel + 706.7*rootx_vel*rootz_vel*rooty_vel - 15.52*foot_left_joint - 209.6*foot_left_joint*rootx_vel + 171.6*rootz - 3.019*thigh_joint_vel + 7.656*foot_left_joint_vel - 4.764*rootz*thigh_joint_vel + 22.36*rootz*foot_left_joint_vel - 25.3*thigh_joint_vel*foot_left_joint_vel - 70.8*rootz*thigh_joint_vel*foot_left_joint_vel + 217.1*foot_left_joint^2 + 175.8*foot_joint^2 + 1228*rootz^2*rooty + 525.5*rootz_vel^2 - 13.01*rootz*leg_joint_vel*foot_left_joint_vel + 7538*rooty*rootx_vel^2 - 16.61*foot_left_joint*foot_left_joint_vel - 156.9*thigh_left_joint*rooty_vel*thigh_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootx_vel
    weight: 236.56684861574817
    index: [8]
    power: [1]
  - expr: rootz_vel
    weight: 5.015372752031289
    index: [9]
    power: [1]
  - expr: rooty_vel
    weight: -3.5561432071539962
    index: [10]
    power: [1]
  - expr: rootx_vel*rootz_vel
    weight: 75.642114612132971
    index: [8, 9]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: 6.1151274484400799
    index: [8, 10]
    power: [1, 1]
  - expr: rootz_vel*rooty_vel
    weight: 140.07213264468567
    index: [9, 10]
    power: [1, 1]
  - expr: rootx_vel*rootz_vel*rooty_vel
    weight: 706.72677145123805
    index: [8, 9, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -15.522505459460698
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -209.64678045588002
    index: [7, 8]
    power: [1, 1]
  - expr: rootz
    weight: 171.6156675951093
    index: [0]
    power: [1]
  - expr: thigh_joint_vel
    weight: -3.0186011670833826
    index: [11]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 7.6562178212260825
    index: [16]
    power: [1]
  - expr: rootz*thigh_joint_vel
    weight: -4.7640305592574208
    index: [0, 11]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 22.361698590497266
    index: [0, 16]
    power: [1, 1]
  - expr: thigh_joint_vel*foot_left_joint_vel
    weight: -25.303164977907088
    index: [11, 16]
    power: [1, 1]
  - expr: rootz*thigh_joint_vel*foot_left_joint_vel
    weight: -70.802905469367616
    index: [0, 11, 16]
    power: [1, 1, 1]
  - expr: foot_left_joint^2
    weight: 217.14450793319526
    index: [7]
    power: [2]
  - expr: foot_joint^2
    weight: 175.81593928706963
    index: [4]
    power: [2]
  - expr: rootz^2*rooty
    weight: 1228.3101619915697
    index: [0, 1]
    power: [2, 1]
  - expr: rootz_vel^2
    weight: 525.49994655648402
    index: [9]
    power: [2]
  - expr: rootz*leg_joint_vel*foot_left_joint_vel
    weight: -13.010079270805781
    index: [0, 12, 16]
    power: [1, 1, 1]
  - expr: rooty*rootx_vel^2
    weight: 7538.3758923004498
    index: [1, 8]
    power: [1, 2]
  - expr: foot_left_joint*foot_left_joint_vel
    weight: -16.605677949730556
    index: [7, 16]
    power: [1, 1]
  - expr: thigh_left_joint*rooty_vel*thigh_joint_vel
    weight: -156.94379530840459
    index: [5, 10, 11]
    power: [1, 1, 1]

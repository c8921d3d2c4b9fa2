# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 195
expression: 211.1*rootx_vel + 4.015*rootz_vel - 2.614*rooty_vel + 57.87*rootx_vel*rootz_vel - 13.62*rootx_vel*rooty_vel + 112*rootz_vel*rooty_vel + 641*rootx_vel*rootz_vel*rooty_vel - 10.41*foot_left_joint - 174*foot_left_joint*rootx_vel + 132.2*rootz - 2.27*thigh_joint_vel + 7.34*foot_left_joint_vel - 3.744*rootz*thigh_joint_vel + 21.18*rootz*foot_left_joint_vel - 22.61*thigh_joint_vel*foot_left_joint_vel - 62.26*rootz*thigh_joint_vel*foot_left_joint_vel + 168.8*foot_left_joint^2 + 132.5*foot_joint^2 + 11.38*rootz*foot_joint*foot_left_joint_vel + 1648*rootz^2*rooty - 182.5*thigh_left_joint*rooty_vel*thigh_joint_vel + 12.99*leg_joint_vel*foot_joint_vel*leg_left_joint_vel + 10.4*rootz*thigh_joint_vel*foot_joint_vel + 5.358*thigh_joint_vel*foot_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootx_vel
    weight: 211.14103641797968
    index: [8]
    power: [1]
  - expr: rootz_vel
    weight: 4.015422337159344
    index: [9]
    power: [1]
  - expr: rooty_vel
    weight: -2.6136899292503841
    index: [10]
    power: [1]
  - expr: rootx_vel*rootz_vel
    weight: 57.87454858447262
    index: [8, 9]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: -13.619041232376818
    index: [8, 10]
    power: [1, 1]
  - expr: rootz_vel*rooty_vel
    weight: 112.00924690454286
    index: [9, 10]
    power: [1, 1]
  - expr: rootx_vel*rootz_vel*rooty_vel
    weight: 640.96280530261822
    index: [8, 9, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -10.413605022013552
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -173.97775619992893
    index: [7, 8]
    power: [1, 1]
  - expr: rootz
    weight: 132.18925059016269
    index: [0]
    power: [1]
  - expr: thigh_joint_vel
    weight: -2.2697832465870036
    index: [11]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 7.3397582686785929
    index: [16]
    power: [1]
  - expr: rootz*thigh_joint_vel
    weight: -3.7442869291002552
    index: [0, 11]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 21.179893926096192
    index: [0, 16]
    power: [1, 1]
  - expr: thigh_joint_vel*foot_left_joint_vel
    weight: -22.614197070653759
    index: [11, 16]
    power: [1, 1]
  - expr: rootz*thigh_joint_vel*foot_left_joint_vel
    weight: -62.264751877938828
    index: [0, 11, 16]
    power: [1, 1, 1]
  - expr: foot_left_joint^2
    weight: 168.83360417179418
    index: [7]
    power: [2]
  - expr: foot_joint^2
    weight: 132.5064313067441
    index: [4]
    power: [2]
  - expr: rootz*foot_joint*foot_left_joint_vel
    weight: 11.3847312439002
    index: [0, 4, 16]
    power: [1, 1, 1]
  - expr: rootz^2*rooty
    weight: 1648.0001749696885
    index: [0, 1]
    power: [2, 1]
  - expr: thigh_left_joint*rooty_vel*thigh_joint_vel
    weight: -182.52419014335572
    index: [5, 10, 11]
    power: [1, 1, 1]
  - expr: leg_joint_vel*foot_joint_vel*leg_left_joint_vel
    weight: 12.988784109942159
    index: [12, 13, 15]
    power: [1, 1, 1]
  - expr: rootz*thigh_joint_vel*foot_joint_vel
    weight: 10.39772362640042
    index: [0, 11, 13]
    power: [1, 1, 1]
  - expr: thigh_joint_vel*foot_joint_vel
    weight: 5.3578799637824979
    index: [11, 13]
    power: [1, 1]

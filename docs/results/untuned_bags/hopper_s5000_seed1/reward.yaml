# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 0.1593*foot_joint - 0.4883*rootz_vel - 67.02*foot_joint*rootz_vel + 246.6*rootz + 233.9*rootx_vel + 0.3257*rootz*foot_joint + 384.7*rootz*rootx_vel + 4.896*foot_joint*rootx_vel + 8.457*rootz*foot_joint*rootx_vel - 0.5943*rootz*rootz_vel - 127.3*rootz*foot_joint*rootz_vel + 120.2*rootz^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.403686725671208, 0.29972439260152189, 2.3627485514488153, 1.6149164423726881, 1.4151180622011159, 7.7334431338821581, 8.0410780844585581, 6.4195766785424313, 10.498630920783819, 15, 15]
  low: [-2.403686725671208, -0.29972439260152189, -2.3627485514488153, -1.6149164423726881, -1.4151180622011159, -7.7334431338821581, -8.0410780844585581, -6.4195766785424313, -10.498630920783819, -15, -15]
  high: [2.403686725671208, 0.29972439260152189, 2.3627485514488153, 1.6149164423726881, 1.4151180622011159, 7.7334431338821581, 8.0410780844585581, 6.4195766785424313, 10.498630920783819, 15, 15]
terms:
  - expr: foot_joint
    weight: 0.15934089496943199
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: -0.48828648096893995
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -67.017499997562439
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 246.63904766952388
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 233.86473248385755
    index: [5]
    power: [1]
  - expr: rootz*foot_joint
    weight: 0.32574457430722076
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootx_vel
    weight: 384.7041203905294
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 4.8956892724880907
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 8.45680624357718
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz*rootz_vel
    weight: -0.59425191480021478
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -127.28708723677832
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 120.21256347909687
    index: [0]
    power: [2]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 47
expression: 1.475*foot_joint - 0.1983*rootz_vel - 69.21*foot_joint*rootz_vel + 207*rootz + 203.3*rootx_vel + 2.792*rootz*foot_joint + 337*rootz*rootx_vel + 6.437*foot_joint*rootx_vel + 11.4*rootz*foot_joint*rootx_vel - 0.1979*rootz*rootz_vel - 134.2*rootz*foot_joint*rootz_vel + 105.5*rootz^2 - 92.36*thigh_joint*foot_joint_vel^2 - 229.9*thigh_joint*rootx_vel + 99.43*thigh_joint^2 - 108.5*thigh_joint^3 - 186.9*rooty^2*thigh_joint - 143.5*thigh_joint^2*leg_joint + 207.9*rootz*rootx_vel^2 - 291.9*rootz*thigh_joint*rootx_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.403686725671208, 0.29972439260152189, 2.3627485514488153, 1.6149164423726881, 1.4151180622011159, 7.7334431338821581, 8.0410780844585581, 6.4195766785424313, 10.498630920783819, 15, 15]
  low: [-2.403686725671208, -0.29972439260152189, -2.3627485514488153, -1.6149164423726881, -1.4151180622011159, -7.7334431338821581, -8.0410780844585581, -6.4195766785424313, -10.498630920783819, -15, -15]
  high: [2.403686725671208, 0.29972439260152189, 2.3627485514488153, 1.6149164423726881, 1.4151180622011159, 7.7334431338821581, 8.0410780844585581, 6.4195766785424313, 10.498630920783819, 15, 15]
terms:
  - expr: foot_joint
    weight: 1.474544642504648
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: -0.19825205144323552
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -69.209050617081914
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 207.01951170883109
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 203.33842225749063
    index: [5]
    power: [1]
  - expr: rootz*foot_joint
    weight: 2.7917439426053248
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootx_vel
    weight: 337.0054733814668
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 6.436913072561234
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 11.401674776439776
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz*rootz_vel
    weight: -0.1979044769486146
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -134.1651036057448
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 105.52537507944592
    index: [0]
    power: [2]
  - expr: thigh_joint*foot_joint_vel^2
    weight: -92.35875610728921
    index: [2, 10]
    power: [1, 2]
  - expr: thigh_joint*rootx_vel
    weight: -229.9304017908625
    index: [2, 5]
    power: [1, 1]
  - expr: thigh_joint^2
    weight: 99.434875891968687
    index: [2]
    power: [2]
  - expr: thigh_joint^3
    weight: -108.46897254071546
    index: [2]
    power: [3]
  - expr: rooty^2*thigh_joint
    weight: -186.90095479760294
    index: [1, 2]
    power: [2, 1]
  - expr: thigh_joint^2*leg_joint
    weight: -143.4684480336264
    index: [2, 3]
    power: [2, 1]
  - expr: rootz*rootx_vel^2
    weight: 207.90810840833674
    index: [0, 5]
    power: [1, 2]
  - expr: rootz*thigh_joint*rootx_vel
    weight: -291.9114235740152
    index: [0, 2, 5]
    power: [1, 1, 1]

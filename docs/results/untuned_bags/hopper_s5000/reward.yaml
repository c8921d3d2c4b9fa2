# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 1.651*foot_joint - 0.05027*rootz_vel - 105.4*foot_joint*rootz_vel + 351*rootz + 302.1*rootx_vel + 2.957*rootz*foot_joint + 500.5*rootz*rootx_vel + 8.257*foot_joint*rootx_vel + 14.19*rootz*foot_joint*rootx_vel + 0.08044*rootz*rootz_vel - 205.5*rootz*foot_joint*rootz_vel + 179.4*rootz^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.403686725671208, 0.29972439260152189, 2.3627485514488153, 1.6149164423726881, 1.4151180622011159, 7.7334431338821581, 8.0410780844585581, 6.4195766785424313, 10.498630920783819, 15, 15]
  low: [-2.403686725671208, -0.29972439260152189, -2.3627485514488153, -1.6149164423726881, -1.4151180622011159, -7.7334431338821581, -8.0410780844585581, -6.4195766785424313, -10.498630920783819, -15, -15]
  high: [2.403686725671208, 0.29972439260152189, 2.3627485514488153, 1.6149164423726881, 1.4151180622011159, 7.7334431338821581, 8.0410780844585581, 6.4195766785424313, 10.498630920783819, 15, 15]
terms:
  - expr: foot_joint
    weight: 1.6508973407615386
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: -0.050273107336607302
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -105.42789515327308
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 350.95367822775
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 302.10879639175056
    index: [5]
    power: [1]
  - expr: rootz*foot_joint
    weight: 2.9573158316667132
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootx_vel
    weight: 500.47900804178818
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 8.2569387266998611
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 14.188602215088759
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz*rootz_vel
    weight: 0.080440311513062385
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -205.49548267282978
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 179.35889133751249
    index: [0]
    power: [2]

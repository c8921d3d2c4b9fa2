# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 2.191*foot_joint - 0.4175*rootz_vel - 84.08*foot_joint*rootz_vel + 284.5*rootz + 254.4*rootx_vel + 4.11*rootz*foot_joint + 417.8*rootz*rootx_vel + 8.221*foot_joint*rootx_vel + 14.77*rootz*foot_joint*rootx_vel - 0.489*rootz*rootz_vel - 161*rootz*foot_joint*rootz_vel + 139.8*rootz^2 - 133.3*thigh_joint*foot_joint_vel^2 - 328.2*thigh_joint*rootx_vel + 158.2*thigh_joint^2 - 169*thigh_joint^3 - 314.7*rooty^2*thigh_joint - 235*thigh_joint^2*leg_joint + 356.7*rootz*rootx_vel^2 - 528.3*rootz*thigh_joint*rootx_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.403686725671208, 0.29972439260152189, 2.3627485514488153, 1.6149164423726881, 1.4151180622011159, 7.7334431338821581, 8.0410780844585581, 6.4195766785424313, 10.498630920783819, 15, 15]
  low: [-2.403686725671208, -0.29972439260152189, -2.3627485514488153, -1.6149164423726881, -1.4151180622011159, -7.7334431338821581, -8.0410780844585581, -6.4195766785424313, -10.498630920783819, -15, -15]
  high: [2.403686725671208, 0.29972439260152189, 2.3627485514488153, 1.6149164423726881, 1.4151180622011159, 7.7334431338821581, 8.0410780844585581, 6.4195766785424313, 10.498630920783819, 15, 15]
terms:
  - expr: foot_joint
    weight: 2.1905274309395351
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: -0.41748234309763571
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -84.084783651923544
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 284.537435257352
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 254.39316288676631
    index: [5]
    power: [1]
  - expr: rootz*foot_joint
    weight: 4.1096410968812922
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootx_vel
    weight: 417.82203087957356
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 8.2214771590863691
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 14.765767640291346
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz*rootz_vel
    weight: -0.4890028445245963
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -160.99752287704138
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 139.81757920550695
    index: [0]
    power: [2]
  - expr: thigh_joint*foot_joint_vel^2
    weight: -133.318440091003
    index: [2, 10]
    power: [1, 2]
  - expr: thigh_joint*rootx_vel
    weight: -328.21738497472307
    index: [2, 5]
    power: [1, 1]
  - expr: thigh_joint^2
    weight: 158.21836725986259
    index: [2]
    power: [2]
  - expr: thigh_joint^3
    weight: -169.01671191979489
    index: [2]
    power: [3]
  - expr: rooty^2*thigh_joint
    weight: -314.68587139454667
    index: [1, 2]
    power: [2, 1]
  - expr: thigh_joint^2*leg_joint
    weight: -235.04683699035661
    index: [2, 3]
    power: [2, 1]
  - expr: rootz*rootx_vel^2
    weight: 356.70617737638463
    index: [0, 5]
    power: [1, 2]
  - expr: rootz*thigh_joint*rootx_vel
    weight: -528.31240017081132
    index: [0, 2, 5]
    power: [1, 1, 1]

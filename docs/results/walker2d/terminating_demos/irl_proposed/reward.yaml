# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 47.33*foot_joint + 2.001*foot_joint_vel - 0.4574*foot_joint*foot_joint_vel + 63.95*foot_joint_vel^2 + 66.25*foot_joint*foot_joint_vel^2 + 5221*rootz - 14.34*rooty - 32.05*foot_left_joint - 21.86*rootz*rooty - 56.1*rootz*foot_left_joint + 48.22*rooty*foot_left_joint + 70.91*rootz*rooty*foot_left_joint - 107.2*thigh_joint + 137.9*thigh_joint*foot_left_joint - 188.8*rootz*thigh_joint + 244.6*rootz*thigh_joint*foot_left_joint
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.2083077192237619, 1.4964943453420059, 2.2920093419803491, 4.335701891176436, 2.2359221346784532, 4.0973381936988922, 4.2217611183818811, 2.1709241337177607, 10.202193064579458, 9.7282493917020325, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.2083077192237619, -1.4964943453420059, -2.2920093419803491, -4.335701891176436, -2.2359221346784532, -4.0973381936988922, -4.2217611183818811, -2.1709241337177607, -10.202193064579458, -9.7282493917020325, -15, -15, -15, -15, -15, -15, -15]
  high: [2.2083077192237619, 1.4964943453420059, 2.2920093419803491, 4.335701891176436, 2.2359221346784532, 4.0973381936988922, 4.2217611183818811, 2.1709241337177607, 10.202193064579458, 9.7282493917020325, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: foot_joint
    weight: 47.325589009773303
    index: [4]
    power: [1]
  - expr: foot_joint_vel
    weight: 2.0013978410871185
    index: [13]
    power: [1]
  - expr: foot_joint*foot_joint_vel
    weight: -0.45736739652689135
    index: [4, 13]
    power: [1, 1]
  - expr: foot_joint_vel^2
    weight: 63.948081608583443
    index: [13]
    power: [2]
  - expr: foot_joint*foot_joint_vel^2
    weight: 66.245841589706288
    index: [4, 13]
    power: [1, 2]
  - expr: rootz
    weight: 5220.590896240531
    index: [0]
    power: [1]
  - expr: rooty
    weight: -14.343812353038015
    index: [1]
    power: [1]
  - expr: foot_left_joint
    weight: -32.050343332953986
    index: [7]
    power: [1]
  - expr: rootz*rooty
    weight: -21.863251493008541
    index: [0, 1]
    power: [1, 1]
  - expr: rootz*foot_left_joint
    weight: -56.100380947158222
    index: [0, 7]
    power: [1, 1]
  - expr: rooty*foot_left_joint
    weight: 48.221133718929124
    index: [1, 7]
    power: [1, 1]
  - expr: rootz*rooty*foot_left_joint
    weight: 70.907867531627303
    index: [0, 1, 7]
    power: [1, 1, 1]
  - expr: thigh_joint
    weight: -107.1505964511238
    index: [2]
    power: [1]
  - expr: thigh_joint*foot_left_joint
    weight: 137.90569668488817
    index: [2, 7]
    power: [1, 1]
  - expr: rootz*thigh_joint
    weight: -188.81822469278029
    index: [0, 2]
    power: [1, 1]
  - expr: rootz*thigh_joint*foot_left_joint
    weight: 244.57716583170904
    index: [0, 2, 7]
    power: [1, 1, 1]

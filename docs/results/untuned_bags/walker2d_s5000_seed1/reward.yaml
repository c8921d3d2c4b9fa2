# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 213.2*rootz + 185.2*rootx_vel + 5.2*foot_left_joint_vel + 430.2*rootz*rootx_vel + 17.84*rootz*foot_left_joint_vel + 33.51*rootx_vel*foot_left_joint_vel + 94.26*rootz*rootx_vel*foot_left_joint_vel - 16.16*foot_left_joint - 55.53*rootz*foot_left_joint - 150.9*foot_left_joint*rootx_vel - 404.9*rootz*foot_left_joint*rootx_vel + 463*rootx_vel^2 - 541.2*foot_left_joint*rootx_vel^2 + 114.1*rootx_vel^2*foot_left_joint_vel + 331.6*rootz^2 + 48.23*rootz^2*foot_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [3.1364419493493489, 18.251063381201355, 4.7728455980650519, 4.3904158593078071, 2.3178085203176626, 4.5887520883083059, 4.4805252099506658, 2.5176619834395577, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-3.1364419493493489, -18.251063381201355, -4.7728455980650519, -4.3904158593078071, -2.3178085203176626, -4.5887520883083059, -4.4805252099506658, -2.5176619834395577, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [3.1364419493493489, 18.251063381201355, 4.7728455980650519, 4.3904158593078071, 2.3178085203176626, 4.5887520883083059, 4.4805252099506658, 2.5176619834395577, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootz
    weight: 213.24721671363412
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 185.24510331534822
    index: [8]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 5.1997249552971745
    index: [16]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 430.17431935574496
    index: [0, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 17.839175170948323
    index: [0, 16]
    power: [1, 1]
  - expr: rootx_vel*foot_left_joint_vel
    weight: 33.509163914834843
    index: [8, 16]
    power: [1, 1]
  - expr: rootz*rootx_vel*foot_left_joint_vel
    weight: 94.257713465276041
    index: [0, 8, 16]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -16.160875736168769
    index: [7]
    power: [1]
  - expr: rootz*foot_left_joint
    weight: -55.530726892207717
    index: [0, 7]
    power: [1, 1]
  - expr: foot_left_joint*rootx_vel
    weight: -150.90315945702369
    index: [7, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint*rootx_vel
    weight: -404.88663126778744
    index: [0, 7, 8]
    power: [1, 1, 1]
  - expr: rootx_vel^2
    weight: 462.99755881945219
    index: [8]
    power: [2]
  - expr: foot_left_joint*rootx_vel^2
    weight: -541.22742495909665
    index: [7, 8]
    power: [1, 2]
  - expr: rootx_vel^2*foot_left_joint_vel
    weight: 114.05182694501963
    index: [8, 16]
    power: [2, 1]
  - expr: rootz^2
    weight: 331.60742852097775
    index: [0]
    power: [2]
  - expr: rootz^2*foot_left_joint_vel
    weight: 48.232341594125501
    index: [0, 16]
    power: [2, 1]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 203.4*rootz + 184.1*rootx_vel + 5.307*foot_left_joint_vel + 427.4*rootz*rootx_vel + 18.16*rootz*foot_left_joint_vel + 31.12*rootx_vel*foot_left_joint_vel + 87.87*rootz*rootx_vel*foot_left_joint_vel - 15.71*foot_left_joint - 53.7*rootz*foot_left_joint - 153.7*foot_left_joint*rootx_vel - 412.9*rootz*foot_left_joint*rootx_vel + 467.7*rootx_vel^2 - 540*foot_left_joint*rootx_vel^2 + 114.9*rootx_vel^2*foot_left_joint_vel + 318.2*rootz^2 + 49.01*rootz^2*foot_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [3.1364419493493489, 18.251063381201355, 4.7728455980650519, 4.3904158593078071, 2.3178085203176626, 4.5887520883083059, 4.4805252099506658, 2.5176619834395577, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-3.1364419493493489, -18.251063381201355, -4.7728455980650519, -4.3904158593078071, -2.3178085203176626, -4.5887520883083059, -4.4805252099506658, -2.5176619834395577, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [3.1364419493493489, 18.251063381201355, 4.7728455980650519, 4.3904158593078071, 2.3178085203176626, 4.5887520883083059, 4.4805252099506658, 2.5176619834395577, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootz
    weight: 203.42231433493848
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 184.05912220357251
    index: [8]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 5.3071309736452701
    index: [16]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 427.42062013835488
    index: [0, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 18.161559617726951
    index: [0, 16]
    power: [1, 1]
  - expr: rootx_vel*foot_left_joint_vel
    weight: 31.117222499918441
    index: [8, 16]
    power: [1, 1]
  - expr: rootz*rootx_vel*foot_left_joint_vel
    weight: 87.871777641507549
    index: [0, 8, 16]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -15.71214350817923
    index: [7]
    power: [1]
  - expr: rootz*foot_left_joint
    weight: -53.703903194942811
    index: [0, 7]
    power: [1, 1]
  - expr: foot_left_joint*rootx_vel
    weight: -153.73463991368476
    index: [7, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint*rootx_vel
    weight: -412.90319642206651
    index: [0, 7, 8]
    power: [1, 1, 1]
  - expr: rootx_vel^2
    weight: 467.69021089572072
    index: [8]
    power: [2]
  - expr: foot_left_joint*rootx_vel^2
    weight: -540.02531383752034
    index: [7, 8]
    power: [1, 2]
  - expr: rootx_vel^2*foot_left_joint_vel
    weight: 114.89479009680181
    index: [8, 16]
    power: [2, 1]
  - expr: rootz^2
    weight: 318.18310510418007
    index: [0]
    power: [2]
  - expr: rootz^2*foot_left_joint_vel
    weight: 49.008428112217125
    index: [0, 16]
    power: [2, 1]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 207.1*rootz + 186*rootx_vel + 5.391*foot_left_joint_vel + 431.9*rootz*rootx_vel + 18.33*rootz*foot_left_joint_vel + 32.09*rootx_vel*foot_left_joint_vel + 90.56*rootz*rootx_vel*foot_left_joint_vel - 16.81*foot_left_joint - 57.29*rootz*foot_left_joint - 154.6*foot_left_joint*rootx_vel - 415.2*rootz*foot_left_joint*rootx_vel + 466.2*rootx_vel^2 - 542.2*foot_left_joint*rootx_vel^2 + 114.1*rootx_vel^2*foot_left_joint_vel + 323.7*rootz^2 + 49.13*rootz^2*foot_left_joint_vel + 167.4*leg_joint*thigh_left_joint + 227.1*thigh_joint*thigh_left_joint + 1164*thigh_left_joint^2*rootx_vel - 237.6*leg_left_joint*rootx_vel + 320.8*foot_left_joint^2*rootx_vel + 460*foot_joint^2*rootx_vel - 962.6*foot_joint*rootx_vel*rootz_vel + 4592*rooty*rootx_vel*leg_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [3.1364419493493489, 18.251063381201355, 4.7728455980650519, 4.3904158593078071, 2.3178085203176626, 4.5887520883083059, 4.4805252099506658, 2.5176619834395577, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-3.1364419493493489, -18.251063381201355, -4.7728455980650519, -4.3904158593078071, -2.3178085203176626, -4.5887520883083059, -4.4805252099506658, -2.5176619834395577, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [3.1364419493493489, 18.251063381201355, 4.7728455980650519, 4.3904158593078071, 2.3178085203176626, 4.5887520883083059, 4.4805252099506658, 2.5176619834395577, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootz
    weight: 207.09184344980815
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 185.963288058513
    index: [8]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 5.3910185125902483
    index: [16]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 431.87175837962286
    index: [0, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 18.331265519162674
    index: [0, 16]
    power: [1, 1]
  - expr: rootx_vel*foot_left_joint_vel
    weight: 32.087404879872921
    index: [8, 16]
    power: [1, 1]
  - expr: rootz*rootx_vel*foot_left_joint_vel
    weight: 90.559411739352086
    index: [0, 8, 16]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -16.814084060730739
    index: [7]
    power: [1]
  - expr: rootz*foot_left_joint
    weight: -57.290813283113934
    index: [0, 7]
    power: [1, 1]
  - expr: foot_left_joint*rootx_vel
    weight: -154.62700986478399
    index: [7, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint*rootx_vel
    weight: -415.2114773416572
    index: [0, 7, 8]
    power: [1, 1, 1]
  - expr: rootx_vel^2
    weight: 466.2339792745297
    index: [8]
    power: [2]
  - expr: foot_left_joint*rootx_vel^2
    weight: -542.19510354668819
    index: [7, 8]
    power: [1, 2]
  - expr: rootx_vel^2*foot_left_joint_vel
    weight: 114.08298478206289
    index: [8, 16]
    power: [2, 1]
  - expr: rootz^2
    weight: 323.724178397179
    index: [0]
    power: [2]
  - expr: rootz^2*foot_left_joint_vel
    weight: 49.125966675513091
    index: [0, 16]
    power: [2, 1]
  - expr: leg_joint*thigh_left_joint
    weight: 167.41725759364564
    index: [3, 5]
    power: [1, 1]
  - expr: thigh_joint*thigh_left_joint
    weight: 227.05730226931854
    index: [2, 5]
    power: [1, 1]
  - expr: thigh_left_joint^2*rootx_vel
    weight: 1164.4777132207867
    index: [5, 8]
    power: [2, 1]
  - expr: leg_left_joint*rootx_vel
    weight: -237.64140509256003
    index: [6, 8]
    power: [1, 1]
  - expr: foot_left_joint^2*rootx_vel
    weight: 320.76235558239125
    index: [7, 8]
    power: [2, 1]
  - expr: foot_joint^2*rootx_vel
    weight: 460.00272699221574
    index: [4, 8]
    power: [2, 1]
  - expr: foot_joint*rootx_vel*rootz_vel
    weight: -962.63206552589804
    index: [4, 8, 9]
    power: [1, 1, 1]
  - expr: rooty*rootx_vel*leg_left_joint_vel
    weight: 4592.3120377931155
    index: [1, 8, 15]
    power: [1, 1, 1]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 0
expression: -0.1064*thigh_joint - 0.2821*foot_left_joint + 2.704*rootx_vel + 0.3362*thigh_joint*foot_left_joint - 10.74*thigh_joint*rootx_vel - 5.76*foot_left_joint*rootx_vel + 26.18*thigh_joint*foot_left_joint*rootx_vel + 1.845*rootz + 0.2838*foot_joint + 0.006719*foot_joint_vel + 0.4666*rootz*foot_joint + 0.0945*rootz*foot_joint_vel + 0.3141*foot_joint*foot_joint_vel + 0.3231*rootz*foot_joint*foot_joint_vel - 2.614*foot_joint^2 - 1.87*rootz*foot_left_joint
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.573169454330106, 14.765724217833821, 4.713362964303017, 4.5357150033486713, 2.5029704732412226, 4.6101144484248211, 4.5043263478999727, 2.3998778120086315, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.573169454330106, -14.765724217833821, -4.713362964303017, -4.5357150033486713, -2.5029704732412226, -4.6101144484248211, -4.5043263478999727, -2.3998778120086315, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.573169454330106, 14.765724217833821, 4.713362964303017, 4.5357150033486713, 2.5029704732412226, 4.6101144484248211, 4.5043263478999727, 2.3998778120086315, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: thigh_joint
    weight: -0.10640445200175656
    index: [2]
    power: [1]
  - expr: foot_left_joint
    weight: -0.28210430818191906
    index: [7]
    power: [1]
  - expr: rootx_vel
    weight: 2.7042769455640818
    index: [8]
    power: [1]
  - expr: thigh_joint*foot_left_joint
    weight: 0.3361762094595046
    index: [2, 7]
    power: [1, 1]
  - expr: thigh_joint*rootx_vel
    weight: -10.73927618620899
    index: [2, 8]
    power: [1, 1]
  - expr: foot_left_joint*rootx_vel
    weight: -5.7601243357701701
    index: [7, 8]
    power: [1, 1]
  - expr: thigh_joint*foot_left_joint*rootx_vel
    weight: 26.182625891501804
    index: [2, 7, 8]
    power: [1, 1, 1]
  - expr: rootz
    weight: 1.8445657886951483
    index: [0]
    power: [1]
  - expr: foot_joint
    weight: 0.28378136185341046
    index: [4]
    power: [1]
  - expr: foot_joint_vel
    weight: 0.0067191280048849123
    index: [13]
    power: [1]
  - expr: rootz*foot_joint
    weight: 0.46655561674770818
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*foot_joint_vel
    weight: 0.094495172601348515
    index: [0, 13]
    power: [1, 1]
  - expr: foot_joint*foot_joint_vel
    weight: 0.31413965670268085
    index: [4, 13]
    power: [1, 1]
  - expr: rootz*foot_joint*foot_joint_vel
    weight: 0.32308784700398896
    index: [0, 4, 13]
    power: [1, 1, 1]
  - expr: foot_joint^2
    weight: -2.6135736165750467
    index: [4]
    power: [2]
  - expr: rootz*foot_left_joint
    weight: -1.869940826464596
    index: [0, 7]
    power: [1, 1]
selection:
  scores: [8.506233341578687, 191.16694064753548, 273.29209804462909, 13.59549557932513, 366.91453572121839, 380.97838667756838, 568.89840519504094, 266.74077721862733, 80.690079556957784, 29.978214316280333, 90.964652705704054, 285.40115036012651, 407.18510061572402, 564.1238859858961, 434.01559672598813, 423.25217635568856]
  expert_feature_expectations: [-166.53935670945688, -244.2412107380411, 174.0506438509168, 42.430128360583545, -27.610569340578259, -49.898393491170175, 8.1906138543664326, 426.6430754631611, 74.628130048198301, 43.159961746327532, 37.150315282739456, 22.264300223152308, -0.96348767124855972, -0.080157729577247899, 46.200830910499548, -107.0369781734577]
  expert_mean_length: 1000
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 1139
  mode: proposed
  feature_scale: [0.11840734475991264, 0.23576072408170962, 0.094674081639262206, 0.053204515342123095, 0.019322884695965405, 0.036583471641379289, 0.0068782458388313332, 0.15177582757795283, 0.24352732598905413, 0.46950655056174367, 0.080847846504906576, 0.18548316396978107, 0.10693179227823447, 0.036557389979202576, 0.063191761589340686, 0.09506598447935305]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 0
expression: 2.665*rootz - 3.263*rooty - 0.1537*thigh_joint + 1.473*leg_joint + 0.41*foot_joint + 0.1074*thigh_left_joint + 1.099*leg_left_joint - 0.4076*foot_left_joint + 3.907*rootx_vel + 0.6744*rootz_vel - 0.04753*rooty_vel + 0.01823*thigh_joint_vel - 0.01588*leg_joint_vel + 0.009707*foot_joint_vel + 0.02062*thigh_left_joint_vel + 0.0184*leg_left_joint_vel - 0.001448*foot_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.573169454330106, 14.765724217833821, 4.713362964303017, 4.5357150033486713, 2.5029704732412226, 4.6101144484248211, 4.5043263478999727, 2.3998778120086315, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.573169454330106, -14.765724217833821, -4.713362964303017, -4.5357150033486713, -2.5029704732412226, -4.6101144484248211, -4.5043263478999727, -2.3998778120086315, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.573169454330106, 14.765724217833821, 4.713362964303017, 4.5357150033486713, 2.5029704732412226, 4.6101144484248211, 4.5043263478999727, 2.3998778120086315, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootz
    weight: 2.6648996642723688
    index: [0]
    power: [1]
  - expr: rooty
    weight: -3.2628265441226589
    index: [1]
    power: [1]
  - expr: thigh_joint
    weight: -0.15372571157635734
    index: [2]
    power: [1]
  - expr: leg_joint
    weight: 1.4727163476961662
    index: [3]
    power: [1]
  - expr: foot_joint
    weight: 0.40998746727536456
    index: [4]
    power: [1]
  - expr: thigh_left_joint
    weight: 0.10740025328475319
    index: [5]
    power: [1]
  - expr: leg_left_joint
    weight: 1.0990916487352003
    index: [6]
    power: [1]
  - expr: foot_left_joint
    weight: -0.40756457740420104
    index: [7]
    power: [1]
  - expr: rootx_vel
    weight: 3.9069502256307262
    index: [8]
    power: [1]
  - expr: rootz_vel
    weight: 0.67439114689791002
    index: [9]
    power: [1]
  - expr: rooty_vel
    weight: -0.047526513221908762
    index: [10]
    power: [1]
  - expr: thigh_joint_vel
    weight: 0.018233167172619014
    index: [11]
    power: [1]
  - expr: leg_joint_vel
    weight: -0.015879680795695749
    index: [12]
    power: [1]
  - expr: foot_joint_vel
    weight: 0.0097073262846794402
    index: [13]
    power: [1]
  - expr: thigh_left_joint_vel
    weight: 0.020621716157200588
    index: [14]
    power: [1]
  - expr: leg_left_joint_vel
    weight: 0.018397242397333823
    index: [15]
    power: [1]
  - expr: foot_left_joint_vel
    weight: -0.0014475868403269283
    index: [16]
    power: [1]
selection:
  scores: [266.74077721862733, 132.57300485211306, 8.506233341578687, 140.38360000421974, 80.690079556957784, 5.489479148394512, 91.510093556495832, 191.16694064753548, 273.29209804462909, 346.70616879860597, 91.443285739706965, 31.073452734818265, 0.16239224708155153, 29.978214316280333, 18.502376509238314, 26.007078765731322, 3.8588806408341068]
  expert_feature_expectations: [426.6430754631611, -7.8902735336687844, -166.53935670945688, -85.346451899497268, 74.628130048198301, -276.98688094430793, -35.230758374265676, -244.2412107380411, 174.0506438509168, -1.5338833949120958, -3.0975936749054447, -7.9582133342724699, -7.369128449127949, 43.159961746327532, -13.466428540817214, -0.15793494648268633, 47.209756579532716]
  expert_mean_length: 1000
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 1139
  mode: linear
  feature_scale: [0.15177582757795283, 0.077661123994985662, 0.11840734475991264, 0.17680880165329094, 0.24352732598905413, 0.14525084977600808, 0.15986943950092955, 0.23576072408170962, 0.094674081639262206, 0.052400070831051138, 0.23281568094853028, 0.25950180151569469, 0.30400627896375493, 0.46950655056174367, 0.24445632141146584, 0.19535382228811324, 0.35457172045254065]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 0
expression: -0.07105*thigh_joint - 0.1884*foot_left_joint + 1.806*rootx_vel + 0.2245*thigh_joint*foot_left_joint - 7.171*thigh_joint*rootx_vel - 3.846*foot_left_joint*rootx_vel + 17.48*thigh_joint*foot_left_joint*rootx_vel + 1.232*rootz - 1.508*rooty - 10.23*rootz*rooty + 4.414*rootz*rootx_vel - 11.17*rooty*rootx_vel - 54.88*rootz*rooty*rootx_vel + 0.1895*foot_joint - 1.745*foot_joint^2 - 1.249*rootz*foot_left_joint
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.573169454330106, 14.765724217833821, 4.713362964303017, 4.5357150033486713, 2.5029704732412226, 4.6101144484248211, 4.5043263478999727, 2.3998778120086315, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.573169454330106, -14.765724217833821, -4.713362964303017, -4.5357150033486713, -2.5029704732412226, -4.6101144484248211, -4.5043263478999727, -2.3998778120086315, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.573169454330106, 14.765724217833821, 4.713362964303017, 4.5357150033486713, 2.5029704732412226, 4.6101144484248211, 4.5043263478999727, 2.3998778120086315, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: thigh_joint
    weight: -0.071047714748037824
    index: [2]
    power: [1]
  - expr: foot_left_joint
    weight: -0.188364923082078
    index: [7]
    power: [1]
  - expr: rootx_vel
    weight: 1.8056828771126989
    index: [8]
    power: [1]
  - expr: thigh_joint*foot_left_joint
    weight: 0.22446947458891287
    index: [2, 7]
    power: [1, 1]
  - expr: thigh_joint*rootx_vel
    weight: -7.1707622822546551
    index: [2, 8]
    power: [1, 1]
  - expr: foot_left_joint*rootx_vel
    weight: -3.8461141711840581
    index: [7, 8]
    power: [1, 1]
  - expr: thigh_joint*foot_left_joint*rootx_vel
    weight: 17.482499093771946
    index: [2, 7, 8]
    power: [1, 1, 1]
  - expr: rootz
    weight: 1.231641924033769
    index: [0]
    power: [1]
  - expr: rooty
    weight: -1.5079869671899799
    index: [1]
    power: [1]
  - expr: rootz*rooty
    weight: -10.229192689929405
    index: [0, 1]
    power: [1, 1]
  - expr: rootz*rootx_vel
    weight: 4.4144929377216133
    index: [0, 8]
    power: [1, 1]
  - expr: rooty*rootx_vel
    weight: -11.166535713730781
    index: [1, 8]
    power: [1, 1]
  - expr: rootz*rooty*rootx_vel
    weight: -54.880251989557671
    index: [0, 1, 8]
    power: [1, 1, 1]
  - expr: foot_joint
    weight: 0.1894847148636033
    index: [4]
    power: [1]
  - expr: foot_joint^2
    weight: -1.7451190179557154
    index: [4]
    power: [2]
  - expr: rootz*foot_left_joint
    weight: -1.2485851854410517
    index: [0, 7]
    power: [1, 1]
selection:
  scores: [7.5483394389618947, 161.27842155833477, 248.42526225965139, 11.509664675440478, 321.82873758800179, 339.42409451584354, 501.43271975801053, 250.38916881405058, 119.65042870771966, 211.63966379201358, 236.88079176099515, 270.98102220599753, 462.86780720181622, 67.489507688505157, 388.75734990122731, 382.07203412416339]
  expert_feature_expectations: [-168.45611355185645, -239.80062476502411, 172.41495230348249, 41.603308008931698, -27.161612059428755, -49.01823293611352, 7.984025629202347, 424.68239805045891, -6.2699044583102825, -5.7512869738867591, 76.05353944188299, -2.7881558061102099, -1.2895342921269373, 70.839374290749703, 47.478517401959373, -105.18750225707088]
  expert_mean_length: 1000
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 1139
  mode: proposed
  feature_scale: [0.11840734475991264, 0.23576072408170962, 0.094674081639262206, 0.053204515342123095, 0.019322884695965405, 0.036583471641379289, 0.0068782458388313332, 0.15177582757795283, 0.077661123994985662, 0.011738640559020942, 0.041575532142475877, 0.006150880542966519, 0.00174950776691896, 0.24352732598905413, 0.063191761589340686, 0.09506598447935305]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (s - offset) / scale
task: half_cheetah
revision: 0
expression: -0.7146*ffoot*bshin_vel*ffoot_vel + 0.9458*bfoot*fshin*rootx_vel + 0.1559*ffoot*bfoot_vel*ffoot_vel - 0.4215*fshin*rootx_vel^2 - 0.5871*rootz*bthigh*fthigh - 0.4326*rootx_vel*bfoot_vel*fshin_vel + 0.3653*bthigh*rootx_vel^2 + 0.48*fshin*rootx_vel*rooty_vel - 0.2583*rootx_vel*bshin_vel*ffoot_vel + 0.5761*bthigh_vel*fshin_vel^2 - 0.7822*bthigh*bshin*bthigh_vel + 0.7084*ffoot*rootx_vel*fshin_vel
state_names: [rootz, rooty, bthigh, bshin, bfoot, fthigh, fshin, ffoot, rootx_vel, rootz_vel, rooty_vel, bthigh_vel, bshin_vel, bfoot_vel, fthigh_vel, fshin_vel, ffoot_vel]
normalizer:
  offset: [-0.043948288353817519, 0.12012415359249455, 0.019853737774457054, 0.010365326137967085, 0.063973554160276933, 0.35407410265887063, 0.016930857630636269, 0.25799247167597683, 5.640514350975562, -0.07674989676309428, -0.090247712233784957, -0.31803258484248842, 0.024388800430834884, 0.23810650477996734, -0.047262379553656891, 0.44488506265622024, 0.17659503756505049]
  scale: [0.049666301640123645, 0.14132574686607227, 0.39035637591685929, 0.36453332908540131, 0.37888982393901244, 0.24182215383552341, 0.48650757641003273, 0.22320239943625306, 1.2165448455722223, 0.60181784196441823, 1.7042951934609183, 12.308591767271194, 9.6427899486689821, 11.429490189229487, 6.9456544482917018, 15.548295478433431, 5.8014478837982901]
terms:
  - expr: ffoot*bshin_vel*ffoot_vel
    weight: -0.71459627613326848
    index: [7, 12, 16]
    power: [1, 1, 1]
  - expr: bfoot*fshin*rootx_vel
    weight: 0.94575389513231589
    index: [4, 6, 8]
    power: [1, 1, 1]
  - expr: ffoot*bfoot_vel*ffoot_vel
    weight: 0.1559262710935192
    index: [7, 13, 16]
    power: [1, 1, 1]
  - expr: fshin*rootx_vel^2
    weight: -0.42149286485293813
    index: [6, 8]
    power: [1, 2]
  - expr: rootz*bthigh*fthigh
    weight: -0.5870887953892594
    index: [0, 2, 5]
    power: [1, 1, 1]
  - expr: rootx_vel*bfoot_vel*fshin_vel
    weight: -0.43256298523848025
    index: [8, 13, 15]
    power: [1, 1, 1]
  - expr: bthigh*rootx_vel^2
    weight: 0.36525957837146295
    index: [2, 8]
    power: [1, 2]
  - expr: fshin*rootx_vel*rooty_vel
    weight: 0.47999629239960151
    index: [6, 8, 10]
    power: [1, 1, 1]
  - expr: rootx_vel*bshin_vel*ffoot_vel
    weight: -0.25831712253864825
    index: [8, 12, 16]
    power: [1, 1, 1]
  - expr: bthigh_vel*fshin_vel^2
    weight: 0.57612341429392488
    index: [11, 15]
    power: [1, 2]
  - expr: bthigh*bshin*bthigh_vel
    weight: -0.78218992070367821
    index: [2, 3, 11]
    power: [1, 1, 1]
  - expr: ffoot*rootx_vel*fshin_vel
    weight: 0.70835651241745134
    index: [7, 8, 15]
    power: [1, 1, 1]
selection:
  scores: [99.563850106668667, 94.886852780937929, 94.031811618091695, 93.960578601186626, 93.495890802402101, 89.666146500710212, 84.135500456198869, 82.954541284857712, 81.990621359016046, 81.412013412925262, 80.485950091073732, 79.935528992826448]
  expert_feature_expectations: [224.18648416236002, -1.7874119177922787, -295.66042281094497, 111.39855722045435, 114.24497764297688, 129.7150069832895, -128.05687612118342, 311.60452726769034, -179.56289109848359, -2.9162465890201044, 80.471397192031134, -110.8461042723679]
  expert_mean_length: 1000
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 1139
  mode: proposed

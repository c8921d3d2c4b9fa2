# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (s - offset) / scale
task: half_cheetah
revision: 0
expression: -0.7146*fthigh + 0.9458*bthigh*fshin + 0.1559*rooty*bshin*rootz_vel - 0.4215*rooty*rootx_vel*rootz_vel - 0.5871*rooty*rootx_vel*bshin_vel - 0.4326*bthigh*fshin*bshin_vel + 0.3653*bshin*fthigh_vel*ffoot_vel + 0.48*bfoot*fshin*rootz_vel - 0.2583*bfoot*fshin*bshin_vel + 0.5761*fshin*rootx_vel*bshin_vel - 0.7822*rootx_vel*bthigh_vel*bshin_vel + 0.7084*bshin_vel*fthigh_vel^2
state_names: [rootz, rooty, bthigh, bshin, bfoot, fthigh, fshin, ffoot, rootx_vel, rootz_vel, rooty_vel, bthigh_vel, bshin_vel, bfoot_vel, fthigh_vel, fshin_vel, ffoot_vel]
normalizer:
  offset: [-0.043948288353817519, 0.12012415359249455, 0.019853737774457054, 0.010365326137967085, 0.063973554160276933, 0.35407410265887063, 0.016930857630636269, 0.25799247167597683, 5.640514350975562, -0.07674989676309428, -0.090247712233784957, -0.31803258484248842, 0.024388800430834884, 0.23810650477996734, -0.047262379553656891, 0.44488506265622024, 0.17659503756505049]
  scale: [0.049666301640123645, 0.14132574686607227, 0.39035637591685929, 0.36453332908540131, 0.37888982393901244, 0.24182215383552341, 0.48650757641003273, 0.22320239943625306, 1.2165448455722223, 0.60181784196441823, 1.7042951934609183, 12.308591767271194, 9.6427899486689821, 11.429490189229487, 6.9456544482917018, 15.548295478433431, 5.8014478837982901]
terms:
  - expr: fthigh
    weight: -0.71459627613326848
    index: [5]
    power: [1]
  - expr: bthigh*fshin
    weight: 0.94575389513231589
    index: [2, 6]
    power: [1, 1]
  - expr: rooty*bshin*rootz_vel
    weight: 0.1559262710935192
    index: [1, 3, 9]
    power: [1, 1, 1]
  - expr: rooty*rootx_vel*rootz_vel
    weight: -0.42149286485293813
    index: [1, 8, 9]
    power: [1, 1, 1]
  - expr: rooty*rootx_vel*bshin_vel
    weight: -0.5870887953892594
    index: [1, 8, 12]
    power: [1, 1, 1]
  - expr: bthigh*fshin*bshin_vel
    weight: -0.43256298523848025
    index: [2, 6, 12]
    power: [1, 1, 1]
  - expr: bshin*fthigh_vel*ffoot_vel
    weight: 0.36525957837146295
    index: [3, 14, 16]
    power: [1, 1, 1]
  - expr: bfoot*fshin*rootz_vel
    weight: 0.47999629239960151
    index: [4, 6, 9]
    power: [1, 1, 1]
  - expr: bfoot*fshin*bshin_vel
    weight: -0.25831712253864825
    index: [4, 6, 12]
    power: [1, 1, 1]
  - expr: fshin*rootx_vel*bshin_vel
    weight: 0.57612341429392488
    index: [6, 8, 12]
    power: [1, 1, 1]
  - expr: rootx_vel*bthigh_vel*bshin_vel
    weight: -0.78218992070367821
    index: [8, 11, 12]
    power: [1, 1, 1]
  - expr: bshin_vel*fthigh_vel^2
    weight: 0.70835651241745134
    index: [12, 14]
    power: [1, 2]
selection:
  scores: [63.591097486208369, 67.885610632040596, 33.466819257994906, 40.820561002880289, 36.049656770058434, 65.632876716111468, 0.21800792583444883, 5.3534461894735204, 59.979730042991847, 57.199995067991722, 60.380223667917356, 64.394612029613796]
  expert_feature_expectations: [1.4642580481449842e-11, -932.46353435126116, 179.62973226346654, -302.38969279597535, -12.517394995611514, -16.701178497675766, -428.34572301594977, 4.5971379644728314, -36.038721958573554, -42.340979654067013, 61.4625881345533, 128.58846887862165]
  expert_mean_length: 1000
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 1139
  mode: random

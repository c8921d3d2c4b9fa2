# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (s - offset) / scale
task: half_cheetah
revision: 12
expression: -0.4994*ffoot*bshin_vel*ffoot_vel - 0.04139*bfoot*fshin*rootx_vel - 0.02848*ffoot*bfoot_vel*ffoot_vel + 0.4574*fshin*rootx_vel^2 - 0.06919*rootz*bthigh*fthigh - 0.3615*rootx_vel*bfoot_vel*fshin_vel + 0.5138*bthigh*rootx_vel^2 + 0.5611*fshin*rootx_vel*rooty_vel + 0.009816*rootx_vel*bshin_vel*ffoot_vel + 0.5744*bthigh_vel*fshin_vel^2 - 0.7621*bthigh*bshin*bthigh_vel + 0.6298*ffoot*rootx_vel*fshin_vel
state_names: [rootz, rooty, bthigh, bshin, bfoot, fthigh, fshin, ffoot, rootx_vel, rootz_vel, rooty_vel, bthigh_vel, bshin_vel, bfoot_vel, fthigh_vel, fshin_vel, ffoot_vel]
normalizer:
  offset: [-0.043948288353817519, 0.12012415359249455, 0.019853737774457054, 0.010365326137967085, 0.063973554160276933, 0.35407410265887063, 0.016930857630636269, 0.25799247167597683, 5.640514350975562, -0.07674989676309428, -0.090247712233784957, -0.31803258484248842, 0.024388800430834884, 0.23810650477996734, -0.047262379553656891, 0.44488506265622024, 0.17659503756505049]
  scale: [0.049666301640123645, 0.14132574686607227, 0.39035637591685929, 0.36453332908540131, 0.37888982393901244, 0.24182215383552341, 0.48650757641003273, 0.22320239943625306, 1.2165448455722223, 0.60181784196441823, 1.7042951934609183, 12.308591767271194, 9.6427899486689821, 11.429490189229487, 6.9456544482917018, 15.548295478433431, 5.8014478837982901]
terms:
  - expr: ffoot*bshin_vel*ffoot_vel
    weight: -0.49937485365873041
    index: [7, 12, 16]
    power: [1, 1, 1]
  - expr: bfoot*fshin*rootx_vel
    weight: -0.041394903566973749
    index: [4, 6, 8]
    power: [1, 1, 1]
  - expr: ffoot*bfoot_vel*ffoot_vel
    weight: -0.028480666610253141
    index: [7, 13, 16]
    power: [1, 1, 1]
  - expr: fshin*rootx_vel^2
    weight: 0.45739584940786782
    index: [6, 8]
    power: [1, 2]
  - expr: rootz*bthigh*fthigh
    weight: -0.06919160742605894
    index: [0, 2, 5]
    power: [1, 1, 1]
  - expr: rootx_vel*bfoot_vel*fshin_vel
    weight: -0.36154818114464504
    index: [8, 13, 15]
    power: [1, 1, 1]
  - expr: bthigh*rootx_vel^2
    weight: 0.51382853793630401
    index: [2, 8]
    power: [1, 2]
  - expr: fshin*rootx_vel*rooty_vel
    weight: 0.5611055888993095
    index: [6, 8, 10]
    power: [1, 1, 1]
  - expr: rootx_vel*bshin_vel*ffoot_vel
    weight: 0.0098157781453590207
    index: [8, 12, 16]
    power: [1, 1, 1]
  - expr: bthigh_vel*fshin_vel^2
    weight: 0.57437642880610928
    index: [11, 15]
    power: [1, 2]
  - expr: bthigh*bshin*bthigh_vel
    weight: -0.76206546342787196
    index: [2, 3, 11]
    power: [1, 1, 1]
  - expr: ffoot*rootx_vel*fshin_vel
    weight: 0.62978268830447759
    index: [7, 8, 15]
    power: [1, 1, 1]

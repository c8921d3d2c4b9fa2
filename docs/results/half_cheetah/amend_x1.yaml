# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (s - offset) / scale
task: half_cheetah
revision: 13
expression: 0.4394*rootz - 0.04874*rooty + 0.2716*bthigh - 0.2631*bshin - 0.2425*bfoot + 0.7987*fthigh + 0.4096*fshin + 0.5865*ffoot + 1.956*rootx_vel + 0.5169*rootz_vel - 0.8095*rooty_vel + 0.6939*bthigh_vel + 0.5788*bshin_vel - 0.4904*bfoot_vel + 0.7409*fthigh_vel - 0.7145*fshin_vel + 0.682*ffoot_vel
state_names: [rootz, rooty, bthigh, bshin, bfoot, fthigh, fshin, ffoot, rootx_vel, rootz_vel, rooty_vel, bthigh_vel, bshin_vel, bfoot_vel, fthigh_vel, fshin_vel, ffoot_vel]
normalizer:
  offset: [-0.043948288353817519, 0.12012415359249455, 0.019853737774457054, 0.010365326137967085, 0.063973554160276933, 0.35407410265887063, 0.016930857630636269, 0.25799247167597683, 5.640514350975562, -0.07674989676309428, -0.090247712233784957, -0.31803258484248842, 0.024388800430834884, 0.23810650477996734, -0.047262379553656891, 0.44488506265622024, 0.17659503756505049]
  scale: [0.049666301640123645, 0.14132574686607227, 0.39035637591685929, 0.36453332908540131, 0.37888982393901244, 0.24182215383552341, 0.48650757641003273, 0.22320239943625306, 1.2165448455722223, 0.60181784196441823, 1.7042951934609183, 12.308591767271194, 9.6427899486689821, 11.429490189229487, 6.9456544482917018, 15.548295478433431, 5.8014478837982901]
terms:
  - expr: rootz
    weight: 0.43943982160832168
    index: [0]
    power: [1]
  - expr: rooty
    weight: -0.0487399820481745
    index: [1]
    power: [1]
  - expr: bthigh
    weight: 0.27156947694051131
    index: [2]
    power: [1]
  - expr: bshin
    weight: -0.26309794759636373
    index: [3]
    power: [1]
  - expr: bfoot
    weight: -0.24246108511722914
    index: [4]
    power: [1]
  - expr: fthigh
    weight: 0.79871512324118898
    index: [5]
    power: [1]
  - expr: fshin
    weight: 0.40963676054407294
    index: [6]
    power: [1]
  - expr: ffoot
    weight: 0.58645425849309862
    index: [7]
    power: [1]
  - expr: rootx_vel
    weight: 1.9563925710719454
    index: [8]
    power: [1]
  - expr: rootz_vel
    weight: 0.51686246904834143
    index: [9]
    power: [1]
  - expr: rooty_vel
    weight: -0.80945741846474117
    index: [10]
    power: [1]
  - expr: bthigh_vel
    weight: 0.69387316496675644
    index: [11]
    power: [1]
  - expr: bshin_vel
    weight: 0.57875913989292238
    index: [12]
    power: [1]
  - expr: bfoot_vel
    weight: -0.49044495664692928
    index: [13]
    power: [1]
  - expr: fthigh_vel
    weight: 0.74087456988861211
    index: [14]
    power: [1]
  - expr: fshin_vel
    weight: -0.71451334911467923
    index: [15]
    power: [1]
  - expr: ffoot_vel
    weight: 0.68197278883815227
    index: [16]
    power: [1]

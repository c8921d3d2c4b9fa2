# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: half_cheetah
revision: 30
expression: 0.1888*bshin - 0.4617*fshin + 10.47*rootx_vel + 6.775*bshin*fshin - 0.5282*bshin*rootx_vel - 0.46*fshin*rootx_vel + 2.559*bshin*fshin*rootx_vel + 0.3266*bthigh - 5.625*bthigh*fshin + 0.02309*bthigh*rootx_vel - 2.211*bthigh*fshin*rootx_vel + 0.5136*ffoot
state_names: [rootz, rooty, bthigh, bshin, bfoot, fthigh, fshin, ffoot, rootx_vel, rootz_vel, rooty_vel, bthigh_vel, bshin_vel, bfoot_vel, fthigh_vel, fshin_vel, ffoot_vel]
normalizer:
  offset: [-0.043948288353817519, 0.12012415359249455, 0.019853737774457054, 0.010365326137967085, 0.063973554160276933, 0.35407410265887063, 0.016930857630636269, 0.25799247167597683, 5.640514350975562, -0.07674989676309428, -0.090247712233784957, -0.31803258484248842, 0.024388800430834884, 0.23810650477996734, -0.047262379553656891, 0.44488506265622024, 0.17659503756505049]
  scale: [0.049666301640123645, 0.14132574686607227, 0.39035637591685929, 0.36453332908540131, 0.37888982393901244, 0.24182215383552341, 0.48650757641003273, 0.22320239943625306, 1.2165448455722223, 0.60181784196441823, 1.7042951934609183, 12.308591767271194, 9.6427899486689821, 11.429490189229487, 6.9456544482917018, 15.548295478433431, 5.8014478837982901]
terms:
  - expr: bshin
    weight: 0.18881330823300163
    index: [3]
    power: [1]
  - expr: fshin
    weight: -0.46170144886024161
    index: [6]
    power: [1]
  - expr: rootx_vel
    weight: 10.47252270060214
    index: [8]
    power: [1]
  - expr: bshin*fshin
    weight: 6.7745621850125195
    index: [3, 6]
    power: [1, 1]
  - expr: bshin*rootx_vel
    weight: -0.52816254880414115
    index: [3, 8]
    power: [1, 1]
  - expr: fshin*rootx_vel
    weight: -0.46000454419143877
    index: [6, 8]
    power: [1, 1]
  - expr: bshin*fshin*rootx_vel
    weight: 2.5586021689137084
    index: [3, 6, 8]
    power: [1, 1, 1]
  - expr: bthigh
    weight: 0.32657135605950116
    index: [2]
    power: [1]
  - expr: bthigh*fshin
    weight: -5.6254356640258063
    index: [2, 6]
    power: [1, 1]
  - expr: bthigh*rootx_vel
    weight: 0.023090661796233362
    index: [2, 8]
    power: [1, 1]
  - expr: bthigh*fshin*rootx_vel
    weight: -2.2114815621968149
    index: [2, 6, 8]
    power: [1, 1, 1]
  - expr: ffoot
    weight: 0.51357059344718026
    index: [7]
    power: [1]

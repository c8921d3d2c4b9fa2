# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (s - offset) / scale
task: half_cheetah
revision: 12
expression: 0.5552*fthigh + 0.345*bthigh*fshin + 0.6443*rooty*bshin*rootz_vel + 1.109*rooty*rootx_vel*rootz_vel - 0.5396*rooty*rootx_vel*bshin_vel - 0.4598*bthigh*fshin*bshin_vel + 0.2022*bshin*fthigh_vel*ffoot_vel + 0.4455*bfoot*fshin*rootz_vel - 0.2827*bfoot*fshin*bshin_vel + 0.3545*fshin*rootx_vel*bshin_vel - 0.4943*rootx_vel*bthigh_vel*bshin_vel + 0.7869*bshin_vel*fthigh_vel^2
state_names: [rootz, rooty, bthigh, bshin, bfoot, fthigh, fshin, ffoot, rootx_vel, rootz_vel, rooty_vel, bthigh_vel, bshin_vel, bfoot_vel, fthigh_vel, fshin_vel, ffoot_vel]
normalizer:
  offset: [-0.043948288353817519, 0.12012415359249455, 0.019853737774457054, 0.010365326137967085, 0.063973554160276933, 0.35407410265887063, 0.016930857630636269, 0.25799247167597683, 5.640514350975562, -0.07674989676309428, -0.090247712233784957, -0.31803258484248842, 0.024388800430834884, 0.23810650477996734, -0.047262379553656891, 0.44488506265622024, 0.17659503756505049]
  scale: [0.049666301640123645, 0.14132574686607227, 0.39035637591685929, 0.36453332908540131, 0.37888982393901244, 0.24182215383552341, 0.48650757641003273, 0.22320239943625306, 1.2165448455722223, 0.60181784196441823, 1.7042951934609183, 12.308591767271194, 9.6427899486689821, 11.429490189229487, 6.9456544482917018, 15.548295478433431, 5.8014478837982901]
terms:
  - expr: fthigh
    weight: 0.5552147012579971
    index: [5]
    power: [1]
  - expr: bthigh*fshin
    weight: 0.34499916010880544
    index: [2, 6]
    power: [1, 1]
  - expr: rooty*bshin*rootz_vel
    weight: 0.64433542344944128
    index: [1, 3, 9]
    power: [1, 1, 1]
  - expr: rooty*rootx_vel*rootz_vel
    weight: 1.1086392310045299
    index: [1, 8, 9]
    power: [1, 1, 1]
  - expr: rooty*rootx_vel*bshin_vel
    weight: -0.53964088228828289
    index: [1, 8, 12]
    power: [1, 1, 1]
  - expr: bthigh*fshin*bshin_vel
    weight: -0.45975353889976578
    index: [2, 6, 12]
    power: [1, 1, 1]
  - expr: bshin*fthigh_vel*ffoot_vel
    weight: 0.20224522235596762
    index: [3, 14, 16]
    power: [1, 1, 1]
  - expr: bfoot*fshin*rootz_vel
    weight: 0.44551680615975786
    index: [4, 6, 9]
    power: [1, 1, 1]
  - expr: bfoot*fshin*bshin_vel
    weight: -0.28267818983810322
    index: [4, 6, 12]
    power: [1, 1, 1]
  - expr: fshin*rootx_vel*bshin_vel
    weight: 0.35448845623944614
    index: [6, 8, 12]
    power: [1, 1, 1]
  - expr: rootx_vel*bthigh_vel*bshin_vel
    weight: -0.49429242810911411
    index: [8, 11, 12]
    power: [1, 1, 1]
  - expr: bshin_vel*fthigh_vel^2
    weight: 0.78693841846747881
    index: [12, 14]
    power: [1, 2]

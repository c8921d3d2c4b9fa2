# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: half_cheetah
revision: 75
expression: -8.04*rootz - 11.95*bthigh + 65.32*rootx_vel + 99.01*rootz*bthigh - 205.7*rootz*rootx_vel - 39.77*bthigh*rootx_vel + 295.1*rootz*bthigh*rootx_vel - 0.919*bthigh_vel + 0.1483*bfoot_vel + 25.13*bthigh_vel*bfoot_vel + 0.2097*fshin_vel + 18.9*fshin_vel^2 + 78.76*rootx_vel^2 + 102.1*fthigh*rootx_vel^2 - 182.7*bthigh*fshin*rootx_vel - 236.7*rootx_vel*bthigh_vel*fshin_vel + 178.6*bshin*fshin*rootx_vel + 198*rootx_vel*bshin_vel*fshin_vel + 103.4*rootx_vel*bthigh_vel^2 - 60.82*bthigh*bthigh_vel*bfoot_vel
state_names: [rootz, rooty, bthigh, bshin, bfoot, fthigh, fshin, ffoot, rootx_vel, rootz_vel, rooty_vel, bthigh_vel, bshin_vel, bfoot_vel, fthigh_vel, fshin_vel, ffoot_vel]
normalizer:
  offset: [0.032798291815815395, 1.4592604011534327, 0.10157097759612044, -0.0071200717248125489, 0.16022445301232446, -0.11546073401526202, -0.024537546481019357, 0.042369611587668943, 2.2281521090707699, 0.27378868119702826, -0.14661684221580451, -2.034825635054311, 1.0352531837220695, -2.552847245469188, 1.134682067344869, 0.70139224778802856, 3.1536663991313141]
  scale: [0.92952480772965806, 3.3244479609043402, 1.1997800487018386, 1.2864219241617516, 1.1037662701765218, 1.4424629031974145, 1.6627048522751797, 0.98363040632980991, 9.1554579787104444, 6.0439407142078716, 11.607546139311326, 32.46406371248402, 40.827788891280079, 34.742834289647867, 39.713579880056699, 44.071490413629391, 31.744860664531398]
  low: [-0.89672651591384267, -1.8651875597509073, -1.0982090711057182, -1.2935419958865642, -0.94354181716419738, -1.5579236372126766, -1.6872423987561991, -0.94126079474214097, -6.9273058696396745, -5.7701520330108433, -11.754162981527131, -34.498889347538331, -39.79253570755801, -37.295681535117055, -38.57889781271183, -43.370098165841362, -28.591194265400084]
  high: [0.96232309954547346, 4.7837083620577729, 1.3013510262979591, 1.2793018524369391, 1.2639907231888463, 1.3270021691821525, 1.6381673057941604, 1.0260000179174789, 11.383610087781214, 6.3177293954048999, 11.460929297095522, 30.429238077429709, 41.863042075002149, 32.189987044178679, 40.848261947401568, 44.77288266141742, 34.898527063662712]
terms:
  - expr: rootz
    weight: -8.0398726242176437
    index: [0]
    power: [1]
  - expr: bthigh
    weight: -11.946842281588166
    index: [2]
    power: [1]
  - expr: rootx_vel
    weight: 65.32149782004835
    index: [8]
    power: [1]
  - expr: rootz*bthigh
    weight: 99.014089396246845
    index: [0, 2]
    power: [1, 1]
  - expr: rootz*rootx_vel
    weight: -205.68433610961475
    index: [0, 8]
    power: [1, 1]
  - expr: bthigh*rootx_vel
    weight: -39.765444044494764
    index: [2, 8]
    power: [1, 1]
  - expr: rootz*bthigh*rootx_vel
    weight: 295.05442316835382
    index: [0, 2, 8]
    power: [1, 1, 1]
  - expr: bthigh_vel
    weight: -0.91901167042303789
    index: [11]
    power: [1]
  - expr: bfoot_vel
    weight: 0.14834660615822767
    index: [13]
    power: [1]
  - expr: bthigh_vel*bfoot_vel
    weight: 25.133266581085845
    index: [11, 13]
    power: [1, 1]
  - expr: fshin_vel
    weight: 0.20967737491997571
    index: [15]
    power: [1]
  - expr: fshin_vel^2
    weight: 18.898590173386225
    index: [15]
    power: [2]
  - expr: rootx_vel^2
    weight: 78.762845903767257
    index: [8]
    power: [2]
  - expr: fthigh*rootx_vel^2
    weight: 102.09306918719425
    index: [5, 8]
    power: [1, 2]
  - expr: bthigh*fshin*rootx_vel
    weight: -182.67616334360116
    index: [2, 6, 8]
    power: [1, 1, 1]
  - expr: rootx_vel*bthigh_vel*fshin_vel
    weight: -236.73293375916867
    index: [8, 11, 15]
    power: [1, 1, 1]
  - expr: bshin*fshin*rootx_vel
    weight: 178.62103420622495
    index: [3, 6, 8]
    power: [1, 1, 1]
  - expr: rootx_vel*bshin_vel*fshin_vel
    weight: 198.00556614449167
    index: [8, 12, 15]
    power: [1, 1, 1]
  - expr: rootx_vel*bthigh_vel^2
    weight: 103.37779184426194
    index: [8, 11]
    power: [1, 2]
  - expr: bthigh*bthigh_vel*bfoot_vel
    weight: -60.821669023608003
    index: [2, 11, 13]
    power: [1, 1, 1]

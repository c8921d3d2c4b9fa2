# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: half_cheetah
revision: 69
expression: -26.63*rootz + 1.281*bthigh + 101.6*rootx_vel + 25.82*rootz*bthigh - 233.4*rootz*rootx_vel - 31.46*bthigh*rootx_vel + 83.54*rootz*bthigh*rootx_vel - 3.425*fshin - 10.48*rootz*fshin - 11.75*bthigh*fshin - 12.84*rootz*bthigh*fshin + 0.7746*ffoot_vel + 25.62*fshin_vel^2 + 228.8*rootx_vel*fshin_vel^2 - 11.87*bthigh_vel*fshin_vel + 8.534*bthigh_vel^2 + 76.5*rootx_vel*bthigh_vel^2 - 112.2*rootx_vel*bthigh_vel*bshin_vel + 34.78*fthigh*rootx_vel + 57.49*rootx_vel^2
state_names: [rootz, rooty, bthigh, bshin, bfoot, fthigh, fshin, ffoot, rootx_vel, rootz_vel, rooty_vel, bthigh_vel, bshin_vel, bfoot_vel, fthigh_vel, fshin_vel, ffoot_vel]
normalizer:
  offset: [0.0095914746328796818, 1.3773905893602674, 0.13450389241863125, 0.011779003617985229, 0.16492512118933839, -0.09964662211037556, -0.068137441257320575, 0.031806347573306359, 2.2404838588457956, 0.3231459990646357, -0.1005180097531273, -2.4468407832698631, 0.71775595826677829, -2.5445136271023046, 1.2288579137788531, 0.40254830642916772, 1.706871479191971]
  scale: [0.89405444344110052, 3.3516637921637402, 1.2468656974133485, 1.2523667962165708, 1.1278531312947453, 1.4406183982098337, 1.7052701201588727, 0.96404270654272395, 8.968428698445658, 6.3955219693238385, 10.58916966690273, 32.003178442261465, 39.101029413552936, 34.84398336720966, 39.213939027538018, 44.189810791507497, 29.420922634331628]
  low: [-0.88446296880822084, -1.9742732028034728, -1.1123618049947173, -1.2405877925985855, -0.96292801010540685, -1.5402650203202093, -1.7734075614161933, -0.93223635896941759, -6.7279448395998624, -6.0723759702592028, -10.689687676655858, -34.450019225531328, -38.383273455286158, -37.388496994311964, -37.985081113759165, -43.78726248507833, -27.714051155139657]
  high: [0.9036459180739802, 4.7290543815240076, 1.3813695898319798, 1.264145799834556, 1.2927782524840836, 1.3409717760994582, 1.6371326789015521, 0.99584905411603031, 11.208912557291454, 6.7186679683884742, 10.488651657149603, 29.556337658991602, 39.818785371819715, 32.299469740107355, 40.442796941316871, 44.592359097936665, 31.127794113523599]
terms:
  - expr: rootz
    weight: -26.630764983019901
    index: [0]
    power: [1]
  - expr: bthigh
    weight: 1.2806659735463566
    index: [2]
    power: [1]
  - expr: rootx_vel
    weight: 101.64081185348567
    index: [8]
    power: [1]
  - expr: rootz*bthigh
    weight: 25.821342807627605
    index: [0, 2]
    power: [1, 1]
  - expr: rootz*rootx_vel
    weight: -233.35591078332729
    index: [0, 8]
    power: [1, 1]
  - expr: bthigh*rootx_vel
    weight: -31.458078673597083
    index: [2, 8]
    power: [1, 1]
  - expr: rootz*bthigh*rootx_vel
    weight: 83.536257146903864
    index: [0, 2, 8]
    power: [1, 1, 1]
  - expr: fshin
    weight: -3.4251065477347526
    index: [6]
    power: [1]
  - expr: rootz*fshin
    weight: -10.481253908566138
    index: [0, 6]
    power: [1, 1]
  - expr: bthigh*fshin
    weight: -11.747762521478617
    index: [2, 6]
    power: [1, 1]
  - expr: rootz*bthigh*fshin
    weight: -12.836532525110275
    index: [0, 2, 6]
    power: [1, 1, 1]
  - expr: ffoot_vel
    weight: 0.77462691461179534
    index: [16]
    power: [1]
  - expr: fshin_vel^2
    weight: 25.624641079484981
    index: [15]
    power: [2]
  - expr: rootx_vel*fshin_vel^2
    weight: 228.84184975799539
    index: [8, 15]
    power: [1, 2]
  - expr: bthigh_vel*fshin_vel
    weight: -11.865846212269657
    index: [11, 15]
    power: [1, 1]
  - expr: bthigh_vel^2
    weight: 8.5336715376917933
    index: [11]
    power: [2]
  - expr: rootx_vel*bthigh_vel^2
    weight: 76.503138431380393
    index: [8, 11]
    power: [1, 2]
  - expr: rootx_vel*bthigh_vel*bshin_vel
    weight: -112.23901503766693
    index: [8, 11, 12]
    power: [1, 1, 1]
  - expr: fthigh*rootx_vel
    weight: 34.779029666688899
    index: [5, 8]
    power: [1, 1]
  - expr: rootx_vel^2
    weight: 57.488648403944055
    index: [8]
    power: [2]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: half_cheetah
revision: 75
expression: 65.42*rootx_vel - 0.6284*rooty_vel + 1.002*ffoot_vel - 46.13*rootx_vel*rooty_vel - 49.4*rootx_vel*ffoot_vel + 2.041*rooty_vel*ffoot_vel - 56.26*rootx_vel*rooty_vel*ffoot_vel - 3.535*ffoot + 37.39*ffoot*rootx_vel + 70.45*rootx_vel^2 + 44.81*ffoot*rootx_vel^2 + 173.5*rootx_vel^3 - 9.822*rooty^3 + 12.61*rootz*rooty^2 + 21.7*fshin*bshin_vel - 14.34*bthigh*fshin - 9.597*fshin*bthigh_vel - 31.86*bshin*fthigh*fshin_vel + 28.9*rootz*fshin*bthigh_vel - 364.1*ffoot*rootz_vel^2
state_names: [rootz, rooty, bthigh, bshin, bfoot, fthigh, fshin, ffoot, rootx_vel, rootz_vel, rooty_vel, bthigh_vel, bshin_vel, bfoot_vel, fthigh_vel, fshin_vel, ffoot_vel]
normalizer:
  offset: [0.14191976382528781, 0.53118452759963131, 0.096280448366822036, 0.024195603174170799, 0.16031508914890891, -0.099903688420942993, 0.031619831439120061, 0.046086396077930913, 3.0299406585416353, 0.34966825839526727, 0.39156445554616504, -2.4485599514884964, 2.0878873827403268, -2.4754848624152999, -1.703285057960862, 0.12775761945112407, 2.0753533623435167]
  scale: [0.73292018857542884, 2.0510780695495763, 1.1856510339671167, 1.2246738959426398, 1.1105344556612855, 1.437221699060705, 1.5557250114138141, 0.98717572294254041, 7.6524771355179375, 6.3140666287626885, 11.292220359733097, 30.567060674285507, 39.152527309819796, 34.897763879228499, 34.560501979743471, 41.94589624695994, 29.832895101299457]
  low: [-0.59100042475014103, -1.5198935419499449, -1.0893705856002946, -1.200478292768469, -0.9502193665123766, -1.537125387481648, -1.5241051799746941, -0.94108932686460955, -4.6225364769763022, -5.9643983703674213, -10.900655904186932, -33.015620625774005, -37.064639927079469, -37.373248741643799, -36.263787037704333, -41.818138627508816, -27.75754173895594]
  high: [0.87483995240071666, 2.5822625971492075, 1.2819314823339387, 1.2488694991168106, 1.2708495448101944, 1.337318010639762, 1.5873448428529342, 1.0332621190204714, 10.682417794059573, 6.6637348871579558, 11.683784815279262, 28.118500722797013, 41.240414692560122, 32.422279016813199, 32.857216921782609, 42.073653866411064, 31.908248463642973]
terms:
  - expr: rootx_vel
    weight: 65.423288069022078
    index: [8]
    power: [1]
  - expr: rooty_vel
    weight: -0.62838373456998065
    index: [10]
    power: [1]
  - expr: ffoot_vel
    weight: 1.0019893143505911
    index: [16]
    power: [1]
  - expr: rootx_vel*rooty_vel
    weight: -46.130385480572876
    index: [8, 10]
    power: [1, 1]
  - expr: rootx_vel*ffoot_vel
    weight: -49.397404759391925
    index: [8, 16]
    power: [1, 1]
  - expr: rooty_vel*ffoot_vel
    weight: 2.0408027448091954
    index: [10, 16]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel*ffoot_vel
    weight: -56.262125384602847
    index: [8, 10, 16]
    power: [1, 1, 1]
  - expr: ffoot
    weight: -3.5352887988583501
    index: [7]
    power: [1]
  - expr: ffoot*rootx_vel
    weight: 37.394533967911897
    index: [7, 8]
    power: [1, 1]
  - expr: rootx_vel^2
    weight: 70.446337441228138
    index: [8]
    power: [2]
  - expr: ffoot*rootx_vel^2
    weight: 44.813273470682375
    index: [7, 8]
    power: [1, 2]
  - expr: rootx_vel^3
    weight: 173.54320605039968
    index: [8]
    power: [3]
  - expr: rooty^3
    weight: -9.8223095473435755
    index: [1]
    power: [3]
  - expr: rootz*rooty^2
    weight: 12.613797270810936
    index: [0, 1]
    power: [1, 2]
  - expr: fshin*bshin_vel
    weight: 21.699079834552336
    index: [6, 12]
    power: [1, 1]
  - expr: bthigh*fshin
    weight: -14.336468297826153
    index: [2, 6]
    power: [1, 1]
  - expr: fshin*bthigh_vel
    weight: -9.5973708772405857
    index: [6, 11]
    power: [1, 1]
  - expr: bshin*fthigh*fshin_vel
    weight: -31.85526055979858
    index: [3, 5, 15]
    power: [1, 1, 1]
  - expr: rootz*fshin*bthigh_vel
    weight: 28.90252789232359
    index: [0, 6, 11]
    power: [1, 1, 1]
  - expr: ffoot*rootz_vel^2
    weight: -364.12019392613706
    index: [7, 9]
    power: [1, 2]

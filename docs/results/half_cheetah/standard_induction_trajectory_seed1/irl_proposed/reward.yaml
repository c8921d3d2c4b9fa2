# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: half_cheetah
revision: 75
expression: 63.96*rootx_vel - 2.101*rooty_vel + 1.505*ffoot_vel - 40.6*rootx_vel*rooty_vel - 38.65*rootx_vel*ffoot_vel - 10.19*rooty_vel*ffoot_vel - 88.55*rootx_vel*rooty_vel*ffoot_vel + 2.607*ffoot + 35.66*ffoot*rootx_vel + 66.36*rootx_vel^2 + 49.43*ffoot*rootx_vel^2 + 172*rootx_vel^3 + 10.72*rootz*rooty^2 - 8.405*rooty^3 + 3.994*rootx_vel*bthigh_vel - 8.572*rootx_vel*bshin_vel - 76.42*fthigh*ffoot_vel^2 - 139.4*bshin*fthigh_vel*ffoot_vel - 208.5*ffoot*fthigh_vel^2 + 289.4*rootz_vel*fthigh_vel^2
state_names: [rootz, rooty, bthigh, bshin, bfoot, fthigh, fshin, ffoot, rootx_vel, rootz_vel, rooty_vel, bthigh_vel, bshin_vel, bfoot_vel, fthigh_vel, fshin_vel, ffoot_vel]
normalizer:
  offset: [0.14191976382528781, 0.53118452759963131, 0.096280448366822036, 0.024195603174170799, 0.16031508914890891, -0.099903688420942993, 0.031619831439120061, 0.046086396077930913, 3.0299406585416353, 0.34966825839526727, 0.39156445554616504, -2.4485599514884964, 2.0878873827403268, -2.4754848624152999, -1.703285057960862, 0.12775761945112407, 2.0753533623435167]
  scale: [0.73292018857542884, 2.0510780695495763, 1.1856510339671167, 1.2246738959426398, 1.1105344556612855, 1.437221699060705, 1.5557250114138141, 0.98717572294254041, 7.6524771355179375, 6.3140666287626885, 11.292220359733097, 30.567060674285507, 39.152527309819796, 34.897763879228499, 34.560501979743471, 41.94589624695994, 29.832895101299457]
  low: [-0.59100042475014103, -1.5198935419499449, -1.0893705856002946, -1.200478292768469, -0.9502193665123766, -1.537125387481648, -1.5241051799746941, -0.94108932686460955, -4.6225364769763022, -5.9643983703674213, -10.900655904186932, -33.015620625774005, -37.064639927079469, -37.373248741643799, -36.263787037704333, -41.818138627508816, -27.75754173895594]
  high: [0.87483995240071666, 2.5822625971492075, 1.2819314823339387, 1.2488694991168106, 1.2708495448101944, 1.337318010639762, 1.5873448428529342, 1.0332621190204714, 10.682417794059573, 6.6637348871579558, 11.683784815279262, 28.118500722797013, 41.240414692560122, 32.422279016813199, 32.857216921782609, 42.073653866411064, 31.908248463642973]
terms:
  - expr: rootx_vel
    weight: 63.957614460864015
    index: [8]
    power: [1]
  - expr: rooty_vel
    weight: -2.1014688007545574
    index: [10]
    power: [1]
  - expr: ffoot_vel
    weight: 1.5051097732981664
    index: [16]
    power: [1]
  - expr: rootx_vel*rooty_vel
    weight: -40.602424016475759
    index: [8, 10]
    power: [1, 1]
  - expr: rootx_vel*ffoot_vel
    weight: -38.649568275837467
    index: [8, 16]
    power: [1, 1]
  - expr: rooty_vel*ffoot_vel
    weight: -10.191622527092983
    index: [10, 16]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel*ffoot_vel
    weight: -88.546788619732339
    index: [8, 10, 16]
    power: [1, 1, 1]
  - expr: ffoot
    weight: 2.6074546491098531
    index: [7]
    power: [1]
  - expr: ffoot*rootx_vel
    weight: 35.664031577196802
    index: [7, 8]
    power: [1, 1]
  - expr: rootx_vel^2
    weight: 66.359722585994703
    index: [8]
    power: [2]
  - expr: ffoot*rootx_vel^2
    weight: 49.429701364700918
    index: [7, 8]
    power: [1, 2]
  - expr: rootx_vel^3
    weight: 172.03807161591331
    index: [8]
    power: [3]
  - expr: rootz*rooty^2
    weight: 10.716579570671046
    index: [0, 1]
    power: [1, 2]
  - expr: rooty^3
    weight: -8.4049520814453675
    index: [1]
    power: [3]
  - expr: rootx_vel*bthigh_vel
    weight: 3.9935538791289487
    index: [8, 11]
    power: [1, 1]
  - expr: rootx_vel*bshin_vel
    weight: -8.571716038672621
    index: [8, 12]
    power: [1, 1]
  - expr: fthigh*ffoot_vel^2
    weight: -76.418455602547041
    index: [5, 16]
    power: [1, 2]
  - expr: bshin*fthigh_vel*ffoot_vel
    weight: -139.43755882827074
    index: [3, 14, 16]
    power: [1, 1, 1]
  - expr: ffoot*fthigh_vel^2
    weight: -208.52132588151829
    index: [7, 14]
    power: [1, 2]
  - expr: rootz_vel*fthigh_vel^2
    weight: 289.3792347176398
    index: [9, 14]
    power: [1, 2]

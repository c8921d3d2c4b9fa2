# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: half_cheetah
revision: 75
expression: 53.79*rootx_vel - 1.769*rooty_vel + 0.6839*ffoot_vel - 19.34*rootx_vel*rooty_vel - 39.7*rootx_vel*ffoot_vel - 45.71*rooty_vel*ffoot_vel - 133.1*rootx_vel*rooty_vel*ffoot_vel - 2.967*ffoot + 29.77*ffoot*rootx_vel + 48.18*rootx_vel^2 + 36.53*ffoot*rootx_vel^2 + 135.9*rootx_vel^3 + 12.59*rootz*rooty^2 - 7.324*rooty^3 + 64.83*rooty^2*bfoot - 17.6*rooty*bfoot - 70.69*bthigh*fthigh*ffoot + 7.025*bshin*ffoot - 44.42*ffoot^2*bfoot_vel + 76.67*rooty*ffoot*bfoot_vel
state_names: [rootz, rooty, bthigh, bshin, bfoot, fthigh, fshin, ffoot, rootx_vel, rootz_vel, rooty_vel, bthigh_vel, bshin_vel, bfoot_vel, fthigh_vel, fshin_vel, ffoot_vel]
normalizer:
  offset: [0.14191976382528781, 0.53118452759963131, 0.096280448366822036, 0.024195603174170799, 0.16031508914890891, -0.099903688420942993, 0.031619831439120061, 0.046086396077930913, 3.0299406585416353, 0.34966825839526727, 0.39156445554616504, -2.4485599514884964, 2.0878873827403268, -2.4754848624152999, -1.703285057960862, 0.12775761945112407, 2.0753533623435167]
  scale: [0.73292018857542884, 2.0510780695495763, 1.1856510339671167, 1.2246738959426398, 1.1105344556612855, 1.437221699060705, 1.5557250114138141, 0.98717572294254041, 7.6524771355179375, 6.3140666287626885, 11.292220359733097, 30.567060674285507, 39.152527309819796, 34.897763879228499, 34.560501979743471, 41.94589624695994, 29.832895101299457]
  low: [-0.59100042475014103, -1.5198935419499449, -1.0893705856002946, -1.200478292768469, -0.9502193665123766, -1.537125387481648, -1.5241051799746941, -0.94108932686460955, -4.6225364769763022, -5.9643983703674213, -10.900655904186932, -33.015620625774005, -37.064639927079469, -37.373248741643799, -36.263787037704333, -41.818138627508816, -27.75754173895594]
  high: [0.87483995240071666, 2.5822625971492075, 1.2819314823339387, 1.2488694991168106, 1.2708495448101944, 1.337318010639762, 1.5873448428529342, 1.0332621190204714, 10.682417794059573, 6.6637348871579558, 11.683784815279262, 28.118500722797013, 41.240414692560122, 32.422279016813199, 32.857216921782609, 42.073653866411064, 31.908248463642973]
terms:
  - expr: rootx_vel
    weight: 53.788939529879215
    index: [8]
    power: [1]
  - expr: rooty_vel
    weight: -1.7689862097093192
    index: [10]
    power: [1]
  - expr: ffoot_vel
    weight: 0.68392554472950984
    index: [16]
    power: [1]
  - expr: rootx_vel*rooty_vel
    weight: -19.336086620791082
    index: [8, 10]
    power: [1, 1]
  - expr: rootx_vel*ffoot_vel
    weight: -39.695059797031661
    index: [8, 16]
    power: [1, 1]
  - expr: rooty_vel*ffoot_vel
    weight: -45.705810721865952
    index: [10, 16]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel*ffoot_vel
    weight: -133.07056470787813
    index: [8, 10, 16]
    power: [1, 1, 1]
  - expr: ffoot
    weight: -2.9672183705404889
    index: [7]
    power: [1]
  - expr: ffoot*rootx_vel
    weight: 29.765620809203732
    index: [7, 8]
    power: [1, 1]
  - expr: rootx_vel^2
    weight: 48.179386378768513
    index: [8]
    power: [2]
  - expr: ffoot*rootx_vel^2
    weight: 36.525135953349995
    index: [7, 8]
    power: [1, 2]
  - expr: rootx_vel^3
    weight: 135.92105611077534
    index: [8]
    power: [3]
  - expr: rootz*rooty^2
    weight: 12.590638867699143
    index: [0, 1]
    power: [1, 2]
  - expr: rooty^3
    weight: -7.3235787075543861
    index: [1]
    power: [3]
  - expr: rooty^2*bfoot
    weight: 64.825120190933035
    index: [1, 4]
    power: [2, 1]
  - expr: rooty*bfoot
    weight: -17.599892888172551
    index: [1, 4]
    power: [1, 1]
  - expr: bthigh*fthigh*ffoot
    weight: -70.688156044374011
    index: [2, 5, 7]
    power: [1, 1, 1]
  - expr: bshin*ffoot
    weight: 7.0252734194253321
    index: [3, 7]
    power: [1, 1]
  - expr: ffoot^2*bfoot_vel
    weight: -44.42213297852404
    index: [7, 13]
    power: [2, 1]
  - expr: rooty*ffoot*bfoot_vel
    weight: 76.667844775558081
    index: [1, 7, 13]
    power: [1, 1, 1]

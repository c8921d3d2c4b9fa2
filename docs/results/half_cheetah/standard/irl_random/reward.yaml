# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: half_cheetah
revision: 75
expression: 1.093*fthigh + 0.5821*bthigh*fshin + 25.46*rooty*bshin*rootz_vel - 26.25*rooty*rootx_vel*rootz_vel + 8.912*rooty*rootx_vel*bshin_vel - 2.961*bthigh*fshin*bshin_vel - 0.6533*bshin*fthigh_vel*ffoot_vel + 3.46*bfoot*fshin*rootz_vel - 0.1347*bfoot*fshin*bshin_vel + 6.775*fshin*rootx_vel*bshin_vel - 9.844*rootx_vel*bthigh_vel*bshin_vel + 8.115*bshin_vel*fthigh_vel^2
state_names: [rootz, rooty, bthigh, bshin, bfoot, fthigh, fshin, ffoot, rootx_vel, rootz_vel, rooty_vel, bthigh_vel, bshin_vel, bfoot_vel, fthigh_vel, fshin_vel, ffoot_vel]
normalizer:
  offset: [0.14191976382528781, 0.53118452759963131, 0.096280448366822036, 0.024195603174170799, 0.16031508914890891, -0.099903688420942993, 0.031619831439120061, 0.046086396077930913, 3.0299406585416353, 0.34966825839526727, 0.39156445554616504, -2.4485599514884964, 2.0878873827403268, -2.4754848624152999, -1.703285057960862, 0.12775761945112407, 2.0753533623435167]
  scale: [0.73292018857542884, 2.0510780695495763, 1.1856510339671167, 1.2246738959426398, 1.1105344556612855, 1.437221699060705, 1.5557250114138141, 0.98717572294254041, 7.6524771355179375, 6.3140666287626885, 11.292220359733097, 30.567060674285507, 39.152527309819796, 34.897763879228499, 34.560501979743471, 41.94589624695994, 29.832895101299457]
  low: [-0.59100042475014103, -1.5198935419499449, -1.0893705856002946, -1.200478292768469, -0.9502193665123766, -1.537125387481648, -1.5241051799746941, -0.94108932686460955, -4.6225364769763022, -5.9643983703674213, -10.900655904186932, -33.015620625774005, -37.064639927079469, -37.373248741643799, -36.263787037704333, -41.818138627508816, -27.75754173895594]
  high: [0.87483995240071666, 2.5822625971492075, 1.2819314823339387, 1.2488694991168106, 1.2708495448101944, 1.337318010639762, 1.5873448428529342, 1.0332621190204714, 10.682417794059573, 6.6637348871579558, 11.683784815279262, 28.118500722797013, 41.240414692560122, 32.422279016813199, 32.857216921782609, 42.073653866411064, 31.908248463642973]
terms:
  - expr: fthigh
    weight: 1.0931821618419331
    index: [5]
    power: [1]
  - expr: bthigh*fshin
    weight: 0.582079887474374
    index: [2, 6]
    power: [1, 1]
  - expr: rooty*bshin*rootz_vel
    weight: 25.456216301083369
    index: [1, 3, 9]
    power: [1, 1, 1]
  - expr: rooty*rootx_vel*rootz_vel
    weight: -26.250797827408825
    index: [1, 8, 9]
    power: [1, 1, 1]
  - expr: rooty*rootx_vel*bshin_vel
    weight: 8.911535452417521
    index: [1, 8, 12]
    power: [1, 1, 1]
  - expr: bthigh*fshin*bshin_vel
    weight: -2.9612578775544742
    index: [2, 6, 12]
    power: [1, 1, 1]
  - expr: bshin*fthigh_vel*ffoot_vel
    weight: -0.65333710135552647
    index: [3, 14, 16]
    power: [1, 1, 1]
  - expr: bfoot*fshin*rootz_vel
    weight: 3.4597371154283518
    index: [4, 6, 9]
    power: [1, 1, 1]
  - expr: bfoot*fshin*bshin_vel
    weight: -0.13468289738381387
    index: [4, 6, 12]
    power: [1, 1, 1]
  - expr: fshin*rootx_vel*bshin_vel
    weight: 6.7753593849032629
    index: [6, 8, 12]
    power: [1, 1, 1]
  - expr: rootx_vel*bthigh_vel*bshin_vel
    weight: -9.8443217658807658
    index: [8, 11, 12]
    power: [1, 1, 1]
  - expr: bshin_vel*fthigh_vel^2
    weight: 8.1154884271751726
    index: [12, 14]
    power: [1, 2]

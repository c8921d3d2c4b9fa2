# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: ant
revision: 75
expression: 4.986*hip_3 + 0.15*hip_2_vel - 0.4138*hip_3_vel - 12.94*hip_3*hip_2_vel - 0.3942*hip_3*hip_3_vel + 111.8*hip_2_vel*hip_3_vel + 217*hip_3*hip_2_vel*hip_3_vel - 3.717*torso_qx - 16.85*torso_qz - 6.661*torso_qx*torso_qz - 198.6*torso_qx*hip_2_vel + 0.5622*torso_qz*hip_2_vel + 1103*torso_qx*torso_qz*hip_2_vel + 1.812*hip_2 - 1.876*hip_4 + 160.4*torso_vx - 2.522*hip_2*hip_4 - 4.759*hip_2*torso_vx + 8.445*hip_4*torso_vx - 242.2*hip_2*hip_4*torso_vx + 193.3*torso_qz*ankle_2_vel^2 - 22.66*torso_qz*hip_1_vel*ankle_2_vel - 9.981*torso_qz^2*hip_4 - 1.163*torso_qz^2*hip_2 + 1.396*torso_qz*hip_4*ankle_4 + 6.107*torso_qz*hip_3*hip_4 - 8.167*torso_qz*hip_2*hip_3 - 8.146*torso_qz*hip_4
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.4970708862381468, 1.4999974476606079, 1.499801428050932, 1.4950239232311249, 1.2200628914349738, 0.94054023762223915, 2.0202864955805073, 1.0054697502587597, 1.9827240400945525, 0.98957549231501041, 2.0261533011162873, 1.0106294594870391, 2.0225085482910523, 12.276856703794785, 5.6502392248584421, 5.1886407264123076, 12.62652655212228, 10.618468670873872, 9.7899961460047944, 20.934707349648424, 20.844513387053116, 24.927707420635034, 17.490924702554718, 23.000037556224999, 23.111809477142256, 23.967035875641479, 20.095948229158129]
  low: [-1.4970708862381468, -1.4999974476606079, -1.499801428050932, -1.4950239232311249, -1.2200628914349738, -0.94054023762223915, -2.0202864955805073, -1.0054697502587597, -1.9827240400945525, -0.98957549231501041, -2.0261533011162873, -1.0106294594870391, -2.0225085482910523, -12.276856703794785, -5.6502392248584421, -5.1886407264123076, -12.62652655212228, -10.618468670873872, -9.7899961460047944, -20.934707349648424, -20.844513387053116, -24.927707420635034, -17.490924702554718, -23.000037556224999, -23.111809477142256, -23.967035875641479, -20.095948229158129]
  high: [1.4970708862381468, 1.4999974476606079, 1.499801428050932, 1.4950239232311249, 1.2200628914349738, 0.94054023762223915, 2.0202864955805073, 1.0054697502587597, 1.9827240400945525, 0.98957549231501041, 2.0261533011162873, 1.0106294594870391, 2.0225085482910523, 12.276856703794785, 5.6502392248584421, 5.1886407264123076, 12.62652655212228, 10.618468670873872, 9.7899961460047944, 20.934707349648424, 20.844513387053116, 24.927707420635034, 17.490924702554718, 23.000037556224999, 23.111809477142256, 23.967035875641479, 20.095948229158129]
terms:
  - expr: hip_3
    weight: 4.9855145269192596
    index: [9]
    power: [1]
  - expr: hip_2_vel
    weight: 0.14998257530406611
    index: [21]
    power: [1]
  - expr: hip_3_vel
    weight: -0.41383889631514664
    index: [23]
    power: [1]
  - expr: hip_3*hip_2_vel
    weight: -12.935796632390094
    index: [9, 21]
    power: [1, 1]
  - expr: hip_3*hip_3_vel
    weight: -0.39415642405000423
    index: [9, 23]
    power: [1, 1]
  - expr: hip_2_vel*hip_3_vel
    weight: 111.75328765554404
    index: [21, 23]
    power: [1, 1]
  - expr: hip_3*hip_2_vel*hip_3_vel
    weight: 217.04397696772477
    index: [9, 21, 23]
    power: [1, 1, 1]
  - expr: torso_qx
    weight: -3.716820525076066
    index: [2]
    power: [1]
  - expr: torso_qz
    weight: -16.852150696886454
    index: [4]
    power: [1]
  - expr: torso_qx*torso_qz
    weight: -6.6612916667133071
    index: [2, 4]
    power: [1, 1]
  - expr: torso_qx*hip_2_vel
    weight: -198.62880011401506
    index: [2, 21]
    power: [1, 1]
  - expr: torso_qz*hip_2_vel
    weight: 0.56222964044662582
    index: [4, 21]
    power: [1, 1]
  - expr: torso_qx*torso_qz*hip_2_vel
    weight: 1102.9812873770761
    index: [2, 4, 21]
    power: [1, 1, 1]
  - expr: hip_2
    weight: 1.8124204864662785
    index: [7]
    power: [1]
  - expr: hip_4
    weight: -1.8756265904913065
    index: [11]
    power: [1]
  - expr: torso_vx
    weight: 160.41518590398425
    index: [13]
    power: [1]
  - expr: hip_2*hip_4
    weight: -2.522223857363604
    index: [7, 11]
    power: [1, 1]
  - expr: hip_2*torso_vx
    weight: -4.7585024747654296
    index: [7, 13]
    power: [1, 1]
  - expr: hip_4*torso_vx
    weight: 8.4451259617030345
    index: [11, 13]
    power: [1, 1]
  - expr: hip_2*hip_4*torso_vx
    weight: -242.15868825256797
    index: [7, 11, 13]
    power: [1, 1, 1]
  - expr: torso_qz*ankle_2_vel^2
    weight: 193.34008536426782
    index: [4, 22]
    power: [1, 2]
  - expr: torso_qz*hip_1_vel*ankle_2_vel
    weight: -22.655603738438057
    index: [4, 19, 22]
    power: [1, 1, 1]
  - expr: torso_qz^2*hip_4
    weight: -9.9812464013708997
    index: [4, 11]
    power: [2, 1]
  - expr: torso_qz^2*hip_2
    weight: -1.1631528102117972
    index: [4, 7]
    power: [2, 1]
  - expr: torso_qz*hip_4*ankle_4
    weight: 1.3957839620932235
    index: [4, 11, 12]
    power: [1, 1, 1]
  - expr: torso_qz*hip_3*hip_4
    weight: 6.1073654855083701
    index: [4, 9, 11]
    power: [1, 1, 1]
  - expr: torso_qz*hip_2*hip_3
    weight: -8.1669050330378923
    index: [4, 7, 9]
    power: [1, 1, 1]
  - expr: torso_qz*hip_4
    weight: -8.1464214247077589
    index: [4, 11]
    power: [1, 1]

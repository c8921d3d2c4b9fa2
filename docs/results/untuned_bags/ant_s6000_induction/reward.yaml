# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: ant
revision: 75
expression: 13.82*hip_3 + 0.1441*hip_2_vel - 0.325*hip_3_vel - 15.8*hip_3*hip_2_vel - 1.158*hip_3*hip_3_vel + 121.1*hip_2_vel*hip_3_vel + 227.9*hip_3*hip_2_vel*hip_3_vel + 0.4095*torso_qx + 10.29*torso_qz + 92.21*torso_qx*torso_qz - 184.7*torso_qx*hip_2_vel + 0.8032*torso_qz*hip_2_vel + 1042*torso_qx*torso_qz*hip_2_vel + 3.594*hip_2 - 2.962*hip_4 + 156.1*torso_vx - 18.48*hip_2*hip_4 - 2.701*hip_2*torso_vx + 7.259*hip_4*torso_vx - 237.8*hip_2*hip_4*torso_vx + 497.6*torso_z*torso_vx + 488.4*ankle_1*torso_vx - 308.3*torso_qz*torso_vx + 754.1*ankle_1*torso_vx^2 + 283.4*hip_1*torso_vx + 355.3*ankle_4*torso_vx - 387.1*torso_qz*hip_1*torso_vx + 62.87*hip_3*torso_vx
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.4970708862381468, 1.4999974476606079, 1.499801428050932, 1.4950239232311249, 1.2200628914349738, 0.94054023762223915, 2.0202864955805073, 1.0054697502587597, 1.9827240400945525, 0.98957549231501041, 2.0261533011162873, 1.0106294594870391, 2.0225085482910523, 12.276856703794785, 5.6502392248584421, 5.1886407264123076, 12.62652655212228, 10.618468670873872, 9.7899961460047944, 20.934707349648424, 20.844513387053116, 24.927707420635034, 17.490924702554718, 23.000037556224999, 23.111809477142256, 23.967035875641479, 20.095948229158129]
  low: [-1.4970708862381468, -1.4999974476606079, -1.499801428050932, -1.4950239232311249, -1.2200628914349738, -0.94054023762223915, -2.0202864955805073, -1.0054697502587597, -1.9827240400945525, -0.98957549231501041, -2.0261533011162873, -1.0106294594870391, -2.0225085482910523, -12.276856703794785, -5.6502392248584421, -5.1886407264123076, -12.62652655212228, -10.618468670873872, -9.7899961460047944, -20.934707349648424, -20.844513387053116, -24.927707420635034, -17.490924702554718, -23.000037556224999, -23.111809477142256, -23.967035875641479, -20.095948229158129]
  high: [1.4970708862381468, 1.4999974476606079, 1.499801428050932, 1.4950239232311249, 1.2200628914349738, 0.94054023762223915, 2.0202864955805073, 1.0054697502587597, 1.9827240400945525, 0.98957549231501041, 2.0261533011162873, 1.0106294594870391, 2.0225085482910523, 12.276856703794785, 5.6502392248584421, 5.1886407264123076, 12.62652655212228, 10.618468670873872, 9.7899961460047944, 20.934707349648424, 20.844513387053116, 24.927707420635034, 17.490924702554718, 23.000037556224999, 23.111809477142256, 23.967035875641479, 20.095948229158129]
terms:
  - expr: hip_3
    weight: 13.815669648298449
    index: [9]
    power: [1]
  - expr: hip_2_vel
    weight: 0.14409335028860046
    index: [21]
    power: [1]
  - expr: hip_3_vel
    weight: -0.32502548847241808
    index: [23]
    power: [1]
  - expr: hip_3*hip_2_vel
    weight: -15.801186458671753
    index: [9, 21]
    power: [1, 1]
  - expr: hip_3*hip_3_vel
    weight: -1.1579288007281421
    index: [9, 23]
    power: [1, 1]
  - expr: hip_2_vel*hip_3_vel
    weight: 121.07312216708543
    index: [21, 23]
    power: [1, 1]
  - expr: hip_3*hip_2_vel*hip_3_vel
    weight: 227.90388162120016
    index: [9, 21, 23]
    power: [1, 1, 1]
  - expr: torso_qx
    weight: 0.40945846708460915
    index: [2]
    power: [1]
  - expr: torso_qz
    weight: 10.289559727940791
    index: [4]
    power: [1]
  - expr: torso_qx*torso_qz
    weight: 92.209232137829517
    index: [2, 4]
    power: [1, 1]
  - expr: torso_qx*hip_2_vel
    weight: -184.70500838703319
    index: [2, 21]
    power: [1, 1]
  - expr: torso_qz*hip_2_vel
    weight: 0.80321200454995501
    index: [4, 21]
    power: [1, 1]
  - expr: torso_qx*torso_qz*hip_2_vel
    weight: 1041.5167448832347
    index: [2, 4, 21]
    power: [1, 1, 1]
  - expr: hip_2
    weight: 3.5939868998045448
    index: [7]
    power: [1]
  - expr: hip_4
    weight: -2.961641652015893
    index: [11]
    power: [1]
  - expr: torso_vx
    weight: 156.12464790388162
    index: [13]
    power: [1]
  - expr: hip_2*hip_4
    weight: -18.476267761652785
    index: [7, 11]
    power: [1, 1]
  - expr: hip_2*torso_vx
    weight: -2.7005660637461273
    index: [7, 13]
    power: [1, 1]
  - expr: hip_4*torso_vx
    weight: 7.2594951426321117
    index: [11, 13]
    power: [1, 1]
  - expr: hip_2*hip_4*torso_vx
    weight: -237.77249164509581
    index: [7, 11, 13]
    power: [1, 1, 1]
  - expr: torso_z*torso_vx
    weight: 497.57703676880658
    index: [0, 13]
    power: [1, 1]
  - expr: ankle_1*torso_vx
    weight: 488.42646907981072
    index: [6, 13]
    power: [1, 1]
  - expr: torso_qz*torso_vx
    weight: -308.28491815472364
    index: [4, 13]
    power: [1, 1]
  - expr: ankle_1*torso_vx^2
    weight: 754.1104625819828
    index: [6, 13]
    power: [1, 2]
  - expr: hip_1*torso_vx
    weight: 283.4266742220824
    index: [5, 13]
    power: [1, 1]
  - expr: ankle_4*torso_vx
    weight: 355.31145293946264
    index: [12, 13]
    power: [1, 1]
  - expr: torso_qz*hip_1*torso_vx
    weight: -387.12411795044221
    index: [4, 5, 13]
    power: [1, 1, 1]
  - expr: hip_3*torso_vx
    weight: 62.867138635237772
    index: [9, 13]
    power: [1, 1]

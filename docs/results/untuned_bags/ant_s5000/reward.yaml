# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: ant
revision: 75
expression: 1.812*torso_qw - 4.227*ankle_3_vel + 0.4393*ankle_4_vel - 7.591*torso_qw*ankle_3_vel + 0.9386*torso_qw*ankle_4_vel + 45.01*ankle_3_vel*ankle_4_vel + 80.51*torso_qw*ankle_3_vel*ankle_4_vel + 0.9666*torso_z + 6.93*hip_1 + 0.1284*torso_vz - 4.536*torso_z*hip_1 + 0.2632*torso_z*torso_vz - 7.597*hip_1*torso_vz - 23.17*torso_z*hip_1*torso_vz - 1.232*ankle_4 - 0.9581*hip_1_vel - 3.125*torso_qw*ankle_4 - 1.86*torso_qw*hip_1_vel - 32*ankle_4*hip_1_vel - 57.32*torso_qw*ankle_4*hip_1_vel - 1.949*torso_qw*ankle_1*hip_2 + 0.9735*torso_qw*ankle_1*hip_4 - 3.378*torso_qw*ankle_3*hip_4 - 0.05021*torso_qw*ankle_2*hip_4 + 0.3224*torso_qw*hip_2*ankle_2 + 0.9628*torso_qw*hip_2*ankle_3 - 1.388*torso_qw*hip_2*hip_3 - 1.712*torso_qw*hip_2*ankle_4
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.4977927208331261, 1.4999745152535691, 1.4992670406440931, 1.4940427407591146, 1.2808884031518488, 0.94078176333686636, 2.0167164926356991, 1.0047657815342457, 1.9952810683137154, 0.98654103710793928, 2.0372474381618861, 1.0091586480638457, 2.0091050326780726, 12.525388638001468, 6.4476161075656471, 5.1645802462195398, 10.258120998812773, 10.857972945765367, 9.0489081676585776, 20.056603293913305, 20.750467552097199, 24.992656992547225, 18.566894472414468, 24.484895853295086, 22.836894647516093, 24.340396447735934, 18.619035518182862]
  low: [-1.4977927208331261, -1.4999745152535691, -1.4992670406440931, -1.4940427407591146, -1.2808884031518488, -0.94078176333686636, -2.0167164926356991, -1.0047657815342457, -1.9952810683137154, -0.98654103710793928, -2.0372474381618861, -1.0091586480638457, -2.0091050326780726, -12.525388638001468, -6.4476161075656471, -5.1645802462195398, -10.258120998812773, -10.857972945765367, -9.0489081676585776, -20.056603293913305, -20.750467552097199, -24.992656992547225, -18.566894472414468, -24.484895853295086, -22.836894647516093, -24.340396447735934, -18.619035518182862]
  high: [1.4977927208331261, 1.4999745152535691, 1.4992670406440931, 1.4940427407591146, 1.2808884031518488, 0.94078176333686636, 2.0167164926356991, 1.0047657815342457, 1.9952810683137154, 0.98654103710793928, 2.0372474381618861, 1.0091586480638457, 2.0091050326780726, 12.525388638001468, 6.4476161075656471, 5.1645802462195398, 10.258120998812773, 10.857972945765367, 9.0489081676585776, 20.056603293913305, 20.750467552097199, 24.992656992547225, 18.566894472414468, 24.484895853295086, 22.836894647516093, 24.340396447735934, 18.619035518182862]
terms:
  - expr: torso_qw
    weight: 1.8118346273322898
    index: [1]
    power: [1]
  - expr: ankle_3_vel
    weight: -4.2266937957629329
    index: [24]
    power: [1]
  - expr: ankle_4_vel
    weight: 0.43932712696121973
    index: [26]
    power: [1]
  - expr: torso_qw*ankle_3_vel
    weight: -7.5910494392537515
    index: [1, 24]
    power: [1, 1]
  - expr: torso_qw*ankle_4_vel
    weight: 0.9385531432518508
    index: [1, 26]
    power: [1, 1]
  - expr: ankle_3_vel*ankle_4_vel
    weight: 45.012861877647403
    index: [24, 26]
    power: [1, 1]
  - expr: torso_qw*ankle_3_vel*ankle_4_vel
    weight: 80.506697520832546
    index: [1, 24, 26]
    power: [1, 1, 1]
  - expr: torso_z
    weight: 0.96662399532697696
    index: [0]
    power: [1]
  - expr: hip_1
    weight: 6.9303767901217475
    index: [5]
    power: [1]
  - expr: torso_vz
    weight: 0.12835926740760592
    index: [15]
    power: [1]
  - expr: torso_z*hip_1
    weight: -4.5358143103498438
    index: [0, 5]
    power: [1, 1]
  - expr: torso_z*torso_vz
    weight: 0.2632408338457391
    index: [0, 15]
    power: [1, 1]
  - expr: hip_1*torso_vz
    weight: -7.5974247630501868
    index: [5, 15]
    power: [1, 1]
  - expr: torso_z*hip_1*torso_vz
    weight: -23.167035881936748
    index: [0, 5, 15]
    power: [1, 1, 1]
  - expr: ankle_4
    weight: -1.2320719418779116
    index: [12]
    power: [1]
  - expr: hip_1_vel
    weight: -0.95805553152317546
    index: [19]
    power: [1]
  - expr: torso_qw*ankle_4
    weight: -3.1247215195651568
    index: [1, 12]
    power: [1, 1]
  - expr: torso_qw*hip_1_vel
    weight: -1.8604946787850669
    index: [1, 19]
    power: [1, 1]
  - expr: ankle_4*hip_1_vel
    weight: -31.998130184443337
    index: [12, 19]
    power: [1, 1]
  - expr: torso_qw*ankle_4*hip_1_vel
    weight: -57.323343734630001
    index: [1, 12, 19]
    power: [1, 1, 1]
  - expr: torso_qw*ankle_1*hip_2
    weight: -1.9494417645421294
    index: [1, 6, 7]
    power: [1, 1, 1]
  - expr: torso_qw*ankle_1*hip_4
    weight: 0.97346433100978558
    index: [1, 6, 11]
    power: [1, 1, 1]
  - expr: torso_qw*ankle_3*hip_4
    weight: -3.3784576036820373
    index: [1, 10, 11]
    power: [1, 1, 1]
  - expr: torso_qw*ankle_2*hip_4
    weight: -0.050213966492680097
    index: [1, 8, 11]
    power: [1, 1, 1]
  - expr: torso_qw*hip_2*ankle_2
    weight: 0.3224201907687303
    index: [1, 7, 8]
    power: [1, 1, 1]
  - expr: torso_qw*hip_2*ankle_3
    weight: 0.96275369900078567
    index: [1, 7, 10]
    power: [1, 1, 1]
  - expr: torso_qw*hip_2*hip_3
    weight: -1.3884574414669826
    index: [1, 7, 9]
    power: [1, 1, 1]
  - expr: torso_qw*hip_2*ankle_4
    weight: -1.7120698773701535
    index: [1, 7, 12]
    power: [1, 1, 1]

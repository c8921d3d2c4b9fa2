# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: ant
revision: 75
expression: 48.58*torso_qw - 3.961*ankle_3_vel + 0.3897*ankle_4_vel - 7.467*torso_qw*ankle_3_vel + 0.6713*torso_qw*ankle_4_vel + 47.69*ankle_3_vel*ankle_4_vel + 85.49*torso_qw*ankle_3_vel*ankle_4_vel + 78.69*torso_z + 6.136*hip_1 + 0.09054*torso_vz + 40.66*torso_z*hip_1 + 0.141*torso_z*torso_vz - 7.91*hip_1*torso_vz - 24.22*torso_z*hip_1*torso_vz - 21.55*ankle_4 - 0.8825*hip_1_vel - 4.201*torso_qw*ankle_4 - 1.75*torso_qw*hip_1_vel - 31.32*ankle_4*hip_1_vel - 56.26*torso_qw*ankle_4*hip_1_vel + 185.2*torso_vx + 0.5547*hip_2 + 6.284*ankle_3 + 2.534*hip_4 + 8.852*ankle_2 - 15.4*torso_qx - 28.87*ankle_1 - 17.15*torso_qz
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.4977927208331261, 1.4999745152535691, 1.4992670406440931, 1.4940427407591146, 1.2808884031518488, 0.94078176333686636, 2.0167164926356991, 1.0047657815342457, 1.9952810683137154, 0.98654103710793928, 2.0372474381618861, 1.0091586480638457, 2.0091050326780726, 12.525388638001468, 6.4476161075656471, 5.1645802462195398, 10.258120998812773, 10.857972945765367, 9.0489081676585776, 20.056603293913305, 20.750467552097199, 24.992656992547225, 18.566894472414468, 24.484895853295086, 22.836894647516093, 24.340396447735934, 18.619035518182862]
  low: [-1.4977927208331261, -1.4999745152535691, -1.4992670406440931, -1.4940427407591146, -1.2808884031518488, -0.94078176333686636, -2.0167164926356991, -1.0047657815342457, -1.9952810683137154, -0.98654103710793928, -2.0372474381618861, -1.0091586480638457, -2.0091050326780726, -12.525388638001468, -6.4476161075656471, -5.1645802462195398, -10.258120998812773, -10.857972945765367, -9.0489081676585776, -20.056603293913305, -20.750467552097199, -24.992656992547225, -18.566894472414468, -24.484895853295086, -22.836894647516093, -24.340396447735934, -18.619035518182862]
  high: [1.4977927208331261, 1.4999745152535691, 1.4992670406440931, 1.4940427407591146, 1.2808884031518488, 0.94078176333686636, 2.0167164926356991, 1.0047657815342457, 1.9952810683137154, 0.98654103710793928, 2.0372474381618861, 1.0091586480638457, 2.0091050326780726, 12.525388638001468, 6.4476161075656471, 5.1645802462195398, 10.258120998812773, 10.857972945765367, 9.0489081676585776, 20.056603293913305, 20.750467552097199, 24.992656992547225, 18.566894472414468, 24.484895853295086, 22.836894647516093, 24.340396447735934, 18.619035518182862]
terms:
  - expr: torso_qw
    weight: 48.58478240713022
    index: [1]
    power: [1]
  - expr: ankle_3_vel
    weight: -3.9606110547923232
    index: [24]
    power: [1]
  - expr: ankle_4_vel
    weight: 0.3896690747704693
    index: [26]
    power: [1]
  - expr: torso_qw*ankle_3_vel
    weight: -7.4669934298723781
    index: [1, 24]
    power: [1, 1]
  - expr: torso_qw*ankle_4_vel
    weight: 0.67132190630500954
    index: [1, 26]
    power: [1, 1]
  - expr: ankle_3_vel*ankle_4_vel
    weight: 47.694042982291784
    index: [24, 26]
    power: [1, 1]
  - expr: torso_qw*ankle_3_vel*ankle_4_vel
    weight: 85.485842551630014
    index: [1, 24, 26]
    power: [1, 1, 1]
  - expr: torso_z
    weight: 78.689141552001558
    index: [0]
    power: [1]
  - expr: hip_1
    weight: 6.1355248446193054
    index: [5]
    power: [1]
  - expr: torso_vz
    weight: 0.090537141725323803
    index: [15]
    power: [1]
  - expr: torso_z*hip_1
    weight: 40.6639739022499
    index: [0, 5]
    power: [1, 1]
  - expr: torso_z*torso_vz
    weight: 0.14099363282294983
    index: [0, 15]
    power: [1, 1]
  - expr: hip_1*torso_vz
    weight: -7.9097877713014579
    index: [5, 15]
    power: [1, 1]
  - expr: torso_z*hip_1*torso_vz
    weight: -24.224428157373922
    index: [0, 5, 15]
    power: [1, 1, 1]
  - expr: ankle_4
    weight: -21.551718226130149
    index: [12]
    power: [1]
  - expr: hip_1_vel
    weight: -0.88248880958077647
    index: [19]
    power: [1]
  - expr: torso_qw*ankle_4
    weight: -4.201299867906739
    index: [1, 12]
    power: [1, 1]
  - expr: torso_qw*hip_1_vel
    weight: -1.749893285266924
    index: [1, 19]
    power: [1, 1]
  - expr: ankle_4*hip_1_vel
    weight: -31.319632929986067
    index: [12, 19]
    power: [1, 1]
  - expr: torso_qw*ankle_4*hip_1_vel
    weight: -56.258867609917381
    index: [1, 12, 19]
    power: [1, 1, 1]
  - expr: torso_vx
    weight: 185.1534552492424
    index: [13]
    power: [1]
  - expr: hip_2
    weight: 0.55472786475418301
    index: [7]
    power: [1]
  - expr: ankle_3
    weight: 6.284368954923818
    index: [10]
    power: [1]
  - expr: hip_4
    weight: 2.5344620039805479
    index: [11]
    power: [1]
  - expr: ankle_2
    weight: 8.8520731050750676
    index: [8]
    power: [1]
  - expr: torso_qx
    weight: -15.395078042653292
    index: [2]
    power: [1]
  - expr: ankle_1
    weight: -28.870118140804955
    index: [6]
    power: [1]
  - expr: torso_qz
    weight: -17.152543003648827
    index: [4]
    power: [1]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: ant_gain.yaml
revision: 75
expression: 94.82*torso_qw - 5.459*ankle_3_vel + 0.3411*ankle_4_vel - 12.07*torso_qw*ankle_3_vel + 0.4888*torso_qw*ankle_4_vel - 257.7*ankle_3_vel*ankle_4_vel - 416.6*torso_qw*ankle_3_vel*ankle_4_vel + 63.24*torso_z + 22.14*hip_1 + 0.05003*torso_vz + 34.15*torso_z*hip_1 - 0.09035*torso_z*torso_vz - 8.081*hip_1*torso_vz - 25.08*torso_z*hip_1*torso_vz - 20.63*ankle_4 - 0.9438*hip_1_vel + 23.58*torso_qw*ankle_4 - 1.917*torso_qw*hip_1_vel - 34.44*ankle_4*hip_1_vel - 60.99*torso_qw*ankle_4*hip_1_vel + 448.6*torso_qw^2*torso_vx + 287.6*torso_qw*torso_vx + 317.7*ankle_4*torso_vx - 589.2*torso_qw*torso_qz*torso_vx + 217.9*hip_1*torso_vx + 139.8*torso_vx - 249.6*torso_qz*torso_vx - 617.5*torso_z*torso_qz*torso_vx
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.4977927208331261, 1.4999745152535691, 1.4992670406440931, 1.4940427407591146, 1.2808884031518488, 0.94078176333686636, 2.0167164926356991, 1.0047657815342457, 1.9952810683137154, 0.98654103710793928, 2.0372474381618861, 1.0091586480638457, 2.0091050326780726, 12.525388638001468, 6.4476161075656471, 5.1645802462195398, 10.258120998812773, 10.857972945765367, 9.0489081676585776, 20.056603293913305, 20.750467552097199, 24.992656992547225, 18.566894472414468, 24.484895853295086, 22.836894647516093, 24.340396447735934, 18.619035518182862]
  low: [-1.4977927208331261, -1.4999745152535691, -1.4992670406440931, -1.4940427407591146, -1.2808884031518488, -0.94078176333686636, -2.0167164926356991, -1.0047657815342457, -1.9952810683137154, -0.98654103710793928, -2.0372474381618861, -1.0091586480638457, -2.0091050326780726, -12.525388638001468, -6.4476161075656471, -5.1645802462195398, -10.258120998812773, -10.857972945765367, -9.0489081676585776, -20.056603293913305, -20.750467552097199, -24.992656992547225, -18.566894472414468, -24.484895853295086, -22.836894647516093, -24.340396447735934, -18.619035518182862]
  high: [1.4977927208331261, 1.4999745152535691, 1.4992670406440931, 1.4940427407591146, 1.2808884031518488, 0.94078176333686636, 2.0167164926356991, 1.0047657815342457, 1.9952810683137154, 0.98654103710793928, 2.0372474381618861, 1.0091586480638457, 2.0091050326780726, 12.525388638001468, 6.4476161075656471, 5.1645802462195398, 10.258120998812773, 10.857972945765367, 9.0489081676585776, 20.056603293913305, 20.750467552097199, 24.992656992547225, 18.566894472414468, 24.484895853295086, 22.836894647516093, 24.340396447735934, 18.619035518182862]
terms:
  - expr: torso_qw
    weight: 94.815046760342568
    index: [1]
    power: [1]
  - expr: ankle_3_vel
    weight: -5.4585650274371051
    index: [24]
    power: [1]
  - expr: ankle_4_vel
    weight: 0.34109398010729114
    index: [26]
    power: [1]
  - expr: torso_qw*ankle_3_vel
    weight: -12.073245192806187
    index: [1, 24]
    power: [1, 1]
  - expr: torso_qw*ankle_4_vel
    weight: 0.48875967600746745
    index: [1, 26]
    power: [1, 1]
  - expr: ankle_3_vel*ankle_4_vel
    weight: -257.66922624348962
    index: [24, 26]
    power: [1, 1]
  - expr: torso_qw*ankle_3_vel*ankle_4_vel
    weight: -416.58082232744636
    index: [1, 24, 26]
    power: [1, 1, 1]
  - expr: torso_z
    weight: 63.242674381889643
    index: [0]
    power: [1]
  - expr: hip_1
    weight: 22.139392996067464
    index: [5]
    power: [1]
  - expr: torso_vz
    weight: 0.050033035384771968
    index: [15]
    power: [1]
  - expr: torso_z*hip_1
    weight: 34.151173246865824
    index: [0, 5]
    power: [1, 1]
  - expr: torso_z*torso_vz
    weight: -0.090348320807711782
    index: [0, 15]
    power: [1, 1]
  - expr: hip_1*torso_vz
    weight: -8.080534128594941
    index: [5, 15]
    power: [1, 1]
  - expr: torso_z*hip_1*torso_vz
    weight: -25.08216341939838
    index: [0, 5, 15]
    power: [1, 1, 1]
  - expr: ankle_4
    weight: -20.626777045561301
    index: [12]
    power: [1]
  - expr: hip_1_vel
    weight: -0.94378950128825689
    index: [19]
    power: [1]
  - expr: torso_qw*ankle_4
    weight: 23.580231431887391
    index: [1, 12]
    power: [1, 1]
  - expr: torso_qw*hip_1_vel
    weight: -1.9166169271872326
    index: [1, 19]
    power: [1, 1]
  - expr: ankle_4*hip_1_vel
    weight: -34.436194240136089
    index: [12, 19]
    power: [1, 1]
  - expr: torso_qw*ankle_4*hip_1_vel
    weight: -60.994108541582989
    index: [1, 12, 19]
    power: [1, 1, 1]
  - expr: torso_qw^2*torso_vx
    weight: 448.61853364872229
    index: [1, 13]
    power: [2, 1]
  - expr: torso_qw*torso_vx
    weight: 287.64119678845179
    index: [1, 13]
    power: [1, 1]
  - expr: ankle_4*torso_vx
    weight: 317.72356847263092
    index: [12, 13]
    power: [1, 1]
  - expr: torso_qw*torso_qz*torso_vx
    weight: -589.21420907238314
    index: [1, 4, 13]
    power: [1, 1, 1]
  - expr: hip_1*torso_vx
    weight: 217.87071636056368
    index: [5, 13]
    power: [1, 1]
  - expr: torso_vx
    weight: 139.81689372238804
    index: [13]
    power: [1]
  - expr: torso_qz*torso_vx
    weight: -249.63368477687982
    index: [4, 13]
    power: [1, 1]
  - expr: torso_z*torso_qz*torso_vx
    weight: -617.45808636859647
    index: [0, 4, 13]
    power: [1, 1, 1]

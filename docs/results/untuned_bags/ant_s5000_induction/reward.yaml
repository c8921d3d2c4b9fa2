# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: ant
revision: 75
expression: 89.67*torso_qw - 3.386*ankle_3_vel + 0.3046*ankle_4_vel - 5.161*torso_qw*ankle_3_vel + 0.5495*torso_qw*ankle_4_vel - 98.43*ankle_3_vel*ankle_4_vel - 136.3*torso_qw*ankle_3_vel*ankle_4_vel + 65.64*torso_z + 20.64*hip_1 + 0.03621*torso_vz + 36.51*torso_z*hip_1 - 0.115*torso_z*torso_vz - 8.063*hip_1*torso_vz - 24.95*torso_z*hip_1*torso_vz - 18.6*ankle_4 - 0.9202*hip_1_vel + 20.01*torso_qw*ankle_4 - 1.8*torso_qw*hip_1_vel - 34.7*ankle_4*hip_1_vel - 61.32*torso_qw*ankle_4*hip_1_vel + 186.4*torso_vx + 293.1*hip_1*torso_vx + 333.4*ankle_4*torso_vx - 360.1*torso_qz*torso_vx + 331.8*ankle_1*torso_vx + 541.6*hip_1*ankle_1*torso_vx + 190.6*hip_3^2*torso_vx + 64.67*hip_3*torso_vx
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.4977927208331261, 1.4999745152535691, 1.4992670406440931, 1.4940427407591146, 1.2808884031518488, 0.94078176333686636, 2.0167164926356991, 1.0047657815342457, 1.9952810683137154, 0.98654103710793928, 2.0372474381618861, 1.0091586480638457, 2.0091050326780726, 12.525388638001468, 6.4476161075656471, 5.1645802462195398, 10.258120998812773, 10.857972945765367, 9.0489081676585776, 20.056603293913305, 20.750467552097199, 24.992656992547225, 18.566894472414468, 24.484895853295086, 22.836894647516093, 24.340396447735934, 18.619035518182862]
  low: [-1.4977927208331261, -1.4999745152535691, -1.4992670406440931, -1.4940427407591146, -1.2808884031518488, -0.94078176333686636, -2.0167164926356991, -1.0047657815342457, -1.9952810683137154, -0.98654103710793928, -2.0372474381618861, -1.0091586480638457, -2.0091050326780726, -12.525388638001468, -6.4476161075656471, -5.1645802462195398, -10.258120998812773, -10.857972945765367, -9.0489081676585776, -20.056603293913305, -20.750467552097199, -24.992656992547225, -18.566894472414468, -24.484895853295086, -22.836894647516093, -24.340396447735934, -18.619035518182862]
  high: [1.4977927208331261, 1.4999745152535691, 1.4992670406440931, 1.4940427407591146, 1.2808884031518488, 0.94078176333686636, 2.0167164926356991, 1.0047657815342457, 1.9952810683137154, 0.98654103710793928, 2.0372474381618861, 1.0091586480638457, 2.0091050326780726, 12.525388638001468, 6.4476161075656471, 5.1645802462195398, 10.258120998812773, 10.857972945765367, 9.0489081676585776, 20.056603293913305, 20.750467552097199, 24.992656992547225, 18.566894472414468, 24.484895853295086, 22.836894647516093, 24.340396447735934, 18.619035518182862]
terms:
  - expr: torso_qw
    weight: 89.667116684571013
    index: [1]
    power: [1]
  - expr: ankle_3_vel
    weight: -3.3856192536963259
    index: [24]
    power: [1]
  - expr: ankle_4_vel
    weight: 0.30455975199829766
    index: [26]
    power: [1]
  - expr: torso_qw*ankle_3_vel
    weight: -5.1612003814183645
    index: [1, 24]
    power: [1, 1]
  - expr: torso_qw*ankle_4_vel
    weight: 0.54954584004412377
    index: [1, 26]
    power: [1, 1]
  - expr: ankle_3_vel*ankle_4_vel
    weight: -98.434904029883384
    index: [24, 26]
    power: [1, 1]
  - expr: torso_qw*ankle_3_vel*ankle_4_vel
    weight: -136.26844287011934
    index: [1, 24, 26]
    power: [1, 1, 1]
  - expr: torso_z
    weight: 65.644721666357597
    index: [0]
    power: [1]
  - expr: hip_1
    weight: 20.635492461361324
    index: [5]
    power: [1]
  - expr: torso_vz
    weight: 0.036207342134404533
    index: [15]
    power: [1]
  - expr: torso_z*hip_1
    weight: 36.511876479080698
    index: [0, 5]
    power: [1, 1]
  - expr: torso_z*torso_vz
    weight: -0.1150019982289386
    index: [0, 15]
    power: [1, 1]
  - expr: hip_1*torso_vz
    weight: -8.0625497928283441
    index: [5, 15]
    power: [1, 1]
  - expr: torso_z*hip_1*torso_vz
    weight: -24.954319436447147
    index: [0, 5, 15]
    power: [1, 1, 1]
  - expr: ankle_4
    weight: -18.601984206473816
    index: [12]
    power: [1]
  - expr: hip_1_vel
    weight: -0.92022413009548365
    index: [19]
    power: [1]
  - expr: torso_qw*ankle_4
    weight: 20.009575054846859
    index: [1, 12]
    power: [1, 1]
  - expr: torso_qw*hip_1_vel
    weight: -1.799849881490927
    index: [1, 19]
    power: [1, 1]
  - expr: ankle_4*hip_1_vel
    weight: -34.70087304566443
    index: [12, 19]
    power: [1, 1]
  - expr: torso_qw*ankle_4*hip_1_vel
    weight: -61.322881028226831
    index: [1, 12, 19]
    power: [1, 1, 1]
  - expr: torso_vx
    weight: 186.39490803367252
    index: [13]
    power: [1]
  - expr: hip_1*torso_vx
    weight: 293.14447746576963
    index: [5, 13]
    power: [1, 1]
  - expr: ankle_4*torso_vx
    weight: 333.43206037369038
    index: [12, 13]
    power: [1, 1]
  - expr: torso_qz*torso_vx
    weight: -360.1218064334081
    index: [4, 13]
    power: [1, 1]
  - expr: ankle_1*torso_vx
    weight: 331.80822985071495
    index: [6, 13]
    power: [1, 1]
  - expr: hip_1*ankle_1*torso_vx
    weight: 541.58821778930098
    index: [5, 6, 13]
    power: [1, 1, 1]
  - expr: hip_3^2*torso_vx
    weight: 190.60905587401149
    index: [9, 13]
    power: [2, 1]
  - expr: hip_3*torso_vx
    weight: 64.670382090069907
    index: [9, 13]
    power: [1, 1]

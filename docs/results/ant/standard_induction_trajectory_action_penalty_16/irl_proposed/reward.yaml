# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: ant
revision: 75
expression: -4.759*ankle_3_vel + 0.5333*ankle_4_vel - 81.04*ankle_3_vel^2 + 107.6*ankle_3_vel*ankle_4_vel - 130.6*ankle_3_vel^2*ankle_4_vel - 6.903*ankle_1 + 0.1053*torso_vz + 0.2593*torso_wx + 8.907*ankle_1*torso_vz + 5.522*ankle_1*torso_wx + 134.5*torso_vz*torso_wx + 386.1*ankle_1*torso_vz*torso_wx + 64.48*torso_z + 0.1443*torso_z*torso_vz + 0.4874*torso_z*torso_wx + 375.9*torso_z*torso_vz*torso_wx - 1.539*hip_2 + 162*torso_vx - 8.034*hip_2*torso_vx - 12.3*torso_z*ankle_4_vel + 42.4*torso_qz*hip_1_vel*ankle_2_vel - 8.285*torso_qz*ankle_2_vel*ankle_3_vel - 1.325*torso_qw*hip_2*ankle_4 + 0.8935*torso_qw*hip_4*ankle_4 - 12.26*hip_4*ankle_4^2 - 0.5138*torso_qw*ankle_3*hip_4 + 3.069*torso_qw*hip_2*ankle_3 + 10.41*hip_2*ankle_4^2
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
  low: [-1.4981953032474058, -1.4999571925387869, -1.4927099821902543, -1.4327330470596036, -1.2755967647728694, -0.92964895094632827, -2.0174852571876851, -1.0082051802185745, -1.9386163005560815, -0.98081467549034951, -2.0319146228218528, -1.011263092418615, -2.0186479662412204, -12.137231010050929, -5.6966751873355577, -5.1724459640626943, -10.422110076113604, -10.741362013958677, -8.0653670983948658, -19.397799568827445, -20.751893483607908, -25.714939569526841, -16.505148726153944, -22.876465446370684, -23.18323435024606, -24.098925841470372, -20.388079049162791]
  high: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
terms:
  - expr: ankle_3_vel
    weight: -4.7586835583071894
    index: [24]
    power: [1]
  - expr: ankle_4_vel
    weight: 0.53328256607881941
    index: [26]
    power: [1]
  - expr: ankle_3_vel^2
    weight: -81.040853895521408
    index: [24]
    power: [2]
  - expr: ankle_3_vel*ankle_4_vel
    weight: 107.63928331480761
    index: [24, 26]
    power: [1, 1]
  - expr: ankle_3_vel^2*ankle_4_vel
    weight: -130.62770323349486
    index: [24, 26]
    power: [2, 1]
  - expr: ankle_1
    weight: -6.9032324353057932
    index: [6]
    power: [1]
  - expr: torso_vz
    weight: 0.10526703795960846
    index: [15]
    power: [1]
  - expr: torso_wx
    weight: 0.25927291756182846
    index: [16]
    power: [1]
  - expr: ankle_1*torso_vz
    weight: 8.9073933618518701
    index: [6, 15]
    power: [1, 1]
  - expr: ankle_1*torso_wx
    weight: 5.5218993286404014
    index: [6, 16]
    power: [1, 1]
  - expr: torso_vz*torso_wx
    weight: 134.45023024333511
    index: [15, 16]
    power: [1, 1]
  - expr: ankle_1*torso_vz*torso_wx
    weight: 386.0975224692607
    index: [6, 15, 16]
    power: [1, 1, 1]
  - expr: torso_z
    weight: 64.47857173355716
    index: [0]
    power: [1]
  - expr: torso_z*torso_vz
    weight: 0.14429110139514278
    index: [0, 15]
    power: [1, 1]
  - expr: torso_z*torso_wx
    weight: 0.4873917910306777
    index: [0, 16]
    power: [1, 1]
  - expr: torso_z*torso_vz*torso_wx
    weight: 375.86406747399769
    index: [0, 15, 16]
    power: [1, 1, 1]
  - expr: hip_2
    weight: -1.5386382779659979
    index: [7]
    power: [1]
  - expr: torso_vx
    weight: 161.9619005441734
    index: [13]
    power: [1]
  - expr: hip_2*torso_vx
    weight: -8.0340802291209918
    index: [7, 13]
    power: [1, 1]
  - expr: torso_z*ankle_4_vel
    weight: -12.302261919335347
    index: [0, 26]
    power: [1, 1]
  - expr: torso_qz*hip_1_vel*ankle_2_vel
    weight: 42.39728467149795
    index: [4, 19, 22]
    power: [1, 1, 1]
  - expr: torso_qz*ankle_2_vel*ankle_3_vel
    weight: -8.2852741291894745
    index: [4, 22, 24]
    power: [1, 1, 1]
  - expr: torso_qw*hip_2*ankle_4
    weight: -1.3248992765184009
    index: [1, 7, 12]
    power: [1, 1, 1]
  - expr: torso_qw*hip_4*ankle_4
    weight: 0.89351058689788099
    index: [1, 11, 12]
    power: [1, 1, 1]
  - expr: hip_4*ankle_4^2
    weight: -12.261132043358188
    index: [11, 12]
    power: [1, 2]
  - expr: torso_qw*ankle_3*hip_4
    weight: -0.51375013846874973
    index: [1, 10, 11]
    power: [1, 1, 1]
  - expr: torso_qw*hip_2*ankle_3
    weight: 3.0685406528617696
    index: [1, 7, 10]
    power: [1, 1, 1]
  - expr: hip_2*ankle_4^2
    weight: 10.406067939440671
    index: [7, 12]
    power: [1, 2]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: ant
revision: 75
expression: -3.082*ankle_3_vel + 0.5992*ankle_4_vel - 144.9*ankle_3_vel^2 + 100.3*ankle_3_vel*ankle_4_vel - 22.43*ankle_3_vel^2*ankle_4_vel - 14.14*ankle_1 + 0.0854*torso_vz + 0.3585*torso_wx + 1.573*ankle_1*torso_vz - 8.115*ankle_1*torso_wx + 104.5*torso_vz*torso_wx + 240*ankle_1*torso_vz*torso_wx + 78.18*torso_z + 0.02396*torso_z*torso_vz + 0.3489*torso_z*torso_wx + 256.4*torso_z*torso_vz*torso_wx - 1.798*hip_2 + 158.6*torso_vx - 8.586*hip_2*torso_vx - 12.8*torso_z*ankle_4_vel + 7.113*hip_1*ankle_3*ankle_2_vel - 20.94*hip_1*ankle_1*ankle_2_vel - 59.2*torso_qz*ankle_2_vel^2 + 2.238*torso_qz*ankle_1*hip_2 - 149.9*ankle_4*ankle_2_vel^2 + 118.7*ankle_3*ankle_2_vel^2 + 14.51*torso_qw*hip_4*ankle_4 + 0.8284*hip_4*ankle_4^2
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
  low: [-1.4981953032474058, -1.4999571925387869, -1.4927099821902543, -1.4327330470596036, -1.2755967647728694, -0.92964895094632827, -2.0174852571876851, -1.0082051802185745, -1.9386163005560815, -0.98081467549034951, -2.0319146228218528, -1.011263092418615, -2.0186479662412204, -12.137231010050929, -5.6966751873355577, -5.1724459640626943, -10.422110076113604, -10.741362013958677, -8.0653670983948658, -19.397799568827445, -20.751893483607908, -25.714939569526841, -16.505148726153944, -22.876465446370684, -23.18323435024606, -24.098925841470372, -20.388079049162791]
  high: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
terms:
  - expr: ankle_3_vel
    weight: -3.081860531445265
    index: [24]
    power: [1]
  - expr: ankle_4_vel
    weight: 0.59922821544356941
    index: [26]
    power: [1]
  - expr: ankle_3_vel^2
    weight: -144.89940489622609
    index: [24]
    power: [2]
  - expr: ankle_3_vel*ankle_4_vel
    weight: 100.28171709221361
    index: [24, 26]
    power: [1, 1]
  - expr: ankle_3_vel^2*ankle_4_vel
    weight: -22.427382844350415
    index: [24, 26]
    power: [2, 1]
  - expr: ankle_1
    weight: -14.139057649407054
    index: [6]
    power: [1]
  - expr: torso_vz
    weight: 0.085395147653410705
    index: [15]
    power: [1]
  - expr: torso_wx
    weight: 0.35851177963693254
    index: [16]
    power: [1]
  - expr: ankle_1*torso_vz
    weight: 1.5731432396140099
    index: [6, 15]
    power: [1, 1]
  - expr: ankle_1*torso_wx
    weight: -8.1149104712220641
    index: [6, 16]
    power: [1, 1]
  - expr: torso_vz*torso_wx
    weight: 104.53532488152075
    index: [15, 16]
    power: [1, 1]
  - expr: ankle_1*torso_vz*torso_wx
    weight: 240.04453142229178
    index: [6, 15, 16]
    power: [1, 1, 1]
  - expr: torso_z
    weight: 78.181121667657138
    index: [0]
    power: [1]
  - expr: torso_z*torso_vz
    weight: 0.02395829780795659
    index: [0, 15]
    power: [1, 1]
  - expr: torso_z*torso_wx
    weight: 0.34888384368461584
    index: [0, 16]
    power: [1, 1]
  - expr: torso_z*torso_vz*torso_wx
    weight: 256.39498781434321
    index: [0, 15, 16]
    power: [1, 1, 1]
  - expr: hip_2
    weight: -1.797750217466938
    index: [7]
    power: [1]
  - expr: torso_vx
    weight: 158.57836203853023
    index: [13]
    power: [1]
  - expr: hip_2*torso_vx
    weight: -8.5862568608281133
    index: [7, 13]
    power: [1, 1]
  - expr: torso_z*ankle_4_vel
    weight: -12.80044802268849
    index: [0, 26]
    power: [1, 1]
  - expr: hip_1*ankle_3*ankle_2_vel
    weight: 7.1132644901883202
    index: [5, 10, 22]
    power: [1, 1, 1]
  - expr: hip_1*ankle_1*ankle_2_vel
    weight: -20.941852995590924
    index: [5, 6, 22]
    power: [1, 1, 1]
  - expr: torso_qz*ankle_2_vel^2
    weight: -59.198765980161667
    index: [4, 22]
    power: [1, 2]
  - expr: torso_qz*ankle_1*hip_2
    weight: 2.2378937615240031
    index: [4, 6, 7]
    power: [1, 1, 1]
  - expr: ankle_4*ankle_2_vel^2
    weight: -149.88185780286904
    index: [12, 22]
    power: [1, 2]
  - expr: ankle_3*ankle_2_vel^2
    weight: 118.66075591566944
    index: [10, 22]
    power: [1, 2]
  - expr: torso_qw*hip_4*ankle_4
    weight: 14.508271970649341
    index: [1, 11, 12]
    power: [1, 1, 1]
  - expr: hip_4*ankle_4^2
    weight: 0.82838763748939725
    index: [11, 12]
    power: [1, 2]

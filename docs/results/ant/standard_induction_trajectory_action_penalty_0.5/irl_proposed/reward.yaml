# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: ant
revision: 75
expression: -6.06*ankle_3_vel + 0.5708*ankle_4_vel - 286.1*ankle_3_vel^2 + 51.04*ankle_3_vel*ankle_4_vel - 21.78*ankle_3_vel^2*ankle_4_vel - 18.37*ankle_1 + 0.03796*torso_vz - 0.2209*torso_wx + 0.2686*ankle_1*torso_vz - 14.8*ankle_1*torso_wx + 90.45*torso_vz*torso_wx + 166.8*ankle_1*torso_vz*torso_wx + 72.42*torso_z - 0.1257*torso_z*torso_vz - 1.329*torso_z*torso_wx + 207.3*torso_z*torso_vz*torso_wx - 1.069*hip_2 + 157.2*torso_vx - 9.32*hip_2*torso_vx - 12.25*torso_z*ankle_4_vel + 32.94*torso_qx*hip_1_vel*ankle_2_vel - 230.3*ankle_4*ankle_2_vel^2 + 97.94*torso_qx*hip_1_vel*ankle_4_vel - 204.9*ankle_3*torso_wz*hip_1_vel + 17.9*torso_qz*hip_2*ankle_4 + 16.94*torso_qz^2*hip_2 + 14.55*hip_4*ankle_4^2 + 0.3421*torso_qz*hip_4*ankle_4
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
  low: [-1.4981953032474058, -1.4999571925387869, -1.4927099821902543, -1.4327330470596036, -1.2755967647728694, -0.92964895094632827, -2.0174852571876851, -1.0082051802185745, -1.9386163005560815, -0.98081467549034951, -2.0319146228218528, -1.011263092418615, -2.0186479662412204, -12.137231010050929, -5.6966751873355577, -5.1724459640626943, -10.422110076113604, -10.741362013958677, -8.0653670983948658, -19.397799568827445, -20.751893483607908, -25.714939569526841, -16.505148726153944, -22.876465446370684, -23.18323435024606, -24.098925841470372, -20.388079049162791]
  high: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
terms:
  - expr: ankle_3_vel
    weight: -6.0599910059509963
    index: [24]
    power: [1]
  - expr: ankle_4_vel
    weight: 0.57078199492664772
    index: [26]
    power: [1]
  - expr: ankle_3_vel^2
    weight: -286.05162818080782
    index: [24]
    power: [2]
  - expr: ankle_3_vel*ankle_4_vel
    weight: 51.041460376835559
    index: [24, 26]
    power: [1, 1]
  - expr: ankle_3_vel^2*ankle_4_vel
    weight: -21.782399213466118
    index: [24, 26]
    power: [2, 1]
  - expr: ankle_1
    weight: -18.372764100168485
    index: [6]
    power: [1]
  - expr: torso_vz
    weight: 0.037959761906651956
    index: [15]
    power: [1]
  - expr: torso_wx
    weight: -0.22094917180607104
    index: [16]
    power: [1]
  - expr: ankle_1*torso_vz
    weight: 0.26857511079140656
    index: [6, 15]
    power: [1, 1]
  - expr: ankle_1*torso_wx
    weight: -14.798117750591075
    index: [6, 16]
    power: [1, 1]
  - expr: torso_vz*torso_wx
    weight: 90.44944106772239
    index: [15, 16]
    power: [1, 1]
  - expr: ankle_1*torso_vz*torso_wx
    weight: 166.78036700956275
    index: [6, 15, 16]
    power: [1, 1, 1]
  - expr: torso_z
    weight: 72.423267620931796
    index: [0]
    power: [1]
  - expr: torso_z*torso_vz
    weight: -0.12572430309677324
    index: [0, 15]
    power: [1, 1]
  - expr: torso_z*torso_wx
    weight: -1.3292274407554392
    index: [0, 16]
    power: [1, 1]
  - expr: torso_z*torso_vz*torso_wx
    weight: 207.28145712680089
    index: [0, 15, 16]
    power: [1, 1, 1]
  - expr: hip_2
    weight: -1.0689413358198774
    index: [7]
    power: [1]
  - expr: torso_vx
    weight: 157.21935065792238
    index: [13]
    power: [1]
  - expr: hip_2*torso_vx
    weight: -9.3199446608777468
    index: [7, 13]
    power: [1, 1]
  - expr: torso_z*ankle_4_vel
    weight: -12.245113216605684
    index: [0, 26]
    power: [1, 1]
  - expr: torso_qx*hip_1_vel*ankle_2_vel
    weight: 32.94043438590478
    index: [2, 19, 22]
    power: [1, 1, 1]
  - expr: ankle_4*ankle_2_vel^2
    weight: -230.28466101588344
    index: [12, 22]
    power: [1, 2]
  - expr: torso_qx*hip_1_vel*ankle_4_vel
    weight: 97.943889692539301
    index: [2, 19, 26]
    power: [1, 1, 1]
  - expr: ankle_3*torso_wz*hip_1_vel
    weight: -204.8753745983289
    index: [10, 18, 19]
    power: [1, 1, 1]
  - expr: torso_qz*hip_2*ankle_4
    weight: 17.896719914926219
    index: [4, 7, 12]
    power: [1, 1, 1]
  - expr: torso_qz^2*hip_2
    weight: 16.93593113803766
    index: [4, 7]
    power: [2, 1]
  - expr: hip_4*ankle_4^2
    weight: 14.554236212277139
    index: [11, 12]
    power: [1, 2]
  - expr: torso_qz*hip_4*ankle_4
    weight: 0.34209179659070693
    index: [4, 11, 12]
    power: [1, 1, 1]

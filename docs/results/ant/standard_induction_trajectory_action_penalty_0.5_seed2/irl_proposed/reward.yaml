# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: ant
revision: 75
expression: -4.18*ankle_3_vel + 0.4456*ankle_4_vel - 302.6*ankle_3_vel^2 + 45.7*ankle_3_vel*ankle_4_vel - 13.37*ankle_3_vel^2*ankle_4_vel - 16.75*ankle_1 + 0.1119*torso_vz + 0.4787*torso_wx + 7.344*ankle_1*torso_vz + 6.818*ankle_1*torso_wx + 134.4*torso_vz*torso_wx + 381.6*ankle_1*torso_vz*torso_wx + 191.1*torso_z + 0.0812*torso_z*torso_vz + 2.289*torso_z*torso_wx + 376.3*torso_z*torso_vz*torso_wx + 0.2322*hip_2 + 161.8*torso_vx - 8.332*hip_2*torso_vx - 12.5*torso_z*ankle_4_vel - 2.582*torso_qz^2*hip_2 - 317.1*ankle_4*ankle_2_vel^2 - 43.37*torso_qz*ankle_2*ankle_4 + 12.15*torso_qz*ankle_3*ankle_4 - 2.11*ankle_1^2*hip_4 + 1.982*ankle_1^2*hip_2 - 8.55*torso_qz*hip_4*ankle_4 + 127.4*ankle_3*ankle_4^2
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
  low: [-1.4981953032474058, -1.4999571925387869, -1.4927099821902543, -1.4327330470596036, -1.2755967647728694, -0.92964895094632827, -2.0174852571876851, -1.0082051802185745, -1.9386163005560815, -0.98081467549034951, -2.0319146228218528, -1.011263092418615, -2.0186479662412204, -12.137231010050929, -5.6966751873355577, -5.1724459640626943, -10.422110076113604, -10.741362013958677, -8.0653670983948658, -19.397799568827445, -20.751893483607908, -25.714939569526841, -16.505148726153944, -22.876465446370684, -23.18323435024606, -24.098925841470372, -20.388079049162791]
  high: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
terms:
  - expr: ankle_3_vel
    weight: -4.1801560849842838
    index: [24]
    power: [1]
  - expr: ankle_4_vel
    weight: 0.44563035258920047
    index: [26]
    power: [1]
  - expr: ankle_3_vel^2
    weight: -302.6367469460298
    index: [24]
    power: [2]
  - expr: ankle_3_vel*ankle_4_vel
    weight: 45.696129101130914
    index: [24, 26]
    power: [1, 1]
  - expr: ankle_3_vel^2*ankle_4_vel
    weight: -13.367960220812961
    index: [24, 26]
    power: [2, 1]
  - expr: ankle_1
    weight: -16.751744960800835
    index: [6]
    power: [1]
  - expr: torso_vz
    weight: 0.11187398072341317
    index: [15]
    power: [1]
  - expr: torso_wx
    weight: 0.47867488062559554
    index: [16]
    power: [1]
  - expr: ankle_1*torso_vz
    weight: 7.3436729146833777
    index: [6, 15]
    power: [1, 1]
  - expr: ankle_1*torso_wx
    weight: 6.8175603443171591
    index: [6, 16]
    power: [1, 1]
  - expr: torso_vz*torso_wx
    weight: 134.37573158741273
    index: [15, 16]
    power: [1, 1]
  - expr: ankle_1*torso_vz*torso_wx
    weight: 381.61365599298904
    index: [6, 15, 16]
    power: [1, 1, 1]
  - expr: torso_z
    weight: 191.07590853543411
    index: [0]
    power: [1]
  - expr: torso_z*torso_vz
    weight: 0.081200415568585954
    index: [0, 15]
    power: [1, 1]
  - expr: torso_z*torso_wx
    weight: 2.2890205935803687
    index: [0, 16]
    power: [1, 1]
  - expr: torso_z*torso_vz*torso_wx
    weight: 376.27627693590722
    index: [0, 15, 16]
    power: [1, 1, 1]
  - expr: hip_2
    weight: 0.23223929237101604
    index: [7]
    power: [1]
  - expr: torso_vx
    weight: 161.76004332396599
    index: [13]
    power: [1]
  - expr: hip_2*torso_vx
    weight: -8.3316219061953927
    index: [7, 13]
    power: [1, 1]
  - expr: torso_z*ankle_4_vel
    weight: -12.504719418834275
    index: [0, 26]
    power: [1, 1]
  - expr: torso_qz^2*hip_2
    weight: -2.5815557195218837
    index: [4, 7]
    power: [2, 1]
  - expr: ankle_4*ankle_2_vel^2
    weight: -317.13580877456735
    index: [12, 22]
    power: [1, 2]
  - expr: torso_qz*ankle_2*ankle_4
    weight: -43.366932817923093
    index: [4, 8, 12]
    power: [1, 1, 1]
  - expr: torso_qz*ankle_3*ankle_4
    weight: 12.152523659025476
    index: [4, 10, 12]
    power: [1, 1, 1]
  - expr: ankle_1^2*hip_4
    weight: -2.1100773920303237
    index: [6, 11]
    power: [2, 1]
  - expr: ankle_1^2*hip_2
    weight: 1.98238795628437
    index: [6, 7]
    power: [2, 1]
  - expr: torso_qz*hip_4*ankle_4
    weight: -8.550169033274317
    index: [4, 11, 12]
    power: [1, 1, 1]
  - expr: ankle_3*ankle_4^2
    weight: 127.35037860512803
    index: [10, 12]
    power: [1, 2]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: ant
revision: 75
expression: -5.665*ankle_3_vel + 0.6028*ankle_4_vel - 152.4*ankle_3_vel^2 + 97.43*ankle_3_vel*ankle_4_vel - 66.2*ankle_3_vel^2*ankle_4_vel - 10.38*ankle_1 + 0.0901*torso_vz + 0.1135*torso_wx + 3.87*ankle_1*torso_vz - 12.76*ankle_1*torso_wx + 105.3*torso_vz*torso_wx + 218.7*ankle_1*torso_vz*torso_wx + 79.19*torso_z + 0.02996*torso_z*torso_vz - 0.2833*torso_z*torso_wx + 260.8*torso_z*torso_vz*torso_wx - 1.391*hip_2 + 153.5*torso_vx - 8.826*hip_2*torso_vx - 11.54*torso_z*ankle_4_vel + 166.8*torso_qz*ankle_2_vel^2 - 418.4*ankle_4*ankle_2_vel^2 - 6.558*torso_qw*hip_2*ankle_4 + 0.1003*torso_qw*hip_4*ankle_4 - 0.6362*hip_4*ankle_4^2 - 5.906*torso_qw*ankle_3*hip_4 - 4.792*torso_qw*ankle_2*hip_4 + 1.143*hip_2*ankle_4^2
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
  low: [-1.4981953032474058, -1.4999571925387869, -1.4927099821902543, -1.4327330470596036, -1.2755967647728694, -0.92964895094632827, -2.0174852571876851, -1.0082051802185745, -1.9386163005560815, -0.98081467549034951, -2.0319146228218528, -1.011263092418615, -2.0186479662412204, -12.137231010050929, -5.6966751873355577, -5.1724459640626943, -10.422110076113604, -10.741362013958677, -8.0653670983948658, -19.397799568827445, -20.751893483607908, -25.714939569526841, -16.505148726153944, -22.876465446370684, -23.18323435024606, -24.098925841470372, -20.388079049162791]
  high: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
terms:
  - expr: ankle_3_vel
    weight: -5.6651403253826738
    index: [24]
    power: [1]
  - expr: ankle_4_vel
    weight: 0.60276033531445028
    index: [26]
    power: [1]
  - expr: ankle_3_vel^2
    weight: -152.40343081179057
    index: [24]
    power: [2]
  - expr: ankle_3_vel*ankle_4_vel
    weight: 97.425108648364571
    index: [24, 26]
    power: [1, 1]
  - expr: ankle_3_vel^2*ankle_4_vel
    weight: -66.195198732268338
    index: [24, 26]
    power: [2, 1]
  - expr: ankle_1
    weight: -10.38073217464639
    index: [6]
    power: [1]
  - expr: torso_vz
    weight: 0.090098825363025922
    index: [15]
    power: [1]
  - expr: torso_wx
    weight: 0.1135399081989367
    index: [16]
    power: [1]
  - expr: ankle_1*torso_vz
    weight: 3.8700903200744916
    index: [6, 15]
    power: [1, 1]
  - expr: ankle_1*torso_wx
    weight: -12.756542732272278
    index: [6, 16]
    power: [1, 1]
  - expr: torso_vz*torso_wx
    weight: 105.28760943191084
    index: [15, 16]
    power: [1, 1]
  - expr: ankle_1*torso_vz*torso_wx
    weight: 218.72878349367639
    index: [6, 15, 16]
    power: [1, 1, 1]
  - expr: torso_z
    weight: 79.190491481242105
    index: [0]
    power: [1]
  - expr: torso_z*torso_vz
    weight: 0.029960491915169266
    index: [0, 15]
    power: [1, 1]
  - expr: torso_z*torso_wx
    weight: -0.28330251475369927
    index: [0, 16]
    power: [1, 1]
  - expr: torso_z*torso_vz*torso_wx
    weight: 260.84166544399204
    index: [0, 15, 16]
    power: [1, 1, 1]
  - expr: hip_2
    weight: -1.3912580042570053
    index: [7]
    power: [1]
  - expr: torso_vx
    weight: 153.54600085343608
    index: [13]
    power: [1]
  - expr: hip_2*torso_vx
    weight: -8.8262367346311112
    index: [7, 13]
    power: [1, 1]
  - expr: torso_z*ankle_4_vel
    weight: -11.543751062668955
    index: [0, 26]
    power: [1, 1]
  - expr: torso_qz*ankle_2_vel^2
    weight: 166.83666969654305
    index: [4, 22]
    power: [1, 2]
  - expr: ankle_4*ankle_2_vel^2
    weight: -418.36987135570757
    index: [12, 22]
    power: [1, 2]
  - expr: torso_qw*hip_2*ankle_4
    weight: -6.5580214492271738
    index: [1, 7, 12]
    power: [1, 1, 1]
  - expr: torso_qw*hip_4*ankle_4
    weight: 0.10033638769846544
    index: [1, 11, 12]
    power: [1, 1, 1]
  - expr: hip_4*ankle_4^2
    weight: -0.63623823530469348
    index: [11, 12]
    power: [1, 2]
  - expr: torso_qw*ankle_3*hip_4
    weight: -5.906008160606067
    index: [1, 10, 11]
    power: [1, 1, 1]
  - expr: torso_qw*ankle_2*hip_4
    weight: -4.7918152508179563
    index: [1, 8, 11]
    power: [1, 1, 1]
  - expr: hip_2*ankle_4^2
    weight: 1.1425244626429343
    index: [7, 12]
    power: [1, 2]

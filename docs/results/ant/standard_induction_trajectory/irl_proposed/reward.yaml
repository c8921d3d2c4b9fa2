# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: ant
revision: 75
expression: -3.882*ankle_3_vel + 0.5459*ankle_4_vel - 194.2*ankle_3_vel^2 + 78.1*ankle_3_vel*ankle_4_vel - 7.749*ankle_3_vel^2*ankle_4_vel - 12.09*ankle_1 + 0.08033*torso_vz + 0.4965*torso_wx + 6.896*ankle_1*torso_vz + 3.702*ankle_1*torso_wx + 135.1*torso_vz*torso_wx + 375.5*ankle_1*torso_vz*torso_wx + 89.03*torso_z + 0.03235*torso_z*torso_vz + 2.142*torso_z*torso_wx + 371.5*torso_z*torso_vz*torso_wx + 0.4493*hip_2 + 162.3*torso_vx - 8.102*hip_2*torso_vx - 12.46*torso_z*ankle_4_vel - 2.71*torso_qw*hip_2*ankle_4 + 6.057*torso_qw*hip_4*ankle_4 - 119.5*ankle_4*ankle_2_vel^2 + 141*ankle_2*ankle_2_vel^2 - 60.53*torso_qy*torso_wz*hip_1_vel + 2.217*torso_qy*hip_1_vel^2 + 6.089*torso_qz^2*hip_2 - 37.38*torso_qz*ankle_2_vel^2
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
  low: [-1.4981953032474058, -1.4999571925387869, -1.4927099821902543, -1.4327330470596036, -1.2755967647728694, -0.92964895094632827, -2.0174852571876851, -1.0082051802185745, -1.9386163005560815, -0.98081467549034951, -2.0319146228218528, -1.011263092418615, -2.0186479662412204, -12.137231010050929, -5.6966751873355577, -5.1724459640626943, -10.422110076113604, -10.741362013958677, -8.0653670983948658, -19.397799568827445, -20.751893483607908, -25.714939569526841, -16.505148726153944, -22.876465446370684, -23.18323435024606, -24.098925841470372, -20.388079049162791]
  high: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
terms:
  - expr: ankle_3_vel
    weight: -3.8817441655963054
    index: [24]
    power: [1]
  - expr: ankle_4_vel
    weight: 0.54588429740934552
    index: [26]
    power: [1]
  - expr: ankle_3_vel^2
    weight: -194.24269339651715
    index: [24]
    power: [2]
  - expr: ankle_3_vel*ankle_4_vel
    weight: 78.101022498110495
    index: [24, 26]
    power: [1, 1]
  - expr: ankle_3_vel^2*ankle_4_vel
    weight: -7.7493746156851016
    index: [24, 26]
    power: [2, 1]
  - expr: ankle_1
    weight: -12.092221246935537
    index: [6]
    power: [1]
  - expr: torso_vz
    weight: 0.080326513502327918
    index: [15]
    power: [1]
  - expr: torso_wx
    weight: 0.49653264748801501
    index: [16]
    power: [1]
  - expr: ankle_1*torso_vz
    weight: 6.89587403371518
    index: [6, 15]
    power: [1, 1]
  - expr: ankle_1*torso_wx
    weight: 3.7017834426072413
    index: [6, 16]
    power: [1, 1]
  - expr: torso_vz*torso_wx
    weight: 135.11760060628581
    index: [15, 16]
    power: [1, 1]
  - expr: ankle_1*torso_vz*torso_wx
    weight: 375.47344341008989
    index: [6, 15, 16]
    power: [1, 1, 1]
  - expr: torso_z
    weight: 89.030286140034292
    index: [0]
    power: [1]
  - expr: torso_z*torso_vz
    weight: 0.03234932384893472
    index: [0, 15]
    power: [1, 1]
  - expr: torso_z*torso_wx
    weight: 2.1415017309337232
    index: [0, 16]
    power: [1, 1]
  - expr: torso_z*torso_vz*torso_wx
    weight: 371.45449100621107
    index: [0, 15, 16]
    power: [1, 1, 1]
  - expr: hip_2
    weight: 0.44929530487016262
    index: [7]
    power: [1]
  - expr: torso_vx
    weight: 162.31622970845973
    index: [13]
    power: [1]
  - expr: hip_2*torso_vx
    weight: -8.1023813571393184
    index: [7, 13]
    power: [1, 1]
  - expr: torso_z*ankle_4_vel
    weight: -12.461679299426267
    index: [0, 26]
    power: [1, 1]
  - expr: torso_qw*hip_2*ankle_4
    weight: -2.7103873822579829
    index: [1, 7, 12]
    power: [1, 1, 1]
  - expr: torso_qw*hip_4*ankle_4
    weight: 6.0572940808231639
    index: [1, 11, 12]
    power: [1, 1, 1]
  - expr: ankle_4*ankle_2_vel^2
    weight: -119.4791028259622
    index: [12, 22]
    power: [1, 2]
  - expr: ankle_2*ankle_2_vel^2
    weight: 140.98952268071301
    index: [8, 22]
    power: [1, 2]
  - expr: torso_qy*torso_wz*hip_1_vel
    weight: -60.529248268562704
    index: [3, 18, 19]
    power: [1, 1, 1]
  - expr: torso_qy*hip_1_vel^2
    weight: 2.2173620192623682
    index: [3, 19]
    power: [1, 2]
  - expr: torso_qz^2*hip_2
    weight: 6.0890993429825082
    index: [4, 7]
    power: [2, 1]
  - expr: torso_qz*ankle_2_vel^2
    weight: -37.382399492426714
    index: [4, 22]
    power: [1, 2]

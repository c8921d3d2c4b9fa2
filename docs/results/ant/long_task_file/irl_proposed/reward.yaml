# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: ant
revision: 195
expression: -11.42*ankle_3_vel + 1.101*ankle_4_vel - 237.1*ankle_3_vel^2 + 159.9*ankle_3_vel*ankle_4_vel - 35.46*ankle_3_vel^2*ankle_4_vel - 25.69*ankle_1 + 0.06001*torso_vz + 0.6111*torso_wx - 12.1*ankle_1*torso_vz - 73.45*ankle_1*torso_wx + 49.85*torso_vz*torso_wx - 249.3*ankle_1*torso_vz*torso_wx + 31.81*torso_z - 0.2614*torso_z*torso_vz + 0.3144*torso_z*torso_wx - 37.87*torso_z*torso_vz*torso_wx - 0.9794*hip_2 + 217.3*torso_vx - 13.64*hip_2*torso_vx - 17.03*torso_z*ankle_4_vel + 127*torso_qz*ankle_2_vel^2 - 472.7*ankle_4*ankle_2_vel^2 - 14.9*torso_qw*hip_2*ankle_4 + 7.307*torso_qw*hip_4*ankle_4 + 15.85*hip_4*ankle_4^2 + 5.616*torso_qw*ankle_3*hip_4 + 8.841*torso_qw*ankle_2*hip_4 - 9.204*hip_2*ankle_4^2
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
  low: [-1.4981953032474058, -1.4999571925387869, -1.4927099821902543, -1.4327330470596036, -1.2755967647728694, -0.92964895094632827, -2.0174852571876851, -1.0082051802185745, -1.9386163005560815, -0.98081467549034951, -2.0319146228218528, -1.011263092418615, -2.0186479662412204, -12.137231010050929, -5.6966751873355577, -5.1724459640626943, -10.422110076113604, -10.741362013958677, -8.0653670983948658, -19.397799568827445, -20.751893483607908, -25.714939569526841, -16.505148726153944, -22.876465446370684, -23.18323435024606, -24.098925841470372, -20.388079049162791]
  high: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
terms:
  - expr: ankle_3_vel
    weight: -11.42243052428876
    index: [24]
    power: [1]
  - expr: ankle_4_vel
    weight: 1.1013891432585479
    index: [26]
    power: [1]
  - expr: ankle_3_vel^2
    weight: -237.09230500349406
    index: [24]
    power: [2]
  - expr: ankle_3_vel*ankle_4_vel
    weight: 159.88244505347643
    index: [24, 26]
    power: [1, 1]
  - expr: ankle_3_vel^2*ankle_4_vel
    weight: -35.463568416517347
    index: [24, 26]
    power: [2, 1]
  - expr: ankle_1
    weight: -25.691797325031494
    index: [6]
    power: [1]
  - expr: torso_vz
    weight: 0.06001244016202438
    index: [15]
    power: [1]
  - expr: torso_wx
    weight: 0.6110950042739316
    index: [16]
    power: [1]
  - expr: ankle_1*torso_vz
    weight: -12.097547771869475
    index: [6, 15]
    power: [1, 1]
  - expr: ankle_1*torso_wx
    weight: -73.451558526534839
    index: [6, 16]
    power: [1, 1]
  - expr: torso_vz*torso_wx
    weight: 49.854004400571192
    index: [15, 16]
    power: [1, 1]
  - expr: ankle_1*torso_vz*torso_wx
    weight: -249.25945314142706
    index: [6, 15, 16]
    power: [1, 1, 1]
  - expr: torso_z
    weight: 31.813607209736496
    index: [0]
    power: [1]
  - expr: torso_z*torso_vz
    weight: -0.261386110568953
    index: [0, 15]
    power: [1, 1]
  - expr: torso_z*torso_wx
    weight: 0.31441828796478294
    index: [0, 16]
    power: [1, 1]
  - expr: torso_z*torso_vz*torso_wx
    weight: -37.873152438844706
    index: [0, 15, 16]
    power: [1, 1, 1]
  - expr: hip_2
    weight: -0.979399019654138
    index: [7]
    power: [1]
  - expr: torso_vx
    weight: 217.30694497201145
    index: [13]
    power: [1]
  - expr: hip_2*torso_vx
    weight: -13.635051585160465
    index: [7, 13]
    power: [1, 1]
  - expr: torso_z*ankle_4_vel
    weight: -17.025628152314834
    index: [0, 26]
    power: [1, 1]
  - expr: torso_qz*ankle_2_vel^2
    weight: 126.98707201435815
    index: [4, 22]
    power: [1, 2]
  - expr: ankle_4*ankle_2_vel^2
    weight: -472.72558755888565
    index: [12, 22]
    power: [1, 2]
  - expr: torso_qw*hip_2*ankle_4
    weight: -14.895470439148278
    index: [1, 7, 12]
    power: [1, 1, 1]
  - expr: torso_qw*hip_4*ankle_4
    weight: 7.3069915049164216
    index: [1, 11, 12]
    power: [1, 1, 1]
  - expr: hip_4*ankle_4^2
    weight: 15.853798541137891
    index: [11, 12]
    power: [1, 2]
  - expr: torso_qw*ankle_3*hip_4
    weight: 5.6159234829850035
    index: [1, 10, 11]
    power: [1, 1, 1]
  - expr: torso_qw*ankle_2*hip_4
    weight: 8.8408123792254774
    index: [1, 8, 11]
    power: [1, 1, 1]
  - expr: hip_2*ankle_4^2
    weight: -9.2042610057562726
    index: [7, 12]
    power: [1, 2]

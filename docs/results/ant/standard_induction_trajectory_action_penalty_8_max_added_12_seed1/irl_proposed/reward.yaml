# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: ant
revision: 75
expression: -5.996*ankle_3_vel + 0.6059*ankle_4_vel - 220.7*ankle_3_vel^2 + 83.67*ankle_3_vel*ankle_4_vel - 104.7*ankle_3_vel^2*ankle_4_vel - 20.3*ankle_1 + 0.1032*torso_vz - 0.07071*torso_wx - 0.4934*ankle_1*torso_vz - 14.97*ankle_1*torso_wx + 76.91*torso_vz*torso_wx + 112.6*ankle_1*torso_vz*torso_wx + 30.89*torso_z + 0.09223*torso_z*torso_vz - 0.03318*torso_z*torso_wx + 165.6*torso_z*torso_vz*torso_wx - 1.308*hip_2 + 149.9*torso_vx - 9.68*hip_2*torso_vx - 12.75*torso_z*ankle_4_vel + 6.098*torso_qw*hip_4*ankle_4 - 11.91*torso_qw*hip_2*ankle_4 + 47.65*torso_qz*ankle_2_vel*ankle_3_vel + 169.8*torso_qz*ankle_2_vel^2 - 49.02*hip_2*ankle_4*ankle_2_vel + 24.67*hip_2*ankle_3*ankle_2_vel + 63.38*ankle_2_vel^3 - 14.41*ankle_1_vel*ankle_2_vel^2 + 65.23*torso_qx*hip_1_vel*hip_4_vel - 41.18*torso_qx*torso_wz*hip_1_vel - 65.18*hip_4*ankle_2_vel^2 - 245.8*ankle_4*ankle_2_vel^2
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
  low: [-1.4981953032474058, -1.4999571925387869, -1.4927099821902543, -1.4327330470596036, -1.2755967647728694, -0.92964895094632827, -2.0174852571876851, -1.0082051802185745, -1.9386163005560815, -0.98081467549034951, -2.0319146228218528, -1.011263092418615, -2.0186479662412204, -12.137231010050929, -5.6966751873355577, -5.1724459640626943, -10.422110076113604, -10.741362013958677, -8.0653670983948658, -19.397799568827445, -20.751893483607908, -25.714939569526841, -16.505148726153944, -22.876465446370684, -23.18323435024606, -24.098925841470372, -20.388079049162791]
  high: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
terms:
  - expr: ankle_3_vel
    weight: -5.9960947937456348
    index: [24]
    power: [1]
  - expr: ankle_4_vel
    weight: 0.60589120597824231
    index: [26]
    power: [1]
  - expr: ankle_3_vel^2
    weight: -220.70268424467884
    index: [24]
    power: [2]
  - expr: ankle_3_vel*ankle_4_vel
    weight: 83.67366698475918
    index: [24, 26]
    power: [1, 1]
  - expr: ankle_3_vel^2*ankle_4_vel
    weight: -104.71552431696379
    index: [24, 26]
    power: [2, 1]
  - expr: ankle_1
    weight: -20.298665573789258
    index: [6]
    power: [1]
  - expr: torso_vz
    weight: 0.10320716476107963
    index: [15]
    power: [1]
  - expr: torso_wx
    weight: -0.070708568416391046
    index: [16]
    power: [1]
  - expr: ankle_1*torso_vz
    weight: -0.49342656635599047
    index: [6, 15]
    power: [1, 1]
  - expr: ankle_1*torso_wx
    weight: -14.974948514337122
    index: [6, 16]
    power: [1, 1]
  - expr: torso_vz*torso_wx
    weight: 76.911398221359079
    index: [15, 16]
    power: [1, 1]
  - expr: ankle_1*torso_vz*torso_wx
    weight: 112.5853858436453
    index: [6, 15, 16]
    power: [1, 1, 1]
  - expr: torso_z
    weight: 30.890475445795481
    index: [0]
    power: [1]
  - expr: torso_z*torso_vz
    weight: 0.09223170726284026
    index: [0, 15]
    power: [1, 1]
  - expr: torso_z*torso_wx
    weight: -0.033179120794551778
    index: [0, 16]
    power: [1, 1]
  - expr: torso_z*torso_vz*torso_wx
    weight: 165.64783377144715
    index: [0, 15, 16]
    power: [1, 1, 1]
  - expr: hip_2
    weight: -1.3080652464714637
    index: [7]
    power: [1]
  - expr: torso_vx
    weight: 149.86696345181008
    index: [13]
    power: [1]
  - expr: hip_2*torso_vx
    weight: -9.679888529944483
    index: [7, 13]
    power: [1, 1]
  - expr: torso_z*ankle_4_vel
    weight: -12.746076873342062
    index: [0, 26]
    power: [1, 1]
  - expr: torso_qw*hip_4*ankle_4
    weight: 6.0982702894264547
    index: [1, 11, 12]
    power: [1, 1, 1]
  - expr: torso_qw*hip_2*ankle_4
    weight: -11.913054857967847
    index: [1, 7, 12]
    power: [1, 1, 1]
  - expr: torso_qz*ankle_2_vel*ankle_3_vel
    weight: 47.649805962007356
    index: [4, 22, 24]
    power: [1, 1, 1]
  - expr: torso_qz*ankle_2_vel^2
    weight: 169.78985052454081
    index: [4, 22]
    power: [1, 2]
  - expr: hip_2*ankle_4*ankle_2_vel
    weight: -49.019481862942875
    index: [7, 12, 22]
    power: [1, 1, 1]
  - expr: hip_2*ankle_3*ankle_2_vel
    weight: 24.672598791056043
    index: [7, 10, 22]
    power: [1, 1, 1]
  - expr: ankle_2_vel^3
    weight: 63.384866328404271
    index: [22]
    power: [3]
  - expr: ankle_1_vel*ankle_2_vel^2
    weight: -14.413315364972545
    index: [20, 22]
    power: [1, 2]
  - expr: torso_qx*hip_1_vel*hip_4_vel
    weight: 65.233472550331584
    index: [2, 19, 25]
    power: [1, 1, 1]
  - expr: torso_qx*torso_wz*hip_1_vel
    weight: -41.182056963751513
    index: [2, 18, 19]
    power: [1, 1, 1]
  - expr: hip_4*ankle_2_vel^2
    weight: -65.183681928925338
    index: [11, 22]
    power: [1, 2]
  - expr: ankle_4*ankle_2_vel^2
    weight: -245.77406713954315
    index: [12, 22]
    power: [1, 2]

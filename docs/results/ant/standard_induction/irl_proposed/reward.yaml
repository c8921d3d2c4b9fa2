# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: ant
revision: 75
expression: -3.893*ankle_3_vel + 0.4555*ankle_4_vel - 308.9*ankle_3_vel^2 + 42.07*ankle_3_vel*ankle_4_vel + 8.479*ankle_3_vel^2*ankle_4_vel + 17.62*ankle_1 - 0.01452*torso_vz + 0.3543*torso_wx + 9.133*ankle_1*torso_vz + 10.51*ankle_1*torso_wx + 140.1*torso_vz*torso_wx + 424.2*ankle_1*torso_vz*torso_wx + 181.5*torso_z - 0.2185*torso_z*torso_vz + 1.621*torso_z*torso_wx + 401.4*torso_z*torso_vz*torso_wx - 1.185*hip_2 + 162.7*torso_vx - 8.475*hip_2*torso_vx - 12.24*torso_z*ankle_4_vel + 180.5*ankle_1*ankle_3*ankle_4 + 198.9*ankle_1*ankle_2*ankle_4 + 20.28*torso_qz*ankle_3^2 + 42.92*torso_qz*ankle_3*ankle_4 - 12.27*torso_qw*ankle_3^2 - 25.89*torso_qw*hip_1*ankle_3 + 3.255*torso_qz*ankle_2*ankle_3 + 3.444*torso_qz*ankle_2^2
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
  low: [-1.4981953032474058, -1.4999571925387869, -1.4927099821902543, -1.4327330470596036, -1.2755967647728694, -0.92964895094632827, -2.0174852571876851, -1.0082051802185745, -1.9386163005560815, -0.98081467549034951, -2.0319146228218528, -1.011263092418615, -2.0186479662412204, -12.137231010050929, -5.6966751873355577, -5.1724459640626943, -10.422110076113604, -10.741362013958677, -8.0653670983948658, -19.397799568827445, -20.751893483607908, -25.714939569526841, -16.505148726153944, -22.876465446370684, -23.18323435024606, -24.098925841470372, -20.388079049162791]
  high: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
terms:
  - expr: ankle_3_vel
    weight: -3.893406972859887
    index: [24]
    power: [1]
  - expr: ankle_4_vel
    weight: 0.45546962299123422
    index: [26]
    power: [1]
  - expr: ankle_3_vel^2
    weight: -308.88068968034395
    index: [24]
    power: [2]
  - expr: ankle_3_vel*ankle_4_vel
    weight: 42.072331811321988
    index: [24, 26]
    power: [1, 1]
  - expr: ankle_3_vel^2*ankle_4_vel
    weight: 8.4788931672771035
    index: [24, 26]
    power: [2, 1]
  - expr: ankle_1
    weight: 17.615631621387966
    index: [6]
    power: [1]
  - expr: torso_vz
    weight: -0.0145228302980085
    index: [15]
    power: [1]
  - expr: torso_wx
    weight: 0.35427461415274325
    index: [16]
    power: [1]
  - expr: ankle_1*torso_vz
    weight: 9.1333646349097233
    index: [6, 15]
    power: [1, 1]
  - expr: ankle_1*torso_wx
    weight: 10.513703511122353
    index: [6, 16]
    power: [1, 1]
  - expr: torso_vz*torso_wx
    weight: 140.11712404884344
    index: [15, 16]
    power: [1, 1]
  - expr: ankle_1*torso_vz*torso_wx
    weight: 424.18277219446514
    index: [6, 15, 16]
    power: [1, 1, 1]
  - expr: torso_z
    weight: 181.51285231613471
    index: [0]
    power: [1]
  - expr: torso_z*torso_vz
    weight: -0.21848940490993005
    index: [0, 15]
    power: [1, 1]
  - expr: torso_z*torso_wx
    weight: 1.6211020984080726
    index: [0, 16]
    power: [1, 1]
  - expr: torso_z*torso_vz*torso_wx
    weight: 401.37136692503435
    index: [0, 15, 16]
    power: [1, 1, 1]
  - expr: hip_2
    weight: -1.185340433644156
    index: [7]
    power: [1]
  - expr: torso_vx
    weight: 162.66431549133029
    index: [13]
    power: [1]
  - expr: hip_2*torso_vx
    weight: -8.4748712478193244
    index: [7, 13]
    power: [1, 1]
  - expr: torso_z*ankle_4_vel
    weight: -12.241930721718793
    index: [0, 26]
    power: [1, 1]
  - expr: ankle_1*ankle_3*ankle_4
    weight: 180.46869376590647
    index: [6, 10, 12]
    power: [1, 1, 1]
  - expr: ankle_1*ankle_2*ankle_4
    weight: 198.880531973838
    index: [6, 8, 12]
    power: [1, 1, 1]
  - expr: torso_qz*ankle_3^2
    weight: 20.275095979265178
    index: [4, 10]
    power: [1, 2]
  - expr: torso_qz*ankle_3*ankle_4
    weight: 42.91522714399408
    index: [4, 10, 12]
    power: [1, 1, 1]
  - expr: torso_qw*ankle_3^2
    weight: -12.267821320734114
    index: [1, 10]
    power: [1, 2]
  - expr: torso_qw*hip_1*ankle_3
    weight: -25.889933282042005
    index: [1, 5, 10]
    power: [1, 1, 1]
  - expr: torso_qz*ankle_2*ankle_3
    weight: 3.2548228111819921
    index: [4, 8, 10]
    power: [1, 1, 1]
  - expr: torso_qz*ankle_2^2
    weight: 3.4436054719699629
    index: [4, 8]
    power: [1, 2]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: ant
revision: 75
expression: -5.315*ankle_3_vel + 0.518*ankle_4_vel - 210*ankle_3_vel^2 + 76.11*ankle_3_vel*ankle_4_vel - 36.83*ankle_3_vel^2*ankle_4_vel - 7.797*ankle_1 + 0.07127*torso_vz + 0.3175*torso_wx + 5.726*ankle_1*torso_vz + 0.6296*ankle_1*torso_wx + 130.4*torso_vz*torso_wx + 342.5*ankle_1*torso_vz*torso_wx + 100.2*torso_z - 0.02761*torso_z*torso_vz + 1.144*torso_z*torso_wx + 355.3*torso_z*torso_vz*torso_wx + 0.696*hip_2 + 160.2*torso_vx - 8.031*hip_2*torso_vx - 12.84*torso_z*ankle_4_vel + 3.734*torso_qy*hip_1_vel*ankle_2_vel + 26.26*torso_qx*hip_1_vel^2 - 148.4*ankle_4*ankle_2_vel^2 + 118.3*ankle_3*ankle_2_vel^2 - 97.28*torso_qz*hip_1_vel*ankle_2_vel + 42.1*ankle_3*hip_1_vel*ankle_2_vel + 0.7881*torso_qw*hip_2*ankle_4 + 1.199*torso_qw*hip_2*ankle_3
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
  low: [-1.4981953032474058, -1.4999571925387869, -1.4927099821902543, -1.4327330470596036, -1.2755967647728694, -0.92964895094632827, -2.0174852571876851, -1.0082051802185745, -1.9386163005560815, -0.98081467549034951, -2.0319146228218528, -1.011263092418615, -2.0186479662412204, -12.137231010050929, -5.6966751873355577, -5.1724459640626943, -10.422110076113604, -10.741362013958677, -8.0653670983948658, -19.397799568827445, -20.751893483607908, -25.714939569526841, -16.505148726153944, -22.876465446370684, -23.18323435024606, -24.098925841470372, -20.388079049162791]
  high: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
terms:
  - expr: ankle_3_vel
    weight: -5.3146250956652512
    index: [24]
    power: [1]
  - expr: ankle_4_vel
    weight: 0.51803799701631947
    index: [26]
    power: [1]
  - expr: ankle_3_vel^2
    weight: -209.97685312402425
    index: [24]
    power: [2]
  - expr: ankle_3_vel*ankle_4_vel
    weight: 76.110279825022175
    index: [24, 26]
    power: [1, 1]
  - expr: ankle_3_vel^2*ankle_4_vel
    weight: -36.832497481253633
    index: [24, 26]
    power: [2, 1]
  - expr: ankle_1
    weight: -7.7969408601924393
    index: [6]
    power: [1]
  - expr: torso_vz
    weight: 0.071270992174582312
    index: [15]
    power: [1]
  - expr: torso_wx
    weight: 0.31751866847141819
    index: [16]
    power: [1]
  - expr: ankle_1*torso_vz
    weight: 5.7260005465788648
    index: [6, 15]
    power: [1, 1]
  - expr: ankle_1*torso_wx
    weight: 0.6295617932952654
    index: [6, 16]
    power: [1, 1]
  - expr: torso_vz*torso_wx
    weight: 130.35720359669568
    index: [15, 16]
    power: [1, 1]
  - expr: ankle_1*torso_vz*torso_wx
    weight: 342.54789271500226
    index: [6, 15, 16]
    power: [1, 1, 1]
  - expr: torso_z
    weight: 100.17719330957813
    index: [0]
    power: [1]
  - expr: torso_z*torso_vz
    weight: -0.027609275099069089
    index: [0, 15]
    power: [1, 1]
  - expr: torso_z*torso_wx
    weight: 1.1442647041673986
    index: [0, 16]
    power: [1, 1]
  - expr: torso_z*torso_vz*torso_wx
    weight: 355.26436688718729
    index: [0, 15, 16]
    power: [1, 1, 1]
  - expr: hip_2
    weight: 0.69597698011853515
    index: [7]
    power: [1]
  - expr: torso_vx
    weight: 160.15679812025695
    index: [13]
    power: [1]
  - expr: hip_2*torso_vx
    weight: -8.0306105245416877
    index: [7, 13]
    power: [1, 1]
  - expr: torso_z*ankle_4_vel
    weight: -12.842667288846529
    index: [0, 26]
    power: [1, 1]
  - expr: torso_qy*hip_1_vel*ankle_2_vel
    weight: 3.733793059475834
    index: [3, 19, 22]
    power: [1, 1, 1]
  - expr: torso_qx*hip_1_vel^2
    weight: 26.261249998322562
    index: [2, 19]
    power: [1, 2]
  - expr: ankle_4*ankle_2_vel^2
    weight: -148.43600966921539
    index: [12, 22]
    power: [1, 2]
  - expr: ankle_3*ankle_2_vel^2
    weight: 118.25170139994341
    index: [10, 22]
    power: [1, 2]
  - expr: torso_qz*hip_1_vel*ankle_2_vel
    weight: -97.276137603795746
    index: [4, 19, 22]
    power: [1, 1, 1]
  - expr: ankle_3*hip_1_vel*ankle_2_vel
    weight: 42.096007291061426
    index: [10, 19, 22]
    power: [1, 1, 1]
  - expr: torso_qw*hip_2*ankle_4
    weight: 0.78809322967062967
    index: [1, 7, 12]
    power: [1, 1, 1]
  - expr: torso_qw*hip_2*ankle_3
    weight: 1.1990708978551674
    index: [1, 7, 10]
    power: [1, 1, 1]

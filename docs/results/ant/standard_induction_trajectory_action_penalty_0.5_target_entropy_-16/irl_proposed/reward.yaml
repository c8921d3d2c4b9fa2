# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: ant
revision: 75
expression: -3.657*ankle_3_vel + 0.4652*ankle_4_vel - 311.1*ankle_3_vel^2 + 47.93*ankle_3_vel*ankle_4_vel - 17.2*ankle_3_vel^2*ankle_4_vel - 24.35*ankle_1 + 0.09362*torso_vz + 0.6594*torso_wx + 10.7*ankle_1*torso_vz + 12.33*ankle_1*torso_wx + 150*torso_vz*torso_wx + 454.9*ankle_1*torso_vz*torso_wx + 162*torso_z + 0.05011*torso_z*torso_vz + 2.838*torso_z*torso_wx + 427.6*torso_z*torso_vz*torso_wx + 4.378*hip_2 + 163.3*torso_vx - 8.087*hip_2*torso_vx - 12.97*torso_z*ankle_4_vel + 1.219*torso_qy*hip_1_vel^2 - 33.94*torso_qx*ankle_2_vel*hip_3_vel + 7.807*torso_qz*hip_2*ankle_4 - 6.342*torso_qz^2*hip_4 - 32.62*torso_qx*hip_3_vel*ankle_4_vel - 2.98*torso_qz*hip_4*ankle_4 + 0.168*torso_qw*hip_4*ankle_4 + 4.694*torso_qw*hip_2*ankle_4
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
  low: [-1.4981953032474058, -1.4999571925387869, -1.4927099821902543, -1.4327330470596036, -1.2755967647728694, -0.92964895094632827, -2.0174852571876851, -1.0082051802185745, -1.9386163005560815, -0.98081467549034951, -2.0319146228218528, -1.011263092418615, -2.0186479662412204, -12.137231010050929, -5.6966751873355577, -5.1724459640626943, -10.422110076113604, -10.741362013958677, -8.0653670983948658, -19.397799568827445, -20.751893483607908, -25.714939569526841, -16.505148726153944, -22.876465446370684, -23.18323435024606, -24.098925841470372, -20.388079049162791]
  high: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
terms:
  - expr: ankle_3_vel
    weight: -3.6567647432487993
    index: [24]
    power: [1]
  - expr: ankle_4_vel
    weight: 0.46521236600054727
    index: [26]
    power: [1]
  - expr: ankle_3_vel^2
    weight: -311.12274427803663
    index: [24]
    power: [2]
  - expr: ankle_3_vel*ankle_4_vel
    weight: 47.933009904099642
    index: [24, 26]
    power: [1, 1]
  - expr: ankle_3_vel^2*ankle_4_vel
    weight: -17.202123209752926
    index: [24, 26]
    power: [2, 1]
  - expr: ankle_1
    weight: -24.348413374935777
    index: [6]
    power: [1]
  - expr: torso_vz
    weight: 0.093624419179949278
    index: [15]
    power: [1]
  - expr: torso_wx
    weight: 0.65942200912497928
    index: [16]
    power: [1]
  - expr: ankle_1*torso_vz
    weight: 10.698317634652636
    index: [6, 15]
    power: [1, 1]
  - expr: ankle_1*torso_wx
    weight: 12.331098249920622
    index: [6, 16]
    power: [1, 1]
  - expr: torso_vz*torso_wx
    weight: 150.00734576637797
    index: [15, 16]
    power: [1, 1]
  - expr: ankle_1*torso_vz*torso_wx
    weight: 454.85834029170223
    index: [6, 15, 16]
    power: [1, 1, 1]
  - expr: torso_z
    weight: 161.98115779261192
    index: [0]
    power: [1]
  - expr: torso_z*torso_vz
    weight: 0.050106522029080842
    index: [0, 15]
    power: [1, 1]
  - expr: torso_z*torso_wx
    weight: 2.8382648282018796
    index: [0, 16]
    power: [1, 1]
  - expr: torso_z*torso_vz*torso_wx
    weight: 427.59783608600821
    index: [0, 15, 16]
    power: [1, 1, 1]
  - expr: hip_2
    weight: 4.3780543168711761
    index: [7]
    power: [1]
  - expr: torso_vx
    weight: 163.30641015534732
    index: [13]
    power: [1]
  - expr: hip_2*torso_vx
    weight: -8.0869351763581996
    index: [7, 13]
    power: [1, 1]
  - expr: torso_z*ankle_4_vel
    weight: -12.971646516366887
    index: [0, 26]
    power: [1, 1]
  - expr: torso_qy*hip_1_vel^2
    weight: 1.2186028444816719
    index: [3, 19]
    power: [1, 2]
  - expr: torso_qx*ankle_2_vel*hip_3_vel
    weight: -33.935575395354668
    index: [2, 22, 23]
    power: [1, 1, 1]
  - expr: torso_qz*hip_2*ankle_4
    weight: 7.8069245335536541
    index: [4, 7, 12]
    power: [1, 1, 1]
  - expr: torso_qz^2*hip_4
    weight: -6.3423116481067447
    index: [4, 11]
    power: [2, 1]
  - expr: torso_qx*hip_3_vel*ankle_4_vel
    weight: -32.618414906314023
    index: [2, 23, 26]
    power: [1, 1, 1]
  - expr: torso_qz*hip_4*ankle_4
    weight: -2.9804783909639161
    index: [4, 11, 12]
    power: [1, 1, 1]
  - expr: torso_qw*hip_4*ankle_4
    weight: 0.1679819107498067
    index: [1, 11, 12]
    power: [1, 1, 1]
  - expr: torso_qw*hip_2*ankle_4
    weight: 4.6942409385726922
    index: [1, 7, 12]
    power: [1, 1, 1]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: ant
revision: 195
expression: -7.478*ankle_3_vel + 0.9615*ankle_4_vel - 382.7*ankle_3_vel^2 + 211.3*ankle_3_vel*ankle_4_vel - 75.28*ankle_3_vel^2*ankle_4_vel - 20.63*ankle_1 + 0.01857*torso_vz + 1.239*torso_wx - 9.576*ankle_1*torso_vz - 45.09*ankle_1*torso_wx + 69.05*torso_vz*torso_wx - 59.74*ankle_1*torso_vz*torso_wx + 14.45*torso_z - 0.3564*torso_z*torso_vz - 0.4824*torso_z*torso_wx + 57.74*torso_z*torso_vz*torso_wx - 2.812*hip_2 + 203.6*torso_vx - 15.79*hip_2*torso_vx - 17.74*torso_z*ankle_4_vel + 17.68*torso_qw*hip_4*ankle_4 - 12.78*torso_qw*hip_2*ankle_4 + 96.62*torso_qz*ankle_2_vel*ankle_3_vel + 445.4*torso_qz*ankle_2_vel^2 + 15.19*hip_2*ankle_4*ankle_2_vel - 12.09*hip_2*ankle_3*ankle_2_vel + 80.15*ankle_2_vel^3 - 51.67*ankle_1_vel*ankle_2_vel^2
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
  low: [-1.4981953032474058, -1.4999571925387869, -1.4927099821902543, -1.4327330470596036, -1.2755967647728694, -0.92964895094632827, -2.0174852571876851, -1.0082051802185745, -1.9386163005560815, -0.98081467549034951, -2.0319146228218528, -1.011263092418615, -2.0186479662412204, -12.137231010050929, -5.6966751873355577, -5.1724459640626943, -10.422110076113604, -10.741362013958677, -8.0653670983948658, -19.397799568827445, -20.751893483607908, -25.714939569526841, -16.505148726153944, -22.876465446370684, -23.18323435024606, -24.098925841470372, -20.388079049162791]
  high: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
terms:
  - expr: ankle_3_vel
    weight: -7.4777179401031679
    index: [24]
    power: [1]
  - expr: ankle_4_vel
    weight: 0.96153548025966995
    index: [26]
    power: [1]
  - expr: ankle_3_vel^2
    weight: -382.67237863190803
    index: [24]
    power: [2]
  - expr: ankle_3_vel*ankle_4_vel
    weight: 211.29099616331212
    index: [24, 26]
    power: [1, 1]
  - expr: ankle_3_vel^2*ankle_4_vel
    weight: -75.278586134551432
    index: [24, 26]
    power: [2, 1]
  - expr: ankle_1
    weight: -20.632130856647262
    index: [6]
    power: [1]
  - expr: torso_vz
    weight: 0.018569469814914249
    index: [15]
    power: [1]
  - expr: torso_wx
    weight: 1.2388863368899705
    index: [16]
    power: [1]
  - expr: ankle_1*torso_vz
    weight: -9.5757928449924794
    index: [6, 15]
    power: [1, 1]
  - expr: ankle_1*torso_wx
    weight: -45.091399604729617
    index: [6, 16]
    power: [1, 1]
  - expr: torso_vz*torso_wx
    weight: 69.049355776592222
    index: [15, 16]
    power: [1, 1]
  - expr: ankle_1*torso_vz*torso_wx
    weight: -59.737895451119662
    index: [6, 15, 16]
    power: [1, 1, 1]
  - expr: torso_z
    weight: 14.45339388527486
    index: [0]
    power: [1]
  - expr: torso_z*torso_vz
    weight: -0.35635372263709147
    index: [0, 15]
    power: [1, 1]
  - expr: torso_z*torso_wx
    weight: -0.48241015307456325
    index: [0, 16]
    power: [1, 1]
  - expr: torso_z*torso_vz*torso_wx
    weight: 57.740086905302
    index: [0, 15, 16]
    power: [1, 1, 1]
  - expr: hip_2
    weight: -2.8118694963669051
    index: [7]
    power: [1]
  - expr: torso_vx
    weight: 203.59186198357597
    index: [13]
    power: [1]
  - expr: hip_2*torso_vx
    weight: -15.786999920806746
    index: [7, 13]
    power: [1, 1]
  - expr: torso_z*ankle_4_vel
    weight: -17.743509346682199
    index: [0, 26]
    power: [1, 1]
  - expr: torso_qw*hip_4*ankle_4
    weight: 17.678854763922576
    index: [1, 11, 12]
    power: [1, 1, 1]
  - expr: torso_qw*hip_2*ankle_4
    weight: -12.7820206167729
    index: [1, 7, 12]
    power: [1, 1, 1]
  - expr: torso_qz*ankle_2_vel*ankle_3_vel
    weight: 96.621938759043402
    index: [4, 22, 24]
    power: [1, 1, 1]
  - expr: torso_qz*ankle_2_vel^2
    weight: 445.42119811180913
    index: [4, 22]
    power: [1, 2]
  - expr: hip_2*ankle_4*ankle_2_vel
    weight: 15.193069032105857
    index: [7, 12, 22]
    power: [1, 1, 1]
  - expr: hip_2*ankle_3*ankle_2_vel
    weight: -12.085741580874997
    index: [7, 10, 22]
    power: [1, 1, 1]
  - expr: ankle_2_vel^3
    weight: 80.15206368215955
    index: [22]
    power: [3]
  - expr: ankle_1_vel*ankle_2_vel^2
    weight: -51.665122928115281
    index: [20, 22]
    power: [1, 2]

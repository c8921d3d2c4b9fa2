# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: ant
revision: 75
expression: -3.71*ankle_3_vel + 0.5217*ankle_4_vel - 196.4*ankle_3_vel^2 + 52.63*ankle_3_vel*ankle_4_vel - 68.66*ankle_3_vel^2*ankle_4_vel - 7.89*ankle_1 + 0.1212*torso_vz - 0.2249*torso_wx + 9.009*ankle_1*torso_vz + 2.199*ankle_1*torso_wx + 134*torso_vz*torso_wx + 375.3*ankle_1*torso_vz*torso_wx + 92.53*torso_z + 0.143*torso_z*torso_vz - 0.6865*torso_z*torso_wx + 368*torso_z*torso_vz*torso_wx - 1.441*hip_2 + 160.1*torso_vx - 8.264*hip_2*torso_vx - 12.75*torso_z*ankle_4_vel - 2.126*torso_qw*hip_2*ankle_4 + 1.866*torso_qw*hip_2*ankle_3 + 1.135*torso_qw*hip_4*ankle_4 - 2.021*hip_4*ankle_4^2 + 4.701*torso_qw*hip_2*ankle_2 + 1.907*hip_2*ankle_4^2 + 1.773*torso_qw*ankle_3*hip_4 - 3.444*torso_qw*ankle_2*hip_4 + 142.6*torso_qz*ankle_2_vel^2 - 110.5*torso_qz*torso_vz*ankle_2_vel - 4.757*torso_qw*ankle_1*hip_2 + 2.242*torso_qw*ankle_1*hip_4
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
  low: [-1.4981953032474058, -1.4999571925387869, -1.4927099821902543, -1.4327330470596036, -1.2755967647728694, -0.92964895094632827, -2.0174852571876851, -1.0082051802185745, -1.9386163005560815, -0.98081467549034951, -2.0319146228218528, -1.011263092418615, -2.0186479662412204, -12.137231010050929, -5.6966751873355577, -5.1724459640626943, -10.422110076113604, -10.741362013958677, -8.0653670983948658, -19.397799568827445, -20.751893483607908, -25.714939569526841, -16.505148726153944, -22.876465446370684, -23.18323435024606, -24.098925841470372, -20.388079049162791]
  high: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
terms:
  - expr: ankle_3_vel
    weight: -3.7104550432844943
    index: [24]
    power: [1]
  - expr: ankle_4_vel
    weight: 0.5216868461938321
    index: [26]
    power: [1]
  - expr: ankle_3_vel^2
    weight: -196.4150615773797
    index: [24]
    power: [2]
  - expr: ankle_3_vel*ankle_4_vel
    weight: 52.628344962416534
    index: [24, 26]
    power: [1, 1]
  - expr: ankle_3_vel^2*ankle_4_vel
    weight: -68.662417512551912
    index: [24, 26]
    power: [2, 1]
  - expr: ankle_1
    weight: -7.8897160839767313
    index: [6]
    power: [1]
  - expr: torso_vz
    weight: 0.12119290676447617
    index: [15]
    power: [1]
  - expr: torso_wx
    weight: -0.22489760154308736
    index: [16]
    power: [1]
  - expr: ankle_1*torso_vz
    weight: 9.0089608975633197
    index: [6, 15]
    power: [1, 1]
  - expr: ankle_1*torso_wx
    weight: 2.1991907296876336
    index: [6, 16]
    power: [1, 1]
  - expr: torso_vz*torso_wx
    weight: 133.97072374150622
    index: [15, 16]
    power: [1, 1]
  - expr: ankle_1*torso_vz*torso_wx
    weight: 375.3465997177808
    index: [6, 15, 16]
    power: [1, 1, 1]
  - expr: torso_z
    weight: 92.527868103806327
    index: [0]
    power: [1]
  - expr: torso_z*torso_vz
    weight: 0.14301585589045235
    index: [0, 15]
    power: [1, 1]
  - expr: torso_z*torso_wx
    weight: -0.68647627304392345
    index: [0, 16]
    power: [1, 1]
  - expr: torso_z*torso_vz*torso_wx
    weight: 368.03580952081671
    index: [0, 15, 16]
    power: [1, 1, 1]
  - expr: hip_2
    weight: -1.4405974508791692
    index: [7]
    power: [1]
  - expr: torso_vx
    weight: 160.10358459256088
    index: [13]
    power: [1]
  - expr: hip_2*torso_vx
    weight: -8.2642986496527993
    index: [7, 13]
    power: [1, 1]
  - expr: torso_z*ankle_4_vel
    weight: -12.748617895538253
    index: [0, 26]
    power: [1, 1]
  - expr: torso_qw*hip_2*ankle_4
    weight: -2.1256035737994736
    index: [1, 7, 12]
    power: [1, 1, 1]
  - expr: torso_qw*hip_2*ankle_3
    weight: 1.865577754123207
    index: [1, 7, 10]
    power: [1, 1, 1]
  - expr: torso_qw*hip_4*ankle_4
    weight: 1.1347923130519391
    index: [1, 11, 12]
    power: [1, 1, 1]
  - expr: hip_4*ankle_4^2
    weight: -2.021094146588851
    index: [11, 12]
    power: [1, 2]
  - expr: torso_qw*hip_2*ankle_2
    weight: 4.701237316905222
    index: [1, 7, 8]
    power: [1, 1, 1]
  - expr: hip_2*ankle_4^2
    weight: 1.9072339072736868
    index: [7, 12]
    power: [1, 2]
  - expr: torso_qw*ankle_3*hip_4
    weight: 1.7731467000313457
    index: [1, 10, 11]
    power: [1, 1, 1]
  - expr: torso_qw*ankle_2*hip_4
    weight: -3.4440463011140525
    index: [1, 8, 11]
    power: [1, 1, 1]
  - expr: torso_qz*ankle_2_vel^2
    weight: 142.55302023155772
    index: [4, 22]
    power: [1, 2]
  - expr: torso_qz*torso_vz*ankle_2_vel
    weight: -110.54362465257346
    index: [4, 15, 22]
    power: [1, 1, 1]
  - expr: torso_qw*ankle_1*hip_2
    weight: -4.7572526510805808
    index: [1, 6, 7]
    power: [1, 1, 1]
  - expr: torso_qw*ankle_1*hip_4
    weight: 2.2424563710605785
    index: [1, 6, 11]
    power: [1, 1, 1]

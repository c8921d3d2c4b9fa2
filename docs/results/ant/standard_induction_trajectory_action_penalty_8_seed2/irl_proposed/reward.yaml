# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: ant
revision: 75
expression: -3.987*ankle_3_vel + 0.5313*ankle_4_vel - 282.9*ankle_3_vel^2 + 48.87*ankle_3_vel*ankle_4_vel - 65.9*ankle_3_vel^2*ankle_4_vel - 9.976*ankle_1 + 0.1138*torso_vz - 0.2659*torso_wx + 6.205*ankle_1*torso_vz - 3.633*ankle_1*torso_wx + 113.6*torso_vz*torso_wx + 291.4*ankle_1*torso_vz*torso_wx + 74.79*torso_z + 0.1169*torso_z*torso_vz - 1.273*torso_z*torso_wx + 295.6*torso_z*torso_vz*torso_wx - 0.9792*hip_2 + 157.2*torso_vx - 8.088*hip_2*torso_vx - 12.55*torso_z*ankle_4_vel - 1.22*torso_qw*hip_2*ankle_4 + 3.618*torso_qw*hip_2*ankle_3 + 0.7641*torso_qw*hip_4*ankle_4 - 1.849*hip_4*ankle_4^2 + 5.322*torso_qw*hip_2*ankle_2 + 9.84*hip_2*ankle_4^2 + 0.7498*torso_qw*ankle_3*hip_4 - 3.303*torso_qw*ankle_2*hip_4
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
  low: [-1.4981953032474058, -1.4999571925387869, -1.4927099821902543, -1.4327330470596036, -1.2755967647728694, -0.92964895094632827, -2.0174852571876851, -1.0082051802185745, -1.9386163005560815, -0.98081467549034951, -2.0319146228218528, -1.011263092418615, -2.0186479662412204, -12.137231010050929, -5.6966751873355577, -5.1724459640626943, -10.422110076113604, -10.741362013958677, -8.0653670983948658, -19.397799568827445, -20.751893483607908, -25.714939569526841, -16.505148726153944, -22.876465446370684, -23.18323435024606, -24.098925841470372, -20.388079049162791]
  high: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
terms:
  - expr: ankle_3_vel
    weight: -3.9871180788717933
    index: [24]
    power: [1]
  - expr: ankle_4_vel
    weight: 0.53132886244924116
    index: [26]
    power: [1]
  - expr: ankle_3_vel^2
    weight: -282.91438310900156
    index: [24]
    power: [2]
  - expr: ankle_3_vel*ankle_4_vel
    weight: 48.867253423960776
    index: [24, 26]
    power: [1, 1]
  - expr: ankle_3_vel^2*ankle_4_vel
    weight: -65.901130914320788
    index: [24, 26]
    power: [2, 1]
  - expr: ankle_1
    weight: -9.9762829844771872
    index: [6]
    power: [1]
  - expr: torso_vz
    weight: 0.11380119483155174
    index: [15]
    power: [1]
  - expr: torso_wx
    weight: -0.26588427370209661
    index: [16]
    power: [1]
  - expr: ankle_1*torso_vz
    weight: 6.2049939727460117
    index: [6, 15]
    power: [1, 1]
  - expr: ankle_1*torso_wx
    weight: -3.6325279653029949
    index: [6, 16]
    power: [1, 1]
  - expr: torso_vz*torso_wx
    weight: 113.57876953959519
    index: [15, 16]
    power: [1, 1]
  - expr: ankle_1*torso_vz*torso_wx
    weight: 291.35108245439403
    index: [6, 15, 16]
    power: [1, 1, 1]
  - expr: torso_z
    weight: 74.792698106367126
    index: [0]
    power: [1]
  - expr: torso_z*torso_vz
    weight: 0.1168824589217336
    index: [0, 15]
    power: [1, 1]
  - expr: torso_z*torso_wx
    weight: -1.2732473102197996
    index: [0, 16]
    power: [1, 1]
  - expr: torso_z*torso_vz*torso_wx
    weight: 295.55991925794541
    index: [0, 15, 16]
    power: [1, 1, 1]
  - expr: hip_2
    weight: -0.97916507664232544
    index: [7]
    power: [1]
  - expr: torso_vx
    weight: 157.22551558744712
    index: [13]
    power: [1]
  - expr: hip_2*torso_vx
    weight: -8.0879285847846898
    index: [7, 13]
    power: [1, 1]
  - expr: torso_z*ankle_4_vel
    weight: -12.548032184709298
    index: [0, 26]
    power: [1, 1]
  - expr: torso_qw*hip_2*ankle_4
    weight: -1.220197768717036
    index: [1, 7, 12]
    power: [1, 1, 1]
  - expr: torso_qw*hip_2*ankle_3
    weight: 3.6181741559107019
    index: [1, 7, 10]
    power: [1, 1, 1]
  - expr: torso_qw*hip_4*ankle_4
    weight: 0.76408668630461518
    index: [1, 11, 12]
    power: [1, 1, 1]
  - expr: hip_4*ankle_4^2
    weight: -1.8492097128649154
    index: [11, 12]
    power: [1, 2]
  - expr: torso_qw*hip_2*ankle_2
    weight: 5.3220356033317024
    index: [1, 7, 8]
    power: [1, 1, 1]
  - expr: hip_2*ankle_4^2
    weight: 9.8396887001533333
    index: [7, 12]
    power: [1, 2]
  - expr: torso_qw*ankle_3*hip_4
    weight: 0.74977752019351418
    index: [1, 10, 11]
    power: [1, 1, 1]
  - expr: torso_qw*ankle_2*hip_4
    weight: -3.3026859462402989
    index: [1, 8, 11]
    power: [1, 1, 1]

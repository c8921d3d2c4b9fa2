# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: ant
revision: 75
expression: -4.212*ankle_3_vel + 0.4885*ankle_4_vel - 176.1*ankle_3_vel^2 + 110.7*ankle_3_vel*ankle_4_vel - 53.34*ankle_3_vel^2*ankle_4_vel - 11.21*ankle_1 + 0.08933*torso_vz + 0.3358*torso_wx + 7.481*ankle_1*torso_vz - 3.341*ankle_1*torso_wx + 120.2*torso_vz*torso_wx + 302.9*ankle_1*torso_vz*torso_wx + 53.72*torso_z + 0.06707*torso_z*torso_vz + 0.9109*torso_z*torso_wx + 318.4*torso_z*torso_vz*torso_wx - 1.496*hip_2 + 154.9*torso_vx - 8.708*hip_2*torso_vx - 11.7*torso_z*ankle_4_vel + 215.3*torso_qz*ankle_2_vel^2 - 386*ankle_4*ankle_2_vel^2 - 5.946*torso_qw*hip_2*ankle_4 - 0.8681*torso_qw*hip_4*ankle_4 - 3.271*hip_4*ankle_4^2 - 4.459*torso_qw*ankle_3*hip_4 - 7.105*torso_qw*ankle_2*hip_4 - 2.784*hip_2*ankle_4^2 + 1.4*torso_qw*hip_2*ankle_3 + 4.998*torso_qw*hip_2*ankle_2 - 6.526*torso_z*hip_2*ankle_4 - 4.851*torso_qw*ankle_1*hip_2
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
  low: [-1.4981953032474058, -1.4999571925387869, -1.4927099821902543, -1.4327330470596036, -1.2755967647728694, -0.92964895094632827, -2.0174852571876851, -1.0082051802185745, -1.9386163005560815, -0.98081467549034951, -2.0319146228218528, -1.011263092418615, -2.0186479662412204, -12.137231010050929, -5.6966751873355577, -5.1724459640626943, -10.422110076113604, -10.741362013958677, -8.0653670983948658, -19.397799568827445, -20.751893483607908, -25.714939569526841, -16.505148726153944, -22.876465446370684, -23.18323435024606, -24.098925841470372, -20.388079049162791]
  high: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
terms:
  - expr: ankle_3_vel
    weight: -4.2118676763056984
    index: [24]
    power: [1]
  - expr: ankle_4_vel
    weight: 0.48852656178554316
    index: [26]
    power: [1]
  - expr: ankle_3_vel^2
    weight: -176.06524562824112
    index: [24]
    power: [2]
  - expr: ankle_3_vel*ankle_4_vel
    weight: 110.65072820505159
    index: [24, 26]
    power: [1, 1]
  - expr: ankle_3_vel^2*ankle_4_vel
    weight: -53.343075660398583
    index: [24, 26]
    power: [2, 1]
  - expr: ankle_1
    weight: -11.214883824833654
    index: [6]
    power: [1]
  - expr: torso_vz
    weight: 0.089331570423906742
    index: [15]
    power: [1]
  - expr: torso_wx
    weight: 0.33577399241138856
    index: [16]
    power: [1]
  - expr: ankle_1*torso_vz
    weight: 7.4814773189607982
    index: [6, 15]
    power: [1, 1]
  - expr: ankle_1*torso_wx
    weight: -3.3406857570388242
    index: [6, 16]
    power: [1, 1]
  - expr: torso_vz*torso_wx
    weight: 120.24680104954399
    index: [15, 16]
    power: [1, 1]
  - expr: ankle_1*torso_vz*torso_wx
    weight: 302.94553098939787
    index: [6, 15, 16]
    power: [1, 1, 1]
  - expr: torso_z
    weight: 53.723859668892899
    index: [0]
    power: [1]
  - expr: torso_z*torso_vz
    weight: 0.067073619599710269
    index: [0, 15]
    power: [1, 1]
  - expr: torso_z*torso_wx
    weight: 0.91093763711482911
    index: [0, 16]
    power: [1, 1]
  - expr: torso_z*torso_vz*torso_wx
    weight: 318.43197930152439
    index: [0, 15, 16]
    power: [1, 1, 1]
  - expr: hip_2
    weight: -1.4964357703439404
    index: [7]
    power: [1]
  - expr: torso_vx
    weight: 154.88902448596795
    index: [13]
    power: [1]
  - expr: hip_2*torso_vx
    weight: -8.7083313612518314
    index: [7, 13]
    power: [1, 1]
  - expr: torso_z*ankle_4_vel
    weight: -11.696862275783349
    index: [0, 26]
    power: [1, 1]
  - expr: torso_qz*ankle_2_vel^2
    weight: 215.33054617951427
    index: [4, 22]
    power: [1, 2]
  - expr: ankle_4*ankle_2_vel^2
    weight: -386.02015114792977
    index: [12, 22]
    power: [1, 2]
  - expr: torso_qw*hip_2*ankle_4
    weight: -5.945575217766252
    index: [1, 7, 12]
    power: [1, 1, 1]
  - expr: torso_qw*hip_4*ankle_4
    weight: -0.86811716523284843
    index: [1, 11, 12]
    power: [1, 1, 1]
  - expr: hip_4*ankle_4^2
    weight: -3.2706414839943765
    index: [11, 12]
    power: [1, 2]
  - expr: torso_qw*ankle_3*hip_4
    weight: -4.4587222485404565
    index: [1, 10, 11]
    power: [1, 1, 1]
  - expr: torso_qw*ankle_2*hip_4
    weight: -7.1054305818044305
    index: [1, 8, 11]
    power: [1, 1, 1]
  - expr: hip_2*ankle_4^2
    weight: -2.7837480318087398
    index: [7, 12]
    power: [1, 2]
  - expr: torso_qw*hip_2*ankle_3
    weight: 1.4002744250606738
    index: [1, 7, 10]
    power: [1, 1, 1]
  - expr: torso_qw*hip_2*ankle_2
    weight: 4.9978826943737467
    index: [1, 7, 8]
    power: [1, 1, 1]
  - expr: torso_z*hip_2*ankle_4
    weight: -6.5255958759345072
    index: [0, 7, 12]
    power: [1, 1, 1]
  - expr: torso_qw*ankle_1*hip_2
    weight: -4.8509112089205919
    index: [1, 6, 7]
    power: [1, 1, 1]

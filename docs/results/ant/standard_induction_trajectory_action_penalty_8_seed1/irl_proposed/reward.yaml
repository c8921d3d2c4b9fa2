# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: ant
revision: 75
expression: -5.556*ankle_3_vel + 0.6309*ankle_4_vel - 263.7*ankle_3_vel^2 + 102.6*ankle_3_vel*ankle_4_vel - 84.35*ankle_3_vel^2*ankle_4_vel - 15.56*ankle_1 + 0.07548*torso_vz + 0.3531*torso_wx + 0.4688*ankle_1*torso_vz - 13.67*ankle_1*torso_wx + 73.3*torso_vz*torso_wx + 113.7*ankle_1*torso_vz*torso_wx + 39.94*torso_z - 0.01174*torso_z*torso_vz + 0.9939*torso_z*torso_wx + 150*torso_z*torso_vz*torso_wx - 1.756*hip_2 + 148*torso_vx - 10.04*hip_2*torso_vx - 12.28*torso_z*ankle_4_vel + 2.236*torso_qw*hip_4*ankle_4 - 13.8*torso_qw*hip_2*ankle_4 + 23.44*torso_qz*ankle_2_vel*ankle_3_vel + 224.6*torso_qz*ankle_2_vel^2 - 7.72*hip_2*ankle_4*ankle_2_vel - 9.49*hip_2*ankle_3*ankle_2_vel + 78.18*ankle_2_vel^3 - 50.84*ankle_1_vel*ankle_2_vel^2
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
  low: [-1.4981953032474058, -1.4999571925387869, -1.4927099821902543, -1.4327330470596036, -1.2755967647728694, -0.92964895094632827, -2.0174852571876851, -1.0082051802185745, -1.9386163005560815, -0.98081467549034951, -2.0319146228218528, -1.011263092418615, -2.0186479662412204, -12.137231010050929, -5.6966751873355577, -5.1724459640626943, -10.422110076113604, -10.741362013958677, -8.0653670983948658, -19.397799568827445, -20.751893483607908, -25.714939569526841, -16.505148726153944, -22.876465446370684, -23.18323435024606, -24.098925841470372, -20.388079049162791]
  high: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
terms:
  - expr: ankle_3_vel
    weight: -5.5563561963171937
    index: [24]
    power: [1]
  - expr: ankle_4_vel
    weight: 0.63091997957904655
    index: [26]
    power: [1]
  - expr: ankle_3_vel^2
    weight: -263.69398088254462
    index: [24]
    power: [2]
  - expr: ankle_3_vel*ankle_4_vel
    weight: 102.55283991754806
    index: [24, 26]
    power: [1, 1]
  - expr: ankle_3_vel^2*ankle_4_vel
    weight: -84.346014218040466
    index: [24, 26]
    power: [2, 1]
  - expr: ankle_1
    weight: -15.562474271196001
    index: [6]
    power: [1]
  - expr: torso_vz
    weight: 0.075477481009378344
    index: [15]
    power: [1]
  - expr: torso_wx
    weight: 0.35305117433305627
    index: [16]
    power: [1]
  - expr: ankle_1*torso_vz
    weight: 0.46875819603975005
    index: [6, 15]
    power: [1, 1]
  - expr: ankle_1*torso_wx
    weight: -13.670534448603155
    index: [6, 16]
    power: [1, 1]
  - expr: torso_vz*torso_wx
    weight: 73.300202289475877
    index: [15, 16]
    power: [1, 1]
  - expr: ankle_1*torso_vz*torso_wx
    weight: 113.69943110297895
    index: [6, 15, 16]
    power: [1, 1, 1]
  - expr: torso_z
    weight: 39.938987746082788
    index: [0]
    power: [1]
  - expr: torso_z*torso_vz
    weight: -0.011743132412890343
    index: [0, 15]
    power: [1, 1]
  - expr: torso_z*torso_wx
    weight: 0.99393330146855219
    index: [0, 16]
    power: [1, 1]
  - expr: torso_z*torso_vz*torso_wx
    weight: 149.99092428012779
    index: [0, 15, 16]
    power: [1, 1, 1]
  - expr: hip_2
    weight: -1.7556975987050145
    index: [7]
    power: [1]
  - expr: torso_vx
    weight: 147.9508323304776
    index: [13]
    power: [1]
  - expr: hip_2*torso_vx
    weight: -10.039107350140856
    index: [7, 13]
    power: [1, 1]
  - expr: torso_z*ankle_4_vel
    weight: -12.283133378564123
    index: [0, 26]
    power: [1, 1]
  - expr: torso_qw*hip_4*ankle_4
    weight: 2.2358180319409753
    index: [1, 11, 12]
    power: [1, 1, 1]
  - expr: torso_qw*hip_2*ankle_4
    weight: -13.804041725639433
    index: [1, 7, 12]
    power: [1, 1, 1]
  - expr: torso_qz*ankle_2_vel*ankle_3_vel
    weight: 23.441040998687697
    index: [4, 22, 24]
    power: [1, 1, 1]
  - expr: torso_qz*ankle_2_vel^2
    weight: 224.58695568516765
    index: [4, 22]
    power: [1, 2]
  - expr: hip_2*ankle_4*ankle_2_vel
    weight: -7.7204241036646373
    index: [7, 12, 22]
    power: [1, 1, 1]
  - expr: hip_2*ankle_3*ankle_2_vel
    weight: -9.4900845772730893
    index: [7, 10, 22]
    power: [1, 1, 1]
  - expr: ankle_2_vel^3
    weight: 78.184678561513479
    index: [22]
    power: [3]
  - expr: ankle_1_vel*ankle_2_vel^2
    weight: -50.838760497908211
    index: [20, 22]
    power: [1, 2]

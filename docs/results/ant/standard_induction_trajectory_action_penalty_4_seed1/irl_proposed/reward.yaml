# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: ant
revision: 75
expression: -4.967*ankle_3_vel + 0.5194*ankle_4_vel - 220.8*ankle_3_vel^2 + 68.34*ankle_3_vel*ankle_4_vel - 80.88*ankle_3_vel^2*ankle_4_vel - 6.806*ankle_1 + 0.1157*torso_vz + 0.2782*torso_wx + 3.378*ankle_1*torso_vz - 4.013*ankle_1*torso_wx + 103*torso_vz*torso_wx + 224.3*ankle_1*torso_vz*torso_wx + 91.45*torso_z + 0.1145*torso_z*torso_vz + 2.295*torso_z*torso_wx + 256.5*torso_z*torso_vz*torso_wx - 0.457*hip_2 + 159.8*torso_vx - 6.998*hip_2*torso_vx - 13.68*torso_z*ankle_4_vel + 0.5314*torso_qw*hip_2*ankle_4 + 14.08*torso_qw*hip_4*ankle_4 - 3.543*hip_4*ankle_4^2 + 7.609*hip_2*ankle_4^2 - 7.633*torso_qw*hip_2*ankle_3 + 6.375*torso_qw*hip_2*ankle_2 + 2.028*torso_qz^2*hip_4 + 3.025*torso_qz*hip_2*ankle_4
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
  low: [-1.4981953032474058, -1.4999571925387869, -1.4927099821902543, -1.4327330470596036, -1.2755967647728694, -0.92964895094632827, -2.0174852571876851, -1.0082051802185745, -1.9386163005560815, -0.98081467549034951, -2.0319146228218528, -1.011263092418615, -2.0186479662412204, -12.137231010050929, -5.6966751873355577, -5.1724459640626943, -10.422110076113604, -10.741362013958677, -8.0653670983948658, -19.397799568827445, -20.751893483607908, -25.714939569526841, -16.505148726153944, -22.876465446370684, -23.18323435024606, -24.098925841470372, -20.388079049162791]
  high: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
terms:
  - expr: ankle_3_vel
    weight: -4.9667832627761719
    index: [24]
    power: [1]
  - expr: ankle_4_vel
    weight: 0.51941033103916756
    index: [26]
    power: [1]
  - expr: ankle_3_vel^2
    weight: -220.75976715274189
    index: [24]
    power: [2]
  - expr: ankle_3_vel*ankle_4_vel
    weight: 68.337380739195538
    index: [24, 26]
    power: [1, 1]
  - expr: ankle_3_vel^2*ankle_4_vel
    weight: -80.878420300632527
    index: [24, 26]
    power: [2, 1]
  - expr: ankle_1
    weight: -6.8058098932599123
    index: [6]
    power: [1]
  - expr: torso_vz
    weight: 0.11570830311816356
    index: [15]
    power: [1]
  - expr: torso_wx
    weight: 0.27821922298705115
    index: [16]
    power: [1]
  - expr: ankle_1*torso_vz
    weight: 3.3783783524408757
    index: [6, 15]
    power: [1, 1]
  - expr: ankle_1*torso_wx
    weight: -4.0125517402740485
    index: [6, 16]
    power: [1, 1]
  - expr: torso_vz*torso_wx
    weight: 103.0034591380232
    index: [15, 16]
    power: [1, 1]
  - expr: ankle_1*torso_vz*torso_wx
    weight: 224.26886247037442
    index: [6, 15, 16]
    power: [1, 1, 1]
  - expr: torso_z
    weight: 91.45245854859057
    index: [0]
    power: [1]
  - expr: torso_z*torso_vz
    weight: 0.11448090776084537
    index: [0, 15]
    power: [1, 1]
  - expr: torso_z*torso_wx
    weight: 2.2946401026332754
    index: [0, 16]
    power: [1, 1]
  - expr: torso_z*torso_vz*torso_wx
    weight: 256.54290751526332
    index: [0, 15, 16]
    power: [1, 1, 1]
  - expr: hip_2
    weight: -0.45699315324774548
    index: [7]
    power: [1]
  - expr: torso_vx
    weight: 159.82071605022742
    index: [13]
    power: [1]
  - expr: hip_2*torso_vx
    weight: -6.998235647066716
    index: [7, 13]
    power: [1, 1]
  - expr: torso_z*ankle_4_vel
    weight: -13.684408097168626
    index: [0, 26]
    power: [1, 1]
  - expr: torso_qw*hip_2*ankle_4
    weight: 0.53136513645661132
    index: [1, 7, 12]
    power: [1, 1, 1]
  - expr: torso_qw*hip_4*ankle_4
    weight: 14.081371299578096
    index: [1, 11, 12]
    power: [1, 1, 1]
  - expr: hip_4*ankle_4^2
    weight: -3.5426325862051771
    index: [11, 12]
    power: [1, 2]
  - expr: hip_2*ankle_4^2
    weight: 7.6089947893856733
    index: [7, 12]
    power: [1, 2]
  - expr: torso_qw*hip_2*ankle_3
    weight: -7.6329670524487936
    index: [1, 7, 10]
    power: [1, 1, 1]
  - expr: torso_qw*hip_2*ankle_2
    weight: 6.3753696084421092
    index: [1, 7, 8]
    power: [1, 1, 1]
  - expr: torso_qz^2*hip_4
    weight: 2.027762422989809
    index: [4, 11]
    power: [2, 1]
  - expr: torso_qz*hip_2*ankle_4
    weight: 3.0253366963531971
    index: [4, 7, 12]
    power: [1, 1, 1]

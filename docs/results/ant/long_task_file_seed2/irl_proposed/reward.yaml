# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: ant
revision: 195
expression: -8.506*ankle_3_vel + 0.9435*ankle_4_vel - 539.4*ankle_3_vel^2 + 100.7*ankle_3_vel*ankle_4_vel - 116*ankle_3_vel^2*ankle_4_vel - 25.72*ankle_1 + 0.08927*torso_vz - 2.091*torso_wx - 5.843*ankle_1*torso_vz - 49.7*ankle_1*torso_wx + 63.62*torso_vz*torso_wx - 73.04*ankle_1*torso_vz*torso_wx + 53.51*torso_z - 0.1261*torso_z*torso_vz - 10.26*torso_z*torso_wx + 24.38*torso_z*torso_vz*torso_wx - 0.8671*hip_2 + 230.5*torso_vx - 11.43*hip_2*torso_vx - 19.91*torso_z*ankle_4_vel - 0.6759*torso_qw*hip_2*ankle_4 - 4.659*torso_qw*hip_2*ankle_3 + 5.472*torso_qw*hip_4*ankle_4 + 1.441*hip_4*ankle_4^2 + 8.28*torso_qw*hip_2*ankle_2 + 10.27*hip_2*ankle_4^2 - 4.036*torso_qw*ankle_3*hip_4 - 5.68*torso_qw*ankle_2*hip_4
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
  low: [-1.4981953032474058, -1.4999571925387869, -1.4927099821902543, -1.4327330470596036, -1.2755967647728694, -0.92964895094632827, -2.0174852571876851, -1.0082051802185745, -1.9386163005560815, -0.98081467549034951, -2.0319146228218528, -1.011263092418615, -2.0186479662412204, -12.137231010050929, -5.6966751873355577, -5.1724459640626943, -10.422110076113604, -10.741362013958677, -8.0653670983948658, -19.397799568827445, -20.751893483607908, -25.714939569526841, -16.505148726153944, -22.876465446370684, -23.18323435024606, -24.098925841470372, -20.388079049162791]
  high: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
terms:
  - expr: ankle_3_vel
    weight: -8.5055199348375208
    index: [24]
    power: [1]
  - expr: ankle_4_vel
    weight: 0.94349586513611483
    index: [26]
    power: [1]
  - expr: ankle_3_vel^2
    weight: -539.44531989023335
    index: [24]
    power: [2]
  - expr: ankle_3_vel*ankle_4_vel
    weight: 100.70182376580843
    index: [24, 26]
    power: [1, 1]
  - expr: ankle_3_vel^2*ankle_4_vel
    weight: -116.0021690150473
    index: [24, 26]
    power: [2, 1]
  - expr: ankle_1
    weight: -25.718992297249745
    index: [6]
    power: [1]
  - expr: torso_vz
    weight: 0.089267281503952051
    index: [15]
    power: [1]
  - expr: torso_wx
    weight: -2.090756855828602
    index: [16]
    power: [1]
  - expr: ankle_1*torso_vz
    weight: -5.8434951642672006
    index: [6, 15]
    power: [1, 1]
  - expr: ankle_1*torso_wx
    weight: -49.698249169928438
    index: [6, 16]
    power: [1, 1]
  - expr: torso_vz*torso_wx
    weight: 63.621472413028997
    index: [15, 16]
    power: [1, 1]
  - expr: ankle_1*torso_vz*torso_wx
    weight: -73.038121931080411
    index: [6, 15, 16]
    power: [1, 1, 1]
  - expr: torso_z
    weight: 53.505137817555905
    index: [0]
    power: [1]
  - expr: torso_z*torso_vz
    weight: -0.12608047504770978
    index: [0, 15]
    power: [1, 1]
  - expr: torso_z*torso_wx
    weight: -10.258395682168171
    index: [0, 16]
    power: [1, 1]
  - expr: torso_z*torso_vz*torso_wx
    weight: 24.380661809222197
    index: [0, 15, 16]
    power: [1, 1, 1]
  - expr: hip_2
    weight: -0.86706188530622386
    index: [7]
    power: [1]
  - expr: torso_vx
    weight: 230.48557247569485
    index: [13]
    power: [1]
  - expr: hip_2*torso_vx
    weight: -11.427422235748141
    index: [7, 13]
    power: [1, 1]
  - expr: torso_z*ankle_4_vel
    weight: -19.907107860537529
    index: [0, 26]
    power: [1, 1]
  - expr: torso_qw*hip_2*ankle_4
    weight: -0.67591964241001423
    index: [1, 7, 12]
    power: [1, 1, 1]
  - expr: torso_qw*hip_2*ankle_3
    weight: -4.658568999075217
    index: [1, 7, 10]
    power: [1, 1, 1]
  - expr: torso_qw*hip_4*ankle_4
    weight: 5.4721955690386856
    index: [1, 11, 12]
    power: [1, 1, 1]
  - expr: hip_4*ankle_4^2
    weight: 1.4411491406955228
    index: [11, 12]
    power: [1, 2]
  - expr: torso_qw*hip_2*ankle_2
    weight: 8.2797503187701551
    index: [1, 7, 8]
    power: [1, 1, 1]
  - expr: hip_2*ankle_4^2
    weight: 10.265318601976718
    index: [7, 12]
    power: [1, 2]
  - expr: torso_qw*ankle_3*hip_4
    weight: -4.0357824191591307
    index: [1, 10, 11]
    power: [1, 1, 1]
  - expr: torso_qw*ankle_2*hip_4
    weight: -5.6802361671780917
    index: [1, 8, 11]
    power: [1, 1, 1]

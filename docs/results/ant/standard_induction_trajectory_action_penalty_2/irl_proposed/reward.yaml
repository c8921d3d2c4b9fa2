# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: ant
revision: 75
expression: -5.374*ankle_3_vel + 0.5736*ankle_4_vel - 213*ankle_3_vel^2 + 90.33*ankle_3_vel*ankle_4_vel - 30.28*ankle_3_vel^2*ankle_4_vel - 8.824*ankle_1 + 0.08182*torso_vz + 0.212*torso_wx + 8.802*ankle_1*torso_vz + 5.566*ankle_1*torso_wx + 142.4*torso_vz*torso_wx + 413.4*ankle_1*torso_vz*torso_wx + 123.6*torso_z + 0.006662*torso_z*torso_vz + 0.6888*torso_z*torso_wx + 398.8*torso_z*torso_vz*torso_wx + 0.8141*hip_2 + 162*torso_vx - 7.923*hip_2*torso_vx - 12.2*torso_z*ankle_4_vel - 3.562*torso_qz^2*hip_4 + 12.17*torso_qz^2*hip_2 - 8.024*torso_qz*hip_2*ankle_4 + 17*torso_qz*ankle_1*hip_2 - 11.74*torso_qz*ankle_2_vel^2 - 265*ankle_4*ankle_2_vel^2 - 1.794*torso_qw*hip_2*ankle_4 + 0.6434*torso_qw*hip_2*ankle_3
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
  low: [-1.4981953032474058, -1.4999571925387869, -1.4927099821902543, -1.4327330470596036, -1.2755967647728694, -0.92964895094632827, -2.0174852571876851, -1.0082051802185745, -1.9386163005560815, -0.98081467549034951, -2.0319146228218528, -1.011263092418615, -2.0186479662412204, -12.137231010050929, -5.6966751873355577, -5.1724459640626943, -10.422110076113604, -10.741362013958677, -8.0653670983948658, -19.397799568827445, -20.751893483607908, -25.714939569526841, -16.505148726153944, -22.876465446370684, -23.18323435024606, -24.098925841470372, -20.388079049162791]
  high: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
terms:
  - expr: ankle_3_vel
    weight: -5.3744678644221269
    index: [24]
    power: [1]
  - expr: ankle_4_vel
    weight: 0.57359667725772656
    index: [26]
    power: [1]
  - expr: ankle_3_vel^2
    weight: -212.9995296588591
    index: [24]
    power: [2]
  - expr: ankle_3_vel*ankle_4_vel
    weight: 90.326394874068768
    index: [24, 26]
    power: [1, 1]
  - expr: ankle_3_vel^2*ankle_4_vel
    weight: -30.278761321356505
    index: [24, 26]
    power: [2, 1]
  - expr: ankle_1
    weight: -8.8239344848745134
    index: [6]
    power: [1]
  - expr: torso_vz
    weight: 0.081815053352616629
    index: [15]
    power: [1]
  - expr: torso_wx
    weight: 0.21203463686344934
    index: [16]
    power: [1]
  - expr: ankle_1*torso_vz
    weight: 8.8015986378364914
    index: [6, 15]
    power: [1, 1]
  - expr: ankle_1*torso_wx
    weight: 5.5660138591288693
    index: [6, 16]
    power: [1, 1]
  - expr: torso_vz*torso_wx
    weight: 142.41167785987281
    index: [15, 16]
    power: [1, 1]
  - expr: ankle_1*torso_vz*torso_wx
    weight: 413.37432196459685
    index: [6, 15, 16]
    power: [1, 1, 1]
  - expr: torso_z
    weight: 123.60906879888941
    index: [0]
    power: [1]
  - expr: torso_z*torso_vz
    weight: 0.0066615124666471147
    index: [0, 15]
    power: [1, 1]
  - expr: torso_z*torso_wx
    weight: 0.68882114665218019
    index: [0, 16]
    power: [1, 1]
  - expr: torso_z*torso_vz*torso_wx
    weight: 398.7872499746166
    index: [0, 15, 16]
    power: [1, 1, 1]
  - expr: hip_2
    weight: 0.81406152150883326
    index: [7]
    power: [1]
  - expr: torso_vx
    weight: 161.99083137542956
    index: [13]
    power: [1]
  - expr: hip_2*torso_vx
    weight: -7.9234035783276333
    index: [7, 13]
    power: [1, 1]
  - expr: torso_z*ankle_4_vel
    weight: -12.202896514425113
    index: [0, 26]
    power: [1, 1]
  - expr: torso_qz^2*hip_4
    weight: -3.5618736901711952
    index: [4, 11]
    power: [2, 1]
  - expr: torso_qz^2*hip_2
    weight: 12.167153640611561
    index: [4, 7]
    power: [2, 1]
  - expr: torso_qz*hip_2*ankle_4
    weight: -8.0244889527946928
    index: [4, 7, 12]
    power: [1, 1, 1]
  - expr: torso_qz*ankle_1*hip_2
    weight: 16.997235832817559
    index: [4, 6, 7]
    power: [1, 1, 1]
  - expr: torso_qz*ankle_2_vel^2
    weight: -11.735907212437684
    index: [4, 22]
    power: [1, 2]
  - expr: ankle_4*ankle_2_vel^2
    weight: -264.9968705457681
    index: [12, 22]
    power: [1, 2]
  - expr: torso_qw*hip_2*ankle_4
    weight: -1.7941845529461549
    index: [1, 7, 12]
    power: [1, 1, 1]
  - expr: torso_qw*hip_2*ankle_3
    weight: 0.64341112207331319
    index: [1, 7, 10]
    power: [1, 1, 1]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: ant
revision: 75
expression: -4.541*ankle_3_vel + 0.7008*ankle_4_vel - 295.3*ankle_3_vel^2 + 92.06*ankle_3_vel*ankle_4_vel - 17.34*ankle_3_vel^2*ankle_4_vel - 16.16*ankle_1 + 0.006252*torso_vz + 0.252*torso_wx + 7.142*ankle_1*torso_vz + 4.509*ankle_1*torso_wx + 139.4*torso_vz*torso_wx + 395.1*ankle_1*torso_vz*torso_wx + 121.6*torso_z - 0.2274*torso_z*torso_vz + 0.998*torso_z*torso_wx + 387.8*torso_z*torso_vz*torso_wx + 1.072*hip_2 + 161.5*torso_vx - 8.258*hip_2*torso_vx - 12.11*torso_z*ankle_4_vel + 12.17*torso_qy*torso_wz*hip_1_vel + 8.899*torso_qy*hip_1_vel^2 - 1.941*torso_qw*hip_2*ankle_4 - 6.043*torso_qw*ankle_1*hip_2 + 2.313*torso_qz*hip_2*ankle_4 - 12.44*torso_qz^2*hip_4 - 38.23*torso_qz*ankle_2_vel^2 - 236.9*ankle_3*torso_wz*hip_1_vel
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
  low: [-1.4981953032474058, -1.4999571925387869, -1.4927099821902543, -1.4327330470596036, -1.2755967647728694, -0.92964895094632827, -2.0174852571876851, -1.0082051802185745, -1.9386163005560815, -0.98081467549034951, -2.0319146228218528, -1.011263092418615, -2.0186479662412204, -12.137231010050929, -5.6966751873355577, -5.1724459640626943, -10.422110076113604, -10.741362013958677, -8.0653670983948658, -19.397799568827445, -20.751893483607908, -25.714939569526841, -16.505148726153944, -22.876465446370684, -23.18323435024606, -24.098925841470372, -20.388079049162791]
  high: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
terms:
  - expr: ankle_3_vel
    weight: -4.5413029248636319
    index: [24]
    power: [1]
  - expr: ankle_4_vel
    weight: 0.70077779681755326
    index: [26]
    power: [1]
  - expr: ankle_3_vel^2
    weight: -295.26909154963818
    index: [24]
    power: [2]
  - expr: ankle_3_vel*ankle_4_vel
    weight: 92.056800745275766
    index: [24, 26]
    power: [1, 1]
  - expr: ankle_3_vel^2*ankle_4_vel
    weight: -17.338528966966081
    index: [24, 26]
    power: [2, 1]
  - expr: ankle_1
    weight: -16.159808567360013
    index: [6]
    power: [1]
  - expr: torso_vz
    weight: 0.0062523168729458223
    index: [15]
    power: [1]
  - expr: torso_wx
    weight: 0.25199291364236853
    index: [16]
    power: [1]
  - expr: ankle_1*torso_vz
    weight: 7.1416313207620661
    index: [6, 15]
    power: [1, 1]
  - expr: ankle_1*torso_wx
    weight: 4.5090366852882076
    index: [6, 16]
    power: [1, 1]
  - expr: torso_vz*torso_wx
    weight: 139.35905963079807
    index: [15, 16]
    power: [1, 1]
  - expr: ankle_1*torso_vz*torso_wx
    weight: 395.05081825742462
    index: [6, 15, 16]
    power: [1, 1, 1]
  - expr: torso_z
    weight: 121.61219788339659
    index: [0]
    power: [1]
  - expr: torso_z*torso_vz
    weight: -0.22739019211559769
    index: [0, 15]
    power: [1, 1]
  - expr: torso_z*torso_wx
    weight: 0.99802404238135445
    index: [0, 16]
    power: [1, 1]
  - expr: torso_z*torso_vz*torso_wx
    weight: 387.7557465635598
    index: [0, 15, 16]
    power: [1, 1, 1]
  - expr: hip_2
    weight: 1.0715740017643809
    index: [7]
    power: [1]
  - expr: torso_vx
    weight: 161.5397460760135
    index: [13]
    power: [1]
  - expr: hip_2*torso_vx
    weight: -8.2579945444188727
    index: [7, 13]
    power: [1, 1]
  - expr: torso_z*ankle_4_vel
    weight: -12.113993490209603
    index: [0, 26]
    power: [1, 1]
  - expr: torso_qy*torso_wz*hip_1_vel
    weight: 12.166827738159771
    index: [3, 18, 19]
    power: [1, 1, 1]
  - expr: torso_qy*hip_1_vel^2
    weight: 8.8994478284092171
    index: [3, 19]
    power: [1, 2]
  - expr: torso_qw*hip_2*ankle_4
    weight: -1.9406064801245317
    index: [1, 7, 12]
    power: [1, 1, 1]
  - expr: torso_qw*ankle_1*hip_2
    weight: -6.043231023377845
    index: [1, 6, 7]
    power: [1, 1, 1]
  - expr: torso_qz*hip_2*ankle_4
    weight: 2.3126299436964439
    index: [4, 7, 12]
    power: [1, 1, 1]
  - expr: torso_qz^2*hip_4
    weight: -12.43658149747797
    index: [4, 11]
    power: [2, 1]
  - expr: torso_qz*ankle_2_vel^2
    weight: -38.231080037768116
    index: [4, 22]
    power: [1, 2]
  - expr: ankle_3*torso_wz*hip_1_vel
    weight: -236.90773316767871
    index: [10, 18, 19]
    power: [1, 1, 1]

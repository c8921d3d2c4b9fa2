# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: ant
revision: 75
expression: -2.84*ankle_3_vel + 0.454*ankle_4_vel - 207.2*ankle_3_vel^2 + 47.16*ankle_3_vel*ankle_4_vel - 59.46*ankle_3_vel^2*ankle_4_vel - 14.67*ankle_1 + 0.07348*torso_vz + 0.7457*torso_wx + 11.13*ankle_1*torso_vz + 14.77*ankle_1*torso_wx + 157.7*torso_vz*torso_wx + 485.8*ankle_1*torso_vz*torso_wx + 96.58*torso_z + 0.02758*torso_z*torso_vz + 3.13*torso_z*torso_wx + 456.1*torso_z*torso_vz*torso_wx + 0.164*hip_2 + 163.6*torso_vx - 8.02*hip_2*torso_vx - 12.82*torso_z*ankle_4_vel + 14.31*torso_qz*hip_2*ankle_4 + 9.564*torso_qw*hip_2*ankle_4 - 92.18*torso_qy*ankle_1_vel*ankle_2_vel - 2.417*torso_qy*ankle_2_vel^2 + 22.34*torso_qz*hip_4*ankle_4 - 11.23*torso_qz*ankle_1*hip_2 + 49.77*ankle_4*hip_1_vel*ankle_2_vel - 194.1*ankle_4*ankle_2_vel^2
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
  low: [-1.4981953032474058, -1.4999571925387869, -1.4927099821902543, -1.4327330470596036, -1.2755967647728694, -0.92964895094632827, -2.0174852571876851, -1.0082051802185745, -1.9386163005560815, -0.98081467549034951, -2.0319146228218528, -1.011263092418615, -2.0186479662412204, -12.137231010050929, -5.6966751873355577, -5.1724459640626943, -10.422110076113604, -10.741362013958677, -8.0653670983948658, -19.397799568827445, -20.751893483607908, -25.714939569526841, -16.505148726153944, -22.876465446370684, -23.18323435024606, -24.098925841470372, -20.388079049162791]
  high: [1.4981953032474058, 1.4999571925387869, 1.4927099821902543, 1.4327330470596036, 1.2755967647728694, 0.92964895094632827, 2.0174852571876851, 1.0082051802185745, 1.9386163005560815, 0.98081467549034951, 2.0319146228218528, 1.011263092418615, 2.0186479662412204, 12.137231010050929, 5.6966751873355577, 5.1724459640626943, 10.422110076113604, 10.741362013958677, 8.0653670983948658, 19.397799568827445, 20.751893483607908, 25.714939569526841, 16.505148726153944, 22.876465446370684, 23.18323435024606, 24.098925841470372, 20.388079049162791]
terms:
  - expr: ankle_3_vel
    weight: -2.8395545282858081
    index: [24]
    power: [1]
  - expr: ankle_4_vel
    weight: 0.45397986315513777
    index: [26]
    power: [1]
  - expr: ankle_3_vel^2
    weight: -207.17848374435974
    index: [24]
    power: [2]
  - expr: ankle_3_vel*ankle_4_vel
    weight: 47.160092681029624
    index: [24, 26]
    power: [1, 1]
  - expr: ankle_3_vel^2*ankle_4_vel
    weight: -59.456846907224033
    index: [24, 26]
    power: [2, 1]
  - expr: ankle_1
    weight: -14.670712286661272
    index: [6]
    power: [1]
  - expr: torso_vz
    weight: 0.073476866267902174
    index: [15]
    power: [1]
  - expr: torso_wx
    weight: 0.74573070093694505
    index: [16]
    power: [1]
  - expr: ankle_1*torso_vz
    weight: 11.126731297609485
    index: [6, 15]
    power: [1, 1]
  - expr: ankle_1*torso_wx
    weight: 14.769803108449681
    index: [6, 16]
    power: [1, 1]
  - expr: torso_vz*torso_wx
    weight: 157.67802180479728
    index: [15, 16]
    power: [1, 1]
  - expr: ankle_1*torso_vz*torso_wx
    weight: 485.83895833783333
    index: [6, 15, 16]
    power: [1, 1, 1]
  - expr: torso_z
    weight: 96.58399008572411
    index: [0]
    power: [1]
  - expr: torso_z*torso_vz
    weight: 0.027581848913069754
    index: [0, 15]
    power: [1, 1]
  - expr: torso_z*torso_wx
    weight: 3.1304453343851804
    index: [0, 16]
    power: [1, 1]
  - expr: torso_z*torso_vz*torso_wx
    weight: 456.10446873622982
    index: [0, 15, 16]
    power: [1, 1, 1]
  - expr: hip_2
    weight: 0.16395495580543409
    index: [7]
    power: [1]
  - expr: torso_vx
    weight: 163.57222129879989
    index: [13]
    power: [1]
  - expr: hip_2*torso_vx
    weight: -8.0198368821540633
    index: [7, 13]
    power: [1, 1]
  - expr: torso_z*ankle_4_vel
    weight: -12.822273926973022
    index: [0, 26]
    power: [1, 1]
  - expr: torso_qz*hip_2*ankle_4
    weight: 14.312186714068613
    index: [4, 7, 12]
    power: [1, 1, 1]
  - expr: torso_qw*hip_2*ankle_4
    weight: 9.5643365344827771
    index: [1, 7, 12]
    power: [1, 1, 1]
  - expr: torso_qy*ankle_1_vel*ankle_2_vel
    weight: -92.175966724351738
    index: [3, 20, 22]
    power: [1, 1, 1]
  - expr: torso_qy*ankle_2_vel^2
    weight: -2.417485179578903
    index: [3, 22]
    power: [1, 2]
  - expr: torso_qz*hip_4*ankle_4
    weight: 22.336786316201948
    index: [4, 11, 12]
    power: [1, 1, 1]
  - expr: torso_qz*ankle_1*hip_2
    weight: -11.23436895771909
    index: [4, 6, 7]
    power: [1, 1, 1]
  - expr: ankle_4*hip_1_vel*ankle_2_vel
    weight: 49.766021998497607
    index: [12, 19, 22]
    power: [1, 1, 1]
  - expr: ankle_4*ankle_2_vel^2
    weight: -194.11686716848189
    index: [12, 22]
    power: [1, 2]

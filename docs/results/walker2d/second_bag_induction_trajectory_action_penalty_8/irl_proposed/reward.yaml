# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 3.789*foot_joint + 169.3*rootx_vel - 0.02768*leg_joint_vel + 9.693*foot_joint*rootx_vel - 40.44*foot_joint*leg_joint_vel + 24.04*rootx_vel*leg_joint_vel - 231.8*foot_joint*rootx_vel*leg_joint_vel - 2.189*rooty_vel - 50.26*foot_joint*rooty_vel + 8.466*rootx_vel*rooty_vel - 281*foot_joint*rootx_vel*rooty_vel - 21.53*foot_left_joint - 151.5*foot_left_joint*rootx_vel + 479*rootx_vel^2 - 520.1*foot_left_joint*rootx_vel^2 + 962.7*rootx_vel^3 + 199.8*foot_left_joint^2 + 192.2*foot_joint^2 + 24.51*thigh_joint_vel^2 - 104.2*rootz*thigh_left_joint + 22.97*foot_left_joint_vel^2 + 24.77*thigh_left_joint_vel^2 + 1151*rootz^2*rooty - 9.052*foot_left_joint*foot_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.4620735852812805, -19.626032792570101, -4.7337257641953894, -4.4682325976445805, -2.3598324239603277, -4.6045351257612603, -4.5437829596367418, -2.4384931638201834, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: foot_joint
    weight: 3.7894513979046605
    index: [4]
    power: [1]
  - expr: rootx_vel
    weight: 169.32132096484509
    index: [8]
    power: [1]
  - expr: leg_joint_vel
    weight: -0.027683425434350328
    index: [12]
    power: [1]
  - expr: foot_joint*rootx_vel
    weight: 9.6926560484130331
    index: [4, 8]
    power: [1, 1]
  - expr: foot_joint*leg_joint_vel
    weight: -40.435261870062149
    index: [4, 12]
    power: [1, 1]
  - expr: rootx_vel*leg_joint_vel
    weight: 24.041376567432366
    index: [8, 12]
    power: [1, 1]
  - expr: foot_joint*rootx_vel*leg_joint_vel
    weight: -231.84885437189328
    index: [4, 8, 12]
    power: [1, 1, 1]
  - expr: rooty_vel
    weight: -2.1886648585596546
    index: [10]
    power: [1]
  - expr: foot_joint*rooty_vel
    weight: -50.264498892226719
    index: [4, 10]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: 8.4658709846850186
    index: [8, 10]
    power: [1, 1]
  - expr: foot_joint*rootx_vel*rooty_vel
    weight: -280.97393870309372
    index: [4, 8, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -21.527227465301713
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -151.46915279116629
    index: [7, 8]
    power: [1, 1]
  - expr: rootx_vel^2
    weight: 478.96425045306427
    index: [8]
    power: [2]
  - expr: foot_left_joint*rootx_vel^2
    weight: -520.13118484737993
    index: [7, 8]
    power: [1, 2]
  - expr: rootx_vel^3
    weight: 962.71047921048751
    index: [8]
    power: [3]
  - expr: foot_left_joint^2
    weight: 199.78824546603755
    index: [7]
    power: [2]
  - expr: foot_joint^2
    weight: 192.173701002012
    index: [4]
    power: [2]
  - expr: thigh_joint_vel^2
    weight: 24.512302340459172
    index: [11]
    power: [2]
  - expr: rootz*thigh_left_joint
    weight: -104.19586877248756
    index: [0, 5]
    power: [1, 1]
  - expr: foot_left_joint_vel^2
    weight: 22.965609481821726
    index: [16]
    power: [2]
  - expr: thigh_left_joint_vel^2
    weight: 24.767157759545334
    index: [14]
    power: [2]
  - expr: rootz^2*rooty
    weight: 1150.818990209317
    index: [0, 1]
    power: [2, 1]
  - expr: foot_left_joint*foot_left_joint_vel
    weight: -9.0521867077406242
    index: [7, 16]
    power: [1, 1]

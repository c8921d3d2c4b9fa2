# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 3.403*foot_joint + 166.6*rootx_vel + 0.5002*leg_joint_vel + 12.5*foot_joint*rootx_vel - 30.97*foot_joint*leg_joint_vel + 20.69*rootx_vel*leg_joint_vel - 222.6*foot_joint*rootx_vel*leg_joint_vel - 2.208*rooty_vel - 44.24*foot_joint*rooty_vel + 4.964*rootx_vel*rooty_vel - 271.8*foot_joint*rootx_vel*rooty_vel - 19.46*foot_left_joint - 145.2*foot_left_joint*rootx_vel + 466.2*rootx_vel^2 - 505.2*foot_left_joint*rootx_vel^2 + 947.4*rootx_vel^3 + 183.8*foot_left_joint^2 + 171*foot_joint^2 + 23.01*thigh_joint_vel^2 - 92.66*rootz*thigh_left_joint + 23.87*thigh_left_joint_vel^2 + 21.84*foot_left_joint_vel^2 + 1115*rootz^2*rooty - 931.1*rooty*foot_joint*foot_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.4620735852812805, -19.626032792570101, -4.7337257641953894, -4.4682325976445805, -2.3598324239603277, -4.6045351257612603, -4.5437829596367418, -2.4384931638201834, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.4620735852812805, 19.626032792570101, 4.7337257641953894, 4.4682325976445805, 2.3598324239603277, 4.6045351257612603, 4.5437829596367418, 2.4384931638201834, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: foot_joint
    weight: 3.4034780577933796
    index: [4]
    power: [1]
  - expr: rootx_vel
    weight: 166.62875340058238
    index: [8]
    power: [1]
  - expr: leg_joint_vel
    weight: 0.5002247597572913
    index: [12]
    power: [1]
  - expr: foot_joint*rootx_vel
    weight: 12.504542471964637
    index: [4, 8]
    power: [1, 1]
  - expr: foot_joint*leg_joint_vel
    weight: -30.968616847138335
    index: [4, 12]
    power: [1, 1]
  - expr: rootx_vel*leg_joint_vel
    weight: 20.689697181714344
    index: [8, 12]
    power: [1, 1]
  - expr: foot_joint*rootx_vel*leg_joint_vel
    weight: -222.55557848433344
    index: [4, 8, 12]
    power: [1, 1, 1]
  - expr: rooty_vel
    weight: -2.2084803524924221
    index: [10]
    power: [1]
  - expr: foot_joint*rooty_vel
    weight: -44.241577731370903
    index: [4, 10]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: 4.9643093989435849
    index: [8, 10]
    power: [1, 1]
  - expr: foot_joint*rootx_vel*rooty_vel
    weight: -271.81554894016142
    index: [4, 8, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -19.458647385835178
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -145.20731724935197
    index: [7, 8]
    power: [1, 1]
  - expr: rootx_vel^2
    weight: 466.1950386201022
    index: [8]
    power: [2]
  - expr: foot_left_joint*rootx_vel^2
    weight: -505.18528520555066
    index: [7, 8]
    power: [1, 2]
  - expr: rootx_vel^3
    weight: 947.35907293593311
    index: [8]
    power: [3]
  - expr: foot_left_joint^2
    weight: 183.83638916977509
    index: [7]
    power: [2]
  - expr: foot_joint^2
    weight: 170.98511455067796
    index: [4]
    power: [2]
  - expr: thigh_joint_vel^2
    weight: 23.012993073163205
    index: [11]
    power: [2]
  - expr: rootz*thigh_left_joint
    weight: -92.663970597543425
    index: [0, 5]
    power: [1, 1]
  - expr: thigh_left_joint_vel^2
    weight: 23.869720730185612
    index: [14]
    power: [2]
  - expr: foot_left_joint_vel^2
    weight: 21.84399637020158
    index: [16]
    power: [2]
  - expr: rootz^2*rooty
    weight: 1114.9003764834015
    index: [0, 1]
    power: [2, 1]
  - expr: rooty*foot_joint*foot_joint_vel
    weight: -931.10068161087702
    index: [1, 4, 13]
    power: [1, 1, 1]

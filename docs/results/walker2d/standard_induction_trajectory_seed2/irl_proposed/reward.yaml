# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 154.6*rootx_vel + 3.785*rootz_vel - 1.538*rooty_vel + 35.64*rootx_vel*rootz_vel - 6.357*rootx_vel*rooty_vel + 68.44*rootz_vel*rooty_vel + 427.5*rootx_vel*rootz_vel*rooty_vel - 12.02*foot_left_joint - 131.3*foot_left_joint*rootx_vel + 108.9*rootz - 1.318*thigh_joint_vel + 4.318*foot_left_joint_vel - 1.533*rootz*thigh_joint_vel + 12.35*rootz*foot_left_joint_vel - 11.82*thigh_joint_vel*foot_left_joint_vel - 31.71*rootz*thigh_joint_vel*foot_left_joint_vel + 121.1*foot_left_joint^2 + 97.46*foot_joint^2 + 9.663*rootz*foot_joint*foot_left_joint_vel + 1129*rootz^2*rooty - 89.55*thigh_left_joint*rooty_vel*thigh_joint_vel + 9.195*leg_joint_vel*foot_joint_vel*leg_left_joint_vel + 9.843*rootz*thigh_joint_vel*foot_joint_vel + 4.726*thigh_joint_vel*foot_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootx_vel
    weight: 154.56866329978573
    index: [8]
    power: [1]
  - expr: rootz_vel
    weight: 3.784923902656864
    index: [9]
    power: [1]
  - expr: rooty_vel
    weight: -1.5377162641658839
    index: [10]
    power: [1]
  - expr: rootx_vel*rootz_vel
    weight: 35.641178494144
    index: [8, 9]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: -6.3571858758516662
    index: [8, 10]
    power: [1, 1]
  - expr: rootz_vel*rooty_vel
    weight: 68.442938069648164
    index: [9, 10]
    power: [1, 1]
  - expr: rootx_vel*rootz_vel*rooty_vel
    weight: 427.49376547718651
    index: [8, 9, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -12.015189944369977
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -131.30981380803169
    index: [7, 8]
    power: [1, 1]
  - expr: rootz
    weight: 108.94583307700459
    index: [0]
    power: [1]
  - expr: thigh_joint_vel
    weight: -1.3175599061619816
    index: [11]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 4.3181616557121085
    index: [16]
    power: [1]
  - expr: rootz*thigh_joint_vel
    weight: -1.5332027736323448
    index: [0, 11]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 12.348878804883894
    index: [0, 16]
    power: [1, 1]
  - expr: thigh_joint_vel*foot_left_joint_vel
    weight: -11.816858516186237
    index: [11, 16]
    power: [1, 1]
  - expr: rootz*thigh_joint_vel*foot_left_joint_vel
    weight: -31.709816888491801
    index: [0, 11, 16]
    power: [1, 1, 1]
  - expr: foot_left_joint^2
    weight: 121.14831103795005
    index: [7]
    power: [2]
  - expr: foot_joint^2
    weight: 97.457168737339742
    index: [4]
    power: [2]
  - expr: rootz*foot_joint*foot_left_joint_vel
    weight: 9.6627351167441358
    index: [0, 4, 16]
    power: [1, 1, 1]
  - expr: rootz^2*rooty
    weight: 1129.1182615576056
    index: [0, 1]
    power: [2, 1]
  - expr: thigh_left_joint*rooty_vel*thigh_joint_vel
    weight: -89.545520287362635
    index: [5, 10, 11]
    power: [1, 1, 1]
  - expr: leg_joint_vel*foot_joint_vel*leg_left_joint_vel
    weight: 9.1953597904116453
    index: [12, 13, 15]
    power: [1, 1, 1]
  - expr: rootz*thigh_joint_vel*foot_joint_vel
    weight: 9.8427991068380472
    index: [0, 11, 13]
    power: [1, 1, 1]
  - expr: thigh_joint_vel*foot_joint_vel
    weight: 4.7263573404528678
    index: [11, 13]
    power: [1, 1]

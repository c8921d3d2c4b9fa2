# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 154.4*rootx_vel + 3.97*rootz_vel - 1.376*rooty_vel + 32.78*rootx_vel*rootz_vel - 5.292*rootx_vel*rooty_vel + 71.14*rootz_vel*rooty_vel + 422*rootx_vel*rootz_vel*rooty_vel - 11.48*foot_left_joint - 134.8*foot_left_joint*rootx_vel + 111.1*rootz - 1.12*thigh_joint_vel + 4.165*foot_left_joint_vel - 1.181*rootz*thigh_joint_vel + 11.99*rootz*foot_left_joint_vel - 13.45*thigh_joint_vel*foot_left_joint_vel - 37.35*rootz*thigh_joint_vel*foot_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootx_vel
    weight: 154.39822717842645
    index: [8]
    power: [1]
  - expr: rootz_vel
    weight: 3.9695941696096058
    index: [9]
    power: [1]
  - expr: rooty_vel
    weight: -1.3760841845130469
    index: [10]
    power: [1]
  - expr: rootx_vel*rootz_vel
    weight: 32.782189762428303
    index: [8, 9]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: -5.292141317617344
    index: [8, 10]
    power: [1, 1]
  - expr: rootz_vel*rooty_vel
    weight: 71.139846328766168
    index: [9, 10]
    power: [1, 1]
  - expr: rootx_vel*rootz_vel*rooty_vel
    weight: 422.04360718385476
    index: [8, 9, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -11.475558466094073
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -134.84816771486618
    index: [7, 8]
    power: [1, 1]
  - expr: rootz
    weight: 111.10995589779048
    index: [0]
    power: [1]
  - expr: thigh_joint_vel
    weight: -1.1196203995514171
    index: [11]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 4.1646453098231495
    index: [16]
    power: [1]
  - expr: rootz*thigh_joint_vel
    weight: -1.181117853516739
    index: [0, 11]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 11.990634805087687
    index: [0, 16]
    power: [1, 1]
  - expr: thigh_joint_vel*foot_left_joint_vel
    weight: -13.44554513862491
    index: [11, 16]
    power: [1, 1]
  - expr: rootz*thigh_joint_vel*foot_left_joint_vel
    weight: -37.351945480233766
    index: [0, 11, 16]
    power: [1, 1, 1]

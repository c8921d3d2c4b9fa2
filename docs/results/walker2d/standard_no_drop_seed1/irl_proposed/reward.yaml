# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 164.8*rootx_vel + 4.746*rootz_vel - 3.23*rooty_vel + 49.53*rootx_vel*rootz_vel + 6.274*rootx_vel*rooty_vel + 91.05*rootz_vel*rooty_vel + 469.7*rootx_vel*rootz_vel*rooty_vel - 19.01*foot_left_joint - 153.5*foot_left_joint*rootx_vel + 4.508*foot_joint + 0.2056*leg_joint_vel + 6.978*foot_joint*rootx_vel - 38.94*foot_joint*leg_joint_vel + 21.69*rootx_vel*leg_joint_vel - 235.9*foot_joint*rootx_vel*leg_joint_vel + 471.9*rootx_vel^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootx_vel
    weight: 164.80877454872763
    index: [8]
    power: [1]
  - expr: rootz_vel
    weight: 4.7459866083143369
    index: [9]
    power: [1]
  - expr: rooty_vel
    weight: -3.2298125359454581
    index: [10]
    power: [1]
  - expr: rootx_vel*rootz_vel
    weight: 49.526924566561568
    index: [8, 9]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: 6.2739246724807129
    index: [8, 10]
    power: [1, 1]
  - expr: rootz_vel*rooty_vel
    weight: 91.050622440259204
    index: [9, 10]
    power: [1, 1]
  - expr: rootx_vel*rootz_vel*rooty_vel
    weight: 469.67670798377742
    index: [8, 9, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -19.007206971582089
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -153.51414112364688
    index: [7, 8]
    power: [1, 1]
  - expr: foot_joint
    weight: 4.5079055122607086
    index: [4]
    power: [1]
  - expr: leg_joint_vel
    weight: 0.20557140766030849
    index: [12]
    power: [1]
  - expr: foot_joint*rootx_vel
    weight: 6.9782198867809662
    index: [4, 8]
    power: [1, 1]
  - expr: foot_joint*leg_joint_vel
    weight: -38.936030467965885
    index: [4, 12]
    power: [1, 1]
  - expr: rootx_vel*leg_joint_vel
    weight: 21.685247093369135
    index: [8, 12]
    power: [1, 1]
  - expr: foot_joint*rootx_vel*leg_joint_vel
    weight: -235.88372092512546
    index: [4, 8, 12]
    power: [1, 1, 1]
  - expr: rootx_vel^2
    weight: 471.86633280960382
    index: [8]
    power: [2]

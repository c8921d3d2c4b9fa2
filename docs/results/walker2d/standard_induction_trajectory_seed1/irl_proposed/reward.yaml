# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 164.9*rootx_vel + 4.67*rootz_vel - 2.211*rooty_vel + 50.3*rootx_vel*rootz_vel + 4.607*rootx_vel*rooty_vel + 88.65*rootz_vel*rooty_vel + 457.7*rootx_vel*rootz_vel*rooty_vel - 15.45*foot_left_joint - 147.2*foot_left_joint*rootx_vel + 143.9*rootz - 1.961*thigh_joint_vel + 4.642*foot_left_joint_vel - 3.186*rootz*thigh_joint_vel + 13.52*rootz*foot_left_joint_vel - 14.4*thigh_joint_vel*foot_left_joint_vel - 40.31*rootz*thigh_joint_vel*foot_left_joint_vel + 158.1*foot_left_joint^2 + 140.6*foot_joint^2 + 1081*rootz^2*rooty + 357.9*rootz_vel^2 - 8.387*rootz*leg_joint_vel*foot_left_joint_vel + 4347*rooty*rootx_vel^2 - 7.747*foot_left_joint*foot_left_joint_vel - 77.22*thigh_left_joint*rooty_vel*thigh_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootx_vel
    weight: 164.86388547458074
    index: [8]
    power: [1]
  - expr: rootz_vel
    weight: 4.6700935072384908
    index: [9]
    power: [1]
  - expr: rooty_vel
    weight: -2.2109639783575274
    index: [10]
    power: [1]
  - expr: rootx_vel*rootz_vel
    weight: 50.304873875910189
    index: [8, 9]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: 4.6066774408729243
    index: [8, 10]
    power: [1, 1]
  - expr: rootz_vel*rooty_vel
    weight: 88.646915743355734
    index: [9, 10]
    power: [1, 1]
  - expr: rootx_vel*rootz_vel*rooty_vel
    weight: 457.69903916314081
    index: [8, 9, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -15.447332359736675
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -147.22324224116011
    index: [7, 8]
    power: [1, 1]
  - expr: rootz
    weight: 143.94985398882892
    index: [0]
    power: [1]
  - expr: thigh_joint_vel
    weight: -1.9606779634851879
    index: [11]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 4.6424606657068015
    index: [16]
    power: [1]
  - expr: rootz*thigh_joint_vel
    weight: -3.1855951585654125
    index: [0, 11]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 13.519177924226309
    index: [0, 16]
    power: [1, 1]
  - expr: thigh_joint_vel*foot_left_joint_vel
    weight: -14.404358164833527
    index: [11, 16]
    power: [1, 1]
  - expr: rootz*thigh_joint_vel*foot_left_joint_vel
    weight: -40.308447988702852
    index: [0, 11, 16]
    power: [1, 1, 1]
  - expr: foot_left_joint^2
    weight: 158.05409960868997
    index: [7]
    power: [2]
  - expr: foot_joint^2
    weight: 140.62339952768394
    index: [4]
    power: [2]
  - expr: rootz^2*rooty
    weight: 1080.9346987754047
    index: [0, 1]
    power: [2, 1]
  - expr: rootz_vel^2
    weight: 357.881344621962
    index: [9]
    power: [2]
  - expr: rootz*leg_joint_vel*foot_left_joint_vel
    weight: -8.387423131724125
    index: [0, 12, 16]
    power: [1, 1, 1]
  - expr: rooty*rootx_vel^2
    weight: 4346.91231701999
    index: [1, 8]
    power: [1, 2]
  - expr: foot_left_joint*foot_left_joint_vel
    weight: -7.7466844513349029
    index: [7, 16]
    power: [1, 1]
  - expr: thigh_left_joint*rooty_vel*thigh_joint_vel
    weight: -77.219591556847234
    index: [5, 10, 11]
    power: [1, 1, 1]

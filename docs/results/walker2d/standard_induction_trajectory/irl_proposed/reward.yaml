# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 167.5*rootx_vel + 4.384*rootz_vel - 1.902*rooty_vel + 42.95*rootx_vel*rootz_vel - 1.577*rootx_vel*rooty_vel + 78.4*rootz_vel*rooty_vel + 454*rootx_vel*rootz_vel*rooty_vel - 12.76*foot_left_joint - 149.2*foot_left_joint*rootx_vel + 129.1*rootz - 1.677*thigh_joint_vel + 4.397*foot_left_joint_vel - 2.156*rootz*thigh_joint_vel + 12.64*rootz*foot_left_joint_vel - 15.03*thigh_joint_vel*foot_left_joint_vel - 41.81*rootz*thigh_joint_vel*foot_left_joint_vel + 140.5*foot_left_joint^2 + 125.8*foot_joint^2 + 1104*rootz^2*rooty + 26.02*foot_joint*foot_left_joint*foot_left_joint_vel + 297.7*rootz_vel^2 + 4363*rooty*rootx_vel^2 - 6.727*foot_left_joint*foot_left_joint_vel - 78*thigh_left_joint*rooty_vel*thigh_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootx_vel
    weight: 167.53718065166021
    index: [8]
    power: [1]
  - expr: rootz_vel
    weight: 4.3839128025574468
    index: [9]
    power: [1]
  - expr: rooty_vel
    weight: -1.9015722746197707
    index: [10]
    power: [1]
  - expr: rootx_vel*rootz_vel
    weight: 42.954178278265253
    index: [8, 9]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: -1.5768725564915786
    index: [8, 10]
    power: [1, 1]
  - expr: rootz_vel*rooty_vel
    weight: 78.403660840005813
    index: [9, 10]
    power: [1, 1]
  - expr: rootx_vel*rootz_vel*rooty_vel
    weight: 453.98120905034909
    index: [8, 9, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -12.76390113121602
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -149.17022667990784
    index: [7, 8]
    power: [1, 1]
  - expr: rootz
    weight: 129.14695156808645
    index: [0]
    power: [1]
  - expr: thigh_joint_vel
    weight: -1.6767939973216797
    index: [11]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 4.3970671871183233
    index: [16]
    power: [1]
  - expr: rootz*thigh_joint_vel
    weight: -2.1560619483796621
    index: [0, 11]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 12.640845021965571
    index: [0, 16]
    power: [1, 1]
  - expr: thigh_joint_vel*foot_left_joint_vel
    weight: -15.032310264570819
    index: [11, 16]
    power: [1, 1]
  - expr: rootz*thigh_joint_vel*foot_left_joint_vel
    weight: -41.807353043213425
    index: [0, 11, 16]
    power: [1, 1, 1]
  - expr: foot_left_joint^2
    weight: 140.49361258992704
    index: [7]
    power: [2]
  - expr: foot_joint^2
    weight: 125.78291336421537
    index: [4]
    power: [2]
  - expr: rootz^2*rooty
    weight: 1103.8099423740339
    index: [0, 1]
    power: [2, 1]
  - expr: foot_joint*foot_left_joint*foot_left_joint_vel
    weight: 26.021699076602896
    index: [4, 7, 16]
    power: [1, 1, 1]
  - expr: rootz_vel^2
    weight: 297.69220923932977
    index: [9]
    power: [2]
  - expr: rooty*rootx_vel^2
    weight: 4363.4654042804859
    index: [1, 8]
    power: [1, 2]
  - expr: foot_left_joint*foot_left_joint_vel
    weight: -6.7268766026353664
    index: [7, 16]
    power: [1, 1]
  - expr: thigh_left_joint*rooty_vel*thigh_joint_vel
    weight: -78.002478068357561
    index: [5, 10, 11]
    power: [1, 1, 1]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 175.8*rootx_vel + 3.175*rootz_vel - 1.58*rooty_vel + 45.76*rootx_vel*rootz_vel - 2.012*rootx_vel*rooty_vel + 70.99*rootz_vel*rooty_vel + 473.5*rootx_vel*rootz_vel*rooty_vel - 7.587*foot_left_joint - 158.6*foot_left_joint*rootx_vel + 90.96*rootz - 0.9928*thigh_joint_vel + 4.014*foot_left_joint_vel - 0.1142*rootz*thigh_joint_vel + 11.48*rootz*foot_left_joint_vel - 9.217*thigh_joint_vel*foot_left_joint_vel - 24.57*rootz*thigh_joint_vel*foot_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootx_vel
    weight: 175.81483380705691
    index: [8]
    power: [1]
  - expr: rootz_vel
    weight: 3.1745042981557696
    index: [9]
    power: [1]
  - expr: rooty_vel
    weight: -1.5800932614191765
    index: [10]
    power: [1]
  - expr: rootx_vel*rootz_vel
    weight: 45.76033766139421
    index: [8, 9]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: -2.0118070914397017
    index: [8, 10]
    power: [1, 1]
  - expr: rootz_vel*rooty_vel
    weight: 70.992130655275091
    index: [9, 10]
    power: [1, 1]
  - expr: rootx_vel*rootz_vel*rooty_vel
    weight: 473.45511361584033
    index: [8, 9, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -7.586895947548455
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -158.64218299159066
    index: [7, 8]
    power: [1, 1]
  - expr: rootz
    weight: 90.960710902649225
    index: [0]
    power: [1]
  - expr: thigh_joint_vel
    weight: -0.99283222257291015
    index: [11]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 4.01377268260521
    index: [16]
    power: [1]
  - expr: rootz*thigh_joint_vel
    weight: -0.11418700809684763
    index: [0, 11]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 11.477461416073179
    index: [0, 16]
    power: [1, 1]
  - expr: thigh_joint_vel*foot_left_joint_vel
    weight: -9.2168745410330377
    index: [11, 16]
    power: [1, 1]
  - expr: rootz*thigh_joint_vel*foot_left_joint_vel
    weight: -24.573511737051629
    index: [0, 11, 16]
    power: [1, 1, 1]

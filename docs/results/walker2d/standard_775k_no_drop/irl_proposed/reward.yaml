# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 150
expression: 239.7*rootx_vel + 3.519*rootz_vel - 4.339*rooty_vel + 49.87*rootx_vel*rootz_vel + 8.163*rootx_vel*rooty_vel + 131.9*rootz_vel*rooty_vel + 645.3*rootx_vel*rootz_vel*rooty_vel - 28.67*foot_left_joint - 226.8*foot_left_joint*rootx_vel + 7.536*foot_joint + 0.2759*leg_joint_vel + 17.84*foot_joint*rootx_vel - 47.46*foot_joint*leg_joint_vel + 25.51*rootx_vel*leg_joint_vel - 324.8*foot_joint*rootx_vel*leg_joint_vel + 682.9*rootx_vel^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootx_vel
    weight: 239.69001687246356
    index: [8]
    power: [1]
  - expr: rootz_vel
    weight: 3.5186300006670765
    index: [9]
    power: [1]
  - expr: rooty_vel
    weight: -4.3386378472890659
    index: [10]
    power: [1]
  - expr: rootx_vel*rootz_vel
    weight: 49.866211200824438
    index: [8, 9]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: 8.1626018441283623
    index: [8, 10]
    power: [1, 1]
  - expr: rootz_vel*rooty_vel
    weight: 131.90429477860837
    index: [9, 10]
    power: [1, 1]
  - expr: rootx_vel*rootz_vel*rooty_vel
    weight: 645.33722412489738
    index: [8, 9, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -28.674212072449862
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -226.81946989378861
    index: [7, 8]
    power: [1, 1]
  - expr: foot_joint
    weight: 7.5364300563386051
    index: [4]
    power: [1]
  - expr: leg_joint_vel
    weight: 0.27589313229733664
    index: [12]
    power: [1]
  - expr: foot_joint*rootx_vel
    weight: 17.843891956158554
    index: [4, 8]
    power: [1, 1]
  - expr: foot_joint*leg_joint_vel
    weight: -47.457612477514324
    index: [4, 12]
    power: [1, 1]
  - expr: rootx_vel*leg_joint_vel
    weight: 25.514428968662372
    index: [8, 12]
    power: [1, 1]
  - expr: foot_joint*rootx_vel*leg_joint_vel
    weight: -324.79618124231274
    index: [4, 8, 12]
    power: [1, 1, 1]
  - expr: rootx_vel^2
    weight: 682.89381005700022
    index: [8]
    power: [2]

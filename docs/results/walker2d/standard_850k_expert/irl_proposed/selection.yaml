# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 0
expression: -0.4556*foot_left_joint + 2.062*rootx_vel - 2.076*foot_left_joint*rootx_vel + 5.518*rootx_vel^2 - 7.507*foot_left_joint*rootx_vel^2 + 0.1608*rootz_vel + 0.02583*leg_left_joint_vel + 0.1118*foot_left_joint_vel - 1.769*rootz_vel*leg_left_joint_vel - 0.6677*rootz_vel*foot_left_joint_vel + 0.2779*leg_left_joint_vel*foot_left_joint_vel + 2.796*rootz_vel*leg_left_joint_vel*foot_left_joint_vel + 1.649*rootz - 1.058*rootz*foot_left_joint + 4.311*rootz*rootx_vel - 4.516*rootz*foot_left_joint*rootx_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: foot_left_joint
    weight: -0.45557596728555694
    index: [7]
    power: [1]
  - expr: rootx_vel
    weight: 2.0619172836692785
    index: [8]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -2.0756994546633756
    index: [7, 8]
    power: [1, 1]
  - expr: rootx_vel^2
    weight: 5.5175713911539583
    index: [8]
    power: [2]
  - expr: foot_left_joint*rootx_vel^2
    weight: -7.506782937195827
    index: [7, 8]
    power: [1, 2]
  - expr: rootz_vel
    weight: 0.1607662983476903
    index: [9]
    power: [1]
  - expr: leg_left_joint_vel
    weight: 0.025829479445558943
    index: [15]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 0.11178554702674935
    index: [16]
    power: [1]
  - expr: rootz_vel*leg_left_joint_vel
    weight: -1.7691406056773709
    index: [9, 15]
    power: [1, 1]
  - expr: rootz_vel*foot_left_joint_vel
    weight: -0.66770137452158784
    index: [9, 16]
    power: [1, 1]
  - expr: leg_left_joint_vel*foot_left_joint_vel
    weight: 0.27794868007791529
    index: [15, 16]
    power: [1, 1]
  - expr: rootz_vel*leg_left_joint_vel*foot_left_joint_vel
    weight: 2.7956658845240026
    index: [9, 15, 16]
    power: [1, 1, 1]
  - expr: rootz
    weight: 1.6493295997942294
    index: [0]
    power: [1]
  - expr: rootz*foot_left_joint
    weight: -1.0581488043692953
    index: [0, 7]
    power: [1, 1]
  - expr: rootz*rootx_vel
    weight: 4.3107180402662033
    index: [0, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint*rootx_vel
    weight: -4.5156625344073751
    index: [0, 7, 8]
    power: [1, 1, 1]
selection:
  scores: [456.88995043729983, 504.46221248671469, 671.47059505149241, 548.7201109173393, 668.13221616261785, 410.50413832939108, 176.80595248520243, 450.99692453470374, 287.66566017039156, 389.14605417163347, 437.31875931923219, 640.39528538105901, 469.19536508154488, 468.79221126221194, 536.5020477715243, 634.41709484033925]
  expert_feature_expectations: [-179.05405720308011, 196.23414417493413, -49.588427983171457, 44.556120248095567, -13.093856570541716, 0.0002313606989869621, 5.9594007978214654, 100.49465469081068, -10.058597507791108, -9.4714020846375835, 46.248609555407086, 6.8434219734810657, 485.77765215869346, -96.763358361107734, 98.173534723136868, -25.926771330993752]
  expert_mean_length: 1000
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 1139
  mode: proposed
  feature_scale: [0.31432712702278426, 0.10762555335188853, 0.058011087060213622, 0.030627279353632551, 0.016022151382532799, 0.080077222107178728, 0.33015831684630759, 0.40815508990040272, 0.033535752926471644, 0.03934939776771975, 0.16231301226366537, 0.018908241795461148, 0.14588918930832601, 0.13639428417414895, 0.055203756304941252, 0.028489502525606565]

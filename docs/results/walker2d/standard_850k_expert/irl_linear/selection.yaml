# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 0
expression: 2.768*rootz - 2.635*rooty + 0.9453*thigh_joint + 1.547*leg_joint - 0.03943*foot_joint + 0.481*thigh_left_joint + 0.8851*leg_left_joint - 0.7646*foot_left_joint + 3.461*rootx_vel + 0.2698*rootz_vel - 0.09573*rooty_vel - 0.07307*thigh_joint_vel + 0.08551*leg_joint_vel - 0.01751*foot_joint_vel - 0.1225*thigh_left_joint_vel + 0.04335*leg_left_joint_vel + 0.1876*foot_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootz
    weight: 2.7681771867729252
    index: [0]
    power: [1]
  - expr: rooty
    weight: -2.634883424087358
    index: [1]
    power: [1]
  - expr: thigh_joint
    weight: 0.94531603277216614
    index: [2]
    power: [1]
  - expr: leg_joint
    weight: 1.5469439270570458
    index: [3]
    power: [1]
  - expr: foot_joint
    weight: -0.039429808168456787
    index: [4]
    power: [1]
  - expr: thigh_left_joint
    weight: 0.48097587348314041
    index: [5]
    power: [1]
  - expr: leg_left_joint
    weight: 0.88507923056667259
    index: [6]
    power: [1]
  - expr: foot_left_joint
    weight: -0.76462278954990204
    index: [7]
    power: [1]
  - expr: rootx_vel
    weight: 3.4606499430909352
    index: [8]
    power: [1]
  - expr: rootz_vel
    weight: 0.26982453934224432
    index: [9]
    power: [1]
  - expr: rooty_vel
    weight: -0.095728839213482866
    index: [10]
    power: [1]
  - expr: thigh_joint_vel
    weight: -0.07306885738875539
    index: [11]
    power: [1]
  - expr: leg_joint_vel
    weight: 0.085511871672923345
    index: [12]
    power: [1]
  - expr: foot_joint_vel
    weight: -0.017510292761861723
    index: [13]
    power: [1]
  - expr: thigh_left_joint_vel
    weight: -0.12246830508346501
    index: [14]
    power: [1]
  - expr: leg_left_joint_vel
    weight: 0.043351296039516221
    index: [15]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 0.18761695729524624
    index: [16]
    power: [1]
selection:
  scores: [469.19536508154488, 36.151287933895482, 101.96337729911195, 244.99975368921145, 1.832932093303679, 54.425744484716354, 122.89002749929695, 456.88995043729983, 504.46221248671469, 410.50413832939108, 238.53161138745901, 175.23588217265063, 176.38124411947638, 51.419020553121804, 514.27966833124447, 176.80595248520243, 450.99692453470374]
  expert_feature_expectations: [485.77765215869346, 10.577417562493199, -50.128443388527145, -39.497125272957717, 64.204105366635432, -81.42065969097213, -90.098314860191692, -179.05405720308011, 196.23414417493413, 0.0002313606989869621, -31.66617748197487, -32.811408288636585, -3.2560983057495174, -9.5964474005695237, -81.644073495485245, 5.9594007978214645, 100.49465469081069]
  expert_mean_length: 1000
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 1139
  mode: linear
  feature_scale: [0.14588918930832601, 0.069848018193408537, 0.10707703882677178, 0.14564465946120037, 0.30250795120633328, 0.12985388822074481, 0.15458038769999502, 0.31432712702278426, 0.10762555335188853, 0.080077222107178728, 0.29447141647072711, 0.31213496165127824, 0.30706905670973267, 0.41060394232253794, 0.34872210437530676, 0.33015831684630759, 0.40815508990040272]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 0
expression: -0.9494*rooty_vel - 0.5694*rootz*rooty_vel + 1.11*rootz*foot_joint*rootx_vel + 27.19*rootz*rooty_vel*foot_joint_vel + 314.1*rooty*leg_joint*leg_joint_vel + 96.83*thigh_joint*foot_joint*rootz_vel - 77.84*thigh_joint*rootz_vel^2 - 4.81*thigh_joint*rootz_vel*rooty_vel + 33.7*thigh_joint*rootz_vel*thigh_joint_vel + 6.855*foot_joint^2*rootx_vel - 11.4*rootx_vel*rooty_vel^2 - 38.79*thigh_joint_vel^2*foot_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
  high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
terms:
  - expr: rooty_vel
    weight: -0.94939197300994782
    index: [7]
    power: [1]
  - expr: rootz*rooty_vel
    weight: -0.56944517407003659
    index: [0, 7]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 1.1100360874912139
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz*rooty_vel*foot_joint_vel
    weight: 27.191682915440317
    index: [0, 7, 10]
    power: [1, 1, 1]
  - expr: rooty*leg_joint*leg_joint_vel
    weight: 314.06523816643528
    index: [1, 3, 9]
    power: [1, 1, 1]
  - expr: thigh_joint*foot_joint*rootz_vel
    weight: 96.828443451771392
    index: [2, 4, 6]
    power: [1, 1, 1]
  - expr: thigh_joint*rootz_vel^2
    weight: -77.838136681681775
    index: [2, 6]
    power: [1, 2]
  - expr: thigh_joint*rootz_vel*rooty_vel
    weight: -4.8101430484290848
    index: [2, 6, 7]
    power: [1, 1, 1]
  - expr: thigh_joint*rootz_vel*thigh_joint_vel
    weight: 33.699641418745941
    index: [2, 6, 8]
    power: [1, 1, 1]
  - expr: foot_joint^2*rootx_vel
    weight: 6.8545949583353849
    index: [4, 5]
    power: [2, 1]
  - expr: rootx_vel*rooty_vel^2
    weight: -11.399774281500186
    index: [5, 7]
    power: [1, 2]
  - expr: thigh_joint_vel^2*foot_joint_vel
    weight: -38.786499106684701
    index: [8, 10]
    power: [2, 1]
selection:
  scores: [1.2250490186441241, 0.00023284373234421567, 1547.3111469458961, 84.941574807257837, 2.7980279767378065, 1309.381399403474, 346.06599223952026, 34.179728628738893, 2.1372111780014835, 820.5863536172161, 105.22758078270421, 1406.8043006675809]
  expert_feature_expectations: [-0.077758453406396463, -0.43335835571608572, 10.450381065062802, 0.32816739226944641, -0.071414705300998235, 9.6996625476294689, -6.3587840678734713, -0.2417278575390564, -1.1289259308854636, 43.681127751270822, 2.281311347654591, -6.4302576248932652]
  expert_mean_length: 854.20000000000005
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 363
  mode: random
  feature_scale: [0.095741912846569924, 0.053512105999424839, 0.069999597353365459, 0.021064772962099014, 0.0026299970021300286, 0.014234601336311261, 0.0097419286811223898, 0.0047207729908096355, 0.0094050062290305901, 0.041393146506717528, 0.0050333336979793888, 0.022538071421469012]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (s - offset) / scale
task: hopper
revision: 0
expression: -0.7146*foot_joint*rootz_vel + 0.9458*rootz*foot_joint_vel + 0.1559*rootz_vel*foot_joint_vel^2 - 0.4215*foot_joint*foot_joint_vel^2 - 0.5871*thigh_joint_vel^2*foot_joint_vel - 0.4326*foot_joint*rootz_vel*foot_joint_vel + 0.3653*foot_joint*leg_joint_vel*foot_joint_vel + 0.48*rootz_vel^2*foot_joint_vel - 0.2583*rootz_vel^2*thigh_joint_vel + 0.5761*rootz_vel*thigh_joint_vel*foot_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [1.3434045197542721, -0.0096872113034621992, -0.46938793835646225, -0.049394076166443812, 0.13652152922266872, 2.3899227552234756, -0.020401847124240004, -0.00069835823630222773, -0.13440690422959872, -0.027061048885829157, 0.10087275307223526]
  scale: [0.15533180667891222, 0.040982793186505433, 0.16350157689638897, 0.075303042254594388, 0.57655295638752879, 0.5956471145881469, 1.469979923290136, 0.72718896142343314, 1.6464630464972569, 1.6845946858306604, 5.888193858186896]
terms:
  - expr: foot_joint*rootz_vel
    weight: -0.71459627613326848
    index: [4, 6]
    power: [1, 1]
  - expr: rootz*foot_joint_vel
    weight: 0.94575389513231589
    index: [0, 10]
    power: [1, 1]
  - expr: rootz_vel*foot_joint_vel^2
    weight: 0.1559262710935192
    index: [6, 10]
    power: [1, 2]
  - expr: foot_joint*foot_joint_vel^2
    weight: -0.42149286485293813
    index: [4, 10]
    power: [1, 2]
  - expr: thigh_joint_vel^2*foot_joint_vel
    weight: -0.5870887953892594
    index: [8, 10]
    power: [2, 1]
  - expr: foot_joint*rootz_vel*foot_joint_vel
    weight: -0.43256298523848025
    index: [4, 6, 10]
    power: [1, 1, 1]
  - expr: foot_joint*leg_joint_vel*foot_joint_vel
    weight: 0.36525957837146295
    index: [4, 9, 10]
    power: [1, 1, 1]
  - expr: rootz_vel^2*foot_joint_vel
    weight: 0.47999629239960151
    index: [6, 10]
    power: [2, 1]
  - expr: rootz_vel^2*thigh_joint_vel
    weight: -0.25831712253864825
    index: [6, 8]
    power: [2, 1]
  - expr: rootz_vel*thigh_joint_vel*foot_joint_vel
    weight: 0.57612341429392488
    index: [6, 8, 10]
    power: [1, 1, 1]
selection:
  scores: [1802.0499714473606, 1410.1243405076782, 1278.4674146106381, 1272.592824381948, 1233.7406567462883, 1189.7185701793535, 1181.6156754259214, 1137.3963365377658, 1097.9355092454796, 1082.6370424729005]
  expert_feature_expectations: [-677.81855545609255, 630.71921175466707, 307.27527734152204, -276.69945164780904, -641.2818230949797, 222.89953083096631, -446.82336744786056, -581.21918226488708, 334.14021309522229, -353.7655338676214]
  expert_mean_length: 854.20000000000005
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 363
  mode: proposed

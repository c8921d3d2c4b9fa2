# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (s - offset) / scale
task: hopper
revision: 0
expression: -0.7146*rootz*rooty_vel + 0.9458*rootz*foot_joint*rootx_vel + 0.1559*rootz*rooty_vel*foot_joint_vel - 0.4215*rooty*leg_joint*leg_joint_vel - 0.5871*thigh_joint*foot_joint*rootz_vel - 0.4326*thigh_joint*rootz_vel^2 + 0.3653*thigh_joint*rootz_vel*rooty_vel + 0.48*foot_joint^2*rootx_vel - 0.2583*rootx_vel*rooty_vel^2 + 0.5761*thigh_joint_vel^2*foot_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [1.3434045197542721, -0.0096872113034621992, -0.46938793835646225, -0.049394076166443812, 0.13652152922266872, 2.3899227552234756, -0.020401847124240004, -0.00069835823630222773, -0.13440690422959872, -0.027061048885829157, 0.10087275307223526]
  scale: [0.15533180667891222, 0.040982793186505433, 0.16350157689638897, 0.075303042254594388, 0.57655295638752879, 0.5956471145881469, 1.469979923290136, 0.72718896142343314, 1.6464630464972569, 1.6845946858306604, 5.888193858186896]
terms:
  - expr: rootz*rooty_vel
    weight: -0.71459627613326848
    index: [0, 7]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 0.94575389513231589
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz*rooty_vel*foot_joint_vel
    weight: 0.1559262710935192
    index: [0, 7, 10]
    power: [1, 1, 1]
  - expr: rooty*leg_joint*leg_joint_vel
    weight: -0.42149286485293813
    index: [1, 3, 9]
    power: [1, 1, 1]
  - expr: thigh_joint*foot_joint*rootz_vel
    weight: -0.5870887953892594
    index: [2, 4, 6]
    power: [1, 1, 1]
  - expr: thigh_joint*rootz_vel^2
    weight: -0.43256298523848025
    index: [2, 6]
    power: [1, 2]
  - expr: thigh_joint*rootz_vel*rooty_vel
    weight: 0.36525957837146295
    index: [2, 6, 7]
    power: [1, 1, 1]
  - expr: foot_joint^2*rootx_vel
    weight: 0.47999629239960151
    index: [4, 5]
    power: [2, 1]
  - expr: rootx_vel*rooty_vel^2
    weight: -0.25831712253864825
    index: [5, 7]
    power: [1, 2]
  - expr: thigh_joint_vel^2*foot_joint_vel
    weight: 0.57612341429392488
    index: [8, 10]
    power: [2, 1]
selection:
  scores: [9.5847766390934197, 64.104552255643156, 0.8649599497927174, 7.3369229221266652, 2.2786661341624588, 22.03598312481942, 16.594987450648414, 14.07953896700228, 0.00020465354940467711, 1233.7406567462883]
  expert_feature_expectations: [-63.762389004396475, 69.034359666819824, 7.6546453952818361, -17.950369901484965, -91.864550971773497, -195.32777055199412, 61.562065335649713, 37.192453600615089, -34.505440689994153, -641.2818230949797]
  expert_mean_length: 854.20000000000005
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 363
  mode: random

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (s - offset) / scale
task: hopper
revision: 0
expression: -0.7146*rootz + 0.9458*rooty + 0.1559*thigh_joint - 0.4215*leg_joint - 0.5871*foot_joint - 0.4326*rootx_vel + 0.3653*rootz_vel + 0.48*rooty_vel - 0.2583*thigh_joint_vel + 0.5761*leg_joint_vel - 0.7822*foot_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [1.3434045197542721, -0.0096872113034621992, -0.46938793835646225, -0.049394076166443812, 0.13652152922266872, 2.3899227552234756, -0.020401847124240004, -0.00069835823630222773, -0.13440690422959872, -0.027061048885829157, 0.10087275307223526]
  scale: [0.15533180667891222, 0.040982793186505433, 0.16350157689638897, 0.075303042254594388, 0.57655295638752879, 0.5956471145881469, 1.469979923290136, 0.72718896142343314, 1.6464630464972569, 1.6845946858306604, 5.888193858186896]
terms:
  - expr: rootz
    weight: -0.71459627613326848
    index: [0]
    power: [1]
  - expr: rooty
    weight: 0.94575389513231589
    index: [1]
    power: [1]
  - expr: thigh_joint
    weight: 0.1559262710935192
    index: [2]
    power: [1]
  - expr: leg_joint
    weight: -0.42149286485293813
    index: [3]
    power: [1]
  - expr: foot_joint
    weight: -0.5870887953892594
    index: [4]
    power: [1]
  - expr: rootx_vel
    weight: -0.43256298523848025
    index: [5]
    power: [1]
  - expr: rootz_vel
    weight: 0.36525957837146295
    index: [6]
    power: [1]
  - expr: rooty_vel
    weight: 0.47999629239960151
    index: [7]
    power: [1]
  - expr: thigh_joint_vel
    weight: -0.25831712253864825
    index: [8]
    power: [1]
  - expr: leg_joint_vel
    weight: 0.57612341429392488
    index: [9]
    power: [1]
  - expr: foot_joint_vel
    weight: -0.78218992070367821
    index: [10]
    power: [1]
selection:
  scores: [262.04824769492211, 6.5963737737166168, 31.815302283684961, 72.735077182794072, 0.035214373794934049, 4.2077307105371684, 198.74225620471796, 1.5644180681703692, 280.21470726991379, 58.283756131192597, 2.07136078212047]
  expert_feature_expectations: [9.1342826635809619e-11, 2.7085889087175018e-12, 5.6047610996756699e-12, -3.4506797419453504e-12, 3.2542857297812586e-13, -5.409305003922782e-11, -4.6611603465862569e-14, 1.2541079286165768e-14, 4.5702108764089639e-13, 7.9651840678707237e-14, -6.139089236967266e-14]
  expert_mean_length: 854.20000000000005
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 363
  mode: linear

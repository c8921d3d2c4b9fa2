# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (s - offset) / scale
task: hopper
revision: 0
expression: -0.7146*rootx_vel + 0.9458*rootz + 0.1559*rooty^2 - 0.4215*rooty_vel^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [1.3434045197542721, -0.0096872113034621992, -0.46938793835646225, -0.049394076166443812, 0.13652152922266872, 2.3899227552234756, -0.020401847124240004, -0.00069835823630222773, -0.13440690422959872, -0.027061048885829157, 0.10087275307223526]
  scale: [0.15533180667891222, 0.040982793186505433, 0.16350157689638897, 0.075303042254594388, 0.57655295638752879, 0.5956471145881469, 1.469979923290136, 0.72718896142343314, 1.6464630464972569, 1.6845946858306604, 5.888193858186896]
terms:
  - expr: rootx_vel
    weight: -0.71459627613326848
    index: [5]
    power: [1]
  - expr: rootz
    weight: 0.94575389513231589
    index: [0]
    power: [1]
  - expr: rooty^2
    weight: 0.1559262710935192
    index: [1]
    power: [2]
  - expr: rooty_vel^2
    weight: -0.42149286485293813
    index: [7]
    power: [2]
selection:
  scores: [4.2077307105371684, 262.04824769492211, 60.820387986194142, 176.43361386039211]
  expert_feature_expectations: [-5.4094471124699338e-11, 9.1342826635809619e-11, 854.20000000000402, 854.20000000001323]
  expert_mean_length: 854.20000000000005
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 363
  mode: manual

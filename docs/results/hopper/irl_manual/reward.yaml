# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (s - offset) / scale
task: hopper
revision: 12
expression: 1.825*rootx_vel + 5.511*rootz - 1369*rooty^2 - 4.399*rooty_vel^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [1.3434045197542721, -0.0096872113034621992, -0.46938793835646225, -0.049394076166443812, 0.13652152922266872, 2.3899227552234756, -0.020401847124240004, -0.00069835823630222773, -0.13440690422959872, -0.027061048885829157, 0.10087275307223526]
  scale: [0.15533180667891222, 0.040982793186505433, 0.16350157689638897, 0.075303042254594388, 0.57655295638752879, 0.5956471145881469, 1.469979923290136, 0.72718896142343314, 1.6464630464972569, 1.6845946858306604, 5.888193858186896]
terms:
  - expr: rootx_vel
    weight: 1.8254194577976151
    index: [5]
    power: [1]
  - expr: rootz
    weight: 5.5111963448555432
    index: [0]
    power: [1]
  - expr: rooty^2
    weight: -1369.1053024027281
    index: [1]
    power: [2]
  - expr: rooty_vel^2
    weight: -4.3987410801544691
    index: [7]
    power: [2]

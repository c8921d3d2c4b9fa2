# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (s - offset) / scale
task: hopper
revision: 12
expression: -0.9645*foot_joint*rootz_vel + 1.052*rootz*foot_joint_vel + 0.3338*rootz_vel*foot_joint_vel^2 - 0.5617*foot_joint*foot_joint_vel^2 + 0.1868*thigh_joint_vel^2*foot_joint_vel - 0.2841*foot_joint*rootz_vel*foot_joint_vel + 0.01969*foot_joint*leg_joint_vel*foot_joint_vel + 0.127*rootz_vel^2*foot_joint_vel + 0.1512*rootz_vel^2*thigh_joint_vel + 0.05492*rootz_vel*thigh_joint_vel*foot_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [1.3434045197542721, -0.0096872113034621992, -0.46938793835646225, -0.049394076166443812, 0.13652152922266872, 2.3899227552234756, -0.020401847124240004, -0.00069835823630222773, -0.13440690422959872, -0.027061048885829157, 0.10087275307223526]
  scale: [0.15533180667891222, 0.040982793186505433, 0.16350157689638897, 0.075303042254594388, 0.57655295638752879, 0.5956471145881469, 1.469979923290136, 0.72718896142343314, 1.6464630464972569, 1.6845946858306604, 5.888193858186896]
terms:
  - expr: foot_joint*rootz_vel
    weight: -0.96451683652720055
    index: [4, 6]
    power: [1, 1]
  - expr: rootz*foot_joint_vel
    weight: 1.0524531547060196
    index: [0, 10]
    power: [1, 1]
  - expr: rootz_vel*foot_joint_vel^2
    weight: 0.3337942089446938
    index: [6, 10]
    power: [1, 2]
  - expr: foot_joint*foot_joint_vel^2
    weight: -0.56168416936263721
    index: [4, 10]
    power: [1, 2]
  - expr: thigh_joint_vel^2*foot_joint_vel
    weight: 0.18682857864991692
    index: [8, 10]
    power: [2, 1]
  - expr: foot_joint*rootz_vel*foot_joint_vel
    weight: -0.28413053160544766
    index: [4, 6, 10]
    power: [1, 1, 1]
  - expr: foot_joint*leg_joint_vel*foot_joint_vel
    weight: 0.019688506623175277
    index: [4, 9, 10]
    power: [1, 1, 1]
  - expr: rootz_vel^2*foot_joint_vel
    weight: 0.12697551269462196
    index: [6, 10]
    power: [2, 1]
  - expr: rootz_vel^2*thigh_joint_vel
    weight: 0.1511715158182351
    index: [6, 8]
    power: [2, 1]
  - expr: rootz_vel*thigh_joint_vel*foot_joint_vel
    weight: 0.054923725149541032
    index: [6, 8, 10]
    power: [1, 1, 1]

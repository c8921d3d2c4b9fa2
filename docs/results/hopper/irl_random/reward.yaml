# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (s - offset) / scale
task: hopper
revision: 12
expression: -1.214*rootz*rooty_vel + 3.11*rootz*foot_joint*rootx_vel - 0.1473*rootz*rooty_vel*foot_joint_vel + 1.038*rooty*leg_joint*leg_joint_vel - 0.5961*thigh_joint*foot_joint*rootz_vel + 0.2752*thigh_joint*rootz_vel^2 + 1.973*thigh_joint*rootz_vel*rooty_vel + 4.182*foot_joint^2*rootx_vel + 20.38*rootx_vel*rooty_vel^2 + 0.2878*thigh_joint_vel^2*foot_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [1.3434045197542721, -0.0096872113034621992, -0.46938793835646225, -0.049394076166443812, 0.13652152922266872, 2.3899227552234756, -0.020401847124240004, -0.00069835823630222773, -0.13440690422959872, -0.027061048885829157, 0.10087275307223526]
  scale: [0.15533180667891222, 0.040982793186505433, 0.16350157689638897, 0.075303042254594388, 0.57655295638752879, 0.5956471145881469, 1.469979923290136, 0.72718896142343314, 1.6464630464972569, 1.6845946858306604, 5.888193858186896]
terms:
  - expr: rootz*rooty_vel
    weight: -1.2138756786691842
    index: [0, 7]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 3.1098351010014311
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz*rooty_vel*foot_joint_vel
    weight: -0.14727172349093723
    index: [0, 7, 10]
    power: [1, 1, 1]
  - expr: rooty*leg_joint*leg_joint_vel
    weight: 1.0376277320798943
    index: [1, 3, 9]
    power: [1, 1, 1]
  - expr: thigh_joint*foot_joint*rootz_vel
    weight: -0.59609148081345609
    index: [2, 4, 6]
    power: [1, 1, 1]
  - expr: thigh_joint*rootz_vel^2
    weight: 0.2752172214752604
    index: [2, 6]
    power: [1, 2]
  - expr: thigh_joint*rootz_vel*rooty_vel
    weight: 1.9729849352301285
    index: [2, 6, 7]
    power: [1, 1, 1]
  - expr: foot_joint^2*rootx_vel
    weight: 4.182483830537743
    index: [4, 5]
    power: [2, 1]
  - expr: rootx_vel*rooty_vel^2
    weight: 20.375541707510969
    index: [5, 7]
    power: [1, 2]
  - expr: thigh_joint_vel^2*foot_joint_vel
    weight: 0.28783170699247945
    index: [8, 10]
    power: [2, 1]

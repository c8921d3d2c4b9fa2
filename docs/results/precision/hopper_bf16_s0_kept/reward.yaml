# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 68
expression: 2.616*foot_joint + 0.5982*rootz_vel - 103.3*foot_joint*rootz_vel + 391.3*rootz + 4.524*rootz*foot_joint + 1.016*rootz*rootz_vel - 198.4*rootz*foot_joint*rootz_vel + 283.4*rootx_vel + 464.9*rootz*rootx_vel + 8.057*foot_joint*rootx_vel + 13.62*rootz*foot_joint*rootx_vel + 193*rootz^2 - 352.7*thigh_joint*rootx_vel + 191.8*thigh_joint^2 + 370.9*rootz^2*rootx_vel + 46.83*rooty^2 - 202.6*thigh_joint^2*leg_joint - 218.7*rooty^2*thigh_joint - 210.3*rootz*thigh_joint - 115.8*thigh_joint^3
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
  high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
terms:
  - expr: foot_joint
    weight: 2.6155958165774367
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 0.59818705189084875
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -103.32733220104352
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 391.34210869121262
    index: [0]
    power: [1]
  - expr: rootz*foot_joint
    weight: 4.5237095722013612
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootz_vel
    weight: 1.016191625925688
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -198.42956084790129
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootx_vel
    weight: 283.39848149793079
    index: [5]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 464.94526417273204
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 8.0574096705196983
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 13.615562665423866
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 193.00293405994827
    index: [0]
    power: [2]
  - expr: thigh_joint*rootx_vel
    weight: -352.66641778559716
    index: [2, 5]
    power: [1, 1]
  - expr: thigh_joint^2
    weight: 191.77681723355653
    index: [2]
    power: [2]
  - expr: rootz^2*rootx_vel
    weight: 370.92875292538616
    index: [0, 5]
    power: [2, 1]
  - expr: rooty^2
    weight: 46.830630849354947
    index: [1]
    power: [2]
  - expr: thigh_joint^2*leg_joint
    weight: -202.63765940086151
    index: [2, 3]
    power: [2, 1]
  - expr: rooty^2*thigh_joint
    weight: -218.7299832028327
    index: [1, 2]
    power: [2, 1]
  - expr: rootz*thigh_joint
    weight: -210.2518788274275
    index: [0, 2]
    power: [1, 1]
  - expr: thigh_joint^3
    weight: -115.81511050957917
    index: [2]
    power: [3]

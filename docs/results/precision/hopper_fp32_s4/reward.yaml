# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 3.473*foot_joint + 1.512*rootz_vel - 112.4*foot_joint*rootz_vel + 536.5*rootz + 6.069*rootz*foot_joint + 2.459*rootz*rootz_vel - 213.1*rootz*foot_joint*rootz_vel + 335.3*rootx_vel + 548.8*rootz*rootx_vel + 11.83*foot_joint*rootx_vel + 19.91*rootz*foot_joint*rootx_vel + 259.1*rootz^2 - 617.6*rootz^2*thigh_joint - 894.5*rootz*thigh_joint*rootx_vel + 455.2*rootz^2*rootx_vel - 311.3*thigh_joint*rootx_vel + 300.6*thigh_joint^2*rootx_vel - 125.4*thigh_joint - 140.1*thigh_joint*foot_joint^2 + 461.4*rootz*rootx_vel^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
  high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
terms:
  - expr: foot_joint
    weight: 3.4731591123502197
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 1.5120016904963562
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -112.36451611544695
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 536.51855807560355
    index: [0]
    power: [1]
  - expr: rootz*foot_joint
    weight: 6.0685770479630925
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootz_vel
    weight: 2.45942708372568
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -213.1029004617194
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootx_vel
    weight: 335.29129251927588
    index: [5]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 548.82867704703347
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 11.832267572129513
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 19.911000464900834
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 259.11610505232329
    index: [0]
    power: [2]
  - expr: rootz^2*thigh_joint
    weight: -617.55270831528117
    index: [0, 2]
    power: [2, 1]
  - expr: rootz*thigh_joint*rootx_vel
    weight: -894.53180781427932
    index: [0, 2, 5]
    power: [1, 1, 1]
  - expr: rootz^2*rootx_vel
    weight: 455.20902420831004
    index: [0, 5]
    power: [2, 1]
  - expr: thigh_joint*rootx_vel
    weight: -311.2627999641241
    index: [2, 5]
    power: [1, 1]
  - expr: thigh_joint^2*rootx_vel
    weight: 300.5656919545724
    index: [2, 5]
    power: [2, 1]
  - expr: thigh_joint
    weight: -125.3735992623112
    index: [2]
    power: [1]
  - expr: thigh_joint*foot_joint^2
    weight: -140.07496014113997
    index: [2, 4]
    power: [1, 2]
  - expr: rootz*rootx_vel^2
    weight: 461.36317744059573
    index: [0, 5]
    power: [1, 2]

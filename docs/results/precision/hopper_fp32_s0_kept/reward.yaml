# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 35
expression: 0.8658*foot_joint + 0.6669*rootz_vel - 65.87*foot_joint*rootz_vel + 273.3*rootz + 1.427*rootz*foot_joint + 1.099*rootz*rootz_vel - 128.5*rootz*foot_joint*rootz_vel + 188.9*rootx_vel + 313*rootz*rootx_vel + 4.724*foot_joint*rootx_vel + 7.875*rootz*foot_joint*rootx_vel + 137*rootz^2 - 179.5*thigh_joint*rootx_vel + 89.4*thigh_joint^2 - 209.2*rootz^2*thigh_joint - 324.8*rootz*thigh_joint*rootx_vel + 31.37*foot_joint^2*rootx_vel - 62.2*foot_joint*rootx_vel*rootz_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
  high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
terms:
  - expr: foot_joint
    weight: 0.86582420047300179
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 0.66692437420709771
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -65.866153379810328
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 273.25859104241562
    index: [0]
    power: [1]
  - expr: rootz*foot_joint
    weight: 1.4269715496418478
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootz_vel
    weight: 1.0990749556749126
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -128.48944758434698
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootx_vel
    weight: 188.90833008052886
    index: [5]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 313.00046968669062
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 4.7242038943960258
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 7.8752799489996654
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 136.95060100136064
    index: [0]
    power: [2]
  - expr: thigh_joint*rootx_vel
    weight: -179.54054021541418
    index: [2, 5]
    power: [1, 1]
  - expr: thigh_joint^2
    weight: 89.396523884840974
    index: [2]
    power: [2]
  - expr: rootz^2*thigh_joint
    weight: -209.22357465688521
    index: [0, 2]
    power: [2, 1]
  - expr: rootz*thigh_joint*rootx_vel
    weight: -324.7885854620223
    index: [0, 2, 5]
    power: [1, 1, 1]
  - expr: foot_joint^2*rootx_vel
    weight: 31.369022647168219
    index: [4, 5]
    power: [2, 1]
  - expr: foot_joint*rootx_vel*rootz_vel
    weight: -62.197285369383884
    index: [4, 5, 6]
    power: [1, 1, 1]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 1.951*foot_joint + 1.269*rootz_vel - 95.3*foot_joint*rootz_vel + 383.7*rootz + 3.316*rootz*foot_joint + 2.106*rootz*rootz_vel - 179.4*rootz*foot_joint*rootz_vel + 264.4*rootx_vel + 430.7*rootz*rootx_vel + 9.502*foot_joint*rootx_vel + 15.72*rootz*foot_joint*rootx_vel + 186.6*rootz^2 - 606.7*rootz^2*thigh_joint + 577.5*rootz*rootx_vel^2 + 329.8*rootz^2*rootx_vel - 249.3*thigh_joint*rootx_vel + 148.7*thigh_joint^2 + 40.97*rooty^2 - 179.1*rooty^2*thigh_joint - 102.6*thigh_joint^3
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
  high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
terms:
  - expr: foot_joint
    weight: 1.9512953794498502
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 1.2692285123356688
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -95.303938132978303
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 383.69836845628021
    index: [0]
    power: [1]
  - expr: rootz*foot_joint
    weight: 3.3156323215577044
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootz_vel
    weight: 2.1064632917510009
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -179.4458032374547
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootx_vel
    weight: 264.36049687189092
    index: [5]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 430.66159424784365
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 9.5019988027687781
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 15.719246332713809
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 186.61278071944011
    index: [0]
    power: [2]
  - expr: rootz^2*thigh_joint
    weight: -606.66813754587781
    index: [0, 2]
    power: [2, 1]
  - expr: rootz*rootx_vel^2
    weight: 577.53130960987028
    index: [0, 5]
    power: [1, 2]
  - expr: rootz^2*rootx_vel
    weight: 329.79889195330929
    index: [0, 5]
    power: [2, 1]
  - expr: thigh_joint*rootx_vel
    weight: -249.25513473394281
    index: [2, 5]
    power: [1, 1]
  - expr: thigh_joint^2
    weight: 148.65136634671202
    index: [2]
    power: [2]
  - expr: rooty^2
    weight: 40.965438404351104
    index: [1]
    power: [2]
  - expr: rooty^2*thigh_joint
    weight: -179.05820993897154
    index: [1, 2]
    power: [2, 1]
  - expr: thigh_joint^3
    weight: -102.57980241083338
    index: [2]
    power: [3]

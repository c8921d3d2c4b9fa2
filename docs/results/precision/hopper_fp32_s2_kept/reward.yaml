# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 65
expression: 3.258*foot_joint + 1.047*rootz_vel - 116.2*foot_joint*rootz_vel + 578.9*rootz + 5.728*rootz*foot_joint + 1.718*rootz*rootz_vel - 225.8*rootz*foot_joint*rootz_vel + 313.5*rootx_vel + 518.6*rootz*rootx_vel + 10.22*foot_joint*rootx_vel + 17.54*rootz*foot_joint*rootx_vel + 285.8*rootz^2 - 363.6*thigh_joint*rootx_vel + 659.2*rootz*rootx_vel^2 - 578.7*rootz^2*thigh_joint - 16.08*rooty + 74.64*leg_joint - 637.1*rootz*thigh_joint*rootx_vel - 267.9*rootz*thigh_joint + 293.7*rootx_vel*rootz_vel^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
  high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
terms:
  - expr: foot_joint
    weight: 3.2578484853590899
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 1.0470428047741662
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -116.23534675606911
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 578.94079264323454
    index: [0]
    power: [1]
  - expr: rootz*foot_joint
    weight: 5.728320980075412
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootz_vel
    weight: 1.7179531563524122
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -225.76359488895883
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootx_vel
    weight: 313.53316689569982
    index: [5]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 518.62329475308786
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 10.223615488213394
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 17.536331177705545
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 285.83350028033783
    index: [0]
    power: [2]
  - expr: thigh_joint*rootx_vel
    weight: -363.64998106012035
    index: [2, 5]
    power: [1, 1]
  - expr: rootz*rootx_vel^2
    weight: 659.24129709586771
    index: [0, 5]
    power: [1, 2]
  - expr: rootz^2*thigh_joint
    weight: -578.69286410877726
    index: [0, 2]
    power: [2, 1]
  - expr: rooty
    weight: -16.084482853122491
    index: [1]
    power: [1]
  - expr: leg_joint
    weight: 74.64321618675234
    index: [3]
    power: [1]
  - expr: rootz*thigh_joint*rootx_vel
    weight: -637.14115638265923
    index: [0, 2, 5]
    power: [1, 1, 1]
  - expr: rootz*thigh_joint
    weight: -267.92127978305109
    index: [0, 2]
    power: [1, 1]
  - expr: rootx_vel*rootz_vel^2
    weight: 293.71607443899444
    index: [5, 6]
    power: [1, 2]

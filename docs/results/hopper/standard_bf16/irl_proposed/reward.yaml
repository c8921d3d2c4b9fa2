# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 2.579*foot_joint + 0.5167*rootz_vel - 99.42*foot_joint*rootz_vel + 338.3*rootz + 4.868*rootz*foot_joint + 0.8939*rootz*rootz_vel - 190.9*rootz*foot_joint*rootz_vel + 285.7*rootx_vel + 467.3*rootz*rootx_vel + 8.183*foot_joint*rootx_vel + 14.4*rootz*foot_joint*rootx_vel + 167.7*rootz^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
  high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
terms:
  - expr: foot_joint
    weight: 2.578696495689401
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 0.51671836916812119
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -99.420217967868595
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 338.34105996584299
    index: [0]
    power: [1]
  - expr: rootz*foot_joint
    weight: 4.8683998722528816
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootz_vel
    weight: 0.89386391075495897
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -190.88217907993382
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootx_vel
    weight: 285.65388372003622
    index: [5]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 467.26463397832998
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 8.1834567725438205
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 14.399251578472098
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 167.7379412523897
    index: [0]
    power: [2]

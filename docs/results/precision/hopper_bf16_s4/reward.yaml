# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 2.984*foot_joint + 0.7235*rootz_vel - 99.57*foot_joint*rootz_vel + 452*rootz + 5.289*rootz*foot_joint + 1.215*rootz*rootz_vel - 190.1*rootz*foot_joint*rootz_vel + 300.7*rootx_vel + 493.3*rootz*rootx_vel + 9.627*foot_joint*rootx_vel + 16.6*rootz*foot_joint*rootx_vel + 220.1*rootz^2 + 448.4*rootz^2*rootx_vel - 276.3*thigh_joint*rootx_vel + 136.5*thigh_joint^2 - 236.3*rootz*thigh_joint - 98.97*thigh_joint - 88.56*thigh_joint^3 + 72.08*foot_joint^2*rootx_vel + 298.3*thigh_joint*leg_joint*rootx_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
  high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
terms:
  - expr: foot_joint
    weight: 2.9842905871338052
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 0.7234718127869334
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -99.568249938853896
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 451.97883352025161
    index: [0]
    power: [1]
  - expr: rootz*foot_joint
    weight: 5.2886969830083617
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootz_vel
    weight: 1.2148746716687895
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -190.1412850110562
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootx_vel
    weight: 300.71496463946175
    index: [5]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 493.33018657619351
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 9.6266341083444633
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 16.595050278626296
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 220.06574752815268
    index: [0]
    power: [2]
  - expr: rootz^2*rootx_vel
    weight: 448.41856502745708
    index: [0, 5]
    power: [2, 1]
  - expr: thigh_joint*rootx_vel
    weight: -276.26090307106517
    index: [2, 5]
    power: [1, 1]
  - expr: thigh_joint^2
    weight: 136.54925760987476
    index: [2]
    power: [2]
  - expr: rootz*thigh_joint
    weight: -236.31180877673631
    index: [0, 2]
    power: [1, 1]
  - expr: thigh_joint
    weight: -98.974876803223708
    index: [2]
    power: [1]
  - expr: thigh_joint^3
    weight: -88.557974429943044
    index: [2]
    power: [3]
  - expr: foot_joint^2*rootx_vel
    weight: 72.079121867699683
    index: [4, 5]
    power: [2, 1]
  - expr: thigh_joint*leg_joint*rootx_vel
    weight: 298.29401182266281
    index: [2, 3, 5]
    power: [1, 1, 1]

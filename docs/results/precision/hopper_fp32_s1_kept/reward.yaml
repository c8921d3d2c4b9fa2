# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 62
expression: 1.785*foot_joint + 1.183*rootz_vel - 90.69*foot_joint*rootz_vel + 361.8*rootz + 3.053*rootz*foot_joint + 1.936*rootz*rootz_vel - 172*rootz*foot_joint*rootz_vel + 248.2*rootx_vel + 406.9*rootz*rootx_vel + 8.924*foot_joint*rootx_vel + 14.8*rootz*foot_joint*rootx_vel + 178.3*rootz^2 - 545.1*rootz^2*thigh_joint + 533.1*rootz*rootx_vel^2 + 303.5*rootz^2*rootx_vel - 215.4*thigh_joint*rootx_vel + 126.3*thigh_joint^2 + 35.63*rooty^2 - 160.5*rooty^2*thigh_joint - 81.54*thigh_joint^3
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
  high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
terms:
  - expr: foot_joint
    weight: 1.7847872735706394
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 1.1833803270162508
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -90.688325694280934
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 361.82133676661141
    index: [0]
    power: [1]
  - expr: rootz*foot_joint
    weight: 3.0526278015286858
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootz_vel
    weight: 1.9356337878333565
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -172.03438573009464
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootx_vel
    weight: 248.17418842461615
    index: [5]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 406.89494382579625
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 8.9242832399600989
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 14.800637018297232
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 178.2862550953034
    index: [0]
    power: [2]
  - expr: rootz^2*thigh_joint
    weight: -545.1199910590941
    index: [0, 2]
    power: [2, 1]
  - expr: rootz*rootx_vel^2
    weight: 533.10374240889564
    index: [0, 5]
    power: [1, 2]
  - expr: rootz^2*rootx_vel
    weight: 303.50936838031959
    index: [0, 5]
    power: [2, 1]
  - expr: thigh_joint*rootx_vel
    weight: -215.39337571440174
    index: [2, 5]
    power: [1, 1]
  - expr: thigh_joint^2
    weight: 126.28027725020479
    index: [2]
    power: [2]
  - expr: rooty^2
    weight: 35.634437498011053
    index: [1]
    power: [2]
  - expr: rooty^2*thigh_joint
    weight: -160.53936528586931
    index: [1, 2]
    power: [2, 1]
  - expr: thigh_joint^3
    weight: -81.538195423236445
    index: [2]
    power: [3]

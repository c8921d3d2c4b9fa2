# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 4.073*foot_joint + 0.4417*rootz_vel - 104.7*foot_joint*rootz_vel + 426.7*rootz + 7.546*rootz*foot_joint + 0.77*rootz*rootz_vel - 201.4*rootz*foot_joint*rootz_vel + 283.1*rootx_vel + 463.8*rootz*rootx_vel + 10.93*foot_joint*rootx_vel + 19.55*rootz*foot_joint*rootx_vel + 209.2*rootz^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
  high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
terms:
  - expr: foot_joint
    weight: 4.0730150429692209
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 0.44165221731772941
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -104.73579644406561
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 426.72849691711605
    index: [0]
    power: [1]
  - expr: rootz*foot_joint
    weight: 7.5464720992912211
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootz_vel
    weight: 0.76998095880491479
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -201.39006400235456
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootx_vel
    weight: 283.12324981993999
    index: [5]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 463.83820102261984
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 10.929841647604075
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 19.545907330020114
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 209.23560192389365
    index: [0]
    power: [2]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 2.642*foot_joint + 0.493*rootz_vel - 103.7*foot_joint*rootz_vel + 388.5*rootz + 4.598*rootz*foot_joint + 0.836*rootz*rootz_vel - 198.5*rootz*foot_joint*rootz_vel + 289.8*rootx_vel + 474.6*rootz*rootx_vel + 8.044*foot_joint*rootx_vel + 13.67*rootz*foot_joint*rootx_vel + 190.3*rootz^2 - 373.9*thigh_joint*rootx_vel + 205*thigh_joint^2 + 381.7*rootz^2*rootx_vel + 48.92*rooty^2 - 221.3*thigh_joint^2*leg_joint - 241.2*rooty^2*thigh_joint - 229.8*rootz*thigh_joint - 129.9*thigh_joint^3
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
  high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
terms:
  - expr: foot_joint
    weight: 2.6424373440352675
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 0.49298005024407943
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -103.70370644944295
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 388.46008920358088
    index: [0]
    power: [1]
  - expr: rootz*foot_joint
    weight: 4.5976052374337231
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootz_vel
    weight: 0.83600422977256106
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -198.52977803470819
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootx_vel
    weight: 289.83869768012858
    index: [5]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 474.55663097907467
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 8.0438244289786631
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 13.669834826605362
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 190.31863201394503
    index: [0]
    power: [2]
  - expr: thigh_joint*rootx_vel
    weight: -373.874630018034
    index: [2, 5]
    power: [1, 1]
  - expr: thigh_joint^2
    weight: 204.98751045898038
    index: [2]
    power: [2]
  - expr: rootz^2*rootx_vel
    weight: 381.70013781165466
    index: [0, 5]
    power: [2, 1]
  - expr: rooty^2
    weight: 48.915458331485461
    index: [1]
    power: [2]
  - expr: thigh_joint^2*leg_joint
    weight: -221.34507343228813
    index: [2, 3]
    power: [2, 1]
  - expr: rooty^2*thigh_joint
    weight: -241.24571272292113
    index: [1, 2]
    power: [2, 1]
  - expr: rootz*thigh_joint
    weight: -229.75341815546128
    index: [0, 2]
    power: [1, 1]
  - expr: thigh_joint^3
    weight: -129.90594540935962
    index: [2]
    power: [3]

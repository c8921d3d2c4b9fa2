# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 2.415*foot_joint + 1.019*rootz_vel - 76.74*foot_joint*rootz_vel + 356.5*rootz + 226.2*rootx_vel + 4.279*rootz*foot_joint + 375.5*rootz*rootx_vel + 8.562*foot_joint*rootx_vel + 14.9*rootz*foot_joint*rootx_vel + 1.727*rootz*rootz_vel - 147.5*rootz*foot_joint*rootz_vel + 175*rootz^2 + 167.1*thigh_joint^2 - 154*thigh_joint^3 + 76.03*rootx_vel*foot_joint_vel^2 - 255.6*thigh_joint*rootx_vel + 62.32*thigh_joint*leg_joint + 59.08*leg_joint*rootx_vel - 244.1*rootz*thigh_joint + 278.5*rootz*rootx_vel^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4073261339017353, 0.29997021454282252, 2.3171386676096879, 1.3905403905646077, 1.4248073588380188, 7.8494025634435705, 7.8543292061577512, 7.3286909345235287, 10.474648443202746, 15, 15]
  low: [-2.4073261339017353, -0.29997021454282252, -2.3171386676096879, -1.3905403905646077, -1.4248073588380188, -7.8494025634435705, -7.8543292061577512, -7.3286909345235287, -10.474648443202746, -15, -15]
  high: [2.4073261339017353, 0.29997021454282252, 2.3171386676096879, 1.3905403905646077, 1.4248073588380188, 7.8494025634435705, 7.8543292061577512, 7.3286909345235287, 10.474648443202746, 15, 15]
terms:
  - expr: foot_joint
    weight: 2.4153546914486141
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 1.0192798064872743
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -76.738581920213832
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 356.52165225139424
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 226.16764664640419
    index: [5]
    power: [1]
  - expr: rootz*foot_joint
    weight: 4.2786714723169537
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootx_vel
    weight: 375.47478160454841
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 8.5624129654204193
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 14.901701141856776
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz*rootz_vel
    weight: 1.7269595851679453
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -147.49632688807395
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 175.00931476406578
    index: [0]
    power: [2]
  - expr: thigh_joint^2
    weight: 167.07598646178263
    index: [2]
    power: [2]
  - expr: thigh_joint^3
    weight: -153.98037253341778
    index: [2]
    power: [3]
  - expr: rootx_vel*foot_joint_vel^2
    weight: 76.034569432395017
    index: [5, 10]
    power: [1, 2]
  - expr: thigh_joint*rootx_vel
    weight: -255.64296910346181
    index: [2, 5]
    power: [1, 1]
  - expr: thigh_joint*leg_joint
    weight: 62.318075191954755
    index: [2, 3]
    power: [1, 1]
  - expr: leg_joint*rootx_vel
    weight: 59.084655140294529
    index: [3, 5]
    power: [1, 1]
  - expr: rootz*thigh_joint
    weight: -244.12285731026148
    index: [0, 2]
    power: [1, 1]
  - expr: rootz*rootx_vel^2
    weight: 278.45049004379649
    index: [0, 5]
    power: [1, 2]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 1.642*foot_joint + 0.4097*rootz_vel - 95.4*foot_joint*rootz_vel + 397.4*rootz + 291.3*rootx_vel + 2.78*rootz*foot_joint + 481*rootz*rootx_vel + 7.028*foot_joint*rootx_vel + 11.99*rootz*foot_joint*rootx_vel + 0.7325*rootz*rootz_vel - 184.3*rootz*foot_joint*rootz_vel + 201.1*rootz^2 + 643.4*rootz*rootx_vel^2 + 349.3*thigh_joint*foot_joint*rootz_vel - 337.6*thigh_joint*rootx_vel - 812.6*rootz*thigh_joint*rootx_vel + 303.4*rootz^2*rootx_vel + 275*rootx_vel*rootz_vel^2 + 81.06*foot_joint^2*rootx_vel - 349.8*rootz^2*thigh_joint
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4073261339017353, 0.29997021454282252, 2.3171386676096879, 1.3905403905646077, 1.4248073588380188, 7.8494025634435705, 7.8543292061577512, 7.3286909345235287, 10.474648443202746, 15, 15]
  low: [-2.4073261339017353, -0.29997021454282252, -2.3171386676096879, -1.3905403905646077, -1.4248073588380188, -7.8494025634435705, -7.8543292061577512, -7.3286909345235287, -10.474648443202746, -15, -15]
  high: [2.4073261339017353, 0.29997021454282252, 2.3171386676096879, 1.3905403905646077, 1.4248073588380188, 7.8494025634435705, 7.8543292061577512, 7.3286909345235287, 10.474648443202746, 15, 15]
terms:
  - expr: foot_joint
    weight: 1.6415495863436123
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 0.40968364820848024
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -95.403243557241893
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 397.39233589306684
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 291.28161438641132
    index: [5]
    power: [1]
  - expr: rootz*foot_joint
    weight: 2.7801914820379041
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootx_vel
    weight: 481.04735041172142
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 7.0277656405931364
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 11.986416497049666
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz*rootz_vel
    weight: 0.73247800618230541
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -184.31119047111068
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 201.08234599708246
    index: [0]
    power: [2]
  - expr: rootz*rootx_vel^2
    weight: 643.3585900477342
    index: [0, 5]
    power: [1, 2]
  - expr: thigh_joint*foot_joint*rootz_vel
    weight: 349.27034564333212
    index: [2, 4, 6]
    power: [1, 1, 1]
  - expr: thigh_joint*rootx_vel
    weight: -337.64474900467712
    index: [2, 5]
    power: [1, 1]
  - expr: rootz*thigh_joint*rootx_vel
    weight: -812.60798497549911
    index: [0, 2, 5]
    power: [1, 1, 1]
  - expr: rootz^2*rootx_vel
    weight: 303.37942440324122
    index: [0, 5]
    power: [2, 1]
  - expr: rootx_vel*rootz_vel^2
    weight: 274.97038010178755
    index: [5, 6]
    power: [1, 2]
  - expr: foot_joint^2*rootx_vel
    weight: 81.056204500250828
    index: [4, 5]
    power: [2, 1]
  - expr: rootz^2*thigh_joint
    weight: -349.80940273385784
    index: [0, 2]
    power: [2, 1]

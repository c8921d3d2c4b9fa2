# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 0.3352*foot_joint + 0.05379*rootz_vel - 94.48*foot_joint*rootz_vel + 318.9*rootz + 316.8*rootx_vel + 0.3389*rootz*foot_joint + 521.3*rootz*rootx_vel + 5.984*foot_joint*rootx_vel + 9.9*rootz*foot_joint*rootx_vel + 0.1793*rootz*rootz_vel - 182*rootz*foot_joint*rootz_vel + 163.6*rootz^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4073261339017353, 0.29997021454282252, 2.3171386676096879, 1.3905403905646077, 1.4248073588380188, 7.8494025634435705, 7.8543292061577512, 7.3286909345235287, 10.474648443202746, 15, 15]
  low: [-2.4073261339017353, -0.29997021454282252, -2.3171386676096879, -1.3905403905646077, -1.4248073588380188, -7.8494025634435705, -7.8543292061577512, -7.3286909345235287, -10.474648443202746, -15, -15]
  high: [2.4073261339017353, 0.29997021454282252, 2.3171386676096879, 1.3905403905646077, 1.4248073588380188, 7.8494025634435705, 7.8543292061577512, 7.3286909345235287, 10.474648443202746, 15, 15]
terms:
  - expr: foot_joint
    weight: 0.33519427503920474
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 0.053792121383781213
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -94.476668391997904
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 318.86838613148706
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 316.75864921345379
    index: [5]
    power: [1]
  - expr: rootz*foot_joint
    weight: 0.33892661188386453
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootx_vel
    weight: 521.34995920286269
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 5.9837353533025128
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 9.9001424853103082
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz*rootz_vel
    weight: 0.17927545999099426
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -182.0455431280067
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 163.62616753386715
    index: [0]
    power: [2]

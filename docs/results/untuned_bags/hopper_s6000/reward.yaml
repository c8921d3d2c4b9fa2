# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 2.61*foot_joint + 0.275*rootz_vel - 81.21*foot_joint*rootz_vel + 320.6*rootz + 264.5*rootx_vel + 4.501*rootz*foot_joint + 432.3*rootz*rootx_vel + 8.586*foot_joint*rootx_vel + 14.8*rootz*foot_joint*rootx_vel + 0.5232*rootz*rootz_vel - 154.6*rootz*foot_joint*rootz_vel + 156.9*rootz^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4073261339017353, 0.29997021454282252, 2.3171386676096879, 1.3905403905646077, 1.4248073588380188, 7.8494025634435705, 7.8543292061577512, 7.3286909345235287, 10.474648443202746, 15, 15]
  low: [-2.4073261339017353, -0.29997021454282252, -2.3171386676096879, -1.3905403905646077, -1.4248073588380188, -7.8494025634435705, -7.8543292061577512, -7.3286909345235287, -10.474648443202746, -15, -15]
  high: [2.4073261339017353, 0.29997021454282252, 2.3171386676096879, 1.3905403905646077, 1.4248073588380188, 7.8494025634435705, 7.8543292061577512, 7.3286909345235287, 10.474648443202746, 15, 15]
terms:
  - expr: foot_joint
    weight: 2.6098214992871043
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 0.27503779599480271
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -81.214971659339398
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 320.55699409290077
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 264.47055693558576
    index: [5]
    power: [1]
  - expr: rootz*foot_joint
    weight: 4.5005818951152978
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootx_vel
    weight: 432.26627423982916
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 8.5856627945637634
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 14.804006539980326
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz*rootz_vel
    weight: 0.52317601308860817
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -154.56985288098952
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 156.88451477727514
    index: [0]
    power: [2]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 58
expression: 1.995*foot_joint + 0.917*rootz_vel - 62.27*foot_joint*rootz_vel + 281.4*rootz + 186.9*rootx_vel + 3.524*rootz*foot_joint + 311.4*rootz*rootx_vel + 7.03*foot_joint*rootx_vel + 12.33*rootz*foot_joint*rootx_vel + 1.545*rootz*rootz_vel - 119.5*rootz*foot_joint*rootz_vel + 138.1*rootz^2 + 131.9*thigh_joint^2 - 122.1*thigh_joint^3 + 55.82*rootx_vel*foot_joint_vel^2 - 194*thigh_joint*rootx_vel + 56.17*thigh_joint*leg_joint + 51.36*leg_joint*rootx_vel - 167*rootz*thigh_joint + 177.7*rootz*rootx_vel^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4073261339017353, 0.29997021454282252, 2.3171386676096879, 1.3905403905646077, 1.4248073588380188, 7.8494025634435705, 7.8543292061577512, 7.3286909345235287, 10.474648443202746, 15, 15]
  low: [-2.4073261339017353, -0.29997021454282252, -2.3171386676096879, -1.3905403905646077, -1.4248073588380188, -7.8494025634435705, -7.8543292061577512, -7.3286909345235287, -10.474648443202746, -15, -15]
  high: [2.4073261339017353, 0.29997021454282252, 2.3171386676096879, 1.3905403905646077, 1.4248073588380188, 7.8494025634435705, 7.8543292061577512, 7.3286909345235287, 10.474648443202746, 15, 15]
terms:
  - expr: foot_joint
    weight: 1.9945282714591872
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 0.91702066592311882
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -62.271541456484037
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 281.43528794705827
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 186.9435866689584
    index: [5]
    power: [1]
  - expr: rootz*foot_joint
    weight: 3.5242862301618096
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootx_vel
    weight: 311.35916421228472
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 7.0296076927532187
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 12.325156832684117
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz*rootz_vel
    weight: 1.5452873436086008
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -119.51920893487848
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 138.07879698189291
    index: [0]
    power: [2]
  - expr: thigh_joint^2
    weight: 131.89412107627822
    index: [2]
    power: [2]
  - expr: thigh_joint^3
    weight: -122.08531480551075
    index: [2]
    power: [3]
  - expr: rootx_vel*foot_joint_vel^2
    weight: 55.818072529848806
    index: [5, 10]
    power: [1, 2]
  - expr: thigh_joint*rootx_vel
    weight: -193.98508587048096
    index: [2, 5]
    power: [1, 1]
  - expr: thigh_joint*leg_joint
    weight: 56.174066746853342
    index: [2, 3]
    power: [1, 1]
  - expr: leg_joint*rootx_vel
    weight: 51.360456793836775
    index: [3, 5]
    power: [1, 1]
  - expr: rootz*thigh_joint
    weight: -166.9638694057895
    index: [0, 2]
    power: [1, 1]
  - expr: rootz*rootx_vel^2
    weight: 177.65963783770596
    index: [0, 5]
    power: [1, 2]

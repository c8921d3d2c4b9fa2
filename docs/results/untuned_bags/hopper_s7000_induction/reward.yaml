# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 3.7*rootz_vel + 0.3468*foot_joint_vel - 6.383*rootz_vel*foot_joint_vel + 42.83*foot_joint_vel^2 + 28.76*rootz_vel*foot_joint_vel^2 + 1.173*foot_joint + 246.5*rootx_vel + 5.186*foot_joint*rootx_vel + 5.069*thigh_joint_vel + 37.77*thigh_joint_vel^2 + 3.874*thigh_joint_vel*foot_joint_vel - 115.8*thigh_joint_vel^2*foot_joint_vel + 375.3*rootz^2*rootx_vel - 27.46*rooty + 89.7*rooty*thigh_joint - 149.7*rooty*foot_joint^2 - 629*rooty*rootz_vel^2 - 437.9*rootz^2*thigh_joint + 356*rooty*foot_joint*rootz_vel - 15.79*foot_joint*leg_joint_vel*foot_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4105762655735568, 0.2993426038899355, 2.3755636240206459, 1.5663010374773276, 1.4174972671275838, 7.308997341116938, 7.9839048192452946, 7.5180797475801455, 10.059865767749161, 15, 15]
  low: [-2.4105762655735568, -0.2993426038899355, -2.3755636240206459, -1.5663010374773276, -1.4174972671275838, -7.308997341116938, -7.9839048192452946, -7.5180797475801455, -10.059865767749161, -15, -15]
  high: [2.4105762655735568, 0.2993426038899355, 2.3755636240206459, 1.5663010374773276, 1.4174972671275838, 7.308997341116938, 7.9839048192452946, 7.5180797475801455, 10.059865767749161, 15, 15]
terms:
  - expr: rootz_vel
    weight: 3.6998615978541909
    index: [6]
    power: [1]
  - expr: foot_joint_vel
    weight: 0.34680832030497755
    index: [10]
    power: [1]
  - expr: rootz_vel*foot_joint_vel
    weight: -6.3832600507353199
    index: [6, 10]
    power: [1, 1]
  - expr: foot_joint_vel^2
    weight: 42.825066240833401
    index: [10]
    power: [2]
  - expr: rootz_vel*foot_joint_vel^2
    weight: 28.761750495928247
    index: [6, 10]
    power: [1, 2]
  - expr: foot_joint
    weight: 1.1733673790767649
    index: [4]
    power: [1]
  - expr: rootx_vel
    weight: 246.54344011205853
    index: [5]
    power: [1]
  - expr: foot_joint*rootx_vel
    weight: 5.1863558432817349
    index: [4, 5]
    power: [1, 1]
  - expr: thigh_joint_vel
    weight: 5.0690701024185323
    index: [8]
    power: [1]
  - expr: thigh_joint_vel^2
    weight: 37.773074958442663
    index: [8]
    power: [2]
  - expr: thigh_joint_vel*foot_joint_vel
    weight: 3.874166428686785
    index: [8, 10]
    power: [1, 1]
  - expr: thigh_joint_vel^2*foot_joint_vel
    weight: -115.84962832147615
    index: [8, 10]
    power: [2, 1]
  - expr: rootz^2*rootx_vel
    weight: 375.30088954347542
    index: [0, 5]
    power: [2, 1]
  - expr: rooty
    weight: -27.461060554840877
    index: [1]
    power: [1]
  - expr: rooty*thigh_joint
    weight: 89.696781584095802
    index: [1, 2]
    power: [1, 1]
  - expr: rooty*foot_joint^2
    weight: -149.69199390742955
    index: [1, 4]
    power: [1, 2]
  - expr: rooty*rootz_vel^2
    weight: -628.96914050000748
    index: [1, 6]
    power: [1, 2]
  - expr: rootz^2*thigh_joint
    weight: -437.86950300675841
    index: [0, 2]
    power: [2, 1]
  - expr: rooty*foot_joint*rootz_vel
    weight: 355.99185030039422
    index: [1, 4, 6]
    power: [1, 1, 1]
  - expr: foot_joint*leg_joint_vel*foot_joint_vel
    weight: -15.791763906214864
    index: [4, 9, 10]
    power: [1, 1, 1]

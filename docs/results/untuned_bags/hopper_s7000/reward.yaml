# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 4.04*rootz_vel + 0.4343*foot_joint_vel - 7.296*rootz_vel*foot_joint_vel + 53.12*foot_joint_vel^2 + 40.08*rootz_vel*foot_joint_vel^2 + 2.265*foot_joint + 309.3*rootx_vel + 8.623*foot_joint*rootx_vel + 5.547*thigh_joint_vel + 56.13*thigh_joint_vel^2 - 3.868*thigh_joint_vel*foot_joint_vel - 101.6*thigh_joint_vel^2*foot_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4105762655735568, 0.2993426038899355, 2.3755636240206459, 1.5663010374773276, 1.4174972671275838, 7.308997341116938, 7.9839048192452946, 7.5180797475801455, 10.059865767749161, 15, 15]
  low: [-2.4105762655735568, -0.2993426038899355, -2.3755636240206459, -1.5663010374773276, -1.4174972671275838, -7.308997341116938, -7.9839048192452946, -7.5180797475801455, -10.059865767749161, -15, -15]
  high: [2.4105762655735568, 0.2993426038899355, 2.3755636240206459, 1.5663010374773276, 1.4174972671275838, 7.308997341116938, 7.9839048192452946, 7.5180797475801455, 10.059865767749161, 15, 15]
terms:
  - expr: rootz_vel
    weight: 4.0399396245024803
    index: [6]
    power: [1]
  - expr: foot_joint_vel
    weight: 0.43430232816224096
    index: [10]
    power: [1]
  - expr: rootz_vel*foot_joint_vel
    weight: -7.2960067250083691
    index: [6, 10]
    power: [1, 1]
  - expr: foot_joint_vel^2
    weight: 53.118590584339849
    index: [10]
    power: [2]
  - expr: rootz_vel*foot_joint_vel^2
    weight: 40.077035693370952
    index: [6, 10]
    power: [1, 2]
  - expr: foot_joint
    weight: 2.2647778214026832
    index: [4]
    power: [1]
  - expr: rootx_vel
    weight: 309.34828993141446
    index: [5]
    power: [1]
  - expr: foot_joint*rootx_vel
    weight: 8.6231704173680246
    index: [4, 5]
    power: [1, 1]
  - expr: thigh_joint_vel
    weight: 5.546720340455547
    index: [8]
    power: [1]
  - expr: thigh_joint_vel^2
    weight: 56.134767781195201
    index: [8]
    power: [2]
  - expr: thigh_joint_vel*foot_joint_vel
    weight: -3.8683283525139043
    index: [8, 10]
    power: [1, 1]
  - expr: thigh_joint_vel^2*foot_joint_vel
    weight: -101.60953677621677
    index: [8, 10]
    power: [2, 1]

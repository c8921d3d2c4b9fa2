# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 42
expression: 3.345*rootz_vel + 0.2824*foot_joint_vel - 3.401*rootz_vel*foot_joint_vel + 32.54*foot_joint_vel^2 + 25.19*rootz_vel*foot_joint_vel^2 + 1.013*foot_joint + 193.2*rootx_vel + 5.062*foot_joint*rootx_vel + 4.798*thigh_joint_vel + 37.15*thigh_joint_vel^2 + 0.3606*thigh_joint_vel*foot_joint_vel - 91.66*thigh_joint_vel^2*foot_joint_vel + 266.1*rootz^2*rootx_vel - 20.23*rooty + 61.22*rooty*thigh_joint - 93.82*rooty*foot_joint^2 - 345.3*rooty*rootz_vel^2 - 232.9*rootz^2*thigh_joint + 169.2*rooty*foot_joint*rootz_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4105762655735568, 0.2993426038899355, 2.3755636240206459, 1.5663010374773276, 1.4174972671275838, 7.308997341116938, 7.9839048192452946, 7.5180797475801455, 10.059865767749161, 15, 15]
  low: [-2.4105762655735568, -0.2993426038899355, -2.3755636240206459, -1.5663010374773276, -1.4174972671275838, -7.308997341116938, -7.9839048192452946, -7.5180797475801455, -10.059865767749161, -15, -15]
  high: [2.4105762655735568, 0.2993426038899355, 2.3755636240206459, 1.5663010374773276, 1.4174972671275838, 7.308997341116938, 7.9839048192452946, 7.5180797475801455, 10.059865767749161, 15, 15]
terms:
  - expr: rootz_vel
    weight: 3.34525551958754
    index: [6]
    power: [1]
  - expr: foot_joint_vel
    weight: 0.28237967742047421
    index: [10]
    power: [1]
  - expr: rootz_vel*foot_joint_vel
    weight: -3.4012589232181409
    index: [6, 10]
    power: [1, 1]
  - expr: foot_joint_vel^2
    weight: 32.538393045083502
    index: [10]
    power: [2]
  - expr: rootz_vel*foot_joint_vel^2
    weight: 25.185293684106458
    index: [6, 10]
    power: [1, 2]
  - expr: foot_joint
    weight: 1.0130685330827378
    index: [4]
    power: [1]
  - expr: rootx_vel
    weight: 193.1644684621676
    index: [5]
    power: [1]
  - expr: foot_joint*rootx_vel
    weight: 5.0624412650403707
    index: [4, 5]
    power: [1, 1]
  - expr: thigh_joint_vel
    weight: 4.7980471621714162
    index: [8]
    power: [1]
  - expr: thigh_joint_vel^2
    weight: 37.153399738491139
    index: [8]
    power: [2]
  - expr: thigh_joint_vel*foot_joint_vel
    weight: 0.36062748463526823
    index: [8, 10]
    power: [1, 1]
  - expr: thigh_joint_vel^2*foot_joint_vel
    weight: -91.661088327758094
    index: [8, 10]
    power: [2, 1]
  - expr: rootz^2*rootx_vel
    weight: 266.13082746258766
    index: [0, 5]
    power: [2, 1]
  - expr: rooty
    weight: -20.231003410243076
    index: [1]
    power: [1]
  - expr: rooty*thigh_joint
    weight: 61.222119394738236
    index: [1, 2]
    power: [1, 1]
  - expr: rooty*foot_joint^2
    weight: -93.815703899647417
    index: [1, 4]
    power: [1, 2]
  - expr: rooty*rootz_vel^2
    weight: -345.30487771598371
    index: [1, 6]
    power: [1, 2]
  - expr: rootz^2*thigh_joint
    weight: -232.87408637836305
    index: [0, 2]
    power: [2, 1]
  - expr: rooty*foot_joint*rootz_vel
    weight: 169.17622239025215
    index: [1, 4, 6]
    power: [1, 1, 1]

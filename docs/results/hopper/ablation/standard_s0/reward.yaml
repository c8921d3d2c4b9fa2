# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: -0.4896*foot_joint - 0.03978*rootz_vel - 75.47*foot_joint*rootz_vel + 278.6*rootz - 1.427*rootz*foot_joint + 0.009909*rootz*rootz_vel - 141.4*rootz*foot_joint*rootz_vel + 287.3*rootx_vel + 467.3*rootz*rootx_vel + 3.645*foot_joint*rootx_vel + 5.126*rootz*foot_joint*rootx_vel + 131.4*rootz^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074, 0.29289999999999999, 2.2700999999999998, 1.4356, 1.4287000000000001, 7.9587000000000003, 8.0448000000000004, 7.6717000000000004, 10.195499999999999, 15, 15]
  low: [-2.4074, -0.29289999999999999, -2.2700999999999998, -1.4356, -1.4287000000000001, -7.9587000000000003, -8.0448000000000004, -7.6717000000000004, -10.195499999999999, -15, -15]
  high: [2.4074, 0.29289999999999999, 2.2700999999999998, 1.4356, 1.4287000000000001, 7.9587000000000003, 8.0448000000000004, 7.6717000000000004, 10.195499999999999, 15, 15]
terms:
  - expr: foot_joint
    weight: -0.48955870116452621
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: -0.039784557546427061
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -75.472039876664184
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 278.57094783104043
    index: [0]
    power: [1]
  - expr: rootz*foot_joint
    weight: -1.4265122198237097
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootz_vel
    weight: 0.009909132240810652
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -141.44422133007575
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootx_vel
    weight: 287.26933864607309
    index: [5]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 467.25165135143789
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 3.6454814930458888
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 5.1260327048249081
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 131.35906230324889
    index: [0]
    power: [2]

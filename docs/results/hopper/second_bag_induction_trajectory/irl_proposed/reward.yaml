# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 433*rootz - 0.4048*foot_joint + 282.6*rootx_vel - 1.436*rootz*foot_joint + 464.3*rootz*rootx_vel + 2.333*foot_joint*rootx_vel + 2.201*rootz*foot_joint*rootx_vel + 0.7148*rootz_vel + 0.4789*foot_joint_vel - 8.454*rootz_vel*foot_joint_vel + 33.26*foot_joint_vel^2 + 14.09*rootz_vel*foot_joint_vel^2 + 191.9*leg_joint*foot_joint - 151.6*foot_joint*rooty_vel*foot_joint_vel + 554.6*leg_joint^3 - 478.1*rootz*leg_joint^2 - 1231*leg_joint^2*foot_joint + 278*rootz*leg_joint*foot_joint + 291.6*leg_joint*foot_joint*rootx_vel + 136.3*thigh_joint^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4000329162622549, 0.29903437538035033, 2.2492454831641306, 1.6276284683094695, 1.419277491392674, 7.7791433391176863, 7.8627863067353534, 7.7091910378834285, 10.565225714706209, 15, 15]
  low: [-2.4000329162622549, -0.29903437538035033, -2.2492454831641306, -1.6276284683094695, -1.419277491392674, -7.7791433391176863, -7.8627863067353534, -7.7091910378834285, -10.565225714706209, -15, -15]
  high: [2.4000329162622549, 0.29903437538035033, 2.2492454831641306, 1.6276284683094695, 1.419277491392674, 7.7791433391176863, 7.8627863067353534, 7.7091910378834285, 10.565225714706209, 15, 15]
terms:
  - expr: rootz
    weight: 433.02818119541809
    index: [0]
    power: [1]
  - expr: foot_joint
    weight: -0.40475517100837111
    index: [4]
    power: [1]
  - expr: rootx_vel
    weight: 282.61465137942002
    index: [5]
    power: [1]
  - expr: rootz*foot_joint
    weight: -1.4359555119681802
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootx_vel
    weight: 464.2914867416174
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 2.3328783251957033
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 2.201059955006563
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz_vel
    weight: 0.71483288850323501
    index: [6]
    power: [1]
  - expr: foot_joint_vel
    weight: 0.47893493452323815
    index: [10]
    power: [1]
  - expr: rootz_vel*foot_joint_vel
    weight: -8.4536165257536542
    index: [6, 10]
    power: [1, 1]
  - expr: foot_joint_vel^2
    weight: 33.258720019487896
    index: [10]
    power: [2]
  - expr: rootz_vel*foot_joint_vel^2
    weight: 14.087082674406611
    index: [6, 10]
    power: [1, 2]
  - expr: leg_joint*foot_joint
    weight: 191.86263239040281
    index: [3, 4]
    power: [1, 1]
  - expr: foot_joint*rooty_vel*foot_joint_vel
    weight: -151.59959643096687
    index: [4, 7, 10]
    power: [1, 1, 1]
  - expr: leg_joint^3
    weight: 554.56756498938944
    index: [3]
    power: [3]
  - expr: rootz*leg_joint^2
    weight: -478.06364469855953
    index: [0, 3]
    power: [1, 2]
  - expr: leg_joint^2*foot_joint
    weight: -1231.1076031986606
    index: [3, 4]
    power: [2, 1]
  - expr: rootz*leg_joint*foot_joint
    weight: 277.98337695198302
    index: [0, 3, 4]
    power: [1, 1, 1]
  - expr: leg_joint*foot_joint*rootx_vel
    weight: 291.63945247047434
    index: [3, 4, 5]
    power: [1, 1, 1]
  - expr: thigh_joint^2
    weight: 136.32179313479247
    index: [2]
    power: [2]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 363.5*rootz + 0.4028*foot_joint + 277.2*rootx_vel + 0.4358*rootz*foot_joint + 455.4*rootz*rootx_vel + 3.204*foot_joint*rootx_vel + 4.692*rootz*foot_joint*rootx_vel + 0.5043*rootz_vel + 0.4511*foot_joint_vel - 4.239*rootz_vel*foot_joint_vel + 33.28*foot_joint_vel^2 + 18.81*rootz_vel*foot_joint_vel^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4000329162622549, 0.29903437538035033, 2.2492454831641306, 1.6276284683094695, 1.419277491392674, 7.7791433391176863, 7.8627863067353534, 7.7091910378834285, 10.565225714706209, 15, 15]
  low: [-2.4000329162622549, -0.29903437538035033, -2.2492454831641306, -1.6276284683094695, -1.419277491392674, -7.7791433391176863, -7.8627863067353534, -7.7091910378834285, -10.565225714706209, -15, -15]
  high: [2.4000329162622549, 0.29903437538035033, 2.2492454831641306, 1.6276284683094695, 1.419277491392674, 7.7791433391176863, 7.8627863067353534, 7.7091910378834285, 10.565225714706209, 15, 15]
terms:
  - expr: rootz
    weight: 363.49607448632315
    index: [0]
    power: [1]
  - expr: foot_joint
    weight: 0.40280847561398475
    index: [4]
    power: [1]
  - expr: rootx_vel
    weight: 277.15401683107694
    index: [5]
    power: [1]
  - expr: rootz*foot_joint
    weight: 0.43584094693537023
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootx_vel
    weight: 455.38244241629337
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 3.2042500596006134
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 4.6922393792530643
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz_vel
    weight: 0.50427558100397252
    index: [6]
    power: [1]
  - expr: foot_joint_vel
    weight: 0.45108850719914206
    index: [10]
    power: [1]
  - expr: rootz_vel*foot_joint_vel
    weight: -4.2387883102130282
    index: [6, 10]
    power: [1, 1]
  - expr: foot_joint_vel^2
    weight: 33.27860804849567
    index: [10]
    power: [2]
  - expr: rootz_vel*foot_joint_vel^2
    weight: 18.808177409307685
    index: [6, 10]
    power: [1, 2]

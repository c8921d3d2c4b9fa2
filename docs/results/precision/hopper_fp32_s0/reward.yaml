# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 0.6206*foot_joint + 0.294*rootz_vel - 75.23*foot_joint*rootz_vel + 262.9*rootz + 0.9086*rootz*foot_joint + 0.5352*rootz*rootz_vel - 141.4*rootz*foot_joint*rootz_vel + 254.5*rootx_vel + 409.7*rootz*rootx_vel + 4.973*foot_joint*rootx_vel + 7.956*rootz*foot_joint*rootx_vel + 123.4*rootz^2 - 334.8*thigh_joint*rootx_vel + 180.1*thigh_joint^2 - 421.2*rootz^2*thigh_joint - 687.1*rootz*thigh_joint*rootx_vel + 78.56*foot_joint^2*rootx_vel - 140.6*foot_joint*rootx_vel*rootz_vel - 30.53*thigh_joint
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
  high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
terms:
  - expr: foot_joint
    weight: 0.62059569047355712
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 0.29404512828986784
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -75.233510933127562
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 262.89734688657467
    index: [0]
    power: [1]
  - expr: rootz*foot_joint
    weight: 0.90857977446425653
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootz_vel
    weight: 0.53516144902111917
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -141.41789721567775
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootx_vel
    weight: 254.48442660301438
    index: [5]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 409.73941041164511
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 4.9733608126384121
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 7.9558225211044409
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 123.3872668131671
    index: [0]
    power: [2]
  - expr: thigh_joint*rootx_vel
    weight: -334.77707947564681
    index: [2, 5]
    power: [1, 1]
  - expr: thigh_joint^2
    weight: 180.07186786305641
    index: [2]
    power: [2]
  - expr: rootz^2*thigh_joint
    weight: -421.19283543886507
    index: [0, 2]
    power: [2, 1]
  - expr: rootz*thigh_joint*rootx_vel
    weight: -687.10706897370994
    index: [0, 2, 5]
    power: [1, 1, 1]
  - expr: foot_joint^2*rootx_vel
    weight: 78.564976493810221
    index: [4, 5]
    power: [2, 1]
  - expr: foot_joint*rootx_vel*rootz_vel
    weight: -140.5832490840618
    index: [4, 5, 6]
    power: [1, 1, 1]
  - expr: thigh_joint
    weight: -30.525699568843567
    index: [2]
    power: [1]

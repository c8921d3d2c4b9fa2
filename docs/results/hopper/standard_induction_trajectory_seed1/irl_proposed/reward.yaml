# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 0.1639*foot_joint - 0.433*rootz_vel - 47.48*foot_joint*rootz_vel + 78.07*rootz + 0.3398*rootz*foot_joint - 0.6712*rootz*rootz_vel - 82.45*rootz*foot_joint*rootz_vel + 216.1*rootx_vel + 343.3*rootz*rootx_vel + 4.086*foot_joint*rootx_vel + 6.996*rootz*foot_joint*rootx_vel + 26.48*rootz^2 + 411.2*leg_joint^3 - 306.3*leg_joint^2 - 668.8*rootz*leg_joint^2 - 64.77*thigh_joint_vel^2*leg_joint_vel + 106.7*foot_joint*thigh_joint_vel*leg_joint_vel - 5.494*foot_joint_vel^3 - 490.7*rooty*leg_joint + 1595*rooty*leg_joint^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
  high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
terms:
  - expr: foot_joint
    weight: 0.16391282296053702
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: -0.43297453639760014
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -47.480889471374994
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 78.074684483758489
    index: [0]
    power: [1]
  - expr: rootz*foot_joint
    weight: 0.33979169327517339
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootz_vel
    weight: -0.67121605675726148
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -82.45131852757595
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootx_vel
    weight: 216.06464068420667
    index: [5]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 343.34548164134543
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 4.0864625368933227
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 6.9960073269663781
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 26.480382333585247
    index: [0]
    power: [2]
  - expr: leg_joint^3
    weight: 411.19294143310492
    index: [3]
    power: [3]
  - expr: leg_joint^2
    weight: -306.34598600958952
    index: [3]
    power: [2]
  - expr: rootz*leg_joint^2
    weight: -668.78136361270822
    index: [0, 3]
    power: [1, 2]
  - expr: thigh_joint_vel^2*leg_joint_vel
    weight: -64.774041393773274
    index: [8, 9]
    power: [2, 1]
  - expr: foot_joint*thigh_joint_vel*leg_joint_vel
    weight: 106.74437594112815
    index: [4, 8, 9]
    power: [1, 1, 1]
  - expr: foot_joint_vel^3
    weight: -5.4944620958459325
    index: [10]
    power: [3]
  - expr: rooty*leg_joint
    weight: -490.67229081856118
    index: [1, 3]
    power: [1, 1]
  - expr: rooty*leg_joint^2
    weight: 1595.1209275260615
    index: [1, 3]
    power: [1, 2]

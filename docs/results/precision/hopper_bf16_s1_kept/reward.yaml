# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 66
expression: 1.686*foot_joint + 0.3414*rootz_vel - 104.4*foot_joint*rootz_vel + 293.8*rootz + 3.264*rootz*foot_joint + 0.6906*rootz*rootz_vel - 201.7*rootz*foot_joint*rootz_vel + 277.5*rootx_vel + 456.4*rootz*rootx_vel + 8.323*foot_joint*rootx_vel + 14.4*rootz*foot_joint*rootx_vel + 155.8*rootz^2 + 102.5*rootz_vel*leg_joint_vel*foot_joint_vel + 610.6*rootz*rootx_vel^2 - 298.1*thigh_joint*rootx_vel + 59.28*rooty^2 - 254.8*rooty^2*thigh_joint + 85.84*rootx_vel*foot_joint_vel^2 + 77.4*foot_joint^2*rootx_vel + 48.84*rootz_vel^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
  high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
terms:
  - expr: foot_joint
    weight: 1.685969754348916
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 0.34143738359302905
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -104.44710251069569
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 293.83778526024764
    index: [0]
    power: [1]
  - expr: rootz*foot_joint
    weight: 3.2637386218168136
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootz_vel
    weight: 0.69059404815547187
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -201.66867351800607
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootx_vel
    weight: 277.5034213647503
    index: [5]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 456.44617397769355
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 8.3229879848361428
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 14.401108534191167
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 155.83370161450375
    index: [0]
    power: [2]
  - expr: rootz_vel*leg_joint_vel*foot_joint_vel
    weight: 102.46430449361236
    index: [6, 9, 10]
    power: [1, 1, 1]
  - expr: rootz*rootx_vel^2
    weight: 610.63697031235108
    index: [0, 5]
    power: [1, 2]
  - expr: thigh_joint*rootx_vel
    weight: -298.05163859484242
    index: [2, 5]
    power: [1, 1]
  - expr: rooty^2
    weight: 59.278916627456518
    index: [1]
    power: [2]
  - expr: rooty^2*thigh_joint
    weight: -254.78995046318309
    index: [1, 2]
    power: [2, 1]
  - expr: rootx_vel*foot_joint_vel^2
    weight: 85.844665198472867
    index: [5, 10]
    power: [1, 2]
  - expr: foot_joint^2*rootx_vel
    weight: 77.403892115641582
    index: [4, 5]
    power: [2, 1]
  - expr: rootz_vel^2
    weight: 48.839830217967929
    index: [6]
    power: [2]

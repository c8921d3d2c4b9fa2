# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: -2.076*rooty_vel - 3.099*rootz*rooty_vel + 21.32*rootz*foot_joint*rootx_vel + 42.9*rootz*rooty_vel*foot_joint_vel - 113.7*rooty*leg_joint*leg_joint_vel + 546*thigh_joint*foot_joint*rootz_vel - 739.7*thigh_joint*rootz_vel^2 - 70.88*thigh_joint*rootz_vel*rooty_vel + 9.274*thigh_joint*rootz_vel*thigh_joint_vel + 274*foot_joint^2*rootx_vel + 249.9*rootx_vel*rooty_vel^2 - 154.2*thigh_joint_vel^2*foot_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
  high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
terms:
  - expr: rooty_vel
    weight: -2.0757628169490578
    index: [7]
    power: [1]
  - expr: rootz*rooty_vel
    weight: -3.0987209871261552
    index: [0, 7]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 21.316137297178187
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz*rooty_vel*foot_joint_vel
    weight: 42.903859470282576
    index: [0, 7, 10]
    power: [1, 1, 1]
  - expr: rooty*leg_joint*leg_joint_vel
    weight: -113.65703270091775
    index: [1, 3, 9]
    power: [1, 1, 1]
  - expr: thigh_joint*foot_joint*rootz_vel
    weight: 545.95189289956943
    index: [2, 4, 6]
    power: [1, 1, 1]
  - expr: thigh_joint*rootz_vel^2
    weight: -739.70476236689092
    index: [2, 6]
    power: [1, 2]
  - expr: thigh_joint*rootz_vel*rooty_vel
    weight: -70.884390836338298
    index: [2, 6, 7]
    power: [1, 1, 1]
  - expr: thigh_joint*rootz_vel*thigh_joint_vel
    weight: 9.2742163646294156
    index: [2, 6, 8]
    power: [1, 1, 1]
  - expr: foot_joint^2*rootx_vel
    weight: 273.99639829516548
    index: [4, 5]
    power: [2, 1]
  - expr: rootx_vel*rooty_vel^2
    weight: 249.87783553233828
    index: [5, 7]
    power: [1, 2]
  - expr: thigh_joint_vel^2*foot_joint_vel
    weight: -154.18967223512922
    index: [8, 10]
    power: [2, 1]

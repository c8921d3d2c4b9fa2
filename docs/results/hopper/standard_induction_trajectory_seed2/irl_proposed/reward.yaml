# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 75
expression: 2.073*foot_joint + 0.4796*rootz_vel - 106.3*foot_joint*rootz_vel + 401.1*rootz + 3.772*rootz*foot_joint + 0.8804*rootz*rootz_vel - 202.4*rootz*foot_joint*rootz_vel + 326.1*rootx_vel + 533.1*rootz*rootx_vel + 7.885*foot_joint*rootx_vel + 13.58*rootz*foot_joint*rootx_vel + 195.2*rootz^2 + 247.9*leg_joint^3 - 146*leg_joint^2*foot_joint - 230.6*leg_joint^2 - 603.3*rootz*leg_joint^2 + 2.087*leg_joint^2*thigh_joint_vel + 31.16*leg_joint^2*rootz_vel - 653.8*rooty*leg_joint^2 + 93.43*leg_joint*foot_joint
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
  high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
terms:
  - expr: foot_joint
    weight: 2.0730891700790841
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 0.4796157875728872
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -106.34745486027909
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 401.10535719493004
    index: [0]
    power: [1]
  - expr: rootz*foot_joint
    weight: 3.772402477102756
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootz_vel
    weight: 0.8803930190739
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -202.38480037679446
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootx_vel
    weight: 326.09257793472744
    index: [5]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 533.05836012741736
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 7.8849129945330096
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 13.577019143755985
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 195.15696445500635
    index: [0]
    power: [2]
  - expr: leg_joint^3
    weight: 247.92812916778504
    index: [3]
    power: [3]
  - expr: leg_joint^2*foot_joint
    weight: -146.02350963306785
    index: [3, 4]
    power: [2, 1]
  - expr: leg_joint^2
    weight: -230.55454453786857
    index: [3]
    power: [2]
  - expr: rootz*leg_joint^2
    weight: -603.29557041132909
    index: [0, 3]
    power: [1, 2]
  - expr: leg_joint^2*thigh_joint_vel
    weight: 2.086638442704742
    index: [3, 8]
    power: [2, 1]
  - expr: leg_joint^2*rootz_vel
    weight: 31.160666071716715
    index: [3, 6]
    power: [2, 1]
  - expr: rooty*leg_joint^2
    weight: -653.77402620164651
    index: [1, 3]
    power: [1, 2]
  - expr: leg_joint*foot_joint
    weight: 93.432056838590483
    index: [3, 4]
    power: [1, 1]

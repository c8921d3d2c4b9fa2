# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 68
expression: 2.776*foot_joint + 0.8291*rootz_vel - 105.3*foot_joint*rootz_vel + 482.8*rootz + 5.295*rootz*foot_joint + 1.42*rootz*rootz_vel - 206.2*rootz*foot_joint*rootz_vel + 281.4*rootx_vel + 467.2*rootz*rootx_vel + 8.779*foot_joint*rootx_vel + 15.87*rootz*foot_joint*rootx_vel + 243.3*rootz^2 - 342.6*thigh_joint*rootx_vel - 388.9*rootz*thigh_joint - 726.8*rootz*thigh_joint*rootx_vel + 167*thigh_joint^2 + 337.5*rootx_vel*rootz_vel^2 - 202.9*foot_joint*rootx_vel*rootz_vel + 86.7*foot_joint^2*rootx_vel + 68.98*rootx_vel*foot_joint_vel^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
  low: [-2.4074311923267864, -0.29294612716709478, -2.2701026994480031, -1.4355866093530087, -1.4286993354243005, -7.9586842214385882, -8.0448141174008949, -7.6716752882368198, -10.19547973675401, -15, -15]
  high: [2.4074311923267864, 0.29294612716709478, 2.2701026994480031, 1.4355866093530087, 1.4286993354243005, 7.9586842214385882, 8.0448141174008949, 7.6716752882368198, 10.19547973675401, 15, 15]
terms:
  - expr: foot_joint
    weight: 2.7758916249420875
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: 0.82914846146898102
    index: [6]
    power: [1]
  - expr: foot_joint*rootz_vel
    weight: -105.33179342695196
    index: [4, 6]
    power: [1, 1]
  - expr: rootz
    weight: 482.81592541891592
    index: [0]
    power: [1]
  - expr: rootz*foot_joint
    weight: 5.2947069791103365
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootz_vel
    weight: 1.4197811184126092
    index: [0, 6]
    power: [1, 1]
  - expr: rootz*foot_joint*rootz_vel
    weight: -206.20605979988235
    index: [0, 4, 6]
    power: [1, 1, 1]
  - expr: rootx_vel
    weight: 281.43635409554759
    index: [5]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 467.20663924677922
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 8.7786849843064712
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 15.872731004264358
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz^2
    weight: 243.29595232776035
    index: [0]
    power: [2]
  - expr: thigh_joint*rootx_vel
    weight: -342.64528382700655
    index: [2, 5]
    power: [1, 1]
  - expr: rootz*thigh_joint
    weight: -388.91153224691533
    index: [0, 2]
    power: [1, 1]
  - expr: rootz*thigh_joint*rootx_vel
    weight: -726.81619999727911
    index: [0, 2, 5]
    power: [1, 1, 1]
  - expr: thigh_joint^2
    weight: 167.02474715086254
    index: [2]
    power: [2]
  - expr: rootx_vel*rootz_vel^2
    weight: 337.48886374981515
    index: [5, 6]
    power: [1, 2]
  - expr: foot_joint*rootx_vel*rootz_vel
    weight: -202.9426246783126
    index: [4, 5, 6]
    power: [1, 1, 1]
  - expr: foot_joint^2*rootx_vel
    weight: 86.700101437900656
    index: [4, 5]
    power: [2, 1]
  - expr: rootx_vel*foot_joint_vel^2
    weight: 68.978248466484956
    index: [5, 10]
    power: [1, 2]

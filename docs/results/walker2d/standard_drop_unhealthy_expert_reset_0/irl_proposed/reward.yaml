# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 156.9*rootz + 172.1*rootx_vel + 5.416*foot_left_joint_vel + 331.2*rootz*rootx_vel + 15.26*rootz*foot_left_joint_vel + 34.12*rootx_vel*foot_left_joint_vel + 77.53*rootz*rootx_vel*foot_left_joint_vel + 481.2*rootx_vel^2 + 121*rootx_vel^2*foot_left_joint_vel - 15.71*foot_left_joint - 1.777*foot_joint_vel + 1.266*leg_left_joint_vel - 16.79*foot_left_joint*foot_joint_vel - 32.22*foot_left_joint*leg_left_joint_vel + 42.18*foot_joint_vel*leg_left_joint_vel - 36.11*foot_left_joint*foot_joint_vel*leg_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootz
    weight: 156.85533027742872
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 172.0932969193901
    index: [8]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 5.4155037005326134
    index: [16]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 331.16727159509304
    index: [0, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 15.258332077641111
    index: [0, 16]
    power: [1, 1]
  - expr: rootx_vel*foot_left_joint_vel
    weight: 34.115608908525658
    index: [8, 16]
    power: [1, 1]
  - expr: rootz*rootx_vel*foot_left_joint_vel
    weight: 77.528174556203865
    index: [0, 8, 16]
    power: [1, 1, 1]
  - expr: rootx_vel^2
    weight: 481.21064181252143
    index: [8]
    power: [2]
  - expr: rootx_vel^2*foot_left_joint_vel
    weight: 121.007108870278
    index: [8, 16]
    power: [2, 1]
  - expr: foot_left_joint
    weight: -15.712332637009006
    index: [7]
    power: [1]
  - expr: foot_joint_vel
    weight: -1.7770475492686404
    index: [13]
    power: [1]
  - expr: leg_left_joint_vel
    weight: 1.2661514739217423
    index: [15]
    power: [1]
  - expr: foot_left_joint*foot_joint_vel
    weight: -16.793746709712636
    index: [7, 13]
    power: [1, 1]
  - expr: foot_left_joint*leg_left_joint_vel
    weight: -32.217326014143971
    index: [7, 15]
    power: [1, 1]
  - expr: foot_joint_vel*leg_left_joint_vel
    weight: 42.184084691319775
    index: [13, 15]
    power: [1, 1]
  - expr: foot_left_joint*foot_joint_vel*leg_left_joint_vel
    weight: -36.107179655356461
    index: [7, 13, 15]
    power: [1, 1, 1]

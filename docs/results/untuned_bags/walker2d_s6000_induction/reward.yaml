# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 175.3*rootz + 185.1*rootx_vel + 5.541*foot_left_joint_vel + 335*rootz*rootx_vel + 15.06*rootz*foot_left_joint_vel + 32.72*rootx_vel*foot_left_joint_vel + 71.16*rootz*rootx_vel*foot_left_joint_vel - 18.92*foot_left_joint - 51.15*rootz*foot_left_joint - 155.8*foot_left_joint*rootx_vel - 324.3*rootz*foot_left_joint*rootx_vel + 481.4*rootx_vel^2 - 540.4*foot_left_joint*rootx_vel^2 + 118.1*rootx_vel^2*foot_left_joint_vel + 906.5*rootz*rootx_vel^2 + 975.5*rootx_vel^3 - 261.2*leg_left_joint*rootx_vel + 83.45*leg_left_joint*foot_left_joint + 1365*thigh_left_joint^2*rootx_vel + 158.5*thigh_left_joint^2 - 1148*thigh_left_joint*rootx_vel^2 + 453.4*thigh_left_joint*rootx_vel*foot_joint_vel + 232*leg_left_joint*foot_left_joint*rootx_vel + 277.4*foot_left_joint^2*rootx_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4285290880280637, 25.23971017083629, 4.6461500568457854, 4.3475412775998743, 2.4053982733261838, 4.6321098075376277, 4.4831594842373228, 2.488225555760573, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.4285290880280637, -25.23971017083629, -4.6461500568457854, -4.3475412775998743, -2.4053982733261838, -4.6321098075376277, -4.4831594842373228, -2.488225555760573, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.4285290880280637, 25.23971017083629, 4.6461500568457854, 4.3475412775998743, 2.4053982733261838, 4.6321098075376277, 4.4831594842373228, 2.488225555760573, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootz
    weight: 175.34134434984995
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 185.11207783247983
    index: [8]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 5.5412700827456787
    index: [16]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 334.95924035337953
    index: [0, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 15.062068431255865
    index: [0, 16]
    power: [1, 1]
  - expr: rootx_vel*foot_left_joint_vel
    weight: 32.720672092934549
    index: [8, 16]
    power: [1, 1]
  - expr: rootz*rootx_vel*foot_left_joint_vel
    weight: 71.159432176103493
    index: [0, 8, 16]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -18.920739393603139
    index: [7]
    power: [1]
  - expr: rootz*foot_left_joint
    weight: -51.154674942155957
    index: [0, 7]
    power: [1, 1]
  - expr: foot_left_joint*rootx_vel
    weight: -155.7764502114145
    index: [7, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint*rootx_vel
    weight: -324.28542169967074
    index: [0, 7, 8]
    power: [1, 1, 1]
  - expr: rootx_vel^2
    weight: 481.37901368688216
    index: [8]
    power: [2]
  - expr: foot_left_joint*rootx_vel^2
    weight: -540.41913121481946
    index: [7, 8]
    power: [1, 2]
  - expr: rootx_vel^2*foot_left_joint_vel
    weight: 118.06629019174291
    index: [8, 16]
    power: [2, 1]
  - expr: rootz*rootx_vel^2
    weight: 906.52111708552707
    index: [0, 8]
    power: [1, 2]
  - expr: rootx_vel^3
    weight: 975.45993055767451
    index: [8]
    power: [3]
  - expr: leg_left_joint*rootx_vel
    weight: -261.19488744180143
    index: [6, 8]
    power: [1, 1]
  - expr: leg_left_joint*foot_left_joint
    weight: 83.452993257201243
    index: [6, 7]
    power: [1, 1]
  - expr: thigh_left_joint^2*rootx_vel
    weight: 1364.8806057058096
    index: [5, 8]
    power: [2, 1]
  - expr: thigh_left_joint^2
    weight: 158.47365743535042
    index: [5]
    power: [2]
  - expr: thigh_left_joint*rootx_vel^2
    weight: -1148.0262624364575
    index: [5, 8]
    power: [1, 2]
  - expr: thigh_left_joint*rootx_vel*foot_joint_vel
    weight: 453.43303430849335
    index: [5, 8, 13]
    power: [1, 1, 1]
  - expr: leg_left_joint*foot_left_joint*rootx_vel
    weight: 231.976928646441
    index: [6, 7, 8]
    power: [1, 1, 1]
  - expr: foot_left_joint^2*rootx_vel
    weight: 277.35921726986089
    index: [7, 8]
    power: [2, 1]

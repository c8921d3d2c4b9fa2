# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 195
expression: 225.5*rootz + 260.2*rootx_vel + 6.894*foot_left_joint_vel + 497.3*rootz*rootx_vel + 19.14*rootz*foot_left_joint_vel + 43.23*rootx_vel*foot_left_joint_vel + 97.4*rootz*rootx_vel*foot_left_joint_vel + 705.7*rootx_vel^2 + 154*rootx_vel^2*foot_left_joint_vel - 29.42*foot_left_joint - 1.081*foot_joint_vel + 5.868*leg_left_joint_vel - 27.34*foot_left_joint*foot_joint_vel - 49.1*foot_left_joint*leg_left_joint_vel + 50.26*foot_joint_vel*leg_left_joint_vel - 53.5*foot_left_joint*foot_joint_vel*leg_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootz
    weight: 225.45538085035054
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 260.18773812680735
    index: [8]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 6.8937557510130194
    index: [16]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 497.33559105204608
    index: [0, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 19.143496517792901
    index: [0, 16]
    power: [1, 1]
  - expr: rootx_vel*foot_left_joint_vel
    weight: 43.229603334586713
    index: [8, 16]
    power: [1, 1]
  - expr: rootz*rootx_vel*foot_left_joint_vel
    weight: 97.398677514727197
    index: [0, 8, 16]
    power: [1, 1, 1]
  - expr: rootx_vel^2
    weight: 705.66506018039809
    index: [8]
    power: [2]
  - expr: rootx_vel^2*foot_left_joint_vel
    weight: 154.03117401015123
    index: [8, 16]
    power: [2, 1]
  - expr: foot_left_joint
    weight: -29.419913232068389
    index: [7]
    power: [1]
  - expr: foot_joint_vel
    weight: -1.0807705068527813
    index: [13]
    power: [1]
  - expr: leg_left_joint_vel
    weight: 5.8676598771933577
    index: [15]
    power: [1]
  - expr: foot_left_joint*foot_joint_vel
    weight: -27.344638195734852
    index: [7, 13]
    power: [1, 1]
  - expr: foot_left_joint*leg_left_joint_vel
    weight: -49.101030993024274
    index: [7, 15]
    power: [1, 1]
  - expr: foot_joint_vel*leg_left_joint_vel
    weight: 50.260821595870901
    index: [13, 15]
    power: [1, 1]
  - expr: foot_left_joint*foot_joint_vel*leg_left_joint_vel
    weight: -53.501835092100386
    index: [7, 13, 15]
    power: [1, 1, 1]

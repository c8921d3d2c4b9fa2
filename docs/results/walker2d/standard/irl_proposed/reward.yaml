# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 160.6*rootx_vel + 4.38*rootz_vel - 1.394*rooty_vel + 41.06*rootx_vel*rootz_vel - 2.146*rootx_vel*rooty_vel + 78.16*rootz_vel*rooty_vel + 425.7*rootx_vel*rootz_vel*rooty_vel - 12.28*foot_left_joint - 143.7*foot_left_joint*rootx_vel + 130*rootz - 1.116*thigh_joint_vel + 4.292*foot_left_joint_vel - 0.7651*rootz*thigh_joint_vel + 12.44*rootz*foot_left_joint_vel - 14.48*thigh_joint_vel*foot_left_joint_vel - 40.58*rootz*thigh_joint_vel*foot_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootx_vel
    weight: 160.61189277841996
    index: [8]
    power: [1]
  - expr: rootz_vel
    weight: 4.3796712175038008
    index: [9]
    power: [1]
  - expr: rooty_vel
    weight: -1.3941589576258948
    index: [10]
    power: [1]
  - expr: rootx_vel*rootz_vel
    weight: 41.05837610762503
    index: [8, 9]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: -2.146222273617818
    index: [8, 10]
    power: [1, 1]
  - expr: rootz_vel*rooty_vel
    weight: 78.157706323300658
    index: [9, 10]
    power: [1, 1]
  - expr: rootx_vel*rootz_vel*rooty_vel
    weight: 425.7405841782201
    index: [8, 9, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -12.283427832952137
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -143.74639380516416
    index: [7, 8]
    power: [1, 1]
  - expr: rootz
    weight: 129.96468922756102
    index: [0]
    power: [1]
  - expr: thigh_joint_vel
    weight: -1.1155404082863929
    index: [11]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 4.2921076521748729
    index: [16]
    power: [1]
  - expr: rootz*thigh_joint_vel
    weight: -0.76511802059355027
    index: [0, 11]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 12.436362567586546
    index: [0, 16]
    power: [1, 1]
  - expr: thigh_joint_vel*foot_left_joint_vel
    weight: -14.477693319646022
    index: [11, 16]
    power: [1, 1]
  - expr: rootz*thigh_joint_vel*foot_left_joint_vel
    weight: -40.583322422497417
    index: [0, 11, 16]
    power: [1, 1, 1]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 150
expression: 213*rootx_vel + 4.682*rootz_vel - 0.9331*rooty_vel + 43.05*rootx_vel*rootz_vel - 6.907*rootx_vel*rooty_vel + 96.55*rootz_vel*rooty_vel + 542.2*rootx_vel*rootz_vel*rooty_vel - 11.78*foot_left_joint - 188.2*foot_left_joint*rootx_vel + 142.6*rootz - 0.5782*thigh_joint_vel + 5.342*foot_left_joint_vel + 1.519*rootz*thigh_joint_vel + 15.42*rootz*foot_left_joint_vel - 16.35*thigh_joint_vel*foot_left_joint_vel - 45.42*rootz*thigh_joint_vel*foot_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootx_vel
    weight: 213.01878946230997
    index: [8]
    power: [1]
  - expr: rootz_vel
    weight: 4.6815496887034156
    index: [9]
    power: [1]
  - expr: rooty_vel
    weight: -0.93307221090481629
    index: [10]
    power: [1]
  - expr: rootx_vel*rootz_vel
    weight: 43.054754617083084
    index: [8, 9]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: -6.9070651354199759
    index: [8, 10]
    power: [1, 1]
  - expr: rootz_vel*rooty_vel
    weight: 96.545693851760177
    index: [9, 10]
    power: [1, 1]
  - expr: rootx_vel*rootz_vel*rooty_vel
    weight: 542.16817421478618
    index: [8, 9, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -11.784354720972699
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -188.23816415446925
    index: [7, 8]
    power: [1, 1]
  - expr: rootz
    weight: 142.56901530879347
    index: [0]
    power: [1]
  - expr: thigh_joint_vel
    weight: -0.57817280560947037
    index: [11]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 5.3418785396139814
    index: [16]
    power: [1]
  - expr: rootz*thigh_joint_vel
    weight: 1.5187184565831615
    index: [0, 11]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 15.421885922821579
    index: [0, 16]
    power: [1, 1]
  - expr: thigh_joint_vel*foot_left_joint_vel
    weight: -16.349850524473588
    index: [11, 16]
    power: [1, 1]
  - expr: rootz*thigh_joint_vel*foot_left_joint_vel
    weight: -45.423591433445878
    index: [0, 11, 16]
    power: [1, 1, 1]

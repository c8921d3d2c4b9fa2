# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 0
expression: 5.523*thigh_left_joint - 22.86*thigh_joint*leg_left_joint - 8.287*leg_left_joint*leg_joint_vel + 25.22*rooty*leg_joint*rootz_vel - 395.4*rooty*rootx_vel*rootz_vel + 123.5*rooty*rootx_vel*leg_joint_vel + 35.03*thigh_joint*leg_joint*thigh_joint_vel - 18.88*thigh_joint*foot_joint*foot_left_joint_vel - 4.12*thigh_joint*leg_left_joint*leg_joint_vel - 0.6033*leg_joint*rootx_vel*foot_left_joint_vel + 1.423*leg_joint*thigh_left_joint_vel*foot_left_joint_vel + 222.4*foot_joint*leg_left_joint*rootz_vel + 18.51*foot_joint*leg_left_joint*leg_joint_vel - 86.46*leg_left_joint*rootx_vel*leg_joint_vel + 42.15*rootx_vel*thigh_joint_vel*leg_joint_vel + 6.267*leg_joint_vel*thigh_left_joint_vel^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: thigh_left_joint
    weight: 5.5226673388981355
    index: [5]
    power: [1]
  - expr: thigh_joint*leg_left_joint
    weight: -22.855692392170624
    index: [2, 6]
    power: [1, 1]
  - expr: leg_left_joint*leg_joint_vel
    weight: -8.2865524873691108
    index: [6, 12]
    power: [1, 1]
  - expr: rooty*leg_joint*rootz_vel
    weight: 25.220762920071262
    index: [1, 3, 9]
    power: [1, 1, 1]
  - expr: rooty*rootx_vel*rootz_vel
    weight: -395.36118461904431
    index: [1, 8, 9]
    power: [1, 1, 1]
  - expr: rooty*rootx_vel*leg_joint_vel
    weight: 123.52390361233394
    index: [1, 8, 12]
    power: [1, 1, 1]
  - expr: thigh_joint*leg_joint*thigh_joint_vel
    weight: 35.027382370415026
    index: [2, 3, 11]
    power: [1, 1, 1]
  - expr: thigh_joint*foot_joint*foot_left_joint_vel
    weight: -18.877522477891084
    index: [2, 4, 16]
    power: [1, 1, 1]
  - expr: thigh_joint*leg_left_joint*leg_joint_vel
    weight: -4.1197754423006296
    index: [2, 6, 12]
    power: [1, 1, 1]
  - expr: leg_joint*rootx_vel*foot_left_joint_vel
    weight: -0.60329767511914745
    index: [3, 8, 16]
    power: [1, 1, 1]
  - expr: leg_joint*thigh_left_joint_vel*foot_left_joint_vel
    weight: 1.4232949834223438
    index: [3, 14, 16]
    power: [1, 1, 1]
  - expr: foot_joint*leg_left_joint*rootz_vel
    weight: 222.37678499973748
    index: [4, 6, 9]
    power: [1, 1, 1]
  - expr: foot_joint*leg_left_joint*leg_joint_vel
    weight: 18.507738141638018
    index: [4, 6, 12]
    power: [1, 1, 1]
  - expr: leg_left_joint*rootx_vel*leg_joint_vel
    weight: -86.456457705238549
    index: [6, 8, 12]
    power: [1, 1, 1]
  - expr: rootx_vel*thigh_joint_vel*leg_joint_vel
    weight: 42.152053410133192
    index: [8, 11, 12]
    power: [1, 1, 1]
  - expr: leg_joint_vel*thigh_left_joint_vel^2
    weight: 6.2665024896931598
    index: [12, 14]
    power: [1, 2]
selection:
  scores: [66.288385841484157, 118.05591162345867, 202.51725379423846, 0.048585756628611997, 74.335813783332483, 86.264459571021249, 56.492565222891166, 32.827744343827767, 17.859382977808572, 3.8073001981024772, 3.5745010970144473, 191.8680498335429, 168.9734551170788, 348.68513912055698, 215.9930966387702, 132.88432824677591]
  expert_feature_expectations: [-96.077819339155184, 19.999391829284786, -11.502648413657582, 0.053920345437901883, -0.14159608001032534, 0.18883728070818845, -0.09529705981763556, -1.4252944778318104, 0.42054500584860616, 0.42195381499040491, 5.9180335504868049, 1.6073073300564316, 5.6658417015243687, -3.5539376273668877, 3.0956995426060958, 3.8325504898360796]
  expert_mean_length: 1000
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 1139
  mode: random
  feature_scale: [0.14123902518565401, 0.06858534753966522, 0.087074212394412764, 0.0026395224922616221, 0.0015848142439085099, 0.0045877956965660986, 0.012831512806362536, 0.021707763379454577, 0.029330439748560429, 0.010241193805891896, 0.031418334354017002, 0.0065208963663245557, 0.029121234747771996, 0.01483603211032186, 0.025512991533344187, 0.077373023959901796]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 122.6*rootz + 31.86*rooty - 18.93*thigh_joint - 3.106*leg_joint + 1.877*foot_joint - 29.12*thigh_left_joint - 18.9*leg_left_joint - 10.15*foot_left_joint + 171.8*rootx_vel + 4.268*rootz_vel - 2.391*rooty_vel - 2.293*thigh_joint_vel + 1.092*leg_joint_vel - 1.075*foot_joint_vel - 5.909*thigh_left_joint_vel + 1.481*leg_left_joint_vel + 6.044*foot_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootz
    weight: 122.58702024638693
    index: [0]
    power: [1]
  - expr: rooty
    weight: 31.861380251776559
    index: [1]
    power: [1]
  - expr: thigh_joint
    weight: -18.925105927259612
    index: [2]
    power: [1]
  - expr: leg_joint
    weight: -3.1061531406738569
    index: [3]
    power: [1]
  - expr: foot_joint
    weight: 1.8773377019866537
    index: [4]
    power: [1]
  - expr: thigh_left_joint
    weight: -29.122559461253893
    index: [5]
    power: [1]
  - expr: leg_left_joint
    weight: -18.899719808659611
    index: [6]
    power: [1]
  - expr: foot_left_joint
    weight: -10.145868677682667
    index: [7]
    power: [1]
  - expr: rootx_vel
    weight: 171.78361865458692
    index: [8]
    power: [1]
  - expr: rootz_vel
    weight: 4.2681536187753366
    index: [9]
    power: [1]
  - expr: rooty_vel
    weight: -2.3909313350320249
    index: [10]
    power: [1]
  - expr: thigh_joint_vel
    weight: -2.293374829282814
    index: [11]
    power: [1]
  - expr: leg_joint_vel
    weight: 1.0923988746645934
    index: [12]
    power: [1]
  - expr: foot_joint_vel
    weight: -1.0750857005011714
    index: [13]
    power: [1]
  - expr: thigh_left_joint_vel
    weight: -5.909404578462401
    index: [14]
    power: [1]
  - expr: leg_left_joint_vel
    weight: 1.480744970403935
    index: [15]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 6.0438360403961644
    index: [16]
    power: [1]

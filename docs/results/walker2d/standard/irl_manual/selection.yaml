# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 0
expression: 3.7*rootx_vel + 2.815*rootz + 4.642*rootz^2 - 5.798*rooty^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootx_vel
    weight: 3.7003519145625812
    index: [8]
    power: [1]
  - expr: rootz
    weight: 2.8154239656254307
    index: [0]
    power: [1]
  - expr: rootz^2
    weight: 4.6423222780728111
    index: [0]
    power: [2]
  - expr: rooty^2
    weight: -5.7978332755704081
    index: [1]
    power: [2]
selection:
  scores: [549.75846383624025, 541.4799901254147, 572.58365345547986, 25.599890981122652]
  expert_feature_expectations: [185.2639257686441, 472.19829624629983, 232.00315641367112, 2.191005012086507]
  expert_mean_length: 1000
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 1139
  mode: manual
  feature_scale: [0.10932700130098166, 0.15277054750666624, 0.094259380755610439, 0.029288591821376914]

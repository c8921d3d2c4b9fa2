# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 0
expression: 2.022*rootz + 2.439*rootx_vel + 0.1207*foot_left_joint_vel + 5.133*rootz*rootx_vel + 0.2912*rootz*foot_left_joint_vel + 0.712*rootx_vel*foot_left_joint_vel + 1.396*rootz*rootx_vel*foot_left_joint_vel + 6.474*rootx_vel^2 + 2.241*rootx_vel^2*foot_left_joint_vel - 0.5683*foot_left_joint - 0.01787*foot_joint_vel + 0.02851*leg_left_joint_vel - 0.4542*foot_left_joint*foot_joint_vel - 0.7655*foot_left_joint*leg_left_joint_vel + 0.6857*foot_joint_vel*leg_left_joint_vel - 0.5791*foot_left_joint*foot_joint_vel*leg_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootz
    weight: 2.0220585506923925
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 2.4389825453282206
    index: [8]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 0.1207415224511241
    index: [16]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 5.13346907673973
    index: [0, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 0.29124376473440255
    index: [0, 16]
    power: [1, 1]
  - expr: rootx_vel*foot_left_joint_vel
    weight: 0.71196678529388646
    index: [8, 16]
    power: [1, 1]
  - expr: rootz*rootx_vel*foot_left_joint_vel
    weight: 1.3963449062668272
    index: [0, 8, 16]
    power: [1, 1, 1]
  - expr: rootx_vel^2
    weight: 6.4740886163601177
    index: [8]
    power: [2]
  - expr: rootx_vel^2*foot_left_joint_vel
    weight: 2.2413425078260101
    index: [8, 16]
    power: [2, 1]
  - expr: foot_left_joint
    weight: -0.56827771151383721
    index: [7]
    power: [1]
  - expr: foot_joint_vel
    weight: -0.017870624795212946
    index: [13]
    power: [1]
  - expr: leg_left_joint_vel
    weight: 0.028512746406350573
    index: [15]
    power: [1]
  - expr: foot_left_joint*foot_joint_vel
    weight: -0.4542101458201212
    index: [7, 13]
    power: [1, 1]
  - expr: foot_left_joint*leg_left_joint_vel
    weight: -0.76546925427530066
    index: [7, 15]
    power: [1, 1]
  - expr: foot_joint_vel*leg_left_joint_vel
    weight: 0.68571881957940961
    index: [13, 15]
    power: [1, 1]
  - expr: foot_left_joint*foot_joint_vel*leg_left_joint_vel
    weight: -0.57909142378960454
    index: [7, 13, 15]
    power: [1, 1, 1]
selection:
  scores: [158.10548284969519, 187.0981629578101, 179.30755740635226, 193.1790237440421, 204.35939499975086, 216.36186396548055, 245.39669766293159, 193.92926356591718, 235.29412298156024, 154.37457883433828, 46.04250271034973, 96.319336660507219, 155.63864997185402, 178.16468228859665, 190.31111272460879, 230.84195297744898]
  expert_feature_expectations: [494.57760386072613, 197.25991284930927, 87.238498680293048, 99.067133329705086, 42.330701940993912, 16.868112778668692, 8.528827385986359, 44.461832187745564, 4.1048366941704639, -197.83297766510526, -15.507532514801463, 6.0050747043956489, -38.039568720789397, -48.523236029220406, 89.406869362568372, -9.8219964296545541]
  expert_mean_length: 1000
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 1139
  mode: proposed
  feature_scale: [0.14465046259697947, 0.10718638121697495, 0.40125769503258779, 0.054883304215386085, 0.16576592837308871, 0.073328219186972785, 0.034489771026203563, 0.030498466111114772, 0.019123532732393905, 0.31225685314346735, 0.41042967221785898, 0.34060859543375233, 0.13374970839400369, 0.11521774639711946, 0.14640798655252638, 0.053688076122749354]
  selection_frequency: [0.97999999999999998, 0.98999999999999999, 0.97999999999999998, 0.94999999999999996, 0.96999999999999997, 0.95999999999999996, 0.94999999999999996, 0.93000000000000005, 0.84999999999999998, 0.60999999999999999, 0.65000000000000002, 0.45000000000000001, 0.40000000000000002, 0.41999999999999998, 0.40000000000000002, 0.40000000000000002]

# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 0
expression: 4.691*rootx_vel + 0.3833*rootz_vel - 0.1264*rooty_vel + 2.206*rootx_vel*rootz_vel - 0.004259*rootx_vel*rooty_vel + 3.111*rootz_vel*rooty_vel + 16.25*rootx_vel*rootz_vel*rooty_vel - 1.149*foot_left_joint - 5.256*foot_left_joint*rootx_vel - 0.08747*foot_joint + 0.1038*leg_joint_vel + 0.1986*foot_joint*rootx_vel - 1.367*foot_joint*leg_joint_vel + 0.9904*rootx_vel*leg_joint_vel - 8.356*foot_joint*rootx_vel*leg_joint_vel + 12.94*rootx_vel^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootx_vel
    weight: 4.6912481499023997
    index: [8]
    power: [1]
  - expr: rootz_vel
    weight: 0.38327120767103195
    index: [9]
    power: [1]
  - expr: rooty_vel
    weight: -0.12638794526066896
    index: [10]
    power: [1]
  - expr: rootx_vel*rootz_vel
    weight: 2.205796287701939
    index: [8, 9]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: -0.0042588424379141456
    index: [8, 10]
    power: [1, 1]
  - expr: rootz_vel*rooty_vel
    weight: 3.1114265395186265
    index: [9, 10]
    power: [1, 1]
  - expr: rootx_vel*rootz_vel*rooty_vel
    weight: 16.248330733607997
    index: [8, 9, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -1.1494870539597788
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -5.2558668006995708
    index: [7, 8]
    power: [1, 1]
  - expr: foot_joint
    weight: -0.087469468300497774
    index: [4]
    power: [1]
  - expr: leg_joint_vel
    weight: 0.10383500887497907
    index: [12]
    power: [1]
  - expr: foot_joint*rootx_vel
    weight: 0.19861586042483567
    index: [4, 8]
    power: [1, 1]
  - expr: foot_joint*leg_joint_vel
    weight: -1.3670146299454482
    index: [4, 12]
    power: [1, 1]
  - expr: rootx_vel*leg_joint_vel
    weight: 0.99043769498597689
    index: [8, 12]
    power: [1, 1]
  - expr: foot_joint*rootx_vel*leg_joint_vel
    weight: -8.3556730012778946
    index: [4, 8, 12]
    power: [1, 1, 1]
  - expr: rootx_vel^2
    weight: 12.943571004649211
    index: [8]
    power: [2]
selection:
  scores: [615.00807905470276, 419.50663054231393, 251.73003700107438, 156.29291572394078, 9.2424114960066053, 281.80414879134378, 745.63103797651786, 325.59804186032898, 732.36638087416895, 17.915218970951543, 75.285856094361932, 32.547036808461044, 558.53370528239225, 411.64757661822392, 721.47569397618554, 630.5204725225035]
  expert_feature_expectations: [187.29273411501495, -0.33991527296518548, -27.368034486423948, 1.7234118251935986, 5.7433486984468711, 10.881823857939436, 2.7844346106536793, -182.8531925717038, -48.101440692343338, 56.112162232834905, -6.7937681333940434, 1.9843620252432637, -39.938900183211196, 10.066473443494822, -9.2372367956277497, 42.334060388393013]
  expert_mean_length: 1000
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 1139
  mode: proposed
  feature_scale: [0.10932700130098166, 0.079735327127427369, 0.29135782787454323, 0.017105879404392291, 0.058466408283891658, 0.032356625706839635, 0.0080922978401667522, 0.31370403187548457, 0.056547507812020205, 0.30722512144884456, 0.32027969414957419, 0.059551721656602587, 0.095940553987443736, 0.061189870070594711, 0.02072795821982433, 0.030509482636974342]

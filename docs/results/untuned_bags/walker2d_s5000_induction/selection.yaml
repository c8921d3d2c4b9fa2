# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 0
expression: 1.752*rootz + 1.673*rootx_vel + 0.08345*foot_left_joint_vel + 4.36*rootz*rootx_vel + 0.2442*rootz*foot_left_joint_vel + 0.4917*rootx_vel*foot_left_joint_vel + 1.187*rootz*rootx_vel*foot_left_joint_vel - 0.3606*foot_left_joint - 1.05*rootz*foot_left_joint - 1.762*foot_left_joint*rootx_vel - 4.752*rootz*foot_left_joint*rootx_vel + 4.2*rootx_vel^2 - 6.137*foot_left_joint*rootx_vel^2 + 1.483*rootx_vel^2*foot_left_joint_vel + 3.447*rootz^2 + 0.6475*rootz^2*foot_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [3.1364419493493489, 18.251063381201355, 4.7728455980650519, 4.3904158593078071, 2.3178085203176626, 4.5887520883083059, 4.4805252099506658, 2.5176619834395577, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-3.1364419493493489, -18.251063381201355, -4.7728455980650519, -4.3904158593078071, -2.3178085203176626, -4.5887520883083059, -4.4805252099506658, -2.5176619834395577, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [3.1364419493493489, 18.251063381201355, 4.7728455980650519, 4.3904158593078071, 2.3178085203176626, 4.5887520883083059, 4.4805252099506658, 2.5176619834395577, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootz
    weight: 1.7522888728561137
    index: [0]
    power: [1]
  - expr: rootx_vel
    weight: 1.6733331471341066
    index: [8]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 0.083454115356660516
    index: [16]
    power: [1]
  - expr: rootz*rootx_vel
    weight: 4.3601490524964444
    index: [0, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 0.24415835957909404
    index: [0, 16]
    power: [1, 1]
  - expr: rootx_vel*foot_left_joint_vel
    weight: 0.49169736604597009
    index: [8, 16]
    power: [1, 1]
  - expr: rootz*rootx_vel*foot_left_joint_vel
    weight: 1.1873711333607302
    index: [0, 8, 16]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -0.36062401157949825
    index: [7]
    power: [1]
  - expr: rootz*foot_left_joint
    weight: -1.0504955231800321
    index: [0, 7]
    power: [1, 1]
  - expr: foot_left_joint*rootx_vel
    weight: -1.762214464092523
    index: [7, 8]
    power: [1, 1]
  - expr: rootz*foot_left_joint*rootx_vel
    weight: -4.7523365896381069
    index: [0, 7, 8]
    power: [1, 1, 1]
  - expr: rootx_vel^2
    weight: 4.2003602444446964
    index: [8]
    power: [2]
  - expr: foot_left_joint*rootx_vel^2
    weight: -6.137172623940427
    index: [7, 8]
    power: [1, 2]
  - expr: rootx_vel^2*foot_left_joint_vel
    weight: 1.4833968705958844
    index: [8, 16]
    power: [2, 1]
  - expr: rootz^2
    weight: 3.4468591602720604
    index: [0]
    power: [2]
  - expr: rootz^2*foot_left_joint_vel
    weight: 0.64754162167316309
    index: [0, 16]
    power: [2, 1]
selection:
  scores: [220.42248864615129, 293.42118840337764, 284.80052788638835, 310.72584013451433, 330.76597850641559, 361.60468984238946, 406.30432931877942, 195.809664701256, 248.18401605007438, 361.00368201193834, 362.33619013053521, 297.45917990251633, 360.70271802726751, 359.92354324825033, 231.36299354489512, 345.09631816409194]
  expert_feature_expectations: [405.52305582976504, 197.74518186662334, 86.752131541577484, 81.443146288279777, 34.5234558841411, 16.882256486655184, 6.9984049012980272, -199.52329782154686, -86.179911449127673, -52.061485586103757, -22.238350107182256, 44.577892904178114, -13.505119074269929, 4.1133957300724093, 165.37773617638328, 13.866474555642823]
  expert_mean_length: 1000
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 1139
  mode: proposed
  feature_scale: [0.11679201090889434, 0.10547807516868733, 0.40333111180789055, 0.04443949233216743, 0.13657454131674779, 0.074129831820937631, 0.028429578794199981, 0.31183053382219994, 0.11112275961710948, 0.057648198443717623, 0.023063287751901525, 0.030872644983163468, 0.016096275889722445, 0.019497604618838895, 0.059755906897643409, 0.052368862289219956]
  selection_frequency: [0.98999999999999999, 0.98999999999999999, 0.95999999999999996, 0.96999999999999997, 0.95999999999999996, 0.95999999999999996, 0.95999999999999996, 0.73999999999999999, 0.29999999999999999, 0.64000000000000001, 0.17000000000000001, 0.62, 0.29999999999999999, 0.48999999999999999, 0.17000000000000001, 0.17000000000000001]

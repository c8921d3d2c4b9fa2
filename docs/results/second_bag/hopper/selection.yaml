# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: hopper
revision: 0
expression: 9.4*rootz - 0.1641*foot_joint + 3.715*rootx_vel - 0.1925*rootz*foot_joint + 12.02*rootz*rootx_vel + 0.04092*foot_joint*rootx_vel + 0.1813*rootz*foot_joint*rootx_vel + 0.547*rootz_vel - 0.001246*foot_joint_vel + 0.5059*rootz_vel*foot_joint_vel + 0.775*foot_joint_vel^2 + 1.594*rootz_vel*foot_joint_vel^2
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.4000329162622549, 0.29903437538035033, 2.2492454831641306, 1.6276284683094695, 1.419277491392674, 7.7791433391176863, 7.8627863067353534, 7.7091910378834285, 10.565225714706209, 15, 15]
  low: [-2.4000329162622549, -0.29903437538035033, -2.2492454831641306, -1.6276284683094695, -1.419277491392674, -7.7791433391176863, -7.8627863067353534, -7.7091910378834285, -10.565225714706209, -15, -15]
  high: [2.4000329162622549, 0.29903437538035033, 2.2492454831641306, 1.6276284683094695, 1.419277491392674, 7.7791433391176863, 7.8627863067353534, 7.7091910378834285, 10.565225714706209, 15, 15]
terms:
  - expr: rootz
    weight: 9.40004541406174
    index: [0]
    power: [1]
  - expr: foot_joint
    weight: -0.16408698794696888
    index: [4]
    power: [1]
  - expr: rootx_vel
    weight: 3.7153827626071463
    index: [5]
    power: [1]
  - expr: rootz*foot_joint
    weight: -0.19246908443510768
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*rootx_vel
    weight: 12.024221651122344
    index: [0, 5]
    power: [1, 1]
  - expr: foot_joint*rootx_vel
    weight: 0.040918781979731804
    index: [4, 5]
    power: [1, 1]
  - expr: rootz*foot_joint*rootx_vel
    weight: 0.18125266548321195
    index: [0, 4, 5]
    power: [1, 1, 1]
  - expr: rootz_vel
    weight: 0.54695478324351343
    index: [6]
    power: [1]
  - expr: foot_joint_vel
    weight: -0.0012464300163930529
    index: [10]
    power: [1]
  - expr: rootz_vel*foot_joint_vel
    weight: 0.50589994641017832
    index: [6, 10]
    power: [1, 1]
  - expr: foot_joint_vel^2
    weight: 0.77501046016078357
    index: [10]
    power: [2]
  - expr: rootz_vel*foot_joint_vel^2
    weight: 1.5943498757813577
    index: [6, 10]
    power: [1, 2]
selection:
  scores: [1039.4796822605813, 1563.8555995735121, 804.23378394792201, 1487.9715034068859, 827.73419004219249, 1566.5366732368318, 1721.0842258377875, 140.47764367640605, 72.789017043608965, 807.7164773312586, 785.44244450979261, 1468.6635929064921]
  expert_feature_expectations: [487.91451563744255, 84.050672777457379, 268.15562697189353, 44.392014135377096, 150.23831520392503, 21.091153440860026, 11.131055716746069, -2.5530620343019881, 5.6239702415559236, -9.1794756230797123, 134.16808543935346, 8.5304875286350814]
  expert_mean_length: 871.27999999999997
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 363
  mode: proposed
  feature_scale: [0.067388132355391789, 0.40584515280278888, 0.080792316218624483, 0.2295067473575515, 0.047418674356351206, 0.12832758429407837, 0.072439986405697113, 0.1855984794281739, 0.39082756645485583, 0.082317272197454772, 0.13662875426060572, 0.048687336664904213]

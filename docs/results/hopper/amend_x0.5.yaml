# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (s - offset) / scale
task: hopper
revision: 13
expression: 4.098*rootz + 0.5187*rooty + 2.287*thigh_joint + 2.947*leg_joint - 0.6717*foot_joint + 1.054*rootx_vel + 0.4203*rootz_vel + 0.4457*rooty_vel - 0.2774*thigh_joint_vel + 0.589*leg_joint_vel - 0.7725*foot_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel]
normalizer:
  offset: [1.3434045197542721, -0.0096872113034621992, -0.46938793835646225, -0.049394076166443812, 0.13652152922266872, 2.3899227552234756, -0.020401847124240004, -0.00069835823630222773, -0.13440690422959872, -0.027061048885829157, 0.10087275307223526]
  scale: [0.15533180667891222, 0.040982793186505433, 0.16350157689638897, 0.075303042254594388, 0.57655295638752879, 0.5956471145881469, 1.469979923290136, 0.72718896142343314, 1.6464630464972569, 1.6845946858306604, 5.888193858186896]
terms:
  - expr: rootz
    weight: 4.0980702586546771
    index: [0]
    power: [1]
  - expr: rooty
    weight: 0.51865424524728987
    index: [1]
    power: [1]
  - expr: thigh_joint
    weight: 2.2867692545020302
    index: [2]
    power: [1]
  - expr: leg_joint
    weight: 2.9467139262918374
    index: [3]
    power: [1]
  - expr: foot_joint
    weight: -0.67168190148488638
    index: [4]
    power: [1]
  - expr: rootx_vel
    weight: 1.0536570381841126
    index: [5]
    power: [1]
  - expr: rootz_vel
    weight: 0.42030579423707204
    index: [6]
    power: [1]
  - expr: rooty_vel
    weight: 0.44570236823387765
    index: [7]
    power: [1]
  - expr: thigh_joint_vel
    weight: -0.27738301847153723
    index: [8]
    power: [1]
  - expr: leg_joint_vel
    weight: 0.58904613249451199
    index: [9]
    power: [1]
  - expr: foot_joint_vel
    weight: -0.77248190834225439
    index: [10]
    power: [1]

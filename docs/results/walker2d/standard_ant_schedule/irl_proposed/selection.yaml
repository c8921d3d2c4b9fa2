# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 0
expression: 3.965*rootx_vel + 0.324*rootz_vel - 0.1068*rooty_vel + 1.864*rootx_vel*rootz_vel - 0.0036*rootx_vel*rooty_vel + 2.63*rootz_vel*rooty_vel + 13.73*rootx_vel*rootz_vel*rooty_vel - 0.9716*foot_left_joint - 4.443*foot_left_joint*rootx_vel + 3.017*rootz - 0.08266*thigh_joint_vel + 0.2023*foot_left_joint_vel - 0.08705*rootz*thigh_joint_vel + 0.5046*rootz*foot_left_joint_vel - 0.4496*thigh_joint_vel*foot_left_joint_vel - 1.701*rootz*thigh_joint_vel*foot_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.5705825517786418, -14.661462963425928, -4.6993203106137695, -4.3983367329467793, -2.3711200265171053, -4.4895310040567953, -4.504233274964939, -2.5361687689973511, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.5705825517786418, 14.661462963425928, 4.6993203106137695, 4.3983367329467793, 2.3711200265171053, 4.4895310040567953, 4.504233274964939, 2.5361687689973511, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootx_vel
    weight: 3.9653644399439698
    index: [8]
    power: [1]
  - expr: rootz_vel
    weight: 0.3239670913133661
    index: [9]
    power: [1]
  - expr: rooty_vel
    weight: -0.10683175303456682
    index: [10]
    power: [1]
  - expr: rootx_vel*rootz_vel
    weight: 1.8644901914207335
    index: [8, 9]
    power: [1, 1]
  - expr: rootx_vel*rooty_vel
    weight: -0.0035998654982641203
    index: [8, 10]
    power: [1, 1]
  - expr: rootz_vel*rooty_vel
    weight: 2.6299909454932093
    index: [9, 10]
    power: [1, 1]
  - expr: rootx_vel*rootz_vel*rooty_vel
    weight: 13.734202677135793
    index: [8, 9, 10]
    power: [1, 1, 1]
  - expr: foot_left_joint
    weight: -0.97162523539559353
    index: [7]
    power: [1]
  - expr: foot_left_joint*rootx_vel
    weight: -4.4426188184075821
    index: [7, 8]
    power: [1, 1]
  - expr: rootz
    weight: 3.0170595485042764
    index: [0]
    power: [1]
  - expr: thigh_joint_vel
    weight: -0.082663374518645263
    index: [11]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 0.20226270778831393
    index: [16]
    power: [1]
  - expr: rootz*thigh_joint_vel
    weight: -0.087049753846911007
    index: [0, 11]
    power: [1, 1]
  - expr: rootz*foot_left_joint_vel
    weight: 0.50462402591500133
    index: [0, 16]
    power: [1, 1]
  - expr: thigh_joint_vel*foot_left_joint_vel
    weight: -0.44955028324704388
    index: [11, 16]
    power: [1, 1]
  - expr: rootz*thigh_joint_vel*foot_left_joint_vel
    weight: -1.7010791856463012
    index: [0, 11, 16]
    power: [1, 1, 1]
selection:
  scores: [549.75846383624025, 380.72404089418029, 218.57737989861093, 140.14239220743204, 10.226375084194368, 249.12906887115068, 676.01500959265263, 289.98850859585031, 657.55008571505732, 541.4799901254147, 145.01635476081347, 355.52770381391127, 97.03701975151742, 506.29036701775027, 484.22313443392608, 647.8125558139327]
  expert_feature_expectations: [185.2639257686441, -0.40905308774842586, -26.836868167648717, 1.7185008153050949, 5.794853604753567, 10.735086888415175, 2.7451735057482582, -181.28776197841256, -47.406749913868154, 472.19829624629983, -28.681518356007373, 79.955587365423668, -10.364194006433824, 38.756242913456205, -51.706816500501319, -24.349302481410852]
  expert_mean_length: 1000
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 1139
  mode: proposed
  feature_scale: [0.10932700130098166, 0.079735327127427369, 0.29135782787454323, 0.017105879404392291, 0.058466408283891658, 0.032356625706839635, 0.0080922978401667522, 0.31370403187548457, 0.056547507812020205, 0.15277054750666624, 0.30496702270816833, 0.40491395287289056, 0.12558377857092146, 0.16356814976757966, 0.15741500445040235, 0.063824614090176784]
  selection_frequency: [0.83999999999999997, 0.62, 0.58999999999999997, 0.39000000000000001, 0.38, 0.39000000000000001, 0.38, 0.65000000000000002, 0.58999999999999997, 0.68999999999999995, 0.25, 0.64000000000000001, 0.19, 0.26000000000000001, 0.25, 0.19]

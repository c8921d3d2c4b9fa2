# treward evaluate --reward runs/w2_second_bag_long_induction_trajectory/reward.yaml --policy runs/w2_second_bag_long_induction_trajectory/policy.bin --bag bags/walker2d_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 3.045*foot_joint + 238.1*rootx_vel + 1.403*leg_joint_vel + 22.74*foot_joint*rootx_vel - 43.13*foot_joint*leg_joint_vel + 29.25*rootx_vel*leg_joint_vel - 319.6*foot_joint*rootx_vel*leg_joint_vel - 3.065*rooty_vel - 55.82*foot_joint*rooty_vel - 1.822*rootx_vel*rooty_vel - 353*foot_joint*rootx_vel*rooty_vel - 24.18*foot_left_joint - 203.1*foot_left_joint*rootx_vel + 681.3*rootx_vel^2 - 739.2*foot_left_joint*rootx_vel^2 + 1384*rootx_vel^3 + 263.6*foot_left_joint^2 + 235*foot_joint^2 - 55.77*rootz*thigh_left_joint + 29.58*thigh_joint_vel^2 + 35.47*thigh_left_joint_vel^2 + 40.91*foot_left_joint_vel^2 + 2026*rootz^2*rooty + 14.87*foot_left_joint*thigh_left_joint_vel
reward_parameters: 24
config:
  protocol: paper
  episodes: 5
  seeds: 1
  seed_base: 3000000
  correlation_trajectories: 150
  wasserstein_states: 1000
  wasserstein_seed: 0
  max_episode_steps: 1000
  terminate_when_unhealthy: false
  actions: stochastic
learner:
  policy_file: runs/w2_second_bag_long_induction_trajectory/policy.bin
  pooled:
    episodes: 5
    return_mean: 1283.226857
    return_std: 825.8120757
    mean_x_velocity: 0.8831114627
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 1283.226857
        return_std: 825.8120757
        mean_x_velocity: 0.8831114627
        mean_length: 1000
        returns: [2803.245143, 376.9593811, 1262.936681, 761.172174, 1211.820904]
        x_velocities: [1.98336294, 0.2270194868, 0.8450202811, 0.5351947793, 0.8249598261]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/walker2d_expert.bin
  pooled:
    episodes: 5
    return_mean: 3922.563306
    return_std: 128.7411629
    mean_x_velocity: 2.934419496
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 3922.563306
        return_std: 128.7411629
        mean_x_velocity: 2.934419496
        mean_length: 1000
        returns: [3967.516169, 3977.583326, 3974.111679, 4025.25, 3668.355358]
        x_velocities: [2.970523203, 2.980584019, 2.977105562, 3.02824487, 2.715639827]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 150
  return_mean: 3757.97561
  return_std: 845.6412371
expert_reference: expert_demos
expert_return: 3757.97561
return_ratio: 0.3414675851
learned_return_gap: 84608.50944
correlation:
  pearson: 0.9700750125
  pearson_without_learner: 0.964008443
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 204214.37, 1000]
    - [expert_policy_rollouts, 4050.522506, 208496.0603, 1000]
    - [expert_policy_rollouts, 4010.569142, 206880.0519, 1000]
    - [expert_policy_rollouts, 4047.351904, 208139.1918, 1000]
    - [expert_policy_rollouts, 328.8863782, 82389.52683, 1000]
    - [expert_policy_rollouts, 3809.318722, 195713.3184, 1000]
    - [expert_policy_rollouts, 3953.900277, 200037.5611, 1000]
    - [expert_policy_rollouts, 4059.816216, 208441.9542, 1000]
    - [expert_policy_rollouts, 3920.216514, 200531.6776, 1000]
    - [expert_policy_rollouts, -2.757472406, 79133.32381, 1000]
    - [expert_policy_rollouts, 4013.680264, 207167.2831, 1000]
    - [expert_policy_rollouts, 3974.038183, 205817.7792, 1000]
    - [expert_policy_rollouts, 4011.498884, 205551.5715, 1000]
    - [expert_policy_rollouts, 3944.35213, 203563.4024, 1000]
    - [expert_policy_rollouts, 3895.089067, 198339.7131, 1000]
    - [expert_policy_rollouts, 3852.025176, 202669.2896, 1000]
    - [expert_policy_rollouts, 3985.930231, 206287.5526, 1000]
    - [expert_policy_rollouts, 3933.24386, 201461.573, 1000]
    - [expert_policy_rollouts, 3948.465411, 199251.6769, 1000]
    - [expert_policy_rollouts, 122.7382898, 73490.56433, 1000]
    - [expert_policy_rollouts, 3961.050537, 205014.6383, 1000]
    - [expert_policy_rollouts, 3967.605994, 206300.1792, 1000]
    - [expert_policy_rollouts, 4025.30083, 207309.2054, 1000]
    - [expert_policy_rollouts, 4038.710449, 211359.7271, 1000]
    - [expert_policy_rollouts, 3841.864613, 198272.7578, 1000]
    - [expert_policy_rollouts, 3983.674712, 205114.8703, 1000]
    - [expert_policy_rollouts, 3308.229192, 171921.9976, 1000]
    - [expert_policy_rollouts, 219.944023, 75883.20084, 1000]
    - [expert_policy_rollouts, 3982.719011, 206192.3825, 1000]
    - [expert_policy_rollouts, 3763.879409, 195418.4772, 1000]
    - [expert_policy_rollouts, 3990.146662, 205971.0409, 1000]
    - [expert_policy_rollouts, 90.78321268, 72525.89024, 1000]
    - [expert_policy_rollouts, 3975.686563, 202726.8138, 1000]
    - [expert_policy_rollouts, 3939.644988, 202947.5653, 1000]
    - [expert_policy_rollouts, 4021.606339, 207555.8837, 1000]
    - [expert_policy_rollouts, 3863.536949, 197752.6735, 1000]
    - [expert_policy_rollouts, 3887.758608, 200252.426, 1000]
    - [expert_policy_rollouts, 4052.26412, 209828.8611, 1000]
    - [expert_policy_rollouts, 3946.702148, 205521.2816, 1000]
    - [expert_policy_rollouts, 4035.719208, 210046.4958, 1000]
    - [expert_policy_rollouts, 4089.728085, 212274.8928, 1000]
    - [expert_policy_rollouts, 4035.218804, 206399.4676, 1000]
    - [expert_policy_rollouts, 4031.727799, 207169.5437, 1000]
    - [expert_policy_rollouts, 4036.115469, 208233.8993, 1000]
    - [expert_policy_rollouts, 3646.560069, 179723.4686, 1000]
    - [expert_policy_rollouts, 3977.885922, 206604.9318, 1000]
    - [expert_policy_rollouts, 4031.24677, 210125.011, 1000]
    - [expert_policy_rollouts, 3952.984449, 203472.2882, 1000]
    - [expert_policy_rollouts, 4007.579286, 209905.0154, 1000]
    - [expert_policy_rollouts, 3952.079269, 202585.3256, 1000]
    - [non_expert_demos, 637.7768632, 80024.74257, 1000]
    - [non_expert_demos, 1060.184176, 99766.88186, 1000]
    - [non_expert_demos, 1426.068846, 148607.0151, 1000]
    - [non_expert_demos, 874.5320589, 86294.78861, 1000]
    - [non_expert_demos, 706.3708035, 88796.74438, 1000]
    - [non_expert_demos, 944.2946878, 91140.81316, 1000]
    - [non_expert_demos, 767.8852687, 99068.20738, 1000]
    - [non_expert_demos, 754.2299345, 83381.04215, 1000]
    - [non_expert_demos, 695.3990971, 82598.7688, 1000]
    - [non_expert_demos, 1048.271995, 80751.96716, 1000]
    - [non_expert_demos, 791.9658636, 88891.54416, 1000]
    - [non_expert_demos, 1125.981199, 113172.5596, 1000]
    - [non_expert_demos, 921.024478, 86445.89955, 1000]
    - [non_expert_demos, 88.64664851, 40288.067, 1000]
    - [non_expert_demos, 629.640747, 89989.28362, 1000]
    - [non_expert_demos, 1214.335485, 78510.95609, 1000]
    - [non_expert_demos, 916.0769181, 55640.07789, 1000]
    - [non_expert_demos, 1353.088535, 79328.13045, 1000]
    - [non_expert_demos, 701.1241979, 93428.41821, 1000]
    - [non_expert_demos, 559.0304141, 170016.495, 1000]
    - [non_expert_demos, 583.2503592, 80764.26079, 1000]
    - [non_expert_demos, 502.1813656, 68598.65988, 1000]
    - [non_expert_demos, 1014.326157, 102977.5201, 1000]
    - [non_expert_demos, 1150.82898, 100519.9245, 1000]
    - [non_expert_demos, 911.0215211, 51408.6039, 1000]
    - [non_expert_demos, 908.1525391, 133221.7037, 1000]
    - [non_expert_demos, 565.3309964, 83974.42826, 1000]
    - [non_expert_demos, 793.051871, 90320.81633, 1000]
    - [non_expert_demos, 803.6180516, 88945.17635, 1000]
    - [non_expert_demos, 842.0524987, 89474.6025, 1000]
    - [non_expert_demos, 1070.653039, 95716.78712, 1000]
    - [non_expert_demos, 976.4475132, 100110.9784, 1000]
    - [non_expert_demos, 937.022553, 83445.16865, 1000]
    - [non_expert_demos, 867.5024764, 100314.1046, 1000]
    - [non_expert_demos, 735.3838048, 94453.6362, 1000]
    - [non_expert_demos, 1004.253359, 101500.1737, 1000]
    - [non_expert_demos, 1106.532552, 123327.7343, 1000]
    - [non_expert_demos, 530.5193767, 108556.4046, 1000]
    - [non_expert_demos, 940.4194778, 78727.93096, 1000]
    - [non_expert_demos, 607.9962089, 50524.87017, 1000]
    - [non_expert_demos, 1129.796698, 96904.78907, 1000]
    - [non_expert_demos, 1126.581694, 117189.7285, 1000]
    - [non_expert_demos, 1032.778957, 101272.7554, 1000]
    - [non_expert_demos, 944.6373431, 126377.2463, 1000]
    - [non_expert_demos, 1258.248055, 105960.2394, 1000]
    - [non_expert_demos, 500.116603, 75811.20649, 1000]
    - [non_expert_demos, 859.5357006, 55951.70336, 1000]
    - [non_expert_demos, 1118.664563, 101952.4448, 1000]
    - [non_expert_demos, 1087.439585, 109501.8243, 1000]
    - [non_expert_demos, 825.7445709, 108779.5032, 1000]
    - [learner_rollouts, 2453.711389, 146711.5424, 1000]
    - [learner_rollouts, 174.3447088, 75384.70933, 1000]
    - [learner_rollouts, 601.0497434, 88374.93407, 1000]
    - [learner_rollouts, 486.5784792, 90939.43478, 1000]
    - [learner_rollouts, 2136.368924, 141723.4505, 1000]
    - [learner_rollouts, 163.0427622, 79843.12419, 1000]
    - [learner_rollouts, 563.5431996, 98345.21976, 1000]
    - [learner_rollouts, 3193.361265, 169772.7796, 1000]
    - [learner_rollouts, 3380.407353, 183745.8172, 1000]
    - [learner_rollouts, 594.4115601, 99444.34039, 1000]
    - [learner_rollouts, 226.3763265, 76612.85843, 1000]
    - [learner_rollouts, 2257.029462, 143323.0477, 1000]
    - [learner_rollouts, 2937.625424, 166606.9416, 1000]
    - [learner_rollouts, 3101.862303, 172833.2151, 1000]
    - [learner_rollouts, 174.0936239, 78422.27327, 1000]
    - [learner_rollouts, 229.3617251, 77272.73476, 1000]
    - [learner_rollouts, 204.3980814, 82018.30861, 1000]
    - [learner_rollouts, 303.5092393, 80918.69498, 1000]
    - [learner_rollouts, 3545.05871, 188257.5762, 1000]
    - [learner_rollouts, 1084.388822, 104970.8748, 1000]
    - [learner_rollouts, 413.6683599, 82709.06927, 1000]
    - [learner_rollouts, 736.4193065, 89990.46623, 1000]
    - [learner_rollouts, 422.1967329, 89104.92454, 1000]
    - [learner_rollouts, 270.8514166, 79067.61015, 1000]
    - [learner_rollouts, 463.2797969, 81521.01004, 1000]
    - [learner_rollouts, 2717.283279, 155821.1659, 1000]
    - [learner_rollouts, 385.5293017, 78820.39035, 1000]
    - [learner_rollouts, 3666.339708, 191962.5758, 1000]
    - [learner_rollouts, 840.3707216, 101269.7041, 1000]
    - [learner_rollouts, 1338.244714, 116054.9368, 1000]
    - [learner_rollouts, 298.0181323, 79890.84011, 1000]
    - [learner_rollouts, 3003.055005, 172166.0352, 1000]
    - [learner_rollouts, 1755.880138, 129116.0709, 1000]
    - [learner_rollouts, 714.0534703, 97990.1434, 1000]
    - [learner_rollouts, 880.9164034, 98128.91315, 1000]
    - [learner_rollouts, 2664.234981, 163832.9538, 1000]
    - [learner_rollouts, 3258.579025, 169681.3996, 1000]
    - [learner_rollouts, 345.573267, 78813.42612, 1000]
    - [learner_rollouts, 665.3581993, 93498.03493, 1000]
    - [learner_rollouts, 385.4714127, 85803.69725, 1000]
    - [learner_rollouts, 353.6226543, 84551.17038, 1000]
    - [learner_rollouts, 678.0777956, 91303.26941, 1000]
    - [learner_rollouts, 2435.283664, 156604.743, 1000]
    - [learner_rollouts, 497.9405341, 86421.30717, 1000]
    - [learner_rollouts, 252.2233295, 78858.79466, 1000]
    - [learner_rollouts, 952.1695709, 100659.3114, 1000]
    - [learner_rollouts, 571.3783583, 98473.58807, 1000]
    - [learner_rollouts, 416.7336844, 84934.31451, 1000]
    - [learner_rollouts, 2536.078877, 156198.7171, 1000]
    - [learner_rollouts, 2532.399973, 159958.2144, 1000]
wasserstein:
  w1: 0.9007796677
  w2: 0.9580535204
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 11.12568569

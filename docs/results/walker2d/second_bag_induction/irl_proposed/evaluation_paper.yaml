# treward evaluate --reward runs/w2_second_bag_induction/reward.yaml --policy runs/w2_second_bag_induction/policy.bin --bag bags/walker2d_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 4.212*foot_joint + 166.8*rootx_vel + 0.746*leg_joint_vel + 11.98*foot_joint*rootx_vel - 32.24*foot_joint*leg_joint_vel + 21.25*rootx_vel*leg_joint_vel - 215.8*foot_joint*rootx_vel*leg_joint_vel - 2.743*rooty_vel - 47.04*foot_joint*rooty_vel + 5.565*rootx_vel*rooty_vel - 261.5*foot_joint*rootx_vel*rooty_vel - 20.16*foot_left_joint - 147.7*foot_left_joint*rootx_vel + 469.7*rootx_vel^2 - 511.3*foot_left_joint*rootx_vel^2 + 951.1*rootx_vel^3 - 49.32*rootz*leg_joint^2
reward_parameters: 17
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
  policy_file: runs/w2_second_bag_induction/policy.bin
  pooled:
    episodes: 5
    return_mean: 498.5464955
    return_std: 106.9039463
    mean_x_velocity: 0.343745276
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 498.5464955
        return_std: 106.9039463
        mean_x_velocity: 0.343745276
        mean_length: 1000
        returns: [608.8968265, 467.3340193, 569.6163428, 541.0410171, 305.844272]
        x_velocities: [0.4420719916, 0.3405159677, 0.3492781606, 0.3973118819, 0.189548378]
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
return_ratio: 0.1326635793
correlation:
  pearson: 0.9771924423
  pearson_without_learner: 0.9907372187
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 92401.401, 1000]
    - [expert_policy_rollouts, 4050.522506, 95145.63297, 1000]
    - [expert_policy_rollouts, 4010.569142, 94108.19002, 1000]
    - [expert_policy_rollouts, 4047.351904, 95293.79233, 1000]
    - [expert_policy_rollouts, 328.8863782, 792.3882548, 1000]
    - [expert_policy_rollouts, 3809.318722, 87051.43484, 1000]
    - [expert_policy_rollouts, 3953.900277, 90203.73017, 1000]
    - [expert_policy_rollouts, 4059.816216, 95765.28067, 1000]
    - [expert_policy_rollouts, 3920.216514, 89668.25301, 1000]
    - [expert_policy_rollouts, -2.757472406, -1538.426681, 1000]
    - [expert_policy_rollouts, 4013.680264, 94378.70791, 1000]
    - [expert_policy_rollouts, 3974.038183, 93015.2642, 1000]
    - [expert_policy_rollouts, 4011.498884, 93712.03745, 1000]
    - [expert_policy_rollouts, 3944.35213, 91590.59563, 1000]
    - [expert_policy_rollouts, 3895.089067, 87222.63186, 1000]
    - [expert_policy_rollouts, 3852.025176, 88720.62052, 1000]
    - [expert_policy_rollouts, 3985.930231, 93182.99747, 1000]
    - [expert_policy_rollouts, 3933.24386, 89467.89926, 1000]
    - [expert_policy_rollouts, 3948.465411, 90070.09345, 1000]
    - [expert_policy_rollouts, 122.7382898, 5054.812226, 1000]
    - [expert_policy_rollouts, 3961.050537, 92463.33418, 1000]
    - [expert_policy_rollouts, 3967.605994, 93200.18609, 1000]
    - [expert_policy_rollouts, 4025.30083, 94131.11394, 1000]
    - [expert_policy_rollouts, 4038.710449, 95933.6697, 1000]
    - [expert_policy_rollouts, 3841.864613, 88233.81138, 1000]
    - [expert_policy_rollouts, 3983.674712, 93071.0469, 1000]
    - [expert_policy_rollouts, 3308.229192, 69901.71659, 1000]
    - [expert_policy_rollouts, 219.944023, 6957.262055, 1000]
    - [expert_policy_rollouts, 3982.719011, 93455.6117, 1000]
    - [expert_policy_rollouts, 3763.879409, 84983.53345, 1000]
    - [expert_policy_rollouts, 3990.146662, 92933.12313, 1000]
    - [expert_policy_rollouts, 90.78321268, 5820.457969, 1000]
    - [expert_policy_rollouts, 3975.686563, 91996.23449, 1000]
    - [expert_policy_rollouts, 3939.644988, 91226.63611, 1000]
    - [expert_policy_rollouts, 4021.606339, 94865.46489, 1000]
    - [expert_policy_rollouts, 3863.536949, 87063.27322, 1000]
    - [expert_policy_rollouts, 3887.758608, 89234.12675, 1000]
    - [expert_policy_rollouts, 4052.26412, 95550.1876, 1000]
    - [expert_policy_rollouts, 3946.702148, 92413.63228, 1000]
    - [expert_policy_rollouts, 4035.719208, 96008.57952, 1000]
    - [expert_policy_rollouts, 4089.728085, 96995.13397, 1000]
    - [expert_policy_rollouts, 4035.218804, 94447.95721, 1000]
    - [expert_policy_rollouts, 4031.727799, 94100.30394, 1000]
    - [expert_policy_rollouts, 4036.115469, 94950.92114, 1000]
    - [expert_policy_rollouts, 3646.560069, 75163.87045, 1000]
    - [expert_policy_rollouts, 3977.885922, 93322.3844, 1000]
    - [expert_policy_rollouts, 4031.24677, 95537.1188, 1000]
    - [expert_policy_rollouts, 3952.984449, 91806.89987, 1000]
    - [expert_policy_rollouts, 4007.579286, 95054.19927, 1000]
    - [expert_policy_rollouts, 3952.079269, 91607.65055, 1000]
    - [non_expert_demos, 637.7768632, 3548.287643, 1000]
    - [non_expert_demos, 1060.184176, 12559.7584, 1000]
    - [non_expert_demos, 1426.068846, 31809.94475, 1000]
    - [non_expert_demos, 874.5320589, 7833.582106, 1000]
    - [non_expert_demos, 706.3708035, 6339.776272, 1000]
    - [non_expert_demos, 944.2946878, 8556.981168, 1000]
    - [non_expert_demos, 767.8852687, 7849.44974, 1000]
    - [non_expert_demos, 754.2299345, 4434.886572, 1000]
    - [non_expert_demos, 695.3990971, 4968.744216, 1000]
    - [non_expert_demos, 1048.271995, 4805.354165, 1000]
    - [non_expert_demos, 791.9658636, 5925.045019, 1000]
    - [non_expert_demos, 1125.981199, 20656.68361, 1000]
    - [non_expert_demos, 921.024478, 6490.550648, 1000]
    - [non_expert_demos, 88.64664851, -8731.528344, 1000]
    - [non_expert_demos, 629.640747, 6187.180827, 1000]
    - [non_expert_demos, 1214.335485, 6120.955228, 1000]
    - [non_expert_demos, 916.0769181, -5776.721107, 1000]
    - [non_expert_demos, 1353.088535, 7724.844922, 1000]
    - [non_expert_demos, 701.1241979, 7144.388782, 1000]
    - [non_expert_demos, 559.0304141, 18132.23566, 1000]
    - [non_expert_demos, 583.2503592, 3447.916209, 1000]
    - [non_expert_demos, 502.1813656, -1259.1443, 1000]
    - [non_expert_demos, 1014.326157, 13675.28137, 1000]
    - [non_expert_demos, 1150.82898, 13068.47842, 1000]
    - [non_expert_demos, 911.0215211, -6000.355228, 1000]
    - [non_expert_demos, 908.1525391, 21658.98043, 1000]
    - [non_expert_demos, 565.3309964, 3530.79372, 1000]
    - [non_expert_demos, 793.051871, 7920.600888, 1000]
    - [non_expert_demos, 803.6180516, 6848.550478, 1000]
    - [non_expert_demos, 842.0524987, 6635.958394, 1000]
    - [non_expert_demos, 1070.653039, 10975.171, 1000]
    - [non_expert_demos, 976.4475132, 10731.91692, 1000]
    - [non_expert_demos, 937.022553, 5388.462026, 1000]
    - [non_expert_demos, 867.5024764, 13315.12178, 1000]
    - [non_expert_demos, 735.3838048, 8812.773899, 1000]
    - [non_expert_demos, 1004.253359, 10036.97024, 1000]
    - [non_expert_demos, 1106.532552, 18192.52229, 1000]
    - [non_expert_demos, 530.5193767, 7106.447297, 1000]
    - [non_expert_demos, 940.4194778, 4024.080225, 1000]
    - [non_expert_demos, 607.9962089, -5997.087298, 1000]
    - [non_expert_demos, 1129.796698, 12062.63044, 1000]
    - [non_expert_demos, 1126.581694, 19966.51976, 1000]
    - [non_expert_demos, 1032.778957, 12615.80494, 1000]
    - [non_expert_demos, 944.6373431, 16313.84427, 1000]
    - [non_expert_demos, 1258.248055, 16077.36899, 1000]
    - [non_expert_demos, 500.116603, 654.4686863, 1000]
    - [non_expert_demos, 859.5357006, -5945.261105, 1000]
    - [non_expert_demos, 1118.664563, 12430.16375, 1000]
    - [non_expert_demos, 1087.439585, 17782.18212, 1000]
    - [non_expert_demos, 825.7445709, 13638.81534, 1000]
    - [learner_rollouts, 256.5228942, 11695.80824, 1000]
    - [learner_rollouts, 622.0374418, 17157.09409, 1000]
    - [learner_rollouts, 308.4804154, 12215.86853, 1000]
    - [learner_rollouts, 259.349134, 11070.33763, 1000]
    - [learner_rollouts, 144.3608009, 9208.263523, 1000]
    - [learner_rollouts, 263.9752137, 10754.83183, 1000]
    - [learner_rollouts, 228.1195345, 10223.23633, 1000]
    - [learner_rollouts, 409.8660354, 13708.36437, 1000]
    - [learner_rollouts, 535.7507024, 15643.19459, 1000]
    - [learner_rollouts, 501.7170885, 17668.01072, 1000]
    - [learner_rollouts, 329.887606, 12941.1482, 1000]
    - [learner_rollouts, 560.3692964, 17608.58354, 1000]
    - [learner_rollouts, 491.2263215, 14699.53452, 1000]
    - [learner_rollouts, 416.1710956, 13318.44918, 1000]
    - [learner_rollouts, 214.0916212, 10885.59766, 1000]
    - [learner_rollouts, 278.0786096, 10804.57724, 1000]
    - [learner_rollouts, 652.172487, 19287.44094, 1000]
    - [learner_rollouts, 560.5102066, 16895.8739, 1000]
    - [learner_rollouts, 255.1084524, 10523.83038, 1000]
    - [learner_rollouts, 589.0797919, 20170.9012, 1000]
    - [learner_rollouts, 243.0839146, 10818.79893, 1000]
    - [learner_rollouts, 296.4005142, 12044.99175, 1000]
    - [learner_rollouts, 257.3243359, 11335.62253, 1000]
    - [learner_rollouts, 440.5894966, 13631.50705, 1000]
    - [learner_rollouts, 226.5613371, 9496.898693, 1000]
    - [learner_rollouts, 225.7205194, 9679.361905, 1000]
    - [learner_rollouts, 396.592644, 14509.77336, 1000]
    - [learner_rollouts, 396.737319, 13640.24629, 1000]
    - [learner_rollouts, 422.8435356, 14760.81647, 1000]
    - [learner_rollouts, 337.1044078, 10813.44293, 1000]
    - [learner_rollouts, 251.4655329, 10637.97366, 1000]
    - [learner_rollouts, 555.8801928, 16702.09366, 1000]
    - [learner_rollouts, 555.1281894, 17779.0555, 1000]
    - [learner_rollouts, 311.0988232, 11400.3917, 1000]
    - [learner_rollouts, 268.9164851, 10941.20715, 1000]
    - [learner_rollouts, 550.6014105, 16566.92295, 1000]
    - [learner_rollouts, 623.9665326, 20841.98082, 1000]
    - [learner_rollouts, 229.9316057, 10455.95217, 1000]
    - [learner_rollouts, 272.2446449, 10965.28354, 1000]
    - [learner_rollouts, 578.8192671, 19751.93562, 1000]
    - [learner_rollouts, 630.9643535, 17881.73996, 1000]
    - [learner_rollouts, 257.1416763, 10667.68938, 1000]
    - [learner_rollouts, 573.683601, 17167.48407, 1000]
    - [learner_rollouts, 363.7174136, 12712.76659, 1000]
    - [learner_rollouts, 251.1436463, 10540.75983, 1000]
    - [learner_rollouts, 272.9513348, 12190.45639, 1000]
    - [learner_rollouts, 438.016892, 14431.96144, 1000]
    - [learner_rollouts, 246.7167132, 10639.33587, 1000]
    - [learner_rollouts, 450.862624, 14962.98842, 1000]
    - [learner_rollouts, 209.4797226, 10052.39349, 1000]
wasserstein:
  w1: 1.037433314
  w2: 1.070272635
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 12.14468221

# treward evaluate --reward runs/w2_second_bag_induction_trajectory_ant_schedule/reward.yaml --policy runs/w2_second_bag_induction_trajectory_ant_schedule/policy.bin --bag bags/walker2d_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 5.324*foot_joint + 154.1*rootx_vel + 0.5937*leg_joint_vel + 15.34*foot_joint*rootx_vel - 20.13*foot_joint*leg_joint_vel + 14.07*rootx_vel*leg_joint_vel - 166.2*foot_joint*rootx_vel*leg_joint_vel - 3.503*rooty_vel - 37.28*foot_joint*rooty_vel - 0.6439*rootx_vel*rooty_vel - 217.5*foot_joint*rootx_vel*rooty_vel - 16.35*foot_left_joint - 134.8*foot_left_joint*rootx_vel + 439.4*rootx_vel^2 - 472.4*foot_left_joint*rootx_vel^2 + 886.8*rootx_vel^3 + 176.2*foot_left_joint^2 + 154.3*foot_joint^2 + 25.51*thigh_joint_vel^2 - 95.37*rootz*thigh_left_joint + 59.6*leg_joint*rooty_vel*foot_joint_vel + 24.52*foot_left_joint_vel^2 + 20.2*thigh_left_joint_vel^2 - 112.4*thigh_left_joint*rooty_vel*thigh_joint_vel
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
  policy_file: runs/w2_second_bag_induction_trajectory_ant_schedule/policy.bin
  pooled:
    episodes: 5
    return_mean: 1529.764884
    return_std: 582.0476596
    mean_x_velocity: 1.03969323
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 1529.764884
        return_std: 582.0476596
        mean_x_velocity: 1.03969323
        mean_length: 1000
        returns: [1850.025323, 1285.602935, 932.6162614, 1069.393811, 2511.186089]
        x_velocities: [1.286155359, 0.9415520039, 0.6156715279, 0.6774620121, 1.677625249]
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
return_ratio: 0.4070715306
learned_return_gap: 46315.17547
correlation:
  pearson: 0.9761422456
  pearson_without_learner: 0.9823949656
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 132265.5427, 1000]
    - [expert_policy_rollouts, 4050.522506, 135252.338, 1000]
    - [expert_policy_rollouts, 4010.569142, 133799.9515, 1000]
    - [expert_policy_rollouts, 4047.351904, 134768.2694, 1000]
    - [expert_policy_rollouts, 328.8863782, 55030.31992, 1000]
    - [expert_policy_rollouts, 3809.318722, 126150.6001, 1000]
    - [expert_policy_rollouts, 3953.900277, 129673.4534, 1000]
    - [expert_policy_rollouts, 4059.816216, 134941.5872, 1000]
    - [expert_policy_rollouts, 3920.216514, 129942.7393, 1000]
    - [expert_policy_rollouts, -2.757472406, 52245.53192, 1000]
    - [expert_policy_rollouts, 4013.680264, 134077.0298, 1000]
    - [expert_policy_rollouts, 3974.038183, 133194.7117, 1000]
    - [expert_policy_rollouts, 4011.498884, 133429.7759, 1000]
    - [expert_policy_rollouts, 3944.35213, 132040.6869, 1000]
    - [expert_policy_rollouts, 3895.089067, 129108.1106, 1000]
    - [expert_policy_rollouts, 3852.025176, 131312.81, 1000]
    - [expert_policy_rollouts, 3985.930231, 133456.4086, 1000]
    - [expert_policy_rollouts, 3933.24386, 130978.7859, 1000]
    - [expert_policy_rollouts, 3948.465411, 129006.5014, 1000]
    - [expert_policy_rollouts, 122.7382898, 50160.3004, 1000]
    - [expert_policy_rollouts, 3961.050537, 132756.797, 1000]
    - [expert_policy_rollouts, 3967.605994, 133879.9914, 1000]
    - [expert_policy_rollouts, 4025.30083, 134067.515, 1000]
    - [expert_policy_rollouts, 4038.710449, 136947.3787, 1000]
    - [expert_policy_rollouts, 3841.864613, 128266.9512, 1000]
    - [expert_policy_rollouts, 3983.674712, 132673.9464, 1000]
    - [expert_policy_rollouts, 3308.229192, 112128.046, 1000]
    - [expert_policy_rollouts, 219.944023, 51651.19661, 1000]
    - [expert_policy_rollouts, 3982.719011, 133531.5119, 1000]
    - [expert_policy_rollouts, 3763.879409, 126588.3711, 1000]
    - [expert_policy_rollouts, 3990.146662, 133595.8737, 1000]
    - [expert_policy_rollouts, 90.78321268, 49187.36272, 1000]
    - [expert_policy_rollouts, 3975.686563, 131503.113, 1000]
    - [expert_policy_rollouts, 3939.644988, 131825.0183, 1000]
    - [expert_policy_rollouts, 4021.606339, 134397.9558, 1000]
    - [expert_policy_rollouts, 3863.536949, 127919.5362, 1000]
    - [expert_policy_rollouts, 3887.758608, 129900.6512, 1000]
    - [expert_policy_rollouts, 4052.26412, 135759.6191, 1000]
    - [expert_policy_rollouts, 3946.702148, 133230.2026, 1000]
    - [expert_policy_rollouts, 4035.719208, 136026.7067, 1000]
    - [expert_policy_rollouts, 4089.728085, 137598.6061, 1000]
    - [expert_policy_rollouts, 4035.218804, 133714.9182, 1000]
    - [expert_policy_rollouts, 4031.727799, 134311.2532, 1000]
    - [expert_policy_rollouts, 4036.115469, 134936.5551, 1000]
    - [expert_policy_rollouts, 3646.560069, 116803.4821, 1000]
    - [expert_policy_rollouts, 3977.885922, 133555.8929, 1000]
    - [expert_policy_rollouts, 4031.24677, 135978.7804, 1000]
    - [expert_policy_rollouts, 3952.984449, 131703.0082, 1000]
    - [expert_policy_rollouts, 4007.579286, 135702.0514, 1000]
    - [expert_policy_rollouts, 3952.079269, 131162.6986, 1000]
    - [non_expert_demos, 637.7768632, 52630.88818, 1000]
    - [non_expert_demos, 1060.184176, 65896.02534, 1000]
    - [non_expert_demos, 1426.068846, 92671.19079, 1000]
    - [non_expert_demos, 874.5320589, 58290.61586, 1000]
    - [non_expert_demos, 706.3708035, 59393.5299, 1000]
    - [non_expert_demos, 944.2946878, 62256.94163, 1000]
    - [non_expert_demos, 767.8852687, 66458.79254, 1000]
    - [non_expert_demos, 754.2299345, 55958.42868, 1000]
    - [non_expert_demos, 695.3990971, 54715.70773, 1000]
    - [non_expert_demos, 1048.271995, 53630.41656, 1000]
    - [non_expert_demos, 791.9658636, 59534.77898, 1000]
    - [non_expert_demos, 1125.981199, 74836.53137, 1000]
    - [non_expert_demos, 921.024478, 57625.35322, 1000]
    - [non_expert_demos, 88.64664851, 31213.86557, 1000]
    - [non_expert_demos, 629.640747, 59286.56028, 1000]
    - [non_expert_demos, 1214.335485, 52555.97108, 1000]
    - [non_expert_demos, 916.0769181, 44295.70413, 1000]
    - [non_expert_demos, 1353.088535, 54931.26811, 1000]
    - [non_expert_demos, 701.1241979, 61225.83341, 1000]
    - [non_expert_demos, 559.0304141, 77077.09574, 1000]
    - [non_expert_demos, 583.2503592, 53106.64496, 1000]
    - [non_expert_demos, 502.1813656, 48844.44464, 1000]
    - [non_expert_demos, 1014.326157, 68585.57128, 1000]
    - [non_expert_demos, 1150.82898, 66400.78037, 1000]
    - [non_expert_demos, 911.0215211, 37776.09701, 1000]
    - [non_expert_demos, 908.1525391, 75412.24704, 1000]
    - [non_expert_demos, 565.3309964, 56213.02464, 1000]
    - [non_expert_demos, 793.051871, 59545.39204, 1000]
    - [non_expert_demos, 803.6180516, 58820.50673, 1000]
    - [non_expert_demos, 842.0524987, 58462.83463, 1000]
    - [non_expert_demos, 1070.653039, 63341.165, 1000]
    - [non_expert_demos, 976.4475132, 66176.59649, 1000]
    - [non_expert_demos, 937.022553, 57127.40998, 1000]
    - [non_expert_demos, 867.5024764, 66471.42772, 1000]
    - [non_expert_demos, 735.3838048, 62912.37033, 1000]
    - [non_expert_demos, 1004.253359, 63658.3323, 1000]
    - [non_expert_demos, 1106.532552, 77707.12324, 1000]
    - [non_expert_demos, 530.5193767, 58407.30534, 1000]
    - [non_expert_demos, 940.4194778, 55444.97251, 1000]
    - [non_expert_demos, 607.9962089, 38189.98611, 1000]
    - [non_expert_demos, 1129.796698, 64422.24962, 1000]
    - [non_expert_demos, 1126.581694, 77246.66322, 1000]
    - [non_expert_demos, 1032.778957, 67220.35436, 1000]
    - [non_expert_demos, 944.6373431, 77318.80286, 1000]
    - [non_expert_demos, 1258.248055, 68876.27111, 1000]
    - [non_expert_demos, 500.116603, 52960.91053, 1000]
    - [non_expert_demos, 859.5357006, 47405.13728, 1000]
    - [non_expert_demos, 1118.664563, 69252.01648, 1000]
    - [non_expert_demos, 1087.439585, 72679.91201, 1000]
    - [non_expert_demos, 825.7445709, 67124.71817, 1000]
    - [learner_rollouts, 1127.58628, 74863.61903, 1000]
    - [learner_rollouts, 1812.441486, 86714.99068, 1000]
    - [learner_rollouts, 2075.542048, 97465.53996, 1000]
    - [learner_rollouts, 1278.015138, 75786.60249, 1000]
    - [learner_rollouts, 1261.229931, 78237.0157, 1000]
    - [learner_rollouts, 736.8931459, 68471.2365, 1000]
    - [learner_rollouts, 2006.114726, 86636.72905, 1000]
    - [learner_rollouts, 897.2120805, 71624.09317, 1000]
    - [learner_rollouts, 1351.82422, 80036.98047, 1000]
    - [learner_rollouts, 812.9384687, 69559.02903, 1000]
    - [learner_rollouts, 1488.932741, 82019.95624, 1000]
    - [learner_rollouts, 2332.3934, 97005.09853, 1000]
    - [learner_rollouts, 666.7675549, 67757.00816, 1000]
    - [learner_rollouts, 2915.487046, 99086.52324, 1000]
    - [learner_rollouts, 1670.463776, 84524.69348, 1000]
    - [learner_rollouts, 1389.13003, 79866.76323, 1000]
    - [learner_rollouts, 1375.474476, 78436.79839, 1000]
    - [learner_rollouts, 1047.755293, 74481.1782, 1000]
    - [learner_rollouts, 2386.829111, 92306.67713, 1000]
    - [learner_rollouts, 1973.67536, 87913.70022, 1000]
    - [learner_rollouts, 647.8657718, 69003.01355, 1000]
    - [learner_rollouts, 2660.429189, 108915.9239, 1000]
    - [learner_rollouts, 1388.377668, 79149.59487, 1000]
    - [learner_rollouts, 1165.483666, 76439.9543, 1000]
    - [learner_rollouts, 897.0104406, 77290.4216, 1000]
    - [learner_rollouts, 804.9781506, 69937.82631, 1000]
    - [learner_rollouts, 1460.840075, 82776.36003, 1000]
    - [learner_rollouts, 1160.982163, 74861.05795, 1000]
    - [learner_rollouts, 1749.875238, 86519.46853, 1000]
    - [learner_rollouts, 980.0142466, 59658.97181, 1000]
    - [learner_rollouts, 1089.091842, 74812.64096, 1000]
    - [learner_rollouts, 1132.597401, 76097.43241, 1000]
    - [learner_rollouts, 1250.941839, 77083.12061, 1000]
    - [learner_rollouts, 826.9891976, 72495.15527, 1000]
    - [learner_rollouts, 642.8867266, 67066.14392, 1000]
    - [learner_rollouts, 978.1120822, 72428.51034, 1000]
    - [learner_rollouts, 1506.340776, 87421.45327, 1000]
    - [learner_rollouts, 875.3862055, 70325.96326, 1000]
    - [learner_rollouts, 1316.091897, 77556.277, 1000]
    - [learner_rollouts, 1343.50118, 81017.23572, 1000]
    - [learner_rollouts, 1325.127151, 77267.7925, 1000]
    - [learner_rollouts, 1424.034087, 80152.99654, 1000]
    - [learner_rollouts, 645.4566988, 66590.32141, 1000]
    - [learner_rollouts, 500.6834748, 64379.30087, 1000]
    - [learner_rollouts, 1636.655205, 84453.16288, 1000]
    - [learner_rollouts, 1108.067731, 76246.56296, 1000]
    - [learner_rollouts, 1515.695633, 80601.16936, 1000]
    - [learner_rollouts, 1755.941158, 89382.34842, 1000]
    - [learner_rollouts, 953.7961321, 70918.55862, 1000]
    - [learner_rollouts, 1810.097243, 84321.20179, 1000]
wasserstein:
  w1: 0.8852854091
  w2: 0.9208270773
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 11.41602689

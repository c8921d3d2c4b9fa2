# treward evaluate --reward runs/w2_second_bag_long_drop_unhealthy/reward.yaml --policy runs/w2_second_bag_long_drop_unhealthy/policy.bin --bag bags/walker2d_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
task_file: tasks/walker2d.yaml
ground_truth: true
reward_expression: 189.2*rootz + 238.3*rootx_vel + 5.467*foot_left_joint_vel + 436*rootz*rootx_vel + 14.93*rootz*foot_left_joint_vel + 36.32*rootx_vel*foot_left_joint_vel + 79.91*rootz*rootx_vel*foot_left_joint_vel + 663.6*rootx_vel^2 + 148.1*rootx_vel^2*foot_left_joint_vel + 1.708*foot_joint - 1.211*thigh_joint_vel - 0.4981*foot_joint_vel - 19.34*foot_joint*thigh_joint_vel - 27.28*foot_joint*foot_joint_vel + 0.9301*thigh_joint_vel*foot_joint_vel + 111.8*foot_joint*thigh_joint_vel*foot_joint_vel
reward_parameters: 16
config:
  protocol: gymnasium
  episodes: 10
  seeds: 3
  seed_base: 3000000
  correlation_trajectories: 150
  wasserstein_states: 1000
  wasserstein_seed: 0
  max_episode_steps: 1000
  terminate_when_unhealthy: true
  actions: deterministic
learner:
  policy_file: runs/w2_second_bag_long_drop_unhealthy/policy.bin
  pooled:
    episodes: 30
    return_mean: 2537.049016
    return_std: 1373.844728
    mean_x_velocity: 1.98104395
    mean_length: 770.7
  std_of_seed_means: 425.4361717
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2077.643583
        return_std: 1484.276449
        mean_x_velocity: 1.747512834
        mean_length: 654.6
        returns: [3135.277558, 269.5278551, 263.3047475, 3389.898284, 3444.156557, 260.4001625, 260.4684151, 3349.071759, 3126.101638, 3278.228855]
        x_velocities: [2.138464723, 0.9420176357, 0.8837763627, 2.39302024, 2.447312937, 0.9608469553, 0.9468358471, 2.352260525, 2.129275214, 2.281317899]
        lengths: [1000, 139, 140, 1000, 1000, 133, 134, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2430.293874
        return_std: 1427.56792
        mean_x_velocity: 1.918194714
        mean_length: 740.4
        returns: [260.2841946, 232.1038766, 3312.003471, 3320.760042, 3336.014671, 3517.810561, 3419.911301, 3317.105259, 3324.533801, 262.4115587]
        x_velocities: [0.9455127053, 0.775003809, 2.315191066, 2.323967378, 2.339201106, 2.521009421, 2.423189751, 2.320253015, 2.32769772, 0.8909211659]
        lengths: [134, 131, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 139]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3103.209591
        return_std: 937.1944623
        mean_x_velocity: 2.277424304
        mean_length: 917.1
        returns: [3240.40154, 3501.469852, 3238.472676, 3303.544526, 3277.337072, 3312.485156, 3926.635347, 354.441984, 3353.343168, 3523.964585]
        x_velocities: [2.24358233, 2.504711546, 2.24169958, 2.306742539, 2.280527634, 2.315593626, 2.933831398, 1.063912569, 2.356485515, 2.527156299]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 999, 172, 1000, 1000]
expert_demos:
  episodes: 140
  return_mean: 3966.982341
  return_std: 84.73846954
expert_reference: expert_demos
expert_return: 3966.982341
return_ratio: 0.639541293
learned_return_gap: 73996.88977
correlation:
  pearson: 0.9949536014
  pearson_without_learner: 0.9948847237
  trajectories: 150
  mix:
    expert_demos: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_demos, 4015.211292, 226931.6056, 1000]
    - [expert_demos, 4028.937345, 228614.9155, 1000]
    - [expert_demos, 3823.962645, 216475.2364, 1000]
    - [expert_demos, 4003.853537, 227198.6727, 1000]
    - [expert_demos, 3945.853528, 225070.6401, 1000]
    - [expert_demos, 4009.855825, 228147.3915, 1000]
    - [expert_demos, 3995.608798, 227358.7907, 1000]
    - [expert_demos, 4002.115111, 226870.03, 1000]
    - [expert_demos, 3964.238662, 225799.3243, 1000]
    - [expert_demos, 3779.241678, 215573.422, 1000]
    - [expert_demos, 4016.281232, 227427.0172, 1000]
    - [expert_demos, 4010.120352, 227212.7071, 1000]
    - [expert_demos, 3852.417361, 221499.224, 1000]
    - [expert_demos, 4006.620749, 226458.0706, 1000]
    - [expert_demos, 3981.791242, 226971.5306, 1000]
    - [expert_demos, 3691.271448, 210708.0613, 1000]
    - [expert_demos, 4098.777486, 230849.1068, 1000]
    - [expert_demos, 3910.265784, 222378.0736, 1000]
    - [expert_demos, 4025.788028, 228441.3261, 1000]
    - [expert_demos, 3942.592391, 223465.1654, 1000]
    - [expert_demos, 4011.098636, 227732.7939, 1000]
    - [expert_demos, 3958.928479, 224323.3881, 1000]
    - [expert_demos, 4004.273185, 227346.6937, 1000]
    - [expert_demos, 4013.913655, 227858.7822, 1000]
    - [expert_demos, 3977.661248, 226620.8099, 1000]
    - [expert_demos, 3971.186612, 225100.0395, 1000]
    - [expert_demos, 4068.836581, 230603.0527, 1000]
    - [expert_demos, 3834.946914, 220603.7796, 1000]
    - [expert_demos, 4012.361911, 227947.2295, 1000]
    - [expert_demos, 4048.568583, 229546.5498, 1000]
    - [expert_demos, 4122.52126, 233181.127, 1000]
    - [expert_demos, 3828.455333, 214703.8776, 1000]
    - [expert_demos, 3964.665819, 224396.6344, 1000]
    - [expert_demos, 3965.111547, 225014.8519, 1000]
    - [expert_demos, 3997.008845, 226743.7776, 1000]
    - [expert_demos, 4071.290628, 230664.4594, 1000]
    - [expert_demos, 4008.222116, 227032.1093, 1000]
    - [expert_demos, 4041.689763, 228083.6786, 1000]
    - [expert_demos, 3959.447837, 225822.3952, 1000]
    - [expert_demos, 3720.210078, 214166.2815, 1000]
    - [expert_demos, 4018.686021, 228144.1464, 1000]
    - [expert_demos, 4036.523945, 228849.2787, 1000]
    - [expert_demos, 3960.837918, 225101.5125, 1000]
    - [expert_demos, 3983.282702, 226342.2528, 1000]
    - [expert_demos, 3901.460992, 223113.3505, 1000]
    - [expert_demos, 3924.257903, 223073.2607, 1000]
    - [expert_demos, 3985.217196, 226393.5895, 1000]
    - [expert_demos, 4002.025639, 227069.1377, 1000]
    - [expert_demos, 4026.655094, 228694.0881, 1000]
    - [expert_demos, 3961.686537, 224720.5317, 1000]
    - [non_expert_demos, 637.7768632, 42744.60222, 1000]
    - [non_expert_demos, 1060.184176, 60701.54774, 1000]
    - [non_expert_demos, 1426.068846, 90998.25897, 1000]
    - [non_expert_demos, 874.5320589, 59013.70308, 1000]
    - [non_expert_demos, 706.3708035, 46131.06824, 1000]
    - [non_expert_demos, 944.2946878, 67396.73524, 1000]
    - [non_expert_demos, 767.8852687, 60784.03514, 1000]
    - [non_expert_demos, 754.2299345, 54966.9364, 1000]
    - [non_expert_demos, 695.3990971, 49392.078, 1000]
    - [non_expert_demos, 1048.271995, 75085.59313, 1000]
    - [non_expert_demos, 791.9658636, 51985.3121, 1000]
    - [non_expert_demos, 1125.981199, 75389.63164, 1000]
    - [non_expert_demos, 921.024478, 63525.16811, 1000]
    - [non_expert_demos, 88.64664851, 48754.24424, 1000]
    - [non_expert_demos, 629.640747, 38747.03328, 1000]
    - [non_expert_demos, 1214.335485, 88216.95009, 1000]
    - [non_expert_demos, 916.0769181, 90303.66227, 1000]
    - [non_expert_demos, 1353.088535, 101336.0367, 1000]
    - [non_expert_demos, 701.1241979, 52064.77854, 1000]
    - [non_expert_demos, 559.0304141, 82923.00419, 1000]
    - [non_expert_demos, 583.2503592, 46989.53014, 1000]
    - [non_expert_demos, 502.1813656, 56363.37751, 1000]
    - [non_expert_demos, 1014.326157, 61651.1368, 1000]
    - [non_expert_demos, 1150.82898, 70732.54987, 1000]
    - [non_expert_demos, 911.0215211, 90961.91372, 1000]
    - [non_expert_demos, 908.1525391, 73750.86414, 1000]
    - [non_expert_demos, 565.3309964, 40002.11683, 1000]
    - [non_expert_demos, 793.051871, 55947.40105, 1000]
    - [non_expert_demos, 803.6180516, 49929.91425, 1000]
    - [non_expert_demos, 842.0524987, 54380.45216, 1000]
    - [non_expert_demos, 1070.653039, 66508.16556, 1000]
    - [non_expert_demos, 976.4475132, 63987.90003, 1000]
    - [non_expert_demos, 937.022553, 65519.8642, 1000]
    - [non_expert_demos, 867.5024764, 64973.70945, 1000]
    - [non_expert_demos, 735.3838048, 51992.52342, 1000]
    - [non_expert_demos, 1004.253359, 68350.18741, 1000]
    - [non_expert_demos, 1106.532552, 70159.85551, 1000]
    - [non_expert_demos, 530.5193767, 60807.26879, 1000]
    - [non_expert_demos, 940.4194778, 76648.56726, 1000]
    - [non_expert_demos, 607.9962089, 74428.38841, 1000]
    - [non_expert_demos, 1129.796698, 65981.61235, 1000]
    - [non_expert_demos, 1126.581694, 82494.27185, 1000]
    - [non_expert_demos, 1032.778957, 63968.27286, 1000]
    - [non_expert_demos, 944.6373431, 73062.81177, 1000]
    - [non_expert_demos, 1258.248055, 73722.28748, 1000]
    - [non_expert_demos, 500.116603, 40736.84356, 1000]
    - [non_expert_demos, 859.5357006, 86738.67091, 1000]
    - [non_expert_demos, 1118.664563, 65649.7399, 1000]
    - [non_expert_demos, 1087.439585, 80955.95085, 1000]
    - [non_expert_demos, 825.7445709, 58491.9763, 1000]
    - [learner_rollouts, 270.7392018, 18320.66171, 134]
    - [learner_rollouts, 3413.259634, 199471.3942, 1000]
    - [learner_rollouts, 3539.122193, 206718.5922, 1000]
    - [learner_rollouts, 3671.141858, 212983.9202, 1000]
    - [learner_rollouts, 837.1822965, 50690.27984, 313]
    - [learner_rollouts, 3307.420847, 195675.0524, 1000]
    - [learner_rollouts, 3303.579721, 195571.0699, 1000]
    - [learner_rollouts, 3352.907634, 199921.73, 1000]
    - [learner_rollouts, 3285.88372, 197149.0324, 1000]
    - [learner_rollouts, 3447.146038, 202292.9273, 1000]
    - [learner_rollouts, 3131.104093, 187213.501, 1000]
    - [learner_rollouts, 3477.103469, 204757.2969, 1000]
    - [learner_rollouts, 3367.194812, 197788.0194, 1000]
    - [learner_rollouts, 272.2461349, 18454.18761, 134]
    - [learner_rollouts, 3496.706931, 204093.6486, 1000]
    - [learner_rollouts, 3267.221071, 194745.414, 1000]
    - [learner_rollouts, 3766.482889, 218196.7586, 1000]
    - [learner_rollouts, 3342.350024, 199103.6026, 1000]
    - [learner_rollouts, 3330.053704, 197061.431, 1000]
    - [learner_rollouts, 3090.524032, 184923.3511, 1000]
    - [learner_rollouts, 3049.58397, 184794.1914, 1000]
    - [learner_rollouts, 3382.196951, 199515.0431, 1000]
    - [learner_rollouts, 3272.607077, 192432.104, 1000]
    - [learner_rollouts, 1222.025982, 76536.41125, 430]
    - [learner_rollouts, 3402.060608, 199907.3965, 1000]
    - [learner_rollouts, 3523.498829, 206890.67, 1000]
    - [learner_rollouts, 3306.669582, 198382.3102, 1000]
    - [learner_rollouts, 3356.928495, 198384.6495, 1000]
    - [learner_rollouts, 3498.619829, 206056.2419, 1000]
    - [learner_rollouts, 3472.952547, 207245.8688, 1000]
    - [learner_rollouts, 3338.485008, 198669.6681, 1000]
    - [learner_rollouts, 3419.183074, 199967.5624, 1000]
    - [learner_rollouts, 231.929839, 17465.43492, 141]
    - [learner_rollouts, 277.1214437, 19068.49856, 141]
    - [learner_rollouts, 3449.195479, 205717.7727, 1000]
    - [learner_rollouts, 3305.554502, 198157.9655, 1000]
    - [learner_rollouts, 273.8433102, 18689.4321, 137]
    - [learner_rollouts, 3317.013445, 197328.3596, 1000]
    - [learner_rollouts, 3403.545708, 199283.7101, 1000]
    - [learner_rollouts, 3614.60957, 209881.2362, 1000]
    - [learner_rollouts, 3521.407989, 206225.8721, 1000]
    - [learner_rollouts, 3484.615517, 203116.7982, 1000]
    - [learner_rollouts, 3393.007252, 200176.6213, 1000]
    - [learner_rollouts, 250.4200175, 18072.99888, 140]
    - [learner_rollouts, 3283.213757, 195764.4711, 1000]
    - [learner_rollouts, 3326.694916, 197475.0288, 1000]
    - [learner_rollouts, 3341.528062, 199147.4012, 1000]
    - [learner_rollouts, 3277.972535, 199401.7264, 1000]
    - [learner_rollouts, 3235.684138, 191164.1309, 1000]
    - [learner_rollouts, 255.3698866, 17645.56786, 133]
wasserstein:
  w1: 0.7484591306
  w2: 0.8247062126
  states_per_set: 1000
  expert_states_available: 140000
  learner_states_available: 23121
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 8.111979766

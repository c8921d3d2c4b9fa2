# treward evaluate --reward runs/w2_second_bag_long_drop_unhealthy/reward.yaml --policy runs/w2_second_bag_long_drop_unhealthy/policy.bin --bag bags/walker2d_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
task_file: tasks/walker2d.yaml
ground_truth: true
reward_expression: 189.2*rootz + 238.3*rootx_vel + 5.467*foot_left_joint_vel + 436*rootz*rootx_vel + 14.93*rootz*foot_left_joint_vel + 36.32*rootx_vel*foot_left_joint_vel + 79.91*rootz*rootx_vel*foot_left_joint_vel + 663.6*rootx_vel^2 + 148.1*rootx_vel^2*foot_left_joint_vel + 1.708*foot_joint - 1.211*thigh_joint_vel - 0.4981*foot_joint_vel - 19.34*foot_joint*thigh_joint_vel - 27.28*foot_joint*foot_joint_vel + 0.9301*thigh_joint_vel*foot_joint_vel + 111.8*foot_joint*thigh_joint_vel*foot_joint_vel
reward_parameters: 16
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
  policy_file: runs/w2_second_bag_long_drop_unhealthy/policy.bin
  pooled:
    episodes: 5
    return_mean: 2821.566708
    return_std: 1111.519088
    mean_x_velocity: 1.988088208
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 2821.566708
        return_std: 1111.519088
        mean_x_velocity: 1.988088208
        mean_length: 1000
        returns: [616.8191013, 3645.852685, 3254.008124, 3277.726217, 3313.427412]
        x_velocities: [0.4367473322, 2.649162423, 2.257160288, 2.28081682, 2.316554179]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 140
  return_mean: 3966.982341
  return_std: 84.73846954
expert_reference: expert_demos
expert_return: 3966.982341
return_ratio: 0.7112627345
learned_return_gap: 55843.06724
correlation:
  pearson: 0.9948561801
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
    - [learner_rollouts, 3163.334449, 191476.8347, 1000]
    - [learner_rollouts, 3300.892941, 199309.3249, 1000]
    - [learner_rollouts, 3400.319721, 200356.5982, 1000]
    - [learner_rollouts, 3756.69677, 216947.102, 1000]
    - [learner_rollouts, 1196.622609, 84247.64983, 1000]
    - [learner_rollouts, 3247.254891, 193393.2158, 1000]
    - [learner_rollouts, 3328.577214, 196239.8806, 1000]
    - [learner_rollouts, 3457.569928, 203097.2453, 1000]
    - [learner_rollouts, 3449.166733, 202728.4551, 1000]
    - [learner_rollouts, 3254.824764, 194332.6423, 1000]
    - [learner_rollouts, 3056.510498, 186475.0859, 1000]
    - [learner_rollouts, 3177.600534, 188947.2091, 1000]
    - [learner_rollouts, 3487.566643, 200824.6897, 1000]
    - [learner_rollouts, 3458.366729, 202117.99, 1000]
    - [learner_rollouts, 3441.639788, 201863.2937, 1000]
    - [learner_rollouts, 3401.599083, 200086.1264, 1000]
    - [learner_rollouts, 3327.131925, 196423.4203, 1000]
    - [learner_rollouts, 3312.364496, 197573.0438, 1000]
    - [learner_rollouts, 3932.222241, 225131.698, 1000]
    - [learner_rollouts, 3115.610792, 187561.6374, 1000]
    - [learner_rollouts, 3173.475898, 188411.0489, 1000]
    - [learner_rollouts, 3328.305367, 197660.7925, 1000]
    - [learner_rollouts, 1544.632952, 91606.94359, 1000]
    - [learner_rollouts, 3162.944492, 190985.3093, 1000]
    - [learner_rollouts, 3586.746935, 207740.714, 1000]
    - [learner_rollouts, 3746.854783, 218312.1913, 1000]
    - [learner_rollouts, 3256.000571, 190498.0825, 1000]
    - [learner_rollouts, 658.5127229, 50040.3077, 1000]
    - [learner_rollouts, 648.5500421, 65332.24417, 1000]
    - [learner_rollouts, 3340.928844, 198329.8948, 1000]
    - [learner_rollouts, 3767.430779, 218184.5095, 1000]
    - [learner_rollouts, 3503.064417, 205373.3913, 1000]
    - [learner_rollouts, 1985.03737, 128956.9506, 1000]
    - [learner_rollouts, 451.4828594, 41723.74959, 1000]
    - [learner_rollouts, 3415.129747, 202241.9952, 1000]
    - [learner_rollouts, 3524.305068, 205327.7994, 1000]
    - [learner_rollouts, 587.0760028, 73287.24057, 1000]
    - [learner_rollouts, 3371.532309, 198557.1365, 1000]
    - [learner_rollouts, 3393.836177, 199387.9761, 1000]
    - [learner_rollouts, 3226.977256, 191672.3495, 1000]
    - [learner_rollouts, 481.4161312, 49436.48886, 1000]
    - [learner_rollouts, 477.834547, 56680.56336, 1000]
    - [learner_rollouts, 3054.592101, 184883.475, 1000]
    - [learner_rollouts, 3267.882481, 195394.9496, 1000]
    - [learner_rollouts, 395.8897173, 52609.89253, 1000]
    - [learner_rollouts, 3115.079846, 186090.3159, 1000]
    - [learner_rollouts, 3320.872822, 196632.0238, 1000]
    - [learner_rollouts, 3264.848433, 192596.2738, 1000]
    - [learner_rollouts, 3416.666977, 201981.4484, 1000]
    - [learner_rollouts, 3280.486575, 197493.3159, 1000]
wasserstein:
  w1: 0.8574987973
  w2: 0.9494142792
  states_per_set: 1000
  expert_states_available: 140000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 6.060056896

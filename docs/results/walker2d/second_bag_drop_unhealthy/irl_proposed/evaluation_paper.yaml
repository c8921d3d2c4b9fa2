# treward evaluate --reward runs/w2_second_bag_drop_unhealthy/reward.yaml --policy runs/w2_second_bag_drop_unhealthy/policy.bin --bag bags/walker2d_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
task_file: tasks/walker2d.yaml
ground_truth: true
reward_expression: 156.2*rootz + 176.3*rootx_vel + 4.611*foot_left_joint_vel + 322.6*rootz*rootx_vel + 12.73*rootz*foot_left_joint_vel + 28.28*rootx_vel*foot_left_joint_vel + 61.92*rootz*rootx_vel*foot_left_joint_vel + 475*rootx_vel^2 + 103.5*rootx_vel^2*foot_left_joint_vel + 3.93*foot_joint - 1.85*thigh_joint_vel - 0.9955*foot_joint_vel - 13.49*foot_joint*thigh_joint_vel - 18.91*foot_joint*foot_joint_vel + 4.872*thigh_joint_vel*foot_joint_vel + 71.81*foot_joint*thigh_joint_vel*foot_joint_vel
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
  policy_file: runs/w2_second_bag_drop_unhealthy/policy.bin
  pooled:
    episodes: 5
    return_mean: 1502.395396
    return_std: 1112.058901
    mean_x_velocity: 0.8028699562
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 1502.395396
        return_std: 1112.058901
        mean_x_velocity: 0.8028699562
        mean_length: 1000
        returns: [2689.15645, 233.7233615, 2274.598239, 77.69033987, 2236.808589]
        x_velocities: [1.692243483, 0.02527020931, 1.277896094, -0.2210143865, 1.239954382]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 140
  return_mean: 3966.982341
  return_std: 84.73846954
expert_reference: expert_demos
expert_return: 3966.982341
return_ratio: 0.3787250022
learned_return_gap: 83880.40494
correlation:
  pearson: 0.9875350016
  pearson_without_learner: 0.9935083092
  trajectories: 150
  mix:
    expert_demos: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_demos, 4015.211292, 175780.3114, 1000]
    - [expert_demos, 4028.937345, 177086.4426, 1000]
    - [expert_demos, 3823.962645, 168100.3973, 1000]
    - [expert_demos, 4003.853537, 176003.0093, 1000]
    - [expert_demos, 3945.853528, 174535.4295, 1000]
    - [expert_demos, 4009.855825, 176761.3904, 1000]
    - [expert_demos, 3995.608798, 176175.1129, 1000]
    - [expert_demos, 4002.115111, 175835.6147, 1000]
    - [expert_demos, 3964.238662, 175102.6125, 1000]
    - [expert_demos, 3779.241678, 167372.5922, 1000]
    - [expert_demos, 4016.281232, 176175.4062, 1000]
    - [expert_demos, 4010.120352, 176024.6012, 1000]
    - [expert_demos, 3852.417361, 171934.8929, 1000]
    - [expert_demos, 4006.620749, 175400.9631, 1000]
    - [expert_demos, 3981.791242, 175921.0208, 1000]
    - [expert_demos, 3691.271448, 163942.5641, 1000]
    - [expert_demos, 4098.777486, 178614.9473, 1000]
    - [expert_demos, 3910.265784, 172491.6105, 1000]
    - [expert_demos, 4025.788028, 176986.5606, 1000]
    - [expert_demos, 3942.592391, 173277.4475, 1000]
    - [expert_demos, 4011.098636, 176443.4081, 1000]
    - [expert_demos, 3958.928479, 173924.9083, 1000]
    - [expert_demos, 4004.273185, 176187.6329, 1000]
    - [expert_demos, 4013.913655, 176511.0052, 1000]
    - [expert_demos, 3977.661248, 175644.7828, 1000]
    - [expert_demos, 3971.186612, 174458.5493, 1000]
    - [expert_demos, 4068.836581, 178540.944, 1000]
    - [expert_demos, 3834.946914, 171299.6609, 1000]
    - [expert_demos, 4012.361911, 176604.2527, 1000]
    - [expert_demos, 4048.568583, 177790.3869, 1000]
    - [expert_demos, 4122.52126, 180446.1518, 1000]
    - [expert_demos, 3828.455333, 166706.2299, 1000]
    - [expert_demos, 3964.665819, 173949.938, 1000]
    - [expert_demos, 3965.111547, 174395.56, 1000]
    - [expert_demos, 3997.008845, 175737.4442, 1000]
    - [expert_demos, 4071.290628, 178594.9255, 1000]
    - [expert_demos, 4008.222116, 175901.5163, 1000]
    - [expert_demos, 4041.689763, 176657.8963, 1000]
    - [expert_demos, 3959.447837, 174959.7588, 1000]
    - [expert_demos, 3720.210078, 166444.4001, 1000]
    - [expert_demos, 4018.686021, 176781.1408, 1000]
    - [expert_demos, 4036.523945, 177250.514, 1000]
    - [expert_demos, 3960.837918, 174501.3205, 1000]
    - [expert_demos, 3983.282702, 175417.0797, 1000]
    - [expert_demos, 3901.460992, 173060.8364, 1000]
    - [expert_demos, 3924.257903, 172987.4367, 1000]
    - [expert_demos, 3985.217196, 175473.0608, 1000]
    - [expert_demos, 4002.025639, 175916.0944, 1000]
    - [expert_demos, 4026.655094, 177161.1391, 1000]
    - [expert_demos, 3961.686537, 174174.8, 1000]
    - [non_expert_demos, 637.7768632, 33880.71562, 1000]
    - [non_expert_demos, 1060.184176, 47660.06295, 1000]
    - [non_expert_demos, 1426.068846, 70886.62948, 1000]
    - [non_expert_demos, 874.5320589, 47109.12032, 1000]
    - [non_expert_demos, 706.3708035, 36556.64282, 1000]
    - [non_expert_demos, 944.2946878, 53946.22982, 1000]
    - [non_expert_demos, 767.8852687, 48519.13333, 1000]
    - [non_expert_demos, 754.2299345, 43872.32263, 1000]
    - [non_expert_demos, 695.3990971, 39422.12225, 1000]
    - [non_expert_demos, 1048.271995, 60975.99325, 1000]
    - [non_expert_demos, 791.9658636, 41326.44629, 1000]
    - [non_expert_demos, 1125.981199, 59136.97488, 1000]
    - [non_expert_demos, 921.024478, 51078.03851, 1000]
    - [non_expert_demos, 88.64664851, 41289.14499, 1000]
    - [non_expert_demos, 629.640747, 30304.08047, 1000]
    - [non_expert_demos, 1214.335485, 71605.98422, 1000]
    - [non_expert_demos, 916.0769181, 75446.86851, 1000]
    - [non_expert_demos, 1353.088535, 82448.95717, 1000]
    - [non_expert_demos, 701.1241979, 41463.65231, 1000]
    - [non_expert_demos, 559.0304141, 65472.53805, 1000]
    - [non_expert_demos, 583.2503592, 37670.50814, 1000]
    - [non_expert_demos, 502.1813656, 46343.3013, 1000]
    - [non_expert_demos, 1014.326157, 48417.22599, 1000]
    - [non_expert_demos, 1150.82898, 55761.19509, 1000]
    - [non_expert_demos, 911.0215211, 76018.78925, 1000]
    - [non_expert_demos, 908.1525391, 57791.18533, 1000]
    - [non_expert_demos, 565.3309964, 31612.11473, 1000]
    - [non_expert_demos, 793.051871, 44337.88892, 1000]
    - [non_expert_demos, 803.6180516, 39545.17713, 1000]
    - [non_expert_demos, 842.0524987, 43255.44051, 1000]
    - [non_expert_demos, 1070.653039, 52932.05025, 1000]
    - [non_expert_demos, 976.4475132, 50961.14821, 1000]
    - [non_expert_demos, 937.022553, 52914.93084, 1000]
    - [non_expert_demos, 867.5024764, 51531.33461, 1000]
    - [non_expert_demos, 735.3838048, 41201.05181, 1000]
    - [non_expert_demos, 1004.253359, 54346.91084, 1000]
    - [non_expert_demos, 1106.532552, 54789.08946, 1000]
    - [non_expert_demos, 530.5193767, 48387.41929, 1000]
    - [non_expert_demos, 940.4194778, 62450.47798, 1000]
    - [non_expert_demos, 607.9962089, 62399.65048, 1000]
    - [non_expert_demos, 1129.796698, 52050.61473, 1000]
    - [non_expert_demos, 1126.581694, 65054.17334, 1000]
    - [non_expert_demos, 1032.778957, 50414.60457, 1000]
    - [non_expert_demos, 944.6373431, 57366.32881, 1000]
    - [non_expert_demos, 1258.248055, 57965.43216, 1000]
    - [non_expert_demos, 500.116603, 32746.12296, 1000]
    - [non_expert_demos, 859.5357006, 72631.12801, 1000]
    - [non_expert_demos, 1118.664563, 51577.96293, 1000]
    - [non_expert_demos, 1087.439585, 64087.93059, 1000]
    - [non_expert_demos, 825.7445709, 45794.52628, 1000]
    - [learner_rollouts, 1449.243798, 88786.95314, 1000]
    - [learner_rollouts, 2274.76588, 119832.4472, 1000]
    - [learner_rollouts, 2703.007464, 134473.219, 1000]
    - [learner_rollouts, 2131.266465, 115184.2474, 1000]
    - [learner_rollouts, 2365.791848, 123627.7825, 1000]
    - [learner_rollouts, 1610.453937, 100382.375, 1000]
    - [learner_rollouts, 422.7658303, 52093.00136, 1000]
    - [learner_rollouts, 1605.062582, 92890.6037, 1000]
    - [learner_rollouts, 1754.241225, 103916.2955, 1000]
    - [learner_rollouts, 1789.898321, 104567.2059, 1000]
    - [learner_rollouts, 1181.651342, 73292.44744, 1000]
    - [learner_rollouts, 2457.053035, 124726.0071, 1000]
    - [learner_rollouts, 786.9777015, 58673.52216, 1000]
    - [learner_rollouts, 1298.173002, 91674.06643, 1000]
    - [learner_rollouts, 1631.942902, 91399.13898, 1000]
    - [learner_rollouts, 933.094105, 60155.48631, 1000]
    - [learner_rollouts, 290.4522419, 44065.50595, 1000]
    - [learner_rollouts, 314.9321293, 42809.86729, 1000]
    - [learner_rollouts, 2147.871448, 117543.6294, 1000]
    - [learner_rollouts, 689.0340718, 47262.6492, 1000]
    - [learner_rollouts, 602.1522953, 46521.43213, 1000]
    - [learner_rollouts, 2699.047493, 134232.9293, 1000]
    - [learner_rollouts, 1757.517772, 104100.9647, 1000]
    - [learner_rollouts, 2045.040582, 108230.5964, 1000]
    - [learner_rollouts, 2250.62348, 118750.5868, 1000]
    - [learner_rollouts, 2570.084509, 127797.3751, 1000]
    - [learner_rollouts, 356.0343701, 36685.14987, 1000]
    - [learner_rollouts, 2482.628853, 125900.6349, 1000]
    - [learner_rollouts, 1964.877724, 110818.8909, 1000]
    - [learner_rollouts, 1696.801981, 102979.254, 1000]
    - [learner_rollouts, 1919.267295, 107004.011, 1000]
    - [learner_rollouts, 1825.361555, 106321.7767, 1000]
    - [learner_rollouts, 699.4315893, 59559.72376, 1000]
    - [learner_rollouts, 1418.836945, 85344.26136, 1000]
    - [learner_rollouts, 1679.705334, 96877.89936, 1000]
    - [learner_rollouts, 427.5912526, 39316.68275, 1000]
    - [learner_rollouts, 2266.034154, 120841.3074, 1000]
    - [learner_rollouts, 1698.838482, 104369.7476, 1000]
    - [learner_rollouts, 422.0154127, 47610.08741, 1000]
    - [learner_rollouts, 1453.225692, 95456.03191, 1000]
    - [learner_rollouts, 1182.230997, 70921.65758, 1000]
    - [learner_rollouts, 2397.961495, 123802.2062, 1000]
    - [learner_rollouts, 2535.753397, 126665.6237, 1000]
    - [learner_rollouts, 661.6015735, 68786.19594, 1000]
    - [learner_rollouts, 1986.054988, 106100.8533, 1000]
    - [learner_rollouts, 1957.357134, 110082.4666, 1000]
    - [learner_rollouts, 160.9885614, 39355.22369, 1000]
    - [learner_rollouts, 2626.766091, 130728.8178, 1000]
    - [learner_rollouts, 1189.401473, 75570.30781, 1000]
    - [learner_rollouts, 1866.692112, 103614.4224, 1000]
wasserstein:
  w1: 0.8087872933
  w2: 0.8606229763
  states_per_set: 1000
  expert_states_available: 140000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 6.28124115

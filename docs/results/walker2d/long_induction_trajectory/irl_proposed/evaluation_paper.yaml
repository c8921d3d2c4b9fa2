# treward evaluate --reward runs/w2_long_induction_trajectory_seed0/reward.yaml --policy runs/w2_long_induction_trajectory_seed0/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 217.8*rootx_vel + 4.784*rootz_vel - 3.511*rooty_vel + 63.81*rootx_vel*rootz_vel + 0.3694*rootx_vel*rooty_vel + 124.8*rootz_vel*rooty_vel + 694.7*rootx_vel*rootz_vel*rooty_vel - 9.942*foot_left_joint - 181.6*foot_left_joint*rootx_vel + 152.5*rootz - 3.033*thigh_joint_vel + 7.399*foot_left_joint_vel - 4.899*rootz*thigh_joint_vel + 21.47*rootz*foot_left_joint_vel - 27.57*thigh_joint_vel*foot_left_joint_vel - 77.37*rootz*thigh_joint_vel*foot_left_joint_vel + 187.2*foot_left_joint^2 + 161.8*foot_joint^2 + 1207*rootz^2*rooty + 50.96*foot_joint*foot_left_joint*foot_left_joint_vel + 503.1*rootz_vel^2 + 6534*rooty*rootx_vel^2 - 15.51*foot_left_joint*foot_left_joint_vel - 180*thigh_left_joint*rooty_vel*thigh_joint_vel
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
  policy_file: runs/w2_long_induction_trajectory_seed0/policy.bin
  pooled:
    episodes: 5
    return_mean: 2342.335881
    return_std: 981.477551
    mean_x_velocity: 1.49934606
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 2342.335881
        return_std: 981.477551
        mean_x_velocity: 1.49934606
        mean_length: 1000
        returns: [2618.839586, 3079.399442, 424.854386, 2558.169959, 3030.416029]
        x_velocities: [1.621782975, 2.082270343, 0.1980950329, 1.561302662, 2.033279289]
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
  return_mean: 3757.410198
  return_std: 795.5161356
expert_reference: expert_demos
expert_return: 3757.410198
return_ratio: 0.6233910478
learned_return_gap: 38078.39981
correlation:
  pearson: 0.9636595752
  pearson_without_learner: 0.9632010823
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 187447.7555, 1000]
    - [expert_policy_rollouts, 4050.522506, 188337.3818, 1000]
    - [expert_policy_rollouts, 4010.569142, 189395.2567, 1000]
    - [expert_policy_rollouts, 4047.351904, 188740.701, 1000]
    - [expert_policy_rollouts, 328.8863782, 74408.93865, 1000]
    - [expert_policy_rollouts, 3809.318722, 185908.7991, 1000]
    - [expert_policy_rollouts, 3953.900277, 186489.375, 1000]
    - [expert_policy_rollouts, 4059.816216, 189351.7455, 1000]
    - [expert_policy_rollouts, 3920.216514, 186015.1993, 1000]
    - [expert_policy_rollouts, -2.757472406, 65219.50873, 1000]
    - [expert_policy_rollouts, 4013.680264, 189509.5997, 1000]
    - [expert_policy_rollouts, 3974.038183, 187619.5771, 1000]
    - [expert_policy_rollouts, 4011.498884, 187961.1797, 1000]
    - [expert_policy_rollouts, 3944.35213, 187287.9164, 1000]
    - [expert_policy_rollouts, 3895.089067, 182792.1742, 1000]
    - [expert_policy_rollouts, 3852.025176, 187081.2576, 1000]
    - [expert_policy_rollouts, 3985.930231, 188883.9456, 1000]
    - [expert_policy_rollouts, 3933.24386, 184697.2455, 1000]
    - [expert_policy_rollouts, 3948.465411, 185782.986, 1000]
    - [expert_policy_rollouts, 122.7382898, 61771.45044, 1000]
    - [expert_policy_rollouts, 3961.050537, 188657.6337, 1000]
    - [expert_policy_rollouts, 3967.605994, 188843.163, 1000]
    - [expert_policy_rollouts, 4025.30083, 189546.7803, 1000]
    - [expert_policy_rollouts, 4038.710449, 190644.0925, 1000]
    - [expert_policy_rollouts, 3841.864613, 185483.1481, 1000]
    - [expert_policy_rollouts, 3983.674712, 188791.8201, 1000]
    - [expert_policy_rollouts, 3308.229192, 164825.0473, 1000]
    - [expert_policy_rollouts, 219.944023, 67599.20071, 1000]
    - [expert_policy_rollouts, 3982.719011, 188314.1896, 1000]
    - [expert_policy_rollouts, 3763.879409, 184492.2275, 1000]
    - [expert_policy_rollouts, 3990.146662, 188530.2153, 1000]
    - [expert_policy_rollouts, 90.78321268, 63413.19078, 1000]
    - [expert_policy_rollouts, 3975.686563, 187349.8169, 1000]
    - [expert_policy_rollouts, 3939.644988, 187907.549, 1000]
    - [expert_policy_rollouts, 4021.606339, 188803.755, 1000]
    - [expert_policy_rollouts, 3863.536949, 186319.292, 1000]
    - [expert_policy_rollouts, 3887.758608, 186554.6352, 1000]
    - [expert_policy_rollouts, 4052.26412, 189597.6598, 1000]
    - [expert_policy_rollouts, 3946.702148, 188914.4052, 1000]
    - [expert_policy_rollouts, 4035.719208, 189727.2336, 1000]
    - [expert_policy_rollouts, 4089.728085, 190962.2212, 1000]
    - [expert_policy_rollouts, 4035.218804, 188801.1975, 1000]
    - [expert_policy_rollouts, 4031.727799, 188961.4874, 1000]
    - [expert_policy_rollouts, 4036.115469, 189096.1826, 1000]
    - [expert_policy_rollouts, 3646.560069, 177746.1315, 1000]
    - [expert_policy_rollouts, 3977.885922, 188913.7595, 1000]
    - [expert_policy_rollouts, 4031.24677, 189436.2837, 1000]
    - [expert_policy_rollouts, 3952.984449, 188450.308, 1000]
    - [expert_policy_rollouts, 4007.579286, 190044.5758, 1000]
    - [expert_policy_rollouts, 3952.079269, 187179.4917, 1000]
    - [non_expert_demos, 1120.359104, 97319.05943, 1000]
    - [non_expert_demos, 278.0873761, 68572.85154, 1000]
    - [non_expert_demos, 943.4826739, 144645.1393, 1000]
    - [non_expert_demos, 1664.709049, 123448.6918, 1000]
    - [non_expert_demos, 904.8202862, 86765.19142, 1000]
    - [non_expert_demos, 703.5976451, 81655.13772, 1000]
    - [non_expert_demos, 57.64397279, 48048.33918, 1000]
    - [non_expert_demos, 1178.809541, 102473.7839, 1000]
    - [non_expert_demos, 983.7467352, 153688.8954, 1000]
    - [non_expert_demos, 159.695959, 66843.42635, 1000]
    - [non_expert_demos, 854.2715026, 92182.39207, 1000]
    - [non_expert_demos, 1263.081185, 145933.9748, 1000]
    - [non_expert_demos, 790.5053699, 87164.52455, 1000]
    - [non_expert_demos, 864.2927702, 81282.80127, 1000]
    - [non_expert_demos, 680.0138701, 77837.6327, 1000]
    - [non_expert_demos, 1306.722745, 114056.1449, 1000]
    - [non_expert_demos, 831.3384096, 145630.2213, 1000]
    - [non_expert_demos, 1011.817843, 89713.21325, 1000]
    - [non_expert_demos, 976.5769086, 88013.57965, 1000]
    - [non_expert_demos, 1313.924461, 158962.6431, 1000]
    - [non_expert_demos, 950.5543833, 106997.279, 1000]
    - [non_expert_demos, 886.2406551, 95553.00862, 1000]
    - [non_expert_demos, 909.4759795, 110723.1457, 1000]
    - [non_expert_demos, 694.931311, 83324.66664, 1000]
    - [non_expert_demos, 1028.806988, 93199.66156, 1000]
    - [non_expert_demos, 1031.115207, 104521.7239, 1000]
    - [non_expert_demos, 875.0306982, 85589.622, 1000]
    - [non_expert_demos, 887.1259189, 93936.54907, 1000]
    - [non_expert_demos, 1163.803653, 135297.5364, 1000]
    - [non_expert_demos, 883.1051273, 86625.83562, 1000]
    - [non_expert_demos, 804.2867271, 85404.47874, 1000]
    - [non_expert_demos, 522.3901396, 82381.32652, 1000]
    - [non_expert_demos, 228.4655711, 71502.01575, 1000]
    - [non_expert_demos, 83.27403145, 67663.82457, 1000]
    - [non_expert_demos, 183.4977151, 65302.43524, 1000]
    - [non_expert_demos, 865.8041401, 88787.91237, 1000]
    - [non_expert_demos, 924.2214697, 84721.47981, 1000]
    - [non_expert_demos, 443.7344638, 78073.04609, 1000]
    - [non_expert_demos, 219.4157856, 68700.05756, 1000]
    - [non_expert_demos, 722.5765014, 83300.3339, 1000]
    - [non_expert_demos, 821.9534999, 127897.1237, 1000]
    - [non_expert_demos, 995.8941649, 85542.28441, 1000]
    - [non_expert_demos, 917.2041509, 92364.49269, 1000]
    - [non_expert_demos, 1038.934101, 90500.27997, 1000]
    - [non_expert_demos, 1173.567872, 94101.28099, 1000]
    - [non_expert_demos, 543.2635738, 80559.06168, 1000]
    - [non_expert_demos, 914.2767352, 91916.74701, 1000]
    - [non_expert_demos, 817.162339, 119926.0358, 1000]
    - [non_expert_demos, 1190.050936, 95146.42601, 1000]
    - [non_expert_demos, 761.1889444, 88780.40164, 1000]
    - [learner_rollouts, 2548.716437, 156692.2099, 1000]
    - [learner_rollouts, 2245.168647, 144731.903, 1000]
    - [learner_rollouts, 2830.964455, 158499.1761, 1000]
    - [learner_rollouts, 2251.463947, 146993.7941, 1000]
    - [learner_rollouts, 879.3300832, 120877.7852, 1000]
    - [learner_rollouts, 3017.493756, 165570.9483, 1000]
    - [learner_rollouts, 3070.575868, 166896.0216, 1000]
    - [learner_rollouts, 2977.107357, 162862.875, 1000]
    - [learner_rollouts, 2564.205868, 154337.7386, 1000]
    - [learner_rollouts, 2914.031563, 159664.6636, 1000]
    - [learner_rollouts, 2645.626682, 155662.5506, 1000]
    - [learner_rollouts, 2467.899311, 154257.3181, 1000]
    - [learner_rollouts, 2822.245514, 157087.154, 1000]
    - [learner_rollouts, 3127.255336, 168774.278, 1000]
    - [learner_rollouts, 2653.282428, 155353.331, 1000]
    - [learner_rollouts, 163.2457771, 74579.92672, 1000]
    - [learner_rollouts, 373.4433106, 74905.56383, 1000]
    - [learner_rollouts, 2585.728253, 156098.121, 1000]
    - [learner_rollouts, 3033.819356, 162866.0291, 1000]
    - [learner_rollouts, 2583.772899, 152490.0823, 1000]
    - [learner_rollouts, 2862.093393, 159740.8504, 1000]
    - [learner_rollouts, 2639.261687, 152667.3877, 1000]
    - [learner_rollouts, 2744.589622, 157132.9032, 1000]
    - [learner_rollouts, 3153.01945, 166135.9967, 1000]
    - [learner_rollouts, 2974.624545, 162294.1136, 1000]
    - [learner_rollouts, 2817.826765, 161093.5257, 1000]
    - [learner_rollouts, 2825.19082, 157811.4544, 1000]
    - [learner_rollouts, 2710.779168, 159576.7553, 1000]
    - [learner_rollouts, 2694.607184, 154626.3431, 1000]
    - [learner_rollouts, 3180.068064, 169362.6726, 1000]
    - [learner_rollouts, 1203.024672, 100384.1325, 1000]
    - [learner_rollouts, 2727.333525, 155700.8927, 1000]
    - [learner_rollouts, 2837.159194, 159278.5793, 1000]
    - [learner_rollouts, 574.8582307, 87196.97149, 1000]
    - [learner_rollouts, 2651.232077, 152687.0929, 1000]
    - [learner_rollouts, 2232.455108, 142155.6282, 1000]
    - [learner_rollouts, 3027.534839, 163520.4266, 1000]
    - [learner_rollouts, 2916.026525, 163500.2763, 1000]
    - [learner_rollouts, 2998.211892, 161774.01, 1000]
    - [learner_rollouts, 630.1914352, 113886.5557, 1000]
    - [learner_rollouts, 3193.420496, 165730.4202, 1000]
    - [learner_rollouts, 393.0885198, 84900.0861, 1000]
    - [learner_rollouts, 2760.760471, 156151.7281, 1000]
    - [learner_rollouts, 2606.421286, 160696.08, 1000]
    - [learner_rollouts, 2795.301111, 156778.1549, 1000]
    - [learner_rollouts, 2649.660337, 156202.3502, 1000]
    - [learner_rollouts, 2978.583901, 162462.4084, 1000]
    - [learner_rollouts, 3007.715764, 164169.1452, 1000]
    - [learner_rollouts, 3033.047917, 165413.1154, 1000]
    - [learner_rollouts, 3190.84966, 167111.521, 1000]
wasserstein:
  w1: 0.6896244229
  w2: 0.7928110627
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 10.7258148

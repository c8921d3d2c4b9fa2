# treward evaluate --reward runs/hc_induction_trajectory_seed0/reward.yaml --policy runs/hc_induction_trajectory_seed0/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
ground_truth: true
reward_expression: 53.79*rootx_vel - 1.769*rooty_vel + 0.6839*ffoot_vel - 19.34*rootx_vel*rooty_vel - 39.7*rootx_vel*ffoot_vel - 45.71*rooty_vel*ffoot_vel - 133.1*rootx_vel*rooty_vel*ffoot_vel - 2.967*ffoot + 29.77*ffoot*rootx_vel + 48.18*rootx_vel^2 + 36.53*ffoot*rootx_vel^2 + 135.9*rootx_vel^3 + 12.59*rootz*rooty^2 - 7.324*rooty^3 + 64.83*rooty^2*bfoot - 17.6*rooty*bfoot - 70.69*bthigh*fthigh*ffoot + 7.025*bshin*ffoot - 44.42*ffoot^2*bfoot_vel + 76.67*rooty*ffoot*bfoot_vel
reward_parameters: 20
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
  policy_file: runs/hc_induction_trajectory_seed0/policy.bin
  pooled:
    episodes: 5
    return_mean: 5718.921834
    return_std: 71.976576
    mean_x_velocity: 6.115161566
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 5718.921834
        return_std: 71.976576
        mean_x_velocity: 6.115161566
        mean_length: 1000
        returns: [5769.030478, 5594.545751, 5784.990216, 5764.998784, 5681.043942]
        x_velocities: [6.164791481, 5.992789418, 6.179621375, 6.160479486, 6.078126072]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/half_cheetah_expert.bin
  pooled:
    episodes: 5
    return_mean: 5260.102588
    return_std: 101.4110048
    mean_x_velocity: 5.664724872
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 5260.102588
        return_std: 101.4110048
        mean_x_velocity: 5.664724872
        mean_length: 1000
        returns: [5370.042553, 5143.602599, 5326.935645, 5328.654569, 5131.277573]
        x_velocities: [5.782355798, 5.547595691, 5.731279467, 5.728710643, 5.533682762]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 100
  return_mean: 5260.170677
  return_std: 68.52549585
expert_reference: expert_demos
expert_return: 5260.170677
return_ratio: 1.087212219
learned_return_gap: -11415.60911
correlation:
  pearson: 0.9897616947
  pearson_without_learner: 0.9995064944
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5158.480718, 35632.21397, 1000]
    - [expert_policy_rollouts, 5306.190186, 38926.53906, 1000]
    - [expert_policy_rollouts, 5278.266894, 38239.35567, 1000]
    - [expert_policy_rollouts, 5289.237166, 38483.08654, 1000]
    - [expert_policy_rollouts, 5317.234586, 39048.53912, 1000]
    - [expert_policy_rollouts, 5295.697117, 38769.29472, 1000]
    - [expert_policy_rollouts, 5280.064495, 38380.80443, 1000]
    - [expert_policy_rollouts, 5195.109626, 36829.3529, 1000]
    - [expert_policy_rollouts, 5286.812342, 38645.45437, 1000]
    - [expert_policy_rollouts, 5168.657179, 36230.05157, 1000]
    - [expert_policy_rollouts, 5225.300539, 36968.08419, 1000]
    - [expert_policy_rollouts, 5264.485501, 37850.03467, 1000]
    - [expert_policy_rollouts, 5314.265324, 39083.96543, 1000]
    - [expert_policy_rollouts, 5262.925005, 38479.99752, 1000]
    - [expert_policy_rollouts, 5243.367916, 37519.34169, 1000]
    - [expert_policy_rollouts, 5316.509326, 38930.7708, 1000]
    - [expert_policy_rollouts, 5313.257801, 39002.59609, 1000]
    - [expert_policy_rollouts, 5312.836186, 39265.8125, 1000]
    - [expert_policy_rollouts, 5296.165388, 38292.92121, 1000]
    - [expert_policy_rollouts, 5221.650454, 36760.947, 1000]
    - [expert_policy_rollouts, 5304.250631, 38860.21805, 1000]
    - [expert_policy_rollouts, 5336.449396, 39638.77162, 1000]
    - [expert_policy_rollouts, 5354.515982, 39746.98915, 1000]
    - [expert_policy_rollouts, 5252.57395, 37391.82783, 1000]
    - [expert_policy_rollouts, 5168.702374, 36534.40728, 1000]
    - [expert_policy_rollouts, 5190.24278, 36015.77665, 1000]
    - [expert_policy_rollouts, 5141.616356, 34883.65675, 1000]
    - [expert_policy_rollouts, 5247.755739, 37524.12624, 1000]
    - [expert_policy_rollouts, 5309.388735, 38804.47704, 1000]
    - [expert_policy_rollouts, 5077.423717, 34249.32856, 1000]
    - [expert_policy_rollouts, 5157.361586, 35782.95372, 1000]
    - [expert_policy_rollouts, 5283.078346, 38277.77919, 1000]
    - [expert_policy_rollouts, 5244.460619, 37388.4954, 1000]
    - [expert_policy_rollouts, 5291.260235, 38553.35425, 1000]
    - [expert_policy_rollouts, 5324.267012, 39738.76334, 1000]
    - [expert_policy_rollouts, 5251.785721, 37578.24031, 1000]
    - [expert_policy_rollouts, 5142.360501, 35525.04981, 1000]
    - [expert_policy_rollouts, 5312.519021, 39004.79022, 1000]
    - [expert_policy_rollouts, 5200.854437, 37183.90627, 1000]
    - [expert_policy_rollouts, 5230.06777, 37666.7285, 1000]
    - [expert_policy_rollouts, 5107.340802, 34758.74625, 1000]
    - [expert_policy_rollouts, 5261.05288, 38002.67446, 1000]
    - [expert_policy_rollouts, 5337.75069, 39581.71558, 1000]
    - [expert_policy_rollouts, 5243.775144, 37262.31857, 1000]
    - [expert_policy_rollouts, 5273.006623, 38067.85245, 1000]
    - [expert_policy_rollouts, 5313.206934, 39064.98765, 1000]
    - [expert_policy_rollouts, 5329.450493, 39586.37792, 1000]
    - [expert_policy_rollouts, 5283.946638, 38505.67419, 1000]
    - [expert_policy_rollouts, 5348.098479, 39881.4544, 1000]
    - [expert_policy_rollouts, 5249.163321, 37636.15424, 1000]
    - [non_expert_demos, 2174.461132, -4029.899596, 1000]
    - [non_expert_demos, 2238.504833, -3829.157608, 1000]
    - [non_expert_demos, 2381.159331, -2539.296767, 1000]
    - [non_expert_demos, 2290.359535, -3189.779611, 1000]
    - [non_expert_demos, 2030.073683, -5624.118251, 1000]
    - [non_expert_demos, 2463.701224, -1478.939727, 1000]
    - [non_expert_demos, 2285.122749, -3295.744362, 1000]
    - [non_expert_demos, 2283.553456, -3161.396851, 1000]
    - [non_expert_demos, 2126.655732, -4447.364277, 1000]
    - [non_expert_demos, 2286.56797, -3206.900282, 1000]
    - [non_expert_demos, 2312.804213, -2975.427864, 1000]
    - [non_expert_demos, 2064.029238, -5081.293142, 1000]
    - [non_expert_demos, 2453.879998, -1810.780554, 1000]
    - [non_expert_demos, 1957.985227, -6092.693496, 1000]
    - [non_expert_demos, 2253.091117, -3413.398661, 1000]
    - [non_expert_demos, 2369.583829, -2547.032609, 1000]
    - [non_expert_demos, 2397.543881, -2268.066234, 1000]
    - [non_expert_demos, 2465.650439, -1686.964506, 1000]
    - [non_expert_demos, 2194.465919, -3901.628576, 1000]
    - [non_expert_demos, 2262.963228, -3525.350696, 1000]
    - [learner_rollouts, 5804.701641, 51189.86489, 1000]
    - [learner_rollouts, 5767.088806, 50520.30052, 1000]
    - [learner_rollouts, 5733.669973, 49319.82031, 1000]
    - [learner_rollouts, 6050.204466, 57558.51545, 1000]
    - [learner_rollouts, 5753.105286, 50041.22091, 1000]
    - [learner_rollouts, 5581.41779, 45219.70701, 1000]
    - [learner_rollouts, 5822.015419, 52798.66349, 1000]
    - [learner_rollouts, 5660.77926, 47357.44625, 1000]
    - [learner_rollouts, 5672.802958, 47473.09578, 1000]
    - [learner_rollouts, 6041.473217, 57816.80871, 1000]
    - [learner_rollouts, 5782.83921, 50058.99154, 1000]
    - [learner_rollouts, 5831.834752, 51940.24047, 1000]
    - [learner_rollouts, 5969.898816, 55249.77158, 1000]
    - [learner_rollouts, 5593.954544, 46671.18195, 1000]
    - [learner_rollouts, 5812.133266, 51709.59637, 1000]
    - [learner_rollouts, 5880.199859, 53014.85841, 1000]
    - [learner_rollouts, 5768.847934, 49908.3155, 1000]
    - [learner_rollouts, 5830.85519, 52356.27612, 1000]
    - [learner_rollouts, 5776.983531, 50098.10042, 1000]
    - [learner_rollouts, 6087.249873, 58574.40675, 1000]
    - [learner_rollouts, 5757.088652, 50582.27998, 1000]
    - [learner_rollouts, 5709.950863, 49025.94837, 1000]
    - [learner_rollouts, 5844.330866, 52366.16341, 1000]
    - [learner_rollouts, 5723.029055, 49503.78844, 1000]
    - [learner_rollouts, 6001.015434, 56316.64641, 1000]
    - [learner_rollouts, 6016.432798, 56211.73233, 1000]
    - [learner_rollouts, 5676.985825, 48193.02156, 1000]
    - [learner_rollouts, 5825.875676, 51460.92, 1000]
    - [learner_rollouts, 5628.151243, 46620.7336, 1000]
    - [learner_rollouts, 5789.34166, 50609.93471, 1000]
    - [learner_rollouts, 5868.931515, 53898.44932, 1000]
    - [learner_rollouts, 5883.692049, 52849.31395, 1000]
    - [learner_rollouts, 5807.925678, 51763.17284, 1000]
    - [learner_rollouts, 5817.627092, 51746.53281, 1000]
    - [learner_rollouts, 6056.981517, 57386.83116, 1000]
    - [learner_rollouts, 5666.522942, 47138.58441, 1000]
    - [learner_rollouts, 5864.55371, 52425.94485, 1000]
    - [learner_rollouts, 5768.876737, 51017.09814, 1000]
    - [learner_rollouts, 5793.403986, 50885.50079, 1000]
    - [learner_rollouts, 5830.967377, 52077.80215, 1000]
    - [learner_rollouts, 5871.322756, 53339.19914, 1000]
    - [learner_rollouts, 5614.909707, 46573.71817, 1000]
    - [learner_rollouts, 5705.085447, 49148.21999, 1000]
    - [learner_rollouts, 5587.061012, 45340.74694, 1000]
    - [learner_rollouts, 5647.810636, 46728.8326, 1000]
    - [learner_rollouts, 5888.719249, 53628.58128, 1000]
    - [learner_rollouts, 5913.72444, 54153.03774, 1000]
    - [learner_rollouts, 6057.308958, 57478.11038, 1000]
    - [learner_rollouts, 5671.705826, 47055.25643, 1000]
    - [learner_rollouts, 5842.604696, 51593.85435, 1000]
    - [learner_rollouts, 5875.158303, 53488.24902, 1000]
    - [learner_rollouts, 5985.62028, 55329.2492, 1000]
    - [learner_rollouts, 5728.958943, 49432.70087, 1000]
    - [learner_rollouts, 5893.867691, 53404.67773, 1000]
    - [learner_rollouts, 5729.401368, 48434.15868, 1000]
    - [learner_rollouts, 5712.087547, 49086.70899, 1000]
    - [learner_rollouts, 5721.120142, 48635.24013, 1000]
    - [learner_rollouts, 5854.993506, 53151.43501, 1000]
    - [learner_rollouts, 5860.786731, 52221.69341, 1000]
    - [learner_rollouts, 5986.972378, 55362.49414, 1000]
    - [learner_rollouts, 6011.082606, 56793.12121, 1000]
    - [learner_rollouts, 5945.544116, 55042.3262, 1000]
    - [learner_rollouts, 5563.953688, 44978.84691, 1000]
    - [learner_rollouts, 6004.587606, 55885.59195, 1000]
    - [learner_rollouts, 5643.571659, 47047.05178, 1000]
    - [learner_rollouts, 5533.585979, 44818.69197, 1000]
    - [learner_rollouts, 5862.27446, 53217.86784, 1000]
    - [learner_rollouts, 5969.12699, 55123.62303, 1000]
    - [learner_rollouts, 5809.840296, 51228.57675, 1000]
    - [learner_rollouts, 5774.339563, 50815.14149, 1000]
    - [learner_rollouts, 5872.923219, 53140.51334, 1000]
    - [learner_rollouts, 5875.323731, 53310.28155, 1000]
    - [learner_rollouts, 5693.443407, 48139.42915, 1000]
    - [learner_rollouts, 5937.868135, 54583.92422, 1000]
    - [learner_rollouts, 6000.23134, 55928.55874, 1000]
    - [learner_rollouts, 5870.511003, 52698.93059, 1000]
    - [learner_rollouts, 5664.925952, 47562.50697, 1000]
    - [learner_rollouts, 5775.586428, 50604.37801, 1000]
    - [learner_rollouts, 5762.916486, 50339.96096, 1000]
    - [learner_rollouts, 5745.528939, 49509.29988, 1000]
wasserstein:
  w1: 0.6559988091
  w2: 0.6846454402
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 4.207060962

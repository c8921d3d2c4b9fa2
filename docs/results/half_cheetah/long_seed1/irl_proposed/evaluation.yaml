# treward evaluate --reward runs/hc_1m_s1/reward.yaml --policy runs/hc_1m_s1/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: 37.01*rootx_vel - 2.638*rooty_vel + 0.4932*ffoot_vel + 12.32*rootx_vel*rooty_vel - 34.45*rootx_vel*ffoot_vel - 5.515*rooty_vel*ffoot_vel - 105.1*rootx_vel*rooty_vel*ffoot_vel + 11.05*ffoot + 0.8668*ffoot*rootx_vel - 24.57*rootx_vel^2 - 35.21*ffoot*rootx_vel^2 - 26.49*rootx_vel^3
reward_parameters: 12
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
  policy_file: runs/hc_1m_s1/policy.bin
  pooled:
    episodes: 30
    return_mean: 5568.703333
    return_std: 28.39405421
    mean_x_velocity: 5.914768844
    mean_length: 1000
  std_of_seed_means: 10.63404936
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 5555.422956
        return_std: 20.5120673
        mean_x_velocity: 5.901627792
        mean_length: 1000
        returns: [5552.42505, 5530.540179, 5573.584713, 5529.920806, 5535.480425, 5541.75125, 5556.494715, 5594.752498, 5564.060016, 5575.219911]
        x_velocities: [5.900711589, 5.875604482, 5.920918153, 5.875719658, 5.87958414, 5.890255731, 5.904221531, 5.938051723, 5.910595032, 5.920615876]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 5581.454839
        return_std: 21.798751
        mean_x_velocity: 5.927622001
        mean_length: 1000
        returns: [5596.73848, 5570.621129, 5582.699642, 5571.194216, 5607.051896, 5591.557158, 5614.732948, 5567.185359, 5578.390987, 5534.376578]
        x_velocities: [5.94180223, 5.922208801, 5.934102613, 5.915098234, 5.954027271, 5.938081104, 5.958524736, 5.908364886, 5.921851142, 5.882158992]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 5569.232203
        return_std: 34.4018528
        mean_x_velocity: 5.915056738
        mean_length: 1000
        returns: [5624.630742, 5505.235047, 5580.005042, 5581.843961, 5581.455331, 5575.950237, 5528.084038, 5544.280252, 5559.334045, 5611.503333]
        x_velocities: [5.968087595, 5.850138965, 5.927941816, 5.9251807, 5.924559255, 5.921054909, 5.875755017, 5.89069868, 5.906746307, 5.960404138]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/half_cheetah_expert.bin
  pooled:
    episodes: 30
    return_mean: 5629.537137
    return_std: 59.39361442
    mean_x_velocity: 6.048646903
    mean_length: 1000
  std_of_seed_means: 18.0585163
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 5614.995675
        return_std: 41.6582678
        mean_x_velocity: 6.034413061
        mean_length: 1000
        returns: [5525.229296, 5619.599908, 5595.321421, 5650.578583, 5683.735326, 5650.64887, 5599.124933, 5612.449537, 5631.405568, 5581.86331]
        x_velocities: [5.945818046, 6.039975178, 6.012765326, 6.068775524, 6.107562718, 6.070899225, 6.016983118, 6.029829249, 6.050890004, 6.000632223]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 5654.989574
        return_std: 74.16423755
        mean_x_velocity: 6.07379103
        mean_length: 1000
        returns: [5566.805407, 5643.297886, 5780.204334, 5642.890566, 5626.833669, 5687.832264, 5673.430946, 5666.381786, 5513.246616, 5748.972265]
        x_velocities: [5.986119939, 6.062135919, 6.19938526, 6.063736029, 6.045492755, 6.103176581, 6.09053844, 6.087702402, 5.932484245, 6.167138726]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 5618.626162
        return_std: 48.66958867
        mean_x_velocity: 6.037736619
        mean_length: 1000
        returns: [5522.051489, 5552.056109, 5626.328784, 5606.592995, 5672.926476, 5622.836482, 5691.760933, 5607.555687, 5651.761366, 5632.391294]
        x_velocities: [5.940430522, 5.974909718, 6.044227568, 6.023823707, 6.089588587, 6.04196404, 6.110864989, 6.027662247, 6.072415654, 6.051479155]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 100
  return_mean: 5260.170677
  return_std: 68.52549585
expert_reference: expert_demos
expert_return: 5260.170677
return_ratio: 1.058654495
correlation:
  pearson: 0.9869049038
  pearson_without_learner: 0.9990433442
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5572.509254, 10913.36138, 1000]
    - [expert_policy_rollouts, 5603.55585, 10989.97618, 1000]
    - [expert_policy_rollouts, 5615.73155, 10852.44106, 1000]
    - [expert_policy_rollouts, 5688.668794, 10799.12192, 1000]
    - [expert_policy_rollouts, 5674.906686, 10831.45537, 1000]
    - [expert_policy_rollouts, 5649.042871, 10967.54626, 1000]
    - [expert_policy_rollouts, 5596.488165, 10903.11978, 1000]
    - [expert_policy_rollouts, 5618.567306, 10851.2789, 1000]
    - [expert_policy_rollouts, 5690.587908, 10802.49985, 1000]
    - [expert_policy_rollouts, 5555.719649, 11036.40626, 1000]
    - [expert_policy_rollouts, 5703.613406, 11018.80526, 1000]
    - [expert_policy_rollouts, 5633.32642, 11031.70624, 1000]
    - [expert_policy_rollouts, 5659.605438, 10963.31651, 1000]
    - [expert_policy_rollouts, 5644.981435, 11062.81382, 1000]
    - [expert_policy_rollouts, 5626.058809, 10883.09529, 1000]
    - [expert_policy_rollouts, 5691.251951, 11041.14528, 1000]
    - [expert_policy_rollouts, 5681.435872, 10966.72384, 1000]
    - [expert_policy_rollouts, 5680.333239, 11033.23046, 1000]
    - [expert_policy_rollouts, 5761.910667, 10896.63387, 1000]
    - [expert_policy_rollouts, 5702.406396, 10902.56826, 1000]
    - [expert_policy_rollouts, 5629.159518, 11031.09141, 1000]
    - [expert_policy_rollouts, 5723.496459, 10991.81709, 1000]
    - [expert_policy_rollouts, 5603.31583, 10852.71192, 1000]
    - [expert_policy_rollouts, 5532.936661, 10957.82204, 1000]
    - [expert_policy_rollouts, 5516.138742, 10911.56789, 1000]
    - [expert_policy_rollouts, 5694.287156, 10949.90274, 1000]
    - [expert_policy_rollouts, 5634.152632, 10909.61321, 1000]
    - [expert_policy_rollouts, 5515.677081, 10988.2135, 1000]
    - [expert_policy_rollouts, 5708.117253, 10938.98876, 1000]
    - [expert_policy_rollouts, 5580.780049, 10860.59092, 1000]
    - [expert_policy_rollouts, 5685.903693, 10965.51758, 1000]
    - [expert_policy_rollouts, 5574.64707, 10876.72993, 1000]
    - [expert_policy_rollouts, 5543.45572, 11006.62218, 1000]
    - [expert_policy_rollouts, 5578.974973, 10881.64722, 1000]
    - [expert_policy_rollouts, 5626.776364, 11106.70486, 1000]
    - [expert_policy_rollouts, 5625.22471, 11044.5362, 1000]
    - [expert_policy_rollouts, 5616.856896, 10749.91097, 1000]
    - [expert_policy_rollouts, 5683.569965, 11074.71709, 1000]
    - [expert_policy_rollouts, 5725.924319, 10925.80645, 1000]
    - [expert_policy_rollouts, 5670.723161, 10922.6049, 1000]
    - [expert_policy_rollouts, 5523.347018, 11028.78898, 1000]
    - [expert_policy_rollouts, 5566.910061, 10893.18762, 1000]
    - [expert_policy_rollouts, 5628.744568, 10796.23111, 1000]
    - [expert_policy_rollouts, 5586.876889, 10857.0158, 1000]
    - [expert_policy_rollouts, 5616.861505, 10924.69988, 1000]
    - [expert_policy_rollouts, 5741.801578, 11019.61905, 1000]
    - [expert_policy_rollouts, 5517.728682, 11097.47448, 1000]
    - [expert_policy_rollouts, 5637.443736, 11125.39016, 1000]
    - [expert_policy_rollouts, 5583.525, 11003.49717, 1000]
    - [expert_policy_rollouts, 5645.252666, 10811.7067, 1000]
    - [non_expert_demos, 2174.461132, -2259.872421, 1000]
    - [non_expert_demos, 2238.504833, -1935.40668, 1000]
    - [non_expert_demos, 2381.159331, -1038.914515, 1000]
    - [non_expert_demos, 2290.359535, -1624.587916, 1000]
    - [non_expert_demos, 2030.073683, -3148.853316, 1000]
    - [non_expert_demos, 2463.701224, -628.8810481, 1000]
    - [non_expert_demos, 2285.122749, -1636.552452, 1000]
    - [non_expert_demos, 2283.553456, -1734.317401, 1000]
    - [non_expert_demos, 2126.655732, -2631.084615, 1000]
    - [non_expert_demos, 2286.56797, -1753.398132, 1000]
    - [non_expert_demos, 2312.804213, -1557.34338, 1000]
    - [non_expert_demos, 2064.029238, -2828.636639, 1000]
    - [non_expert_demos, 2453.879998, -859.8441824, 1000]
    - [non_expert_demos, 1957.985227, -3377.94806, 1000]
    - [non_expert_demos, 2253.091117, -1606.895912, 1000]
    - [non_expert_demos, 2369.583829, -1203.138766, 1000]
    - [non_expert_demos, 2397.543881, -1109.105473, 1000]
    - [non_expert_demos, 2465.650439, -827.1697103, 1000]
    - [non_expert_demos, 2194.465919, -2429.245559, 1000]
    - [non_expert_demos, 2262.963228, -1675.219596, 1000]
    - [learner_rollouts, 5537.296328, 12195.34656, 1000]
    - [learner_rollouts, 5603.67681, 12237.6702, 1000]
    - [learner_rollouts, 5562.430968, 12374.11296, 1000]
    - [learner_rollouts, 5554.597365, 12182.27251, 1000]
    - [learner_rollouts, 5517.181028, 12287.8566, 1000]
    - [learner_rollouts, 5555.047524, 12242.69702, 1000]
    - [learner_rollouts, 5541.909321, 12219.2263, 1000]
    - [learner_rollouts, 5588.127897, 12317.90567, 1000]
    - [learner_rollouts, 5506.543421, 12270.07796, 1000]
    - [learner_rollouts, 5519.472232, 12154.12349, 1000]
    - [learner_rollouts, 5565.927029, 12287.4493, 1000]
    - [learner_rollouts, 5530.227349, 12194.13586, 1000]
    - [learner_rollouts, 5567.69275, 12280.1547, 1000]
    - [learner_rollouts, 5546.974029, 12281.83328, 1000]
    - [learner_rollouts, 5541.05455, 12173.37973, 1000]
    - [learner_rollouts, 5550.745463, 12275.91964, 1000]
    - [learner_rollouts, 5508.621413, 12187.30068, 1000]
    - [learner_rollouts, 5565.279059, 12256.31901, 1000]
    - [learner_rollouts, 5539.502702, 12200.32237, 1000]
    - [learner_rollouts, 5612.371817, 12401.55564, 1000]
    - [learner_rollouts, 5528.573316, 12180.41959, 1000]
    - [learner_rollouts, 5571.349907, 12219.61465, 1000]
    - [learner_rollouts, 5591.141006, 12376.12509, 1000]
    - [learner_rollouts, 5576.049334, 12271.00285, 1000]
    - [learner_rollouts, 5510.374923, 12123.87402, 1000]
    - [learner_rollouts, 5538.708081, 12226.73162, 1000]
    - [learner_rollouts, 5582.356458, 12290.1424, 1000]
    - [learner_rollouts, 5563.352435, 12385.14432, 1000]
    - [learner_rollouts, 5610.625466, 12213.75294, 1000]
    - [learner_rollouts, 5591.842179, 12378.54575, 1000]
    - [learner_rollouts, 5564.874524, 12311.03988, 1000]
    - [learner_rollouts, 5552.895409, 12273.97608, 1000]
    - [learner_rollouts, 5570.42246, 12276.05587, 1000]
    - [learner_rollouts, 5559.959288, 12329.91261, 1000]
    - [learner_rollouts, 5591.438271, 12299.74911, 1000]
    - [learner_rollouts, 5539.547569, 12302.02189, 1000]
    - [learner_rollouts, 5554.474169, 12218.22474, 1000]
    - [learner_rollouts, 5509.742495, 12294.5323, 1000]
    - [learner_rollouts, 5573.667211, 12237.32273, 1000]
    - [learner_rollouts, 5607.391607, 12370.51908, 1000]
    - [learner_rollouts, 5598.713439, 12308.45976, 1000]
    - [learner_rollouts, 5610.190718, 12372.41489, 1000]
    - [learner_rollouts, 5576.393271, 12361.11869, 1000]
    - [learner_rollouts, 5575.422262, 12297.64474, 1000]
    - [learner_rollouts, 5564.389624, 12261.30818, 1000]
    - [learner_rollouts, 5577.724618, 12228.62723, 1000]
    - [learner_rollouts, 5578.472156, 12372.78286, 1000]
    - [learner_rollouts, 5560.48035, 12322.13945, 1000]
    - [learner_rollouts, 5560.118073, 12355.03461, 1000]
    - [learner_rollouts, 5627.210241, 12342.66271, 1000]
    - [learner_rollouts, 5624.444841, 12312.77139, 1000]
    - [learner_rollouts, 5536.775938, 12264.56905, 1000]
    - [learner_rollouts, 5528.827211, 12256.52626, 1000]
    - [learner_rollouts, 5564.05373, 12353.48409, 1000]
    - [learner_rollouts, 5567.376101, 12253.76755, 1000]
    - [learner_rollouts, 5589.699381, 12341.45388, 1000]
    - [learner_rollouts, 5565.77188, 12308.86949, 1000]
    - [learner_rollouts, 5620.23207, 12436.23704, 1000]
    - [learner_rollouts, 5576.684754, 12367.77765, 1000]
    - [learner_rollouts, 5606.875742, 12335.89814, 1000]
    - [learner_rollouts, 5524.638001, 12269.07314, 1000]
    - [learner_rollouts, 5566.958859, 12226.44953, 1000]
    - [learner_rollouts, 5567.752449, 12245.09364, 1000]
    - [learner_rollouts, 5633.524949, 12353.8553, 1000]
    - [learner_rollouts, 5533.607474, 12262.56254, 1000]
    - [learner_rollouts, 5522.658736, 12182.95904, 1000]
    - [learner_rollouts, 5551.893996, 12266.01794, 1000]
    - [learner_rollouts, 5570.780818, 12370.24708, 1000]
    - [learner_rollouts, 5579.520722, 12344.5129, 1000]
    - [learner_rollouts, 5579.750926, 12343.71854, 1000]
    - [learner_rollouts, 5555.800298, 12308.71113, 1000]
    - [learner_rollouts, 5566.085614, 12309.03736, 1000]
    - [learner_rollouts, 5564.158745, 12143.59645, 1000]
    - [learner_rollouts, 5564.363853, 12356.77515, 1000]
    - [learner_rollouts, 5609.747279, 12383.92691, 1000]
    - [learner_rollouts, 5619.712229, 12354.09495, 1000]
    - [learner_rollouts, 5546.746702, 12245.76735, 1000]
    - [learner_rollouts, 5582.822616, 12410.96118, 1000]
    - [learner_rollouts, 5592.357145, 12354.82931, 1000]
    - [learner_rollouts, 5598.899111, 12364.00447, 1000]
wasserstein:
  w1: 0.6172060566
  w2: 0.6387060057
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 10.83604279

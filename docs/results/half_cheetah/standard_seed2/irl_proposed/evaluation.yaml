# treward evaluate --reward runs/hc_s2/reward.yaml --policy runs/hc_s2/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: 53.9*rootx_vel - 2.483*rooty_vel + 1.347*ffoot_vel - 7.706*rootx_vel*rooty_vel - 44.33*rootx_vel*ffoot_vel - 5.009*rooty_vel*ffoot_vel - 45*rootx_vel*rooty_vel*ffoot_vel + 1.704*ffoot + 4.989*ffoot*rootx_vel + 46.18*rootx_vel^2 - 25.77*ffoot*rootx_vel^2 + 131.3*rootx_vel^3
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
  policy_file: runs/hc_s2/policy.bin
  pooled:
    episodes: 30
    return_mean: 6275.344082
    return_std: 121.4697971
    mean_x_velocity: 6.719794302
    mean_length: 1000
  std_of_seed_means: 34.9333816
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 6250.293474
        return_std: 145.2336505
        mean_x_velocity: 6.692947227
        mean_length: 1000
        returns: [6202.505906, 6343.805475, 6114.996276, 6183.238154, 6203.101203, 6504.823856, 6478.74054, 6270.71376, 6179.899563, 6021.110011]
        x_velocities: [6.64449684, 6.790528748, 6.554927448, 6.625154149, 6.641840786, 6.959309195, 6.920630134, 6.714427556, 6.617872124, 6.460285286]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 6324.745692
        return_std: 102.4753519
        mean_x_velocity: 6.770767098
        mean_length: 1000
        returns: [6240.688804, 6477.218153, 6360.650233, 6290.997738, 6265.365581, 6186.814335, 6504.54854, 6371.613206, 6346.196944, 6203.363387]
        x_velocities: [6.684055856, 6.927794907, 6.800938037, 6.739067192, 6.708101228, 6.629419219, 6.956486884, 6.816696412, 6.794621589, 6.650489655]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 6250.993078
        return_std: 94.91944157
        mean_x_velocity: 6.695668581
        mean_length: 1000
        returns: [6384.463425, 6251.864394, 6385.007238, 6210.501986, 6169.105198, 6324.112088, 6270.94762, 6061.589942, 6265.706866, 6186.632021]
        x_velocities: [6.830047246, 6.695045164, 6.829986337, 6.65593853, 6.617720265, 6.773997888, 6.713454463, 6.499195258, 6.707242738, 6.634057918]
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
return_ratio: 1.192992484
correlation:
  pearson: 0.988346456
  pearson_without_learner: 0.9995793449
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5572.509254, 41590.78533, 1000]
    - [expert_policy_rollouts, 5603.55585, 42215.56313, 1000]
    - [expert_policy_rollouts, 5615.73155, 42258.33897, 1000]
    - [expert_policy_rollouts, 5688.668794, 43918.89222, 1000]
    - [expert_policy_rollouts, 5674.906686, 43473.56389, 1000]
    - [expert_policy_rollouts, 5649.042871, 43213.98428, 1000]
    - [expert_policy_rollouts, 5596.488165, 42347.1473, 1000]
    - [expert_policy_rollouts, 5618.567306, 42627.35924, 1000]
    - [expert_policy_rollouts, 5690.587908, 43979.73269, 1000]
    - [expert_policy_rollouts, 5555.719649, 41084.35917, 1000]
    - [expert_policy_rollouts, 5703.613406, 44428.81619, 1000]
    - [expert_policy_rollouts, 5633.32642, 42703.50093, 1000]
    - [expert_policy_rollouts, 5659.605438, 43295.62189, 1000]
    - [expert_policy_rollouts, 5644.981435, 42809.15058, 1000]
    - [expert_policy_rollouts, 5626.058809, 42309.96572, 1000]
    - [expert_policy_rollouts, 5691.251951, 43788.31017, 1000]
    - [expert_policy_rollouts, 5681.435872, 43681.68227, 1000]
    - [expert_policy_rollouts, 5680.333239, 43700.65661, 1000]
    - [expert_policy_rollouts, 5761.910667, 45673.32924, 1000]
    - [expert_policy_rollouts, 5702.406396, 44718.39109, 1000]
    - [expert_policy_rollouts, 5629.159518, 42514.2174, 1000]
    - [expert_policy_rollouts, 5723.496459, 44640.99229, 1000]
    - [expert_policy_rollouts, 5603.31583, 41943.55009, 1000]
    - [expert_policy_rollouts, 5532.936661, 40661.94528, 1000]
    - [expert_policy_rollouts, 5516.138742, 40572.28759, 1000]
    - [expert_policy_rollouts, 5694.287156, 44155.31442, 1000]
    - [expert_policy_rollouts, 5634.152632, 42545.81912, 1000]
    - [expert_policy_rollouts, 5515.677081, 40080.38564, 1000]
    - [expert_policy_rollouts, 5708.117253, 44278.23826, 1000]
    - [expert_policy_rollouts, 5580.780049, 41707.86044, 1000]
    - [expert_policy_rollouts, 5685.903693, 43724.72699, 1000]
    - [expert_policy_rollouts, 5574.64707, 41477.85061, 1000]
    - [expert_policy_rollouts, 5543.45572, 40566.12951, 1000]
    - [expert_policy_rollouts, 5578.974973, 41378.96063, 1000]
    - [expert_policy_rollouts, 5626.776364, 42702.1768, 1000]
    - [expert_policy_rollouts, 5625.22471, 42640.21111, 1000]
    - [expert_policy_rollouts, 5616.856896, 42513.88361, 1000]
    - [expert_policy_rollouts, 5683.569965, 43858.80664, 1000]
    - [expert_policy_rollouts, 5725.924319, 45002.21924, 1000]
    - [expert_policy_rollouts, 5670.723161, 43448.33305, 1000]
    - [expert_policy_rollouts, 5523.347018, 40356.20596, 1000]
    - [expert_policy_rollouts, 5566.910061, 41246.88792, 1000]
    - [expert_policy_rollouts, 5628.744568, 42883.16156, 1000]
    - [expert_policy_rollouts, 5586.876889, 41888.05346, 1000]
    - [expert_policy_rollouts, 5616.861505, 42385.42843, 1000]
    - [expert_policy_rollouts, 5741.801578, 45253.55388, 1000]
    - [expert_policy_rollouts, 5517.728682, 40132.75583, 1000]
    - [expert_policy_rollouts, 5637.443736, 42753.58397, 1000]
    - [expert_policy_rollouts, 5583.525, 41815.009, 1000]
    - [expert_policy_rollouts, 5645.252666, 43211.16969, 1000]
    - [non_expert_demos, 2174.461132, -3093.145411, 1000]
    - [non_expert_demos, 2238.504833, -2736.860382, 1000]
    - [non_expert_demos, 2381.159331, -1379.366234, 1000]
    - [non_expert_demos, 2290.359535, -2221.369488, 1000]
    - [non_expert_demos, 2030.073683, -4378.765724, 1000]
    - [non_expert_demos, 2463.701224, -677.062466, 1000]
    - [non_expert_demos, 2285.122749, -2276.547849, 1000]
    - [non_expert_demos, 2283.553456, -2245.322653, 1000]
    - [non_expert_demos, 2126.655732, -3524.67227, 1000]
    - [non_expert_demos, 2286.56797, -2172.741723, 1000]
    - [non_expert_demos, 2312.804213, -2009.105938, 1000]
    - [non_expert_demos, 2064.029238, -4102.734589, 1000]
    - [non_expert_demos, 2453.879998, -899.1106434, 1000]
    - [non_expert_demos, 1957.985227, -4963.51427, 1000]
    - [non_expert_demos, 2253.091117, -2436.288419, 1000]
    - [non_expert_demos, 2369.583829, -1470.486175, 1000]
    - [non_expert_demos, 2397.543881, -1334.356662, 1000]
    - [non_expert_demos, 2465.650439, -718.6670073, 1000]
    - [non_expert_demos, 2194.465919, -3069.571477, 1000]
    - [non_expert_demos, 2262.963228, -2449.225296, 1000]
    - [learner_rollouts, 6287.957608, 58761.82807, 1000]
    - [learner_rollouts, 6320.046722, 59590.0845, 1000]
    - [learner_rollouts, 6172.395912, 56046.71285, 1000]
    - [learner_rollouts, 6279.932813, 58560.01509, 1000]
    - [learner_rollouts, 6009.547463, 51607.29057, 1000]
    - [learner_rollouts, 6365.044143, 60492.73326, 1000]
    - [learner_rollouts, 6107.26121, 54303.77043, 1000]
    - [learner_rollouts, 6136.493321, 55069.48399, 1000]
    - [learner_rollouts, 6292.021328, 58740.03236, 1000]
    - [learner_rollouts, 6248.449486, 57814.4542, 1000]
    - [learner_rollouts, 6427.895479, 62764.99622, 1000]
    - [learner_rollouts, 6542.804558, 66281.50184, 1000]
    - [learner_rollouts, 6205.791614, 56914.17035, 1000]
    - [learner_rollouts, 6433.135668, 62873.43701, 1000]
    - [learner_rollouts, 6331.883376, 60043.07705, 1000]
    - [learner_rollouts, 6315.419172, 59684.26663, 1000]
    - [learner_rollouts, 6423.517461, 62775.46292, 1000]
    - [learner_rollouts, 6496.865833, 64552.2672, 1000]
    - [learner_rollouts, 6068.382382, 54472.1416, 1000]
    - [learner_rollouts, 6216.812222, 57025.96689, 1000]
    - [learner_rollouts, 6214.016129, 56472.92314, 1000]
    - [learner_rollouts, 6110.116999, 54087.96022, 1000]
    - [learner_rollouts, 6241.997796, 58412.00955, 1000]
    - [learner_rollouts, 6107.459216, 53666.76743, 1000]
    - [learner_rollouts, 6143.227908, 55139.25426, 1000]
    - [learner_rollouts, 6352.015807, 60264.80594, 1000]
    - [learner_rollouts, 6600.505601, 67661.61029, 1000]
    - [learner_rollouts, 6224.388839, 57833.74634, 1000]
    - [learner_rollouts, 6337.034489, 61143.06189, 1000]
    - [learner_rollouts, 6446.428643, 62866.01521, 1000]
    - [learner_rollouts, 6224.40322, 57020.55929, 1000]
    - [learner_rollouts, 6246.646005, 57695.09436, 1000]
    - [learner_rollouts, 6291.344034, 59307.3822, 1000]
    - [learner_rollouts, 6253.492859, 57701.36131, 1000]
    - [learner_rollouts, 6355.558062, 60809.70102, 1000]
    - [learner_rollouts, 6296.990968, 58984.45361, 1000]
    - [learner_rollouts, 6231.642155, 57353.62354, 1000]
    - [learner_rollouts, 6190.509961, 57126.8176, 1000]
    - [learner_rollouts, 6133.06046, 54945.46477, 1000]
    - [learner_rollouts, 6091.319889, 53574.1431, 1000]
    - [learner_rollouts, 6352.860033, 60587.12053, 1000]
    - [learner_rollouts, 6057.799271, 53018.8658, 1000]
    - [learner_rollouts, 6416.053227, 62227.89073, 1000]
    - [learner_rollouts, 6210.608059, 56756.65175, 1000]
    - [learner_rollouts, 6258.617368, 58276.09616, 1000]
    - [learner_rollouts, 6389.279677, 61259.8404, 1000]
    - [learner_rollouts, 6346.288071, 60075.85752, 1000]
    - [learner_rollouts, 6172.779654, 55649.02312, 1000]
    - [learner_rollouts, 6383.127133, 61189.6473, 1000]
    - [learner_rollouts, 6322.457754, 59858.44813, 1000]
    - [learner_rollouts, 6287.775496, 59090.41689, 1000]
    - [learner_rollouts, 6495.018528, 64762.09588, 1000]
    - [learner_rollouts, 6309.32548, 59738.94328, 1000]
    - [learner_rollouts, 6378.206656, 61280.23711, 1000]
    - [learner_rollouts, 6321.475169, 59676.45515, 1000]
    - [learner_rollouts, 6183.215007, 55859.05742, 1000]
    - [learner_rollouts, 6342.898258, 60064.02869, 1000]
    - [learner_rollouts, 6135.682592, 54926.67069, 1000]
    - [learner_rollouts, 6232.329663, 57087.13429, 1000]
    - [learner_rollouts, 6253.979325, 57834.77016, 1000]
    - [learner_rollouts, 6176.075067, 55851.40235, 1000]
    - [learner_rollouts, 6194.719707, 56702.27666, 1000]
    - [learner_rollouts, 6353.213787, 60216.97381, 1000]
    - [learner_rollouts, 6222.09955, 57703.15691, 1000]
    - [learner_rollouts, 6397.231395, 62150.44056, 1000]
    - [learner_rollouts, 6142.959254, 54796.65211, 1000]
    - [learner_rollouts, 6280.075092, 58140.63287, 1000]
    - [learner_rollouts, 6338.541305, 60249.62437, 1000]
    - [learner_rollouts, 6301.761502, 59569.06515, 1000]
    - [learner_rollouts, 6117.899005, 54136.9575, 1000]
    - [learner_rollouts, 6342.44437, 60169.26675, 1000]
    - [learner_rollouts, 6325.014774, 59673.27268, 1000]
    - [learner_rollouts, 6179.778333, 56009.0894, 1000]
    - [learner_rollouts, 6375.597973, 61106.77521, 1000]
    - [learner_rollouts, 6361.290397, 61324.32198, 1000]
    - [learner_rollouts, 6300.81197, 59136.55894, 1000]
    - [learner_rollouts, 6386.352457, 61312.18462, 1000]
    - [learner_rollouts, 6260.795322, 58098.83326, 1000]
    - [learner_rollouts, 6337.282975, 60285.71074, 1000]
    - [learner_rollouts, 6374.622041, 60855.70153, 1000]
wasserstein:
  w1: 0.8207332281
  w2: 0.8568377478
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 9.164871716

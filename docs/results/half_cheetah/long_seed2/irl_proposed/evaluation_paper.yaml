# treward evaluate --reward runs/hc_long_s2/reward.yaml --policy runs/hc_long_s2/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: 50.43*rootx_vel + 2.532*rooty_vel + 1.616*ffoot_vel + 5.191*rootx_vel*rooty_vel - 17.95*rootx_vel*ffoot_vel + 50.46*rooty_vel*ffoot_vel + 79.89*rootx_vel*rooty_vel*ffoot_vel + 4.418*ffoot + 21.33*ffoot*rootx_vel + 7.889*rootx_vel^2 - 40.48*ffoot*rootx_vel^2 + 47.03*rootx_vel^3
reward_parameters: 12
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
  policy_file: runs/hc_long_s2/policy.bin
  pooled:
    episodes: 5
    return_mean: 6299.765924
    return_std: 97.9232967
    mean_x_velocity: 6.708093726
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 6299.765924
        return_std: 97.9232967
        mean_x_velocity: 6.708093726
        mean_length: 1000
        returns: [6191.92922, 6254.354924, 6286.675232, 6282.316165, 6483.55408]
        x_velocities: [6.599991451, 6.662765696, 6.693755427, 6.688804044, 6.895152013]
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
return_ratio: 1.197635269
correlation:
  pearson: 0.9947204713
  pearson_without_learner: 0.9999458789
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5158.480718, 21465.17613, 1000]
    - [expert_policy_rollouts, 5306.190186, 22763.29812, 1000]
    - [expert_policy_rollouts, 5278.266894, 22653.43129, 1000]
    - [expert_policy_rollouts, 5289.237166, 22618.79021, 1000]
    - [expert_policy_rollouts, 5317.234586, 23055.18182, 1000]
    - [expert_policy_rollouts, 5295.697117, 22845.11733, 1000]
    - [expert_policy_rollouts, 5280.064495, 22564.42289, 1000]
    - [expert_policy_rollouts, 5195.109626, 21817.40472, 1000]
    - [expert_policy_rollouts, 5286.812342, 22844.88169, 1000]
    - [expert_policy_rollouts, 5168.657179, 21691.72751, 1000]
    - [expert_policy_rollouts, 5225.300539, 22014.74954, 1000]
    - [expert_policy_rollouts, 5264.485501, 22415.39057, 1000]
    - [expert_policy_rollouts, 5314.265324, 23030.41562, 1000]
    - [expert_policy_rollouts, 5262.925005, 22447.38099, 1000]
    - [expert_policy_rollouts, 5243.367916, 22220.563, 1000]
    - [expert_policy_rollouts, 5316.509326, 23030.85595, 1000]
    - [expert_policy_rollouts, 5313.257801, 22760.22276, 1000]
    - [expert_policy_rollouts, 5312.836186, 22966.46691, 1000]
    - [expert_policy_rollouts, 5296.165388, 22763.92063, 1000]
    - [expert_policy_rollouts, 5221.650454, 22040.32615, 1000]
    - [expert_policy_rollouts, 5304.250631, 22852.06885, 1000]
    - [expert_policy_rollouts, 5336.449396, 23165.95508, 1000]
    - [expert_policy_rollouts, 5354.515982, 23389.39072, 1000]
    - [expert_policy_rollouts, 5252.57395, 22405.26641, 1000]
    - [expert_policy_rollouts, 5168.702374, 21606.02443, 1000]
    - [expert_policy_rollouts, 5190.24278, 21728.40096, 1000]
    - [expert_policy_rollouts, 5141.616356, 21168.88849, 1000]
    - [expert_policy_rollouts, 5247.755739, 22177.92744, 1000]
    - [expert_policy_rollouts, 5309.388735, 22983.99071, 1000]
    - [expert_policy_rollouts, 5077.423717, 20632.53987, 1000]
    - [expert_policy_rollouts, 5157.361586, 21535.8146, 1000]
    - [expert_policy_rollouts, 5283.078346, 22694.28201, 1000]
    - [expert_policy_rollouts, 5244.460619, 22341.71208, 1000]
    - [expert_policy_rollouts, 5291.260235, 22814.49708, 1000]
    - [expert_policy_rollouts, 5324.267012, 23186.54273, 1000]
    - [expert_policy_rollouts, 5251.785721, 22463.11376, 1000]
    - [expert_policy_rollouts, 5142.360501, 21314.6588, 1000]
    - [expert_policy_rollouts, 5312.519021, 22915.16121, 1000]
    - [expert_policy_rollouts, 5200.854437, 21962.33189, 1000]
    - [expert_policy_rollouts, 5230.06777, 22352.09306, 1000]
    - [expert_policy_rollouts, 5107.340802, 20962.52889, 1000]
    - [expert_policy_rollouts, 5261.05288, 22406.67336, 1000]
    - [expert_policy_rollouts, 5337.75069, 23207.63667, 1000]
    - [expert_policy_rollouts, 5243.775144, 22282.15561, 1000]
    - [expert_policy_rollouts, 5273.006623, 22627.42378, 1000]
    - [expert_policy_rollouts, 5313.206934, 22899.71945, 1000]
    - [expert_policy_rollouts, 5329.450493, 23028.96059, 1000]
    - [expert_policy_rollouts, 5283.946638, 22616.30602, 1000]
    - [expert_policy_rollouts, 5348.098479, 23346.67558, 1000]
    - [expert_policy_rollouts, 5249.163321, 22296.94319, 1000]
    - [non_expert_demos, 2174.461132, -3250.416984, 1000]
    - [non_expert_demos, 2238.504833, -2860.048131, 1000]
    - [non_expert_demos, 2381.159331, -1669.991069, 1000]
    - [non_expert_demos, 2290.359535, -2503.149261, 1000]
    - [non_expert_demos, 2030.073683, -4469.784523, 1000]
    - [non_expert_demos, 2463.701224, -1140.536609, 1000]
    - [non_expert_demos, 2285.122749, -2477.207041, 1000]
    - [non_expert_demos, 2283.553456, -2496.217199, 1000]
    - [non_expert_demos, 2126.655732, -3620.102848, 1000]
    - [non_expert_demos, 2286.56797, -2534.37293, 1000]
    - [non_expert_demos, 2312.804213, -2295.930315, 1000]
    - [non_expert_demos, 2064.029238, -4163.779051, 1000]
    - [non_expert_demos, 2453.879998, -1210.458236, 1000]
    - [non_expert_demos, 1957.985227, -4943.028144, 1000]
    - [non_expert_demos, 2253.091117, -2699.087297, 1000]
    - [non_expert_demos, 2369.583829, -1828.554722, 1000]
    - [non_expert_demos, 2397.543881, -1696.155591, 1000]
    - [non_expert_demos, 2465.650439, -1176.894177, 1000]
    - [non_expert_demos, 2194.465919, -3313.947371, 1000]
    - [non_expert_demos, 2262.963228, -2652.845358, 1000]
    - [learner_rollouts, 6478.377926, 36981.01473, 1000]
    - [learner_rollouts, 6350.201387, 35129.49136, 1000]
    - [learner_rollouts, 6352.739514, 35227.32628, 1000]
    - [learner_rollouts, 6596.306267, 38691.96558, 1000]
    - [learner_rollouts, 6448.029218, 36383.08421, 1000]
    - [learner_rollouts, 6443.648462, 36508.6204, 1000]
    - [learner_rollouts, 6555.037098, 37659.75073, 1000]
    - [learner_rollouts, 6232.307623, 33668.56189, 1000]
    - [learner_rollouts, 6366.850995, 35304.72214, 1000]
    - [learner_rollouts, 6379.752138, 35724.76497, 1000]
    - [learner_rollouts, 6408.089994, 35672.14044, 1000]
    - [learner_rollouts, 6395.36429, 35709.77321, 1000]
    - [learner_rollouts, 6427.201731, 35968.21756, 1000]
    - [learner_rollouts, 6442.664192, 36160.98932, 1000]
    - [learner_rollouts, 6453.784314, 36333.13759, 1000]
    - [learner_rollouts, 6194.535468, 33155.075, 1000]
    - [learner_rollouts, 6412.939542, 36050.54444, 1000]
    - [learner_rollouts, 6241.181348, 33654.68603, 1000]
    - [learner_rollouts, 6334.303476, 34595.2736, 1000]
    - [learner_rollouts, 6417.543657, 35998.95383, 1000]
    - [learner_rollouts, 6499.245548, 36841.31258, 1000]
    - [learner_rollouts, 6364.055226, 35557.62381, 1000]
    - [learner_rollouts, 6389.977786, 35458.02265, 1000]
    - [learner_rollouts, 6423.28324, 35934.75533, 1000]
    - [learner_rollouts, 6146.858006, 32599.17187, 1000]
    - [learner_rollouts, 6333.707832, 34675.50645, 1000]
    - [learner_rollouts, 6466.808457, 36880.01415, 1000]
    - [learner_rollouts, 6450.15605, 36485.14158, 1000]
    - [learner_rollouts, 6537.929801, 37750.84543, 1000]
    - [learner_rollouts, 6496.148141, 37220.54871, 1000]
    - [learner_rollouts, 6388.469317, 35453.63801, 1000]
    - [learner_rollouts, 6368.583524, 35091.84538, 1000]
    - [learner_rollouts, 6481.626588, 36937.30126, 1000]
    - [learner_rollouts, 6236.153778, 33472.61958, 1000]
    - [learner_rollouts, 6499.467253, 37266.5638, 1000]
    - [learner_rollouts, 6434.589884, 36335.72397, 1000]
    - [learner_rollouts, 6447.169906, 36155.44898, 1000]
    - [learner_rollouts, 6369.931648, 35421.07506, 1000]
    - [learner_rollouts, 6189.850706, 33204.01835, 1000]
    - [learner_rollouts, 6345.036932, 35130.28857, 1000]
    - [learner_rollouts, 6306.103387, 34481.67331, 1000]
    - [learner_rollouts, 6393.373735, 35521.52457, 1000]
    - [learner_rollouts, 6291.786844, 34509.38568, 1000]
    - [learner_rollouts, 6394.063816, 35539.82686, 1000]
    - [learner_rollouts, 6425.763978, 36138.05786, 1000]
    - [learner_rollouts, 6424.14513, 35914.5686, 1000]
    - [learner_rollouts, 6095.076417, 31834.27792, 1000]
    - [learner_rollouts, 6433.76029, 36338.08168, 1000]
    - [learner_rollouts, 6546.543268, 37795.82614, 1000]
    - [learner_rollouts, 6469.817107, 36645.72249, 1000]
    - [learner_rollouts, 6214.072435, 33161.22432, 1000]
    - [learner_rollouts, 6526.914816, 37450.15658, 1000]
    - [learner_rollouts, 6247.117207, 33871.56809, 1000]
    - [learner_rollouts, 6320.516753, 34623.21154, 1000]
    - [learner_rollouts, 6349.589692, 35125.65181, 1000]
    - [learner_rollouts, 6472.931802, 36596.43587, 1000]
    - [learner_rollouts, 6418.417938, 36365.90629, 1000]
    - [learner_rollouts, 6302.585086, 34436.63626, 1000]
    - [learner_rollouts, 6322.062668, 34859.25869, 1000]
    - [learner_rollouts, 6446.875478, 36411.5528, 1000]
    - [learner_rollouts, 6323.688575, 34646.11461, 1000]
    - [learner_rollouts, 6407.197256, 35833.4498, 1000]
    - [learner_rollouts, 6572.709623, 38158.31871, 1000]
    - [learner_rollouts, 6521.22067, 37691.08191, 1000]
    - [learner_rollouts, 6373.55205, 35408.30167, 1000]
    - [learner_rollouts, 6592.330363, 38421.90106, 1000]
    - [learner_rollouts, 6531.685364, 37157.93564, 1000]
    - [learner_rollouts, 6434.050897, 36044.1502, 1000]
    - [learner_rollouts, 6368.29902, 35526.90562, 1000]
    - [learner_rollouts, 6300.256247, 34224.69976, 1000]
    - [learner_rollouts, 6511.206429, 37285.45718, 1000]
    - [learner_rollouts, 6526.396876, 37243.10253, 1000]
    - [learner_rollouts, 6505.626368, 37103.33988, 1000]
    - [learner_rollouts, 6202.573645, 33451.24651, 1000]
    - [learner_rollouts, 6402.736935, 36030.21228, 1000]
    - [learner_rollouts, 6329.310078, 34765.18663, 1000]
    - [learner_rollouts, 6305.283899, 34299.75699, 1000]
    - [learner_rollouts, 6331.648424, 34855.3184, 1000]
    - [learner_rollouts, 6465.094909, 36612.36874, 1000]
    - [learner_rollouts, 6502.323052, 37103.64171, 1000]
wasserstein:
  w1: 0.7240900749
  w2: 0.7509686934
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 4.437118691

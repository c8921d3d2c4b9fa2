# treward evaluate --reward /tmp/x/runs/std_s0/reward.yaml --policy /tmp/x/runs/std_s0/policy.bin --bag data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: 61.72*rootx_vel - 1.915*rooty_vel + 1.025*ffoot_vel - 27.33*rootx_vel*rooty_vel - 52.46*rootx_vel*ffoot_vel - 37.91*rooty_vel*ffoot_vel - 74.71*rootx_vel*rooty_vel*ffoot_vel - 7.284*ffoot + 15.14*ffoot*rootx_vel + 53.35*rootx_vel^2 - 0.6045*ffoot*rootx_vel^2 + 156.8*rootx_vel^3
reward_parameters: 12
config:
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
  policy_file: /tmp/x/runs/std_s0/policy.bin
  pooled:
    episodes: 30
    return_mean: 5686.009433
    return_std: 84.12356109
    mean_x_velocity: 6.105522518
    mean_length: 1000
  std_of_seed_means: 31.11551159
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 5725.958253
        return_std: 64.18685831
        mean_x_velocity: 6.146644546
        mean_length: 1000
        returns: [5780.135273, 5679.430627, 5794.829193, 5698.99376, 5776.468781, 5785.201204, 5719.466141, 5744.077296, 5571.250764, 5709.729489]
        x_velocities: [6.19817642, 6.102855105, 6.218123375, 6.118196482, 6.197861295, 6.209968706, 6.138634363, 6.164096257, 5.988269909, 6.130263548]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 5682.014118
        return_std: 90.08061828
        mean_x_velocity: 6.102137755
        mean_length: 1000
        returns: [5734.244398, 5669.275395, 5721.356808, 5624.417394, 5464.73739, 5680.311093, 5799.420093, 5652.77349, 5789.408975, 5684.19614]
        x_velocities: [6.154898291, 6.090271955, 6.141482541, 6.043789582, 5.883557305, 6.097910723, 6.222041877, 6.072399461, 6.210426382, 6.104599436]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 5650.055929
        return_std: 78.04693996
        mean_x_velocity: 6.067785252
        mean_length: 1000
        returns: [5706.976899, 5629.411354, 5700.04992, 5649.043569, 5508.415628, 5547.124322, 5601.268972, 5682.345703, 5686.911604, 5789.011321]
        x_velocities: [6.125983703, 6.047445728, 6.118463704, 6.067690301, 5.925585138, 5.958670772, 6.018451802, 6.100166182, 6.106153559, 6.209241629]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/half_cheetah_expert.bin
  pooled:
    episodes: 30
    return_mean: 5639.95614
    return_std: 61.33952041
    mean_x_velocity: 6.058532234
    mean_length: 1000
  std_of_seed_means: 12.81281263
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 5626.714474
        return_std: 40.37163878
        mean_x_velocity: 6.045406152
        mean_length: 1000
        returns: [5670.926512, 5564.906078, 5606.295614, 5627.582219, 5642.305869, 5698.496953, 5600.122308, 5613.043252, 5578.336339, 5665.129598]
        x_velocities: [6.092455107, 5.980505745, 6.025123054, 6.046277447, 6.061758187, 6.117106134, 6.018087268, 6.031368076, 5.996536386, 6.084844114]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 5635.865019
        return_std: 76.98615202
        mean_x_velocity: 6.055015535
        mean_length: 1000
        returns: [5740.795305, 5508.353431, 5657.983064, 5599.708524, 5708.45508, 5710.299066, 5514.178727, 5590.247435, 5685.357194, 5643.27236]
        x_velocities: [6.160380203, 5.92323902, 6.079091017, 6.01886863, 6.126557826, 6.131562848, 5.934895532, 6.008474008, 6.104181217, 6.062905045]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 5657.288927
        return_std: 56.90666894
        mean_x_velocity: 6.075175014
        mean_length: 1000
        returns: [5698.673936, 5607.682882, 5588.139721, 5608.342697, 5740.790105, 5620.475944, 5632.441964, 5706.214454, 5748.904439, 5621.223131]
        x_velocities: [6.120290483, 6.025886103, 6.004587409, 6.02667108, 6.157616057, 6.036842064, 6.047678823, 6.12256541, 6.170204658, 6.039408056]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 100
  return_mean: 5260.170677
  return_std: 68.52549585
expert_reference: expert_demos
expert_return: 5260.170677
return_ratio: 1.080955312
correlation:
  pearson: 0.9979968957
  pearson_without_learner: 0.9996208271
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5606.869722, 49136.97124, 1000]
    - [expert_policy_rollouts, 5624.405185, 49569.43987, 1000]
    - [expert_policy_rollouts, 5616.655601, 49287.16879, 1000]
    - [expert_policy_rollouts, 5594.431746, 48747.38444, 1000]
    - [expert_policy_rollouts, 5691.660904, 51114.86144, 1000]
    - [expert_policy_rollouts, 5661.33955, 50231.17895, 1000]
    - [expert_policy_rollouts, 5553.067325, 48296.34051, 1000]
    - [expert_policy_rollouts, 5666.927337, 51116.37378, 1000]
    - [expert_policy_rollouts, 5653.474002, 50524.75458, 1000]
    - [expert_policy_rollouts, 5624.070541, 49576.16654, 1000]
    - [expert_policy_rollouts, 5616.549071, 49597.46108, 1000]
    - [expert_policy_rollouts, 5711.550922, 51844.20127, 1000]
    - [expert_policy_rollouts, 5670.81147, 50661.46094, 1000]
    - [expert_policy_rollouts, 5652.86555, 49807.04445, 1000]
    - [expert_policy_rollouts, 5683.53291, 51310.26552, 1000]
    - [expert_policy_rollouts, 5587.838547, 48969.12196, 1000]
    - [expert_policy_rollouts, 5657.098791, 50268.84954, 1000]
    - [expert_policy_rollouts, 5713.166104, 51809.06701, 1000]
    - [expert_policy_rollouts, 5620.013315, 49496.36482, 1000]
    - [expert_policy_rollouts, 5599.58568, 49145.10161, 1000]
    - [expert_policy_rollouts, 5777.899189, 53696.65749, 1000]
    - [expert_policy_rollouts, 5589.613914, 48444.44265, 1000]
    - [expert_policy_rollouts, 5663.894599, 50608.23095, 1000]
    - [expert_policy_rollouts, 5681.955439, 51041.17972, 1000]
    - [expert_policy_rollouts, 5491.572499, 46293.99819, 1000]
    - [expert_policy_rollouts, 5667.094429, 51014.04167, 1000]
    - [expert_policy_rollouts, 5609.370264, 48608.75639, 1000]
    - [expert_policy_rollouts, 5664.687068, 50417.77755, 1000]
    - [expert_policy_rollouts, 5643.495763, 49870.24846, 1000]
    - [expert_policy_rollouts, 5568.981601, 48176.51282, 1000]
    - [expert_policy_rollouts, 5703.370383, 51403.1351, 1000]
    - [expert_policy_rollouts, 5669.212104, 50979.18664, 1000]
    - [expert_policy_rollouts, 5636.828758, 49571.06985, 1000]
    - [expert_policy_rollouts, 5687.879326, 51136.12838, 1000]
    - [expert_policy_rollouts, 5571.773934, 48065.02279, 1000]
    - [expert_policy_rollouts, 5615.938274, 49181.49915, 1000]
    - [expert_policy_rollouts, 5565.794153, 48137.86128, 1000]
    - [expert_policy_rollouts, 5613.227516, 49024.94119, 1000]
    - [expert_policy_rollouts, 5674.989732, 51243.88617, 1000]
    - [expert_policy_rollouts, 5578.039538, 48368.35393, 1000]
    - [expert_policy_rollouts, 5679.422712, 50527.63287, 1000]
    - [expert_policy_rollouts, 5507.31518, 46587.2804, 1000]
    - [expert_policy_rollouts, 5682.240744, 51375.32095, 1000]
    - [expert_policy_rollouts, 5571.854482, 48460.29994, 1000]
    - [expert_policy_rollouts, 5616.011376, 49745.38357, 1000]
    - [expert_policy_rollouts, 5627.243964, 49630.49075, 1000]
    - [expert_policy_rollouts, 5551.539162, 47714.9366, 1000]
    - [expert_policy_rollouts, 5642.677896, 49744.91573, 1000]
    - [expert_policy_rollouts, 5675.702021, 50957.92321, 1000]
    - [expert_policy_rollouts, 5657.47645, 50631.34653, 1000]
    - [non_expert_demos, 2174.461132, -4553.113953, 1000]
    - [non_expert_demos, 2238.504833, -4141.593273, 1000]
    - [non_expert_demos, 2381.159331, -2686.18052, 1000]
    - [non_expert_demos, 2290.359535, -3544.313234, 1000]
    - [non_expert_demos, 2030.073683, -5902.625636, 1000]
    - [non_expert_demos, 2463.701224, -1787.135541, 1000]
    - [non_expert_demos, 2285.122749, -3643.939585, 1000]
    - [non_expert_demos, 2283.553456, -3545.686477, 1000]
    - [non_expert_demos, 2126.655732, -4963.225428, 1000]
    - [non_expert_demos, 2286.56797, -3483.497508, 1000]
    - [non_expert_demos, 2312.804213, -3264.565739, 1000]
    - [non_expert_demos, 2064.029238, -5722.358715, 1000]
    - [non_expert_demos, 2453.879998, -1919.407058, 1000]
    - [non_expert_demos, 1957.985227, -6753.892358, 1000]
    - [non_expert_demos, 2253.091117, -3911.961701, 1000]
    - [non_expert_demos, 2369.583829, -2612.680818, 1000]
    - [non_expert_demos, 2397.543881, -2463.82695, 1000]
    - [non_expert_demos, 2465.650439, -1755.171113, 1000]
    - [non_expert_demos, 2194.465919, -4352.991043, 1000]
    - [non_expert_demos, 2262.963228, -3952.315435, 1000]
    - [learner_rollouts, 5632.575781, 51193.61994, 1000]
    - [learner_rollouts, 5544.144705, 49219.99757, 1000]
    - [learner_rollouts, 5690.620378, 53001.75212, 1000]
    - [learner_rollouts, 5682.30742, 52654.38608, 1000]
    - [learner_rollouts, 5608.323883, 51087.06182, 1000]
    - [learner_rollouts, 5711.103692, 53451.06162, 1000]
    - [learner_rollouts, 5579.117031, 50148.84202, 1000]
    - [learner_rollouts, 5725.453075, 53871.84086, 1000]
    - [learner_rollouts, 5744.945949, 55047.47206, 1000]
    - [learner_rollouts, 5654.997995, 51916.04034, 1000]
    - [learner_rollouts, 5677.943649, 52245.41962, 1000]
    - [learner_rollouts, 5705.900588, 53592.90609, 1000]
    - [learner_rollouts, 5622.44914, 50922.58205, 1000]
    - [learner_rollouts, 5712.548438, 52946.1454, 1000]
    - [learner_rollouts, 5776.295627, 55102.765, 1000]
    - [learner_rollouts, 5704.483715, 53375.315, 1000]
    - [learner_rollouts, 5617.537571, 51234.72593, 1000]
    - [learner_rollouts, 5614.534844, 51104.82656, 1000]
    - [learner_rollouts, 5752.517171, 54988.83663, 1000]
    - [learner_rollouts, 5618.060322, 50824.69086, 1000]
    - [learner_rollouts, 5618.89845, 51183.72507, 1000]
    - [learner_rollouts, 5603.789754, 50527.38813, 1000]
    - [learner_rollouts, 5601.620622, 50944.17654, 1000]
    - [learner_rollouts, 4409.720329, 36052.34976, 1000]
    - [learner_rollouts, 5579.236542, 50633.75157, 1000]
    - [learner_rollouts, 5651.485197, 52037.72183, 1000]
    - [learner_rollouts, 5674.134401, 52756.85455, 1000]
    - [learner_rollouts, 5745.978944, 54775.0944, 1000]
    - [learner_rollouts, 5649.759779, 51953.29759, 1000]
    - [learner_rollouts, 5738.471933, 54205.26174, 1000]
    - [learner_rollouts, 5705.159181, 53156.52963, 1000]
    - [learner_rollouts, 5740.820593, 54398.14273, 1000]
    - [learner_rollouts, 5761.913167, 54998.24192, 1000]
    - [learner_rollouts, 5593.362751, 50734.53623, 1000]
    - [learner_rollouts, 5602.147083, 50767.7224, 1000]
    - [learner_rollouts, 5759.541996, 54959.59274, 1000]
    - [learner_rollouts, 5710.872181, 53159.65416, 1000]
    - [learner_rollouts, 5652.418309, 52630.61994, 1000]
    - [learner_rollouts, 5610.466144, 50889.95468, 1000]
    - [learner_rollouts, 5623.707373, 51236.23094, 1000]
    - [learner_rollouts, 5709.335375, 53726.31856, 1000]
    - [learner_rollouts, 5618.71712, 51390.27046, 1000]
    - [learner_rollouts, 5715.353084, 53596.79232, 1000]
    - [learner_rollouts, 5687.737384, 52751.1139, 1000]
    - [learner_rollouts, 5619.115749, 50792.34585, 1000]
    - [learner_rollouts, 5617.905268, 50589.61577, 1000]
    - [learner_rollouts, 5570.137496, 49487.60437, 1000]
    - [learner_rollouts, 5718.919582, 53485.39463, 1000]
    - [learner_rollouts, 5704.273002, 53220.94793, 1000]
    - [learner_rollouts, 5584.359668, 50298.58346, 1000]
    - [learner_rollouts, 5698.831188, 53655.4415, 1000]
    - [learner_rollouts, 5655.765982, 51558.68943, 1000]
    - [learner_rollouts, 5678.526598, 52630.74713, 1000]
    - [learner_rollouts, 5639.004814, 51191.66464, 1000]
    - [learner_rollouts, 5674.420395, 53008.67875, 1000]
    - [learner_rollouts, 5586.825663, 50339.8645, 1000]
    - [learner_rollouts, 5687.971107, 52992.73385, 1000]
    - [learner_rollouts, 5728.989691, 53984.55755, 1000]
    - [learner_rollouts, 5661.096291, 51739.90696, 1000]
    - [learner_rollouts, 5586.491024, 50616.36235, 1000]
    - [learner_rollouts, 5663.597835, 52042.39096, 1000]
    - [learner_rollouts, 5637.638429, 51678.10272, 1000]
    - [learner_rollouts, 5623.791374, 51306.55497, 1000]
    - [learner_rollouts, 5685.011375, 53139.82256, 1000]
    - [learner_rollouts, 5767.371864, 54805.94995, 1000]
    - [learner_rollouts, 5789.865082, 55325.58818, 1000]
    - [learner_rollouts, 5748.614662, 54198.56519, 1000]
    - [learner_rollouts, 5743.684468, 54061.8728, 1000]
    - [learner_rollouts, 5678.904626, 52852.08602, 1000]
    - [learner_rollouts, 5660.749486, 52206.25929, 1000]
    - [learner_rollouts, 5693.816236, 53081.17166, 1000]
    - [learner_rollouts, 5707.896364, 52980.5981, 1000]
    - [learner_rollouts, 5712.173603, 53420.47788, 1000]
    - [learner_rollouts, 5565.185507, 49241.90914, 1000]
    - [learner_rollouts, 5732.012022, 53798.87856, 1000]
    - [learner_rollouts, 5715.346639, 53813.25478, 1000]
    - [learner_rollouts, 5718.981922, 53918.7221, 1000]
    - [learner_rollouts, 5685.639347, 52922.45716, 1000]
    - [learner_rollouts, 5738.356718, 53866.59295, 1000]
    - [learner_rollouts, 5640.97511, 51864.44382, 1000]
wasserstein:
  w1: 0.714288308
  w2: 0.7462043513
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 20.26073929

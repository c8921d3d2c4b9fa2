# treward evaluate --reward /tmp/x/runs/std_s1/reward.yaml --policy /tmp/x/runs/std_s1/policy.bin --bag data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: 110.3*rootx_vel - 4.83*rooty_vel + 1.508*ffoot_vel - 33.3*rootx_vel*rooty_vel - 77.23*rootx_vel*ffoot_vel - 64.96*rooty_vel*ffoot_vel - 109.2*rootx_vel*rooty_vel*ffoot_vel + 14.47*ffoot + 95.9*ffoot*rootx_vel + 80.83*rootx_vel^2 + 173.4*ffoot*rootx_vel^2 + 254*rootx_vel^3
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
  policy_file: /tmp/x/runs/std_s1/policy.bin
  pooled:
    episodes: 30
    return_mean: 4247.516765
    return_std: 889.8626823
    mean_x_velocity: 4.674782947
    mean_length: 1000
  std_of_seed_means: 346.97497
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 4455.787475
        return_std: 108.1860913
        mean_x_velocity: 4.888509556
        mean_length: 1000
        returns: [4405.148933, 4435.92431, 4589.046812, 4319.342157, 4387.017227, 4505.830289, 4439.412778, 4699.846986, 4360.836241, 4415.469018]
        x_velocities: [4.83685499, 4.870315361, 5.025627958, 4.741506085, 4.82124934, 4.936354797, 4.87275364, 5.137326947, 4.793950009, 4.849156438]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3758.602346
        return_std: 1411.62759
        mean_x_velocity: 4.172693941
        mean_length: 1000
        returns: [4692.168535, 3661.136081, 4454.49649, 4396.644234, 4514.004923, 867.0155716, 4636.450532, 4610.90808, 1120.224653, 4632.974364]
        x_velocities: [5.127741928, 4.068908299, 4.88660618, 4.826308775, 4.94847004, 1.211025102, 5.075172385, 5.047566178, 1.465954645, 5.069185876]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 4528.160475
        return_std: 99.97603908
        mean_x_velocity: 4.963145343
        mean_length: 1000
        returns: [4710.906755, 4461.684598, 4465.244975, 4590.868475, 4514.150367, 4524.371027, 4560.734479, 4567.176713, 4307.169193, 4579.298165]
        x_velocities: [5.148164638, 4.89634313, 4.899330925, 5.031496932, 4.942735827, 4.959696076, 4.99351917, 5.002153588, 4.739416966, 5.018596179]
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
return_ratio: 0.8074864916
correlation:
  pearson: 0.9962374199
  pearson_without_learner: 0.9995216894
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5606.869722, 100684.9348, 1000]
    - [expert_policy_rollouts, 5624.405185, 99353.19282, 1000]
    - [expert_policy_rollouts, 5616.655601, 99545.60508, 1000]
    - [expert_policy_rollouts, 5594.431746, 99986.53939, 1000]
    - [expert_policy_rollouts, 5691.660904, 103343.4732, 1000]
    - [expert_policy_rollouts, 5661.33955, 101473.0956, 1000]
    - [expert_policy_rollouts, 5553.067325, 98341.77032, 1000]
    - [expert_policy_rollouts, 5666.927337, 104949.8999, 1000]
    - [expert_policy_rollouts, 5653.474002, 103099.961, 1000]
    - [expert_policy_rollouts, 5624.070541, 101403.6365, 1000]
    - [expert_policy_rollouts, 5616.549071, 102245.4811, 1000]
    - [expert_policy_rollouts, 5711.550922, 105959.0779, 1000]
    - [expert_policy_rollouts, 5670.81147, 102235.6144, 1000]
    - [expert_policy_rollouts, 5652.86555, 100526.017, 1000]
    - [expert_policy_rollouts, 5683.53291, 104361.3114, 1000]
    - [expert_policy_rollouts, 5587.838547, 100529.4171, 1000]
    - [expert_policy_rollouts, 5657.098791, 101103.823, 1000]
    - [expert_policy_rollouts, 5713.166104, 103850.8171, 1000]
    - [expert_policy_rollouts, 5620.013315, 100355.7951, 1000]
    - [expert_policy_rollouts, 5599.58568, 100423.9299, 1000]
    - [expert_policy_rollouts, 5777.899189, 108587.0902, 1000]
    - [expert_policy_rollouts, 5589.613914, 99849.78843, 1000]
    - [expert_policy_rollouts, 5663.894599, 102667.7002, 1000]
    - [expert_policy_rollouts, 5681.955439, 103216.7654, 1000]
    - [expert_policy_rollouts, 5491.572499, 95233.93282, 1000]
    - [expert_policy_rollouts, 5667.094429, 105043.4682, 1000]
    - [expert_policy_rollouts, 5609.370264, 98733.20834, 1000]
    - [expert_policy_rollouts, 5664.687068, 102319.4953, 1000]
    - [expert_policy_rollouts, 5643.495763, 101478.0699, 1000]
    - [expert_policy_rollouts, 5568.981601, 99477.5578, 1000]
    - [expert_policy_rollouts, 5703.370383, 103915.8835, 1000]
    - [expert_policy_rollouts, 5669.212104, 103164.2243, 1000]
    - [expert_policy_rollouts, 5636.828758, 101515.1247, 1000]
    - [expert_policy_rollouts, 5687.879326, 104177.6199, 1000]
    - [expert_policy_rollouts, 5571.773934, 97278.90568, 1000]
    - [expert_policy_rollouts, 5615.938274, 100715.3772, 1000]
    - [expert_policy_rollouts, 5565.794153, 98128.04422, 1000]
    - [expert_policy_rollouts, 5613.227516, 100643.6385, 1000]
    - [expert_policy_rollouts, 5674.989732, 104495.1087, 1000]
    - [expert_policy_rollouts, 5578.039538, 100117.7048, 1000]
    - [expert_policy_rollouts, 5679.422712, 102055.2515, 1000]
    - [expert_policy_rollouts, 5507.31518, 97411.09158, 1000]
    - [expert_policy_rollouts, 5682.240744, 105370.9794, 1000]
    - [expert_policy_rollouts, 5571.854482, 99357.00604, 1000]
    - [expert_policy_rollouts, 5616.011376, 100851.4043, 1000]
    - [expert_policy_rollouts, 5627.243964, 102821.5471, 1000]
    - [expert_policy_rollouts, 5551.539162, 97947.22014, 1000]
    - [expert_policy_rollouts, 5642.677896, 101778.4037, 1000]
    - [expert_policy_rollouts, 5675.702021, 103151.6618, 1000]
    - [expert_policy_rollouts, 5657.47645, 103314.4726, 1000]
    - [non_expert_demos, 2174.461132, -7388.192043, 1000]
    - [non_expert_demos, 2238.504833, -6786.039972, 1000]
    - [non_expert_demos, 2381.159331, -3947.23639, 1000]
    - [non_expert_demos, 2290.359535, -5618.221873, 1000]
    - [non_expert_demos, 2030.073683, -9931.955875, 1000]
    - [non_expert_demos, 2463.701224, -2645.128842, 1000]
    - [non_expert_demos, 2285.122749, -5752.063826, 1000]
    - [non_expert_demos, 2283.553456, -5808.669477, 1000]
    - [non_expert_demos, 2126.655732, -8389.985813, 1000]
    - [non_expert_demos, 2286.56797, -5517.680411, 1000]
    - [non_expert_demos, 2312.804213, -5192.857435, 1000]
    - [non_expert_demos, 2064.029238, -9246.465615, 1000]
    - [non_expert_demos, 2453.879998, -3140.940609, 1000]
    - [non_expert_demos, 1957.985227, -11058.38357, 1000]
    - [non_expert_demos, 2253.091117, -5912.175789, 1000]
    - [non_expert_demos, 2369.583829, -4276.549019, 1000]
    - [non_expert_demos, 2397.543881, -3921.183942, 1000]
    - [non_expert_demos, 2465.650439, -2789.371637, 1000]
    - [non_expert_demos, 2194.465919, -7552.487025, 1000]
    - [non_expert_demos, 2262.963228, -6051.75193, 1000]
    - [learner_rollouts, 1763.494224, -4287.007467, 1000]
    - [learner_rollouts, 4231.71354, 55020.26168, 1000]
    - [learner_rollouts, 4634.893763, 70234.52917, 1000]
    - [learner_rollouts, 4480.533644, 65029.60884, 1000]
    - [learner_rollouts, 4507.888826, 66104.58822, 1000]
    - [learner_rollouts, 4600.526565, 68941.83951, 1000]
    - [learner_rollouts, 2983.440595, 26791.56303, 1000]
    - [learner_rollouts, 4505.773604, 64927.9972, 1000]
    - [learner_rollouts, 1110.588905, -20712.77778, 1000]
    - [learner_rollouts, 4474.295316, 63685.08463, 1000]
    - [learner_rollouts, 1393.715495, -13665.02514, 1000]
    - [learner_rollouts, 4471.886633, 64474.67185, 1000]
    - [learner_rollouts, 4466.168463, 64596.52251, 1000]
    - [learner_rollouts, 4344.033972, 59870.39614, 1000]
    - [learner_rollouts, 4482.451856, 66059.67165, 1000]
    - [learner_rollouts, 4527.174561, 66707.82972, 1000]
    - [learner_rollouts, 4456.477855, 63111.32794, 1000]
    - [learner_rollouts, 4629.928967, 70126.71494, 1000]
    - [learner_rollouts, 4634.310042, 70240.2852, 1000]
    - [learner_rollouts, 4495.366356, 64360.97377, 1000]
    - [learner_rollouts, 4485.028622, 64042.17073, 1000]
    - [learner_rollouts, 4601.552034, 69966.25045, 1000]
    - [learner_rollouts, 4451.297763, 63506.94386, 1000]
    - [learner_rollouts, 4496.721196, 65074.02818, 1000]
    - [learner_rollouts, 4489.463497, 63902.01194, 1000]
    - [learner_rollouts, 4585.983405, 68138.59257, 1000]
    - [learner_rollouts, 4490.807118, 63413.66429, 1000]
    - [learner_rollouts, 4384.386487, 59928.44125, 1000]
    - [learner_rollouts, 4512.271984, 64928.51015, 1000]
    - [learner_rollouts, 4576.332111, 67365.50295, 1000]
    - [learner_rollouts, 4434.823564, 62055.97006, 1000]
    - [learner_rollouts, 4268.736037, 58991.48973, 1000]
    - [learner_rollouts, 4518.881483, 67179.83366, 1000]
    - [learner_rollouts, 4428.205999, 62648.09255, 1000]
    - [learner_rollouts, 4528.556149, 66052.56301, 1000]
    - [learner_rollouts, 4627.291152, 69757.18419, 1000]
    - [learner_rollouts, 4412.010003, 61917.27816, 1000]
    - [learner_rollouts, 4471.758114, 63190.65609, 1000]
    - [learner_rollouts, 4502.505305, 65097.81434, 1000]
    - [learner_rollouts, 2272.194707, 8606.316804, 1000]
    - [learner_rollouts, 4562.29179, 66214.71591, 1000]
    - [learner_rollouts, 4433.750717, 62578.42742, 1000]
    - [learner_rollouts, 4453.704489, 63093.53782, 1000]
    - [learner_rollouts, 4535.374773, 67310.16741, 1000]
    - [learner_rollouts, 4575.745922, 68157.8195, 1000]
    - [learner_rollouts, 4430.167418, 62073.62508, 1000]
    - [learner_rollouts, 4559.107194, 66520.82838, 1000]
    - [learner_rollouts, 4392.247425, 61121.00831, 1000]
    - [learner_rollouts, 4502.911475, 65901.18231, 1000]
    - [learner_rollouts, 4418.704255, 61101.97763, 1000]
    - [learner_rollouts, 4563.003671, 67455.15574, 1000]
    - [learner_rollouts, 4467.286991, 63654.24505, 1000]
    - [learner_rollouts, 4526.790383, 67676.38015, 1000]
    - [learner_rollouts, 4619.025572, 70994.11083, 1000]
    - [learner_rollouts, 4584.234176, 68572.98419, 1000]
    - [learner_rollouts, 4655.759411, 70740.03854, 1000]
    - [learner_rollouts, 4587.811744, 68595.35302, 1000]
    - [learner_rollouts, 4565.339012, 67831.32155, 1000]
    - [learner_rollouts, 4649.771907, 71758.13089, 1000]
    - [learner_rollouts, 4619.553476, 68665.86068, 1000]
    - [learner_rollouts, 4629.765999, 70446.31814, 1000]
    - [learner_rollouts, 4365.400672, 58703.0328, 1000]
    - [learner_rollouts, 4460.214154, 63165.70341, 1000]
    - [learner_rollouts, 4576.108484, 68163.09514, 1000]
    - [learner_rollouts, 4579.019907, 67273.91737, 1000]
    - [learner_rollouts, 4430.835351, 63751.87573, 1000]
    - [learner_rollouts, 4803.522785, 78712.05088, 1000]
    - [learner_rollouts, 4538.863983, 68660.30253, 1000]
    - [learner_rollouts, 4705.595501, 73847.95092, 1000]
    - [learner_rollouts, 4176.600722, 57478.09736, 1000]
    - [learner_rollouts, 4517.418598, 65414.83505, 1000]
    - [learner_rollouts, 4337.191672, 59759.4074, 1000]
    - [learner_rollouts, 4371.255474, 60343.12354, 1000]
    - [learner_rollouts, 4506.161505, 65416.03878, 1000]
    - [learner_rollouts, 4532.496658, 67683.96244, 1000]
    - [learner_rollouts, 4566.502752, 67747.08109, 1000]
    - [learner_rollouts, 4518.94291, 66054.44068, 1000]
    - [learner_rollouts, 4556.617879, 67596.22295, 1000]
    - [learner_rollouts, 4628.591552, 70174.52221, 1000]
    - [learner_rollouts, 4422.522825, 61845.56011, 1000]
wasserstein:
  w1: 0.9425808483
  w2: 1.030479027
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 7.909328203

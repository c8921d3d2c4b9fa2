# treward evaluate --reward /tmp/x/runs/bmhi_ArL/reward.yaml --policy /tmp/x/runs/bmhi_ArL/policy.bin --bag data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: 54.96*rootx_vel - 1.715*rooty_vel + 0.7676*ffoot_vel - 33.06*rootx_vel*rooty_vel - 43.23*rootx_vel*ffoot_vel - 30.4*rooty_vel*ffoot_vel - 28.53*rootx_vel*rooty_vel*ffoot_vel + 6.946*ffoot + 47.96*ffoot*rootx_vel + 34.39*rootx_vel^2 + 74.79*ffoot*rootx_vel^2 + 132.4*rootx_vel^3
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
  policy_file: /tmp/x/runs/bmhi_ArL/policy.bin
  pooled:
    episodes: 30
    return_mean: 4041.114593
    return_std: 194.0280711
    mean_x_velocity: 4.50204981
    mean_length: 1000
  std_of_seed_means: 32.45663755
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 4082.891519
        return_std: 163.170848
        mean_x_velocity: 4.544635992
        mean_length: 1000
        returns: [3865.052727, 3785.361039, 3939.975886, 4103.860271, 4065.675301, 4146.186453, 4281.157859, 4172.232973, 4158.172032, 4311.240648]
        x_velocities: [4.327376623, 4.242924056, 4.40086754, 4.567572409, 4.526291342, 4.608632855, 4.740966395, 4.634731968, 4.618248541, 4.778748188]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 4036.693257
        return_std: 212.1038061
        mean_x_velocity: 4.496043408
        mean_length: 1000
        returns: [4170.300939, 3834.333393, 3857.726433, 4398.220856, 4043.972226, 3717.878188, 3825.951134, 4200.370835, 4046.199535, 4271.979034]
        x_velocities: [4.632994194, 4.295227281, 4.315197587, 4.863288213, 4.502451331, 4.157415261, 4.283451753, 4.665802405, 4.508604987, 4.736001066]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 4003.759001
        return_std: 195.3653678
        mean_x_velocity: 4.465470031
        mean_length: 1000
        returns: [3938.976418, 3886.174119, 3982.963486, 4143.061496, 3737.301402, 3858.83621, 4352.5848, 3947.879912, 4329.848508, 3859.963666]
        x_velocities: [4.399056534, 4.349889784, 4.446535511, 4.604302914, 4.197172789, 4.317707551, 4.814529272, 4.408350209, 4.794933196, 4.322222553]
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
return_ratio: 0.768247808
correlation:
  pearson: 0.9941450753
  pearson_without_learner: 0.9995700805
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5606.869722, 49334.30103, 1000]
    - [expert_policy_rollouts, 5624.405185, 48757.56364, 1000]
    - [expert_policy_rollouts, 5616.655601, 48813.86693, 1000]
    - [expert_policy_rollouts, 5594.431746, 48993.86056, 1000]
    - [expert_policy_rollouts, 5691.660904, 50662.41498, 1000]
    - [expert_policy_rollouts, 5661.33955, 49771.95788, 1000]
    - [expert_policy_rollouts, 5553.067325, 48206.55111, 1000]
    - [expert_policy_rollouts, 5666.927337, 51407.51781, 1000]
    - [expert_policy_rollouts, 5653.474002, 50506.79618, 1000]
    - [expert_policy_rollouts, 5624.070541, 49678.82505, 1000]
    - [expert_policy_rollouts, 5616.549071, 50089.78157, 1000]
    - [expert_policy_rollouts, 5711.550922, 51929.81412, 1000]
    - [expert_policy_rollouts, 5670.81147, 50132.80963, 1000]
    - [expert_policy_rollouts, 5652.86555, 49297.96945, 1000]
    - [expert_policy_rollouts, 5683.53291, 51143.69997, 1000]
    - [expert_policy_rollouts, 5587.838547, 49243.91615, 1000]
    - [expert_policy_rollouts, 5657.098791, 49596.6444, 1000]
    - [expert_policy_rollouts, 5713.166104, 50944.83934, 1000]
    - [expert_policy_rollouts, 5620.013315, 49215.75222, 1000]
    - [expert_policy_rollouts, 5599.58568, 49210.67756, 1000]
    - [expert_policy_rollouts, 5777.899189, 53228.57994, 1000]
    - [expert_policy_rollouts, 5589.613914, 48909.54534, 1000]
    - [expert_policy_rollouts, 5663.894599, 50337.62001, 1000]
    - [expert_policy_rollouts, 5681.955439, 50625.99176, 1000]
    - [expert_policy_rollouts, 5491.572499, 46652.63629, 1000]
    - [expert_policy_rollouts, 5667.094429, 51432.0552, 1000]
    - [expert_policy_rollouts, 5609.370264, 48399.57923, 1000]
    - [expert_policy_rollouts, 5664.687068, 50159.93295, 1000]
    - [expert_policy_rollouts, 5643.495763, 49760.44773, 1000]
    - [expert_policy_rollouts, 5568.981601, 48720.43374, 1000]
    - [expert_policy_rollouts, 5703.370383, 50967.06694, 1000]
    - [expert_policy_rollouts, 5669.212104, 50588.13937, 1000]
    - [expert_policy_rollouts, 5636.828758, 49750.92593, 1000]
    - [expert_policy_rollouts, 5687.879326, 51055.76396, 1000]
    - [expert_policy_rollouts, 5571.773934, 47710.12948, 1000]
    - [expert_policy_rollouts, 5615.938274, 49347.94551, 1000]
    - [expert_policy_rollouts, 5565.794153, 48093.47934, 1000]
    - [expert_policy_rollouts, 5613.227516, 49321.09094, 1000]
    - [expert_policy_rollouts, 5674.989732, 51203.05642, 1000]
    - [expert_policy_rollouts, 5578.039538, 49015.12465, 1000]
    - [expert_policy_rollouts, 5679.422712, 50051.83789, 1000]
    - [expert_policy_rollouts, 5507.31518, 47682.82999, 1000]
    - [expert_policy_rollouts, 5682.240744, 51621.60405, 1000]
    - [expert_policy_rollouts, 5571.854482, 48662.3917, 1000]
    - [expert_policy_rollouts, 5616.011376, 49437.10763, 1000]
    - [expert_policy_rollouts, 5627.243964, 50354.15904, 1000]
    - [expert_policy_rollouts, 5551.539162, 47993.85462, 1000]
    - [expert_policy_rollouts, 5642.677896, 49877.0411, 1000]
    - [expert_policy_rollouts, 5675.702021, 50570.18795, 1000]
    - [expert_policy_rollouts, 5657.47645, 50632.70441, 1000]
    - [non_expert_demos, 2174.461132, -4149.848855, 1000]
    - [non_expert_demos, 2238.504833, -3804.804951, 1000]
    - [non_expert_demos, 2381.159331, -2338.672033, 1000]
    - [non_expert_demos, 2290.359535, -3218.157651, 1000]
    - [non_expert_demos, 2030.073683, -5438.749824, 1000]
    - [non_expert_demos, 2463.701224, -1637.664495, 1000]
    - [non_expert_demos, 2285.122749, -3256.885824, 1000]
    - [non_expert_demos, 2283.553456, -3276.459544, 1000]
    - [non_expert_demos, 2126.655732, -4644.4372, 1000]
    - [non_expert_demos, 2286.56797, -3184.053451, 1000]
    - [non_expert_demos, 2312.804213, -3010.000206, 1000]
    - [non_expert_demos, 2064.029238, -5075.194132, 1000]
    - [non_expert_demos, 2453.879998, -1862.193063, 1000]
    - [non_expert_demos, 1957.985227, -6059.250904, 1000]
    - [non_expert_demos, 2253.091117, -3352.391526, 1000]
    - [non_expert_demos, 2369.583829, -2510.33087, 1000]
    - [non_expert_demos, 2397.543881, -2320.202782, 1000]
    - [non_expert_demos, 2465.650439, -1717.724257, 1000]
    - [non_expert_demos, 2194.465919, -4222.657976, 1000]
    - [non_expert_demos, 2262.963228, -3502.627024, 1000]
    - [learner_rollouts, 3707.222207, 17967.56881, 1000]
    - [learner_rollouts, 4299.193222, 25437.13281, 1000]
    - [learner_rollouts, 3954.091243, 20614.93223, 1000]
    - [learner_rollouts, 4093.18842, 22772.11469, 1000]
    - [learner_rollouts, 4143.564096, 23617.34329, 1000]
    - [learner_rollouts, 3995.34621, 21242.37359, 1000]
    - [learner_rollouts, 4278.639254, 25721.67428, 1000]
    - [learner_rollouts, 3928.522629, 20131.65707, 1000]
    - [learner_rollouts, 4276.781145, 27105.17845, 1000]
    - [learner_rollouts, 4373.31144, 26924.63608, 1000]
    - [learner_rollouts, 3640.534428, 16576.89397, 1000]
    - [learner_rollouts, 4002.198031, 21328.07448, 1000]
    - [learner_rollouts, 4177.287195, 24580.41002, 1000]
    - [learner_rollouts, 3919.770784, 19983.65374, 1000]
    - [learner_rollouts, 4470.443067, 28089.05578, 1000]
    - [learner_rollouts, 3808.960128, 18694.40269, 1000]
    - [learner_rollouts, 4152.585855, 23271.45474, 1000]
    - [learner_rollouts, 4271.067788, 25328.12918, 1000]
    - [learner_rollouts, 3982.436023, 20668.07666, 1000]
    - [learner_rollouts, 4205.992166, 24750.64416, 1000]
    - [learner_rollouts, 3905.474139, 21889.40043, 1000]
    - [learner_rollouts, 4221.458917, 24522.36024, 1000]
    - [learner_rollouts, 4043.318014, 22233.79084, 1000]
    - [learner_rollouts, 4231.40256, 24799.20339, 1000]
    - [learner_rollouts, 4006.780508, 21937.96269, 1000]
    - [learner_rollouts, 4239.911545, 24696.97201, 1000]
    - [learner_rollouts, 3534.487003, 15748.42889, 1000]
    - [learner_rollouts, 4193.130565, 24599.75729, 1000]
    - [learner_rollouts, 4057.187494, 21940.31981, 1000]
    - [learner_rollouts, 3958.423346, 20601.02041, 1000]
    - [learner_rollouts, 3639.430931, 16468.58168, 1000]
    - [learner_rollouts, 4218.692185, 24337.75788, 1000]
    - [learner_rollouts, 1121.208772, -10876.3371, 1000]
    - [learner_rollouts, 4020.44134, 22150.21571, 1000]
    - [learner_rollouts, 3971.3421, 20973.54116, 1000]
    - [learner_rollouts, 4330.522532, 26190.45448, 1000]
    - [learner_rollouts, 4344.290803, 26621.77766, 1000]
    - [learner_rollouts, 4375.301891, 27168.82533, 1000]
    - [learner_rollouts, 4108.565488, 23298.98399, 1000]
    - [learner_rollouts, 3839.646405, 19932.06202, 1000]
    - [learner_rollouts, 4034.308394, 21937.68044, 1000]
    - [learner_rollouts, 4057.143867, 22316.23526, 1000]
    - [learner_rollouts, 4234.218783, 25246.82431, 1000]
    - [learner_rollouts, 4183.716661, 23830.74925, 1000]
    - [learner_rollouts, 4134.783933, 23810.45616, 1000]
    - [learner_rollouts, 4059.62586, 21850.52728, 1000]
    - [learner_rollouts, 4230.471574, 24673.74012, 1000]
    - [learner_rollouts, 4221.371395, 24687.02573, 1000]
    - [learner_rollouts, 4461.938853, 29235.66255, 1000]
    - [learner_rollouts, 4097.421712, 23413.09711, 1000]
    - [learner_rollouts, 3220.235703, 13066.67624, 1000]
    - [learner_rollouts, 4131.474059, 23548.92585, 1000]
    - [learner_rollouts, 4361.440279, 27090.52364, 1000]
    - [learner_rollouts, 3551.626337, 15516.35292, 1000]
    - [learner_rollouts, 3891.478443, 19642.90208, 1000]
    - [learner_rollouts, 4136.258233, 23397.3394, 1000]
    - [learner_rollouts, 1212.912423, -9542.553373, 1000]
    - [learner_rollouts, 3938.52914, 20305.18918, 1000]
    - [learner_rollouts, 4366.952754, 27304.07349, 1000]
    - [learner_rollouts, 4075.743099, 22518.80215, 1000]
    - [learner_rollouts, 3947.037819, 20816.18974, 1000]
    - [learner_rollouts, 4082.59592, 22318.58084, 1000]
    - [learner_rollouts, 4148.020699, 23789.43583, 1000]
    - [learner_rollouts, 4059.993139, 22177.48709, 1000]
    - [learner_rollouts, 4340.871334, 26397.1313, 1000]
    - [learner_rollouts, 3043.663736, 11267.76596, 1000]
    - [learner_rollouts, 3945.908548, 20629.77234, 1000]
    - [learner_rollouts, 3804.257602, 18990.42938, 1000]
    - [learner_rollouts, 4100.002689, 23096.07952, 1000]
    - [learner_rollouts, 4096.039856, 23237.3487, 1000]
    - [learner_rollouts, 3928.190557, 20540.88597, 1000]
    - [learner_rollouts, 4306.206514, 25964.10355, 1000]
    - [learner_rollouts, 4160.914815, 23463.48097, 1000]
    - [learner_rollouts, 4258.675211, 25077.81812, 1000]
    - [learner_rollouts, 4384.203274, 27306.33229, 1000]
    - [learner_rollouts, 4308.304418, 25973.76251, 1000]
    - [learner_rollouts, 4397.691066, 27244.78526, 1000]
    - [learner_rollouts, 4155.740725, 24325.5153, 1000]
    - [learner_rollouts, 4169.603051, 23673.30465, 1000]
    - [learner_rollouts, 4099.418798, 23177.0902, 1000]
wasserstein:
  w1: 0.9905541181
  w2: 1.019918808
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 12.93156992

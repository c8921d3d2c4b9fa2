# treward evaluate --reward /work/main/runs/ablation_half_cheetah_quick/zscore/reward.yaml --policy /work/main/runs/ablation_half_cheetah_quick/zscore/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: 0.1888*bshin - 0.4617*fshin + 10.47*rootx_vel + 6.775*bshin*fshin - 0.5282*bshin*rootx_vel - 0.46*fshin*rootx_vel + 2.559*bshin*fshin*rootx_vel + 0.3266*bthigh - 5.625*bthigh*fshin + 0.02309*bthigh*rootx_vel - 2.211*bthigh*fshin*rootx_vel + 0.5136*ffoot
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
  policy_file: /work/main/runs/ablation_half_cheetah_quick/zscore/policy.bin
  pooled:
    episodes: 30
    return_mean: 2973.095088
    return_std: 464.3576893
    mean_x_velocity: 3.395407624
    mean_length: 1000
  std_of_seed_means: 129.3422245
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3069.441452
        return_std: 167.325629
        mean_x_velocity: 3.493398388
        mean_length: 1000
        returns: [3099.719872, 3463.641475, 2998.723893, 2947.33948, 2979.624635, 3085.928414, 3056.753243, 3263.3227, 2895.748504, 2903.612306]
        x_velocities: [3.524480963, 3.893742429, 3.427300614, 3.370005491, 3.402982793, 3.506075295, 3.48100946, 3.688584919, 3.313924387, 3.325877531]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2790.266234
        return_std: 737.2337591
        mean_x_velocity: 3.209431592
        mean_length: 1000
        returns: [2918.165903, 3347.941609, 3118.714565, 2653.073707, 2992.094105, 2979.341755, 3055.433562, 3064.514692, 3136.925263, 636.4571763]
        x_velocities: [3.338813765, 3.774606166, 3.542264318, 3.070017856, 3.41310695, 3.402279852, 3.481137945, 3.49316176, 3.562008933, 1.016918378]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3059.57758
        return_std: 158.6961753
        mean_x_velocity: 3.483392892
        mean_length: 1000
        returns: [3387.202367, 3143.113927, 2960.413413, 2957.590295, 2963.457196, 2999.780904, 3293.814519, 3078.369805, 2938.395237, 2873.638134]
        x_velocities: [3.811410881, 3.570095416, 3.387146271, 3.381189118, 3.384301884, 3.423177344, 3.717739275, 3.506099459, 3.357877864, 3.29489141]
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
return_ratio: 0.5652088632
correlation:
  pearson: 0.9958263295
  pearson_without_learner: 0.9998935297
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5606.869722, 16931.82483, 1000]
    - [expert_policy_rollouts, 5624.405185, 16596.77523, 1000]
    - [expert_policy_rollouts, 5616.655601, 16440.20809, 1000]
    - [expert_policy_rollouts, 5594.431746, 16323.22303, 1000]
    - [expert_policy_rollouts, 5691.660904, 17822.72133, 1000]
    - [expert_policy_rollouts, 5661.33955, 17130.86387, 1000]
    - [expert_policy_rollouts, 5553.067325, 15846.32703, 1000]
    - [expert_policy_rollouts, 5666.927337, 17589.49932, 1000]
    - [expert_policy_rollouts, 5653.474002, 17466.75499, 1000]
    - [expert_policy_rollouts, 5624.070541, 17076.25976, 1000]
    - [expert_policy_rollouts, 5616.549071, 16912.28298, 1000]
    - [expert_policy_rollouts, 5711.550922, 18136.69398, 1000]
    - [expert_policy_rollouts, 5670.81147, 17376.57393, 1000]
    - [expert_policy_rollouts, 5652.86555, 17008.47407, 1000]
    - [expert_policy_rollouts, 5683.53291, 17643.8511, 1000]
    - [expert_policy_rollouts, 5587.838547, 16355.08914, 1000]
    - [expert_policy_rollouts, 5657.098791, 16986.13578, 1000]
    - [expert_policy_rollouts, 5713.166104, 17798.05694, 1000]
    - [expert_policy_rollouts, 5620.013315, 16535.68422, 1000]
    - [expert_policy_rollouts, 5599.58568, 16562.48618, 1000]
    - [expert_policy_rollouts, 5777.899189, 18995.36945, 1000]
    - [expert_policy_rollouts, 5589.613914, 16384.22892, 1000]
    - [expert_policy_rollouts, 5663.894599, 17288.53823, 1000]
    - [expert_policy_rollouts, 5681.955439, 17491.64656, 1000]
    - [expert_policy_rollouts, 5491.572499, 15015.00058, 1000]
    - [expert_policy_rollouts, 5667.094429, 17563.01638, 1000]
    - [expert_policy_rollouts, 5609.370264, 16382.15556, 1000]
    - [expert_policy_rollouts, 5664.687068, 17424.08609, 1000]
    - [expert_policy_rollouts, 5643.495763, 17010.16531, 1000]
    - [expert_policy_rollouts, 5568.981601, 16292.62339, 1000]
    - [expert_policy_rollouts, 5703.370383, 17867.22195, 1000]
    - [expert_policy_rollouts, 5669.212104, 17330.99542, 1000]
    - [expert_policy_rollouts, 5636.828758, 16909.89122, 1000]
    - [expert_policy_rollouts, 5687.879326, 17697.91587, 1000]
    - [expert_policy_rollouts, 5571.773934, 15918.14856, 1000]
    - [expert_policy_rollouts, 5615.938274, 16707.64524, 1000]
    - [expert_policy_rollouts, 5565.794153, 16070.66583, 1000]
    - [expert_policy_rollouts, 5613.227516, 16749.48566, 1000]
    - [expert_policy_rollouts, 5674.989732, 17625.72741, 1000]
    - [expert_policy_rollouts, 5578.039538, 16477.02106, 1000]
    - [expert_policy_rollouts, 5679.422712, 17225.99098, 1000]
    - [expert_policy_rollouts, 5507.31518, 15560.14151, 1000]
    - [expert_policy_rollouts, 5682.240744, 17906.49085, 1000]
    - [expert_policy_rollouts, 5571.854482, 16271.63679, 1000]
    - [expert_policy_rollouts, 5616.011376, 16814.11815, 1000]
    - [expert_policy_rollouts, 5627.243964, 17052.47099, 1000]
    - [expert_policy_rollouts, 5551.539162, 16064.3428, 1000]
    - [expert_policy_rollouts, 5642.677896, 17154.82234, 1000]
    - [expert_policy_rollouts, 5675.702021, 17573.02808, 1000]
    - [expert_policy_rollouts, 5657.47645, 17319.4114, 1000]
    - [non_expert_demos, 2174.461132, -26603.20793, 1000]
    - [non_expert_demos, 2238.504833, -26125.07387, 1000]
    - [non_expert_demos, 2381.159331, -24635.52569, 1000]
    - [non_expert_demos, 2290.359535, -25479.39729, 1000]
    - [non_expert_demos, 2030.073683, -27901.21879, 1000]
    - [non_expert_demos, 2463.701224, -23871.74315, 1000]
    - [non_expert_demos, 2285.122749, -25631.68722, 1000]
    - [non_expert_demos, 2283.553456, -25764.06532, 1000]
    - [non_expert_demos, 2126.655732, -27006.26751, 1000]
    - [non_expert_demos, 2286.56797, -25560.43341, 1000]
    - [non_expert_demos, 2312.804213, -25377.09055, 1000]
    - [non_expert_demos, 2064.029238, -27663.86509, 1000]
    - [non_expert_demos, 2453.879998, -24018.3125, 1000]
    - [non_expert_demos, 1957.985227, -28690.3504, 1000]
    - [non_expert_demos, 2253.091117, -25870.34844, 1000]
    - [non_expert_demos, 2369.583829, -24606.34169, 1000]
    - [non_expert_demos, 2397.543881, -24506.96713, 1000]
    - [non_expert_demos, 2465.650439, -23852.00724, 1000]
    - [non_expert_demos, 2194.465919, -26559.41764, 1000]
    - [non_expert_demos, 2262.963228, -25830.70145, 1000]
    - [learner_rollouts, 3000.237572, -15650.02453, 1000]
    - [learner_rollouts, 3198.455807, -13165.86061, 1000]
    - [learner_rollouts, 3242.726717, -12346.03963, 1000]
    - [learner_rollouts, 3098.817295, -14207.5977, 1000]
    - [learner_rollouts, 2981.785366, -15790.54171, 1000]
    - [learner_rollouts, 3328.81881, -11358.72667, 1000]
    - [learner_rollouts, 2817.796299, -17529.55226, 1000]
    - [learner_rollouts, 2849.102887, -17349.82695, 1000]
    - [learner_rollouts, 3359.650055, -11204.70562, 1000]
    - [learner_rollouts, 2996.49445, -15591.44469, 1000]
    - [learner_rollouts, 2646.894873, -19469.2573, 1000]
    - [learner_rollouts, 3030.875514, -15120.58955, 1000]
    - [learner_rollouts, 2999.475596, -15661.62445, 1000]
    - [learner_rollouts, 3137.241187, -13987.48094, 1000]
    - [learner_rollouts, 3171.281004, -13211.24783, 1000]
    - [learner_rollouts, 3148.97966, -14164.48159, 1000]
    - [learner_rollouts, 716.6301171, -30079.80915, 1000]
    - [learner_rollouts, 2896.905627, -16764.59989, 1000]
    - [learner_rollouts, 2912.102824, -16731.16661, 1000]
    - [learner_rollouts, 2901.156332, -16770.122, 1000]
    - [learner_rollouts, 3216.440763, -12671.08266, 1000]
    - [learner_rollouts, 2998.485421, -15647.33039, 1000]
    - [learner_rollouts, 3002.813208, -15790.39213, 1000]
    - [learner_rollouts, 3078.285625, -14569.50161, 1000]
    - [learner_rollouts, 3269.144491, -12224.36114, 1000]
    - [learner_rollouts, 3023.774595, -15425.51176, 1000]
    - [learner_rollouts, 3116.109616, -14188.29995, 1000]
    - [learner_rollouts, 2993.752661, -15761.98546, 1000]
    - [learner_rollouts, 3003.672757, -15472.01192, 1000]
    - [learner_rollouts, 2980.07936, -15931.43508, 1000]
    - [learner_rollouts, 3046.263709, -15179.45934, 1000]
    - [learner_rollouts, 3462.125658, -9438.161032, 1000]
    - [learner_rollouts, 3113.977883, -13995.75045, 1000]
    - [learner_rollouts, 3383.016042, -10619.12449, 1000]
    - [learner_rollouts, 3060.025594, -14799.27362, 1000]
    - [learner_rollouts, 3131.584408, -13794.60539, 1000]
    - [learner_rollouts, 3107.604734, -14103.55301, 1000]
    - [learner_rollouts, 2999.509048, -15467.38665, 1000]
    - [learner_rollouts, 3313.727772, -11441.45715, 1000]
    - [learner_rollouts, 2997.423912, -15742.6991, 1000]
    - [learner_rollouts, 2981.539473, -15803.2424, 1000]
    - [learner_rollouts, 3310.744754, -11702.56542, 1000]
    - [learner_rollouts, 3172.675724, -13556.86511, 1000]
    - [learner_rollouts, 2792.446128, -18388.05197, 1000]
    - [learner_rollouts, 3106.088189, -14076.01944, 1000]
    - [learner_rollouts, 3157.958997, -13766.91257, 1000]
    - [learner_rollouts, 2919.41869, -16826.33616, 1000]
    - [learner_rollouts, 2815.453095, -17792.72506, 1000]
    - [learner_rollouts, 3063.920349, -14770.88371, 1000]
    - [learner_rollouts, 3014.406919, -15486.24555, 1000]
    - [learner_rollouts, 3022.599461, -15443.1712, 1000]
    - [learner_rollouts, 3159.935616, -13598.81837, 1000]
    - [learner_rollouts, 3238.800028, -12809.27311, 1000]
    - [learner_rollouts, 2701.063555, -19597.76847, 1000]
    - [learner_rollouts, 3072.963948, -14879.94919, 1000]
    - [learner_rollouts, 3347.26106, -11286.67848, 1000]
    - [learner_rollouts, 3039.76636, -15083.54678, 1000]
    - [learner_rollouts, 3127.008755, -14045.89081, 1000]
    - [learner_rollouts, 2912.13687, -16763.2575, 1000]
    - [learner_rollouts, 2868.841697, -17315.86727, 1000]
    - [learner_rollouts, 2879.581783, -16965.83972, 1000]
    - [learner_rollouts, 2931.222222, -16339.44453, 1000]
    - [learner_rollouts, 3175.298127, -13155.7288, 1000]
    - [learner_rollouts, 3169.445876, -13135.58314, 1000]
    - [learner_rollouts, 2594.719359, -20680.01446, 1000]
    - [learner_rollouts, 3034.983294, -15287.98997, 1000]
    - [learner_rollouts, 1150.341546, -26823.07352, 1000]
    - [learner_rollouts, 2790.472249, -18434.27138, 1000]
    - [learner_rollouts, 2702.511746, -19393.82811, 1000]
    - [learner_rollouts, 3421.654486, -10368.01592, 1000]
    - [learner_rollouts, 2986.459494, -15565.52812, 1000]
    - [learner_rollouts, 3102.01022, -14200.63528, 1000]
    - [learner_rollouts, 2912.806268, -16335.22177, 1000]
    - [learner_rollouts, 3138.175638, -13964.41375, 1000]
    - [learner_rollouts, 3109.537238, -14364.36022, 1000]
    - [learner_rollouts, 3078.718358, -14592.62227, 1000]
    - [learner_rollouts, 3257.154618, -12022.44656, 1000]
    - [learner_rollouts, 2825.436754, -17873.72681, 1000]
    - [learner_rollouts, 3051.173467, -14847.19176, 1000]
    - [learner_rollouts, 2850.134928, -17625.16896, 1000]
wasserstein:
  w1: 5.669189395
  w2: 6.502469603
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 14.53082039

# treward evaluate --reward runs/hc_bf16_seed0/reward.yaml --policy runs/hc_bf16_seed0/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
ground_truth: true
reward_expression: 57.01*rootx_vel - 0.7249*rooty_vel + 0.7174*ffoot_vel - 35.93*rootx_vel*rooty_vel - 38.5*rootx_vel*ffoot_vel + 12.45*rooty_vel*ffoot_vel - 60.73*rootx_vel*rooty_vel*ffoot_vel - 5.507*ffoot + 15.89*ffoot*rootx_vel + 57.52*rootx_vel^2 + 13.44*ffoot*rootx_vel^2 + 151.1*rootx_vel^3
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
  policy_file: runs/hc_bf16_seed0/policy.bin
  pooled:
    episodes: 5
    return_mean: 5206.24062
    return_std: 47.95512863
    mean_x_velocity: 5.6049068
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 5206.24062
        return_std: 47.95512863
        mean_x_velocity: 5.6049068
        mean_length: 1000
        returns: [5268.57814, 5192.123376, 5140.728354, 5176.338947, 5253.434282]
        x_velocities: [5.668423305, 5.594573846, 5.540525727, 5.570966859, 5.650044263]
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
return_ratio: 0.98974747
learned_return_gap: -918.8816124
correlation:
  pearson: 0.996720522
  pearson_without_learner: 0.9994786911
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5158.480718, 36106.48913, 1000]
    - [expert_policy_rollouts, 5306.190186, 39563.81799, 1000]
    - [expert_policy_rollouts, 5278.266894, 38898.18457, 1000]
    - [expert_policy_rollouts, 5289.237166, 39055.64249, 1000]
    - [expert_policy_rollouts, 5317.234586, 39779.01951, 1000]
    - [expert_policy_rollouts, 5295.697117, 39466.99591, 1000]
    - [expert_policy_rollouts, 5280.064495, 39085.11236, 1000]
    - [expert_policy_rollouts, 5195.109626, 37417.38604, 1000]
    - [expert_policy_rollouts, 5286.812342, 39484.51167, 1000]
    - [expert_policy_rollouts, 5168.657179, 36907.66896, 1000]
    - [expert_policy_rollouts, 5225.300539, 37558.88557, 1000]
    - [expert_policy_rollouts, 5264.485501, 38591.70079, 1000]
    - [expert_policy_rollouts, 5314.265324, 39777.86836, 1000]
    - [expert_policy_rollouts, 5262.925005, 38891.19463, 1000]
    - [expert_policy_rollouts, 5243.367916, 38534.11645, 1000]
    - [expert_policy_rollouts, 5316.509326, 39785.94192, 1000]
    - [expert_policy_rollouts, 5313.257801, 39693.82044, 1000]
    - [expert_policy_rollouts, 5312.836186, 39968.38867, 1000]
    - [expert_policy_rollouts, 5296.165388, 39315.89031, 1000]
    - [expert_policy_rollouts, 5221.650454, 37608.28687, 1000]
    - [expert_policy_rollouts, 5304.250631, 39449.04347, 1000]
    - [expert_policy_rollouts, 5336.449396, 40246.52289, 1000]
    - [expert_policy_rollouts, 5354.515982, 40667.6514, 1000]
    - [expert_policy_rollouts, 5252.57395, 38492.23875, 1000]
    - [expert_policy_rollouts, 5168.702374, 36902.07047, 1000]
    - [expert_policy_rollouts, 5190.24278, 36970.49917, 1000]
    - [expert_policy_rollouts, 5141.616356, 35654.19737, 1000]
    - [expert_policy_rollouts, 5247.755739, 38205.88268, 1000]
    - [expert_policy_rollouts, 5309.388735, 39725.72416, 1000]
    - [expert_policy_rollouts, 5077.423717, 34659.2429, 1000]
    - [expert_policy_rollouts, 5157.361586, 36282.28502, 1000]
    - [expert_policy_rollouts, 5283.078346, 39013.14704, 1000]
    - [expert_policy_rollouts, 5244.460619, 38078.71305, 1000]
    - [expert_policy_rollouts, 5291.260235, 39496.7477, 1000]
    - [expert_policy_rollouts, 5324.267012, 40543.89373, 1000]
    - [expert_policy_rollouts, 5251.785721, 38313.00951, 1000]
    - [expert_policy_rollouts, 5142.360501, 36113.07089, 1000]
    - [expert_policy_rollouts, 5312.519021, 39566.97144, 1000]
    - [expert_policy_rollouts, 5200.854437, 37589.41216, 1000]
    - [expert_policy_rollouts, 5230.06777, 38237.72064, 1000]
    - [expert_policy_rollouts, 5107.340802, 35225.12705, 1000]
    - [expert_policy_rollouts, 5261.05288, 38561.53268, 1000]
    - [expert_policy_rollouts, 5337.75069, 40340.2901, 1000]
    - [expert_policy_rollouts, 5243.775144, 38148.4761, 1000]
    - [expert_policy_rollouts, 5273.006623, 38874.19617, 1000]
    - [expert_policy_rollouts, 5313.206934, 39498.98681, 1000]
    - [expert_policy_rollouts, 5329.450493, 40032.35, 1000]
    - [expert_policy_rollouts, 5283.946638, 39197.26107, 1000]
    - [expert_policy_rollouts, 5348.098479, 40780.03989, 1000]
    - [expert_policy_rollouts, 5249.163321, 38186.41039, 1000]
    - [non_expert_demos, 2174.461132, -3704.86726, 1000]
    - [non_expert_demos, 2238.504833, -3291.76726, 1000]
    - [non_expert_demos, 2381.159331, -1966.512012, 1000]
    - [non_expert_demos, 2290.359535, -2828.501061, 1000]
    - [non_expert_demos, 2030.073683, -4968.024698, 1000]
    - [non_expert_demos, 2463.701224, -1211.521113, 1000]
    - [non_expert_demos, 2285.122749, -2892.654148, 1000]
    - [non_expert_demos, 2283.553456, -2753.64976, 1000]
    - [non_expert_demos, 2126.655732, -3999.577482, 1000]
    - [non_expert_demos, 2286.56797, -2687.762282, 1000]
    - [non_expert_demos, 2312.804213, -2568.841175, 1000]
    - [non_expert_demos, 2064.029238, -4749.572112, 1000]
    - [non_expert_demos, 2453.879998, -1298.651612, 1000]
    - [non_expert_demos, 1957.985227, -5701.639019, 1000]
    - [non_expert_demos, 2253.091117, -3087.313436, 1000]
    - [non_expert_demos, 2369.583829, -1971.54765, 1000]
    - [non_expert_demos, 2397.543881, -1806.254157, 1000]
    - [non_expert_demos, 2465.650439, -1132.145129, 1000]
    - [non_expert_demos, 2194.465919, -3531.990825, 1000]
    - [non_expert_demos, 2262.963228, -3111.479967, 1000]
    - [learner_rollouts, 5304.85862, 42201.90228, 1000]
    - [learner_rollouts, 5163.578265, 38436.26564, 1000]
    - [learner_rollouts, 5406.789097, 44167.26994, 1000]
    - [learner_rollouts, 5071.579012, 36532.50077, 1000]
    - [learner_rollouts, 5107.860414, 37165.11206, 1000]
    - [learner_rollouts, 5115.213431, 37911.16529, 1000]
    - [learner_rollouts, 5329.827815, 42770.78692, 1000]
    - [learner_rollouts, 5255.249674, 41137.68963, 1000]
    - [learner_rollouts, 5123.261033, 37866.00743, 1000]
    - [learner_rollouts, 5222.933439, 40187.85264, 1000]
    - [learner_rollouts, 5244.558654, 40861.2129, 1000]
    - [learner_rollouts, 5264.141225, 41134.21053, 1000]
    - [learner_rollouts, 5349.870726, 42778.09872, 1000]
    - [learner_rollouts, 5349.963728, 42864.93444, 1000]
    - [learner_rollouts, 5418.344682, 44340.44511, 1000]
    - [learner_rollouts, 5164.764664, 38930.47043, 1000]
    - [learner_rollouts, 5066.615719, 36599.62186, 1000]
    - [learner_rollouts, 5222.397382, 39863.77788, 1000]
    - [learner_rollouts, 5214.398434, 40033.1366, 1000]
    - [learner_rollouts, 5138.339631, 38235.31738, 1000]
    - [learner_rollouts, 5207.003248, 39734.30687, 1000]
    - [learner_rollouts, 5137.081641, 38205.14991, 1000]
    - [learner_rollouts, 5047.034648, 35473.019, 1000]
    - [learner_rollouts, 5327.943036, 42781.66307, 1000]
    - [learner_rollouts, 5148.551263, 37984.63709, 1000]
    - [learner_rollouts, 5278.849538, 41050.63276, 1000]
    - [learner_rollouts, 5383.776345, 44337.69659, 1000]
    - [learner_rollouts, 5256.899913, 40791.65531, 1000]
    - [learner_rollouts, 5169.49476, 39532.69406, 1000]
    - [learner_rollouts, 5269.790408, 41099.22948, 1000]
    - [learner_rollouts, 5037.197585, 36209.51427, 1000]
    - [learner_rollouts, 5330.066545, 42328.81767, 1000]
    - [learner_rollouts, 5056.202323, 36513.51132, 1000]
    - [learner_rollouts, 5205.471313, 39423.41451, 1000]
    - [learner_rollouts, 5286.79281, 40992.65889, 1000]
    - [learner_rollouts, 5206.578653, 39297.16149, 1000]
    - [learner_rollouts, 5258.606276, 41223.15919, 1000]
    - [learner_rollouts, 5145.863661, 38396.8917, 1000]
    - [learner_rollouts, 5251.94821, 40880.20976, 1000]
    - [learner_rollouts, 5244.239718, 41624.76557, 1000]
    - [learner_rollouts, 5102.38835, 37047.83095, 1000]
    - [learner_rollouts, 5143.978373, 38120.06989, 1000]
    - [learner_rollouts, 5188.483496, 39302.4901, 1000]
    - [learner_rollouts, 5285.143283, 41057.69786, 1000]
    - [learner_rollouts, 5146.482662, 38947.04776, 1000]
    - [learner_rollouts, 5364.752175, 43241.94329, 1000]
    - [learner_rollouts, 5109.127153, 37268.06661, 1000]
    - [learner_rollouts, 5073.314897, 37151.07532, 1000]
    - [learner_rollouts, 5087.605261, 36870.08745, 1000]
    - [learner_rollouts, 5123.942493, 38060.62963, 1000]
    - [learner_rollouts, 5103.560449, 37930.8211, 1000]
    - [learner_rollouts, 5050.802892, 35963.15548, 1000]
    - [learner_rollouts, 4996.759738, 34802.24426, 1000]
    - [learner_rollouts, 5308.711339, 42280.63898, 1000]
    - [learner_rollouts, 5078.940661, 36795.9166, 1000]
    - [learner_rollouts, 5199.786172, 39909.50699, 1000]
    - [learner_rollouts, 5207.688325, 39538.64712, 1000]
    - [learner_rollouts, 5150.403755, 38057.78158, 1000]
    - [learner_rollouts, 4941.519958, 33721.29545, 1000]
    - [learner_rollouts, 5269.481158, 40696.79738, 1000]
    - [learner_rollouts, 5223.514793, 39676.51562, 1000]
    - [learner_rollouts, 5194.438642, 39229.07189, 1000]
    - [learner_rollouts, 5302.868643, 42178.37212, 1000]
    - [learner_rollouts, 5149.5536, 38749.67295, 1000]
    - [learner_rollouts, 5062.975414, 36457.03496, 1000]
    - [learner_rollouts, 5281.891689, 41648.5317, 1000]
    - [learner_rollouts, 5281.902565, 41717.35697, 1000]
    - [learner_rollouts, 5129.151533, 37902.44577, 1000]
    - [learner_rollouts, 5391.825282, 44318.72279, 1000]
    - [learner_rollouts, 5130.713243, 37495.94774, 1000]
    - [learner_rollouts, 5449.394191, 45340.1809, 1000]
    - [learner_rollouts, 5240.359441, 40089.67455, 1000]
    - [learner_rollouts, 5051.388118, 35889.95118, 1000]
    - [learner_rollouts, 5100.409122, 37105.50905, 1000]
    - [learner_rollouts, 5164.929203, 38785.49347, 1000]
    - [learner_rollouts, 5291.66887, 41545.59475, 1000]
    - [learner_rollouts, 5189.319735, 38922.38712, 1000]
    - [learner_rollouts, 5284.917803, 41817.08973, 1000]
    - [learner_rollouts, 5080.490054, 36581.95629, 1000]
    - [learner_rollouts, 5124.091387, 37636.62861, 1000]
wasserstein:
  w1: 0.5428563026
  w2: 0.5733703467
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 7.461981752

# treward evaluate --reward runs/hc_bf16_seed2/reward.yaml --policy runs/hc_bf16_seed2/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
ground_truth: true
reward_expression: 67.31*rootx_vel - 1.643*rooty_vel + 0.9103*ffoot_vel - 31.2*rootx_vel*rooty_vel - 53.54*rootx_vel*ffoot_vel - 29.57*rooty_vel*ffoot_vel - 70.77*rootx_vel*rooty_vel*ffoot_vel - 6.23*ffoot + 26.08*ffoot*rootx_vel + 65.45*rootx_vel^2 + 39.26*ffoot*rootx_vel^2 + 177.3*rootx_vel^3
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
  policy_file: runs/hc_bf16_seed2/policy.bin
  pooled:
    episodes: 30
    return_mean: 5398.322396
    return_std: 100.3414554
    mean_x_velocity: 5.811972795
    mean_length: 1000
  std_of_seed_means: 41.51516578
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 5353.664269
        return_std: 98.24215
        mean_x_velocity: 5.766913886
        mean_length: 1000
        returns: [5524.96229, 5323.721768, 5273.143636, 5439.424527, 5399.524692, 5397.084876, 5398.422998, 5215.648239, 5375.163434, 5189.54623]
        x_velocities: [5.942034125, 5.741327046, 5.681630281, 5.854349247, 5.812024074, 5.809087592, 5.810302108, 5.629809539, 5.78721441, 5.601360437]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 5453.659069
        return_std: 74.88373424
        mean_x_velocity: 5.86774477
        mean_length: 1000
        returns: [5616.893868, 5478.263449, 5454.489699, 5456.479807, 5483.330317, 5408.14469, 5445.736303, 5408.150164, 5482.723246, 5302.379142]
        x_velocities: [6.032977401, 5.893002079, 5.868831029, 5.87229677, 5.89715604, 5.821075193, 5.858542099, 5.824041316, 5.896072894, 5.713452875]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 5387.643851
        return_std: 98.87164583
        mean_x_velocity: 5.80125973
        mean_length: 1000
        returns: [5369.648783, 5432.235843, 5447.100001, 5605.752711, 5267.786514, 5234.569189, 5338.423964, 5445.16262, 5364.181905, 5371.576977]
        x_velocities: [5.782505947, 5.84717048, 5.860038211, 6.018804352, 5.67486275, 5.649307441, 5.753472676, 5.861026011, 5.778443079, 5.78696635]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/half_cheetah_expert.bin
  pooled:
    episodes: 30
    return_mean: 5638.136675
    return_std: 62.09803982
    mean_x_velocity: 6.056317088
    mean_length: 1000
  std_of_seed_means: 29.96361454
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 5651.374388
        return_std: 56.24494592
        mean_x_velocity: 6.069762902
        mean_length: 1000
        returns: [5676.593811, 5643.318807, 5496.999396, 5622.574324, 5657.449815, 5700.364115, 5682.694881, 5687.123737, 5655.784072, 5690.840922]
        x_velocities: [6.095223524, 6.061172098, 5.914002176, 6.039285093, 6.080414131, 6.116858028, 6.101440383, 6.105378677, 6.074576736, 6.109278173]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 5596.656673
        return_std: 41.47044008
        mean_x_velocity: 6.014246604
        mean_length: 1000
        returns: [5576.627735, 5612.168546, 5536.456805, 5562.307594, 5640.456278, 5586.047166, 5612.113418, 5664.252791, 5539.253869, 5636.882523]
        x_velocities: [5.990944153, 6.029763131, 5.954547227, 5.978321094, 6.062438574, 6.004288572, 6.028139615, 6.082491136, 5.959299591, 6.052232947]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 5666.378965
        return_std: 63.18032699
        mean_x_velocity: 6.084941756
        mean_length: 1000
        returns: [5664.658684, 5593.942654, 5787.609218, 5549.674952, 5664.470317, 5666.862458, 5693.29053, 5699.941627, 5718.788679, 5624.550528]
        x_velocities: [6.085056786, 6.012900454, 6.206409823, 5.967540482, 6.08554525, 6.083151343, 6.110857548, 6.119938661, 6.13742603, 6.040591188]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 100
  return_mean: 5260.170677
  return_std: 68.52549585
expert_reference: expert_demos
expert_return: 5260.170677
return_ratio: 1.026263733
learned_return_gap: -7309.624885
correlation:
  pearson: 0.999007827
  pearson_without_learner: 0.9994688123
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 57884.2349, 1000]
    - [expert_policy_rollouts, 5516.444315, 54586.73755, 1000]
    - [expert_policy_rollouts, 5705.221824, 60939.67198, 1000]
    - [expert_policy_rollouts, 5535.580375, 55188.38842, 1000]
    - [expert_policy_rollouts, 5693.466849, 59877.5566, 1000]
    - [expert_policy_rollouts, 5525.734575, 55023.13633, 1000]
    - [expert_policy_rollouts, 5495.14379, 54604.12054, 1000]
    - [expert_policy_rollouts, 5663.237617, 59825.90388, 1000]
    - [expert_policy_rollouts, 5574.007402, 56526.66788, 1000]
    - [expert_policy_rollouts, 5575.568602, 56524.68498, 1000]
    - [expert_policy_rollouts, 5382.354018, 50728.0987, 1000]
    - [expert_policy_rollouts, 5637.947771, 58718.63067, 1000]
    - [expert_policy_rollouts, 5633.585168, 58209.95284, 1000]
    - [expert_policy_rollouts, 5714.946025, 60464.18955, 1000]
    - [expert_policy_rollouts, 5591.384995, 57570.14855, 1000]
    - [expert_policy_rollouts, 5620.163879, 57728.05136, 1000]
    - [expert_policy_rollouts, 5685.453349, 60285.8484, 1000]
    - [expert_policy_rollouts, 5700.89128, 60289.08156, 1000]
    - [expert_policy_rollouts, 5620.805973, 58022.00488, 1000]
    - [expert_policy_rollouts, 5675.758826, 59955.09204, 1000]
    - [expert_policy_rollouts, 5658.891706, 59138.04021, 1000]
    - [expert_policy_rollouts, 5682.468694, 59962.11894, 1000]
    - [expert_policy_rollouts, 5630.423941, 58448.33611, 1000]
    - [expert_policy_rollouts, 5615.643035, 57886.25157, 1000]
    - [expert_policy_rollouts, 5527.276105, 55375.75964, 1000]
    - [expert_policy_rollouts, 5542.543462, 55570.3166, 1000]
    - [expert_policy_rollouts, 5606.505707, 57604.21774, 1000]
    - [expert_policy_rollouts, 5593.955701, 57278.77924, 1000]
    - [expert_policy_rollouts, 5660.693622, 59001.44492, 1000]
    - [expert_policy_rollouts, 5607.383154, 58047.64346, 1000]
    - [expert_policy_rollouts, 5701.912259, 60184.84237, 1000]
    - [expert_policy_rollouts, 5587.315214, 57288.17176, 1000]
    - [expert_policy_rollouts, 5580.017276, 56644.16337, 1000]
    - [expert_policy_rollouts, 5577.410829, 56132.82774, 1000]
    - [expert_policy_rollouts, 5658.118261, 58970.20461, 1000]
    - [expert_policy_rollouts, 5626.344991, 58148.2448, 1000]
    - [expert_policy_rollouts, 5572.835391, 56532.18912, 1000]
    - [expert_policy_rollouts, 5649.156632, 58874.07315, 1000]
    - [expert_policy_rollouts, 5675.92379, 59913.91947, 1000]
    - [expert_policy_rollouts, 5651.796395, 59206.63672, 1000]
    - [expert_policy_rollouts, 5651.299773, 59061.5817, 1000]
    - [expert_policy_rollouts, 5563.935557, 56156.48618, 1000]
    - [expert_policy_rollouts, 5715.930951, 61022.45456, 1000]
    - [expert_policy_rollouts, 5585.651744, 57123.4105, 1000]
    - [expert_policy_rollouts, 5588.122432, 56953.19431, 1000]
    - [expert_policy_rollouts, 5644.324053, 58517.93923, 1000]
    - [expert_policy_rollouts, 5592.972003, 57007.0179, 1000]
    - [expert_policy_rollouts, 5644.175305, 58240.57039, 1000]
    - [expert_policy_rollouts, 5653.833459, 58723.80098, 1000]
    - [expert_policy_rollouts, 5665.017827, 59605.61572, 1000]
    - [non_expert_demos, 2174.461132, -4669.615571, 1000]
    - [non_expert_demos, 2238.504833, -4254.87959, 1000]
    - [non_expert_demos, 2381.159331, -2653.493492, 1000]
    - [non_expert_demos, 2290.359535, -3606.789379, 1000]
    - [non_expert_demos, 2030.073683, -6143.435142, 1000]
    - [non_expert_demos, 2463.701224, -1730.804323, 1000]
    - [non_expert_demos, 2285.122749, -3711.769532, 1000]
    - [non_expert_demos, 2283.553456, -3609.690569, 1000]
    - [non_expert_demos, 2126.655732, -5114.067959, 1000]
    - [non_expert_demos, 2286.56797, -3489.833169, 1000]
    - [non_expert_demos, 2312.804213, -3293.150689, 1000]
    - [non_expert_demos, 2064.029238, -5918.007183, 1000]
    - [non_expert_demos, 2453.879998, -1883.888684, 1000]
    - [non_expert_demos, 1957.985227, -7027.323086, 1000]
    - [non_expert_demos, 2253.091117, -3969.996557, 1000]
    - [non_expert_demos, 2369.583829, -2623.268208, 1000]
    - [non_expert_demos, 2397.543881, -2447.502325, 1000]
    - [non_expert_demos, 2465.650439, -1673.194056, 1000]
    - [non_expert_demos, 2194.465919, -4491.058291, 1000]
    - [non_expert_demos, 2262.963228, -3996.385928, 1000]
    - [learner_rollouts, 5464.394732, 55985.54084, 1000]
    - [learner_rollouts, 5364.138541, 53460.96757, 1000]
    - [learner_rollouts, 5408.583412, 54356.54877, 1000]
    - [learner_rollouts, 5457.242859, 55932.358, 1000]
    - [learner_rollouts, 5413.781525, 54167.49692, 1000]
    - [learner_rollouts, 5338.343215, 52424.76152, 1000]
    - [learner_rollouts, 5210.124566, 48969.54828, 1000]
    - [learner_rollouts, 5568.461162, 58985.77043, 1000]
    - [learner_rollouts, 5194.825526, 49110.06317, 1000]
    - [learner_rollouts, 5341.943004, 53227.58885, 1000]
    - [learner_rollouts, 5336.387537, 52495.72413, 1000]
    - [learner_rollouts, 5519.924881, 57546.49003, 1000]
    - [learner_rollouts, 5485.565713, 56863.64805, 1000]
    - [learner_rollouts, 5363.897721, 52930.05954, 1000]
    - [learner_rollouts, 5322.153004, 52098.687, 1000]
    - [learner_rollouts, 5406.722457, 54275.63206, 1000]
    - [learner_rollouts, 5256.896655, 50373.00094, 1000]
    - [learner_rollouts, 5220.861847, 49264.4136, 1000]
    - [learner_rollouts, 5475.189703, 56390.72584, 1000]
    - [learner_rollouts, 5472.75072, 56191.69965, 1000]
    - [learner_rollouts, 5294.423921, 51097.71734, 1000]
    - [learner_rollouts, 5286.548184, 51276.34168, 1000]
    - [learner_rollouts, 5353.044608, 52839.2663, 1000]
    - [learner_rollouts, 5410.805797, 54443.47199, 1000]
    - [learner_rollouts, 5561.410871, 59293.20565, 1000]
    - [learner_rollouts, 5316.385562, 51559.347, 1000]
    - [learner_rollouts, 5287.849664, 50823.07874, 1000]
    - [learner_rollouts, 5385.199783, 54294.77228, 1000]
    - [learner_rollouts, 5369.526241, 53174.36875, 1000]
    - [learner_rollouts, 5507.16616, 56872.20093, 1000]
    - [learner_rollouts, 5158.933149, 47961.64628, 1000]
    - [learner_rollouts, 5431.441283, 54874.85892, 1000]
    - [learner_rollouts, 5410.017739, 54633.19229, 1000]
    - [learner_rollouts, 5361.067353, 52992.49292, 1000]
    - [learner_rollouts, 5350.952301, 52793.27408, 1000]
    - [learner_rollouts, 5439.734125, 55071.02481, 1000]
    - [learner_rollouts, 5335.504993, 52217.38255, 1000]
    - [learner_rollouts, 5358.40294, 53144.45616, 1000]
    - [learner_rollouts, 5492.759845, 56619.52763, 1000]
    - [learner_rollouts, 5287.610878, 50850.53078, 1000]
    - [learner_rollouts, 5345.176681, 52653.78046, 1000]
    - [learner_rollouts, 5488.162027, 56899.39578, 1000]
    - [learner_rollouts, 5453.770542, 55609.4302, 1000]
    - [learner_rollouts, 5514.342392, 57321.78971, 1000]
    - [learner_rollouts, 5364.77951, 53633.12489, 1000]
    - [learner_rollouts, 5381.348354, 53523.4615, 1000]
    - [learner_rollouts, 5284.863114, 50831.1439, 1000]
    - [learner_rollouts, 5500.738001, 56908.31593, 1000]
    - [learner_rollouts, 5208.436843, 48848.48516, 1000]
    - [learner_rollouts, 5383.610899, 54042.42973, 1000]
    - [learner_rollouts, 5387.844557, 53487.9508, 1000]
    - [learner_rollouts, 5298.501161, 52115.60604, 1000]
    - [learner_rollouts, 5456.085589, 56230.89885, 1000]
    - [learner_rollouts, 5401.551201, 54507.83761, 1000]
    - [learner_rollouts, 5378.97644, 53917.67611, 1000]
    - [learner_rollouts, 5467.644591, 56456.92167, 1000]
    - [learner_rollouts, 5315.88872, 52182.05998, 1000]
    - [learner_rollouts, 5426.668734, 55275.11897, 1000]
    - [learner_rollouts, 5393.341563, 53880.91607, 1000]
    - [learner_rollouts, 5404.803072, 54187.73497, 1000]
    - [learner_rollouts, 5414.585849, 54921.57329, 1000]
    - [learner_rollouts, 5323.837086, 51991.11484, 1000]
    - [learner_rollouts, 5352.253282, 53565.04612, 1000]
    - [learner_rollouts, 5327.476544, 52207.27427, 1000]
    - [learner_rollouts, 5101.895738, 47071.06929, 1000]
    - [learner_rollouts, 5446.000224, 55523.85145, 1000]
    - [learner_rollouts, 5488.708694, 57076.64114, 1000]
    - [learner_rollouts, 5452.319042, 55479.45185, 1000]
    - [learner_rollouts, 5453.644074, 55606.96893, 1000]
    - [learner_rollouts, 5574.331692, 59014.64802, 1000]
    - [learner_rollouts, 5422.731067, 55234.55178, 1000]
    - [learner_rollouts, 5526.426018, 57758.19939, 1000]
    - [learner_rollouts, 5337.571417, 52631.08543, 1000]
    - [learner_rollouts, 5537.926397, 58084.3004, 1000]
    - [learner_rollouts, 5282.99861, 51112.4054, 1000]
    - [learner_rollouts, 5352.056556, 52475.79919, 1000]
    - [learner_rollouts, 5473.640793, 55988.78811, 1000]
    - [learner_rollouts, 5297.073733, 51740.48132, 1000]
    - [learner_rollouts, 5181.654918, 48407.08996, 1000]
    - [learner_rollouts, 5425.25836, 55184.9633, 1000]
wasserstein:
  w1: 0.6782712096
  w2: 0.7127137483
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 6.656268264

# treward evaluate --reward runs/hc_induction_trajectory_seed1/reward.yaml --policy runs/hc_induction_trajectory_seed1/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
ground_truth: true
reward_expression: 63.96*rootx_vel - 2.101*rooty_vel + 1.505*ffoot_vel - 40.6*rootx_vel*rooty_vel - 38.65*rootx_vel*ffoot_vel - 10.19*rooty_vel*ffoot_vel - 88.55*rootx_vel*rooty_vel*ffoot_vel + 2.607*ffoot + 35.66*ffoot*rootx_vel + 66.36*rootx_vel^2 + 49.43*ffoot*rootx_vel^2 + 172*rootx_vel^3 + 10.72*rootz*rooty^2 - 8.405*rooty^3 + 3.994*rootx_vel*bthigh_vel - 8.572*rootx_vel*bshin_vel - 76.42*fthigh*ffoot_vel^2 - 139.4*bshin*fthigh_vel*ffoot_vel - 208.5*ffoot*fthigh_vel^2 + 289.4*rootz_vel*fthigh_vel^2
reward_parameters: 20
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
  policy_file: runs/hc_induction_trajectory_seed1/policy.bin
  pooled:
    episodes: 30
    return_mean: 5065.484313
    return_std: 107.9925347
    mean_x_velocity: 5.494683009
    mean_length: 1000
  std_of_seed_means: 18.27732251
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 5083.337683
        return_std: 128.5490323
        mean_x_velocity: 5.51361038
        mean_length: 1000
        returns: [5179.233554, 4961.522481, 5115.861893, 4888.135742, 5185.167917, 5061.198864, 5192.943221, 4854.923453, 5220.422907, 5173.966796]
        x_velocities: [5.608281469, 5.393842044, 5.544885641, 5.31468257, 5.617388316, 5.490581806, 5.627671497, 5.279078454, 5.65074643, 5.608945573]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 5040.370174
        return_std: 93.82799513
        mean_x_velocity: 5.470046301
        mean_length: 1000
        returns: [5005.937181, 5028.58485, 5234.435079, 5011.235184, 5023.092254, 5114.682605, 4860.006428, 5106.039705, 4966.982427, 5052.706026]
        x_velocities: [5.434219934, 5.455161485, 5.663703498, 5.443185015, 5.455072694, 5.549126173, 5.287676619, 5.534224181, 5.399305738, 5.478787673]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 5072.745081
        return_std: 93.03996311
        mean_x_velocity: 5.500392346
        mean_length: 1000
        returns: [5035.769048, 5174.710708, 5057.458792, 4944.741451, 4894.009481, 5120.091228, 5091.527986, 5221.880881, 5109.859656, 5077.40158]
        x_velocities: [5.467716572, 5.605705778, 5.483970695, 5.368086279, 5.320167857, 5.551744621, 5.516875003, 5.652627018, 5.532985575, 5.50404406]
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
return_ratio: 0.9629885841
learned_return_gap: 2713.966758
correlation:
  pearson: 0.9948207924
  pearson_without_learner: 0.999439889
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 56224.73904, 1000]
    - [expert_policy_rollouts, 5516.444315, 53001.7508, 1000]
    - [expert_policy_rollouts, 5705.221824, 59438.31941, 1000]
    - [expert_policy_rollouts, 5535.580375, 53780.79313, 1000]
    - [expert_policy_rollouts, 5693.466849, 58314.7242, 1000]
    - [expert_policy_rollouts, 5525.734575, 53759.07923, 1000]
    - [expert_policy_rollouts, 5495.14379, 52982.86872, 1000]
    - [expert_policy_rollouts, 5663.237617, 58329.98125, 1000]
    - [expert_policy_rollouts, 5574.007402, 54752.36202, 1000]
    - [expert_policy_rollouts, 5575.568602, 54793.849, 1000]
    - [expert_policy_rollouts, 5382.354018, 49166.90358, 1000]
    - [expert_policy_rollouts, 5637.947771, 57258.63699, 1000]
    - [expert_policy_rollouts, 5633.585168, 56698.46824, 1000]
    - [expert_policy_rollouts, 5714.946025, 58942.17163, 1000]
    - [expert_policy_rollouts, 5591.384995, 56396.30829, 1000]
    - [expert_policy_rollouts, 5620.163879, 56011.47819, 1000]
    - [expert_policy_rollouts, 5685.453349, 58817.08135, 1000]
    - [expert_policy_rollouts, 5700.89128, 58746.833, 1000]
    - [expert_policy_rollouts, 5620.805973, 56556.62782, 1000]
    - [expert_policy_rollouts, 5675.758826, 58221.64303, 1000]
    - [expert_policy_rollouts, 5658.891706, 57777.50079, 1000]
    - [expert_policy_rollouts, 5682.468694, 58364.69129, 1000]
    - [expert_policy_rollouts, 5630.423941, 56840.03764, 1000]
    - [expert_policy_rollouts, 5615.643035, 56204.74844, 1000]
    - [expert_policy_rollouts, 5527.276105, 53893.33133, 1000]
    - [expert_policy_rollouts, 5542.543462, 53961.60908, 1000]
    - [expert_policy_rollouts, 5606.505707, 56073.59047, 1000]
    - [expert_policy_rollouts, 5593.955701, 55989.06667, 1000]
    - [expert_policy_rollouts, 5660.693622, 57571.75317, 1000]
    - [expert_policy_rollouts, 5607.383154, 56352.75523, 1000]
    - [expert_policy_rollouts, 5701.912259, 58631.38829, 1000]
    - [expert_policy_rollouts, 5587.315214, 55794.15119, 1000]
    - [expert_policy_rollouts, 5580.017276, 55078.19127, 1000]
    - [expert_policy_rollouts, 5577.410829, 54584.80594, 1000]
    - [expert_policy_rollouts, 5658.118261, 57188.88924, 1000]
    - [expert_policy_rollouts, 5626.344991, 56581.13373, 1000]
    - [expert_policy_rollouts, 5572.835391, 54958.09852, 1000]
    - [expert_policy_rollouts, 5649.156632, 57142.52235, 1000]
    - [expert_policy_rollouts, 5675.92379, 58338.12149, 1000]
    - [expert_policy_rollouts, 5651.796395, 57653.8058, 1000]
    - [expert_policy_rollouts, 5651.299773, 57555.6967, 1000]
    - [expert_policy_rollouts, 5563.935557, 54604.66322, 1000]
    - [expert_policy_rollouts, 5715.930951, 59554.90551, 1000]
    - [expert_policy_rollouts, 5585.651744, 55766.6327, 1000]
    - [expert_policy_rollouts, 5588.122432, 55351.77937, 1000]
    - [expert_policy_rollouts, 5644.324053, 56873.04061, 1000]
    - [expert_policy_rollouts, 5592.972003, 55593.08732, 1000]
    - [expert_policy_rollouts, 5644.175305, 56636.5853, 1000]
    - [expert_policy_rollouts, 5653.833459, 57039.71812, 1000]
    - [expert_policy_rollouts, 5665.017827, 58039.91049, 1000]
    - [non_expert_demos, 2174.461132, -6691.13223, 1000]
    - [non_expert_demos, 2238.504833, -5788.265651, 1000]
    - [non_expert_demos, 2381.159331, -4965.505407, 1000]
    - [non_expert_demos, 2290.359535, -6017.714176, 1000]
    - [non_expert_demos, 2030.073683, -8087.979262, 1000]
    - [non_expert_demos, 2463.701224, -3757.54409, 1000]
    - [non_expert_demos, 2285.122749, -5680.503418, 1000]
    - [non_expert_demos, 2283.553456, -6028.52857, 1000]
    - [non_expert_demos, 2126.655732, -7334.144036, 1000]
    - [non_expert_demos, 2286.56797, -5956.186142, 1000]
    - [non_expert_demos, 2312.804213, -5319.109921, 1000]
    - [non_expert_demos, 2064.029238, -7585.676284, 1000]
    - [non_expert_demos, 2453.879998, -3735.922178, 1000]
    - [non_expert_demos, 1957.985227, -9154.370003, 1000]
    - [non_expert_demos, 2253.091117, -6592.927145, 1000]
    - [non_expert_demos, 2369.583829, -4939.127152, 1000]
    - [non_expert_demos, 2397.543881, -4561.412742, 1000]
    - [non_expert_demos, 2465.650439, -3613.965438, 1000]
    - [non_expert_demos, 2194.465919, -6103.58005, 1000]
    - [non_expert_demos, 2262.963228, -6089.834483, 1000]
    - [learner_rollouts, 5137.217006, 44026.10707, 1000]
    - [learner_rollouts, 4815.759644, 35740.87857, 1000]
    - [learner_rollouts, 5311.071789, 48809.10152, 1000]
    - [learner_rollouts, 5110.505227, 42968.11556, 1000]
    - [learner_rollouts, 5164.73442, 45024.25187, 1000]
    - [learner_rollouts, 4928.770133, 38180.58365, 1000]
    - [learner_rollouts, 5072.320533, 42567.42318, 1000]
    - [learner_rollouts, 5076.707451, 42684.50425, 1000]
    - [learner_rollouts, 5004.723855, 40774.70265, 1000]
    - [learner_rollouts, 5030.315807, 41321.99615, 1000]
    - [learner_rollouts, 5064.814078, 41595.12904, 1000]
    - [learner_rollouts, 5111.781416, 43134.23281, 1000]
    - [learner_rollouts, 5047.400689, 41916.70217, 1000]
    - [learner_rollouts, 5127.474185, 43631.05736, 1000]
    - [learner_rollouts, 4989.080269, 40185.56015, 1000]
    - [learner_rollouts, 5055.308754, 42057.68304, 1000]
    - [learner_rollouts, 5049.733197, 42097.49787, 1000]
    - [learner_rollouts, 5069.200739, 42834.95549, 1000]
    - [learner_rollouts, 5226.053738, 47246.26093, 1000]
    - [learner_rollouts, 5024.144463, 41259.50915, 1000]
    - [learner_rollouts, 5211.430735, 46682.35823, 1000]
    - [learner_rollouts, 5086.371193, 43554.34829, 1000]
    - [learner_rollouts, 5251.232966, 47937.80226, 1000]
    - [learner_rollouts, 5220.927384, 46586.64932, 1000]
    - [learner_rollouts, 5022.696521, 41305.26751, 1000]
    - [learner_rollouts, 4975.136562, 40489.21102, 1000]
    - [learner_rollouts, 5065.283729, 42156.42325, 1000]
    - [learner_rollouts, 5037.420329, 41663.49781, 1000]
    - [learner_rollouts, 5126.100257, 43318.76015, 1000]
    - [learner_rollouts, 5203.11622, 45601.57551, 1000]
    - [learner_rollouts, 5115.843731, 43963.28369, 1000]
    - [learner_rollouts, 5113.599274, 43168.86589, 1000]
    - [learner_rollouts, 4967.433482, 39145.35422, 1000]
    - [learner_rollouts, 5074.886595, 42180.39224, 1000]
    - [learner_rollouts, 5171.831928, 45641.43486, 1000]
    - [learner_rollouts, 5064.164619, 41853.94719, 1000]
    - [learner_rollouts, 4992.869127, 40213.76326, 1000]
    - [learner_rollouts, 5023.187036, 40762.13633, 1000]
    - [learner_rollouts, 5205.829989, 45950.32012, 1000]
    - [learner_rollouts, 5112.819797, 43615.17863, 1000]
    - [learner_rollouts, 5128.289836, 43961.43251, 1000]
    - [learner_rollouts, 5045.337361, 41167.04931, 1000]
    - [learner_rollouts, 5216.535537, 45889.19909, 1000]
    - [learner_rollouts, 5062.416104, 42516.72075, 1000]
    - [learner_rollouts, 5243.603328, 47810.8236, 1000]
    - [learner_rollouts, 4954.844324, 39575.17719, 1000]
    - [learner_rollouts, 5085.25257, 42388.70534, 1000]
    - [learner_rollouts, 5123.502747, 43536.83702, 1000]
    - [learner_rollouts, 5214.517757, 46077.38046, 1000]
    - [learner_rollouts, 4961.713778, 39443.28133, 1000]
    - [learner_rollouts, 4988.547939, 40958.32374, 1000]
    - [learner_rollouts, 5063.509067, 43140.09311, 1000]
    - [learner_rollouts, 5107.417051, 43692.65998, 1000]
    - [learner_rollouts, 5164.835361, 44678.61891, 1000]
    - [learner_rollouts, 5058.775136, 42350.10835, 1000]
    - [learner_rollouts, 5043.296754, 42279.12904, 1000]
    - [learner_rollouts, 5116.75944, 43184.71061, 1000]
    - [learner_rollouts, 5209.791442, 45754.18993, 1000]
    - [learner_rollouts, 5295.676908, 48554.02803, 1000]
    - [learner_rollouts, 5129.017582, 43961.22953, 1000]
    - [learner_rollouts, 5122.671931, 43680.67036, 1000]
    - [learner_rollouts, 5164.906382, 45065.51362, 1000]
    - [learner_rollouts, 4974.133748, 39879.75602, 1000]
    - [learner_rollouts, 5124.521226, 43516.39876, 1000]
    - [learner_rollouts, 5204.385045, 46896.88917, 1000]
    - [learner_rollouts, 4895.560366, 37597.61357, 1000]
    - [learner_rollouts, 5110.139725, 43752.71633, 1000]
    - [learner_rollouts, 4938.453049, 39159.45947, 1000]
    - [learner_rollouts, 5068.077285, 42012.71195, 1000]
    - [learner_rollouts, 4970.712908, 39444.93934, 1000]
    - [learner_rollouts, 5099.030659, 43126.29508, 1000]
    - [learner_rollouts, 5076.5211, 42678.09779, 1000]
    - [learner_rollouts, 5027.894094, 42406.28215, 1000]
    - [learner_rollouts, 5179.648966, 44960.23807, 1000]
    - [learner_rollouts, 5069.062417, 42231.54605, 1000]
    - [learner_rollouts, 4986.687118, 40931.98, 1000]
    - [learner_rollouts, 5140.845521, 43723.54857, 1000]
    - [learner_rollouts, 5173.853357, 45757.70661, 1000]
    - [learner_rollouts, 5177.267469, 44739.8257, 1000]
    - [learner_rollouts, 5081.402033, 42459.06292, 1000]
wasserstein:
  w1: 0.4897633391
  w2: 0.5289045522
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 7.279724131

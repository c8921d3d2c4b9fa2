# treward evaluate --reward runs/hc_bf16_seed1/reward.yaml --policy runs/hc_bf16_seed1/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
ground_truth: true
reward_expression: 60.56*rootx_vel - 1.114*rooty_vel - 0.226*ffoot_vel + 0.4735*rootx_vel*rooty_vel - 19.65*rootx_vel*ffoot_vel - 10.51*rooty_vel*ffoot_vel - 142.9*rootx_vel*rooty_vel*ffoot_vel + 14.09*ffoot + 48.72*ffoot*rootx_vel + 67.84*rootx_vel^2 + 79.72*ffoot*rootx_vel^2 + 163.4*rootx_vel^3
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
  policy_file: runs/hc_bf16_seed1/policy.bin
  pooled:
    episodes: 30
    return_mean: 5202.099309
    return_std: 81.9932486
    mean_x_velocity: 5.616483738
    mean_length: 1000
  std_of_seed_means: 13.59796523
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 5221.292779
        return_std: 60.08326039
        mean_x_velocity: 5.636188209
        mean_length: 1000
        returns: [5301.252982, 5226.687617, 5216.894446, 5253.554252, 5235.102917, 5228.309272, 5105.312259, 5310.704015, 5143.515469, 5191.594558]
        x_velocities: [5.716902027, 5.644759566, 5.629317116, 5.668611811, 5.649538059, 5.644118279, 5.520957299, 5.723174486, 5.556772636, 5.607730813]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 5191.470568
        return_std: 95.17029331
        mean_x_velocity: 5.605193469
        mean_length: 1000
        returns: [5081.382691, 5362.171395, 5335.041194, 5221.683408, 5185.298942, 5126.8734, 5210.37476, 5125.772829, 5055.333364, 5210.773701]
        x_velocities: [5.496310864, 5.78005373, 5.751149343, 5.635082208, 5.594704533, 5.54418663, 5.621249556, 5.537741605, 5.468186679, 5.623269543]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 5193.534581
        return_std: 83.34615508
        mean_x_velocity: 5.608069536
        mean_length: 1000
        returns: [5156.669711, 5266.24678, 5312.589521, 5222.966164, 5210.797406, 5177.044796, 5103.869615, 5008.982234, 5261.962471, 5214.217112]
        x_velocities: [5.571603049, 5.684560387, 5.731171063, 5.637281782, 5.624174296, 5.589820759, 5.514843909, 5.419366416, 5.678013838, 5.62985986]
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
return_ratio: 0.9889601742
learned_return_gap: -4054.86597
correlation:
  pearson: 0.9986972517
  pearson_without_learner: 0.9992969801
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 60733.21353, 1000]
    - [expert_policy_rollouts, 5516.444315, 57470.17827, 1000]
    - [expert_policy_rollouts, 5705.221824, 64228.42655, 1000]
    - [expert_policy_rollouts, 5535.580375, 58256.346, 1000]
    - [expert_policy_rollouts, 5693.466849, 62390.06615, 1000]
    - [expert_policy_rollouts, 5525.734575, 58326.3822, 1000]
    - [expert_policy_rollouts, 5495.14379, 57742.16007, 1000]
    - [expert_policy_rollouts, 5663.237617, 63135.47511, 1000]
    - [expert_policy_rollouts, 5574.007402, 59602.90788, 1000]
    - [expert_policy_rollouts, 5575.568602, 59647.63509, 1000]
    - [expert_policy_rollouts, 5382.354018, 54384.22451, 1000]
    - [expert_policy_rollouts, 5637.947771, 62264.70243, 1000]
    - [expert_policy_rollouts, 5633.585168, 61259.73224, 1000]
    - [expert_policy_rollouts, 5714.946025, 63370.24059, 1000]
    - [expert_policy_rollouts, 5591.384995, 61563.51105, 1000]
    - [expert_policy_rollouts, 5620.163879, 61034.73735, 1000]
    - [expert_policy_rollouts, 5685.453349, 63903.15914, 1000]
    - [expert_policy_rollouts, 5700.89128, 63094.4763, 1000]
    - [expert_policy_rollouts, 5620.805973, 61063.79724, 1000]
    - [expert_policy_rollouts, 5675.758826, 62896.1253, 1000]
    - [expert_policy_rollouts, 5658.891706, 62333.88063, 1000]
    - [expert_policy_rollouts, 5682.468694, 63842.86018, 1000]
    - [expert_policy_rollouts, 5630.423941, 61463.0083, 1000]
    - [expert_policy_rollouts, 5615.643035, 60918.32903, 1000]
    - [expert_policy_rollouts, 5527.276105, 58392.40879, 1000]
    - [expert_policy_rollouts, 5542.543462, 58336.63276, 1000]
    - [expert_policy_rollouts, 5606.505707, 61398.26312, 1000]
    - [expert_policy_rollouts, 5593.955701, 60736.18457, 1000]
    - [expert_policy_rollouts, 5660.693622, 61733.19764, 1000]
    - [expert_policy_rollouts, 5607.383154, 61712.86313, 1000]
    - [expert_policy_rollouts, 5701.912259, 63417.62458, 1000]
    - [expert_policy_rollouts, 5587.315214, 60576.75114, 1000]
    - [expert_policy_rollouts, 5580.017276, 59895.93101, 1000]
    - [expert_policy_rollouts, 5577.410829, 58488.27703, 1000]
    - [expert_policy_rollouts, 5658.118261, 61858.12241, 1000]
    - [expert_policy_rollouts, 5626.344991, 61369.88946, 1000]
    - [expert_policy_rollouts, 5572.835391, 59163.91426, 1000]
    - [expert_policy_rollouts, 5649.156632, 62264.6652, 1000]
    - [expert_policy_rollouts, 5675.92379, 62902.37758, 1000]
    - [expert_policy_rollouts, 5651.796395, 62571.1466, 1000]
    - [expert_policy_rollouts, 5651.299773, 62169.18605, 1000]
    - [expert_policy_rollouts, 5563.935557, 59417.10946, 1000]
    - [expert_policy_rollouts, 5715.930951, 63858.30411, 1000]
    - [expert_policy_rollouts, 5585.651744, 60585.05218, 1000]
    - [expert_policy_rollouts, 5588.122432, 59910.65814, 1000]
    - [expert_policy_rollouts, 5644.324053, 62014.15276, 1000]
    - [expert_policy_rollouts, 5592.972003, 60049.32525, 1000]
    - [expert_policy_rollouts, 5644.175305, 60765.88757, 1000]
    - [expert_policy_rollouts, 5653.833459, 61646.96232, 1000]
    - [expert_policy_rollouts, 5665.017827, 62700.83352, 1000]
    - [non_expert_demos, 2174.461132, -2817.187688, 1000]
    - [non_expert_demos, 2238.504833, -2486.805468, 1000]
    - [non_expert_demos, 2381.159331, -988.7145634, 1000]
    - [non_expert_demos, 2290.359535, -1920.801173, 1000]
    - [non_expert_demos, 2030.073683, -4230.658936, 1000]
    - [non_expert_demos, 2463.701224, -404.3081095, 1000]
    - [non_expert_demos, 2285.122749, -2023.460054, 1000]
    - [non_expert_demos, 2283.553456, -2014.200756, 1000]
    - [non_expert_demos, 2126.655732, -3345.317434, 1000]
    - [non_expert_demos, 2286.56797, -1788.911346, 1000]
    - [non_expert_demos, 2312.804213, -1725.493313, 1000]
    - [non_expert_demos, 2064.029238, -3791.504702, 1000]
    - [non_expert_demos, 2453.879998, -767.8310009, 1000]
    - [non_expert_demos, 1957.985227, -4679.699449, 1000]
    - [non_expert_demos, 2253.091117, -1979.065381, 1000]
    - [non_expert_demos, 2369.583829, -1280.131836, 1000]
    - [non_expert_demos, 2397.543881, -1069.389309, 1000]
    - [non_expert_demos, 2465.650439, -508.6279049, 1000]
    - [non_expert_demos, 2194.465919, -2950.657658, 1000]
    - [non_expert_demos, 2262.963228, -1951.387632, 1000]
    - [learner_rollouts, 5227.744064, 53985.67918, 1000]
    - [learner_rollouts, 5010.191841, 47977.4768, 1000]
    - [learner_rollouts, 5234.473441, 54605.59314, 1000]
    - [learner_rollouts, 5380.665107, 58938.14555, 1000]
    - [learner_rollouts, 5029.372738, 49073.22665, 1000]
    - [learner_rollouts, 5150.072624, 51308.17438, 1000]
    - [learner_rollouts, 5124.737656, 51631.82881, 1000]
    - [learner_rollouts, 5404.429335, 59204.36639, 1000]
    - [learner_rollouts, 5035.999131, 49061.13645, 1000]
    - [learner_rollouts, 5333.798957, 57706.5974, 1000]
    - [learner_rollouts, 4958.784004, 47400.29289, 1000]
    - [learner_rollouts, 5270.133932, 54771.66191, 1000]
    - [learner_rollouts, 5079.977285, 49687.26117, 1000]
    - [learner_rollouts, 5197.46924, 53474.19091, 1000]
    - [learner_rollouts, 5293.763613, 55950.31747, 1000]
    - [learner_rollouts, 5095.703316, 50365.62166, 1000]
    - [learner_rollouts, 5297.242185, 56684.69931, 1000]
    - [learner_rollouts, 5204.30251, 53852.28238, 1000]
    - [learner_rollouts, 5074.127172, 50194.36014, 1000]
    - [learner_rollouts, 5380.886167, 58229.26461, 1000]
    - [learner_rollouts, 4967.726638, 47607.58388, 1000]
    - [learner_rollouts, 5051.091302, 48841.00694, 1000]
    - [learner_rollouts, 5076.90955, 50150.26722, 1000]
    - [learner_rollouts, 5212.819025, 53743.4925, 1000]
    - [learner_rollouts, 5185.704442, 53104.98008, 1000]
    - [learner_rollouts, 5165.837437, 52730.61181, 1000]
    - [learner_rollouts, 5032.946279, 49272.75165, 1000]
    - [learner_rollouts, 5204.848239, 53387.07531, 1000]
    - [learner_rollouts, 5256.763364, 54724.22264, 1000]
    - [learner_rollouts, 5167.416276, 53260.18715, 1000]
    - [learner_rollouts, 5275.002863, 55597.40135, 1000]
    - [learner_rollouts, 5201.306014, 52802.66575, 1000]
    - [learner_rollouts, 5153.619398, 52641.11839, 1000]
    - [learner_rollouts, 5264.184245, 54434.26713, 1000]
    - [learner_rollouts, 5246.297835, 54583.76598, 1000]
    - [learner_rollouts, 5372.414747, 58185.35114, 1000]
    - [learner_rollouts, 5228.039832, 54082.55175, 1000]
    - [learner_rollouts, 5092.377166, 51164.7549, 1000]
    - [learner_rollouts, 5136.331454, 51453.97368, 1000]
    - [learner_rollouts, 5241.756432, 54584.81329, 1000]
    - [learner_rollouts, 5311.902184, 56616.64805, 1000]
    - [learner_rollouts, 5173.882288, 52814.65629, 1000]
    - [learner_rollouts, 5132.807145, 51247.03848, 1000]
    - [learner_rollouts, 4963.56576, 46987.53058, 1000]
    - [learner_rollouts, 5156.153521, 52857.99566, 1000]
    - [learner_rollouts, 5123.091299, 50948.37024, 1000]
    - [learner_rollouts, 5285.26701, 55524.69767, 1000]
    - [learner_rollouts, 5199.155178, 53600.72013, 1000]
    - [learner_rollouts, 5043.390582, 48693.82718, 1000]
    - [learner_rollouts, 5295.509939, 56662.11959, 1000]
    - [learner_rollouts, 5251.809073, 55072.53309, 1000]
    - [learner_rollouts, 5284.330605, 56430.75075, 1000]
    - [learner_rollouts, 5302.099796, 56091.81385, 1000]
    - [learner_rollouts, 5058.676783, 49665.73186, 1000]
    - [learner_rollouts, 5104.182876, 51468.73387, 1000]
    - [learner_rollouts, 5070.827393, 49826.64456, 1000]
    - [learner_rollouts, 5327.360237, 57114.47539, 1000]
    - [learner_rollouts, 5319.879347, 57228.65664, 1000]
    - [learner_rollouts, 5155.071705, 52285.02818, 1000]
    - [learner_rollouts, 5249.854755, 54268.78892, 1000]
    - [learner_rollouts, 5204.032223, 54015.18093, 1000]
    - [learner_rollouts, 5307.164152, 56658.36256, 1000]
    - [learner_rollouts, 5302.211045, 56660.86096, 1000]
    - [learner_rollouts, 5331.649956, 57446.32505, 1000]
    - [learner_rollouts, 5179.287275, 52890.6887, 1000]
    - [learner_rollouts, 5230.516681, 54429.62549, 1000]
    - [learner_rollouts, 5227.726597, 53916.48111, 1000]
    - [learner_rollouts, 5145.006066, 51404.31792, 1000]
    - [learner_rollouts, 5206.15739, 52915.69059, 1000]
    - [learner_rollouts, 5229.250506, 54020.02189, 1000]
    - [learner_rollouts, 5253.348306, 54493.13234, 1000]
    - [learner_rollouts, 5170.441551, 53062.04377, 1000]
    - [learner_rollouts, 5324.158889, 56537.68692, 1000]
    - [learner_rollouts, 5057.069637, 49604.63835, 1000]
    - [learner_rollouts, 5075.171658, 50293.75782, 1000]
    - [learner_rollouts, 5270.63995, 55213.59979, 1000]
    - [learner_rollouts, 5218.883513, 53508.76302, 1000]
    - [learner_rollouts, 5340.77057, 57451.09216, 1000]
    - [learner_rollouts, 5344.00137, 57712.30496, 1000]
    - [learner_rollouts, 5272.434857, 55124.83688, 1000]
wasserstein:
  w1: 0.8571459698
  w2: 0.8730493274
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 6.339608263

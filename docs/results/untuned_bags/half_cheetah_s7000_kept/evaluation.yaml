# treward evaluate --reward half_cheetah_s7000_kept/reward.yaml --policy half_cheetah_s7000_kept/policy.bin --bag bags/half_cheetah_s7000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
ground_truth: true
reward_expression: 47.73*rootz - 3.021*bthigh + 64.05*rootx_vel + 8.891*rootz*bthigh - 166.4*rootz*rootx_vel - 4.381*bthigh*rootx_vel - 54.88*rootz*bthigh*rootx_vel - 5.035*rootz_vel - 0.7357*bthigh_vel - 58.22*rootz_vel*bthigh_vel + 1.605*ffoot_vel - 104.1*rootz_vel^2 - 274.4*rootx_vel*bthigh_vel*fshin_vel + 326.9*rootx_vel*fshin_vel^2 + 94.74*rootx_vel*bthigh_vel^2 + 139.3*fshin_vel^2 + 126*fthigh*rootx_vel^2 + 79.03*rootx_vel^3 + 135.5*ffoot*fshin_vel^2 - 317*fthigh*bthigh_vel*fshin_vel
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
  policy_file: half_cheetah_s7000_kept/policy.bin
  pooled:
    episodes: 30
    return_mean: 5437.6773
    return_std: 96.3529433
    mean_x_velocity: 5.88739071
    mean_length: 1000
  std_of_seed_means: 23.80496531
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 5439.245473
        return_std: 92.66866112
        mean_x_velocity: 5.889345135
        mean_length: 1000
        returns: [5521.381012, 5290.226159, 5414.847273, 5463.509144, 5461.834622, 5355.266658, 5639.269089, 5361.768682, 5474.931341, 5409.420747]
        x_velocities: [5.972467688, 5.737404585, 5.865013405, 5.913678655, 5.912265474, 5.802717434, 6.093396351, 5.810252814, 5.926325027, 5.859929917]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 5407.769851
        return_std: 116.7919562
        mean_x_velocity: 5.856973027
        mean_length: 1000
        returns: [5170.943367, 5318.46278, 5315.437049, 5522.929462, 5577.726562, 5457.867819, 5531.764928, 5428.118698, 5349.801855, 5404.645995]
        x_velocities: [5.617168479, 5.766800363, 5.76362014, 5.973455816, 6.028137345, 5.90627826, 5.984258313, 5.876608228, 5.799077129, 5.854326196]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 5466.016574
        return_std: 62.64022773
        mean_x_velocity: 5.915853967
        mean_length: 1000
        returns: [5452.333797, 5429.754374, 5458.554222, 5554.27393, 5589.701478, 5455.317967, 5428.361989, 5384.795106, 5508.998364, 5398.074514]
        x_velocities: [5.902629513, 5.87876874, 5.90863439, 6.003994784, 6.038637429, 5.906777703, 5.877291594, 5.832753276, 5.960850785, 5.84820146]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: data/policies/half_cheetah_expert.bin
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
  return_mean: 5261.08113
  return_std: 70.70335948
expert_reference: expert_demos
expert_return: 5261.08113
return_ratio: 1.033566517
learned_return_gap: 45302.76722
correlation:
  pearson: 0.7572881022
  pearson_without_learner: 0.9995277193
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 128222.4981, 1000]
    - [expert_policy_rollouts, 5516.444315, 122422.8461, 1000]
    - [expert_policy_rollouts, 5705.221824, 133943.0484, 1000]
    - [expert_policy_rollouts, 5535.580375, 125482.0247, 1000]
    - [expert_policy_rollouts, 5693.466849, 131032.5669, 1000]
    - [expert_policy_rollouts, 5525.734575, 125268.8253, 1000]
    - [expert_policy_rollouts, 5495.14379, 124083.8373, 1000]
    - [expert_policy_rollouts, 5663.237617, 131452.9696, 1000]
    - [expert_policy_rollouts, 5574.007402, 127362.2545, 1000]
    - [expert_policy_rollouts, 5575.568602, 127594.4618, 1000]
    - [expert_policy_rollouts, 5382.354018, 119409.6169, 1000]
    - [expert_policy_rollouts, 5637.947771, 130021.6667, 1000]
    - [expert_policy_rollouts, 5633.585168, 129363.476, 1000]
    - [expert_policy_rollouts, 5714.946025, 132179.8544, 1000]
    - [expert_policy_rollouts, 5591.384995, 130344.1077, 1000]
    - [expert_policy_rollouts, 5620.163879, 129388.3243, 1000]
    - [expert_policy_rollouts, 5685.453349, 132919.7869, 1000]
    - [expert_policy_rollouts, 5700.89128, 132038.1057, 1000]
    - [expert_policy_rollouts, 5620.805973, 129635.1689, 1000]
    - [expert_policy_rollouts, 5675.758826, 131530.6124, 1000]
    - [expert_policy_rollouts, 5658.891706, 131075.0951, 1000]
    - [expert_policy_rollouts, 5682.468694, 132372.8144, 1000]
    - [expert_policy_rollouts, 5630.423941, 129584.9855, 1000]
    - [expert_policy_rollouts, 5615.643035, 128824.5359, 1000]
    - [expert_policy_rollouts, 5527.276105, 125174.8175, 1000]
    - [expert_policy_rollouts, 5542.543462, 126046.7524, 1000]
    - [expert_policy_rollouts, 5606.505707, 129321.3165, 1000]
    - [expert_policy_rollouts, 5593.955701, 128187.7467, 1000]
    - [expert_policy_rollouts, 5660.693622, 129964.1326, 1000]
    - [expert_policy_rollouts, 5607.383154, 130072.6868, 1000]
    - [expert_policy_rollouts, 5701.912259, 133111.6512, 1000]
    - [expert_policy_rollouts, 5587.315214, 127730.649, 1000]
    - [expert_policy_rollouts, 5580.017276, 127362.8199, 1000]
    - [expert_policy_rollouts, 5577.410829, 125492.063, 1000]
    - [expert_policy_rollouts, 5658.118261, 131414.427, 1000]
    - [expert_policy_rollouts, 5626.344991, 129392.3964, 1000]
    - [expert_policy_rollouts, 5572.835391, 126527.6423, 1000]
    - [expert_policy_rollouts, 5649.156632, 130664.7047, 1000]
    - [expert_policy_rollouts, 5675.92379, 131777.5409, 1000]
    - [expert_policy_rollouts, 5651.796395, 131421.8767, 1000]
    - [expert_policy_rollouts, 5651.299773, 130823.9967, 1000]
    - [expert_policy_rollouts, 5563.935557, 127114.9076, 1000]
    - [expert_policy_rollouts, 5715.930951, 133055.1661, 1000]
    - [expert_policy_rollouts, 5585.651744, 128353.125, 1000]
    - [expert_policy_rollouts, 5588.122432, 126557.7473, 1000]
    - [expert_policy_rollouts, 5644.324053, 130751.7984, 1000]
    - [expert_policy_rollouts, 5592.972003, 127653.168, 1000]
    - [expert_policy_rollouts, 5644.175305, 129162.4291, 1000]
    - [expert_policy_rollouts, 5653.833459, 129701.9683, 1000]
    - [expert_policy_rollouts, 5665.017827, 131538.5734, 1000]
    - [non_expert_demos, 2298.515696, 171.9128935, 1000]
    - [non_expert_demos, 2134.093618, -2034.257042, 1000]
    - [non_expert_demos, 2204.69435, -531.3790927, 1000]
    - [non_expert_demos, 1964.718455, -5105.392393, 1000]
    - [non_expert_demos, 1934.955604, -5335.575589, 1000]
    - [non_expert_demos, 2036.801623, -3806.960805, 1000]
    - [non_expert_demos, 2285.13282, 264.3687527, 1000]
    - [non_expert_demos, 2339.582405, 1139.735875, 1000]
    - [non_expert_demos, 2202.743987, -1671.237619, 1000]
    - [non_expert_demos, 2316.231245, 1258.533671, 1000]
    - [non_expert_demos, 2271.991954, -859.2499588, 1000]
    - [non_expert_demos, 2347.338198, 1566.613815, 1000]
    - [non_expert_demos, 2208.615923, -2104.399129, 1000]
    - [non_expert_demos, 2022.093812, -3757.872739, 1000]
    - [non_expert_demos, 2182.608348, -1821.575498, 1000]
    - [non_expert_demos, 2075.502065, -4382.993522, 1000]
    - [non_expert_demos, 2474.741706, 2857.825667, 1000]
    - [non_expert_demos, 2196.729856, -767.4028824, 1000]
    - [non_expert_demos, 2308.673346, -89.04419788, 1000]
    - [non_expert_demos, 2042.810372, -4468.283559, 1000]
    - [learner_rollouts, 5531.055126, 64210.88334, 1000]
    - [learner_rollouts, 5506.338891, 64268.86102, 1000]
    - [learner_rollouts, 5411.113644, 60144.64401, 1000]
    - [learner_rollouts, 5423.177656, 60462.02074, 1000]
    - [learner_rollouts, 5352.418398, 58841.16185, 1000]
    - [learner_rollouts, 5489.814328, 63259.59097, 1000]
    - [learner_rollouts, 5536.445775, 63952.01801, 1000]
    - [learner_rollouts, 5340.573954, 60836.39822, 1000]
    - [learner_rollouts, 5379.45378, 61322.21313, 1000]
    - [learner_rollouts, 5506.004911, 63683.95347, 1000]
    - [learner_rollouts, 5298.717943, 59127.39555, 1000]
    - [learner_rollouts, 5477.216398, 64478.29946, 1000]
    - [learner_rollouts, 5480.374635, 63238.92352, 1000]
    - [learner_rollouts, 5516.460077, 63227.09697, 1000]
    - [learner_rollouts, 5538.692384, 64555.36931, 1000]
    - [learner_rollouts, 5212.081007, 55487.04954, 1000]
    - [learner_rollouts, 5503.94148, 65630.95035, 1000]
    - [learner_rollouts, 5476.295877, 63172.04635, 1000]
    - [learner_rollouts, 5433.917518, 62675.45636, 1000]
    - [learner_rollouts, 5497.290066, 63847.0792, 1000]
    - [learner_rollouts, 5550.725711, 65531.68381, 1000]
    - [learner_rollouts, 5428.347901, 61307.00359, 1000]
    - [learner_rollouts, 5399.91215, 61508.72946, 1000]
    - [learner_rollouts, 5425.816943, 62597.9726, 1000]
    - [learner_rollouts, 5485.370186, 62729.01275, 1000]
    - [learner_rollouts, 5560.644842, 66816.47097, 1000]
    - [learner_rollouts, 5406.534526, 61766.42222, 1000]
    - [learner_rollouts, 5403.052957, 60437.42516, 1000]
    - [learner_rollouts, 5598.392509, 68828.02519, 1000]
    - [learner_rollouts, 5340.769691, 58228.32533, 1000]
    - [learner_rollouts, 5554.931913, 63925.35275, 1000]
    - [learner_rollouts, 5326.232659, 57913.91649, 1000]
    - [learner_rollouts, 5545.333815, 65036.49502, 1000]
    - [learner_rollouts, 5495.203203, 62649.83557, 1000]
    - [learner_rollouts, 5411.559144, 61336.11378, 1000]
    - [learner_rollouts, 5327.438642, 58749.34003, 1000]
    - [learner_rollouts, 5537.898196, 64980.48752, 1000]
    - [learner_rollouts, 5397.590823, 60908.11876, 1000]
    - [learner_rollouts, 5338.20533, 58818.96026, 1000]
    - [learner_rollouts, 5327.916999, 58034.70686, 1000]
    - [learner_rollouts, 5563.311019, 65381.89954, 1000]
    - [learner_rollouts, 5403.555955, 60327.26133, 1000]
    - [learner_rollouts, 5389.037921, 61487.8966, 1000]
    - [learner_rollouts, 5480.092509, 64259.68377, 1000]
    - [learner_rollouts, 5531.12076, 66055.32931, 1000]
    - [learner_rollouts, 5337.847279, 59934.07951, 1000]
    - [learner_rollouts, 5388.111845, 61088.31107, 1000]
    - [learner_rollouts, 5529.625354, 64137.37886, 1000]
    - [learner_rollouts, 5441.390896, 62486.00865, 1000]
    - [learner_rollouts, 5391.096395, 61438.64701, 1000]
    - [learner_rollouts, 5433.617813, 61182.68088, 1000]
    - [learner_rollouts, 5338.576369, 59775.10944, 1000]
    - [learner_rollouts, 5280.076594, 58462.3677, 1000]
    - [learner_rollouts, 5505.977771, 63838.4167, 1000]
    - [learner_rollouts, 5450.389137, 61433.37882, 1000]
    - [learner_rollouts, 5377.249558, 59678.42156, 1000]
    - [learner_rollouts, 5485.964392, 64162.04846, 1000]
    - [learner_rollouts, 5473.249126, 63544.59652, 1000]
    - [learner_rollouts, 5372.110628, 60865.29413, 1000]
    - [learner_rollouts, 5250.370019, 55623.9562, 1000]
    - [learner_rollouts, 5558.964275, 65929.01408, 1000]
    - [learner_rollouts, 5432.786273, 61496.3526, 1000]
    - [learner_rollouts, 5450.706568, 62654.91607, 1000]
    - [learner_rollouts, 5433.387504, 61357.45472, 1000]
    - [learner_rollouts, 5298.802789, 58265.29705, 1000]
    - [learner_rollouts, 5399.865185, 61627.40828, 1000]
    - [learner_rollouts, 5432.931337, 61347.82229, 1000]
    - [learner_rollouts, 5406.126752, 60992.81375, 1000]
    - [learner_rollouts, 5445.801053, 63112.14968, 1000]
    - [learner_rollouts, 5447.03452, 63076.98487, 1000]
    - [learner_rollouts, 5343.615767, 59710.02853, 1000]
    - [learner_rollouts, 5518.778622, 63670.66385, 1000]
    - [learner_rollouts, 5451.920636, 62007.21809, 1000]
    - [learner_rollouts, 5363.979892, 60616.0919, 1000]
    - [learner_rollouts, 5517.569533, 64190.52869, 1000]
    - [learner_rollouts, 5396.23706, 60218.94217, 1000]
    - [learner_rollouts, 5357.017323, 60940.7795, 1000]
    - [learner_rollouts, 5482.259401, 61683.70168, 1000]
    - [learner_rollouts, 5416.380437, 62993.50849, 1000]
    - [learner_rollouts, 5540.685771, 64879.98453, 1000]
wasserstein:
  w1: 1.028589653
  w2: 1.061554929
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does
  summary: "does what the demos do (its base covers 1.04 x the demos' distance per episode (rootx_vel 5.89, the demos' 5.64); episodes 1000 steps, the demos' 1000; largest gap ffoot 2.12 spreads, beyond 2.00: it moves otherwise than the demos; next fthigh 1.65, rooty 1.16)"
  largest_gap: 2.12311392
  largest_gap_state: ffoot
  mean_gap: 0.5479538789
  demos_against_demos_gap: 0.01515651437
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 1000
  length_ratio: 1
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 5.641756478
  speed: 5.893403304
  progress_ratio: 1.04460434
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [ffoot, 2.12311392, -0.2178700363, 0.2581058166, 0.2241876183]
    - [fthigh, 1.650965192, -0.04837682277, 0.3528201113, 0.2430075062]
    - [rooty, 1.162118336, -0.04554386588, 0.1232807777, 0.1452784247]
    - [rootz, 0.8296143827, -0.08521296826, -0.04287167702, 0.05103731579]
    - [fthigh_vel, 0.4374923282, -0.12058501, -0.03974265272, 6.973686642]
    - [fshin_vel, 0.3685306557, -0.07575214379, 0.4416358716, 15.58983202]
    - [rootx_vel, 0.3441224039, 5.893403304, 5.641756478, 1.223773067]
    - [bshin, 0.3050777328, 0.1173641493, 0.009235591363, 0.3642819236]
    - [ffoot_vel, 0.296617121, 0.02428595008, 0.1848506535, 5.814917693]
    - [rootz_vel, 0.2847291324, -0.06532903888, -0.07641634528, 0.6099283854]
    - [bfoot, 0.2711911485, 0.006643889803, 0.06395489685, 0.3785329012]
    - [fshin, 0.2431280819, 0.08402742554, 0.01636052834, 0.4879486852]
    - [bshin_vel, 0.2373400158, -0.1339964376, 0.02486953999, 9.635836976]
    - [bthigh_vel, 0.2330716964, 0.04281410461, -0.3157780303, 12.31431541]
    - [bthigh, 0.2129280124, 0.08347903442, 0.01960180702, 0.3905715157]
    - [rooty_vel, 0.1644816972, -0.055209711, -0.09000391491, 1.706581317]
    - [bfoot_vel, 0.1506940855, 0.4146991465, 0.2381774691, 11.40985694]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.45 x the demos' distance per episode (rootx_vel 2.55, the demos' 5.64), below 0.80; largest gap rootx_vel 2.52 spreads, beyond 2.00: it moves otherwise than the demos; next rootz 0.92, rooty 0.85; demos against demos 0.02"
  largest_gap: 2.524843084
  largest_gap_state: rootx_vel
  mean_gap: 0.5327200755
  demos_against_demos_gap: 0.01515651437
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 1000
  length_ratio: 1
  min_length_ratio: 0.8
  episodes: 20
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 5.641756478
  speed: 2.551921513
  progress_ratio: 0.452327484
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootx_vel, 2.524843084, 2.551921513, 5.641756478, 1.223773067]
    - [rootz, 0.9166781993, -0.008353890807, -0.04287167702, 0.05103731579]
    - [rooty, 0.8506164114, 0.0910386014, 0.1232807777, 0.1452784247]
    - [ffoot, 0.7715671975, 0.08528863134, 0.2581058166, 0.2241876183]
    - [rootz_vel, 0.6690091031, -0.0321370119, -0.07641634528, 0.6099283854]
    - [fthigh, 0.6509026573, 0.1967606107, 0.3528201113, 0.2430075062]
    - [fshin_vel, 0.3883566112, 0.1838623984, 0.4416358716, 15.58983202]
    - [bthigh, 0.3482603972, 0.1545239741, 0.01960180702, 0.3905715157]
    - [fshin, 0.3458903514, -0.1335368443, 0.01636052834, 0.4879486852]
    - [ffoot_vel, 0.2853047291, -0.03379656144, 0.1848506535, 5.814917693]
    - [bthigh_vel, 0.2766066704, 0.03423996447, -0.3157780303, 12.31431541]
    - [fthigh_vel, 0.24484988, -0.03058521418, -0.03974265272, 6.973686642]
    - [bfoot, 0.2097232706, 0.1408893546, 0.06395489685, 0.3785329012]
    - [bshin, 0.1882236192, 0.03798380462, 0.009235591363, 0.3642819236]
    - [bshin_vel, 0.1496908445, -0.1207818926, 0.02486953999, 9.635836976]
    - [rooty_vel, 0.142444134, -0.04327868704, -0.09000391491, 1.706581317]
    - [bfoot_vel, 0.09327412281, 0.1474000214, 0.2381774691, 11.40985694]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
expert_policy_verdict:
  verdict: does
  summary: does what the demos do (its base covers 1.07 x the demos' distance per episode (rootx_vel 6.03, the demos' 5.64); episodes 1000 steps, the demos' 1000; largest gap rootx_vel 0.32 spreads)
  largest_gap: 0.3197149669
  largest_gap_state: rootx_vel
  mean_gap: 0.07018995739
  demos_against_demos_gap: 0.01515651437
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 1000
  length_ratio: 1
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 5.641756478
  speed: 6.032838939
  progress_ratio: 1.069319274
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootx_vel, 0.3197149669, 6.032838939, 5.641756478, 1.223773067]
    - [ffoot, 0.0922921387, 0.278139162, 0.2581058166, 0.2241876183]
    - [rootz, 0.08776061333, -0.04459960992, -0.04287167702, 0.05103731579]
    - [bfoot_vel, 0.07005440325, 0.3567911849, 0.2381774691, 11.40985694]
    - [rooty, 0.06631643167, 0.1180417835, 0.1232807777, 0.1452784247]
    - [fshin_vel, 0.06198823361, 0.4550554619, 0.4416358716, 15.58983202]
    - [fthigh_vel, 0.06098891959, 0.01097976699, -0.03974265272, 6.973686642]
    - [ffoot_vel, 0.06061802436, 0.3923800019, 0.1848506535, 5.814917693]
    - [fshin, 0.06013123136, 0.01827346275, 0.01636052834, 0.4879486852]
    - [bfoot, 0.05459898582, 0.0713872682, 0.06395489685, 0.3785329012]
    - [rootz_vel, 0.04869763155, -0.08228951371, -0.07641634528, 0.6099283854]
    - [bthigh_vel, 0.04265153826, -0.3857933418, -0.3157780303, 12.31431541]
    - [bshin, 0.04257991266, 0.003581029598, 0.009235591363, 0.3642819236]
    - [fthigh, 0.0402344367, 0.3497749071, 0.3528201113, 0.2430075062]
    - [bthigh, 0.03533959991, 0.01829646036, 0.01960180702, 0.3905715157]
    - [bshin_vel, 0.03235273917, 0.05321166881, 0.02486953999, 9.635836976]
    - [rooty_vel, 0.01690946886, -0.1049977697, -0.09000391491, 1.706581317]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
wall_s: 12.64378174
evaluated_run:
  directory: half_cheetah_s7000_kept
  state: done
  completed_iterations: 75

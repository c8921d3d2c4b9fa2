# treward evaluate --reward half_cheetah_s7000_kept/reward_iter_075.yaml --policy half_cheetah_s7000_kept/policy_last.bin --bag bags/half_cheetah_s7000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
ground_truth: true
reward_expression: 57.01*rootz - 3.684*bthigh + 65.25*rootx_vel + 8.457*rootz*bthigh - 156.9*rootz*rootx_vel - 3.942*bthigh*rootx_vel - 68.14*rootz*bthigh*rootx_vel - 5.356*rootz_vel - 0.8519*bthigh_vel - 73.77*rootz_vel*bthigh_vel + 1.842*ffoot_vel - 111*rootz_vel^2 - 307.3*rootx_vel*bthigh_vel*fshin_vel + 364.6*rootx_vel*fshin_vel^2 + 106.6*rootx_vel*bthigh_vel^2 + 161.7*fshin_vel^2 + 151.1*fthigh*rootx_vel^2 + 89.7*rootx_vel^3 + 168.9*ffoot*fshin_vel^2 - 386.3*fthigh*bthigh_vel*fshin_vel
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
  policy_file: half_cheetah_s7000_kept/policy_last.bin
  pooled:
    episodes: 30
    return_mean: 5488.828208
    return_std: 47.0816551
    mean_x_velocity: 5.921594606
    mean_length: 1000
  std_of_seed_means: 14.87136083
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 5506.747175
        return_std: 32.2778288
        mean_x_velocity: 5.939476899
        mean_length: 1000
        returns: [5518.488079, 5502.001108, 5497.990497, 5529.271408, 5517.228423, 5454.221531, 5522.352624, 5556.263428, 5524.507544, 5445.147111]
        x_velocities: [5.952289344, 5.933925336, 5.930887321, 5.963074223, 5.950060349, 5.886981601, 5.955234067, 5.99053601, 5.955493012, 5.876287723]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 5470.333578
        return_std: 52.84086475
        mean_x_velocity: 5.902443089
        mean_length: 1000
        returns: [5417.222053, 5522.810996, 5471.756104, 5472.156271, 5396.016798, 5492.865866, 5495.02084, 5523.614529, 5534.828273, 5377.044048]
        x_velocities: [5.848497296, 5.957753598, 5.90430012, 5.905311891, 5.824956785, 5.925364631, 5.927233451, 5.955989119, 5.965526978, 5.80949702]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 5489.40387
        return_std: 46.39568301
        mean_x_velocity: 5.922863832
        mean_length: 1000
        returns: [5503.247871, 5495.356182, 5436.298288, 5497.300483, 5372.56115, 5529.458122, 5525.25512, 5496.042381, 5514.397541, 5524.121565]
        x_velocities: [5.938734093, 5.928748941, 5.869271078, 5.932515448, 5.802037081, 5.965612967, 5.958916427, 5.927798323, 5.947484637, 5.957519321]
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
return_ratio: 1.043289026
learned_return_gap: 54138.93942
correlation:
  pearson: 0.7134225048
  pearson_without_learner: 0.9994771256
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 142195.7823, 1000]
    - [expert_policy_rollouts, 5516.444315, 135608.3857, 1000]
    - [expert_policy_rollouts, 5705.221824, 148680.9856, 1000]
    - [expert_policy_rollouts, 5535.580375, 139112.4829, 1000]
    - [expert_policy_rollouts, 5693.466849, 145256.4227, 1000]
    - [expert_policy_rollouts, 5525.734575, 138841.5592, 1000]
    - [expert_policy_rollouts, 5495.14379, 137744.9594, 1000]
    - [expert_policy_rollouts, 5663.237617, 145867.2235, 1000]
    - [expert_policy_rollouts, 5574.007402, 141443.5122, 1000]
    - [expert_policy_rollouts, 5575.568602, 141586.6489, 1000]
    - [expert_policy_rollouts, 5382.354018, 132631.9595, 1000]
    - [expert_policy_rollouts, 5637.947771, 144282.5915, 1000]
    - [expert_policy_rollouts, 5633.585168, 143507.044, 1000]
    - [expert_policy_rollouts, 5714.946025, 146582.0152, 1000]
    - [expert_policy_rollouts, 5591.384995, 144664.244, 1000]
    - [expert_policy_rollouts, 5620.163879, 143531.8831, 1000]
    - [expert_policy_rollouts, 5685.453349, 147587.099, 1000]
    - [expert_policy_rollouts, 5700.89128, 146412.5483, 1000]
    - [expert_policy_rollouts, 5620.805973, 143786.8655, 1000]
    - [expert_policy_rollouts, 5675.758826, 145890.2113, 1000]
    - [expert_policy_rollouts, 5658.891706, 145353.8343, 1000]
    - [expert_policy_rollouts, 5682.468694, 146918.272, 1000]
    - [expert_policy_rollouts, 5630.423941, 143713.5229, 1000]
    - [expert_policy_rollouts, 5615.643035, 142931.4783, 1000]
    - [expert_policy_rollouts, 5527.276105, 138874.8034, 1000]
    - [expert_policy_rollouts, 5542.543462, 139837.3192, 1000]
    - [expert_policy_rollouts, 5606.505707, 143621.406, 1000]
    - [expert_policy_rollouts, 5593.955701, 142173.2132, 1000]
    - [expert_policy_rollouts, 5660.693622, 144052.1868, 1000]
    - [expert_policy_rollouts, 5607.383154, 144444.4199, 1000]
    - [expert_policy_rollouts, 5701.912259, 147666.4594, 1000]
    - [expert_policy_rollouts, 5587.315214, 141713.6167, 1000]
    - [expert_policy_rollouts, 5580.017276, 141297.7668, 1000]
    - [expert_policy_rollouts, 5577.410829, 139116.1352, 1000]
    - [expert_policy_rollouts, 5658.118261, 145938.7905, 1000]
    - [expert_policy_rollouts, 5626.344991, 143554.9775, 1000]
    - [expert_policy_rollouts, 5572.835391, 140324.7345, 1000]
    - [expert_policy_rollouts, 5649.156632, 145045.9677, 1000]
    - [expert_policy_rollouts, 5675.92379, 146257.8869, 1000]
    - [expert_policy_rollouts, 5651.796395, 145774.2239, 1000]
    - [expert_policy_rollouts, 5651.299773, 145085.2623, 1000]
    - [expert_policy_rollouts, 5563.935557, 140980.1475, 1000]
    - [expert_policy_rollouts, 5715.930951, 147568.3486, 1000]
    - [expert_policy_rollouts, 5585.651744, 142459.7343, 1000]
    - [expert_policy_rollouts, 5588.122432, 140409.5435, 1000]
    - [expert_policy_rollouts, 5644.324053, 145025.1849, 1000]
    - [expert_policy_rollouts, 5592.972003, 141554.9127, 1000]
    - [expert_policy_rollouts, 5644.175305, 143085.1051, 1000]
    - [expert_policy_rollouts, 5653.833459, 143800.9781, 1000]
    - [expert_policy_rollouts, 5665.017827, 145923.9125, 1000]
    - [non_expert_demos, 2298.515696, 1152.943923, 1000]
    - [non_expert_demos, 2134.093618, -1024.378217, 1000]
    - [non_expert_demos, 2204.69435, 606.9472149, 1000]
    - [non_expert_demos, 1964.718455, -4220.600986, 1000]
    - [non_expert_demos, 1934.955604, -4395.873403, 1000]
    - [non_expert_demos, 2036.801623, -2856.132608, 1000]
    - [non_expert_demos, 2285.13282, 1397.05824, 1000]
    - [non_expert_demos, 2339.582405, 2267.316972, 1000]
    - [non_expert_demos, 2202.743987, -709.0077458, 1000]
    - [non_expert_demos, 2316.231245, 2493.062401, 1000]
    - [non_expert_demos, 2271.991954, 65.70550678, 1000]
    - [non_expert_demos, 2347.338198, 2739.789121, 1000]
    - [non_expert_demos, 2208.615923, -1209.40438, 1000]
    - [non_expert_demos, 2022.093812, -2796.747761, 1000]
    - [non_expert_demos, 2182.608348, -856.3116505, 1000]
    - [non_expert_demos, 2075.502065, -3585.628792, 1000]
    - [non_expert_demos, 2474.741706, 3943.732006, 1000]
    - [non_expert_demos, 2196.729856, 485.3518278, 1000]
    - [non_expert_demos, 2308.673346, 840.1791993, 1000]
    - [non_expert_demos, 2042.810372, -3580.737086, 1000]
    - [learner_rollouts, 5501.339517, 65244.40999, 1000]
    - [learner_rollouts, 5527.640671, 65077.51049, 1000]
    - [learner_rollouts, 5437.241628, 62737.89, 1000]
    - [learner_rollouts, 5591.715074, 68622.35726, 1000]
    - [learner_rollouts, 5566.19084, 69015.38436, 1000]
    - [learner_rollouts, 5487.180659, 66749.98526, 1000]
    - [learner_rollouts, 5500.570103, 65535.08818, 1000]
    - [learner_rollouts, 5451.595835, 64700.82179, 1000]
    - [learner_rollouts, 5494.382101, 64375.19016, 1000]
    - [learner_rollouts, 5450.539222, 63701.90699, 1000]
    - [learner_rollouts, 5469.943134, 65804.55782, 1000]
    - [learner_rollouts, 5480.952191, 63849.46183, 1000]
    - [learner_rollouts, 5260.662627, 59502.94091, 1000]
    - [learner_rollouts, 5521.667788, 64594.72807, 1000]
    - [learner_rollouts, 5463.987625, 63042.56066, 1000]
    - [learner_rollouts, 5449.544225, 64426.86532, 1000]
    - [learner_rollouts, 5487.073192, 64534.11199, 1000]
    - [learner_rollouts, 5411.080575, 61889.06531, 1000]
    - [learner_rollouts, 5489.656938, 64235.8578, 1000]
    - [learner_rollouts, 5320.822356, 57976.9046, 1000]
    - [learner_rollouts, 5485.8584, 66447.38489, 1000]
    - [learner_rollouts, 5469.620788, 64872.96439, 1000]
    - [learner_rollouts, 5519.957582, 66121.80407, 1000]
    - [learner_rollouts, 5541.726606, 66806.43428, 1000]
    - [learner_rollouts, 5522.668838, 64055.78012, 1000]
    - [learner_rollouts, 5469.309828, 64563.40371, 1000]
    - [learner_rollouts, 5557.707912, 66812.14422, 1000]
    - [learner_rollouts, 5463.63443, 64262.32832, 1000]
    - [learner_rollouts, 5520.26769, 65182.33577, 1000]
    - [learner_rollouts, 5490.546663, 65421.89561, 1000]
    - [learner_rollouts, 5409.523336, 62013.54614, 1000]
    - [learner_rollouts, 5472.965422, 64905.08565, 1000]
    - [learner_rollouts, 5489.472718, 65759.19688, 1000]
    - [learner_rollouts, 5475.115628, 63868.43438, 1000]
    - [learner_rollouts, 5484.492767, 63313.04744, 1000]
    - [learner_rollouts, 5486.356692, 64701.65457, 1000]
    - [learner_rollouts, 5491.495052, 66126.88397, 1000]
    - [learner_rollouts, 5505.487135, 65483.32064, 1000]
    - [learner_rollouts, 5468.886748, 63083.29941, 1000]
    - [learner_rollouts, 5554.806372, 66093.99331, 1000]
    - [learner_rollouts, 5409.115949, 63082.46299, 1000]
    - [learner_rollouts, 5540.615162, 66291.04672, 1000]
    - [learner_rollouts, 5463.647408, 64802.71089, 1000]
    - [learner_rollouts, 5566.791738, 67791.05318, 1000]
    - [learner_rollouts, 5499.470916, 65424.49322, 1000]
    - [learner_rollouts, 5611.580221, 68065.31657, 1000]
    - [learner_rollouts, 5511.960774, 65622.24726, 1000]
    - [learner_rollouts, 5460.311121, 64503.1338, 1000]
    - [learner_rollouts, 5520.510443, 66255.6361, 1000]
    - [learner_rollouts, 5508.408129, 65218.4329, 1000]
    - [learner_rollouts, 5471.615114, 65078.69295, 1000]
    - [learner_rollouts, 5443.721398, 64516.24231, 1000]
    - [learner_rollouts, 5378.909514, 61038.41187, 1000]
    - [learner_rollouts, 5497.072037, 65545.18461, 1000]
    - [learner_rollouts, 5360.62364, 62368.6101, 1000]
    - [learner_rollouts, 5434.63973, 64802.13264, 1000]
    - [learner_rollouts, 5521.326621, 64220.48071, 1000]
    - [learner_rollouts, 5413.762197, 61795.87168, 1000]
    - [learner_rollouts, 5496.945834, 64063.15258, 1000]
    - [learner_rollouts, 5498.928397, 64930.65752, 1000]
    - [learner_rollouts, 5481.694118, 65075.92451, 1000]
    - [learner_rollouts, 5442.562758, 64604.14889, 1000]
    - [learner_rollouts, 5482.865734, 66228.86555, 1000]
    - [learner_rollouts, 5453.873567, 65275.58415, 1000]
    - [learner_rollouts, 5349.91198, 61452.04324, 1000]
    - [learner_rollouts, 5574.244124, 66683.17787, 1000]
    - [learner_rollouts, 5549.167189, 67047.24936, 1000]
    - [learner_rollouts, 5406.310985, 61856.84408, 1000]
    - [learner_rollouts, 5470.217493, 63310.92543, 1000]
    - [learner_rollouts, 5522.017643, 66159.6654, 1000]
    - [learner_rollouts, 5441.389412, 63291.56779, 1000]
    - [learner_rollouts, 5541.46083, 64438.27052, 1000]
    - [learner_rollouts, 5484.873158, 64675.92804, 1000]
    - [learner_rollouts, 5438.802688, 62403.31713, 1000]
    - [learner_rollouts, 5518.481603, 66259.2406, 1000]
    - [learner_rollouts, 5472.897189, 65683.22777, 1000]
    - [learner_rollouts, 5494.176652, 64591.30545, 1000]
    - [learner_rollouts, 5454.777286, 62409.09813, 1000]
    - [learner_rollouts, 5401.646088, 62181.67659, 1000]
    - [learner_rollouts, 5476.896442, 65372.98293, 1000]
wasserstein:
  w1: 1.028563586
  w2: 1.059674796
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does
  summary: does what the demos do (its base covers 1.05 x the demos' distance per episode (rootx_vel 5.92, the demos' 5.64); episodes 1000 steps, the demos' 1000; largest gap ffoot 1.91 spreads)
  largest_gap: 1.906615994
  largest_gap_state: ffoot
  mean_gap: 0.5498493229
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
  speed: 5.921480241
  progress_ratio: 1.049580971
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [ffoot, 1.906615994, -0.169333882, 0.2581058166, 0.2241876183]
    - [fthigh, 1.525372899, -0.01785695281, 0.3528201113, 0.2430075062]
    - [rooty, 1.118807116, -0.03918695067, 0.1232807777, 0.1452784247]
    - [rootz, 0.9796566542, -0.09287072305, -0.04287167702, 0.05103731579]
    - [ffoot_vel, 0.491787451, -0.2424636001, 0.1848506535, 5.814917693]
    - [fthigh_vel, 0.4553521011, -0.1238823261, -0.03974265272, 6.973686642]
    - [rootx_vel, 0.4102725616, 5.921480241, 5.641756478, 1.223773067]
    - [fshin_vel, 0.3819635256, -0.1873889921, 0.4416358716, 15.58983202]
    - [bshin, 0.3336265522, 0.1307689398, 0.009235591363, 0.3642819236]
    - [fshin, 0.2762374377, 0.07293681592, 0.01636052834, 0.4879486852]
    - [bthigh_vel, 0.2748874979, -0.001051373317, -0.3157780303, 12.31431541]
    - [rootz_vel, 0.2525203333, -0.06264337392, -0.07641634528, 0.6099283854]
    - [bshin_vel, 0.2354938014, -0.08379804421, 0.02486953999, 9.635836976]
    - [bfoot, 0.2266435541, 0.03458057431, 0.06395489685, 0.3785329012]
    - [bthigh, 0.177238733, 0.06962920535, 0.01960180702, 0.3905715157]
    - [rooty_vel, 0.1545598932, -0.05113638566, -0.09000391491, 1.706581317]
    - [bfoot_vel, 0.1464023839, 0.377607284, 0.2381774691, 11.40985694]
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
wall_s: 13.09464706

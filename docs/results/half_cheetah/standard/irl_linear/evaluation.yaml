# treward evaluate --reward /work/main/runs/results_half_cheetah_standard/irl_linear/reward.yaml --policy /work/main/runs/results_half_cheetah_standard/irl_linear/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: 15.82*rootz + 0.9908*rooty + 0.4947*bthigh + 0.8684*bshin - 2.378*bfoot + 1.48*fthigh + 2.307*fshin + 1.62*ffoot + 43.32*rootx_vel - 1.611*rootz_vel - 1.797*rooty_vel - 0.3911*bthigh_vel + 0.5072*bshin_vel + 0.1906*bfoot_vel - 0.3101*fthigh_vel + 0.2866*fshin_vel + 1.152*ffoot_vel
reward_parameters: 17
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
  policy_file: /work/main/runs/results_half_cheetah_standard/irl_linear/policy.bin
  pooled:
    episodes: 30
    return_mean: 5664.507301
    return_std: 52.31481222
    mean_x_velocity: 6.07867536
    mean_length: 1000
  std_of_seed_means: 9.140121046
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 5657.89803
        return_std: 34.5960467
        mean_x_velocity: 6.071843111
        mean_length: 1000
        returns: [5672.016213, 5719.630963, 5675.733801, 5688.727793, 5612.44966, 5599.411903, 5678.609962, 5655.300972, 5641.660548, 5635.438484]
        x_velocities: [6.086927189, 6.131348662, 6.089201316, 6.102311935, 6.024845628, 6.010709286, 6.095448716, 6.072649155, 6.057061359, 6.047927864]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 5677.432272
        return_std: 45.3005034
        mean_x_velocity: 6.092105699
        mean_length: 1000
        returns: [5654.373585, 5673.674094, 5695.731909, 5640.818445, 5724.292023, 5713.982804, 5677.069172, 5701.074883, 5725.12092, 5568.18489]
        x_velocities: [6.069843619, 6.088666718, 6.110849041, 6.056723641, 6.140590058, 6.12743806, 6.091672784, 6.116012996, 6.141591701, 5.977668372]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 5658.191599
        return_std: 68.63578687
        mean_x_velocity: 6.072077271
        mean_length: 1000
        returns: [5665.90431, 5574.068105, 5538.065071, 5675.171859, 5715.722202, 5768.403445, 5585.600278, 5659.140858, 5722.771872, 5677.067994]
        x_velocities: [6.080895495, 5.987001652, 5.947783967, 6.086123295, 6.131476982, 6.185664444, 5.998270543, 6.076743963, 6.134987787, 6.09182458]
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
return_ratio: 1.076867586
correlation:
  pearson: 0.9996272669
  pearson_without_learner: 0.9999178975
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, 13670.30857, 1000]
    - [expert_policy_rollouts, 5516.444315, 12968.73918, 1000]
    - [expert_policy_rollouts, 5705.221824, 14283.30446, 1000]
    - [expert_policy_rollouts, 5535.580375, 13070.3224, 1000]
    - [expert_policy_rollouts, 5693.466849, 14107.68683, 1000]
    - [expert_policy_rollouts, 5525.734575, 13046.96639, 1000]
    - [expert_policy_rollouts, 5495.14379, 13003.96776, 1000]
    - [expert_policy_rollouts, 5663.237617, 13980.12847, 1000]
    - [expert_policy_rollouts, 5574.007402, 13480.70754, 1000]
    - [expert_policy_rollouts, 5575.568602, 13388.28633, 1000]
    - [expert_policy_rollouts, 5382.354018, 12309.26529, 1000]
    - [expert_policy_rollouts, 5637.947771, 13809.76475, 1000]
    - [expert_policy_rollouts, 5633.585168, 13792.4957, 1000]
    - [expert_policy_rollouts, 5714.946025, 14283.23005, 1000]
    - [expert_policy_rollouts, 5591.384995, 13525.6155, 1000]
    - [expert_policy_rollouts, 5620.163879, 13642.13813, 1000]
    - [expert_policy_rollouts, 5685.453349, 14195.29624, 1000]
    - [expert_policy_rollouts, 5700.89128, 14156.81638, 1000]
    - [expert_policy_rollouts, 5620.805973, 13691.41729, 1000]
    - [expert_policy_rollouts, 5675.758826, 14015.2351, 1000]
    - [expert_policy_rollouts, 5658.891706, 13889.10812, 1000]
    - [expert_policy_rollouts, 5682.468694, 14078.28651, 1000]
    - [expert_policy_rollouts, 5630.423941, 13727.58275, 1000]
    - [expert_policy_rollouts, 5615.643035, 13646.67331, 1000]
    - [expert_policy_rollouts, 5527.276105, 13176.63039, 1000]
    - [expert_policy_rollouts, 5542.543462, 13185.79981, 1000]
    - [expert_policy_rollouts, 5606.505707, 13687.93848, 1000]
    - [expert_policy_rollouts, 5593.955701, 13542.28185, 1000]
    - [expert_policy_rollouts, 5660.693622, 13869.78541, 1000]
    - [expert_policy_rollouts, 5607.383154, 13656.49209, 1000]
    - [expert_policy_rollouts, 5701.912259, 14129.71517, 1000]
    - [expert_policy_rollouts, 5587.315214, 13483.71814, 1000]
    - [expert_policy_rollouts, 5580.017276, 13460.71997, 1000]
    - [expert_policy_rollouts, 5577.410829, 13411.36354, 1000]
    - [expert_policy_rollouts, 5658.118261, 13970.58992, 1000]
    - [expert_policy_rollouts, 5626.344991, 13741.55415, 1000]
    - [expert_policy_rollouts, 5572.835391, 13391.67107, 1000]
    - [expert_policy_rollouts, 5649.156632, 13894.11637, 1000]
    - [expert_policy_rollouts, 5675.92379, 14072.83324, 1000]
    - [expert_policy_rollouts, 5651.796395, 13837.62003, 1000]
    - [expert_policy_rollouts, 5651.299773, 13845.60132, 1000]
    - [expert_policy_rollouts, 5563.935557, 13287.07109, 1000]
    - [expert_policy_rollouts, 5715.930951, 14308.47382, 1000]
    - [expert_policy_rollouts, 5585.651744, 13533.88479, 1000]
    - [expert_policy_rollouts, 5588.122432, 13489.15188, 1000]
    - [expert_policy_rollouts, 5644.324053, 13737.12266, 1000]
    - [expert_policy_rollouts, 5592.972003, 13520.74349, 1000]
    - [expert_policy_rollouts, 5644.175305, 13672.86808, 1000]
    - [expert_policy_rollouts, 5653.833459, 13825.80953, 1000]
    - [expert_policy_rollouts, 5665.017827, 13958.03977, 1000]
    - [non_expert_policy_rollouts, 2253.048671, -5480.714114, 1000]
    - [non_expert_policy_rollouts, 2483.141071, -4265.419918, 1000]
    - [non_expert_policy_rollouts, 2309.817851, -5540.661379, 1000]
    - [non_expert_policy_rollouts, 2513.220534, -4093.991719, 1000]
    - [non_expert_policy_rollouts, 2465.522603, -4477.759092, 1000]
    - [non_expert_policy_rollouts, 2499.323622, -4248.228871, 1000]
    - [non_expert_policy_rollouts, 2344.729081, -5025.835652, 1000]
    - [non_expert_policy_rollouts, 2428.871368, -4691.027559, 1000]
    - [non_expert_policy_rollouts, 2145.040223, -6162.37142, 1000]
    - [non_expert_policy_rollouts, 2074.018536, -6481.000683, 1000]
    - [non_expert_policy_rollouts, 2282.095231, -5407.904039, 1000]
    - [non_expert_policy_rollouts, 2145.208294, -6062.086744, 1000]
    - [non_expert_policy_rollouts, 2158.284768, -6023.22043, 1000]
    - [non_expert_policy_rollouts, 2288.684121, -5570.878127, 1000]
    - [non_expert_policy_rollouts, 2196.601662, -5789.17274, 1000]
    - [non_expert_policy_rollouts, 2318.664154, -5139.850932, 1000]
    - [non_expert_policy_rollouts, 2517.207544, -4193.784816, 1000]
    - [non_expert_policy_rollouts, 2461.692137, -4710.115921, 1000]
    - [non_expert_policy_rollouts, 2386.111393, -4700.760955, 1000]
    - [non_expert_policy_rollouts, 2273.439479, -5672.934538, 1000]
    - [non_expert_policy_rollouts, 2242.363703, -5615.764498, 1000]
    - [non_expert_policy_rollouts, 2142.991051, -5987.470874, 1000]
    - [non_expert_policy_rollouts, 2438.816749, -4461.796677, 1000]
    - [non_expert_policy_rollouts, 2454.872169, -4235.834521, 1000]
    - [non_expert_policy_rollouts, 2418.473596, -4779.067207, 1000]
    - [non_expert_policy_rollouts, 2325.415514, -5181.183174, 1000]
    - [non_expert_policy_rollouts, 2312.599291, -5395.057045, 1000]
    - [non_expert_policy_rollouts, 2246.085948, -5355.841299, 1000]
    - [non_expert_policy_rollouts, 2529.234624, -3925.517021, 1000]
    - [non_expert_policy_rollouts, 2019.626094, -6724.610527, 1000]
    - [non_expert_policy_rollouts, 2448.147397, -4606.837105, 1000]
    - [non_expert_policy_rollouts, 2373.906265, -5089.07461, 1000]
    - [non_expert_policy_rollouts, 2512.893303, -4489.498542, 1000]
    - [non_expert_policy_rollouts, 2567.304522, -3979.070444, 1000]
    - [non_expert_policy_rollouts, 2393.302011, -4741.128474, 1000]
    - [non_expert_policy_rollouts, 2209.172466, -5975.327673, 1000]
    - [non_expert_policy_rollouts, 2268.69878, -5565.014911, 1000]
    - [non_expert_policy_rollouts, 2368.124592, -4944.213283, 1000]
    - [non_expert_policy_rollouts, 2257.219707, -5657.865924, 1000]
    - [non_expert_policy_rollouts, 2162.927422, -6203.566345, 1000]
    - [non_expert_policy_rollouts, 2493.436446, -4257.236475, 1000]
    - [non_expert_policy_rollouts, 2439.904089, -4813.998705, 1000]
    - [non_expert_policy_rollouts, 2346.71562, -5355.378739, 1000]
    - [non_expert_policy_rollouts, 2524.365043, -4289.493931, 1000]
    - [non_expert_policy_rollouts, 2300.059187, -5446.024013, 1000]
    - [non_expert_policy_rollouts, 2361.521203, -4970.895103, 1000]
    - [non_expert_policy_rollouts, 2215.7994, -5742.465549, 1000]
    - [non_expert_policy_rollouts, 2430.059884, -4372.557887, 1000]
    - [non_expert_policy_rollouts, 2502.801995, -4204.39427, 1000]
    - [non_expert_policy_rollouts, 2230.398827, -5441.706869, 1000]
    - [learner_rollouts, 5746.871245, 13796.67628, 1000]
    - [learner_rollouts, 5715.34114, 13654.1465, 1000]
    - [learner_rollouts, 5716.895736, 13664.62314, 1000]
    - [learner_rollouts, 5723.002, 13707.94154, 1000]
    - [learner_rollouts, 5710.953544, 13717.27637, 1000]
    - [learner_rollouts, 5715.393998, 13639.14945, 1000]
    - [learner_rollouts, 5731.040354, 13781.30396, 1000]
    - [learner_rollouts, 5638.846149, 13196.45351, 1000]
    - [learner_rollouts, 5623.445389, 13172.04821, 1000]
    - [learner_rollouts, 5682.87965, 13445.49921, 1000]
    - [learner_rollouts, 5683.802789, 13483.78517, 1000]
    - [learner_rollouts, 5484.831698, 12426.3377, 1000]
    - [learner_rollouts, 5665.112402, 13429.59627, 1000]
    - [learner_rollouts, 5666.617955, 13409.72585, 1000]
    - [learner_rollouts, 5714.369039, 13731.34587, 1000]
    - [learner_rollouts, 5746.151786, 13829.96527, 1000]
    - [learner_rollouts, 5604.362117, 13019.60246, 1000]
    - [learner_rollouts, 5719.041866, 13634.82735, 1000]
    - [learner_rollouts, 5675.217567, 13528.55373, 1000]
    - [learner_rollouts, 5634.165362, 13208.23256, 1000]
    - [learner_rollouts, 5754.242828, 13900.13566, 1000]
    - [learner_rollouts, 5589.009811, 12989.64698, 1000]
    - [learner_rollouts, 5616.053787, 13173.01838, 1000]
    - [learner_rollouts, 5710.990904, 13662.82326, 1000]
    - [learner_rollouts, 5732.569114, 13769.53957, 1000]
    - [learner_rollouts, 5667.367839, 13474.2467, 1000]
    - [learner_rollouts, 5769.384789, 14020.45139, 1000]
    - [learner_rollouts, 5624.4269, 13200.2846, 1000]
    - [learner_rollouts, 5609.860584, 13135.12005, 1000]
    - [learner_rollouts, 5687.945944, 13559.44395, 1000]
    - [learner_rollouts, 5673.865604, 13435.21727, 1000]
    - [learner_rollouts, 5514.718647, 12641.0928, 1000]
    - [learner_rollouts, 5700.789655, 13607.99449, 1000]
    - [learner_rollouts, 5629.764965, 13249.33826, 1000]
    - [learner_rollouts, 5600.28674, 13025.63269, 1000]
    - [learner_rollouts, 5730.63686, 13778.74683, 1000]
    - [learner_rollouts, 5717.032815, 13643.36338, 1000]
    - [learner_rollouts, 5691.217421, 13530.20983, 1000]
    - [learner_rollouts, 5572.429799, 12891.79317, 1000]
    - [learner_rollouts, 5651.477932, 13359.01607, 1000]
    - [learner_rollouts, 5660.283653, 13354.47847, 1000]
    - [learner_rollouts, 5676.903762, 13456.52715, 1000]
    - [learner_rollouts, 5635.608654, 13187.86735, 1000]
    - [learner_rollouts, 5652.439752, 13288.46348, 1000]
    - [learner_rollouts, 5691.907921, 13528.65395, 1000]
    - [learner_rollouts, 5703.58931, 13621.52647, 1000]
    - [learner_rollouts, 5647.906306, 13349.57754, 1000]
    - [learner_rollouts, 5697.462728, 13546.00783, 1000]
    - [learner_rollouts, 5679.325074, 13460.34798, 1000]
    - [learner_rollouts, 5677.595367, 13445.4551, 1000]
wasserstein:
  w1: 0.9068213946
  w2: 0.9280695228
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 8.94010406

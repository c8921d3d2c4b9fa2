# treward evaluate --reward /work/main/runs/results_half_cheetah/irl_proposed/reward.yaml --policy /work/main/runs/results_half_cheetah/irl_proposed/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: -0.4994*ffoot*bshin_vel*ffoot_vel - 0.04139*bfoot*fshin*rootx_vel - 0.02848*ffoot*bfoot_vel*ffoot_vel + 0.4574*fshin*rootx_vel^2 - 0.06919*rootz*bthigh*fthigh - 0.3615*rootx_vel*bfoot_vel*fshin_vel + 0.5138*bthigh*rootx_vel^2 + 0.5611*fshin*rootx_vel*rooty_vel + 0.009816*rootx_vel*bshin_vel*ffoot_vel + 0.5744*bthigh_vel*fshin_vel^2 - 0.7621*bthigh*bshin*bthigh_vel + 0.6298*ffoot*rootx_vel*fshin_vel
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
  policy_file: /work/main/runs/results_half_cheetah/irl_proposed/policy.bin
  pooled:
    episodes: 30
    return_mean: -367.589526
    return_std: 14.69541232
    mean_x_velocity: -0.007197958664
    mean_length: 1000
  std_of_seed_means: 1.848178787
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: -366.1261523
        return_std: 15.85373773
        mean_x_velocity: -0.001871620125
        mean_length: 1000
        returns: [-341.4600995, -382.1939969, -378.9728146, -365.4351194, -348.5155278, -374.1695006, -376.3784899, -356.2267693, -347.8907954, -390.0184095]
        x_velocities: [0.01217001814, -0.006551572153, -0.002689627023, -0.01507524352, 0.009048935417, 0.000562182003, -0.01565150561, 0.001346745713, 0.008341735281, -0.01021786951]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -366.4456995
        return_std: 13.90004769
        mean_x_velocity: -0.009158667771
        mean_length: 1000
        returns: [-359.7762307, -371.6891422, -365.5982624, -371.0944173, -377.5859706, -348.4803682, -343.7780148, -385.3548023, -354.9633071, -386.1364796]
        x_velocities: [-0.001664541024, -0.02568112115, -0.001727815492, -0.007890982496, -0.03384205554, 0.01430215425, -0.00370330426, -0.01451649979, 0.008875916754, -0.02573842897]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: -370.1967262
        return_std: 13.89481231
        mean_x_velocity: -0.0105635881
        mean_length: 1000
        returns: [-360.2773421, -346.7112581, -366.8910315, -392.3512607, -366.2387469, -372.9768674, -352.2270961, -386.2026907, -375.8949798, -382.1959887]
        x_velocities: [0.001945616458, 0.01177322558, -0.01559272713, -0.03034603505, -0.009164538023, -0.008749251518, 0.003530031968, -0.02307049849, -0.03611523068, 0.0001535259458]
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
return_ratio: -0.06988167278
correlation:
  pearson: 0.8288263991
  pearson_without_learner: -0.9374547917
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, -216.6483086, 1000]
    - [expert_policy_rollouts, 5516.444315, -239.4449699, 1000]
    - [expert_policy_rollouts, 5705.221824, -274.3369008, 1000]
    - [expert_policy_rollouts, 5535.580375, -251.6935474, 1000]
    - [expert_policy_rollouts, 5693.466849, -235.7223809, 1000]
    - [expert_policy_rollouts, 5525.734575, -280.1537279, 1000]
    - [expert_policy_rollouts, 5495.14379, -238.59723, 1000]
    - [expert_policy_rollouts, 5663.237617, -226.0500087, 1000]
    - [expert_policy_rollouts, 5574.007402, -266.6544441, 1000]
    - [expert_policy_rollouts, 5575.568602, -254.4270967, 1000]
    - [expert_policy_rollouts, 5382.354018, -258.5899823, 1000]
    - [expert_policy_rollouts, 5637.947771, -268.4154342, 1000]
    - [expert_policy_rollouts, 5633.585168, -281.0504696, 1000]
    - [expert_policy_rollouts, 5714.946025, -243.9173125, 1000]
    - [expert_policy_rollouts, 5591.384995, -318.8767805, 1000]
    - [expert_policy_rollouts, 5620.163879, -264.1679201, 1000]
    - [expert_policy_rollouts, 5685.453349, -252.8126697, 1000]
    - [expert_policy_rollouts, 5700.89128, -240.1283296, 1000]
    - [expert_policy_rollouts, 5620.805973, -221.9589763, 1000]
    - [expert_policy_rollouts, 5675.758826, -259.9619215, 1000]
    - [expert_policy_rollouts, 5658.891706, -260.5578565, 1000]
    - [expert_policy_rollouts, 5682.468694, -317.7625545, 1000]
    - [expert_policy_rollouts, 5630.423941, -206.8101394, 1000]
    - [expert_policy_rollouts, 5615.643035, -244.2404496, 1000]
    - [expert_policy_rollouts, 5527.276105, -222.0747724, 1000]
    - [expert_policy_rollouts, 5542.543462, -245.4135934, 1000]
    - [expert_policy_rollouts, 5606.505707, -305.7344381, 1000]
    - [expert_policy_rollouts, 5593.955701, -267.1408163, 1000]
    - [expert_policy_rollouts, 5660.693622, -229.1177939, 1000]
    - [expert_policy_rollouts, 5607.383154, -292.3667204, 1000]
    - [expert_policy_rollouts, 5701.912259, -304.8290231, 1000]
    - [expert_policy_rollouts, 5587.315214, -253.4605316, 1000]
    - [expert_policy_rollouts, 5580.017276, -257.4620264, 1000]
    - [expert_policy_rollouts, 5577.410829, -211.8425245, 1000]
    - [expert_policy_rollouts, 5658.118261, -253.2456493, 1000]
    - [expert_policy_rollouts, 5626.344991, -248.3999013, 1000]
    - [expert_policy_rollouts, 5572.835391, -261.8880093, 1000]
    - [expert_policy_rollouts, 5649.156632, -286.9493377, 1000]
    - [expert_policy_rollouts, 5675.92379, -226.7298785, 1000]
    - [expert_policy_rollouts, 5651.796395, -246.027186, 1000]
    - [expert_policy_rollouts, 5651.299773, -227.2811978, 1000]
    - [expert_policy_rollouts, 5563.935557, -256.1250238, 1000]
    - [expert_policy_rollouts, 5715.930951, -233.9739213, 1000]
    - [expert_policy_rollouts, 5585.651744, -284.2065781, 1000]
    - [expert_policy_rollouts, 5588.122432, -250.0098945, 1000]
    - [expert_policy_rollouts, 5644.324053, -259.4390048, 1000]
    - [expert_policy_rollouts, 5592.972003, -259.7488159, 1000]
    - [expert_policy_rollouts, 5644.175305, -246.77511, 1000]
    - [expert_policy_rollouts, 5653.833459, -231.5721977, 1000]
    - [expert_policy_rollouts, 5665.017827, -262.703366, 1000]
    - [non_expert_policy_rollouts, 2253.048671, 54.12179337, 1000]
    - [non_expert_policy_rollouts, 2483.141071, 80.89684491, 1000]
    - [non_expert_policy_rollouts, 2309.817851, 114.5139853, 1000]
    - [non_expert_policy_rollouts, 2513.220534, 52.31891397, 1000]
    - [non_expert_policy_rollouts, 2465.522603, 90.24578721, 1000]
    - [non_expert_policy_rollouts, 2499.323622, 231.2036857, 1000]
    - [non_expert_policy_rollouts, 2344.729081, 126.2053349, 1000]
    - [non_expert_policy_rollouts, 2428.871368, 126.9879453, 1000]
    - [non_expert_policy_rollouts, 2145.040223, 52.40932663, 1000]
    - [non_expert_policy_rollouts, 2074.018536, 58.68531395, 1000]
    - [non_expert_policy_rollouts, 2282.095231, 116.6165433, 1000]
    - [non_expert_policy_rollouts, 2145.208294, -94.72323074, 1000]
    - [non_expert_policy_rollouts, 2158.284768, -1.961145597, 1000]
    - [non_expert_policy_rollouts, 2288.684121, 13.10985232, 1000]
    - [non_expert_policy_rollouts, 2196.601662, 32.87091968, 1000]
    - [non_expert_policy_rollouts, 2318.664154, 183.1043068, 1000]
    - [non_expert_policy_rollouts, 2517.207544, 72.24517028, 1000]
    - [non_expert_policy_rollouts, 2461.692137, 139.090596, 1000]
    - [non_expert_policy_rollouts, 2386.111393, 106.1949635, 1000]
    - [non_expert_policy_rollouts, 2273.439479, 113.0843846, 1000]
    - [non_expert_policy_rollouts, 2242.363703, 172.5687342, 1000]
    - [non_expert_policy_rollouts, 2142.991051, 142.7158704, 1000]
    - [non_expert_policy_rollouts, 2438.816749, 71.90113778, 1000]
    - [non_expert_policy_rollouts, 2454.872169, 131.1094001, 1000]
    - [non_expert_policy_rollouts, 2418.473596, -105.2340031, 1000]
    - [non_expert_policy_rollouts, 2325.415514, 65.76125267, 1000]
    - [non_expert_policy_rollouts, 2312.599291, 146.3325663, 1000]
    - [non_expert_policy_rollouts, 2246.085948, -74.0667479, 1000]
    - [non_expert_policy_rollouts, 2529.234624, -16.76441395, 1000]
    - [non_expert_policy_rollouts, 2019.626094, 18.03879194, 1000]
    - [non_expert_policy_rollouts, 2448.147397, 100.4958914, 1000]
    - [non_expert_policy_rollouts, 2373.906265, 24.18535331, 1000]
    - [non_expert_policy_rollouts, 2512.893303, 83.9600303, 1000]
    - [non_expert_policy_rollouts, 2567.304522, 25.71443307, 1000]
    - [non_expert_policy_rollouts, 2393.302011, -11.06196746, 1000]
    - [non_expert_policy_rollouts, 2209.172466, 130.9279867, 1000]
    - [non_expert_policy_rollouts, 2268.69878, 101.0601686, 1000]
    - [non_expert_policy_rollouts, 2368.124592, 192.1063733, 1000]
    - [non_expert_policy_rollouts, 2257.219707, 192.943957, 1000]
    - [non_expert_policy_rollouts, 2162.927422, 169.472095, 1000]
    - [non_expert_policy_rollouts, 2493.436446, 84.78989036, 1000]
    - [non_expert_policy_rollouts, 2439.904089, 257.3092958, 1000]
    - [non_expert_policy_rollouts, 2346.71562, 132.7930686, 1000]
    - [non_expert_policy_rollouts, 2524.365043, 98.88725262, 1000]
    - [non_expert_policy_rollouts, 2300.059187, -115.5150122, 1000]
    - [non_expert_policy_rollouts, 2361.521203, 4.622132752, 1000]
    - [non_expert_policy_rollouts, 2215.7994, 6.836700019, 1000]
    - [non_expert_policy_rollouts, 2430.059884, 88.21091697, 1000]
    - [non_expert_policy_rollouts, 2502.801995, 10.25133348, 1000]
    - [non_expert_policy_rollouts, 2230.398827, 102.907554, 1000]
    - [learner_rollouts, -372.1364483, -25442.5753, 1000]
    - [learner_rollouts, -374.1260364, -22521.75387, 1000]
    - [learner_rollouts, -353.015018, -24453.7142, 1000]
    - [learner_rollouts, -428.6399185, -24821.41189, 1000]
    - [learner_rollouts, -364.7814077, -25346.13001, 1000]
    - [learner_rollouts, -398.7578472, -25636.02614, 1000]
    - [learner_rollouts, -358.0704643, -25124.97345, 1000]
    - [learner_rollouts, -357.7841172, -23159.44469, 1000]
    - [learner_rollouts, -348.7020656, -24998.23994, 1000]
    - [learner_rollouts, -354.1183758, -25213.37584, 1000]
    - [learner_rollouts, -351.2762247, -22345.25464, 1000]
    - [learner_rollouts, -407.5012115, -25680.56417, 1000]
    - [learner_rollouts, -360.9775605, -22695.86333, 1000]
    - [learner_rollouts, -370.9576043, -23330.41078, 1000]
    - [learner_rollouts, -379.6887358, -25029.74864, 1000]
    - [learner_rollouts, -365.4667883, -25101.0775, 1000]
    - [learner_rollouts, -365.9488745, -23149.60899, 1000]
    - [learner_rollouts, -361.378615, -25702.09127, 1000]
    - [learner_rollouts, -361.288223, -25512.28331, 1000]
    - [learner_rollouts, -378.1915779, -25746.34649, 1000]
    - [learner_rollouts, -360.4867322, -24919.72332, 1000]
    - [learner_rollouts, -382.6068982, -25186.39235, 1000]
    - [learner_rollouts, -370.0194472, -22558.67037, 1000]
    - [learner_rollouts, -344.6709241, -25734.52346, 1000]
    - [learner_rollouts, -344.1866073, -23855.1848, 1000]
    - [learner_rollouts, -357.8250867, -22419.59295, 1000]
    - [learner_rollouts, -348.1448236, -24964.53394, 1000]
    - [learner_rollouts, -374.5634392, -25038.31967, 1000]
    - [learner_rollouts, -343.5493219, -25776.69648, 1000]
    - [learner_rollouts, -380.7452284, -23796.68293, 1000]
    - [learner_rollouts, -345.1724133, -24500.33076, 1000]
    - [learner_rollouts, -366.9687698, -23788.43576, 1000]
    - [learner_rollouts, -400.0336335, -25530.31192, 1000]
    - [learner_rollouts, -328.2315433, -23997.19436, 1000]
    - [learner_rollouts, -394.6925136, -25665.94971, 1000]
    - [learner_rollouts, -344.3138938, -25746.4989, 1000]
    - [learner_rollouts, -361.3631108, -24324.25123, 1000]
    - [learner_rollouts, -346.9494974, -24660.70675, 1000]
    - [learner_rollouts, -380.0686296, -24725.23806, 1000]
    - [learner_rollouts, -350.6143128, -22380.29984, 1000]
    - [learner_rollouts, -365.2950669, -24789.41439, 1000]
    - [learner_rollouts, -356.7702173, -22478.25875, 1000]
    - [learner_rollouts, -335.7794912, -24544.15355, 1000]
    - [learner_rollouts, -360.6957414, -22097.84642, 1000]
    - [learner_rollouts, -318.0667523, -23954.94387, 1000]
    - [learner_rollouts, -374.1967558, -23065.43416, 1000]
    - [learner_rollouts, -378.2375741, -23926.76465, 1000]
    - [learner_rollouts, -356.6952946, -25869.29872, 1000]
    - [learner_rollouts, -339.3514344, -23054.79439, 1000]
    - [learner_rollouts, -365.4696783, -23720.89015, 1000]
wasserstein:
  w1: 16.64816784
  w2: 18.62654432
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 7.511358129

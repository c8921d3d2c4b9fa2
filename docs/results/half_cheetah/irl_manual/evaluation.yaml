# treward evaluate --reward /work/main/runs/results_half_cheetah/irl_manual/reward.yaml --policy /work/main/runs/results_half_cheetah/irl_manual/policy.bin --bag /work/main/data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: 1.898*rootx_vel - 26.07*rooty^2 + 0.321*rootz_vel^2
reward_parameters: 3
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
  policy_file: /work/main/runs/results_half_cheetah/irl_manual/policy.bin
  pooled:
    episodes: 30
    return_mean: -635.0152589
    return_std: 39.84997923
    mean_x_velocity: -0.3409163574
    mean_length: 1000
  std_of_seed_means: 7.173969005
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: -627.586577
        return_std: 46.21071538
        mean_x_velocity: -0.3338594123
        mean_length: 1000
        returns: [-675.1290079, -633.9226735, -520.6942391, -639.9764221, -567.7901688, -620.4182235, -680.1946009, -645.5086869, -652.1126035, -640.1191439]
        x_velocities: [-0.3796361435, -0.3423971859, -0.2312178074, -0.3482603333, -0.2770482183, -0.3264438677, -0.382665185, -0.3544421549, -0.3529879453, -0.3434952819]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -644.7137256
        return_std: 34.72232843
        mean_x_velocity: -0.3501138363
        mean_length: 1000
        returns: [-655.2559713, -640.3235088, -690.7829203, -621.8117872, -674.6883253, -612.8336543, -661.0264294, -606.6915884, -588.7755406, -694.9475304]
        x_velocities: [-0.3583932863, -0.3459475293, -0.3971822215, -0.3271109278, -0.3817981637, -0.3176199875, -0.3697929827, -0.3098057283, -0.2961964975, -0.3972910382]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: -632.7454742
        return_std: 35.61733754
        mean_x_velocity: -0.3387758235
        mean_length: 1000
        returns: [-600.1001724, -678.1943819, -601.7321854, -640.0857557, -594.3061238, -663.4631826, -598.3227938, -699.9961427, -638.0536798, -613.2003234]
        x_velocities: [-0.3016526408, -0.38419585, -0.3061058767, -0.348525282, -0.3071929001, -0.36637859, -0.3014690441, -0.4036483667, -0.3487782658, -0.3198114187]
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
return_ratio: -0.1207214172
correlation:
  pearson: 0.227393579
  pearson_without_learner: 0.813673865
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5620.620708, -22313.43919, 1000]
    - [expert_policy_rollouts, 5516.444315, -17571.66526, 1000]
    - [expert_policy_rollouts, 5705.221824, -20725.53222, 1000]
    - [expert_policy_rollouts, 5535.580375, -18178.15245, 1000]
    - [expert_policy_rollouts, 5693.466849, -19737.27723, 1000]
    - [expert_policy_rollouts, 5525.734575, -15317.75443, 1000]
    - [expert_policy_rollouts, 5495.14379, -23791.17481, 1000]
    - [expert_policy_rollouts, 5663.237617, -18649.68608, 1000]
    - [expert_policy_rollouts, 5574.007402, -28409.60428, 1000]
    - [expert_policy_rollouts, 5575.568602, -23117.19267, 1000]
    - [expert_policy_rollouts, 5382.354018, -25452.86298, 1000]
    - [expert_policy_rollouts, 5637.947771, -20788.93311, 1000]
    - [expert_policy_rollouts, 5633.585168, -20953.66114, 1000]
    - [expert_policy_rollouts, 5714.946025, -18098.11047, 1000]
    - [expert_policy_rollouts, 5591.384995, -15983.31874, 1000]
    - [expert_policy_rollouts, 5620.163879, -21821.57932, 1000]
    - [expert_policy_rollouts, 5685.453349, -20944.33692, 1000]
    - [expert_policy_rollouts, 5700.89128, -20441.36566, 1000]
    - [expert_policy_rollouts, 5620.805973, -20474.27809, 1000]
    - [expert_policy_rollouts, 5675.758826, -19560.71375, 1000]
    - [expert_policy_rollouts, 5658.891706, -17588.22825, 1000]
    - [expert_policy_rollouts, 5682.468694, -17712.65225, 1000]
    - [expert_policy_rollouts, 5630.423941, -18451.73864, 1000]
    - [expert_policy_rollouts, 5615.643035, -23098.91434, 1000]
    - [expert_policy_rollouts, 5527.276105, -21415.13095, 1000]
    - [expert_policy_rollouts, 5542.543462, -22561.17256, 1000]
    - [expert_policy_rollouts, 5606.505707, -21546.04512, 1000]
    - [expert_policy_rollouts, 5593.955701, -17343.69992, 1000]
    - [expert_policy_rollouts, 5660.693622, -16696.79944, 1000]
    - [expert_policy_rollouts, 5607.383154, -26638.70593, 1000]
    - [expert_policy_rollouts, 5701.912259, -16669.05176, 1000]
    - [expert_policy_rollouts, 5587.315214, -20333.73981, 1000]
    - [expert_policy_rollouts, 5580.017276, -18984.45293, 1000]
    - [expert_policy_rollouts, 5577.410829, -19812.69883, 1000]
    - [expert_policy_rollouts, 5658.118261, -28408.08337, 1000]
    - [expert_policy_rollouts, 5626.344991, -23201.4321, 1000]
    - [expert_policy_rollouts, 5572.835391, -26430.91217, 1000]
    - [expert_policy_rollouts, 5649.156632, -21761.68378, 1000]
    - [expert_policy_rollouts, 5675.92379, -21792.81343, 1000]
    - [expert_policy_rollouts, 5651.796395, -16754.97922, 1000]
    - [expert_policy_rollouts, 5651.299773, -16379.19936, 1000]
    - [expert_policy_rollouts, 5563.935557, -18339.3309, 1000]
    - [expert_policy_rollouts, 5715.930951, -19436.56812, 1000]
    - [expert_policy_rollouts, 5585.651744, -19018.12607, 1000]
    - [expert_policy_rollouts, 5588.122432, -24624.84085, 1000]
    - [expert_policy_rollouts, 5644.324053, -21040.16946, 1000]
    - [expert_policy_rollouts, 5592.972003, -18016.0541, 1000]
    - [expert_policy_rollouts, 5644.175305, -17858.4047, 1000]
    - [expert_policy_rollouts, 5653.833459, -19734.36666, 1000]
    - [expert_policy_rollouts, 5665.017827, -17326.85947, 1000]
    - [non_expert_policy_rollouts, 2253.048671, -90299.84065, 1000]
    - [non_expert_policy_rollouts, 2483.141071, -134240.1903, 1000]
    - [non_expert_policy_rollouts, 2309.817851, -96246.96447, 1000]
    - [non_expert_policy_rollouts, 2513.220534, -70232.55866, 1000]
    - [non_expert_policy_rollouts, 2465.522603, -100743.6926, 1000]
    - [non_expert_policy_rollouts, 2499.323622, -115607.2033, 1000]
    - [non_expert_policy_rollouts, 2344.729081, -89502.40292, 1000]
    - [non_expert_policy_rollouts, 2428.871368, -86438.45809, 1000]
    - [non_expert_policy_rollouts, 2145.040223, -176820.6564, 1000]
    - [non_expert_policy_rollouts, 2074.018536, -125675.6984, 1000]
    - [non_expert_policy_rollouts, 2282.095231, -93798.61816, 1000]
    - [non_expert_policy_rollouts, 2145.208294, -164833.1438, 1000]
    - [non_expert_policy_rollouts, 2158.284768, -119646.9565, 1000]
    - [non_expert_policy_rollouts, 2288.684121, -96047.83107, 1000]
    - [non_expert_policy_rollouts, 2196.601662, -167623.721, 1000]
    - [non_expert_policy_rollouts, 2318.664154, -109301.4788, 1000]
    - [non_expert_policy_rollouts, 2517.207544, -80272.35358, 1000]
    - [non_expert_policy_rollouts, 2461.692137, -99621.90472, 1000]
    - [non_expert_policy_rollouts, 2386.111393, -180531.1801, 1000]
    - [non_expert_policy_rollouts, 2273.439479, -125115.8882, 1000]
    - [non_expert_policy_rollouts, 2242.363703, -83575.61317, 1000]
    - [non_expert_policy_rollouts, 2142.991051, -189677.5372, 1000]
    - [non_expert_policy_rollouts, 2438.816749, -79957.09959, 1000]
    - [non_expert_policy_rollouts, 2454.872169, -137498.3106, 1000]
    - [non_expert_policy_rollouts, 2418.473596, -92500.38979, 1000]
    - [non_expert_policy_rollouts, 2325.415514, -185802.856, 1000]
    - [non_expert_policy_rollouts, 2312.599291, -126083.0873, 1000]
    - [non_expert_policy_rollouts, 2246.085948, -147377.3334, 1000]
    - [non_expert_policy_rollouts, 2529.234624, -100547.7065, 1000]
    - [non_expert_policy_rollouts, 2019.626094, -154629.6074, 1000]
    - [non_expert_policy_rollouts, 2448.147397, -107885.3235, 1000]
    - [non_expert_policy_rollouts, 2373.906265, -99212.36298, 1000]
    - [non_expert_policy_rollouts, 2512.893303, -74881.34619, 1000]
    - [non_expert_policy_rollouts, 2567.304522, -95488.59806, 1000]
    - [non_expert_policy_rollouts, 2393.302011, -113826.3553, 1000]
    - [non_expert_policy_rollouts, 2209.172466, -101544.5481, 1000]
    - [non_expert_policy_rollouts, 2268.69878, -138717.6235, 1000]
    - [non_expert_policy_rollouts, 2368.124592, -98587.77756, 1000]
    - [non_expert_policy_rollouts, 2257.219707, -90073.48551, 1000]
    - [non_expert_policy_rollouts, 2162.927422, -127445.9359, 1000]
    - [non_expert_policy_rollouts, 2493.436446, -118214.2655, 1000]
    - [non_expert_policy_rollouts, 2439.904089, -76086.25939, 1000]
    - [non_expert_policy_rollouts, 2346.71562, -74330.55768, 1000]
    - [non_expert_policy_rollouts, 2524.365043, -66259.23853, 1000]
    - [non_expert_policy_rollouts, 2300.059187, -406453.4849, 1000]
    - [non_expert_policy_rollouts, 2361.521203, -128322.1315, 1000]
    - [non_expert_policy_rollouts, 2215.7994, -186480.0403, 1000]
    - [non_expert_policy_rollouts, 2430.059884, -149430.031, 1000]
    - [non_expert_policy_rollouts, 2502.801995, -67124.36552, 1000]
    - [non_expert_policy_rollouts, 2230.398827, -109987.3259, 1000]
    - [learner_rollouts, -649.7625465, -38472.92387, 1000]
    - [learner_rollouts, -670.3238764, -38046.55203, 1000]
    - [learner_rollouts, -604.3251582, -37206.83525, 1000]
    - [learner_rollouts, -640.4132918, -39172.3193, 1000]
    - [learner_rollouts, -623.5837184, -38314.61178, 1000]
    - [learner_rollouts, -651.3808611, -39879.06723, 1000]
    - [learner_rollouts, -645.6090983, -38688.27947, 1000]
    - [learner_rollouts, -656.6349403, -37306.5754, 1000]
    - [learner_rollouts, -620.4297008, -39537.97951, 1000]
    - [learner_rollouts, -669.3934167, -40111.88386, 1000]
    - [learner_rollouts, -616.8662005, -36370.41742, 1000]
    - [learner_rollouts, -622.6679317, -38217.72932, 1000]
    - [learner_rollouts, -615.1239493, -39050.3548, 1000]
    - [learner_rollouts, -614.8381186, -36094.89248, 1000]
    - [learner_rollouts, -665.9748111, -36825.25343, 1000]
    - [learner_rollouts, -707.1519569, -35428.02741, 1000]
    - [learner_rollouts, -621.4644065, -36214.13562, 1000]
    - [learner_rollouts, -678.3506961, -37309.59684, 1000]
    - [learner_rollouts, -642.100594, -37531.89987, 1000]
    - [learner_rollouts, -628.741939, -37064.68319, 1000]
    - [learner_rollouts, -630.9462782, -37167.84092, 1000]
    - [learner_rollouts, -588.4676963, -73903.88813, 1000]
    - [learner_rollouts, -644.3272442, -39268.09889, 1000]
    - [learner_rollouts, -646.9566325, -37172.11137, 1000]
    - [learner_rollouts, -654.0629062, -37922.36003, 1000]
    - [learner_rollouts, -632.5180886, -63153.84473, 1000]
    - [learner_rollouts, -643.4788919, -38176.87089, 1000]
    - [learner_rollouts, -686.076314, -42826.27806, 1000]
    - [learner_rollouts, -602.3754858, -36066.53538, 1000]
    - [learner_rollouts, -598.9978468, -36657.30112, 1000]
    - [learner_rollouts, -620.3053122, -35057.83705, 1000]
    - [learner_rollouts, -414.6120108, -178975.9104, 1000]
    - [learner_rollouts, -702.1813843, -36872.20268, 1000]
    - [learner_rollouts, -692.2201688, -39389.63001, 1000]
    - [learner_rollouts, -655.9375315, -36371.56841, 1000]
    - [learner_rollouts, -634.8255504, -38074.38435, 1000]
    - [learner_rollouts, -659.0183655, -35836.17089, 1000]
    - [learner_rollouts, -640.8905217, -37173.90463, 1000]
    - [learner_rollouts, -650.9982969, -38565.68579, 1000]
    - [learner_rollouts, -326.2219945, -241857.0256, 1000]
    - [learner_rollouts, -699.8619647, -38886.85991, 1000]
    - [learner_rollouts, -684.147787, -39709.45445, 1000]
    - [learner_rollouts, -689.4699321, -35155.78397, 1000]
    - [learner_rollouts, -681.6410408, -36397.07834, 1000]
    - [learner_rollouts, -637.4797899, -37761.60492, 1000]
    - [learner_rollouts, -308.4328654, -327103.4258, 1000]
    - [learner_rollouts, -681.120208, -36597.75696, 1000]
    - [learner_rollouts, -665.3671709, -36238.92419, 1000]
    - [learner_rollouts, -564.297364, -35197.12922, 1000]
    - [learner_rollouts, -616.660245, -36587.99314, 1000]
wasserstein:
  w1: 7.578558888
  w2: 7.64881639
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 7.048529768

# treward evaluate --reward runs/hopper_bf16_seed1/reward.yaml --policy runs/hopper_bf16_seed1/policy.bin --bag bags/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 0.7977*foot_joint + 0.1226*rootz_vel - 91.59*foot_joint*rootz_vel + 229.6*rootz + 1.782*rootz*foot_joint + 0.3061*rootz*rootz_vel - 175.1*rootz*foot_joint*rootz_vel + 266.5*rootx_vel + 438.2*rootz*rootx_vel + 6.558*foot_joint*rootx_vel + 11.59*rootz*foot_joint*rootx_vel + 123.2*rootz^2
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
  policy_file: runs/hopper_bf16_seed1/policy.bin
  pooled:
    episodes: 30
    return_mean: 2922.139386
    return_std: 11.02171444
    mean_x_velocity: 1.923007492
    mean_length: 1000
  std_of_seed_means: 2.275148134
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2921.447063
        return_std: 5.340967396
        mean_x_velocity: 1.922316866
        mean_length: 1000
        returns: [2923.815497, 2909.714447, 2919.124406, 2924.572235, 2928.75391, 2920.186903, 2916.36686, 2926.560878, 2925.587572, 2919.787922]
        x_velocities: [1.924692539, 1.910575793, 1.919997486, 1.925441196, 1.92961823, 1.921055826, 1.917244136, 1.927435011, 1.926455331, 1.920653117]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2925.206754
        return_std: 17.12381102
        mean_x_velocity: 1.926074604
        mean_length: 1000
        returns: [2922.572203, 2952.590844, 2912.786625, 2960.905901, 2924.733758, 2926.299715, 2913.9643, 2913.394225, 2903.695927, 2921.124046]
        x_velocities: [1.923443948, 1.953452288, 1.913655458, 1.961779845, 1.92560204, 1.927173002, 1.914827088, 1.914262473, 1.904557304, 1.921992592]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2919.764341
        return_std: 5.211030054
        mean_x_velocity: 1.920631005
        mean_length: 1000
        returns: [2923.118618, 2925.113219, 2921.56061, 2912.244176, 2920.901002, 2910.789195, 2925.349365, 2917.091125, 2925.729403, 2915.746702]
        x_velocities: [1.923992511, 1.925979788, 1.922436166, 1.913108103, 1.921768929, 1.911642153, 1.926210687, 1.917961242, 1.926599207, 1.916611268]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/hopper_expert.bin
  pooled:
    episodes: 30
    return_mean: 2463.934307
    return_std: 577.518711
    mean_x_velocity: 2.418037298
    mean_length: 721.2
  std_of_seed_means: 83.41120646
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2581.399178
        return_std: 583.5519365
        mean_x_velocity: 2.424354855
        mean_length: 754.6
        returns: [3379.653408, 1932.947694, 3445.971063, 2782.209376, 2411.215829, 2084.144846, 3360.933049, 2369.580221, 1956.855635, 2090.480656]
        x_velocities: [2.380447263, 2.380101647, 2.446761558, 2.431391836, 2.475199408, 2.428693264, 2.361713866, 2.495780048, 2.409985023, 2.433474635]
        lengths: [1000, 572, 1000, 811, 694, 608, 1000, 678, 574, 609]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2414.563876
        return_std: 558.7470996
        mean_x_velocity: 2.423980192
        mean_length: 705
        returns: [1916.121119, 1937.215737, 2324.675437, 2165.87632, 3452.093117, 2140.684079, 2770.105381, 1901.658318, 3394.744669, 2142.464586]
        x_velocities: [2.380218985, 2.399445559, 2.501846279, 2.449704604, 2.463285017, 2.420473811, 2.416475644, 2.378538454, 2.395544166, 2.434269401]
        lengths: [567, 570, 664, 628, 997, 626, 811, 563, 1000, 624]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2395.839866
        return_std: 571.821749
        mean_x_velocity: 2.405776848
        mean_length: 704
        returns: [1944.573461, 2991.053858, 2013.46254, 2325.080912, 1990.215745, 3349.412828, 2008.431155, 2060.917044, 1893.431686, 3381.819434]
        x_velocities: [2.376814659, 2.46268309, 2.419266494, 2.435202076, 2.397103371, 2.350209035, 2.416519044, 2.441425832, 2.37593357, 2.382611304]
        lengths: [576, 864, 589, 677, 586, 1000, 588, 599, 561, 1000]
expert_demos:
  episodes: 100
  return_mean: 2896.27899
  return_std: 627.2191142
expert_reference: expert_demos
expert_return: 2896.27899
return_ratio: 1.008928835
learned_return_gap: -24568.79497
correlation:
  pearson: 0.9951117561
  pearson_without_learner: 0.9995758959
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 203406.8427, 615]
    - [expert_policy_rollouts, 2415.016147, 230875.7777, 694]
    - [expert_policy_rollouts, 3387.591443, 336795.8459, 1000]
    - [expert_policy_rollouts, 2084.353348, 200813.1994, 609]
    - [expert_policy_rollouts, 3296.192459, 329261.5087, 1000]
    - [expert_policy_rollouts, 2962.441948, 286774.7782, 857]
    - [expert_policy_rollouts, 2101.138328, 202637.6299, 615]
    - [expert_policy_rollouts, 3376.881325, 335811.5635, 1000]
    - [expert_policy_rollouts, 1881.148712, 183053.7637, 558]
    - [expert_policy_rollouts, 1892.253901, 183913.6446, 561]
    - [expert_policy_rollouts, 3342.698954, 331822.1203, 1000]
    - [expert_policy_rollouts, 2858.172387, 277149.0585, 827]
    - [expert_policy_rollouts, 2063.049775, 198424.6354, 603]
    - [expert_policy_rollouts, 2754.524868, 268196.5207, 803]
    - [expert_policy_rollouts, 1902.00548, 184690.6694, 563]
    - [expert_policy_rollouts, 2355.665594, 227683.4825, 690]
    - [expert_policy_rollouts, 3411.334743, 334364.351, 1000]
    - [expert_policy_rollouts, 3313.238531, 330002.6515, 1000]
    - [expert_policy_rollouts, 3347.450402, 333251.9721, 1000]
    - [expert_policy_rollouts, 2111.066679, 203871.2821, 617]
    - [expert_policy_rollouts, 2801.170187, 272506.8734, 814]
    - [expert_policy_rollouts, 1902.301164, 184826.5717, 564]
    - [expert_policy_rollouts, 2198.966202, 212435.7874, 640]
    - [expert_policy_rollouts, 3354.748848, 333968.1874, 1000]
    - [expert_policy_rollouts, 3388.446619, 335824.0686, 1000]
    - [expert_policy_rollouts, 3355.262676, 332925.6646, 1000]
    - [expert_policy_rollouts, 2391.464557, 230466.2139, 693]
    - [expert_policy_rollouts, 2804.322816, 273997.9871, 819]
    - [expert_policy_rollouts, 2843.594141, 278394.83, 830]
    - [expert_policy_rollouts, 1939.166559, 187904.5135, 573]
    - [expert_policy_rollouts, 3377.31092, 334475.9069, 1000]
    - [expert_policy_rollouts, 2817.246567, 275874.9654, 824]
    - [expert_policy_rollouts, 2829.605766, 276811.948, 826]
    - [expert_policy_rollouts, 2195.366114, 212470.8275, 640]
    - [expert_policy_rollouts, 1964.933583, 190821.0076, 578]
    - [expert_policy_rollouts, 1925.718408, 186890.9245, 570]
    - [expert_policy_rollouts, 3336.98401, 330816.4426, 1000]
    - [expert_policy_rollouts, 1969.879389, 191248.7312, 578]
    - [expert_policy_rollouts, 3339.269664, 332596.2671, 1000]
    - [expert_policy_rollouts, 2613.449208, 248479.4116, 744]
    - [expert_policy_rollouts, 2115.782163, 203713.9923, 614]
    - [expert_policy_rollouts, 3026.759532, 296917.7907, 886]
    - [expert_policy_rollouts, 1909.161281, 185462.6415, 564]
    - [expert_policy_rollouts, 3377.520915, 334033.1314, 1000]
    - [expert_policy_rollouts, 3404.78196, 336851.8343, 1000]
    - [expert_policy_rollouts, 1950.96442, 189811.5327, 575]
    - [expert_policy_rollouts, 1898.119469, 184493.8952, 562]
    - [expert_policy_rollouts, 1970.540393, 191373.5387, 582]
    - [expert_policy_rollouts, 3020.859916, 296232.8865, 884]
    - [expert_policy_rollouts, 3381.750612, 334918.7054, 1000]
    - [non_expert_demos, 356.8176428, 30801.22461, 138]
    - [non_expert_demos, 524.5630916, 42542.98276, 175]
    - [non_expert_demos, 539.4126617, 45139.22199, 177]
    - [non_expert_demos, 16.02808935, 2981.287929, 23]
    - [non_expert_demos, 48.0373694, 8857.942607, 69]
    - [non_expert_demos, 548.4131757, 45465.77627, 178]
    - [non_expert_demos, 549.3959249, 44735.01776, 181]
    - [non_expert_demos, 624.7874542, 53184.63311, 207]
    - [non_expert_demos, 549.0829718, 46028.76577, 179]
    - [non_expert_demos, 552.783422, 46032.68266, 178]
    - [non_expert_demos, 19.10565975, 3262.117299, 24]
    - [non_expert_demos, 39.56042605, 7128.089153, 55]
    - [non_expert_demos, 557.0191899, 46660.41717, 180]
    - [non_expert_demos, 558.5926988, 46311.03615, 180]
    - [non_expert_demos, 502.0277962, 41132.73926, 167]
    - [non_expert_demos, 573.8676708, 46494.97492, 184]
    - [non_expert_demos, 349.484184, 29426.05892, 137]
    - [non_expert_demos, 358.5263713, 31058.45839, 140]
    - [non_expert_demos, 542.6291692, 45481.95549, 177]
    - [non_expert_demos, 553.5837508, 46144.05257, 178]
    - [learner_rollouts, 2924.194375, 308642.0985, 1000]
    - [learner_rollouts, 2915.045755, 307867.3272, 1000]
    - [learner_rollouts, 2922.014905, 308712.3343, 1000]
    - [learner_rollouts, 2924.883409, 308484.0491, 1000]
    - [learner_rollouts, 2916.443405, 307701.2168, 1000]
    - [learner_rollouts, 2913.05713, 307621.8986, 1000]
    - [learner_rollouts, 2917.179319, 307937.1926, 1000]
    - [learner_rollouts, 2919.099069, 308085.6689, 1000]
    - [learner_rollouts, 2909.888468, 307159.4438, 1000]
    - [learner_rollouts, 2915.548312, 307599.1907, 1000]
    - [learner_rollouts, 2924.21394, 308602.1373, 1000]
    - [learner_rollouts, 2916.802388, 307729.4874, 1000]
    - [learner_rollouts, 2922.653369, 308354.5375, 1000]
    - [learner_rollouts, 2922.973589, 308570.835, 1000]
    - [learner_rollouts, 2922.316996, 308383.1594, 1000]
    - [learner_rollouts, 2915.5869, 307615.2671, 1000]
    - [learner_rollouts, 2916.125158, 307911.7428, 1000]
    - [learner_rollouts, 2921.324642, 308206.6438, 1000]
    - [learner_rollouts, 2918.950386, 307904.0374, 1000]
    - [learner_rollouts, 2927.348904, 308648.684, 1000]
    - [learner_rollouts, 2913.672626, 307493.2144, 1000]
    - [learner_rollouts, 2923.771126, 308322.8541, 1000]
    - [learner_rollouts, 2918.080395, 308062.9024, 1000]
    - [learner_rollouts, 2914.792087, 307600.2581, 1000]
    - [learner_rollouts, 2916.76619, 307819.4211, 1000]
    - [learner_rollouts, 2920.664208, 308215.6032, 1000]
    - [learner_rollouts, 2917.240071, 307947.9554, 1000]
    - [learner_rollouts, 2910.514653, 307173.8364, 1000]
    - [learner_rollouts, 2912.965534, 307621.7998, 1000]
    - [learner_rollouts, 2925.57008, 308577.4861, 1000]
    - [learner_rollouts, 2926.820997, 308754.4424, 1000]
    - [learner_rollouts, 2926.312376, 308749.7519, 1000]
    - [learner_rollouts, 2918.978472, 307944.6181, 1000]
    - [learner_rollouts, 2940.270754, 309781.1946, 1000]
    - [learner_rollouts, 2922.784882, 308343.2587, 1000]
    - [learner_rollouts, 2910.68934, 307204.661, 1000]
    - [learner_rollouts, 2915.065039, 307782.587, 1000]
    - [learner_rollouts, 2926.808047, 308848.8684, 1000]
    - [learner_rollouts, 2948.838257, 310255.9498, 1000]
    - [learner_rollouts, 2915.359145, 307778.7361, 1000]
    - [learner_rollouts, 2914.191086, 307572.4758, 1000]
    - [learner_rollouts, 2913.54345, 307646.0835, 1000]
    - [learner_rollouts, 2926.137455, 308910.07, 1000]
    - [learner_rollouts, 2928.613588, 308913.9152, 1000]
    - [learner_rollouts, 2949.391163, 310393.4592, 1000]
    - [learner_rollouts, 2917.812433, 307940.1032, 1000]
    - [learner_rollouts, 2919.697776, 308117.8589, 1000]
    - [learner_rollouts, 2917.797558, 307979.3797, 1000]
    - [learner_rollouts, 2949.722424, 310370.115, 1000]
    - [learner_rollouts, 2913.848668, 307417.4305, 1000]
    - [learner_rollouts, 2912.91251, 307414.3882, 1000]
    - [learner_rollouts, 2920.786383, 308177.4579, 1000]
    - [learner_rollouts, 2924.600266, 308625.4871, 1000]
    - [learner_rollouts, 2934.266823, 309191.0887, 1000]
    - [learner_rollouts, 2922.30117, 308273.434, 1000]
    - [learner_rollouts, 2924.491746, 308726.1779, 1000]
    - [learner_rollouts, 2902.893388, 306515.5378, 1000]
    - [learner_rollouts, 2911.76157, 307339.3268, 1000]
    - [learner_rollouts, 2925.299041, 308837.4615, 1000]
    - [learner_rollouts, 2919.642265, 308071.3465, 1000]
    - [learner_rollouts, 2934.733966, 309408.3722, 1000]
    - [learner_rollouts, 2913.09854, 307402.2373, 1000]
    - [learner_rollouts, 2952.605141, 310742.5202, 1000]
    - [learner_rollouts, 2927.284564, 309139.2527, 1000]
    - [learner_rollouts, 2920.913387, 308192.993, 1000]
    - [learner_rollouts, 2914.287931, 307588.4458, 1000]
    - [learner_rollouts, 2929.223912, 308975.8191, 1000]
    - [learner_rollouts, 2903.258102, 306694.876, 1000]
    - [learner_rollouts, 2923.400818, 308422.3057, 1000]
    - [learner_rollouts, 2930.05559, 309063.2763, 1000]
    - [learner_rollouts, 2918.416568, 308078.6532, 1000]
    - [learner_rollouts, 2908.796932, 307151.6509, 1000]
    - [learner_rollouts, 2923.386185, 308227.4095, 1000]
    - [learner_rollouts, 2922.905489, 308557.9046, 1000]
    - [learner_rollouts, 2915.165664, 307614.7583, 1000]
    - [learner_rollouts, 2918.899998, 308075.0854, 1000]
    - [learner_rollouts, 2910.985787, 307258.289, 1000]
    - [learner_rollouts, 2921.071034, 308235.0007, 1000]
    - [learner_rollouts, 2920.387815, 308360.3906, 1000]
    - [learner_rollouts, 2925.683084, 308937.9332, 1000]
wasserstein:
  w1: 0.3556634589
  w2: 0.3901803954
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 10.87782851

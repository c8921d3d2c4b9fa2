# treward evaluate --reward runs/hop/s_sym12_term/reward.yaml --policy runs/hop/s_sym12_term/policy.bin --bag runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
reward_expression: -0.4896*foot_joint - 0.03978*rootz_vel - 75.47*foot_joint*rootz_vel + 278.6*rootz - 1.427*rootz*foot_joint + 0.009909*rootz*rootz_vel - 141.4*rootz*foot_joint*rootz_vel + 287.3*rootx_vel + 467.3*rootz*rootx_vel + 3.645*foot_joint*rootx_vel + 5.126*rootz*foot_joint*rootx_vel + 131.4*rootz^2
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
  policy_file: runs/hop/s_sym12_term/policy.bin
  pooled:
    episodes: 30
    return_mean: 2637.776765
    return_std: 20.76652297
    mean_x_velocity: 1.638566284
    mean_length: 1000
  std_of_seed_means: 4.598339617
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2642.975682
        return_std: 13.12545228
        mean_x_velocity: 1.643767633
        mean_length: 1000
        returns: [2639.790046, 2620.04579, 2661.10166, 2644.883132, 2658.393386, 2638.645443, 2654.8427, 2628.143883, 2631.108491, 2652.802285]
        x_velocities: [1.640590953, 1.620863226, 1.661909584, 1.645712323, 1.659169927, 1.639421903, 1.655627949, 1.628922208, 1.631904494, 1.653553765]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2631.794181
        return_std: 22.95770851
        mean_x_velocity: 1.632577622
        mean_length: 1000
        returns: [2668.129884, 2637.767837, 2647.286597, 2603.614045, 2635.63604, 2621.658592, 2589.091741, 2629.138411, 2624.238489, 2661.380172]
        x_velocities: [1.668934839, 1.638551237, 1.648071601, 1.604383826, 1.636442163, 1.622431824, 1.589828576, 1.629930549, 1.625020745, 1.662180855]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2638.560432
        return_std: 23.04294619
        mean_x_velocity: 1.639353598
        mean_length: 1000
        returns: [2620.28826, 2659.940266, 2626.054494, 2622.065456, 2668.573902, 2652.114484, 2670.338079, 2647.610324, 2599.238514, 2619.380546]
        x_velocities: [1.621078199, 1.660727798, 1.62682766, 1.622840862, 1.669364709, 1.652926009, 1.671160518, 1.648403033, 1.600000519, 1.620206671]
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
return_ratio: 0.9107467803
correlation:
  pearson: 0.9891092922
  pearson_without_learner: 0.9999096433
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 227105.2601, 615]
    - [expert_policy_rollouts, 2415.016147, 257549.928, 694]
    - [expert_policy_rollouts, 3387.591443, 375527.5672, 1000]
    - [expert_policy_rollouts, 2084.353348, 224276.6413, 609]
    - [expert_policy_rollouts, 3296.192459, 367485.1418, 1000]
    - [expert_policy_rollouts, 2962.441948, 319991.0815, 857]
    - [expert_policy_rollouts, 2101.138328, 226290.3446, 615]
    - [expert_policy_rollouts, 3376.881325, 374496.866, 1000]
    - [expert_policy_rollouts, 1881.148712, 204451.6892, 558]
    - [expert_policy_rollouts, 1892.253901, 205424.0427, 561]
    - [expert_policy_rollouts, 3342.698954, 370144.5472, 1000]
    - [expert_policy_rollouts, 2858.172387, 309262.4875, 827]
    - [expert_policy_rollouts, 2063.049775, 221669.0501, 603]
    - [expert_policy_rollouts, 2754.524868, 299242.7452, 803]
    - [expert_policy_rollouts, 1902.00548, 206300.7287, 563]
    - [expert_policy_rollouts, 2355.665594, 254241.3732, 690]
    - [expert_policy_rollouts, 3411.334743, 373202.0779, 1000]
    - [expert_policy_rollouts, 3313.238531, 368243.5897, 1000]
    - [expert_policy_rollouts, 3347.450402, 371720.0254, 1000]
    - [expert_policy_rollouts, 2111.066679, 227625.3216, 617]
    - [expert_policy_rollouts, 2801.170187, 304081.1367, 814]
    - [expert_policy_rollouts, 1902.301164, 206436.1162, 564]
    - [expert_policy_rollouts, 2198.966202, 237102.6752, 640]
    - [expert_policy_rollouts, 3354.748848, 372533.7965, 1000]
    - [expert_policy_rollouts, 3388.446619, 374527.2897, 1000]
    - [expert_policy_rollouts, 3355.262676, 371319.9816, 1000]
    - [expert_policy_rollouts, 2391.464557, 257150.5891, 693]
    - [expert_policy_rollouts, 2804.322816, 305762.9573, 819]
    - [expert_policy_rollouts, 2843.594141, 310626.8136, 830]
    - [expert_policy_rollouts, 1939.166559, 209908.8512, 573]
    - [expert_policy_rollouts, 3377.31092, 372935.9145, 1000]
    - [expert_policy_rollouts, 2817.246567, 307862.6142, 824]
    - [expert_policy_rollouts, 2829.605766, 308914.7928, 826]
    - [expert_policy_rollouts, 2195.366114, 237154.6945, 640]
    - [expert_policy_rollouts, 1964.933583, 213128.0308, 578]
    - [expert_policy_rollouts, 1925.718408, 208779.7887, 570]
    - [expert_policy_rollouts, 3336.98401, 369037.4266, 1000]
    - [expert_policy_rollouts, 1969.879389, 213590.4232, 578]
    - [expert_policy_rollouts, 3339.269664, 371077.7386, 1000]
    - [expert_policy_rollouts, 2613.449208, 277303.1641, 744]
    - [expert_policy_rollouts, 2115.782163, 227434.8156, 614]
    - [expert_policy_rollouts, 3026.759532, 331329.2413, 886]
    - [expert_policy_rollouts, 1909.161281, 207137.55, 564]
    - [expert_policy_rollouts, 3377.520915, 372467.1563, 1000]
    - [expert_policy_rollouts, 3404.78196, 375474.3997, 1000]
    - [expert_policy_rollouts, 1950.96442, 211988.161, 575]
    - [expert_policy_rollouts, 1898.119469, 206066.5521, 562]
    - [expert_policy_rollouts, 1970.540393, 213776.8731, 582]
    - [expert_policy_rollouts, 3020.859916, 330537.3947, 884]
    - [expert_policy_rollouts, 3381.750612, 373409.2447, 1000]
    - [non_expert_policy_rollouts, 540.9842744, 49907.01133, 174]
    - [non_expert_policy_rollouts, 545.5255818, 50375.26621, 176]
    - [non_expert_policy_rollouts, 541.1590557, 49909.0287, 174]
    - [non_expert_policy_rollouts, 543.0863819, 49904.59451, 174]
    - [non_expert_policy_rollouts, 541.8253137, 50036.03299, 174]
    - [non_expert_policy_rollouts, 546.4280025, 50411.5241, 176]
    - [non_expert_policy_rollouts, 542.4153959, 50027.36032, 174]
    - [non_expert_policy_rollouts, 566.6236106, 52892.26468, 182]
    - [non_expert_policy_rollouts, 544.4183423, 50186.81492, 175]
    - [non_expert_policy_rollouts, 545.4462927, 50326.71463, 176]
    - [non_expert_policy_rollouts, 546.3284502, 51239.10957, 178]
    - [non_expert_policy_rollouts, 548.9950349, 50904.17827, 178]
    - [non_expert_policy_rollouts, 542.7284825, 49895.7369, 174]
    - [non_expert_policy_rollouts, 539.9765712, 49815.20028, 174]
    - [non_expert_policy_rollouts, 542.821074, 50137.54913, 175]
    - [non_expert_policy_rollouts, 546.5391838, 50500.7093, 176]
    - [non_expert_policy_rollouts, 542.6164225, 50295.96108, 176]
    - [non_expert_policy_rollouts, 548.6345585, 50722.59801, 177]
    - [non_expert_policy_rollouts, 540.2408069, 49868.21356, 174]
    - [non_expert_policy_rollouts, 544.1410666, 50217.2853, 175]
    - [non_expert_policy_rollouts, 539.5196453, 49637.67666, 173]
    - [non_expert_policy_rollouts, 537.172122, 49500.39857, 173]
    - [non_expert_policy_rollouts, 540.173977, 49854.76255, 174]
    - [non_expert_policy_rollouts, 536.7135174, 49514.39899, 173]
    - [non_expert_policy_rollouts, 541.5321629, 49925.09322, 174]
    - [non_expert_policy_rollouts, 541.9099782, 49948.2546, 175]
    - [non_expert_policy_rollouts, 546.7835393, 50591.64339, 176]
    - [non_expert_policy_rollouts, 545.5761153, 50202.56197, 175]
    - [non_expert_policy_rollouts, 567.154999, 52826.33383, 182]
    - [non_expert_policy_rollouts, 541.3154225, 49938.53815, 174]
    - [non_expert_policy_rollouts, 540.7336754, 49889.9615, 174]
    - [non_expert_policy_rollouts, 537.6635674, 49458.50669, 173]
    - [non_expert_policy_rollouts, 556.2994601, 51525.02458, 178]
    - [non_expert_policy_rollouts, 545.2089226, 50324.44528, 176]
    - [non_expert_policy_rollouts, 545.3301343, 50375.33902, 176]
    - [non_expert_policy_rollouts, 535.8658241, 49381.72394, 173]
    - [non_expert_policy_rollouts, 543.4341056, 50069.22637, 175]
    - [non_expert_policy_rollouts, 543.5913134, 50105.65529, 175]
    - [non_expert_policy_rollouts, 548.4210051, 50712.71438, 177]
    - [non_expert_policy_rollouts, 543.928883, 50193.09455, 175]
    - [non_expert_policy_rollouts, 543.4709484, 50183.46112, 175]
    - [non_expert_policy_rollouts, 541.546891, 49947.91556, 175]
    - [non_expert_policy_rollouts, 537.6922492, 49505.75616, 173]
    - [non_expert_policy_rollouts, 541.944941, 50009.00288, 174]
    - [non_expert_policy_rollouts, 555.7256498, 52154.19365, 181]
    - [non_expert_policy_rollouts, 541.4158308, 49887.31505, 174]
    - [non_expert_policy_rollouts, 541.323877, 49964.93085, 174]
    - [non_expert_policy_rollouts, 557.9607629, 51925.86167, 179]
    - [non_expert_policy_rollouts, 546.5680869, 51126.32684, 178]
    - [non_expert_policy_rollouts, 542.4999961, 50002.57427, 175]
    - [learner_rollouts, 2656.831979, 337014.7143, 1000]
    - [learner_rollouts, 2683.123778, 338237.0844, 1000]
    - [learner_rollouts, 2639.276035, 334308.587, 1000]
    - [learner_rollouts, 2616.373807, 331695.4837, 1000]
    - [learner_rollouts, 2627.161098, 331700.6734, 1000]
    - [learner_rollouts, 2624.710699, 334104.6774, 1000]
    - [learner_rollouts, 2626.660937, 333818.2964, 1000]
    - [learner_rollouts, 2632.313737, 331853.3774, 1000]
    - [learner_rollouts, 2616.289138, 331962.5778, 1000]
    - [learner_rollouts, 2605.261556, 331034.5492, 1000]
    - [learner_rollouts, 2645.939422, 334328.5612, 1000]
    - [learner_rollouts, 2633.561863, 335598.9633, 1000]
    - [learner_rollouts, 2641.806335, 332020.6844, 1000]
    - [learner_rollouts, 2595.516737, 330370.8683, 1000]
    - [learner_rollouts, 2599.636177, 331480.0779, 1000]
    - [learner_rollouts, 2661.134824, 335133.746, 1000]
    - [learner_rollouts, 2652.698024, 338856.1724, 1000]
    - [learner_rollouts, 2648.992868, 335266.1998, 1000]
    - [learner_rollouts, 2631.103064, 333112.5922, 1000]
    - [learner_rollouts, 2645.644308, 335416.7924, 1000]
    - [learner_rollouts, 2659.775223, 335872.5564, 1000]
    - [learner_rollouts, 2602.018286, 334415.3491, 1000]
    - [learner_rollouts, 2600.840294, 333304.9437, 1000]
    - [learner_rollouts, 2621.335287, 332318.2366, 1000]
    - [learner_rollouts, 2653.847917, 340763.0111, 1000]
    - [learner_rollouts, 2644.002907, 335154.1431, 1000]
    - [learner_rollouts, 2623.214941, 331178.5421, 1000]
    - [learner_rollouts, 2662.659232, 335824.1234, 1000]
    - [learner_rollouts, 2651.773055, 334925.8661, 1000]
    - [learner_rollouts, 2674.475715, 336784.8526, 1000]
    - [learner_rollouts, 2623.741898, 331881.6328, 1000]
    - [learner_rollouts, 2611.080432, 330883.7014, 1000]
    - [learner_rollouts, 2650.877601, 334845.6786, 1000]
    - [learner_rollouts, 2640.555764, 333844.974, 1000]
    - [learner_rollouts, 2639.801006, 334197.8909, 1000]
    - [learner_rollouts, 2638.154059, 334109.5616, 1000]
    - [learner_rollouts, 2675.007753, 338552.7317, 1000]
    - [learner_rollouts, 2566.493483, 327368.0071, 1000]
    - [learner_rollouts, 2649.337892, 333466.7557, 1000]
    - [learner_rollouts, 2685.438302, 337574.2969, 1000]
    - [learner_rollouts, 2640.291386, 338229.6834, 1000]
    - [learner_rollouts, 2656.348287, 342656.0447, 1000]
    - [learner_rollouts, 2653.418153, 333596.0198, 1000]
    - [learner_rollouts, 2667.798165, 335097.259, 1000]
    - [learner_rollouts, 2630.730164, 332480.0985, 1000]
    - [learner_rollouts, 2632.765793, 332218.8403, 1000]
    - [learner_rollouts, 2635.514195, 331942.7341, 1000]
    - [learner_rollouts, 2646.394793, 333741.5417, 1000]
    - [learner_rollouts, 2673.434333, 337416.7901, 1000]
    - [learner_rollouts, 2672.754588, 336639.8316, 1000]
wasserstein:
  w1: 0.3368981145
  w2: 0.3604149123
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 22.77034706

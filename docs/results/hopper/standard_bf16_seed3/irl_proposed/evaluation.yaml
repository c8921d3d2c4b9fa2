# treward evaluate --reward runs/hopper_bf16_seed3/reward.yaml --policy runs/hopper_bf16_seed3/policy.bin --bag bags/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 4.073*foot_joint + 0.4417*rootz_vel - 104.7*foot_joint*rootz_vel + 426.7*rootz + 7.546*rootz*foot_joint + 0.77*rootz*rootz_vel - 201.4*rootz*foot_joint*rootz_vel + 283.1*rootx_vel + 463.8*rootz*rootx_vel + 10.93*foot_joint*rootx_vel + 19.55*rootz*foot_joint*rootx_vel + 209.2*rootz^2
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
  policy_file: runs/hopper_bf16_seed3/policy.bin
  pooled:
    episodes: 30
    return_mean: 2840.000032
    return_std: 9.803916076
    mean_x_velocity: 1.840766932
    mean_length: 1000
  std_of_seed_means: 1.907938823
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2842.630416
        return_std: 9.162292401
        mean_x_velocity: 1.84339722
        mean_length: 1000
        returns: [2849.282352, 2835.162539, 2848.080372, 2838.509505, 2835.204601, 2845.383242, 2837.085253, 2840.094434, 2832.658195, 2864.84367]
        x_velocities: [1.850048697, 1.835936851, 1.848831993, 1.839286877, 1.835964939, 1.846148876, 1.837876212, 1.840833981, 1.833427001, 1.865616778]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2838.164115
        return_std: 9.442626704
        mean_x_velocity: 1.838930862
        mean_length: 1000
        returns: [2832.147847, 2842.448631, 2836.192973, 2848.776358, 2818.216293, 2842.902394, 2848.540159, 2831.607599, 2832.05223, 2848.756665]
        x_velocities: [1.832908511, 1.843229271, 1.836955591, 1.849539796, 1.818985788, 1.843674501, 1.849297114, 1.832394437, 1.832815502, 1.849508106]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2839.205565
        return_std: 10.21365843
        mean_x_velocity: 1.839972715
        mean_length: 1000
        returns: [2836.932525, 2851.117787, 2830.32872, 2826.737534, 2854.678457, 2835.746032, 2850.234802, 2841.155009, 2842.481654, 2822.643126]
        x_velocities: [1.837677409, 1.851884544, 1.831094621, 1.827520669, 1.855439925, 1.836523927, 1.851002156, 1.841926275, 1.84324537, 1.82341225]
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
return_ratio: 0.9805685302
learned_return_gap: -52488.37124
correlation:
  pearson: 0.9824692583
  pearson_without_learner: 0.9994016694
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 293861.1044, 615]
    - [expert_policy_rollouts, 2415.016147, 332622.3731, 694]
    - [expert_policy_rollouts, 3387.591443, 488130.009, 1000]
    - [expert_policy_rollouts, 2084.353348, 290327.9521, 609]
    - [expert_policy_rollouts, 3296.192459, 479510.3752, 1000]
    - [expert_policy_rollouts, 2962.441948, 413892.8183, 857]
    - [expert_policy_rollouts, 2101.138328, 292973.273, 615]
    - [expert_policy_rollouts, 3376.881325, 486953.8286, 1000]
    - [expert_policy_rollouts, 1881.148712, 265332.8834, 558]
    - [expert_policy_rollouts, 1892.253901, 266563.9644, 561]
    - [expert_policy_rollouts, 3342.698954, 481946.0463, 1000]
    - [expert_policy_rollouts, 2858.172387, 400121.6228, 827]
    - [expert_policy_rollouts, 2063.049775, 286837.8116, 603]
    - [expert_policy_rollouts, 2754.524868, 387634.6779, 803]
    - [expert_policy_rollouts, 1902.00548, 267648.9034, 563]
    - [expert_policy_rollouts, 2355.665594, 329237.3879, 690]
    - [expert_policy_rollouts, 3411.334743, 484079.9753, 1000]
    - [expert_policy_rollouts, 3313.238531, 480149.8124, 1000]
    - [expert_policy_rollouts, 3347.450402, 484048.6127, 1000]
    - [expert_policy_rollouts, 2111.066679, 294717.1354, 617]
    - [expert_policy_rollouts, 2801.170187, 393742.4952, 814]
    - [expert_policy_rollouts, 1902.301164, 267914.2216, 564]
    - [expert_policy_rollouts, 2198.966202, 306986.9945, 640]
    - [expert_policy_rollouts, 3354.748848, 484823.2514, 1000]
    - [expert_policy_rollouts, 3388.446619, 486625.8583, 1000]
    - [expert_policy_rollouts, 3355.262676, 483153.2756, 1000]
    - [expert_policy_rollouts, 2391.464557, 332623.592, 693]
    - [expert_policy_rollouts, 2804.322816, 396362.0247, 819]
    - [expert_policy_rollouts, 2843.594141, 402782.758, 830]
    - [expert_policy_rollouts, 1939.166559, 272273.693, 573]
    - [expert_policy_rollouts, 3377.31092, 484924.1875, 1000]
    - [expert_policy_rollouts, 2817.246567, 399256.9568, 824]
    - [expert_policy_rollouts, 2829.605766, 400455.1898, 826]
    - [expert_policy_rollouts, 2195.366114, 307138.4124, 640]
    - [expert_policy_rollouts, 1964.933583, 276351.8346, 578]
    - [expert_policy_rollouts, 1925.718408, 270887.8672, 570]
    - [expert_policy_rollouts, 3336.98401, 480495.4582, 1000]
    - [expert_policy_rollouts, 1969.879389, 276841.0257, 578]
    - [expert_policy_rollouts, 3339.269664, 483198.6806, 1000]
    - [expert_policy_rollouts, 2613.449208, 357516.0354, 744]
    - [expert_policy_rollouts, 2115.782163, 294120.7644, 614]
    - [expert_policy_rollouts, 3026.759532, 429707.2901, 886]
    - [expert_policy_rollouts, 1909.161281, 268696.5904, 564]
    - [expert_policy_rollouts, 3377.520915, 484206.295, 1000]
    - [expert_policy_rollouts, 3404.78196, 487708.9052, 1000]
    - [expert_policy_rollouts, 1950.96442, 274996.2105, 575]
    - [expert_policy_rollouts, 1898.119469, 267372.9795, 562]
    - [expert_policy_rollouts, 1970.540393, 277321.5784, 582]
    - [expert_policy_rollouts, 3020.859916, 428643.8304, 884]
    - [expert_policy_rollouts, 3381.750612, 485494.6203, 1000]
    - [non_expert_demos, 356.8176428, 46512.28862, 138]
    - [non_expert_demos, 524.5630916, 62346.2149, 175]
    - [non_expert_demos, 539.4126617, 66062.44699, 177]
    - [non_expert_demos, 16.02808935, 5751.07233, 23]
    - [non_expert_demos, 48.0373694, 17132.35268, 69]
    - [non_expert_demos, 548.4131757, 66411.56456, 178]
    - [non_expert_demos, 549.3959249, 65410.62454, 181]
    - [non_expert_demos, 624.7874542, 78134.95683, 207]
    - [non_expert_demos, 549.0829718, 67325.6197, 179]
    - [non_expert_demos, 552.783422, 67157.97717, 178]
    - [non_expert_demos, 19.10565975, 6166.789031, 24]
    - [non_expert_demos, 39.56042605, 13722.17501, 55]
    - [non_expert_demos, 557.0191899, 68146.59114, 180]
    - [non_expert_demos, 558.5926988, 67550.78752, 180]
    - [non_expert_demos, 502.0277962, 60289.4684, 167]
    - [non_expert_demos, 573.8676708, 67694.23332, 184]
    - [non_expert_demos, 349.484184, 44650.39705, 137]
    - [non_expert_demos, 358.5263713, 46957.72335, 140]
    - [non_expert_demos, 542.6291692, 66539.37144, 177]
    - [non_expert_demos, 553.5837508, 67302.52263, 178]
    - [learner_rollouts, 2836.046701, 464535.521, 1000]
    - [learner_rollouts, 2841.46079, 463069.6455, 1000]
    - [learner_rollouts, 2850.164319, 464913.1873, 1000]
    - [learner_rollouts, 2834.188916, 464284.8266, 1000]
    - [learner_rollouts, 2849.135531, 464566.087, 1000]
    - [learner_rollouts, 2832.201441, 461912.2514, 1000]
    - [learner_rollouts, 2857.924772, 464927.1115, 1000]
    - [learner_rollouts, 2838.475502, 462836.9678, 1000]
    - [learner_rollouts, 2845.794155, 463933.556, 1000]
    - [learner_rollouts, 2827.185943, 462597.1025, 1000]
    - [learner_rollouts, 2840.921625, 464522.3159, 1000]
    - [learner_rollouts, 2828.86422, 462855.3714, 1000]
    - [learner_rollouts, 2815.565312, 461958.0866, 1000]
    - [learner_rollouts, 2853.008798, 464069.1131, 1000]
    - [learner_rollouts, 2820.399348, 462024.4155, 1000]
    - [learner_rollouts, 2812.522263, 460975.8021, 1000]
    - [learner_rollouts, 2833.678705, 462080.785, 1000]
    - [learner_rollouts, 2835.633801, 462471.4756, 1000]
    - [learner_rollouts, 2843.895704, 463291.0148, 1000]
    - [learner_rollouts, 2836.514313, 463920.7229, 1000]
    - [learner_rollouts, 2853.745644, 463934.1815, 1000]
    - [learner_rollouts, 2845.230922, 463811.1422, 1000]
    - [learner_rollouts, 2817.509044, 461214.483, 1000]
    - [learner_rollouts, 2831.913151, 462049.8982, 1000]
    - [learner_rollouts, 2821.172385, 461733.3891, 1000]
    - [learner_rollouts, 2810.982744, 461387.2447, 1000]
    - [learner_rollouts, 2844.569876, 462451.5919, 1000]
    - [learner_rollouts, 2829.458775, 462398.859, 1000]
    - [learner_rollouts, 2806.659954, 460280.6254, 1000]
    - [learner_rollouts, 2854.498872, 464794.3337, 1000]
    - [learner_rollouts, 2833.556718, 462841.2935, 1000]
    - [learner_rollouts, 2849.592487, 464591.1402, 1000]
    - [learner_rollouts, 2856.319922, 465197.8495, 1000]
    - [learner_rollouts, 2817.06795, 462915.8642, 1000]
    - [learner_rollouts, 2821.137887, 461852.5826, 1000]
    - [learner_rollouts, 2837.457596, 462535.3683, 1000]
    - [learner_rollouts, 2816.631771, 462767.3817, 1000]
    - [learner_rollouts, 2851.967991, 464752.6509, 1000]
    - [learner_rollouts, 2843.958754, 464294.5487, 1000]
    - [learner_rollouts, 2826.803517, 462248.8473, 1000]
    - [learner_rollouts, 2835.830257, 462536.0831, 1000]
    - [learner_rollouts, 2836.072593, 463777.8782, 1000]
    - [learner_rollouts, 2833.253057, 462649.9196, 1000]
    - [learner_rollouts, 2830.30828, 463237.9943, 1000]
    - [learner_rollouts, 2830.247163, 463240.5772, 1000]
    - [learner_rollouts, 2852.95021, 464193.2395, 1000]
    - [learner_rollouts, 2828.655545, 461557.1647, 1000]
    - [learner_rollouts, 2834.301799, 462405.7916, 1000]
    - [learner_rollouts, 2847.865111, 464662.8063, 1000]
    - [learner_rollouts, 2828.090153, 462537.2043, 1000]
    - [learner_rollouts, 2836.777376, 462239.5171, 1000]
    - [learner_rollouts, 2837.311883, 463677.6166, 1000]
    - [learner_rollouts, 2840.457987, 464010.3381, 1000]
    - [learner_rollouts, 2818.978631, 462913.2314, 1000]
    - [learner_rollouts, 2843.817432, 463731.1949, 1000]
    - [learner_rollouts, 2862.275888, 465918.9784, 1000]
    - [learner_rollouts, 2835.594134, 462531.6999, 1000]
    - [learner_rollouts, 2827.246599, 462153.6015, 1000]
    - [learner_rollouts, 2821.212191, 461998.0242, 1000]
    - [learner_rollouts, 2827.520339, 462847.9946, 1000]
    - [learner_rollouts, 2838.420582, 463485.9141, 1000]
    - [learner_rollouts, 2831.768358, 463235.6279, 1000]
    - [learner_rollouts, 2844.532646, 463802.4483, 1000]
    - [learner_rollouts, 2835.615886, 463289.9813, 1000]
    - [learner_rollouts, 2819.789985, 461864.5816, 1000]
    - [learner_rollouts, 2844.478241, 463109.8899, 1000]
    - [learner_rollouts, 2844.574644, 463792.2367, 1000]
    - [learner_rollouts, 2840.585067, 463323.1748, 1000]
    - [learner_rollouts, 2861.103921, 465699.1999, 1000]
    - [learner_rollouts, 2829.098738, 463258.2057, 1000]
    - [learner_rollouts, 2823.691249, 463084.8688, 1000]
    - [learner_rollouts, 2837.58121, 462725.3037, 1000]
    - [learner_rollouts, 2815.23798, 461867.9524, 1000]
    - [learner_rollouts, 2825.403215, 462933.2935, 1000]
    - [learner_rollouts, 2838.778939, 463559.0944, 1000]
    - [learner_rollouts, 2818.551477, 462074.9457, 1000]
    - [learner_rollouts, 2837.760069, 463385.0172, 1000]
    - [learner_rollouts, 2843.255145, 462615.0789, 1000]
    - [learner_rollouts, 2852.362882, 464325.8591, 1000]
    - [learner_rollouts, 2837.341926, 463550.9552, 1000]
wasserstein:
  w1: 0.3929104313
  w2: 0.4160943109
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 13.2533916

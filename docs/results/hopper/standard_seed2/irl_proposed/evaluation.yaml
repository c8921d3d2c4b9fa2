# treward evaluate --reward runs/hopper_s2/reward.yaml --policy runs/hopper_s2/policy.bin --bag hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
reward_expression: -0.04404*foot_joint + 0.2012*rootz_vel - 96.82*foot_joint*rootz_vel + 313.7*rootz + 0.2293*rootz*foot_joint + 0.4461*rootz*rootz_vel - 186.2*rootz*foot_joint*rootz_vel + 294.8*rootx_vel + 482.9*rootz*rootx_vel + 5.921*foot_joint*rootx_vel + 10.18*rootz*foot_joint*rootx_vel + 158.9*rootz^2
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
  policy_file: runs/hopper_s2/policy.bin
  pooled:
    episodes: 30
    return_mean: 2454.063037
    return_std: 637.4534005
    mean_x_velocity: 1.622244665
    mean_length: 924.4
  std_of_seed_means: 173.6061904
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2670.35168
        return_std: 31.94101072
        mean_x_velocity: 1.671175188
        mean_length: 1000
        returns: [2706.347616, 2638.404188, 2695.646174, 2621.874772, 2641.347708, 2626.865804, 2691.732187, 2698.889875, 2687.83932, 2694.569153]
        x_velocities: [1.707169464, 1.639223514, 1.696478202, 1.622709394, 1.642169063, 1.627660662, 1.692563444, 1.699704137, 1.688679238, 1.695394762]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2446.53224
        return_std: 677.8505587
        mean_x_velocity: 1.607081138
        mean_length: 920.7
        returns: [2693.708885, 2687.75944, 2633.172135, 2682.841034, 2692.485256, 2595.145532, 2634.196697, 416.8689786, 2758.33342, 2670.811018]
        x_velocities: [1.694534672, 1.688579991, 1.633993083, 1.683656266, 1.693317386, 1.595964022, 1.635027169, 1.014885745, 1.759198163, 1.671654884]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 207, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2245.305191
        return_std: 817.3870425
        mean_x_velocity: 1.58847767
        mean_length: 852.5
        returns: [2697.085543, 2662.868184, 2570.366826, 2633.706103, 735.554945, 2637.888357, 2700.83533, 2701.230509, 2617.228198, 496.2879171]
        x_velocities: [1.697932454, 1.663718705, 1.571199419, 1.634544619, 1.469446143, 1.638716745, 1.701664942, 1.70204423, 1.618077748, 1.187431701]
        lengths: [1000, 1000, 1000, 1000, 298, 1000, 1000, 1000, 1000, 227]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/hopper_expert.bin
  pooled:
    episodes: 30
    return_mean: 2459.803441
    return_std: 573.7910069
    mean_x_velocity: 2.417862082
    mean_length: 720.0666667
  std_of_seed_means: 87.26661896
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2581.442349
        return_std: 583.5428581
        mean_x_velocity: 2.42441565
        mean_length: 754.6
        returns: [3379.645838, 1932.947906, 3445.9706, 2782.207304, 2411.655551, 2084.145073, 3360.959288, 2369.567065, 1956.855425, 2090.469441]
        x_velocities: [2.38043969, 2.380102014, 2.446761077, 2.43138928, 2.475829188, 2.428693637, 2.361740149, 2.49576061, 2.409984661, 2.433456194]
        lengths: [1000, 572, 1000, 811, 694, 608, 1000, 678, 574, 609]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2417.044333
        return_std: 560.3728185
        mean_x_velocity: 2.424507564
        mean_length: 705.6
        returns: [1916.121082, 1937.215444, 2324.676836, 2165.875153, 3452.062894, 2140.639459, 2794.999176, 1901.658303, 3394.730239, 2142.464745]
        x_velocities: [2.380218921, 2.399445043, 2.501848388, 2.449702744, 2.463255019, 2.420402683, 2.421865029, 2.378538427, 2.39552973, 2.434269657]
        lengths: [567, 570, 664, 628, 997, 626, 817, 563, 1000, 624]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2380.923639
        return_std: 557.0655325
        mean_x_velocity: 2.404663033
        mean_length: 700
        returns: [1944.575248, 2850.422449, 2013.465523, 2325.081784, 1990.215302, 3348.511599, 2008.43138, 2060.916857, 1893.432604, 3374.183649]
        x_velocities: [2.376817755, 2.46007339, 2.419271547, 2.435203363, 2.39710261, 2.349308162, 2.416519422, 2.441425518, 2.375935207, 2.374973357]
        lengths: [576, 824, 589, 677, 586, 1000, 588, 599, 561, 1000]
expert_demos:
  episodes: 100
  return_mean: 2896.27899
  return_std: 627.2191142
expert_reference: expert_demos
expert_return: 2896.27899
return_ratio: 0.8473158302
correlation:
  pearson: 0.9823524421
  pearson_without_learner: 0.9995057363
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.851358, 248964.4514, 615]
    - [expert_policy_rollouts, 2414.813304, 282265.3453, 694]
    - [expert_policy_rollouts, 3387.603267, 412470.9446, 1000]
    - [expert_policy_rollouts, 2084.354756, 245865.6699, 609]
    - [expert_policy_rollouts, 3305.580469, 405633.2179, 1000]
    - [expert_policy_rollouts, 2962.413897, 350828.9901, 857]
    - [expert_policy_rollouts, 2101.138694, 248103.4316, 615]
    - [expert_policy_rollouts, 3355.22884, 408741.3805, 1000]
    - [expert_policy_rollouts, 1881.15051, 224295.8687, 558]
    - [expert_policy_rollouts, 1892.2488, 225349.6022, 561]
    - [expert_policy_rollouts, 3220.643506, 382239.1328, 932]
    - [expert_policy_rollouts, 2858.639088, 339135.3485, 827]
    - [expert_policy_rollouts, 2063.050637, 242964.9196, 603]
    - [expert_policy_rollouts, 2754.51946, 328225.9754, 803]
    - [expert_policy_rollouts, 1902.006643, 226294.002, 563]
    - [expert_policy_rollouts, 2355.655648, 278785.1469, 690]
    - [expert_policy_rollouts, 3400.312073, 411168.4604, 1000]
    - [expert_policy_rollouts, 3317.113473, 405383.0336, 1000]
    - [expert_policy_rollouts, 3346.14354, 408634.6748, 1000]
    - [expert_policy_rollouts, 2111.066647, 249580.8384, 617]
    - [expert_policy_rollouts, 2802.747788, 333425.0791, 814]
    - [expert_policy_rollouts, 1902.301029, 226469.9512, 564]
    - [expert_policy_rollouts, 2198.965701, 259991.6929, 640]
    - [expert_policy_rollouts, 3353.727094, 409263.1396, 1000]
    - [expert_policy_rollouts, 3388.444712, 411290.4188, 1000]
    - [expert_policy_rollouts, 3355.437871, 407923.0564, 1000]
    - [expert_policy_rollouts, 2391.45844, 281936.0726, 693]
    - [expert_policy_rollouts, 2804.315921, 335434.4154, 819]
    - [expert_policy_rollouts, 2988.526058, 356293.9065, 867]
    - [expert_policy_rollouts, 1939.165489, 230226.672, 573]
    - [expert_policy_rollouts, 3377.673658, 409663.9674, 1000]
    - [expert_policy_rollouts, 2976.537497, 354912.8476, 866]
    - [expert_policy_rollouts, 2829.606135, 338892.8801, 826]
    - [expert_policy_rollouts, 2195.36584, 260065.0819, 640]
    - [expert_policy_rollouts, 1964.932817, 233747.9816, 578]
    - [expert_policy_rollouts, 1925.717043, 229007.2077, 570]
    - [expert_policy_rollouts, 3336.966058, 405470.7936, 1000]
    - [expert_policy_rollouts, 1969.879186, 234234.4434, 578]
    - [expert_policy_rollouts, 3330.067246, 406399.7868, 1000]
    - [expert_policy_rollouts, 2613.450224, 303718.6517, 744]
    - [expert_policy_rollouts, 2115.785104, 249283.1554, 614]
    - [expert_policy_rollouts, 3026.743151, 363545.8368, 886]
    - [expert_policy_rollouts, 1909.15923, 227208.9276, 564]
    - [expert_policy_rollouts, 3376.453949, 409007.6391, 1000]
    - [expert_policy_rollouts, 3405.482102, 412378.5271, 1000]
    - [expert_policy_rollouts, 1950.96434, 232530.6749, 575]
    - [expert_policy_rollouts, 1898.119385, 226049.8994, 562]
    - [expert_policy_rollouts, 1970.525913, 234487.852, 582]
    - [expert_policy_rollouts, 3020.847009, 362679.6348, 884]
    - [expert_policy_rollouts, 3381.736984, 410141.4456, 1000]
    - [non_expert_demos, 356.8176428, 38299.90904, 138]
    - [non_expert_demos, 524.5630916, 52354.58208, 175]
    - [non_expert_demos, 539.4126617, 55507.91986, 177]
    - [non_expert_demos, 16.02808935, 4119.088899, 23]
    - [non_expert_demos, 48.0373694, 12262.38802, 69]
    - [non_expert_demos, 548.4131757, 55884.15621, 178]
    - [non_expert_demos, 549.3959249, 55033.61024, 181]
    - [non_expert_demos, 624.7874542, 65592.50557, 207]
    - [non_expert_demos, 549.0829718, 56569.78294, 179]
    - [non_expert_demos, 552.783422, 56540.50757, 178]
    - [non_expert_demos, 19.10565975, 4465.0811, 24]
    - [non_expert_demos, 39.56042605, 9842.267725, 55]
    - [non_expert_demos, 557.0191899, 57324.0978, 180]
    - [non_expert_demos, 558.5926988, 56884.72059, 180]
    - [non_expert_demos, 502.0277962, 50608.52568, 167]
    - [non_expert_demos, 573.8676708, 57130.76678, 184]
    - [non_expert_demos, 349.484184, 36780.44449, 137]
    - [non_expert_demos, 358.5263713, 38640.2801, 140]
    - [non_expert_demos, 542.6291692, 55923.15635, 177]
    - [non_expert_demos, 553.5837508, 56678.45559, 178]
    - [learner_rollouts, 2682.054345, 370020.7994, 1000]
    - [learner_rollouts, 2638.203078, 366832.7128, 1000]
    - [learner_rollouts, 2667.145374, 369927.3064, 1000]
    - [learner_rollouts, 2702.253961, 373878.6929, 1000]
    - [learner_rollouts, 2703.996798, 371286.3264, 1000]
    - [learner_rollouts, 2646.928863, 368351.3497, 1000]
    - [learner_rollouts, 2606.820048, 362078.661, 1000]
    - [learner_rollouts, 2680.807653, 371162.1039, 1000]
    - [learner_rollouts, 2592.570167, 362340.7052, 1000]
    - [learner_rollouts, 2607.931814, 363949.3317, 1000]
    - [learner_rollouts, 2719.773122, 372023.5614, 1000]
    - [learner_rollouts, 2672.050448, 370894.8151, 1000]
    - [learner_rollouts, 2621.519297, 364641.687, 1000]
    - [learner_rollouts, 2651.680666, 365570.0935, 1000]
    - [learner_rollouts, 2689.758473, 373793.812, 1000]
    - [learner_rollouts, 2585.380406, 361864.6659, 1000]
    - [learner_rollouts, 2620.137431, 365409.5821, 1000]
    - [learner_rollouts, 2680.635, 371872.6612, 1000]
    - [learner_rollouts, 2622.792932, 365973.9616, 1000]
    - [learner_rollouts, 2634.046453, 367125.6678, 1000]
    - [learner_rollouts, 2641.080476, 367402.8548, 1000]
    - [learner_rollouts, 464.3532831, 57192.81168, 218]
    - [learner_rollouts, 2708.761709, 373250.2658, 1000]
    - [learner_rollouts, 405.6787769, 51821.15565, 204]
    - [learner_rollouts, 2615.301746, 365072.5918, 1000]
    - [learner_rollouts, 2629.508557, 365969.3004, 1000]
    - [learner_rollouts, 2680.8537, 371307.9426, 1000]
    - [learner_rollouts, 2684.971041, 370179.6829, 1000]
    - [learner_rollouts, 2616.639682, 364737.2927, 1000]
    - [learner_rollouts, 2700.480337, 373703.1441, 1000]
    - [learner_rollouts, 2664.000713, 367797.2077, 1000]
    - [learner_rollouts, 329.5361023, 45798.8232, 190]
    - [learner_rollouts, 2690.833033, 372970.1762, 1000]
    - [learner_rollouts, 2706.785565, 370501.3186, 1000]
    - [learner_rollouts, 2687.384603, 372400.2313, 1000]
    - [learner_rollouts, 2587.735022, 362868.3318, 1000]
    - [learner_rollouts, 2679.712996, 371659.5958, 1000]
    - [learner_rollouts, 2672.776436, 370321.7725, 1000]
    - [learner_rollouts, 2686.912187, 372334.7866, 1000]
    - [learner_rollouts, 2618.000054, 365612.8441, 1000]
    - [learner_rollouts, 2623.948342, 366012.4882, 1000]
    - [learner_rollouts, 2616.319019, 365248.0323, 1000]
    - [learner_rollouts, 2688.269145, 372310.0253, 1000]
    - [learner_rollouts, 2686.00987, 371856.9864, 1000]
    - [learner_rollouts, 2695.138248, 372579.4978, 1000]
    - [learner_rollouts, 2631.854942, 366987.4967, 1000]
    - [learner_rollouts, 2697.67938, 374584.4326, 1000]
    - [learner_rollouts, 2698.350515, 367450.6566, 1000]
    - [learner_rollouts, 2700.569265, 372893.7361, 1000]
    - [learner_rollouts, 2624.868045, 366378.5209, 1000]
    - [learner_rollouts, 2609.298871, 363310.9663, 1000]
    - [learner_rollouts, 2697.933634, 373102.4495, 1000]
    - [learner_rollouts, 2679.150835, 371766.3382, 1000]
    - [learner_rollouts, 2685.463465, 371894.1132, 1000]
    - [learner_rollouts, 2650.32894, 368135.0815, 1000]
    - [learner_rollouts, 2684.459608, 372107.0405, 1000]
    - [learner_rollouts, 2639.936831, 367569.1998, 1000]
    - [learner_rollouts, 2676.086841, 371497.618, 1000]
    - [learner_rollouts, 2680.898985, 371451.5168, 1000]
    - [learner_rollouts, 480.6665899, 59585.9097, 227]
    - [learner_rollouts, 2698.217689, 369354.7112, 1000]
    - [learner_rollouts, 2621.753803, 366168.9423, 1000]
    - [learner_rollouts, 2692.476368, 367847.1439, 1000]
    - [learner_rollouts, 2619.409198, 366075.1031, 1000]
    - [learner_rollouts, 2627.877421, 366847.7024, 1000]
    - [learner_rollouts, 2676.187803, 370848.0826, 1000]
    - [learner_rollouts, 2681.279434, 371645.6166, 1000]
    - [learner_rollouts, 2611.679024, 364604.8155, 1000]
    - [learner_rollouts, 2696.993183, 372790.1178, 1000]
    - [learner_rollouts, 2730.259, 372851.0667, 1000]
    - [learner_rollouts, 2683.581731, 372255.9319, 1000]
    - [learner_rollouts, 245.6414623, 37897.97076, 165]
    - [learner_rollouts, 2637.813721, 366935.9746, 1000]
    - [learner_rollouts, 2685.800264, 372004.3387, 1000]
    - [learner_rollouts, 2593.31193, 361108.2173, 1000]
    - [learner_rollouts, 2697.261639, 374598.1622, 1000]
    - [learner_rollouts, 2603.652163, 363465.857, 1000]
    - [learner_rollouts, 2598.056251, 362802.0356, 1000]
    - [learner_rollouts, 2582.938962, 360429.6865, 1000]
    - [learner_rollouts, 2605.771168, 361959.1673, 1000]
wasserstein:
  w1: 0.3766653377
  w2: 0.3942791957
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 27732
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 15.18551194

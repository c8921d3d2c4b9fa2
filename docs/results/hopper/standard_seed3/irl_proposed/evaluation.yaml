# treward evaluate --reward runs/hopper_fp32_seed3/reward.yaml --policy runs/hopper_fp32_seed3/policy.bin --bag bags/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 3.261*foot_joint + 0.7495*rootz_vel - 107.9*foot_joint*rootz_vel + 458.8*rootz + 5.694*rootz*foot_joint + 1.328*rootz*rootz_vel - 209.7*rootz*foot_joint*rootz_vel + 282.2*rootx_vel + 465.8*rootz*rootx_vel + 8.682*foot_joint*rootx_vel + 15.08*rootz*foot_joint*rootx_vel + 228.9*rootz^2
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
  policy_file: runs/hopper_fp32_seed3/policy.bin
  pooled:
    episodes: 30
    return_mean: 2743.644426
    return_std: 33.88602174
    mean_x_velocity: 1.744399359
    mean_length: 1000
  std_of_seed_means: 6.842526298
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2735.345167
        return_std: 30.9402848
        mean_x_velocity: 1.736095761
        mean_length: 1000
        returns: [2783.083929, 2763.059925, 2725.750031, 2688.718935, 2702.363164, 2765.686564, 2744.34599, 2757.025285, 2728.782937, 2694.634913]
        x_velocities: [1.783844895, 1.763807178, 1.726489516, 1.689477141, 1.703112787, 1.766459902, 1.745074081, 1.757778697, 1.729520226, 1.695393188]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2752.103577
        return_std: 29.67773989
        mean_x_velocity: 1.752857814
        mean_length: 1000
        returns: [2746.290297, 2776.948756, 2721.827311, 2756.560032, 2734.033598, 2803.040125, 2713.616859, 2726.961089, 2798.087701, 2743.670004]
        x_velocities: [1.747043921, 1.777717802, 1.722577609, 1.757304588, 1.734804289, 1.803787823, 1.714359602, 1.727724254, 1.798846987, 1.744411264]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2743.484532
        return_std: 38.29174117
        mean_x_velocity: 1.744244501
        mean_length: 1000
        returns: [2756.837328, 2800.178372, 2699.807303, 2728.847268, 2727.730051, 2769.378936, 2690.385301, 2703.788159, 2804.627107, 2753.265498]
        x_velocities: [1.757590865, 1.800945182, 1.700572773, 1.729623055, 1.728483725, 1.770119602, 1.69113632, 1.704562355, 1.805390959, 1.754020172]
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
return_ratio: 0.9472997716
learned_return_gap: -34930.28498
correlation:
  pearson: 0.9832523681
  pearson_without_learner: 0.9993750955
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 308645.6411, 615]
    - [expert_policy_rollouts, 2415.016147, 349226.6256, 694]
    - [expert_policy_rollouts, 3387.591443, 512890.4313, 1000]
    - [expert_policy_rollouts, 2084.353348, 304958.7374, 609]
    - [expert_policy_rollouts, 3296.192459, 504107.1614, 1000]
    - [expert_policy_rollouts, 2962.441948, 434663.0913, 857]
    - [expert_policy_rollouts, 2101.138328, 307750.6027, 615]
    - [expert_policy_rollouts, 3376.881325, 511699.6688, 1000]
    - [expert_policy_rollouts, 1881.148712, 278772.2771, 558]
    - [expert_policy_rollouts, 1892.253901, 280064.3599, 561]
    - [expert_policy_rollouts, 3342.698954, 506482.9374, 1000]
    - [expert_policy_rollouts, 2858.172387, 420202.9885, 827]
    - [expert_policy_rollouts, 2063.049775, 301306.6127, 603]
    - [expert_policy_rollouts, 2754.524868, 407130.2406, 803]
    - [expert_policy_rollouts, 1902.00548, 281198.4193, 563]
    - [expert_policy_rollouts, 2355.665594, 345859.9219, 690]
    - [expert_policy_rollouts, 3411.334743, 508572.6151, 1000]
    - [expert_policy_rollouts, 3313.238531, 504694.718, 1000]
    - [expert_policy_rollouts, 3347.450402, 508682.3344, 1000]
    - [expert_policy_rollouts, 2111.066679, 309568.112, 617]
    - [expert_policy_rollouts, 2801.170187, 413533.8235, 814]
    - [expert_policy_rollouts, 1902.301164, 281480.9239, 564]
    - [expert_policy_rollouts, 2198.966202, 322414.6321, 640]
    - [expert_policy_rollouts, 3354.748848, 509522.3828, 1000]
    - [expert_policy_rollouts, 3388.446619, 511308.023, 1000]
    - [expert_policy_rollouts, 3355.262676, 507729.9381, 1000]
    - [expert_policy_rollouts, 2391.464557, 349308.3572, 693]
    - [expert_policy_rollouts, 2804.322816, 416342.0114, 819]
    - [expert_policy_rollouts, 2843.594141, 423093.8675, 830]
    - [expert_policy_rollouts, 1939.166559, 286050.4834, 573]
    - [expert_policy_rollouts, 3377.31092, 509477.7955, 1000]
    - [expert_policy_rollouts, 2817.246567, 419408.681, 824]
    - [expert_policy_rollouts, 2829.605766, 420656.7891, 826]
    - [expert_policy_rollouts, 2195.366114, 322585.9555, 640]
    - [expert_policy_rollouts, 1964.933583, 290319.8177, 578]
    - [expert_policy_rollouts, 1925.718408, 284604.2027, 570]
    - [expert_policy_rollouts, 3336.98401, 504976.148, 1000]
    - [expert_policy_rollouts, 1969.879389, 290820.1968, 578]
    - [expert_policy_rollouts, 3339.269664, 507875.9215, 1000]
    - [expert_policy_rollouts, 2613.449208, 375336.1351, 744]
    - [expert_policy_rollouts, 2115.782163, 308894.8026, 614]
    - [expert_policy_rollouts, 3026.759532, 451408.7006, 886]
    - [expert_policy_rollouts, 1909.161281, 282285.778, 564]
    - [expert_policy_rollouts, 3377.520915, 508724.7546, 1000]
    - [expert_policy_rollouts, 3404.78196, 512315.0993, 1000]
    - [expert_policy_rollouts, 1950.96442, 288901.6008, 575]
    - [expert_policy_rollouts, 1898.119469, 280908.8127, 562]
    - [expert_policy_rollouts, 1970.540393, 291370.0319, 582]
    - [expert_policy_rollouts, 3020.859916, 450286.1529, 884]
    - [expert_policy_rollouts, 3381.750612, 510057.1443, 1000]
    - [non_expert_demos, 356.8176428, 49004.4593, 138]
    - [non_expert_demos, 524.5630916, 65475.2146, 175]
    - [non_expert_demos, 539.4126617, 69381.29363, 177]
    - [non_expert_demos, 16.02808935, 6234.995326, 23]
    - [non_expert_demos, 48.0373694, 18584.70774, 69]
    - [non_expert_demos, 548.4131757, 69733.86559, 178]
    - [non_expert_demos, 549.3959249, 68697.23116, 181]
    - [non_expert_demos, 624.7874542, 82163.09733, 207]
    - [non_expert_demos, 549.0829718, 70690.22366, 179]
    - [non_expert_demos, 552.783422, 70501.42988, 178]
    - [non_expert_demos, 19.10565975, 6671.609358, 24]
    - [non_expert_demos, 39.56042605, 14875.07212, 55]
    - [non_expert_demos, 557.0191899, 71545.96235, 180]
    - [non_expert_demos, 558.5926988, 70913.13073, 180]
    - [non_expert_demos, 502.0277962, 63315.16125, 167]
    - [non_expert_demos, 573.8676708, 71072.53002, 184]
    - [non_expert_demos, 349.484184, 47119.18549, 137]
    - [non_expert_demos, 358.5263713, 49485.48332, 140]
    - [non_expert_demos, 542.6291692, 69881.51237, 177]
    - [non_expert_demos, 553.5837508, 70656.40045, 178]
    - [learner_rollouts, 2747.73341, 468084.7972, 1000]
    - [learner_rollouts, 2710.7659, 462842.9654, 1000]
    - [learner_rollouts, 2691.98396, 460950.8183, 1000]
    - [learner_rollouts, 2779.512451, 471499.8014, 1000]
    - [learner_rollouts, 2751.527961, 467552.6996, 1000]
    - [learner_rollouts, 2723.835573, 466443.8688, 1000]
    - [learner_rollouts, 2721.221262, 462119.9962, 1000]
    - [learner_rollouts, 2806.726349, 472282.5753, 1000]
    - [learner_rollouts, 2719.974457, 467199.8445, 1000]
    - [learner_rollouts, 2677.429447, 459156.156, 1000]
    - [learner_rollouts, 2779.033626, 470240.0817, 1000]
    - [learner_rollouts, 2772.193962, 469453.6087, 1000]
    - [learner_rollouts, 2789.182942, 471865.4761, 1000]
    - [learner_rollouts, 2722.303055, 462642.6771, 1000]
    - [learner_rollouts, 2749.17436, 461775.0647, 1000]
    - [learner_rollouts, 2732.239314, 465497.3244, 1000]
    - [learner_rollouts, 2695.099949, 458326.232, 1000]
    - [learner_rollouts, 2733.31382, 466462.7946, 1000]
    - [learner_rollouts, 2723.474538, 465137.6627, 1000]
    - [learner_rollouts, 2714.066715, 464261.4763, 1000]
    - [learner_rollouts, 2771.780531, 470352.4909, 1000]
    - [learner_rollouts, 2720.600071, 466850.4292, 1000]
    - [learner_rollouts, 2708.708305, 464544.8749, 1000]
    - [learner_rollouts, 2745.850431, 466633.8917, 1000]
    - [learner_rollouts, 2711.227522, 460449.5406, 1000]
    - [learner_rollouts, 2700.96105, 464316.075, 1000]
    - [learner_rollouts, 2802.42151, 473935.3636, 1000]
    - [learner_rollouts, 2761.44507, 472005.0902, 1000]
    - [learner_rollouts, 2744.955434, 468340.2989, 1000]
    - [learner_rollouts, 2734.052363, 463870.7555, 1000]
    - [learner_rollouts, 2776.595323, 469570.5893, 1000]
    - [learner_rollouts, 2717.710536, 463541.1648, 1000]
    - [learner_rollouts, 2707.031677, 463011.9857, 1000]
    - [learner_rollouts, 2701.070801, 463697.3619, 1000]
    - [learner_rollouts, 2771.988807, 472660.4026, 1000]
    - [learner_rollouts, 2707.567443, 460995.3416, 1000]
    - [learner_rollouts, 2708.716021, 462217.9103, 1000]
    - [learner_rollouts, 2794.864228, 470933.9302, 1000]
    - [learner_rollouts, 2817.534261, 474614.3629, 1000]
    - [learner_rollouts, 2716.030273, 461880.764, 1000]
    - [learner_rollouts, 2714.77089, 463777.5255, 1000]
    - [learner_rollouts, 2705.457774, 461854.6739, 1000]
    - [learner_rollouts, 2777.547059, 469080.3674, 1000]
    - [learner_rollouts, 2754.276762, 468913.0018, 1000]
    - [learner_rollouts, 2753.466911, 464634.262, 1000]
    - [learner_rollouts, 2661.731683, 460322.5547, 1000]
    - [learner_rollouts, 2781.337422, 470902.7211, 1000]
    - [learner_rollouts, 2802.061561, 473234.8364, 1000]
    - [learner_rollouts, 2780.263622, 468667.5642, 1000]
    - [learner_rollouts, 2742.897418, 463004.7091, 1000]
    - [learner_rollouts, 2785.869204, 467401.0594, 1000]
    - [learner_rollouts, 2744.637698, 469356.2642, 1000]
    - [learner_rollouts, 2697.99662, 459354.1823, 1000]
    - [learner_rollouts, 2751.734948, 469838.8465, 1000]
    - [learner_rollouts, 2704.691732, 464805.579, 1000]
    - [learner_rollouts, 2697.765256, 462716.7977, 1000]
    - [learner_rollouts, 2732.992255, 465296.7433, 1000]
    - [learner_rollouts, 2711.831222, 464423.1655, 1000]
    - [learner_rollouts, 2767.90228, 470998.6983, 1000]
    - [learner_rollouts, 2774.012893, 468216.3896, 1000]
    - [learner_rollouts, 2725.608326, 465399.6796, 1000]
    - [learner_rollouts, 2754.645815, 468074.7354, 1000]
    - [learner_rollouts, 2808.927092, 474076.5873, 1000]
    - [learner_rollouts, 2712.093844, 462535.3793, 1000]
    - [learner_rollouts, 2707.597362, 458510.5859, 1000]
    - [learner_rollouts, 2786.422194, 467312.5042, 1000]
    - [learner_rollouts, 2740.173706, 466404.7568, 1000]
    - [learner_rollouts, 2683.610206, 460034.7602, 1000]
    - [learner_rollouts, 2744.875282, 466736.1164, 1000]
    - [learner_rollouts, 2697.796128, 460500.6352, 1000]
    - [learner_rollouts, 2736.184185, 466107.0554, 1000]
    - [learner_rollouts, 2741.201218, 467061.3308, 1000]
    - [learner_rollouts, 2765.770851, 468233.1867, 1000]
    - [learner_rollouts, 2732.576472, 466102.9992, 1000]
    - [learner_rollouts, 2727.702795, 468703.2973, 1000]
    - [learner_rollouts, 2745.97677, 465218.3899, 1000]
    - [learner_rollouts, 2725.425391, 462502.774, 1000]
    - [learner_rollouts, 2663.550354, 458365.7348, 1000]
    - [learner_rollouts, 2695.580796, 462937.014, 1000]
    - [learner_rollouts, 2676.802416, 459481.6086, 1000]
wasserstein:
  w1: 0.3446111781
  w2: 0.3801949022
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 15.90764625

# treward evaluate --reward runs/hopper_second_bag_seed0/reward.yaml --policy runs/hopper_second_bag_seed0/policy.bin --bag bags/hopper_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 363.5*rootz + 0.4028*foot_joint + 277.2*rootx_vel + 0.4358*rootz*foot_joint + 455.4*rootz*rootx_vel + 3.204*foot_joint*rootx_vel + 4.692*rootz*foot_joint*rootx_vel + 0.5043*rootz_vel + 0.4511*foot_joint_vel - 4.239*rootz_vel*foot_joint_vel + 33.28*foot_joint_vel^2 + 18.81*rootz_vel*foot_joint_vel^2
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
  policy_file: runs/hopper_second_bag_seed0/policy.bin
  pooled:
    episodes: 30
    return_mean: 2694.517569
    return_std: 28.74042619
    mean_x_velocity: 1.695568702
    mean_length: 1000
  std_of_seed_means: 10.67230184
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2693.23656
        return_std: 31.01531598
        mean_x_velocity: 1.694296755
        mean_length: 1000
        returns: [2729.409068, 2647.340111, 2640.634106, 2718.091934, 2675.371939, 2682.327716, 2700.641056, 2739.011678, 2691.222791, 2708.315198]
        x_velocities: [1.730437163, 1.648427746, 1.641677156, 1.719072159, 1.676410622, 1.683430316, 1.701756246, 1.740036249, 1.692372461, 1.709347437]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2708.181757
        return_std: 28.14887714
        mean_x_velocity: 1.709208717
        mean_length: 1000
        returns: [2679.460055, 2747.226531, 2718.783082, 2737.321739, 2670.303192, 2734.827142, 2710.199764, 2660.219575, 2720.048867, 2703.427619]
        x_velocities: [1.680485839, 1.748241154, 1.719767053, 1.738334816, 1.671381777, 1.735838731, 1.71121783, 1.66125213, 1.721124882, 1.704442957]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2682.134392
        return_std: 19.54566712
        mean_x_velocity: 1.683200635
        mean_length: 1000
        returns: [2712.602522, 2707.781369, 2655.487267, 2686.462419, 2658.182182, 2693.572309, 2678.004056, 2679.114801, 2656.698822, 2693.438171]
        x_velocities: [1.713623539, 1.708885146, 1.656557896, 1.687590791, 1.659194249, 1.694674356, 1.679090501, 1.680169023, 1.657746897, 1.69447395]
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
  return_mean: 2957.902857
  return_std: 559.2733378
expert_reference: expert_demos
expert_return: 2957.902857
return_ratio: 0.9109553962
learned_return_gap: -10602.55701
correlation:
  pearson: 0.9839642347
  pearson_without_learner: 0.9996675755
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 228799.7279, 615]
    - [expert_policy_rollouts, 2415.016147, 259418.6989, 694]
    - [expert_policy_rollouts, 3387.591443, 376248.7834, 1000]
    - [expert_policy_rollouts, 2084.353348, 226078.2321, 609]
    - [expert_policy_rollouts, 3296.192459, 368690.0995, 1000]
    - [expert_policy_rollouts, 2962.441948, 321913.3621, 857]
    - [expert_policy_rollouts, 2101.138328, 228025.5608, 615]
    - [expert_policy_rollouts, 3376.881325, 375270.1469, 1000]
    - [expert_policy_rollouts, 1881.148712, 206115.5297, 558]
    - [expert_policy_rollouts, 1892.253901, 207118.6162, 561]
    - [expert_policy_rollouts, 3342.698954, 371255.2476, 1000]
    - [expert_policy_rollouts, 2858.172387, 311209.0265, 827]
    - [expert_policy_rollouts, 2063.049775, 223583.8256, 603]
    - [expert_policy_rollouts, 2754.524868, 301021.2458, 803]
    - [expert_policy_rollouts, 1902.00548, 208038.1334, 563]
    - [expert_policy_rollouts, 2355.665594, 256151.2157, 690]
    - [expert_policy_rollouts, 3411.334743, 375187.0843, 1000]
    - [expert_policy_rollouts, 3313.238531, 369527.4602, 1000]
    - [expert_policy_rollouts, 3347.450402, 372687.8715, 1000]
    - [expert_policy_rollouts, 2111.066679, 229269.3356, 617]
    - [expert_policy_rollouts, 2801.170187, 305953.8087, 814]
    - [expert_policy_rollouts, 1902.301164, 208115.7095, 564]
    - [expert_policy_rollouts, 2198.966202, 238859.4235, 640]
    - [expert_policy_rollouts, 3354.748848, 373453.7624, 1000]
    - [expert_policy_rollouts, 3388.446619, 375515.8783, 1000]
    - [expert_policy_rollouts, 3355.262676, 372305.7792, 1000]
    - [expert_policy_rollouts, 2391.464557, 258893.3543, 693]
    - [expert_policy_rollouts, 2804.322816, 307530.2513, 819]
    - [expert_policy_rollouts, 2843.594141, 312197.2895, 830]
    - [expert_policy_rollouts, 1939.166559, 211752.9548, 573]
    - [expert_policy_rollouts, 3377.31092, 373903.8108, 1000]
    - [expert_policy_rollouts, 2817.246567, 309546.5702, 824]
    - [expert_policy_rollouts, 2829.605766, 310641.6908, 826]
    - [expert_policy_rollouts, 2195.366114, 238891.0323, 640]
    - [expert_policy_rollouts, 1964.933583, 214871.6869, 578]
    - [expert_policy_rollouts, 1925.718408, 210597.5668, 570]
    - [expert_policy_rollouts, 3336.98401, 370234.6301, 1000]
    - [expert_policy_rollouts, 1969.879389, 215297.1334, 578]
    - [expert_policy_rollouts, 3339.269664, 372131.964, 1000]
    - [expert_policy_rollouts, 2613.449208, 279541.4759, 744]
    - [expert_policy_rollouts, 2115.782163, 229127.76, 614]
    - [expert_policy_rollouts, 3026.759532, 333048.7237, 886]
    - [expert_policy_rollouts, 1909.161281, 208823.4504, 564]
    - [expert_policy_rollouts, 3377.520915, 373539.5576, 1000]
    - [expert_policy_rollouts, 3404.78196, 376339.0903, 1000]
    - [expert_policy_rollouts, 1950.96442, 213679.4852, 575]
    - [expert_policy_rollouts, 1898.119469, 207760.2262, 562]
    - [expert_policy_rollouts, 1970.540393, 215520.0509, 582]
    - [expert_policy_rollouts, 3020.859916, 332176.9489, 884]
    - [expert_policy_rollouts, 3381.750612, 374378.094, 1000]
    - [non_expert_demos, 556.9977292, 53893.58675, 179]
    - [non_expert_demos, 563.5390463, 54586.01262, 181]
    - [non_expert_demos, 532.4184912, 50895.98039, 173]
    - [non_expert_demos, 548.6035518, 53146.07924, 178]
    - [non_expert_demos, 555.0087497, 53966.44031, 180]
    - [non_expert_demos, 545.3629629, 52322.07307, 176]
    - [non_expert_demos, 550.9247233, 53129.98004, 179]
    - [non_expert_demos, 533.737615, 51526.32476, 173]
    - [non_expert_demos, 578.5593362, 56632.79682, 194]
    - [non_expert_demos, 547.7596433, 53013.81906, 177]
    - [non_expert_demos, 538.8421734, 51568.51879, 173]
    - [non_expert_demos, 579.2715166, 56221.61636, 190]
    - [non_expert_demos, 541.9794559, 52669.70141, 177]
    - [non_expert_demos, 511.3790429, 48837.75768, 171]
    - [non_expert_demos, 18.39874232, 4076.674987, 24]
    - [non_expert_demos, 40.88696876, 9312.153958, 56]
    - [non_expert_demos, 547.7868048, 52476.60065, 178]
    - [non_expert_demos, 557.0177195, 54043.6992, 180]
    - [non_expert_demos, 547.3654577, 53237.98499, 178]
    - [non_expert_demos, 60.93454489, 13480.97614, 80]
    - [learner_rollouts, 2673.130435, 335228.022, 1000]
    - [learner_rollouts, 2684.14371, 335417.033, 1000]
    - [learner_rollouts, 2723.748157, 337191.2091, 1000]
    - [learner_rollouts, 2659.941523, 332193.128, 1000]
    - [learner_rollouts, 2676.769625, 334883.7833, 1000]
    - [learner_rollouts, 2716.558719, 337303.1471, 1000]
    - [learner_rollouts, 2670.325007, 334222.8669, 1000]
    - [learner_rollouts, 2656.619019, 332724.8358, 1000]
    - [learner_rollouts, 2706.829302, 336683.6207, 1000]
    - [learner_rollouts, 2742.418576, 340019.078, 1000]
    - [learner_rollouts, 2736.828033, 337589.6625, 1000]
    - [learner_rollouts, 2667.239684, 332339.7479, 1000]
    - [learner_rollouts, 2730.509736, 338240.9358, 1000]
    - [learner_rollouts, 2638.801081, 329510.5805, 1000]
    - [learner_rollouts, 2730.414074, 337964.2777, 1000]
    - [learner_rollouts, 2690.283407, 335918.4339, 1000]
    - [learner_rollouts, 2713.942749, 336300.7752, 1000]
    - [learner_rollouts, 2732.297452, 338441.8681, 1000]
    - [learner_rollouts, 2703.765499, 336545.453, 1000]
    - [learner_rollouts, 2669.377445, 333750.5687, 1000]
    - [learner_rollouts, 2657.883642, 332515.4732, 1000]
    - [learner_rollouts, 2608.509424, 327159.1038, 1000]
    - [learner_rollouts, 2652.055405, 333195.7524, 1000]
    - [learner_rollouts, 2690.059439, 335372.807, 1000]
    - [learner_rollouts, 2717.282084, 336261.1941, 1000]
    - [learner_rollouts, 2651.898394, 333293.5854, 1000]
    - [learner_rollouts, 2656.35578, 332215.6779, 1000]
    - [learner_rollouts, 2713.875921, 337211.8027, 1000]
    - [learner_rollouts, 2700.450521, 335447.8304, 1000]
    - [learner_rollouts, 2721.525062, 336848.5508, 1000]
    - [learner_rollouts, 2717.446423, 336800.9414, 1000]
    - [learner_rollouts, 2649.029132, 330961.692, 1000]
    - [learner_rollouts, 2667.862416, 333889.912, 1000]
    - [learner_rollouts, 2675.690776, 333631.1828, 1000]
    - [learner_rollouts, 2739.638061, 338784.139, 1000]
    - [learner_rollouts, 2699.349212, 335477.7439, 1000]
    - [learner_rollouts, 2722.295853, 337204.7329, 1000]
    - [learner_rollouts, 2678.218802, 334850.7838, 1000]
    - [learner_rollouts, 2704.323117, 337386.4315, 1000]
    - [learner_rollouts, 2714.714074, 336554.7694, 1000]
    - [learner_rollouts, 2649.5157, 331734.0282, 1000]
    - [learner_rollouts, 2657.673025, 332374.4234, 1000]
    - [learner_rollouts, 2722.591175, 337356.2197, 1000]
    - [learner_rollouts, 2712.896045, 336647.4925, 1000]
    - [learner_rollouts, 2703.541858, 337112.5102, 1000]
    - [learner_rollouts, 2722.783627, 336683.6579, 1000]
    - [learner_rollouts, 2631.165365, 328361.9208, 1000]
    - [learner_rollouts, 2695.90009, 336927.3022, 1000]
    - [learner_rollouts, 2730.269266, 338700.3772, 1000]
    - [learner_rollouts, 2645.495494, 332688.0034, 1000]
    - [learner_rollouts, 2649.012455, 332959.5963, 1000]
    - [learner_rollouts, 2700.867059, 337237.3368, 1000]
    - [learner_rollouts, 2629.193754, 328740.3478, 1000]
    - [learner_rollouts, 2732.592371, 337495.6865, 1000]
    - [learner_rollouts, 2708.784722, 336913.9919, 1000]
    - [learner_rollouts, 2705.261961, 336642.7222, 1000]
    - [learner_rollouts, 2730.316596, 338870.1017, 1000]
    - [learner_rollouts, 2688.286976, 335554.4576, 1000]
    - [learner_rollouts, 2696.699024, 336515.3303, 1000]
    - [learner_rollouts, 2654.710656, 331625.5871, 1000]
    - [learner_rollouts, 2706.011807, 336919.7395, 1000]
    - [learner_rollouts, 2695.552925, 335613.4202, 1000]
    - [learner_rollouts, 2657.037334, 333276.9654, 1000]
    - [learner_rollouts, 2720.295976, 336980.9937, 1000]
    - [learner_rollouts, 2653.385445, 333380.1738, 1000]
    - [learner_rollouts, 2649.651423, 332869.0043, 1000]
    - [learner_rollouts, 2703.460615, 336868.2942, 1000]
    - [learner_rollouts, 2678.547471, 334620.374, 1000]
    - [learner_rollouts, 2730.65939, 338019.8721, 1000]
    - [learner_rollouts, 2656.413287, 333291.3044, 1000]
    - [learner_rollouts, 2684.865478, 335703.4685, 1000]
    - [learner_rollouts, 2704.155941, 336751.6339, 1000]
    - [learner_rollouts, 2690.833152, 334771.381, 1000]
    - [learner_rollouts, 2649.829055, 330983.4399, 1000]
    - [learner_rollouts, 2664.262356, 333116.8614, 1000]
    - [learner_rollouts, 2651.409167, 331021.032, 1000]
    - [learner_rollouts, 2713.873965, 336446.1184, 1000]
    - [learner_rollouts, 2709.376977, 337044.4811, 1000]
    - [learner_rollouts, 2664.566362, 332942.0582, 1000]
    - [learner_rollouts, 2719.877878, 337218.2555, 1000]
wasserstein:
  w1: 0.4083228896
  w2: 0.4351600363
  states_per_set: 1000
  expert_states_available: 87128
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 11.11088559

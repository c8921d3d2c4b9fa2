# treward evaluate --reward /work/main/runs/results_hopper/irl_manual/reward.yaml --policy /work/main/runs/results_hopper/irl_manual/policy.bin --bag /work/main/runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
reward_expression: 1.825*rootx_vel + 5.511*rootz - 1369*rooty^2 - 4.399*rooty_vel^2
reward_parameters: 4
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
  policy_file: /work/main/runs/results_hopper/irl_manual/policy.bin
  pooled:
    episodes: 30
    return_mean: 15.34088356
    return_std: 0.4819550033
    mean_x_velocity: -0.6105799749
    mean_length: 39.53333333
  std_of_seed_means: 0.14644199
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 15.13392563
        return_std: 0.6417248865
        mean_x_velocity: -0.6126364867
        mean_length: 39.2
        returns: [14.72951595, 15.67903899, 15.01511197, 15.41919613, 14.08652478, 15.56602926, 15.80554543, 15.93594425, 15.05349462, 14.04885497]
        x_velocities: [-0.6208587385, -0.6065743727, -0.6135485115, -0.603183501, -0.6278331005, -0.6094083317, -0.6034062345, -0.6001551285, -0.6125636906, -0.6288332579]
        lengths: [39, 40, 39, 39, 38, 40, 40, 40, 39, 38]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 15.45101067
        return_std: 0.3112618527
        mean_x_velocity: -0.6103645228
        mean_length: 39.8
        returns: [15.38825268, 15.51538602, 15.82107182, 15.48976986, 15.70353519, 15.48166796, 14.98892206, 15.64950727, 15.68998588, 14.78200791]
        x_velocities: [-0.6138544531, -0.610665459, -0.6030131645, -0.6112946084, -0.6059583692, -0.6115143127, -0.6142147484, -0.6073031711, -0.6062997071, -0.6195272349]
        lengths: [40, 40, 40, 40, 40, 40, 39, 40, 40, 39]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 15.43771438
        return_std: 0.3518683495
        mean_x_velocity: -0.6087389151
        mean_length: 39.6
        returns: [15.49108564, 15.6414751, 15.4612038, 15.98752959, 14.85527501, 15.78757639, 14.95325836, 15.05850741, 15.65847267, 15.48275977]
        x_velocities: [-0.6112749269, -0.6075121261, -0.6021130687, -0.598860367, -0.6176408267, -0.6038583081, -0.6151208019, -0.6124409494, -0.607086661, -0.6114811154]
        lengths: [40, 40, 39, 40, 39, 40, 39, 39, 40, 40]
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
return_ratio: 0.005296756152
correlation:
  pearson: -0.9478075884
  pearson_without_learner: -0.9333551289
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, -1107123.039, 615]
    - [expert_policy_rollouts, 2415.016147, -1471449.449, 694]
    - [expert_policy_rollouts, 3387.591443, -1519640.141, 1000]
    - [expert_policy_rollouts, 2084.353348, -1105852.39, 609]
    - [expert_policy_rollouts, 3296.192459, -1950951.911, 1000]
    - [expert_policy_rollouts, 2962.441948, -1204211.944, 857]
    - [expert_policy_rollouts, 2101.138328, -1146185.851, 615]
    - [expert_policy_rollouts, 3376.881325, -1558869.517, 1000]
    - [expert_policy_rollouts, 1881.148712, -1369713.722, 558]
    - [expert_policy_rollouts, 1892.253901, -1327209.437, 561]
    - [expert_policy_rollouts, 3342.698954, -1334707.946, 1000]
    - [expert_policy_rollouts, 2858.172387, -1115454.698, 827]
    - [expert_policy_rollouts, 2063.049775, -1081676.762, 603]
    - [expert_policy_rollouts, 2754.524868, -1368567.44, 803]
    - [expert_policy_rollouts, 1902.00548, -1146738.422, 563]
    - [expert_policy_rollouts, 2355.665594, -1243991.531, 690]
    - [expert_policy_rollouts, 3411.334743, -1722428.522, 1000]
    - [expert_policy_rollouts, 3313.238531, -1867282.102, 1000]
    - [expert_policy_rollouts, 3347.450402, -1487442.608, 1000]
    - [expert_policy_rollouts, 2111.066679, -1173054.039, 617]
    - [expert_policy_rollouts, 2801.170187, -1262574.525, 814]
    - [expert_policy_rollouts, 1902.301164, -1219309.994, 564]
    - [expert_policy_rollouts, 2198.966202, -1307244.091, 640]
    - [expert_policy_rollouts, 3354.748848, -1361381.91, 1000]
    - [expert_policy_rollouts, 3388.446619, -1408053.844, 1000]
    - [expert_policy_rollouts, 3355.262676, -1212514.881, 1000]
    - [expert_policy_rollouts, 2391.464557, -1296527.384, 693]
    - [expert_policy_rollouts, 2804.322816, -1322652.792, 819]
    - [expert_policy_rollouts, 2843.594141, -1379578.42, 830]
    - [expert_policy_rollouts, 1939.166559, -1131110.952, 573]
    - [expert_policy_rollouts, 3377.31092, -1218009.761, 1000]
    - [expert_policy_rollouts, 2817.246567, -1356373.905, 824]
    - [expert_policy_rollouts, 2829.605766, -1278227.88, 826]
    - [expert_policy_rollouts, 2195.366114, -1292616.357, 640]
    - [expert_policy_rollouts, 1964.933583, -1006614.078, 578]
    - [expert_policy_rollouts, 1925.718408, -1120089.93, 570]
    - [expert_policy_rollouts, 3336.98401, -1252898.898, 1000]
    - [expert_policy_rollouts, 1969.879389, -930532.6903, 578]
    - [expert_policy_rollouts, 3339.269664, -1449952.014, 1000]
    - [expert_policy_rollouts, 2613.449208, -1450037.204, 744]
    - [expert_policy_rollouts, 2115.782163, -1090423.728, 614]
    - [expert_policy_rollouts, 3026.759532, -1603346.221, 886]
    - [expert_policy_rollouts, 1909.161281, -1224009.167, 564]
    - [expert_policy_rollouts, 3377.520915, -1262850.801, 1000]
    - [expert_policy_rollouts, 3404.78196, -1342826.495, 1000]
    - [expert_policy_rollouts, 1950.96442, -1040821.508, 575]
    - [expert_policy_rollouts, 1898.119469, -1164035.68, 562]
    - [expert_policy_rollouts, 1970.540393, -1010819.242, 582]
    - [expert_policy_rollouts, 3020.859916, -1740851.348, 884]
    - [expert_policy_rollouts, 3381.750612, -1271835.207, 1000]
    - [non_expert_policy_rollouts, 540.9842744, -681400.813, 174]
    - [non_expert_policy_rollouts, 545.5255818, -702803.6306, 176]
    - [non_expert_policy_rollouts, 541.1590557, -690509.114, 174]
    - [non_expert_policy_rollouts, 543.0863819, -712406.8698, 174]
    - [non_expert_policy_rollouts, 541.8253137, -686477.1008, 174]
    - [non_expert_policy_rollouts, 546.4280025, -700249.6441, 176]
    - [non_expert_policy_rollouts, 542.4153959, -700264.8507, 174]
    - [non_expert_policy_rollouts, 566.6236106, -694537.682, 182]
    - [non_expert_policy_rollouts, 544.4183423, -697711.6006, 175]
    - [non_expert_policy_rollouts, 545.4462927, -696926.209, 176]
    - [non_expert_policy_rollouts, 546.3284502, -705262.2978, 178]
    - [non_expert_policy_rollouts, 548.9950349, -700061.7276, 178]
    - [non_expert_policy_rollouts, 542.7284825, -715664.8186, 174]
    - [non_expert_policy_rollouts, 539.9765712, -694093.8352, 174]
    - [non_expert_policy_rollouts, 542.821074, -679588.4031, 175]
    - [non_expert_policy_rollouts, 546.5391838, -686414.2054, 176]
    - [non_expert_policy_rollouts, 542.6164225, -704007.4305, 176]
    - [non_expert_policy_rollouts, 548.6345585, -694957.9138, 177]
    - [non_expert_policy_rollouts, 540.2408069, -701034.6017, 174]
    - [non_expert_policy_rollouts, 544.1410666, -698169.8693, 175]
    - [non_expert_policy_rollouts, 539.5196453, -722313.5733, 173]
    - [non_expert_policy_rollouts, 537.172122, -701509.281, 173]
    - [non_expert_policy_rollouts, 540.173977, -701239.7371, 174]
    - [non_expert_policy_rollouts, 536.7135174, -667764.3218, 173]
    - [non_expert_policy_rollouts, 541.5321629, -710108.4782, 174]
    - [non_expert_policy_rollouts, 541.9099782, -719471.5586, 175]
    - [non_expert_policy_rollouts, 546.7835393, -671013.2314, 176]
    - [non_expert_policy_rollouts, 545.5761153, -724977.6731, 175]
    - [non_expert_policy_rollouts, 567.154999, -708485.2157, 182]
    - [non_expert_policy_rollouts, 541.3154225, -671905.1802, 174]
    - [non_expert_policy_rollouts, 540.7336754, -703473.2737, 174]
    - [non_expert_policy_rollouts, 537.6635674, -730896.5883, 173]
    - [non_expert_policy_rollouts, 556.2994601, -641416.7006, 178]
    - [non_expert_policy_rollouts, 545.2089226, -708209.5997, 176]
    - [non_expert_policy_rollouts, 545.3301343, -694982.4915, 176]
    - [non_expert_policy_rollouts, 535.8658241, -708669.1392, 173]
    - [non_expert_policy_rollouts, 543.4341056, -699089.9892, 175]
    - [non_expert_policy_rollouts, 543.5913134, -691877.7846, 175]
    - [non_expert_policy_rollouts, 548.4210051, -705308.7555, 177]
    - [non_expert_policy_rollouts, 543.928883, -693758.5457, 175]
    - [non_expert_policy_rollouts, 543.4709484, -686647.1389, 175]
    - [non_expert_policy_rollouts, 541.546891, -713857.004, 175]
    - [non_expert_policy_rollouts, 537.6922492, -712403.2237, 173]
    - [non_expert_policy_rollouts, 541.944941, -713466.8508, 174]
    - [non_expert_policy_rollouts, 555.7256498, -713784.5247, 181]
    - [non_expert_policy_rollouts, 541.4158308, -705660.6054, 174]
    - [non_expert_policy_rollouts, 541.323877, -696541.8788, 174]
    - [non_expert_policy_rollouts, 557.9607629, -656719.0547, 179]
    - [non_expert_policy_rollouts, 546.5680869, -699393.5818, 178]
    - [non_expert_policy_rollouts, 542.4999961, -712481.2994, 175]
    - [learner_rollouts, 14.59488203, -294322.0213, 39]
    - [learner_rollouts, 15.13466125, -291899.0611, 39]
    - [learner_rollouts, 15.02889743, -315879.0099, 39]
    - [learner_rollouts, 14.77497025, -290453.6961, 39]
    - [learner_rollouts, 15.81293386, -307040.6605, 40]
    - [learner_rollouts, 14.95036082, -290050.0562, 39]
    - [learner_rollouts, 15.04009614, -305438.1042, 39]
    - [learner_rollouts, 15.82503957, -289905.6222, 40]
    - [learner_rollouts, 14.89034168, -304646.7207, 39]
    - [learner_rollouts, 16.09021453, -317366.9052, 40]
    - [learner_rollouts, 15.75099401, -306649.579, 40]
    - [learner_rollouts, 15.81130797, -297579.9461, 40]
    - [learner_rollouts, 15.37955752, -296283.3745, 40]
    - [learner_rollouts, 14.89105692, -310893.941, 39]
    - [learner_rollouts, 14.69264231, -289280.3194, 39]
    - [learner_rollouts, 15.84495234, -299637.1685, 40]
    - [learner_rollouts, 15.27166597, -292663.5256, 39]
    - [learner_rollouts, 15.60773027, -314838.9495, 40]
    - [learner_rollouts, 14.6936322, -305043.7315, 39]
    - [learner_rollouts, 15.12869576, -304295.2682, 39]
    - [learner_rollouts, 15.95539157, -301724.5768, 40]
    - [learner_rollouts, 14.7700133, -301684.7065, 39]
    - [learner_rollouts, 15.80611248, -315988.5867, 40]
    - [learner_rollouts, 16.12359971, -307579.7432, 40]
    - [learner_rollouts, 15.12064884, -305148.1428, 39]
    - [learner_rollouts, 15.17818378, -303994.9404, 39]
    - [learner_rollouts, 15.95558736, -305895.4051, 40]
    - [learner_rollouts, 15.81743949, -298583.5002, 40]
    - [learner_rollouts, 15.65413193, -301703.9939, 40]
    - [learner_rollouts, 14.94008414, -296821.69, 39]
    - [learner_rollouts, 15.67555897, -311329.0995, 40]
    - [learner_rollouts, 15.10924108, -316914.8028, 39]
    - [learner_rollouts, 14.46891538, -300068.259, 39]
    - [learner_rollouts, 15.43803385, -312654.5143, 40]
    - [learner_rollouts, 15.49446335, -312504.202, 40]
    - [learner_rollouts, 15.1656924, -291858.1145, 39]
    - [learner_rollouts, 14.74667604, -293526.109, 39]
    - [learner_rollouts, 15.62064805, -298460.4665, 40]
    - [learner_rollouts, 15.41248781, -300953.3091, 40]
    - [learner_rollouts, 14.807524, -304867.4601, 39]
    - [learner_rollouts, 16.10439245, -313490.2094, 40]
    - [learner_rollouts, 14.88443043, -303664.2207, 39]
    - [learner_rollouts, 15.48371563, -301444.565, 40]
    - [learner_rollouts, 14.8463279, -288697.1876, 39]
    - [learner_rollouts, 15.61289519, -312583.3112, 40]
    - [learner_rollouts, 14.99316421, -314932.4665, 39]
    - [learner_rollouts, 15.95737663, -290395.8082, 40]
    - [learner_rollouts, 15.69492744, -295269.3304, 40]
    - [learner_rollouts, 15.44865125, -302964.7736, 40]
    - [learner_rollouts, 15.89432205, -303277.0881, 40]
wasserstein:
  w1: 6.895796664
  w2: 7.006254939
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 1186
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 10.23663531

# treward evaluate --reward runs/hopper_s5000_seed1/reward.yaml --policy runs/hopper_s5000_seed1/policy.bin --bag bags/hopper_s5000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 0.1593*foot_joint - 0.4883*rootz_vel - 67.02*foot_joint*rootz_vel + 246.6*rootz + 233.9*rootx_vel + 0.3257*rootz*foot_joint + 384.7*rootz*rootx_vel + 4.896*foot_joint*rootx_vel + 8.457*rootz*foot_joint*rootx_vel - 0.5943*rootz*rootz_vel - 127.3*rootz*foot_joint*rootz_vel + 120.2*rootz^2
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
  policy_file: runs/hopper_s5000_seed1/policy.bin
  pooled:
    episodes: 30
    return_mean: 1720.439679
    return_std: 755.7175749
    mean_x_velocity: 0.7985666091
    mean_length: 973.9
  std_of_seed_means: 127.8702941
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1894.433941
        return_std: 744.3585
        mean_x_velocity: 0.8952644521
        mean_length: 1000
        returns: [984.5670585, 2482.304374, 2649.996558, 2469.879775, 985.4397502, 2487.188923, 2452.097196, 2462.649545, 984.6096437, 985.6065854]
        x_velocities: [-0.01451599728, 1.483050198, 1.650819744, 1.470652328, -0.01364318904, 1.487952336, 1.452881457, 1.463398492, -0.0144739706, -0.01347687656]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1590.772702
        return_std: 743.1879237
        mean_x_velocity: 0.6056590446
        mean_length: 994.8
        returns: [984.273668, 983.6402949, 2492.163895, 983.8003933, 984.0828795, 2473.404668, 984.7906284, 2557.192732, 2479.724822, 984.6530372]
        x_velocities: [-0.01480867903, -0.01544794255, 1.492918836, -0.01528373661, -0.01500246288, 1.474185781, -0.01429496406, 1.698280324, 1.48047223, -0.01442893973]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 948, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1676.112394
        return_std: 746.9115452
        mean_x_velocity: 0.8947763305
        mean_length: 926.9
        returns: [984.1034879, 983.6779944, 984.7243634, 1787.960538, 2552.33647, 2000.876585, 985.2432837, 984.6468619, 2751.499381, 2746.054978]
        x_velocities: [-0.01497917001, -0.01540590853, -0.01436371242, 1.912900224, 1.553116875, 2.055694645, -0.01383979116, -0.01443674932, 1.752264059, 1.746812834]
        lengths: [1000, 1000, 1000, 614, 1000, 655, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: data/policies/hopper_expert.bin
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
  return_mean: 2783.357071
  return_std: 627.9689176
expert_reference: expert_demos
expert_return: 2783.357071
return_ratio: 0.6181167686
learned_return_gap: 57896.14665
correlation:
  pearson: 0.9569328773
  pearson_without_learner: 0.9994281096
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 197896.499, 615]
    - [expert_policy_rollouts, 2415.016147, 224370.9342, 694]
    - [expert_policy_rollouts, 3387.591443, 327519.3363, 1000]
    - [expert_policy_rollouts, 2084.353348, 195440.6703, 609]
    - [expert_policy_rollouts, 3296.192459, 320672.1919, 1000]
    - [expert_policy_rollouts, 2962.441948, 278838.9442, 857]
    - [expert_policy_rollouts, 2101.138328, 197198.8364, 615]
    - [expert_policy_rollouts, 3376.881325, 326629.7774, 1000]
    - [expert_policy_rollouts, 1881.148712, 178242.5648, 558]
    - [expert_policy_rollouts, 1892.253901, 179086.5061, 561]
    - [expert_policy_rollouts, 3342.698954, 322898.9341, 1000]
    - [expert_policy_rollouts, 2858.172387, 269506.827, 827]
    - [expert_policy_rollouts, 2063.049775, 193147.8323, 603]
    - [expert_policy_rollouts, 2754.524868, 260831.7552, 803]
    - [expert_policy_rollouts, 1902.00548, 179844.1283, 563]
    - [expert_policy_rollouts, 2355.665594, 221564.5863, 690]
    - [expert_policy_rollouts, 3411.334743, 325352.924, 1000]
    - [expert_policy_rollouts, 3313.238531, 321306.5226, 1000]
    - [expert_policy_rollouts, 3347.450402, 324289.7111, 1000]
    - [expert_policy_rollouts, 2111.066679, 198369.2937, 617]
    - [expert_policy_rollouts, 2801.170187, 265030.4591, 814]
    - [expert_policy_rollouts, 1902.301164, 179973.7582, 564]
    - [expert_policy_rollouts, 2198.966202, 206642.0477, 640]
    - [expert_policy_rollouts, 3354.748848, 324955.2828, 1000]
    - [expert_policy_rollouts, 3388.446619, 326613.9646, 1000]
    - [expert_policy_rollouts, 3355.262676, 323888.1069, 1000]
    - [expert_policy_rollouts, 2391.464557, 224077.5017, 693]
    - [expert_policy_rollouts, 2804.322816, 266544.9912, 819]
    - [expert_policy_rollouts, 2843.594141, 270801.5564, 830]
    - [expert_policy_rollouts, 1939.166559, 182981.6553, 573]
    - [expert_policy_rollouts, 3377.31092, 325283.0813, 1000]
    - [expert_policy_rollouts, 2817.246567, 268394.2814, 824]
    - [expert_policy_rollouts, 2829.605766, 269290.9485, 826]
    - [expert_policy_rollouts, 2195.366114, 206696.9964, 640]
    - [expert_policy_rollouts, 1964.933583, 185782.1812, 578]
    - [expert_policy_rollouts, 1925.718408, 182006.23, 570]
    - [expert_policy_rollouts, 3336.98401, 321923.7226, 1000]
    - [expert_policy_rollouts, 1969.879389, 186175.2037, 578]
    - [expert_policy_rollouts, 3339.269664, 323702.4891, 1000]
    - [expert_policy_rollouts, 2613.449208, 241498.9739, 744]
    - [expert_policy_rollouts, 2115.782163, 198167.3443, 614]
    - [expert_policy_rollouts, 3026.759532, 288854.1715, 886]
    - [expert_policy_rollouts, 1909.161281, 180572.8377, 564]
    - [expert_policy_rollouts, 3377.520915, 324856.727, 1000]
    - [expert_policy_rollouts, 3404.78196, 327452.9944, 1000]
    - [expert_policy_rollouts, 1950.96442, 184805.1399, 575]
    - [expert_policy_rollouts, 1898.119469, 179644.966, 562]
    - [expert_policy_rollouts, 1970.540393, 186355.927, 582]
    - [expert_policy_rollouts, 3020.859916, 288160.8478, 884]
    - [expert_policy_rollouts, 3381.750612, 325695.8973, 1000]
    - [non_expert_demos, 558.366838, 45325.09645, 180]
    - [non_expert_demos, 557.0787072, 45911.05403, 180]
    - [non_expert_demos, 15.6423472, 3303.874134, 24]
    - [non_expert_demos, 527.9848692, 42692.12409, 178]
    - [non_expert_demos, 540.3953524, 44266.15991, 177]
    - [non_expert_demos, 543.17972, 43806.15927, 177]
    - [non_expert_demos, 559.9679228, 46275.08089, 182]
    - [non_expert_demos, 43.96688969, 8309.830693, 59]
    - [non_expert_demos, 42.8413408, 7939.156843, 56]
    - [non_expert_demos, 547.7904188, 44165.85487, 179]
    - [non_expert_demos, 563.8196168, 45558.82364, 182]
    - [non_expert_demos, 19.48650969, 3601.389426, 25]
    - [non_expert_demos, 537.3645969, 43848.82033, 178]
    - [non_expert_demos, 79.35987457, 13585.35195, 93]
    - [non_expert_demos, 45.9312946, 8412.415717, 59]
    - [non_expert_demos, 535.1978214, 42672.08035, 174]
    - [non_expert_demos, 545.975882, 43739.39638, 181]
    - [non_expert_demos, 534.6755372, 42695.56806, 176]
    - [non_expert_demos, 549.1254732, 44864.75368, 179]
    - [non_expert_demos, 562.0591166, 45704.44023, 181]
    - [learner_rollouts, 984.5770565, 152514.0087, 1000]
    - [learner_rollouts, 984.6803182, 152539.7767, 1000]
    - [learner_rollouts, 985.277539, 152549.1858, 1000]
    - [learner_rollouts, 984.4661338, 152505.2935, 1000]
    - [learner_rollouts, 2465.810246, 270016.3891, 1000]
    - [learner_rollouts, 2465.171044, 271282.5747, 1000]
    - [learner_rollouts, 985.0187797, 152555.0893, 1000]
    - [learner_rollouts, 983.5861169, 152469.3424, 1000]
    - [learner_rollouts, 984.8542213, 152537.2366, 1000]
    - [learner_rollouts, 2747.651865, 291048.9353, 1000]
    - [learner_rollouts, 2463.633487, 270646.3847, 1000]
    - [learner_rollouts, 983.8685054, 152500.1987, 1000]
    - [learner_rollouts, 983.3928309, 152470.2767, 1000]
    - [learner_rollouts, 2495.517843, 272225.7895, 1000]
    - [learner_rollouts, 2488.996339, 272283.7547, 1000]
    - [learner_rollouts, 2729.054949, 289524.7454, 1000]
    - [learner_rollouts, 2493.025079, 272188.9514, 1000]
    - [learner_rollouts, 2459.426486, 269791.4303, 1000]
    - [learner_rollouts, 984.7577556, 152525.3369, 1000]
    - [learner_rollouts, 985.1065504, 152545.0465, 1000]
    - [learner_rollouts, 2485.497754, 271503.832, 1000]
    - [learner_rollouts, 2532.406685, 271129.55, 1000]
    - [learner_rollouts, 984.3511844, 152502.0945, 1000]
    - [learner_rollouts, 984.3446667, 152545.7545, 1000]
    - [learner_rollouts, 2550.066242, 271441.7644, 1000]
    - [learner_rollouts, 2478.041654, 271143.9352, 1000]
    - [learner_rollouts, 984.0962154, 152508.7372, 1000]
    - [learner_rollouts, 2470.816377, 271209.1428, 1000]
    - [learner_rollouts, 1793.306093, 172303.001, 610]
    - [learner_rollouts, 984.4564313, 152501.6115, 1000]
    - [learner_rollouts, 2558.025794, 260246.5666, 985]
    - [learner_rollouts, 985.1440182, 152543.0417, 1000]
    - [learner_rollouts, 984.7550736, 152521.3357, 1000]
    - [learner_rollouts, 983.9121653, 152478.7167, 1000]
    - [learner_rollouts, 2493.103017, 271812.3042, 1000]
    - [learner_rollouts, 1697.012014, 159948.7667, 579]
    - [learner_rollouts, 2464.412609, 270053.6391, 1000]
    - [learner_rollouts, 983.362472, 152452.0087, 1000]
    - [learner_rollouts, 2471.575357, 271384.1987, 1000]
    - [learner_rollouts, 985.0085906, 152539.4769, 1000]
    - [learner_rollouts, 1780.116494, 170469.5725, 604]
    - [learner_rollouts, 2516.033565, 273266.7567, 1000]
    - [learner_rollouts, 983.7919538, 152478.1646, 1000]
    - [learner_rollouts, 984.1294316, 152509.5581, 1000]
    - [learner_rollouts, 984.0711866, 152480.5557, 1000]
    - [learner_rollouts, 2473.00174, 271062.8742, 1000]
    - [learner_rollouts, 2462.557451, 269688.6397, 1000]
    - [learner_rollouts, 2767.452672, 291666.6304, 1000]
    - [learner_rollouts, 983.5254147, 152460.2637, 1000]
    - [learner_rollouts, 2044.874781, 193444.9615, 675]
    - [learner_rollouts, 2453.202069, 269210.0405, 1000]
    - [learner_rollouts, 984.4973027, 152503.8991, 1000]
    - [learner_rollouts, 985.2148119, 152539.4303, 1000]
    - [learner_rollouts, 984.1603688, 152485.1413, 1000]
    - [learner_rollouts, 2496.357276, 272427.0634, 1000]
    - [learner_rollouts, 985.1137247, 152546.4006, 1000]
    - [learner_rollouts, 2449.584577, 269204.3654, 1000]
    - [learner_rollouts, 2469.768381, 270711.4182, 1000]
    - [learner_rollouts, 983.7599046, 152492.7081, 1000]
    - [learner_rollouts, 1766.775954, 168996.7947, 603]
    - [learner_rollouts, 985.1168668, 152542.0981, 1000]
    - [learner_rollouts, 2082.596364, 199573.4984, 697]
    - [learner_rollouts, 983.0766688, 152448.1532, 1000]
    - [learner_rollouts, 985.712456, 152563.9562, 1000]
    - [learner_rollouts, 2457.846999, 269882.6054, 1000]
    - [learner_rollouts, 983.772159, 152491.8125, 1000]
    - [learner_rollouts, 984.5857441, 152507.132, 1000]
    - [learner_rollouts, 2044.684045, 192502.6513, 663]
    - [learner_rollouts, 984.5899278, 152511.0505, 1000]
    - [learner_rollouts, 984.9435117, 152527.4659, 1000]
    - [learner_rollouts, 984.8468902, 152526.936, 1000]
    - [learner_rollouts, 984.3962693, 152509.068, 1000]
    - [learner_rollouts, 1777.657479, 170098.5877, 605]
    - [learner_rollouts, 984.5433292, 152511.0793, 1000]
    - [learner_rollouts, 2879.169285, 294458.4799, 1000]
    - [learner_rollouts, 984.0340442, 152522.7317, 1000]
    - [learner_rollouts, 2262.075389, 211996.6956, 732]
    - [learner_rollouts, 985.1340782, 152547.0922, 1000]
    - [learner_rollouts, 985.5333677, 152559.0323, 1000]
    - [learner_rollouts, 985.7704223, 152568.9092, 1000]
wasserstein:
  w1: 0.5864454661
  w2: 0.6277244454
  states_per_set: 1000
  expert_states_available: 81940
  learner_states_available: 29217
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: largest gap rootx_vel 2.67 spreads (limit 2.00); next thigh_joint 2.10, rooty 1.26; demos against demos 0.05"
  largest_gap: 2.666426985
  largest_gap_state: rootx_vel
  mean_gap: 0.9016115723
  demos_against_demos_gap: 0.04945389383
  gap_limit: 2
  episode_length: 973.9
  demo_episode_length: 819.4
  length_ratio: 1.188552599
  min_length_ratio: 0.8
  episodes: 30
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootx_vel, 2.666426985, 0.7668038093, 2.396012126, 0.6110080364]
    - [thigh_joint, 2.101768012, -0.1132039157, -0.4757335617, 0.1724879453]
    - [rooty, 1.264029989, -0.06111945275, -0.01010078438, 0.04078325886]
    - [rootz, 0.6424198128, 1.269498235, 1.340876898, 0.1571401303]
    - [foot_joint, 0.5534916075, 0.01172887516, 0.1344634875, 0.5770172589]
    - [leg_joint, 0.5347012613, -0.07997557638, -0.04922135353, 0.07622801413]
    - [foot_joint_vel, 0.5165530951, 0.02858493357, 0.1040752164, 5.896044156]
    - [rootz_vel, 0.505277214, -0.007796433567, -0.03609514036, 1.46994877]
    - [rooty_vel, 0.4170821096, -0.007733681927, -0.0005232633684, 0.7325824228]
    - [thigh_joint_vel, 0.4126492345, -0.03535741565, -0.1569568591, 1.652132984]
    - [leg_joint_vel, 0.3033279745, -0.01029614775, -0.03076444611, 1.693584705]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: its episodes last 141 steps, the demos' 819 (below 0.80 of them); largest gap leg_joint 2.95 spreads (limit 2.00); next rootz 1.46, rootx_vel 1.22; demos against demos 0.05"
  largest_gap: 2.948387136
  largest_gap_state: leg_joint
  mean_gap: 0.8494911141
  demos_against_demos_gap: 0.04945389383
  gap_limit: 2
  episode_length: 141
  demo_episode_length: 819.4
  length_ratio: 0.1720771296
  min_length_ratio: 0.8
  episodes: 20
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [leg_joint, 2.948387136, -0.2737449165, -0.04922135353, 0.07622801413]
    - [rootz, 1.461046095, 1.111287982, 1.340876898, 0.1571401303]
    - [rootx_vel, 1.21724081, 1.799253703, 2.396012126, 0.6110080364]
    - [rooty, 0.9450860453, 0.01694582124, -0.01010078438, 0.04078325886]
    - [thigh_joint, 0.9070025359, -0.3960679704, -0.4757335617, 0.1724879453]
    - [leg_joint_vel, 0.4764040511, -0.1321996808, -0.03076444611, 1.693584705]
    - [thigh_joint_vel, 0.418893659, -0.8490139337, -0.1569568591, 1.652132984]
    - [rootz_vel, 0.3579273884, -0.3582113464, -0.03609514036, 1.46994877]
    - [rooty_vel, 0.2345617558, -0.02366857414, -0.0005232633684, 0.7325824228]
    - [foot_joint_vel, 0.2186069658, 0.121384635, 0.1040752164, 5.896044156]
    - [foot_joint, 0.1592458137, 0.2186347236, 0.1344634875, 0.5770172589]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
expert_policy_verdict:
  verdict: does
  summary: does what the demos do (largest gap rooty 0.11 spreads, limit 2.00; demos against demos 0.05; episodes 721 steps, the demos' 819)
  largest_gap: 0.112744322
  largest_gap_state: rooty
  mean_gap: 0.05191743208
  demos_against_demos_gap: 0.04945389383
  gap_limit: 2
  episode_length: 721.2
  demo_episode_length: 819.4
  length_ratio: 0.8801562119
  min_length_ratio: 0.8
  episodes: 30
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rooty, 0.112744322, -0.009050277264, -0.01010078438, 0.04078325886]
    - [thigh_joint, 0.1101034259, -0.4769829463, -0.4757335617, 0.1724879453]
    - [rootx_vel, 0.09494532547, 2.415180731, 2.396012126, 0.6110080364]
    - [rooty_vel, 0.0588149965, 0.001677083084, -0.0005232633684, 0.7325824228]
    - [rootz, 0.04545429044, 1.339682843, 1.340876898, 0.1571401303]
    - [thigh_joint_vel, 0.03088583954, -0.2045123459, -0.1569568591, 1.652132984]
    - [leg_joint, 0.02915597507, -0.05136836193, -0.04922135353, 0.07622801413]
    - [leg_joint_vel, 0.02896691207, -0.04760003132, -0.03076444611, 1.693584705]
    - [rootz_vel, 0.02633499651, -0.07190447306, -0.03609514036, 1.46994877]
    - [foot_joint_vel, 0.02001061338, 0.1000758131, 0.1040752164, 5.896044156]
    - [foot_joint, 0.01367505596, 0.1406541498, 0.1344634875, 0.5770172589]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
wall_s: 13.00284011
evaluated_run:
  directory: runs/hopper_s5000_seed1
  state: done
  completed_iterations: 75

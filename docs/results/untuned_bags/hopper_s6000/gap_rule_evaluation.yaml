# treward evaluate --reward runs/hopper_s6000/reward.yaml --policy runs/hopper_s6000/policy.bin --bag bags/hopper_s6000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 2.61*foot_joint + 0.275*rootz_vel - 81.21*foot_joint*rootz_vel + 320.6*rootz + 264.5*rootx_vel + 4.501*rootz*foot_joint + 432.3*rootz*rootx_vel + 8.586*foot_joint*rootx_vel + 14.8*rootz*foot_joint*rootx_vel + 0.5232*rootz*rootz_vel - 154.6*rootz*foot_joint*rootz_vel + 156.9*rootz^2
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
  policy_file: runs/hopper_s6000/policy.bin
  pooled:
    episodes: 30
    return_mean: 2646.822886
    return_std: 75.11701602
    mean_x_velocity: 1.65975068
    mean_length: 995.4333333
  std_of_seed_means: 20.26832508
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2660.059835
        return_std: 32.84274849
        mean_x_velocity: 1.660944413
        mean_length: 1000
        returns: [2635.285758, 2665.278249, 2683.664441, 2706.629281, 2657.51876, 2595.269352, 2641.962079, 2700.161625, 2682.570325, 2632.258476]
        x_velocities: [1.636094403, 1.666213997, 1.684585178, 1.707498897, 1.658395506, 1.596107084, 1.642810634, 1.701081703, 1.683501953, 1.633154777]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2662.22247
        return_std: 37.90690367
        mean_x_velocity: 1.663075118
        mean_length: 1000
        returns: [2608.975531, 2693.482824, 2640.135197, 2698.867205, 2658.739606, 2615.882775, 2706.605256, 2618.293422, 2713.579113, 2667.66377]
        x_velocities: [1.609763806, 1.694404847, 1.640980449, 1.699716981, 1.659574694, 1.616811297, 1.707483736, 1.619094841, 1.714369734, 1.668550798]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2618.186353
        return_std: 114.8028911
        mean_x_velocity: 1.655232509
        mean_length: 986.3
        returns: [2636.375161, 2694.962382, 2647.330453, 2643.212722, 2655.198345, 2628.519774, 2681.051389, 2666.634565, 2278.612935, 2649.965804]
        x_velocities: [1.637301951, 1.695875368, 1.648202317, 1.644126633, 1.656052755, 1.62942459, 1.681932209, 1.667407312, 1.641182112, 1.650819844]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 863, 1000]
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
  return_mean: 2933.517423
  return_std: 576.5352711
expert_reference: expert_demos
expert_return: 2933.517423
return_ratio: 0.9022693593
learned_return_gap: -19617.85474
correlation:
  pearson: 0.9743375076
  pearson_without_learner: 0.9995727771
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 240677.2499, 615]
    - [expert_policy_rollouts, 2415.016147, 272690.1183, 694]
    - [expert_policy_rollouts, 3387.591443, 398982.4836, 1000]
    - [expert_policy_rollouts, 2084.353348, 237730.9443, 609]
    - [expert_policy_rollouts, 3296.192459, 391197.8728, 1000]
    - [expert_policy_rollouts, 2962.441948, 339068.6115, 857]
    - [expert_policy_rollouts, 2101.138328, 239874.782, 615]
    - [expert_policy_rollouts, 3376.881325, 397942.2047, 1000]
    - [expert_policy_rollouts, 1881.148712, 217014.2687, 558]
    - [expert_policy_rollouts, 1892.253901, 218031.4939, 561]
    - [expert_policy_rollouts, 3342.698954, 393614.0272, 1000]
    - [expert_policy_rollouts, 2858.172387, 327755.7922, 827]
    - [expert_policy_rollouts, 2063.049775, 234900.1178, 603]
    - [expert_policy_rollouts, 2754.524868, 317351.1791, 803]
    - [expert_policy_rollouts, 1902.00548, 218939.1772, 563]
    - [expert_policy_rollouts, 2355.665594, 269532.3691, 690]
    - [expert_policy_rollouts, 3411.334743, 396030.0944, 1000]
    - [expert_policy_rollouts, 3313.238531, 391878.3919, 1000]
    - [expert_policy_rollouts, 3347.450402, 395326.7388, 1000]
    - [expert_policy_rollouts, 2111.066679, 241307.0034, 617]
    - [expert_policy_rollouts, 2801.170187, 322411.2318, 814]
    - [expert_policy_rollouts, 1902.301164, 219125.1436, 564]
    - [expert_policy_rollouts, 2198.966202, 251378.8678, 640]
    - [expert_policy_rollouts, 3354.748848, 396032.5382, 1000]
    - [expert_policy_rollouts, 3388.446619, 397816.4083, 1000]
    - [expert_policy_rollouts, 3355.262676, 394712.9049, 1000]
    - [expert_policy_rollouts, 2391.464557, 272485.5905, 693]
    - [expert_policy_rollouts, 2804.322816, 324386.0456, 819]
    - [expert_policy_rollouts, 2843.594141, 329601.7559, 830]
    - [expert_policy_rollouts, 1939.166559, 222744.647, 573]
    - [expert_policy_rollouts, 3377.31092, 396332.0885, 1000]
    - [expert_policy_rollouts, 2817.246567, 326687.5016, 824]
    - [expert_policy_rollouts, 2829.605766, 327726.3576, 826]
    - [expert_policy_rollouts, 2195.366114, 251470.2263, 640]
    - [expert_policy_rollouts, 1964.933583, 226123.2731, 578]
    - [expert_policy_rollouts, 1925.718408, 221580.8818, 570]
    - [expert_policy_rollouts, 3336.98401, 392417.6623, 1000]
    - [expert_policy_rollouts, 1969.879389, 226566.5813, 578]
    - [expert_policy_rollouts, 3339.269664, 394583.6734, 1000]
    - [expert_policy_rollouts, 2613.449208, 293313.7276, 744]
    - [expert_policy_rollouts, 2115.782163, 240957.3408, 614]
    - [expert_policy_rollouts, 3026.759532, 351589.1931, 886]
    - [expert_policy_rollouts, 1909.161281, 219816.6471, 564]
    - [expert_policy_rollouts, 3377.520915, 395777.0276, 1000]
    - [expert_policy_rollouts, 3404.78196, 398824.0546, 1000]
    - [expert_policy_rollouts, 1950.96442, 224972.5299, 575]
    - [expert_policy_rollouts, 1898.119469, 218704.6244, 562]
    - [expert_policy_rollouts, 1970.540393, 226856.3598, 582]
    - [expert_policy_rollouts, 3020.859916, 350731.9564, 884]
    - [expert_policy_rollouts, 3381.750612, 396825.3426, 1000]
    - [non_expert_demos, 559.7367809, 54624.32768, 181]
    - [non_expert_demos, 581.6414898, 57931.97424, 187]
    - [non_expert_demos, 548.6857117, 54197.42491, 176]
    - [non_expert_demos, 561.5721685, 55793.15155, 182]
    - [non_expert_demos, 527.1838473, 52995.01745, 174]
    - [non_expert_demos, 555.0636061, 53988.06693, 185]
    - [non_expert_demos, 541.9808542, 52732.11241, 176]
    - [non_expert_demos, 15.95631912, 4234.151227, 23]
    - [non_expert_demos, 567.6492028, 56012.90683, 181]
    - [non_expert_demos, 549.9171552, 53827.25858, 176]
    - [non_expert_demos, 304.293537, 37821.55632, 146]
    - [non_expert_demos, 550.5526927, 54808.85836, 179]
    - [non_expert_demos, 546.4458328, 53689.18815, 175]
    - [non_expert_demos, 547.8588063, 53690.52716, 176]
    - [non_expert_demos, 545.7848207, 53725.18539, 179]
    - [non_expert_demos, 554.7329174, 54989.38721, 179]
    - [non_expert_demos, 535.0378464, 52497.48944, 177]
    - [non_expert_demos, 527.7239629, 52828.86212, 175]
    - [non_expert_demos, 547.6691839, 53596.82364, 180]
    - [non_expert_demos, 40.40041159, 10006.43494, 54]
    - [learner_rollouts, 1599.052491, 209045.0906, 610]
    - [learner_rollouts, 2601.950653, 349196.1232, 1000]
    - [learner_rollouts, 2645.173628, 364078.9463, 1000]
    - [learner_rollouts, 2705.064902, 366131.0246, 1000]
    - [learner_rollouts, 2619.746913, 363144.0727, 1000]
    - [learner_rollouts, 2666.719972, 368233.0537, 1000]
    - [learner_rollouts, 2671.772891, 366806.617, 1000]
    - [learner_rollouts, 2666.347128, 366178.2831, 1000]
    - [learner_rollouts, 2653.915351, 365646.6203, 1000]
    - [learner_rollouts, 2686.01305, 368906.3886, 1000]
    - [learner_rollouts, 2708.720055, 367470.2541, 1000]
    - [learner_rollouts, 1898.916228, 248764.7908, 705]
    - [learner_rollouts, 2635.920387, 363835.7886, 1000]
    - [learner_rollouts, 2664.981919, 355109.6667, 1000]
    - [learner_rollouts, 2604.8788, 354182.1377, 1000]
    - [learner_rollouts, 2627.398473, 353917.9452, 1000]
    - [learner_rollouts, 2682.732785, 368445.3515, 1000]
    - [learner_rollouts, 2681.763282, 356973.3813, 1000]
    - [learner_rollouts, 2651.6067, 364335.2589, 1000]
    - [learner_rollouts, 2648.057798, 364834.2547, 1000]
    - [learner_rollouts, 2678.4922, 368990.6354, 1000]
    - [learner_rollouts, 2685.762784, 368227.2802, 1000]
    - [learner_rollouts, 2530.247127, 343494.1988, 1000]
    - [learner_rollouts, 2681.636075, 368615.4953, 1000]
    - [learner_rollouts, 2643.960795, 363816.772, 1000]
    - [learner_rollouts, 2679.074344, 368890.0803, 1000]
    - [learner_rollouts, 2705.160581, 370032.9976, 1000]
    - [learner_rollouts, 2673.881392, 364319.2845, 1000]
    - [learner_rollouts, 1890.258407, 249624.8503, 693]
    - [learner_rollouts, 2647.949707, 365390.4116, 1000]
    - [learner_rollouts, 2702.771267, 368147.0942, 1000]
    - [learner_rollouts, 2661.112526, 365642.3506, 1000]
    - [learner_rollouts, 2648.664653, 363769.4873, 1000]
    - [learner_rollouts, 2677.166702, 365495.723, 1000]
    - [learner_rollouts, 2655.433021, 363977.4327, 1000]
    - [learner_rollouts, 2696.223565, 368445.4271, 1000]
    - [learner_rollouts, 2706.331282, 366259.8832, 1000]
    - [learner_rollouts, 2687.395997, 368700.4563, 1000]
    - [learner_rollouts, 2641.806515, 364766.4989, 1000]
    - [learner_rollouts, 2536.482705, 343614.5515, 1000]
    - [learner_rollouts, 2680.5601, 367118.9466, 1000]
    - [learner_rollouts, 2638.437909, 360119.5741, 1000]
    - [learner_rollouts, 2691.941631, 362800.5053, 1000]
    - [learner_rollouts, 2704.978798, 369298.608, 1000]
    - [learner_rollouts, 2684.976705, 367384.3518, 1000]
    - [learner_rollouts, 2652.670311, 364670.3298, 1000]
    - [learner_rollouts, 2641.897295, 351865.7896, 1000]
    - [learner_rollouts, 1807.286454, 238188.7471, 665]
    - [learner_rollouts, 2685.293666, 358600.8829, 1000]
    - [learner_rollouts, 2691.092482, 368715.171, 1000]
    - [learner_rollouts, 2685.713469, 368798.1958, 1000]
    - [learner_rollouts, 2640.833324, 364727.2683, 1000]
    - [learner_rollouts, 2688.821517, 364443.5901, 1000]
    - [learner_rollouts, 2693.294626, 369006.4362, 1000]
    - [learner_rollouts, 2647.35922, 355808.4582, 1000]
    - [learner_rollouts, 2679.579304, 368078.2136, 1000]
    - [learner_rollouts, 2767.633947, 358702.3108, 1000]
    - [learner_rollouts, 2680.718943, 367364.954, 1000]
    - [learner_rollouts, 2566.126704, 353181.3083, 1000]
    - [learner_rollouts, 2652.240806, 359972.4913, 1000]
    - [learner_rollouts, 2654.354543, 359509.7939, 1000]
    - [learner_rollouts, 2615.13017, 355622.929, 1000]
    - [learner_rollouts, 2683.848666, 367198.7354, 1000]
    - [learner_rollouts, 2656.985569, 361703.6709, 1000]
    - [learner_rollouts, 2648.59404, 361561.4277, 1000]
    - [learner_rollouts, 2684.84504, 368026.1521, 1000]
    - [learner_rollouts, 2663.975675, 365644.7555, 1000]
    - [learner_rollouts, 2568.905079, 343983.9173, 1000]
    - [learner_rollouts, 2671.233385, 364372.4336, 1000]
    - [learner_rollouts, 2669.715205, 367669.3526, 1000]
    - [learner_rollouts, 2653.696145, 360184.4602, 1000]
    - [learner_rollouts, 2701.821858, 367821.6543, 1000]
    - [learner_rollouts, 2628.689152, 356215.3622, 1000]
    - [learner_rollouts, 2650.185897, 357632.0672, 1000]
    - [learner_rollouts, 2579.790808, 347087.9548, 1000]
    - [learner_rollouts, 2687.270446, 369026.7641, 1000]
    - [learner_rollouts, 2666.657725, 365637.5806, 1000]
    - [learner_rollouts, 2667.067224, 367067.1101, 1000]
    - [learner_rollouts, 2669.739391, 360732.4692, 1000]
    - [learner_rollouts, 2667.776967, 362754.0416, 1000]
wasserstein:
  w1: 0.3580751549
  w2: 0.3796195229
  states_per_set: 1000
  expert_states_available: 86623
  learner_states_available: 29863
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: largest gap leg_joint 2.16 spreads (limit 2.00); next thigh_joint 1.91, rootx_vel 1.23; demos against demos 0.02"
  largest_gap: 2.161072658
  largest_gap_state: leg_joint
  mean_gap: 0.6173629119
  demos_against_demos_gap: 0.01897516622
  gap_limit: 2
  episode_length: 995.4333333
  demo_episode_length: 866.23
  length_ratio: 1.149155921
  min_length_ratio: 0.8
  episodes: 30
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [leg_joint, 2.161072658, -0.2081135628, -0.0482626668, 0.07425967665]
    - [thigh_joint, 1.913085159, -0.1620590248, -0.4700641785, 0.1609991861]
    - [rootx_vel, 1.229701553, 1.658922554, 2.38580408, 0.5911040151]
    - [rootz, 0.4117928277, 1.407516132, 1.343484257, 0.1554953627]
    - [rooty, 0.3235605449, -0.00259917124, -0.009242248981, 0.04063015152]
    - [leg_joint_vel, 0.3113289483, -0.05653149747, -0.02224203349, 1.668142059]
    - [rooty_vel, 0.1310196456, -0.001844841335, 0.001017886395, 0.7205508695]
    - [thigh_joint_vel, 0.1095566323, -0.005814844918, -0.1344188237, 1.640199688]
    - [foot_joint_vel, 0.1041167829, 0.1137181573, 0.1023805795, 5.888049296]
    - [foot_joint, 0.05442859322, 0.1089098273, 0.1352502985, 0.5762388584]
    - [rootz_vel, 0.0413286851, 0.03830191211, -0.02115899795, 1.468993206]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: its episodes last 163 steps, the demos' 866 (below 0.80 of them); largest gap leg_joint 3.13 spreads (limit 2.00); next rootz 1.54, rootx_vel 1.01; demos against demos 0.02"
  largest_gap: 3.125511821
  largest_gap_state: leg_joint
  mean_gap: 0.8487424679
  demos_against_demos_gap: 0.01897516622
  gap_limit: 2
  episode_length: 163.05
  demo_episode_length: 866.23
  length_ratio: 0.1882294541
  min_length_ratio: 0.8
  episodes: 20
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [leg_joint, 3.125511821, -0.2803424195, -0.0482626668, 0.07425967665]
    - [rootz, 1.538776222, 1.10421169, 1.343484257, 0.1554953627]
    - [rootx_vel, 1.006307168, 1.970831534, 2.38580408, 0.5911040151]
    - [rooty, 1.003631404, 0.0294732458, -0.009242248981, 0.04063015152]
    - [thigh_joint, 0.85402223, -0.4354763421, -0.4700641785, 0.1609991861]
    - [thigh_joint_vel, 0.4824451713, -0.925725243, -0.1344188237, 1.640199688]
    - [leg_joint_vel, 0.4438899634, -0.09750055521, -0.02224203349, 1.668142059]
    - [rootz_vel, 0.3448537788, -0.3791582039, -0.02115899795, 1.468993206]
    - [foot_joint_vel, 0.1913387959, 0.1085053733, 0.1023805795, 5.888049296]
    - [rooty_vel, 0.1887678409, 0.01864457507, 0.001017886395, 0.7205508695]
    - [foot_joint, 0.1566227509, 0.2188443172, 0.1352502985, 0.5762388584]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
expert_policy_verdict:
  verdict: does
  summary: does what the demos do (largest gap thigh_joint 0.16 spreads, limit 2.00; demos against demos 0.02; episodes 721 steps, the demos' 866)
  largest_gap: 0.156481451
  largest_gap_state: thigh_joint
  mean_gap: 0.06523067404
  demos_against_demos_gap: 0.01897516622
  gap_limit: 2
  episode_length: 721.2
  demo_episode_length: 866.23
  length_ratio: 0.832573335
  min_length_ratio: 0.8
  episodes: 30
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [thigh_joint, 0.156481451, -0.4769829463, -0.4700641785, 0.1609991861]
    - [rootx_vel, 0.127873421, 2.415180731, 2.38580408, 0.5911040151]
    - [rooty, 0.1131192429, -0.009050277264, -0.009242248981, 0.04063015152]
    - [rooty_vel, 0.07178406947, 0.001677083084, 0.001017886395, 0.7205508695]
    - [rootz, 0.05667485428, 1.339682843, 1.343484257, 0.1554953627]
    - [thigh_joint_vel, 0.04382542791, -0.2045123459, -0.1344188237, 1.640199688]
    - [leg_joint, 0.04212391728, -0.05136836193, -0.0482626668, 0.07425967665]
    - [rootz_vel, 0.03611503889, -0.07190447306, -0.02115899795, 1.468993206]
    - [leg_joint_vel, 0.03335663783, -0.04760003132, -0.02224203349, 1.668142059]
    - [foot_joint_vel, 0.02184591274, 0.1000758131, 0.1023805795, 5.888049296]
    - [foot_joint, 0.01433744115, 0.1406541498, 0.1352502985, 0.5762388584]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
wall_s: 10.92177787
evaluated_run:
  directory: runs/hopper_s6000
  state: done
  completed_iterations: 75

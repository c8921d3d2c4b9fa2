# treward evaluate --reward hopper_s6000_default_seed1/reward.yaml --policy hopper_s6000_default_seed1/policy.bin --bag bags/hopper_s6000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 1.642*foot_joint + 0.4097*rootz_vel - 95.4*foot_joint*rootz_vel + 397.4*rootz + 291.3*rootx_vel + 2.78*rootz*foot_joint + 481*rootz*rootx_vel + 7.028*foot_joint*rootx_vel + 11.99*rootz*foot_joint*rootx_vel + 0.7325*rootz*rootz_vel - 184.3*rootz*foot_joint*rootz_vel + 201.1*rootz^2 + 643.4*rootz*rootx_vel^2 + 349.3*thigh_joint*foot_joint*rootz_vel - 337.6*thigh_joint*rootx_vel - 812.6*rootz*thigh_joint*rootx_vel + 303.4*rootz^2*rootx_vel + 275*rootx_vel*rootz_vel^2 + 81.06*foot_joint^2*rootx_vel - 349.8*rootz^2*thigh_joint
reward_parameters: 20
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
  policy_file: hopper_s6000_default_seed1/policy.bin
  pooled:
    episodes: 30
    return_mean: 2464.385579
    return_std: 589.0645032
    mean_x_velocity: 1.742620098
    mean_length: 899.0333333
  std_of_seed_means: 154.2397229
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2593.772595
        return_std: 434.8356278
        mean_x_velocity: 1.757918124
        mean_length: 944.2
        returns: [2825.552263, 2710.463563, 2698.008744, 1293.533691, 2728.405024, 2724.279606, 2709.620923, 2744.736349, 2731.181077, 2771.944712]
        x_velocities: [1.826381476, 1.711293238, 1.698882902, 1.927393004, 1.729230754, 1.72512667, 1.710458445, 1.745575805, 1.732031315, 1.772807627]
        lengths: [1000, 1000, 1000, 442, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2247.609567
        return_std: 692.7147582
        mean_x_velocity: 1.748416756
        mean_length: 817.8
        returns: [2710.899372, 2736.395588, 914.344707, 1195.150561, 2496.054873, 2690.397891, 1540.71264, 2744.308927, 2694.014669, 2753.816437]
        x_velocities: [1.711745369, 1.737253466, 1.569309456, 1.819632939, 1.916832963, 1.691249406, 1.843497541, 1.745151424, 1.694834327, 1.754660668]
        lengths: [1000, 1000, 356, 424, 856, 1000, 542, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2551.774576
        return_std: 548.3480016
        mean_x_velocity: 1.721525415
        mean_length: 935.1
        returns: [2664.776017, 2788.022362, 913.4427781, 2755.883378, 2686.438549, 2710.194921, 2823.391072, 2770.406108, 2669.572188, 2735.618388]
        x_velocities: [1.665639098, 1.788881237, 1.6032678, 1.756698861, 1.687311546, 1.711066113, 1.824250998, 1.77126096, 1.670427069, 1.736450472]
        lengths: [1000, 1000, 351, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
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
return_ratio: 0.8400787259
learned_return_gap: 74253.20572
correlation:
  pearson: 0.9989652736
  pearson_without_learner: 0.9997206166
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 381458.0203, 615]
    - [expert_policy_rollouts, 2415.016147, 435743.9026, 694]
    - [expert_policy_rollouts, 3387.591443, 620144.8812, 1000]
    - [expert_policy_rollouts, 2084.353348, 376392.6866, 609]
    - [expert_policy_rollouts, 3296.192459, 603749.2412, 1000]
    - [expert_policy_rollouts, 2962.441948, 536264.9681, 857]
    - [expert_policy_rollouts, 2101.138328, 379530.6919, 615]
    - [expert_policy_rollouts, 3376.881325, 617992.3294, 1000]
    - [expert_policy_rollouts, 1881.148712, 343319.7751, 558]
    - [expert_policy_rollouts, 1892.253901, 344861.0882, 561]
    - [expert_policy_rollouts, 3342.698954, 610017.6063, 1000]
    - [expert_policy_rollouts, 2858.172387, 518558.1879, 827]
    - [expert_policy_rollouts, 2063.049775, 372918.8366, 603]
    - [expert_policy_rollouts, 2754.524868, 501385.2268, 803]
    - [expert_policy_rollouts, 1902.00548, 346429.0718, 563]
    - [expert_policy_rollouts, 2355.665594, 427151.7937, 690]
    - [expert_policy_rollouts, 3411.334743, 622130.4853, 1000]
    - [expert_policy_rollouts, 3313.238531, 605066.6368, 1000]
    - [expert_policy_rollouts, 3347.450402, 613252.2793, 1000]
    - [expert_policy_rollouts, 2111.066679, 381955.9139, 617]
    - [expert_policy_rollouts, 2801.170187, 509704.7791, 814]
    - [expert_policy_rollouts, 1902.301164, 346599.0294, 564]
    - [expert_policy_rollouts, 2198.966202, 398656.9258, 640]
    - [expert_policy_rollouts, 3354.748848, 615839.487, 1000]
    - [expert_policy_rollouts, 3388.446619, 619639.8995, 1000]
    - [expert_policy_rollouts, 3355.262676, 613198.721, 1000]
    - [expert_policy_rollouts, 2391.464557, 433689.5036, 693]
    - [expert_policy_rollouts, 2804.322816, 510845.9031, 819]
    - [expert_policy_rollouts, 2843.594141, 517213.0473, 830]
    - [expert_policy_rollouts, 1939.166559, 352233.8331, 573]
    - [expert_policy_rollouts, 3377.31092, 615550.0075, 1000]
    - [expert_policy_rollouts, 2817.246567, 513587.975, 824]
    - [expert_policy_rollouts, 2829.605766, 515218.1092, 826]
    - [expert_policy_rollouts, 2195.366114, 398805.6723, 640]
    - [expert_policy_rollouts, 1964.933583, 356966.0037, 578]
    - [expert_policy_rollouts, 1925.718408, 350115.4346, 570]
    - [expert_policy_rollouts, 3336.98401, 608127.3626, 1000]
    - [expert_policy_rollouts, 1969.879389, 357713.0421, 578]
    - [expert_policy_rollouts, 3339.269664, 612706.3668, 1000]
    - [expert_policy_rollouts, 2613.449208, 469547.0918, 744]
    - [expert_policy_rollouts, 2115.782163, 382159.6571, 614]
    - [expert_policy_rollouts, 3026.759532, 554291.6395, 886]
    - [expert_policy_rollouts, 1909.161281, 347871.3998, 564]
    - [expert_policy_rollouts, 3377.520915, 614958.2243, 1000]
    - [expert_policy_rollouts, 3404.78196, 620746.9302, 1000]
    - [expert_policy_rollouts, 1950.96442, 354968.0373, 575]
    - [expert_policy_rollouts, 1898.119469, 346066.444, 562]
    - [expert_policy_rollouts, 1970.540393, 357272.219, 582]
    - [expert_policy_rollouts, 3020.859916, 553554.1989, 884]
    - [expert_policy_rollouts, 3381.750612, 616203.2199, 1000]
    - [non_expert_demos, 559.7367809, 83581.41832, 181]
    - [non_expert_demos, 581.6414898, 89595.07258, 187]
    - [non_expert_demos, 548.6857117, 83537.85298, 176]
    - [non_expert_demos, 561.5721685, 85202.77227, 182]
    - [non_expert_demos, 527.1838473, 80655.29628, 174]
    - [non_expert_demos, 555.0636061, 81640.11884, 185]
    - [non_expert_demos, 541.9808542, 80361.25605, 176]
    - [non_expert_demos, 15.95631912, 5288.035619, 23]
    - [non_expert_demos, 567.6492028, 86179.89321, 181]
    - [non_expert_demos, 549.9171552, 82957.30946, 176]
    - [non_expert_demos, 304.293537, 53216.55157, 146]
    - [non_expert_demos, 550.5526927, 83684.22233, 179]
    - [non_expert_demos, 546.4458328, 82389.23435, 175]
    - [non_expert_demos, 547.8588063, 82335.02981, 176]
    - [non_expert_demos, 545.7848207, 82274.77008, 179]
    - [non_expert_demos, 554.7329174, 84060.91651, 179]
    - [non_expert_demos, 535.0378464, 80138.1536, 177]
    - [non_expert_demos, 527.7239629, 80025.58505, 175]
    - [non_expert_demos, 547.6691839, 80986.39584, 180]
    - [non_expert_demos, 40.40041159, 12502.87124, 54]
    - [learner_rollouts, 2693.458062, 507372.6086, 1000]
    - [learner_rollouts, 943.6105262, 171928.7682, 363]
    - [learner_rollouts, 1121.954322, 202823.3058, 421]
    - [learner_rollouts, 2706.95263, 509274.866, 1000]
    - [learner_rollouts, 2683.199735, 505621.2729, 1000]
    - [learner_rollouts, 2727.580864, 513298.6408, 1000]
    - [learner_rollouts, 2720.2015, 510742.9592, 1000]
    - [learner_rollouts, 2757.241409, 516555.8267, 1000]
    - [learner_rollouts, 899.4633238, 163301.3639, 351]
    - [learner_rollouts, 2716.393414, 510291.3288, 1000]
    - [learner_rollouts, 2683.006735, 506354.4742, 1000]
    - [learner_rollouts, 2784.161761, 520852.6835, 1000]
    - [learner_rollouts, 2761.026879, 518391.7741, 1000]
    - [learner_rollouts, 2732.483481, 509205.0545, 1000]
    - [learner_rollouts, 2702.678386, 504988.3204, 1000]
    - [learner_rollouts, 2744.624988, 513967.43, 1000]
    - [learner_rollouts, 2674.800525, 504884.7544, 1000]
    - [learner_rollouts, 2683.905108, 505506.4736, 1000]
    - [learner_rollouts, 2145.607089, 395464.6978, 786]
    - [learner_rollouts, 2742.781834, 512411.7044, 1000]
    - [learner_rollouts, 2754.440632, 515557.0224, 1000]
    - [learner_rollouts, 2647.408623, 503567.4482, 1000]
    - [learner_rollouts, 2668.076829, 502965.6682, 1000]
    - [learner_rollouts, 2706.195375, 502099.2263, 987]
    - [learner_rollouts, 2744.582657, 512656.8799, 1000]
    - [learner_rollouts, 2734.964316, 507205.4154, 978]
    - [learner_rollouts, 2726.320133, 513098.241, 1000]
    - [learner_rollouts, 2707.760409, 509808.6115, 1000]
    - [learner_rollouts, 2775.301166, 517239.1137, 1000]
    - [learner_rollouts, 1244.899379, 221712.2028, 437]
    - [learner_rollouts, 2705.297677, 508979.627, 1000]
    - [learner_rollouts, 2657.515678, 502615.1786, 1000]
    - [learner_rollouts, 2210.789043, 406102.7844, 791]
    - [learner_rollouts, 1661.195449, 300316.7262, 586]
    - [learner_rollouts, 2726.506736, 510564.8289, 1000]
    - [learner_rollouts, 2774.495465, 517196.8174, 1000]
    - [learner_rollouts, 1125.873857, 202931.0265, 417]
    - [learner_rollouts, 2728.776272, 507652.7962, 1000]
    - [learner_rollouts, 2724.239281, 510692.1732, 1000]
    - [learner_rollouts, 2771.564664, 517116.9025, 1000]
    - [learner_rollouts, 2724.171778, 516972.6727, 1000]
    - [learner_rollouts, 2754.448593, 514705.9589, 1000]
    - [learner_rollouts, 888.8062554, 161897.3186, 347]
    - [learner_rollouts, 2669.189498, 503614.9226, 1000]
    - [learner_rollouts, 2679.404594, 505019.2641, 1000]
    - [learner_rollouts, 905.9071502, 164376.7245, 353]
    - [learner_rollouts, 2745.31811, 513953.1771, 1000]
    - [learner_rollouts, 2757.113658, 516302.3764, 1000]
    - [learner_rollouts, 2662.876871, 502883.1944, 1000]
    - [learner_rollouts, 2958.07841, 545364.7129, 1000]
    - [learner_rollouts, 2753.187231, 514705.3145, 1000]
    - [learner_rollouts, 2732.871051, 512647.2371, 1000]
    - [learner_rollouts, 2831.583993, 527297.8865, 1000]
    - [learner_rollouts, 2675.082911, 504357.1079, 1000]
    - [learner_rollouts, 2678.517013, 502348.3273, 1000]
    - [learner_rollouts, 2678.450959, 504673.5936, 1000]
    - [learner_rollouts, 2737.879691, 511798.9734, 1000]
    - [learner_rollouts, 2686.325398, 505667.938, 1000]
    - [learner_rollouts, 2673.514857, 507924.3184, 1000]
    - [learner_rollouts, 2763.350917, 516913.0909, 1000]
    - [learner_rollouts, 1159.473854, 208336.3117, 419]
    - [learner_rollouts, 941.4229635, 171568.8708, 363]
    - [learner_rollouts, 2204.990843, 410310.882, 805]
    - [learner_rollouts, 2790.229762, 520829.1215, 1000]
    - [learner_rollouts, 2763.836873, 515215.5485, 1000]
    - [learner_rollouts, 2757.527388, 516840.6639, 1000]
    - [learner_rollouts, 2708.880302, 507558.0421, 1000]
    - [learner_rollouts, 1699.743977, 306975.4319, 572]
    - [learner_rollouts, 2713.544882, 510145.4138, 1000]
    - [learner_rollouts, 2769.440649, 516466.0189, 1000]
    - [learner_rollouts, 2798.010671, 522987.4851, 1000]
    - [learner_rollouts, 2708.617419, 505050.9315, 1000]
    - [learner_rollouts, 2777.396487, 520107.187, 1000]
    - [learner_rollouts, 3073.389996, 565696.0108, 1000]
    - [learner_rollouts, 2630.722293, 479427.4008, 863]
    - [learner_rollouts, 1165.214008, 213122.7026, 439]
    - [learner_rollouts, 870.8603703, 159278.1199, 346]
    - [learner_rollouts, 2674.096683, 503417.182, 1000]
    - [learner_rollouts, 2766.202326, 517855.8357, 1000]
    - [learner_rollouts, 2759.073655, 516683.8239, 1000]
wasserstein:
  w1: 0.2942633419
  w2: 0.3174026636
  states_per_set: 1000
  expert_states_available: 86623
  learner_states_available: 26971
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.76 x the demos' distance per episode (rootx_vel 1.74, the demos' 2.39), below 0.80; largest gap rootx_vel 1.09 spreads; demos against demos 0.02"
  largest_gap: 1.09116661
  largest_gap_state: rootx_vel
  mean_gap: 0.3251787013
  demos_against_demos_gap: 0.01897516622
  gap_limit: 2
  episode_length: 899.0333333
  demo_episode_length: 866.23
  length_ratio: 1.03786908
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.38580408
  speed: 1.740811115
  progress_ratio: 0.7572851628
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootx_vel, 1.09116661, 1.740811115, 2.38580408, 0.5911040151]
    - [thigh_joint, 0.946775449, -0.3176341017, -0.4700641785, 0.1609991861]
    - [leg_joint, 0.3485422862, -0.0731791511, -0.0482626668, 0.07425967665]
    - [rooty, 0.2802053063, -0.008863290306, -0.009242248981, 0.04063015152]
    - [leg_joint_vel, 0.1928691961, -0.02809882012, -0.02224203349, 1.668142059]
    - [foot_joint_vel, 0.1696939381, -0.07884677642, 0.1023805795, 5.888049296]
    - [rootz, 0.1392967455, 1.352594471, 1.343484257, 0.1554953627]
    - [rooty_vel, 0.1349805984, -0.001280752121, 0.001017886395, 0.7205508695]
    - [foot_joint, 0.1333805386, 0.07256503952, 0.1352502985, 0.5762388584]
    - [rootz_vel, 0.07603437775, -0.002472045331, -0.02115899795, 1.468993206]
    - [thigh_joint_vel, 0.06402066819, -0.0705341061, -0.1344188237, 1.640199688]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.16 x the demos' distance per episode (rootx_vel 1.97, the demos' 2.39), below 0.80; its episodes last 163 steps, the demos' 866 (below 0.80 of them); largest gap leg_joint 3.13 spreads, beyond 2.00: it moves otherwise than the demos; next rootz 1.54, rootx_vel 1.01; demos against demos 0.02"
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
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.38580408
  speed: 1.970831534
  progress_ratio: 0.1554899444
  min_progress_ratio: 0.8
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
  summary: does what the demos do (its base covers 0.84 x the demos' distance per episode (rootx_vel 2.42, the demos' 2.39); episodes 721 steps, the demos' 866; largest gap thigh_joint 0.16 spreads)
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
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.38580408
  speed: 2.415180731
  progress_ratio: 0.8428248963
  min_progress_ratio: 0.8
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
wall_s: 11.48818031
evaluated_run:
  directory: hopper_s6000_default_seed1
  state: done
  completed_iterations: 75

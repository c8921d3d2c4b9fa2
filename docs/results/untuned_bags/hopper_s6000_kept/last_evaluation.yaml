# treward evaluate --reward hopper_s6000_kept/reward_iter_075.yaml --policy hopper_s6000_kept/policy_last.bin --bag bags/hopper_s6000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 2.415*foot_joint + 1.019*rootz_vel - 76.74*foot_joint*rootz_vel + 356.5*rootz + 226.2*rootx_vel + 4.279*rootz*foot_joint + 375.5*rootz*rootx_vel + 8.562*foot_joint*rootx_vel + 14.9*rootz*foot_joint*rootx_vel + 1.727*rootz*rootz_vel - 147.5*rootz*foot_joint*rootz_vel + 175*rootz^2 + 167.1*thigh_joint^2 - 154*thigh_joint^3 + 76.03*rootx_vel*foot_joint_vel^2 - 255.6*thigh_joint*rootx_vel + 62.32*thigh_joint*leg_joint + 59.08*leg_joint*rootx_vel - 244.1*rootz*thigh_joint + 278.5*rootz*rootx_vel^2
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
  policy_file: hopper_s6000_kept/policy_last.bin
  pooled:
    episodes: 30
    return_mean: 199.3197188
    return_std: 55.42777568
    mean_x_velocity: 1.167080916
    mean_length: 90.5
  std_of_seed_means: 7.874442952
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 194.3601537
        return_std: 61.91557078
        mean_x_velocity: 1.132099753
        mean_length: 89.3
        returns: [157.980152, 315.6401309, 157.3840821, 160.3057566, 155.5115394, 312.8117957, 210.212778, 158.2371594, 158.328549, 157.1895934]
        x_velocities: [0.9762428776, 1.631761659, 0.9687807727, 0.9805744994, 0.9452911537, 1.630104533, 1.261925708, 0.9793934201, 0.9806087312, 0.9663141782]
        lengths: [80, 120, 80, 81, 80, 119, 93, 80, 80, 80]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 210.4344485
        return_std: 56.1673035
        mean_x_velocity: 1.22074935
        mean_length: 93.3
        returns: [158.380555, 163.1836192, 202.0485832, 197.1281862, 302.0363763, 197.291377, 157.8822253, 249.704361, 315.5863089, 161.1028932]
        x_velocities: [0.9812687273, 1.016143562, 1.197429734, 1.191520611, 1.605192357, 1.193337409, 0.9749686313, 1.42585861, 1.631294714, 0.9904791406]
        lengths: [80, 81, 92, 90, 116, 90, 80, 103, 120, 81]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 193.1645541
        return_std: 45.19281476
        mean_x_velocity: 1.148393645
        mean_length: 88.9
        returns: [157.2090712, 196.9518103, 158.9773832, 196.3157688, 160.0618061, 301.7066362, 160.7789168, 158.5696451, 194.8786245, 246.195879]
        x_velocities: [0.9665523256, 1.189580458, 0.9886673058, 1.18255458, 0.9776007436, 1.602368213, 0.9863862305, 0.9836414034, 1.191272353, 1.415312836]
        lengths: [80, 90, 80, 90, 81, 116, 81, 80, 89, 102]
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
return_ratio: 0.06794564
learned_return_gap: 376760.393
correlation:
  pearson: 0.9996744965
  pearson_without_learner: 0.9997448128
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 290742.6635, 615]
    - [expert_policy_rollouts, 2415.016147, 331038.0412, 694]
    - [expert_policy_rollouts, 3387.591443, 470388.6456, 1000]
    - [expert_policy_rollouts, 2084.353348, 287187.9257, 609]
    - [expert_policy_rollouts, 3296.192459, 460741.6661, 1000]
    - [expert_policy_rollouts, 2962.441948, 407690.0845, 857]
    - [expert_policy_rollouts, 2101.138328, 289449.5328, 615]
    - [expert_policy_rollouts, 3376.881325, 469020.0937, 1000]
    - [expert_policy_rollouts, 1881.148712, 262113.9276, 558]
    - [expert_policy_rollouts, 1892.253901, 263424.4422, 561]
    - [expert_policy_rollouts, 3342.698954, 464358.1444, 1000]
    - [expert_policy_rollouts, 2858.172387, 393857.1762, 827]
    - [expert_policy_rollouts, 2063.049775, 284588.9919, 603]
    - [expert_policy_rollouts, 2754.524868, 381326.2546, 803]
    - [expert_policy_rollouts, 1902.00548, 264278.8242, 563]
    - [expert_policy_rollouts, 2355.665594, 325741.2643, 690]
    - [expert_policy_rollouts, 3411.334743, 473268.238, 1000]
    - [expert_policy_rollouts, 3313.238531, 461375.5195, 1000]
    - [expert_policy_rollouts, 3347.450402, 466416.5553, 1000]
    - [expert_policy_rollouts, 2111.066679, 291153.3442, 617]
    - [expert_policy_rollouts, 2801.170187, 387097.3143, 814]
    - [expert_policy_rollouts, 1902.301164, 264695.4898, 564]
    - [expert_policy_rollouts, 2198.966202, 303670.1197, 640]
    - [expert_policy_rollouts, 3354.748848, 468263.834, 1000]
    - [expert_policy_rollouts, 3388.446619, 470145.3558, 1000]
    - [expert_policy_rollouts, 3355.262676, 466343.7026, 1000]
    - [expert_policy_rollouts, 2391.464557, 329861.1734, 693]
    - [expert_policy_rollouts, 2804.322816, 388253.3839, 819]
    - [expert_policy_rollouts, 2843.594141, 392869.6795, 830]
    - [expert_policy_rollouts, 1939.166559, 268786.5751, 573]
    - [expert_policy_rollouts, 3377.31092, 467494.4095, 1000]
    - [expert_policy_rollouts, 2817.246567, 390371.5257, 824]
    - [expert_policy_rollouts, 2829.605766, 391442.1662, 826]
    - [expert_policy_rollouts, 2195.366114, 303714.0688, 640]
    - [expert_policy_rollouts, 1964.933583, 271947.771, 578]
    - [expert_policy_rollouts, 1925.718408, 267082.6539, 570]
    - [expert_policy_rollouts, 3336.98401, 463145.6478, 1000]
    - [expert_policy_rollouts, 1969.879389, 272354.4547, 578]
    - [expert_policy_rollouts, 3339.269664, 466377.1388, 1000]
    - [expert_policy_rollouts, 2613.449208, 357041.234, 744]
    - [expert_policy_rollouts, 2115.782163, 290819.4993, 614]
    - [expert_policy_rollouts, 3026.759532, 421318.5971, 886]
    - [expert_policy_rollouts, 1909.161281, 265211.824, 564]
    - [expert_policy_rollouts, 3377.520915, 467106.2373, 1000]
    - [expert_policy_rollouts, 3404.78196, 470568.7624, 1000]
    - [expert_policy_rollouts, 1950.96442, 270444.185, 575]
    - [expert_policy_rollouts, 1898.119469, 264082.7592, 562]
    - [expert_policy_rollouts, 1970.540393, 272409.9442, 582]
    - [expert_policy_rollouts, 3020.859916, 420896.7716, 884]
    - [expert_policy_rollouts, 3381.750612, 467885.5456, 1000]
    - [non_expert_demos, 559.7367809, 66529.10118, 181]
    - [non_expert_demos, 581.6414898, 71150.11305, 187]
    - [non_expert_demos, 548.6857117, 66208.31104, 176]
    - [non_expert_demos, 561.5721685, 67727.37791, 182]
    - [non_expert_demos, 527.1838473, 63974.53262, 174]
    - [non_expert_demos, 555.0636061, 65263.34811, 185]
    - [non_expert_demos, 541.9808542, 63847.95625, 176]
    - [non_expert_demos, 15.95631912, 4828.360554, 23]
    - [non_expert_demos, 567.6492028, 68202.32076, 181]
    - [non_expert_demos, 549.9171552, 65810.22454, 176]
    - [non_expert_demos, 304.293537, 44889.7161, 146]
    - [non_expert_demos, 550.5526927, 66393.03124, 179]
    - [non_expert_demos, 546.4458328, 65134.88001, 175]
    - [non_expert_demos, 547.8588063, 65344.83205, 176]
    - [non_expert_demos, 545.7848207, 65817.15536, 179]
    - [non_expert_demos, 554.7329174, 66607.30099, 179]
    - [non_expert_demos, 535.0378464, 64197.6296, 177]
    - [non_expert_demos, 527.7239629, 63497.06078, 175]
    - [non_expert_demos, 547.6691839, 64442.04213, 180]
    - [non_expert_demos, 40.40041159, 11362.36187, 54]
    - [learner_rollouts, 172.8331373, 26822.1019, 84]
    - [learner_rollouts, 201.6206344, 30420.71578, 92]
    - [learner_rollouts, 157.9004521, 25299.64844, 80]
    - [learner_rollouts, 158.9062888, 25315.6755, 80]
    - [learner_rollouts, 158.4648403, 25242.35678, 80]
    - [learner_rollouts, 160.8355854, 25685.71518, 81]
    - [learner_rollouts, 158.2793889, 25331.98746, 80]
    - [learner_rollouts, 200.3567124, 30116.45055, 91]
    - [learner_rollouts, 157.2658895, 25295.64183, 80]
    - [learner_rollouts, 157.6733063, 25221.1882, 80]
    - [learner_rollouts, 196.4724213, 29684.35119, 90]
    - [learner_rollouts, 302.8631057, 40918.29998, 116]
    - [learner_rollouts, 319.8202003, 42930.62063, 121]
    - [learner_rollouts, 160.8136845, 25690.43858, 81]
    - [learner_rollouts, 198.9343188, 29997.61205, 91]
    - [learner_rollouts, 262.5616578, 36435.14, 106]
    - [learner_rollouts, 204.6678306, 30794.39136, 93]
    - [learner_rollouts, 158.5667898, 25333.77885, 80]
    - [learner_rollouts, 160.5106048, 25636.43303, 81]
    - [learner_rollouts, 160.5334702, 25529.48802, 81]
    - [learner_rollouts, 267.0443445, 37035.66881, 107]
    - [learner_rollouts, 161.3242171, 25725.6794, 81]
    - [learner_rollouts, 162.003459, 25714.52967, 81]
    - [learner_rollouts, 265.2896749, 36713.12471, 107]
    - [learner_rollouts, 160.8924893, 25703.83901, 81]
    - [learner_rollouts, 157.4061684, 25208.25693, 80]
    - [learner_rollouts, 275.2444766, 37821.57799, 109]
    - [learner_rollouts, 196.6647551, 29699.54876, 90]
    - [learner_rollouts, 161.4622652, 25604.07991, 81]
    - [learner_rollouts, 159.3662142, 25608.57965, 81]
    - [learner_rollouts, 196.3958458, 29625.19323, 90]
    - [learner_rollouts, 158.034497, 25382.85785, 80]
    - [learner_rollouts, 156.2156887, 25177.33897, 80]
    - [learner_rollouts, 159.6799552, 25373.18249, 80]
    - [learner_rollouts, 202.1122157, 30396.18224, 92]
    - [learner_rollouts, 164.5232723, 26026.24573, 82]
    - [learner_rollouts, 201.5969609, 30359.17686, 92]
    - [learner_rollouts, 197.6194243, 29690.54929, 90]
    - [learner_rollouts, 199.9011566, 30038.98042, 91]
    - [learner_rollouts, 160.6014381, 25686.73566, 81]
    - [learner_rollouts, 168.6165885, 26484.13079, 83]
    - [learner_rollouts, 160.8521505, 25664.19072, 81]
    - [learner_rollouts, 197.2253353, 29719.22398, 90]
    - [learner_rollouts, 199.3315705, 30002.23303, 91]
    - [learner_rollouts, 200.0740933, 30101.87521, 91]
    - [learner_rollouts, 160.3939962, 25717.27683, 81]
    - [learner_rollouts, 273.1694152, 37654.33494, 108]
    - [learner_rollouts, 220.3028276, 31850.41471, 95]
    - [learner_rollouts, 197.2980007, 29733.88552, 90]
    - [learner_rollouts, 292.7507652, 39747.80183, 114]
    - [learner_rollouts, 196.6290703, 29685.76824, 90]
    - [learner_rollouts, 158.8811972, 25268.83541, 80]
    - [learner_rollouts, 160.5930569, 25640.94544, 81]
    - [learner_rollouts, 158.7168113, 25234.12337, 80]
    - [learner_rollouts, 158.7474603, 25339.66443, 80]
    - [learner_rollouts, 158.008088, 25332.00352, 80]
    - [learner_rollouts, 165.8883005, 26169.73723, 82]
    - [learner_rollouts, 286.8141796, 39172.07631, 112]
    - [learner_rollouts, 196.9318724, 29718.89265, 90]
    - [learner_rollouts, 170.3026413, 26565.10512, 83]
    - [learner_rollouts, 158.6632533, 25372.93656, 80]
    - [learner_rollouts, 263.9374672, 36650.80588, 106]
    - [learner_rollouts, 194.8093803, 29331.73161, 89]
    - [learner_rollouts, 160.5976105, 25696.76023, 81]
    - [learner_rollouts, 157.3297254, 25330.19385, 80]
    - [learner_rollouts, 279.8079359, 38313.12336, 110]
    - [learner_rollouts, 157.7209573, 25218.36807, 80]
    - [learner_rollouts, 160.9964321, 25616.41106, 81]
    - [learner_rollouts, 158.7598487, 25549.74942, 81]
    - [learner_rollouts, 158.5742901, 25293.46738, 80]
    - [learner_rollouts, 161.1394604, 25583.93157, 81]
    - [learner_rollouts, 158.6049865, 25302.7262, 80]
    - [learner_rollouts, 205.0489842, 30839.58505, 93]
    - [learner_rollouts, 157.8468672, 25231.58618, 80]
    - [learner_rollouts, 202.3783434, 30449.34054, 92]
    - [learner_rollouts, 201.7814819, 30386.96734, 92]
    - [learner_rollouts, 161.4019016, 25737.17998, 81]
    - [learner_rollouts, 157.899012, 25347.96113, 80]
    - [learner_rollouts, 156.9791256, 25281.89165, 80]
    - [learner_rollouts, 155.8284682, 25202.93479, 80]
wasserstein:
  w1: 0.5613020847
  w2: 0.5725976752
  states_per_set: 1000
  expert_states_available: 86623
  learner_states_available: 2715
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.05 x the demos' distance per episode (rootx_vel 1.19, the demos' 2.39), below 0.80; its episodes last 90 steps, the demos' 866 (below 0.80 of them); largest gap rootx_vel 2.02 spreads, beyond 2.00: it moves otherwise than the demos; next thigh_joint 1.53, rootz 1.21; demos against demos 0.02"
  largest_gap: 2.018988582
  largest_gap_state: rootx_vel
  mean_gap: 0.7896111356
  demos_against_demos_gap: 0.01897516622
  gap_limit: 2
  episode_length: 90.5
  demo_episode_length: 866.23
  length_ratio: 0.1044757166
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.38580408
  speed: 1.192373749
  progress_ratio: 0.05221472415
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootx_vel, 2.018988582, 1.192373749, 2.38580408, 0.5911040151]
    - [thigh_joint, 1.532122912, -0.4935158968, -0.4700641785, 0.1609991861]
    - [rootz, 1.213745907, 1.154752397, 1.343484257, 0.1554953627]
    - [rooty, 1.137608912, 0.0369789735, -0.009242248981, 0.04063015152]
    - [thigh_joint_vel, 0.8670133665, -1.556493877, -0.1344188237, 1.640199688]
    - [rooty_vel, 0.7385765051, 0.1212255567, 0.001017886395, 0.7205508695]
    - [rootz_vel, 0.503106971, -0.7595136896, -0.02115899795, 1.468993206]
    - [leg_joint_vel, 0.2918323519, -0.2604348357, -0.02224203349, 1.668142059]
    - [foot_joint_vel, 0.1723803975, 0.6052011296, 0.1023805795, 5.888049296]
    - [foot_joint, 0.1255342117, 0.08011247054, 0.1352502985, 0.5762388584]
    - [leg_joint, 0.08481237331, -0.0490497183, -0.0482626668, 0.07425967665]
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
wall_s: 13.3142593

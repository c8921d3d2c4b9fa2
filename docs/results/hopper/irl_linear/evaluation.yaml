# treward evaluate --reward /work/main/runs/results_hopper/irl_linear/reward.yaml --policy /work/main/runs/results_hopper/irl_linear/policy.bin --bag /work/main/runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
reward_expression: 4.098*rootz + 0.5187*rooty + 2.287*thigh_joint + 2.947*leg_joint - 0.6717*foot_joint + 2.107*rootx_vel + 0.4203*rootz_vel + 0.4457*rooty_vel - 0.2774*thigh_joint_vel + 0.589*leg_joint_vel - 0.7725*foot_joint_vel
reward_parameters: 11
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
  policy_file: /work/main/runs/results_hopper/irl_linear/policy.bin
  pooled:
    episodes: 30
    return_mean: 38.88791457
    return_std: 1.049371464
    mean_x_velocity: 0.7542047652
    mean_length: 22.2
  std_of_seed_means: 0.2618064493
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 39.08059843
        return_std: 0.8782225133
        mean_x_velocity: 0.7549078666
        mean_length: 22.3
        returns: [38.62706506, 38.34886642, 38.48936301, 40.14080645, 40.59356675, 38.35555872, 38.43493078, 38.67453833, 38.67030946, 40.47097929]
        x_velocities: [0.7582653304, 0.7456012396, 0.7520055924, 0.7476961894, 0.7673817368, 0.7459123029, 0.7495161926, 0.760419528, 0.7602243874, 0.7620561665]
        lengths: [22, 22, 22, 23, 23, 22, 22, 22, 22, 23]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 38.51776866
        return_std: 1.026157442
        mean_x_velocity: 0.7534238721
        mean_length: 22
        returns: [38.62409716, 36.86717364, 40.29775529, 37.11124101, 38.85214981, 38.61225729, 40.02153154, 38.27247869, 38.0698491, 38.44915304]
        x_velocities: [0.7581223506, 0.7580967875, 0.7545135427, 0.7697364607, 0.7684737877, 0.7575653203, 0.7425038529, 0.7421395326, 0.7329099176, 0.7501771681]
        lengths: [22, 21, 23, 21, 22, 22, 23, 22, 22, 22]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 39.06537663
        return_std: 1.128556457
        mean_x_velocity: 0.754282557
        mean_length: 22.3
        returns: [38.62697822, 36.83769175, 38.56045483, 38.30701146, 40.42390851, 40.01870601, 40.56058312, 38.60787735, 38.52338781, 40.18716727]
        x_velocities: [0.7582513792, 0.7566971128, 0.7552274448, 0.7437105831, 0.7600052505, 0.7423710564, 0.7659515287, 0.7573836723, 0.7535245414, 0.7497030011]
        lengths: [22, 21, 22, 22, 23, 23, 23, 22, 22, 23]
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
return_ratio: 0.0134268538
correlation:
  pearson: 0.3604832655
  pearson_without_learner: 0.9801020259
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, -647.554191, 615]
    - [expert_policy_rollouts, 2415.016147, -520.9773778, 694]
    - [expert_policy_rollouts, 3387.591443, 1020.083801, 1000]
    - [expert_policy_rollouts, 2084.353348, -622.0781475, 609]
    - [expert_policy_rollouts, 3296.192459, 674.6596832, 1000]
    - [expert_policy_rollouts, 2962.441948, -481.8026105, 857]
    - [expert_policy_rollouts, 2101.138328, -706.7822318, 615]
    - [expert_policy_rollouts, 3376.881325, 904.2768302, 1000]
    - [expert_policy_rollouts, 1881.148712, -637.5530651, 558]
    - [expert_policy_rollouts, 1892.253901, -612.9509574, 561]
    - [expert_policy_rollouts, 3342.698954, 599.9156437, 1000]
    - [expert_policy_rollouts, 2858.172387, -143.0887973, 827]
    - [expert_policy_rollouts, 2063.049775, -529.1580572, 603]
    - [expert_policy_rollouts, 2754.524868, -357.7004077, 803]
    - [expert_policy_rollouts, 1902.00548, -353.6035567, 563]
    - [expert_policy_rollouts, 2355.665594, -570.474271, 690]
    - [expert_policy_rollouts, 3411.334743, 391.2287238, 1000]
    - [expert_policy_rollouts, 3313.238531, 624.5964151, 1000]
    - [expert_policy_rollouts, 3347.450402, 772.8830858, 1000]
    - [expert_policy_rollouts, 2111.066679, -592.9839073, 617]
    - [expert_policy_rollouts, 2801.170187, -89.53879348, 814]
    - [expert_policy_rollouts, 1902.301164, -378.5629051, 564]
    - [expert_policy_rollouts, 2198.966202, -199.0985216, 640]
    - [expert_policy_rollouts, 3354.748848, 797.1091246, 1000]
    - [expert_policy_rollouts, 3388.446619, 762.4822295, 1000]
    - [expert_policy_rollouts, 3355.262676, 523.1630505, 1000]
    - [expert_policy_rollouts, 2391.464557, -338.7695659, 693]
    - [expert_policy_rollouts, 2804.322816, 149.1743577, 819]
    - [expert_policy_rollouts, 2843.594141, 152.7943028, 830]
    - [expert_policy_rollouts, 1939.166559, -291.1826162, 573]
    - [expert_policy_rollouts, 3377.31092, 648.2931716, 1000]
    - [expert_policy_rollouts, 2817.246567, 248.7651928, 824]
    - [expert_policy_rollouts, 2829.605766, 267.2238656, 826]
    - [expert_policy_rollouts, 2195.366114, -201.8977603, 640]
    - [expert_policy_rollouts, 1964.933583, -145.4472787, 578]
    - [expert_policy_rollouts, 1925.718408, -308.9394566, 570]
    - [expert_policy_rollouts, 3336.98401, 467.8693043, 1000]
    - [expert_policy_rollouts, 1969.879389, -165.7941595, 578]
    - [expert_policy_rollouts, 3339.269664, 797.1032467, 1000]
    - [expert_policy_rollouts, 2613.449208, -641.7107993, 744]
    - [expert_policy_rollouts, 2115.782163, -739.6248372, 614]
    - [expert_policy_rollouts, 3026.759532, 312.2179629, 886]
    - [expert_policy_rollouts, 1909.161281, -296.0174686, 564]
    - [expert_policy_rollouts, 3377.520915, 599.2195958, 1000]
    - [expert_policy_rollouts, 3404.78196, 654.1497085, 1000]
    - [expert_policy_rollouts, 1950.96442, -170.0311354, 575]
    - [expert_policy_rollouts, 1898.119469, -365.1511118, 562]
    - [expert_policy_rollouts, 1970.540393, -291.9449386, 582]
    - [expert_policy_rollouts, 3020.859916, -44.58507981, 884]
    - [expert_policy_rollouts, 3381.750612, 714.5415755, 1000]
    - [non_expert_policy_rollouts, 540.9842744, -2753.822717, 174]
    - [non_expert_policy_rollouts, 545.5255818, -2826.7376, 176]
    - [non_expert_policy_rollouts, 541.1590557, -2752.392515, 174]
    - [non_expert_policy_rollouts, 543.0863819, -2774.042783, 174]
    - [non_expert_policy_rollouts, 541.8253137, -2713.478517, 174]
    - [non_expert_policy_rollouts, 546.4280025, -2757.523104, 176]
    - [non_expert_policy_rollouts, 542.4153959, -2693.820641, 174]
    - [non_expert_policy_rollouts, 566.6236106, -2777.043059, 182]
    - [non_expert_policy_rollouts, 544.4183423, -2765.367106, 175]
    - [non_expert_policy_rollouts, 545.4462927, -2812.321905, 176]
    - [non_expert_policy_rollouts, 546.3284502, -2876.538512, 178]
    - [non_expert_policy_rollouts, 548.9950349, -2798.313885, 178]
    - [non_expert_policy_rollouts, 542.7284825, -2755.354658, 174]
    - [non_expert_policy_rollouts, 539.9765712, -2791.818276, 174]
    - [non_expert_policy_rollouts, 542.821074, -2771.637226, 175]
    - [non_expert_policy_rollouts, 546.5391838, -2772.455179, 176]
    - [non_expert_policy_rollouts, 542.6164225, -2746.586481, 176]
    - [non_expert_policy_rollouts, 548.6345585, -2803.495068, 177]
    - [non_expert_policy_rollouts, 540.2408069, -2746.051858, 174]
    - [non_expert_policy_rollouts, 544.1410666, -2766.063032, 175]
    - [non_expert_policy_rollouts, 539.5196453, -2754.611364, 173]
    - [non_expert_policy_rollouts, 537.172122, -2729.505269, 173]
    - [non_expert_policy_rollouts, 540.173977, -2758.870715, 174]
    - [non_expert_policy_rollouts, 536.7135174, -2718.335854, 173]
    - [non_expert_policy_rollouts, 541.5321629, -2707.353826, 174]
    - [non_expert_policy_rollouts, 541.9099782, -2791.992732, 175]
    - [non_expert_policy_rollouts, 546.7835393, -2731.493948, 176]
    - [non_expert_policy_rollouts, 545.5761153, -2734.651653, 175]
    - [non_expert_policy_rollouts, 567.154999, -2799.800177, 182]
    - [non_expert_policy_rollouts, 541.3154225, -2746.246935, 174]
    - [non_expert_policy_rollouts, 540.7336754, -2766.403982, 174]
    - [non_expert_policy_rollouts, 537.6635674, -2783.623075, 173]
    - [non_expert_policy_rollouts, 556.2994601, -2679.110398, 178]
    - [non_expert_policy_rollouts, 545.2089226, -2750.43656, 176]
    - [non_expert_policy_rollouts, 545.3301343, -2793.170128, 176]
    - [non_expert_policy_rollouts, 535.8658241, -2808.297929, 173]
    - [non_expert_policy_rollouts, 543.4341056, -2766.606429, 175]
    - [non_expert_policy_rollouts, 543.5913134, -2794.68353, 175]
    - [non_expert_policy_rollouts, 548.4210051, -2743.317905, 177]
    - [non_expert_policy_rollouts, 543.928883, -2763.249264, 175]
    - [non_expert_policy_rollouts, 543.4709484, -2769.071331, 175]
    - [non_expert_policy_rollouts, 541.546891, -2786.895793, 175]
    - [non_expert_policy_rollouts, 537.6922492, -2769.22063, 173]
    - [non_expert_policy_rollouts, 541.944941, -2717.6429, 174]
    - [non_expert_policy_rollouts, 555.7256498, -2964.460085, 181]
    - [non_expert_policy_rollouts, 541.4158308, -2716.756386, 174]
    - [non_expert_policy_rollouts, 541.323877, -2747.653186, 174]
    - [non_expert_policy_rollouts, 557.9607629, -2665.325386, 179]
    - [non_expert_policy_rollouts, 546.5680869, -2899.044329, 178]
    - [non_expert_policy_rollouts, 542.4999961, -2743.61969, 175]
    - [learner_rollouts, 38.745846, 36.57324187, 22]
    - [learner_rollouts, 40.33299796, 42.32657171, 23]
    - [learner_rollouts, 40.59819763, 40.25969116, 23]
    - [learner_rollouts, 38.64139205, 36.59916873, 22]
    - [learner_rollouts, 38.45790553, 35.59159965, 22]
    - [learner_rollouts, 39.99731683, 40.87457313, 23]
    - [learner_rollouts, 40.35965049, 40.13989656, 23]
    - [learner_rollouts, 38.5997782, 38.82010106, 22]
    - [learner_rollouts, 39.93878868, 38.87858219, 23]
    - [learner_rollouts, 38.29642145, 34.24110626, 22]
    - [learner_rollouts, 38.56938933, 36.7393987, 22]
    - [learner_rollouts, 38.40484888, 36.84065148, 22]
    - [learner_rollouts, 38.46935341, 37.80524652, 22]
    - [learner_rollouts, 40.30297461, 39.18193252, 23]
    - [learner_rollouts, 38.41110695, 34.08268484, 22]
    - [learner_rollouts, 38.36005349, 35.38785682, 22]
    - [learner_rollouts, 40.2975815, 39.93552844, 23]
    - [learner_rollouts, 38.56512796, 35.56988345, 22]
    - [learner_rollouts, 40.17250857, 39.12494409, 23]
    - [learner_rollouts, 40.46010011, 42.4266905, 23]
    - [learner_rollouts, 38.20255848, 36.4980517, 22]
    - [learner_rollouts, 38.36495704, 32.83422561, 22]
    - [learner_rollouts, 38.51729435, 35.36437229, 22]
    - [learner_rollouts, 40.21536686, 41.50935693, 23]
    - [learner_rollouts, 40.21753993, 38.79932745, 23]
    - [learner_rollouts, 40.44192688, 40.39014765, 23]
    - [learner_rollouts, 38.56733111, 36.83447127, 22]
    - [learner_rollouts, 38.46108158, 35.61835108, 22]
    - [learner_rollouts, 40.00291041, 39.4353157, 23]
    - [learner_rollouts, 38.90855671, 37.76151447, 22]
    - [learner_rollouts, 38.55679875, 36.08954348, 22]
    - [learner_rollouts, 38.69049884, 34.08556321, 22]
    - [learner_rollouts, 38.41896994, 33.72923322, 22]
    - [learner_rollouts, 39.00322706, 38.65582577, 22]
    - [learner_rollouts, 38.51709091, 34.0711985, 22]
    - [learner_rollouts, 39.93204513, 38.21174299, 23]
    - [learner_rollouts, 38.40011865, 33.94001329, 22]
    - [learner_rollouts, 37.17616827, 34.41500523, 21]
    - [learner_rollouts, 36.7518034, 30.40451161, 21]
    - [learner_rollouts, 40.22909141, 39.504622, 23]
    - [learner_rollouts, 39.91939065, 39.81461731, 23]
    - [learner_rollouts, 40.2180931, 39.56577774, 23]
    - [learner_rollouts, 38.72485855, 38.1407533, 22]
    - [learner_rollouts, 38.64891839, 36.10503622, 22]
    - [learner_rollouts, 38.95588355, 38.26405917, 22]
    - [learner_rollouts, 39.96510899, 37.82620371, 23]
    - [learner_rollouts, 38.34157535, 37.36196682, 22]
    - [learner_rollouts, 38.24977276, 35.02914074, 22]
    - [learner_rollouts, 36.91051351, 31.74090236, 21]
    - [learner_rollouts, 38.23846744, 35.03110989, 22]
wasserstein:
  w1: 5.859792253
  w2: 5.98803863
  states_per_set: 666
  expert_states_available: 85420
  learner_states_available: 666
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 5.903887903

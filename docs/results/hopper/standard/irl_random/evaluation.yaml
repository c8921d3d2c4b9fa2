# treward evaluate --reward /work/main/runs/results_hopper_standard/irl_random/reward.yaml --policy /work/main/runs/results_hopper_standard/irl_random/policy.bin --bag runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
reward_expression: -2.076*rooty_vel - 3.099*rootz*rooty_vel + 21.32*rootz*foot_joint*rootx_vel + 42.9*rootz*rooty_vel*foot_joint_vel - 113.7*rooty*leg_joint*leg_joint_vel + 546*thigh_joint*foot_joint*rootz_vel - 739.7*thigh_joint*rootz_vel^2 - 70.88*thigh_joint*rootz_vel*rooty_vel + 9.274*thigh_joint*rootz_vel*thigh_joint_vel + 274*foot_joint^2*rootx_vel + 249.9*rootx_vel*rooty_vel^2 - 154.2*thigh_joint_vel^2*foot_joint_vel
reward_parameters: 12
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
  policy_file: /work/main/runs/results_hopper_standard/irl_random/policy.bin
  pooled:
    episodes: 30
    return_mean: 396.2928049
    return_std: 13.70514243
    mean_x_velocity: 1.778517917
    mean_length: 142.6666667
  std_of_seed_means: 2.565009967
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 398.802871
        return_std: 5.442896569
        mean_x_velocity: 1.776528443
        mean_length: 143.7
        returns: [393.3746031, 403.7015417, 399.3458821, 404.8071441, 401.7139995, 404.1071095, 399.87152, 389.9340306, 389.6981807, 401.4746988]
        x_velocities: [1.771614819, 1.785474482, 1.774578318, 1.793132637, 1.771788131, 1.788274651, 1.778220973, 1.766861233, 1.765191747, 1.770147436]
        lengths: [142, 145, 144, 145, 145, 145, 144, 141, 141, 145]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 392.7698233
        return_std: 21.16151872
        mean_x_velocity: 1.777568712
        mean_length: 141.4
        returns: [399.6230643, 381.3694036, 406.7808707, 333.8500961, 388.0150254, 400.6706001, 406.0130736, 402.8530458, 406.1476099, 402.375444]
        x_velocities: [1.776493244, 1.764935099, 1.806752191, 1.672207178, 1.772925541, 1.783768135, 1.801455286, 1.798961457, 1.821852496, 1.776336496]
        lengths: [144, 138, 145, 125, 140, 144, 145, 144, 144, 145]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 397.3057202
        return_std: 8.143706838
        mean_x_velocity: 1.781456596
        mean_length: 142.9
        returns: [393.5122702, 376.5770733, 399.8526298, 404.7788977, 399.442122, 405.1587346, 395.532363, 392.4303181, 402.0614346, 403.7113588]
        x_velocities: [1.772572368, 1.750128278, 1.7781043, 1.792906845, 1.775247231, 1.814978038, 1.767312434, 1.76496043, 1.793436603, 1.804919429]
        lengths: [142, 137, 144, 145, 144, 144, 143, 142, 144, 144]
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
return_ratio: 0.1368282566
correlation:
  pearson: 0.9831357972
  pearson_without_learner: 0.9994093855
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 17404.72343, 615]
    - [expert_policy_rollouts, 2415.016147, 20882.05437, 694]
    - [expert_policy_rollouts, 3387.591443, 28239.14509, 1000]
    - [expert_policy_rollouts, 2084.353348, 16813.84063, 609]
    - [expert_policy_rollouts, 3296.192459, 26663.30194, 1000]
    - [expert_policy_rollouts, 2962.441948, 24288.12248, 857]
    - [expert_policy_rollouts, 2101.138328, 17284.68667, 615]
    - [expert_policy_rollouts, 3376.881325, 27983.75019, 1000]
    - [expert_policy_rollouts, 1881.148712, 15961.80006, 558]
    - [expert_policy_rollouts, 1892.253901, 16060.78169, 561]
    - [expert_policy_rollouts, 3342.698954, 27376.4307, 1000]
    - [expert_policy_rollouts, 2858.172387, 23328.74943, 827]
    - [expert_policy_rollouts, 2063.049775, 16637.37275, 603]
    - [expert_policy_rollouts, 2754.524868, 23197.42342, 803]
    - [expert_policy_rollouts, 1902.00548, 15820.03605, 563]
    - [expert_policy_rollouts, 2355.665594, 19478.0433, 690]
    - [expert_policy_rollouts, 3411.334743, 27513.84612, 1000]
    - [expert_policy_rollouts, 3313.238531, 26714.60462, 1000]
    - [expert_policy_rollouts, 3347.450402, 27478.02347, 1000]
    - [expert_policy_rollouts, 2111.066679, 17480.12963, 617]
    - [expert_policy_rollouts, 2801.170187, 23087.71194, 814]
    - [expert_policy_rollouts, 1902.301164, 16100.14293, 564]
    - [expert_policy_rollouts, 2198.966202, 18217.26561, 640]
    - [expert_policy_rollouts, 3354.748848, 27815.29059, 1000]
    - [expert_policy_rollouts, 3388.446619, 27996.97021, 1000]
    - [expert_policy_rollouts, 3355.262676, 27810.12881, 1000]
    - [expert_policy_rollouts, 2391.464557, 20669.35572, 693]
    - [expert_policy_rollouts, 2804.322816, 23025.4225, 819]
    - [expert_policy_rollouts, 2843.594141, 23294.05697, 830]
    - [expert_policy_rollouts, 1939.166559, 15686.63201, 573]
    - [expert_policy_rollouts, 3377.31092, 27904.87663, 1000]
    - [expert_policy_rollouts, 2817.246567, 23132.74335, 824]
    - [expert_policy_rollouts, 2829.605766, 23155.33462, 826]
    - [expert_policy_rollouts, 2195.366114, 18281.29748, 640]
    - [expert_policy_rollouts, 1964.933583, 15945.348, 578]
    - [expert_policy_rollouts, 1925.718408, 15714.21281, 570]
    - [expert_policy_rollouts, 3336.98401, 27413.95135, 1000]
    - [expert_policy_rollouts, 1969.879389, 16048.30063, 578]
    - [expert_policy_rollouts, 3339.269664, 27571.46529, 1000]
    - [expert_policy_rollouts, 2613.449208, 21043.40806, 744]
    - [expert_policy_rollouts, 2115.782163, 17374.57843, 614]
    - [expert_policy_rollouts, 3026.759532, 25378.33311, 886]
    - [expert_policy_rollouts, 1909.161281, 15925.36725, 564]
    - [expert_policy_rollouts, 3377.520915, 27878.34455, 1000]
    - [expert_policy_rollouts, 3404.78196, 28369.7188, 1000]
    - [expert_policy_rollouts, 1950.96442, 15980.75335, 575]
    - [expert_policy_rollouts, 1898.119469, 16012.43894, 562]
    - [expert_policy_rollouts, 1970.540393, 15928.76671, 582]
    - [expert_policy_rollouts, 3020.859916, 25480.63932, 884]
    - [expert_policy_rollouts, 3381.750612, 27918.45444, 1000]
    - [non_expert_policy_rollouts, 540.9842744, 3427.37617, 174]
    - [non_expert_policy_rollouts, 545.5255818, 3300.502918, 176]
    - [non_expert_policy_rollouts, 541.1590557, 3419.209201, 174]
    - [non_expert_policy_rollouts, 543.0863819, 3383.296112, 174]
    - [non_expert_policy_rollouts, 541.8253137, 3464.187333, 174]
    - [non_expert_policy_rollouts, 546.4280025, 3316.376954, 176]
    - [non_expert_policy_rollouts, 542.4153959, 3488.710315, 174]
    - [non_expert_policy_rollouts, 566.6236106, 3422.144435, 182]
    - [non_expert_policy_rollouts, 544.4183423, 3386.260435, 175]
    - [non_expert_policy_rollouts, 545.4462927, 3308.09583, 176]
    - [non_expert_policy_rollouts, 546.3284502, 3479.097462, 178]
    - [non_expert_policy_rollouts, 548.9950349, 3256.95349, 178]
    - [non_expert_policy_rollouts, 542.7284825, 3407.107005, 174]
    - [non_expert_policy_rollouts, 539.9765712, 3340.972975, 174]
    - [non_expert_policy_rollouts, 542.821074, 3390.679119, 175]
    - [non_expert_policy_rollouts, 546.5391838, 3345.262127, 176]
    - [non_expert_policy_rollouts, 542.6164225, 3266.653194, 176]
    - [non_expert_policy_rollouts, 548.6345585, 3273.612641, 177]
    - [non_expert_policy_rollouts, 540.2408069, 3425.239625, 174]
    - [non_expert_policy_rollouts, 544.1410666, 3375.238108, 175]
    - [non_expert_policy_rollouts, 539.5196453, 3413.932519, 173]
    - [non_expert_policy_rollouts, 537.172122, 3382.727686, 173]
    - [non_expert_policy_rollouts, 540.173977, 3370.854227, 174]
    - [non_expert_policy_rollouts, 536.7135174, 3359.875953, 173]
    - [non_expert_policy_rollouts, 541.5321629, 3448.614739, 174]
    - [non_expert_policy_rollouts, 541.9099782, 3328.4392, 175]
    - [non_expert_policy_rollouts, 546.7835393, 3303.810144, 176]
    - [non_expert_policy_rollouts, 545.5761153, 3452.968642, 175]
    - [non_expert_policy_rollouts, 567.154999, 3426.089892, 182]
    - [non_expert_policy_rollouts, 541.3154225, 3354.00592, 174]
    - [non_expert_policy_rollouts, 540.7336754, 3396.660059, 174]
    - [non_expert_policy_rollouts, 537.6635674, 3350.48504, 173]
    - [non_expert_policy_rollouts, 556.2994601, 3404.07835, 178]
    - [non_expert_policy_rollouts, 545.2089226, 3301.842906, 176]
    - [non_expert_policy_rollouts, 545.3301343, 3324.707886, 176]
    - [non_expert_policy_rollouts, 535.8658241, 3303.534148, 173]
    - [non_expert_policy_rollouts, 543.4341056, 3321.236515, 175]
    - [non_expert_policy_rollouts, 543.5913134, 3369.790751, 175]
    - [non_expert_policy_rollouts, 548.4210051, 3236.201361, 177]
    - [non_expert_policy_rollouts, 543.928883, 3367.573693, 175]
    - [non_expert_policy_rollouts, 543.4709484, 3406.217615, 175]
    - [non_expert_policy_rollouts, 541.546891, 3330.528107, 175]
    - [non_expert_policy_rollouts, 537.6922492, 3409.530954, 173]
    - [non_expert_policy_rollouts, 541.944941, 3449.009098, 174]
    - [non_expert_policy_rollouts, 555.7256498, 3409.623614, 181]
    - [non_expert_policy_rollouts, 541.4158308, 3444.014271, 174]
    - [non_expert_policy_rollouts, 541.323877, 3426.212686, 174]
    - [non_expert_policy_rollouts, 557.9607629, 3395.90229, 179]
    - [non_expert_policy_rollouts, 546.5680869, 3446.596057, 178]
    - [non_expert_policy_rollouts, 542.4999961, 3269.394306, 175]
    - [learner_rollouts, 393.2956752, 6115.536618, 142]
    - [learner_rollouts, 404.0325652, 6093.288612, 145]
    - [learner_rollouts, 395.6354348, 6106.959442, 143]
    - [learner_rollouts, 393.572605, 6106.835167, 142]
    - [learner_rollouts, 400.2176388, 6061.177202, 144]
    - [learner_rollouts, 406.9798382, 6124.21483, 145]
    - [learner_rollouts, 399.3633851, 6041.096297, 144]
    - [learner_rollouts, 394.2153523, 6048.61825, 142]
    - [learner_rollouts, 406.5347154, 6107.179521, 145]
    - [learner_rollouts, 406.697103, 6131.878651, 146]
    - [learner_rollouts, 396.594563, 6069.463674, 143]
    - [learner_rollouts, 406.4403048, 6093.879507, 145]
    - [learner_rollouts, 400.3852283, 6099.580918, 144]
    - [learner_rollouts, 402.0366922, 6119.254094, 145]
    - [learner_rollouts, 395.9066853, 6020.077421, 143]
    - [learner_rollouts, 405.1165954, 6111.568621, 145]
    - [learner_rollouts, 401.8330316, 6088.187668, 144]
    - [learner_rollouts, 393.2933701, 6102.452384, 142]
    - [learner_rollouts, 402.4021359, 6067.800288, 145]
    - [learner_rollouts, 406.5447541, 6155.492635, 146]
    - [learner_rollouts, 407.2825635, 6123.161538, 145]
    - [learner_rollouts, 398.8283546, 6070.665759, 144]
    - [learner_rollouts, 399.1581315, 6089.662255, 144]
    - [learner_rollouts, 406.5643235, 6105.356048, 145]
    - [learner_rollouts, 410.1024183, 6191.222706, 147]
    - [learner_rollouts, 399.1491752, 6052.349971, 144]
    - [learner_rollouts, 396.1440616, 6022.941695, 143]
    - [learner_rollouts, 400.0898983, 6090.242625, 144]
    - [learner_rollouts, 405.2176772, 6041.074097, 144]
    - [learner_rollouts, 365.9662906, 5661.635796, 134]
    - [learner_rollouts, 397.2222137, 6076.539941, 143]
    - [learner_rollouts, 398.9467746, 6097.947627, 144]
    - [learner_rollouts, 398.456591, 6050.693247, 144]
    - [learner_rollouts, 344.3628545, 5139.153112, 128]
    - [learner_rollouts, 389.563242, 6039.109549, 141]
    - [learner_rollouts, 403.0631962, 6045.28826, 143]
    - [learner_rollouts, 399.3986815, 6100.851263, 144]
    - [learner_rollouts, 366.6913311, 5660.176587, 134]
    - [learner_rollouts, 373.8339839, 5775.314651, 136]
    - [learner_rollouts, 407.0997235, 6174.821455, 146]
    - [learner_rollouts, 406.5741595, 6098.017898, 144]
    - [learner_rollouts, 402.0283918, 6071.028249, 145]
    - [learner_rollouts, 393.9882257, 6068.201648, 142]
    - [learner_rollouts, 386.7540126, 6026.234532, 140]
    - [learner_rollouts, 377.6426979, 5837.330932, 137]
    - [learner_rollouts, 404.0654967, 6069.628051, 145]
    - [learner_rollouts, 404.9043145, 6100.524788, 144]
    - [learner_rollouts, 404.1002208, 6054.858234, 144]
    - [learner_rollouts, 374.0677835, 5781.897496, 136]
    - [learner_rollouts, 404.3578014, 6093.245757, 145]
wasserstein:
  w1: 0.5642898614
  w2: 0.5896873734
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 4280
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 8.478402889

# treward evaluate --reward runs/hopper_induction_trajectory_seed0/reward.yaml --policy runs/hopper_induction_trajectory_seed0/policy.bin --bag bags/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
reward_expression: 0.04974*foot_joint + 0.1415*rootz_vel - 81.51*foot_joint*rootz_vel + 307*rootz - 0.03717*rootz*foot_joint + 0.3145*rootz*rootz_vel - 154.5*rootz*foot_joint*rootz_vel + 272*rootx_vel + 440.3*rootz*rootx_vel + 4.459*foot_joint*rootx_vel + 7.464*rootz*foot_joint*rootx_vel + 146.9*rootz^2 + 204.7*thigh_joint^2 + 403*thigh_joint^2*rootx_vel + 284.8*leg_joint^3 - 124.1*leg_joint^2*foot_joint + 78.97*leg_joint*foot_joint - 474.7*thigh_joint*rootx_vel^2 + 178.8*leg_joint*foot_joint*rootx_vel + 372.2*rootz*thigh_joint^2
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
  policy_file: runs/hopper_induction_trajectory_seed0/policy.bin
  pooled:
    episodes: 30
    return_mean: 2934.671971
    return_std: 6.103586671
    mean_x_velocity: 1.935601965
    mean_length: 1000
  std_of_seed_means: 1.227308303
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2933.121214
        return_std: 6.173620666
        mean_x_velocity: 1.934052531
        mean_length: 1000
        returns: [2924.510777, 2931.6439, 2937.42023, 2937.090257, 2926.911104, 2935.067356, 2924.679114, 2935.262786, 2945.465, 2933.161617]
        x_velocities: [1.925437481, 1.932573028, 1.9383552, 1.938014079, 1.927846374, 1.936001259, 1.92560286, 1.936203893, 1.946403415, 1.934087721]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2936.122474
        return_std: 6.686323227
        mean_x_velocity: 1.937051169
        mean_length: 1000
        returns: [2942.013482, 2933.120433, 2940.792443, 2939.458984, 2934.150693, 2925.495961, 2938.275612, 2928.39514, 2930.739468, 2948.782525]
        x_velocities: [1.94293863, 1.934045534, 1.941714193, 1.940392248, 1.935086078, 1.926413138, 1.939205895, 1.9293407, 1.931662917, 1.949712355]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2934.772226
        return_std: 4.941856261
        mean_x_velocity: 1.935702194
        mean_length: 1000
        returns: [2929.826667, 2937.33719, 2934.620505, 2939.535576, 2924.272307, 2940.293042, 2938.377929, 2934.605885, 2930.156105, 2938.697054]
        x_velocities: [1.930753036, 1.938264114, 1.935546105, 1.940464076, 1.925181512, 1.941243328, 1.939307479, 1.935544531, 1.931088731, 1.939629026]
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
return_ratio: 1.013255968
correlation:
  pearson: 0.9975528874
  pearson_without_learner: 0.9996673111
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 261236.013, 615]
    - [expert_policy_rollouts, 2415.016147, 298670.5422, 694]
    - [expert_policy_rollouts, 3387.591443, 419630.7494, 1000]
    - [expert_policy_rollouts, 2084.353348, 258268.6052, 609]
    - [expert_policy_rollouts, 3296.192459, 410219.4551, 1000]
    - [expert_policy_rollouts, 2962.441948, 365872.4591, 857]
    - [expert_policy_rollouts, 2101.138328, 259982.673, 615]
    - [expert_policy_rollouts, 3376.881325, 418377.1782, 1000]
    - [expert_policy_rollouts, 1881.148712, 235375.5178, 558]
    - [expert_policy_rollouts, 1892.253901, 236598.5675, 561]
    - [expert_policy_rollouts, 3342.698954, 413839.3029, 1000]
    - [expert_policy_rollouts, 2858.172387, 353439.883, 827]
    - [expert_policy_rollouts, 2063.049775, 256269.4656, 603]
    - [expert_policy_rollouts, 2754.524868, 342048.8831, 803]
    - [expert_policy_rollouts, 1902.00548, 237197.4952, 563]
    - [expert_policy_rollouts, 2355.665594, 292518.8073, 690]
    - [expert_policy_rollouts, 3411.334743, 423657.0809, 1000]
    - [expert_policy_rollouts, 3313.238531, 410870.1963, 1000]
    - [expert_policy_rollouts, 3347.450402, 415611.2389, 1000]
    - [expert_policy_rollouts, 2111.066679, 261516.4312, 617]
    - [expert_policy_rollouts, 2801.170187, 347126.6745, 814]
    - [expert_policy_rollouts, 1902.301164, 237627.5688, 564]
    - [expert_policy_rollouts, 2198.966202, 272946.6715, 640]
    - [expert_policy_rollouts, 3354.748848, 417385.3812, 1000]
    - [expert_policy_rollouts, 3388.446619, 419495.2187, 1000]
    - [expert_policy_rollouts, 3355.262676, 415804.7667, 1000]
    - [expert_policy_rollouts, 2391.464557, 296971.1527, 693]
    - [expert_policy_rollouts, 2804.322816, 347790.9702, 819]
    - [expert_policy_rollouts, 2843.594141, 351529.8458, 830]
    - [expert_policy_rollouts, 1939.166559, 241243.8958, 573]
    - [expert_policy_rollouts, 3377.31092, 416855.3996, 1000]
    - [expert_policy_rollouts, 2817.246567, 349565.5074, 824]
    - [expert_policy_rollouts, 2829.605766, 350581.6624, 826]
    - [expert_policy_rollouts, 2195.366114, 272829.4567, 640]
    - [expert_policy_rollouts, 1964.933583, 243927.6243, 578]
    - [expert_policy_rollouts, 1925.718408, 239702.1265, 570]
    - [expert_policy_rollouts, 3336.98401, 412854.5489, 1000]
    - [expert_policy_rollouts, 1969.879389, 244299.1042, 578]
    - [expert_policy_rollouts, 3339.269664, 415593.2401, 1000]
    - [expert_policy_rollouts, 2613.449208, 322978.2085, 744]
    - [expert_policy_rollouts, 2115.782163, 261267.3486, 614]
    - [expert_policy_rollouts, 3026.759532, 377239.6747, 886]
    - [expert_policy_rollouts, 1909.161281, 238070.8171, 564]
    - [expert_policy_rollouts, 3377.520915, 416588.0779, 1000]
    - [expert_policy_rollouts, 3404.78196, 419821.5554, 1000]
    - [expert_policy_rollouts, 1950.96442, 242463.3994, 575]
    - [expert_policy_rollouts, 1898.119469, 237026.9022, 562]
    - [expert_policy_rollouts, 1970.540393, 244202.4252, 582]
    - [expert_policy_rollouts, 3020.859916, 377143.4081, 884]
    - [expert_policy_rollouts, 3381.750612, 417231.3755, 1000]
    - [non_expert_demos, 356.8176428, 41166.35235, 138]
    - [non_expert_demos, 524.5630916, 55177.62933, 175]
    - [non_expert_demos, 539.4126617, 58394.14397, 177]
    - [non_expert_demos, 16.02808935, 3954.91988, 23]
    - [non_expert_demos, 48.0373694, 11885.44885, 69]
    - [non_expert_demos, 548.4131757, 58292.53841, 178]
    - [non_expert_demos, 549.3959249, 57965.21591, 181]
    - [non_expert_demos, 624.7874542, 68701.04757, 207]
    - [non_expert_demos, 549.0829718, 58616.13703, 179]
    - [non_expert_demos, 552.783422, 58937.52184, 178]
    - [non_expert_demos, 19.10565975, 4261.397366, 24]
    - [non_expert_demos, 39.56042605, 9469.570056, 55]
    - [non_expert_demos, 557.0191899, 58406.44084, 180]
    - [non_expert_demos, 558.5926988, 59434.94455, 180]
    - [non_expert_demos, 502.0277962, 51242.92694, 167]
    - [non_expert_demos, 573.8676708, 58764.62258, 184]
    - [non_expert_demos, 349.484184, 37797.83001, 137]
    - [non_expert_demos, 358.5263713, 40408.78224, 140]
    - [non_expert_demos, 542.6291692, 57352.24857, 177]
    - [non_expert_demos, 553.5837508, 58947.67873, 178]
    - [learner_rollouts, 2931.211513, 381675.8433, 1000]
    - [learner_rollouts, 2943.76784, 382904.9353, 1000]
    - [learner_rollouts, 2938.378213, 383327.3576, 1000]
    - [learner_rollouts, 2939.252788, 382638.103, 1000]
    - [learner_rollouts, 2946.111666, 383637.2641, 1000]
    - [learner_rollouts, 2939.336476, 382928.4995, 1000]
    - [learner_rollouts, 2936.993995, 381978.911, 1000]
    - [learner_rollouts, 2934.325807, 382648.1506, 1000]
    - [learner_rollouts, 2934.781733, 382218.1399, 1000]
    - [learner_rollouts, 2925.639507, 381078.0411, 1000]
    - [learner_rollouts, 2935.430204, 382883.9896, 1000]
    - [learner_rollouts, 2939.007486, 382702.1173, 1000]
    - [learner_rollouts, 2940.08769, 384189.8945, 1000]
    - [learner_rollouts, 2940.273801, 383136.568, 1000]
    - [learner_rollouts, 2927.720753, 381841.0719, 1000]
    - [learner_rollouts, 2920.35597, 381533.5193, 1000]
    - [learner_rollouts, 2936.781871, 382947.1115, 1000]
    - [learner_rollouts, 2930.537184, 381598.6882, 1000]
    - [learner_rollouts, 2939.514077, 383272.814, 1000]
    - [learner_rollouts, 2924.144041, 381493.8695, 1000]
    - [learner_rollouts, 2931.157512, 381766.8137, 1000]
    - [learner_rollouts, 2931.933165, 381035.5074, 1000]
    - [learner_rollouts, 2931.202383, 382098.9886, 1000]
    - [learner_rollouts, 2931.161952, 381295.8702, 1000]
    - [learner_rollouts, 2931.650982, 381286.3265, 1000]
    - [learner_rollouts, 2936.224613, 382302.5758, 1000]
    - [learner_rollouts, 2941.38082, 383841.1804, 1000]
    - [learner_rollouts, 2926.230237, 380253.6178, 1000]
    - [learner_rollouts, 2934.853851, 381798.2465, 1000]
    - [learner_rollouts, 2941.963301, 384422.2521, 1000]
    - [learner_rollouts, 2936.384975, 382043.4089, 1000]
    - [learner_rollouts, 2927.988907, 380711.3594, 1000]
    - [learner_rollouts, 2944.737393, 383507.2826, 1000]
    - [learner_rollouts, 2929.674649, 381923.3863, 1000]
    - [learner_rollouts, 2931.963383, 382979.9385, 1000]
    - [learner_rollouts, 2942.91373, 382646.8074, 1000]
    - [learner_rollouts, 2931.797833, 381640.9901, 1000]
    - [learner_rollouts, 2949.446204, 383643.1217, 1000]
    - [learner_rollouts, 2929.763871, 382210.2211, 1000]
    - [learner_rollouts, 2942.799842, 383370.1779, 1000]
    - [learner_rollouts, 2931.816557, 381265.4359, 1000]
    - [learner_rollouts, 2941.196707, 382661.8891, 1000]
    - [learner_rollouts, 2930.61355, 381776.2969, 1000]
    - [learner_rollouts, 2927.105955, 382626.4853, 1000]
    - [learner_rollouts, 2933.193402, 381625.6532, 1000]
    - [learner_rollouts, 2936.370866, 383173.5511, 1000]
    - [learner_rollouts, 2928.957667, 381710.3956, 1000]
    - [learner_rollouts, 2934.509604, 382875.6522, 1000]
    - [learner_rollouts, 2927.59552, 380735.085, 1000]
    - [learner_rollouts, 2930.058237, 381661.8373, 1000]
    - [learner_rollouts, 2937.076055, 382298.2501, 1000]
    - [learner_rollouts, 2931.440912, 381054.7501, 1000]
    - [learner_rollouts, 2939.186684, 382299.1437, 1000]
    - [learner_rollouts, 2936.123039, 382098.8783, 1000]
    - [learner_rollouts, 2936.294179, 382778.1334, 1000]
    - [learner_rollouts, 2955.577034, 384345.7299, 1000]
    - [learner_rollouts, 2925.613906, 381479.9706, 1000]
    - [learner_rollouts, 2935.923203, 382737.405, 1000]
    - [learner_rollouts, 2929.977326, 382162.7689, 1000]
    - [learner_rollouts, 2935.917646, 382471.9407, 1000]
    - [learner_rollouts, 2945.429167, 383001.8701, 1000]
    - [learner_rollouts, 2928.516852, 381537.3913, 1000]
    - [learner_rollouts, 2935.871707, 382619.5877, 1000]
    - [learner_rollouts, 2946.940459, 383555.5259, 1000]
    - [learner_rollouts, 2939.140337, 383998.7864, 1000]
    - [learner_rollouts, 2931.702196, 382099.9815, 1000]
    - [learner_rollouts, 2928.259068, 381824.2853, 1000]
    - [learner_rollouts, 2933.676399, 382138.5461, 1000]
    - [learner_rollouts, 2938.600129, 382966.1779, 1000]
    - [learner_rollouts, 2938.572582, 381708.594, 1000]
    - [learner_rollouts, 2932.94383, 382047.9212, 1000]
    - [learner_rollouts, 2927.041287, 381404.319, 1000]
    - [learner_rollouts, 2943.893939, 383351.6325, 1000]
    - [learner_rollouts, 2928.926066, 382082.9716, 1000]
    - [learner_rollouts, 2929.721049, 382458.6768, 1000]
    - [learner_rollouts, 2936.711698, 382245.9689, 1000]
    - [learner_rollouts, 2941.060835, 382762.6235, 1000]
    - [learner_rollouts, 2944.262493, 383751.5076, 1000]
    - [learner_rollouts, 2935.021765, 382047.1213, 1000]
    - [learner_rollouts, 2949.994516, 384154.6426, 1000]
wasserstein:
  w1: 0.2623351432
  w2: 0.2857681571
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 19.3550031

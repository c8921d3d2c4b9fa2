# treward evaluate --reward /work/main/runs/results_hopper/irl_proposed/reward.yaml --policy /work/main/runs/results_hopper/irl_proposed/policy.bin --bag /work/main/runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
reward_expression: -0.9645*foot_joint*rootz_vel + 1.052*rootz*foot_joint_vel + 0.3338*rootz_vel*foot_joint_vel^2 - 0.5617*foot_joint*foot_joint_vel^2 + 0.1868*thigh_joint_vel^2*foot_joint_vel - 0.2841*foot_joint*rootz_vel*foot_joint_vel + 0.01969*foot_joint*leg_joint_vel*foot_joint_vel + 0.127*rootz_vel^2*foot_joint_vel + 0.1512*rootz_vel^2*thigh_joint_vel + 0.05492*rootz_vel*thigh_joint_vel*foot_joint_vel
reward_parameters: 10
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
  policy_file: /work/main/runs/results_hopper/irl_proposed/policy.bin
  pooled:
    episodes: 30
    return_mean: 3.436140952
    return_std: 0.01772870229
    mean_x_velocity: -0.4252714616
    mean_length: 6
  std_of_seed_means: 0.00373064447
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3.432015187
        return_std: 0.01716948228
        mean_x_velocity: -0.4259582584
        mean_length: 6
        returns: [3.457329218, 3.423516574, 3.425110438, 3.450436116, 3.41477954, 3.431630651, 3.411523955, 3.461666396, 3.416876503, 3.427282479]
        x_velocities: [-0.4217451189, -0.4273755441, -0.4271069237, -0.4228834357, -0.428824145, -0.426025912, -0.4293775281, -0.4210230567, -0.428479853, -0.4267410663]
        lengths: [6, 6, 6, 6, 6, 6, 6, 6, 6, 6]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3.44105166
        return_std: 0.01779605109
        mean_x_velocity: -0.4244541064
        mean_length: 6
        returns: [3.454148637, 3.411381652, 3.45765352, 3.450792498, 3.460004512, 3.433933131, 3.413125335, 3.458665777, 3.425895892, 3.444915646]
        x_velocities: [-0.4222734229, -0.4294009679, -0.4216840536, -0.422836479, -0.4212972894, -0.4256458381, -0.4290977551, -0.4215214611, -0.4269767601, -0.4238070364]
        lengths: [6, 6, 6, 6, 6, 6, 6, 6, 6, 6]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3.43535601
        return_std: 0.01701989934
        mean_x_velocity: -0.4254020201
        mean_length: 6
        returns: [3.424571337, 3.414680049, 3.4645916, 3.436473718, 3.457820305, 3.412283681, 3.443680028, 3.431534284, 3.420319952, 3.447605146]
        x_velocities: [-0.4271996902, -0.4288545021, -0.4205293727, -0.4252160573, -0.4216589976, -0.4292452046, -0.4240108753, -0.4260353864, -0.427910762, -0.4233593523]
        lengths: [6, 6, 6, 6, 6, 6, 6, 6, 6, 6]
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
return_ratio: 0.001186398467
correlation:
  pearson: 0.991415506
  pearson_without_learner: 0.9942021854
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 854.2224106, 615]
    - [expert_policy_rollouts, 2415.016147, 1007.253291, 694]
    - [expert_policy_rollouts, 3387.591443, 1695.861343, 1000]
    - [expert_policy_rollouts, 2084.353348, 825.3576494, 609]
    - [expert_policy_rollouts, 3296.192459, 1655.807909, 1000]
    - [expert_policy_rollouts, 2962.441948, 1269.979794, 857]
    - [expert_policy_rollouts, 2101.138328, 849.4644439, 615]
    - [expert_policy_rollouts, 3376.881325, 1681.132377, 1000]
    - [expert_policy_rollouts, 1881.148712, 770.5175891, 558]
    - [expert_policy_rollouts, 1892.253901, 771.3236272, 561]
    - [expert_policy_rollouts, 3342.698954, 1674.870272, 1000]
    - [expert_policy_rollouts, 2858.172387, 1221.289914, 827]
    - [expert_policy_rollouts, 2063.049775, 800.4256053, 603]
    - [expert_policy_rollouts, 2754.524868, 1204.960303, 803]
    - [expert_policy_rollouts, 1902.00548, 779.692125, 563]
    - [expert_policy_rollouts, 2355.665594, 975.0438129, 690]
    - [expert_policy_rollouts, 3411.334743, 1515.768875, 1000]
    - [expert_policy_rollouts, 3313.238531, 1656.155152, 1000]
    - [expert_policy_rollouts, 3347.450402, 1667.754866, 1000]
    - [expert_policy_rollouts, 2111.066679, 856.6162708, 617]
    - [expert_policy_rollouts, 2801.170187, 1209.481907, 814]
    - [expert_policy_rollouts, 1902.301164, 781.284457, 564]
    - [expert_policy_rollouts, 2198.966202, 920.5897595, 640]
    - [expert_policy_rollouts, 3354.748848, 1685.633735, 1000]
    - [expert_policy_rollouts, 3388.446619, 1679.501967, 1000]
    - [expert_policy_rollouts, 3355.262676, 1694.230926, 1000]
    - [expert_policy_rollouts, 2391.464557, 976.5154963, 693]
    - [expert_policy_rollouts, 2804.322816, 1220.44913, 819]
    - [expert_policy_rollouts, 2843.594141, 1239.001567, 830]
    - [expert_policy_rollouts, 1939.166559, 774.5116842, 573]
    - [expert_policy_rollouts, 3377.31092, 1685.477064, 1000]
    - [expert_policy_rollouts, 2817.246567, 1224.182271, 824]
    - [expert_policy_rollouts, 2829.605766, 1223.277229, 826]
    - [expert_policy_rollouts, 2195.366114, 920.5459479, 640]
    - [expert_policy_rollouts, 1964.933583, 788.5012102, 578]
    - [expert_policy_rollouts, 1925.718408, 776.0194921, 570]
    - [expert_policy_rollouts, 3336.98401, 1676.050401, 1000]
    - [expert_policy_rollouts, 1969.879389, 781.8519395, 578]
    - [expert_policy_rollouts, 3339.269664, 1693.013984, 1000]
    - [expert_policy_rollouts, 2613.449208, 1048.363921, 744]
    - [expert_policy_rollouts, 2115.782163, 853.6950671, 614]
    - [expert_policy_rollouts, 3026.759532, 1346.127959, 886]
    - [expert_policy_rollouts, 1909.161281, 783.9206645, 564]
    - [expert_policy_rollouts, 3377.520915, 1677.70146, 1000]
    - [expert_policy_rollouts, 3404.78196, 1695.952372, 1000]
    - [expert_policy_rollouts, 1950.96442, 784.9493204, 575]
    - [expert_policy_rollouts, 1898.119469, 783.7370222, 562]
    - [expert_policy_rollouts, 1970.540393, 781.5858359, 582]
    - [expert_policy_rollouts, 3020.859916, 1357.758364, 884]
    - [expert_policy_rollouts, 3381.750612, 1684.774416, 1000]
    - [non_expert_policy_rollouts, 540.9842744, 152.3405169, 174]
    - [non_expert_policy_rollouts, 545.5255818, 142.0896682, 176]
    - [non_expert_policy_rollouts, 541.1590557, 151.3434356, 174]
    - [non_expert_policy_rollouts, 543.0863819, 146.8753727, 174]
    - [non_expert_policy_rollouts, 541.8253137, 154.636649, 174]
    - [non_expert_policy_rollouts, 546.4280025, 142.5578444, 176]
    - [non_expert_policy_rollouts, 542.4153959, 156.7895099, 174]
    - [non_expert_policy_rollouts, 566.6236106, 144.8370882, 182]
    - [non_expert_policy_rollouts, 544.4183423, 147.9470254, 175]
    - [non_expert_policy_rollouts, 545.4462927, 141.6187998, 176]
    - [non_expert_policy_rollouts, 546.3284502, 157.9507864, 178]
    - [non_expert_policy_rollouts, 548.9950349, 138.6106948, 178]
    - [non_expert_policy_rollouts, 542.7284825, 149.6900212, 174]
    - [non_expert_policy_rollouts, 539.9765712, 147.6998832, 174]
    - [non_expert_policy_rollouts, 542.821074, 150.9703716, 175]
    - [non_expert_policy_rollouts, 546.5391838, 145.6646828, 176]
    - [non_expert_policy_rollouts, 542.6164225, 144.2688137, 176]
    - [non_expert_policy_rollouts, 548.6345585, 138.5201108, 177]
    - [non_expert_policy_rollouts, 540.2408069, 152.7235997, 174]
    - [non_expert_policy_rollouts, 544.1410666, 148.4187257, 175]
    - [non_expert_policy_rollouts, 539.5196453, 153.4803888, 173]
    - [non_expert_policy_rollouts, 537.172122, 150.437564, 173]
    - [non_expert_policy_rollouts, 540.173977, 148.7310704, 174]
    - [non_expert_policy_rollouts, 536.7135174, 150.5016072, 173]
    - [non_expert_policy_rollouts, 541.5321629, 154.234759, 174]
    - [non_expert_policy_rollouts, 541.9099782, 144.8880866, 175]
    - [non_expert_policy_rollouts, 546.7835393, 145.5699951, 176]
    - [non_expert_policy_rollouts, 545.5761153, 151.1893043, 175]
    - [non_expert_policy_rollouts, 567.154999, 142.1340786, 182]
    - [non_expert_policy_rollouts, 541.3154225, 148.6779984, 174]
    - [non_expert_policy_rollouts, 540.7336754, 150.8799405, 174]
    - [non_expert_policy_rollouts, 537.6635674, 148.1686639, 173]
    - [non_expert_policy_rollouts, 556.2994601, 145.511205, 178]
    - [non_expert_policy_rollouts, 545.2089226, 143.6060638, 176]
    - [non_expert_policy_rollouts, 545.3301343, 143.4043919, 176]
    - [non_expert_policy_rollouts, 535.8658241, 146.0662334, 173]
    - [non_expert_policy_rollouts, 543.4341056, 144.2940075, 175]
    - [non_expert_policy_rollouts, 543.5913134, 146.4798052, 175]
    - [non_expert_policy_rollouts, 548.4210051, 135.347524, 177]
    - [non_expert_policy_rollouts, 543.928883, 147.2095731, 175]
    - [non_expert_policy_rollouts, 543.4709484, 150.2077304, 175]
    - [non_expert_policy_rollouts, 541.546891, 145.2762348, 175]
    - [non_expert_policy_rollouts, 537.6922492, 151.0198424, 173]
    - [non_expert_policy_rollouts, 541.944941, 153.4827092, 174]
    - [non_expert_policy_rollouts, 555.7256498, 147.3335971, 181]
    - [non_expert_policy_rollouts, 541.4158308, 153.6981633, 174]
    - [non_expert_policy_rollouts, 541.323877, 151.695526, 174]
    - [non_expert_policy_rollouts, 557.9607629, 145.0838265, 179]
    - [non_expert_policy_rollouts, 546.5680869, 154.1063651, 178]
    - [non_expert_policy_rollouts, 542.4999961, 140.5231741, 175]
    - [learner_rollouts, 3.439194344, 1.389024014, 6]
    - [learner_rollouts, 3.434321108, 1.478082733, 6]
    - [learner_rollouts, 3.444885798, 1.390403875, 6]
    - [learner_rollouts, 3.433499499, 1.409627881, 6]
    - [learner_rollouts, 3.447509648, 1.472026771, 6]
    - [learner_rollouts, 3.424089676, 1.54771883, 6]
    - [learner_rollouts, 3.457419938, 1.471760099, 6]
    - [learner_rollouts, 3.452298115, 1.453375444, 6]
    - [learner_rollouts, 3.399288436, 1.507411274, 6]
    - [learner_rollouts, 3.418697347, 1.488656865, 6]
    - [learner_rollouts, 3.437793953, 1.435881832, 6]
    - [learner_rollouts, 3.457846424, 1.517486094, 6]
    - [learner_rollouts, 3.402937921, 1.454845968, 6]
    - [learner_rollouts, 3.415556212, 1.434186174, 6]
    - [learner_rollouts, 3.413458221, 1.429303491, 6]
    - [learner_rollouts, 3.454524056, 1.512302113, 6]
    - [learner_rollouts, 3.455747753, 1.50651389, 6]
    - [learner_rollouts, 3.420402861, 1.419620014, 6]
    - [learner_rollouts, 3.401335643, 1.463386407, 6]
    - [learner_rollouts, 3.464066756, 1.455016723, 6]
    - [learner_rollouts, 3.422824859, 1.520203625, 6]
    - [learner_rollouts, 3.405796823, 1.434358161, 6]
    - [learner_rollouts, 3.42378172, 1.434504945, 6]
    - [learner_rollouts, 3.447574912, 1.523273296, 6]
    - [learner_rollouts, 3.428529531, 1.479347697, 6]
    - [learner_rollouts, 3.441326467, 1.449144977, 6]
    - [learner_rollouts, 3.452836864, 1.439601587, 6]
    - [learner_rollouts, 3.426236056, 1.463916574, 6]
    - [learner_rollouts, 3.423849708, 1.550815215, 6]
    - [learner_rollouts, 3.443825272, 1.348976857, 6]
    - [learner_rollouts, 3.435913062, 1.444633834, 6]
    - [learner_rollouts, 3.444344529, 1.397133149, 6]
    - [learner_rollouts, 3.421969345, 1.42887471, 6]
    - [learner_rollouts, 3.421797164, 1.347632939, 6]
    - [learner_rollouts, 3.408293224, 1.413455329, 6]
    - [learner_rollouts, 3.418110998, 1.563762743, 6]
    - [learner_rollouts, 3.419105606, 1.434711103, 6]
    - [learner_rollouts, 3.45291738, 1.335023838, 6]
    - [learner_rollouts, 3.40373059, 1.361886089, 6]
    - [learner_rollouts, 3.420069834, 1.486217579, 6]
    - [learner_rollouts, 3.450573944, 1.580369245, 6]
    - [learner_rollouts, 3.408616418, 1.465778799, 6]
    - [learner_rollouts, 3.459664568, 1.444746067, 6]
    - [learner_rollouts, 3.418423611, 1.401729839, 6]
    - [learner_rollouts, 3.453038381, 1.343968709, 6]
    - [learner_rollouts, 3.405543965, 1.503168261, 6]
    - [learner_rollouts, 3.464073982, 1.521399749, 6]
    - [learner_rollouts, 3.459292299, 1.535546504, 6]
    - [learner_rollouts, 3.429334369, 1.365276231, 6]
    - [learner_rollouts, 3.407537333, 1.505571595, 6]
wasserstein:
  w1: 8.620963217
  w2: 8.99630301
  states_per_set: 180
  expert_states_available: 85420
  learner_states_available: 180
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 5.217326665

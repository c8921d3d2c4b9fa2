# treward evaluate --reward runs/ant_ap05_s1/reward.yaml --policy runs/ant_ap05_s1/policy.bin --bag ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
reward_expression: -5.196*ankle_3_vel + 0.6128*ankle_4_vel - 282.7*ankle_3_vel^2 + 84.04*ankle_3_vel*ankle_4_vel - 51.97*ankle_3_vel^2*ankle_4_vel - 21.53*ankle_1 + 0.08267*torso_vz - 0.1204*torso_wx + 9.602*ankle_1*torso_vz + 8.395*ankle_1*torso_wx + 145.3*torso_vz*torso_wx + 421.4*ankle_1*torso_vz*torso_wx + 116.3*torso_z + 0.007112*torso_z*torso_vz + 0.06468*torso_z*torso_wx + 409.7*torso_z*torso_vz*torso_wx + 1.913*hip_2 + 162.1*torso_vx - 8.114*hip_2*torso_vx - 12*torso_z*ankle_4_vel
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
  policy_file: runs/ant_ap05_s1/policy.bin
  pooled:
    episodes: 30
    return_mean: -194.6748096
    return_std: 239.9845537
    mean_x_velocity: 0.03126938677
    mean_length: 1000
  std_of_seed_means: 4.915705701
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: -195.5113659
        return_std: 161.4694826
        mean_x_velocity: 0.02771513783
        mean_length: 1000
        returns: [-369.3976066, -208.4853637, -372.3756954, -36.98542014, -90.41148918, 34.89782506, -452.9786917, -46.8807961, -309.1129592, -103.3834624]
        x_velocities: [0.00851164253, 0.008393173341, 0.00992775688, 0.06706922538, 0.0497182975, 0.01465324054, 0.01344193406, 0.05197098667, 0.02619591132, 0.02726921009]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -188.2797954
        return_std: 257.6498204
        mean_x_velocity: 0.03067471317
        mean_length: 1000
        returns: [-52.65921239, 27.21053986, -322.4097031, -484.554727, 176.5530247, -18.01555522, -207.0242482, -97.77384949, -149.2108231, -754.9134001]
        x_velocities: [0.07968309356, 0.0129879477, 0.01115141319, 0.007064526887, 0.02656313834, 0.03555517358, 0.03270220584, 0.01244604559, 0.01860162225, 0.06999196479]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: -200.2332675
        return_std: 283.2833241
        mean_x_velocity: 0.03541830931
        mean_length: 1000
        returns: [-185.4024168, -11.68702628, -326.263393, -72.72610976, -240.6142914, -56.04842967, -925.7768836, -291.1822393, 209.4562398, -102.0881253]
        x_velocities: [0.0739412933, 0.009828994597, 0.008965132028, 0.0367597478, 0.02765590735, 0.120683734, 0.01120874249, 0.008539387082, 0.03220133883, 0.02439881561]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/ant_expert.bin
  pooled:
    episodes: 30
    return_mean: 3917.287149
    return_std: 1308.527169
    mean_x_velocity: 4.355190023
    mean_length: 900.6
  std_of_seed_means: 341.5534028
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3454.405322
        return_std: 1590.059424
        mean_x_velocity: 4.145288285
        mean_length: 844.3
        returns: [1290.036614, 4499.125944, 4573.688897, 4616.167964, 4398.650099, 4514.403568, 4342.467761, 767.0768909, 4495.368904, 1047.066581]
        x_velocities: [0.8051739005, 4.590640529, 4.720586069, 4.712740242, 4.529473474, 4.62307662, 4.453785264, 3.707499711, 4.618765415, 4.691141624]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 214, 1000, 229]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 4029.173049
        return_std: 1325.535181
        mean_x_velocity: 4.342969744
        mean_length: 904.6
        returns: [4416.690493, 4597.881494, 4684.493091, 4553.54149, 4460.385432, 3841.689211, 4445.116659, 4674.019203, 110.7516435, 4507.161773]
        x_velocities: [4.510911049, 4.714410483, 4.775936391, 4.624576217, 4.551267932, 3.843404991, 4.552738538, 4.786998099, 2.470781789, 4.598671948]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 46, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 4268.283076
        return_std: 708.11114
        mean_x_velocity: 4.577312041
        mean_length: 952.9
        returns: [4350.369507, 4593.006686, 4582.960101, 2201.214532, 4328.385974, 4315.787617, 4629.209341, 4275.569246, 4614.271416, 4792.056343]
        x_velocities: [4.450414161, 4.689505164, 4.724387448, 4.291836848, 4.439533174, 4.411121195, 4.732244428, 4.416820214, 4.726161299, 4.891096483]
        lengths: [1000, 1000, 1000, 529, 1000, 1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 150
  return_mean: 4082.627527
  return_std: 942.6007656
expert_reference: expert_demos
expert_return: 4082.627527
return_ratio: -0.04768370574
correlation:
  pearson: 0.9506911618
  pearson_without_learner: 0.9927192626
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4315.911937, 97430.0807, 1000]
    - [expert_policy_rollouts, 4563.197443, 103708.6397, 1000]
    - [expert_policy_rollouts, 4516.161573, 102329.5374, 1000]
    - [expert_policy_rollouts, 4520.276853, 101188.077, 1000]
    - [expert_policy_rollouts, 4370.431411, 99656.49592, 1000]
    - [expert_policy_rollouts, 4508.177402, 103039.865, 1000]
    - [expert_policy_rollouts, 4302.219049, 99159.33448, 1000]
    - [expert_policy_rollouts, 4429.066467, 102737.9091, 1000]
    - [expert_policy_rollouts, 4241.386668, 99690.44908, 1000]
    - [expert_policy_rollouts, 1339.202778, 31265.23698, 319]
    - [expert_policy_rollouts, 4311.148402, 98598.02939, 1000]
    - [expert_policy_rollouts, 3368.184566, 75592.34265, 747]
    - [expert_policy_rollouts, 4094.234938, 97276.20372, 1000]
    - [expert_policy_rollouts, 3540.47487, 80030.3825, 775]
    - [expert_policy_rollouts, 4512.503732, 102544.747, 1000]
    - [expert_policy_rollouts, 4614.189391, 103794.7273, 1000]
    - [expert_policy_rollouts, 4417.324154, 102342.5132, 1000]
    - [expert_policy_rollouts, 4564.037196, 102970.2885, 1000]
    - [expert_policy_rollouts, 4504.886234, 104225.4062, 1000]
    - [expert_policy_rollouts, 1934.389669, 45613.27237, 465]
    - [expert_policy_rollouts, 447.5616652, 11531.61394, 130]
    - [expert_policy_rollouts, 4201.047003, 99434.6653, 1000]
    - [expert_policy_rollouts, 4396.625769, 102232.3545, 1000]
    - [expert_policy_rollouts, 570.496517, 13523.24558, 136]
    - [expert_policy_rollouts, 4373.645484, 99805.02962, 1000]
    - [expert_policy_rollouts, 4469.325899, 103060.1946, 1000]
    - [expert_policy_rollouts, 3086.47385, 71156.24811, 715]
    - [expert_policy_rollouts, 4653.07835, 104067.8637, 1000]
    - [expert_policy_rollouts, 4574.91696, 104445.7625, 1000]
    - [expert_policy_rollouts, 4405.796619, 100624.2609, 1000]
    - [expert_policy_rollouts, 4669.394636, 104982.9637, 1000]
    - [expert_policy_rollouts, 4113.047238, 97376.8387, 1000]
    - [expert_policy_rollouts, 4407.030215, 101451.28, 1000]
    - [expert_policy_rollouts, 4541.982672, 102430.7767, 1000]
    - [expert_policy_rollouts, 4785.060271, 107552.5003, 1000]
    - [expert_policy_rollouts, 4540.063093, 103897.1224, 1000]
    - [expert_policy_rollouts, 4532.811046, 102724.6567, 1000]
    - [expert_policy_rollouts, 4414.427876, 101289.9047, 1000]
    - [expert_policy_rollouts, 4501.468974, 103383.9652, 1000]
    - [expert_policy_rollouts, 4643.214232, 103491.3475, 1000]
    - [expert_policy_rollouts, 4638.316551, 103970.3743, 1000]
    - [expert_policy_rollouts, 4677.38975, 104246.659, 1000]
    - [expert_policy_rollouts, 4484.199547, 101671.4278, 1000]
    - [expert_policy_rollouts, 4524.08172, 103924.5355, 1000]
    - [expert_policy_rollouts, 4380.939875, 101381.9948, 1000]
    - [expert_policy_rollouts, 4338.52342, 99371.28202, 1000]
    - [expert_policy_rollouts, 4343.510008, 100068.2407, 1000]
    - [expert_policy_rollouts, 4259.270295, 99188.13521, 1000]
    - [expert_policy_rollouts, 4585.108332, 103304.7586, 1000]
    - [expert_policy_rollouts, 4529.999263, 102693.9876, 1000]
    - [non_expert_demos, 560.291428, 34781.93422, 1000]
    - [non_expert_demos, 851.0480317, 34834.40301, 1000]
    - [non_expert_demos, 295.8808268, 35022.65701, 1000]
    - [non_expert_demos, 841.5335258, 34815.64983, 1000]
    - [non_expert_demos, 851.8970256, 34952.4668, 1000]
    - [non_expert_demos, 852.7809493, 34956.26582, 1000]
    - [non_expert_demos, 451.744037, 35231.95709, 1000]
    - [non_expert_demos, 824.6002671, 35146.95345, 1000]
    - [non_expert_demos, 842.6573053, 35058.40615, 1000]
    - [non_expert_demos, 825.3701471, 34832.15719, 1000]
    - [non_expert_demos, 839.8825528, 35028.41107, 1000]
    - [non_expert_demos, 813.6113791, 34751.883, 1000]
    - [non_expert_demos, 829.7060302, 34817.47292, 1000]
    - [non_expert_demos, 846.6551972, 34857.1467, 1000]
    - [non_expert_demos, 817.6618984, 35016.4357, 1000]
    - [non_expert_demos, 845.9031692, 35063.42391, 1000]
    - [non_expert_demos, 845.2692949, 34745.35382, 1000]
    - [non_expert_demos, 821.2874739, 34775.93561, 1000]
    - [non_expert_demos, 829.1927565, 34681.15648, 1000]
    - [non_expert_demos, 845.245289, 34837.43292, 1000]
    - [learner_rollouts, -50.2756864, 42657.8287, 1000]
    - [learner_rollouts, -495.4302253, 42432.28455, 1000]
    - [learner_rollouts, -133.8561655, 43027.81976, 1000]
    - [learner_rollouts, -314.7017579, 42531.06191, 1000]
    - [learner_rollouts, -34.24706785, 43336.77843, 1000]
    - [learner_rollouts, -86.23423799, 43463.92989, 1000]
    - [learner_rollouts, -4.193977971, 43102.59054, 1000]
    - [learner_rollouts, -101.1461413, 42513.91928, 1000]
    - [learner_rollouts, -27.02430427, 42548.66091, 1000]
    - [learner_rollouts, -38.49257473, 42529.86225, 1000]
    - [learner_rollouts, -37.14189347, 42852.97652, 1000]
    - [learner_rollouts, -47.91510387, 42969.18568, 1000]
    - [learner_rollouts, 273.6014802, 42892.84198, 1000]
    - [learner_rollouts, 215.191895, 42690.44196, 1000]
    - [learner_rollouts, -61.67552175, 42773.37566, 1000]
    - [learner_rollouts, -16.38911677, 43716.43819, 1000]
    - [learner_rollouts, -108.7956597, 43007.2881, 1000]
    - [learner_rollouts, -26.67987297, 43861.55069, 1000]
    - [learner_rollouts, -10.73772793, 42888.77307, 1000]
    - [learner_rollouts, -364.9998206, 42695.04782, 1000]
    - [learner_rollouts, -238.2910432, 43260.58283, 1000]
    - [learner_rollouts, -8.566264325, 43040.48611, 1000]
    - [learner_rollouts, -27.71406191, 44154.36425, 1000]
    - [learner_rollouts, -230.243274, 42494.04326, 1000]
    - [learner_rollouts, -96.70236444, 43334.21264, 1000]
    - [learner_rollouts, -97.26733094, 43142.59296, 1000]
    - [learner_rollouts, -585.7810227, 42617.40669, 1000]
    - [learner_rollouts, -336.3193884, 42551.49582, 1000]
    - [learner_rollouts, 54.60866062, 43294.08608, 1000]
    - [learner_rollouts, -492.1252261, 42790.35867, 1000]
    - [learner_rollouts, -34.20911724, 42917.07071, 1000]
    - [learner_rollouts, -327.5135711, 42728.8336, 1000]
    - [learner_rollouts, -128.3204978, 42494.54741, 1000]
    - [learner_rollouts, 60.39972472, 43074.47888, 1000]
    - [learner_rollouts, -45.48951291, 43250.38447, 1000]
    - [learner_rollouts, -85.17776882, 43365.00707, 1000]
    - [learner_rollouts, -182.8344308, 42782.97574, 1000]
    - [learner_rollouts, -25.70396178, 43419.24312, 1000]
    - [learner_rollouts, -87.13788696, 43218.36394, 1000]
    - [learner_rollouts, -2.762325702, 43137.77882, 1000]
    - [learner_rollouts, -25.42317072, 43314.41599, 1000]
    - [learner_rollouts, -3.057203787, 42916.92244, 1000]
    - [learner_rollouts, -305.538121, 42600.96684, 1000]
    - [learner_rollouts, 178.8191771, 43292.35717, 1000]
    - [learner_rollouts, -50.9910136, 42552.50508, 1000]
    - [learner_rollouts, 25.66520452, 43191.0079, 1000]
    - [learner_rollouts, -71.36858748, 43605.26711, 1000]
    - [learner_rollouts, -40.92689418, 43071.513, 1000]
    - [learner_rollouts, 27.5872369, 44036.59046, 1000]
    - [learner_rollouts, 7.224805575, 43540.75007, 1000]
    - [learner_rollouts, -35.62282927, 42834.18032, 1000]
    - [learner_rollouts, -509.3471541, 42804.38261, 1000]
    - [learner_rollouts, -275.1857501, 43055.15438, 1000]
    - [learner_rollouts, 51.76916981, 44124.88532, 1000]
    - [learner_rollouts, -549.8124147, 43003.92094, 1000]
    - [learner_rollouts, -26.17670092, 42570.52873, 1000]
    - [learner_rollouts, -5.029255927, 43697.95852, 1000]
    - [learner_rollouts, -26.39049321, 42675.91639, 1000]
    - [learner_rollouts, -23.89417434, 43172.40439, 1000]
    - [learner_rollouts, -160.9475177, 42654.61136, 1000]
    - [learner_rollouts, -497.8876696, 42654.67977, 1000]
    - [learner_rollouts, -324.6334037, 42700.40944, 1000]
    - [learner_rollouts, -111.2769724, 42567.17443, 1000]
    - [learner_rollouts, -505.2106159, 43130.87358, 1000]
    - [learner_rollouts, -519.6788446, 42586.30584, 1000]
    - [learner_rollouts, -682.7055723, 42748.60176, 1000]
    - [learner_rollouts, -97.89549739, 42583.90924, 1000]
    - [learner_rollouts, -561.7492903, 42621.98347, 1000]
    - [learner_rollouts, -509.0031579, 43017.76308, 1000]
    - [learner_rollouts, -63.09534421, 43450.81471, 1000]
    - [learner_rollouts, -272.0376471, 42910.31833, 1000]
    - [learner_rollouts, -517.9357153, 42570.40186, 1000]
    - [learner_rollouts, -34.84271395, 43112.93117, 1000]
    - [learner_rollouts, -76.11924137, 42696.96062, 1000]
    - [learner_rollouts, -63.56525991, 42756.93135, 1000]
    - [learner_rollouts, -64.38630126, 43128.09999, 1000]
    - [learner_rollouts, -36.98685394, 43808.43366, 1000]
    - [learner_rollouts, -43.87627603, 42883.74935, 1000]
    - [learner_rollouts, -318.3692668, 42772.32802, 1000]
    - [learner_rollouts, -502.5223754, 42584.02094, 1000]
wasserstein:
  w1: 1.295351487
  w2: 1.30944939
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 65.22231974

# treward evaluate --reward runs/ant_ap05_s0/reward.yaml --policy runs/ant_ap05_s0/policy.bin --bag ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
reward_expression: -3.856*ankle_3_vel + 0.5151*ankle_4_vel - 234.5*ankle_3_vel^2 + 86.71*ankle_3_vel*ankle_4_vel - 25.22*ankle_3_vel^2*ankle_4_vel - 17.46*ankle_1 + 0.0836*torso_vz + 0.8658*torso_wx + 10.38*ankle_1*torso_vz + 10.59*ankle_1*torso_wx + 139.7*torso_vz*torso_wx + 400.7*ankle_1*torso_vz*torso_wx + 92.12*torso_z + 0.0459*torso_z*torso_vz + 3.109*torso_z*torso_wx + 391*torso_z*torso_vz*torso_wx + 2.055*hip_2 + 162*torso_vx - 8.466*hip_2*torso_vx - 12.42*torso_z*ankle_4_vel
reward_parameters: 20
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
  policy_file: runs/ant_ap05_s0/policy.bin
  pooled:
    episodes: 30
    return_mean: -508.3767337
    return_std: 73.14103448
    mean_x_velocity: 0.04032678545
    mean_length: 1000
  std_of_seed_means: 2.395066916
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: -505.3184568
        return_std: 67.59715714
        mean_x_velocity: 0.04086099252
        mean_length: 1000
        returns: [-521.2375382, -693.8942088, -498.0143919, -473.0297401, -458.8064225, -487.0233188, -476.8433395, -489.2697191, -520.3877542, -434.6781346]
        x_velocities: [0.1111586522, 0.02096477083, 0.01574051048, 0.004100747557, 0.0262908347, 0.02651913069, 0.01192573884, 0.005209549375, 0.1233501025, 0.06334988808]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -511.1667151
        return_std: 50.54948412
        mean_x_velocity: 0.03803855211
        mean_length: 1000
        returns: [-481.5740468, -467.3291443, -514.1903225, -485.6393523, -474.763315, -587.5649548, -492.422402, -492.2155253, -628.1201131, -487.8479752]
        x_velocities: [0.01587125563, 0.02882285133, 0.01746590006, 0.002222811441, 0.01905886568, 0.08242211879, 0.01201853839, 0.1297331097, 0.07636259336, -0.003592523221]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: -508.6450291
        return_std: 94.37689199
        mean_x_velocity: 0.04208081171
        mean_length: 1000
        returns: [-517.8383113, -342.7995022, -455.3197027, -470.5139195, -667.3886882, -475.0745992, -677.6367749, -486.1151798, -524.3961309, -469.3674827]
        x_velocities: [0.1151314298, 0.02334402699, 0.02724022843, 0.01225624728, 0.04973490019, 0.02421735415, 0.01936935098, 0.0006172071316, 0.1231701633, 0.02572720887]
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
return_ratio: -0.1245219483
correlation:
  pearson: 0.9483942207
  pearson_without_learner: 0.9959409933
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4315.911937, 89668.81789, 1000]
    - [expert_policy_rollouts, 4563.197443, 95520.21676, 1000]
    - [expert_policy_rollouts, 4516.161573, 94166.67181, 1000]
    - [expert_policy_rollouts, 4520.276853, 93351.14869, 1000]
    - [expert_policy_rollouts, 4370.431411, 91639.36851, 1000]
    - [expert_policy_rollouts, 4508.177402, 94928.78487, 1000]
    - [expert_policy_rollouts, 4302.219049, 91080.98689, 1000]
    - [expert_policy_rollouts, 4429.066467, 94472.90903, 1000]
    - [expert_policy_rollouts, 4241.386668, 91496.30759, 1000]
    - [expert_policy_rollouts, 1339.202778, 28623.17533, 319]
    - [expert_policy_rollouts, 4311.148402, 90633.48922, 1000]
    - [expert_policy_rollouts, 3368.184566, 69723.08976, 747]
    - [expert_policy_rollouts, 4094.234938, 89109.59433, 1000]
    - [expert_policy_rollouts, 3540.47487, 73674.93174, 775]
    - [expert_policy_rollouts, 4512.503732, 94391.64469, 1000]
    - [expert_policy_rollouts, 4614.189391, 95829.78624, 1000]
    - [expert_policy_rollouts, 4417.324154, 94162.75239, 1000]
    - [expert_policy_rollouts, 4564.037196, 94871.53124, 1000]
    - [expert_policy_rollouts, 4504.886234, 95997.90466, 1000]
    - [expert_policy_rollouts, 1934.389669, 41821.46134, 465]
    - [expert_policy_rollouts, 447.5616652, 10392.09216, 130]
    - [expert_policy_rollouts, 4201.047003, 91009.57278, 1000]
    - [expert_policy_rollouts, 4396.625769, 94032.57572, 1000]
    - [expert_policy_rollouts, 570.496517, 12360.21195, 136]
    - [expert_policy_rollouts, 4373.645484, 91783.01549, 1000]
    - [expert_policy_rollouts, 4469.325899, 94908.01753, 1000]
    - [expert_policy_rollouts, 3086.47385, 65436.29751, 715]
    - [expert_policy_rollouts, 4653.07835, 96085.5664, 1000]
    - [expert_policy_rollouts, 4574.91696, 96257.47223, 1000]
    - [expert_policy_rollouts, 4405.796619, 92555.1465, 1000]
    - [expert_policy_rollouts, 4669.394636, 96842.41018, 1000]
    - [expert_policy_rollouts, 4113.047238, 89031.88795, 1000]
    - [expert_policy_rollouts, 4407.030215, 93258.67173, 1000]
    - [expert_policy_rollouts, 4541.982672, 94324.92235, 1000]
    - [expert_policy_rollouts, 4785.060271, 99246.19499, 1000]
    - [expert_policy_rollouts, 4540.063093, 95683.33668, 1000]
    - [expert_policy_rollouts, 4532.811046, 94584.83442, 1000]
    - [expert_policy_rollouts, 4414.427876, 93196.93233, 1000]
    - [expert_policy_rollouts, 4501.468974, 95261.96046, 1000]
    - [expert_policy_rollouts, 4643.214232, 95580.36447, 1000]
    - [expert_policy_rollouts, 4638.316551, 95850.83583, 1000]
    - [expert_policy_rollouts, 4677.38975, 96335.73608, 1000]
    - [expert_policy_rollouts, 4484.199547, 93691.95585, 1000]
    - [expert_policy_rollouts, 4524.08172, 95724.79394, 1000]
    - [expert_policy_rollouts, 4380.939875, 93173.63468, 1000]
    - [expert_policy_rollouts, 4338.52342, 91318.80881, 1000]
    - [expert_policy_rollouts, 4343.510008, 91916.75467, 1000]
    - [expert_policy_rollouts, 4259.270295, 91063.15371, 1000]
    - [expert_policy_rollouts, 4585.108332, 95167.86381, 1000]
    - [expert_policy_rollouts, 4529.999263, 94500.66161, 1000]
    - [non_expert_demos, 560.291428, 27545.22924, 1000]
    - [non_expert_demos, 851.0480317, 27630.7174, 1000]
    - [non_expert_demos, 295.8808268, 27742.36899, 1000]
    - [non_expert_demos, 841.5335258, 27591.13111, 1000]
    - [non_expert_demos, 851.8970256, 27717.1747, 1000]
    - [non_expert_demos, 852.7809493, 27731.9846, 1000]
    - [non_expert_demos, 451.744037, 27963.61785, 1000]
    - [non_expert_demos, 824.6002671, 27869.6133, 1000]
    - [non_expert_demos, 842.6573053, 27817.11986, 1000]
    - [non_expert_demos, 825.3701471, 27609.74083, 1000]
    - [non_expert_demos, 839.8825528, 27788.8437, 1000]
    - [non_expert_demos, 813.6113791, 27540.28479, 1000]
    - [non_expert_demos, 829.7060302, 27588.23325, 1000]
    - [non_expert_demos, 846.6551972, 27629.04357, 1000]
    - [non_expert_demos, 817.6618984, 27719.23511, 1000]
    - [non_expert_demos, 845.9031692, 27821.07697, 1000]
    - [non_expert_demos, 845.2692949, 27537.68672, 1000]
    - [non_expert_demos, 821.2874739, 27551.97462, 1000]
    - [non_expert_demos, 829.1927565, 27456.90253, 1000]
    - [non_expert_demos, 845.245289, 27612.22841, 1000]
    - [learner_rollouts, -484.588636, 34254.44888, 1000]
    - [learner_rollouts, -476.6204085, 34410.90236, 1000]
    - [learner_rollouts, -457.937392, 34736.30861, 1000]
    - [learner_rollouts, -490.4210095, 34327.11355, 1000]
    - [learner_rollouts, -630.3181971, 34290.58613, 1000]
    - [learner_rollouts, -353.8931849, 34506.487, 1000]
    - [learner_rollouts, -465.1793699, 34254.89978, 1000]
    - [learner_rollouts, -462.8618749, 34272.37366, 1000]
    - [learner_rollouts, -1424.087244, 11269.19522, 1000]
    - [learner_rollouts, -466.9402912, 34667.43817, 1000]
    - [learner_rollouts, -476.7672909, 34153.22513, 1000]
    - [learner_rollouts, -472.7853813, 34622.77414, 1000]
    - [learner_rollouts, -653.6228434, 33700.94598, 1000]
    - [learner_rollouts, -473.3691546, 34359.4075, 1000]
    - [learner_rollouts, -442.4144747, 35400.64469, 1000]
    - [learner_rollouts, -488.9799871, 34100.48626, 1000]
    - [learner_rollouts, -477.2268284, 34136.26457, 1000]
    - [learner_rollouts, -479.8306785, 34184.09188, 1000]
    - [learner_rollouts, -492.0046192, 33393.88865, 1000]
    - [learner_rollouts, -520.965141, 35913.37263, 1000]
    - [learner_rollouts, -629.0385616, 34898.26316, 1000]
    - [learner_rollouts, -502.9135354, 36480.20221, 1000]
    - [learner_rollouts, -455.2280358, 35345.02797, 1000]
    - [learner_rollouts, -470.0897768, 34479.79583, 1000]
    - [learner_rollouts, 118.286844, 33413.78591, 1000]
    - [learner_rollouts, -402.5228228, 34802.1884, 1000]
    - [learner_rollouts, -493.1455264, 36127.01751, 1000]
    - [learner_rollouts, -481.4446384, 34935.27804, 1000]
    - [learner_rollouts, -488.2726971, 35407.56181, 1000]
    - [learner_rollouts, -458.3177267, 34817.46485, 1000]
    - [learner_rollouts, -461.006956, 35044.81849, 1000]
    - [learner_rollouts, -325.2197009, 35037.28909, 1000]
    - [learner_rollouts, -506.3716307, 34350.23328, 1000]
    - [learner_rollouts, -534.1012739, 36136.90333, 1000]
    - [learner_rollouts, -481.5493312, 34238.07393, 1000]
    - [learner_rollouts, -507.5144838, 34299.3062, 1000]
    - [learner_rollouts, -475.1140206, 34583.91557, 1000]
    - [learner_rollouts, -669.8816746, 33005.34117, 1000]
    - [learner_rollouts, -500.2653262, 34463.37673, 1000]
    - [learner_rollouts, -665.7567739, 34227.32666, 1000]
    - [learner_rollouts, -1478.070027, 11120.39354, 1000]
    - [learner_rollouts, -513.1529674, 35128.25346, 1000]
    - [learner_rollouts, -485.6384226, 34224.63496, 1000]
    - [learner_rollouts, -478.4132891, 34494.30939, 1000]
    - [learner_rollouts, -411.7168606, 34077.10479, 1000]
    - [learner_rollouts, -500.7859257, 34622.92679, 1000]
    - [learner_rollouts, -494.5981105, 34654.08964, 1000]
    - [learner_rollouts, -487.3293983, 34243.10491, 1000]
    - [learner_rollouts, -527.566587, 36186.4173, 1000]
    - [learner_rollouts, -463.4419707, 34771.27568, 1000]
    - [learner_rollouts, -541.4410293, 35922.95118, 1000]
    - [learner_rollouts, -656.3566191, 33969.52337, 1000]
    - [learner_rollouts, -431.5214551, 34960.89585, 1000]
    - [learner_rollouts, -525.0523597, 35230.41518, 1000]
    - [learner_rollouts, -496.4388704, 34441.74393, 1000]
    - [learner_rollouts, -494.4665948, 36793.73583, 1000]
    - [learner_rollouts, -503.7890147, 36429.96966, 1000]
    - [learner_rollouts, -460.0430711, 36346.01393, 1000]
    - [learner_rollouts, -498.3047358, 36173.27672, 1000]
    - [learner_rollouts, -532.2912473, 36018.28366, 1000]
    - [learner_rollouts, -621.7068823, 34491.36477, 1000]
    - [learner_rollouts, -477.9747598, 34531.46199, 1000]
    - [learner_rollouts, -505.838594, 34392.25937, 1000]
    - [learner_rollouts, -476.5166423, 34819.68789, 1000]
    - [learner_rollouts, -623.0540086, 34698.36892, 1000]
    - [learner_rollouts, -488.7164099, 34223.14268, 1000]
    - [learner_rollouts, -638.9735137, 33029.51813, 1000]
    - [learner_rollouts, -526.5363472, 34357.14874, 1000]
    - [learner_rollouts, -501.9578605, 34508.47447, 1000]
    - [learner_rollouts, -490.8926809, 36097.15444, 1000]
    - [learner_rollouts, -510.7057474, 34757.21957, 1000]
    - [learner_rollouts, -647.5119644, 34341.21689, 1000]
    - [learner_rollouts, -488.964759, 34719.55847, 1000]
    - [learner_rollouts, -468.3430133, 34493.5481, 1000]
    - [learner_rollouts, -487.7125925, 34288.11746, 1000]
    - [learner_rollouts, -509.6934517, 35987.6204, 1000]
    - [learner_rollouts, -460.5580827, 34485.25361, 1000]
    - [learner_rollouts, -491.2674652, 34636.36589, 1000]
    - [learner_rollouts, -680.3646109, 33618.65717, 1000]
    - [learner_rollouts, -653.1161082, 33663.28044, 1000]
wasserstein:
  w1: 1.306748815
  w2: 1.319073694
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 113.2561976

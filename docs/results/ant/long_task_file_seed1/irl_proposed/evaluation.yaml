# treward evaluate --reward runs/ant_long_ext_task_file_seed1/reward.yaml --policy runs/ant_long_ext_task_file_seed1/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -7.478*ankle_3_vel + 0.9615*ankle_4_vel - 382.7*ankle_3_vel^2 + 211.3*ankle_3_vel*ankle_4_vel - 75.28*ankle_3_vel^2*ankle_4_vel - 20.63*ankle_1 + 0.01857*torso_vz + 1.239*torso_wx - 9.576*ankle_1*torso_vz - 45.09*ankle_1*torso_wx + 69.05*torso_vz*torso_wx - 59.74*ankle_1*torso_vz*torso_wx + 14.45*torso_z - 0.3564*torso_z*torso_vz - 0.4824*torso_z*torso_wx + 57.74*torso_z*torso_vz*torso_wx - 2.812*hip_2 + 203.6*torso_vx - 15.79*hip_2*torso_vx - 17.74*torso_z*ankle_4_vel + 17.68*torso_qw*hip_4*ankle_4 - 12.78*torso_qw*hip_2*ankle_4 + 96.62*torso_qz*ankle_2_vel*ankle_3_vel + 445.4*torso_qz*ankle_2_vel^2 + 15.19*hip_2*ankle_4*ankle_2_vel - 12.09*hip_2*ankle_3*ankle_2_vel + 80.15*ankle_2_vel^3 - 51.67*ankle_1_vel*ankle_2_vel^2
reward_parameters: 28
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
  policy_file: runs/ant_long_ext_task_file_seed1/policy.bin
  pooled:
    episodes: 30
    return_mean: 2856.326869
    return_std: 1404.115218
    mean_x_velocity: 3.085888154
    mean_length: 825.4
  std_of_seed_means: 627.8442637
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3314.239
        return_std: 998.4436931
        mean_x_velocity: 3.389684038
        mean_length: 865
        returns: [3895.740826, 2926.724758, 3934.266384, 3966.103372, 3789.713804, 3720.060584, 3866.4861, 2725.24494, 584.2982198, 3733.751017]
        x_velocities: [3.491474562, 3.398087235, 3.511296886, 3.519909756, 3.365033537, 3.278445677, 3.455178773, 3.345591247, 3.191541016, 3.340281691]
        lengths: [1000, 765, 1000, 1000, 1000, 1000, 1000, 722, 163, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3286.172739
        return_std: 1070.229982
        mean_x_velocity: 3.193549017
        mean_length: 910.5
        returns: [3729.975497, 3936.27528, 3870.506818, 3768.72094, 3794.515614, 3635.659928, 3671.868671, 2391.724441, 331.0983233, 3731.381876]
        x_velocities: [3.316096889, 3.489755737, 3.457110914, 3.358529709, 3.374756853, 3.231455654, 3.2616691, 2.201777097, 2.952929401, 3.291408815]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 105, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1968.568869
        return_std: 1609.276657
        mean_x_velocity: 2.674431408
        mean_length: 700.7
        returns: [1362.807912, 3744.401161, 3940.682526, -618.7442039, 3918.530879, 508.0503855, 265.7677481, 3540.3527, 1323.231162, 1700.608421]
        x_velocities: [0.8552445939, 3.319608214, 3.507673364, -0.1612714309, 3.483482648, 2.412099054, 3.37712832, 3.359400597, 3.246448262, 3.344500459]
        lengths: [1000, 1000, 1000, 1000, 1000, 182, 72, 937, 362, 454]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/ant_expert.bin
  pooled:
    episodes: 30
    return_mean: 3971.786667
    return_std: 1260.802853
    mean_x_velocity: 4.44235724
    mean_length: 893.8333333
  std_of_seed_means: 177.3782882
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 4123.129095
        return_std: 1295.192082
        mean_x_velocity: 4.542206494
        mean_length: 907.4
        returns: [4673.239951, 4418.721293, 4502.436824, 4494.263598, 4424.756253, 4491.066021, 4686.64126, 251.8876908, 4521.057298, 4767.220759]
        x_velocities: [4.766360795, 4.505217154, 4.59977049, 4.591398772, 4.526891506, 4.609735861, 4.786866448, 3.516068366, 4.633664397, 4.886091151]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 74, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 4069.367258
        return_std: 1326.044512
        mean_x_velocity: 4.408859417
        mean_length: 904.6
        returns: [4627.932662, 4294.048028, 4675.897827, 4554.978623, 4246.858779, 4607.629445, 4489.296593, 4525.95675, 110.7462966, 4560.32758]
        x_velocities: [4.755110561, 4.432256646, 4.787821658, 4.659059517, 4.36442976, 4.717197077, 4.580733726, 4.659234692, 2.470566588, 4.662183942]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 46, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3722.863648
        return_std: 1112.908692
        mean_x_velocity: 4.376005811
        mean_length: 869.5
        returns: [4353.910998, 2232.39073, 1672.717601, 4604.761616, 4699.860615, 4577.386687, 2943.9527, 2877.836417, 4881.114456, 4384.704665]
        x_velocities: [4.468562544, 1.948925682, 4.604459881, 4.697922397, 4.786643065, 4.699393628, 4.557434541, 4.51137744, 4.992246964, 4.493091964]
        lengths: [1000, 1000, 374, 1000, 1000, 1000, 665, 656, 1000, 1000]
expert_demos:
  episodes: 150
  return_mean: 4082.627527
  return_std: 942.6007656
expert_reference: expert_demos
expert_return: 4082.627527
return_ratio: 0.6996295524
learned_return_gap: 25483.78882
correlation:
  pearson: 0.9521209495
  pearson_without_learner: 0.9910099341
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4553.864711, 78866.29319, 1000]
    - [expert_policy_rollouts, 4618.571769, 80384.0018, 1000]
    - [expert_policy_rollouts, 4713.150117, 82181.47095, 1000]
    - [expert_policy_rollouts, 4584.819919, 78935.19513, 1000]
    - [expert_policy_rollouts, 3115.990905, 51414.61784, 1000]
    - [expert_policy_rollouts, 4323.493769, 75023.1553, 1000]
    - [expert_policy_rollouts, 1426.172141, 24544.30868, 344]
    - [expert_policy_rollouts, 4687.118011, 80667.86287, 1000]
    - [expert_policy_rollouts, 4526.001707, 77842.42931, 1000]
    - [expert_policy_rollouts, 4421.071121, 76981.5978, 1000]
    - [expert_policy_rollouts, 4721.75916, 81797.5159, 1000]
    - [expert_policy_rollouts, 4462.975749, 77255.74997, 1000]
    - [expert_policy_rollouts, 4487.33758, 77650.31096, 1000]
    - [expert_policy_rollouts, 4743.405292, 82037.04384, 1000]
    - [expert_policy_rollouts, 1663.398642, 28441.88432, 415]
    - [expert_policy_rollouts, 4503.060514, 77586.73032, 1000]
    - [expert_policy_rollouts, 4874.589955, 84712.00552, 1000]
    - [expert_policy_rollouts, 4596.771937, 79650.61677, 1000]
    - [expert_policy_rollouts, 4438.499485, 77782.09427, 1000]
    - [expert_policy_rollouts, 4386.935092, 75716.704, 1000]
    - [expert_policy_rollouts, 4715.277705, 81912.6948, 1000]
    - [expert_policy_rollouts, 4710.338422, 81697.67948, 1000]
    - [expert_policy_rollouts, 4475.328624, 77397.41622, 1000]
    - [expert_policy_rollouts, 4564.392425, 78983.51261, 1000]
    - [expert_policy_rollouts, 4239.173107, 72903.55645, 1000]
    - [expert_policy_rollouts, 4559.725431, 79144.35588, 1000]
    - [expert_policy_rollouts, 4430.643557, 76939.2135, 1000]
    - [expert_policy_rollouts, 4546.42194, 78159.32991, 1000]
    - [expert_policy_rollouts, 4338.351627, 75063.26663, 1000]
    - [expert_policy_rollouts, 4547.180916, 78870.36909, 1000]
    - [expert_policy_rollouts, 4686.01603, 81112.04653, 1000]
    - [expert_policy_rollouts, 4269.014017, 73646.36251, 1000]
    - [expert_policy_rollouts, 4401.10552, 76177.12399, 1000]
    - [expert_policy_rollouts, 4451.760018, 76598.93677, 1000]
    - [expert_policy_rollouts, 4457.259455, 76789.46844, 1000]
    - [expert_policy_rollouts, 4158.123039, 72253.97744, 1000]
    - [expert_policy_rollouts, 4537.628368, 78847.57468, 1000]
    - [expert_policy_rollouts, 4385.821469, 76282.10005, 1000]
    - [expert_policy_rollouts, 4428.636578, 76847.66394, 1000]
    - [expert_policy_rollouts, 4426.368508, 76502.3223, 1000]
    - [expert_policy_rollouts, 4567.278251, 79599.806, 1000]
    - [expert_policy_rollouts, 4564.998239, 79082.14384, 1000]
    - [expert_policy_rollouts, 4654.572562, 81028.06355, 1000]
    - [expert_policy_rollouts, 1063.799356, 18153.93614, 252]
    - [expert_policy_rollouts, 2925.405078, 43063.11636, 1000]
    - [expert_policy_rollouts, 4642.035398, 80219.01819, 1000]
    - [expert_policy_rollouts, 4451.679536, 76764.38376, 1000]
    - [expert_policy_rollouts, 4328.118637, 74720.18723, 1000]
    - [expert_policy_rollouts, 4492.387946, 77515.36578, 1000]
    - [expert_policy_rollouts, 4689.797765, 80948.25822, 1000]
    - [non_expert_demos, 560.291428, -7546.683835, 1000]
    - [non_expert_demos, 851.0480317, -14579.37519, 1000]
    - [non_expert_demos, 295.8808268, -7638.711827, 1000]
    - [non_expert_demos, 841.5335258, -14632.21938, 1000]
    - [non_expert_demos, 851.8970256, -14328.63453, 1000]
    - [non_expert_demos, 852.7809493, -14519.13418, 1000]
    - [non_expert_demos, 451.744037, -8011.571918, 1000]
    - [non_expert_demos, 824.6002671, -13849.68629, 1000]
    - [non_expert_demos, 842.6573053, -14360.75132, 1000]
    - [non_expert_demos, 825.3701471, -14103.57976, 1000]
    - [non_expert_demos, 839.8825528, -14037.14882, 1000]
    - [non_expert_demos, 813.6113791, -14217.53136, 1000]
    - [non_expert_demos, 829.7060302, -14391.71621, 1000]
    - [non_expert_demos, 846.6551972, -14673.13772, 1000]
    - [non_expert_demos, 817.6618984, -14264.86728, 1000]
    - [non_expert_demos, 845.9031692, -14067.16323, 1000]
    - [non_expert_demos, 845.2692949, -14761.80561, 1000]
    - [non_expert_demos, 821.2874739, -14689.86354, 1000]
    - [non_expert_demos, 829.1927565, -14514.09645, 1000]
    - [non_expert_demos, 845.245289, -14499.15011, 1000]
    - [learner_rollouts, 3728.806369, 55131.53575, 1000]
    - [learner_rollouts, 199.3984327, 2921.654919, 66]
    - [learner_rollouts, 3049.760252, 45141.16449, 853]
    - [learner_rollouts, 3783.879538, 56040.64484, 1000]
    - [learner_rollouts, 3759.394005, 55773.50149, 1000]
    - [learner_rollouts, 1525.642276, 22564.20025, 418]
    - [learner_rollouts, 3770.578644, 56153.92239, 1000]
    - [learner_rollouts, 3732.727186, 55358.1508, 1000]
    - [learner_rollouts, 3856.247527, 57259.2771, 1000]
    - [learner_rollouts, 3808.473711, 56243.76605, 1000]
    - [learner_rollouts, 3010.966954, 44559.65364, 849]
    - [learner_rollouts, 934.7943149, 13830.34498, 260]
    - [learner_rollouts, 599.3715063, 9038.975449, 172]
    - [learner_rollouts, 1099.426031, 16201.05823, 295]
    - [learner_rollouts, 3851.117444, 57339.99834, 1000]
    - [learner_rollouts, 3451.965578, 51261.26385, 922]
    - [learner_rollouts, 2772.010991, 41043.28782, 720]
    - [learner_rollouts, 202.3832232, 2918.018841, 59]
    - [learner_rollouts, 3911.565257, 57945.8095, 1000]
    - [learner_rollouts, 1247.469208, 18559.10109, 342]
    - [learner_rollouts, 501.690877, 7313.879062, 145]
    - [learner_rollouts, 2553.165315, 43355.77918, 827]
    - [learner_rollouts, 2739.612049, 40819.8814, 738]
    - [learner_rollouts, 3938.817725, 58373.97954, 1000]
    - [learner_rollouts, 1098.502726, 15953.09726, 342]
    - [learner_rollouts, 89.18598612, 1301.362688, 36]
    - [learner_rollouts, 3409.547238, 50374.40129, 917]
    - [learner_rollouts, 2035.357992, 29892.11116, 565]
    - [learner_rollouts, 3859.793089, 57561.92782, 1000]
    - [learner_rollouts, 3724.763129, 55615.31411, 1000]
    - [learner_rollouts, -546.8228868, 48217.25118, 1000]
    - [learner_rollouts, 3761.897862, 56008.16799, 1000]
    - [learner_rollouts, 1416.582892, 21012.55794, 391]
    - [learner_rollouts, 173.6265676, 2332.176446, 65]
    - [learner_rollouts, 3631.588486, 53212.64271, 1000]
    - [learner_rollouts, 880.3688936, 12652.60459, 281]
    - [learner_rollouts, 72.10345549, 1090.87366, 29]
    - [learner_rollouts, 3231.852202, 47293.79357, 1000]
    - [learner_rollouts, 3744.6377, 55631.22767, 1000]
    - [learner_rollouts, 978.397018, 14424.35528, 268]
    - [learner_rollouts, 878.0921342, 13109.94315, 235]
    - [learner_rollouts, 3210.346358, 47463.29562, 855]
    - [learner_rollouts, 2031.127797, 30256.54894, 517]
    - [learner_rollouts, 3726.692881, 55340.00204, 1000]
    - [learner_rollouts, 1904.517996, 28240.81121, 503]
    - [learner_rollouts, 835.7973902, 12319.3696, 227]
    - [learner_rollouts, 2030.74567, 30190.64568, 528]
    - [learner_rollouts, 3222.070499, 47745.40549, 1000]
    - [learner_rollouts, 2767.345485, 41403.2614, 713]
    - [learner_rollouts, 1776.971562, 26438.57354, 473]
    - [learner_rollouts, 2040.853479, 30266.19122, 569]
    - [learner_rollouts, 3903.859564, 58058.98078, 1000]
    - [learner_rollouts, 3738.037808, 55720.12597, 987]
    - [learner_rollouts, 3173.283236, 47323.49754, 812]
    - [learner_rollouts, 3822.911982, 56446.70387, 1000]
    - [learner_rollouts, 1131.33833, 17065.7744, 291]
    - [learner_rollouts, 3809.581806, 56235.82725, 1000]
    - [learner_rollouts, 3913.722426, 58657.84456, 1000]
    - [learner_rollouts, 3338.118565, 49635.44636, 861]
    - [learner_rollouts, 3796.06405, 55976.56036, 1000]
    - [learner_rollouts, 3811.713178, 56855.96511, 1000]
    - [learner_rollouts, 488.9972174, 7290.024604, 135]
    - [learner_rollouts, 1841.335854, 27130.61343, 493]
    - [learner_rollouts, 3146.053448, 52851.77971, 1000]
    - [learner_rollouts, 1257.562576, 18339.0786, 346]
    - [learner_rollouts, 491.9903241, 7184.805614, 149]
    - [learner_rollouts, 168.8236072, 2425.85982, 60]
    - [learner_rollouts, 3822.486749, 56417.55101, 1000]
    - [learner_rollouts, 2482.457115, 36815.47826, 626]
    - [learner_rollouts, 2394.779285, 35287.11534, 646]
    - [learner_rollouts, 1335.779464, 20484.61455, 366]
    - [learner_rollouts, 3677.711807, 54393.0917, 1000]
    - [learner_rollouts, 3759.1002, 55314.91772, 1000]
    - [learner_rollouts, 368.5456363, 5347.163226, 121]
    - [learner_rollouts, 1671.33282, 24443.86672, 458]
    - [learner_rollouts, 3772.97589, 56142.74765, 1000]
    - [learner_rollouts, 3747.102144, 55796.29808, 1000]
    - [learner_rollouts, 3703.334404, 54981.19393, 1000]
    - [learner_rollouts, 3800.911167, 56194.92468, 1000]
    - [learner_rollouts, 3613.810664, 53150.8876, 1000]
wasserstein:
  w1: 0.9289129929
  w2: 0.9721185479
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 24762
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 40.15587738

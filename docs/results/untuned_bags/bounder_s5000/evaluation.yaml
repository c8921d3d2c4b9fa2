# treward evaluate --reward runs/bounder_s5000/reward.yaml --policy runs/bounder_s5000/policy.bin --bag robots/bounder/bounder_s5000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: bounder
task_file: examples/robots/bounder_description/config/bounder.yaml
ground_truth: true
reward_expression: 0.3593*back_left_knee - 1.923*back_left_knee^2 + 0.3578*front_right_hip - 0.7928*front_right_hip^2 - 0.8973*front_right_hip*back_left_knee + 0.2023*front_right_hip^2*back_left_knee - 0.2812*back_left_knee^3 + 1.616*back_right_knee - 0.4079*front_right_hip*back_right_knee + 2.471*front_right_hip^2*back_right_knee + 1.081*back_right_knee^2 - 0.2142*back_right_knee^3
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
  policy_file: runs/bounder_s5000/policy.bin
  pooled:
    episodes: 30
    return_mean: -114.219077
    return_std: 2.044824298
    mean_x_velocity: 0.001747361135
    mean_length: 1000
  std_of_seed_means: 0.08706560167
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: -114.106937
        return_std: 1.448540533
        mean_x_velocity: 0.00181573863
        mean_length: 1000
        returns: [-111.9312071, -113.5276419, -112.8499421, -113.2742864, -116.589508, -113.4821973, -113.1167529, -114.8575248, -115.3092275, -116.1310819]
        x_velocities: [0.004091469563, 0.002239115536, 0.002896055516, 0.002755685081, -0.0005365826203, 0.002359904884, 0.002705553364, 0.00113771946, 0.0006708650615, -0.0001623995421]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: -114.2311118
        return_std: 2.80256606
        mean_x_velocity: 0.001828202612
        mean_length: 1000
        returns: [-115.1008197, -116.1989288, -113.1911565, -106.9140116, -117.3570409, -113.1833211, -113.3245926, -116.5334895, -114.9302391, -115.5775182]
        x_velocities: [0.001114799661, -0.0003490404915, 0.002597796215, 0.01037578676, -0.001400102147, 0.002689174489, 0.002649553207, -0.0007327251092, 0.0008745000455, 0.0004622834914]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: -114.3191821
        return_std: 1.602663962
        mean_x_velocity: 0.001598142162
        mean_length: 1000
        returns: [-115.5542743, -112.2838431, -113.3623926, -112.4270705, -114.908786, -115.5994496, -117.692264, -114.6771536, -113.093825, -113.5927627]
        x_velocities: [0.0005090817945, 0.003746140104, 0.002398404543, 0.003444257699, 0.001179967512, 0.0003808356556, -0.001854216452, 0.001194376831, 0.002669942963, 0.00231263097]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: examples/robots/bounder_description/config/bounder_expert.bin
  pooled:
    episodes: 30
    return_mean: 3650.926225
    return_std: 441.0889408
    mean_x_velocity: 3.959259937
    mean_length: 1000
  std_of_seed_means: 109.5034223
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3720.765509
        return_std: 55.73711786
        mean_x_velocity: 4.00153226
        mean_length: 1000
        returns: [3725.963943, 3678.208351, 3726.156396, 3753.283455, 3692.598629, 3856.201507, 3635.04117, 3685.333625, 3739.93097, 3714.937048]
        x_velocities: [4.006258523, 3.958850188, 4.008053791, 4.033325833, 3.973509821, 4.137011354, 3.914490274, 3.966133478, 4.023364905, 3.994324434]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3735.70769
        return_std: 37.02687475
        mean_x_velocity: 4.016372478
        mean_length: 1000
        returns: [3731.438436, 3755.271632, 3764.651097, 3697.678237, 3803.13512, 3774.921557, 3679.190908, 3695.626586, 3725.573143, 3729.590187]
        x_velocities: [4.012127791, 4.036453002, 4.046549357, 3.978984155, 4.084344877, 4.055392746, 3.959211524, 3.975407989, 4.004987726, 4.010265615]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 3496.305476
        return_std: 737.0398543
        mean_x_velocity: 3.859875072
        mean_length: 1000
        returns: [3815.798935, 1294.167779, 3657.262598, 3627.537375, 3765.44726, 3770.840785, 3694.357014, 3802.250076, 3697.974279, 3837.418659]
        x_velocities: [4.099052094, 2.402542908, 3.936853498, 3.905574002, 4.044638816, 4.052037986, 3.976285331, 4.084449146, 3.979164886, 4.118152055]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_reference: expert_policy
expert_return: 3650.926225
return_ratio: -0.03128495892
learned_return_gap: 206.9765092
correlation:
  pearson: 0.9992179807
  pearson_without_learner: -0.1730792241
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    learner_rollouts: 100
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3753.438867, 1111.112612, 1000]
    - [expert_policy_rollouts, 3741.245196, 1118.313339, 1000]
    - [expert_policy_rollouts, 3796.403653, 1118.742073, 1000]
    - [expert_policy_rollouts, 3628.736007, 1125.469318, 1000]
    - [expert_policy_rollouts, 3744.769974, 1124.711465, 1000]
    - [expert_policy_rollouts, 3789.616461, 1122.174641, 1000]
    - [expert_policy_rollouts, 3690.768454, 1112.893424, 1000]
    - [expert_policy_rollouts, 3756.534538, 1120.576169, 1000]
    - [expert_policy_rollouts, 3613.972319, 1117.812868, 1000]
    - [expert_policy_rollouts, 3755.74318, 1123.561689, 1000]
    - [expert_policy_rollouts, 3716.42568, 1110.218822, 1000]
    - [expert_policy_rollouts, 3718.106421, 1114.536587, 1000]
    - [expert_policy_rollouts, 3764.606204, 1112.942191, 1000]
    - [expert_policy_rollouts, 3740.885747, 1114.200974, 1000]
    - [expert_policy_rollouts, 3843.416859, 1121.423074, 1000]
    - [expert_policy_rollouts, 3756.666282, 1118.038762, 1000]
    - [expert_policy_rollouts, 3687.391492, 1121.691845, 1000]
    - [expert_policy_rollouts, 3800.829224, 1124.879068, 1000]
    - [expert_policy_rollouts, 3747.596568, 1115.491812, 1000]
    - [expert_policy_rollouts, 3794.476267, 1114.358724, 1000]
    - [expert_policy_rollouts, 3652.028316, 1115.048992, 1000]
    - [expert_policy_rollouts, 3858.470539, 1111.538545, 1000]
    - [expert_policy_rollouts, 3637.071262, 1115.207342, 1000]
    - [expert_policy_rollouts, 3687.854104, 1119.914287, 1000]
    - [expert_policy_rollouts, 3774.110453, 1119.218695, 1000]
    - [expert_policy_rollouts, 3699.558544, 1118.950251, 1000]
    - [expert_policy_rollouts, 3708.009785, 1118.327056, 1000]
    - [expert_policy_rollouts, 3760.876695, 1125.233906, 1000]
    - [expert_policy_rollouts, 3767.214773, 1120.630811, 1000]
    - [expert_policy_rollouts, 3601.881348, 1125.514203, 1000]
    - [expert_policy_rollouts, 3795.898248, 1115.554081, 1000]
    - [expert_policy_rollouts, 3689.658693, 1111.540195, 1000]
    - [expert_policy_rollouts, 3686.942365, 1117.836186, 1000]
    - [expert_policy_rollouts, 3757.606124, 1121.915912, 1000]
    - [expert_policy_rollouts, 3746.069258, 1122.398741, 1000]
    - [expert_policy_rollouts, 3744.512177, 1121.108335, 1000]
    - [expert_policy_rollouts, 3755.935632, 1126.096835, 1000]
    - [expert_policy_rollouts, 3753.666212, 1114.316416, 1000]
    - [expert_policy_rollouts, 3716.267782, 1112.479193, 1000]
    - [expert_policy_rollouts, 3741.786174, 1118.903745, 1000]
    - [expert_policy_rollouts, 3841.243582, 1107.024801, 1000]
    - [expert_policy_rollouts, 3833.589847, 1119.643683, 1000]
    - [expert_policy_rollouts, 3820.585559, 1114.591211, 1000]
    - [expert_policy_rollouts, 3411.396208, 1123.629472, 1000]
    - [expert_policy_rollouts, 3763.269751, 1128.64388, 1000]
    - [expert_policy_rollouts, 3714.550589, 1118.444734, 1000]
    - [expert_policy_rollouts, 3747.198373, 1123.319279, 1000]
    - [expert_policy_rollouts, 3708.873252, 1119.091416, 1000]
    - [expert_policy_rollouts, 3838.745346, 1120.240443, 1000]
    - [expert_policy_rollouts, 3693.438366, 1122.973223, 1000]
    - [learner_rollouts, -117.6217273, 909.153536, 1000]
    - [learner_rollouts, -114.1052622, 908.8499489, 1000]
    - [learner_rollouts, -122.2715361, 909.5410971, 1000]
    - [learner_rollouts, -115.2357012, 909.3190769, 1000]
    - [learner_rollouts, -115.8470407, 908.9938743, 1000]
    - [learner_rollouts, -114.0943562, 908.9543394, 1000]
    - [learner_rollouts, -112.8767457, 909.5106933, 1000]
    - [learner_rollouts, -116.141434, 909.0789421, 1000]
    - [learner_rollouts, -113.590754, 909.0551929, 1000]
    - [learner_rollouts, -112.8205056, 909.0743403, 1000]
    - [learner_rollouts, -113.5025086, 909.3509998, 1000]
    - [learner_rollouts, -115.062429, 909.0883322, 1000]
    - [learner_rollouts, -114.1155173, 909.2832418, 1000]
    - [learner_rollouts, -115.3672935, 908.9009341, 1000]
    - [learner_rollouts, -112.228506, 909.4067602, 1000]
    - [learner_rollouts, -114.2022026, 909.3571837, 1000]
    - [learner_rollouts, -114.1385107, 908.9495015, 1000]
    - [learner_rollouts, -113.7458723, 909.3434984, 1000]
    - [learner_rollouts, -113.7104414, 909.27271, 1000]
    - [learner_rollouts, -113.7880477, 909.3848082, 1000]
    - [learner_rollouts, -113.4592036, 909.1786851, 1000]
    - [learner_rollouts, -113.3528639, 909.5381812, 1000]
    - [learner_rollouts, -115.9816861, 908.9196023, 1000]
    - [learner_rollouts, -113.504635, 909.6119849, 1000]
    - [learner_rollouts, -112.3419632, 909.5886249, 1000]
    - [learner_rollouts, -113.2731736, 909.3106174, 1000]
    - [learner_rollouts, -114.0171896, 908.8902667, 1000]
    - [learner_rollouts, -113.3075463, 909.5251359, 1000]
    - [learner_rollouts, -112.4940021, 909.3617698, 1000]
    - [learner_rollouts, -119.1673668, 909.5662836, 1000]
    - [learner_rollouts, -114.5078265, 909.572994, 1000]
    - [learner_rollouts, -118.4912229, 909.7725878, 1000]
    - [learner_rollouts, -114.8493458, 909.3575731, 1000]
    - [learner_rollouts, -110.5240139, 909.4291281, 1000]
    - [learner_rollouts, -112.902566, 909.3444201, 1000]
    - [learner_rollouts, -112.775519, 908.9137203, 1000]
    - [learner_rollouts, -113.7200322, 909.1581876, 1000]
    - [learner_rollouts, -110.86513, 909.4049069, 1000]
    - [learner_rollouts, -110.317305, 909.1700606, 1000]
    - [learner_rollouts, -114.1523266, 909.1890365, 1000]
    - [learner_rollouts, -111.8723203, 908.7949549, 1000]
    - [learner_rollouts, -114.3321683, 909.0627447, 1000]
    - [learner_rollouts, -115.8001474, 909.1247716, 1000]
    - [learner_rollouts, -116.470109, 909.319489, 1000]
    - [learner_rollouts, -115.2028096, 909.0922391, 1000]
    - [learner_rollouts, -113.9066958, 909.066619, 1000]
    - [learner_rollouts, -113.8214451, 909.0261749, 1000]
    - [learner_rollouts, -113.769011, 908.8786325, 1000]
    - [learner_rollouts, -110.3023009, 909.3407966, 1000]
    - [learner_rollouts, -112.0750114, 909.2662494, 1000]
    - [learner_rollouts, -113.7509476, 909.2193892, 1000]
    - [learner_rollouts, -118.6361902, 908.3753505, 1000]
    - [learner_rollouts, -112.595689, 909.3865782, 1000]
    - [learner_rollouts, -116.3371745, 908.8493083, 1000]
    - [learner_rollouts, -113.4363486, 909.1113007, 1000]
    - [learner_rollouts, -118.2432187, 908.5257964, 1000]
    - [learner_rollouts, -113.7894767, 909.190664, 1000]
    - [learner_rollouts, -114.3294672, 909.0958286, 1000]
    - [learner_rollouts, -114.540834, 909.072096, 1000]
    - [learner_rollouts, -113.2801087, 909.0983915, 1000]
    - [learner_rollouts, -121.9751388, 909.3651957, 1000]
    - [learner_rollouts, -113.9835326, 908.9453851, 1000]
    - [learner_rollouts, -118.1564572, 909.1487484, 1000]
    - [learner_rollouts, -117.9111415, 909.0284876, 1000]
    - [learner_rollouts, -112.7271868, 909.1651212, 1000]
    - [learner_rollouts, -113.675895, 909.1059887, 1000]
    - [learner_rollouts, -117.092994, 908.5879591, 1000]
    - [learner_rollouts, -114.0812591, 909.064927, 1000]
    - [learner_rollouts, -113.5509546, 909.1481741, 1000]
    - [learner_rollouts, -119.3952363, 909.7155215, 1000]
    - [learner_rollouts, -115.2890327, 909.0828295, 1000]
    - [learner_rollouts, -114.6130742, 909.2384936, 1000]
    - [learner_rollouts, -115.9989474, 908.789572, 1000]
    - [learner_rollouts, -116.8073753, 909.0572697, 1000]
    - [learner_rollouts, -112.4868508, 909.8294436, 1000]
    - [learner_rollouts, -115.0846359, 909.0256115, 1000]
    - [learner_rollouts, -114.1524122, 909.2443004, 1000]
    - [learner_rollouts, -113.4751879, 909.4193896, 1000]
    - [learner_rollouts, -118.8384316, 909.8463555, 1000]
    - [learner_rollouts, -116.4650702, 908.9506485, 1000]
    - [learner_rollouts, -113.317958, 909.2320053, 1000]
    - [learner_rollouts, -112.7445856, 908.8430752, 1000]
    - [learner_rollouts, -118.6767661, 908.4828127, 1000]
    - [learner_rollouts, -117.031202, 909.1710333, 1000]
    - [learner_rollouts, -119.9384057, 908.7046228, 1000]
    - [learner_rollouts, -112.0179121, 909.1469188, 1000]
    - [learner_rollouts, -113.8920038, 909.3472291, 1000]
    - [learner_rollouts, -114.303024, 908.9557277, 1000]
    - [learner_rollouts, -113.0084641, 909.1297561, 1000]
    - [learner_rollouts, -115.5807091, 909.2717833, 1000]
    - [learner_rollouts, -115.1312826, 909.1199787, 1000]
    - [learner_rollouts, -114.0946807, 909.429932, 1000]
    - [learner_rollouts, -114.5372282, 908.8251159, 1000]
    - [learner_rollouts, -115.0731982, 908.8677427, 1000]
    - [learner_rollouts, -114.1194, 909.3842385, 1000]
    - [learner_rollouts, -114.3674035, 908.9674362, 1000]
    - [learner_rollouts, -116.5279831, 908.7828632, 1000]
    - [learner_rollouts, -113.9870027, 909.5702525, 1000]
    - [learner_rollouts, -113.4516401, 908.9283711, 1000]
    - [learner_rollouts, -113.8152587, 908.9076345, 1000]
wasserstein:
  w1: 1.032947471
  w2: 1.08559737
  states_per_set: 1000
  expert_states_available: 49824
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.00 x the demos' distance per episode (rootx_vel 0.00, the demos' 4.00), below 0.80; largest gap rootx_vel 5.59 spreads, beyond 2.00: it moves otherwise than the demos; next front_right_knee 2.64, rootz 1.99; demos against demos 0.03"
  largest_gap: 5.585163642
  largest_gap_state: rootx_vel
  mean_gap: 1.035932889
  demos_against_demos_gap: 0.03259843446
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 996.48
  length_ratio: 1.003532434
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 4.001358172
  speed: 0.001762798927
  progress_ratio: 0.0004421063604
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rootx_vel, 5.585163642, 0.001762798927, 4.001358172, 0.7161109509]
    - [front_right_knee, 2.643739356, -1.265877135, -1.596991004, 0.1262698172]
    - [rootz, 1.992646422, -0.194533508, -0.07966674557, 0.05765551543]
    - [rooty, 1.237852581, 0.1344887413, 0.008182152709, 0.1117766212]
    - [back_left_hip, 1.081603766, -1.002817857, -0.2407364348, 0.7435825873]
    - [front_right_hip, 0.9204862131, -0.4725455819, -0.1202723545, 0.8483132099]
    - [back_left_knee, 0.9035543483, 1.608624746, 1.058535822, 0.6656317108]
    - [rootz_vel, 0.8172464567, -0.004901785488, -0.001450381495, 0.6696231545]
    - [back_left_hip_vel, 0.810323142, -0.02801763119, 0.1245223439, 17.21914665]
    - [rooty_vel, 0.7951692559, 0.003709862061, -0.001107480123, 1.573917309]
    - [front_right_hip_vel, 0.7571041349, -0.01087926234, 0.3921315623, 16.96584242]
    - [back_left_knee_vel, 0.723367106, 0.0369818026, -0.4226247623, 16.87916184]
    - [back_right_hip, 0.6974756607, -1.00013869, -0.7706808378, 0.3733582851]
    - [back_right_hip_vel, 0.6240175395, -0.01685612026, 0.07154378556, 9.008892214]
    - [front_right_knee_vel, 0.3434229822, -0.03878281256, -0.2870040372, 4.378749867]
    - [front_left_hip_vel, 0.337053882, 0.02529914804, -0.02603389985, 2.848229019]
    - [front_left_knee_vel, 0.3262865667, -0.0003410476153, -0.06803064893, 5.287017502]
    - [back_right_knee_vel, 0.3126268818, 0.02934482419, -0.04832121613, 3.451819909]
    - [front_left_hip, 0.3104826249, 1.002046251, 0.9840625602, 0.08749643859]
    - [front_left_knee, 0.2975688521, 0.1959249831, 0.1490091974, 0.2299737575]
    - [back_right_knee, 0.2373992445, 1.608661048, 1.590347893, 0.120322257]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.10 x the demos' distance per episode (rootx_vel 0.40, the demos' 4.00), below 0.80; largest gap back_right_knee 5.18 spreads, beyond 2.00: it moves otherwise than the demos; next rootx_vel 5.03, front_right_knee 3.81; demos against demos 0.03"
  largest_gap: 5.176699259
  largest_gap_state: back_right_knee
  mean_gap: 1.592325028
  demos_against_demos_gap: 0.03259843446
  gap_limit: 2
  episode_length: 989.9
  demo_episode_length: 996.48
  length_ratio: 0.9933967566
  min_length_ratio: 0.8
  episodes: 20
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 4.001358172
  speed: 0.4021824281
  progress_ratio: 0.09984777729
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [back_right_knee, 5.176699259, 0.9727341266, 1.590347893, 0.120322257]
    - [rootx_vel, 5.02600294, 0.4021824281, 4.001358172, 0.7161109509]
    - [front_right_knee, 3.806786593, -1.116308757, -1.596991004, 0.1262698172]
    - [front_left_hip, 3.688698072, 0.6641548148, 0.9840625602, 0.08749643859]
    - [back_right_hip, 2.65441224, 0.2203659639, -0.7706808378, 0.3733582851]
    - [front_left_knee, 2.445584262, -0.4109405988, 0.1490091974, 0.2299737575]
    - [rooty, 1.665779044, -0.09315652557, 0.008182152709, 0.1117766212]
    - [back_right_knee_vel, 1.643890119, -0.03404568592, -0.04832121613, 3.451819909]
    - [rootz, 1.585569894, -0.1710832379, -0.07966674557, 0.05765551543]
    - [back_left_hip, 1.017584597, 0.5150235394, -0.2407364348, 0.7435825873]
    - [front_left_hip_vel, 0.8797234554, -0.01901315892, -0.02603389985, 2.848229019]
    - [back_left_knee, 0.7274566481, 0.5756431838, 1.058535822, 0.6656317108]
    - [front_right_knee_vel, 0.4946986589, 0.009927734755, -0.2870040372, 4.378749867]
    - [back_left_hip_vel, 0.4908190759, -0.03307614727, 0.1245223439, 17.21914665]
    - [front_left_knee_vel, 0.4324138595, -0.0432385076, -0.06803064893, 5.287017502]
    - [front_right_hip_vel, 0.41566586, -0.03882538533, 0.3921315623, 16.96584242]
    - [rootz_vel, 0.3820016685, -0.003177183219, -0.001450381495, 0.6696231545]
    - [back_left_knee_vel, 0.329719933, 0.09942171357, -0.4226247623, 16.87916184]
    - [rooty_vel, 0.2424842053, -0.001494035825, -0.001107480123, 1.573917309]
    - [back_right_hip_vel, 0.1791467425, 0.003352829648, 0.07154378556, 9.008892214]
    - [front_right_hip, 0.1536884621, -0.01093552875, -0.1202723545, 0.8483132099]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
expert_policy_verdict:
  verdict: does
  summary: does what the demos do (its base covers 0.99 x the demos' distance per episode (rootx_vel 3.96, the demos' 4.00); episodes 1000 steps, the demos' 996; largest gap rooty 0.34 spreads)
  largest_gap: 0.3360791299
  largest_gap_state: rooty
  mean_gap: 0.0443341124
  demos_against_demos_gap: 0.03259843446
  gap_limit: 2
  episode_length: 1000
  demo_episode_length: 996.48
  length_ratio: 1.003532434
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 4.001358172
  speed: 3.963473723
  progress_ratio: 0.994031092
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [rooty, 0.3360791299, 0.04561486717, 0.008182152709, 0.1117766212]
    - [rootz, 0.1026106383, -0.08556748807, -0.07966674557, 0.05765551543]
    - [rootx_vel, 0.08640106863, 3.963473723, 4.001358172, 0.7161109509]
    - [rooty_vel, 0.08449576347, 0.001937029819, -0.001107480123, 1.573917309]
    - [back_right_hip, 0.06404462952, -0.7468708302, -0.7706808378, 0.3733582851]
    - [rootz_vel, 0.04035284933, -0.001667982343, -0.001450381495, 0.6696231545]
    - [back_right_knee, 0.02860256312, 1.587102163, 1.590347893, 0.120322257]
    - [front_right_knee, 0.0259718935, -1.593846762, -1.596991004, 0.1262698172]
    - [front_right_hip, 0.02429743934, -0.09985108858, -0.1202723545, 0.8483132099]
    - [back_left_knee, 0.02046975098, 1.045676517, 1.058535822, 0.6656317108]
    - [back_left_hip, 0.02018574638, -0.2258985231, -0.2407364348, 0.7435825873]
    - [front_left_hip, 0.01864964623, 0.982733687, 0.9840625602, 0.08749643859]
    - [front_left_knee_vel, 0.01109570853, -0.04841530734, -0.06803064893, 5.287017502]
    - [back_right_knee_vel, 0.01094734891, -0.04615383639, -0.04832121613, 3.451819909]
    - [front_left_hip_vel, 0.01092114059, -0.03967688344, -0.02603389985, 2.848229019]
    - [back_left_hip_vel, 0.009576356319, 0.1050272976, 0.1245223439, 17.21914665]
    - [front_right_knee_vel, 0.008552567863, -0.2906748702, -0.2870040372, 4.378749867]
    - [back_left_knee_vel, 0.008266196313, -0.4132297623, -0.4226247623, 16.87916184]
    - [front_left_knee, 0.00753022483, 0.1476005204, 0.1490091974, 0.2299737575]
    - [front_right_hip_vel, 0.006610099255, 0.3549535878, 0.3921315623, 16.96584242]
    - [back_right_hip_vel, 0.005355599149, 0.07008005927, 0.07154378556, 9.008892214]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
wall_s: 13.96783773
evaluated_run:
  directory: runs/bounder_s5000
  state: done
  completed_iterations: 75

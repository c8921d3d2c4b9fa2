# treward evaluate --reward runs/strider_ne_seed0/reward.yaml --policy runs/strider_ne_seed0/policy.bin --bag strider/strider_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: strider
task_file: strider/strider.yaml
ground_truth: true
reward_expression: 58.77*back_knee_vel + 18.36*front_knee_vel - 320.2*back_knee_vel*front_knee_vel - 641.5*back_knee_vel^2 + 467.1*back_knee_vel^2*front_knee_vel + 21.59*rootz - 4.044*front_hip - 0.6656*front_hip_vel - 15.24*rootz*front_hip - 135.8*rootz*front_hip_vel + 0.9247*front_hip*front_hip_vel + 520.3*rootz*front_hip*front_hip_vel
reward_parameters: 12
config:
  protocol: paper
  episodes: 5
  seeds: 1
  seed_base: 3000000
  correlation_trajectories: 150
  wasserstein_states: 1000
  wasserstein_seed: 0
  max_episode_steps: 1000
  terminate_when_unhealthy: false
  actions: stochastic
learner:
  policy_file: runs/strider_ne_seed0/policy.bin
  pooled:
    episodes: 5
    return_mean: 72.3932887
    return_std: 122.2485989
    mean_x_velocity: 0.2695442682
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 72.3932887
        return_std: 122.2485989
        mean_x_velocity: 0.2695442682
        mean_length: 1000
        returns: [116.8984968, 97.18457473, -167.4095682, 151.0639835, 164.2289566]
        x_velocities: [0.3224315141, 0.3054613667, -0.004397799923, 0.3578816059, 0.3663446542]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: strider/expert/policy.bin
  pooled:
    episodes: 5
    return_mean: 1702.836908
    return_std: 11.38839741
    mean_x_velocity: 1.906586366
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 1702.836908
        return_std: 11.38839741
        mean_x_velocity: 1.906586366
        mean_length: 1000
        returns: [1699.188452, 1700.958557, 1723.794019, 1701.179436, 1689.064078]
        x_velocities: [1.905115642, 1.906616372, 1.920327378, 1.901772915, 1.899099525]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_reference: expert_policy
expert_return: 1702.836908
return_ratio: 0.0425133425
learned_return_gap: -1642.714221
correlation:
  pearson: 0.2251356531
  pearson_without_learner: 0.3802981571
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    learner_rollouts: 100
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 1748.373544, -2628.225324, 1000]
    - [expert_policy_rollouts, 1717.554479, -2812.882611, 1000]
    - [expert_policy_rollouts, 1704.94076, -2935.529613, 1000]
    - [expert_policy_rollouts, 1735.454438, -2706.617279, 1000]
    - [expert_policy_rollouts, 1750.783734, -2660.905377, 1000]
    - [expert_policy_rollouts, 1731.66086, -2941.486703, 1000]
    - [expert_policy_rollouts, 1729.25603, -2654.307979, 1000]
    - [expert_policy_rollouts, 1709.273634, -2718.224526, 1000]
    - [expert_policy_rollouts, 1689.173742, -2895.279568, 1000]
    - [expert_policy_rollouts, 1708.992245, -2758.861325, 1000]
    - [expert_policy_rollouts, 1679.614131, -3026.848479, 1000]
    - [expert_policy_rollouts, 1673.393322, -2570.457619, 1000]
    - [expert_policy_rollouts, 1701.07224, -3078.853213, 1000]
    - [expert_policy_rollouts, 1716.702178, -2825.087857, 1000]
    - [expert_policy_rollouts, 1726.990293, -2810.824178, 1000]
    - [expert_policy_rollouts, 1715.711091, -2657.200093, 1000]
    - [expert_policy_rollouts, 1714.983994, -2956.089562, 1000]
    - [expert_policy_rollouts, 1745.890574, -3118.85957, 1000]
    - [expert_policy_rollouts, 1676.877516, -2943.513862, 1000]
    - [expert_policy_rollouts, 1718.804676, -2775.503483, 1000]
    - [expert_policy_rollouts, 1670.624439, -2567.056519, 1000]
    - [expert_policy_rollouts, 1709.730837, -2711.567799, 1000]
    - [expert_policy_rollouts, 1702.237778, -2607.61906, 1000]
    - [expert_policy_rollouts, 1717.408837, -2822.160528, 1000]
    - [expert_policy_rollouts, 1659.917564, -2900.657411, 1000]
    - [expert_policy_rollouts, 1709.303169, -2698.244743, 1000]
    - [expert_policy_rollouts, 1672.756854, -3077.637101, 1000]
    - [expert_policy_rollouts, 1676.81167, -3073.99862, 1000]
    - [expert_policy_rollouts, 1672.915638, -3159.676225, 1000]
    - [expert_policy_rollouts, 1707.6611, -2645.647715, 1000]
    - [expert_policy_rollouts, 1698.957821, -2891.760349, 1000]
    - [expert_policy_rollouts, 1676.687214, -2721.07947, 1000]
    - [expert_policy_rollouts, 1714.736724, -2690.746712, 1000]
    - [expert_policy_rollouts, 1696.311967, -2683.488977, 1000]
    - [expert_policy_rollouts, 1659.614094, -3359.68375, 1000]
    - [expert_policy_rollouts, 1715.704902, -2640.05793, 1000]
    - [expert_policy_rollouts, 1686.995505, -3321.524417, 1000]
    - [expert_policy_rollouts, 1663.886714, -3031.072011, 1000]
    - [expert_policy_rollouts, 1679.683968, -2810.908125, 1000]
    - [expert_policy_rollouts, 1717.919501, -3269.575523, 1000]
    - [expert_policy_rollouts, 1718.702054, -2725.233542, 1000]
    - [expert_policy_rollouts, 1659.308263, -2832.774294, 1000]
    - [expert_policy_rollouts, 1694.152922, -3106.335081, 1000]
    - [expert_policy_rollouts, 1665.169561, -2875.057814, 1000]
    - [expert_policy_rollouts, 1703.647973, -2624.416346, 1000]
    - [expert_policy_rollouts, 1721.406582, -2785.92245, 1000]
    - [expert_policy_rollouts, 1661.34696, -2920.128067, 1000]
    - [expert_policy_rollouts, 1693.665958, -2841.395995, 1000]
    - [expert_policy_rollouts, 1651.738967, -3278.798342, 1000]
    - [expert_policy_rollouts, 1751.276653, -2768.399362, 1000]
    - [learner_rollouts, 160.7599272, -664.8391118, 1000]
    - [learner_rollouts, 107.323483, -649.9329245, 1000]
    - [learner_rollouts, 120.3524972, -579.1737866, 1000]
    - [learner_rollouts, 110.9938538, -401.3184924, 1000]
    - [learner_rollouts, 131.6611586, -664.4657952, 1000]
    - [learner_rollouts, 140.4857095, -693.1075837, 1000]
    - [learner_rollouts, 133.245371, -609.7661317, 1000]
    - [learner_rollouts, 152.8862055, -640.1943981, 1000]
    - [learner_rollouts, 148.2111085, -570.3386471, 1000]
    - [learner_rollouts, 136.1711813, -646.658449, 1000]
    - [learner_rollouts, -2067.006773, -5081.425177, 1000]
    - [learner_rollouts, -3448.472555, -8161.385955, 1000]
    - [learner_rollouts, 148.6792452, -772.2443402, 1000]
    - [learner_rollouts, 129.9959476, -567.3300972, 1000]
    - [learner_rollouts, 129.7300818, -631.3711176, 1000]
    - [learner_rollouts, 131.7093893, -752.3109705, 1000]
    - [learner_rollouts, 122.9022221, -543.781956, 1000]
    - [learner_rollouts, 169.9899673, -671.5670707, 1000]
    - [learner_rollouts, 165.7744344, -658.690233, 1000]
    - [learner_rollouts, 120.2742365, -553.446778, 1000]
    - [learner_rollouts, 155.8282462, -635.3880296, 1000]
    - [learner_rollouts, 164.2852537, -677.7504745, 1000]
    - [learner_rollouts, 118.1594866, -602.5388746, 1000]
    - [learner_rollouts, 125.7807918, -598.1504419, 1000]
    - [learner_rollouts, -294.4868796, -1316.783153, 1000]
    - [learner_rollouts, 158.8376275, -575.197237, 1000]
    - [learner_rollouts, 105.1584427, -495.8103739, 1000]
    - [learner_rollouts, 131.5577564, -575.1634666, 1000]
    - [learner_rollouts, -2261.280073, -5629.863871, 1000]
    - [learner_rollouts, -641.4181601, 746.2788053, 1000]
    - [learner_rollouts, 100.6143385, -539.6815926, 1000]
    - [learner_rollouts, -2727.287496, -6533.854297, 1000]
    - [learner_rollouts, -3111.700481, -7404.001304, 1000]
    - [learner_rollouts, 122.3266746, -332.6719516, 1000]
    - [learner_rollouts, 123.0461899, -652.9584772, 1000]
    - [learner_rollouts, 111.2382573, -601.6173716, 1000]
    - [learner_rollouts, 139.0175315, -667.9810529, 1000]
    - [learner_rollouts, 156.1327924, -536.3493686, 1000]
    - [learner_rollouts, 148.8692011, -529.736016, 1000]
    - [learner_rollouts, 134.7491184, -673.9194777, 1000]
    - [learner_rollouts, 156.2494119, -599.1109001, 1000]
    - [learner_rollouts, -4684.544245, -10538.7179, 1000]
    - [learner_rollouts, 115.2110881, -580.0907253, 1000]
    - [learner_rollouts, 106.8696373, -654.0827142, 1000]
    - [learner_rollouts, 118.9332698, -589.5211759, 1000]
    - [learner_rollouts, 137.9904172, -665.5655496, 1000]
    - [learner_rollouts, 140.8665716, -652.9780005, 1000]
    - [learner_rollouts, 145.3314592, -570.047234, 1000]
    - [learner_rollouts, 147.9221831, -613.3256174, 1000]
    - [learner_rollouts, -2558.161427, -6171.204584, 1000]
    - [learner_rollouts, 125.7905304, -748.4148329, 1000]
    - [learner_rollouts, 123.6958916, -595.047886, 1000]
    - [learner_rollouts, 138.3122673, -492.7085515, 1000]
    - [learner_rollouts, 84.92693761, -406.2161806, 1000]
    - [learner_rollouts, 113.6284417, -746.2003337, 1000]
    - [learner_rollouts, 106.0249954, -511.0419244, 1000]
    - [learner_rollouts, 113.3355614, -590.508891, 1000]
    - [learner_rollouts, 135.5888913, -651.8434837, 1000]
    - [learner_rollouts, 155.4120133, -626.4955578, 1000]
    - [learner_rollouts, -2905.332144, -4593.887148, 1000]
    - [learner_rollouts, -1943.593184, -4794.499834, 1000]
    - [learner_rollouts, 145.4726071, -678.6570031, 1000]
    - [learner_rollouts, 112.6703185, -635.7442819, 1000]
    - [learner_rollouts, 123.596551, -568.4874375, 1000]
    - [learner_rollouts, 138.3041171, -669.5398691, 1000]
    - [learner_rollouts, 142.0530525, -498.9501981, 1000]
    - [learner_rollouts, 155.2575946, -471.6318111, 1000]
    - [learner_rollouts, 109.1758683, -634.5220563, 1000]
    - [learner_rollouts, 156.6667425, -557.0445344, 1000]
    - [learner_rollouts, 147.5247842, -708.7027319, 1000]
    - [learner_rollouts, 138.9233607, -633.990707, 1000]
    - [learner_rollouts, -1507.956222, -2147.496672, 1000]
    - [learner_rollouts, 97.79141789, -477.272753, 1000]
    - [learner_rollouts, 137.9529572, -588.9578287, 1000]
    - [learner_rollouts, -167.4363456, -2580.33785, 1000]
    - [learner_rollouts, 127.0191329, -719.0122202, 1000]
    - [learner_rollouts, -1099.17554, -3206.124457, 1000]
    - [learner_rollouts, -168.0401734, -2586.263297, 1000]
    - [learner_rollouts, 105.2144634, -538.720046, 1000]
    - [learner_rollouts, 144.7511617, -752.7955651, 1000]
    - [learner_rollouts, 157.1154008, -793.9427244, 1000]
    - [learner_rollouts, 125.3795241, -733.6798544, 1000]
    - [learner_rollouts, 100.7796883, -417.4884889, 1000]
    - [learner_rollouts, 108.4862376, -789.2532303, 1000]
    - [learner_rollouts, 127.9728028, -653.6161771, 1000]
    - [learner_rollouts, 130.4154873, -632.0283046, 1000]
    - [learner_rollouts, 130.1985093, -616.9726403, 1000]
    - [learner_rollouts, 131.8712575, -581.2693794, 1000]
    - [learner_rollouts, 135.6804963, -642.5491482, 1000]
    - [learner_rollouts, 127.8023519, -664.4247512, 1000]
    - [learner_rollouts, 144.8789854, -768.6020079, 1000]
    - [learner_rollouts, 147.5140547, -662.8858795, 1000]
    - [learner_rollouts, 117.1686211, -650.7553811, 1000]
    - [learner_rollouts, 162.2867812, -596.4039875, 1000]
    - [learner_rollouts, 111.9275068, -542.6838044, 1000]
    - [learner_rollouts, 129.8583342, -508.3551162, 1000]
    - [learner_rollouts, 125.9942622, -742.076104, 1000]
    - [learner_rollouts, -2486.847655, -5857.220609, 1000]
    - [learner_rollouts, 100.5141765, -616.1285832, 1000]
    - [learner_rollouts, 122.6715908, -606.6322491, 1000]
wasserstein:
  w1: 1.2256376
  w2: 1.253279007
  states_per_set: 1000
  expert_states_available: 49791
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 18.61654619

# treward evaluate --reward hopper_fp32_s2_kept/reward_iter_075.yaml --policy hopper_fp32_s2_kept/policy_last.bin --bag runs/hopper_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: hopper
ground_truth: true
reward_expression: 3.223*foot_joint + 1.092*rootz_vel - 124.7*foot_joint*rootz_vel + 582.6*rootz + 5.707*rootz*foot_joint + 1.819*rootz*rootz_vel - 242.4*rootz*foot_joint*rootz_vel + 338.1*rootx_vel + 558.7*rootz*rootx_vel + 11*foot_joint*rootx_vel + 18.85*rootz*foot_joint*rootx_vel + 290.2*rootz^2 - 400.1*thigh_joint*rootx_vel + 724.4*rootz*rootx_vel^2 - 644.1*rootz^2*thigh_joint - 15.65*rooty + 94.88*leg_joint - 723.5*rootz*thigh_joint*rootx_vel - 311.3*rootz*thigh_joint + 342.9*rootx_vel*rootz_vel^2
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
  policy_file: hopper_fp32_s2_kept/policy_last.bin
  pooled:
    episodes: 30
    return_mean: 2795.733156
    return_std: 354.7402736
    mean_x_velocity: 2.036398395
    mean_length: 925
  std_of_seed_means: 72.44678415
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 2693.996343
        return_std: 438.9636749
        mean_x_velocity: 2.101098182
        mean_length: 874
        returns: [3106.0904, 2839.63759, 3213.230999, 3026.725127, 2426.811718, 2893.059647, 1858.608676, 2404.323646, 3054.410758, 2117.064871]
        x_velocities: [2.106783865, 1.840347147, 2.213918019, 2.027328091, 2.189671922, 1.893743591, 2.261433224, 2.131350156, 2.073589845, 2.272815964]
        lengths: [1000, 1000, 1000, 1000, 761, 1000, 570, 768, 994, 647]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 2857.090629
        return_std: 318.3702743
        mean_x_velocity: 2.008224821
        mean_length: 953
        returns: [3017.186222, 2957.235939, 2941.477351, 2921.339272, 2728.771134, 3013.451016, 2946.715136, 2950.971343, 3145.404735, 1948.354144]
        x_velocities: [2.017861499, 1.957885197, 1.942146181, 1.922019539, 1.729536432, 2.014095369, 1.947370747, 2.150069813, 2.190743842, 2.210519587]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 937, 986, 607]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 2836.112495
        return_std: 260.2453382
        mean_x_velocity: 1.999872181
        mean_length: 948
        returns: [2805.135356, 2961.837916, 2114.392566, 2927.83873, 2948.393555, 2953.897047, 2690.906099, 3088.644577, 2947.405341, 2922.67376]
        x_velocities: [1.805858765, 2.079549758, 2.100985342, 1.92850479, 1.949081285, 1.954573142, 2.219494096, 2.08926163, 1.948057138, 1.923355866]
        lengths: [1000, 962, 682, 1000, 1000, 1000, 836, 1000, 1000, 1000]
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
  return_mean: 2896.27899
  return_std: 627.2191142
expert_reference: expert_demos
expert_return: 2896.27899
return_ratio: 0.965284479
learned_return_gap: 19567.42477
correlation:
  pearson: 0.9989568206
  pearson_without_learner: 0.9995609467
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 2110.855602, 491679.3255, 615]
    - [expert_policy_rollouts, 2415.016147, 560974.553, 694]
    - [expert_policy_rollouts, 3387.591443, 798842.2704, 1000]
    - [expert_policy_rollouts, 2084.353348, 485427.7491, 609]
    - [expert_policy_rollouts, 3296.192459, 781507.6112, 1000]
    - [expert_policy_rollouts, 2962.441948, 690844.8064, 857]
    - [expert_policy_rollouts, 2101.138328, 489197.5612, 615]
    - [expert_policy_rollouts, 3376.881325, 796312.0154, 1000]
    - [expert_policy_rollouts, 1881.148712, 444195.312, 558]
    - [expert_policy_rollouts, 1892.253901, 446272.2886, 561]
    - [expert_policy_rollouts, 3342.698954, 788308.2385, 1000]
    - [expert_policy_rollouts, 2858.172387, 669027.3884, 827]
    - [expert_policy_rollouts, 2063.049775, 481833.3806, 603]
    - [expert_policy_rollouts, 2754.524868, 647247.3468, 803]
    - [expert_policy_rollouts, 1902.00548, 448637.7756, 563]
    - [expert_policy_rollouts, 2355.665594, 551722.9048, 690]
    - [expert_policy_rollouts, 3411.334743, 803837.1407, 1000]
    - [expert_policy_rollouts, 3313.238531, 782443.0602, 1000]
    - [expert_policy_rollouts, 3347.450402, 792400.1716, 1000]
    - [expert_policy_rollouts, 2111.066679, 492359.0486, 617]
    - [expert_policy_rollouts, 2801.170187, 658117.9057, 814]
    - [expert_policy_rollouts, 1902.301164, 448925.0549, 564]
    - [expert_policy_rollouts, 2198.966202, 514720.8731, 640]
    - [expert_policy_rollouts, 3354.748848, 795826.2851, 1000]
    - [expert_policy_rollouts, 3388.446619, 798818.2405, 1000]
    - [expert_policy_rollouts, 3355.262676, 791980.8131, 1000]
    - [expert_policy_rollouts, 2391.464557, 559068.8899, 693]
    - [expert_policy_rollouts, 2804.322816, 659518.2846, 819]
    - [expert_policy_rollouts, 2843.594141, 666177.7532, 830]
    - [expert_policy_rollouts, 1939.166559, 456172.6655, 573]
    - [expert_policy_rollouts, 3377.31092, 793839.1589, 1000]
    - [expert_policy_rollouts, 2817.246567, 662762.0571, 824]
    - [expert_policy_rollouts, 2829.605766, 664434.4204, 826]
    - [expert_policy_rollouts, 2195.366114, 515076.8776, 640]
    - [expert_policy_rollouts, 1964.933583, 461444.5932, 578]
    - [expert_policy_rollouts, 1925.718408, 453274.9927, 570]
    - [expert_policy_rollouts, 3336.98401, 785921.3306, 1000]
    - [expert_policy_rollouts, 1969.879389, 462058.2006, 578]
    - [expert_policy_rollouts, 3339.269664, 791925.033, 1000]
    - [expert_policy_rollouts, 2613.449208, 604910.6294, 744]
    - [expert_policy_rollouts, 2115.782163, 492051.5594, 614]
    - [expert_policy_rollouts, 3026.759532, 716089.4639, 886]
    - [expert_policy_rollouts, 1909.161281, 450277.4287, 564]
    - [expert_policy_rollouts, 3377.520915, 793151.2793, 1000]
    - [expert_policy_rollouts, 3404.78196, 799078.6605, 1000]
    - [expert_policy_rollouts, 1950.96442, 458917.086, 575]
    - [expert_policy_rollouts, 1898.119469, 448134.1325, 562]
    - [expert_policy_rollouts, 1970.540393, 461506.6584, 582]
    - [expert_policy_rollouts, 3020.859916, 714978.1405, 884]
    - [expert_policy_rollouts, 3381.750612, 794365.4975, 1000]
    - [non_expert_demos, 356.8176428, 74549.93334, 138]
    - [non_expert_demos, 524.5630916, 99427.14979, 175]
    - [non_expert_demos, 539.4126617, 105488.3064, 177]
    - [non_expert_demos, 16.02808935, 7787.064519, 23]
    - [non_expert_demos, 48.0373694, 23563.71373, 69]
    - [non_expert_demos, 548.4131757, 105242.1785, 178]
    - [non_expert_demos, 549.3959249, 103910.99, 181]
    - [non_expert_demos, 624.7874542, 125030.0887, 207]
    - [non_expert_demos, 549.0829718, 106897.0764, 179]
    - [non_expert_demos, 552.783422, 106815.8059, 178]
    - [non_expert_demos, 19.10565975, 8287.412677, 24]
    - [non_expert_demos, 39.56042605, 18675.46291, 55]
    - [non_expert_demos, 557.0191899, 106277.8902, 180]
    - [non_expert_demos, 558.5926988, 107490.9489, 180]
    - [non_expert_demos, 502.0277962, 93883.87623, 167]
    - [non_expert_demos, 573.8676708, 106254.4933, 184]
    - [non_expert_demos, 349.484184, 68396.36494, 137]
    - [non_expert_demos, 358.5263713, 73846.49764, 140]
    - [non_expert_demos, 542.6291692, 104470.889, 177]
    - [non_expert_demos, 553.5837508, 106810.3472, 178]
    - [learner_rollouts, 2957.265085, 707919.9681, 1000]
    - [learner_rollouts, 3029.738776, 719426.3683, 1000]
    - [learner_rollouts, 3027.246288, 718594.8803, 1000]
    - [learner_rollouts, 2981.997313, 712750.6571, 1000]
    - [learner_rollouts, 2996.68169, 711191.8666, 1000]
    - [learner_rollouts, 2908.993753, 698553.0587, 1000]
    - [learner_rollouts, 2950.60801, 703156.5276, 1000]
    - [learner_rollouts, 2996.111568, 716397.6895, 1000]
    - [learner_rollouts, 3043.221405, 720811.2362, 1000]
    - [learner_rollouts, 2251.159225, 518894.3722, 715]
    - [learner_rollouts, 2979.481956, 709476.2743, 1000]
    - [learner_rollouts, 3120.76061, 738138.853, 1000]
    - [learner_rollouts, 2498.175746, 579187.4393, 800]
    - [learner_rollouts, 2912.276939, 694965.1108, 1000]
    - [learner_rollouts, 2957.719855, 710170.2513, 1000]
    - [learner_rollouts, 2944.780058, 702667.5615, 1000]
    - [learner_rollouts, 2422.079565, 558930.855, 761]
    - [learner_rollouts, 2805.058301, 659782.052, 942]
    - [learner_rollouts, 1933.922043, 443976.6965, 598]
    - [learner_rollouts, 2200.339243, 497417.7204, 676]
    - [learner_rollouts, 2362.563456, 541398.6808, 746]
    - [learner_rollouts, 2060.81645, 472893.2813, 637]
    - [learner_rollouts, 2622.080898, 603699.6875, 830]
    - [learner_rollouts, 2869.316961, 690596.1533, 1000]
    - [learner_rollouts, 2757.391772, 641411.6519, 887]
    - [learner_rollouts, 2388.822384, 556882.1767, 771]
    - [learner_rollouts, 2656.76498, 619170.4273, 855]
    - [learner_rollouts, 3110.218201, 736717.5006, 1000]
    - [learner_rollouts, 2640.786951, 657606.659, 1000]
    - [learner_rollouts, 2858.057407, 683762.5578, 1000]
    - [learner_rollouts, 2620.589982, 603557.7317, 827]
    - [learner_rollouts, 2803.279313, 649337.6497, 901]
    - [learner_rollouts, 2937.952375, 707159.3142, 1000]
    - [learner_rollouts, 2941.338115, 709469.3886, 1000]
    - [learner_rollouts, 2980.682415, 716823.2461, 1000]
    - [learner_rollouts, 2914.958573, 694500.3929, 1000]
    - [learner_rollouts, 2950.060763, 704001.3285, 1000]
    - [learner_rollouts, 1822.213116, 425899.3158, 607]
    - [learner_rollouts, 3143.296443, 742929.2211, 1000]
    - [learner_rollouts, 3005.809196, 716307.1108, 1000]
    - [learner_rollouts, 1893.51282, 431382.6665, 593]
    - [learner_rollouts, 2992.785642, 714851.1011, 1000]
    - [learner_rollouts, 2079.14428, 482359.1628, 677]
    - [learner_rollouts, 2681.076543, 618245.3024, 846]
    - [learner_rollouts, 2291.454908, 528176.1337, 733]
    - [learner_rollouts, 3069.357559, 721091.8191, 1000]
    - [learner_rollouts, 2904.326409, 698506.7398, 1000]
    - [learner_rollouts, 2922.153118, 705944.6918, 1000]
    - [learner_rollouts, 2838.956311, 688088.5789, 1000]
    - [learner_rollouts, 2978.832304, 713108.5579, 1000]
    - [learner_rollouts, 2892.377833, 674837.7395, 923]
    - [learner_rollouts, 3079.911129, 729501.7032, 1000]
    - [learner_rollouts, 2843.505453, 658147.1612, 906]
    - [learner_rollouts, 2948.696019, 702848.1004, 1000]
    - [learner_rollouts, 2829.737092, 685899.3573, 1000]
    - [learner_rollouts, 2398.610986, 545598.0337, 751]
    - [learner_rollouts, 2910.298994, 697371.3911, 1000]
    - [learner_rollouts, 2929.409249, 701039.64, 1000]
    - [learner_rollouts, 2868.397547, 693112.3615, 1000]
    - [learner_rollouts, 3026.531137, 720252.2222, 1000]
    - [learner_rollouts, 3166.967506, 741802.6304, 1000]
    - [learner_rollouts, 2922.584569, 707622.5349, 1000]
    - [learner_rollouts, 2960.086587, 711852.6386, 1000]
    - [learner_rollouts, 2381.34, 542144.0635, 745]
    - [learner_rollouts, 2999.335558, 716456.3297, 1000]
    - [learner_rollouts, 2310.975644, 528633.8342, 733]
    - [learner_rollouts, 2976.746002, 689253.2941, 928]
    - [learner_rollouts, 2945.706403, 704213.2371, 1000]
    - [learner_rollouts, 3001.422354, 712746.8687, 1000]
    - [learner_rollouts, 3103.146104, 725114.7826, 1000]
    - [learner_rollouts, 2395.883021, 549231.4011, 752]
    - [learner_rollouts, 3058.131329, 724369.44, 1000]
    - [learner_rollouts, 2838.959033, 687600.2503, 1000]
    - [learner_rollouts, 2973.965336, 712727.9359, 1000]
    - [learner_rollouts, 2396.057398, 560775.4939, 785]
    - [learner_rollouts, 2987.749158, 708623.8666, 1000]
    - [learner_rollouts, 2992.324281, 715874.7731, 1000]
    - [learner_rollouts, 2575.16189, 592631.4048, 816]
    - [learner_rollouts, 2617.115314, 596440.7196, 819]
    - [learner_rollouts, 2929.521715, 703154.0302, 1000]
wasserstein:
  w1: 0.3255807329
  w2: 0.3453977847
  states_per_set: 1000
  expert_states_available: 85420
  learner_states_available: 27750
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
verdict:
  verdict: does
  summary: does what the demos do (its base covers 0.92 x the demos' distance per episode (rootx_vel 2.02, the demos' 2.39); episodes 925 steps, the demos' 854; largest gap leg_joint 1.49 spreads)
  largest_gap: 1.49465141
  largest_gap_state: leg_joint
  mean_gap: 0.4111347942
  demos_against_demos_gap: 0.03188389316
  gap_limit: 2
  episode_length: 925
  demo_episode_length: 854.2
  length_ratio: 1.08288457
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.389922755
  speed: 2.021554445
  progress_ratio: 0.9159752596
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [leg_joint, 1.49465141, -0.1618979295, -0.04939407617, 0.07530304225]
    - [thigh_joint, 0.9114967969, -0.3233107228, -0.4693879384, 0.1635015769]
    - [rootx_vel, 0.6407586512, 2.021554445, 2.389922755, 0.5956471146]
    - [rooty, 0.5065601252, 0.006801140203, -0.009687211303, 0.04098279319]
    - [leg_joint_vel, 0.2366934105, -0.02185082022, -0.02706104889, 1.684594686]
    - [rooty_vel, 0.178029547, -0.00266007243, -0.0006983582363, 0.7271889614]
    - [rootz, 0.1724608685, 1.369892112, 1.34340452, 0.1553318067]
    - [thigh_joint_vel, 0.1181084246, -0.1187815544, -0.1344069042, 1.646463046]
    - [foot_joint, 0.1173631477, 0.09938875764, 0.1365215292, 0.5765529564]
    - [foot_joint_vel, 0.1157069713, 0.09477060776, 0.1008727531, 5.888193858]
    - [rootz_vel, 0.03065338273, -0.02500495106, -0.02040184712, 1.469979923]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
non_expert_verdict:
  verdict: does_not
  summary: "does not do what the demos do: its base covers 0.13 x the demos' distance per episode (rootx_vel 1.85, the demos' 2.39), below 0.80; its episodes last 146 steps, the demos' 854 (below 0.80 of them); largest gap leg_joint 2.95 spreads, beyond 2.00: it moves otherwise than the demos; next rootz 1.54, rootx_vel 1.14; demos against demos 0.03"
  largest_gap: 2.953276108
  largest_gap_state: leg_joint
  mean_gap: 0.8477086415
  demos_against_demos_gap: 0.03188389316
  gap_limit: 2
  episode_length: 146.35
  demo_episode_length: 854.2
  length_ratio: 0.1713298993
  min_length_ratio: 0.8
  episodes: 20
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.389922755
  speed: 1.850920262
  progress_ratio: 0.1326896367
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [leg_joint, 2.953276108, -0.271706831, -0.04939407617, 0.07530304225]
    - [rootz, 1.537249195, 1.104620826, 1.34340452, 0.1553318067]
    - [rootx_vel, 1.140554689, 1.850920262, 2.389922755, 0.5956471146]
    - [rooty, 0.9612997472, 0.02386308582, -0.009687211303, 0.04098279319]
    - [thigh_joint, 0.9187824842, -0.4208592186, -0.4693879384, 0.1635015769]
    - [thigh_joint_vel, 0.4373790322, -0.8438414242, -0.1344069042, 1.646463046]
    - [leg_joint_vel, 0.4332971194, -0.1656747237, -0.02706104889, 1.684594686]
    - [rootz_vel, 0.352205366, -0.3838214866, -0.02040184712, 1.469979923]
    - [foot_joint_vel, 0.2241172416, 0.03707963935, 0.1008727531, 5.888193858]
    - [rooty_vel, 0.1981628735, 0.02931263896, -0.0006983582363, 0.7271889614]
    - [foot_joint, 0.1684712003, 0.2282453826, 0.1365215292, 0.5765529564]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
expert_policy_verdict:
  verdict: does
  summary: does what the demos do (its base covers 0.85 x the demos' distance per episode (rootx_vel 2.42, the demos' 2.39); episodes 721 steps, the demos' 854; largest gap thigh_joint 0.14 spreads)
  largest_gap: 0.1398078974
  largest_gap_state: thigh_joint
  mean_gap: 0.06015181967
  demos_against_demos_gap: 0.03188389316
  gap_limit: 2
  episode_length: 721.2
  demo_episode_length: 854.2
  length_ratio: 0.8442987591
  min_length_ratio: 0.8
  episodes: 30
  base_travels: true
  travel_state: rootx_vel
  demo_speed: 2.389922755
  speed: 2.415180731
  progress_ratio: 0.8532217578
  min_progress_ratio: 0.8
  gap_columns: [state, gap, mean, demo_mean, demo_spread]
  largest_gaps:
    - [thigh_joint, 0.1398078974, -0.4769829463, -0.4693879384, 0.1635015769]
    - [rootx_vel, 0.1181669575, 2.415180731, 2.389922755, 0.5956471146]
    - [rooty, 0.1110099948, -0.009050277264, -0.009687211303, 0.04098279319]
    - [rooty_vel, 0.06484395493, 0.001677083084, -0.0006983582363, 0.7271889614]
    - [rootz, 0.05572027681, 1.339682843, 1.34340452, 0.1553318067]
    - [thigh_joint_vel, 0.0438394102, -0.2045123459, -0.1344069042, 1.646463046]
    - [rootz_vel, 0.03646335752, -0.07190447306, -0.02040184712, 1.469979923]
    - [leg_joint_vel, 0.03034171866, -0.04760003132, -0.02706104889, 1.684594686]
    - [leg_joint, 0.02679416342, -0.05136836193, -0.04939407617, 0.07530304225]
    - [foot_joint_vel, 0.02156913482, 0.1000758131, 0.1008727531, 5.888193858]
    - [foot_joint, 0.01311315037, 0.1406541498, 0.1365215292, 0.5765529564]
  units: "gap of a state feature: W1 between the learner's and the demos' values over the demos' per-state std (spreads); demos against demos: odd demos against even ones"
wall_s: 22.0165459

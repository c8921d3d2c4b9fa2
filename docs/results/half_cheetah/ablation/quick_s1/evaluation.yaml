# treward evaluate --reward /tmp/x/runs/bmhi_ArL_s1/reward.yaml --policy /tmp/x/runs/bmhi_ArL_s1/policy.bin --bag data/half_cheetah_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: half_cheetah
reward_expression: 67.08*rootx_vel - 2.982*rooty_vel + 0.7588*ffoot_vel - 28.65*rootx_vel*rooty_vel - 51.02*rootx_vel*ffoot_vel - 29.21*rooty_vel*ffoot_vel - 70.01*rootx_vel*rooty_vel*ffoot_vel + 9.982*ffoot + 60.92*ffoot*rootx_vel + 26.5*rootx_vel^2 + 82.95*ffoot*rootx_vel^2 + 148.1*rootx_vel^3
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
  policy_file: /tmp/x/runs/bmhi_ArL_s1/policy.bin
  pooled:
    episodes: 30
    return_mean: 1327.11064
    return_std: 257.6156018
    mean_x_velocity: 1.693173914
    mean_length: 1000
  std_of_seed_means: 108.8267915
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1472.88326
        return_std: 299.6211308
        mean_x_velocity: 1.838867023
        mean_length: 1000
        returns: [1520.446627, 1271.998243, 1073.492731, 1903.007074, 2063.463784, 1224.936938, 1444.307892, 1176.487565, 1580.832451, 1469.859294]
        x_velocities: [1.881471544, 1.63811271, 1.442383536, 2.264160744, 2.430001938, 1.589370472, 1.809381677, 1.547187034, 1.951925968, 1.834674607]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1211.473151
        return_std: 142.9887878
        mean_x_velocity: 1.577351684
        mean_length: 1000
        returns: [1475.140487, 1106.058224, 1030.021387, 1171.448523, 1141.78996, 1162.568974, 1441.214416, 1324.770307, 1172.312641, 1089.406594]
        x_velocities: [1.84265127, 1.470427802, 1.396697637, 1.537074799, 1.503787667, 1.527781161, 1.806400215, 1.691479192, 1.543525456, 1.453691642]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1296.975508
        return_std: 230.9739548
        mean_x_velocity: 1.663303033
        mean_length: 1000
        returns: [1708.437067, 1061.488026, 1680.585225, 1053.811997, 1060.671605, 1279.551667, 1108.780374, 1396.842413, 1326.9292, 1292.657507]
        x_velocities: [2.079163517, 1.428593462, 2.046556145, 1.422946191, 1.425613763, 1.642213404, 1.476574607, 1.763242585, 1.690732615, 1.657394044]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/half_cheetah_expert.bin
  pooled:
    episodes: 30
    return_mean: 5639.95614
    return_std: 61.33952041
    mean_x_velocity: 6.058532234
    mean_length: 1000
  std_of_seed_means: 12.81281263
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 5626.714474
        return_std: 40.37163878
        mean_x_velocity: 6.045406152
        mean_length: 1000
        returns: [5670.926512, 5564.906078, 5606.295614, 5627.582219, 5642.305869, 5698.496953, 5600.122308, 5613.043252, 5578.336339, 5665.129598]
        x_velocities: [6.092455107, 5.980505745, 6.025123054, 6.046277447, 6.061758187, 6.117106134, 6.018087268, 6.031368076, 5.996536386, 6.084844114]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 5635.865019
        return_std: 76.98615202
        mean_x_velocity: 6.055015535
        mean_length: 1000
        returns: [5740.795305, 5508.353431, 5657.983064, 5599.708524, 5708.45508, 5710.299066, 5514.178727, 5590.247435, 5685.357194, 5643.27236]
        x_velocities: [6.160380203, 5.92323902, 6.079091017, 6.01886863, 6.126557826, 6.131562848, 5.934895532, 6.008474008, 6.104181217, 6.062905045]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 5657.288927
        return_std: 56.90666894
        mean_x_velocity: 6.075175014
        mean_length: 1000
        returns: [5698.673936, 5607.682882, 5588.139721, 5608.342697, 5740.790105, 5620.475944, 5632.441964, 5706.214454, 5748.904439, 5621.223131]
        x_velocities: [6.120290483, 6.025886103, 6.004587409, 6.02667108, 6.157616057, 6.036842064, 6.047678823, 6.12256541, 6.170204658, 6.039408056]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 100
  return_mean: 5260.170677
  return_std: 68.52549585
expert_reference: expert_demos
expert_return: 5260.170677
return_ratio: 0.2522942165
correlation:
  pearson: 0.9962554725
  pearson_without_learner: 0.9996101068
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 5606.869722, 56499.74665, 1000]
    - [expert_policy_rollouts, 5624.405185, 55710.91488, 1000]
    - [expert_policy_rollouts, 5616.655601, 55813.17277, 1000]
    - [expert_policy_rollouts, 5594.431746, 56101.86885, 1000]
    - [expert_policy_rollouts, 5691.660904, 57924.61207, 1000]
    - [expert_policy_rollouts, 5661.33955, 56882.0124, 1000]
    - [expert_policy_rollouts, 5553.067325, 55169.437, 1000]
    - [expert_policy_rollouts, 5666.927337, 58812.70828, 1000]
    - [expert_policy_rollouts, 5653.474002, 57794.94215, 1000]
    - [expert_policy_rollouts, 5624.070541, 56875.65937, 1000]
    - [expert_policy_rollouts, 5616.549071, 57380.33768, 1000]
    - [expert_policy_rollouts, 5711.550922, 59388.28955, 1000]
    - [expert_policy_rollouts, 5670.81147, 57304.36012, 1000]
    - [expert_policy_rollouts, 5652.86555, 56379.56766, 1000]
    - [expert_policy_rollouts, 5683.53291, 58483.38006, 1000]
    - [expert_policy_rollouts, 5587.838547, 56423.00997, 1000]
    - [expert_policy_rollouts, 5657.098791, 56675.74884, 1000]
    - [expert_policy_rollouts, 5713.166104, 58151.68183, 1000]
    - [expert_policy_rollouts, 5620.013315, 56288.51297, 1000]
    - [expert_policy_rollouts, 5599.58568, 56334.82196, 1000]
    - [expert_policy_rollouts, 5777.899189, 60780.24131, 1000]
    - [expert_policy_rollouts, 5589.613914, 56082.66692, 1000]
    - [expert_policy_rollouts, 5663.894599, 57550.72364, 1000]
    - [expert_policy_rollouts, 5681.955439, 57851.73072, 1000]
    - [expert_policy_rollouts, 5491.572499, 53507.55597, 1000]
    - [expert_policy_rollouts, 5667.094429, 58867.01431, 1000]
    - [expert_policy_rollouts, 5609.370264, 55411.44752, 1000]
    - [expert_policy_rollouts, 5664.687068, 57376.22366, 1000]
    - [expert_policy_rollouts, 5643.495763, 56932.63847, 1000]
    - [expert_policy_rollouts, 5568.981601, 55863.26459, 1000]
    - [expert_policy_rollouts, 5703.370383, 58241.27424, 1000]
    - [expert_policy_rollouts, 5669.212104, 57812.68698, 1000]
    - [expert_policy_rollouts, 5636.828758, 56970.51079, 1000]
    - [expert_policy_rollouts, 5687.879326, 58399.8255, 1000]
    - [expert_policy_rollouts, 5571.773934, 54601.1625, 1000]
    - [expert_policy_rollouts, 5615.938274, 56519.30781, 1000]
    - [expert_policy_rollouts, 5565.794153, 55062.75575, 1000]
    - [expert_policy_rollouts, 5613.227516, 56499.07451, 1000]
    - [expert_policy_rollouts, 5674.989732, 58575.83928, 1000]
    - [expert_policy_rollouts, 5578.039538, 56221.71165, 1000]
    - [expert_policy_rollouts, 5679.422712, 57209.72071, 1000]
    - [expert_policy_rollouts, 5507.31518, 54778.13445, 1000]
    - [expert_policy_rollouts, 5682.240744, 59074.00739, 1000]
    - [expert_policy_rollouts, 5571.854482, 55757.00411, 1000]
    - [expert_policy_rollouts, 5616.011376, 56529.80079, 1000]
    - [expert_policy_rollouts, 5627.243964, 57721.39978, 1000]
    - [expert_policy_rollouts, 5551.539162, 55029.80659, 1000]
    - [expert_policy_rollouts, 5642.677896, 57106.33869, 1000]
    - [expert_policy_rollouts, 5675.702021, 57815.5002, 1000]
    - [expert_policy_rollouts, 5657.47645, 57911.7343, 1000]
    - [non_expert_demos, 2174.461132, -5144.911589, 1000]
    - [non_expert_demos, 2238.504833, -4666.42054, 1000]
    - [non_expert_demos, 2381.159331, -2907.801079, 1000]
    - [non_expert_demos, 2290.359535, -3976.00058, 1000]
    - [non_expert_demos, 2030.073683, -6748.188909, 1000]
    - [non_expert_demos, 2463.701224, -2062.68961, 1000]
    - [non_expert_demos, 2285.122749, -4032.448164, 1000]
    - [non_expert_demos, 2283.553456, -4059.702627, 1000]
    - [non_expert_demos, 2126.655732, -5723.34831, 1000]
    - [non_expert_demos, 2286.56797, -4011.000074, 1000]
    - [non_expert_demos, 2312.804213, -3761.606607, 1000]
    - [non_expert_demos, 2064.029238, -6263.53248, 1000]
    - [non_expert_demos, 2453.879998, -2327.237262, 1000]
    - [non_expert_demos, 1957.985227, -7461.205018, 1000]
    - [non_expert_demos, 2253.091117, -4120.72512, 1000]
    - [non_expert_demos, 2369.583829, -3109.235039, 1000]
    - [non_expert_demos, 2397.543881, -2884.875363, 1000]
    - [non_expert_demos, 2465.650439, -2202.370913, 1000]
    - [non_expert_demos, 2194.465919, -5273.601747, 1000]
    - [non_expert_demos, 2262.963228, -4320.673511, 1000]
    - [learner_rollouts, 1063.170073, -14687.39756, 1000]
    - [learner_rollouts, 1505.602815, -9882.293026, 1000]
    - [learner_rollouts, 1076.628983, -14432.2088, 1000]
    - [learner_rollouts, 1111.838521, -13992.8443, 1000]
    - [learner_rollouts, 1261.143455, -12398.39407, 1000]
    - [learner_rollouts, 1282.144863, -12190.59347, 1000]
    - [learner_rollouts, 1436.652721, -10332.44334, 1000]
    - [learner_rollouts, 1091.998981, -14230.30188, 1000]
    - [learner_rollouts, 1320.702764, -11541.50119, 1000]
    - [learner_rollouts, 1297.749054, -12114.38404, 1000]
    - [learner_rollouts, 1275.930129, -12070.13461, 1000]
    - [learner_rollouts, 1351.715248, -11116.55477, 1000]
    - [learner_rollouts, 1151.767037, -13481.92797, 1000]
    - [learner_rollouts, 1397.721579, -10961.75198, 1000]
    - [learner_rollouts, 1090.084218, -14237.91914, 1000]
    - [learner_rollouts, 1524.894617, -9732.107431, 1000]
    - [learner_rollouts, 1200.96074, -13055.6036, 1000]
    - [learner_rollouts, 1117.595163, -14109.67929, 1000]
    - [learner_rollouts, 1108.693637, -14143.02893, 1000]
    - [learner_rollouts, 1679.079202, -7340.816236, 1000]
    - [learner_rollouts, 1118.242046, -13888.16669, 1000]
    - [learner_rollouts, 1062.984967, -14529.98022, 1000]
    - [learner_rollouts, 1101.741725, -14050.11387, 1000]
    - [learner_rollouts, 1077.442236, -14410.36734, 1000]
    - [learner_rollouts, 1033.234263, -14818.34046, 1000]
    - [learner_rollouts, 1330.663521, -11541.80208, 1000]
    - [learner_rollouts, 1109.539954, -14144.96804, 1000]
    - [learner_rollouts, 1289.046278, -12041.9071, 1000]
    - [learner_rollouts, 1409.818012, -10521.40378, 1000]
    - [learner_rollouts, 1117.169755, -13992.94936, 1000]
    - [learner_rollouts, 1122.819185, -14108.21629, 1000]
    - [learner_rollouts, 1150.647228, -13713.53309, 1000]
    - [learner_rollouts, 1671.220188, -7380.215914, 1000]
    - [learner_rollouts, 1349.980771, -11162.6799, 1000]
    - [learner_rollouts, 1619.522296, -8845.9928, 1000]
    - [learner_rollouts, 1306.353666, -11840.00497, 1000]
    - [learner_rollouts, 1070.036765, -14482.32014, 1000]
    - [learner_rollouts, 1176.240908, -13532.13609, 1000]
    - [learner_rollouts, 1431.865907, -9737.896867, 1000]
    - [learner_rollouts, 1386.184222, -10789.0983, 1000]
    - [learner_rollouts, 1319.809793, -11639.09825, 1000]
    - [learner_rollouts, 1911.892186, -4286.809966, 1000]
    - [learner_rollouts, 1167.635446, -13409.55338, 1000]
    - [learner_rollouts, 1070.595106, -14497.96685, 1000]
    - [learner_rollouts, 1147.423232, -13554.95288, 1000]
    - [learner_rollouts, 1257.029971, -12571.96155, 1000]
    - [learner_rollouts, 1695.288761, -7115.505696, 1000]
    - [learner_rollouts, 1101.467745, -14127.55243, 1000]
    - [learner_rollouts, 1277.050912, -11873.58767, 1000]
    - [learner_rollouts, 1144.245871, -13567.54733, 1000]
    - [learner_rollouts, 1057.742048, -14523.92404, 1000]
    - [learner_rollouts, 1134.965037, -13611.70601, 1000]
    - [learner_rollouts, 1274.053161, -12225.96814, 1000]
    - [learner_rollouts, 1497.188381, -9239.454889, 1000]
    - [learner_rollouts, 1055.816727, -14590.93211, 1000]
    - [learner_rollouts, 1034.975779, -14877.82206, 1000]
    - [learner_rollouts, 1068.545465, -14480.89767, 1000]
    - [learner_rollouts, 1100.855526, -14209.15189, 1000]
    - [learner_rollouts, 1324.692824, -11425.2368, 1000]
    - [learner_rollouts, 1113.459485, -13942.27473, 1000]
    - [learner_rollouts, 1082.06915, -14270.12823, 1000]
    - [learner_rollouts, 1054.881223, -14694.78375, 1000]
    - [learner_rollouts, 1222.117717, -12927.59347, 1000]
    - [learner_rollouts, 1247.848372, -12422.04672, 1000]
    - [learner_rollouts, 1431.216358, -10509.03131, 1000]
    - [learner_rollouts, 1113.468568, -13878.14813, 1000]
    - [learner_rollouts, 1134.551875, -13930.26806, 1000]
    - [learner_rollouts, 1394.543215, -10961.91316, 1000]
    - [learner_rollouts, 2039.048133, -2995.308511, 1000]
    - [learner_rollouts, 1859.835699, -5217.900462, 1000]
    - [learner_rollouts, 1037.888929, -14846.5792, 1000]
    - [learner_rollouts, 1516.192697, -8810.57657, 1000]
    - [learner_rollouts, 1328.545866, -11626.51805, 1000]
    - [learner_rollouts, 1297.87978, -11773.33257, 1000]
    - [learner_rollouts, 1233.612016, -12827.5202, 1000]
    - [learner_rollouts, 1303.619257, -11663.09062, 1000]
    - [learner_rollouts, 1343.675604, -11486.01239, 1000]
    - [learner_rollouts, 1318.408135, -11574.67211, 1000]
    - [learner_rollouts, 1175.789657, -13319.0776, 1000]
    - [learner_rollouts, 1159.555923, -13521.51065, 1000]
wasserstein:
  w1: 1.848610584
  w2: 1.944838043
  states_per_set: 1000
  expert_states_available: 100000
  learner_states_available: 30000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (z-score fit: expert std)"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 11.73467644

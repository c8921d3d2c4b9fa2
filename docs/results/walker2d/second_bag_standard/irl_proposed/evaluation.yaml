# treward evaluate --reward runs/walker2d_bag2_s0/reward.yaml --policy runs/walker2d_bag2_s0/policy.bin --bag walker2d_seed2000.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 4.04*foot_joint + 169.5*rootx_vel + 0.08008*leg_joint_vel + 10.9*foot_joint*rootx_vel - 38.99*foot_joint*leg_joint_vel + 22.01*rootx_vel*leg_joint_vel - 233.9*foot_joint*rootx_vel*leg_joint_vel - 2.563*rooty_vel - 49.7*foot_joint*rooty_vel + 5.925*rootx_vel*rooty_vel - 281.4*foot_joint*rootx_vel*rooty_vel - 20.13*foot_left_joint - 151*foot_left_joint*rootx_vel + 474.2*rootx_vel^2 - 516.9*foot_left_joint*rootx_vel^2 + 958.5*rootx_vel^3
reward_parameters: 16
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
  policy_file: runs/walker2d_bag2_s0/policy.bin
  pooled:
    episodes: 30
    return_mean: 261.6728203
    return_std: 103.4670961
    mean_x_velocity: 1.017265551
    mean_length: 136.4
  std_of_seed_means: 9.202074626
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 274.5742078
        return_std: 106.0712845
        mean_x_velocity: 1.18203171
        mean_length: 124.2
        returns: [251.9103768, 185.8389746, 210.3366579, 407.1956516, 205.0175157, 522.6072771, 197.5120043, 201.5569716, 330.2216613, 233.5449867]
        x_velocities: [1.17517867, 1.242766321, 1.025899633, 1.22836414, 0.9747051061, 1.540322924, 1.248053115, 0.9794152192, 1.21965694, 1.185955034]
        lengths: [116, 83, 104, 183, 104, 206, 88, 102, 149, 107]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 256.6995963
        return_std: 113.4377015
        mean_x_velocity: 0.8752266106
        mean_length: 147.2
        returns: [226.0518125, 525.298138, 173.4756205, 353.0831558, 323.2521332, 173.8899595, 196.120743, 117.3920475, 192.2788214, 286.153532]
        x_velocities: [0.8871035993, 0.3131366958, 1.020613125, 1.169181791, 0.6277778072, 1.025524227, 1.338508315, 0.2934884377, 1.239274382, 0.8376577274]
        lengths: [120, 401, 86, 163, 199, 86, 84, 91, 86, 156]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 253.7446568
        return_std: 87.99463537
        mean_x_velocity: 0.9945383333
        mean_length: 137.8
        returns: [486.4455611, 285.5882989, 296.6601288, 204.3504051, 198.9224813, 163.5723061, 253.0295146, 258.0783313, 192.1414912, 198.6580491]
        x_velocities: [1.308885601, 0.02339870751, 1.077761848, 1.325838836, 0.9927002281, 1.184447915, 1.112105954, 0.3689929267, 1.264193111, 1.287058205]
        lengths: [211, 280, 143, 88, 100, 75, 120, 189, 85, 87]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/walker2d_expert.bin
  pooled:
    episodes: 30
    return_mean: 4018.965444
    return_std: 29.67589132
    mean_x_velocity: 3.021855501
    mean_length: 1000
  std_of_seed_means: 2.556188331
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 4015.359786
        return_std: 25.6836677
        mean_x_velocity: 3.018262418
        mean_length: 1000
        returns: [3987.47126, 4066.244943, 4041.590489, 3977.083053, 4013.603465, 4022.434405, 3992.68951, 4010.386398, 4006.559637, 4035.534702]
        x_velocities: [2.990417399, 3.069207181, 3.044540409, 2.979953926, 3.016476371, 3.025299582, 2.995547691, 3.013286608, 3.009426591, 3.038468418]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 4020.993157
        return_std: 36.57201999
        mean_x_velocity: 3.023882717
        mean_length: 1000
        returns: [4053.49653, 3976.779191, 4044.868042, 3960.278907, 4008.556866, 3971.220111, 4033.066271, 4046.650383, 4055.947632, 4059.067637]
        x_velocities: [3.0564147, 2.979680217, 3.047797179, 2.963124069, 3.011431683, 2.974087854, 3.0359325, 3.049577959, 3.058841072, 3.061939935]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 4020.543388
        return_std: 25.00419659
        mean_x_velocity: 3.023421369
        mean_length: 1000
        returns: [3970.152458, 3984.547812, 4028.354937, 4045.898369, 4034.762471, 4046.680264, 4042.39284, 4025.586934, 4024.175851, 4002.881947]
        x_velocities: [2.973001874, 2.987491797, 3.031198921, 3.048779041, 3.037637975, 3.049566835, 3.045277399, 3.028456135, 3.027026798, 3.00577691]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 150
  return_mean: 3757.97561
  return_std: 845.6412371
expert_reference: expert_demos
expert_return: 3757.97561
return_ratio: 0.06963132479
correlation:
  pearson: 0.9885843678
  pearson_without_learner: 0.9936621976
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4045.953301, 97348.13078, 1000]
    - [expert_policy_rollouts, 4054.00865, 97776.86753, 1000]
    - [expert_policy_rollouts, 4031.742455, 96848.97333, 1000]
    - [expert_policy_rollouts, 3981.842313, 95273.48993, 1000]
    - [expert_policy_rollouts, 4060.853041, 97139.42363, 1000]
    - [expert_policy_rollouts, 4005.333509, 95512.37658, 1000]
    - [expert_policy_rollouts, 4013.907606, 95917.47866, 1000]
    - [expert_policy_rollouts, 4009.013985, 96242.50215, 1000]
    - [expert_policy_rollouts, 3982.798999, 94742.20392, 1000]
    - [expert_policy_rollouts, 4055.262598, 97927.17788, 1000]
    - [expert_policy_rollouts, 3985.191959, 94714.58396, 1000]
    - [expert_policy_rollouts, 4043.207141, 97380.86179, 1000]
    - [expert_policy_rollouts, 4062.52528, 97991.56588, 1000]
    - [expert_policy_rollouts, 3950.224562, 94048.64057, 1000]
    - [expert_policy_rollouts, 4037.345345, 96831.02679, 1000]
    - [expert_policy_rollouts, 4018.180779, 95804.5079, 1000]
    - [expert_policy_rollouts, 4014.791634, 96108.22329, 1000]
    - [expert_policy_rollouts, 4035.018343, 97428.8863, 1000]
    - [expert_policy_rollouts, 3979.93844, 94750.35748, 1000]
    - [expert_policy_rollouts, 4045.03225, 97070.8628, 1000]
    - [expert_policy_rollouts, 3966.000724, 94279.70044, 1000]
    - [expert_policy_rollouts, 4036.632032, 96784.57037, 1000]
    - [expert_policy_rollouts, 3928.970546, 90350.52604, 1000]
    - [expert_policy_rollouts, 3986.854434, 94055.81878, 1000]
    - [expert_policy_rollouts, 4007.5295, 95834.89499, 1000]
    - [expert_policy_rollouts, 4011.67417, 97059.85346, 1000]
    - [expert_policy_rollouts, 4032.77533, 96561.3461, 1000]
    - [expert_policy_rollouts, 4029.833154, 96543.9629, 1000]
    - [expert_policy_rollouts, 3997.023582, 96618.61414, 1000]
    - [expert_policy_rollouts, 4019.279167, 96070.77904, 1000]
    - [expert_policy_rollouts, 4073.99987, 98099.32057, 1000]
    - [expert_policy_rollouts, 4022.617079, 96381.89379, 1000]
    - [expert_policy_rollouts, 4039.039212, 97018.05281, 1000]
    - [expert_policy_rollouts, 4024.1192, 96694.47094, 1000]
    - [expert_policy_rollouts, 4020.283574, 97449.45843, 1000]
    - [expert_policy_rollouts, 4019.665821, 95381.65282, 1000]
    - [expert_policy_rollouts, 4069.395052, 98719.70314, 1000]
    - [expert_policy_rollouts, 4049.513388, 97499.82187, 1000]
    - [expert_policy_rollouts, 4007.130887, 95311.19243, 1000]
    - [expert_policy_rollouts, 4050.929445, 98008.21517, 1000]
    - [expert_policy_rollouts, 3980.533818, 94010.23018, 1000]
    - [expert_policy_rollouts, 4011.048945, 95408.844, 1000]
    - [expert_policy_rollouts, 4000.481475, 95358.24843, 1000]
    - [expert_policy_rollouts, 4034.727519, 96702.59961, 1000]
    - [expert_policy_rollouts, 4034.055701, 96564.04529, 1000]
    - [expert_policy_rollouts, 3985.88706, 95307.90168, 1000]
    - [expert_policy_rollouts, 4020.685043, 95323.72138, 1000]
    - [expert_policy_rollouts, 3856.45903, 86206.34715, 1000]
    - [expert_policy_rollouts, 4040.762838, 97318.66044, 1000]
    - [expert_policy_rollouts, 4032.593845, 96106.25322, 1000]
    - [non_expert_demos, 637.7768632, 3840.766535, 1000]
    - [non_expert_demos, 1060.184176, 13195.89858, 1000]
    - [non_expert_demos, 1426.068846, 33141.798, 1000]
    - [non_expert_demos, 874.5320589, 8235.953805, 1000]
    - [non_expert_demos, 706.3708035, 7211.526554, 1000]
    - [non_expert_demos, 944.2946878, 9437.870855, 1000]
    - [non_expert_demos, 767.8852687, 8966.351571, 1000]
    - [non_expert_demos, 754.2299345, 4812.468477, 1000]
    - [non_expert_demos, 695.3990971, 5523.863215, 1000]
    - [non_expert_demos, 1048.271995, 5144.977374, 1000]
    - [non_expert_demos, 791.9658636, 6501.108432, 1000]
    - [non_expert_demos, 1125.981199, 21844.58675, 1000]
    - [non_expert_demos, 921.024478, 7030.743057, 1000]
    - [non_expert_demos, 88.64664851, -6365.473269, 1000]
    - [non_expert_demos, 629.640747, 6618.1253, 1000]
    - [non_expert_demos, 1214.335485, 6696.305993, 1000]
    - [non_expert_demos, 916.0769181, -5861.814475, 1000]
    - [non_expert_demos, 1353.088535, 8144.531302, 1000]
    - [non_expert_demos, 701.1241979, 7784.752696, 1000]
    - [non_expert_demos, 559.0304141, 19833.61716, 1000]
    - [non_expert_demos, 583.2503592, 3964.773209, 1000]
    - [non_expert_demos, 502.1813656, -1059.367424, 1000]
    - [non_expert_demos, 1014.326157, 14661.05767, 1000]
    - [non_expert_demos, 1150.82898, 13537.58576, 1000]
    - [non_expert_demos, 911.0215211, -6076.749329, 1000]
    - [non_expert_demos, 908.1525391, 22463.8284, 1000]
    - [non_expert_demos, 565.3309964, 4053.177197, 1000]
    - [non_expert_demos, 793.051871, 8270.149324, 1000]
    - [non_expert_demos, 803.6180516, 7364.237028, 1000]
    - [non_expert_demos, 842.0524987, 6857.445718, 1000]
    - [non_expert_demos, 1070.653039, 11651.33685, 1000]
    - [non_expert_demos, 976.4475132, 11225.61258, 1000]
    - [non_expert_demos, 937.022553, 5731.995359, 1000]
    - [non_expert_demos, 867.5024764, 14564.71177, 1000]
    - [non_expert_demos, 735.3838048, 9205.125851, 1000]
    - [non_expert_demos, 1004.253359, 10789.14403, 1000]
    - [non_expert_demos, 1106.532552, 18850.25135, 1000]
    - [non_expert_demos, 530.5193767, 8270.704273, 1000]
    - [non_expert_demos, 940.4194778, 4321.809283, 1000]
    - [non_expert_demos, 607.9962089, -5476.952326, 1000]
    - [non_expert_demos, 1129.796698, 12718.92011, 1000]
    - [non_expert_demos, 1126.581694, 21031.51767, 1000]
    - [non_expert_demos, 1032.778957, 13277.77174, 1000]
    - [non_expert_demos, 944.6373431, 17353.61261, 1000]
    - [non_expert_demos, 1258.248055, 16775.16015, 1000]
    - [non_expert_demos, 500.116603, 872.8777287, 1000]
    - [non_expert_demos, 859.5357006, -6040.713598, 1000]
    - [non_expert_demos, 1118.664563, 12842.71421, 1000]
    - [non_expert_demos, 1087.439585, 19289.0252, 1000]
    - [non_expert_demos, 825.7445709, 14253.31548, 1000]
    - [learner_rollouts, 118.9186165, 1675.682247, 94]
    - [learner_rollouts, 661.8520942, 16038.97383, 235]
    - [learner_rollouts, 237.2209537, 5655.901979, 111]
    - [learner_rollouts, 240.8096087, 4731.851009, 109]
    - [learner_rollouts, 173.321536, 3367.372578, 86]
    - [learner_rollouts, 157.0566023, 3850.011119, 74]
    - [learner_rollouts, 246.5412567, 5885.39098, 110]
    - [learner_rollouts, 178.140825, 3446.12374, 88]
    - [learner_rollouts, 177.3957187, 4587.81788, 78]
    - [learner_rollouts, 184.7879949, 4825.82813, 82]
    - [learner_rollouts, 108.4739925, 882.359074, 234]
    - [learner_rollouts, 183.6334952, 4725.188189, 83]
    - [learner_rollouts, 160.3107959, 3066.762518, 79]
    - [learner_rollouts, 200.940351, 3460.483638, 101]
    - [learner_rollouts, 119.8468079, 1192.236951, 220]
    - [learner_rollouts, 302.872535, 5732.124212, 304]
    - [learner_rollouts, 251.0378985, 4871.162786, 152]
    - [learner_rollouts, 258.9076371, 5402.471679, 128]
    - [learner_rollouts, 343.4091131, 7040.367739, 171]
    - [learner_rollouts, 334.777723, 7200.086501, 158]
    - [learner_rollouts, 189.8831062, 5063.838175, 85]
    - [learner_rollouts, 244.8371019, 5728.54005, 109]
    - [learner_rollouts, 266.4099825, 5374.193405, 135]
    - [learner_rollouts, 188.1603787, 4651.256948, 85]
    - [learner_rollouts, 247.6259633, 5809.746579, 113]
    - [learner_rollouts, 295.0279924, 7213.560166, 124]
    - [learner_rollouts, 246.8483828, 5789.947998, 113]
    - [learner_rollouts, 391.200872, 7676.89134, 154]
    - [learner_rollouts, 179.4101926, 4739.131474, 83]
    - [learner_rollouts, 528.1748446, 11408.72822, 229]
    - [learner_rollouts, 219.46976, 3479.310323, 109]
    - [learner_rollouts, 246.4321682, 5052.868671, 119]
    - [learner_rollouts, 267.0780967, 5239.208429, 448]
    - [learner_rollouts, 300.2027749, 5962.538908, 148]
    - [learner_rollouts, 238.7859638, 5570.06397, 112]
    - [learner_rollouts, 149.0094789, 3758.493196, 72]
    - [learner_rollouts, 165.5814442, 1876.619287, 155]
    - [learner_rollouts, 113.5987785, 1410.61427, 90]
    - [learner_rollouts, 75.28065704, 367.3610863, 268]
    - [learner_rollouts, 265.0240759, 6486.225094, 121]
    - [learner_rollouts, 195.4637348, 4869.465368, 86]
    - [learner_rollouts, 250.9217362, 5286.723245, 121]
    - [learner_rollouts, 285.2102419, 4029.278222, 172]
    - [learner_rollouts, 244.7671687, 5714.446988, 114]
    - [learner_rollouts, 123.9074681, 1557.062931, 93]
    - [learner_rollouts, 208.8909076, 4062.005191, 109]
    - [learner_rollouts, 153.9048173, 3867.814465, 73]
    - [learner_rollouts, 196.6045213, 4768.130945, 86]
    - [learner_rollouts, 152.0036255, 2188.407389, 146]
    - [learner_rollouts, 171.0621776, 4406.78508, 80]
wasserstein:
  w1: 0.8739925476
  w2: 0.9095230369
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 4092
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 14.26414048

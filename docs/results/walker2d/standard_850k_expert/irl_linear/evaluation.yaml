# treward evaluate --reward /work/main/runs/results_walker2d_standard/irl_linear/reward.yaml --policy /work/main/runs/results_walker2d_standard/irl_linear/policy.bin --bag /work/main/runs/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 122.6*rootz + 31.86*rooty - 18.93*thigh_joint - 3.106*leg_joint + 1.877*foot_joint - 29.12*thigh_left_joint - 18.9*leg_left_joint - 10.15*foot_left_joint + 171.8*rootx_vel + 4.268*rootz_vel - 2.391*rooty_vel - 2.293*thigh_joint_vel + 1.092*leg_joint_vel - 1.075*foot_joint_vel - 5.909*thigh_left_joint_vel + 1.481*leg_left_joint_vel + 6.044*foot_left_joint_vel
reward_parameters: 17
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
  policy_file: /work/main/runs/results_walker2d_standard/irl_linear/policy.bin
  pooled:
    episodes: 30
    return_mean: 1481.174157
    return_std: 1326.205316
    mean_x_velocity: 0.6695094581
    mean_length: 585.5
  std_of_seed_means: 99.70782405
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 1581.2748
        return_std: 1175.05333
        mean_x_velocity: 0.8751011167
        mean_length: 652.7
        returns: [2914.388482, 146.0586603, 28.97002735, 14.88207168, 1539.869459, 2545.938852, 2478.065194, 702.8464497, 2750.361007, 2691.367799]
        x_velocities: [1.916927484, -0.1060186849, -0.6051940556, -0.6931416957, 0.542979373, 1.548518599, 2.032119363, 0.6681904097, 1.752848852, 1.693781523]
        lengths: [1000, 164, 74, 49, 1000, 1000, 818, 422, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 1345.115864
        return_std: 1339.731015
        mean_x_velocity: 0.4336802928
        mean_length: 544.2
        returns: [2860.818329, 2920.91438, -6.600031526, 10.76392799, 2356.301452, 2773.838634, 16.32862473, 2465.258982, 11.96332238, 41.5710156]
        x_velocities: [1.863385226, 1.923334683, -1.046882736, -0.7859895448, 1.358946075, 1.776309249, -0.8209476014, 1.467727546, -0.8182458609, -0.5808341074]
        lengths: [1000, 1000, 131, 51, 1000, 1000, 93, 1000, 67, 100]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 1517.131806
        return_std: 1439.099424
        mean_x_velocity: 0.6997469647
        mean_length: 559.6
        returns: [5.609204071, 3017.218549, 11.21015425, 2745.689255, 45.20258675, 2952.727403, 2959.064033, 13.75737333, 339.9411421, 3080.898363]
        x_velocities: [-0.9314146844, 2.019673768, -0.8733242489, 1.74823615, -0.4171065522, 1.955185096, 1.961629239, -0.7161754454, 0.1672169579, 2.083549367]
        lengths: [86, 1000, 91, 1000, 78, 1000, 1000, 49, 292, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/walker2d_expert.bin
  pooled:
    episodes: 30
    return_mean: 3836.930617
    return_std: 736.5706648
    mean_x_velocity: 2.974407033
    mean_length: 956.9
  std_of_seed_means: 140.7672415
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 3717.26807
        return_std: 963.0334642
        mean_x_velocity: 2.953148585
        mean_length: 926.3
        returns: [4088.198788, 3976.674093, 4027.019782, 4057.365654, 3958.784314, 4111.538719, 831.5518066, 4003.983543, 4033.943781, 4083.62022]
        x_velocities: [3.091038385, 2.979451847, 3.029851979, 3.060181204, 2.961613202, 3.114426019, 2.164887933, 3.006799676, 3.03680813, 3.086427477]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 263, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 3758.980251
        return_std: 799.7763838
        mean_x_velocity: 2.932718303
        mean_length: 944.4
        returns: [1364.230776, 4062.48449, 4068.309183, 4028.53256, 3988.137485, 4033.255758, 4013.564034, 4040.01019, 3901.845697, 4089.432332]
        x_velocities: [2.076040833, 3.065325932, 3.07115074, 3.031344202, 2.991064617, 3.036020506, 3.016372231, 3.042867804, 2.904738605, 3.092257556]
        lengths: [444, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 4034.543532
        return_std: 32.97069701
        mean_x_velocity: 3.037354212
        mean_length: 1000
        returns: [4043.546156, 4047.089658, 4028.914267, 4044.816112, 3994.227763, 4002.735606, 4105.407036, 4065.298627, 3993.664237, 4019.735856]
        x_velocities: [3.046362616, 3.049888733, 3.031736187, 3.047619373, 2.997054704, 3.005534197, 3.108272315, 3.068082536, 2.996464689, 3.022526766]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 150
  return_mean: 3922.028774
  return_std: 490.007234
expert_reference: expert_demos
expert_return: 3922.028774
return_ratio: 0.377655097
correlation:
  pearson: 0.9742194029
  pearson_without_learner: 0.9863736361
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4032.250789, 103833.7623, 1000]
    - [expert_policy_rollouts, 1085.237426, 28743.04174, 326]
    - [expert_policy_rollouts, 4043.428213, 104267.3825, 1000]
    - [expert_policy_rollouts, 4079.50385, 104209.6165, 1000]
    - [expert_policy_rollouts, 4031.986803, 103954.7547, 1000]
    - [expert_policy_rollouts, 4060.615102, 104128.4101, 1000]
    - [expert_policy_rollouts, 4033.334927, 104061.6947, 1000]
    - [expert_policy_rollouts, 448.9963569, 15639.35572, 195]
    - [expert_policy_rollouts, 4085.297932, 104543.4373, 1000]
    - [expert_policy_rollouts, 3947.803687, 102529.7722, 1000]
    - [expert_policy_rollouts, 4049.544596, 103483.041, 1000]
    - [expert_policy_rollouts, 4019.333784, 103859.1337, 1000]
    - [expert_policy_rollouts, 4098.516525, 104335.2927, 1000]
    - [expert_policy_rollouts, 4015.679412, 103859.2874, 1000]
    - [expert_policy_rollouts, 4022.418426, 103964.4036, 1000]
    - [expert_policy_rollouts, 4040.719211, 103808.5294, 1000]
    - [expert_policy_rollouts, 4038.66035, 103716.2588, 1000]
    - [expert_policy_rollouts, 4032.753717, 103608.1372, 1000]
    - [expert_policy_rollouts, 4046.441712, 104037.5971, 1000]
    - [expert_policy_rollouts, 4008.311891, 103681.7859, 1000]
    - [expert_policy_rollouts, 1117.589833, 30373.48967, 338]
    - [expert_policy_rollouts, 3958.439073, 102019.7378, 1000]
    - [expert_policy_rollouts, 4055.526502, 103875.3151, 1000]
    - [expert_policy_rollouts, 4030.680805, 103640.0667, 1000]
    - [expert_policy_rollouts, 4014.40133, 103532.3302, 1000]
    - [expert_policy_rollouts, 4006.60223, 103252.2434, 1000]
    - [expert_policy_rollouts, 4039.297064, 103594.598, 1000]
    - [expert_policy_rollouts, 4034.486562, 103921.5062, 1000]
    - [expert_policy_rollouts, 4025.977708, 103526.4671, 1000]
    - [expert_policy_rollouts, 4008.14882, 103288.4959, 1000]
    - [expert_policy_rollouts, 4033.945428, 103649.7255, 1000]
    - [expert_policy_rollouts, 4067.911033, 103916.6924, 1000]
    - [expert_policy_rollouts, 4065.914883, 104124.5019, 1000]
    - [expert_policy_rollouts, 4031.294035, 103790.6444, 1000]
    - [expert_policy_rollouts, 4052.532859, 103678.078, 1000]
    - [expert_policy_rollouts, 4037.090235, 103465.2258, 1000]
    - [expert_policy_rollouts, 4051.54142, 103903.3666, 1000]
    - [expert_policy_rollouts, 4047.981407, 103605.634, 1000]
    - [expert_policy_rollouts, 4086.938665, 104442.0278, 1000]
    - [expert_policy_rollouts, 715.3479529, 20122.20472, 236]
    - [expert_policy_rollouts, 4106.035616, 104566.8316, 1000]
    - [expert_policy_rollouts, 4053.822611, 103718.2904, 1000]
    - [expert_policy_rollouts, 4028.975543, 103749.0835, 1000]
    - [expert_policy_rollouts, 4036.699236, 103787.7267, 1000]
    - [expert_policy_rollouts, 4033.490085, 104214.3408, 1000]
    - [expert_policy_rollouts, 4075.160342, 104236.4152, 1000]
    - [expert_policy_rollouts, 4025.330312, 104034.1278, 1000]
    - [expert_policy_rollouts, 704.1812023, 20126.55504, 250]
    - [expert_policy_rollouts, 4060.928096, 103978.1399, 1000]
    - [expert_policy_rollouts, 4019.189203, 103961.7408, 1000]
    - [non_expert_policy_rollouts, 921.4675498, 54882.49408, 1000]
    - [non_expert_policy_rollouts, 865.7625897, 54036.99995, 1000]
    - [non_expert_policy_rollouts, 437.554603, 14132.79322, 205]
    - [non_expert_policy_rollouts, 473.4748301, 15034.0844, 222]
    - [non_expert_policy_rollouts, 439.155125, 14546.29983, 220]
    - [non_expert_policy_rollouts, 416.8191925, 13476.39083, 194]
    - [non_expert_policy_rollouts, 602.5635071, 24189.31694, 382]
    - [non_expert_policy_rollouts, 525.4675453, 17374.70941, 260]
    - [non_expert_policy_rollouts, 492.4750651, 17115.37388, 256]
    - [non_expert_policy_rollouts, 541.0231116, 17422.69686, 257]
    - [non_expert_policy_rollouts, 559.8146117, 21670.9676, 347]
    - [non_expert_policy_rollouts, 486.7595785, 15326.03045, 225]
    - [non_expert_policy_rollouts, 439.0445155, 14609.25823, 216]
    - [non_expert_policy_rollouts, 935.6186123, 54738.32992, 1000]
    - [non_expert_policy_rollouts, 465.3530736, 15998.46269, 245]
    - [non_expert_policy_rollouts, 563.7360668, 20989.49574, 325]
    - [non_expert_policy_rollouts, 559.3904968, 20010.34127, 309]
    - [non_expert_policy_rollouts, 414.3990001, 13887.57257, 209]
    - [non_expert_policy_rollouts, 922.4026161, 41997.71841, 704]
    - [non_expert_policy_rollouts, 456.2502769, 15318.48548, 224]
    - [non_expert_policy_rollouts, 555.0830107, 18986.77749, 286]
    - [non_expert_policy_rollouts, 463.1594766, 17584.54101, 283]
    - [non_expert_policy_rollouts, 655.7427145, 26361.01445, 427]
    - [non_expert_policy_rollouts, 434.9439196, 14860.56544, 224]
    - [non_expert_policy_rollouts, 464.298236, 14873.6028, 217]
    - [non_expert_policy_rollouts, 474.986821, 15986.39064, 236]
    - [non_expert_policy_rollouts, 963.3302749, 55919.25554, 1000]
    - [non_expert_policy_rollouts, 529.4518844, 16713.30105, 247]
    - [non_expert_policy_rollouts, 955.4920237, 55107.90403, 1000]
    - [non_expert_policy_rollouts, 444.0576196, 14683.86068, 213]
    - [non_expert_policy_rollouts, 618.4923495, 23115.95473, 364]
    - [non_expert_policy_rollouts, 428.2814685, 30262.21245, 558]
    - [non_expert_policy_rollouts, 423.2672609, 14097.3131, 211]
    - [non_expert_policy_rollouts, 377.0974599, 27975.59326, 540]
    - [non_expert_policy_rollouts, 475.3247696, 15699.36676, 229]
    - [non_expert_policy_rollouts, 158.731031, 14804.2982, 295]
    - [non_expert_policy_rollouts, 498.5260348, 18382.58398, 287]
    - [non_expert_policy_rollouts, 424.142768, 13955.67262, 202]
    - [non_expert_policy_rollouts, 500.4569409, 15553.51952, 227]
    - [non_expert_policy_rollouts, 896.3830018, 54674.41304, 1000]
    - [non_expert_policy_rollouts, 260.1765031, 19300.15812, 372]
    - [non_expert_policy_rollouts, 395.0778476, 12881.32432, 189]
    - [non_expert_policy_rollouts, 205.034844, 17969.87276, 357]
    - [non_expert_policy_rollouts, 614.0486083, 22131.40134, 344]
    - [non_expert_policy_rollouts, 440.7517883, 16280.79831, 256]
    - [non_expert_policy_rollouts, 546.5769145, 19165.36738, 289]
    - [non_expert_policy_rollouts, 62.52282019, 14841.26633, 331]
    - [non_expert_policy_rollouts, 415.6854769, 14026.30293, 212]
    - [non_expert_policy_rollouts, 588.0309025, 24259.69731, 393]
    - [non_expert_policy_rollouts, 450.2100922, 15126.37135, 222]
    - [learner_rollouts, 2796.020201, 89713.40989, 1000]
    - [learner_rollouts, 9.543944583, 2545.944206, 49]
    - [learner_rollouts, 2701.580379, 89275.63791, 1000]
    - [learner_rollouts, 2016.819848, 80172.11096, 1000]
    - [learner_rollouts, 2919.485315, 91940.12351, 1000]
    - [learner_rollouts, 18.57891546, 3408.018061, 68]
    - [learner_rollouts, 2999.67246, 91468.05947, 1000]
    - [learner_rollouts, 3033.684736, 92642.88196, 1000]
    - [learner_rollouts, 2156.006061, 79878.85659, 1000]
    - [learner_rollouts, 2737.746061, 89120.36975, 1000]
    - [learner_rollouts, 2999.520518, 92482.14802, 1000]
    - [learner_rollouts, 10.59426793, 2552.081626, 49]
    - [learner_rollouts, 2783.764452, 89894.8215, 1000]
    - [learner_rollouts, 7.82663641, 4611.857359, 93]
    - [learner_rollouts, 2383.985935, 84865.91938, 1000]
    - [learner_rollouts, 2825.415147, 90205.75517, 1000]
    - [learner_rollouts, 13.49419204, 2637.810123, 50]
    - [learner_rollouts, 12.07012948, 2601.799166, 50]
    - [learner_rollouts, 2887.439109, 87343.30469, 964]
    - [learner_rollouts, 2662.332629, 88211.27042, 1000]
    - [learner_rollouts, 2578.67233, 87219.86834, 1000]
    - [learner_rollouts, 995.890788, 34854.32763, 430]
    - [learner_rollouts, 137.5950149, 9578.641363, 152]
    - [learner_rollouts, 17.67293883, 3759.633918, 78]
    - [learner_rollouts, 13.92208308, 2593.568972, 49]
    - [learner_rollouts, 8.681718248, 2482.976857, 48]
    - [learner_rollouts, 29.58326346, 3745.564617, 74]
    - [learner_rollouts, 2906.563139, 90908.58882, 1000]
    - [learner_rollouts, 2625.34301, 88097.8467, 1000]
    - [learner_rollouts, 2219.749267, 82660.38068, 1000]
    - [learner_rollouts, 24.78084646, 3655.876482, 73]
    - [learner_rollouts, 2742.829261, 89302.47759, 1000]
    - [learner_rollouts, 1652.015207, 76260.42445, 1000]
    - [learner_rollouts, 15.45717782, 5836.757831, 126]
    - [learner_rollouts, 2549.360885, 86354.95957, 1000]
    - [learner_rollouts, 2795.92723, 90742.58094, 1000]
    - [learner_rollouts, 6.762370148, 4040.627232, 82]
    - [learner_rollouts, 2809.955928, 90173.94403, 1000]
    - [learner_rollouts, 2204.651766, 82124.5985, 1000]
    - [learner_rollouts, 2460.236143, 84704.27022, 1000]
    - [learner_rollouts, 1122.006007, 66451.7992, 1000]
    - [learner_rollouts, 2721.330396, 88149.7491, 1000]
    - [learner_rollouts, 9.465044136, 2492.487951, 48]
    - [learner_rollouts, 14.21638705, 2861.423203, 55]
    - [learner_rollouts, 12.87023663, 2581.118409, 49]
    - [learner_rollouts, 12.91909551, 2596.2364, 49]
    - [learner_rollouts, 2517.162467, 87345.9531, 1000]
    - [learner_rollouts, 2817.20717, 90842.83775, 1000]
    - [learner_rollouts, 22.7742051, 3650.141694, 74]
    - [learner_rollouts, 3056.168341, 93444.31313, 1000]
wasserstein:
  w1: 0.628464746
  w2: 0.7154893087
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 17565
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 24.9890679

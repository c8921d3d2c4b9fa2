# treward evaluate --reward /work/main/runs/results_walker2d_standard/irl_proposed/reward.yaml --policy /work/main/runs/results_walker2d_standard/irl_proposed/policy.bin --bag /work/main/runs/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: -17.1*foot_left_joint + 181.5*rootx_vel - 147.7*foot_left_joint*rootx_vel + 483.7*rootx_vel^2 - 538.7*foot_left_joint*rootx_vel^2 + 5.858*rootz_vel + 1.868*leg_left_joint_vel + 5.994*foot_left_joint_vel - 100.8*rootz_vel*leg_left_joint_vel - 50.46*rootz_vel*foot_left_joint_vel + 15.87*leg_left_joint_vel*foot_left_joint_vel + 199.3*rootz_vel*leg_left_joint_vel*foot_left_joint_vel + 188.3*rootz - 49.38*rootz*foot_left_joint + 345.8*rootz*rootx_vel - 322.2*rootz*foot_left_joint*rootx_vel
reward_parameters: 16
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
  policy_file: /work/main/runs/results_walker2d_standard/irl_proposed/policy.bin
  pooled:
    episodes: 30
    return_mean: 387.4624743
    return_std: 175.9684185
    mean_x_velocity: 0.26704992
    mean_length: 313.7666667
  std_of_seed_means: 60.29920969
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 438.9793925
        return_std: 145.6381344
        mean_x_velocity: 0.5686489237
        mean_length: 287.4
        returns: [481.8233928, 356.4176957, 258.0846301, 712.1263651, 474.5136762, 588.0887843, 195.1797429, 529.1148831, 425.2773916, 369.1673636]
        x_velocities: [0.8559572666, -0.09929840036, 0.4689326289, 1.003237684, 0.9638384321, 0.5147672184, -0.3098587178, 0.9770189288, 0.3661593417, 0.9457348553]
        lengths: [260, 397, 176, 356, 242, 389, 284, 268, 312, 190]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 420.5555011
        return_std: 152.0783605
        mean_x_velocity: 0.206111882
        mean_length: 351.6
        returns: [547.7488525, 295.1061504, 679.0426072, 306.2420305, 246.5131281, 196.9378689, 482.7391943, 433.610518, 607.726051, 409.88861]
        x_velocities: [0.002455353837, 0.06826196237, 0.6469886927, -0.1436824447, -0.1835685097, -0.2987876683, 0.3784211679, 0.9216151746, 0.4429561385, 0.2264589534]
        lengths: [548, 277, 413, 359, 303, 282, 351, 226, 422, 335]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 302.8525294
        return_std: 194.0318915
        mean_x_velocity: 0.02638895412
        mean_length: 302.3
        returns: [175.3270549, 235.9307787, 72.58588507, 120.9720446, 526.1632575, 333.7994777, 129.6304333, 224.7253622, 620.2798218, 589.1111779]
        x_velocities: [-0.5030923729, 0.00702575332, -0.7207462243, -0.3137479175, 0.774320952, 0.3542439452, 0.2988340792, -0.3763262917, -0.05553686405, 0.798914482]
        lengths: [355, 235, 263, 177, 297, 247, 100, 362, 659, 328]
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
return_ratio: 0.09879133905
correlation:
  pearson: 0.9935605046
  pearson_without_learner: 0.9976504995
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4032.250789, 224681.8414, 1000]
    - [expert_policy_rollouts, 1085.237426, 49131.189, 326]
    - [expert_policy_rollouts, 4043.428213, 225117.671, 1000]
    - [expert_policy_rollouts, 4079.50385, 226757.383, 1000]
    - [expert_policy_rollouts, 4031.986803, 224665.9225, 1000]
    - [expert_policy_rollouts, 4060.615102, 226375.9422, 1000]
    - [expert_policy_rollouts, 4033.334927, 225634.2077, 1000]
    - [expert_policy_rollouts, 448.9963569, 26948.33328, 195]
    - [expert_policy_rollouts, 4085.297932, 227534.4623, 1000]
    - [expert_policy_rollouts, 3947.803687, 219551.4034, 1000]
    - [expert_policy_rollouts, 4049.544596, 224180.5238, 1000]
    - [expert_policy_rollouts, 4019.333784, 224040.7997, 1000]
    - [expert_policy_rollouts, 4098.516525, 227673.1261, 1000]
    - [expert_policy_rollouts, 4015.679412, 223968.1575, 1000]
    - [expert_policy_rollouts, 4022.418426, 224420.706, 1000]
    - [expert_policy_rollouts, 4040.719211, 224874.096, 1000]
    - [expert_policy_rollouts, 4038.66035, 224782.2792, 1000]
    - [expert_policy_rollouts, 4032.753717, 224165.6605, 1000]
    - [expert_policy_rollouts, 4046.441712, 225564.6438, 1000]
    - [expert_policy_rollouts, 4008.311891, 223674.1095, 1000]
    - [expert_policy_rollouts, 1117.589833, 51338.88284, 338]
    - [expert_policy_rollouts, 3958.439073, 215237.1269, 1000]
    - [expert_policy_rollouts, 4055.526502, 225255.5107, 1000]
    - [expert_policy_rollouts, 4030.680805, 224000.4165, 1000]
    - [expert_policy_rollouts, 4014.40133, 223839.0378, 1000]
    - [expert_policy_rollouts, 4006.60223, 222882.2751, 1000]
    - [expert_policy_rollouts, 4039.297064, 224607.428, 1000]
    - [expert_policy_rollouts, 4034.486562, 225217.599, 1000]
    - [expert_policy_rollouts, 4025.977708, 223061.0843, 1000]
    - [expert_policy_rollouts, 4008.14882, 223063.477, 1000]
    - [expert_policy_rollouts, 4033.945428, 224327.9948, 1000]
    - [expert_policy_rollouts, 4067.911033, 225852.3112, 1000]
    - [expert_policy_rollouts, 4065.914883, 226316.2113, 1000]
    - [expert_policy_rollouts, 4031.294035, 224754.2111, 1000]
    - [expert_policy_rollouts, 4052.532859, 225469.4108, 1000]
    - [expert_policy_rollouts, 4037.090235, 224186.7538, 1000]
    - [expert_policy_rollouts, 4051.54142, 225268.2623, 1000]
    - [expert_policy_rollouts, 4047.981407, 224583.253, 1000]
    - [expert_policy_rollouts, 4086.938665, 227546.5384, 1000]
    - [expert_policy_rollouts, 715.3479529, 35921.27268, 236]
    - [expert_policy_rollouts, 4106.035616, 228851.6846, 1000]
    - [expert_policy_rollouts, 4053.822611, 224859.2741, 1000]
    - [expert_policy_rollouts, 4028.975543, 224506.1442, 1000]
    - [expert_policy_rollouts, 4036.699236, 225181.9599, 1000]
    - [expert_policy_rollouts, 4033.490085, 225320.9793, 1000]
    - [expert_policy_rollouts, 4075.160342, 226857.3811, 1000]
    - [expert_policy_rollouts, 4025.330312, 225195.2983, 1000]
    - [expert_policy_rollouts, 704.1812023, 34000.4894, 250]
    - [expert_policy_rollouts, 4060.928096, 225945.4578, 1000]
    - [expert_policy_rollouts, 4019.189203, 224290.6903, 1000]
    - [non_expert_policy_rollouts, 921.4675498, 73949.39162, 1000]
    - [non_expert_policy_rollouts, 865.7625897, 72982.58812, 1000]
    - [non_expert_policy_rollouts, 437.554603, 22880.22076, 205]
    - [non_expert_policy_rollouts, 473.4748301, 23962.818, 222]
    - [non_expert_policy_rollouts, 439.155125, 22223.61624, 220]
    - [non_expert_policy_rollouts, 416.8191925, 21892.97256, 194]
    - [non_expert_policy_rollouts, 602.5635071, 36585.34441, 382]
    - [non_expert_policy_rollouts, 525.4675453, 27181.00411, 260]
    - [non_expert_policy_rollouts, 492.4750651, 26646.31526, 256]
    - [non_expert_policy_rollouts, 541.0231116, 27231.40379, 257]
    - [non_expert_policy_rollouts, 559.8146117, 32076.55853, 347]
    - [non_expert_policy_rollouts, 486.7595785, 24477.15051, 225]
    - [non_expert_policy_rollouts, 439.0445155, 22774.30175, 216]
    - [non_expert_policy_rollouts, 935.6186123, 73774.60412, 1000]
    - [non_expert_policy_rollouts, 465.3530736, 24277.27184, 245]
    - [non_expert_policy_rollouts, 563.7360668, 31903.31697, 325]
    - [non_expert_policy_rollouts, 559.3904968, 30524.04679, 309]
    - [non_expert_policy_rollouts, 414.3990001, 21405.70821, 209]
    - [non_expert_policy_rollouts, 922.4026161, 60752.36509, 704]
    - [non_expert_policy_rollouts, 456.2502769, 24164.41589, 224]
    - [non_expert_policy_rollouts, 555.0830107, 29449.89525, 286]
    - [non_expert_policy_rollouts, 463.1594766, 25293.75027, 283]
    - [non_expert_policy_rollouts, 655.7427145, 38329.47834, 427]
    - [non_expert_policy_rollouts, 434.9439196, 23083.15397, 224]
    - [non_expert_policy_rollouts, 464.298236, 23824.86713, 217]
    - [non_expert_policy_rollouts, 474.986821, 25157.0203, 236]
    - [non_expert_policy_rollouts, 963.3302749, 72708.65789, 1000]
    - [non_expert_policy_rollouts, 529.4518844, 26418.26102, 247]
    - [non_expert_policy_rollouts, 955.4920237, 74474.79627, 1000]
    - [non_expert_policy_rollouts, 444.0576196, 23521.87228, 213]
    - [non_expert_policy_rollouts, 618.4923495, 34876.03971, 364]
    - [non_expert_policy_rollouts, 428.2814685, 40264.42282, 558]
    - [non_expert_policy_rollouts, 423.2672609, 21974.76625, 211]
    - [non_expert_policy_rollouts, 377.0974599, 38035.51163, 540]
    - [non_expert_policy_rollouts, 475.3247696, 25197.50983, 229]
    - [non_expert_policy_rollouts, 158.731031, 19750.72543, 295]
    - [non_expert_policy_rollouts, 498.5260348, 27491.99066, 287]
    - [non_expert_policy_rollouts, 424.142768, 22465.77875, 202]
    - [non_expert_policy_rollouts, 500.4569409, 24814.50111, 227]
    - [non_expert_policy_rollouts, 896.3830018, 73764.19209, 1000]
    - [non_expert_policy_rollouts, 260.1765031, 26055.88344, 372]
    - [non_expert_policy_rollouts, 395.0778476, 20617.97322, 189]
    - [non_expert_policy_rollouts, 205.034844, 24437.55266, 357]
    - [non_expert_policy_rollouts, 614.0486083, 33846.03411, 344]
    - [non_expert_policy_rollouts, 440.7517883, 25518.91274, 256]
    - [non_expert_policy_rollouts, 546.5769145, 29652.16575, 289]
    - [non_expert_policy_rollouts, 62.52282019, 20023.28604, 331]
    - [non_expert_policy_rollouts, 415.6854769, 21587.16164, 212]
    - [non_expert_policy_rollouts, 588.0309025, 35208.14166, 393]
    - [non_expert_policy_rollouts, 450.2100922, 24108.62563, 222]
    - [learner_rollouts, 343.7684041, 30932.75949, 257]
    - [learner_rollouts, 294.7468983, 32805.28969, 310]
    - [learner_rollouts, 337.9861711, 26296.57181, 222]
    - [learner_rollouts, 629.8602467, 58242.68535, 476]
    - [learner_rollouts, 308.6815349, 22637.54892, 178]
    - [learner_rollouts, 346.7250846, 32549.06318, 287]
    - [learner_rollouts, 487.4423167, 50861.30052, 444]
    - [learner_rollouts, 547.3917809, 59094.9297, 525]
    - [learner_rollouts, 300.9599224, 25562.73553, 220]
    - [learner_rollouts, 206.1809504, 39366.92906, 404]
    - [learner_rollouts, 130.1152669, 11695.00363, 112]
    - [learner_rollouts, -27.0512462, 34114.69881, 426]
    - [learner_rollouts, 254.2352557, 21411.19923, 192]
    - [learner_rollouts, 290.2209726, 24194.88674, 190]
    - [learner_rollouts, -144.5725619, 35617.1453, 459]
    - [learner_rollouts, -83.6025177, 18549.75144, 237]
    - [learner_rollouts, 247.8426131, 26417.62882, 242]
    - [learner_rollouts, 19.95707584, 19554.70461, 219]
    - [learner_rollouts, 406.5745491, 34742.02893, 291]
    - [learner_rollouts, 342.829444, 25740.3489, 206]
    - [learner_rollouts, -78.11350798, 22992.40659, 304]
    - [learner_rollouts, 223.1736128, 19793.08408, 177]
    - [learner_rollouts, 565.3367633, 43917.65521, 326]
    - [learner_rollouts, -24.58226469, 21689.9292, 274]
    - [learner_rollouts, 460.2697805, 42490.1552, 342]
    - [learner_rollouts, 245.0070156, 27363.63974, 251]
    - [learner_rollouts, 463.2090772, 50108.54944, 461]
    - [learner_rollouts, 97.5301749, 51074.29476, 569]
    - [learner_rollouts, 171.9700996, 22695.75384, 232]
    - [learner_rollouts, 359.794104, 32404.47727, 294]
    - [learner_rollouts, 295.2627541, 28261.4181, 261]
    - [learner_rollouts, 144.4666561, 31107.58957, 330]
    - [learner_rollouts, 748.7976956, 59561.15198, 445]
    - [learner_rollouts, 404.37445, 48555.88172, 468]
    - [learner_rollouts, 224.3634613, 31373.47, 313]
    - [learner_rollouts, 158.801744, 16663.87743, 160]
    - [learner_rollouts, 76.78293741, 14233.52234, 159]
    - [learner_rollouts, 306.7395219, 24160.65611, 200]
    - [learner_rollouts, 325.5987093, 29276.05631, 260]
    - [learner_rollouts, 357.2464755, 28312.60552, 230]
    - [learner_rollouts, 732.0080931, 89587.01139, 792]
    - [learner_rollouts, 398.2661642, 29108.99041, 189]
    - [learner_rollouts, 705.3347531, 57815.03968, 443]
    - [learner_rollouts, 425.7081285, 34845.59459, 276]
    - [learner_rollouts, 679.4192427, 75148.25526, 651]
    - [learner_rollouts, 127.1181537, 32764.03099, 340]
    - [learner_rollouts, 12.42800112, 17340.61543, 219]
    - [learner_rollouts, 270.7277898, 30146.54605, 294]
    - [learner_rollouts, 216.8702009, 25465.79465, 235]
    - [learner_rollouts, 437.0718139, 37189.76793, 301]
wasserstein:
  w1: 0.7530660065
  w2: 0.7953350217
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 9413
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 15.05638158

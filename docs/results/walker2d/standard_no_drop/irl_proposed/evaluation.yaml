# treward evaluate --reward /work/main/runs/results_walker2d_standard/irl_proposed/reward.yaml --policy /work/main/runs/results_walker2d_standard/irl_proposed/policy.bin --bag /work/main/runs/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
reward_expression: 167.4*rootx_vel + 3.042*rootz_vel - 2.714*rooty_vel + 36.43*rootx_vel*rootz_vel + 5.036*rootx_vel*rooty_vel + 90.58*rootz_vel*rooty_vel + 453.2*rootx_vel*rootz_vel*rooty_vel - 20.39*foot_left_joint - 158.1*foot_left_joint*rootx_vel + 5.138*foot_joint + 0.3093*leg_joint_vel + 12.38*foot_joint*rootx_vel - 34.38*foot_joint*leg_joint_vel + 17.47*rootx_vel*leg_joint_vel - 230.8*foot_joint*rootx_vel*leg_joint_vel + 473.2*rootx_vel^2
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
    return_mean: 157.4071264
    return_std: 17.33242568
    mean_x_velocity: 0.6036781132
    mean_length: 100.6333333
  std_of_seed_means: 0.5710933861
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 158.0691206
        return_std: 16.58590592
        mean_x_velocity: 0.5675248639
        mean_length: 103
        returns: [176.136047, 138.9707064, 143.6073848, 157.0826861, 177.5645232, 148.1510935, 143.2530117, 139.6495976, 176.2827284, 179.9934277]
        x_velocities: [0.7129881421, 0.2551038965, 0.2966848316, 1.216047208, 0.761079463, 0.3376782243, 0.3173096475, 0.2961301503, 0.714551519, 0.7676755573]
        lengths: [103, 111, 111, 71, 101, 111, 109, 108, 103, 102]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 157.4768089
        return_std: 15.91247395
        mean_x_velocity: 0.5886862365
        mean_length: 100.9
        returns: [142.1792682, 136.6033512, 171.6824761, 155.5996147, 171.9793886, 166.2568716, 162.9851622, 185.5697305, 139.5083317, 142.4038942]
        x_velocities: [0.3074568146, 0.2796238545, 0.9541792635, 0.8779367497, 0.6104308624, 0.5284091493, 0.9435566388, 0.8046090301, 0.2830121083, 0.2976478938]
        lengths: [109, 107, 88, 83, 107, 109, 84, 103, 109, 110]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 156.6754496
        return_std: 19.28630068
        mean_x_velocity: 0.6548232393
        mean_length: 98
        returns: [138.7157511, 176.9935132, 153.9839478, 128.0628453, 141.4763385, 181.2809111, 173.987838, 139.2856108, 150.2459988, 182.7217414]
        x_velocities: [0.2756248435, 0.7047998571, 1.235263006, 0.1672278933, 0.2775239262, 0.8528343431, 0.6921416483, 0.2809190075, 1.213159655, 0.8487382129]
        lengths: [109, 104, 69, 110, 111, 98, 103, 109, 68, 99]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/walker2d_expert.bin
  pooled:
    episodes: 30
    return_mean: 4014.237629
    return_std: 36.99072947
    mean_x_velocity: 3.01713869
    mean_length: 1000
  std_of_seed_means: 2.327986581
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 10
        return_mean: 4015.879279
        return_std: 42.12125595
        mean_x_velocity: 3.018781949
        mean_length: 1000
        returns: [3954.16802, 4098.516952, 4017.603551, 3990.573755, 4045.392391, 4040.92479, 3976.709723, 4007.164682, 3972.974374, 4054.764548]
        x_velocities: [2.957076965, 3.101510452, 3.0204929, 2.993473695, 3.04833921, 3.043851599, 2.979565839, 3.010015123, 2.975802517, 3.057691191]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 1
      first_reset_seed: 3010000
      stats:
        episodes: 10
        return_mean: 4015.888245
        return_std: 40.77869778
        mean_x_velocity: 3.018789515
        mean_length: 1000
        returns: [4037.880432, 3960.962581, 4039.958877, 3965.412493, 3968.140936, 4005.220149, 4093.957545, 4026.491895, 4052.537815, 4008.319725]
        x_velocities: [3.040823129, 2.963859319, 3.042886207, 2.968307545, 2.970990955, 3.008119851, 3.09690061, 3.029393426, 3.055401442, 3.011212663]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
    - seed_index: 2
      first_reset_seed: 3020000
      stats:
        episodes: 10
        return_mean: 4010.945363
        return_std: 25.52608942
        mean_x_velocity: 3.013844605
        mean_length: 1000
        returns: [3995.727452, 3974.533212, 3975.949948, 4006.950285, 4036.679596, 4031.375511, 4039.878654, 4044.40265, 4018.114369, 3985.841949]
        x_velocities: [2.998604324, 2.977473305, 2.978807998, 3.009837415, 3.039599336, 3.034285021, 3.042843004, 3.047331757, 3.020987905, 2.988675984]
        lengths: [1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 150
  return_mean: 3757.410198
  return_std: 795.5161356
expert_reference: expert_demos
expert_return: 3757.410198
return_ratio: 0.041892452
correlation:
  pearson: 0.9905350862
  pearson_without_learner: 0.993659608
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_policy_rollouts: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4028.375369, 75402.37157, 1000]
    - [expert_policy_rollouts, 4048.83688, 75656.80477, 1000]
    - [expert_policy_rollouts, 4053.739877, 75861.83477, 1000]
    - [expert_policy_rollouts, 3987.177222, 74132.68482, 1000]
    - [expert_policy_rollouts, 4065.961421, 75700.64434, 1000]
    - [expert_policy_rollouts, 4028.249693, 75232.00137, 1000]
    - [expert_policy_rollouts, 3982.894051, 74051.49806, 1000]
    - [expert_policy_rollouts, 4002.251265, 74625.79222, 1000]
    - [expert_policy_rollouts, 4014.063106, 74628.86266, 1000]
    - [expert_policy_rollouts, 4052.409166, 75899.95482, 1000]
    - [expert_policy_rollouts, 3962.09528, 73389.3903, 1000]
    - [expert_policy_rollouts, 4063.423989, 76384.14996, 1000]
    - [expert_policy_rollouts, 4010.436724, 74758.72884, 1000]
    - [expert_policy_rollouts, 3930.593707, 73110.31723, 1000]
    - [expert_policy_rollouts, 4070.143932, 76185.94633, 1000]
    - [expert_policy_rollouts, 4016.739864, 74110.53899, 1000]
    - [expert_policy_rollouts, 3961.943453, 73419.43467, 1000]
    - [expert_policy_rollouts, 4006.988812, 74722.54018, 1000]
    - [expert_policy_rollouts, 4045.281598, 75860.53792, 1000]
    - [expert_policy_rollouts, 4100.162949, 77016.87136, 1000]
    - [expert_policy_rollouts, 3956.858125, 73549.42436, 1000]
    - [expert_policy_rollouts, 4035.380463, 75598.67483, 1000]
    - [expert_policy_rollouts, 4046.900368, 75644.50808, 1000]
    - [expert_policy_rollouts, 4051.313586, 75718.7122, 1000]
    - [expert_policy_rollouts, 4014.125316, 75185.27255, 1000]
    - [expert_policy_rollouts, 4092.590881, 77058.41194, 1000]
    - [expert_policy_rollouts, 4025.654182, 75152.49139, 1000]
    - [expert_policy_rollouts, 4041.784137, 75587.29186, 1000]
    - [expert_policy_rollouts, 4029.548184, 75553.49425, 1000]
    - [expert_policy_rollouts, 4052.981994, 75900.68469, 1000]
    - [expert_policy_rollouts, 4033.013824, 75685.2435, 1000]
    - [expert_policy_rollouts, 4046.21099, 75606.03185, 1000]
    - [expert_policy_rollouts, 4001.231432, 74377.98454, 1000]
    - [expert_policy_rollouts, 4016.972984, 74959.74547, 1000]
    - [expert_policy_rollouts, 4044.068936, 75494.20638, 1000]
    - [expert_policy_rollouts, 3979.044438, 73273.67994, 1000]
    - [expert_policy_rollouts, 4005.635159, 74720.21506, 1000]
    - [expert_policy_rollouts, 4065.203026, 76245.84691, 1000]
    - [expert_policy_rollouts, 3986.72055, 73861.61122, 1000]
    - [expert_policy_rollouts, 4004.530761, 74762.74476, 1000]
    - [expert_policy_rollouts, 3989.665755, 73617.82071, 1000]
    - [expert_policy_rollouts, 4016.834086, 74926.82826, 1000]
    - [expert_policy_rollouts, 4002.071921, 74438.26662, 1000]
    - [expert_policy_rollouts, 4096.994205, 77185.73942, 1000]
    - [expert_policy_rollouts, 4064.99352, 76167.05037, 1000]
    - [expert_policy_rollouts, 4049.110631, 75839.75287, 1000]
    - [expert_policy_rollouts, 4070.198575, 76580.86957, 1000]
    - [expert_policy_rollouts, 3987.933218, 73698.46127, 1000]
    - [expert_policy_rollouts, 3994.965658, 74558.85405, 1000]
    - [expert_policy_rollouts, 4056.674163, 76043.27728, 1000]
    - [non_expert_policy_rollouts, 921.4675498, -4554.080019, 1000]
    - [non_expert_policy_rollouts, 865.7625897, -5119.212058, 1000]
    - [non_expert_policy_rollouts, 437.554603, 3716.785227, 205]
    - [non_expert_policy_rollouts, 473.4748301, 3779.346858, 222]
    - [non_expert_policy_rollouts, 439.155125, 3022.813963, 220]
    - [non_expert_policy_rollouts, 416.8191925, 3733.67844, 194]
    - [non_expert_policy_rollouts, 602.5635071, 3237.874595, 382]
    - [non_expert_policy_rollouts, 525.4675453, 3962.688324, 260]
    - [non_expert_policy_rollouts, 492.4750651, 3449.87033, 256]
    - [non_expert_policy_rollouts, 541.0231116, 4258.688644, 257]
    - [non_expert_policy_rollouts, 559.8146117, 2400.433011, 347]
    - [non_expert_policy_rollouts, 486.7595785, 4008.927256, 225]
    - [non_expert_policy_rollouts, 439.0445155, 3371.102183, 216]
    - [non_expert_policy_rollouts, 935.6186123, -4807.817092, 1000]
    - [non_expert_policy_rollouts, 465.3530736, 3002.053521, 245]
    - [non_expert_policy_rollouts, 563.7360668, 3127.84677, 325]
    - [non_expert_policy_rollouts, 559.3904968, 3229.469909, 309]
    - [non_expert_policy_rollouts, 414.3990001, 2937.435759, 209]
    - [non_expert_policy_rollouts, 922.4026161, 2092.636922, 704]
    - [non_expert_policy_rollouts, 456.2502769, 3500.072969, 224]
    - [non_expert_policy_rollouts, 555.0830107, 3679.194493, 286]
    - [non_expert_policy_rollouts, 463.1594766, 1727.961355, 283]
    - [non_expert_policy_rollouts, 655.7427145, 2302.22043, 427]
    - [non_expert_policy_rollouts, 434.9439196, 3051.393444, 224]
    - [non_expert_policy_rollouts, 464.298236, 4102.555901, 217]
    - [non_expert_policy_rollouts, 474.986821, 3573.672545, 236]
    - [non_expert_policy_rollouts, 963.3302749, -4321.728688, 1000]
    - [non_expert_policy_rollouts, 529.4518844, 4223.636892, 247]
    - [non_expert_policy_rollouts, 955.4920237, -4449.562139, 1000]
    - [non_expert_policy_rollouts, 444.0576196, 3786.995712, 213]
    - [non_expert_policy_rollouts, 618.4923495, 3137.408407, 364]
    - [non_expert_policy_rollouts, 428.2814685, -2568.31623, 558]
    - [non_expert_policy_rollouts, 423.2672609, 3098.919091, 211]
    - [non_expert_policy_rollouts, 377.0974599, -2930.122994, 540]
    - [non_expert_policy_rollouts, 475.3247696, 3910.431555, 229]
    - [non_expert_policy_rollouts, 158.731031, -1467.071526, 295]
    - [non_expert_policy_rollouts, 498.5260348, 2918.165816, 287]
    - [non_expert_policy_rollouts, 424.142768, 3490.412385, 202]
    - [non_expert_policy_rollouts, 500.4569409, 4014.136036, 227]
    - [non_expert_policy_rollouts, 896.3830018, -4490.5948, 1000]
    - [non_expert_policy_rollouts, 260.1765031, -1970.71939, 372]
    - [non_expert_policy_rollouts, 395.0778476, 3212.073848, 189]
    - [non_expert_policy_rollouts, 205.034844, -1993.811535, 357]
    - [non_expert_policy_rollouts, 614.0486083, 3652.745052, 344]
    - [non_expert_policy_rollouts, 440.7517883, 3120.724368, 256]
    - [non_expert_policy_rollouts, 546.5769145, 3646.26296, 289]
    - [non_expert_policy_rollouts, 62.52282019, -2566.236376, 331]
    - [non_expert_policy_rollouts, 415.6854769, 2933.233966, 212]
    - [non_expert_policy_rollouts, 588.0309025, 2275.224657, 393]
    - [non_expert_policy_rollouts, 450.2100922, 3482.794493, 222]
    - [learner_rollouts, 139.9757845, 2770.610244, 108]
    - [learner_rollouts, 180.8226457, 2983.385252, 103]
    - [learner_rollouts, 128.1796826, 2648.611811, 105]
    - [learner_rollouts, 140.897233, 2787.294997, 108]
    - [learner_rollouts, 136.0151181, 2890.267922, 111]
    - [learner_rollouts, 171.7759793, 2866.066036, 107]
    - [learner_rollouts, 167.6366077, 2843.1149, 104]
    - [learner_rollouts, 130.6716798, 2785.531926, 107]
    - [learner_rollouts, 171.4918286, 2778.730421, 102]
    - [learner_rollouts, 160.862558, 2802.849635, 84]
    - [learner_rollouts, 128.5900881, 2767.594988, 107]
    - [learner_rollouts, 140.2862861, 2835.376265, 109]
    - [learner_rollouts, 169.1200157, 2816.018103, 106]
    - [learner_rollouts, 167.8744817, 2886.071399, 87]
    - [learner_rollouts, 181.2104319, 2901.854009, 105]
    - [learner_rollouts, 183.2436518, 2989.603142, 104]
    - [learner_rollouts, 164.9558407, 2939.763837, 84]
    - [learner_rollouts, 135.1340798, 2808.549253, 109]
    - [learner_rollouts, 150.595016, 2756.204387, 71]
    - [learner_rollouts, 135.9445405, 2728.692, 108]
    - [learner_rollouts, 143.2554852, 2968.207736, 110]
    - [learner_rollouts, 149.4265899, 2744.548639, 70]
    - [learner_rollouts, 171.0764039, 2879.695002, 106]
    - [learner_rollouts, 150.6420039, 3014.829655, 111]
    - [learner_rollouts, 159.3225789, 2830.770273, 82]
    - [learner_rollouts, 140.4177576, 2794.187802, 108]
    - [learner_rollouts, 178.1815965, 3010.968534, 104]
    - [learner_rollouts, 157.5933813, 3049.00674, 111]
    - [learner_rollouts, 153.2613482, 2741.172341, 72]
    - [learner_rollouts, 168.0746222, 2891.62689, 87]
    - [learner_rollouts, 147.8478232, 2915.535906, 110]
    - [learner_rollouts, 125.3853383, 2741.481814, 106]
    - [learner_rollouts, 181.0285918, 3020.205066, 99]
    - [learner_rollouts, 172.3384251, 2927.520695, 105]
    - [learner_rollouts, 179.352899, 2937.78775, 100]
    - [learner_rollouts, 152.5555001, 2750.673479, 71]
    - [learner_rollouts, 150.3759492, 2889.940672, 110]
    - [learner_rollouts, 151.0592671, 2830.005057, 70]
    - [learner_rollouts, 172.6724721, 2840.469316, 101]
    - [learner_rollouts, 168.4578671, 2819.807286, 88]
    - [learner_rollouts, 169.5847616, 2743.006729, 108]
    - [learner_rollouts, 159.0017392, 2794.235023, 84]
    - [learner_rollouts, 181.3742988, 3044.579252, 102]
    - [learner_rollouts, 180.6183142, 3018.030298, 101]
    - [learner_rollouts, 173.4916845, 2874.496306, 104]
    - [learner_rollouts, 161.556957, 2857.574708, 84]
    - [learner_rollouts, 151.510192, 2958.992706, 68]
    - [learner_rollouts, 145.7803346, 2844.852565, 114]
    - [learner_rollouts, 158.9170283, 2839.313958, 81]
    - [learner_rollouts, 147.8636534, 2738.996256, 69]
wasserstein:
  w1: 1.043962533
  w2: 1.067784383
  states_per_set: 1000
  expert_states_available: 150000
  learner_states_available: 3019
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 17.46375812

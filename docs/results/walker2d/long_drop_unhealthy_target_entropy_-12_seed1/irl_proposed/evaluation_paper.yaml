# treward evaluate --reward runs/w2_long_drop_unhealthy_target_entropy_-12_seed1/reward.yaml --policy runs/w2_long_drop_unhealthy_target_entropy_-12_seed1/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 205.5*rootz + 228*rootx_vel + 6.828*foot_left_joint_vel + 438.5*rootz*rootx_vel + 19.54*rootz*foot_left_joint_vel + 44.62*rootx_vel*foot_left_joint_vel + 102.1*rootz*rootx_vel*foot_left_joint_vel + 626.5*rootx_vel^2 + 150.5*rootx_vel^2*foot_left_joint_vel - 23.2*foot_left_joint - 0.7365*foot_joint_vel + 5.233*leg_left_joint_vel - 25.65*foot_left_joint*foot_joint_vel - 46.7*foot_left_joint*leg_left_joint_vel + 52.88*foot_joint_vel*leg_left_joint_vel - 56.39*foot_left_joint*foot_joint_vel*leg_left_joint_vel
reward_parameters: 16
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
  policy_file: runs/w2_long_drop_unhealthy_target_entropy_-12_seed1/policy.bin
  pooled:
    episodes: 5
    return_mean: 3837.381903
    return_std: 43.82769702
    mean_x_velocity: 2.840487385
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 3837.381903
        return_std: 43.82769702
        mean_x_velocity: 2.840487385
        mean_length: 1000
        returns: [3851.417358, 3750.356157, 3865.255623, 3864.365337, 3855.515039]
        x_velocities: [2.854468929, 2.753666632, 2.868352329, 2.867448283, 2.858500754]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/walker2d_expert.bin
  pooled:
    episodes: 5
    return_mean: 3922.563306
    return_std: 128.7411629
    mean_x_velocity: 2.934419496
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 3922.563306
        return_std: 128.7411629
        mean_x_velocity: 2.934419496
        mean_length: 1000
        returns: [3967.516169, 3977.583326, 3974.111679, 4025.25, 3668.355358]
        x_velocities: [2.970523203, 2.980584019, 2.977105562, 3.02824487, 2.715639827]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 139
  return_mean: 3963.528701
  return_std: 80.82757376
expert_reference: expert_demos
expert_return: 3963.528701
return_ratio: 0.9681731084
learned_return_gap: 9308.217844
correlation:
  pearson: 0.9961016732
  pearson_without_learner: 0.9954580599
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 235196.5368, 1000]
    - [expert_policy_rollouts, 4050.522506, 238598.1305, 1000]
    - [expert_policy_rollouts, 4010.569142, 237677.253, 1000]
    - [expert_policy_rollouts, 4047.351904, 238945.7643, 1000]
    - [expert_policy_rollouts, 328.8863782, 42072.47844, 1000]
    - [expert_policy_rollouts, 3809.318722, 230640.9511, 1000]
    - [expert_policy_rollouts, 3953.900277, 234751.7588, 1000]
    - [expert_policy_rollouts, 4059.816216, 240624.0555, 1000]
    - [expert_policy_rollouts, 3920.216514, 231825.3578, 1000]
    - [expert_policy_rollouts, -2.757472406, 32137.4581, 1000]
    - [expert_policy_rollouts, 4013.680264, 238820.5523, 1000]
    - [expert_policy_rollouts, 3974.038183, 234421.3313, 1000]
    - [expert_policy_rollouts, 4011.498884, 238210.7415, 1000]
    - [expert_policy_rollouts, 3944.35213, 234135.026, 1000]
    - [expert_policy_rollouts, 3895.089067, 227364.6847, 1000]
    - [expert_policy_rollouts, 3852.025176, 229209.8698, 1000]
    - [expert_policy_rollouts, 3985.930231, 236545.3357, 1000]
    - [expert_policy_rollouts, 3933.24386, 232116.8432, 1000]
    - [expert_policy_rollouts, 3948.465411, 233466.7717, 1000]
    - [expert_policy_rollouts, 122.7382898, 33146.02505, 1000]
    - [expert_policy_rollouts, 3961.050537, 235277.3863, 1000]
    - [expert_policy_rollouts, 3967.605994, 236052.3687, 1000]
    - [expert_policy_rollouts, 4025.30083, 238000.1753, 1000]
    - [expert_policy_rollouts, 4038.710449, 239025.2609, 1000]
    - [expert_policy_rollouts, 3841.864613, 230097.3656, 1000]
    - [expert_policy_rollouts, 3983.674712, 236584.7552, 1000]
    - [expert_policy_rollouts, 3308.229192, 197805.5262, 1000]
    - [expert_policy_rollouts, 219.944023, 40919.62049, 1000]
    - [expert_policy_rollouts, 3982.719011, 236107.5531, 1000]
    - [expert_policy_rollouts, 3763.879409, 227119.9391, 1000]
    - [expert_policy_rollouts, 3990.146662, 235981.9759, 1000]
    - [expert_policy_rollouts, 90.78321268, 34385.58556, 1000]
    - [expert_policy_rollouts, 3975.686563, 235236.8834, 1000]
    - [expert_policy_rollouts, 3939.644988, 234072.9177, 1000]
    - [expert_policy_rollouts, 4021.606339, 237997.4147, 1000]
    - [expert_policy_rollouts, 3863.536949, 231799.8376, 1000]
    - [expert_policy_rollouts, 3887.758608, 232615.0782, 1000]
    - [expert_policy_rollouts, 4052.26412, 239027.4215, 1000]
    - [expert_policy_rollouts, 3946.702148, 234802.8789, 1000]
    - [expert_policy_rollouts, 4035.719208, 239573.472, 1000]
    - [expert_policy_rollouts, 4089.728085, 241316.4195, 1000]
    - [expert_policy_rollouts, 4035.218804, 238643.5438, 1000]
    - [expert_policy_rollouts, 4031.727799, 239056.4669, 1000]
    - [expert_policy_rollouts, 4036.115469, 238515.1746, 1000]
    - [expert_policy_rollouts, 3646.560069, 216748.0089, 1000]
    - [expert_policy_rollouts, 3977.885922, 235956.164, 1000]
    - [expert_policy_rollouts, 4031.24677, 237880.2424, 1000]
    - [expert_policy_rollouts, 3952.984449, 235262.8095, 1000]
    - [expert_policy_rollouts, 4007.579286, 237774.6253, 1000]
    - [expert_policy_rollouts, 3952.079269, 234122.083, 1000]
    - [non_expert_demos, 1120.359104, 73720.73834, 1000]
    - [non_expert_demos, 278.0873761, 48391.22573, 1000]
    - [non_expert_demos, 943.4826739, 76626.40171, 1000]
    - [non_expert_demos, 1664.709049, 98307.88725, 1000]
    - [non_expert_demos, 904.8202862, 54645.73801, 1000]
    - [non_expert_demos, 703.5976451, 50476.15631, 1000]
    - [non_expert_demos, 57.64397279, 29538.84346, 1000]
    - [non_expert_demos, 1178.809541, 83616.94422, 1000]
    - [non_expert_demos, 983.7467352, 75535.20982, 1000]
    - [non_expert_demos, 159.695959, 42192.35134, 1000]
    - [non_expert_demos, 854.2715026, 64683.24229, 1000]
    - [non_expert_demos, 1263.081185, 81221.72456, 1000]
    - [non_expert_demos, 790.5053699, 55185.66684, 1000]
    - [non_expert_demos, 864.2927702, 49217.21777, 1000]
    - [non_expert_demos, 680.0138701, 46883.33068, 1000]
    - [non_expert_demos, 1306.722745, 85668.52854, 1000]
    - [non_expert_demos, 831.3384096, 67381.19492, 1000]
    - [non_expert_demos, 1011.817843, 63498.24265, 1000]
    - [non_expert_demos, 976.5769086, 55547.72213, 1000]
    - [non_expert_demos, 1313.924461, 89597.38558, 1000]
    - [non_expert_demos, 950.5543833, 67766.18106, 1000]
    - [non_expert_demos, 886.2406551, 77450.03843, 1000]
    - [non_expert_demos, 909.4759795, 66670.24317, 1000]
    - [non_expert_demos, 694.931311, 53219.11032, 1000]
    - [non_expert_demos, 1028.806988, 62521.40558, 1000]
    - [non_expert_demos, 1031.115207, 90551.91183, 1000]
    - [non_expert_demos, 875.0306982, 49778.387, 1000]
    - [non_expert_demos, 887.1259189, 55043.78632, 1000]
    - [non_expert_demos, 1163.803653, 69523.03934, 1000]
    - [non_expert_demos, 883.1051273, 62659.87945, 1000]
    - [non_expert_demos, 804.2867271, 50880.07522, 1000]
    - [non_expert_demos, 522.3901396, 56905.9739, 1000]
    - [non_expert_demos, 228.4655711, 50488.58317, 1000]
    - [non_expert_demos, 83.27403145, 46641.51013, 1000]
    - [non_expert_demos, 183.4977151, 44336.91772, 1000]
    - [non_expert_demos, 865.8041401, 53417.22787, 1000]
    - [non_expert_demos, 924.2214697, 51434.48438, 1000]
    - [non_expert_demos, 443.7344638, 59324.4273, 1000]
    - [non_expert_demos, 219.4157856, 46013.46871, 1000]
    - [non_expert_demos, 722.5765014, 49432.38785, 1000]
    - [non_expert_demos, 821.9534999, 74096.96667, 1000]
    - [non_expert_demos, 995.8941649, 59083.28602, 1000]
    - [non_expert_demos, 917.2041509, 58475.5373, 1000]
    - [non_expert_demos, 1038.934101, 67516.98974, 1000]
    - [non_expert_demos, 1173.567872, 64276.17498, 1000]
    - [non_expert_demos, 543.2635738, 48126.47059, 1000]
    - [non_expert_demos, 914.2767352, 61823.61134, 1000]
    - [non_expert_demos, 817.162339, 67102.19555, 1000]
    - [non_expert_demos, 1190.050936, 69806.96501, 1000]
    - [non_expert_demos, 761.1889444, 67324.43224, 1000]
    - [learner_rollouts, 3863.083464, 226289.0319, 1000]
    - [learner_rollouts, 4034.055639, 239143.5384, 1000]
    - [learner_rollouts, 3808.182123, 223793.3633, 1000]
    - [learner_rollouts, 1842.891133, 114699.9638, 1000]
    - [learner_rollouts, 4021.981587, 234190.5027, 1000]
    - [learner_rollouts, 3906.948544, 229416.9033, 1000]
    - [learner_rollouts, 3646.365154, 219460.5389, 1000]
    - [learner_rollouts, 3592.977782, 212581.2926, 1000]
    - [learner_rollouts, 3648.8316, 220744.2284, 1000]
    - [learner_rollouts, 812.9097578, 73287.0727, 1000]
    - [learner_rollouts, 3822.856936, 220144.132, 1000]
    - [learner_rollouts, 3804.21063, 224097.148, 1000]
    - [learner_rollouts, 3495.719691, 211014.4502, 1000]
    - [learner_rollouts, 3941.127472, 231266.8362, 1000]
    - [learner_rollouts, 3530.212308, 214623.7766, 1000]
    - [learner_rollouts, 3830.600799, 225883.8057, 1000]
    - [learner_rollouts, 1007.84787, 82315.37836, 1000]
    - [learner_rollouts, 3453.061712, 205577.3721, 1000]
    - [learner_rollouts, 3930.672464, 234295.0732, 1000]
    - [learner_rollouts, 3632.487138, 216148.9934, 1000]
    - [learner_rollouts, 3259.426152, 195416.0904, 1000]
    - [learner_rollouts, 3736.248, 222064.9971, 1000]
    - [learner_rollouts, 3042.113489, 185940.0791, 1000]
    - [learner_rollouts, 3426.879133, 201678.7474, 1000]
    - [learner_rollouts, 3884.026261, 228139.1328, 1000]
    - [learner_rollouts, 3588.303804, 214866.6014, 1000]
    - [learner_rollouts, 3831.125518, 225279.7667, 1000]
    - [learner_rollouts, 3266.840383, 200380.3083, 1000]
    - [learner_rollouts, 3506.499449, 208756.3159, 1000]
    - [learner_rollouts, 3303.548757, 205497.5748, 1000]
    - [learner_rollouts, 811.0530986, 73264.26988, 1000]
    - [learner_rollouts, 3458.10835, 209909.0716, 1000]
    - [learner_rollouts, 3552.549789, 212694.6232, 1000]
    - [learner_rollouts, 3398.151606, 207701.2509, 1000]
    - [learner_rollouts, 3388.237494, 204416.4708, 1000]
    - [learner_rollouts, 3903.379144, 231250.9378, 1000]
    - [learner_rollouts, 3837.303745, 219874.2179, 1000]
    - [learner_rollouts, 2962.721705, 173949.5833, 1000]
    - [learner_rollouts, 3665.374644, 221969.7511, 1000]
    - [learner_rollouts, 3929.758754, 226400.9965, 1000]
    - [learner_rollouts, 4005.768709, 235293.0956, 1000]
    - [learner_rollouts, 3552.696525, 212778.5053, 1000]
    - [learner_rollouts, 3762.637265, 223261.6527, 1000]
    - [learner_rollouts, 3617.285362, 213256.714, 1000]
    - [learner_rollouts, 3712.732078, 219955.3397, 1000]
    - [learner_rollouts, 3692.277404, 223182.531, 1000]
    - [learner_rollouts, 3870.539386, 229203.3851, 1000]
    - [learner_rollouts, 3392.774983, 195778.7909, 1000]
    - [learner_rollouts, 3732.705414, 221760.4105, 1000]
    - [learner_rollouts, 269.3874321, 44854.08156, 1000]
wasserstein:
  w1: 0.6816902721
  w2: 0.7619693853
  states_per_set: 1000
  expert_states_available: 139000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 10.84581352

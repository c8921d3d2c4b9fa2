# treward evaluate --reward runs/w2_long_drop_unhealthy_seed1/reward.yaml --policy runs/w2_long_drop_unhealthy_seed1/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 193.7*rootz + 213.1*rootx_vel + 7.962*foot_left_joint_vel + 409*rootz*rootx_vel + 22.39*rootz*foot_left_joint_vel + 49.6*rootx_vel*foot_left_joint_vel + 113.2*rootz*rootx_vel*foot_left_joint_vel + 620.9*rootx_vel^2 + 173.2*rootx_vel^2*foot_left_joint_vel - 15.25*foot_left_joint - 1.188*foot_joint_vel + 4.821*leg_left_joint_vel - 34.44*foot_left_joint*foot_joint_vel - 58.56*foot_left_joint*leg_left_joint_vel + 40.84*foot_joint_vel*leg_left_joint_vel - 2.03*foot_left_joint*foot_joint_vel*leg_left_joint_vel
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
  policy_file: runs/w2_long_drop_unhealthy_seed1/policy.bin
  pooled:
    episodes: 5
    return_mean: 2287.502357
    return_std: 1574.180683
    mean_x_velocity: 1.622073083
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 2287.502357
        return_std: 1574.180683
        mean_x_velocity: 1.622073083
        mean_length: 1000
        returns: [121.6352221, 3672.862499, 3497.507904, 619.5371604, 3525.969001]
        x_velocities: [-0.06061047999, 2.675605234, 2.500131127, 0.4665101119, 2.528729422]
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
return_ratio: 0.5771378309
learned_return_gap: 88218.72367
correlation:
  pearson: 0.9950165198
  pearson_without_learner: 0.9951566552
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 221498.3635, 1000]
    - [expert_policy_rollouts, 4050.522506, 224913.4221, 1000]
    - [expert_policy_rollouts, 4010.569142, 223750.7886, 1000]
    - [expert_policy_rollouts, 4047.351904, 224984.9213, 1000]
    - [expert_policy_rollouts, 328.8863782, 40376.97198, 1000]
    - [expert_policy_rollouts, 3809.318722, 217032.8213, 1000]
    - [expert_policy_rollouts, 3953.900277, 220874.9168, 1000]
    - [expert_policy_rollouts, 4059.816216, 226516.5739, 1000]
    - [expert_policy_rollouts, 3920.216514, 218417.3678, 1000]
    - [expert_policy_rollouts, -2.757472406, 30181.4614, 1000]
    - [expert_policy_rollouts, 4013.680264, 224690.4855, 1000]
    - [expert_policy_rollouts, 3974.038183, 220953.3151, 1000]
    - [expert_policy_rollouts, 4011.498884, 224283.7659, 1000]
    - [expert_policy_rollouts, 3944.35213, 220649.4145, 1000]
    - [expert_policy_rollouts, 3895.089067, 214354.048, 1000]
    - [expert_policy_rollouts, 3852.025176, 215956.6083, 1000]
    - [expert_policy_rollouts, 3985.930231, 222703.186, 1000]
    - [expert_policy_rollouts, 3933.24386, 219008.9317, 1000]
    - [expert_policy_rollouts, 3948.465411, 219811.9121, 1000]
    - [expert_policy_rollouts, 122.7382898, 29841.054, 1000]
    - [expert_policy_rollouts, 3961.050537, 221383.3437, 1000]
    - [expert_policy_rollouts, 3967.605994, 222135.5504, 1000]
    - [expert_policy_rollouts, 4025.30083, 223964.8426, 1000]
    - [expert_policy_rollouts, 4038.710449, 225099.9854, 1000]
    - [expert_policy_rollouts, 3841.864613, 216643.8387, 1000]
    - [expert_policy_rollouts, 3983.674712, 222617.4652, 1000]
    - [expert_policy_rollouts, 3308.229192, 186200.543, 1000]
    - [expert_policy_rollouts, 219.944023, 36958.62024, 1000]
    - [expert_policy_rollouts, 3982.719011, 222253.2254, 1000]
    - [expert_policy_rollouts, 3763.879409, 213828.399, 1000]
    - [expert_policy_rollouts, 3990.146662, 222245.7222, 1000]
    - [expert_policy_rollouts, 90.78321268, 30643.10563, 1000]
    - [expert_policy_rollouts, 3975.686563, 221304.3312, 1000]
    - [expert_policy_rollouts, 3939.644988, 220322.592, 1000]
    - [expert_policy_rollouts, 4021.606339, 223962.5378, 1000]
    - [expert_policy_rollouts, 3863.536949, 218239.2781, 1000]
    - [expert_policy_rollouts, 3887.758608, 219042.22, 1000]
    - [expert_policy_rollouts, 4052.26412, 225144.4017, 1000]
    - [expert_policy_rollouts, 3946.702148, 221129.2665, 1000]
    - [expert_policy_rollouts, 4035.719208, 225614.1365, 1000]
    - [expert_policy_rollouts, 4089.728085, 227290.3562, 1000]
    - [expert_policy_rollouts, 4035.218804, 224606.6095, 1000]
    - [expert_policy_rollouts, 4031.727799, 225146.135, 1000]
    - [expert_policy_rollouts, 4036.115469, 224575.3804, 1000]
    - [expert_policy_rollouts, 3646.560069, 204125.8689, 1000]
    - [expert_policy_rollouts, 3977.885922, 222188.3027, 1000]
    - [expert_policy_rollouts, 4031.24677, 224096.3499, 1000]
    - [expert_policy_rollouts, 3952.984449, 221389.492, 1000]
    - [expert_policy_rollouts, 4007.579286, 224052.7052, 1000]
    - [expert_policy_rollouts, 3952.079269, 220336.7798, 1000]
    - [non_expert_demos, 1120.359104, 70589.99751, 1000]
    - [non_expert_demos, 278.0873761, 47727.97967, 1000]
    - [non_expert_demos, 943.4826739, 72279.53837, 1000]
    - [non_expert_demos, 1664.709049, 93533.77046, 1000]
    - [non_expert_demos, 904.8202862, 52387.3278, 1000]
    - [non_expert_demos, 703.5976451, 47709.38395, 1000]
    - [non_expert_demos, 57.64397279, 28515.50606, 1000]
    - [non_expert_demos, 1178.809541, 79728.09944, 1000]
    - [non_expert_demos, 983.7467352, 71012.63349, 1000]
    - [non_expert_demos, 159.695959, 41721.85033, 1000]
    - [non_expert_demos, 854.2715026, 62053.69624, 1000]
    - [non_expert_demos, 1263.081185, 75908.05009, 1000]
    - [non_expert_demos, 790.5053699, 52868.24195, 1000]
    - [non_expert_demos, 864.2927702, 46349.58978, 1000]
    - [non_expert_demos, 680.0138701, 43540.68834, 1000]
    - [non_expert_demos, 1306.722745, 81871.91149, 1000]
    - [non_expert_demos, 831.3384096, 62819.35298, 1000]
    - [non_expert_demos, 1011.817843, 59741.15101, 1000]
    - [non_expert_demos, 976.5769086, 52579.23396, 1000]
    - [non_expert_demos, 1313.924461, 83970.49977, 1000]
    - [non_expert_demos, 950.5543833, 64167.50069, 1000]
    - [non_expert_demos, 886.2406551, 73984.72458, 1000]
    - [non_expert_demos, 909.4759795, 63453.76769, 1000]
    - [non_expert_demos, 694.931311, 50281.59865, 1000]
    - [non_expert_demos, 1028.806988, 59279.73994, 1000]
    - [non_expert_demos, 1031.115207, 87149.15691, 1000]
    - [non_expert_demos, 875.0306982, 46773.85415, 1000]
    - [non_expert_demos, 887.1259189, 52093.21897, 1000]
    - [non_expert_demos, 1163.803653, 65166.48818, 1000]
    - [non_expert_demos, 883.1051273, 59951.72619, 1000]
    - [non_expert_demos, 804.2867271, 48503.00712, 1000]
    - [non_expert_demos, 522.3901396, 54481.99691, 1000]
    - [non_expert_demos, 228.4655711, 49735.95034, 1000]
    - [non_expert_demos, 83.27403145, 46128.05768, 1000]
    - [non_expert_demos, 183.4977151, 43937.4974, 1000]
    - [non_expert_demos, 865.8041401, 50462.22627, 1000]
    - [non_expert_demos, 924.2214697, 48739.38932, 1000]
    - [non_expert_demos, 443.7344638, 58006.43132, 1000]
    - [non_expert_demos, 219.4157856, 45356.60868, 1000]
    - [non_expert_demos, 722.5765014, 46702.91069, 1000]
    - [non_expert_demos, 821.9534999, 69987.94418, 1000]
    - [non_expert_demos, 995.8941649, 55840.17377, 1000]
    - [non_expert_demos, 917.2041509, 55523.2674, 1000]
    - [non_expert_demos, 1038.934101, 64475.75806, 1000]
    - [non_expert_demos, 1173.567872, 61278.3138, 1000]
    - [non_expert_demos, 543.2635738, 45404.21813, 1000]
    - [non_expert_demos, 914.2767352, 58704.80817, 1000]
    - [non_expert_demos, 817.162339, 63240.42732, 1000]
    - [non_expert_demos, 1190.050936, 66132.7915, 1000]
    - [non_expert_demos, 761.1889444, 64502.93089, 1000]
    - [learner_rollouts, 3325.047153, 188017.6226, 1000]
    - [learner_rollouts, 236.2613505, 37192.57138, 1000]
    - [learner_rollouts, 3491.636224, 194686.2979, 1000]
    - [learner_rollouts, 3422.101229, 192781.1407, 1000]
    - [learner_rollouts, 3574.573597, 196851.0383, 1000]
    - [learner_rollouts, 3634.735597, 201988.493, 1000]
    - [learner_rollouts, 2395.612127, 149199.0058, 1000]
    - [learner_rollouts, 3548.798367, 196391.8627, 1000]
    - [learner_rollouts, 3536.751619, 196968.813, 1000]
    - [learner_rollouts, 3566.567902, 196105.8201, 1000]
    - [learner_rollouts, 3686.520072, 203478.4141, 1000]
    - [learner_rollouts, 3437.189133, 193967.683, 1000]
    - [learner_rollouts, 3012.026877, 177899.2923, 1000]
    - [learner_rollouts, 970.5137369, 63085.76531, 1000]
    - [learner_rollouts, 383.1668458, 50448.02204, 1000]
    - [learner_rollouts, 3509.857387, 195011.1581, 1000]
    - [learner_rollouts, 3544.680996, 199053.1927, 1000]
    - [learner_rollouts, 3631.214418, 201577.5149, 1000]
    - [learner_rollouts, 3587.699508, 199145.023, 1000]
    - [learner_rollouts, 733.5817802, 63512.20925, 1000]
    - [learner_rollouts, 3406.279876, 192996.8628, 1000]
    - [learner_rollouts, 3615.562069, 198837.2851, 1000]
    - [learner_rollouts, 2946.677261, 176753.0531, 1000]
    - [learner_rollouts, 3214.291582, 184366.4832, 1000]
    - [learner_rollouts, 3547.552224, 195248.0526, 1000]
    - [learner_rollouts, 709.464725, 75871.82689, 1000]
    - [learner_rollouts, 3450.236688, 191469.1268, 1000]
    - [learner_rollouts, 3439.717554, 191675.9489, 1000]
    - [learner_rollouts, 757.7624503, 76177.7948, 1000]
    - [learner_rollouts, 3690.279249, 203702.6301, 1000]
    - [learner_rollouts, 3494.82454, 194636.552, 1000]
    - [learner_rollouts, 3661.116906, 202096.4211, 1000]
    - [learner_rollouts, 3143.434016, 179207.0332, 1000]
    - [learner_rollouts, 3697.932082, 203160.6023, 1000]
    - [learner_rollouts, 3562.044501, 199544.2821, 1000]
    - [learner_rollouts, 3295.756258, 188633.5893, 1000]
    - [learner_rollouts, 3723.256984, 205045.1975, 1000]
    - [learner_rollouts, 1062.219485, 64990.26041, 1000]
    - [learner_rollouts, 1290.028944, 102553.4662, 1000]
    - [learner_rollouts, 3165.571928, 184852.3921, 1000]
    - [learner_rollouts, 3685.912923, 202062.2138, 1000]
    - [learner_rollouts, 3472.437673, 195789.977, 1000]
    - [learner_rollouts, 3367.030444, 189285.0845, 1000]
    - [learner_rollouts, 3436.493678, 195397.1096, 1000]
    - [learner_rollouts, 2554.257835, 155150.6088, 1000]
    - [learner_rollouts, 3512.948704, 194237.6768, 1000]
    - [learner_rollouts, 3512.314128, 196209.1343, 1000]
    - [learner_rollouts, 3685.23451, 202254.5644, 1000]
    - [learner_rollouts, 120.6096834, 38777.78185, 1000]
    - [learner_rollouts, 3334.281876, 191612.9976, 1000]
wasserstein:
  w1: 0.794464629
  w2: 0.867339191
  states_per_set: 1000
  expert_states_available: 139000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 11.10158137

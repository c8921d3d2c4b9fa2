# treward evaluate --reward runs/w2_long_drop_unhealthy_expert_reset_0_seed0/reward.yaml --policy runs/w2_long_drop_unhealthy_expert_reset_0_seed0/policy.bin --bag bags/walker2d_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: walker2d
ground_truth: true
reward_expression: 188*rootz + 241.6*rootx_vel + 8.947*foot_left_joint_vel + 466.8*rootz*rootx_vel + 25.19*rootz*foot_left_joint_vel + 54.85*rootx_vel*foot_left_joint_vel + 124.7*rootz*rootx_vel*foot_left_joint_vel + 722.7*rootx_vel^2 + 193.5*rootx_vel^2*foot_left_joint_vel - 16.36*foot_left_joint - 2.329*foot_joint_vel + 1.964*leg_left_joint_vel - 29.76*foot_left_joint*foot_joint_vel - 52.99*foot_left_joint*leg_left_joint_vel + 67.16*foot_joint_vel*leg_left_joint_vel - 57.07*foot_left_joint*foot_joint_vel*leg_left_joint_vel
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
  policy_file: runs/w2_long_drop_unhealthy_expert_reset_0_seed0/policy.bin
  pooled:
    episodes: 5
    return_mean: 2540.028526
    return_std: 503.5145974
    mean_x_velocity: 1.649904866
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 2540.028526
        return_std: 503.5145974
        mean_x_velocity: 1.649904866
        mean_length: 1000
        returns: [2681.953391, 2894.291922, 1556.514311, 2917.754966, 2649.628042]
        x_velocities: [1.685187201, 1.897548446, 1.093113004, 1.920883395, 1.652792286]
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
return_ratio: 0.6408502922
learned_return_gap: 84898.12012
correlation:
  pearson: 0.9948778906
  pearson_without_learner: 0.9959878772
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 50
    learner_rollouts: 50
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 3977.475408, 237653.761, 1000]
    - [expert_policy_rollouts, 4050.522506, 241519.494, 1000]
    - [expert_policy_rollouts, 4010.569142, 240212.7829, 1000]
    - [expert_policy_rollouts, 4047.351904, 241770.5233, 1000]
    - [expert_policy_rollouts, 328.8863782, 41007.05244, 1000]
    - [expert_policy_rollouts, 3809.318722, 232403.2292, 1000]
    - [expert_policy_rollouts, 3953.900277, 236917.4543, 1000]
    - [expert_policy_rollouts, 4059.816216, 243607.6566, 1000]
    - [expert_policy_rollouts, 3920.216514, 234299.3844, 1000]
    - [expert_policy_rollouts, -2.757472406, 29990.72666, 1000]
    - [expert_policy_rollouts, 4013.680264, 241447.7268, 1000]
    - [expert_policy_rollouts, 3974.038183, 237162.0228, 1000]
    - [expert_policy_rollouts, 4011.498884, 240857.0535, 1000]
    - [expert_policy_rollouts, 3944.35213, 236645.4499, 1000]
    - [expert_policy_rollouts, 3895.089067, 229608.3675, 1000]
    - [expert_policy_rollouts, 3852.025176, 231494.0897, 1000]
    - [expert_policy_rollouts, 3985.930231, 239077.0225, 1000]
    - [expert_policy_rollouts, 3933.24386, 234876.0763, 1000]
    - [expert_policy_rollouts, 3948.465411, 235775.7488, 1000]
    - [expert_policy_rollouts, 122.7382898, 29777.66039, 1000]
    - [expert_policy_rollouts, 3961.050537, 237583.1631, 1000]
    - [expert_policy_rollouts, 3967.605994, 238712.4399, 1000]
    - [expert_policy_rollouts, 4025.30083, 240688.5687, 1000]
    - [expert_policy_rollouts, 4038.710449, 242137.8686, 1000]
    - [expert_policy_rollouts, 3841.864613, 231937.7377, 1000]
    - [expert_policy_rollouts, 3983.674712, 239045.1403, 1000]
    - [expert_policy_rollouts, 3308.229192, 199105.0122, 1000]
    - [expert_policy_rollouts, 219.944023, 37261.98151, 1000]
    - [expert_policy_rollouts, 3982.719011, 238684.9215, 1000]
    - [expert_policy_rollouts, 3763.879409, 228925.0239, 1000]
    - [expert_policy_rollouts, 3990.146662, 238743.8189, 1000]
    - [expert_policy_rollouts, 90.78321268, 30507.07064, 1000]
    - [expert_policy_rollouts, 3975.686563, 237685.7153, 1000]
    - [expert_policy_rollouts, 3939.644988, 236564.0112, 1000]
    - [expert_policy_rollouts, 4021.606339, 240608.4478, 1000]
    - [expert_policy_rollouts, 3863.536949, 233893.223, 1000]
    - [expert_policy_rollouts, 3887.758608, 234943.9183, 1000]
    - [expert_policy_rollouts, 4052.26412, 241989.4828, 1000]
    - [expert_policy_rollouts, 3946.702148, 237299.1805, 1000]
    - [expert_policy_rollouts, 4035.719208, 242443.3144, 1000]
    - [expert_policy_rollouts, 4089.728085, 244505.5119, 1000]
    - [expert_policy_rollouts, 4035.218804, 241453.2901, 1000]
    - [expert_policy_rollouts, 4031.727799, 241945.0375, 1000]
    - [expert_policy_rollouts, 4036.115469, 241243.2202, 1000]
    - [expert_policy_rollouts, 3646.560069, 217699.3125, 1000]
    - [expert_policy_rollouts, 3977.885922, 238679.8043, 1000]
    - [expert_policy_rollouts, 4031.24677, 240867.7064, 1000]
    - [expert_policy_rollouts, 3952.984449, 237557.9041, 1000]
    - [expert_policy_rollouts, 4007.579286, 240651.0369, 1000]
    - [expert_policy_rollouts, 3952.079269, 236543.6851, 1000]
    - [non_expert_demos, 1120.359104, 71238.82476, 1000]
    - [non_expert_demos, 278.0873761, 45722.13866, 1000]
    - [non_expert_demos, 943.4826739, 73862.54916, 1000]
    - [non_expert_demos, 1664.709049, 97367.72618, 1000]
    - [non_expert_demos, 904.8202862, 53748.32848, 1000]
    - [non_expert_demos, 703.5976451, 49127.54379, 1000]
    - [non_expert_demos, 57.64397279, 26763.71422, 1000]
    - [non_expert_demos, 1178.809541, 79440.87576, 1000]
    - [non_expert_demos, 983.7467352, 74170.33178, 1000]
    - [non_expert_demos, 159.695959, 39933.97985, 1000]
    - [non_expert_demos, 854.2715026, 61438.66055, 1000]
    - [non_expert_demos, 1263.081185, 79396.13235, 1000]
    - [non_expert_demos, 790.5053699, 53656.8071, 1000]
    - [non_expert_demos, 864.2927702, 48416.23333, 1000]
    - [non_expert_demos, 680.0138701, 45687.41482, 1000]
    - [non_expert_demos, 1306.722745, 83228.89812, 1000]
    - [non_expert_demos, 831.3384096, 65150.3122, 1000]
    - [non_expert_demos, 1011.817843, 61882.52356, 1000]
    - [non_expert_demos, 976.5769086, 54217.92186, 1000]
    - [non_expert_demos, 1313.924461, 87855.24306, 1000]
    - [non_expert_demos, 950.5543833, 66342.23656, 1000]
    - [non_expert_demos, 886.2406551, 73276.19157, 1000]
    - [non_expert_demos, 909.4759795, 64790.64495, 1000]
    - [non_expert_demos, 694.931311, 50638.24383, 1000]
    - [non_expert_demos, 1028.806988, 60279.00205, 1000]
    - [non_expert_demos, 1031.115207, 84957.98493, 1000]
    - [non_expert_demos, 875.0306982, 48720.92726, 1000]
    - [non_expert_demos, 887.1259189, 54139.91148, 1000]
    - [non_expert_demos, 1163.803653, 68886.11035, 1000]
    - [non_expert_demos, 883.1051273, 59968.00794, 1000]
    - [non_expert_demos, 804.2867271, 49522.74734, 1000]
    - [non_expert_demos, 522.3901396, 53451.41914, 1000]
    - [non_expert_demos, 228.4655711, 47221.1864, 1000]
    - [non_expert_demos, 83.27403145, 43281.21069, 1000]
    - [non_expert_demos, 183.4977151, 41953.42613, 1000]
    - [non_expert_demos, 865.8041401, 52167.30047, 1000]
    - [non_expert_demos, 924.2214697, 50939.28973, 1000]
    - [non_expert_demos, 443.7344638, 55505.20475, 1000]
    - [non_expert_demos, 219.4157856, 43341.17564, 1000]
    - [non_expert_demos, 722.5765014, 48091.33083, 1000]
    - [non_expert_demos, 821.9534999, 71319.72927, 1000]
    - [non_expert_demos, 995.8941649, 58409.36286, 1000]
    - [non_expert_demos, 917.2041509, 57471.20023, 1000]
    - [non_expert_demos, 1038.934101, 65153.22153, 1000]
    - [non_expert_demos, 1173.567872, 63252.7957, 1000]
    - [non_expert_demos, 543.2635738, 46299.76303, 1000]
    - [non_expert_demos, 914.2767352, 60036.59581, 1000]
    - [non_expert_demos, 817.162339, 64966.1614, 1000]
    - [non_expert_demos, 1190.050936, 68182.5307, 1000]
    - [non_expert_demos, 761.1889444, 64039.35921, 1000]
    - [learner_rollouts, 2972.867757, 173879.5743, 1000]
    - [learner_rollouts, 697.3455979, 50148.02086, 1000]
    - [learner_rollouts, 2890.506572, 167218.1631, 1000]
    - [learner_rollouts, 2925.779892, 170727.6717, 1000]
    - [learner_rollouts, 3017.749152, 171957.3645, 1000]
    - [learner_rollouts, 2553.735524, 154781.3056, 1000]
    - [learner_rollouts, 2960.617545, 170347.7787, 1000]
    - [learner_rollouts, 2826.965831, 165064.248, 1000]
    - [learner_rollouts, 3018.625668, 174184.8731, 1000]
    - [learner_rollouts, 2566.821356, 156476.6207, 1000]
    - [learner_rollouts, 2868.96142, 169925.4181, 1000]
    - [learner_rollouts, 2821.450848, 166566.0107, 1000]
    - [learner_rollouts, 2755.101988, 165461.0806, 1000]
    - [learner_rollouts, 2839.093812, 165009.8081, 1000]
    - [learner_rollouts, 2626.958134, 155028.3835, 1000]
    - [learner_rollouts, 2952.686927, 171255.3678, 1000]
    - [learner_rollouts, 2436.609901, 152467.8111, 1000]
    - [learner_rollouts, 2805.643829, 165439.3451, 1000]
    - [learner_rollouts, 2298.723449, 149712.8671, 1000]
    - [learner_rollouts, 953.6817143, 73147.43344, 1000]
    - [learner_rollouts, 2927.907079, 170094.3431, 1000]
    - [learner_rollouts, 3023.126466, 171147.7883, 1000]
    - [learner_rollouts, 2194.201195, 128499.3053, 1000]
    - [learner_rollouts, 2700.936408, 160587.6329, 1000]
    - [learner_rollouts, 2986.723795, 172397.9552, 1000]
    - [learner_rollouts, 2962.869751, 171837.9287, 1000]
    - [learner_rollouts, 2937.91285, 170791.0347, 1000]
    - [learner_rollouts, 2893.034458, 168096.2102, 1000]
    - [learner_rollouts, 2984.869025, 171862.0399, 1000]
    - [learner_rollouts, 2955.786797, 172487.2759, 1000]
    - [learner_rollouts, 2794.218867, 163973.4473, 1000]
    - [learner_rollouts, 2952.416442, 172167.4097, 1000]
    - [learner_rollouts, 2892.65892, 168675.9645, 1000]
    - [learner_rollouts, 2924.000195, 171368.1786, 1000]
    - [learner_rollouts, 2972.127898, 169426.0222, 1000]
    - [learner_rollouts, 2863.623899, 167469.3159, 1000]
    - [learner_rollouts, 2772.423837, 162071.9501, 1000]
    - [learner_rollouts, 2913.200946, 170080.9479, 1000]
    - [learner_rollouts, 2982.712852, 175396.1576, 1000]
    - [learner_rollouts, 2795.197191, 162997.8258, 1000]
    - [learner_rollouts, 2779.81011, 165925.7915, 1000]
    - [learner_rollouts, 2745.882965, 165365.1207, 1000]
    - [learner_rollouts, 2716.211476, 159126.0985, 1000]
    - [learner_rollouts, 2901.31912, 170108.3632, 1000]
    - [learner_rollouts, 2979.197771, 174751.3202, 1000]
    - [learner_rollouts, 2999.837337, 170536.068, 1000]
    - [learner_rollouts, 3021.650303, 173365.433, 1000]
    - [learner_rollouts, 2896.39445, 171140.8184, 1000]
    - [learner_rollouts, 2907.728293, 170788.9645, 1000]
    - [learner_rollouts, 2958.673289, 169449.3182, 1000]
wasserstein:
  w1: 0.7727455396
  w2: 0.8640662962
  states_per_set: 1000
  expert_states_available: 139000
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 11.25961195

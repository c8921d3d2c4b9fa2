# treward evaluate --reward runs/ant_long_task_file_seed0/reward.yaml --policy runs/ant_long_task_file_seed0/policy.bin --bag bags/ant_demo.bag
# treward evaluate: learned reward + policy (see include/treward/learn/evaluate.h)
task: ant
ground_truth: true
reward_expression: -11.42*ankle_3_vel + 1.101*ankle_4_vel - 237.1*ankle_3_vel^2 + 159.9*ankle_3_vel*ankle_4_vel - 35.46*ankle_3_vel^2*ankle_4_vel - 25.69*ankle_1 + 0.06001*torso_vz + 0.6111*torso_wx - 12.1*ankle_1*torso_vz - 73.45*ankle_1*torso_wx + 49.85*torso_vz*torso_wx - 249.3*ankle_1*torso_vz*torso_wx + 31.81*torso_z - 0.2614*torso_z*torso_vz + 0.3144*torso_z*torso_wx - 37.87*torso_z*torso_vz*torso_wx - 0.9794*hip_2 + 217.3*torso_vx - 13.64*hip_2*torso_vx - 17.03*torso_z*ankle_4_vel + 127*torso_qz*ankle_2_vel^2 - 472.7*ankle_4*ankle_2_vel^2 - 14.9*torso_qw*hip_2*ankle_4 + 7.307*torso_qw*hip_4*ankle_4 + 15.85*hip_4*ankle_4^2 + 5.616*torso_qw*ankle_3*hip_4 + 8.841*torso_qw*ankle_2*hip_4 - 9.204*hip_2*ankle_4^2
reward_parameters: 28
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
  policy_file: runs/ant_long_task_file_seed0/policy.bin
  pooled:
    episodes: 5
    return_mean: 2620.903989
    return_std: 819.9309559
    mean_x_velocity: 2.223934964
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 2620.903989
        return_std: 819.9309559
        mean_x_velocity: 2.223934964
        mean_length: 1000
        returns: [3053.716755, 3025.831928, 981.3008889, 3035.070766, 3008.599604]
        x_velocities: [2.690746281, 2.664586079, 0.4512228527, 2.678941469, 2.63417814]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_policy:
  policy_file: /work/main/.ws/src/treward/data/policies/ant_expert.bin
  pooled:
    episodes: 5
    return_mean: 4362.108686
    return_std: 152.3521516
    mean_x_velocity: 4.484587773
    mean_length: 1000
  std_of_seed_means: 0
  per_seed:
    - seed_index: 0
      first_reset_seed: 3000000
      stats:
        episodes: 5
        return_mean: 4362.108686
        return_std: 152.3521516
        mean_x_velocity: 4.484587773
        mean_length: 1000
        returns: [4469.453649, 4083.194095, 4364.708893, 4367.670946, 4525.515848]
        x_velocities: [4.587168485, 4.203450928, 4.475345429, 4.496114976, 4.660859047]
        lengths: [1000, 1000, 1000, 1000, 1000]
expert_demos:
  episodes: 150
  return_mean: 4082.627527
  return_std: 942.6007656
expert_reference: expert_demos
expert_return: 4082.627527
return_ratio: 0.641965002
learned_return_gap: 37308.00593
correlation:
  pearson: 0.987871722
  pearson_without_learner: 0.9927437865
  trajectories: 150
  mix:
    expert_policy_rollouts: 50
    non_expert_demos: 20
    learner_rollouts: 80
  learned_return: sum over the trajectory's states of RewardModel::evaluate
  sample_columns: [source, ground_truth_return, learned_return, length]
  samples:
    - [expert_policy_rollouts, 4641.363967, 89685.11581, 1000]
    - [expert_policy_rollouts, 4069.085201, 78973.16706, 1000]
    - [expert_policy_rollouts, 4466.268593, 86411.57994, 1000]
    - [expert_policy_rollouts, 4616.9704, 89744.34495, 1000]
    - [expert_policy_rollouts, 4462.268195, 85849.64403, 1000]
    - [expert_policy_rollouts, 4257.440553, 82760.72869, 1000]
    - [expert_policy_rollouts, 4619.037987, 89066.37129, 1000]
    - [expert_policy_rollouts, 4612.49619, 88734.12457, 1000]
    - [expert_policy_rollouts, 4530.145487, 87599.88949, 1000]
    - [expert_policy_rollouts, 4289.379547, 82905.22795, 1000]
    - [expert_policy_rollouts, 4484.455314, 87176.03983, 1000]
    - [expert_policy_rollouts, 4718.360772, 91261.73904, 1000]
    - [expert_policy_rollouts, 1652.869029, 23205.6798, 1000]
    - [expert_policy_rollouts, 4364.07619, 83981.99837, 1000]
    - [expert_policy_rollouts, 4312.233515, 83984.56136, 1000]
    - [expert_policy_rollouts, 4344.440161, 84376.36929, 1000]
    - [expert_policy_rollouts, 4411.372583, 85294.00467, 1000]
    - [expert_policy_rollouts, 4643.455105, 89605.84753, 1000]
    - [expert_policy_rollouts, 4459.851667, 86458.04042, 1000]
    - [expert_policy_rollouts, 4601.949527, 88527.77894, 1000]
    - [expert_policy_rollouts, 4441.343103, 85726.37733, 1000]
    - [expert_policy_rollouts, 1277.101644, 12691.04522, 1000]
    - [expert_policy_rollouts, 4156.022265, 81114.9663, 1000]
    - [expert_policy_rollouts, 3389.34695, 59495.58091, 1000]
    - [expert_policy_rollouts, 4432.937146, 86119.082, 1000]
    - [expert_policy_rollouts, 4652.391334, 89727.45505, 1000]
    - [expert_policy_rollouts, 1010.821529, 6952.514739, 1000]
    - [expert_policy_rollouts, 4433.250959, 85880.82669, 1000]
    - [expert_policy_rollouts, 4094.084297, 79694.76063, 1000]
    - [expert_policy_rollouts, 444.3483421, 14695.46933, 1000]
    - [expert_policy_rollouts, 4540.199873, 87578.5275, 1000]
    - [expert_policy_rollouts, 4416.78171, 85447.24728, 1000]
    - [expert_policy_rollouts, 4461.865316, 86511.16567, 1000]
    - [expert_policy_rollouts, 4540.590248, 87113.54656, 1000]
    - [expert_policy_rollouts, 4449.174856, 86925.13115, 1000]
    - [expert_policy_rollouts, 4448.870466, 85873.44525, 1000]
    - [expert_policy_rollouts, 4274.71491, 82849.3198, 1000]
    - [expert_policy_rollouts, 4430.16955, 85555.22064, 1000]
    - [expert_policy_rollouts, 4200.811188, 81849.04288, 1000]
    - [expert_policy_rollouts, 4451.323994, 86115.98019, 1000]
    - [expert_policy_rollouts, 4276.818287, 83092.4317, 1000]
    - [expert_policy_rollouts, 4401.359936, 85297.25025, 1000]
    - [expert_policy_rollouts, 4199.009764, 82210.66372, 1000]
    - [expert_policy_rollouts, 4623.23815, 89427.57834, 1000]
    - [expert_policy_rollouts, 4536.825867, 87495.08733, 1000]
    - [expert_policy_rollouts, 4462.352222, 86458.11682, 1000]
    - [expert_policy_rollouts, 4524.842645, 87356.38004, 1000]
    - [expert_policy_rollouts, 4264.799302, 81948.80642, 1000]
    - [expert_policy_rollouts, 2949.879662, 50372.50407, 1000]
    - [expert_policy_rollouts, 4414.216822, 85296.67838, 1000]
    - [non_expert_demos, 560.291428, -5525.798631, 1000]
    - [non_expert_demos, 851.0480317, -10665.13743, 1000]
    - [non_expert_demos, 295.8808268, -5561.694504, 1000]
    - [non_expert_demos, 841.5335258, -10775.12103, 1000]
    - [non_expert_demos, 851.8970256, -10566.03529, 1000]
    - [non_expert_demos, 852.7809493, -10626.50469, 1000]
    - [non_expert_demos, 451.744037, -5822.34509, 1000]
    - [non_expert_demos, 824.6002671, -10201.27939, 1000]
    - [non_expert_demos, 842.6573053, -10614.86997, 1000]
    - [non_expert_demos, 825.3701471, -10466.85551, 1000]
    - [non_expert_demos, 839.8825528, -10318.81499, 1000]
    - [non_expert_demos, 813.6113791, -10672.24202, 1000]
    - [non_expert_demos, 829.7060302, -10616.50459, 1000]
    - [non_expert_demos, 846.6551972, -10751.09899, 1000]
    - [non_expert_demos, 817.6618984, -10649.37794, 1000]
    - [non_expert_demos, 845.9031692, -10318.77106, 1000]
    - [non_expert_demos, 845.2692949, -10998.15458, 1000]
    - [non_expert_demos, 821.2874739, -10812.3485, 1000]
    - [non_expert_demos, 829.1927565, -10631.26308, 1000]
    - [non_expert_demos, 845.245289, -10569.77766, 1000]
    - [learner_rollouts, 2930.477843, 48084.89708, 1000]
    - [learner_rollouts, 2870.066486, 46867.74037, 1000]
    - [learner_rollouts, 2996.245715, 49009.7005, 1000]
    - [learner_rollouts, 2915.880877, 47921.94474, 1000]
    - [learner_rollouts, 2995.903616, 49247.66322, 1000]
    - [learner_rollouts, 2977.372665, 49231.68561, 1000]
    - [learner_rollouts, 1389.528642, 23841.9343, 1000]
    - [learner_rollouts, 2982.281681, 48649.91514, 1000]
    - [learner_rollouts, 1494.290907, 22661.7208, 1000]
    - [learner_rollouts, 2998.258879, 49519.65224, 1000]
    - [learner_rollouts, 2897.542587, 47922.36798, 1000]
    - [learner_rollouts, 2991.601104, 49071.8097, 1000]
    - [learner_rollouts, 2900.898824, 47768.94466, 1000]
    - [learner_rollouts, 2984.036777, 48811.94069, 1000]
    - [learner_rollouts, 3008.555579, 49330.85281, 1000]
    - [learner_rollouts, 926.8057352, 12513.67532, 1000]
    - [learner_rollouts, 2970.990514, 48732.35618, 1000]
    - [learner_rollouts, 1125.997966, 19392.87798, 1000]
    - [learner_rollouts, 2985.263255, 48851.02246, 1000]
    - [learner_rollouts, 2954.649716, 48414.26006, 1000]
    - [learner_rollouts, 2950.997432, 48421.18858, 1000]
    - [learner_rollouts, 2897.121433, 47381.6047, 1000]
    - [learner_rollouts, 2846.098377, 47195.26865, 1000]
    - [learner_rollouts, 3120.656289, 51279.35749, 1000]
    - [learner_rollouts, 3083.980425, 50329.36285, 1000]
    - [learner_rollouts, 3024.232829, 49602.19555, 1000]
    - [learner_rollouts, 1699.154413, 28346.30301, 1000]
    - [learner_rollouts, 3003.376119, 49419.48109, 1000]
    - [learner_rollouts, 3087.844348, 50939.4649, 1000]
    - [learner_rollouts, 3162.483028, 51706.6227, 1000]
    - [learner_rollouts, 2943.640021, 48403.9923, 1000]
    - [learner_rollouts, 2921.281984, 47876.28327, 1000]
    - [learner_rollouts, 2939.625703, 48583.35424, 1000]
    - [learner_rollouts, 3044.160963, 50068.47126, 1000]
    - [learner_rollouts, 2986.449976, 49701.1789, 1000]
    - [learner_rollouts, 3040.604038, 50212.09239, 1000]
    - [learner_rollouts, 3114.908642, 50869.15169, 1000]
    - [learner_rollouts, 2932.512838, 47985.50914, 1000]
    - [learner_rollouts, 2916.950122, 48002.36241, 1000]
    - [learner_rollouts, 2939.030271, 48352.35615, 1000]
    - [learner_rollouts, 1760.190753, 27345.16689, 1000]
    - [learner_rollouts, 3126.595891, 51172.37379, 1000]
    - [learner_rollouts, 2832.50271, 46259.47029, 1000]
    - [learner_rollouts, 2946.533013, 48307.49212, 1000]
    - [learner_rollouts, 3114.666777, 51018.64365, 1000]
    - [learner_rollouts, 3073.53069, 50246.13549, 1000]
    - [learner_rollouts, 2966.615744, 48550.88171, 1000]
    - [learner_rollouts, 722.0529583, 8061.129789, 1000]
    - [learner_rollouts, 3006.018247, 49191.49532, 1000]
    - [learner_rollouts, 3033.640429, 49771.8913, 1000]
    - [learner_rollouts, 2988.429032, 49047.3189, 1000]
    - [learner_rollouts, 3057.157417, 50419.3584, 1000]
    - [learner_rollouts, 1982.303079, 33903.18348, 1000]
    - [learner_rollouts, 2977.140471, 48846.10384, 1000]
    - [learner_rollouts, 3027.824905, 49777.17632, 1000]
    - [learner_rollouts, 1124.448755, 10579.52012, 1000]
    - [learner_rollouts, 3110.804154, 51050.92035, 1000]
    - [learner_rollouts, 1647.639996, 26404.27646, 1000]
    - [learner_rollouts, 2898.863981, 48044.16371, 1000]
    - [learner_rollouts, 3017.102715, 49606.0818, 1000]
    - [learner_rollouts, 3113.190988, 50759.38443, 1000]
    - [learner_rollouts, 3016.910927, 49292.38432, 1000]
    - [learner_rollouts, 3021.588439, 49578.79835, 1000]
    - [learner_rollouts, 2872.195709, 47516.71451, 1000]
    - [learner_rollouts, 503.077445, -337.038479, 1000]
    - [learner_rollouts, 2830.36323, 46306.66378, 1000]
    - [learner_rollouts, 2101.514744, 33543.22778, 1000]
    - [learner_rollouts, 2894.414496, 47835.2842, 1000]
    - [learner_rollouts, 2977.833998, 48705.94708, 1000]
    - [learner_rollouts, 3067.703702, 50321.16086, 1000]
    - [learner_rollouts, 3118.104802, 51246.4475, 1000]
    - [learner_rollouts, 2857.7922, 47185.46594, 1000]
    - [learner_rollouts, 3038.284094, 49941.05263, 1000]
    - [learner_rollouts, 2639.571663, 42467.65742, 1000]
    - [learner_rollouts, 2968.735138, 48783.66294, 1000]
    - [learner_rollouts, 2971.257799, 48753.96374, 1000]
    - [learner_rollouts, 2965.232215, 48276.26054, 1000]
    - [learner_rollouts, 3039.919482, 50097.73876, 1000]
    - [learner_rollouts, 2981.834067, 48937.50733, 1000]
    - [learner_rollouts, 2509.374875, 40694.71268, 1000]
wasserstein:
  w1: 1.328273762
  w2: 1.354769438
  states_per_set: 1000
  expert_states_available: 140737
  learner_states_available: 5000
  expert_set: expert demonstration states
  learner_set: states of the learner's return-evaluation rollouts
  units: "states divided by the reward model's normalizer scale (box: half the clip box's width), not clipped"
  method: exact optimal assignment on uniform subsamples without replacement, Euclidean ground distance
wall_s: 29.54591475
